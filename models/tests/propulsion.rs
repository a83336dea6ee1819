//! Tests of the four-rotor propulsion: hover sizing, wrench signs, mixing round trip and
//! saturation, the motor lag and its exact discretisation, parameter validation.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use vtol_models::honghu;
use vtol_models::propulsion::{
    Mixer, PropulsionError, PropulsionParams, allocation_matrix, derivatives, max_rotor_thrust,
    mix, rotor_thrusts, sanitize_command, steady_state_speed, steady_state_wrench, step,
    torque_authority, wrench, wrench_from_thrusts,
};

fn hh() -> PropulsionParams {
    PropulsionParams::honghu()
}

fn weight() -> f64 {
    honghu::MASS * honghu::GRAVITY
}

#[test]
fn honghu_data_are_as_documented() {
    let p = hh();
    p.validate().unwrap();
    assert!((p.thrust_coefficient - 4.014e-5).abs() < 1e-8);
    assert!((p.torque_coefficient - 8.626e-7).abs() < 1e-10);
    let ratio = p.torque_coefficient / p.thrust_coefficient;
    assert!((ratio - 0.0215).abs() < 1e-4, "{ratio}");
    // Same ratio from the nondimensional APC coefficients: C_P D / (2π C_T).
    let from_coefficients = 0.0453 * honghu::PROPELLER_DIAMETER / (std::f64::consts::TAU * 0.1104);
    assert!(
        (ratio - from_coefficients).abs() < 2e-4,
        "{from_coefficients}"
    );
    assert!((max_rotor_thrust(&p) - 13.688).abs() < 1e-3);
    assert!(
        (p.max_rotor_speed - 583.98).abs() < 0.01,
        "{}",
        p.max_rotor_speed
    );
    let rpm = p.max_rotor_speed * 60.0 / std::f64::consts::TAU;
    assert!((rpm - 5577.0).abs() < 1.0, "{rpm}");
}

#[test]
fn hover_throttle_gives_weight() {
    let p = hh();
    let (t, tau) = steady_state_wrench(&p, &[honghu::HOVER_THROTTLE; 4]);
    assert!((t - weight()).abs() < 1e-9, "{t} vs {}", weight());
    assert!(tau.norm() < 1e-12, "{tau}");
    // Steady-state thrust is linear in throttle.
    for u in [0.0, 0.1, 0.43, 0.77, 1.0] {
        let (t, _) = steady_state_wrench(&p, &[u; 4]);
        assert!(
            (t - 4.0 * u * max_rotor_thrust(&p)).abs() < 1e-9,
            "{u}: {t}"
        );
    }
}

#[test]
fn equal_speeds_give_zero_torque() {
    let p = hh();
    for w in [0.0, 100.0, 383.0, 583.0] {
        let (t, tau) = wrench(&p, &[w; 4]);
        assert!((t - 4.0 * p.thrust_coefficient * w * w).abs() < 1e-9);
        assert!(tau.norm() < 1e-12, "{w}: {tau}");
    }
}

#[test]
fn torque_signs_follow_the_geometry() {
    let p = hh();
    let h = 0.43;
    // +z rotors (0 front-right, 2 front-left) faster: r × T e1 = (0, z T, −y T) → +τ_y.
    let (_, tau) = steady_state_wrench(&p, &[h + 0.1, h, h + 0.1, h]);
    assert!(
        tau.y > 0.1 && tau.x.abs() < 1e-12 && tau.z.abs() < 1e-12,
        "{tau}"
    );
    // +y rotors (0, 3) faster → −τ_z.
    let (_, tau) = steady_state_wrench(&p, &[h + 0.1, h, h, h + 0.1]);
    assert!(
        tau.z < -0.1 && tau.x.abs() < 1e-12 && tau.y.abs() < 1e-12,
        "{tau}"
    );
    // Clockwise rotors (2, 3; spin +1) faster → +τ_x.
    let (_, tau) = steady_state_wrench(&p, &[h, h, h + 0.1, h + 0.1]);
    assert!(
        tau.x > 0.01 && tau.y.abs() < 1e-12 && tau.z.abs() < 1e-12,
        "{tau}"
    );
    // The wrench is the allocation matrix applied to the rotor thrusts at any speed.
    let w = [300.0, 410.0, 520.0, 150.0];
    let (t1, tau1) = wrench(&p, &w);
    let (t2, tau2) = wrench_from_thrusts(&p, &rotor_thrusts(&p, &w));
    assert!((t1 - t2).abs() < 1e-12 && (tau1 - tau2).norm() < 1e-12);
}

