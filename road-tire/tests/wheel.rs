//! The free wheel (docs/road.md, "The wheel"): its spin a state driven by a drive torque and
//! held back by a brake and the tread through the ring.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use road_tire::{ContactParameters, FlatRoad, HubMotion, RingPatch, RoadTire, ShearParameters, WheelParameters};

const GRAVITY: f64 = 9.81;
/// The hub 19 mm below the unloaded radius: 4 kN on the flat road.
const DEFLECTION_4KN: f64 = 0.0190;

type Tire = RoadTire<RingPatch, FlatRoad>;

fn free_wheel(base: ContactParameters) -> Tire {
    let params = ContactParameters {
        shear: ShearParameters { enabled: true, ..Default::default() },
        wheel: WheelParameters { free: true, ..Default::default() },
        ..base
    };
    let mut ring = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    RoadTire::new(RingPatch::new(ring), FlatRoad, params).unwrap()
}

fn radius() -> f64 {
    TireParameters::default().radius
}

/// The tire settled rolling free at `speed` (omega = speed / r), the hub at the 4 kN height.
fn rolling(base: ContactParameters, speed: f64) -> Tire {
    let mut t = free_wheel(base);
    t.set_omega(speed / radius()).unwrap();
    t.set_hub(HubMotion { z: radius() - DEFLECTION_4KN, vx: speed, ..Default::default() }).unwrap();
    t.settle().unwrap();
    t
}

/// One step of `h` with the hub at `x`, moving at `vx` with the acceleration `ax`.
fn step(t: &mut Tire, (x, vx, ax): (f64, f64, f64), h: f64) {
    t.set_hub(HubMotion { x, z: radius() - DEFLECTION_4KN, vx, ax, ..Default::default() }).unwrap();
    t.step(h).unwrap();
}

#[test]
fn a_free_wheel_without_torque_rolls_without_shear() {
    // Zero torque, no brake, the tread damper off: the wheel keeps rolling at v / r and the road
    // force stays below 2e-3 Fz (what is left is the ring's own damping, whose asymmetric
    // pressure the shear balances).
    let base = ContactParameters { tread_damping: 0.0, ..Default::default() };
    let mut t = rolling(base, 10.0);
    for k in 0..1000 {
        step(&mut t, (10e-3 * k as f64, 10.0, 0.0), 1e-3);
    }
    let o = *t.outputs();
    println!(
        "free rolling: contact.Fx {:.3} N of {:.1} N ({:.2e}), omega r / v - 1 = {:.2e}",
        o.fx,
        o.fz,
        o.fx / o.fz,
        t.omega() * radius() / 10.0 - 1.0
    );
    assert!(o.fx.abs() <= 2e-3 * o.fz, "{} of {}", o.fx, o.fz);
    assert!((t.omega() * radius() / 10.0 - 1.0).abs() < 1e-3, "{}", t.omega());
}

