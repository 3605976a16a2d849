//! `modelDescription.xml`, its GUID and the README's variable table, generated from a model's
//! [`ModelInfo`] and variable table.
//!
//! The GUID is a UUID v5 over the XML written with [`PLACEHOLDER_GUID`], so it changes exactly when
//! the content does.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesText, Event};
use uuid::Uuid;

use crate::table::{Causality, Kind, TableError, Unit, Variable, check_table};

/// The GUID written while hashing the content.
pub const PLACEHOLDER_GUID: &str = "{00000000-0000-0000-0000-000000000000}";
/// Line that opens the generated variable table in a README.
pub const README_BEGIN: &str = "<!-- variables:begin -->";
/// Line that closes the generated variable table in a README.
pub const README_END: &str = "<!-- variables:end -->";

/// `DefaultExperiment` of the model description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Everything about a model besides its variable table.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo<'a> {
    /// `modelName`.
    pub model_name: &'a str,
    /// `modelIdentifier`: the binary is `binaries/<platform>/<model_identifier>.so`.
    pub model_identifier: &'a str,
    /// The cargo package, named in messages ("... is not a ref-tire FMU state").
    pub package: &'a str,
    pub description: &'a str,
    pub version: &'a str,
    pub license: &'a str,
    /// `generationTool`.
    pub generation_tool: &'a str,
    /// The source file of the table, named in the "do not edit" notes of the generated files.
    pub table_source: &'a str,
    /// The units the table may use.
    pub units: &'a [Unit],
    /// Names and descriptions of the log categories of events, warnings and errors, in that order.
    pub log_categories: [(&'a str, &'a str); 3],
    pub default_experiment: DefaultExperiment,
    /// `canInterpolateInputs`: the model takes first-order input derivatives.
    pub can_interpolate_inputs: bool,
    /// The first 8 bytes of a serialized FMU state of this model.
    pub state_magic: [u8; 8],
}

/// The generated files of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    pub guid: String,
    /// `modelDescription.xml`.
    pub xml: String,
    /// The README's variable table (Markdown).
    pub readme_table: String,
}

impl Generated {
    /// Checks the table ([`check_table`]) and generates the files.
    pub fn of<B>(info: &ModelInfo, vars: &[Variable<B>]) -> Result<Self, TableError> {
        check_table(vars, info.units)?;
        let guid = guid_of(info, vars);
        Ok(Self { xml: render(info, vars, &guid), guid, readme_table: variable_table_markdown(vars) })
    }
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

/// The README's variable table (Markdown) of `vars`.
pub fn variable_table_markdown<B>(vars: &[Variable<B>]) -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut out = String::from("| Name | Causality | Type | Unit | Start | Description |\n|---|---|---|---|---|---|\n");
    for v in vars {
        let (unit, start) = match v.kind {
            Kind::Real { unit, start } => (unit, start.map(format_real).unwrap_or_default()),
            Kind::Integer { start, .. } => ("", start.to_string()),
            Kind::Boolean { start } => ("", start.to_string()),
            Kind::String { start } => ("", start.to_owned()),
        };
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            v.name,
            v.causality.as_str(),
            v.kind.type_name(),
            cell(unit),
            cell(&start),
            cell(&v.description)
        ));
    }
    out
}

/// `readme` with the text between [`README_BEGIN`] and [`README_END`] replaced by `table`; without
/// the markers, a `## Variables` section is appended, naming `table_source`.
pub fn readme_with_variable_table(readme: &str, table: &str, table_source: &str) -> String {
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
                "{readme}{sep}## Variables\n\nGenerated from `{table_source}` by \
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

/// The first line where a committed generated file and what the generator writes differ: its
/// number (from 1) and both lines (`<end of file>` past the end of one; line 0 if only the line
/// endings differ). `None` if they are equal.
pub fn first_difference<'a>(committed: &'a str, generated: &'a str) -> Option<(usize, &'a str, &'a str)> {
    if committed == generated {
        return None;
    }
    let end = std::iter::repeat("<end of file>");
    let lines = committed.lines().count().max(generated.lines().count());
    let differing = committed.lines().chain(end.clone()).zip(generated.lines().chain(end)).take(lines);
    Some(
        differing
            .enumerate()
            .find(|(_, (c, g))| c != g)
            .map_or((0, "<line endings differ>", ""), |(i, (c, g))| (i + 1, c, g)),
    )
}

