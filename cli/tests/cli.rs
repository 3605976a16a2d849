//! The `ref-tire` command-line tool, run as a program: Table 2 of the paper through `identify` and
//! `frequencies`, the warnings, and the error messages for bad files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use ref_ring::identify::{TABLE2_MEASURED, TABLE2_REF};
use ref_tire::params_file::ParameterFile;

fn params_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../params")
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ref-tire")).args(args).output().expect("running ref-tire")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs and requires success.
fn ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "ref-tire {args:?} failed:\n{}{}", stdout(&o), stderr(&o));
    o
}

/// Runs and requires failure (exit code 1); returns stderr.
fn fails(args: &[&str]) -> String {
    let o = run(args);
    assert_eq!(o.status.code(), Some(1), "ref-tire {args:?}:\n{}{}", stdout(&o), stderr(&o));
    stderr(&o)
}

fn path_str(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// `ref-tire frequencies --json` of a parameter file.
fn frequencies_json(params: &Path, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["frequencies", path_str(params), "--json"];
    args.extend_from_slice(extra);
    serde_json::from_slice(&ok(&args).stdout).expect("JSON output")
}

/// Table 2's REF row n = 2..8, as Eq. 9 gives it for the file: within 0.02 %. The printed row has
/// two decimals (up to 0.005 Hz of rounding, 0.005 % at 100 Hz), and the identified file holds the
/// stiffnesses rounded to 5 digits (up to 0.0035 %, which moves a frequency by about half of it).
fn assert_reproduces_table2_ref_row(params: &Path) {
    let doc = frequencies_json(params, &[]);
    let modes = doc["modes"].as_array().unwrap();
    for &(n, expected) in TABLE2_REF.iter().filter(|(n, _)| *n >= 2) {
        let got = modes[n]["eq9_hz"].as_f64().unwrap();
        assert_eq!(modes[n]["n"].as_u64(), Some(n as u64));
        assert!((got / expected - 1.0).abs() < 2e-4, "n = {n}: {got} Hz vs {expected} Hz ({})", params.display());
    }
}

#[test]
fn identify_reproduces_table_2() {
    // Sec. 3: EI, k_w, k_v from the measured n = 2, 3, 8 of Table 2 (notes: EI = 1.4277 N m^2,
    // k_w = 1.6437e6 N/m^2, k_v = 2.1483e5 N/m^2, the exact solution of Eq. 9 at those modes).
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("identified.json");
    let measured = params_dir().join("table2-measured.json");
    let o = ok(&["identify", path_str(&measured), "--out", path_str(&out)]);
    let file = ParameterFile::read(&out).unwrap();
    let p = file.parameters;
    for (got, expected) in
        [(p.bending_stiffness, 1.4277), (p.radial_stiffness, 1.6437e6), (p.tangential_stiffness, 2.1483e5)]
    {
        assert!((got / expected - 1.0).abs() < 5e-4, "{got} vs {expected}");
    }
    // Everything else comes from the base file.
    let base = ParameterFile::read(&params_dir().join("195-70R14-published.json")).unwrap().parameters;
    assert_eq!(
        ref_ring::TireParameters {
            bending_stiffness: base.bending_stiffness,
            radial_stiffness: base.radial_stiffness,
            tangential_stiffness: base.tangential_stiffness,
            ..p
        },
        base
    );
    assert_eq!(file.name, "195/70R14 (identified)");
    assert!(file.notes.unwrap().contains("from n = 2, 3, 8 of table2-measured.json"));

    // The residual table: the measured frequencies, fitted exactly.
    let text = stdout(&o);
    assert!(text.contains("   n   measured [Hz]   fitted [Hz]   error [%]"), "{text}");
    for (n, f) in TABLE2_MEASURED.iter().filter(|(n, _)| [2, 3, 8].contains(n)) {
        assert!(text.contains(&format!("{n:>4}  {f:>14.3}  {f:>12.3}     +0.0000")), "n = {n}:\n{text}");
    }
    assert!(text.contains("exact fit"));
    assert!(text.contains(&format!("wrote {}", out.display())));
    // The data leave k_v poorly determined (notes: the problem is ill-conditioned), and the tool says so.
    let warnings = stderr(&o);
    assert!(warnings.contains("warning: k_v (sidewall.kv) is poorly determined"), "{warnings}");
    assert!(!warnings.contains("EI (ring.EI) is poorly determined"), "{warnings}");

    // ... and the identified file reproduces the REF row of Table 2, like the shipped one.
    assert_reproduces_table2_ref_row(&out);
}

#[test]
fn shipped_identified_file_reproduces_the_ref_row() {
    assert_reproduces_table2_ref_row(&params_dir().join("195-70R14-identified.json"));
}

#[test]
fn published_stiffnesses_are_0_06_percent_low() {
    // Notes: EI = 1.41, k_v = 2.19e5 give frequencies 0.06 % low (n = 2: 108.46 Hz, not 108.53).
    let doc = frequencies_json(&params_dir().join("195-70R14-published.json"), &[]);
    let f2 = doc["modes"][2]["eq9_hz"].as_f64().unwrap();
    assert!((f2 - 108.46).abs() < 0.005, "{f2}");
}

#[test]
fn frequencies_prints_the_pairs_and_the_critical_speed() {
    let params = params_dir().join("195-70R14-published.json");
    let o = ok(&["frequencies", path_str(&params), "--omega", "200"]);
    let text = stdout(&o);
    assert!(text.contains("paper Omega = -200 rad/s"), "{text}");
    // Eq. 39: omega_critical = 504.77 rad/s, the n = 1 frequency of Eq. 26.
    assert!(text.contains("omega_critical = 504.774 rad/s (Eq. 39, mode n = 1)"), "{text}");
    assert_eq!(
        text.lines().filter(|l| l.starts_with(" ") && l.trim_start().starts_with(char::is_numeric)).count(),
        9,
        "n = 0..8:\n{text}"
    );

    let doc = frequencies_json(&params, &["--omega", "200", "--max-mode", "3"]);
    assert_eq!(doc["omega_paper"].as_f64(), Some(-200.0));
    assert_eq!(doc["modes"].as_array().unwrap().len(), 4);
    let critical = doc["omega_critical"].as_f64().unwrap();
    assert!((critical - 504.77).abs() < 0.01);
    // Eq. 26: the n = 1 fixed-frame frequency is omega_hat_1 at every speed.
    let n1 = &doc["modes"][1];
    assert!((n1["fixed_frame_rad_s"][0].as_f64().unwrap() - critical).abs() < 1e-9);
    // Rotating pair at paper Omega = -200: omega_1,2 = (C -+ g) / 2m with g = -4 rho A Omega > 0.
    let [w1, w2] = [0, 1].map(|k| n1["rotating_rad_s"][k].as_f64().unwrap());
    assert!((w2 - w1 - 400.0).abs() < 1e-9, "{w1} {w2}");

    // Above the critical speed: a warning.
    let o = ok(&["frequencies", path_str(&params), "--omega", "-600"]);
    assert!(stderr(&o).contains("warning: |omega| = 600 rad/s is above omega_critical = 504.774 rad/s"));
    assert!(fails(&["frequencies", path_str(&params), "--max-mode", "31"]).contains("has 30 modes"));
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn published_text() -> String {
    std::fs::read_to_string(params_dir().join("195-70R14-published.json")).unwrap()
}

#[test]
fn bad_parameter_files_are_named_field_by_field() {
    let tmp = tempfile::tempdir().unwrap();
    let cases = [
        (
            "missing.json",
            published_text().replace(",\n    \"kv\": {\"value\": 219000.0, \"unit\": \"N/m2\"}", ""),
            "sidewall.kv: missing",
        ),
        (
            "unit.json",
            published_text().replace("\"N.m2\"", "\"N.m\""),
            "ring.EI: unit \"N.m\" is wrong, expected \"N.m2\"",
        ),
        (
            "type.json",
            published_text().replace("\"modes\": 30", "\"modes\": 30.5"),
            "modes: expected an integer, got the number 30.5",
        ),
        (
            "range.json",
            published_text().replace("\"value\": 0.285", "\"value\": -0.1"),
            "ring.r: -0.1 is out of range: must be finite and > 0",
        ),
        (
            "unknown.json",
            published_text().replace("\"rho\"", "\"rh0\""),
            "ring.rh0: unknown field (expected one of r, b, h, A, rho, EI)",
        ),
        ("syntax.json", published_text().replace("\"modes\": 30,", "\"modes\": 30"), "not valid JSON"),
    ];
    for (name, text, expected) in cases {
        let path = write(tmp.path(), name, &text);
        let err = fails(&["frequencies", path_str(&path)]);
        assert!(err.starts_with(&format!("ref-tire: error: {}", path.display())), "{name}: {err}");
        assert!(err.contains(expected), "{name}: expected {expected:?} in\n{err}");
    }
    let missing = tmp.path().join("nope.json");
    assert!(fails(&["frequencies", path_str(&missing)]).contains("nope.json: cannot read"));
}

#[test]
fn bad_measured_files_are_named() {
    let tmp = tempfile::tempdir().unwrap();
    let base = params_dir().join("195-70R14-published.json");
    let base = path_str(&base);
    let out = tmp.path().join("out.json");
    let out = path_str(&out);
    let m =
        write(tmp.path(), "m.json", r#"{"modes": [{"n": 2, "frequency_hz": 108.53}], "fixed": {"sidewall.kv": 2e5}}"#);
    let err = fails(&["identify", path_str(&m), "--base", base, "--out", out]);
    assert!(
        err.contains("fixed.sidewall.kv: expected {\"value\": <number>, \"unit\": \"N/m2\"}, got the number 200000"),
        "{err}"
    );
    let m = write(tmp.path(), "m.json", r#"{"modes": [{"n": 2, "frequency_hz": 108.53}]}"#);
    let err = fails(&["identify", path_str(&m), "--out", out]);
    assert!(err.contains("base: missing"), "{err}");
    let err = fails(&["identify", path_str(&m), "--base", base, "--out", out]);
    assert!(err.contains("1 distinct modes given, at least 3 needed"), "{err}");
    let m = write(
        tmp.path(),
        "m.json",
        r#"{"modes": [{"n": 2, "frequency_hz": 108.53}, {"n": 2, "frequency_hz": 108}, {"n": 3, "frequency_hz": 132}]}"#,
    );
    assert!(fails(&["identify", path_str(&m), "--base", base, "--out", out]).contains("mode n = 2 is given twice"));
    let m = write(
        tmp.path(),
        "m.json",
        r#"{"modes": [{"n": 2, "frequency_hz": -1}, {"n": 3, "frequency_hz": 132}, {"n": 8, "frequency_hz": 278}]}"#,
    );
    assert!(fails(&["identify", path_str(&m), "--base", base, "--out", out]).contains("frequency of mode n = 2 is -1"));
    // The base is resolved next to the measured file.
    let m = write(tmp.path(), "m.json", r#"{"base": "nothere.json", "modes": [{"n": 2, "frequency_hz": 108.53}]}"#);
    assert!(
        fails(&["identify", path_str(&m), "--out", out])
            .contains(&format!("{}: cannot read", tmp.path().join("nothere.json").display()))
    );
    assert!(!Path::new(out).exists());
}

#[test]
fn fixed_stiffnesses_bounds_and_conditioning_are_reported() {
    let tmp = tempfile::tempdir().unwrap();
    let base = params_dir().join("195-70R14-published.json");
    let base = path_str(&base);
    let out = tmp.path().join("out.json");

    // k_v held at the published value: EI and k_w from two modes.
    let m = write(
        tmp.path(),
        "fixed.json",
        r#"{"modes": [{"n": 2, "frequency_hz": 108.53}, {"n": 8, "frequency_hz": 278.54}],
            "fixed": {"sidewall.kv": {"value": 219000, "unit": "N/m2"}}}"#,
    );
    let o = ok(&["identify", path_str(&m), "--base", base, "--out", path_str(&out), "--name", "held"]);
    let file = ParameterFile::read(&out).unwrap();
    assert_eq!(file.name, "held");
    assert_eq!(file.parameters.tangential_stiffness, 2.19e5);
    assert!(stdout(&o).contains("k_v (sidewall.kv)   =     219000 N/m2  (fixed)"), "{}", stdout(&o));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));

    // A low n = 2 asks for a negative k_v (0.1 % in f_2 moves it by 14 %): it is held at 0.
    let m = write(
        tmp.path(),
        "bound.json",
        r#"{"modes": [{"n": 2, "frequency_hz": 107.5}, {"n": 3, "frequency_hz": 132.38}, {"n": 8, "frequency_hz": 278.54}]}"#,
    );
    let o = ok(&["identify", path_str(&m), "--base", base, "--out", path_str(&out)]);
    assert!(stderr(&o).contains("warning: k_v (sidewall.kv) hit its bound 0"), "{}", stderr(&o));
    assert!(stdout(&o).contains("(fitted, at its bound 0)"));
    assert_eq!(ParameterFile::read(&out).unwrap().parameters.tangential_stiffness, 0.0);

    // The condition-number threshold (the Table 2 fit's is about 6).
    let measured = params_dir().join("table2-measured.json");
    let o = ok(&["identify", path_str(&measured), "--out", path_str(&out), "--max-condition", "5"]);
    assert!(
        stderr(&o).contains("warning: the fit is ill-conditioned: condition number 6.392e0 > 5e0"),
        "{}",
        stderr(&o)
    );
    let o = ok(&["identify", path_str(&measured), "--out", path_str(&out)]);
    assert!(!stderr(&o).contains("ill-conditioned"));
}

#[test]
fn identify_writes_beside_the_working_directory_by_default() {
    let tmp = tempfile::tempdir().unwrap();
    let measured = params_dir().join("table2-measured.json");
    let o = Command::new(env!("CARGO_BIN_EXE_ref-tire"))
        .args(["identify", path_str(&measured)])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(tmp.path().join("table2-measured-identified.json").is_file());
}

/// `ref-tire road`: the file holds the generator's road, bit for bit, in either format.
#[test]
fn road_writes_the_iso_8608_road() {
    let dir = tempfile::tempdir().unwrap();
    let expected = ref_road::iso8608::generate(ref_road::RoadClass::C, 500.0, 0.05, 7).unwrap();
    for name in ["road.rdf", "road.csv"] {
        let out = dir.path().join(name);
        let args =
            ["road", "--class", "C", "--length", "500", "--spacing", "0.05", "--seed", "7", "--out", path_str(&out)];
        let printed = stdout(&ok(&args));
        assert!(printed.contains("class C") && printed.contains("10001 points from 0 to 500 m"), "{printed}");
        assert_eq!(ref_road::Road::from_file(&out).unwrap(), expected, "{name}");
    }
    // The defaults: class C, 500 m every 0.05 m, seed 0; the class letter in either case.
    let out = dir.path().join("default.rdf");
    ok(&["road", "--out", path_str(&out)]);
    let default = ref_road::iso8608::generate(ref_road::RoadClass::C, 500.0, 0.05, 0).unwrap();
    assert_eq!(ref_road::Road::from_file(&out).unwrap(), default);
    ok(&["road", "--class", "h", "--length", "10", "--out", path_str(&out)]);
    let h = ref_road::iso8608::generate(ref_road::RoadClass::H, 10.0, 0.05, 0).unwrap();
    assert_eq!(ref_road::Road::from_file(&out).unwrap(), h);
}

#[test]
fn road_errors_name_the_option_and_value() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("road.rdf");
    let out = path_str(&out);
    let cases: [(&[&str], &str); 5] = [
        (&["--class", "Z"], "--class: unknown ISO 8608 road class \"Z\": expected one of A to H"),
        (&["--spacing", "0"], "spacing = 0 m is not allowed: it must be finite and > 0"),
        (&["--spacing", "-0.1"], "spacing = -0.1 m is not allowed: it must be finite and > 0"),
        (&["--length", "0.05"], "length = 0.05 m is not allowed: it must be finite and > spacing (0.05 m)"),
        (&["--length", "1e9"], "length / spacing gives 20000000001 points, more than the 4194304 allowed"),
    ];
    for (extra, message) in cases {
        let mut args = vec!["road", "--out", out];
        args.extend_from_slice(extra);
        let err = fails(&args);
        assert!(err.contains(message), "{args:?}: {err}");
    }
    assert!(!Path::new(out).exists(), "nothing is written on error");
    let txt = dir.path().join("road.txt");
    let err = fails(&["road", "--out", path_str(&txt)]);
    assert!(err.contains("road.txt: the file must end in .rdf or .csv"), "{err}");
    let missing_dir = dir.path().join("nowhere").join("road.rdf");
    let err = fails(&["road", "--out", path_str(&missing_dir)]);
    assert!(err.contains("cannot write the file"), "{err}");
}

#[test]
fn road_classify_prints_the_class_the_fit_and_the_band() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("e.csv");
    ok(&["road", "--class", "E", "--length", "500", "--seed", "3", "--out", path_str(&out)]);
    let text = stdout(&ok(&["road", "classify", path_str(&out)]));
    assert!(text.contains(": ISO 8608 class E\n"), "{text}");
    assert!(text.contains("band 0.0195 to 5.0000 cycles/m"), "{text}");
    assert!(text.contains("8 Hann segments of 102.400 m"), "{text}");
    let crg = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/opencrg/belgian_block.crg");
    let text = stdout(&ok(&["road", "classify", path_str(&crg), "--v", "-0.25"]));
    assert!(text.contains("on the track v = -0.25 m: ISO 8608 class "), "{text}");
}

