//! The linear-transition baseline of the tail-sitter: the conventional strategy Lu et al. 2023
//! §8.3.1 (Fig. 17) compare their flatness + MPC framework with, after Lyu et al. 2017b and
//! PX4's tail-sitter transition. Cascaded altitude and attitude loops, no vehicle model: the
//! pitch set-point is a straight line in time between the hover pitch (90°) and the level
//! pitch (13° at 18 m/s, Lu Fig. 15), and an altitude PID sets the thrust.
//!
//! # Phases
//!
//! On a straight line from `start_position` along `heading` at `altitude` (NED, altitude
//! `−z`), the schedule ([`Schedule`]) runs
//!
//! 0. **hover** until `transition_start`: a multicopter position loop (P on position, PI on
//!    velocity horizontally, the altitude PID vertically) gives a desired acceleration `a_d`;
//!    the nose goes along `a_d − g` ([`attitude_from_thrust_axis`]) and `a_T = ‖a_d − g‖`;
//! 1. **forward transition** over `ramp_duration`: pitch from 90° down to `level_pitch`,
//!    linearly; wings level on the heading;
//! 2. **level flight** for `level_duration`: pitch held at `level_pitch`; altitude by thrust,
//!    the speed left to what that pitch flies (a pitch-and-altitude hold: the simplest
//!    choice, and the one the transitions already use);
//! 3. **backward transition** over `ramp_duration_back`: pitch from `level_pitch` up to 90°;
//! 4. **hover** again, holding the horizontal position the vehicle had when it began
//!    (the position loop takes over where the vehicle is).
//!
//! In phases 1–3 the thrust is the altitude PID's vertical acceleration projected on the nose
//! at the measured pitch, `a_T = (g + u_h) / sin θ`, with no lift model (the baseline is
//! model-free: the integrator finds what lift and the propellers' inflow take off). As Lu
//! et al. say of these controllers, they "focus on pitch and altitude": there is no position
//! control along or across the line during the transitions.
//!
//! The altitude PID `u_h = K_p e + K_i ∫e − K_d ḣ` (`e = h_ref − h`, the D term on the
//! measured climb rate, so a set-point step does not kick) is the same in every phase, so its
//! integrator carries over from hover into the transitions without a bump. The attitude loop is
//! the shared P loop of [`AttitudeLoop`] in front of the `rate_controller`.
//!
//! # Ziegler–Nichols tuning
//!
//! Tuned in closed loop through the FMUs (`tailsitter_linear_transition.ssd`, the nominal
//! plant: C_L +10 %, C_D +15 %, motor-propeller model, rate loop at 400 Hz; no wind, no noise),
//! in hover (`transition_start` = 1000 s), by raising one gain until the response neither
//! decays nor grows (the ultimate gain `K_u`, its period `T_u`):
//!
//! - **Altitude, P alone**: no ultimate gain. The plant from thrust to altitude is a double
//!   integrator behind the motor and attitude lags, so a 1 m step oscillates with growing
//!   amplitude at every `K_p` from 2 to 25 (amplitude ratio 1.15–1.5 per period). ZN was
//!   therefore applied as a cascade, the climb rate first.
//! - **Climb-rate damping** (`K_p = K_i = 0`, started climbing at 1 m/s): decay ratio 0.05 at
//!   `K_d` = 10, 0.41 at 45, 0.76 at 90, 0.94 at 120, ≥ 1 at 150: `K_u ≈ 140 1/s`,
//!   `T_u ≈ 0.115 s`. ZN P rule: `K_d = 0.5 K_u = 70`.
//! - **Altitude around it** (`K_d` = 70, a 2 cm step to stay clear of the thrust bounds):
//!   ratio 0.82 at `K_p` = 300, 0.92 at 400, ≥ 1 at 500: `K_u ≈ 450 1/s²`, `T_u ≈ 0.15 s`.
//!   ZN PID table: `K_p = 0.6 K_u = 270`, `T_i = T_u / 2` (`K_i = 3600`), `T_d = T_u / 8`.
//! - **Refined**: the ZN set is a bandwidth the sensors do not allow. With the nominal noise
//!   (5 cm/s, 2 cm) `K_d` = 70 alone puts 3.5 m/s² of noise on `a_T` (a third of the hover
//!   thrust) and the loop rides the thrust bounds. All three gains were lowered, keeping the
//!   cascade's order (`K_d` fastest, the integrator slowest), in the nominal forward flight:
//!   `(K_p, K_i, K_d)` = (4, 2, 3) peak altitude error 0.55 m, (10, 5, 6) 0.22 m, (20, 10, 10)
//!   0.11 m, (40, 20, 14) 0.055 m. The default is (20, 10, 10): `K_d` = 10 is 1/7 of the ZN
//!   value and puts 0.5 m/s² of velocity noise on `a_T` (5 % of hover); the stiffer set halves
//!   the error again but doubles that noise.
//! - **Attitude**, P only (`AttitudeLoop` is a P loop), the three axes alike, started 10°
//!   off in pitch: `K` = 20 settles, 30 diverges (the vehicle tumbles, period 0.23 s):
//!   `K_u ≈ 25 1/s`, `T_u ≈ 0.23 s`. ZN P rule `0.5 K_u ≈ 12`; refined to 10 for margin in
//!   forward flight, where the airframe adds its own pitch stiffness.
//! - The hover position loop drives the same double integrator through the tilt of the
//!   thrust: it takes a cascade of the same shape at a lower bandwidth, position P 1.0 1/s,
//!   velocity P 2.0 1/s, velocity I 0.5 1/s² (no ZN test of its own).

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;
use vtol_models::limits::{self, ParameterError, Range, check_field};

