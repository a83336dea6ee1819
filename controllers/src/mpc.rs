//! On-manifold MPC of the tail-sitter, stage two of Lu et al. 2023 (§7): error state (54)–(55),
//! linearized error dynamics (59)–(60) along the flatness preview, the QP (61) with input bounds,
//! and the command (62).
//!
//! # Sign of the input error
//! With δu = u_d − u (55), (56c) linearizes to `δv̇ ≈ M_T δa_T + …` (60b), so the optimal input
//! is `u = u_d − δu*` and the bounds `u_min ≤ u_d,k − δu_k ≤ u_max` read
//! `u_d,k − u_max ≤ δu_k ≤ u_d,k − u_min`. The paper prints (62) as `u_d + δu*` and the set of
//! (61) as `u_min − u_d ≤ δu ≤ u_max − u_d`, i.e. with δu = u − u_d, which contradicts (55) and
//! the sign of F_u in (60a); this module uses the consistent form (tested by the closed loop).
//!
//! # Solving (61)
//! The error system has no affine term (δw = 0), so the unconstrained optimum is the
//! time-varying LQR gain sequence of a backward Riccati recursion (fixed-size matrices, no
//! allocation): `δu_k = −K_k δx_k`. If every predicted `δu_k`, k = 0..N−1, lies inside its box,
//! that is the exact QP solution (the QP is convex and its unconstrained minimiser is feasible).
//! Otherwise the QP is solved by clarabel in the form [`MpcParams::qp_form`] (sparse by
//! default, chosen by measurement, see [`QpForm`]); the solver is kept between steps and its
//! data are updated in place (`update_A`/`update_b`, condensed also `update_P`/`update_q`;
//! clarabel is an interior-point method without warm start, so only setup and allocation are
//! saved). A failed, non-finite or too slow solve falls back to the reference input `u_d,0`
//! clamped to the bounds, with a status saying so; the command is never NaN.
//!
//! # Tuning
//! With the paper's weights (the defaults) and Δt = 0.01 s the horizon is 0.12 s and the
//! translation modes are lightly damped (linearized at hover: ζ ≈ 0.08); raising the velocity
//! weight 5 → 50 gives ζ ≥ 0.87 (see `tests/mpc.rs`, closed loop).
//!
//! Frames as in the rest of the crate: world NED, body FRD with `x_b` the thrust axis,
//! attitude rotating body vectors into the world.

#![allow(clippy::needless_range_loop)]

use std::time::Instant;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus as ClarabelStatus, SupportedConeT,
};
use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, SVector, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, Range};
use vtol_models::tailsitter_aero::TailsitterAero;

use crate::flatness::{Flatness, FlatnessError, Memory, Reference, aero_force_jacobian};
use crate::trajectory::Trajectory;

/// Dimension of the error state δx (52): δp, δv, δθ.
pub const NX: usize = 9;
/// Dimension of the input u = (a_T, ω) (45b).
pub const NU: usize = 4;
/// Longest horizon N supported (fixed-size storage).
pub const MAX_HORIZON: usize = 12;

/// `A_k` (and F_x), 9×9.
pub type StateMatrix = SMatrix<f64, NX, NX>;
/// `B_k` (and F_u), 9×4.
pub type InputMatrix = SMatrix<f64, NX, NU>;
/// Error state δx = (δp, δv, δθ) (54).
pub type ErrorState = SVector<f64, NX>;
/// Input (a_T, ω) or input error δu (55).
pub type Input = Vector4<f64>;
type Gain = SMatrix<f64, NU, NX>;

/// Form of the QP handed to clarabel when a bound is active.
///
/// Measured (`cargo bench --bench mpc`, N = 12, release, 2-core Xeon, 1 m / 20° offsets along
/// transition_18ms, kept solver): sparse 313 µs per step at 7.7 iterations (~40 µs each),
/// condensed 467 µs at 9.1 (~51 µs each; its dense 48×48 block costs more per LDLᵀ than the
/// banded sparse KKT saves in size, and its build is ~10 µs more). Sparse is the default.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum QpForm {
    /// Inputs only: `δx_k = Φ_k δx_0 + Σ Γ_kj δu_j` substituted, dense 4N×4N Hessian.
    Condensed,
    /// Inputs and states, dynamics (61) as equality constraints, block-banded KKT.
    Sparse,
}

/// Which solver runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SolveStrategy {
    /// Riccati first; clarabel only when the unconstrained optimum violates a bound.
    RiccatiFirst,
    /// clarabel at every step (for comparison and tests).
    ClarabelAlways,
}

/// Parameters of the MPC (Lu §7.2, §8.1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MpcParams {
    /// Horizon N, 1..=[`MAX_HORIZON`] (paper: 12).
    pub horizon: usize,
    /// Step Δt of (61), s (paper: 0.01, 100 Hz).
    pub dt: f64,
    /// Diagonal of Q (δp, δv, δθ), ≥ 0.
    pub q_diag: [f64; NX],
    /// Diagonal of R (δa_T, δω), > 0.
    pub r_diag: [f64; NU],
    /// Diagonal of the terminal weight P_N, ≥ 0.
    pub p_diag: [f64; NX],
    /// Lower input bounds (a_T m/s², ω rad/s).
    pub u_min: [f64; NU],
    /// Upper input bounds.
    pub u_max: [f64; NU],
    /// QP form for clarabel.
    pub qp_form: QpForm,
    /// Riccati first or clarabel always.
    pub strategy: SolveStrategy,
    /// clarabel iteration limit.
    pub max_iter: u32,
    /// clarabel wall-clock limit, s (a slower solve falls back to the reference input).
    /// Default ∞, clarabel's own default. A finite limit makes the command, and everything
    /// downstream of it, depend on the machine's speed and load: runs are then not
    /// reproducible (ARCHITECTURE.md §3.6). "Slow" is bounded by `max_iter` unless a real-time
    /// deployment sets this; the `mpc` unit does not expose it.
    pub time_limit_s: f64,
}

