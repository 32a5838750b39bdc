//! The stability criteria of the paper and the launch summary that carries them.
//!
//! - The launcher is stable while the ground under both supports stays compressed
//!   (Δ_A ≥ 0 and Δ_D ≥ 0); the first instant either is negative is lift-off.
//! - The ramp is stable while |ξ3| stays within the allowable tip deflection.
//! - For range, the tip should not move towards the ground at exit (ξ̇3 ≥ 0).
//!
//! Extremes are located, not sampled: a minimum of Δ is where dΔ/dt changes sign, found on
//! the integrator's dense output like any other event.

use crate::equations::{Equations, ModelKind};
use crate::error::Error;
use crate::integrator::{locate, Counters, Step};
use crate::launch::State;
use crate::parameters::Launcher;
use crate::thrust::Thrust;

/// The resting state before ignition.
#[derive(Clone, Debug, serde::Serialize)]
pub struct StaticState {
    /// ξ0 [m].
    pub xi0_m: f64,
    /// ξ1 [rad].
    pub xi1_rad: f64,
    /// ξ3 [m].
    pub xi3_m: f64,
    /// Δ_A [m].
    pub ground_compression_a_m: f64,
    /// Δ_D [m].
    pub ground_compression_d_m: f64,
}

/// The first loss of contact under a support.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct LiftOff {
    /// Time [s].
    pub time_s: f64,
    /// Which support: "A" or "D".
    pub support: &'static str,
}

/// The summary of a launch; its JSON keys are a stable interface.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Summary {
    /// Model simulated.
    pub model: &'static str,
    /// Thrust used.
    pub thrust: String,
    /// Rocket mass [kg].
    pub rocket_mass_kg: f64,
    /// Time the rocket starts to slide [s].
    pub release_time_s: Option<f64>,
    /// Time the rocket leaves the ramp (ξ2 = l10) [s].
    pub exit_time_s: Option<f64>,
    /// ξ̇2 at exit [m/s].
    pub exit_speed_m_s: Option<f64>,
    /// ξ3 at exit [m].
    pub tip_deflection_at_exit_m: Option<f64>,
    /// ξ̇3 at exit [m/s].
    pub tip_velocity_at_exit_m_s: Option<f64>,
    /// Smallest Δ_A [m].
    pub min_ground_compression_a_m: f64,
    /// When it occurs [s].
    pub min_ground_compression_a_time_s: f64,
    /// Smallest Δ_D [m].
    pub min_ground_compression_d_m: f64,
    /// When it occurs [s].
    pub min_ground_compression_d_time_s: f64,
    /// Largest |ξ3| [m].
    pub max_abs_tip_deflection_m: f64,
    /// When it occurs [s].
    pub max_abs_tip_deflection_time_s: f64,
    /// Both supports in contact throughout.
    pub stable: bool,
    /// |ξ3| within the allowable tip deflection throughout.
    pub ramp_within_allowable: bool,
    /// ξ̇3 ≥ 0 at exit.
    pub tip_rising_at_exit: bool,
    /// The resting state.
    #[serde(rename = "static")]
    pub static_state: StaticState,
    /// First lift-off, if any.
    pub lift_off: Option<LiftOff>,
    /// Results after this time [s] are outside the model (after lift-off).
    pub outside_model_after_s: Option<f64>,
    /// What ended the launch: "exit" or "lift-off".
    pub ended_by: &'static str,
    /// Times at which ξ3 changes sign [s].
    pub tip_deflection_sign_changes_s: Vec<f64>,
    /// Whether the thrust fit went negative before the end and was clamped to zero.
    pub thrust_clamped: bool,
    /// Integrator work.
    pub counters: Counters,
}

impl Summary {
    /// A summary at the resting state, to be completed by the launch.
    pub fn new(
        model: ModelKind,
        l: &Launcher,
        thrust: &Thrust,
        q: [f64; 4],
        da: f64,
        dd: f64,
    ) -> Summary {
        Summary {
            model: model.name(),
            thrust: thrust.describe(),
            rocket_mass_kg: l.rocket_mass,
            release_time_s: None,
            exit_time_s: None,
            exit_speed_m_s: None,
            tip_deflection_at_exit_m: None,
            tip_velocity_at_exit_m_s: None,
            min_ground_compression_a_m: da,
            min_ground_compression_a_time_s: 0.0,
            min_ground_compression_d_m: dd,
            min_ground_compression_d_time_s: 0.0,
            max_abs_tip_deflection_m: q[3].abs(),
            max_abs_tip_deflection_time_s: 0.0,
            stable: true,
            ramp_within_allowable: true,
            tip_rising_at_exit: false,
            static_state: StaticState {
                xi0_m: q[0],
                xi1_rad: q[1],
                xi3_m: q[3],
                ground_compression_a_m: da,
                ground_compression_d_m: dd,
            },
            lift_off: None,
            outside_model_after_s: None,
            ended_by: "exit",
            tip_deflection_sign_changes_s: vec![],
            thrust_clamped: false,
            counters: Counters::default(),
        }
    }

    /// Record the exit.
    pub fn finish_at_exit(&mut self, t: f64, y: &State) {
        self.exit_time_s = Some(t);
        self.exit_speed_m_s = Some(y[6]);
        self.tip_deflection_at_exit_m = Some(y[3]);
        self.tip_velocity_at_exit_m_s = Some(y[7]);
        self.tip_rising_at_exit = y[7] >= 0.0;
        self.ended_by = "exit";
    }

    /// Record a launch ended at lift-off.
    pub fn finish_at_lift_off(&mut self) {
        self.ended_by = "lift-off";
    }

