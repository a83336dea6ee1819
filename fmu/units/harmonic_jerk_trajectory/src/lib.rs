//! `harmonic_jerk_trajectory`: the bounded-crackle set-point trajectories of Gill & D'Andrea
//! (2020) §3.8, eq. (70) (`vtol_controllers::annular::trajectory`): from `start_position`
//! through up to eight waypoints, each reached at rest by a straight rest-to-rest move whose
//! jerk is a raised-cosine pulse, as fast as the limits along the path allow, then held for
//! its dwell time — or, with `circle_laps > 0`, around a horizontal circle through
//! `start_position` (the §5 circle: radius 10 m at 10 m/s), the arc length following (70).
//!
//! The outputs are algebraic in time (no states, no inputs): position and its first four
//! derivatives. The default is the straight line of the paper's §5: 60 m north at 10 m
//! altitude, reaching 10 m/s at its midpoint (limits 10 m/s, 2.5 m/s², 2.5 m/s³, 12 s).
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–2 | `position_ref[3]` m, NED | output |
//! | 3–5 | `velocity_ref[3]` m/s, NED | output |
//! | 6–8 | `acceleration_ref[3]` m/s², NED | output |
//! | 9–11 | `jerk_ref[3]` m/s³, NED | output |
//! | 12–14 | `snap_ref[3]` m/s⁴, NED | output |
//! | 15 | `duration` s (departure to arrival at the last waypoint) | output |
//! | 20–22 | `start_position[3]` m, NED | parameter |
//! | 23 | `departure_time` s | parameter |
//! | 24 | `max_velocity` m/s | parameter |
//! | 25 | `max_acceleration` m/s² | parameter |
//! | 26 | `max_jerk` m/s³ | parameter |
//! | 30–53 | `waypoint[8,3]` m, NED (row = waypoint) | parameter |
//! | 60–67 | `dwell[8]` s | parameter |
//! | 70 | `waypoint_count` (Integer, 0…8) | parameter |
//! | 71 | `circle_radius` m | parameter |
//! | 72 | `circle_laps` (0: the waypoints) | parameter |

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, integer, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::trajectory::{
    CircleTrajectory, HarmonicJerkTrajectory, MotionLimits, SetPoint, Waypoint,
};
use vtol_models::limits;

pub const POSITION_REF: Vr = 0;
pub const VELOCITY_REF: Vr = 3;
pub const ACCELERATION_REF: Vr = 6;
pub const JERK_REF: Vr = 9;
pub const SNAP_REF: Vr = 12;
pub const DURATION: Vr = 15;
pub const START_POSITION: Vr = 20;
pub const DEPARTURE_TIME: Vr = 23;
pub const MAX_VELOCITY: Vr = 24;
pub const MAX_ACCELERATION: Vr = 25;
pub const MAX_JERK: Vr = 26;
/// `waypoint[j,i]` at `WAYPOINT + 3 (j − 1) + (i − 1)`.
pub const WAYPOINT: Vr = 30;
pub const DWELL: Vr = 60;
/// Integer.
pub const WAYPOINT_COUNT: Vr = 70;
pub const CIRCLE_RADIUS: Vr = 71;
pub const CIRCLE_LAPS: Vr = 72;

/// Capacity of the waypoint list.
pub const MAX_WAYPOINTS: usize = 8;

/// The §5 straight line: start (0, 0, −10) m, one waypoint 60 m north.
pub const DEFAULT_START: [f64; 3] = [0.0, 0.0, -10.0];
pub const DEFAULT_WAYPOINT: [f64; 3] = [60.0, 0.0, -10.0];

const NED: &[&str] = &["north", "east", "down"];

/// The path the set-points follow.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Path {
    Waypoints(HarmonicJerkTrajectory),
    Circle(CircleTrajectory),
}

impl Path {
    fn evaluate(&self, t: f64) -> SetPoint {
        match self {
            Path::Waypoints(w) => w.evaluate(t),
            Path::Circle(c) => c.evaluate(t),
        }
    }

