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
//! `motor_constant` is in N·m/A (= V·s/rad); the export layer's unit table has no such unit, so
//! it is declared dimensionless and its description states the unit.

use fmu_export::{
    DefaultExperiment, DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2,
};
use nalgebra::{Matrix3, Quaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_models::annular::{
    self, AnnularParams, AnnularState, hover_thrust_coefficient, rotor_coefficients,
    steady_state_voltage, time_constant,
};
use vtol_models::rigid_body::normalized_quaternion;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// trim (voltages, drag torques, force, rotor speeds) and the white vehicle's parameters are
/// set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Var, real};
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

    /// Motor voltage u_i of eq. (9), in the rotor's spin direction; clamped to [0, supply_voltage]
    /// (default: hover trim)
    pub const MOTOR_VOLTAGE: Var = real("motor_voltage", "V")
        .input()
        .vector(4)
        .components(ROTORS);
    /// External force on the body, body frame: the propellers' sum F_P^B (from annular_propellers),
    /// or the whole F^B = F_W^B + sum F_P^B; wing_force is added (default: hover thrust m g along
    /// k_B)
    pub const FORCE: Var = real("force", "N")
        .input()
        .vector(3)
        .range(&limits::FORCE)
        .components(XYZ);
    /// External moment about the centre of mass, body frame: the propellers' sum [M_P^B + p_Pi x
    /// F_P^B] (incl. the rotor torques M_PQ, from annular_propellers), or the whole M^B;
    /// wing_moment is added
    pub const MOMENT: Var = real("moment", "N.m")
        .input()
        .vector(3)
        .range(&limits::MOMENT)
        .components(XYZ);
    /// Aerodynamic drag torque Q_i = |M_PQ| on each rotor, opposing its rotation (the load of eq.
    /// (9); from annular_propellers; default: hover)
    pub const ROTOR_TORQUE: Var = real("rotor_torque", "N.m")
        .input()
        .vector(4)
        .range(&limits::MOMENT)
        .components(ROTORS);
    /// Wing force F_W^B from annular_wing_aero, body frame; added to 'force' (leave 0 if 'force'
    /// carries the total)
    pub const WING_FORCE: Var = real("wing_force", "N")
        .input()
        .vector(3)
        .range(&limits::FORCE)
        .components(XYZ);
    /// Wing moment M_W^B about the centre of mass from annular_wing_aero, body frame; added to
    /// 'moment'
    pub const WING_MOMENT: Var = real("wing_moment", "N.m")
        .input()
        .vector(3)
        .range(&limits::MOMENT)
        .components(XYZ);
    // The 17 states, contiguous in the order of `AnnularState::to_array`: p, v, q, omega, rotor
    // speeds.
    /// Position p_B/I, world NED; start value = initial position (default: 10 m altitude, where
    /// harmonic_jerk_trajectory starts)
    pub const POSITION: Var = real("position", "m")
        .state_output()
        .independent_elements()
        .starts(&[0.0, 0.0, -10.0])
        .range(&limits::POSITION)
        .components(NED)
        .nominal(10.0);
    /// Velocity v_B/I, world NED; start value = initial velocity
    pub const VELOCITY: Var = real("velocity", "m/s")
        .state_output()
        .independent_elements()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED)
        .nominal(10.0);
    /// Attitude quaternion (w, x, y, z), Hamilton, body to world NED; start value = initial
    /// attitude (default: hover, k_B up = half turn about x)
    pub const ATTITUDE: Var = real("attitude", "1")
        .state_output()
        .independent_elements()
        .starts(&[0.0, 1.0, 0.0, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Body angular velocity omega_B/I, body frame; start value = initial rate
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .state_output()
        .independent_elements()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ)
        .display_unit("deg/s");
    /// Rotor speed magnitude |Omega_i| (direction: rotor_spin); start value = initial speed
    /// (default: hover)
    pub const ROTOR_SPEED: Var = real("rotor_speed", "rad/s")
        .state_output()
        .independent_elements()
        .vector(4)
        .components(ROTORS)
        .range(&limits::ROTOR_SPEED)
        .nominal(500.0)
        .display_unit("rpm");
    /// Tilt angle of k_B from the vertical, eq. (71): arccos(-R_22) in NED (0 in hover, pi/2 with
    /// k_B horizontal)
    #[vr(40)]
    pub const TILT: Var = real("tilt", "rad")
        .output()
        .depends_on(&[ATTITUDE.span()])
        .display_unit("deg");
    /// Vehicle mass m (white vehicle 0.71 kg, Table 1); must be > 0
    #[vr(50)]
    pub const MASS: Var = real("mass", "kg").parameter().range(&limits::MASS);
    /// Principal moments of inertia J_B, body frame (estimated from the component masses,
    /// models/src/annular/params.rs)
    pub const INERTIA: Var = real("inertia", "kg.m2")
        .parameter()
        .vector(3)
        .range(&limits::INERTIA)
        .components(&["Jxx", "Jyy", "Jzz"]);
    /// Products of inertia (J = [[Jxx,Jxy,Jxz],[Jxy,Jyy,Jyz],[Jxz,Jyz,Jzz]]); J must be positive
    /// definite
    pub const INERTIA_PRODUCTS: Var = real("inertia_products", "kg.m2")
        .parameter()
        .vector(3)
        .range(&limits::INERTIA_PRODUCT)
        .components(&["Jxy", "Jxz", "Jyz"]);
    /// Gravity vector g, world NED (the paper's g^I = (0, 0, 9.81) in its z-up frame)
    pub const GRAVITY: Var = real("gravity", "m/s2")
        .parameter()
        .vector(3)
        .range(&limits::GRAVITY)
        .components(NED);
    /// Axial moment of inertia J_P of one rotor (propeller + motor bell), eq. (8)-(9) (estimate);
    /// with motor_constant and motor_resistance it must give a motor time constant of at least 1 ms
    /// at hover (the integration substep)
    pub const ROTOR_INERTIA: Var = real("rotor_inertia", "kg.m2")
        .parameter()
        .range(&limits::ROTOR_INERTIA);
    /// Motor torque / back-EMF constant K_m of eq. (9), in N.m/A = V.s/rad (estimate: 1400 rpm/V);
    /// must be > 0
    pub const MOTOR_CONSTANT: Var = real("motor_constant", "N.m/A")
        .parameter()
        .range(&limits::MOTOR_CONSTANT);
    /// Motor winding resistance R_m of eq. (9) (estimate); must be > 0
    pub const MOTOR_RESISTANCE: Var = real("motor_resistance", "Ohm")
        .parameter()
        .range(&limits::MOTOR_RESISTANCE);
    /// Largest motor voltage (3S LiPo); motor_voltage is clamped to [0, supply_voltage]
    pub const SUPPLY_VOLTAGE: Var = real("supply_voltage", "V")
        .parameter()
        .range(&limits::SUPPLY_VOLTAGE);
    /// Spin direction of each rotor about +k_B, +1 or -1 (the sign of the paper's Omega_i; must
    /// match annular_propellers)
    pub const ROTOR_SPIN: Var = real("rotor_spin", "1")
        .parameter()
        .vector(4)
        .min(-1.0)
        .max(1.0)
        .components(ROTORS);
    // The 17 derivatives, contiguous in state order.
    /// Time derivative of position, eq. (5)
    #[vr(80)]
    pub const DER_POSITION: Var = real("der(position)", "m/s")
        .derivative_of(POSITION)
        .components(NED)
        .depends_on_each(&[VELOCITY.span()]);
    /// Time derivative of velocity, eq. (6): g + R F^B / m
    pub const DER_VELOCITY: Var = real("der(velocity)", "m/s2")
        .derivative_of(VELOCITY)
        .components(NED)
        .depends_on(&[ATTITUDE.span(), FORCE.span(), WING_FORCE.span()]);
    /// Time derivative of the attitude quaternion, eq. (7): q_dot = q (0, omega) / 2
    pub const DER_ATTITUDE: Var = real("der(attitude)", "1/s")
        .derivative_of(ATTITUDE)
        .components(WXYZ)
        .depends_on(&[ATTITUDE.span(), ANGULAR_VELOCITY.span()]);
    /// Time derivative of the body rates, eq. (8), with the rotors' reaction and gyroscopic terms
    pub const DER_ANGULAR_VELOCITY: Var = real("der(angular_velocity)", "rad/s2")
        .derivative_of(ANGULAR_VELOCITY)
        .components(XYZ)
        .depends_on(&[
            ANGULAR_VELOCITY.span(),
            ROTOR_SPEED.span(),
            MOMENT.span(),
            WING_MOMENT.span(),
            MOTOR_VOLTAGE.span(),
            ROTOR_TORQUE.span(),
        ]);
    /// Rotor acceleration, eq. (9): (K_m (u - K_m w)/R_m - Q) / J_P
    pub const DER_ROTOR_SPEED: Var = real("der(rotor_speed)", "rad/s2")
        .derivative_of(ROTOR_SPEED)
        .components(ROTORS)
        .depends_on_each(&[
            ROTOR_SPEED.span(),
            MOTOR_VOLTAGE.span(),
            ROTOR_TORQUE.span(),
        ]);
}

