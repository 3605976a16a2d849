//! 2-D road profiles z(x) for tire and vehicle models: x is the road coordinate [m] (distance along
//! the road), z the height above the road datum [m]. Physics only, no FMI.
//!
//! - [`Road`]: a [`Shape`] plus a vertical offset, with [`Road::height`], [`Road::slope`] and
//!   [`Road::breakpoints`]; read from a TeimOrbit `.rdf` road data file or a CSV `x,z` file with
//!   [`Road::from_file`], written with [`Road::write_file`].
//! - [`shape`]: flat, poly_line, plank, pot_hole, ramp, roof, sine (the TeimOrbit 2D road types)
//!   and the quarter car's smooth step and cleat.
//! - [`profile`]: [`RoadProfile`], the quarter car's parametric road (flat, step, cleat, sine by an
//!   integer code, the FMU parameter `road.profile`).
//! - [`iso8608`]: random roads of the ISO 8608 roughness classes A to H, and the
//!   classification of a profile ([`classify`]).
//! - [`crg`]: OpenCRG road surfaces (`.crg`) and the track z(u) at a lateral position v
//!   ([`Shape::Crg`], [`Road::on_track`]).
//!
//! Outside its defined range every road holds its end heights: 0 (plus the offset) before a
//! feature, the height at its end after it; a poly line holds its first and last points.
//! The formats and the generator are described in docs/roads.md.

pub mod classify;
pub mod crg;
pub mod csv;
pub mod error;
mod fft;
pub mod iso8608;
pub mod profile;
pub mod rdf;
pub mod shape;

use std::path::Path;

pub use classify::{Classification, ClassifyError, classify, classify_road};
pub use crg::{CrgSurface, CrgTrack};
pub use error::{ErrorKind, RoadError};
pub use iso8608::{GenerateError, RoadClass};
pub use profile::{ProfileKind, RoadProfile};
pub use shape::{Cleat, Plank, PolyLine, PolyLineError, PotHole, Ramp, Roof, Sine, Step};

/// The shape of a road profile.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Flat,
    PolyLine(PolyLine),
    Plank(Plank),
    PotHole(PotHole),
    Ramp(Ramp),
    Roof(Roof),
    Sine(Sine),
    Step(Step),
    Cleat(Cleat),
    /// An OpenCRG surface along the track at one lateral position.
    Crg(CrgTrack),
}

impl Shape {
    /// The TeimOrbit ROAD_TYPE name, or "step" / "cleat" for the quarter car's smooth features.
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Flat => "flat",
            Shape::PolyLine(_) => "poly_line",
            Shape::Plank(_) => "plank",
            Shape::PotHole(_) => "pot_hole",
            Shape::Ramp(_) => "ramp",
            Shape::Roof(_) => "roof",
            Shape::Sine(_) => "sine",
            Shape::Step(_) => "step",
            Shape::Cleat(_) => "cleat",
            Shape::Crg(_) => "crg",
        }
    }

    pub fn height(&self, x: f64) -> f64 {
        match self {
            Shape::Flat => 0.0,
            Shape::PolyLine(p) => p.height(x),
            Shape::Plank(p) => p.height(x),
            Shape::PotHole(p) => p.height(x),
            Shape::Ramp(p) => p.height(x),
            Shape::Roof(p) => p.height(x),
            Shape::Sine(p) => p.height(x),
            Shape::Step(p) => p.height(x),
            Shape::Cleat(p) => p.height(x),
            Shape::Crg(t) => t.height(x),
        }
    }

    /// dz/dx [1]; the left-hand limit at a kink. A pot hole's walls are vertical: its slope is 0
    /// everywhere else and its height jumps.
    pub fn slope(&self, x: f64) -> f64 {
        match self {
            Shape::Flat | Shape::PotHole(_) => 0.0,
            Shape::PolyLine(p) => p.slope(x),
            Shape::Plank(p) => p.slope(x),
            Shape::Ramp(p) => p.slope(x),
            Shape::Roof(p) => p.slope(x),
            Shape::Sine(p) => p.slope(x),
            Shape::Step(p) => p.slope(x),
            Shape::Cleat(p) => p.slope(x),
            Shape::Crg(t) => t.slope(x),
        }
    }

    /// The x where the height, the slope or (step, cleat) the curvature jumps, increasing. An
    /// integrator that stops there keeps its order.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Shape::Flat => Vec::new(),
            Shape::PolyLine(p) => p.x().to_vec(),
            Shape::Plank(p) => p.breakpoints(),
            Shape::PotHole(p) => vec![p.start, p.start + p.length],
            Shape::Ramp(p) => vec![p.start, p.start + p.ramp_length()],
            Shape::Roof(p) => vec![p.start, p.start + 0.5 * p.length, p.start + p.length],
            Shape::Sine(p) => match p.length {
                Some(l) => vec![p.start, p.start + l],
                None => vec![p.start],
            },
            Shape::Step(p) => vec![p.start, p.start + p.length],
            Shape::Cleat(p) => vec![p.start, p.start + p.length],
            Shape::Crg(t) => t.nodes().to_vec(),
        }
    }

    /// The x range outside which the road is level (holds its end heights); `None` for a flat
    /// road. An endless sine reaches to +infinity. For an OpenCRG track, the range of its cross
    /// sections (its border mode in u may repeat or reflect the grid beyond).
    pub fn extent(&self) -> Option<(f64, f64)> {
        match self {
            Shape::Flat => None,
            Shape::Sine(Sine { start, length: None, .. }) => Some((*start, f64::INFINITY)),
            other => {
                let b = other.breakpoints();
                Some((b[0], b[b.len() - 1]))
            }
        }
    }
}

