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

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::trajectory::{
    CircleTrajectory, HarmonicJerkTrajectory, MotionLimits, SetPoint, Waypoint,
};

/// Capacity of the waypoint list.
pub const MAX_WAYPOINTS: usize = 8;

/// The §5 straight line: start (0, 0, −10) m, one waypoint 60 m north.
pub const DEFAULT_START: [f64; 3] = [0.0, 0.0, -10.0];
pub const DEFAULT_WAYPOINT: [f64; 3] = [60.0, 0.0, -10.0];

/// The unit's variables, one declaration each; value references follow the order. The motion
/// limits' defaults are `MotionLimits::straight_line()`, set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use super::{DEFAULT_START, DEFAULT_WAYPOINT, MAX_WAYPOINTS};
    use fmu_export::declare::{Var, integer, real};
    use vtol_controllers::annular::trajectory::{CircleTrajectory, MotionLimits};
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    /// The waypoint table's start: `DEFAULT_WAYPOINT` first, the other rows zero.
    const WAYPOINT_STARTS: [f64; 3 * MAX_WAYPOINTS] = {
        let mut w = [0.0; 3 * MAX_WAYPOINTS];
        let mut i = 0;
        while i < 3 {
            w[i] = DEFAULT_WAYPOINT[i];
            i += 1;
        }
        w
    };

    /// Reference position p_ref, world NED
    pub const POSITION_REF: Var = real("position_ref", "m")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference velocity v_ref, world NED
    pub const VELOCITY_REF: Var = real("velocity_ref", "m/s")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference acceleration a_ref, world NED
    pub const ACCELERATION_REF: Var = real("acceleration_ref", "m/s2")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference jerk, world NED: a raised-cosine pulse along each move, eq. (70)
    pub const JERK_REF: Var = real("jerk_ref", "m/s3")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Reference snap (continuous; the crackle is bounded), world NED
    pub const SNAP_REF: Var = real("snap_ref", "m/s4")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[]);
    /// Time from departure_time to the arrival at the last waypoint (dwell not included) or the
    /// end of the circle; afterwards that point is held
    pub const DURATION: Var = real("duration", "s").output().depends_on(&[]);
    /// Position held until departure_time, world NED (default: 10 m altitude)
    #[vr(20)]
    pub const START_POSITION: Var = real("start_position", "m")
        .parameter()
        .starts(&DEFAULT_START)
        .range(&limits::POSITION)
        .components(NED);
    /// Simulation time at which the first move starts
    pub const DEPARTURE_TIME: Var = real("departure_time", "s")
        .parameter()
        .start(0.0)
        .range(&limits::TIME);
    /// Peak speed along each move (sec. 5: 10 m/s); must be > 0
    pub const MAX_VELOCITY: Var = real("max_velocity", "m/s")
        .parameter()
        .range(&MotionLimits::VELOCITY);
    /// Peak acceleration along each move (not given in the paper: 2.5); must be > 0
    pub const MAX_ACCELERATION: Var = real("max_acceleration", "m/s2")
        .parameter()
        .range(&MotionLimits::ACCELERATION);
    /// Peak jerk j_max of eq. (70) along each move (not given in the paper: 2.5); must be > 0
    pub const MAX_JERK: Var = real("max_jerk", "m/s3")
        .parameter()
        .range(&MotionLimits::JERK);
    /// Waypoints in order, world NED, row j = waypoint j; only the first waypoint_count rows
    /// are used (default: 60 m north, the sec. 5 straight line)
    #[vr(30)]
    pub const WAYPOINT: Var = real("waypoint", "m")
        .parameter()
        .matrix(MAX_WAYPOINTS as u32, 3)
        .starts(&WAYPOINT_STARTS)
        .range(&limits::POSITION)
        .components(NED);
    /// Hold time at each waypoint after arriving, s (>= 0)
    #[vr(60)]
    pub const DWELL: Var = real("dwell", "s")
        .parameter()
        .vector(MAX_WAYPOINTS as u32)
        .range(&limits::DURATION);
    /// Number of waypoints used, 0..8 (0: hold start_position)
    #[vr(70)]
    pub const WAYPOINT_COUNT: Var = integer("waypoint_count", 1)
        .min(0.0)
        .max(MAX_WAYPOINTS as f64);
    /// Radius of the circle flown when circle_laps > 0 (sec. 5: 10 m); must be > 0
    pub const CIRCLE_RADIUS: Var = real("circle_radius", "m")
        .parameter()
        .start(10.0)
        .range(&CircleTrajectory::RADIUS);
    /// Laps of a horizontal circle instead of the waypoints: from rest at start_position,
    /// centred circle_radius south of it, heading east first (north -> east), the arc length a
    /// harmonic-jerk profile (70) within the limits; 0 = fly the waypoints
    pub const CIRCLE_LAPS: Var = real("circle_laps", "1")
        .parameter()
        .start(0.0)
        .min(0.0)
        .max(*CircleTrajectory::LAPS.end());
}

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
        ModelInfo::new(
            "harmonic_jerk_trajectory",
            "Harmonic-jerk bounded-crackle set-point trajectory through waypoints (Gill & D'Andrea 2020, sec. 3.8, eq. (70)); world NED",
        )
        .vars(VARIABLES)
        .set_start(MAX_VELOCITY, lim.velocity)
        .set_start(MAX_ACCELERATION, lim.acceleration)
        .set_start(MAX_JERK, lim.jerk)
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
                let position = Vector3::from(v.array::<3>(WAYPOINT.row(j)));
                if !position.iter().all(|x| x.is_finite()) {
                    return Err(Error::new(format!(
                        "parameter 'waypoint[{},:]' = {:?}: must be finite",
                        j + 1,
                        position.as_slice()
                    )));
                }
                let dwell = v.real(DWELL.at_index(j));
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
