//! The C ABI path an importer pays per communication step, in a plain loop, for profilers
//! (callgrind instruction counts, `perf`): fmi2SetReal of contact.Fz and contact.Fx, fmi2DoStep
//! of h = 1e-4 s and fmi2GetReal of the six scalar outputs, as `benches/step.rs` times it.
//!
//! ```text
//! cargo run --release --example c_abi_loop -- [modes] [steps]      # default 30 100000
//! valgrind --tool=callgrind target/release/examples/c_abi_loop 30 100000
//! ```
//!
//! Prints the kernel variant (REF_TIRE_KERNEL, docs/performance.md) and the last outputs.

mod loop_common;

use clap::Parser;
use fmi_sys::fmi2::*;
use loop_common::{LOAD_COUNT, LoopArgs, cycled_loads};
use ref_tire::fmi::exports::*;
use ref_tire::variables::variables;

fn main() {
    let LoopArgs { modes, steps } = LoopArgs::parse();
    let modes = i32::try_from(modes).expect("modes: too large");
    let selection = ref_ring::kernel_selection();
    eprintln!("kernel: {:?} ({})", selection.variant, selection.reason);
    let vr = |name: &str| variables().iter().find(|v| v.name == name).unwrap().value_reference;
    let inputs = [vr("contact.Fz"), vr("contact.Fx")];
    let outputs = [vr("axle.Fx"), vr("axle.Fz"), vr("axle.My"), vr("contact.w"), vr("contact.v"), vr("contact.dw")];
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(ref_tire::model_description::guid()).unwrap();
    let mut values = [0.0; 6];
    let loads = cycled_loads();
    // SAFETY: valid strings, callbacks that outlive the instance, value references from the table,
    // arrays of the stated lengths; the instance is freed at the end.
    unsafe {
        let fmu = fmi2Instantiate(
            c"loop".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!fmu.is_null());
        let modes_vr = vr("modes");
        assert_eq!(fmi2SetInteger(fmu, &modes_vr, 1, &modes), fmi2Status_fmi2OK);
        fmi2SetupExperiment(fmu, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(fmu);
        fmi2ExitInitializationMode(fmu);
        let h = 1e-4;
        for k in 0..steps {
            let load = loads[k % LOAD_COUNT];
            let ok = fmi2Status_fmi2OK;
            assert_eq!(fmi2SetReal(fmu, inputs.as_ptr(), 2, load.as_ptr()), ok);
            assert_eq!(fmi2DoStep(fmu, k as f64 * h, h, 1), ok);
            assert_eq!(fmi2GetReal(fmu, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), ok);
        }
        fmi2FreeInstance(fmu);
    }
    println!("modes {modes}, {steps} steps: axle.Fx, axle.Fz, axle.My, contact.w, contact.v, contact.dw = {values:?}");
}
