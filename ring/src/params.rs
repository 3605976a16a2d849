//! Tire parameters (Table 1 of the paper, with the identified stiffnesses) and their validation.
//! What each parameter is (name, unit, range) is declared once, in [`crate::spec`].

use crate::spec::PARAMETERS;
pub use crate::spec::{Parameter, Range};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The largest number of flexible modes N a model may carry. The steady contact deflection
/// converges with N (0.056 % short at N = 100, 0.0073 % at 200; see `docs/model.md`).
pub const MAX_MODES: usize = 1000;

/// Sidewall damping (Eq. 27, 30).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Damping {
    /// One modal damping ratio zeta for every mode: c_n = 2 zeta sqrt(k_n(0) m_n), with the
    /// non-rotating k_n, so that c_n is a property of the tire and does not change with speed.
    ModalRatio(f64),
    /// Distributed viscous damping of the sidewall [N s/m^2]: c_n = c_v + c_w n^2 (Eq. 30).
    Distributed { radial: f64, tangential: f64 },
}

/// Parameters of the ring on elastic foundation.
///
/// Angles and the contact point follow the project's ISO 8855 convention; see [`super::frame`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TireParameters {
    /// Mean ring radius r [m].
    pub radius: f64,
    /// Ring width b [m].
    pub width: f64,
    /// Ring thickness h [m] (documentation only: the inextensible ring does not use it).
    pub thickness: f64,
    /// Ring cross-section area A [m^2].
    pub area: f64,
    /// Ring density rho [kg/m^3].
    pub density: f64,
    /// Bending stiffness EI [N m^2].
    pub bending_stiffness: f64,
    /// Inflation pressure p0 [Pa].
    pub pressure: f64,
    /// Radial sidewall stiffness k_w [N/m^2].
    pub radial_stiffness: f64,
    /// Tangential sidewall stiffness k_v [N/m^2].
    pub tangential_stiffness: f64,
    /// Sidewall damping.
    pub damping: Damping,
    /// Number of flexible modes N (n = 1..N); the torsional mode n = 0 is always included.
    pub modes: usize,
    /// Fixed-frame angle phi0 of the contact point from the downward vertical, positive toward
    /// the front [rad].
    pub contact_angle: f64,
}

impl Default for TireParameters {
    /// The 195/70R14 tire of Table 1 with EI = 1.41 N m^2, k_w = 1.64e6 N/m^2, k_v = 2.19e5 N/m^2
    /// (Sec. 3), modal damping 0.1 and 30 modes.
    fn default() -> Self {
        Self {
            radius: 0.285,
            width: 0.16,
            thickness: 0.01,
            area: 0.0016,
            density: 2280.0,
            bending_stiffness: 1.41,
            pressure: 2.5e5,
            radial_stiffness: 1.64e6,
            tangential_stiffness: 2.19e5,
            damping: Damping::ModalRatio(0.1),
            modes: 30,
            contact_angle: 0.0,
        }
    }
}

/// A parameter outside its allowed range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    pub parameter: Parameter,
    pub value: f64,
    pub allowed: Range,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Named as the FMU variable and the parameter file's field (`ring.r`), not the paper's symbol.
        write!(
            f,
            "parameter {} = {} is not allowed: it must be {}",
            self.parameter.spec().name,
            self.value,
            self.allowed
        )
    }
}

impl std::error::Error for ParameterError {}

/// A parameter set whose ring has no static stiffness against the hub in some mode: each value is
/// allowed alone, the set is not (the ring would drift or turn without bound under any load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StiffnessError {
    /// k_1 = k_v + k_w = 0 (Eq. 13 at n = 1): nothing holds the ring's centre to the hub.
    NoTranslationStiffness,
    /// k_0 = k_v = 0 (Eq. 13 at n = 0): nothing holds the ring from turning on the rim.
    NoRotationStiffness,
}

