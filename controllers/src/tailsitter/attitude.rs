//! The attitude loop of the tail-sitter baselines: a body-rate command from an attitude
//! set-point, as the attitude P loop of PX4 (and of Lyu et al. 2017b) in front of the rate loop.
//!
//! Set-points follow the tail-sitter's own angles. The nose `x_b` is the thrust axis, so
//! `pitch` is the angle of the nose above the horizon: 90° in hover, 13° in level flight at
//! 18 m/s (Lu Fig. 15). The attitude is `R = R_z(heading) R_y(pitch) R_x(bank)` in world NED.
//! In hover the belly `z_b` faces the heading, and pitching down turns the nose that way.
//!
//! The error is the rotation vector of `q⁻¹ ⊗ q_sp` (body frame, the shorter way round). The
//! command is `ω_cmd = K ∘ e + ω_ff`, clamped per axis to `max_rate`.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, ParameterError, Range};

/// Gains and limits of the attitude loop.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttitudeLoop {
    /// Proportional gain per body axis, (rad/s)/rad.
    pub gain: Vector3<f64>,
    /// Largest body-rate command per axis, rad/s.
    pub max_rate: Vector3<f64>,
}

impl AttitudeLoop {
    /// Range of a gain, 1/s.
    pub const GAIN: Range = 0.0..=1000.0;
    /// Range of a rate limit, rad/s.
    pub const MAX_RATE: Range = 1e-3..=100.0;

    /// Every gain and limit in its range, or the first that is not, by name.
    pub fn validate(&self) -> Result<(), ParameterError> {
        for i in 0..3 {
            limits::check_field(ATTITUDE_GAIN[i], self.gain[i], &Self::GAIN, "1/s")?;
            limits::check_field(MAX_RATE[i], self.max_rate[i], &Self::MAX_RATE, "rad/s")?;
        }
        Ok(())
    }

    /// `ω_cmd = K ∘ Log(q⁻¹ ⊗ q_sp) + ω_ff`, clamped to `±max_rate`.
    pub fn rate_command(
        &self,
        attitude: &UnitQuaternion<f64>,
        setpoint: &UnitQuaternion<f64>,
        feedforward: &Vector3<f64>,
    ) -> Vector3<f64> {
        let error = attitude_error(attitude, setpoint);
        let raw = self.gain.component_mul(&error) + feedforward;
        Vector3::from_fn(|i, _| raw[i].clamp(-self.max_rate[i], self.max_rate[i]))
    }
}

const ATTITUDE_GAIN: [&str; 3] = ["attitude_gain[1]", "attitude_gain[2]", "attitude_gain[3]"];
const MAX_RATE: [&str; 3] = ["max_rate[1]", "max_rate[2]", "max_rate[3]"];

/// The rotation vector, in the body frame, that takes `attitude` to `setpoint` the shorter
/// way round (|e| ≤ π).
pub fn attitude_error(
    attitude: &UnitQuaternion<f64>,
    setpoint: &UnitQuaternion<f64>,
) -> Vector3<f64> {
    let e = attitude.inverse() * setpoint;
    // q and −q are the same rotation; w ≥ 0 is the shorter way.
    let e = if e.w < 0.0 {
        UnitQuaternion::new_unchecked(-e.into_inner())
    } else {
        e
    };
    e.scaled_axis()
}

/// `R_z(heading) R_y(pitch) R_x(bank)`: nose `pitch` above the horizon towards `heading`,
/// banked by `bank` about the nose (rad, NED).
pub fn tailsitter_attitude(heading: f64, pitch: f64, bank: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(bank, pitch, heading)
}

/// The attitude whose nose points along `thrust_axis` (any length > 0), turned about it to
/// `heading`: the belly `z_b` lies in the vertical plane of the heading, as in
/// [`tailsitter_attitude`] with `bank` 0 (which it equals for a nose in that plane). This is
/// how a hover-mode position loop turns a thrust direction into a set-point. Singular only
/// for a nose along the wing line (across the heading, horizontal).
pub fn attitude_from_thrust_axis(thrust_axis: &Vector3<f64>, heading: f64) -> UnitQuaternion<f64> {
    let x_b = thrust_axis.normalize();
    let right = Vector3::new(-heading.sin(), heading.cos(), 0.0);
    let z_b = x_b.cross(&right).normalize();
    let y_b = z_b.cross(&x_b);
    let m = nalgebra::Matrix3::from_columns(&[x_b, y_b, z_b]);
    UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m))
}

/// The nose's angle above the horizon (rad): 90° in hover.
pub fn pitch_of(attitude: &UnitQuaternion<f64>) -> f64 {
    let x_b = attitude * Vector3::x();
    (-x_b.z).clamp(-1.0, 1.0).asin()
}
