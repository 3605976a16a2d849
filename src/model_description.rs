//! `modelDescription.xml` and the README's variable table, both generated from
//! [`variables`](crate::variables::variables).
//!
//! The GUID is a UUID v5 over the XML written with [`PLACEHOLDER_GUID`], so it changes exactly when
//! the content does. [`model_description_xml_with`] takes any table (for example the default one with
//! other start values) so that a build tool can generate FMUs with other defaults.

use std::fmt;
use std::sync::OnceLock;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesText, Event};
use uuid::Uuid;

use crate::variables::{Causality, Kind, LOG_CATEGORIES, UNITS, Variable, variables};

/// The `modelIdentifier`: the binary is `binaries/<platform>/ref_tire.<so|dll|dylib>`.
pub const MODEL_IDENTIFIER: &str = "ref_tire";
/// The `modelName`.
pub const MODEL_NAME: &str = "RefTire";
/// The GUID written while hashing the content.
pub const PLACEHOLDER_GUID: &str = "{00000000-0000-0000-0000-000000000000}";
/// Line that opens the generated variable table in README.md.
pub const README_BEGIN: &str = "<!-- variables:begin -->";
/// Line that closes the generated variable table in README.md.
pub const README_END: &str = "<!-- variables:end -->";

/// A table that the generator cannot turn into a valid model description.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TableError {
    /// The offending variable, or empty for a problem of the whole table.
    pub variable: String,
    pub problem: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.variable.is_empty() {
            write!(f, "variable table: {}", self.problem)
        } else {
            write!(f, "variable `{}`: {}", self.variable, self.problem)
        }
    }
}

impl std::error::Error for TableError {}

/// `modelDescription.xml` of the default table.
pub fn model_description_xml() -> String {
    static XML: OnceLock<String> = OnceLock::new();
    XML.get_or_init(|| render(&variables(), guid())).clone()
}

/// GUID of the default table, `{xxxxxxxx-...}`; `fmi2Instantiate` must refuse any other.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&variables()))
}

/// `modelDescription.xml` of `vars` after [`check_table`].
pub fn model_description_xml_with(vars: &[Variable]) -> Result<String, TableError> {
    check_table(vars)?;
    Ok(render(vars, &guid_of(vars)))
}

/// GUID of `vars` after [`check_table`].
pub fn guid_with(vars: &[Variable]) -> Result<String, TableError> {
    check_table(vars)?;
    Ok(guid_of(vars))
}

/// The `description` of an FMU built from a parameter file: the model's, naming the tire.
pub fn tire_description(tire: &str) -> String {
    format!("{}, with the parameters of the tire {tire}", env!("CARGO_PKG_DESCRIPTION"))
}

/// `modelDescription.xml` and GUID of an FMU built from a parameter file: the default table with
/// the parameter start values of `params`, and [`tire_description`] of `tire`. `fmu-build --params`
/// writes it, and `fmi2Instantiate` derives the same GUID from the FMU's `resources/params.json`.
pub fn for_tire(tire: &str, params: &crate::physics::TireParameters) -> Result<(String, String), TableError> {
    if !matches!(params.damping, crate::physics::Damping::ModalRatio(_)) {
        let problem = "distributed damping has no FMU variable (only damping.zeta)".into();
        return Err(TableError { variable: "damping.zeta".into(), problem });
    }
    let vars = crate::variables::variables_with_parameters(params);
    check_table(&vars)?;
    let description = tire_description(tire);
    let guid = guid_described(&vars, &description);
    Ok((render_described(&vars, &guid, &description), guid))
}

