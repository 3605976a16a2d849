//! The tread in shear (docs/road.md, "Tread shear"): free rolling without slip, the slip curve
//! against the brush model, and the frictionless tire kept bit for bit.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::{Plank, Road, Shape};
use road_tire::{
    ContactParameters, FlatRoad, HubMotion, PatchOutputs, RingPatch, RoadSurface, RoadTire, ShearParameters, Surface,
};

const GRAVITY: f64 = 9.81;
/// The hub's height below the unloaded radius for 4 kN on the flat road (docs/road.md, "Statics").
const DEFLECTION_4KN: f64 = 0.0190;

type Tire = RoadTire<RingPatch, FlatRoad>;

fn tire_on<S: Surface>(road: S, params: ContactParameters) -> RoadTire<RingPatch, S> {
    let mut ring = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(GRAVITY).unwrap();
    RoadTire::new(RingPatch::new(ring), road, params).unwrap()
}

fn tire(params: ContactParameters) -> Tire {
    tire_on(FlatRoad, params)
}

fn with_shear(shear: ShearParameters, base: ContactParameters) -> ContactParameters {
    ContactParameters { shear: ShearParameters { enabled: true, ..shear }, ..base }
}

/// Rolls at `speed` with the spin `omega` prescribed, the hub at `deflection`, for `duration` in
/// steps of `step`, from the settled tire; returns the outputs of each step.
fn roll<S: Surface>(
    tire: &mut RoadTire<RingPatch, S>,
    (speed, omega): (f64, f64),
    deflection: f64,
    (duration, step): (f64, f64),
) -> Vec<PatchOutputs> {
    let r = tire.ring().ring().parameters().radius;
    let hub = |x: f64| HubMotion { x, z: r - deflection, vx: speed, ..Default::default() };
    tire.set_omega(omega).unwrap();
    tire.set_hub(hub(0.0)).unwrap();
    tire.settle().unwrap();
    let steps = (duration / step).round() as usize;
    (0..steps)
        .map(|k| {
            tire.set_hub(hub(k as f64 * speed * step)).unwrap();
            tire.step(step).unwrap();
            *tire.outputs()
        })
        .collect()
}

fn mean(samples: &[PatchOutputs], field: impl Fn(&PatchOutputs) -> f64) -> f64 {
    samples.iter().map(&field).sum::<f64>() / samples.len() as f64
}

/// The steady means over the last quarter of a roll of 0.4 s at 1 ms (4 m at 10 m/s: 17
/// relaxation lengths), and the axle's moment at its end.
fn steady(params: ContactParameters, speed: f64, kappa: f64) -> (PatchOutputs, f64) {
    let r = TireParameters::default().radius;
    let mut t = tire(params);
    let out = roll(&mut t, (speed, (1.0 + kappa) * speed / r), DEFLECTION_4KN, (0.4, 1e-3));
    let last = &out[300..];
    let o = PatchOutputs {
        fx: mean(last, |o| o.fx),
        fz: mean(last, |o| o.fz),
        length: mean(last, |o| o.length),
        sliding: mean(last, |o| o.sliding),
        ..last[last.len() - 1]
    };
    (o, t.ring().ring().axle_load().my)
}

fn shear_on(base: ContactParameters) -> ContactParameters {
    with_shear(ShearParameters::default(), base)
}

