//! `annular_attitude_control`: the tilt-prioritized attitude law (48) of Gill & D'Andrea
//! (2020) §3.5, with the tilt–twist decomposition of Appendix B
//! (`vtol_controllers::annular::attitude`):
//!
//! ```text
//! τ = −k_tilt q⃗_tilt − k_ψ q⃗ − K_D ω_{B̂/B^ref} + ω_{B^ref/I} × J ω_{B^ref/I} + J R_{B^ref}^{B̂} ω̇_{B^ref/I}
//! ```
//!
//! The reference rates come from `annular_position_control` in the reference body frame `B_ref`;
//! `attitude_ref` (also from there) rotates them into the estimated body frame. Left at the zero
//! quaternion, `attitude_ref` is taken equal to `attitude_cmd` (with a warning); a zero `attitude`
//! or `attitude_cmd` is read as the identity with a warning (ARCHITECTURE.md §4.8).
//!
//! Sampled at `sample_period` (500 Hz); the torque is held between samples. `K_D` is diagonal,
//! `K_D = diag(J_xx d_x, J_yy d_y, J_zz d_z)` with the rate-damping frequencies `d = rate_damping`
//! (the unit table of the export layer has no N·m·s/rad); the defaults are the library's
//! design for the white vehicle (tilt 16 rad/s, twist 4 rad/s, damping 0.8, the library cascade's).

use fmu_export::declare::Var;
use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::attitude::{AttitudeController, AttitudeInputs, AttitudeParams};
use vtol_controllers::annular::{AnnularError, SampleStatus, hover_attitude};
use vtol_models::annular::AnnularParams;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// attitude and the gains' defaults (the library's design, `default_gains()`) are set in
/// `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, integer, real};
    use vtol_controllers::annular::attitude::AttitudeParams;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];

    /// Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to
    /// world NED; zero is read as the identity with a warning
    pub const ATTITUDE_CMD: Var = real("attitude_cmd", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Feed-forward body rate omega_Bref/I in the reference body frame B_ref
    pub const ANGULAR_VELOCITY_REF: Var = real("angular_velocity_ref", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Feed-forward angular acceleration in the reference body frame B_ref
    pub const ANGULAR_ACCELERATION_REF: Var = real("angular_acceleration_ref", "rad/s2")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_ACCELERATION)
        .components(XYZ);
    /// Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity
    /// with a warning
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Estimated body rate omega_B/I, body frame
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates
    /// the reference rates into the body frame; zero means attitude_cmd (with a warning)
    pub const ATTITUDE_REF: Var = real("attitude_ref", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);

    /// Every input: law (48) is a function of all of them.
    const INPUTS: &[Span] = &[
        ATTITUDE_CMD.span(),
        ANGULAR_VELOCITY_REF.span(),
        ANGULAR_ACCELERATION_REF.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
        ATTITUDE_REF.span(),
    ];

    /// Commanded body torque tau^cmd of eq. (48), body frame
    #[vr(30)]
    pub const TORQUE_CMD: Var = real("torque_cmd", "N.m")
        .discrete_output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Tilt angle of the error q_B^Bcmd (angle between the actual and commanded thrust axes),
    /// Appendix B
    pub const TILT_ERROR: Var = real("tilt_error", "rad")
        .discrete_output()
        .display_unit("deg")
        .depends_on(INPUTS);
    /// Signed twist angle of the error about k_B, Appendix B
    pub const TWIST_ERROR: Var = real("twist_error", "rad")
        .discrete_output()
        .display_unit("deg")
        .depends_on(INPUTS);
    /// Lyapunov function V of (A19), an energy (J = N.m)
    pub const LYAPUNOV: Var = real("lyapunov", "N.m").discrete_output().depends_on(INPUTS);
    /// 0 ok; 1 the law failed (a non-unit or overflowing input): torque held
    pub const STATUS: Var = integer("status", 0).discrete_output().depends_on(INPUTS);
    /// Sample period (500 Hz); must be > 0
    #[vr(50)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(super::DEFAULT_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    /// Principal moments of inertia J of the feed-forward (white vehicle, estimated)
    pub const INERTIA: Var = real("inertia", "kg.m2")
        .parameter()
        .vector(3)
        .range(&limits::INERTIA)
        .components(&["Jxx", "Jyy", "Jzz"]);
    /// Products of inertia (J symmetric positive definite)
    pub const INERTIA_PRODUCTS: Var = real("inertia_products", "kg.m2")
        .parameter()
        .vector(3)
        .range(&limits::INERTIA_PRODUCT)
        .components(&["Jxy", "Jxz", "Jyz"]);
    /// Tilt gain k_p,tilt of (48); must be > 0
    pub const K_TILT: Var = real("k_tilt", "N.m")
        .parameter()
        .range(&AttitudeParams::GAIN);
    /// Twist gain k_p,psi of (48); must be > 0
    pub const K_TWIST: Var = real("k_twist", "N.m")
        .parameter()
        .range(&AttitudeParams::GAIN);
    /// Rate-damping frequencies: K_D = diag(Jxx d_x, Jyy d_y, Jzz d_z) of (48) (default 2 zeta
    /// omega: tilt 16 rad/s, twist 4 rad/s, zeta 0.8); must be > 0
    pub const RATE_DAMPING: Var = real("rate_damping", "1/s")
        .parameter()
        .vector(3)
        .range(&AttitudeParams::RATE_DAMPING)
        .components(XYZ);
}

