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
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–3 | `attitude_cmd[4]` (w, x, y, z), body → NED | input |
//! | 4–6 | `angular_velocity_ref[3]` rad/s, B_ref | input |
//! | 7–9 | `angular_acceleration_ref[3]` rad/s², B_ref | input |
//! | 10–13 | `attitude[4]` (w, x, y, z), estimated | input |
//! | 14–16 | `angular_velocity[3]` rad/s, body | input |
//! | 17–20 | `attitude_ref[4]` (w, x, y, z), reference | input |
//! | 30–32 | `torque_cmd[3]` N·m, body | discrete output |
//! | 33 | `tilt_error` rad | discrete output |
//! | 34 | `twist_error` rad | discrete output |
//! | 35 | `lyapunov` (A19), J = N·m | discrete output |
//! | 36 | `status` (Integer: 0 ok, 1 failed, torque held) | discrete output |
//! | 50 | `sample_period` s | parameter |
//! | 51–53 | `inertia[3]` kg·m² | parameter |
//! | 54–56 | `inertia_products[3]` kg·m² (Jxy, Jxz, Jyz) | parameter |
//! | 57 | `k_tilt` N·m | parameter |
//! | 58 | `k_twist` N·m | parameter |
//! | 59–61 | `rate_damping[3]` 1/s | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, integer, real,
};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::AnnularError;
use vtol_controllers::annular::attitude::{AttitudeController, AttitudeInputs, AttitudeParams};
use vtol_controllers::annular::hover_attitude;
use vtol_models::annular::AnnularParams;
use vtol_models::limits;

pub const ATTITUDE_CMD: Vr = 0;
pub const ANGULAR_VELOCITY_REF: Vr = 4;
pub const ANGULAR_ACCELERATION_REF: Vr = 7;
pub const ATTITUDE: Vr = 10;
pub const ANGULAR_VELOCITY: Vr = 14;
pub const ATTITUDE_REF: Vr = 17;
pub const TORQUE_CMD: Vr = 30;
pub const TILT_ERROR: Vr = 33;
pub const TWIST_ERROR: Vr = 34;
pub const LYAPUNOV: Vr = 35;
/// Integer.
pub const STATUS: Vr = 36;
pub const SAMPLE_PERIOD: Vr = 50;
pub const INERTIA: Vr = 51;
pub const INERTIA_PRODUCTS: Vr = 54;
pub const K_TILT: Vr = 57;
pub const K_TWIST: Vr = 58;
pub const RATE_DAMPING: Vr = 59;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

const XYZ: &[&str] = &["x", "y", "z"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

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
fn quat_input(v: &Values, vr: Vr) -> Option<UnitQuaternion<f64>> {
    let [w, x, y, z] = v.array::<4>(vr);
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
        let inputs: Vec<Vr> = (ATTITUDE_CMD..ATTITUDE_REF + 4).collect();
        let out = |name: &str, vr: Vr, unit: &'static str| {
            real(name, vr, unit)
                .discrete_output()
                .depends_on(inputs.clone())
        };
        ModelInfo::new(
            "annular_attitude_control",
            "Annular-wing tilt-prioritized attitude control (Gill & D'Andrea 2020, eq. (48), Appendix B tilt-twist decomposition); sampled, body k_B = thrust axis",
        )
        .var(real("attitude_cmd", ATTITUDE_CMD, "1").input().starts(&hover).range(&limits::QUATERNION).components(WXYZ).describe("Commanded attitude R_B^cmd (from annular_position_control), quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning"))
        .var(real("angular_velocity_ref", ANGULAR_VELOCITY_REF, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Feed-forward body rate omega_Bref/I in the reference body frame B_ref"))
        .var(real("angular_acceleration_ref", ANGULAR_ACCELERATION_REF, "rad/s2").input().vector(3).range(&limits::ANGULAR_ACCELERATION).components(XYZ).describe("Feed-forward angular acceleration in the reference body frame B_ref"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&hover).range(&limits::QUATERNION).components(WXYZ).describe("Estimated attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Estimated body rate omega_B/I, body frame"))
        .var(real("attitude_ref", ATTITUDE_REF, "1").input().starts(&hover).range(&limits::QUATERNION).components(WXYZ).describe("Reference attitude R_B^ref (from annular_position_control), quaternion (w, x, y, z): rotates the reference rates into the body frame; zero means attitude_cmd (with a warning)"))
        .var(out("torque_cmd", TORQUE_CMD, "N.m").vector(3).components(XYZ).describe("Commanded body torque tau^cmd of eq. (48), body frame"))
        .var(out("tilt_error", TILT_ERROR, "rad").display_unit("deg").describe("Tilt angle of the error q_B^Bcmd (angle between the actual and commanded thrust axes), Appendix B"))
        .var(out("twist_error", TWIST_ERROR, "rad").display_unit("deg").describe("Signed twist angle of the error about k_B, Appendix B"))
        .var(out("lyapunov", LYAPUNOV, "N.m").describe("Lyapunov function V of (A19), an energy (J = N.m)"))
        .var(integer("status", STATUS, 0).discrete_output().depends_on(inputs.clone()).describe("0 ok; 1 the law failed (a non-unit or overflowing input): torque held"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(DEFAULT_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("Sample period (500 Hz); must be > 0"))
        .var(real("inertia", INERTIA, "kg.m2").parameter().starts(&[p.inertia[(0, 0)], p.inertia[(1, 1)], p.inertia[(2, 2)]]).range(&limits::INERTIA).components(&["Jxx", "Jyy", "Jzz"]).describe("Principal moments of inertia J of the feed-forward (white vehicle, estimated)"))
        .var(real("inertia_products", INERTIA_PRODUCTS, "kg.m2").parameter().vector(3).range(&limits::INERTIA_PRODUCT).components(&["Jxy", "Jxz", "Jyz"]).describe("Products of inertia (J symmetric positive definite)"))
        .var(real("k_tilt", K_TILT, "N.m").parameter().start(p.k_tilt).range(&AttitudeParams::GAIN).describe("Tilt gain k_p,tilt of (48); must be > 0"))
        .var(real("k_twist", K_TWIST, "N.m").parameter().start(p.k_twist).range(&AttitudeParams::GAIN).describe("Twist gain k_p,psi of (48); must be > 0"))
        .var(real("rate_damping", RATE_DAMPING, "1/s").parameter().starts(&d).range(&AttitudeParams::RATE_DAMPING).components(XYZ).describe("Rate-damping frequencies: K_D = diag(Jxx d_x, Jyy d_y, Jzz d_z) of (48) (default 2 zeta omega: tilt 16 rad/s, twist 4 rad/s, zeta 0.8); must be > 0"))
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
                v.set_integer(STATUS, 0);
            }
            Err(e) => {
                unit_params::warn_once(
                    &mut self.warned_failed,
                    log,
                    &format!("attitude law at t = {t} s: {e}; holding the last torque"),
                );
                v.set_integer(STATUS, 1);
            }
        }
    }
}

export_fmi2!(AttitudeControl);