#[test]
fn without_friction_the_tire_is_the_frictionless_one_bit_for_bit() {
    // Over a sharp plank at 10 m/s with the hub bouncing: the shear enabled with tread.mu = 0 (and
    // any stiffness) steps exactly as the tire without it.
    let plank = || {
        let shape =
            Shape::Plank(Plank { height: 0.01, start: 1.0, length: 0.02, bevel_edge_length: 0.0, edge_rounded: false });
        RoadSurface::new(Road::new(shape))
    };
    let frictionless = ShearParameters { mu: 0.0, mu_slide: 0.0, stiffness: 1e9, damping: 50.0, enabled: true };
    let mut runs = [ContactParameters::default(), with_shear(frictionless, ContactParameters::default())].map(|p| {
        let mut t = tire_on(plank(), p);
        let r = TireParameters::default().radius;
        t.set_omega(10.0 / r).unwrap();
        t.set_hub(HubMotion { x: 0.5, z: r - 0.0165, vx: 10.0, ..Default::default() }).unwrap();
        t.settle().unwrap();
        let mut trace = Vec::new();
        for k in 0..150 {
            let time = k as f64 * 1e-3;
            let z = r - 0.0165 + 0.003 * (50.0 * time).sin();
            t.set_hub(HubMotion {
                x: 0.5 + 10.0 * time,
                z,
                vx: 10.0,
                vz: 0.15 * (50.0 * time).cos(),
                ..Default::default()
            })
            .unwrap();
            t.step(1e-3).unwrap();
            let o = t.outputs();
            trace.push(
                [o.fx, o.fz, o.x, o.length, t.ring().ring().axle_load().fx, t.ring().ring().axle_load().my]
                    .map(f64::to_bits),
            );
        }
        (trace, t.ring().ring().dynamic_state())
    });
    let [(a, sa), (b, sb)] = &mut runs;
    // The plank was felt (else this shows nothing).
    assert!(a.iter().any(|s| f64::from_bits(s[0]).abs() > 50.0));
    assert_eq!(a, b);
    assert_eq!(sa, sb);
}

#[test]
fn steady_free_rolling_without_tread_damping_has_no_shear() {
    // At omega = v / r on a flat road the slip velocity vanishes at every point (docs/road.md,
    // "Steady rolling and the rolling radius"): no shear beyond rounding, forward and backward.
    // A slip of omega r phi^2 / 2 (the belt's velocity projected on the undeformed circle) would
    // give about 0.1 Fz here.
    let base = ContactParameters { tread_damping: 0.0, ..Default::default() };
    for speed in [10.0, -10.0, 40.0] {
        let (o, _) = steady(shear_on(base), speed, 0.0);
        assert!(o.fx.abs() <= 2e-3 * o.fz, "{speed}: {} of {}", o.fx, o.fz);
        assert_eq!(o.sliding, 0.0);
    }
}

/// The patch's half length along the belt: the belt runs along the road through the patch, and
/// the tread's material covers the patch's arc, r asin(contact.length / 2 r).
fn half_length(o: &PatchOutputs) -> f64 {
    let r = TireParameters::default().radius;
    r * (o.length / (2.0 * r)).asin()
}

#[test]
fn the_slip_stiffness_is_the_brush_models() {
    // kappa = +-0.001 (no point slides) at 10 m/s and 4 kN: C_Fkappa = 2 k_x a^2 (the brush model
    // on a rigid belt; the ring's flexibility does not change it in steady rolling), a from the
    // model's own patch; the tread damper off, for the brush model's symmetric pressure (with it
    // the trailing point, lightly loaded, slides). The error is the points' spacing (first order:
    // the patch's ends fall between points): 31 points within 5 %, and it falls with the points.
    let kx = ShearParameters::default().stiffness;
    let mut errors = Vec::new();
    for points in [31, 61, 121] {
        let base = ContactParameters { points, tread_damping: 0.0, ..Default::default() };
        let slope: Vec<(f64, f64)> = [-0.001, 0.001]
            .map(|kappa| {
                let (o, _) = steady(shear_on(base), 10.0, kappa);
                assert_eq!(o.sliding, 0.0, "{points} {kappa}");
                (o.fx / kappa, 2.0 * kx * half_length(&o).powi(2))
            })
            .into();
        let (measured, brush) = ((slope[0].0 + slope[1].0) / 2.0, (slope[0].1 + slope[1].1) / 2.0);
        let error = measured / brush - 1.0;
        println!("{points} points: C_Fkappa {measured:.0} N against 2 kx a^2 = {brush:.0} N: {:+.2} %", 100.0 * error);
        errors.push(error.abs());
    }
    assert!(errors[0] < 0.05, "{errors:?}");
    assert!(errors[1] < errors[0] && errors[2] < errors[1], "{errors:?}");
}

