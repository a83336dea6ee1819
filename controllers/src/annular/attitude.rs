//! Tilt-prioritized attitude control (Gill & D'Andrea §3.5, eq. (44)–(48); Appendix B
//! (A8)–(A14) for the decomposition, Appendix C (A15)–(A24) for the stability proof).
//!
//! # Tilt–twist decomposition, and the order of the factors
//! (45)–(47) split the error `q = q_{B̂}^{B^cmd}` as `R_{B̂}^{B^cmd} = R_tilt^{B^cmd} R_{B̂}^tilt`
//! with the tilt `R_{B̂}^tilt = exp((*, *, 0))` applied first and the twist
//! `R_tilt^{B^cmd} = exp((0, 0, *))` after it; by (A9) that is
//!
//! ```text
//! q = t ⊙ p,   p = q_tilt = (p₀, p₁, p₂, 0),   t = q_twist = (t₀, 0, 0, t₃).
//! ```
//!
//! The closed form (A12) printed in Appendix B, together with (A10) `R(q) k_B = R(p) k_B`, is
//! the factorization in the *other* order, `q = p ⊙ t` (expanding `p ⊙ t` gives
//! `q₁ = t₀p₁ + t₃p₂`, `q₂ = t₀p₂ − t₃p₁`, which inverts to exactly (A12)); it is the formula
//! of their ref. \[78\], whose error quaternion is the inverse of (44). The two readings are
//! not interchangeable in (48): both give the same `p₀ = √(q₀² + q₃²)`, but along
//! `q̇ = ½ q ⊙ (0, ω)` (A13)
//!
//! ```text
//! ṗ₀ = −½ [(q₀q₁ + q₂q₃) ω₁ + (q₀q₂ − q₁q₃) ω₂] / p₀ ,
//! ```
//!
//! which is `−½ p⃗·ω` for the tilt of `q = t ⊙ p` and not for (A12). Only with the former does
//! (A19) satisfy `V̇ = −ω_eᵀ K_D ω_e` (A24) (with (A12) literally, V rises near large twists —
//! the recovery test of this module fails that way). We therefore take (45)–(47) and the proof
//! as the spec: [`tilt_twist`] returns `q = twist ⊙ tilt` with
//!
//! ```text
//! p = (q₀² + q₃², q₀q₁ + q₂q₃, q₀q₂ − q₁q₃, 0) / √(q₀² + q₃²),   t = (q₀, 0, 0, q₃) / √(q₀² + q₃²),
//! ```
//!
//! i.e. (A12) applied to `q⁻¹`, inverted; (A10) holds in the form `R(q)ᵀ k_B = R(p)ᵀ k_B` (the
//! commanded thrust axis seen from the body is moved by the tilt alone) and (A11) as printed.
//! [`tilt_twist_a12`] is (A12) verbatim, for reference. In both, `p` is the shortest rotation
//! between the two thrust axes and its angle is the tilt error.
//!
//! # The law (48)
//! ```text
//! τ = −k_tilt q⃗_tilt − k_ψ q⃗ − K_D ω_{B̂/B^ref} + ω_{B^ref/I} × J ω_{B^ref/I} + J R_{B^ref}^{B̂} ω̇_{B^ref/I}^{B^ref}
//! ```
//! with `q = q_{B̂}^{B^cmd}` (44), all vectors in the estimated body frame `B̂`. The error
//! quaternion is taken in the hemisphere `q₀ ≥ 0` (shortest rotation; `q` and `−q` are the
//! same attitude and the paper does not say which to use — with `q₀ ≥ 0` the twist feedback
//! never drives the long way round). `q⃗_tilt` does not depend on the sign. The law is
//! singular only at a 180° tilt (`q₀² + q₃² = 0`), where the tilt axis is undefined (end of
//! Appendix C); there [`tilt_twist`] takes the twist as the identity.
//!
//! Lyapunov function (A19), [`lyapunov`]:
//! `V = ½ ω_eᵀ J ω_e + 2k_tilt (1 − q_{tilt,0}) + 2k_ψ (1 − q₀)`, `ω_e = ω_{B̂/B^ref}`; along the
//! closed loop `V̇ = −ω_eᵀ K_D ω_e ≤ 0` (A24) when `B^cmd = B^ref` and the plant is (A15).
//! (A23) holds for any symmetric `J`, not only diagonal ones: the bracket is
//! `−e×Je − e×Jr − r×Je + J(e×r)`, whose product with `e` is `−det[e,r,Je] + det[e,r,Je] = 0`.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::{
    AnnularError, check_param, check_quat, check_range, check_scalar, check_vec3, invalid_parameter,
};
use vtol_models::limits::{self, Range};