#[test]
fn braked_to_rest_held_and_rolled_backward_without_creep() {
    // From 10 m/s the hub decelerates at 5 m/s^2 to rest in 2 s with a brake of 600 N m, is held
    // 3 s, and is then pulled back at 0.5 m/s^2 with the brake off.
    let mut t = rolling(ContactParameters::default(), 10.0);
    t.set_wheel_torques(0.0, 600.0).unwrap();
    let h = 1e-3;
    let (mut x, mut v) = (0.0, 10.0);
    let mut trace = Vec::new();
    for k in 0..7000 {
        let time = k as f64 * h;
        let a = if time < 2.0 {
            -5.0
        } else if time < 5.0 {
            0.0
        } else {
            -0.5
        };
        if k == 5000 {
            t.set_wheel_torques(0.0, 0.0).unwrap();
        }
        if (2.0..5.0).contains(&time) {
            v = 0.0;
        }
        step(&mut t, (x, v, a), h);
        x += v * h + 0.5 * a * h * h;
        v += a * h;
        let o = t.outputs();
        assert!(o.fx.is_finite() && t.omega().is_finite(), "{time}");
        trace.push((time, t.omega(), o.fx, t.wheel().angle));
    }
    // Braking: the road pushes back, within the friction's bound.
    let (_, _, fx_braking, _) = trace[1000];
    assert!(fx_braking < 0.0 && fx_braking.abs() < 1.0 * 4100.0, "{fx_braking}");
    // At rest (from 0.1 s after the hub stopped): no spin, the angle and the held force steady.
    let held: Vec<_> = trace.iter().filter(|s| (2.1..5.0).contains(&s.0)).collect();
    assert!(held.iter().all(|s| s.1 == 0.0), "the rim turns at rest");
    let (angle, force) = (held[0].3, held[held.len() - 1].2);

    assert!(held.iter().all(|s| s.3 == angle), "the rim creeps");
    // The ring settled 0.6 s after the stop (its slowest mode at zeta 0.1 and 39 Hz: e^-15).
    assert!(held.iter().skip(500).all(|s| (s.2 - force).abs() < 1e-5 * force.abs()), "the held force creeps");
    println!("held at rest: contact.Fx {force:.1} N, the rim at {angle:.4} rad");
    // Rolled back: the wheel turns backward, and smoothly (no jump of the force beyond a
    // hundredth of the load between steps once it rolls).
    let (_, omega_end, _, angle_end) = trace[trace.len() - 1];
    assert!(omega_end < 0.0 && angle_end < angle, "{omega_end} {angle_end}");
    assert!((omega_end * radius() / (-0.5 * 2.0) - 1.0).abs() < 0.05, "{omega_end}");
    let back: Vec<_> = trace.iter().filter(|s| s.0 > 5.2).collect();
    assert!(back.windows(2).all(|w| (w[1].2 - w[0].2).abs() < 40.0), "chatter when rolled back");
}

#[test]
fn a_brake_step_rings_the_wheel_on_the_treads_torsional_stiffness() {
    // Rolling free at 10 m/s, the brake steps to 200 N m. The rim (0.3 kg m^2 and the ring's
    // 0.53) swings on the tread and carcass, whose stiffness about the axle is C_x r^2 (C_x = 225
    // kN/m with the wheel held, road-tire/tests/shear.rs): the road force overshoots and rings at
    // sqrt(C_x r^2 / I) / 2 pi = 24 Hz, damped by the slip, and settles where it carries the
    // brake's torque at the rolling radius. The swing is faster than the relaxation length's
    // build-up (0.37 m, 37 ms at 10 m/s), which a slip step shows.
    let mut t = rolling(ContactParameters::default(), 10.0);
    let h = 1e-4;
    for k in 0..100 {
        step(&mut t, (10.0 * h * k as f64, 10.0, 0.0), h);
    }
    t.set_wheel_torques(0.0, 200.0).unwrap();
    let forces: Vec<f64> = (100..4100)
        .map(|k| {
            step(&mut t, (10.0 * h * k as f64, 10.0, 0.0), h);
            t.outputs().fx
        })
        .collect();
    let last = forces[3500..].iter().sum::<f64>() / 500.0;
    // The extremes of the swing: the times between the first largest braking force and the next.
    let extremes: Vec<usize> = (1..forces.len() - 1)
        .filter(|&k| forces[k] < forces[k - 1] && forces[k] <= forces[k + 1] && forces[k] < last)
        .collect();
    let period = (extremes[1] - extremes[0]) as f64 * h;
    let inertia = road_tire::params::DEFAULT_WHEEL_INERTIA + TireParameters::default().ring_mass() * radius().powi(2);
    let expected = 2.0 * std::f64::consts::PI * (inertia / (225e3 * radius().powi(2))).sqrt();
    let overshoot = forces[extremes[0]] / last - 1.0;
    println!(
        "brake step 200 N m: settles at {last:.1} N, overshoot {:.0} %, period {:.1} ms against {:.1} ms",
        100.0 * overshoot,
        1e3 * period,
        1e3 * expected
    );
    // Steady: the brake's torque carried by the road force at the rolling radius (to 2 %, the
    // rolling resistance's moment aside).
    assert!((last * radius() + 200.0).abs() < 0.02 * 200.0, "{last}");
    // The swing's period within 15 % of the rim on C_x r^2 (the slip's damping and the ring's
    // own wind-up mode at 39 Hz move it).
    assert!((period / expected - 1.0).abs() < 0.15, "{period} against {expected}");
}
