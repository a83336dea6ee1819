//! Airspeed scheduling of the rate loop: closed loop of the rate controller, the rigid body,
//! the tail-sitter aerodynamics and the propulsion at the trims of `vtol_models::trim`, with a
//! rate step on each body axis at hover, 12 m/s and 20 m/s.

use nalgebra::Vector3;
use vtol_controllers::rate::{AirspeedSchedule, RateController, RateParams};
use vtol_models::honghu;
use vtol_models::propulsion::{self, PropulsionParams};
use vtol_models::rigid_body::{BodyWrench, RigidBodyParams, RigidBodyState, rk4_step};
use vtol_models::tailsitter_aero::TailsitterAero;
use vtol_models::trim::{self, Trim};

/// Plant sub-steps per controller sample.
const SUB: usize = 5;

struct Sim {
    body: RigidBodyParams,
    aero: TailsitterAero,
    prop: PropulsionParams,
    ctrl: RateController,
    x: RigidBodyState,
    speed: [f64; 4],
    thrust_accel: f64,
}

fn trim_at(aero: &TailsitterAero, airspeed: f64) -> Trim {
    let g = Vector3::new(0.0, 0.0, honghu::GRAVITY);
    if airspeed == 0.0 {
        trim::hover(honghu::MASS, &g, 0.0)
    } else {
        trim::level_flight(aero, honghu::MASS, &g, airspeed, 0.0).unwrap()
    }
}

impl Sim {
    /// Hong Hu in trim at `airspeed` (hover at 0): rotors at the steady state of the trim
    /// wrench, integrators holding the trim torque, so the loop starts in equilibrium.
    fn new(params: RateParams, airspeed: f64) -> Self {
        let body = RigidBodyParams {
            mass: honghu::MASS,
            inertia: honghu::inertia(),
            gravity: Vector3::new(0.0, 0.0, honghu::GRAVITY),
        };
        let aero = TailsitterAero::honghu();
        let prop = params.propulsion;
        let t = trim_at(&aero, airspeed);
        let (command, saturated) = propulsion::mix(&prop, t.thrust, &t.torque);
        assert!(!saturated, "trim at {airspeed} m/s needs no saturation");
        let mut ctrl = RateController::new(params).unwrap();
        for i in 0..3 {
            ctrl.state.integral[i] = t.torque[i] / params.max_torque[i];
        }
        let x = RigidBodyState {
            velocity: t.velocity,
            attitude: t.attitude,
            ..RigidBodyState::default()
        };
        Self {
            body,
            aero,
            speed: propulsion::steady_state_speed(&prop, &command),
            prop,
            ctrl,
            x,
            thrust_accel: t.thrust / honghu::MASS,
        }
    }

    fn airspeed(&self) -> f64 {
        self.x.velocity.norm()
    }

    /// One controller sample, then the plant over the sample period (command held).
    fn sample(&mut self, omega_cmd: &Vector3<f64>) {
        let v = self.airspeed();
        let out =
            self.ctrl
                .update_at_airspeed(omega_cmd, self.thrust_accel, &self.x.angular_velocity, v);
        let dt = self.ctrl.params().sample_period / SUB as f64;
        for _ in 0..SUB {
            let (thrust, torque) = propulsion::wrench(&self.prop, &self.speed);
            let a = self.aero.evaluate(
                &self.x.velocity,
                &self.x.attitude,
                &self.x.angular_velocity,
                &Vector3::zeros(),
            );
            let u = BodyWrench {
                thrust,
                torque,
                aero_force: a.force_body,
                aero_moment: a.moment_body,
            };
            self.x = rk4_step(&self.body, &self.x, &u, dt);
            self.speed = propulsion::step(&self.prop, &self.speed, &out.motor_command, dt);
        }
    }
}

/// Step-response figures of one axis.
#[derive(Clone, Copy, Debug)]
struct Step {
    overshoot: f64,
    rise_time: f64,
    final_value: f64,
}

/// Steps the rate command of `axis` by `amplitude` from trim at `airspeed`; the response is
/// the rate of that axis over `duration` seconds, relative to the command.
fn step(params: RateParams, airspeed: f64, axis: usize, amplitude: f64) -> Step {
    let mut sim = Sim::new(params, airspeed);
    let h = params.sample_period;
    let mut cmd = Vector3::zeros();
    cmd[axis] = amplitude;
    let n = (1.0 / h).round() as usize;
    let y: Vec<f64> = (0..n)
        .map(|_| {
            sim.sample(&cmd);
            sim.x.angular_velocity[axis] / amplitude
        })
        .collect();
    let t = |k: usize| (k + 1) as f64 * h;
    let t10 = y.iter().position(|&v| v >= 0.1).map_or(f64::NAN, t);
    let t90 = y.iter().position(|&v| v >= 0.9).map_or(f64::NAN, t);
    let peak = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    Step {
        overshoot: (peak - 1.0).max(0.0),
        rise_time: t90 - t10,
        final_value: y[n - 1],
    }
}

/// The Hong Hu loop with the airspeed compensation on (`blend = 1`; the default is off).
fn honghu_scheduled() -> RateParams {
    let p = RateParams::honghu();
    RateParams {
        airspeed: AirspeedSchedule {
            blend: 1.0,
            ..p.airspeed
        },
        ..p
    }
}

