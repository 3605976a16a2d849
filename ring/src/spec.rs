//! The one declaration of each tire parameter ([`PARAMETERS`]): its name, symbol, unit, allowed
//! range, description and field of [`TireParameters`]. Generated from it: [`Parameter`],
//! [`TireParameters::validate`], the parameter files ([`crate::params_file`]), and in the FMU
//! crate the parameters' rows of the variable table and their get/set dispatch.
//!
//! Adding a parameter: one entry in the `parameters!` list below, plus its field and default
//! value in [`TireParameters`].

use crate::params::{Damping, MAX_MODES, ParameterError, TireParameters};
use std::fmt;

/// The values a parameter may take; every value must be finite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Range {
    /// > 0.
    Positive,
    /// >= 0.
    NonNegative,
    /// Any finite value.
    Finite,
    /// [0, 1).
    Fraction,
    /// An integer from `min` to `max`.
    Integer { min: usize, max: usize },
}

impl Range {
    /// Whether `value` is finite and in the range.
    pub fn allows(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Range::Positive => value > 0.0,
                Range::NonNegative => value >= 0.0,
                Range::Finite => true,
                Range::Fraction => (0.0..1.0).contains(&value),
                Range::Integer { min, max } => value.fract() == 0.0 && value >= min as f64 && value <= max as f64,
            }
    }
}

impl fmt::Display for Range {
    /// What the value must be, for messages: "finite and > 0".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Range::Positive => f.write_str("finite and > 0"),
            Range::NonNegative => f.write_str("finite and >= 0"),
            Range::Finite => f.write_str("finite"),
            Range::Fraction => f.write_str("in [0, 1)"),
            Range::Integer { min, max } => write!(f, "an integer from {min} to {max}"),
        }
    }
}

/// How a parameter is read from and written to [`TireParameters`].
#[derive(Clone, Copy, Debug)]
pub enum Access {
    /// A real value. `get` is `None` where the parameter does not apply (zeta under distributed
    /// damping, c_w under modal damping).
    Real { get: fn(&TireParameters) -> Option<f64>, set: fn(&mut TireParameters, f64) },
    /// A count (its range is a [`Range::Integer`]).
    Integer { get: fn(&TireParameters) -> usize, set: fn(&mut TireParameters, usize) },
}

/// Everything known about one parameter.
#[derive(Clone, Copy, Debug)]
pub struct ParameterSpec {
    pub parameter: Parameter,
    /// The FMU variable and the parameter file's field: `group.key` (`ring.EI`, in the file's
    /// object `ring`) or `key` (`p0`, at the file's top level).
    pub name: &'static str,
    /// The symbol of the paper (`EI`).
    pub symbol: &'static str,
    /// The FMI unit name (`N.m2`; `1` for a ratio); empty for a count.
    pub unit: &'static str,
    pub range: Range,
    /// The FMU variable's description.
    pub description: &'static str,
    /// `false` for what only the library sets (distributed damping): no FMU variable, no field
    /// of the parameter files.
    pub public: bool,
    pub access: Access,
}

impl ParameterSpec {
    /// The value in `p` (a count as a real); `None` where the parameter does not apply.
    pub fn get(&self, p: &TireParameters) -> Option<f64> {
        match self.access {
            Access::Real { get, .. } => get(p),
            Access::Integer { get, .. } => Some(get(p) as f64),
        }
    }

    /// Sets the value in `p` (a count from a real: the caller has checked it is one).
    pub fn set(&self, p: &mut TireParameters, value: f64) {
        match self.access {
            Access::Real { set, .. } => set(p, value),
            Access::Integer { set, .. } => set(p, value as usize),
        }
    }

    /// The value's range, for a count: `Some((min, max))`.
    pub fn integer_range(&self) -> Option<(usize, usize)> {
        match (self.access, self.range) {
            (Access::Integer { .. }, Range::Integer { min, max }) => Some((min, max)),
            _ => None,
        }
    }

    /// Checks the value in `p` against the range (nothing to check where it does not apply).
    pub fn check(&self, p: &TireParameters) -> Result<(), ParameterError> {
        match self.get(p) {
            Some(value) if !self.range.allows(value) => {
                Err(ParameterError { parameter: self.parameter, value, allowed: self.range })
            }
            _ => Ok(()),
        }
    }
}

/// `Access::Real` of a plain `f64` field.
macro_rules! field {
    ($field:ident) => {
        Access::Real { get: |p| Some(p.$field), set: |p, v| p.$field = v }
    };
}

