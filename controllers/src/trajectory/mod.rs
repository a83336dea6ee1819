//! Flat-output trajectories: piecewise polynomials of the position `p(t)` (Lu et al. 2023 §4,
//! §6), their file format, and builders for them.
//!
//! The tail-sitter is differentially flat in coordinated flight with the position `p` as the flat
//! output (Lu §4.2). The flatness transform (Algorithm 1, module [`crate::flatness`]) needs
//! `p⁽⁰⁾ … p⁽⁴⁾` at every instant: the state `x = 𝒳(p⁽⁰:²⁾)`, the reduced input
//! `u = 𝒰(p⁽¹:³⁾)` (eq. (47)) and, for the feed-forward torque of eq. (31)–(32), the snap.
//! A [`Trajectory`] is a sequence of polynomial [`Piece`]s in local time with C⁴ continuity at
//! the knots (checked when a trajectory is built or read), evaluated by [`Trajectory::evaluate`]
//! into a [`FlatOutput`] without allocation.
//!
//! # Outside the time span
//! Before `start_time` and after [`Trajectory::end_time`] the trajectory is *extrapolated with
//! the boundary velocity*: `p(t) = p_b + v_b (t − t_b)`, `v = v_b`, and acceleration, jerk and
//! snap zero. A trajectory that starts (ends) at rest therefore holds its first (last) position;
//! one that ends in motion continues in a straight line at constant velocity, which is level
//! flight for a level end velocity. The extrapolation is C⁴-continuous with the trajectory
//! exactly when the boundary acceleration, jerk and snap are zero — which is what the builders
//! here produce by default ([`min_snap`] fixes unspecified boundary derivatives to zero). A file
//! that ends with a non-zero acceleration is legal but gives the flatness transform a step there.
//!
//! # File format (`examples/trajectories/*.json`)
//! ```json
//! {
//!   "format": "vtol-fmu/flat-output-trajectory",
//!   "version": 1,
//!   "description": "hover 10 s at 50 m altitude",
//!   "start_time": 0.0,
//!   "initial_body_z": [1.0, 0.0, 0.0],
//!   "pieces": [
//!     {"duration": 10.0, "coefficients": [
//!       [0.0, 0.0, -50.0],
//!       [0.0, 0.0, 0.0],
//!       [0.0, 0.0, 0.0],
//!       [0.0, 0.0, 0.0],
//!       [0.0, 0.0, 0.0]
//!     ]}
//!   ]
//! }
//! ```
//! * World frame NED, metres and seconds (ARCHITECTURE.md §3).
//! * Piece `i` covers `[t_i, t_i + duration]` with `t_0 = start_time` and
//!   `t_{i+1} = t_i + duration_i`; in it `p(t) = Σ_k c_k τ^k` with local time `τ = t − t_i`, and
//!   `coefficients[k] = [c_k,x, c_k,y, c_k,z]` (so `c_0` is the position at the piece start,
//!   `c_1` the velocity, `2 c_2` the acceleration, …).
//! * Between [`MIN_COEFFICIENTS`] (5, so that snap exists) and [`MAX_COEFFICIENTS`] coefficients
//!   per piece; pieces may differ in order. Durations finite and > 0, every number finite.
//! * Consecutive pieces must join with continuous `p⁽⁰⁾ … p⁽⁴⁾` (C⁴) within
//!   [`CONTINUITY_TOLERANCE`] relative (see [`Trajectory::validate`]).
//! * `initial_body_z` (optional) is the body z axis `z_b^fix` the flatness transform starts
//!   with when the trajectory begins at hover (Lu §4.3.2: yaw held from the initial time), e.g.
//!   `[1,0,0]` (belly toward north: pitching over toward north gives normal flight) or `[-1,0,0]`
//!   (inverted flight toward north). For a trajectory that starts in motion the same convention
//!   holds — the hover attitude the flight would be entered from, `[1,0,0]` for upright flight
//!   toward north — and it only seeds the sign choice of eq. (16) (`y_b^prev = z_b^fix × up`).
//!   Absent: the consumer's default (see [`Trajectory::initial_body_z_or_default`]).
//! * `description` free text; `start_time` defaults to 0.
//! * [`Trajectory::to_json`] writes numbers in shortest round-trip form. Reading goes through
//!   serde_json's default float parser, which may be 1 ulp off for 17-digit numbers (bit-exact
//!   with serde_json's `float_roundtrip` feature, not enabled in this workspace); irrelevant for
//!   the C⁴ check and for flight, but don't compare a re-read trajectory with `==`.
//!
//! # Cost
//! [`Trajectory::evaluate`] is a linear scan over the piece durations plus one Horner pass:
//! 17–25 ns per call (release build, 1–14 pieces), so a 13-point preview per 1 ms step costs
//! well under a microsecond.
//!
//! # Building trajectories
//! * [`min_snap`] / [`min_snap_with`]: minimum-snap polynomials (∫‖p⁽⁴⁾‖² minimal, Lu §6.2
//!   uses 7th-order MINCO pieces) through timed [`Waypoint`]s with any subset of
//!   velocity/acceleration/jerk/snap fixed.
//! * [`Piece::hermite`]: the order-9 piece matching `p⁽⁰:⁴⁾` at both ends.
//! * [`constant_velocity`], [`Trajectory::hover`], [`concat()`].
//! * [`CircularArc`]: loiter/turn/loop arcs as C⁴ order-9 pieces; radius error
//!   `r θ¹⁰/(10!·4⁵)` per sub-arc of angle θ (1.2e-9 m for r = 50 m, θ = π/4).
//! * [`catalog`]: the example trajectories shipped in `examples/trajectories/`.

