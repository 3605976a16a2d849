//! Builds the workspace's FMUs and writes their committed generated files.
//!
//! - `cargo run --release -p fmu-build`: build the tire's cdylib for linux64 (glibc 2.17, with
//!   cargo-zigbuild), pack `target/fmu/ref_tire.fmu`, print its path last. `-- --model <NAME>`
//!   packs another model of [`MODELS`] instead (`target/fmu/<modelIdentifier>.fmu`); `--model`
//!   given several times packs each, their binaries built by one cargo call (the same bytes as
//!   alone: `fmu-build/tests/fmu_binaries.rs`).
//! - `cargo run -p fmu-build -- --write-generated`: rewrite every model's
//!   `modelDescription/modelDescription.xml` and the variable table of its README (or only those of
//!   `--model`), and `docs/variables.md` (every model's table, from the READMEs), then exit.
//! - `cargo run --release -p fmu-build -- --params params/X.json`: a tire FMU whose parameter start
//!   values come from the parameter file, written to `target/fmu/X/ref_tire.fmu`. It carries the file
//!   as `resources/params.json`; its GUID is derived from it (`model_description::for_tire`), and the
//!   same binary accepts it at fmi2Instantiate (see `docs/parameter-files.md`).
//!
//! fmu-build links no model: each model's cdylib defines the fmi2 symbols, and two sets do not
//! link into one binary. A model's crate has a describe binary (`fmu_kit::describe`) that prints
//! the FMU's generated files as JSON; fmu-build builds it for the host and runs it, builds the
//! cdylib for the FMU's platform and packs both. Adding a model: its crate implements
//! `fmu_kit::FmuModel`, invokes `fmu_kit::export_fmi2!` in its cdylib, has its describe binary,
//! and gets one entry in [`MODELS`].
//!
//! The FMU's bytes depend on the sources only: the zip has fixed timestamps and permissions and
//! sorted entries, and the cdylib is built with this machine's paths remapped
//! (`--remap-path-prefix`).

use std::collections::BTreeMap;
use std::ffi::{OsStr, OsString};
use std::fs;
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use clap::Parser;
use clap::builder::PossibleValuesParser;
use fmu_kit::describe::Description;
use fmu_kit::description::{readme_variable_table, readme_with_variable_table};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// A model fmu-build packs: what differs from one FMU to another.
struct Model {
    /// The `--model` value.
    name: &'static str,
    /// The cargo package of its cdylib and describe binary.
    package: &'static str,
    /// The cargo library name of that package: the cdylib is `lib<library>.so`, packed as
    /// `binaries/linux64/<modelIdentifier>.so`.
    library: &'static str,
    /// Its describe binary (`fmu_kit::describe`).
    describe: &'static str,
    /// The folder, from the workspace root (empty: the root), of its committed `modelDescription/`
    /// and `README.md`.
    folder: &'static str,
    /// The packed file's name (`<modelIdentifier>.fmu`) and what the FMU is, for docs/variables.md.
    fmu: &'static str,
    summary: &'static str,
}

/// The models, the tire first (the default).
const MODELS: &[Model] = &[
    Model {
        name: "ref-tire",
        package: "ref-tire",
        library: "ref_tire",
        describe: "ref-tire-describe",
        folder: "",
        fmu: "ref_tire.fmu",
        summary: "The REF tire under a point load: contact forces in, the hub wrench and the ring's displacement out",
    },
    // The quarter car. Its FMI adapter is the crate quarter-car-fmu (the physics crate quarter-car
    // exports no fmi2 symbols, so that the root crate's tests can link it next to ref_tire).
    Model {
        name: "quarter-car",
        package: "quarter-car-fmu",
        library: "quarter_car_fmu",
        describe: "quarter-car-describe",
        folder: "quarter-car-fmu",
        fmu: "quarter_car.fmu",
        summary: "The quarter car: body and hub on the suspension, over a road profile or on a road-mode tire",
    },
    // The road-mode tire: the ring on a road file, wheel-centre motion in (road-tire-fmu).
    Model {
        name: "ref-tire-road",
        package: "road-tire-fmu",
        library: "ref_tire_road",
        describe: "ref-tire-road-describe",
        folder: "road-tire-fmu",
        fmu: "ref_tire_road.fmu",
        summary: "The REF tire on a road: the wheel-centre motion and a road file in, the hub wrench out",
    },
    // The pitch-plane half car, for two road-mode tires (half-car-fmu).
    Model {
        name: "half-car",
        package: "half-car-fmu",
        library: "half_car_fmu",
        describe: "half-car-describe",
        folder: "half-car-fmu",
        fmu: "half_car.fmu",
        summary: "The pitch-plane half car, for two road-mode tires",
    },
];

