//! The binaries fmu-build packs. `scripts/test.sh` builds target/fmu/ref_tire.fmu and
//! target/fmu/quarter_car.fmu before the tests.
//!
//! - Every shared library in every FMU of target/fmu needs no glibc symbol version newer than
//!   2.17 (fmu-build links them with cargo-zigbuild against glibc 2.17), so the FMUs load on every
//!   x86-64 Linux from glibc 2.17 on.
//! - fmu-build is reproducible: after a rebuild of the binary (its crate's source touched) it
//!   writes the same bytes, and neither the binary nor modelDescription.xml holds a path of this
//!   machine or a time. A model built alone gives the bytes of target/fmu, where scripts/test.sh
//!   builds every model in one call (`--model` several times). Cost: two release rebuilds of each
//!   FMU crate (for the host, its describe binary, and for the FMU), dependencies cached.

use std::collections::BTreeMap;
use std::fs::{self, File};
use std::io::{Cursor, Read};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, SystemTime};

use object::elf;
use object::read::elf::{FileHeader, Sym};

/// The newest glibc whose symbol versions a packed binary may need.
const NEWEST_GLIBC: [u32; 2] = [2, 17];

/// The workspace root (`fmu-build/..`).
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu-build sits in the workspace")
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root().join("target"), |dir| root().join(dir))
}

/// The entries of a zip: name and content.
fn unzip(bytes: &[u8]) -> BTreeMap<String, Vec<u8>> {
    let mut zip = zip::ZipArchive::new(Cursor::new(bytes)).expect("an FMU is a zip");
    (0..zip.len())
        .map(|i| {
            let mut entry = zip.by_index(i).expect("a zip entry");
            let mut data = Vec::new();
            entry.read_to_end(&mut data).expect("reading a zip entry");
            (entry.name().expect("a UTF-8 entry name").into_owned(), data)
        })
        .collect()
}

/// The glibc symbol versions (`GLIBC_2.14`, ...) an ELF64 shared library needs, each with the
/// symbols that need it (none for a version only listed in `.gnu.version_r`).
fn glibc_versions(so: &[u8]) -> Result<BTreeMap<String, Vec<String>>, object::Error> {
    let header = elf::FileHeader64::<object::Endianness>::parse(so)?;
    let endian = header.endian()?;
    let sections = header.sections(endian, so)?;
    let mut needed: BTreeMap<String, Vec<String>> = BTreeMap::new();
    if let Some((mut verneed, link)) = sections.gnu_verneed(endian, so)? {
        let strings = sections.strings(endian, so, link)?;
        while let Some((_, mut aux)) = verneed.next()? {
            while let Some(vernaux) = aux.next()? {
                needed.entry(String::from_utf8_lossy(vernaux.name(endian, strings)?).into_owned()).or_default();
            }
        }
    }
    let symbols = sections.symbols(endian, so, elf::SHT_DYNSYM)?;
    if let Some(versions) = sections.versions(endian, so)? {
        for (index, symbol) in symbols.enumerate() {
            let Some(version) = versions.version(versions.version_index(endian, index).index())? else { continue };
            let version = String::from_utf8_lossy(version.name());
            if version.starts_with("GLIBC_") && symbol.is_undefined(endian) {
                let name = String::from_utf8_lossy(symbol.name(endian, symbols.strings())?).into_owned();
                needed.entry(version.into_owned()).or_default().push(name);
            }
        }
    }
    needed.retain(|version, _| version.starts_with("GLIBC_"));
    Ok(needed)
}

/// Whether `GLIBC_<a.b[.c]>` is at most [`NEWEST_GLIBC`] (anything else, `GLIBC_PRIVATE`, is not).
fn within_newest_glibc(version: &str) -> bool {
    let numbers: Option<Vec<u32>> =
        version.strip_prefix("GLIBC_").and_then(|v| v.split('.').map(|n| n.parse().ok()).collect());
    numbers.is_some_and(|n| n.as_slice() <= NEWEST_GLIBC.as_slice())
}

