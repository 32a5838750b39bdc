//! An independent numerical Lagrangian of the launcher models, in plain Rust.
//!
//! It shares nothing with the symbolic derivation: the point positions, shape functions,
//! energies, dissipation and forces of docs/model.md are written out again here, the ramp
//! integrals are done by Gauss–Legendre quadrature on each smooth piece, velocities come from
//! differentiating positions along q + τq̇ with dual numbers, and M and f from nested dual
//! (hyper-dual) numbers. Only the parameter values are shared.
#![allow(dead_code, clippy::needless_range_loop)]

use std::ops::{Add, Div, Mul, Neg, Sub};

use launcher::case::Resolved;

pub mod spatial;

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

/// Gauss–Legendre nodes and weights on [0, 1], 12 points (exact to degree 23).
fn gauss() -> Vec<(f64, f64)> {
    let n = 12;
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

/// ∫_a^b g(λ) dλ by Gauss–Legendre, split at `breaks` inside (a, b) where g has a kink;
/// a and b may carry derivatives.
fn quad<S: Scalar>(a: S, b: S, breaks: &[f64], g: impl Fn(S) -> S) -> S {
    let mut points = vec![a];
    for &x in breaks {
        if x > a.value() && x < b.value() {
            points.push(S::c(x));
        }
    }
    points.push(b);
    let nodes = gauss();
    let mut sum = S::c(0.0);
    for w in points.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        let mut part = S::c(0.0);
        for &(x, weight) in &nodes {
            part = part + S::c(weight) * g(lo + (hi - lo) * S::c(x));
        }
        sum = sum + part * (hi - lo);
    }
    sum
}

/// Which model the numerical Lagrangian states.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Which {
    Paper,
    /// The complete model: with or without the rocket, with this many shape functions.
    Complete {
        rocket: bool,
        modes: usize,
    },
    OneDof,
}

impl Which {
    fn rocket(self) -> bool {
        match self {
            Which::Complete { rocket, .. } => rocket,
            _ => true,
        }
    }
    fn modes(self) -> usize {
        match self {
            Which::Complete { modes, .. } => modes,
            _ => 1,
        }
    }
    /// The model's registry name.
    pub fn name(self) -> String {
        match self {
            Which::Paper => "paper".into(),
            Which::OneDof => "one_dof".into(),
            Which::Complete { rocket, modes } => {
                let base = if rocket { "complete" } else { "complete_free" };
                if modes == 1 {
                    base.into()
                } else {
                    format!("{base}_{modes}")
                }
            }
        }
    }
    /// Number of coordinates.
    pub fn n(self) -> usize {
        match self {
            Which::OneDof => 1,
            w => 2 + usize::from(w.rocket()) + w.modes(),
        }
    }
}

/// Parameter values, read off a resolved case by key.
pub struct P {
    pub g: f64,
    pub m1: f64,
    pub m2: f64,
    pub m3: f64,
    pub m5: f64,
    pub m6: f64,
    pub rho_a: f64,
    pub c: f64,
    pub cs: f64,
    pub l5: f64,
    pub ei: f64,
    pub jr: f64,
    pub jc: f64,
    pub mu: f64,
    pub alpha: f64,
    pub l1: f64,
    pub l2: f64,
    pub l3: f64,
    pub l4: f64,
    pub l6: f64,
    pub l7: f64,
    pub l8: f64,
    pub l9: f64,
    pub l10: f64,
    pub l11: f64,
    pub cd: f64,
    pub csd: f64,
    pub beta_r: f64,
    pub mr: f64,
}

impl P {
    pub fn new(r: &Resolved) -> P {
        let k = |key: &str| r.get(key).unwrap_or(0.0);
        P {
            g: k("gravity"),
            m1: k("chassis_mass"),
            m2: k("turret_mass"),
            m3: k("carriage_mass"),
            m5: k("rocket_mass"),
            m6: k("stabilizer_mass"),
            rho_a: k("ramp_mass_per_length"),
            c: k("ground_stiffness"),
            cs: k("girder_stiffness"),
            l5: k("girder_arm"),
            ei: k("ramp_modulus") * k("ramp_area_moment"),
            jr: k("ramp_rotary_inertia"),
            jc: k("chassis_pitch_inertia"),
            mu: k("friction"),
            alpha: k("elevation_deg").to_radians(),
            l1: k("pivot_x"),
            l2: k("turret_x"),
            l3: k("support_a"),
            l4: k("support_d"),
            l6: k("cm_height"),
            l7: k("pivot_z"),
            l8: k("carriage_z"),
            l9: k("ramp_support"),
            l10: k("ramp_length"),
            l11: k("turret_z"),
            cd: k("ground_damping"),
            csd: k("girder_damping"),
            beta_r: k("ramp_damping"),
            mr: k("riding_mass"),
        }
    }
}

