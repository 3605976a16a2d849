//! The Rust API's step with the scalar outputs, in a plain loop, for profilers and for timing
//! builds against each other (`benches/step.rs` times the same as `step/scalar_outputs`):
//! set the inputs, step h = 1e-4 s, read the axle load and the contact deformation.
//!
//! ```text
//! cargo run --release --example step_loop -- [modes] [steps]      # default 30 100000
//! ```

mod loop_common;

use clap::Parser;
use loop_common::{LOAD_COUNT, LoopArgs, cycled_loads};
use ref_ring::{Inputs, PropagatorKind, RingTire, TireParameters};
use std::hint::black_box;

fn main() {
    let LoopArgs { modes, steps } = LoopArgs::parse();
    let loads: Vec<Inputs> = cycled_loads()
        .into_iter()
        .map(|[contact_fz, contact_fx]| Inputs { contact_fz, contact_fx, ..Inputs::paper_case() })
        .collect();
    let parameters = TireParameters { modes, ..Default::default() };
    let mut tire = RingTire::new(parameters, PropagatorKind::Perturbation).expect("the default tire");
    let mut last = Default::default();
    for k in 0..steps {
        tire.set_inputs(loads[k % LOAD_COUNT]).expect("finite inputs");
        tire.step(1e-4).expect("a stable step");
        last = black_box((tire.axle_load(), tire.contact_deformation()));
    }
    println!("modes {modes}, {steps} steps: {last:?}");
}
