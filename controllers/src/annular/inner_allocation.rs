//! Inner control allocation (Gill & D'Andrea §3.6, eq. (49)–(68), Algorithm 1, Fig. 13–14):
//! from the commanded body torque `τ^cmd` and collective thrust `T^cmd` to the rotor speeds
//! `Ω^cmd`, accounting for the propellers' oblique-flow thrust and torque (28), (33).
//!
//! # The equations
//! With `F_PH ≈ 0`, `M_PR ≈ 0`, `M_PP ≈ 0` (50)–(51), no wind, and every rotor seeing the
//! body's air velocity `v_A = −R_cmdᵀ v_ref` (10), the propeller wrench is
//! `C (Ω∘Ω) + D Ω + o` with `C`, `D` of (53)–(54) (built from the rotor layout of
//! `vtol_models::annular`, which is (53)'s) and the speed-independent `o`
//! (`o = (0, 0, 0, 4(k_{T,λc²} + k_{T,μ²}))` for the symmetric layout; the torque constants
//! `k_{τ,λc²}`, `k_{τ,μ²}` cancel between the two spin directions). (49) is then
//!
//! ```text
//! C Ω² + D Ω = [τ^cmd − M̄_W; T^cmd] − o = C Ω_H² − [M̄_W; 0] − o,      Ω_H² = C⁻¹ [τ^cmd; T^cmd]   (52), (61)
//! f(Ω) = √(Ω_H² − C⁻¹ D Ω − C⁻¹ ([M̄_W; 0] + o))                                              (63)
//! ```
//!
//! *Sign.* (52) and (63) print `− [−M̄_W; −4(k_{T,λc²} + k_{T,μ²})]`, i.e. `+M̄_W` and
//! `+4(…)`; from (49) both enter with a minus sign. In fast axial flow `k_{T,λc²} < 0`, so the
//! correct sign makes the rotors spin *faster* than the hover solution, which is what §3.6 and
//! Fig. 13 report; the printed sign would make them slower. (`vtol_models` reads it the same
//! way, see `AllocationModel`.) `k_{T,0}` etc. use the disk area `πR²` for the printed `(πR)²`,
//! as the propeller model does.
//!
//! *Algorithm 1* iterates `Ω ← f(Ω)` from an initial guess — the previous solution in
//! closed loop, the hover solution `Ω_H` in Fig. 13. Near the fixed point the map contracts
//! with rate at most (64)–(68):
//!
//! ```text
//! ‖∂f/∂Ω‖ ≤ ‖C⁻¹D‖ / (2 min_i Ω_i) = ½ max{|c_{PT,λc}/c_{PT,0}|, |c_{PQ,λc}/c_{PQ,0}|} max_i |λ_{c,i}|   (68)
//! ```
//!
//! ([`InnerAllocationModel::contraction_bound`]). A radicand that would be negative (a rotor
//! asked for negative thrust) is clamped to zero and reported as `saturated`. The iteration
//! stops when the relative residual of (52) premultiplied by `C⁻¹`,
//! `‖Ω∘Ω + C⁻¹DΩ − b‖ / ‖b‖` (`b` the right-hand side of (63) under the root), at the current
//! iterate falls to `tolerance`; that residual, of the speeds returned, is reported.

use nalgebra::{Matrix4, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use vtol_models::annular::noise::WingCoefficientNoise;
use vtol_models::annular::params::AnnularParams;
use vtol_models::annular::propeller::rotor_coefficients;
use vtol_models::annular::wing::wing_loads;

use super::{
    AnnularError, check_dt, check_quat, check_range, check_scalar, check_vec3, invalid_parameter,
};

/// A first predictor step larger than this, relative to ‖Ω‖, is followed by a second
/// ([`InnerAllocationModel::newton_predictor`]): after a 1 % jump one Newton step leaves
/// ≈ 5e-5, which f needs 4–5 iterations to bring to 1e-6; two leave ≈ 1e-9.
pub const PREDICTOR_JUMP: f64 = 2e-3;

/// Share of the torque-free radicand of (63) each rotor keeps when the torque is scaled back
/// ([`InnerAllocationModel::feasible_torque_scale`]): a rotor is never commanded below about
/// √0.1 ≈ 32 % of the speed the thrust alone would give it, so the speed loop keeps some
/// authority and the residual of (52) can still reach the tolerance.
pub const TORQUE_MARGIN: f64 = 0.1;

/// Which inner allocation turns `(τ^cmd, T^cmd)` into rotor speeds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AllocationMode {
    /// Algorithm 1 (63), warm-started from the previous step's solution (§3.6).
    #[default]
    Algorithm1,
    /// The standard quadrotor hover allocation Ω_H (61), ignoring the axial flow (Fig. 14).
    Hover,
}

/// Solver settings of Algorithm 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerAllocationParams {
    /// Stop when the relative residual of (52) (see [`InnerAllocationModel::solve`]) is at
    /// most this.
    pub tolerance: f64,
    /// At most this many applications of f (the last iterate is returned, `converged =
    /// false`, if the tolerance is not met).
    pub max_iterations: usize,
}

