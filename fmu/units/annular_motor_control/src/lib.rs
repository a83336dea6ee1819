//! `annular_motor_control`: the motor speed loops of Gill & D'Andrea (2020) §3.7, eq. (69)
//! (`vtol_controllers::annular::motor`): per rotor a PI on `Ω^cmd − Ω̂` plus the feed-forward
//! `u_ff = K_m Ω^cmd + (R_m/K_m) Q(v_A, Ω^cmd)` (the back-EMF term switchable, see the library
//! notes), clamped to `[0, supply_voltage]` with conditional integration.
//!
//! The feed-forward drag torque needs the air velocity through the rotors,
//! `v_A = −R^T v` ([`vtol_controllers::annular::motor::MotorInputs::air_velocity`]): connect
//! `velocity` to `annular_position_control.air_velocity_ref` (`v_ref − ŵ`, as the library
//! cascade does; the reference velocity itself for the paper's still air) and `attitude` to
//! the commanded attitude, or both to the estimated state. A zero `attitude` is read as the
//! identity with a warning.
//!
//! Sampled at `sample_period` (1 kHz); voltages held between samples. Gains: the export
//! layer's unit table has no V/rad, so the PI is given by `kp` (V·s/rad, declared as the
//! equal SI unit N·m/A) and the integral time `integral_time = k_p / k_i` (s). The defaults
//! are the library's design for the white vehicle (120 rad/s speed bandwidth, the integral
//! zero cancelling the motor pole at hover).

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::motor::{MotorController, MotorGains, MotorInputs};
use vtol_controllers::annular::{AnnularError, SampleStatus, hover_attitude};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient, steady_state_voltage};

/// Default sample period, s (1 kHz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.001;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// speeds, voltages and attitude, the vehicle's motor constants and the gains' defaults (the
/// library's design) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, boolean, integer, real};
    use vtol_controllers::annular::motor::MotorGains;
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

    /// Range of `integral_time`, s: > 0 (k_i = kp / integral_time), so that with `kp` ≤ 1000
    /// k_i stays within `MotorGains::KI`.
    const INTEGRAL_TIME_RANGE: limits::Range = 1e-6..=1e3;

    /// Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover)
    pub const ROTOR_SPEED_CMD: Var = real("rotor_speed_cmd", "rad/s")
        .input()
        .vector(4)
        .range(&limits::SIGNED_ROTOR_SPEED)
        .components(ROTORS);
    /// Measured rotor speed magnitudes (default: hover)
    pub const ROTOR_SPEED: Var = real("rotor_speed", "rad/s")
        .input()
        .vector(4)
        .range(&limits::SIGNED_ROTOR_SPEED)
        .components(ROTORS);
    /// Velocity relative to the air for the feed-forward inflow, world NED:
    /// annular_position_control.air_velocity_ref (v_ref - wind estimate), the reference velocity
    /// (paper) or the estimate; v_A = -R^T velocity
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the
    /// commanded attitude (paper) or the estimate; zero is read as the identity with a warning
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);

    /// Every input: eq. (69) is a function of all of them.
    const INPUTS: &[Span] = &[
        ROTOR_SPEED_CMD.span(),
        ROTOR_SPEED.span(),
        VELOCITY.span(),
        ATTITUDE.span(),
    ];

    /// Motor voltage command u_i of eq. (69), in [0, supply_voltage]
    #[vr(20)]
    pub const MOTOR_VOLTAGE: Var = real("motor_voltage", "V")
        .discrete_output()
        .vector(4)
        .components(ROTORS)
        .depends_on(INPUTS);
    /// Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if
    /// back_emf_feedforward)
    pub const FEEDFORWARD_VOLTAGE: Var = real("feedforward_voltage", "V")
        .discrete_output()
        .vector(4)
        .components(ROTORS)
        .depends_on(INPUTS);
    /// A voltage was clamped to [0, supply_voltage] at the last sample (its integrator frozen if
    /// winding up)
    pub const SATURATED: Var = boolean("saturated", false)
        .discrete_output()
        .depends_on(INPUTS);
    /// 0 ok; 1 the sample failed (inputs so large that (69) overflows): voltages held
    pub const STATUS: Var = integer("status", 0).discrete_output().depends_on(INPUTS);
    /// Sample period (1 kHz); must be > 0
    #[vr(50)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(super::DEFAULT_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    /// Vehicle model of the feed-forward (propeller torque, Table 3): 0 = white, 1 = blue
    pub const VEHICLE: Var = integer("vehicle", 0).min(0.0).max(1.0);
    /// Proportional gain k_p,Omega of eq. (69), V.s/rad (= N.m/A) (default: 120 rad/s speed
    /// bandwidth, white vehicle)
    pub const KP: Var = real("kp", "N.m/A").parameter().range(&MotorGains::KP);
    /// Integral time k_p/k_i of eq. (69): k_i = kp / integral_time, V/rad (default: the motor time
    /// constant at hover, cancelling its pole); must be > 0
    pub const INTEGRAL_TIME: Var = real("integral_time", "s")
        .parameter()
        .range(&INTEGRAL_TIME_RANGE);
    /// Motor constant K_m of the feed-forward (= V.s/rad); must be > 0
    pub const MOTOR_CONSTANT: Var = real("motor_constant", "N.m/A")
        .parameter()
        .range(&limits::MOTOR_CONSTANT);
    /// Motor resistance R_m of the feed-forward; must be > 0
    pub const MOTOR_RESISTANCE: Var = real("motor_resistance", "Ohm")
        .parameter()
        .range(&limits::MOTOR_RESISTANCE);
    /// Upper voltage limit (battery); must be > 0
    pub const SUPPLY_VOLTAGE: Var = real("supply_voltage", "V")
        .parameter()
        .range(&limits::SUPPLY_VOLTAGE);
    /// Air density rho of the feed-forward drag torque; must be > 0
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Include the back-EMF K_m Omega^cmd in the feed-forward (the exact steady state of eq. (9));
    /// false = eq. (69) literally
    #[vr(60)]
    pub const BACK_EMF_FEEDFORWARD: Var = boolean("back_emf_feedforward", false);
}