/// The library's default design for the white vehicle and its rate-damping frequencies
/// `K_D,ii / J_ii`.
pub fn default_gains() -> (AttitudeParams, [f64; 3]) {
    let p = AttitudeParams::for_vehicle(&AnnularParams::white()).expect("valid default design");
    let d = [0, 1, 2].map(|i| p.k_d[(i, i)] / p.inertia[(i, i)]);
    (p, d)
}

/// The library's parameters from the FMU parameters.
pub fn attitude_params(v: &Values) -> Result<AttitudeParams, Error> {
    let j = v.array::<3>(INERTIA);
    let pr = v.array::<3>(INERTIA_PRODUCTS);
    let d = v.array::<3>(RATE_DAMPING);
    for (i, x) in d.iter().enumerate() {
        if !AttitudeParams::RATE_DAMPING.contains(x) {
            return Err(Error::new(format!(
                "parameter 'rate_damping[{}]' = {x}: must be in [{}, {}] (1/s)",
                i + 1,
                AttitudeParams::RATE_DAMPING.start(),
                AttitudeParams::RATE_DAMPING.end()
            )));
        }
    }
    let p = AttitudeParams {
        inertia: Matrix3::new(j[0], pr[0], pr[1], pr[0], j[1], pr[2], pr[1], pr[2], j[2]),
        k_tilt: v.real(K_TILT),
        k_twist: v.real(K_TWIST),
        k_d: Matrix3::from_diagonal(&Vector3::new(j[0] * d[0], j[1] * d[1], j[2] * d[2])),
    };
    p.validate().map_err(|e| lib_error(&e))?;
    Ok(p)
}

/// A library error as an FMU error, the parameter named as the FMU names it.
fn lib_error(e: &AnnularError) -> Error {
    unit_params::annular::controller_error(e, &[("k_d", "rate_damping")])
}

