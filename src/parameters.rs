//! Launcher parameters: the keys of MODEL.md's reference table, the built-in reference
//! launcher, reading from TOML and `KEY=VALUE` overrides, and validation.

use std::fmt::Write as _;

use crate::error::Error;

/// A launcher, SI units except `elevation_deg`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Launcher {
    /// g, gravitational acceleration [m/s²].
    pub gravity: f64,
    /// G1/g, chassis, cab and driving aggregates [kg].
    pub chassis_mass: f64,
    /// G6/g, each of the stabilizers A and D [kg].
    pub stabilizer_mass: f64,
    /// G2/g, top construction [kg].
    pub turret_mass: f64,
    /// G3/g, carriage [kg].
    pub carriage_mass: f64,
    /// q4/g, ramp mass per length [kg/m].
    pub ramp_mass_per_length: f64,
    /// G5/g, rocket [kg].
    pub rocket_mass: f64,
    /// c, ground stiffness under each support [N/m].
    pub ground_stiffness: f64,
    /// cs, chassis–stabilizer girder connection [N/m].
    pub girder_stiffness: f64,
    /// l5, girder arm [m].
    pub girder_arm: f64,
    /// E, ramp elasticity modulus [Pa].
    pub ramp_modulus: f64,
    /// I_y,r, ramp area moment [m⁴].
    pub ramp_area_moment: f64,
    /// J_r, ramp rotary inertia about P [kg m²]; q4·l10³/(3g) when not given (paper model).
    pub ramp_rotary_inertia: Option<f64>,
    /// J_C, pitch inertia of the bottom construction about C [kg m²]; m1·(l3 + l4)²/12 when
    /// not given (complete model; the paper has none).
    pub chassis_pitch_inertia: Option<f64>,
    /// μ, rocket–ramp friction coefficient.
    pub friction: f64,
    /// α, elevation angle [degrees].
    pub elevation_deg: f64,
    /// l1, pivot P offset from C along x [m].
    pub pivot_x: f64,
    /// l7, pivot P height above C [m].
    pub pivot_z: f64,
    /// l2, E and L offset from C along x [m].
    pub turret_x: f64,
    /// l11, E height above C [m].
    pub turret_z: f64,
    /// l8, L height above C [m].
    pub carriage_z: f64,
    /// l3, C to support A [m].
    pub support_a: f64,
    /// l4, C to support D [m].
    pub support_d: f64,
    /// l6, C above the ground [m].
    pub cm_height: f64,
    /// l9, pivot to the elevating cylinder along the ramp [m].
    pub ramp_support: f64,
    /// l10, ramp length [m].
    pub ramp_length: f64,
    /// Number of engines, 3 or 4 (selects the paper's thrust fit).
    pub engines: f64,
    /// Allowable ramp-tip deflection [m].
    pub allowable_tip_deflection: f64,
}

/// What a key is, for validation and for the parameter table.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    /// A mass, stiffness, modulus or length that must be positive.
    Positive,
    /// A coordinate offset: any finite value.
    Offset,
    /// Any non-negative value.
    NonNegative,
    /// Elevation in degrees, inside (0, 90).
    Elevation,
    /// The number of engines.
    Engines,
}

/// Every key: name, kind, unit, meaning.
pub const KEYS: &[(&str, &str, &str)] = &[
    ("gravity", "m/s²", "gravitational acceleration g"),
    (
        "chassis_mass",
        "kg",
        "G1/g: chassis, cab, driving aggregates",
    ),
    ("stabilizer_mass", "kg", "G6/g: each of A and D"),
    ("turret_mass", "kg", "G2/g: top construction"),
    ("carriage_mass", "kg", "G3/g: carriage"),
    ("ramp_mass_per_length", "kg/m", "q4/g: launch ramp"),
    ("rocket_mass", "kg", "G5/g: rocket"),
    ("ground_stiffness", "N/m", "c: each support"),
    (
        "girder_stiffness",
        "N/m",
        "cs: chassis–stabilizer girder connection",
    ),
    ("girder_arm", "m", "l5"),
    ("ramp_modulus", "Pa", "E"),
    ("ramp_area_moment", "m⁴", "I_y,r"),
    (
        "ramp_rotary_inertia",
        "kg m²",
        "J_r; q4·l10³/(3g) unless given (paper model only)",
    ),
    (
        "chassis_pitch_inertia",
        "kg m²",
        "J_C; chassis_mass·(l3 + l4)²/12 unless given (complete model only)",
    ),
    ("friction", "–", "μ"),
    ("elevation_deg", "°", "α, in (0°, 90°)"),
    ("pivot_x", "m", "l1: P offset from C, along x"),
    ("pivot_z", "m", "l7: P height above C"),
    ("turret_x", "m", "l2: E and L offset from C, along x"),
    ("turret_z", "m", "l11: E height above C"),
    ("carriage_z", "m", "l8: L height above C"),
    ("support_a", "m", "l3: C to A"),
    ("support_d", "m", "l4: C to D"),
    ("cm_height", "m", "l6: C above the ground"),
    (
        "ramp_support",
        "m",
        "l9: pivot to the elevating cylinder, along the ramp, in (0, l10)",
    ),
    ("ramp_length", "m", "l10"),
    ("engines", "–", "3 or 4, unless a thrust table is given"),
    (
        "allowable_tip_deflection",
        "m",
        "allowable |ξ3| of the ramp tip",
    ),
];

