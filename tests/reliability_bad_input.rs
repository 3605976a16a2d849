//! The tire's bad input beyond the conformance suite of fmu_kit::testing (tests/fmi_conformance.rs,
//! which covers every function in every state, NaN and infinity for every Real, out-of-range
//! Integers, NULL arrays, unknown value references, corrupted and foreign FMU states for any
//! model): the tire's own parameter ranges and messages, extreme but legal parameters, absurd
//! inputs refused at the step, its fixed parameters, communication points, the content of its
//! serialized state, and the response above the critical speed. Each refusal must come with
//! fmi2Error and a log line naming the variable and the value, and must not disturb the state.

mod fmi_support;

use fmi_support::*;
use fmi_sys::fmi2::*;
use ref_ring::{Damping, TireParameters, modal};
use ref_tire::fmi::TireModel;
use ref_tire::fmi::exports::*;
use std::ffi::CString;

// ---------------------------------------------------------------------------------------------
// Instantiation

#[test]
fn odd_resource_locations_are_accepted() {
    // No params.json is found in any of them: the default tire, which needs no resources.
    let g = guid();
    let callbacks = callbacks();
    let latin1 = CString::new(vec![b'{', 0xE9, b'}']).unwrap();
    let long = CString::new("file:///".to_owned() + &"r/".repeat(50_000)).unwrap();
    for location in [latin1.as_ptr(), long.as_ptr(), c"file://host/share/x".as_ptr(), c"%s%n".as_ptr()] {
        // SAFETY: NUL-terminated strings and valid callbacks, which the FMU copies.
        let c = unsafe {
            fmi2Instantiate(c"x".as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), location, &callbacks, 0, 1)
        };
        assert!(!c.is_null(), "{}", last_message());
        // SAFETY: live component, freed once.
        unsafe { fmi2FreeInstance(c) };
    }
}

// ---------------------------------------------------------------------------------------------
// Out-of-range and extreme values

#[test]
fn out_of_range_parameters_not_covered_by_the_lifecycle_tests() {
    // In initialization mode, where parameters can still be set and values read back.
    // The suite drives every Real parameter and input of the tire: there are at least 16.
    assert!(settable_reals::<TireModel>().len() >= 16);
    let fmu = Fmu::in_state(State::InitializationMode);
    let defaults = fmu.settable_values();
    let reals: [(&str, f64); 10] = [
        ("ring.b", 0.0),
        ("ring.b", -0.16),
        ("ring.h", 0.0),
        ("ring.A", -1e-3),
        ("ring.rho", 0.0),
        ("ring.rho", -2280.0),
        ("p0", -1.0),
        ("damping.zeta", 1.5),
        ("damping.zeta", -1e-300),
        ("ring.EI", 0.0),
    ];
    for (name, value) in reals {
        assert_eq!(fmu.set_real(name, value), ERROR, "{name} = {value}");
        let message = last_message();
        assert!(message.contains(name) && message.contains(&value.to_string()), "{message}");
        assert!(message.contains("out of range"), "{message}");
    }
    for modes in [i32::MIN, -1, 1001, i32::MAX] {
        assert_eq!(fmu.set_integer("modes", modes), ERROR);
        let message = last_message();
        assert!(message.contains("modes") && message.contains(&modes.to_string()), "{message}");
    }
    for code in [0, -1, 3, i32::MAX] {
        assert_eq!(fmu.set_integer("propagator", code), ERROR);
        let message = last_message();
        assert!(message.contains("propagator") && message.contains(&code.to_string()), "{message}");
    }
    assert_eq!(fmu.settable_values(), defaults, "no refused value was taken");
    assert_eq!(fmu.get_real("ring.r"), 0.285);
    // The edges of the ranges are accepted.
    for (name, value) in [("damping.zeta", 0.0), ("sidewall.kw", 0.0), ("sidewall.kv", 0.0), ("p0", 0.0)] {
        assert_eq!(fmu.set_real(name, value), OK, "{name} = {value}");
    }
    for modes in [1, 1000] {
        assert_eq!(fmu.set_integer("modes", modes), OK);
    }
}

