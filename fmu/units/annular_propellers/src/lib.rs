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
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–3 | `rotor_speed[4]` rad/s | input |
//! | 4–6 | `velocity[3]` m/s, NED | input |
//! | 7–10 | `attitude[4]` (w, x, y, z) | input |
//! | 11–13 | `angular_velocity[3]` rad/s, body | input |
//! | 14–16 | `wind[3]` m/s, NED | input |
//! | 20–22 | `force[3]` N, body | output |
//! | 23–25 | `moment[3]` N·m, body, about the CM | output |
//! | 26–29 | `thrust[4]` N | output |
//! | 30–33 | `rotor_torque[4]` N·m | output |
//! | 40 | `air_density` kg/m³ | parameter |
//! | 41 | `prop_radius` m | parameter |
//! | 42–53 | `rotor_position[4,3]` m, body (row = rotor) | parameter |
//! | 54–57 | `rotor_spin[4]` ±1 | parameter |
//! | 60–71 | `propeller.*` (the 12 constants of Table 3) | parameter |
//! | 80 | `exact_rotor_inflow` (Boolean) | parameter |

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, boolean, export_fmi2, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::annular::{
    AnnularParams, PropellerCoefficients, hover_thrust_coefficient, rotor_loads,
};
use vtol_models::limits;

