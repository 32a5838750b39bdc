//! One table per concern: the quantities of a launch summary (key, label, unit, scale, how to
//! read them), the verdicts, and the time-series plots. The summary text, the sweep's CSV
//! columns, the plots and the command-line tests all read these tables.

use std::borrow::Cow;

use crate::launch::Summary;
use crate::model::ModelInfo;

/// A number of the summary.
#[derive(Clone)]
pub struct Quantity {
    /// Its JSON and CSV key.
    pub key: Cow<'static, str>,
    /// What it is, for people.
    pub label: Cow<'static, str>,
    /// The unit it is shown in.
    pub unit: &'static str,
    /// Shown value = value × scale.
    pub scale: f64,
    /// Digits after the point when shown.
    pub digits: usize,
    /// How to read it, given its key.
    pub read: fn(&Summary, &str) -> Option<f64>,
}

impl Quantity {
    /// Its value in a summary.
    pub fn value(&self, s: &Summary) -> Option<f64> {
        (self.read)(s, &self.key)
    }
}

/// The summary's numbers for a model, in the order they are shown: the table's, each
/// support's own after its end's where an end has more than one support (`a_left`,
/// `a_right`: their smallest compressions after the end's, their forces after the end's).
pub fn summary_quantities(info: &ModelInfo) -> Vec<Quantity> {
    let sided = |prefix: &str, keys: &mut dyn Iterator<Item = &str>| -> Vec<String> {
        keys.filter_map(|k| k.strip_prefix(prefix))
            .filter(|name| name.contains('_'))
            .map(str::to_string)
            .collect()
    };
    let compressed = sided(
        "ground_compression_",
        &mut info.outputs.iter().map(|o| o.key),
    );
    let forced = sided("support_force_", &mut info.observed.iter().map(|o| o.key));
    // A value keyed `<stem>_<SI unit>` and its time `<stem>_time_s`.
    let pair = |(stem, si): (String, &str), label: String, unit, scale, digits, read| {
        [
            Quantity {
                key: format!("{stem}_{si}").into(),
                label: label.into(),
                unit,
                scale,
                digits,
                read,
            },
            Quantity {
                key: format!("{stem}_time_s").into(),
                label: "  at".into(),
                unit: "s",
                scale: 1.0,
                digits: 6,
                read,
            },
        ]
    };
    let mut out = vec![];
    for q in SUMMARY {
        out.push(q.clone());
        // After the end's last row, each of its supports'.
        let end = |k: &str, prefix: &str| {
            k.strip_prefix(prefix)
                .and_then(|rest| rest.strip_suffix("_time_s"))
                .map(str::to_string)
        };
        if let Some(e) = end(&q.key, "min_ground_compression_") {
            for name in compressed
                .iter()
                .filter(|n| n.split('_').next() == Some(&e))
            {
                out.extend(pair(
                    (format!("min_ground_compression_{name}"), "m"),
                    format!("  under {name}"),
                    "mm",
                    1e3,
                    4,
                    |s, k| s.extremes.supports.get(k).copied().flatten(),
                ));
            }
        }
        if let Some(e) = end(&q.key, "max_support_force_") {
            for name in forced.iter().filter(|n| n.split('_').next() == Some(&e)) {
                for bound in ["min", "max"] {
                    out.extend(pair(
                        (format!("{bound}_support_force_{name}"), "n"),
                        format!("  {bound} force on {name}"),
                        "kN",
                        1e-3,
                        3,
                        |s, k| s.extremes.loads.get(k),
                    ));
                }
            }
        }
    }
    out
}

