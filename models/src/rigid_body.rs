//! Rigid body on SO(3): the airframe dynamics of Lu et al. (2023), §3.2, eq. (1a)–(1d).
//!
//! Frames (ARCHITECTURE.md §3): world NED, body FRD with `x_b` the nose and thrust axis. The
//! attitude is a Hamilton unit quaternion `q` rotating body vectors into world coordinates, so
//! `R = q.to_rotation_matrix() = [x_b y_b z_b]` (the paper calls the same matrix "inertial to
//! body", but uses it as body→world in `R e1`, which is what is implemented here).
//!
//! The 13-element state array is the FMI state order `p(3) v(3) q(w,x,y,z)(4) ω(3)`. All
//! functions here are allocation-free: they run inside a ≤2 µs FMU step.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::dual::{DualScalar, lift3};
use crate::limits;

/// A parameter that failed [`RigidBodyParams::validate`]; names the field and its value so the
/// FMU layer can report it through the FMI logger.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RigidBodyError {
    #[error("invalid rigid-body parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

fn invalid(field: &'static str, value: String, reason: impl Into<String>) -> RigidBodyError {
    RigidBodyError::InvalidParameter {
        field,
        value,
        reason: reason.into(),
    }
}

fn fmt_matrix(m: &Matrix3<f64>) -> String {
    format!(
        "[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]",
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 0)],
        m[(1, 1)],
        m[(1, 2)],
        m[(2, 0)],
        m[(2, 1)],
        m[(2, 2)]
    )
}

fn fmt_vector(v: &Vector3<f64>) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

/// Mass properties and gravity of eq. (1): `m`, `J` (body FRD, about the centre of mass, kg·m²)
/// and `g` (world NED, m/s², nominally `[0, 0, 9.81]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidBodyParams {
    pub mass: f64,
    pub inertia: Matrix3<f64>,
    pub gravity: Vector3<f64>,
}

impl RigidBodyParams {
    /// Checks that the parameters describe a physical rigid body: `mass` in
    /// [`limits::MASS`]; `inertia` with its diagonal in [`limits::INERTIA`] and the rest in
    /// [`limits::INERTIA_PRODUCT`], symmetric, positive definite and with principal moments
    /// obeying the triangle inequalities `J_i + J_j ≥ J_k` (true of every real mass
    /// distribution); each `gravity` component in [`limits::GRAVITY`]. The error names the
    /// offending field and its value.
    pub fn validate(&self) -> Result<(), RigidBodyError> {
        limits::check(self.mass, &limits::MASS, "kg")
            .map_err(|r| invalid("mass", self.mass.to_string(), r))?;
        let j = &self.inertia;
        let jv = || fmt_matrix(j);
        for r in 0..3 {
            for c in 0..3 {
                let (range, what) = if r == c {
                    (&limits::INERTIA, "moments of inertia (diagonal)")
                } else {
                    (&limits::INERTIA_PRODUCT, "products of inertia")
                };
                limits::check(j[(r, c)], range, "kg·m²")
                    .map_err(|reason| invalid("inertia", jv(), format!("{what} {reason}")))?;
            }
        }
        let scale = j.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        if scale == 0.0 {
            return Err(invalid("inertia", jv(), "must be positive definite"));
        }
        let asym = (j - j.transpose())
            .iter()
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        if asym > 1e-9 * scale {
            return Err(invalid(
                "inertia",
                jv(),
                "must be symmetric (products of inertia J_ij = J_ji)",
            ));
        }
        let mut ev = j.symmetric_eigenvalues();
        ev.as_mut_slice().sort_by(f64::total_cmp);
        if ev[0] <= 1e-12 * scale {
            return Err(invalid(
                "inertia",
                jv(),
                format!(
                    "must be positive definite (principal moments {})",
                    fmt_vector(&ev)
                ),
            ));
        }
        // Sorted λ0 ≤ λ1 ≤ λ2: only λ0 + λ1 ≥ λ2 can fail. A flat plate has equality, so
        // allow a rounding tolerance.
        if ev[0] + ev[1] < ev[2] * (1.0 - 1e-9) {
            return Err(invalid(
                "inertia",
                jv(),
                format!(
                    "principal moments {} violate the triangle inequality J1 + J2 ≥ J3",
                    fmt_vector(&ev)
                ),
            ));
        }
        for g in self.gravity.iter() {
            limits::check(*g, &limits::GRAVITY, "m/s² per component")
                .map_err(|r| invalid("gravity", fmt_vector(&self.gravity), r))?;
        }
        Ok(())
    }
}

