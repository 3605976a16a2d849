//! Builds the workspace's FMUs and writes their committed generated files.
//!
//! - `cargo run --release -p fmu-build`: build the release cdylib of the tire, pack
//!   `target/fmu/ref_tire.fmu`, print its path last. `-- --model <NAME>` packs another model of
//!   [`MODELS`] instead (`target/fmu/<modelIdentifier>.fmu`).
//! - `cargo run -p fmu-build -- --write-generated`: rewrite every model's
//!   `modelDescription/modelDescription.xml` and the variable table of its README (or only those of
//!   `--model`), then exit.
//! - `cargo run --release -p fmu-build -- --params params/X.json`: a tire FMU whose parameter start
//!   values come from the parameter file, written to `target/fmu/X/ref_tire.fmu`. It carries the file
//!   as `resources/params.json`; its GUID is derived from it (`model_description::for_tire`), and the
//!   same binary accepts it at fmi2Instantiate (see `docs/parameter-files.md`).
//!
//! Adding a model (as the quarter car, quarter-car-fmu): its crate implements `fmu_kit::FmuModel`
//! and invokes `fmu_kit::export_fmi2!` in its cdylib; fmu-build needs only its description and
//! table, from a source file of the model that uses nothing but fmu-kit (see [`MODELS`]). fmu-build must
//! not link the model's library: that would put a second set of fmi2 symbols into this binary,
//! next to the tire's.

use std::fs;
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use clap::Parser;
use clap::builder::PossibleValuesParser;
use fmu_kit::description::readme_with_variable_table;
use fmu_kit::{Generated, ModelInfo, TableError};
use quick_xml::Writer;
use quick_xml::events::{BytesText, Event};
use ref_tire::fmi::resources::PARAMS_FILE;
use ref_tire::model_description;
use ref_tire::params_file::ParameterFile;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The quarter car's description and table: a file of its FMU crate that uses only fmu-kit and
/// std. fmu-build must not link the crate itself (a second set of fmi2 symbols next to the tire's).
#[path = "../../quarter-car-fmu/src/description.rs"]
#[allow(dead_code)]
mod quarter_car;

/// A model fmu-build packs: what differs from one FMU to another.
struct Model {
    /// The `--model` value.
    name: &'static str,
    /// The cargo package of its cdylib.
    package: &'static str,
    /// The cargo library name of that package: the cdylib is `lib<library>.so`, packed as
    /// `binaries/<platform>/<modelIdentifier>.so`.
    library: &'static str,
    /// The folder, from the workspace root (empty: the root), of its committed `modelDescription/`
    /// and `README.md`.
    folder: &'static str,
    info: ModelInfo<'static>,
    /// Its generated files, from its description and its table.
    generated: fn() -> std::result::Result<Generated, TableError>,
    /// The paragraphs of `documentation/index.html` (the GUID and version follow).
    documentation: &'static [&'static str],
}