pub const ROTOR_SPEED: Vr = 0;
pub const VELOCITY: Vr = 4;
pub const ATTITUDE: Vr = 7;
pub const ANGULAR_VELOCITY: Vr = 11;
pub const WIND: Vr = 14;
pub const FORCE: Vr = 20;
pub const MOMENT: Vr = 23;
pub const THRUST: Vr = 26;
pub const ROTOR_TORQUE: Vr = 30;
pub const AIR_DENSITY: Vr = 40;
pub const PROP_RADIUS: Vr = 41;
pub const ROTOR_POSITION: Vr = 42;
pub const ROTOR_SPIN: Vr = 54;
/// `propeller.<field>` at `PROPELLER + i`, in the order of [`PROPELLER_FIELDS`].
pub const PROPELLER: Vr = 60;
/// Boolean.
pub const EXACT_ROTOR_INFLOW: Vr = 80;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ROTORS: [&str; 4] = ["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

/// The fields of `PropellerCoefficients` (Table 3, eq. (28)–(33)) with their descriptions.
pub const PROPELLER_FIELDS: [(&str, &str); 12] = [
    (
        "thrust_0",
        "c_PT,0 of eq. (28): static thrust coefficient (must be > 0)",
    ),
    ("thrust_lambda", "c_PT,lambda_c of eq. (28)"),
    ("thrust_mu2", "c_PT,mu^2 of eq. (28)"),
    ("thrust_lambda2", "c_PT,lambda_c^2 of eq. (28)"),
    ("h_force_mu", "c_PH,mu of eq. (29): H-force"),
    (
        "torque_0",
        "c_PQ,0 of eq. (33): static rotor-torque coefficient (must be > 0)",
    ),
    ("torque_lambda", "c_PQ,lambda_c of eq. (33)"),
    ("torque_mu2", "c_PQ,mu^2 of eq. (33)"),
    ("torque_lambda2", "c_PQ,lambda_c^2 of eq. (33)"),
    ("roll_mu", "c_PR,mu of eq. (31): rolling moment"),
    ("pitch_mu", "c_PP,mu of eq. (32): pitching moment"),
    (
        "pitch_lambda_mu",
        "c_PP,lambda_c mu of eq. (32) (not in Table 3: 0)",
    ),
];

/// The static coefficients of [`PROPELLER_FIELDS`], which must be > 0.
const STATIC_FIELDS: [&str; 2] = ["thrust_0", "torque_0"];

/// The constants as the array of [`PROPELLER_FIELDS`].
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
        let flow = || (VELOCITY..WIND + 3).collect::<Vec<Vr>>();
        let all = || {
            (ROTOR_SPEED..ROTOR_SPEED + 4)
                .chain(flow())
                .collect::<Vec<Vr>>()
        };
        let positions: Vec<f64> = p
            .rotor_position
            .iter()
            .flat_map(|r| [r.x, r.y, r.z])
            .collect();
        let mut info = ModelInfo::new(
            "annular_propellers",
            "Annular-wing quadrotor propellers in oblique flow (Gill & D'Andrea 2020, eq. (26)-(35), Table 3): per-rotor loads and totals about the centre of mass; NED world, body k_B = thrust axis",
        )
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").input().starts(&[w_h; 4]).range(&limits::SIGNED_ROTOR_SPEED).components(&ROTORS).display_unit("rpm").describe("Rotor speed magnitude |Omega_i| (direction: rotor_spin; default: hover)"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Vehicle velocity v_B/I, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[0.0, 1.0, 0.0, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Body angular velocity; used only with exact_rotor_inflow (v_A/Pi = v_A/B - omega x p_Pi)"))
        .var(real("wind", WIND, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Wind (velocity of the air), world NED; v_A/B^B = R^T (wind - v), eq. (1)"))
        .var(real("force", FORCE, "N").output().vector(3).components(XYZ).depends_on(all()).describe("Total propeller force sum F_P^B, eq. (26), body frame"))
        .var(real("moment", MOMENT, "N.m").output().vector(3).components(XYZ).depends_on(all()).describe("Total propeller moment about the centre of mass, sum [M_P^B + p_Pi x F_P^B], eq. (27) and (8), body frame (includes the rotor torques M_PQ)"));
        for i in 0..4u32 {
            let deps = || {
                [ROTOR_SPEED + i]
                    .into_iter()
                    .chain(flow())
                    .collect::<Vec<Vr>>()
            };
            info = info
                .var(real(&format!("thrust[{}]", i + 1), THRUST + i, "N").output().depends_on(deps()).describe(&format!("Thrust F_PT of {} along k_B, eq. (28)", ROTORS[i as usize])))
                .var(real(&format!("rotor_torque[{}]", i + 1), ROTOR_TORQUE + i, "N.m").output().depends_on(deps()).describe(&format!("Aerodynamic drag torque Q = |M_PQ| of {}, eq. (33), opposing its rotation (negative = windmilling); the load of eq. (9) in annular_dynamics", ROTORS[i as usize])));
        }
        info = info
            .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho (ISA sea level 1.225); must be > 0"))
            .var(real("prop_radius", PROP_RADIUS, "m").parameter().start(p.prop_radius).range(&limits::LENGTH).describe("Propeller radius R (8x4.5 in: 0.1016 m); must be > 0"))
            .var(real("rotor_position", ROTOR_POSITION, "m").parameter().matrix(4, 3).starts(&positions).range(&limits::OFFSET).components(XYZ).describe("Rotor hub positions p_Pi/B from the centre of mass, body frame (row = rotor; arm length and height estimated, models/src/annular/params.rs)"))
            .var(real("rotor_spin", ROTOR_SPIN, "1").parameter().starts(&p.rotor_spin).min(-1.0).max(1.0).components(&ROTORS).describe("Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_dynamics)"))
            .var(boolean("exact_rotor_inflow", EXACT_ROTOR_INFLOW, false).describe("false (the paper, approximation (10)): every rotor sees the body's air velocity; true: v_A/B - omega x p_Pi (adds rate damping)"));
        let table3 = propeller_to_array(&p.propeller);
        for (i, (name, text)) in PROPELLER_FIELDS.iter().enumerate() {
            info = info.var(
                real(&format!("propeller.{name}"), PROPELLER + i as Vr, "1")
                    .parameter()
                    .start(table3[i])
                    .range(if STATIC_FIELDS.contains(name) {
                        &limits::STATIC_ROTOR_COEFFICIENT
                    } else {
                        &limits::ROTOR_COEFFICIENT
                    })
                    .describe(&format!(
                        "{text} (Table 3; eq. (28)-(33) normalised by rho pi R^2 (Omega R)^2 / 2)"
                    )),
            );
        }
        info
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
        params.propeller = propeller_from_array(&v.array::<12>(PROPELLER));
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
        let velocity = Vector3::from(v.array::<3>(VELOCITY));
        let wind = Vector3::from(v.array::<3>(WIND));
        let omega = Vector3::from(v.array::<3>(ANGULAR_VELOCITY));
        let speed = v.array::<4>(ROTOR_SPEED);
        // Eq. (1): the air velocity relative to the body, body axes.
        let air = attitude.inverse_transform_vector(&(wind - velocity));
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        let (mut thrust, mut torque) = ([0.0; 4], [0.0; 4]);
        for i in 0..4 {
            let l = rotor_loads(&self.params, i, speed[i], air, omega);
            force += l.force_body;
            moment += l.moment_body;
            thrust[i] = l.thrust;
            torque[i] = l.drag_torque;
        }
        v.set_array(FORCE, force.as_slice());
        v.set_array(MOMENT, moment.as_slice());
        v.set_array(THRUST, &thrust);
        v.set_array(ROTOR_TORQUE, &torque);
        Ok(())
    }
}

export_fmi2!(Propellers);