impl Default for InnerAllocationParams {
    /// Tolerance 1e-6 (the accuracy of Fig. 13's plot and far below the model's), 50
    /// iterations.
    fn default() -> Self {
        Self {
            tolerance: 1e-6,
            max_iterations: 50,
        }
    }
}

impl InnerAllocationParams {
    /// Range of `tolerance`, a relative residual (> 0; default 1e-6).
    pub const TOLERANCE: vtol_models::limits::Range = 1e-15..=1.0;
    /// Range of `max_iterations`: at least one, and a bound on the work of a sample.
    pub const MAX_ITERATIONS: std::ops::RangeInclusive<usize> = 1..=10_000;

    /// `tolerance` in [`Self::TOLERANCE`], `max_iterations` in [`Self::MAX_ITERATIONS`].
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("tolerance", self.tolerance, &Self::TOLERANCE)?;
        if !Self::MAX_ITERATIONS.contains(&self.max_iterations) {
            return Err(invalid_parameter(
                "max_iterations",
                self.max_iterations,
                "must be in 1..=10000",
            ));
        }
        Ok(())
    }
}

/// Inputs of Algorithm 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerInputs {
    /// `τ^cmd`, body, N·m.
    pub torque: Vector3<f64>,
    /// `T^cmd`, N.
    pub thrust: f64,
    /// `v_{B^ref/I}`, world NED, m/s.
    pub velocity_ref: Vector3<f64>,
    /// `R_{B^cmd}` (body → world), from which α^cmd follows.
    pub attitude_cmd: UnitQuaternion<f64>,
}

/// One instance of (52) prepared for the fixed-point map (63): `f(Ω) = √(b − A Ω)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerProblem {
    /// `A = C⁻¹ D`.
    pub a: Matrix4<f64>,
    /// `b = Ω_H² − C⁻¹([M̄_W; 0] + o)`, rad²/s².
    pub b: Vector4<f64>,
    /// `Ω_H²` (61) (may have negative entries), rad²/s².
    pub hover_squared: Vector4<f64>,
    /// Axial air speed `‖v_ref‖ cos α^cmd` through the rotors, m/s (the numerator of λ_c).
    pub axial_speed: f64,
    /// The wing moment `M̄_W` the rotors must cancel, body, N·m.
    pub wing_moment: Vector3<f64>,
}

/// `√max(x, 0)` per entry: the speeds of squared speeds, a negative square (a rotor asked
/// for negative thrust) clamped at 0.
fn speeds_of_squares(squares: &Vector4<f64>) -> Vector4<f64> {
    squares.map(|x| x.max(0.0).sqrt())
}

/// Result of Algorithm 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerOutput {
    /// `Ω^cmd`, rotor speed magnitudes, rad/s (direction: `rotor_spin`).
    pub rotor_speeds: Vector4<f64>,
    /// Applications of f.
    pub iterations: usize,
    /// Newton steps of the warm start's predictor before them (0 for a cold start; see
    /// [`InnerAllocation`]).
    #[serde(default)]
    pub predictor_steps: usize,
    /// Relative residual of (52), `‖Ω∘Ω + C⁻¹DΩ − b‖₂ / ‖b‖₂`, at `rotor_speeds`.
    pub relative_residual: f64,
    /// The tolerance was met.
    pub converged: bool,
    /// A radicand of (63) was clamped at zero in the last application of f.
    pub saturated: bool,
    /// The hover allocation Ω_H (61) of the same command, for comparison (Fig. 13–14).
    pub hover_speeds: Vector4<f64>,
    /// The factor the commanded torque was scaled by to keep every rotor's thrust ≥ 0
    /// ([`InnerAllocation`]); 1 = as commanded.
    #[serde(default = "unit_scale")]
    pub torque_scale: f64,
}

fn unit_scale() -> f64 {
    1.0
}

/// The model behind Algorithm 1: the vehicle plus `C⁻¹` and the pieces of `C⁻¹D` and
/// `C⁻¹ o`, precomputed (they depend on the air speed only through two scalars).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerAllocationModel {
    vehicle: AnnularParams,
    params: InnerAllocationParams,
    /// `C` (53).
    c: Matrix4<f64>,
    c_inv: Matrix4<f64>,
    /// `C⁻¹ D = k_{T,λc} · a_thrust + k_{τ,λc} · a_yaw`.
    a_thrust: Matrix4<f64>,
    a_yaw: Matrix4<f64>,
    /// `C⁻¹ o = t_const · o_thrust + q_const · o_yaw`.
    o_thrust: Vector4<f64>,
    o_yaw: Vector4<f64>,
    /// `½ max{|c_{PT,λc}/c_{PT,0}|, |c_{PQ,λc}/c_{PQ,0}|} / R` of (68).
    bound_factor: f64,
}

