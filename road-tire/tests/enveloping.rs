//! Enveloping (docs/road.md, "Enveloping"): a quasi-static roll at 1 m/s, the hub held at a fixed
//! height, over a plank 10 mm high and 20 mm long and over a 50 mm step, both with sharp edges.
//! The patch feels the obstacle before the wheel centre reaches it and envelops it; the step's
//! face pushes the hub back while the wheel climbs; a bevelled plank's slopes push the standing
//! tire back when the plank is ahead and forward when it is behind.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::{Plank, Road, Shape};
use road_tire::{ContactParameters, HubMotion, RingPatch, RoadSurface, RoadTire};

const GRAVITY: f64 = 9.81;
/// Hub 16.5 mm below the unloaded radius: about the quarter car's static wheel load, 3.3 kN.
const DEFLECTION: f64 = 0.0165;
const SPEED: f64 = 1.0;
/// Communication step [s]: 1 mm of travel, the default substep contact.h = 0.25 mm.
const H: f64 = 1e-3;
/// The obstacle's leading edge [m].
const START: f64 = 1.0;

/// A sample of the roll: the hub's road coordinate and the forces on the axle (ISO).
struct Sample {
    x: f64,
    fx: f64,
    fz: f64,
    contact_length: f64,
}

fn plank(height: f64, length: f64) -> Road {
    Road::new(Shape::Plank(Plank { height, start: START, length, bevel_edge_length: 0.0, edge_rounded: false }))
}

/// Rolls the tire with its hub at a fixed height from x = 0.5 m to `end`, after settling there.
fn roll(road: Road, end: f64) -> Vec<Sample> {
    roll_with(road, end, ContactParameters::default())
}

fn roll_with(road: Road, end: f64, contact: ContactParameters) -> Vec<Sample> {
    let params = TireParameters::default();
    let r = params.radius;
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    let mut tire = RoadTire::new(RingPatch::new(ring), RoadSurface::new(road), contact).unwrap();
    tire.set_omega(SPEED / r).unwrap();
    let hub = |x: f64| HubMotion { x, z: r - DEFLECTION, vx: SPEED, ..Default::default() };
    let x0 = 0.5;
    tire.set_hub(hub(x0)).unwrap();
    tire.settle().unwrap();
    let steps = ((end - x0) / (SPEED * H)).round() as usize;
    (1..=steps)
        .map(|k| {
            tire.set_hub(hub(x0 + (k - 1) as f64 * SPEED * H)).unwrap();
            tire.step(H).unwrap();
            let axle = tire.ring().ring().axle_load();
            Sample { x: tire.hub().x, fx: axle.fx, fz: axle.fz, contact_length: tire.outputs().length }
        })
        .collect()
}

/// The first hub position at which axle.Fz has risen by `share` of its largest rise.
fn first_rise(samples: &[Sample], share: f64) -> f64 {
    let flat = samples[0].fz;
    let peak = samples.iter().map(|s| s.fz - flat).fold(0.0, f64::max);
    samples.iter().find(|s| s.fz - flat > share * peak).unwrap().x
}

