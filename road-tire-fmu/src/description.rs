//! The road-mode tire FMU's description and its one variable table: `modelDescription.xml`, the
//! README's variable table and the get/set dispatch come from [`variables`]; the value
//! reference of a variable is its index. The ring's parameters are the rows of their specs in
//! `ref_ring::PARAMETERS`, as in `ref_tire`.

use fmu_kit::{Causality, DefaultExperiment, Kind, ModelInfo, TableBuilder, Unit, Variable};
use ref_ring::{Parameter, TireParameters};
use road_tire::ContactParameters;

/// Number of points of the radial profile `ring.w[k]`.
pub const PROFILE_POINTS: usize = 72;

/// Value of the `propagator` parameter for the perturbation solution (Eq. 32).
pub const PROPAGATOR_PERTURBATION: i32 = 1;
/// Value of the `propagator` parameter for the exact damped solution (the default here).
pub const PROPAGATOR_EXACT: i32 = 2;

/// Gravity's start value [m/s^2]: a tire on a road carries its ring's weight.
pub const GRAVITY_START: f64 = 9.81;

/// What a variable is bound to in the model; the FMU dispatches on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    /// A ring parameter: its row comes from its spec.
    Ring(Parameter),
    Propagator,
    Gravity,
    InitEquilibrium,
    TreadStiffness,
    TreadDamping,
    TreadEdgeRadius,
    ContactPoints,
    ContactArc,
    ContactSubstep,
    RoadFile,
    RoadV,
    HubX,
    HubZ,
    HubVx,
    HubVz,
    HubAx,
    HubAz,
    Omega,
    InitLoad,
    AxleFx,
    AxleFz,
    AxleMy,
    ContactFx,
    ContactFz,
    ContactX,
    ContactLength,
    ContactPenetration,
    RoadZ,
    /// The critical speed of Eq. 39.
    OmegaCritical,
    InitHubZ,
    /// ring.w[k + 1], at 2 pi k / 72 from the downward vertical.
    RingW(usize),
    // The tread in shear (docs/road.md, "Tread shear").
    TreadShear,
    TreadShearStiffness,
    TreadShearDamping,
    TreadMu,
    TreadMuSlide,
    ContactSliding,
    SlipKappa,
    WheelRe,
    // The wheel's spin (docs/road.md, "The wheel").
    WheelSpin,
    WheelInertia,
    WheelTorque,
    WheelBrake,
    WheelOmega,
    WheelAngle,
}

/// Value of `wheel.spin` for a spin prescribed by `omega` (the default).
pub const SPIN_PRESCRIBED: i32 = 1;
/// Value of `wheel.spin` for a free spin, a state.
pub const SPIN_FREE: i32 = 2;

/// A variable of the table.
pub type RoadVariable = Variable<Binding>;

/// The units of the table.
pub const UNITS: &[Unit] = &[
    Unit { name: "1", kg: 0, m: 0, s: 0, rad: 0 },
    Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 },
    Unit { name: "m2", kg: 0, m: 2, s: 0, rad: 0 },
    Unit { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0 },
    Unit { name: "kg/m3", kg: 1, m: -3, s: 0, rad: 0 },
    Unit { name: "N.m2", kg: 1, m: 3, s: -2, rad: 0 },
    Unit { name: "Pa", kg: 1, m: -1, s: -2, rad: 0 },
    Unit { name: "N/m2", kg: 1, m: -1, s: -2, rad: 0 },
    Unit { name: "N.s/m2", kg: 1, m: -1, s: -1, rad: 0 },
    Unit { name: "rad", kg: 0, m: 0, s: 0, rad: 1 },
    Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1 },
    Unit { name: "s", kg: 0, m: 0, s: 1, rad: 0 },
    Unit { name: "N", kg: 1, m: 1, s: -2, rad: 0 },
    Unit { name: "N.m", kg: 1, m: 2, s: -2, rad: 0 },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0 },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0 },
];

/// Log categories of the FMU: name and description.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logEvents", "Lifecycle: instantiation, road file, initialization, reset"),
    ("logStatusWarning", "Warnings, such as a hub driven far into the road or a supercritical speed"),
    ("logStatusError", "Errors: refused calls, bad input, bad road files, corrupted states"),
];

/// The road-mode tire FMU's description, besides its variable table.
pub const INFO: ModelInfo<'static> = ModelInfo {
    model_name: "RefTireRoad",
    model_identifier: "ref_tire_road",
    package: "road-tire-fmu",
    description: "The REF tire of Wei, Nasdala and Rothert (2009) on a road: wheel-centre motion and a road \
                  file in, the hub wrench out, with a flexible-ring contact patch",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    generation_tool: "ref-tire fmu-build",
    table_source: "road-tire-fmu/src/description.rs",
    units: UNITS,
    log_categories: LOG_CATEGORIES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-3 },
    can_interpolate_inputs: true,
    state_magic: *b"REFTROAD",
};

