//! An independent numerical Lagrangian of the launcher models, in plain Rust.
//!
//! It shares nothing with the symbolic derivation: the point positions and energies of
//! MODEL.md are written out again here, the ramp integrals are done by Gauss–Legendre
//! quadrature, velocities come from differentiating positions along q + τq̇ with dual numbers,
//! and M and f from nested dual (hyper-dual) numbers. Only the parameter values are shared.
#![allow(dead_code)]

use std::ops::{Add, Div, Mul, Neg, Sub};

use launcher::Launcher;

/// A number type the energies can be evaluated in.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn c(x: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn value(self) -> f64;
}

impl Scalar for f64 {
    fn c(x: f64) -> Self {
        x
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn value(self) -> f64 {
        self
    }
}

/// a + b·ε with ε² = 0; nested, it gives mixed second derivatives.
#[derive(Clone, Copy, Debug)]
pub struct Dual<T> {
    pub re: T,
    pub eps: T,
}

impl<T: Scalar> Dual<T> {
    pub fn var(re: T, eps: T) -> Self {
        Dual { re, eps }
    }
}

impl<T: Scalar> Add for Dual<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual {
            re: self.re + o.re,
            eps: self.eps + o.eps,
        }
    }
}
impl<T: Scalar> Sub for Dual<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual {
            re: self.re - o.re,
            eps: self.eps - o.eps,
        }
    }
}
impl<T: Scalar> Mul for Dual<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Dual {
            re: self.re * o.re,
            eps: self.re * o.eps + self.eps * o.re,
        }
    }
}
impl<T: Scalar> Div for Dual<T> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        Dual {
            re: self.re / o.re,
            eps: (self.eps * o.re - self.re * o.eps) / (o.re * o.re),
        }
    }
}
impl<T: Scalar> Neg for Dual<T> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: -self.eps,
        }
    }
}
impl<T: Scalar> Scalar for Dual<T> {
    fn c(x: f64) -> Self {
        Dual {
            re: T::c(x),
            eps: T::c(0.0),
        }
    }
    fn sin(self) -> Self {
        Dual {
            re: self.re.sin(),
            eps: self.eps * self.re.cos(),
        }
    }
    fn cos(self) -> Self {
        Dual {
            re: self.re.cos(),
            eps: -(self.eps * self.re.sin()),
        }
    }
    fn value(self) -> f64 {
        self.re.value()
    }
}

/// Gauss–Legendre nodes and weights on [0, 1], 10 points (exact to degree 19).
fn gauss() -> Vec<(f64, f64)> {
    // Nodes on [-1, 1] by Newton on the Legendre polynomial, then mapped.
    let n = 10;
    let mut out = vec![];
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (x + 1.0), 0.5 * w));
    }
    out
}

/// ∫_a^b g(λ) dλ by Gauss–Legendre; a and b may carry derivatives.
fn quad<S: Scalar>(a: S, b: S, g: impl Fn(S) -> S) -> S {
    let mut sum = S::c(0.0);
    for (x, w) in gauss() {
        sum = sum + S::c(w) * g(a + (b - a) * S::c(x));
    }
    sum * (b - a)
}

/// Which model the numerical Lagrangian states.
#[derive(Clone, Copy, PartialEq)]
pub enum Which {
    Paper,
    Complete,
    OneDof,
}

/// Parameter values, read off a launcher.
pub struct P {
    g: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m5: f64,
    m6: f64,
    rho_a: f64,
    c: f64,
    cs: f64,
    l5: f64,
    ei: f64,
    jr: f64,
    jc: f64,
    mu: f64,
    alpha: f64,
    l1: f64,
    l2: f64,
    l3: f64,
    l4: f64,
    l6: f64,
    l7: f64,
    l8: f64,
    l9: f64,
    l10: f64,
    l11: f64,
}

