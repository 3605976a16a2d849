//! In-process tests of the exported FMI 2.0 functions: the lifecycle and every error path.

mod fmi_support;

use fmi_support::*;
use fmi_sys::fmi2::*;
use ref_ring::{Damping, Inputs, PropagatorKind, RingTire, TireParameters};
use ref_tire::fmi::exports::*;
use std::ffi::CString;

fn core_outputs(tire: &RingTire) -> Vec<f64> {
    let a = tire.axle_load();
    let c = tire.contact_deformation();
    vec![a.fx, a.fz, a.my, c.w, c.v, c.dw]
}

#[test]
fn lifecycle_matches_the_physics_core_bitwise() {
    for (code, kind) in [(1, PropagatorKind::Perturbation), (2, PropagatorKind::FullDamping)] {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_integer("propagator", code), OK);
        assert_eq!(fmu.set_real("damping.zeta", 0.05), OK);
        fmu.initialize();
        fmu.run(0.0, 1e-4, 500);
        let params = TireParameters { damping: Damping::ModalRatio(0.05), ..Default::default() };
        let mut tire = RingTire::new(params, kind).unwrap();
        tire.set_inputs(Inputs::paper_case()).unwrap();
        for _ in 0..500 {
            tire.step(1e-4).unwrap();
        }
        // Same arithmetic in the same order: equal to the last bit.
        assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), core_outputs(&tire));
        let profile = fmu.get_real("ring.w[1]");
        assert_eq!(profile, tire.radial_displacement_at(0.0));
        assert_eq!(fmu.get_real("ring.w[19]"), tire.radial_displacement_at(std::f64::consts::FRAC_PI_2));
        assert_eq!(fmu.terminate(), OK);
        // Values stay readable after termination.
        assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), core_outputs(&tire));
    }
}

#[test]
fn defaults_and_calculated_parameter() {
    let fmu = Fmu::new();
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.get_real("ring.r"), 0.285);
    assert_eq!(fmu.get_real("omega"), 200.0);
    assert_eq!(fmu.get_real("contact.Fz"), 1e4);
    // Eq. 39 for n = 1: sqrt((k_w + k_v) / (2 rho A)).
    assert!((fmu.get_real("omega_critical") - 504.774).abs() < 1e-3);
    // At rest before the first step.
    assert_eq!(fmu.get_real("axle.Fz"), 0.0);
}

#[test]
fn equilibrium_start_gives_the_steady_load_at_once() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer("propagator", 2), OK);
    assert_eq!(fmu.set_boolean("init.equilibrium", true), OK);
    fmu.initialize();
    let before = fmu.get_reals(&SCALAR_OUTPUTS);
    // Steady state: the axle carries the contact load (to rounding of the modal sums).
    assert!((before[1] - 1e4).abs() < 1e-8, "{before:?}");
    fmu.run(0.0, 1e-4, 100);
    let after = fmu.get_reals(&SCALAR_OUTPUTS);
    // Rounding over 100 steps of 31 modes, relative to each output's scale (load, moment arm,
    // deflection, and deflection times the highest modal frequency for the rate).
    let scales = [1e4, 1e4, 1e4 * 0.285, 0.03, 0.03, 0.03 * 3e5];
    for ((b, a), scale) in before.iter().zip(&after).zip(scales) {
        assert!((a - b).abs() <= 1e-12 * scale, "{before:?} -> {after:?}");
    }
}

#[test]
fn wrong_guid_is_refused_with_a_message() {
    let callbacks = callbacks();
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            c"{not-it}".as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let message = last_message();
    assert!(message.contains("{not-it}") && message.contains("GUID"), "{message}");
}

#[test]
fn null_callbacks_names_and_types_are_refused() {
    let guid = guid();
    // SAFETY: NULL functions must be refused without dereferencing.
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    let mut no_logger = callbacks();
    no_logger.logger = None;
    // SAFETY: callbacks without a logger.
    let c = unsafe {
        fmi2Instantiate(c"x".as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &no_logger, 0, 0)
    };
    assert!(c.is_null());
    let callbacks = callbacks();
    for name in [std::ptr::null(), c"".as_ptr()] {
        // SAFETY: NULL or empty name.
        let c = unsafe {
            fmi2Instantiate(name, fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0)
        };
        assert!(c.is_null());
        assert!(last_message().contains("instanceName"));
    }
    // SAFETY: model exchange is refused.
    let c = unsafe {
        fmi2Instantiate(c"x".as_ptr(), fmi2Type_fmi2ModelExchange, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0)
    };
    assert!(c.is_null());
    assert!(last_message().contains("co-simulation only"));
}

