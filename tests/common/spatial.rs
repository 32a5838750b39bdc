//! The spatial launcher's numerical Lagrangian, from its statement (docs/dev/spatial-plan.md)
//! and in the **chassis'** frame, where the derived model works in the turret's: the tilt is a
//! small rotation vector ω of the chassis, the turret's axes x̂_t, ŷ_t are turned by the
//! azimuth, every point and direction is built with cross products. Velocities and every
//! derivative by dual numbers, the pack's integrals by quadrature.

use super::{quad, shapes, Dual, Scalar, P};
use launcher::case::Resolved;

/// The spatial parameters beyond the planar ones, by key.
pub struct Spatial {
    pub planar: P,
    pub b: f64,
    pub j_roll: f64,
    pub j_turret: f64,
    pub k_yaw: f64,
    pub ei_lateral: f64,
    pub azimuth: f64,
    pub tube_y: f64,
    pub tube_z: f64,
    /// Each support's (x, y, stiffness, damping), in the order a_left, a_right, d_left, d_right.
    pub supports: [(f64, f64, f64, f64); 4],
}

/// The supports' names, in the order of `Spatial::supports`.
pub const SUPPORTS: [&str; 4] = ["a_left", "a_right", "d_left", "d_right"];

impl Spatial {
    pub fn new(r: &Resolved) -> Spatial {
        let k = |key: &str| r.get(key).unwrap_or_else(|| panic!("no key {key}"));
        let planar = P::new(r);
        let b = k("support_half_track");
        let supports = SUPPORTS.map(|name| {
            let x = if name.starts_with('a') {
                planar.l3
            } else {
                -planar.l4
            };
            let y = if name.ends_with("left") { b } else { -b };
            (
                x,
                y,
                k(&format!("ground_stiffness_{name}")),
                k(&format!("ground_damping_{name}")),
            )
        });
        Spatial {
            b,
            j_roll: k("chassis_roll_inertia"),
            j_turret: k("turret_yaw_inertia"),
            k_yaw: k("turret_torsion_stiffness"),
            ei_lateral: k("ramp_modulus") * k("ramp_lateral_area_moment"),
            azimuth: k("azimuth_deg").to_radians(),
            tube_y: k("tube_lateral_offset"),
            tube_z: k("tube_vertical_offset"),
            supports,
            planar,
        }
    }
}

type V3<S> = [S; 3];

fn add<S: Scalar>(a: V3<S>, b: V3<S>) -> V3<S> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale<S: Scalar>(k: S, a: V3<S>) -> V3<S> {
    [k * a[0], k * a[1], k * a[2]]
}
fn cross<S: Scalar>(a: V3<S>, b: V3<S>) -> V3<S> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn constant<S: Scalar>(v: [f64; 3]) -> V3<S> {
    v.map(S::c)
}

/// The coordinates by name (the model's order is read from the registry).
pub struct Coordinates<S> {
    heave: S,
    tilt: S,
    travel: S,
    roll: S,
    yaw: S,
    bending: Vec<S>,
    lateral: Vec<S>,
}

impl<S: Scalar> Coordinates<S> {
    /// Sort `q` by the model's coordinate names.
    pub fn of(names: &[&str], q: &[S]) -> Coordinates<S> {
        let mut c = Coordinates {
            heave: S::c(0.0),
            tilt: S::c(0.0),
            travel: S::c(0.0),
            roll: S::c(0.0),
            yaw: S::c(0.0),
            bending: vec![],
            lateral: vec![],
        };
        for (name, x) in names.iter().zip(q) {
            match *name {
                "xi0" => c.heave = *x,
                "xi1" => c.tilt = *x,
                "xi2" => c.travel = *x,
                "roll" => c.roll = *x,
                "yaw" => c.yaw = *x,
                n if n.starts_with("zeta") => c.lateral.push(*x),
                n if n.starts_with("xi") => c.bending.push(*x),
                other => panic!("unknown coordinate {other}"),
            }
        }
        c
    }
}

