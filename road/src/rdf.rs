//! The TeimOrbit road data file (`.rdf`) of ADAMS/Tire, MF-Tyre/MF-Swift, FTire and CDTire, 2-D
//! road types only.
//!
//! Syntax (TeimOrbit): `[SECTION]` headers; `KEY = value` lines, the value a number or a
//! 'quoted string'; `(SUB_BLOCK)` headers followed by an optional `{column names}` line and rows
//! of numbers, up to the next header; `$` or `!` starts a comment to the end of the line (outside
//! quotes). Keys, section names and ROAD_TYPE are case-insensitive.
//!
//! Read: `[UNITS]` LENGTH (meter, mm, cm, km, inch, foot; required as soon as a length is given),
//! `[MODEL]` ROAD_TYPE and METHOD (must be '2D' if given), and the road type's parameters, from
//! `[PARAMETERS]` or else `[MODEL]` (some files put them there). Other keys (MU,
//! ROTATION_ANGLE_XY_PLANE, FILE_VERSION, ...) and other sections or sub-blocks are ignored.
//!
//! Parameters, after the COSIN/road "TeimOrbit 2D Road Type" tables (Altair MotionView
//! documentation) and the ADAMS-style "2D Roads" examples (Altair MotionView Road Tools):
//!
//! | ROAD_TYPE | required | optional |
//! |---|---|---|
//! | flat | | OFFSET |
//! | poly_line | (XZ_DATA): rows x z_left [z_right]; the left track is read | OFFSET |
//! | plank (or cleat) | HEIGHT, START, LENGTH | BEVEL_EDGE_LENGTH (0), EDGE_ROUNDED (0), DIRECTION (0), OFFSET |
//! | pot_hole | DEPTH, START, LENGTH | DIRECTION (0), OFFSET |
//! | ramp | HEIGHT, START, SLOPE | DIRECTION (0), OFFSET |
//! | roof | HEIGHT, START, LENGTH | DIRECTION (0), OFFSET |
//! | sine | AMPLITUDE, WAVE_LENGTH, START | LENGTH (endless), OFFSET |
//!
//! DIRECTION must be 0 (an obstacle across the road): a profile z(x) has no lateral position.
//! The shapes are those of [`crate::shape`].

use crate::csv::{number, poly_line_error};
use crate::error::{ErrorKind, RoadError};
use crate::shape::{Plank, PolyLine, PotHole, Ramp, Roof, Sine};
use crate::{Road, Shape};

struct Entry {
    key: String,
    value: String,
    line: usize,
}

struct Section {
    name: String,
    line: usize,
    entries: Vec<Entry>,
}

struct DataBlock {
    line: usize,
    rows: Vec<(usize, String)>,
}

#[derive(Default)]
struct Document {
    sections: Vec<Section>,
    xz_data: Option<DataBlock>,
}

/// The line up to its comment (`$` or `!` outside single quotes).
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '$' | '!' if !quoted => return &line[..i],
            _ => {}
        }
    }
    line
}

