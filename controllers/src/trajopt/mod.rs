//! Trajectory optimization of Lu et al. 2023 §6: problem (48) over MINCO trajectories.
//!
//! A plan is cut by boundary states (rest, or SE(3) poses turned into `p⁽⁰:⁴⁾` by
//! [`boundary`]) into segments; each segment is one problem (48) ([`Segment`]):
//! minimise `∫(W_a a_T² + W_ω ‖ω‖²) dt + ρ T` with `u = (a_T, ω) = 𝒰(p⁽¹:³⁾)` from the
//! flatness transform in the surrogate wind `w̄`, through fixed waypoints, subject to
//! `a_T ∈ [a_T,min, a_T,max]`, `‖ω‖ ≤ ω_max` (the norm), `‖v‖ ≤ v_max` (49) and
//! `‖v̇ − g‖ ≥ ε` (50).
//!
//! * Parameterization: [`minco`] (`s = 4`, order-7 pieces, C⁶ at the knots); the decision
//!   variables are the free points between waypoints and the durations of the pieces of legs
//!   whose times are not fixed, through the positive map of [`penalty::duration_of`].
//! * The bounds are smoothed exact penalties ([`penalty::smoothed_l1`]) of relative
//!   violations, integrated by the trapezoid rule over `K` intervals per piece together with
//!   the cost; each bound is tightened by [`BOUND_MARGIN`] so that the smoothing leaves the
//!   result inside it.
//! * Gradients: `∂u/∂p⁽¹:³⁾` from the flatness transform's dual-number pass
//!   ([`Flatness::input_gradient`], Appendix G), carried to the coefficients by the
//!   polynomial basis and to points and durations by MINCO's adjoint.
//! * Solver: [`lbfgs`], L-BFGS with a weak-Wolfe bisection line search (Lewis & Overton),
//!   which tolerates the kinks of the penalties and steps back from points where the
//!   transform has no answer.
//! * [`feasibility::check`] samples the result every 1 ms through the transform.
//! * [`plan`]: the TOML problem format and the whole-plan solve.

mod banded;
pub mod boundary;
pub mod feasibility;
pub mod lbfgs;
pub mod minco;
pub mod penalty;
pub mod plan;
mod segment;

pub use segment::{BOUND_MARGIN, Bounds, Segment, SegmentWaypoint, Weights};

use crate::flatness::{Flatness, FlatnessError};
use crate::trajectory::{Trajectory, TrajectoryError};
use lbfgs::{LbfgsError, LbfgsOptions, Termination};
use segment::{Layout, Limits, Objective, Workspace};

/// The L-BFGS options the plans are solved with: [`LbfgsOptions::default`] but stopping when
/// the cost falls by less than 3e-4 (relative) over 3 iterations. Near the bounds the smoothed
/// penalties make the last iterations creep: 1e-5 takes three times as long over the committed
/// plans for no better feasibility (worst violation 0.98 % against 0.89 %).
pub fn solver_options() -> LbfgsOptions {
    LbfgsOptions {
        relative_tolerance: 3e-4,
        ..LbfgsOptions::default()
    }
}