/// The kinematics at one state.
struct Frame<S> {
    /// The chassis' small rotation vector: (roll, −pitch, 0) in its own axes.
    omega: V3<S>,
    heave: S,
    /// The turret's axes turned by the azimuth.
    xt: V3<S>,
    yt: V3<S>,
    /// The pack's tangent, upper normal and lateral directions.
    e: V3<S>,
    n: V3<S>,
    w: V3<S>,
    pivot: V3<S>,
}

impl<S: Scalar> Frame<S> {
    fn new(s: &Spatial, c: &Coordinates<S>) -> Frame<S> {
        let p = &s.planar;
        let (s0, c0) = s.azimuth.sin_cos();
        let xt = constant([c0, s0, 0.0]);
        let yt = constant([-s0, c0, 0.0]);
        let z = constant([0.0, 0.0, 1.0]);
        // The tilt as the turret sees it, (φ about x̂_t, ξ1 pitching about ŷ_t), in the
        // chassis' axes.
        let omega = add(scale(c.roll, xt), scale(-c.tilt, yt));
        let beta = S::c(p.alpha) - c.tilt;
        let (sb, cb) = (beta.sin(), beta.cos());
        // The directions at elevation β, then rolled about x̂_t and yawed, to first order.
        let turn = |d: V3<S>| {
            add(
                add(d, scale(c.roll, cross(xt, d))),
                scale(c.yaw, cross(z, d)),
            )
        };
        let e = turn(add(scale(-cb, xt), scale(sb, z)));
        let n = turn(add(scale(sb, xt), scale(cb, z)));
        let w = turn(yt);
        let mut frame = Frame {
            omega,
            heave: c.heave,
            xt,
            yt,
            e,
            n,
            w,
            pivot: constant([0.0; 3]),
        };
        let arm = S::c(p.l1 - p.l2);
        let offset = add(
            add(constant([p.l2, 0.0, p.l7]), scale(arm, frame.xt)),
            scale(arm * c.yaw, frame.yt),
        );
        frame.pivot = frame.body(s, offset);
        frame
    }

    /// A point of the launcher at chassis offset r from C, carried by the heave and the
    /// tilt, linearised in the tilt.
    fn body(&self, s: &Spatial, r: V3<S>) -> V3<S> {
        let moved = add(r, cross(self.omega, r));
        [
            moved[0],
            moved[1],
            moved[2] + S::c(s.planar.l6) + self.heave,
        ]
    }

    /// The chassis' pitch (as the planar ξ1) and roll about its own axes.
    fn pitch_roll(&self) -> (S, S) {
        (-self.omega[1], self.omega[0])
    }
}

/// The lateral shape functions: χ1 = s²(3 − s)/2, χk = s²(1 − s) P_(k−2)(2s − 1).
fn lateral_shapes<S: Scalar>(l10: f64, lam: S, n: usize) -> Vec<S> {
    let s = lam / S::c(l10);
    let mut out = vec![s * s * (S::c(3.0) - s) / S::c(2.0)];
    for k in 2..=n {
        out.push(s * s * (S::c(1.0) - s) * super::legendre(k - 2, S::c(2.0) * s - S::c(1.0)));
    }
    out
}

fn sum<S: Scalar>(f: &[S], a: &[S]) -> S {
    f.iter().zip(a).fold(S::c(0.0), |acc, (x, y)| acc + *x * *y)
}

/// η, η′, η″ (from the planar shapes) and ζ, ζ′, ζ″ at λ, by nested duals in λ.
fn deflections<S: Scalar>(p: &P, c: &Coordinates<S>, lam: S) -> ([S; 3], [S; 3]) {
    let x = Dual {
        re: Dual::var(lam, S::c(1.0)),
        eps: Dual::var(S::c(1.0), S::c(0.0)),
    };
    let eta = shapes(p, x, c.bending.len());
    let zeta = lateral_shapes(p.l10, x, c.lateral.len());
    let three = |f: &[Dual<Dual<S>>], a: &[S]| {
        let v: Vec<S> = f.iter().map(|d| d.re.re).collect();
        let d1: Vec<S> = f.iter().map(|d| d.re.eps).collect();
        let d2: Vec<S> = f.iter().map(|d| d.eps.eps).collect();
        [sum(&v, a), sum(&d1, a), sum(&d2, a)]
    };
    (three(&eta, &c.bending), three(&zeta, &c.lateral))
}

