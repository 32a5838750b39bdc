//! One table per concern: the quantities of a launch summary (key, label, unit, scale, how to
//! read them), the verdicts, and the time-series plots. The summary text, the sweep's CSV
//! columns, the plots and the command-line tests all read these tables.

use crate::launch::Summary;

/// A number of the summary.
pub struct Quantity {
    /// Its JSON and CSV key.
    pub key: &'static str,
    /// What it is, for people.
    pub label: &'static str,
    /// The unit it is shown in.
    pub unit: &'static str,
    /// Shown value = value × scale.
    pub scale: f64,
    /// Digits after the point when shown.
    pub digits: usize,
    /// How to read it.
    pub read: fn(&Summary) -> Option<f64>,
}

/// The summary's numbers, in the order they are shown.
pub static SUMMARY: &[Quantity] = &[
    Quantity {
        key: "release_time_s",
        label: "release",
        unit: "ms",
        scale: 1e3,
        digits: 6,
        read: |s| s.release_time_s,
    },
    Quantity {
        key: "exit_time_s",
        label: "exit",
        unit: "s",
        scale: 1.0,
        digits: 9,
        read: |s| s.exit_time_s,
    },
    Quantity {
        key: "exit_speed_m_s",
        label: "exit speed",
        unit: "m/s",
        scale: 1.0,
        digits: 4,
        read: |s| s.exit_speed_m_s,
    },
    Quantity {
        key: "tip_deflection_at_exit_m",
        label: "tip deflection at exit",
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s| s.tip_deflection_at_exit_m,
    },
    Quantity {
        key: "tip_velocity_at_exit_m_s",
        label: "tip velocity at exit",
        unit: "m/s",
        scale: 1.0,
        digits: 5,
        read: |s| s.tip_velocity_at_exit_m_s,
    },
    Quantity {
        key: "ramp_angle_at_exit_rad",
        label: "tip direction at exit",
        unit: "deg",
        scale: 180.0 / std::f64::consts::PI,
        digits: 5,
        read: |s| s.ramp_angle_at_exit_rad,
    },
    Quantity {
        key: "ramp_rate_at_exit_rad_s",
        label: "tip turning rate at exit",
        unit: "rad/s",
        scale: 1.0,
        digits: 5,
        read: |s| s.ramp_rate_at_exit_rad_s,
    },
    Quantity {
        key: "min_ground_compression_a_m",
        label: "min compression under A",
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s| s.extremes.min_ground_compression_a_m,
    },
    Quantity {
        key: "min_ground_compression_a_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.min_ground_compression_a_time_s,
    },
    Quantity {
        key: "min_ground_compression_d_m",
        label: "min compression under D",
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s| s.extremes.min_ground_compression_d_m,
    },
    Quantity {
        key: "min_ground_compression_d_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.min_ground_compression_d_time_s,
    },
    Quantity {
        key: "max_abs_tip_deflection_m",
        label: "max |tip deflection|",
        unit: "mm",
        scale: 1e3,
        digits: 4,
        read: |s| s.extremes.max_abs_tip_deflection_m,
    },
    Quantity {
        key: "max_abs_tip_deflection_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.max_abs_tip_deflection_time_s,
    },
    Quantity {
        key: "min_support_force_a_n",
        label: "min force on A",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("min_support_force_a_n"),
    },
    Quantity {
        key: "min_support_force_a_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("min_support_force_a_time_s"),
    },
    Quantity {
        key: "max_support_force_a_n",
        label: "max force on A",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_support_force_a_n"),
    },
    Quantity {
        key: "max_support_force_a_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_support_force_a_time_s"),
    },
    Quantity {
        key: "min_support_force_d_n",
        label: "min force on D",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("min_support_force_d_n"),
    },
    Quantity {
        key: "min_support_force_d_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("min_support_force_d_time_s"),
    },
    Quantity {
        key: "max_support_force_d_n",
        label: "max force on D",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_support_force_d_n"),
    },
    Quantity {
        key: "max_support_force_d_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_support_force_d_time_s"),
    },
    Quantity {
        key: "max_girder_force_n",
        label: "max |girder force|",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_girder_force_n"),
    },
    Quantity {
        key: "max_girder_force_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_girder_force_time_s"),
    },
    Quantity {
        key: "max_cylinder_force_n",
        label: "max cylinder force",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_cylinder_force_n"),
    },
    Quantity {
        key: "max_cylinder_force_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_cylinder_force_time_s"),
    },
    Quantity {
        key: "max_pivot_force_along_ramp_n",
        label: "max pivot force along ramp",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_pivot_force_along_ramp_n"),
    },
    Quantity {
        key: "max_pivot_force_along_ramp_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_pivot_force_along_ramp_time_s"),
    },
    Quantity {
        key: "max_pivot_force_normal_n",
        label: "max pivot force normal",
        unit: "kN",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_pivot_force_normal_n"),
    },
    Quantity {
        key: "max_pivot_force_normal_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_pivot_force_normal_time_s"),
    },
    Quantity {
        key: "max_abs_ramp_bending_moment_at_support_n_m",
        label: "max |M| over cylinder",
        unit: "kN m",
        scale: 1e-3,
        digits: 3,
        read: |s| {
            s.extremes
                .loads
                .get("max_abs_ramp_bending_moment_at_support_n_m")
        },
    },
    Quantity {
        key: "max_abs_ramp_bending_moment_at_support_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| {
            s.extremes
                .loads
                .get("max_abs_ramp_bending_moment_at_support_time_s")
        },
    },
    Quantity {
        key: "max_abs_ramp_bending_moment_n_m",
        label: "max |M| along the ramp",
        unit: "kN m",
        scale: 1e-3,
        digits: 3,
        read: |s| s.extremes.loads.get("max_abs_ramp_bending_moment_n_m"),
    },
    Quantity {
        key: "max_abs_ramp_bending_moment_at_m",
        label: "  at λ",
        unit: "m",
        scale: 1.0,
        digits: 3,
        read: |s| s.extremes.loads.get("max_abs_ramp_bending_moment_at_m"),
    },
    Quantity {
        key: "max_abs_ramp_bending_moment_time_s",
        label: "  at",
        unit: "s",
        scale: 1.0,
        digits: 6,
        read: |s| s.extremes.loads.get("max_abs_ramp_bending_moment_time_s"),
    },
    Quantity {
        key: "max_ramp_bending_stress_pa",
        label: "max ramp stress M/W",
        unit: "MPa",
        scale: 1e-6,
        digits: 3,
        read: |s| s.extremes.loads.get("max_ramp_bending_stress_pa"),
    },
    Quantity {
        key: "lift_off_time_s",
        label: "lift-off",
        unit: "s",
        scale: 1.0,
        digits: 9,
        read: |s| s.lift_off.as_ref().map(|l| l.time_s),
    },
];

/// A verdict of the summary.
pub struct Verdict {
    /// Its JSON and CSV key.
    pub key: &'static str,
    /// The criterion, for people.
    pub label: &'static str,
    /// How to read it (None: the model cannot judge it).
    pub read: fn(&Summary) -> Option<bool>,
}

/// The paper's stability criteria.
pub static VERDICTS: &[Verdict] = &[
    Verdict {
        key: "stable",
        label: "launcher stable (both supports on the ground throughout)",
        read: |s| s.stable,
    },
    Verdict {
        key: "ramp_within_allowable",
        label: "ramp within the allowable tip deflection",
        read: |s| s.ramp_within_allowable,
    },
    Verdict {
        key: "tip_rising_at_exit",
        label: "tip not moving towards the ground at exit",
        read: |s| s.tip_rising_at_exit,
    },
    Verdict {
        key: "ramp_stress_within_allowable",
        label: "ramp's bending stress within the allowable stress",
        read: |s| s.ramp_stress_within_allowable,
    },
];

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
];

/// A value in a table: shortest text that reads back as the same number.
pub fn cell(v: Option<f64>) -> String {
    v.map(crate::case::values::number).unwrap_or_default()
}
