//! Parameters of the half car, with their validation and the static loads.

use ref_ring::TireParameters;
use std::fmt;

/// A value for each axle: front and rear.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PerAxle {
    pub front: f64,
    pub rear: f64,
}

impl PerAxle {
    pub const fn new(front: f64, rear: f64) -> Self {
        Self { front, rear }
    }
}

/// Parameters of the half car: one side of the car in the pitch plane (half the body's mass and
/// pitch inertia, one wheel per axle), so that each axle carries one tire FMU and one wheel load.
///
/// Heights are measured upward (ISO 8855 z) from the road datum. The body coordinate z_b is the
/// height of its centre of gravity (CG). The tires are NOT in here: each tire FMU carries its ring
/// mass and compliance and acts on its hub through `axle.Fz`. `ring_mass` and `radius` are copies
/// of the tire's, used only for the static loads, the equilibrium's hub heights and the natural
/// frequencies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfCarParameters {
    /// Body (sprung) mass m_b [kg] of one side.
    pub body_mass: f64,
    /// Pitch moment of inertia I_y [kg m^2] of the same body about the lateral axis through its CG.
    pub pitch_inertia: f64,
    /// Distance a [m] from the CG forward to the front axle (> 0).
    pub cg_to_front_axle: f64,
    /// Distance b [m] from the CG back to the rear axle (> 0). Wheelbase L = a + b.
    pub cg_to_rear_axle: f64,
    /// Suspension stiffness k_f, k_r [N/m] at the wheel (wheel rate).
    pub suspension_stiffness: PerAxle,
    /// Suspension damping c_f, c_r [N s/m] at the wheel.
    pub suspension_damping: PerAxle,
    /// Free length l0_f, l0_r [m] of the suspension: z_b -/+ (a, b) theta - z_hub with the spring
    /// unloaded (the body point above the axle, at CG height, to the hub centre).
    pub suspension_length: PerAxle,
    /// Hub (unsprung) masses m_uf, m_ur [kg], EXCLUDING the tire's ring (in the tire FMU).
    pub hub_mass: PerAxle,
    /// The tire's ring mass [kg], the same for both axles: only for the static contact loads and
    /// the natural frequencies. Must equal the tire's.
    pub ring_mass: f64,
    /// Tire radius r [m], hub centre to the undeformed contact point: only for the equilibrium's
    /// hub heights. Must equal the tire's `ring.r`.
    pub radius: f64,
    /// Gravitational acceleration g [m/s^2], acting in -z.
    pub gravity: f64,
    /// Forward speed v [m/s] (ISO 8855 x): the rate of the CG's road coordinate.
    pub speed: f64,
    /// Seat point x_s [m] from the CG, positive forward.
    pub seat_x: f64,
}

impl Default for HalfCarParameters {
    /// One side of a mid-size passenger car (sources in docs/half-car.md):
    ///
    /// - m_b = 600 kg: half of a 1200 kg body, the quarter car's 300 kg per corner.
    /// - a = 1.2 m, b = 1.5 m: wheelbase 2.7 m, 56 % of the body's weight on the front axle.
    /// - I_y = 1000 kg m^2: radius of gyration 1.29 m, dynamic index k^2/(a b) = 0.93.
    /// - k_f = 20 kN/m, k_r = 22 kN/m: ride frequencies 1.18 Hz front and 1.37 Hz rear on a
    ///   200 kN/m tire, rear above front (Olley); spring centre 0.21 m (7.7 % of the wheelbase)
    ///   behind the CG.
    /// - c_f = 1500, c_r = 1400 N s/m: 0.29 of critical at each end.
    /// - l0_f = 0.45 m, l0_r = 0.40 m: the static body-to-hub heights 0.287 m and 0.281 m.
    /// - m_uf = 40 kg, m_ur = 35 kg unsprung in all, less the tire's ring (`TireParameters::ring_mass`,
    ///   6.53 kg, carried by the tire FMU).
    /// - r = 0.285 m: the tire's `ring.r`. v = 20 m/s (72 km/h). g = 9.81 m/s^2.
    /// - x_s = -0.15 m: the front seats near mid-wheelbase, 1.35 m behind the front axle (an
    ///   estimate: take it from the car's package drawing).
    fn default() -> Self {
        let tire = TireParameters::default();
        Self {
            body_mass: 600.0,
            pitch_inertia: 1000.0,
            cg_to_front_axle: 1.2,
            cg_to_rear_axle: 1.5,
            suspension_stiffness: PerAxle::new(2.0e4, 2.2e4),
            suspension_damping: PerAxle::new(1500.0, 1400.0),
            suspension_length: PerAxle::new(0.45, 0.40),
            hub_mass: PerAxle::new(40.0 - tire.ring_mass(), 35.0 - tire.ring_mass()),
            ring_mass: tire.ring_mass(),
            radius: tire.radius,
            gravity: 9.81,
            speed: 20.0,
            seat_x: -0.15,
        }
    }
}

