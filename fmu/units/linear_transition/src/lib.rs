//! `linear_transition`: the linear-transition baseline of the tail-sitter, the conventional
//! strategy Lu et al. 2023 §8.3.1 (Fig. 17) fly against their MPC (after Lyu et al. 2017b and
//! PX4's tail-sitter transition), as `vtol_controllers::tailsitter::linear_transition` runs it.
//!
//! Hover (multicopter position loop), a forward transition whose pitch set-point ramps
//! linearly from 90° to `level_pitch` over `ramp_duration`, level flight at that pitch, a
//! backward ramp to 90° over `ramp_duration_back`, hover where the vehicle arrived. An altitude
//! PID sets the thrust in every phase (projected on the nose at the measured pitch while
//! wing-borne); the shared attitude P loop turns the set-point into the body-rate command of
//! `rate_controller`. It replaces `flatness` + `mpc` + `wind_estimator` of the MPC system and
//! reads the measured state of `sensors`.
//!
//! `position_ref` is the hover set-point, or in the transitions and level flight the point of
//! the line at the commanded altitude abreast of the vehicle, so a recorded reference measures
//! the altitude error and the drift off the line, not the along-track position (which this
//! controller does not command).

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::tailsitter::attitude::AttitudeLoop;
use vtol_controllers::tailsitter::linear_transition::{
    AltitudeGains, HoverGains, LinearTransition, LinearTransitionParams, Measurement, Schedule,
};

const ABOUT: &str = "Linear-transition baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.1; Lyu et al. 2017b): hover position loop, pitch set-point ramped linearly between 90 deg and level_pitch, altitude PID on the thrust, attitude P loop to body-rate commands";

