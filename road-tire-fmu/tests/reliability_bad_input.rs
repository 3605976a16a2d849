//! The road tire's own bad input, beyond fmu-kit's conformance suite (tests/conformance.rs, which
//! already refuses NaN and infinity in every Real parameter and input, hub.* and omega included,
//! in every settable state, naming the variable, and checks that the state is kept bit for bit):
//! road files that cannot be read, absurd finite kinematics, a hub far above the road and one
//! driven far into it.

mod support;

use support::*;

/// The broken road files in tests/roads/ and what the message must name: the line and the
/// offending value or text.
const BROKEN: [(&str, &[&str]); 7] = [
    ("x_not_increasing.csv", &["x_not_increasing.csv:6:", "x = 1.05 is not greater than the x before it (1.1)"]),
    ("nan.csv", &["nan.csv:5:", "z = NaN is not finite"]),
    ("malformed.csv", &["malformed.csv:5:", "malformed line \"1.1\""]),
    ("malformed.rdf", &["malformed.rdf:8:", "malformed line \"ROAD_TYPE 'plank'\""]),
    ("unknown_road_type.rdf", &["unknown_road_type.rdf:8:", "unknown ROAD_TYPE \"cobblestones\""]),
    ("nan_parameter.rdf", &["nan_parameter.rdf:10:", "HEIGHT = NaN is not finite"]),
    // No line is to blame: the [UNITS] section is absent.
    ("missing_units.rdf", &["missing_units.rdf:", "missing [UNITS] LENGTH: the 'plank' road's lengths need a unit"]),
];

/// An instance on roads/plank.rdf (rolling at 10 m/s onto the plank at 1 m), as far as
/// `initialize` says, with the resources folder `resources`.
fn on_the_plank(resources: Option<&str>, initialize: bool) -> RoadFmu {
    let fmu = RoadFmu::instantiate("bad", ref_tire_road::guid(), resources, true).expect("instantiate");
    assert_eq!(fmu.set_string("road.file", &road("plank.rdf")), OK, "{}", last_message());
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[0.7, 0.266, 10.0, 35.0]), OK);
    if initialize {
        assert_eq!(fmu.setup(0.0), OK);
        assert_eq!(fmu.enter_init(), OK);
    }
    take_messages();
    fmu
}

/// 60 steps of 1 ms over the plank, then every output bit.
fn run_over_the_plank(fmu: &RoadFmu) -> Vec<u64> {
    fmu.run(0.0, 1e-3, 60);
    let peak = fmu.get_real("contact.Fz");
    assert!(peak.is_finite() && peak > 0.0, "contact.Fz = {peak}");
    output_bits(fmu)
}