#[test]
fn road_sample_prints_heights_and_slopes_as_csv() {
    let road = Path::new(env!("CARGO_MANIFEST_DIR")).join("../roads/ramp.rdf");
    let text = stdout(&ok(&["road", "sample", path_str(&road), "--u=-1,0.5,100"]));
    let expected = ref_road::Road::from_file(&road).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("u,z,slope"));
    for (line, u) in lines.zip([-1.0, 0.5, 100.0]) {
        assert_eq!(line, format!("{u},{},{}", expected.height(u), expected.slope(u)));
    }
    let e = fails(&["road", "sample", "nowhere.crg", "--u", "1"]);
    assert!(e.contains("nowhere.crg: cannot read the file"), "{e}");
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    // `ref-tire frequencies FILE | head -1`: the reader is gone before the first line (its end
    // of the pipe is closed before ref-tire starts, so every write fails with EPIPE).
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let params = params_dir().join("195-70R14-published.json");
    let o = Command::new(env!("CARGO_BIN_EXE_ref-tire"))
        .args(["frequencies", path_str(&params)])
        .stdout(writer)
        .output()
        .expect("running ref-tire");
    assert!(o.status.success(), "{:?}: {}", o.status, stderr(&o));
    assert_eq!(stderr(&o), "", "nothing on stderr");
}
