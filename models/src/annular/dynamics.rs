//! Rigid-body dynamics of the annular-wing quadrotor with rotor inertia, eq. (5)–(9).
//!
//! In the world frame NED (see the module docs of [`annular`](super) for the mapping from the
//! paper's z-up frame) and with the attitude `q` rotating body vectors into world (`R = R_B^I`):
//!
//! - (5) `ṗ = v`;
//! - (6) `m v̇ = R F^B + m g`, `F^B = F_W^B + Σ F_P^B` (the paper's `−m g^I` in its z-up frame is
//!   `+m g` with `g = (0, 0, 9.81)` in NED);
//! - (7) `Ṙ = R [ω×]`, as `q̇ = ½ q ⊗ (0, ω)`;
//! - (8) `J_B ω̇ = M^B − Σ J_P ω̇_{P_i/B} − ω × (J_B ω + Σ J_P ω_{P_i/B})`, where
//!   `M^B = M_W^B + Σ [M_P^B + p_{P_i/B} × F_P^B]` and `ω_{P_i/B} = (0, 0, s_i w_i)`;
//! - (9) `J_P ẇ_i = K_m (u_i − K_m w_i)/R_m − Q_i` (`motor.rs`).
//!
//! The state carries the rotor speed magnitudes `w_i = |Ω_i|`; the spin `s_i` of
//! `AnnularParams::rotor_spin` gives the direction. The aerodynamic loads are inputs
//! ([`AnnularInput`]), so that the wing and propeller units can be separate FMUs (ARCHITECTURE.md
//! §5); [`plant_input`] and [`rk4_step_closed`] compute them here for a self-contained plant.

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::motor;
use super::noise::WingCoefficientNoise;
use super::params::AnnularParams;
use super::propeller::rotor_loads;
use super::wing::wing_loads;
use crate::dual::{DualScalar, acos, clamp, lift3, max_c, min_c};
use crate::rigid_body::normalized_quaternion;

/// State of eq. (5)–(9).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnnularState {
    /// `p_{B/I}`, world NED, m.
    pub position: Vector3<f64>,
    /// `v_{B/I}`, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// Body → world rotation (Hamilton).
    pub attitude: UnitQuaternion<f64>,
    /// `ω_{B/I}^B`, body frame, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// Rotor speed magnitudes `|Ω_i|`, rad/s.
    pub rotor_speed: Vector4<f64>,
}

impl Default for AnnularState {
    /// At rest at the origin, rotors stopped, `k_B` pointing up (−z NED, the vehicle standing
    /// on its tail as for take-off): a half turn about `x`, `R = diag(1, −1, −1)`.
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            attitude: UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
            angular_velocity: Vector3::zeros(),
            rotor_speed: Vector4::zeros(),
        }
    }
}

impl AnnularState {
    /// Length of the state array: `p(3) v(3) q(w,x,y,z)(4) ω(3) w(4)`.
    pub const DIM: usize = 17;

    /// The state as the array `p v q(w,x,y,z) ω w`.
    pub fn to_array(&self) -> [f64; 17] {
        let (p, v, w, r) = (
            &self.position,
            &self.velocity,
            &self.angular_velocity,
            &self.rotor_speed,
        );
        let q = self.attitude.quaternion();
        [
            p.x, p.y, p.z, v.x, v.y, v.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z, r[0], r[1], r[2], r[3],
        ]
    }

    /// Inverse of [`to_array`](Self::to_array); the quaternion is normalised (zero or
    /// non-finite norm gives the identity, ARCHITECTURE.md §4.8).
    pub fn from_array(x: &[f64; 17]) -> Self {
        let q = Quaternion::new(x[6], x[7], x[8], x[9]);
        let n = q.norm();
        let attitude = if n > 0.0 && n.is_finite() {
            UnitQuaternion::new_unchecked(q / n)
        } else {
            UnitQuaternion::identity()
        };
        Self {
            position: Vector3::new(x[0], x[1], x[2]),
            velocity: Vector3::new(x[3], x[4], x[5]),
            attitude,
            angular_velocity: Vector3::new(x[10], x[11], x[12]),
            rotor_speed: Vector4::new(x[13], x[14], x[15], x[16]),
        }
    }

