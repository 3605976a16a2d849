//! The tire and the quarter car as two packaged FMUs (target/fmu/ref_tire.fmu and
//! target/fmu/quarter_car.fmu, loaded with the `fmi` crate, an independent importer) under a small
//! master that exchanges in dependency order: the tire's outputs first (no direct feedthrough),
//! then the quarter car's (contact.Fz and hub.az depend directly on its inputs), then both step.
//! It must reproduce the in-process co-simulation of cosim_support (RingTire and QuarterCar called
//! directly, the same order and step) to rounding: the same code behind the C ABI.
//! `scripts/test.sh` builds both FMUs before the tests.

use ref_validation::quarter_car_system;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;
use quarter_car::RoadProfile;
use quarter_car_system::{CoSim, Setup, Start};
use ref_ring::{Inputs, PropagatorKind, RingTire, TireParameters};
use std::path::Path;

/// An FMU instance with its value references by name (from the FMU's own modelDescription).
struct Slave {
    import: Fmi2Import,
    fmu: InstanceCS,
}

impl Slave {
    fn import(file: &str) -> Fmi2Import {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu").join(file);
        assert!(
            path.exists(),
            "{} is missing: run `cargo run --release -p fmu-build` and `cargo run --release -p fmu-build -- --model \
             quarter-car` first",
            path.display()
        );
        fmi::import::from_path(&path).expect("import the FMU")
    }

    fn load(file: &str, name: &str) -> Slave {
        let import = Slave::import(file);
        let fmu = import.instantiate_cs(name, false, true).expect("instantiate");
        Slave { import, fmu }
    }

    fn vr(&self, name: &str) -> u32 {
        let md = self.import.model_description();
        md.get_model_variables()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    }

    fn vrs<const N: usize>(&self, names: [&str; N]) -> [u32; N] {
        names.map(|n| self.vr(n))
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) {
        Common::set_real(&mut self.fmu, vrs, values).expect("fmi2SetReal");
    }

    fn get_reals<const N: usize>(&mut self, vrs: &[u32; N]) -> [f64; N] {
        let mut values = [f64::NAN; N];
        Common::get_real(&mut self.fmu, vrs, &mut values).expect("fmi2GetReal");
        values
    }
}