mod arc;
pub mod catalog;
mod min_snap;

pub use arc::{ARC_MAX_SWEEP, CircularArc};
pub use min_snap::{MinSnapOptions, Waypoint, min_snap, min_snap_with};

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// Value of the `"format"` field of a trajectory file.
pub const FORMAT: &str = "vtol-fmu/flat-output-trajectory";
/// The file-format version this build writes and reads.
pub const FORMAT_VERSION: u32 = 1;
/// Fewest coefficients per piece (a quartic: the snap is the highest derivative used).
pub const MIN_COEFFICIENTS: usize = 5;
/// Most coefficients per piece (order 15); bounds the work of one evaluation.
pub const MAX_COEFFICIENTS: usize = 16;
/// Relative tolerance of the C⁴ check at the knots: a jump of `p⁽ᵏ⁾` is accepted when it is at
/// most `CONTINUITY_TOLERANCE · (1 + m)`, `m` the larger of the two one-sided values and of the
/// sum of the magnitudes of the terms of the left polynomial (its rounding scale).
pub const CONTINUITY_TOLERANCE: f64 = 1e-6;

const AXIS_NAMES: [&str; 3] = ["x (north)", "y (east)", "z (down)"];

/// Errors of reading, validating and building trajectories. Each message names what is wrong
/// (piece, knot, derivative, axis, waypoint) so that a file can be fixed from it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    /// The text is not valid JSON, not of [`FORMAT`], or does not have the structure of a
    /// trajectory file: the 1-based line and column and what was expected there (a
    /// non-finite number such as `1e999` is "a finite number"). It never quotes the text: a
    /// file that is not a trajectory may be anything the user pointed at by mistake.
    #[error("trajectory file, line {line}, column {column}: expected {expected}")]
    Json {
        /// Line of the error, 1-based.
        line: usize,
        /// Column of the error, 1-based.
        column: usize,
        /// What was expected there.
        expected: String,
    },
    /// `"version"` is not [`FORMAT_VERSION`].
    #[error("trajectory file has version {found}; this build reads version {FORMAT_VERSION}")]
    Version {
        /// The version found.
        found: u32,
    },
    /// No pieces.
    #[error("trajectory has no pieces (at least one is required)")]
    Empty,
    /// A piece duration is not finite and positive.
    #[error("piece {piece}: duration {duration} s must be finite and > 0")]
    Duration {
        /// Index of the piece.
        piece: usize,
        /// The offending duration.
        duration: f64,
    },
    /// A piece has too few or too many coefficients.
    #[error(
        "piece {piece}: {count} coefficients; between {MIN_COEFFICIENTS} and {MAX_COEFFICIENTS} are required"
    )]
    CoefficientCount {
        /// Index of the piece.
        piece: usize,
        /// Number of coefficients found.
        count: usize,
    },
    /// A coefficient is NaN or infinite.
    #[error("piece {piece}: coefficient c{index} of axis {axis} is {value}, not finite", axis = AXIS_NAMES[*.axis])]
    NonFiniteCoefficient {
        /// Index of the piece.
        piece: usize,
        /// Power of τ.
        index: usize,
        /// Axis 0, 1, 2 (x, y, z).
        axis: usize,
        /// The value.
        value: f64,
    },
    /// A scalar field (start time, initial body axis) is invalid.
    #[error("{field} = {value}: {reason}")]
    Field {
        /// Name of the field.
        field: &'static str,
        /// The value as text.
        value: String,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// `p⁽ᵏ⁾` jumps at a knot by more than the tolerance.
    #[error(
        "not C4 at knot {knot} (t = {time} s, between pieces {} and {knot}): p^({derivative}) of axis {axis} jumps by {jump:e} (from {left} to {right}); tolerance {tolerance:e}",
        knot - 1,
        axis = AXIS_NAMES[*.axis]
    )]
    Discontinuity {
        /// Knot index `i` (the start of piece `i`, `i ≥ 1`).
        knot: usize,
        /// Absolute time of the knot, s.
        time: f64,
        /// Derivative order `k` (0 = position, …, 4 = snap).
        derivative: usize,
        /// Axis 0, 1, 2 (x, y, z).
        axis: usize,
        /// Value at the end of piece `i − 1`.
        left: f64,
        /// Value at the start of piece `i`.
        right: f64,
        /// `|right − left|`.
        jump: f64,
        /// The tolerance applied.
        tolerance: f64,
    },
    /// [`concat()`]: consecutive parts do not join C⁴.
    #[error(
        "parts {} and {part} do not join: p^({derivative}) of axis {axis} goes from {left} to {right} (jump {jump:e}, tolerance {tolerance:e})",
        part - 1,
        axis = AXIS_NAMES[*.axis]
    )]
    Join {
        /// Index of the later part.
        part: usize,
        /// Derivative order.
        derivative: usize,
        /// Axis 0, 1, 2.
        axis: usize,
        /// End value of part `part − 1`.
        left: f64,
        /// Start value of part `part`.
        right: f64,
        /// `|right − left|`.
        jump: f64,
        /// The tolerance applied.
        tolerance: f64,
    },
    /// A waypoint handed to [`min_snap`] is invalid or asks for what the chosen order can't do.
    #[error("waypoint {index}: {reason}")]
    Waypoint {
        /// Index of the waypoint.
        index: usize,
        /// What is wrong.
        reason: String,
    },
    /// The minimum-snap problem as posed has no unique solution, or bad options.
    #[error("min-snap: {0}")]
    MinSnap(String),
    /// [`concat()`] of nothing.
    #[error("concat: no parts given")]
    NoParts,
}

