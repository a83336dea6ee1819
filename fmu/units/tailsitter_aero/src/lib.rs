//! `tailsitter_aero`: aerodynamic force and moment of Lu et al. eq. (3)–(11) over the full
//! ±180° envelope, from a coefficient table (CSV resource the user can replace).

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::limits;
use vtol_models::tailsitter_aero::TailsitterAero;

const VELOCITY: Vr = 0;
const ATTITUDE: Vr = 3;
const ANGULAR_VELOCITY: Vr = 7;
const WIND: Vr = 10;
const AERO_FORCE: Vr = 13;
const AERO_MOMENT: Vr = 16;
const AIRSPEED: Vr = 19;
const ANGLE_OF_ATTACK: Vr = 20;
const SIDESLIP: Vr = 21;
/// air_density … yaw_damping, coefficient_table at +10 (unit_params::aero).
const AERO_PARAMS: Vr = 30;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Aero {
    model: TailsitterAero,
    /// Warn once per instance about a zero attitude quaternion (fmpy's first Jacobi step).
    warned_zero_attitude: bool,
}

impl Unit for Aero {
    fn model_info() -> ModelInfo {
        let inputs = || (VELOCITY..WIND + 3).collect::<Vec<_>>();
        let hover = std::f64::consts::FRAC_1_SQRT_2;
        let info = ModelInfo::new(
            "tailsitter_aero",
            "Tail-sitter aerodynamics over the full +-180 deg envelope (Lu et al. 2023, eq. (3)-(11)); coefficients from a CSV table",
        )
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Vehicle velocity v, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[hover, 0.0, hover, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude quaternion (w, x, y, z), body to world"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Body angular velocity (rate damping)"))
        .var(real("wind", WIND, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Wind velocity w, world NED (v_a = v - w, eq. (8))"))
        .var(real("aero_force", AERO_FORCE, "N").output().vector(3).components(XYZ).depends_on(inputs()).describe("Aerodynamic force f_a, body frame, eq. (3)/(6)"))
        .var(real("aero_moment", AERO_MOMENT, "N.m").output().vector(3).components(XYZ).depends_on(inputs()).describe("Aerodynamic moment M_a = (L, M, N), body frame, eq. (4)-(5)"))
        .var(real("airspeed", AIRSPEED, "m/s").output().depends_on((VELOCITY..VELOCITY + 3).chain(WIND..WIND + 3)).describe("Airspeed V = |v - w|, eq. (9)"))
        .var(real("angle_of_attack", ANGLE_OF_ATTACK, "rad").output().display_unit("deg").depends_on(inputs()).describe("Angle of attack alpha = atan2(v_az, v_ax) in body axes, full +-pi, eq. (9); 0 below an airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary direction, and the loads there are ~1e-7 N)"))
        .var(real("sideslip", SIDESLIP, "rad").output().display_unit("deg").depends_on(inputs()).describe("Sideslip beta = asin(v_ay / V), eq. (9); 0 below an airspeed of 1e-3 m/s (like angle_of_attack)"));
        unit_params::aero::declare(info, AERO_PARAMS)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let model = unit_params::aero::load(setup, AERO_PARAMS)?;
        Ok(Aero {
            model,
            warned_zero_attitude: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        let out = self.model.evaluate(
            &Vector3::from(v.array::<3>(VELOCITY)),
            &attitude,
            &Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
            &Vector3::from(v.array::<3>(WIND)),
        );
        v.set_array(AERO_FORCE, out.force_body.as_slice());
        v.set_array(AERO_MOMENT, out.moment_body.as_slice());
        v.set_real(AIRSPEED, out.air.airspeed);
        v.set_real(ANGLE_OF_ATTACK, out.air.angle_of_attack);
        v.set_real(SIDESLIP, out.air.sideslip);
        Ok(())
    }
}

export_fmi2!(Aero);
