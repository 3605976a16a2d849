//! The step path (fmi2SetReal, fmi2DoStep, fmi2GetReal through the C ABI) allocates nothing once
//! the propagator is built, nor when a new wheel speed or step size rebuilds it: a counting global
//! allocator sees zero allocations.

mod fmi_support;

use fmi_support::*;
use fmu_kit::testing::allocations::{CountingAllocator, start_counting, stop_counting};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn stepping_and_reading_outputs_allocates_nothing() {
    let fmu = Fmu::new();
    fmu.initialize();
    let outputs: Vec<u32> = SCALAR_OUTPUTS.iter().chain(["ring.w[1]", "ring.w[72]"].iter()).map(|n| vr(n)).collect();
    let inputs = [vr("contact.Fz"), vr("contact.Fx"), vr("hub.az")];
    let mut values = vec![0.0; outputs.len()];
    let mut t = fmu.run(0.0, 1e-4, 2);
    // The first pass builds the process-wide variable table (once); count from the second.
    for k in 0..1001 {
        if k == 1 {
            start_counting();
        }
        let load = [1e4 + k as f64, 10.0, 0.5];
        // SAFETY: live component, arrays of the stated lengths.
        unsafe {
            assert_eq!(ref_tire::fmi::exports::fmi2SetReal(fmu.c, inputs.as_ptr(), 3, load.as_ptr()), OK);
            assert_eq!(ref_tire::fmi::exports::fmi2DoStep(fmu.c, t, 1e-4, 1), OK);
            assert_eq!(
                ref_tire::fmi::exports::fmi2GetReal(fmu.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                OK
            );
        }
        t += 1e-4;
    }
    assert_eq!(stop_counting(), 0);
}

#[test]
fn rebuilding_for_a_new_speed_or_step_allocates_nothing() {
    // An accelerating wheel: omega changes on every step (new modal models, eigencoordinates and
    // step table), and the step size alternates (new step table).
    let fmu = Fmu::new();
    fmu.initialize();
    let outputs: Vec<u32> = SCALAR_OUTPUTS.iter().map(|n| vr(n)).collect();
    let inputs = [vr("omega"), vr("contact.Fz")];
    let mut values = vec![0.0; outputs.len()];
    let mut t = fmu.run(0.0, 1e-4, 2);
    for k in 0..201 {
        if k == 1 {
            start_counting();
        }
        let h = if k % 2 == 0 { 1e-4 } else { 2e-4 };
        let load = [200.0 + 0.5 * k as f64, 1e4];
        // SAFETY: live component, arrays of the stated lengths.
        unsafe {
            assert_eq!(ref_tire::fmi::exports::fmi2SetReal(fmu.c, inputs.as_ptr(), 2, load.as_ptr()), OK);
            assert_eq!(ref_tire::fmi::exports::fmi2DoStep(fmu.c, t, h, 1), OK);
            assert_eq!(
                ref_tire::fmi::exports::fmi2GetReal(fmu.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                OK
            );
        }
        t += h;
    }
    let allocations = stop_counting();
    assert!(values.iter().all(|v| v.is_finite()));
    assert_eq!(allocations, 0);
}

#[test]
fn point_loads_outputs_at_angles_and_the_influence_allocate_nothing() {
    // The core's path for a road contact: K point loads set every step (held and ramped), a
    // step, w, v, dw at the K angles and the influence matrix, once their storage is sized.
    use ref_ring::{ContactDeformation, Influence, Inputs, PointLoad, PropagatorKind, RingTire, TireParameters};
    let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    tire.set_inputs(Inputs { omega: 150.0, contact_fz: 5e3, ..Default::default() }).unwrap();
    let angles = [-0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2, 1.0];
    let mut loads = [PointLoad::default(); 9];
    let mut at = [ContactDeformation::default(); 9];
    let mut influence = Influence::default();
    for k in 0..201 {
        if k == 1 {
            start_counting();
        }
        for (j, (load, &angle)) in loads.iter_mut().zip(&angles).enumerate() {
            *load = PointLoad::held(angle, 1e3 + (k + j) as f64, 10.0).ramped(if k % 2 == 0 { 1e4 } else { 0.0 }, 0.0);
        }
        tire.set_point_loads(&loads).unwrap();
        tire.step(1e-4).unwrap();
        tire.deformation_at(&angles, &mut at);
        if k % 50 == 0 {
            tire.influence(1e-4, &angles, &mut influence).unwrap();
        }
    }
    let allocations = stop_counting();
    assert!(at[3].w < 0.0, "loaded: {at:?}");
    assert_eq!(allocations, 0);
}