/// The pack's point at λ: P + λ e + η n + ζ w.
fn pack<S: Scalar>(s: &Spatial, f: &Frame<S>, c: &Coordinates<S>, lam: S) -> V3<S> {
    let (eta, zeta) = deflections(&s.planar, c, lam);
    add(
        add(add(f.pivot, scale(lam, f.e)), scale(eta[0], f.n)),
        scale(zeta[0], f.w),
    )
}

/// The rocket in its tube.
fn rocket<S: Scalar>(s: &Spatial, f: &Frame<S>, c: &Coordinates<S>) -> V3<S> {
    let at = pack(s, f, c, c.travel);
    add(
        add(at, scale(S::c(s.tube_y), f.w)),
        scale(S::c(s.tube_z), f.n),
    )
}

/// The chassis points: (mass, chassis offset): C, E, L, and the stabilizers half at each
/// support.
fn masses(s: &Spatial) -> Vec<(f64, [f64; 3])> {
    let p = &s.planar;
    let mut out = vec![
        (p.m1, [0.0, 0.0, 0.0]),
        (p.m2, [p.l2, 0.0, p.l11]),
        (p.m3, [p.l2, 0.0, p.l8]),
    ];
    for (x, y, _, _) in s.supports {
        out.push((p.m6 / 2.0, [x, y, 0.0]));
    }
    out
}

/// Kinetic energy; velocities by differentiating positions along q + τ q̇.
pub fn kinetic<S: Scalar>(s: &Spatial, names: &[&str], q: &[S], v: &[S]) -> S {
    let p = &s.planar;
    let qt: Vec<Dual<S>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let c = Coordinates::of(names, &qt);
    let f = Frame::new(s, &c);
    let speed2 = |r: V3<Dual<S>>| r[0].eps * r[0].eps + r[1].eps * r[1].eps + r[2].eps * r[2].eps;
    let half = S::c(0.5);
    let mut t = half * S::c(p.m5) * speed2(rocket(s, &f, &c));
    for (m, r) in masses(s) {
        t = t + half * S::c(m) * speed2(f.body(s, constant(r)));
    }
    let (pitch, roll) = f.pitch_roll();
    t = t + half * S::c(p.jc) * pitch.eps * pitch.eps + half * S::c(s.j_roll) * roll.eps * roll.eps;
    t = t + half * S::c(s.j_turret) * c.yaw.eps * c.yaw.eps;
    let ramp = quad(S::c(0.0), S::c(p.l10), &[p.l9], |lam| {
        speed2(pack(s, &f, &c, Dual::var(lam, S::c(0.0))))
    });
    t + half * S::c(p.rho_a) * ramp + half * S::c(p.mr) * speed2(f.pivot)
}

/// The inputs by role: thrust, sliding, and each support's contact.
pub struct Inputs {
    pub thrust: f64,
    pub sliding: f64,
    pub contact: [f64; 4],
}

