//! The contact parameters of the road mode, with their defaults and validation.

use std::fmt;

/// The tread and its discretization (docs/road.md, "Defaults").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ContactParameters {
    /// Radial tread stiffness per metre of circumference [N/m^2].
    pub tread_stiffness: f64,
    /// Radial tread damping per metre of circumference [N s/m^2].
    pub tread_damping: f64,
    /// Number of contact points, evenly spaced over [-arc, +arc].
    pub points: usize,
    /// Half-angle of the discretized lower arc [rad], from the downward vertical.
    pub arc: f64,
    /// Internal substep [s]: a communication step is split into substeps of at most this length.
    pub substep: f64,
    /// The radius with which the tread meets the road's sharp edges [m] (docs/road.md, "Sharp
    /// edges"): the upper corner of each vertical face taken as a quarter circle of
    /// min(this, the face's height); 0 meets it sharp.
    pub edge_radius: f64,
    /// The tread's shear and friction (docs/road.md, "Tread shear"), off by default.
    pub shear: ShearParameters,
    /// The wheel's spin: prescribed by default (docs/road.md, "The wheel").
    pub wheel: WheelParameters,
}

/// The wheel's spin (docs/road.md, "The wheel"): prescribed (`omega` an input), or free, a state
/// driven by a drive torque and held back by a brake and the tread through the ring.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct WheelParameters {
    /// Whether the spin is a state (`wheel.spin` = 2).
    pub free: bool,
    /// Rim, hub and brake disc about the axle, without the ring [kg m^2] (`wheel.inertia`).
    pub inertia: f64,
}

impl Default for WheelParameters {
    fn default() -> Self {
        Self { free: false, inertia: DEFAULT_WHEEL_INERTIA }
    }
}

/// The tread in shear: a bristle per contact point along the road's tangent, capped by Coulomb
/// friction (docs/road.md, "Tread shear"). It acts when `enabled` and `mu` > 0; otherwise the
/// tire is the frictionless one, bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ShearParameters {
    /// Whether the tread transmits shear (`tread.shear`).
    pub enabled: bool,
    /// Shear stiffness per metre of circumference per metre of deflection [N/m^2] (`tread.kx`).
    pub stiffness: f64,
    /// Shear damping per metre of circumference [N s/m^2] (`tread.cx`).
    pub damping: f64,
    /// Adhesion (static) friction coefficient (`tread.mu`).
    pub mu: f64,
    /// Sliding (kinetic) friction coefficient, at most `mu` (`tread.mu_slide`).
    pub mu_slide: f64,
}

impl Default for ShearParameters {
    fn default() -> Self {
        Self {
            enabled: false,
            stiffness: DEFAULT_SHEAR_STIFFNESS,
            damping: 0.0,
            mu: DEFAULT_MU,
            mu_slide: DEFAULT_MU_SLIDE,
        }
    }
}

impl ShearParameters {
    /// Whether the shear acts: enabled, with friction.
    pub fn active(&self) -> bool {
        self.enabled && self.mu > 0.0
    }
}

impl Default for ContactParameters {
    fn default() -> Self {
        Self {
            tread_stiffness: DEFAULT_TREAD_STIFFNESS,
            tread_damping: DEFAULT_TREAD_DAMPING,
            points: 31,
            arc: 0.6,
            substep: 2.5e-4,
            edge_radius: DEFAULT_EDGE_RADIUS,
            shear: ShearParameters::default(),
            wheel: WheelParameters::default(),
        }
    }
}

