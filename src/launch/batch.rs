//! The right-hand side dy/ds of L launches at once, one per SIMD lane: the same generated
//! equations as a single launch ([`Context::rate`]), instantiated with `Lanes<L>` for the
//! scalar, each lane with its own parameters, time, state and mode (held or sliding, which
//! supports touch the ground).
//!
//! This is the kernel an ensemble integrator advances several launches with; its lanes agree
//! with [`Context::rate`] to a few units in the last place (sin and cos are the lanes' own).

use super::context::{Context, Mode, State};
use crate::model::{Model, MAX_INPUTS};
use crate::numerics::lanes::Lanes;
use crate::numerics::linalg::solve_spd_lanes;

/// L launches' equations, prepared once.
pub struct Batch<'a, const N: usize, M: Model<N>, const L: usize> {
    pre: M::Prepared<Lanes<L>>,
    contexts: [&'a Context<'a, N, M>; L],
}

/// A state of L launches, lane by lane: q and q̇ of each coordinate.
#[derive(Clone, Copy, Debug)]
pub struct PhaseLanes<const N: usize, const L: usize> {
    /// q.
    pub q: [Lanes<L>; N],
    /// q̇.
    pub v: [Lanes<L>; N],
}

impl<const N: usize, const L: usize> PhaseLanes<N, L> {
    /// Every lane zero.
    #[inline(always)]
    pub fn zero() -> Self {
        let z = Lanes::splat(0.0);
        PhaseLanes {
            q: [z; N],
            v: [z; N],
        }
    }

    /// Lane i's state.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> State<N> {
        State {
            q: std::array::from_fn(|j| self.q[j].0[i]),
            v: std::array::from_fn(|j| self.v[j].0[i]),
        }
    }

    /// Set lane i's state.
    #[inline(always)]
    pub fn set_lane(&mut self, i: usize, y: &State<N>) {
        for j in 0..N {
            self.q[j].0[i] = y.q[j];
            self.v[j].0[i] = y.v[j];
        }
    }

    /// self + other · k, lane by lane.
    #[inline(always)]
    pub fn add_scaled(&self, other: &Self, k: Lanes<L>) -> Self {
        PhaseLanes {
            q: std::array::from_fn(|j| self.q[j] + other.q[j] * k),
            v: std::array::from_fn(|j| self.v[j] + other.v[j] * k),
        }
    }

    /// Every component, q then q̇.
    #[inline(always)]
    pub fn components(&self) -> impl Iterator<Item = &Lanes<L>> {
        self.q.iter().chain(&self.v)
    }
}

impl<'a, const N: usize, M: Model<N>, const L: usize> Batch<'a, N, M, L> {
    /// The launches of `contexts` (lane i the i-th), all of one model.
    pub fn new(contexts: [&'a Context<'a, N, M>; L]) -> Self {
        let count = contexts[0].parameters.len();
        let lanes: Vec<Lanes<L>> = (0..count)
            .map(|k| Lanes::from_fn(|i| contexts[i].parameters[k]))
            .collect();
        Batch {
            pre: M::prepare::<Lanes<L>>(&lanes),
            contexts,
        }
    }

    /// The mode at ignition (held at the pivot, every support on the ground).
    pub fn initial_mode(&self) -> Mode {
        self.contexts[0].initial_mode()
    }

    /// Lane i's rate, evaluated alone as a single launch evaluates it.
    pub fn rate_of_lane(&self, i: usize, s: f64, y: &State<N>, mode: &Mode) -> State<N> {
        self.contexts[i].rate(s, y, mode)
    }

