//! Boundary states from SE(3) poses (Lu et al. 2023 §8.2, eq. (63)–(64)): a position, a
//! velocity and an attitude give `p⁽⁰:⁴⁾` of a trajectory end.

use crate::flatness::Flatness;
use crate::trajectory::FlatOutput;
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// The body axes of a pose given the way the paper states its windows (§8.2): the velocity
/// `v` (non-zero), the angle of attack `α` between `x_b` and `v` (nose above `v` for α > 0),
/// and the bank `φ` of `y_b` about `v`, measured from the horizontal right of `v` (positive
/// right wing down; 180° is inverted). `heading` (rad from north) fixes "right" when `v` is
/// vertical. Returns `R = [x_b y_b z_b]`.
pub fn pose_rotation(velocity: &Vector3<f64>, alpha: f64, bank: f64, heading: f64) -> Matrix3<f64> {
    let d = velocity.normalize();
    let down = Vector3::z();
    let right = down
        .cross(&d)
        .try_normalize(1e-6)
        .unwrap_or_else(|| Vector3::new(-heading.sin(), heading.cos(), 0.0));
    // y_b: `right` turned about d by the bank; x_b: d turned about y_b by α (nose up).
    let y_b = right * bank.cos() + d.cross(&right) * bank.sin();
    let x_b = d * alpha.cos() + y_b.cross(&d) * alpha.sin();
    let z_b = x_b.cross(&y_b);
    Matrix3::from_columns(&[x_b, y_b, z_b])
}

/// `p⁽⁰:⁴⁾` at a pose: `a_T` minimises the total acceleration (63) within
/// `[a_T,min, a_T,max]` (64), `v̇` from the translational dynamics (1b) with the aerodynamic
/// force of the transform's aerodynamic model at zero body rate in the wind `wind`, jerk and snap 0.
/// Returns the state and the `a_T` chosen.
pub fn pose_state(
    position: &Vector3<f64>,
    velocity: &Vector3<f64>,
    rotation: &Matrix3<f64>,
    flatness: &Flatness,
    wind: &Vector3<f64>,
    thrust_accel: [f64; 2],
) -> (FlatOutput, f64) {
    let (aero, mass, gravity) = (
        flatness.aero(),
        flatness.params().mass,
        &flatness.params().gravity,
    );
    let attitude =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*rotation));
    let f_a = aero
        .evaluate(velocity, &attitude, &Vector3::zeros(), wind)
        .force_body;
    let other = rotation.transpose() * gravity + f_a / mass;
    // (63): ‖a_T e₁ + other‖ is least at a_T = −e₁ᵀ other; (64) clamps it.
    let a_t = (-other.x).clamp(thrust_accel[0], thrust_accel[1]);
    let acceleration = gravity + rotation * (Vector3::x() * a_t + f_a / mass);
    let state = FlatOutput {
        position: *position,
        velocity: *velocity,
        acceleration,
        jerk: Vector3::zeros(),
        snap: Vector3::zeros(),
    };
    (state, a_t)
}
