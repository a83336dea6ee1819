//! Feed-forward body rates and angular accelerations (Gill & D'Andrea §3.4).
//!
//! The reference attitude `R_{B^ref}` (the outer allocation of §3.3 run on the reference
//! acceleration `a_ref` instead of `a_cmd`) is differentiated numerically "using backwards
//! differencing for rotations" (their ref. \[77\], Diebel 2006). With the body-frame kinematics
//! `Ṙ = R [ω×]` (7), one sample later `R_k = R_{k−1} exp([ω dt ×])` for a rate constant over the
//! step, hence
//!
//! ```text
//! ω_k  = log(R_{k−1}ᵀ R_k) / dt          (rotation vector of the relative rotation, body ref frame)
//! ω̇_k = (ω_k − ω_{k−1}) / dt
//! ```
//!
//! Both are expressed in the reference body frame `B^ref`, as (48) needs them
//! (`ω_{B^ref/I}^{B^ref}`, `ω̇_{B^ref/I}^{B^ref}`). The rate estimate is exact for a constant
//! body rate (the relative rotation is then exactly `exp(ω dt)`) and first-order accurate
//! (it is the rate at the midpoint `k − ½`) otherwise; so is the acceleration. The logarithm
//! takes the shortest rotation (quaternion hemisphere with `w ≥ 0`), valid for `|ω| dt < π`.
//!
//! # Shaping at the knots of the wing fit
//! The mean wing fits (19)–(20) are piecewise linear, so `R_{B^ref}` has kinks where α^ref
//! crosses a knot, and where the map (41) nearly folds — braking through the drag knot
//! `α_{d,0}` ≈ 64° of the white wing's fit — α^ref swings by several degrees within a few
//! samples: the differenced rate jumps by ~3 rad/s in one 2 ms sample, and its difference is
//! a one-sample `ω̇` spike of ~1500 rad/s². Through the rate and acceleration terms of (48)
//! that is up to ~2 N·m of torque, which no rotor can deliver; commanding it only saturates
//! the inner allocation. [`FeedForwardShaping`] therefore low-passes the rate (first order,
//! time constant τ) and differences the *filtered* rate — so `ω̇_ref` stays the derivative
//! of `ω_ref`, and the filter keeps the impulse `J Δω` but spreads it over a few samples —
//! then bounds `‖ω̇_ref‖`. [`FeedForwardShaping::none`] is the plain differencing above.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::{AnnularError, check_dt, check_quat, check_range, invalid_parameter};

/// Rates of the reference frame, body (`B^ref`) coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReferenceRates {
    /// `ω_{B^ref/I}^{B^ref}`, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// `ω̇_{B^ref/I}^{B^ref}`, rad/s².
    pub angular_acceleration: Vector3<f64>,
}

/// `log(R_prevᵀ R_curr) / dt`: the body rate that carries `prev` into `curr` in `dt`
/// (shortest rotation).
pub fn backward_body_rate(
    prev: &UnitQuaternion<f64>,
    curr: &UnitQuaternion<f64>,
    dt: f64,
) -> Vector3<f64> {
    let mut rel = prev.inverse() * curr;
    if rel.w < 0.0 {
        // Same rotation, shortest angle (q and −q are the same element of SO(3)).
        rel = UnitQuaternion::new_unchecked(-rel.into_inner());
    }
    rel.scaled_axis() / dt
}

/// The shaping of the differenced rates at the knots of the wing fit (see the module notes).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeedForwardShaping {
    /// Time constant τ of the first-order low-pass on `ω_ref`, s (0: none). Discrete:
    /// `ω_k = ω_{k−1} + (ω_raw − ω_{k−1}) dt/(τ + dt)`.
    pub filter_time_constant: f64,
    /// Bound on `‖ω̇_ref‖`, rad/s² (∞: none).
    pub max_angular_acceleration: f64,
}

impl Default for FeedForwardShaping {
    /// τ = 20 ms (ten samples at 500 Hz) and 30 rad/s², the settings of the §5 flights
    /// (`CascadeGains::for_vehicle`): the kinks' spikes shrink from ~2 N·m to what the rotors
    /// can give, while the smooth part of the reference (seconds) passes.
    fn default() -> Self {
        Self {
            filter_time_constant: 0.02,
            max_angular_acceleration: 30.0,
        }
    }
}

impl FeedForwardShaping {
    /// Plain backward differencing: no filter, no bound.
    pub fn none() -> Self {
        Self {
            filter_time_constant: 0.0,
            max_angular_acceleration: f64::INFINITY,
        }
    }

    /// Range of `filter_time_constant`, s (0: no filter).
    pub const FILTER_TIME_CONSTANT: vtol_models::limits::Range = 0.0..=10.0;

