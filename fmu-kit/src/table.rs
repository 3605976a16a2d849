//! The variable table of a model: one [`Variable`] per FMI variable, the value reference of each
//! being its index. `modelDescription.xml`, the README table and the get/set dispatch all come
//! from it.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Continuous => "continuous",
        }
    }
}

/// The FMI type of a variable, with its start value where it has one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Real { unit: &'static str, start: Option<f64> },
    Integer { start: i32, min: i32, max: i32 },
    Boolean { start: bool },
    String { start: &'static str },
}

/// The four FMI 2.0 variable types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiType {
    Real,
    Integer,
    Boolean,
    String,
}

impl FmiType {
    pub fn name(self) -> &'static str {
        match self {
            FmiType::Real => "Real",
            FmiType::Integer => "Integer",
            FmiType::Boolean => "Boolean",
            FmiType::String => "String",
        }
    }
}

impl Kind {
    pub fn fmi_type(&self) -> FmiType {
        match self {
            Kind::Real { .. } => FmiType::Real,
            Kind::Integer { .. } => FmiType::Integer,
            Kind::Boolean { .. } => FmiType::Boolean,
            Kind::String { .. } => FmiType::String,
        }
    }

    /// The FMI type name: `Real`, `Integer`, `Boolean` or `String`.
    pub fn type_name(&self) -> &'static str {
        self.fmi_type().name()
    }
}

/// One FMI variable; `B` says what it is bound to in the model (the model's get/set dispatch
/// matches on it).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<B> {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    pub description: String,
    pub binding: B,
    /// Outputs only: the inputs (by name) the output depends on directly, within the same
    /// communication point. `None`: it depends on none (`dependencies=""`, no feedthrough).
    pub dependencies: Option<Vec<String>>,
}

impl<B> Variable<B> {
    /// "x (value reference 3) is not of type Integer".
    pub fn not_of_type(&self, wanted: &str) -> String {
        format!("{} (value reference {}) is not of type {wanted}", self.name, self.value_reference)
    }
}

/// A unit of the table with its SI base-unit exponents (kg, m, s, rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// Builds a table in value-reference order.
#[derive(Debug)]
pub struct TableBuilder<B> {
    vars: Vec<Variable<B>>,
}

impl<B> Default for TableBuilder<B> {
    fn default() -> Self {
        Self { vars: Vec::new() }
    }
}

impl<B> TableBuilder<B> {
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a variable with the next value reference, fixed variability for parameters,
    /// continuous for inputs and outputs, and no dependencies; returns it for changes.
    pub fn push(
        &mut self,
        name: impl Into<String>,
        causality: Causality,
        kind: Kind,
        binding: B,
        description: impl Into<String>,
    ) -> &mut Variable<B> {
        let variability = match causality {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            Causality::Input | Causality::Output => Variability::Continuous,
        };
        let value_reference = self.vars.len() as u32;
        let (name, description) = (name.into(), description.into());
        self.vars.push(Variable {
            name,
            value_reference,
            causality,
            variability,
            kind,
            description,
            binding,
            dependencies: None,
        });
        self.vars.last_mut().expect("just pushed")
    }

    pub fn build(self) -> Vec<Variable<B>> {
        self.vars
    }
}

/// A table that the generator cannot turn into a valid model description.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TableError {
    /// The offending variable, or empty for a problem of the whole table.
    pub variable: String,
    pub problem: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.variable.is_empty() {
            write!(f, "variable table: {}", self.problem)
        } else {
            write!(f, "variable `{}`: {}", self.variable, self.problem)
        }
    }
}

impl std::error::Error for TableError {}

/// Checks what the FMI 2.0 rules need of the table: value reference = index, unique names, units
/// from `units`, start values where required (and only there), finite reals, integer starts
/// within bounds, dependencies only of outputs and only on inputs.
pub fn check_table<B>(vars: &[Variable<B>], units: &[Unit]) -> Result<(), TableError> {
    for (i, v) in vars.iter().enumerate() {
        let fail = |problem: String| Err(TableError { variable: v.name.clone(), problem });
        if v.value_reference as usize != i {
            return fail(format!("value reference {} at index {i}", v.value_reference));
        }
        if v.name.is_empty() || vars[..i].iter().any(|o| o.name == v.name) {
            return fail("empty or repeated name".into());
        }
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        match v.kind {
            Kind::Real { unit, start } => {
                if !units.iter().any(|u| u.name == unit) {
                    return fail(format!("unit `{unit}` is not in UNITS"));
                }
                match (needs_start, start) {
                    (true, None) => return fail("a parameter or input needs a start value".into()),
                    (false, Some(_)) => return fail("a calculated variable must not have a start value".into()),
                    (_, Some(x)) if !x.is_finite() => return fail(format!("start value {x} is not finite")),
                    _ => {}
                }
            }
            Kind::Integer { start, min, max } => {
                if !needs_start {
                    return fail("only parameters and inputs may be Integer (their start is required)".into());
                }
                if !(min..=max).contains(&start) {
                    return fail(format!("start {start} outside [{min}, {max}]"));
                }
            }
            Kind::Boolean { .. } | Kind::String { .. } => {
                if !needs_start {
                    let ty = v.kind.type_name();
                    return fail(format!("only parameters and inputs may be {ty} (their start is required)"));
                }
            }
        }
        if let Some(names) = &v.dependencies {
            if v.causality != Causality::Output {
                return fail("only outputs have dependencies".into());
            }
            for (k, name) in names.iter().enumerate() {
                if !vars.iter().any(|o| o.name == *name && o.causality == Causality::Input) {
                    return fail(format!("dependency `{name}` is not an input of the table"));
                }
                if names[..k].contains(name) {
                    return fail(format!("dependency `{name}` is listed twice"));
                }
            }
        }
    }
    if vars.is_empty() {
        return Err(TableError { variable: String::new(), problem: "no variables".into() });
    }
    Ok(())
}
