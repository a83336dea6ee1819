//! Propulsion of the quadrotor tail-sitter: four motors with propellers, their geometry and
//! wrench, and the X mixing (the `tailsitter_propulsion` unit, ARCHITECTURE.md §5; Lu et al.
//! 2023 §8.1, §9.2).
//!
//! # Models
//! Each rotor `i` has one state, its speed `ω_i` (rad/s), driven by the throttle command
//! `u_i ∈ [0, 1]`. Two models ([`ModelKind`]):
//! * **ideal** ([`ideal`](self::derivatives)): a first-order lag to `ω_max √u_i`, with
//!   `T_i = k_f ω_i²`, `Q_i = k_m ω_i²`; thrust linear in throttle, no inflow. The ideal
//!   profile and the rate controller's mixer use it.
//! * **motor_propeller**: a DC motor ([`motor`]) driving the APC 13×10E in axial flow
//!   ([`propeller`]): `J_r ω̇_i = K_t (I_i − I_0) − Q_i(ω_i, V)`, `T_i = C_T(J) ρ n² D⁴`,
//!   `Q_i = C_P(J) ρ n² D⁵ / 2π`, `J = V/(nD)`, `V = v_a · x_b` the airspeed along the thrust
//!   axis ([`axial_airspeed`]). Lu et al. §9.2 name propeller inflow and motor dynamics as the
//!   cause of the errors between commanded and actual thrust; this model has both: at cruise
//!   the inflow unloads the propeller, the rotor speeds up and the thrust per throttle falls.
//!
//! # Geometry and sign conventions (body FRD, `x_b` the nose and thrust axis)
//! Rotor `i` sits at `r_i` and pushes along `+x_b`. Its reaction torque on the airframe is
//! `spin_i Q_i e1`: `spin_i = +1` when the propeller turns clockwise seen from ahead of the
//! nose (from above in hover), `−1` counter-clockwise. The wrench is
//!
//! `T = Σ T_i`,   `τ = Σ r_i × (T_i e1) + spin_i Q_i e1` ([`wrench_from_loads`]):
//! roll about `x_b` comes from the drag torques (a quadrotor's yaw), pitch about `y_b` from
//! the thrust difference of the ±z rotors, yaw about `z_b` from that of the ±y rotors. In the
//! ideal model `T_i` and `Q_i` are both ∝ ω_i², so the wrench is linear in the per-rotor
//! thrusts at *every* speed, `τ = Σ T_i (c spin_i, z_i, −y_i)` with `c = k_m/k_f`, through the
//! 4×4 allocation matrix of [`allocation_matrix`]. In the physical model `Q_i/T_i` grows with
//! J, and the reaction torque is the motor's whole shaft torque `Q_i + J_r ω̇_i`.
//!
//! Hong Hu ([`PropulsionParams::honghu`]) uses the quadrotor-X numbering of PX4 with "front"
//! = `+z_b` (the belly faces the direction of travel in hover): 0 front-right `(+y, +z)`,
//! 1 rear-left `(−y, −z)` (both counter-clockwise, `spin = −1`), 2 front-left `(−y, +z)`,
//! 3 rear-right `(+y, −z)` (both clockwise, `spin = +1`).
//!
//! Gyroscopic torques of the spinning rotors (body rate × rotor momentum) are not modelled.
//! All functions are allocation-free and work on fixed-size arrays.

