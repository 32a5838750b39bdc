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
    reduces_to("spatial", "complete");
}

#[test]
fn at_azimuth_zero_the_spatial_launcher_with_four_shapes_is_the_complete_one() {
    reduces_to("spatial_4", "complete_4");
}

/// At azimuth 0, from the central tube, each side's support with half the planar one's
/// spring and dashpot: every planar quantity the complete model's, every lateral one 0.
fn reduces_to(spatial: &str, complete: &str) {
    // Damping on, so that the dashpots' halves are checked too.
    let set = [
        ("ground_damping", 5e4),
        ("girder_damping", 5e4),
        ("ramp_damping", 6.4e-4),
    ];
    let (s, c) = (launch(spatial, &set), launch(complete, &set));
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
    let series_key = |c: &launcher::model::CoordinateInfo| format!("{}_{}", c.key, c.unit);
    let planar: Vec<String> = registry::info(complete)
        .unwrap()
        .coordinates
        .iter()
        .map(series_key)
        .collect();
    for key in &planar {
        report.push((key, worst(&column(&s, key), &column(&c, key))));
    }
    for (spatial, complete) in [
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
    // The summary's supports: each end's smallest compression is the planar support's, each
    // end's force (both sides together) the planar force, each side's force half of it.
    let (se, ce) = (&ss.extremes, &cs.extremes);
    for (key, a, b) in [
        (
            "min_ground_compression_a_m",
            se.min_ground_compression_a_m,
            ce.min_ground_compression_a_m,
        ),
        (
            "min_ground_compression_d_m",
            se.min_ground_compression_d_m,
            ce.min_ground_compression_d_m,
        ),
        (
            "min_ground_compression_a_right_m",
            se.supports["min_ground_compression_a_right_m"],
            ce.min_ground_compression_a_m,
        ),
        (
            "min_ground_compression_d_left_m",
            se.supports["min_ground_compression_d_left_m"],
            ce.min_ground_compression_d_m,
        ),
    ] {
        report.push((key, rel(a, b)));
    }
    for key in [
        "min_support_force_a_n",
        "max_support_force_a_n",
        "min_support_force_d_n",
        "max_support_force_d_n",
        "max_girder_force_n",
    ] {
        report.push((key, rel(se.loads.get(key), ce.loads.get(key))));
    }
    for (side, end) in [
        ("max_support_force_a_left_n", "max_support_force_a_n"),
        ("min_support_force_d_right_n", "min_support_force_d_n"),
    ] {
        let half = ce.loads.get(end).map(|f| f / 2.0);
        report.push((side, rel(se.loads.get(side), half)));
    }
    // The pack's loads: the planar ones the complete model's (the cylinder, the pivot, the
    // bending over the cylinder and along the ramp), series and extremes; the lateral ones 0.
    let weight = cs.extremes.loads.get("max_support_force_a_n").unwrap();
    for key in launcher::launch::loads::LOAD_KEYS.iter() {
        let lateral = key.contains("lateral");
        if lateral && key.ends_with("_time_s") {
            // The time of a load that stays 0 says nothing.
        } else if lateral {
            report.push((key, se.loads.get(key).unwrap().abs() / weight));
        } else if key.ends_with("_time_s") || key.ends_with("_at_m") {
            // A time or a place may be 0 (an extreme at rest, at the pivot): compared in s, m.
            let (a, b) = (se.loads.get(key).unwrap(), ce.loads.get(key).unwrap());
            report.push((key, (a - b).abs()));
        } else if !key.contains("support_force") && !key.contains("girder") {
            report.push((key, rel(se.loads.get(key), ce.loads.get(key))));
        }
    }
    for key in [
        "cylinder_force_n",
        "pivot_force_along_ramp_n",
        "pivot_force_normal_n",
        "ramp_bending_moment_at_support_n_m",
    ] {
        report.push((key, worst(&column(&s, key), &column(&c, key))));
    }
    for key in [
        "pivot_force_lateral_n",
        "ramp_lateral_bending_moment_at_pivot_n_m",
    ] {
        let largest = column(&s, key).iter().fold(0.0f64, |m, x| m.max(x.abs()));
        report.push((key, largest / weight));
    }
    eprintln!("{spatial} against {complete}:");
    for (key, r) in &report {
        eprintln!("{key:48} {r:.2e}");
        // The time of a flat extreme is fixed only to √(2 δL / L″) by values that agree to
        // δL: with loads equal to 1e-12, to about 1e-7 s.
        let bound = if key.contains("lateral") {
            1e-12
        } else if key.ends_with("_time_s") {
            1e-7
        } else {
            1e-9
        };
        assert!(*r < bound, "{key}: {r:e} relative");
    }
    // What is lateral at exit is zero, and a planar model has none of it.
    for (key, value) in &ss.at_exit {
        assert!(
            value.unwrap().abs() <= 1e-12,
            "{key} = {value:?} at azimuth 0"
        );
        assert_eq!(cs.at_exit[key], None, "{key} of the complete model");
    }
    let lateral_coordinates = registry::info(spatial)
        .unwrap()
        .coordinates
        .iter()
        .map(series_key)
        .filter(|k| !planar.contains(k));
    for key in lateral_coordinates.chain(["rocket_y_m".into(), "lateral_tip_deflection_m".into()]) {
        let largest = column(&s, &key).iter().fold(0.0f64, |m, x| m.max(x.abs()));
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
        "pivot_force_lateral_n",
        "ramp_lateral_bending_moment_at_pivot_n_m",
    ] {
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
        "cylinder_force_n",
        "pivot_force_along_ramp_n",
        "pivot_force_normal_n",
        "ramp_bending_moment_at_support_n_m",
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
    // At exit: the lateral quantities opposite, and not zero.
    for (key, value) in &r.at_exit {
        let (a, b) = (value.unwrap(), l.at_exit[key].unwrap());
        eprintln!("{key:40} {a:+.6e} against {b:+.6e}");
        assert!(a.abs() > 1e-9, "{key} = {a:e} from an offset tube");
        assert!(
            (a + b).abs() <= 1e-9 * a.abs(),
            "{key}: {a:e} against {b:e}"
        );
    }
    // The summary's supports: the left of the one the right of the other.
    for (a, b) in [
        (
            "min_ground_compression_a_left_m",
            "min_ground_compression_a_right_m",
        ),
        (
            "min_ground_compression_d_right_m",
            "min_ground_compression_d_left_m",
        ),
    ] {
        let (x, y) = (
            r.extremes.supports[a].unwrap(),
            l.extremes.supports[b].unwrap(),
        );
        assert!(
            (x - y).abs() <= 1e-9 * x.abs(),
            "{a} {x:e} against {b} {y:e}"
        );
    }
    for (a, b) in [
        ("max_support_force_a_left_n", "max_support_force_a_right_n"),
        ("min_support_force_d_right_n", "min_support_force_d_left_n"),
    ] {
        let (x, y) = (
            r.extremes.loads.get(a).unwrap(),
            l.extremes.loads.get(b).unwrap(),
        );
        assert!(
            (x - y).abs() <= 1e-9 * x.abs(),
            "{a} {x:e} against {b} {y:e}"
        );
    }
}

#[test]
fn at_rest_the_four_supports_carry_the_launchers_weight() {
    // Over the side from an outer tube, so that every support carries its own share.
    let s = launch(
        "spatial",
        &[
            ("azimuth_deg", 60.0),
            ("tube_lateral_offset", 0.3),
            ("tube_vertical_offset", 0.1),
            ("riding_mass", 500.0),
        ],
    )
    .summary;
    let case = Case::reference()
        .for_model(registry::info("spatial").unwrap())
        .unwrap();
    let key = |k: &str| case.resolved.get(k).unwrap();
    let mass = key("chassis_mass")
        + 2.0 * key("stabilizer_mass")
        + key("turret_mass")
        + key("carriage_mass")
        + key("ramp_mass_per_length") * key("ramp_length")
        + key("rocket_mass")
        + 500.0;
    let weight = key("gravity") * mass;
    let forces: Vec<f64> = ["a_left", "a_right", "d_left", "d_right"]
        .iter()
        .map(|name| s.static_state[&format!("support_force_{name}_n")])
        .collect();
    let carried: f64 = forces.iter().sum();
    eprintln!("weight {weight:.6} N, carried {carried:.6} N by {forces:?}");
    assert!(
        (carried - weight).abs() < 1e-9 * weight,
        "{carried} against {weight}"
    );
    // Fired over the right side, the right supports carry more than the left.
    assert!(forces[1] > forces[0] && forces[3] > forces[2], "{forces:?}");
}

/// At rest the pack is a beam on the trunnions P and the cylinder at l9. About the trunnions'
/// axis the cylinder carries the pack's weight moment q4 cos β l10²/2 less the rocket's, which
/// sits in a tube above the axis at P + z_t n, in front of the trunnions (n = (sin β, 0, cos β)
/// in the turret's frame): l9 F = q4 cos β l10²/2 − G5 z_t sin β. The trunnions take the rest of
/// the weights along n and all of them along e; across the pack, along w = (0, 1, φ), only the
/// weights' share of the roll.
#[test]
fn at_rest_the_cylinder_and_the_trunnions_carry_the_packs_statics() {
    let z_t = 0.25;
    for model in ["spatial", "spatial_4"] {
        let set = [
            ("azimuth_deg", 60.0),
            ("tube_lateral_offset", 0.3),
            ("tube_vertical_offset", z_t),
            ("riding_mass", 500.0),
        ];
        let s = launch(model, &set).summary;
        let mut case = Case::reference();
        for (k, v) in set {
            case = case.with(k, v).unwrap();
        }
        let case = case.for_model(registry::info(model).unwrap()).unwrap();
        let key = |k: &str| case.resolved.get(k).unwrap();
        let rest = |k: &str| s.static_state[k];
        let (g, l9, l10) = (key("gravity"), key("ramp_support"), key("ramp_length"));
        let q4 = key("ramp_mass_per_length") * g;
        let g5 = key("rocket_mass") * g;
        let carried = q4 * l10 + g5 + 500.0 * g;
        let beta = key("elevation_deg").to_radians() - rest("xi1_rad");
        let cylinder = (q4 * beta.cos() * l10 * l10 / 2.0 - g5 * z_t * beta.sin()) / l9;
        let expected = [
            ("cylinder_force_n", cylinder),
            ("pivot_force_normal_n", carried * beta.cos() - cylinder),
            ("pivot_force_along_ramp_n", carried * beta.sin()),
        ];
        for (k, want) in expected {
            let got = rest(k);
            eprintln!("{model}: {k} {got:.1} N, statics {want:.1} N");
            // The deflected pack moves the weights' arms by ~1e-4 of its length.
            assert!(
                (got - want).abs() < 3e-4 * carried,
                "{k}: {got} against {want}"
            );
        }
        // What the tube's height takes off the cylinder, well above that tolerance.
        let rocket_share = g5 * z_t * beta.sin() / l9;
        eprintln!("{model}: the rocket above the axis relieves the cylinder by {rocket_share:.1} N of {carried:.1} N carried");
        assert!(rocket_share > 1e-3 * carried);
        let lateral = rest("pivot_force_lateral_n");
        let share = carried * rest("roll_rad");
        eprintln!("{model}: pivot_force_lateral_n {lateral:.4} N, the weights' share of the roll {share:.4} N");
        assert!(share.abs() > 1e-3, "the pack rolls at rest ({share} N)");
        assert!(
            (lateral - share).abs() < 1e-9 * carried,
            "{lateral} against {share}"
        );
    }
}

fn cli(args: &[&str]) -> serde_json::Value {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args(args)
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

/// The azimuths where a heavy rocket from an outer tube starts and stops lifting the launcher.
fn lift_off_azimuths(range: &str, tube: &str) -> Vec<f64> {
    let v = cli(&[
        "limit",
        "--json",
        "--model",
        "spatial",
        "--vary",
        &format!("azimuth_deg={range}"),
        "--criterion",
        "stable",
        "--set",
        "rocket_mass=6000",
        "--set",
        "thrust_scale=5",
        "--set",
        &format!("tube_lateral_offset={tube}"),
    ]);
    v["flips"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["value"].as_f64().unwrap())
        .collect()
}

#[test]
fn a_heavy_rocket_over_the_side_lifts_the_launcher_where_the_mirror_says() {
    // From the right tube, over the right side; from the left tube, over the left side at the
    // mirrored azimuths (360° less), found by separate searches.
    let right = lift_off_azimuths("0:180", "0.3");
    let left = lift_off_azimuths("180:360", "-0.3");
    eprintln!("lifts off between {right:?} (right) and {left:?} (left)");
    assert_eq!(right.len(), 2, "{right:?}");
    assert!(right[0] > 30.0 && right[0] < 70.0 && right[1] > 90.0 && right[1] < 130.0);
    assert_eq!(left.len(), 2, "{left:?}");
    for (r, l) in right.iter().zip(left.iter().rev()) {
        assert!((r - (360.0 - l)).abs() < 1e-6, "{r} against 360 - {l}");
    }
    // Either side of a flip the verdict differs, and what lifts is a support at A.
    let at = |azimuth: f64| {
        launch(
            "spatial",
            &[
                ("rocket_mass", 6000.0),
                ("thrust_scale", 5.0),
                ("tube_lateral_offset", 0.3),
                ("azimuth_deg", azimuth),
            ],
        )
        .summary
    };
    let (before, after) = (at(right[0] - 1.0), at(right[0] + 1.0));
    assert_eq!((before.stable, after.stable), (Some(true), Some(false)));
    let support = &after.lift_off.as_ref().unwrap().support;
    assert!(support.starts_with("A_"), "{support}");
}

#[test]
fn a_sweep_over_the_azimuth_draws_each_supports_margin_around_the_launcher() {
    let dir = std::env::temp_dir().join(format!("spatial-polar-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_launcher"))
        .args([
            "sweep",
            "--model",
            "spatial",
            "--vary",
            "azimuth_deg=0:360:13",
            "--set",
            "tube_lateral_offset=0.3",
            "--plot",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("sweep-polar-compression.svg")).unwrap();
    for name in ["a_left", "a_right", "d_left", "d_right"] {
        assert!(svg.contains(&format!("support {name}")), "{name}");
    }
    assert!(svg.contains("lift-off") && svg.contains("90° right"));
    assert!(dir.join("sweep-polar-force.png").exists());
    // The table holds each support's columns.
    let table = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert!(table
        .lines()
        .next()
        .unwrap()
        .contains("max_support_force_d_right_n"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn at_azimuth_zero_the_planar_modes_are_the_complete_models_and_the_lateral_ones_apart() {
    for (spatial, complete, n) in [("spatial", "complete", 1), ("spatial_4", "complete_4", 4)] {
        modes_split(spatial, complete, n);
    }
}

/// The modes of a spatial model at azimuth 0: each in the plane of fire or across it, the
/// planar ones the complete model's, the lateral ones the yaw, the roll and N of bending.
fn modes_split(spatial: &str, complete: &str, n: usize) {
    let modes = |model: &str| cli(&["modes", "--json", "--model", model]);
    let (s, c) = (modes(spatial), modes(complete));
    let numbers = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let coordinates: Vec<String> = s["coordinates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect();
    let lateral = |name: &str| name == "roll" || name == "yaw" || name.starts_with("zeta");
    let frequencies = numbers(&s["frequencies_hz"]);
    let mut planar = vec![];
    for (k, f) in frequencies.iter().enumerate() {
        let shape = numbers(&s["modes"][k]);
        let (mut inside, mut outside) = (0.0f64, 0.0f64);
        for (name, x) in coordinates.iter().zip(&shape) {
            if lateral(name) {
                outside = outside.max(x.abs());
            } else {
                inside = inside.max(x.abs());
            }
        }
        // Each mode lies in the plane of fire or across it, never both.
        assert!(
            inside.min(outside) <= 1e-12 * inside.max(outside),
            "mode {k}: {shape:?}"
        );
        if inside > outside {
            planar.push(*f);
        }
        eprintln!(
            "{f:12.6} Hz  {}",
            if inside > outside {
                "planar"
            } else {
                "lateral"
            }
        );
    }
    let complete = numbers(&c["frequencies_hz"]);
    assert_eq!(planar.len(), complete.len());
    for (a, b) in planar.iter().zip(&complete) {
        assert!(
            (a - b).abs() <= 1e-9 * b,
            "{a} Hz against the complete model's {b} Hz"
        );
    }
    // The lateral modes: the turret's yaw, the chassis' roll, the pack's lateral bending.
    assert_eq!(frequencies.len() - planar.len(), 2 + n, "{spatial}");
}

#[test]
fn a_salvo_from_the_central_tube_at_azimuth_zero_is_the_complete_models() {
    use launcher::studies::salvo::{salvo, End, Rocket};
    let settings = Settings {
        output_step: None,
        rtol: 1e-11,
        atol: 1e-14,
        ..Settings::default()
    };
    let rockets = |tubes: &[Option<[f64; 2]>]| -> Vec<Rocket> {
        tubes
            .iter()
            .enumerate()
            .map(|(k, tube)| Rocket {
                mass: 274.0,
                thrust_scale: 1.0,
                ignition: 0.45 * k as f64,
                tube: *tube,
            })
            .collect()
    };
    let run = |model: &str, case: &Case, tubes: &[Option<[f64; 2]>]| {
        salvo(
            case,
            registry::info(model).unwrap(),
            &settings,
            &rockets(tubes),
            End::After(0.3),
        )
        .unwrap()
    };
    let base = Case::reference();
    let central = [Some([0.0, 0.0]); 3];
    let (s, c) = (
        run("spatial", &base, &central),
        run("complete", &base, &[None; 3]),
    );
    assert_eq!(s.free_model, "spatial_free");
    let mut worst = 0.0f64;
    for (a, b) in s.rockets.iter().zip(&c.rockets) {
        for (x, y) in [
            (a.exit_time_s, b.exit_time_s),
            (a.ramp_rate_at_exit_rad_s, b.ramp_rate_at_exit_rad_s),
            (a.tip_velocity_at_exit_m_s, b.tip_velocity_at_exit_m_s),
            (a.min_ground_compression_a_m, b.min_ground_compression_a_m),
        ] {
            worst = worst.max(((x.unwrap() - y.unwrap()) / y.unwrap()).abs());
        }
        assert_eq!(a.at_exit["yaw_rate_at_exit_rad_s"], Some(0.0));
    }
    eprintln!("salvo of 3 from the central tube against complete: {worst:.2e}");
    assert!(worst < 1e-8, "{worst:e}");
    // From tubes to either side, over either side: each rocket's lateral exit is the other's
    // mirrored.
    let right = [Some([0.3, 0.1]), Some([-0.3, 0.1]), Some([0.3, -0.1])];
    let left = right.map(|t| t.map(|[y, z]| [-y, z]));
    let (r, l) = (
        run("spatial", &base.with("azimuth_deg", 70.0).unwrap(), &right),
        run("spatial", &base.with("azimuth_deg", -70.0).unwrap(), &left),
    );
    for (a, b) in r.rockets.iter().zip(&l.rockets) {
        let (x, y) = (
            a.at_exit["yaw_rate_at_exit_rad_s"].unwrap(),
            b.at_exit["yaw_rate_at_exit_rad_s"].unwrap(),
        );
        assert!(
            x.abs() > 1e-5 && (x + y).abs() < 1e-8 * x.abs(),
            "{x} against {y}"
        );
    }
}

#[test]
fn the_best_firing_order_of_a_pack_is_the_best_of_every_order() {
    use launcher::studies::firing_order::{search, Objective};
    use launcher::studies::salvo::{salvo, End, Rocket};
    let base = Case::reference().with("azimuth_deg", 90.0).unwrap();
    let model = registry::info("spatial").unwrap();
    let settings = Settings::default();
    let tubes = [[0.16, 0.08], [-0.16, 0.08], [0.16, -0.08], [-0.16, -0.08]];
    let rocket = Rocket {
        mass: 274.0,
        thrust_scale: 1.0,
        ignition: 0.0,
        tube: None,
    };
    let found = search(
        &base,
        model,
        &settings,
        &tubes,
        0.5,
        rocket,
        Objective::Worst,
    )
    .unwrap();
    assert!(found.exhaustive && found.salvos == 25);
    // Every order fired here, its disturbances written out from the salvo's own fields.
    let disturbances = |order: &[usize]| -> Vec<f64> {
        let rockets: Vec<Rocket> = order
            .iter()
            .enumerate()
            .map(|(k, &i)| Rocket {
                ignition: 0.5 * k as f64,
                tube: Some(tubes[i]),
                ..rocket
            })
            .collect();
        let s = salvo(&base, model, &settings, &rockets, End::After(0.0)).unwrap();
        s.rockets
            .iter()
            .map(|r| {
                let pitch = r.ramp_rate_at_exit_rad_s.unwrap();
                let yaw = r.at_exit["yaw_rate_at_exit_rad_s"].unwrap();
                let beta = r.ramp_angle_at_exit_rad.unwrap();
                (pitch * pitch + (beta.cos() * yaw).powi(2)).sqrt()
            })
            .collect()
    };
    let worst = |d: &[f64]| d.iter().copied().fold(0.0, f64::max);
    let rms = |d: &[f64]| (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    let later = |d: &[f64]| d[1..].iter().copied().fold(0.0, f64::max);
    let worst_of = |order: &[usize]| worst(&disturbances(order));
    let (mut smallest, mut smallest_rms, mut smallest_later) =
        (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for a in 0..4 {
        for b in (0..4).filter(|&b| b != a) {
            for c in (0..4).filter(|&c| c != a && c != b) {
                let d = disturbances(&[a, b, c, 6 - a - b - c]);
                smallest = smallest.min(worst(&d));
                smallest_rms = smallest_rms.min(rms(&d));
                smallest_later = smallest_later.min(later(&d));
            }
        }
    }
    // The other objectives find the best of every order by theirs.
    let by_rms = search(&base, model, &settings, &tubes, 0.5, rocket, Objective::Rms).unwrap();
    let by_later = search(
        &base,
        model,
        &settings,
        &tubes,
        0.5,
        rocket,
        Objective::Later,
    )
    .unwrap();
    eprintln!(
        "rms: best {:?} {:.6e}; after the first: best {:?} {:.6e}",
        by_rms.best.tubes,
        by_rms.best.rms_rad_s,
        by_later.best.tubes,
        by_later.best.worst_later_rad_s
    );
    assert!((by_rms.best.rms_rad_s / smallest_rms - 1.0).abs() < 1e-14);
    assert_eq!(by_later.best.worst_later_rad_s, smallest_later);
    eprintln!(
        "row by row {:.6e} rad/s, best {:?} {:.6e} rad/s",
        found.given.worst_rad_s, found.best.tubes, found.best.worst_rad_s
    );
    assert_eq!(found.best.worst_rad_s, smallest);
    assert_eq!(found.given.worst_rad_s, worst_of(&[0, 1, 2, 3]));
    assert!(found.best.worst_rad_s < found.given.worst_rad_s);
}

#[test]
fn the_forty_tube_example_weighs_what_its_class_weighs_and_fires_its_salvo() {
    use launcher::studies::salvo::{salvo, End, Rocket};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/forty-tube.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let case = Case::from_texts(Some((&text, path)), &[], None).unwrap();
    let model = registry::info("spatial").unwrap();
    // Loaded: one rocket in its tube and 39 riding, 13.7 t in all (the class's public figure).
    let loaded = case.with("riding_mass", 39.0 * 66.0).unwrap();
    let s = simulate(&loaded, model, &Settings::default())
        .unwrap()
        .summary;
    let carried: f64 = ["a_left", "a_right", "d_left", "d_right"]
        .iter()
        .map(|n| s.static_state[&format!("support_force_{n}_n")])
        .sum();
    assert!(
        (carried / 9.81 - 13_700.0).abs() < 1.0,
        "{} kg",
        carried / 9.81
    );
    // Its salvo, the first and the last row of the pack, over the side: every rocket leaves,
    // the launcher stays on its supports, and the outer tubes throw the pack to either side.
    let tubes: Vec<[f64; 2]> = [0.24, -0.24]
        .iter()
        .flat_map(|z| (0..10).map(move |c| [(c as f64 - 4.5) * 0.16, *z]))
        .collect();
    let rockets: Vec<Rocket> = tubes
        .iter()
        .enumerate()
        .map(|(k, t)| Rocket {
            mass: 66.0,
            thrust_scale: 0.25,
            ignition: 0.5 * k as f64,
            tube: Some(*t),
        })
        .collect();
    let base = case.with("azimuth_deg", 90.0).unwrap();
    let fired = salvo(
        &base,
        model,
        &Settings::default(),
        &rockets,
        End::After(0.0),
    )
    .unwrap();
    assert!(fired.stable && fired.rockets.iter().all(|r| r.exit_time_s.is_some()));
    let yaw = |k: usize| fired.rockets[k].at_exit["yaw_rate_at_exit_rad_s"].unwrap();
    assert!(yaw(0) * yaw(9) < 0.0, "{} and {}", yaw(0), yaw(9));
}
