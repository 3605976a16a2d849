//! What `c_abi_loop` and `step_loop` share: their arguments and the loads they cycle through.

use clap::Parser;

/// The step loop's size.
#[derive(Parser)]
pub struct LoopArgs {
    /// Number of ring modes N.
    #[arg(default_value_t = 30)]
    pub modes: usize,
    /// Steps of h = 1e-4 s to run.
    #[arg(default_value_t = 100_000)]
    pub steps: usize,
}

/// How many loads the loops cycle through.
pub const LOAD_COUNT: usize = 1024;

/// (contact.Fz, contact.Fx) [N] around the paper's 10 kN, one per step, cycled through
/// (computed ahead, out of the profile).
pub fn cycled_loads() -> Vec<[f64; 2]> {
    (0..LOAD_COUNT).map(|k| [1e4 + 2e3 * (0.37 * k as f64).sin(), 5e2 * (0.11 * k as f64).cos()]).collect()
}