/// The FMI 2.0 platform folder of the packed binary.
const PLATFORM: &str = "linux64";
/// The cargo target of the packed binary.
const TARGET: &str = "x86_64-unknown-linux-gnu";
/// [`TARGET`] for cargo-zigbuild: linked against the symbol versions of glibc 2.17, so that the
/// FMU loads on every x86-64 Linux from glibc 2.17 on.
const ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// What installs cargo-zigbuild and zig (the versions pinned in requirements.txt).
const INSTALL_ZIGBUILD: &str = "run `bash scripts/setup.sh` (it installs the ziglang and cargo-zigbuild of \
                                requirements.txt into .venv), or `pip install ziglang cargo-zigbuild` and put \
                                cargo-zigbuild on the PATH or into $CARGO_ZIGBUILD";
/// The time of every zip entry: 1980-01-01 00:00:00, the earliest the format has.
const ZIP_TIME: DateTime = DateTime::DEFAULT;

fn model_names() -> impl Iterator<Item = &'static str> {
    MODELS.iter().map(|m| m.name)
}

/// Build an FMU of this workspace (FMI 2.0 co-simulation).
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    /// The model to pack [default: ref-tire]; with --write-generated, the only one to write. May be
    /// given several times.
    #[arg(long, value_name = "NAME", value_parser = PossibleValuesParser::new(model_names()))]
    model: Vec<String>,
    /// Rewrite modelDescription/modelDescription.xml and the README's variable table, then exit.
    #[arg(long)]
    write_generated: bool,
    /// Pack the existing release library and describe binary instead of building them first.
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
    let chosen: Vec<&Model> = MODELS.iter().filter(|m| cli.model.iter().any(|name| name == m.name)).collect();
    let result = if cli.write_generated {
        let models = if chosen.is_empty() { MODELS.iter().collect() } else { chosen };
        models
            .into_iter()
            .try_for_each(|m| write_generated(m, !cli.no_build))
            .and_then(|()| write_if_changed(&workspace_root().join(VARIABLES_DOC), &variables_doc(&workspace_root())?))
    } else {
        let models = if chosen.is_empty() { vec![&MODELS[0]] } else { chosen };
        build_fmus(&models, !cli.no_build, cli.params.as_deref(), cli.out)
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

fn write_generated(model: &Model, build: bool) -> Result<()> {
    let root = workspace_root();
    let target = target_dir(&root)?;
    if build {
        build_describe(&root, &[model])?;
    }
    let committed = describe(&target, model, None)?.committed;
    let md = committed_model_description(&root, model);
    fs::create_dir_all(md.parent().unwrap_or(&root)).map_err(|e| format!("creating {}: {e}", md.display()))?;
    write_if_changed(&md, &committed.model_description)?;

    let readme = root.join(model.folder).join("README.md");
    let old = match fs::read_to_string(&readme) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        other => other.map_err(|e| format!("reading {}: {e}", readme.display()))?,
    };
    write_if_changed(&readme, &readme_with_variable_table(&old, &committed.readme_table, &committed.table_source))?;
    Ok(())
}

/// Every model's variable table in one file, linked from the README.
const VARIABLES_DOC: &str = "docs/variables.md";