type V2<S> = (S, S);

/// The coordinates by role: heave, pitch, travel (or 0), the ramp's shape amplitudes.
struct Roles<S> {
    x0: S,
    x1: S,
    x2: S,
    ramp: Vec<S>,
}

fn roles<S: Scalar>(q: &[S], which: Which) -> Roles<S> {
    match which {
        Which::OneDof => Roles {
            x0: S::c(0.0),
            x1: S::c(0.0),
            x2: q[0],
            ramp: vec![],
        },
        w if w.rocket() => Roles {
            x0: q[0],
            x1: q[1],
            x2: q[2],
            ramp: q[3..].to_vec(),
        },
        _ => Roles {
            x0: q[0],
            x1: q[1],
            x2: S::c(0.0),
            ramp: q[2..].to_vec(),
        },
    }
}

/// A body point at offset (dx, dz) from C, linearised in ξ1.
fn body<S: Scalar>(p: &P, r: &Roles<S>, dx: f64, dz: f64) -> V2<S> {
    (
        S::c(dx) - S::c(dz) * r.x1,
        S::c(p.l6) + r.x0 + S::c(dz) + S::c(dx) * r.x1,
    )
}

fn legendre<S: Scalar>(k: usize, y: S) -> S {
    let (mut p0, mut p1) = (S::c(1.0), y);
    if k == 0 {
        return p0;
    }
    for n in 1..k {
        let n = n as f64;
        let p2 = (S::c(2.0 * n + 1.0) * y * p1 - S::c(n) * p0) / S::c(n + 1.0);
        p0 = p1;
        p1 = p2;
    }
    p1
}

/// The shape functions at λ: φ1 = (λ² − l9λ)/(l10(l10 − l9)); φ2 = ((λ − l9)₊/(l10 − l9))³ − φ1;
/// φk = s(s − r)(s − 1)P_(k−3)(2s − 1) with s = λ/l10, r = l9/l10.
fn shapes<S: Scalar>(p: &P, lam: S, modes: usize) -> Vec<S> {
    let phi1 = (lam * lam - S::c(p.l9) * lam) / S::c(p.l10 * (p.l10 - p.l9));
    let mut out = vec![phi1];
    if modes >= 2 {
        let plus = if lam.value() > p.l9 {
            (lam - S::c(p.l9)) / S::c(p.l10 - p.l9)
        } else {
            S::c(0.0)
        };
        out.push(plus * plus * plus - phi1);
    }
    let s = lam / S::c(p.l10);
    let r = p.l9 / p.l10;
    for k in 3..=modes {
        out.push(s * (s - S::c(r)) * (s - S::c(1.0)) * legendre(k - 3, S::c(2.0) * s - S::c(1.0)));
    }
    out
}

/// η(λ) = Σ a_k φ_k(λ).
fn eta<S: Scalar>(p: &P, r: &Roles<S>, lam: S) -> S {
    shapes(p, lam, r.ramp.len())
        .iter()
        .zip(&r.ramp)
        .fold(S::c(0.0), |acc, (phi, a)| acc + *phi * *a)
}

/// η′(λ), by a dual number in λ (λ may itself carry derivatives).
fn slope_at<S: Scalar>(p: &P, r: &Roles<S>, lam: S) -> S {
    let x = Dual::var(lam, S::c(1.0));
    shapes(p, x, r.ramp.len())
        .iter()
        .zip(&r.ramp)
        .fold(S::c(0.0), |acc, (phi, a)| acc + phi.eps * *a)
}

/// η″(λ), by nested dual numbers in λ.
fn curvature_at<S: Scalar>(p: &P, r: &Roles<S>, lam: S) -> S {
    let x = Dual {
        re: Dual::var(lam, S::c(1.0)),
        eps: Dual::var(S::c(1.0), S::c(0.0)),
    };
    shapes(p, x, r.ramp.len())
        .iter()
        .zip(&r.ramp)
        .fold(S::c(0.0), |acc, (phi, a)| acc + phi.eps.eps * *a)
}