/// The flat output and its derivatives at one instant: `p⁽⁰⁾ … p⁽⁴⁾` (position, velocity,
/// acceleration, jerk, snap), world NED, SI. Exactly the input Algorithm 1 of Lu et al. needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatOutput {
    /// `p`, m.
    pub position: Vector3<f64>,
    /// `v = ṗ`, m/s.
    pub velocity: Vector3<f64>,
    /// `v̇ = p̈`, m/s².
    pub acceleration: Vector3<f64>,
    /// `p⁽³⁾`, m/s³.
    pub jerk: Vector3<f64>,
    /// `p⁽⁴⁾`, m/s⁴.
    pub snap: Vector3<f64>,
}

impl FlatOutput {
    /// At rest at `position`: all derivatives zero (hover, where Lu §4.3.2 fixes `z_b^fix`).
    pub fn hover(position: Vector3<f64>) -> Self {
        Self {
            position,
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            jerk: Vector3::zeros(),
            snap: Vector3::zeros(),
        }
    }

    /// Straight-line motion through `position` at constant `velocity` (higher derivatives zero):
    /// the extrapolation used outside a trajectory's time span.
    pub fn constant_velocity(position: Vector3<f64>, velocity: Vector3<f64>) -> Self {
        Self {
            velocity,
            ..Self::hover(position)
        }
    }

    /// `[p⁽⁰⁾, p⁽¹⁾, p⁽²⁾, p⁽³⁾, p⁽⁴⁾]`, for code that loops over the derivative order.
    pub fn derivatives(&self) -> [Vector3<f64>; 5] {
        [
            self.position,
            self.velocity,
            self.acceleration,
            self.jerk,
            self.snap,
        ]
    }

    /// Inverse of [`FlatOutput::derivatives`].
    pub fn from_derivatives(d: [Vector3<f64>; 5]) -> Self {
        Self {
            position: d[0],
            velocity: d[1],
            acceleration: d[2],
            jerk: d[3],
            snap: d[4],
        }
    }

    /// Every component NaN: the value of an evaluation at a NaN time or of an empty trajectory.
    pub fn nan() -> Self {
        let n = Vector3::repeat(f64::NAN);
        Self::from_derivatives([n; 5])
    }