    /// Air velocity relative to the body in body axes, eq. (1): `R^T (v_{A/I} − v_{B/I})`,
    /// for the wind `wind_world` (velocity of the air, NED).
    pub fn air_velocity_body(&self, wind_world: Vector3<f64>) -> Vector3<f64> {
        self.attitude
            .inverse_transform_vector(&(wind_world - self.velocity))
    }
}

/// Inputs of eq. (5)–(9), held over a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AnnularInput {
    /// Motor voltages `u_i` of eq. (9), V (magnitudes, in each rotor's spin direction). The
    /// plant clamps them to `[0, supply_voltage]`; a NaN entry counts as 0 (motor off).
    pub motor_input: Vector4<f64>,
    /// External force `F_W^B + Σ F_P^B` (wing and propellers), N, body frame.
    pub force_body: Vector3<f64>,
    /// External moment about the centre of mass, `M_W^B + Σ [M_P^B + p × F_P^B]`, N·m, body
    /// frame (it includes the rotors' aerodynamic torques `M_PQ`).
    pub moment_body: Vector3<f64>,
    /// Aerodynamic drag torque `Q_i` on each rotor, opposing its rotation, N·m (the load of
    /// eq. (9); `RotorLoads::drag_torque`).
    pub rotor_torque: Vector4<f64>,
}

impl AnnularInput {
    /// Length of the input array `u(4) F(3) M(3) Q(4)`.
    pub const DIM: usize = 14;

    /// The inputs as the array `motor_input(4) force_body(3) moment_body(3) rotor_torque(4)`,
    /// the input order of [`derivatives_generic`].
    pub fn to_array(&self) -> [f64; 14] {
        let (u, f, m, q) = (
            &self.motor_input,
            &self.force_body,
            &self.moment_body,
            &self.rotor_torque,
        );
        [
            u[0], u[1], u[2], u[3], f.x, f.y, f.z, m.x, m.y, m.z, q[0], q[1], q[2], q[3],
        ]
    }
}

/// Time derivative of [`AnnularState`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnnularDerivative {
    /// `ṗ = v`, m/s.
    pub position: Vector3<f64>,
    /// `v̇`, m/s².
    pub velocity: Vector3<f64>,
    /// `q̇ = ½ q ⊗ (0, ω)`, 1/s (not a unit quaternion).
    pub attitude: Quaternion<f64>,
    /// `ω̇`, rad/s².
    pub angular_velocity: Vector3<f64>,
    /// `ẇ_i`, rad/s².
    pub rotor_speed: Vector4<f64>,
}

impl AnnularDerivative {
    /// The derivative in the order of [`AnnularState::to_array`].
    pub fn to_array(&self) -> [f64; 17] {
        let (p, v, w, r) = (
            &self.position,
            &self.velocity,
            &self.angular_velocity,
            &self.rotor_speed,
        );
        let q = &self.attitude;
        [
            p.x, p.y, p.z, v.x, v.y, v.z, q.w, q.i, q.j, q.k, w.x, w.y, w.z, r[0], r[1], r[2], r[3],
        ]
    }
}

/// Clamps a motor voltage to what the ESC can apply; NaN → 0. `max`/`min` rather than
/// `clamp`, which panics on a NaN bound (unvalidated parameters). Generic: a clamped voltage
/// has a zero derivative.
#[inline]
fn applied_voltage<T: DualScalar>(p: &AnnularParams, u: T) -> T {
    min_c(max_c(u, 0.0), p.supply_voltage)
}

/// Right-hand side of eq. (5)–(9) for the state `x` and inputs `u`.
pub fn derivatives(p: &AnnularParams, x: &AnnularState, u: &AnnularInput) -> AnnularDerivative {
    let d = rates(p, &x.to_array(), &x.attitude, &u.to_array());
    let v = |k: usize| Vector3::new(d[k], d[k + 1], d[k + 2]);
    AnnularDerivative {
        position: v(0),
        velocity: v(3),
        attitude: Quaternion::new(d[6], d[7], d[8], d[9]),
        angular_velocity: v(10),
        rotor_speed: Vector4::new(d[13], d[14], d[15], d[16]),
    }
}

