//! FMUs built from a parameter file (`fmu-build --params`): they carry the file as
//! `resources/params.json`, and their modelDescription.xml (start values, GUID) is derived from it
//! by [`model_description::for_tire`]. `fmi2Instantiate` asks [`defaults_for`] which parameters an
//! instance starts from, and so accepts the GUID of the default table or that of the FMU's file.
//! Nothing is cached: each instantiation reads the file again (no global mutable state).

use crate::model_description::{self, guid};
use crate::params_file::ParameterFile;
use crate::physics::TireParameters;
use std::path::{Path, PathBuf};

/// The file an FMU built from a parameter file carries, inside its resources folder.
pub const PARAMS_FILE: &str = "params.json";

/// What an instance starts from (and returns to on fmi2Reset).
#[derive(Clone, Debug, PartialEq)]
pub struct Defaults {
    pub parameters: TireParameters,
    /// The GUID the instance was created with; its serialized FMU states carry it.
    pub guid: String,
    /// The parameter file and the tire's name, for an FMU built from one.
    pub source: Option<(PathBuf, String)>,
}

/// The defaults for an instance created with `given` as fmuGUID: the default table's when `given`
/// is its GUID, else those of `<resourceLocation>/params.json` when the GUID derived from that file
/// is `given`. Anything else is refused with a message for the log.
pub fn defaults_for(given: Option<&str>, resource_location: Option<&str>) -> Result<Defaults, String> {
    let given = given.ok_or("fmuGUID is NULL")?;
    if given == guid() {
        return Ok(Defaults { parameters: TireParameters::default(), guid: given.to_owned(), source: None });
    }
    let mismatch = format!(
        "fmuGUID = {given} does not match this FMU's GUID {}: the modelDescription.xml belongs to another build",
        guid()
    );
    let Some(path) = resource_location.and_then(params_file_in) else { return Err(mismatch) };
    let file = ParameterFile::read(&path).map_err(|e| format!("the FMU's parameter file is unusable: {e}"))?;
    let (_, derived) = model_description::for_tire(&file.name, &file.parameters)
        .map_err(|e| format!("{}: cannot derive the model description: {e}", path.display()))?;
    if given != derived {
        return Err(format!(
            "{mismatch}, nor the GUID {derived} derived from {} (tire \"{}\"): the modelDescription.xml and \
             resources/{PARAMS_FILE} come from different builds",
            path.display(),
            file.name
        ));
    }
    Ok(Defaults { parameters: file.parameters, guid: derived, source: Some((path, file.name)) })
}

/// `<dir>/params.json` of a resource location, if that file exists. Some importers pass the FMU's
/// unpacked root instead of its resources folder, so `<dir>/resources/params.json` is tried too.
fn params_file_in(location: &str) -> Option<PathBuf> {
    let dir = resource_dir(location)?;
    [dir.join(PARAMS_FILE), dir.join("resources").join(PARAMS_FILE)].into_iter().find(|p| p.is_file())
}

/// The local directory of a resourceLocation: a `file:` URI (`file:///x`, `file:/x`, `file:////x`,
/// `file://localhost/x`, percent-encoded), or a plain path. Other URIs give `None`.
pub fn resource_dir(location: &str) -> Option<PathBuf> {
    let Some(rest) = location.strip_prefix("file:").or_else(|| location.strip_prefix("FILE:")) else {
        let has_scheme = location.split_once(':').is_some_and(|(scheme, _)| {
            scheme.len() > 1 && scheme.chars().all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c))
        });
        return (!has_scheme && !location.is_empty()).then(|| PathBuf::from(location));
    };
    let rest = match rest.strip_prefix("//") {
        // file://localhost/x and file:///x (empty authority); file:////x is a path with an extra slash.
        Some(after) if after.starts_with('/') => after,
        Some(after) => after.strip_prefix("localhost").filter(|p| p.starts_with('/'))?,
        None => rest,
    };
    let decoded = percent_decode(rest)?;
    // Collapse leading slashes (file:////x); keep a Windows drive path as C:/x.
    let trimmed = decoded.trim_start_matches('/');
    let bytes = trimmed.as_bytes();
    if cfg!(windows) && bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':' {
        return Some(PathBuf::from(trimmed));
    }
    Some(Path::new("/").join(trimmed))
}

/// `%20` → ` ` and so on; `None` for a malformed escape or a result that is not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations_map_to_paths() {
        let p = |s: &str| resource_dir(s).map(|p| p.to_string_lossy().into_owned());
        #[cfg(unix)]
        {
            assert_eq!(p("file:///tmp/x/resources").as_deref(), Some("/tmp/x/resources"));
            assert_eq!(p("file:/tmp/x/resources").as_deref(), Some("/tmp/x/resources"));
            assert_eq!(p("file:////tmp/x/resources").as_deref(), Some("/tmp/x/resources"));
            assert_eq!(p("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
            assert_eq!(p("file:///tmp/my%20fmu/resources").as_deref(), Some("/tmp/my fmu/resources"));
            assert_eq!(p("file:///tmp/%C3%A9").as_deref(), Some("/tmp/é"));
            assert_eq!(p("/tmp/x/resources").as_deref(), Some("/tmp/x/resources"));
        }
        assert_eq!(p("file://otherhost/x"), None);
        assert_eq!(p("file:///tmp/%zz"), None);
        assert_eq!(p("file:///tmp/%2"), None);
        assert_eq!(p("http://example.com/x"), None);
        assert_eq!(p(""), None);
    }

    #[test]
    fn the_default_guid_needs_no_file() {
        let d = defaults_for(Some(guid()), Some("file:///nonexistent")).unwrap();
        assert_eq!(d.parameters, TireParameters::default());
        assert!(d.source.is_none());
        assert!(defaults_for(None, None).unwrap_err().contains("NULL"));
        let e = defaults_for(Some("{x}"), Some("file:///nonexistent")).unwrap_err();
        assert!(e.contains("does not match this FMU's GUID"), "{e}");
    }
}
