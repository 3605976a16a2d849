//! The describe binary of an FMU crate: it prints the FMU's generated files as JSON
//! ([`Description`]) for fmu-build, which packs them with the cdylib. fmu-build so never links a
//! model's library (each defines the 44 `fmi2*` symbols; two in one binary do not link).
//!
//! A model's crate has `src/bin/describe.rs` (a `[[bin]]` with a name of its own in the workspace,
//! as `ref-tire-describe`) with a unit type implementing [`Describe`] and
//! `fn main() -> ExitCode { fmu_kit::describe::main::<T>() }`.
//! The binary takes no argument, or `--params FILE` for the FMU of a parameter file
//! ([`Describe::with_parameter_file`]). Its notes go to stderr; on failure it prints the message
//! alone on stderr and exits with 1.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use quick_xml::Writer;
use quick_xml::events::{BytesText, Event};
use serde::{Deserialize, Serialize};

use crate::description::{Generated, ModelInfo};
use crate::table::TableError;

/// The FMU's path of `modelDescription.xml`.
pub const MODEL_DESCRIPTION: &str = "modelDescription.xml";
/// The FMU's path of its documentation page.
pub const DOCUMENTATION: &str = "documentation/index.html";

/// What a model's describe binary knows and fmu-build does not.
pub trait Describe {
    /// The model's description, besides its variable table.
    const INFO: ModelInfo<'static>;
    /// The paragraphs of `documentation/index.html` (the GUID and version follow).
    const DOCUMENTATION: &'static [&'static str];

    /// The generated files of the default variable table (the committed ones).
    fn generated() -> Result<Generated, TableError>;

    /// The FMU of the parameter file `path` (`fmu-build --params`). Default: refused.
    fn with_parameter_file(path: &Path) -> Result<Variant, String> {
        Err(format!("--params {}: the model {} takes no parameter file", path.display(), Self::INFO.model_name))
    }
}

/// An FMU other than the default one: another modelDescription.xml and the files that go with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    pub model_description: String,
    pub guid: String,
    /// Paragraphs of `documentation/index.html` after [`Describe::DOCUMENTATION`].
    pub documentation: Vec<String>,
    /// Files under `resources/`: path inside it and content.
    pub resources: Vec<(String, String)>,
}

/// What a describe binary prints (JSON).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Description {
    /// `modelIdentifier`: the binary is `binaries/<platform>/<model_identifier>.<so|dll|dylib>`.
    pub model_identifier: String,
    /// The FMU's GUID.
    pub guid: String,
    /// The committed generated files (of the default table), for `fmu-build --write-generated`.
    pub committed: Committed,
    /// The FMU's text files by their path inside it: [`MODEL_DESCRIPTION`], [`DOCUMENTATION`],
    /// `resources/...`.
    pub files: BTreeMap<String, String>,
}

/// The generated files a model's folder commits.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Committed {
    /// `modelDescription/modelDescription.xml`.
    pub model_description: String,
    /// The README's variable table (Markdown).
    pub readme_table: String,
    /// The source file of the table, named in the README.
    pub table_source: String,
}

/// The description of `D`'s default FMU, or with `parameter_file` that of its variant.
pub fn describe<D: Describe>(parameter_file: Option<&Path>) -> Result<Description, String> {
    let info = &D::INFO;
    let generated = D::generated().map_err(|e| format!("{}: the variable table: {e}", info.model_name))?;
    let committed = Committed {
        model_description: generated.xml.clone(),
        readme_table: generated.readme_table,
        table_source: info.table_source.to_owned(),
    };
    let mut paragraphs: Vec<String> = D::DOCUMENTATION.iter().map(|p| (*p).to_owned()).collect();
    let mut files = BTreeMap::new();
    let (guid, xml) = match parameter_file {
        None => (generated.guid, generated.xml),
        Some(path) => {
            let variant = D::with_parameter_file(path)?;
            paragraphs.extend(variant.documentation);
            for (name, content) in variant.resources {
                files.insert(format!("resources/{name}"), content);
            }
            (variant.guid, variant.model_description)
        }
    };
    paragraphs.push(format!("GUID {guid}, version {}.", info.version));
    files.insert(DOCUMENTATION.to_owned(), documentation_html(info, &paragraphs));
    files.insert(MODEL_DESCRIPTION.to_owned(), xml);
    Ok(Description { model_identifier: info.model_identifier.to_owned(), guid, committed, files })
}