impl MpcParams {
    /// Lu §8.1: N = 12 at 100 Hz, Q = diag(1800·3, 5·3, 50·3), R = diag(0.3, 0.4, 0.4, 0.4),
    /// P_N = Q; a_T ∈ [0.5, g/0.43] (full throttle at hover throttle 0.43, thr = k_T a_T),
    /// |ω_i| ≤ 4 rad/s; sparse QP; clarabel limited to 50 iterations, no wall-clock limit.
    pub fn honghu() -> Self {
        use vtol_models::honghu;
        let q = [1800.0, 1800.0, 1800.0, 5.0, 5.0, 5.0, 50.0, 50.0, 50.0];
        MpcParams {
            horizon: 12,
            dt: 0.01,
            q_diag: q,
            r_diag: [0.3, 0.4, 0.4, 0.4],
            p_diag: q,
            u_min: [0.5, -4.0, -4.0, -4.0],
            u_max: [honghu::GRAVITY / honghu::HOVER_THROTTLE, 4.0, 4.0, 4.0],
            qp_form: QpForm::Sparse,
            strategy: SolveStrategy::RiccatiFirst,
            max_iter: 50,
            time_limit_s: f64::INFINITY,
        }
    }
}

impl MpcParams {
    /// Range of the entries of Q and P_N (≥ 0; Lu §8.1: ≤ 1800).
    pub const WEIGHT: Range = 0.0..=1e8;
    /// Range of the entries of R (> 0: the Riccati recursion inverts R + BᵀPB).
    pub const INPUT_WEIGHT: Range = 1e-8..=1e8;
    /// Range of `max_iter`: at least one clarabel iteration, and a bound on the work of a step.
    pub const MAX_ITER: std::ops::RangeInclusive<u32> = 1..=10_000;
}

impl Default for MpcParams {
    fn default() -> Self {
        Self::honghu()
    }
}

/// Vehicle state x = (p, v, R) of the reduced system (45a).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// p, world NED, m.
    pub position: Vector3<f64>,
    /// v, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// R (body → world).
    pub attitude: UnitQuaternion<f64>,
}

/// One reference point (x_d, u_d) of the preview (the flatness FMU's `preview_*` rows).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreviewPoint {
    /// p_d, m.
    pub position: Vector3<f64>,
    /// v_d, m/s.
    pub velocity: Vector3<f64>,
    /// R_d (body → world).
    pub attitude: UnitQuaternion<f64>,
    /// a_T,d, m/s².
    pub thrust_accel: f64,
    /// ω_d, body, rad/s.
    pub angular_velocity: Vector3<f64>,
}

impl PreviewPoint {
    /// u_d = (a_T,d, ω_d).
    pub fn input(&self) -> Input {
        let w = &self.angular_velocity;
        Input::new(self.thrust_accel, w.x, w.y, w.z)
    }

    fn is_finite(&self) -> bool {
        let q = self.attitude.quaternion();
        self.position.iter().all(|x| x.is_finite())
            && self.velocity.iter().all(|x| x.is_finite())
            && q.coords.iter().all(|x| x.is_finite())
            && self.thrust_accel.is_finite()
            && self.angular_velocity.iter().all(|x| x.is_finite())
    }
}

impl From<&Reference> for PreviewPoint {
    fn from(r: &Reference) -> Self {
        PreviewPoint {
            position: r.position,
            velocity: r.velocity,
            attitude: r.attitude,
            thrust_accel: r.thrust_accel,
            angular_velocity: r.angular_velocity,
        }
    }
}

/// The N + 1 references at `t + k·dt`, k = 0..=horizon, into `out` (Algorithm 1 per point, as
/// the flatness FMU does it): `memory` is the memory at `t` and is advanced past `t` only; the
/// later points run on a copy. Returns the reference at `t`.
#[allow(clippy::too_many_arguments)]
pub fn preview_from_trajectory(
    flatness: &Flatness,
    trajectory: &Trajectory,
    t: f64,
    dt: f64,
    horizon: usize,
    wind_bar: &Vector3<f64>,
    memory: &mut Memory,
    out: &mut Vec<PreviewPoint>,
) -> Result<Reference, FlatnessError> {
    out.clear();
    let r0 = flatness.transform(&trajectory.evaluate(t), wind_bar, memory)?;
    out.push((&r0).into());
    let mut m = *memory;
    for k in 1..=horizon {
        let r = flatness.transform(&trajectory.evaluate(t + k as f64 * dt), wind_bar, &mut m)?;
        out.push((&r).into());
    }
    Ok(r0)
}

/// Which solver produced the command. The discriminants are the `qp_path` output of the `mpc`
/// FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum QpPath {
    /// The unconstrained optimum (Riccati) satisfied every bound: the exact QP solution.
    Unconstrained = 0,
    /// clarabel (a bound was active, or [`SolveStrategy::ClarabelAlways`]).
    Clarabel = 1,
    /// No QP was set up (invalid state or preview).
    Skipped = 2,
}

/// Outcome of a step. Every status other than `Solved`/`AlmostSolved` means the command is the
/// fallback `u_d,0` clamped to the bounds (or the previous command if `u_d,0` is unusable).
/// The discriminants are the `solver_status` output of the `mpc` FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum SolverStatus {
    /// Optimal (Riccati, or clarabel `Solved`).
    Solved = 0,
    /// clarabel `AlmostSolved` (reduced tolerances); used.
    AlmostSolved = 1,
    /// clarabel hit the iteration limit.
    MaxIterations = 2,
    /// clarabel hit the time limit.
    TimeLimit = 3,
    /// clarabel failed (numerical error, insufficient progress, setup or update error).
    SolverFailed = 4,
    /// The solution came out non-finite.
    NonFiniteSolution = 5,
    /// The state is not finite.
    NonFiniteState = 6,
    /// The preview is shorter than N or not finite, or the wind is not finite.
    InvalidPreview = 7,
}

impl SolverStatus {
    /// `true` when the command is the QP solution (not a fallback).
    pub fn is_ok(self) -> bool {
        matches!(self, SolverStatus::Solved | SolverStatus::AlmostSolved)
    }

