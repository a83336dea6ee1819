//! `tecs`: the TECS baseline of Lu et al. 2023 §8.3.2 as a sampled controller,
//! `vtol_controllers::tailsitter::tecs::TecsController`: PX4's total energy control (thrust
//! from the total energy rate, pitch from the energy balance rate), L1 guidance onto a loiter
//! circle (bank set-point) and the shared attitude loop, giving the thrust-acceleration and
//! body-rate commands of `rate_controller` in place of flatness + MPC.
//!
//! Besides the commands it outputs a reference for the error metrics (`[reference] kind =
//! "recorded", source = "tecs"`): `position_ref`, the closest point of the circle at the
//! commanded altitude, and `attitude_ref`, the attitude set-point.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::tailsitter::attitude::AttitudeLoop;
use vtol_controllers::tailsitter::l1::{L1Params, Loiter};
use vtol_controllers::tailsitter::tecs::{NavState, TecsConfig, TecsController, TecsParams};
use vtol_models::limits;

const POSITION: Vr = 0;
const VELOCITY: Vr = 3;
const ATTITUDE: Vr = 6;
const AIRSPEED: Vr = 10;
const THRUST_ACCEL_CMD: Vr = 11;
const ANGULAR_VELOCITY_CMD: Vr = 12;
const POSITION_REF: Vr = 15;
const ATTITUDE_REF: Vr = 18;
const PITCH_SETPOINT: Vr = 22;
const BANK_SETPOINT: Vr = 23;
const HEADING_SETPOINT: Vr = 24;
const ALTITUDE_ERROR: Vr = 25;
const AIRSPEED_FILTERED: Vr = 26;
const TOTAL_ENERGY_ERROR: Vr = 27;
const BALANCE_ENERGY_ERROR: Vr = 28;
const TOTAL_ENERGY_RATE_ERROR: Vr = 29;
const BALANCE_ENERGY_RATE_ERROR: Vr = 30;
const CROSS_TRACK_ERROR: Vr = 31;
const CENTER: Vr = 40;
const RADIUS: Vr = 43;
const DIRECTION: Vr = 44;
const AIRSPEED_SETPOINT: Vr = 45;
const SAMPLE_PERIOD: Vr = 46;
/// First of the [`TecsParams`] block, in the order of [`TECS_PARAMS`].
const TECS_BASE: Vr = 47;
const L1_PERIOD: Vr = 66;
const L1_DAMPING: Vr = 67;
const BANK_MAX: Vr = 68;
const ATTITUDE_GAIN: Vr = 69;
const MAX_RATE: Vr = 72;

