//! Tests that run the real unit FMUs (`cargo xtask fmus` → `target/fmu/*.fmu`).
//!
//! Without the FMUs each test prints why it skipped and passes, so that `cargo test -p vtol`
//! works on a fresh checkout; set `VTOL_REQUIRE_FMUS=1` (as CI should, after building them) to
//! make a missing FMU a failure instead.

use std::path::{Path, PathBuf};
use std::process::Command;

use vtol::me::{self, MeOptions};
use vtol::runner::{self, RunRequest};
use vtol::value::Value;
use vtol::{Algorithm, Error, Options, Recording, Simulation, System};

const UNITS: [&str; 3] = ["tailsitter_dynamics", "tailsitter_aero", "wind"];

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The directory holding the unit FMUs, or `None` (test skipped) when they are not built.
fn fmu_dir() -> Option<PathBuf> {
    let mut candidates = Vec::new();
    if let Some(d) = std::env::var_os("VTOL_FMU_DIR") {
        candidates.push(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR") {
        candidates.push(PathBuf::from(d).join("fmu"));
    }
    candidates.push(workspace().join("target/fmu"));
    let found = candidates
        .into_iter()
        .find(|d| UNITS.iter().all(|u| d.join(format!("{u}.fmu")).is_file()));
    if found.is_none() {
        let msg = "unit FMUs not built (run `cargo xtask fmus`)";
        if std::env::var_os("VTOL_REQUIRE_FMUS").is_some() {
            panic!("{msg}");
        }
        eprintln!("skipped: {msg}");
    }
    found
}

fn plant_ssd() -> PathBuf {
    workspace().join("examples/systems/tailsitter_plant.ssd")
}

fn scenario(name: &str) -> PathBuf {
    workspace().join(format!("examples/scenarios/{name}.toml"))
}

fn set(name: &str, x: f64) -> (String, Value) {
    (name.to_owned(), Value::Real(x))
}

/// The level-flight trim, perturbed so that the plant actually moves.
fn perturbed_level_options(algorithm: Algorithm, stop: f64) -> (System, Options) {
    let s = vtol::Scenario::load(scenario("level_trim_18ms")).unwrap();
    let system = System::load(s.system_path()).unwrap();
    let (mut values, _) = s.start_values(&system, &[]).unwrap();
    values.push(set("dynamics.velocity[3]", 1.0));
    values.push(set("dynamics.angular_velocity[2]", 0.3));
    let options = Options {
        stop_time: Some(stop),
        algorithm: Some(algorithm),
        start_values: values,
        ..Default::default()
    };
    (system, options)
}

#[test]
fn plant_system_loads_with_its_wiring() {
    let Some(_) = fmu_dir() else { return };
    let system = System::load(plant_ssd()).unwrap();
    // The loop dynamics → aero → dynamics is cut at the dynamics (its connected outputs are
    // states), then the wind (fed by the position), then the aero (fed by both).
    assert_eq!(system.gauss_seidel_order(), ["dynamics", "wind", "aero"]);
    let names = system.signal_names();
    assert_eq!(names.len(), 16 + 9 + 3);
    for n in [
        "dynamics.position[1]",
        "dynamics.attitude[4]",
        "dynamics.specific_force[3]",
        "aero.sideslip",
        "aero.airspeed",
        "wind.wind[3]",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} not recorded");
    }
    assert_eq!(system.name(), "tailsitter_plant");
}

