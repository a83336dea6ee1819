//! The linear-transition baseline (Lu et al. 2023 §8.3.1, Lyu et al. 2017b) as plain Rust: the
//! pitch ramps and the phase times of its schedule, the sign of its altitude and hover loops,
//! where the final hover holds, and parameters refused by name.

use nalgebra::Vector3;
use std::f64::consts::FRAC_PI_2;
use vtol_controllers::tailsitter::attitude::{pitch_of, tailsitter_attitude};
use vtol_controllers::tailsitter::linear_transition::{
    LinearTransition, LinearTransitionParams, Measurement, Phase,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn params() -> LinearTransitionParams {
    LinearTransitionParams::default()
}

/// At the commanded altitude on the start of the line, at rest, nose `pitch` above the horizon
/// towards north.
fn at(pitch: f64, down: f64) -> Measurement {
    Measurement {
        position: Vector3::new(0.0, 0.0, down),
        velocity: Vector3::zeros(),
        attitude: tailsitter_attitude(0.0, pitch, 0.0),
    }
}

#[test]
fn the_defaults_are_the_timeline_of_the_mpc_flight() {
    // level_18ms.json: hover 2 s, forward 9.84375 s, level 6 s, backward 15.75 s, hover 2 s.
    let s = params().schedule;
    assert_eq!(s.transition_start, 2.0);
    assert_eq!(s.level_start(), 11.84375);
    assert_eq!(s.backward_start(), 17.84375);
    assert_eq!(s.final_hover_start(), 33.59375);
    assert!((s.level_pitch - 13.0 * DEG).abs() < 1e-15);
}

#[test]
fn the_pitch_ramps_hit_their_end_points_and_are_linear_in_between() {
    let s = params().schedule;
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() < 1e-9, "{what}: {a} vs {b}");
    // Forward: 90° at its start, 13° at its end.
    close(s.pitch(0.0), FRAC_PI_2, "hover");
    close(s.pitch(s.transition_start), FRAC_PI_2, "forward start");
    close(s.pitch(s.level_start() - 1e-9), 13.0 * DEG, "forward end");
    close(s.pitch(s.level_start()), 13.0 * DEG, "level start");
    close(s.pitch(s.backward_start() - 1e-9), 13.0 * DEG, "level end");
    // Backward: 13° at its start, 90° at its end.
    close(s.pitch(s.backward_start()), 13.0 * DEG, "backward start");
    close(
        s.pitch(s.final_hover_start() - 1e-9),
        FRAC_PI_2,
        "backward end",
    );
    close(
        s.pitch(s.final_hover_start() + 5.0),
        FRAC_PI_2,
        "final hover",
    );
    // Linear: the same slope at every point of each ramp.
    let slope_fwd = -(77.0 * DEG) / s.ramp_duration;
    let slope_back = 77.0 * DEG / s.ramp_duration_back;
    for k in 1..20 {
        let f = k as f64 / 20.0;
        let t = s.transition_start + f * s.ramp_duration;
        close(
            s.pitch(t),
            FRAC_PI_2 + slope_fwd * (t - s.transition_start),
            "forward line",
        );
        let t = s.backward_start() + f * s.ramp_duration_back;
        close(
            s.pitch(t),
            13.0 * DEG + slope_back * (t - s.backward_start()),
            "backward line",
        );
    }
    close(
        s.pitch(s.transition_start + 0.5 * s.ramp_duration),
        51.5 * DEG,
        "forward midpoint",
    );
}

#[test]
fn the_phases_switch_at_the_stated_times() {
    let s = params().schedule;
    let times = [
        (s.transition_start, Phase::Hover, Phase::Forward),
        (s.level_start(), Phase::Forward, Phase::Level),
        (s.backward_start(), Phase::Level, Phase::Backward),
        (s.final_hover_start(), Phase::Backward, Phase::FinalHover),
    ];
    for (t, before, after) in times {
        assert_eq!(s.phase(t - 1e-9), before, "before {t}");
        assert_eq!(s.phase(t), after, "at {t}");
    }
    // The controller reports the schedule's phase, and commands the scheduled pitch.
    let mut c = LinearTransition::new(params()).unwrap();
    for k in 0..3600 {
        let t = k as f64 * 0.01;
        let cmd = c.step(t, &at(s.pitch(t), -50.0));
        assert_eq!(cmd.phase, s.phase(t), "t = {t}");
        assert!((cmd.pitch_ref - s.pitch(t)).abs() < 1e-12, "t = {t}");
        if cmd.phase.is_wing_borne() {
            assert!(
                (pitch_of(&cmd.attitude_ref) - s.pitch(t)).abs() < 1e-9,
                "t = {t}"
            );
        }
    }
}

