//! The tire standing under a given load: the hub height at which the settled tire carries it.
//! A vehicle model knows its static axle loads, the tire its compliance and its road; with this
//! the tire finds its own start, whatever the road's height and shape under the patch.

use crate::geometry::{HubMotion, Surface};
use crate::tire::{PatchRing, RoadTire, RoadTireError};
use std::fmt;

/// Why no hub height carries the load.
#[derive(Clone, Debug, PartialEq)]
pub enum SettleUnderLoadError {
    /// The load is not finite, or not above zero.
    InvalidLoad(f64),
    /// Settling the tire at a trial height failed.
    Tire(RoadTireError),
    /// No height within [`MAX_DEFLECTION`] below the unloaded one carries the load.
    TooHeavy { load: f64, at_max_deflection: f64 },
}

impl fmt::Display for SettleUnderLoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidLoad(v) => write!(f, "the load {v} N is not allowed: it must be finite and > 0"),
            Self::Tire(e) => write!(f, "{e}"),
            Self::TooHeavy { load, at_max_deflection } => write!(
                f,
                "no hub height carries {load} N: {MAX_DEFLECTION} m below the unloaded height the settled tire carries \
                 {at_max_deflection} N"
            ),
        }
    }
}

impl std::error::Error for SettleUnderLoadError {}

/// The deepest deflection tried [m], below the unloaded hub height (road height under the hub
/// plus the ring's radius): a third of the default radius, far past any tire's working range.
pub const MAX_DEFLECTION: f64 = 0.1;

/// Trial deflection step [m] while bracketing: 4 mm, a fifth of a passenger tire's static
/// deflection, so that the bracket is found within a few settles.
const BRACKET_STEP: f64 = 4e-3;

/// The relative force tolerance of the height found: 1e-9 of the load, six orders of magnitude
/// below the 2 % a start at rest asks for and above the settle's own rounding (1e-12).
pub const LOAD_TOLERANCE: f64 = 1e-9;

impl<R: PatchRing, S: Surface> RoadTire<R, S> {
    /// Puts the hub at the height at which the settled tire's force on the hub,
    /// `axle_fz(self)` (z up; for the REF ring `axle_load().fz`), equals `load` [N], and leaves
    /// the tire settled there ([`RoadTire::settle`]). Returns the height [m]. The hub's x, speed and
    /// spin are the tire's; its vertical velocity and accelerations are set to zero.
    ///
    /// The settled force falls monotonically as the hub rises (to minus the ring's weight clear of
    /// the road): the height is bracketed from the unloaded height down in [`BRACKET_STEP`]s, then
    /// found by regula falsi with the Illinois modification, to [`LOAD_TOLERANCE`] of the load.
    pub fn settle_under_load(
        &mut self,
        load: f64,
        axle_fz: impl Fn(&Self) -> f64,
    ) -> Result<f64, SettleUnderLoadError> {
        if !(load.is_finite() && load > 0.0) {
            return Err(SettleUnderLoadError::InvalidLoad(load));
        }
        let unloaded = self.road_height() + self.ring().radius();
        // The residual (settled force - load) at a hub height: > 0 below the answer.
        let residual = |tire: &mut Self, z: f64| -> Result<f64, SettleUnderLoadError> {
            let hub = HubMotion { z, vz: 0.0, ax: 0.0, az: 0.0, ..*tire.hub() };
            tire.set_hub(hub).map_err(SettleUnderLoadError::Tire)?;
            tire.settle().map_err(SettleUnderLoadError::Tire)?;
            Ok(axle_fz(tire) - load)
        };
        // Bracket: `hi` a height with residual < 0 (too little force), `lo` one with > 0.
        let (mut hi, mut f_hi) = (unloaded, residual(self, unloaded)?);
        let (mut lo, mut f_lo) = (hi, f_hi);
        let mut deflection = 0.0;
        while f_lo <= 0.0 {
            if f_lo == 0.0 {
                return Ok(lo);
            }
            (hi, f_hi) = (lo, f_lo);
            deflection += BRACKET_STEP;
            if deflection > MAX_DEFLECTION * (1.0 + 1e-12) {
                return Err(SettleUnderLoadError::TooHeavy { load, at_max_deflection: f_lo + load });
            }
            lo = unloaded - deflection;
            f_lo = residual(self, lo)?;
        }
        if f_hi > 0.0 {
            // Even the unloaded height carries more (a road rising under the patch): go up.
            while f_hi > 0.0 {
                (lo, f_lo) = (hi, f_hi);
                hi += BRACKET_STEP;
                if hi > unloaded + MAX_DEFLECTION {
                    return Err(SettleUnderLoadError::TooHeavy { load, at_max_deflection: f_hi + load });
                }
                f_hi = residual(self, hi)?;
            }
        }
        // Regula falsi (Illinois): the end kept twice has its residual halved.
        let tolerance = LOAD_TOLERANCE * load;
        let mut kept = 0i8;
        let mut best = (lo, f_lo);
        for _ in 0..200 {
            let z = lo - f_lo * (hi - lo) / (f_hi - f_lo);
            let z = if z > lo && z < hi { z } else { 0.5 * (lo + hi) };
            let f = residual(self, z)?;
            if f.abs() < best.1.abs() {
                best = (z, f);
            }
            if f.abs() <= tolerance || (hi - lo) < 1e-13 {
                break;
            }
            if f > 0.0 {
                (lo, f_lo) = (z, f);
                if kept == 1 {
                    f_hi *= 0.5;
                }
                kept = 1;
            } else {
                (hi, f_hi) = (z, f);
                if kept == -1 {
                    f_lo *= 0.5;
                }
                kept = -1;
            }
        }
        if self.hub().z != best.0 {
            residual(self, best.0)?;
        }
        Ok(best.0)
    }
}