impl fmt::Display for StiffnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StiffnessError::NoTranslationStiffness => write!(
                f,
                "sidewall.kw = 0 and sidewall.kv = 0: the ring has no static stiffness against the hub (mode n = 1, \
                 k_1 = k_v + k_w = 0, Eq. 13), so under any load it drifts without bound; set either above 0"
            ),
            StiffnessError::NoRotationStiffness => write!(
                f,
                "sidewall.kv = 0: the ring has no static stiffness against turning on the rim (mode n = 0, \
                 k_0 = k_v = 0, Eq. 13), so any tangential force turns it without bound; set sidewall.kv above 0"
            ),
        }
    }
}

impl std::error::Error for StiffnessError {}

impl TireParameters {
    /// Checks every parameter of [`PARAMETERS`] against its range; the first one out of range is
    /// reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        PARAMETERS.iter().try_for_each(|spec| spec.check(self))
    }

    /// Checks that every mode has a static stiffness, k_n(0) > 0 (Eq. 13): the modes n >= 2 always
    /// have one (EI > 0, p0 >= 0), n = 1 needs k_v + k_w > 0 and n = 0 needs k_v > 0. Each parameter
    /// passes [`Self::validate`] alone; a model to be stepped needs this too.
    pub fn check_static_stiffness(&self) -> Result<(), StiffnessError> {
        if self.tangential_stiffness + self.radial_stiffness <= 0.0 {
            Err(StiffnessError::NoTranslationStiffness)
        } else if self.tangential_stiffness <= 0.0 {
            Err(StiffnessError::NoRotationStiffness)
        } else {
            Ok(())
        }
    }

    /// Ring mass per unit length rho A [kg/m].
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }

    /// Total ring mass 2 pi r rho A [kg]: the mass the tire adds to the hub.
    pub fn ring_mass(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.radius * self.mass_per_length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        TireParameters::default().validate().unwrap();
    }

    #[test]
    fn errors_name_the_parameter_value_and_range() {
        let p = TireParameters { radius: -0.1, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert_eq!(e.parameter, Parameter::Radius);
        assert_eq!(e.to_string(), "parameter ring.r = -0.1 is not allowed: it must be finite and > 0");
        let p = TireParameters { damping: Damping::ModalRatio(-0.5), ..Default::default() };
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "parameter damping.zeta = -0.5 is not allowed: it must be in [0, 1)"
        );
        let p = TireParameters { damping: Damping::ModalRatio(1.0), ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::DampingRatio);
        let p = TireParameters { modes: 0, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::Modes);
        let p = TireParameters { modes: MAX_MODES + 1, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::Modes);
        let p = TireParameters { radial_stiffness: f64::NAN, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::RadialStiffness);
        let p = TireParameters { tangential_stiffness: -1.0, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::TangentialStiffness);
    }

    #[test]
    fn static_stiffness_is_that_of_modes_0_and_1() {
        TireParameters::default().check_static_stiffness().unwrap();
        let floating = TireParameters { radial_stiffness: 0.0, tangential_stiffness: 0.0, ..Default::default() };
        assert_eq!(floating.check_static_stiffness(), Err(StiffnessError::NoTranslationStiffness));
        assert!(
            floating
                .check_static_stiffness()
                .unwrap_err()
                .to_string()
                .starts_with("sidewall.kw = 0 and sidewall.kv = 0")
        );
        let turning = TireParameters { tangential_stiffness: 0.0, ..Default::default() };
        assert_eq!(turning.check_static_stiffness(), Err(StiffnessError::NoRotationStiffness));
        assert!(turning.check_static_stiffness().unwrap_err().to_string().starts_with("sidewall.kv = 0:"));
        // The same modes by Eq. 13: k_0 = k_v and k_1 = k_v + k_w are zero, every other is not.
        use crate::modal::modal_stiffness;
        // Zero to rounding: the cancelled terms are of the order of p0 b / r = 1.4e5 N/m2.
        assert!(modal_stiffness(&floating, 1, 0.0).abs() < 1e-9);
        assert!(modal_stiffness(&turning, 0, 0.0).abs() < 1e-9);
        assert!((2..=floating.modes).all(|n| modal_stiffness(&floating, n, 0.0) > 0.0));
        // Only k_w = 0 leaves every mode stiff.
        TireParameters { radial_stiffness: 0.0, ..Default::default() }.check_static_stiffness().unwrap();
    }
}
