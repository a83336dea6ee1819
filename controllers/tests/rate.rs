//! Tests of the low-level rate controller (Lu et al. §8.1) in closed loop with the rigid body
//! and the four-rotor propulsion: step responses per axis at 400 Hz with the 30 ms motor lag,
//! the thrust map `thr = k_T a_T`, anti-windup, invalid inputs.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{UnitQuaternion, Vector3};
use vtol_controllers::rate::{RateController, RateError, RateParams};
use vtol_models::honghu;
use vtol_models::propulsion::{self, PropulsionParams};
use vtol_models::rigid_body::{BodyWrench, RigidBodyParams, RigidBodyState, rk4_step};
use vtol_models::sensors::{self, SensorParams};

/// Plant sub-steps per controller sample.
const SUB: usize = 10;

struct Sim {
    body: RigidBodyParams,
    prop: PropulsionParams,
    ctrl: RateController,
    x: RigidBodyState,
    speed: [f64; 4],
}

impl Sim {
    /// Hong Hu hovering (nose up), rotors at the hover steady state, controller fresh.
    fn new(params: RateParams, plant: PropulsionParams) -> Self {
        let body = RigidBodyParams {
            mass: honghu::MASS,
            inertia: honghu::inertia(),
            gravity: Vector3::new(0.0, 0.0, honghu::GRAVITY),
        };
        let x = RigidBodyState {
            attitude: UnitQuaternion::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2),
            ..RigidBodyState::default()
        };
        let speed = propulsion::steady_state_speed(&plant, &[honghu::HOVER_THROTTLE; 4]);
        Self {
            body,
            prop: plant,
            ctrl: RateController::new(params).unwrap(),
            x,
            speed,
        }
    }

    /// One controller sample followed by the plant over the sample period (command held).
    fn sample(&mut self, omega_cmd: &Vector3<f64>, a_t: f64) -> vtol_controllers::rate::RateOutput {
        let out = self.ctrl.update(omega_cmd, a_t, &self.x.angular_velocity);
        let dt = self.ctrl.params().sample_period / SUB as f64;
        for _ in 0..SUB {
            let (thrust, torque) = propulsion::wrench(&self.prop, &self.speed);
            let u = BodyWrench {
                thrust,
                torque,
                ..BodyWrench::default()
            };
            self.x = rk4_step(&self.body, &self.x, &u, dt);
            self.speed = propulsion::step(&self.prop, &self.speed, &out.motor_command, dt);
        }
        out
    }
}

/// Step-response figures of one axis.
#[derive(Debug)]
struct Step {
    rise_time: f64,
    overshoot: f64,
    #[allow(dead_code)] // printed in the test logs
    settling_time: f64,
    final_error: f64,
    max_cross_axis: f64,
}

/// Steps the rate command of `axis` by `amplitude` from hover and records the response.
fn step_response(params: RateParams, plant: PropulsionParams, axis: usize, amplitude: f64) -> Step {
    let mut sim = Sim::new(params, plant);
    let h = params.sample_period;
    let mut cmd = Vector3::zeros();
    cmd[axis] = amplitude;
    let n = (3.0 / h).round() as usize;
    let mut y = Vec::with_capacity(n);
    let mut cross = 0.0_f64;
    for _ in 0..n {
        sim.sample(&cmd, honghu::GRAVITY);
        let w = sim.x.angular_velocity;
        y.push(w[axis] / amplitude);
        for j in (0..3).filter(|&j| j != axis) {
            cross = cross.max(w[j].abs());
        }
    }
    let t = |k: usize| (k + 1) as f64 * h;
    let t10 = y.iter().position(|&v| v >= 0.1).map_or(f64::NAN, t);
    let t90 = y.iter().position(|&v| v >= 0.9).map_or(f64::NAN, t);
    let peak = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let settle = y
        .iter()
        .rposition(|&v| (v - 1.0).abs() > 0.05)
        .map_or(0.0, |k| t(k + 1));
    Step {
        rise_time: t90 - t10,
        overshoot: (peak - 1.0).max(0.0),
        settling_time: settle,
        final_error: (y[n - 1] - 1.0).abs() * amplitude,
        max_cross_axis: cross,
    }
}