/// Same figures with the airspeed compensation off (`blend = 0`): the hover loop everywhere.
fn off(p: RateParams) -> RateParams {
    RateParams {
        airspeed: AirspeedSchedule {
            blend: 0.0,
            ..p.airspeed
        },
        ..p
    }
}

const AMPLITUDE: f64 = 0.1;

#[test]
fn hover_is_unchanged() {
    // At and below the hover band the scheduled loop is the hover loop, bit for bit.
    let p = honghu_scheduled();
    for axis in 0..3 {
        let on = step(p, 0.0, axis, AMPLITUDE);
        let without = step(off(p), 0.0, axis, AMPLITUDE);
        assert_eq!(on.overshoot, without.overshoot, "axis {axis}");
        assert_eq!(on.final_value, without.final_value, "axis {axis}");
    }
    let d = p.airspeed.at(AirspeedSchedule::HOVER_BAND);
    assert_eq!(d.damping, [0.0; 3]);
    assert_eq!(d.pitch_stiffness, 0.0);
}

#[test]
fn pitch_step_keeps_the_hover_damping_in_wing_borne_flight() {
    let p = honghu_scheduled();
    let hover = step(p, 0.0, 1, AMPLITUDE);
    assert!(hover.overshoot > 0.02, "{hover:?}");
    for v in [18.0, 20.0] {
        let s = step(p, v, 1, AMPLITUDE);
        let unscheduled = step(off(p), v, 1, AMPLITUDE);
        println!("pitch {v} m/s: {s:?}, hover {hover:?}, unscheduled {unscheduled:?}");
        assert!(
            (s.overshoot - hover.overshoot).abs() <= 0.2 * hover.overshoot,
            "{v} m/s: overshoot {} vs hover {}",
            s.overshoot,
            hover.overshoot
        );
        assert!((s.rise_time - hover.rise_time).abs() <= 0.2 * hover.rise_time);
        assert!((s.final_value - hover.final_value).abs() < 0.05, "{s:?}");
        // Without the schedule the airframe's pitch spring leaves a slow tail (≈ 0.89).
        assert!(unscheduled.overshoot == 0.0 && unscheduled.final_value < 0.9);
    }
}

#[test]
fn roll_step_is_faster_with_the_schedule() {
    // Roll about x_b: the airframe's damping (C_lp) is added back; what is left is the
    // dihedral stiffness through the sideslip of a roll at α (not compensated).
    let p = honghu_scheduled();
    for v in [12.0, 20.0] {
        let s = step(p, v, 0, AMPLITUDE);
        let unscheduled = step(off(p), v, 0, AMPLITUDE);
        println!("roll {v} m/s: {s:?}, unscheduled {unscheduled:?}");
        assert!(s.final_value > unscheduled.final_value + 0.01, "{v} m/s");
        assert!(
            s.rise_time.is_finite() && s.final_value > 0.9,
            "{v} m/s: {s:?}"
        );
    }
}

#[test]
fn schedule_follows_the_trims() {
    let s = honghu_scheduled().airspeed;
    // Roll damping ½ρVS b²/2 |C_lp| at 18 m/s: 1.528 · 0.405 · 0.702 = 0.434 N·m·s.
    assert!((s.at(18.0).damping[0] - 0.4347).abs() < 1e-3);
    // Wing-borne at 18 m/s (α = 12.96°): pitch spring and α washout; thrust-borne at 12 m/s
    // (α = 48°): none.
    let a = s.at(18.0);
    assert!(a.pitch_stiffness > 0.7 && a.pitch_stiffness < 0.9, "{a:?}");
    assert!(a.alpha_washout > 1.0 && a.alpha_washout < 2.5, "{a:?}");
    assert_eq!(s.at(12.0).pitch_stiffness, 0.0);
    // Linear between breakpoints, held beyond the last.
    assert_eq!(s.at(40.0), s.at(24.0));
    let mid = s.at(21.0);
    assert!((mid.damping[0] - 0.5 * (s.at(18.0).damping[0] + s.at(24.0).damping[0])).abs() < 1e-12);
}

#[test]
fn default_is_off() {
    assert_eq!(RateParams::honghu().airspeed.blend, 0.0);
    assert_eq!(RateParams::honghu_ideal().airspeed.blend, 0.0);
    let d = RateParams::honghu().airspeed.at(20.0);
    assert_eq!((d.damping, d.pitch_stiffness), ([0.0; 3], 0.0));
}

#[test]
fn bad_schedules_are_refused_by_name() {
    let mut p = honghu_scheduled();
    p.airspeed.breakpoints[2] = p.airspeed.breakpoints[1];
    let e = RateController::new(p).unwrap_err().to_string();
    assert!(e.contains("schedule_airspeed"), "{e}");
    let mut p = RateParams::honghu();
    p.airspeed.blend = 1.5;
    let e = RateController::new(p).unwrap_err().to_string();
    assert!(e.contains("airspeed_blend"), "{e}");
    let mut c = RateController::new(RateParams::honghu()).unwrap();
    let z = Vector3::zeros();
    assert!(c.update_at_airspeed(&z, 9.81, &z, f64::NAN).input_invalid);
}