fn kind(key: &str) -> Kind {
    match key {
        "friction" => Kind::NonNegative,
        "elevation_deg" => Kind::Elevation,
        "engines" => Kind::Engines,
        "pivot_x" | "pivot_z" | "turret_x" | "turret_z" | "carriage_z" => Kind::Offset,
        _ => Kind::Positive,
    }
}

impl Default for Launcher {
    /// The reference launcher of MODEL.md (assumed values: the paper gives none).
    fn default() -> Self {
        Launcher {
            gravity: 9.81,
            chassis_mass: 16000.0,
            stabilizer_mass: 400.0,
            turret_mass: 3000.0,
            carriage_mass: 1500.0,
            ramp_mass_per_length: 200.0,
            rocket_mass: 274.0,
            ground_stiffness: 2.0e7,
            girder_stiffness: 5.0e7,
            girder_arm: 1.2,
            ramp_modulus: 2.1e11,
            ramp_area_moment: 1.2e-4,
            ramp_rotary_inertia: None,
            chassis_pitch_inertia: None,
            friction: 0.05,
            elevation_deg: 45.0,
            pivot_x: -0.2,
            pivot_z: 1.5,
            turret_x: -0.5,
            turret_z: 0.7,
            carriage_z: 1.1,
            support_a: 2.8,
            support_d: 2.4,
            cm_height: 1.2,
            ramp_support: 2.5,
            ramp_length: 6.3,
            engines: 3.0,
            allowable_tip_deflection: 0.006,
        }
    }
}

/// Calls the macro `$then` with every plain (always given) field of [`Launcher`].
macro_rules! plain_fields {
    ($then:ident) => {
        $then!(
            gravity,
            chassis_mass,
            stabilizer_mass,
            turret_mass,
            carriage_mass,
            ramp_mass_per_length,
            rocket_mass,
            ground_stiffness,
            girder_stiffness,
            girder_arm,
            ramp_modulus,
            ramp_area_moment,
            friction,
            elevation_deg,
            pivot_x,
            pivot_z,
            turret_x,
            turret_z,
            carriage_z,
            support_a,
            support_d,
            cm_height,
            ramp_support,
            ramp_length,
            engines,
            allowable_tip_deflection
        )
    };
}

impl Launcher {
    /// The value of a key (J_r and J_C resolved to their defaults when not given).
    pub fn get(&self, key: &str) -> Result<f64, Error> {
        macro_rules! read {
            ($($name:ident),*) => {
                match key {
                    "ramp_rotary_inertia" => Ok(self.ramp_rotary_inertia()),
                    "chassis_pitch_inertia" => Ok(self.chassis_pitch_inertia()),
                    $(stringify!($name) => Ok(self.$name),)*
                    _ => Err(unknown_key(key)),
                }
            };
        }
        plain_fields!(read)
    }

    /// Set a key to a value (not validated: call [`Launcher::validate`] after).
    pub fn set(&mut self, key: &str, value: f64) -> Result<(), Error> {
        macro_rules! write {
            ($($name:ident),*) => {
                match key {
                    "ramp_rotary_inertia" => self.ramp_rotary_inertia = Some(value),
                    "chassis_pitch_inertia" => self.chassis_pitch_inertia = Some(value),
                    $(stringify!($name) => self.$name = value,)*
                    _ => return Err(unknown_key(key)),
                }
            };
        }
        plain_fields!(write);
        Ok(())
    }

