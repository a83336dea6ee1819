//! Differential flatness transform of the tail-sitter in coordinated flight (Lu et al. 2023 §4,
//! Algorithm 1): flat output `p⁽¹⁾…p⁽⁴⁾` and surrogate wind `w̄` → attitude `R`, thrust
//! acceleration `a_T`, body rate `ω`, `ω̇` and control torque `τ`.
//!
//! Regular branch: `y_b` (16)–(17), γ (21), α from `F(α) = 0` (22), `a_T` (20a), `R` (24),
//! `[ȧ_T; ω] = N⁻¹h` (26)–(30). Singular branches: `‖v_a‖ < v_min` (35)–(39) and `γ ∈ Γ`
//! (36), (41), both holding `z_b^fix`, joined to the regular one continuously (below).
//! `[ä_T; ω̇]` from (31) and `τ` from (32).
//!
//! Ṅ and ḣ are exact: the core (lines 2–22 of Algorithm 1) is generic over the scalar
//! ([`FlatScalar`]) and is evaluated once in forward-mode dual numbers whose dual part carries
//! d/dt (`p⁽¹⁾,p⁽²⁾,p⁽³⁾` seeded with `p⁽²⁾,p⁽³⁾,p⁽⁴⁾`, `w̄` constant); α's dual part comes from
//! one Newton step in dual arithmetic at the f64 root (the implicit-function derivative). The
//! same core in `DualSVec64<9>` gives `∂u/∂p⁽¹:³⁾` of `u = (a_T, ω)` (Appendix G, eq. (51)).
//! Branch and root are chosen in f64 ([`Plan`]) and held fixed while differentiating.
//!
//! Conventions (ARCHITECTURE.md §3): NED world, FRD body with `x_b` the thrust axis,
//! `R = [x_b y_b z_b]` body→world.
//!
//! # Where the branches meet
//! The paper's switches step the reference: at `‖v_a‖ = v_min` (35) drops f_a (a tilt of
//! `asin(c_z/h)`, ≈1.4 mrad for Hong Hu), and at `v_min` and γ_min the rule for `y_b` changes
//! from (36) to (17), a yaw step of the angle between `z_b^fix × (v̇ − g)` and
//! `v_a × (v̇ − g)` (0.87 rad on `window_single`, which leaves hover 49° east of the held
//! `z_b^fix` = north). Chosen here, in the paper's terms:
//! * below v_min, f_a is kept in the form of the γ branch (41) (α from (22) about the `y_b`
//!   of (36)); only below [`AERO_CUTOFF`]`·v_min` does (35)/(39) neglect it, where it is
//!   below 5e-6 m/s². (41) tends to (39) as `v_a → 0`, so the low branch is continuous in
//!   itself and with the γ branch, and (1b) holds through it;
//! * `y_b ∥ u × (v̇ − g)` with `u` moving from `z_b^fix` (36) to `r v_a` (17) over the bands
//!   [`FlatnessParams::v_blend`] and [`FlatnessParams::gamma_blend`] above v_min and γ_min
//!   ([`Branch::Blend`]), with a C² weight; N's first row is (41a) for the moving `u`, so
//!   ω, ω̇ and τ are the derivatives of the blended attitude (module `blend`);
//! * [`Flatness::departure_body_z`] picks the start hover's `z_b^fix` along the direction
//!   the trajectory leaves in, so that the yaw held through hover is (17)'s at v_min and the
//!   band has no yaw to make up.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Matrix4, Rotation3, SMatrix, SVector, UnitQuaternion, Vector3, Vector4};
use num_dual::{Dual64, DualSVec64};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, Range};
use vtol_models::rigid_body::RigidBodyParams;
use vtol_models::tailsitter_aero::TailsitterAero;

pub use crate::trajectory::FlatOutput;

mod alpha;
mod blend;
mod branch;
mod core;

pub use self::branch::AERO_CUTOFF;
pub use self::core::FlatScalar;

