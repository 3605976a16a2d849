//! The communication step does not change the answer (docs/road.md, "The communication step"):
//! the hub rolls at 10 m/s, 20 mm down, plus 5 mm at 8 Hz, its kinematics set only at
//! communication points; runs at H = 1e-3 s and H = 2.5e-4 s agree at their shared points.

mod support;

use std::f64::consts::PI;
use support::*;

const SPEED: f64 = 10.0;
const RADIUS: f64 = 0.285;
const DEFLECTION: f64 = 0.020;
const AMPLITUDE: f64 = 0.005;
const FREQUENCY: f64 = 8.0;
const STOP: f64 = 0.4;

/// The hub's path at time t: (x, z, vx, vz, az).
fn hub(t: f64) -> [f64; 5] {
    let w = 2.0 * PI * FREQUENCY;
    let (s, c) = (w * t).sin_cos();
    let z = RADIUS - DEFLECTION + AMPLITUDE * s;
    [SPEED * t, z, SPEED, AMPLITUDE * w * c, -AMPLITUDE * w * w * s]
}

/// axle.Fz after every step of `h`, from an equilibrium start on `road` (an empty path: flat).
fn run(road: &str, h: f64) -> Vec<f64> {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_string("road.file", road), OK);
    assert_eq!(fmu.set_real("omega", SPEED / RADIUS), OK);
    let names = ["hub.x", "hub.z", "hub.vx", "hub.vz", "hub.az"];
    assert_eq!(fmu.set_reals(&names, &hub(0.0)), OK);
    fmu.initialize();
    let steps = (STOP / h).round() as usize;
    (0..steps)
        .map(|k| {
            let t = k as f64 * h;
            assert_eq!(fmu.set_reals(&names, &hub(t)), OK);
            assert_eq!(fmu.do_step(t, h), OK);
            fmu.get_real("axle.Fz")
        })
        .collect()
}

/// The largest difference at the shared points, relative to the fine run's swing.
fn relative_difference(road: &str) -> f64 {
    let coarse = run(road, 1e-3);
    let fine = run(road, 2.5e-4);
    let swing = fine.iter().cloned().fold(f64::MIN, f64::max) - fine.iter().cloned().fold(f64::MAX, f64::min);
    let largest = coarse.iter().enumerate().map(|(k, fz)| (fz - fine[4 * k + 3]).abs()).fold(0.0, f64::max);
    largest / swing
}

#[test]
fn steps_of_1_ms_and_a_quarter_ms_agree_on_a_flat_road() {
    let difference = relative_difference("");
    eprintln!("flat road: {:.3} % of the swing", 100.0 * difference);
    // Bound: 1 % of the force swing (measured 0.076 %). A hub held over the step instead of moved
    // along its path would be 0.25 mm off at 1 ms, some 2.5 % of the swing.
    assert!(difference < 0.01, "{difference}");
}

#[test]
fn steps_of_1_ms_and_a_quarter_ms_agree_over_a_plank() {
    let difference = relative_difference(&road("plank.rdf"));
    eprintln!("plank: {:.3} % of the swing", 100.0 * difference);
    // Bound over a plank (10 mm, 20 mm long, sharp edges): 2 % of the swing (measured 0.067 %).
    assert!(difference < 0.02, "{difference}");
}