/// The right-hand side of eq. (5)–(9) on the raw state array `x` (the order of
/// [`AnnularState::to_array`]) with the inputs of [`AnnularInput::to_array`], over any
/// [`DualScalar`]: what the `annular_dynamics` unit evaluates. As an ODE solver holds it, the
/// quaternion is normalised for the rotation of eq. (6) while `q̇ = ½ q ⊗ (0, ω)` uses the raw
/// `q` (a zero quaternion reads as the identity, a constant). Smooth except at the voltage
/// clamps `[0, supply_voltage]`, where a clamped voltage has a zero derivative.
pub fn derivatives_generic<T: DualScalar>(p: &AnnularParams, x: &[T; 17], u: &[T; 14]) -> [T; 17] {
    let attitude = normalized_quaternion(x[6], x[7], x[8], x[9]);
    rates(p, x, &attitude, u)
}

/// Tilt angle eq. (71) in NED, `arccos(−R_{2,2})`: the angle between `k_B` and up, rad, over
/// any [`DualScalar`]. At zero tilt (and upside down) it is a cone point of the attitude and
/// the dual part is 0.
pub fn tilt_generic<T: DualScalar>(attitude: &UnitQuaternion<T>) -> T {
    let k_b = attitude.transform_vector(&Vector3::z());
    acos(clamp(-k_b.z, -1.0, 1.0))
}

/// Eq. (5)–(9) with the rotation of `attitude` and `q̇` from the raw quaternion `x[6..10]`.
fn rates<T: DualScalar>(
    p: &AnnularParams,
    x: &[T; 17],
    attitude: &UnitQuaternion<T>,
    u: &[T; 14],
) -> [T; 17] {
    let w = Vector3::new(x[10], x[11], x[12]);
    // (9): rotor accelerations first; (8) needs them for the reaction −J_P ω̇_{P_i/B}.
    let mut rotor_dot = [T::zero(); 4];
    let mut h_rotor = T::zero(); // Σ J_P s_i w_i, along k_B
    let mut h_rotor_dot = T::zero();
    for i in 0..4 {
        let ui = applied_voltage(p, u[i]);
        rotor_dot[i] = motor::rotor_acceleration_generic(p, x[13 + i], ui, u[10 + i]);
        h_rotor += x[13 + i] * (p.rotor_inertia * p.rotor_spin[i]);
        h_rotor_dot += rotor_dot[i] * (p.rotor_inertia * p.rotor_spin[i]);
    }
    // (6): m v̇ = R F + m g (NED).
    let force = Vector3::new(u[4], u[5], u[6]);
    let v_dot = lift3::<T>(&p.gravity) + attitude.transform_vector(&force) / T::from(p.mass);
    // (7): q̇ = ½ q ⊗ (0, ω).
    let q_dot = Quaternion::new(x[6], x[7], x[8], x[9]) * Quaternion::from_imag(w) * T::from(0.5);
    // (8). A singular J (unvalidated params) gives NaN, not a panic.
    let h = p.inertia.map(T::from) * w + Vector3::new(T::zero(), T::zero(), h_rotor);
    let moment = Vector3::new(u[7], u[8], u[9]);
    let rhs = moment - Vector3::new(T::zero(), T::zero(), h_rotor_dot) - w.cross(&h);
    let w_dot = p
        .inertia
        .try_inverse()
        .map_or(Vector3::repeat(T::from(f64::NAN)), |j_inv| {
            j_inv.map(T::from) * rhs
        });
    [
        x[3],
        x[4],
        x[5],
        v_dot.x,
        v_dot.y,
        v_dot.z,
        q_dot.w,
        q_dot.i,
        q_dot.j,
        q_dot.k,
        w_dot.x,
        w_dot.y,
        w_dot.z,
        rotor_dot[0],
        rotor_dot[1],
        rotor_dot[2],
        rotor_dot[3],
    ]
}