/// Checks what the FMI 2.0 rules need of the table: value reference = index, unique names, declared
/// units, start values where required (and only there), finite reals, integer starts within bounds.
pub fn check_table(vars: &[Variable]) -> Result<(), TableError> {
    for (i, v) in vars.iter().enumerate() {
        let fail = |problem: String| Err(TableError { variable: v.name.clone(), problem });
        if v.value_reference as usize != i {
            return fail(format!("value reference {} at index {i}", v.value_reference));
        }
        if v.name.is_empty() || vars[..i].iter().any(|o| o.name == v.name) {
            return fail("empty or repeated name".into());
        }
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        match v.kind {
            Kind::Real { unit, start } => {
                if !UNITS.iter().any(|u| u.name == unit) {
                    return fail(format!("unit `{unit}` is not in UNITS"));
                }
                match (needs_start, start) {
                    (true, None) => return fail("a parameter or input needs a start value".into()),
                    (false, Some(_)) => return fail("a calculated variable must not have a start value".into()),
                    (_, Some(x)) if !x.is_finite() => return fail(format!("start value {x} is not finite")),
                    _ => {}
                }
            }
            Kind::Integer { start, min, max } => {
                if !needs_start {
                    return fail("only parameters and inputs may be Integer (their start is required)".into());
                }
                if !(min..=max).contains(&start) {
                    return fail(format!("start {start} outside [{min}, {max}]"));
                }
            }
            Kind::Boolean { .. } => {
                if !needs_start {
                    return fail("only parameters and inputs may be Boolean (their start is required)".into());
                }
            }
        }
    }
    if vars.is_empty() {
        return Err(TableError { variable: String::new(), problem: "no variables".into() });
    }
    Ok(())
}

/// Formats a real so that it parses back to the same `f64` (shortest round-trip digits).
pub fn format_real(x: f64) -> String {
    if x == 0.0 {
        "0".to_owned()
    } else if (1e-3..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The README's variable table (Markdown) of the default table.
pub fn variable_table_markdown() -> String {
    variable_table_markdown_with(&variables())
}

/// The README's variable table (Markdown) of `vars`.
pub fn variable_table_markdown_with(vars: &[Variable]) -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut out = String::from("| Name | Causality | Type | Unit | Start | Description |\n|---|---|---|---|---|---|\n");
    for v in vars {
        let (ty, unit, start) = match v.kind {
            Kind::Real { unit, start } => ("Real", unit, start.map(format_real).unwrap_or_default()),
            Kind::Integer { start, .. } => ("Integer", "", start.to_string()),
            Kind::Boolean { start } => ("Boolean", "", start.to_string()),
        };
        out.push_str(&format!(
            "| `{}` | {} | {ty} | {} | {} | {} |\n",
            v.name,
            v.causality.as_str(),
            cell(unit),
            cell(&start),
            cell(&v.description)
        ));
    }
    out
}

/// `readme` with the text between [`README_BEGIN`] and [`README_END`] replaced by
/// [`variable_table_markdown`]; without the markers, a `## Variables` section is appended.
pub fn readme_with_variable_table(readme: &str) -> String {
    let table = variable_table_markdown();
    match readme_table_span(readme) {
        Some((start, end)) => format!("{}\n{table}{}", &readme[..start], &readme[end..]),
        None => {
            let sep = if readme.is_empty() || readme.ends_with("\n\n") {
                ""
            } else if readme.ends_with('\n') {
                "\n"
            } else {
                "\n\n"
            };
            format!(
                "{readme}{sep}## Variables\n\nGenerated from `src/variables.rs` by \
                 `cargo run -p fmu-build -- --write-generated`; do not edit by hand.\n\n\
                 {README_BEGIN}\n{table}{README_END}\n"
            )
        }
    }
}

/// The generated table currently in `readme` (between the marker lines), if the markers are there.
pub fn readme_variable_table(readme: &str) -> Option<&str> {
    readme_table_span(readme).map(|(start, end)| readme[start..end].strip_prefix('\n').unwrap_or(&readme[start..end]))
}

/// Byte range from the end of [`README_BEGIN`] to the start of [`README_END`].
fn readme_table_span(readme: &str) -> Option<(usize, usize)> {
    let start = readme.find(README_BEGIN)? + README_BEGIN.len();
    let end = start + readme[start..].find(README_END)?;
    Some((start, end))
}

fn guid_of(vars: &[Variable]) -> String {
    guid_described(vars, env!("CARGO_PKG_DESCRIPTION"))
}

fn guid_described(vars: &[Variable], description: &str) -> String {
    let content = render_described(vars, PLACEHOLDER_GUID, description);
    format!("{{{}}}", Uuid::new_v5(&Uuid::NAMESPACE_URL, content.as_bytes()).hyphenated())
}

fn render(vars: &[Variable], guid: &str) -> String {
    render_described(vars, guid, env!("CARGO_PKG_DESCRIPTION"))
}

fn render_described(vars: &[Variable], guid: &str, description: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    // Writing into a Vec<u8> cannot fail.
    write_document(&mut w, vars, guid, description).expect("writing XML into a Vec cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    // All input is `str`, so the output is UTF-8 and the conversion is lossless.
    String::from_utf8_lossy(&bytes).into_owned()
}

type W = Writer<Vec<u8>>;

fn write_document(w: &mut W, vars: &[Variable], guid: &str, description: &str) -> std::io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.write_event(Event::Comment(BytesText::new(
        " Generated from src/variables.rs by fmu-build (option write-generated); do not edit. ",
    )))?;
    let n_events = "0";
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_NAME),
            ("guid", guid),
            ("description", description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("license", env!("CARGO_PKG_LICENSE")),
            ("generationTool", "ref-tire fmu-build"),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", n_events),
        ])
        .write_inner_content(|w| {
            write_co_simulation(w)?;
            write_units(w)?;
            write_log_categories(w)?;
            w.create_element("DefaultExperiment")
                .with_attributes([("startTime", "0"), ("stopTime", "0.2"), ("stepSize", "1e-4")])
                .write_empty()?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| vars.iter().try_for_each(|v| write_variable(w, v)))?;
            write_model_structure(w, vars)
        })?;
    Ok(())
}