/// Which parameter a [`ParameterError`] is about; `name()` is its variable name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Parameter {
    BodyMass,
    PitchInertia,
    CgToFrontAxle,
    CgToRearAxle,
    FrontSuspensionStiffness,
    RearSuspensionStiffness,
    FrontSuspensionDamping,
    RearSuspensionDamping,
    FrontSuspensionLength,
    RearSuspensionLength,
    FrontHubMass,
    RearHubMass,
    RingMass,
    Radius,
    Gravity,
    Speed,
    SeatX,
}

impl Parameter {
    /// The variable name (docs/half-car.md).
    pub fn name(self) -> &'static str {
        match self {
            Parameter::BodyMass => "body.m",
            Parameter::PitchInertia => "body.Iy",
            Parameter::CgToFrontAxle => "body.a",
            Parameter::CgToRearAxle => "body.b",
            Parameter::FrontSuspensionStiffness => "front.suspension.k",
            Parameter::RearSuspensionStiffness => "rear.suspension.k",
            Parameter::FrontSuspensionDamping => "front.suspension.c",
            Parameter::RearSuspensionDamping => "rear.suspension.c",
            Parameter::FrontSuspensionLength => "front.suspension.l0",
            Parameter::RearSuspensionLength => "rear.suspension.l0",
            Parameter::FrontHubMass => "front.hub.m",
            Parameter::RearHubMass => "rear.hub.m",
            Parameter::RingMass => "ring.m",
            Parameter::Radius => "ring.r",
            Parameter::Gravity => "gravity",
            Parameter::Speed => "speed",
            Parameter::SeatX => "seat.x",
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

impl HalfCarParameters {
    /// Checks every parameter; the first one out of range is reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        use Parameter as P;
        const POSITIVE: &str = "finite and > 0";
        const NON_NEGATIVE: &str = "finite and >= 0";
        const FINITE: &str = "finite";
        let (k, c, l0, m) = (self.suspension_stiffness, self.suspension_damping, self.suspension_length, self.hub_mass);
        check(P::BodyMass, self.body_mass, self.body_mass > 0.0, POSITIVE)?;
        check(P::PitchInertia, self.pitch_inertia, self.pitch_inertia > 0.0, POSITIVE)?;
        check(P::CgToFrontAxle, self.cg_to_front_axle, self.cg_to_front_axle > 0.0, POSITIVE)?;
        check(P::CgToRearAxle, self.cg_to_rear_axle, self.cg_to_rear_axle > 0.0, POSITIVE)?;
        check(P::FrontSuspensionStiffness, k.front, k.front > 0.0, POSITIVE)?;
        check(P::RearSuspensionStiffness, k.rear, k.rear > 0.0, POSITIVE)?;
        check(P::FrontSuspensionDamping, c.front, c.front >= 0.0, NON_NEGATIVE)?;
        check(P::RearSuspensionDamping, c.rear, c.rear >= 0.0, NON_NEGATIVE)?;
        check(P::FrontSuspensionLength, l0.front, true, FINITE)?;
        check(P::RearSuspensionLength, l0.rear, true, FINITE)?;
        check(P::FrontHubMass, m.front, m.front > 0.0, POSITIVE)?;
        check(P::RearHubMass, m.rear, m.rear > 0.0, POSITIVE)?;
        check(P::RingMass, self.ring_mass, self.ring_mass >= 0.0, NON_NEGATIVE)?;
        check(P::Radius, self.radius, self.radius > 0.0, POSITIVE)?;
        check(P::Gravity, self.gravity, self.gravity >= 0.0, NON_NEGATIVE)?;
        check(P::Speed, self.speed, true, FINITE)?;
        check(P::SeatX, self.seat_x, true, FINITE)
    }

    /// Wheelbase L = a + b [m].
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }

    /// The body's weight on each suspension, m_b g (b/L, a/L) [N]: the moment balance about the CG.
    pub fn static_body_loads(&self) -> PerAxle {
        let w = self.body_mass * self.gravity / self.wheelbase();
        PerAxle::new(w * self.cg_to_rear_axle, w * self.cg_to_front_axle)
    }

    /// The static suspension forces on the hubs, z up [N]: minus the body loads (the springs push
    /// the hubs down).
    pub fn static_suspension_forces(&self) -> PerAxle {
        let w = self.static_body_loads();
        PerAxle::new(-w.front, -w.rear)
    }

    /// The static axle forces [N]: body load plus hub weight, m_b g b/L + m_uf g at the front. What
    /// each tire gives its hub (`axle.Fz`) at rest, and the held inputs of the equilibrium.
    pub fn static_axle_forces(&self) -> PerAxle {
        let w = self.static_body_loads();
        let g = self.gravity;
        PerAxle::new(w.front + self.hub_mass.front * g, w.rear + self.hub_mass.rear * g)
    }

    /// The static wheel loads on the road [N]: the axle forces plus each tire ring's weight.
    pub fn static_contact_forces(&self) -> PerAxle {
        let f = self.static_axle_forces();
        let ring = self.ring_mass * self.gravity;
        PerAxle::new(f.front + ring, f.rear + ring)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_the_loads_add_up() {
        let p = HalfCarParameters::default();
        p.validate().unwrap();
        // The ring mass is the tire's, not a copy: 40 kg unsprung in all at the front.
        let tire = TireParameters::default();
        assert_eq!((p.ring_mass, p.radius), (tire.ring_mass(), tire.radius));
        assert!((p.hub_mass.front + p.ring_mass - 40.0).abs() < 1e-12);
        // The loads carry the whole half car; rounding of sums of ~3e3 N: 1e-11 N.
        let total = (p.body_mass + p.hub_mass.front + p.hub_mass.rear + 2.0 * p.ring_mass) * p.gravity;
        let c = p.static_contact_forces();
        assert!((c.front + c.rear - total).abs() < 1e-11, "{c:?}");
        // Moment balance about the CG.
        let w = p.static_body_loads();
        assert!((w.front * p.cg_to_front_axle - w.rear * p.cg_to_rear_axle).abs() < 1e-11);
        assert!((w.front - 600.0 * 9.81 * 1.5 / 2.7).abs() < 1e-11);
    }

    #[test]
    fn errors_name_the_variable_value_and_range() {
        let p = HalfCarParameters { pitch_inertia: 0.0, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert_eq!(e.parameter, Parameter::PitchInertia);
        assert_eq!(e.to_string(), "parameter body.Iy = 0 is not allowed: it must be finite and > 0");
        let cases: [(HalfCarParameters, Parameter); 8] = [
            (HalfCarParameters { cg_to_rear_axle: -0.1, ..Default::default() }, Parameter::CgToRearAxle),
            (
                HalfCarParameters { suspension_stiffness: PerAxle::new(2e4, f64::NAN), ..Default::default() },
                Parameter::RearSuspensionStiffness,
            ),
            (
                HalfCarParameters { suspension_damping: PerAxle::new(-1.0, 1e3), ..Default::default() },
                Parameter::FrontSuspensionDamping,
            ),
            (
                HalfCarParameters { suspension_length: PerAxle::new(0.4, f64::INFINITY), ..Default::default() },
                Parameter::RearSuspensionLength,
            ),
            (HalfCarParameters { hub_mass: PerAxle::new(0.0, 30.0), ..Default::default() }, Parameter::FrontHubMass),
            (HalfCarParameters { gravity: -9.81, ..Default::default() }, Parameter::Gravity),
            (HalfCarParameters { speed: f64::NAN, ..Default::default() }, Parameter::Speed),
            (HalfCarParameters { radius: 0.0, ..Default::default() }, Parameter::Radius),
        ];
        for (p, parameter) in cases {
            let e = p.validate().unwrap_err();
            assert_eq!(e.parameter, parameter, "{e}");
            assert!(e.to_string().starts_with(&format!("parameter {} = ", parameter.name())), "{e}");
        }
        let e = HalfCarParameters { speed: f64::NAN, ..Default::default() }.validate().unwrap_err();
        assert_eq!(e.to_string(), "parameter speed = NaN is not allowed: it must be finite");
    }
}