#[test]
fn the_slip_curve_peaks_between_the_frictions_and_falls_to_sliding() {
    // Spin prescribed at 10 m/s and 4 kN, kappa from -1 to 1. mu = 1, mu_slide = 0.8.
    let p = ShearParameters::default();
    let mut curve = Vec::new();
    for points in [31, 61] {
        let base = ContactParameters { points, ..Default::default() };
        let kappas =
            [-1.0, -0.5, -0.2, -0.1, -0.07, -0.05, -0.03, -0.01, 0.0, 0.01, 0.03, 0.05, 0.07, 0.1, 0.2, 0.5, 1.0];
        let forces: Vec<(f64, f64, f64)> = kappas
            .iter()
            .map(|&kappa| {
                let (o, _) = steady(shear_on(base), 10.0, kappa);
                (kappa, o.fx / o.fz, o.sliding)
            })
            .collect();
        for (kappa, ratio, sliding) in &forces {
            println!("{points} points: kappa {kappa:+.2}: Fx/Fz {ratio:+.4}, sliding {sliding:.3}");
        }
        let peak = forces.iter().map(|f| f.1.abs()).fold(0.0, f64::max);
        // The peak: above full sliding (the leading points still stick, at up to mu u), at most mu.
        assert!(peak > p.mu_slide + 1e-3 && peak <= p.mu, "{points}: peak {peak}");
        // Full sliding at |kappa| >= 0.5 (at 0.2 a leading point may still stick); the force from
        // 0.2 on is mu_slide Fz to 0.5 % (the ring's tilt of the forces).
        for &(kappa, ratio, sliding) in forces.iter().filter(|f| f.0.abs() >= 0.2) {
            assert!(sliding == 1.0 || kappa.abs() < 0.5, "{kappa}: {sliding}");
            assert!((ratio.abs() - p.mu_slide).abs() < 5e-3 * p.mu_slide, "{kappa}: {ratio}");
            assert_eq!(ratio.signum(), kappa.signum());
        }
        curve.push(forces);
    }
    // Converged in the points: the curves at 31 and 61 points within 0.02 Fz of each other (0.013
    // measured, on the flank of the peak, where the sliding front moves with the spacing).
    for (a, b) in curve[0].iter().zip(&curve[1]) {
        assert!((a.1 - b.1).abs() < 0.02, "{a:?} {b:?}");
    }
}

#[test]
fn free_rolling_resistance_with_the_default_damping() {
    // Free rolling: the slip at which the ring puts no moment on the rim (axle.My = 0, the wheel
    // needs no torque), found by the secant (My is linear in kappa at these slips); the rolling
    // resistance is then -contact.Fx / contact.Fz. Passenger tires: 0.007-0.015.
    let params = shear_on(ContactParameters::default());
    let (mut a, mut b) = ((0.0, steady(params, 10.0, 0.0).1), (-1e-3, steady(params, 10.0, -1e-3).1));
    for _ in 0..3 {
        let kappa = a.0 - a.1 * (b.0 - a.0) / (b.1 - a.1);
        (a, b) = (b, (kappa, steady(params, 10.0, kappa).1));
    }
    let (o, my) = steady(params, 10.0, b.0);
    let resistance = -o.fx / o.fz;
    println!("free rolling at 10 m/s, 4 kN: kappa {:.3e}, My {my:.2e} N m, rolling resistance {resistance:.5}", b.0);
    // Converged: the rim's moment below 1e-3 N m (of 5.7 N m at kappa = 0).
    assert!(my.abs() < 1e-3, "{my}");
    // The figure of docs/road.md ("Tread shear"), to 2 %: below the range of passenger tires
    // (the tread damper's loss factor 0.05 at 80 Hz and the ring's damping are all there is).
    assert!((resistance - 0.0049).abs() < 0.02 * 0.0049, "{resistance}");
}

