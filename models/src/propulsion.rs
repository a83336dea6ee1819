//! Propulsion of the quadrotor tail-sitter: four motors with propellers and their X mixing
//! (the `tailsitter_propulsion` unit, ARCHITECTURE.md §5; Lu et al. 2023 §8.1).
//!
//! # Model
//! Each rotor `i` has one state, its speed `ω_i` (rad/s), following the throttle command
//! `u_i ∈ [0, 1]` through a first-order lag (motor + ESC; ARCHITECTURE.md §10: 30 ms nominal, 5 ms
//! ideal):
//!
//! `ω̇_i = (ω_max √u_i − ω_i) / τ_m`,   `T_i = k_f ω_i²`,   `Q_i = k_m ω_i²`.
//!
//! The square root makes the steady-state thrust *linear* in throttle, `T_i = T_max u_i` with
//! `T_max = k_f ω_max²`, which is what the paper's throttle map `thr = k_T a_T`,
//! `k_T = thr_h / 9.81` presumes (total thrust proportional to throttle; PX4's mixer does the
//! same linearisation with its thrust-curve parameter). Around an operating point the thrust
//! then lags the command with the same time constant τ_m. Propeller inflow (advance ratio),
//! rotor inertia reaction torques and gyroscopic terms are not modelled.
//!
//! # Geometry and sign conventions (body FRD, `x_b` the nose and thrust axis)
//! Rotor `i` sits at `r_i` and pushes along `+x_b`. Its reaction (drag) torque on the airframe
//! is `spin_i Q_i e1`: `spin_i = +1` when the propeller turns clockwise seen from ahead of the
//! nose (from above in hover), `−1` counter-clockwise. The wrench is
//!
//! `T = Σ T_i`,   `τ = Σ r_i × (T_i e1) + spin_i Q_i e1 = Σ T_i (c spin_i, z_i, −y_i)`,
//! with `c = k_m/k_f`:
//! roll about `x_b` comes from the drag torques (a quadrotor's yaw), pitch about `y_b` from
//! the thrust difference of the ±z rotors, yaw about `z_b` from that of the ±y rotors. Because
//! `T_i` and `Q_i` are both ∝ ω_i², the wrench is linear in the per-rotor thrusts at *every*
//! speed, through the 4×4 allocation matrix of [`allocation_matrix`].
//!
//! Hong Hu ([`PropulsionParams::honghu`]) uses the quadrotor-X numbering of PX4 with "front"
//! = `+z_b` (the belly faces the direction of travel in hover): 0 front-right `(+y, +z)`,
//! 1 rear-left `(−y, −z)` (both counter-clockwise, `spin = −1`), 2 front-left `(−y, +z)`,
//! 3 rear-right `(+y, −z)` (both clockwise, `spin = +1`).
//!
//! All functions are allocation-free and work on fixed-size arrays.

use nalgebra::{Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::{honghu, limits};

/// A parameter that failed [`PropulsionParams::validate`]; names the field and its value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PropulsionError {
    #[error("invalid propulsion parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

fn invalid(field: &'static str, value: String, reason: impl Into<String>) -> PropulsionError {
    PropulsionError::InvalidParameter {
        field,
        value,
        reason: reason.into(),
    }
}

/// Motor, propeller and geometry parameters of the four rotors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PropulsionParams {
    /// Motor speed time constant τ_m, s.
    pub time_constant: f64,
    /// Rotor speed at full throttle (steady state, loaded), rad/s.
    pub max_rotor_speed: f64,
    /// Thrust coefficient k_f in `T = k_f ω²`, N·s²/rad².
    pub thrust_coefficient: f64,
    /// Drag-torque coefficient k_m in `Q = k_m ω²`, N·m·s²/rad².
    pub torque_coefficient: f64,
    /// Rotor hub positions relative to the centre of mass, body FRD, m.
    pub rotor_positions: [Vector3<f64>; 4],
    /// Sign of each rotor's reaction torque along `x_b` (±1, see the module docs).
    pub spin: [f64; 4],
}