#[test]
fn default_gains_are_documented() {
    let p = RateParams::honghu();
    p.validate().unwrap();
    assert_eq!(p.sample_period, 1.0 / 400.0);
    // (c, z, y)·m g with c = k_m/k_f = 0.02149 m.
    for (t, a) in p.max_torque.iter().zip([0.5060, 4.0025, 5.1797]) {
        assert!((t - a).abs() < 1e-4, "{:?}", p.max_torque);
    }
    for (i, kp) in [3.5158, 0.17174, 0.31944].into_iter().enumerate() {
        assert!((p.kp[i] - kp).abs() < 1e-4, "{:?}", p.kp);
        assert!((p.ki[i] - p.kp[i] * 2.5).abs() < 1e-12, "{:?}", p.ki);
        let kd = if i == 0 { 0.0 } else { p.kp[i] * 0.03 };
        assert!((p.kd[i] - kd).abs() < 1e-12, "{:?}", p.kd);
        let b = p.setpoint_weight[i];
        assert!((b - 0.8536).abs() < 1e-4, "{b}");
    }
    assert!((p.d_filter - 0.005).abs() < 1e-15);
}

/// Values the FMU's declared ranges refuse are refused by the library too (the same ranges).
#[test]
fn out_of_range_parameters_are_refused() {
    let bad = |f: &dyn Fn(&mut RateParams)| {
        let mut p = RateParams::honghu();
        f(&mut p);
        RateController::new(p).unwrap_err().to_string()
    };
    let e = bad(&|p| p.propulsion.max_rotor_speed = 5e-324);
    assert!(
        e.contains("max_rotor_speed") && e.contains("[1, 10000]"),
        "{e}"
    );
    let e = bad(&|p| p.hover_throttle = 0.0);
    assert!(e.contains("hover_throttle"), "{e}");
    let e = bad(&|p| p.kp[1] = 1e300);
    assert!(e.contains("kp") && e.contains("[0, 1000]"), "{e}");
    let e = bad(&|p| p.sample_period = 5e-324);
    assert!(e.contains("sample_period"), "{e}");
    let e = bad(&|p| p.max_torque[0] = 0.0);
    assert!(e.contains("max_torque"), "{e}");
}

#[test]
fn thrust_map_gives_hover_throttle() {
    let mut c = RateController::new(RateParams::honghu()).unwrap();
    let out = c.update(&Vector3::zeros(), 9.81, &Vector3::zeros());
    for u in out.motor_command {
        assert!((u - 0.43).abs() < 1e-12, "{:?}", out.motor_command);
    }
    assert!(!out.saturated && !out.input_invalid);
    // thr = k_T a_T is linear: a_T = 6 and 16 m/s² (the planner bounds of Lu et al. §8.2).
    for a in [6.0, 16.0] {
        let out = c.update(&Vector3::zeros(), a, &Vector3::zeros());
        for u in out.motor_command {
            assert!((u - 0.43 * a / 9.81).abs() < 1e-12);
        }
    }
    // Beyond full throttle: clamped, flagged.
    let out = c.update(&Vector3::zeros(), 30.0, &Vector3::zeros());
    assert!(out.saturated && out.motor_command.iter().all(|&u| u == 1.0));
}

/// Prints and checks the step response of each axis to a 1 rad/s command.
#[test]
fn steps_of_one_rad_per_second_track_without_steady_state_error() {
    let params = RateParams::honghu();
    let plant = PropulsionParams::honghu();
    // Bounds per axis (x, y, z). Roll about the thrust axis has only the rotor drag torques,
    // 0.51 N·m → 5.7 rad/s² on J_xx = 0.089: a 1 rad/s step is authority-limited.
    let max_rise = [0.25, 0.15, 0.15];
    let max_overshoot = [0.05, 0.10, 0.10];
    for axis in 0..3 {
        let s = step_response(params, plant, axis, 1.0);
        println!("axis {axis}: {s:?}");
        assert!(s.rise_time < max_rise[axis], "axis {axis}: {s:?}");
        assert!(s.overshoot < max_overshoot[axis], "axis {axis}: {s:?}");
        assert!(s.final_error < 1e-3, "axis {axis}: {s:?}");
        assert!(s.max_cross_axis < 0.02, "axis {axis}: {s:?}");
    }
}

/// Small steps stay linear: the crossover of the design shows as the rise time.
#[test]
fn small_steps_show_the_design_bandwidth() {
    let params = RateParams::honghu();
    let plant = PropulsionParams::honghu();
    for axis in 0..3 {
        let s = step_response(params, plant, axis, 0.05);
        println!("axis {axis} (0.05 rad/s): {s:?}");
        // First-order-like loop at ω_c = 20 rad/s: 10–90 % in ≈ 2.2/ω_c = 0.11 s.
        assert!(
            s.rise_time > 0.06 && s.rise_time < 0.16,
            "axis {axis}: {s:?}"
        );
        assert!(s.overshoot < 0.10, "axis {axis}: {s:?}");
        assert!(s.final_error < 1e-4, "axis {axis}: {s:?}");
    }
}

