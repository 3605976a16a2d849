//! The step path (fmi2SetReal, fmi2DoStep, fmi2GetReal through the C ABI) allocates nothing once
//! the propagator is built: a counting global allocator sees zero allocations.

mod fmi_support;

use fmi_support::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Only this test's thread is counted: the harness allocates on its own threads.
    static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

// SAFETY: forwards to the system allocator and only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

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
            COUNTING.with(|c| c.set(true));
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
    COUNTING.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::Relaxed), 0);
}