impl PropulsionParams {
    /// Hong Hu (Lu et al. §8.1): APC 13×10 coefficients from APC's static data (k_f = 4.014e-5,
    /// k_m = 8.626e-7), full throttle 13.69 N per rotor so that 4 × 43 % = m g, hence
    /// `ω_max = sqrt(T_max / k_f)` = 584.0 rad/s (5577 rpm); τ_m = 30 ms (nominal profile);
    /// rotors at `(ROTOR_X, ±ROTOR_Y, ±ROTOR_Z)` in the X order of the module docs. Sources
    /// and the battery-voltage check are in [`honghu`].
    pub fn honghu() -> Self {
        let (x, y, z) = (honghu::ROTOR_X, honghu::ROTOR_Y, honghu::ROTOR_Z);
        Self {
            time_constant: honghu::MOTOR_TIME_CONSTANT,
            max_rotor_speed: (honghu::ROTOR_MAX_THRUST / honghu::ROTOR_THRUST_COEFFICIENT).sqrt(),
            thrust_coefficient: honghu::ROTOR_THRUST_COEFFICIENT,
            torque_coefficient: honghu::ROTOR_TORQUE_COEFFICIENT,
            rotor_positions: [
                Vector3::new(x, y, z),
                Vector3::new(x, -y, -z),
                Vector3::new(x, -y, z),
                Vector3::new(x, y, -z),
            ],
            spin: [-1.0, -1.0, 1.0, 1.0],
        }
    }

    /// Checks the parameters: `time_constant` in [`limits::MOTOR_TIME_CONSTANT`],
    /// `max_rotor_speed` in [`limits::MAX_ROTOR_SPEED`], `thrust_coefficient` and
    /// `torque_coefficient` in [`limits::THRUST_COEFFICIENT`] and
    /// [`limits::TORQUE_COEFFICIENT`], each `rotor_positions` component in
    /// [`limits::OFFSET`]; every `spin` exactly ±1; and the geometry must give a full-rank
    /// allocation in which a pure collective thrust raises every rotor (otherwise [`mix`] has
    /// no meaning). The error names the field.
    pub fn validate(&self) -> Result<(), PropulsionError> {
        let within = |field: &'static str, v: f64, range: &limits::Range, unit: &str| {
            limits::check(v, range, unit).map_err(|r| invalid(field, v.to_string(), r))
        };
        within(
            "time_constant",
            self.time_constant,
            &limits::MOTOR_TIME_CONSTANT,
            "s",
        )?;
        within(
            "max_rotor_speed",
            self.max_rotor_speed,
            &limits::MAX_ROTOR_SPEED,
            "rad/s",
        )?;
        within(
            "thrust_coefficient",
            self.thrust_coefficient,
            &limits::THRUST_COEFFICIENT,
            "N·s²/rad²",
        )?;
        within(
            "torque_coefficient",
            self.torque_coefficient,
            &limits::TORQUE_COEFFICIENT,
            "N·m·s²/rad²",
        )?;
        let positions = || format!("{:?}", self.rotor_positions.map(|r| [r.x, r.y, r.z]));
        for c in self.rotor_positions.iter().flat_map(|r| r.iter()) {
            limits::check(*c, &limits::OFFSET, "m per component")
                .map_err(|r| invalid("rotor_positions", positions(), r))?;
        }
        if self.spin.iter().any(|&s| s != 1.0 && s != -1.0) {
            return Err(invalid(
                "spin",
                format!("{:?}", self.spin),
                "each entry must be +1 or -1",
            ));
        }
        let b = allocation_matrix(self);
        let scale = b.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let inv = b.try_inverse().filter(|inv| {
            inv.iter().all(|x| x.is_finite()) && b.determinant().abs() > 1e-12 * scale.powi(4)
        });
        let Some(inv) = inv else {
            // Blame the geometry if thrust, pitch and yaw alone are dependent, else the spins.
            let g = b.remove_row(1);
            let gram = g * g.transpose();
            return Err(if gram.determinant().abs() <= 1e-12 * gram.norm().powi(3) {
                invalid(
                    "rotor_positions",
                    positions(),
                    "the rotors cannot produce independent thrust, pitch and yaw",
                )
            } else {
                invalid(
                    "spin",
                    format!("{:?}", self.spin),
                    "with these spins the drag torques give no independent roll control",
                )
            });
        };
        if (0..4).any(|i| inv[(i, 0)] <= 0.0) {
            return Err(invalid(
                "rotor_positions",
                positions(),
                "a pure collective thrust must raise every rotor (centre of mass outside the rotors)",
            ));
        }
        Ok(())
    }
}