    /// FMU output code: the discriminant (0 solved, 1 almost solved, 2.. fallbacks).
    pub fn code(self) -> i32 {
        self as i32
    }
}

/// Command (62) and how it was obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// a_T command, m/s².
    pub thrust_accel: f64,
    /// ω command, body, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// Status.
    pub status: SolverStatus,
    /// Path taken.
    pub path: QpPath,
    /// Wall time of the whole step (linearize, build, solve, command), s: a measurement of the
    /// machine, the one field that varies from run to run; nothing else depends on it.
    pub solve_time_s: f64,
    /// clarabel iterations (0 on the unconstrained path).
    pub iterations: u32,
}

impl Command {
    /// (a_T, ω).
    pub fn input(&self) -> Input {
        let w = &self.angular_velocity;
        Input::new(self.thrust_accel, w.x, w.y, w.z)
    }
}

/// Invalid parameters.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MpcError {
    /// A parameter out of range.
    #[error("MPC parameter {name} = {value}: {reason}")]
    Parameter {
        name: &'static str,
        value: String,
        reason: String,
    },
}

/// The condensed QP `min ½ UᵀHU + qᵀU, lower ≤ U ≤ upper` of the last step, U = (δu_0, …,
/// δu_{N−1}) (cost (61) halved, constant dropped). For tests and inspection (allocates).
#[derive(Clone, Debug, PartialEq)]
pub struct CondensedQp {
    /// H = ΓᵀQ̄Γ + R̄, 4N×4N.
    pub h: DMatrix<f64>,
    /// q = ΓᵀQ̄Φ δx_0.
    pub q: DVector<f64>,
    /// Lower bounds u_d − u_max.
    pub lower: DVector<f64>,
    /// Upper bounds u_d − u_min.
    pub upper: DVector<f64>,
}

/// δx = x_d ⊟ x (54): `(p_d − p, v_d − v, Log(Rᵀ R_d))`.
pub fn error_state(state: &State, reference: &PreviewPoint) -> ErrorState {
    let dp = reference.position - state.position;
    let dv = reference.velocity - state.velocity;
    let dth = so3_log(&(state.attitude.inverse() * reference.attitude));
    let mut x = ErrorState::zeros();
    x.fixed_rows_mut::<3>(0).copy_from(&dp);
    x.fixed_rows_mut::<3>(3).copy_from(&dv);
    x.fixed_rows_mut::<3>(6).copy_from(&dth);
    x
}

/// Log of SO(3) from a unit quaternion, angle in [0, π], accurate near 0.
pub fn so3_log(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = q.quaternion();
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let n = v.norm();
    if n < 1e-10 {
        // 2 atan2(n, w)/n = 2/w (1 − n²/(3w²) + …).
        v * (2.0 / w)
    } else {
        v * (2.0 * n.atan2(w) / n)
    }
}

/// `F_x`, `F_u` of (60) at one reference point: `M_T = R_d e1`,
/// `M_v = R_d ∂f_a/∂v_a^B R_dᵀ / m`, `M_R = R_d(−a_T,d[e1] − [f_a,d/m] + ∂f_a/∂v_a^B [v_a,d^B/m])`,
/// with `v_a,d^B = R_dᵀ(v_d − w̄)` (57a) and f_a, ∂f_a/∂v_a^B from (6), (26) (→ 0 at V → 0,
/// Remark 4).
pub fn error_jacobians(
    aero: &TailsitterAero,
    mass: f64,
    point: &PreviewPoint,
    wind_bar: &Vector3<f64>,
) -> (StateMatrix, InputMatrix) {
    let rd = point.attitude.to_rotation_matrix().into_inner();
    let (m_t, m_v, m_r) = velocity_blocks(aero, mass, point, &rd, wind_bar);
    let mut fx = StateMatrix::zeros();
    fx.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&Matrix3::identity());
    fx.fixed_view_mut::<3, 3>(3, 3).copy_from(&m_v);
    fx.fixed_view_mut::<3, 3>(3, 6).copy_from(&m_r);
    fx.fixed_view_mut::<3, 3>(6, 6)
        .copy_from(&(-point.angular_velocity.cross_matrix()));
    let mut fu = InputMatrix::zeros();
    fu.fixed_view_mut::<3, 1>(3, 0).copy_from(&m_t);
    fu.fixed_view_mut::<3, 3>(6, 1)
        .copy_from(&Matrix3::identity());
    (fx, fu)
}

/// M_T, M_v, M_R of (60b)–(60d).
#[inline]
fn velocity_blocks(
    aero: &TailsitterAero,
    mass: f64,
    point: &PreviewPoint,
    rd: &Matrix3<f64>,
    wind_bar: &Vector3<f64>,
) -> (Vector3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let vb = rd.transpose() * (point.velocity - wind_bar);
    let (f_ad, dfa) = aero_force_jacobian(aero, &vb);
    let inv_m = 1.0 / mass;
    let m_t = rd.column(0).into_owned();
    let m_v = rd * dfa * rd.transpose() * inv_m;
    let e1x = Vector3::x().cross_matrix();
    let inner = e1x * (-point.thrust_accel) - (f_ad * inv_m).cross_matrix()
        + dfa * (vb * inv_m).cross_matrix();
    (m_t, m_v, rd * inner)
}

/// `A = I + Δt F_x`, `B = Δt F_u` (61) at one point, written into `a`, `b` (their structural
/// zeros, fixed by (60a), stay zero).
#[inline]
fn discrete_system(
    aero: &TailsitterAero,
    mass: f64,
    dt: f64,
    point: &PreviewPoint,
    wind_bar: &Vector3<f64>,
    a: &mut StateMatrix,
    b: &mut InputMatrix,
) {
    let (fx, fu) = error_jacobians(aero, mass, point, wind_bar);
    *a = StateMatrix::identity() + fx * dt;
    *b = fu * dt;
}

