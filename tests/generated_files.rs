//! The committed generated files must match what the generator writes from `src/variables.rs`.

use std::path::Path;

use fmu_kit::description::first_difference;
use ref_tire::model_description::{
    README_BEGIN, README_END, model_description_xml, readme_variable_table, variable_table_markdown,
};

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-generated`";

fn read(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("reading {}: {e}; {REGENERATE}", path.display()))
}

/// Panics with the first differing line of `committed` and `generated`.
fn assert_same(what: &str, committed: &str, generated: &str) {
    if let Some((line, c, g)) = first_difference(committed, generated) {
        panic!("{what} is stale; {REGENERATE}\nfirst difference at line {line}:\n  committed: {c}\n  generated: {g}");
    }
}

#[test]
fn committed_model_description_is_up_to_date() {
    assert_same(
        "modelDescription/modelDescription.xml",
        &read("modelDescription/modelDescription.xml"),
        &model_description_xml(),
    );
}

#[test]
fn readme_variable_table_is_up_to_date() {
    let readme = read("README.md");
    let table = readme_variable_table(&readme)
        .unwrap_or_else(|| panic!("README.md lacks the lines {README_BEGIN} ... {README_END}; {REGENERATE}"));
    assert_same("the variable table in README.md", table, &variable_table_markdown());
}
