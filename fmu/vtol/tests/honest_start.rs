//! The honest start: closed-loop scenarios start the plant in the reference state of their
//! `flatness` unit at the start time (`[start]`, ARCHITECTURE.md §7), an offset start is
//! applied as written, explicit start values win, and a malformed `[start]` table is refused
//! by name.
//!
//! The tests that fly need the unit FMUs (`cargo xtask fmus`); without them they print why they
//! skipped and pass, unless `VTOL_REQUIRE_FMUS=1`.

use std::path::{Path, PathBuf};

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use vtol::runner::{self, RunRequest};
use vtol::scenario::{Scenario, StartFrom};
use vtol::value::Value;
use vtol::{Options, Recording, System};

const UNITS: [&str; 9] = [
    "flatness",
    "mpc",
    "rate_controller",
    "tailsitter_propulsion",
    "tailsitter_dynamics",
    "tailsitter_aero",
    "wind",
    "sensors",
    "wind_estimator",
];

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scenarios_dir() -> PathBuf {
    workspace().join("examples/scenarios")
}

/// Whether the unit FMUs are built (else the test is skipped, or fails with VTOL_REQUIRE_FMUS).
fn fmus_built() -> bool {
    let mut dirs = Vec::new();
    if let Some(d) = std::env::var_os("VTOL_FMU_DIR") {
        dirs.push(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR") {
        dirs.push(PathBuf::from(d).join("fmu"));
    }
    dirs.push(workspace().join("target/fmu"));
    let found = dirs
        .iter()
        .any(|d| UNITS.iter().all(|u| d.join(format!("{u}.fmu")).is_file()));
    if !found {
        let msg = "unit FMUs not built (run `cargo xtask fmus`)";
        if std::env::var_os("VTOL_REQUIRE_FMUS").is_some() {
            panic!("{msg}");
        }
        eprintln!("skipped: {msg}");
    }
    found
}

/// Every shipped scenario file, sorted.
fn shipped() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(scenarios_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

/// Fly `target` for two steps from its start time, every step recorded.
fn fly_briefly(target: &Path, set: Vec<(String, Value)>) -> runner::RunReport {
    let s = Scenario::load(target).unwrap();
    let t0 = s.start_time.unwrap_or(0.0);
    let out = tempfile::tempdir().unwrap();
    let report = runner::run(&RunRequest {
        target: target.to_path_buf(),
        out_dir: Some(out.path().to_path_buf()),
        stop_time: Some(t0 + 0.002),
        record_every: Some(1),
        set,
        no_plot: true,
        ..Default::default()
    })
    .unwrap();
    assert!(
        report.completed(),
        "{}: {:?}",
        target.display(),
        report.summary.error
    );
    report
}

/// `base[1..=n]` in row 0 of the recording.
fn first(rec: &Recording, base: &str, n: usize) -> Vec<f64> {
    (1..=n)
        .map(|i| {
            let name = format!("{base}[{i}]");
            rec.column(&name)
                .unwrap_or_else(|| panic!("no column {name}"))[0]
        })
        .collect()
}

fn assert_close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    let err = got
        .iter()
        .zip(want)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        err <= tol,
        "{what}: {got:?} vs {want:?} (max difference {err:e} > {tol:e})"
    );
}