/// See docs/road.md: with the paper's ring this puts 4 kN at 19 mm of deflection, a secant
/// vertical stiffness of 210 kN/m, typical of a 195/70R14 tire at 2 bar.
pub const DEFAULT_TREAD_STIFFNESS: f64 = 3.0e6;
/// See docs/road.md: a tread loss factor k / (c omega) of 0.05 at the 80 Hz hub mode.
pub const DEFAULT_TREAD_DAMPING: f64 = 300.0;
/// See docs/road.md, "Sharp edges": the length t sqrt(G / E) = t / sqrt(3) over which a
/// shear-coupled rubber layer of thickness t bridges a step in its surface, for the 9 mm of
/// tread (8 mm pattern depth on its base) of a new passenger tire.
pub const DEFAULT_EDGE_RADIUS: f64 = 5e-3;
/// See docs/road.md, "Tread shear": the brush model's slip stiffness 2 k_x a^2 is 20 Fz at 4 kN
/// (MF parameter sets of passenger tires: C_Fkappa / Fz of about 20, PKX1 = 21.7) with the
/// model's half patch length a = 0.0915 m at 4 kN.
pub const DEFAULT_SHEAR_STIFFNESS: f64 = 4.8e6;
/// Dry asphalt (the MF set of a 205/60R15: PDX1 = 1.04).
pub const DEFAULT_MU: f64 = 1.0;
/// Kinetic friction of rubber on dry asphalt, some 20 % below the peak.
pub const DEFAULT_MU_SLIDE: f64 = 0.8;
/// A 14-inch steel rim (about 7 kg at a radius of gyration of about 0.16 m: 0.18 kg m^2) with
/// its hub and brake disc (about 0.1 kg m^2): an estimate (docs/road.md, "The wheel").
pub const DEFAULT_WHEEL_INERTIA: f64 = 0.3;
/// The most contact points a tire takes (the solve is dense in the points).
pub const MAX_POINTS: usize = 201;

/// A contact parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactParameter {
    TreadStiffness,
    TreadDamping,
    Points,
    Arc,
    Substep,
    EdgeRadius,
    ShearStiffness,
    ShearDamping,
    Mu,
    MuSlide,
    WheelInertia,
}

impl ContactParameter {
    /// The FMU variable's name.
    pub fn name(self) -> &'static str {
        match self {
            ContactParameter::TreadStiffness => "tread.k",
            ContactParameter::TreadDamping => "tread.c",
            ContactParameter::Points => "contact.points",
            ContactParameter::Arc => "contact.arc",
            ContactParameter::Substep => "contact.h",
            ContactParameter::EdgeRadius => "tread.edge_radius",
            ContactParameter::ShearStiffness => "tread.kx",
            ContactParameter::ShearDamping => "tread.cx",
            ContactParameter::Mu => "tread.mu",
            ContactParameter::MuSlide => "tread.mu_slide",
            ContactParameter::WheelInertia => "wheel.inertia",
        }
    }
}

/// A contact parameter out of its range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParameterError {
    pub parameter: ContactParameter,
    pub value: f64,
    pub allowed: &'static str,
}

impl fmt::Display for ContactParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is out of range: it must be {}", self.parameter.name(), self.value, self.allowed)
    }
}

impl std::error::Error for ContactParameterError {}

impl ContactParameters {
    pub fn validate(&self) -> Result<(), ContactParameterError> {
        use ContactParameter::*;
        let fail = |parameter, value, allowed| Err(ContactParameterError { parameter, value, allowed });
        if !(self.tread_stiffness.is_finite() && self.tread_stiffness > 0.0) {
            return fail(TreadStiffness, self.tread_stiffness, "finite and > 0");
        }
        if !(self.tread_damping.is_finite() && self.tread_damping >= 0.0) {
            return fail(TreadDamping, self.tread_damping, "finite and >= 0");
        }
        if !(2..=MAX_POINTS).contains(&self.points) {
            return fail(Points, self.points as f64, "an integer from 2 to 201");
        }
        if !(self.arc.is_finite() && self.arc > 0.0 && self.arc < std::f64::consts::FRAC_PI_2) {
            return fail(Arc, self.arc, "finite, > 0 and < pi/2");
        }
        if !(self.substep.is_finite() && self.substep > 0.0) {
            return fail(Substep, self.substep, "finite and > 0");
        }
        if !(self.edge_radius.is_finite() && self.edge_radius >= 0.0) {
            return fail(EdgeRadius, self.edge_radius, "finite and >= 0");
        }
        let shear = &self.shear;
        if !(shear.stiffness.is_finite() && shear.stiffness > 0.0) {
            return fail(ShearStiffness, shear.stiffness, "finite and > 0");
        }
        if !(shear.damping.is_finite() && shear.damping >= 0.0) {
            return fail(ShearDamping, shear.damping, "finite and >= 0");
        }
        if !(shear.mu.is_finite() && shear.mu >= 0.0) {
            return fail(Mu, shear.mu, "finite and >= 0");
        }
        // Kinetic friction above the static one would make a sliding point stick again at once.
        if !(shear.mu_slide.is_finite() && shear.mu_slide >= 0.0 && shear.mu_slide <= shear.mu) {
            return fail(MuSlide, shear.mu_slide, "finite, >= 0 and at most tread.mu");
        }
        if !(self.wheel.inertia.is_finite() && self.wheel.inertia > 0.0) {
            return fail(WheelInertia, self.wheel.inertia, "finite and > 0");
        }
        Ok(())
    }