/// The factors of a tilt–twist decomposition (Appendix B).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TiltTwist {
    /// `p = q_tilt = (p₀, p₁, p₂, 0)` (A12), `p₀ ≥ 0`: rotation about an axis perpendicular
    /// to the thrust axis `k_B`.
    pub tilt: UnitQuaternion<f64>,
    /// `t = (t₀, 0, 0, t₃)`: rotation about the thrust axis `k_B`.
    pub twist: UnitQuaternion<f64>,
}

impl TiltTwist {
    /// Tilt angle, rad in [0, π].
    pub fn tilt_angle(&self) -> f64 {
        2.0 * self.tilt.w.clamp(-1.0, 1.0).acos()
    }

    /// Signed twist angle about `k_B`, rad in (−π, π] (for the quaternion as given; the
    /// twist of `−q` differs by 2π).
    pub fn twist_angle(&self) -> f64 {
        let a = 2.0 * self.twist.k.atan2(self.twist.w);
        if a > std::f64::consts::PI {
            a - 2.0 * std::f64::consts::PI
        } else if a <= -std::f64::consts::PI {
            a + 2.0 * std::f64::consts::PI
        } else {
            a
        }
    }
}

/// Decomposition of a rotation `q` as `q = twist ⊙ tilt`, the factor order of (45)–(47)
/// that (48) and its proof (A19)–(A24) use (see the module notes):
///
/// ```text
/// p = (q₀² + q₃², q₀q₁ + q₂q₃, q₀q₂ − q₁q₃, 0) / √(q₀² + q₃²),   t = (q₀, 0, 0, q₃) / √(q₀² + q₃²)
/// ```
///
/// (A11): `p` has no component about `k_B`, `t` is purely about it; (A10) in the form
/// `R(q)ᵀ k_B = R(p)ᵀ k_B`. At a 180° tilt (`q₀² + q₃² < 1e-24`) the twist is undefined; `q`
/// itself is then (to rounding) a pure tilt, returned with the identity twist (the
/// singularity at the end of Appendix C).
pub fn tilt_twist(q: &UnitQuaternion<f64>) -> TiltTwist {
    let (q0, q1, q2, q3) = (q.w, q.i, q.j, q.k);
    split(q0, q1, q2, q3, q0 * q1 + q2 * q3, q0 * q2 - q1 * q3)
}

/// (A12) verbatim: `q = tilt ⊙ twist` with `R(q) k_B = R(p) k_B` (A10),
/// `p = (q₀² + q₃², q₀q₁ − q₂q₃, q₀q₂ + q₁q₃, 0)/√(q₀² + q₃²)`. Not the one (48) uses (see the
/// module notes); `tilt_twist_a12(q⁻¹)` is the inverse of [`tilt_twist`]`(q)` factor by factor.
pub fn tilt_twist_a12(q: &UnitQuaternion<f64>) -> TiltTwist {
    let (q0, q1, q2, q3) = (q.w, q.i, q.j, q.k);
    split(q0, q1, q2, q3, q0 * q1 - q2 * q3, q0 * q2 + q1 * q3)
}

fn split(q0: f64, q1: f64, q2: f64, q3: f64, p1n: f64, p2n: f64) -> TiltTwist {
    let n2 = q0 * q0 + q3 * q3;
    if n2 < 1e-24 {
        let tilt = UnitQuaternion::from_quaternion(Quaternion::new(0.0, q1, q2, 0.0));
        return TiltTwist {
            tilt,
            twist: UnitQuaternion::identity(),
        };
    }
    let n = n2.sqrt();
    let tilt = UnitQuaternion::new_normalize(Quaternion::new(n, p1n / n, p2n / n, 0.0));
    let twist = UnitQuaternion::new_normalize(Quaternion::new(q0 / n, 0.0, 0.0, q3 / n));
    TiltTwist { tilt, twist }
}