impl InnerAllocationModel {
    /// Validates the vehicle and settings and precomputes `C⁻¹`. Column i of `C` is
    /// `k_{T,0} (y_i, −x_i, 0, 1) + k_{τ,0} (0, 0, −s_i, 0)` for rotor i at `(x_i, y_i)` with
    /// spin `s_i` (for the layout of `AnnularParams::white/blue` exactly (53)).
    pub fn new(
        vehicle: AnnularParams,
        params: InnerAllocationParams,
    ) -> Result<Self, AnnularError> {
        vehicle
            .validate()
            .map_err(|e| AnnularError::Model(e.to_string()))?;
        params.validate()?;
        let k = rotor_coefficients(&vehicle, Vector3::zeros());
        let mut g_thrust = Matrix4::zeros();
        let mut g_yaw = Matrix4::zeros();
        for i in 0..4 {
            let r = &vehicle.rotor_position[i];
            let s = vehicle.rotor_spin[i];
            g_thrust.set_column(i, &Vector4::new(r.y, -r.x, 0.0, 1.0));
            g_yaw.set_column(i, &Vector4::new(0.0, 0.0, -s, 0.0));
        }
        let c = g_thrust * k.k_t0 + g_yaw * k.k_q0;
        let c_inv = c.try_inverse().ok_or_else(|| {
            invalid_parameter(
                "rotor_position",
                vehicle.rotor_position.map(|r| [r.x, r.y, r.z]),
                "the allocation matrix C of eq. (53) is singular for this rotor layout",
            )
        })?;
        let ones = Vector4::repeat(1.0);
        let pc = &vehicle.propeller;
        let bound_factor = 0.5
            * (pc.thrust_lambda / pc.thrust_0)
                .abs()
                .max((pc.torque_lambda / pc.torque_0).abs())
            / vehicle.prop_radius;
        Ok(Self {
            a_thrust: c_inv * g_thrust,
            a_yaw: c_inv * g_yaw,
            o_thrust: c_inv * (g_thrust * ones),
            o_yaw: c_inv * (g_yaw * ones),
            c,
            c_inv,
            bound_factor,
            vehicle,
            params,
        })
    }

    pub fn vehicle(&self) -> &AnnularParams {
        &self.vehicle
    }

    pub fn params(&self) -> &InnerAllocationParams {
        &self.params
    }

    /// `C` of (53).
    pub fn c_matrix(&self) -> &Matrix4<f64> {
        &self.c
    }

    /// `D` of (54) at the axial air speed `axial_speed` (m/s).
    pub fn d_matrix(&self, axial_speed: f64) -> Matrix4<f64> {
        let k = rotor_coefficients(&self.vehicle, Vector3::new(0.0, 0.0, -axial_speed));
        self.c * (self.a_thrust * k.k_t_lambda + self.a_yaw * k.k_q_lambda)
    }

    /// Hover allocation Ω_H (61): `√(C⁻¹ [τ; T])`, negative entries clamped to 0 (the
    /// "standard hover model" of Fig. 14).
    pub fn hover_allocation(
        &self,
        torque: &Vector3<f64>,
        thrust: f64,
    ) -> Result<Vector4<f64>, AnnularError> {
        check_vec3("torque", torque)?;
        check_scalar("thrust", thrust)?;
        let sq = self.c_inv * Vector4::new(torque.x, torque.y, torque.z, thrust);
        Ok(speeds_of_squares(&sq))
    }

    /// Prepares (52)/(63) for one command.
    pub fn problem(&self, inputs: &InnerInputs) -> Result<InnerProblem, AnnularError> {
        check_vec3("torque", &inputs.torque)?;
        check_scalar("thrust", inputs.thrust)?;
        check_vec3("velocity_ref", &inputs.velocity_ref)?;
        check_quat("attitude_cmd", &inputs.attitude_cmd)?;
        // −v_{B^ref/I}^{B^cmd}: the air velocity relative to the body, no wind (§3.3).
        let air = -(inputs.attitude_cmd.inverse() * inputs.velocity_ref);
        let k = rotor_coefficients(&self.vehicle, air);
        let wing_moment =
            wing_loads(&self.vehicle, air, &WingCoefficientNoise::default()).moment_body;
        let hover_squared = self.c_inv
            * Vector4::new(
                inputs.torque.x,
                inputs.torque.y,
                inputs.torque.z,
                inputs.thrust,
            );
        let a = self.a_thrust * k.k_t_lambda + self.a_yaw * k.k_q_lambda;
        let wing = self.c_inv * Vector4::new(wing_moment.x, wing_moment.y, wing_moment.z, 0.0);
        let offset =
            self.o_thrust * (k.k_t_lambda2 + k.k_t_mu2) + self.o_yaw * (k.k_q_lambda2 + k.k_q_mu2);
        let b = hover_squared - wing - offset;
        // Finite inputs can still overflow (|v| ~ 1e200): refuse rather than iterate on ∞.
        if !(a.iter().all(|x| x.is_finite()) && b.iter().all(|x| x.is_finite())) {
            return Err(super::invalid_input(
                "torque/thrust/velocity_ref",
                [
                    inputs.thrust,
                    inputs.velocity_ref.norm(),
                    inputs.torque.norm(),
                ],
                "too large: eq. (52) overflows",
            ));
        }
        Ok(InnerProblem {
            a,
            b,
            hover_squared,
            axial_speed: -air.z,
            wing_moment,
        })
    }

