//! Propeller loads in oblique flow, eq. (26)–(35) with Table 3 (the model of Gill & D'Andrea
//! 2019, the paper's ref. 72): thrust, H-force, rolling and pitching moments and rotor torque
//! of each rotor, and their totals about the centre of mass (the `Σ [M_P + p_{P_i/B} × F_P]`
//! of eq. (8)).
//!
//! # Speeds and signs
//! `rotor_speed` is the rotor's speed magnitude `|Ω_i|` in rad/s (what Algorithm 1 and the
//! motor controller eq. (69) work with); the paper's signed rate is
//! `Ω_i = rotor_spin[i] · rotor_speed`. In eq. (31) and (33) `sign(Ω_i)` is taken as the
//! rotor's spin also when it is stopped: the direction of the windmilling torque of a stopped
//! propeller is set by the handedness of its blades, and this keeps the loads continuous at
//! `Ω = 0`. A negative `rotor_speed` (outside the model) is treated as rotation against the
//! rotor's spin.
//!
//! # Polynomial form
//! With `λ_c = V_c/(|Ω| R)`, `μ = V_h/(|Ω| R)` (eq. (34)–(35); `V_c = −v_{A/B,2}` the axial
//! air speed, positive when the air comes from the side `k_B` points to, `V_h` the edgewise
//! speed) the factor `(ΩR)²` of eq. (28)–(33) cancels the ratios' denominators:
//! `F_PT = k_{T,0} Ω² + k_{T,λc} |Ω| + k_{T,λc²} + k_{T,μ²}` with the `k` of eq. (55)–(58), and
//! likewise for the others ([`RotorCoefficients`]). That is exactly the paper's model for
//! Ω ≠ 0, finite at Ω = 0, and the form the inner allocation eq. (52)–(63) consumes.
//!
//! `(πR)²` in eq. (28)–(33) and (55)–(60) is read as the disk area `πR²`
//! (see [`PropellerCoefficients::table3`](super::params::PropellerCoefficients::table3)).

use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::params::AnnularParams;
use crate::dual::{DualScalar, abs, hypot, lift3, signum, with_value};

/// The rotor frame `R_R^B = [i_R j_R k_R]` of eq. (4): `k_R = k_B`, `i_R` along the edgewise
/// (in-plane) part of the air velocity relative to the rotor, `j_R = k_R × i_R`. Where eq. (4)
/// leaves it arbitrary (no edgewise flow; then H-force, rolling and pitching moments vanish)
/// `i_R = i_B`.
pub fn rotor_frame(air_velocity: Vector3<f64>) -> Matrix3<f64> {
    rotor_frame_generic(air_velocity)
}

/// [`rotor_frame`] over any [`DualScalar`]. Below an edgewise speed of 1e-12 m/s the frame is
/// the constant `R = I` (see [`rotor_loads_generic`] for the loads there).
pub fn rotor_frame_generic<T: DualScalar>(air_velocity: Vector3<T>) -> Matrix3<T> {
    let vh = hypot(air_velocity.x, air_velocity.y);
    let i_r = if vh.re() > EDGEWISE_EPSILON {
        Vector3::new(air_velocity.x / vh, air_velocity.y / vh, T::zero())
    } else {
        Vector3::x()
    };
    let k_r = Vector3::z();
    let j_r = k_r.cross(&i_r);
    Matrix3::from_columns(&[i_r, j_r, k_r])
}

/// Edgewise air speed (m/s) below which the rotor frame is `i_R = i_B`.
const EDGEWISE_EPSILON: f64 = 1e-12;

/// Climb ratio λ_c and advance ratio μ, eq. (34)–(35), of a rotor turning at `rotor_speed`
/// (rad/s) in the air velocity `air_velocity` (relative to the rotor, body axes). A stopped
/// rotor gives ±∞ in moving air and 0 in still air.
pub fn inflow_ratios(
    p: &AnnularParams,
    rotor_speed: f64,
    air_velocity: Vector3<f64>,
) -> (f64, f64) {
    inflow_ratios_generic(p, rotor_speed, air_velocity)
}

/// [`inflow_ratios`] over any [`DualScalar`].
pub fn inflow_ratios_generic<T: DualScalar>(
    p: &AnnularParams,
    rotor_speed: T,
    air_velocity: Vector3<T>,
) -> (T, T) {
    let tip = abs(rotor_speed) * p.prop_radius;
    let vc = -air_velocity.z;
    let vh = hypot(air_velocity.x, air_velocity.y);
    let ratio = |v: T| if v.re() == 0.0 { T::zero() } else { v / tip };
    (ratio(vc), ratio(vh))
}