#[test]
fn any_resource_location_is_accepted() {
    let guid = guid();
    let callbacks = callbacks();
    for location in ["file:///x/resources", "file:/x", "file:////x", "not a uri", ""] {
        let location = CString::new(location).unwrap();
        // SAFETY: valid strings and callbacks.
        let c = unsafe {
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                location.as_ptr(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        // SAFETY: live component.
        unsafe { fmi2FreeInstance(c) };
    }
    // SAFETY: a missing resource location is legal.
    let c = unsafe {
        fmi2Instantiate(c"x".as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0)
    };
    assert!(!c.is_null());
    // SAFETY: live component.
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn non_finite_values_are_refused_and_the_state_stays_clean() {
    let reference = Fmu::new();
    reference.initialize();
    reference.run(0.0, 1e-4, 10);
    let fmu = Fmu::new();
    for name in ["ring.r", "ring.EI", "sidewall.kw", "damping.zeta", "contact.phi", "omega", "contact.Fz", "hub.az"] {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(fmu.set_real(name, bad), ERROR);
            let message = last_message();
            assert!(message.contains(name) && message.contains("not finite"), "{message}");
        }
    }
    fmu.initialize();
    let t = fmu.run(0.0, 1e-4, 5);
    assert_eq!(fmu.set_real("contact.Fz", f64::NAN), ERROR);
    assert_eq!(fmu.set_real("omega", f64::INFINITY), ERROR);
    fmu.run(t, 1e-4, 5);
    assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), reference.get_reals(&SCALAR_OUTPUTS));
}

#[test]
fn out_of_range_parameters_name_the_variable_and_value() {
    let fmu = Fmu::new();
    let cases: [(&str, f64); 8] = [
        ("ring.r", 0.0),
        ("ring.r", -0.3),
        ("ring.A", 0.0),
        ("ring.EI", -1.0),
        ("sidewall.kw", -1.0),
        ("sidewall.kv", -5.0),
        ("damping.zeta", 1.0),
        ("damping.zeta", -0.1),
    ];
    for (name, value) in cases {
        assert_eq!(fmu.set_real(name, value), ERROR, "{name} = {value}");
        let message = last_message();
        assert!(message.contains(name) && message.contains(&value.to_string()), "{message}");
    }
    for modes in [0, -3, 100_000_000] {
        assert_eq!(fmu.set_integer("modes", modes), ERROR);
        let message = last_message();
        assert!(message.contains("modes") && message.contains(&modes.to_string()), "{message}");
    }
    assert_eq!(fmu.set_integer("propagator", 3), ERROR);
    // The refused values were not taken.
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.get_real("ring.r"), 0.285);
    assert_eq!(fmu.exit_init(), OK);
}

#[test]
fn step_size_and_time_are_checked() {
    let fmu = Fmu::new();
    fmu.initialize();
    for h in [0.0, -1e-4, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.do_step(0.0, h), ERROR);
        assert!(last_message().contains("communicationStepSize"));
    }
    assert_eq!(fmu.do_step(1e-3, 1e-4), ERROR, "a gap in time");
    assert!(last_message().contains("does not match"));
    assert_eq!(fmu.do_step(0.0, 1e-4), OK);
    // A rounding-level mismatch is accepted: 0.1 + 0.2 style error.
    assert_eq!(fmu.do_step(1e-4 * (1.0 + 1e-13), 1e-4), OK);
    assert_eq!(fmu.do_step(1e-4, 1e-4), ERROR, "going back in time");
    // Variable step sizes are accepted.
    assert_eq!(fmu.do_step(2e-4, 3.7e-5), OK);
}