    /// Whether velocity, acceleration, jerk and snap are all within `tolerance` (max norm) of 0.
    pub fn is_at_rest(&self, tolerance: f64) -> bool {
        self.derivatives()[1..]
            .iter()
            .all(|d| d.amax() <= tolerance)
    }
}

/// One polynomial piece `p(τ) = Σ_k c_k τ^k`, `τ ∈ [0, duration]` in local time.
///
/// `coefficients[k]` is `[c_k,x, c_k,y, c_k,z]`. Lu §6.2 uses order 7 (8 coefficients); the
/// builders here also produce order 9 (10 coefficients), which can match `p⁽⁰:⁴⁾` at both ends.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Piece {
    /// Length of the piece, s (> 0).
    pub duration: f64,
    /// Polynomial coefficients in ascending powers of the local time τ, per axis (m/sᵏ).
    pub coefficients: Vec<[f64; 3]>,
}

impl Piece {
    /// A piece from its duration and coefficients (not validated; see [`Trajectory::new`]).
    pub fn new(duration: f64, coefficients: Vec<[f64; 3]>) -> Self {
        Self {
            duration,
            coefficients,
        }
    }

    /// Polynomial order (number of coefficients − 1).
    pub fn order(&self) -> usize {
        self.coefficients.len().saturating_sub(1)
    }

    /// `p⁽⁰:⁴⁾(τ)` of this piece. No clamping to `[0, duration]`, no allocation: one pass of
    /// Horner's scheme that carries all five derivatives (Numerical Recipes' `ddpoly`),
    /// three axes at once.
    #[inline]
    pub fn evaluate(&self, tau: f64) -> FlatOutput {
        let c = &self.coefficients;
        let Some((last, rest)) = c.split_last() else {
            return FlatOutput::hover(Vector3::zeros());
        };
        // d[k][axis] accumulates p^(k)/k!.
        let mut d = [[0.0f64; 3]; 5];
        d[0] = *last;
        for ck in rest.iter().rev() {
            for a in 0..3 {
                d[4][a] = d[4][a] * tau + d[3][a];
                d[3][a] = d[3][a] * tau + d[2][a];
                d[2][a] = d[2][a] * tau + d[1][a];
                d[1][a] = d[1][a] * tau + d[0][a];
                d[0][a] = d[0][a] * tau + ck[a];
            }
        }
        let v = |k: usize, f: f64| Vector3::new(d[k][0] * f, d[k][1] * f, d[k][2] * f);
        FlatOutput {
            position: v(0, 1.0),
            velocity: v(1, 1.0),
            acceleration: v(2, 2.0),
            jerk: v(3, 6.0),
            snap: v(4, 24.0),
        }
    }

    /// `p⁽ᵏ⁾(τ)` for any order `k` (zero beyond the polynomial order), e.g. for continuity
    /// checks above the snap.
    pub fn derivative(&self, tau: f64, k: usize) -> Vector3<f64> {
        let (value, _) = self.derivative_with_scale(tau, k);
        value
    }

    /// `p⁽ᵏ⁾(τ)` and, per axis, `Σ_j |c_j j!/(j−k)! τ^{j−k}|` (the rounding scale).
    fn derivative_with_scale(&self, tau: f64, k: usize) -> (Vector3<f64>, Vector3<f64>) {
        let mut value = Vector3::zeros();
        let mut scale = Vector3::zeros();
        let mut power = 1.0;
        for (j, cj) in self.coefficients.iter().enumerate().skip(k) {
            let f = falling_factorial(j, k) * power;
            for a in 0..3 {
                value[a] += cj[a] * f;
                scale[a] += (cj[a] * f).abs();
            }
            power *= tau;
        }
        (value, scale)
    }

    /// State at the end of the piece, `p⁽⁰:⁴⁾(duration)`.
    pub fn end_state(&self) -> FlatOutput {
        self.evaluate(self.duration)
    }

    /// State at the start, `p⁽⁰:⁴⁾(0)` (read off the coefficients).
    pub fn start_state(&self) -> FlatOutput {
        self.evaluate(0.0)
    }

