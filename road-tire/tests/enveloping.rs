//! Enveloping (docs/road.md, "Enveloping"): a quasi-static roll at 1 m/s, the hub held at a fixed
//! height, over a plank 10 mm high and 20 mm long and over a 50 mm step, both with sharp edges.
//! The patch feels the obstacle before the wheel centre reaches it and envelops it; the step's
//! face pushes the hub back while the wheel climbs; a bevelled plank's slopes push the rolling
//! hub back while it climbs and forward while it comes down.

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
    let mut samples = Vec::new();
    let record = |tire: &RoadTire<RingPatch, RoadSurface>| {
        let axle = tire.ring().ring().axle_load();
        samples.push(Sample { x: tire.hub().x, fx: axle.fx, fz: axle.fz, contact_length: tire.outputs().length });
    };
    tire.roll_at_fixed_height((r - DEFLECTION, SPEED), (0.5, end), H, record).unwrap();
    samples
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
    // 0.20). The bounds leave room for the discretization's ripple (31 points, 11 mm apart).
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

/// The plank of roads/plank_bevelled.rdf: 10 mm high and 20 mm long like roads/plank.rdf, its
/// edges bevelled at 45 degrees over BEVEL_EDGE_LENGTH = 5 mm (TeimOrbit `plank`): 5 mm slopes,
/// then 5 mm faces, and a 10 mm top.
fn bevelled_plank() -> Plank {
    Plank { height: 0.01, start: START, length: 0.02, bevel_edge_length: 0.005, edge_rounded: false }
}

