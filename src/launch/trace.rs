//! What a launch leaves behind for its sensitivities: the resting state, every accepted step
//! with its stages, every event with the partial step that reached it and the mode after it,
//! and where each extreme was reached. Replaying it with the variational equations gives the
//! derivatives of the same discrete solution (`sensitivity.rs`).

use super::context::{Event, Mode};
use super::extremes::Watch;
use crate::numerics::integrator::Step;
use crate::numerics::vector::Phase;

/// One piece of the integration, in order.
#[derive(Clone, Debug)]
pub enum Item<const N: usize> {
    /// A step taken whole.
    Step(Step<Phase<N>>),
    /// A step cut short by an event: the exact step from x0 over h to the event, the state
    /// there (before any reset) and the mode after it.
    Event {
        /// Start of the step.
        x0: f64,
        /// From the start to the event.
        h: f64,
        /// The state at the start.
        y0: Phase<N>,
        /// The stages of the exact step to the event.
        k: [Phase<N>; 6],
        /// The state at the event.
        y: Phase<N>,
        /// Which event.
        event: Event,
        /// The mode after it.
        after: Mode,
        /// Whether it ends the launch.
        ends: bool,
        /// Whether it is the rocket's (first) release.
        releases: bool,
    },
}

/// A launch's trace.
#[derive(Clone, Debug, Default)]
pub struct Trace<const N: usize> {
    /// The resting coordinates.
    pub rest: Option<[f64; N]>,
    /// The mode at ignition.
    pub initial: Option<Mode>,
    /// The integration.
    pub items: Vec<Item<N>>,
    /// The extremes inside the model, with where they were reached.
    pub extremes: Watch,
}