/// The point of the deflected ramp at length λ: P + λ e + η(λ) n.
fn ramp_point<S: Scalar>(p: &P, r: &Roles<S>, lam: S) -> V2<S> {
    let beta = S::c(p.alpha) - r.x1;
    let (e, n) = ((-beta.cos(), beta.sin()), (beta.sin(), beta.cos()));
    let pivot = body(p, r, p.l1, p.l7);
    let eta = eta(p, r, lam);
    (
        pivot.0 + lam * e.0 + eta * n.0,
        pivot.1 + lam * e.1 + eta * n.1,
    )
}

/// The rocket S = P + ξ2 e + η(ξ2) n; for the rigid model S = ξ2 e(α).
fn rocket<S: Scalar>(p: &P, r: &Roles<S>, which: Which) -> V2<S> {
    if which == Which::OneDof {
        let a = S::c(p.alpha);
        return (-(a.cos()) * r.x2, a.sin() * r.x2);
    }
    ramp_point(p, r, r.x2)
}

/// Kinetic energy, velocities by differentiating positions along q + τ q̇.
pub fn kinetic<S: Scalar>(p: &P, q: &[S], v: &[S], which: Which) -> S {
    let qt: Vec<Dual<S>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let rt = roles(&qt, which);
    let speed2 = |x: V2<Dual<S>>| x.0.eps * x.0.eps + x.1.eps * x.1.eps;
    let half = S::c(0.5);
    let mut t = if which.rocket() {
        half * S::c(p.m5) * speed2(rocket(p, &rt, which))
    } else {
        S::c(0.0)
    };
    if which == Which::OneDof {
        return t;
    }
    for (m, dx, dz) in [
        (p.m1, 0.0, 0.0),
        (p.m6, p.l3, 0.0),
        (p.m6, -p.l4, 0.0),
        (p.m2, p.l2, p.l11),
        (p.m3, p.l2, p.l8),
    ] {
        t = t + half * S::c(m) * speed2(body(p, &rt, dx, dz));
    }
    let x1_rate = roles(v, which).x1;
    if let Which::Complete { .. } = which {
        // Every point of the deflected ramp, the chassis' pitch inertia, the riding rockets.
        let ramp = quad(S::c(0.0), S::c(p.l10), &[p.l9], |lam| {
            speed2(ramp_point(p, &rt, Dual::var(lam, S::c(0.0))))
        });
        t = t + half * S::c(p.rho_a) * ramp + half * S::c(p.jc) * x1_rate * x1_rate;
        return t + half * S::c(p.mr) * speed2(body(p, &rt, p.l1, p.l7));
    }
    let ramp = quad(S::c(0.0), S::c(p.l10), &[], |lam| {
        let eta_dot = eta(p, &rt, Dual::var(lam, S::c(0.0))).eps;
        eta_dot * eta_dot
    });
    t + half * S::c(p.rho_a) * ramp + half * S::c(p.jr) * x1_rate * x1_rate
}