fn is_name(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn lex(text: &str, source: &str) -> Result<Document, RoadError> {
    let mut doc = Document::default();
    let mut sub_block: Option<String> = None;
    for (i, raw) in text.strip_prefix('\u{feff}').unwrap_or(text).lines().enumerate() {
        let line = i + 1;
        let t = strip_comment(raw).trim();
        let malformed =
            |expected| RoadError::new(source, Some(line), ErrorKind::Malformed { text: t.to_owned(), expected });
        if t.is_empty() || t.starts_with('{') {
            continue;
        }
        if let Some(rest) = t.strip_prefix('[') {
            let name = rest.strip_suffix(']').map(str::trim).filter(|n| is_name(n));
            let name = name.ok_or_else(|| malformed("a section header [NAME]"))?.to_ascii_uppercase();
            if doc.sections.iter().any(|s| s.name == name) {
                return Err(RoadError::new(source, Some(line), ErrorKind::Duplicate(format!("section [{name}]"))));
            }
            doc.sections.push(Section { name, line, entries: Vec::new() });
            sub_block = None;
            continue;
        }
        if let Some(rest) = t.strip_prefix('(') {
            let name = rest.strip_suffix(')').map(str::trim).filter(|n| is_name(n));
            let name = name.ok_or_else(|| malformed("a sub-block header (NAME)"))?.to_ascii_uppercase();
            if doc.sections.is_empty() {
                return Err(malformed("a [SECTION] header before the first sub-block"));
            }
            if name == "XZ_DATA" {
                if doc.xz_data.is_some() {
                    return Err(RoadError::new(source, Some(line), ErrorKind::Duplicate("(XZ_DATA)".into())));
                }
                doc.xz_data = Some(DataBlock { line, rows: Vec::new() });
            }
            sub_block = Some(name);
            continue;
        }
        if let Some(name) = &sub_block {
            if name == "XZ_DATA" {
                doc.xz_data.as_mut().expect("opened with the sub-block").rows.push((line, t.to_owned()));
            }
            continue;
        }
        let Some((key, value)) = t.split_once('=') else { return Err(malformed("KEY = value")) };
        let (key, value) = (key.trim(), value.trim());
        if !is_name(key) || value.is_empty() {
            return Err(malformed("KEY = value"));
        }
        let value = match value.strip_prefix('\'') {
            Some(v) => v.strip_suffix('\'').ok_or_else(|| malformed("a value 'quoted' on both sides"))?,
            None => value,
        };
        let Some(section) = doc.sections.last_mut() else {
            return Err(malformed("a [SECTION] header before the first KEY = value"));
        };
        let key = key.to_ascii_uppercase();
        if section.entries.iter().any(|e| e.key == key) {
            return Err(RoadError::new(source, Some(line), ErrorKind::Duplicate(format!("[{}] {key}", section.name))));
        }
        section.entries.push(Entry { key, value: value.trim().to_owned(), line });
    }
    Ok(doc)
}

/// Metres per unit of a [UNITS] LENGTH value.
fn length_unit(unit: &str) -> Option<f64> {
    match unit.to_ascii_lowercase().as_str() {
        "meter" | "meters" | "metre" | "metres" | "m" => Some(1.0),
        "mm" | "millimeter" | "millimeters" | "millimetre" | "millimetres" => Some(1e-3),
        "cm" | "centimeter" | "centimeters" | "centimetre" | "centimetres" => Some(1e-2),
        "km" | "kilometer" | "kilometers" | "kilometre" | "kilometres" => Some(1e3),
        "inch" | "inches" | "in" => Some(0.0254),
        "foot" | "feet" | "ft" => Some(0.3048),
        _ => None,
    }
}

/// The road type names read, and the canonical one.
fn road_type(name: &str) -> Option<&'static str> {
    Some(match name.to_ascii_lowercase().as_str() {
        "flat" => "flat",
        "poly_line" | "polyline" => "poly_line",
        "plank" | "cleat" => "plank",
        "pot_hole" | "pothole" => "pot_hole",
        "ramp" => "ramp",
        "roof" => "roof",
        "sine" => "sine",
        _ => return None,
    })
}

struct Reader<'a> {
    doc: &'a Document,
    source: &'a str,
    road_type: &'static str,
}