/// Gains of (48) and the inertia its feed-forward uses.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttitudeParams {
    /// `J_B^B`, kg·m² (symmetric positive definite).
    pub inertia: Matrix3<f64>,
    /// `k_{p,tilt}` > 0, N·m (per unit quaternion vector part).
    pub k_tilt: f64,
    /// `k_{p,ψ}` > 0, N·m.
    pub k_twist: f64,
    /// `K_D`, symmetric positive definite, N·m·s/rad.
    pub k_d: Matrix3<f64>,
}

impl AttitudeParams {
    /// Range of `k_tilt` and `k_twist`, N·m (> 0; the white vehicle's design: 0.55 and 2.25).
    pub const GAIN: Range = 1e-6..=1e4;
    /// Range of a rate-damping frequency `K_D,ii / J_ii`, 1/s (> 0; the design: 6.4–19.2),
    /// the form the `annular_attitude_control` unit takes `K_D` in.
    pub const RATE_DAMPING: Range = 1e-6..=1e4;

    /// Gains from small-angle natural frequencies: a tilt `θ` about `i_B`/`j_B` has
    /// `q⃗_tilt ≈ q⃗ ≈ θ/2`, so `J θ̈ = −(k_tilt + k_ψ)/2 θ − K_D θ̇`; a twist `ψ` has
    /// `q⃗_tilt = 0`, `J_zz ψ̈ = −k_ψ/2 ψ − K_D ψ̇`. Hence `k_ψ = 2 J_zz ω_ψ²`,
    /// `k_tilt = 2 J̄ ω_tilt² − k_ψ` (J̄ the mean of `J_xx`, `J_yy`; requires `ω_tilt` large
    /// enough for `k_tilt > 0`), `K_D = diag(2ζω_tilt J_xx, 2ζω_tilt J_yy, 2ζω_ψ J_zz)`.
    pub fn design(
        inertia: Matrix3<f64>,
        tilt_bandwidth: f64,
        twist_bandwidth: f64,
        damping: f64,
    ) -> Result<Self, AnnularError> {
        check_param("tilt_bandwidth", tilt_bandwidth, true)?;
        check_param("twist_bandwidth", twist_bandwidth, true)?;
        check_param("damping", damping, true)?;
        let (jx, jy, jz) = (inertia[(0, 0)], inertia[(1, 1)], inertia[(2, 2)]);
        let k_twist = 2.0 * jz * twist_bandwidth * twist_bandwidth;
        let k_tilt = (jx + jy) * tilt_bandwidth * tilt_bandwidth - k_twist;
        let p = Self {
            inertia,
            k_tilt,
            k_twist,
            k_d: Matrix3::from_diagonal(&Vector3::new(
                2.0 * damping * tilt_bandwidth * jx,
                2.0 * damping * tilt_bandwidth * jy,
                2.0 * damping * twist_bandwidth * jz,
            )),
        };
        p.validate()?;
        Ok(p)
    }

    /// Default design for an inertia: tilt 16 rad/s, twist 4 rad/s, damping 0.8 (the paper
    /// gives no gains; tilt four times the position loop of
    /// [`CascadeGains::for_vehicle`](super::cascade::CascadeGains::for_vehicle) and well inside
    /// the motor loop of [`super::motor`], twist slower as it is only a comfort axis for this
    /// symmetric vehicle).
    pub fn for_inertia(inertia: Matrix3<f64>) -> Result<Self, AnnularError> {
        Self::design(inertia, 16.0, 4.0, 0.8)
    }

    /// [`for_inertia`](Self::for_inertia) with the inertia of a `vtol_models::annular` vehicle
    /// (white: diag(0.0097, 0.0097, 0.0173) kg·m², estimated there).
    pub fn for_vehicle(
        vehicle: &vtol_models::annular::params::AnnularParams,
    ) -> Result<Self, AnnularError> {
        Self::for_inertia(vehicle.inertia)
    }

