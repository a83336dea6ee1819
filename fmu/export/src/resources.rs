//! Resource locations (`fmuResourceLocation`) and file parameters.

use crate::{Error, clip};
use std::path::{Component, Path, PathBuf};

/// Parse the `fmuResourceLocation` URI of `fmi2Instantiate` into a folder path.
///
/// FMI 2.0 §2.1.5 requires a URI (RFC 3986); importers write `file:///C:/a%20b/resources`,
/// `file:/tmp/x/resources` or `file://localhost/...`. Percent-escapes are decoded.
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, String> {
    let url = url::Url::parse(uri)
        .map_err(|e| format!("resource location '{}' is not a URI: {e}", clip(uri)))?;
    if url.scheme() != "file" {
        return Err(format!(
            "resource location '{}' has scheme '{}', only file: is supported",
            clip(uri),
            clip(url.scheme())
        ));
    }
    url.to_file_path()
        .map_err(|_| format!("resource location '{}' is not a local file path", clip(uri)))
}

/// Resolve a file named by a String parameter (ARCHITECTURE.md §4.5).
///
/// A bare (relative) name is looked up in `resources/` and must stay inside it, both with
/// `..` folded by name and after symlinks; an absolute path or a `file:` URI is the user's explicit
/// choice and is used as given. The file must exist. Messages clip the value ([`clip`]).
pub fn resolve_file(
    resources: Option<&Path>,
    parameter: &str,
    value: &str,
) -> Result<PathBuf, Error> {
    if value.is_empty() {
        return Err(Error::new(format!(
            "parameter '{parameter}' is empty: it must name a file"
        )));
    }
    let path = if value.starts_with("file:") {
        parse_resource_location(value)
            .map_err(|e| Error::new(format!("parameter '{parameter}': {e}")))?
    } else if Path::new(value).is_absolute() {
        PathBuf::from(value)
    } else {
        let Some(dir) = resources else {
            return Err(Error::new(format!(
                "parameter '{parameter}' = '{}' is a bare file name, but the FMU was \
                 instantiated without a resource location",
                clip(value)
            )));
        };
        return inside_resources(dir, parameter, value);
    };
    if !path.is_file() {
        return Err(missing(parameter, &path));
    }
    Ok(path)
}

/// A bare name inside `dir`: refused if it leaves `dir` once `..` is folded, missing if it is
/// not a file, and refused again if a symlink on the way leads out. Returns the resolved path.
fn inside_resources(dir: &Path, parameter: &str, value: &str) -> Result<PathBuf, Error> {
    let outside = || {
        Error::new(format!(
            "parameter '{parameter}' = '{}' resolves outside the FMU's resources folder (a \
             bare name must name a file in resources/; give an absolute path or a file:// URI \
             for a file elsewhere)",
            clip(value)
        ))
    };
    let path = dir.join(value);
    if !lexically_inside(dir, &path) {
        return Err(outside());
    }
    if !path.is_file() {
        return Err(missing(parameter, &path));
    }
    let (Ok(real_dir), Ok(real_path)) = (dir.canonicalize(), path.canonicalize()) else {
        return Err(missing(parameter, &path));
    };
    if !real_path.starts_with(&real_dir) {
        return Err(outside());
    }
    Ok(real_path)
}

/// Does `path` lie under `dir` once `.` and `..` are folded by name (before any file is
/// touched)? `../resources/x` from `resources/` does; `../modelDescription.xml` does not.
fn lexically_inside(dir: &Path, path: &Path) -> bool {
    let (dir, path) = (fold_dots(dir), fold_dots(path));
    path.len() > dir.len() && path.starts_with(&dir)
}

/// The components of `p` with `.` dropped and each `..` cancelling the name before it.
fn fold_dots(p: &Path) -> Vec<Component<'_>> {
    let mut out: Vec<Component<'_>> = Vec::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

/// Does the relative path `p` stay below its starting folder, `..` counted as written?
pub fn stays_inside(p: &Path) -> bool {
    let mut depth = 0usize;
    for c in p.components() {
        match c {
            Component::Normal(_) => depth += 1,
            Component::CurDir => {}
            Component::ParentDir => match depth.checked_sub(1) {
                Some(d) => depth = d,
                None => return false,
            },
            Component::RootDir | Component::Prefix(_) => return false,
        }
    }
    true
}

fn missing(parameter: &str, path: &Path) -> Error {
    Error::new(format!(
        "parameter '{parameter}': file '{}' does not exist",
        clip(&path.display().to_string())
    ))
}