/// Potential energy (6)–(20), the ramp integrals by quadrature; `u` = [thrust, sliding,
/// contact A, contact D].
pub fn potential<S: Scalar>(p: &P, q: &[S], which: Which, u: &[f64]) -> S {
    let g5 = p.m5 * p.g;
    let r = roles(q, which);
    if which == Which::OneDof {
        return S::c(g5) * rocket(p, &r, which).1;
    }
    let sliding = u.get(1).copied().unwrap_or(0.0);
    let (ua, ud) = (
        u.get(2).copied().unwrap_or(1.0),
        u.get(3).copied().unwrap_or(1.0),
    );
    let c = S::c;
    let (x0, x1, x2) = (r.x0, r.x1, r.x2);
    let ep1 = c(0.5 * p.c)
        * (c(ua) * (x0 + c(p.l3) * x1) * (x0 + c(p.l3) * x1)
            + c(ud) * (x0 - c(p.l4) * x1) * (x0 - c(p.l4) * x1));
    let ep2 = c(p.m1 * p.g) * (c(p.l6) + x0);
    let ep3 = c(0.5 * p.cs * p.l5 * p.l5) * x1 * x1;
    let ep4 = c(p.m6 * p.g) * (c(2.0) * (c(p.l6) + x0) + c(p.l3 - p.l4) * x1);
    let ep5 = c(p.m2 * p.g) * (c(p.l6) + x0 + c(p.l2) * x1 + c(p.l11));
    let ep6 = c(p.m3 * p.g) * (c(p.l6 + p.l8) + x0 + c(p.l2) * x1);
    let beta = c(p.alpha) - x1;
    let q4 = p.rho_a * p.g;
    let ep71 = c(0.5 * p.ei)
        * quad(c(0.0), c(p.l10), &[p.l9], |l: S| {
            let k = curvature_at(p, &r, l);
            k * k
        });
    let slope = |l: S| slope_at(p, &r, l);
    let n1 = |l: S| c(q4) * beta.sin() * (c(p.l10) - l);
    let ep8 = if which.rocket() {
        c(g5) * rocket(p, &r, which).1
    } else {
        c(0.0)
    };
    if let Which::Complete {
        rocket: has_rocket, ..
    } = which
    {
        // Ramp weight over the deflected ramp; compression softening less the friction
        // tension below the rocket; the riding rockets at the pivot.
        let ep9 = c(q4) * quad(c(0.0), c(p.l10), &[p.l9], |l| ramp_point(p, &r, l).1);
        let mut ep72 = -quad(c(0.0), c(p.l10), &[p.l9], |l| {
            c(0.5) * n1(l) * slope(l) * slope(l)
        });
        if has_rocket {
            ep72 = ep72
                + c(sliding * p.mu * g5)
                    * beta.cos()
                    * quad(c(0.0), x2, &[p.l9], |l| c(0.5) * slope(l) * slope(l));
        }
        let ep10 = c(p.mr * p.g) * body(p, &r, p.l1, p.l7).1;
        return ep1 + ep2 + ep3 + ep4 + ep5 + ep6 + ep71 + ep72 + ep8 + ep9 + ep10;
    }
    let n2 = |l: S| n1(l) + c(g5 * p.mu) * beta.cos() + c(g5) * beta.sin();
    let ep72 = quad(c(0.0), x2, &[], |l| c(0.5) * n2(l) * slope(l) * slope(l))
        + quad(x2, c(p.l10), &[], |l| c(0.5) * n1(l) * slope(l) * slope(l));
    let g4 = q4 * p.l10;
    let fk = (c(g5) * x2 + c(0.5 * g4 * p.l10)) * beta.cos() / c(p.l9);
    let ft1 = |l: S| c(q4) * (c(p.l10) - l) * beta.cos();
    let ft2 = |l: S| (c(q4) * (c(p.l10) - l) + c(g5)) * beta.cos();
    let ft3 = |l: S| ft2(l) - fk;
    let ft4 = |l: S| ft1(l) - fk;
    let x3 = r.ramp[0];
    let w = |l: S| x3 * (l - c(p.l9)) / c(p.l10 * (p.l10 - p.l9)) * c(0.5); // (η/λ)/2
    let ep73 = if x2.value() <= p.l9 {
        quad(c(0.0), x2, &[], |l| ft3(l) * w(l))
            + quad(x2, c(p.l9), &[], |l| ft4(l) * w(l))
            + quad(c(p.l9), c(p.l10), &[], |l| ft1(l) * w(l))
    } else {
        quad(c(0.0), c(p.l9), &[], |l| ft3(l) * w(l))
            + quad(c(p.l9), x2, &[], |l| ft2(l) * w(l))
            + quad(x2, c(p.l10), &[], |l| ft1(l) * w(l))
    };
    ep1 + ep2 + ep3 + ep4 + ep5 + ep6 + ep71 + ep72 + ep73 + ep8
}

/// The Rayleigh dissipation function of the complete model.
pub fn dissipation(p: &P, q: &[f64], v: &[f64], which: Which, u: &[f64]) -> f64 {
    let Which::Complete { .. } = which else {
        return 0.0;
    };
    let (ua, ud) = (
        u.get(2).copied().unwrap_or(1.0),
        u.get(3).copied().unwrap_or(1.0),
    );
    let rv = roles(v, which);
    let (a, d) = (rv.x0 + p.l3 * rv.x1, rv.x0 - p.l4 * rv.x1);
    let ground = 0.5 * p.cd * (ua * a * a + ud * d * d);
    let girder = 0.5 * p.csd * p.l5 * p.l5 * rv.x1 * rv.x1;
    // The curvature of the amplitudes' rates.
    let ramp = quad(0.0, p.l10, &[p.l9], |l: f64| {
        let k = curvature_at(p, &rv, l);
        k * k
    });
    let _ = q;
    ground + girder + 0.5 * p.beta_r * p.ei * ramp
}

