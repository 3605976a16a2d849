//! The half car FMU's own behaviour, driven through its `FmuModel` implementation: start values,
//! lifecycle, the equilibrium start, the outputs against the physics bit for bit, refused
//! parameters, FMU states. The generic FMI rules (call sequence, types and ranges of the table,
//! NULLs, the state envelope) are fmu-kit's and its conformance suite's.

use fmu_kit::{Causality, FmiState, FmuModel, Kind, Logger, Variable, snapshot};
use half_car::{AxleForce, HalfCar, HalfCarParameters, Inputs, Outputs, PerAxle};
use half_car_fmu::HalfCarModel;
use half_car_fmu::description::{Binding, INFO, LOG_CATEGORIES, UNITS, variables};

fn log() -> Logger {
    Logger::new(None, std::ptr::null_mut(), "car", false, LOG_CATEGORIES)
}

fn var(name: &str) -> Variable<Binding> {
    variables().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn try_get(m: &HalfCarModel, name: &str) -> Result<f64, String> {
    let mut value = [f64::NAN];
    m.get_reals(&[var(name).value_reference], &mut value).map(|()| value[0])
}

fn get(m: &HalfCarModel, name: &str) -> f64 {
    try_get(m, name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn set(m: &mut HalfCarModel, name: &str, value: f64) -> Result<(), String> {
    m.set_real(&var(name), value)
}

fn instantiate() -> HalfCarModel {
    HalfCarModel::instantiate(half_car_fmu::guid(), None, &log()).unwrap()
}

fn initialized(m: &mut HalfCarModel) {
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    m.exit_initialization(&log()).unwrap();
}

/// Every Real output, in table order.
fn outputs(m: &HalfCarModel) -> Vec<(String, f64)> {
    variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.name.clone(), get(m, &v.name)))
        .collect()
}

/// The physics outputs under the FMU's names.
fn physics_outputs(car: &HalfCar) -> Vec<(String, f64)> {
    let (o, p, x): (Outputs, &HalfCarParameters, f64) = (car.outputs(), car.parameters(), car.state().x);
    let mut v = Vec::new();
    for (prefix, hub, force) in
        [("front", o.front, o.suspension_force.front), ("rear", o.rear, o.suspension_force.rear)]
    {
        for (name, value) in [
            ("hub.x", hub.x),
            ("hub.z", hub.z),
            ("hub.vx", hub.vx),
            ("hub.vz", hub.vz),
            ("hub.ax", hub.ax),
            ("hub.az", hub.az),
            ("hub.az_mid", hub.az_mid),
            ("wheel.omega", p.speed / p.radius),
            ("suspension.F", force),
        ] {
            v.push((format!("{prefix}.{name}"), value));
        }
    }
    for (name, value) in [
        ("body.x", x),
        ("body.z", o.body_z),
        ("body.vz", o.body_vz),
        ("body.az", o.body_az),
        ("body.pitch", o.pitch),
        ("body.pitch_rate", o.pitch_rate),
        ("body.pitch_acceleration", o.pitch_acceleration),
        ("seat.az", o.seat_az),
    ] {
        v.push((name.to_string(), value));
    }
    // The static axle forces, for the tires' init.Fz.
    let statics = p.static_axle_forces();
    v.push(("front.init.Fz".to_string(), statics.front));
    v.push(("rear.init.Fz".to_string(), statics.rear));
    v
}

/// Varying axle forces about the static ones, as two tires on a rough road would give.
fn drive_inputs(k: usize) -> (f64, f64) {
    let s = HalfCarParameters::default().static_axle_forces();
    let t = k as f64;
    (s.front + 400.0 * (0.37 * t).sin(), s.rear - 250.0 * (0.23 * t).cos())
}

fn drive(m: &mut HalfCarModel, k: usize, h: f64) {
    let (front, rear) = drive_inputs(k);
    set(m, "front.axle.Fz", front).unwrap();
    set(m, "rear.axle.Fz", rear).unwrap();
    m.do_step(k as f64 * h, h, &log()).unwrap();
}

#[test]
fn the_table_is_valid_and_its_start_values_are_the_physics_defaults() {
    fmu_kit::table::check_table(&variables(), UNITS).unwrap();
    // description.rs is compiled into fmu-build too, so its package fields are literals.
    assert_eq!(INFO.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(INFO.package, env!("CARGO_PKG_NAME"));
    assert_eq!(INFO.license, env!("CARGO_PKG_LICENSE"));
    assert_eq!(INFO.model_identifier, "half_car");
    let m = instantiate();
    let d = HalfCarParameters::default();
    let (axle, contact) = (d.static_axle_forces(), d.static_contact_forces());
    // The physics' parameter names (half_car::Parameter::name) with their defaults.
    use half_car::Parameter as P;
    let physics = [
        (P::BodyMass, d.body_mass),
        (P::PitchInertia, d.pitch_inertia),
        (P::CgToFrontAxle, d.cg_to_front_axle),
        (P::CgToRearAxle, d.cg_to_rear_axle),
        (P::FrontSuspensionStiffness, d.suspension_stiffness.front),
        (P::RearSuspensionStiffness, d.suspension_stiffness.rear),
        (P::FrontSuspensionDamping, d.suspension_damping.front),
        (P::RearSuspensionDamping, d.suspension_damping.rear),
        (P::FrontSuspensionLength, d.suspension_length.front),
        (P::RearSuspensionLength, d.suspension_length.rear),
        (P::FrontHubMass, d.hub_mass.front),
        (P::RearHubMass, d.hub_mass.rear),
        (P::RingMass, d.ring_mass),
        (P::Radius, d.radius),
        (P::Gravity, d.gravity),
        (P::Speed, d.speed),
        (P::SeatX, d.seat_x),
    ];
    let others = [
        ("front.axle.Fz0", axle.front),
        ("rear.axle.Fz0", axle.rear),
        ("front.contact.Fz0", contact.front),
        ("rear.contact.Fz0", contact.rear),
        ("front.axle.Fz", axle.front),
        ("rear.axle.Fz", axle.rear),
        ("front.road.z0", 0.0),
        ("rear.road.z0", 0.0),
        ("front.wheel.omega", d.speed / d.radius),
    ];
    let expected = physics.iter().map(|&(p, v)| (p.name(), v)).chain(others);
    for (name, value) in expected {
        assert_eq!(get(&m, name), value, "{name}");
        if let Kind::Real { start: Some(start), .. } = var(name).kind {
            assert_eq!(start, value, "start value of {name}");
        }
    }
    // Every physics parameter is a parameter of the table; every binding appears once.
    for (p, _) in physics {
        assert_eq!(var(p.name()).causality, Causality::Parameter, "{}", p.name());
    }
    let vars = variables();
    for (i, v) in vars.iter().enumerate() {
        assert!(vars[..i].iter().all(|o| o.binding != v.binding), "{:?} twice", v.binding);
    }
    assert_eq!(m.get_boolean(&var("init.equilibrium")), Some(true));
    // Extrapolated by default, as docs/half-car.md recommends for road-mode tires (second order).
    assert_eq!(m.get_integer(&var("axle.extrapolation")), Some(AxleForce::Extrapolated.code()));
    // The static deflections' start values are the default road tire's under the static axle
    // forces (tests/start_on_the_tires.rs checks them against the road-tire crate's statics), and
    // the start hub heights from the tires default to the same heights.
    assert_eq!(m.get_boolean(&var("init.from_tires")), Some(false));
    for axle in ["front", "rear"] {
        let (deflection, hub_z) =
            (get(&m, &format!("{axle}.tire.static_deflection")), get(&m, &format!("{axle}.init.hub.z")));
        assert_eq!(hub_z, d.radius - deflection, "{axle}");
        assert_eq!(get(&m, &format!("{axle}.init.Fz")), get(&m, &format!("{axle}.axle.Fz0")), "{axle}");
    }
}

#[test]
fn lifecycle() {
    let e = HalfCarModel::instantiate("{00000000-0000-0000-0000-000000000001}", None, &log()).unwrap_err();
    assert!(e.contains("is not this FMU's") && e.contains(half_car_fmu::guid()), "{e}");
    let mut m = instantiate();
    assert_eq!(m.do_step(0.0, 1e-4, &log()).unwrap_err(), "the model is not initialized");
    assert!(m.car().is_none());
    m.setup_experiment(0.5, Some(2.0)).unwrap();
    assert_eq!(m.time(), 0.5);
    m.enter_initialization(&log()).unwrap();
    m.exit_initialization(&log()).unwrap();
    assert_eq!(m.time(), 0.5);
    let h = 1e-4;
    for k in 0..10 {
        let (front, rear) = drive_inputs(k);
        set(&mut m, "front.axle.Fz", front).unwrap();
        set(&mut m, "rear.axle.Fz", rear).unwrap();
        m.do_step(0.5 + k as f64 * h, h, &log()).unwrap();
    }
    // Ten steps of 1e-4 s from 0.5 s (rounding of the sum: 1e-15).
    assert!((m.time() - 0.501).abs() < 1e-15, "{}", m.time());
    assert!((get(&m, "body.x") - 20.0 * 1e-3).abs() < 1e-15, "{}", get(&m, "body.x"));
    // A bad step is refused and changes nothing.
    let before = outputs(&m);
    assert!(m.do_step(m.time(), 0.0, &log()).unwrap_err().contains("step size 0 must be finite and > 0"));
    assert_eq!(outputs(&m), before);
    m.reset();
    assert!(m.car().is_none());
    assert_eq!(m.time(), 0.0);
    assert_eq!(get(&m, "front.axle.Fz"), HalfCarParameters::default().static_axle_forces().front);
}

#[test]
fn equilibrium_start_holds_still() {
    // On a rise (front road 30 mm above the rear) with unequal deflections: the body pitches
    // nose up and nothing moves. Initialization Mode shows the equilibrium whatever the inputs.
    let mut m = instantiate();
    let (deflection, road) = (PerAxle::new(0.0106, 0.0086), PerAxle::new(0.03, 0.0));
    set(&mut m, "front.tire.static_deflection", deflection.front).unwrap();
    set(&mut m, "rear.tire.static_deflection", deflection.rear).unwrap();
    set(&mut m, "front.road.z0", road.front).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    let p = HalfCarParameters::default();
    let e = HalfCar::new(p).unwrap().equilibrium(deflection, road).unwrap();
    for (front, rear) in [(0.0, 0.0), (1e4, -3e3)] {
        set(&mut m, "front.axle.Fz", front).unwrap();
        set(&mut m, "rear.axle.Fz", rear).unwrap();
        assert_eq!((get(&m, "front.hub.z"), get(&m, "rear.hub.z")), (e.hub_z.front, e.hub_z.rear));
        assert_eq!(get(&m, "front.hub.z"), 0.03 + p.radius - 0.0106);
        assert_eq!((get(&m, "body.z"), get(&m, "body.pitch")), (e.body_z, e.pitch));
        assert!(e.pitch < -0.005, "nose up on the rise: {e:?}");
        // Rounding of ~1e4 N forces over 30-600 kg: 1e-12.
        for name in ["front.hub.az", "rear.hub.az", "body.az", "body.pitch_acceleration", "seat.az"] {
            assert!(get(&m, name).abs() < 1e-12, "{name}: {}", get(&m, name));
        }
    }
    // The tires give the static axle forces once they have settled for these hub heights.
    let (front, rear) = (get(&m, "front.axle.Fz0"), get(&m, "rear.axle.Fz0"));
    set(&mut m, "front.axle.Fz", front).unwrap();
    set(&mut m, "rear.axle.Fz", rear).unwrap();
    m.exit_initialization(&log()).unwrap();
    let start = outputs(&m);
    let h = 1e-4;
    for k in 0..10_000 {
        m.do_step(k as f64 * h, h, &log()).unwrap();
    }
    // One second at H = 1e-4 s: rounding of ~1 m over 1e4 exact steps, a 1e-16 bias per step at
    // most, 1e-12 m and rad; rates 1e-11, accelerations and forces 1e-10 (measured: 1e-13 m,
    // 8e-13 m/s, 2e-13 m/s2, 7e-12 N). The hubs' road coordinates move on.
    for ((name, now), (_, then)) in outputs(&m).into_iter().zip(start) {
        let tol = match name.as_str() {
            n if n.ends_with(".x") => continue,
            n if n.ends_with("az") || n.ends_with("acceleration") || n.ends_with("suspension.F") => 1e-10,
            n if n.ends_with("vz") || n.ends_with("rate") => 1e-11,
            _ => 1e-12,
        };
        assert!((now - then).abs() < tol, "{name}: {now} vs {then}");
    }
    // 20 m in 1 s (rounding of 1e4 additions of 2e-3 m: 1e-11 m).
    assert!((get(&m, "body.x") - 20.0).abs() < 1e-11, "{}", get(&m, "body.x"));
    assert!((get(&m, "front.hub.x") - get(&m, "rear.hub.x") - 2.7).abs() < 1e-12);
}

#[test]
fn unloaded_start_without_init_equilibrium() {
    let mut m = instantiate();
    m.set_boolean(&var("init.equilibrium"), false).unwrap();
    initialized(&mut m);
    let p = HalfCarParameters::default();
    assert_eq!((get(&m, "front.hub.z"), get(&m, "rear.hub.z")), (p.radius, p.radius));
    // Springs at their free lengths: rounding of the ~0.7 m placement times k = 2e4 N/m, 1e-11 N.
    for name in ["front.suspension.F", "rear.suspension.F"] {
        assert!(get(&m, name).abs() < 1e-11, "{name}: {}", get(&m, name));
    }
    // The springs' free lengths differ: the body is pitched by (l0_r - l0_f) / L (rounding 1e-16).
    let pitch = (p.suspension_length.rear - p.suspension_length.front) / p.wheelbase();
    assert!((get(&m, "body.pitch") - pitch).abs() < 1e-16, "{}", get(&m, "body.pitch"));
    // With the start inputs (the static axle forces) held, the hubs are pushed up by them.
    let hub_az = p.static_axle_forces().front / p.hub_mass.front - p.gravity;
    assert!((get(&m, "front.hub.az") - hub_az).abs() < 1e-12);
}

#[test]
fn hub_outputs_follow_their_own_axle_force_without_a_step() {
    let mut m = instantiate();
    initialized(&mut m);
    let p = HalfCarParameters::default();
    let s = p.static_axle_forces();
    set(&mut m, "front.axle.Fz", s.front + 100.0).unwrap();
    // 100 N more at the front: 100 / m_uf more front hub acceleration (rounding of 3.6e3 N over
    // 33 kg: 1e-12); nothing else sees it before a step.
    assert!((get(&m, "front.hub.az") - 100.0 / p.hub_mass.front).abs() < 1e-12, "{}", get(&m, "front.hub.az"));
    for name in ["rear.hub.az", "body.az", "body.pitch_acceleration", "seat.az"] {
        assert!(get(&m, name).abs() < 1e-12, "{name}: {}", get(&m, name));
    }
    m.do_step(0.0, 1e-3, &log()).unwrap();
    assert!(get(&m, "front.hub.vz") > 0.9 * 100.0 / p.hub_mass.front * 1e-3);
}

#[test]
fn outputs_are_the_physics_bit_for_bit() {
    for mode in AxleForce::ALL {
        outputs_are_the_physics_bit_for_bit_with(mode);
    }
}

fn outputs_are_the_physics_bit_for_bit_with(mode: AxleForce) {
    // The FMU and the physics crate, driven alike from the same equilibrium: every output equal
    // to the last bit, at every step.
    let mut m = instantiate();
    m.set_integer(&var("axle.extrapolation"), mode.code()).unwrap();
    initialized(&mut m);
    let p = HalfCarParameters::default();
    let mut car = HalfCar::new(p).unwrap();
    car.set_axle_force(mode);
    let deflection = PerAxle::new(get(&m, "front.tire.static_deflection"), get(&m, "rear.tire.static_deflection"));
    car.place_at_equilibrium(deflection, PerAxle::default()).unwrap();
    let h = 1e-4;
    let mut moved = 0.0f64;
    for k in 0..500 {
        let (front, rear) = drive_inputs(k);
        car.set_inputs(Inputs { front_fz: front, rear_fz: rear, ..Inputs::default() }).unwrap();
        set(&mut m, "front.axle.Fz", front).unwrap();
        set(&mut m, "rear.axle.Fz", rear).unwrap();
        assert_eq!(outputs(&m), physics_outputs(&car), "{mode:?}, before step {k}");
        m.do_step(k as f64 * h, h, &log()).unwrap();
        car.step(h).unwrap();
        moved = moved.max((car.outputs().front.z - car.parameters().radius + deflection.front).abs());
    }
    assert_eq!(outputs(&m), physics_outputs(&car));
    assert_eq!(m.car().unwrap().state(), car.state());
    // Not trivial: the front hub moved (57 um) by far more than rounding (1e-16 m).
    assert!(moved > 1e-5, "{moved}");
}

#[test]
fn extrapolated_axle_forces_follow_their_ramps_until_set_and_survive_a_state() {
    let mut m = instantiate();
    let extrapolation = var("axle.extrapolation");
    let e = m.set_integer(&extrapolation, 2).unwrap_err();
    assert_eq!(
        e,
        "parameter axle.extrapolation = 2 is not allowed: it must be 0 (held) or 1 (extrapolated linearly from the \
         last two values); the value was not set"
    );
    m.set_integer(&extrapolation, 1).unwrap();
    initialized(&mut m);
    let p = HalfCarParameters::default();
    let (s, h, g) = (p.static_axle_forces(), 1e-3, p.gravity);
    // The first step holds the static forces; then 100 N more at the front and 50 N less at the
    // rear: ramps of 100 N and -50 N per step.
    m.do_step(0.0, h, &log()).unwrap();
    set(&mut m, "front.axle.Fz", s.front + 100.0).unwrap();
    set(&mut m, "rear.axle.Fz", s.rear - 50.0).unwrap();
    let az = get(&m, "front.hub.az");
    m.do_step(h, h, &log()).unwrap();
    // Not set again: the outputs use the ramps' ends, front + 200 N and rear - 100 N (a Jacobi
    // master reads them before it sets the next values); the inputs read back as set.
    // Rounding: 1e-12 m/s2.
    let (ff, fr) = (get(&m, "front.suspension.F"), get(&m, "rear.suspension.F"));
    let front = (ff + s.front + 200.0) / p.hub_mass.front - g;
    let rear = (fr + s.rear - 100.0) / p.hub_mass.rear - g;
    assert!((get(&m, "front.hub.az") - front).abs() < 1e-12, "{} vs {front}", get(&m, "front.hub.az"));
    assert!((get(&m, "rear.hub.az") - rear).abs() < 1e-12, "{} vs {rear}", get(&m, "rear.hub.az"));
    assert_eq!((get(&m, "front.axle.Fz"), get(&m, "rear.axle.Fz")), (s.front + 100.0, s.rear - 50.0));
    assert!(get(&m, "front.hub.az") > az);
    // hub.az_mid leads hub.az by half a step of its rate, here mostly the force's (1e5 and
    // -5e4 N/s over m_u; the damper's rate c a_hub is 5 % of it after 2 ms): within 10 %.
    for (axle, rate, mass) in [("front", 1e5, p.hub_mass.front), ("rear", -5e4, p.hub_mass.rear)] {
        let lead = (get(&m, &format!("{axle}.hub.az_mid")) - get(&m, &format!("{axle}.hub.az"))) / (0.5 * h);
        assert!((lead - rate / mass).abs() < 0.1 * (rate / mass).abs(), "{axle}: {lead}");
    }
    // Set, the value set acts at once, at its own axle only.
    set(&mut m, "front.axle.Fz", s.front).unwrap();
    assert!((get(&m, "front.hub.az") - ((ff + s.front) / p.hub_mass.front - g)).abs() < 1e-12);
    assert!((get(&m, "rear.hub.az") - rear).abs() < 1e-12);
    // A state keeps the ramps: the restored instance steps as the original (bit for bit).
    let bytes = snapshot::serialize(FmiState::StepComplete, &m, half_car_fmu::guid()).unwrap();
    let (_, mut restored) = snapshot::deserialize(&bytes, half_car_fmu::guid(), &instantiate()).unwrap();
    for model in [&mut m, &mut restored] {
        model.do_step(2.0 * h, h, &log()).unwrap();
        model.do_step(3.0 * h, h, &log()).unwrap();
    }
    assert_eq!(outputs(&restored), outputs(&m));
    assert_eq!(restored.car().unwrap().last_axle_forces(), m.car().unwrap().last_axle_forces());
    assert_eq!(restored.get_integer(&extrapolation), Some(1));
}

#[test]
fn bad_parameters_are_refused_naming_them() {
    let mut m = instantiate();
    let cases = [
        ("body.Iy", 0.0, "parameter body.Iy = 0 is not allowed: it must be finite and > 0; the value was not set"),
        ("body.a", -0.1, "parameter body.a = -0.1 is not allowed: it must be finite and > 0; the value was not set"),
        (
            "rear.suspension.k",
            -1.0,
            "parameter rear.suspension.k = -1 is not allowed: it must be finite and > 0; the value was not set",
        ),
        (
            "front.suspension.c",
            -5.0,
            "parameter front.suspension.c = -5 is not allowed: it must be finite and >= 0; the value was not set",
        ),
        (
            "front.hub.m",
            0.0,
            "parameter front.hub.m = 0 is not allowed: it must be finite and > 0; the value was not set",
        ),
        ("ring.r", 0.0, "parameter ring.r = 0 is not allowed: it must be finite and > 0; the value was not set"),
        (
            "gravity",
            -9.81,
            "parameter gravity = -9.81 is not allowed: it must be finite and >= 0; the value was not set",
        ),
        ("speed", f64::NAN, "parameter speed = NaN is not allowed: it must be finite; the value was not set"),
        (
            "rear.tire.static_deflection",
            -1e-3,
            "parameter rear.tire.static_deflection = -0.001 is not allowed: it must be finite and >= 0; the value was \
             not set",
        ),
        ("front.axle.Fz0", 1.0, "front.axle.Fz0 cannot be set"),
        ("seat.az", 1.0, "seat.az cannot be set"),
    ];
    let before: Vec<f64> = cases.iter().map(|(name, _, _)| get(&m, name)).collect();
    for (name, value, message) in cases {
        assert_eq!(set(&mut m, name, value).unwrap_err(), message, "{name}");
    }
    let after: Vec<f64> = cases.iter().map(|(name, _, _)| get(&m, name)).collect();
    assert_eq!(before, after, "a refused value is not kept");
    assert!(m.set_integer(&var("init.equilibrium"), 1).unwrap_err().contains("is not of type Integer"));
    // Good values are kept.
    set(&mut m, "front.hub.m", 45.0).unwrap();
    assert_eq!(get(&m, "front.axle.Fz0"), 600.0 * 9.81 / 2.7 * 1.5 + 45.0 * 9.81);
    // A non-finite input (the kit refuses it before the model sees it) is named by the outputs.
    set(&mut m, "rear.axle.Fz", f64::NAN).unwrap();
    m.set_boolean(&var("init.equilibrium"), false).unwrap();
    let e = try_get(&m, "rear.hub.az").unwrap_err();
    assert_eq!(e, "input rear.axle.Fz = NaN is not finite");
}

#[test]
fn extreme_parameters_whose_static_loads_overflow_are_refused_at_initialization() {
    let mut m = instantiate();
    set(&mut m, "body.m", 1e308).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    let e = m.exit_initialization(&log()).unwrap_err();
    assert!(e.starts_with("init.equilibrium = true: the static wheel loads from body.m = 1e308,"), "{e}");
    assert!(e.contains("too large to represent"), "{e}");
    assert!(try_get(&m, "body.z").unwrap_err().contains("too large to represent"));
    assert!(try_get(&m, "front.axle.Fz0").unwrap_err().contains("front.axle.Fz0 = inf"));
    // Road heights whose sum overflows the body's height.
    let mut m = instantiate();
    set(&mut m, "front.road.z0", 1e308).unwrap();
    set(&mut m, "rear.road.z0", 1e308).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    let e = m.exit_initialization(&log()).unwrap_err();
    assert!(
        e.starts_with("init.equilibrium = true: the equilibrium on front.road.z0 = 1e308, rear.road.z0 = 1e308"),
        "{e}"
    );
    assert!(m.car().is_none());
}

#[test]
fn fmu_states_round_trip_bitwise() {
    let guid = half_car_fmu::guid();
    let mut m = instantiate();
    set(&mut m, "front.road.z0", 0.01).unwrap();
    set(&mut m, "rear.tire.static_deflection", 0.009).unwrap();
    initialized(&mut m);
    let h = 1e-4;
    for k in 0..50 {
        drive(&mut m, k, h);
    }
    let bytes = snapshot::serialize(FmiState::StepComplete, &m, guid).unwrap();
    let run = |m: &mut HalfCarModel| -> Vec<Vec<(String, f64)>> {
        (50..100)
            .map(|k| {
                drive(m, k, h);
                outputs(m)
            })
            .collect()
    };
    let saved = m.clone();
    let first = run(&mut m);
    let (state, mut restored) = snapshot::deserialize(&bytes, guid, &instantiate()).unwrap();
    assert_eq!(state, FmiState::StepComplete);
    assert_eq!(get(&restored, "front.road.z0"), 0.01);
    assert_eq!(get(&restored, "rear.tire.static_deflection"), 0.009);
    assert_eq!(restored.car().unwrap().state(), saved.car().unwrap().state());
    assert_eq!(run(&mut restored), first, "after a serialized round trip");
    // A state of an initialized model that claims to be from before initialization is refused.
    let e = snapshot::deserialize(
        &snapshot::serialize(FmiState::InitializationMode, &m, guid).unwrap(),
        guid,
        &instantiate(),
    )
    .unwrap_err();
    assert!(e.contains("inconsistent"), "{e}");
}
