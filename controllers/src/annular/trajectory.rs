//! Bounded-crackle set-point trajectories: the harmonic-jerk model (70) (Gill & D'Andrea §3.8,
//! after Fang et al. 2019, their ref. \[81\]).
//!
//! One rest-to-rest move has seven phases `[t₀,t₁] … [t₆,t₇]`. The jerk is a raised-cosine
//! pulse of peak `j_max` and duration `T_j` in phases 1 and 7, the negative pulse in phases 3
//! and 5, and zero in phases 2 (constant acceleration), 4 (cruise) and 6 (constant
//! deceleration), eq. (70):
//!
//! ```text
//! j(t) = ± j_max (1 − cos(2π (t − t_i)/T_j)) / 2 .
//! ```
//!
//! Jerk and snap are continuous (the pulse starts and ends with zero value and slope), the
//! crackle `p⁽⁵⁾ = ± j_max (2π²/T_j²) cos(2π(t − t_i)/T_j)` jumps at the pulse ends but is
//! bounded by `2π² j_max / T_j²` ([`HarmonicJerkProfile::crackle_bound`]) — the property the
//! paper wants, as the motor current follows the crackle.
//!
//! Phase lengths (symmetric acceleration and deceleration): `t₁ − t₀ = t₃ − t₂ = t₅ − t₄ =
//! t₇ − t₆ = T_j`, `t₂ − t₁ = t₆ − t₅ = T_a`, `t₄ − t₃ = T_v`. Each pulse changes the
//! acceleration by `a_p = j_max T_j / 2`, the peak velocity is `v_p = a_p (T_j + T_a)` and the
//! distance `d = v_p (2T_j + T_a + T_v)`. "These parameters are selected so that a desired
//! position set-point is achieved": [`HarmonicJerkProfile::from_timing`] takes the durations and
//! solves for `j_max`; [`HarmonicJerkProfile::from_limits`] picks the fastest profile within
//! velocity, acceleration and jerk limits (the S-curve design of Fang et al.).
//!
//! A 3-D move ([`HarmonicJerkMove`]) runs the profile along the straight line from start to
//! target, so each axis follows (70) with its own `j_max` (the profile's times the direction
//! cosine) and reaches its set-point at the same instant: the straight-line flights of the
//! paper's §5 (60 m, 10 m/s). Limits therefore apply along the path. A
//! [`HarmonicJerkTrajectory`] chains moves with dwell times.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{AnnularError, check_param, check_range, check_scalar, check_vec3, invalid_parameter};
use vtol_models::limits::Range;

/// Position and its first five derivatives at one instant (world NED for 3-D moves).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SetPoint {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
    pub jerk: Vector3<f64>,
    pub snap: Vector3<f64>,
    /// p⁽⁵⁾, bounded by the move's [`HarmonicJerkProfile::crackle_bound`].
    pub crackle: Vector3<f64>,
}

impl SetPoint {
    /// At rest at `position`.
    pub fn rest(position: Vector3<f64>) -> Self {
        let z = Vector3::zeros();
        Self {
            position,
            velocity: z,
            acceleration: z,
            jerk: z,
            snap: z,
            crackle: z,
        }
    }
}

/// Derivatives 0…5 of the 1-D path coordinate `s`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PathState {
    pub s: [f64; 6],
}

/// Kinematic limits along the path for [`HarmonicJerkProfile::from_limits`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionLimits {
    /// Peak speed, m/s.
    pub velocity: f64,
    /// Peak acceleration, m/s².
    pub acceleration: f64,
    /// Peak jerk `j_max` of (70), m/s³.
    pub jerk: f64,
}

impl MotionLimits {
    /// For the straight line of the paper's §5: top speed 10 m/s; acceleration 2.5 m/s² and
    /// jerk 2.5 m/s³ (the paper gives neither). With them `T_j = T_a = 2 s` and the 60 m line
    /// is exactly long enough to reach 10 m/s, at its midpoint, in 12 s.
    pub fn straight_line() -> Self {
        Self {
            velocity: 10.0,
            acceleration: 2.5,
            jerk: 2.5,
        }
    }

