//! The road tire's step path (fmi2SetReal of the 7 inputs, fmi2DoStep, fmi2GetReal through the
//! exported C functions) allocates nothing once warmed up, on the cleat: a counting global
//! allocator sees zero allocations, with the spin held and with a new spin every step (which
//! rebuilds the ring's propagator and the patch's influence matrices in their storage).

mod support;

use fmu_kit::testing::allocations::{CountingAllocator, start_counting, stop_counting};
use ref_tire_road::exports::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use support::*;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Allocations over `steps` steps of 1 ms rolling over roads/cleat.csv (from x = 0.7 m at
/// 17 m/s: the cleat at 1.0-1.3 m is in the patch from about step 10 to 40), after `warm_up`
/// steps; `omega(k)` is the spin at step k. Returns them with the peak contact.Fz.
fn allocations_over_the_cleat(warm_up: usize, steps: usize, omega: impl Fn(usize) -> f64) -> (usize, f64) {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_string("road.file", &road("cleat.csv")), OK);
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[0.7, 0.266, 17.0, omega(0)]), OK);
    fmu.initialize();
    let names = ["hub.x", "hub.z", "hub.vx", "hub.vz", "hub.ax", "hub.az", "omega"];
    let inputs: Vec<u32> = names.iter().map(|n| RoadFmu::vr(n)).collect();
    let names = ["axle.Fx", "axle.Fz", "axle.My", "contact.Fz", "contact.x", "road.z", "ring.w[1]", "ring.w[72]"];
    let outputs: Vec<u32> = names.iter().map(|n| RoadFmu::vr(n)).collect();
    let mut values = vec![0.0; outputs.len()];
    let mut peak = 0.0f64;
    for k in 0..warm_up + steps {
        if k == warm_up {
            start_counting();
        }
        let t = k as f64 * 1e-3;
        let x = [0.7 + 17.0 * t, 0.266, 17.0, 0.0, 0.0, 0.0, omega(k)];
        // SAFETY: live component, arrays of the stated lengths.
        unsafe {
            assert_eq!(fmi2SetReal(fmu.c, inputs.as_ptr(), inputs.len(), x.as_ptr()), OK);
            assert_eq!(fmi2DoStep(fmu.c, t, 1e-3, 1), OK);
            assert_eq!(fmi2GetReal(fmu.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), OK);
        }
        peak = peak.max(values[3]);
    }
    (stop_counting(), peak)
}

#[test]
fn stepping_over_the_cleat_and_reading_outputs_allocates_nothing() {
    // One warm-up step: the process-wide variable table and the influence matrices are built
    // on the first.
    let (allocations, peak) = allocations_over_the_cleat(1, 60, |_| 60.0);
    // The cleat is felt: above the flat road's 4 kN.
    assert!(peak > 5e3, "contact.Fz peaks at {peak} N");
    assert_eq!(allocations, 0);
}

#[test]
fn a_new_spin_every_step_allocates_nothing() {
    let (allocations, peak) = allocations_over_the_cleat(1, 60, |k| 60.0 + 0.25 * k as f64);
    assert!(peak > 5e3, "contact.Fz peaks at {peak} N");
    assert_eq!(allocations, 0);
}
