//! `rate_controller`: the low-level loop of Lu et al. §8.1 — one PID per body axis on the
//! rate error, sampled at 400 Hz, thrust by `thr = k_T a_T` with `k_T = thr_h / 9.81`, mixed
//! into the four motor commands (`vtol_controllers::rate`). Outputs are held between samples.

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, boolean, export_fmi2, real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::rate::{AirspeedSchedule, RateController, RateParams, SCHEDULE_POINTS};
use vtol_models::limits;

const ANGULAR_VELOCITY_CMD: Vr = 0;
const THRUST_ACCEL_CMD: Vr = 3;
const ANGULAR_VELOCITY: Vr = 4;
const AIRSPEED: Vr = 7;
const MOTOR_COMMAND: Vr = 10;
const TORQUE_CMD: Vr = 14;
const SATURATED: Vr = 17;
const SAMPLE_PERIOD: Vr = 30;
const KP: Vr = 31;
const KI: Vr = 34;
const KD: Vr = 37;
const SETPOINT_WEIGHT: Vr = 40;
const D_FILTER: Vr = 43;
const INTEGRATOR_LIMIT: Vr = 44;
const MAX_TORQUE: Vr = 47;
const HOVER_THROTTLE: Vr = 50;
const PROPULSION: Vr = 60;
const AIRSPEED_BLEND: Vr = 100;
const AIRSPEED_MIN: Vr = 101;
const SCHEDULE_AIRSPEED: Vr = 102;
const AERO_DAMPING: Vr = 107;
const PITCH_STIFFNESS: Vr = 122;
const ALPHA_WASHOUT: Vr = 127;
const N: usize = SCHEDULE_POINTS;

const XYZ: &[&str] = &["x", "y", "z"];

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RateLoop {
    controller: RateController,
    clock: SampleClock,
}