/// The models, the tire first (the default).
const MODELS: &[Model] = &[
    Model {
        name: "ref-tire",
        package: "ref-tire",
        library: "ref_tire",
        folder: "",
        info: model_description::INFO,
        generated: || Ok(model_description::generated().clone()),
        documentation: &[
            "The ring-on-elastic-foundation (REF) tire model of Wei, Nasdala and Rothert, \
             J. Sound Vib. 320 (2009) 145-162, as an FMI 2.0 co-simulation FMU.",
            "Inputs: wheel spin omega, the contact forces contact.Fz and contact.Fx, and the hub \
             accelerations hub.ax and hub.az. Outputs: the axle forces and moment, the contact \
             deformation and the radial ring profile ring.w[1..72]. See modelDescription.xml for \
             every variable with its unit and description.",
            "The README.md of the ref-tire source repository documents the model, its variable \
             table and how to build this FMU (cargo run --release -p fmu-build).",
        ],
    },
    // The quarter car. Its FMI adapter is the crate quarter-car-fmu (the physics crate quarter-car
    // exports no fmi2 symbols, so that the root crate's tests can link it next to ref_tire); the
    // description and table come from its src/description.rs, compiled in below.
    Model {
        name: "quarter-car",
        package: "quarter-car-fmu",
        library: "quarter_car_fmu",
        folder: "quarter-car-fmu",
        info: quarter_car::INFO,
        generated: || Generated::of(&quarter_car::INFO, &quarter_car::variables()),
        documentation: &[
            "A quarter car (body, suspension spring and damper, hub) on a point-contact road with \
             flat, step, cleat and sine profiles, as an FMI 2.0 co-simulation FMU, to drive the REF \
             tire FMU (ref_tire.fmu).",
            "Inputs: the tire's axle.Fz, contact.w and contact.dw. Outputs: hub.az (to the tire's \
             hub.az, without gravity), contact.Fz (to the tire's contact.Fz), wheel.omega (to the \
             tire's omega), and the heights, velocities and accelerations of body and hub. hub.az \
             and contact.Fz depend directly on the inputs: evaluate the tire first at each \
             communication point. See modelDescription.xml for every variable.",
            "docs/cosimulation.md of the ref-tire source repository documents the coupling, the \
             init.equilibrium scheme and the communication step (1e-4 s with the default tire and \
             its exact propagator, propagator = 2, and gravity = 9.81).",
        ],
    },
];

fn model_names() -> impl Iterator<Item = &'static str> {
    MODELS.iter().map(|m| m.name)
}

/// Build an FMU of this workspace (FMI 2.0 co-simulation).
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    /// The model to pack [default: ref-tire]; with --write-generated, the only one to write.
    #[arg(long, value_name = "NAME", value_parser = PossibleValuesParser::new(model_names()))]
    model: Option<String>,
    /// Rewrite modelDescription/modelDescription.xml and the README's variable table, then exit.
    #[arg(long)]
    write_generated: bool,
    /// Pack the existing release library instead of running `cargo build --release` first.
    #[arg(long)]
    no_build: bool,
    /// The tire only: take the parameter start values from this parameter file (JSON, see
    /// docs/parameter-files.md).
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Where to write the FMU [default: target/fmu/<modelIdentifier>.fmu, or
    /// target/fmu/<params stem>/ref_tire.fmu].
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

type Result<T> = std::result::Result<T, String>;

fn main() -> ExitCode {
    let cli = Cli::parse();
    let chosen = MODELS.iter().find(|m| Some(m.name) == cli.model.as_deref());
    let result = if cli.write_generated {
        chosen.map_or(MODELS, std::slice::from_ref).iter().try_for_each(write_generated)
    } else {
        build_fmu(chosen.unwrap_or(&MODELS[0]), !cli.no_build, cli.params.as_deref(), cli.out)
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (`fmu-build/..`).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned())
}

/// `modelDescription.xml` of a model, committed in its folder.
fn committed_model_description(root: &Path, model: &Model) -> PathBuf {
    root.join(model.folder).join("modelDescription").join("modelDescription.xml")
}

fn write_generated(model: &Model) -> Result<()> {
    let root = workspace_root();
    let generated = (model.generated)().map_err(|e| format!("{}: {e}", model.name))?;
    let md = committed_model_description(&root, model);
    fs::create_dir_all(md.parent().unwrap_or(&root)).map_err(|e| format!("creating {}: {e}", md.display()))?;
    write_if_changed(&md, &generated.xml)?;

    let readme = root.join(model.folder).join("README.md");
    let old = match fs::read_to_string(&readme) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        other => other.map_err(|e| format!("reading {}: {e}", readme.display()))?,
    };
    write_if_changed(&readme, &readme_with_variable_table(&old, &generated.readme_table, model.info.table_source))?;
    Ok(())
}

fn write_if_changed(path: &Path, text: &str) -> Result<()> {
    if fs::read_to_string(path).ok().as_deref() == Some(text) {
        eprintln!("fmu-build: {} is up to date", path.display());
        return Ok(());
    }
    fs::write(path, text).map_err(|e| format!("writing {}: {e}", path.display()))?;
    eprintln!("fmu-build: wrote {}", path.display());
    Ok(())
}