impl P {
    pub fn new(l: &Launcher) -> P {
        P {
            g: l.gravity,
            m1: l.chassis_mass,
            m2: l.turret_mass,
            m3: l.carriage_mass,
            m5: l.rocket_mass,
            m6: l.stabilizer_mass,
            rho_a: l.ramp_mass_per_length,
            c: l.ground_stiffness,
            cs: l.girder_stiffness,
            l5: l.girder_arm,
            ei: l.ramp_modulus * l.ramp_area_moment,
            jr: l.ramp_rotary_inertia(),
            jc: l.chassis_pitch_inertia(),
            mu: l.friction,
            alpha: l.elevation_deg.to_radians(),
            l1: l.pivot_x,
            l2: l.turret_x,
            l3: l.support_a,
            l4: l.support_d,
            l6: l.cm_height,
            l7: l.pivot_z,
            l8: l.carriage_z,
            l9: l.ramp_support,
            l10: l.ramp_length,
            l11: l.turret_z,
        }
    }
}

type V2<S> = (S, S);

/// A body point at offset (dx, dz) from C, linearised in ξ1.
fn body<S: Scalar>(p: &P, q: &[S; 4], dx: f64, dz: f64) -> V2<S> {
    (
        S::c(dx) - S::c(dz) * q[1],
        S::c(p.l6) + q[0] + S::c(dz) + S::c(dx) * q[1],
    )
}

fn phi<S: Scalar>(p: &P, lam: S) -> S {
    (lam * lam - S::c(p.l9) * lam) / S::c(p.l10 * (p.l10 - p.l9))
}

/// The rocket S = P + ξ2 e + ξ3 φ(ξ2) n; for the rigid model S = ξ2 e(α).
fn rocket<S: Scalar>(p: &P, q: &[S; 4], which: Which) -> V2<S> {
    if which == Which::OneDof {
        let a = S::c(p.alpha);
        return (-(a.cos()) * q[2], a.sin() * q[2]);
    }
    ramp_point(p, q, q[2])
}

/// The point of the deflected ramp at length λ: P + λ e + ξ3 φ(λ) n.
fn ramp_point<S: Scalar>(p: &P, q: &[S; 4], lam: S) -> V2<S> {
    let beta = S::c(p.alpha) - q[1];
    let (e, n) = ((-beta.cos(), beta.sin()), (beta.sin(), beta.cos()));
    let pivot = body(p, q, p.l1, p.l7);
    let eta = q[3] * phi(p, lam);
    (
        pivot.0 + lam * e.0 + eta * n.0,
        pivot.1 + lam * e.1 + eta * n.1,
    )
}

/// Kinetic energy (4), velocities by differentiating positions along q + τ q̇.
pub fn kinetic<S: Scalar>(p: &P, q: &[S; 4], v: &[S; 4], which: Which) -> S {
    let qt: [Dual<S>; 4] = std::array::from_fn(|i| Dual::var(q[i], v[i]));
    let speed2 = |r: V2<Dual<S>>| r.0.eps * r.0.eps + r.1.eps * r.1.eps;
    let half = S::c(0.5);
    let rocket_part = half * S::c(p.m5) * speed2(rocket(p, &qt, which));
    if which == Which::OneDof {
        return rocket_part;
    }
    let mut t = rocket_part;
    for (m, dx, dz) in [
        (p.m1, 0.0, 0.0),
        (p.m6, p.l3, 0.0),
        (p.m6, -p.l4, 0.0),
        (p.m2, p.l2, p.l11),
        (p.m3, p.l2, p.l8),
    ] {
        t = t + half * S::c(m) * speed2(body(p, &qt, dx, dz));
    }
    if which == Which::Complete {
        // Every point of the deflected ramp, and the chassis as a body with pitch inertia.
        let ramp = quad(S::c(0.0), S::c(p.l10), |lam| {
            speed2(ramp_point(p, &qt, Dual::var(lam, S::c(0.0))))
        });
        return t + half * S::c(p.rho_a) * ramp + half * S::c(p.jc) * v[1] * v[1];
    }
    let ramp = quad(S::c(0.0), S::c(p.l10), |lam| {
        let eta_dot = (qt[3] * Dual::var(phi(p, lam), S::c(0.0))).eps;
        eta_dot * eta_dot
    });
    t + half * S::c(p.rho_a) * ramp + half * S::c(p.jr) * v[1] * v[1]
}