/// `k_{T,0}` of eq. (55): hover thrust per rotor speed squared, N·s²/rad²
/// (`T = k_{T,0} Ω²` at V = 0, the "standard hover model").
pub fn hover_thrust_coefficient(p: &AnnularParams) -> f64 {
    rotor_coefficients(p, Vector3::zeros()).k_t0
}

/// `k_{τ,0}` of eq. (59): hover rotor torque per rotor speed squared, N·m·s²/rad².
pub fn hover_torque_coefficient(p: &AnnularParams) -> f64 {
    rotor_coefficients(p, Vector3::zeros()).k_q0
}

/// The oblique-flow propeller model of one rotor at a given air velocity, as polynomials in
/// the rotor speed `w = |Ω|` ≥ 0 (eq. (28)–(33) multiplied out, module docs). The first six
/// fields are the `k` of eq. (55)–(60) (`k_τ` written `k_q` here).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RotorCoefficients<T = f64> {
    /// `k_{T,0} = c_{PT,0} ½ρA R²`, eq. (55).
    pub k_t0: T,
    /// `k_{T,λc} = c_{PT,λc} ½ρA R V_c`, eq. (56).
    pub k_t_lambda: T,
    /// `k_{T,λc²} = c_{PT,λc²} ½ρA V_c²`, eq. (58).
    pub k_t_lambda2: T,
    /// `k_{T,μ²} = c_{PT,μ²} ½ρA V_h²`, eq. (57).
    pub k_t_mu2: T,
    /// `k_{τ,0} = c_{PQ,0} ½ρA R³`, eq. (59).
    pub k_q0: T,
    /// `k_{τ,λc} = c_{PQ,λc} ½ρA R² V_c`, eq. (60).
    pub k_q_lambda: T,
    /// `c_{PQ,λc²} ½ρA R V_c²`.
    pub k_q_lambda2: T,
    /// `c_{PQ,μ²} ½ρA R V_h²`.
    pub k_q_mu2: T,
    /// `c_{PH,μ} ½ρA R V_h`: `F_PH = k_h w`, eq. (29).
    pub k_h: T,
    /// `c_{PR,μ} ½ρA R² V_h`: `M_PR = k_roll w sign(Ω)`, eq. (31).
    pub k_roll: T,
    /// `c_{PP,μ} ½ρA R² V_h`: the `w`-term of `M_PP`, eq. (32).
    pub k_pitch: T,
    /// `c_{PP,λcμ} ½ρA R V_c V_h`: the constant term of `M_PP`, eq. (32).
    pub k_pitch0: T,
}

impl<T: DualScalar> RotorCoefficients<T> {
    /// Thrust `F_PT(w)`, eq. (28), N, along `k_B`.
    pub fn thrust(&self, w: T) -> T {
        let w = abs(w);
        self.k_t0 * w * w + self.k_t_lambda * w + (self.k_t_lambda2 + self.k_t_mu2)
    }

    /// `dF_PT/dw`, N·s/rad (for `w > 0`).
    pub fn thrust_slope(&self, w: T) -> T {
        self.k_t0 * 2.0 * w + self.k_t_lambda * signum(w)
    }

    /// Drag torque `Q(w) = |M_PQ|` of eq. (33), N·m: the aerodynamic torque *opposing* the
    /// rotation when positive (negative = windmilling, the air drives the rotor).
    pub fn drag_torque(&self, w: T) -> T {
        let w = abs(w);
        self.k_q0 * w * w + self.k_q_lambda * w + (self.k_q_lambda2 + self.k_q_mu2)
    }

    /// `dQ/dw`, N·m·s/rad (for `w > 0`).
    pub fn drag_torque_slope(&self, w: T) -> T {
        self.k_q0 * 2.0 * w + self.k_q_lambda * signum(w)
    }

    /// H-force `F_PH(w)`, eq. (29), N, along `i_R` (downstream).
    pub fn h_force(&self, w: T) -> T {
        self.k_h * abs(w)
    }

    /// Pitching moment `M_PP(w)`, eq. (32), N·m, about `j_R`.
    pub fn pitching_moment(&self, w: T) -> T {
        self.k_pitch * abs(w) + self.k_pitch0
    }

    /// Magnitude of the rolling moment `|M_PR(w)|`, eq. (31), N·m; its sign along `i_R` is
    /// `sign(Ω)`.
    pub fn rolling_moment(&self, w: T) -> T {
        self.k_roll * abs(w)
    }
}

