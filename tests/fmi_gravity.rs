//! The `gravity` parameter: the ring's weight on the hub, through the C ABI.
//!
//! In the hub's frame the ring feels -m (a_hub + g z_up) (ISO 8855, z up), so the FMU hands the
//! core hub.az + gravity. For a rigid translation d of the ring (the inextensible n = 1 mode) the
//! sidewall pushes back with integral_0^2pi (k_w cos^2 + k_v sin^2) d r dphi = pi r (k_w + k_v) d,
//! so at rest in equilibrium under its weight m g, with m = 2 pi r rho A:
//!
//! ```text
//! d = m g / (pi r (k_w + k_v)),   axle.Fz = -m g   (the ring pulls the hub down),
//! ```
//!
//! and the ring sags toward the road: contact.w = ring.w[1] = +d at the bottom (outward is down
//! there), ring.w[37] = -d at the top.

mod fmi_support;

use fmi_support::*;
use ref_tire::fmi::exports::{fmi2SetReal, fmi2SetRealInputDerivatives};
use std::f64::consts::PI;

const G: f64 = 9.81;

/// At rest (omega = 0, no contact force), with gravity, started at equilibrium.
fn resting(propagator: i32) -> Fmu {
    let fmu = Fmu::new();
    for (name, value) in [("omega", 0.0), ("contact.Fz", 0.0), ("contact.Fx", 0.0), ("gravity", G)] {
        assert_eq!(fmu.set_real(name, value), OK, "{name}");
    }
    assert_eq!(fmu.set_integer("propagator", propagator), OK);
    assert_eq!(fmu.set_boolean("init.equilibrium", true), OK);
    fmu.initialize();
    fmu
}

#[test]
fn at_rest_the_axle_carries_the_weight_of_the_ring() {
    let fmu = resting(2);
    let [r, rho, a, kw, kv] = ["ring.r", "ring.rho", "ring.A", "sidewall.kw", "sidewall.kv"].map(|n| fmu.get_real(n));
    let m = 2.0 * PI * r * rho * a;
    let d = m * G / (PI * r * (kw + kv));
    let [fx, fz, my, w, v, dw] = fmu.get_reals(&SCALAR_OUTPUTS).try_into().unwrap();
    println!("m = {m} kg, axle.Fz = {fz} N (expected {}), contact.w = {w} m (expected {d})", -m * G);
    // The steady state is the closed-form solution of mode n = 1 (a 2x2 complex solve), so only
    // rounding separates it from -m g = -64.08 N: a few ulp (1.4e-14 N each; 2e-14 N seen).
    assert!((fz + m * G).abs() < 1e-12, "axle.Fz = {fz}");
    assert!(fx.abs() < 1e-10 && my.abs() < 1e-10 && v.abs() < 1e-15 && dw == 0.0, "{fx} {my} {v} {dw}");
    // The sag d = 3.85e-5 m, to rounding (1e-12 relative).
    assert!((w - d).abs() < 1e-12 * d, "contact.w = {w}, d = {d}");
    assert_eq!(fmu.get_real("ring.w[1]"), w);
    assert!((fmu.get_real("ring.w[37]") + d).abs() < 1e-12 * d, "the top moves down as well");
    // hub.az reads back as set, without gravity.
    assert_eq!(fmu.get_real("hub.az"), 0.0);
    assert_eq!(fmu.get_real("gravity"), G);
}

#[test]
fn stepping_from_the_equilibrium_keeps_it() {
    // Each propagator keeps its own steady state (the default perturbation solution's is about
    // 1 % off -m g at zeta = 0.1, as under a contact load; see the README).
    for propagator in [1, 2] {
        let fmu = resting(propagator);
        let before = fmu.get_reals(&SCALAR_OUTPUTS);
        fmu.run(0.0, 1e-4, 1000);
        let after = fmu.get_reals(&SCALAR_OUTPUTS);
        // Rounding over 1000 steps of 31 modes, relative to each output's scale: the weight
        // (force and moment arm), the sag, and the sag times the highest modal frequency. Seen:
        // 2e-16 relative for axle.Fz, 1e-15 for contact.w.
        let scales = [64.0, 64.0, 64.0 * 0.285, 4e-5, 4e-5, 4e-5 * 3e5];
        println!("propagator {propagator}: {before:?} -> {after:?}");
        for ((b, a), scale) in before.iter().zip(&after).zip(scales) {
            assert!((a - b).abs() <= 1e-12 * scale, "propagator {propagator}: {before:?} -> {after:?}");
        }
    }
}

