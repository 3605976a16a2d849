//! What the road tire warns about, once each, without refusing anything: a spin above the ring's
//! critical speed (Eq. 39), and a hub that travels further in a substep than the contact points
//! are apart.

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

/// The contact points' spacing along the road of the default contact: r 2 arc / (points - 1)
/// = 0.285 m 1.2 / 30 = 11.4 mm.
fn point_spacing() -> f64 {
    let c = road_tire::ContactParameters::default();
    0.285 * 2.0 * c.arc / (c.points - 1) as f64
}

/// Rolling at `vx` m/s on a flat road with one substep per 1 ms step.
fn rolling(vx: f64) -> RoadFmu {
    let fmu = RoadFmu::instantiate("quiet", ref_tire_road::guid(), None, false).expect("instantiate");
    assert_eq!(fmu.set_reals(&["hub.z", "hub.vx", "omega", "contact.h"], &[0.27, vx, vx / 0.27, 1e-3]), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK, "{}", last_message());
    take_messages();
    fmu
}

#[test]
fn a_hub_travelling_further_than_the_points_spacing_in_a_substep_warns_once() {
    assert!((point_spacing() - 0.0114).abs() < 1e-12);
    // The limit is 11.4 m/s for substeps of 1 ms: 1 % either side.
    let below = rolling(0.99 * point_spacing() / 1e-3);
    for k in 0..3 {
        assert_eq!(below.do_step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message());
    }
    let above = rolling(1.01 * point_spacing() / 1e-3);
    assert_eq!(above.do_step(0.0, 1e-3), WARNING);
    let text = last_message();
    assert!(text.contains("the hub travels 0.01151") && text.contains("at hub.vx = 11.51"), "{text}");
    assert!(text.contains("more than the contact points' spacing of 0.01139999"), "{text}");
    assert!(text.contains("set contact.h below 0.00099"), "{text}");
    assert_eq!(above.do_step(1e-3, 1e-3), OK, "once");
    // An acceleration that takes the speed over the limit by the step's end counts too.
    let accelerating = rolling(0.99 * point_spacing() / 1e-3);
    assert_eq!(accelerating.set_real("hub.ax", 500.0), OK);
    assert_eq!(accelerating.do_step(0.0, 1e-3), WARNING, "11.29 m/s + 500 m/s2 x 1 ms = 11.79 m/s");
}

/// The hub at rest on a flat road, 15 mm deflected, stepped in 1 ms steps with `set` giving the
/// hub's (x, vx) before each step k; returns each step's status and the messages.
fn driven(set: impl Fn(usize) -> (f64, f64), steps: usize) -> Vec<(fmu_kit::fmi2::fmi2Status, String)> {
    let fmu = RoadFmu::instantiate("quiet", ref_tire_road::guid(), None, false).expect("instantiate");
    assert_eq!(fmu.set_reals(&["hub.z"], &[0.27]), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK, "{}", last_message());
    take_messages();
    (0..steps)
        .map(|k| {
            let (x, vx) = set(k);
            assert_eq!(fmu.set_reals(&["hub.x", "hub.vx"], &[x, vx]), OK);
            let status = fmu.do_step(k as f64 * 1e-3, 1e-3);
            (status, take_messages().into_iter().map(|(_, m)| m).collect::<Vec<_>>().join("\n"))
        })
        .collect()
}

#[test]
fn a_hub_jumping_while_its_velocity_says_it_is_still_warns_once() {
    // hub.x driven from a table at 5 m/s, hub.vx left at 0: 5 mm a step.
    let runs = driven(|k| (5e-3 * k as f64, 0.0), 6);
    assert_eq!(runs[0].0, OK, "the first step has nothing to compare with");
    assert_eq!(runs[1].0, WARNING, "{:?}", runs[1]);
    assert!(
        runs[1].1.contains("hub.x was set to move at 5") && runs[1].1.contains("hub.vx says 0 m/s"),
        "{}",
        runs[1].1
    );
    assert!(runs[2..].iter().all(|(s, _)| *s == OK), "once: {runs:?}");
}

#[test]
fn positions_that_agree_with_their_velocities_are_quiet() {
    // The same table with its velocity: exact, explicit-Euler-like (vx one step late), and a
    // velocity 4 % off (within HUB_JUMP_FRACTION); and the velocity alone, the position
    // dead-reckoned, accelerating from 0 to 10 m/s in the 6 steps (hub.x not set again).
    for (what, lag, scale) in [("exact", 0.0, 1.0), ("late", 1.0, 1.0), ("4 % off", 0.0, 0.96)] {
        let speed = |k: f64| scale * (2.0 + 0.5 * k);
        let x = |k: usize| (0..k).map(|j| (2.0 + 0.5 * j as f64 + 0.25) * 1e-3).sum::<f64>();
        let runs = driven(|k| (x(k), speed(k as f64 - lag)), 6);
        assert!(runs.iter().all(|(s, _)| *s == OK), "{what}: {runs:?}");
    }
    let fmu = RoadFmu::instantiate("quiet", ref_tire_road::guid(), None, false).expect("instantiate");
    assert_eq!(fmu.set_reals(&["hub.z"], &[0.27]), OK);
    fmu.initialize();
    for k in 0..6 {
        assert_eq!(fmu.set_real("hub.vx", 10.0 * k as f64 / 5.0), OK);
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message());
    }
    // hub.x read back is dead-reckoned: the sum of vx h over the steps (0 + 2 + ... + 10 m/s).
    assert!((fmu.get_real("hub.x") - 30.0 * 1e-3).abs() < 1e-15, "{}", fmu.get_real("hub.x"));
}
