//! Position controller (Gill & D'Andrea §3.2, eq. (36)), with anti-windup.
//!
//! ```text
//! a_cmd = k_pp (p_ref − p̂) + k_pi ∫(p_ref − p̂) dt + k_pd (v_ref − v̂) + a_ref        (36)
//! ```
//!
//! scalar gains, world NED. The paper gives neither gains nor anti-windup; here:
//! * the integral is clamped per axis to `±integral_limit` (m·s);
//! * the feedback part (everything but `a_ref`) is limited in norm to `max_feedback_accel`,
//!   and while that limit is active the integrator is frozen if integrating would push the
//!   feedback further out (conditional integration);
//! * the caller may freeze it too (`hold_integrator`), e.g. after the outer allocation
//!   reported [`super::AnnularError::OutOfReach`] on the previous sample.
//!
//! The integral is advanced by forward Euler *before* the output is formed, so the output of
//! sample k contains the error of sample k (as `∫₀^{t_k}` in (36)).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{AnnularError, check_dt, check_param, check_range, check_vec3};
use vtol_models::limits::Range;

/// Gains and limits of (36).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PositionParams {
    /// `k_{p,p}`, 1/s².
    pub kp: f64,
    /// `k_{p,i}`, 1/s³.
    pub ki: f64,
    /// `k_{p,d}`, 1/s.
    pub kd: f64,
    /// Bound on each component of `∫(p_ref − p̂) dt`, m·s.
    pub integral_limit: f64,
    /// Bound on the norm of the feedback acceleration, m/s² (∞ for none).
    pub max_feedback_accel: f64,
}

impl PositionParams {
    /// Range of `kp`, 1/s² (the `annular_position_control` unit's `kp_frequency` ≤ 1000 1/s,
    /// squared).
    pub const KP: Range = 0.0..=1e6;
    /// Range of `ki`, 1/s³ (`ki_frequency` ≤ 1000 1/s, cubed).
    pub const KI: Range = 0.0..=1e9;
    /// Range of `kd`, 1/s.
    pub const KD: Range = 0.0..=1e3;

    /// Triple closed-loop pole at `−bandwidth` for the double integrator `p̈ = a_cmd`:
    /// `(s + ω)³ = s³ + 3ω s² + 3ω² s + ω³`, i.e. `k_pd = 3ω`, `k_pp = 3ω²`, `k_pi = ω³`.
    /// Integral limit 2 m·s, feedback limited to 1 g.
    pub fn design(bandwidth: f64) -> Result<Self, AnnularError> {
        check_param("bandwidth", bandwidth, true)?;
        let w = bandwidth;
        let p = Self {
            kp: 3.0 * w * w,
            ki: w * w * w,
            kd: 3.0 * w,
            integral_limit: 2.0,
            max_feedback_accel: 9.81,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks every field; the error names it.
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("kp", self.kp, &Self::KP)?;
        check_range("ki", self.ki, &Self::KI)?;
        check_range("kd", self.kd, &Self::KD)?;
        check_param("integral_limit", self.integral_limit, false)?;
        if self.max_feedback_accel.is_nan() || self.max_feedback_accel <= 0.0 {
            return Err(super::invalid_parameter(
                "max_feedback_accel",
                self.max_feedback_accel,
                "must be > 0 (may be infinite)",
            ));
        }
        Ok(())
    }
}

impl Default for PositionParams {
    /// [`PositionParams::design`] at 4 rad/s (`k_pp = 48`, `k_pi = 64`, `k_pd = 12`), the
    /// cascade's (`CascadeGains::for_vehicle`, where the tuning is given); the paper does not
    /// report its gains.
    fn default() -> Self {
        Self::design(4.0).expect("valid default design")
    }
}

/// Inputs of one sample of (36), world NED.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PositionInputs {
    /// `p_{B^ref/I}`, m.
    pub position_ref: Vector3<f64>,
    /// `v_{B^ref/I}`, m/s.
    pub velocity_ref: Vector3<f64>,
    /// `a_{B^ref/I}`, m/s².
    pub acceleration_ref: Vector3<f64>,
    /// Estimate `p_{B̂/I}`, m.
    pub position: Vector3<f64>,
    /// Estimate `v_{B̂/I}`, m/s.
    pub velocity: Vector3<f64>,
    /// Freeze the integrator this sample (e.g. the allocation saturated last sample).
    pub hold_integrator: bool,
}

