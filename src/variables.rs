//! The one variable table of the FMU. `modelDescription.xml`, the README's variable table and the
//! get/set dispatch of the FMI layer are all generated from [`variables`]. The value reference of
//! a variable is its index in the table.

/// Number of points of the radial profile `ring.w[k]`.
pub const PROFILE_POINTS: usize = 72;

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
}

/// What a variable is bound to in the model. The FMI layer dispatches on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    Radius,
    Width,
    Thickness,
    Area,
    Density,
    BendingStiffness,
    Pressure,
    RadialStiffness,
    TangentialStiffness,
    DampingRatio,
    Modes,
    Propagator,
    ContactAngle,
    InitEquilibrium,
    Omega,
    ContactFz,
    ContactFx,
    HubAx,
    HubAz,
    AxleFx,
    AxleFz,
    AxleMy,
    ContactW,
    ContactV,
    ContactDw,
    /// ring.w[k + 1], at contact.phi + 2 pi k / 72.
    RingW(usize),
    OmegaCritical,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    pub description: String,
    pub binding: Binding,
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

pub const UNITS: &[Unit] = &[
    Unit { name: "1", kg: 0, m: 0, s: 0, rad: 0 },
    Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 },
    Unit { name: "m2", kg: 0, m: 2, s: 0, rad: 0 },
    Unit { name: "kg/m3", kg: 1, m: -3, s: 0, rad: 0 },
    Unit { name: "N.m2", kg: 1, m: 3, s: -2, rad: 0 },
    Unit { name: "Pa", kg: 1, m: -1, s: -2, rad: 0 },
    Unit { name: "N/m2", kg: 1, m: -1, s: -2, rad: 0 },
    Unit { name: "rad", kg: 0, m: 0, s: 0, rad: 1 },
    Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1 },
    Unit { name: "N", kg: 1, m: 1, s: -2, rad: 0 },
    Unit { name: "N.m", kg: 1, m: 2, s: -2, rad: 0 },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0 },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0 },
];

/// Log categories of the FMU: name and description.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Lifecycle: instantiation, initialization, reset, termination"),
    ("logStatusWarning", "Warnings, such as omega above the critical speed"),
    ("logStatusError", "Errors: refused calls, bad input, corrupted states"),
];

/// Value of the `propagator` parameter for the perturbation solution (the default).
pub const PROPAGATOR_PERTURBATION: i32 = 1;
/// Value of the `propagator` parameter for the exact solution.
pub const PROPAGATOR_EXACT: i32 = 2;

fn real(
    name: &str,
    causality: Causality,
    unit: &'static str,
    start: Option<f64>,
    binding: Binding,
    description: &str,
) -> (String, Causality, Kind, Binding, String) {
    (name.to_owned(), causality, Kind::Real { unit, start }, binding, description.to_owned())
}

/// The variable table, in value-reference order.
pub fn variables() -> Vec<Variable> {
    variables_with_parameters(&crate::physics::TireParameters::default())
}