    /// `∫₀ᵀ ‖p⁽⁴⁾(τ)‖² dτ`, the cost minimised by [`min_snap`] (Lu eq. (48a) with the control
    /// effort replaced by the snap, as in MINCO), computed exactly.
    pub fn snap_cost(&self) -> f64 {
        let c = &self.coefficients;
        let t = self.duration;
        let mut cost = 0.0;
        for (j, cj) in c.iter().enumerate().skip(4) {
            for (k, ck) in c.iter().enumerate().skip(4) {
                let e = (j + k - 7) as i32;
                let w = falling_factorial(j, 4) * falling_factorial(k, 4) * t.powi(e) / e as f64;
                cost += w * (cj[0] * ck[0] + cj[1] * ck[1] + cj[2] * ck[2]);
            }
        }
        cost
    }

    /// The order-9 piece (10 coefficients) of the given duration that starts in state `start`
    /// and ends in state `end`, matching `p⁽⁰:⁴⁾` at both ends (two-point Hermite
    /// interpolation). Joining such pieces at shared states is C⁴ by construction.
    pub fn hermite(duration: f64, start: &FlatOutput, end: &FlatOutput) -> Self {
        min_snap::hermite_piece(duration, &start.derivatives(), &end.derivatives())
    }

    /// At rest at `position` for `duration` (8 coefficients, all but `c_0` zero).
    pub fn hover(position: Vector3<f64>, duration: f64) -> Self {
        constant_velocity(position, Vector3::zeros(), duration)
    }
}

/// A straight-line piece from `start` at constant `velocity` for `duration` s: order 7 with
/// zero coefficients above `c_1` (level cruise of Lu §8.3.1 is such a piece).
pub fn constant_velocity(start: Vector3<f64>, velocity: Vector3<f64>, duration: f64) -> Piece {
    let mut coefficients = vec![[0.0; 3]; 8];
    coefficients[0] = start.into();
    coefficients[1] = velocity.into();
    Piece::new(duration, coefficients)
}

/// `j!/(j−k)!` (0 for `k > j`).
pub(crate) fn falling_factorial(j: usize, k: usize) -> f64 {
    if k > j {
        return 0.0;
    }
    ((j - k + 1)..=j).map(|x| x as f64).product()
}

/// A flat-output trajectory: consecutive polynomial pieces from `start_time`, C⁴ at the knots.
///
/// Construct with [`Trajectory::new`], [`Trajectory::from_json`] or the builders ([`min_snap`],
/// [`concat()`]); they validate. The fields are public for reading and for tools; after editing
/// them call [`Trajectory::validate`]. The serde representation is the file format of the
/// module docs (serde goes through the same validation as [`Trajectory::from_json`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TrajectoryFile", into = "TrajectoryFile")]
pub struct Trajectory {
    /// Absolute time of the start of the first piece, s.
    pub start_time: f64,
    /// The pieces, in order.
    pub pieces: Vec<Piece>,
    /// `z_b^fix` for a start at hover (Lu §4.3.2), world NED; see the module docs.
    pub initial_body_z: Option<[f64; 3]>,
    /// Free text: what the trajectory flies, how it was made.
    pub description: String,
}

/// The on-disk representation (format and version fields included).
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectoryFile {
    /// Checked while parsing, so that a wrong format is reported at its position.
    #[serde(deserialize_with = "format_tag")]
    format: String,
    version: u32,
    #[serde(default)]
    description: String,
    #[serde(default)]
    start_time: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    initial_body_z: Option<[f64; 3]>,
    pieces: Vec<Piece>,
}

/// The `"format"` field: exactly [`FORMAT`]; the error does not quote what was found.
fn format_tag<'de, D: serde::Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    let found = String::deserialize(d)?;
    if found == FORMAT {
        Ok(found)
    } else {
        Err(serde::de::Error::custom(format_args!(
            "expected {FORMAT:?} as the \"format\""
        )))
    }
}

/// A serde_json error as [`TrajectoryError::Json`], with a message that quotes nothing from the
/// text. serde_json's syntax messages are fixed phrases; its data messages quote the offending
/// value or key (`invalid type: string "…", expected f64`, `unknown field `…``), so only
/// their schema part (after the last ", expected ") is kept.
fn json_error(e: &serde_json::Error) -> TrajectoryError {
    let text = e.to_string();
    let message = text
        .rsplit_once(" at line ")
        .map_or(text.as_str(), |(m, _)| m);
    let expected = match e.classify() {
        serde_json::error::Category::Data => {
            if let Some((_, schema)) = message.rsplit_once(", expected ") {
                schema.to_string()
            } else if let Some(field) = message.strip_prefix("missing field ") {
                format!("the field {field}")
            } else if let Some(ours) = message.strip_prefix("expected ") {
                ours.to_string()
            } else {
                format!("a trajectory file of format {FORMAT:?}")
            }
        }
        _ if message == "number out of range" => "a finite number".to_string(),
        _ => match message.strip_prefix("expected ") {
            Some(what) => what.to_string(),
            None => format!("JSON text ({message})"),
        },
    };
    TrajectoryError::Json {
        line: e.line().max(1),
        column: e.column().max(1),
        expected,
    }
}