/// State of eq. (2a): position and velocity in world NED, attitude (body→world), and body rate
/// `ω` in body FRD.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RigidBodyState {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub attitude: UnitQuaternion<f64>,
    pub angular_velocity: Vector3<f64>,
}

impl Default for RigidBodyState {
    /// At rest at the origin, level (body axes = world axes).
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            attitude: UnitQuaternion::identity(),
            angular_velocity: Vector3::zeros(),
        }
    }
}

/// Normalises a raw `(w, x, y, z)` quaternion; zero or non-finite norm gives the identity
/// (ARCHITECTURE.md §4.8: a zero quaternion input is treated as the identity).
///
/// Generic: the dual part is that of `q/|q|` (the identity branch is a constant).
#[inline]
pub fn normalized_quaternion<T: DualScalar>(w: T, x: T, y: T, z: T) -> UnitQuaternion<T> {
    let q = Quaternion::new(w, x, y, z);
    let n = q.norm();
    if n.re() > 0.0 && n.re().is_finite() {
        UnitQuaternion::new_unchecked(q / n)
    } else {
        UnitQuaternion::identity()
    }
}

impl RigidBodyState {
    /// Length of the state array: `p(3) v(3) q(w,x,y,z)(4) ω(3)`, the FMI state order.
    pub const DIM: usize = 13;

    /// The state as the FMI state array `p v q(w,x,y,z) ω`.
    pub fn to_array(&self) -> [f64; 13] {
        let p = &self.position;
        let v = &self.velocity;
        let q = self.attitude.quaternion();
        let w = &self.angular_velocity;
        [
            p.x, p.y, p.z, v.x, v.y, v.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z,
        ]
    }

    /// Inverse of [`to_array`](Self::to_array); the quaternion is normalised (a zero or
    /// non-finite one becomes the identity), so the result is always on the manifold.
    pub fn from_array(x: &[f64; 13]) -> Self {
        Self {
            position: Vector3::new(x[0], x[1], x[2]),
            velocity: Vector3::new(x[3], x[4], x[5]),
            attitude: normalized_quaternion(x[6], x[7], x[8], x[9]),
            angular_velocity: Vector3::new(x[10], x[11], x[12]),
        }
    }
}

/// Body-frame inputs of eq. (1): thrust along x_b in N, control torque, aero force and moment (all body FRD).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BodyWrench {
    /// Thrust `T = m a_T` along `x_b`, N.
    pub thrust: f64,
    /// Actuator torque `τ`, N·m, body FRD.
    pub torque: Vector3<f64>,
    /// Aerodynamic force `f_a`, N, body FRD (eq. (3)).
    pub aero_force: Vector3<f64>,
    /// Aerodynamic moment `M_a`, N·m, body FRD (eq. (4)).
    pub aero_moment: Vector3<f64>,
}

impl BodyWrench {
    /// Length of the input array `T τ(3) f_a(3) M_a(3)`.
    pub const DIM: usize = 10;

    /// The wrench as the array `T τ(3) f_a(3) M_a(3)`, the input order of the
    /// `tailsitter_dynamics` unit and of [`derivatives_generic`].
    pub fn to_array(&self) -> [f64; 10] {
        let (t, f, m) = (&self.torque, &self.aero_force, &self.aero_moment);
        [self.thrust, t.x, t.y, t.z, f.x, f.y, f.z, m.x, m.y, m.z]
    }
}

/// Body-frame specific force `(T e1 + f_a) / m`: the non-gravitational acceleration of eq. (1b)
/// before rotation by `R`, i.e. what an ideal accelerometer at the centre of mass reads.
#[inline]
pub fn specific_force(p: &RigidBodyParams, u: &BodyWrench) -> Vector3<f64> {
    specific_force_generic(p, &u.to_array())
}

/// [`specific_force`] over any [`DualScalar`], for the wrench array of
/// [`BodyWrench::to_array`]: linear in the inputs.
#[inline]
pub fn specific_force_generic<T: DualScalar>(p: &RigidBodyParams, u: &[T; 10]) -> Vector3<T> {
    (Vector3::new(u[0], T::zero(), T::zero()) + Vector3::new(u[4], u[5], u[6])) / T::from(p.mass)
}