    fn end_time(&self) -> f64 {
        match self {
            Path::Waypoints(w) => w.end_time(),
            Path::Circle(c) => c.end_time(),
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HarmonicJerkUnit {
    path: Path,
    departure_time: f64,
}

impl HarmonicJerkUnit {
    pub fn path(&self) -> &Path {
        &self.path
    }
}

fn finite_positive(name: &str, x: f64, unit: &str) -> Result<(), Error> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Error::new(format!(
            "parameter '{name}' = {x}: must be finite and > 0 ({unit})"
        )))
    }
}

impl Unit for HarmonicJerkUnit {
    fn model_info() -> ModelInfo {
        let lim = MotionLimits::straight_line();
        let mut waypoints = [0.0; 3 * MAX_WAYPOINTS];
        waypoints[..3].copy_from_slice(&DEFAULT_WAYPOINT);
        ModelInfo::new(
            "harmonic_jerk_trajectory",
            "Harmonic-jerk bounded-crackle set-point trajectory through waypoints (Gill & D'Andrea 2020, sec. 3.8, eq. (70)); world NED",
        )
        .var(real("position_ref", POSITION_REF, "m").output().vector(3).components(NED).depends_on([]).describe("Reference position p_ref, world NED"))
        .var(real("velocity_ref", VELOCITY_REF, "m/s").output().vector(3).components(NED).depends_on([]).describe("Reference velocity v_ref, world NED"))
        .var(real("acceleration_ref", ACCELERATION_REF, "m/s2").output().vector(3).components(NED).depends_on([]).describe("Reference acceleration a_ref, world NED"))
        .var(real("jerk_ref", JERK_REF, "m/s3").output().vector(3).components(NED).depends_on([]).describe("Reference jerk, world NED: a raised-cosine pulse along each move, eq. (70)"))
        .var(real("snap_ref", SNAP_REF, "m/s4").output().vector(3).components(NED).depends_on([]).describe("Reference snap (continuous; the crackle is bounded), world NED"))
        .var(real("duration", DURATION, "s").output().depends_on([]).describe("Time from departure_time to the arrival at the last waypoint (dwell not included) or the end of the circle; afterwards that point is held"))
        .var(real("start_position", START_POSITION, "m").parameter().starts(&DEFAULT_START).range(&limits::POSITION).components(NED).describe("Position held until departure_time, world NED (default: 10 m altitude)"))
        .var(real("departure_time", DEPARTURE_TIME, "s").parameter().start(0.0).range(&limits::TIME).describe("Simulation time at which the first move starts"))
        .var(real("max_velocity", MAX_VELOCITY, "m/s").parameter().start(lim.velocity).range(&MotionLimits::VELOCITY).describe("Peak speed along each move (sec. 5: 10 m/s); must be > 0"))
        .var(real("max_acceleration", MAX_ACCELERATION, "m/s2").parameter().start(lim.acceleration).range(&MotionLimits::ACCELERATION).describe("Peak acceleration along each move (not given in the paper: 2.5); must be > 0"))
        .var(real("max_jerk", MAX_JERK, "m/s3").parameter().start(lim.jerk).range(&MotionLimits::JERK).describe("Peak jerk j_max of eq. (70) along each move (not given in the paper: 2.5); must be > 0"))
        .var(real("waypoint", WAYPOINT, "m").parameter().matrix(MAX_WAYPOINTS, 3).starts(&waypoints).range(&limits::POSITION).components(NED).describe("Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows are used (default: 60 m north, the sec. 5 straight line)"))
        .var(real("dwell", DWELL, "s").parameter().vector(MAX_WAYPOINTS).range(&limits::DURATION).describe("Hold time at each waypoint after arriving, s (>= 0)"))
        .var(integer("waypoint_count", WAYPOINT_COUNT, 1).min(0.0).max(MAX_WAYPOINTS as f64).describe("Number of waypoints used, 0..8 (0: hold start_position)"))
        .var(real("circle_radius", CIRCLE_RADIUS, "m").parameter().start(10.0).range(&CircleTrajectory::RADIUS).describe("Radius of the circle flown when circle_laps > 0 (sec. 5: 10 m); must be > 0"))
        .var(real("circle_laps", CIRCLE_LAPS, "1").parameter().start(0.0).min(0.0).max(*CircleTrajectory::LAPS.end()).describe("Laps of a horizontal circle instead of the waypoints: from rest at start_position, centred circle_radius south of it, heading east first (north -> east), the arc length a harmonic-jerk profile (70) within the limits; 0 = fly the waypoints"))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let count = v.integer(WAYPOINT_COUNT);
        if !(0..=MAX_WAYPOINTS as i32).contains(&count) {
            return Err(Error::new(format!(
                "parameter 'waypoint_count' = {count}: must be in 0..={MAX_WAYPOINTS}"
            )));
        }
        let start = Vector3::from(v.array::<3>(START_POSITION));
        if !start.iter().all(|x| x.is_finite()) {
            return Err(Error::new(format!(
                "parameter 'start_position' = {:?}: must be finite",
                start.as_slice()
            )));
        }
        let departure_time = v.real(DEPARTURE_TIME);
        if !departure_time.is_finite() {
            return Err(Error::new(format!(
                "parameter 'departure_time' = {departure_time}: must be finite"
            )));
        }
        let limits = MotionLimits {
            velocity: v.real(MAX_VELOCITY),
            acceleration: v.real(MAX_ACCELERATION),
            jerk: v.real(MAX_JERK),
        };
        finite_positive("max_velocity", limits.velocity, "m/s")?;
        finite_positive("max_acceleration", limits.acceleration, "m/s2")?;
        finite_positive("max_jerk", limits.jerk, "m/s3")?;
        let laps = v.real(CIRCLE_LAPS);
        if !(laps.is_finite() && laps >= 0.0) {
            return Err(Error::new(format!(
                "parameter 'circle_laps' = {laps}: must be finite and >= 0 (0: fly the waypoints)"
            )));
        }
        let library = |e: vtol_controllers::annular::AnnularError| {
            Error::new(format!("trajectory: {}", e.to_string().replace('`', "'")))
        };
        let path = if laps > 0.0 {
            let radius = v.real(CIRCLE_RADIUS);
            finite_positive("circle_radius", radius, "m")?;
            let center = start - Vector3::new(radius, 0.0, 0.0);
            Path::Circle(
                CircleTrajectory::new(center, radius, laps, departure_time, &limits)
                    .map_err(library)?,
            )
        } else {
            let mut waypoints = Vec::with_capacity(count as usize);
            for j in 0..count as Vr {
                let position = Vector3::from(v.array::<3>(WAYPOINT + 3 * j));
                if !position.iter().all(|x| x.is_finite()) {
                    return Err(Error::new(format!(
                        "parameter 'waypoint[{},:]' = {:?}: must be finite",
                        j + 1,
                        position.as_slice()
                    )));
                }
                let dwell = v.real(DWELL + j);
                if !(dwell.is_finite() && dwell >= 0.0) {
                    return Err(Error::new(format!(
                        "parameter 'dwell[{}]' = {dwell}: must be finite and >= 0 (s)",
                        j + 1
                    )));
                }
                waypoints.push(Waypoint { position, dwell });
            }
            Path::Waypoints(
                HarmonicJerkTrajectory::new(departure_time, start, &waypoints, &limits)
                    .map_err(library)?,
            )
        };
        Ok(HarmonicJerkUnit {
            path,
            departure_time,
        })
    }

    fn evaluate(&mut self, time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        let s = self.path.evaluate(time);
        v.set_array(POSITION_REF, s.position.as_slice());
        v.set_array(VELOCITY_REF, s.velocity.as_slice());
        v.set_array(ACCELERATION_REF, s.acceleration.as_slice());
        v.set_array(JERK_REF, s.jerk.as_slice());
        v.set_array(SNAP_REF, s.snap.as_slice());
        v.set_real(DURATION, self.path.end_time() - self.departure_time);
        Ok(())
    }
}

export_fmi2!(HarmonicJerkUnit);