/// The controller's vehicle model from the FMU parameters.
pub fn vehicle_params(v: &Values) -> Result<AnnularParams, Error> {
    let mut p = unit_params::annular::vehicle(v.integer(VEHICLE))?;
    p.motor_constant = v.real(MOTOR_CONSTANT);
    p.motor_resistance = v.real(MOTOR_RESISTANCE);
    p.supply_voltage = v.real(SUPPLY_VOLTAGE);
    p.air_density = v.real(AIR_DENSITY);
    p.validate().map_err(unit_params::annular::param_error)?;
    Ok(p)
}

/// The PI gains from the FMU parameters.
pub fn gains(v: &Values) -> Result<MotorGains, Error> {
    let kp = v.real(KP);
    if !(kp.is_finite() && kp >= 0.0) {
        return Err(Error::new(format!(
            "parameter 'kp' = {kp}: must be finite and >= 0 (V.s/rad)"
        )));
    }
    let ti = v.real(INTEGRAL_TIME);
    if !(ti.is_finite() && ti > 0.0) {
        return Err(Error::new(format!(
            "parameter 'integral_time' = {ti}: must be finite and > 0 (s)"
        )));
    }
    let g = MotorGains {
        kp,
        ki: kp / ti,
        back_emf_feedforward: v.boolean(BACK_EMF_FEEDFORWARD),
    };
    g.validate().map_err(|e| lib_error(&e))?;
    Ok(g)
}

/// A library error as an FMU error, the parameter named as the FMU names it.
fn lib_error(e: &AnnularError) -> Error {
    unit_params::annular::controller_error(e, &[("ki", "integral_time")])
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MotorControl {
    controller: MotorController,
    period: f64,
    clock: SampleClock,
    warned_attitude: bool,
    warned_failed: bool,
}

impl Unit for MotorControl {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let g = MotorGains::for_vehicle(&p).expect("valid default design");
        let w_h = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(&p))).sqrt();
        let u_h = steady_state_voltage(&p, w_h, Vector3::zeros());
        let hq = hover_attitude(0.0);
        let hq = hq.quaternion();
        ModelInfo::new(
            "annular_motor_control",
            "Annular-wing motor speed control (Gill & D'Andrea 2020, sec. 3.7, eq. (69)): PI plus feed-forward per rotor, voltage clamped to the supply; sampled",
        )
        .vars(VARIABLES)
        .set_starts(ROTOR_SPEED_CMD, &[w_h; 4])
        .set_starts(ROTOR_SPEED, &[w_h; 4])
        .set_starts(ATTITUDE, &[hq.w, hq.i, hq.j, hq.k])
        .set_starts(MOTOR_VOLTAGE, &[u_h; 4])
        .set_starts(FEEDFORWARD_VOLTAGE, &[u_h; 4])
        .set_start(KP, g.kp)
        .set_start(INTEGRAL_TIME, g.kp / g.ki)
        .set_start(MOTOR_CONSTANT, p.motor_constant)
        .set_start(MOTOR_RESISTANCE, p.motor_resistance)
        .set_start(SUPPLY_VOLTAGE, p.supply_voltage)
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(BACK_EMF_FEEDFORWARD, if g.back_emf_feedforward { 1.0 } else { 0.0 })
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let period = unit_params::sample_period(v, SAMPLE_PERIOD)?;
        let controller =
            MotorController::new(vehicle_params(v)?, gains(v)?).map_err(|e| lib_error(&e))?;
        Ok(MotorControl {
            controller,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_attitude: false,
            warned_failed: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl MotorControl {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let attitude = unit_params::attitude_input(v, ATTITUDE, &mut self.warned_attitude, log);
        let velocity = Vector3::from(v.array::<3>(VELOCITY));
        let result = MotorInputs::air_velocity(&velocity, &attitude).and_then(|air_velocity| {
            self.controller.step(
                self.period,
                &MotorInputs {
                    speed_cmd: Vector4::from(v.array::<4>(ROTOR_SPEED_CMD)),
                    speed: Vector4::from(v.array::<4>(ROTOR_SPEED)),
                    air_velocity,
                },
            )
        });
        match result {
            Ok(o) => {
                v.set_array(MOTOR_VOLTAGE, o.voltage.as_slice());
                v.set_array(FEEDFORWARD_VOLTAGE, o.feedforward.as_slice());
                v.set_boolean(SATURATED, o.saturated.iter().any(|&s| s));
                v.set_integer(STATUS, SampleStatus::Ok as i32);
            }
            Err(e) => {
                let message = format!("motor control at t = {t} s: {e}; holding the last voltages");
                unit_params::warn_once(&mut self.warned_failed, log, &message);
                v.set_integer(STATUS, SampleStatus::Failed as i32);
            }
        }
    }
}

export_fmi2!(MotorControl);