/// The variable table with the tire parameters' start values taken from `d` (a parameter file's
/// FMU); everything else is as in [`variables`].
pub fn variables_with_parameters(d: &crate::physics::TireParameters) -> Vec<Variable> {
    use Binding as B;
    use Causality::*;
    let paper = crate::physics::Inputs::paper_case();
    let zeta = match d.damping {
        crate::physics::Damping::ModalRatio(z) => z,
        crate::physics::Damping::Distributed { .. } => 0.0,
    };
    let mut out: Vec<Variable> = Vec::new();
    let mut push = |(name, causality, kind, binding, description): (String, Causality, Kind, Binding, String)| {
        let variability = match causality {
            Parameter | CalculatedParameter => Variability::Fixed,
            Input | Output => Variability::Continuous,
        };
        let value_reference = out.len() as u32;
        out.push(Variable { name, value_reference, causality, variability, kind, description, binding });
    };
    for row in [
        real("ring.r", Parameter, "m", Some(d.radius), B::Radius, "Mean ring radius r"),
        real("ring.b", Parameter, "m", Some(d.width), B::Width, "Ring (belt) width b"),
        real(
            "ring.h",
            Parameter,
            "m",
            Some(d.thickness),
            B::Thickness,
            "Ring thickness h (not used by the inextensible ring)",
        ),
        real("ring.A", Parameter, "m2", Some(d.area), B::Area, "Ring cross-section area A"),
        real("ring.rho", Parameter, "kg/m3", Some(d.density), B::Density, "Ring density rho"),
        real("ring.EI", Parameter, "N.m2", Some(d.bending_stiffness), B::BendingStiffness, "Ring bending stiffness EI"),
        real("p0", Parameter, "Pa", Some(d.pressure), B::Pressure, "Inflation pressure p0"),
        real(
            "sidewall.kw",
            Parameter,
            "N/m2",
            Some(d.radial_stiffness),
            B::RadialStiffness,
            "Radial sidewall stiffness k_w",
        ),
        real(
            "sidewall.kv",
            Parameter,
            "N/m2",
            Some(d.tangential_stiffness),
            B::TangentialStiffness,
            "Tangential sidewall stiffness k_v",
        ),
        real(
            "damping.zeta",
            Parameter,
            "1",
            Some(zeta),
            B::DampingRatio,
            "Modal damping ratio of every mode, in [0, 1)",
        ),
    ] {
        push(row);
    }
    push((
        "modes".into(),
        Parameter,
        Kind::Integer { start: d.modes as i32, min: 1, max: crate::physics::MAX_MODES as i32 },
        B::Modes,
        "Number of flexible modes N (n = 1..N, plus the torsional mode n = 0)".into(),
    ));
    push((
        "propagator".into(),
        Parameter,
        Kind::Integer { start: PROPAGATOR_PERTURBATION, min: 1, max: 2 },
        B::Propagator,
        "1 = perturbation solution of Eq. 32 (default), 2 = exact damped solution".into(),
    ));
    push(real(
        "contact.phi",
        Parameter,
        "rad",
        Some(d.contact_angle),
        B::ContactAngle,
        "Fixed-frame angle of the contact point from the downward vertical, positive toward the front",
    ));
    push((
        "init.equilibrium".into(),
        Parameter,
        Kind::Boolean { start: false },
        B::InitEquilibrium,
        "Start in the steady state under the start inputs instead of at rest".into(),
    ));
    push(real("omega", Input, "rad/s", Some(paper.omega), B::Omega, "Wheel spin, positive = rolling forward"));
    push(real(
        "contact.Fz",
        Input,
        "N",
        Some(paper.contact_fz),
        B::ContactFz,
        "Radial contact force at contact.phi, positive when the road pushes the tread toward the hub",
    ));
    push(real(
        "contact.Fx",
        Input,
        "N",
        Some(paper.contact_fx),
        B::ContactFx,
        "Tangential contact force at contact.phi along the ring's tangent, positive forward (+x at contact.phi = 0)",
    ));
    push(real("hub.ax", Input, "m/s2", Some(paper.hub_ax), B::HubAx, "Hub acceleration, x forward (ISO 8855)"));
    push(real("hub.az", Input, "m/s2", Some(paper.hub_az), B::HubAz, "Hub acceleration, z up (ISO 8855)"));
    push(real("axle.Fx", Output, "N", None, B::AxleFx, "Force of the tire on the hub, x forward (ISO 8855)"));
    push(real("axle.Fz", Output, "N", None, B::AxleFz, "Force of the tire on the hub, z up (ISO 8855)"));
    push(real("axle.My", Output, "N.m", None, B::AxleMy, "Moment of the tire on the hub about y (ISO 8855)"));
    push(real(
        "contact.w",
        Output,
        "m",
        None,
        B::ContactW,
        "Radial ring displacement at the contact point, positive outward (negative under load)",
    ));
    push(real(
        "contact.v",
        Output,
        "m",
        None,
        B::ContactV,
        "Tangential ring displacement at the contact point, positive in the direction of contact.Fx",
    ));
    push(real("contact.dw", Output, "m/s", None, B::ContactDw, "Rate of contact.w"));
    for k in 0..PROFILE_POINTS {
        push(real(
            &format!("ring.w[{}]", k + 1),
            Output,
            "m",
            None,
            B::RingW(k),
            &format!("Radial ring displacement at contact.phi + {} deg", k * 360 / PROFILE_POINTS),
        ));
    }
    push(real(
        "omega_critical",
        CalculatedParameter,
        "rad/s",
        None,
        B::OmegaCritical,
        "Critical speed of Eq. 39; above it the damped response grows",
    ));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_indices_and_names_unique() {
        let vars = variables();
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            assert!(vars[..i].iter().all(|o| o.name != v.name), "{} twice", v.name);
            if let Kind::Real { unit, .. } = v.kind {
                assert!(UNITS.iter().any(|u| u.name == unit), "undeclared unit {unit}");
            }
        }
        assert_eq!(vars.iter().filter(|v| matches!(v.binding, Binding::RingW(_))).count(), PROFILE_POINTS);
    }
}