impl Reader<'_> {
    fn error(&self, line: Option<usize>, kind: ErrorKind) -> RoadError {
        RoadError::new(self.source, line, kind)
    }

    fn section(&self, name: &str) -> Option<&Section> {
        self.doc.sections.iter().find(|s| s.name == name)
    }

    fn entry(&self, section: &str, key: &str) -> Option<&Entry> {
        self.section(section)?.entries.iter().find(|e| e.key == key)
    }

    /// A road parameter: from [PARAMETERS], else from [MODEL].
    fn parameter(&self, key: &str) -> Option<&Entry> {
        self.entry("PARAMETERS", key).or_else(|| self.entry("MODEL", key))
    }

    fn value(&self, e: &Entry) -> Result<f64, RoadError> {
        let v = number(&e.value).ok_or_else(|| {
            let kind = ErrorKind::InvalidParameter { name: e.key.clone(), value: e.value.clone(), allowed: "a number" };
            self.error(Some(e.line), kind)
        })?;
        if !v.is_finite() {
            return Err(self.error(Some(e.line), ErrorKind::NotFinite { name: e.key.clone(), value: e.value.clone() }));
        }
        Ok(v)
    }

    fn metres_per_unit(&self) -> Result<f64, RoadError> {
        let Some(e) = self.entry("UNITS", "LENGTH") else {
            let line = self.section("UNITS").map(|s| s.line);
            return Err(self.error(line, ErrorKind::MissingUnits(self.road_type)));
        };
        length_unit(&e.value).ok_or_else(|| self.error(Some(e.line), ErrorKind::UnknownUnit(e.value.clone())))
    }

    /// A length parameter in metres, if given.
    fn length(&self, key: &str) -> Result<Option<(f64, &Entry)>, RoadError> {
        let Some(e) = self.parameter(key) else { return Ok(None) };
        let metres = self.value(e)? * self.metres_per_unit()?;
        if !metres.is_finite() {
            let kind = ErrorKind::InvalidParameter {
                name: e.key.clone(),
                value: e.value.clone(),
                allowed: "finite in metres",
            };
            return Err(self.error(Some(e.line), kind));
        }
        Ok(Some((metres, e)))
    }

    fn required_length(&self, key: &'static str) -> Result<(f64, &Entry), RoadError> {
        let missing = ErrorKind::MissingParameter { name: key, road_type: self.road_type };
        self.length(key)?.ok_or_else(|| self.error(None, missing))
    }

    fn positive_length(&self, key: &'static str) -> Result<f64, RoadError> {
        let (v, e) = self.required_length(key)?;
        self.check(v > 0.0, e, "> 0")?;
        Ok(v)
    }

    fn check(&self, ok: bool, e: &Entry, allowed: &'static str) -> Result<(), RoadError> {
        if ok {
            return Ok(());
        }
        let kind = ErrorKind::InvalidParameter { name: e.key.clone(), value: e.value.clone(), allowed };
        Err(self.error(Some(e.line), kind))
    }

    /// DIRECTION, if given, must be 0.
    fn crosswise(&self) -> Result<(), RoadError> {
        match self.parameter("DIRECTION") {
            Some(e) => {
                let v = self.value(e)?;
                self.check(v == 0.0, e, "0 (across the road): a 2-D profile has no lateral position")
            }
            None => Ok(()),
        }
    }

    fn poly_line(&self) -> Result<Shape, RoadError> {
        let missing = ErrorKind::MissingParameter { name: "(XZ_DATA)", road_type: "poly_line" };
        let block = self.doc.xz_data.as_ref().ok_or_else(|| self.error(None, missing))?;
        let scale = self.metres_per_unit()?;
        let (mut xs, mut zs, mut lines) = (Vec::new(), Vec::new(), Vec::new());
        for (line, row) in &block.rows {
            let values: Option<Vec<f64>> = row.split([' ', '\t', ',']).filter(|s| !s.is_empty()).map(number).collect();
            let Some(values) = values.filter(|v| v.len() == 2 || v.len() == 3) else {
                let expected = "2 or 3 numbers: x z_left [z_right]";
                return Err(self.error(Some(*line), ErrorKind::Malformed { text: row.clone(), expected }));
            };
            xs.push(values[0] * scale);
            zs.push(values[1] * scale);
            lines.push(*line);
        }
        PolyLine::new(xs, zs)
            .map(Shape::PolyLine)
            .map_err(|e| poly_line_error(self.source, e, &lines, block.line, scale))
    }

    fn shape(&self) -> Result<Shape, RoadError> {
        Ok(match self.road_type {
            "flat" => Shape::Flat,
            "poly_line" => self.poly_line()?,
            "plank" => {
                self.crosswise()?;
                let (height, _) = self.required_length("HEIGHT")?;
                let (start, _) = self.required_length("START")?;
                let length = self.positive_length("LENGTH")?;
                let bevel_edge_length = match self.length("BEVEL_EDGE_LENGTH")? {
                    Some((b, e)) => {
                        self.check((0.0..=0.5 * length).contains(&b), e, ">= 0 and <= LENGTH / 2")?;
                        b
                    }
                    None => 0.0,
                };
                let edge_rounded = match self.parameter("EDGE_ROUNDED") {
                    Some(e) => {
                        let v = self.value(e)?;
                        self.check(v == 0.0 || v == 1.0, e, "0 (bevelled) or 1 (rounded)")?;
                        v == 1.0
                    }
                    None => false,
                };
                Shape::Plank(Plank { height, start, length, bevel_edge_length, edge_rounded })
            }
            "pot_hole" => {
                self.crosswise()?;
                let (depth, _) = self.required_length("DEPTH")?;
                let (start, _) = self.required_length("START")?;
                Shape::PotHole(PotHole { depth, start, length: self.positive_length("LENGTH")? })
            }
            "ramp" => {
                self.crosswise()?;
                let (height, _) = self.required_length("HEIGHT")?;
                let (start, _) = self.required_length("START")?;
                let missing = ErrorKind::MissingParameter { name: "SLOPE", road_type: "ramp" };
                let e = self.parameter("SLOPE").ok_or_else(|| self.error(None, missing))?;
                let slope = self.value(e)?;
                self.check(slope > 0.0, e, "> 0 (dz/dx; 1 is 45 degrees)")?;
                Shape::Ramp(Ramp { height, start, slope })
            }
            "roof" => {
                self.crosswise()?;
                let (height, _) = self.required_length("HEIGHT")?;
                let (start, _) = self.required_length("START")?;
                Shape::Roof(Roof { height, start, length: self.positive_length("LENGTH")? })
            }
            "sine" => {
                let (amplitude, _) = self.required_length("AMPLITUDE")?;
                let wave_length = self.positive_length("WAVE_LENGTH")?;
                let (start, _) = self.required_length("START")?;
                let length = match self.length("LENGTH")? {
                    Some((l, e)) => {
                        self.check(l > 0.0, e, "> 0")?;
                        Some(l)
                    }
                    None => None,
                };
                Shape::Sine(Sine { amplitude, wave_length, start, length })
            }
            other => unreachable!("road_type() gave {other}"),
        })
    }
}

