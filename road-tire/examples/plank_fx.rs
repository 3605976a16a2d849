//! The fore-aft force of the enveloping roll over a 10 x 20 mm plank (docs/road.md,
//! "Enveloping"), for bevels, point counts and tread edge radii (default 5 mm) given on the
//! command line:
//!
//!     cargo run --release -p road-tire --example plank_fx -- [--csv FILE] BEVEL_MM:POINTS[:EDGE_MM] ...
//!     cargo run --release -p road-tire --example plank_fx -- --standing BEVEL_MM:POINTS[:EDGE_MM] ...
//!
//! Prints, for each case, the mean axle.Fx and contact.Fx while the plank is ahead of the hub
//! (climb) and behind it (descent), and the extremes of the low-passed axle.Fx; with
//! `--standing`, the settled force of the standing tire with the plank 0, 0.01, ... 0.14 m
//! ahead and behind.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::{Plank, Road, Shape};
use road_tire::{ContactParameters, HubMotion, RingPatch, RoadSurface, RoadTire};
use std::io::Write;

const GRAVITY: f64 = 9.81;
const DEFLECTION: f64 = 0.0165;
const SPEED: f64 = 1.0;
const H: f64 = 1e-3;
const START: f64 = 1.0;
const LENGTH: f64 = 0.02;
/// Half the reach of the windows about the plank's centre [m]: the plank's top meets the
/// undeformed tread 0.123 m from the hub at most, plus half the plank.
const WINDOW: f64 = 0.14;
/// Two passes of a centred moving average over 25 samples (25 ms at 1 m/s): a triangular
/// window of 49 ms, zeros at 40 and 80 Hz, 0.007 at the 88 Hz of the points' 11.4 mm spacing.
const AVERAGE: usize = 25;

struct Sample {
    x: f64,
    axle_fx: f64,
    axle_fz: f64,
    contact_fx: f64,
    contact_fz: f64,
}

/// A case of the command line: the plank's bevel [m], the contact points and the tread's edge
/// radius [m].
#[derive(Clone, Copy)]
struct Case {
    bevel: f64,
    points: usize,
    edge_radius: f64,
}

impl Case {
    /// BEVEL_MM:POINTS[:EDGE_MM].
    fn parse(text: &str) -> Case {
        let fields: Vec<&str> = text.split(':').collect();
        let mm = |f: &str| 1e-3 * f.parse::<f64>().expect("a length in mm");
        assert!(fields.len() == 2 || fields.len() == 3, "BEVEL_MM:POINTS[:EDGE_MM], not {text}");
        Case {
            bevel: mm(fields[0]),
            points: fields[1].parse().expect("a number of points"),
            edge_radius: fields.get(2).map_or(road_tire::params::DEFAULT_EDGE_RADIUS, |f| mm(f)),
        }
    }
}

/// The tire (full damping, with gravity) on the 10 mm plank of the case, and its radius.
fn plank_tire(case: Case) -> (RoadTire<RingPatch, RoadSurface>, f64) {
    let Case { bevel, points, edge_radius } = case;
    let params = TireParameters::default();
    let r = params.radius;
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    let plank = Plank { height: 0.01, start: START, length: LENGTH, bevel_edge_length: bevel, edge_rounded: false };
    let road = RoadSurface::new(Road::new(Shape::Plank(plank)));
    let contact = ContactParameters { points, edge_radius, ..Default::default() };
    (RoadTire::new(RingPatch::new(ring), road, contact).unwrap(), r)
}

fn roll(case: Case) -> Vec<Sample> {
    let (mut tire, r) = plank_tire(case);
    let mut samples = Vec::new();
    let record = |tire: &RoadTire<RingPatch, RoadSurface>| {
        let (axle, out) = (tire.ring().ring().axle_load(), tire.outputs());
        samples.push(Sample {
            x: tire.hub().x,
            axle_fx: axle.fx,
            axle_fz: axle.fz,
            contact_fx: out.fx,
            contact_fz: out.fz,
        });
    };
    tire.roll_at_fixed_height((r - DEFLECTION, SPEED), (0.7, 1.35), H, record).unwrap();
    samples
}

/// The settled axle.Fx and contact.Fx of the standing tire with the plank's centre `ahead` of
/// the hub.
fn standing(case: Case, ahead: f64) -> (f64, f64, f64) {
    let (mut tire, r) = plank_tire(case);
    let x = START + 0.5 * LENGTH - ahead;
    tire.set_hub(HubMotion { x, z: r - DEFLECTION, ..Default::default() }).unwrap();
    tire.settle().unwrap();
    (tire.ring().ring().axle_load().fx, tire.outputs().fx, tire.outputs().fz)
}

