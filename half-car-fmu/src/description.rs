//! The half car FMU's description and its one variable table. `modelDescription.xml`, the
//! README's variable table and the get/set dispatch of the FMU are all generated from
//! [`variables`]; the value reference of a variable is its index.
//!
//! fmu-build gets the generated files from the crate's describe binary (`src/bin/describe.rs`);
//! the package fields below are literals that the crate's tests check against Cargo.toml.

use fmu_kit::{Causality, DefaultExperiment, Kind, ModelInfo, TableBuilder, Unit, Variable};
use half_car::{HalfCarParameters, PerAxle};

/// One of the two axles: the variable prefix `front.` or `rear.`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axle {
    Front,
    Rear,
}

impl Axle {
    pub const BOTH: [Axle; 2] = [Axle::Front, Axle::Rear];

    /// `front` or `rear`.
    pub fn prefix(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }
}

/// What a variable is bound to in the model; the FMU dispatches on this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Binding {
    BodyMass,
    PitchInertia,
    CgToFrontAxle,
    CgToRearAxle,
    SuspensionStiffness(Axle),
    SuspensionDamping(Axle),
    SuspensionLength(Axle),
    HubMass(Axle),
    RingMass,
    Radius,
    Gravity,
    Speed,
    SeatX,
    InitEquilibrium,
    TireStaticDeflection(Axle),
    StartRoadZ(Axle),
    StaticAxleFz(Axle),
    StaticContactFz(Axle),
    AxleExtrapolation,
    AxleFz(Axle),
    HubX(Axle),
    HubZ(Axle),
    HubVx(Axle),
    HubVz(Axle),
    HubAx(Axle),
    HubAz(Axle),
    HubAzMid(Axle),
    WheelOmega(Axle),
    SuspensionForce(Axle),
    BodyX,
    BodyZ,
    BodyVz,
    BodyAz,
    Pitch,
    PitchRate,
    PitchAcceleration,
    SeatAz,
    InitFromTires,
    InitFz(Axle),
    InitHubZ(Axle),
}

/// The units of the table.
pub const UNITS: &[Unit] = &[
    Unit { name: "kg", kg: 1, m: 0, s: 0, rad: 0 },
    Unit { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0 },
    Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0 },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0 },
    Unit { name: "rad", kg: 0, m: 0, s: 0, rad: 1 },
    Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1 },
    Unit { name: "rad/s2", kg: 0, m: 0, s: -2, rad: 1 },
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

/// The half car FMU's description, besides its variable table.
pub const INFO: ModelInfo<'static> = ModelInfo {
    model_name: "HalfCar",
    model_identifier: "half_car",
    package: "half-car-fmu",
    description: "A pitch-plane half car (body bounce and pitch, front and rear hubs) driven by two road-mode \
                  tire FMUs' axle forces",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    generation_tool: "ref-tire fmu-build",
    table_source: "half-car-fmu/src/description.rs",
    units: UNITS,
    log_categories: LOG_CATEGORIES,
    // One second shows the body's bounce and pitch (1.2 and 1.4 Hz) after the wheelbase has
    // passed a road feature (0.135 s at 20 m/s). The step is the quarter car's.
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-4 },
    // The inputs are held over a step (zero-order hold), or extrapolated from their own last
    // values (axle.extrapolation = 1): never interpolated from derivatives a master sets.
    can_interpolate_inputs: false,
    state_magic: *b"HCARFMU\0",
};

/// Start values of the inputs `front.axle.Fz`, `rear.axle.Fz`: the defaults' static axle forces
/// m_b g (b, a) / L + m_u g (`HalfCarParameters::static_axle_forces`).
pub fn axle_fz_start() -> PerAxle {
    HalfCarParameters::default().static_axle_forces()
}

/// Start values of `front.tire.static_deflection`, `rear.tire.static_deflection` [m]: about the
/// REF ring's static deflection under the defaults' wheel loads (3662.4 N, 2959.35 N) taken as
/// point loads, scaled from its 9.523 mm under the quarter car's 3301.38 N. A road-mode tire's
/// patch and tread change them: set them to that tire's static deflections.
pub const FRONT_TIRE_STATIC_DEFLECTION_START: f64 = 0.017888909825638;
pub const REAR_TIRE_STATIC_DEFLECTION_START: f64 = 0.015324530768673;

/// Start value of `axle.extrapolation`: 0, the axle forces held over each step (the quarter
/// car's too).
pub const AXLE_EXTRAPOLATION_START: i32 = 1;