/// Sum of the wing (eq. (11)–(15), with the coefficient noise `wing_noise`) and propeller
/// (eq. (26)–(33)) loads for the state `x` in the wind `wind_world` (NED, m/s):
/// `(F^B, M^B)`, body frame, N and N·m about the centre of mass, as eq. (6) and (8) use them.
pub fn aero_and_propulsion_loads(
    p: &AnnularParams,
    x: &AnnularState,
    wind_world: Vector3<f64>,
    wing_noise: &WingCoefficientNoise,
) -> (Vector3<f64>, Vector3<f64>) {
    let i = plant_input(p, x, wind_world, wing_noise, Vector4::zeros());
    (i.force_body, i.moment_body)
}

/// The complete [`AnnularInput`] for the state `x`: the loads of
/// [`aero_and_propulsion_loads`], the rotors' drag torques, and the motor voltages
/// `motor_input`.
pub fn plant_input(
    p: &AnnularParams,
    x: &AnnularState,
    wind_world: Vector3<f64>,
    wing_noise: &WingCoefficientNoise,
    motor_input: Vector4<f64>,
) -> AnnularInput {
    let v_air = x.air_velocity_body(wind_world);
    let wing = wing_loads(p, v_air, wing_noise);
    let mut force = wing.force_body;
    let mut moment = wing.moment_body;
    let mut rotor_torque = Vector4::zeros();
    for i in 0..4 {
        let l = rotor_loads(p, i, x.rotor_speed[i], v_air, x.angular_velocity);
        force += l.force_body;
        moment += l.moment_body;
        rotor_torque[i] = l.drag_torque;
    }
    AnnularInput {
        motor_input,
        force_body: force,
        moment_body: moment,
        rotor_torque,
    }
}

#[inline]
fn axpy(x: &[f64; 17], a: f64, k: &[f64; 17]) -> [f64; 17] {
    let mut out = *x;
    for (o, ki) in out.iter_mut().zip(k) {
        *o += a * ki;
    }
    out
}

