//! Parameters of the quarter car, the contact and the road, with their validation.

use crate::road::{ProfileKind, RoadProfile};
use ref_ring::TireParameters;
use std::fmt;

/// Parameters of the quarter car. Heights are measured upward (ISO 8855 z) from the road datum,
/// the level of the flat road; the road profile is a height above it.
///
/// The tire is NOT in here: its mass is carried by the tire FMU (its ring acts on the hub through
/// `axle.Fz` once the hub acceleration is fed back). `ring_mass` and `radius` are copies of the
/// tire's, used for the static balance and the contact-point geometry only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuarterCarParameters {
    /// Sprung (body) mass m_s [kg]: a quarter of the car's body.
    pub body_mass: f64,
    /// Hub (unsprung) mass m_h [kg], EXCLUDING the tire's ring: rim, hub, brake, upright, half
    /// the links. The ring is in the tire FMU.
    pub hub_mass: f64,
    /// The tire's ring mass 2 pi r rho A [kg]: only for the static balance (the static contact
    /// force (m_s + m_h + m_ring) g). Must equal the tire's.
    pub ring_mass: f64,
    /// Suspension stiffness k_s [N/m] between body and hub.
    pub suspension_stiffness: f64,
    /// Suspension damping c_s [N s/m].
    pub suspension_damping: f64,
    /// Free length of the suspension spring l0 [m]: z_body - z_hub with the spring unloaded.
    pub suspension_length: f64,
    /// Gravitational acceleration g [m/s^2], acting in -z.
    pub gravity: f64,
    /// Wheel spin omega [rad/s], positive = rolling forward (ISO 8855). Sets the road speed
    /// v = omega r. Must equal the tire's `omega`.
    pub omega: f64,
    /// Tire radius r [m] from the hub centre to the undeformed contact point. Must equal the
    /// tire's `ring.r`.
    pub radius: f64,
    /// Contact penalty stiffness k_c [N/m].
    pub contact_stiffness: f64,
    /// Contact penalty damping c_c [N s/m].
    pub contact_damping: f64,
    /// The road.
    pub road: RoadProfile,
    /// Where the tire's road force comes from: this point contact (`k_c`, `c_c`, the road) or the
    /// tire itself (a road-mode tire). See [`ContactModel`].
    pub contact: ContactModel,
}

/// Which model carries the contact between tire and road (the FMU's `contact.mode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ContactModel {
    /// The quarter car's point contact: it gives the tire (`ref_tire`) its road force
    /// `contact.Fz` from the penetration of the tread's contact point (docs/cosimulation.md).
    #[default]
    Point,
    /// None here: a road-mode tire carries the road and its contact, and acts on the hub only
    /// through `axle.Fz`. The quarter car gives the tire its hub's motion; `contact.Fz`, the
    /// penetration and its rate are 0, and `k_c`, `c_c`, `contact.w`, `contact.dw` are unused.
    External,
}

impl ContactModel {
    pub const ALL: [ContactModel; 2] = [ContactModel::Point, ContactModel::External];

    /// 1 point contact, 2 none (the tire carries the road).
    pub fn code(self) -> i32 {
        match self {
            ContactModel::Point => 1,
            ContactModel::External => 2,
        }
    }

    pub fn from_code(code: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.code() == code)
    }
}

/// 2 pi r rho A of the tire's default ring (`ref_ring::TireParameters::default()`): 6.5325 kg.
pub fn default_ring_mass() -> f64 {
    TireParameters::default().ring_mass()
}

/// The tire's default radius r (`ref_ring::TireParameters::default()`): 0.285 m.
pub fn default_ring_radius() -> f64 {
    TireParameters::default().radius
}

