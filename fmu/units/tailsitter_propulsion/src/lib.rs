//! `tailsitter_propulsion`: four motors with a first-order speed lag driving the propellers;
//! thrust along `x_b` and torque about the centre of mass from the rotor speeds
//! (`vtol_models::propulsion`). States: the four rotor speeds.

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, real};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::propulsion::{self, PropulsionParams};
use vtol_models::{honghu, limits};

const MOTOR_COMMAND: Vr = 0;
const ROTOR_SPEED: Vr = 10;
const THRUST: Vr = 14;
const TORQUE: Vr = 15;
const DERIVATIVES: Vr = 20;
const PROPULSION: Vr = 40;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Propulsion {
    params: PropulsionParams,
    warned_command: bool,
}

impl Unit for Propulsion {
    fn model_info() -> ModelInfo {
        let p = PropulsionParams::honghu();
        let hover = propulsion::steady_state_speed(&p, &[honghu::HOVER_THROTTLE; 4]);
        let speeds = || ROTOR_SPEED..ROTOR_SPEED + 4;
        let info = ModelInfo::new(
            "tailsitter_propulsion",
            "Tail-sitter propulsion: four motors (first-order lag), propellers T = k_f w^2, Q = k_m w^2, thrust along x_b and torque about the centre of mass",
        )
        .var(real("motor_command", MOTOR_COMMAND, "1").input().starts(&[honghu::HOVER_THROTTLE; 4]).describe("Throttle of each motor, 0..1 (clamped; steady-state thrust is linear in it)"))
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").state_output().starts(&hover).range(&limits::ROTOR_SPEED).depends_on(speeds()).display_unit("rpm").nominal(500.0).describe("Rotor speed; start value = initial speed (default: hover)"))
        .var(real("thrust", THRUST, "N").output().depends_on(speeds()).describe("Total thrust along the body x axis"))
        .var(real("torque", TORQUE, "N.m").output().vector(3).components(&["x", "y", "z"]).depends_on(speeds()).describe("Propulsion torque about the centre of mass, body frame"))
        .var(real("der(rotor_speed)", DERIVATIVES, "rad/s2").derivative_of(ROTOR_SPEED).vector(4).depends_on(speeds().chain(MOTOR_COMMAND..MOTOR_COMMAND + 4)).describe("Rotor acceleration (w_max sqrt(u) - w)/tau_m"))
        .max_internal_step(1e-3);
        unit_params::propulsion::declare(info, PROPULSION)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        Ok(Propulsion {
            params: unit_params::propulsion::read(setup.values, PROPULSION)?,
            warned_command: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let command = v.array::<4>(MOTOR_COMMAND);
        if !self.warned_command && command.iter().any(|u| !(0.0..=1.0).contains(u)) {
            log.warning(&format!(
                "motor_command {command:?} outside [0, 1]: clamped (motor saturation)"
            ));
            self.warned_command = true;
        }
        let speed = v.array::<4>(ROTOR_SPEED);
        v.set_array(
            DERIVATIVES,
            &propulsion::derivatives(&self.params, &speed, &command),
        );
        let (thrust, torque) = propulsion::wrench(&self.params, &speed);
        v.set_real(THRUST, thrust);
        v.set_array(TORQUE, torque.as_slice());
        Ok(())
    }
}

export_fmi2!(Propulsion);
