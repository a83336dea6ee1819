//! `plot.png`: the angles read from the quaternions, the tracking-error series and its labels,
//! and that a plot is drawn for a recorded closed-loop run and for a bare system (no FMUs).

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use nalgebra::{UnitQuaternion, Vector3};
use vtol::Recording;
use vtol::plot::{PlotInput, body_angles, error_label, finite_runs, plot, unwrap_degrees};
use vtol::scenario::Vehicle;
use vtol::summary::{Reference, metrics, position_errors, rms_and_max};

const TOL: f64 = 1e-12;

/// The tail-sitter's hover attitude for a heading: nose `x_b` up, belly `z_b` towards the
/// heading (vtol_models::trim::hover).
fn hover(heading: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), heading)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2)
}

/// Nose north, belly down, then the roll `phi` and pitch `theta` of the yaw-roll-pitch
/// sequence: `R = R_x(φ) R_y(θ)`.
fn level(theta: f64, phi: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), phi)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), theta)
}

#[test]
fn pitch_is_90_degrees_in_hover_whatever_the_heading() {
    for heading in [0.0, 0.7, -2.0, PI] {
        let a = body_angles(&hover(heading));
        assert!((a.pitch - FRAC_PI_2).abs() < TOL, "{heading}: {a:?}");
        assert!(a.roll.abs() < TOL, "{heading}: {a:?}");
    }
    // The hover trim of the scenarios: q = (cos 45°, 0, sin 45°, 0).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let q = vtol::summary::quaternion(s, 0.0, s, 0.0);
    assert!((body_angles(&q).pitch.to_degrees() - 90.0).abs() < 1e-9);
}

#[test]
fn pitch_and_roll_of_level_and_inverted_flight() {
    // Level flight at 18 m/s is pitched 13° (Lu et al. Fig. 15).
    let a = body_angles(&level(13f64.to_radians(), 0.0));
    assert!((a.pitch.to_degrees() - 13.0).abs() < 1e-9, "{a:?}");
    assert!(a.roll.abs() < TOL);
    // Right wing down is positive roll, and the pitch stays the nose's angle in its plane.
    let a = body_angles(&level(13f64.to_radians(), 20f64.to_radians()));
    assert!((a.roll.to_degrees() - 20.0).abs() < 1e-9, "{a:?}");
    assert!((a.pitch.to_degrees() - 13.0).abs() < 1e-9, "{a:?}");
    let right_wing_down = (level(0.0, 0.3) * Vector3::y()).z;
    assert!(right_wing_down > 0.0);
    // Inverted level flight: hovering belly south, pitched on past the vertical until the
    // nose is 34° above the horizon towards the north, belly up: 146° (Lu et al. Fig. 15,
    // phase VI).
    let inverted =
        hover(PI) * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 56f64.to_radians());
    let a = body_angles(&inverted);
    assert!((a.pitch.to_degrees() - 146.0).abs() < 1e-9, "{a:?}");
    let nose = inverted * Vector3::x();
    assert!(
        ((-nose.z).asin().to_degrees() - 34.0).abs() < 1e-9,
        "nose: {nose:?}"
    );
    assert!(
        nose.x > 0.0 && (inverted * Vector3::z()).z < 0.0,
        "north, belly up"
    );
    assert!(a.roll.abs() < TOL);
}

#[test]
fn tilt_is_the_angle_of_body_z_from_up() {
    // The annular wing hovers with k_B (body z) up: a half turn about north.
    let hover = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI);
    assert!(body_angles(&hover).tilt.abs() < 1e-7);
    for deg in [10.0, 45.0, 82.0, 120.0] {
        let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), f64::to_radians(deg)) * hover;
        let k_b = q * Vector3::z();
        let expected = (-k_b.z).acos().to_degrees();
        assert!(
            (body_angles(&q).tilt.to_degrees() - deg).abs() < 1e-9,
            "{deg}"
        );
        assert!((expected - deg).abs() < 1e-9);
    }
    // Turning about the vertical (twist) leaves it.
    let twisted = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.5)
        * hover;
    assert!((body_angles(&twisted).tilt - 0.5).abs() < 1e-12);
}