/// Rows (within a 9-block) of the structural non-zeros of column `i` of A_k (60a), (61).
const A_PATTERN: [&[usize]; NX] = [
    &[0],
    &[1],
    &[2],
    &[0, 3, 4, 5],
    &[1, 3, 4, 5],
    &[2, 3, 4, 5],
    &[3, 4, 5, 6, 7, 8],
    &[3, 4, 5, 6, 7, 8],
    &[3, 4, 5, 6, 7, 8],
];
/// Rows of the structural non-zeros of column `j` of B_k.
const B_PATTERN: [&[usize]; NU] = [&[3, 4, 5], &[6], &[7], &[8]];

/// The MPC: parameters, aerodynamic model, and the workspace of the last step.
///
/// Serialized as its parameters, model and last command (the fallback when `u_d,0` is
/// unusable); the workspace is rebuilt at every step, so a restored MPC continues the run.
#[derive(Serialize, Deserialize)]
#[serde(try_from = "MpcSnapshot", into = "MpcSnapshot")]
pub struct Mpc {
    params: MpcParams,
    aero: TailsitterAero,
    mass: f64,
    q: ErrorState,
    r: Input,
    p: ErrorState,
    u_min: Input,
    u_max: Input,
    a: [StateMatrix; MAX_HORIZON],
    b: [InputMatrix; MAX_HORIZON],
    terminal: StateMatrix,
    gains: [Gain; MAX_HORIZON],
    lower: [Input; MAX_HORIZON],
    upper: [Input; MAX_HORIZON],
    du: [Input; MAX_HORIZON],
    dx: [ErrorState; MAX_HORIZON + 1],
    last_command: Input,
    qp: Option<ClarabelQp>,
}

/// A clone (an FMU state snapshot, cheap) sets its clarabel solver up afresh on its first
/// constrained step; without equilibration that answers exactly as the kept one, so the clone
/// continues the run bit for bit.
impl Clone for Mpc {
    fn clone(&self) -> Self {
        Mpc {
            params: self.params,
            aero: self.aero.clone(),
            mass: self.mass,
            q: self.q,
            r: self.r,
            p: self.p,
            u_min: self.u_min,
            u_max: self.u_max,
            a: self.a,
            b: self.b,
            terminal: self.terminal,
            gains: self.gains,
            lower: self.lower,
            upper: self.upper,
            du: self.du,
            dx: self.dx,
            last_command: self.last_command,
            qp: None,
        }
    }
}

impl std::fmt::Debug for Mpc {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mpc")
            .field("params", &self.params)
            .field("mass", &self.mass)
            .field("clarabel_set_up", &self.qp.is_some())
            .finish_non_exhaustive()
    }
}

fn parameter(name: &'static str, value: impl std::fmt::Debug, reason: &str) -> MpcError {
    MpcError::Parameter {
        name,
        value: format!("{value:?}"),
        reason: reason.to_string(),
    }
}

/// Every entry of `values` in `range`, or the error naming `name`.
fn all_within(
    name: &'static str,
    values: &[f64],
    range: &Range,
    unit: &str,
) -> Result<(), MpcError> {
    for v in values {
        limits::check(*v, range, unit).map_err(|r| parameter(name, values, &r))?;
    }
    Ok(())
}

/// What an [`Mpc`] serializes to.
#[derive(Serialize, Deserialize)]
struct MpcSnapshot {
    params: MpcParams,
    aero: TailsitterAero,
    mass: f64,
    last_command: [f64; NU],
}

impl From<Mpc> for MpcSnapshot {
    fn from(m: Mpc) -> Self {
        MpcSnapshot {
            params: m.params,
            aero: m.aero,
            mass: m.mass,
            last_command: m.last_command.into(),
        }
    }
}

impl TryFrom<MpcSnapshot> for Mpc {
    type Error = MpcError;
    fn try_from(s: MpcSnapshot) -> Result<Self, MpcError> {
        let mut mpc = Mpc::new(s.params, s.aero, s.mass)?;
        mpc.last_command = Input::from(s.last_command);
        Ok(mpc)
    }
}

impl Mpc {
    /// Validates the parameters; `aero` and `mass` are the model of (57), (60).
    pub fn new(params: MpcParams, aero: TailsitterAero, mass: f64) -> Result<Self, MpcError> {
        let p = &params;
        if !(1..=MAX_HORIZON).contains(&p.horizon) {
            return Err(parameter("horizon", p.horizon, "must be in 1..=12"));
        }
        limits::check(p.dt, &limits::SAMPLE_PERIOD, "s").map_err(|r| parameter("dt", p.dt, &r))?;
        all_within("q_diag", &p.q_diag, &MpcParams::WEIGHT, "")?;
        all_within("p_diag", &p.p_diag, &MpcParams::WEIGHT, "")?;
        all_within("r_diag", &p.r_diag, &MpcParams::INPUT_WEIGHT, "")?;
        all_within(
            "u_min/u_max",
            &[p.u_min[0], p.u_max[0]],
            &limits::ACCELERATION,
            "m/s²",
        )?;
        all_within(
            "u_min/u_max",
            &p.u_min[1..],
            &limits::ANGULAR_VELOCITY,
            "rad/s",
        )?;
        all_within(
            "u_min/u_max",
            &p.u_max[1..],
            &limits::ANGULAR_VELOCITY,
            "rad/s",
        )?;
        if !(0..NU).all(|i| p.u_min[i] < p.u_max[i]) {
            return Err(parameter(
                "u_min/u_max",
                (p.u_min, p.u_max),
                "must have u_min < u_max",
            ));
        }
        if !MpcParams::MAX_ITER.contains(&p.max_iter) {
            return Err(parameter("max_iter", p.max_iter, "must be in 1..=10000"));
        }
        if p.time_limit_s.is_nan() || p.time_limit_s <= 0.0 {
            return Err(parameter("time_limit_s", p.time_limit_s, "must be > 0 s"));
        }
        limits::check(mass, &limits::MASS, "kg").map_err(|r| parameter("mass", mass, &r))?;
        aero.params
            .validate()
            .map_err(|_| parameter("aero", aero.params, "invalid aerodynamic parameters"))?;
        let hover = vtol_models::honghu::GRAVITY.clamp(p.u_min[0], p.u_max[0]);
        let zero_rate = |i: usize| 0.0f64.clamp(p.u_min[i], p.u_max[i]);
        let mut mpc = Mpc {
            q: ErrorState::from(p.q_diag),
            r: Input::from(p.r_diag),
            p: ErrorState::from(p.p_diag),
            u_min: Input::from(p.u_min),
            u_max: Input::from(p.u_max),
            params,
            aero,
            mass,
            a: [StateMatrix::zeros(); MAX_HORIZON],
            b: [InputMatrix::zeros(); MAX_HORIZON],
            terminal: StateMatrix::from_diagonal(&ErrorState::from(p.p_diag)),
            gains: [Gain::zeros(); MAX_HORIZON],
            lower: [Input::zeros(); MAX_HORIZON],
            upper: [Input::zeros(); MAX_HORIZON],
            du: [Input::zeros(); MAX_HORIZON],
            dx: [ErrorState::zeros(); MAX_HORIZON + 1],
            last_command: Input::new(hover, zero_rate(1), zero_rate(2), zero_rate(3)),
            qp: None,
        };
        // Set clarabel up now (pattern only matters: every value is overwritten before each
        // solve, and without equilibration nothing is kept from the set-up data), so the
        // first constrained step does not pay the ~2.5 ms setup.
        let mut qp = ClarabelQp::new(&mpc.params);
        qp.prepare(&mpc, &ErrorState::zeros())
            .map_err(|_| parameter("horizon", p.horizon, "clarabel rejected the QP set-up"))?;
        mpc.qp = Some(qp);
        Ok(mpc)
    }