    /// Checks the gains ([`Self::GAIN`]) and the inertia (entries in the ranges of
    /// [`limits::INERTIA`] and [`limits::INERTIA_PRODUCT`], symmetric positive definite) and
    /// `K_D` (symmetric positive definite); the error names the field.
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("k_tilt", self.k_tilt, &Self::GAIN)?;
        check_range("k_twist", self.k_twist, &Self::GAIN)?;
        for r in 0..3 {
            for c in 0..3 {
                let range = if r == c {
                    &limits::INERTIA
                } else {
                    &limits::INERTIA_PRODUCT
                };
                limits::check(self.inertia[(r, c)], range, "kg·m²").map_err(|reason| {
                    invalid_parameter("inertia", self.inertia.as_slice(), reason)
                })?;
            }
        }
        spd("inertia", &self.inertia)?;
        spd("k_d", &self.k_d)
    }
}

fn spd(name: &'static str, m: &Matrix3<f64>) -> Result<(), AnnularError> {
    let bad = |reason: &str| invalid_parameter(name, m.as_slice(), reason);
    if !m.iter().all(|x| x.is_finite()) {
        return Err(bad("must be finite"));
    }
    if (m - m.transpose()).abs().max() > 1e-12 * m.abs().max() {
        return Err(bad("must be symmetric"));
    }
    if m.cholesky().is_none() {
        return Err(bad("must be positive definite"));
    }
    Ok(())
}

/// Inputs of (48) at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttitudeInputs {
    /// Estimated attitude `q_{B̂}^I` (body → world).
    pub attitude: UnitQuaternion<f64>,
    /// Estimated body rate `ω_{B̂/I}^{B̂}`, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// Commanded attitude `q_{B^cmd}^I` from the outer allocation (§3.3).
    pub attitude_cmd: UnitQuaternion<f64>,
    /// Reference attitude `q_{B^ref}^I` (allocation on `a_ref`, §3.4).
    pub attitude_ref: UnitQuaternion<f64>,
    /// `ω_{B^ref/I}^{B^ref}`, rad/s ([`super::feedforward`]).
    pub angular_velocity_ref: Vector3<f64>,
    /// `ω̇_{B^ref/I}^{B^ref}`, rad/s².
    pub angular_acceleration_ref: Vector3<f64>,
}

impl AttitudeInputs {
    /// Regulation to a fixed attitude: command = reference, zero reference rates.
    pub fn regulate(
        attitude: UnitQuaternion<f64>,
        angular_velocity: Vector3<f64>,
        target: UnitQuaternion<f64>,
    ) -> Self {
        Self {
            attitude,
            angular_velocity,
            attitude_cmd: target,
            attitude_ref: target,
            angular_velocity_ref: Vector3::zeros(),
            angular_acceleration_ref: Vector3::zeros(),
        }
    }

    fn validate(&self) -> Result<(), AnnularError> {
        check_quat("attitude", &self.attitude)?;
        check_vec3("angular_velocity", &self.angular_velocity)?;
        check_quat("attitude_cmd", &self.attitude_cmd)?;
        check_quat("attitude_ref", &self.attitude_ref)?;
        check_vec3("angular_velocity_ref", &self.angular_velocity_ref)?;
        check_vec3("angular_acceleration_ref", &self.angular_acceleration_ref)
    }
}

/// What (48) produces, with the quantities of the proof for monitoring.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttitudeOutput {
    /// `τ^cmd`, body, N·m.
    pub torque: Vector3<f64>,
    /// Error `q_{B̂}^{B^cmd}` (44), hemisphere `q₀ ≥ 0`.
    pub error: UnitQuaternion<f64>,
    /// Its decomposition (A12).
    pub decomposition: TiltTwist,
    /// `ω_{B̂/B^ref}^{B̂}`, rad/s.
    pub rate_error: Vector3<f64>,
    /// `V` (A19) of this error.
    pub lyapunov: f64,
}