use super::attitude::{AttitudeLoop, attitude_from_thrust_axis, pitch_of, tailsitter_attitude};

/// The phase of the flight, as the `phase` output numbers it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum Phase {
    /// Hover before the forward transition.
    Hover = 0,
    /// Pitch ramping from 90° to the level pitch.
    Forward = 1,
    /// Level flight at the level pitch.
    Level = 2,
    /// Pitch ramping from the level pitch to 90°.
    Backward = 3,
    /// Hover after the backward transition, where the vehicle arrived.
    FinalHover = 4,
}

impl Phase {
    /// The transitions and level flight: pitch and altitude only.
    pub fn is_wing_borne(self) -> bool {
        matches!(self, Phase::Forward | Phase::Level | Phase::Backward)
    }
}

/// When the phases begin and how long the ramps take (s, absolute time).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Schedule {
    /// Start of the forward transition. May be negative: a flight that starts in level
    /// flight has its forward transition before the start.
    pub transition_start: f64,
    /// Duration of the forward pitch ramp, 90° → `level_pitch`.
    pub ramp_duration: f64,
    /// Duration of level flight between the ramps.
    pub level_duration: f64,
    /// Duration of the backward pitch ramp, `level_pitch` → 90°.
    pub ramp_duration_back: f64,
    /// Pitch of level flight (nose above the horizon), rad.
    pub level_pitch: f64,
}

impl Schedule {
    /// The forward transition ends.
    pub fn level_start(&self) -> f64 {
        self.transition_start + self.ramp_duration
    }
    /// The backward transition begins.
    pub fn backward_start(&self) -> f64 {
        self.level_start() + self.level_duration
    }
    /// The backward transition ends; hover from here on.
    pub fn final_hover_start(&self) -> f64 {
        self.backward_start() + self.ramp_duration_back
    }

    /// The phase at time `t`; each phase begins at its own start time.
    pub fn phase(&self, t: f64) -> Phase {
        if t < self.transition_start {
            Phase::Hover
        } else if t < self.level_start() {
            Phase::Forward
        } else if t < self.backward_start() {
            Phase::Level
        } else if t < self.final_hover_start() {
            Phase::Backward
        } else {
            Phase::FinalHover
        }
    }