/// Parameters of the transform.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlatnessParams {
    /// Mass m, kg.
    pub mass: f64,
    /// Inertia J (body), kg·m².
    pub inertia: Matrix3<f64>,
    /// Gravity g (world NED), m/s².
    pub gravity: Vector3<f64>,
    /// Airspeed threshold v_min of the low-airspeed branch (§4.3.2), m/s (paper: 0.5).
    pub v_min: f64,
    /// Angle threshold γ_min of the set Γ (§4.3.3), rad (paper: 5°).
    pub gamma_min: f64,
    /// Free-fall threshold on ‖v̇ − g‖ (singularity (34a)), m/s²: below it the transform
    /// returns [`FlatnessError::FreeFall`].
    pub min_specific_force: f64,
    /// Width of the airspeed band above `v_min` over which `y_b` moves from the held rule
    /// (36) to (17), m/s (0: the paper's switch at `v_min`). See the module documentation, *Where the branches meet*.
    pub v_blend: f64,
    /// Width of the band of γ outside Γ (from γ_min to γ_min + `gamma_blend`) over which
    /// `y_b` moves from (36) to (17), rad (0: the paper's switch at γ_min).
    pub gamma_blend: f64,
}

impl FlatnessParams {
    /// Hong Hu (`vtol_models::honghu`), v_min = 0.5 m/s, γ_min = 5° (the paper's), free fall
    /// below 1e-3·|g|, blend bands 0.5 m/s and 5° (regular (17) from 1 m/s and 10°): wide
    /// enough that the turn of `y_b` across them stays a slow one, narrow enough that (1b)
    /// with the plant's side force stays within 1e-2 m/s² (‖f_a‖/m ≤ 0.05 m/s² at 1 m/s).
    pub fn honghu() -> Self {
        use vtol_models::honghu;
        FlatnessParams {
            mass: honghu::MASS,
            inertia: honghu::inertia(),
            gravity: Vector3::new(0.0, 0.0, honghu::GRAVITY),
            v_min: 0.5,
            gamma_min: 5f64.to_radians(),
            min_specific_force: 1e-3 * honghu::GRAVITY,
            v_blend: 0.5,
            gamma_blend: 5f64.to_radians(),
        }
    }

    /// Range of `v_min`, m/s: > 0 (the branch test divides by the airspeed), and no transition
    /// of a small VTOL happens above 50 m/s.
    pub const V_MIN: Range = 1e-3..=50.0;
    /// Range of `gamma_min`, rad: strictly inside (0, π/2).
    pub const GAMMA_MIN: Range = 1e-6..=(std::f64::consts::FRAC_PI_2 - 1e-6);
    /// Range of `v_blend`, m/s: 0 (no band) up to the largest `v_min`.
    pub const V_BLEND: Range = 0.0..=50.0;
    /// Range of `gamma_blend`, rad: 0 (no band) up to π/2 (with `gamma_min + gamma_blend`
    /// < π/2 checked by [`Flatness::new`]).
    pub const GAMMA_BLEND: Range = 0.0..=std::f64::consts::FRAC_PI_2;
}

/// State carried between calls (Algorithm 1, lines 1, 19, 24).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Memory {
    /// `y_b^prev` of the sign rule (16).
    pub y_b_prev: Vector3<f64>,
    /// `z_b^fix` held in the singular branches (36); set to `z_b` by the regular branch.
    pub z_b_fix: Vector3<f64>,
    /// α of the previous call, the initial guess of (22), rad.
    pub alpha_prev: f64,
}

impl Memory {
    /// Explicit memory.
    pub fn new(y_b_prev: Vector3<f64>, z_b_fix: Vector3<f64>, alpha_prev: f64) -> Self {
        Memory {
            y_b_prev,
            z_b_fix,
            alpha_prev,
        }
    }

    /// Hover with the belly `z_b` toward the horizontal `z_b_fix` (NED gravity): `x_b` up,
    /// `y_b = z_b^fix × x_b`, α_prev = 90° (the low-airspeed branch replaces it by the α of
    /// `Rᵀv_a` as soon as the airspeed is non-zero). `z_b_fix` north is the normal attitude
    /// for departing north; south departs north inverted.
    pub fn hover(z_b_fix: Vector3<f64>) -> Self {
        let up = -Vector3::z();
        let y = z_b_fix.cross(&up);
        let y_b_prev = y.try_normalize(1e-12).unwrap_or_else(Vector3::y);
        Memory {
            y_b_prev,
            z_b_fix,
            alpha_prev: 0.5 * PI,
        }
    }
}