/// A quaternion input, `None` if it is (near) zero.
fn quat_input(v: &Values, input: Var) -> Option<UnitQuaternion<f64>> {
    let [w, x, y, z] = v.array::<4>(input);
    let q = Quaternion::new(w, x, y, z);
    (q.norm() > 1e-9).then(|| UnitQuaternion::from_quaternion(q))
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct AttitudeControl {
    controller: AttitudeController,
    period: f64,
    clock: SampleClock,
    warned_attitude: bool,
    warned_attitude_cmd: bool,
    warned_attitude_ref: bool,
    warned_failed: bool,
}

impl Unit for AttitudeControl {
    fn model_info() -> ModelInfo {
        let (p, d) = default_gains();
        let hq = hover_attitude(0.0);
        let hq = hq.quaternion();
        let hover = [hq.w, hq.i, hq.j, hq.k];
        ModelInfo::new(
            "annular_attitude_control",
            "Annular-wing tilt-prioritized attitude control (Gill & D'Andrea 2020, eq. (48), Appendix B tilt-twist decomposition); sampled, body k_B = thrust axis",
        )
        .vars(VARIABLES)
        .set_starts(ATTITUDE_CMD, &hover)
        .set_starts(ATTITUDE, &hover)
        .set_starts(ATTITUDE_REF, &hover)
        .set_starts(INERTIA, &[0, 1, 2].map(|i| p.inertia[(i, i)]))
        .set_start(K_TILT, p.k_tilt)
        .set_start(K_TWIST, p.k_twist)
        .set_starts(RATE_DAMPING, &d)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let period = unit_params::sample_period(v, SAMPLE_PERIOD)?;
        let controller = AttitudeController::new(attitude_params(v)?).map_err(|e| lib_error(&e))?;
        Ok(AttitudeControl {
            controller,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_attitude: false,
            warned_attitude_cmd: false,
            warned_attitude_ref: false,
            warned_failed: false,
        })
    }

    fmu_export::sample_and_hold!();

    /// Law (48) is a function of the inputs alone (`AttitudeController` keeps only its gains;
    /// the time enters the warning text only). When it fails the outputs are held, but inputs
    /// are held over a step, so every sample of a step succeeds alike or fails alike: the last
    /// sample alone gives the same outputs, and a long step jumps to it.
    fn sample_is_memoryless(&self) -> bool {
        true
    }
}

impl AttitudeControl {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let attitude = quat_input(v, ATTITUDE).unwrap_or_else(|| {
            unit_params::warn_once(
                &mut self.warned_attitude,
                log,
                "input 'attitude' is the zero quaternion; using the identity attitude",
            );
            UnitQuaternion::identity()
        });
        let attitude_cmd = quat_input(v, ATTITUDE_CMD).unwrap_or_else(|| {
            unit_params::warn_once(
                &mut self.warned_attitude_cmd,
                log,
                "input 'attitude_cmd' is the zero quaternion; using the identity attitude",
            );
            UnitQuaternion::identity()
        });
        let attitude_ref = quat_input(v, ATTITUDE_REF).unwrap_or_else(|| {
            unit_params::warn_once(
                &mut self.warned_attitude_ref,
                log,
                "input 'attitude_ref' is the zero quaternion; using attitude_cmd",
            );
            attitude_cmd
        });
        let inputs = AttitudeInputs {
            attitude,
            angular_velocity: Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
            attitude_cmd,
            attitude_ref,
            angular_velocity_ref: Vector3::from(v.array::<3>(ANGULAR_VELOCITY_REF)),
            angular_acceleration_ref: Vector3::from(v.array::<3>(ANGULAR_ACCELERATION_REF)),
        };
        match self.controller.step(self.period, &inputs) {
            Ok(o) => {
                v.set_array(TORQUE_CMD, o.torque.as_slice());
                v.set_real(TILT_ERROR, o.decomposition.tilt_angle());
                v.set_real(TWIST_ERROR, o.decomposition.twist_angle());
                v.set_real(LYAPUNOV, o.lyapunov);
                v.set_integer(STATUS, SampleStatus::Ok as i32);
            }
            Err(e) => {
                unit_params::warn_once(
                    &mut self.warned_failed,
                    log,
                    &format!("attitude law at t = {t} s: {e}; holding the last torque"),
                );
                v.set_integer(STATUS, SampleStatus::Failed as i32);
            }
        }
    }
}

export_fmi2!(AttitudeControl);
