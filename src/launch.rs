//! One launch: the static state, the hold on the ramp, the release, the slide and the exit,
//! with every event located on the integrator's dense output.
//!
//! The independent variable is s = √t. The paper's thrust fits contain √t, whose slope is
//! infinite at t = 0; in s they are polynomials and the equations are smooth, so the start
//! costs a handful of steps instead of thousands (dy/ds = 2s · dy/dt).

use std::cell::Cell;

use nalgebra::{Matrix3, SVector, Vector3};

use crate::criteria::{Extremes, Summary};
use crate::equations::{Equations, ModelKind};
use crate::equilibrium::static_state;
use crate::error::Error;
use crate::integrator::{locate, Counters, Dopri5, Options};
use crate::parameters::Launcher;
use crate::spd;
use crate::thrust::Thrust;

/// The state [ξ0, ξ1, ξ2, ξ3, ξ̇0, ξ̇1, ξ̇2, ξ̇3].
pub type State = SVector<f64, 8>;

/// What to do once a support lifts off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum AfterLiftOff {
    /// End the launch at lift-off.
    Stop,
    /// Go on to the exit; results past lift-off are outside the model (the linear ground
    /// springs pull the launcher down, which real ground cannot do).
    Continue,
}

/// How to simulate.
#[derive(Clone, Debug)]
pub struct Settings {
    /// Which model.
    pub model: ModelKind,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    pub atol: f64,
    /// Time step of the recorded series [s]; none records no series.
    pub output_step: Option<f64>,
    /// The launch is abandoned if the rocket has not left the ramp by then [s].
    pub t_max: f64,
    /// Behaviour at lift-off.
    pub after_lift_off: AfterLiftOff,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            model: ModelKind::Paper,
            // Exit time to ~1e-12 relative, extremes to ~1e-9 (see tests/physics.rs).
            rtol: 1e-9,
            atol: 1e-11,
            output_step: None,
            t_max: 5.0,
            after_lift_off: AfterLiftOff::Continue,
        }
    }
}

/// One recorded instant.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Sample {
    /// Time [s].
    pub t: f64,
    /// [ξ0, ξ1, ξ2, ξ3].
    pub q: [f64; 4],
    /// [ξ̇0, ξ̇1, ξ̇2, ξ̇3].
    pub dq: [f64; 4],
    /// Ground compression under A [m].
    pub delta_a: f64,
    /// Ground compression under D [m].
    pub delta_d: f64,
    /// Thrust [N].
    pub thrust: f64,
}

/// A simulated launch.
#[derive(Clone, Debug)]
pub struct Launch {
    /// The summary and verdicts.
    pub summary: Summary,
    /// The time series, if one was asked for.
    pub series: Vec<Sample>,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Mode {
    /// Rocket held at ξ2 = 0; released when the thrust overcomes weight and friction.
    Held,
    /// Rocket held again after sliding back; released when its free acceleration is positive.
    HeldAgain,
    /// Rocket sliding: all four equations, friction on.
    Sliding,
}

/// The per-launch context: prepared equations and the quantities the events need.
struct Context<'a> {
    eq: Equations,
    thrust: &'a Thrust,
    rocket_weight: f64,
    friction: f64,
    alpha: f64,
    ramp_length: f64,
    /// Set to the time at which M was found not positive definite.
    singular: Cell<Option<f64>>,
}