#[test]
fn hover_trim_stays_put() {
    let Some(_) = fmu_dir() else { return };
    let out = tempfile::tempdir().unwrap();
    let report = runner::run(&RunRequest {
        target: scenario("hover_trim"),
        out_dir: Some(out.path().to_path_buf()),
        stop_time: Some(1.0),
        ..Default::default()
    })
    .unwrap();
    let s = &report.summary;
    assert!(s.completed, "{:?}", s.error);
    assert_eq!(s.steps, 1000);
    assert!(s.position_max_m.unwrap() < 1e-6, "{:?}", s.position_max_m);
    assert!(s.attitude_rms_deg.unwrap() < 1e-6);
    for f in ["results.csv", "summary.json", "plot.png"] {
        assert!(out.path().join(f).is_file(), "{f} missing");
    }
    assert!(report.plot_error.is_none(), "{:?}", report.plot_error);
    let png = std::fs::read(out.path().join("plot.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    for key in [
        "scenario",
        "vehicle",
        "profile",
        "completed",
        "sim_time_s",
        "wall_time_s",
        "realtime_factor",
        "steps",
        "algorithm",
        "position_rms_m",
        "position_max_m",
        "attitude_rms_deg",
        "sideslip_rms_deg",
        "altitude_error_max_m",
        "target_position_rms_m",
        "target_met",
    ] {
        assert!(json.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(json["scenario"], "hover_trim");
    assert_eq!(json["target_met"], true);
    assert_eq!(json["vehicle"], "tailsitter");
    assert_eq!(json["profile"], "ideal");
    let rec = Recording::read_csv(&out.path().join("results.csv")).unwrap();
    assert_eq!(rec.len(), 1001);
    assert!(
        rec.column("dynamics.position[3]")
            .unwrap()
            .iter()
            .all(|z| (z + 10.0).abs() < 1e-6)
    );
}

#[test]
fn level_trim_holds_altitude_for_two_seconds() {
    let Some(_) = fmu_dir() else { return };
    let out = tempfile::tempdir().unwrap();
    let report = runner::run(&RunRequest {
        target: scenario("level_trim_18ms"),
        out_dir: Some(out.path().to_path_buf()),
        no_plot: true,
        ..Default::default()
    })
    .unwrap();
    let s = &report.summary;
    assert!(s.completed, "{:?}", s.error);
    assert_eq!(s.sim_time_s, 2.0);
    assert!(
        s.altitude_error_max_m.unwrap() < 0.5,
        "{:?}",
        s.altitude_error_max_m
    );
    assert!(s.position_max_m.unwrap() < 0.5);
    assert!(s.sideslip_rms_deg.unwrap() < 1e-6);
    let rec = &report.run.as_ref().unwrap().recording;
    let north = rec.last("dynamics.position[1]").unwrap();
    assert!(
        (north - 36.0).abs() < 0.1,
        "flew {north} m in 2 s at 18 m/s"
    );
    let aoa = rec.last("aero.angle_of_attack").unwrap().to_degrees();
    assert!((5.0..20.0).contains(&aoa), "angle of attack {aoa}°");
    assert!((rec.last("aero.airspeed").unwrap() - 18.0).abs() < 0.05);
}

#[test]
fn time_grid_and_record_every() {
    let Some(_) = fmu_dir() else { return };
    let system = System::load(plant_ssd()).unwrap();
    let run = |stop: f64, step: f64, every: usize| {
        let options = Options {
            stop_time: Some(stop),
            step: Some(step),
            record_every: every,
            ..Default::default()
        };
        Simulation::new(&system, &options)
            .unwrap()
            .run()
            .into_result()
            .unwrap()
    };
    let rec = run(0.25, 0.01, 1);
    assert_eq!(rec.len(), 26);
    for (k, &t) in rec.time().iter().enumerate() {
        // t_k = t0 + k·h computed, not accumulated.
        if k < 25 {
            assert_eq!(t, k as f64 * 0.01);
        }
    }
    assert_eq!(*rec.time().last().unwrap(), 0.25);
    // A stop time that is not a multiple of the step ends exactly on it.
    let rec = run(0.105, 0.01, 1);
    assert_eq!(rec.len(), 12);
    assert_eq!(*rec.time().last().unwrap(), 0.105);
    // Every 10th point plus the first and the last (26 steps: 0.255 s at 0.01 s).
    let rec = run(0.255, 0.01, 10);
    let t = rec.time();
    assert_eq!(t, [0.0, 0.1, 0.2, 0.255]);
}

#[test]
fn jacobi_and_gauss_seidel_agree_to_first_order() {
    let Some(_) = fmu_dir() else { return };
    let (system, gs) = perturbed_level_options(Algorithm::GaussSeidel, 1.0);
    let (_, jac) = perturbed_level_options(Algorithm::Jacobi, 1.0);
    let a = Simulation::new(&system, &gs).unwrap().run();
    let b = Simulation::new(&system, &jac).unwrap().run();
    assert_eq!(a.algorithm, Algorithm::GaussSeidel);
    assert_eq!(b.algorithm, Algorithm::Jacobi);
    let (a, b) = (a.into_result().unwrap(), b.into_result().unwrap());
    let za = a.last("dynamics.position[3]").unwrap();
    let zb = b.last("dynamics.position[3]").unwrap();
    assert!(za != zb, "the algorithms should differ at O(h)");
    assert!((za - zb).abs() < 5e-3, "{za} vs {zb}");
    // The perturbation really moved the plant.
    assert!((za + 50.0).abs() > 0.1);
}

#[test]
fn ssp_archive_runs_like_the_unpacked_system() {
    let Some(_) = fmu_dir() else { return };
    let ssp = workspace().join("target/ssp/tailsitter_plant.ssp");
    if !ssp.is_file() {
        eprintln!("skipped: {} not built", ssp.display());
        return;
    }
    let packed = System::load(&ssp).unwrap();
    let (unpacked, options) = perturbed_level_options(Algorithm::GaussSeidel, 0.5);
    if packed.structure != unpacked.structure {
        eprintln!("skipped: the packed SSD differs from examples/systems (stale target/ssp?)");
        return;
    }
    let a = Simulation::new(&packed, &options)
        .unwrap()
        .run()
        .into_result()
        .unwrap();
    let b = Simulation::new(&unpacked, &options)
        .unwrap()
        .run()
        .into_result()
        .unwrap();
    assert_eq!(a, b);
}

#[test]
fn start_values_override_bindings() {
    let Some(_) = fmu_dir() else { return };
    let system = System::load(plant_ssd()).unwrap();
    assert_eq!(system.binding("dynamics", "mass"), Some(&Value::Real(2.4)));
    // Twice the mass at the default hover thrust (2.4 kg · g): it sinks at g/2.
    let options = Options {
        stop_time: Some(0.5),
        start_values: vec![set("dynamics.mass", 4.8)],
        ..Default::default()
    };
    let rec = Simulation::new(&system, &options)
        .unwrap()
        .run()
        .into_result()
        .unwrap();
    // Relative to the default initial hover (50 m above the origin).
    let z =
        rec.last("dynamics.position[3]").unwrap() - rec.column("dynamics.position[3]").unwrap()[0];
    let expected = 0.5 * 9.81 / 2.0 * 0.25;
    assert!(
        (z - expected).abs() < 0.02,
        "sank {z} m, expected about {expected}"
    );
}

#[test]
fn configuration_errors_name_what_is_wrong() {
    let Some(_) = fmu_dir() else { return };
    let system = System::load(plant_ssd()).unwrap();
    let try_set = |name: &str| {
        let options = Options {
            start_values: vec![set(name, 1.0)],
            ..Default::default()
        };
        match Simulation::new(&system, &options) {
            Ok(_) => panic!("{name} accepted"),
            Err(e) => e.to_string(),
        }
    };
    let e = try_set("dynamics.mas");
    assert!(
        e.contains("component 'dynamics' has no variable 'mas'"),
        "{e}"
    );
    let e = try_set("rotor.speed");
    assert!(e.contains("no component 'rotor'"), "{e}");
    let e = try_set("mass");
    assert!(e.contains("component.variable"), "{e}");
}

#[test]
fn fmu_setup_error_carries_the_fmu_message() {
    let Some(_) = fmu_dir() else { return };
    let system = System::load(plant_ssd()).unwrap();
    let options = Options {
        start_values: vec![set("aero.air_density", -1.0)],
        ..Default::default()
    };
    let e = match Simulation::new(&system, &options) {
        Ok(_) => panic!("negative air density accepted"),
        Err(e) => e,
    };
    assert!(
        matches!(&e, Error::Setup { component, .. } if component == "aero"),
        "{e:?}"
    );
    let text = e.to_string();
    assert!(text.starts_with("component 'aero': "), "{text}");
    assert!(
        text.contains("air_density"),
        "the FMU's own message is missing: {text}"
    );
}

#[test]
fn fmu_failure_mid_run_keeps_the_rows_and_says_where() {
    let Some(_) = fmu_dir() else { return };
    let out = tempfile::tempdir().unwrap();
    // The largest torque the dynamics accepts (its declared range) spins the body past what
    // the aerodynamics accept within the first step.
    let report = runner::run(&RunRequest {
        target: plant_ssd(),
        out_dir: Some(out.path().to_path_buf()),
        stop_time: Some(1.0),
        set: vec![set("dynamics.torque[1]", 1e7)],
        no_plot: true,
        ..Default::default()
    })
    .unwrap();
    let s = &report.summary;
    assert!(!s.completed);
    let err = s.error.as_deref().unwrap();
    assert!(err.starts_with("component '"), "{err}");
    assert!(err.contains(" at t = "), "{err}");
    let run = report.run.as_ref().unwrap();
    assert!(matches!(run.error, Some(Error::Fmu { .. })));
    let rec = Recording::read_csv(&out.path().join("results.csv")).unwrap();
    assert_eq!(rec.len(), run.recording.len());
    assert!(!rec.is_empty(), "the initial row must be there");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(json["completed"], false);
    assert_eq!(json["error"], err);
}

#[test]
fn connector_that_is_not_an_fmu_variable() {
    let Some(dir) = fmu_dir() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let ssd = tmp.path().join("bad.ssd");
    std::fs::write(
        &ssd,
        format!(
            r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="bad"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="bad"><ssd:Elements>
    <ssd:Component name="wind" source="{}">
      <ssd:Connectors><ssd:Connector name="gust" kind="output"/></ssd:Connectors>
    </ssd:Component>
  </ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#,
            dir.join("wind.fmu").display()
        ),
    )
    .unwrap();
    let e = System::load(&ssd).unwrap_err().to_string();
    assert!(e.contains("bad.ssd") && e.contains("'gust'"), "{e}");
}

/// One component, absolute source path, thrust off: free fall, exact for RK4 and for the CS
/// unit's integrator alike.
fn free_fall_system(dir: &Path, tmp: &Path) -> System {
    let ssd = tmp.join("fall.ssd");
    std::fs::write(
        &ssd,
        format!(
            r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="fall"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="fall"><ssd:Elements>
    <ssd:Component name="body" source="{}"/>
  </ssd:Elements></ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>"#,
            dir.join("tailsitter_dynamics.fmu").display()
        ),
    )
    .unwrap();
    System::load(&ssd).unwrap()
}

#[test]
fn model_exchange_free_fall_is_exact() {
    let Some(dir) = fmu_dir() else { return };
    let rec = me::simulate(
        dir.join("tailsitter_dynamics.fmu"),
        &MeOptions {
            stop_time: Some(1.0),
            step: Some(0.01),
            start_values: vec![set("thrust", 0.0)],
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(rec.len(), 101);
    assert_eq!(*rec.time().last().unwrap(), 1.0);
    // Fallen from the default initial hover 50 m above the origin.
    let z = rec.last("position[3]").unwrap() + 50.0;
    let w = rec.last("velocity[3]").unwrap();
    assert!((z - 0.5 * 9.81).abs() < 1e-9, "z = {z}");
    assert!((w - 9.81).abs() < 1e-9, "w = {w}");

    // The same body co-simulated agrees.
    let tmp = tempfile::tempdir().unwrap();
    let system = free_fall_system(&dir, tmp.path());
    let options = Options {
        step: Some(0.01),
        start_values: vec![set("body.thrust", 0.0)],
        ..Default::default()
    };
    let cs = Simulation::new(&system, &options)
        .unwrap()
        .run()
        .into_result()
        .unwrap();
    let zc = cs.last("body.position[3]").unwrap() + 50.0;
    assert!((zc - z).abs() < 1e-6, "CS {zc} vs ME {z}");
}

#[test]
fn model_exchange_hover_and_rotation() {
    let Some(dir) = fmu_dir() else { return };
    let fmu = dir.join("tailsitter_dynamics.fmu");
    // Defaults are the hover trim: nothing moves.
    let rec = me::simulate(
        &fmu,
        &MeOptions {
            stop_time: Some(0.5),
            ..Default::default()
        },
    )
    .unwrap();
    assert!((rec.last("position[3]").unwrap() + 50.0).abs() < 1e-9);
    assert!((rec.last("attitude[1]").unwrap() - 0.5f64.sqrt()).abs() < 1e-9);
    // A constant body rate about x turns the quaternion at half the rate, and stays unit.
    let rec = me::simulate(
        &fmu,
        &MeOptions {
            stop_time: Some(1.0),
            step: Some(0.001),
            start_values: vec![set("angular_velocity[1]", 0.5)],
            ..Default::default()
        },
    )
    .unwrap();
    let q: Vec<f64> = (1..=4)
        .map(|i| rec.last(&format!("attitude[{i}]")).unwrap())
        .collect();
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-6, "|q| = {norm}");
    assert!((rec.last("angular_velocity[1]").unwrap() - 0.5).abs() < 1e-6);
}

#[test]
fn model_exchange_of_stateless_units() {
    let Some(dir) = fmu_dir() else { return };
    let rec = me::simulate(
        dir.join("wind.fmu"),
        &MeOptions {
            stop_time: Some(0.1),
            start_values: vec![set("mean_wind[1]", 3.0), set("mean_wind[2]", -1.0)],
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        rec.column("wind[1]")
            .unwrap()
            .iter()
            .all(|&w| (w - 3.0).abs() < 1e-12)
    );
    assert!(
        rec.column("wind[2]")
            .unwrap()
            .iter()
            .all(|&w| (w + 1.0).abs() < 1e-12)
    );
    let rec = me::simulate(
        dir.join("tailsitter_aero.fmu"),
        &MeOptions {
            stop_time: Some(0.01),
            start_values: vec![set("velocity[1]", -10.0)],
            ..Default::default()
        },
    )
    .unwrap();
    assert!((rec.last("airspeed").unwrap() - 10.0).abs() < 1e-12);
    assert!(
        me::simulate(
            dir.join("wind.fmu"),
            &MeOptions {
                start_values: vec![set("no_such_variable", 1.0)],
                ..Default::default()
            }
        )
        .is_err()
    );
}

#[test]
fn cli_run_and_me() {
    let Some(dir) = fmu_dir() else { return };
    let exe = env!("CARGO_BIN_EXE_vtol");
    let out = tempfile::tempdir().unwrap();
    let status = Command::new(exe)
        .args(["-q", "run"])
        .arg(scenario("level_trim_18ms"))
        .args(["--stop-time", "0.2", "--algorithm", "jacobi", "--out"])
        .arg(out.path())
        .status()
        .unwrap();
    assert!(status.success());
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["algorithm"], "jacobi");
    assert_eq!(s["steps"], 200);
    assert!(out.path().join("plot.png").is_file());

    // A failing run exits non-zero and still writes its summary.
    let out2 = tempfile::tempdir().unwrap();
    let status = Command::new(exe)
        .args(["-q", "run"])
        .arg(plant_ssd())
        .args([
            "--stop-time",
            "0.1",
            "--set",
            "aero.air_density=-1",
            "--out",
        ])
        .arg(out2.path())
        .status()
        .unwrap();
    assert!(!status.success());
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out2.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["completed"], false);

    let out3 = tempfile::tempdir().unwrap();
    let status = Command::new(exe)
        .args(["-q", "me"])
        .arg(dir.join("tailsitter_dynamics.fmu"))
        .args([
            "--stop-time",
            "0.1",
            "--step",
            "0.01",
            "--set",
            "thrust=0",
            "--out",
        ])
        .arg(out3.path())
        .status()
        .unwrap();
    assert!(status.success());
    let rec = Recording::read_csv(&out3.path().join("results.csv")).unwrap();
    assert_eq!(rec.len(), 11);
}

/// A scenario on the plant system, written into `dir` with an absolute system path.
fn write_scenario(dir: &Path, name: &str, body: &str) {
    let text = format!(
        "name = \"{name}\"\nvehicle = \"tailsitter\"\nprofile = \"ideal\"\nsystem = {:?}\n{body}",
        plant_ssd().display().to_string()
    );
    std::fs::write(dir.join(format!("{name}.toml")), text).unwrap();
}

const HOVER: &str = "stop_time = 0.2\ntarget_position_rms_m = 0.001\n[trim]\nkind = \"hover\"\n\
    altitude = 10.0\n[parameters]\n\"wind.turbulence_w20\" = 0.0\n[reference]\nkind = \"trim\"\n";

/// `vtol report`: a progress line per scenario, a missed target is a result (exit 0), a
/// scenario that cannot be loaded is an error (exit 1) while the others are still reported.
#[test]
fn cli_report_progress_verdicts_and_exit_codes() {
    let Some(_) = fmu_dir() else { return };
    let exe = env!("CARGO_BIN_EXE_vtol");
    let scenarios = tempfile::tempdir().unwrap();
    write_scenario(scenarios.path(), "a_hover", HOVER);
    // Climbing at 1 m/s away from the hover it is measured against: misses 1 mm.
    let missed = HOVER.replace(
        "[reference]",
        "\"dynamics.velocity[3]\" = -1.0\n[reference]",
    );
    write_scenario(scenarios.path(), "b_climb", &missed);
    let out = tempfile::tempdir().unwrap();
    let report = |extra: &[&str]| {
        Command::new(exe)
            .arg("report")
            .arg("--scenarios")
            .arg(scenarios.path())
            .arg("--out")
            .arg(out.path())
            .args(extra)
            .output()
            .unwrap()
    };
    let o = report(&[]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(lines.len(), 2, "{stderr}");
    assert!(
        lines[0].starts_with("[1/2] a_hover … ") && lines[0].ends_with(" ✓"),
        "{stderr}"
    );
    assert!(
        lines[1].starts_with("[2/2] b_climb … ") && lines[1].ends_with(" ✗"),
        "{stderr}"
    );
    assert!(
        lines[1].contains(" s, RMS ") && lines[1].contains(" cm "),
        "{stderr}"
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("1 of 2 scenarios meet their target"),
        "{stdout}"
    );
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    assert!(
        md.contains("**1 of 2 scenarios meet their target.**"),
        "{md}"
    );
    for name in ["a_hover", "b_climb"] {
        assert!(md.contains(&format!("[{name}]({name}/plot.png)")), "{md}");
        assert!(out.path().join(name).join("plot.png").is_file(), "{name}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("report.json")).unwrap())
            .unwrap();
    assert_eq!(json[0]["target_met"], true);
    assert_eq!(json[1]["target_met"], false);
    assert_eq!(json[1]["completed"], true);
    assert_eq!(json[1]["target_position_rms_m"], 0.001);

    // The committed form: no links, a note on how to draw the plots.
    assert!(report(&["--no-plot-links"]).status.success());
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    assert!(
        !md.contains("plot.png)") && md.contains("DIR/<scenario>/plot.png"),
        "{md}"
    );

    // A scenario that does not load fails the report, which still tabulates the others.
    write_scenario(scenarios.path(), "c_broken", "stoptime = 1.0\n");
    let o = report(&[]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        stderr.contains("[3/3] c_broken … ") && stderr.contains("stoptime"),
        "{stderr}"
    );
    assert!(stderr.contains("c_broken.toml"), "{stderr}");
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    assert!(md.contains("a_hover") && md.contains("b_climb"), "{md}");
}

/// `results.csv` and `summary.json` get 0666 less the caller's umask, as any new file.
#[cfg(unix)]
#[test]
fn outputs_follow_the_umask() {
    use std::os::unix::fs::PermissionsExt;
    let Some(_) = fmu_dir() else { return };
    let scenarios = tempfile::tempdir().unwrap();
    write_scenario(scenarios.path(), "hover", HOVER);
    for (umask, expected) in [("027", 0o640), ("002", 0o664)] {
        let out = tempfile::tempdir().unwrap();
        let status = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "umask {umask} && exec \"$0\" -q run \"$1\" --out \"$2\""
            ))
            .arg(env!("CARGO_BIN_EXE_vtol"))
            .arg(scenarios.path().join("hover.toml"))
            .arg(out.path())
            .status()
            .unwrap();
        assert!(status.success());
        for f in ["results.csv", "summary.json", "plot.png"] {
            let mode = std::fs::metadata(out.path().join(f))
                .unwrap()
                .permissions()
                .mode();
            assert_eq!(mode & 0o777, expected, "{f} with umask {umask}: {:o}", mode);
        }
    }
}

/// The plot's tilt from the quaternion is the annular dynamics' own `tilt` output (71),
/// along a tumbling Model Exchange run.
#[test]
fn plot_tilt_equals_the_annular_dynamics_tilt() {
    let Some(dir) = fmu_dir() else { return };
    let fmu = dir.join("annular_dynamics.fmu");
    if !fmu.is_file() {
        eprintln!("skipped: annular_dynamics.fmu not built");
        return;
    }
    let options = MeOptions {
        stop_time: Some(1.0),
        step: Some(0.01),
        start_values: vec![
            set("angular_velocity[1]", 2.0),
            set("angular_velocity[2]", 1.0),
        ],
        ..Default::default()
    };
    let rec = me::simulate(&fmu, &options).unwrap();
    let col = |n: &str| rec.column(n).unwrap();
    let q: Vec<Vec<f64>> = (1..=4).map(|i| col(&format!("attitude[{i}]"))).collect();
    let tilt = col("tilt");
    let top = tilt.iter().cloned().fold(0.0, f64::max);
    assert!(top > 1.0, "tumbles: tilt up to {top} rad");
    for (k, t) in tilt.iter().enumerate() {
        let a = vtol::plot::body_angles(&vtol::summary::quaternion(
            q[0][k], q[1][k], q[2][k], q[3][k],
        ));
        assert!((a.tilt - t).abs() < 1e-9, "row {k}: {} vs {t}", a.tilt);
    }
}