/// Full-throttle thrust of one rotor, `k_f ω_max²`, N.
#[inline]
pub fn max_rotor_thrust(p: &PropulsionParams) -> f64 {
    p.thrust_coefficient * p.max_rotor_speed * p.max_rotor_speed
}

/// The allocation matrix `B` with `[T, τ_x, τ_y, τ_z]ᵀ = B [T_0, T_1, T_2, T_3]ᵀ`: column `i`
/// is `(1, c spin_i, z_i, −y_i)`, `c = k_m/k_f` (see the module docs).
pub fn allocation_matrix(p: &PropulsionParams) -> Matrix4<f64> {
    let c = p.torque_coefficient / p.thrust_coefficient;
    let mut b = Matrix4::zeros();
    for i in 0..4 {
        let r = &p.rotor_positions[i];
        b[(0, i)] = 1.0;
        b[(1, i)] = c * p.spin[i];
        b[(2, i)] = r.z;
        b[(3, i)] = -r.y;
    }
    b
}

/// Clamps throttle commands into [0, 1]; a NaN entry becomes 0 (motor off, the safe defined
/// value). The flag is true if any entry was NaN or outside [0, 1], for the FMU to report.
#[inline]
pub fn sanitize_command(command: &[f64; 4]) -> ([f64; 4], bool) {
    let mut out = [0.0; 4];
    let mut flagged = false;
    for (o, &u) in out.iter_mut().zip(command) {
        if u.is_nan() {
            flagged = true;
        } else {
            flagged |= !(0.0..=1.0).contains(&u);
            *o = u.clamp(0.0, 1.0);
        }
    }
    (out, flagged)
}

/// Steady-state rotor speeds for a command, `ω_max √u` (command sanitised first), rad/s.
#[inline]
pub fn steady_state_speed(p: &PropulsionParams, command: &[f64; 4]) -> [f64; 4] {
    let (u, _) = sanitize_command(command);
    u.map(|ui| p.max_rotor_speed * ui.sqrt())
}

/// Rotor speed derivatives of the motor lag, rad/s². Commands are sanitised first
/// ([`sanitize_command`]), so the result is finite for any finite speed.
#[inline]
pub fn derivatives(p: &PropulsionParams, rotor_speed: &[f64; 4], command: &[f64; 4]) -> [f64; 4] {
    let target = steady_state_speed(p, command);
    let mut d = [0.0; 4];
    for i in 0..4 {
        d[i] = (target[i] - rotor_speed[i]) / p.time_constant;
    }
    d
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

/// The largest torque of each axis alone, N·m, that the rotors produce while holding the
/// collective thrust `thrust` (each rotor within [0, T_max]); at hover thrust for Hong Hu
/// this is `(c, z, y) · m g` = (0.506, 4.00, 5.18) N·m. The smaller of the two directions.
pub fn torque_authority(p: &PropulsionParams, thrust: f64) -> Vector3<f64> {
    let Some(inv) = allocation_matrix(p).try_inverse() else {
        return Vector3::zeros();
    };
    let t_max = max_rotor_thrust(p);
    let base: [f64; 4] = std::array::from_fn(|i| inv[(i, 0)] * thrust);
    Vector3::from_fn(|axis, _| {
        let mut k = f64::INFINITY;
        for (i, &b) in base.iter().enumerate() {
            let dir = inv[(i, axis + 1)].abs();
            if dir > 0.0 {
                // Either sign of the torque moves rotor i by ±dir per N·m.
                k = k.min((t_max - b).min(b).max(0.0) / dir);
            }
        }
        if k.is_finite() { k } else { 0.0 }
    })
}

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

/// Convenience for tests and trims: the wrench at the steady state of a command.
pub fn steady_state_wrench(p: &PropulsionParams, command: &[f64; 4]) -> (f64, Vector3<f64>) {
    wrench(p, &steady_state_speed(p, command))
}

/// The allocation as a map of per-rotor thrusts, for callers that need `B f` directly.
pub fn wrench_from_thrusts(p: &PropulsionParams, thrusts: &[f64; 4]) -> (f64, Vector3<f64>) {
    let w = allocation_matrix(p) * Vector4::from(*thrusts);
    (w[0], Vector3::new(w[1], w[2], w[3]))
}