/// `q_{B̂}^{B^cmd} = (q_{B^cmd}^I)⁻¹ ⊙ q_{B̂}^I` (44), in the hemisphere `q₀ ≥ 0`.
pub fn attitude_error(
    attitude: &UnitQuaternion<f64>,
    attitude_cmd: &UnitQuaternion<f64>,
) -> UnitQuaternion<f64> {
    let q = attitude_cmd.inverse() * attitude;
    if q.w < 0.0 {
        UnitQuaternion::new_unchecked(-q.into_inner())
    } else {
        q
    }
}

/// Lyapunov function (A19): `½ ω_eᵀ J ω_e + 2k_tilt (1 − q_{tilt,0}) + 2k_ψ (1 − q₀)` for the
/// error `q` (taken as given: pass it in the hemisphere the law uses) and rate error `ω_e`.
pub fn lyapunov(
    params: &AttitudeParams,
    error: &UnitQuaternion<f64>,
    rate_error: &Vector3<f64>,
) -> f64 {
    let d = tilt_twist(error);
    0.5 * rate_error.dot(&(params.inertia * rate_error))
        + 2.0 * params.k_tilt * (1.0 - d.tilt.w)
        + 2.0 * params.k_twist * (1.0 - error.w)
}

/// The control law (48) (pure function; the attitude loop has no memory).
pub fn attitude_control(
    params: &AttitudeParams,
    inputs: &AttitudeInputs,
) -> Result<AttitudeOutput, AnnularError> {
    control_law(params, inputs, tilt_twist)
}

/// (48) with a given tilt–twist split (the tests run it with (A12) verbatim too).
fn control_law(
    params: &AttitudeParams,
    inputs: &AttitudeInputs,
    split: fn(&UnitQuaternion<f64>) -> TiltTwist,
) -> Result<AttitudeOutput, AnnularError> {
    inputs.validate()?;
    let q = attitude_error(&inputs.attitude, &inputs.attitude_cmd);
    let d = split(&q);
    // R_{B^ref}^{B̂}: reference-frame coordinates → estimated body coordinates.
    let ref_to_body = inputs.attitude.inverse() * inputs.attitude_ref;
    let w_ref = ref_to_body * inputs.angular_velocity_ref;
    let rate_error = inputs.angular_velocity - w_ref;
    let j = &params.inertia;
    let feedback =
        -params.k_tilt * d.tilt.imag() - params.k_twist * q.imag() - params.k_d * rate_error;
    let feedforward =
        w_ref.cross(&(j * w_ref)) + j * (ref_to_body * inputs.angular_acceleration_ref);
    let torque = feedback + feedforward;
    check_vec3("torque (output)", &torque)?;
    Ok(AttitudeOutput {
        torque,
        error: q,
        decomposition: d,
        rate_error,
        lyapunov: lyapunov(params, &q, &rate_error),
    })
}

/// The attitude loop as a block with the common `new`/`reset`/`step` interface. It holds only
/// its parameters: (48) is static.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttitudeController {
    params: AttitudeParams,
}

impl AttitudeController {
    pub fn new(params: AttitudeParams) -> Result<Self, AnnularError> {
        params.validate()?;
        Ok(Self { params })
    }

    pub fn params(&self) -> &AttitudeParams {
        &self.params
    }

    /// Nothing to forget; present for the common interface.
    pub fn reset(&mut self) {}

