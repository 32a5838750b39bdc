//! What a model is, for people and for the runtime: its coordinates, parameters with units,
//! defaults and ranges, inputs, outputs and stated terms. Every generated model has one
//! `ModelInfo` static. Uses only `std` (see `real.rs`).

/// A bound of a parameter's admissible range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No bound.
    None,
    /// The value must be beyond this number, which is excluded.
    Exclusive(f64),
    /// The value may reach this number.
    Inclusive(f64),
    /// The value must be below another parameter's value.
    Key(&'static str),
}

/// Where a parameter's value comes from when the user gives none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Default {
    /// The reference design's value.
    Value(f64),
    /// Derived from other parameters; the formula, for people.
    Derived(&'static str),
}

/// A generalised coordinate.
#[derive(Debug)]
pub struct CoordinateInfo {
    /// Its key (`xi0`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit.
    pub unit: &'static str,
}

/// A parameter of a model.
#[derive(Debug)]
pub struct ParameterInfo {
    /// The key users set.
    pub key: &'static str,
    /// Its symbol in the derived equations.
    pub symbol: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit (`-` for none).
    pub unit: &'static str,
    /// Its reference value or derivation.
    pub default: Default,
    /// Whether the reference value is an assumption (the source gives none).
    pub assumed: bool,
    /// Lower bound.
    pub min: Bound,
    /// Upper bound.
    pub max: Bound,
    /// The range a real launcher's value lies in: a value given far outside it is most likely
    /// in another unit, and is warned of.
    pub plausible: Option<(f64, f64)>,
}

/// A time-varying input of a model.
#[derive(Debug)]
pub struct InputInfo {
    /// Its key (`thrust`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its value when the runtime does not set it.
    pub default: f64,
}

/// A named output of the state.
#[derive(Debug)]
pub struct OutputInfo {
    /// Its key (`ground_compression_a`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Its unit.
    pub unit: &'static str,
}

/// A quantity along a body (a beam's bending moment), given at stations.
#[derive(Debug)]
pub struct FieldInfo {
    /// Its key (`ramp_bending_moment`).
    pub key: &'static str,
    /// What it is.
    pub description: &'static str,
    /// The unit of its values.
    pub unit: &'static str,
    /// The unit of the stations' positions.
    pub position_unit: &'static str,
    /// How many stations; `Model::field_values` gives every field's, field after field.
    pub stations: usize,
}

/// A stated term of an energy or of the dissipation function.
#[derive(Debug)]
pub struct TermInfo {
    /// `kinetic`, `potential` or `dissipation`.
    pub kind: &'static str,
    /// Its label (`Ep1`).
    pub label: &'static str,
    /// Where it comes from (`paper (6)`).
    pub source: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// What a model is.
#[derive(Debug)]
pub struct ModelInfo {
    /// Its name (`complete_4`).
    pub name: &'static str,
    /// Its family (`complete`).
    pub family: &'static str,
    /// Its variant within the family (the number of ramp shape functions).
    pub variant: usize,
    /// One line for people.
    pub title: &'static str,
    /// The model file it was derived from.
    pub source: &'static str,
    /// Its coordinates, in order.
    pub coordinates: &'static [CoordinateInfo],
    /// Its parameters, in the order `Model::prepare` takes them.
    pub parameters: &'static [ParameterInfo],
    /// Its inputs, in the order of the input slots.
    pub inputs: &'static [InputInfo],
    /// Its outputs, in order; `Model::outputs` gives them, then their rates.
    pub outputs: &'static [OutputInfo],
    /// Its observed quantities (loads), in the order of `Model::observed`; they may read the
    /// rates q̇, and their rates (`Model::observed_rates`) the accelerations.
    pub observed: &'static [OutputInfo],
    /// Its quantities of the accelerations (reactions), in the order of `Model::accelerated`:
    /// values only, neither rates nor Jacobians.
    pub accelerated: &'static [OutputInfo],
    /// Its fields, in the order of `Model::field_values`.
    pub fields: &'static [FieldInfo],
    /// Its stated energy and dissipation terms, in the order of `Model::terms`.
    pub terms: &'static [TermInfo],
    /// Whether the Jacobians for sensitivities were derived.
    pub sensitivities: bool,
    /// The plain-text listing of every derived term.
    pub listing: &'static str,
}

/// Models are equal when they are the same model.
impl PartialEq for ModelInfo {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl ModelInfo {
    /// The index of a coordinate by key.
    pub fn coordinate(&self, key: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.key == key)
    }
    /// The index of a parameter by key.
    pub fn parameter(&self, key: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.key == key)
    }
    /// The index of an input by key.
    pub fn input(&self, key: &str) -> Option<usize> {
        self.inputs.iter().position(|u| u.key == key)
    }
    /// The index of an output by key.
    pub fn output(&self, key: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o.key == key)
    }
    /// The index of an observed quantity by key.
    pub fn observed(&self, key: &str) -> Option<usize> {
        self.observed.iter().position(|o| o.key == key)
    }
    /// Every load: the observed quantities, then the quantities of the accelerations.
    pub fn loads(&self) -> impl Iterator<Item = &'static OutputInfo> {
        self.observed.iter().chain(self.accelerated)
    }
    /// The index of a load by key, in the order of `ModelInfo::loads`.
    pub fn load(&self, key: &str) -> Option<usize> {
        self.loads().position(|o| o.key == key)
    }
    /// A field by key, with the index of its first station in `Model::field_values`.
    pub fn field(&self, key: &str) -> Option<(usize, &'static FieldInfo)> {
        let mut first = 0;
        for f in self.fields {
            if f.key == key {
                return Some((first, f));
            }
            first += f.stations;
        }
        None
    }
    /// The number of stations of every field together.
    pub fn stations(&self) -> usize {
        self.fields.iter().map(|f| f.stations).sum()
    }
}
