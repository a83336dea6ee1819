//! `tailsitter_dynamics`: the rigid body of Lu et al. eq. (1a)–(1d) as an FMU.
//!
//! Inputs are the body wrench (thrust along `x_b`, control torque, aerodynamic force and
//! moment); the 13 states (position, velocity, attitude quaternion, body rates) are outputs
//! whose start values are the initial state. The defaults are the Hong Hu hover trim: nose up,
//! thrust = m·g, so the FMU alone hovers in place.

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::rigid_body::{self, BodyWrench, RigidBodyParams};
use vtol_models::{honghu, limits};

const THRUST: Vr = 0;
const TORQUE: Vr = 1;
const AERO_FORCE: Vr = 4;
const AERO_MOMENT: Vr = 7;
/// The 13 states, contiguous in the FMI state order p, v, q, ω.
const POSITION: Vr = 10;
const VELOCITY: Vr = 13;
const ATTITUDE: Vr = 16;
const ANGULAR_VELOCITY: Vr = 20;
const SPECIFIC_FORCE: Vr = 23;
/// mass, inertia[3], inertia_products[3], gravity[3] (unit_params::rigid_body).
const MASS: Vr = 30;
/// der(position[1]) … der(angular_velocity[3]), in state order.
const DERIVATIVES: Vr = 50;

/// Altitude of the default initial hover (m), the start of the example trajectories.
const HOVER_ALTITUDE: f64 = 50.0;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

fn range(start: Vr, n: u32) -> impl Iterator<Item = Vr> {
    start..start + n
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Dynamics {
    params: RigidBodyParams,
}

impl Unit for Dynamics {
    fn model_info() -> ModelInfo {
        let hover = std::f64::consts::FRAC_1_SQRT_2;
        let g = honghu::GRAVITY;
        let info = ModelInfo::new(
            "tailsitter_dynamics",
            "Tail-sitter rigid-body dynamics on SO(3) (Lu et al. 2023, eq. (1)); NED world, FRD body",
        )
        .var(real("thrust", THRUST, "N").input().start(honghu::MASS * g).range(&limits::FORCE).describe("Total rotor thrust along the body x axis (nose)"))
        .var(real("torque", TORQUE, "N.m").input().vector(3).range(&limits::MOMENT).components(XYZ).describe("Actuator torque tau, body frame"))
        .var(real("aero_force", AERO_FORCE, "N").input().vector(3).range(&limits::FORCE).components(XYZ).describe("Aerodynamic force f_a, body frame"))
        .var(real("aero_moment", AERO_MOMENT, "N.m").input().vector(3).range(&limits::MOMENT).components(XYZ).describe("Aerodynamic moment M_a, body frame"))
        .var(real("position", POSITION, "m").state_output().starts(&[0.0, 0.0, -HOVER_ALTITUDE]).range(&limits::POSITION).components(NED).depends_on(range(POSITION, 3)).nominal(10.0).describe("Position p, world NED; start value = initial position (default: hover 50 m above the origin, where the example trajectories start)"))
        .var(real("velocity", VELOCITY, "m/s").state_output().vector(3).range(&limits::VELOCITY).components(NED).depends_on(range(VELOCITY, 3)).nominal(10.0).describe("Velocity v, world NED; start value = initial velocity"))
        .var(real("attitude", ATTITUDE, "1").state_output().starts(&[hover, 0.0, hover, 0.0]).range(&limits::QUATERNION).components(WXYZ).depends_on(range(ATTITUDE, 4)).describe("Attitude quaternion (w, x, y, z), Hamilton, body to world; start value = initial attitude"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").state_output().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).depends_on(range(ANGULAR_VELOCITY, 3)).display_unit("deg/s").describe("Body angular velocity omega, body frame; start value = initial rate"))
        .var(real("specific_force", SPECIFIC_FORCE, "m/s2").output().vector(3).components(XYZ).depends_on([THRUST].into_iter().chain(range(AERO_FORCE, 3))).describe("Specific force (thrust e1 + f_a)/m, body frame: what an accelerometer reads"))
        .var(real("der(position)", DERIVATIVES, "m/s").derivative_of(POSITION).vector(3).components(NED).depends_on(range(VELOCITY, 3)).describe("Time derivative of position, eq. (1a)"))
        .var(real("der(velocity)", DERIVATIVES + 3, "m/s2").derivative_of(VELOCITY).vector(3).components(NED).depends_on([THRUST].into_iter().chain(range(AERO_FORCE, 3)).chain(range(ATTITUDE, 4))).describe("Time derivative of velocity, eq. (1b)"))
        .var(real("der(attitude)", DERIVATIVES + 6, "1/s").derivative_of(ATTITUDE).vector(4).components(WXYZ).depends_on(range(ATTITUDE, 4).chain(range(ANGULAR_VELOCITY, 3))).describe("Time derivative of the attitude quaternion, eq. (1c)"))
        .var(real("der(angular_velocity)", DERIVATIVES + 10, "rad/s2").derivative_of(ANGULAR_VELOCITY).vector(3).components(XYZ).depends_on(range(ANGULAR_VELOCITY, 3).chain(range(TORQUE, 3)).chain(range(AERO_MOMENT, 3))).describe("Time derivative of the body rates, eq. (1d)"))
        .max_internal_step(1e-3);
        unit_params::rigid_body::declare(info, MASS).experiment(fmu_export::DefaultExperiment {
            stop_time: 10.0,
            step_size: 1e-3,
            ..Default::default()
        })
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = unit_params::rigid_body::read(v, MASS)?;
        let q = v.array::<4>(ATTITUDE);
        if q.iter().map(|x| x * x).sum::<f64>() < 1e-12 {
            return Err(Error::new(
                "start value of 'attitude' is the zero quaternion: give a unit quaternion (w, x, y, z)",
            ));
        }
        Ok(Dynamics { params })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        let u = BodyWrench {
            thrust: v.real(THRUST),
            torque: Vector3::from(v.array::<3>(TORQUE)),
            aero_force: Vector3::from(v.array::<3>(AERO_FORCE)),
            aero_moment: Vector3::from(v.array::<3>(AERO_MOMENT)),
        };
        let x = v.array::<13>(POSITION);
        v.set_array(DERIVATIVES, &rigid_body::derivatives(&self.params, &x, &u));
        v.set_array(
            SPECIFIC_FORCE,
            rigid_body::specific_force(&self.params, &u).as_slice(),
        );
        Ok(())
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