    /// The pitch set-point at `t` (rad): 90° in hover, linear in time over each ramp, the level
    /// pitch in level flight.
    pub fn pitch(&self, t: f64) -> f64 {
        let hover = FRAC_PI_2;
        let span = hover - self.level_pitch;
        match self.phase(t) {
            Phase::Hover | Phase::FinalHover => hover,
            Phase::Forward => hover - span * (t - self.transition_start) / self.ramp_duration,
            Phase::Level => self.level_pitch,
            Phase::Backward => {
                self.level_pitch + span * (t - self.backward_start()) / self.ramp_duration_back
            }
        }
    }
}

/// The altitude PID: `u = K_p e + K_i ∫e − K_d ḣ`, a vertical acceleration (m/s², up).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AltitudeGains {
    /// On the altitude error, 1/s².
    pub kp: f64,
    /// On its integral, 1/s³.
    pub ki: f64,
    /// On the measured climb rate (damping), 1/s.
    pub kd: f64,
    /// Bound of the integral term `K_i ∫e`, m/s².
    pub integral_limit: f64,
}

/// The horizontal hover loop: `v_sp = K_p (p_sp − p)` clamped to `max_speed`, then
/// `a = K_v (v_sp − v) + K_vi ∫(v_sp − v)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HoverGains {
    /// Position to velocity, 1/s.
    pub position: f64,
    /// Velocity error to acceleration, 1/s.
    pub velocity: f64,
    /// Integral of the velocity error, 1/s².
    pub velocity_integral: f64,
    /// Largest horizontal speed the position loop asks for, m/s.
    pub max_speed: f64,
    /// Largest tilt of the thrust axis from the vertical, rad.
    pub max_tilt: f64,
}

/// Everything the controller is configured with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearTransitionParams {
    /// Sample period, s.
    pub sample_period: f64,
    /// Start of the line and the first hover position (world NED, m); its `z` is ignored in
    /// favour of `altitude`.
    pub start_position: Vector3<f64>,
    /// Direction of the line and of the nose in the transitions, rad from north towards east.
    pub heading: f64,
    /// Commanded altitude, m (`z = −altitude`).
    pub altitude: f64,
    /// Ramp timing and the level pitch.
    pub schedule: Schedule,
    /// Altitude PID.
    pub altitude_gains: AltitudeGains,
    /// Horizontal hover loop.
    pub hover: HoverGains,
    /// Attitude P loop in front of the rate loop.
    pub attitude: AttitudeLoop,
    /// Bounds of the thrust-acceleration command, m/s².
    pub thrust_accel_min: f64,
    /// Upper bound of the thrust-acceleration command, m/s².
    pub thrust_accel_max: f64,
    /// Gravity, m/s² (positive, down).
    pub gravity: f64,
}

impl Default for LinearTransitionParams {
    /// The flight of `level_18ms.json` (hover 2 s at 50 m above the origin, the forward
    /// transition over 9.84375 s, 6 s level, the backward one over 15.75 s, heading north),
    /// so the baseline and the MPC fly the same timeline, with the gains of the module doc.
    /// The thrust bounds are the rate loop's throttle range: `thr = k_T a_T` reaches 1 at
    /// 9.81 / 0.43 = 22.8 m/s² (Hong Hu's hover throttle 0.43).
    fn default() -> Self {
        Self {
            sample_period: 0.01,
            start_position: Vector3::new(0.0, 0.0, -50.0),
            heading: 0.0,
            altitude: 50.0,
            schedule: Schedule {
                transition_start: 2.0,
                ramp_duration: 9.84375,
                level_duration: 6.0,
                ramp_duration_back: 15.75,
                level_pitch: 13f64.to_radians(),
            },
            altitude_gains: AltitudeGains {
                kp: 20.0,
                ki: 10.0,
                kd: 10.0,
                integral_limit: 9.0,
            },
            hover: HoverGains {
                position: 1.0,
                velocity: 2.0,
                velocity_integral: 0.5,
                max_speed: 5.0,
                max_tilt: 35f64.to_radians(),
            },
            attitude: AttitudeLoop {
                gain: Vector3::repeat(10.0),
                max_rate: Vector3::repeat(3.0),
            },
            thrust_accel_min: 1.0,
            thrust_accel_max: 22.8,
            gravity: 9.81,
        }
    }
}