    /// `filter_time_constant` in [`Self::FILTER_TIME_CONSTANT`], `max_angular_acceleration`
    /// ≥ 0 (∞: none).
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range(
            "filter_time_constant",
            self.filter_time_constant,
            &Self::FILTER_TIME_CONSTANT,
        )?;
        if self.max_angular_acceleration.is_nan() || self.max_angular_acceleration < 0.0 {
            return Err(invalid_parameter(
                "max_angular_acceleration",
                self.max_angular_acceleration,
                "must be >= 0 (may be infinite)",
            ));
        }
        Ok(())
    }
}

/// Backward differencing of a sampled reference attitude (§3.4), shaped by
/// [`FeedForwardShaping`].
///
/// First sample: zero rate and acceleration (nothing to difference). Second sample: the rate
/// from the first difference (the filter starts there), zero acceleration. From the third on:
/// the filtered rate and its difference.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeedForwardRates {
    shaping: FeedForwardShaping,
    previous_attitude: Option<UnitQuaternion<f64>>,
    /// The (filtered) rate of the previous sample.
    previous_rate: Option<Vector3<f64>>,
}

impl Default for FeedForwardRates {
    /// Plain differencing ([`FeedForwardShaping::none`]).
    fn default() -> Self {
        Self::with_shaping(FeedForwardShaping::none()).expect("valid shaping")
    }
}

impl FeedForwardRates {
    /// Plain differencing ([`FeedForwardShaping::none`]).
    pub fn new() -> Self {
        Self::default()
    }

    /// Differencing shaped by `shaping` (validated).
    pub fn with_shaping(shaping: FeedForwardShaping) -> Result<Self, AnnularError> {
        shaping.validate()?;
        Ok(Self {
            shaping,
            previous_attitude: None,
            previous_rate: None,
        })
    }

    pub fn shaping(&self) -> &FeedForwardShaping {
        &self.shaping
    }

    /// Forget the history (the next sample starts from zero rates again).
    pub fn reset(&mut self) {
        self.previous_attitude = None;
        self.previous_rate = None;
    }

    /// One sample of the reference attitude, `dt` after the previous one.
    pub fn step(
        &mut self,
        dt: f64,
        attitude_ref: &UnitQuaternion<f64>,
    ) -> Result<ReferenceRates, AnnularError> {
        check_dt(dt)?;
        check_quat("attitude_ref", attitude_ref)?;
        let mut out = ReferenceRates::default();
        if let Some(prev) = self.previous_attitude {
            let raw = backward_body_rate(&prev, attitude_ref, dt);
            let tau = self.shaping.filter_time_constant;
            out.angular_velocity = match self.previous_rate {
                Some(w_prev) if tau > 0.0 => w_prev + (raw - w_prev) * (dt / (tau + dt)),
                _ => raw,
            };
            if let Some(w_prev) = self.previous_rate {
                let a = (out.angular_velocity - w_prev) / dt;
                let (n, limit) = (a.norm(), self.shaping.max_angular_acceleration);
                out.angular_acceleration = if n > limit { a * (limit / n) } else { a };
            }
            self.previous_rate = Some(out.angular_velocity);
        }
        self.previous_attitude = Some(*attitude_ref);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Attitude at time t of a body spinning at constant body rate w from q0.
    fn constant_rate(q0: &UnitQuaternion<f64>, w: &Vector3<f64>, t: f64) -> UnitQuaternion<f64> {
        q0 * UnitQuaternion::from_scaled_axis(w * t)
    }

    #[test]
    fn feedforward_recovers_constant_rate() {
        let q0 = UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0);
        let w = Vector3::new(1.5, -0.7, 3.0);
        for dt in [1e-1, 2e-3, 1e-4] {
            let mut ff = FeedForwardRates::new();
            let first = ff.step(dt, &q0).unwrap();
            assert_eq!(first.angular_velocity, Vector3::zeros());
            for k in 1..50 {
                let r = ff.step(dt, &constant_rate(&q0, &w, k as f64 * dt)).unwrap();
                // Exact up to rounding: error far below O(dt).
                assert_relative_eq!(r.angular_velocity, w, epsilon = 1e-9 / dt.min(1.0));
                if k >= 2 {
                    assert!(r.angular_acceleration.norm() < 1e-6 / dt);
                }
            }
        }
    }