#[test]
fn a_shorter_ramp_moves_the_later_phases() {
    let mut p = params();
    p.schedule.ramp_duration = 4.0;
    p.schedule.ramp_duration_back = 3.0;
    let s = p.schedule;
    assert_eq!(s.phase(5.99), Phase::Forward);
    assert_eq!(s.phase(6.0), Phase::Level);
    assert_eq!(s.phase(12.0), Phase::Backward);
    assert_eq!(s.phase(15.0), Phase::FinalHover);
    assert!((s.pitch(4.0) - 51.5 * DEG).abs() < 1e-12);
}

/// The thrust at time `t`, a fresh controller, the vehicle `below` m under the commanded
/// altitude at pitch `pitch`.
fn thrust(t: f64, pitch: f64, below: f64) -> f64 {
    let mut c = LinearTransition::new(params()).unwrap();
    c.step(t, &at(pitch, -50.0 + below)).thrust_accel
}

#[test]
fn the_altitude_loop_adds_thrust_below_the_altitude_and_takes_it_away_above() {
    // Hover, forward transition at 45°, level flight at 13°, backward transition at 60°.
    for (t, pitch) in [
        (1.0, FRAC_PI_2),
        (6.0, 45.0 * DEG),
        (14.0, 30.0 * DEG),
        (25.0, 60.0 * DEG),
    ] {
        let level = thrust(t, pitch, 0.0);
        let low = thrust(t, pitch, 0.5);
        let high = thrust(t, pitch, -0.5);
        assert!(low > level && level > high, "t = {t}: {low} {level} {high}");
        // Wing-borne, the vertical acceleration asked of the nose is g + K_p e: the thrust is
        // that over sin θ (no lift model).
        if t > 2.0 {
            let kp = params().altitude_gains.kp;
            let want = (9.81 + kp * 0.5) / pitch.sin();
            assert!(
                (low - want.min(22.8)).abs() < 1e-9,
                "t = {t}: {low} vs {want}"
            );
        }
    }
    // The climb-rate damping: climbing at the altitude takes thrust away.
    let mut c = LinearTransition::new(params()).unwrap();
    let mut m = at(FRAC_PI_2, -50.0);
    m.velocity.z = -1.0;
    assert!(c.step(0.0, &m).thrust_accel < 9.81);
}

#[test]
fn the_integrator_winds_up_under_a_steady_error_and_stops_at_its_bound() {
    let mut c = LinearTransition::new(params()).unwrap();
    let mut first = None;
    for _ in 0..2000 {
        let cmd = c.step(0.0, &at(FRAC_PI_2, -49.8));
        first.get_or_insert(cmd.thrust_accel);
    }
    assert!(c.altitude_integral() > 0.0);
    assert!(c.altitude_integral() <= params().altitude_gains.integral_limit);
    let cmd = c.step(0.0, &at(FRAC_PI_2, -49.8));
    assert!(cmd.thrust_accel > first.unwrap() + 1.0, "{cmd:?}");
}

#[test]
fn hover_tilts_the_nose_towards_a_position_error_and_the_rate_command_follows() {
    let mut c = LinearTransition::new(params()).unwrap();
    // 2 m south of the set-point: the thrust axis leans north, the nose comes down that way.
    let m = Measurement {
        position: Vector3::new(-2.0, 0.0, -50.0),
        ..at(FRAC_PI_2, -50.0)
    };
    let cmd = c.step(0.0, &m);
    let nose = cmd.attitude_ref * Vector3::x();
    assert!(nose.x > 0.1 && nose.z < -0.8, "{nose}");
    assert!(nose.y.abs() < 1e-12, "{nose}");
    // Pitching the nose towards north is a negative rotation about the right wing y_b.
    assert!(cmd.angular_velocity.y < 0.0, "{:?}", cmd.angular_velocity);
    assert_eq!(cmd.position_ref, Vector3::new(0.0, 0.0, -50.0));
    // The tilt stays within max_tilt however far the error.
    let far = Measurement {
        position: Vector3::new(-500.0, 300.0, -50.0),
        ..m
    };
    let cmd = c.step(0.01, &far);
    let nose = cmd.attitude_ref * Vector3::x();
    assert!((-nose.z).acos() <= params().hover.max_tilt + 1e-9, "{nose}");
}