    /// dy/ds of every lane at s (lane by lane) in its mode: M q̈ = f with, while held, the
    /// travel's row and column the identity's and its right-hand side zero.
    #[inline(always)]
    pub fn rate(&self, s: Lanes<L>, y: &PhaseLanes<N, L>, modes: [&Mode; L]) -> PhaseLanes<N, L> {
        let inputs: [[f64; MAX_INPUTS]; L] =
            std::array::from_fn(|i| self.contexts[i].inputs(s.0[i], modes[i]));
        let u: [Lanes<L>; MAX_INPUTS] = std::array::from_fn(|k| Lanes::from_fn(|i| inputs[i][k]));
        let (mut m, mut f) = M::dynamics(&self.pre, &y.q, &y.v, &u);
        let held = Lanes::from_fn(|i| if modes[i].held { 1.0 } else { 0.0 });
        let free = Lanes::splat(1.0) - held;
        let t = self.contexts[0].roles.travel;
        for j in 0..N {
            m[t][j] = m[t][j] * free;
            m[j][t] = m[j][t] * free;
        }
        m[t][t] = m[t][t] + held;
        f[t] = f[t] * free;
        let a = solve_spd_lanes(&m, &f);
        let k = s + s;
        PhaseLanes {
            q: std::array::from_fn(|i| y.v[i] * k),
            v: std::array::from_fn(|i| a[i] * k),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::{Case, ModelCase};
    use crate::launch::roles::Roles;
    use crate::model::generated::paper::Equations;
    use crate::model::registry;
    use crate::numerics::lanes::{dispatch, LaneKernel, Width};
    use crate::numerics::vector::Phase;

    /// Eight launches of different rocket masses and ramp lengths, half held, half sliding,
    /// in different states: every lane of the batch equals the single launch's rate.
    struct Agreement;
    impl LaneKernel for Agreement {
        type Output = f64;
        #[inline(always)]
        fn run<const L: usize>(self) -> f64 {
            let info = registry::info("paper").unwrap();
            let roles = Roles::of(info).unwrap();
            let cases: Vec<ModelCase> = (0..L)
                .map(|i| {
                    Case::reference()
                        .with("rocket_mass", 274.0 + 40.0 * i as f64)
                        .unwrap()
                        .with("ramp_length", 5.0 + 0.3 * i as f64)
                        .unwrap()
                        .for_model(info)
                        .unwrap()
                })
                .collect();
            let contexts: Vec<Context<4, Equations>> = cases
                .iter()
                .map(|c| Context::new(c, &roles).unwrap())
                .collect();
            let batch: Batch<4, Equations, L> = Batch::new(std::array::from_fn(|i| &contexts[i]));
            let mut modes: Vec<Mode> = (0..L).map(|_| batch.initial_mode()).collect();
            for (i, m) in modes.iter_mut().enumerate() {
                m.held = i % 2 == 0;
            }
            let states: Vec<Phase<4>> = (0..L)
                .map(|i| {
                    let x = i as f64;
                    Phase {
                        q: [
                            -0.005 + 1e-4 * x,
                            2e-4 - 3e-5 * x,
                            0.4 * x,
                            -4e-4 + 1e-4 * x,
                        ],
                        v: [0.01 * x, -0.002, 5.0 * x, 0.03 - 0.01 * x],
                    }
                })
                .collect();
            let s = Lanes::from_fn(|i| 0.05 + 0.04 * i as f64);
            let y = PhaseLanes {
                q: std::array::from_fn(|j| Lanes::from_fn(|i| states[i].q[j])),
                v: std::array::from_fn(|j| Lanes::from_fn(|i| states[i].v[j])),
            };
            let rate = batch.rate(s, &y, std::array::from_fn(|i| &modes[i]));
            let mut worst: f64 = 0.0;
            for i in 0..L {
                let one = batch.rate_of_lane(i, s.0[i], &states[i], &modes[i]);
                for j in 0..4 {
                    for (a, b) in [(rate.q[j].0[i], one.q[j]), (rate.v[j].0[i], one.v[j])] {
                        worst = worst.max((a - b).abs() / b.abs().max(1e-12));
                    }
                }
            }
            worst
        }
    }

    #[test]
    fn every_lane_equals_the_single_launch() {
        for width in [Width::Sse2, Width::Avx2, Width::Avx512] {
            let worst = dispatch(Agreement, width);
            assert!(worst < 1e-13, "{width:?}: {worst:e}");
        }
    }
}