#[test]
fn torque_authority_at_hover() {
    let p = hh();
    let a = torque_authority(&p, weight());
    let c = p.torque_coefficient / p.thrust_coefficient;
    let expect = Vector3::new(c, honghu::ROTOR_Z, honghu::ROTOR_Y) * weight();
    assert!((a - expect).norm() < 1e-9, "{a} vs {expect}");
    // Full authority is usable: the mixer meets it without saturating.
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let mut tau = Vector3::zeros();
            tau[axis] = sign * a[axis] * (1.0 - 1e-9);
            let (u, sat) = mix(&p, weight(), &tau);
            assert!(!sat, "axis {axis} sign {sign}: {u:?}");
        }
    }
}

#[test]
fn mix_inverts_wrench_inside_the_envelope() {
    let p = hh();
    let mixer = Mixer::new(&p);
    let mut rng = Pcg64::seed_from_u64(7);
    for _ in 0..2000 {
        let u0: [f64; 4] = std::array::from_fn(|_| rng.random_range(0.02..0.98));
        let (t, tau) = steady_state_wrench(&p, &u0);
        let r = mixer.mix_detailed(t, &tau);
        assert!(!r.saturated, "{u0:?} → {r:?}");
        for i in 0..4 {
            assert!(
                (r.command[i] - u0[i]).abs() < 1e-9,
                "{u0:?} → {:?}",
                r.command
            );
        }
        let (t1, tau1) = steady_state_wrench(&p, &r.command);
        assert!((t1 - t).abs() < 1e-9 && (tau1 - tau).norm() < 1e-9);
    }
    // The mix function agrees with the precomputed mixer.
    let tau = Vector3::new(0.1, -0.5, 0.8);
    assert_eq!(
        mix(&p, 20.0, &tau).0,
        mixer.mix_detailed(20.0, &tau).command
    );
}

#[test]
fn saturation_keeps_commands_in_range_and_reports_it() {
    let p = hh();
    let mixer = Mixer::new(&p);
    let mut rng = Pcg64::seed_from_u64(11);
    for _ in 0..5000 {
        let t = rng.random_range(-20.0..80.0);
        let tau = Vector3::new(
            rng.random_range(-3.0..3.0),
            rng.random_range(-15.0..15.0),
            rng.random_range(-15.0..15.0),
        );
        let r = mixer.mix_detailed(t, &tau);
        assert!(r.command.iter().all(|u| (0.0..=1.0).contains(u)), "{r:?}");
        let (t1, tau1) = steady_state_wrench(&p, &r.command);
        let met = (t1 - t).abs() < 1e-6 && (tau1 - tau).norm() < 1e-6;
        assert_eq!(
            r.saturated, !met,
            "t {t} tau {tau}: {r:?} gives {t1} {tau1}"
        );
        // Whatever was met is the requested torque scaled per priority group, thrust moved.
        let expect = Vector3::new(
            r.roll_scale * tau.x,
            r.pitch_yaw_scale * tau.y,
            r.pitch_yaw_scale * tau.z,
        );
        assert!((tau1 - expect).norm() < 1e-9, "{tau1} vs {expect}");
        assert!((t1 - r.thrust).abs() < 1e-9);
    }
}

