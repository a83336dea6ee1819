//! `rate_controller`: the low-level loop of Lu et al. §8.1 — one PID per body axis on the
//! rate error, sampled at 400 Hz, thrust by `thr = k_T a_T` with `k_T = thr_h / 9.81`, mixed
//! into the four motor commands (`vtol_controllers::rate`). Outputs are held between samples.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_controllers::rate::{AirspeedSchedule, RateController, RateParams};

/// The unit's variables, one declaration each; value references follow the order. The
/// defaults of the parameters are `RateParams::honghu()`, set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, block, boolean, real};
    use vtol_controllers::rate::{AirspeedSchedule, RateParams, SCHEDULE_POINTS};
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const N: u32 = SCHEDULE_POINTS as u32;
    /// Every input: a sample reads them all.
    const INPUTS: &[Span] = &[
        ANGULAR_VELOCITY_CMD.span(),
        THRUST_ACCEL_CMD.span(),
        ANGULAR_VELOCITY.span(),
        AIRSPEED.span(),
    ];

    /// Commanded body rates (from the MPC)
    pub const ANGULAR_VELOCITY_CMD: Var = real("angular_velocity_cmd", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Commanded thrust acceleration a_T (from the MPC)
    pub const THRUST_ACCEL_CMD: Var = real("thrust_accel_cmd", "m/s2")
        .input()
        .start(9.81)
        .range(&limits::ACCELERATION);
    /// Measured body rates (gyro)
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Measured airspeed (from aero.airspeed); schedules the compensation of the airframe's
    /// rate-induced moments. 0 (unconnected) = hover
    pub const AIRSPEED: Var = real("airspeed", "m/s")
        .input()
        .range(&AirspeedSchedule::AIRSPEED);
    /// Throttle of each motor, 0..1
    #[vr(10)]
    pub const MOTOR_COMMAND: Var = real("motor_command", "1")
        .discrete_output()
        .vector(4)
        .depends_on(INPUTS);
    /// Normalized torque of the PID loops, -1..1
    pub const TORQUE_CMD: Var = real("torque_cmd", "1")
        .discrete_output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// The mixer had to scale torque or move the thrust to keep the motors in 0..1
    pub const SATURATED: Var = boolean("saturated", false)
        .discrete_output()
        .depends_on(INPUTS);
    /// Sample period (400 Hz nominal, 1 kHz ideal)
    #[vr(30)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .range(&limits::SAMPLE_PERIOD);
    /// Proportional gains, normalized torque per rad/s
    pub const KP: Var = real("kp", "s/rad")
        .parameter()
        .vector(3)
        .range(&RateParams::KP)
        .components(XYZ);
    /// Integral gains, normalized torque per rad
    pub const KI: Var = real("ki", "1/rad")
        .parameter()
        .vector(3)
        .range(&RateParams::KI)
        .components(XYZ);
    /// Derivative gains (on the measurement), normalized torque per rad/s2
    pub const KD: Var = real("kd", "s2/rad")
        .parameter()
        .vector(3)
        .range(&RateParams::KD)
        .components(XYZ);
    /// Command prefilter weight b of (b s + z)/(s + z); 1 = plain PID
    pub const SETPOINT_WEIGHT: Var = real("setpoint_weight", "1")
        .parameter()
        .vector(3)
        .range(&RateParams::SETPOINT_WEIGHT)
        .components(XYZ);
    /// Time constant of the derivative filter (0 = unfiltered)
    pub const D_FILTER: Var = real("d_filter", "s")
        .parameter()
        .range(&RateParams::D_FILTER);
    /// Bound on each integrator, normalized torque
    pub const INTEGRATOR_LIMIT: Var = real("integrator_limit", "1")
        .parameter()
        .vector(3)
        .range(&RateParams::INTEGRATOR_LIMIT)
        .components(XYZ);
    /// Torque per unit normalized torque (the authority at hover thrust)
    pub const MAX_TORQUE: Var = real("max_torque", "N.m")
        .parameter()
        .vector(3)
        .range(&RateParams::MAX_TORQUE)
        .components(XYZ);
    /// Throttle at hover thr_h (Hong Hu: 0.43); k_T = thr_h / 9.81
    pub const HOVER_THROTTLE: Var = real("hover_throttle", "1")
        .parameter()
        .range(&RateParams::HOVER_THROTTLE);
    /// time_constant … spin of the mixer's rotors, shared with tailsitter_propulsion
    #[vr(60)]
    pub const PROPULSION: Var = block(unit_params::propulsion::VARIABLES);
    /// Weight 0..1 of the airspeed compensation (0 = the hover loop at every airspeed)
    #[vr(100)]
    pub const AIRSPEED_BLEND: Var = real("airspeed_blend", "1")
        .parameter()
        .range(&AirspeedSchedule::BLEND);
    /// Hover band: at and below this airspeed the loop is exactly the hover loop
    pub const AIRSPEED_MIN: Var = real("airspeed_min", "m/s")
        .parameter()
        .range(&AirspeedSchedule::AIRSPEED);
    /// Airspeed breakpoints of the schedule, strictly increasing (level trims; linear in
    /// between, held beyond)
    pub const SCHEDULE_AIRSPEED: Var = real("schedule_airspeed", "m/s")
        .parameter()
        .vector(N)
        .range(&AirspeedSchedule::AIRSPEED);
    /// Airframe rate damping per axis at each breakpoint, -dM/domega (0.5 rho V S (b2/2 |Clp|,
    /// c2/2 |Cmq|, b2/2 |Cnr|)); added back by the loop
    pub const AERO_DAMPING: Var = real("aero_damping", "N.m.s")
        .parameter()
        .matrix(N, 3)
        .range(&AirspeedSchedule::DERIVATIVE);
    /// Pitch stiffness -dM_y/dalpha at each breakpoint (wing-borne trims; 0 where the trim is
    /// thrust-borne)
    pub const PITCH_STIFFNESS: Var = real("pitch_stiffness", "N.m")
        .parameter()
        .vector(N)
        .range(&AirspeedSchedule::DERIVATIVE);
    /// Rate Z_alpha = (dL/dalpha + T cos alpha)/(m V) at which the angle of attack returns
    /// after a pitch rotation, at each breakpoint
    pub const ALPHA_WASHOUT: Var = real("alpha_washout", "1/s")
        .parameter()
        .vector(N)
        .range(&AirspeedSchedule::DERIVATIVE);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RateLoop {
    controller: RateController,
    clock: SampleClock,
}

impl Unit for RateLoop {
    fn model_info() -> ModelInfo {
        let p = RateParams::honghu();
        let a = p.airspeed;
        let info = ModelInfo::new(
            "rate_controller",
            "Low-level rate controller (Lu et al. 2023, sec. 8.1): PID per body axis at 400 Hz, thr = k_T a_T, X mixing into four motor commands",
        )
        .vars(VARIABLES)
        .set_start(SAMPLE_PERIOD, p.sample_period)
        .set_starts(KP, &p.kp)
        .set_starts(KI, &p.ki)
        .set_starts(KD, &p.kd)
        .set_starts(SETPOINT_WEIGHT, &p.setpoint_weight)
        .set_start(D_FILTER, p.d_filter)
        .set_starts(INTEGRATOR_LIMIT, &p.integrator_limit)
        .set_starts(MAX_TORQUE, &p.max_torque)
        .set_start(HOVER_THROTTLE, p.hover_throttle)
        .set_start(AIRSPEED_BLEND, a.blend)
        .set_start(AIRSPEED_MIN, a.airspeed_min)
        .set_starts(SCHEDULE_AIRSPEED, &a.breakpoints)
        .set_starts(AERO_DAMPING, a.damping.as_flattened())
        .set_starts(PITCH_STIFFNESS, &a.pitch_stiffness)
        .set_starts(ALPHA_WASHOUT, &a.alpha_washout);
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
                damping: std::array::from_fn(|k| v.array(AERO_DAMPING.row(k as u32))),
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