    /// (48) at this sample; `dt` is checked (finite, > 0) but the law does not use it.
    pub fn step(
        &mut self,
        dt: f64,
        inputs: &AttitudeInputs,
    ) -> Result<AttitudeOutput, AnnularError> {
        check_scalar("dt", dt)?;
        super::check_dt(dt)?;
        attitude_control(&self.params, inputs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    /// xorshift64*: deterministic test randomness without a dev-dependency.
    struct Rng(u64);
    impl Rng {
        fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn normal(&mut self) -> f64 {
            let (u, v) = (self.uniform().max(1e-300), self.uniform());
            (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
        }
        fn quaternion(&mut self) -> UnitQuaternion<f64> {
            UnitQuaternion::from_quaternion(Quaternion::new(
                self.normal(),
                self.normal(),
                self.normal(),
                self.normal(),
            ))
        }
    }

    fn test_params() -> AttitudeParams {
        // Annular-wing-like inertia (symmetric about k_B: J_xx = J_yy < J_zz), not diagonal
        // to exercise (A23) for a general symmetric J.
        let j = Matrix3::new(
            0.012, 0.0004, -0.0002, //
            0.0004, 0.011, 0.0003, //
            -0.0002, 0.0003, 0.021,
        );
        AttitudeParams::for_inertia(j).unwrap()
    }

    fn same_rotation(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
        (a.coords - b.coords)
            .norm()
            .min((a.coords + b.coords).norm())
    }

    #[test]
    fn tilt_twist_decomposition_satisfies_a10_a11() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for _ in 0..10_000 {
            let q = rng.quaternion();
            for (order_45, d) in [(true, tilt_twist(&q)), (false, tilt_twist_a12(&q))] {
                // Factor order: (45) q = twist ⊙ tilt; (A12) q = tilt ⊙ twist.
                let prod = if order_45 {
                    d.twist * d.tilt
                } else {
                    d.tilt * d.twist
                };
                let diff = same_rotation(&prod, &q);
                assert!(diff < 1e-12, "q ≠ product ({order_45}): {diff}");
                // (A11): tilt has no component about the thrust axis; twist is purely about it.
                assert!(d.tilt.k.abs() < 1e-15, "tilt z component {}", d.tilt.k);
                assert!(d.tilt.w >= 0.0);
                assert!(d.twist.i.abs() < 1e-15 && d.twist.j.abs() < 1e-15);
                assert_relative_eq!(d.tilt.coords.norm(), 1.0, epsilon = 1e-14);
                assert_relative_eq!(d.twist.coords.norm(), 1.0, epsilon = 1e-14);
                let e3 = Vector3::z();
                if order_45 {
                    // (A10) for this order: R(q)ᵀ k_B = R(p)ᵀ k_B.
                    assert_relative_eq!(q.inverse() * e3, d.tilt.inverse() * e3, epsilon = 1e-12);
                } else {
                    // (A10) verbatim: R(q) k_B = R(p) k_B.
                    assert_relative_eq!(q * e3, d.tilt * e3, epsilon = 1e-12);
                }
                // The tilt is the angle between the thrust axes.
                let angle = (q * e3).z.clamp(-1.0, 1.0).acos();
                assert_relative_eq!(d.tilt_angle(), angle, epsilon = 1e-7);
                // The tilt does not depend on the sign of q.
                let dn = if order_45 {
                    tilt_twist(&UnitQuaternion::new_unchecked(-q.into_inner()))
                } else {
                    tilt_twist_a12(&UnitQuaternion::new_unchecked(-q.into_inner()))
                };
                assert_relative_eq!(dn.tilt.coords, d.tilt.coords, epsilon = 1e-15);
            }
            // (A12) on the inverse is the factor-wise inverse of the (45) split.
            let (d, di) = (tilt_twist(&q), tilt_twist_a12(&q.inverse()));
            assert!(same_rotation(&di.tilt, &d.tilt.inverse()) < 1e-12);
            assert!(same_rotation(&di.twist, &d.twist.inverse()) < 1e-12);
        }
        // Known case: tilt 170° about i_B, then twist 90°.
        let t = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.5 * PI);
        let p = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 170f64.to_radians());
        let d = tilt_twist(&(t * p));
        assert_relative_eq!(d.tilt_angle(), 170f64.to_radians(), epsilon = 1e-12);
        assert_relative_eq!(d.twist_angle(), 0.5 * PI, epsilon = 1e-12);
        assert!(same_rotation(&d.tilt, &p) < 1e-12);
        // 180° tilt: defined, identity twist.
        let d = tilt_twist(&UnitQuaternion::from_axis_angle(&Vector3::y_axis(), PI));
        assert_eq!(d.twist, UnitQuaternion::identity());
        assert_relative_eq!(d.tilt_angle(), PI, epsilon = 1e-12);
    }

    /// Closed loop (A15) + (48), RK4 with the law evaluated at every stage (the continuous
    /// closed loop of Appendix C). Returns the Lyapunov values at every step.
    type Split = fn(&UnitQuaternion<f64>) -> TiltTwist;