/// The polynomial coefficients of the propeller model for a rotor whose air velocity
/// (relative to the rotor, body axes) is `air_velocity`.
pub fn rotor_coefficients(p: &AnnularParams, air_velocity: Vector3<f64>) -> RotorCoefficients {
    rotor_coefficients_generic(p, air_velocity)
}

/// [`rotor_coefficients`] over any [`DualScalar`]: polynomial in `V_c` and the edgewise speed
/// `V_h = |(v_x, v_y)|`, whose derivative at `V_h = 0` is taken as 0 (a cone point of `V_h`;
/// the loads built from it are smooth there, see [`rotor_loads_generic`]).
pub fn rotor_coefficients_generic<T: DualScalar>(
    p: &AnnularParams,
    air_velocity: Vector3<T>,
) -> RotorCoefficients<T> {
    let c = &p.propeller;
    let r = p.prop_radius;
    let h = 0.5 * p.air_density * p.disk_area();
    let vc = -air_velocity.z;
    let vh = hypot(air_velocity.x, air_velocity.y);
    let k = |a: f64| T::from(a);
    RotorCoefficients {
        k_t0: k(c.thrust_0 * h * r * r),
        k_t_lambda: k(c.thrust_lambda * h * r) * vc,
        k_t_lambda2: k(c.thrust_lambda2 * h) * vc * vc,
        k_t_mu2: k(c.thrust_mu2 * h) * vh * vh,
        k_q0: k(c.torque_0 * h * r * r * r),
        k_q_lambda: k(c.torque_lambda * h * r * r) * vc,
        k_q_lambda2: k(c.torque_lambda2 * h * r) * vc * vc,
        k_q_mu2: k(c.torque_mu2 * h * r) * vh * vh,
        k_h: k(c.h_force_mu * h * r) * vh,
        k_roll: k(c.roll_mu * h * r * r) * vh,
        k_pitch: k(c.pitch_mu * h * r * r) * vh,
        k_pitch0: k(c.pitch_lambda_mu * h * r) * vc * vh,
    }
}

/// Loads of one rotor, in f64 or any [`DualScalar`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(
    serialize = "T: nalgebra::Scalar + Serialize",
    deserialize = "T: nalgebra::Scalar + Deserialize<'de>"
))]
pub struct RotorLoads<T = f64> {
    /// `F_PT`, eq. (28), N, along `k_B`.
    pub thrust: T,
    /// `F_PH`, eq. (29), N, along `i_R` (downstream in the edgewise flow).
    pub h_force: T,
    /// `F_PS ≡ 0`, eq. (30).
    pub side_force: T,
    /// `M_PR`, eq. (31), N·m, about `i_R`.
    pub rolling_moment: T,
    /// `M_PP`, eq. (32), N·m, about `j_R`.
    pub pitching_moment: T,
    /// `M_PQ`, eq. (33), N·m, about `k_B`: the aerodynamic torque on the rotor, signed
    /// (`= −sign(Ω) · drag_torque`). It reaches the airframe through eq. (8).
    pub rotor_torque: T,
    /// Drag torque `Q = |M_PQ|` opposing the rotation (the motor's load in eq. (9)), N·m.
    pub drag_torque: T,
    /// Climb ratio λ_c, eq. (34).
    pub lambda_c: T,
    /// Advance ratio μ, eq. (35).
    pub mu: T,
    /// `F_P^B`, eq. (26), N, body frame.
    pub force_body: Vector3<T>,
    /// `M_P^B`, eq. (27), N·m, body frame, about the hub.
    pub hub_moment_body: Vector3<T>,
    /// `M_P^B + p_{P_i/B} × F_P^B`, N·m, body frame, about the centre of mass (eq. (8)).
    pub moment_body: Vector3<T>,
}

impl<T: DualScalar> RotorLoads<T> {
    /// All loads zero (a rotor that does not exist).
    fn zero() -> Self {
        let z = T::zero();
        Self {
            thrust: z,
            h_force: z,
            side_force: z,
            rolling_moment: z,
            pitching_moment: z,
            rotor_torque: z,
            drag_torque: z,
            lambda_c: z,
            mu: z,
            force_body: Vector3::zeros(),
            hub_moment_body: Vector3::zeros(),
            moment_body: Vector3::zeros(),
        }
    }
}

impl Default for RotorLoads {
    fn default() -> Self {
        Self::zero()
    }
}

