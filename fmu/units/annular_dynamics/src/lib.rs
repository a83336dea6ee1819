//! `annular_dynamics`: the rigid body of the annular-wing quadrotor of Gill & D'Andrea (2020),
//! eq. (5)–(9), with the rotors' inertia and gyroscopic terms and the motors' electrical
//! dynamics (`vtol_models::annular::dynamics`).
//!
//! States (all outputs; their start values are the initial state): position and velocity in
//! world NED, the attitude quaternion body → world, the body rates and the four rotor speed
//! magnitudes. Inputs: the motor voltages of eq. (9) and the external loads that the
//! `annular_wing_aero` and `annular_propellers` units compute — force and moment about the
//! centre of mass in body axes, and each rotor's aerodynamic drag torque (the load of eq. (9)).
//! The body load of eq. (6) and (8) is `force + wing_force` and `moment + wing_moment`: two
//! input pairs that add, so that both load units connect directly (an SSP connection cannot
//! sum two outputs into one input); `force`/`moment` alone may carry the whole external load.
//!
//! Frames (ARCHITECTURE.md §3.1, `vtol_models::annular` module docs): the paper's z-up inertial
//! frame is mapped onto NED by the half turn `diag(1, −1, −1)`; body frame as in the paper's Fig. 3
//! with `k_B` the thrust axis, so in hover `k_B` points up (−z NED). The defaults are the white
//! vehicle hovering at the origin: rotor speeds, voltages, drag torques and the body force of the
//! hover trim (computed with the library), so the FMU alone stays in place.
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–3 | `motor_voltage[4]` V | input |
//! | 4–6 | `force[3]` N, body | input |
//! | 7–9 | `moment[3]` N·m, body, about the CM | input |
//! | 10–13 | `rotor_torque[4]` N·m, drag torque on each rotor | input |
//! | 14–16 | `wing_force[3]` N, body (added to `force`) | input |
//! | 17–19 | `wing_moment[3]` N·m, body, about the CM (added to `moment`) | input |
//! | 20–22 | `position[3]` m, NED | state output |
//! | 23–25 | `velocity[3]` m/s, NED | state output |
//! | 26–29 | `attitude[4]` (w, x, y, z) | state output |
//! | 30–32 | `angular_velocity[3]` rad/s, body | state output |
//! | 33–36 | `rotor_speed[4]` rad/s | state output |
//! | 40 | `tilt` rad, eq. (71) | output |
//! | 50 | `mass` kg | parameter |
//! | 51–53 | `inertia[3]` kg·m² (Jxx, Jyy, Jzz) | parameter |
//! | 54–56 | `inertia_products[3]` kg·m² (Jxy, Jxz, Jyz) | parameter |
//! | 57–59 | `gravity[3]` m/s², NED | parameter |
//! | 60 | `rotor_inertia` kg·m² | parameter |
//! | 61 | `motor_constant` N·m/A (= V·s/rad) | parameter |
//! | 62 | `motor_resistance` Ω | parameter |
//! | 63 | `supply_voltage` V | parameter |
//! | 64–67 | `rotor_spin[4]` ±1 | parameter |
//! | 80–96 | `der(…)` of the 17 states, in state order | local |
//!
//! `motor_constant` is in N·m/A (= V·s/rad); the export layer's unit table has no such unit, so
//! it is declared dimensionless and its description states the unit.

use fmu_export::{
    DefaultExperiment, Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, real,
};
use nalgebra::{Matrix3, Quaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::annular::{
    self, AnnularInput, AnnularParams, AnnularState, hover_thrust_coefficient, rotor_coefficients,
    steady_state_voltage, time_constant,
};
use vtol_models::limits;

pub const MOTOR_VOLTAGE: Vr = 0;
pub const FORCE: Vr = 4;
pub const MOMENT: Vr = 7;
pub const ROTOR_TORQUE: Vr = 10;
pub const WING_FORCE: Vr = 14;
pub const WING_MOMENT: Vr = 17;
/// The 17 states, contiguous in the order of `AnnularState::to_array`: p, v, q, ω, rotor speeds.
pub const POSITION: Vr = 20;
pub const VELOCITY: Vr = 23;
pub const ATTITUDE: Vr = 26;
pub const ANGULAR_VELOCITY: Vr = 30;
pub const ROTOR_SPEED: Vr = 33;
pub const TILT: Vr = 40;
pub const MASS: Vr = 50;
pub const INERTIA: Vr = 51;
pub const INERTIA_PRODUCTS: Vr = 54;
pub const GRAVITY: Vr = 57;
pub const ROTOR_INERTIA: Vr = 60;
pub const MOTOR_CONSTANT: Vr = 61;
pub const MOTOR_RESISTANCE: Vr = 62;
pub const SUPPLY_VOLTAGE: Vr = 63;
pub const ROTOR_SPIN: Vr = 64;
/// der(position[1]) … der(rotor_speed[4]), in state order.
pub const DERIVATIVES: Vr = 80;

const N_STATES: usize = AnnularState::DIM;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

fn range(start: Vr, n: u32) -> impl Iterator<Item = Vr> + Clone {
    start..start + n
}

/// The white vehicle's hover trim at V = 0: rotor speed (rad/s) with `4 k_{T,0} w² = m g`, the
/// voltage that holds it (eq. (9) in equilibrium, V), and the drag torque on each rotor (N·m).
pub fn hover_trim(p: &AnnularParams) -> (f64, f64, f64) {
    let w = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(p))).sqrt();
    let u = steady_state_voltage(p, w, Vector3::zeros());
    let q = rotor_coefficients(p, Vector3::zeros()).drag_torque(w);
    (w, u, q)
}

