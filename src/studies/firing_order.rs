//! The order in which to fire a pack's tubes: the one whose exit disturbances are the
//! smallest by an objective: the worst of them (the default), their root mean square (the
//! launcher's share of the dispersion), or the worst of the rounds after the first (the first,
//! fired from rest, is alike for every order that starts from the same tube and often the
//! worst, so it hides what the order changes). A rocket's exit disturbance is the angular rate of its tube's direction as it
//! leaves, the elevation's and the azimuth's together: |ω| = √(β̇² + cos²β θ̇²) for a
//! direction at elevation β and azimuth θ. Every order is tried for a pack of up to
//! `EXHAUSTIVE` tubes; beyond, pairs of rockets are swapped from the row-by-row order until
//! no swap helps (a local optimum, said so).

use rayon::prelude::*;

use super::salvo::{salvo, End, Rocket, Salvo};
use crate::case::Case;
use crate::error::Error;
use crate::launch::Settings;
use crate::model::ModelInfo;

/// The largest pack whose every order is tried (5! = 120 salvos).
pub const EXHAUSTIVE: usize = 5;

/// A rocket's exit disturbance [rad/s]: its tube direction's angular rate at exit.
pub fn exit_disturbance(r: &super::salvo::RocketResult) -> Option<f64> {
    let elevation_rate = r.ramp_rate_at_exit_rad_s?;
    let beta = r.ramp_angle_at_exit_rad?;
    let yaw_rate = r
        .at_exit
        .get("yaw_rate_at_exit_rad_s")
        .copied()
        .flatten()
        .unwrap_or(0.0);
    Some(elevation_rate.hypot(beta.cos() * yaw_rate))
}

/// What a firing order is judged by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The largest exit disturbance of any round.
    #[default]
    Worst,
    /// The root mean square of every round's.
    Rms,
    /// The largest of the rounds after the first.
    Later,
}

impl Objective {
    /// The objective's value of an order.
    pub fn of(self, o: &Order) -> f64 {
        match self {
            Objective::Worst => o.worst_rad_s,
            Objective::Rms => o.rms_rad_s,
            Objective::Later => o.worst_later_rad_s,
        }
    }
}

/// One firing order and what it gives.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Order {
    /// The tubes in firing order (indices into the pack's tubes, from 0; in the JSON from 1,
    /// as the text and the `--tubes` list number them).
    #[serde(serialize_with = "numbered_from_one")]
    pub tubes: Vec<usize>,
    /// Each rocket's exit disturbance [rad/s], in firing order.
    pub disturbance_rad_s: Vec<f64>,
    /// The largest of them [rad/s].
    pub worst_rad_s: f64,
    /// Their root mean square [rad/s].
    pub rms_rad_s: f64,
    /// The largest of the rounds after the first [rad/s] (0 for one round).
    pub worst_later_rad_s: f64,
    /// Whether the launcher stayed on its supports.
    pub stable: bool,
}

/// The search's result.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Search {
    /// Firing the tubes in the order given (row by row).
    pub given: Order,
    /// What the orders were judged by.
    pub objective: Objective,
    /// The order with the smallest objective found.
    pub best: Order,
    /// Whether every order was tried (else a local optimum of pairwise swaps).
    pub exhaustive: bool,
    /// Salvos simulated.
    pub salvos: usize,
}

/// Fire the `tubes` in `order` at `interval`, each rocket with `rocket`'s mass and thrust.
fn fire(
    base: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    (tubes, order, interval, rocket): (&[[f64; 2]], &[usize], f64, Rocket),
) -> Result<Order, Error> {
    let rockets: Vec<Rocket> = order
        .iter()
        .enumerate()
        .map(|(k, &i)| Rocket {
            ignition: k as f64 * interval,
            tube: Some(tubes[i]),
            ..rocket
        })
        .collect();
    let s: Salvo = salvo(base, model, settings, &rockets, End::After(0.0))?;
    let disturbance: Vec<f64> = s
        .rockets
        .iter()
        .map(|r| exit_disturbance(r).unwrap_or(f64::INFINITY))
        .collect();
    let n = disturbance.len().max(1) as f64;
    Ok(Order {
        tubes: order.to_vec(),
        worst_rad_s: disturbance.iter().copied().fold(0.0, f64::max),
        rms_rad_s: (disturbance.iter().map(|d| d * d).sum::<f64>() / n).sqrt(),
        worst_later_rad_s: disturbance.iter().skip(1).copied().fold(0.0, f64::max),
        disturbance_rad_s: disturbance,
        stable: s.stable,
    })
}

/// Indices from 0 written as numbers from 1.
fn numbered_from_one<S: serde::Serializer>(tubes: &[usize], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(tubes.iter().map(|i| i + 1))
}

/// Every permutation of 0..n.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    let mut out = vec![];
    let mut p: Vec<usize> = (0..n).collect();
    // Heap's algorithm, iterative.
    let mut c = vec![0; n];
    out.push(p.clone());
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                p.swap(0, i);
            } else {
                p.swap(c[i], i);
            }
            out.push(p.clone());
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out
}

/// The better of two orders: the smaller objective, a stable one before an unstable.
fn better(objective: Objective) -> impl Fn(Order, Order) -> Order {
    move |a, b| match (a.stable, b.stable) {
        (true, false) => a,
        (false, true) => b,
        _ if objective.of(&b) < objective.of(&a) => b,
        _ => a,
    }
}

/// Search the firing order of `tubes` (given row by row) fired at `interval`.
pub fn search(
    base: &Case,
    model: &'static ModelInfo,
    settings: &Settings,
    tubes: &[[f64; 2]],
    interval: f64,
    rocket: Rocket,
    objective: Objective,
) -> Result<Search, Error> {
    if tubes.len() < 2 {
        return Err(Error::usage(
            "tubes",
            "a firing order needs at least two tubes",
        ));
    }
    let settings = Settings {
        output_step: None,
        ..settings.clone()
    };
    let run = |order: &[usize]| fire(base, model, &settings, (tubes, order, interval, rocket));
    let n = tubes.len();
    let given = run(&(0..n).collect::<Vec<_>>())?;
    if n <= EXHAUSTIVE {
        let orders = permutations(n);
        let results = orders
            .par_iter()
            .map(|o| run(o))
            .collect::<Result<Vec<_>, _>>()?;
        let salvos = results.len() + 1;
        let best = results.into_iter().fold(given.clone(), better(objective));
        return Ok(Search {
            given,
            objective,
            best,
            exhaustive: true,
            salvos,
        });
    }
    // Swap pairs while a swap makes the worst disturbance smaller.
    let mut best = given.clone();
    let mut salvos = 1;
    loop {
        let pairs: Vec<(usize, usize)> = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .collect();
        let tried = pairs
            .par_iter()
            .map(|&(i, j)| {
                let mut o = best.tubes.clone();
                o.swap(i, j);
                run(&o)
            })
            .collect::<Result<Vec<_>, _>>()?;
        salvos += tried.len();
        let next = tried.into_iter().fold(best.clone(), better(objective));
        if next == best {
            break;
        }
        best = next;
    }
    Ok(Search {
        given,
        objective,
        best,
        exhaustive: false,
        salvos,
    })
}

#[cfg(test)]
mod tests {
    use super::permutations;

    #[test]
    fn every_order_once() {
        let p = permutations(4);
        assert_eq!(p.len(), 24);
        let mut sorted = p.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 24);
    }
}