impl Unit for RateLoop {
    fn model_info() -> ModelInfo {
        let p = RateParams::honghu();
        let inputs: Vec<Vr> = (ANGULAR_VELOCITY_CMD..=AIRSPEED).collect();
        let a = p.airspeed;
        let info = ModelInfo::new(
            "rate_controller",
            "Low-level rate controller (Lu et al. 2023, sec. 8.1): PID per body axis at 400 Hz, thr = k_T a_T, X mixing into four motor commands",
        )
        .var(real("angular_velocity_cmd", ANGULAR_VELOCITY_CMD, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Commanded body rates (from the MPC)"))
        .var(real("thrust_accel_cmd", THRUST_ACCEL_CMD, "m/s2").input().start(9.81).range(&limits::ACCELERATION).describe("Commanded thrust acceleration a_T (from the MPC)"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Measured body rates (gyro)"))
        .var(real("airspeed", AIRSPEED, "m/s").input().range(&AirspeedSchedule::AIRSPEED).describe("Measured airspeed (from aero.airspeed); schedules the compensation of the airframe's rate-induced moments. 0 (unconnected) = hover"))
        .var(real("motor_command", MOTOR_COMMAND, "1").discrete_output().vector(4).depends_on(inputs.clone()).describe("Throttle of each motor, 0..1"))
        .var(real("torque_cmd", TORQUE_CMD, "1").discrete_output().vector(3).components(XYZ).depends_on(inputs.clone()).describe("Normalized torque of the PID loops, -1..1"))
        .var(boolean("saturated", SATURATED, false).discrete_output().depends_on(inputs).describe("The mixer had to scale torque or move the thrust to keep the motors in 0..1"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(p.sample_period).range(&limits::SAMPLE_PERIOD).describe("Sample period (400 Hz nominal, 1 kHz ideal)"))
        .var(real("kp", KP, "s/rad").parameter().starts(&p.kp).range(&RateParams::KP).components(XYZ).describe("Proportional gains, normalized torque per rad/s"))
        .var(real("ki", KI, "1/rad").parameter().starts(&p.ki).range(&RateParams::KI).components(XYZ).describe("Integral gains, normalized torque per rad"))
        .var(real("kd", KD, "s2/rad").parameter().starts(&p.kd).range(&RateParams::KD).components(XYZ).describe("Derivative gains (on the measurement), normalized torque per rad/s2"))
        .var(real("setpoint_weight", SETPOINT_WEIGHT, "1").parameter().starts(&p.setpoint_weight).range(&RateParams::SETPOINT_WEIGHT).components(XYZ).describe("Command prefilter weight b of (b s + z)/(s + z); 1 = plain PID"))
        .var(real("d_filter", D_FILTER, "s").parameter().start(p.d_filter).range(&RateParams::D_FILTER).describe("Time constant of the derivative filter (0 = unfiltered)"))
        .var(real("integrator_limit", INTEGRATOR_LIMIT, "1").parameter().starts(&p.integrator_limit).range(&RateParams::INTEGRATOR_LIMIT).components(XYZ).describe("Bound on each integrator, normalized torque"))
        .var(real("max_torque", MAX_TORQUE, "N.m").parameter().starts(&p.max_torque).range(&RateParams::MAX_TORQUE).components(XYZ).describe("Torque per unit normalized torque (the authority at hover thrust)"))
        .var(real("hover_throttle", HOVER_THROTTLE, "1").parameter().start(p.hover_throttle).range(&RateParams::HOVER_THROTTLE).describe("Throttle at hover thr_h (Hong Hu: 0.43); k_T = thr_h / 9.81"))
        .var(real("airspeed_blend", AIRSPEED_BLEND, "1").parameter().start(a.blend).range(&AirspeedSchedule::BLEND).describe("Weight 0..1 of the airspeed compensation (0 = the hover loop at every airspeed)"))
        .var(real("airspeed_min", AIRSPEED_MIN, "m/s").parameter().start(a.airspeed_min).range(&AirspeedSchedule::AIRSPEED).describe("Hover band: at and below this airspeed the loop is exactly the hover loop"))
        .var(real("schedule_airspeed", SCHEDULE_AIRSPEED, "m/s").parameter().starts(&a.breakpoints).range(&AirspeedSchedule::AIRSPEED).describe("Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in between, held beyond)"))
        .var(real("aero_damping", AERO_DAMPING, "N.m.s").parameter().matrix(N, 3).starts(a.damping.as_flattened()).range(&AirspeedSchedule::DERIVATIVE).describe("Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|, c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop"))
        .var(real("pitch_stiffness", PITCH_STIFFNESS, "N.m").parameter().vector(N).starts(&a.pitch_stiffness).range(&AirspeedSchedule::DERIVATIVE).describe("Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is thrust-borne)"))
        .var(real("alpha_washout", ALPHA_WASHOUT, "1/s").parameter().vector(N).starts(&a.alpha_washout).range(&AirspeedSchedule::DERIVATIVE).describe("Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns after a pitch rotation, at each breakpoint"));
        unit_params::propulsion::declare(info, PROPULSION)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = RateParams {
            sample_period: v.real(SAMPLE_PERIOD),
            kp: v.array(KP),
            ki: v.array(KI),
            kd: v.array(KD),
            setpoint_weight: v.array(SETPOINT_WEIGHT),
            d_filter: v.real(D_FILTER),
            integrator_limit: v.array(INTEGRATOR_LIMIT),
            max_torque: v.array(MAX_TORQUE),
            hover_throttle: v.real(HOVER_THROTTLE),
            propulsion: unit_params::propulsion::read(v, PROPULSION)?,
            airspeed: AirspeedSchedule {
                blend: v.real(AIRSPEED_BLEND),
                airspeed_min: v.real(AIRSPEED_MIN),
                breakpoints: v.array(SCHEDULE_AIRSPEED),
                damping: std::array::from_fn(|k| v.array(AERO_DAMPING + 3 * k as Vr)),
                pitch_stiffness: v.array(PITCH_STIFFNESS),
                alpha_washout: v.array(ALPHA_WASHOUT),
            },
        };
        let controller = RateController::new(params).map_err(|e| Error::new(e.to_string()))?;
        Ok(RateLoop {
            controller,
            clock: SampleClock::new(setup.start_time, params.sample_period),
        })
    }

    fmu_export::sample_and_hold!();
}

impl RateLoop {
    fn sample(&mut self, _t: f64, v: &mut Values, _log: &Log) {
        let out = self.controller.update_at_airspeed(
            &Vector3::from(v.array::<3>(ANGULAR_VELOCITY_CMD)),
            v.real(THRUST_ACCEL_CMD),
            &Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
            v.real(AIRSPEED),
        );
        v.set_array(MOTOR_COMMAND, &out.motor_command);
        v.set_array(TORQUE_CMD, out.torque_cmd.as_slice());
        v.set_boolean(SATURATED, out.saturated);
    }
}

export_fmi2!(RateLoop);