fn write_co_simulation(w: &mut W) -> std::io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;
    Ok(())
}

fn write_units(w: &mut W) -> std::io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in UNITS {
            w.create_element("Unit").with_attribute(("name", u.name)).write_inner_content(|w| {
                let exps: Vec<(&str, String)> = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)]
                    .into_iter()
                    .filter(|&(_, e)| e != 0)
                    .map(|(k, e)| (k, e.to_string()))
                    .collect();
                w.create_element("BaseUnit")
                    .with_attributes(exps.iter().map(|(k, e)| (*k, e.as_str())))
                    .write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

fn write_log_categories(w: &mut W) -> std::io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for &(name, description) in LOG_CATEGORIES {
            w.create_element("Category")
                .with_attributes([("name", name), ("description", description)])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `initial` per FMI 2.0 Table 2: parameters and inputs keep their defaults (exact, none).
fn initial(c: Causality) -> Option<&'static str> {
    match c {
        Causality::Parameter | Causality::Input => None,
        Causality::CalculatedParameter | Causality::Output => Some("calculated"),
    }
}

fn write_variable(w: &mut W, v: &Variable) -> std::io::Result<()> {
    let vr = v.value_reference.to_string();
    let mut sv = w.create_element("ScalarVariable").with_attributes([
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
        ("causality", v.causality.as_str()),
        ("variability", v.variability.as_str()),
    ]);
    if let Some(init) = initial(v.causality) {
        sv = sv.with_attribute(("initial", init));
    }
    sv.write_inner_content(|w| {
        match v.kind {
            Kind::Real { unit, start } => {
                let start = start.map(format_real);
                let mut e = w.create_element("Real").with_attribute(("unit", unit));
                if let Some(s) = &start {
                    e = e.with_attribute(("start", s.as_str()));
                }
                e.write_empty()?;
            }
            Kind::Integer { start, min, max } => {
                let (min, max, start) = (min.to_string(), max.to_string(), start.to_string());
                w.create_element("Integer")
                    .with_attributes([("min", min.as_str()), ("max", max.as_str()), ("start", start.as_str())])
                    .write_empty()?;
            }
            Kind::Boolean { start } => {
                w.create_element("Boolean")
                    .with_attribute(("start", if start { "true" } else { "false" }))
                    .write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

fn write_model_structure(w: &mut W, vars: &[Variable]) -> std::io::Result<()> {
    // ScalarVariable indices are 1-based positions in ModelVariables. Outputs are functions of
    // the state alone (inputs act through the next step), so they declare no direct dependency:
    // an importer sees no algebraic loop through the tire.
    let unknowns = |w: &mut W, pick: &dyn Fn(&Variable) -> bool, no_feedthrough: bool| -> std::io::Result<()> {
        for (i, _) in vars.iter().enumerate().filter(|(_, v)| pick(v)) {
            let index = (i + 1).to_string();
            let element = w.create_element("Unknown").with_attribute(("index", index.as_str()));
            let element = if no_feedthrough { element.with_attribute(("dependencies", "")) } else { element };
            element.write_empty()?;
        }
        Ok(())
    };
    w.create_element("ModelStructure").write_inner_content(|w| {
        w.create_element("Outputs")
            .write_inner_content(|w| unknowns(w, &|v| v.causality == Causality::Output, true))?;
        w.create_element("InitialUnknowns")
            .write_inner_content(|w| unknowns(w, &|v| initial(v.causality).is_some(), false))?;
        Ok(())
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attr<'a>(xml: &'a str, name: &str) -> &'a str {
        let key = format!("{name}=\"");
        let start = xml
            .match_indices(&key)
            .find(|&(i, _)| i == 0 || xml.as_bytes()[i - 1].is_ascii_whitespace())
            .map(|(i, _)| i + key.len())
            .unwrap_or_else(|| panic!("no attribute {name}"));
        let len = xml[start..].find('"').unwrap_or_else(|| panic!("unterminated {name}"));
        &xml[start..start + len]
    }

    fn section<'a>(xml: &'a str, tag: &str) -> &'a str {
        let start = xml.find(&format!("<{tag}>")).unwrap_or_else(|| panic!("no <{tag}>"));
        let end = xml.find(&format!("</{tag}>")).unwrap_or_else(|| panic!("no </{tag}>"));
        &xml[start..end]
    }

    fn indices(xml: &str, tag: &str) -> Vec<usize> {
        section(xml, tag).split("<Unknown ").skip(1).map(|u| attr(u, "index").parse().unwrap()).collect()
    }

    #[test]
    fn xml_is_well_formed() {
        let xml = model_description_xml();
        let mut reader = quick_xml::Reader::from_str(&xml);
        reader.config_mut().check_comments = true;
        reader.config_mut().check_end_names = true;
        let mut depth = 0i32;
        loop {
            match reader.read_event() {
                Ok(Event::Start(_)) => depth += 1,
                Ok(Event::End(_)) => depth -= 1,
                Ok(Event::Eof) => break,
                Ok(_) => {}
                Err(e) => panic!("malformed XML at byte {}: {e}", reader.error_position()),
            }
        }
        assert_eq!(depth, 0);
    }

    #[test]
    fn default_table_is_valid() {
        check_table(&variables()).unwrap();
        assert_eq!(model_description_xml_with(&variables()).unwrap(), model_description_xml());
        assert_eq!(guid_with(&variables()).unwrap(), guid());
    }

    #[test]
    fn guid_is_stable_and_follows_start_values() {
        let vars = variables();
        assert_eq!(guid_with(&vars).unwrap(), guid_with(&variables()).unwrap());
        assert_eq!(attr(&model_description_xml(), "guid"), guid());
        let g = guid();
        assert!(g.len() == 38 && g.starts_with('{') && g.ends_with('}'), "{g}");
        assert_ne!(g, PLACEHOLDER_GUID);

        let mut changed = vars.clone();
        let p0 = changed.iter_mut().find(|v| v.name == "p0").unwrap();
        let Kind::Real { start: Some(p), unit } = p0.kind else { panic!("p0 is a real parameter") };
        p0.kind = Kind::Real { unit, start: Some(p * (1.0 + f64::EPSILON)) };
        assert_ne!(guid_with(&changed).unwrap(), g);

        let mut changed = vars.clone();
        let modes = changed.iter_mut().find(|v| v.name == "modes").unwrap();
        let Kind::Integer { start, min, max } = modes.kind else { panic!("modes is an integer") };
        modes.kind = Kind::Integer { start: if start > min { start - 1 } else { start + 1 }, min, max };
        assert_ne!(guid_with(&changed).unwrap(), g);
    }

    #[test]
    fn outputs_and_initial_unknowns_match_the_table() {
        let vars = variables();
        let xml = model_description_xml();
        let outputs: Vec<usize> =
            vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
        assert!(!outputs.is_empty());
        assert_eq!(indices(&xml, "Outputs"), outputs);
        let initial: Vec<usize> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
            .map(|(i, _)| i + 1)
            .collect();
        assert_eq!(indices(&xml, "InitialUnknowns"), initial);
        // The i-th ScalarVariable carries value reference i - 1.
        let svs: Vec<&str> = section(&xml, "ModelVariables").split("<ScalarVariable ").skip(1).collect();
        assert_eq!(svs.len(), vars.len());
        for (sv, v) in svs.iter().zip(&vars) {
            assert_eq!(attr(sv, "valueReference"), v.value_reference.to_string());
        }
    }

    #[test]
    fn every_unit_used_is_declared() {
        let xml = model_description_xml();
        let declared: Vec<&str> =
            section(&xml, "UnitDefinitions").split("<Unit ").skip(1).map(|u| attr(u, "name")).collect();
        let used: Vec<&str> =
            section(&xml, "ModelVariables").split("<Real ").skip(1).map(|r| attr(r, "unit")).collect();
        assert_eq!(used.len(), variables().iter().filter(|v| matches!(v.kind, Kind::Real { .. })).count());
        for u in used {
            assert!(declared.contains(&u), "unit {u} is not declared");
        }
    }

    #[test]
    fn start_values_only_where_allowed() {
        let xml = model_description_xml();
        for sv in section(&xml, "ModelVariables").split("<ScalarVariable ").skip(1) {
            let head = &sv[..sv.find('>').unwrap()];
            match attr(sv, "causality") {
                "input" | "parameter" => {
                    assert!(!head.contains(" initial="), "{sv}");
                    assert!(sv.contains(" start=\""), "{sv}");
                }
                _ => {
                    assert_eq!(attr(head, "initial"), "calculated");
                    assert!(!sv.contains(" start=\""), "{sv}");
                }
            }
        }
    }

    #[test]
    fn reals_round_trip() {
        for x in [0.0, -0.0, 1e-4, 0.285, 1.0 / 3.0, 2.5e5, 1e7, -1.5e-12, f64::MAX, f64::MIN_POSITIVE, 5e-324] {
            assert_eq!(format_real(x).parse::<f64>().unwrap(), x, "{x}");
        }
        assert_eq!(format_real(1e-4), "1e-4");
        assert_eq!(format_real(0.2), "0.2");
    }

    #[test]
    fn bad_tables_are_refused() {
        let mut vars = variables();
        let out = vars.iter_mut().find(|v| v.causality == Causality::Output).unwrap();
        out.kind = Kind::Real { unit: "furlong", start: None };
        assert!(check_table(&vars).unwrap_err().problem.contains("furlong"));

        let mut vars = variables();
        let input = vars.iter_mut().find(|v| v.causality == Causality::Input).unwrap();
        input.kind = Kind::Real { unit: "N", start: Some(f64::NAN) };
        assert!(model_description_xml_with(&vars).is_err());

        let mut vars = variables();
        vars.swap(0, 1);
        assert!(guid_with(&vars).is_err());
    }

    #[test]
    fn readme_table_is_replaced_between_markers() {
        let readme = format!("# t\n\nintro\n\n## Variables\n\n{README_BEGIN}\nold\n{README_END}\n\nmore\n");
        let new = readme_with_variable_table(&readme);
        assert_eq!(readme_variable_table(&new), Some(variable_table_markdown().as_str()));
        assert!(
            new.starts_with("# t\n\nintro\n\n## Variables\n\n") && new.ends_with(&format!("{README_END}\n\nmore\n"))
        );
        assert_eq!(readme_with_variable_table(&new), new);

        let appended = readme_with_variable_table("# t\n");
        assert_eq!(readme_variable_table(&appended), Some(variable_table_markdown().as_str()));
        assert_eq!(readme_with_variable_table(&appended), appended);
    }
}
