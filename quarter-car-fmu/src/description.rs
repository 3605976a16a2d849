//! The quarter car FMU's description and its one variable table. `modelDescription.xml`, the
//! README's variable table and the get/set dispatch of the FMU are all generated from
//! [`variables`]; the value reference of a variable is its index.
//!
//! fmu-build gets the generated files from the crate's describe binary (`src/bin/describe.rs`);
//! the package fields below are literals that the crate's tests check against Cargo.toml.

use fmu_kit::{Causality, DefaultExperiment, Kind, ModelInfo, TableBuilder, Unit, Variable};

/// What a variable is bound to in the model; the FMU dispatches on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    BodyMass,
    HubMass,
    RingMass,
    Radius,
    SuspensionStiffness,
    SuspensionDamping,
    SuspensionLength,
    Gravity,
    Omega,
    ContactStiffness,
    ContactDamping,
    RoadProfile,
    RoadHeight,
    RoadLength,
    RoadStart,
    InitEquilibrium,
    StaticContactFz,
    StaticAxleFz,
    AxleFz,
    ContactW,
    ContactDw,
    HubZ,
    HubVz,
    HubAz,
    BodyZ,
    BodyVz,
    BodyAz,
    SuspensionForce,
    ContactFz,
    Penetration,
    RoadZ,
    RoadX,
    WheelOmega,
    ContactMode,
    TireStaticDeflection,
    HubX,
    HubVx,
    AxleExtrapolation,
    HubAzMid,
    InitFromTire,
    InitFz,
    InitHubZ,
}

/// The units of the table.
pub const UNITS: &[Unit] = &[
    Unit { name: "kg", kg: 1, m: 0, s: 0, rad: 0 },
    Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0 },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0 },
    Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1 },
    Unit { name: "N", kg: 1, m: 1, s: -2, rad: 0 },
    Unit { name: "N/m", kg: 1, m: 0, s: -2, rad: 0 },
    Unit { name: "N.s/m", kg: 1, m: 0, s: -1, rad: 0 },
];

/// Log categories of the FMU: name and description.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logEvents", "Lifecycle: instantiation, initialization, reset"),
    ("logStatusWarning", "Warnings"),
    ("logStatusError", "Errors: refused calls, bad input, corrupted states"),
];

/// The quarter car FMU's description, besides its variable table.
pub const INFO: ModelInfo<'static> = ModelInfo {
    model_name: "QuarterCar",
    model_identifier: "quarter_car",
    package: "quarter-car-fmu",
    description: "A quarter car (body, suspension, hub) with a point-contact road, to drive the REF tire \
                  FMU in co-simulation",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    generation_tool: "ref-tire fmu-build",
    table_source: "quarter-car-fmu/src/description.rs",
    units: UNITS,
    log_categories: LOG_CATEGORIES,
    // The default cleat is crossed by 75 ms; 0.3 s shows the wheel hop settle. The step is the
    // one docs/cosimulation.md recommends with the default tire (a quarter of the stability limit).
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.3, step_size: 1e-4 },
    // The inputs are held over a step (zero-order hold, as the in-process co-simulation).
    can_interpolate_inputs: false,
    state_magic: *b"QCARFMU\0",
};

/// Start value of the input `axle.Fz`: the static axle force (body.m + hub.m) gravity of the
/// defaults, (300 + 30) 9.81 N.
pub const AXLE_FZ_START: f64 = 3237.3;

/// Start value of the input `contact.w`: the default tire's static contact.w under the default
/// quarter car, -9.523038 mm (the tire's `init.equilibrium` with `propagator` = 2, `gravity` =
/// 9.81, `omega` = 60 and `contact.Fz` = `contact.Fz0` gives -9.5230378e-3 m; the root crate's
/// fmu-build/tests/cosim_fmus.rs checks it to 1 nm, 3.5 mN of contact force). A master that propagates the
/// tire's contact.w during initialization overrides it.
pub const CONTACT_W_START: f64 = -0.009523038;

/// Start value of `tire.static_deflection` (road mode only): the default road-mode tire's
/// (`ref_tire_road`: the REF ring with its tread patch, `propagator` = 2, `gravity` = 9.81) static
/// deflection on a flat road under the default wheel load `contact.Fz0` = 3301.38 N, rolling at
/// the default `omega` = 60 rad/s: 16.573 mm (standing: 16.576 mm). Its settled axle force is
/// then `axle.Fz0`; tests/road_tire_statics.rs checks it. Another tire or load needs its own.
pub const TIRE_STATIC_DEFLECTION_START: f64 = 0.016573137223;

