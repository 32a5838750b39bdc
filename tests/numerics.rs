//! The numerical machinery on its own: the DOP853 tableau and its orders, and Brent's root
//! finder. (Integration tests, not unit tests: the library's test build would compile every
//! generated model a second time.)

use launcher::numerics::dop853::*;
use launcher::numerics::integrator::{Dense, Options};
use launcher::numerics::roots::brent;
use nalgebra::SVector;

type Y = SVector<f64, 1>;

/// The transcribed tableau satisfies what an eighth-order pair must: every row sums to its
/// node, the weights integrate polynomials up to degree 7 exactly, a few trees of higher
/// order, and the error weights of the two estimates vanish on constants.
#[test]
fn tableau_meets_the_order_conditions() {
    for i in 0..16 {
        let sum: f64 = COEFFICIENTS[i].iter().sum();
        assert!(
            (sum - NODES[i]).abs() < 1e-14,
            "row {} sums to {sum}",
            i + 1
        );
    }
    let b = &COEFFICIENTS[12];
    for k in 1..=8 {
        let q: f64 = (0..12).map(|i| b[i] * NODES[i].powi(k - 1)).sum();
        assert!((q - 1.0 / k as f64).abs() < 1e-14, "Σ b c^{} = {q}", k - 1);
    }
    // Σ b_i a_ij c_j^m = 1/((m+1)(m+2)) and Σ b_i c_i a_ij c_j^m = 1/((m+1)(m+3)).
    for m in 0..6 {
        let (mut t1, mut t2) = (0.0, 0.0);
        for i in 0..12 {
            let inner: f64 = (0..i).map(|j| COEFFICIENTS[i][j] * NODES[j].powi(m)).sum();
            t1 += b[i] * inner;
            t2 += b[i] * NODES[i] * inner;
        }
        let m = m as f64;
        assert!(
            (t1 - 1.0 / ((m + 1.0) * (m + 2.0))).abs() < 1e-13,
            "m {m}: {t1}"
        );
        assert!(
            (t2 - 1.0 / ((m + 1.0) * (m + 3.0))).abs() < 1e-13,
            "m {m}: {t2}"
        );
    }
    assert!(FIFTH_ORDER_ERROR.iter().sum::<f64>().abs() < 1e-14);
    assert!((THIRD_ORDER.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    assert_eq!((NODES[11], NODES[12]), (1.0, 1.0));
}

/// y' = y cos x, y(0) = 1, so y = exp(sin x): the right-hand side depends on x, which a
/// wrong c_12 or c_13 would spoil.
fn rhs(x: f64, y: &Y) -> Y {
    y * x.cos()
}

fn exact(x: f64) -> f64 {
    x.sin().exp()
}

/// Fixed steps over [0, 2]: halving the step divides the global error by about 2^8.
#[test]
fn fixed_steps_converge_at_eighth_order() {
    let error = |n: usize| {
        let mut ode = Dop853::new(rhs, 0.0, Y::new(1.0), 2.0, Options::default()).unwrap();
        let h = 2.0 / n as f64;
        let (mut x, mut y) = (0.0, Y::new(1.0));
        for _ in 0..n {
            y = ode.exact_step(x, &y, &rhs(x, &y), h);
            x += h;
        }
        (y[0] - exact(2.0)).abs()
    };
    let (coarse, fine) = (error(8), error(16));
    let order = (coarse / fine).log2();
    assert!(
        (7.5..9.0).contains(&order),
        "order {order} ({coarse:e}, {fine:e})"
    );
}

/// The continuous extension inside one step is of seventh order: its error at interior
/// points falls by about 2^8 when the step is halved, and it meets both ends exactly.
#[test]
fn dense_output_is_of_seventh_order() {
    let error = |h: f64| {
        let opts = Options {
            rtol: 1.0,
            atol: 1.0,
            max_step: h,
            ..Options::default()
        };
        let (x0, y0) = (0.4, Y::new(exact(0.4)));
        let mut ode = Dop853::new(rhs, x0, y0, x0 + h, opts).unwrap();
        let mut step = ode.step(x0 + h).unwrap();
        assert!(matches!(step.dense, Dense::Pending));
        ode.densify(&mut step);
        assert_eq!(step.x1, x0 + h);
        assert!((step.at(x0 + 1e-3 * h)[0] - exact(x0 + 1e-3 * h)).abs() < 1e-12);
        [0.3, 0.7]
            .iter()
            .map(|theta| {
                let x = x0 + theta * h;
                // Against the step's own exact sub-step, which shares its start.
                let reference = ode.exact_step(x0, &y0, &rhs(x0, &y0), theta * h);
                (step.at(x)[0] - reference[0])
                    .abs()
                    .max((step.at(x)[0] - exact(x)).abs())
            })
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (error(0.4), error(0.2));
    let order = (coarse / fine).log2();
    assert!(order > 7.0, "local order {order} ({coarse:e}, {fine:e})");
}

/// The derivative of the continuous extension (`Step::rate_at`) is the exact derivative f at
/// the step's ends, a central difference of `Step::at` inside, and the ODE's right-hand side
/// along the step to the extension's accuracy; for both methods.
#[test]
fn the_continuous_extensions_derivative_is_the_right_hand_side() {
    use launcher::numerics::dopri5::Dopri5;
    let h = 0.2;
    let opts = Options {
        rtol: 1.0,
        atol: 1.0,
        max_step: h,
        ..Options::default()
    };
    let (x0, y0) = (0.4, Y::new(exact(0.4)));
    let mut dop853 = Dop853::new(rhs, x0, y0, x0 + h, opts).unwrap();
    let mut a = dop853.step(x0 + h).unwrap();
    dop853.densify(&mut a);
    let mut dopri5 = Dopri5::new(rhs, x0, y0, x0 + h, opts).unwrap();
    let b = dopri5.step(x0 + h).unwrap();
    for (step, tol) in [(&a, 1e-7), (&b, 1e-4)] {
        assert!((step.rate_at(step.x0)[0] - rhs(step.x0, &step.y0)[0]).abs() < 1e-14);
        assert!((step.rate_at(step.x1)[0] - step.f1[0]).abs() < 1e-14);
        for theta in [1e-9, 0.25, 0.5, 0.9, 1.0 - 1e-9] {
            let x = step.x0 + theta * (step.x1 - step.x0);
            let d = 1e-6;
            let central = (step.at(x + d)[0] - step.at(x - d)[0]) / (2.0 * d);
            let derivative = step.rate_at(x)[0];
            assert!(
                (derivative - central).abs() < 1e-8,
                "θ {theta}: {derivative} against {central}"
            );
            let f = rhs(x, &step.at(x))[0];
            assert!(
                (derivative - f).abs() < tol,
                "θ {theta}: {derivative} against f = {f}"
            );
        }
    }
}

/// Adaptive steps meet the tolerance: the global error at x = 10 stays within a small
/// multiple of rtol, and tightening rtol by 10^4 tightens the error by at least 10^3.
#[test]
fn tolerances_are_met() {
    let error = |rtol: f64| {
        let opts = Options {
            rtol,
            atol: rtol * 1e-3,
            ..Options::default()
        };
        let mut ode = Dop853::new(rhs, 0.0, Y::new(1.0), 10.0, opts).unwrap();
        let mut step = ode.step(10.0).unwrap();
        while step.x1 < 10.0 {
            step = ode.step(10.0).unwrap();
        }
        ((step.y1[0] - exact(10.0)) / exact(10.0)).abs()
    };
    let (loose, tight) = (error(1e-6), error(1e-10));
    assert!(loose < 1e-5, "{loose:e}");
    assert!(
        tight < 1e-9 && tight < loose * 1e-3,
        "{tight:e} against {loose:e}"
    );
}

#[test]
fn finds_the_cube_root_of_two() {
    let f = |x: f64| Ok::<f64, ()>(x * x * x - 2.0);
    let r = brent(f, (0.0, -2.0), (2.0, 6.0), 1e-13, 100).unwrap();
    assert!((r.x - 2f64.cbrt()).abs() < 1e-12, "{r:?}");
    assert!(r.evaluations < 15, "{r:?}");
}

#[test]
fn a_failed_evaluation_ends_the_search() {
    let f = |x: f64| if x > 0.5 { Err("no") } else { Ok(x - 0.7) };
    assert_eq!(brent(f, (0.0, -0.7), (1.0, 0.3), 1e-12, 100), Err("no"));
}