/// Which case of Algorithm 1 produced the reference. The discriminants are the `branch` output
/// of the `flatness` FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum Branch {
    /// Coordinated flight, (16)–(30) (lines 17–19).
    Regular = 0,
    /// `‖v_a‖ < v_min`: aerodynamics neglected, (35)–(39) (lines 5–8).
    LowAirspeed = 1,
    /// `γ ∈ Γ`: `y_b` from (36), N and h from (41) (lines 12–15).
    GammaSingular = 2,
    /// Between the singular branches and the regular one (`v_min ≤ ‖v_a‖ < v_min + v_blend`
    /// or γ within `gamma_blend` of Γ): `y_b ∥ u × (v̇ − g)` with `u` moving from `z_b^fix`
    /// to `r v_a`, N and h from (41) for that moving `u` (module documentation, *Where the branches meet*).
    Blend = 3,
}

/// Reference state and input at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// p, world NED, m.
    pub position: Vector3<f64>,
    /// v, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// R as a unit quaternion (body→world).
    pub attitude: UnitQuaternion<f64>,
    /// R = [x_b y_b z_b] (24).
    pub rotation: Matrix3<f64>,
    /// a_T (20a), (35), m/s².
    pub thrust_accel: f64,
    /// ȧ_T (29), m/s³.
    pub thrust_accel_rate: f64,
    /// ä_T (31), m/s⁴.
    pub thrust_accel_second_derivative: f64,
    /// ω (29), body, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// ω̇ (31), body, rad/s².
    pub angular_acceleration: Vector3<f64>,
    /// τ (32), body, N·m.
    pub torque: Vector3<f64>,
    /// α, rad in (−π, π]: the root of (22); in the low-airspeed branch the α of `Rᵀv_a`
    /// (0 at zero airspeed).
    pub angle_of_attack: f64,
    /// γ (21): signed angle from `v_a` to `v̇ − g` about `y_b` (not the classical flight-path
    /// angle); in the low-airspeed branch the unsigned angle (0 at zero airspeed).
    pub flight_path_angle: f64,
    /// ‖v_a‖, m/s.
    pub airspeed: f64,
    /// The transform's `f_a` (6) at β = 0, body, N (zero in the low-airspeed branch, where
    /// the paper neglects it).
    pub aero_force: Vector3<f64>,
    /// `M_a` of the aerodynamic model at the reference state (β = 0 in the regular branch),
    /// with rate damping at ω, body, N·m: the one used in (32).
    pub aero_moment: Vector3<f64>,
    /// Branch of Algorithm 1.
    pub branch: Branch,
    /// Weight σ of the regular rule (17) for `y_b`: 1 in the regular branch, 0 in the
    /// singular ones, in between in [`Branch::Blend`].
    pub blend_weight: f64,
    /// det(N) (33), (40), (42).
    pub det_n: f64,
}

/// Why the transform has no answer.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FlatnessError {
    /// A parameter out of range.
    #[error("flatness parameter {name} = {value}: {reason}")]
    Parameter {
        name: &'static str,
        value: String,
        reason: String,
    },
    /// Mass, inertia or gravity rejected by `RigidBodyParams::validate`, or bad aerodynamic
    /// parameters.
    #[error("flatness parameters: {0}")]
    Model(String),
    /// A NaN or infinite input.
    #[error("flatness input {name} is not finite: {value}")]
    NonFinite { name: &'static str, value: String },
    /// ‖v̇ − g‖ below the threshold: free fall, singularity (34a).
    #[error(
        "free fall: ‖v̇ − g‖ = {specific_force} m/s² < {min} m/s² (singularity (34a)); the \
         thrust direction and attitude are undefined, plan the trajectory away from v̇ = g"
    )]
    FreeFall { specific_force: f64, min: f64 },
    /// `z_b^fix` parallel to `v̇ − g`: (36) undefined.
    #[error(
        "z_b^fix = {z_b_fix:?} is parallel to v̇ − g in the {branch:?} branch: (36) leaves \
         y_b undefined"
    )]
    ZFixParallel { z_b_fix: [f64; 3], branch: Branch },
    /// F(α) of (22) has no root.
    #[error("F(α) = h sin(γ − α) + c_z(α, 0) has no root (h = {h}, γ = {gamma} rad)")]
    NoRoot { h: f64, gamma: f64 },
    /// N of (29) singular (∂F/∂α = 0 at the root, Theorem 3).
    #[error("N singular in the {branch:?} branch (det N = {det_n}, ∂F/∂α = {df_dalpha})")]
    SingularN {
        branch: Branch,
        det_n: f64,
        df_dalpha: f64,
    },
    /// A result came out non-finite.
    #[error("flatness result {name} is not finite")]
    NonFiniteResult { name: &'static str },
}

