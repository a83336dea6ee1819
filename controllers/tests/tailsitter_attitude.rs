//! The baselines' attitude loop: set-points in the tail-sitter's angles and the P law on SO(3).

use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::FRAC_PI_2;
use vtol_controllers::tailsitter::attitude::{
    AttitudeLoop, attitude_error, attitude_from_thrust_axis, pitch_of, tailsitter_attitude,
};

fn close(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64) {
    assert!((a - b).norm() < tol, "{a:?} vs {b:?}");
}

#[test]
fn hover_points_the_nose_up_and_the_belly_along_the_heading() {
    let psi = 0.7;
    let q = tailsitter_attitude(psi, FRAC_PI_2, 0.0);
    close(&(q * Vector3::x()), &Vector3::new(0.0, 0.0, -1.0), 1e-12);
    close(
        &(q * Vector3::z()),
        &Vector3::new(psi.cos(), psi.sin(), 0.0),
        1e-12,
    );
    assert!((pitch_of(&q) - FRAC_PI_2).abs() < 1e-6);
    // Level flight at 13°: the nose 13° above the heading, the belly down-ish.
    let level = tailsitter_attitude(psi, 13f64.to_radians(), 0.0);
    assert!((pitch_of(&level) - 13f64.to_radians()).abs() < 1e-12);
    let x_b = level * Vector3::x();
    assert!((x_b.y.atan2(x_b.x) - psi).abs() < 1e-12);
}

#[test]
fn a_thrust_axis_gives_the_wings_level_attitude_of_the_same_nose() {
    for (pitch, psi) in [(FRAC_PI_2, 0.3), (0.2, -2.0), (1.1, 3.0), (-0.4, 1.0)] {
        let want = tailsitter_attitude(psi, pitch, 0.0);
        let got = attitude_from_thrust_axis(&(want * Vector3::x() * 7.0), psi);
        assert!(got.angle_to(&want) < 1e-9, "pitch {pitch}, heading {psi}");
    }
    // A tilted hover: the nose leans east of vertical; the belly stays in the vertical plane
    // of the heading (north), so the vehicle does not turn about its thrust axis.
    let axis = Vector3::new(0.0, 0.2, -1.0);
    let q = attitude_from_thrust_axis(&axis, 0.0);
    close(&(q * Vector3::x()), &axis.normalize(), 1e-12);
    assert!((q * Vector3::z()).y.abs() < 1e-12);
}

#[test]
fn the_rate_command_turns_towards_the_setpoint_by_the_gain_and_saturates() {
    let lp = AttitudeLoop {
        gain: Vector3::new(4.0, 5.0, 6.0),
        max_rate: Vector3::repeat(1.0),
    };
    let q = tailsitter_attitude(0.0, 0.3, 0.0);
    // A small pitch error about y_b: ω_y = k_y e.
    let sp = q * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.05);
    close(
        &lp.rate_command(&q, &sp, &Vector3::zeros()),
        &Vector3::new(0.0, 0.25, 0.0),
        1e-12,
    );
    // Feed-forward adds; a large error saturates at max_rate.
    let ff = Vector3::new(0.1, 0.0, -0.2);
    close(&lp.rate_command(&q, &q, &ff), &ff, 1e-15);
    let far = q * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
    close(
        &lp.rate_command(&q, &far, &Vector3::zeros()),
        &Vector3::new(0.0, 0.0, 1.0),
        1e-12,
    );
    // The shorter way round: 350° about x is −10°.
    let e = attitude_error(
        &q,
        &(q * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 350f64.to_radians())),
    );
    close(&e, &Vector3::new(-10f64.to_radians(), 0.0, 0.0), 1e-12);
}

#[test]
fn bad_gains_are_refused_by_name() {
    let mut lp = AttitudeLoop {
        gain: Vector3::repeat(5.0),
        max_rate: Vector3::repeat(3.0),
    };
    assert!(lp.validate().is_ok());
    lp.gain[1] = -1.0;
    let e = lp.validate().unwrap_err();
    assert_eq!(e.field, "attitude_gain[2]");
    lp.gain[1] = 1.0;
    lp.max_rate[2] = f64::NAN;
    assert_eq!(lp.validate().unwrap_err().field, "max_rate[3]");
}
