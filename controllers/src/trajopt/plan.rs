//! The plan format (`examples/plans/<name>.toml`) and the solve of a whole plan: boundary
//! states in order, the segments between them solved one by one as problems (48), joined C⁴.
//!
//! ```toml
//! description = "single window, roll 20°, 8 m/s"
//! initial_body_z = [1.0, 0.0, 0.0]   # z_b^fix at the start (trajectory file field)
//! wind = [0.0, 0.0, 0.0]             # surrogate wind w̄ of the transform, m/s
//! free_points = 2                    # MINCO free points per leg (default 2)
//! samples_per_piece = 16             # quadrature and penalty samples per piece (default 16)
//! initial_speed = 6.0                # speed of the initial guess, m/s (default speed_max/2)
//!
//! [bounds]
//! thrust_accel = [6.0, 16.0]         # a_T range, m/s²
//! angular_velocity_max = 3.49        # bound on ‖ω‖, rad/s
//! speed_max = 12.0                   # bound on ‖v‖, m/s
//! min_specific_force = 0.1           # ε of (50), m/s² (default 0.1)
//!
//! [weights]                          # optional; these are the defaults
//! thrust_accel = 1.0                 # W on a_T²
//! angular_velocity = 30.0            # W on ‖ω‖² (s²: 1 rad/s costs as much as 5.5 m/s² of a_T)
//! time = 10.0                        # ρ
//! penalty = 1e4                      # every bound's penalty weight
//!
//! [start]
//! position = [0.0, 0.0, -50.0]       # at rest (velocity omitted)
//!
//! [[segment]]
//! [segment.end]                      # an SE(3) pose: (63)–(64) give the acceleration
//! position = [20.0, 0.0, -50.0]
//! velocity = [8.0, 0.0, 0.0]
//! angle_of_attack_deg = 30.0
//! bank_deg = 20.0
//!
//! [[segment]]
//! waypoints = [{ position = [30.0, 5.0, -50.0] }]   # optional "time" (s from the plan start)
//! [segment.end]
//! position = [40.0, 0.0, -50.0]
//! time = 12.0                        # optional: fixes the segment's end time
//! ```
//!
//! A segment may instead be a path flown as given, not optimized: a constant-speed level
//! circle (Lu §8.3.2: the loiter circle "is first determined manually", the banked transitions
//! into and out of it are problems (48)) or a straight line at constant velocity (the cruise of
//! §8.3.1 between the transitions). The segment before it has no `[segment.end]`: it ends in
//! the path's first state `p⁽⁰:⁴⁾`, and the segment after starts from the path's last.
//!
//! ```toml
//! [[segment]]
//! [segment.arc]
//! center = [60.0, 50.0, -50.0]       # m (NED); the circle is level
//! radius = 50.0                      # m
//! speed = 12.0                       # m/s
//! start_bearing_deg = 270.0          # where it starts, seen from the centre (from north, clockwise)
//! sweep_deg = 360.0                  # heading change: > 0 turns right, < 0 left
//!
//! [[segment]]
//! [segment.line]
//! start = [40.0, 0.0, -50.0]         # m
//! velocity = [18.0, 0.0, 0.0]        # m/s
//! duration = 6.0                     # s
//! ```
//!
//! A boundary state is one of: at rest (`velocity` omitted or zero); steady straight flight
//! (`velocity` alone: acceleration 0); an SE(3) pose (`velocity` with `angle_of_attack_deg`,
//! optional `bank_deg` and `heading_deg`, see [`super::boundary::pose_rotation`]); or explicit
//! (`velocity` with `acceleration`, optional `jerk`). Jerk and snap are 0 unless given, and every
//! segment end fixes the snap, so segments join C⁴. Unknown keys are errors.

use super::boundary::{pose_rotation, pose_state};
use super::feasibility::{Extremes, check};
use super::lbfgs::LbfgsOptions;
use super::minco::EndCondition;
use super::{
    Bounds, Segment, SegmentLayout, SegmentObjective, SegmentReport, SegmentWaypoint, TrajoptError,
    Weights, field, solve_segment,
};
use crate::flatness::{Flatness, Memory};
use crate::trajectory::{ARC_MAX_SWEEP, CircularArc, FlatOutput, Piece, Trajectory, concat};
use nalgebra::Vector3;
use serde::Deserialize;