/// Range of an altitude, m.
pub const ALTITUDE: Range = -1e4..=1e5;
/// Range of a ramp duration, s (> 0: the ramp divides by it).
pub const RAMP_DURATION: Range = 1e-2..=1e4;
/// Range of the level pitch, rad: above the horizon, below the vertical.
pub const LEVEL_PITCH: Range = 1e-3..=(FRAC_PI_2 - 1e-3);
/// Range of a loop gain.
pub const GAIN: Range = 0.0..=1e3;
/// Range of the integral bound, m/s².
pub const INTEGRAL_LIMIT: Range = 0.0..=100.0;
/// Range of the hover speed limit, m/s.
pub const MAX_SPEED: Range = 1e-2..=100.0;
/// Range of the hover tilt limit, rad (up to 80°).
pub const MAX_TILT: Range = 0.0..=1.396;
/// Range of a thrust-acceleration bound, m/s².
pub const THRUST_ACCEL: Range = 0.0..=1e3;
/// Range of gravity, m/s².
pub const GRAVITY: Range = 0.1..=100.0;

/// The lowest pitch the thrust projection `1 / sin θ` is taken at (5°): below it a tracking
/// error of the nose would multiply the thrust without bound.
pub const PROJECTION_PITCH_MIN: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Bound of the hover loop's velocity integral term, m/s²: the drag of a light wind on the
/// hovering airframe (3 m/s² is the force of a 10 m/s wind broadside on the wing, 0.5 ρ V²
/// S C_N / m with C_N = 1.2, S = 0.139 m², m = 2.4 kg, to rounding).
pub const HOVER_INTEGRAL_LIMIT: f64 = 3.0;

const START_POSITION: [&str; 3] = [
    "start_position[1]",
    "start_position[2]",
    "start_position[3]",
];

impl LinearTransitionParams {
    /// Every parameter in its range, or the first that is not, by its FMU variable name.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_field(
            "sample_period",
            self.sample_period,
            &limits::SAMPLE_PERIOD,
            "s",
        )?;
        for (name, x) in START_POSITION.iter().zip(self.start_position.iter()) {
            check_field(name, *x, &limits::POSITION, "m")?;
        }
        check_field("heading", self.heading, &limits::HEADING, "rad")?;
        check_field("altitude", self.altitude, &ALTITUDE, "m")?;
        let s = &self.schedule;
        check_field("transition_start", s.transition_start, &limits::TIME, "s")?;
        check_field("ramp_duration", s.ramp_duration, &RAMP_DURATION, "s")?;
        check_field("level_duration", s.level_duration, &limits::DURATION, "s")?;
        check_field(
            "ramp_duration_back",
            s.ramp_duration_back,
            &RAMP_DURATION,
            "s",
        )?;
        check_field("level_pitch", s.level_pitch, &LEVEL_PITCH, "rad")?;
        let a = &self.altitude_gains;
        check_field("altitude_kp", a.kp, &GAIN, "1/s2")?;
        check_field("altitude_ki", a.ki, &GAIN, "1/s3")?;
        check_field("altitude_kd", a.kd, &GAIN, "1/s")?;
        check_field(
            "altitude_integral_limit",
            a.integral_limit,
            &INTEGRAL_LIMIT,
            "m/s²",
        )?;
        let h = &self.hover;
        check_field("position_gain", h.position, &GAIN, "1/s")?;
        check_field("velocity_gain", h.velocity, &GAIN, "1/s")?;
        check_field("velocity_integral_gain", h.velocity_integral, &GAIN, "1/s²")?;
        check_field("max_speed", h.max_speed, &MAX_SPEED, "m/s")?;
        check_field("max_tilt", h.max_tilt, &MAX_TILT, "rad")?;
        self.attitude.validate()?;
        check_field(
            "thrust_accel_min",
            self.thrust_accel_min,
            &THRUST_ACCEL,
            "m/s²",
        )?;
        let above_min = self.thrust_accel_min..=*THRUST_ACCEL.end();
        check_field(
            "thrust_accel_max",
            self.thrust_accel_max,
            &above_min,
            "m/s²",
        )?;
        check_field("gravity", self.gravity, &GRAVITY, "m/s²")
    }

    /// The unit vector of the line, world NED.
    pub fn direction(&self) -> Vector3<f64> {
        Vector3::new(self.heading.cos(), self.heading.sin(), 0.0)
    }
}