#[test]
fn broken_road_files_are_refused_naming_the_file_line_and_value_and_nothing_is_kept() {
    let resources = broken_roads().display().to_string();
    let reference = on_the_plank(None, true);
    assert_eq!(reference.exit_init(), OK);
    let reference = run_over_the_plank(&reference);
    // Before initialization and in initialization mode, by a name relative to resources/ and by
    // an absolute path.
    for in_initialization in [false, true] {
        let fmu = on_the_plank(Some(&resources), in_initialization);
        for (file, expected) in BROKEN {
            let absolute = broken_roads().join(file).display().to_string();
            for name in [file.to_owned(), absolute.clone()] {
                assert_eq!(fmu.set_string("road.file", &name), ERROR, "{name} was accepted");
                let message = last_message();
                assert!(message.contains(&format!("road.file = \"{name}\"")), "{message}");
                // The file as found, then the line and the value.
                assert!(message.contains(&absolute), "{message}");
                for part in expected {
                    assert!(message.contains(part), "{file}: {message}");
                }
                assert!(message.contains("the value was not set"), "{message}");
                if in_initialization {
                    assert_eq!(fmu.get_string("road.file"), road("plank.rdf"));
                }
            }
        }
        // A file that does not exist: the places tried are named.
        assert_eq!(fmu.set_string("road.file", "no_such_road.rdf"), ERROR);
        let message = last_message();
        let tried = broken_roads().join("no_such_road.rdf").display().to_string();
        assert!(message.contains("road.file = \"no_such_road.rdf\": no such file (tried"), "{message}");
        assert!(message.contains(&tried), "{message}");
        // A folder and an unknown extension.
        assert_eq!(fmu.set_string("road.file", &broken_roads().display().to_string()), ERROR);
        assert_eq!(fmu.set_string("road.file", concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")), ERROR);
        assert!(last_message().contains("unknown file extension \"toml\""));
        // Nothing of the refused files was kept: the run is that of an instance that never saw them.
        if !in_initialization {
            assert_eq!(fmu.setup(0.0), OK);
            assert_eq!(fmu.enter_init(), OK);
        }
        assert_eq!(fmu.exit_init(), OK, "{}", last_message());
        assert_eq!(run_over_the_plank(&fmu), reference, "in initialization mode: {in_initialization}");
    }
}

#[test]
fn a_refused_road_file_can_be_corrected_and_the_run_is_that_of_the_good_file() {
    let reference = on_the_plank(None, true);
    assert_eq!(reference.exit_init(), OK);
    let reference = run_over_the_plank(&reference);
    let fmu = on_the_plank(None, true);
    assert_eq!(fmu.set_string("road.file", &broken_roads().join("nan.csv").display().to_string()), ERROR);
    assert_eq!(fmu.set_string("road.file", &road("cleat.csv")), OK, "{}", last_message());
    assert_eq!(fmu.set_string("road.file", &road("plank.rdf")), OK, "{}", last_message());
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(run_over_the_plank(&fmu), reference);
}

#[test]
fn road_file_is_fixed_after_initialization() {
    let fmu = on_the_plank(None, true);
    assert_eq!(fmu.exit_init(), OK);
    fmu.run(0.0, 1e-3, 3);
    let before = output_bits(&fmu);
    assert_eq!(fmu.set_string("road.file", &road("cleat.csv")), ERROR);
    let message = last_message();
    assert!(message.contains("road.file") && message.contains("fixed"), "{message}");
    assert_eq!(fmu.get_string("road.file"), road("plank.rdf"));
    assert_eq!(output_bits(&fmu), before);
}

#[test]
fn a_saved_state_whose_road_file_went_bad_is_refused_on_restore() {
    // The state names its road file and reads it again when deserialized.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("road.csv");
    std::fs::copy(roads().join("cleat.csv"), &file).unwrap();
    let fmu = on_the_plank(None, false);
    assert_eq!(fmu.set_string("road.file", &file.display().to_string()), OK);
    fmu.initialize();
    fmu.run(0.0, 1e-3, 5);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    std::fs::copy(broken_roads().join("x_not_increasing.csv"), &file).unwrap();
    let before = output_bits(&fmu);
    assert_eq!(fmu.deserialize(&bytes).err(), Some(ERROR));
    let message = last_message();
    assert!(message.contains("serialized state: road.file") && message.contains("road.csv:6:"), "{message}");
    std::fs::remove_file(&file).unwrap();
    assert_eq!(fmu.deserialize(&bytes).err(), Some(ERROR));
    let message = last_message();
    assert!(message.contains("road.csv: cannot read the file"), "{message}");
    // The instance is untouched and goes on; its FMU state (in memory) still restores.
    assert_eq!(output_bits(&fmu), before);
    assert_eq!(fmu.set_state(state), OK);
    assert_eq!(output_bits(&fmu), before);
    fmu.run(5e-3, 1e-3, 5);
}

#[test]
fn absurd_finite_kinematics_are_stepped_finite_or_refused_and_undone() {
    // Finite, so accepted when set; the step either keeps every output finite or is refused
    // with the state kept, so that putting the input back continues like an undisturbed run.
    let cases: [(&str, f64); 8] = [
        ("omega", 1e300),
        ("omega", -1e300),
        ("hub.x", 1e300),
        ("hub.z", -1e300),
        ("hub.vx", 1e308),
        ("hub.vz", -1e308),
        ("hub.ax", f64::MAX),
        ("hub.az", -f64::MAX),
    ];
    let undisturbed = on_the_plank(None, true);
    assert_eq!(undisturbed.exit_init(), OK);
    let t = undisturbed.run(0.0, 1e-3, 3);
    undisturbed.run(t, 1e-3, 20);
    let expected = output_bits(&undisturbed);
    for (name, value) in cases {
        let fmu = on_the_plank(None, true);
        assert_eq!(fmu.exit_init(), OK);
        let t = fmu.run(0.0, 1e-3, 3);
        let good = fmu.get_real(name);
        let before = output_bits(&fmu);
        assert_eq!(fmu.set_real(name, value), OK);
        match fmu.do_step(t, 1e-3) {
            ERROR => {
                let message = last_message();
                assert!(message.contains("the step was not taken"), "{name} = {value}: {message}");
                assert_eq!(output_bits(&fmu), before, "{name} = {value}");
                assert_eq!(fmu.set_real(name, good), OK);
                fmu.run(t, 1e-3, 20);
                assert_eq!(output_bits(&fmu), expected, "{name} = {value}: the refused step left a trace");
                eprintln!("{name} = {value:e}: refused: {message}");
            }
            status => {
                assert!(status == OK || status == WARNING, "{name} = {value}: {status}");
                // Finite, or refused when read because too large to represent: never NaN.
                eprintln!("{name} = {value:e}: stepped, status {status}");
                match fmu.outputs() {
                    Ok(values) => assert!(values.iter().all(|v| v.is_finite()), "{name} = {value}: {values:?}"),
                    Err(_) => assert!(last_message().contains("too large to represent"), "{name} = {value}"),
                }
            }
        }
    }
}

/// The ring's weight, 2 pi r rho A g [N], of the default parameters.
fn ring_weight() -> f64 {
    let p = ref_ring::TireParameters::default();
    std::f64::consts::TAU * p.radius * p.density * p.area * 9.81
}

#[test]
fn a_hub_far_above_the_road_has_no_contact_and_carries_the_ring() {
    for z in [0.31, 10.0, 1e6] {
        let fmu = RoadFmu::new();
        assert_eq!(fmu.set_string("road.file", &road("cleat.csv")), OK);
        assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[0.9, z, 17.0, 60.0]), OK);
        fmu.initialize();
        let t = fmu.run(0.0, 1e-3, 30);
        let names = ["contact.Fz", "contact.Fx", "contact.length", "contact.penetration", "contact.x"];
        assert_eq!(fmu.get_reals(&names), vec![0.0; 5], "z = {z}");
        // Settled and held still, the ring hangs on the hub: axle.Fz is its weight, downward, to
        // 1e-9 relative (the settled statics are exact, docs/road.md).
        let fz = fmu.get_real("axle.Fz");
        assert!((fz + ring_weight()).abs() < 1e-9 * ring_weight(), "z = {z}: axle.Fz = {fz}");
        assert_eq!(fmu.do_step(t, 1e-3), OK);
        assert!(fmu.outputs().unwrap().iter().all(|v| v.is_finite()));
    }
}

