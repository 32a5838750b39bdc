//! The running extremes of a launch: the smallest ground compression of each support and the
//! largest tip deflection, each with where it was reached (for its sensitivity), found
//! between step ends where a rate changes sign, located on the dense output like an event.

use super::context::{Context, Mode, Outputs};
use super::loads::LoadWatch;
use super::roles::Roles;
use super::summary::Extremes;
use crate::model::ModelInfo;
use crate::numerics::events::{locate, Direction};
use crate::numerics::integrator::Step;
use crate::numerics::vector::Phase;

/// Where on the launch's trace an extreme was reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// At rest, before ignition.
    Rest,
    /// At position s inside trace item `item` (a rate's zero: the extreme's time moves
    /// with the parameters, its value only through the state).
    Inside { item: usize, s: f64 },
    /// At the end of trace item `item` (a whole step's end, or an event's position).
    End { item: usize },
}

/// An extreme: its value, the time, and where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reached {
    /// The value.
    pub value: f64,
    /// The time [s].
    pub t: f64,
    /// Where.
    pub place: Place,
}

/// Running extremes of a stretch of the launch.
#[derive(Clone, Debug, Default)]
pub struct Watch {
    /// Each support's smallest compression.
    pub min_support: Vec<Option<Reached>>,
    /// The largest |tip deflection| (its value signed).
    pub max_tip: Option<Reached>,
    /// The observed quantities' extremes (the loads).
    pub loads: LoadWatch,
}

impl Watch {
    /// Nothing seen yet, for a model with this many supports and the model's loads.
    pub fn new(supports: usize, info: &ModelInfo) -> Watch {
        Watch {
            min_support: vec![None; supports],
            max_tip: None,
            loads: LoadWatch::new(info),
        }
    }
    /// A support's compression, at time t.
    pub fn offer_support(&mut self, k: usize, value: f64, t: f64, place: Place) {
        if self.min_support[k].is_none_or(|r| value < r.value) {
            self.min_support[k] = Some(Reached { value, t, place });
        }
    }
    /// The tip deflection (signed), at time t.
    pub fn offer_tip(&mut self, value: f64, t: f64, place: Place) {
        if self.max_tip.is_none_or(|r| value.abs() > r.value.abs()) {
            self.max_tip = Some(Reached { value, t, place });
        }
    }
    /// The extremes for the summary.
    pub fn extremes(&self, roles: &Roles) -> Extremes {
        self.extremes_by(roles.supports.iter().map(|s| s.name.as_str()))
    }

    /// The extremes for the summary, `names` the supports' in the watch's order: `A` and `D`,
    /// or sided ones such as `A_LEFT`, each reported by name, and its end (the name's part
    /// before `_`) by the smallest of its supports'.
    pub fn extremes_by<'a>(&self, names: impl Iterator<Item = &'a str>) -> Extremes {
        let mut ends: [Option<Reached>; 2] = [None, None];
        let mut supports = std::collections::BTreeMap::new();
        for (name, reached) in names.zip(&self.min_support) {
            let (end, side) = name.split_once('_').unwrap_or((name, ""));
            let Some(k) = ["A", "D"].iter().position(|e| *e == end) else {
                continue;
            };
            if let Some(r) = reached {
                if ends[k].is_none_or(|e| r.value < e.value) {
                    ends[k] = Some(*r);
                }
            }
            if !side.is_empty() {
                let key = format!("min_ground_compression_{}", name.to_lowercase());
                supports.insert(format!("{key}_m"), reached.map(|x| x.value));
                supports.insert(format!("{key}_time_s"), reached.map(|x| x.t));
            }
        }
        let [a, d] = ends;
        Extremes {
            min_ground_compression_a_m: a.map(|x| x.value),
            min_ground_compression_a_time_s: a.map(|x| x.t),
            min_ground_compression_d_m: d.map(|x| x.value),
            min_ground_compression_d_time_s: d.map(|x| x.t),
            max_abs_tip_deflection_m: self.max_tip.map(|x| x.value.abs()),
            max_abs_tip_deflection_time_s: self.max_tip.map(|x| x.t),
            supports,
            loads: Default::default(),
        }
    }
}

/// A support's compression has a minimum inside: its rate turns positive.
pub(super) fn minimum_inside(r0: f64, r1: f64) -> bool {
    r0 < 0.0 && r1 >= 0.0
}

/// The tip deflection changes sign inside.
fn sign_change_inside(a0: f64, a1: f64) -> bool {
    (a0 < 0.0) != (a1 < 0.0) && a0 != 0.0
}

/// The tip deflection has an extreme inside: its rate changes sign.
pub(super) fn extreme_inside(r0: f64, r1: f64) -> bool {
    Direction::Either.crosses(r0, r1) && r0 != 0.0
}

