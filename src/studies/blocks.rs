//! Many independent launches, in parallel blocks handed on in case order: the one loop of the
//! studies that run many launches (a sweep, a Monte Carlo run). A block is sized so that it
//! takes about [`PACE`] on all cores, whatever a launch costs, so that what is finished reaches
//! the caller's sink (and so the disk) within about a second, and a kill loses little.

use std::ops::Range;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::error::Error;

/// About how long one block takes.
pub const PACE: Duration = Duration::from_millis(400);

/// Run `launch(i)` for every i of `range`, in blocks of at most `most` cases, handing each
/// block's results (in case order) to `sink`.
pub fn in_blocks<T: Send>(
    range: Range<u64>,
    most: u64,
    launch: impl Fn(u64) -> T + Sync,
    mut sink: impl FnMut(Vec<(u64, T)>) -> Result<(), Error>,
) -> Result<(), Error> {
    let threads = rayon::current_num_threads() as u64;
    let most = most.max(1);
    // The first block: one case a thread, to learn what a launch costs.
    let mut size = threads.min(most);
    let mut start = range.start;
    while start < range.end {
        let end = (start + size).min(range.end);
        let began = Instant::now();
        let done: Vec<(u64, T)> = (start..end)
            .into_par_iter()
            .map(|i| (i, launch(i)))
            .collect();
        let took = began.elapsed().as_secs_f64().max(1e-6);
        sink(done)?;
        // The next block's size from this one's rate, grown at most fourfold a block.
        let rate = (end - start) as f64 / took;
        let fits = (rate * PACE.as_secs_f64()) as u64;
        size = fits.clamp(threads, most).min(4 * size.max(1));
        start = end;
    }
    Ok(())
}