/// Declares [`Parameter`] and [`PARAMETERS`] together, in one order, so that
/// `PARAMETERS[p as usize]` is the spec of `p`.
macro_rules! parameters {
    ($($(#[doc = $doc:literal])* $variant:ident { $($key:ident: $value:expr),* $(,)? })*) => {
        /// A tire parameter; [`Parameter::spec`] is everything known about it.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Parameter {
            $($(#[doc = $doc])* $variant,)*
        }

        /// Every parameter, in the order of the FMU's variable table and of the parameter files.
        pub const PARAMETERS: &[ParameterSpec] =
            &[$(ParameterSpec { parameter: Parameter::$variant, $($key: $value),* },)*];
    };
}

fn damping_ratio(p: &TireParameters) -> Option<f64> {
    match p.damping {
        Damping::ModalRatio(zeta) => Some(zeta),
        Damping::Distributed { .. } => None,
    }
}

fn distributed(p: &TireParameters) -> Option<(f64, f64)> {
    match p.damping {
        Damping::Distributed { radial, tangential } => Some((radial, tangential)),
        Damping::ModalRatio(_) => None,
    }
}

parameters! {
    /// Mean ring radius r [m].
    Radius {
        name: "ring.r", symbol: "r", unit: "m", range: Range::Positive, public: true,
        description: "Mean ring radius r", access: field!(radius),
    }
    /// Ring width b [m].
    Width {
        name: "ring.b", symbol: "b", unit: "m", range: Range::Positive, public: true,
        description: "Ring (belt) width b", access: field!(width),
    }
    /// Ring thickness h [m].
    Thickness {
        name: "ring.h", symbol: "h", unit: "m", range: Range::Positive, public: true,
        description: "Ring thickness h (not used by the inextensible ring)", access: field!(thickness),
    }
    /// Ring cross-section area A [m^2].
    Area {
        name: "ring.A", symbol: "A", unit: "m2", range: Range::Positive, public: true,
        description: "Ring cross-section area A", access: field!(area),
    }
    /// Ring density rho [kg/m^3].
    Density {
        name: "ring.rho", symbol: "rho", unit: "kg/m3", range: Range::Positive, public: true,
        description: "Ring density rho", access: field!(density),
    }
    /// Bending stiffness EI [N m^2].
    BendingStiffness {
        name: "ring.EI", symbol: "EI", unit: "N.m2", range: Range::Positive, public: true,
        description: "Ring bending stiffness EI", access: field!(bending_stiffness),
    }
    /// Inflation pressure p0 [Pa].
    Pressure {
        name: "p0", symbol: "p0", unit: "Pa", range: Range::NonNegative, public: true,
        description: "Inflation pressure p0", access: field!(pressure),
    }
    /// Radial sidewall stiffness k_w [N/m^2].
    RadialStiffness {
        name: "sidewall.kw", symbol: "k_w", unit: "N/m2", range: Range::NonNegative, public: true,
        description: "Radial sidewall stiffness k_w", access: field!(radial_stiffness),
    }
    /// Tangential sidewall stiffness k_v [N/m^2].
    TangentialStiffness {
        name: "sidewall.kv", symbol: "k_v", unit: "N/m2", range: Range::NonNegative, public: true,
        description: "Tangential sidewall stiffness k_v", access: field!(tangential_stiffness),
    }
    /// Modal damping ratio zeta of [`Damping::ModalRatio`].
    DampingRatio {
        name: "damping.zeta", symbol: "zeta", unit: "1", range: Range::Fraction, public: true,
        description: "Modal damping ratio of every mode, in [0, 1)",
        access: Access::Real { get: damping_ratio, set: |p, v| p.damping = Damping::ModalRatio(v) },
    }
    /// Radial c_w of [`Damping::Distributed`] [N s/m^2].
    RadialDamping {
        name: "damping.c_w", symbol: "c_w", unit: "N.s/m2", range: Range::NonNegative, public: false,
        description: "Distributed radial sidewall damping c_w (Eq. 30)",
        access: Access::Real {
            get: |p| distributed(p).map(|(radial, _)| radial),
            set: |p, v| {
                let tangential = distributed(p).map_or(0.0, |(_, tangential)| tangential);
                p.damping = Damping::Distributed { radial: v, tangential };
            },
        },
    }
    /// Tangential c_v of [`Damping::Distributed`] [N s/m^2].
    TangentialDamping {
        name: "damping.c_v", symbol: "c_v", unit: "N.s/m2", range: Range::NonNegative, public: false,
        description: "Distributed tangential sidewall damping c_v (Eq. 30)",
        access: Access::Real {
            get: |p| distributed(p).map(|(_, tangential)| tangential),
            set: |p, v| {
                let radial = distributed(p).map_or(0.0, |(radial, _)| radial);
                p.damping = Damping::Distributed { radial, tangential: v };
            },
        },
    }
    /// Number of flexible modes N.
    Modes {
        name: "modes", symbol: "N", unit: "", range: Range::Integer { min: 1, max: MAX_MODES }, public: true,
        description: "Number of flexible modes N (n = 1..N, plus the torsional mode n = 0)",
        access: Access::Integer { get: |p| p.modes, set: |p, n| p.modes = n },
    }
    /// Contact angle phi0 [rad].
    ContactAngle {
        name: "contact.phi", symbol: "phi0", unit: "rad", range: Range::Finite, public: true,
        description: "Fixed-frame angle of the contact point from the downward vertical, positive toward the front",
        access: field!(contact_angle),
    }
}

/// A valid value of `spec` other than the one in `p`, for tests that a parameter propagates.
#[cfg(test)]
pub(crate) fn another_valid_value(spec: &ParameterSpec, p: &TireParameters) -> f64 {
    let now = spec.get(p).unwrap_or(0.0);
    let other = if spec.integer_range().is_some() { now + 1.0 } else { 0.5 * now + 0.25 };
    assert!(spec.range.allows(other) && other != now, "{}: {other}", spec.name);
    other
}

impl Parameter {
    /// Everything known about the parameter.
    pub fn spec(self) -> &'static ParameterSpec {
        &PARAMETERS[self as usize]
    }

    /// The symbol used in the paper.
    pub fn symbol(self) -> &'static str {
        self.spec().symbol
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn the_spec_of_a_parameter_is_its_own_and_names_are_unique() {
        for (i, spec) in PARAMETERS.iter().enumerate() {
            assert_eq!(spec.parameter as usize, i, "{}", spec.name);
            assert!(PARAMETERS[..i].iter().all(|o| o.name != spec.name && o.symbol != spec.symbol), "{}", spec.name);
            assert_eq!(spec.integer_range().is_some(), matches!(spec.range, Range::Integer { .. }), "{}", spec.name);
            assert_eq!(spec.unit.is_empty(), matches!(spec.access, Access::Integer { .. }), "{}", spec.name);
            // A top-level name of the files must not also be a group.
            assert!(PARAMETERS.iter().all(|o| !o.name.starts_with(&format!("{}.", spec.name))), "{}", spec.name);
        }
    }

    #[test]
    fn every_field_of_tire_parameters_has_a_spec() {
        // The serialized fields that setting each spec changes must be all fields: a field added
        // to TireParameters without a spec fails here.
        let base = TireParameters::default();
        let fields = |p: &TireParameters| match serde_json::to_value(p).unwrap() {
            serde_json::Value::Object(map) => map,
            other => panic!("{other}"),
        };
        let before = fields(&base);
        let mut covered = BTreeSet::new();
        for spec in PARAMETERS {
            let mut p = base;
            let value = another_valid_value(spec, &p);
            spec.set(&mut p, value);
            assert_eq!(spec.get(&p), Some(value), "{} reads back what was set", spec.name);
            let after = fields(&p);
            let changed: Vec<&String> = after.iter().filter(|(k, v)| before[*k] != **v).map(|(k, _)| k).collect();
            assert_eq!(changed.len(), 1, "{} sets one field: {changed:?}", spec.name);
            covered.insert(changed[0].clone());
        }
        assert_eq!(covered, before.keys().cloned().collect::<BTreeSet<_>>());
    }

    #[test]
    fn validation_checks_every_spec() {
        for spec in PARAMETERS {
            let mut p = TireParameters::default();
            // The value must apply first (c_w under modal damping does not).
            let applying = spec.get(&p).unwrap_or(1.0);
            spec.set(&mut p, applying);
            p.validate().unwrap();
            let bad = match spec.range {
                Range::Integer { max, .. } => (max + 1) as f64,
                Range::Finite => f64::INFINITY,
                Range::Fraction => 1.0,
                Range::Positive | Range::NonNegative => -1.0,
            };
            spec.set(&mut p, bad);
            let e = p.validate().unwrap_err();
            assert_eq!((e.parameter, e.value, e.allowed), (spec.parameter, bad, spec.range), "{}", spec.name);
        }
    }
}
