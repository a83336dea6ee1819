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

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::inner_allocation::{
    AllocationMode, InnerAllocation, InnerAllocationParams, InnerInputs,
};
use vtol_controllers::annular::{AnnularError, SampleStatus, hover_attitude};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient};

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// command and speeds, the air density and the solver defaults
/// (`InnerAllocationParams::default()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, boolean, integer, real};
    use vtol_controllers::annular::inner_allocation::InnerAllocationParams;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

    /// Commanded body torque tau^cmd (from annular_attitude_control), body frame
    pub const TORQUE_CMD: Var = real("torque_cmd", "N.m")
        .input()
        .vector(3)
        .range(&limits::MOMENT)
        .components(XYZ);
    /// Commanded collective thrust T^cmd (from annular_position_control) (default: hover m g)
    pub const THRUST_CMD: Var = real("thrust_cmd", "N").input().range(&limits::FORCE);
    /// Reference velocity relative to the air, world NED (annular_position_control.air_velocity_ref
    /// = v_ref - wind estimate; or v_ref for the paper's still air): the air velocity through the
    /// rotors and over the wing is -R_cmd^T velocity_ref
    pub const VELOCITY_REF: Var = real("velocity_ref", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Commanded attitude R_B^cmd, quaternion (w, x, y, z), body to world NED; zero is read as the
    /// identity with a warning
    pub const ATTITUDE_CMD: Var = real("attitude_cmd", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);

    /// Every input: Algorithm 1 is a function of all of them.
    const INPUTS: &[Span] = &[
        TORQUE_CMD.span(),
        THRUST_CMD.span(),
        VELOCITY_REF.span(),
        ATTITUDE_CMD.span(),
    ];

    /// Commanded rotor speed magnitudes Omega^cmd: the Algorithm 1 solution, or Omega_H if
    /// use_hover_allocation
    #[vr(20)]
    pub const ROTOR_SPEED_CMD: Var = real("rotor_speed_cmd", "rad/s")
        .discrete_output()
        .vector(4)
        .components(ROTORS)
        .depends_on(INPUTS);
    /// Hover allocation Omega_H = sqrt(C^-1 [tau; T]) of eq. (61), negative squares clamped to 0
    /// (Fig. 14's standard hover model)
    pub const HOVER_ROTOR_SPEED: Var = real("hover_rotor_speed", "rad/s")
        .discrete_output()
        .vector(4)
        .components(ROTORS)
        .depends_on(INPUTS);
    /// Relative residual of (52) at rotor_speed_cmd, |W*W + C^-1 D W - b| / |b|
    pub const RESIDUAL: Var = real("residual", "1").discrete_output().depends_on(INPUTS);
    /// Applications of the fixed-point map (63) at the last sample (0 if the warm start already met
    /// the tolerance, or with use_hover_allocation)
    pub const ITERATIONS: Var = integer("iterations", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// Algorithm 1 met the tolerance within max_iterations
    pub const CONVERGED: Var = boolean("converged", true)
        .discrete_output()
        .depends_on(INPUTS);
    /// A radicand of (63) was clamped at zero (a rotor asked for negative thrust even after the
    /// torque was scaled back; with use_hover_allocation: an entry of Omega_H^2 was negative)
    pub const SATURATED: Var = boolean("saturated", false)
        .discrete_output()
        .depends_on(INPUTS);
    /// 0 ok; 1 the sample failed (inputs so large that (52) overflows): outputs held
    pub const STATUS: Var = integer("status", 0).discrete_output().depends_on(INPUTS);
    /// Newton steps of (52) that carried the previous solution to this sample's command before the
    /// iterations (0 at the first sample, 2 after a jump of the command)
    pub const PREDICTOR_STEPS: Var = integer("predictor_steps", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// Factor the commanded torque was scaled by so that every rotor keeps thrust >= 0 at the
    /// commanded thrust (1 = as commanded)
    pub const TORQUE_SCALE: Var = real("torque_scale", "1")
        .discrete_output()
        .start(1.0)
        .depends_on(INPUTS);
    /// Sample period (500 Hz); must be > 0
    #[vr(50)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(super::DEFAULT_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    /// Vehicle model of the allocation (rotor layout, Table 3 propellers, wing moment fit): 0 =
    /// white, 1 = blue
    pub const VEHICLE: Var = integer("vehicle", 0).min(0.0).max(1.0);
    /// Air density rho of the propeller and wing models; must be > 0
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Stop when the relative residual of (52) is at most this; must be > 0
    pub const TOLERANCE: Var = real("tolerance", "1")
        .parameter()
        .range(&InnerAllocationParams::TOLERANCE);
    /// At most this many applications of (63) per sample
    pub const MAX_ITERATIONS: Var = integer("max_iterations", 0)
        .min(1.0)
        .max(*InnerAllocationParams::MAX_ITERATIONS.end() as f64);
    /// Output the hover allocation Omega_H (61) as rotor_speed_cmd instead of the Algorithm 1
    /// solution, Algorithm 1 not run (the comparison of Fig. 14)
    pub const USE_HOVER_ALLOCATION: Var = boolean("use_hover_allocation", false);
}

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
        ModelInfo::new(
            "annular_inner_allocation",
            "Annular-wing inner control allocation (Gill & D'Andrea 2020, sec. 3.6, Algorithm 1, eq. (49)-(68)): rotor speeds for the commanded torque and thrust in oblique flow, fixed point warm-started; sampled",
        )
        .vars(VARIABLES)
        .set_start(THRUST_CMD, p.mass * p.gravity.z)
        .set_starts(ATTITUDE_CMD, &[hq.w, hq.i, hq.j, hq.k])
        .set_starts(ROTOR_SPEED_CMD, &[w_h; 4])
        .set_starts(HOVER_ROTOR_SPEED, &[w_h; 4])
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(TOLERANCE, s.tolerance)
        .set_start(MAX_ITERATIONS, s.max_iterations as f64)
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
        let attitude_cmd =
            unit_params::attitude_input(v, ATTITUDE_CMD, &mut self.warned_attitude, log);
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
                v.set_integer(STATUS, SampleStatus::Ok as i32);
            }
            Err(e) => {
                let message =
                    format!("inner allocation at t = {t} s: {e}; holding the last rotor speeds");
                unit_params::warn_once(&mut self.warned_failed, log, &message);
                v.set_integer(STATUS, SampleStatus::Failed as i32);
            }
        }
    }
}

export_fmi2!(InnerAllocationUnit);