impl Default for QuarterCarParameters {
    /// A mid-size passenger car on 195/70R14 tires (the paper's tire):
    ///
    /// - m_s = 300 kg, a quarter of a 1.2 t body; m_h = 30 kg of hub, rim, brake and links, plus
    ///   the tire's 6.53 kg ring in the tire FMU: 36.5 kg unsprung.
    /// - k_s = 20 kN/m, c_s = 1500 N s/m: body bounce sqrt(k_s / m_s) / 2 pi = 1.3 Hz at a damping
    ///   ratio c_s / (2 sqrt(k_s m_s)) = 0.31, the usual comfort tuning.
    /// - Static load (m_s + m_h + m_ring) g = 3301 N; the tire (345 kN/m at the contact point with
    ///   30 modes) deflects 9.5 mm under it; wheel hop about 15 Hz.
    /// - Contact: k_c = 3.5e6 N/m, c_c = 200 N s/m. The road is a point contact, compression only:
    ///   a stiff penalty spring pushes the tread point out of the road. k_c is 10 times the tire's
    ///   static stiffness at the contact point (345 kN/m with 30 modes), so the penetration under
    ///   the static load (0.94 mm) is a tenth of the tire's deflection (9.5 mm) and the tire's
    ///   compliance dominates. It cannot be much stiffer: the contact force is exchanged with a
    ///   delay of one communication step, and the loop it closes through the tread point (which
    ///   has the small inertia of the high ring modes, about 0.11 kg with 30 modes) limits the
    ///   step. With these values the largest stable step is 4.5e-4 s; at 1e7 N/m it is 1.0e-4 s
    ///   (docs/cosimulation.md). c_c, 0.17 of the critical damping of that 0.11 kg on k_c, damps
    ///   the tread's bouncing on the penalty spring; it is kept small because it acts on a rate
    ///   one step old (limit 5.8e-4 s without it, 3.6e-4 s at 400 N s/m).
    /// - omega = 60 rad/s: v = 17.1 m/s (62 km/h) with r = 0.285 m.
    /// - The road is flat; the shape parameters are those of the default cleat.
    /// - The point contact carries the road ([`ContactModel::Point`]).
    fn default() -> Self {
        Self {
            body_mass: 300.0,
            hub_mass: 30.0,
            ring_mass: default_ring_mass(),
            suspension_stiffness: 2.0e4,
            suspension_damping: 1500.0,
            suspension_length: 0.3,
            gravity: 9.81,
            omega: 60.0,
            radius: default_ring_radius(),
            contact_stiffness: 3.5e6,
            contact_damping: 200.0,
            road: RoadProfile::default(),
            contact: ContactModel::Point,
        }
    }
}

/// Which parameter a [`ParameterError`] is about; `name()` is its FMU variable name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Parameter {
    BodyMass,
    HubMass,
    RingMass,
    SuspensionStiffness,
    SuspensionDamping,
    SuspensionLength,
    Gravity,
    Omega,
    Radius,
    ContactStiffness,
    ContactDamping,
    RoadProfile,
    RoadHeight,
    RoadLength,
    RoadStart,
    ContactMode,
}

impl Parameter {
    /// The FMU variable name (docs/cosimulation.md).
    pub fn name(self) -> &'static str {
        match self {
            Parameter::BodyMass => "body.m",
            Parameter::HubMass => "hub.m",
            Parameter::RingMass => "ring.m",
            Parameter::SuspensionStiffness => "suspension.k",
            Parameter::SuspensionDamping => "suspension.c",
            Parameter::SuspensionLength => "suspension.l0",
            Parameter::Gravity => "gravity",
            Parameter::Omega => "omega",
            Parameter::Radius => "ring.r",
            Parameter::ContactStiffness => "contact.k",
            Parameter::ContactDamping => "contact.c",
            Parameter::RoadProfile => "road.profile",
            Parameter::RoadHeight => "road.height",
            Parameter::RoadLength => "road.length",
            Parameter::RoadStart => "road.start",
            Parameter::ContactMode => "contact.mode",
        }
    }
}

/// A parameter outside its allowed range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    pub parameter: Parameter,
    pub value: f64,
    pub allowed: &'static str,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "parameter {} = {} is not allowed: it must be {}", self.parameter.name(), self.value, self.allowed)
    }
}

impl std::error::Error for ParameterError {}

fn check(parameter: Parameter, value: f64, ok: bool, allowed: &'static str) -> Result<(), ParameterError> {
    if value.is_finite() && ok { Ok(()) } else { Err(ParameterError { parameter, value, allowed }) }
}