/// Potential energy.
pub fn potential<S: Scalar>(s: &Spatial, names: &[&str], q: &[S], u: &Inputs) -> S {
    let p = &s.planar;
    let c = Coordinates::of(names, q);
    let f = Frame::new(s, &c);
    let k = S::c;
    let (pitch, _) = f.pitch_roll();
    let mut v = k(0.5 * p.cs * p.l5 * p.l5) * pitch * pitch + k(0.5 * s.k_yaw) * c.yaw * c.yaw;
    for ((x, y, stiffness, _), contact) in s.supports.iter().zip(u.contact) {
        let compression = -(f.body(s, constant([*x, *y, 0.0]))[2] - k(p.l6));
        v = v + k(0.5 * stiffness * contact) * compression * compression;
    }
    for (m, r) in masses(s) {
        v = v + k(m * p.g) * f.body(s, constant(r))[2];
    }
    v = v + k(p.m5 * p.g) * rocket(s, &f, &c)[2] + k(p.mr * p.g) * f.pivot[2];
    let q4 = p.rho_a * p.g;
    let pack_integrals = quad(k(0.0), k(p.l10), &[p.l9], |lam| {
        let (eta, zeta) = deflections(p, &c, lam);
        let axial = k(q4) * f.e[2] * (k(p.l10) - lam);
        k(0.5 * p.ei) * eta[2] * eta[2] + k(0.5 * s.ei_lateral) * zeta[2] * zeta[2]
            - k(0.5) * axial * (eta[1] * eta[1] + zeta[1] * zeta[1])
            + k(q4) * pack(s, &f, &c, lam)[2]
    });
    // The friction's tension in the pack below the rocket, in the plane of elevation.
    let normal = p.m5 * p.g;
    let tension = quad(k(0.0), c.travel, &[p.l9], |lam| {
        let (eta, _) = deflections(p, &c, lam);
        k(0.5) * eta[1] * eta[1]
    });
    v + pack_integrals + k(u.sliding * p.mu * normal) * f.n[2] * tension
}

/// The Rayleigh dissipation function.
pub fn dissipation(s: &Spatial, names: &[&str], q: &[f64], v: &[f64], u: &Inputs) -> f64 {
    let p = &s.planar;
    let qt: Vec<Dual<f64>> = q.iter().zip(v).map(|(&a, &b)| Dual::var(a, b)).collect();
    let c = Coordinates::of(names, &qt);
    let f = Frame::new(s, &c);
    let mut d = 0.0;
    for ((x, y, _, damping), contact) in s.supports.iter().zip(u.contact) {
        let rate = f.body(s, constant([*x, *y, 0.0]))[2].eps;
        d += 0.5 * damping * contact * rate * rate;
    }
    let (pitch, _) = f.pitch_roll();
    d += 0.5 * p.csd * p.l5 * p.l5 * pitch.eps * pitch.eps;
    // The curvatures of the amplitudes' rates.
    let rates = Coordinates::of(names, v);
    let bending = quad(0.0, p.l10, &[p.l9], |lam: f64| {
        let (eta, zeta) = deflections(p, &rates, lam);
        p.ei * eta[2] * eta[2] + s.ei_lateral * zeta[2] * zeta[2]
    });
    d + 0.5 * p.beta_r * bending
}

/// Q_i of the thrust along e at S and the friction pair (on S, and opposite on the tube's
/// point under it, held at its material coordinate).
pub fn forces(s: &Spatial, names: &[&str], q: &[f64], u: &Inputs) -> Vec<f64> {
    let p = &s.planar;
    let n = q.len();
    let c = Coordinates::of(names, q);
    let f = Frame::new(s, &c);
    let friction = u.sliding * p.mu * p.m5 * p.g * f.n[2];
    (0..n)
        .map(|i| {
            let qd: Vec<Dual<f64>> = (0..n)
                .map(|k| Dual::var(q[k], if k == i { 1.0 } else { 0.0 }))
                .collect();
            let cd = Coordinates::of(names, &qd);
            let fd = Frame::new(s, &cd);
            let along = |r: V3<Dual<f64>>| (0..3).map(|k| f.e[k] * r[k].eps).sum::<f64>();
            let at_rocket = along(rocket(s, &fd, &cd));
            // The tube's point under the rocket: its shape values held at the rocket's λ.
            let held = Coordinates {
                travel: Dual::var(c.travel, 0.0),
                ..Coordinates::of(names, &qd)
            };
            let under = along(rocket(s, &fd, &held));
            (u.thrust - friction) * at_rocket + friction * under
        })
        .collect()
}

/// M and f of M q̈ = f, and T, V, D, from the numerical Lagrangian.
pub fn equations(
    s: &Spatial,
    names: &[&str],
    q: &[f64],
    v: &[f64],
    u: &Inputs,
) -> (Vec<Vec<f64>>, Vec<f64>, [f64; 3]) {
    let (m, f) = super::lagrange(
        q,
        v,
        super::Lagrangian {
            kinetic_h: &|q, v| kinetic(s, names, q, v),
            kinetic_d: &|q, v| kinetic(s, names, q, v),
            potential_d: &|q| potential(s, names, q, u),
            dissipation: &|v| dissipation(s, names, q, v, u),
            forces: forces(s, names, q, u),
        },
    );
    let energies = [
        kinetic(s, names, q, v),
        potential(s, names, q, u),
        dissipation(s, names, q, v, u),
    ];
    (m, f, energies)
}