    /// Hong Hu: [`MpcParams::honghu`], `TailsitterAero::honghu()`, `honghu::MASS`.
    pub fn honghu() -> Self {
        Mpc::new(
            MpcParams::honghu(),
            TailsitterAero::honghu(),
            vtol_models::honghu::MASS,
        )
        .expect("Hong Hu MPC parameters are valid")
    }

    /// The parameters.
    pub fn params(&self) -> &MpcParams {
        &self.params
    }

    /// `A_k`, `B_k` (61) of the last step, k = 0..N−1.
    pub fn system(&self) -> (&[StateMatrix], &[InputMatrix]) {
        let n = self.params.horizon;
        (&self.a[..n], &self.b[..n])
    }

    /// P_N = diag(p_diag).
    pub fn terminal_weight(&self) -> &StateMatrix {
        &self.terminal
    }

    /// Bounds on δu_k of the last step: `u_d,k − u_max`, `u_d,k − u_min`.
    pub fn input_error_bounds(&self) -> (&[Input], &[Input]) {
        let n = self.params.horizon;
        (&self.lower[..n], &self.upper[..n])
    }

    /// Optimal δu_k, k = 0..N−1, of the last step that solved.
    pub fn predicted_input_errors(&self) -> &[Input] {
        &self.du[..self.params.horizon]
    }

    /// Predicted δx_k, k = 0..N (δx_0 the measured error), of the last step that solved.
    pub fn predicted_errors(&self) -> &[ErrorState] {
        &self.dx[..=self.params.horizon]
    }

    /// The condensed QP of the last step (allocates; for tests and inspection).
    pub fn condensed_qp(&self) -> CondensedQp {
        let n = self.params.horizon;
        let nv = NU * n;
        let mut h = vec![0.0; nv * nv];
        let mut q = vec![0.0; nv];
        let mut ws = CondenseWorkspace::default();
        condense(self, &self.dx[0], &mut h, &mut q, &mut ws);
        let lower =
            DVector::from_iterator(nv, self.lower[..n].iter().flat_map(|v| v.iter().copied()));
        let upper =
            DVector::from_iterator(nv, self.upper[..n].iter().flat_map(|v| v.iter().copied()));
        CondensedQp {
            h: DMatrix::from_column_slice(nv, nv, &h),
            q: DVector::from_vec(q),
            lower,
            upper,
        }
    }

    /// One MPC step: linearize (59)–(60) along `preview` (at least N points, k = 0..N−1 used
    /// by the Euler discretization (61); the flatness preview has N + 1), solve (61), command
    /// (62) `u = u_d,0 − δu_0*`. `wind_bar` is the surrogate wind w̄ of the preview.
    pub fn step(
        &mut self,
        state: &State,
        preview: &[PreviewPoint],
        wind_bar: &Vector3<f64>,
    ) -> Command {
        let start = Instant::now();
        let n = self.params.horizon;
        let u_d0 = preview.first().map(PreviewPoint::input);
        if preview.len() < n
            || !preview[..n].iter().all(PreviewPoint::is_finite)
            || !wind_bar.iter().all(|x| x.is_finite())
        {
            return self.fallback(
                u_d0,
                SolverStatus::InvalidPreview,
                QpPath::Skipped,
                0,
                start,
            );
        }
        let q = state.attitude.quaternion();
        if !(state.position.iter().all(|x| x.is_finite())
            && state.velocity.iter().all(|x| x.is_finite())
            && q.coords.iter().all(|x| x.is_finite()))
        {
            return self.fallback(
                u_d0,
                SolverStatus::NonFiniteState,
                QpPath::Skipped,
                0,
                start,
            );
        }
        let u_d0 = preview[0].input();
        let dt = self.params.dt;
        for k in 0..n {
            discrete_system(
                &self.aero,
                self.mass,
                dt,
                &preview[k],
                wind_bar,
                &mut self.a[k],
                &mut self.b[k],
            );
            let ud = preview[k].input();
            self.lower[k] = ud - self.u_max;
            self.upper[k] = ud - self.u_min;
        }
        let dx0 = error_state(state, &preview[0]);
        self.dx[0] = dx0;
        if self.params.strategy == SolveStrategy::RiccatiFirst {
            match self.riccati(&dx0) {
                Some(true) => {
                    return self.finish(
                        u_d0,
                        SolverStatus::Solved,
                        QpPath::Unconstrained,
                        0,
                        start,
                    );
                }
                Some(false) => {}
                None => {
                    return self.fallback(
                        Some(u_d0),
                        SolverStatus::NonFiniteSolution,
                        QpPath::Unconstrained,
                        0,
                        start,
                    );
                }
            }
        }
        let (status, iterations) = self.solve_clarabel(&dx0);
        if status.is_ok() {
            self.finish(u_d0, status, QpPath::Clarabel, iterations, start)
        } else {
            self.fallback(Some(u_d0), status, QpPath::Clarabel, iterations, start)
        }
    }

