//! OpenCRG road surfaces (`.crg`, ASAM OpenCRG 1.x) and the track of one wheel on them.
//!
//! The file is read, and the surface z(u, v) evaluated, by the `opencrg` crate: the ASCII and
//! binary data formats (LRFI, LDFI, KRBI, KDBI), the reference line with its heading, slope and
//! banking channels, evenly spaced and positioned long sections, `$ROAD_CRG_MODS` (scaling,
//! placement, NaN handling), `$ROAD_CRG_OPTS` (border modes and offsets in u and v, smoothing
//! zones) with the C API's defaults, and included files (`$ROAD_CRG_FILE`). Its heights follow
//! the ASAM C API's `crgEvaluv2z` with the file's modifiers applied (`tests/python/test_crg.py`
//! compares them with the C API through `pycrg`).
//!
//! A [`CrgTrack`] is the profile z(u) that a wheel rolling along the reference line at the
//! lateral position v (positive left) meets: u is the road coordinate x of a [`crate::Road`].
//! Heading and curvature of the reference line do not enter it (an in-plane tire rolls along u).
//!
//! Refused, each naming the file and what is wrong: what `opencrg` cannot read (a missing
//! `$ROAD_CRG` block or data section, an unknown data format, a binary file shorter than its
//! header declares, a text file with fewer cross sections than its header declares, ...), a
//! cross section without any value (NaN only: `GRID_NAN_MODE` has no value to keep), and a track
//! that meets no surface: v beyond the grid with `BORDER_MODE_V = 0`, or NaN on the track (NaN
//! kept by `GRID_NAN_MODE = 0`, or in the slope or banking channel). Other NaN entries of the
//! grid are replaced as the C API does (`GRID_NAN_MODE`, by default 2: by the last valid value
//! to their left in the cross section, those at its left border by the first valid one).

use std::fmt;
use std::path::Path;
use std::sync::Arc;

use opencrg::{CrgGrid, Uv};

use crate::error::{ErrorKind, RoadError};

/// The step of the backward difference that gives the slope where the profile is not linear
/// between two cross sections (in smoothing zones, beyond the grid) [m]. The rounding error of
/// the difference is about 1e-16 |z| / 1e-6 = 1e-10 |z|.
const SLOPE_STEP: f64 = 1e-6;

/// An OpenCRG grid loaded from a file.
#[derive(Clone, Debug)]
pub struct CrgSurface {
    grid: Arc<CrgGrid>,
    /// The file, for errors.
    source: String,
}

impl CrgSurface {
    /// Reads a `.crg` file, and checks its NaN entries.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, RoadError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| RoadError::new(&source, None, ErrorKind::Io(e.to_string())))?;
        let header = Header::scan(&bytes, &source)?;
        let grid = CrgGrid::from_path(path).map_err(|e| crg_error(&source, e))?;
        Self::checked(grid, &header, source)
    }

    /// Parses the bytes of a `.crg` file (without includes); `source` names it in errors.
    pub fn from_bytes(bytes: &[u8], source: &str) -> Result<Self, RoadError> {
        let header = Header::scan(bytes, source)?;
        let grid = CrgGrid::from_bytes(bytes).map_err(|e| crg_error(source, e))?;
        Self::checked(grid, &header, source.to_owned())
    }

    fn checked(grid: CrgGrid, header: &Header, source: String) -> Result<Self, RoadError> {
        let (nu, nv) = grid.dims();
        if let Some(declared) = header.cross_sections().filter(|&declared| declared != nu) {
            let what = format!(
                "the data section holds {nu} cross sections, the header (REFERENCE_LINE_START_U, _END_U, \
                     _INCREMENT) declares {declared}: the file is cut short or its header is wrong"
            );
            return Err(RoadError::new(&source, None, ErrorKind::Crg(what)));
        }
        let (u0, u1) = grid.u_range();
        let at = |i: usize| if nu > 1 { u0 + (u1 - u0) * i as f64 / (nu - 1) as f64 } else { u0 };
        for (i, section) in grid.z_values().chunks(nv).enumerate() {
            if section.iter().all(|z| z.is_nan()) {
                let what = format!("cross section {} (u = {} m) has no value: every entry is NaN", i + 1, at(i));
                return Err(RoadError::new(&source, None, ErrorKind::Crg(what)));
            }
        }
        Ok(Self { grid: Arc::new(grid), source })
    }

    pub fn grid(&self) -> &CrgGrid {
        &self.grid
    }

    pub fn source(&self) -> &str {
        &self.source
    }

    /// The track at lateral position `v` [m], positive left.
    pub fn track(&self, v: f64) -> Result<CrgTrack, RoadError> {
        CrgTrack::new(self.clone(), v)
    }
}

