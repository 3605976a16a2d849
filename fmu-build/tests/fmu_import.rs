//! Loads the packaged target/fmu/ref_tire.fmu through the `fmi` crate (an independent importer)
//! and runs the paper's case. `scripts/test.sh` builds the FMU before the tests.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use ref_ring::{Inputs, PropagatorKind, RingTire, TireParameters};
use ref_tire::variables::variables;
use std::path::Path;

fn vr(name: &str) -> u32 {
    variables().iter().find(|v| v.name == name).unwrap().value_reference
}

#[test]
fn packaged_fmu_runs_the_paper_case_like_the_core() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/ref_tire.fmu");
    assert!(path.exists(), "{} is missing: run `cargo run --release -p fmu-build` first", path.display());
    let import: Fmi2Import = fmi::import::from_path(&path).expect("import the FMU");
    assert_eq!(import.model_description().model_name, "RefTire");
    assert_eq!(import.model_description().guid, ref_tire::model_description::guid());
    let mut fmu = import.instantiate_cs("tire", false, true).expect("instantiate");
    Common::setup_experiment(&mut fmu, None, 0.0, Some(0.05)).unwrap();
    Common::enter_initialization_mode(&mut fmu).unwrap();
    Common::exit_initialization_mode(&mut fmu).unwrap();
    let outputs = [vr("axle.Fz"), vr("axle.Fx"), vr("contact.w")];
    let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
    tire.set_inputs(Inputs::paper_case()).unwrap();
    let h = 1e-4;
    for k in 0..500 {
        CoSimulation::do_step(&fmu, k as f64 * h, h, true).unwrap();
        tire.step(h).unwrap();
        let mut values = [0.0; 3];
        Common::get_real(&mut fmu, &outputs, &mut values).unwrap();
        let (a, c) = (tire.axle_load(), tire.contact_deformation());
        // The same library code behind the C ABI: equal to the last bit.
        assert_eq!(values, [a.fz, a.fx, c.w], "step {k}");
    }
    Common::terminate(&mut fmu).unwrap();
}