/// One classic RK4 step of `h` seconds with `input_at(state)` evaluated at every stage; the
/// quaternion is renormalised at the end (an O(h⁵) change, the order is kept).
fn rk4<F: Fn(&AnnularState) -> AnnularInput>(
    p: &AnnularParams,
    x: &AnnularState,
    h: f64,
    input_at: F,
) -> AnnularState {
    let f = |a: &[f64; 17]| {
        // Stages use the raw (unnormalised) quaternion for q̇, as an ODE solver would.
        let s = AnnularState::from_array(a);
        let mut d = derivatives(p, &s, &input_at(&s));
        let q_raw = Quaternion::new(a[6], a[7], a[8], a[9]);
        d.attitude = q_raw * Quaternion::from_imag(s.angular_velocity) * 0.5;
        d.to_array()
    };
    let x0 = x.to_array();
    let k1 = f(&x0);
    let k2 = f(&axpy(&x0, 0.5 * h, &k1));
    let k3 = f(&axpy(&x0, 0.5 * h, &k2));
    let k4 = f(&axpy(&x0, h, &k3));
    let mut x1 = x0;
    for i in 0..17 {
        x1[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    AnnularState::from_array(&x1)
}

/// One RK4 step of `h` seconds with the inputs `u` held constant (zero-order hold, as when the
/// loads come from other FMUs).
pub fn rk4_step(p: &AnnularParams, x: &AnnularState, u: &AnnularInput, h: f64) -> AnnularState {
    rk4(p, x, h, |_| *u)
}

/// One RK4 step of `h` seconds of the self-contained plant: wing and propeller loads
/// recomputed at every stage from the stage state, with the wind, the coefficient noise and
/// the motor voltages held over the step.
pub fn rk4_step_closed(
    p: &AnnularParams,
    x: &AnnularState,
    wind_world: Vector3<f64>,
    wing_noise: &WingCoefficientNoise,
    motor_input: Vector4<f64>,
    h: f64,
) -> AnnularState {
    rk4(p, x, h, |s| {
        plant_input(p, s, wind_world, wing_noise, motor_input)
    })
}

/// Angular momentum about the centre of mass in world axes, `R (J_B ω + Σ J_P ω_{P_i/B})`,
/// N·m·s. Constant under eq. (8) when the external moment vanishes.
pub fn angular_momentum_world(p: &AnnularParams, x: &AnnularState) -> Vector3<f64> {
    let h_rotor: f64 = (0..4)
        .map(|i| p.rotor_inertia * p.rotor_spin[i] * x.rotor_speed[i])
        .sum();
    x.attitude
        .transform_vector(&(p.inertia * x.angular_velocity + Vector3::new(0.0, 0.0, h_rotor)))
}

/// Kinetic energy of eq. (5)–(9), J: `½ m |v|² + ½ ωᵀ J_B ω + Σ ½ J_P w_i²`. Constant without
/// external loads and with the rotors held at constant speed (eq. (8) then gives
/// `ωᵀ J_B ω̇ = −ωᵀ(ω × h) = 0`). It omits the cross terms `J_P s_i w_i ω_z` of the exact
/// multibody energy, consistently with eq. (9) leaving `J_P ω̇_z` out.
pub fn kinetic_energy(p: &AnnularParams, x: &AnnularState) -> f64 {
    let w = &x.angular_velocity;
    0.5 * p.mass * x.velocity.norm_squared()
        + 0.5 * w.dot(&(p.inertia * w))
        + 0.5 * p.rotor_inertia * x.rotor_speed.norm_squared()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::annular::propeller::hover_thrust_coefficient;
    use approx::assert_relative_eq;
    use nalgebra::Matrix3;

    /// No gravity, no loads, distinct principal moments and a product of inertia, so the
    /// free motion tumbles.
    fn free_params() -> AnnularParams {
        let mut p = AnnularParams::white();
        p.gravity = Vector3::zeros();
        p.inertia = Matrix3::new(
            0.0090, 0.0004, 0.0, //
            0.0004, 0.0110, -0.0003, //
            0.0, -0.0003, 0.0170,
        );
        p
    }

    /// Voltages that hold the rotor speeds with no aerodynamic load: u = K_m w.
    fn holding_input(p: &AnnularParams, x: &AnnularState) -> AnnularInput {
        AnnularInput {
            motor_input: x.rotor_speed * p.motor_constant,
            ..AnnularInput::default()
        }
    }

    fn tumble(speeds: Vector4<f64>) {
        let p = free_params();
        let mut x = AnnularState {
            attitude: UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0),
            angular_velocity: Vector3::new(2.0, -1.0, 3.0),
            velocity: Vector3::new(1.0, 0.0, -2.0),
            rotor_speed: speeds,
            ..AnnularState::default()
        };
        let h0 = angular_momentum_world(&p, &x);
        let e0 = kinetic_energy(&p, &x);
        let u = holding_input(&p, &x);
        for _ in 0..5000 {
            x = rk4_step(&p, &x, &u, 1e-3);
        }
        assert_relative_eq!(x.rotor_speed, speeds, max_relative = 1e-12);
        assert_relative_eq!(angular_momentum_world(&p, &x), h0, max_relative = 1e-9);
        assert_relative_eq!(kinetic_energy(&p, &x), e0, max_relative = 1e-9);
        // It did tumble.
        assert!((x.angular_velocity - Vector3::new(2.0, -1.0, 3.0)).norm() > 0.1);
    }

    #[test]
    fn free_body_with_balanced_rotors_conserves_momentum_and_energy() {
        // Equal and opposite spins: Σ s_i w_i = 0, the rotors' momenta cancel.
        tumble(Vector4::repeat(480.0));
    }

    #[test]
    fn free_body_with_unbalanced_rotors_conserves_momentum_including_the_rotors() {
        // Net rotor momentum J_P (−400 + 560 − 450 + 520) = 230 J_P along k_B: gyroscopic.
        let speeds = Vector4::new(400.0, 560.0, 450.0, 520.0);
        tumble(speeds);
        // And the rotor term matters: without it the body momentum alone is not conserved.
        let p = free_params();
        let mut x = AnnularState {
            angular_velocity: Vector3::new(2.0, -1.0, 3.0),
            rotor_speed: speeds,
            ..AnnularState::default()
        };
        let body = |x: &AnnularState| x.attitude * (p.inertia * x.angular_velocity);
        let b0 = body(&x);
        let u = holding_input(&p, &x);
        for _ in 0..1000 {
            x = rk4_step(&p, &x, &u, 1e-3);
        }
        assert!((body(&x) - b0).norm() > 1e-4);
    }

    #[test]
    fn spinning_up_the_rotors_yaws_the_body_the_other_way() {
        // Internal motor torque: total angular momentum stays zero, so the body turns
        // against the net rotor acceleration (eq. (8)'s −J_P ω̇_{P_i/B}).
        let p = free_params();
        let mut x = AnnularState::default();
        let u = AnnularInput {
            motor_input: Vector4::new(0.0, 5.0, 0.0, 5.0), // spin +1 rotors only
            ..AnnularInput::default()
        };
        for _ in 0..200 {
            x = rk4_step(&p, &x, &u, 1e-3);
        }
        assert_relative_eq!(
            angular_momentum_world(&p, &x),
            Vector3::zeros(),
            epsilon = 1e-12
        );
        assert!(x.angular_velocity.z < 0.0);
    }

    #[test]
    fn free_fall_is_analytic() {
        let p = AnnularParams::blue();
        let (p0, v0) = (Vector3::new(1.0, -2.0, -30.0), Vector3::new(3.0, 0.5, -4.0));
        let mut x = AnnularState {
            position: p0,
            velocity: v0,
            attitude: UnitQuaternion::from_euler_angles(0.4, 1.2, -0.3),
            ..AnnularState::default()
        };
        let (h, n) = (0.01, 250);
        for _ in 0..n {
            x = rk4_step(&p, &x, &AnnularInput::default(), h);
        }
        let t = h * n as f64;
        let g = Vector3::new(0.0, 0.0, 9.81);
        assert_relative_eq!(x.velocity, v0 + g * t, epsilon = 1e-12);
        assert_relative_eq!(x.position, p0 + v0 * t + 0.5 * g * t * t, epsilon = 1e-11);
        assert_eq!(x.rotor_speed, Vector4::zeros());
        assert_eq!(x.angular_velocity, Vector3::zeros());
    }

    #[test]
    fn hover_is_an_equilibrium() {
        for p in [AnnularParams::white(), AnnularParams::blue()] {
            // V = 0: T = k_{T,0} w² per rotor, four of them carry the weight.
            let wh = (p.mass * 9.81 / (4.0 * hover_thrust_coefficient(&p))).sqrt();
            let uh = motor::steady_state_voltage(&p, wh, Vector3::zeros());
            let x = AnnularState {
                position: Vector3::new(0.0, 0.0, -10.0),
                rotor_speed: Vector4::repeat(wh),
                ..AnnularState::default()
            };
            // k_B up in NED.
            assert_relative_eq!(
                x.attitude * Vector3::z(),
                Vector3::new(0.0, 0.0, -1.0),
                epsilon = 1e-15
            );
            let u = plant_input(
                &p,
                &x,
                Vector3::zeros(),
                &WingCoefficientNoise::default(),
                Vector4::repeat(uh),
            );
            let d = derivatives(&p, &x, &u);
            assert!(d.velocity.norm() < 1e-12, "{:?}", d.velocity);
            assert!(
                d.angular_velocity.norm() < 1e-10,
                "{:?}",
                d.angular_velocity
            );
            assert!(d.rotor_speed.norm() < 1e-8, "{:?}", d.rotor_speed);
            // And it stays there.
            let mut y = x;
            for _ in 0..500 {
                y = rk4_step_closed(
                    &p,
                    &y,
                    Vector3::zeros(),
                    &WingCoefficientNoise::default(),
                    Vector4::repeat(uh),
                    2e-3,
                );
            }
            assert!((y.position - x.position).norm() < 1e-9);
            assert!(y.angular_velocity.norm() < 1e-9);
        }
    }

    #[test]
    fn quaternion_derivative_is_body_rate() {
        // Spin about a principal axis (J diagonal, ω along z_B): ω constant, q(t) = q0 ⊗ exp.
        let mut p = AnnularParams::white();
        p.gravity = Vector3::zeros();
        let q0 = UnitQuaternion::from_euler_angles(0.2, 0.5, -0.7);
        let w = Vector3::new(0.0, 0.0, 1.3);
        let mut x = AnnularState {
            attitude: q0,
            angular_velocity: w,
            ..AnnularState::default()
        };
        for _ in 0..1000 {
            x = rk4_step(&p, &x, &AnnularInput::default(), 1e-3);
        }
        let expect = q0 * UnitQuaternion::from_scaled_axis(w * 1.0);
        assert!(x.attitude.angle_to(&expect) < 1e-10);
    }

    #[test]
    fn loads_use_the_air_velocity_in_body_axes() {
        // Flying north at 10 m/s in calm air with k_B pitched 12° above the horizon toward
        // north: the wing sees v_{A/B}^B at α = 12°, like a 10 m/s wind from the north.
        let p = AnnularParams::blue();
        let a = crate::annular::params::SIZING_ANGLE_OF_ATTACK;
        // k_B = (cos a, 0, −sin a) NED: rotate body z onto it.
        let k_b = Vector3::new(a.cos(), 0.0, -a.sin());
        let q = UnitQuaternion::rotation_between(&Vector3::z(), &k_b).unwrap();
        let x = AnnularState {
            velocity: Vector3::new(10.0, 0.0, 0.0),
            attitude: q,
            ..AnnularState::default()
        };
        let v_air = x.air_velocity_body(Vector3::zeros());
        assert_relative_eq!(
            crate::annular::wing::angle_of_attack(v_air),
            a,
            epsilon = 1e-12
        );
        let (f, _) = aero_and_propulsion_loads(&p, &x, Vector3::zeros(), &Default::default());
        // Lift 7 N upward (−z NED) in world.
        let f_world = x.attitude * f;
        assert!(f_world.z < -6.0, "{f_world:?}");
        let y = AnnularState {
            velocity: Vector3::zeros(),
            ..x
        };
        let (f2, _) =
            aero_and_propulsion_loads(&p, &y, Vector3::new(-10.0, 0.0, 0.0), &Default::default());
        assert_relative_eq!(f, f2, epsilon = 1e-12);
    }

    #[test]
    fn state_array_round_trips() {
        let x = AnnularState {
            position: Vector3::new(1.0, 2.0, 3.0),
            velocity: Vector3::new(-1.0, 0.5, 0.0),
            attitude: UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
            angular_velocity: Vector3::new(0.3, 0.2, 0.1),
            rotor_speed: Vector4::new(1.0, 2.0, 3.0, 4.0),
        };
        let y = AnnularState::from_array(&x.to_array());
        assert_relative_eq!(y.position, x.position);
        assert!(y.attitude.angle_to(&x.attitude) < 1e-15);
        assert_eq!(y.rotor_speed, x.rotor_speed);
        let zero = AnnularState::from_array(&[0.0; 17]);
        assert_eq!(zero.attitude, UnitQuaternion::identity());
    }

    #[test]
    fn motor_voltage_is_clamped_to_the_supply() {
        let p = AnnularParams::white();
        let x = AnnularState::default();
        let hi = AnnularInput {
            motor_input: Vector4::new(100.0, -5.0, f64::NAN, p.supply_voltage),
            ..AnnularInput::default()
        };
        let d = derivatives(&p, &x, &hi);
        let full = motor::rotor_acceleration(&p, 0.0, p.supply_voltage, 0.0);
        assert_relative_eq!(d.rotor_speed, Vector4::new(full, 0.0, 0.0, full));
    }
}
