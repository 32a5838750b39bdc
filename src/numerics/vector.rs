//! The state an integrator advances: anything with vector arithmetic and components, such as
//! a launcher's [`Phase`] (q and q̇ of a model) or a `nalgebra` vector.

use std::ops::{Add, Mul, Sub};

use nalgebra::SVector;

/// A state vector.
pub trait Vector: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<f64, Output = Self> {
    /// Number of components.
    const DIM: usize;
    /// The zero vector.
    fn zero() -> Self;
    /// Component `i`.
    fn get(&self, i: usize) -> f64;
    /// Whether every component is finite.
    fn is_finite(&self) -> bool {
        (0..Self::DIM).all(|i| self.get(i).is_finite())
    }
}

impl<const D: usize> Vector for SVector<f64, D> {
    const DIM: usize = D;
    fn zero() -> Self {
        SVector::zeros()
    }
    #[inline(always)]
    fn get(&self, i: usize) -> f64 {
        self[i]
    }
}

/// Coordinates and velocities of a model with N coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase<const N: usize> {
    /// q.
    pub q: [f64; N],
    /// q̇.
    pub v: [f64; N],
}

impl<const N: usize> Add for Phase<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Phase {
            q: std::array::from_fn(|i| self.q[i] + o.q[i]),
            v: std::array::from_fn(|i| self.v[i] + o.v[i]),
        }
    }
}

impl<const N: usize> Sub for Phase<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Phase {
            q: std::array::from_fn(|i| self.q[i] - o.q[i]),
            v: std::array::from_fn(|i| self.v[i] - o.v[i]),
        }
    }
}

impl<const N: usize> Mul<f64> for Phase<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, k: f64) -> Self {
        Phase {
            q: std::array::from_fn(|i| self.q[i] * k),
            v: std::array::from_fn(|i| self.v[i] * k),
        }
    }
}

impl<const N: usize> Vector for Phase<N> {
    const DIM: usize = 2 * N;
    fn zero() -> Self {
        Phase {
            q: [0.0; N],
            v: [0.0; N],
        }
    }
    #[inline(always)]
    fn get(&self, i: usize) -> f64 {
        if i < N {
            self.q[i]
        } else {
            self.v[i - N]
        }
    }
}