#[test]
fn saturation_priorities() {
    let p = hh();
    let mixer = Mixer::new(&p);
    // Full throttle requested with a pitch torque: the thrust gives way, the torque is met.
    let r = mixer.mix_detailed(60.0, &Vector3::new(0.0, 2.0, 0.0));
    assert!(
        r.saturated && r.pitch_yaw_scale == 1.0 && r.thrust < 60.0,
        "{r:?}"
    );
    let (_, tau) = steady_state_wrench(&p, &r.command);
    assert!((tau.y - 2.0).abs() < 1e-9);
    // Roll far beyond authority next to a feasible pitch: pitch met, roll scaled down.
    let r = mixer.mix_detailed(weight(), &Vector3::new(5.0, 1.0, 0.0));
    assert!(
        r.saturated && r.pitch_yaw_scale == 1.0 && r.roll_scale < 1.0,
        "{r:?}"
    );
    let (_, tau) = steady_state_wrench(&p, &r.command);
    assert!((tau.y - 1.0).abs() < 1e-9 && tau.x > 0.2, "{tau}");
    // Pitch and yaw beyond any collective: both scaled together (direction kept), roll gets
    // what room is left.
    let r = mixer.mix_detailed(weight(), &Vector3::new(0.3, 20.0, -10.0));
    assert!(
        r.saturated && r.pitch_yaw_scale < 1.0 && r.roll_scale < 1.0,
        "{r:?}"
    );
    let (_, tau) = steady_state_wrench(&p, &r.command);
    assert!((tau.y / tau.z + 2.0).abs() < 1e-9, "{tau}");
    // Low collective (cruise, ~9 % throttle) with more roll than it leaves room for: the roll
    // is scaled, the thrust stays what was asked (the weak axis never raises the collective).
    let low = 0.1 * 4.0 * max_rotor_thrust(&p);
    let r = mixer.mix_detailed(low, &Vector3::new(0.4, 0.1, 0.0));
    assert!(
        r.saturated && r.roll_scale < 1.0 && r.thrust == low,
        "{r:?}"
    );
    let (t, tau) = steady_state_wrench(&p, &r.command);
    assert!((t - low).abs() < 1e-9 && (tau.y - 0.1).abs() < 1e-9 && tau.x > 0.0);
    // Negative thrust request: rotors idle at zero, flagged.
    let (u, sat) = mix(&p, -5.0, &Vector3::zeros());
    assert!(sat && u == [0.0; 4]);
    // Non-finite requests give a defined all-zero command.
    let (u, sat) = mix(&p, f64::NAN, &Vector3::zeros());
    assert!(sat && u == [0.0; 4]);
    let (u, sat) = mix(&p, 20.0, &Vector3::new(0.0, f64::INFINITY, 0.0));
    assert!(sat && u == [0.0; 4]);
}

#[test]
fn commands_are_sanitised() {
    let (u, flagged) = sanitize_command(&[0.5, 0.0, 1.0, 0.25]);
    assert!(!flagged && u == [0.5, 0.0, 1.0, 0.25]);
    let (u, flagged) = sanitize_command(&[f64::NAN, -0.2, 1.7, f64::INFINITY]);
    assert!(flagged);
    assert_eq!(u, [0.0, 0.0, 1.0, 1.0]);
    let p = hh();
    let d = derivatives(&p, &[100.0; 4], &[f64::NAN, 2.0, -1.0, 0.5]);
    assert!(d.iter().all(|x| x.is_finite()));
    assert_eq!(d[0], -100.0 / p.time_constant);
    assert_eq!(d[1], (p.max_rotor_speed - 100.0) / p.time_constant);
}

#[test]
fn lag_step_response_has_time_constant_tau() {
    for tau in [
        honghu::MOTOR_TIME_CONSTANT,
        honghu::MOTOR_TIME_CONSTANT_IDEAL,
    ] {
        let p = PropulsionParams {
            time_constant: tau,
            ..hh()
        };
        let target = steady_state_speed(&p, &[0.6; 4]);
        // From rest, exact step to t = τ: 1 − e⁻¹ = 63.2 % of the final speed.
        let w = step(&p, &[0.0; 4], &[0.6; 4], tau);
        for i in 0..4 {
            let frac = w[i] / target[i];
            assert!((frac - (1.0 - (-1.0_f64).exp())).abs() < 1e-12, "{frac}");
            assert!((frac - 0.632).abs() < 5e-4);
        }
        // Same through 1000 sub-steps (the exact solution composes).
        let mut w = [0.0; 4];
        for _ in 0..1000 {
            w = step(&p, &w, &[0.6; 4], tau / 1000.0);
        }
        assert!((w[0] / target[0] - 0.632_120_558_828_557_7).abs() < 1e-12);
    }
}