impl QuarterCarParameters {
    /// Checks every parameter; the first one out of range is reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        const POSITIVE: &str = "finite and > 0";
        const NON_NEGATIVE: &str = "finite and >= 0";
        const FINITE: &str = "finite";
        check(Parameter::BodyMass, self.body_mass, self.body_mass > 0.0, POSITIVE)?;
        check(Parameter::HubMass, self.hub_mass, self.hub_mass > 0.0, POSITIVE)?;
        check(Parameter::RingMass, self.ring_mass, self.ring_mass >= 0.0, NON_NEGATIVE)?;
        let k = self.suspension_stiffness;
        check(Parameter::SuspensionStiffness, k, k > 0.0, POSITIVE)?;
        let c = self.suspension_damping;
        check(Parameter::SuspensionDamping, c, c >= 0.0, NON_NEGATIVE)?;
        check(Parameter::SuspensionLength, self.suspension_length, true, FINITE)?;
        check(Parameter::Gravity, self.gravity, self.gravity >= 0.0, NON_NEGATIVE)?;
        check(Parameter::Omega, self.omega, true, FINITE)?;
        check(Parameter::Radius, self.radius, self.radius > 0.0, POSITIVE)?;
        check(Parameter::ContactStiffness, self.contact_stiffness, self.contact_stiffness > 0.0, POSITIVE)?;
        check(Parameter::ContactDamping, self.contact_damping, self.contact_damping >= 0.0, NON_NEGATIVE)?;
        check(Parameter::RoadHeight, self.road.height, true, FINITE)?;
        check(Parameter::RoadLength, self.road.length, self.road.length > 0.0, POSITIVE)?;
        check(Parameter::RoadStart, self.road.start, true, FINITE)
    }

    /// Sets the road profile from its integer code (0 flat, 1 step, 2 cleat, 3 sine, 4 plank).
    pub fn set_road_profile_code(&mut self, code: i32) -> Result<(), ParameterError> {
        match ProfileKind::from_code(code) {
            Some(kind) => {
                self.road.kind = kind;
                Ok(())
            }
            None => Err(ParameterError {
                parameter: Parameter::RoadProfile,
                value: code as f64,
                allowed: "0 (flat), 1 (step), 2 (cleat) or 3 (sine)",
            }),
        }
    }

    /// Sets the contact model from its integer code (1 point contact, 2 none: the tire carries
    /// the road).
    pub fn set_contact_mode_code(&mut self, code: i32) -> Result<(), ParameterError> {
        match ContactModel::from_code(code) {
            Some(model) => {
                self.contact = model;
                Ok(())
            }
            None => Err(ParameterError {
                parameter: Parameter::ContactMode,
                value: code as f64,
                allowed: "1 (point contact) or 2 (none: a road-mode tire carries the road)",
            }),
        }
    }

    /// Road speed v = omega r [m/s]: the rate of the road coordinate x.
    pub fn road_speed(&self) -> f64 {
        self.omega * self.radius
    }

    /// The static contact force (m_s + m_h + m_ring) g [N]: the whole quarter car, tire ring
    /// included, rests on the road. This is the start value of the tire's `contact.Fz` for an
    /// equilibrium start.
    pub fn static_contact_force(&self) -> f64 {
        (self.body_mass + self.hub_mass + self.ring_mass) * self.gravity
    }

    /// The static axle force (m_s + m_h) g [N]: what the tire carries to the hub at rest, the
    /// contact force less the ring's own weight.
    pub fn static_axle_force(&self) -> f64 {
        (self.body_mass + self.hub_mass) * self.gravity
    }

    /// The static suspension force on the hub, -m_s g [N] (the spring pushes the hub down).
    pub fn static_suspension_force(&self) -> f64 {
        -self.body_mass * self.gravity
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        let p = QuarterCarParameters::default();
        p.validate().unwrap();
        assert!((p.ring_mass - 6.5325).abs() < 1e-4);
        // The tire's own values, to the bit: not copies that could drift.
        let tire = TireParameters::default();
        assert_eq!((p.ring_mass, p.radius), (tire.ring_mass(), tire.radius));
        assert!((p.static_contact_force() - 3301.38).abs() < 0.01, "{}", p.static_contact_force());
    }

    #[test]
    fn errors_name_the_variable_value_and_range() {
        let p = QuarterCarParameters { hub_mass: 0.0, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert_eq!(e.parameter, Parameter::HubMass);
        assert_eq!(e.to_string(), "parameter hub.m = 0 is not allowed: it must be finite and > 0");
        let p = QuarterCarParameters { contact_damping: f64::NAN, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::ContactDamping);
        let p = QuarterCarParameters { gravity: -9.81, ..Default::default() };
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::Gravity);
        let mut p = QuarterCarParameters::default();
        p.road.length = 0.0;
        assert_eq!(p.validate().unwrap_err().parameter, Parameter::RoadLength);
        let e = p.set_road_profile_code(7).unwrap_err();
        assert_eq!(e.parameter, Parameter::RoadProfile);
        assert_eq!(p.road.kind, ProfileKind::Flat);
        p.set_road_profile_code(2).unwrap();
        assert_eq!(p.road.kind, ProfileKind::Cleat);
        assert_eq!(p.contact, ContactModel::Point);
        let e = p.set_contact_mode_code(0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter contact.mode = 0 is not allowed: it must be 1 (point contact) or 2 (none: a road-mode tire \
             carries the road)"
        );
        assert_eq!(p.contact, ContactModel::Point);
        p.set_contact_mode_code(2).unwrap();
        assert_eq!(p.contact, ContactModel::External);
        for m in ContactModel::ALL {
            assert_eq!(ContactModel::from_code(m.code()), Some(m));
        }
    }
}
