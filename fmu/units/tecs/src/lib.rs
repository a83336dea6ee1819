//! `tecs`: the TECS baseline of Lu et al. 2023 §8.3.2 as a sampled controller,
//! `vtol_controllers::tailsitter::tecs::TecsController`: PX4's total energy control (thrust
//! from the total energy rate, pitch from the energy balance rate), L1 guidance onto a loiter
//! circle (bank set-point) and the shared attitude loop, giving the thrust-acceleration and
//! body-rate commands of `rate_controller` in place of flatness + MPC.
//!
//! Besides the commands it outputs a reference for the error metrics (`[reference] kind =
//! "recorded", source = "tecs"`): `position_ref`, the closest point of the circle at the
//! commanded altitude, and `attitude_ref`, the attitude set-point.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::tailsitter::attitude::AttitudeLoop;
use vtol_controllers::tailsitter::l1::{L1Params, Loiter};
use vtol_controllers::tailsitter::tecs::{NavState, TecsConfig, TecsController, TecsParams};
use vtol_models::limits;

const ABOUT: &str = "TECS baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.2; PX4's TECS and L1): thrust acceleration from the total energy rate error, pitch from the energy balance rate error, bank from L1 loiter guidance, body rates from the attitude loop with a coordinated-turn feed-forward";

