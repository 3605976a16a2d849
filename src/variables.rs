//! The one variable table of the FMU. `modelDescription.xml`, the README's variable table and the
//! get/set dispatch of the FMI layer are all generated from [`variables`]. The value reference of
//! a variable is its index in the table. The generic parts (types, builder, writer) are in fmu-kit.

use fmu_kit::TableBuilder;
pub use fmu_kit::{Causality, Kind, Unit, Variability};
use ref_ring::ScalarOutput;

/// Number of points of the radial profile `ring.w[k]`.
pub const PROFILE_POINTS: usize = 72;

/// What a variable is bound to in the model. The FMI layer dispatches on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    /// A tire parameter: its row comes from its spec in [`ref_ring::PARAMETERS`].
    Parameter(ref_ring::Parameter),
    Propagator,
    ContactAngle,
    Gravity,
    InitEquilibrium,
    /// An input of the core, set in its [`ref_ring::StepInputs`].
    Input(ref_ring::Input),
    /// A scalar output of the core, read from [`ref_ring::RingTire::scalar_outputs`].
    Scalar(ScalarOutput),
    /// ring.w[k + 1], at contact.phi + 2 pi k / 72.
    RingW(usize),
    OmegaCritical,
}

/// A variable of the tire's table.
pub type Variable = fmu_kit::Variable<Binding>;

/// The units of the table.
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
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logEvents", "Lifecycle: instantiation, initialization, reset, termination"),
    ("logStatusWarning", "Warnings, such as omega above the critical speed"),
    ("logStatusError", "Errors: refused calls, bad input, corrupted states"),
];

/// Value of the `propagator` parameter for the perturbation solution (the default).
pub const PROPAGATOR_PERTURBATION: i32 = 1;
/// Value of the `propagator` parameter for the exact solution.
pub const PROPAGATOR_EXACT: i32 = 2;

/// The variable table, in value-reference order.
pub fn variables() -> Vec<Variable> {
    variables_with_parameters(&ref_ring::TireParameters::default())
}

