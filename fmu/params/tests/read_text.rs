//! The file reader every unit's file parameter goes through: bounded in size, UTF-8, and
//! never quoting what it read.

use unit_params::{MAX_FILE_BYTES, read_text};

#[test]
fn text_files_are_read_whole() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("table.csv");
    std::fs::write(&path, "alpha_deg,beta_deg\n1,2\n").unwrap();
    assert_eq!(
        read_text("coefficient_table", &path).unwrap(),
        "alpha_deg,beta_deg\n1,2\n"
    );
}

#[test]
fn a_binary_file_is_refused_at_its_first_invalid_byte_without_its_content() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("image.bin");
    let mut bytes = b"SECRET line one\nSECRET \xc3\xa9t\xc3\xa9 ".to_vec();
    bytes.extend_from_slice(&[0xff, 0xfe, 0x00, b'S', b'E', b'C', b'R', b'E', b'T']);
    std::fs::write(&path, &bytes).unwrap();
    let e = read_text("trajectory_file", &path).unwrap_err().to_string();
    // Line 2, after "SECRET été " (11 characters, 13 bytes): column 12.
    assert_eq!(
        e,
        format!(
            "trajectory_file: {}:2:12: expected UTF-8 text",
            path.display()
        )
    );
}

#[test]
fn a_file_beyond_the_bound_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("huge.csv");
    // Sparse: no disk is written.
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(MAX_FILE_BYTES + 1).unwrap();
    let e = read_text("coefficient_table", &path)
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected a file of at most 64 MiB"), "{e}");
    f.set_len(MAX_FILE_BYTES).unwrap();
    assert_eq!(
        read_text("coefficient_table", &path).unwrap().len() as u64,
        MAX_FILE_BYTES
    );
}

#[test]
fn an_endless_file_ends_at_the_bound() {
    let e = read_text("coefficient_table", std::path::Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most 64 MiB"), "{e}");
}

#[test]
fn a_missing_file_is_named() {
    let e = read_text(
        "trajectory_file",
        std::path::Path::new("/nonexistent/x.json"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("trajectory_file '/nonexistent/x.json': ") && e.contains("No such file"),
        "{e}"
    );
}
