//! The scalar type the generated equations are written in. Only what the emitted code and
//! the integrator use; generic so that another scalar (dual numbers, SIMD lanes) can be
//! added without touching the generated files. Uses only `std`: `launcher-derive -- stats`
//! compiles a generated file against it alone.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A real number.
pub trait Real:
    Copy
    + std::fmt::Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A constant.
    fn c(x: f64) -> Self;
    /// sin x.
    fn sin(self) -> Self;
    /// cos x.
    fn cos(self) -> Self;
    /// (sin x, cos x) at once.
    fn sin_cos(self) -> (Self, Self);
    /// √x.
    fn sqrt(self) -> Self;
    /// eˣ.
    fn exp(self) -> Self;
    /// ln x.
    fn ln(self) -> Self;
    /// 1/x.
    fn recip(self) -> Self;
    /// xⁿ.
    fn powi(self, n: i32) -> Self;
    /// The larger of two values.
    fn max(self, other: Self) -> Self;
    /// 1 where x > 0, else 0 (the step of a positive part).
    fn step(self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline(always)]
    fn recip(self) -> Self {
        1.0 / self
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline(always)]
    fn step(self) -> Self {
        if self > 0.0 {
            1.0
        } else {
            0.0
        }
    }
}