#[test]
fn null_arrays_and_unknown_references() {
    let fmu = Fmu::new();
    fmu.initialize();
    let r = vr("axle.Fz");
    let mut v = 0.0;
    // SAFETY: NULL arrays with nvr > 0 must be refused.
    unsafe {
        assert_eq!(fmi2GetReal(fmu.c, std::ptr::null(), 1, &mut v), ERROR);
        assert!(last_message().contains("vr is NULL"));
        assert_eq!(fmi2GetReal(fmu.c, &r, 1, std::ptr::null_mut()), ERROR);
        assert_eq!(fmi2SetReal(fmu.c, &r, 1, std::ptr::null()), ERROR);
        assert_eq!(fmi2SetInteger(fmu.c, std::ptr::null(), 2, std::ptr::null()), ERROR);
        // nvr = 0 with NULL arrays is a legal no-op.
        assert_eq!(fmi2GetReal(fmu.c, std::ptr::null(), 0, std::ptr::null_mut()), OK);
        assert_eq!(fmi2SetReal(fmu.c, std::ptr::null(), 0, std::ptr::null()), OK);
        let unknown = 10_000u32;
        assert_eq!(fmi2GetReal(fmu.c, &unknown, 1, &mut v), ERROR);
        assert!(last_message().contains("unknown value reference 10000"));
        let mut i = 0;
        assert_eq!(fmi2GetInteger(fmu.c, &r, 1, &mut i), ERROR);
        assert!(last_message().contains("not of type Integer"));
        let mut s: fmi2String = std::ptr::null();
        assert_eq!(fmi2GetString(fmu.c, &r, 1, &mut s), ERROR);
    }
}

#[test]
fn fixed_parameters_are_refused_after_initialization() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("ring.r", 0.3), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.set_real("ring.r", 0.29), OK, "fixed parameters may change in initialization mode");
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.set_real("ring.r", 0.31), ERROR);
    assert!(last_message().contains("ring.r is a fixed parameter"));
    assert_eq!(fmu.set_integer("modes", 10), ERROR);
    assert_eq!(fmu.set_real("omega", 100.0), OK, "inputs stay settable");
    assert_eq!(fmu.set_real("axle.Fz", 1.0), ERROR, "outputs are never settable");
    assert_eq!(fmu.get_real("ring.r"), 0.29);
}

#[test]
fn calls_in_the_wrong_state_are_refused() {
    let fmu = Fmu::new();
    assert_eq!(fmu.do_step(0.0, 1e-4), ERROR);
    assert!(last_message().contains("fmi2DoStep is not allowed in state instantiated"));
    assert_eq!(fmu.exit_init(), ERROR);
    assert_eq!(fmu.terminate(), ERROR);
    assert!(fmu.try_get_real("axle.Fz").is_err(), "fmi2GetReal before initialization mode");
    fmu.initialize();
    assert_eq!(fmu.setup(0.0), ERROR);
    assert_eq!(fmu.enter_init(), ERROR);
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), ERROR, "doStep after fmi2Terminate");
    assert!(last_message().contains("state terminated"));
    assert_eq!(fmu.terminate(), ERROR);
    // SAFETY: live component; model-exchange and unsupported functions return fmi2Error.
    unsafe {
        assert_eq!(fmi2EnterEventMode(fmu.c), ERROR);
        assert!(last_message().contains("co-simulation only"));
        assert_eq!(fmi2SetTime(fmu.c, 0.0), ERROR);
        assert_eq!(fmi2CancelStep(fmu.c), ERROR);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        // A NULL component is refused by every function.
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-4, 0), ERROR);
        assert_eq!(fmi2Reset(std::ptr::null_mut()), ERROR);
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn reset_then_initialization_equals_a_new_instance() {
    let fresh = Fmu::new();
    fresh.initialize();
    fresh.run(0.0, 1e-4, 50);
    let reused = Fmu::new();
    assert_eq!(reused.set_real("damping.zeta", 0.3), OK);
    reused.initialize();
    assert_eq!(reused.set_real("contact.Fz", 3e3), OK);
    reused.run(0.0, 1e-4, 20);
    assert_eq!(reused.reset(), OK);
    reused.initialize();
    reused.run(0.0, 1e-4, 50);
    assert_eq!(reused.get_reals(&SCALAR_OUTPUTS), fresh.get_reals(&SCALAR_OUTPUTS));
}