/// The plan files (`*.toml`) of `dir`, sorted by name: what `gen_trajectories`, the plan
/// tests and the benchmark iterate over.
pub fn plan_files(dir: &std::path::Path) -> std::io::Result<Vec<std::path::PathBuf>> {
    let mut paths = std::fs::read_dir(dir)?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<Vec<_>, _>>()?;
    paths.retain(|p| p.extension().is_some_and(|x| x == "toml"));
    paths.sort();
    Ok(paths)
}

/// A plan file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// Free text, copied into the trajectory file.
    #[serde(default)]
    pub description: String,
    /// `z_b^fix` at the start.
    #[serde(default = "upright")]
    pub initial_body_z: [f64; 3],
    /// Surrogate wind `w̄`, m/s.
    #[serde(default)]
    pub wind: [f64; 3],
    /// MINCO free points per leg.
    #[serde(default = "default_free_points")]
    pub free_points: usize,
    /// Samples per piece.
    #[serde(default = "default_samples")]
    pub samples_per_piece: usize,
    /// Speed of the initial guess, m/s.
    pub initial_speed: Option<f64>,
    /// `[bounds]`.
    pub bounds: Bounds,
    /// `[weights]` (each optional, defaults of [`Weights::default`]).
    #[serde(default)]
    pub weights: Weights,
    /// The first boundary state.
    pub start: StateSpec,
    /// The segments in order.
    pub segment: Vec<SegmentSpec>,
}

fn upright() -> [f64; 3] {
    [1.0, 0.0, 0.0]
}
fn default_free_points() -> usize {
    2
}
fn default_samples() -> usize {
    16
}
/// A boundary state.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StateSpec {
    /// Position, m (NED).
    pub position: [f64; 3],
    /// Velocity, m/s.
    #[serde(default)]
    pub velocity: [f64; 3],
    /// Angle of attack of an SE(3) pose, degrees.
    pub angle_of_attack_deg: Option<f64>,
    /// Bank of an SE(3) pose, degrees.
    pub bank_deg: Option<f64>,
    /// Heading that fixes "right" of a vertical velocity, degrees from north.
    pub heading_deg: Option<f64>,
    /// Explicit acceleration, m/s².
    pub acceleration: Option<[f64; 3]>,
    /// Explicit jerk, m/s³.
    pub jerk: Option<[f64; 3]>,
    /// Time at this state, s from the plan start.
    pub time: Option<f64>,
}

/// A `[[segment]]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    /// Waypoints.
    #[serde(default)]
    pub waypoints: Vec<WaypointSpec>,
    /// Free points per leg (overrides the plan's).
    pub free_points: Option<usize>,
    /// Speed of the initial guess (overrides the plan's), m/s.
    pub initial_speed: Option<f64>,
    /// The state at the segment's end; omitted before a given path, which gives it.
    pub end: Option<StateSpec>,
    /// A circle flown as given instead of a problem (48).
    pub arc: Option<ArcSpec>,
    /// A straight line flown as given instead of a problem (48).
    pub line: Option<LineSpec>,
}

/// A `[segment.line]`: straight flight at constant velocity.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// First position, m (NED).
    pub start: [f64; 3],
    /// Velocity, m/s.
    pub velocity: [f64; 3],
    /// Duration, s.
    pub duration: f64,
}

/// A path flown as stated, not optimized.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GivenPath {
    /// A level circle at constant speed.
    Arc(CircularArc),
    /// Straight flight at constant velocity from `start` for `duration`.
    Line {
        /// First position, m.
        start: Vector3<f64>,
        /// Velocity, m/s.
        velocity: Vector3<f64>,
        /// Duration, s.
        duration: f64,
    },
}

impl GivenPath {
    /// Duration, s.
    pub fn duration(&self) -> f64 {
        match self {
            Self::Arc(arc) => arc.duration,
            Self::Line { duration, .. } => *duration,
        }
    }

    /// The exact state `p⁽⁰:⁴⁾` at local time `tau`.
    pub fn state(&self, tau: f64) -> FlatOutput {
        match self {
            Self::Arc(arc) => arc.flat_output(tau),
            Self::Line {
                start, velocity, ..
            } => FlatOutput::constant_velocity(start + velocity * tau, *velocity),
        }
    }