    /// Range of `velocity`, m/s (> 0).
    pub const VELOCITY: Range = 1e-3..=1e4;
    /// Range of `acceleration`, m/s² (> 0).
    pub const ACCELERATION: Range = 1e-3..=1e4;
    /// Range of `jerk`, m/s³ (> 0).
    pub const JERK: Range = 1e-3..=1e6;

    fn validate(&self) -> Result<(), AnnularError> {
        check_range("limits.velocity", self.velocity, &Self::VELOCITY)?;
        check_range(
            "limits.acceleration",
            self.acceleration,
            &Self::ACCELERATION,
        )?;
        check_range("limits.jerk", self.jerk, &Self::JERK)
    }
}

/// One rest-to-rest harmonic-jerk profile of the path coordinate `s` (eq. (70)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HarmonicJerkProfile {
    /// Signed distance `s(t₇) − s(t₀)`, m.
    distance: f64,
    /// Signed peak jerk `j_max` (same sign as `distance`), m/s³.
    jerk_peak: f64,
    /// Jerk-pulse duration `T_j`, s (0 only for a zero move).
    t_jerk: f64,
    /// Constant-acceleration duration `T_a = t₂ − t₁ = t₆ − t₅`, s.
    t_accel: f64,
    /// Cruise duration `T_v = t₄ − t₃`, s.
    t_cruise: f64,
    /// Path state at the seven phase starts t₀…t₆, precomputed ([s, ṡ, s̈] exact at each).
    knots: [[f64; 3]; 7],
}

/// Jerk sign of each phase (70).
const PHASE_SIGN: [f64; 7] = [1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0];

impl HarmonicJerkProfile {
    /// The profile with the given phase durations covering `distance`: `j_max =
    /// 2d / (T_j (T_j + T_a)(2T_j + T_a + T_v))`. `t_jerk > 0`, the others ≥ 0.
    pub fn from_timing(
        distance: f64,
        t_jerk: f64,
        t_accel: f64,
        t_cruise: f64,
    ) -> Result<Self, AnnularError> {
        check_scalar("distance", distance)?;
        check_param("t_jerk", t_jerk, true)?;
        check_param("t_accel", t_accel, false)?;
        check_param("t_cruise", t_cruise, false)?;
        let jerk_peak =
            2.0 * distance / (t_jerk * (t_jerk + t_accel) * (2.0 * t_jerk + t_accel + t_cruise));
        Ok(Self::build(distance, jerk_peak, t_jerk, t_accel, t_cruise))
    }

    /// The fastest profile of this shape within `limits` (peak speed, acceleration and jerk
    /// along the path). Cases, for `d = |distance|`, `J = j_max`:
    /// * `a_max` is reached if `v_max ≥ 2 a_max²/J`: `T_j = 2a_max/J`,
    ///   `T_a = v_max/a_max − T_j`; else `a_p = √(v_max J/2)`, `T_j = 2a_p/J`, `T_a = 0`.
    /// * `v_max` is reached if `d ≥ v_max (2T_j + T_a)`: `T_v = d/v_max − (2T_j + T_a)`.
    /// * otherwise `T_v = 0` and the peak speed drops: with `a_max` still reached,
    ///   `v_p = a_max (√(T_j² + 4d/a_max) − T_j)/2` (`T_a = v_p/a_max − T_j ≥ 0`), else
    ///   `a_p = (d J²/8)^{1/3}`, `T_j = 2a_p/J`, `T_a = 0`.
    pub fn from_limits(distance: f64, limits: &MotionLimits) -> Result<Self, AnnularError> {
        check_scalar("distance", distance)?;
        limits.validate()?;
        let d = distance.abs();
        if d == 0.0 {
            return Ok(Self::build(0.0, 0.0, 0.0, 0.0, 0.0));
        }
        let (vm, am, jm) = (limits.velocity, limits.acceleration, limits.jerk);
        let sign = distance.signum();
        // Acceleration phase reaching v_max.
        let (mut a_p, mut t_j) = (am, 2.0 * am / jm);
        if vm < a_p * t_j {
            a_p = (vm * jm / 2.0).sqrt();
            t_j = 2.0 * a_p / jm;
        }
        let t_a = (vm / a_p - t_j).max(0.0);
        let d_min = vm * (2.0 * t_j + t_a);
        if d >= d_min {
            let t_v = d / vm - (2.0 * t_j + t_a);
            return Ok(Self::build(distance, sign * jm, t_j, t_a, t_v.max(0.0)));
        }
        // Too short to reach v_max.
        let t_j_a = 2.0 * am / jm;
        let v_p = am * ((t_j_a * t_j_a + 4.0 * d / am).sqrt() - t_j_a) / 2.0;
        if v_p >= am * t_j_a {
            let t_a = (v_p / am - t_j_a).max(0.0);
            // j_max from the timing so that the distance is met exactly despite rounding.
            return Self::from_timing(distance, t_j_a, t_a, 0.0);
        }
        let a_p = (d * jm * jm / 8.0).cbrt();
        Self::from_timing(distance, 2.0 * a_p / jm, 0.0, 0.0)
    }