/// Platform folder and file name of the binary inside the FMU, and cargo's name for the cdylib of
/// the library `lib`.
fn platform(id: &str, lib: &str) -> Result<(&'static str, String, String)> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok(("linux64", format!("{id}.so"), format!("lib{lib}.so"))),
        ("windows", "x86_64") => Ok(("win64", format!("{id}.dll"), format!("{lib}.dll"))),
        ("macos", "x86_64" | "aarch64") => Ok(("darwin64", format!("{id}.dylib"), format!("lib{lib}.dylib"))),
        (os, arch) => Err(format!("no FMI 2.0 platform folder for {os}/{arch}")),
    }
}

/// The workspace's target directory, as cargo sees it (honours CARGO_TARGET_DIR and config files).
fn target_dir(root: &Path) -> Result<PathBuf> {
    let out = Command::new(cargo())
        .args(["metadata", "--format-version", "1", "--no-deps", "--manifest-path"])
        .arg(root.join("Cargo.toml"))
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("running `{} metadata`: {e}", cargo()))?;
    if !out.status.success() {
        return Err(format!("`cargo metadata` failed ({})", out.status));
    }
    let meta: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| format!("parsing `cargo metadata` output: {e}"))?;
    meta["target_directory"]
        .as_str()
        .map(PathBuf::from)
        .ok_or_else(|| "`cargo metadata` reported no target_directory".to_owned())
}

/// `cargo build --release -p <package> --lib`, with `-p fmu-build` added so that features resolve as
/// in `cargo run --release -p fmu-build` and the two builds do not invalidate each other.
fn build_library(root: &Path, package: &str) -> Result<()> {
    eprintln!("fmu-build: cargo build --release -p {package} -p fmu-build --lib");
    let status = Command::new(cargo())
        .args(["build", "--release", "-p", package, "-p", "fmu-build", "--lib", "--manifest-path"])
        .arg(root.join("Cargo.toml"))
        .status()
        .map_err(|e| format!("running `{} build`: {e}", cargo()))?;
    if !status.success() {
        return Err(format!("`cargo build --release -p {package} --lib` failed ({status}); see the errors above"));
    }
    Ok(())
}

/// What the FMU is built from: the default table, or a parameter file.
struct Flavour {
    xml: String,
    guid: String,
    /// The parameter file (canonical JSON) and the tire's name.
    tire: Option<(String, String)>,
    /// Sub-folder of target/fmu for the output.
    folder: Option<String>,
}

fn flavour(model: &Model, generated: &Generated, params: Option<&Path>) -> Result<Flavour> {
    let Some(path) = params else {
        return Ok(Flavour { xml: generated.xml.clone(), guid: generated.guid.clone(), tire: None, folder: None });
    };
    if model.package != "ref-tire" {
        return Err(format!("--params is a tire parameter file; the model {} takes none", model.name));
    }
    let file = ParameterFile::read(path)?;
    let (xml, guid) = model_description::for_tire(&file.name, &file.parameters).map_err(|e| e.to_string())?;
    let json = file.to_json().map_err(|e| format!("{}: {e}", path.display()))?;
    let stem = path.file_stem().map_or_else(|| "params".into(), |s| s.to_string_lossy().into_owned());
    let folder: String =
        stem.chars().map(|c| if c.is_ascii_alphanumeric() || "._-".contains(c) { c } else { '_' }).collect();
    eprintln!("fmu-build: parameters of the tire \"{}\" from {}", file.name, path.display());
    Ok(Flavour { xml, guid, tire: Some((json, file.name)), folder: Some(folder) })
}

