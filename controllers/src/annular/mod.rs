//! Cascaded control of the annular-wing quadrotor of Gill & D'Andrea (2020), *An Annular Wing
//! VTOL UAV: Flight Dynamics and Control*, §3 and Appendices B–C.
//!
//! The cascade of the paper's Fig. 10, one module per block:
//!
//! | block | module | equations |
//! |---|---|---|
//! | set-point trajectory | [`trajectory`] | (70), harmonic jerk, bounded crackle |
//! | wind estimate for the allocations | [`wind_observer`] | §6 (future work), on (6), (11)–(33) |
//! | position PID | [`position`] | (36) |
//! | outer allocation | [`outer_allocation`] | (37)–(43), Fig. 11–12 |
//! | feed-forward rates | [`feedforward`] | §3.4, backward differencing on SO(3) |
//! | the three above as one block | [`outer_loop`] | (36)–(43), §3.4 |
//! | attitude | [`attitude`] | (44)–(48), (A8)–(A19) |
//! | inner allocation | [`inner_allocation`] | (49)–(68), Algorithm 1 |
//! | motor | [`motor`] | (69) |
//! | the whole cascade, and the closed-loop simulation | [`cascade`] | Fig. 10 |
//! | the §5 manoeuvres in wind from every direction | [`wind_sweep`] | §5 |
//!
//! # Frames (ARCHITECTURE.md §3)
//! * **World**: NED, `g = [0, 0, 9.81]` m/s² pointing down. The paper's inertial frame `I` is
//!   z-up: its eq. (6) reads `m v̇ = R F_W + R ΣF_P − m g^I` with `g^I = (0, 0, 9.81)`, so its
//!   `a + g^I` (the specific force of (37), (39), (42)) is written here `a − g` with the NED
//!   `g`. Every other world vector (velocity, acceleration) is simply expressed in NED.
//! * **Body**: the paper's frame `B` of Fig. 3, unchanged: `k_B` the thrust axis, pointing out
//!   of the top of the vehicle (the rotors push along `+k_B`), `i_B`, `j_B` in the wing's
//!   plane of symmetry, the rotors placed as in `vtol_models::annular`. In hover `k_B` points
//!   *up*, i.e. `R e₃ = [0, 0, −1]` in NED; see [`hover_attitude`].
//! * **Attitude**: Hamilton unit quaternion rotating body vectors into the world (the paper's
//!   `R_B^I`, (A8)–(A9): `R(q ⊙ p) = R(q) R(p)`), nalgebra's [`UnitQuaternion`].
//! * The tilt angle (71), `arccos(R_{2,2})` in the z-up world, is `arccos(−R_{2,2})` in NED:
//!   the angle between `k_B` and the world's up, [`tilt_angle`].
//!
//! # Errors
//! Every public entry point checks its inputs: a NaN or infinite input is an
//! [`AnnularError::NonFinite`] naming it, a parameter out of range an
//! [`AnnularError::InvalidParameter`]; no function returns NaN. The outer allocation reports a
//! commanded force outside the reachable set of (41) as [`AnnularError::OutOfReach`].

pub mod attitude;
pub mod cascade;
pub mod feedforward;
pub mod inner_allocation;
pub mod motor;
pub mod outer_allocation;
pub mod outer_loop;
pub mod position;
pub mod trajectory;
pub mod wind_observer;
pub mod wind_sweep;

use nalgebra::{UnitQuaternion, Vector3};