/// Why a segment could not be optimized.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrajoptError {
    /// A field of the problem is invalid: its name and why.
    #[error("{field}: {reason}")]
    Field {
        /// Name of the field.
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// The initial guess has no flatness answer or no finite cost.
    #[error("initial guess of the segment is not usable: {0}")]
    InitialGuess(String),
    /// The solver failed.
    #[error("solver: {0}")]
    Solver(#[from] LbfgsError),
    /// The result did not form a valid trajectory.
    #[error("result: {0}")]
    Trajectory(#[from] TrajectoryError),
    /// The result has no flatness answer somewhere.
    #[error("result: {0}")]
    Flatness(#[from] FlatnessError),
}

fn field(field: impl Into<String>, reason: impl Into<String>) -> TrajoptError {
    TrajoptError::Field {
        field: field.into(),
        reason: reason.into(),
    }
}

/// What one segment's solve did.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentReport {
    /// L-BFGS iterations.
    pub iterations: usize,
    /// Objective evaluations.
    pub evaluations: usize,
    /// Final objective (cost plus penalties).
    pub cost: f64,
    /// Why the solver stopped.
    pub termination: Termination,
    /// Pieces of the result.
    pub pieces: usize,
    /// Duration of the result, s.
    pub duration: f64,
}

/// The objective of one segment in the decision vector, for solvers and for checks.
pub struct SegmentObjective<'a> {
    objective: Objective<'a>,
    initial: Vec<f64>,
}

impl<'a> SegmentObjective<'a> {
    /// Validates `segment` and sets up its objective; the layout must outlive it.
    pub fn new(
        segment: &'a Segment,
        flatness: &'a Flatness,
        layout: &'a SegmentLayout,
    ) -> Result<Self, TrajoptError> {
        validate(segment)?;
        let work = Workspace::new(segment, &layout.0);
        Ok(Self {
            initial: segment.initial_guess(&layout.0),
            objective: Objective {
                segment,
                layout: &layout.0,
                flatness,
                limits: Limits::new(&segment.bounds),
                work,
                slopes: vec![0.0; layout.0.pieces()],
            },
        })
    }

    /// The straight-line initial guess.
    pub fn initial_guess(&self) -> &[f64] {
        &self.initial
    }

    /// Length of the decision vector.
    pub fn dimension(&self) -> usize {
        self.initial.len()
    }

    /// Objective at `x` and its gradient (∞ where undefined).
    pub fn evaluate(&mut self, x: &[f64], grad: &mut [f64]) -> f64 {
        self.objective.evaluate(x, grad)
    }

    /// The trajectory at `x` from `start_time` (MINCO at `x`; no cost is evaluated).
    pub fn trajectory(
        &mut self,
        x: &[f64],
        start_time: f64,
        initial_body_z: Option<[f64; 3]>,
        description: &str,
    ) -> Result<Trajectory, TrajoptError> {
        let o = &mut self.objective;
        if !o.work.decode(o.layout, x, &mut o.slopes) {
            return Err(TrajoptError::InitialGuess(
                "MINCO has no solution at these points and durations".into(),
            ));
        }
        Ok(o.work
            .minco
            .trajectory(start_time, initial_body_z, description)?)
    }
}

/// Where a segment's points and durations come from (free or fixed).
pub struct SegmentLayout(Layout);

impl SegmentLayout {
    /// The layout of `segment`.
    pub fn new(segment: &Segment) -> Self {
        Self(segment.layout())
    }
}

/// Solves one problem (48) from the straight-line guess; the trajectory starts at
/// `start_time`.
pub fn solve_segment(
    segment: &Segment,
    flatness: &Flatness,
    options: &LbfgsOptions,
    start_time: f64,
    initial_body_z: Option<[f64; 3]>,
    description: &str,
) -> Result<(Trajectory, SegmentReport), TrajoptError> {
    let layout = SegmentLayout::new(segment);
    let mut objective = SegmentObjective::new(segment, flatness, &layout)?;
    let mut x = objective.initial_guess().to_vec();
    let mut grad = vec![0.0; x.len()];
    if !objective.evaluate(&x, &mut grad).is_finite() {
        return Err(TrajoptError::InitialGuess(
            "the flatness transform has no answer along the straight-line guess (free fall or \
             no root of (22)); add waypoints or change the boundary states"
                .into(),
        ));
    }
    let report = lbfgs::minimize(&mut x, |x, g| objective.evaluate(x, g), options)?;
    let trajectory = objective.trajectory(&x, start_time, initial_body_z, description)?;
    let report = SegmentReport {
        iterations: report.iterations,
        evaluations: report.evaluations,
        cost: report.cost,
        termination: report.termination,
        pieces: trajectory.pieces.len(),
        duration: trajectory.duration(),
    };
    Ok((trajectory, report))
}

/// The checks of a segment that do not need the solver: finite numbers, consistent bounds,
/// waypoint times increasing inside the segment.
fn validate(s: &Segment) -> Result<(), TrajoptError> {
    let b = &s.bounds;
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    for (name, state) in [("start", &s.start), ("end", &s.end)] {
        if !state.derivatives().iter().all(|d| finite(d.as_slice())) {
            return Err(field(name, "every component must be finite"));
        }
    }
    if !(finite(&b.thrust_accel)
        && b.thrust_accel[0] >= 0.0
        && b.thrust_accel[0] < b.thrust_accel[1])
    {
        return Err(field(
            "bounds.thrust_accel",
            format!("{:?} must be finite with 0 <= min < max", b.thrust_accel),
        ));
    }
    for (name, v) in [
        ("bounds.angular_velocity_max", b.angular_velocity_max),
        ("bounds.speed_max", b.speed_max),
        ("bounds.min_specific_force", b.min_specific_force),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(field(name, format!("{v} must be finite and > 0")));
        }
    }
    let w = &s.weights;
    for (name, v) in [
        ("weights.thrust_accel", w.thrust_accel),
        ("weights.angular_velocity", w.angular_velocity),
        ("weights.time", w.time),
        ("weights.penalty", w.penalty),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(field(name, format!("{v} must be finite and >= 0")));
        }
    }
    if !finite(s.wind.as_slice()) {
        return Err(field("wind", "every component must be finite"));
    }
    if s.samples_per_piece < 2 || s.samples_per_piece > 1000 {
        return Err(field("samples_per_piece", "must be between 2 and 1000"));
    }
    if s.free_points > 50 {
        return Err(field("free_points", "at most 50 per leg"));
    }
    if !(s.initial_speed.is_finite() && s.initial_speed > 0.0) {
        return Err(field("initial_speed", "must be finite and > 0"));
    }
    validate_times(s)
}

fn validate_times(s: &Segment) -> Result<(), TrajoptError> {
    let mut last = 0.0;
    for (k, w) in s.waypoints.iter().enumerate() {
        if !w.position.iter().all(|x| x.is_finite()) {
            return Err(field(format!("waypoints[{k}].position"), "must be finite"));
        }
        if let Some(t) = w.time {
            if !(t.is_finite() && t > last) {
                return Err(field(
                    format!("waypoints[{k}].time"),
                    format!("{t} s must be finite and after the previous timed point ({last} s)"),
                ));
            }
            last = t;
        }
    }
    if let Some(d) = s.duration
        && !(d.is_finite() && d > last)
    {
        return Err(field(
            "duration",
            format!("{d} s must be finite and after the last timed waypoint ({last} s)"),
        ));
    }
    Ok(())
}