use nalgebra::{Matrix4, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use crate::dual::{DualScalar, abs, lift3};
use crate::{honghu, limits};

mod ideal;
mod mixer;
pub mod motor;
pub mod propeller;

pub use ideal::{
    derivatives, derivatives_generic, max_rotor_thrust, rotor_thrusts, sanitize_command,
    steady_state_speed, steady_state_speed_generic, steady_state_wrench, step, wrench,
};
pub use mixer::{MixResult, Mixer, mix};
pub use motor::MotorParams;
pub use propeller::PropellerParams;

/// A parameter that failed [`PropulsionParams::validate`]; names the field and its value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PropulsionError {
    #[error("invalid propulsion parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

pub(crate) fn invalid(
    field: &'static str,
    value: String,
    reason: impl Into<String>,
) -> PropulsionError {
    PropulsionError::InvalidParameter {
        field,
        value,
        reason: reason.into(),
    }
}

/// Geometry of the four rotors and the constants of the ideal model (and of the rate
/// controller's mixer).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PropulsionParams {
    /// Motor speed time constant τ_m, s.
    pub time_constant: f64,
    /// Rotor speed at full throttle (steady state, loaded), rad/s.
    pub max_rotor_speed: f64,
    /// Thrust coefficient k_f in `T = k_f ω²`, N·s²/rad².
    pub thrust_coefficient: f64,
    /// Drag-torque coefficient k_m in `Q = k_m ω²`, N·m·s²/rad².
    pub torque_coefficient: f64,
    /// Rotor hub positions relative to the centre of mass, body FRD, m.
    pub rotor_positions: [Vector3<f64>; 4],
    /// Sign of each rotor's reaction torque along `x_b` (±1, see the module docs).
    pub spin: [f64; 4],
}

impl PropulsionParams {
    /// Hong Hu (Lu et al. §8.1): APC 13×10 coefficients from APC's static data (k_f = 4.014e-5,
    /// k_m = 8.626e-7), full throttle 13.69 N per rotor so that 4 × 43 % = m g, hence
    /// `ω_max = sqrt(T_max / k_f)` = 584.0 rad/s (5577 rpm); τ_m = 30 ms (nominal profile);
    /// rotors at `(ROTOR_X, ±ROTOR_Y, ±ROTOR_Z)` in the X order of the module docs. Sources
    /// and the battery-voltage check are in [`honghu`].
    pub fn honghu() -> Self {
        let (x, y, z) = (honghu::ROTOR_X, honghu::ROTOR_Y, honghu::ROTOR_Z);
        Self {
            time_constant: honghu::MOTOR_TIME_CONSTANT,
            max_rotor_speed: (honghu::ROTOR_MAX_THRUST / honghu::ROTOR_THRUST_COEFFICIENT).sqrt(),
            thrust_coefficient: honghu::ROTOR_THRUST_COEFFICIENT,
            torque_coefficient: honghu::ROTOR_TORQUE_COEFFICIENT,
            rotor_positions: [
                Vector3::new(x, y, z),
                Vector3::new(x, -y, -z),
                Vector3::new(x, -y, z),
                Vector3::new(x, y, -z),
            ],
            spin: [-1.0, -1.0, 1.0, 1.0],
        }
    }

