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

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, integer, real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::tailsitter::attitude::AttitudeLoop;
use vtol_controllers::tailsitter::linear_transition::{
    self as lt, AltitudeGains, HoverGains, LinearTransition, LinearTransitionParams, Measurement,
    Schedule,
};
use vtol_models::limits;

const POSITION: Vr = 0;
const VELOCITY: Vr = 3;
const ATTITUDE: Vr = 6;
const THRUST_ACCEL_CMD: Vr = 10;
const ANGULAR_VELOCITY_CMD: Vr = 11;
const POSITION_REF: Vr = 14;
const ATTITUDE_REF: Vr = 17;
const PITCH_REF: Vr = 21;
const PHASE: Vr = 22;
const SAMPLE_PERIOD: Vr = 30;
const START_POSITION: Vr = 31;
const HEADING: Vr = 34;
const ALTITUDE: Vr = 35;
const TRANSITION_START: Vr = 36;
const RAMP_DURATION: Vr = 37;
const LEVEL_DURATION: Vr = 38;
const RAMP_DURATION_BACK: Vr = 39;
const LEVEL_PITCH: Vr = 40;
const ALTITUDE_KP: Vr = 41;
const ALTITUDE_KI: Vr = 42;
const ALTITUDE_KD: Vr = 43;
const ALTITUDE_INTEGRAL_LIMIT: Vr = 44;
const POSITION_GAIN: Vr = 45;
const VELOCITY_GAIN: Vr = 46;
const VELOCITY_INTEGRAL_GAIN: Vr = 47;
const MAX_SPEED: Vr = 48;
const MAX_TILT: Vr = 49;
const ATTITUDE_GAIN: Vr = 50;
const MAX_RATE: Vr = 53;
const THRUST_ACCEL_MIN: Vr = 56;
const THRUST_ACCEL_MAX: Vr = 57;
const GRAVITY: Vr = 58;

const NED: &[&str] = &["north", "east", "down"];
const XYZ: &[&str] = &["x", "y", "z"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

const ABOUT: &str = "Linear-transition baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.1; Lyu et al. 2017b): hover position loop, pitch set-point ramped linearly between 90 deg and level_pitch, altitude PID on the thrust, attitude P loop to body-rate commands";
const ABOUT_POSITION_REF: &str = "Commanded position, world NED: the hover set-point, or (phases 1-3) the point of the line at the commanded altitude abreast of the vehicle";
const ABOUT_PHASE: &str = "0 hover, 1 forward transition, 2 level flight, 3 backward transition, 4 hover where the backward transition ended";
const ABOUT_START: &str =
    "Start of the forward transition (may be negative: a flight that starts in level flight)";
const ABOUT_THRUST: &str =
    "Commanded thrust acceleration a_T along the nose (to rate_controller.thrust_accel_cmd)";

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LinearTransitionUnit {
    controller: LinearTransition,
    clock: SampleClock,
    warned_zero_attitude: bool,
}

fn declare_outputs(info: ModelInfo) -> ModelInfo {
    let inputs: Vec<Vr> = (POSITION..ATTITUDE + 4).collect();
    info.var(real("thrust_accel_cmd", THRUST_ACCEL_CMD, "m/s2").discrete_output().depends_on(inputs.clone()).describe(ABOUT_THRUST))
        .var(real("angular_velocity_cmd", ANGULAR_VELOCITY_CMD, "rad/s").discrete_output().vector(3).components(XYZ).depends_on(inputs.clone()).display_unit("deg/s").describe("Commanded body rates (to rate_controller.angular_velocity_cmd)"))
        .var(real("position_ref", POSITION_REF, "m").discrete_output().vector(3).components(NED).depends_on(inputs.clone()).describe(ABOUT_POSITION_REF))
        .var(real("attitude_ref", ATTITUDE_REF, "1").discrete_output().vector(4).components(WXYZ).depends_on(inputs.clone()).describe("Attitude set-point (w, x, y, z), body to world"))
        .var(real("pitch_ref", PITCH_REF, "rad").discrete_output().depends_on(inputs.clone()).display_unit("deg").describe("Scheduled pitch of the nose above the horizon: 90 deg in hover, the linear ramps, level_pitch in level flight"))
        .var(integer("phase", PHASE, 0).discrete_output().depends_on(inputs).describe(ABOUT_PHASE))
}

fn declare_schedule(info: ModelInfo) -> ModelInfo {
    let d = LinearTransitionParams::default();
    let s = d.schedule;
    info.var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(d.sample_period).range(&limits::SAMPLE_PERIOD).describe("Sample period of the controller"))
        .var(real("start_position", START_POSITION, "m").parameter().starts(d.start_position.as_slice()).range(&limits::POSITION).components(NED).describe("Start of the line and first hover position, world NED (down is replaced by -altitude)"))
        .var(real("heading", HEADING, "rad").parameter().start(d.heading).range(&limits::HEADING).display_unit("deg").describe("Direction of the line and of the nose in the transitions, from north towards east"))
        .var(real("altitude", ALTITUDE, "m").parameter().start(d.altitude).range(&lt::ALTITUDE).describe("Commanded altitude (position z = -altitude)"))
        .var(real("transition_start", TRANSITION_START, "s").parameter().start(s.transition_start).range(&limits::TIME).describe(ABOUT_START))
        .var(real("ramp_duration", RAMP_DURATION, "s").parameter().start(s.ramp_duration).range(&lt::RAMP_DURATION).describe("Duration of the forward pitch ramp, 90 deg to level_pitch"))
        .var(real("level_duration", LEVEL_DURATION, "s").parameter().start(s.level_duration).range(&limits::DURATION).describe("Duration of level flight between the ramps"))
        .var(real("ramp_duration_back", RAMP_DURATION_BACK, "s").parameter().start(s.ramp_duration_back).range(&lt::RAMP_DURATION).describe("Duration of the backward pitch ramp, level_pitch to 90 deg"))
        .var(real("level_pitch", LEVEL_PITCH, "rad").parameter().start(s.level_pitch).range(&lt::LEVEL_PITCH).display_unit("deg").describe("Pitch of level flight (13 deg at 18 m/s, Lu et al. Fig. 15)"))
}