/// What the reader checks itself in the text header, before `opencrg` reads the file (which
/// is lenient there): the `$ROAD_CRG` block, the data format, and the cross sections that the
/// header declares.
struct Header {
    start_u: f64,
    end_u: Option<f64>,
    increment: Option<f64>,
}

/// The data formats of OpenCRG: L (long, text) or K (binary), R (real, 4 bytes) or D (double).
const FORMATS: [&str; 4] = ["LRFI", "LDFI", "KRBI", "KDBI"];

impl Header {
    fn scan(bytes: &[u8], source: &str) -> Result<Header, RoadError> {
        let fail = |line, what: String| Err(RoadError::new(source, line, ErrorKind::Crg(what)));
        let (mut road_block, mut include, mut format, mut data) = (false, false, None, false);
        let mut block = String::new();
        let mut header = Header { start_u: 0.0, end_u: None, increment: None };
        for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
            let line = i + 1;
            let text = String::from_utf8_lossy(raw);
            let t = text.trim_end();
            if t.starts_with("$$$$") {
                data = true;
                break;
            }
            if let Some(name) = t.strip_prefix('$') {
                block = name.split(['!', ' ', '\t']).next().unwrap_or("").to_ascii_uppercase();
                road_block |= block == "ROAD_CRG";
                include |= block == "ROAD_CRG_FILE";
                continue;
            }
            if let Some(f) = t.strip_prefix("#:") {
                let f = f.split(['!', ' ', '\t']).next().unwrap_or("").to_ascii_uppercase();
                if !FORMATS.contains(&f.as_str()) {
                    return fail(
                        Some(line),
                        format!("unknown data format \"#:{f}\": expected one of {}", FORMATS.join(", ")),
                    );
                }
                format = Some(f);
                continue;
            }
            if block != "ROAD_CRG" {
                continue;
            }
            let Some((key, value)) = t.split('!').next().unwrap_or("").split_once('=') else { continue };
            let value = crate::csv::number(value);
            match key.trim().to_ascii_uppercase().as_str() {
                "REFERENCE_LINE_START_U" => header.start_u = value.unwrap_or(0.0),
                "REFERENCE_LINE_END_U" => header.end_u = value,
                "REFERENCE_LINE_INCREMENT" => header.increment = value,
                _ => {}
            }
        }
        if include {
            // The blocks may be in the included files, which opencrg reads and checks.
            return Ok(Header { end_u: None, ..header });
        }
        if !road_block {
            return fail(
                None,
                "missing $ROAD_CRG block (the road parameters, REFERENCE_LINE_INCREMENT at least)".into(),
            );
        }
        if format.is_none() {
            return fail(
                None,
                format!("missing data format line \"#:\" in $KD_DEFINITION: expected one of {}", FORMATS.join(", ")),
            );
        }
        if !data {
            return fail(None, "missing data section (the line of $$$$ before the data)".into());
        }
        Ok(header)
    }

    /// The number of cross sections that START_U, END_U and INCREMENT declare, if all are given.
    fn cross_sections(&self) -> Option<usize> {
        let (end, inc) = (self.end_u?, self.increment?);
        let n = ((end - self.start_u) / inc).round() + 1.0;
        (n.is_finite() && n >= 1.0).then_some(n as usize)
    }
}

/// An `opencrg` error as a [`RoadError`] of `source`.
fn crg_error(source: &str, e: opencrg::Error) -> RoadError {
    match e {
        opencrg::Error::Syntax { line, reason } => RoadError::new(source, Some(line), ErrorKind::Crg(reason.into())),
        opencrg::Error::Io { message, .. } => RoadError::new(source, None, ErrorKind::Io(message)),
        other => RoadError::new(source, None, ErrorKind::Crg(other.to_string())),
    }
}

/// The profile z(u) of a [`CrgSurface`] along the line at lateral position v: the height a
/// wheel rolling at v meets, u being the road coordinate x.
///
/// - Height: `opencrg`'s elevation at (u, v), that of the C API's `crgEvaluv2z` with the
///   file's modifiers and options. Beyond the first and last cross section the file's
///   `BORDER_MODE_U` decides (keep, by default: the end heights held; zero, repeat, reflect); a
///   file that asks for no surface there (mode 0) gets its end heights held.
/// - Slope dz/du: between two cross sections the profile at fixed v is linear (the grid is
///   bilinear, the reference-line height and banking linear in u), so the slope is the chord of
///   the cell (the left-hand limit at a cross section). Where it is not linear (smoothing
///   zones) and beyond the grid, a backward difference over [`SLOPE_STEP`].
#[derive(Clone)]
pub struct CrgTrack {
    surface: CrgSurface,
    v: f64,
    /// The cross sections' u [m], increasing.
    u: Vec<f64>,
    /// The heights there [m].
    z: Vec<f64>,
    /// Whether the profile is linear on the cell i .. i + 1.
    linear: Vec<bool>,
}