/// target/fmu/*.fmu and target/fmu/*/*.fmu (the parameter-file FMUs).
fn packed_fmus() -> Vec<PathBuf> {
    let dir = target_dir().join("fmu");
    let mut fmus = Vec::new();
    for entry in fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).flatten() {
        let path = entry.path();
        if path.is_dir() {
            fmus.extend(fs::read_dir(&path).into_iter().flatten().flatten().map(|e| e.path()));
        } else {
            fmus.push(path);
        }
    }
    fmus.retain(|p| p.extension().is_some_and(|e| e == "fmu"));
    fmus.sort();
    fmus
}

#[test]
fn packed_binaries_need_at_most_glibc_2_17() {
    let fmus = packed_fmus();
    for required in ["ref_tire.fmu", "quarter_car.fmu"] {
        assert!(
            fmus.iter().any(|p| p.file_name().is_some_and(|n| n == required)),
            "target/fmu/{required} is missing: run `cargo run --release -p fmu-build` and `cargo run --release -p \
             fmu-build -- --model quarter-car` first"
        );
    }
    let mut offending = Vec::new();
    for fmu in &fmus {
        let entries = unzip(&fs::read(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display())));
        let binaries: Vec<_> = entries.iter().filter(|(name, _)| name.starts_with("binaries/")).collect();
        assert!(!binaries.is_empty(), "{}: no binary", fmu.display());
        for (name, so) in binaries {
            assert!(name.starts_with("binaries/linux64/") && name.ends_with(".so"), "{}: {name}", fmu.display());
            let versions =
                glibc_versions(so).unwrap_or_else(|e| panic!("{}: {name}: not an ELF64: {e}", fmu.display()));
            let newest = versions.keys().filter(|v| within_newest_glibc(v)).max_by_key(|v| version_numbers(v));
            println!("{}: {name}: newest glibc version needed {newest:?}", fmu.display());
            // Every binary needs some glibc version (libc); none found means the reading is wrong.
            assert!(!versions.is_empty(), "{}: {name}: no glibc symbol version found", fmu.display());
            for (version, symbols) in versions.iter().filter(|(v, _)| !within_newest_glibc(v)) {
                offending.push(format!("{}: {name}: {version}: {}", fmu.display(), symbols.join(", ")));
            }
        }
    }
    assert!(
        offending.is_empty(),
        "symbol versions newer than GLIBC_2.17 (rebuild with `cargo run --release -p fmu-build`, which links with \
         cargo-zigbuild against glibc 2.17):\n{}",
        offending.join("\n")
    );
}

fn version_numbers(version: &str) -> Vec<u32> {
    version.trim_start_matches("GLIBC_").split('.').filter_map(|n| n.parse().ok()).collect()
}

#[test]
fn glibc_versions_are_compared_by_number() {
    assert!(within_newest_glibc("GLIBC_2.2.5"));
    assert!(within_newest_glibc("GLIBC_2.14"));
    assert!(within_newest_glibc("GLIBC_2.17"));
    assert!(!within_newest_glibc("GLIBC_2.17.1"));
    assert!(!within_newest_glibc("GLIBC_2.35"));
    assert!(!within_newest_glibc("GLIBC_3.0"));
    assert!(!within_newest_glibc("GLIBC_PRIVATE"));
}

/// Sets a file's modification time to now, and back to what it was when dropped.
struct Touched {
    file: PathBuf,
    was: SystemTime,
}

impl Touched {
    fn new(file: PathBuf) -> Touched {
        let was = fs::metadata(&file).and_then(|m| m.modified()).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        set_modified(&file, SystemTime::now());
        Touched { file, was }
    }
}

impl Drop for Touched {
    /// The old time again: the test profile's artifacts of the crate stay fresh.
    fn drop(&mut self) {
        set_modified(&self.file, self.was);
    }
}