    /// Checks the parameters: `time_constant` in [`limits::MOTOR_TIME_CONSTANT`],
    /// `max_rotor_speed` in [`limits::MAX_ROTOR_SPEED`], `thrust_coefficient` and
    /// `torque_coefficient` in [`limits::THRUST_COEFFICIENT`] and
    /// [`limits::TORQUE_COEFFICIENT`], each `rotor_positions` component in
    /// [`limits::OFFSET`]; every `spin` exactly ±1; and the geometry must give a full-rank
    /// allocation in which a pure collective thrust raises every rotor (otherwise [`mix`] has
    /// no meaning). The error names the field.
    pub fn validate(&self) -> Result<(), PropulsionError> {
        let within = |field: &'static str, v: f64, range: &limits::Range, unit: &str| {
            limits::check(v, range, unit).map_err(|r| invalid(field, v.to_string(), r))
        };
        within(
            "time_constant",
            self.time_constant,
            &limits::MOTOR_TIME_CONSTANT,
            "s",
        )?;
        within(
            "max_rotor_speed",
            self.max_rotor_speed,
            &limits::MAX_ROTOR_SPEED,
            "rad/s",
        )?;
        within(
            "thrust_coefficient",
            self.thrust_coefficient,
            &limits::THRUST_COEFFICIENT,
            "N·s²/rad²",
        )?;
        within(
            "torque_coefficient",
            self.torque_coefficient,
            &limits::TORQUE_COEFFICIENT,
            "N·m·s²/rad²",
        )?;
        let positions = || format!("{:?}", self.rotor_positions.map(|r| [r.x, r.y, r.z]));
        for c in self.rotor_positions.iter().flat_map(|r| r.iter()) {
            limits::check(*c, &limits::OFFSET, "m per component")
                .map_err(|r| invalid("rotor_positions", positions(), r))?;
        }
        if self.spin.iter().any(|&s| s != 1.0 && s != -1.0) {
            return Err(invalid(
                "spin",
                format!("{:?}", self.spin),
                "each entry must be +1 or -1",
            ));
        }
        let b = allocation_matrix(self);
        let scale = b.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let inv = b.try_inverse().filter(|inv| {
            inv.iter().all(|x| x.is_finite()) && b.determinant().abs() > 1e-12 * scale.powi(4)
        });
        let Some(inv) = inv else {
            // Blame the geometry if thrust, pitch and yaw alone are dependent, else the spins.
            let g = b.remove_row(1);
            let gram = g * g.transpose();
            return Err(if gram.determinant().abs() <= 1e-12 * gram.norm().powi(3) {
                invalid(
                    "rotor_positions",
                    positions(),
                    "the rotors cannot produce independent thrust, pitch and yaw",
                )
            } else {
                invalid(
                    "spin",
                    format!("{:?}", self.spin),
                    "with these spins the drag torques give no independent roll control",
                )
            });
        };
        if (0..4).any(|i| inv[(i, 0)] <= 0.0) {
            return Err(invalid(
                "rotor_positions",
                positions(),
                "a pure collective thrust must raise every rotor (centre of mass outside the rotors)",
            ));
        }
        Ok(())
    }
}

/// The allocation matrix `B` with `[T, τ_x, τ_y, τ_z]ᵀ = B [T_0, T_1, T_2, T_3]ᵀ`: column `i`
/// is `(1, c spin_i, z_i, −y_i)`, `c = k_m/k_f` (see the module docs).
pub fn allocation_matrix(p: &PropulsionParams) -> Matrix4<f64> {
    let c = p.torque_coefficient / p.thrust_coefficient;
    let mut b = Matrix4::zeros();
    for i in 0..4 {
        let r = &p.rotor_positions[i];
        b[(0, i)] = 1.0;
        b[(1, i)] = c * p.spin[i];
        b[(2, i)] = r.z;
        b[(3, i)] = -r.y;
    }
    b
}

/// The largest torque of each axis alone, N·m, that the rotors produce while holding the
/// collective thrust `thrust` (each rotor within [0, T_max]); at hover thrust for Hong Hu
/// this is `(c, z, y) · m g` = (0.506, 4.00, 5.18) N·m. The smaller of the two directions.
pub fn torque_authority(p: &PropulsionParams, thrust: f64) -> Vector3<f64> {
    let Some(inv) = allocation_matrix(p).try_inverse() else {
        return Vector3::zeros();
    };
    let t_max = max_rotor_thrust(p);
    let base: [f64; 4] = std::array::from_fn(|i| inv[(i, 0)] * thrust);
    Vector3::from_fn(|axis, _| {
        let mut k = f64::INFINITY;
        for (i, &b) in base.iter().enumerate() {
            let dir = inv[(i, axis + 1)].abs();
            if dir > 0.0 {
                // Either sign of the torque moves rotor i by ±dir per N·m.
                k = k.min((t_max - b).min(b).max(0.0) / dir);
            }
        }
        if k.is_finite() { k } else { 0.0 }
    })
}

/// The allocation as a map of per-rotor thrusts, for callers that need `B f` directly.
pub fn wrench_from_thrusts(p: &PropulsionParams, thrusts: &[f64; 4]) -> (f64, Vector3<f64>) {
    let w = allocation_matrix(p) * Vector4::from(*thrusts);
    (w[0], Vector3::new(w[1], w[2], w[3]))
}