/// The variable table, in value-reference order.
pub fn variables() -> Vec<RoadVariable> {
    use Binding as B;
    use Causality::*;
    let (d, c) = (TireParameters::default(), ContactParameters::default());
    let real = |unit, start| Kind::Real { unit, start };
    let mut t = TableBuilder::new();
    // The ring's parameters; its contact angle is that of ref_tire's single load, not used here.
    for spec in ref_ring::PARAMETERS.iter().filter(|s| s.public && s.parameter != ref_ring::Parameter::ContactAngle) {
        let kind = match spec.integer_range() {
            Some((min, max)) => {
                Kind::Integer { start: spec.get(&d).unwrap_or(0.0) as i32, min: min as i32, max: max as i32 }
            }
            None => real(spec.unit, Some(spec.get(&d).unwrap_or(0.0))),
        };
        t.push(spec.name, Parameter, kind, B::Ring(spec.parameter), spec.description);
    }
    let propagator = Kind::Integer { start: PROPAGATOR_EXACT, min: 1, max: 2 };
    let text = "1 = perturbation solution of Eq. 32, 2 = exact damped solution (default: its statics are exact)";
    t.push("propagator", Parameter, propagator, B::Propagator, text);
    let text = "Gravitational acceleration acting on the ring, downward (-z ISO)";
    t.push("gravity", Parameter, real("m/s2", Some(GRAVITY_START)), B::Gravity, text);
    let text = "Start with the ring settled on the road under the start hub position (needs damping)";
    t.push("init.equilibrium", Parameter, Kind::Boolean { start: true }, B::InitEquilibrium, text);
    let text = "Radial tread stiffness per metre of circumference";
    t.push("tread.k", Parameter, real("N/m2", Some(c.tread_stiffness)), B::TreadStiffness, text);
    let text = "Radial tread damping per metre of circumference";
    t.push("tread.c", Parameter, real("N.s/m2", Some(c.tread_damping)), B::TreadDamping, text);
    let text = "Radius with which the tread meets the road's sharp edges: the top corner of each vertical face \
                taken as a quarter circle of this radius (at most the face's height); 0 = sharp";
    t.push("tread.edge_radius", Parameter, real("m", Some(c.edge_radius)), B::TreadEdgeRadius, text);
    let points = Kind::Integer { start: c.points as i32, min: 2, max: road_tire::params::MAX_POINTS as i32 };
    let text = "Contact points, evenly spaced over the lower arc from -contact.arc to +contact.arc";
    t.push("contact.points", Parameter, points, B::ContactPoints, text);
    let text = "Half-angle of the discretized lower arc, from the downward vertical";
    t.push("contact.arc", Parameter, real("rad", Some(c.arc)), B::ContactArc, text);
    let text = "Internal substep: each communication step is split into substeps of at most this";
    t.push("contact.h", Parameter, real("s", Some(c.substep)), B::ContactSubstep, text);
    let text = "Road file: TeimOrbit .rdf, CSV x,z [m] or OpenCRG .crg (hub.x is its u); relative to resources/, \
                then the working directory; empty = flat road";
    t.push("road.file", Parameter, Kind::String { start: "" }, B::RoadFile, text);
    let text = "Lateral position of the wheel's track on an OpenCRG road, positive left (a 2-D road is the same at \
                every v)";
    t.push("road.v", Parameter, real("m", Some(0.0)), B::RoadV, text);
    let inputs = [
        ("hub.x", "m", B::HubX, "Road coordinate of the wheel centre"),
        ("hub.z", "m", B::HubZ, "Height of the wheel centre above the road datum (z up, ISO 8855)"),
        ("hub.vx", "m/s", B::HubVx, "Wheel-centre velocity along the road"),
        ("hub.vz", "m/s", B::HubVz, "Wheel-centre velocity, z up"),
        ("hub.ax", "m/s2", B::HubAx, "Wheel-centre acceleration along the road"),
        ("hub.az", "m/s2", B::HubAz, "Wheel-centre acceleration, z up, without gravity"),
        (
            "omega",
            "rad/s",
            B::Omega,
            "Wheel spin, positive = rolling forward; with wheel.spin = 2 only the start of the free spin (not used after)",
        ),
    ];
    let start = |b: Binding| match b {
        B::HubZ => d.radius,
        _ => 0.0,
    };
    for (name, unit, binding, text) in inputs {
        t.push(name, Input, real(unit, Some(start(binding))), binding, text);
    }
    let output = |unit| real(unit, None);
    let outputs = [
        ("axle.Fx", "N", B::AxleFx, "Force of the tire on the hub, x forward (ISO 8855)"),
        ("axle.Fz", "N", B::AxleFz, "Force of the tire on the hub, z up (ISO 8855)"),
        ("axle.My", "N.m", B::AxleMy, "Moment of the tire on the hub about y (ISO 8855)"),
        ("contact.Fx", "N", B::ContactFx, "Resultant road force on the tire, x forward"),
        ("contact.Fz", "N", B::ContactFz, "Resultant road force on the tire, z up"),
        ("contact.x", "m", B::ContactX, "Centre of pressure, x relative to the wheel centre"),
        ("contact.length", "m", B::ContactLength, "Loaded length of the contact patch"),
        ("contact.penetration", "m", B::ContactPenetration, "Largest penetration of the tread into the road"),
        ("road.z", "m", B::RoadZ, "Road height below the wheel centre"),
    ];
    for (name, unit, binding, text) in outputs {
        t.push(name, Output, output(unit), binding, text);
    }
    for k in 0..PROFILE_POINTS {
        let text = format!("Radial ring displacement at {} deg from the downward vertical", k * 360 / PROFILE_POINTS);
        t.push(format!("ring.w[{}]", k + 1), Output, output("m"), B::RingW(k), text);
    }
    // The tread in shear, after the rest so that the value references above stay.
    let shear = c.shear;
    let text = "Tread shear with Coulomb friction (docs/road.md, \"Tread shear\"): false = the frictionless tread \
                (the default, which keeps existing models as they were); true, the recommended setting, transmits \
                braking, driving and rolling-resistance forces with the spin prescribed by omega";
    t.push("tread.shear", Parameter, Kind::Boolean { start: shear.enabled }, B::TreadShear, text);
    let text = "Tread shear stiffness per metre of circumference per metre of shear deflection; the default gives \
                a slip stiffness C_Fkappa of about 21 Fz at 4 kN (MF sets of passenger tires: 20-22)";
    t.push("tread.kx", Parameter, real("N/m2", Some(shear.stiffness)), B::TreadShearStiffness, text);
    let text = "Tread shear damping per metre of circumference";
    t.push("tread.cx", Parameter, real("N.s/m2", Some(shear.damping)), B::TreadShearDamping, text);
    let text = "Adhesion (static) friction coefficient of the tread on the road (1 = dry asphalt); 0 = frictionless";
    t.push("tread.mu", Parameter, real("1", Some(shear.mu)), B::TreadMu, text);
    let text = "Sliding (kinetic) friction coefficient, at most tread.mu";
    t.push("tread.mu_slide", Parameter, real("1", Some(shear.mu_slide)), B::TreadMuSlide, text);
    let shear_outputs = [
        ("contact.sliding", "1", B::ContactSliding, "Share of the loaded length that slides (0 without shear)"),
        (
            "slip.kappa",
            "1",
            B::SlipKappa,
            "Longitudinal slip (omega wheel.re - hub.vx) / |hub.vx| at the end of the last step (ISO 8855: negative \
             braking); 0 below 0.1 m/s",
        ),
        (
            "wheel.re",
            "m",
            B::WheelRe,
            "Rolling radius: hub.vx / omega at which the tread rolls without slip (the ring's radius)",
        ),
    ];
    for (name, unit, binding, text) in shear_outputs {
        t.push(name, Output, output(unit), binding, text);
    }
    // The wheel's spin, after the shear.
    let spin = Kind::Integer { start: SPIN_PRESCRIBED, min: SPIN_PRESCRIBED, max: SPIN_FREE };
    let text = "1 = spin prescribed by omega (the default, which keeps existing models as they were); 2 = free: the \
                rim's spin is a state driven by wheel.torque and held back by wheel.brake and the tread (needs \
                tread.shear), started at omega, which is not used after the start (recommended with tread.shear)";
    t.push("wheel.spin", Parameter, spin, B::WheelSpin, text);
    let text = "Free spin: rim, hub and brake disc about the axle, without the ring (which the model carries)";
    t.push("wheel.inertia", Parameter, real("kg.m2", Some(c.wheel.inertia)), B::WheelInertia, text);
    let wheel_inputs = [
        ("wheel.torque", B::WheelTorque, "Free spin: drive torque on the rim about +y (positive drives forward)"),
        (
            "wheel.brake",
            B::WheelBrake,
            "Free spin: the brake's friction torque capacity (>= 0): it opposes the spin and holds the rim at rest up \
             to this torque",
        ),
    ];
    for (name, binding, text) in wheel_inputs {
        t.push(name, Input, real("N.m", Some(0.0)), binding, text);
    }
    let wheel_outputs = [
        ("wheel.omega", "rad/s", B::WheelOmega, "The rim's spin at the end of the last step (omega when prescribed)"),
        ("wheel.angle", "rad", B::WheelAngle, "Free spin: the rim's angle from the start, positive rolling forward"),
    ];
    for (name, unit, binding, text) in wheel_outputs {
        t.push(name, Output, output(unit), binding, text);
    }
    let text = "Critical speed of Eq. 39; above it the damped response grows (the FMU warns once)";
    t.push("omega_critical", CalculatedParameter, output("rad/s"), B::OmegaCritical, text);
    // The start under a load (last, so that the other value references stay as they were).
    let text = "With init.equilibrium: the axle.Fz to stand under at the start (from the vehicle's static axle force); \
                the start hub height is then the one at which the settled tire carries it, not hub.z. 0 = start at hub.z. \
                Used only in Initialization Mode";
    t.push("init.Fz", Input, real("N", Some(0.0)), B::InitLoad, text);
    let text = "The start's hub height: where the settled tire carries init.Fz, or hub.z as set at initialization \
                when init.Fz = 0 (to the vehicle's hub height of its start)";
    t.push("init.hub.z", Output, output("m"), B::InitHubZ, text);
    t.build()
}
