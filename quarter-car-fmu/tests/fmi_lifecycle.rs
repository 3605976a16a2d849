//! The quarter car FMU in process, through the kit's generic fmi2 functions: the conformance suite
//! of fmu_kit::testing (bad input, FMU states, call sequences), and what is its own: the start
//! values, its feedthrough, the init.equilibrium scheme of docs/cosimulation.md.

use fmu_kit::exports::fmi2GetReal;
use fmu_kit::log_capture::take_text as messages;
use fmu_kit::testing::{Conformance, ERROR, OK};
use quarter_car::{QuarterCarParameters, RoadProfile};
use quarter_car_fmu::description::{Binding, INFO, UNITS, variables};

struct QuarterCar;

impl Conformance for QuarterCar {
    type Model = quarter_car_fmu::QuarterCarModel;

    fn guid() -> String {
        quarter_car_fmu::guid().to_owned()
    }

    /// On the cosine bump, so that the road moves under the car during the suite's runs.
    fn prepare(fmu: &Fmu) {
        assert_eq!(fmu.set_integer("road.profile", 2), OK);
        assert_eq!(fmu.set_real("road.start", 0.0), OK);
    }

    /// Extreme but legal parameters or inputs: a value too large for a double is refused.
    fn output_refusal_expected(message: &str) -> bool {
        message.contains("too large to represent")
    }

    /// Some varying inputs, as a tire would give.
    fn drive(fmu: &Fmu, k: usize) {
        let s = (k as f64 * 0.37).sin();
        let inputs = [3300.0 + 50.0 * s, -0.0095 + 1e-4 * s, 0.02 * s];
        assert_eq!(fmu.set_reals(&["axle.Fz", "contact.w", "contact.dw"], &inputs), OK);
    }
}

fmu_kit::conformance_suite!(QuarterCar);

type Fmu = fmu_kit::testing::Fmu<QuarterCar>;

fn vr(name: &str) -> u32 {
    Fmu::vr(name)
}

/// An instance given `guid`, if accepted.
fn try_with_guid(guid: &str) -> Option<Fmu> {
    Fmu::instantiate("car", guid, None, true)
}

/// Every Real variable, in value-reference order.
fn get_all_reals(fmu: &Fmu) -> Vec<f64> {
    let vrs: Vec<u32> = variables()
        .iter()
        .filter(|v| matches!(v.kind, fmu_kit::Kind::Real { .. }))
        .map(|v| v.value_reference)
        .collect();
    fmu.try_get_reals_by_vr(&vrs).expect("fmi2GetReal")
}