/// What the controller reads at a sample (the `sensors` outputs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// Position, world NED, m.
    pub position: Vector3<f64>,
    /// Velocity, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// Attitude, body to world.
    pub attitude: UnitQuaternion<f64>,
}

/// What the controller commands at a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// Thrust acceleration along the nose `a_T`, m/s² (the rate loop's `thrust_accel_cmd`).
    pub thrust_accel: f64,
    /// Body-rate command, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// The commanded position: the hover set-point, or the point of the line at the commanded
    /// altitude abreast of the vehicle in the transitions and level flight.
    pub position_ref: Vector3<f64>,
    /// The attitude set-point.
    pub attitude_ref: UnitQuaternion<f64>,
    /// The scheduled pitch, rad (90° in hover, where the position loop tilts the set-point).
    pub pitch_ref: f64,
    /// The phase of the schedule.
    pub phase: Phase,
}

/// The linear-transition controller: the state of its integrators and of the hover set-point.
/// The one type both the library flights and the `linear_transition` FMU run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearTransition {
    params: LinearTransitionParams,
    /// The altitude PID's integral term `K_i ∫e`, m/s².
    altitude_integral: f64,
    /// The hover loop's integral term, horizontal (z = 0), m/s².
    velocity_integral: Vector3<f64>,
    /// Where the hover loop holds the vehicle (world NED).
    hover_setpoint: Vector3<f64>,
    /// The phase of the last sample.
    phase: Phase,
}

/// The thrust and attitude set-point of one sample, and whether the thrust was bounded.
struct Thrust {
    accel: f64,
    setpoint: UnitQuaternion<f64>,
    /// The bound cut the command in the direction the integrator pushes it.
    saturated_up: bool,
    saturated_down: bool,
}

impl LinearTransition {
    /// A controller at rest in the first hover, its integrators at zero.
    pub fn new(params: LinearTransitionParams) -> Result<Self, ParameterError> {
        params.validate()?;
        let p0 = params.start_position;
        Ok(Self {
            params,
            altitude_integral: 0.0,
            velocity_integral: Vector3::zeros(),
            hover_setpoint: Vector3::new(p0.x, p0.y, -params.altitude),
            phase: Phase::Hover,
        })
    }

    /// The parameters it was built with.
    pub fn params(&self) -> &LinearTransitionParams {
        &self.params
    }

    /// The altitude PID's integral term, m/s² (up).
    pub fn altitude_integral(&self) -> f64 {
        self.altitude_integral
    }

    /// One sample at time `t`: the phase of the schedule, the altitude PID, the thrust and
    /// attitude set-point of that phase, the attitude loop's body-rate command.
    pub fn step(&mut self, t: f64, m: &Measurement) -> Command {
        let p = self.params;
        let phase = p.schedule.phase(t);
        if phase == Phase::FinalHover && self.phase != Phase::FinalHover {
            // The hover loop takes over where the vehicle is.
            self.hover_setpoint = Vector3::new(m.position.x, m.position.y, -p.altitude);
            self.velocity_integral = Vector3::zeros();
        }
        self.phase = phase;
        let error = p.altitude + m.position.z;
        let u = self.altitude_accel(error, -m.velocity.z);
        let (thrust, pitch_ref, position_ref) = if phase.is_wing_borne() {
            let pitch = p.schedule.pitch(t);
            let along = (m.position - p.start_position).dot(&p.direction());
            let on_line = p.start_position + p.direction() * along;
            let line = Vector3::new(on_line.x, on_line.y, -p.altitude);
            (self.projected_thrust(u, pitch, m), pitch, line)
        } else {
            (self.hover_thrust(u, m), FRAC_PI_2, self.hover_setpoint)
        };
        self.integrate_altitude(error, &thrust);
        let angular_velocity =
            p.attitude
                .rate_command(&m.attitude, &thrust.setpoint, &Vector3::zeros());
        Command {
            thrust_accel: thrust.accel,
            angular_velocity,
            position_ref,
            attitude_ref: thrust.setpoint,
            pitch_ref,
            phase,
        }
    }