    fn build(distance: f64, jerk_peak: f64, t_jerk: f64, t_accel: f64, t_cruise: f64) -> Self {
        let mut p = Self {
            distance,
            jerk_peak,
            t_jerk,
            t_accel,
            t_cruise,
            knots: [[0.0; 3]; 7],
        };
        let mut state = [0.0; 3];
        for phase in 0..7 {
            p.knots[phase] = state;
            let d = p.phase_durations()[phase];
            let e = p.in_phase(phase, state, d);
            state = [e.s[0], e.s[1], e.s[2]];
        }
        p
    }

    /// Signed distance `s(t₇) − s(t₀)`, m.
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// Signed peak jerk `j_max` of (70), m/s³.
    pub fn jerk_peak(&self) -> f64 {
        self.jerk_peak
    }

    /// Jerk-pulse duration `T_j`, s.
    pub fn t_jerk(&self) -> f64 {
        self.t_jerk
    }

    /// Constant-acceleration duration `T_a`, s.
    pub fn t_accel(&self) -> f64 {
        self.t_accel
    }

    /// Cruise duration `T_v`, s.
    pub fn t_cruise(&self) -> f64 {
        self.t_cruise
    }

    /// Durations of the seven phases.
    pub fn phase_durations(&self) -> [f64; 7] {
        let (j, a, v) = (self.t_jerk, self.t_accel, self.t_cruise);
        [j, a, j, v, j, a, j]
    }

    /// `t₇ − t₀ = 4T_j + 2T_a + T_v`, s.
    pub fn duration(&self) -> f64 {
        4.0 * self.t_jerk + 2.0 * self.t_accel + self.t_cruise
    }

    /// Peak acceleration `a_p = j_max T_j / 2` (signed).
    pub fn peak_acceleration(&self) -> f64 {
        0.5 * self.jerk_peak * self.t_jerk
    }

    /// Peak velocity `v_p = a_p (T_j + T_a)` (signed).
    pub fn peak_velocity(&self) -> f64 {
        self.peak_acceleration() * (self.t_jerk + self.t_accel)
    }

    /// Bound on |crackle|: `2π² |j_max| / T_j²` (0 for a zero move).
    pub fn crackle_bound(&self) -> f64 {
        if self.t_jerk > 0.0 {
            2.0 * PI * PI * self.jerk_peak.abs() / (self.t_jerk * self.t_jerk)
        } else {
            0.0
        }
    }

