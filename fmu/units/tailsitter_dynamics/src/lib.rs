//! `tailsitter_dynamics`: the rigid body of Lu et al. eq. (1a)–(1d) as an FMU.
//!
//! Inputs are the body wrench (thrust along `x_b`, control torque, aerodynamic force and
//! moment); the 13 states (position, velocity, attitude quaternion, body rates) are outputs
//! whose start values are the initial state. The defaults are the Hong Hu hover trim: nose up,
//! thrust = m·g, so the FMU alone hovers in place.

use fmu_export::declare::contiguous;
use fmu_export::{DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2};
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_models::rigid_body::{self, RigidBodyParams};

/// The unit's variables, one declaration each; value references follow the order.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Var, block, real};
    use vtol_models::{honghu, limits};

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const HOVER: f64 = std::f64::consts::FRAC_1_SQRT_2;
    /// Altitude of the default initial hover (m), the start of the example trajectories.
    const HOVER_ALTITUDE: f64 = 50.0;

    /// Total rotor thrust along the body x axis (nose)
    pub const THRUST: Var = real("thrust", "N")
        .input()
        .start(honghu::MASS * honghu::GRAVITY)
        .range(&limits::FORCE);
    /// Actuator torque tau, body frame
    pub const TORQUE: Var = real("torque", "N.m")
        .input()
        .vector(3)
        .range(&limits::MOMENT)
        .components(XYZ);
    /// Aerodynamic force f_a, body frame
    pub const AERO_FORCE: Var = real("aero_force", "N")
        .input()
        .vector(3)
        .range(&limits::FORCE)
        .components(XYZ);
    /// Aerodynamic moment M_a, body frame
    pub const AERO_MOMENT: Var = real("aero_moment", "N.m")
        .input()
        .vector(3)
        .range(&limits::MOMENT)
        .components(XYZ);
    /// Position p, world NED; start value = initial position (default: hover 50 m above the
    /// origin, where the example trajectories start)
    pub const POSITION: Var = real("position", "m")
        .state_output()
        .starts(&[0.0, 0.0, -HOVER_ALTITUDE])
        .range(&limits::POSITION)
        .components(NED)
        .nominal(10.0);
    /// Velocity v, world NED; start value = initial velocity
    pub const VELOCITY: Var = real("velocity", "m/s")
        .state_output()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED)
        .nominal(10.0);
    /// Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial
    /// attitude
    pub const ATTITUDE: Var = real("attitude", "1")
        .state_output()
        .starts(&[HOVER, 0.0, HOVER, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Body angular velocity omega, body frame; start value = initial rate
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .state_output()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ)
        .display_unit("deg/s");
    /// Specific force (thrust e1 + f_a)/m, body frame: what an accelerometer reads
    pub const SPECIFIC_FORCE: Var = real("specific_force", "m/s2")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(&[THRUST.span(), AERO_FORCE.span()]);
    /// mass, inertia[3], inertia_products[3], gravity[3]
    #[vr(30)]
    pub const RIGID_BODY: Var = block(unit_params::rigid_body::vars::VARIABLES);
    /// Time derivative of position, eq. (1a)
    #[vr(50)]
    pub const DER_POSITION: Var = real("der(position)", "m/s")
        .derivative_of(POSITION)
        .components(NED)
        .depends_on(&[VELOCITY.span()]);
    /// Time derivative of velocity, eq. (1b)
    pub const DER_VELOCITY: Var = real("der(velocity)", "m/s2")
        .derivative_of(VELOCITY)
        .components(NED)
        .depends_on(&[THRUST.span(), AERO_FORCE.span(), ATTITUDE.span()]);
    /// Time derivative of the attitude quaternion, eq. (1c)
    pub const DER_ATTITUDE: Var = real("der(attitude)", "1/s")
        .derivative_of(ATTITUDE)
        .components(WXYZ)
        .depends_on(&[ATTITUDE.span(), ANGULAR_VELOCITY.span()]);
    /// Time derivative of the body rates, eq. (1d)
    pub const DER_ANGULAR_VELOCITY: Var = real("der(angular_velocity)", "rad/s2")
        .derivative_of(ANGULAR_VELOCITY)
        .components(XYZ)
        .depends_on(&[ANGULAR_VELOCITY.span(), TORQUE.span(), AERO_MOMENT.span()]);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Dynamics {
    params: RigidBodyParams,
}

// The inputs in the order of `BodyWrench::to_array`, the 13 states and their derivatives in
// state order: each read or written as one array.
const _: () = assert!(contiguous(&[THRUST, TORQUE, AERO_FORCE, AERO_MOMENT]));
const _: () = assert!(contiguous(&[
    POSITION,
    VELOCITY,
    ATTITUDE,
    ANGULAR_VELOCITY
]));
const _: () = assert!(contiguous(&[
    DER_POSITION,
    DER_VELOCITY,
    DER_ATTITUDE,
    DER_ANGULAR_VELOCITY
]));

impl Dynamics {
    /// Eq. (1a)–(1d) of Lu et al. 2023 and the accelerometer's specific force, written once
    /// for the evaluation (f64) and its directional derivatives (dual numbers).
    fn continuous<S: Store>(&self, v: &mut S) {
        let u = v.array::<10>(THRUST.vr);
        let x = v.array::<13>(POSITION.vr);
        let dx = rigid_body::derivatives_generic(&self.params, &x, &u);
        v.set_array(DER_POSITION.vr, &dx);
        let f = rigid_body::specific_force_generic(&self.params, &u);
        v.set_array(SPECIFIC_FORCE, f.as_slice());
    }
}

impl Unit for Dynamics {
    fn model_info() -> ModelInfo {
        let info = ModelInfo::new(
            "tailsitter_dynamics",
            "Tail-sitter rigid-body dynamics on SO(3) (Lu et al. 2023, eq. (1)); NED world, FRD body",
        )
        .vars(VARIABLES)
        .max_internal_step(1e-3);
        unit_params::rigid_body::declare(info, RIGID_BODY).experiment(
            fmu_export::DefaultExperiment {
                stop_time: 10.0,
                step_size: 1e-3,
                ..Default::default()
            },
        )
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = unit_params::rigid_body::read(v, RIGID_BODY)?;
        unit_params::nonzero_quaternion_start(v, ATTITUDE)?;
        Ok(Dynamics { params })
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate(&mut self, _time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        self.continuous(v);
        Ok(())
    }

    fn evaluate_dual(&self, _time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        self.continuous(v);
        Some(Ok(()))
    }

    /// Keep the attitude a unit quaternion between Co-Simulation substeps.
    fn project_states(&self, v: &mut Values) {
        let q = v.array::<4>(ATTITUDE);
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.0 {
            v.set_array(ATTITUDE, &q.map(|x| x / n));
        }
    }
}

export_fmi2!(Dynamics);