    /// One application of (63): `(f(Ω), saturated)`.
    pub fn fixed_point_map(
        &self,
        problem: &InnerProblem,
        rotor_speeds: &Vector4<f64>,
    ) -> (Vector4<f64>, bool) {
        let r = problem.b - problem.a * rotor_speeds;
        let saturated = r.iter().any(|&x| x < 0.0);
        (speeds_of_squares(&r), saturated)
    }

    /// Relative residual of (52) (premultiplied by `C⁻¹`) at `rotor_speeds`, from the radicand
    /// `b − AΩ` of (63) there: `‖Ω∘Ω + AΩ − b‖₂ / ‖b‖₂`.
    fn residual(problem: &InnerProblem, w: &Vector4<f64>, radicand: &Vector4<f64>) -> f64 {
        let nb = problem.b.norm();
        let r = (w.component_mul(w) - radicand).norm();
        if nb > 0.0 { r / nb } else { r }
    }

    /// Algorithm 1 from `initial` (negative entries are replaced by 0, non-finite ones by
    /// the hover solution): `Ω ← f(Ω)` until the relative residual of (52) at the current
    /// iterate, `‖Ω∘Ω + C⁻¹DΩ − b‖ / ‖b‖` with `b = Ω_H² − C⁻¹([M̄_W; 0] + o)`, is at most
    /// `tolerance`. The residual returned is that of the returned speeds (computed from the
    /// radicand of the next application of f, so it costs nothing extra); `iterations` counts
    /// the applications of f (0 if `initial` already solves it).
    pub fn solve(&self, problem: &InnerProblem, initial: &Vector4<f64>) -> InnerOutput {
        self.iterate(problem, initial, false)
    }

    /// [`solve`](Self::solve), stopping at the first clamped radicand if `stop_when_saturated`
    /// (the command is then out of the rotors' reach and iterating on cannot meet the
    /// tolerance; [`InnerAllocation::step`] scales the torque back instead).
    fn iterate(
        &self,
        problem: &InnerProblem,
        initial: &Vector4<f64>,
        stop_when_saturated: bool,
    ) -> InnerOutput {
        let hover_speeds = speeds_of_squares(&problem.hover_squared);
        let mut omega = Vector4::from_fn(|i, _| {
            let w = initial[i];
            if w.is_finite() {
                w.max(0.0)
            } else {
                hover_speeds[i]
            }
        });
        let mut radicand = problem.b - problem.a * omega;
        let mut residual = Self::residual(problem, &omega, &radicand);
        let mut saturated = false;
        let mut iterations = 0;
        while residual > self.params.tolerance && iterations < self.params.max_iterations {
            saturated = radicand.iter().any(|&x| x < 0.0);
            omega = speeds_of_squares(&radicand);
            iterations += 1;
            radicand = problem.b - problem.a * omega;
            residual = Self::residual(problem, &omega, &radicand);
            if saturated && stop_when_saturated {
                break;
            }
        }
        InnerOutput {
            rotor_speeds: omega,
            iterations,
            predictor_steps: 0,
            relative_residual: residual,
            converged: residual <= self.params.tolerance,
            saturated,
            hover_speeds,
            torque_scale: 1.0,
        }
    }

    /// The hover allocation Ω_H (61) of `problem` as an output, for [`AllocationMode::Hover`]:
    /// no iteration, the residual of (52) it leaves (how far off it is in oblique flow), and
    /// `saturated` where an entry of Ω_H² is negative (clamped at 0).
    pub fn hover_solution(&self, problem: &InnerProblem) -> InnerOutput {
        let w = speeds_of_squares(&problem.hover_squared);
        let radicand = problem.b - problem.a * w;
        let residual = Self::residual(problem, &w, &radicand);
        InnerOutput {
            rotor_speeds: w,
            iterations: 0,
            predictor_steps: 0,
            relative_residual: residual,
            converged: residual <= self.params.tolerance,
            saturated: problem.hover_squared.iter().any(|&x| x < 0.0),
            hover_speeds: w,
            torque_scale: 1.0,
        }
    }

    /// `problem` with its commanded torque scaled by `scale`: (52) is affine in `τ`, so only
    /// `b` and `Ω_H²` change, by `(scale − 1) C⁻¹ [τ; 0]`.
    fn scale_torque(
        &self,
        problem: &InnerProblem,
        torque: &Vector3<f64>,
        scale: f64,
    ) -> InnerProblem {
        let shift = self.c_inv * Vector4::new(torque.x, torque.y, torque.z, 0.0) * (scale - 1.0);
        InnerProblem {
            b: problem.b + shift,
            hover_squared: problem.hover_squared + shift,
            ..*problem
        }
    }