impl TryFrom<TrajectoryFile> for Trajectory {
    type Error = TrajectoryError;
    fn try_from(f: TrajectoryFile) -> Result<Self, TrajectoryError> {
        if f.version != FORMAT_VERSION {
            return Err(TrajectoryError::Version { found: f.version });
        }
        Trajectory::new(f.start_time, f.pieces, f.initial_body_z, f.description)
    }
}

impl From<Trajectory> for TrajectoryFile {
    fn from(t: Trajectory) -> Self {
        TrajectoryFile {
            format: FORMAT.to_owned(),
            version: FORMAT_VERSION,
            description: t.description,
            start_time: t.start_time,
            initial_body_z: t.initial_body_z,
            pieces: t.pieces,
        }
    }
}

impl Trajectory {
    /// A validated trajectory (see [`Trajectory::validate`] for the checks).
    pub fn new(
        start_time: f64,
        pieces: Vec<Piece>,
        initial_body_z: Option<[f64; 3]>,
        description: impl Into<String>,
    ) -> Result<Self, TrajectoryError> {
        let t = Self {
            start_time,
            pieces,
            initial_body_z,
            description: description.into(),
        };
        t.validate()?;
        Ok(t)
    }

    /// Hover at `position` for `duration` s from `start_time`, with `z_b^fix = initial_body_z`.
    pub fn hover(
        position: Vector3<f64>,
        start_time: f64,
        duration: f64,
        initial_body_z: Option<[f64; 3]>,
        description: impl Into<String>,
    ) -> Result<Self, TrajectoryError> {
        Self::new(
            start_time,
            vec![Piece::hover(position, duration)],
            initial_body_z,
            description,
        )
    }

    /// Checks what a consumer relies on: at least one piece; finite `start_time`; durations
    /// finite and > 0; 5..=16 coefficients per piece, all finite; `initial_body_z` finite and
    /// non-zero; and C⁴ at every knot within [`CONTINUITY_TOLERANCE`] relative. The first
    /// violation found is returned, naming the piece / knot / derivative / axis.
    pub fn validate(&self) -> Result<(), TrajectoryError> {
        if !self.start_time.is_finite() {
            return Err(TrajectoryError::Field {
                field: "start_time",
                value: self.start_time.to_string(),
                reason: "must be finite",
            });
        }
        if let Some(z) = self.initial_body_z {
            if z.iter().any(|x| !x.is_finite()) {
                return Err(TrajectoryError::Field {
                    field: "initial_body_z",
                    value: format!("{z:?}"),
                    reason: "must be finite",
                });
            }
            if Vector3::from(z).norm() < 1e-9 {
                return Err(TrajectoryError::Field {
                    field: "initial_body_z",
                    value: format!("{z:?}"),
                    reason: "must be a non-zero direction",
                });
            }
        }
        if self.pieces.is_empty() {
            return Err(TrajectoryError::Empty);
        }
        for (i, p) in self.pieces.iter().enumerate() {
            if !(p.duration.is_finite() && p.duration > 0.0) {
                return Err(TrajectoryError::Duration {
                    piece: i,
                    duration: p.duration,
                });
            }
            let n = p.coefficients.len();
            if !(MIN_COEFFICIENTS..=MAX_COEFFICIENTS).contains(&n) {
                return Err(TrajectoryError::CoefficientCount { piece: i, count: n });
            }
            for (k, c) in p.coefficients.iter().enumerate() {
                if let Some(axis) = c.iter().position(|x| !x.is_finite()) {
                    return Err(TrajectoryError::NonFiniteCoefficient {
                        piece: i,
                        index: k,
                        axis,
                        value: c[axis],
                    });
                }
            }
        }
        let mut t = self.start_time;
        for (i, w) in self.pieces.windows(2).enumerate() {
            t += w[0].duration;
            if let Some(j) = worst_jump(&w[0], &w[1], 4, true) {
                return Err(TrajectoryError::Discontinuity {
                    knot: i + 1,
                    time: t,
                    derivative: j.derivative,
                    axis: j.axis,
                    left: j.left,
                    right: j.right,
                    jump: j.jump,
                    tolerance: j.tolerance,
                });
            }
        }
        Ok(())
    }