/// The wrench of per-rotor loads: thrusts `T_i` along `x_b` (N) and reaction torques `Q_i`
/// on the airframe (N·m, in each rotor's sense, signed on `x_b` by `spin_i`):
/// `(Σ T_i, Σ r_i × (T_i e1) + spin_i Q_i e1)`.
#[inline]
pub fn wrench_from_loads(
    p: &PropulsionParams,
    thrusts: &[f64; 4],
    reaction: &[f64; 4],
) -> (f64, Vector3<f64>) {
    wrench_from_loads_generic(p, thrusts, reaction)
}

/// [`wrench_from_loads`] over any [`DualScalar`] (linear in the loads).
#[inline]
pub fn wrench_from_loads_generic<T: DualScalar>(
    p: &PropulsionParams,
    thrusts: &[T; 4],
    reaction: &[T; 4],
) -> (T, Vector3<T>) {
    let mut thrust = T::zero();
    let mut torque = Vector3::zeros();
    for i in 0..4 {
        thrust += thrusts[i];
        torque += lift3::<T>(&p.rotor_positions[i]).cross(&Vector3::new(
            thrusts[i],
            T::zero(),
            T::zero(),
        ));
        torque.x += reaction[i] * p.spin[i];
    }
    (thrust, torque)
}

/// Airspeed component along the thrust axis, m/s: `x_b · (v − w)` with `x_b` the body x axis
/// of `attitude` (body to world) and `v`, `w` the vehicle and wind velocities (world). Positive
/// when the air meets the propellers from ahead (forward flight), negative in a descent into
/// the slipstream.
#[inline]
pub fn axial_airspeed(
    attitude: &UnitQuaternion<f64>,
    velocity: &Vector3<f64>,
    wind: &Vector3<f64>,
) -> f64 {
    axial_airspeed_generic(attitude, velocity, wind)
}

/// [`axial_airspeed`] over any [`DualScalar`] (smooth).
#[inline]
pub fn axial_airspeed_generic<T: DualScalar>(
    attitude: &UnitQuaternion<T>,
    velocity: &Vector3<T>,
    wind: &Vector3<T>,
) -> T {
    (attitude * Vector3::x()).dot(&(velocity - wind))
}

/// The two propulsion models: the `model` parameter of the `tailsitter_propulsion` unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelKind {
    /// 0, "ideal": first-order lag, `T = k_f ω²`, `Q = k_m ω²` ([`derivatives`]).
    Ideal,
    /// 1, "motor_propeller": DC motor and the APC 13×10E in axial flow.
    MotorPropeller,
}

impl ModelKind {
    /// The model numbered `index` (0 ideal, 1 motor_propeller).
    pub fn from_index(index: i32) -> Result<Self, PropulsionError> {
        match index {
            0 => Ok(Self::Ideal),
            1 => Ok(Self::MotorPropeller),
            other => Err(invalid(
                "model",
                other.to_string(),
                "must be 0 (ideal) or 1 (motor_propeller)",
            )),
        }
    }

    pub fn index(self) -> i32 {
        match self {
            Self::Ideal => 0,
            Self::MotorPropeller => 1,
        }
    }
}

/// Everything a propulsion unit evaluates, per rotor and in total, in f64 or any
/// [`DualScalar`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PropulsionOutput<T = f64> {
    /// Rotor accelerations `ω̇_i`, rad/s².
    pub acceleration: [T; 4],
    /// Rotor thrusts `T_i` along `x_b`, N.
    pub rotor_thrust: [T; 4],
    /// Aerodynamic torques `Q_i` of the propellers, opposing their rotation (negative when
    /// windmilling), N·m.
    pub rotor_torque: [T; 4],
    /// Motor currents, A (0 in the ideal model, which has no motor).
    pub current: [T; 4],
    /// Advance ratios `V/(nD)` ([`propeller::advance_ratio`]).
    pub advance_ratio: [T; 4],
    /// Total thrust along `x_b`, N.
    pub thrust: T,
    /// Torque about the centre of mass, body FRD, N·m.
    pub torque: Vector3<T>,
}

