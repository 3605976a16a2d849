//! fmu-kit's FMI conformance suite for the road-mode tire: a loaded tire rolling on the flat
//! road, its hub moving.

use fmu_kit::OK;
use fmu_kit::testing::{Conformance, Fmu};

struct RoadTire;

impl Conformance for RoadTire {
    type Model = ref_tire_road::RoadTireModel;

    fn guid() -> String {
        ref_tire_road::guid().to_owned()
    }

    const STEP: f64 = 1e-3;

    /// 15 mm of deflection at 10 m/s.
    fn prepare(fmu: &Fmu<Self>) {
        assert_eq!(fmu.set_reals(&["hub.z", "hub.vx", "omega"], &[0.27, 10.0, 35.0]), OK);
    }

    /// A hub that bobs by a millimetre.
    fn drive(fmu: &Fmu<Self>, k: usize) {
        let s = (k as f64 * 0.37).sin();
        assert_eq!(fmu.set_reals(&["hub.z", "hub.vz"], &[0.27 + 1e-3 * s, 0.05 * s]), OK);
    }

    /// Extreme but legal parameters or inputs: a value too large for a double is refused, and
    /// so is a start that cannot settle (no damping, above the critical speed, no hub height
    /// that carries init.Fz, or a ring without static stiffness).
    fn output_refusal_expected(message: &str) -> bool {
        message.contains("too large to represent")
            || message.contains("init.equilibrium = true:")
            || message.contains("init.equilibrium = true, init.Fz = ")
            || message.contains("has no static stiffness")
    }

    /// A step of 1 s takes 4000 contact substeps: runs of 64 such steps would take most of the
    /// fuzzer's time.
    const FUZZ_LONGEST_RUN_STEP: f64 = 1e-2;

    /// road.file: the flat road, example roads (by absolute path, and relative to the working
    /// directory, the package's), and files that must be refused: missing, broken in each way
    /// the readers know (tests/roads/), and "text".
    fn fuzz_strings() -> Vec<(String, bool)> {
        let dir = env!("CARGO_MANIFEST_DIR");
        let good = ["", "../roads/cleat.csv", "../roads/plank.rdf", "../roads/sine.rdf", "../roads/pot_hole.rdf"];
        let broken = ["x_not_increasing.csv", "nan.csv", "malformed.rdf", "unknown_road_type.rdf", "missing_units.rdf"];
        let mut strings: Vec<(String, bool)> = good.iter().map(|s| (s.to_string(), false)).collect();
        strings.push((format!("{dir}/../roads/ramp.rdf"), false));
        strings.extend(broken.iter().map(|f| (format!("{dir}/tests/roads/{f}"), true)));
        strings.push(("no_such_road.rdf".to_owned(), true));
        strings.push(("text".to_owned(), true));
        strings
    }
}

fmu_kit::conformance_suite!(RoadTire);