/// Checks that `xml` is well-formed: every element closed with its own name, comments valid.
pub fn check_well_formed(xml: &str) -> Result<(), String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    reader.config_mut().check_comments = true;
    reader.config_mut().check_end_names = true;
    let mut depth = 0i32;
    loop {
        match reader.read_event() {
            Ok(Event::Start(_)) => depth += 1,
            Ok(Event::End(_)) => depth -= 1,
            Ok(Event::Eof) => break,
            Ok(_) => {}
            Err(e) => return Err(format!("malformed XML at byte {}: {e}", reader.error_position())),
        }
    }
    if depth == 0 { Ok(()) } else { Err(format!("{depth} elements are not closed")) }
}

fn guid_of<B>(info: &ModelInfo, vars: &[Variable<B>]) -> String {
    let content = render(info, vars, PLACEHOLDER_GUID);
    format!("{{{}}}", Uuid::new_v5(&Uuid::NAMESPACE_URL, content.as_bytes()).hyphenated())
}

fn render<B>(info: &ModelInfo, vars: &[Variable<B>], guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    // Writing into a Vec<u8> cannot fail.
    write_document(&mut w, info, vars, guid).expect("writing XML into a Vec cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    // All input is `str`, so the output is UTF-8 and the conversion is lossless.
    String::from_utf8_lossy(&bytes).into_owned()
}

type W = Writer<Vec<u8>>;

fn write_document<B>(w: &mut W, info: &ModelInfo, vars: &[Variable<B>], guid: &str) -> std::io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let note = format!(" Generated from {} by fmu-build (option write-generated); do not edit. ", info.table_source);
    w.write_event(Event::Comment(BytesText::new(&note)))?;
    let n_events = "0";
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", info.model_name),
            ("guid", guid),
            ("description", info.description),
            ("version", info.version),
            ("license", info.license),
            ("generationTool", info.generation_tool),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", n_events),
        ])
        .write_inner_content(|w| {
            write_co_simulation(w, info)?;
            write_units(w, info.units)?;
            write_log_categories(w, &info.log_categories)?;
            let e = &info.default_experiment;
            let (start, stop, step) = (format_real(e.start_time), format_real(e.stop_time), format_real(e.step_size));
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", start.as_str()),
                    ("stopTime", stop.as_str()),
                    ("stepSize", step.as_str()),
                ])
                .write_empty()?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| vars.iter().try_for_each(|v| write_variable(w, v)))?;
            write_model_structure(w, vars)
        })?;
    Ok(())
}

/// The capabilities are those of the kit's fmi2 functions (see `exports`), except
/// `canInterpolateInputs`, which is the model's.
fn write_co_simulation(w: &mut W, info: &ModelInfo) -> std::io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", info.model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", if info.can_interpolate_inputs { "true" } else { "false" }),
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