#[test]
fn extreme_but_legal_parameters_never_give_nan() {
    // Each is inside its documented range; the model may refuse to step (a diverging or
    // meaningless response), but never with a non-finite output or a crash.
    let cases: [(&str, f64); 8] = [
        ("ring.r", 1e-300),
        ("ring.r", 1e300),
        ("ring.rho", 1e-300),
        ("ring.rho", 1e300),
        ("ring.EI", 1e300),
        ("sidewall.kw", 1e300),
        ("contact.phi", 1e300),
        ("damping.zeta", 1.0 - f64::EPSILON),
    ];
    for (name, value) in cases {
        for modes in [1, 30] {
            let fmu = Fmu::new();
            assert_eq!(fmu.set_real(name, value), OK, "{name} = {value}");
            assert_eq!(fmu.set_integer("modes", modes), OK);
            assert_eq!(fmu.setup(0.0), OK);
            assert_eq!(fmu.enter_init(), OK);
            let exit = fmu.exit_init();
            assert!([OK, WARNING, ERROR].contains(&exit), "{name} = {value}: {exit}");
            take_messages();
            if exit == ERROR {
                continue;
            }
            let mut t = 0.0;
            for _ in 0..20 {
                let status = fmu.do_step(t, 1e-3);
                match status {
                    OK | WARNING => t += 1e-3,
                    _ => {
                        assert_eq!(status, ERROR);
                        assert!(!last_message().is_empty(), "an error without a message");
                    }
                }
                match fmu.outputs() {
                    Ok(values) => assert!(values.iter().all(|v| v.is_finite()), "{name} = {value}: {values:?}"),
                    Err(status) => {
                        assert_eq!(status, ERROR);
                        assert!(last_message().contains("too large to represent"));
                    }
                }
            }
        }
    }
}

#[test]
fn absurd_finite_inputs_are_refused_at_the_step_and_undone() {
    // Finite inputs are accepted when set; if they make the step overflow, the step is refused and
    // the tire is left exactly as it was (its modal models included), so that putting the input
    // back continues the undisturbed run bitwise.
    let reference = Fmu::in_state(State::StepComplete);
    let fmu = Fmu::in_state(State::StepComplete);
    let t = 3e-4;
    // (A contact force of 1e308 N is not among them: its hold response, about 1e-6 m/N, keeps the
    // outputs of one step representable.)
    for (name, absurd) in [("omega", 1e307), ("omega", -1e300), ("hub.az", -1e308)] {
        let normal = fmu.get_real(name);
        assert_eq!(fmu.set_real(name, absurd), OK);
        assert_eq!(fmu.do_step(t, 1e-4), ERROR, "{name} = {absurd}");
        let message = last_message();
        assert!(message.contains("fmi2DoStep") && message.contains("not updated"), "{message}");
        let outputs = fmu.outputs().expect("the outputs of the kept state");
        assert_eq!(outputs, reference.outputs().unwrap(), "{name} = {absurd}");
        assert_eq!(fmu.set_real(name, normal), OK);
    }
    assert_eq!(fmu.run(t, 1e-4, 20), reference.run(t, 1e-4, 20));
    assert_eq!(fmu.outputs().unwrap(), reference.outputs().unwrap());
}

// ---------------------------------------------------------------------------------------------
// Multi-value calls, fixed parameters

