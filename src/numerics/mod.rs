//! Numerical machinery that knows nothing of launchers: state vectors, the Runge–Kutta
//! integrator with dense output, event location, small linear algebra.

pub mod events;
pub mod integrator;
pub mod linalg;
pub mod vector;