    /// Backward Riccati recursion and forward rollout of the unconstrained optimum. `Some(true)`
    /// if every δu_k is inside its box, `Some(false)` if not, `None` if non-finite.
    fn riccati(&mut self, dx0: &ErrorState) -> Option<bool> {
        let n = self.params.horizon;
        let rm = SMatrix::<f64, NU, NU>::from_diagonal(&self.r);
        let mut p = self.terminal;
        for k in (0..n).rev() {
            let a = &self.a[k];
            let b = &self.b[k];
            let pb = p * b;
            let s = rm + b.transpose() * pb;
            let l = pb.transpose() * a;
            let chol = s.cholesky()?;
            let gain = chol.solve(&l);
            if k > 0 {
                let pa = p * a;
                let mut next = a.transpose() * (pa - pb * gain);
                for i in 0..NX {
                    next[(i, i)] += self.q[i];
                }
                p = (next + next.transpose()) * 0.5;
            }
            self.gains[k] = gain;
        }
        let mut x = *dx0;
        let mut feasible = true;
        for k in 0..n {
            let u = -(self.gains[k] * x);
            for i in 0..NU {
                if !(u[i] >= self.lower[k][i] && u[i] <= self.upper[k][i]) {
                    feasible = false;
                }
            }
            self.du[k] = u;
            self.dx[k] = x;
            x = self.a[k] * x + self.b[k] * u;
        }
        self.dx[n] = x;
        if !(x.iter().all(|v| v.is_finite()) && self.du[0].iter().all(|v| v.is_finite())) {
            return None;
        }
        Some(feasible)
    }

    /// Solve (61) with clarabel in the configured form; fills `du`, `dx` on success.
    fn solve_clarabel(&mut self, dx0: &ErrorState) -> (SolverStatus, u32) {
        let mut qp = match self.qp.take() {
            Some(qp) => qp,
            None => ClarabelQp::new(&self.params),
        };
        let result = qp.solve(self, dx0);
        self.qp = Some(qp);
        let (status, iterations) = match result {
            Ok(x) => x,
            Err(()) => return (SolverStatus::SolverFailed, 0),
        };
        if status.is_ok() {
            let n = self.params.horizon;
            let qp = self.qp.as_ref().expect("just stored");
            let mut x = *dx0;
            for k in 0..n {
                let u = qp.input_error(k);
                self.du[k] = u;
                self.dx[k] = x;
                x = self.a[k] * x + self.b[k] * u;
            }
            self.dx[n] = x;
            if !self.du[..n].iter().all(|u| u.iter().all(|v| v.is_finite())) {
                return (SolverStatus::NonFiniteSolution, iterations);
            }
        }
        (status, iterations)
    }

    fn clamp(&self, u: &Input) -> Input {
        Input::from_fn(|i, _| u[i].clamp(self.u_min[i], self.u_max[i]))
    }

    fn finish(
        &mut self,
        u_d0: Input,
        status: SolverStatus,
        path: QpPath,
        iterations: u32,
        start: Instant,
    ) -> Command {
        let u = u_d0 - self.du[0];
        if !u.iter().all(|x| x.is_finite()) {
            return self.fallback(
                Some(u_d0),
                SolverStatus::NonFiniteSolution,
                path,
                iterations,
                start,
            );
        }
        self.command(self.clamp(&u), status, path, iterations, start)
    }

    fn fallback(
        &mut self,
        u_d0: Option<Input>,
        status: SolverStatus,
        path: QpPath,
        iterations: u32,
        start: Instant,
    ) -> Command {
        let u = match u_d0 {
            Some(u) if u.iter().all(|x| x.is_finite()) => self.clamp(&u),
            _ => self.last_command,
        };
        self.command(u, status, path, iterations, start)
    }

    fn command(
        &mut self,
        u: Input,
        status: SolverStatus,
        path: QpPath,
        iterations: u32,
        start: Instant,
    ) -> Command {
        self.last_command = u;
        Command {
            thrust_accel: u[0],
            angular_velocity: Vector3::new(u[1], u[2], u[3]),
            status,
            path,
            solve_time_s: start.elapsed().as_secs_f64(),
            iterations,
        }
    }
}

/// Scratch of the condensing: Γ_{k,j} for one column j.
struct CondenseWorkspace {
    gamma: [InputMatrix; MAX_HORIZON + 1],
    free: [ErrorState; MAX_HORIZON + 1],
}

impl Default for CondenseWorkspace {
    fn default() -> Self {
        CondenseWorkspace {
            gamma: [InputMatrix::zeros(); MAX_HORIZON + 1],
            free: [ErrorState::zeros(); MAX_HORIZON + 1],
        }
    }
}