/// Q_i of the point forces: thrust along e at S, friction (the paper's on S only; the
/// complete model's as a pair on S and on the ramp's material point under it).
pub fn forces(p: &P, q: &[f64], u: &[f64], which: Which) -> Vec<f64> {
    let n = q.len();
    if !which.rocket() {
        return vec![0.0; n];
    }
    let (thrust, sliding) = (u[0], u[1]);
    let r = roles(q, which);
    let beta = if which == Which::OneDof {
        p.alpha
    } else {
        p.alpha - r.x1
    };
    let friction = sliding * p.mu * p.m5 * p.g * beta.cos();
    let e = (-beta.cos(), beta.sin());
    (0..n)
        .map(|i| {
            let qd: Vec<Dual<f64>> = (0..n)
                .map(|k| Dual::var(q[k], if k == i { 1.0 } else { 0.0 }))
                .collect();
            let rd = roles(&qd, which);
            let s = rocket(p, &rd, which);
            let along = e.0 * s.0.eps + e.1 * s.1.eps;
            if let Which::Complete { .. } = which {
                // The ramp's point held at its material coordinate λ = ξ2 while q moves.
                let pt = ramp_point(p, &rd, Dual::var(r.x2, 0.0));
                let ramp_along = e.0 * pt.0.eps + e.1 * pt.1.eps;
                return thrust * along - friction * along + friction * ramp_along;
            }
            (thrust - friction) * along
        })
        .collect()
}

pub type H = Dual<Dual<f64>>;
/// A dual number of plain floats.
pub type D1 = Dual<f64>;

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

/// M and f of M q̈ = f from the numerical Lagrangian.
pub fn mass_and_rhs(
    p: &P,
    q: &[f64],
    v: &[f64],
    u: &[f64],
    which: Which,
) -> (Vec<Vec<f64>>, Vec<f64>) {
    lagrange(
        q,
        v,
        Lagrangian {
            kinetic_h: &|q, v| kinetic(p, q, v, which),
            kinetic_d: &|q, v| kinetic(p, q, v, which),
            potential_d: &|q| potential(p, q, which, u),
            dissipation: &|v| dissipation(p, q, v, which, u),
            forces: forces(p, q, u, which),
        },
    )
}

/// A model's energies at the number types Lagrange's equations need them in, and its
/// generalised forces at the state.
pub struct Lagrangian<'a> {
    /// T in hyper-dual numbers (for ∂²T/∂q̇∂q̇ and ∂²T/∂q̇∂q).
    pub kinetic_h: &'a dyn Fn(&[H], &[H]) -> H,
    /// T in dual numbers (for ∂T/∂q).
    pub kinetic_d: &'a dyn Fn(&[D1], &[D1]) -> D1,
    /// V in dual numbers (for ∂V/∂q).
    pub potential_d: &'a dyn Fn(&[D1]) -> D1,
    /// D at the state's q for the rates given.
    pub dissipation: &'a dyn Fn(&[f64]) -> f64,
    /// Q.
    pub forces: Vec<f64>,
}

