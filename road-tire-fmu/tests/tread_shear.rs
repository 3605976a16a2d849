//! The tread in shear through the FMU (docs/road.md, "Tread shear"): off by default, braking and
//! driving forces with `tread.shear` on, the slip output, and FMU states that carry the bristles.

mod support;

use support::*;

const R: f64 = 0.285;
/// The hub 19 mm below the unloaded radius: 4 kN on the flat road.
const HUB_Z: f64 = R - 0.019;

/// An instance on the flat road at 10 m/s with the spin `omega`, initialized, `shear` set.
fn rolling(shear: Option<bool>, omega: f64) -> RoadFmu {
    let fmu = RoadFmu::instantiate("shear", ref_tire_road::guid(), None, true).expect("instantiate");
    if let Some(shear) = shear {
        assert_eq!(fmu.set_boolean("tread.shear", shear), OK, "{}", last_message());
    }
    assert_eq!(fmu.set_reals(&["hub.z", "hub.vx", "omega"], &[HUB_Z, 10.0, omega]), OK);
    fmu.initialize();
    fmu
}

/// `steps` steps of 1 ms with the hub moving at 10 m/s.
fn roll(fmu: &RoadFmu, from: usize, steps: usize) {
    for k in from..from + steps {
        let t = k as f64 * 1e-3;
        assert_eq!(fmu.set_real("hub.x", 10.0 * t), OK);
        assert_eq!(fmu.do_step(t, 1e-3), OK, "{}", last_message());
    }
}

#[test]
fn the_shear_is_off_by_default_and_its_switch_gives_the_frictionless_tire_without_friction() {
    let braked = 0.99 * 10.0 / R;
    let plain = rolling(None, braked);
    assert_eq!(plain.get_real("tread.mu"), 1.0);
    roll(&plain, 0, 100);
    // Off: no longitudinal force on a flat road, nothing slides, whatever the slip.
    assert_eq!(plain.get_real("contact.Fx"), 0.0);
    assert_eq!(plain.get_real("contact.sliding"), 0.0);
    // Switched on with tread.mu = 0: the same outputs, bit for bit.
    let off = RoadFmu::instantiate("shear", ref_tire_road::guid(), None, true).expect("instantiate");
    assert_eq!(off.set_boolean("tread.shear", true), OK);
    assert_eq!(off.set_real("tread.mu_slide", 0.0), OK);
    assert_eq!(off.set_real("tread.mu", 0.0), OK, "{}", last_message());
    assert_eq!(off.set_reals(&["hub.z", "hub.vx", "omega"], &[HUB_Z, 10.0, braked]), OK);
    off.initialize();
    roll(&off, 0, 100);
    assert_eq!(output_bits(&off), output_bits(&plain));
}

#[test]
fn a_braked_and_a_driven_wheel_get_the_force_of_their_slip() {
    for (kappa, sign) in [(-0.01, -1.0), (0.01, 1.0)] {
        let fmu = rolling(Some(true), (1.0 + kappa) * 10.0 / R);
        roll(&fmu, 0, 300);
        let (fx, fz) = (fmu.get_real("contact.Fx"), fmu.get_real("contact.Fz"));
        // The slip output: (omega re - vx) / |vx| to rounding.
        assert!((fmu.get_real("slip.kappa") - kappa).abs() < 1e-12, "{}", fmu.get_real("slip.kappa"));
        assert_eq!(fmu.get_real("wheel.re"), R);
        // C_Fkappa of about 21.8 Fz at 1 % (road-tire/tests/shear.rs: 86.9 kN at 4 kN, less the
        // trailing points that slide): between 0.15 and 0.25 Fz, with the slip's sign.
        assert!(fx.signum() == sign && (0.15..0.25).contains(&(fx.abs() / fz)), "{kappa}: {fx} / {fz}");
        // The ring carries it to the axle.
        assert!((fmu.get_real("axle.Fx") - fx).abs() < 0.05 * fx.abs(), "{}", fmu.get_real("axle.Fx"));
    }
}

