//! Recording and the atomic CSV write.

use vtol::Recording;
use vtol::recording::write_atomic;

fn sample() -> Recording {
    let mut r = Recording::new(vec!["a.x".into(), "a.y[1]".into(), "b.z".into()]);
    r.reserve(3);
    r.push(0.0, &[1.0, -2.5, 0.1]);
    r.push(0.001, &[1e-300, 6.02214076e23, f64::NAN]);
    r.push(0.002, &[-0.0, 123456.789, 1.0 / 3.0]);
    r
}

#[test]
fn columns_by_name() {
    let r = sample();
    assert_eq!(r.len(), 3);
    assert_eq!(r.names(), ["a.x", "a.y[1]", "b.z"]);
    assert_eq!(r.column("time").unwrap(), [0.0, 0.001, 0.002]);
    assert_eq!(
        r.column("a.y[1]").unwrap(),
        [-2.5, 6.02214076e23, 123456.789]
    );
    assert_eq!(r.column_index("b.z"), Some(2));
    assert!(r.column("nope").is_none());
    assert_eq!(r.row(1)[1], 6.02214076e23);
    assert_eq!(r.last("a.x"), Some(-0.0));
}

#[test]
fn csv_header_and_exact_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("results.csv");
    let r = sample();
    r.write_csv(&path).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("time,a.x,a.y[1],b.z\n"), "{text}");
    assert_eq!(text.lines().count(), 4);
    let back = Recording::read_csv(&path).unwrap();
    assert_eq!(back.names(), r.names());
    assert_eq!(back.time(), r.time());
    for row in 0..r.len() {
        for (a, b) in r.row(row).iter().zip(back.row(row)) {
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "{a} != {b}"
            );
        }
    }
}

#[test]
fn csv_write_replaces_atomically_and_leaves_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("results.csv");
    std::fs::write(&path, "old contents\n").unwrap();
    sample().write_csv(&path).unwrap();
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("time,"));
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "a temporary file was left behind");
}

#[test]
fn failed_write_keeps_the_previous_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("results.csv");
    std::fs::write(&path, "previous\n").unwrap();
    let r = write_atomic(&path, |w| {
        use std::io::Write;
        w.write_all(b"time,half")?;
        Err(std::io::Error::other("disk full"))
    });
    assert!(r.is_err());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "previous\n");
    let entries: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(
        entries.len(),
        1,
        "the temporary file must be removed on failure"
    );
}

#[test]
fn write_into_missing_directory_is_an_error_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no/such/dir/results.csv");
    let e = sample().write_csv(&path).unwrap_err().to_string();
    assert!(e.contains("no/such/dir"), "{e}");
}

#[test]
fn empty_recording_writes_a_header() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.csv");
    Recording::new(vec!["c.v".into()]).write_csv(&path).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "time,c.v\n");
}

/// The process umask, from `/proc/self/status` (Linux); `None` elsewhere.
#[cfg(unix)]
fn umask() -> Option<u32> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find_map(|l| l.strip_prefix("Umask:"))?;
    u32::from_str_radix(line.trim(), 8).ok()
}

#[cfg(unix)]
#[test]
fn written_files_get_the_ordinary_mode_not_the_temporary_files() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    let csv = dir.path().join("results.csv");
    sample().write_csv(&csv).unwrap();
    let json = dir.path().join("summary.json");
    write_atomic(&json, |w| std::io::Write::write_all(w, b"{}\n")).unwrap();
    // What any tool's new file gets: 0666 less the umask.
    let plain = dir.path().join("plain.txt");
    std::fs::File::create(&plain).unwrap();
    assert_eq!(mode(&csv), mode(&plain), "{:o}", mode(&csv));
    assert_eq!(mode(&json), mode(&plain), "{:o}", mode(&json));
    if let Some(u) = umask() {
        assert_eq!(mode(&csv), 0o666 & !u, "umask {u:o}");
    }
    // Replacing a file written 0600 gives the new file the ordinary mode too.
    std::fs::set_permissions(&csv, std::fs::Permissions::from_mode(0o600)).unwrap();
    sample().write_csv(&csv).unwrap();
    assert_eq!(mode(&csv), mode(&plain));
}