/// docs/variables.md: the variable table of every model's README (each generated from its table,
/// and checked against it by the model's generated-files test), in the order of [`MODELS`].
fn variables_doc(root: &Path) -> Result<String> {
    let mut doc = String::from(
        "# The FMUs' variables\n\n\
         Every variable of every FMU: name, causality, type, unit, start value and description. \
         Generated by `cargo run -p fmu-build -- --write-generated` from the variable tables in the \
         FMUs' READMEs (each generated from the FMU's one variable table, as its modelDescription.xml \
         is); do not edit by hand. `fmpy info` lists the inputs and outputs only.\n\n",
    );
    for m in MODELS {
        let anchor = m.fmu.replace('.', "");
        doc.push_str(&format!("- [`{}`](#{anchor}): {}\n", m.fmu, m.summary));
    }
    for m in MODELS {
        let readme = if m.folder.is_empty() { "README.md".to_owned() } else { format!("{}/README.md", m.folder) };
        let text = fs::read_to_string(root.join(&readme))
            .map_err(|e| format!("reading {}: {e}", root.join(&readme).display()))?;
        let table = readme_variable_table(&text).ok_or_else(|| format!("{readme} has no generated variable table"))?;
        doc.push_str(&format!(
            "\n## {}\n\n{}. Built by `cargo run --release -p fmu-build -- --model {}`; ",
            m.fmu, m.summary, m.name
        ));
        doc.push_str(&format!("the table is also in [{readme}](../{readme}).\n\n{table}"));
    }
    Ok(doc)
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

/// `cargo build --release -p <package> --bin <describe>` of each model, in one call, for the host.
fn build_describe(root: &Path, models: &[&Model]) -> Result<()> {
    let mut args = vec!["build", "--release"];
    for model in models {
        args.extend(["-p", model.package, "--bin", model.describe]);
    }
    let shown = args.join(" ");
    eprintln!("fmu-build: cargo {shown}");
    let status = Command::new(cargo())
        .args(&args)
        .arg("--manifest-path")
        .arg(root.join("Cargo.toml"))
        .status()
        .map_err(|e| format!("running `{} build`: {e}", cargo()))?;
    if !status.success() {
        return Err(format!("`cargo {shown}` failed ({status}); see the errors above"));
    }
    Ok(())
}

/// Runs the model's describe binary (`--params FILE` with a parameter file). Its notes go to
/// stderr; its error message becomes fmu-build's.
fn describe(target: &Path, model: &Model, params: Option<&Path>) -> Result<Description> {
    let exe = target.join("release").join(format!("{}{}", model.describe, std::env::consts::EXE_SUFFIX));
    if !exe.is_file() {
        let (package, bin) = (model.package, model.describe);
        return Err(format!(
            "{} is missing; build it with `cargo build --release -p {package} --bin {bin}` (or run without --no-build)",
            exe.display()
        ));
    }
    let mut command = Command::new(&exe);
    if let Some(path) = params {
        command.arg("--params").arg(path);
    }
    let out = command.output().map_err(|e| format!("running {}: {e}", exe.display()))?;
    let notes = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        let message = notes.trim();
        return Err(if message.is_empty() {
            format!("{} failed ({})", exe.display(), out.status)
        } else {
            message.into()
        });
    }
    eprint!("{notes}");
    serde_json::from_slice(&out.stdout).map_err(|e| format!("reading the output of {}: {e}", exe.display()))
}

/// cargo-zigbuild: `$CARGO_ZIGBUILD`, else the workspace venv's (`.venv/bin`), else the PATH's. The
/// second value is the PATH for it, with the venv first (there cargo-zigbuild finds
/// `python3 -m ziglang`).
fn cargo_zigbuild(root: &Path) -> Result<(PathBuf, OsString)> {
    let venv_bin = root.join(".venv").join("bin");
    let path = std::env::var_os("PATH").unwrap_or_default();
    let search: Vec<PathBuf> = std::iter::once(venv_bin).chain(std::env::split_paths(&path)).collect();
    let search_path =
        std::env::join_paths(&search).map_err(|e| format!("building the PATH for cargo-zigbuild: {e}"))?;
    if let Some(exe) = std::env::var_os("CARGO_ZIGBUILD").filter(|s| !s.is_empty()) {
        let exe = PathBuf::from(exe);
        if !exe.is_file() {
            return Err(format!("CARGO_ZIGBUILD={} is not a file; {INSTALL_ZIGBUILD}", exe.display()));
        }
        return Ok((exe, search_path));
    }
    let name = format!("cargo-zigbuild{}", std::env::consts::EXE_SUFFIX);
    match search.iter().map(|dir| dir.join(&name)).find(|exe| exe.is_file()) {
        Some(exe) => Ok((exe, search_path)),
        None => Err(format!("cargo-zigbuild is not installed (looked in .venv/bin and the PATH); {INSTALL_ZIGBUILD}")),
    }
}