/// Whether [`scan`] will look inside a step whose ends have outputs `o0` and `o1` (and so
/// needs its continuous extension).
pub fn interior<const N: usize>(ctx: &Context<N>, (o0, o1): (&Outputs, &Outputs)) -> bool {
    let n_out = ctx.model.info.outputs.len();
    let supports = ctx.roles.supports.iter().any(|support| {
        let i = n_out + support.output;
        minimum_inside(o0[i], o1[i])
    });
    let tip = ctx.roles.tip.is_some_and(|i| {
        sign_change_inside(o0[i], o1[i]) || extreme_inside(o0[n_out + i], o1[n_out + i])
    });
    supports || tip
}

/// Extremes of the supports' compressions and of the tip deflection, and the tip's sign
/// changes, over [x0, s_end] of a step, whose outputs are `o0` at its start and `o1` at
/// `s_end` (the step's end, or an event landed inside it): a minimum is where the rate turns
/// positive, located on the dense output like any event.
/// `item` is the index the step will have on the trace.
#[allow(clippy::too_many_arguments)]
pub fn scan<const N: usize>(
    ctx: &Context<N>,
    step: &Step<Phase<N>>,
    item: usize,
    (s_end, o1): (f64, &Outputs),
    mode: &Mode,
    o0: &Outputs,
    watch: &mut Watch,
    sign_changes: &mut Vec<f64>,
    tol: f64,
) {
    let n_out = ctx.model.info.outputs.len();
    let out = |x: f64, y: &Phase<N>| ctx.outputs(x, y, mode);
    let t_of = |x: f64| x * x;
    for (k, support) in ctx.roles.supports.iter().enumerate() {
        let i = support.output;
        watch.offer_support(k, o1[i], t_of(s_end), Place::End { item });
        let (r0, r1) = (o0[n_out + i], o1[n_out + i]);
        let ends = (step.x0, s_end, o0[i], o1[i]);
        let slopes = (r0 * 2.0 * step.x0, r1 * 2.0 * s_end);
        if minimum_inside(r0, r1)
            && !watch.min_support[k]
                .is_some_and(|m| beats(-m.value, -hermite_extreme(ends, slopes), -o0[i].min(o1[i])))
        {
            let x = locate(step, |x, y| out(x, y)[n_out + i], r0, (s_end, r1), tol);
            watch.offer_support(
                k,
                out(x, &step.at(x))[i],
                t_of(x),
                Place::Inside { item, s: x },
            );
        }
    }
    if let Some(i) = ctx.roles.tip {
        let (a0, a1) = (o0[i], o1[i]);
        if sign_change_inside(a0, a1) {
            sign_changes.push(t_of(locate(
                step,
                |x, y| out(x, y)[i],
                a0,
                (s_end, a1),
                tol,
            )));
        }
        watch.offer_tip(a1, t_of(s_end), Place::End { item });
        let (r0, r1) = (o0[n_out + i], o1[n_out + i]);
        let ends = (step.x0, s_end, a0, a1);
        let estimate = hermite_extreme(ends, (r0 * 2.0 * step.x0, r1 * 2.0 * s_end));
        let largest_end = a0.abs().max(a1.abs());
        if extreme_inside(r0, r1)
            && !watch
                .max_tip
                .is_some_and(|m| beats(m.value.abs(), estimate.abs(), largest_end))
        {
            let x = locate(step, |x, y| out(x, y)[n_out + i], r0, (s_end, r1), tol);
            watch.offer_tip(
                out(x, &step.at(x))[i],
                t_of(x),
                Place::Inside { item, s: x },
            );
        }
    }
}

/// Whether a reached largest value `reached` beats an interior maximum estimated at
/// `estimate` between ends whose larger value is `ends`: by more than twice the estimate's
/// rise above the ends (a cubic's error on one extreme per step is a fraction of that rise).
pub(super) fn beats(reached: f64, estimate: f64, ends: f64) -> bool {
    let rise = (estimate - ends).abs();
    reached > estimate + 2.0 * rise + 1e-9 * (reached.abs() + estimate.abs())
}

/// The interior extreme of the cubic through the values `v0`, `v1` at `x0`, `x1` with slopes
/// `d0`, `d1` (of opposite signs) on x: an estimate of where a rate's change of sign puts it.
pub(super) fn hermite_extreme((x0, x1, v0, v1): (f64, f64, f64, f64), (d0, d1): (f64, f64)) -> f64 {
    let h = x1 - x0;
    let (m0, m1, dv) = (h * d0, h * d1, v1 - v0);
    // p'(θ) = aθ² + bθ + c, with p'(0) = m0 and p'(1) = m1 of opposite signs: one root in
    // (0, 1), found by bisection (no evaluation of the model).
    let (a, b, c) = (
        3.0 * (m0 + m1) - 6.0 * dv,
        6.0 * dv - 4.0 * m0 - 2.0 * m1,
        m0,
    );
    let slope = |t: f64| (a * t + b) * t + c;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if (slope(mid) < 0.0) == (m0 < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * v0
        + (t3 - 2.0 * t2 + t) * m0
        + (-2.0 * t3 + 3.0 * t2) * v1
        + (t3 - t2) * m1
}
