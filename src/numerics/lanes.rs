//! Several f64 values handled as one: `Lanes<L>` is an array whose arithmetic is lane by lane
//! in plain loops, which the compiler turns into SIMD instructions of the width the code is
//! compiled for. [`widest`] picks AVX-512 (8 lanes), AVX2 with FMA (4) or SSE2 (2) at run time,
//! and [`dispatch`] runs a kernel compiled for that width, so that a build needs no
//! `-C target-cpu=native`. sin and cos are evaluated in lanes too (a polynomial after a
//! three-part reduction by π/2), not by a scalar call per lane.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// L values at once.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct Lanes<const L: usize>(pub [f64; L]);

impl<const L: usize> Lanes<L> {
    /// Every lane x.
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Lanes([x; L])
    }

    /// Lane i is f(i).
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        Lanes(std::array::from_fn(f))
    }

    /// f on every lane.
    #[inline(always)]
    pub fn map(self, mut f: impl FnMut(f64) -> f64) -> Self {
        Lanes(std::array::from_fn(|i| f(self.0[i])))
    }

    /// f on every pair of lanes.
    #[inline(always)]
    pub fn zip(self, o: Self, mut f: impl FnMut(f64, f64) -> f64) -> Self {
        Lanes(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }

    /// (sin x, cos x) of every lane, to within 2 units in the last place for |x| < 1e5: x is
    /// reduced to r in [−π/4, π/4] by k·π/2 in three parts (exact for such k), then sin r and
    /// cos r are their Taylor polynomials to degrees 17 and 18 (truncation below 1e-19), and
    /// the quadrant k mod 4 picks the signs and which is which.
    #[inline(always)]
    pub fn sin_cos(self) -> (Self, Self) {
        const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
        // π/2 = P1 + P2 + P3, P1 and P2 of 33 significant bits (k·P1, k·P2 exact).
        const P1: f64 = 1.5707963267341256;
        const P2: f64 = 6.077100506303966e-11;
        const P3: f64 = 2.0222662487959506e-21;
        let mut s = [0.0; L];
        let mut c = [0.0; L];
        for i in 0..L {
            let x = self.0[i];
            let k = (x * TWO_OVER_PI).round();
            let r = ((x - k * P1) - k * P2) - k * P3;
            let r2 = r * r;
            // Horner in r², coefficients ±1/n!.
            let sin_r = r
                * (1.0
                    + r2 * (-1.0 / 6.0
                        + r2 * (1.0 / 120.0
                            + r2 * (-1.0 / 5040.0
                                + r2 * (1.0 / 362880.0
                                    + r2 * (-1.0 / 39916800.0
                                        + r2 * (1.0 / 6227020800.0
                                            + r2 * (-1.0 / 1307674368000.0
                                                + r2 * (1.0 / 355687428096000.0)))))))));
            let cos_r = 1.0
                + r2 * (-0.5
                    + r2 * (1.0 / 24.0
                        + r2 * (-1.0 / 720.0
                            + r2 * (1.0 / 40320.0
                                + r2 * (-1.0 / 3628800.0
                                    + r2 * (1.0 / 479001600.0
                                        + r2 * (-1.0 / 87178291200.0
                                            + r2 * (1.0 / 20922789888000.0
                                                + r2 * (-1.0 / 6402373705728000.0)))))))));
            // The quadrant, as 0..3 (k is a small whole number here).
            let q = (k - 4.0 * (k * 0.25).floor()) as u8;
            let (si, co) = match q {
                0 => (sin_r, cos_r),
                1 => (cos_r, -sin_r),
                2 => (-sin_r, -cos_r),
                _ => (-cos_r, sin_r),
            };
            s[i] = si;
            c[i] = co;
        }
        (Lanes(s), Lanes(c))
    }
}

macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const L: usize> $trait for Lanes<L> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: Self) -> Self {
                Lanes(std::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl<const L: usize> Neg for Lanes<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|x| -x)
    }
}

