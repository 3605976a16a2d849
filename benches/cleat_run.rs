//! Cost of a communication step of the road-mode tire through the C ABI, as an importer pays it:
//! fmi2SetReal of the 7 inputs, fmi2DoStep, fmi2GetReal of axle.Fx, axle.Fz, axle.My and
//! contact.Fz, called through the exported `extern "C"` functions. The cleat run: roads/cleat.csv
//! (10 mm high, 0.3 m long, from x = 1 m), the hub held at 19 mm below the unloaded radius (4 kN
//! on the flat) rolling at omega = 60 rad/s, H = 1 ms. The cost against N (modes) and against
//! contact.points. The inputs follow a fixed path (nothing random). Results and the machine are
//! recorded in docs/performance.md ("Road mode").

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use fmi_sys::fmi2::*;
use ref_tire_road::exports::*;
use std::ffi::CString;
use std::hint::black_box;

const H: f64 = 1e-3;
const OMEGA: f64 = 60.0;
/// Hub height: 19 mm below the unloaded radius 0.285 m (docs/road.md, statics).
const HUB_Z: f64 = 0.266;
/// Forward speed: omega times a rolling radius a third of the deflection below r.
const SPEED: f64 = OMEGA * (0.285 - 0.019 / 3.0);
/// One pass covers x = 0.6 .. 1.6 m (the patch reaches +-0.1 m, the cleat 1.0 .. 1.3 m): about
/// half of its steps have the cleat in the patch. The passes repeat; the hub goes back to
/// x = 0.6 m between them, on flat road at both ends.
const X_START: f64 = 0.6;
const PASS_STEPS: usize = (1.0 / (SPEED * H)) as usize;

fn vr(name: &str) -> u32 {
    ref_tire_road::table().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

/// The 7 inputs at step k of the repeated pass: hub.x, hub.z, hub.vx, hub.vz, hub.ax, hub.az, omega.
fn pass_inputs() -> Vec<[f64; 7]> {
    (0..PASS_STEPS).map(|k| [X_START + SPEED * H * k as f64, HUB_Z, SPEED, 0.0, 0.0, 0.0, OMEGA]).collect()
}

/// An initialized instance on the cleat with `modes` and `points`, at the start of the pass.
fn instance(modes: i32, points: i32) -> fmi2Component {
    let callbacks = Box::leak(Box::new(fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }));
    let guid = CString::new(ref_tire_road::guid()).unwrap();
    let road = CString::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../roads/cleat.csv")).unwrap();
    let start = pass_inputs()[0];
    let names = ["hub.x", "hub.z", "hub.vx", "hub.vz", "hub.ax", "hub.az", "omega"];
    let inputs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    // SAFETY: valid strings, callbacks that outlive the instance (leaked), value references from
    // the table, arrays of the stated lengths.
    unsafe {
        let fmu = fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
            0,
            0,
        );
        assert!(!fmu.is_null());
        let (modes_vr, points_vr, road_vr) = (vr("modes"), vr("contact.points"), vr("road.file"));
        assert_eq!(fmi2SetInteger(fmu, &modes_vr, 1, &modes), fmi2Status_fmi2OK);
        assert_eq!(fmi2SetInteger(fmu, &points_vr, 1, &points), fmi2Status_fmi2OK);
        assert_eq!(fmi2SetString(fmu, &road_vr, 1, &road.as_ptr()), fmi2Status_fmi2OK);
        assert_eq!(fmi2SetReal(fmu, inputs.as_ptr(), 7, start.as_ptr()), fmi2Status_fmi2OK);
        assert_eq!(fmi2SetupExperiment(fmu, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(fmu), fmi2Status_fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(fmu), fmi2Status_fmi2OK);
        fmu
    }
}

/// Benchmarks one communication step of the cleat run with `modes` and `points` as `id`.
fn bench_step(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: BenchmarkId,
    modes: i32,
    points: i32,
) {
    let path = pass_inputs();
    let inputs: Vec<u32> =
        ["hub.x", "hub.z", "hub.vx", "hub.vz", "hub.ax", "hub.az", "omega"].iter().map(|n| vr(n)).collect();
    let outputs = [vr("axle.Fx"), vr("axle.Fz"), vr("axle.My"), vr("contact.Fz")];
    let fmu = instance(modes, points);
    let (mut t, mut k) = (0.0, 0);
    let mut values = [0.0; 4];
    let step = |t: f64, k: usize, values: &mut [f64; 4]| {
        // SAFETY: live component, arrays of the stated lengths.
        unsafe {
            fmi2SetReal(fmu, inputs.as_ptr(), 7, path[k].as_ptr());
            let status = fmi2DoStep(fmu, t, H, 1);
            fmi2GetReal(fmu, outputs.as_ptr(), 4, values.as_mut_ptr());
            status
        }
    };
    // One pass first: every step is taken, and the cleat is felt (the load rises well above its
    // flat-road 4 kN), so that what is timed is the cleat run.
    let mut peak = 0.0f64;
    for _ in 0..path.len() {
        assert_eq!(step(t, k, &mut values), fmi2Status_fmi2OK);
        peak = peak.max(values[3]);
        k = (k + 1) % path.len();
        t += H;
    }
    assert!(peak > 5e3, "contact.Fz peaks at {peak} N");
    group.bench_function(id, |b| {
        b.iter(|| {
            black_box(step(t, k, &mut values));
            k = (k + 1) % path.len();
            t += H;
            black_box(&values);
        })
    });
    // SAFETY: live component, freed once.
    unsafe { fmi2FreeInstance(fmu) };
}

fn cleat_run(c: &mut Criterion) {
    let mut group = c.benchmark_group("cleat_run");
    // The bar of the speed goal: N = 30, the default contact settings (31 points, contact.h = 2.5e-4 s).
    bench_step(&mut group, BenchmarkId::new("modes", 30), 30, 31);
    for modes in [10, 100] {
        bench_step(&mut group, BenchmarkId::new("modes", modes), modes, 31);
    }
    for points in [11, 61, 121] {
        bench_step(&mut group, BenchmarkId::new("points", points), 30, points);
    }
    group.finish();
}

criterion_group!(benches, cleat_run);
criterion_main!(benches);