    /// State `τ` seconds into `phase`, from the state `[s, ṡ, s̈]` at its start (closed form
    /// integration of (70)).
    fn in_phase(&self, phase: usize, start: [f64; 3], tau: f64) -> PathState {
        let [s0, v0, a0] = start;
        let sigma = PHASE_SIGN[phase];
        let mut s = [
            s0 + v0 * tau + 0.5 * a0 * tau * tau,
            v0 + a0 * tau,
            a0,
            0.0,
            0.0,
            0.0,
        ];
        if sigma != 0.0 {
            let w = 2.0 * PI / self.t_jerk;
            let (sn, cs) = (w * tau).sin_cos();
            let h = 0.5 * sigma * self.jerk_peak;
            // Integrals of h (1 − cos wτ) from 0: jerk, acceleration, velocity, position.
            s[5] = h * w * w * cs;
            s[4] = h * w * sn;
            s[3] = h * (1.0 - cs);
            s[2] += h * (tau - sn / w);
            s[1] += h * (0.5 * tau * tau - (1.0 - cs) / (w * w));
            s[0] += h * (tau * tau * tau / 6.0 - (tau - sn / w) / (w * w));
        }
        PathState { s }
    }

    /// Path state at time `t` after the start; at rest at 0 before, at `distance` after.
    pub fn evaluate(&self, t: f64) -> PathState {
        if t.is_nan() || t <= 0.0 || self.t_jerk == 0.0 {
            return PathState::default();
        }
        let mut end = PathState::default();
        end.s[0] = self.distance;
        if t >= self.duration() {
            return end;
        }
        let mut t0 = 0.0;
        for (phase, d) in self.phase_durations().into_iter().enumerate() {
            if t < t0 + d {
                return self.in_phase(phase, self.knots[phase], t - t0);
            }
            t0 += d;
        }
        // Rounding of the phase sum: t within an ulp of the end.
        end
    }
}

/// A straight rest-to-rest move from `from` to `to` starting at `start_time`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HarmonicJerkMove {
    start_time: f64,
    from: Vector3<f64>,
    to: Vector3<f64>,
    /// Profile along the unit direction `(to − from)/‖to − from‖`.
    profile: HarmonicJerkProfile,
}

impl HarmonicJerkMove {
    /// The fastest move within `limits` (along the path).
    pub fn from_limits(
        start_time: f64,
        from: Vector3<f64>,
        to: Vector3<f64>,
        limits: &MotionLimits,
    ) -> Result<Self, AnnularError> {
        check_scalar("start_time", start_time)?;
        check_vec3("from", &from)?;
        check_vec3("to", &to)?;
        let profile = HarmonicJerkProfile::from_limits((to - from).norm(), limits)?;
        Ok(Self {
            start_time,
            from,
            to,
            profile,
        })
    }

    /// The move with the given phase durations (see [`HarmonicJerkProfile::from_timing`]).
    pub fn from_timing(
        start_time: f64,
        from: Vector3<f64>,
        to: Vector3<f64>,
        t_jerk: f64,
        t_accel: f64,
        t_cruise: f64,
    ) -> Result<Self, AnnularError> {
        check_scalar("start_time", start_time)?;
        check_vec3("from", &from)?;
        check_vec3("to", &to)?;
        let profile =
            HarmonicJerkProfile::from_timing((to - from).norm(), t_jerk, t_accel, t_cruise)?;
        Ok(Self {
            start_time,
            from,
            to,
            profile,
        })
    }

    /// Start time `t₀`, s.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// Start position, m.
    pub fn from(&self) -> Vector3<f64> {
        self.from
    }

    /// Target position, m.
    pub fn to(&self) -> Vector3<f64> {
        self.to
    }

    /// The 1-D profile along the line.
    pub fn profile(&self) -> &HarmonicJerkProfile {
        &self.profile
    }

    /// Time at which the target is reached, `t₇`.
    pub fn end_time(&self) -> f64 {
        self.start_time + self.profile.duration()
    }

