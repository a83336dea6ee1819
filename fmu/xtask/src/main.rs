//! `cargo xtask fmus`: build every unit crate under `fmu/units/` and package it as
//! `target/fmu/<id>.fmu`, then pack every `examples/systems/<name>.ssd` with the FMUs it uses
//! as `target/ssp/<name>.ssp` (ARCHITECTURE.md §2.4). One line per FMU and per system.
//!
//! `cargo xtask test`: the whole suite — FMUs, `cargo test --workspace --release`, and the
//! fmpy tests in `tests/python` (in the virtual environment `.venv`, created if missing).
//!
//! `cargo xtask setup` (run first by both): the build prerequisites that are not Rust crates.
//! bindgen, in the build script of `fmi-sys` (the `vtol` master's FMU importer), needs
//! libclang. It comes from PyPI (`libclang`, pinned in `tools/requirements-build.txt`) into the
//! project's venv `.venv`, linked as `.venv/libclang/libclang.so`, where `.cargo/config.toml`
//! points `LIBCLANG_PATH`. So a machine with Rust and python3 builds everything, without root
//! and without a system package. A `LIBCLANG_PATH` set by the user wins and is left alone.

use serde::Deserialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("setup") => setup(),
        Some("fmus") => setup().and_then(|()| fmus()),
        Some("test") => setup().and_then(|()| test(&args[1..])),
        _ => Err(
            "usage: cargo xtask setup | cargo xtask fmus | cargo xtask test [-- <pytest args>]"
                .to_string(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(cmd: &mut Command, what: &str) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

fn test(pytest_args: &[String]) -> Result<(), String> {
    fmus()?;
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(
        Command::new(&cargo)
            .current_dir(&root)
            .args(["test", "--workspace", "--release"]),
        "cargo test",
    )?;
    let python = venv_python(&root)?;
    pip_install(&python, &root.join("tests/python/requirements.txt"))?;
    run(
        Command::new(&python)
            .current_dir(&root)
            .args(["-m", "pytest", "tests/python"])
            .args(pytest_args),
        "pytest",
    )
}

/// `.venv/bin/python`, creating the venv with `python3 -m venv` if it is missing.
fn venv_python(root: &Path) -> Result<PathBuf, String> {
    let venv = root.join(".venv");
    let python = venv.join("bin/python");
    if !python.is_file() {
        run(
            Command::new("python3").args(["-m", "venv"]).arg(&venv),
            "python3 -m venv (on Debian the python3-venv package provides it)",
        )?;
    }
    Ok(python)
}

/// `pip install -r <requirements>` into the venv; pip itself skips what is already there.
fn pip_install(python: &Path, requirements: &Path) -> Result<(), String> {
    run(
        Command::new(python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "-r",
            ])
            .arg(requirements),
        &format!("pip install -r {}", requirements.display()),
    )
}

/// Puts libclang where `.cargo/config.toml` points `LIBCLANG_PATH`, unless the user points it
/// elsewhere. Idempotent: a second run only checks that the link resolves.
fn setup() -> Result<(), String> {
    let root = workspace_root();
    let dir = root.join(".venv/libclang");
    let link = dir.join("libclang.so");
    // Cargo passes the config's value on to this process: the user's own is any other path.
    if let Some(user) = std::env::var_os("LIBCLANG_PATH")
        && !Path::new(&user).ends_with(".venv/libclang")
    {
        return Ok(());
    }
    if link.is_file() {
        return Ok(());
    }
    let python = venv_python(&root)?;
    pip_install(&python, &root.join("tools/requirements-build.txt"))?;
    let out = Command::new(&python)
        .args([
            "-c",
            "import clang, pathlib; print(pathlib.Path(clang.__file__).parent / 'native' / 'libclang.so')",
        ])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", python.display()))?;
    let library = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    if !out.status.success() || !library.is_file() {
        return Err(format!(
            "the PyPI package libclang installed no libclang.so ({})",
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&library, &link).map_err(|e| format!("{}: {e}", link.display()))?;
    println!("setup libclang {} -> {}", link.display(), library.display());
    Ok(())
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("workspace root")
}

fn units(root: &Path) -> Result<Vec<String>, String> {
    let dir = root.join("fmu/units");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("Cargo.toml").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    Ok(names)
}

fn fmus() -> Result<(), String> {
    let root = workspace_root();
    let units = units(&root)?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(&cargo);
    build
        .current_dir(&root)
        .args(["build", "--release", "--quiet"]);
    for u in &units {
        build.args(["-p", u]);
    }
    let status = build
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err("building the units failed".into());
    }
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root.join("target"));
    let release = target.join("release");
    let fmu_dir = target.join("fmu");
    std::fs::create_dir_all(&fmu_dir).map_err(|e| e.to_string())?;
    for u in &units {
        let lib = release.join(format!("lib{u}.so"));
        let out = fmu_dir.join(format!("{u}.fmu"));
        let status = Command::new(release.join(u))
            .arg("package")
            .arg(&lib)
            .arg(&out)
            .status()
            .map_err(|e| format!("cannot run the packager of {u}: {e}"))?;
        if !status.success() {
            return Err(format!("packaging {u} failed"));
        }
        let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
        println!("fmu  {u:<28} {} ({} kB)", out.display(), size / 1024);
    }
    pack_systems(&root, &fmu_dir, &target.join("ssp"))
}

#[derive(Deserialize)]
struct Ssd {
    #[serde(rename = "System")]
    system: System,
}

#[derive(Deserialize)]
struct System {
    #[serde(rename = "Elements", default)]
    elements: Option<Elements>,
}

#[derive(Deserialize)]
struct Elements {
    #[serde(rename = "Component", default)]
    components: Vec<Component>,
}

#[derive(Deserialize)]
struct Component {
    #[serde(rename = "@source")]
    source: String,
}

fn pack_systems(root: &Path, fmu_dir: &Path, ssp_dir: &Path) -> Result<(), String> {
    let systems = root.join("examples/systems");
    let Ok(entries) = std::fs::read_dir(&systems) else {
        return Ok(());
    };
    std::fs::create_dir_all(ssp_dir).map_err(|e| e.to_string())?;
    let mut ssds: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ssd"))
        .collect();
    ssds.sort();
    for ssd in ssds {
        let text = std::fs::read_to_string(&ssd).map_err(|e| format!("{}: {e}", ssd.display()))?;
        let parsed: Ssd =
            quick_xml::de::from_str(&text).map_err(|e| format!("{}: {e}", ssd.display()))?;
        let name = ssd.file_stem().unwrap().to_string_lossy().into_owned();
        let out = ssp_dir.join(format!("{name}.ssp"));
        let file = std::fs::File::create(&out).map_err(|e| e.to_string())?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        zip.start_file("SystemStructure.ssd", opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
        let mut sources: Vec<String> = parsed
            .system
            .elements
            .map(|e| e.components.into_iter().map(|c| c.source).collect())
            .unwrap_or_default();
        sources.sort();
        sources.dedup();
        for source in &sources {
            let id = source.strip_prefix("resources/").ok_or_else(|| {
                format!(
                    "{}: component source '{source}' is not resources/<id>.fmu",
                    ssd.display()
                )
            })?;
            let fmu = fmu_dir.join(id);
            let bytes = std::fs::read(&fmu)
                .map_err(|e| format!("{}: {}: {e}", ssd.display(), fmu.display()))?;
            zip.start_file(source, opts).map_err(|e| e.to_string())?;
            zip.write_all(&bytes).map_err(|e| e.to_string())?;
        }
        zip.finish().map_err(|e| e.to_string())?;
        println!("ssp  {name:<28} {} ({} FMUs)", out.display(), sources.len());
    }
    Ok(())
}