    fn simulate(
        split: Split,
        params: &AttitudeParams,
        q0: UnitQuaternion<f64>,
        w0: Vector3<f64>,
        reference: impl Fn(f64) -> (UnitQuaternion<f64>, Vector3<f64>),
        dt: f64,
        t_end: f64,
    ) -> (Vec<f64>, UnitQuaternion<f64>, Vector3<f64>) {
        let j = params.inertia;
        let j_inv = j.try_inverse().unwrap();
        let deriv = |t: f64, q: &UnitQuaternion<f64>, w: &Vector3<f64>| {
            let (q_ref, w_ref) = reference(t);
            let inp = AttitudeInputs {
                attitude: *q,
                angular_velocity: *w,
                attitude_cmd: q_ref,
                attitude_ref: q_ref,
                angular_velocity_ref: w_ref,
                angular_acceleration_ref: Vector3::zeros(),
            };
            let tau = control_law(params, &inp, split).unwrap().torque;
            let qd = q.into_inner() * Quaternion::from_imag(*w) * 0.5;
            let wd = j_inv * (tau - w.cross(&(j * w)));
            (qd, wd)
        };
        let v_of = |t: f64, q: &UnitQuaternion<f64>, w: &Vector3<f64>| {
            let (q_ref, w_ref) = reference(t);
            control_law(
                params,
                &AttitudeInputs {
                    attitude: *q,
                    angular_velocity: *w,
                    attitude_cmd: q_ref,
                    attitude_ref: q_ref,
                    angular_velocity_ref: w_ref,
                    angular_acceleration_ref: Vector3::zeros(),
                },
                split,
            )
            .unwrap()
            .lyapunov
        };
        let (mut q, mut w) = (q0, w0);
        let mut vs = vec![v_of(0.0, &q, &w)];
        let n = (t_end / dt).round() as usize;
        for k in 0..n {
            let t = k as f64 * dt;
            let add = |q: &UnitQuaternion<f64>, dq: &Quaternion<f64>, s: f64| {
                UnitQuaternion::new_normalize(q.into_inner() + dq * s)
            };
            let (k1q, k1w) = deriv(t, &q, &w);
            let (k2q, k2w) = deriv(
                t + 0.5 * dt,
                &add(&q, &k1q, 0.5 * dt),
                &(w + k1w * 0.5 * dt),
            );
            let (k3q, k3w) = deriv(
                t + 0.5 * dt,
                &add(&q, &k2q, 0.5 * dt),
                &(w + k2w * 0.5 * dt),
            );
            let (k4q, k4w) = deriv(t + dt, &add(&q, &k3q, dt), &(w + k3w * dt));
            let dq = (k1q + k2q * 2.0 + k3q * 2.0 + k4q) / 6.0;
            q = add(&q, &dq, dt);
            w += (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (dt / 6.0);
            vs.push(v_of(t + dt, &q, &w));
        }
        (vs, q, w)
    }

    fn assert_non_increasing(vs: &[f64], tol: f64) {
        for (k, pair) in vs.windows(2).enumerate() {
            assert!(
                pair[1] <= pair[0] + tol,
                "V increased at step {k}: {} → {} (+{:e})",
                pair[0],
                pair[1],
                pair[1] - pair[0]
            );
        }
    }

    #[test]
    fn lyapunov_non_increasing_in_recovery_from_170_deg_tilt() {
        let params = test_params();
        let target = super::super::hover_attitude(0.4);
        // Error q = twist(90°) ⊙ tilt(170° about an axis ⊥ k_B), plus an initial spin.
        let tilt = UnitQuaternion::from_axis_angle(
            &nalgebra::Unit::new_normalize(Vector3::new(1.0, 0.6, 0.0)),
            170f64.to_radians(),
        );
        let twist = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.5 * PI);
        let q0 = target * twist * tilt;
        let w0 = Vector3::new(1.0, -2.0, 0.5);
        let hold = |_| (target, Vector3::zeros());
        let (vs, q, w) = simulate(tilt_twist, &params, q0, w0, hold, 1e-4, 6.0);
        assert_non_increasing(&vs, 1e-10 * vs[0]);
        // And it recovers.
        let err = attitude_error(&q, &target);
        assert!(tilt_twist(&err).tilt_angle() < 1e-3, "tilt not recovered");
        assert!(err.angle() < 1e-2, "twist not recovered: {}", err.angle());
        assert!(w.norm() < 1e-2);
        assert!(vs.last().unwrap() < &(1e-4 * vs[0]));

        // The test discriminates: with (A12) verbatim in (48) (the factor order that does not
        // match (A13)–(A14), see the module notes) V rises at this large twist.
        let (vs, _, _) = simulate(tilt_twist_a12, &params, q0, w0, hold, 1e-4, 0.5);
        let rise = vs.windows(2).map(|p| p[1] - p[0]).fold(f64::MIN, f64::max);
        assert!(
            rise > 1e-6 * vs[0],
            "(A12) verbatim did not raise V: {rise}"
        );
    }