/// The summary's numbers, in the order they are shown.
pub static SUMMARY: &[Quantity] = &[
    Quantity {
        key: Cow::Borrowed("release_time_s"),
        label: Cow::Borrowed("release"),
        unit: "ms",
        scale: 1e3,
        digits: 6,
        read: |s, _| s.release_time_s,
    },
    Quantity {
        key: Cow::Borrowed("exit_time_s"),
        label: Cow::Borrowed("exit"),
        unit: "s",
        scale: 1.0,
        digits: 9,
        read: |s, _| s.exit_time_s,
    },
    Quantity {
        key: Cow::Borrowed("exit_speed_m_s"),
        label: Cow::Borrowed("exit speed"),
        unit: "m/s",
        scale: 1.0,
        digits: 4,
        read: |s, _| s.exit_speed_m_s,
    },
    Quantity {
        key: Cow::Borrowed("tip_deflection_at_exit_m"),
        label: Cow::Borrowed("tip deflection at exit"),
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s, _| s.tip_deflection_at_exit_m,
    },
    Quantity {
        key: Cow::Borrowed("tip_velocity_at_exit_m_s"),
        label: Cow::Borrowed("tip velocity at exit"),
        unit: "m/s",
        scale: 1.0,
        digits: 5,
        read: |s, _| s.tip_velocity_at_exit_m_s,
    },
    Quantity {
        key: Cow::Borrowed("ramp_angle_at_exit_rad"),
        label: Cow::Borrowed("tip direction at exit"),
        unit: "deg",
        scale: 180.0 / std::f64::consts::PI,
        digits: 5,
        read: |s, _| s.ramp_angle_at_exit_rad,
    },
    Quantity {
        key: Cow::Borrowed("ramp_rate_at_exit_rad_s"),
        label: Cow::Borrowed("tip turning rate at exit"),
        unit: "rad/s",
        scale: 1.0,
        digits: 5,
        read: |s, _| s.ramp_rate_at_exit_rad_s,
    },
    Quantity {
        key: Cow::Borrowed("lateral_tip_deflection_at_exit_m"),
        label: Cow::Borrowed("lateral tip at exit"),
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s, k| s.at_exit.get(k).copied().flatten(),
    },
    Quantity {
        key: Cow::Borrowed("lateral_tip_velocity_at_exit_m_s"),
        label: Cow::Borrowed("lateral tip velocity"),
        unit: "m/s",
        scale: 1.0,
        digits: 5,
        read: |s, k| s.at_exit.get(k).copied().flatten(),
    },
    Quantity {
        key: Cow::Borrowed("yaw_rate_at_exit_rad_s"),
        label: Cow::Borrowed("tube yaw rate at exit"),
        unit: "rad/s",
        scale: 1.0,
        digits: 5,
        read: |s, k| s.at_exit.get(k).copied().flatten(),
    },
    Quantity {
        key: Cow::Borrowed("rocket_lateral_velocity_at_exit_m_s"),
        label: Cow::Borrowed("rocket lateral velocity"),
        unit: "m/s",
        scale: 1.0,
        digits: 5,
        read: |s, k| s.at_exit.get(k).copied().flatten(),
    },
    Quantity {
        key: Cow::Borrowed("min_ground_compression_a_m"),
        label: Cow::Borrowed("min compression under A"),
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s, _| s.extremes.min_ground_compression_a_m,
    },
    Quantity {
        key: Cow::Borrowed("min_ground_compression_a_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, _| s.extremes.min_ground_compression_a_time_s,
    },
    Quantity {
        key: Cow::Borrowed("min_ground_compression_d_m"),
        label: Cow::Borrowed("min compression under D"),
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s, _| s.extremes.min_ground_compression_d_m,
    },
    Quantity {
        key: Cow::Borrowed("min_ground_compression_d_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, _| s.extremes.min_ground_compression_d_time_s,
    },
    Quantity {
        key: Cow::Borrowed("max_abs_tip_deflection_m"),
        label: Cow::Borrowed("max |tip deflection|"),
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s, _| s.extremes.max_abs_tip_deflection_m,
    },
    Quantity {
        key: Cow::Borrowed("max_abs_tip_deflection_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, _| s.extremes.max_abs_tip_deflection_time_s,
    },
    Quantity {
        key: Cow::Borrowed("min_support_force_a_n"),
        label: Cow::Borrowed("min force on A"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("min_support_force_a_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_support_force_a_n"),
        label: Cow::Borrowed("max force on A"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_support_force_a_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("min_support_force_d_n"),
        label: Cow::Borrowed("min force on D"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("min_support_force_d_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_support_force_d_n"),
        label: Cow::Borrowed("max force on D"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_support_force_d_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_girder_force_n"),
        label: Cow::Borrowed("max |girder force|"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_girder_force_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_cylinder_force_n"),
        label: Cow::Borrowed("max cylinder force"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_cylinder_force_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_along_ramp_n"),
        label: Cow::Borrowed("max pivot force along ramp"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_along_ramp_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_normal_n"),
        label: Cow::Borrowed("max pivot force normal"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_normal_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_lateral_n"),
        label: Cow::Borrowed("max pivot force across"),
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_pivot_force_lateral_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_at_support_n_m"),
        label: Cow::Borrowed("max |M| over cylinder"),
        unit: "kN m",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_at_support_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_lateral_bending_moment_at_pivot_n_m"),
        label: Cow::Borrowed("max |lateral M| at pivot"),
        unit: "kN m",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_lateral_bending_moment_at_pivot_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_n_m"),
        label: Cow::Borrowed("max |M| along the ramp"),
        unit: "kN m",
        scale: 1e-3,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_at_m"),
        label: Cow::Borrowed("  at λ"),
        unit: "m",
        scale: 1.0,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_abs_ramp_bending_moment_time_s"),
        label: Cow::Borrowed("  at"),
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("max_ramp_bending_stress_pa"),
        label: Cow::Borrowed("max ramp stress M/W"),
        unit: "MPa",
        scale: 1e-6,
        digits: 3,
        read: |s, k| s.extremes.loads.get(k),
    },
    Quantity {
        key: Cow::Borrowed("lift_off_time_s"),
        label: Cow::Borrowed("lift-off"),
        unit: "s",
        scale: 1.0,
        digits: 9,
        read: |s, _| s.lift_off.as_ref().map(|l| l.time_s),
    },
];

pub use crate::launch::summary::{Verdict, VERDICTS};

/// Whether a verdict is one of the free motion after the exit (judged only where followed).
pub fn after_exit_verdict(key: &str) -> bool {
    key.ends_with("_after_exit")
}

/// A line of a time-series plot: a series column, its legend, and the scale it is drawn at.
pub struct Line {
    /// The column key.
    pub column: &'static str,
    /// Its legend.
    pub legend: &'static str,
}

/// A time-series plot.
pub struct Plot {
    /// File stem (`rocket-travel`).
    pub name: &'static str,
    /// Title.
    pub title: &'static str,
    /// y-axis label, with its unit.
    pub y_label: &'static str,
    /// Drawn value = value × scale.
    pub scale: f64,
    /// The lines.
    pub lines: &'static [Line],
    /// Whether zero must be on the axis (a margin to zero is the point of the plot).
    pub include_zero: bool,
    /// Whether to draw ± the allowable tip deflection.
    pub allowable: bool,
}

/// The time histories of a launch.
pub static PLOTS: &[Plot] = &[
    Plot {
        name: "thrust",
        title: "Thrust on the rocket, as used",
        y_label: "thrust F [kN]",
        scale: 1e-3,
        lines: &[Line {
            column: "thrust_n",
            legend: "F",
        }],
        include_zero: true,
        allowable: false,
    },
    Plot {
        name: "rocket-travel",
        title: "Rocket travel along the ramp",
        y_label: "travel ξ2 [m]",
        scale: 1.0,
        lines: &[Line {
            column: "xi2_m",
            legend: "ξ2",
        }],
        include_zero: true,
        allowable: false,
    },
    Plot {
        name: "ground-compression",
        title: "Ground compression under the supports",
        y_label: "compression [mm] (a support lifts off at 0)",
        scale: 1e3,
        lines: &[
            Line {
                column: "ground_compression_a_m",
                legend: "under A",
            },
            Line {
                column: "ground_compression_d_m",
                legend: "under D",
            },
        ],
        // Not stretched to zero, which would flatten the changes a finding is about.
        include_zero: false,
        allowable: false,
    },
    Plot {
        name: "tip-deflection",
        title: "Sag of the ramp tip: its deflection towards the ground, −ξ3",
        y_label: "sag of the tip [mm]",
        scale: 1e3,
        lines: &[Line {
            column: "sag_m",
            legend: "sag",
        }],
        include_zero: true,
        allowable: true,
    },
    Plot {
        name: "tip-velocity",
        title: "Velocity of the ramp tip's deflection, dξ3/dt (positive: away from the ground)",
        y_label: "dξ3/dt [m/s]",
        scale: 1.0,
        lines: &[Line {
            column: "tip_deflection_rate_m_s",
            legend: "dξ3/dt",
        }],
        include_zero: true,
        allowable: false,
    },
    Plot {
        name: "support-forces",
        title: "Forces of the ground on supports A and D",
        y_label: "force [kN]",
        scale: 1e-3,
        lines: &[
            Line {
                column: "support_force_a_n",
                legend: "on A",
            },
            Line {
                column: "support_force_d_n",
                legend: "on D",
            },
        ],
        include_zero: false,
        allowable: false,
    },
    Plot {
        name: "girder-force",
        title: "Force in the chassis-stabilizer girder connection",
        y_label: "force [kN]",
        scale: 1e-3,
        lines: &[Line {
            column: "girder_force_n",
            legend: "girder",
        }],
        include_zero: false,
        allowable: false,
    },
    Plot {
        name: "cylinder-force",
        title: "Force of the elevating cylinder on the ramp",
        y_label: "force [kN]",
        scale: 1e-3,
        lines: &[Line {
            column: "cylinder_force_n",
            legend: "cylinder",
        }],
        include_zero: false,
        allowable: false,
    },
    Plot {
        name: "pivot-force",
        title: "Force of the pivot on the ramp",
        y_label: "force [kN]",
        scale: 1e-3,
        lines: &[
            Line {
                column: "pivot_force_along_ramp_n",
                legend: "along the ramp",
            },
            Line {
                column: "pivot_force_normal_n",
                legend: "normal to the ramp",
            },
        ],
        include_zero: true,
        allowable: false,
    },
    Plot {
        name: "pivot-force-lateral",
        title: "Force of the pivot on the ramp across it (to the right of the line of fire)",
        y_label: "force [kN]",
        scale: 1e-3,
        lines: &[Line {
            column: "pivot_force_lateral_n",
            legend: "across the ramp",
        }],
        include_zero: true,
        allowable: false,
    },
    Plot {
        name: "ramp-bending-moment",
        title: "Bending moment of the ramp over the elevating cylinder (negative: hogging)",
        y_label: "moment [kN m]",
        scale: 1e-3,
        lines: &[Line {
            column: "ramp_bending_moment_at_support_n_m",
            legend: "at l9",
        }],
        include_zero: false,
        allowable: false,
    },
    Plot {
        name: "ramp-lateral-bending-moment",
        title: "Lateral bending moment of the ramp at the pivot",
        y_label: "moment [kN m]",
        scale: 1e-3,
        lines: &[Line {
            column: "ramp_lateral_bending_moment_at_pivot_n_m",
            legend: "at P",
        }],
        include_zero: true,
        allowable: false,
    },
];

/// A value in a table: shortest text that reads back as the same number.
pub fn cell(v: Option<f64>) -> String {
    v.map(crate::case::values::number).unwrap_or_default()
}