#[test]
fn wing_borne_the_reference_is_the_line_abreast_and_the_final_hover_holds_where_it_began() {
    let mut c = LinearTransition::new(params()).unwrap();
    let off = Measurement {
        position: Vector3::new(120.0, 4.0, -48.0),
        ..at(13.0 * DEG, -48.0)
    };
    let cmd = c.step(14.0, &off);
    assert_eq!(cmd.phase, Phase::Level);
    assert_eq!(cmd.position_ref, Vector3::new(120.0, 0.0, -50.0));
    // Wings level on the heading: no bank, whatever the drift.
    let want = tailsitter_attitude(0.0, 13.0 * DEG, 0.0);
    assert!(cmd.attitude_ref.angle_to(&want) < 1e-12);
    // The backward transition ends at 33.59375 s with the vehicle at 300 m: it hovers there.
    let arrive = Measurement {
        position: Vector3::new(300.0, 6.0, -49.0),
        ..at(FRAC_PI_2, -49.0)
    };
    let cmd = c.step(33.6, &arrive);
    assert_eq!(cmd.phase, Phase::FinalHover);
    assert_eq!(cmd.position_ref, Vector3::new(300.0, 6.0, -50.0));
    let later = Measurement {
        position: Vector3::new(303.0, 5.0, -50.0),
        ..arrive
    };
    assert_eq!(
        c.step(34.0, &later).position_ref,
        Vector3::new(300.0, 6.0, -50.0)
    );
}

#[test]
fn the_rate_command_brings_the_nose_down_in_the_forward_ramp() {
    let mut c = LinearTransition::new(params()).unwrap();
    // Halfway down the ramp the set-point is 51.5°; a nose still at 90° must pitch down.
    let cmd = c.step(2.0 + 0.5 * 9.84375, &at(FRAC_PI_2 - 1e-6, -50.0));
    assert!(cmd.angular_velocity.y < -1.0, "{:?}", cmd.angular_velocity);
    assert!(cmd.angular_velocity.x.abs() < 1e-6 && cmd.angular_velocity.z.abs() < 1e-6);
}

fn refused(field: &str, edit: impl FnOnce(&mut LinearTransitionParams)) {
    let mut p = params();
    edit(&mut p);
    let err = LinearTransition::new(p).expect_err(field);
    assert_eq!(err.field, field, "{err}");
    assert!(err.to_string().contains(field), "{err}");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    refused("sample_period", |p| p.sample_period = 0.0);
    refused("start_position[2]", |p| p.start_position.y = f64::NAN);
    refused("altitude", |p| p.altitude = f64::INFINITY);
    refused("ramp_duration", |p| p.schedule.ramp_duration = 0.0);
    refused("ramp_duration_back", |p| {
        p.schedule.ramp_duration_back = -1.0
    });
    refused("level_duration", |p| p.schedule.level_duration = -0.5);
    refused("level_pitch", |p| p.schedule.level_pitch = 95.0 * DEG);
    refused("level_pitch", |p| p.schedule.level_pitch = 0.0);
    refused("transition_start", |p| {
        p.schedule.transition_start = f64::NAN
    });
    refused("altitude_kp", |p| p.altitude_gains.kp = -1.0);
    refused("altitude_ki", |p| p.altitude_gains.ki = f64::NAN);
    refused("altitude_kd", |p| p.altitude_gains.kd = 1e9);
    refused("altitude_integral_limit", |p| {
        p.altitude_gains.integral_limit = -1.0
    });
    refused("position_gain", |p| p.hover.position = -0.1);
    refused("max_tilt", |p| p.hover.max_tilt = 90.0 * DEG);
    refused("max_speed", |p| p.hover.max_speed = 0.0);
    refused("attitude_gain[2]", |p| p.attitude.gain.y = -3.0);
    refused("max_rate[3]", |p| p.attitude.max_rate.z = 0.0);
    refused("thrust_accel_max", |p| p.thrust_accel_max = 0.5);
    refused("gravity", |p| p.gravity = 0.0);
    assert!(LinearTransition::new(params()).is_ok());
}