/// The unit's variables, one declaration each; value references follow the order. The
/// parameter defaults (`LinearTransitionParams::default()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, integer, real};
    use vtol_controllers::tailsitter::attitude::AttitudeLoop;
    use vtol_controllers::tailsitter::linear_transition as lt;
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    const XYZ: &[&str] = &["x", "y", "z"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    /// The measured state: every output of a sample depends on all of it.
    const STATE: &[Span] = &[POSITION.span(), VELOCITY.span(), ATTITUDE.span()];

    /// Measured position, world NED
    pub const POSITION: Var = real("position", "m")
        .input()
        .vector(3)
        .range(&limits::POSITION)
        .components(NED);
    /// Measured velocity, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Measured attitude quaternion (w, x, y, z), body to world
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[1.0, 0.0, 0.0, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Commanded thrust acceleration a_T along the nose (to rate_controller.thrust_accel_cmd)
    pub const THRUST_ACCEL_CMD: Var = real("thrust_accel_cmd", "m/s2")
        .discrete_output()
        .depends_on(STATE);
    /// Commanded body rates (to rate_controller.angular_velocity_cmd)
    pub const ANGULAR_VELOCITY_CMD: Var = real("angular_velocity_cmd", "rad/s")
        .discrete_output()
        .vector(3)
        .components(XYZ)
        .depends_on(STATE)
        .display_unit("deg/s");
    /// Commanded position, world NED: the hover set-point, or (phases 1-3) the point of the line
    /// at the commanded altitude abreast of the vehicle
    pub const POSITION_REF: Var = real("position_ref", "m")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(STATE);
    /// Attitude set-point (w, x, y, z), body to world
    pub const ATTITUDE_REF: Var = real("attitude_ref", "1")
        .discrete_output()
        .vector(4)
        .components(WXYZ)
        .depends_on(STATE);
    /// Scheduled pitch of the nose above the horizon: 90 deg in hover, the linear ramps,
    /// level_pitch in level flight
    pub const PITCH_REF: Var = real("pitch_ref", "rad")
        .discrete_output()
        .depends_on(STATE)
        .display_unit("deg");
    /// 0 hover, 1 forward transition, 2 level flight, 3 backward transition, 4 hover where the
    /// backward transition ended
    pub const PHASE: Var = integer("phase", 0).discrete_output().depends_on(STATE);
    /// Sample period of the controller
    #[vr(30)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .range(&limits::SAMPLE_PERIOD);
    /// Start of the line and first hover position, world NED (down is replaced by -altitude)
    pub const START_POSITION: Var = real("start_position", "m")
        .parameter()
        .vector(3)
        .range(&limits::POSITION)
        .components(NED);
    /// Direction of the line and of the nose in the transitions, from north towards east
    pub const HEADING: Var = real("heading", "rad")
        .parameter()
        .range(&limits::HEADING)
        .display_unit("deg");
    /// Commanded altitude (position z = -altitude)
    pub const ALTITUDE: Var = real("altitude", "m").parameter().range(&lt::ALTITUDE);
    /// Start of the forward transition (may be negative: a flight that starts in level flight)
    pub const TRANSITION_START: Var = real("transition_start", "s")
        .parameter()
        .range(&limits::TIME);
    /// Duration of the forward pitch ramp, 90 deg to level_pitch
    pub const RAMP_DURATION: Var = real("ramp_duration", "s")
        .parameter()
        .range(&lt::RAMP_DURATION);
    /// Duration of level flight between the ramps
    pub const LEVEL_DURATION: Var = real("level_duration", "s")
        .parameter()
        .range(&limits::DURATION);
    /// Duration of the backward pitch ramp, level_pitch to 90 deg
    pub const RAMP_DURATION_BACK: Var = real("ramp_duration_back", "s")
        .parameter()
        .range(&lt::RAMP_DURATION);
    /// Pitch of level flight (13 deg at 18 m/s, Lu et al. Fig. 15)
    pub const LEVEL_PITCH: Var = real("level_pitch", "rad")
        .parameter()
        .range(&lt::LEVEL_PITCH)
        .display_unit("deg");
    /// Altitude PID: vertical acceleration per m of altitude error
    pub const ALTITUDE_KP: Var = real("altitude_kp", "1/s2").parameter().range(&lt::GAIN);
    /// Altitude PID: gain on the integral of the altitude error
    pub const ALTITUDE_KI: Var = real("altitude_ki", "1/s3").parameter().range(&lt::GAIN);
    /// Altitude PID: damping on the measured climb rate
    pub const ALTITUDE_KD: Var = real("altitude_kd", "1/s").parameter().range(&lt::GAIN);
    /// Bound of the altitude PID's integral term
    pub const ALTITUDE_INTEGRAL_LIMIT: Var = real("altitude_integral_limit", "m/s2")
        .parameter()
        .range(&lt::INTEGRAL_LIMIT);
    /// Hover: horizontal velocity set-point per m of position error
    pub const POSITION_GAIN: Var = real("position_gain", "1/s").parameter().range(&lt::GAIN);
    /// Hover: horizontal acceleration per m/s of velocity error
    pub const VELOCITY_GAIN: Var = real("velocity_gain", "1/s").parameter().range(&lt::GAIN);
    /// Hover: gain on the integral of the velocity error
    pub const VELOCITY_INTEGRAL_GAIN: Var = real("velocity_integral_gain", "1/s2")
        .parameter()
        .range(&lt::GAIN);
    /// Hover: largest horizontal speed the position loop asks for
    pub const MAX_SPEED: Var = real("max_speed", "m/s").parameter().range(&lt::MAX_SPEED);
    /// Hover: largest tilt of the thrust axis from the vertical
    pub const MAX_TILT: Var = real("max_tilt", "rad")
        .parameter()
        .range(&lt::MAX_TILT)
        .display_unit("deg");
    /// Attitude P loop: body rate per rad of attitude error
    pub const ATTITUDE_GAIN: Var = real("attitude_gain", "1/s")
        .parameter()
        .vector(3)
        .range(&AttitudeLoop::GAIN)
        .components(XYZ);
    /// Largest body-rate command per axis
    pub const MAX_RATE: Var = real("max_rate", "rad/s")
        .parameter()
        .vector(3)
        .range(&AttitudeLoop::MAX_RATE)
        .components(XYZ)
        .display_unit("deg/s");
    /// Lower bound of thrust_accel_cmd
    pub const THRUST_ACCEL_MIN: Var = real("thrust_accel_min", "m/s2")
        .parameter()
        .range(&lt::THRUST_ACCEL);
    /// Upper bound of thrust_accel_cmd (22.8 m/s2: full throttle of the rate loop, k_T = 0.43 /
    /// 9.81)
    pub const THRUST_ACCEL_MAX: Var = real("thrust_accel_max", "m/s2")
        .parameter()
        .range(&lt::THRUST_ACCEL);
    /// Gravity (down)
    pub const GRAVITY: Var = real("gravity", "m/s2").parameter().range(&lt::GRAVITY);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LinearTransitionUnit {
    controller: LinearTransition,
    clock: SampleClock,
    warned_zero_attitude: bool,
}

/// The parameters' start values: the defaults of the library.
fn set_defaults(info: ModelInfo) -> ModelInfo {
    let d = LinearTransitionParams::default();
    let (s, a, h) = (d.schedule, d.altitude_gains, d.hover);
    info.set_start(SAMPLE_PERIOD, d.sample_period)
        .set_starts(START_POSITION, d.start_position.as_slice())
        .set_start(HEADING, d.heading)
        .set_start(ALTITUDE, d.altitude)
        .set_start(TRANSITION_START, s.transition_start)
        .set_start(RAMP_DURATION, s.ramp_duration)
        .set_start(LEVEL_DURATION, s.level_duration)
        .set_start(RAMP_DURATION_BACK, s.ramp_duration_back)
        .set_start(LEVEL_PITCH, s.level_pitch)
        .set_start(ALTITUDE_KP, a.kp)
        .set_start(ALTITUDE_KI, a.ki)
        .set_start(ALTITUDE_KD, a.kd)
        .set_start(ALTITUDE_INTEGRAL_LIMIT, a.integral_limit)
        .set_start(POSITION_GAIN, h.position)
        .set_start(VELOCITY_GAIN, h.velocity)
        .set_start(VELOCITY_INTEGRAL_GAIN, h.velocity_integral)
        .set_start(MAX_SPEED, h.max_speed)
        .set_start(MAX_TILT, h.max_tilt)
        .set_starts(ATTITUDE_GAIN, d.attitude.gain.as_slice())
        .set_starts(MAX_RATE, d.attitude.max_rate.as_slice())
        .set_start(THRUST_ACCEL_MIN, d.thrust_accel_min)
        .set_start(THRUST_ACCEL_MAX, d.thrust_accel_max)
        .set_start(GRAVITY, d.gravity)
}

fn read_params(v: &Values) -> LinearTransitionParams {
    LinearTransitionParams {
        sample_period: v.real(SAMPLE_PERIOD),
        start_position: Vector3::from(v.array::<3>(START_POSITION)),
        heading: v.real(HEADING),
        altitude: v.real(ALTITUDE),
        schedule: Schedule {
            transition_start: v.real(TRANSITION_START),
            ramp_duration: v.real(RAMP_DURATION),
            level_duration: v.real(LEVEL_DURATION),
            ramp_duration_back: v.real(RAMP_DURATION_BACK),
            level_pitch: v.real(LEVEL_PITCH),
        },
        altitude_gains: AltitudeGains {
            kp: v.real(ALTITUDE_KP),
            ki: v.real(ALTITUDE_KI),
            kd: v.real(ALTITUDE_KD),
            integral_limit: v.real(ALTITUDE_INTEGRAL_LIMIT),
        },
        hover: HoverGains {
            position: v.real(POSITION_GAIN),
            velocity: v.real(VELOCITY_GAIN),
            velocity_integral: v.real(VELOCITY_INTEGRAL_GAIN),
            max_speed: v.real(MAX_SPEED),
            max_tilt: v.real(MAX_TILT),
        },
        attitude: AttitudeLoop {
            gain: Vector3::from(v.array::<3>(ATTITUDE_GAIN)),
            max_rate: Vector3::from(v.array::<3>(MAX_RATE)),
        },
        thrust_accel_min: v.real(THRUST_ACCEL_MIN),
        thrust_accel_max: v.real(THRUST_ACCEL_MAX),
        gravity: v.real(GRAVITY),
    }
}

impl Unit for LinearTransitionUnit {
    fn model_info() -> ModelInfo {
        set_defaults(ModelInfo::new("linear_transition", ABOUT).vars(VARIABLES))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let params = read_params(setup.values);
        let controller = LinearTransition::new(params).map_err(|e| Error::new(e.to_string()))?;
        Ok(LinearTransitionUnit {
            controller,
            clock: SampleClock::new(setup.start_time, params.sample_period),
            warned_zero_attitude: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl LinearTransitionUnit {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let m = Measurement {
            position: Vector3::from(v.array::<3>(POSITION)),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude: unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log),
        };
        let c = self.controller.step(t, &m);
        let q = c.attitude_ref.quaternion();
        v.set_real(THRUST_ACCEL_CMD, c.thrust_accel);
        v.set_array(ANGULAR_VELOCITY_CMD, c.angular_velocity.as_slice());
        v.set_array(POSITION_REF, c.position_ref.as_slice());
        v.set_array(ATTITUDE_REF, &[q.w, q.i, q.j, q.k]);
        v.set_real(PITCH_REF, c.pitch_ref);
        v.set_integer(PHASE, c.phase as i32);
    }
}

export_fmi2!(LinearTransitionUnit);