impl fmt::Debug for CrgTrack {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (nu, nv) = self.surface.grid.dims();
        write!(f, "CrgTrack {{ source: {:?}, v: {}, grid: {nu} x {nv} }}", self.surface.source, self.v)
    }
}

/// Two tracks are equal when they are on the same loaded grid (not a copy) at the same v.
impl PartialEq for CrgTrack {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.surface.grid, &other.surface.grid) && self.v == other.v
    }
}

impl CrgTrack {
    fn new(surface: CrgSurface, v: f64) -> Result<Self, RoadError> {
        let fail = |what: String| Err(RoadError::new(&surface.source, None, ErrorKind::Crg(what)));
        if !v.is_finite() {
            return fail(format!("track v = {v} m is not finite"));
        }
        let grid = &surface.grid;
        let (nu, _) = grid.dims();
        let (u0, u1) = grid.u_range();
        let (v0, v1) = grid.v_range();
        let u: Vec<f64> =
            (0..nu).map(|i| if nu > 1 { u0 + (u1 - u0) * i as f64 / (nu - 1) as f64 } else { u0 }).collect();
        let mut z = Vec::with_capacity(nu);
        for &ui in &u {
            match grid.elevation_at_uv(Uv { u: ui, v }) {
                Some(zi) if zi.is_finite() => z.push(zi),
                Some(zi) => return fail(format!("the track at v = {v} m has the height {zi} m at u = {ui} m")),
                None if v < v0 || v > v1 => {
                    return fail(format!(
                        "track v = {v} m is outside the grid's long sections ({v0} to {v1} m) and the file's \
                         BORDER_MODE_V = 0 gives no surface there"
                    ));
                }
                None => {
                    let why = match grid.grid_at_uv(Uv { u: ui, v }) {
                        None => "the grid is NaN there (NaN at the border kept by GRID_NAN_MODE = 0)",
                        Some(_) => "the reference line's slope or banking is NaN there",
                    };
                    return fail(format!("the track at v = {v} m has no height at u = {ui} m: {why}"));
                }
            }
        }
        let linear = (1..nu)
            .map(|i| {
                let mid = grid.elevation_at_uv(Uv { u: 0.5 * (u[i - 1] + u[i]), v });
                let chord = 0.5 * (z[i - 1] + z[i]);
                // Rounding of the bilinear sum: a few ulp of the terms, far below 1e-12 m.
                mid.is_some_and(|m| (m - chord).abs() <= 1e-12 * (1.0 + chord.abs()))
            })
            .collect();
        Ok(Self { surface, v, u, z, linear })
    }

    pub fn surface(&self) -> &CrgSurface {
        &self.surface
    }

    /// The lateral position of the track [m], positive left.
    pub fn v(&self) -> f64 {
        self.v
    }

    /// The cross sections' u [m] (where the slope jumps).
    pub fn nodes(&self) -> &[f64] {
        &self.u
    }

    /// The heights at the cross sections [m].
    pub fn node_heights(&self) -> &[f64] {
        &self.z
    }

    /// Whether the profile is linear between every two cross sections (no smoothing zone), so
    /// that inside the grid it is the poly line through [`Self::nodes`] and
    /// [`Self::node_heights`] (to rounding).
    pub fn piecewise_linear(&self) -> bool {
        self.linear.iter().all(|&l| l)
    }

    /// The first and last cross section's u [m].
    pub fn u_range(&self) -> (f64, f64) {
        (self.u[0], self.u[self.u.len() - 1])
    }

    /// The height at u [m].
    pub fn height(&self, u: f64) -> f64 {
        if u.is_nan() {
            return f64::NAN;
        }
        match self.surface.grid.elevation_at_uv(Uv { u, v: self.v }) {
            Some(z) => z,
            // BORDER_MODE_U = 0 beyond the grid (the only None left after the track's checks).
            None if u < self.u[0] => self.z[0],
            None => self.z[self.z.len() - 1],
        }
    }

    /// dz/du at u [1], the left-hand limit at a cross section.
    pub fn slope(&self, u: f64) -> f64 {
        let last = self.u.len() - 1;
        if u > self.u[0] && u <= self.u[last] {
            let i = self.u.partition_point(|&p| p < u).clamp(1, last);
            if self.linear[i - 1] {
                return (self.z[i] - self.z[i - 1]) / (self.u[i] - self.u[i - 1]);
            }
        }
        (self.height(u) - self.height(u - SLOPE_STEP)) / SLOPE_STEP
    }
}
