//! The one error of the readers and writers: the file, the line (1-based, when one is to blame)
//! and what is wrong, with the offending value.

use std::fmt;

/// What is wrong; [`RoadError`] adds where.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    #[error("cannot read the file: {0}")]
    Io(String),
    #[error("cannot write the file: {0}")]
    Write(String),
    #[error("unknown file extension {0:?}: expected .rdf, .csv or .crg")]
    UnknownExtension(String),
    #[error("malformed line {text:?}: expected {expected}")]
    Malformed { text: String, expected: &'static str },
    #[error("{name} = {value} is not finite")]
    NotFinite { name: String, value: String },
    #[error("x = {x} is not greater than the x before it ({previous}): x must increase strictly")]
    NotIncreasing { previous: f64, x: f64 },
    #[error("{count} point(s): a poly line needs at least 2")]
    TooFewPoints { count: usize },
    #[error("missing header line \"x,z\" (found {0:?})")]
    MissingHeader(String),
    #[error("missing ROAD_TYPE in [MODEL]")]
    MissingRoadType,
    #[error("unknown ROAD_TYPE {0:?}: expected flat, poly_line, plank (or cleat), pot_hole, ramp, roof or sine")]
    UnknownRoadType(String),
    #[error("METHOD = {0:?} is not supported: only '2D' road profiles are")]
    UnsupportedMethod(String),
    #[error("missing parameter {name}, required for ROAD_TYPE = '{road_type}'")]
    MissingParameter { name: &'static str, road_type: &'static str },
    #[error("{name} = {value} is not allowed: it must be {allowed}")]
    InvalidParameter { name: String, value: String, allowed: &'static str },
    #[error("{0} is given twice")]
    Duplicate(String),
    #[error("missing [UNITS] LENGTH: the '{0}' road's lengths need a unit")]
    MissingUnits(&'static str),
    #[error("unknown LENGTH unit {0:?}: expected 'meter', 'mm', 'cm', 'km', 'inch' or 'foot'")]
    UnknownUnit(String),
    #[error("OpenCRG: {0}")]
    Crg(String),
    #[error("a '{kind}' road cannot be written as {format}: {why}")]
    CannotWrite { kind: &'static str, format: &'static str, why: &'static str },
}

/// A road file that cannot be read or written: `source` (the file's path, or the name given to
/// a parsed string), the 1-based `line` when one line is to blame, and the [`ErrorKind`].
#[derive(Clone, Debug, PartialEq)]
pub struct RoadError {
    pub source: String,
    pub line: Option<usize>,
    pub kind: ErrorKind,
}

impl RoadError {
    pub fn new(source: &str, line: Option<usize>, kind: ErrorKind) -> Self {
        Self { source: source.to_owned(), line, kind }
    }
}

impl fmt::Display for RoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.source, self.kind),
            None => write!(f, "{}: {}", self.source, self.kind),
        }
    }
}

impl std::error::Error for RoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.kind)
    }
}
