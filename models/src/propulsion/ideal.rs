//! The "ideal" propulsion model (`model` = 0 of the `tailsitter_propulsion` unit; the ideal
//! profile, ARCHITECTURE.md §10): each rotor's speed `ω_i` follows the throttle command
//! `u_i ∈ [0, 1]` through a first-order lag (motor + ESC):
//!
//! `ω̇_i = (ω_max √u_i − ω_i) / τ_m`,   `T_i = k_f ω_i²`,   `Q_i = k_m ω_i²`.
//!
//! The square root makes the steady-state thrust *linear* in throttle, `T_i = T_max u_i` with
//! `T_max = k_f ω_max²`, which is what the paper's throttle map `thr = k_T a_T`,
//! `k_T = thr_h / 9.81` presumes (total thrust proportional to throttle; PX4's mixer does the
//! same linearisation with its thrust-curve parameter). Around an operating point the thrust
//! then lags the command with the same time constant τ_m. Propeller inflow (advance ratio),
//! rotor inertia reaction torques and gyroscopic terms are not modelled: the physical model
//! ([`super::PropulsionModel`] with [`super::ModelKind::MotorPropeller`]) has the first two.
//!
//! This is also the model the rate controller allocates with (its mixer assumes `T ∝ u` and
//! `Q/T = k_m/k_f`).

use nalgebra::Vector3;

use super::PropulsionParams;
use crate::dual::{DualScalar, clamp, sqrt};

/// Full-throttle thrust of one rotor, `k_f ω_max²`, N.
#[inline]
pub fn max_rotor_thrust(p: &PropulsionParams) -> f64 {
    p.thrust_coefficient * p.max_rotor_speed * p.max_rotor_speed
}

/// Clamps throttle commands into [0, 1]; a NaN entry becomes 0 (motor off, the safe defined
/// value). The flag is true if any entry was NaN or outside [0, 1], for the FMU to report.
#[inline]
pub fn sanitize_command(command: &[f64; 4]) -> ([f64; 4], bool) {
    let flagged = command.iter().any(|u| !(0.0..=1.0).contains(u));
    (command.map(sanitize), flagged)
}

/// One throttle command clamped into [0, 1], NaN as 0, over any [`DualScalar`] (a clamped or
/// NaN command has a zero derivative).
#[inline]
fn sanitize<T: DualScalar>(u: T) -> T {
    if u.re().is_nan() {
        T::zero()
    } else {
        clamp(u, 0.0, 1.0)
    }
}

/// Steady-state rotor speeds for a command, `ω_max √u` (command sanitised first), rad/s.
#[inline]
pub fn steady_state_speed(p: &PropulsionParams, command: &[f64; 4]) -> [f64; 4] {
    steady_state_speed_generic(p, command)
}

/// [`steady_state_speed`] over any [`DualScalar`]; at `u = 0` the derivative of `√u`
/// (infinite) is taken as 0, the value of the clamped branch.
#[inline]
pub fn steady_state_speed_generic<T: DualScalar>(p: &PropulsionParams, command: &[T; 4]) -> [T; 4] {
    command.map(|u| sqrt(sanitize(u)) * p.max_rotor_speed)
}

/// Rotor speed derivatives of the motor lag, rad/s². Commands are sanitised first
/// ([`sanitize_command`]), so the result is finite for any finite speed.
#[inline]
pub fn derivatives(p: &PropulsionParams, rotor_speed: &[f64; 4], command: &[f64; 4]) -> [f64; 4] {
    derivatives_generic(p, rotor_speed, command)
}

/// [`derivatives`] over any [`DualScalar`] (see [`steady_state_speed_generic`] for `u = 0`).
#[inline]
pub fn derivatives_generic<T: DualScalar>(
    p: &PropulsionParams,
    rotor_speed: &[T; 4],
    command: &[T; 4],
) -> [T; 4] {
    let target = steady_state_speed_generic(p, command);
    std::array::from_fn(|i| (target[i] - rotor_speed[i]) / p.time_constant)
}

/// Exact solution of the lag over `h` seconds with the command held (zero-order hold):
/// `ω(h) = ω_ss + (ω(0) − ω_ss) e^{−h/τ_m}`. Stable and exact for any `h ≥ 0`.
#[inline]
pub fn step(p: &PropulsionParams, rotor_speed: &[f64; 4], command: &[f64; 4], h: f64) -> [f64; 4] {
    let target = steady_state_speed(p, command);
    let decay = (-h / p.time_constant).exp();
    let mut next = [0.0; 4];
    for i in 0..4 {
        next[i] = target[i] + (rotor_speed[i] - target[i]) * decay;
    }
    next
}

/// Per-rotor thrusts `k_f ω|ω|`, N (the signed square keeps a reversed rotor pushing
/// backwards and the model C¹; the lag never drives a speed below zero from a non-negative
/// start).
#[inline]
pub fn rotor_thrusts(p: &PropulsionParams, rotor_speed: &[f64; 4]) -> [f64; 4] {
    rotor_speed.map(|w| p.thrust_coefficient * w * w.abs())
}

/// Total thrust along `x_b` (N) and torque about the centre of mass (N·m, body FRD):
/// `Σ T_i` and `Σ r_i × (T_i e1) + spin_i Q_i e1`.
#[inline]
pub fn wrench(p: &PropulsionParams, rotor_speed: &[f64; 4]) -> (f64, Vector3<f64>) {
    let mut thrust = 0.0;
    let mut torque = Vector3::zeros();
    for ((&w, r), &spin) in rotor_speed.iter().zip(&p.rotor_positions).zip(&p.spin) {
        let t = p.thrust_coefficient * w * w.abs();
        let q = p.torque_coefficient * w * w.abs();
        thrust += t;
        torque += r.cross(&Vector3::new(t, 0.0, 0.0));
        torque.x += spin * q;
    }
    (thrust, torque)
}

/// Convenience for tests and trims: the wrench at the steady state of a command.
pub fn steady_state_wrench(p: &PropulsionParams, command: &[f64; 4]) -> (f64, Vector3<f64>) {
    wrench(p, &steady_state_speed(p, command))
}