    #[test]
    fn lyapunov_non_increasing_tracking_a_spinning_reference() {
        let params = test_params();
        let w_ref = Vector3::new(0.8, -0.3, 1.5);
        let q_ref0 = UnitQuaternion::from_euler_angles(0.2, 0.1, -0.5);
        let reference = move |t: f64| (q_ref0 * UnitQuaternion::from_scaled_axis(w_ref * t), w_ref);
        let q0 = q_ref0
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 2.5)
            * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -1.0);
        let (vs, _, _) = simulate(
            tilt_twist,
            &params,
            q0,
            Vector3::zeros(),
            reference,
            1e-4,
            4.0,
        );
        assert_non_increasing(&vs, 1e-10 * vs[0]);
        assert!(vs.last().unwrap() < &(1e-3 * vs[0]));
    }

    #[test]
    fn attitude_law_pieces() {
        let params = test_params();
        let target = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
        // At the target with zero rates: zero torque.
        let out = attitude_control(
            &params,
            &AttitudeInputs::regulate(target, Vector3::zeros(), target),
        )
        .unwrap();
        assert!(out.torque.norm() < 1e-15 && out.lyapunov.abs() < 1e-15);
        // Pure twist error: only k_ψ acts, about k_B.
        let twisted = target * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3);
        let out = attitude_control(
            &params,
            &AttitudeInputs::regulate(twisted, Vector3::zeros(), target),
        )
        .unwrap();
        assert_relative_eq!(
            out.torque,
            Vector3::new(0.0, 0.0, -params.k_twist * (0.15f64).sin()),
            epsilon = 1e-14
        );
        // Pure tilt error about i_B: both gains act.
        let tilted = target * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.3);
        let out = attitude_control(
            &params,
            &AttitudeInputs::regulate(tilted, Vector3::zeros(), target),
        )
        .unwrap();
        assert_relative_eq!(
            out.torque,
            Vector3::new(
                -(params.k_tilt + params.k_twist) * (0.15f64).sin(),
                0.0,
                0.0
            ),
            epsilon = 1e-14
        );
        // Feed-forward alone (body on the reference): ω×Jω + J ω̇.
        let w = Vector3::new(1.0, 2.0, -0.5);
        let wd = Vector3::new(-3.0, 0.5, 2.0);
        let inp = AttitudeInputs {
            attitude: target,
            angular_velocity: w,
            attitude_cmd: target,
            attitude_ref: target,
            angular_velocity_ref: w,
            angular_acceleration_ref: wd,
        };
        let out = attitude_control(&params, &inp).unwrap();
        let j = params.inertia;
        assert_relative_eq!(out.torque, w.cross(&(j * w)) + j * wd, epsilon = 1e-14);
        // Bad input is named.
        let mut bad = inp;
        bad.angular_velocity.y = f64::NAN;
        let e = attitude_control(&params, &bad).unwrap_err();
        assert!(e.to_string().contains("angular_velocity"), "{e}");
        let mut c = AttitudeController::new(params).unwrap();
        assert!(c.step(-1.0, &inp).is_err());
        assert!(c.step(0.002, &inp).is_ok());
        assert!(
            AttitudeParams::design(j, 1.0, 10.0, 0.7).is_err(),
            "k_tilt < 0 accepted"
        );
    }
}
