//! Concurrency: 64 instances stepping in 8 threads give bitwise the same results as the
//! same instances stepped one after another.
//!
//! The instances differ in every parameter and input the FMU has (mode count, propagator,
//! damping, speed, loads, hub acceleration, contact angle, equilibrium start, step size); their
//! inputs change along the run, and midway each one takes an FMU state, serializes it and restores
//! the deserialized copy, so that snapshots run concurrently too. All share one instance name, as
//! importers sometimes do. The comparison is on the bits of every output after every step.

mod fmi_support;

use fmi_support::*;
use fmu_kit::testing::threads;

const INSTANCES: usize = 64;
const THREADS: usize = 8;
const STEPS: usize = 300;

/// The parameters and inputs of instance `i`: a deterministic spread over their ranges.
struct Case {
    modes: i32,
    propagator: i32,
    zeta: f64,
    omega: f64,
    fz: f64,
    fx: f64,
    hub_az: f64,
    phi: f64,
    equilibrium: bool,
    h: f64,
}

fn case(i: usize) -> Case {
    let f = i as f64;
    Case {
        modes: [5, 12, 30, 48][i % 4],
        propagator: 1 + (i / 4 % 2) as i32,
        zeta: [0.0, 0.02, 0.1, 0.3][i / 8 % 4],
        omega: 40.0 * f - 600.0,
        fz: 500.0 + 300.0 * f,
        fx: 100.0 * (f - 32.0),
        hub_az: (f % 5.0) - 2.0,
        phi: 0.05 * (f - 32.0),
        equilibrium: i.is_multiple_of(3),
        h: [1e-4, 2.5e-4, 1e-3][i % 3],
    }
}

/// An instance with its case set, initialized, and its running time.
struct Run {
    fmu: Fmu,
    case: Case,
    t: f64,
    /// The bits of every output after every step, folded (FNV-1a).
    hash: u64,
    steps: usize,
}

// SAFETY: an instance holds no thread-local or global state and the FMU needs no thread
// affinity; here each one is used by one thread at a time (moved, never shared).
unsafe impl Send for Run {}

impl Run {
    fn new(i: usize) -> Run {
        let case = case(i);
        let fmu = Fmu::try_new("tire", false).expect("instantiate");
        assert_eq!(fmu.set_integer("modes", case.modes), OK);
        assert_eq!(fmu.set_integer("propagator", case.propagator), OK);
        assert_eq!(fmu.set_real("damping.zeta", case.zeta), OK);
        assert_eq!(fmu.set_real("contact.phi", case.phi), OK);
        assert_eq!(fmu.set_boolean("init.equilibrium", case.equilibrium), OK);
        assert_eq!(fmu.set_real("omega", case.omega), OK);
        assert_eq!(fmu.set_real("contact.Fz", case.fz), OK);
        assert_eq!(fmu.set_real("contact.Fx", case.fx), OK);
        assert_eq!(fmu.setup(0.0), OK);
        assert_eq!(fmu.enter_init(), OK);
        let exit = fmu.exit_init();
        // Above the critical speed: a warning (the damped ones grow, but not to overflow here).
        assert!(exit == OK || exit == WARNING, "instance {i}: {exit}");
        take_messages();
        Run { fmu, case, t: 0.0, hash: threads::EMPTY_FOLD, steps: 0 }
    }
}

impl threads::Run for Run {
    /// One step, with inputs that change along the run.
    fn step(&mut self) {
        let k = self.steps as f64;
        if self.steps % 50 == 25 {
            assert_eq!(self.fmu.set_real("contact.Fz", self.case.fz * (1.0 + 0.1 * (k / 50.0).sin())), OK);
            assert_eq!(self.fmu.set_real("hub.az", self.case.hub_az * (k / 100.0).cos()), OK);
        }
        if self.steps == STEPS / 2 {
            // Snapshot, serialize, restore the deserialized copy: the run continues unchanged.
            let state = self.fmu.get_state();
            let bytes = self.fmu.serialize(state);
            let copy = self.fmu.deserialize(&bytes).expect("deserialize");
            assert_eq!(self.fmu.set_state(copy), OK);
        }
        let status = self.fmu.do_step(self.t, self.case.h);
        assert!(status == OK || status == WARNING, "step {}: {status}: {}", self.steps, last_message());
        self.t += self.case.h;
        self.steps += 1;
        self.hash = threads::fold(self.hash, self.fmu.outputs().expect("outputs").iter().map(|v| v.to_bits()));
        take_messages();
    }

    /// The final outputs, bit for bit, and the fold of all of them.
    fn result(&self) -> (Vec<u64>, u64) {
        (self.fmu.outputs().unwrap().iter().map(|v| v.to_bits()).collect(), self.hash)
    }
}

#[test]
fn instances_in_eight_threads_match_the_sequential_run_bitwise() {
    threads::assert_threads_match_sequential(INSTANCES, THREADS, STEPS, Run::new);
}
