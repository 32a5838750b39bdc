//! No panic, no hang, no silent NaN: whatever the input, a result or a clear error.

use launcher::integrator::{Dopri5, Failure, Options};
use launcher::{simulate, AfterLiftOff, Case, Launcher, Settings, Thrust};
use nalgebra::SVector;
use proptest::prelude::*;

/// A launcher that lifts off support A part-way up the ramp: a heavy rocket on a long ramp
/// pivoted far out on the D side of a light chassis with a soft girder.
fn lifting_case() -> Case {
    let mut l = Launcher::default();
    for (k, v) in [
        ("engines", 4.0),
        ("rocket_mass", 2000.0),
        ("ramp_length", 10.0),
        ("pivot_x", -3.0),
        ("support_d", 1.0),
        ("girder_stiffness", 1e5),
        ("chassis_mass", 3000.0),
    ] {
        l.set(k, v).unwrap();
    }
    Case::build(l, None).unwrap()
}

#[test]
fn lift_off_is_reported_and_stops_the_launch_on_request() {
    let case = lifting_case();
    let stop = Settings {
        after_lift_off: AfterLiftOff::Stop,
        output_step: Some(1e-3),
        ..Settings::default()
    };
    let r = simulate(&case.launcher, &case.thrust, &stop).unwrap();
    let lift = r.summary.lift_off.expect("lifts off");
    assert_eq!(lift.support, "A");
    assert!(
        (0.15..0.25).contains(&lift.time_s),
        "lift-off at {}",
        lift.time_s
    );
    assert!(!r.summary.stable);
    assert_eq!(r.summary.ended_by, "lift-off");
    assert_eq!(r.summary.exit_time_s, None);
    assert!(r.series.last().unwrap().t <= lift.time_s + 1e-3);
    // The located instant is where Δ_A crosses zero.
    assert!(r.summary.min_ground_compression_a_m <= 1e-12);

    let go_on = Settings {
        after_lift_off: AfterLiftOff::Continue,
        ..stop
    };
    let r = simulate(&case.launcher, &case.thrust, &go_on).unwrap();
    assert_eq!(r.summary.outside_model_after_s, Some(lift.time_s));
    assert!(r.summary.exit_time_s.unwrap() > lift.time_s);
    assert!(!r.summary.stable && r.summary.min_ground_compression_a_m < 0.0);
}

#[test]
fn a_launcher_off_its_supports_at_rest_is_unstable_from_the_start() {
    let case = lifting_case().with("rocket_mass", 5000.0).unwrap();
    let r = simulate(&case.launcher, &case.thrust, &Settings::default()).unwrap();
    assert_eq!(r.summary.lift_off.map(|l| l.time_s), Some(0.0));
    assert!(r.summary.static_state.ground_compression_a_m < 0.0 && !r.summary.stable);
}

#[test]
fn a_thrust_too_weak_to_release_is_an_error_saying_so() {
    let weak = Thrust::Table(vec![(0.0, 100.0), (1.0, 100.0)]);
    let err = simulate(
        &Launcher::default(),
        &weak,
        &Settings {
            t_max: 0.5,
            ..Settings::default()
        },
    )
    .unwrap_err();
    assert!(err.to_string().contains("never released"), "{err}");
}

#[test]
fn a_thrust_that_stops_leaves_the_rocket_on_the_ramp_and_says_so() {
    let short = Thrust::Table(vec![(0.0, 60000.0), (0.02, 60000.0)]);
    let err = simulate(
        &Launcher::default(),
        &short,
        &Settings {
            t_max: 1.0,
            ..Settings::default()
        },
    )
    .unwrap_err();
    assert!(
        err.to_string()
            .contains("has not left the ramp by t_max = 1 s"),
        "{err}"
    );
}

#[test]
fn integrator_failures_are_errors_that_say_what_happened() {
    // y' = y², y(0) = 1 blows up at x = 1: the step size collapses.
    let blow_up = |_: f64, y: &SVector<f64, 1>| SVector::from([y[0] * y[0]]);
    let mut ode = Dopri5::new(blow_up, 0.0, SVector::from([1.0]), 2.0, Options::default()).unwrap();
    let failure = loop {
        match ode.step(2.0) {
            Ok(s) => assert!(s.x1 < 1.0),
            Err(f) => break f,
        }
    };
    assert!(
        matches!(failure, Failure::StepSizeUnderflow(_) | Failure::NonFinite),
        "{failure:?}"
    );
    assert!(
        failure.to_string().contains("step size") || failure.to_string().contains("non-finite")
    );

    // Too many steps.
    let slow = |_: f64, y: &SVector<f64, 1>| SVector::from([-y[0]]);
    let opts = Options {
        max_steps: 5,
        max_step: 1e-3,
        ..Options::default()
    };
    let mut ode = Dopri5::new(slow, 0.0, SVector::from([1.0]), 1.0, opts).unwrap();
    let failure = (0..10).find_map(|_| ode.step(1.0).err()).unwrap();
    assert_eq!(failure, Failure::TooManySteps(5));
    assert_eq!(failure.to_string(), "more than 5 steps");

    // A right-hand side that returns NaN.
    let nan = |_: f64, _: &SVector<f64, 1>| SVector::from([f64::NAN]);
    assert_eq!(
        Dopri5::new(nan, 0.0, SVector::from([1.0]), 1.0, Options::default()).err(),
        Some(Failure::NonFinite)
    );
}

