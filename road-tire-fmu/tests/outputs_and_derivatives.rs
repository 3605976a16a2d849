//! What the other road-tire tests do not read: the input derivatives (`canInterpolateInputs`)
//! as the hub's path over a step, the road height `road.z` below the wheel centre, and the centre
//! of pressure `contact.x` off the patch's centre (docs/road.md, "The FMU").

mod support;

use support::*;

const RADIUS: f64 = 0.285;

/// An instance on roads/plank.rdf (10 mm high from x = 1 m to 1.02 m), rolling at 10 m/s with
/// the hub 20 mm down at `x`, initialized (the ring settled there).
fn on_the_plank_at(x: f64) -> RoadFmu {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_string("road.file", &road("plank.rdf")), OK, "{}", last_message());
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[x, RADIUS - 0.02, 10.0, 10.0 / RADIUS]), OK);
    fmu.initialize();
    fmu
}

/// Every output after each of `steps` steps of 1 ms.
fn outputs_over(fmu: &RoadFmu, steps: usize) -> Vec<u64> {
    (0..steps)
        .flat_map(|k| {
            assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message());
            output_bits(fmu)
        })
        .collect()
}

#[test]
fn input_derivatives_are_the_velocity_and_acceleration_of_the_hubs_path() {
    // The hub coming down onto the plank: vz = -0.2 m/s, az = 30 m/s^2, as inputs, or as the
    // derivatives of hub.z and hub.vz (FMI 2.0, 4.2.1) on a hub set with zero rates. The FMU
    // takes both as the same quadratic path: bit for bit the same run.
    let as_inputs = on_the_plank_at(0.95);
    assert_eq!(as_inputs.set_reals(&["hub.vz", "hub.az"], &[-0.2, 30.0]), OK);
    let as_derivatives = on_the_plank_at(0.95);
    assert_eq!(as_derivatives.set_input_derivative("hub.z", 1, -0.2), OK);
    assert_eq!(as_derivatives.set_input_derivative("hub.vz", 1, 30.0), OK);
    let held = on_the_plank_at(0.95);
    let runs = [&as_inputs, &as_derivatives, &held].map(|fmu| outputs_over(fmu, 20));
    assert_eq!(runs[0], runs[1]);
    // Without them the hub is held at its height: another run (the path is 2 mm higher after
    // 20 ms: -0.2 t + 15 t^2).
    assert_ne!(runs[0], runs[2]);
    // The same for the fore-aft rates: the derivative of hub.x is the hub's speed over the step.
    let faster = on_the_plank_at(0.95);
    assert_eq!(faster.set_real("hub.vx", 12.0), OK);
    let faster_by_derivative = on_the_plank_at(0.95);
    assert_eq!(faster_by_derivative.set_input_derivative("hub.x", 1, 12.0), OK);
    assert_eq!(outputs_over(&faster, 5), outputs_over(&faster_by_derivative, 5));
    // Derivatives of the other inputs are accepted and not used (the path is quadratic, the spin
    // held over a step); a second order is refused, naming the variable.
    let other = on_the_plank_at(0.95);
    assert_eq!(other.set_input_derivative("omega", 1, 100.0), OK);
    assert_eq!(outputs_over(&other, 20), runs[2]);
    assert_eq!(other.set_input_derivative("hub.z", 2, 1.0), ERROR);
    assert!(last_message().contains("hub.z: derivative order 2 is not supported (only 1)"), "{}", last_message());
}

#[test]
fn road_z_is_the_height_of_the_road_below_the_wheel_centre() {
    // The plank's height from x = 1 m (excluded: a feature is felt after its start) to 1.02 m,
    // to the bit: the road is read, not interpolated, at the hub's x.
    for (x, expected) in [(0.5, 0.0), (1.0, 0.0), (1.0 + 1e-9, 0.01), (1.01, 0.01), (1.02, 0.01), (1.03, 0.0)] {
        let fmu = on_the_plank_at(x);
        assert_eq!(fmu.get_real("road.z"), expected, "hub.x = {x}");
    }
}

#[test]
fn the_centre_of_pressure_moves_toward_the_plank_and_mirrors() {
    // Standing (omega at its start value, 0), the plank's centre 5 cm ahead of and behind the hub: the
    // plank takes a share of the load at its side, so the centre of pressure lies on that side,
    // within the patch (0.19 m long at 4.3 kN), and the two are mirror images to the contact
    // solve's tolerance (1e-9 of the load, times the 0.1 m lever: 1e-10 m; 1e-9 m bound).
    let standing = |x: f64| {
        let fmu = RoadFmu::new();
        assert_eq!(fmu.set_string("road.file", &road("plank.rdf")), OK);
        assert_eq!(fmu.set_reals(&["hub.x", "hub.z"], &[x, RADIUS - 0.02]), OK);
        fmu.initialize();
        (fmu.get_real("contact.x"), fmu.get_real("contact.length"))
    };
    let ((ahead, length), (behind, _)) = (standing(1.01 - 0.05), standing(1.01 + 0.05));
    assert!(ahead > 0.0 && ahead < 0.5 * length, "{ahead} in a patch of {length}");
    assert!((ahead + behind).abs() < 1e-9, "{ahead} vs {behind}");
    // On the flat road it is at the centre.
    assert!(standing(0.5).0.abs() < 1e-12, "{}", standing(0.5).0);
}