/// The ideal profile (5 ms motor, 1 kHz): with the nominal gains (designed for 30 ms) the
/// loop stays stable and tracks; with its own gains it meets the design.
#[test]
fn ideal_profile_is_stable_and_fast() {
    let plant = PropulsionParams {
        time_constant: honghu::MOTOR_TIME_CONSTANT_IDEAL,
        ..PropulsionParams::honghu()
    };
    let mismatched = RateParams {
        sample_period: honghu::RATE_LOOP_PERIOD_IDEAL,
        ..RateParams::honghu()
    };
    for (name, params, max_rise) in [
        ("nominal gains", mismatched, 0.2),
        ("ideal gains", RateParams::honghu_ideal(), 0.15),
    ] {
        for axis in 0..3 {
            let s = step_response(params, plant, axis, 0.05);
            println!("ideal plant, {name}, axis {axis}: {s:?}");
            assert!(
                s.rise_time < max_rise && s.overshoot < 0.10,
                "{name} {axis}: {s:?}"
            );
            assert!(s.final_error < 1e-4, "{name} {axis}: {s:?}");
        }
    }
}

#[test]
fn anti_windup_recovers_without_long_overshoot() {
    let params = RateParams::honghu();
    let plant = PropulsionParams::honghu();
    let h = params.sample_period;
    // Steps that saturate the torque for a long time: roll 2 rad/s (drag-torque authority
    // only) and pitch 15 rad/s (the normalized torque clamps beyond 5.8 rad/s of error).
    for (axis, amplitude) in [(0, 2.0), (1, 15.0)] {
        let mut sim = Sim::new(params, plant);
        let mut cmd = Vector3::zeros();
        cmd[axis] = amplitude;
        let mut peak = 0.0_f64;
        let mut sat_samples = 0;
        let mut settled = 0.0;
        for k in 0..(3.0 / h) as usize {
            let out = sim.sample(&cmd, honghu::GRAVITY);
            sat_samples += out.saturated as usize;
            let w = sim.x.angular_velocity[axis];
            peak = peak.max(w);
            if (w - amplitude).abs() > 0.05 * amplitude {
                settled = (k + 1) as f64 * h;
            }
        }
        println!(
            "axis {axis} step {amplitude} rad/s: {sat_samples} saturated samples, overshoot {:.4}, \
             5 % settling {settled:.4} s",
            peak / amplitude - 1.0
        );
        assert!(sat_samples > 20, "the step should saturate");
        assert!(peak < amplitude * 1.05, "axis {axis}: peak {peak}");
        assert!(settled < 0.6, "axis {axis}: settling {settled}");
        assert!(sim.ctrl.state.integral.iter().all(|i| i.abs() <= 0.3));
        assert!((sim.x.angular_velocity[axis] - amplitude).abs() < 1e-3);
    }

    // Roll held against an impossible command for 1 s, then released to zero: the integrator
    // must not have wound up, so the rate returns to zero without a long reversed excursion.
    let mut sim = Sim::new(params, plant);
    for _ in 0..(1.0 / h) as usize {
        sim.sample(&Vector3::new(5.0, 0.0, 0.0), honghu::GRAVITY);
    }
    let i_roll = sim.ctrl.state.integral[0];
    assert!(i_roll.abs() <= 0.3 + 1e-12, "{i_roll}");
    let w0 = sim.x.angular_velocity.x;
    let mut undershoot = 0.0_f64;
    let mut t_back = f64::NAN;
    for k in 0..(3.0 / h) as usize {
        sim.sample(&Vector3::zeros(), honghu::GRAVITY);
        let w = sim.x.angular_velocity.x;
        undershoot = undershoot.min(w);
        if t_back.is_nan() && w.abs() < 0.05 * w0 {
            t_back = (k + 1) as f64 * h;
        }
    }
    println!(
        "roll release from {w0} rad/s: back within 5 % after {t_back} s, undershoot {undershoot}"
    );
    assert!(t_back < 1.5, "{t_back}");
    assert!(undershoot > -0.10 * w0, "{undershoot}");
    assert!(sim.x.angular_velocity.x.abs() < 1e-3);
}

