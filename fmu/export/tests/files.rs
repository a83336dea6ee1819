//! File parameters: a bare name resolves inside the FMU's `resources/` only (after `..` and
//! symlinks), an absolute path or a `file://` URI is used as given, and every value echoed in a
//! message is clipped by `fmu_export::clip`.

use fmu_export::resources::{resolve_file, stays_inside};
use fmu_export::{CLIP_CHARS, clip};
use std::path::Path;

#[test]
fn clip_keeps_short_values_and_cuts_long_ones_at_200_characters() {
    assert_eq!(CLIP_CHARS, 200);
    assert_eq!(clip("honghu_aero.csv"), "honghu_aero.csv");
    let exact = "x".repeat(200);
    assert_eq!(
        clip(&exact),
        exact.as_str(),
        "200 characters are kept whole"
    );
    let long = "y".repeat(1_000_000);
    assert_eq!(
        clip(&long),
        format!("{}… (1000000 characters)", "y".repeat(200))
    );
    // Characters, not bytes: a multi-byte string is never cut inside a character.
    let wide = "é".repeat(300);
    let clipped = clip(&wide);
    assert_eq!(clipped, format!("{}… (300 characters)", "é".repeat(200)));
}

#[test]
fn a_bare_name_that_walks_out_of_resources_with_dot_dot_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let resources = dir.path().join("resources");
    std::fs::create_dir_all(resources.join("tables")).unwrap();
    std::fs::write(resources.join("tables/a.csv"), "x").unwrap();
    std::fs::write(dir.path().join("secret.txt"), "root:x:0:0").unwrap();

    let ok = resolve_file(Some(&resources), "table", "tables/../tables/a.csv").unwrap();
    assert_eq!(ok, resources.join("tables/a.csv").canonicalize().unwrap());
    // Out and back in by name is inside once `..` is folded.
    let back = resolve_file(Some(&resources), "table", "../resources/tables/a.csv").unwrap();
    assert_eq!(back, ok);
    for bad in [
        "../secret.txt",
        "tables/../../secret.txt",
        "../resources/../secret.txt",
    ] {
        let e = resolve_file(Some(&resources), "table", bad).unwrap_err().0;
        assert_eq!(
            e,
            format!(
                "parameter 'table' = '{bad}' resolves outside the FMU's resources folder (a bare \
                 name must name a file in resources/; give an absolute path or a file:// URI for \
                 a file elsewhere)"
            )
        );
        assert!(!e.contains("root:x"), "never the file's content");
    }
    // Refused by name, whether the file exists or not.
    let e = resolve_file(Some(&resources), "table", "../nothing/here.csv").unwrap_err();
    assert!(e.0.contains("resolves outside"), "{e}");
    assert!(stays_inside(Path::new("a/b/../c")));
    assert!(stays_inside(Path::new("./a")));
    assert!(!stays_inside(Path::new("a/../../b")));
    assert!(!stays_inside(Path::new("..")));
}

#[cfg(unix)]
#[test]
fn a_symlink_inside_resources_that_leads_out_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let resources = dir.path().join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    std::fs::write(dir.path().join("secret.txt"), "root:x:0:0").unwrap();
    std::fs::write(resources.join("real.csv"), "x").unwrap();
    std::os::unix::fs::symlink(dir.path().join("secret.txt"), resources.join("link.csv")).unwrap();
    std::os::unix::fs::symlink(dir.path(), resources.join("up")).unwrap();
    std::os::unix::fs::symlink(resources.join("real.csv"), resources.join("alias.csv")).unwrap();

    for bad in ["link.csv", "up/secret.txt"] {
        let e = resolve_file(Some(&resources), "table", bad).unwrap_err();
        assert!(
            e.0.contains("resolves outside the FMU's resources folder"),
            "{bad}: {e}"
        );
    }
    // A link that stays inside is followed.
    let p = resolve_file(Some(&resources), "table", "alias.csv").unwrap();
    assert_eq!(p, resources.join("real.csv").canonicalize().unwrap());
    // The resources folder itself may be reached through a symlink.
    let linked = dir.path().join("linked-resources");
    std::os::unix::fs::symlink(&resources, &linked).unwrap();
    assert!(resolve_file(Some(&linked), "table", "real.csv").is_ok());
}

#[test]
fn absolute_paths_and_file_uris_are_the_users_explicit_choice() {
    let dir = tempfile::tempdir().unwrap();
    let outside = dir.path().join("my table.csv");
    std::fs::write(&outside, "x").unwrap();
    let resources = dir.path().join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    let abs = outside.to_str().unwrap();
    assert_eq!(
        resolve_file(Some(&resources), "table", abs).unwrap(),
        outside
    );
    assert_eq!(resolve_file(None, "table", abs).unwrap(), outside);
    let uri = format!("file://{}", abs.replace(' ', "%20"));
    assert_eq!(
        resolve_file(Some(&resources), "table", &uri).unwrap(),
        outside
    );
}

#[test]
fn missing_files_and_huge_values_are_named_and_clipped() {
    let dir = tempfile::tempdir().unwrap();
    let e = resolve_file(Some(dir.path()), "trajectory_file", "none.json").unwrap_err();
    assert_eq!(
        e.0,
        format!(
            "parameter 'trajectory_file': file '{}' does not exist",
            dir.path().join("none.json").display()
        )
    );
    let e = resolve_file(Some(dir.path()), "trajectory_file", "").unwrap_err();
    assert!(e.0.contains("is empty"), "{e}");
    let e = resolve_file(None, "trajectory_file", "hover.json").unwrap_err();
    assert!(e.0.contains("without a resource location"), "{e}");

    // A 1 MB value costs a short line.
    let huge = "z".repeat(1 << 20);
    for (resources, value) in [
        (None, huge.clone()),
        (Some(dir.path()), huge.clone()),
        (Some(dir.path()), format!("/{huge}")),
        (Some(dir.path()), format!("file:///{huge}")),
        (Some(dir.path()), format!("file://host:x/{huge}")),
    ] {
        let e = resolve_file(resources, "trajectory_file", &value).unwrap_err();
        assert!(e.0.len() < 700, "{} bytes: {}", e.0.len(), &e.0[..300]);
        assert!(
            e.0.contains(" characters)"),
            "{}",
            &e.0[..e.0.len().min(400)]
        );
    }
}