#[test]
fn a_mass_matrix_that_is_not_positive_definite_is_detected() {
    let m = nalgebra::Matrix2::new(1.0, 2.0, 2.0, 1.0);
    assert!(launcher::spd::solve(&m, &SVector::from([1.0, 1.0])).is_none());
    let m = nalgebra::Matrix2::new(4.0, 2.0, 2.0, 3.0);
    let x = launcher::spd::solve(&m, &SVector::from([2.0, 1.0])).unwrap();
    assert!((m * x - SVector::from([2.0, 1.0])).amax() < 1e-15);
}

fn finite(case: &Case, settings: &Settings) -> Result<(), TestCaseError> {
    match simulate(&case.launcher, &case.thrust, settings) {
        Ok(r) => {
            prop_assert!(r.summary.check_finite().is_ok());
            for p in &r.series {
                prop_assert!(p.q.iter().chain(&p.dq).all(|v| v.is_finite()));
            }
            Ok(())
        }
        // A typed error with a message is a fine answer.
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            Ok(())
        }
    }
}

/// A value drawn from the sane range, or one of the invalid or extreme values people type.
fn value(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => lo..hi,
        1 => prop::sample::select(vec![0.0, -1.0, f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, 1e-300, hi * 100.0]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, .. ProptestConfig::default() })]

    /// Random launchers, valid and not: validation never panics; a valid one simulates or
    /// returns a typed error; every number in a result is finite.
    #[test]
    fn any_launcher_gives_a_result_or_an_error(
        rocket in value(50.0, 3000.0), chassis in value(1000.0, 50000.0), ramp in value(2.0, 12.0),
        support in value(0.1, 11.0), elevation in value(1.0, 89.0), ground in value(1e5, 1e9),
        friction in value(0.0, 0.5), engines in prop::sample::select(vec![2.0, 3.0, 4.0, 3.5]),
        per_length in value(10.0, 1000.0), pivot_x in value(-3.0, 3.0),
    ) {
        let mut l = Launcher::default();
        for (k, v) in [("rocket_mass", rocket), ("chassis_mass", chassis), ("ramp_length", ramp),
                       ("ramp_support", support), ("elevation_deg", elevation), ("ground_stiffness", ground),
                       ("friction", friction), ("engines", engines), ("ramp_mass_per_length", per_length),
                       ("pivot_x", pivot_x)] {
            l.set(k, v).unwrap();
        }
        match Case::build(l, None) {
            Ok(case) => finite(&case, &Settings { t_max: 1.5, ..Settings::default() })?,
            Err(e) => prop_assert!(e.to_string().starts_with("parameter `"), "{}", e),
        }
    }

    /// Arbitrary text as a launcher file: parsed or refused, never a panic.
    #[test]
    fn any_launcher_file_parses_or_is_refused(text in ".{0,400}") {
        let _ = Launcher::from_toml(&text);
    }

    /// Arbitrary launcher-like files: key = value lines with odd values.
    #[test]
    fn launcher_like_files_parse_or_are_refused(
        lines in prop::collection::vec(("[a-z_]{1,24}", prop_oneof![
            any::<f64>().prop_map(|v| format!("{v:?}")), "[-+0-9.eE]{1,12}", "\"[a-z]{0,6}\"", Just("[1, 2]".to_string())
        ]), 0..30)
    ) {
        let text: String = lines.iter().map(|(k, v)| format!("{k} = {v}\n")).collect();
        if let Ok(l) = Launcher::from_toml(&text) {
            let _ = l.validate(false);
        }
    }

    /// Arbitrary bytes as a thrust table: parsed or refused; a parsed table is sorted,
    /// non-negative and has at least two points.
    #[test]
    fn any_thrust_table_parses_or_is_refused(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(Thrust::Table(points)) = Thrust::from_csv(&text) {
            prop_assert!(points.len() >= 2);
            prop_assert!(points.windows(2).all(|w| w[0].0 < w[1].0));
            prop_assert!(points.iter().all(|p| p.0 >= 0.0 && p.1 >= 0.0 && p.1.is_finite()));
        }
    }

    /// Numeric tables with hostile values: every accepted table simulates or errors cleanly.
    #[test]
    fn numeric_thrust_tables_simulate_or_are_refused(
        rows in prop::collection::vec((-0.1f64..2.0, -1e3f64..3e5), 0..12)
    ) {
        let text: String = rows.iter().map(|(t, f)| format!("{t},{f}\n")).collect();
        if let Ok(thrust) = Thrust::from_csv(&text) {
            let case = Case::build(Launcher::default(), Some(thrust)).unwrap();
            finite(&case, &Settings { t_max: 1.0, ..Settings::default() })?;
        }
    }
}
