//! `annular_inner_allocation`: the inner control allocation of Gill & D'Andrea (2020) §3.6,
//! Algorithm 1 (`vtol_controllers::annular::inner_allocation`): the rotor speeds that produce
//! the commanded body torque and collective thrust in oblique flow, by the fixed-point
//! iteration (63) of (52), `Ω ← √(Ω_H² − C⁻¹DΩ − C⁻¹([M̄_W; 0] + o))`, warm-started from the
//! previous sample's solution carried to the new command by one or two Newton steps of (52)
//! (`predictor_steps`; the solution is kept in the unit state, so FMU state get/set restores
//! it); the first sample starts from the hover solution Ω_H (61).
//!
//! The unit runs the library's `InnerAllocation` block, as the library cascade does: a torque
//! that no rotor speeds give at the commanded thrust is first scaled back along its direction
//! until every rotor keeps some thrust (`torque_scale` < 1; thrust priority, as quadrotor
//! mixers desaturate), and the radicands of (63) are clamped only if that was not enough
//! (`saturated`).
//!
//! `hover_rotor_speed` is Ω_H of the same command, the "standard hover model" of Fig. 14. With
//! `use_hover_allocation` the unit outputs Ω_H as `rotor_speed_cmd` instead and Algorithm 1
//! does not run (`iterations` 0; `residual` and `converged` then tell how far Ω_H is from
//! solving (52)): this is the comparison of Fig. 14, reported as the library reports it.
//!
//! Sampled at `sample_period` (500 Hz); outputs held between samples. A zero `attitude_cmd` is
//! read as the identity with a warning; a failed sample (an input so large that (52)
//! overflows) holds the last output with a warning and `status` 1.
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–2 | `torque_cmd[3]` N·m, body | input |
//! | 3 | `thrust_cmd` N | input |
//! | 4–6 | `velocity_ref[3]` m/s, NED (or the estimated velocity) | input |
//! | 7–10 | `attitude_cmd[4]` (w, x, y, z), body → NED | input |
//! | 20–23 | `rotor_speed_cmd[4]` rad/s | discrete output |
//! | 24–27 | `hover_rotor_speed[4]` rad/s, Ω_H (61) | discrete output |
//! | 28 | `residual` (relative, of (52)) | discrete output |
//! | 29 | `iterations` (Integer) | discrete output |
//! | 30 | `converged` (Boolean) | discrete output |
//! | 31 | `saturated` (Boolean) | discrete output |
//! | 32 | `status` (Integer: 0 ok, 1 failed, held) | discrete output |
//! | 33 | `predictor_steps` (Integer) | discrete output |
//! | 34 | `torque_scale` (the commanded torque's share allocated) | discrete output |
//! | 50 | `sample_period` s | parameter |
//! | 51 | `vehicle` (Integer: 0 white, 1 blue) | parameter |
//! | 52 | `air_density` kg/m³ | parameter |
//! | 53 | `tolerance` | parameter |
//! | 54 | `max_iterations` (Integer) | parameter |
//! | 55 | `use_hover_allocation` (Boolean) | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, boolean, export_fmi2, integer,
    real,
};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::AnnularError;
use vtol_controllers::annular::hover_attitude;
use vtol_controllers::annular::inner_allocation::{
    AllocationMode, InnerAllocation, InnerAllocationParams, InnerInputs,
};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient};
use vtol_models::limits;

pub const TORQUE_CMD: Vr = 0;
pub const THRUST_CMD: Vr = 3;
pub const VELOCITY_REF: Vr = 4;
pub const ATTITUDE_CMD: Vr = 7;
pub const ROTOR_SPEED_CMD: Vr = 20;
pub const HOVER_ROTOR_SPEED: Vr = 24;
pub const RESIDUAL: Vr = 28;
/// Integer.
pub const ITERATIONS: Vr = 29;
/// Boolean.
pub const CONVERGED: Vr = 30;
/// Boolean.
pub const SATURATED: Vr = 31;
/// Integer.
pub const STATUS: Vr = 32;
/// Integer.
pub const PREDICTOR_STEPS: Vr = 33;
pub const TORQUE_SCALE: Vr = 34;
pub const SAMPLE_PERIOD: Vr = 50;
/// Integer.
pub const VEHICLE: Vr = 51;
pub const AIR_DENSITY: Vr = 52;
pub const TOLERANCE: Vr = 53;
/// Integer.
pub const MAX_ITERATIONS: Vr = 54;
/// Boolean.
pub const USE_HOVER_ALLOCATION: Vr = 55;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