    /// The path as polynomial pieces (an arc's are C⁴ order-9 pieces on the exact circle).
    pub fn pieces(&self) -> Vec<Piece> {
        match self {
            Self::Arc(arc) => arc.pieces(ARC_MAX_SWEEP),
            Self::Line { duration, .. } => {
                vec![Piece::hermite(
                    *duration,
                    &self.state(0.0),
                    &self.state(*duration),
                )]
            }
        }
    }
}

impl LineSpec {
    /// The line, or what is wrong with it (`name` for messages).
    pub fn line(&self, name: &str) -> Result<GivenPath, TrajoptError> {
        let all = self
            .start
            .iter()
            .chain(&self.velocity)
            .chain([&self.duration]);
        if !all.into_iter().all(|x| x.is_finite()) || self.duration <= 0.0 {
            return Err(field(
                name,
                "start and velocity must be finite, duration positive",
            ));
        }
        Ok(GivenPath::Line {
            start: self.start.into(),
            velocity: self.velocity.into(),
            duration: self.duration,
        })
    }
}

impl SegmentSpec {
    /// The path flown as given of `segment[k]`, if it is one.
    fn given(&self, k: usize) -> Result<Option<GivenPath>, TrajoptError> {
        match (&self.arc, &self.line) {
            (None, None) => Ok(None),
            (Some(arc), None) => Ok(Some(GivenPath::Arc(arc.arc(&format!("segment[{k}].arc"))?))),
            (None, Some(line)) => Ok(Some(line.line(&format!("segment[{k}].line"))?)),
            (Some(_), Some(_)) => Err(field(
                format!("segment[{k}]"),
                "give either an arc or a line, not both",
            )),
        }
    }
}

/// A `[segment.arc]`: a level circle at constant speed.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArcSpec {
    /// Centre, m (NED).
    pub center: [f64; 3],
    /// Radius, m.
    pub radius: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Bearing of the first point seen from the centre, degrees from north, clockwise.
    pub start_bearing_deg: f64,
    /// Heading change, degrees: positive turns right (clockwise seen from above).
    pub sweep_deg: f64,
}

impl ArcSpec {
    /// The circle, or what is wrong with it (`name` for messages).
    pub fn arc(&self, name: &str) -> Result<CircularArc, TrajoptError> {
        let numbers = [
            self.radius,
            self.speed,
            self.start_bearing_deg,
            self.sweep_deg,
        ];
        if !(self.center.iter().chain(&numbers).all(|x| x.is_finite())) {
            return Err(field(
                name,
                "center, radius, speed and angles must be finite",
            ));
        }
        if self.radius <= 0.0 || self.speed <= 0.0 || self.sweep_deg == 0.0 {
            return Err(field(
                name,
                "radius and speed must be positive and sweep_deg non-zero",
            ));
        }
        let bearing = |deg: f64| Vector3::new(deg.to_radians().cos(), deg.to_radians().sin(), 0.0);
        let rate = self.sweep_deg.signum() * self.speed / self.radius;
        Ok(CircularArc {
            center: self.center.into(),
            radius: self.radius,
            u: bearing(self.start_bearing_deg),
            // Clockwise seen from above (NED: x north, y east) moves toward the bearing + 90°.
            v: bearing(self.start_bearing_deg + 90.0),
            start_angle: 0.0,
            angular_rate: rate,
            duration: self.sweep_deg.to_radians() / rate,
        })
    }
}

/// One part of a plan: a problem (48) with the time it starts at (`None` when not fixed), or
/// a circle flown as given.
#[derive(Clone, Debug)]
pub enum PlanPart {
    /// A problem (48).
    Problem(Box<Segment>, Option<f64>),
    /// A path flown as given.
    Given(GivenPath),
}

/// What became of one `[[segment]]`: its duration and pieces, the solver's report (`None`
/// for a given path) and the dense check of the result.
#[derive(Clone, Debug)]
pub struct PlanSegment {
    /// Duration, s.
    pub duration: f64,
    /// Polynomial pieces.
    pub pieces: usize,
    /// The L-BFGS report of a problem (48); `None` for a given path.
    pub solve: Option<SegmentReport>,
    /// The flatness memory it was solved (a given path: flown) from, so that one problem can
    /// be solved again on its own, as the benchmark does.
    pub memory: Memory,
    /// The 1 ms check.
    pub extremes: Extremes,
}

