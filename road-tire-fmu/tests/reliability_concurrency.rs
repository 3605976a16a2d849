//! Concurrency: 24 road-tire instances stepping in 4 threads give bitwise the same results as
//! the same instances stepped one after another.
//!
//! The instances differ in road file (every example of roads/ and the flat road), mode count,
//! contact points, substep, tread stiffness, propagator, speed, hub height and communication
//! step; their hub bobs along the run, and midway each one takes an FMU state, serializes it and
//! restores the deserialized copy (which reads its road file again). All share one instance name.
//! The comparison is on the bits of every output after every step.

mod support;

use fmu_kit::testing::threads;
use support::*;

const INSTANCES: usize = 24;
const THREADS: usize = 4;
const STEPS: usize = 120;

const ROADS: [&str; 8] =
    ["", "cleat.csv", "plank.rdf", "pot_hole.rdf", "ramp.rdf", "roof.rdf", "sine.rdf", "poly_line.rdf"];

/// The parameters and inputs of instance `i`: a deterministic spread over their ranges.
struct Case {
    road: String,
    modes: i32,
    points: i32,
    substep: f64,
    tread_k: f64,
    propagator: i32,
    omega: f64,
    hub_x: f64,
    hub_z: f64,
    h: f64,
}

fn case(i: usize) -> Case {
    let f = i as f64;
    let omega = 20.0 + 5.0 * f;
    Case {
        road: match ROADS[i % ROADS.len()] {
            "" => String::new(),
            name => road(name),
        },
        modes: [10, 20, 30][i % 3],
        points: [11, 21, 31, 41][i % 4],
        substep: [2.5e-4, 5e-4, 1e-4][i / 8 % 3],
        tread_k: 2e6 + 1e5 * f,
        propagator: 1 + (i / 2 % 2) as i32,
        omega,
        // Rolling onto each road's feature, which starts at x = 1 m or so.
        hub_x: 0.8 + 0.01 * f,
        hub_z: 0.262 + 0.0005 * f,
        h: [1e-3, 5e-4][i % 2],
    }
}

/// An instance with its case set, initialized, and its running time.
struct Run {
    fmu: RoadFmu,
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
        let fmu = RoadFmu::try_new("road", false).expect("instantiate");
        assert_eq!(fmu.set_string("road.file", &case.road), OK, "{}", last_message());
        assert_eq!(fmu.set_integer("modes", case.modes), OK);
        assert_eq!(fmu.set_integer("contact.points", case.points), OK);
        assert_eq!(fmu.set_integer("propagator", case.propagator), OK);
        assert_eq!(fmu.set_real("contact.h", case.substep), OK);
        assert_eq!(fmu.set_real("tread.k", case.tread_k), OK);
        let speed = case.omega * 0.28;
        assert_eq!(
            fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[case.hub_x, case.hub_z, speed, case.omega]),
            OK
        );
        fmu.initialize();
        take_messages();
        Run { fmu, case, t: 0.0, hash: threads::EMPTY_FOLD, steps: 0 }
    }
}

impl threads::Run for Run {
    /// One step, the hub bobbing by a millimetre.
    fn step(&mut self) {
        let s = (self.steps as f64 * 0.21).sin();
        let x = self.case.hub_x + self.case.omega * 0.28 * self.t;
        assert_eq!(self.fmu.set_reals(&["hub.x", "hub.z", "hub.vz"], &[x, self.case.hub_z + 1e-3 * s, 0.05 * s]), OK);
        if self.steps == STEPS / 2 {
            // Snapshot, serialize, restore the deserialized copy: the run continues unchanged.
            let state = self.fmu.get_state();
            let bytes = self.fmu.serialize(state);
            let copy = self.fmu.deserialize(&bytes).expect("deserialize");
            assert_eq!(self.fmu.set_state(copy), OK);
            assert_eq!(self.fmu.free_state(copy), OK);
            assert_eq!(self.fmu.free_state(state), OK);
        }
        let status = self.fmu.do_step(self.t, self.case.h);
        // Two warnings, each once, at the first steps: a hub that travels further in a substep
        // than the points are apart (41 points at 21 m/s in substeps of 0.5 ms), and the bobbing
        // hub.z, which moves faster than its hub.vz says.
        let expected = |m: &str| m.contains("the hub travels") || m.contains("the hub jumps");
        let warned = status == WARNING && self.steps < 2 && expected(&last_message());
        assert!(status == OK || warned, "step {}: {status}: {}", self.steps, last_message());
        self.t += self.case.h;
        self.steps += 1;
        self.hash = threads::fold(self.hash, output_bits(&self.fmu));
        take_messages();
    }

    /// The final outputs, bit for bit, and the fold of all of them.
    fn result(&self) -> (Vec<u64>, u64) {
        (output_bits(&self.fmu), self.hash)
    }
}

#[test]
fn road_tires_in_four_threads_match_the_sequential_run_bitwise() {
    threads::assert_threads_match_sequential(INSTANCES, THREADS, STEPS, Run::new);
}