fn declare_gains(info: ModelInfo) -> ModelInfo {
    let d = LinearTransitionParams::default();
    let (a, h) = (d.altitude_gains, d.hover);
    info.var(real("altitude_kp", ALTITUDE_KP, "1/s2").parameter().start(a.kp).range(&lt::GAIN).describe("Altitude PID: vertical acceleration per m of altitude error"))
        .var(real("altitude_ki", ALTITUDE_KI, "1/s3").parameter().start(a.ki).range(&lt::GAIN).describe("Altitude PID: gain on the integral of the altitude error"))
        .var(real("altitude_kd", ALTITUDE_KD, "1/s").parameter().start(a.kd).range(&lt::GAIN).describe("Altitude PID: damping on the measured climb rate"))
        .var(real("altitude_integral_limit", ALTITUDE_INTEGRAL_LIMIT, "m/s2").parameter().start(a.integral_limit).range(&lt::INTEGRAL_LIMIT).describe("Bound of the altitude PID's integral term"))
        .var(real("position_gain", POSITION_GAIN, "1/s").parameter().start(h.position).range(&lt::GAIN).describe("Hover: horizontal velocity set-point per m of position error"))
        .var(real("velocity_gain", VELOCITY_GAIN, "1/s").parameter().start(h.velocity).range(&lt::GAIN).describe("Hover: horizontal acceleration per m/s of velocity error"))
        .var(real("velocity_integral_gain", VELOCITY_INTEGRAL_GAIN, "1/s2").parameter().start(h.velocity_integral).range(&lt::GAIN).describe("Hover: gain on the integral of the velocity error"))
        .var(real("max_speed", MAX_SPEED, "m/s").parameter().start(h.max_speed).range(&lt::MAX_SPEED).describe("Hover: largest horizontal speed the position loop asks for"))
        .var(real("max_tilt", MAX_TILT, "rad").parameter().start(h.max_tilt).range(&lt::MAX_TILT).display_unit("deg").describe("Hover: largest tilt of the thrust axis from the vertical"))
        .var(real("attitude_gain", ATTITUDE_GAIN, "1/s").parameter().starts(d.attitude.gain.as_slice()).range(&AttitudeLoop::GAIN).components(XYZ).describe("Attitude P loop: body rate per rad of attitude error"))
        .var(real("max_rate", MAX_RATE, "rad/s").parameter().starts(d.attitude.max_rate.as_slice()).range(&AttitudeLoop::MAX_RATE).components(XYZ).display_unit("deg/s").describe("Largest body-rate command per axis"))
        .var(real("thrust_accel_min", THRUST_ACCEL_MIN, "m/s2").parameter().start(d.thrust_accel_min).range(&lt::THRUST_ACCEL).describe("Lower bound of thrust_accel_cmd"))
        .var(real("thrust_accel_max", THRUST_ACCEL_MAX, "m/s2").parameter().start(d.thrust_accel_max).range(&lt::THRUST_ACCEL).describe("Upper bound of thrust_accel_cmd (22.8 m/s2: full throttle of the rate loop, k_T = 0.43 / 9.81)"))
        .var(real("gravity", GRAVITY, "m/s2").parameter().start(d.gravity).range(&lt::GRAVITY).describe("Gravity (down)"))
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
        let info = ModelInfo::new("linear_transition", ABOUT)
            .var(
                real("position", POSITION, "m")
                    .input()
                    .vector(3)
                    .range(&limits::POSITION)
                    .components(NED)
                    .describe("Measured position, world NED"),
            )
            .var(
                real("velocity", VELOCITY, "m/s")
                    .input()
                    .vector(3)
                    .range(&limits::VELOCITY)
                    .components(NED)
                    .describe("Measured velocity, world NED"),
            )
            .var(
                real("attitude", ATTITUDE, "1")
                    .input()
                    .starts(&[1.0, 0.0, 0.0, 0.0])
                    .range(&limits::QUATERNION)
                    .components(WXYZ)
                    .describe("Measured attitude quaternion (w, x, y, z), body to world"),
            );
        declare_gains(declare_schedule(declare_outputs(info)))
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
