//! Writing results: the human-readable summary, the time-series CSV, the summary JSON.

use std::fmt::Write as _;
use std::path::Path;

use crate::criteria::Summary;
use crate::error::Error;
use crate::launch::Sample;

/// The header of the time-series CSV.
pub const SERIES_HEADER: [&str; 14] = [
    "t_s",
    "xi0_m",
    "xi1_rad",
    "xi2_m",
    "xi3_m",
    "dxi0_m_s",
    "dxi1_rad_s",
    "dxi2_m_s",
    "dxi3_m_s",
    "ground_compression_a_m",
    "ground_compression_d_m",
    "thrust_n",
    "sag_m",
    "in_model",
];

fn opt(v: Option<f64>, unit: &str, scale: f64, digits: usize) -> String {
    v.map(|v| format!("{:.*} {unit}", digits, v * scale))
        .unwrap_or_else(|| "–".into())
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "yes"
    } else {
        "NO"
    }
}

/// A short human-readable summary with the verdicts.
pub fn summary_text(s: &Summary, allowable_tip_deflection: f64) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Launch ({} model, {}, rocket {} kg)",
        s.model, s.thrust, s.rocket_mass_kg
    );
    let st = &s.static_state;
    let _ = writeln!(
        o,
        "  static state      ξ0 = {:.4} mm, ξ1 = {:.4} mrad, ξ3 = {:.4} mm; Δ_A = {:.4} mm, Δ_D = {:.4} mm",
        st.xi0_m * 1e3,
        st.xi1_rad * 1e3,
        st.xi3_m * 1e3,
        st.ground_compression_a_m * 1e3,
        st.ground_compression_d_m * 1e3
    );
    let _ = writeln!(
        o,
        "  release           t = {}",
        opt(s.release_time_s, "ms", 1e3, 6)
    );
    let _ = writeln!(
        o,
        "  exit              t = {}, speed {}",
        opt(s.exit_time_s, "s", 1.0, 9),
        opt(s.exit_speed_m_s, "m/s", 1.0, 4)
    );
    let _ = writeln!(
        o,
        "  tip at exit       ξ3 = {}, ξ̇3 = {}",
        opt(s.tip_deflection_at_exit_m, "mm", 1e3, 4),
        opt(s.tip_velocity_at_exit_m_s, "m/s", 1.0, 5)
    );
    let _ = writeln!(
        o,
        "  min Δ_A           {:.4} mm at t = {:.6} s",
        s.min_ground_compression_a_m * 1e3,
        s.min_ground_compression_a_time_s
    );
    let _ = writeln!(
        o,
        "  min Δ_D           {:.4} mm at t = {:.6} s",
        s.min_ground_compression_d_m * 1e3,
        s.min_ground_compression_d_time_s
    );
    let _ = writeln!(
        o,
        "  max |ξ3|          {:.4} mm at t = {:.6} s (allowable {:.4} mm)",
        s.max_abs_tip_deflection_m * 1e3,
        s.max_abs_tip_deflection_time_s,
        allowable_tip_deflection * 1e3
    );
    if let Some(l) = s.lift_off {
        let _ = writeln!(
            o,
            "  LIFT-OFF          support {} at t = {:.9} s; results after it are outside the model",
            l.support, l.time_s
        );
    }
    if s.thrust_clamped {
        let _ = writeln!(
            o,
            "  note              the thrust fit went negative and was clamped to 0"
        );
    }
    let _ = writeln!(o, "Verdicts");
    let _ = writeln!(
        o,
        "  launcher stable (Δ_A, Δ_D ≥ 0 throughout)     {}",
        verdict(s.stable)
    );
    let _ = writeln!(
        o,
        "  ramp within allowable tip deflection          {}",
        verdict(s.ramp_within_allowable)
    );
    let _ = writeln!(
        o,
        "  tip not moving towards the ground at exit     {}",
        verdict(s.tip_rising_at_exit)
    );
    o
}

/// Write the time series as CSV.
pub fn write_series(
    path: &Path,
    series: &[Sample],
    outside_after: Option<f64>,
) -> Result<(), Error> {
    let file_err = |e: &dyn std::fmt::Display| Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    };
    let mut w = csv::Writer::from_path(path).map_err(|e| file_err(&e))?;
    w.write_record(SERIES_HEADER).map_err(|e| file_err(&e))?;
    for p in series {
        let in_model = outside_after.is_none_or(|t| p.t <= t);
        let row = [
            p.t, p.q[0], p.q[1], p.q[2], p.q[3], p.dq[0], p.dq[1], p.dq[2], p.dq[3], p.delta_a,
            p.delta_d, p.thrust, -p.q[3],
        ];
        let mut record: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        record.push(if in_model { "1".into() } else { "0".into() });
        w.write_record(&record).map_err(|e| file_err(&e))?;
    }
    w.flush().map_err(|e| file_err(&e))
}

/// Write a text file, creating its folder.
pub fn write_file(path: &Path, content: &str) -> Result<(), Error> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::File {
            path: dir.display().to_string(),
            reason: e.to_string(),
        })?;
    }
    std::fs::write(path, content).map_err(|e| Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// Read a text file.
pub fn read_file(path: &Path) -> Result<String, Error> {
    std::fs::read_to_string(path).map_err(|e| Error::File {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}