    /// The largest `s ∈ [0, 1]` for which every radicand of (63) at `rotor_speeds`,
    /// `b₀ + s C⁻¹[τ; 0] − AΩ` (`b₀` the torque-free part), keeps the margin
    /// [`TORQUE_MARGIN`]` · b₀`: the commanded torque shrunk along its own direction until no
    /// rotor is asked for negative thrust, the thrust kept (thrust priority, as quadrotor
    /// mixers desaturate). 0 where a rotor the torque unloads has no thrust left without it.
    pub fn feasible_torque_scale(
        &self,
        problem: &InnerProblem,
        torque: &Vector3<f64>,
        rotor_speeds: &Vector4<f64>,
    ) -> f64 {
        let by_torque = self.c_inv * Vector4::new(torque.x, torque.y, torque.z, 0.0);
        let torque_free = problem.b - by_torque;
        let radicand_free = torque_free - problem.a * rotor_speeds;
        (0..4).fold(1.0f64, |s, i| {
            let need = TORQUE_MARGIN * torque_free[i] - radicand_free[i];
            if by_torque[i] < 0.0 && need > s * by_torque[i] {
                s.min((need / by_torque[i]).max(0.0))
            } else {
                s
            }
        })
    }

    /// Prepares and solves; `initial` defaults to the hover solution (as in Fig. 13).
    pub fn allocate(
        &self,
        inputs: &InnerInputs,
        initial: Option<&Vector4<f64>>,
    ) -> Result<InnerOutput, AnnularError> {
        let problem = self.problem(inputs)?;
        let hover = speeds_of_squares(&problem.hover_squared);
        if let Some(w) = initial
            && !w.iter().all(|x| x.is_finite())
        {
            return Err(super::non_finite("initial", w.as_slice()));
        }
        Ok(self.solve(&problem, initial.unwrap_or(&hover)))
    }

    /// The tangent predictor of the warm start: Newton steps of (52),
    /// `g(Ω) = Ω∘Ω + AΩ − b = 0`, from `rotor_speeds`, `Ω ← Ω − (2 diag Ω + A)⁻¹ g(Ω)`
    /// (floored at 0): one, and a second only if the first moved Ω by more than
    /// [`PREDICTOR_JUMP`] relative (a set-point jump, or leaving saturation). Returns the
    /// start and the number of Newton steps taken; where the Jacobian is singular or a step
    /// is not finite, the last point reached.
    pub fn newton_predictor(
        &self,
        problem: &InnerProblem,
        rotor_speeds: &Vector4<f64>,
    ) -> (Vector4<f64>, usize) {
        let mut w = *rotor_speeds;
        for steps in 0..2 {
            let g = w.component_mul(&w) + problem.a * w - problem.b;
            let jacobian = Matrix4::from_diagonal(&(2.0 * w)) + problem.a;
            let Some(step) = jacobian
                .lu()
                .solve(&g)
                .filter(|d| d.iter().all(|x| x.is_finite()))
            else {
                return (w, steps);
            };
            let next = (w - step).map(|x| x.max(0.0));
            let moved = (next - w).norm();
            w = next;
            if moved <= PREDICTOR_JUMP * w.norm() {
                return (w, steps + 1);
            }
        }
        (w, 2)
    }

    /// The contraction bound (68), `½ max{|c_{PT,λc}/c_{PT,0}|, |c_{PQ,λc}/c_{PQ,0}|} ·
    /// |V_c| / (R min_i Ω_i)` (∞ if a speed is 0).
    pub fn contraction_bound(&self, axial_speed: f64, rotor_speeds: &Vector4<f64>) -> f64 {
        let w_min = rotor_speeds.min();
        if w_min > 0.0 {
            self.bound_factor * axial_speed.abs() / w_min
        } else {
            f64::INFINITY
        }
    }
}

/// Algorithm 1 as a stateful block, warm-started from its previous solution ("in practice,
/// Algorithm 1 is initialized with the previous time-step's solution", §3.6); the first call
/// starts from the hover solution.
///
/// The start is the previous solution carried to the new command by the tangent predictor of
/// continuation methods: one Newton step of (52) from `Ω_{k−1}` for the *new* `(A, b)`,
/// `Ω₀ = Ω_{k−1} + (2 diag Ω_{k−1} + A)⁻¹ (b − Ω_{k−1}∘Ω_{k−1} − A Ω_{k−1})`
/// ([`InnerAllocationModel::newton_predictor`]); Algorithm 1 is the corrector. Why: at the
/// contraction rate ≈ 0.27 of the §5 flights each decade of start error costs ≈ 1.8
/// iterations of f, and in wind the command moves by ~1e-3 relative per 2 ms step — noise
/// that no extrapolation of past solutions predicts, but that the new command itself states.
/// The Newton step leaves an error quadratic in that move (~1e-6), so f needs ≤ 3 iterations;
/// after a jump of the command a second Newton step is taken ([`PREDICTOR_JUMP`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InnerAllocation {
    model: InnerAllocationModel,
    mode: AllocationMode,
    previous: Option<Vector4<f64>>,
}

impl InnerAllocation {
    /// Algorithm 1 ([`AllocationMode::Algorithm1`]).
    pub fn new(
        vehicle: AnnularParams,
        params: InnerAllocationParams,
    ) -> Result<Self, AnnularError> {
        Ok(Self {
            model: InnerAllocationModel::new(vehicle, params)?,
            mode: AllocationMode::Algorithm1,
            previous: None,
        })
    }