/// H = ΓᵀQ̄Γ + R̄ (dense, column-major 4N×4N) and q = ΓᵀQ̄Φδx_0 of the condensed (61), by the
/// adjoint recursion `G_{i−1} = A_iᵀ G_i + Q Γ_{i,j}`, `H_ij = B_iᵀ G_i` (no Γ stored whole).
fn condense(mpc: &Mpc, dx0: &ErrorState, h: &mut [f64], q: &mut [f64], ws: &mut CondenseWorkspace) {
    let n = mpc.params.horizon;
    let nv = NU * n;
    let (a, b) = (&mpc.a, &mpc.b);
    let qd = &mpc.q;
    let pn = &mpc.terminal;
    let scale = |d: &ErrorState, m: &InputMatrix| -> InputMatrix {
        InputMatrix::from_fn(|r, c| d[r] * m[(r, c)])
    };
    for j in 0..n {
        ws.gamma[j + 1] = b[j];
        for k in j + 1..n {
            ws.gamma[k + 1] = a[k] * ws.gamma[k];
        }
        let mut g = pn * ws.gamma[n];
        for i in (j..n).rev() {
            let mut hij = b[i].transpose() * g;
            if i == j {
                for d in 0..NU {
                    hij[(d, d)] += mpc.r[d];
                }
            }
            for c in 0..NU {
                for r in 0..NU {
                    let v = hij[(r, c)];
                    h[(NU * j + c) * nv + NU * i + r] = v;
                    h[(NU * i + r) * nv + NU * j + c] = v;
                }
            }
            if i > j {
                g = a[i].transpose() * g + scale(qd, &ws.gamma[i]);
            }
        }
    }
    ws.free[0] = *dx0;
    for k in 0..n {
        ws.free[k + 1] = a[k] * ws.free[k];
    }
    let mut lambda = pn * ws.free[n];
    for i in (0..n).rev() {
        let qi = b[i].transpose() * lambda;
        q[NU * i..NU * i + NU].copy_from_slice(qi.as_slice());
        if i > 0 {
            lambda = qd.component_mul(&ws.free[i]) + a[i].transpose() * lambda;
        }
    }
}

/// Variable scale for a weight w ≥ 0: √w, or 1 for w = 0.
fn scale_of(w: f64) -> f64 {
    if w > 0.0 { w.sqrt() } else { 1.0 }
}

/// clarabel and its data buffers, kept between steps (data updated in place).
struct ClarabelQp {
    form: QpForm,
    n: usize,
    settings: DefaultSettings<f64>,
    solver: Option<DefaultSolver<f64>>,
    p_val: Vec<f64>,
    q: Vec<f64>,
    a_val: Vec<f64>,
    b: Vec<f64>,
    dense_h: Vec<f64>,
    ws: CondenseWorkspace,
    /// Sparse form: fixed variable scales √r (δu), √q (δx_k, k < N), √p (δx_N); 1 for a zero
    /// weight.
    su: Input,
    sx: ErrorState,
    sp: ErrorState,
}

impl ClarabelQp {
    fn new(params: &MpcParams) -> Self {
        let settings = DefaultSettings {
            verbose: false,
            presolve_enable: false,
            input_sparse_dropzeros: false,
            max_iter: params.max_iter,
            time_limit: params.time_limit_s,
            direct_solve_method: "qdldl".to_string(),
            // Iterative refinement costs ~30–40 % per iteration here; the termination tests
            // (on true residuals) hold the accuracy without it.
            iterative_refinement_enable: false,
            // Equilibration is computed once at setup and kept by the in-place updates, so it
            // would make results depend on the first problem the solver saw; without it a kept
            // solver answers exactly as a fresh one (same iteration counts here).
            equilibrate_enable: false,
            // Q (1800 on δp) amplifies residuals into the reduced gradient: at the default 1e-8
            // the sparse form's δu is only ~1e-4 accurate; 1e-10 gives KKT residuals ≤ 1e-7
            // in both forms for about one more iteration.
            tol_gap_abs: 1e-10,
            tol_gap_rel: 1e-10,
            tol_feas: 1e-10,
            ..DefaultSettings::default()
        };
        let n = params.horizon;
        let nv = NU * n;
        ClarabelQp {
            form: params.qp_form,
            n,
            settings,
            solver: None,
            p_val: Vec::with_capacity(nv * (nv + 1) / 2),
            q: vec![0.0; nv],
            a_val: Vec::new(),
            b: Vec::new(),
            dense_h: vec![0.0; nv * nv],
            ws: CondenseWorkspace::default(),
            su: Input::from(params.r_diag).map(scale_of),
            sx: ErrorState::from(params.q_diag).map(scale_of),
            sp: ErrorState::from(params.p_diag).map(scale_of),
        }
    }

    /// δu_k of the last solution.
    fn input_error(&self, k: usize) -> Input {
        let x = &self.solver.as_ref().expect("solved").solution.x;
        let off = match self.form {
            QpForm::Condensed => NU * k,
            QpForm::Sparse => (NU + NX) * k,
        };
        let u = Input::from_column_slice(&x[off..off + NU]);
        match self.form {
            QpForm::Condensed => u,
            QpForm::Sparse => u.component_div(&self.su),
        }
    }

    /// Write the data of `mpc`'s last linearization (set the solver up on first use).
    fn prepare(&mut self, mpc: &Mpc, dx0: &ErrorState) -> Result<(), ()> {
        match self.form {
            QpForm::Condensed => self.update_condensed(mpc, dx0),
            QpForm::Sparse => self.update_sparse(mpc, dx0),
        }
    }

    fn solve(&mut self, mpc: &Mpc, dx0: &ErrorState) -> Result<(SolverStatus, u32), ()> {
        self.prepare(mpc, dx0)?;
        let solver = self.solver.as_mut().ok_or(())?;
        solver.solve();
        let status = match solver.solution.status {
            ClarabelStatus::Solved => SolverStatus::Solved,
            ClarabelStatus::AlmostSolved => SolverStatus::AlmostSolved,
            ClarabelStatus::MaxIterations => SolverStatus::MaxIterations,
            ClarabelStatus::MaxTime => SolverStatus::TimeLimit,
            _ => SolverStatus::SolverFailed,
        };
        Ok((status, solver.solution.iterations))
    }

    fn bounds_into_b(&mut self, mpc: &Mpc, offset: usize) {
        let n = self.n;
        let rows = NU * n;
        for k in 0..n {
            for i in 0..NU {
                self.b[offset + NU * k + i] = mpc.upper[k][i];
                self.b[offset + rows + NU * k + i] = -mpc.lower[k][i];
            }
        }
    }