fn set_modified(file: &Path, time: SystemTime) {
    File::options()
        .append(true)
        .open(file)
        .and_then(|f| f.set_modified(time))
        .unwrap_or_else(|e| panic!("setting the time of {}: {e}", file.display()));
}

fn modified(file: &Path) -> SystemTime {
    fs::metadata(file).and_then(|m| m.modified()).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn fmu_build(model: &str, out: &Path) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let result = Command::new(cargo)
        .args(["run", "--release", "-q", "-p", "fmu-build", "--", "--model", model, "--out"])
        .arg(out)
        .current_dir(root())
        .output()
        .expect("running cargo");
    assert!(
        result.status.success(),
        "fmu-build --model {model} failed ({}):\n{}",
        result.status,
        String::from_utf8_lossy(&result.stderr)
    );
}

/// Whether `needle` occurs in `haystack`.
fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty() && haystack.windows(needle.len()).any(|w| w == needle)
}

#[test]
fn fmu_build_writes_the_same_bytes_after_a_rebuild() {
    let tmp = tempfile::tempdir().unwrap();
    let home = std::env::var_os("HOME").map(PathBuf::from);
    let cargo_home =
        std::env::var_os("CARGO_HOME").map(PathBuf::from).or_else(|| home.as_ref().map(|h| h.join(".cargo")));
    let machine_paths: Vec<PathBuf> = [Some(root().to_path_buf()), Some(target_dir()), cargo_home, home]
        .into_iter()
        .flatten()
        .filter(|p| p.components().count() > 1)
        .collect();
    for (model, crate_root, library, id) in [
        ("ref-tire", "src/lib.rs", "ref_tire", "ref_tire"),
        ("quarter-car", "quarter-car-fmu/src/lib.rs", "quarter_car_fmu", "quarter_car"),
    ] {
        let (first, second) = (tmp.path().join(format!("{model}-1.fmu")), tmp.path().join(format!("{model}-2.fmu")));
        fmu_build(model, &first);
        let together = target_dir().join("fmu").join(format!("{id}.fmu"));
        assert!(
            fs::read(&first).unwrap() == fs::read(&together).unwrap_or_else(|e| panic!("{}: {e}", together.display())),
            "{model}: built alone, the FMU differs from {} (built with the other models by scripts/test.sh; rebuild \
             it if the sources changed since)",
            together.display()
        );
        let library = target_dir().join("x86_64-unknown-linux-gnu/release").join(format!("lib{library}.so"));
        let built = modified(&library);
        {
            let _touched = Touched::new(root().join(crate_root));
            // Coarse file times: the rebuild must be seen as newer.
            std::thread::sleep(Duration::from_millis(20));
            fmu_build(model, &second);
        }
        assert!(modified(&library) > built, "{model}: fmu-build did not rebuild {}", library.display());

        let (a, b) = (fs::read(&first).unwrap(), fs::read(&second).unwrap());
        let (entries_a, entries_b) = (unzip(&a), unzip(&b));
        assert_eq!(entries_a.keys().collect::<Vec<_>>(), entries_b.keys().collect::<Vec<_>>(), "{model}");
        for (name, data) in &entries_a {
            assert!(entries_b[name] == *data, "{model}: {name} differs between two builds");
            for path in &machine_paths {
                let path = path.to_string_lossy();
                assert!(!contains(data, path.as_bytes()), "{model}: {name} contains the path {path}");
            }
        }
        let xml = String::from_utf8_lossy(&entries_a["modelDescription.xml"]);
        assert!(!xml.contains("generationDateAndTime"), "{model}: modelDescription.xml has a time");
        assert!(a == b, "{model}: the zips differ ({} and {} bytes) with equal entries", a.len(), b.len());
        println!("{model}: two builds, {} bytes each, equal", a.len());
    }
}