    /// The fixed-frame angles of the contact points [rad] (ISO: from the downward vertical,
    /// positive toward the front), evenly spaced from -arc to +arc.
    pub fn angles(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        let spacing = 2.0 * self.arc / (self.points - 1) as f64;
        (0..self.points).map(move |j| -self.arc + spacing * j as f64)
    }

    /// The angle between neighbouring points [rad].
    pub fn spacing(&self) -> f64 {
        2.0 * self.arc / (self.points - 1) as f64
    }

    /// The count of substeps of a communication step: steps of at most contact.h, a step a
    /// rounding above a multiple of contact.h taking no extra one.
    pub fn substeps(&self, step: f64) -> f64 {
        ((step / self.substep) * (1.0 - 1e-12)).ceil().max(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_are_named() {
        assert_eq!(ContactParameters::default().validate(), Ok(()));
        let bad = ContactParameters { tread_stiffness: -1.0, ..Default::default() };
        assert_eq!(bad.validate().unwrap_err().to_string(), "tread.k = -1 is out of range: it must be finite and > 0");
        let bad = ContactParameters { points: 1, ..Default::default() };
        assert!(bad.validate().unwrap_err().to_string().starts_with("contact.points = 1 "));
        let bad = ContactParameters { substep: f64::NAN, ..Default::default() };
        assert!(bad.validate().unwrap_err().to_string().starts_with("contact.h = NaN "));
        let shear = |shear: ShearParameters| ContactParameters { shear, ..Default::default() };
        let d = ShearParameters::default();
        for (bad, message) in [
            (ShearParameters { stiffness: -1.0, ..d }, "tread.kx = -1 is out of range: it must be finite and > 0"),
            (ShearParameters { stiffness: f64::NAN, ..d }, "tread.kx = NaN is out of range: it must be finite and > 0"),
            (ShearParameters { damping: -2.0, ..d }, "tread.cx = -2 is out of range: it must be finite and >= 0"),
            (ShearParameters { mu: f64::NAN, ..d }, "tread.mu = NaN is out of range: it must be finite and >= 0"),
            (ShearParameters { mu: -0.5, ..d }, "tread.mu = -0.5 is out of range: it must be finite and >= 0"),
            (
                ShearParameters { mu_slide: 1.2, ..d },
                "tread.mu_slide = 1.2 is out of range: it must be finite, >= 0 and at most tread.mu",
            ),
        ] {
            assert_eq!(shear(bad).validate().unwrap_err().to_string(), message);
        }
    }

    #[test]
    fn points_span_the_arc_symmetrically() {
        let p = ContactParameters { points: 5, arc: 0.2, ..Default::default() };
        let angles: Vec<f64> = p.angles().collect();
        assert_eq!(angles.len(), 5);
        assert_eq!(angles[0], -0.2);
        assert_eq!(angles[2], 0.0);
        assert!((angles[4] - 0.2).abs() < 1e-16);
    }
}