#[test]
fn a_hub_driven_far_into_the_road_gets_finite_forces_and_one_warning() {
    // Pressed down at 2 m/s from 15 mm of deflection for 150 ms: the penetration passes 0.1 m
    // (DEEP_PENETRATION) on the way.
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_reals(&["hub.z", "hub.vz"], &[0.27, -2.0]), OK);
    fmu.initialize();
    let mut t = 0.0;
    let (mut warnings, mut last_fz, mut last_penetration) = (Vec::new(), 0.0, 0.0);
    for k in 0..150 {
        assert_eq!(fmu.set_reals(&["hub.z", "hub.vz"], &[0.27 - 2.0 * t, -2.0]), OK);
        let status = fmu.do_step(t, 1e-3);
        t += 1e-3;
        let messages = take_messages();
        let penetration = fmu.get_real("contact.penetration");
        if status == WARNING {
            // At the step that crosses 0.1 m.
            assert!(last_penetration <= 0.1 && penetration > 0.1, "step {k}: {last_penetration} -> {penetration}");
            warnings.push((k, messages));
        } else {
            assert_eq!(status, OK, "step {k}: {messages:?}");
        }
        let values = fmu.outputs().unwrap();
        assert!(values.iter().all(|v| v.is_finite()), "step {k}: {values:?}");
        // Deeper is harder, step after step.
        let fz = fmu.get_real("contact.Fz");
        assert!(fz > last_fz, "step {k}: contact.Fz {fz} after {last_fz}");
        (last_fz, last_penetration) = (fz, penetration);
    }
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let messages = &warnings[0].1;
    let text = &messages.last().unwrap().1;
    assert!(text.contains("contact.penetration = 0.1") && text.contains("exceeds 0.1 m"), "{text}");
    assert!(text.contains("the forces stay finite but are not physical"), "{text}");
    // The hub ends 0.3 m lower, at -0.03 m, below the road; the ring gives way, and the tread
    // takes 0.196 m of the 0.3 m.
    assert!(last_penetration > 0.15, "contact.penetration = {last_penetration}");
    assert!(last_fz > 1e5, "contact.Fz = {last_fz}");
}