/// A waypoint.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// Position, m.
    pub position: [f64; 3],
    /// Time, s from the plan start.
    pub time: Option<f64>,
}

/// A solved plan: the joined trajectory and per segment the solver's report and the dense
/// check of its result.
#[derive(Clone, Debug)]
pub struct PlanSolution {
    /// The whole trajectory.
    pub trajectory: Trajectory,
    /// Per segment.
    pub segments: Vec<PlanSegment>,
}

impl Plan {
    /// Parses a plan; errors name the line, column and key.
    pub fn from_toml(text: &str) -> Result<Self, TrajoptError> {
        toml::from_str(text).map_err(|e| field("plan", e.to_string().trim_end().to_string()))
    }

    /// `p⁽⁰:⁴⁾` of a boundary state (`name` for messages).
    pub fn state(
        &self,
        spec: &StateSpec,
        name: &str,
        flatness: &Flatness,
    ) -> Result<FlatOutput, TrajoptError> {
        let all = [
            spec.position,
            spec.velocity,
            spec.acceleration.unwrap_or_default(),
            spec.jerk.unwrap_or_default(),
        ];
        if !all.iter().flatten().all(|x| x.is_finite()) {
            return Err(field(
                name,
                "position, velocity, acceleration and jerk must be finite",
            ));
        }
        let (p, v) = (Vector3::from(spec.position), Vector3::from(spec.velocity));
        let mut state = FlatOutput::constant_velocity(p, v);
        match (spec.angle_of_attack_deg, spec.acceleration) {
            (Some(_), Some(_)) => {
                return Err(field(
                    name,
                    "give either angle_of_attack_deg (an SE(3) pose) or acceleration, not both",
                ));
            }
            (Some(alpha), None) => {
                let angles = [
                    alpha,
                    spec.bank_deg.unwrap_or(0.0),
                    spec.heading_deg.unwrap_or(0.0),
                ];
                if v.norm() == 0.0 || !angles.iter().all(|a| a.is_finite()) {
                    return Err(field(
                        name,
                        "an SE(3) pose needs a non-zero velocity and finite angles",
                    ));
                }
                let r = pose_rotation(
                    &v,
                    alpha.to_radians(),
                    angles[1].to_radians(),
                    angles[2].to_radians(),
                );
                let wind = Vector3::from(self.wind);
                state = pose_state(&p, &v, &r, flatness, &wind, self.bounds.thrust_accel).0;
            }
            (None, Some(a)) => state.acceleration = a.into(),
            (None, None) => {
                if spec.bank_deg.is_some() || spec.heading_deg.is_some() {
                    return Err(field(
                        name,
                        "bank_deg and heading_deg need angle_of_attack_deg",
                    ));
                }
            }
        }
        state.jerk = spec.jerk.unwrap_or_default().into();
        Ok(state)
    }

    /// The segments in order: problems (48) with the time each starts at (`None` when not
    /// fixed; the flatness memory of each is set by [`solve`](Self::solve)), and given paths.
    pub fn segments(&self, flatness: &Flatness) -> Result<Vec<PlanPart>, TrajoptError> {
        if self.segment.is_empty() {
            return Err(field("segment", "a plan needs at least one [[segment]]"));
        }
        let mut start = self.state(&self.start, "start", flatness)?;
        let mut start_time = Some(self.start.time.unwrap_or(0.0));
        let mut out = Vec::with_capacity(self.segment.len());
        for (k, spec) in self.segment.iter().enumerate() {
            if let Some(path) = spec.given(k)? {
                self.check_given(k, spec)?;
                start = path.state(path.duration());
                start_time = start_time.map(|t| t + path.duration());
                out.push(PlanPart::Given(path));
                continue;
            }
            let segment = self.problem(k, spec, start, start_time, flatness)?;
            start = segment.end;
            out.push(PlanPart::Problem(Box::new(segment), start_time));
            start_time = spec.end.and_then(|e| e.time);
        }
        Ok(out)
    }