#[test]
fn a_refused_value_keeps_the_whole_call_unset() {
    let fmu = Fmu::in_state(State::StepComplete);
    let vrs = [vr("contact.Fz"), vr("contact.Fx"), vr("omega")];
    // SAFETY: three elements each.
    assert_eq!(unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 3, [5e3, 200.0, f64::NAN].as_ptr()) }, ERROR);
    assert!(last_message().contains("omega = NaN"));
    assert_eq!([fmu.get_real("contact.Fz"), fmu.get_real("contact.Fx"), fmu.get_real("omega")], [1e4, 0.0, 200.0]);
    // The same for input derivatives: a bad order in the second element keeps the first unset.
    let orders = [1, 2];
    // SAFETY: two elements each.
    let status = unsafe { fmi2SetRealInputDerivatives(fmu.c, vrs.as_ptr(), 2, orders.as_ptr(), [1e6, 1e6].as_ptr()) };
    assert_eq!(status, ERROR);
    let reference = Fmu::in_state(State::StepComplete);
    assert_eq!(fmu.run(3e-4, 1e-4, 5), reference.run(3e-4, 1e-4, 5));
    assert_eq!(fmu.outputs().unwrap(), reference.outputs().unwrap(), "the first derivative was not kept");
    // Integers and Booleans likewise, before initialization.
    let fmu = Fmu::new();
    let ints = [vr("modes"), vr("propagator")];
    // SAFETY: two elements each.
    assert_eq!(unsafe { fmi2SetInteger(fmu.c, ints.as_ptr(), 2, [12, 9].as_ptr()) }, ERROR);
    assert!(last_message().contains("propagator = 9"));
    assert_eq!(fmu.enter_init(), OK);
    // The tire's own check refuses a parameter after an input: the input is not kept either.
    let mixed = [vr("contact.Fz"), vr("ring.r")];
    // SAFETY: two elements each.
    assert_eq!(unsafe { fmi2SetReal(fmu.c, mixed.as_ptr(), 2, [5e3, -1.0].as_ptr()) }, ERROR);
    assert!(last_message().contains("ring.r = -1 is out of range"));
    assert_eq!(fmu.get_real("contact.Fz"), 1e4);
    let mut modes = 0;
    // SAFETY: one element each.
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &ints[0], 1, &mut modes) }, OK);
    assert_eq!(modes, 30);
}

#[test]
fn fixed_parameters_and_outputs_are_refused_with_name_and_value() {
    let fmu = Fmu::in_state(State::StepComplete);
    assert_eq!(fmu.set_boolean("init.equilibrium", true), ERROR);
    let message = last_message();
    assert!(message.contains("init.equilibrium is a fixed parameter") && message.contains("true"), "{message}");
    assert_eq!(fmu.set_integer("propagator", 2), ERROR);
    assert!(last_message().contains("propagator is a fixed parameter"));
    assert_eq!(fmu.set_real("contact.phi", 0.5), ERROR);
    let message = last_message();
    assert!(message.contains("contact.phi is a fixed parameter") && message.contains("0.5"), "{message}");
    assert_eq!(fmu.set_real("ring.r", 0.31), ERROR);
    assert!(last_message().contains("0.31"), "the value is named");
    // A calculated parameter and the outputs are never settable, in any settable state.
    for state in [State::Instantiated, State::InitializationMode, State::StepComplete] {
        let fmu = Fmu::in_state(state);
        for name in ["omega_critical", "axle.Fz", "ring.w[72]"] {
            assert_eq!(fmu.set_real(name, 1.25), ERROR);
            let message = last_message();
            assert!(
                message.contains(name) && message.contains("cannot be set") && message.contains("1.25"),
                "{message}"
            );
        }
    }
    // After termination no set is allowed at all.
    let fmu = Fmu::in_state(State::Terminated);
    assert_eq!(fmu.set_real("contact.Fz", 1.0), ERROR);
    assert!(last_message().contains("fmi2SetReal is not allowed in state terminated"));
    assert_eq!(fmu.get_real("ring.r"), 0.285);
}

// ---------------------------------------------------------------------------------------------
// Time