    /// Apply a `KEY=VALUE` override.
    pub fn apply(&mut self, assignment: &str) -> Result<(), Error> {
        let (key, value) = assignment.split_once('=').ok_or_else(|| Error::Parameter {
            key: assignment.trim().to_string(),
            reason: "expected KEY=VALUE".into(),
        })?;
        let key = key.trim();
        let value = value.trim();
        if value.is_empty() {
            return Err(Error::Parameter {
                key: key.into(),
                reason: "missing value".into(),
            });
        }
        let v: f64 = value.parse().map_err(|_| Error::Parameter {
            key: key.into(),
            reason: format!("`{value}` is not a number"),
        })?;
        self.set(key, v)
    }

    /// Read a complete launcher from TOML text: every key of the table (J_r may be left out).
    pub fn from_toml(text: &str) -> Result<Launcher, Error> {
        let table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| Error::Parameter {
                key: "(file)".into(),
                reason: format!("not valid TOML: {}", e.message()),
            })?;
        let mut launcher = Launcher::default();
        for (key, value) in &table {
            let v = match value {
                toml::Value::Float(f) => *f,
                toml::Value::Integer(i) => *i as f64,
                other => {
                    return Err(Error::Parameter {
                        key: key.clone(),
                        reason: format!("expected a number, found {}", other.type_str()),
                    })
                }
            };
            launcher.set(key, v)?;
        }
        for (key, _, _) in KEYS {
            let optional = matches!(*key, "ramp_rotary_inertia" | "chassis_pitch_inertia");
            if !optional && !table.contains_key(*key) {
                return Err(Error::Parameter {
                    key: (*key).into(),
                    reason:
                        "missing value: a launcher file gives every key (see `launcher params`)"
                            .into(),
                });
            }
        }
        Ok(launcher)
    }

    /// The launcher as a TOML file with every key, commented with units and meaning.
    pub fn to_toml(&self) -> String {
        let mut s = String::from("# Launcher parameters (SI units; elevation in degrees).\n");
        for (key, unit, what) in KEYS {
            let v = self.get(key).unwrap_or(f64::NAN);
            let _ = writeln!(s, "{key} = {v:?}  # [{unit}] {what}");
        }
        s
    }

    /// J_r, given or as a uniform rod about P: q4·l10³/(3g) = (q4/g)·l10³/3.
    pub fn ramp_rotary_inertia(&self) -> f64 {
        self.ramp_rotary_inertia
            .unwrap_or(self.ramp_mass_per_length * self.ramp_length.powi(3) / 3.0)
    }

    /// J_C, given or as a uniform beam over the supports: m1·(l3 + l4)²/12.
    pub fn chassis_pitch_inertia(&self) -> f64 {
        self.chassis_pitch_inertia
            .unwrap_or(self.chassis_mass * (self.support_a + self.support_d).powi(2) / 12.0)
    }

    /// Check every value; `has_thrust_table` lifts the 3-or-4-engines rule.
    pub fn validate(&self, has_thrust_table: bool) -> Result<(), Error> {
        for (key, _, _) in KEYS {
            let v = self.get(key)?;
            let bad = |reason: &str| {
                Err(Error::Parameter {
                    key: (*key).into(),
                    reason: format!("{reason} (got {v})"),
                })
            };
            if !v.is_finite() {
                return bad("must be a finite number");
            }
            match kind(key) {
                Kind::Positive if v <= 0.0 => return bad("must be positive"),
                Kind::NonNegative if v < 0.0 => return bad("must not be negative"),
                Kind::Elevation if !(v > 0.0 && v < 90.0) => {
                    return bad("must lie inside (0°, 90°)")
                }
                Kind::Engines if !has_thrust_table && v != 3.0 && v != 4.0 => {
                    return bad("must be 3 or 4 unless a thrust table is given")
                }
                _ => {}
            }
        }
        if self.ramp_support >= self.ramp_length {
            return Err(Error::Parameter {
                key: "ramp_support".into(),
                reason: format!(
                    "must lie inside (0, ramp_length = {}) (got {})",
                    self.ramp_length, self.ramp_support
                ),
            });
        }
        Ok(())
    }
}

fn unknown_key(key: &str) -> Error {
    let known: Vec<&str> = KEYS.iter().map(|k| k.0).collect();
    Error::Parameter {
        key: key.into(),
        reason: format!("unknown key; known keys: {}", known.join(", ")),
    }
}