    /// A given path must not be the first segment or carry problem keys.
    fn check_given(&self, k: usize, spec: &SegmentSpec) -> Result<(), TrajoptError> {
        let name = format!("segment[{k}]");
        if k == 0 {
            return Err(field(
                name,
                "a plan starts with a problem (48) from its start state, not with a given path",
            ));
        }
        if spec.end.is_some()
            || !spec.waypoints.is_empty()
            || spec.free_points.is_some()
            || spec.initial_speed.is_some()
        {
            return Err(field(
                name,
                "an arc or a line takes no end, waypoints, free_points or initial_speed",
            ));
        }
        Ok(())
    }

    /// `segment[k]` as a problem (48) from `start`; its end is its `[segment.end]`, or the
    /// first state of the given path that follows it.
    fn problem(
        &self,
        k: usize,
        spec: &SegmentSpec,
        start: FlatOutput,
        start_time: Option<f64>,
        flatness: &Flatness,
    ) -> Result<Segment, TrajoptError> {
        let name = format!("segment[{k}]");
        let next = match self.segment.get(k + 1) {
            Some(spec) => spec.given(k + 1)?,
            None => None,
        };
        let end = match (&spec.end, next) {
            (Some(end), None) => self.state(end, &format!("{name}.end"), flatness)?,
            (None, Some(path)) => path.state(0.0),
            (None, None) => return Err(field(name, "needs a [segment.end]")),
            (Some(_), Some(_)) => {
                return Err(field(
                    format!("{name}.end"),
                    "must be omitted before an arc or a line: the segment ends in its first state",
                ));
            }
        };
        let relative = |t: Option<f64>, what: &str| -> Result<Option<f64>, TrajoptError> {
            match (t, start_time) {
                (None, _) => Ok(None),
                (Some(t), Some(t0)) => Ok(Some(t - t0)),
                (Some(_), None) => Err(field(
                    format!("{name}.{what}"),
                    "a time needs the segment's start to have one (give the previous end a time)",
                )),
            }
        };
        let waypoints = spec
            .waypoints
            .iter()
            .enumerate()
            .map(|(j, w)| {
                Ok(SegmentWaypoint {
                    position: w.position.into(),
                    time: relative(w.time, &format!("waypoints[{j}].time"))?,
                })
            })
            .collect::<Result<Vec<_>, TrajoptError>>()?;
        Ok(Segment {
            start,
            end,
            ends: (EndCondition::Snap, EndCondition::Snap),
            waypoints,
            duration: relative(spec.end.and_then(|e| e.time), "end.time")?,
            free_points: spec.free_points.unwrap_or(self.free_points),
            bounds: self.bounds,
            weights: self.weights,
            wind: self.wind.into(),
            memory: Memory::hover(self.initial_body_z.into()),
            samples_per_piece: self.samples_per_piece,
            initial_speed: spec
                .initial_speed
                .or(self.initial_speed)
                .unwrap_or(0.5 * self.bounds.speed_max),
        })
    }