/// Start value of `axle.extrapolation`: 0, the axle force held over each step.
pub const AXLE_EXTRAPOLATION_START: i32 = 0;

/// The variable table, in value-reference order.
pub fn variables() -> Vec<Variable<Binding>> {
    use Binding as B;
    use Causality::*;
    let real = |unit, start: f64| Kind::Real { unit, start: Some(start) };
    let calculated = |unit| Kind::Real { unit, start: None };
    // The start values of the tire's ring.m and ring.r: the quarter car's defaults, which are
    // the ring crate's (2 pi r rho A = 6.5325 kg, r = 0.285 m).
    let defaults = quarter_car::QuarterCarParameters::default();
    let mut t = TableBuilder::new();
    t.push("body.m", Parameter, real("kg", 300.0), B::BodyMass, "Sprung (body) mass m_s");
    let hub_m = "Hub (unsprung) mass m_h, without the tire's ring";
    t.push("hub.m", Parameter, real("kg", 30.0), B::HubMass, hub_m);
    let ring_m = "The tire's ring mass 2 pi r rho A, for the static balance only";
    t.push("ring.m", Parameter, real("kg", defaults.ring_mass), B::RingMass, ring_m);
    let ring_r = "Tire radius r, hub centre to the undeformed contact point (= the tire's ring.r)";
    t.push("ring.r", Parameter, real("m", defaults.radius), B::Radius, ring_r);
    t.push("suspension.k", Parameter, real("N/m", 2.0e4), B::SuspensionStiffness, "Suspension stiffness k_s");
    t.push("suspension.c", Parameter, real("N.s/m", 1500.0), B::SuspensionDamping, "Suspension damping c_s");
    let l0 = "Free length of the suspension spring (body.z - hub.z unloaded)";
    t.push("suspension.l0", Parameter, real("m", 0.3), B::SuspensionLength, l0);
    t.push("gravity", Parameter, real("m/s2", 9.81), B::Gravity, "Gravitational acceleration, acting in -z");
    let omega = "Wheel spin, positive = rolling forward; road speed omega r";
    t.push("omega", Parameter, real("rad/s", 60.0), B::Omega, omega);
    t.push("contact.k", Parameter, real("N/m", 3.5e6), B::ContactStiffness, "Contact penalty stiffness k_c");
    t.push("contact.c", Parameter, real("N.s/m", 200.0), B::ContactDamping, "Contact penalty damping c_c");
    let profile = Kind::Integer { start: 0, min: 0, max: 4 };
    let profile_text = "0 flat, 1 step (half-cosine ramp), 2 cleat ((1 - cos) bump), 3 sine, 4 plank (sharp edges)";
    t.push("road.profile", Parameter, profile, B::RoadProfile, profile_text);
    let height = "Step height, cleat height, sine amplitude or plank height";
    t.push("road.height", Parameter, real("m", 0.01), B::RoadHeight, height);
    let length = "Ramp length, cleat length, wavelength or plank length (> 0)";
    t.push("road.length", Parameter, real("m", 0.3), B::RoadLength, length);
    t.push("road.start", Parameter, real("m", 1.0), B::RoadStart, "Road coordinate where the feature begins");
    let equilibrium = "Start at rest in the static equilibrium for the input contact.w (else: unloaded)";
    t.push("init.equilibrium", Parameter, Kind::Boolean { start: true }, B::InitEquilibrium, equilibrium);
    let fz0 = "Static contact force (body.m + hub.m + ring.m) gravity: the start value of the tire's contact.Fz";
    t.push("contact.Fz0", CalculatedParameter, calculated("N"), B::StaticContactFz, fz0);
    let axle0 = "Static axle force (body.m + hub.m) gravity";
    t.push("axle.Fz0", CalculatedParameter, calculated("N"), B::StaticAxleFz, axle0);
    let axle = "Force of the tire on the hub, z up (the tire's axle.Fz)";
    t.push("axle.Fz", Input, real("N", AXLE_FZ_START), B::AxleFz, axle);
    let w = "Radial ring displacement at the contact point, positive outward (the tire's contact.w)";
    t.push("contact.w", Input, real("m", CONTACT_W_START), B::ContactW, w);
    t.push("contact.dw", Input, real("m/s", 0.0), B::ContactDw, "Rate of contact.w (the tire's contact.dw)");
    let deps = |names: &[&str]| Some(names.iter().map(|n| n.to_string()).collect());
    t.push("hub.z", Output, calculated("m"), B::HubZ, "Hub height");
    t.push("hub.vz", Output, calculated("m/s"), B::HubVz, "Hub velocity, z up");
    let hub_az = "Hub acceleration, z up, without gravity (to the tire's hub.az)";
    t.push("hub.az", Output, calculated("m/s2"), B::HubAz, hub_az).dependencies = deps(&["axle.Fz"]);
    t.push("body.z", Output, calculated("m"), B::BodyZ, "Body height");
    t.push("body.vz", Output, calculated("m/s"), B::BodyVz, "Body velocity, z up");
    t.push("body.az", Output, calculated("m/s2"), B::BodyAz, "Body acceleration, z up");
    let fs = "Suspension force on the hub, z up";
    t.push("suspension.F", Output, calculated("N"), B::SuspensionForce, fs);
    let fz = "Road force on the tread, toward the hub (to the tire's contact.Fz)";
    t.push("contact.Fz", Output, calculated("N"), B::ContactFz, fz).dependencies = deps(&["contact.w", "contact.dw"]);
    let penetration = "Penetration of the tread's contact point into the road (< 0: a gap)";
    t.push("contact.penetration", Output, calculated("m"), B::Penetration, penetration).dependencies =
        deps(&["contact.w"]);
    t.push("road.z", Output, calculated("m"), B::RoadZ, "Road height under the contact point");
    t.push("road.x", Output, calculated("m"), B::RoadX, "Road coordinate of the contact point (omega r t)");
    let wheel = "The wheel spin omega, to connect to the tire's omega input (one value for both FMUs)";
    t.push("wheel.omega", Output, calculated("rad/s"), B::WheelOmega, wheel);
    // Road mode (docs/cosimulation.md), appended so that the value references above stay.
    let mode = Kind::Integer { start: 1, min: 1, max: 2 };
    let mode_text = "1 point contact (this FMU gives the tire contact.Fz), 2 none: a road-mode tire carries the \
                     road and takes hub.x, hub.z, hub.vx, hub.vz, hub.az";
    t.push("contact.mode", Parameter, mode, B::ContactMode, mode_text);
    let deflection = "Road mode with init.equilibrium: the road-mode tire's static deflection under contact.Fz0 \
                      (road.z + ring.r - hub.z at rest, > 0 compressed)";
    let start = real("m", TIRE_STATIC_DEFLECTION_START);
    t.push("tire.static_deflection", Parameter, start, B::TireStaticDeflection, deflection);
    let hub_x = "Road coordinate of the hub (= road.x; to a road-mode tire's hub.x)";
    t.push("hub.x", Output, calculated("m"), B::HubX, hub_x);
    let hub_vx = "Forward hub velocity omega r (to a road-mode tire's hub.vx)";
    t.push("hub.vx", Output, calculated("m/s"), B::HubVx, hub_vx);
    let extrapolation = Kind::Integer { start: AXLE_EXTRAPOLATION_START, min: 0, max: 1 };
    let extrapolation_text = "0 axle.Fz held over each step, 1 extrapolated linearly from its last two values \
                              (second order with a road-mode tire; docs/road.md, Co-simulation)";
    t.push("axle.extrapolation", Parameter, extrapolation, B::AxleExtrapolation, extrapolation_text);
    let hub_az_mid = "Hub acceleration predicted for the middle of the next step (hub.az + H/2 its rate, H the last \
                      step): to a road-mode tire's hub.az, which holds it over the step";
    t.push("hub.az_mid", Output, calculated("m/s2"), B::HubAzMid, hub_az_mid).dependencies = deps(&["axle.Fz"]);
    // The start from the tire (last, so that the other value references stay as they were).
    let text = "Road mode with init.equilibrium: place the hub at init.hub.z, the road-mode tire's start height \
                under init.Fz (connect them to the tire's init.hub.z and init.Fz), instead of road.z + ring.r - \
                tire.static_deflection";
    t.push("init.from_tire", Parameter, Kind::Boolean { start: false }, B::InitFromTire, text);
    let text = "The static axle force axle.Fz0, as an output (to a road-mode tire's init.Fz)";
    t.push("init.Fz", Output, calculated("N"), B::InitFz, text);
    let text = "init.from_tire: the hub height of the start (from the tire's init.hub.z); used only in \
                Initialization Mode";
    let start = real("m", defaults.radius - TIRE_STATIC_DEFLECTION_START);
    t.push("init.hub.z", Input, start, B::InitHubZ, text);
    t.build()
}
