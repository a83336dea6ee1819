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
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–3 | `rotor_speed_cmd[4]` rad/s | input |
//! | 4–7 | `rotor_speed[4]` rad/s, measured | input |
//! | 8–10 | `velocity[3]` m/s, NED | input |
//! | 11–14 | `attitude[4]` (w, x, y, z), body → NED | input |
//! | 20–23 | `motor_voltage[4]` V | discrete output |
//! | 24–27 | `feedforward_voltage[4]` V | discrete output |
//! | 28 | `saturated` (Boolean: a voltage was clamped) | discrete output |
//! | 29 | `status` (Integer: 0 ok, 1 failed, held) | discrete output |
//! | 50 | `sample_period` s | parameter |
//! | 51 | `vehicle` (Integer: 0 white, 1 blue) | parameter |
//! | 52 | `kp` V·s/rad (= N·m/A) | parameter |
//! | 53 | `integral_time` s | parameter |
//! | 54 | `motor_constant` N·m/A | parameter |
//! | 55 | `motor_resistance` Ω | parameter |
//! | 56 | `supply_voltage` V | parameter |
//! | 57 | `air_density` kg/m³ | parameter |
//! | 60 | `back_emf_feedforward` (Boolean) | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, boolean, export_fmi2, integer,
    real,
};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::AnnularError;
use vtol_controllers::annular::hover_attitude;
use vtol_controllers::annular::motor::{MotorController, MotorGains, MotorInputs};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient, steady_state_voltage};
use vtol_models::limits;

pub const ROTOR_SPEED_CMD: Vr = 0;
pub const ROTOR_SPEED: Vr = 4;
pub const VELOCITY: Vr = 8;
pub const ATTITUDE: Vr = 11;
pub const MOTOR_VOLTAGE: Vr = 20;
pub const FEEDFORWARD_VOLTAGE: Vr = 24;
/// Boolean.
pub const SATURATED: Vr = 28;
/// Integer.
pub const STATUS: Vr = 29;
pub const SAMPLE_PERIOD: Vr = 50;
/// Integer.
pub const VEHICLE: Vr = 51;
pub const KP: Vr = 52;
pub const INTEGRAL_TIME: Vr = 53;
pub const MOTOR_CONSTANT: Vr = 54;
pub const MOTOR_RESISTANCE: Vr = 55;
pub const SUPPLY_VOLTAGE: Vr = 56;
pub const AIR_DENSITY: Vr = 57;
/// Boolean.
pub const BACK_EMF_FEEDFORWARD: Vr = 60;

/// Default sample period, s (1 kHz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.001;

const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

/// Range of `integral_time`, s: > 0 (k_i = kp / integral_time), so that with `kp` ≤ 1000
/// k_i stays within `MotorGains::KI`.
const INTEGRAL_TIME_RANGE: limits::Range = 1e-6..=1e3;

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
        let inputs: Vec<Vr> = (ROTOR_SPEED_CMD..ATTITUDE + 4).collect();
        ModelInfo::new(
            "annular_motor_control",
            "Annular-wing motor speed control (Gill & D'Andrea 2020, sec. 3.7, eq. (69)): PI plus feed-forward per rotor, voltage clamped to the supply; sampled",
        )
        .var(real("rotor_speed_cmd", ROTOR_SPEED_CMD, "rad/s").input().starts(&[w_h; 4]).range(&limits::SIGNED_ROTOR_SPEED).components(ROTORS).describe("Commanded rotor speed magnitudes Omega^cmd (from annular_inner_allocation) (default: hover)"))
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").input().starts(&[w_h; 4]).range(&limits::SIGNED_ROTOR_SPEED).components(ROTORS).describe("Measured rotor speed magnitudes (default: hover)"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Velocity relative to the air for the feed-forward inflow, world NED: annular_position_control.air_velocity_ref (v_ref - wind estimate), the reference velocity (paper) or the estimate; v_A = -R^T velocity"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[hq.w, hq.i, hq.j, hq.k]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude for the feed-forward inflow, quaternion (w, x, y, z), body to world NED: the commanded attitude (paper) or the estimate; zero is read as the identity with a warning"))
        .var(real("motor_voltage", MOTOR_VOLTAGE, "V").discrete_output().starts(&[u_h; 4]).components(ROTORS).depends_on(inputs.clone()).describe("Motor voltage command u_i of eq. (69), in [0, supply_voltage]"))
        .var(real("feedforward_voltage", FEEDFORWARD_VOLTAGE, "V").discrete_output().starts(&[u_h; 4]).components(ROTORS).depends_on(inputs.clone()).describe("Feed-forward part of the voltage, K_m Omega^cmd + (R_m/K_m) Q (back-EMF term if back_emf_feedforward)"))
        .var(boolean("saturated", SATURATED, false).discrete_output().depends_on(inputs.clone()).describe("A voltage was clamped to [0, supply_voltage] at the last sample (its integrator frozen if winding up)"))
        .var(integer("status", STATUS, 0).discrete_output().depends_on(inputs).describe("0 ok; 1 the sample failed (inputs so large that (69) overflows): voltages held"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(DEFAULT_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("Sample period (1 kHz); must be > 0"))
        .var(integer("vehicle", VEHICLE, 0).min(0.0).max(1.0).describe("Vehicle model of the feed-forward (propeller torque, Table 3): 0 = white, 1 = blue"))
        .var(real("kp", KP, "N.m/A").parameter().start(g.kp).range(&MotorGains::KP).describe("Proportional gain k_p,Omega of eq. (69), V.s/rad (= N.m/A) (default: 120 rad/s speed bandwidth, white vehicle)"))
        .var(real("integral_time", INTEGRAL_TIME, "s").parameter().start(g.kp / g.ki).range(&INTEGRAL_TIME_RANGE).describe("Integral time k_p/k_i of eq. (69): k_i = kp / integral_time, V/rad (default: the motor time constant at hover, cancelling its pole); must be > 0"))
        .var(real("motor_constant", MOTOR_CONSTANT, "N.m/A").parameter().start(p.motor_constant).range(&limits::MOTOR_CONSTANT).describe("Motor constant K_m of the feed-forward (= V.s/rad); must be > 0"))
        .var(real("motor_resistance", MOTOR_RESISTANCE, "Ohm").parameter().start(p.motor_resistance).range(&limits::MOTOR_RESISTANCE).describe("Motor resistance R_m of the feed-forward; must be > 0"))
        .var(real("supply_voltage", SUPPLY_VOLTAGE, "V").parameter().start(p.supply_voltage).range(&limits::SUPPLY_VOLTAGE).describe("Upper voltage limit (battery); must be > 0"))
        .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho of the feed-forward drag torque; must be > 0"))
        .var(boolean("back_emf_feedforward", BACK_EMF_FEEDFORWARD, g.back_emf_feedforward).describe("Include the back-EMF K_m Omega^cmd in the feed-forward (the exact steady state of eq. (9)); false = eq. (69) literally"))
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
                v.set_integer(STATUS, 0);
            }
            Err(e) => {
                if !self.warned_failed {
                    log.warning(&format!(
                        "motor control at t = {t} s: {e}; holding the last voltages (reported once)"
                    ));
                    self.warned_failed = true;
                }
                v.set_integer(STATUS, 1);
            }
        }
    }
}

export_fmi2!(MotorControl);