/// The pack's loads at a state with accelerations `a`, from the balance of everything the
/// pack holds (itself, the rocket, the riding rockets at P), here in the chassis' frame: the
/// momentum p and the moment of momentum H_P about the trunnions by quadrature, their rates by
/// a dual number in time over the one in the velocities. The cylinder at l9 pushes along n and
/// alone has a moment about the trunnions' axis w: l9 F = w · (dH_P/dt + v_P × p − M_P); the
/// trunnions take R = dp/dt − (thrust − weight ẑ) − F n. Returns the cylinder's force and R
/// along e, n and w.
pub fn pack_loads(
    s: &Spatial,
    names: &[&str],
    (q, v, a): (&[f64], &[f64], &[f64]),
    u: &Inputs,
) -> [f64; 4] {
    type T = Dual<f64>;
    let p = &s.planar;
    let k = T::c;
    let qt: Vec<Dual<T>> = (0..q.len())
        .map(|i| Dual::var(Dual::var(q[i], v[i]), Dual::var(v[i], a[i])))
        .collect();
    let c = Coordinates::of(names, &qt);
    let f = Frame::new(s, &c);
    let position = |r: V3<Dual<T>>| r.map(|x| x.re);
    let velocity = |r: V3<Dual<T>>| r.map(|x| x.eps);
    let minus = |a: V3<T>, b: V3<T>| add(a, scale(k(-1.0), b));
    let (pivot, v_p) = (position(f.pivot), velocity(f.pivot));
    let along_pack = |g: &dyn Fn(V3<Dual<T>>) -> V3<T>| -> V3<T> {
        [0, 1, 2].map(|i| {
            quad(k(0.0), k(p.l10), &[p.l9], |lam| {
                g(pack(s, &f, &c, Dual::var(lam, k(0.0))))[i]
            })
        })
    };
    let up = constant([0.0, 0.0, 1.0]);
    let rocket_at = rocket(s, &f, &c);
    let (arm, v_s) = (minus(position(rocket_at), pivot), velocity(rocket_at));
    let momentum = add(
        add(
            scale(k(p.rho_a), along_pack(&|r| velocity(r))),
            scale(k(p.m5), v_s),
        ),
        scale(k(p.mr), v_p),
    );
    let moment_of_momentum = add(
        scale(
            k(p.rho_a),
            along_pack(&|r| cross(minus(position(r), pivot), velocity(r))),
        ),
        scale(k(p.m5), cross(arm, v_s)),
    );
    let e = f.e.map(|x| x.re);
    let thrust = scale(k(u.thrust), e);
    let q4 = p.rho_a * p.g;
    let moment = add(
        scale(
            k(-q4),
            cross(along_pack(&|r| minus(position(r), pivot)), up),
        ),
        cross(arm, minus(thrust, scale(k(p.m5 * p.g), up))),
    );
    // At the instant: values and rates in time.
    let now = |x: V3<T>| x.map(|c| c.re);
    let rate = |x: V3<T>| x.map(|c| c.eps);
    let (e, n, w) = (now(e), now(f.n.map(|x| x.re)), now(f.w.map(|x| x.re)));
    let turning = add(
        add(rate(moment_of_momentum), cross(now(v_p), now(momentum))),
        scale(-1.0, now(moment)),
    );
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cylinder = dot(w, turning) / p.l9;
    let weight = q4 * p.l10 + p.m5 * p.g + p.mr * p.g;
    let unbalanced = add(
        add(rate(momentum), scale(-1.0, now(thrust))),
        scale(weight, [0.0, 0.0, 1.0]),
    );
    let on = |d: [f64; 3]| dot(d, unbalanced);
    [cylinder, on(e), on(n) - cylinder, on(w)]
}