/// All three axes at once (Coriolis coupling `ω × Jω` left to the integrators, as in the
/// paper) with the nominal gyro noise of `vtol_models::sensors` (0.5 °/s).
#[test]
fn coupled_steps_with_sensor_noise() {
    let params = RateParams::honghu();
    let mut sim = Sim::new(params, PropulsionParams::honghu());
    let noise = SensorParams::nominal(5);
    let cmd = Vector3::new(0.5, 1.0, -1.0);
    let h = params.sample_period;
    let n = (3.0 / h) as usize;
    let (mut sum, mut sq, mut count) = (Vector3::zeros(), Vector3::zeros(), 0.0);
    let mut max_command_jitter = 0.0_f64;
    let mut previous: Option<[f64; 4]> = None;
    for k in 0..n {
        let measured = sensors::measure(&noise, k as u64, &sim.x);
        let out = sim
            .ctrl
            .update(&cmd, honghu::GRAVITY, &measured.angular_velocity);
        assert!(out.motor_command.iter().all(|u| u.is_finite()));
        let dt = h / SUB as f64;
        for _ in 0..SUB {
            let (thrust, torque) = propulsion::wrench(&sim.prop, &sim.speed);
            let u = BodyWrench {
                thrust,
                torque,
                ..BodyWrench::default()
            };
            sim.x = rk4_step(&sim.body, &sim.x, &u, dt);
            sim.speed = propulsion::step(&sim.prop, &sim.speed, &out.motor_command, dt);
        }
        if k as f64 * h > 1.5 {
            let e = sim.x.angular_velocity - cmd;
            sum += e;
            sq += e.component_mul(&e);
            count += 1.0;
            if let Some(prev) = previous {
                for (a, b) in out.motor_command.iter().zip(prev) {
                    max_command_jitter = max_command_jitter.max((a - b).abs());
                }
            }
            previous = Some(out.motor_command);
        }
    }
    let mean = sum / count;
    let rms = (sq / count).map(f64::sqrt);
    println!(
        "coupled + noise: mean error {mean}, rms {rms}, max Δu per sample {max_command_jitter}"
    );
    assert!(mean.amax() < 2e-3, "{mean}");
    assert!(rms.amax() < 0.01, "{rms}");
    // Mostly the roll P term on the gyro noise (k_p,x = 3.5); the motor lag filters it.
    assert!(max_command_jitter < 0.1, "{max_command_jitter}");
}

#[test]
fn invalid_input_holds_the_last_output() {
    let mut c = RateController::new(RateParams::honghu()).unwrap();
    // Before any valid sample the held output is "motors off".
    let out = c.update(&Vector3::zeros(), 9.81, &Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(out.input_invalid && out.motor_command == [0.0; 4]);
    let good = c.update(
        &Vector3::new(0.2, -0.1, 0.3),
        9.81,
        &Vector3::new(0.1, 0.0, 0.0),
    );
    assert!(!good.input_invalid);
    let state = c.state;
    for (cmd, a, meas) in [
        (Vector3::zeros(), 9.81, Vector3::new(0.0, f64::NAN, 0.0)),
        (
            Vector3::new(f64::INFINITY, 0.0, 0.0),
            9.81,
            Vector3::zeros(),
        ),
        (Vector3::zeros(), f64::NAN, Vector3::zeros()),
    ] {
        let out = c.update(&cmd, a, &meas);
        assert!(out.input_invalid);
        assert_eq!(out.motor_command, good.motor_command);
        assert_eq!(out.torque_cmd, good.torque_cmd);
        assert!(out.motor_command.iter().all(|u| u.is_finite()));
        assert_eq!(c.state, state, "state untouched");
    }
    // Recovers on the next valid sample.
    let out = c.update(&Vector3::zeros(), 9.81, &Vector3::zeros());
    assert!(!out.input_invalid);
    c.reset();
    assert_eq!(c.state.integral, [0.0; 3]);
}

#[test]
fn validate_names_the_bad_field() {
    let field = |p: RateParams| match RateController::new(p) {
        Err(RateError::InvalidParameter { field, .. }) => field.to_string(),
        Err(RateError::Propulsion(e)) => format!("propulsion: {e}"),
        Ok(_) => "ok".into(),
    };
    let p = RateParams::honghu();
    assert_eq!(field(p), "ok");
    assert_eq!(
        field(RateParams {
            sample_period: 0.0,
            ..p
        }),
        "sample_period"
    );
    assert_eq!(
        field(RateParams {
            kp: [0.1, f64::NAN, 0.1],
            ..p
        }),
        "kp"
    );
    assert_eq!(
        field(RateParams {
            ki: [-1.0, 0.0, 0.0],
            ..p
        }),
        "ki"
    );
    assert_eq!(
        field(RateParams {
            kd: [0.0, 0.0, f64::INFINITY],
            ..p
        }),
        "kd"
    );
    assert_eq!(
        field(RateParams {
            d_filter: -0.01,
            ..p
        }),
        "d_filter"
    );
    assert_eq!(
        field(RateParams {
            integrator_limit: [0.3, -0.3, 0.3],
            ..p
        }),
        "integrator_limit"
    );
    assert_eq!(
        field(RateParams {
            max_torque: [0.5, 0.0, 5.0],
            ..p
        }),
        "max_torque"
    );
    assert_eq!(
        field(RateParams {
            hover_throttle: 1.2,
            ..p
        }),
        "hover_throttle"
    );
    let mut bad = p;
    bad.propulsion.time_constant = 0.0;
    assert!(field(bad).starts_with("propulsion:") && field(bad).contains("time_constant"));
}
