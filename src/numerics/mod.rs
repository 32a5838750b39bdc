//! Numerical machinery that knows nothing of launchers: state vectors, the Runge–Kutta
//! integrators (DOPRI5, DOP853) with dense output, event location, small linear algebra, roots in a bracket.

pub mod dop853;
pub mod dopri5;
pub mod events;
pub mod integrator;
pub mod linalg;
pub mod roots;
pub mod vector;