/// Branch, root and held vectors chosen in f64 (Algorithm 1 decisions), fixed while the
/// generic core is differentiated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// Branch.
    pub branch: Branch,
    /// Sign r of (16).
    pub r: f64,
    /// Root α of (22) (regular and γ branches; unused in the low-airspeed branch), rad.
    pub alpha: f64,
    /// c_z(α, 0) at the root.
    pub c_z: f64,
    /// ∂F/∂α at the root (86).
    pub df_dalpha: f64,
    /// `z_b^fix` used by (36).
    pub z_b_fix: Vector3<f64>,
    /// h (23) (0 in the low-airspeed branch).
    pub h: f64,
    /// γ (21) (signed about the `y_b` actually used).
    pub gamma: f64,
    /// Weight σ of (17) in the rule for `y_b` (1 regular, 0 singular, between in the band).
    pub sigma: f64,
    /// The low-airspeed branch with f_a neglected, (35) and (39): below
    /// [`AERO_CUTOFF`]`·v_min` of airspeed ⊥ `y_b`.
    pub neglect_aero: bool,
}

/// Lines 2–22 of Algorithm 1 in the scalar `T`: R, a_T, f_a and the linear system N, h of
/// (29) ((30), (39) or (41) by branch).
#[derive(Clone, Copy, Debug)]
pub struct Core<T: FlatScalar> {
    /// R = [x_b y_b z_b].
    pub rotation: Matrix3<T>,
    /// a_T.
    pub thrust_accel: T,
    /// The transform's f_a (body, β = 0; zero in the low-airspeed branch), N.
    pub aero_force: Vector3<T>,
    /// N of (29).
    pub n: Matrix4<T>,
    /// h of (29).
    pub h: Vector4<T>,
    /// α (with its implicit derivative in the dual part).
    pub alpha: T,
}

impl<T: FlatScalar> Core<T> {
    /// `[ȧ_T; ω] = N⁻¹h` (29) by LU in `T`.
    pub fn solve(&self) -> Option<Vector4<T>> {
        self.n.lu().solve(&self.h)
    }
}

/// The transform: parameters and the aerodynamic model (the same one the plant uses).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Flatness {
    params: FlatnessParams,
    aero: TailsitterAero,
}

