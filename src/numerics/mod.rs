//! Numerical machinery that knows nothing of launchers: state vectors, the Runge–Kutta
//! integrator with dense output, event location, small linear algebra, roots in a bracket.

pub mod events;
pub mod integrator;
pub mod linalg;
pub mod roots;
pub mod vector;