    /// `u = K_p e + K_i ∫e − K_d ḣ`, m/s² up, with the integral of the samples before.
    fn altitude_accel(&self, error: f64, climb_rate: f64) -> f64 {
        let g = self.params.altitude_gains;
        g.kp * error + self.altitude_integral - g.kd * climb_rate
    }

    /// The integral term grows by `K_i e T`, bounded, and not further into a thrust bound
    /// (conditional integration, the anti-windup of PX4's loops).
    fn integrate_altitude(&mut self, error: f64, thrust: &Thrust) {
        let g = self.params.altitude_gains;
        let step = g.ki * error * self.params.sample_period;
        if (step > 0.0 && thrust.saturated_up) || (step < 0.0 && thrust.saturated_down) {
            return;
        }
        self.altitude_integral =
            (self.altitude_integral + step).clamp(-g.integral_limit, g.integral_limit);
    }

    /// Phases 1–3: the wings level on the heading at the scheduled pitch, and the vertical
    /// acceleration `g + u` asked of the thrust along the nose at the measured pitch,
    /// `a_T = (g + u) / sin θ` (no lift model).
    fn projected_thrust(&self, u: f64, pitch_ref: f64, m: &Measurement) -> Thrust {
        let p = &self.params;
        let pitch = pitch_of(&m.attitude).max(PROJECTION_PITCH_MIN);
        let raw = (p.gravity + u) / pitch.sin();
        Thrust {
            accel: raw.clamp(p.thrust_accel_min, p.thrust_accel_max),
            setpoint: tailsitter_attitude(p.heading, pitch_ref, 0.0),
            saturated_up: raw >= p.thrust_accel_max,
            saturated_down: raw <= p.thrust_accel_min,
        }
    }

    /// Phases 0 and 4: the multicopter loop. Horizontally `v_sp = K_p (p_sp − p)` (at most
    /// `max_speed`), `a = K_v (v_sp − v) + I`; vertically `g + u`. The nose goes along
    /// `a_d − g`, tilted at most `max_tilt`, and `a_T = ‖a_d − g‖`.
    fn hover_thrust(&mut self, u: f64, m: &Measurement) -> Thrust {
        let p = self.params;
        let h = p.hover;
        let horizontal = |v: Vector3<f64>| Vector3::new(v.x, v.y, 0.0);
        let mut v_sp = horizontal(self.hover_setpoint - m.position) * h.position;
        if v_sp.norm() > h.max_speed {
            v_sp *= h.max_speed / v_sp.norm();
        }
        let v_error = v_sp - horizontal(m.velocity);
        let mut a_h = v_error * h.velocity + self.velocity_integral;
        let up = (p.gravity + u).max(p.thrust_accel_min);
        let a_h_max = up * h.max_tilt.tan();
        if a_h.norm() > a_h_max {
            a_h *= a_h_max / a_h.norm();
        }
        let integral = self.velocity_integral + v_error * (h.velocity_integral * p.sample_period);
        self.velocity_integral = if integral.norm() > HOVER_INTEGRAL_LIMIT {
            integral * (HOVER_INTEGRAL_LIMIT / integral.norm())
        } else {
            integral
        };
        // a_T x_b = a_d − g, with a_d = (a_h, −u) in NED.
        let specific = Vector3::new(a_h.x, a_h.y, -up);
        let raw = specific.norm();
        Thrust {
            accel: raw.min(p.thrust_accel_max),
            setpoint: attitude_from_thrust_axis(&specific, p.heading),
            saturated_up: raw >= p.thrust_accel_max,
            saturated_down: p.gravity + u <= p.thrust_accel_min,
        }
    }
}