fn parameter(name: &'static str, value: impl ToString, reason: &str) -> FlatnessError {
    FlatnessError::Parameter {
        name,
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

/// Angle into (−π, π].
fn wrap(a: f64) -> f64 {
    let w = a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor();
    if w <= -PI { w + 2.0 * PI } else { w }
}

impl Flatness {
    /// Validates the parameters (mass, inertia, gravity as `RigidBodyParams`, the thresholds
    /// in [`FlatnessParams::V_MIN`] and [`FlatnessParams::GAMMA_MIN`], the aerodynamic
    /// parameters).
    pub fn new(params: FlatnessParams, aero: TailsitterAero) -> Result<Self, FlatnessError> {
        RigidBodyParams {
            mass: params.mass,
            inertia: params.inertia,
            gravity: params.gravity,
        }
        .validate()
        .map_err(|e| FlatnessError::Model(e.to_string()))?;
        if params.gravity.norm() == 0.0 {
            return Err(parameter("gravity", "0", "must be non-zero"));
        }
        limits::check(params.v_min, &FlatnessParams::V_MIN, "m/s")
            .map_err(|r| parameter("v_min", params.v_min, &r))?;
        limits::check(params.gamma_min, &FlatnessParams::GAMMA_MIN, "rad")
            .map_err(|r| parameter("gamma_min", params.gamma_min, &r))?;
        limits::check(params.v_blend, &FlatnessParams::V_BLEND, "m/s")
            .map_err(|r| parameter("v_blend", params.v_blend, &r))?;
        limits::check(params.gamma_blend, &FlatnessParams::GAMMA_BLEND, "rad")
            .map_err(|r| parameter("gamma_blend", params.gamma_blend, &r))?;
        if params.gamma_min + params.gamma_blend >= 0.5 * PI {
            return Err(parameter(
                "gamma_blend",
                params.gamma_blend,
                &format!(
                    "gamma_min + gamma_blend = {} rad must be < π/2",
                    params.gamma_min + params.gamma_blend
                ),
            ));
        }
        if !(params.min_specific_force.is_finite() && params.min_specific_force > 0.0) {
            return Err(parameter(
                "min_specific_force",
                params.min_specific_force,
                "must be finite and > 0 m/s²",
            ));
        }
        aero.params
            .validate()
            .map_err(|e| FlatnessError::Model(e.to_string()))?;
        Ok(Flatness { params, aero })
    }

    /// Hong Hu parameters and aerodynamic model.
    pub fn honghu() -> Self {
        Flatness::new(FlatnessParams::honghu(), TailsitterAero::honghu())
            .expect("Hong Hu parameters are valid")
    }

    /// The parameters.
    pub fn params(&self) -> &FlatnessParams {
        &self.params
    }

    /// The aerodynamic model.
    pub fn aero(&self) -> &TailsitterAero {
        &self.aero
    }

    /// N, h (29) and their exact time derivatives Ṅ, ḣ (one `Dual64` pass), without
    /// updating `memory`.
    pub fn linear_system(
        &self,
        flat: &FlatOutput,
        wind: &Vector3<f64>,
        memory: &Memory,
    ) -> Result<LinearSystem, FlatnessError> {
        let plan = self.plan(flat, wind, memory)?;
        let core = self.dual_core(flat, wind, &plan);
        Ok(LinearSystem {
            n: core.n.map(|x| x.re),
            h: core.h.map(|x| x.re),
            n_dot: core.n.map(|x| x.eps),
            h_dot: core.h.map(|x| x.eps),
            plan,
        })
    }

    fn dual_core(&self, flat: &FlatOutput, wind: &Vector3<f64>, plan: &Plan) -> Core<Dual64> {
        let d = |x: &Vector3<f64>, dx: &Vector3<f64>| {
            Vector3::new(
                Dual64::new(x.x, dx.x),
                Dual64::new(x.y, dx.y),
                Dual64::new(x.z, dx.z),
            )
        };
        self.core(
            &d(&flat.velocity, &flat.acceleration),
            &d(&flat.acceleration, &flat.jerk),
            &d(&flat.jerk, &flat.snap),
            wind,
            plan,
        )
    }

    /// Algorithm 1, one full evaluation: state, `a_T`, `ω` (29), `ȧ_T`, `ω̇` and `ä_T` (31),
    /// `τ` (32). Updates `memory` (lines 19, 24, and α_prev).
    pub fn transform(
        &self,
        flat: &FlatOutput,
        wind: &Vector3<f64>,
        memory: &mut Memory,
    ) -> Result<Reference, FlatnessError> {
        let plan = self.plan(flat, wind, memory)?;
        let core = self.dual_core(flat, wind, &plan);
        let n = core.n.map(|x| x.re);
        let n_dot = core.n.map(|x| x.eps);
        let h = core.h.map(|x| x.re);
        let h_dot = core.h.map(|x| x.eps);
        let lu = n.lu();
        let singular = || FlatnessError::SingularN {
            branch: plan.branch,
            det_n: n.determinant(),
            df_dalpha: plan.df_dalpha,
        };
        // (29) and (31): ḃ = −N⁻¹ Ṅ N⁻¹ h + N⁻¹ ḣ.
        let b = lu.solve(&h).ok_or_else(singular)?;
        let b_dot = lu.solve(&(h_dot - n_dot * b)).ok_or_else(singular)?;
        let rotation = core.rotation.map(|x| x.re);
        let omega = Vector3::new(b[1], b[2], b[3]);
        let omega_dot = Vector3::new(b_dot[1], b_dot[2], b_dot[3]);
        let attitude =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rotation));
        // (32) with M_a of the aerodynamic model at the reference state (rate damping at ω).
        let aero = self.aero.evaluate(&flat.velocity, &attitude, &omega, wind);
        let j = &self.params.inertia;
        let torque = j * omega_dot - aero.moment_body + omega.cross(&(j * omega));
        let va = flat.velocity - wind;
        let airspeed = va.norm();
        let (alpha, gamma) = match plan.neglect_aero {
            true => {
                let s = flat.acceleration - self.params.gravity;
                let vb = rotation.transpose() * va;
                if airspeed > 0.0 {
                    (vb.z.atan2(vb.x), va.cross(&s).norm().atan2(s.dot(&va)))
                } else {
                    (0.0, 0.0)
                }
            }
            false => (wrap(core.alpha.re), plan.gamma),
        };
        let reference = Reference {
            position: flat.position,
            velocity: flat.velocity,
            attitude,
            rotation,
            thrust_accel: core.thrust_accel.re,
            thrust_accel_rate: b[0],
            thrust_accel_second_derivative: b_dot[0],
            angular_velocity: omega,
            angular_acceleration: omega_dot,
            torque,
            angle_of_attack: alpha,
            flight_path_angle: gamma,
            airspeed,
            aero_force: core.aero_force.map(|x| x.re),
            aero_moment: aero.moment_body,
            branch: plan.branch,
            blend_weight: plan.sigma,
            det_n: n.determinant(),
        };
        check_reference(&reference)?;
        update_memory(memory, &plan, &rotation, &va);
        Ok(reference)
    }

    /// `u = (a_T, ω)` (45b) and `∂u/∂(p⁽¹⁾, p⁽²⁾, p⁽³⁾)` (4×9, columns v, v̇, v̈; Appendix G,
    /// (51)) from one `DualSVec64<9>` pass of the core. Updates `memory` like
    /// [`transform`](Self::transform).
    pub fn input_gradient(
        &self,
        flat: &FlatOutput,
        wind: &Vector3<f64>,
        memory: &mut Memory,
    ) -> Result<(Vector4<f64>, SMatrix<f64, 4, 9>), FlatnessError> {
        type D9 = DualSVec64<9>;
        let plan = self.plan(flat, wind, memory)?;
        let seed = |x: &Vector3<f64>, k: usize| {
            Vector3::new(
                D9::from_re(x.x).derivative(k),
                D9::from_re(x.y).derivative(k + 1),
                D9::from_re(x.z).derivative(k + 2),
            )
        };
        let core = self.core(
            &seed(&flat.velocity, 0),
            &seed(&flat.acceleration, 3),
            &seed(&flat.jerk, 6),
            wind,
            &plan,
        );
        let eps = |x: &D9| -> SVector<f64, 9> { x.eps.0.unwrap_or_else(SVector::zeros) };
        let n = core.n.map(|x| x.re);
        let lu = n.lu();
        let singular = || FlatnessError::SingularN {
            branch: plan.branch,
            det_n: n.determinant(),
            df_dalpha: plan.df_dalpha,
        };
        let b = lu.solve(&core.h.map(|x| x.re)).ok_or_else(singular)?;
        // ∂b = N⁻¹ (∂h − ∂N b), all 9 directions at once.
        let mut rhs = SMatrix::<f64, 4, 9>::zeros();
        for i in 0..4 {
            let mut row = eps(&core.h[i]);
            for k in 0..4 {
                row -= eps(&core.n[(i, k)]) * b[k];
            }
            rhs.set_row(i, &row.transpose());
        }
        let db = lu.solve(&rhs).ok_or_else(singular)?;
        let mut grad = db;
        grad.set_row(0, &eps(&core.thrust_accel).transpose());
        let u = Vector4::new(core.thrust_accel.re, b[1], b[2], b[3]);
        if !(u.iter().all(|x| x.is_finite()) && grad.iter().all(|x| x.is_finite())) {
            return Err(FlatnessError::NonFiniteResult {
                name: "input gradient",
            });
        }
        update_memory(
            memory,
            &plan,
            &core.rotation.map(|x| x.re),
            &(flat.velocity - wind),
        );
        Ok((u, grad))
    }
}