#[test]
fn a_hub_started_below_the_road_settles_with_finite_forces_and_warns_at_its_first_step() {
    // The start itself is absurd: the hub a metre below the road datum.
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_real("hub.z", -1.0), OK);
    fmu.initialize();
    assert!(fmu.outputs().unwrap().iter().all(|v| v.is_finite()));
    assert_eq!(fmu.do_step(0.0, 1e-3), WARNING);
    assert!(last_message().contains("is driven far into the road"));
    assert_eq!(fmu.do_step(1e-3, 1e-3), OK, "one warning per instance");
    assert!(fmu.outputs().unwrap().iter().all(|v| v.is_finite()));
    let p = fmu.get_real("contact.penetration");
    // The ring gives way too: the tread takes the rest.
    assert!(p > 0.5, "contact.penetration = {p}");
}

#[test]
fn contact_parameters_out_of_range_are_refused_naming_the_value_and_the_old_value_is_kept() {
    // In initialization mode, where parameters may be set and read.
    let fmu = on_the_plank(None, true);
    let bad: [(&str, f64, &str); 11] = [
        ("tread.kx", 0.0, "finite and > 0"),
        ("tread.kx", -1.0, "finite and > 0"),
        ("tread.cx", -1.0, "finite and >= 0"),
        ("tread.mu", -0.5, "finite and >= 0"),
        // Above the adhesion's 1.0: kinetic friction is at most the static one.
        ("tread.mu_slide", 1.5, "finite, >= 0 and at most tread.mu"),
        ("tread.k", 0.0, "finite and > 0"),
        ("tread.c", -1.0, "finite and >= 0"),
        ("tread.edge_radius", -0.001, "finite and >= 0"),
        ("tread.edge_radius", f64::INFINITY, "finite and >= 0"),
        ("contact.arc", 2.0, "finite, > 0 and < pi/2"),
        ("contact.h", 0.0, "finite and > 0"),
    ];
    for (name, value, allowed) in bad {
        let before = fmu.get_real(name);
        assert_eq!(fmu.set_real(name, value), ERROR, "{name} = {value} was accepted");
        let message = last_message();
        // Infinity is refused by the kit before the model sees it, with its own message.
        if value.is_finite() {
            let expected = format!("{name} = {value} is out of range: it must be {allowed}; the value was not set");
            assert!(message.contains(&expected), "{message}");
        } else {
            assert!(message.contains(name) && message.contains("inf"), "{message}");
        }
        assert_eq!(fmu.get_real(name).to_bits(), before.to_bits(), "{name}");
    }
    // Sharp edges met sharp: 0 is a valid edge radius.
    assert_eq!(fmu.set_real("tread.edge_radius", 0.0), OK, "{}", last_message());
    assert_eq!(fmu.get_real("tread.edge_radius"), 0.0);
}

#[test]
fn parameter_sets_without_static_stiffness_are_refused_at_initialization_naming_them() {
    // sidewall.kw = sidewall.kv = 0: each allowed alone; together the ring has no static
    // stiffness against the hub (k_1 = 0, Eq. 13) and would float away under the road's load.
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_reals(&["sidewall.kw", "sidewall.kv", "hub.z"], &[0.0, 0.0, 0.27]), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), ERROR);
    assert!(last_message().contains("sidewall.kw = 0 and sidewall.kv = 0"), "{}", last_message());
    // With init.equilibrium = false as well (no settling to fail first).
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_reals(&["sidewall.kv", "hub.z"], &[0.0, 0.27]), OK);
    assert_eq!(fmu.set_boolean("init.equilibrium", false), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), ERROR);
    assert!(last_message().contains("sidewall.kv = 0: the ring has no static stiffness"), "{}", last_message());
}

#[test]
fn ring_parameter_errors_name_the_fmu_variables() {
    let fmu = RoadFmu::new();
    for (name, value) in [("ring.r", -1.0), ("damping.zeta", 1.0), ("ring.EI", 0.0)] {
        assert_eq!(fmu.set_real(name, value), ERROR, "{name} = {value}");
        let message = last_message();
        assert!(message.contains(&format!("parameter {name} = {value} is not allowed")), "{message}");
    }
}
