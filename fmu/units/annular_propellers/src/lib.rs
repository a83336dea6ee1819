//! `annular_propellers`: the four propellers of the annular-wing quadrotor of Gill & D'Andrea
//! (2020) in oblique flow, eq. (26)–(35) with the Table 3 constants
//! (`vtol_models::annular::propeller`): per-rotor thrust, H-force, rolling and pitching moments
//! and rotor torque in the rotor frame eq. (4), summed about the centre of mass (the propeller
//! terms of eq. (6) and (8), arm moments `p_{P_i/B} × F_P^B` included).
//!
//! Inputs are the rotor speed magnitudes (from `annular_dynamics`) and the flight state that
//! sets the inflow; `rotor_torque` is each rotor's drag torque, the load of the motor equation
//! (9) in `annular_dynamics`. By default every rotor sees the body's air velocity
//! (approximation (10), the paper's model); `exact_rotor_inflow` adds `−ω × p_{P_i/B}`.

use fmu_export::{DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_models::annular::propeller::rotor_loads_generic;
use vtol_models::annular::{AnnularParams, PropellerCoefficients, hover_thrust_coefficient};

/// The unit's variables, one declaration each; value references follow the order. The hover
/// rotor speed and the white vehicle's parameters (rotor layout, Table 3 constants) are set in
/// `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, boolean, real};
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

    /// A constant of Table 3, normalised.
    const fn coefficient(name: &'static str, range: &limits::Range) -> Var {
        real(name, "1").parameter().range(range)
    }

    /// Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover)
    pub const ROTOR_SPEED: Var = real("rotor_speed", "rad/s")
        .input()
        .vector(4)
        .range(&limits::SIGNED_ROTOR_SPEED)
        .components(ROTORS)
        .display_unit("rpm");
    /// Vehicle velocity v_B/I, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero
    /// quaternion is read as the identity with a warning
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[0.0, 1.0, 0.0, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Body angular velocity; used only with exact_rotor_inflow (v_A/Pi = v_A/B - omega x p_Pi)
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Wind (velocity of the air), world NED; v_A/B^B = R^T (wind - v), eq. (1)
    pub const WIND: Var = real("wind", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);

    /// Every input: the totals depend on all of them.
    const INPUTS: &[Span] = &[
        ROTOR_SPEED.span(),
        VELOCITY.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
        WIND.span(),
    ];
    /// The flow inputs: each rotor's loads depend on them and on its own speed.
    const FLOW: &[Span] = &[
        VELOCITY.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
        WIND.span(),
    ];

    /// Total propeller force sum F_P^B, eq. (26), body frame
    #[vr(20)]
    pub const FORCE: Var = real("force", "N")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Total propeller moment about the centre of mass, sum [M_P^B + p_Pi x F_P^B], eq. (27) and
    /// (8), body frame (includes the rotor torques M_PQ)
    pub const MOMENT: Var = real("moment", "N.m")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Thrust F_PT of each rotor along k_B, eq. (28)
    pub const THRUST: Var = real("thrust", "N")
        .output()
        .vector(4)
        .components(ROTORS)
        .depends_on(FLOW)
        .depends_on_each(&[ROTOR_SPEED.span()]);
    /// Aerodynamic drag torque Q = |M_PQ| of each rotor, eq. (33), opposing its rotation
    /// (negative = windmilling); the load of eq. (9) in annular_dynamics
    pub const ROTOR_TORQUE: Var = real("rotor_torque", "N.m")
        .output()
        .vector(4)
        .components(ROTORS)
        .depends_on(FLOW)
        .depends_on_each(&[ROTOR_SPEED.span()]);
    /// Air density rho (ISA sea level 1.225); must be > 0
    #[vr(40)]
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Propeller radius R (8x4.5 in: 0.1016 m); must be > 0
    pub const PROP_RADIUS: Var = real("prop_radius", "m").parameter().range(&limits::LENGTH);
    /// Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and
    /// height estimated, models/src/annular/params.rs)
    pub const ROTOR_POSITION: Var = real("rotor_position", "m")
        .parameter()
        .matrix(4, 3)
        .range(&limits::OFFSET)
        .components(XYZ);
    /// Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must
    /// match annular_dynamics)
    pub const ROTOR_SPIN: Var = real("rotor_spin", "1")
        .parameter()
        .vector(4)
        .min(-1.0)
        .max(1.0)
        .components(ROTORS);
    /// c_PT,0 of eq. (28): static thrust coefficient (must be > 0) (Table 3; eq. (28)-(33)
    /// normalised by rho pi R^2 (Omega R)^2 / 2)
    #[vr(60)]
    pub const PROPELLER_THRUST_0: Var =
        coefficient("propeller.thrust_0", &limits::STATIC_ROTOR_COEFFICIENT);
    /// c_PT,lambda_c of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_THRUST_LAMBDA: Var =
        coefficient("propeller.thrust_lambda", &limits::ROTOR_COEFFICIENT);
    /// c_PT,mu^2 of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_THRUST_MU2: Var =
        coefficient("propeller.thrust_mu2", &limits::ROTOR_COEFFICIENT);
    /// c_PT,lambda_c^2 of eq. (28) (Table 3; eq. (28)-(33) normalised by rho pi R^2
    /// (Omega R)^2 / 2)
    pub const PROPELLER_THRUST_LAMBDA2: Var =
        coefficient("propeller.thrust_lambda2", &limits::ROTOR_COEFFICIENT);
    /// c_PH,mu of eq. (29): H-force (Table 3; eq. (28)-(33) normalised by rho pi R^2
    /// (Omega R)^2 / 2)
    pub const PROPELLER_H_FORCE_MU: Var =
        coefficient("propeller.h_force_mu", &limits::ROTOR_COEFFICIENT);
    /// c_PQ,0 of eq. (33): static rotor-torque coefficient (must be > 0) (Table 3; eq. (28)-(33)
    /// normalised by rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_TORQUE_0: Var =
        coefficient("propeller.torque_0", &limits::STATIC_ROTOR_COEFFICIENT);
    /// c_PQ,lambda_c of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_TORQUE_LAMBDA: Var =
        coefficient("propeller.torque_lambda", &limits::ROTOR_COEFFICIENT);
    /// c_PQ,mu^2 of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_TORQUE_MU2: Var =
        coefficient("propeller.torque_mu2", &limits::ROTOR_COEFFICIENT);
    /// c_PQ,lambda_c^2 of eq. (33) (Table 3; eq. (28)-(33) normalised by rho pi R^2
    /// (Omega R)^2 / 2)
    pub const PROPELLER_TORQUE_LAMBDA2: Var =
        coefficient("propeller.torque_lambda2", &limits::ROTOR_COEFFICIENT);
    /// c_PR,mu of eq. (31): rolling moment (Table 3; eq. (28)-(33) normalised by rho pi R^2
    /// (Omega R)^2 / 2)
    pub const PROPELLER_ROLL_MU: Var = coefficient("propeller.roll_mu", &limits::ROTOR_COEFFICIENT);
    /// c_PP,mu of eq. (32): pitching moment (Table 3; eq. (28)-(33) normalised by rho pi R^2
    /// (Omega R)^2 / 2)
    pub const PROPELLER_PITCH_MU: Var =
        coefficient("propeller.pitch_mu", &limits::ROTOR_COEFFICIENT);
    /// c_PP,lambda_c mu of eq. (32) (not in Table 3: 0) (Table 3; eq. (28)-(33) normalised by
    /// rho pi R^2 (Omega R)^2 / 2)
    pub const PROPELLER_PITCH_LAMBDA_MU: Var =
        coefficient("propeller.pitch_lambda_mu", &limits::ROTOR_COEFFICIENT);
    /// false (the paper, approximation (10)): every rotor sees the body's air velocity; true:
    /// v_A/B - omega x p_Pi (adds rate damping)
    #[vr(80)]
    pub const EXACT_ROTOR_INFLOW: Var = boolean("exact_rotor_inflow", false);
}

// The propeller.* constants are read and written as one array.
const _: () = assert!(PROPELLER_PITCH_LAMBDA_MU.next_vr() - PROPELLER_THRUST_0.vr == 12);

/// The constants as an array, in the order of the `propeller.*` parameters.
pub fn propeller_to_array(c: &PropellerCoefficients) -> [f64; 12] {
    [
        c.thrust_0,
        c.thrust_lambda,
        c.thrust_mu2,
        c.thrust_lambda2,
        c.h_force_mu,
        c.torque_0,
        c.torque_lambda,
        c.torque_mu2,
        c.torque_lambda2,
        c.roll_mu,
        c.pitch_mu,
        c.pitch_lambda_mu,
    ]
}

/// Inverse of [`propeller_to_array`].
pub fn propeller_from_array(a: &[f64; 12]) -> PropellerCoefficients {
    PropellerCoefficients {
        thrust_0: a[0],
        thrust_lambda: a[1],
        thrust_mu2: a[2],
        thrust_lambda2: a[3],
        h_force_mu: a[4],
        torque_0: a[5],
        torque_lambda: a[6],
        torque_mu2: a[7],
        torque_lambda2: a[8],
        roll_mu: a[9],
        pitch_mu: a[10],
        pitch_lambda_mu: a[11],
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Propellers {
    params: AnnularParams,
    /// Warn once per instance about a zero attitude quaternion (fmpy's first Jacobi step).
    warned_zero_attitude: bool,
}

impl Propellers {
    /// The validated parameters.
    pub fn params(&self) -> &AnnularParams {
        &self.params
    }
}

impl Unit for Propellers {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        // Hover at V = 0: 4 k_T,0 w² = m g.
        let w_h = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(&p))).sqrt();
        let positions: Vec<f64> = p
            .rotor_position
            .iter()
            .flat_map(|r| [r.x, r.y, r.z])
            .collect();
        ModelInfo::new(
            "annular_propellers",
            "Annular-wing quadrotor propellers in oblique flow (Gill & D'Andrea 2020, eq. (26)-(35), Table 3): per-rotor loads and totals about the centre of mass; NED world, body k_B = thrust axis",
        )
        .vars(VARIABLES)
        .set_starts(ROTOR_SPEED, &[w_h; 4])
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(PROP_RADIUS, p.prop_radius)
        .set_starts(ROTOR_POSITION, &positions)
        .set_starts(ROTOR_SPIN, &p.rotor_spin)
        // The 12 consecutive propeller.* constants.
        .set_starts(PROPELLER_THRUST_0.vr, &propeller_to_array(&p.propeller))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let pos = v.array::<12>(ROTOR_POSITION);
        let mut params = AnnularParams::white();
        params.air_density = v.real(AIR_DENSITY);
        params.prop_radius = v.real(PROP_RADIUS);
        params.rotor_position =
            std::array::from_fn(|i| Vector3::new(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
        params.rotor_spin = v.array::<4>(ROTOR_SPIN);
        // The 12 consecutive propeller.* constants.
        params.propeller = propeller_from_array(&v.array::<12>(PROPELLER_THRUST_0.vr));
        params.exact_rotor_inflow = v.boolean(EXACT_ROTOR_INFLOW);
        params
            .validate()
            .map_err(unit_params::annular::param_error)?;
        Ok(Propellers {
            params,
            warned_zero_attitude: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        self.continuous(v, &attitude);
        Ok(())
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate_dual(&self, _time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        let attitude = unit_params::quaternion_of(v, ATTITUDE).unwrap_or_default();
        self.continuous(v, &attitude);
        Some(Ok(()))
    }
}

impl Propellers {
    /// The four rotors' loads in oblique flow (Gill & D'Andrea 2020 §2.3), written once for the
    /// evaluation (f64) and its directional derivatives (dual numbers).
    fn continuous<S: Store>(&self, v: &mut S, attitude: &UnitQuaternion<S::Scalar>) {
        let velocity = Vector3::from(v.array::<3>(VELOCITY));
        let wind = Vector3::from(v.array::<3>(WIND));
        let omega = Vector3::from(v.array::<3>(ANGULAR_VELOCITY));
        let speed = v.array::<4>(ROTOR_SPEED);
        // Eq. (1): the air velocity relative to the body, body axes.
        let air = attitude.inverse_transform_vector(&(wind - velocity));
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        let zero = S::Scalar::from(0.0);
        let (mut thrust, mut torque) = ([zero; 4], [zero; 4]);
        for i in 0..4 {
            let l = rotor_loads_generic(&self.params, i, speed[i], air, omega);
            force += l.force_body;
            moment += l.moment_body;
            thrust[i] = l.thrust;
            torque[i] = l.drag_torque;
        }
        v.set_array(FORCE, force.as_slice());
        v.set_array(MOMENT, moment.as_slice());
        v.set_array(THRUST, &thrust);
        v.set_array(ROTOR_TORQUE, &torque);
    }
}

export_fmi2!(Propellers);
