//! The quarter car FMU in road mode (`contact.mode` = 2: a road-mode tire carries the road),
//! driven through its `FmuModel` implementation: the FMI rules themselves (call sequence, type
//! and range checks of the table) are fmu-kit's and tested there and in tests/fmi_lifecycle.rs.

use fmu_kit::{Causality, FmiState, FmuModel, Logger, snapshot};
use quarter_car::{ContactModel, QuarterCarParameters, RoadProfile};
use quarter_car_fmu::QuarterCarModel;
use quarter_car_fmu::description::{LOG_CATEGORIES, TIRE_STATIC_DEFLECTION_START, variables};

fn log() -> Logger {
    Logger::new(None, std::ptr::null_mut(), "car", false, LOG_CATEGORIES)
}

fn var(name: &str) -> fmu_kit::Variable<quarter_car_fmu::description::Binding> {
    variables().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn get(m: &QuarterCarModel, name: &str) -> f64 {
    let mut value = [f64::NAN];
    m.get_reals(&[var(name).value_reference], &mut value).unwrap_or_else(|e| panic!("{name}: {e}"));
    value[0]
}

fn set(m: &mut QuarterCarModel, name: &str, value: f64) -> Result<(), String> {
    m.set_real(&var(name), value)
}

fn instantiate() -> QuarterCarModel {
    QuarterCarModel::instantiate(quarter_car_fmu::guid(), None, &log()).unwrap()
}

/// An instance in road mode on a 10 mm step (the road 10 mm up at x = 0, level there).
fn road_mode(deflection: f64) -> QuarterCarModel {
    let mut m = instantiate();
    m.set_integer(&var("contact.mode"), 2).unwrap();
    m.set_integer(&var("road.profile"), 1).unwrap();
    set(&mut m, "road.start", -0.5).unwrap();
    set(&mut m, "tire.static_deflection", deflection).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    m
}

#[test]
fn the_default_is_the_point_contact() {
    let m = instantiate();
    assert_eq!(m.get_integer(&var("contact.mode")), Some(1));
    assert_eq!(QuarterCarParameters::default().contact, ContactModel::Point);
    assert_eq!(get(&m, "tire.static_deflection"), TIRE_STATIC_DEFLECTION_START);
    // The new outputs depend on no input; hub.x is road.x.
    for name in ["hub.x", "hub.vx"] {
        let v = var(name);
        assert_eq!((v.causality, v.dependencies), (Causality::Output, None), "{name}");
    }
    assert_eq!(get(&m, "hub.x"), get(&m, "road.x"));
    assert_eq!(get(&m, "hub.vx"), 60.0 * 0.285);
}

#[test]
fn road_mode_starts_on_the_tire_deflection_without_contact_and_holds_still() {
    let deflection = 0.0105;
    let mut m = road_mode(deflection);
    let p = QuarterCarParameters {
        road: RoadProfile { kind: quarter_car::ProfileKind::Step, start: -0.5, ..RoadProfile::default_cleat() },
        ..Default::default()
    };
    let hub_z = p.road.height(0.0) + p.radius - deflection;
    // In Initialization Mode, whatever the inputs: the equilibrium on the tire's deflection.
    for inputs in [[0.0, 0.0, 0.0], [100.0, 0.003, 2.0]] {
        for (name, value) in ["axle.Fz", "contact.w", "contact.dw"].into_iter().zip(inputs) {
            set(&mut m, name, value).unwrap();
        }
        assert_eq!(get(&m, "hub.z"), hub_z);
        let body_z = hub_z + p.suspension_length - p.body_mass * p.gravity / p.suspension_stiffness;
        // Rounding of the 0.6 m sum: 1e-15.
        assert!((get(&m, "body.z") - body_z).abs() < 1e-15);
        assert_eq!((get(&m, "contact.Fz"), get(&m, "contact.penetration")), (0.0, 0.0));
        // Accelerations: rounding of ~3e3 N forces over 30 kg, 1e-12.
        assert!(get(&m, "hub.az").abs() < 1e-12 && get(&m, "body.az").abs() < 1e-12);
        assert_eq!(get(&m, "road.z"), 0.01);
    }
    // The static wheel load for the road tire, and the held static axle force from the tire.
    assert_eq!(get(&m, "contact.Fz0"), p.static_contact_force());
    set(&mut m, "axle.Fz", p.static_axle_force()).unwrap();
    m.exit_initialization(&log()).unwrap();
    assert_eq!(get(&m, "hub.z"), hub_z);
    // One second at H = 1e-4 s with the static axle force: nothing moves (rounding of ~1 m
    // positions over 1e4 exact steps, as the physics' 1e-12 m over 1000 steps).
    let h = 1e-4;
    for k in 0..10_000 {
        m.do_step(k as f64 * h, h, &log()).unwrap();
    }
    assert!((get(&m, "hub.z") - hub_z).abs() < 1e-12, "{}", get(&m, "hub.z") - hub_z);
    assert!(get(&m, "hub.vz").abs() < 1e-11 && get(&m, "hub.az").abs() < 1e-10);
    assert_eq!(get(&m, "contact.Fz"), 0.0);
    // The hub travels at omega r along the road: 17.1 m (rounding of 1e4 additions, 1e-11 m).
    assert!((get(&m, "hub.x") - 17.1).abs() < 1e-11, "{}", get(&m, "hub.x"));
    assert_eq!(get(&m, "hub.vx"), p.road_speed());
}

#[test]
fn road_mode_axle_force_moves_the_hub_and_the_contact_inputs_do_not() {
    let mut m = road_mode(0.0105);
    let p = QuarterCarParameters::default();
    m.exit_initialization(&log()).unwrap();
    // The tread input would be 1 mm into the road with the point contact: no force here.
    set(&mut m, "contact.w", 0.0).unwrap();
    set(&mut m, "contact.dw", 1.0).unwrap();
    assert_eq!(get(&m, "contact.Fz"), 0.0);
    // 100 N more from the tire: 100 / m_h more hub acceleration, directly (rounding 1e-12).
    set(&mut m, "axle.Fz", p.static_axle_force() + 100.0).unwrap();
    assert!((get(&m, "hub.az") - 100.0 / p.hub_mass).abs() < 1e-9);
    m.do_step(0.0, 1e-3, &log()).unwrap();
    assert!(get(&m, "hub.vz") > 0.9 * 100.0 / p.hub_mass * 1e-3);
}

#[test]
fn bad_road_mode_parameters_are_refused_naming_them() {
    let mut m = instantiate();
    let e = m.set_integer(&var("contact.mode"), 3).unwrap_err();
    assert_eq!(
        e,
        "parameter contact.mode = 3 is not allowed: it must be 1 (point contact) or 2 (none: a road-mode tire \
         carries the road); the value was not set"
    );
    let e = set(&mut m, "tire.static_deflection", -1e-3).unwrap_err();
    assert_eq!(
        e,
        "parameter tire.static_deflection = -0.001 is not allowed: it must be finite and >= 0; the value was not set"
    );
    assert_eq!(m.get_integer(&var("contact.mode")), Some(1));
    assert_eq!(get(&m, "tire.static_deflection"), TIRE_STATIC_DEFLECTION_START);
}

#[test]
fn fmu_states_keep_the_mode_and_the_deflection() {
    let mut m = road_mode(0.012);
    m.exit_initialization(&log()).unwrap();
    m.do_step(0.0, 1e-4, &log()).unwrap();
    let bytes = snapshot::serialize(FmiState::StepComplete, &m, quarter_car_fmu::guid()).unwrap();
    let (state, restored) = snapshot::deserialize(&bytes, quarter_car_fmu::guid(), &instantiate()).unwrap();
    assert_eq!(state, FmiState::StepComplete);
    assert_eq!(restored.get_integer(&var("contact.mode")), Some(2));
    assert_eq!(get(&restored, "tire.static_deflection"), 0.012);
    let names: Vec<String> = variables().into_iter().map(|v| v.name).collect();
    let reals = |m: &QuarterCarModel| {
        names
            .iter()
            .filter(|n| matches!(var(n).kind, fmu_kit::Kind::Real { .. }))
            .map(|n| get(m, n))
            .collect::<Vec<_>>()
    };
    assert_eq!(reals(&restored), reals(&m));
}

#[test]
fn extrapolated_axle_force_follows_its_ramp_until_set_and_survives_a_state() {
    let mut m = road_mode(TIRE_STATIC_DEFLECTION_START);
    assert_eq!(m.get_integer(&var("axle.extrapolation")), Some(0));
    let e = m.set_integer(&var("axle.extrapolation"), 2).unwrap_err();
    assert_eq!(
        e,
        "parameter axle.extrapolation = 2 is not allowed: it must be 0 (held) or 1 (extrapolated linearly from the \
         last two values); the value was not set"
    );
    m.set_integer(&var("axle.extrapolation"), 1).unwrap();
    let p = QuarterCarParameters::default();
    let (f0, h) = (p.static_axle_force(), 1e-3);
    set(&mut m, "axle.Fz", f0).unwrap();
    m.exit_initialization(&log()).unwrap();
    // The first step holds f0; then 100 N more: a ramp of 100 N per step.
    m.do_step(0.0, h, &log()).unwrap();
    set(&mut m, "axle.Fz", f0 + 100.0).unwrap();
    let az = get(&m, "hub.az");
    m.do_step(h, h, &log()).unwrap();
    let fs = get(&m, "suspension.F");
    // Not set again: the outputs use the ramp's end, f0 + 200 N (a Jacobi master reads them
    // before it sets the next value); the input reads back as set. Rounding: 1e-12 m/s2.
    let expected = (fs + f0 + 200.0) / p.hub_mass - p.gravity;
    assert!((get(&m, "hub.az") - expected).abs() < 1e-12, "{} vs {expected}", get(&m, "hub.az"));
    assert_eq!(get(&m, "axle.Fz"), f0 + 100.0);
    assert!(get(&m, "hub.az") > az);
    // hub.az_mid leads hub.az by half a step of its rate, here mostly the force's 1e5 N/s / m_h.
    let lead = (get(&m, "hub.az_mid") - get(&m, "hub.az")) / (0.5 * h);
    assert!((lead - 1e5 / p.hub_mass).abs() < 0.1 * 1e5 / p.hub_mass, "{lead}");
    // Set, the value set acts at once.
    set(&mut m, "axle.Fz", f0).unwrap();
    assert!((get(&m, "hub.az") - ((fs + f0) / p.hub_mass - p.gravity)).abs() < 1e-12);
    // A state keeps the ramp: the restored instance steps as the original (bit for bit).
    let bytes = snapshot::serialize(FmiState::StepComplete, &m, quarter_car_fmu::guid()).unwrap();
    let (_, mut restored) = snapshot::deserialize(&bytes, quarter_car_fmu::guid(), &instantiate()).unwrap();
    for model in [&mut m, &mut restored] {
        model.do_step(2.0 * h, h, &log()).unwrap();
        model.do_step(3.0 * h, h, &log()).unwrap();
    }
    assert_eq!(get(&restored, "hub.z"), get(&m, "hub.z"));
    assert_eq!(get(&restored, "hub.az_mid"), get(&m, "hub.az_mid"));
    assert_eq!(restored.get_integer(&var("axle.extrapolation")), Some(1));
}

#[test]
fn from_the_tire_the_hub_stands_at_the_tires_start_height_and_holds_still() {
    // Road mode on the 10 mm step (the car's road 10 mm up where the hub stands), a body 30 %
    // heavier: with init.from_tire the hub is where the tire says (init.hub.z), whatever the car's
    // road and tire.static_deflection, the car is at rest there, and init.Fz is its static axle
    // force for the tire's init.Fz.
    let mut m = instantiate();
    m.set_integer(&var("contact.mode"), 2).unwrap();
    m.set_integer(&var("road.profile"), 1).unwrap();
    set(&mut m, "road.start", -0.5).unwrap();
    set(&mut m, "body.m", 1.3 * QuarterCarParameters::default().body_mass).unwrap();
    assert_eq!(m.get_boolean(&var("init.from_tire")), Some(false));
    m.set_boolean(&var("init.from_tire"), true).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    assert_eq!(get(&m, "init.Fz"), get(&m, "axle.Fz0"));
    let height = 0.2913;
    set(&mut m, "init.hub.z", height).unwrap();
    // hub.z = road.z + ring.r + contact.w: rounding of 0.3 m, 1e-16.
    assert!((get(&m, "hub.z") - height).abs() < 1e-15, "{}", get(&m, "hub.z"));
    let fz0 = get(&m, "axle.Fz0");
    set(&mut m, "axle.Fz", fz0).unwrap();
    m.exit_initialization(&log()).unwrap();
    for k in 0..1000 {
        set(&mut m, "axle.Fz", fz0).unwrap();
        m.do_step(k as f64 * 1e-3, 1e-3, &log()).unwrap();
    }
    // One second on the static force: rounding only (1e-12 m, 1e-10 m/s^2).
    assert!((get(&m, "hub.z") - height).abs() < 1e-12, "{}", get(&m, "hub.z"));
    assert!(get(&m, "body.az").abs() < 1e-10, "{}", get(&m, "body.az"));
    // A saved state keeps the start from the tire.
    let bytes = snapshot::serialize(FmiState::StepComplete, &m, quarter_car_fmu::guid()).unwrap();
    let (_, restored) = snapshot::deserialize(&bytes, quarter_car_fmu::guid(), &instantiate()).unwrap();
    assert_eq!((restored.get_boolean(&var("init.from_tire")), get(&restored, "init.hub.z")), (Some(true), height));
}
