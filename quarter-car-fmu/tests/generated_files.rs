//! The committed generated files of the quarter car FMU must match what fmu-build writes from
//! src/description.rs.

use std::path::Path;

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-generated --model quarter-car`";

#[test]
fn committed_generated_files_are_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    fmu_kit::testing::generated_files::assert_current(dir, quarter_car_fmu::generated(), REGENERATE);
}

#[test]
fn model_structure_declares_the_feedthrough() {
    let xml = &quarter_car_fmu::generated().xml;
    let index = |name: &str| {
        let vars = quarter_car_fmu::description::variables();
        vars.iter().position(|v| v.name == name).unwrap() + 1
    };
    let unknown = |output: &str, deps: &[&str]| {
        let deps: Vec<String> = deps.iter().map(|d| index(d).to_string()).collect();
        format!(r#"<Unknown index="{}" dependencies="{}"/>"#, index(output), deps.join(" "))
    };
    for (output, deps) in [
        ("hub.az", &["axle.Fz"][..]),
        ("hub.az_mid", &["axle.Fz"]),
        ("contact.Fz", &["contact.w", "contact.dw"]),
        ("contact.penetration", &["contact.w"]),
        ("hub.z", &[]),
        ("body.az", &[]),
        ("wheel.omega", &[]),
        ("hub.x", &[]),
        ("hub.vx", &[]),
    ] {
        assert!(xml.contains(&unknown(output, deps)), "{output}: {}", unknown(output, deps));
    }
}
