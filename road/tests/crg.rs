//! The OpenCRG reader and the track: the samples read, the profile's slope and borders, and bad
//! files refused naming the file and what is wrong (the heights against the ASAM C API are in
//! tests/python/test_crg.py).

use ref_road::{CrgSurface, Road, Shape};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/opencrg/");
const SAMPLES: [&str; 5] =
    ["handmade_straight", "handmade_sloped", "handmade_banked", "handmade_curved", "belgian_block"];

fn path(name: &str) -> String {
    format!("{DIR}{name}.crg")
}

fn bytes(name: &str) -> Vec<u8> {
    std::fs::read(path(name)).unwrap()
}

fn refused(bytes: &[u8], source: &str) -> String {
    let e = CrgSurface::from_bytes(bytes, source).and_then(|s| s.track(0.0)).unwrap_err();
    let message = e.to_string();
    assert!(message.starts_with(source), "{message}");
    message
}

#[test]
fn every_sample_reads_on_tracks_across_the_road_with_finite_heights() {
    for name in SAMPLES {
        let road = Road::from_file(path(name)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(road.track(), Some(0.0));
        let Shape::Crg(track) = road.shape() else { panic!("{name}: a CRG track") };
        let (u0, u1) = track.u_range();
        let (v0, v1) = track.surface().grid().v_range();
        for v in [v0, 0.5 * v0, 0.0, 0.37 * v1, v1] {
            let road = road.clone().on_track(v).unwrap();
            for i in 0..=200 {
                let u = u0 - 1.0 + (u1 - u0 + 2.0) * i as f64 / 200.0;
                assert!(road.height(u).is_finite() && road.slope(u).is_finite(), "{name} at ({u}, {v})");
            }
        }
    }
    // The Belgian block is at its own u: 730 to 740 m.
    let road = Road::from_file(path("belgian_block")).unwrap();
    assert_eq!(road.extent(), Some((730.0, 740.0)));
}

#[test]
fn the_slope_is_the_derivative_of_the_height_and_the_left_hand_limit_at_a_cross_section() {
    for name in SAMPLES {
        let road = Road::from_file(path(name)).unwrap().on_track(0.3).unwrap();
        let Shape::Crg(track) = road.shape() else { panic!() };
        let nodes = track.nodes().to_vec();
        for w in nodes.windows(2).step_by(7) {
            let (a, b) = (w[0], w[1]);
            // Inside a cell the profile is linear: the slope is the chord, to rounding (the
            // heights are of order 1 m, their difference over 1 cm rounds to 1e-13).
            let chord = (road.height(b) - road.height(a)) / (b - a);
            for f in [0.1, 0.5, 0.9, 1.0] {
                let u = a + f * (b - a);
                assert!((road.slope(u) - chord).abs() < 1e-9 * (1.0 + chord.abs()), "{name} at {u}");
            }
            let mid = 0.5 * (a + b);
            assert!((road.height(mid) - 0.5 * (road.height(a) + road.height(b))).abs() < 1e-12, "{name} at {mid}");
        }
    }
}

#[test]
fn beyond_the_grid_the_default_border_mode_keeps_the_end_heights() {
    // No $ROAD_CRG_OPTS in handmade_sloped: BORDER_MODE_U = 2 and BORDER_MODE_V = 2 (keep).
    let road = Road::from_file(path("handmade_sloped")).unwrap();
    assert_eq!(road.height(-5.0), road.height(0.0));
    assert_eq!(road.height(30.0), road.height(22.0));
    assert_eq!(road.slope(-5.0), 0.0);
    assert_eq!(road.slope(30.0), 0.0);
    let outside = road.clone().on_track(2.5).unwrap();
    let edge = road.on_track(1.5).unwrap();
    for u in [0.0, 3.3, 11.0, 21.9] {
        assert_eq!(outside.height(u), edge.height(u));
    }
}

#[test]
fn a_border_mode_of_none_in_v_refuses_a_track_beyond_the_grid_and_zero_in_u_gives_the_offset() {
    let text = String::from_utf8(bytes("handmade_straight")).unwrap();
    let opts = "$ROAD_CRG_OPTS\nBORDER_MODE_U = 1\nBORDER_OFFSET_U = 0.25\nBORDER_MODE_V = 0\n$!****\n$ROAD_CRG ";
    let with_opts = text.replacen("$ROAD_CRG ", opts, 1);
    let surface = CrgSurface::from_bytes(with_opts.as_bytes(), "opts.crg").unwrap();
    let e = surface.track(1.6).unwrap_err().to_string();
    assert!(e.starts_with("opts.crg: ") && e.contains("v = 1.6 m") && e.contains("BORDER_MODE_V = 0"), "{e}");
    let track = surface.track(1.5).unwrap();
    assert_eq!(track.height(-1.0), 0.25);
    assert_eq!(track.height(23.0), 0.25);
}

#[test]
fn bad_files_are_refused_naming_the_file_and_what_is_wrong() {
    let block = bytes("belgian_block");
    // A binary file cut inside its data.
    let e = refused(&block[..block.len() / 2], "half.crg");
    assert!(e.contains("header declares 1369368"), "{e}");
    let e = refused(&block[..block.len() - 1000], "short.crg");
    assert!(e.contains("header declares"), "{e}");
    // A binary file cut in its header, before the data.
    let e = refused(&block[..3000], "header.crg");
    assert!(e.contains("missing data section"), "{e}");
    // A text file cut between, and inside, cross sections.
    let text = String::from_utf8(bytes("handmade_straight")).unwrap();
    for cut in [200, 230] {
        let e = refused(&text.as_bytes()[..text.len() - cut], "cut.crg");
        assert!(e.contains("the header (REFERENCE_LINE_START_U, _END_U, _INCREMENT) declares 23"), "{e}");
    }
    // No $ROAD_CRG block.
    let e = refused(text.replace("$ROAD_CRG ", "$ROAD_XYZ ").as_bytes(), "noblock.crg");
    assert!(e.contains("missing $ROAD_CRG block"), "{e}");
    // An unknown data format.
    let e = refused(text.replace("#:LRFI", "#:LRXI").as_bytes(), "format.crg");
    assert!(e.starts_with("format.crg:38: ") && e.contains("unknown data format \"#:LRXI\""), "{e}");
    // NaN inside a cross section (long section 4 of the first), and a cross section of NaN only.
    let first = " 0.0000000 0.0000000 0.0000000 0.0000000 0.0000000 0.0000000 0.0000000";
    assert!(text.contains(first));
    let inner = text.replacen(first, " 0.0000000 0.0000000 0.0000000 ********* 0.0000000 0.0000000 0.0000000", 1);
    // (The C API's default GRID_NAN_MODE = 2 replaces an inner NaN by the value to its left.)
    let filled = CrgSurface::from_bytes(inner.as_bytes(), "inner.crg").unwrap();
    assert_eq!(filled.track(0.0).unwrap().height(0.0), 0.0);
    let all = text.replacen(first, &" *********".repeat(7), 1);
    let e = refused(all.as_bytes(), "all.crg");
    assert!(e.contains("cross section 1 (u = 0 m) has no value"), "{e}");
    // NaN in the slope channel: no height on the track there.
    let sloped = String::from_utf8(bytes("handmade_sloped")).unwrap();
    let row = sloped.lines().skip_while(|l| !l.starts_with("$$$$")).nth(3).unwrap().to_owned();
    let nan_slope = sloped.replacen(&row, &format!(" *********{}", &row[10..]), 1);
    let e = refused(nan_slope.as_bytes(), "slope.crg");
    assert!(e.contains("has no height at u =") && e.contains("slope or banking is NaN"), "{e}");
    // A missing file and a NaN track.
    let e = Road::from_file(format!("{DIR}missing.crg")).unwrap_err().to_string();
    assert!(e.contains("missing.crg: cannot read the file"), "{e}");
    let e = Road::from_file(path("handmade_straight")).unwrap().on_track(f64::NAN).unwrap_err().to_string();
    assert!(e.contains("track v = NaN m is not finite"), "{e}");
}

#[test]
fn a_nan_kept_at_the_border_is_refused_only_on_a_track_that_meets_it() {
    // handmade_straight has NaN at the border of cross sections 8 and 9; GRID_NAN_MODE = 0
    // keeps them, BORDER_MODE_V = 0 forbids extrapolating over them.
    let text = String::from_utf8(bytes("handmade_straight")).unwrap();
    let keep = text.replacen("$ROAD_CRG ", "$ROAD_CRG_MODS\nGRID_NAN_MODE = 0\n$!****\n$ROAD_CRG ", 1);
    let surface = CrgSurface::from_bytes(keep.as_bytes(), "keep.crg").unwrap();
    surface.track(0.0).unwrap();
    let e = surface.track(-1.5).unwrap_err().to_string();
    assert!(e.contains("no height at u =") && e.contains("GRID_NAN_MODE = 0"), "{e}");
    // By default (GRID_NAN_MODE = 2) the last valid value replaces them.
    let road = Road::from_file(path("handmade_straight")).unwrap().on_track(-1.5).unwrap();
    assert!((0..=220).all(|i| road.height(i as f64 * 0.1).is_finite()));
}

#[test]
fn a_crg_road_is_not_written_as_a_2d_file() {
    let dir = tempfile::tempdir().unwrap();
    let road = Road::from_file(path("handmade_straight")).unwrap();
    for ext in ["rdf", "csv", "crg"] {
        let e = road.write_file(dir.path().join(format!("out.{ext}"))).unwrap_err().to_string();
        assert!(e.contains("a 'crg' road cannot be written"), "{e}");
    }
}