#[test]
fn communication_points_that_are_not_finite_or_overflow() {
    let fmu = Fmu::in_state(State::StepComplete);
    let t = fmu.time().unwrap();
    for (cp, h, needle) in [
        (f64::NAN, 1e-4, "is not finite"),
        (f64::INFINITY, 1e-4, "is not finite"),
        (f64::MAX, f64::MAX, "is not finite"),
        (-f64::MAX, 1e-4, "does not match"),
        (1e300, 1e-4, "does not match"),
        // Legal, but the ring turns by an angle beyond any double within the step.
        (t, f64::MAX, "grows without bound"),
    ] {
        assert_eq!(fmu.do_step(cp, h), ERROR, "{cp} {h}");
        let message = last_message();
        assert!(message.contains(needle), "{message}");
    }
    // Starting near the largest time, a step that would overflow the time is refused.
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(1e308), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.do_step(1e308, 1e308), ERROR);
    assert!(last_message().contains("is not finite"));
    assert_eq!(fmu.time(), Some(1e308), "the time did not move");
    for start in [f64::NAN, f64::INFINITY] {
        let fmu = Fmu::new();
        assert_eq!(fmu.setup(start), ERROR);
        assert!(last_message().contains(&format!("startTime = {start}")));
    }
    let fmu = Fmu::new();
    // SAFETY: live component.
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 1, 1e-6, 1.0, 1, 0.5) }, ERROR, "stop before start");
    assert!(last_message().contains("stopTime = 0.5"));
}

// ---------------------------------------------------------------------------------------------
// The content of serialized FMU states

fn stepped() -> (Fmu, Vec<u8>, f64) {
    let fmu = Fmu::new();
    fmu.initialize();
    let t = fmu.run(0.0, 1e-4, 25);
    let bytes = fmu.serialize(fmu.get_state());
    (fmu, bytes, t)
}

#[test]
fn well_formed_states_with_bad_content_are_refused() {
    let (fmu, bytes, _) = stepped();
    let expected = fmu.outputs().unwrap();
    type Edit = fn(&mut serde_json::Value);
    // (Another GUID, an unknown FMI state and another format version: see the suite's
    // foreign_bytes_are_refused.)
    let cases: [(&str, Edit, &str); 7] = [
        ("fewer modes", |p| p["params"]["modes"] = 5.into(), "number of modes differs"),
        ("no modes", |p| p["params"]["modes"] = 0.into(), "invalid parameter"),
        ("negative radius", |p| p["params"]["radius"] = (-0.285).into(), "invalid parameter"),
        ("zeta of 1", |p| p["params"]["damping"]["ModalRatio"] = 1.0.into(), "invalid parameter"),
        ("ring angle out of range", |p| p["tire"]["ring_angle"] = 7.0.into(), "out of range"),
        ("stepping without a tire", |p| p["tire"] = serde_json::Value::Null, "inconsistent"),
        ("a string for a number", |p| p["inputs"]["omega"] = "200".into(), "malformed"),
    ];
    for (what, edit, needle) in cases {
        assert_eq!(fmu.deserialize(&forge(&bytes, edit)), Err(ERROR), "{what}");
        let message = last_message();
        assert!(message.contains(needle), "{what}: {message}");
    }
    // JSON cannot hold NaN or infinity; a number too large for a double is refused as well.
    let json = String::from_utf8(bytes[SNAPSHOT_HEADER..].to_vec()).unwrap();
    let huge = json.replacen("\"omega\":200.0", "\"omega\":1e999", 1);
    assert_ne!(huge, json);
    assert_eq!(fmu.deserialize(&envelope(&bytes[..12], huge.as_bytes())), Err(ERROR));
    assert!(last_message().contains("malformed"));
    assert_eq!(fmu.outputs().unwrap(), expected);
}

