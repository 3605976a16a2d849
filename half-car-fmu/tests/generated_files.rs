//! The committed generated files of the half car FMU must match what its description generates
//! (src/description.rs; fmu-build writes the same files from it).

use std::path::Path;

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-generated --model half-car`";

#[test]
fn committed_generated_files_are_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    fmu_kit::testing::generated_files::assert_current(dir, half_car_fmu::generated(), REGENERATE);
}

#[test]
fn model_structure_declares_the_feedthrough() {
    // Each hub acceleration (and its mid-step prediction) depends directly on its own axle force,
    // nothing else on any input.
    let xml = &half_car_fmu::generated().xml;
    let vars = half_car_fmu::description::variables();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap_or_else(|| panic!("{name}")) + 1;
    let unknown = |output: &str, deps: &[&str]| {
        let deps: Vec<String> = deps.iter().map(|d| index(d).to_string()).collect();
        format!(r#"<Unknown index="{}" dependencies="{}"/>"#, index(output), deps.join(" "))
    };
    let mut outputs = 0;
    for v in vars.iter().filter(|v| v.causality == fmu_kit::Causality::Output) {
        let deps: &[&str] = match v.name.as_str() {
            "front.hub.az" | "front.hub.az_mid" => &["front.axle.Fz"],
            "rear.hub.az" | "rear.hub.az_mid" => &["rear.axle.Fz"],
            _ => &[],
        };
        assert!(xml.contains(&unknown(&v.name, deps)), "{}: {}", v.name, unknown(&v.name, deps));
        outputs += 1;
    }
    // 10 per axle (init.Fz among them) and 8 of the body and seat.
    assert_eq!(outputs, 28);
}