pub(crate) fn parse(text: &str, source: &str) -> Result<Road, RoadError> {
    let doc = lex(text, source)?;
    let mut reader = Reader { doc: &doc, source, road_type: "flat" };
    let model_line = reader.section("MODEL").map(|s| s.line);
    if let Some(e) = reader.entry("MODEL", "METHOD")
        && !e.value.eq_ignore_ascii_case("2d")
    {
        return Err(reader.error(Some(e.line), ErrorKind::UnsupportedMethod(e.value.clone())));
    }
    let e = reader.entry("MODEL", "ROAD_TYPE").ok_or_else(|| reader.error(model_line, ErrorKind::MissingRoadType))?;
    reader.road_type =
        road_type(&e.value).ok_or_else(|| reader.error(Some(e.line), ErrorKind::UnknownRoadType(e.value.clone())))?;
    let shape = reader.shape()?;
    let offset = reader.length("OFFSET")?.map_or(0.0, |(v, _)| v);
    Ok(Road::new(shape).with_offset(offset))
}

/// A TeimOrbit 2D road data file of the road, lengths in metres. Numbers are written as the
/// shortest decimals that read back to the same f64, so the file reads back to an equal road.
pub(crate) fn write(road: &Road) -> Result<String, ErrorKind> {
    let mut params: Vec<(&str, String)> = vec![("OFFSET", road.offset().to_string())];
    let mut xz = None;
    match road.shape() {
        Shape::Flat => {}
        Shape::PolyLine(p) => xz = Some(p),
        Shape::Plank(p) => params.extend([
            ("HEIGHT", p.height.to_string()),
            ("START", p.start.to_string()),
            ("LENGTH", p.length.to_string()),
            ("BEVEL_EDGE_LENGTH", p.bevel_edge_length.to_string()),
            ("EDGE_ROUNDED", (p.edge_rounded as u8).to_string()),
            ("DIRECTION", "0".into()),
        ]),
        Shape::PotHole(p) => params.extend([
            ("DEPTH", p.depth.to_string()),
            ("START", p.start.to_string()),
            ("LENGTH", p.length.to_string()),
        ]),
        Shape::Ramp(p) => params.extend([
            ("HEIGHT", p.height.to_string()),
            ("START", p.start.to_string()),
            ("SLOPE", p.slope.to_string()),
        ]),
        Shape::Roof(p) => params.extend([
            ("HEIGHT", p.height.to_string()),
            ("START", p.start.to_string()),
            ("LENGTH", p.length.to_string()),
        ]),
        Shape::Sine(p) => {
            params.extend([
                ("AMPLITUDE", p.amplitude.to_string()),
                ("WAVE_LENGTH", p.wave_length.to_string()),
                ("START", p.start.to_string()),
            ]);
            if let Some(l) = p.length {
                params.push(("LENGTH", l.to_string()));
            }
        }
        Shape::Step(_) | Shape::Cleat(_) => {
            let why = "TeimOrbit has no smooth step or (1 - cos) cleat; sample it into a poly_line";
            return Err(ErrorKind::CannotWrite { kind: road.shape().name(), format: "a TeimOrbit .rdf", why });
        }
        Shape::Crg(_) => {
            let why = "a 2-D road data file holds no OpenCRG grid; sample the track into a poly_line";
            return Err(ErrorKind::CannotWrite { kind: road.shape().name(), format: "a TeimOrbit .rdf", why });
        }
    }
    let rule = |name: &str| format!("${:-<69}{name}\n", "");
    let mut out = String::with_capacity(64 * xz.map_or(0, |p| p.x().len()) + 1024);
    out += &rule("MDI_HEADER");
    out += "[MDI_HEADER]\nFILE_TYPE = 'rdf'\nFILE_VERSION = 5.00\nFILE_FORMAT = 'ASCII'\n";
    out += &rule("UNITS");
    out += "[UNITS]\nLENGTH = 'meter'\nFORCE = 'newton'\nANGLE = 'degree'\nMASS = 'kg'\nTIME = 'sec'\n";
    out += &rule("MODEL");
    out += &format!("[MODEL]\nMETHOD = '2D'\nROAD_TYPE = '{}'\n", road.shape().name());
    out += &rule("PARAMETERS");
    out += "[PARAMETERS]\n";
    for (key, value) in params {
        out += &format!("{key} = {value}\n");
    }
    if let Some(p) = xz {
        out += "(XZ_DATA)\n{ x z_left z_right }\n";
        for (x, z) in p.x().iter().zip(p.z()) {
            out += &format!("{x} {z} {z}\n");
        }
    }
    Ok(out)
}