#[test]
fn the_static_longitudinal_stiffness_and_the_relaxation_length() {
    // The wheel held (omega = 0), the hub pushed forward by 1 mm over 20 ms and held: the tread
    // sticks, and C_x = -dFx/dx is the bristles and the ring in series; the force holds without
    // creep.
    let base = ContactParameters::default();
    let params = shear_on(base);
    let r = TireParameters::default().radius;
    let mut t = tire(params);
    t.set_hub(HubMotion { z: r - DEFLECTION_4KN, ..Default::default() }).unwrap();
    t.settle().unwrap();
    let push = 1e-3;
    for k in 0..400 {
        let time = k as f64 * 1e-3;
        let (x, vx) = if time < 0.02 { (push * time / 0.02, push / 0.02) } else { (push, 0.0) };
        t.set_hub(HubMotion { x, z: r - DEFLECTION_4KN, vx, ..Default::default() }).unwrap();
        t.step(1e-3).unwrap();
    }
    let o = *t.outputs();
    assert_eq!(o.sliding, 0.0);
    let stiffness = -o.fx / push;
    // Held for 3 s more at standstill: the bristles stick and nothing creeps (the held force
    // steady to 1e-6 of itself; the ring has settled to e^-30 by then).
    let mut held = t.clone();
    for k in 0..3000 {
        held.set_hub(HubMotion { x: push, z: r - DEFLECTION_4KN, ..Default::default() }).unwrap();
        held.step(1e-3).unwrap();
        if k % 500 == 499 {
            assert!((held.outputs().fx - o.fx).abs() < 1e-6 * o.fx.abs(), "{k}: {} vs {}", held.outputs().fx, o.fx);
            assert_eq!(held.outputs().sliding, 0.0);
        }
    }
    // The slip stiffness at the same load, and the relaxation length it gives.
    let slip_stiffness = -steady(params, 10.0, -1e-3).0.fx / 1e-3;
    let relaxation = slip_stiffness / stiffness;
    println!("C_x {stiffness:.0} N/m, C_Fkappa {slip_stiffness:.0} N, C_Fkappa / C_x = {relaxation:.4} m");
    // A slip step at 10 m/s: the force builds up over a rolled distance of the relaxation
    // length; the distance to 1 - 1/e of the final force within 20 % of C_Fkappa / C_x.
    let mut t = tire(params);
    let speed = 10.0;
    let hub = |x: f64| HubMotion { x, z: r - DEFLECTION_4KN, vx: speed, ..Default::default() };
    t.set_omega(speed / r).unwrap();
    t.set_hub(hub(0.0)).unwrap();
    t.settle().unwrap();
    t.set_omega(0.99 * speed / r).unwrap();
    let step = 1e-4;
    let forces: Vec<f64> = (0..3000)
        .map(|k| {
            t.set_hub(hub(k as f64 * speed * step)).unwrap();
            t.step(step).unwrap();
            t.outputs().fx
        })
        .collect();
    let last = forces[2500..].iter().sum::<f64>() / 500.0;
    let reached = forces.iter().position(|&f| f <= (1.0 - (-1.0f64).exp()) * last).unwrap();
    let distance = (reached + 1) as f64 * speed * step;
    println!("slip step to -1 %: 63 % of {last:.1} N after {distance:.4} m rolled");
    assert!((distance / relaxation - 1.0).abs() < 0.2, "{distance} against {relaxation}");
}

#[test]
fn a_stiff_tread_at_long_substeps_and_any_speed_stays_stable() {
    // tread.kx 1e4 times the default at 1 ms substeps, at rest and at 10 and 60 m/s forward and
    // backward, rolling free and in slip: finite, within the friction's bound, and steady.
    let shear = ShearParameters { stiffness: 1e4 * ShearParameters::default().stiffness, ..Default::default() };
    let base = ContactParameters { substep: 1e-3, ..Default::default() };
    let r = TireParameters::default().radius;
    for speed in [0.0, 10.0, -10.0, 60.0, -60.0] {
        for kappa in [0.0, -0.05, 0.3] {
            let mut t = tire(with_shear(shear, base));
            let omega = if speed == 0.0 { kappa * 10.0 / r } else { (1.0 + kappa) * speed / r };
            let out = roll(&mut t, (speed, omega), DEFLECTION_4KN, (0.3, 1e-3));
            assert!(out.iter().all(|o| o.fx.is_finite() && o.fz.is_finite()), "{speed} {kappa}");
            // Shear at most mu Fz (and the normal force's own x part: none on a flat road), with
            // 5 % for the ring's dynamics.
            assert!(out.iter().all(|o| o.fx.abs() <= 1.05 * o.fz.abs() + 1.0), "{speed} {kappa}");
            // Steady over the last 0.1 s: within 2 % of the load.
            let tail = &out[200..];
            let (lo, hi) = tail.iter().fold((f64::MAX, f64::MIN), |(lo, hi), o| (lo.min(o.fx), hi.max(o.fx)));
            assert!(hi - lo < 0.02 * tail[0].fz, "{speed} {kappa}: {lo} .. {hi}");
        }
    }
}
