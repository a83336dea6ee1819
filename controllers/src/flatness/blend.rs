//! Where the branches of Algorithm 1 meet.
//!
//! The paper switches `y_b` between two rules: (17) `y_b ∥ v_a × (v̇ − g)` (regular) and (36)
//! `y_b ∥ z_b^fix × (v̇ − g)` (the singular branches, `‖v_a‖ < v_min` and `γ ∈ Γ`). Both are
//! the rule `y_b = u × (v̇ − g) / ‖u × (v̇ − g)‖` for a direction `u`: `u = r v_a/‖v_a‖` gives
//! (17) with the sign r of (16), `u = z_b^fix` gives (36). At a switch the two `u` differ,
//! so `R` steps by the angle between the two `y_b` (a yaw step, 0.87 rad on `window_single`
//! where the vehicle leaves hover 49° east of the held `z_b^fix`) and ω steps with it.
//!
//! Here `u` moves continuously from one rule to the other,
//! `u = (1 − σ) ẑ_b^fix + σ r v̂_a`, with the weight `σ = S(ξ_V) S(ξ_γ)`: `S` the quintic
//! smoothstep (C², so ω, ω̇ and τ stay continuous), `ξ_V = (‖v_a‖ − v_min)/v_blend` and
//! `ξ_γ = (γ′ − γ_min)/γ_blend` with `γ′ = min(|γ|, π − |γ|)` the distance of γ from Γ. σ = 0
//! is (36) exactly, σ = 1 is (17) exactly. In the band the first row of N is (41a) written for
//! the moving `u`, `‖u × (v̇ − g)‖ ω_x = (u̇ × (v̇ − g) + u × v̈) · z_b`, which is (41a) itself
//! at σ = 0 (`u̇ = 0`); the other rows are (41b), (41d) unchanged, so `[ȧ_T; ω] = N⁻¹h` (29)
//! and (31) hold with the blended attitude, and `u̇` is written out here so that the dual pass
//! of the core differentiates it once more for ḣ.
//!
//! [`Flatness::departure_body_z`] chooses `z_b^fix` so that the held yaw already agrees with
//! the direction the trajectory leaves hover in; the band then only absorbs the slow turn of
//! `v_a` while the airspeed builds up.

use nalgebra::Vector3;

use super::core::{FlatScalar, atan2, lift, norm};
use super::{Flatness, FlatnessParams, Memory};
use crate::trajectory::Trajectory;

/// Quintic smoothstep `S(x) = 10x³ − 15x⁴ + 6x⁵` on [0, 1] (0 below, 1 above) and `dS/dx`:
/// S′ and S″ vanish at both ends.
pub(super) fn smoothstep<T: FlatScalar>(x: T) -> (T, T) {
    if x.re() <= 0.0 {
        (T::zero(), T::zero())
    } else if x.re() >= 1.0 {
        (T::one(), T::zero())
    } else {
        let x2 = x * x;
        let s = x2 * x * (x * (x * 6.0 - 15.0) + 10.0);
        let ds = x2 * (x - 1.0) * (x - 1.0) * 30.0;
        (s, ds)
    }
}

/// The weight σ of the regular rule (17) and its time derivative σ̇, from `v_a`, `v̇`,
/// `v̇ − g` and `v̈` (wind constant). σ = 1 when both bands are passed (or have zero width).
pub(super) fn regular_weight<T: FlatScalar>(
    p: &FlatnessParams,
    va: &Vector3<T>,
    a: &Vector3<T>,
    s: &Vector3<T>,
    j: &Vector3<T>,
) -> (T, T) {
    let one = (T::one(), T::zero());
    let speed = norm(va);
    let (sv, dsv) = if p.v_blend > 0.0 {
        let (w, dw) = smoothstep((speed - p.v_min) / p.v_blend);
        (w, dw * va.dot(a) / (speed * p.v_blend))
    } else {
        one
    };
    let (sg, dsg) = if p.gamma_blend > 0.0 {
        // θ = ∠(v_a, v̇ − g) = atan2(‖n‖, x), n = v_a × (v̇ − g), x = v_a · (v̇ − g).
        let n = va.cross(s);
        let nn = norm(&n);
        let x = va.dot(s);
        let theta = atan2(nn, x);
        let n_dot = a.cross(s) + va.cross(j);
        let nn_dot = n.dot(&n_dot) / nn;
        let x_dot = a.dot(s) + va.dot(j);
        let theta_dot = (x * nn_dot - nn * x_dot) / (x * x + nn * nn);
        // Distance from Γ: θ near 0 or near π.
        let (dist, dist_dot) = if theta.re() <= 0.5 * std::f64::consts::PI {
            (theta, theta_dot)
        } else {
            (-theta + std::f64::consts::PI, -theta_dot)
        };
        let (w, dw) = smoothstep((dist - p.gamma_min) / p.gamma_blend);
        (w, dw * dist_dot / p.gamma_blend)
    } else {
        one
    };
    (sv * sg, dsv * sg + sv * dsg)
}