/// Loads of rotor `i` (0..4) turning at `rotor_speed` (rad/s, magnitude) when the air velocity
/// relative to the body is `air_velocity_body` (eq. (1), body axes; `(0, 0, −V)` when flying
/// along `k_B` at V in still air) and the body rate is `angular_velocity_body`.
///
/// The rotor's air velocity is `v_{A/B}` (approximation (10), the paper's model, when
/// `p.exact_rotor_inflow` is false; the body rate is then unused) or
/// `v_{A/B} − ω × p_{P_i/B}` (when true). A rotor index `i ≥ 4` does not exist and has zero
/// loads.
pub fn rotor_loads(
    p: &AnnularParams,
    i: usize,
    rotor_speed: f64,
    air_velocity_body: Vector3<f64>,
    angular_velocity_body: Vector3<f64>,
) -> RotorLoads {
    rotor_loads_generic(p, i, rotor_speed, air_velocity_body, angular_velocity_body)
}

/// [`rotor_loads`] over any [`DualScalar`] (Gill & D'Andrea 2020, eq. (26)–(35)). The body-frame
/// force and moments are smooth in the air velocity (the factors `V_h` of eq. (29), (31), (32)
/// and the direction `i_R = v_h/V_h` of eq. (4) combine into polynomials in `v_h`), but their
/// split into magnitude and rotor frame is not at `V_h = 0`, where the frame is frozen
/// ([`rotor_frame`]): there the in-plane dual parts are those of the combined polynomial
/// ([`frozen_frame_slopes`]), so hover in still air has its exact Jacobian. In the rotor
/// speed `|Ω|` is one-sided at `Ω = 0` (the derivative of `+Ω`). `λ_c`, `μ` are ±∞ for a
/// stopped rotor in moving air.
pub fn rotor_loads_generic<T: DualScalar>(
    p: &AnnularParams,
    i: usize,
    rotor_speed: T,
    air_velocity_body: Vector3<T>,
    angular_velocity_body: Vector3<T>,
) -> RotorLoads<T> {
    let (Some(r), Some(&spin)) = (p.rotor_position.get(i), p.rotor_spin.get(i)) else {
        return RotorLoads::zero();
    };
    let r = lift3::<T>(r);
    let v = if p.exact_rotor_inflow {
        air_velocity_body - angular_velocity_body.cross(&r)
    } else {
        air_velocity_body
    };
    let k = rotor_coefficients_generic(p, v);
    let w = abs(rotor_speed);
    // sign(Ω_i), with the rotor's spin for a stopped rotor (module docs).
    let dir = if rotor_speed.re() < 0.0 { -spin } else { spin };
    let (lambda_c, mu) = inflow_ratios_generic(p, rotor_speed, v);

    let thrust = k.thrust(w); // (28)
    let h_force = k.h_force(w); // (29)
    let rolling_moment = k.rolling_moment(w) * dir; // (31)
    let pitching_moment = k.pitching_moment(w); // (32)
    let drag_torque = k.drag_torque(w);
    let rotor_torque = drag_torque * -dir; // (33): sign(−Ω)

    let rr = rotor_frame_generic(v);
    let mut force_body = rr * Vector3::new(h_force, T::zero(), thrust); // (26), F_PS = 0 (30)
    let mut hub_moment_body = rr * Vector3::new(rolling_moment, pitching_moment, rotor_torque); // (27)
    if T::NDERIV > 0 && hypot(v.x, v.y).re() <= EDGEWISE_EPSILON {
        let (f, m) = frozen_frame_slopes(p, w, dir, v);
        for a in 0..2 {
            force_body[a] = with_value(force_body[a].re(), f[a]);
            hub_moment_body[a] = with_value(hub_moment_body[a].re(), m[a]);
        }
    }
    RotorLoads {
        thrust,
        h_force,
        side_force: T::zero(),
        rolling_moment,
        pitching_moment,
        rotor_torque,
        drag_torque,
        lambda_c,
        mu,
        force_body,
        hub_moment_body,
        moment_body: hub_moment_body + r.cross(&force_body),
    }
}

/// The in-plane (x, y) body components of the H-force and of the rolling and pitching moments
/// in the smooth form that holds for any edgewise flow `v_h`: with `k_h = c_h V_h`,
/// `F_PH i_R = c_h w v_h`, `M_PR i_R = s c_roll w v_h`, `M_PP j_R = (c_pitch w + c_pitch0
/// V_c) k_B × v_h` (eq. (29), (31), (32), (4)). Used only for their derivatives at `V_h ≈ 0`.
fn frozen_frame_slopes<T: DualScalar>(
    p: &AnnularParams,
    w: T,
    dir: f64,
    v: Vector3<T>,
) -> ([T; 2], [T; 2]) {
    let c = &p.propeller;
    let r = p.prop_radius;
    let h = 0.5 * p.air_density * p.disk_area();
    let vc = -v.z;
    let h_force = w * (c.h_force_mu * h * r);
    let roll = w * (c.roll_mu * h * r * r) * dir;
    let pitch = w * (c.pitch_mu * h * r * r) + vc * (c.pitch_lambda_mu * h * r);
    (
        [h_force * v.x, h_force * v.y],
        [roll * v.x - pitch * v.y, roll * v.y + pitch * v.x],
    )
}