#[test]
fn an_fmu_state_carries_the_bristles() {
    // Saved mid-roll in slip, serialized, continued, restored: the continuation is the same bits.
    let fmu = rolling(Some(true), 0.95 * 10.0 / R);
    roll(&fmu, 0, 50);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    roll(&fmu, 50, 20);
    let first = output_bits(&fmu);
    let restored = fmu.deserialize(&bytes).expect("deserialize");
    assert_eq!(fmu.set_state(restored), OK, "{}", last_message());
    roll(&fmu, 50, 20);
    assert_eq!(output_bits(&fmu), first);
    // And the bristles mattered: sliding and sticking points both.
    let sliding = fmu.get_real("contact.sliding");
    assert!(sliding > 0.0 && sliding < 1.0, "{sliding}");
    assert_eq!(fmu.free_state(state), OK);
    assert_eq!(fmu.free_state(restored), OK);
}

#[test]
fn the_slip_is_zero_at_standstill() {
    let fmu = rolling(Some(true), 3.0);
    assert_eq!(fmu.set_real("hub.vx", 0.05), OK);
    // The hub crawls at its hub.vx (a position that disagrees with it would be warned of).
    for k in 0..5 {
        let t = k as f64 * 1e-3;
        assert_eq!(fmu.set_real("hub.x", 0.05 * t), OK);
        assert_eq!(fmu.do_step(t, 1e-3), OK, "{}", last_message());
    }
    assert_eq!(fmu.get_real("slip.kappa"), 0.0);
}

/// An instance rolling free at 10 m/s (spin free from omega = v / r), the shear on.
fn free_wheel() -> RoadFmu {
    let fmu = RoadFmu::instantiate("wheel", ref_tire_road::guid(), None, true).expect("instantiate");
    assert_eq!(fmu.set_boolean("tread.shear", true), OK);
    assert_eq!(fmu.set_integer("wheel.spin", 2), OK, "{}", last_message());
    assert_eq!(fmu.set_reals(&["hub.z", "hub.vx", "omega"], &[HUB_Z, 10.0, 10.0 / R]), OK);
    fmu.initialize();
    fmu
}

#[test]
fn a_free_wheel_is_braked_by_its_brake_and_ignores_omega() {
    let fmu = free_wheel();
    roll(&fmu, 0, 50);
    let rolling = fmu.get_real("wheel.omega");
    assert!((rolling * R / 10.0 - 1.0).abs() < 1e-3, "{rolling}");
    // omega is not used after the start.
    assert_eq!(fmu.set_real("omega", 0.0), OK);
    assert_eq!(fmu.set_real("wheel.brake", 300.0), OK, "{}", last_message());
    roll(&fmu, 50, 300);
    // Braked: the road pushes back and carries the brake's torque at r (to 2 %).
    let fx = fmu.get_real("contact.Fx");
    assert!((fx * R + 300.0).abs() < 0.02 * 300.0, "{fx}");
    assert!(fmu.get_real("slip.kappa") < 0.0 && fmu.get_real("wheel.omega") > 0.9 * rolling);
    assert!(fmu.get_real("wheel.angle") > 0.3 * 10.0 / R);
    // An FMU state carries the wheel: saved, continued, restored and continued again alike.
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    roll(&fmu, 350, 20);
    let first = output_bits(&fmu);
    let restored = fmu.deserialize(&bytes).expect("deserialize");
    assert_eq!(fmu.set_state(restored), OK, "{}", last_message());
    roll(&fmu, 350, 20);
    assert_eq!(output_bits(&fmu), first);
    assert_eq!(fmu.free_state(state), OK);
    assert_eq!(fmu.free_state(restored), OK);
}

#[test]
fn a_negative_brake_and_a_bad_inertia_are_refused_naming_them() {
    for initialized in [false, true] {
        let fmu = if initialized {
            free_wheel()
        } else {
            let fmu = RoadFmu::instantiate("wheel", ref_tire_road::guid(), None, true).unwrap();
            assert_eq!(fmu.setup(0.0), OK);
            assert_eq!(fmu.enter_init(), OK);
            fmu
        };
        assert_eq!(fmu.set_real("wheel.brake", 100.0), OK);
        assert_eq!(fmu.set_real("wheel.brake", -1.0), ERROR);
        let message = last_message();
        assert!(message.contains("wheel.brake = -1 is out of range: it must be finite and >= 0"), "{message}");
        assert_eq!(fmu.get_real("wheel.brake"), 100.0);
    }
    let fmu = RoadFmu::instantiate("wheel", ref_tire_road::guid(), None, true).unwrap();
    assert_eq!(fmu.set_real("wheel.inertia", 0.0), ERROR);
    let message = last_message();
    assert!(message.contains("wheel.inertia = 0 is out of range: it must be finite and > 0"), "{message}");
}
