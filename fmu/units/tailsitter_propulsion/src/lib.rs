//! `tailsitter_propulsion`: four rotors, thrust along `x_b` and torque about the centre of
//! mass (`vtol_models::propulsion`). Two models (`model`): 0 "ideal", a first-order speed lag
//! with thrust linear in throttle; 1 "motor_propeller" (default), a DC motor on the battery
//! driving the APC 13×10E in the axial airspeed its `velocity`, `attitude` and `wind` inputs
//! give. States: the four rotor speeds.

use fmu_export::{DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_models::honghu;
use vtol_models::propulsion::{self, PropulsionModel, rotor_speed_for_thrust};

/// The unit's variables, one declaration each; value references follow the order. The rotor
/// speeds' default is the hover of `PropulsionModel::honghu()`, set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, block, real};
    use vtol_models::{honghu, limits};

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const HOVER: f64 = std::f64::consts::FRAC_1_SQRT_2;
    /// The inputs that give the axial airspeed.
    const AIR: &[Span] = &[VELOCITY.span(), WIND.span(), ATTITUDE.span()];
    /// The rotor loads: the speeds in the axial airflow.
    const LOADS: &[Span] = &[
        ROTOR_SPEED.span(),
        VELOCITY.span(),
        WIND.span(),
        ATTITUDE.span(),
    ];
    /// Everything the motors and rotors see: speeds, airflow and throttle.
    const ALL: &[Span] = &[
        ROTOR_SPEED.span(),
        VELOCITY.span(),
        WIND.span(),
        ATTITUDE.span(),
        MOTOR_COMMAND.span(),
    ];

    /// Throttle of each motor, 0..1 (clamped): motor voltage = throttle supply_voltage (model
    /// 1); steady thrust linear in it (model 0)
    pub const MOTOR_COMMAND: Var = real("motor_command", "1")
        .input()
        .starts(&[honghu::HOVER_THROTTLE; 4]);
    /// Vehicle velocity v, world NED (axial airspeed x_b . (v - w); model 1)
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Wind velocity w, world NED (model 1)
    pub const WIND: Var = real("wind", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Rotor speed; start value = initial speed (default: hover of model 1 in still air),
    /// overridden when initial_thrust > 0
    pub const ROTOR_SPEED: Var = real("rotor_speed", "rad/s")
        .state_output()
        .vector(4)
        .range(&limits::ROTOR_SPEED)
        .display_unit("rpm")
        .nominal(500.0);
    /// Total thrust along the body x axis
    pub const THRUST: Var = real("thrust", "N").output().depends_on(LOADS);
    /// Propulsion torque about the centre of mass, body frame: arm moments of the thrusts plus
    /// each motor's reaction torque (model 1: the shaft torque Q + J_r dw/dt)
    pub const TORQUE: Var = real("torque", "N.m")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(ALL);
    /// Rotor acceleration: (K_t (I - I_0) - Q) / J_r (model 1); (w_max sqrt(u) - w)/tau_m
    /// (model 0)
    #[vr(20)]
    pub const DER_ROTOR_SPEED: Var = real("der(rotor_speed)", "rad/s2")
        .derivative_of(ROTOR_SPEED)
        .depends_on(ALL);
    /// Attitude quaternion (w, x, y, z), body to world (model 1)
    // By number, not after `der(rotor_speed)`: that depends on it (a const cycle otherwise).
    #[vr(24)]
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[HOVER, 0.0, HOVER, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Thrust of each rotor along x_b (negative when windmilling)
    pub const ROTOR_THRUST: Var = real("rotor_thrust", "N")
        .output()
        .vector(4)
        .depends_on(LOADS);
    /// Aerodynamic torque of each propeller, opposing its rotation (negative: the air drives
    /// it)
    pub const ROTOR_TORQUE: Var = real("rotor_torque", "N.m")
        .output()
        .vector(4)
        .depends_on(LOADS);
    /// Advance ratio J = V/(n D) of each rotor (0 for V <= 0, capped at 100 for a stopped
    /// rotor)
    pub const ADVANCE_RATIO: Var = real("advance_ratio", "1")
        .output()
        .vector(4)
        .depends_on(LOADS);
    /// time_constant … spin (shared with the rate controller's mixer)
    #[vr(40)]
    pub const PROPULSION: Var = block(unit_params::propulsion::VARIABLES);
    /// Current of each motor (negative: regenerative braking); 0 in model 0
    #[vr(60)]
    pub const MOTOR_CURRENT: Var = real("motor_current", "A")
        .output()
        .vector(4)
        .depends_on(ALL);
    /// Airspeed along the thrust axis x_b . (v - w)
    pub const AXIAL_AIRSPEED: Var = real("axial_airspeed", "m/s").output().depends_on(AIR);
    /// Total thrust along x_b to start from: when > 0, initialization sets all four rotor
    /// speeds to the steady speed at which each rotor gives initial_thrust/4 at the axial
    /// airspeed of the inputs at the start (overriding the rotor_speed start values); 0 = off
    #[vr(66)]
    pub const INITIAL_THRUST: Var = real("initial_thrust", "N")
        .parameter()
        .start(0.0)
        .range(&limits::THRUST);
    /// model, motor and propeller constants
    #[vr(70)]
    pub const MOTOR_PROPELLER: Var = block(unit_params::motor_propeller::VARIABLES);
}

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
        let info = ModelInfo::new(
            "tailsitter_propulsion",
            "Tail-sitter propulsion: four rotors, thrust along x_b and torque about the centre of mass. model 1 (default): DC motor (MN5006 KV450 on 6S) driving the APC 13x10E in axial flow, C_T(J), C_P(J) from APC's data continued into windmilling; model 0: first-order lag, T = k_f w^2, Q = k_m w^2",
        )
        .vars(VARIABLES)
        .set_starts(ROTOR_SPEED, &[hover; 4])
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

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let command = v.array::<4>(MOTOR_COMMAND);
        if command.iter().any(|u| !(0.0..=1.0).contains(u)) {
            unit_params::warn_once(
                &mut self.warned_command,
                log,
                &format!("motor_command {command:?} outside [0, 1]: clamped (motor saturation)"),
            );
        }
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        self.continuous(v, &attitude);
        Ok(())
    }

    fn evaluate_dual(&self, _time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        let attitude = unit_params::quaternion_of(v, ATTITUDE).unwrap_or_default();
        self.continuous(v, &attitude);
        Some(Ok(()))
    }
}

impl Propulsion {
    /// The four rotors at the inputs and rotor speeds, written once for the evaluation (f64)
    /// and its directional derivatives (dual numbers).
    fn continuous<S: Store>(&self, v: &mut S, attitude: &UnitQuaternion<S::Scalar>) {
        let v_axial = propulsion::axial_airspeed_generic(
            attitude,
            &Vector3::from(v.array::<3>(VELOCITY)),
            &Vector3::from(v.array::<3>(WIND)),
        );
        let out = self.model.evaluate_generic(
            &v.array::<4>(ROTOR_SPEED),
            &v.array::<4>(MOTOR_COMMAND),
            v_axial,
        );
        v.set_array(DER_ROTOR_SPEED, &out.acceleration);
        v.set_real(THRUST, out.thrust);
        v.set_array(TORQUE, out.torque.as_slice());
        v.set_array(ROTOR_THRUST, &out.rotor_thrust);
        v.set_array(ROTOR_TORQUE, &out.rotor_torque);
        v.set_array(ADVANCE_RATIO, &out.advance_ratio);
        v.set_array(MOTOR_CURRENT, &out.current);
        v.set_real(AXIAL_AIRSPEED, v_axial);
    }
}

export_fmi2!(Propulsion);