const N_STATES: usize = AnnularState::DIM;
// The states and their derivatives are read and written as one array each.
const _: () = assert!(ROTOR_SPEED.next_vr() - POSITION.vr == N_STATES as u32);
const _: () = assert!(DER_ROTOR_SPEED.next_vr() - DER_POSITION.vr == N_STATES as u32);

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
    /// Eq. (5)–(9) of Gill & D'Andrea 2020 and the tilt (71), written once for the evaluation
    /// (f64) and its directional derivatives (dual numbers). The rotation uses the normalised
    /// attitude; q̇ uses the raw quaternion the solver holds (as `annular::rk4_step` does),
    /// which keeps its norm constant in exact arithmetic.
    fn continuous<S: Store>(&self, v: &mut S) {
        // The inputs in the order of `AnnularInput::to_array`, the wing load added to the body
        // load; the 17 states and their derivatives are contiguous, in state order.
        let (force, wing_force) = (v.array::<3>(FORCE), v.array::<3>(WING_FORCE));
        let (moment, wing_moment) = (v.array::<3>(MOMENT), v.array::<3>(WING_MOMENT));
        let (voltage, torque) = (v.array::<4>(MOTOR_VOLTAGE), v.array::<4>(ROTOR_TORQUE));
        let u: [S::Scalar; 14] = std::array::from_fn(|k| match k {
            0..4 => voltage[k],
            4..7 => force[k - 4] + wing_force[k - 4],
            7..10 => moment[k - 7] + wing_moment[k - 7],
            _ => torque[k - 10],
        });
        let x = v.array::<N_STATES>(POSITION.vr);
        v.set_array(
            DER_POSITION.vr,
            &annular::derivatives_generic(&self.params, &x, &u),
        );
        let attitude = normalized_quaternion(x[6], x[7], x[8], x[9]);
        v.set_real(TILT, annular::dynamics::tilt_generic(&attitude));
    }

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
        ModelInfo::new(
            "annular_dynamics",
            "Annular-wing quadrotor rigid body with rotor inertia and motor electrical dynamics (Gill & D'Andrea 2020, eq. (5)-(9)); NED world, body k_B = thrust axis",
        )
        .vars(VARIABLES)
        .set_starts(MOTOR_VOLTAGE, &[u_h; 4])
        .set_starts(FORCE, &[0.0, 0.0, p.mass * p.gravity.z])
        .set_starts(ROTOR_TORQUE, &[q_h; 4])
        .set_starts(ROTOR_SPEED, &[w_h; 4])
        .set_start(MASS, p.mass)
        .set_starts(INERTIA, &[j[(0, 0)], j[(1, 1)], j[(2, 2)]])
        .set_starts(INERTIA_PRODUCTS, &[j[(0, 1)], j[(0, 2)], j[(1, 2)]])
        .set_starts(GRAVITY, p.gravity.as_slice())
        .set_start(ROTOR_INERTIA, p.rotor_inertia)
        .set_start(MOTOR_CONSTANT, p.motor_constant)
        .set_start(MOTOR_RESISTANCE, p.motor_resistance)
        .set_start(SUPPLY_VOLTAGE, p.supply_voltage)
        .set_starts(ROTOR_SPIN, &p.rotor_spin)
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
        unit_params::nonzero_quaternion_start(v, ATTITUDE)?;
        Ok(Dynamics {
            params,
            warned_voltage: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let voltage = Vector4::from(v.array::<4>(MOTOR_VOLTAGE));
        if voltage
            .iter()
            .any(|u| !(0.0..=self.params.supply_voltage).contains(u))
        {
            let message = format!(
                "motor_voltage {:?} outside [0, supply_voltage = {}] V: clamped (ESC saturation)",
                voltage.as_slice(),
                self.params.supply_voltage
            );
            unit_params::warn_once(&mut self.warned_voltage, log, &message);
        }
        self.continuous(v);
        Ok(())
    }

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate_dual(&self, _time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        self.continuous(v);
        Some(Ok(()))
    }

    /// Keep the attitude a unit quaternion between Co-Simulation substeps (as the library's
    /// RK4 step does).
    fn project_states(&self, v: &mut Values) {
        let x = v.array::<N_STATES>(POSITION.vr);
        let q = Quaternion::new(x[6], x[7], x[8], x[9]);
        if q.norm() > 0.0 {
            v.set_array(POSITION.vr, &AnnularState::from_array(&x).to_array());
        }
    }
}

export_fmi2!(Dynamics);