impl Context<'_> {
    /// dy/dt in a mode, with the thrust at t = s².
    #[inline]
    fn rate(&self, s: f64, y: &State, mode: Mode) -> State {
        let q = [y[0], y[1], y[2], y[3]];
        let dq = [y[4], y[5], y[6], y[7]];
        let force = self.thrust.at_sqrt_time(s);
        let sliding = if mode == Mode::Sliding { 1.0 } else { 0.0 };
        let (m, f) = self.eq.dynamics(&q, &dq, &[force, sliding]);
        let mut out = State::zeros();
        out[0] = dq[0];
        out[1] = dq[1];
        out[2] = dq[2];
        out[3] = dq[3];
        let acc = if mode == Mode::Sliding {
            spd::solve(&m, &f)
        } else {
            const FREE: [usize; 3] = [0, 1, 3];
            let m3 = Matrix3::from_fn(|i, j| m[(FREE[i], FREE[j])]);
            let f3 = Vector3::from_fn(|i, _| f[FREE[i]]);
            spd::solve(&m3, &f3).map(|a| nalgebra::Vector4::new(a[0], a[1], 0.0, a[2]))
        };
        match acc {
            Some(a) => {
                for i in 0..4 {
                    out[4 + i] = a[i];
                }
            }
            None => {
                if self.singular.get().is_none() {
                    self.singular.set(Some(s * s));
                }
                out.fill(f64::NAN);
            }
        }
        out
    }

    /// The free acceleration of the rocket along the ramp, as if it were sliding.
    fn free_rocket_acceleration(&self, s: f64, y: &State) -> f64 {
        self.rate(s, y, Mode::Sliding)[6]
    }

    /// F_p − G5(sin β + μ cos β): positive once the thrust can move the rocket.
    fn release_margin(&self, s: f64, y: &State) -> f64 {
        let beta = self.alpha - y[1];
        self.thrust.at_sqrt_time(s) - self.rocket_weight * (beta.sin() + self.friction * beta.cos())
    }
}

fn q_of(y: &State) -> [f64; 4] {
    [y[0], y[1], y[2], y[3]]
}