/// The variable table, in value-reference order.
pub fn variables() -> Vec<Variable<Binding>> {
    use Binding as B;
    use Causality::*;
    let real = |unit, start: f64| Kind::Real { unit, start: Some(start) };
    let calculated = |unit| Kind::Real { unit, start: None };
    let per_axle = |front: f64, rear: f64| move |axle: Axle| if axle == Axle::Front { front } else { rear };
    let mut t = TableBuilder::new();
    t.push("body.m", Parameter, real("kg", 600.0), B::BodyMass, "Body (sprung) mass m_b of one side of the car");
    let iy = "Pitch moment of inertia I_y of that body about the lateral axis through its CG";
    t.push("body.Iy", Parameter, real("kg.m2", 1000.0), B::PitchInertia, iy);
    t.push("body.a", Parameter, real("m", 1.2), B::CgToFrontAxle, "Distance from the CG forward to the front axle");
    let b = "Distance from the CG back to the rear axle (wheelbase body.a + body.b)";
    t.push("body.b", Parameter, real("m", 1.5), B::CgToRearAxle, b);
    let k = per_axle(2.0e4, 2.2e4);
    let c = per_axle(1500.0, 1400.0);
    let l0 = per_axle(0.45, 0.40);
    // The unsprung masses, ring mass and radius are the physics crate's defaults, which take the
    // ring's from the ring crate.
    let defaults = HalfCarParameters::default();
    let hub_m = per_axle(defaults.hub_mass.front, defaults.hub_mass.rear);
    for axle in Axle::BOTH {
        let name = |n: &str| format!("{}.{n}", axle.prefix());
        let which = axle.prefix();
        let text = format!("Suspension stiffness at the {which} wheel (wheel rate)");
        t.push(name("suspension.k"), Parameter, real("N/m", k(axle)), B::SuspensionStiffness(axle), text);
        let text = format!("Suspension damping at the {which} wheel");
        t.push(name("suspension.c"), Parameter, real("N.s/m", c(axle)), B::SuspensionDamping(axle), text);
    }
    for axle in Axle::BOTH {
        let name = |n: &str| format!("{}.{n}", axle.prefix());
        let (which, sign) = if axle == Axle::Front { ("front", "- body.a") } else { ("rear", "+ body.b") };
        let text = format!(
            "Free length of the {which} suspension: body point above the axle (body.z {sign} body.pitch) minus \
             {which}.hub.z, unloaded"
        );
        t.push(name("suspension.l0"), Parameter, real("m", l0(axle)), B::SuspensionLength(axle), text);
    }
    for axle in Axle::BOTH {
        let text = format!("{} hub (unsprung) mass, without the tire's ring", capitalized(axle));
        t.push(format!("{}.hub.m", axle.prefix()), Parameter, real("kg", hub_m(axle)), B::HubMass(axle), text);
    }
    let ring_m = "The tires' ring mass 2 pi r rho A, for the static wheel loads only (= the tires')";
    t.push("ring.m", Parameter, real("kg", defaults.ring_mass), B::RingMass, ring_m);
    let ring_r = "Tire radius r, hub centre to the undeformed tread (= the tires' ring.r): equilibrium and wheel.omega";
    t.push("ring.r", Parameter, real("m", defaults.radius), B::Radius, ring_r);
    t.push("gravity", Parameter, real("m/s2", 9.81), B::Gravity, "Gravitational acceleration, acting in -z");
    let speed = "Forward speed v (ISO 8855 x): the rate of body.x and of the hubs' road coordinates";
    t.push("speed", Parameter, real("m/s", 20.0), B::Speed, speed);
    let seat = "Seat point forward of the CG (< 0: behind it), for seat.az";
    t.push("seat.x", Parameter, real("m", -0.15), B::SeatX, seat);
    let equilibrium = "Start at rest in the static equilibrium on the tires' static deflections (else: unloaded, \
                       tires just touching the road datum)";
    t.push("init.equilibrium", Parameter, Kind::Boolean { start: true }, B::InitEquilibrium, equilibrium);
    let deflection = per_axle(FRONT_TIRE_STATIC_DEFLECTION_START, REAR_TIRE_STATIC_DEFLECTION_START);
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!(
            "init.equilibrium: the {p} road-mode tire's static deflection under {p}.contact.Fz0 (road height + ring.r \
             - {p}.hub.z at rest, > 0 compressed)"
        );
        let binding = B::TireStaticDeflection(axle);
        t.push(format!("{p}.tire.static_deflection"), Parameter, real("m", deflection(axle)), binding, text);
    }
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!("init.equilibrium: the road height under the {p} hub at the start (the {p} tire's road)");
        t.push(format!("{p}.road.z0"), Parameter, real("m", 0.0), B::StartRoadZ(axle), text);
    }
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let (share, hub) = if axle == Axle::Front { ("body.b", "front.hub.m") } else { ("body.a", "rear.hub.m") };
        let text = format!(
            "Static {p} axle force body.m gravity {share} / (body.a + body.b) + {hub} gravity (the start of \
             {p}.axle.Fz)"
        );
        t.push(format!("{p}.axle.Fz0"), CalculatedParameter, calculated("N"), B::StaticAxleFz(axle), text);
    }
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!("Static {p} wheel load on the road, {p}.axle.Fz0 + ring.m gravity");
        t.push(format!("{p}.contact.Fz0"), CalculatedParameter, calculated("N"), B::StaticContactFz(axle), text);
    }
    let extrapolation = Kind::Integer { start: AXLE_EXTRAPOLATION_START, min: 0, max: 1 };
    let extrapolation_text = "0 front.axle.Fz and rear.axle.Fz held over each step, 1 each extrapolated linearly from \
                              its last two values (second order with road-mode tires; docs/road.md, Co-simulation)";
    t.push("axle.extrapolation", Parameter, extrapolation, B::AxleExtrapolation, extrapolation_text);
    let static_axle = axle_fz_start();
    let axle_fz = per_axle(static_axle.front, static_axle.rear);
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!("Force of the {p} tire on the {p} hub, z up (the {p} tire's axle.Fz)");
        t.push(format!("{p}.axle.Fz"), Input, real("N", axle_fz(axle)), B::AxleFz(axle), text);
    }
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let name = |n: &str| format!("{p}.{n}");
        let to = |n: &str| format!("(to the {p} tire's {n})");
        let at = if axle == Axle::Front { "body.x + body.a" } else { "body.x - body.b" };
        t.push(
            name("hub.x"),
            Output,
            calculated("m"),
            B::HubX(axle),
            format!("Hub road coordinate {at} {}", to("hub.x")),
        );
        let text = format!("Hub height above the road datum {}", to("hub.z"));
        t.push(name("hub.z"), Output, calculated("m"), B::HubZ(axle), text);
        let text = format!("Hub forward velocity, the speed {}", to("hub.vx"));
        t.push(name("hub.vx"), Output, calculated("m/s"), B::HubVx(axle), text);
        let text = format!("Hub vertical velocity, z up {}", to("hub.vz"));
        t.push(name("hub.vz"), Output, calculated("m/s"), B::HubVz(axle), text);
        let text = format!("Hub forward acceleration, 0 at constant speed {}", to("hub.ax"));
        t.push(name("hub.ax"), Output, calculated("m/s2"), B::HubAx(axle), text);
        let text = format!("Hub vertical acceleration, z up, without gravity {}", to("hub.az"));
        t.push(name("hub.az"), Output, calculated("m/s2"), B::HubAz(axle), text).dependencies =
            Some(vec![name("axle.Fz")]);
        let text = format!(
            "Hub acceleration predicted for the middle of the next step (hub.az + H/2 its rate, H the last step) {}, \
             which holds it over the step",
            to("hub.az")
        );
        t.push(name("hub.az_mid"), Output, calculated("m/s2"), B::HubAzMid(axle), text).dependencies =
            Some(vec![name("axle.Fz")]);
        let text = format!("Free-rolling wheel spin speed / ring.r {}", to("omega"));
        t.push(name("wheel.omega"), Output, calculated("rad/s"), B::WheelOmega(axle), text);
        let text = format!("{} suspension force on the hub, z up (on the body: the opposite)", capitalized(axle));
        t.push(name("suspension.F"), Output, calculated("N"), B::SuspensionForce(axle), text);
    }
    t.push("body.x", Output, calculated("m"), B::BodyX, "Road coordinate of the CG (speed t)");
    t.push("body.z", Output, calculated("m"), B::BodyZ, "CG height above the road datum");
    t.push("body.vz", Output, calculated("m/s"), B::BodyVz, "CG vertical velocity, z up");
    t.push("body.az", Output, calculated("m/s2"), B::BodyAz, "CG vertical acceleration, z up, without gravity");
    let pitch = "Body pitch about y (ISO 8855: > 0 nose down); a body point x ahead of the CG is at body.z - x pitch";
    t.push("body.pitch", Output, calculated("rad"), B::Pitch, pitch);
    t.push("body.pitch_rate", Output, calculated("rad/s"), B::PitchRate, "Pitch rate");
    t.push("body.pitch_acceleration", Output, calculated("rad/s2"), B::PitchAcceleration, "Pitch acceleration");
    let seat_az = "Vertical acceleration of the seat point, body.az - seat.x body.pitch_acceleration (without gravity)";
    t.push("seat.az", Output, calculated("m/s2"), B::SeatAz, seat_az);
    // The start from the tires (last, so that the other value references stay as they were).
    let text = "init.equilibrium: place the hubs at front/rear.init.hub.z, the tires' start heights under \
                front/rear.init.Fz (connect them to each road-mode tire's init.hub.z and init.Fz), instead of \
                road.z0 + ring.r - tire.static_deflection";
    t.push("init.from_tires", Parameter, Kind::Boolean { start: false }, B::InitFromTires, text);
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!("The static {p} axle force {p}.axle.Fz0, as an output (to the {p} tire's init.Fz)");
        t.push(format!("{p}.init.Fz"), Output, calculated("N"), B::InitFz(axle), text);
    }
    let r = defaults.radius;
    let hub_z = per_axle(r - FRONT_TIRE_STATIC_DEFLECTION_START, r - REAR_TIRE_STATIC_DEFLECTION_START);
    for axle in Axle::BOTH {
        let p = axle.prefix();
        let text = format!(
            "init.from_tires: the {p} hub height of the start (from the {p} tire's init.hub.z); used only in \
             Initialization Mode"
        );
        t.push(format!("{p}.init.hub.z"), Input, real("m", hub_z(axle)), B::InitHubZ(axle), text);
    }
    t.build()
}

fn capitalized(axle: Axle) -> &'static str {
    match axle {
        Axle::Front => "Front",
        Axle::Rear => "Rear",
    }
}
