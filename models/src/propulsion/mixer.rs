//! Inverse allocation with saturation handling: the rate controller's mixer
//! ("the standard quadrotor configuration", Lu et al. §8.1), on the ideal model's static
//! coefficients (`T ∝ u`, `Q/T = k_m/k_f`).

use nalgebra::{Matrix4, Vector3};
use serde::{Deserialize, Serialize};

use super::{PropulsionParams, allocation_matrix, max_rotor_thrust};

/// Result of [`Mixer::mix_detailed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MixResult {
    /// Throttle commands in [0, 1].
    pub command: [f64; 4],
    /// True when the requested wrench was not met exactly (any scale < 1 or thrust moved).
    pub saturated: bool,
    /// Factor (0..1) applied to the requested pitch and yaw torques (τ_y, τ_z).
    pub pitch_yaw_scale: f64,
    /// Factor (0..1) applied to the requested roll torque τ_x.
    pub roll_scale: f64,
    /// Collective thrust actually allocated, N.
    pub thrust: f64,
}

/// The inverse allocation, precomputed for repeated mixing (a rate loop at 400 Hz–1 kHz).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mixer {
    /// `B⁻¹ / T_max`: throttle per unit of `[T, τ_x, τ_y, τ_z]`.
    throttle_per_wrench: Matrix4<f64>,
}

/// Tolerance for "met exactly" in the saturation flag, relative.
const SAT_TOL: f64 = 1e-12;

impl Mixer {
    /// Precomputes the inverse allocation. Parameters should have passed
    /// [`PropulsionParams::validate`]; a singular geometry gives a mixer that commands zero.
    pub fn new(p: &PropulsionParams) -> Self {
        let inv = allocation_matrix(p)
            .try_inverse()
            .unwrap_or_else(Matrix4::zeros);
        Self {
            throttle_per_wrench: inv / max_rotor_thrust(p),
        }
    }

    /// Steady-state inverse of [`wrench`] with a saturation strategy that keeps every throttle
    /// in [0, 1]:
    /// 1. pitch and yaw torque (thrust-differential axes, the strong ones that hold the
    ///    attitude in hover) first: if they cannot be met at any collective they are scaled
    ///    down together (direction kept);
    /// 2. then the collective thrust, moved to the nearest value that fits 1;
    /// 3. then roll torque (the weak drag-torque axis about the thrust axis), scaled down to
    ///    what fits at that collective: it never moves the thrust.
    ///
    /// This is PX4's multicopter priority (roll/pitch over thrust, thrust over yaw; here the
    /// drag-torque axis is x_b, Lu et al. mix "using the standard quadrotor configuration").
    /// Letting the weak axis raise the collective instead gives thrust the MPC did not ask
    /// for whenever the command is low (cruise, a_T ≈ 2 m/s², 9 % throttle), and the vehicle
    /// runs ahead of its reference. A non-finite request gives all-zero throttles, flagged
    /// saturated.
    pub fn mix_detailed(&self, thrust: f64, torque: &Vector3<f64>) -> MixResult {
        if !(thrust.is_finite() && torque.iter().all(|x| x.is_finite())) {
            return MixResult {
                command: [0.0; 4],
                saturated: true,
                pitch_yaw_scale: 0.0,
                roll_scale: 0.0,
                thrust: 0.0,
            };
        }
        let m = &self.throttle_per_wrench;
        let d: [f64; 4] = std::array::from_fn(|i| m[(i, 0)]);
        let t_yz: [f64; 4] = std::array::from_fn(|i| m[(i, 2)] * torque.y + m[(i, 3)] * torque.z);
        let t_x: [f64; 4] = std::array::from_fn(|i| m[(i, 1)] * torque.x);

        let k_yz = max_scale(&[0.0; 4], &t_yz, &d);
        let base: [f64; 4] = std::array::from_fn(|i| k_yz * t_yz[i]);

        let full: [f64; 4] = std::array::from_fn(|i| base[i] + t_x[i]);
        let (lo, hi) = collective_interval(&full, &d);
        let (s, k_x) = if lo <= thrust && thrust <= hi {
            (thrust, 1.0) // the whole request fits
        } else {
            // Keep the collective as close to the request as pitch/yaw allow, then give roll
            // the largest share every rotor has room for at that collective.
            let (lo, hi) = collective_interval(&base, &d);
            let s = if lo <= hi {
                thrust.clamp(lo, hi)
            } else {
                0.5 * (lo + hi) // empty only by rounding at a vertex
            };
            let mut k_x = 1.0_f64;
            for i in 0..4 {
                let v = base[i] + s * d[i];
                if t_x[i] > 0.0 {
                    k_x = k_x.min(((1.0 - v) / t_x[i]).max(0.0));
                } else if t_x[i] < 0.0 {
                    k_x = k_x.min((-v / t_x[i]).max(0.0));
                }
            }
            (s, k_x)
        };
        let v: [f64; 4] = std::array::from_fn(|i| base[i] + s * d[i]);
        let command: [f64; 4] = std::array::from_fn(|i| (v[i] + k_x * t_x[i]).clamp(0.0, 1.0));
        let thrust_scale = 1.0 / d.iter().fold(f64::INFINITY, |a, &x| a.min(x.abs()));
        let saturated = k_yz < 1.0 - SAT_TOL
            || k_x < 1.0 - SAT_TOL
            || (s - thrust).abs() > SAT_TOL * thrust_scale;
        MixResult {
            command,
            saturated,
            pitch_yaw_scale: k_yz,
            roll_scale: k_x,
            thrust: s,
        }
    }
}

/// Collectives `s` that keep every rotor of `t + s·d` in [0, 1] (`lo > hi` if none).
fn collective_interval(t: &[f64; 4], d: &[f64; 4]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..4 {
        if d[i] > 0.0 {
            lo = lo.max(-t[i] / d[i]);
            hi = hi.min((1.0 - t[i]) / d[i]);
        }
    }
    (lo, hi)
}

/// Largest `k ∈ [0, 1]` such that some collective `s` puts `base + k·dir + s·d` in [0, 1]⁴
/// (`d > 0`, `base` assumed feasible). Feasible iff `max_i (−v_i/d_i) ≤ min_j ((1 − v_j)/d_j)`
/// for `v = base + k dir`, i.e. for all pairs `k (b_j − b_i) ≤ 1/d_j − a_j + a_i` with
/// `a = base/d`, `b = dir/d`: a minimum over the 12 ordered pairs.
fn max_scale(base: &[f64; 4], dir: &[f64; 4], d: &[f64; 4]) -> f64 {
    let mut k = 1.0_f64;
    for i in 0..4 {
        for j in 0..4 {
            if i == j || d[i] <= 0.0 || d[j] <= 0.0 {
                continue;
            }
            let slope = dir[j] / d[j] - dir[i] / d[i];
            if slope > 0.0 {
                let room = 1.0 / d[j] - base[j] / d[j] + base[i] / d[i];
                k = k.min((room / slope).max(0.0));
            }
        }
    }
    k
}

/// [`Mixer::mix_detailed`] in one call: throttles in [0, 1] and whether the requested thrust
/// (N) and torque (N·m, body) had to be modified to get them.
pub fn mix(p: &PropulsionParams, thrust: f64, torque: &Vector3<f64>) -> ([f64; 4], bool) {
    let r = Mixer::new(p).mix_detailed(thrust, torque);
    (r.command, r.saturated)
}
