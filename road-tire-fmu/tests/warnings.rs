//! What the road tire warns about, once each, without refusing anything: a spin above the ring's
//! critical speed (Eq. 39).

mod support;

use support::*;

/// Eq. 39 of the road tire's ring (the default ring; its contact angle is not used).
fn eq39() -> f64 {
    let ring = ref_ring::TireParameters { contact_angle: 0.0, ..Default::default() };
    ref_ring::modal::critical_speed(&ring).unwrap()
}

/// Instantiated without loggingOn (as fmpy and libcosim do by default), the hub at rest on a flat
/// road under 15 mm of deflection, spinning at `omega`.
fn spinning(omega: f64) -> RoadFmu {
    let fmu = RoadFmu::instantiate("quiet", ref_tire_road::guid(), None, false).expect("instantiate");
    assert_eq!(fmu.set_reals(&["hub.z", "omega"], &[0.27, omega]), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    take_messages();
    fmu
}

#[test]
fn omega_critical_is_eq_39_of_the_ring_parameters() {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    // The README's 504.77 rad/s of the default tire, to its printed digits.
    assert!((fmu.get_real("omega_critical") - 504.77).abs() < 0.005, "{}", fmu.get_real("omega_critical"));
    assert_eq!(fmu.get_real("omega_critical"), eq39());
    // It follows the ring's parameters: Eq. 39 grows with k_v (every term of its numerator is
    // negative, and -k_v r^4 the more so).
    assert_eq!(fmu.set_real("sidewall.kv", 4e5), OK);
    let stiffer = ref_ring::TireParameters { contact_angle: 0.0, tangential_stiffness: 4e5, ..Default::default() };
    assert_eq!(fmu.get_real("omega_critical"), ref_ring::modal::critical_speed(&stiffer).unwrap());
    assert!(fmu.get_real("omega_critical") > eq39());
}

#[test]
fn a_start_above_the_critical_speed_warns_once_naming_the_speed_and_the_limit() {
    let fmu = spinning(510.0);
    assert_eq!(fmu.exit_init(), WARNING);
    let text = last_message();
    let expected = format!("omega = 510 rad/s exceeds omega_critical = {} rad/s", eq39());
    assert!(text.contains(&expected) && text.contains("grows"), "{text}");
    // Nothing is refused, and the warning is not repeated.
    for k in 0..5 {
        assert_eq!(fmu.do_step(k as f64 * 1e-4, 1e-4), OK, "step {k}: {}", last_message());
    }
}

#[test]
fn a_spin_raised_above_the_critical_speed_warns_at_the_next_step_once() {
    let fmu = spinning(500.0);
    assert_eq!(fmu.exit_init(), OK, "{}", last_message());
    assert_eq!(fmu.do_step(0.0, 1e-4), OK, "just below the limit: {}", last_message());
    assert_eq!(fmu.set_real("omega", -600.0), OK);
    assert_eq!(fmu.do_step(1e-4, 1e-4), WARNING);
    assert!(last_message().contains("omega = -600 rad/s exceeds omega_critical"), "{}", last_message());
    assert_eq!(fmu.do_step(2e-4, 1e-4), OK);
    // The flag is kept in an FMU state and cleared by fmi2Reset.
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.set_reals(&["hub.z", "omega"], &[0.27, 600.0]), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), WARNING, "after reset the warning is given again");
}
