//! Whether a launcher's geometry can be built: each key may be in range on its own and the
//! whole still be nonsense (a pivot under the ground, a turret far beyond the supports). One
//! table of rules, each over keys of the chassis frame (docs/model.md, "Kinematics": x from
//! support D towards support A, heights above C, C at `cm_height` above the ground); a rule
//! applies to a model that has all its keys.

/// What a rule found: a launcher that cannot be built is refused, one that is merely unusual
/// is run with a warning.
pub struct Finding {
    /// Refused (true) or warned about.
    pub refuse: bool,
    /// The key to blame.
    pub key: &'static str,
    /// Why, with the values.
    pub reason: String,
}

/// One rule of consistency between keys.
pub struct Rule {
    /// The keys it reads (a model without one of them is not checked).
    pub keys: &'static [&'static str],
    /// The check, reading a key's value.
    pub check: fn(&dyn Fn(&str) -> f64) -> Option<Finding>,
}

/// A point above C at height `z` over C is below the ground.
fn below_ground(key: &'static str, what: &str, cm_height: f64, z: f64) -> Option<Finding> {
    let height = cm_height + z;
    (height < 0.0).then(|| Finding {
        refuse: true,
        key,
        reason: format!(
            "{what} would be {:.3} m below the ground ({key} = {z} m is its height above C, and C stands {cm_height} m above the ground, cm_height)",
            -height
        ),
    })
}

/// A point at `x` along the chassis lies beyond a support line (A at `support_a`, D at
/// −`support_d`).
fn beyond_supports(key: &'static str, what: &str, x: f64, a: f64, d: f64) -> Option<Finding> {
    let (by, support) = if x > a {
        (x - a, "A")
    } else if x < -d {
        (-d - x, "D")
    } else {
        return None;
    };
    Some(Finding {
        refuse: false,
        key,
        reason: format!(
            "{what} lies {by:.3} m beyond support {support} ({key} = {x} m; the supports are at {a} m and −{d} m): its loads reach the ground outside the supports' span, which a chassis does not carry"
        ),
    })
}

/// The rules.
pub static RULES: &[Rule] = &[
    Rule {
        keys: &["cm_height", "pivot_z"],
        check: |v| below_ground("pivot_z", "the pivot P", v("cm_height"), v("pivot_z")),
    },
    Rule {
        keys: &["cm_height", "turret_z"],
        check: |v| {
            below_ground(
                "turret_z",
                "the top construction E",
                v("cm_height"),
                v("turret_z"),
            )
        },
    },
    Rule {
        keys: &["cm_height", "carriage_z"],
        check: |v| {
            below_ground(
                "carriage_z",
                "the carriage L",
                v("cm_height"),
                v("carriage_z"),
            )
        },
    },
    Rule {
        keys: &["pivot_x", "support_a", "support_d"],
        check: |v| {
            beyond_supports(
                "pivot_x",
                "the pivot P",
                v("pivot_x"),
                v("support_a"),
                v("support_d"),
            )
        },
    },
    Rule {
        keys: &["turret_x", "support_a", "support_d"],
        check: |v| {
            beyond_supports(
                "turret_x",
                "the turret (the top construction E and the carriage L)",
                v("turret_x"),
                v("support_a"),
                v("support_d"),
            )
        },
    },
];

/// Every finding of the rules that apply, `value` reading a key (None: the model lacks it).
pub fn findings(value: &dyn Fn(&str) -> Option<f64>) -> Vec<Finding> {
    RULES
        .iter()
        .filter(|r| r.keys.iter().all(|k| value(k).is_some()))
        .filter_map(|r| (r.check)(&|k| value(k).unwrap_or(f64::NAN)))
        .collect()
}

/// The fraction of the ramp below which the overhang beyond the cylinder is too short for a
/// ramp of several shape functions: measured on the reference launcher, the integration
/// stalls at 0.8 % (0.05 m of 6.3 m) with 2, 4 and 6 functions and runs at 1.6 %.
pub const SHORTEST_OVERHANG: f64 = 0.02;

/// A warning when the overhang beyond the cylinder is too short for `shape_functions` ramp
/// shape functions: the tip's own mode stiffens as the overhang shrinks, until the mass
/// matrix turns singular or the integrator stalls on that mode.
pub fn short_overhang(
    value: &dyn Fn(&str) -> Option<f64>,
    shape_functions: usize,
) -> Option<String> {
    let (length, support) = (value("ramp_length")?, value("ramp_support")?);
    let overhang = length - support;
    (shape_functions > 1 && overhang < SHORTEST_OVERHANG * length).then(|| {
        format!(
            "the ramp's overhang beyond the cylinder, ramp_length − ramp_support = {overhang:.3} m ({:.1} % of the ramp), is short for {shape_functions} shape functions: the tip's mode stiffens as it shrinks, until the mass matrix turns singular or the integration stalls; give an overhang of at least {:.0} % of the ramp, or use one shape function (`ramp_modes` 1)",
            100.0 * overhang / length,
            100.0 * SHORTEST_OVERHANG
        )
    })
}