const NED: &[&str] = &["north", "east", "down"];
const XYZ: &[&str] = &["x", "y", "z"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

const ABOUT: &str = "TECS baseline of the tail-sitter (Lu et al. 2023, sec. 8.3.2; PX4's TECS and L1): thrust acceleration from the total energy rate error, pitch from the energy balance rate error, bank from L1 loiter guidance, body rates from the attitude loop with a coordinated-turn feed-forward";

/// The energy-loop parameters: name, unit, description (PX4 parameter), in VR order from
/// [`TECS_BASE`].
const TECS_PARAMS: [(&str, limits::Range, &str, &str); 19] = [
    (
        "time_constant",
        TecsParams::TIME_CONSTANT,
        "s",
        "Altitude time constant: height-rate set-point = altitude error / it (PX4 FW_T_TIME_CONST)",
    ),
    (
        "airspeed_time_constant",
        TecsParams::TIME_CONSTANT,
        "s",
        "Airspeed time constant: airspeed-rate set-point = airspeed error / it (PX4 FW_T_TAS_TC)",
    ),
    (
        "throttle_damping",
        TecsParams::GAIN,
        "1",
        "Damping of the total energy loop on the total energy rate error (PX4 FW_T_THR_DAMP)",
    ),
    (
        "integrator_gain_throttle",
        TecsParams::GAIN,
        "1/s",
        "Integrator gain of the total energy loop (PX4 FW_T_I_GAIN_THR)",
    ),
    (
        "integrator_gain_pitch",
        TecsParams::GAIN,
        "1/s",
        "Integrator gain of the energy balance loop (PX4 FW_T_I_GAIN_PIT)",
    ),
    (
        "pitch_damping",
        TecsParams::GAIN,
        "1",
        "Damping of the energy balance loop on the balance rate error (PX4 FW_T_PTCH_DAMP)",
    ),
    (
        "climb_rate_max",
        TecsParams::RATE,
        "m/s",
        "Climb rate at full thrust and largest climb demand (PX4 FW_T_CLMB_MAX)",
    ),
    (
        "sink_rate_max",
        TecsParams::RATE,
        "m/s",
        "Largest sink demand (PX4 FW_T_SINK_MAX)",
    ),
    (
        "sink_rate_min",
        TecsParams::RATE,
        "m/s",
        "Sink rate at idle thrust (PX4 FW_T_SINK_MIN)",
    ),
    (
        "speed_weight",
        TecsParams::SPEED_WEIGHT,
        "1",
        "0: pitch holds altitude, 2: pitch holds airspeed, 1: both (PX4 FW_T_SPDWEIGHT)",
    ),
    (
        "airspeed_filter_omega",
        TecsParams::OMEGA,
        "rad/s",
        "Natural frequency of the airspeed filter (PX4 FW_T_SPD_OMEGA)",
    ),
    (
        "roll_to_thrust",
        TecsParams::ROLL_TO_THRUST,
        "m2/s3",
        "Total energy rate added per unit load factor above 1 in turns (PX4 FW_T_RLL2THR)",
    ),
    (
        "thrust_trim",
        TecsParams::THRUST,
        "m/s2",
        "Thrust acceleration of level flight at the airspeed set-point (PX4 FW_THR_TRIM)",
    ),
    (
        "thrust_min",
        TecsParams::THRUST,
        "m/s2",
        "Smallest thrust acceleration command (PX4 FW_THR_MIN)",
    ),
    (
        "thrust_max",
        TecsParams::THRUST,
        "m/s2",
        "Largest thrust acceleration command (PX4 FW_THR_MAX)",
    ),
    (
        "pitch_trim",
        TecsParams::PITCH,
        "rad",
        "Nose elevation of level flight at the airspeed set-point (PX4 FW_PSP_OFF; 13 deg at 18 m/s, Lu Fig. 15); the pitot is corrected by its cosine",
    ),
    (
        "pitch_min",
        TecsParams::PITCH,
        "rad",
        "Lowest pitch set-point (PX4 FW_P_LIM_MIN)",
    ),
    (
        "pitch_max",
        TecsParams::PITCH,
        "rad",
        "Highest pitch set-point (PX4 FW_P_LIM_MAX)",
    ),
    ("gravity", TecsParams::GRAVITY, "m/s2", "Gravity |g|"),
];

fn tecs_values(p: &TecsParams) -> [f64; 19] {
    [
        p.time_constant,
        p.airspeed_time_constant,
        p.throttle_damping,
        p.integrator_gain_throttle,
        p.integrator_gain_pitch,
        p.pitch_damping,
        p.climb_rate_max,
        p.sink_rate_max,
        p.sink_rate_min,
        p.speed_weight,
        p.airspeed_filter_omega,
        p.roll_to_thrust,
        p.thrust_trim,
        p.thrust_min,
        p.thrust_max,
        p.pitch_trim,
        p.pitch_min,
        p.pitch_max,
        p.gravity,
    ]
}

fn tecs_params(v: &Values) -> TecsParams {
    let r = |i: Vr| v.real(TECS_BASE + i);
    TecsParams {
        time_constant: r(0),
        airspeed_time_constant: r(1),
        throttle_damping: r(2),
        integrator_gain_throttle: r(3),
        integrator_gain_pitch: r(4),
        pitch_damping: r(5),
        climb_rate_max: r(6),
        sink_rate_max: r(7),
        sink_rate_min: r(8),
        speed_weight: r(9),
        airspeed_filter_omega: r(10),
        roll_to_thrust: r(11),
        thrust_trim: r(12),
        thrust_min: r(13),
        thrust_max: r(14),
        pitch_trim: r(15),
        pitch_min: r(16),
        pitch_max: r(17),
        gravity: r(18),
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
        let info = declare_io(ModelInfo::new("tecs", ABOUT));
        declare_parameters(info)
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

/// Inputs, commands, reference and diagnostics.
fn declare_io(info: ModelInfo) -> ModelInfo {
    let inputs: Vec<Vr> = (POSITION..=AIRSPEED).collect();
    let out = |name: &'static str, vr: Vr, unit: &'static str| {
        real(name, vr, unit)
            .discrete_output()
            .depends_on(inputs.clone())
    };
    info.var(real("position", POSITION, "m").input().vector(3).range(&limits::POSITION).components(NED).describe("Measured position, world NED"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Measured inertial velocity, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[1.0, 0.0, 0.0, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Measured attitude quaternion (w, x, y, z), body to world"))
        .var(real("airspeed", AIRSPEED, "m/s").input().start(18.0).range(&limits::VELOCITY).describe("Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)"))
        .var(out("thrust_accel_cmd", THRUST_ACCEL_CMD, "m/s2").describe("Thrust acceleration command a_T for rate_controller.thrust_accel_cmd: trim plus the total energy loop"))
        .var(out("angular_velocity_cmd", ANGULAR_VELOCITY_CMD, "rad/s").vector(3).components(XYZ).describe("Body-rate command for rate_controller.angular_velocity_cmd (attitude loop plus coordinated-turn feed-forward)"))
        .var(out("position_ref", POSITION_REF, "m").vector(3).components(NED).describe("Closest point of the loiter circle at the commanded altitude"))
        .var(out("attitude_ref", ATTITUDE_REF, "1").vector(4).components(WXYZ).describe("Attitude set-point R_z(heading) R_y(pitch) R_x(bank), (w, x, y, z)"))
        .var(out("pitch_setpoint", PITCH_SETPOINT, "rad").describe("Pitch set-point of the energy balance loop (nose above the horizon)"))
        .var(out("bank_setpoint", BANK_SETPOINT, "rad").describe("Bank set-point atan(a_lat / g) of the L1 guidance"))
        .var(out("heading_setpoint", HEADING_SETPOINT, "rad").describe("Heading set-point: the heading of the measured nose (yaw left to turn coordination)"))
        .var(out("altitude_error", ALTITUDE_ERROR, "m").describe("Altitude reference minus altitude, h_ref - h"))
        .var(out("airspeed_filtered", AIRSPEED_FILTERED, "m/s").describe("Airspeed of the TECS filter (pitot corrected by cos pitch_trim)"))
        .var(out("total_energy_error", TOTAL_ENERGY_ERROR, "m2/s2").describe("Specific total energy error g (h_ref - h) + (V_sp^2 - V^2)/2"))
        .var(out("balance_energy_error", BALANCE_ENERGY_ERROR, "m2/s2").describe("Specific energy balance error"))
        .var(out("total_energy_rate_error", TOTAL_ENERGY_RATE_ERROR, "m2/s3").describe("Specific total energy rate error (drives the thrust)"))
        .var(out("balance_energy_rate_error", BALANCE_ENERGY_RATE_ERROR, "m2/s3").describe("Specific energy balance rate error (drives the pitch)"))
        .var(out("cross_track_error", CROSS_TRACK_ERROR, "m").describe("Horizontal distance from the circle, outside positive"))
}

/// Loiter, sample period, energy loops, guidance and attitude loop.
fn declare_parameters(info: ModelInfo) -> ModelInfo {
    let d = TecsConfig::default();
    let mut info = info
        .var(
            real("center", CENTER, "m")
                .parameter()
                .vector(3)
                .starts(d.loiter.center.as_slice())
                .range(&limits::POSITION)
                .components(NED)
                .describe("Loiter centre, world NED; its z sets the commanded altitude h = -z"),
        )
        .var(
            real("radius", RADIUS, "m")
                .parameter()
                .start(d.loiter.radius)
                .range(&Loiter::RADIUS)
                .describe("Loiter radius"),
        )
        .var(
            real("direction", DIRECTION, "1")
                .parameter()
                .start(d.loiter.direction)
                .range(&(-1.0..=1.0))
                .describe("+1 clockwise seen from above (right-hand turns), -1 counter-clockwise"),
        )
        .var(
            real("airspeed_setpoint", AIRSPEED_SETPOINT, "m/s")
                .parameter()
                .start(d.airspeed_setpoint)
                .range(&TecsConfig::AIRSPEED)
                .describe("Airspeed set-point"),
        )
        .var(
            real("sample_period", SAMPLE_PERIOD, "s")
                .parameter()
                .start(0.01)
                .range(&limits::SAMPLE_PERIOD)
                .describe("Sample period of the controller"),
        );
    for (i, (value, (name, range, unit, about))) in tecs_values(&d.tecs)
        .into_iter()
        .zip(TECS_PARAMS)
        .enumerate()
    {
        info = info.var(
            real(name, TECS_BASE + i as Vr, unit)
                .parameter()
                .start(value)
                .range(&range)
                .describe(about),
        );
    }
    info.var(
        real("l1_period", L1_PERIOD, "s")
            .parameter()
            .start(d.l1.period)
            .range(&L1Params::PERIOD)
            .describe("L1 period (PX4 FW_L1_PERIOD)"),
    )
    .var(
        real("l1_damping", L1_DAMPING, "1")
            .parameter()
            .start(d.l1.damping)
            .range(&L1Params::DAMPING)
            .describe("L1 damping (PX4 FW_L1_DAMPING)"),
    )
    .var(
        real("bank_max", BANK_MAX, "rad")
            .parameter()
            .start(d.l1.bank_max)
            .range(&L1Params::BANK_MAX)
            .describe("Largest bank set-point (PX4 FW_R_LIM)"),
    )
    .var(
        real("attitude_gain", ATTITUDE_GAIN, "1/s")
            .parameter()
            .vector(3)
            .starts(d.attitude.gain.as_slice())
            .range(&AttitudeLoop::GAIN)
            .components(XYZ)
            .describe("Attitude loop gains per body axis, (rad/s)/rad"),
    )
    .var(
        real("max_rate", MAX_RATE, "rad/s")
            .parameter()
            .vector(3)
            .starts(d.attitude.max_rate.as_slice())
            .range(&AttitudeLoop::MAX_RATE)
            .components(XYZ)
            .describe("Largest body-rate command per axis"),
    )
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