/// The unit's variables, one declaration each; value references follow the order. The
/// parameter defaults (`TecsConfig::default()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, real};
    use vtol_controllers::tailsitter::attitude::AttitudeLoop;
    use vtol_controllers::tailsitter::l1::{L1Params, Loiter};
    use vtol_controllers::tailsitter::tecs::{TecsConfig, TecsParams};
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    const XYZ: &[&str] = &["x", "y", "z"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    /// Every input: each sample of the controller reads all of them.
    const INPUTS: &[Span] = &[
        POSITION.span(),
        VELOCITY.span(),
        ATTITUDE.span(),
        AIRSPEED.span(),
    ];
    /// A held output of the inputs.
    const fn out(name: &'static str, unit: &'static str) -> Var {
        real(name, unit).discrete_output().depends_on(INPUTS)
    }

    /// Measured position, world NED
    pub const POSITION: Var = real("position", "m")
        .input()
        .vector(3)
        .range(&limits::POSITION)
        .components(NED);
    /// Measured inertial velocity, world NED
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
    /// Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)
    pub const AIRSPEED: Var = real("airspeed", "m/s")
        .input()
        .start(18.0)
        .range(&limits::VELOCITY);
    /// Thrust acceleration command a_T for rate_controller.thrust_accel_cmd: trim plus the total
    /// energy loop
    pub const THRUST_ACCEL_CMD: Var = out("thrust_accel_cmd", "m/s2");
    /// Body-rate command for rate_controller.angular_velocity_cmd (attitude loop plus
    /// coordinated-turn feed-forward)
    pub const ANGULAR_VELOCITY_CMD: Var = out("angular_velocity_cmd", "rad/s")
        .vector(3)
        .components(XYZ);
    /// Closest point of the loiter circle at the commanded altitude
    pub const POSITION_REF: Var = out("position_ref", "m").vector(3).components(NED);
    /// Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z)
    pub const ATTITUDE_REF: Var = out("attitude_ref", "1").vector(4).components(WXYZ);
    /// Pitch set-point of the energy balance loop (nose above the horizon)
    pub const PITCH_SETPOINT: Var = out("pitch_setpoint", "rad");
    /// Bank set-point atan(a_lat / g) of the L1 guidance
    pub const BANK_SETPOINT: Var = out("bank_setpoint", "rad");
    /// Heading set-point: the heading of the measured nose (yaw left to turn coordination)
    pub const HEADING_SETPOINT: Var = out("heading_setpoint", "rad");
    /// Altitude reference minus altitude, h_ref - h
    pub const ALTITUDE_ERROR: Var = out("altitude_error", "m");
    /// Airspeed of the TECS filter (pitot corrected by cos pitch_trim)
    pub const AIRSPEED_FILTERED: Var = out("airspeed_filtered", "m/s");
    /// Specific total energy error g (h_ref - h) + (V_sp^2 - V^2)/2
    pub const TOTAL_ENERGY_ERROR: Var = out("total_energy_error", "m2/s2");
    /// Specific energy balance error
    pub const BALANCE_ENERGY_ERROR: Var = out("balance_energy_error", "m2/s2");
    /// Specific total energy rate error (drives the thrust)
    pub const TOTAL_ENERGY_RATE_ERROR: Var = out("total_energy_rate_error", "m2/s3");
    /// Specific energy balance rate error (drives the pitch)
    pub const BALANCE_ENERGY_RATE_ERROR: Var = out("balance_energy_rate_error", "m2/s3");
    /// Horizontal distance from the circle, outside positive
    pub const CROSS_TRACK_ERROR: Var = out("cross_track_error", "m");
    /// Loiter centre, world NED; its z sets the commanded altitude h = -z
    #[vr(40)]
    pub const CENTER: Var = real("center", "m")
        .parameter()
        .vector(3)
        .range(&limits::POSITION)
        .components(NED);
    /// Loiter radius
    pub const RADIUS: Var = real("radius", "m").parameter().range(&Loiter::RADIUS);
    /// +1 clockwise seen from above (right-hand turns), -1 counter-clockwise
    pub const DIRECTION: Var = real("direction", "1").parameter().min(-1.0).max(1.0);
    /// Airspeed set-point
    pub const AIRSPEED_SETPOINT: Var = real("airspeed_setpoint", "m/s")
        .parameter()
        .range(&TecsConfig::AIRSPEED);
    /// Sample period of the controller
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(0.01)
        .range(&limits::SAMPLE_PERIOD);
    // The energy loops (TecsParams), named after their PX4 parameters.
    /// Altitude time constant: height-rate set-point = altitude error / it (PX4 FW_T_TIME_CONST)
    pub const TIME_CONSTANT: Var = real("time_constant", "s")
        .parameter()
        .range(&TecsParams::TIME_CONSTANT);
    /// Airspeed time constant: airspeed-rate set-point = airspeed error / it (PX4 FW_T_TAS_TC)
    pub const AIRSPEED_TIME_CONSTANT: Var = real("airspeed_time_constant", "s")
        .parameter()
        .range(&TecsParams::TIME_CONSTANT);
    /// Damping of the total energy loop on the total energy rate error (PX4 FW_T_THR_DAMP)
    pub const THROTTLE_DAMPING: Var = real("throttle_damping", "1")
        .parameter()
        .range(&TecsParams::GAIN);
    /// Integrator gain of the total energy loop (PX4 FW_T_I_GAIN_THR)
    pub const INTEGRATOR_GAIN_THROTTLE: Var = real("integrator_gain_throttle", "1/s")
        .parameter()
        .range(&TecsParams::GAIN);
    /// Integrator gain of the energy balance loop (PX4 FW_T_I_GAIN_PIT)
    pub const INTEGRATOR_GAIN_PITCH: Var = real("integrator_gain_pitch", "1/s")
        .parameter()
        .range(&TecsParams::GAIN);
    /// Damping of the energy balance loop on the balance rate error (PX4 FW_T_PTCH_DAMP)
    pub const PITCH_DAMPING: Var = real("pitch_damping", "1")
        .parameter()
        .range(&TecsParams::GAIN);
    /// Climb rate at full thrust and largest climb demand (PX4 FW_T_CLMB_MAX)
    pub const CLIMB_RATE_MAX: Var = real("climb_rate_max", "m/s")
        .parameter()
        .range(&TecsParams::RATE);
    /// Largest sink demand (PX4 FW_T_SINK_MAX)
    pub const SINK_RATE_MAX: Var = real("sink_rate_max", "m/s")
        .parameter()
        .range(&TecsParams::RATE);
    /// Sink rate at idle thrust (PX4 FW_T_SINK_MIN)
    pub const SINK_RATE_MIN: Var = real("sink_rate_min", "m/s")
        .parameter()
        .range(&TecsParams::RATE);
    /// 0: pitch holds altitude, 2: pitch holds airspeed, 1: both (PX4 FW_T_SPDWEIGHT)
    pub const SPEED_WEIGHT: Var = real("speed_weight", "1")
        .parameter()
        .range(&TecsParams::SPEED_WEIGHT);
    /// Natural frequency of the airspeed filter (PX4 FW_T_SPD_OMEGA)
    pub const AIRSPEED_FILTER_OMEGA: Var = real("airspeed_filter_omega", "rad/s")
        .parameter()
        .range(&TecsParams::OMEGA);
    /// Total energy rate added per unit load factor above 1 in turns (PX4 FW_T_RLL2THR)
    pub const ROLL_TO_THRUST: Var = real("roll_to_thrust", "m2/s3")
        .parameter()
        .range(&TecsParams::ROLL_TO_THRUST);
    /// Thrust acceleration of level flight at the airspeed set-point (PX4 FW_THR_TRIM)
    pub const THRUST_TRIM: Var = real("thrust_trim", "m/s2")
        .parameter()
        .range(&TecsParams::THRUST);
    /// Smallest thrust acceleration command (PX4 FW_THR_MIN)
    pub const THRUST_MIN: Var = real("thrust_min", "m/s2")
        .parameter()
        .range(&TecsParams::THRUST);
    /// Largest thrust acceleration command (PX4 FW_THR_MAX)
    pub const THRUST_MAX: Var = real("thrust_max", "m/s2")
        .parameter()
        .range(&TecsParams::THRUST);
    /// Nose elevation of level flight at the airspeed set-point (PX4 FW_PSP_OFF; 13 deg at 18 m/s,
    /// Lu Fig. 15); the pitot is corrected by its cosine
    pub const PITCH_TRIM: Var = real("pitch_trim", "rad")
        .parameter()
        .range(&TecsParams::PITCH);
    /// Lowest pitch set-point (PX4 FW_P_LIM_MIN)
    pub const PITCH_MIN: Var = real("pitch_min", "rad")
        .parameter()
        .range(&TecsParams::PITCH);
    /// Highest pitch set-point (PX4 FW_P_LIM_MAX)
    pub const PITCH_MAX: Var = real("pitch_max", "rad")
        .parameter()
        .range(&TecsParams::PITCH);
    /// Gravity |g|
    pub const GRAVITY: Var = real("gravity", "m/s2")
        .parameter()
        .range(&TecsParams::GRAVITY);
    /// L1 period (PX4 FW_L1_PERIOD)
    pub const L1_PERIOD: Var = real("l1_period", "s").parameter().range(&L1Params::PERIOD);
    /// L1 damping (PX4 FW_L1_DAMPING)
    pub const L1_DAMPING: Var = real("l1_damping", "1")
        .parameter()
        .range(&L1Params::DAMPING);
    /// Largest bank set-point (PX4 FW_R_LIM)
    pub const BANK_MAX: Var = real("bank_max", "rad")
        .parameter()
        .range(&L1Params::BANK_MAX);
    /// Attitude loop gains per body axis, (rad/s)/rad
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
        .components(XYZ);
}

