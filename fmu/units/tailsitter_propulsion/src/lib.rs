//! `tailsitter_propulsion`: four rotors, thrust along `x_b` and torque about the centre of
//! mass (`vtol_models::propulsion`). Two models (`model`): 0 "ideal", a first-order speed lag
//! with thrust linear in throttle; 1 "motor_propeller" (default), a DC motor on the battery
//! driving the APC 13×10E in the axial airspeed its `velocity`, `attitude` and `wind` inputs
//! give. States: the four rotor speeds.

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::propulsion::{self, PropulsionModel, rotor_speed_for_thrust};
use vtol_models::{honghu, limits};

const MOTOR_COMMAND: Vr = 0;
const VELOCITY: Vr = 4;
const WIND: Vr = 7;
const ROTOR_SPEED: Vr = 10;
const THRUST: Vr = 14;
const TORQUE: Vr = 15;
const DERIVATIVES: Vr = 20;
const ATTITUDE: Vr = 24;
const ROTOR_THRUST: Vr = 28;
const ROTOR_TORQUE: Vr = 32;
const ADVANCE_RATIO: Vr = 36;
/// time_constant … spin (unit_params::propulsion, shared with the rate controller's mixer).
const PROPULSION: Vr = 40;
const MOTOR_CURRENT: Vr = 60;
const AXIAL_AIRSPEED: Vr = 64;
const INITIAL_THRUST: Vr = 66;
/// model, motor and propeller constants (unit_params::motor_propeller).
const MOTOR_PROPELLER: Vr = 70;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Propulsion {
    model: PropulsionModel,
    initial_thrust: f64,
    warned_command: bool,
    warned_zero_attitude: bool,
}

impl Propulsion {
    fn axial_airspeed(&mut self, v: &Values, log: &Log) -> f64 {
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        propulsion::axial_airspeed(
            &attitude,
            &Vector3::from(v.array::<3>(VELOCITY)),
            &Vector3::from(v.array::<3>(WIND)),
        )
    }
}

impl Unit for Propulsion {
    fn model_info() -> ModelInfo {
        let hover = rotor_speed_for_thrust(
            &PropulsionModel::honghu(),
            honghu::MASS * honghu::GRAVITY / 4.0,
            0.0,
        );
        let speeds = || ROTOR_SPEED..ROTOR_SPEED + 4;
        let air = || (VELOCITY..WIND + 3).chain(ATTITUDE..ATTITUDE + 4);
        let all = || {
            speeds()
                .chain(air())
                .chain(MOTOR_COMMAND..MOTOR_COMMAND + 4)
        };
        let hover_attitude = std::f64::consts::FRAC_1_SQRT_2;
        let info = ModelInfo::new(
            "tailsitter_propulsion",
            "Tail-sitter propulsion: four rotors, thrust along x_b and torque about the centre of mass. model 1 (default): DC motor (MN5006 KV450 on 6S) driving the APC 13x10E in axial flow, C_T(J), C_P(J) from APC's data continued into windmilling; model 0: first-order lag, T = k_f w^2, Q = k_m w^2",
        )
        .var(real("motor_command", MOTOR_COMMAND, "1").input().starts(&[honghu::HOVER_THROTTLE; 4]).describe("Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model 1); steady thrust linear in it (model 0)"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Vehicle velocity v, world NED (axial airspeed x_b . (v - w); model 1)"))
        .var(real("wind", WIND, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Wind velocity w, world NED (model 1)"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[hover_attitude, 0.0, hover_attitude, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude quaternion (w, x, y, z), body to world (model 1)"))
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").state_output().starts(&[hover; 4]).range(&limits::ROTOR_SPEED).depends_on(speeds()).display_unit("rpm").nominal(500.0).describe("Rotor speed; start value = initial speed (default: hover of model 1 in still air), overridden when initial_thrust > 0"))
        .var(real("thrust", THRUST, "N").output().depends_on(speeds().chain(air())).describe("Total thrust along the body x axis"))
        .var(real("torque", TORQUE, "N.m").output().vector(3).components(XYZ).depends_on(all()).describe("Propulsion torque about the centre of mass, body frame: arm moments of the thrusts plus each motor's reaction torque (model 1: the shaft torque Q + J_r dw/dt)"))
        .var(real("der(rotor_speed)", DERIVATIVES, "rad/s2").derivative_of(ROTOR_SPEED).vector(4).depends_on(all()).describe("Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m (model 0)"))
        .var(real("rotor_thrust", ROTOR_THRUST, "N").output().vector(4).depends_on(speeds().chain(air())).describe("Thrust of each rotor along x_b (negative when windmilling)"))
        .var(real("rotor_torque", ROTOR_TORQUE, "N.m").output().vector(4).depends_on(speeds().chain(air())).describe("Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives it)"))
        .var(real("advance_ratio", ADVANCE_RATIO, "1").output().vector(4).depends_on(speeds().chain(air())).describe("Advance ratio J = V/(n D) of each rotor (0 for V <= 0, capped at 100 for a stopped rotor)"))
        .var(real("motor_current", MOTOR_CURRENT, "A").output().vector(4).depends_on(all()).describe("Current of each motor (negative: regenerative braking); 0 in model 0"))
        .var(real("axial_airspeed", AXIAL_AIRSPEED, "m/s").output().depends_on(air()).describe("Airspeed along the thrust axis x_b . (v - w)"))
        .var(real("initial_thrust", INITIAL_THRUST, "N").parameter().start(0.0).range(&limits::THRUST).describe("Total thrust along x_b to start from: when > 0, initialization sets all four rotor speeds to the steady speed at which each rotor gives initial_thrust/4 at the axial airspeed of the inputs at the start (overriding the rotor_speed start values); 0 = off"))
        .max_internal_step(1e-3);
        let info = unit_params::propulsion::declare(info, PROPULSION);
        unit_params::motor_propeller::declare(info, MOTOR_PROPELLER)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let rotors = unit_params::propulsion::read(setup.values, PROPULSION)?;
        Ok(Propulsion {
            model: unit_params::motor_propeller::read(setup.values, MOTOR_PROPELLER, rotors)?,
            initial_thrust: setup.values.real(INITIAL_THRUST),
            warned_command: false,
            warned_zero_attitude: false,
        })
    }

    fn exit_initialization(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        if self.initial_thrust > 0.0 {
            let v_axial = self.axial_airspeed(v, log);
            let w = rotor_speed_for_thrust(&self.model, self.initial_thrust / 4.0, v_axial);
            v.set_array(ROTOR_SPEED, &[w; 4]);
        }
        Ok(())
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let command = v.array::<4>(MOTOR_COMMAND);
        if !self.warned_command && command.iter().any(|u| !(0.0..=1.0).contains(u)) {
            log.warning(&format!(
                "motor_command {command:?} outside [0, 1]: clamped (motor saturation)"
            ));
            self.warned_command = true;
        }
        let v_axial = self.axial_airspeed(v, log);
        let out = self
            .model
            .evaluate(&v.array::<4>(ROTOR_SPEED), &command, v_axial);
        v.set_array(DERIVATIVES, &out.acceleration);
        v.set_real(THRUST, out.thrust);
        v.set_array(TORQUE, out.torque.as_slice());
        v.set_array(ROTOR_THRUST, &out.rotor_thrust);
        v.set_array(ROTOR_TORQUE, &out.rotor_torque);
        v.set_array(ADVANCE_RATIO, &out.advance_ratio);
        v.set_array(MOTOR_CURRENT, &out.current);
        v.set_real(AXIAL_AIRSPEED, v_axial);
        Ok(())
    }
}

export_fmi2!(Propulsion);