#[test]
fn the_table_is_valid_and_its_start_values_are_the_physics_defaults() {
    fmu_kit::table::check_table(&variables(), UNITS).unwrap();
    // The package fields of description.rs are literals: they must match Cargo.toml.
    assert_eq!(INFO.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(INFO.package, env!("CARGO_PKG_NAME"));
    assert_eq!(INFO.license, env!("CARGO_PKG_LICENSE"));
    let fmu = Fmu::new();
    assert_eq!(fmu.enter_init(), OK);
    let d = QuarterCarParameters::default();
    let expected = [
        ("body.m", d.body_mass),
        ("hub.m", d.hub_mass),
        ("ring.m", d.ring_mass),
        ("ring.r", d.radius),
        ("suspension.k", d.suspension_stiffness),
        ("suspension.c", d.suspension_damping),
        ("suspension.l0", d.suspension_length),
        ("gravity", d.gravity),
        ("omega", d.omega),
        ("contact.k", d.contact_stiffness),
        ("contact.c", d.contact_damping),
        ("road.height", d.road.height),
        ("road.length", d.road.length),
        ("road.start", d.road.start),
        ("contact.Fz0", d.static_contact_force()),
        ("axle.Fz0", d.static_axle_force()),
        ("axle.Fz", d.static_axle_force()),
        ("wheel.omega", d.omega),
    ];
    for (name, value) in expected {
        assert_eq!(fmu.get_real(name), value, "{name}");
        let var = variables().into_iter().find(|v| v.name == name).unwrap();
        if let fmu_kit::Kind::Real { start: Some(start), .. } = var.kind {
            assert_eq!(start, value, "start value of {name}");
        }
    }
    assert_eq!(d.road, RoadProfile { kind: quarter_car::ProfileKind::Flat, ..RoadProfile::default_cleat() });
    // Every binding appears once.
    let vars = variables();
    for (i, v) in vars.iter().enumerate() {
        assert!(vars[..i].iter().all(|o| o.binding != v.binding), "{:?} twice", v.binding);
    }
    assert!(vars.iter().any(|v| v.binding == Binding::WheelOmega));
}

#[test]
fn a_foreign_guid_is_refused() {
    assert!(try_with_guid("{00000000-0000-0000-0000-000000000001}").is_none());
    let log = messages();
    assert!(log.contains("is not this FMU's") && log.contains(quarter_car_fmu::guid()), "{log}");
    // The tire's GUID too.
    assert!(try_with_guid("{5228ce05-0000-0000-0000-000000000000}").is_none());
}

#[test]
fn non_finite_values_are_refused_naming_the_variable() {
    let fmu = Fmu::new();
    fmu.initialize();
    assert_eq!(fmu.set_real("contact.w", f64::NAN), ERROR);
    let log = messages();
    assert!(log.contains("contact.w = NaN is not finite"), "{log}");
    assert_eq!(fmu.set_real("axle.Fz", f64::INFINITY), ERROR);
    assert!(messages().contains("axle.Fz = inf"));
    // A multi-value set that fails keeps none of its values.
    assert_eq!(fmu.set_reals(&["contact.dw", "contact.w"], &[1.0, f64::NEG_INFINITY]), ERROR);
    assert_eq!(fmu.get_real("contact.dw"), 0.0);
    assert_eq!(fmu.get_real("contact.w"), quarter_car_fmu::description::CONTACT_W_START);
}

#[test]
fn bad_parameters_are_refused_with_the_physics_message() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("hub.m", 0.0), ERROR);
    let log = messages();
    assert!(
        log.contains("parameter hub.m = 0 is not allowed: it must be finite and > 0; the value was not set"),
        "{log}"
    );
    assert_eq!(fmu.set_real("road.length", -0.1), ERROR);
    assert!(messages().contains("road.length = -0.1"));
    assert_eq!(fmu.set_real("gravity", -9.81), ERROR);
    assert!(messages().contains("gravity = -9.81"));
    assert_eq!(fmu.set_integer("road.profile", 5), ERROR);
    assert!(messages().contains("road.profile = 5 is out of range"));
    assert_eq!(fmu.set_real("contact.Fz0", 1.0), ERROR);
    assert!(messages().contains("contact.Fz0 is an calculatedParameter and cannot be set"));
    assert_eq!(fmu.set_real("hub.z", 1.0), ERROR);
    // Good values are kept.
    assert_eq!(fmu.set_real("hub.m", 40.0), OK);
    assert_eq!(fmu.set_integer("road.profile", 2), OK);
    fmu.initialize();
    assert_eq!(fmu.get_real("axle.Fz0"), 340.0 * 9.81);
    // Fixed parameters only before the end of initialization.
    assert_eq!(fmu.set_real("body.m", 310.0), ERROR);
    assert!(messages().contains("body.m is a fixed parameter and cannot be set after initialization"));
    assert_eq!(fmu.set_boolean("init.equilibrium", false), ERROR);
    assert_eq!(fmu.get_real("body.m"), 300.0);
}