/// Output of one sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PositionOutput {
    /// `a_{B^cmd/I}`, world NED, m/s².
    pub acceleration_cmd: Vector3<f64>,
    /// True if the feedback was limited to `max_feedback_accel`.
    pub saturated: bool,
    /// Integrator state after the sample, m·s.
    pub integral: Vector3<f64>,
}

/// The PID of (36) with its integrator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PositionController {
    params: PositionParams,
    integral: Vector3<f64>,
}

impl PositionController {
    pub fn new(params: PositionParams) -> Result<Self, AnnularError> {
        params.validate()?;
        Ok(Self {
            params,
            integral: Vector3::zeros(),
        })
    }

    pub fn params(&self) -> &PositionParams {
        &self.params
    }

    /// Integrator state, m·s.
    pub fn integral(&self) -> Vector3<f64> {
        self.integral
    }

    /// Zero the integrator.
    pub fn reset(&mut self) {
        self.integral = Vector3::zeros();
    }

    /// One sample of (36), `dt` after the previous one.
    /// Puts the integral back to `integral` (clamped to the bound): a caller whose later
    /// stage failed undoes this sample.
    pub fn set_integral(&mut self, integral: Vector3<f64>) {
        let lim = self.params.integral_limit;
        self.integral = integral.map(|x| {
            if x.is_finite() {
                x.clamp(-lim, lim)
            } else {
                0.0
            }
        });
    }