fn write_units(w: &mut W, units: &[Unit]) -> std::io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for u in units {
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

fn write_log_categories(w: &mut W, categories: &[(&str, &str)]) -> std::io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for &(name, description) in categories {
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

fn write_variable<B>(w: &mut W, v: &Variable<B>) -> std::io::Result<()> {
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
            Kind::String { start } => {
                w.create_element("String").with_attribute(("start", start)).write_empty()?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// `dependencies` of an output: the 1-based indices of the inputs it names, ascending ("" for
/// none). The names were checked by [`check_table`].
fn dependency_indices<B>(vars: &[Variable<B>], v: &Variable<B>) -> String {
    let names = v.dependencies.as_deref().unwrap_or_default();
    let indices = vars.iter().enumerate().filter(|(_, o)| names.contains(&o.name)).map(|(i, _)| (i + 1).to_string());
    indices.collect::<Vec<_>>().join(" ")
}

fn write_model_structure<B>(w: &mut W, vars: &[Variable<B>]) -> std::io::Result<()> {
    // ScalarVariable indices are 1-based positions in ModelVariables. Outputs list the inputs
    // they depend on directly; initial unknowns declare no dependencies (they may depend on all).
    w.create_element("ModelStructure").write_inner_content(|w| {
        w.create_element("Outputs").write_inner_content(|w| {
            for (i, v) in vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output) {
                let (index, dependencies) = ((i + 1).to_string(), dependency_indices(vars, v));
                w.create_element("Unknown")
                    .with_attributes([("index", index.as_str()), ("dependencies", dependencies.as_str())])
                    .write_empty()?;
            }
            Ok(())
        })?;
        w.create_element("InitialUnknowns").write_inner_content(|w| {
            for (i, _) in vars.iter().enumerate().filter(|(_, v)| initial(v.causality).is_some()) {
                w.create_element("Unknown").with_attribute(("index", (i + 1).to_string().as_str())).write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Causality::*, TableBuilder};

    const UNITS: &[Unit] = &[Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 }];

    fn info() -> ModelInfo<'static> {
        ModelInfo {
            model_name: "Toy",
            model_identifier: "toy",
            package: "toy",
            description: "A toy",
            version: "1.0",
            license: "MIT",
            generation_tool: "test",
            table_source: "toy.rs",
            units: UNITS,
            log_categories: [("logEvents", "e"), ("logStatusWarning", "w"), ("logStatusError", "x")],
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-3 },
            can_interpolate_inputs: false,
            state_magic: *b"TOY\0\0\0\0\0",
        }
    }

    /// p, u1, u2, y (depends on u2 and u1), z (on nothing), c (calculated), label (String).
    fn table() -> Vec<Variable<()>> {
        let real = |start| Kind::Real { unit: "m", start };
        let mut t = TableBuilder::new();
        t.push("p", Parameter, real(Some(1.0)), (), "a parameter");
        t.push("u1", Input, real(Some(0.0)), (), "input 1");
        t.push("u2", Input, real(Some(0.0)), (), "input 2");
        t.push("y", Output, real(None), (), "feedthrough").dependencies = Some(vec!["u2".into(), "u1".into()]);
        t.push("z", Output, real(None), (), "state");
        t.push("c", CalculatedParameter, real(None), (), "calculated");
        t.push("label", Parameter, Kind::String { start: "a & b" }, (), "text");
        t.build()
    }

    fn section<'a>(xml: &'a str, tag: &str) -> &'a str {
        let start = xml.find(&format!("<{tag}>")).unwrap_or_else(|| panic!("no <{tag}>"));
        &xml[start..xml.find(&format!("</{tag}>")).unwrap_or_else(|| panic!("no </{tag}>"))]
    }

    #[test]
    fn outputs_list_their_dependencies_by_one_based_index() {
        let xml = Generated::of(&info(), &table()).unwrap().xml;
        let outputs = section(&xml, "Outputs");
        // y is ScalarVariable 4 and depends on u1 (1-based 2) and u2 (3), in ascending order.
        assert!(outputs.contains(r#"<Unknown index="4" dependencies="2 3"/>"#), "{outputs}");
        assert!(outputs.contains(r#"<Unknown index="5" dependencies=""/>"#), "{outputs}");
        assert_eq!(outputs.matches("<Unknown ").count(), 2);
        // Initial unknowns (outputs and the calculated parameter) declare no dependencies.
        let initial = section(&xml, "InitialUnknowns");
        assert_eq!(initial.matches("<Unknown ").count(), 3);
        assert!(!initial.contains("dependencies"), "{initial}");
        assert!(xml.contains(r#"<String start="a &amp; b"/>"#), "{xml}");
        assert!(xml.contains(r#"canInterpolateInputs="false""#));
        assert!(xml.contains(r#"<DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>"#));
    }

    #[test]
    fn xml_is_well_formed() {
        check_well_formed(&Generated::of(&info(), &table()).unwrap().xml).unwrap();
        // The check can fail: an unclosed element, a mismatched end, a bad comment.
        for bad in ["<a><b></b>", "<a></b>", "<a><!-- x -- y --></a>"] {
            assert!(check_well_formed(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn first_difference_names_the_line() {
        assert_eq!(first_difference("a\nb\n", "a\nb\n"), None);
        assert_eq!(first_difference("a\nb\nc", "a\nx\nc"), Some((2, "b", "x")));
        assert_eq!(first_difference("a\nb", "a"), Some((2, "b", "<end of file>")));
        // Same lines, other line endings: reported, not searched for forever.
        assert_eq!(first_difference("a\r\nb\n", "a\nb"), Some((0, "<line endings differ>", "")));
    }

    #[test]
    fn the_guid_follows_the_content_and_only_the_content() {
        let base = Generated::of(&info(), &table()).unwrap();
        assert_eq!(Generated::of(&info(), &table()).unwrap(), base, "not deterministic");
        assert!(base.xml.contains(&format!("guid=\"{}\"", base.guid)));
        assert!(base.guid.len() == 38 && base.guid.starts_with('{') && base.guid != PLACEHOLDER_GUID);
        type Edit = fn(&mut Vec<Variable<()>>, &mut ModelInfo<'static>);
        let changed: [(&str, Edit); 5] = [
            ("a dependency dropped", |t, _| t[3].dependencies = Some(vec!["u1".into()])),
            ("feedthrough removed", |t, _| t[3].dependencies = None),
            ("a start value", |t, _| t[0].kind = Kind::Real { unit: "m", start: Some(1.0 + 1e-15) }),
            ("a description", |t, _| t[4].description.push('.')),
            ("the model description", |_, i| i.description = "Another toy"),
        ];
        for (what, change) in changed {
            let (mut t, mut i) = (table(), info());
            change(&mut t, &mut i);
            assert_ne!(Generated::of(&i, &t).unwrap().guid, base.guid, "{what}");
        }
    }

    #[test]
    fn bad_dependencies_and_tables_are_refused() {
        type Edit = fn(&mut Vec<Variable<()>>);
        let cases: [(&str, Edit, &str); 6] = [
            ("unknown input", |t| t[3].dependencies = Some(vec!["u3".into()]), "not an input"),
            ("on an output", |t| t[3].dependencies = Some(vec!["z".into()]), "not an input"),
            ("on a parameter", |t| t[3].dependencies = Some(vec!["p".into()]), "not an input"),
            ("twice", |t| t[3].dependencies = Some(vec!["u1".into(), "u1".into()]), "twice"),
            ("of an input", |t| t[1].dependencies = Some(vec![]), "only outputs"),
            ("undeclared unit", |t| t[4].kind = Kind::Real { unit: "furlong", start: None }, "furlong"),
        ];
        for (what, change, needle) in cases {
            let mut t = table();
            change(&mut t);
            let e = Generated::of(&info(), &t).unwrap_err();
            assert!(e.problem.contains(needle), "{what}: {e}");
        }
    }

    #[test]
    fn readme_table_goes_between_the_markers() {
        let table = variable_table_markdown(&table());
        assert!(table.contains("| `label` | parameter | String |  | a & b | text |\n"), "{table}");
        let readme = format!("# t\n\n{README_BEGIN}\nold\n{README_END}\n\nmore\n");
        let new = readme_with_variable_table(&readme, &table, "toy.rs");
        assert_eq!(readme_variable_table(&new), Some(table.as_str()));
        assert!(new.ends_with(&format!("{README_END}\n\nmore\n")));
        let appended = readme_with_variable_table("", &table, "toy.rs");
        assert!(appended.starts_with("## Variables\n\nGenerated from `toy.rs` by "), "{appended}");
        assert_eq!(readme_with_variable_table(&appended, &table, "toy.rs"), appended);
    }
}