/// `--remap-path-prefix` of this machine's paths: the workspace, cargo's home (the registry's
/// sources) and the target directory (build scripts' output), so that none gets into the binary.
/// The last matching prefix wins, so the more specific ones come later.
fn remap_flags(root: &Path, target: &Path) -> Vec<OsString> {
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|home| Path::new(&home).join(".cargo")));
    let mut pairs = vec![(root.to_path_buf(), "/ref-tire")];
    pairs.extend(cargo_home.map(|home| (home, "/cargo")));
    pairs.push((target.to_path_buf(), "/ref-tire/target"));
    let mut flags = Vec::new();
    for (from, to) in pairs {
        // Both spellings, in case a symbolic link is in the way.
        let canonical = fs::canonicalize(&from).ok().filter(|c| c != &from);
        for from in std::iter::once(from).chain(canonical) {
            let mut flag = OsString::from("--remap-path-prefix=");
            flag.push(&from);
            flag.push("=");
            flag.push(to);
            flags.push(flag);
        }
    }
    flags
}

/// The workspace's code-generation flags (`.cargo/config.toml`, `[build] rustflags`), which cargo
/// does not apply where CARGO_ENCODED_RUSTFLAGS is set, as it is for the FMU binaries' builds.
const CODEGEN_FLAGS: [&str; 2] = ["-C", "llvm-args=-align-loops=64"];

/// The rustflags of the environment, `encoded` (CARGO_ENCODED_RUSTFLAGS), else `plain` (RUSTFLAGS),
/// with `extra` after them, as CARGO_ENCODED_RUSTFLAGS.
fn encoded_rustflags(encoded: Option<OsString>, plain: Option<OsString>, extra: &[OsString]) -> Result<OsString> {
    let utf8 = |name: &str, value: OsString| value.into_string().map_err(|_| format!("{name} is not UTF-8"));
    let mut flags: Vec<OsString> = match (encoded.filter(|e| !e.is_empty()), plain) {
        (Some(encoded), _) => utf8("CARGO_ENCODED_RUSTFLAGS", encoded)?.split('\u{1f}').map(OsString::from).collect(),
        (None, Some(plain)) => utf8("RUSTFLAGS", plain)?.split_whitespace().map(OsString::from).collect(),
        (None, None) => Vec::new(),
    };
    flags.extend(extra.iter().cloned());
    let mut encoded = OsString::new();
    for (i, flag) in flags.iter().enumerate() {
        if i > 0 {
            encoded.push("\u{1f}");
        }
        encoded.push(flag);
    }
    Ok(encoded)
}

/// `cargo-zigbuild zigbuild --release -p <package>... --lib --target x86_64-unknown-linux-gnu.2.17`
/// of each model, in one call, with the paths remapped.
fn build_libraries(root: &Path, target: &Path, models: &[&Model]) -> Result<()> {
    let (zigbuild, path) = cargo_zigbuild(root)?;
    let env = |name| std::env::var_os(name);
    let extra: Vec<OsString> = CODEGEN_FLAGS.iter().map(OsString::from).chain(remap_flags(root, target)).collect();
    let rustflags = encoded_rustflags(env("CARGO_ENCODED_RUSTFLAGS"), env("RUSTFLAGS"), &extra)?;
    let packages: Vec<&str> = models.iter().flat_map(|m| ["-p", m.package]).collect();
    let package = packages.join(" ");
    eprintln!("fmu-build: cargo-zigbuild zigbuild --release {package} --lib --target {ZIG_TARGET}");
    let mut command = Command::new(&zigbuild);
    command
        .args(["zigbuild", "--release"])
        .args(&packages)
        .args(["--lib", "--target", ZIG_TARGET, "--manifest-path"])
        .arg(root.join("Cargo.toml"))
        .env("PATH", path)
        .env("CARGO_ENCODED_RUSTFLAGS", rustflags)
        .env_remove("RUSTFLAGS");
    // fmi-sys's bindgen gets zig's header options from cargo-zigbuild, which libclang then fails
    // to read ("'stddef.h' file not found"); the system's headers give the same FMI 2.0 types.
    let bindgen_args = format!("BINDGEN_EXTRA_CLANG_ARGS_{TARGET}");
    if let (None, Some(includes)) = (std::env::var_os(&bindgen_args), system_header_args()) {
        command.env(&bindgen_args, includes);
    }
    let status = command.status().map_err(|e| format!("running {}: {e}; {INSTALL_ZIGBUILD}", zigbuild.display()))?;
    if !status.success() {
        return Err(format!(
            "`cargo-zigbuild zigbuild --release {package} --lib --target {ZIG_TARGET}` failed ({status}); see the \
             errors above (without zig: {INSTALL_ZIGBUILD})"
        ));
    }
    Ok(())
}