/// Two passes of a centred moving average over 25 samples (25 mm of travel, 25 ms): a triangular
/// window of 49 ms, zero at 40 and 80 Hz (the ring's fore-aft mode) and 0.007 at the 88 Hz at
/// which the 31 default points, 11.4 mm apart, pass the plank.
fn low_pass(values: &[f64]) -> Vec<f64> {
    let average = |v: &[f64]| -> Vec<f64> {
        (0..v.len())
            .map(|i| {
                let (lo, hi) = (i.saturating_sub(12), (i + 13).min(v.len()));
                v[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
            })
            .collect()
    };
    average(&average(values))
}

/// The plank's centre, and the hub's windows with it up to 0.14 m ahead (climbing: within the
/// reach of the tread, 0.123 m, plus half the plank) and up to 0.14 m behind (coming down).
const PLANK_CENTRE: f64 = START + 0.01;
const CLIMB: (f64, f64) = (PLANK_CENTRE - 0.14, PLANK_CENTRE);
const DESCENT: (f64, f64) = (PLANK_CENTRE, PLANK_CENTRE + 0.14);

/// The mean axle.Fx of the samples with the hub in (lo, hi].
fn mean_fx(samples: &[Sample], (lo, hi): (f64, f64)) -> f64 {
    let v: Vec<f64> = samples.iter().filter(|s| s.x > lo && s.x <= hi).map(|s| s.fx).collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// Asserts that axle.Fx of a roll over a plank 20 mm long from START pushes the hub back while
/// the wheel climbs and forward while it comes down (docs/road.md, "Enveloping").
fn assert_back_while_climbing_and_forward_coming_down(samples: &[Sample]) {
    let flat = samples[0].fz;
    let half_patch = 0.5 * samples[0].contact_length;
    let onset = first_rise(samples, 0.02);
    assert!(onset < START - half_patch, "onset at {onset}, half patch {half_patch}");
    let (centre, climb, descent) = (PLANK_CENTRE, CLIMB, DESCENT);
    // Two thousandths of the load (6.4 N) is about half the push resolved at 121 points and
    // more (docs/road.md: 10-11 N); sharp edges met sharp give -3.7 and -1.4 N.
    let (back, forward) = (mean_fx(samples, climb), mean_fx(samples, descent));
    assert!(back < -0.002 * flat && forward > 0.002 * flat, "mean axle.Fx {back} climbing, {forward} coming down");
    // Low-passed, the push is back over the patch's approach and forward over its departure:
    // its extremes lie in the two windows, and it has that sign over most of the 0.1 m on either
    // side of the plank (measured 0.82 and more at 31 points; sharp edges met sharp 0.43 and 0.35).
    let lp = low_pass(&samples.iter().map(|s| s.fx).collect::<Vec<_>>());
    let at = |pick: fn(f64, f64) -> bool| {
        (0..lp.len()).reduce(|a, b| if pick(lp[b], lp[a]) { b } else { a }).map(|i| samples[i].x).unwrap()
    };
    let (most_back, most_forward) = (at(|a, b| a < b), at(|a, b| a > b));
    assert!(most_back > climb.0 && most_back < climb.1, "{most_back}");
    assert!(most_forward > descent.0 && most_forward < descent.1, "{most_forward}");
    let share = |(lo, hi): (f64, f64), sign: f64| {
        let v: Vec<f64> = (0..lp.len()).filter(|&i| samples[i].x > lo && samples[i].x <= hi).map(|i| lp[i]).collect();
        v.iter().filter(|f| sign * **f > 0.0).count() as f64 / v.len() as f64
    };
    let (backward, forward) = (share((centre - 0.1, centre), -1.0), share((centre, centre + 0.1), 1.0));
    assert!(backward > 0.75 && forward > 0.75, "low-passed axle.Fx back over {backward}, forward over {forward}");
}

#[test]
fn a_bevelled_plank_pushes_the_rolling_hub_back_while_it_climbs_and_forward_while_it_comes_down() {
    // Measured at these 31 points: means -13.8 N and +12.8 N, shares 0.93 and 0.88.
    assert_back_while_climbing_and_forward_coming_down(&roll(Road::new(Shape::Plank(bevelled_plank())), 1.3));
}

#[test]
fn a_sharp_plank_pushes_the_rolling_hub_back_while_it_climbs_and_forward_while_it_comes_down() {
    // The tread meets the sharp edges rounded with tread.edge_radius (5 mm): measured at the 31
    // default points -17.6 N and +11.3 N, shares 0.94 and 0.82.
    assert_back_while_climbing_and_forward_coming_down(&roll(plank(0.01, 0.02), 1.3));
}

#[test]
fn sharp_edges_met_sharp_give_no_net_fore_aft_push() {
    // With tread.edge_radius = 0 the faces act only on tread above the road's level, at the
    // patch's ends, and their pushes cancel (docs/road.md, "Sharp edges"): the climbing mean is
    // -3.7 N and the descending one -1.4 N, both within 0.002 of the load, where the rounded
    // edges give -17.6 and +11.3 N.
    let contact = ContactParameters { edge_radius: 0.0, ..Default::default() };
    let samples = roll_with(plank(0.01, 0.02), 1.3, contact);
    let flat = samples[0].fz;
    let (climbing, descending) = (mean_fx(&samples, CLIMB), mean_fx(&samples, DESCENT));
    assert!(climbing.abs() < 0.002 * flat && descending.abs() < 0.002 * flat, "{climbing}, {descending}");
}

/// The standing tire's axle.Fx with the bevelled plank's centre `ahead` of the hub: settled, and
/// after 0.3 s of 1 ms steps from the ring at rest.
fn standing_fx(ahead: f64) -> (f64, f64) {
    let params = TireParameters::default();
    let r = params.radius;
    let new_tire = || {
        let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
        ring.set_gravity(GRAVITY).unwrap();
        let road = RoadSurface::new(Road::new(Shape::Plank(bevelled_plank())));
        RoadTire::new(RingPatch::new(ring), road, ContactParameters { points: 121, ..Default::default() }).unwrap()
    };
    let hub = HubMotion { x: START + 0.01 - ahead, z: r - DEFLECTION, ..Default::default() };
    let mut settled = new_tire();
    settled.set_hub(hub).unwrap();
    settled.settle().unwrap();
    let mut stepped = new_tire();
    stepped.set_hub(hub).unwrap();
    for _ in 0..300 {
        stepped.step(H).unwrap();
    }
    (settled.ring().ring().axle_load().fx, stepped.ring().ring().axle_load().fx)
}

#[test]
fn the_settled_tire_on_a_bevelled_plank_is_the_stepped_one_and_its_mirror_image() {
    // Near the front end of the loaded patch, where the ring's deflection moves the tread
    // several millimetres back from the undeformed circle: off a bevel for some points. The
    // settle samples the road where the settled tread is (one pass, on the road under the
    // undeformed circle, settled 80 N away from the stepped tire before the edges were rounded,
    // -50.2 N against +30.2 N). (A single
    // position samples the ripple of the bevels' points, +-60 N at 121 points: its sign says
    // nothing of the plank's; the rolling test above averages it.)
    let (ahead, stepped_ahead) = standing_fx(0.06);
    let (behind, stepped_behind) = standing_fx(-0.06);
    // 0.3 s is 24 periods of the slowest (80 Hz) mode at its damping: settled to 1e-6 of the load.
    // Measured +16.0 N settled and stepped (the faces met with tread.edge_radius 5 mm); 1e-3 N
    // (3e-7 of the load) is far below the 80 N of a settle on the wrong road.
    assert!((ahead - stepped_ahead).abs() < 1e-3, "{ahead} vs {stepped_ahead}");
    assert!((behind - stepped_behind).abs() < 1e-3, "{behind} vs {stepped_behind}");
    // Mirror images: equal and opposite, to the contact solve's tolerance (1e-9 of the load).
    assert!((ahead + behind).abs() < 1e-6 * ahead.abs().max(1.0) + 3e-6, "{ahead} vs {behind}");
}