#[test]
fn a_state_whose_outputs_overflow_is_taken_but_its_outputs_are_refused() {
    // Finite mode values (JSON holds them) whose sidewall force overflows: fmi2GetReal's short
    // path (which trusts the core's flag) falls back to the checked one, which names the output.
    let (fmu, bytes, _) = stepped();
    let forged = forge(&bytes, |p| p["tire"]["held_modes"][1] = serde_json::json!([1e308, 1e308, 1e308, 1e308]));
    let state = fmu.deserialize(&forged).expect("finite values are a valid state");
    assert_eq!(fmu.set_state(state), OK);
    assert_eq!(fmu.try_get_real("axle.Fz"), Err(ERROR));
    let message = last_message();
    assert!(message.contains("axle.Fz") && message.contains("too large to represent"), "{message}");
    assert_eq!(fmu.outputs(), Err(ERROR));
}

// ---------------------------------------------------------------------------------------------
// Above the critical speed

#[test]
fn supercritical_with_damping_the_growth_is_reported_and_never_returned_as_inf() {
    let zeta = 0.1;
    let omega = 600.0;
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("omega", omega), OK);
    assert_eq!(fmu.set_real("damping.zeta", zeta), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    take_messages();
    // Supercritical from the start: the warning comes with exitInitializationMode.
    assert_eq!(fmu.exit_init(), WARNING);
    let message = last_message();
    assert!(message.contains("omega = 600") && message.contains("omega_critical = 504.77"), "{message}");
    assert!(message.contains("grows exponentially"), "{message}");
    // The n = 1 growth rate the perturbation solution has at this speed (Table 4 with Omega
    // beyond Eq. 39); the axle force overflows when e^(rate t) times the load reaches f64::MAX.
    let params = TireParameters { damping: Damping::ModalRatio(zeta), ..Default::default() };
    let rate = modal::decay_rates(&params, 1, -omega).into_iter().fold(f64::MIN, f64::max);
    assert!(rate > 0.0, "a growing mode");
    let predicted = (f64::MAX / 1e4).ln() / rate;
    let h = 1e-2;
    let mut t = 0.0;
    let mut largest = 0.0f64;
    let mut scalars = fmu.get_reals(&SCALAR_OUTPUTS);
    let failure = loop {
        let status = fmu.do_step(t, h);
        if status == ERROR {
            break last_message();
        }
        assert_eq!(status, OK, "the warning is given once; t = {t}");
        t += h;
        // A step is only taken if its scalar outputs are finite.
        scalars = fmu.get_reals(&SCALAR_OUTPUTS);
        assert!(scalars.iter().all(|v| v.is_finite()), "t = {t}: {scalars:?}");
        largest = largest.max(scalars[1].abs());
        match fmu.outputs() {
            Ok(values) => assert!(values.iter().all(|v| v.is_finite()), "t = {t}: {values:?}"),
            // A profile point may overflow first: refused, with the reason.
            Err(status) => {
                assert_eq!(status, ERROR);
                assert!(last_message().contains("too large to represent"));
            }
        }
        assert!(t < 3.0 * predicted, "no overflow by t = {t}");
    };
    assert!(failure.contains("fmi2DoStep") && failure.contains("not"), "{failure}");
    assert!(failure.contains("too large to represent") || failure.contains("grows without bound"), "{failure}");
    // The response really grew: from the 1e4 N load to near the largest double.
    assert!(largest > 1e300, "{largest}");
    // The overflow comes when the n = 1 rate predicts it. The prefactor of the growing mode is of
    // the order of the load (within 1e3 either way), which moves the time by ln(1e3)/rate, 1 %.
    assert!((t - predicted).abs() < 0.05 * predicted, "overflow at {t} s, predicted {predicted} s");
    // The refused step kept the state: the outputs are those before it, and a retry fails the same
    // way. Reset gives a working instance again.
    assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), scalars);
    assert_eq!(fmu.time(), Some(t));
    assert_eq!(fmu.do_step(t, h), ERROR);
    assert_eq!(last_message(), failure);
    assert_eq!(fmu.reset(), OK);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, h), OK);
}