#[test]
fn fmu_states_round_trip_and_corruption_is_refused() {
    let fmu = Fmu::new();
    fmu.initialize();
    let t = fmu.run(0.0, 1e-4, 30);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let t_end = fmu.run(t, 1e-4, 30);
    let expected = fmu.get_reals(&SCALAR_OUTPUTS);
    // Restore the in-memory state and redo the steps.
    // SAFETY: a state made by this instance.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    fmu.run(t, 1e-4, 30);
    assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), expected);
    // Restore from bytes into another instance.
    let other = Fmu::new();
    let restored = other.deserialize(&bytes).expect("deserialize");
    // SAFETY: a state made by `other`.
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    assert_eq!(other.run(t, 1e-4, 30), t_end);
    assert_eq!(other.get_reals(&SCALAR_OUTPUTS), expected);
    // Truncated, bit-flipped and foreign bytes are refused.
    assert_eq!(other.deserialize(&bytes[..bytes.len() / 2]), Err(ERROR));
    assert!(last_message().contains("truncated"));
    let mut flipped = bytes.clone();
    let at = flipped.len() - 10;
    flipped[at] ^= 1;
    assert_eq!(other.deserialize(&flipped), Err(ERROR));
    assert!(last_message().contains("checksum"));
    assert_eq!(other.deserialize(b"{\"state\": 1}"), Err(ERROR));
    assert_eq!(other.deserialize(&[]), Err(ERROR));
    // A state pointer this instance did not make is refused without being read.
    // SAFETY: `state` belongs to `fmu`, not `other`; it must be refused by address.
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, ERROR);
    assert!(last_message().contains("not created by this instance"));
    let mut slot = state;
    // SAFETY: freeing a state made by this instance; the slot is cleared.
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut slot) }, OK);
    assert!(slot.is_null());
    // SAFETY: a freed state is refused by address.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, ERROR);
}

#[test]
fn supercritical_speed_warns_once() {
    let fmu = Fmu::new();
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-4), OK);
    assert_eq!(fmu.set_real("omega", 600.0), OK);
    take_messages();
    assert_eq!(fmu.do_step(1e-4, 1e-4), WARNING);
    let message = last_message();
    assert!(message.contains("omega_critical") && message.contains("grows"), "{message}");
    assert_eq!(fmu.do_step(2e-4, 1e-4), OK, "the warning is given once");
}

#[test]
fn logging_respects_logging_on_and_categories() {
    let quiet = Fmu::try_new("quiet", false).unwrap();
    take_messages();
    quiet.initialize();
    assert!(take_messages().is_empty(), "loggingOn = false: no event messages");
    assert_eq!(quiet.do_step(1.0, 1e-4), ERROR);
    assert_eq!(take_messages().len(), 1, "errors are always reported");
    let loud = Fmu::try_new("loud", true).unwrap();
    take_messages();
    loud.enter_init();
    loud.exit_init();
    assert!(take_messages().iter().any(|(_, m)| m.contains("initialized")));
    let categories = [c"logStatusError".as_ptr()];
    // SAFETY: one valid category string.
    assert_eq!(unsafe { fmi2SetDebugLogging(loud.c, 1, 1, categories.as_ptr()) }, OK);
    loud.reset();
    assert!(take_messages().is_empty(), "only logStatusError is on");
    let unknown = [c"logNope".as_ptr()];
    // SAFETY: one valid category string.
    assert_eq!(unsafe { fmi2SetDebugLogging(loud.c, 1, 1, unknown.as_ptr()) }, ERROR);
    assert!(last_message().contains("logNope"));
    // User text with printf directives is logged literally ("%s" format).
    assert_eq!(loud.set_real("contact.Fz", f64::NAN), ERROR);
    let name = CString::new("%s%n%x").unwrap();
    let callbacks = callbacks();
    let g = guid();
    // SAFETY: valid strings; the name holds printf directives that must not be interpreted.
    let c = unsafe {
        fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), std::ptr::null(), &callbacks, 0, 1)
    };
    assert!(!c.is_null());
    // SAFETY: live component.
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.0, 0), ERROR);
        fmi2FreeInstance(c);
    }
}