/// Sum of the four rotors' loads: `(Σ F_P^B, Σ [M_P^B + p_{P_i/B} × F_P^B])`, body frame,
/// N and N·m about the centre of mass (the propeller terms of eq. (6) and (8)). Arguments as
/// [`rotor_loads`].
pub fn total_loads(
    p: &AnnularParams,
    rotor_speeds: &Vector4<f64>,
    air_velocity_body: Vector3<f64>,
    angular_velocity_body: Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (0..4).fold((Vector3::zeros(), Vector3::zeros()), |(f, m), i| {
        let l = rotor_loads(
            p,
            i,
            rotor_speeds[i],
            air_velocity_body,
            angular_velocity_body,
        );
        (f + l.force_body, m + l.moment_body)
    })
}

/// The propeller part of the inner allocation problem eq. (49), under the paper's
/// simplifications `F_PH ≈ 0`, `M_PR ≈ 0`, `M_PP ≈ 0` (eq. (50)–(51)) and approximation (10):
///
/// `[τ_x, τ_y, τ_z, T]ᵀ = C (Ω∘Ω) + D Ω + offset`
///
/// (propeller torques about the centre of mass and collective thrust; Ω the speed magnitudes).
/// Column i of `C` is `k_{T,0} (y_i, −x_i, 0, 1) + k_{τ,0} (0, 0, −s_i, 0)`, of `D` the same with
/// `k_{T,λc}`, `k_{τ,λc}`, and `offset = Σ_i (k_{T,λc²} + k_{T,μ²}) (y_i, −x_i, 0, 1) −
/// (k_{τ,λc²} + k_{τ,μ²}) (0, 0, s_i, 0)`. For the layout of
/// [`AnnularParams::white`] `C`, `D` are eq. (53)–(54) and `offset = (0, 0, 0, 4(k_{T,λc²} +
/// k_{T,μ²}))`, so eq. (49) reads `C Ω² + D Ω = [τ^cmd − M̄_W; T^cmd] − offset`.
///
/// Note on eq. (52) and (63): they print `C Ω_H² − [−M̄_W; −4(k_{T,λc²} + k_{T,μ²})]`, i.e.
/// `+M̄_W` and `+4(…)`; from eq. (49) both terms enter with a minus sign (in fast axial flow
/// `k_{T,λc²} < 0` and the rotors must spin *faster*, as §3.6 and Fig. 13 say).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AllocationModel {
    /// Coefficient of the squared speeds (eq. (53)).
    pub c: Matrix4<f64>,
    /// Coefficient of the speeds (eq. (54)).
    pub d: Matrix4<f64>,
    /// Speed-independent part.
    pub offset: Vector4<f64>,
}

impl AllocationModel {
    /// `C (Ω∘Ω) + D Ω + offset`: `[τ_x, τ_y, τ_z, T]` of the propellers, N·m and N.
    pub fn wrench(&self, rotor_speeds: &Vector4<f64>) -> Vector4<f64> {
        self.c * rotor_speeds.component_mul(rotor_speeds) + self.d * rotor_speeds + self.offset
    }

    /// `∂ wrench / ∂Ω = 2 C diag(Ω) + D`.
    pub fn jacobian(&self, rotor_speeds: &Vector4<f64>) -> Matrix4<f64> {
        2.0 * self.c * Matrix4::from_diagonal(rotor_speeds) + self.d
    }
}