#[test]
fn exact_step_matches_fine_rk4() {
    let p = hh();
    let w0 = [50.0, 500.0, 300.0, 0.0];
    let u = [0.9, 0.1, 0.43, 1.0];
    let h = 0.02;
    let exact = step(&p, &w0, &u, h);
    let n = 2000;
    let dt = h / n as f64;
    let mut w = w0;
    for _ in 0..n {
        let k1 = derivatives(&p, &w, &u);
        let a: [f64; 4] = std::array::from_fn(|i| w[i] + 0.5 * dt * k1[i]);
        let k2 = derivatives(&p, &a, &u);
        let b: [f64; 4] = std::array::from_fn(|i| w[i] + 0.5 * dt * k2[i]);
        let k3 = derivatives(&p, &b, &u);
        let c: [f64; 4] = std::array::from_fn(|i| w[i] + dt * k3[i]);
        let k4 = derivatives(&p, &c, &u);
        for i in 0..4 {
            w[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    for i in 0..4 {
        assert!(
            (w[i] - exact[i]).abs() < 1e-9,
            "{i}: {} vs {}",
            w[i],
            exact[i]
        );
    }
    // h = 0 is the identity; a huge h lands on the steady state.
    assert_eq!(step(&p, &w0, &u, 0.0), w0);
    let ss = steady_state_speed(&p, &u);
    let far = step(&p, &w0, &u, 100.0);
    for i in 0..4 {
        assert!((far[i] - ss[i]).abs() < 1e-9);
    }
}

#[test]
fn validate_names_the_bad_field() {
    let field = |p: PropulsionParams| match p.validate() {
        Err(PropulsionError::InvalidParameter { field, .. }) => field,
        Ok(()) => "ok",
    };
    assert_eq!(field(hh()), "ok");
    assert_eq!(
        field(PropulsionParams {
            time_constant: 0.0,
            ..hh()
        }),
        "time_constant"
    );
    assert_eq!(
        field(PropulsionParams {
            max_rotor_speed: f64::NAN,
            ..hh()
        }),
        "max_rotor_speed"
    );
    assert_eq!(
        field(PropulsionParams {
            thrust_coefficient: -1.0,
            ..hh()
        }),
        "thrust_coefficient"
    );
    assert_eq!(
        field(PropulsionParams {
            torque_coefficient: 0.0,
            ..hh()
        }),
        "torque_coefficient"
    );
    assert_eq!(
        field(PropulsionParams {
            spin: [1.0, -1.0, 1.0, 0.5],
            ..hh()
        }),
        "spin"
    );
    // All four spinning the same way: no roll control, singular allocation.
    assert_eq!(
        field(PropulsionParams {
            spin: [1.0; 4],
            ..hh()
        }),
        "spin"
    );
    let mut p = hh();
    p.rotor_positions[2].y = f64::INFINITY;
    assert_eq!(field(p), "rotor_positions");
    // Finite but unphysical: a denormal top speed (the thrust model divides by its square),
    // a motor faster than the 1 ms RK4 substep is stable for, a hub 1 km away.
    assert_eq!(
        field(PropulsionParams {
            max_rotor_speed: 5e-324,
            ..hh()
        }),
        "max_rotor_speed"
    );
    assert_eq!(
        field(PropulsionParams {
            time_constant: 1e-4,
            ..hh()
        }),
        "time_constant"
    );
    assert_eq!(
        field(PropulsionParams {
            time_constant: *vtol_models::limits::MOTOR_TIME_CONSTANT.start(),
            ..hh()
        }),
        "ok"
    );
    let mut p = hh();
    p.rotor_positions[0].x = 1e3;
    assert_eq!(field(p), "rotor_positions");
    // Centre of mass outside the rotor rectangle: collective would lower a rotor.
    let mut p = hh();
    for r in &mut p.rotor_positions {
        r.z += 0.5;
    }
    assert_eq!(field(p), "rotor_positions");
    let err = PropulsionParams {
        time_constant: -0.03,
        ..hh()
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("time_constant") && err.contains("-0.03"),
        "{err}"
    );
    // The allocation matrix of Hong Hu is the documented one.
    let b = allocation_matrix(&hh());
    assert_eq!(b[(2, 0)], honghu::ROTOR_Z);
    assert_eq!(b[(3, 0)], -honghu::ROTOR_Y);
}