#[test]
fn calls_out_of_order_are_refused() {
    let fmu = Fmu::new();
    assert_eq!(fmu.do_step(0.0, 1e-4), ERROR);
    assert!(messages().contains("fmi2DoStep is not allowed in state instantiated"));
    assert_eq!(fmu.exit_init(), ERROR);
    let (r, mut v) = (vr("hub.z"), 0.0);
    // SAFETY: live component, one element.
    assert_eq!(unsafe { fmi2GetReal::<quarter_car_fmu::QuarterCarModel>(fmu.c, &r, 1, &mut v) }, ERROR);
    fmu.initialize();
    assert_eq!(fmu.enter_init(), ERROR);
    assert_eq!(fmu.setup(0.0), ERROR);
    // A gap in time.
    assert_eq!(fmu.do_step(0.0, 1e-4), OK);
    assert_eq!(fmu.do_step(2e-4, 1e-4), ERROR);
    assert!(messages().contains("does not match the FMU time"));
    assert_eq!(fmu.do_step(1e-4, 0.0), ERROR);
    assert_eq!(fmu.do_step(1e-4, 1e-4), OK);
}

#[test]
fn contact_force_and_hub_acceleration_follow_their_inputs_without_a_step() {
    let fmu = Fmu::new();
    fmu.initialize();
    let p = QuarterCarParameters::default();
    // Started at equilibrium for the start contact.w with the start (static) inputs.
    let fz0 = fmu.get_real("contact.Fz0");
    assert!((fmu.get_real("contact.Fz") - fz0).abs() < 1e-8 * fz0);
    assert!(fmu.get_real("hub.az").abs() < 1e-12);
    // The tread 0.1 mm further out: 0.1 mm more penetration, k_c 1e-4 m more force (350 N).
    let w0 = fmu.get_real("contact.w");
    assert_eq!(fmu.set_real("contact.w", w0 + 1e-4), OK);
    let df = fmu.get_real("contact.Fz") - fz0;
    assert!((df - p.contact_stiffness * 1e-4).abs() < 1e-6, "{df}");
    assert!((fmu.get_real("contact.penetration") - (fz0 / p.contact_stiffness + 1e-4)).abs() < 1e-15);
    // Moving out at 0.01 m/s: c_c 0.01 more.
    assert_eq!(fmu.set_real("contact.dw", 0.01), OK);
    let df2 = fmu.get_real("contact.Fz") - fz0;
    assert!((df2 - df - p.contact_damping * 0.01).abs() < 1e-6, "{df2}");
    // 100 N more from the tire: 100 / m_h more hub acceleration; the body does not see it yet.
    assert_eq!(fmu.set_real("axle.Fz", p.static_axle_force() + 100.0), OK);
    assert!((fmu.get_real("hub.az") - 100.0 / p.hub_mass).abs() < 1e-9);
    assert!(fmu.get_real("body.az").abs() < 1e-12);
    // The held axle force accelerates the hub over a step.
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    assert!(fmu.get_real("hub.vz") > 0.9 * 100.0 / p.hub_mass * 1e-3);
    assert!((fmu.get_real("road.x") - p.road_speed() * 1e-3).abs() < 1e-15);
}