/// Simulate one launch.
pub fn simulate(
    launcher: &Launcher,
    thrust: &Thrust,
    settings: &Settings,
) -> Result<Launch, Error> {
    if !(settings.rtol > 0.0 && settings.rtol < 1.0) {
        return Err(Error::Usage(format!(
            "rtol must lie in (0, 1), got {}",
            settings.rtol
        )));
    }
    if !(settings.atol > 0.0 && settings.atol.is_finite()) {
        return Err(Error::Usage(format!(
            "atol must be positive, got {}",
            settings.atol
        )));
    }
    if let Some(dt) = settings.output_step {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(Error::Usage(format!(
                "the output step must be positive, got {dt}"
            )));
        }
    }
    let ctx = Context {
        eq: Equations::new(settings.model, launcher),
        thrust,
        rocket_weight: launcher.rocket_mass * launcher.gravity,
        friction: launcher.friction,
        alpha: launcher.elevation_deg.to_radians(),
        ramp_length: launcher.ramp_length,
        singular: Cell::new(None),
    };
    let q0 = static_state(&ctx.eq)?;
    let mut y = State::zeros();
    for i in 0..4 {
        y[i] = q0[i];
    }
    let (da0, dd0) = ctx.eq.ground_compression(&q0);
    let mut summary = Summary::new(settings.model, launcher, thrust, q0, da0, dd0);
    let mut extremes = Extremes::new(&y, da0, dd0);
    let mut series = vec![];
    let mut next_output = 0usize;
    let record = |series: &mut Vec<Sample>, t: f64, y: &State| {
        let q = q_of(y);
        let (delta_a, delta_d) = ctx.eq.ground_compression(&q);
        series.push(Sample {
            t,
            q,
            dq: [y[4], y[5], y[6], y[7]],
            delta_a,
            delta_d,
            thrust: thrust.at(t),
        });
    };
    let s_max = settings.t_max.sqrt();
    let options = Options {
        rtol: settings.rtol,
        atol: settings.atol,
        max_step: 0.02,
        max_steps: 200_000,
    };
    let event_tol = 1e-15;
    let mut counters = Counters::default();
    let mut mode = Mode::Held;
    let mut s = 0.0;
    // A thrust that already overcomes weight and friction at ignition releases at once.
    if ctx.release_margin(0.0, &y) >= 0.0 {
        mode = Mode::Sliding;
        summary.release_time_s = Some(0.0);
    }

    'segments: loop {
        let mut integrator = {
            let ctx = &ctx;
            let f = move |s: f64, y: &State| ctx.rate(s, y, mode) * (2.0 * s);
            Dopri5::new(f, s, y, s_max, options).map_err(|e| Error::Integration {
                time: s * s,
                reason: e.to_string(),
            })?
        };
        loop {
            let step = match integrator.step(s_max) {
                Ok(step) => step,
                Err(e) => {
                    let reason = match ctx.singular.get() {
                        Some(t) => {
                            format!("the mass matrix is not positive definite at t = {t:.9} s")
                        }
                        None => e.to_string(),
                    };
                    return Err(Error::Integration {
                        time: integrator.x().powi(2),
                        reason,
                    });
                }
            };
            // The first event that ends this segment: the exit, or a change of mode.
            let ending = match mode {
                Mode::Sliding if step.y1[2] >= ctx.ramp_length => {
                    let exit = |y: &State| y[2] - ctx.ramp_length;
                    let s_exit = locate(
                        &step,
                        |_, y| exit(y),
                        exit(&step.y0),
                        (step.x1, exit(&step.y1)),
                        event_tol,
                    );
                    Some((s_exit, true))
                }
                // The rocket cannot slide back behind the pivot.
                Mode::Sliding if step.y1[2] < 0.0 => Some((
                    locate(
                        &step,
                        |_, y| y[2],
                        step.y0[2],
                        (step.x1, step.y1[2]),
                        event_tol,
                    ),
                    false,
                )),
                Mode::Sliding => None,
                Mode::Held | Mode::HeldAgain => {
                    // Held first by the thrust balance; after sliding back, by the free acceleration.
                    let g = |s: f64, y: &State| match mode {
                        Mode::Held => ctx.release_margin(s, y),
                        _ => ctx.free_rocket_acceleration(s, y),
                    };
                    let (g0, g1) = (g(step.x0, &step.y0), g(step.x1, &step.y1));
                    (g0 < 0.0 && g1 >= 0.0)
                        .then(|| (locate(&step, g, g0, (step.x1, g1), event_tol), false))
                }
            };
            let s_end = ending.map_or(step.x1, |e| e.0);
            // Samples of the series up to the end of this part of the step.
            if let Some(dt) = settings.output_step {
                while (next_output as f64 * dt).sqrt() <= s_end {
                    let t = next_output as f64 * dt;
                    record(&mut series, t, &step.at(t.sqrt()));
                    next_output += 1;
                }
            }
            // Non-terminal events: sign changes of ξ3, extremes of Δ and ξ3, lift-off.
            extremes.scan(&step, s_end, &ctx.eq, event_tol);
            if extremes.lift_off.is_some() && settings.after_lift_off == AfterLiftOff::Stop {
                summary.finish_at_lift_off();
                counters = add(counters, integrator.counters);
                break 'segments;
            }
            if let Some((s_event, is_exit)) = ending {
                let y_event = step.at(s_event);
                counters = add(counters, integrator.counters);
                if is_exit {
                    let t_exit = s_event * s_event;
                    if settings.output_step.is_some() && series.last().is_none_or(|p| p.t < t_exit)
                    {
                        record(&mut series, t_exit, &y_event);
                    }
                    summary.finish_at_exit(t_exit, &y_event);
                    break 'segments;
                }
                y = y_event;
                s = s_event;
                mode = match mode {
                    Mode::Held | Mode::HeldAgain => {
                        if summary.release_time_s.is_none() {
                            summary.release_time_s = Some(s_event * s_event);
                        }
                        Mode::Sliding
                    }
                    Mode::Sliding => {
                        y[2] = 0.0;
                        y[6] = 0.0;
                        Mode::HeldAgain
                    }
                };
                continue 'segments;
            }
            if step.x1 >= s_max {
                let reason = if summary.release_time_s.is_none() {
                    "the thrust never overcomes G5(sin β + μ cos β): the rocket is never released"
                        .to_string()
                } else {
                    format!(
                        "the rocket has not left the ramp by t_max = {} s",
                        settings.t_max
                    )
                };
                return Err(Error::Integration {
                    time: settings.t_max,
                    reason,
                });
            }
        }
    }
    extremes.write_into(&mut summary, launcher.allowable_tip_deflection);
    let t_end = summary
        .exit_time_s
        .or(summary.lift_off.map(|l| l.time_s))
        .unwrap_or(0.0);
    summary.thrust_clamped = thrust.clamps_before(t_end);
    summary.counters = counters;
    summary.check_finite()?;
    Ok(Launch { summary, series })
}

fn add(a: Counters, b: Counters) -> Counters {
    Counters {
        accepted: a.accepted + b.accepted,
        rejected: a.rejected + b.rejected,
        evaluations: a.evaluations + b.evaluations,
    }
}