/// Why an annular-wing controller could not produce an output.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AnnularError {
    /// An input is NaN or infinite.
    #[error("input `{name}` is not finite: {value}")]
    NonFinite { name: &'static str, value: String },
    /// An input is finite but outside the domain of the law.
    #[error("input `{name}` = {value}: {reason}")]
    InvalidInput {
        name: &'static str,
        value: String,
        reason: String,
    },
    /// A parameter is out of range.
    #[error("parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        name: &'static str,
        value: String,
        reason: String,
    },
    /// The force commanded to the outer allocation (42) lies outside the range of (41) for
    /// thrust in `[0, max_thrust]` at this airspeed (Fig. 12).
    #[error(
        "commanded force (f_x, f_z) = ({f_x:.4}, {f_z:.4}) N is out of reach: the range of eq. (41) \
         at airspeed {airspeed:.3} m/s with thrust in [0, {max_thrust:.3}] N does not contain it"
    )]
    OutOfReach {
        /// Component along the reference velocity `i_A`, N.
        f_x: f64,
        /// Component along `k_A` (≥ 0 by construction of the frame), N.
        f_z: f64,
        /// `‖v_ref‖`, m/s.
        airspeed: f64,
        /// Upper thrust bound used, N.
        max_thrust: f64,
    },
    /// The physical model (`vtol_models::annular`) rejected its parameters.
    #[error("annular model: {0}")]
    Model(String),
}

/// What a sampled annular-wing block reports about its last sample: the Integer `status` output
/// of the attitude, inner-allocation, motor and wind-observer units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(i32)]
pub enum SampleStatus {
    /// The block produced its outputs.
    #[default]
    Ok = 0,
    /// The block returned an error (an input so large that the law overflows, a non-finite
    /// input): the outputs of the previous sample are held.
    Failed = 1,
}

pub(crate) fn non_finite(name: &'static str, value: impl std::fmt::Debug) -> AnnularError {
    AnnularError::NonFinite {
        name,
        value: format!("{value:?}"),
    }
}

pub(crate) fn invalid_parameter(
    name: &'static str,
    value: impl std::fmt::Debug,
    reason: impl Into<String>,
) -> AnnularError {
    AnnularError::InvalidParameter {
        name,
        value: format!("{value:?}"),
        reason: reason.into(),
    }
}

pub(crate) fn invalid_input(
    name: &'static str,
    value: impl std::fmt::Debug,
    reason: impl Into<String>,
) -> AnnularError {
    AnnularError::InvalidInput {
        name,
        value: format!("{value:?}"),
        reason: reason.into(),
    }
}

/// `Err(NonFinite)` naming `name` unless `x` is finite.
pub(crate) fn check_scalar(name: &'static str, x: f64) -> Result<(), AnnularError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(non_finite(name, x))
    }
}

/// `Err(NonFinite)` naming `name` unless every component is finite.
pub(crate) fn check_vec3(name: &'static str, v: &Vector3<f64>) -> Result<(), AnnularError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(non_finite(name, [v.x, v.y, v.z]))
    }
}

/// `Err(NonFinite)` unless the quaternion's coordinates are finite, `InvalidInput` unless it
/// has unit norm to 1e-6 (a [`UnitQuaternion`] built with `new_unchecked` may not).
pub(crate) fn check_quat(name: &'static str, q: &UnitQuaternion<f64>) -> Result<(), AnnularError> {
    let c = q.coords;
    if !c.iter().all(|x| x.is_finite()) {
        return Err(non_finite(name, [q.w, q.i, q.j, q.k]));
    }
    if (c.norm() - 1.0).abs() > 1e-6 {
        return Err(invalid_input(
            name,
            [q.w, q.i, q.j, q.k],
            "a unit quaternion must have norm 1",
        ));
    }
    Ok(())
}

/// `Err(NonFinite)` unless `dt` is finite, `InvalidInput` unless it is > 0.
pub(crate) fn check_dt(dt: f64) -> Result<(), AnnularError> {
    check_scalar("dt", dt)?;
    if dt > 0.0 {
        Ok(())
    } else {
        Err(invalid_input("dt", dt, "the time step must be > 0 s"))
    }
}

/// `Err(InvalidParameter)` unless `x` lies in `range` (so is finite): the range a parameter
/// shares with the FMU that declares it.
pub(crate) fn check_range(
    name: &'static str,
    x: f64,
    range: &vtol_models::limits::Range,
) -> Result<(), AnnularError> {
    vtol_models::limits::check(x, range, "").map_err(|r| invalid_parameter(name, x, r))
}