/// A propulsion model: which model, the geometry (and the ideal model's constants), the motor
/// and the propeller. The physical model uses `rotors` only for `rotor_positions` and `spin`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PropulsionModel {
    pub kind: ModelKind,
    pub rotors: PropulsionParams,
    pub motor: MotorParams,
    pub propeller: PropellerParams,
}

impl PropulsionModel {
    /// Hong Hu with the physical model: [`PropulsionParams::honghu`], [`MotorParams::honghu`],
    /// [`PropellerParams::honghu`].
    pub fn honghu() -> Self {
        Self {
            kind: ModelKind::MotorPropeller,
            rotors: PropulsionParams::honghu(),
            motor: MotorParams::honghu(),
            propeller: PropellerParams::honghu(),
        }
    }

    /// Hong Hu with the ideal model of the given time constant.
    pub fn honghu_ideal(time_constant: f64) -> Self {
        let mut m = Self::honghu();
        m.kind = ModelKind::Ideal;
        m.rotors.time_constant = time_constant;
        m
    }

    /// Every part validated (the motor and propeller even for the ideal model, so that a bad
    /// value is reported whichever model runs).
    pub fn validate(&self) -> Result<(), PropulsionError> {
        self.rotors.validate()?;
        self.motor.validate()?;
        self.propeller.validate()
    }

    /// Thrust (N) and aerodynamic torque (N·m) of one rotor at `omega` in the axial airspeed
    /// `v_axial` (ignored by the ideal model).
    #[inline]
    pub fn rotor_loads(&self, omega: f64, v_axial: f64) -> (f64, f64) {
        self.rotor_loads_generic(omega, v_axial)
    }

    /// [`rotor_loads`](Self::rotor_loads) over any [`DualScalar`]: `k ω|ω|` (C¹) for the
    /// ideal model, [`propeller::loads_generic`] for the physical one.
    #[inline]
    pub fn rotor_loads_generic<T: DualScalar>(&self, omega: T, v_axial: T) -> (T, T) {
        match self.kind {
            ModelKind::Ideal => {
                let w2 = omega * abs(omega);
                (
                    w2 * self.rotors.thrust_coefficient,
                    w2 * self.rotors.torque_coefficient,
                )
            }
            ModelKind::MotorPropeller => propeller::loads_generic(&self.propeller, omega, v_axial),
        }
    }

    /// Rotor accelerations, loads and the wrench at the rotor speeds `speed` (rad/s), the
    /// throttle commands `command` (clamped to [0, 1], NaN as 0) and the axial airspeed
    /// `v_axial` (m/s, [`axial_airspeed`]).
    pub fn evaluate(&self, speed: &[f64; 4], command: &[f64; 4], v_axial: f64) -> PropulsionOutput {
        self.evaluate_generic(speed, command, v_axial)
    }

    /// [`evaluate`](Self::evaluate) over any [`DualScalar`], for the directional derivatives of
    /// the `tailsitter_propulsion` unit: exact where the model is smooth, the derivative of the
    /// branch taken at the clamps (throttle, current), the propeller curve's knots and the
    /// ideal model's `√u` at `u = 0` (see the `_generic` functions it calls).
    pub fn evaluate_generic<T: DualScalar>(
        &self,
        speed: &[T; 4],
        command: &[T; 4],
        v_axial: T,
    ) -> PropulsionOutput<T> {
        let zero = [T::zero(); 4];
        let mut out = PropulsionOutput {
            acceleration: zero,
            rotor_thrust: zero,
            rotor_torque: zero,
            current: zero,
            advance_ratio: speed
                .map(|w| propeller::advance_ratio_generic(&self.propeller, w, v_axial)),
            thrust: T::zero(),
            torque: Vector3::zeros(),
        };
        let mut reaction = zero;
        if self.kind == ModelKind::Ideal {
            out.acceleration = ideal::derivatives_generic(&self.rotors, speed, command);
        }
        for i in 0..4 {
            let (t, q) = self.rotor_loads_generic(speed[i], v_axial);
            out.rotor_thrust[i] = t;
            out.rotor_torque[i] = q;
            reaction[i] = q;
            if self.kind == ModelKind::MotorPropeller {
                let current = self.motor.current_generic(command[i], speed[i]);
                let shaft = self.motor.shaft_torque_generic(current, speed[i]);
                out.current[i] = current;
                out.acceleration[i] = (shaft - q) / self.motor.rotor_inertia;
                // The airframe takes the whole shaft torque, Q + J_r ω̇.
                reaction[i] = shaft;
            }
        }
        (out.thrust, out.torque) =
            wrench_from_loads_generic(&self.rotors, &out.rotor_thrust, &reaction);
        out
    }