/// A road profile: a shape lifted by a vertical offset (TeimOrbit OFFSET) [m].
#[derive(Clone, Debug, PartialEq)]
pub struct Road {
    shape: Shape,
    offset: f64,
}

impl Default for Road {
    fn default() -> Self {
        Self::flat()
    }
}

impl From<Shape> for Road {
    fn from(shape: Shape) -> Self {
        Self::new(shape)
    }
}

impl Road {
    pub fn new(shape: Shape) -> Self {
        Self { shape, offset: 0.0 }
    }

    pub fn flat() -> Self {
        Self::new(Shape::Flat)
    }

    /// The same road with z lifted by `offset` [m].
    pub fn with_offset(self, offset: f64) -> Self {
        Self { offset, ..self }
    }

    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// Height above the datum at road coordinate x [m].
    pub fn height(&self, x: f64) -> f64 {
        self.shape.height(x) + self.offset
    }

    /// dz/dx at x [1], the left-hand limit at a kink.
    pub fn slope(&self, x: f64) -> f64 {
        self.shape.slope(x)
    }

    /// See [`Shape::breakpoints`].
    pub fn breakpoints(&self) -> Vec<f64> {
        self.shape.breakpoints()
    }

    /// See [`Shape::extent`].
    pub fn extent(&self) -> Option<(f64, f64)> {
        self.shape.extent()
    }

    /// The same road on the track at lateral position `v` [m], positive left: for an OpenCRG
    /// road the profile z(u) at v (see [`CrgTrack`]); a 2-D profile is the same at every v and
    /// is returned unchanged.
    pub fn on_track(self, v: f64) -> Result<Road, RoadError> {
        match &self.shape {
            Shape::Crg(t) => Ok(Road { shape: Shape::Crg(t.surface().track(v)?), offset: self.offset }),
            _ => Ok(self),
        }
    }

    /// The u range of an OpenCRG road's grid [m], without allocating; `None` for a 2-D profile.
    pub fn grid_extent(&self) -> Option<(f64, f64)> {
        match &self.shape {
            Shape::Crg(t) => Some(t.u_range()),
            _ => None,
        }
    }

    /// The lateral position of an OpenCRG road's track [m]; `None` for a 2-D profile.
    pub fn track(&self) -> Option<f64> {
        match &self.shape {
            Shape::Crg(t) => Some(t.v()),
            _ => None,
        }
    }

    /// Reads a `.rdf` (TeimOrbit road data file), `.csv` (`x,z` in metres) or `.crg` (OpenCRG,
    /// on the track v = 0; see [`Road::on_track`]) file, by extension.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Road, RoadError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let format = Format::of(path).map_err(|kind| RoadError::new(&source, None, kind))?;
        let text =
            || std::fs::read_to_string(path).map_err(|e| RoadError::new(&source, None, ErrorKind::Io(e.to_string())));
        match format {
            Format::Rdf => rdf::parse(&text()?, &source),
            Format::Csv => csv::parse(&text()?, &source),
            Format::Crg => Ok(Road::new(Shape::Crg(CrgSurface::from_file(path)?.track(0.0)?))),
        }
    }

    /// Parses the text of a TeimOrbit road data file; `source` names it in errors.
    pub fn from_rdf_str(text: &str, source: &str) -> Result<Road, RoadError> {
        rdf::parse(text, source)
    }

    /// Parses the text of an `x,z` CSV file; `source` names it in errors.
    pub fn from_csv_str(text: &str, source: &str) -> Result<Road, RoadError> {
        csv::parse(text, source)
    }

    /// Writes a `.rdf` (any TeimOrbit kind, lengths in metres) or a `.csv` (poly_line only) file.
    pub fn write_file(&self, path: impl AsRef<Path>) -> Result<(), RoadError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = match Format::of(path).map_err(|kind| RoadError::new(&source, None, kind))? {
            Format::Rdf => rdf::write(self),
            Format::Csv => csv::write(self),
            Format::Crg => {
                let why = "OpenCRG files are read, not written";
                Err(ErrorKind::CannotWrite { kind: self.shape.name(), format: "OpenCRG", why })
            }
        }
        .map_err(|kind| RoadError::new(&source, None, kind))?;
        std::fs::write(path, text).map_err(|e| RoadError::new(&source, None, ErrorKind::Write(e.to_string())))
    }
}

enum Format {
    Rdf,
    Csv,
    Crg,
}

impl Format {
    fn of(path: &Path) -> Result<Format, ErrorKind> {
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
        match ext.as_str() {
            "rdf" => Ok(Format::Rdf),
            "csv" => Ok(Format::Csv),
            "crg" => Ok(Format::Crg),
            _ => Err(ErrorKind::UnknownExtension(ext)),
        }
    }
}