/// Shortest motor speed time constant the unit integrates, s: the Co-Simulation RK4 substep
/// (1 ms) is stable for h/τ ≤ 2.78, and the time constant falls below its hover value at
/// higher speeds (the propeller's drag slope grows with Ω), so the hover value must be ≥ h.
pub const MIN_MOTOR_TIME_CONSTANT: f64 = 1e-3;

/// Eq. (9) linearised at hover has the time constant `J_P / (K_m²/R_m + dQ/dΩ)`; each of
/// `rotor_inertia`, `motor_constant`, `motor_resistance` may be in range while together they
/// make the rotor too stiff for the fixed substeps, which then diverge.
fn check_motor_stiffness(p: &AnnularParams) -> Result<(), Error> {
    // Hover under |g| (gravity may point anywhere).
    let w_h = (p.mass * p.gravity.norm() / (4.0 * hover_thrust_coefficient(p))).sqrt();
    let tau = time_constant(p, w_h, Vector3::zeros());
    if tau >= MIN_MOTOR_TIME_CONSTANT {
        return Ok(());
    }
    Err(Error::new(format!(
        "parameters 'rotor_inertia' = {}, 'motor_constant' = {}, 'motor_resistance' = {}: the \
         motor speed time constant J_P / (K_m^2/R_m + dQ/dOmega) at hover is {tau:.3e} s, below \
         {MIN_MOTOR_TIME_CONSTANT} s, the 1 ms integration substep would diverge (the white \
         vehicle: 37 ms)",
        p.rotor_inertia, p.motor_constant, p.motor_resistance
    )))
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Dynamics {
    params: AnnularParams,
    /// Warn once per instance about motor voltages outside [0, supply_voltage] (clamped).
    warned_voltage: bool,
}

impl Dynamics {
    /// The validated parameters.
    pub fn params(&self) -> &AnnularParams {
        &self.params
    }
}

impl Unit for Dynamics {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let (w_h, u_h, q_h) = hover_trim(&p);
        let j = p.inertia;
        let mut info = ModelInfo::new(
            "annular_dynamics",
            "Annular-wing quadrotor rigid body with rotor inertia and motor electrical dynamics (Gill & D'Andrea 2020, eq. (5)-(9)); NED world, body k_B = thrust axis",
        )
        .var(real("motor_voltage", MOTOR_VOLTAGE, "V").input().starts(&[u_h; 4]).components(ROTORS).describe("Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage] (default: hover trim)"))
        .var(real("force", FORCE, "N").input().starts(&[0.0, 0.0, p.mass * p.gravity.z]).range(&limits::FORCE).components(XYZ).describe("External force on the body, body frame: the propellers' sum F_P^B (from annular_propellers), or the whole F^B = F_W^B + sum F_P^B; wing_force is added (default: hover thrust m g along k_B)"))
        .var(real("moment", MOMENT, "N.m").input().vector(3).range(&limits::MOMENT).components(XYZ).describe("External moment about the centre of mass, body frame: the propellers' sum [M_P^B + p_Pi x F_P^B] (incl. the rotor torques M_PQ, from annular_propellers), or the whole M^B; wing_moment is added"))
        .var(real("wing_force", WING_FORCE, "N").input().vector(3).range(&limits::FORCE).components(XYZ).describe("Wing force F_W^B from annular_wing_aero, body frame; added to 'force' (leave 0 if 'force' carries the total)"))
        .var(real("wing_moment", WING_MOMENT, "N.m").input().vector(3).range(&limits::MOMENT).components(XYZ).describe("Wing moment M_W^B about the centre of mass from annular_wing_aero, body frame; added to 'moment'"))
        .var(real("rotor_torque", ROTOR_TORQUE, "N.m").input().starts(&[q_h; 4]).range(&limits::MOMENT).components(ROTORS).describe("Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq. (9); from annular_propellers; default: hover)"))
        .var(real("position", POSITION, "m").state_output().starts(&[0.0, 0.0, -10.0]).range(&limits::POSITION).components(NED).nominal(10.0).describe("Position p_B/I, world NED; start value = initial position (default: 10 m altitude, where harmonic_jerk_trajectory starts)"))
        .var(real("velocity", VELOCITY, "m/s").state_output().vector(3).range(&limits::VELOCITY).components(NED).nominal(10.0).describe("Velocity v_B/I, world NED; start value = initial velocity"))
        .var(real("attitude", ATTITUDE, "1").state_output().starts(&[0.0, 1.0, 0.0, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial attitude (default: hover, k_B up = half turn about x)"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").state_output().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).display_unit("deg/s").describe("Body angular velocity omega_B/I, body frame; start value = initial rate"))
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").state_output().starts(&[w_h; 4]).components(ROTORS).range(&limits::ROTOR_SPEED).nominal(500.0).display_unit("rpm").describe("Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed (default: hover)"))
        .var(real("tilt", TILT, "rad").output().depends_on(range(ATTITUDE, 4)).display_unit("deg").describe("Tilt angle of k_B from the vertical, eq. (71): arccos(-R_22) in NED (0 in hover, pi/2 with k_B horizontal)"));
        for i in 0..3u32 {
            info = info.var(
                real(&format!("der(position[{}])", i + 1), DERIVATIVES + i, "m/s")
                    .derivative_of(POSITION + i)
                    .depends_on([VELOCITY + i])
                    .describe(&format!(
                        "Time derivative of position ({}), eq. (5)",
                        NED[i as usize]
                    )),
            );
        }
        info = info
            .var(real("der(velocity)", DERIVATIVES + 3, "m/s2").derivative_of(VELOCITY).vector(3).components(NED).depends_on(range(ATTITUDE, 4).chain(range(FORCE, 3)).chain(range(WING_FORCE, 3))).describe("Time derivative of velocity, eq. (6): g + R F^B / m"))
            .var(real("der(attitude)", DERIVATIVES + 6, "1/s").derivative_of(ATTITUDE).vector(4).components(WXYZ).depends_on(range(ATTITUDE, 4).chain(range(ANGULAR_VELOCITY, 3))).describe("Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2"))
            .var(real("der(angular_velocity)", DERIVATIVES + 10, "rad/s2").derivative_of(ANGULAR_VELOCITY).vector(3).components(XYZ).depends_on(range(ANGULAR_VELOCITY, 3).chain(range(ROTOR_SPEED, 4)).chain(range(MOMENT, 3)).chain(range(WING_MOMENT, 3)).chain(range(MOTOR_VOLTAGE, 4)).chain(range(ROTOR_TORQUE, 4))).describe("Time derivative of the body rates, eq. (8), with the rotors' reaction and gyroscopic terms"));
        for i in 0..4u32 {
            info = info.var(
                real(
                    &format!("der(rotor_speed[{}])", i + 1),
                    DERIVATIVES + 13 + i,
                    "rad/s2",
                )
                .derivative_of(ROTOR_SPEED + i)
                .depends_on([ROTOR_SPEED + i, MOTOR_VOLTAGE + i, ROTOR_TORQUE + i])
                .describe(&format!(
                    "Rotor acceleration of {}, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P",
                    ROTORS[i as usize]
                )),
            );
        }
        // Each state output depends on its own state only.
        for var in &mut info.variables {
            if var.is_real() && (POSITION..POSITION + N_STATES as Vr).contains(&var.vr) {
                var.depends_on = Some(vec![var.vr]);
            }
        }
        info.var(real("mass", MASS, "kg").parameter().start(p.mass).range(&limits::MASS).describe("Vehicle mass m (white vehicle 0.71 kg, Table 1); must be > 0"))
            .var(real("inertia", INERTIA, "kg.m2").parameter().starts(&[j[(0, 0)], j[(1, 1)], j[(2, 2)]]).range(&limits::INERTIA).components(&["Jxx", "Jyy", "Jzz"]).describe("Principal moments of inertia J_B, body frame (estimated from the component masses, models/src/annular/params.rs)"))
            .var(real("inertia_products", INERTIA_PRODUCTS, "kg.m2").parameter().starts(&[j[(0, 1)], j[(0, 2)], j[(1, 2)]]).range(&limits::INERTIA_PRODUCT).components(&["Jxy", "Jxz", "Jyz"]).describe("Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]); J must be positive definite"))
            .var(real("gravity", GRAVITY, "m/s2").parameter().starts(p.gravity.as_slice()).range(&limits::GRAVITY).components(NED).describe("Gravity vector g, world NED (the paper's g^I = (0, 0, 9.81) in its z-up frame)"))
            .var(real("rotor_inertia", ROTOR_INERTIA, "kg.m2").parameter().start(p.rotor_inertia).range(&limits::ROTOR_INERTIA).describe("Axial moment of inertia J_P of one rotor (propeller + motor bell), eq. (8)-(9) (estimate); with motor_constant and motor_resistance it must give a motor time constant of at least 1 ms at hover (the integration substep)"))
            .var(real("motor_constant", MOTOR_CONSTANT, "N.m/A").parameter().start(p.motor_constant).range(&limits::MOTOR_CONSTANT).describe("Motor torque / back-EMF constant K_m of eq. (9), in N.m/A = V.s/rad (estimate: 1400 rpm/V); must be > 0"))
            .var(real("motor_resistance", MOTOR_RESISTANCE, "Ohm").parameter().start(p.motor_resistance).range(&limits::MOTOR_RESISTANCE).describe("Motor winding resistance R_m of eq. (9) (estimate); must be > 0"))
            .var(real("supply_voltage", SUPPLY_VOLTAGE, "V").parameter().start(p.supply_voltage).range(&limits::SUPPLY_VOLTAGE).describe("Largest motor voltage (3S LiPo); motor_voltage is clamped to [0, supply_voltage]"))
            .var(real("rotor_spin", ROTOR_SPIN, "1").parameter().starts(&p.rotor_spin).min(-1.0).max(1.0).components(ROTORS).describe("Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must match annular_propellers)"))
            .max_internal_step(1e-3)
            .experiment(DefaultExperiment {
                stop_time: 10.0,
                step_size: 1e-3,
                ..Default::default()
            })
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let mut params = AnnularParams::white();
        let j = v.array::<3>(INERTIA);
        let pr = v.array::<3>(INERTIA_PRODUCTS);
        params.mass = v.real(MASS);
        params.inertia = Matrix3::new(j[0], pr[0], pr[1], pr[0], j[1], pr[2], pr[1], pr[2], j[2]);
        params.gravity = Vector3::from(v.array::<3>(GRAVITY));
        params.rotor_inertia = v.real(ROTOR_INERTIA);
        params.motor_constant = v.real(MOTOR_CONSTANT);
        params.motor_resistance = v.real(MOTOR_RESISTANCE);
        params.supply_voltage = v.real(SUPPLY_VOLTAGE);
        params.rotor_spin = v.array::<4>(ROTOR_SPIN);
        params
            .validate()
            .map_err(unit_params::annular::param_error)?;
        check_motor_stiffness(&params)?;
        let q = v.array::<4>(ATTITUDE);
        if q.iter().map(|x| x * x).sum::<f64>() < 1e-12 {
            return Err(Error::new(
                "start value of 'attitude' is the zero quaternion: give a unit quaternion (w, x, y, z)",
            ));
        }
        Ok(Dynamics {
            params,
            warned_voltage: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let voltage = Vector4::from(v.array::<4>(MOTOR_VOLTAGE));
        if !self.warned_voltage
            && voltage
                .iter()
                .any(|u| !(0.0..=self.params.supply_voltage).contains(u))
        {
            log.warning(&format!(
                "motor_voltage {:?} outside [0, supply_voltage = {}] V: clamped (ESC saturation)",
                voltage.as_slice(),
                self.params.supply_voltage
            ));
            self.warned_voltage = true;
        }
        let u = AnnularInput {
            motor_input: voltage,
            force_body: Vector3::from(v.array::<3>(FORCE))
                + Vector3::from(v.array::<3>(WING_FORCE)),
            moment_body: Vector3::from(v.array::<3>(MOMENT))
                + Vector3::from(v.array::<3>(WING_MOMENT)),
            rotor_torque: Vector4::from(v.array::<4>(ROTOR_TORQUE)),
        };
        let x = v.array::<N_STATES>(POSITION);
        // The rotation uses the normalised attitude; q̇ uses the raw quaternion the solver
        // holds (as `annular::rk4_step` does), which keeps its norm constant in exact arithmetic.
        let s = AnnularState::from_array(&x);
        let mut d = annular::derivatives(&self.params, &s, &u);
        d.attitude = Quaternion::new(x[6], x[7], x[8], x[9])
            * Quaternion::from_imag(s.angular_velocity)
            * 0.5;
        v.set_array(DERIVATIVES, &d.to_array());
        // Eq. (71) in NED: the angle between k_B and up (−z).
        let k_b = s.attitude.transform_vector(&Vector3::z());
        v.set_real(TILT, (-k_b.z).clamp(-1.0, 1.0).acos());
        Ok(())
    }

    /// Keep the attitude a unit quaternion between Co-Simulation substeps (as the library's
    /// RK4 step does).
    fn project_states(&self, v: &mut Values) {
        let x = v.array::<N_STATES>(POSITION);
        let q = Quaternion::new(x[6], x[7], x[8], x[9]);
        if q.norm() > 0.0 {
            v.set_array(POSITION, &AnnularState::from_array(&x).to_array());
        }
    }
}

export_fmi2!(Dynamics);
