//! Scenario files, start values, trim and the metrics, without FMUs.

use std::path::{Path, PathBuf};

use nalgebra::{UnitQuaternion, Vector3};
use vtol::Recording;
use vtol::master::{Algorithm, time_grid};
use vtol::scenario::{
    Profile, ReferenceKind, Scenario, TrimKind, TrimSpec, Vehicle, compute_trim, quaternion_wxyz,
    trim_start_values,
};
use vtol::summary::{Reference, attitude_error, metrics, sideslip_rms_deg};
use vtol::value::{Value, parse_assignment};

fn examples() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn parse(text: &str) -> vtol::Result<Scenario> {
    Scenario::parse(text, Path::new("/x/scenarios/s.toml"))
}

const MINIMAL: &str = r#"
name = "s"
vehicle = "tailsitter"
profile = "nominal"
system = "../systems/plant.ssd"
"#;

#[test]
fn shipped_scenarios_parse() {
    let level = Scenario::load(examples().join("scenarios/level_trim_18ms.toml")).unwrap();
    assert_eq!(level.name, "level_trim_18ms");
    assert_eq!(level.vehicle, Vehicle::Tailsitter);
    assert_eq!(level.profile, Profile::Ideal);
    assert_eq!(level.stop_time, Some(2.0));
    assert_eq!(level.step, Some(0.001));
    assert_eq!(level.algorithm, Some(Algorithm::GaussSeidel));
    let t = level.trim.as_ref().unwrap();
    assert_eq!(t.kind, TrimKind::Level);
    assert_eq!(t.airspeed, 18.0);
    assert_eq!(t.altitude, 50.0);
    assert_eq!(t.component, "dynamics");
    assert_eq!(level.reference.as_ref().unwrap().kind, ReferenceKind::Trim);
    assert!(
        level
            .system_path()
            .ends_with("systems/tailsitter_plant.ssd")
    );
    assert!(level.system_path().exists());
    assert!(
        level
            .parameter_values()
            .contains(&("wind.mean_wind[1]".into(), Value::Real(0.0)))
    );

    let hover = Scenario::load(examples().join("scenarios/hover_trim.toml")).unwrap();
    assert_eq!(hover.trim.as_ref().unwrap().kind, TrimKind::Hover);
    assert!(hover.system_path().exists());
}

#[test]
fn minimal_scenario_and_defaults() {
    let s = parse(MINIMAL).unwrap();
    assert_eq!(s.profile, Profile::Nominal);
    assert!(s.trim.is_none() && s.reference.is_none() && s.stop_time.is_none());
    assert_eq!(
        s.system_path(),
        Path::new("/x/scenarios/../systems/plant.ssd")
    );
    let s = parse(&format!(
        "{MINIMAL}\n[trim]\nkind = \"hover\"\n[reference]\nkind = \"trim\"\n"
    ))
    .unwrap();
    assert_eq!(s.trim.unwrap().component, "dynamics");
    assert_eq!(s.reference.unwrap().component, "dynamics");
}

#[test]
fn parameter_types() {
    let s = parse(&format!(
        "{MINIMAL}\n[parameters]\n\"a.x\" = 1.5\n\"a.n\" = 3\n\"a.b\" = true\n\"a.f\" = \"t.csv\"\n"
    ))
    .unwrap();
    let p = s.parameter_values();
    assert!(p.contains(&("a.x".into(), Value::Real(1.5))));
    assert!(p.contains(&("a.n".into(), Value::Integer(3))));
    assert!(p.contains(&("a.b".into(), Value::Boolean(true))));
    assert!(p.contains(&("a.f".into(), Value::String("t.csv".into()))));
}

#[test]
fn errors_name_the_file_and_the_problem() {
    let check = |text: &str, needle: &str| {
        let e = parse(text).unwrap_err().to_string();
        assert!(e.contains("s.toml"), "no file name: {e}");
        assert!(e.contains(needle), "'{needle}' not in: {e}");
    };
    check(
        "name = \"s\"\nvehicle = \"tailsitter\"\nprofile = \"ideal\"\n",
        "system",
    );
    check(&MINIMAL.replace("tailsitter", "helicopter"), "helicopter");
    check(&MINIMAL.replace("nominal", "windy"), "windy");
    check(&format!("{MINIMAL}stoptime = 3.0\n"), "stoptime");
    check(&format!("{MINIMAL}step = -1.0\n"), "step");
    check(
        &format!("{MINIMAL}start_time = 2.0\nstop_time = 1.0\n"),
        "before",
    );
    check(
        &format!("{MINIMAL}[parameters]\nmass = 2.0\n"),
        "component.variable",
    );
    check(
        &format!("{MINIMAL}[parameters]\n\"a.v\" = [1, 2]\n"),
        "array",
    );
    check(&format!("{MINIMAL}[trim]\nkind = \"level\"\n"), "airspeed");
    check(
        &format!("{MINIMAL}[trim]\nkind = \"sideways\"\n"),
        "sideways",
    );
    check(
        &format!("{MINIMAL}[reference]\nkind = \"trim\"\n"),
        "[trim]",
    );
    check(
        &format!(
            "{}[trim]\nkind = \"hover\"\n",
            MINIMAL.replace("tailsitter", "annular_wing")
        ),
        "tail-sitter",
    );
    check("name = ", "");
}