#[test]
fn supercritical_without_damping_stays_bounded_and_says_so() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("damping.zeta", 0.0), OK);
    fmu.initialize();
    assert_eq!(fmu.set_real("omega", 600.0), OK);
    take_messages();
    assert_eq!(fmu.do_step(0.0, 1e-3), WARNING);
    assert!(last_message().contains("stays bounded"));
    let mut t = 1e-3;
    let mut largest = 0.0f64;
    for _ in 0..20_000 {
        assert_eq!(fmu.do_step(t, 1e-3), OK);
        t += 1e-3;
        largest = largest.max(fmu.get_real("axle.Fz").abs());
    }
    // Undamped, from rest under a constant load, the hub force is -f (1 - cos(omega_hat_1 t)) at
    // every speed (Eq. 26; only n = 1 loads the hub): it never exceeds 2 f, here to rounding.
    assert!(largest <= 2e4 * (1.0 + 1e-9), "{largest}");
    assert!(largest > 1.99e4, "the response did swing: {largest}");
}

// ---------------------------------------------------------------------------------------------
// Reset

#[test]
fn reset_in_every_state_then_a_fresh_initialization_equals_a_new_instance() {
    let fresh = Fmu::new();
    fresh.initialize();
    fresh.run(0.0, 1e-4, 40);
    let expected = fresh.outputs().unwrap();
    for state in STATES {
        let fmu = Fmu::in_state(state);
        // Change everything a reset must undo, where the state allows it.
        if matches!(state, State::Instantiated | State::InitializationMode) {
            assert_eq!(fmu.set_integer("modes", 12), OK);
            assert_eq!(fmu.set_integer("propagator", 2), OK);
            assert_eq!(fmu.set_boolean("init.equilibrium", true), OK);
            assert_eq!(fmu.set_real("sidewall.kw", 1e6), OK);
        }
        if state != State::Terminated && state != State::Error {
            assert_eq!(fmu.set_real("contact.Fx", 500.0), OK);
            let r = vr("contact.Fz");
            // SAFETY: one element each.
            assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &r, 1, &1, &1e5) }, OK);
        }
        assert_eq!(fmu.reset(), OK, "{state:?}");
        fmu.initialize();
        fmu.run(0.0, 1e-4, 40);
        assert_eq!(fmu.outputs().unwrap(), expected, "reset in state {state:?}");
        assert_eq!(fmu.settable_values(), fresh.settable_values());
    }
}

#[test]
fn parameter_sets_without_static_stiffness_are_refused_naming_them() {
    // Each value is in its range; together they leave a mode with k_n(0) = 0 (Eq. 13), and the
    // ring would drift (n = 1) or turn (n = 0) without bound under the load.
    let cases: [(&[(&str, f64)], &str); 2] = [
        (&[("sidewall.kw", 0.0), ("sidewall.kv", 0.0)], "sidewall.kw = 0 and sidewall.kv = 0"),
        (&[("sidewall.kv", 0.0)], "sidewall.kv = 0: the ring has no static stiffness against turning"),
    ];
    for (values, expected) in cases {
        for equilibrium in [true, false] {
            let fmu = Fmu::new();
            for &(name, value) in values {
                assert_eq!(fmu.set_real(name, value), OK, "{name} = {value} alone is allowed");
            }
            assert_eq!(fmu.set_boolean("init.equilibrium", equilibrium), OK);
            assert_eq!(fmu.setup(0.0), OK);
            assert_eq!(fmu.enter_init(), OK);
            assert_eq!(fmu.exit_init(), ERROR, "{values:?}");
            let message = last_message();
            assert!(message.contains(expected), "{message}");
        }
    }
    // k_w = 0 alone leaves every mode stiff (k_1 = k_v): accepted and stepped (below its critical
    // speed of 173 rad/s).
    let fmu = Fmu::new();
    assert_eq!(fmu.set_reals(&["sidewall.kw", "omega"], &[0.0, 100.0]), OK);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-3), OK, "{}", last_message());
}