    /// Set-point at time `t` (holds `from` before the start and `to` after the end).
    pub fn evaluate(&self, t: f64) -> SetPoint {
        let delta = self.to - self.from;
        let len = delta.norm();
        if len == 0.0 || t <= self.start_time {
            return SetPoint::rest(self.from);
        }
        if t >= self.end_time() {
            return SetPoint::rest(self.to);
        }
        let u = delta / len;
        let ps = self.profile.evaluate(t - self.start_time);
        SetPoint {
            position: self.from + u * ps.s[0],
            velocity: u * ps.s[1],
            acceleration: u * ps.s[2],
            jerk: u * ps.s[3],
            snap: u * ps.s[4],
            crackle: u * ps.s[5],
        }
    }
}

/// A waypoint of a [`HarmonicJerkTrajectory`]: reach `position` at rest, then wait `dwell`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    pub position: Vector3<f64>,
    /// Hold time at the waypoint after arriving, s.
    pub dwell: f64,
}

/// A chain of rest-to-rest harmonic-jerk moves (the paper's set-point trajectories, e.g. the
/// 60 m straight line and back of §5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HarmonicJerkTrajectory {
    start: Vector3<f64>,
    start_time: f64,
    moves: Vec<HarmonicJerkMove>,
}

impl HarmonicJerkTrajectory {
    /// From `start` at `start_time` through `waypoints` in order, each move as fast as
    /// `limits` allow.
    pub fn new(
        start_time: f64,
        start: Vector3<f64>,
        waypoints: &[Waypoint],
        limits: &MotionLimits,
    ) -> Result<Self, AnnularError> {
        check_scalar("start_time", start_time)?;
        check_vec3("start", &start)?;
        limits.validate()?;
        let mut moves = Vec::with_capacity(waypoints.len());
        let (mut t, mut p) = (start_time, start);
        for w in waypoints {
            check_vec3("waypoint.position", &w.position)?;
            if !(w.dwell.is_finite() && w.dwell >= 0.0) {
                return Err(invalid_parameter(
                    "waypoint.dwell",
                    w.dwell,
                    "must be finite and >= 0 s",
                ));
            }
            let m = HarmonicJerkMove::from_limits(t, p, w.position, limits)?;
            t = m.end_time() + w.dwell;
            p = w.position;
            moves.push(m);
        }
        Ok(Self {
            start,
            start_time,
            moves,
        })
    }

    pub fn moves(&self) -> &[HarmonicJerkMove] {
        &self.moves
    }

    /// Arrival time at the last waypoint (without its dwell).
    pub fn end_time(&self) -> f64 {
        self.moves
            .last()
            .map_or(self.start_time, HarmonicJerkMove::end_time)
    }

    /// Largest crackle bound of the moves.
    pub fn crackle_bound(&self) -> f64 {
        self.moves
            .iter()
            .map(|m| m.profile.crackle_bound())
            .fold(0.0, f64::max)
    }

    /// Set-point at time `t`: the active move, else rest at the last waypoint reached.
    pub fn evaluate(&self, t: f64) -> SetPoint {
        let mut rest = self.start;
        for m in &self.moves {
            if t < m.start_time {
                return SetPoint::rest(rest);
            }
            if t < m.end_time() {
                return m.evaluate(t);
            }
            rest = m.to;
        }
        SetPoint::rest(rest)
    }
}

/// A horizontal circle flown at constant speed, entered from rest and left to rest: the arc
/// length `s(t)` is a harmonic-jerk profile (70) ([`HarmonicJerkProfile::from_limits`]) —
/// bounded crackle along the path, accelerating to `limits.velocity`, cruising, stopping —
/// and the position `c + R (cos θ, sin θ, 0)`, `θ = s/R` (north → east), evaluated
/// analytically with its derivatives up to the snap (the crackle is left 0; nothing uses it).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CircleTrajectory {
    center: Vector3<f64>,
    radius: f64,
    start_time: f64,
    profile: HarmonicJerkProfile,
}

impl CircleTrajectory {
    /// Range of `radius`, m (> 0).
    pub const RADIUS: Range = 1e-3..=1e6;
    /// Range of `laps` (> 0; the `harmonic_jerk_trajectory` unit's 0 means "no circle").
    pub const LAPS: Range = f64::MIN_POSITIVE..=1e4;

