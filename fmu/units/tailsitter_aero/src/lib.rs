//! `tailsitter_aero`: aerodynamic force and moment of Lu et al. eq. (3)–(11) over the full
//! ±180° envelope, from a coefficient table (CSV resource the user can replace).

use fmu_export::{DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_models::tailsitter_aero::TailsitterAero;

/// The unit's variables, one declaration each; value references follow the order.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, block, real};
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const HOVER: f64 = std::f64::consts::FRAC_1_SQRT_2;
    /// Every input: the loads and the flow angles depend on all of them.
    const INPUTS: &[Span] = &[
        VELOCITY.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
        WIND.span(),
    ];

    /// Vehicle velocity v, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Attitude quaternion (w, x, y, z), body to world
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[HOVER, 0.0, HOVER, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Body angular velocity (rate damping)
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Wind velocity w, world NED (v_a = v - w, eq. (8))
    pub const WIND: Var = real("wind", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Aerodynamic force f_a, body frame, eq. (3)/(6)
    pub const AERO_FORCE: Var = real("aero_force", "N")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Aerodynamic moment M_a = (L, M, N), body frame, eq. (4)-(5)
    pub const AERO_MOMENT: Var = real("aero_moment", "N.m")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Airspeed V = |v - w|, eq. (9)
    pub const AIRSPEED: Var = real("airspeed", "m/s")
        .output()
        .depends_on(&[VELOCITY.span(), WIND.span()]);
    /// Angle of attack alpha = atan2(v_az, v_ax) in body axes, full +-pi, eq. (9); 0 below an
    /// airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary direction, and
    /// the loads there are ~1e-7 N)
    pub const ANGLE_OF_ATTACK: Var = real("angle_of_attack", "rad")
        .output()
        .display_unit("deg")
        .depends_on(INPUTS);
    /// Sideslip beta = asin(v_ay / V), eq. (9); 0 below an airspeed of 1e-3 m/s (like
    /// angle_of_attack)
    pub const SIDESLIP: Var = real("sideslip", "rad")
        .output()
        .display_unit("deg")
        .depends_on(INPUTS);
    /// air_density … yaw_damping, coefficient_table at +10
    #[vr(30)]
    pub const AERO: Var = block(unit_params::aero::VARIABLES);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Aero {
    model: TailsitterAero,
    /// Warn once per instance about a zero attitude quaternion (fmpy's first Jacobi step).
    warned_zero_attitude: bool,
}

impl Unit for Aero {
    fn model_info() -> ModelInfo {
        let info = ModelInfo::new(
            "tailsitter_aero",
            "Tail-sitter aerodynamics over the full +-180 deg envelope (Lu et al. 2023, eq. (3)-(11)); coefficients from a CSV table",
        )
        .vars(VARIABLES);
        unit_params::aero::declare(info, AERO)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let model = unit_params::aero::load(setup, AERO)?;
        Ok(Aero {
            model,
            warned_zero_attitude: false,
        })
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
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

impl Aero {
    /// Eq. (3)–(11) of Lu et al. 2023 at the inputs, written once for the evaluation (f64)
    /// and its directional derivatives (dual numbers).
    fn continuous<S: Store>(&self, v: &mut S, attitude: &UnitQuaternion<S::Scalar>) {
        let out = self.model.evaluate_generic(
            &Vector3::from(v.array::<3>(VELOCITY)),
            attitude,
            &Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
            &Vector3::from(v.array::<3>(WIND)),
        );
        v.set_array(AERO_FORCE, out.force_body.as_slice());
        v.set_array(AERO_MOMENT, out.moment_body.as_slice());
        v.set_real(AIRSPEED, out.air.airspeed);
        v.set_real(ANGLE_OF_ATTACK, out.air.angle_of_attack);
        v.set_real(SIDESLIP, out.air.sideslip);
    }
}

export_fmi2!(Aero);