/// Time derivative of the FMI state array under eq. (1), for constant inputs `u`.
///
/// Works on the raw array, as an ODE solver hands it over: `q` is normalised only to build
/// `R`, while `q̇` uses the raw `q` (its norm is then a first integral, `q·q̇ = 0`).
#[inline]
pub fn derivatives(p: &RigidBodyParams, x: &[f64; 13], u: &BodyWrench) -> [f64; 13] {
    derivatives_generic(p, x, &u.to_array())
}

/// [`derivatives`] over any [`DualScalar`] (Lu et al. 2023, eq. (1a)–(1d)), with the inputs
/// as the array of [`BodyWrench::to_array`]. Smooth in the state and inputs except at the
/// zero quaternion (the identity attitude is then a constant branch).
#[inline]
pub fn derivatives_generic<T: DualScalar>(
    p: &RigidBodyParams,
    x: &[T; 13],
    u: &[T; 10],
) -> [T; 13] {
    let v = Vector3::new(x[3], x[4], x[5]);
    let q_raw = Quaternion::new(x[6], x[7], x[8], x[9]);
    let w = Vector3::new(x[10], x[11], x[12]);
    let r = normalized_quaternion(x[6], x[7], x[8], x[9]).to_rotation_matrix();
    let torque = Vector3::new(u[1], u[2], u[3]);
    let aero_moment = Vector3::new(u[7], u[8], u[9]);

    // (1a) ṗ = v.
    let p_dot = v;
    // (1b) v̇ = g + a_T R e1 + R f_a / m, with a_T = T/m: g + R (T e1 + f_a)/m.
    let v_dot = lift3::<T>(&p.gravity) + r * specific_force_generic(p, u);
    // (1c) Ṙ = R[ω] in quaternion form: q̇ = ½ q ⊗ (0, ω), ω in body axes.
    let q_dot = q_raw * Quaternion::from_imag(w) * T::from(0.5);
    // (1d) J ω̇ = τ + M_a − ω × Jω. A singular J (unvalidated params) gives NaN, not a panic.
    let jw = p.inertia.map(T::from) * w;
    let rhs = torque + aero_moment - w.cross(&jw);
    let w_dot = p
        .inertia
        .try_inverse()
        .map_or(Vector3::repeat(T::from(f64::NAN)), |j_inv| {
            j_inv.map(T::from) * rhs
        });

    [
        p_dot.x, p_dot.y, p_dot.z, v_dot.x, v_dot.y, v_dot.z, q_dot.w, q_dot.i, q_dot.j, q_dot.k,
        w_dot.x, w_dot.y, w_dot.z,
    ]
}

#[inline]
fn axpy(x: &[f64; 13], a: f64, k: &[f64; 13]) -> [f64; 13] {
    let mut out = *x;
    for (o, ki) in out.iter_mut().zip(k) {
        *o += a * ki;
    }
    out
}

/// One classic 4th-order Runge–Kutta step of eq. (1) over `h` seconds with inputs held
/// constant (zero-order hold, as in a co-simulation step). The quaternion is renormalised at
/// the end so the attitude stays on the manifold; that changes it by O(h⁵), so the order is kept.
pub fn rk4_step(p: &RigidBodyParams, x: &RigidBodyState, u: &BodyWrench, h: f64) -> RigidBodyState {
    let x0 = x.to_array();
    let k1 = derivatives(p, &x0, u);
    let k2 = derivatives(p, &axpy(&x0, 0.5 * h, &k1), u);
    let k3 = derivatives(p, &axpy(&x0, 0.5 * h, &k2), u);
    let k4 = derivatives(p, &axpy(&x0, h, &k3), u);
    let mut x1 = x0;
    for i in 0..13 {
        x1[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    RigidBodyState::from_array(&x1)
}

/// Total kinetic energy `½ m |v|² + ½ ωᵀ J ω` (conserved by eq. (1) without forces/torques).
pub fn kinetic_energy(p: &RigidBodyParams, x: &RigidBodyState) -> f64 {
    let w = &x.angular_velocity;
    0.5 * p.mass * x.velocity.norm_squared() + 0.5 * w.dot(&(p.inertia * w))
}

/// Angular momentum about the centre of mass in world axes, `R J ω` (conserved by eq. (1d)
/// when `τ + M_a = 0`).
pub fn angular_momentum_world(p: &RigidBodyParams, x: &RigidBodyState) -> Vector3<f64> {
    x.attitude * (p.inertia * x.angular_velocity)
}
