//! No panic, no hang, no silent NaN: whatever the input, a result or a clear error; and the
//! supports' contact with the ground, bilateral or unilateral.

use launcher::error::{Error, Failure};
use launcher::model::registry;
use launcher::numerics::dopri5::Dopri5;
use launcher::numerics::integrator::Options;
use launcher::{simulate, AfterLiftOff, Case, ContactModel, Settings};
use nalgebra::SVector;
use proptest::prelude::*;

/// The launcher of the contact tests: turret far aft, a heavy rocket, a soft girder; it lifts
/// support A off the ground late in the launch.
fn lifting_case() -> Case {
    Case::reference()
        .with("turret_x", -10.0)
        .unwrap()
        .with("rocket_mass", 2000.0)
        .unwrap()
        .with("girder_stiffness", 1e5)
        .unwrap()
}

fn model(name: &str) -> &'static launcher::model::ModelInfo {
    registry::info(name).unwrap()
}

#[test]
fn lift_off_is_reported_and_stops_the_launch_on_request() {
    let stop = Settings {
        after_lift_off: AfterLiftOff::Stop,
        output_step: Some(1e-3),
        ..Settings::default()
    };
    let r = simulate(&lifting_case(), model("paper"), &stop).unwrap();
    let lift = r.summary.lift_off.clone().expect("lifts off");
    assert_eq!(lift.support, "A");
    assert!(
        (0.3..0.5).contains(&lift.time_s),
        "lift-off at {}",
        lift.time_s
    );
    assert_eq!(r.summary.stable, Some(false));
    assert_eq!(r.summary.ended_by, "lift-off");
    assert_eq!(r.summary.exit_time_s, None);
    let last = r.series.rows.last().unwrap();
    assert_eq!(last[0], lift.time_s);

    let go_on = Settings {
        after_lift_off: AfterLiftOff::Continue,
        ..stop
    };
    let r = simulate(&lifting_case(), model("paper"), &go_on).unwrap();
    assert_eq!(r.summary.outside_model_after_s, Some(lift.time_s));
    assert!(r.summary.exit_time_s.unwrap() > lift.time_s);
    let in_model = r.series.column("in_model").unwrap();
    assert!(r
        .series
        .rows
        .iter()
        .all(|row| (row[0] <= lift.time_s) == (row[in_model] == 1.0)));
}

/// With unilateral contact a support leaves the ground and lands again, located as events;
/// what follows stays inside the model; with damping off T + V − W stays constant across
/// every contact change.
#[test]
fn a_support_leaves_the_ground_and_lands_keeping_the_energy_balance() {
    let settings = Settings {
        contact: ContactModel::Unilateral,
        output_step: Some(2e-5),
        rtol: 1e-11,
        atol: 1e-13,
        ..Settings::default()
    };
    let r = simulate(&lifting_case(), model("complete"), &settings).unwrap();
    let s = &r.summary;
    let changes: Vec<(f64, &str, bool)> = s
        .contact_changes
        .iter()
        .map(|c| (c.time_s, c.support.as_str(), c.in_contact))
        .collect();
    println!("contact changes {changes:?}");
    assert!(changes.len() >= 2, "{changes:?}");
    assert_eq!((changes[0].1, changes[0].2), ("A", false));
    assert_eq!((changes[1].1, changes[1].2), ("A", true));
    assert_eq!(s.lift_off.as_ref().unwrap().time_s, changes[0].0);
    assert_eq!(s.stable, Some(false));
    assert!(
        s.outside_model_after_s.is_none(),
        "what follows a lift-off is inside the model"
    );
    // The energy balance over the series: E(t) − E(0) − ∫ Q·q̇ dt (trapezoids on a fine grid).
    let col = |k: &str| {
        r.series
            .column(k)
            .unwrap_or_else(|| panic!("no column {k}"))
    };
    let (e, p) = (col("energy_j"), col("input_power_w"));
    let rows = &r.series.rows;
    let mut work = 0.0;
    let mut worst = 0.0f64;
    for w in rows.windows(2) {
        work += 0.5 * (w[0][p] + w[1][p]) * (w[1][0] - w[0][0]);
        worst = worst.max((w[1][e] - rows[0][e] - work).abs());
    }
    let scale = work.abs();
    println!(
        "work {work:.6e} J, worst |ΔE − W| {worst:.3e} J ({:.2e} of the work)",
        worst / scale
    );
    assert!(worst < 1e-5 * scale, "energy balance open by {worst:e} J");
    // The energy is continuous across each contact change.
    for (t, _, _) in &changes {
        let i = rows.iter().position(|row| row[0] > *t).unwrap();
        let jump = (rows[i][e] - rows[i - 1][e]).abs()
            - (rows[i][p] * (rows[i][0] - rows[i - 1][0])).abs();
        assert!(jump < 1e-6 * scale, "energy jumps by {jump:e} J at {t}");
    }
}