/// Potential energy (6)–(20), the ramp integrals by quadrature over MODEL.md's case table.
pub fn potential<S: Scalar>(p: &P, q: &[S; 4], which: Which, sliding: f64) -> S {
    let g5 = p.m5 * p.g;
    if which == Which::OneDof {
        return S::c(g5) * rocket(p, q, which).1;
    }
    let c = S::c;
    let (x0, x1, x2, x3) = (q[0], q[1], q[2], q[3]);
    let ep1 = c(0.5 * p.c)
        * ((x0 + c(p.l3) * x1) * (x0 + c(p.l3) * x1) + (x0 - c(p.l4) * x1) * (x0 - c(p.l4) * x1));
    let ep2 = c(p.m1 * p.g) * (c(p.l6) + x0);
    let ep3 = c(0.5 * p.cs * p.l5 * p.l5) * x1 * x1;
    let ep4 = c(p.m6 * p.g) * (c(2.0) * (c(p.l6) + x0) + c(p.l3 - p.l4) * x1);
    let ep5 = c(p.m2 * p.g) * (c(p.l6) + x0 + c(p.l2) * x1 + c(p.l11));
    let ep6 = c(p.m3 * p.g) * (c(p.l6 + p.l8) + x0 + c(p.l2) * x1);
    let span = p.l10 * (p.l10 - p.l9);
    let eta2 = x3 * c(2.0 / span); // η''
    let eta1 = |lam: S| x3 * (c(2.0) * lam - c(p.l9)) / c(span); // η'
    let ep71 = c(0.5 * p.ei) * quad(c(0.0), c(p.l10), |_| eta2 * eta2);
    let beta = c(p.alpha) - x1;
    let q4 = p.rho_a * p.g;
    let n1 = |lam: S| c(q4) * beta.sin() * (c(p.l10) - lam);
    let n2 = |lam: S| n1(lam) + c(g5 * p.mu) * beta.cos() + c(g5) * beta.sin();
    let ep8 = c(g5) * rocket(p, q, which).1;
    if which == Which::Complete {
        // Ramp weight over the deflected ramp; compression softening less the friction tension.
        let ep9 = c(q4) * quad(c(0.0), c(p.l10), |l| ramp_point(p, q, l).1);
        let below = |l: S| n1(l) - c(sliding * p.mu * g5) * beta.cos();
        let ep72 = -(quad(c(0.0), x2, |l| c(0.5) * below(l) * eta1(l) * eta1(l))
            + quad(x2, c(p.l10), |l| c(0.5) * n1(l) * eta1(l) * eta1(l)));
        return ep1 + ep2 + ep3 + ep4 + ep5 + ep6 + ep71 + ep72 + ep8 + ep9;
    }
    let ep72 = quad(c(0.0), x2, |l| c(0.5) * n2(l) * eta1(l) * eta1(l))
        + quad(x2, c(p.l10), |l| c(0.5) * n1(l) * eta1(l) * eta1(l));
    let g4 = q4 * p.l10;
    let fk = (c(g5) * x2 + c(0.5 * g4 * p.l10)) * beta.cos() / c(p.l9);
    let ft1 = |l: S| c(q4) * (c(p.l10) - l) * beta.cos();
    let ft2 = |l: S| (c(q4) * (c(p.l10) - l) + c(g5)) * beta.cos();
    let ft3 = |l: S| ft2(l) - fk;
    let ft4 = |l: S| ft1(l) - fk;
    let w = |l: S| x3 * (l - c(p.l9)) / c(span) * c(0.5); // (η/λ)/2
    let ep73 = if x2.value() <= p.l9 {
        quad(c(0.0), x2, |l| ft3(l) * w(l))
            + quad(x2, c(p.l9), |l| ft4(l) * w(l))
            + quad(c(p.l9), c(p.l10), |l| ft1(l) * w(l))
    } else {
        quad(c(0.0), c(p.l9), |l| ft3(l) * w(l))
            + quad(c(p.l9), x2, |l| ft2(l) * w(l))
            + quad(x2, c(p.l10), |l| ft1(l) * w(l))
    };
    ep1 + ep2 + ep3 + ep4 + ep5 + ep6 + ep71 + ep72 + ep73 + ep8
}