/// N, h of (29) and Ṅ, ḣ (Appendix C, E.2, F.2), exact by forward-mode duals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearSystem {
    /// N.
    pub n: Matrix4<f64>,
    /// h.
    pub h: Vector4<f64>,
    /// Ṅ.
    pub n_dot: Matrix4<f64>,
    /// ḣ.
    pub h_dot: Vector4<f64>,
    /// The decisions it was built with.
    pub plan: Plan,
}

/// Algorithm 1 lines 19 and 24, and α_prev for the next root of (22): the root, or with f_a
/// neglected (35) the α of `Rᵀv_a` (kept at zero airspeed). `z_b^fix` follows `z_b` only in
/// the regular branch proper: through the blend band it is held, because the band's `u`
/// (and its derivative in N, h) is built on a constant `z_b^fix`.
fn update_memory(memory: &mut Memory, plan: &Plan, rotation: &Matrix3<f64>, va: &Vector3<f64>) {
    memory.y_b_prev = rotation.column(1).into_owned();
    if plan.branch == Branch::Regular {
        memory.z_b_fix = rotation.column(2).into_owned();
    }
    if !plan.neglect_aero {
        memory.alpha_prev = wrap(plan.alpha);
    } else if va.norm() > 0.0 {
        let vb = rotation.transpose() * va;
        memory.alpha_prev = vb.z.atan2(vb.x);
    }
}