#[test]
fn initialization_places_the_car_from_the_input_contact_w() {
    let fmu = Fmu::new();
    // On top of a step (road 10 mm up, level: a sloped road would add c_c slope v to contact.Fz).
    assert_eq!(fmu.set_integer("road.profile", 1), OK);
    assert_eq!(fmu.set_real("road.start", -0.5), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    let p = QuarterCarParameters {
        road: RoadProfile { kind: quarter_car::ProfileKind::Step, start: -0.5, ..RoadProfile::default_cleat() },
        ..Default::default()
    };
    let road0 = p.road.height(0.0);
    assert_eq!(road0, 0.01);
    let fz0 = p.static_contact_force();
    for w in [-0.0095, -0.012] {
        // Any other inputs: in Initialization Mode the outputs are the equilibrium's.
        assert_eq!(fmu.set_reals(&["contact.w", "contact.dw", "axle.Fz"], &[w, 3.0, 100.0]), OK);
        let hub_z = road0 - fz0 / p.contact_stiffness + p.radius + w;
        assert!((fmu.get_real("hub.z") - hub_z).abs() < 1e-15);
        let body_z = hub_z + p.suspension_length - p.body_mass * p.gravity / p.suspension_stiffness;
        assert!((fmu.get_real("body.z") - body_z).abs() < 1e-15);
        assert!((fmu.get_real("contact.Fz") - fz0).abs() < 1e-8 * fz0);
        assert!(fmu.get_real("hub.az").abs() < 1e-12 && fmu.get_real("body.az").abs() < 1e-12);
        assert_eq!(fmu.get_real("road.z"), road0);
    }
    // Placed at exit from the last contact.w; from then on the inputs as set act.
    assert_eq!(fmu.set_reals(&["contact.dw", "axle.Fz"], &[0.0, p.static_axle_force()]), OK);
    assert_eq!(fmu.exit_init(), OK);
    let hub_z = road0 - fz0 / p.contact_stiffness + p.radius - 0.012;
    assert!((fmu.get_real("hub.z") - hub_z).abs() < 1e-15);
    assert!((fmu.get_real("contact.Fz") - fz0).abs() < 1e-8 * fz0);

    // Without init.equilibrium: unloaded, just touching the road.
    let fmu = Fmu::new();
    assert_eq!(fmu.set_boolean("init.equilibrium", false), OK);
    assert_eq!(fmu.set_real("contact.w", 0.0), OK);
    fmu.initialize();
    assert_eq!(fmu.get_real("hub.z"), p.radius);
    assert_eq!(fmu.get_real("body.z"), p.radius + p.suspension_length);
    assert_eq!(fmu.get_real("contact.Fz"), 0.0);
    assert_eq!(fmu.get_real("suspension.F"), 0.0);
}

#[test]
fn fmu_states_round_trip_bitwise() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer("road.profile", 2), OK);
    assert_eq!(fmu.set_real("road.start", 0.0), OK);
    fmu.initialize();
    let h = 1e-4;
    let drive = |k: usize| {
        // Some varying inputs, as a tire would give.
        let s = (k as f64 * 0.37).sin();
        assert_eq!(
            fmu.set_reals(&["axle.Fz", "contact.w", "contact.dw"], &[3300.0 + 50.0 * s, -0.0095 + 1e-4 * s, 0.02 * s]),
            OK
        );
        assert_eq!(fmu.do_step(k as f64 * h, h), OK, "{}", messages());
    };
    for k in 0..50 {
        drive(k);
    }
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let run = |from: usize| -> Vec<Vec<f64>> {
        (from..from + 50)
            .map(|k| {
                drive(k);
                get_all_reals(&fmu)
            })
            .collect()
    };
    let first = run(50);
    assert_eq!(fmu.set_state(state), OK);
    assert_eq!(run(50), first, "after fmi2SetFMUstate");
    let restored = fmu.deserialize(&bytes).expect("deserialize");
    assert_eq!(fmu.set_state(restored), OK);
    assert_eq!(run(50), first, "after a serialized round trip");
    // Into a fresh instance as well.
    let other = Fmu::new();
    let s = other.deserialize(&bytes).expect("deserialize in another instance");
    assert_eq!(other.set_state(s), OK);
    assert_eq!(other.get_real("hub.z"), {
        assert_eq!(fmu.set_state(state), OK);
        fmu.get_real("hub.z")
    });
    assert_eq!(other.free_state(s), OK);
    // Corrupted and foreign bytes are refused.
    let mut flipped = bytes.clone();
    let at = bytes.len() - 3;
    flipped[at] ^= 0x20;
    assert_eq!(fmu.deserialize(&flipped).unwrap_err(), ERROR);
    assert!(messages().contains("checksum"));
    assert_eq!(fmu.deserialize(b"REFTIRE\0 not ours").unwrap_err(), ERROR);
    assert!(messages().contains("is not a quarter-car-fmu FMU state"));
    assert_eq!(fmu.free_state(state), OK);
    assert_eq!(fmu.free_state(restored), OK);
}
