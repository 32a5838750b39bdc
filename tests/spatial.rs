//! The spatial launcher against what it must reduce to: at azimuth 0, in the central tube and
//! with each side's support at half the planar one, every planar quantity is the complete
//! model's and every lateral one stays zero; a mirrored case mirrors the lateral motion.

use launcher::launch::{simulate, Launch, Settings};
use launcher::model::registry;
use launcher::Case;

fn launch(model: &str, set: &[(&str, f64)]) -> Launch {
    let mut case = Case::reference();
    for (k, v) in set {
        case = case.with(k, *v).unwrap();
    }
    // Tight tolerances, so that what differs is the models, not two integrations' errors.
    let settings = Settings {
        output_step: Some(1e-3),
        rtol: 1e-11,
        atol: 1e-14,
        ..Settings::default()
    };
    simulate(&case, registry::info(model).unwrap(), &settings).unwrap()
}

fn column(l: &Launch, key: &str) -> Vec<f64> {
    let i = l
        .series
        .column(key)
        .unwrap_or_else(|| panic!("no column {key}"));
    l.series.rows.iter().map(|r| r[i]).collect()
}

/// The largest difference of two series relative to the larger's largest value.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    let scale = a
        .iter()
        .chain(b)
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1e-300);
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn at_azimuth_zero_the_spatial_launcher_is_the_complete_one() {
    // Damping on, so that the dashpots' halves are checked too.
    let set = [
        ("ground_damping", 5e4),
        ("girder_damping", 5e4),
        ("ramp_damping", 6.4e-4),
    ];
    let (s, c) = (launch("spatial", &set), launch("complete", &set));
    let (ss, cs) = (&s.summary, &c.summary);
    let rel = |a: Option<f64>, b: Option<f64>| ((a.unwrap() - b.unwrap()) / b.unwrap()).abs();
    let mut report = vec![];
    for (key, a, b) in [
        ("release_time_s", ss.release_time_s, cs.release_time_s),
        ("exit_time_s", ss.exit_time_s, cs.exit_time_s),
        ("exit_speed_m_s", ss.exit_speed_m_s, cs.exit_speed_m_s),
        (
            "tip_deflection_at_exit_m",
            ss.tip_deflection_at_exit_m,
            cs.tip_deflection_at_exit_m,
        ),
        (
            "tip_velocity_at_exit_m_s",
            ss.tip_velocity_at_exit_m_s,
            cs.tip_velocity_at_exit_m_s,
        ),
        (
            "ramp_rate_at_exit_rad_s",
            ss.ramp_rate_at_exit_rad_s,
            cs.ramp_rate_at_exit_rad_s,
        ),
        (
            "max_abs_tip_deflection_m",
            ss.extremes.max_abs_tip_deflection_m,
            cs.extremes.max_abs_tip_deflection_m,
        ),
    ] {
        report.push((key, rel(a, b)));
    }
    // The series of every planar coordinate and output; each side's compression is the
    // planar support's.
    for (spatial, complete) in [
        ("xi0_m", "xi0_m"),
        ("xi1_rad", "xi1_rad"),
        ("xi2_m", "xi2_m"),
        ("xi3_m", "xi3_m"),
        ("rocket_x_m", "rocket_x_m"),
        ("rocket_z_m", "rocket_z_m"),
        ("tip_direction_rad", "tip_direction_rad"),
        ("ground_compression_a_left_m", "ground_compression_a_m"),
        ("ground_compression_a_right_m", "ground_compression_a_m"),
        ("ground_compression_d_left_m", "ground_compression_d_m"),
        ("ground_compression_d_right_m", "ground_compression_d_m"),
        ("energy_j", "energy_j"),
    ] {
        report.push((spatial, worst(&column(&s, spatial), &column(&c, complete))));
    }
    for (key, r) in &report {
        eprintln!("{key:32} {r:.2e}");
        assert!(*r < 1e-9, "{key}: {r:e} relative");
    }
    for key in [
        "roll_rad",
        "yaw_rad",
        "zeta1_m",
        "rocket_y_m",
        "lateral_tip_deflection_m",
    ] {
        let largest = column(&s, key).iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(largest <= 1e-12, "{key} = {largest:e} at azimuth 0");
    }
}

#[test]
fn a_mirrored_launch_mirrors_the_lateral_motion() {
    // A tube to the right and to the left of the pack's axis, over the side at ±60°.
    let right = launch(
        "spatial",
        &[("tube_lateral_offset", 0.3), ("azimuth_deg", 60.0)],
    );
    let left = launch(
        "spatial",
        &[("tube_lateral_offset", -0.3), ("azimuth_deg", -60.0)],
    );
    let flipped: Vec<f64> = column(&left, "roll_rad").iter().map(|x| -x).collect();
    let lateral = [
        "roll_rad",
        "yaw_rad",
        "zeta1_m",
        "rocket_y_m",
        "lateral_tip_deflection_m",
    ];
    let largest = column(&right, "zeta1_m")
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(
        largest > 1e-6,
        "the offset tube bends the pack laterally ({largest:e} m)"
    );
    assert!(worst(&column(&right, "roll_rad"), &flipped) < 1e-9);
    for key in lateral {
        let flipped: Vec<f64> = column(&left, key).iter().map(|x| -x).collect();
        let r = worst(&column(&right, key), &flipped);
        eprintln!("{key:32} mirrored to {r:.2e}");
        assert!(r < 1e-9, "{key}: {r:e}");
    }
    for key in [
        "xi0_m",
        "xi1_rad",
        "xi2_m",
        "xi3_m",
        "rocket_z_m",
        "energy_j",
    ] {
        let r = worst(&column(&right, key), &column(&left, key));
        eprintln!("{key:32} equal to {r:.2e}");
        assert!(r < 1e-9, "{key}: {r:e}");
    }
    // The left supports of the one carry what the right supports of the other carry.
    for (a, b) in [
        (
            "ground_compression_a_left_m",
            "ground_compression_a_right_m",
        ),
        (
            "ground_compression_d_left_m",
            "ground_compression_d_right_m",
        ),
    ] {
        let r = worst(&column(&right, a), &column(&left, b));
        assert!(r < 1e-9, "{a} against {b}: {r:e}");
    }
    let (r, l) = (&right.summary, &left.summary);
    assert!((r.exit_time_s.unwrap() - l.exit_time_s.unwrap()).abs() < 1e-12);
}