#[test]
fn a_loop_reads_as_a_continuous_pitch() {
    let mut pitch: Vec<f64> = (0..=72)
        .map(|k| {
            let q = level(f64::from(k) * 5f64.to_radians(), 0.0);
            body_angles(&q).pitch.to_degrees()
        })
        .collect();
    assert!(
        pitch.iter().any(|&p| p < -90.0),
        "wrapped before unwrapping"
    );
    unwrap_degrees(&mut pitch);
    for (k, p) in pitch.iter().enumerate() {
        assert!((p - 5.0 * k as f64).abs() < 1e-9, "{k}: {p}");
    }
    let mut gappy = vec![170.0, f64::NAN, -175.0, -170.0];
    unwrap_degrees(&mut gappy);
    assert_eq!(gappy[2], 185.0);
    assert_eq!(gappy[3], 190.0);
}

#[test]
fn error_labels_switch_to_metres_for_a_diverged_flight() {
    assert_eq!(error_label(0.0911, 0.3432), "RMS 9.11 cm, max 34.32 cm");
    assert_eq!(error_label(0.0048, 0.0159), "RMS 0.48 cm, max 1.59 cm");
    assert_eq!(error_label(195.727, 510.719), "RMS 195.73 m, max 510.72 m");
    assert_eq!(error_label(0.3031, 1.1775), "RMS 0.30 m, max 1.18 m");
}

#[test]
fn gaps_split_a_line() {
    let points = [
        (0.0, 1.0),
        (1.0, f64::NAN),
        (2.0, 2.0),
        (3.0, 3.0),
        (4.0, f64::INFINITY),
    ];
    let runs = finite_runs(&points);
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[0], &[(0.0, 1.0)]);
    assert_eq!(runs[1], &[(2.0, 2.0), (3.0, 3.0)]);
}

/// Column names of a recorded closed loop: vehicle, reference source, aero, MPC, rate loop.
fn closed_loop_names() -> Vec<String> {
    let mut n = Vec::new();
    let mut v = |base: &str, k: usize| {
        for i in 1..=k {
            n.push(format!("{base}[{i}]"));
        }
    };
    v("flatness.position_ref", 3);
    v("flatness.velocity_ref", 3);
    v("flatness.attitude_ref", 4);
    v("dynamics.position", 3);
    v("dynamics.velocity", 3);
    v("dynamics.attitude", 4);
    v("dynamics.angular_velocity", 3);
    v("rate_controller.motor_command", 4);
    n.extend(
        [
            "flatness.angle_of_attack_ref",
            "flatness.thrust_accel_ref",
            "mpc.thrust_accel_cmd",
            "rate_controller.saturated",
            "propulsion.thrust",
            "aero.airspeed",
            "aero.angle_of_attack",
            "aero.sideslip",
        ]
        .map(String::from),
    );
    n
}

/// Level flight north at 10 m/s with a known error: 3 cm east, 4 cm down (5 cm) from t = 1 s.
fn closed_loop_recording() -> Recording {
    let mut rec = Recording::new(closed_loop_names());
    let q = level(0.2, 0.0);
    let w = [q.w, q.i, q.j, q.k];
    for k in 0..=200 {
        let t = f64::from(k) * 0.01;
        let p_ref = [10.0 * t, 0.0, -50.0];
        let off = if k >= 100 {
            [0.0, 0.03, 0.04]
        } else {
            [0.0; 3]
        };
        let p = [p_ref[0], off[1], -50.0 + off[2]];
        let mut row = Vec::new();
        row.extend(p_ref);
        row.extend([10.0, 0.0, 0.0]);
        row.extend(w);
        row.extend(p);
        row.extend([10.0, 0.0, 0.0]);
        row.extend(w);
        row.extend([0.0, 0.01 * t, 0.0]);
        row.extend([0.3, 0.35, 0.3, 1.0]);
        row.extend([0.2, 3.0, 3.1, 1.0, 7.2, 10.0, 0.2, 0.01]);
        rec.push(t, &row);
    }
    rec
}