/// The vehicle of the allocation model from the FMU parameters.
pub fn vehicle_params(v: &Values) -> Result<AnnularParams, Error> {
    unit_params::annular::vehicle_in_air(v, VEHICLE, AIR_DENSITY)
}

/// The solver settings from the FMU parameters.
pub fn solver_params(v: &Values) -> Result<InnerAllocationParams, Error> {
    let n = v.integer(MAX_ITERATIONS);
    if n < 1 {
        return Err(Error::new(format!(
            "parameter 'max_iterations' = {n}: must be >= 1"
        )));
    }
    let p = InnerAllocationParams {
        tolerance: v.real(TOLERANCE),
        max_iterations: n as usize,
    };
    p.validate().map_err(|e| lib_error(&e))?;
    Ok(p)
}

/// A library error as an FMU error, the parameter named as the FMU names it.
fn lib_error(e: &AnnularError) -> Error {
    unit_params::annular::controller_error(e, &[])
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct InnerAllocationUnit {
    allocation: InnerAllocation,
    period: f64,
    clock: SampleClock,
    warned_attitude: bool,
    warned_failed: bool,
}

impl Unit for InnerAllocationUnit {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let s = InnerAllocationParams::default();
        let hq = hover_attitude(0.0);
        let hq = hq.quaternion();
        let w_h = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(&p))).sqrt();
        let inputs: Vec<Vr> = (TORQUE_CMD..ATTITUDE_CMD + 4).collect();
        let out = |name: &str, vr: Vr, unit: &'static str| {
            real(name, vr, unit)
                .discrete_output()
                .depends_on(inputs.clone())
        };
        ModelInfo::new(
            "annular_inner_allocation",
            "Annular-wing inner control allocation (Gill & D'Andrea 2020, sec. 3.6, Algorithm 1, eq. (49)-(68)): rotor speeds for the commanded torque and thrust in oblique flow, fixed point warm-started; sampled",
        )
        .var(real("torque_cmd", TORQUE_CMD, "N.m").input().vector(3).range(&limits::MOMENT).components(XYZ).describe("Commanded body torque tau^cmd (from annular_attitude_control), body frame"))
        .var(real("thrust_cmd", THRUST_CMD, "N").input().start(p.mass * p.gravity.z).range(&limits::FORCE).describe("Commanded collective thrust T^cmd (from annular_position_control) (default: hover m g)"))
        .var(real("velocity_ref", VELOCITY_REF, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Reference velocity relative to the air, world NED (annular_position_control.air_velocity_ref = v_ref - wind estimate; or v_ref for the paper's still air): the air velocity through the rotors and over the wing is -R_cmd^T velocity_ref"))
        .var(real("attitude_cmd", ATTITUDE_CMD, "1").input().starts(&[hq.w, hq.i, hq.j, hq.k]).range(&limits::QUATERNION).components(WXYZ).describe("Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning"))
        .var(out("rotor_speed_cmd", ROTOR_SPEED_CMD, "rad/s").starts(&[w_h; 4]).components(ROTORS).describe("Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if use_hover_allocation"))
        .var(out("hover_rotor_speed", HOVER_ROTOR_SPEED, "rad/s").starts(&[w_h; 4]).components(ROTORS).describe("Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0 (Fig. 14's standard hover model)"))
        .var(out("residual", RESIDUAL, "1").describe("Relative residual of (52) at rotor_speed_cmd, |W*W + C^-1 D W - b| / |b|"))
        .var(integer("iterations", ITERATIONS, 0).discrete_output().depends_on(inputs.clone()).describe("Applications of the fixed-point map (63) at the last sample (0 if the warm start already met the tolerance, or with use_hover_allocation)"))
        .var(boolean("converged", CONVERGED, true).discrete_output().depends_on(inputs.clone()).describe("Algorithm 1 met the tolerance within max_iterations"))
        .var(boolean("saturated", SATURATED, false).discrete_output().depends_on(inputs.clone()).describe("A radicand of (63) was clamped at zero (a rotor asked for negative thrust even after the torque was scaled back; with use_hover_allocation: an entry of Omega_H^2 was negative)"))
        .var(out("torque_scale", TORQUE_SCALE, "1").start(1.0).describe("Factor the commanded torque was scaled by so that every rotor keeps thrust >= 0 at the commanded thrust (1 = as commanded)"))
        .var(integer("predictor_steps", PREDICTOR_STEPS, 0).discrete_output().depends_on(inputs.clone()).describe("Newton steps of (52) that carried the previous solution to this sample's command before the iterations (0 at the first sample, 2 after a jump of the command)"))
        .var(integer("status", STATUS, 0).discrete_output().depends_on(inputs.clone()).describe("0 ok; 1 the sample failed (inputs so large that (52) overflows): outputs held"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(DEFAULT_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("Sample period (500 Hz); must be > 0"))
        .var(integer("vehicle", VEHICLE, 0).min(0.0).max(1.0).describe("Vehicle model of the allocation (rotor layout, Table 3 propellers, wing moment fit): 0 = white, 1 = blue"))
        .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho of the propeller and wing models; must be > 0"))
        .var(real("tolerance", TOLERANCE, "1").parameter().start(s.tolerance).range(&InnerAllocationParams::TOLERANCE).describe("Stop when the relative residual of (52) is at most this; must be > 0"))
        .var(integer("max_iterations", MAX_ITERATIONS, s.max_iterations as i32).min(1.0).max(*InnerAllocationParams::MAX_ITERATIONS.end() as f64).describe("At most this many applications of (63) per sample"))
        .var(boolean("use_hover_allocation", USE_HOVER_ALLOCATION, false).describe("Output the hover allocation Omega_H (61) as rotor_speed_cmd instead of the Algorithm 1 solution, Algorithm 1 not run (the comparison of Fig. 14)"))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let period = unit_params::sample_period(v, SAMPLE_PERIOD)?;
        let mode = if v.boolean(USE_HOVER_ALLOCATION) {
            AllocationMode::Hover
        } else {
            AllocationMode::Algorithm1
        };
        let allocation = InnerAllocation::new(vehicle_params(v)?, solver_params(v)?)
            .map_err(|e| lib_error(&e))?
            .with_mode(mode);
        Ok(InnerAllocationUnit {
            allocation,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_attitude: false,
            warned_failed: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl InnerAllocationUnit {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let [w, x, y, z] = v.array::<4>(ATTITUDE_CMD);
        let q = Quaternion::new(w, x, y, z);
        let attitude_cmd = if q.norm() > 1e-9 {
            UnitQuaternion::from_quaternion(q)
        } else {
            if !self.warned_attitude {
                log.warning(
                    "input 'attitude_cmd' is the zero quaternion; using the identity attitude",
                );
                self.warned_attitude = true;
            }
            UnitQuaternion::identity()
        };
        let inputs = InnerInputs {
            torque: Vector3::from(v.array::<3>(TORQUE_CMD)),
            thrust: v.real(THRUST_CMD),
            velocity_ref: Vector3::from(v.array::<3>(VELOCITY_REF)),
            attitude_cmd,
        };
        match self.allocation.step(self.period, &inputs) {
            Ok(o) => {
                v.set_array(ROTOR_SPEED_CMD, o.rotor_speeds.as_slice());
                v.set_real(TORQUE_SCALE, o.torque_scale);
                v.set_array(HOVER_ROTOR_SPEED, o.hover_speeds.as_slice());
                v.set_real(RESIDUAL, o.relative_residual);
                v.set_integer(ITERATIONS, o.iterations as i32);
                v.set_integer(PREDICTOR_STEPS, o.predictor_steps as i32);
                v.set_boolean(CONVERGED, o.converged);
                v.set_boolean(SATURATED, o.saturated);
                v.set_integer(STATUS, 0);
            }
            Err(e) => {
                if !self.warned_failed {
                    log.warning(&format!(
                        "inner allocation at t = {t} s: {e}; holding the last rotor speeds (reported once)"
                    ));
                    self.warned_failed = true;
                }
                v.set_integer(STATUS, 1);
            }
        }
    }
}

export_fmi2!(InnerAllocationUnit);