    /// Solves every segment in order and joins them. Each segment's flatness memory is the
    /// one the transform has at the end of the previous segment, as in flight.
    pub fn solve(
        &self,
        flatness: &Flatness,
        options: &LbfgsOptions,
    ) -> Result<PlanSolution, TrajoptError> {
        let z = Vector3::from(self.initial_body_z);
        if !(z.iter().all(|x| x.is_finite()) && z.norm() > 0.0) {
            return Err(field("initial_body_z", "must be finite and non-zero"));
        }
        let wind = Vector3::from(self.wind);
        let mut memory = Memory::hover(z.normalize());
        let mut t0 = 0.0;
        let (mut parts, mut segments) = (vec![], vec![]);
        for (k, part) in self.segments(flatness)?.into_iter().enumerate() {
            let solved_from = memory;
            let (trajectory, solve, solved_from) = match part {
                PlanPart::Problem(mut segment, fixed_start) => {
                    if let Some(t) = fixed_start
                        && (t - t0).abs() > 1e-9 * t.abs().max(1.0)
                    {
                        return Err(field(
                            format!("segment[{k}]"),
                            format!(
                                "starts at the fixed time {t} s but the previous segments end at {t0} s"
                            ),
                        ));
                    }
                    segment.memory = memory;
                    let (part, report) = self
                        .solve_problem(k, &mut segment, flatness, options, t0)
                        .map_err(|e| in_segment(k, e))?;
                    // From hover the flight starts with the memory the flatness unit takes
                    // from the whole result; check (and go on) with that one.
                    memory = if from_hover(k, &segment) {
                        flatness.start_memory(&part, &wind)
                    } else {
                        segment.memory
                    };
                    (part, Some(report), segment.memory)
                }
                PlanPart::Given(path) => {
                    let part = Trajectory::new(t0, path.pieces(), Some(self.initial_body_z), "")
                        .map_err(|e| in_segment(k, e.into()))?;
                    (part, None, solved_from)
                }
            };
            let extremes = check(&trajectory, flatness, &wind, &mut memory, &self.bounds)
                .map_err(|e| in_segment(k, e.into()))?;
            t0 = trajectory.end_time();
            segments.push(PlanSegment {
                duration: trajectory.duration(),
                pieces: trajectory.pieces.len(),
                solve,
                extremes,
                memory: solved_from,
            });
            parts.push(trajectory);
        }
        let mut trajectory = concat(&parts)?;
        trajectory.description = self.description.clone();
        trajectory.initial_body_z = Some(self.initial_body_z);
        Ok(PlanSolution {
            trajectory,
            segments,
        })
    }

    /// One problem (48) from `t0`; the first from hover through [`solve_from_hover`].
    fn solve_problem(
        &self,
        k: usize,
        segment: &mut Segment,
        flatness: &Flatness,
        options: &LbfgsOptions,
        t0: f64,
    ) -> Result<(Trajectory, SegmentReport), TrajoptError> {
        let z = Vector3::from(self.initial_body_z).normalize();
        if from_hover(k, segment) {
            solve_from_hover(segment, flatness, options, self, &z)
        } else {
            solve_segment(
                segment,
                flatness,
                options,
                t0,
                Some(self.initial_body_z),
                &self.description,
            )
        }
    }
}

/// Whether `segment` (the `k`-th) is the first and starts at rest, where the flight's memory
/// depends on the result ([`solve_from_hover`]).
fn from_hover(k: usize, segment: &Segment) -> bool {
    k == 0 && segment.start.velocity.norm() == 0.0
}

/// A first segment from hover: the flatness unit starts the flight with the `z_b^fix` of
/// [`Flatness::departure_body_z`] of the trajectory it is given (so that the yaw held at low
/// airspeed is the one taken when the airspeed reaches `v_min`), which depends on the result.
/// Solve from the guess's departure axis, then again from the result's until they agree
/// (at most three solves); leaves the memory used in `segment`.
fn solve_from_hover(
    segment: &mut Segment,
    flatness: &Flatness,
    options: &LbfgsOptions,
    plan: &Plan,
    z: &Vector3<f64>,
) -> Result<(Trajectory, SegmentReport), TrajoptError> {
    let layout = SegmentLayout::new(segment);
    let mut objective = SegmentObjective::new(segment, flatness, &layout)?;
    let x = objective.initial_guess().to_vec();
    let guess = objective.trajectory(&x, 0.0, Some((*z).into()), "")?;
    let mut axis = flatness.departure_body_z(&guess, &segment.wind, z);
    let mut result = None;
    for _ in 0..3 {
        segment.memory = Memory::hover(axis);
        let (part, report) = solve_segment(
            segment,
            flatness,
            options,
            0.0,
            Some(plan.initial_body_z),
            &plan.description,
        )?;
        let next = flatness.departure_body_z(&part, &segment.wind, z);
        let settled = (next - axis).amax() < 1e-9;
        result = Some((part, report));
        if settled {
            break;
        }
        axis = next;
    }
    Ok(result.expect("at least one solve"))
}

fn in_segment(k: usize, e: TrajoptError) -> TrajoptError {
    match e {
        TrajoptError::Field { field, reason } => TrajoptError::Field {
            field: format!("segment[{k}].{field}"),
            reason,
        },
        other => TrajoptError::Field {
            field: format!("segment[{k}]"),
            reason: other.to_string(),
        },
    }
}