    /// Reads the JSON file format (module docs) and validates it; see [`TrajectoryError`] for
    /// what the errors name.
    pub fn from_json(text: &str) -> Result<Self, TrajectoryError> {
        let file: TrajectoryFile = serde_json::from_str(text).map_err(|e| json_error(&e))?;
        Self::try_from(file)
    }

    /// The JSON file format, one coefficient triple per line (numbers in shortest round-trip
    /// form, so [`Trajectory::from_json`] gives back an identical trajectory).
    pub fn to_json(&self) -> String {
        // `x + 0.0` turns -0.0 into 0.0 (cosmetic; they compare equal).
        let num = |x: f64| serde_json::to_string(&(x + 0.0)).unwrap_or_else(|_| "null".into());
        let triple = |v: &[f64; 3]| format!("[{}, {}, {}]", num(v[0]), num(v[1]), num(v[2]));
        let mut s = String::new();
        s.push_str("{\n");
        let _ = writeln!(s, "  \"format\": {},", serde_json::json!(FORMAT));
        let _ = writeln!(s, "  \"version\": {FORMAT_VERSION},");
        let _ = writeln!(
            s,
            "  \"description\": {},",
            serde_json::Value::String(self.description.clone())
        );
        let _ = writeln!(s, "  \"start_time\": {},", num(self.start_time));
        if let Some(z) = &self.initial_body_z {
            let _ = writeln!(s, "  \"initial_body_z\": {},", triple(z));
        }
        s.push_str("  \"pieces\": [\n");
        for (i, p) in self.pieces.iter().enumerate() {
            let _ = writeln!(
                s,
                "    {{\"duration\": {}, \"coefficients\": [",
                num(p.duration)
            );
            for (k, c) in p.coefficients.iter().enumerate() {
                let sep = if k + 1 < p.coefficients.len() {
                    ","
                } else {
                    ""
                };
                let _ = writeln!(s, "      {}{sep}", triple(c));
            }
            let sep = if i + 1 < self.pieces.len() { "," } else { "" };
            let _ = writeln!(s, "    ]}}{sep}");
        }
        s.push_str("  ]\n}\n");
        s
    }

    /// Total length of the pieces, s.
    pub fn duration(&self) -> f64 {
        self.pieces.iter().map(|p| p.duration).sum()
    }

    /// `start_time` plus the durations, accumulated in order exactly as [`Trajectory::evaluate`]
    /// does (so `evaluate(end_time())` is the end of the last piece, not the extrapolation).
    pub fn end_time(&self) -> f64 {
        self.pieces
            .iter()
            .fold(self.start_time, |t, p| t + p.duration)
    }

    /// Absolute start times of the pieces followed by the end time (`pieces.len() + 1` values).
    pub fn knot_times(&self) -> Vec<f64> {
        let mut t = self.start_time;
        let mut knots = Vec::with_capacity(self.pieces.len() + 1);
        knots.push(t);
        for p in &self.pieces {
            t += p.duration;
            knots.push(t);
        }
        knots
    }

    /// `p⁽⁰:⁴⁾(t)` at absolute time `t`, without allocation.
    ///
    /// Inside `[start_time, end_time]` the piece containing `t` is evaluated (at a knot, the
    /// later piece; at `end_time`, the end of the last piece). Before the start and after the
    /// end: constant-velocity extrapolation of the boundary state (`a = j = s = 0`), which holds
    /// the position when the boundary is at rest (module docs). NaN `t` (or no pieces) gives
    /// [`FlatOutput::nan`]. The piece is found by a linear scan over the durations (about 1 ns
    /// per piece); the evaluation itself is one Horner pass over the coefficients.
    #[inline]
    pub fn evaluate(&self, t: f64) -> FlatOutput {
        if t.is_nan() || self.pieces.is_empty() {
            return FlatOutput::nan();
        }
        if t < self.start_time {
            let s = self.pieces[0].start_state();
            return FlatOutput::constant_velocity(
                s.position + s.velocity * (t - self.start_time),
                s.velocity,
            );
        }
        let mut t0 = self.start_time;
        for p in &self.pieces {
            let t1 = t0 + p.duration;
            if t < t1 {
                return p.evaluate(t - t0);
            }
            t0 = t1;
        }
        // t ≥ end time (t0 now equals end_time()).
        let last = &self.pieces[self.pieces.len() - 1];
        let e = last.end_state();
        if t == t0 {
            return e;
        }
        FlatOutput::constant_velocity(e.position + e.velocity * (t - t0), e.velocity)
    }