    #[test]
    fn feedforward_first_order_for_varying_rate() {
        // ω(t) = (sin t, 0.5 t, 1) body: integrate the exact attitude finely, sample at dt.
        let rate = |t: f64| Vector3::new(t.sin(), 0.5 * t, 1.0);
        let accel = |t: f64| Vector3::new(t.cos(), 0.5, 0.0);
        let t_end: f64 = 1.0;
        let mut errors = vec![];
        for dt in [0.02, 0.01, 0.005] {
            let n = (t_end / dt).round() as usize;
            let sub = 200;
            let h = dt / sub as f64;
            let mut q = UnitQuaternion::identity();
            let mut ff = FeedForwardRates::new();
            ff.step(dt, &q).unwrap();
            let mut last = ReferenceRates::default();
            for k in 0..n {
                for j in 0..sub {
                    // Midpoint rule on the body rate, fine enough to be "exact" here.
                    let tm = k as f64 * dt + (j as f64 + 0.5) * h;
                    q *= UnitQuaternion::from_scaled_axis(rate(tm) * h);
                }
                last = ff.step(dt, &q).unwrap();
            }
            let err_w = (last.angular_velocity - rate(t_end)).norm();
            let err_a = (last.angular_acceleration - accel(t_end)).norm();
            errors.push((dt, err_w, err_a));
        }
        for (dt, ew, ea) in &errors {
            assert!(*ew < 2.0 * dt, "rate error {ew} at dt {dt}");
            assert!(*ea < 4.0 * dt, "acceleration error {ea} at dt {dt}");
        }
        // First order: halving dt roughly halves the error.
        for w in errors.windows(2) {
            let ratio = w[0].1 / w[1].1;
            assert!((1.6..2.4).contains(&ratio), "rate error ratio {ratio}");
        }
    }

    #[test]
    fn feedforward_takes_the_short_way_and_checks_input() {
        let a = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 3.1));
        let b = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, -3.1));
        // 3.1 → −3.1 about z is +0.083 rad the short way.
        let w = backward_body_rate(&a, &b, 1.0);
        assert_relative_eq!(w.z, 2.0 * std::f64::consts::PI - 6.2, epsilon = 1e-12);
        // Sign of the quaternion does not matter.
        let b_neg = UnitQuaternion::new_unchecked(-b.into_inner());
        assert_relative_eq!(backward_body_rate(&a, &b_neg, 1.0), w, epsilon = 1e-12);

        let mut ff = FeedForwardRates::new();
        assert!(ff.step(0.0, &a).is_err());
        let e = ff
            .step(
                0.01,
                &UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(f64::NAN, 0.0, 0.0, 0.0)),
            )
            .unwrap_err();
        assert!(e.to_string().contains("attitude_ref"), "{e}");
        ff.step(0.01, &a).unwrap();
        ff.reset();
        assert_eq!(ff.step(0.01, &b).unwrap(), ReferenceRates::default());
    }

    #[test]
    fn shaping_filters_a_rate_step_and_bounds_its_derivative() {
        // A kink: the reference turns at 0.5 rad/s about y, then at 3.5 rad/s from sample 10.
        let dt = 0.002;
        let shaping = FeedForwardShaping::default();
        let mut shaped = FeedForwardRates::with_shaping(shaping).unwrap();
        let mut plain = FeedForwardRates::new();
        let mut q = UnitQuaternion::identity();
        let a = dt / (shaping.filter_time_constant + dt);
        let mut prev_w: Option<Vector3<f64>> = None;
        for k in 0..200 {
            let rate = if k < 10 { 0.5 } else { 3.5 };
            if k > 0 {
                q *= UnitQuaternion::from_scaled_axis(Vector3::new(0.0, rate, 0.0) * dt);
            }
            let s = shaped.step(dt, &q).unwrap();
            let p = plain.step(dt, &q).unwrap();
            if k >= 1 {
                assert_relative_eq!(p.angular_velocity.y, rate, epsilon = 1e-9);
            }
            if k == 10 {
                // Plain: the whole 3 rad/s jump in one sample, a 1500 rad/s² spike.
                assert_relative_eq!(p.angular_acceleration.y, 3.0 / dt, max_relative = 1e-6);
                // Shaped: one filter step of the jump, its difference clipped.
                assert_relative_eq!(s.angular_velocity.y, 0.5 + 3.0 * a, epsilon = 1e-9);
                assert_relative_eq!(s.angular_acceleration.y, 30.0, epsilon = 1e-9);
            }
            if let Some(w) = prev_w
                && k >= 2
            {
                // ω̇ is the difference of ω wherever the bound does not bind.
                let d = (s.angular_velocity - w) / dt;
                if d.norm() <= 30.0 {
                    assert_relative_eq!(s.angular_acceleration, d, epsilon = 1e-9);
                } else {
                    assert_relative_eq!(s.angular_acceleration.norm(), 30.0, epsilon = 1e-9);
                }
            }
            prev_w = Some(s.angular_velocity);
        }
        // Settled on the new rate after 0.4 s = 20 τ.
        assert_relative_eq!(prev_w.unwrap().y, 3.5, epsilon = 1e-6);
        assert!(
            FeedForwardRates::with_shaping(FeedForwardShaping {
                filter_time_constant: -1.0,
                ..shaping
            })
            .is_err()
        );
        assert!(
            FeedForwardRates::with_shaping(FeedForwardShaping {
                max_angular_acceleration: f64::NAN,
                ..shaping
            })
            .is_err()
        );
    }
}