/// `got` equals `want` as a rotation: q and −q are the same attitude (the dynamics unit keeps
/// its own sign convention for the quaternion it is given).
fn assert_same_attitude(what: &str, got: &[f64], want: &[f64], tol: f64) {
    let neg: Vec<f64> = want.iter().map(|x| -x).collect();
    let d = |w: &[f64]| {
        got.iter()
            .zip(w)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let want = if d(want) <= d(&neg) { want } else { &neg[..] };
    assert_close(what, got, want, tol);
}

/// The four plant states and the reference they start from, in row 0.
const STATES: [(&str, &str, usize); 4] = [
    ("position", "position_ref", 3),
    ("velocity", "velocity_ref", 3),
    ("attitude", "attitude_ref", 4),
    ("angular_velocity", "angular_velocity_ref", 3),
];

fn start_value(report: &runner::RunReport, name: &str) -> Option<f64> {
    report
        .summary
        .start_values
        .iter()
        .rev()
        .find(|(k, _)| k == name)
        .and_then(|(_, v)| v.as_f64())
}

#[test]
fn every_closed_loop_scenario_starts_in_the_reference_state() {
    if !fmus_built() {
        return;
    }
    let mut flown = Vec::new();
    for path in shipped() {
        let name = stem(&path);
        let s = Scenario::load(&path).unwrap();
        let system = System::load(s.system_path()).unwrap();
        let from = s.start_from(&system);
        let closed_loop = ["mpc_", "aerobatic_", "feedforward_"]
            .iter()
            .any(|p| name.starts_with(p));
        if !closed_loop {
            assert_ne!(from, StartFrom::Reference, "{name}");
            continue;
        }
        assert_eq!(from, StartFrom::Reference, "{name}");
        if s.start_spec().position_offset != [0.0; 3] {
            continue; // the recovery: its own test below
        }
        let report = fly_briefly(&path, vec![]);
        let rec = &report.run.as_ref().unwrap().recording;
        for (state, reference, n) in STATES {
            let check = if state == "attitude" {
                assert_same_attitude
            } else {
                assert_close
            };
            check(
                &format!("{name}: dynamics.{state} at t0"),
                &first(rec, &format!("dynamics.{state}"), n),
                &first(rec, &format!("flatness.{reference}"), n),
                1e-9,
            );
        }
        // The rotors start at the reference thrust where the propulsion unit can be told so.
        let thrust_ref = rec.column("flatness.thrust_ref").unwrap()[0];
        let declared = system
            .fmu_of("propulsion")
            .is_some_and(|f| f.variable("initial_thrust").is_some());
        let bound = start_value(&report, "propulsion.initial_thrust");
        if declared {
            assert_eq!(bound, Some(thrust_ref), "{name}");
            let thrust = rec.column("propulsion.thrust").unwrap()[0];
            assert!(
                (thrust - thrust_ref).abs() <= 1e-6 * thrust_ref,
                "{name}: thrust {thrust} N at t0, reference {thrust_ref} N"
            );
        } else {
            assert_eq!(bound, None, "{name}: initial_thrust bound but not declared");
        }
        flown.push(name);
    }
    // 27 mpc_* and 1 feedforward_* scenarios, less the recovery.
    assert!(flown.len() >= 26, "only {flown:?}");
}

/// The Loop and the banked turn start at speed (15 and 12 m/s), the inverted transition belly
/// south: the FMUs' default hover is not their reference, the start is.
#[test]
fn scenarios_that_do_not_start_in_the_default_hover_start_at_speed() {
    if !fmus_built() {
        return;
    }
    for (name, speed) in [("mpc_loop_ideal", 15.0), ("mpc_banked_turn_ideal", 12.0)] {
        let report = fly_briefly(&scenarios_dir().join(format!("{name}.toml")), vec![]);
        let rec = &report.run.as_ref().unwrap().recording;
        let v = Vector3::from_column_slice(&first(rec, "dynamics.velocity", 3));
        assert!(
            (v.norm() - speed).abs() < 1e-9,
            "{name}: |v0| = {}",
            v.norm()
        );
    }
    let report = fly_briefly(
        &scenarios_dir().join("mpc_inverted_transition_ideal.toml"),
        vec![],
    );
    let rec = &report.run.as_ref().unwrap().recording;
    let q = first(rec, "dynamics.attitude", 4);
    let q = UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]));
    // Body z (the belly) points south, the nose up.
    assert!((q * Vector3::z() - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-9);
    assert!((q * Vector3::x() - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-9);
}

#[test]
fn offset_start_is_applied_to_the_reference() {
    if !fmus_built() {
        return;
    }
    let report = fly_briefly(
        &scenarios_dir().join("mpc_recovery_hover_ideal.toml"),
        vec![],
    );
    let rec = &report.run.as_ref().unwrap().recording;
    let p_ref = first(rec, "flatness.position_ref", 3);
    let want: Vec<f64> = p_ref
        .iter()
        .zip([0.6, 0.0, -0.8])
        .map(|(p, d)| p + d)
        .collect();
    assert_close("position", &first(rec, "dynamics.position", 3), &want, 1e-9);
    assert_close("position", &want, &[0.6, 0.0, -50.8], 1e-9);
    // The hover attitude pitched a further 20° about y_b: (cos 55°, 0, sin 55°, 0).
    let (c, s) = (55f64.to_radians().cos(), 55f64.to_radians().sin());
    assert_same_attitude(
        "attitude",
        &first(rec, "dynamics.attitude", 4),
        &[c, 0.0, s, 0.0],
        1e-9,
    );
    for (state, reference, n) in [STATES[1], STATES[3]] {
        assert_close(
            state,
            &first(rec, &format!("dynamics.{state}"), n),
            &first(rec, &format!("flatness.{reference}"), n),
            1e-9,
        );
    }
}

/// A scenario file in a temporary directory, with the system given by absolute path.
fn temp_scenario(dir: &Path, base: &str, extra: &str) -> PathBuf {
    let s = Scenario::load(scenarios_dir().join(format!("{base}.toml"))).unwrap();
    let text = std::fs::read_to_string(scenarios_dir().join(format!("{base}.toml"))).unwrap();
    let system = s.system_path().canonicalize().unwrap();
    let text = text.replace(
        &format!("system = \"{}\"", s.system.display()),
        &format!("system = \"{}\"", system.display()),
    );
    let text = match text.split_once("[parameters]") {
        Some((head, tail)) => format!("{head}{extra}\n[parameters]{tail}"),
        None => format!("{text}\n{extra}\n"),
    };
    let path = dir.join(format!("{base}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn explicit_start_values_win_over_the_reference() {
    if !fmus_built() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = temp_scenario(dir.path(), "mpc_banked_turn_ideal", "");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "[parameters]\n",
        "[parameters]\n\"dynamics.position[1]\" = 3.0\n\"dynamics.velocity[2]\" = 0.5\n",
    );
    std::fs::write(&path, text).unwrap();
    let set = vec![("dynamics.position[2]".to_owned(), Value::Real(-2.0))];
    let report = fly_briefly(&path, set);
    let rec = &report.run.as_ref().unwrap().recording;
    let p = first(rec, "dynamics.position", 3);
    let p_ref = first(rec, "flatness.position_ref", 3);
    let v = first(rec, "dynamics.velocity", 3);
    let v_ref = first(rec, "flatness.velocity_ref", 3);
    // [parameters] and --set win where they speak; the reference gives the rest.
    assert_close("position", &p, &[3.0, -2.0, p_ref[2]], 1e-12);
    assert_close("velocity", &v, &[v_ref[0], 0.5, v_ref[2]], 1e-12);
    assert!((v_ref[0] - 12.0).abs() < 1e-9);
    assert_same_attitude(
        "attitude",
        &first(rec, "dynamics.attitude", 4),
        &first(rec, "flatness.attitude_ref", 4),
        1e-9,
    );
}

#[test]
fn from_defaults_leaves_the_fmus_start_values() {
    if !fmus_built() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = temp_scenario(
        dir.path(),
        "mpc_banked_turn_ideal",
        "[start]\nfrom = \"defaults\"\n",
    );
    let report = fly_briefly(&path, vec![]);
    assert!(
        !report
            .summary
            .start_values
            .iter()
            .any(|(k, _)| k.starts_with("dynamics.") || k == "propulsion.initial_thrust")
    );
    let rec = &report.run.as_ref().unwrap().recording;
    // The dynamics FMU's defaults: hover 50 m above the origin, at rest.
    assert_close(
        "position",
        &first(rec, "dynamics.position", 3),
        &[0.0, 0.0, -50.0],
        0.0,
    );
    assert_close(
        "velocity",
        &first(rec, "dynamics.velocity", 3),
        &[0.0; 3],
        0.0,
    );
}

#[test]
fn trim_scenarios_keep_their_trim() {
    if !fmus_built() {
        return;
    }
    for (name, z, speed) in [("hover_trim", -10.0, 0.0), ("level_trim_18ms", -50.0, 18.0)] {
        let path = scenarios_dir().join(format!("{name}.toml"));
        let s = Scenario::load(&path).unwrap();
        let system = System::load(s.system_path()).unwrap();
        assert_eq!(s.start_from(&system), StartFrom::Trim, "{name}");
        let (values, trim) = s.start_values(&system, &[]).unwrap();
        assert!(trim.is_some());
        let get = |k: &str| {
            values
                .iter()
                .rev()
                .find(|(n, _)| n == k)
                .and_then(|(_, v)| v.to_real())
        };
        assert_eq!(get("dynamics.position[3]"), Some(z), "{name}");
        assert!((get("dynamics.velocity[1]").unwrap() - speed).abs() < 1e-9);
    }
}

/// The reference is read from the source unit and whatever drives it, and only those.
#[test]
fn initial_outputs_instantiate_the_source_and_what_drives_it() {
    if !fmus_built() {
        return;
    }
    let mpc = System::load(workspace().join("examples/systems/tailsitter_mpc.ssd")).unwrap();
    let options = Options {
        start_values: vec![(
            "flatness.trajectory_file".into(),
            Value::String("loop.json".into()),
        )],
        ..Default::default()
    };
    let out = vtol::master::initial_outputs(&mpc, &options, &["flatness"]).unwrap();
    // flatness reads the surrogate wind of wind_estimator, which the measured state drives:
    // the loop is upstream, and before its first update the estimator gives w̄ = 0.
    assert!(out.keys().any(|k| k.starts_with("wind_estimator.")));
    assert_eq!(out["wind_estimator.surrogate_wind[2]"], 0.0);
    assert!((out["flatness.velocity_ref[1]"] - 15.0).abs() < 1e-9);
    assert_eq!(out["flatness.position_ref[3]"], -50.0);
    // In the feedforward system the dynamics are driven by the flatness unit and the air.
    let ff = System::load(workspace().join("examples/systems/tailsitter_feedforward.ssd")).unwrap();
    let out = vtol::master::initial_outputs(&ff, &Options::default(), &["dynamics"]).unwrap();
    for c in ["flatness", "dynamics", "aero", "wind"] {
        assert!(out.keys().any(|k| k.starts_with(&format!("{c}."))), "{c}");
    }
    let err = vtol::master::initial_outputs(&ff, &Options::default(), &["nowhere"]).unwrap_err();
    assert!(err.to_string().contains("'nowhere'"), "{err}");
}

#[test]
fn reference_start_without_a_source_component_is_an_error_naming_it() {
    if !fmus_built() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let path = temp_scenario(dir.path(), "mpc_banked_turn_ideal", "");
    let text = std::fs::read_to_string(&path).unwrap().replace(
        "[parameters]",
        "[start]\nsource = \"planner\"\n\n[parameters]",
    );
    std::fs::write(&path, text).unwrap();
    let s = Scenario::load(&path).unwrap();
    let system = System::load(s.system_path()).unwrap();
    // Unset `from` with no such component falls back to the defaults ...
    assert_eq!(s.start_from(&system), StartFrom::Defaults);
    // ... but asking for the reference of a missing component is an error naming it.
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("[start]\n", "[start]\nfrom = \"reference\"\n");
    std::fs::write(&path, text).unwrap();
    let s = Scenario::load(&path).unwrap();
    let err = s.start_values(&system, &[]).unwrap_err().to_string();
    assert!(
        err.contains("'planner'") && err.contains("[start]"),
        "{err}"
    );
}

// ---- Parsing: no FMUs needed ----

const MINIMAL: &str = r#"
name = "s"
vehicle = "tailsitter"
profile = "ideal"
system = "../systems/tailsitter_mpc.ssd"
"#;

fn parse(extra: &str) -> vtol::Result<Scenario> {
    Scenario::parse(
        &format!("{MINIMAL}{extra}"),
        Path::new("/x/scenarios/s.toml"),
    )
}

fn parse_error(extra: &str) -> String {
    parse(extra).unwrap_err().to_string()
}

#[test]
fn start_table_parses_with_its_defaults() {
    assert!(parse("").unwrap().start.is_none());
    let s = parse("[start]\n").unwrap();
    let st = s.start.unwrap();
    assert_eq!(st.from, None);
    assert_eq!(
        (st.source.as_str(), st.component.as_str()),
        ("flatness", "dynamics")
    );
    assert_eq!(st.propulsion, "propulsion");
    assert_eq!(st.attitude_offset_deg, [0.0; 3]);
    let s = parse(
        "[start]\nfrom = \"reference\"\nposition_offset = [1.0, 2.0, 3.0]\n\
         attitude_offset_deg = [0.0, 20.0, 0.0]\nvelocity_offset = [0.5, 0, 0]\n",
    )
    .unwrap();
    let st = s.start.unwrap();
    assert_eq!(st.from, Some(StartFrom::Reference));
    assert_eq!(st.position_offset, [1.0, 2.0, 3.0]);
    assert_eq!(st.velocity_offset, [0.5, 0.0, 0.0]);
}

#[test]
fn malformed_start_table_is_an_error_naming_the_key() {
    let cases: [(&str, &[&str]); 9] = [
        (
            "[start]\npositon_offset = [1.0, 0.0, 0.0]\n",
            &["positon_offset"],
        ),
        (
            "[start]\nposition_offset = [1.0, 0.0]\n",
            &["position_offset"],
        ),
        (
            "[start]\nattitude_offset_deg = 20.0\n",
            &["attitude_offset_deg"],
        ),
        ("[start]\nfrom = \"sideways\"\n", &["from", "sideways"]),
        (
            "[start]\nvelocity_offset = [nan, 0.0, 0.0]\n",
            &["velocity_offset", "finite"],
        ),
        ("[start]\nfrom = \"trim\"\n", &["from", "[trim]"]),
        (
            "[start]\nfrom = \"reference\"\n[trim]\nkind = \"hover\"\n",
            &["reference", "[trim]"],
        ),
        (
            "[start]\nposition_offset = [1.0, 0.0, 0.0]\n[trim]\nkind = \"hover\"\n",
            &["position_offset", "reference"],
        ),
        (
            "[start]\nfrom = \"defaults\"\nangular_velocity_offset = [0.0, 0.1, 0.0]\n",
            &["angular_velocity_offset", "reference"],
        ),
    ];
    for (extra, words) in cases {
        let e = parse_error(extra);
        assert!(e.contains("s.toml"), "no file in: {e}");
        for w in words {
            assert!(e.contains(w), "'{w}' not in: {e}\n(for {extra:?})");
        }
    }
}

#[test]
fn an_attitude_offset_rotates_about_the_reference_body_axes() {
    use vtol::scenario::{ReferenceState, StartSpec};
    // Hover, belly north: nose up, body z north.
    let h = std::f64::consts::FRAC_PI_4;
    let hover = ReferenceState {
        position: Vector3::new(0.0, 0.0, -50.0),
        velocity: Vector3::zeros(),
        attitude: [h.cos(), 0.0, h.sin(), 0.0],
        angular_velocity: Vector3::zeros(),
    };
    let spec = StartSpec {
        attitude_offset_deg: [0.0, 0.0, 30.0],
        position_offset: [0.0, 1.0, 0.0],
        ..Default::default()
    };
    let s = hover.offset_by(&spec);
    let [w, x, y, z] = s.attitude;
    let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
    // A yaw offset turns about the body z axis (north here): the belly stays north and the
    // nose tilts 30° from up towards body y (east).
    assert!((q * Vector3::z() - Vector3::x()).norm() < 1e-12);
    let nose = q * Vector3::x();
    assert!((nose.z + 30f64.to_radians().cos()).abs() < 1e-12, "{nose}");
    assert!((nose.y - 30f64.to_radians().sin()).abs() < 1e-12, "{nose}");
    assert_eq!(s.position, Vector3::new(0.0, 1.0, -50.0));
    // No offset: passed through bit for bit.
    assert_eq!(hover.offset_by(&StartSpec::default()), hover);
    let values = hover.start_values("dynamics");
    assert_eq!(values.len(), 13);
    assert_eq!(
        values[2],
        ("dynamics.position[3]".into(), Value::Real(-50.0))
    );
    assert_eq!(values[6].0, "dynamics.attitude[1]");
}