/// The direction `u` of the `y_b` rule, `u = (1 − σ) ẑ_b^fix + σ r v̂_a`, and `u̇`, for the
/// weight `σ` and its rate (see the module documentation).
pub(super) fn blended_direction<T: FlatScalar>(
    z_fix: &Vector3<f64>,
    r: f64,
    va: &Vector3<T>,
    a: &Vector3<T>,
    (sigma, sigma_dot): (T, T),
) -> (Vector3<T>, Vector3<T>) {
    let z = lift::<T>(&z_fix.normalize());
    let speed = norm(va);
    let e = va / speed;
    let e_dot = (a - e * e.dot(a)) / speed;
    let re = e * T::from(r);
    let u = z * (T::one() - sigma) + re * sigma;
    let u_dot = (re - z) * sigma_dot + e_dot * (sigma * r);
    (u, u_dot)
}

impl Flatness {
    /// `z_b^fix` for a flight from hover, chosen so that the yaw held in the low-airspeed
    /// branch (36) is the yaw the regular branch (17) takes when `‖v_a‖` reaches `v_min`:
    /// the direction of `v_a` there, less its component along `v̇ − g` (so that (36) and (17)
    /// give the same `y_b` at that instant), with the sign of `body_z` (`[1,0,0]` departing
    /// north: upright; `[−1,0,0]`: inverted; a departure perpendicular to `body_z` is flown
    /// upright). The trajectory is scanned at 1 ms from its start with the wind `wind`
    /// assumed constant. Returns `body_z` unchanged when the flight does not start below
    /// `v_min`, never reaches it, leaves along the thrust axis (a vertical climb, where (17)
    /// is not used) or falls freely there (no thrust axis).
    pub fn departure_body_z(
        &self,
        trajectory: &Trajectory,
        wind: &Vector3<f64>,
        body_z: &Vector3<f64>,
    ) -> Vector3<f64> {
        let v_min = self.params.v_min;
        let airspeed = |t: f64| trajectory.evaluate(t).velocity - wind;
        let (t0, t1) = (trajectory.start_time, trajectory.end_time());
        if airspeed(t0).norm() >= v_min {
            return *body_z;
        }
        let n = ((t1 - t0) / 1e-3).ceil() as usize;
        let Some(t) = (1..=n)
            .map(|k| (t0 + k as f64 * 1e-3).min(t1))
            .find(|&t| airspeed(t).norm() >= v_min)
        else {
            return *body_z;
        };
        let flat = trajectory.evaluate(t);
        let va = flat.velocity - wind;
        // In free fall (v̇ = g) there is no thrust axis to take the yaw about: keep `body_z`
        // and let the transform report singularity (34a) itself.
        let Some(s) = (flat.acceleration - self.params.gravity).try_normalize(1e-9) else {
            return *body_z;
        };
        let across = va - s * s.dot(&va);
        match across.try_normalize(1e-3 * va.norm()) {
            Some(u) if u.dot(body_z) < 0.0 => -u,
            Some(u) => u,
            None => *body_z,
        }
    }

    /// The memory a flight along `trajectory` starts with: [`Memory::hover`] with `z_b^fix`
    /// from [`departure_body_z`](Self::departure_body_z) of the trajectory's
    /// `initial_body_z` (see [`Trajectory::initial_body_z_or_default`]).
    pub fn start_memory(&self, trajectory: &Trajectory, wind: &Vector3<f64>) -> Memory {
        let z = trajectory.initial_body_z_or_default();
        Memory::hover(self.departure_body_z(trajectory, wind, &z))
    }
}