/// The variable table with the tire parameters' start values taken from `d` (a parameter file's
/// FMU); everything else is as in [`variables`].
pub fn variables_with_parameters(d: &ref_ring::TireParameters) -> Vec<Variable> {
    use Binding as B;
    use Causality::*;
    let paper = ref_ring::Inputs::paper_case();
    let real = |unit, start| Kind::Real { unit, start };
    let mut t = TableBuilder::new();
    for spec in ref_ring::PARAMETERS.iter().filter(|s| s.public) {
        let kind = match spec.integer_range() {
            Some((min, max)) => {
                let start = spec.get(d).unwrap_or(0.0) as i32;
                Kind::Integer { start, min: min as i32, max: max as i32 }
            }
            // A parameter that does not apply (zeta under distributed damping) starts at 0.
            None => real(spec.unit, Some(spec.get(d).unwrap_or(0.0))),
        };
        t.push(spec.name, Parameter, kind, B::Parameter(spec.parameter), spec.description);
        // The propagator's place in the table since its first version (value references stay).
        if spec.parameter == ref_ring::Parameter::Modes {
            let propagator = Kind::Integer { start: PROPAGATOR_PERTURBATION, min: 1, max: 2 };
            let propagator_text = "1 = perturbation solution of Eq. 32 (default), 2 = exact damped solution";
            t.push("propagator", Parameter, propagator, B::Propagator, propagator_text);
        }
    }
    let gravity_text = "Gravitational acceleration acting on the ring, downward (-z ISO); 0 in the paper's cases";
    t.push("gravity", Parameter, real("m/s2", Some(0.0)), B::Gravity, gravity_text);
    let equilibrium_text = "Start in the steady state under the start inputs instead of at rest";
    t.push("init.equilibrium", Parameter, Kind::Boolean { start: false }, B::InitEquilibrium, equilibrium_text);
    let omega_text = "Wheel spin, positive = rolling forward";
    t.push("omega", Input, real("rad/s", Some(paper.omega)), B::Input(ref_ring::Input::Omega), omega_text);
    let fz_text = "Radial contact force at contact.phi, positive when the road pushes the tread toward the hub";
    t.push("contact.Fz", Input, real("N", Some(paper.contact_fz)), B::Input(ref_ring::Input::ContactFz), fz_text);
    let fx_text = "Tangential contact force at contact.phi along the ring's tangent, positive forward \
                   (+x at contact.phi = 0)";
    t.push("contact.Fx", Input, real("N", Some(paper.contact_fx)), B::Input(ref_ring::Input::ContactFx), fx_text);
    let ax_text = "Hub acceleration, x forward (ISO 8855)";
    t.push("hub.ax", Input, real("m/s2", Some(paper.hub_ax)), B::Input(ref_ring::Input::HubAx), ax_text);
    t.push(
        "hub.az",
        Input,
        real("m/s2", Some(paper.hub_az)),
        B::Input(ref_ring::Input::HubAz),
        "Hub acceleration, z up (ISO 8855)",
    );
    // Outputs are functions of the state alone (inputs act through the next step): no dependencies.
    let output = |unit| real(unit, None);
    t.push(
        "axle.Fx",
        Output,
        output("N"),
        B::Scalar(ScalarOutput::AxleFx),
        "Force of the tire on the hub, x forward (ISO 8855)",
    );
    t.push(
        "axle.Fz",
        Output,
        output("N"),
        B::Scalar(ScalarOutput::AxleFz),
        "Force of the tire on the hub, z up (ISO 8855)",
    );
    t.push(
        "axle.My",
        Output,
        output("N.m"),
        B::Scalar(ScalarOutput::AxleMy),
        "Moment of the tire on the hub about y (ISO 8855)",
    );
    let w_text = "Radial ring displacement at the contact point, positive outward (negative under load)";
    t.push("contact.w", Output, output("m"), B::Scalar(ScalarOutput::ContactW), w_text);
    let v_text = "Tangential ring displacement at the contact point, positive in the direction of contact.Fx";
    t.push("contact.v", Output, output("m"), B::Scalar(ScalarOutput::ContactV), v_text);
    t.push("contact.dw", Output, output("m/s"), B::Scalar(ScalarOutput::ContactDw), "Rate of contact.w");
    for k in 0..PROFILE_POINTS {
        let text = format!("Radial ring displacement at contact.phi + {} deg", k * 360 / PROFILE_POINTS);
        t.push(format!("ring.w[{}]", k + 1), Output, output("m"), B::RingW(k), text);
    }
    let critical_text = "Critical speed of Eq. 39; above it the damped response grows";
    t.push("omega_critical", CalculatedParameter, output("rad/s"), B::OmegaCritical, critical_text);
    t.build()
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

    #[test]
    fn every_public_parameter_spec_is_a_row() {
        let vars = variables();
        let rows: Vec<&Variable> = vars.iter().filter(|v| matches!(v.binding, Binding::Parameter(_))).collect();
        let public: Vec<_> = ref_ring::PARAMETERS.iter().filter(|s| s.public).collect();
        assert_eq!(rows.len(), public.len());
        for (spec, v) in public.iter().zip(&rows) {
            assert_eq!((v.name.as_str(), v.binding), (spec.name, Binding::Parameter(spec.parameter)));
            assert_eq!((v.causality, v.description.as_str()), (Causality::Parameter, spec.description));
            match v.kind {
                Kind::Real { unit, start } => {
                    assert_eq!((unit, start), (spec.unit, spec.get(&ref_ring::TireParameters::default())))
                }
                Kind::Integer { start, min, max } => {
                    let (lo, hi) = spec.integer_range().unwrap();
                    assert_eq!((min as usize, max as usize), (lo, hi), "{}", spec.name);
                    assert_eq!(Some(start as f64), spec.get(&ref_ring::TireParameters::default()));
                }
                _ => panic!("{}: neither Real nor Integer", spec.name),
            }
        }
    }

    #[test]
    fn every_public_parameter_spec_is_set_and_got_through_the_fmu() {
        use crate::fmi::TireModel;
        use fmu_kit::FmuModel;
        use ref_ring::{Range, TireParameters};
        let defaults = TireParameters::default();
        for spec in ref_ring::PARAMETERS.iter().filter(|s| s.public) {
            let var = TireModel::table().iter().find(|v| v.name == spec.name).unwrap();
            let mut model = TireModel::with_parameters(defaults);
            let now = spec.get(&defaults).unwrap();
            match spec.integer_range() {
                Some(_) => {
                    let value = now as i32 + 1;
                    model.set_integer(var, value).unwrap();
                    assert_eq!(model.get_integer(var), Some(value), "{}", spec.name);
                }
                None => {
                    let value = 0.5 * now + 0.25;
                    model.set_real(var, value).unwrap();
                    let mut got = [f64::NAN];
                    model.get_reals(&[var.value_reference], &mut got).unwrap();
                    assert_eq!(got[0], value, "{}", spec.name);
                    // Out of range: refused with the spec's name and range, and not set.
                    let bad = match spec.range {
                        Range::Fraction => 1.0,
                        Range::Finite => f64::INFINITY,
                        _ => -1.0,
                    };
                    let e = model.set_real(var, bad).unwrap_err();
                    let expected = format!(
                        "{} = {bad} is out of range: it must be {}; the value was not set",
                        spec.name, spec.range
                    );
                    assert_eq!(e, expected);
                    model.get_reals(&[var.value_reference], &mut got).unwrap();
                    assert_eq!(got[0], value, "{}", spec.name);
                }
            }
        }
    }
}
