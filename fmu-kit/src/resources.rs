//! The local directory of an fmi2Instantiate resourceLocation.

use std::path::{Path, PathBuf};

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
}