    /// Steady rotor speed at throttle `u` (clamped to [0, 1], NaN as 0) in the axial airspeed
    /// `v_axial`, rad/s: `ω_max √u` (ideal), or the speed at which the shaft torque balances
    /// the propeller's (bisection; the torque balance falls with the speed).
    pub fn steady_state_speed(&self, u: f64, v_axial: f64) -> f64 {
        let u = if u.is_nan() { 0.0 } else { u.clamp(0.0, 1.0) };
        match self.kind {
            ModelKind::Ideal => self.rotors.max_rotor_speed * u.sqrt(),
            ModelKind::MotorPropeller => {
                let balance = |w: f64| {
                    let shaft = self.motor.shaft_torque(self.motor.current(u, w), w);
                    shaft - propeller::loads(&self.propeller, w, v_axial).1
                };
                // balance(0) ≥ 0: the current is ≥ 0 there and a stopped rotor in a wind is
                // driven (Q ≤ 0).
                decreasing_root(balance, 0.0)
            }
        }
    }
}

/// The root of `f` (decreasing through zero) above `lo` where `f(lo) ≥ 0`, by bracketing
/// upwards from 100 rad/s and bisecting to machine precision; [`limits::ROTOR_SPEED`]'s upper
/// end if `f` stays positive there.
fn decreasing_root(f: impl Fn(f64) -> f64, lo: f64) -> f64 {
    let top = *limits::ROTOR_SPEED.end();
    let (mut lo, mut hi) = (lo, lo.max(50.0));
    while f(hi) > 0.0 {
        if hi >= top {
            return top;
        }
        lo = hi;
        hi = (2.0 * hi).min(top);
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The rotor speed (rad/s) at which one rotor gives `thrust_per_rotor` (N) in the axial
/// airspeed `axial_airspeed` (m/s): `√(T/k_f)` for the ideal model; for the physical model the
/// root of `C_T(V/(nD)) ρ n² D⁴ = T`, unique for `T > 0` because there the thrust rises with the
/// speed (`C_T > 0` falls with J). A request `≤ 0` gives the zero-thrust speed (0 for the ideal
/// model and in still air; the windmill side of the curve is not inverted).
pub fn rotor_speed_for_thrust(
    params: &PropulsionModel,
    thrust_per_rotor: f64,
    axial_airspeed: f64,
) -> f64 {
    let thrust = if thrust_per_rotor.is_nan() {
        0.0
    } else {
        thrust_per_rotor.max(0.0)
    };
    match params.kind {
        ModelKind::Ideal => (thrust / params.rotors.thrust_coefficient).sqrt(),
        ModelKind::MotorPropeller => {
            let p = &params.propeller;
            let zero = if axial_airspeed > 0.0 {
                std::f64::consts::TAU * axial_airspeed
                    / (propeller::ZERO_THRUST_ADVANCE_RATIO * p.diameter)
            } else {
                0.0
            };
            if thrust == 0.0 {
                return zero;
            }
            decreasing_root(|w| thrust - propeller::loads(p, w, axial_airspeed).0, zero)
        }
    }
}