    /// `p⁽⁰:⁴⁾` at `start_time` (the first piece at τ = 0).
    pub fn start_state(&self) -> FlatOutput {
        self.pieces
            .first()
            .map_or_else(FlatOutput::nan, Piece::start_state)
    }

    /// `p⁽⁰:⁴⁾` at the end of the last piece.
    pub fn end_state(&self) -> FlatOutput {
        self.pieces
            .last()
            .map_or_else(FlatOutput::nan, Piece::end_state)
    }

    /// `initial_body_z` normalised, or `[1, 0, 0]` (belly toward north, the convention of the
    /// shipped hover starts) when absent.
    pub fn initial_body_z_or_default(&self) -> Vector3<f64> {
        self.initial_body_z
            .map(Vector3::from)
            .and_then(|z| z.try_normalize(1e-12))
            .unwrap_or_else(Vector3::x)
    }

    /// Largest absolute jump of `p⁽ᵏ⁾`, `k = 0..=order`, over all knots and axes (0 for a single
    /// piece). Units mix across `k`; use small `order`s or compare per order.
    pub fn continuity_error(&self, order: usize) -> f64 {
        self.pieces
            .windows(2)
            .filter_map(|w| worst_jump(&w[0], &w[1], order, false))
            .map(|j| j.jump)
            .fold(0.0, f64::max)
    }

    /// `Σ_pieces ∫‖p⁽⁴⁾‖² dt`, the minimum-snap cost (see [`Piece::snap_cost`]).
    pub fn snap_cost(&self) -> f64 {
        self.pieces.iter().map(Piece::snap_cost).sum()
    }
}

struct Jump {
    derivative: usize,
    axis: usize,
    left: f64,
    right: f64,
    jump: f64,
    tolerance: f64,
}

/// The worst jump between the end of `a` and the start of `b` over derivatives `0..=order`.
/// With `only_violations`, only a jump beyond the relative tolerance is returned (the first
/// such, lowest derivative first); otherwise the largest absolute jump.
fn worst_jump(a: &Piece, b: &Piece, order: usize, only_violations: bool) -> Option<Jump> {
    let mut worst: Option<Jump> = None;
    for k in 0..=order {
        let (left, scale) = a.derivative_with_scale(a.duration, k);
        let right = b.derivative(0.0, k);
        for axis in 0..3 {
            let jump = (right[axis] - left[axis]).abs();
            let m = scale[axis].max(left[axis].abs()).max(right[axis].abs());
            let tolerance = CONTINUITY_TOLERANCE * (1.0 + m);
            let j = Jump {
                derivative: k,
                axis,
                left: left[axis],
                right: right[axis],
                jump,
                tolerance,
            };
            if only_violations {
                // NaN jumps (non-finite coefficients) count as violations.
                if jump.is_nan() || jump > tolerance {
                    return Some(j);
                }
            } else if worst.as_ref().is_none_or(|w| jump > w.jump) {
                worst = Some(j);
            }
        }
    }
    worst
}

/// Joins trajectories end to start into one: the pieces of `parts[1]` follow those of
/// `parts[0]`, and so on (the later parts' `start_time`s are ignored). The end state of each
/// part must equal the start state of the next in `p⁽⁰:⁴⁾` within [`CONTINUITY_TOLERANCE`]
/// (the error names the pair, the derivative and the axis). The result keeps the first part's
/// `start_time`, `initial_body_z` and description.
pub fn concat(parts: &[Trajectory]) -> Result<Trajectory, TrajectoryError> {
    let first = parts.first().ok_or(TrajectoryError::NoParts)?;
    for (i, w) in parts.windows(2).enumerate() {
        let (Some(a), Some(b)) = (w[0].pieces.last(), w[1].pieces.first()) else {
            return Err(TrajectoryError::Empty);
        };
        if let Some(j) = worst_jump(a, b, 4, true) {
            return Err(TrajectoryError::Join {
                part: i + 1,
                derivative: j.derivative,
                axis: j.axis,
                left: j.left,
                right: j.right,
                jump: j.jump,
                tolerance: j.tolerance,
            });
        }
    }
    let pieces = parts
        .iter()
        .flat_map(|p| p.pieces.iter().cloned())
        .collect();
    Trajectory::new(
        first.start_time,
        pieces,
        first.initial_body_z,
        first.description.clone(),
    )
}
