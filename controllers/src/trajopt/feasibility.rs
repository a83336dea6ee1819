//! Dense check of a trajectory against its bounds: every 1 ms through the flatness transform.

use super::segment::Bounds;
use crate::flatness::{Flatness, FlatnessError, Memory};
use crate::trajectory::Trajectory;
use nalgebra::{UnitQuaternion, Vector3};

/// Sampling interval of [`check`], s.
pub const CHECK_STEP: f64 = 1e-3;

/// The extremes met along a trajectory and the worst relative bound violation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremes {
    /// Least and largest `a_T`, m/s².
    pub thrust_accel: [f64; 2],
    /// Largest `‖ω‖`, rad/s.
    pub angular_velocity: f64,
    /// Largest `‖v‖`, m/s.
    pub speed: f64,
    /// Least `‖v̇ − g‖`, m/s².
    pub specific_force: f64,
    /// Largest total acceleration `‖v̇‖`, m/s².
    pub acceleration: f64,
    /// Largest attitude step between samples over the sampling interval, rad/s: `‖ω‖` where
    /// the attitude is continuous, larger where the transform switches roots or flips `y_b`.
    pub attitude_rate: f64,
    /// Largest violation relative to its bound (0 when every bound holds): `a_T` above
    /// `a_T,max` or below `a_T,min` over `|a_T,max|`, `‖ω‖` and the attitude step rate over
    /// `ω_max`, `‖v‖` over its bound, `ε` over `‖v̇ − g‖`.
    pub worst_violation: f64,
    /// Which bound that is and when, for messages.
    pub worst: (&'static str, f64),
}

/// Samples `trajectory` every [`CHECK_STEP`] (and at its end) from `memory`, which it leaves
/// as the transform has it at the end.
pub fn check(
    trajectory: &Trajectory,
    flatness: &Flatness,
    wind: &Vector3<f64>,
    memory: &mut Memory,
    bounds: &Bounds,
) -> Result<Extremes, FlatnessError> {
    let gravity = flatness.params().gravity;
    let mut e = Extremes {
        thrust_accel: [f64::INFINITY, f64::NEG_INFINITY],
        angular_velocity: 0.0,
        speed: 0.0,
        specific_force: f64::INFINITY,
        acceleration: 0.0,
        attitude_rate: 0.0,
        worst_violation: 0.0,
        worst: ("none", trajectory.start_time),
    };
    let (t0, t1) = (trajectory.start_time, trajectory.end_time());
    let n = ((t1 - t0) / CHECK_STEP).ceil() as usize;
    let mut previous: Option<(f64, UnitQuaternion<f64>)> = None;
    for k in 0..=n {
        let t = (t0 + k as f64 * CHECK_STEP).min(t1);
        let flat = trajectory.evaluate(t);
        let r = flatness.transform(&flat, wind, memory)?;
        // ω bounds the rate the attitude may turn at; a step above it is a jump of the
        // reference (a switch between roots of α, a flip of y_b), which no vehicle can follow.
        let step_rate = match previous {
            Some((tp, qp)) if t > tp => qp.angle_to(&r.attitude) / (t - tp),
            _ => 0.0,
        };
        previous = Some((t, r.attitude));
        e.attitude_rate = e.attitude_rate.max(step_rate);
        let a_t = r.thrust_accel;
        let w = r.angular_velocity.norm();
        let s = (flat.acceleration - gravity).norm();
        e.thrust_accel = [e.thrust_accel[0].min(a_t), e.thrust_accel[1].max(a_t)];
        e.angular_velocity = e.angular_velocity.max(w);
        e.speed = e.speed.max(flat.velocity.norm());
        e.specific_force = e.specific_force.min(s);
        e.acceleration = e.acceleration.max(flat.acceleration.norm());
        let scale = bounds.thrust_accel[1].abs().max(1.0);
        let violations = [
            (
                "a_T above its maximum",
                (a_t - bounds.thrust_accel[1]) / scale,
            ),
            (
                "a_T below its minimum",
                (bounds.thrust_accel[0] - a_t) / scale,
            ),
            (
                "|omega| above its maximum",
                w / bounds.angular_velocity_max - 1.0,
            ),
            (
                "attitude step above omega_max",
                step_rate / bounds.angular_velocity_max - 1.0,
            ),
            (
                "speed above its maximum",
                flat.velocity.norm() / bounds.speed_max - 1.0,
            ),
            (
                "|v' - g| below epsilon",
                bounds.min_specific_force / s - 1.0,
            ),
        ];
        for (name, v) in violations {
            if v > e.worst_violation {
                e.worst_violation = v;
                e.worst = (name, t);
            }
        }
    }
    Ok(e)
}