#[test]
fn tracking_error_series_rms_and_max() {
    let rec = closed_loop_recording();
    let reference = Reference::recorded("dynamics", "flatness");
    let e = position_errors(&rec, &reference).unwrap();
    assert_eq!(e.len(), 201);
    assert!(e[50].norm() < TOL);
    assert!((e[150] - Vector3::new(0.0, 0.03, 0.04)).norm() < TOL);
    let (rms, max) = rms_and_max(&e);
    // 101 of 201 rows are 5 cm off.
    let expected = (101.0 * 0.05f64.powi(2) / 201.0).sqrt();
    assert!((rms - expected).abs() < 1e-12, "{rms} vs {expected}");
    assert!((max - 0.05).abs() < 1e-12);
    // The summary's figures are the same numbers the plot writes on its error panel.
    let m = metrics(&rec, &reference).unwrap();
    assert_eq!(m.position_rms_m, Some(rms));
    assert_eq!(m.position_max_m, Some(max));
    assert!((m.altitude_error_max_m.unwrap() - 0.04).abs() < 1e-12);
    assert_eq!(error_label(rms, max), "RMS 3.54 cm, max 5.00 cm");
    // A diverged sample makes the RMS non-finite, never small.
    let (rms, _) = rms_and_max(&[Vector3::zeros(), Vector3::new(f64::NAN, 0.0, 0.0)]);
    assert!(!rms.is_finite());
}

/// Width and height from a PNG's IHDR chunk.
fn png_size(path: &Path) -> (u32, u32) {
    let png = std::fs::read(path).unwrap();
    assert_eq!(
        &png[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} is not a PNG",
        path.display()
    );
    let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn a_recorded_closed_loop_run_is_plotted_with_every_panel() {
    let dir = tempfile::tempdir().unwrap();
    // Through the CSV, as a recorded run is read back.
    let csv = dir.path().join("results.csv");
    closed_loop_recording().write_csv(&csv).unwrap();
    let rec = Recording::read_csv(&csv).unwrap();
    let reference = Reference::recorded("dynamics", "flatness");
    let asked = std::cell::RefCell::new(Vec::new());
    let parameter = |name: &str| {
        asked.borrow_mut().push(name.to_owned());
        match name {
            "mpc.thrust_accel_min" => Some(0.5),
            "mpc.thrust_accel_max" => Some(22.8),
            "dynamics.mass" => Some(2.4),
            _ => None,
        }
    };
    let path = dir.path().join("plot.png");
    let input = PlotInput {
        title: "level flight",
        airframe: Vehicle::Tailsitter,
        vehicle: Some("dynamics"),
        reference: Some(&reference),
        parameter: &parameter,
    };
    plot(&rec, &path, &input).unwrap();
    // Nine panels: path, error, attitude, aero angles, speed, rates, thrust, motors,
    // velocity: three rows.
    assert_eq!(png_size(&path), (1800, 50 + 3 * 440));
    let asked = asked.into_inner();
    for name in [
        "mpc.thrust_accel_min",
        "mpc.thrust_accel_max",
        "dynamics.mass",
        "rate_controller.hover_throttle",
    ] {
        assert!(
            asked.iter().any(|a| a == name),
            "{name} not looked up: {asked:?}"
        );
    }
}

#[test]
fn a_bare_system_and_an_unknown_one_still_get_a_plot() {
    let dir = tempfile::tempdir().unwrap();
    let none = |_: &str| None;
    // Plant only: no reference, no controller.
    let names: Vec<String> = ["position", "attitude"]
        .iter()
        .flat_map(|b| {
            let k = if *b == "attitude" { 4 } else { 3 };
            (1..=k).map(move |i| format!("dynamics.{b}[{i}]"))
        })
        .collect();
    let mut rec = Recording::new(names);
    for k in 0..10 {
        rec.push(
            f64::from(k),
            &[0.0, 0.0, -10.0 - f64::from(k), 1.0, 0.0, 0.0, 0.0],
        );
    }
    let path = dir.path().join("bare.png");
    let input = PlotInput {
        title: "plant",
        airframe: Vehicle::Tailsitter,
        vehicle: Some("dynamics"),
        reference: None,
        parameter: &none,
    };
    plot(&rec, &path, &input).unwrap();
    // Path, position, attitude: one row.
    assert_eq!(png_size(&path), (1800, 50 + 440));

    let mut other = Recording::new(vec!["tank.level".into(), "tank.flow".into()]);
    other.push(0.0, &[1.0, 0.1]);
    other.push(1.0, &[1.1, 0.1]);
    let path = dir.path().join("other.png");
    let input = PlotInput {
        vehicle: None,
        ..input
    };
    plot(&other, &path, &input).unwrap();
    assert_eq!(png_size(&path), (1800, 50 + 440));
}