    /// Refuse a summary with a non-finite number in it.
    pub fn check_finite(&self) -> Result<(), Error> {
        let values = [
            self.min_ground_compression_a_m,
            self.min_ground_compression_d_m,
            self.max_abs_tip_deflection_m,
            self.static_state.xi0_m,
            self.static_state.xi1_rad,
            self.static_state.xi3_m,
        ];
        let optional = [
            self.release_time_s,
            self.exit_time_s,
            self.exit_speed_m_s,
            self.tip_deflection_at_exit_m,
            self.tip_velocity_at_exit_m_s,
        ];
        if values
            .iter()
            .chain(optional.iter().flatten())
            .all(|v| v.is_finite())
        {
            Ok(())
        } else {
            Err(Error::Integration {
                time: self.exit_time_s.unwrap_or(f64::NAN),
                reason: "the result holds a non-finite number".into(),
            })
        }
    }
}

/// A running extreme: value and the time it occurs.
#[derive(Clone, Copy, Debug)]
struct Extreme {
    value: f64,
    time: f64,
}

impl Extreme {
    fn offer_min(&mut self, value: f64, time: f64) {
        if value < self.value {
            *self = Extreme { value, time };
        }
    }
    fn offer_max(&mut self, value: f64, time: f64) {
        if value > self.value {
            *self = Extreme { value, time };
        }
    }
}

/// The extremes and non-terminal events of a launch, gathered step by step.
pub struct Extremes {
    min_a: Extreme,
    min_d: Extreme,
    max_tip: Extreme,
    /// The first lift-off, once found.
    pub lift_off: Option<LiftOff>,
    sign_changes: Vec<f64>,
}

impl Extremes {
    /// Start at the resting state.
    pub fn new(y: &State, da: f64, dd: f64) -> Extremes {
        Extremes {
            min_a: Extreme {
                value: da,
                time: 0.0,
            },
            min_d: Extreme {
                value: dd,
                time: 0.0,
            },
            max_tip: Extreme {
                value: y[3].abs(),
                time: 0.0,
            },
            lift_off: if da < 0.0 || dd < 0.0 {
                Some(LiftOff {
                    time_s: 0.0,
                    support: if da < 0.0 { "A" } else { "D" },
                })
            } else {
                None
            },
            sign_changes: vec![],
        }
    }

    /// Scan the part [x0, s_end] of a step (s = √t).
    pub fn scan(&mut self, step: &Step<8>, s_end: f64, eq: &Equations, tol: f64) {
        let y_end = step.at(s_end);
        let t_of = |s: f64| s * s;
        let q = |y: &State| [y[0], y[1], y[2], y[3]];
        let dq = |y: &State| [y[4], y[5], y[6], y[7]];
        // Δ is linear in q, so dΔ/dt is Δ evaluated at q̇.
        let delta = |y: &State, i: usize| {
            let (a, d) = eq.ground_compression(&q(y));
            if i == 0 {
                a
            } else {
                d
            }
        };
        let delta_rate = |y: &State, i: usize| {
            let (a, d) = eq.ground_compression(&dq(y));
            if i == 0 {
                a
            } else {
                d
            }
        };
        for i in 0..2 {
            let (v0, v1) = (delta(&step.y0, i), delta(&y_end, i));
            let support = if i == 0 { "A" } else { "D" };
            if self.lift_off.is_none() && v0 >= 0.0 && v1 < 0.0 {
                let s = locate(step, |_, y| delta(y, i), v0, (s_end, v1), tol);
                self.lift_off = Some(LiftOff {
                    time_s: t_of(s),
                    support,
                });
            }
            let extreme = if i == 0 {
                &mut self.min_a
            } else {
                &mut self.min_d
            };
            extreme.offer_min(v1, t_of(s_end));
            let (r0, r1) = (delta_rate(&step.y0, i), delta_rate(&y_end, i));
            if r0 < 0.0 && r1 >= 0.0 {
                let s = locate(step, |_, y| delta_rate(y, i), r0, (s_end, r1), tol);
                extreme.offer_min(delta(&step.at(s), i), t_of(s));
            }
        }
        let (x0, x1) = (step.y0[3], y_end[3]);
        if (x0 < 0.0) != (x1 < 0.0) && x0 != 0.0 {
            self.sign_changes
                .push(t_of(locate(step, |_, y| y[3], x0, (s_end, x1), tol)));
        }
        self.max_tip.offer_max(x1.abs(), t_of(s_end));
        let (v0, v1) = (step.y0[7], y_end[7]);
        if (v0 < 0.0) != (v1 < 0.0) && v0 != 0.0 {
            let s = locate(step, |_, y| y[7], v0, (s_end, v1), tol);
            self.max_tip.offer_max(step.at(s)[3].abs(), t_of(s));
        }
    }

    /// Write the extremes and the verdicts into the summary.
    pub fn write_into(&self, s: &mut Summary, allowable_tip_deflection: f64) {
        s.min_ground_compression_a_m = self.min_a.value;
        s.min_ground_compression_a_time_s = self.min_a.time;
        s.min_ground_compression_d_m = self.min_d.value;
        s.min_ground_compression_d_time_s = self.min_d.time;
        s.max_abs_tip_deflection_m = self.max_tip.value;
        s.max_abs_tip_deflection_time_s = self.max_tip.time;
        s.lift_off = self.lift_off;
        s.outside_model_after_s = self.lift_off.map(|l| l.time_s);
        s.stable = self.lift_off.is_none() && self.min_a.value >= 0.0 && self.min_d.value >= 0.0;
        s.ramp_within_allowable = self.max_tip.value <= allowable_tip_deflection;
        s.tip_deflection_sign_changes_s = self.sign_changes.clone();
    }
}