fn build_fmu(model: &Model, build: bool, params: Option<&Path>, out: Option<PathBuf>) -> Result<()> {
    let root = workspace_root();
    let generated = (model.generated)().map_err(|e| format!("{}: {e}", model.name))?;
    let flavour = flavour(model, &generated, params)?;
    let id = model.info.model_identifier;
    let (platform, binary_name, cargo_name) = platform(id, model.library)?;
    if build {
        build_library(&root, model.package)?;
    }
    let target = target_dir(&root)?;
    let library = target.join("release").join(&cargo_name);
    let binary = fs::read(&library).map_err(|e| {
        let package = model.package;
        format!("reading {} ({e}); build it with `cargo build --release -p {package} --lib`", library.display())
    })?;

    let committed = committed_model_description(&root, model);
    if fs::read_to_string(&committed).ok().as_deref() != Some(generated.xml.as_str()) {
        eprintln!(
            "fmu-build: warning: {} is stale; run `cargo run -p fmu-build -- --write-generated`",
            committed.display()
        );
    }

    let tire_name = flavour.tire.as_ref().map(|(_, name)| name.as_str());
    let documentation = documentation_html(model, &flavour.guid, tire_name)?;
    let mut files: Vec<(String, Vec<u8>, u32)> = vec![
        ("modelDescription.xml".to_owned(), flavour.xml.into_bytes(), 0o644),
        (format!("binaries/{platform}/{binary_name}"), binary, 0o755),
        ("documentation/index.html".to_owned(), documentation.into_bytes(), 0o644),
    ];
    if let Some((json, _)) = flavour.tire {
        files.push((format!("resources/{PARAMS_FILE}"), json.into_bytes(), 0o644));
    }
    let fmu = pack(&files)?;

    let path = match (out, &flavour.folder) {
        (Some(path), _) => path,
        (None, None) => target.join("fmu").join(format!("{id}.fmu")),
        (None, Some(folder)) => target.join("fmu").join(folder).join(format!("{id}.fmu")),
    };
    let out_dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new(".")).to_path_buf();
    fs::create_dir_all(&out_dir).map_err(|e| format!("creating {}: {e}", out_dir.display()))?;
    // Write beside, then rename, so a reader never sees half an FMU.
    let mut partial = path.clone().into_os_string();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    fs::write(&partial, fmu).map_err(|e| format!("writing {}: {e}", partial.display()))?;
    fs::rename(&partial, &path).map_err(|e| format!("renaming to {}: {e}", path.display()))?;
    let path = fs::canonicalize(&path).unwrap_or(path);
    eprintln!("fmu-build: GUID {}", flavour.guid);
    println!("{}", path.display());
    Ok(())
}

/// Zip (deflate) with fixed timestamps, so equal inputs give equal bytes.
fn pack(files: &[(String, Vec<u8>, u32)]) -> Result<Vec<u8>> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, data, mode) in files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options).map_err(|e| format!("zip entry {name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("zip entry {name}: {e}"))?;
    }
    let cursor = zip.finish().map_err(|e| format!("finishing the zip: {e}"))?;
    Ok(cursor.into_inner())
}

/// `documentation/index.html`: what the FMU is and where its documentation lives.
fn documentation_html(model: &Model, guid: &str, tire: Option<&str>) -> Result<String> {
    let err = |e: std::io::Error| format!("writing documentation/index.html: {e}");
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::DocType(BytesText::from_escaped("html"))).map_err(err)?;
    let title = format!("{} FMU", model.info.model_name);
    let guid = format!("GUID {guid}, version {}.", model.info.version);
    let tire = tire.map(|name| {
        format!(
            "Parameter start values: the tire \"{name}\", from resources/{PARAMS_FILE} (a parameter file, see \
             docs/parameter-files.md of the source repository)."
        )
    });
    let paragraphs = model.documentation.iter().copied().chain(tire.as_deref()).chain([guid.as_str()]);
    w.create_element("html")
        .with_attribute(("lang", "en"))
        .write_inner_content(|w| {
            w.create_element("head").write_inner_content(|w| {
                w.create_element("meta").with_attribute(("charset", "utf-8")).write_empty()?;
                w.create_element("title").write_text_content(BytesText::new(&title))?;
                Ok(())
            })?;
            w.create_element("body").write_inner_content(|w| {
                w.create_element("h1").write_text_content(BytesText::new(&title))?;
                for p in paragraphs {
                    w.create_element("p").write_text_content(BytesText::new(p))?;
                }
                Ok(())
            })?;
            Ok(())
        })
        .map_err(err)?;
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).map_err(|e| format!("documentation/index.html is not UTF-8: {e}"))
}
