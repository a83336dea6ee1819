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
use crate::trajectory::{FlatOutput, Trajectory, concat};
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
    /// The state at the segment's end.
    pub end: StateSpec,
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
    pub segments: Vec<(SegmentReport, Extremes)>,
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

    /// The segments as problems (48), with the time each starts at (`None` when not fixed);
    /// the flatness memory of each is set by [`solve`](Self::solve).
    pub fn segments(
        &self,
        flatness: &Flatness,
    ) -> Result<Vec<(Segment, Option<f64>)>, TrajoptError> {
        if self.segment.is_empty() {
            return Err(field("segment", "a plan needs at least one [[segment]]"));
        }
        let mut start = self.state(&self.start, "start", flatness)?;
        let mut start_time = Some(self.start.time.unwrap_or(0.0));
        let mut out = Vec::with_capacity(self.segment.len());
        for (k, spec) in self.segment.iter().enumerate() {
            let name = format!("segment[{k}]");
            let end = self.state(&spec.end, &format!("{name}.end"), flatness)?;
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
            let duration = relative(spec.end.time, "end.time")?;
            let segment = Segment {
                start,
                end,
                ends: (EndCondition::Snap, EndCondition::Snap),
                waypoints,
                duration,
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
            };
            out.push((segment, start_time));
            start = end;
            start_time = spec.end.time;
        }
        Ok(out)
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
        for (k, (mut segment, fixed_start)) in self.segments(flatness)?.into_iter().enumerate() {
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
            let (part, report) = if k == 0 && segment.start.velocity.norm() == 0.0 {
                solve_from_hover(&mut segment, flatness, options, self, &z.normalize())
            } else {
                solve_segment(
                    &segment,
                    flatness,
                    options,
                    t0,
                    Some(self.initial_body_z),
                    &self.description,
                )
            }
            .map_err(|e| in_segment(k, e))?;
            memory = segment.memory;
            let extremes = check(&part, flatness, &wind, &mut memory, &segment.bounds)
                .map_err(|e| in_segment(k, e.into()))?;
            t0 = part.end_time();
            parts.push(part);
            segments.push((report, extremes));
        }
        let mut trajectory = concat(&parts)?;
        trajectory.description = self.description.clone();
        trajectory.initial_body_z = Some(self.initial_body_z);
        Ok(PlanSolution {
            trajectory,
            segments,
        })
    }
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