/// Q_i = (F_p − s μ G5 cos β) e · ∂S/∂ξ_i (21).
pub fn forces(p: &P, q: &[f64; 4], thrust: f64, sliding: f64, which: Which) -> [f64; 4] {
    let beta = if which == Which::OneDof {
        p.alpha
    } else {
        p.alpha - q[1]
    };
    let friction = sliding * p.mu * p.m5 * p.g * beta.cos();
    let e = (-beta.cos(), beta.sin());
    std::array::from_fn(|i| {
        let qd: [Dual<f64>; 4] =
            std::array::from_fn(|k| Dual::var(q[k], if k == i { 1.0 } else { 0.0 }));
        let s = rocket(p, &qd, which);
        let along = e.0 * s.0.eps + e.1 * s.1.eps;
        if which == Which::Complete {
            // Friction as a pair: on the rocket, and opposite on the ramp's material point
            // under it (λ held at ξ2 while q moves).
            let r = ramp_point(p, &qd, Dual::var(q[2], 0.0));
            let ramp_along = e.0 * r.0.eps + e.1 * r.1.eps;
            return thrust * along - friction * along + friction * ramp_along;
        }
        (thrust - friction) * along
    })
}

type H = Dual<Dual<f64>>;

fn seed(x: f64, inner: bool, outer: bool) -> H {
    Dual {
        re: Dual {
            re: x,
            eps: if inner { 1.0 } else { 0.0 },
        },
        eps: Dual {
            re: if outer { 1.0 } else { 0.0 },
            eps: 0.0,
        },
    }
}

/// M and f of M q̈ = f from the numerical Lagrangian, for the coordinates that move.
pub fn mass_and_rhs(
    p: &P,
    q: &[f64; 4],
    v: &[f64; 4],
    u: [f64; 2],
    which: Which,
) -> ([[f64; 4]; 4], [f64; 4]) {
    let mut m = [[0.0; 4]; 4];
    let mut f = [0.0; 4];
    // ∂²T/∂v_i∂v_j and ∂²T/∂v_i∂q_k from hyper-dual evaluations.
    #[allow(clippy::needless_range_loop)]
    for i in 0..4 {
        for j in 0..4 {
            let vh: [H; 4] = std::array::from_fn(|k| seed(v[k], k == i, k == j));
            let qh: [H; 4] = std::array::from_fn(|k| seed(q[k], false, false));
            m[i][j] = kinetic(p, &qh, &vh, which).eps.eps;
        }
    }
    let qf = forces(p, q, u[0], u[1], which);
    for i in 0..4 {
        let mut convective = 0.0;
        for k in 0..4 {
            let vh: [H; 4] = std::array::from_fn(|n| seed(v[n], n == i, false));
            let qh: [H; 4] = std::array::from_fn(|n| seed(q[n], false, n == k));
            convective += kinetic(p, &qh, &vh, which).eps.eps * v[k];
        }
        let qd: [Dual<f64>; 4] =
            std::array::from_fn(|n| Dual::var(q[n], if n == i { 1.0 } else { 0.0 }));
        let vd: [Dual<f64>; 4] = std::array::from_fn(|n| Dual::var(v[n], 0.0));
        let dt_dq = kinetic(p, &qd, &vd, which).eps;
        let dv_dq = potential(p, &qd, which, u[1]).eps;
        f[i] = qf[i] + dt_dq - dv_dq - convective;
    }
    (m, f)
}

/// T and V in plain floating point.
pub fn energies(p: &P, q: &[f64; 4], v: &[f64; 4], which: Which) -> (f64, f64) {
    (kinetic(p, q, v, which), potential(p, q, which, 0.0))
}