/// `Err(InvalidParameter)` unless `x` is finite and > 0 (`strict`) or ≥ 0.
pub(crate) fn check_param(name: &'static str, x: f64, strict: bool) -> Result<(), AnnularError> {
    let ok = x.is_finite() && if strict { x > 0.0 } else { x >= 0.0 };
    if ok {
        Ok(())
    } else {
        Err(invalid_parameter(
            name,
            x,
            if strict {
                "must be finite and > 0"
            } else {
                "must be finite and >= 0"
            },
        ))
    }
}

/// World "up" in NED.
pub const UP: Vector3<f64> = Vector3::new(0.0, 0.0, -1.0);

/// Hover attitude with twist (heading) ψ: `k_B` up, `i_B = (cos ψ, sin ψ, 0)` (ψ measured
/// from north toward east), `j_B = k_B × i_B`. Equals `R_z(ψ) R_x(π)` in NED.
pub fn hover_attitude(heading: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), heading)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
}

/// Tilt angle (71): the angle between the thrust axis `k_B` and the world's up, rad in
/// [0, π]; `arccos(R_{2,2})` of the paper's z-up world is `arccos(−R_{2,2})` in NED.
pub fn tilt_angle(attitude: &UnitQuaternion<f64>) -> f64 {
    let k_b = attitude * Vector3::z();
    (-k_b.z).clamp(-1.0, 1.0).acos()
}

/// The attitude whose thrust axis is `k_b` (world, need not be normalized) and whose twist is
/// `heading`: the hover attitude [`hover_attitude`]`(heading)` followed by the shortest
/// (world-frame) rotation carrying up onto `k_b`. This is the choice of `i_B`, `j_B` after
/// (43) ("suitably chosen to match the desired twist or yaw angle ψ^ref"): by the symmetry of
/// the vehicle any twist is admissible, and this one is continuous everywhere except at
/// `k_b` straight down, where the rotation axis is taken as the heading's right-hand
/// horizontal (a 180° tilt about `j_B` of the hover frame).
///
/// Equivalently, with the tilt–twist decomposition of Appendix B (A12) relative to the hover
/// frame, the twist component is exactly `heading`.
pub fn attitude_from_thrust_axis(k_b: &Vector3<f64>, heading: f64) -> UnitQuaternion<f64> {
    let hover = hover_attitude(heading);
    let k = k_b.try_normalize(1e-300).unwrap_or_else(|| UP.into_owned());
    let tilt = UnitQuaternion::rotation_between(&UP, &k).unwrap_or_else(|| {
        // k antiparallel to up: half turn about the hover frame's j_B (horizontal).
        let axis = nalgebra::Unit::new_normalize(hover * Vector3::y());
        UnitQuaternion::from_axis_angle(&axis, std::f64::consts::PI)
    });
    tilt * hover
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn hover_attitude_points_thrust_up() {
        for psi in [0.0, 0.3, -2.0, 3.0] {
            let q = hover_attitude(psi);
            assert_relative_eq!(q * Vector3::z(), UP, epsilon = 1e-12);
            assert_relative_eq!(
                q * Vector3::x(),
                Vector3::new(psi.cos(), psi.sin(), 0.0),
                epsilon = 1e-12
            );
            assert!(tilt_angle(&q) < 1e-7);
        }
    }

    #[test]
    fn attitude_from_thrust_axis_matches_axis_and_twist() {
        let axes = [
            Vector3::new(1.0, 0.0, -1.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(0.3, -0.2, 0.9),
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(0.0, 0.0, -2.0),
        ];
        for k in axes {
            for psi in [0.0, 1.0, -2.5] {
                let q = attitude_from_thrust_axis(&k, psi);
                assert_relative_eq!(q * Vector3::z(), k.normalize(), epsilon = 1e-12);
                // Twist relative to the hover frame is the heading (Appendix B).
                let rel = hover_attitude(psi).inverse() * q;
                let d = attitude::tilt_twist(&rel);
                assert!(
                    d.twist.angle() < 1e-9 || k.normalize().z > 1.0 - 1e-12,
                    "twist {} for k = {k:?}",
                    d.twist.angle()
                );
            }
        }
        assert_relative_eq!(
            tilt_angle(&attitude_from_thrust_axis(&Vector3::x(), 0.0)),
            std::f64::consts::FRAC_PI_2,
            epsilon = 1e-12
        );
    }
}