#[test]
fn platform_and_version() {
    // SAFETY: static strings.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(std::ffi::CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn input_derivatives_ramp_the_load_over_one_step() {
    // FOH: a ramp from 0 to 1e4 N over 1 ms, given as one step with a derivative, equals the
    // physics core's first-order hold.
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real("contact.Fz", 0.0), OK);
    fmu.initialize();
    let r = vr("contact.Fz");
    let order = 1;
    let rate = 1e7;
    // SAFETY: one element each.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &r, 1, &order, &rate) }, OK);
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
    tire.set_inputs(Inputs { contact_fz: 0.0, ..Inputs::paper_case() }).unwrap();
    tire.set_input_rates(Inputs { contact_fz: rate, ..Default::default() }).unwrap();
    tire.step(1e-3).unwrap();
    assert_eq!(fmu.get_reals(&SCALAR_OUTPUTS), core_outputs(&tire));
    assert_eq!(fmu.get_real("contact.Fz"), 1e4, "the input ends the step at its ramped value");
    let bad_order = 2;
    // SAFETY: one element each.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &r, 1, &bad_order, &rate) }, ERROR);
    let out = vr("axle.Fz");
    // SAFETY: one element each.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(fmu.c, &out, 1, &order, &rate) }, ERROR);
}

#[test]
fn instances_in_threads_match_sequential_runs_bitwise() {
    let run = |fz: f64| {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_real("contact.Fz", fz), OK);
        fmu.initialize();
        fmu.run(0.0, 1e-4, 200);
        fmu.get_reals(&SCALAR_OUTPUTS)
    };
    let loads: Vec<f64> = (0..8).map(|k| 1e3 * (k + 1) as f64).collect();
    let sequential: Vec<Vec<f64>> = loads.iter().map(|&f| run(f)).collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = loads.iter().map(|&f| s.spawn(move || run(f))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, parallel);
}

/// fmi2SetReal of inputs only and fmi2GetReal of scalar outputs only take short paths (an input
/// written by its slot; the six outputs read by theirs). A call with anything else in it takes the
/// checked path: it reads the same values, and a refused set keeps none of its values.
#[test]
fn short_and_checked_paths_agree() {
    let fmu = Fmu::new();
    fmu.initialize();
    fmu.run(0.0, 1e-4, 20);
    let short = fmu.get_reals(&SCALAR_OUTPUTS);
    let mut mixed = SCALAR_OUTPUTS.to_vec();
    mixed.push("ring.w[1]");
    let checked = fmu.get_reals(&mixed);
    assert_eq!(&checked[..SCALAR_OUTPUTS.len()], &short[..]);
    assert_ne!(short[1], 0.0, "the tire is loaded: {short:?}");

    let inputs = ["contact.Fz", "contact.Fx", "omega", "hub.ax", "hub.az"];
    let before = fmu.get_reals(&inputs);
    // A refused value anywhere in the call: nothing of it is set.
    assert_eq!(fmu.set_reals(&["contact.Fz", "axle.Fz"], &[2e4, 1.0]), ERROR);
    assert_eq!(fmu.set_reals(&["contact.Fz", "contact.Fx"], &[2e4, f64::NAN]), ERROR);
    assert_eq!(fmu.get_reals(&inputs), before);
    // Every input at once on the short path, read back exactly.
    let values = [1.25e4, -310.0, 150.0, 0.5, -2.0];
    assert_eq!(fmu.set_reals(&inputs, &values), OK);
    assert_eq!(fmu.get_reals(&inputs), values);
    // Inputs set with a parameter in the same call (the checked path) and on their own (the
    // short path) give the same run.
    let (checked_set, short_set) = (Fmu::new(), Fmu::new());
    for fmu in [&checked_set, &short_set] {
        assert_eq!(fmu.enter_init(), OK);
    }
    let with_parameter = ["contact.Fz", "contact.Fx", "damping.zeta"];
    assert_eq!(checked_set.set_reals(&with_parameter, &[1.25e4, -310.0, 0.05]), OK);
    assert_eq!(short_set.set_real("damping.zeta", 0.05), OK);
    assert_eq!(short_set.set_reals(&with_parameter[..2], &[1.25e4, -310.0]), OK);
    for fmu in [&checked_set, &short_set] {
        assert_eq!(fmu.exit_init(), OK);
        fmu.run(0.0, 1e-4, 20);
    }
    assert_eq!(checked_set.get_reals(&mixed), short_set.get_reals(&mixed));
    assert_ne!(checked_set.get_reals(&mixed), fmu.get_reals(&mixed));
}