    /// Condensed: P = H (upper triangle, dense), q, A = [I; −I], b = [upper; −lower].
    fn update_condensed(&mut self, mpc: &Mpc, dx0: &ErrorState) -> Result<(), ()> {
        let n = self.n;
        let nv = NU * n;
        condense(mpc, dx0, &mut self.dense_h, &mut self.q, &mut self.ws);
        self.p_val.clear();
        for c in 0..nv {
            for r in 0..=c {
                self.p_val.push(self.dense_h[c * nv + r]);
            }
        }
        self.b.resize(2 * nv, 0.0);
        self.bounds_into_b(mpc, 0);
        if let Some(solver) = self.solver.as_mut() {
            solver.update_P(&self.p_val).map_err(|_| ())?;
            solver.update_q(&self.q).map_err(|_| ())?;
            solver.update_b(&self.b).map_err(|_| ())?;
            return Ok(());
        }
        let mut colptr = Vec::with_capacity(nv + 1);
        let mut rowval = Vec::with_capacity(self.p_val.len());
        colptr.push(0);
        for c in 0..nv {
            rowval.extend(0..=c);
            colptr.push(rowval.len());
        }
        let p = CscMatrix::new(nv, nv, colptr, rowval, self.p_val.clone());
        let mut a_col = Vec::with_capacity(nv + 1);
        let mut a_row = Vec::with_capacity(2 * nv);
        let mut a_v = Vec::with_capacity(2 * nv);
        a_col.push(0);
        for c in 0..nv {
            a_row.extend([c, nv + c]);
            a_v.extend([1.0, -1.0]);
            a_col.push(a_row.len());
        }
        let a = CscMatrix::new(2 * nv, nv, a_col, a_row, a_v);
        let cones = [SupportedConeT::NonnegativeConeT(2 * nv)];
        let solver = DefaultSolver::new(&p, &self.q, &a, &self.b, &cones, self.settings.clone())
            .map_err(|_| ())?;
        self.solver = Some(solver);
        Ok(())
    }

    /// Sparse: z = (ũ_0, x̃_1, ũ_1, …, x̃_N) with ũ = √R δu, x̃_k = √Q δx_k (√P_N for k = N),
    /// a fixed, data-independent scaling that makes P = I and measures the dynamics residual
    /// in the cost metric; rows `x̃_{k+1} − S_{k+1} A_k S_k⁻¹ x̃_k − S_{k+1} B_k S_u⁻¹ ũ_k = 0`
    /// (k = 0: `= S_1 A_0 δx_0`) and the scaled boxes.
    fn update_sparse(&mut self, mpc: &Mpc, dx0: &ErrorState) -> Result<(), ()> {
        let n = self.n;
        let nz = (NU + NX) * n;
        let neq = NX * n;
        let nb = 2 * NU * n;
        let (su, sx, sp) = (self.su, self.sx, self.sp);
        // Scale of the rows of block k (those of x̃_{k+1}).
        let s_next = |k: usize| if k + 1 < n { &sx } else { &sp };
        self.a_val.clear();
        let mut rows: Vec<usize> = Vec::new();
        let mut colptr: Vec<usize> = Vec::new();
        let building = self.solver.is_none();
        if building {
            colptr.push(0);
        }
        let a_val = &mut self.a_val;
        let mut push = |r: usize, v: f64| {
            a_val.push(v);
            if building {
                rows.push(r);
            }
            if building { rows.len() } else { 0 }
        };
        for k in 0..n {
            let sk1 = s_next(k);
            for j in 0..NU {
                for &r in B_PATTERN[j] {
                    push(NX * k + r, -sk1[r] * mpc.b[k][(r, j)] / su[j]);
                }
                push(neq + NU * k + j, 1.0);
                let len = push(neq + NU * n + NU * k + j, -1.0);
                if building {
                    colptr.push(len);
                }
            }
            for i in 0..NX {
                let mut len = push(NX * k + i, 1.0);
                if k + 1 < n {
                    let sk2 = s_next(k + 1);
                    for &r in A_PATTERN[i] {
                        len = push(NX * (k + 1) + r, -sk2[r] * mpc.a[k + 1][(r, i)] / sx[i]);
                    }
                }
                if building {
                    colptr.push(len);
                }
            }
        }
        self.b.clear();
        self.b.resize(neq + nb, 0.0);
        let b0 = (mpc.a[0] * dx0).component_mul(s_next(0));
        self.b[..NX].copy_from_slice(b0.as_slice());
        let rows_b = NU * n;
        for k in 0..n {
            for i in 0..NU {
                self.b[neq + NU * k + i] = mpc.upper[k][i] * su[i];
                self.b[neq + rows_b + NU * k + i] = -mpc.lower[k][i] * su[i];
            }
        }
        if let Some(solver) = self.solver.as_mut() {
            solver.update_A(&self.a_val).map_err(|_| ())?;
            solver.update_b(&self.b).map_err(|_| ())?;
            return Ok(());
        }
        // P̃ = diag(R/s_u², Q/s_x², …, P_N/s_p²) (ones, zeros for zero weights): constant.
        let mut p_diag = Vec::with_capacity(nz);
        for k in 0..n {
            p_diag.extend(mpc.r.component_div(&su.component_mul(&su)).iter());
            let (w, sc) = if k + 1 < n {
                (&mpc.q, &sx)
            } else {
                (&mpc.p, &sp)
            };
            p_diag.extend(w.component_div(&sc.component_mul(sc)).iter());
        }
        let p = CscMatrix::new(nz, nz, (0..=nz).collect(), (0..nz).collect(), p_diag);
        let a = CscMatrix::new(neq + nb, nz, colptr, rows, self.a_val.clone());
        let cones = [
            SupportedConeT::ZeroConeT(neq),
            SupportedConeT::NonnegativeConeT(nb),
        ];
        self.q.clear();
        self.q.resize(nz, 0.0);
        let solver = DefaultSolver::new(&p, &self.q, &a, &self.b, &cones, self.settings.clone())
            .map_err(|_| ())?;
        self.solver = Some(solver);
        Ok(())
    }
}
