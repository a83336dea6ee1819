//! The declaration of the `flatness` unit, its variables and its model description, in a file of
//! its own: it defines no `fmi2*` symbols, so the `mpc` crate's tests can compile it next to
//! mpc's declaration and compare the preview of the two (`mpc/tests/preview_layout.rs`).

use super::preview;
use fmu_export::{DefaultExperiment, ModelInfo};
use vars::*;
use vtol_controllers::flatness::FlatnessParams;

/// The unit's variables, one declaration each; value references follow the order. The
/// thresholds' defaults (`FlatnessParams::honghu()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use super::preview;
    use fmu_export::declare::{Span, Var, block, integer, real};
    use vtol_controllers::flatness::FlatnessParams;
    use vtol_controllers::mpc::MAX_HORIZON;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    /// The only input: every output depends on it.
    const WIND: &[Span] = &[WIND_ESTIMATE.span()];
    /// A held output of the transform.
    const fn out(name: &'static str, unit: &'static str) -> Var {
        real(name, unit).discrete_output().depends_on(WIND)
    }

    /// Surrogate wind w_bar compensated in the transform (sec. 4.4; 0 = no compensation)
    pub const WIND_ESTIMATE: Var = real("wind_estimate", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Reference position p_d, world NED
    #[vr(10)]
    pub const POSITION_REF: Var = out("position_ref", "m").vector(3).components(NED);
    /// Reference velocity v_d, world NED
    pub const VELOCITY_REF: Var = out("velocity_ref", "m/s").vector(3).components(NED);
    /// Reference attitude R_d as a quaternion (w, x, y, z), eq. (24)
    pub const ATTITUDE_REF: Var = out("attitude_ref", "1").vector(4).components(WXYZ);
    /// Reference thrust acceleration a_T, eq. (20a)/(35)
    pub const THRUST_ACCEL_REF: Var = out("thrust_accel_ref", "m/s2");
    /// Reference thrust m a_T (drives tailsitter_dynamics.thrust open loop)
    pub const THRUST_REF: Var = out("thrust_ref", "N");
    /// Reference body rates omega_d, eq. (29)
    pub const ANGULAR_VELOCITY_REF: Var = out("angular_velocity_ref", "rad/s")
        .vector(3)
        .components(XYZ);
    /// Reference body angular acceleration, eq. (31)
    pub const ANGULAR_ACCELERATION_REF: Var = out("angular_acceleration_ref", "rad/s2")
        .vector(3)
        .components(XYZ);
    /// Reference control torque tau_d, eq. (32)
    pub const TORQUE_REF: Var = out("torque_ref", "N.m").vector(3).components(XYZ);
    /// Reference angle of attack, root of F(alpha) = 0, eq. (22)
    pub const ANGLE_OF_ATTACK_REF: Var = out("angle_of_attack_ref", "rad").display_unit("deg");
    /// Reference airspeed |v_d - w_bar|
    pub const AIRSPEED_REF: Var = out("airspeed_ref", "m/s");
    /// Branch of Algorithm 1: 0 regular, 1 low airspeed (|v_a| < v_min), 2 gamma singular, 3 the
    /// blend band between them
    pub const BRANCH: Var = integer("branch", 0).discrete_output().depends_on(WIND);
    /// Preview: row j is p_d at t + (j-1) preview_step
    #[vr(preview::POSITION.vr)]
    pub const PREVIEW_POSITION: Var = preview::POSITION.discrete_output().depends_on(WIND);
    /// Preview: row j is v_d at t + (j-1) preview_step
    #[vr(preview::VELOCITY.vr)]
    pub const PREVIEW_VELOCITY: Var = preview::VELOCITY.discrete_output().depends_on(WIND);
    /// Preview: row j is the attitude quaternion at t + (j-1) preview_step
    #[vr(preview::ATTITUDE.vr)]
    pub const PREVIEW_ATTITUDE: Var = preview::ATTITUDE.discrete_output().depends_on(WIND);
    /// Preview: entry j is a_T at t + (j-1) preview_step
    #[vr(preview::THRUST_ACCEL.vr)]
    pub const PREVIEW_THRUST_ACCEL: Var = preview::THRUST_ACCEL.discrete_output().depends_on(WIND);
    /// Preview: row j is omega_d at t + (j-1) preview_step
    #[vr(preview::ANGULAR_VELOCITY.vr)]
    pub const PREVIEW_ANGULAR_VELOCITY: Var =
        preview::ANGULAR_VELOCITY.discrete_output().depends_on(WIND);
    const _: () = assert!(
        preview::is_layout(&[
            PREVIEW_POSITION,
            PREVIEW_VELOCITY,
            PREVIEW_ATTITUDE,
            PREVIEW_THRUST_ACCEL,
            PREVIEW_ANGULAR_VELOCITY,
        ]),
        "the preview outputs are not at the value references of the preview layout"
    );
    /// The trajectory_file parameter (unit_params::trajectory)
    #[vr(400)]
    pub const TRAJECTORY: Var = block(unit_params::trajectory::VARIABLES);
    /// MPC horizon N: preview rows beyond N + 1 repeat row N + 1
    pub const HORIZON: Var = integer("horizon", MAX_HORIZON as i32)
        .min(1.0)
        .max(MAX_HORIZON as f64);
    /// Time between preview rows (the MPC sample period, 100 Hz)
    pub const PREVIEW_STEP: Var = real("preview_step", "s")
        .parameter()
        .start(0.01)
        .range(&limits::SAMPLE_PERIOD);
    /// Sample period of the reference now; preview_step must be a whole multiple
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(0.001)
        .range(&limits::SAMPLE_PERIOD);
    /// Airspeed threshold of the low-airspeed branch (sec. 4.3.2)
    pub const V_MIN: Var = real("v_min", "m/s")
        .parameter()
        .range(&FlatnessParams::V_MIN);
    /// Angle threshold of the set Gamma (sec. 4.3.3), strictly inside (0, pi/2)
    pub const GAMMA_MIN: Var = real("gamma_min", "rad")
        .parameter()
        .range(&FlatnessParams::GAMMA_MIN)
        .display_unit("deg");
    /// Airspeed band above v_min over which y_b moves smoothly from the held rule (36) to (17)
    /// (0 = the paper's switch)
    pub const V_BLEND: Var = real("v_blend", "m/s")
        .parameter()
        .range(&FlatnessParams::V_BLEND);
    /// Band of gamma above gamma_min over which y_b moves smoothly from (36) to (17) (0 = the
    /// paper's switch; gamma_min + gamma_blend < pi/2)
    pub const GAMMA_BLEND: Var = real("gamma_blend", "rad")
        .parameter()
        .range(&FlatnessParams::GAMMA_BLEND)
        .display_unit("deg");
    /// mass, inertia[3], inertia_products[3], gravity[3] (unit_params::rigid_body)
    #[vr(410)]
    pub const RIGID_BODY: Var = block(unit_params::rigid_body::VARIABLES);
    /// air_density … drag_scale, coefficient_table at +10 (unit_params::aero)
    #[vr(430)]
    pub const AERO: Var = block(unit_params::aero::VARIABLES);
}

/// The model description: the variables, the trajectory, rigid-body and aerodynamic blocks,
/// and the default experiment.
pub fn model_info() -> ModelInfo {
    let p = FlatnessParams::honghu();
    let info = ModelInfo::new(
        "flatness",
        "Differential-flatness transform of the tail-sitter (Lu et al. 2023, Algorithm 1): reference state, input and MPC preview from a flat-output trajectory",
    )
    .vars(VARIABLES)
    .set_start(V_MIN, p.v_min)
    .set_start(GAMMA_MIN, p.gamma_min)
    .set_start(V_BLEND, p.v_blend)
    .set_start(GAMMA_BLEND, p.gamma_blend)
    .experiment(DefaultExperiment {
        stop_time: 12.0,
        ..Default::default()
    });
    let info = unit_params::trajectory::declare(info, TRAJECTORY);
    let info = unit_params::rigid_body::declare(info, RIGID_BODY);
    unit_params::aero::declare(info, AERO)
}
