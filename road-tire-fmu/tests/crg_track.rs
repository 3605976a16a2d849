//! An OpenCRG road.file on the track road.v: the road under the wheel is the track's profile at
//! hub.x = u, a track without surface is refused naming road.v, and the FMU warns once when the
//! patch leaves the grid.

mod support;

use ref_road::Road;
use support::*;

const RADIUS: f64 = 0.285;
const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/opencrg/");

fn belgian_block() -> String {
    format!("{DATA}belgian_block.crg")
}

/// An instance on `file` at track `v`, the hub 20 mm down at `x`, rolling at 10 m/s.
fn rolling_on(file: &str, v: f64, x: f64) -> RoadFmu {
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_real("road.v", v), OK, "{}", last_message());
    assert_eq!(fmu.set_string("road.file", file), OK, "{}", last_message());
    let z = RADIUS - 0.02 + Road::from_file(file).unwrap().on_track(v).unwrap().height(x);
    assert_eq!(fmu.set_reals(&["hub.x", "hub.z", "hub.vx", "omega"], &[x, z, 10.0, 10.0 / RADIUS]), OK);
    fmu.initialize();
    fmu
}

#[test]
fn the_road_under_the_wheel_is_the_tracks_profile_at_hub_x() {
    for v in [-0.6, 0.0, 0.45] {
        let fmu = rolling_on(&belgian_block(), v, 735.0);
        assert_eq!(fmu.get_real("road.v"), v);
        let track = Road::from_file(belgian_block()).unwrap().on_track(v).unwrap();
        for k in 0..20 {
            assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK, "{}", last_message());
            // road.z is the road's height at hub.x, to the bit.
            let x = fmu.get_real("hub.x");
            assert_eq!(fmu.get_real("road.z"), track.height(x), "v = {v}, x = {x}");
            assert!(fmu.get_real("axle.Fz") > 0.0);
        }
    }
    // Another track is another road.
    let (a, b) = (rolling_on(&belgian_block(), 0.0, 735.0), rolling_on(&belgian_block(), 0.45, 735.0));
    assert_ne!(a.get_real("road.z"), b.get_real("road.z"));
}

#[test]
fn a_track_without_surface_is_refused_naming_road_v_and_nothing_is_kept() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(format!("{DATA}handmade_straight.crg")).unwrap();
    let file = dir.path().join("none_beyond.crg");
    std::fs::write(&file, text.replacen("$ROAD_CRG ", "$ROAD_CRG_OPTS\nBORDER_MODE_V = 0\n$!***\n$ROAD_CRG ", 1))
        .unwrap();
    let file = file.display().to_string();
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_string("road.file", &file), OK, "{}", last_message());
    assert_eq!(fmu.set_real("road.v", 2.0), ERROR);
    let message = last_message();
    assert!(message.contains("road.v = 2: ") && message.contains("BORDER_MODE_V = 0"), "{message}");
    assert!(message.contains("none_beyond.crg"), "{message}");
    assert_eq!(fmu.set_real("road.v", 1.5), OK, "{}", last_message());
    fmu.initialize();
    assert_eq!(fmu.get_real("road.v"), 1.5);
    // Set before the file, the track is checked when the file is read.
    let fmu = RoadFmu::new();
    assert_eq!(fmu.set_real("road.v", -1.7), OK);
    assert_eq!(fmu.set_string("road.file", &file), ERROR);
    assert!(last_message().contains("road.v = -1.7: "), "{}", last_message());
    fmu.initialize();
    assert_eq!(fmu.get_string("road.file"), "");
}

#[test]
fn the_fmu_warns_once_when_the_patch_leaves_the_grid() {
    // The grid ends at u = 740 m; the lower arc reaches r sin(contact.arc) = 0.16 m ahead.
    let fmu = rolling_on(&belgian_block(), 0.0, 739.5);
    let statuses: Vec<_> = (0..60).map(|k| fmu.do_step(k as f64 * 1e-3, 1e-3)).collect();
    let warnings: Vec<usize> = (0..60).filter(|&k| statuses[k] == WARNING).collect();
    assert_eq!(warnings.len(), 1, "{statuses:?}");
    assert!(statuses.iter().all(|&s| s == OK || s == WARNING));
    // At 10 m/s from 739.5 m, the arc's front passes 740 m after 34 ms.
    assert!((33..=35).contains(&warnings[0]), "{warnings:?}");
    let message = last_message();
    assert!(message.contains("leaves the OpenCRG grid") && message.contains("u = 730 to 740 m"), "{message}");
}

#[test]
fn a_serialized_state_keeps_the_track() {
    // Serialized at v = 0.45 and restored into an instance at v = 0: the run goes on on the
    // track v = 0.45, bit for bit as without the round trip.
    let fmu = rolling_on(&belgian_block(), 0.45, 735.0);
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    let bytes = fmu.serialize(fmu.get_state());
    let other = rolling_on(&belgian_block(), 0.0, 735.0);
    let state = other.deserialize(&bytes).unwrap_or_else(|_| panic!("{}", last_message()));
    assert_eq!(other.set_state(state), OK, "{}", last_message());
    assert_eq!(other.get_real("road.v"), 0.45);
    for k in 1..10 {
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
        assert_eq!(other.do_step(k as f64 * 1e-3, 1e-3), OK);
        assert_eq!(output_bits(&fmu), output_bits(&other), "step {k}");
    }
}