/// The [`AllocationModel`] at the air velocity `air_velocity_body` (relative to the body, body
/// axes; the controller passes `−R^T v_ref`, §3.6).
pub fn allocation_model(p: &AnnularParams, air_velocity_body: Vector3<f64>) -> AllocationModel {
    let k = rotor_coefficients(p, air_velocity_body);
    let mut c = Matrix4::zeros();
    let mut d = Matrix4::zeros();
    let mut offset = Vector4::zeros();
    let t_const = k.k_t_lambda2 + k.k_t_mu2;
    let q_const = k.k_q_lambda2 + k.k_q_mu2;
    for i in 0..4 {
        let r = &p.rotor_position[i];
        let s = p.rotor_spin[i];
        let thrust_col = Vector4::new(r.y, -r.x, 0.0, 1.0);
        let yaw_col = Vector4::new(0.0, 0.0, -s, 0.0);
        c.set_column(i, &(thrust_col * k.k_t0 + yaw_col * k.k_q0));
        d.set_column(i, &(thrust_col * k.k_t_lambda + yaw_col * k.k_q_lambda));
        offset += thrust_col * t_const + yaw_col * q_const;
    }
    AllocationModel { c, d, offset }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::FRAC_1_SQRT_2;

    #[test]
    fn at_zero_airspeed_the_model_is_the_hover_model() {
        let p = AnnularParams::white();
        let kt = hover_thrust_coefficient(&p);
        let kq = hover_torque_coefficient(&p);
        // Eq. (55), (59) with A = πR².
        let h = 0.5 * 1.225 * std::f64::consts::PI * 0.1016_f64.powi(2);
        assert_relative_eq!(kt, 0.0368 * h * 0.1016_f64.powi(2), max_relative = 1e-14);
        assert_relative_eq!(kq, 0.00483 * h * 0.1016_f64.powi(3), max_relative = 1e-14);
        for i in 0..4 {
            for w in [0.0, 150.0, 480.0, 600.0] {
                let l = rotor_loads(&p, i, w, Vector3::zeros(), Vector3::new(1.0, -2.0, 3.0));
                assert_eq!(l.thrust, kt * w * w);
                assert_eq!(l.drag_torque, kq * w * w);
                assert_eq!(l.rotor_torque, -p.rotor_spin[i] * kq * w * w);
                assert_eq!(l.h_force, 0.0);
                assert_eq!(l.rolling_moment, 0.0);
                assert_eq!(l.pitching_moment, 0.0);
                assert_eq!((l.lambda_c, l.mu), (0.0, 0.0));
                assert_eq!(l.force_body, Vector3::new(0.0, 0.0, kt * w * w));
            }
        }
    }

    #[test]
    fn h_force_is_a_drag_along_the_edgewise_air_flow() {
        let p = AnnularParams::white();
        // Vehicle moving along +i_B relative to still air: the air flows along −i_B.
        for v_air in [
            Vector3::new(-5.0, 0.0, -2.0),
            Vector3::new(0.0, 4.0, 1.0),
            Vector3::new(3.0, -3.0, 0.0),
        ] {
            let l = rotor_loads(&p, 2, 450.0, v_air, Vector3::zeros());
            assert!(l.h_force > 0.0);
            let edge = Vector3::new(v_air.x, v_air.y, 0.0).normalize();
            let f_edge = Vector3::new(l.force_body.x, l.force_body.y, 0.0);
            // Along the edgewise flow, i.e. against the body's edgewise motion.
            assert_relative_eq!(f_edge, l.h_force * edge, epsilon = 1e-12);
            assert_relative_eq!(l.force_body.z, l.thrust, epsilon = 1e-12);
        }
    }

    #[test]
    fn rotor_frame_follows_eq_4() {
        let r = rotor_frame(Vector3::new(3.0, 4.0, -7.0));
        assert_relative_eq!(r.column(0).into_owned(), Vector3::new(0.6, 0.8, 0.0));
        assert_relative_eq!(r.column(1).into_owned(), Vector3::new(-0.8, 0.6, 0.0));
        assert_eq!(r.column(2).into_owned(), Vector3::z());
        assert_eq!(
            rotor_frame(Vector3::new(0.0, 0.0, -3.0)),
            Matrix3::identity()
        );
    }

    #[test]
    fn oblique_flow_follows_eq_28_to_35() {
        // Hand evaluation of the paper's form with λ_c, μ for one case.
        let p = AnnularParams::blue();
        let (w, v) = (500.0, Vector3::new(-2.0, 1.0, -9.0));
        let r = 0.1016;
        let (lc, mu) = (9.0 / (w * r), 5.0_f64.sqrt() / (w * r));
        let q = 0.5 * 1.225 * std::f64::consts::PI * r * r * (w * r).powi(2);
        let c = p.propeller;
        let l = rotor_loads(&p, 1, w, v, Vector3::zeros()); // spin +1
        assert_relative_eq!(l.lambda_c, lc, max_relative = 1e-14);
        assert_relative_eq!(l.mu, mu, max_relative = 1e-14);
        let t = (c.thrust_0
            + c.thrust_lambda * lc
            + c.thrust_lambda2 * lc * lc
            + c.thrust_mu2 * mu * mu)
            * q;
        assert_relative_eq!(l.thrust, t, max_relative = 1e-12);
        assert_relative_eq!(l.h_force, c.h_force_mu * mu * q, max_relative = 1e-12);
        assert_relative_eq!(
            l.rolling_moment,
            c.roll_mu * mu * q * r,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            l.pitching_moment,
            (c.pitch_mu * mu + c.pitch_lambda_mu * lc * mu) * q * r,
            max_relative = 1e-12
        );
        // Spin +1: M_PQ = sign(−Ω) (…) = −(…).
        let mq = -((c.torque_0
            + c.torque_lambda * lc
            + c.torque_lambda2 * lc * lc
            + c.torque_mu2 * mu * mu)
            * q
            * r);
        assert_relative_eq!(l.rotor_torque, mq, max_relative = 1e-12);
        // Climbing along k_B reduces the thrust at a fixed speed (c_{PT,λc}, c_{PT,λc²} < 0).
        assert!(l.thrust < hover_thrust_coefficient(&p) * w * w);
    }

    #[test]
    fn moment_about_the_centre_of_mass_adds_the_arm_moment() {
        // Hand-computed: rotor 3 at (a, a, h), edgewise flow along +i_B so i_R = i_B,
        // F = (H, 0, T): r × F = (a T, h H − a T, −a H); hub moment (M_PR, M_PP, M_PQ).
        let p = AnnularParams::white();
        let a = crate::annular::params::ARM_LENGTH * FRAC_1_SQRT_2;
        let h = crate::annular::params::ROTOR_HEIGHT;
        let l = rotor_loads(&p, 3, 420.0, Vector3::new(6.0, 0.0, -3.0), Vector3::zeros());
        let (t, hf) = (l.thrust, l.h_force);
        let expect = Vector3::new(
            a * t + l.rolling_moment,
            h * hf - a * t + l.pitching_moment,
            -a * hf + l.rotor_torque,
        );
        assert_relative_eq!(l.moment_body, expect, epsilon = 1e-14);
        assert!(l.h_force > 0.0 && l.rolling_moment > 0.0); // spin +1: advancing side +j_R

        // Totals at V = 0 with four different speeds, by hand:
        // τ_x = Σ y_i k_T w_i², τ_y = −Σ x_i k_T w_i², τ_z = −Σ s_i k_Q w_i².
        let w = Vector4::new(400.0, 450.0, 500.0, 550.0);
        let (kt, kq) = (hover_thrust_coefficient(&p), hover_torque_coefficient(&p));
        let (x, y, s) = ([a, -a, -a, a], [-a, -a, a, a], [-1.0, 1.0, -1.0, 1.0]);
        let mut m = Vector3::zeros();
        let mut f = 0.0;
        for i in 0..4 {
            let ti = kt * w[i] * w[i];
            m += Vector3::new(y[i] * ti, -x[i] * ti, -s[i] * kq * w[i] * w[i]);
            f += ti;
        }
        let (ft, mt) = total_loads(&p, &w, Vector3::zeros(), Vector3::zeros());
        assert_relative_eq!(ft, Vector3::new(0.0, 0.0, f), epsilon = 1e-12);
        assert_relative_eq!(mt, m, epsilon = 1e-14);
        // Numbers: rotors 2, 3 (+y) faster → positive roll; 3, 0 (+x) … see the signs.
        assert!(mt.x > 0.0);
    }

    #[test]
    fn totals_are_the_sum_of_the_rotors() {
        let p = AnnularParams::blue();
        let w = Vector4::new(480.0, 510.0, 470.0, 530.0);
        let v = Vector3::new(-7.0, 2.0, -5.0);
        let om = Vector3::new(0.3, -0.2, 1.0);
        let (f, m) = total_loads(&p, &w, v, om);
        let mut fs = Vector3::zeros();
        let mut ms = Vector3::zeros();
        for i in 0..4 {
            let l = rotor_loads(&p, i, w[i], v, om);
            fs += l.force_body;
            ms += l.hub_moment_body + p.rotor_position[i].cross(&l.force_body);
        }
        assert_relative_eq!(f, fs, epsilon = 1e-14);
        assert_relative_eq!(m, ms, epsilon = 1e-14);
        assert_eq!(rotor_loads(&p, 4, 500.0, v, om), RotorLoads::default());
    }

    #[test]
    fn allocation_model_is_eq_53_54_and_matches_the_loads_in_axial_flow() {
        let p = AnnularParams::white();
        let v = Vector3::new(0.0, 0.0, -8.0); // axial: H, M_PR, M_PP vanish exactly
        let am = allocation_model(&p, v);
        let k = rotor_coefficients(&p, v);
        let la = crate::annular::params::ARM_LENGTH * FRAC_1_SQRT_2;
        let eq53 = Matrix4::new(
            -la, -la, la, la, //
            -la, la, la, -la, //
            0.0, 0.0, 0.0, 0.0, //
            1.0, 1.0, 1.0, 1.0,
        );
        let yaw = Matrix4::new(
            0.0, 0.0, 0.0, 0.0, //
            0.0, 0.0, 0.0, 0.0, //
            1.0, -1.0, 1.0, -1.0, //
            0.0, 0.0, 0.0, 0.0,
        );
        assert_relative_eq!(am.c, eq53 * k.k_t0 + yaw * k.k_q0, epsilon = 1e-18);
        assert_relative_eq!(
            am.d,
            eq53 * k.k_t_lambda + yaw * k.k_q_lambda,
            epsilon = 1e-18
        );
        assert_relative_eq!(
            am.offset,
            Vector4::new(0.0, 0.0, 0.0, 4.0 * (k.k_t_lambda2 + k.k_t_mu2)),
            epsilon = 1e-15
        );
        let w = Vector4::new(520.0, 560.0, 540.0, 500.0);
        let (f, m) = total_loads(&p, &w, v, Vector3::zeros());
        let wr = am.wrench(&w);
        assert_relative_eq!(wr, Vector4::new(m.x, m.y, m.z, f.z), epsilon = 1e-12);
        // The same with edgewise flow differs only by the neglected H, M_PR, M_PP terms.
        let v2 = Vector3::new(-3.0, 0.0, -8.0);
        let (f2, _) = total_loads(&p, &w, v2, Vector3::zeros());
        assert_relative_eq!(
            allocation_model(&p, v2).wrench(&w)[3],
            f2.z,
            epsilon = 1e-12
        );
    }

    #[test]
    fn exposed_derivatives_match_finite_differences() {
        let p = AnnularParams::white();
        let v = Vector3::new(-4.0, 1.5, -9.0);
        let k = rotor_coefficients(&p, v);
        let am = allocation_model(&p, v);
        let w0 = Vector4::new(430.0, 470.0, 510.0, 550.0);
        let jac = am.jacobian(&w0);
        for w in [200.0, 480.0, 700.0] {
            let h = 1e-3;
            let fd_t = (k.thrust(w + h) - k.thrust(w - h)) / (2.0 * h);
            let fd_q = (k.drag_torque(w + h) - k.drag_torque(w - h)) / (2.0 * h);
            assert_relative_eq!(k.thrust_slope(w), fd_t, max_relative = 1e-8);
            assert_relative_eq!(k.drag_torque_slope(w), fd_q, max_relative = 1e-8);
        }
        for j in 0..4 {
            let mut e = Vector4::zeros();
            e[j] = 1e-3;
            let fd = (am.wrench(&(w0 + e)) - am.wrench(&(w0 - e))) / 2e-3;
            assert_relative_eq!(jac.column(j).into_owned(), fd, epsilon = 1e-9);
        }
    }

    #[test]
    fn stopped_rotor_in_moving_air_is_finite() {
        let p = AnnularParams::white();
        let l = rotor_loads(&p, 0, 0.0, Vector3::new(-5.0, 0.0, -5.0), Vector3::zeros());
        assert!(l.force_body.iter().all(|x| x.is_finite()));
        assert!(l.moment_body.iter().all(|x| x.is_finite()));
        assert!(l.lambda_c.is_infinite() && l.mu.is_infinite());
        assert_eq!(l.h_force, 0.0);
        // Axial inflow on a stopped prop: a drag (c_{PT,λc²} < 0 → force along the flow).
        assert!(l.thrust < 0.0);
    }

    #[test]
    fn body_rate_inflow_damps_roll_when_enabled() {
        let mut p = AnnularParams::white();
        let w = Vector4::repeat(480.0);
        let om = Vector3::new(2.0, 0.0, 0.0);
        let (_, m_paper) = total_loads(&p, &w, Vector3::zeros(), om);
        assert_relative_eq!(m_paper, Vector3::zeros(), epsilon = 1e-12);
        p.exact_rotor_inflow = true;
        let (_, m) = total_loads(&p, &w, Vector3::zeros(), om);
        assert!(m.x < 0.0, "{m:?}");
    }
}