/// M and f of M q̈ = f: M = ∂²T/∂q̇², f = Q − ∂D/∂q̇ + ∂T/∂q − ∂V/∂q − (∂²T/∂q̇∂q) q̇.
pub fn lagrange(q: &[f64], v: &[f64], l: Lagrangian) -> (Vec<Vec<f64>>, Vec<f64>) {
    let n = q.len();
    let mut m = vec![vec![0.0; n]; n];
    let mut f = vec![0.0; n];
    for i in 0..n {
        for j in 0..n {
            let vh: Vec<H> = (0..n).map(|k| seed(v[k], k == i, k == j)).collect();
            let qh: Vec<H> = (0..n).map(|k| seed(q[k], false, false)).collect();
            m[i][j] = (l.kinetic_h)(&qh, &vh).eps.eps;
        }
    }
    for i in 0..n {
        let mut convective = 0.0;
        for k in 0..n {
            let vh: Vec<H> = (0..n).map(|m| seed(v[m], m == i, false)).collect();
            let qh: Vec<H> = (0..n).map(|m| seed(q[m], false, m == k)).collect();
            convective += (l.kinetic_h)(&qh, &vh).eps.eps * v[k];
        }
        let qd: Vec<Dual<f64>> = (0..n)
            .map(|m| Dual::var(q[m], if m == i { 1.0 } else { 0.0 }))
            .collect();
        let vd: Vec<Dual<f64>> = v.iter().map(|&x| Dual::var(x, 0.0)).collect();
        let dt_dq = (l.kinetic_d)(&qd, &vd).eps;
        let dv_dq = (l.potential_d)(&qd).eps;
        // −∂D/∂q̇_i by a central difference: D is quadratic in q̇, so it is exact.
        let h = 1e-3;
        let mut up = v.to_vec();
        up[i] += h;
        let mut down = v.to_vec();
        down[i] -= h;
        let dd = ((l.dissipation)(&up) - (l.dissipation)(&down)) / (2.0 * h);
        f[i] = l.forces[i] - dd + dt_dq - dv_dq - convective;
    }
    (m, f)
}

/// T, V and D in plain floating point.
pub fn energies(p: &P, q: &[f64], v: &[f64], u: &[f64], which: Which) -> [f64; 3] {
    [
        kinetic(p, q, v, which),
        potential(p, q, which, u),
        dissipation(p, q, v, which, u),
    ]
}

/// A small deterministic generator, so that a failure names a reproducible state.
pub struct Rng(pub u64);
impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// The vertical momentum Σ m ż of every mass of a launcher model (the ramp by quadrature),
/// velocities by differentiating positions along q + τ q̇.
pub fn vertical_momentum(p: &P, q: &[f64], v: &[f64], which: Which) -> f64 {
    let qt: Vec<Dual<f64>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let rt = roles(&qt, which);
    let mut momentum = chassis_vertical_momentum(p, q, v, which);
    if which.rocket() {
        momentum += p.m5 * rocket(p, &rt, which).1.eps;
    }
    momentum
        + p.mr * body(p, &rt, p.l1, p.l7).1.eps
        + p.rho_a
            * quad(0.0, p.l10, &[p.l9], |lam| {
                ramp_point(p, &rt, Dual::var(lam, 0.0)).1.eps
            })
}

/// The vertical momentum of the chassis alone, what the ramp stands on: the bottom
/// construction, the stabilizers, the top construction and the carriage.
pub fn chassis_vertical_momentum(p: &P, q: &[f64], v: &[f64], which: Which) -> f64 {
    let qt: Vec<Dual<f64>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let rt = roles(&qt, which);
    [
        (p.m1, 0.0, 0.0),
        (p.m6, p.l3, 0.0),
        (p.m6, -p.l4, 0.0),
        (p.m2, p.l2, p.l11),
        (p.m3, p.l2, p.l8),
    ]
    .iter()
    .map(|&(m, dx, dz)| m * body(p, &rt, dx, dz).1.eps)
    .sum()
}

/// ∫_x^l10 (λ − x) Ṙ(λ) dλ, the first moment about the section x of the velocities of the
/// ramp beyond it (its rate, λ fixed, is that of the accelerations: what their inertia
/// bends the ramp by), by quadrature of the independent kinematics.
pub fn ramp_velocity_moment_beyond(
    p: &P,
    q: &[f64],
    v: &[f64],
    which: Which,
    x: f64,
) -> (f64, f64) {
    let qt: Vec<Dual<f64>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let rt = roles(&qt, which);
    let along = |axis: usize| {
        quad(x, p.l10, &[p.l9], |lam| {
            let r = ramp_point(p, &rt, Dual::var(lam, 0.0));
            (lam - x) * if axis == 0 { r.0.eps } else { r.1.eps }
        })
    };
    (along(0), along(1))
}

/// The rocket's velocity Ṡ.
pub fn rocket_velocity(p: &P, q: &[f64], v: &[f64], which: Which) -> (f64, f64) {
    let qt: Vec<Dual<f64>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let rt = roles(&qt, which);
    let s = rocket(p, &rt, which);
    (s.0.eps, s.1.eps)
}