/// Sampled at every communication point after the exchange.
#[derive(Debug, Default)]
struct Samples {
    names: [&'static str; 7],
    values: Vec<[f64; 7]>,
}

const SIGNALS: [&str; 7] = ["hub.z", "hub.az", "body.z", "axle.Fz", "contact.Fz", "contact.w", "contact.penetration"];

/// The dependency-ordered master over the two FMUs, `steps` steps of h on `setup`'s road from the
/// equilibrium (the init.equilibrium scheme of docs/cosimulation.md, connections propagated once
/// in Initialization Mode).
fn run_fmus(setup: &Setup, h: f64, steps: usize) -> Samples {
    let mut tire = Slave::load("ref_tire.fmu", "tire");
    let mut car = Slave::load("quarter_car.fmu", "car");
    for s in [&mut tire, &mut car] {
        Common::setup_experiment(&mut s.fmu, None, 0.0, None).unwrap();
    }
    // The tire: gravity (the quarter car's), the exact propagator, at equilibrium.
    let [gravity, propagator, equilibrium] = tire.vrs(["gravity", "propagator", "init.equilibrium"]);
    tire.set_reals(&[gravity], &[setup.car.gravity]);
    Common::set_integer(&mut tire.fmu, &[propagator], &[2]).unwrap();
    Common::set_boolean(&mut tire.fmu, &[equilibrium], &[1]).unwrap();
    // The quarter car on the cleat (its other parameters are the defaults of `setup`).
    assert_eq!(
        setup.car,
        quarter_car::QuarterCarParameters { road: RoadProfile::default_cleat(), ..Default::default() }
    );
    let profile = car.vr("road.profile");
    Common::set_integer(&mut car.fmu, &[profile], &[2]).unwrap();
    for s in [&mut tire, &mut car] {
        Common::enter_initialization_mode(&mut s.fmu).unwrap();
    }
    let tire_out = tire.vrs(["axle.Fz", "contact.w", "contact.dw"]);
    let car_in = car.vrs(["axle.Fz", "contact.w", "contact.dw"]);
    let car_out = car.vrs(["hub.az", "contact.Fz", "wheel.omega", "hub.z", "body.z", "contact.penetration"]);
    let tire_in = tire.vrs(["hub.az", "contact.Fz", "omega"]);
    let [contact_fz0] = car.get_reals(&car.vrs(["contact.Fz0"]));
    // Initialization: the tire's contact.Fz start is the quarter car's contact.Fz0; its hub.az
    // and omega come from the quarter car, whose outputs in Initialization Mode depend on none of
    // its inputs; the tire's equilibrium then goes to the quarter car.
    let [hub_az, _, omega, ..] = car.get_reals(&car_out);
    tire.set_reals(&tire_in, &[hub_az, contact_fz0, omega]);
    let t = tire.get_reals(&tire_out);
    car.set_reals(&car_in, &t);
    for s in [&mut tire, &mut car] {
        Common::exit_initialization_mode(&mut s.fmu).unwrap();
    }
    let mut samples = Samples { names: SIGNALS, values: Vec::new() };
    let mut time = 0.0;
    for k in 0..=steps {
        let [axle_fz, contact_w, contact_dw] = tire.get_reals(&tire_out);
        car.set_reals(&car_in, &[axle_fz, contact_w, contact_dw]);
        let [hub_az, contact_fz, omega, hub_z, body_z, penetration] = car.get_reals(&car_out);
        tire.set_reals(&tire_in, &[hub_az, contact_fz, omega]);
        samples.values.push([hub_z, hub_az, body_z, axle_fz, contact_fz, contact_w, penetration]);
        if k < steps {
            for s in [&tire, &car] {
                CoSimulation::do_step(&s.fmu, time, h, true).unwrap();
            }
            time += h;
        }
    }
    for s in [&mut tire, &mut car] {
        Common::terminate(&mut s.fmu).unwrap();
    }
    samples
}

#[test]
fn two_packaged_fmus_reproduce_the_in_process_cosimulation_on_the_cleat() {
    let setup = Setup::default_on(RoadProfile::default_cleat());
    // 0.26 s at the recommended step: the bump (58 to 76 ms) and three wheel-hop periods after it.
    let (h, steps) = (1e-4, 2600);
    let fmus = run_fmus(&setup, h, steps);
    let reference = CoSim::new(&setup, PropagatorKind::FullDamping, Start::Equilibrium).run(h, steps, 1).unwrap();
    let columns: [&Vec<f64>; 7] = [
        &reference.hub_z,
        &reference.hub_az,
        &reference.body_z,
        &reference.axle_fz,
        &reference.contact_fz,
        &reference.contact_w,
        &reference.penetration,
    ];
    assert_eq!(fmus.values.len(), steps + 1);
    for (i, (name, column)) in fmus.names.iter().zip(columns).enumerate() {
        assert_eq!(column.len(), steps + 1);
        // Relative to the signal's size over the run (hub.az passes through 0).
        let scale = column.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = fmus.values.iter().zip(column).map(|(f, r)| (f[i] - r).abs()).fold(0.0f64, f64::max);
        println!("{name:>20}: max |FMUs - in process| = {worst:.3e} ({:.3e} of {scale:.4e})", worst / scale);
        assert!(worst <= 1e-12 * scale, "{name}: {worst:e} of {scale:e}");
    }
    // The run is not trivial: the bump moves the contact force by more than half the static load.
    let fz = &reference.contact_fz;
    let swing = fz.iter().fold(0.0f64, |m, v| m.max((v - fz[0]).abs()));
    assert!(swing > 0.5 * setup.car.static_contact_force(), "{swing}");
}

#[test]
fn quarter_car_input_start_values_are_the_default_static_ones() {
    // axle.Fz: (m_s + m_h) g. contact.w: the default tire's static contact.w under the default
    // quarter car with the exact propagator (what docs/cosimulation.md recommends), so that a
    // master that does not propagate contact.w in initialization places the car right.
    let (axle_fz_start, contact_w_start) = (quarter_car_start("axle.Fz"), quarter_car_start("contact.w"));
    let car = quarter_car::QuarterCarParameters::default();
    assert!((axle_fz_start - car.static_axle_force()).abs() < 1e-9, "{axle_fz_start}");
    let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    let inputs =
        Inputs { omega: car.omega, contact_fz: car.static_contact_force(), hub_az: car.gravity, ..Default::default() };
    tire.set_inputs(inputs).unwrap();
    tire.set_at_equilibrium().unwrap();
    let w = tire.contact_deformation().w;
    println!("static contact.w = {w:e} m, start value {contact_w_start:e} m");
    assert!((contact_w_start - w).abs() < 1e-9, "start {contact_w_start} vs the tire's {w}");
    assert!((tire.axle_load().fz - car.static_axle_force()).abs() < 1e-6 * car.static_axle_force());
}

/// The start value of a Real variable of the quarter car FMU, from its packed modelDescription.xml
/// (this crate cannot link quarter-car-fmu: its fmi2 symbols would clash with ref_tire's).
fn quarter_car_start(name: &str) -> f64 {
    let import = Slave::import("quarter_car.fmu");
    let variable = import.model_description().get_model_variables().find(|v| v.name == name);
    match variable.map(|v| &v.elem) {
        Some(ScalarVariableElement::Real(real)) => real.start.unwrap_or_else(|| panic!("{name} has no start value")),
        other => panic!("{name} is not a Real variable of quarter_car.fmu: {other:?}"),
    }
}