    /// `laps` laps (arc length `2π R laps`) of radius `radius` about `center`, starting at
    /// rest at `center + (R, 0, 0)` at `start_time`.
    pub fn new(
        center: Vector3<f64>,
        radius: f64,
        laps: f64,
        start_time: f64,
        limits: &MotionLimits,
    ) -> Result<Self, AnnularError> {
        check_vec3("center", &center)?;
        check_range("radius", radius, &Self::RADIUS)?;
        check_range("laps", laps, &Self::LAPS)?;
        check_scalar("start_time", start_time)?;
        let profile = HarmonicJerkProfile::from_limits(TAU * radius * laps, limits)?;
        Ok(Self {
            center,
            radius,
            start_time,
            profile,
        })
    }

    pub fn profile(&self) -> &HarmonicJerkProfile {
        &self.profile
    }

    /// End of the move, s.
    pub fn end_time(&self) -> f64 {
        self.start_time + self.profile.duration()
    }

    /// Set-point at `t`.
    pub fn evaluate(&self, t: f64) -> SetPoint {
        let ps = self.profile.evaluate(t - self.start_time);
        let [s, v, a, j, snap, _] = ps.s;
        let r = self.radius;
        let (sn, cs) = (s / r).sin_cos();
        let radial = Vector3::new(cs, sn, 0.0);
        let tangent = Vector3::new(-sn, cs, 0.0);
        SetPoint {
            position: self.center + radial * r,
            velocity: tangent * v,
            acceleration: tangent * a - radial * (v * v / r),
            jerk: tangent * (j - v * v * v / (r * r)) - radial * (3.0 * v * a / r),
            // d/dt of the jerk, with d(radial)/dt = tangent v/R, d(tangent)/dt = −radial v/R.
            snap: tangent * (snap - 6.0 * v * v * a / (r * r))
                - radial * ((4.0 * v * j + 3.0 * a * a) / r - v.powi(4) / r.powi(3)),
            crackle: Vector3::zeros(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn profiles() -> Vec<HarmonicJerkProfile> {
        let lim = MotionLimits::straight_line();
        vec![
            HarmonicJerkProfile::from_limits(60.0, &lim).unwrap(), // reaches v_max
            HarmonicJerkProfile::from_limits(-8.0, &lim).unwrap(), // a_max, not v_max
            HarmonicJerkProfile::from_limits(0.5, &lim).unwrap(),  // neither
            HarmonicJerkProfile::from_timing(3.0, 0.7, 0.4, 1.1).unwrap(),
        ]
    }

    #[test]
    fn harmonic_jerk_starts_and_ends_at_rest_on_target() {
        for p in profiles() {
            let t_end = p.duration();
            let start = p.evaluate(0.0);
            let end = p.evaluate(t_end);
            for k in 0..6 {
                assert_eq!(start.s[k], 0.0);
            }
            assert_eq!(end.s[0], p.distance());
            // Just before the end the state is continuous with rest at the target.
            let e = p.evaluate(t_end * (1.0 - 1e-12));
            assert_relative_eq!(e.s[0], p.distance(), epsilon = 1e-9 * p.distance().abs());
            for k in 1..5 {
                let tol = 1e-8 * (1.0 + p.crackle_bound());
                assert!(e.s[k].abs() < tol, "derivative {k} = {} at the end", e.s[k]);
            }
            // Just after the start likewise.
            let s = p.evaluate(1e-10);
            for k in 0..5 {
                let tol = 1e-8 * (1.0 + p.crackle_bound());
                assert!(
                    s.s[k].abs() < tol,
                    "derivative {k} = {} at the start",
                    s.s[k]
                );
            }
        }
    }

    #[test]
    fn harmonic_jerk_respects_limits_and_bounded_crackle() {
        let lim = MotionLimits::straight_line();
        for p in profiles() {
            let bound = p.crackle_bound();
            assert!(bound > 0.0 && bound.is_finite());
            let n = 20_000;
            let (mut vmax, mut amax, mut jmax, mut cmax) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for i in 0..=n {
                let st = p.evaluate(p.duration() * i as f64 / n as f64);
                vmax = vmax.max(st.s[1].abs());
                amax = amax.max(st.s[2].abs());
                jmax = jmax.max(st.s[3].abs());
                cmax = cmax.max(st.s[5].abs());
                // Jerk follows the sign pattern of (70): |j| ≤ j_max.
                assert!(st.s[3].abs() <= p.jerk_peak().abs() * (1.0 + 1e-12));
            }
            assert!(
                cmax <= bound * (1.0 + 1e-12),
                "crackle {cmax} > bound {bound}"
            );
            assert!(cmax >= 0.99 * bound, "bound {bound} not attained ({cmax})");
            assert_relative_eq!(vmax, p.peak_velocity().abs(), max_relative = 1e-6);
            assert_relative_eq!(amax, p.peak_acceleration().abs(), max_relative = 1e-6);
            assert_relative_eq!(jmax, p.jerk_peak().abs(), max_relative = 1e-6);
        }
        // from_limits profiles stay within the limits, and the long one is limit-bound.
        let long = HarmonicJerkProfile::from_limits(60.0, &lim).unwrap();
        assert_relative_eq!(long.peak_velocity(), lim.velocity, max_relative = 1e-12);
        assert_relative_eq!(
            long.peak_acceleration(),
            lim.acceleration,
            max_relative = 1e-12
        );
        for d in [0.01, 0.5, 3.0, 8.0, 20.0, 60.0, 500.0] {
            let p = HarmonicJerkProfile::from_limits(d, &lim).unwrap();
            assert!(p.peak_velocity() <= lim.velocity * (1.0 + 1e-12));
            assert!(p.peak_acceleration() <= lim.acceleration * (1.0 + 1e-12));
            assert!(p.jerk_peak() <= lim.jerk * (1.0 + 1e-12));
            assert_relative_eq!(p.evaluate(p.duration()).s[0], d);
            // And at least one limit binds (time-optimal within the family).
            let binds = (p.peak_velocity() / lim.velocity - 1.0).abs() < 1e-9
                || (p.jerk_peak() / lim.jerk - 1.0).abs() < 1e-9;
            assert!(binds, "d = {d}: no binding limit");
        }
    }

    #[test]
    fn harmonic_jerk_derivatives_match_finite_differences() {
        for p in profiles() {
            let h = 1e-5;
            let n = 997;
            for i in 1..n {
                let t = p.duration() * i as f64 / n as f64;
                let (a, b) = (p.evaluate(t - h), p.evaluate(t + h));
                let c = p.evaluate(t);
                for k in 0..5 {
                    let fd = (b.s[k] - a.s[k]) / (2.0 * h);
                    let scale = 1.0 + c.s[k + 1].abs() + p.crackle_bound();
                    // Crackle jumps at phase boundaries: skip k = 4 where t is within h of one.
                    let mut tk = 0.0;
                    let near_knot = p.phase_durations().iter().any(|d| {
                        tk += d;
                        (t - tk).abs() < 2.0 * h
                    });
                    if k == 4 && near_knot {
                        continue;
                    }
                    assert!(
                        (fd - c.s[k + 1]).abs() < 1e-5 * scale,
                        "d/dt s[{k}] at t = {t}: fd {fd} vs {}",
                        c.s[k + 1]
                    );
                }
            }
        }
    }

    #[test]
    fn harmonic_jerk_3d_move_reaches_target_at_stated_time() {
        let from = Vector3::new(0.0, 0.0, -5.0);
        let to = Vector3::new(60.0, 0.0, -5.0);
        let m =
            HarmonicJerkMove::from_limits(2.0, from, to, &MotionLimits::straight_line()).unwrap();
        let t_end = m.end_time();
        assert_relative_eq!(t_end, 2.0 + m.profile().duration());
        assert_eq!(m.evaluate(t_end).position, to);
        assert_relative_eq!(m.evaluate(t_end - 1e-9).position, to, epsilon = 1e-6);
        assert_eq!(m.evaluate(1.0).position, from);
        // Straight line at 10 m/s peak.
        let mid = m.evaluate(2.0 + 0.5 * m.profile().duration());
        assert_relative_eq!(mid.velocity.x, 10.0, max_relative = 1e-9);
        assert_relative_eq!(mid.position.x, 30.0, max_relative = 1e-9);
        assert_eq!(mid.position.y, 0.0);

        // Timed move: the set-point is reached exactly at the chosen time.
        let to3 = Vector3::new(3.0, -4.0, 12.0);
        let m = HarmonicJerkMove::from_timing(0.0, Vector3::zeros(), to3, 1.0, 0.5, 2.0).unwrap();
        assert_relative_eq!(m.end_time(), 7.0);
        assert_relative_eq!(m.evaluate(7.0 - 1e-9).position, to3, epsilon = 1e-7);

        // Out and back with a dwell.
        let traj = HarmonicJerkTrajectory::new(
            0.0,
            from,
            &[
                Waypoint {
                    position: to,
                    dwell: 3.0,
                },
                Waypoint {
                    position: from,
                    dwell: 0.0,
                },
            ],
            &MotionLimits::straight_line(),
        )
        .unwrap();
        let first = traj.moves()[0].end_time();
        assert_eq!(traj.evaluate(first + 1.5).position, to);
        assert_relative_eq!(traj.end_time(), 2.0 * first + 3.0, max_relative = 1e-12);
        assert_eq!(traj.evaluate(traj.end_time() + 1.0).position, from);
    }

    #[test]
    fn harmonic_jerk_rejects_bad_input() {
        assert!(HarmonicJerkProfile::from_timing(f64::NAN, 1.0, 0.0, 0.0).is_err());
        assert!(HarmonicJerkProfile::from_timing(1.0, 0.0, 0.0, 0.0).is_err());
        let bad = MotionLimits {
            velocity: -1.0,
            ..MotionLimits::straight_line()
        };
        let e = HarmonicJerkProfile::from_limits(1.0, &bad).unwrap_err();
        assert!(e.to_string().contains("limits.velocity"), "{e}");
        let zero = HarmonicJerkProfile::from_limits(0.0, &MotionLimits::straight_line()).unwrap();
        assert_eq!(zero.duration(), 0.0);
        assert_eq!(zero.evaluate(1.0).s, [0.0; 6]);
    }

    #[test]
    fn circle_derivatives_are_consistent() {
        let c = CircleTrajectory::new(
            Vector3::new(0.0, 0.0, -10.0),
            10.0,
            1.5,
            1.0,
            &MotionLimits::straight_line(),
        )
        .unwrap();
        let h = 1e-5;
        for t in [0.5, 2.0, 3.7, 6.1, 9.0, 12.0, c.end_time() - 1.0] {
            let (m, p0, pl) = (c.evaluate(t), c.evaluate(t - h), c.evaluate(t + h));
            assert_relative_eq!(
                (pl.position - p0.position) / (2.0 * h),
                m.velocity,
                epsilon = 1e-5
            );
            assert_relative_eq!(
                (pl.velocity - p0.velocity) / (2.0 * h),
                m.acceleration,
                epsilon = 1e-4
            );
            assert_relative_eq!(
                (pl.acceleration - p0.acceleration) / (2.0 * h),
                m.jerk,
                epsilon = 1e-3
            );
            assert_relative_eq!((pl.jerk - p0.jerk) / (2.0 * h), m.snap, epsilon = 1e-3);
            assert_relative_eq!((m.position - c.center).norm(), 10.0, epsilon = 1e-9);
        }
        assert_relative_eq!(c.evaluate(8.0).velocity.norm(), 10.0, epsilon = 1e-9);
    }
}