    /// The same block allocating by `mode`.
    pub fn with_mode(self, mode: AllocationMode) -> Self {
        Self { mode, ..self }
    }

    pub fn mode(&self) -> AllocationMode {
        self.mode
    }

    pub fn model(&self) -> &InnerAllocationModel {
        &self.model
    }

    /// Forget the warm start.
    pub fn reset(&mut self) {
        self.previous = None;
    }

    /// One sample. In [`AllocationMode::Hover`] the output is Ω_H
    /// ([`InnerAllocationModel::hover_solution`]) and Algorithm 1 does not run. In
    /// [`AllocationMode::Algorithm1`] a torque no rotor set can give at this thrust is first
    /// scaled back along its direction ([`InnerAllocationModel::feasible_torque_scale`] at the
    /// predicted speeds, `torque_scale` < 1); the radicands are then clamped only if that
    /// prediction was off (`saturated`).
    pub fn step(&mut self, dt: f64, inputs: &InnerInputs) -> Result<InnerOutput, AnnularError> {
        check_dt(dt)?;
        let mut problem = self.model.problem(inputs)?;
        if self.mode == AllocationMode::Hover {
            return Ok(self.model.hover_solution(&problem));
        }
        let predict = |problem: &InnerProblem| match self.previous {
            Some(p) => self.model.newton_predictor(problem, &p),
            None => (speeds_of_squares(&problem.hover_squared), 0),
        };
        let (mut start, mut predictor_steps) = predict(&problem);
        // The scale is found at the predicted speeds, which move with it: where the solution
        // still saturates, it is found again at that solution (a few rounds at most; the
        // last saturated solution is returned, flagged, if six do not do).
        let mut scale = 1.0;
        let mut iterations = 0;
        let mut out = None;
        for _ in 0..6 {
            let torque = inputs.torque * scale;
            let mut s = self.model.feasible_torque_scale(&problem, &torque, &start);
            if s >= 1.0 && out.is_some() {
                // Saturated though the linear test at that solution passes: shrink anyway.
                s = 0.8;
            }
            if s < 1.0 {
                problem = self.model.scale_torque(&problem, &torque, s);
                scale *= s;
                (start, predictor_steps) = predict(&problem);
            }
            let solved = self.model.iterate(&problem, &start, true);
            iterations += solved.iterations;
            start = solved.rotor_speeds;
            let saturated = solved.saturated;
            out = Some(solved);
            if !saturated {
                break;
            }
        }
        let out = InnerOutput {
            predictor_steps,
            torque_scale: scale,
            iterations,
            ..out.expect("at least one solve")
        };
        self.previous = Some(out.rotor_speeds);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::annular::attitude_from_thrust_axis;
    use approx::assert_relative_eq;
    use vtol_models::annular::propeller::allocation_model;

    fn model() -> InnerAllocationModel {
        InnerAllocationModel::new(AnnularParams::white(), InnerAllocationParams::default()).unwrap()
    }

    /// Flight along north at `speed` with the thrust axis `alpha` from the velocity (pitched
    /// up, k_A = up).
    fn cruise(speed: f64, alpha: f64, thrust: f64, torque: Vector3<f64>) -> InnerInputs {
        let k_b = Vector3::new(alpha.cos(), 0.0, -alpha.sin());
        InnerInputs {
            torque,
            thrust,
            velocity_ref: Vector3::new(speed, 0.0, 0.0),
            attitude_cmd: attitude_from_thrust_axis(&k_b, 0.0),
        }
    }

    fn fig13() -> InnerInputs {
        cruise(10.0, 15f64.to_radians(), 1.5, Vector3::zeros())
    }

    /// Relative residual of (49) itself, computed with the models crate's propeller wrench and
    /// wing moment, scaled by `C⁻¹` (rad²/s², the scaling of the solver's residual).
    fn equation_residual(m: &InnerAllocationModel, inp: &InnerInputs, w: &Vector4<f64>) -> f64 {
        let air = -(inp.attitude_cmd.inverse() * inp.velocity_ref);
        let am = allocation_model(m.vehicle(), air);
        let mw = wing_loads(m.vehicle(), air, &WingCoefficientNoise::default()).moment_body;
        let want = Vector4::new(
            inp.torque.x - mw.x,
            inp.torque.y - mw.y,
            inp.torque.z - mw.z,
            inp.thrust,
        );
        let c_inv = am.c.try_inverse().unwrap();
        (c_inv * (am.wrench(w) - want)).norm() / (c_inv * (want - am.offset)).norm()
    }

    #[test]
    fn c_and_d_match_the_models_allocation_model() {
        let m = model();
        for air in [
            Vector3::zeros(),
            Vector3::new(-2.0, 1.0, -9.0),
            Vector3::new(3.0, 0.0, 4.0),
        ] {
            let am = allocation_model(m.vehicle(), air);
            assert_relative_eq!(*m.c_matrix(), am.c, epsilon = 1e-15);
            assert_relative_eq!(m.d_matrix(-air.z), am.d, epsilon = 1e-15);
        }
        // Eq. (67): ‖C⁻¹D‖₂ = max{|k_{T,λc}/k_{T,0}|, |k_{τ,λc}/k_{τ,0}|} for this layout.
        let vc = 9.66;
        let a = m.c_inv * m.d_matrix(vc);
        let k = rotor_coefficients(m.vehicle(), Vector3::new(0.0, 0.0, -vc));
        let expect = (k.k_t_lambda / k.k_t0)
            .abs()
            .max((k.k_q_lambda / k.k_q0).abs());
        let norm = a.svd(false, false).singular_values.max();
        assert_relative_eq!(norm, expect, max_relative = 1e-10);
    }

    #[test]
    fn algorithm1_converges_at_fig13_point_within_bound_68() {
        let m = model();
        let inp = fig13();
        let problem = m.problem(&inp).unwrap();
        let hover = m.hover_allocation(&inp.torque, inp.thrust).unwrap();
        // Iterate by hand from Ω_H to record the contraction.
        let mut iterates = vec![hover];
        let mut w = hover;
        for _ in 0..60 {
            w = m.fixed_point_map(&problem, &w).0;
            iterates.push(w);
        }
        let out = m.solve(&problem, &hover);
        assert!(out.converged && !out.saturated);
        assert!(out.relative_residual <= 1e-6);
        let eq = equation_residual(&m, &inp, &out.rotor_speeds);
        assert_relative_eq!(eq, out.relative_residual, max_relative = 1e-6);
        // The thrust itself to 1e-5 relative (it is a difference of larger terms at 10 m/s).
        let air = -(inp.attitude_cmd.inverse() * inp.velocity_ref);
        let thrust = allocation_model(m.vehicle(), air).wrench(&out.rotor_speeds)[3];
        assert_relative_eq!(thrust, inp.thrust, max_relative = 1e-5);
        let star = iterates[60];
        assert_relative_eq!(out.rotor_speeds, star, max_relative = 2e-6);
        // Fig. 13: the hover solution is well off; the rotors must spin faster in axial flow.
        for i in 0..4 {
            assert!(
                star[i] > 1.05 * hover[i],
                "rotor {i}: {} vs hover {}",
                star[i],
                hover[i]
            );
        }
        // Per-iteration contraction ‖Ω_{k+1} − Ω_k‖ / ‖Ω_k − Ω_{k−1}‖ against (68) evaluated
        // on the iterates' segment (the chain (64)–(68) with min_i over the segment).
        let bound_star = m.contraction_bound(problem.axial_speed, &star);
        assert!(bound_star < 1.0, "no contraction guaranteed: {bound_star}");
        let mut rates = vec![];
        for k in 1..20 {
            let d1 = (iterates[k + 1] - iterates[k]).norm();
            let d0 = (iterates[k] - iterates[k - 1]).norm();
            if d0 < 1e-9 * star.norm() {
                break;
            }
            let rate = d1 / d0;
            let seg_min = iterates[k].inf(&iterates[k + 1]);
            let bound_k = m.contraction_bound(problem.axial_speed, &seg_min);
            assert!(
                rate <= bound_k,
                "iteration {k}: rate {rate} > bound {bound_k}"
            );
            rates.push(rate);
        }
        let measured = *rates.last().unwrap();
        assert!(
            measured <= bound_star,
            "asymptotic rate {measured} > bound (68) {bound_star}"
        );
        // The bound is nearly tight here (all four speeds within a few %).
        assert!(
            measured > 0.8 * bound_star,
            "rate {measured}, bound {bound_star}"
        );
        eprintln!(
            "Fig. 13 point: {} iterations, rate {measured:.4}, bound (68) {bound_star:.4}, Ω* = {:?}, Ω_H = {:?}",
            out.iterations,
            star.as_slice(),
            hover.as_slice()
        );
    }

    #[test]
    fn algorithm1_warm_start_needs_at_most_3_iterations() {
        let m = model();
        let mut block =
            InnerAllocation::new(AnnularParams::white(), InnerAllocationParams::default()).unwrap();
        let dt = 0.002; // the paper's 500 Hz fast thread
        let n = 2500;
        let mut worst_iters = 0;
        let (mut plain_total, mut total) = (0, 0);
        let mut plain_previous: Option<Vector4<f64>> = None;
        for k in 0..n {
            let t = k as f64 * dt;
            // Slowly varying cruise set-points: thrust +0.1 N, α +1°, V +0.2 m/s over 5 s,
            // small torque sinusoids (~1 % of the hover torque authority).
            let inp = cruise(
                10.0 + 0.04 * t,
                (15.0 + 0.2 * t).to_radians(),
                1.5 + 0.02 * t,
                Vector3::new(
                    2e-3 * (0.5 * t).sin(),
                    -1.5e-3 * (0.4 * t).cos(),
                    5e-4 * (0.3 * t).sin(),
                ),
            );
            let out = block.step(dt, &inp).unwrap();
            // The same command warm-started from the previous solution alone.
            let plain = m.allocate(&inp, plain_previous.as_ref()).unwrap();
            plain_previous = Some(plain.rotor_speeds);
            let eq = equation_residual(&m, &inp, &out.rotor_speeds);
            assert!(out.converged, "step {k}: not converged");
            assert!(eq <= 1e-6, "step {k}: equation residual {eq}");
            assert_relative_eq!(
                eq,
                out.relative_residual,
                max_relative = 1e-6,
                epsilon = 1e-14
            );
            if k > 0 {
                assert!(out.predictor_steps >= 1);
                total += out.iterations;
                plain_total += plain.iterations;
                worst_iters = worst_iters.max(out.iterations);
                assert!(
                    out.iterations <= 3,
                    "step {k}: {} iterations",
                    out.iterations
                );
            }
        }
        // The predictor is what keeps it within 3: the previous solution alone needs more.
        assert!(plain_total > 2 * total.max(1), "{plain_total} vs {total}");
        block.reset();
        let cold = block.step(dt, &fig13()).unwrap();
        assert!(cold.iterations > 3, "cold start from Ω_H should need more");
    }

    #[test]
    fn newton_predictor_error_is_quadratic_in_the_command_change() {
        let m = model();
        let exact = |inp: &InnerInputs| {
            let p = m.problem(inp).unwrap();
            let mut w = m.hover_allocation(&inp.torque, inp.thrust).unwrap();
            for _ in 0..200 {
                w = m.fixed_point_map(&p, &w).0;
            }
            (p, w)
        };
        let (_, w0) = exact(&fig13());
        let mut ratios = vec![];
        for delta in [0.08, 0.04, 0.02, 0.01] {
            // The next command: thrust and α moved by `delta` relative, a torque appears.
            let inp = cruise(
                10.0,
                15f64.to_radians() * (1.0 + delta),
                1.5 * (1.0 + delta),
                Vector3::new(0.0, -0.05 * delta, 0.0),
            );
            let (p, w1) = exact(&inp);
            let start_error = (w0 - w1).norm();
            // One Newton step only (the threshold of a second is far above these moves' result).
            let g = w0.component_mul(&w0) + p.a * w0 - p.b;
            let j = Matrix4::from_diagonal(&(2.0 * w0)) + p.a;
            let one = w0 - j.lu().solve(&g).unwrap();
            let e1 = (one - w1).norm();
            assert!(e1 < 0.05 * start_error, "δ {delta}: {e1} vs {start_error}");
            ratios.push(e1 / (start_error * start_error));
            // The predictor as used: lands at least as close, and f then needs ≤ 3.
            let (start, steps) = m.newton_predictor(&p, &w0);
            assert!((1..=2).contains(&steps));
            assert!((start - w1).norm() <= e1 * (1.0 + 1e-9));
            let out = m.solve(&p, &start);
            assert!(out.converged && out.iterations <= 3, "δ {delta}: {out:?}");
        }
        // e₁ ≈ c e₀² with the same c across a factor 8 in e₀ (c ~ 1/(2Ω)).
        for r in &ratios {
            assert_relative_eq!(*r, ratios[0], max_relative = 0.3);
        }
    }

    #[test]
    fn algorithm1_reduces_to_hover_at_rest_and_checks_input() {
        let m = model();
        let inp = InnerInputs {
            torque: Vector3::new(0.01, -0.02, 0.003),
            thrust: 7.0,
            velocity_ref: Vector3::zeros(),
            attitude_cmd: crate::annular::hover_attitude(0.0),
        };
        let out = m.allocate(&inp, None).unwrap();
        assert_eq!(out.iterations, 0, "Ω_H is the solution at rest");
        assert_relative_eq!(out.rotor_speeds, out.hover_speeds, max_relative = 1e-14);
        // Ω_H really produces the command with the hover model.
        let am = allocation_model(m.vehicle(), Vector3::zeros());
        let w = am.wrench(&out.hover_speeds);
        assert_relative_eq!(w, Vector4::new(0.01, -0.02, 0.003, 7.0), epsilon = 1e-12);
        // Infeasible demand (negative thrust): clamped, flagged, never NaN.
        let mut bad = inp;
        bad.thrust = -1.0;
        let out = m.allocate(&bad, None).unwrap();
        assert!(out.saturated && out.rotor_speeds.iter().all(|x| x.is_finite() && *x >= 0.0));
        bad.torque.x = f64::NAN;
        let e = m.allocate(&bad, None).unwrap_err();
        assert!(e.to_string().contains("torque"), "{e}");
        let e = m
            .allocate(&inp, Some(&Vector4::new(1.0, f64::INFINITY, 0.0, 0.0)))
            .unwrap_err();
        assert!(e.to_string().contains("initial"), "{e}");
        let mut huge = inp;
        huge.velocity_ref = Vector3::new(1e200, 0.0, 0.0);
        assert!(m.allocate(&huge, None).is_err());
        let mut block =
            InnerAllocation::new(AnnularParams::white(), InnerAllocationParams::default()).unwrap();
        assert!(block.step(0.0, &inp).is_err());
        let bad_params = InnerAllocationParams {
            tolerance: 0.0,
            max_iterations: 10,
        };
        assert!(InnerAllocationModel::new(AnnularParams::white(), bad_params).is_err());
    }
}
