//! A long run's folder that a kill loses nothing of: a file describing the run, compared on a
//! resume so that a run goes on only with what started it, and its results table, appended a
//! whole block of rows at a time, with the torn last line of a killed run cut off on a resume.
//! Used by the command line and by Python alike.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use super::files::{read_text, OutputDir};
use super::tables::csv_line;
use crate::error::Error;

/// How a run's folder was opened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Opened {
    /// A new run (an earlier run's results only with `overwrite`).
    Afresh,
    /// A resume was asked, but the folder holds no earlier run: a new one.
    NothingToResume,
    /// Going on with the earlier run in the folder.
    Resumed,
}

/// Open `out` for a run described by its file `described_by` (`run.json`, `launcher.toml`)
/// whose results are `results`: the earlier run when `resume` and it is there, else a new
/// run, refused over an earlier run's results unless `overwrite`.
pub fn open(
    out: &Path,
    described_by: &str,
    results: &str,
    resume: bool,
    overwrite: bool,
) -> Result<(OutputDir, Opened), Error> {
    if resume && out.join(described_by).exists() {
        Ok((OutputDir::resume(out)?, Opened::Resumed))
    } else {
        let dir = OutputDir::create_run(out, results, overwrite)?;
        let opened = if resume {
            Opened::NothingToResume
        } else {
            Opened::Afresh
        };
        Ok((dir, opened))
    }
}

/// The refusal to resume a run that was started otherwise; `differs` says in what.
pub fn differs(out: &Path, differs: &str) -> Error {
    Error::usage(
        "resume",
        format!(
            "`resume`: the run in {} differs in {differs}; give the same options, or start afresh without `resume`",
            out.display()
        ),
    )
}

/// A run's results table, appended as the run goes.
pub struct Table {
    path: PathBuf,
    file: std::fs::File,
    /// The whole rows in it.
    pub rows: u64,
}

impl Table {
    /// A new table holding its header.
    pub fn create(dir: &OutputDir, name: &str, header: &[String]) -> Result<Table, Error> {
        let path = dir.claim(name)?;
        std::fs::write(&path, csv_line(header)).map_err(|e| file_error(&path, e))?;
        Table::append_to(path, 0)
    }

    /// An earlier run's table, cut after its last whole row: `whole` reads the text and says
    /// how many whole rows it has and where they end. Also returns the text kept.
    pub fn reopen(
        dir: &OutputDir,
        name: &str,
        whole: impl FnOnce(&str, &str) -> Result<(u64, usize), Error>,
    ) -> Result<(Table, String), Error> {
        let path = dir.claim(name)?;
        let mut text = read_text(&path)?;
        let (rows, length) = whole(&text, &path.display().to_string())?;
        std::fs::OpenOptions::new()
            .write(true)
            .open(&path)
            .and_then(|f| f.set_len(length as u64))
            .map_err(|e| file_error(&path, e))?;
        text.truncate(length);
        Ok((Table::append_to(path, rows)?, text))
    }

    fn append_to(path: PathBuf, rows: u64) -> Result<Table, Error> {
        let file = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .map_err(|e| file_error(&path, e))?;
        Ok(Table { path, file, rows })
    }

    /// The table's file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Append `count` whole rows in one write: a kill leaves whole blocks and at most one
    /// torn line.
    pub fn append(&mut self, rows: &str, count: u64) -> Result<(), Error> {
        self.file
            .write_all(rows.as_bytes())
            .map_err(|e| file_error(&self.path, e))?;
        self.rows += count;
        Ok(())
    }

    /// Flush the table to disk.
    pub fn finish(self) -> Result<(), Error> {
        self.file.sync_all().map_err(|e| file_error(&self.path, e))
    }
}

fn file_error(path: &Path, e: std::io::Error) -> Error {
    Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    }
}