/// The describe binary's `main`: `[--params FILE]`, the [`Description`] as JSON on stdout.
pub fn main<D: Describe>() -> ExitCode {
    match parse_args(std::env::args_os().skip(1)).and_then(|path| describe::<D>(path.as_deref())) {
        Ok(description) => match serde_json::to_string(&description) {
            Ok(json) => {
                println!("{json}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("writing the description as JSON: {e}");
                ExitCode::FAILURE
            }
        },
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}

fn parse_args(mut args: impl Iterator<Item = std::ffi::OsString>) -> Result<Option<PathBuf>, String> {
    const USAGE: &str = "usage: <describe> [--params FILE]";
    let path = match args.next() {
        None => return Ok(None),
        Some(flag) if flag == "--params" => args.next().ok_or_else(|| format!("--params needs a FILE; {USAGE}"))?,
        Some(other) => return Err(format!("unknown argument {}; {USAGE}", other.to_string_lossy())),
    };
    match args.next() {
        None => Ok(Some(PathBuf::from(path))),
        Some(extra) => Err(format!("unexpected argument {}; {USAGE}", extra.to_string_lossy())),
    }
}

/// `documentation/index.html`: the model's name as title and heading, then `paragraphs`.
pub fn documentation_html(info: &ModelInfo, paragraphs: &[String]) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let title = format!("{} FMU", info.model_name);
    // Writing into a Vec<u8> cannot fail.
    write_documentation(&mut w, &title, paragraphs).expect("writing HTML into a Vec cannot fail");
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    // All input is `str`, so the output is UTF-8 and the conversion is lossless.
    String::from_utf8_lossy(&bytes).into_owned()
}

fn write_documentation(w: &mut Writer<Vec<u8>>, title: &str, paragraphs: &[String]) -> std::io::Result<()> {
    w.write_event(Event::DocType(BytesText::from_escaped("html")))?;
    w.create_element("html").with_attribute(("lang", "en")).write_inner_content(|w| {
        w.create_element("head").write_inner_content(|w| {
            w.create_element("meta").with_attribute(("charset", "utf-8")).write_empty()?;
            w.create_element("title").write_text_content(BytesText::new(title))?;
            Ok(())
        })?;
        w.create_element("body").write_inner_content(|w| {
            w.create_element("h1").write_text_content(BytesText::new(title))?;
            for p in paragraphs {
                w.create_element("p").write_text_content(BytesText::new(p))?;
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
    use crate::description::DefaultExperiment;
    use crate::table::{Causality, Kind, TableBuilder, Unit};

    struct Toy;

    const UNITS: &[Unit] = &[Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0 }];

    impl Describe for Toy {
        const INFO: ModelInfo<'static> = ModelInfo {
            model_name: "Toy",
            model_identifier: "toy",
            package: "toy",
            description: "A toy",
            version: "1.2.3",
            license: "MIT",
            generation_tool: "test",
            table_source: "toy.rs",
            units: UNITS,
            log_categories: [("a", "A"), ("b", "B"), ("c", "C")],
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
            can_interpolate_inputs: false,
            state_magic: *b"TOYTOY\0\0",
        };
        const DOCUMENTATION: &'static [&'static str] = &["A toy & <its> doc."];
        fn generated() -> Result<Generated, TableError> {
            let mut t = TableBuilder::new();
            t.push("x", Causality::Output, Kind::Real { unit: "m", start: None }, (), "Position");
            Generated::of(&Self::INFO, &t.build())
        }
    }

    #[test]
    fn default_description_has_the_generated_files() {
        let d = describe::<Toy>(None).unwrap();
        let generated = Toy::generated().unwrap();
        assert_eq!(d.model_identifier, "toy");
        assert_eq!(d.guid, generated.guid);
        assert_eq!(d.files.keys().collect::<Vec<_>>(), [DOCUMENTATION, MODEL_DESCRIPTION]);
        assert_eq!(d.files[MODEL_DESCRIPTION], generated.xml);
        assert_eq!(d.committed.model_description, generated.xml);
        assert_eq!(d.committed.readme_table, generated.readme_table);
        assert_eq!(d.committed.table_source, "toy.rs");
        let html = &d.files[DOCUMENTATION];
        assert!(html.contains("<p>A toy &amp; &lt;its&gt; doc.</p>"), "{html}");
        assert!(html.contains(&format!("<p>GUID {}, version 1.2.3.</p>", generated.guid)), "{html}");
        let json = serde_json::to_string(&d).unwrap();
        assert_eq!(serde_json::from_str::<Description>(&json).unwrap(), d);
    }

    #[test]
    fn a_model_without_variants_refuses_a_parameter_file() {
        let e = describe::<Toy>(Some(Path::new("p.json"))).unwrap_err();
        assert_eq!(e, "--params p.json: the model Toy takes no parameter file");
    }

    #[test]
    fn arguments() {
        let args = |a: &[&str]| parse_args(a.iter().map(std::ffi::OsString::from).collect::<Vec<_>>().into_iter());
        assert_eq!(args(&[]), Ok(None));
        assert_eq!(args(&["--params", "a.json"]), Ok(Some(PathBuf::from("a.json"))));
        assert!(args(&["--params"]).unwrap_err().contains("needs a FILE"));
        assert!(args(&["--x"]).unwrap_err().contains("unknown argument --x"));
        assert!(args(&["--params", "a", "b"]).unwrap_err().contains("unexpected argument b"));
    }
}
