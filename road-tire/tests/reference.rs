//! The road-mode tire against the independent monolithic reference of `ref-validation`
//! (`road_contact`: the per-mode Eq. 28, the distributed tread with its material rate from the
//! modal sums, the prescribed hub path, Dormand-Prince 5(4) at rtol 1e-9).

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_validation::road_contact::{RoadSample, Tread, road_contact};
use road_tire::{ContactParameters, FlatRoad, HubMotion, RingPatch, RoadTire};

const D: usize = 4 * 31;
const GRAVITY: f64 = 9.81;
/// Communication step and end of the runs [s].
const H: f64 = 1e-3;
const STOP: f64 = 0.06;

/// The hub comes down 25 mm onto the flat road in 40 ms, then stays: 20 ms at -62.5 m/s^2, 20 ms
/// at +62.5 m/s^2. The acceleration changes only at multiples of the communication step, so the
/// quadratic path that the tire makes of the hub's state at each communication point is the
/// path itself, and both sides see the same hub.
fn hub_path(t: f64, radius: f64, speed: f64) -> [f64; 6] {
    let (a, half) = (62.5, 0.02);
    let z0 = radius + 0.005;
    let (z, vz, az) = if t < half {
        (z0 - 0.5 * a * t * t, -a * t, -a)
    } else if t < 2.0 * half {
        let u = t - half;
        (z0 - 0.5 * a * half * half - a * half * u + 0.5 * a * u * u, -a * half + a * u, a)
    } else {
        (z0 - a * half * half, 0.0, 0.0)
    };
    [speed * t, z, speed, vz, 0.0, az]
}

fn run(contact: ContactParameters, omega: f64) -> Vec<RoadSample> {
    let params = TireParameters::default();
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    let mut tire = RoadTire::new(RingPatch::new(ring), FlatRoad, contact).unwrap();
    tire.set_omega(omega).unwrap();
    let speed = omega * params.radius;
    let steps = (STOP / H).round() as usize;
    (1..=steps)
        .map(|k| {
            let t = (k - 1) as f64 * H;
            let [x, z, vx, vz, ax, az] = hub_path(t, params.radius, speed);
            tire.set_hub(HubMotion { x, z, vx, vz, ax, az }).unwrap();
            tire.step(H).unwrap();
            let (patch, axle) = (*tire.outputs(), tire.ring().ring().axle_load());
            RoadSample { t: t + H, axle_fx: axle.fx, axle_fz: axle.fz, contact_fx: patch.fx, contact_fz: patch.fz }
        })
        .collect()
}

fn reference(tread: Tread, omega: f64) -> Vec<RoadSample> {
    let params = TireParameters::default();
    let speed = omega * params.radius;
    let hub = move |t: f64| hub_path(t, params.radius, speed);
    let times: Vec<f64> = (1..=(STOP / H).round() as usize).map(|k| k as f64 * H).collect();
    road_contact::<D>(&params, tread, GRAVITY, omega, &hub, &|_| (0.0, 0.0), &times, 1e-9, 4e3).0
}

/// The largest difference in axle.Fz over the run, relative to its swing.
fn error(run: &[RoadSample], reference: &[RoadSample]) -> f64 {
    let swing = reference.iter().map(|s| s.axle_fz.abs()).fold(0.0, f64::max);
    run.iter().zip(reference).map(|(a, b)| (a.axle_fz - b.axle_fz).abs()).fold(0.0, f64::max) / swing
}

fn tread_of(c: &ContactParameters) -> Tread {
    Tread { stiffness: c.tread_stiffness, damping: c.tread_damping, points: c.points, arc: c.arc }
}

#[test]
fn converges_at_first_order_in_the_substep() {
    // Standing tire (no transport term, whose dw/dphi the tire takes by differences): at the
    // same points the tire converges to the reference as contact.h goes to 0, at order 1 (the
    // tread forces are held over each substep).
    let base = ContactParameters::default();
    let reference = reference(tread_of(&base), 0.0);
    let errors: Vec<f64> = [2e-4, 1e-4, 5e-5]
        .iter()
        .map(|&substep| error(&run(ContactParameters { substep, ..base }, 0.0), &reference))
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    eprintln!("errors {errors:?}, orders {orders:?}");
    // Order 1 within 0.25 (the first halvings still carry the start-up of the contact).
    assert!(orders.iter().all(|o| (0.75..1.5).contains(o)), "{orders:?}");
    // Measured 0.40 %, 0.20 % and 0.10 % (docs/road.md); twice that is a regression.
    assert!(errors[0] < 0.008, "{errors:?}");
    // At the default substep (2.5e-4 s): measured 0.50 %, 1.25 times the 2e-4 s error as first
    // order makes it; bound twice that.
    let default = error(&run(base, 0.0), &reference);
    eprintln!("at the default contact.h = {} s: {default}", base.substep);
    assert!(default < 0.01 && default > errors[0], "{default} against {errors:?}");
}

#[test]
fn converges_as_the_substep_shrinks_and_the_points_grow() {
    // Rolling at 30 rad/s: the reference with 97 points; the tire with 13, 25 and 49 points at
    // 4e-4, 2e-4 and 1e-4 s. The error falls with each refinement.
    let base = ContactParameters::default();
    let reference = reference(Tread { points: 97, ..tread_of(&base) }, 30.0);
    let errors: Vec<f64> = [(13, 4e-4), (25, 2e-4), (49, 1e-4)]
        .iter()
        .map(|&(points, substep)| error(&run(ContactParameters { points, substep, ..base }, 30.0), &reference))
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    eprintln!("errors {errors:?}, orders {orders:?}");
    assert!(errors.windows(2).all(|e| e[1] < 0.7 * e[0]), "{errors:?}");
    // Measured 1.86 %, 0.49 % and 0.20 % (docs/road.md): the finest within twice that.
    assert!(errors[2] < 0.004, "{errors:?}");
}