fn low_pass(values: &[f64]) -> Vec<f64> {
    moving_average(&moving_average(values))
}

fn moving_average(values: &[f64]) -> Vec<f64> {
    let half = AVERAGE / 2;
    (0..values.len())
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(half), (i + half + 1).min(values.len()));
            values[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        })
        .collect()
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut csv = None;
    if let Some(i) = args.iter().position(|a| a == "--csv") {
        csv = Some(std::fs::File::create(&args[i + 1]).unwrap());
        args.drain(i..i + 2);
    }
    if args.first().map(String::as_str) == Some("--standing") {
        for case in &args[1..] {
            let case = Case::parse(case);
            let (bevel_mm, points, edge_mm) = (1e3 * case.bevel, case.points, 1e3 * case.edge_radius);
            for i in -14..=14 {
                let ahead = 0.01 * i as f64;
                let (axle, contact, fz) = standing(case, ahead);
                println!(
                    "{bevel_mm} {points} {edge_mm} ahead {ahead:.2}: axle.Fx {axle:.1} contact.Fx {contact:.1} contact.Fz {fz:.0}"
                );
            }
        }
        return;
    }
    if let Some(f) = csv.as_mut() {
        writeln!(f, "bevel_mm,points,edge_mm,x,axle_fx,axle_fz,contact_fx,contact_fz,axle_fx_lp,contact_fx_lp")
            .unwrap();
    }
    println!(
        "| bevel [mm] | points | edge radius [mm] | climb axle.Fx | climb contact.Fx | descent axle.Fx | descent contact.Fx | min lp axle.Fx (at x) | max lp axle.Fx (at x) | lp axle.Fx < 0 in climb | lp > 0 in descent | rise of axle.Fz |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let centre = START + 0.5 * LENGTH;
    for case in &args {
        let case = Case::parse(case);
        let (bevel_mm, points, edge_mm) = (1e3 * case.bevel, case.points, 1e3 * case.edge_radius);
        let samples = roll(case);
        let axle_lp = low_pass(&samples.iter().map(|s| s.axle_fx).collect::<Vec<_>>());
        let contact_lp = low_pass(&samples.iter().map(|s| s.contact_fx).collect::<Vec<_>>());
        let mean = |lo: f64, hi: f64, f: &dyn Fn(&Sample) -> f64| {
            let v: Vec<f64> = samples.iter().filter(|s| s.x > lo && s.x <= hi).map(f).collect();
            v.iter().sum::<f64>() / v.len() as f64
        };
        let climb = (centre - WINDOW, centre);
        let descent = (centre, centre + WINDOW);
        let (imin, imax) = (0..samples.len()).fold((0, 0), |(a, b), i| {
            (if axle_lp[i] < axle_lp[a] { i } else { a }, if axle_lp[i] > axle_lp[b] { i } else { b })
        });
        let share = |lo: f64, hi: f64, sign: f64| {
            let v: Vec<f64> =
                (0..samples.len()).filter(|&i| samples[i].x > lo && samples[i].x <= hi).map(|i| axle_lp[i]).collect();
            v.iter().filter(|&&f| f * sign > 0.0).count() as f64 / v.len() as f64
        };
        // Where the plank is in the loaded patch: within 0.1 m of the hub.
        let (in_climb, in_descent) = (share(centre - 0.1, centre, -1.0), share(centre, centre + 0.1, 1.0));
        let flat = samples[0].axle_fz;
        let rise = samples.iter().map(|s| s.axle_fz - flat).fold(0.0, f64::max);
        println!(
            "| {bevel_mm} | {points} | {edge_mm} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} ({:.3}) | {:.1} ({:.3}) | {:.2} | {:.2} | {:.0} |",
            mean(climb.0, climb.1, &|s| s.axle_fx),
            mean(climb.0, climb.1, &|s| s.contact_fx),
            mean(descent.0, descent.1, &|s| s.axle_fx),
            mean(descent.0, descent.1, &|s| s.contact_fx),
            axle_lp[imin],
            samples[imin].x,
            axle_lp[imax],
            samples[imax].x,
            in_climb,
            in_descent,
            rise
        );
        if let Some(f) = csv.as_mut() {
            for (i, s) in samples.iter().enumerate() {
                writeln!(
                    f,
                    "{bevel_mm},{points},{edge_mm},{},{},{},{},{},{},{}",
                    s.x, s.axle_fx, s.axle_fz, s.contact_fx, s.contact_fz, axle_lp[i], contact_lp[i]
                )
                .unwrap();
            }
        }
    }
}