fn tecs_params(v: &Values) -> TecsParams {
    TecsParams {
        time_constant: v.real(TIME_CONSTANT),
        airspeed_time_constant: v.real(AIRSPEED_TIME_CONSTANT),
        throttle_damping: v.real(THROTTLE_DAMPING),
        integrator_gain_throttle: v.real(INTEGRATOR_GAIN_THROTTLE),
        integrator_gain_pitch: v.real(INTEGRATOR_GAIN_PITCH),
        pitch_damping: v.real(PITCH_DAMPING),
        climb_rate_max: v.real(CLIMB_RATE_MAX),
        sink_rate_max: v.real(SINK_RATE_MAX),
        sink_rate_min: v.real(SINK_RATE_MIN),
        speed_weight: v.real(SPEED_WEIGHT),
        airspeed_filter_omega: v.real(AIRSPEED_FILTER_OMEGA),
        roll_to_thrust: v.real(ROLL_TO_THRUST),
        thrust_trim: v.real(THRUST_TRIM),
        thrust_min: v.real(THRUST_MIN),
        thrust_max: v.real(THRUST_MAX),
        pitch_trim: v.real(PITCH_TRIM),
        pitch_min: v.real(PITCH_MIN),
        pitch_max: v.real(PITCH_MAX),
        gravity: v.real(GRAVITY),
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TecsUnit {
    controller: TecsController,
    clock: SampleClock,
    sample_period: f64,
    warned_zero_attitude: bool,
}

impl Unit for TecsUnit {
    fn model_info() -> ModelInfo {
        set_defaults(ModelInfo::new("tecs", ABOUT).vars(VARIABLES))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let sample_period = v.real(SAMPLE_PERIOD);
        limits::check_field("sample_period", sample_period, &limits::SAMPLE_PERIOD, "s")
            .map_err(|e| Error::new(e.to_string()))?;
        let config = TecsConfig {
            tecs: tecs_params(v),
            l1: L1Params {
                period: v.real(L1_PERIOD),
                damping: v.real(L1_DAMPING),
                bank_max: v.real(BANK_MAX),
            },
            loiter: Loiter {
                center: Vector3::from(v.array::<3>(CENTER)),
                radius: v.real(RADIUS),
                direction: v.real(DIRECTION),
            },
            airspeed_setpoint: v.real(AIRSPEED_SETPOINT),
            attitude: AttitudeLoop {
                gain: Vector3::from(v.array::<3>(ATTITUDE_GAIN)),
                max_rate: Vector3::from(v.array::<3>(MAX_RATE)),
            },
        };
        let controller = TecsController::new(config).map_err(|e| Error::new(e.to_string()))?;
        Ok(TecsUnit {
            controller,
            clock: SampleClock::new(setup.start_time, sample_period),
            sample_period,
            warned_zero_attitude: false,
        })
    }

    fmu_export::sample_and_hold!();
}

/// The parameters' start values: the defaults of the library.
fn set_defaults(info: ModelInfo) -> ModelInfo {
    let d = TecsConfig::default();
    let t = d.tecs;
    info.set_starts(CENTER, d.loiter.center.as_slice())
        .set_start(RADIUS, d.loiter.radius)
        .set_start(DIRECTION, d.loiter.direction)
        .set_start(AIRSPEED_SETPOINT, d.airspeed_setpoint)
        .set_start(TIME_CONSTANT, t.time_constant)
        .set_start(AIRSPEED_TIME_CONSTANT, t.airspeed_time_constant)
        .set_start(THROTTLE_DAMPING, t.throttle_damping)
        .set_start(INTEGRATOR_GAIN_THROTTLE, t.integrator_gain_throttle)
        .set_start(INTEGRATOR_GAIN_PITCH, t.integrator_gain_pitch)
        .set_start(PITCH_DAMPING, t.pitch_damping)
        .set_start(CLIMB_RATE_MAX, t.climb_rate_max)
        .set_start(SINK_RATE_MAX, t.sink_rate_max)
        .set_start(SINK_RATE_MIN, t.sink_rate_min)
        .set_start(SPEED_WEIGHT, t.speed_weight)
        .set_start(AIRSPEED_FILTER_OMEGA, t.airspeed_filter_omega)
        .set_start(ROLL_TO_THRUST, t.roll_to_thrust)
        .set_start(THRUST_TRIM, t.thrust_trim)
        .set_start(THRUST_MIN, t.thrust_min)
        .set_start(THRUST_MAX, t.thrust_max)
        .set_start(PITCH_TRIM, t.pitch_trim)
        .set_start(PITCH_MIN, t.pitch_min)
        .set_start(PITCH_MAX, t.pitch_max)
        .set_start(GRAVITY, t.gravity)
        .set_start(L1_PERIOD, d.l1.period)
        .set_start(L1_DAMPING, d.l1.damping)
        .set_start(BANK_MAX, d.l1.bank_max)
        .set_starts(ATTITUDE_GAIN, d.attitude.gain.as_slice())
        .set_starts(MAX_RATE, d.attitude.max_rate.as_slice())
}

impl TecsUnit {
    fn sample(&mut self, _t: f64, v: &mut Values, log: &Log) {
        let state = NavState {
            position: Vector3::from(v.array::<3>(POSITION)),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude: unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log),
        };
        // The start sample reads the master's start values, not the plant's start state
        // (`TecsController::preview`): answer it without seeding the loops' memory.
        let airspeed = v.real(AIRSPEED);
        let out = if self.clock.samples() == 0 {
            self.controller
                .preview(self.sample_period, &state, airspeed)
        } else {
            self.controller.step(self.sample_period, &state, airspeed)
        };
        let d = &out.diagnostics;
        let q = d.attitude_ref.quaternion();
        v.set_real(THRUST_ACCEL_CMD, out.thrust_accel);
        v.set_array(ANGULAR_VELOCITY_CMD, out.angular_velocity.as_slice());
        v.set_array(POSITION_REF, d.position_ref.as_slice());
        v.set_array(ATTITUDE_REF, &[q.w, q.i, q.j, q.k]);
        v.set_real(PITCH_SETPOINT, d.energy.pitch);
        v.set_real(BANK_SETPOINT, d.guidance.bank);
        v.set_real(HEADING_SETPOINT, d.heading);
        v.set_real(ALTITUDE_ERROR, d.energy.altitude_ref + state.position.z);
        v.set_real(AIRSPEED_FILTERED, self.controller.energy_loops().airspeed());
        v.set_real(TOTAL_ENERGY_ERROR, d.energy.total_error);
        v.set_real(BALANCE_ENERGY_ERROR, d.energy.balance_error);
        v.set_real(TOTAL_ENERGY_RATE_ERROR, d.energy.total_rate_error);
        v.set_real(BALANCE_ENERGY_RATE_ERROR, d.energy.balance_rate_error);
        v.set_real(CROSS_TRACK_ERROR, d.guidance.cross_track_error);
    }
}

export_fmi2!(TecsUnit);