/// `-isystem` options for libclang's own headers (the newest /usr/lib/llvm-*/lib/clang/*/include)
/// and the system's C headers; `None` where no libclang is installed that way.
fn system_header_args() -> Option<String> {
    let newest = |dir: PathBuf, prefix: &str| -> Option<PathBuf> {
        let mut found: Vec<PathBuf> = fs::read_dir(&dir)
            .ok()?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.file_name().and_then(OsStr::to_str).is_some_and(|n| n.starts_with(prefix)))
            .collect();
        found.sort();
        found.pop()
    };
    let llvm = newest(PathBuf::from("/usr/lib"), "llvm-")?;
    let resource = newest(llvm.join("lib/clang"), "")?.join("include");
    resource.join("stddef.h").is_file().then(|| {
        format!("-isystem {} -isystem /usr/include/x86_64-linux-gnu -isystem /usr/include", resource.display())
    })
}

/// The sub-folder of target/fmu of an FMU built from the parameter file `path`: its stem, with
/// anything but `[A-Za-z0-9._-]` replaced by `_`.
fn params_folder(path: &Path) -> String {
    let stem = path.file_stem().map_or_else(|| "params".into(), OsStr::to_string_lossy);
    stem.chars().map(|c| if c.is_ascii_alphanumeric() || "._-".contains(c) { c } else { '_' }).collect()
}

/// Builds the models' describe binaries and libraries (unless `build` is false), then packs each.
fn build_fmus(models: &[&Model], build: bool, params: Option<&Path>, out: Option<PathBuf>) -> Result<()> {
    if models.len() > 1 && (params.is_some() || out.is_some()) {
        return Err("--params and --out take one model".into());
    }
    let root = workspace_root();
    let target = target_dir(&root)?;
    if build {
        build_describe(&root, models)?;
    }
    // Described before the long build, so that a bad parameter file is refused at once.
    let descriptions = models.iter().map(|model| describe(&target, model, params)).collect::<Result<Vec<_>>>()?;
    if build {
        build_libraries(&root, &target, models)?;
    }
    models
        .iter()
        .zip(descriptions)
        .try_for_each(|(model, description)| pack_fmu(&root, &target, model, description, params, out.clone()))
}

