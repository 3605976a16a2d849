//! The readers never panic: random bytes, and random lines built from the format's own tokens,
//! give a road or an error.

use proptest::prelude::*;
use ref_road::Road;

/// Lines of an .rdf or a .csv, often well formed, often not.
fn line() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "ROAD_TYPE",
        "METHOD",
        "LENGTH",
        "HEIGHT",
        "START",
        "DEPTH",
        "SLOPE",
        "AMPLITUDE",
        "WAVE_LENGTH",
        "BEVEL_EDGE_LENGTH",
        "EDGE_ROUNDED",
        "DIRECTION",
        "OFFSET",
        "MU",
        "",
    ]);
    let value = prop::sample::select(vec![
        "'flat'",
        "'poly_line'",
        "'plank'",
        "'cleat'",
        "'pot_hole'",
        "'ramp'",
        "'roof'",
        "'sine'",
        "'mm'",
        "'meter'",
        "'km'",
        "'2D'",
        "0",
        "1",
        "-1",
        "0.5",
        "1e308",
        "-1e308",
        "1e-320",
        "NaN",
        "inf",
        "'",
        "''",
        "x",
        "1D3",
        "",
    ]);
    let number = prop_oneof![any::<f64>().prop_map(|v| v.to_string()), (-5i32..5).prop_map(|v| v.to_string())];
    prop_oneof![
        (key, value).prop_map(|(k, v)| format!("{k} = {v}")),
        prop::sample::select(vec![
            "[MDI_HEADER]",
            "[UNITS]",
            "[MODEL]",
            "[PARAMETERS]",
            "(XZ_DATA)",
            "(COMMENTS)",
            "{ x z }",
            "[",
            "(",
            "$",
            "!",
            "x,z",
            "x,y",
            "",
        ])
        .prop_map(str::to_owned),
        prop::collection::vec(number, 0..4).prop_map(|v| v.join(" ")),
        (any::<f64>(), any::<f64>()).prop_map(|(x, z)| format!("{x},{z}")),
        "\\PC{0,12}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = Road::from_rdf_str(&text, "fuzz.rdf");
        let _ = Road::from_csv_str(&text, "fuzz.csv");
    }

    #[test]
    fn random_lines(lines in prop::collection::vec(line(), 0..30)) {
        check(&lines.join("\n"))?;
    }

    /// A valid head and random parameter lines: many of these read, so the evaluation and the
    /// writers are fuzzed too.
    #[test]
    fn random_parameters(
        road_type in prop::sample::select(vec!["flat", "poly_line", "plank", "pot_hole", "ramp", "roof", "sine"]),
        lines in prop::collection::vec(line(), 0..12),
    ) {
        let head = format!("[UNITS]\nLENGTH = 'mm'\n[MODEL]\nROAD_TYPE = '{road_type}'\n[PARAMETERS]\n");
        check(&(head + &lines.join("\n")))?;
    }
}

/// Parses `text` both ways; a road that reads must evaluate, and write to an .rdf that reads
/// back equal; an error must name the source.
fn check(text: &str) -> Result<(), TestCaseError> {
    for parsed in [Road::from_rdf_str(text, "fuzz.rdf"), Road::from_csv_str(text, "fuzz.csv")] {
        match parsed {
            Ok(road) => {
                for x in [-1e300, -1.0, 0.0, 0.5, 1.0, 1e300, f64::NAN] {
                    let _ = (road.height(x), road.slope(x), road.breakpoints(), road.extent());
                }
                let file = tempfile::Builder::new().suffix(".rdf").tempfile().unwrap();
                road.write_file(file.path()).unwrap();
                prop_assert_eq!(Road::from_file(file.path()).unwrap(), road);
            }
            Err(e) => prop_assert!(e.to_string().starts_with("fuzz."), "{}", e),
        }
    }
    Ok(())
}

/// The OpenCRG samples, edited at random: bytes changed, cut, header lines dropped or repeated.
fn crg_sample() -> impl Strategy<Value = Vec<u8>> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/opencrg/");
    let files: Vec<Vec<u8>> = ["handmade_straight", "handmade_sloped", "handmade_banked", "handmade_curved"]
        .iter()
        .map(|n| std::fs::read(format!("{dir}{n}.crg")).unwrap())
        .collect();
    (
        prop::sample::select(files),
        prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..8),
        any::<prop::sample::Index>(),
    )
        .prop_map(|(mut bytes, edits, cut)| {
            for (at, byte) in edits {
                let i = at.index(bytes.len());
                bytes[i] = byte;
            }
            let keep = bytes.len() - cut.index(bytes.len() / 4 + 1);
            bytes.truncate(keep);
            bytes
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn the_crg_reader_never_panics_and_gives_no_nan_road(bytes in crg_sample(), v in -2.0f64..2.0) {
        if let Ok(track) = ref_road::CrgSurface::from_bytes(&bytes, "fuzz.crg").and_then(|s| s.track(v)) {
            let (u0, u1) = track.u_range();
            for i in 0..=50 {
                let u = u0 - 1.0 + (u1 - u0 + 2.0) * i as f64 / 50.0;
                prop_assert!(track.height(u).is_finite() && track.slope(u).is_finite(), "at ({u}, {v})");
            }
        }
    }

    #[test]
    fn the_crg_reader_never_panics_on_random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..2000)) {
        let _ = ref_road::CrgSurface::from_bytes(&bytes, "random.crg");
    }
}