#[test]
fn the_patch_feels_a_plank_before_the_wheel_centre_reaches_it_and_envelops_it() {
    let samples = roll(plank(0.01, 0.02), 1.5);
    let half_patch = 0.5 * samples[0].contact_length;
    // The loaded patch at 3.2 kN is about 0.17 m long (docs/road.md, statics).
    assert!((0.07..0.1).contains(&half_patch), "{half_patch}");
    // The rise starts ahead of the loaded patch: the plank's top meets the tread where the
    // undeformed circle is less than 10 mm above the road, sqrt(2 r (deflection + h)) ahead of
    // the hub at most. 2 % of the rise is well clear of the settled flat-road force (constant
    // to 1e-6 of it before the plank).
    let r = TireParameters::default().radius;
    let reach = (2.0 * r * (DEFLECTION + 0.01)).sqrt();
    let onset = first_rise(&samples, 0.02);
    assert!(onset < START - half_patch, "onset at {onset}, half patch {half_patch}");
    assert!(onset > START - reach, "onset at {onset}, reach {reach}");
    // Enveloped: pressing 10 mm into the REF ring at one point (345 kN/m) would add about as
    // much again as the wheel load; spread over the patch the rise is a fifth of it (measured
    // 0.18). The bounds leave room for the discretization's ripple (31 points, 11 mm apart).
    let flat = samples[0].fz;
    let rise = samples.iter().map(|s| s.fz - flat).fold(0.0, f64::max);
    assert!(rise > 0.05 * flat && rise < 0.4 * flat, "rise {rise} on {flat}");
    // Before and after: a flat road gives no fore-aft force (frictionless contact).
    assert!(samples[0].fx.abs() < 1e-6 * flat, "{}", samples[0].fx);
    assert!(samples.last().unwrap().fx.abs() < 1e-6 * flat);
}

#[test]
fn a_step_is_felt_early_and_its_face_pushes_the_hub_back_while_the_wheel_climbs() {
    // A 50 mm step: a plank longer than the roll.
    let samples = roll(plank(0.05, 10.0), 1.4);
    let half_patch = 0.5 * samples[0].contact_length;
    let onset = first_rise(&samples, 0.02);
    assert!(onset < START - half_patch, "onset at {onset}, half patch {half_patch}");
    let flat_fz = samples[0].fz;
    let climbing: Vec<f64> = samples.iter().filter(|s| s.x > onset && s.x < START).map(|s| s.fx).collect();
    let mean = climbing.iter().sum::<f64>() / climbing.len() as f64;
    let largest_push = climbing.iter().map(|fx| -fx).fold(0.0, f64::max);
    // A 50 mm face against a patch pressed 16.5 mm: pushes of the order of a tenth of the wheel
    // load and more, far above the ripple of the points crossing the face.
    assert!(mean < -0.05 * flat_fz, "mean axle.Fx while climbing {mean} on {flat_fz}");
    assert!(largest_push > 0.2 * flat_fz, "{largest_push} on {flat_fz}");
}

/// The settled axle.Fx of the standing tire with a plank with 5 mm bevels centred `ahead` of
/// the hub, on a patch fine enough to resolve the bevels.
fn standing_fx_over_bevelled_plank(ahead: f64) -> f64 {
    let params = TireParameters::default();
    let r = params.radius;
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    let bevelled = Plank { height: 0.01, start: START, length: 0.02, bevel_edge_length: 0.005, edge_rounded: false };
    let road = RoadSurface::new(Road::new(Shape::Plank(bevelled)));
    // 121 points, 2.9 mm apart: two on each bevel. At the default 31 (11 mm apart) a 5 mm
    // bevel falls between points and the sign of axle.Fx depends on where it falls.
    let contact = ContactParameters { points: 121, ..Default::default() };
    let mut tire = RoadTire::new(RingPatch::new(ring), road, contact).unwrap();
    tire.set_hub(HubMotion { x: START + 0.01 - ahead, z: r - DEFLECTION, ..Default::default() }).unwrap();
    tire.settle().unwrap();
    tire.ring().ring().axle_load().fx
}

#[test]
fn a_bevelled_plank_ahead_pushes_the_standing_tire_back_and_behind_forward() {
    // Near the front end of the loaded patch (0.085 m): the rising bevel is the deeper one.
    let ahead = standing_fx_over_bevelled_plank(0.06);
    let behind = standing_fx_over_bevelled_plank(-0.06);
    // Measured -50.2 N and +50.2 N under 3.2 kN.
    assert!(ahead < -10.0, "{ahead}");
    // Mirror images: equal and opposite, to the contact solve's tolerance (1e-9 of the load).
    assert!((ahead + behind).abs() < 1e-6 * ahead.abs().max(1.0) + 3e-6, "{ahead} vs {behind}");
}