/// Packs the model's FMU from its description and its built library.
fn pack_fmu(
    root: &Path,
    target: &Path,
    model: &Model,
    description: Description,
    params: Option<&Path>,
    out: Option<PathBuf>,
) -> Result<()> {
    let id = &description.model_identifier;
    let library = target.join(TARGET).join("release").join(format!("lib{}.so", model.library));
    let binary = fs::read(&library).map_err(|e| {
        let package = model.package;
        format!("reading {} ({e}); build it with fmu-build without --no-build, or `cargo zigbuild --release -p {package} --lib --target {ZIG_TARGET}`", library.display())
    })?;

    let committed = committed_model_description(root, model);
    if fs::read_to_string(&committed).ok().as_deref() != Some(description.committed.model_description.as_str()) {
        eprintln!(
            "fmu-build: warning: {} is stale; run `cargo run -p fmu-build -- --write-generated`",
            committed.display()
        );
    }

    let mut files: BTreeMap<String, (Vec<u8>, u32)> =
        description.files.into_iter().map(|(name, text)| (name, (text.into_bytes(), 0o644))).collect();
    files.insert(format!("binaries/{PLATFORM}/{id}.so"), (binary, 0o755));
    let fmu = pack(&files)?;

    let path = match (out, params) {
        (Some(path), _) => path,
        (None, None) => target.join("fmu").join(format!("{id}.fmu")),
        (None, Some(params)) => target.join("fmu").join(params_folder(params)).join(format!("{id}.fmu")),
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
    eprintln!("fmu-build: GUID {}", description.guid);
    println!("{}", path.display());
    Ok(())
}

/// Zip (deflate) of `files` (path in the zip: content and Unix permissions), in the map's (sorted)
/// order, every entry at [`ZIP_TIME`]: equal inputs give equal bytes.
fn pack(files: &BTreeMap<String, (Vec<u8>, u32)>) -> Result<Vec<u8>> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, (data, mode)) in files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(ZIP_TIME)
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options).map_err(|e| format!("zip entry {name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("zip entry {name}: {e}"))?;
    }
    let cursor = zip.finish().map_err(|e| format!("finishing the zip: {e}"))?;
    Ok(cursor.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn committed_variables_doc_is_up_to_date() {
        let root = workspace_root();
        let committed = fs::read_to_string(root.join(VARIABLES_DOC)).unwrap_or_default();
        let generated = variables_doc(&root).unwrap();
        if let Some((line, c, g)) = fmu_kit::description::first_difference(&committed, &generated) {
            panic!(
                "{VARIABLES_DOC} is stale; regenerate with `cargo run -p fmu-build -- --write-generated`\n\
                 first difference at line {line}:\n  committed: {c}\n  generated: {g}"
            );
        }
        // Every model's table, each variable a row.
        for m in MODELS {
            assert!(committed.contains(&format!("\n## {}\n", m.fmu)), "{}", m.fmu);
        }
        assert!(committed.contains("| `omega_critical` | calculatedParameter |"));
    }

    #[test]
    fn zip_has_sorted_entries_fixed_times_and_modes() {
        let files: BTreeMap<String, (Vec<u8>, u32)> = [
            ("modelDescription.xml", b"<x/>".to_vec(), 0o644),
            ("binaries/linux64/m.so", vec![0; 100], 0o755),
            ("documentation/index.html", b"<p/>".to_vec(), 0o644),
        ]
        .into_iter()
        .map(|(n, d, m)| (n.to_owned(), (d, m)))
        .collect();
        let bytes = pack(&files).unwrap();
        assert_eq!(pack(&files).unwrap(), bytes);
        let mut zip = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
        let mut names = Vec::new();
        for i in 0..zip.len() {
            let entry = zip.by_index(i).unwrap();
            let name = entry.name().unwrap().into_owned();
            let (_, mode) = files[&name];
            assert_eq!(entry.unix_mode().map(|m| m & 0o777), Some(mode), "{name}");
            let t = entry.last_modified().unwrap();
            assert_eq!((t.year(), t.month(), t.day(), t.hour(), t.minute(), t.second()), (1980, 1, 1, 0, 0, 0));
            names.push(name);
        }
        assert_eq!(names, ["binaries/linux64/m.so", "documentation/index.html", "modelDescription.xml"]);
    }

    #[test]
    fn params_folder_is_the_sanitized_stem() {
        assert_eq!(params_folder(Path::new("params/195-70R14-identified.json")), "195-70R14-identified");
        assert_eq!(params_folder(Path::new("my tire (2).json")), "my_tire__2_");
    }

    #[test]
    fn the_fmu_binaries_get_the_workspace_s_codegen_flags() {
        // The flags of .cargo/config.toml, which the FMU builds' CARGO_ENCODED_RUSTFLAGS replace.
        let config = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.cargo/config.toml")).unwrap();
        let listed = format!("rustflags = [{}]", CODEGEN_FLAGS.map(|f| format!("\"{f}\"")).join(", "));
        assert!(config.lines().any(|line| line == listed), "{listed} is not in .cargo/config.toml:\n{config}");
    }

    #[test]
    fn remaps_follow_the_environment_s_rustflags() {
        let root = Path::new("/some/where");
        let remaps = remap_flags(root, &root.join("target"));
        assert!(remaps.first().is_some_and(|f| f == "--remap-path-prefix=/some/where=/ref-tire"), "{remaps:?}");
        assert!(remaps.last().is_some_and(|f| f == "--remap-path-prefix=/some/where/target=/ref-tire/target"));
        let extra = [OsString::from("--remap-path-prefix=/a b=/c")];
        let os = |s: &str| Some(OsString::from(s));
        let encoded = |e, p| encoded_rustflags(e, p, &extra).unwrap().into_string().unwrap();
        assert_eq!(encoded(None, None), "--remap-path-prefix=/a b=/c");
        assert_eq!(encoded(None, os(" -C  opt-level=2 ")), "-C\u{1f}opt-level=2\u{1f}--remap-path-prefix=/a b=/c");
        assert_eq!(encoded(os("-Cx=y z"), os("-Cignored")), "-Cx=y z\u{1f}--remap-path-prefix=/a b=/c");
        assert_eq!(encoded(os(""), os("-Cw")), "-Cw\u{1f}--remap-path-prefix=/a b=/c");
    }
}