#[test]
fn gravity_acts_as_an_upward_hub_acceleration_and_hub_az_reads_back_as_set() {
    // Two instances, one with gravity, one feeding g into hub.az: the core sees the same inputs.
    let (with_gravity, with_hub_az) = (Fmu::new(), Fmu::new());
    assert_eq!(with_gravity.set_real("gravity", G), OK);
    assert_eq!(with_hub_az.set_real("hub.az", G), OK);
    for fmu in [&with_gravity, &with_hub_az] {
        assert_eq!(fmu.set_integer("propagator", 2), OK);
        assert_eq!(fmu.set_boolean("init.equilibrium", true), OK);
        fmu.initialize();
    }
    assert_eq!(with_gravity.outputs().unwrap(), with_hub_az.outputs().unwrap());
    // A ramp of hub.az over one step (an input derivative), then held.
    let (r, order, rate) = (vr("hub.az"), 1, 50.0);
    for fmu in [&with_gravity, &with_hub_az] {
        // SAFETY: a live component, one element each.
        let status = unsafe { fmi2SetRealInputDerivatives(fmu.c, &r, 1, &order, &rate) };
        assert_eq!(status, OK);
    }
    let t = with_gravity.run(0.0, 1e-4, 50);
    assert_eq!(with_hub_az.run(0.0, 1e-4, 50), t);
    assert_eq!(with_gravity.outputs().unwrap(), with_hub_az.outputs().unwrap());
    // hub.az is what the importer set, ramped: 0 + 50 * 1e-4 (not g + 0.005 - g).
    assert_eq!(with_gravity.get_real("hub.az"), rate * 1e-4);
    assert_eq!(with_hub_az.get_real("hub.az"), G + rate * 1e-4);
    // The ring's weight on the hub (exact propagator): axle.Fz = contact.Fz - m (hub.az + g), to
    // within the transient the 0.005 m/s2 ramp starts (m * 0.005 = 0.03 N, at most doubled).
    let m = 2.0 * PI * 0.285 * 2280.0 * 0.0016;
    let fz = with_gravity.get_real("axle.Fz");
    assert!((fz - (1e4 - m * (G + rate * 1e-4))).abs() < 0.1, "axle.Fz = {fz}");
}

#[test]
fn gravity_is_validated_like_the_other_parameters() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("gravity", -1.0), ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetReal: gravity = -1 is out of range: it must be finite and >= 0; the value was not set"
    );
    assert_eq!(fmu.set_real("gravity", f64::NAN), ERROR);
    assert!(last_message().contains("gravity = NaN is not finite"));
    // All or nothing: a refused value in the same call undoes gravity.
    let (vrs, values) = ([vr("gravity"), vr("ring.r")], [G, -1.0]);
    // SAFETY: a live component, arrays of equal length.
    assert_eq!(unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, values.as_ptr()) }, ERROR);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.get_real("gravity"), 0.0);
    // Fixed: set before fmi2ExitInitializationMode only.
    assert_eq!(fmu.set_real("gravity", G), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.set_real("gravity", 1.0), ERROR);
    assert!(last_message().contains("gravity is a fixed parameter"));
    // Reset returns to 0.
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.get_real("gravity"), 0.0);
}

#[test]
fn an_overflowing_sum_is_refused_with_the_overflow_message() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("gravity", f64::MAX), OK);
    assert_eq!(fmu.set_real("hub.az", f64::MAX), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.try_get_real("axle.Fz"), Err(ERROR));
    let message = last_message();
    assert!(message.contains("hub.az + gravity") && message.contains("too large to represent"), "{message}");
    assert_eq!(fmu.exit_init(), ERROR);
    assert!(last_message().contains("too large to represent"));
    assert_eq!(fmu.set_real("hub.az", 0.0), OK);
    assert_eq!(fmu.exit_init(), OK);
}

#[test]
fn gravity_survives_a_serialized_fmu_state() {
    let fmu = resting(2);
    fmu.run(0.0, 1e-4, 10);
    let bytes = fmu.serialize(fmu.get_state());
    let other = Fmu::new();
    let state = other.deserialize(&bytes).expect("a valid state");
    assert_eq!(other.set_state(state), OK);
    assert_eq!(other.get_real("gravity"), G);
    let t = fmu.run(1e-3, 1e-4, 10);
    assert_eq!(other.run(1e-3, 1e-4, 10), t);
    assert_eq!(other.outputs().unwrap(), fmu.outputs().unwrap());
    // A negative gravity forged into a state is refused.
    let forged = forge(&bytes, |p| p["gravity"] = (-1.0).into());
    assert_eq!(other.deserialize(&forged), Err(ERROR));
    assert!(last_message().contains("invalid parameter: gravity = -1"));
}