#[test]
fn chattering_contacts_are_a_clear_error() {
    let settings = Settings {
        contact: ContactModel::Unilateral,
        max_contact_changes: 1,
        ..Settings::default()
    };
    let err = simulate(&lifting_case(), model("complete"), &settings).unwrap_err();
    assert!(
        matches!(
            err,
            Error::Integration {
                failure: Failure::TooManyContactChanges,
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("more than 1 times"), "{err}");
}

#[test]
fn a_thrust_too_weak_to_release_is_an_error_saying_so() {
    let weak = Case::from_texts(None, &[], Some("0,100\n1,100\n")).unwrap();
    let settings = Settings {
        t_max: 0.5,
        ..Settings::default()
    };
    let err = simulate(&weak, model("paper"), &settings).unwrap_err();
    assert!(err.to_string().contains("never released"), "{err}");
}

/// A thrust that jumps past the holding force while the rocket is held (a table starting
/// late, jumping from zero; a step inside the table) releases it at the jump, and the launch
/// goes on to the exit. (Landing just before the jump, where the thrust is still low, held
/// it again at once, and the launch changed mode at that instant for ever.)
#[test]
fn a_thrust_that_jumps_while_the_rocket_is_held_releases_it_at_the_jump() {
    let settings = Settings {
        t_max: 2.0,
        ..Settings::default()
    };
    for (table, jump) in [
        ("0.5735245062573953,121386.27676689043\n0.6984835030060526,297361.2464981008\n", 0.5735245062573953),
        ("0.6938832205606136,170805.2392\n1.1918906683739767,234352.98\n1.6398625400851383,101610.1\n", 0.6938832205606136),
        ("0,500\n0.3,500\n0.3,150000\n0.9,150000\n", 0.3),
    ] {
        let case = Case::from_texts(None, &[], Some(table)).unwrap();
        let r = simulate(&case, model("paper"), &settings).unwrap();
        let release = r.summary.release_time_s.unwrap();
        assert!((release - jump).abs() < 1e-12 * jump, "released at {release}, the jump at {jump}");
        assert!(r.summary.exit_time_s.unwrap() > release);
    }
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
        matches!(
            failure.failure,
            Failure::StepSizeUnderflow | Failure::NonFinite
        ),
        "{failure:?}"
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
    assert_eq!(failure.failure, Failure::TooManySteps);
    // A right-hand side that returns NaN.
    let nan = |_: f64, _: &SVector<f64, 1>| SVector::from([f64::NAN]);
    let err = Dopri5::new(nan, 0.0, SVector::from([1.0]), 1.0, Options::default()).err();
    assert_eq!(err.map(|e| e.failure), Some(Failure::NonFinite));
}

#[test]
fn a_mass_matrix_that_is_not_positive_definite_is_detected() {
    use launcher::numerics::linalg::solve_spd;
    assert!(solve_spd(&[[1.0, 2.0], [2.0, 1.0]], &[1.0, 1.0]).is_none());
    let x = solve_spd(&[[4.0, 2.0], [2.0, 3.0]], &[2.0, 1.0]).unwrap();
    assert!(
        (4.0 * x[0] + 2.0 * x[1] - 2.0).abs() < 1e-15
            && (2.0 * x[0] + 3.0 * x[1] - 1.0).abs() < 1e-15
    );
}

fn finite(case: &Case, name: &str) -> Result<(), TestCaseError> {
    let settings = Settings {
        t_max: 1.5,
        output_step: Some(1e-3),
        ..Settings::default()
    };
    match simulate(case, model(name), &settings) {
        Ok(r) => {
            for row in &r.series.rows {
                prop_assert!(row.iter().all(|v| v.is_finite()));
            }
            prop_assert!(r.summary.static_state.values().all(|v| v.is_finite()));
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

/// 64 cases from a fixed seed, so that a run is repeatable (`PROPTEST_RNG_SEED` draws others).
fn config() -> ProptestConfig {
    let mut config = ProptestConfig {
        cases: 64,
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = proptest::test_runner::RngSeed::Fixed(20261221);
    }
    config
}

proptest! {
    #![proptest_config(config())]

    /// Random launchers, valid and not: resolution never panics; a valid one simulates or
    /// returns a typed error; every number in a result is finite.
    #[test]
    fn any_launcher_gives_a_result_or_an_error(
        rocket in value(50.0, 3000.0), chassis in value(1000.0, 50000.0), ramp in value(2.0, 12.0),
        support in value(0.1, 11.0), elevation in value(1.0, 89.0), ground in value(1e5, 1e9),
        friction in value(0.0, 0.5), engines in prop::sample::select(vec![2.0, 3.0, 4.0, 3.5]),
        per_length in value(10.0, 1000.0), pivot_x in value(-3.0, 3.0),
        name in prop::sample::select(vec!["paper", "complete", "complete_2"]),
    ) {
        let mut case = Case::reference();
        for (k, v) in [("rocket_mass", rocket), ("chassis_mass", chassis), ("ramp_length", ramp),
                       ("ramp_support", support), ("elevation_deg", elevation), ("ground_stiffness", ground),
                       ("friction", friction), ("engines", engines), ("ramp_mass_per_length", per_length),
                       ("pivot_x", pivot_x)] {
            case = case.with(k, v).unwrap();
        }
        match case.for_model(model(name)) {
            Ok(_) => finite(&case, name)?,
            Err(e) => prop_assert!(e.to_string().starts_with("parameter `"), "{}", e),
        }
    }

    /// Arbitrary text as a launcher file: parsed or refused, never a panic.
    #[test]
    fn any_launcher_file_parses_or_is_refused(text in ".{0,400}") {
        let _ = launcher::case::Values::from_toml(&text, "test.toml");
    }

    /// Arbitrary launcher-like files: key = value lines with odd values.
    #[test]
    fn launcher_like_files_parse_or_are_refused(
        lines in prop::collection::vec((prop::sample::select(vec!["rocket_mass", "gravity", "ramp_length", "engines", "nonsense", "friction"]), prop_oneof![
            any::<f64>().prop_map(|v| format!("{v:?}")), "[-+0-9.eE]{1,12}", "\"[a-z]{0,6}\"", Just("[1, 2]".to_string())
        ]), 0..12)
    ) {
        let text: String = lines.iter().map(|(k, v)| format!("{k} = {v}\n")).collect();
        if let Ok(values) = launcher::case::Values::from_toml(&text, "test.toml") {
            let case = Case { values, thrust_table: None };
            let _ = case.for_model(model("paper"));
        }
    }

    /// Arbitrary bytes as a thrust table: parsed or refused; a parsed table is sorted,
    /// non-negative and has at least two points.
    #[test]
    fn any_thrust_table_parses_or_is_refused(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(launcher::Thrust::Table(points, _)) = launcher::Thrust::from_csv(&text) {
            prop_assert!(points.len() >= 2);
            // Sorted; two rows at one time are a step, three are refused.
            prop_assert!(points.windows(2).all(|w| w[0].0 <= w[1].0));
            prop_assert!(points.windows(3).all(|w| w[0].0 < w[2].0));
            prop_assert!(points.iter().all(|p| p.0 >= 0.0 && p.1 >= 0.0 && p.1.is_finite()));
        }
    }

    /// Numeric tables with hostile values, sorted or not, starting late (a jump from zero)
    /// or stepping: every accepted table simulates or errors cleanly, and ends.
    #[test]
    fn numeric_thrust_tables_simulate_or_are_refused(
        mut rows in prop::collection::vec((-0.1f64..2.0, -1e3f64..3e5), 0..12),
        sorted in any::<bool>(), step in any::<bool>(),
    ) {
        if sorted {
            rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        if step && rows.len() > 2 {
            rows[1].0 = rows[2].0;
        }
        let text: String = rows.iter().map(|(t, f)| format!("{t},{f}\n")).collect();
        if let Ok(case) = Case::from_texts(None, &[], Some(&text)) {
            finite(&case, "paper")?;
        }
    }
}