    pub fn step(
        &mut self,
        dt: f64,
        inputs: &PositionInputs,
    ) -> Result<PositionOutput, AnnularError> {
        check_dt(dt)?;
        check_vec3("position_ref", &inputs.position_ref)?;
        check_vec3("velocity_ref", &inputs.velocity_ref)?;
        check_vec3("acceleration_ref", &inputs.acceleration_ref)?;
        check_vec3("position", &inputs.position)?;
        check_vec3("velocity", &inputs.velocity)?;
        let p = &self.params;
        let e_p = inputs.position_ref - inputs.position;
        let e_v = inputs.velocity_ref - inputs.velocity;
        let lim = p.integral_limit;
        let candidate = if inputs.hold_integrator {
            self.integral
        } else {
            (self.integral + e_p * dt).map(|x| x.clamp(-lim, lim))
        };
        let feedback = |integral: &Vector3<f64>| p.kp * e_p + p.ki * integral + p.kd * e_v;
        let mut fb = feedback(&candidate);
        let mut integral = candidate;
        let mut saturated = false;
        if fb.norm() > p.max_feedback_accel {
            saturated = true;
            // Conditional integration: keep the old integral if the new one pushes outward.
            if (candidate - self.integral).dot(&fb) > 0.0 {
                integral = self.integral;
                fb = feedback(&integral);
            }
            let n = fb.norm();
            if n > p.max_feedback_accel {
                fb *= p.max_feedback_accel / n;
            }
        }
        let acceleration_cmd = fb + inputs.acceleration_ref;
        // Finite inputs can still overflow (|p| ~ 1e308): refuse rather than return ∞/NaN.
        check_vec3("acceleration_cmd (output)", &acceleration_cmd)?;
        self.integral = integral;
        Ok(PositionOutput {
            acceleration_cmd,
            saturated,
            integral,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn inputs(p: Vector3<f64>, v: Vector3<f64>, p_ref: Vector3<f64>) -> PositionInputs {
        PositionInputs {
            position_ref: p_ref,
            velocity_ref: Vector3::zeros(),
            acceleration_ref: Vector3::zeros(),
            position: p,
            velocity: v,
            hold_integrator: false,
        }
    }

    #[test]
    fn position_pid_is_eq_36() {
        let params = PositionParams {
            kp: 2.0,
            ki: 0.5,
            kd: 3.0,
            integral_limit: 10.0,
            max_feedback_accel: f64::INFINITY,
        };
        let mut c = PositionController::new(params).unwrap();
        let inp = PositionInputs {
            position_ref: Vector3::new(1.0, 2.0, -3.0),
            velocity_ref: Vector3::new(0.5, 0.0, 0.0),
            acceleration_ref: Vector3::new(0.1, 0.2, 0.3),
            position: Vector3::new(0.0, 2.5, -3.0),
            velocity: Vector3::new(0.0, 0.1, 0.2),
            hold_integrator: false,
        };
        let out = c.step(0.01, &inp).unwrap();
        let e_p = inp.position_ref - inp.position;
        let e_v = inp.velocity_ref - inp.velocity;
        let expect = 2.0 * e_p + 0.5 * (e_p * 0.01) + 3.0 * e_v + inp.acceleration_ref;
        assert_relative_eq!(out.acceleration_cmd, expect, epsilon = 1e-14);
        c.reset();
        assert_eq!(c.integral(), Vector3::zeros());
    }

    #[test]
    fn position_pid_removes_constant_disturbance_and_limits_windup() {
        // Double integrator with a constant unknown acceleration (e.g. wind drag).
        let dist = Vector3::new(0.8, -0.5, 1.2);
        let mut c = PositionController::new(PositionParams::default()).unwrap();
        let (mut p, mut v) = (Vector3::new(3.0, -2.0, 1.0), Vector3::zeros());
        let dt = 0.002;
        for _ in 0..(20.0 / dt) as usize {
            let a = c
                .step(dt, &inputs(p, v, Vector3::zeros()))
                .unwrap()
                .acceleration_cmd;
            v += (a + dist) * dt;
            p += v * dt;
        }
        assert!(p.norm() < 1e-3, "steady-state error {p:?}");
        // Integral carries the disturbance: k_pi ∫e = −dist.
        assert_relative_eq!(c.integral() * c.params().ki, -dist, epsilon = 1e-2);

        // A huge error saturates: the integrator stays bounded and freezes.
        let mut c = PositionController::new(PositionParams::default()).unwrap();
        for _ in 0..5000 {
            let out = c
                .step(
                    dt,
                    &inputs(
                        Vector3::new(500.0, 0.0, 0.0),
                        Vector3::zeros(),
                        Vector3::zeros(),
                    ),
                )
                .unwrap();
            assert!(out.saturated);
            assert_relative_eq!(out.acceleration_cmd.norm(), 9.81, epsilon = 1e-9);
        }
        assert!(
            c.integral().x.abs() <= 2.0 * dt + 1e-12,
            "wound up: {:?}",
            c.integral()
        );
        // hold_integrator freezes it outright.
        let mut inp = inputs(
            Vector3::new(0.1, 0.0, 0.0),
            Vector3::zeros(),
            Vector3::zeros(),
        );
        inp.hold_integrator = true;
        let before = c.integral();
        c.step(dt, &inp).unwrap();
        assert_eq!(c.integral(), before);
    }

    #[test]
    fn position_pid_rejects_bad_input() {
        let mut c = PositionController::new(PositionParams::default()).unwrap();
        let mut inp = inputs(Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
        inp.velocity.z = f64::INFINITY;
        let e = c.step(0.01, &inp).unwrap_err();
        assert!(e.to_string().contains("`velocity`"), "{e}");
        assert!(
            c.step(
                f64::NAN,
                &inputs(Vector3::zeros(), Vector3::zeros(), Vector3::zeros())
            )
            .is_err()
        );
        // Finite but overflowing: an error, not ∞.
        let huge = inputs(
            Vector3::new(1e308, 0.0, 0.0),
            Vector3::zeros(),
            Vector3::new(-1e308, 0.0, 0.0),
        );
        let mut c = PositionController::new(PositionParams {
            max_feedback_accel: f64::INFINITY,
            ..PositionParams::default()
        })
        .unwrap();
        assert!(c.step(0.01, &huge).is_err());
        let bad = PositionParams {
            kp: -1.0,
            ..PositionParams::default()
        };
        assert!(PositionController::new(bad).is_err());
    }
}