fn check_reference(r: &Reference) -> Result<(), FlatnessError> {
    let finite3 = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
    let checks: [(&'static str, bool); 8] = [
        ("rotation", r.rotation.iter().all(|x| x.is_finite())),
        ("thrust_accel", r.thrust_accel.is_finite()),
        ("thrust_accel_rate", r.thrust_accel_rate.is_finite()),
        (
            "thrust_accel_second_derivative",
            r.thrust_accel_second_derivative.is_finite(),
        ),
        ("angular_velocity", finite3(&r.angular_velocity)),
        ("angular_acceleration", finite3(&r.angular_acceleration)),
        ("torque", finite3(&r.torque)),
        (
            "angle_of_attack",
            r.angle_of_attack.is_finite() && r.flight_path_angle.is_finite(),
        ),
    ];
    for (name, ok) in checks {
        if !ok {
            return Err(FlatnessError::NonFiniteResult { name });
        }
    }
    Ok(())
}

/// `f_a` (6) and `∂f_a/∂v_a^B` (26) at the body airspeed `v_a^B`, in f64, for coordinated flight
/// (β = 0: `c(α, 0)` with α = atan2(v_z, v_x), side force to first order in `v_y`). The same
/// (26) the transform uses internally; both vanish as `v_a → 0` (Remark 4). Used by the MPC for
/// `M_v`, `M_R` of (60c)–(60d).
pub fn aero_force_jacobian(
    aero: &TailsitterAero,
    airspeed_body: &Vector3<f64>,
) -> (Vector3<f64>, Matrix3<f64>) {
    let vb = airspeed_body;
    let speed = vb.norm();
    let l = aero.table.longitudinal(vb.z.atan2(vb.x));
    let half = 0.5 * aero.params.air_density * aero.params.wing_area;
    let c = Vector3::new(l.c_x, 0.0, l.c_z);
    let dca = Vector3::new(l.dc_x, 0.0, l.dc_z);
    let vbe2 = Vector3::new(-vb.z, 0.0, vb.x);
    let mut jac = (c * vb.transpose() * 2.0 + dca * vbe2.transpose()) * half;
    jac[(1, 1)] += half * speed * l.dc_y_dbeta;
    let force = Vector3::new(
        half * speed * speed * l.c_x,
        half * speed * l.dc_y_dbeta * vb.y,
        half * speed * speed * l.c_z,
    );
    (force, jac)
}