/// How many lanes the machine's widest vectors hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Width {
    /// SSE2, every x86-64: 2 lanes.
    Sse2,
    /// AVX2 with FMA: 4 lanes.
    Avx2,
    /// AVX-512 (F): 8 lanes.
    Avx512,
}

impl Width {
    /// Lanes per vector.
    pub fn lanes(self) -> usize {
        match self {
            Width::Sse2 => 2,
            Width::Avx2 => 4,
            Width::Avx512 => 8,
        }
    }
}

/// The widest vectors this machine runs, detected at run time.
pub fn widest() -> Width {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return Width::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            return Width::Avx2;
        }
    }
    Width::Sse2
}

/// Code written once for any lane count, run at the width chosen at run time.
pub trait LaneKernel {
    /// What it returns.
    type Output;
    /// The kernel with L lanes; mark it `#[inline(always)]` so that it is compiled inside the
    /// wrapper of its width.
    fn run<const L: usize>(self) -> Self::Output;
}

/// Run `kernel` compiled for `width` (at most the machine's [`widest`]).
pub fn dispatch<K: LaneKernel>(kernel: K, width: Width) -> K::Output {
    let width = match (width, widest()) {
        (Width::Avx512, Width::Avx512) => Width::Avx512,
        (Width::Avx512 | Width::Avx2, Width::Avx512 | Width::Avx2) => Width::Avx2,
        _ => Width::Sse2,
    };
    match width {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the features were detected on this machine just above.
        Width::Avx512 => unsafe { avx512(kernel) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above.
        Width::Avx2 => unsafe { avx2(kernel) },
        _ => kernel.run::<2>(),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
unsafe fn avx512<K: LaneKernel>(kernel: K) -> K::Output {
    kernel.run::<8>()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn avx2<K: LaneKernel>(kernel: K) -> K::Output {
    kernel.run::<4>()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// sin and cos in lanes against the platform's, over the arguments a launcher sees and
    /// far beyond: within 2 ulp of the larger of the value and 1e-16 (near a zero).
    #[test]
    fn sin_cos_match_the_scalar_ones() {
        let mut worst: f64 = 0.0;
        for j in 0..200_000 {
            let x = -100.0 + 200.0 * (j as f64 * 0.618_033_988_749_895).fract();
            let (s, c) = Lanes::<1>([x]).sin_cos();
            let (es, ec) = x.sin_cos();
            for (got, want) in [(s.0[0], es), (c.0[0], ec)] {
                let ulps = (got - want).abs() / (want.abs().max(1e-16) * f64::EPSILON);
                worst = worst.max(ulps);
            }
        }
        assert!(worst <= 2.0, "worst {worst} ulp");
        let (s, c) = Lanes([0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::PI]).sin_cos();
        assert_eq!(s.0[0], 0.0);
        assert!((c.0[1]).abs() < 1e-16 && (s.0[1] - 1.0).abs() < 1e-16);
        assert!((c.0[2] + 1.0).abs() < 1e-16 && s.0[2].abs() < 2e-16);
    }

    struct Sum(Vec<f64>);
    impl LaneKernel for Sum {
        type Output = f64;
        #[inline(always)]
        fn run<const L: usize>(self) -> f64 {
            let mut acc = Lanes::<L>::splat(0.0);
            for chunk in self.0.chunks(L) {
                acc = acc + Lanes::from_fn(|i| chunk.get(i).copied().unwrap_or(0.0));
            }
            acc.0.iter().sum()
        }
    }

    /// Every width gives the same answer, and the machine's widest is detected.
    #[test]
    fn every_width_runs_the_same_kernel() {
        let values: Vec<f64> = (1..=100).map(f64::from).collect();
        for width in [Width::Sse2, Width::Avx2, Width::Avx512] {
            assert_eq!(dispatch(Sum(values.clone()), width), 5050.0);
        }
        assert!(widest().lanes() >= 2);
    }
}
