//! The Rust API's step with the scalar outputs, in a plain loop, for profilers and for timing
//! builds against each other (`benches/step.rs` times the same as `step/scalar_outputs`):
//! set the inputs, step h = 1e-4 s, read the axle load and the contact deformation.
//!
//! ```text
//! cargo run --release --example step_loop -- [modes] [steps]      # default 30 100000
//! ```

use ref_ring::{Inputs, PropagatorKind, RingTire, TireParameters};
use std::hint::black_box;

fn main() {
    let mut args = std::env::args().skip(1);
    let mut number = |name: &str, default: usize| match args.next() {
        None => default,
        Some(text) => text.parse().unwrap_or_else(|_| panic!("{name}: '{text}' is not a whole number")),
    };
    let (modes, steps) = (number("modes", 30), number("steps", 100_000));
    // 1024 loads around the paper's 10 kN, cycled through (computed ahead, out of the profile).
    let loads: Vec<Inputs> = (0..1024)
        .map(|k| Inputs {
            contact_fz: 1e4 + 2e3 * (0.37 * k as f64).sin(),
            contact_fx: 5e2 * (0.11 * k as f64).cos(),
            ..Inputs::paper_case()
        })
        .collect();
    let parameters = TireParameters { modes, ..Default::default() };
    let mut tire = RingTire::new(parameters, PropagatorKind::Perturbation).expect("the default tire");
    let mut last = Default::default();
    for k in 0..steps {
        tire.set_inputs(loads[k % 1024]).expect("finite inputs");
        tire.step(1e-4).expect("a stable step");
        last = black_box((tire.axle_load(), tire.contact_deformation()));
    }
    println!("modes {modes}, {steps} steps: {last:?}");
}