#[test]
fn hover_trim_start_values() {
    let spec = TrimSpec {
        kind: TrimKind::Hover,
        airspeed: 0.0,
        heading: 0.0,
        altitude: 10.0,
        component: "dynamics".into(),
    };
    let trim = compute_trim(&spec, 2.4, &Vector3::new(0.0, 0.0, 9.81)).unwrap();
    let values = trim_start_values("dynamics", &trim, &Vector3::new(0.0, 0.0, -10.0));
    let get = |n: &str| {
        values
            .iter()
            .find(|(k, _)| k == n)
            .and_then(|(_, v)| v.to_real())
            .unwrap_or_else(|| panic!("{n} missing"))
    };
    assert!((get("dynamics.thrust") - 2.4 * 9.81).abs() < 1e-12);
    assert_eq!(get("dynamics.position[3]"), -10.0);
    assert_eq!(get("dynamics.velocity[1]"), 0.0);
    // Nose up: x_b along -z (up in NED); the FMU default (0.7071, 0, 0.7071, 0) up to sign.
    let q = [
        get("dynamics.attitude[1]"),
        get("dynamics.attitude[2]"),
        get("dynamics.attitude[3]"),
        get("dynamics.attitude[4]"),
    ];
    let nose = trim.attitude * Vector3::x();
    assert!(
        (nose - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12,
        "{nose}"
    );
    assert!((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0).abs() < 1e-12);
    assert_eq!(values.len(), 14);
}

#[test]
fn level_trim_is_pitched_about_13_degrees() {
    let spec = TrimSpec {
        kind: TrimKind::Level,
        airspeed: 18.0,
        heading: 0.0,
        altitude: 50.0,
        component: "dynamics".into(),
    };
    let trim = compute_trim(&spec, 2.4, &Vector3::new(0.0, 0.0, 9.81)).unwrap();
    assert!((trim.velocity - Vector3::new(18.0, 0.0, 0.0)).norm() < 1e-9);
    let pitch = trim.pitch.to_degrees();
    assert!((8.0..18.0).contains(&pitch), "pitch {pitch}°");
    assert!(trim.thrust > 0.0 && trim.thrust < 2.4 * 9.81);
    // Too slow to trim is an error, reported as such.
    let slow = TrimSpec {
        airspeed: -1.0,
        ..spec
    };
    assert!(compute_trim(&slow, 2.4, &Vector3::new(0.0, 0.0, 9.81)).is_err());
}

#[test]
fn quaternion_order_is_wxyz() {
    let q = UnitQuaternion::from_euler_angles(0.0, 0.3, 0.0);
    let [w, x, y, z] = quaternion_wxyz(&q);
    assert!((w - 0.15f64.cos()).abs() < 1e-15 && (y - 0.15f64.sin()).abs() < 1e-15);
    assert_eq!((x, z), (0.0, 0.0));
}

#[test]
fn assignments_from_the_command_line() {
    assert_eq!(
        parse_assignment("dynamics.mass=2.5").unwrap(),
        ("dynamics.mass".into(), Value::Real(2.5))
    );
    assert_eq!(
        parse_assignment("wind.seed=7").unwrap().1,
        Value::Integer(7)
    );
    assert_eq!(
        parse_assignment("a.on=false").unwrap().1,
        Value::Boolean(false)
    );
    assert_eq!(
        parse_assignment("aero.coefficient_table=my table.csv")
            .unwrap()
            .1,
        Value::String("my table.csv".into())
    );
    assert!(parse_assignment("novalue").is_err());
    assert!(parse_assignment("=3").is_err());
    // Coercion to the FMU's type happens later.
    assert_eq!(Value::Integer(3).to_real(), Some(3.0));
    assert_eq!(Value::Real(3.0).to_integer(), Some(3));
    assert_eq!(Value::Real(3.5).to_integer(), None);
    assert_eq!(Value::Integer(1).to_boolean(), Some(true));
}

#[test]
fn time_grid_has_no_drift() {
    assert_eq!(time_grid(0.0, 2.0, 0.001).0, 2000);
    assert_eq!(time_grid(0.0, 10.0, 0.001).0, 10000);
    let (n, last) = time_grid(0.0, 0.3, 0.1);
    assert_eq!(n, 3);
    assert!((last - 0.1).abs() < 1e-15);
    // Not a multiple: a shorter last step lands on the stop time.
    let (n, last) = time_grid(0.0, 1.0, 0.3);
    assert_eq!(n, 4);
    assert!((last - 0.1).abs() < 1e-12);
    assert_eq!(time_grid(1.0, 1.0, 0.1).0, 0);
}

#[test]
fn metrics_against_a_straight_line() {
    let names = [
        "d.position[1]",
        "d.position[2]",
        "d.position[3]",
        "d.attitude[1]",
        "d.attitude[2]",
        "d.attitude[3]",
        "d.attitude[4]",
        "a.sideslip",
    ];
    let mut rec = Recording::new(names.iter().map(|s| s.to_string()).collect());
    let q_ref = UnitQuaternion::from_euler_angles(0.0, 0.2, 0.0);
    let [w, x, y, z] = quaternion_wxyz(&q_ref);
    // Flying north at 10 m/s, 0.1 m low at the end, attitude exact; sideslip 0.01 rad.
    for i in 0..=10 {
        let t = i as f64 * 0.1;
        let dz = if i == 10 { 0.1 } else { 0.0 };
        rec.push(t, &[10.0 * t, 0.0, -5.0 + dz, w, x, y, z, 0.01]);
    }
    let reference = Reference::line("d", Vector3::new(10.0, 0.0, 0.0), q_ref);
    let m = metrics(&rec, &reference).unwrap();
    assert!((m.position_max_m.unwrap() - 0.1).abs() < 1e-9);
    assert!((m.position_rms_m.unwrap() - (0.01f64 / 11.0).sqrt()).abs() < 1e-9);
    assert!((m.altitude_error_max_m.unwrap() - 0.1).abs() < 1e-9);
    assert!(m.attitude_rms_deg.unwrap() < 1e-6);
    assert!((sideslip_rms_deg(&rec).unwrap() - 0.01f64.to_degrees()).abs() < 1e-9);
    // Geodesic angle: sign-free, and 2·|half angle|.
    let a = UnitQuaternion::from_euler_angles(0.1, 0.0, 0.0);
    assert!((attitude_error(&a, &UnitQuaternion::identity()) - 0.1).abs() < 1e-12);
    let neg = UnitQuaternion::new_unchecked(-*a.quaternion());
    assert!(attitude_error(&a, &neg) < 1e-7);
}

#[test]
fn every_shipped_scenario_states_its_target() {
    let files = vtol::report::scenarios(&examples().join("scenarios")).unwrap();
    assert!(files.len() >= 30, "{} scenarios", files.len());
    for f in files {
        let s = Scenario::load(&f).unwrap();
        // A position-RMS target, the paper's largest error (the aerobatics of Lu §8.4), or the
        // paper's altitude error in a phase (the baselines of Lu §8.3).
        let target = s.target_position_rms_m;
        assert!(
            target.is_some_and(|t| t > 0.0 && t <= 0.5)
                || s.paper_position_max_m.is_some_and(|m| m > 0.0 && m <= 1.5)
                || s.phases
                    .iter()
                    .any(|p| p.paper_altitude_error_max_m.is_some_and(|m| m > 0.0)),
            "{}: target {target:?}",
            f.display()
        );
        // The report links `<name>/plot.png`: the name is the file's.
        assert_eq!(
            Some(s.name.as_str()),
            f.file_stem().and_then(|x| x.to_str())
        );
        // The nominal closed-loop flights are held to the paper's figure, the ideal ones to
        // 3 cm (the recovery's RMS counts its 1 m initial offset).
        if s.name.starts_with("mpc_") && s.profile == Profile::Nominal {
            assert_eq!(target, s.paper_position_rms_m, "{}", s.name);
        }
        if s.name.starts_with("mpc_") && s.name.ends_with("_ideal") && !s.name.contains("recovery")
        {
            assert_eq!(target, Some(0.03), "{}", s.name);
        }
    }
}

#[test]
fn a_target_is_a_positive_distance_with_a_reference() {
    let with = |extra: &str| format!("{MINIMAL}{extra}\n[reference]\nkind = \"initial\"\n");
    let s = parse(&with("target_position_rms_m = 0.03")).unwrap();
    assert_eq!(s.target_position_rms_m, Some(0.03));
    assert_eq!(parse(MINIMAL).unwrap().target_position_rms_m, None);
    let check = |text: &str, needle: &str| {
        let e = parse(text).unwrap_err().to_string();
        assert!(e.contains("s.toml"), "no file name: {e}");
        assert!(e.contains("target_position_rms_m"), "field not named: {e}");
        assert!(e.contains(needle), "'{needle}' not in: {e}");
    };
    check(&with("target_position_rms_m = -0.1"), "positive");
    check(&with("target_position_rms_m = 0.0"), "positive");
    check(&with("target_position_rms_m = nan"), "positive");
    check(&with("target_position_rms_m = \"3 cm\""), "string");
    check(
        &format!("{MINIMAL}target_position_rms_m = 0.03\n"),
        "[reference]",
    );
    // A misspelt key is refused, not ignored.
    let e = parse(&with("target_rms_m = 0.03")).unwrap_err().to_string();
    assert!(e.contains("target_rms_m"), "{e}");
    let e = parse(&with("paper_position_rms_m = -1.0"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("paper_position_rms_m"), "{e}");
}
