//! `annular_position_control`: the outer loop of the annular-wing cascade of Gill & D'Andrea
//! (2020), Fig. 10 (`vtol_controllers::annular`): the position PID (36), the outer control
//! allocation (37)–(43) from the commanded acceleration to the collective thrust and the
//! commanded attitude (Newton on (42), warm-started), and the feed-forward body rates of §3.4
//! (the same allocation run on the reference acceleration gives the reference attitude,
//! differentiated backwards on SO(3)), low-passed and bounded against the kinks of the wing
//! fit (`feedforward_filter`, `max_feedforward_angular_acceleration`: the library's
//! `FeedForwardShaping`, 20 ms and 30 rad/s² by default as in the §5 flights).
//!
//! Sampled at `sample_period` (500 Hz by default, the paper's fast thread); the outputs are
//! held between samples (Co-Simulation samples inside `doStep`, Model Exchange announces time
//! events). Each sample uses `dt = sample_period`, also the first one (at the start time),
//! whose feed-forward rates are zero (nothing to difference yet).
//!
//! The unit runs the library's `OuterLoop` (`vtol_controllers::annular::outer_loop`), the
//! block the library cascade runs too, so the sequencing and the rules on failure are the
//! library's: a commanded force outside the reach of (41) (Fig. 12) holds the last good
//! command, freezes the PID integrator on the next sample and is reported in
//! `allocation_status` (a warning logged once); a reference force out of reach holds the
//! reference attitude and rates (that sample is then missing from the backward differences).
//!
//! `wind_estimate` (from `annular_wind_observer`) sets the air velocity of both allocations,
//! `v_ref − ŵ`, output as `air_velocity_ref` for `annular_inner_allocation` and
//! `annular_motor_control`; left at 0 it is the paper's still-air assumption (§3.3).
//!
//! The paper gives no gains. The defaults are the library cascade's
//! (`CascadeGains::for_vehicle`): a triple pole at −4 rad/s (`k_pp = 48 1/s²`,
//! `k_pi = 64 1/s³`, `k_pd = 12 1/s`). The export layer's unit table has no
//! 1/s² or 1/s³, so `k_pp` and `k_pi` are given by their roots: `k_pp = kp_frequency²`,
//! `k_pi = ki_frequency³` (both in 1/s); likewise the integrator bound (m·s in the library) is
//! given as the bound on the integral *term*, `max_integral_accel = k_pi · integral_limit`.

use fmu_export::declare::Var;
use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::cascade::CascadeGains;
use vtol_controllers::annular::feedforward::FeedForwardShaping;
use vtol_controllers::annular::outer_allocation::OuterAllocationParams;
use vtol_controllers::annular::outer_loop::{OuterLoop, OuterLoopInputs, OuterLoopStatus};
use vtol_controllers::annular::position::PositionParams;
use vtol_controllers::annular::trajectory::SetPoint;
use vtol_controllers::annular::{AnnularError, hover_attitude};
use vtol_models::annular::AnnularParams;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// command and the gains' defaults (the library cascade's, `CascadeGains::for_vehicle`) are set
/// in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, integer, real};
    use vtol_controllers::annular::feedforward::FeedForwardShaping;
    use vtol_controllers::annular::outer_allocation::OuterAllocationParams;
    use vtol_controllers::annular::position::PositionParams;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    /// Default reference and estimated position, world NED (m): 10 m up, where
    /// `harmonic_jerk_trajectory` starts.
    const START: &[f64] = &[0.0, 0.0, -10.0];

    /// Range of `kp_frequency` and `ki_frequency`, 1/s: their square and cube are the library's
    /// `PositionParams::KP` and `PositionParams::KI` ranges.
    const GAIN_FREQUENCY: limits::Range = 0.0..=1e3;

    /// Reference position p_ref, world NED
    pub const POSITION_REF: Var = real("position_ref", "m")
        .input()
        .starts(START)
        .range(&limits::POSITION)
        .components(NED);
    /// Reference velocity v_ref, world NED; with wind_estimate also sets the air frame (38) and the
    /// wing force
    pub const VELOCITY_REF: Var = real("velocity_ref", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Reference acceleration a_ref, world NED (feed-forward of (36) and the reference attitude of
    /// sec. 3.4)
    pub const ACCELERATION_REF: Var = real("acceleration_ref", "m/s2")
        .input()
        .vector(3)
        .range(&limits::ACCELERATION)
        .components(NED);
    /// Desired twist psi_ref: heading of i_B once untilted, from north toward east
    pub const HEADING_REF: Var = real("heading_ref", "rad")
        .input()
        .start(0.0)
        .range(&limits::HEADING);
    /// Estimated position, world NED
    pub const POSITION: Var = real("position", "m")
        .input()
        .starts(START)
        .range(&limits::POSITION)
        .components(NED);
    /// Estimated velocity, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Wind estimate w (velocity of the air), world NED, from annular_wind_observer: the
    /// allocations take the air velocity v_ref - w; 0 is the paper's still-air assumption (sec.
    /// 3.3)
    pub const WIND_ESTIMATE: Var = real("wind_estimate", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);

    /// Every input: the outer loop is a function of all of them.
    const INPUTS: &[Span] = &[
        POSITION_REF.span(),
        VELOCITY_REF.span(),
        ACCELERATION_REF.span(),
        HEADING_REF.span(),
        POSITION.span(),
        VELOCITY.span(),
        WIND_ESTIMATE.span(),
    ];

    /// A discrete Real output of the outer loop.
    const fn output(name: &'static str, unit: &'static str) -> Var {
        real(name, unit).discrete_output().depends_on(INPUTS)
    }

    /// Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43)
    #[vr(20)]
    pub const ATTITUDE_CMD: Var = output("attitude_cmd", "1").vector(4).components(WXYZ);
    /// Commanded collective thrust T^cmd along k_B, eq. (41)-(42)
    pub const THRUST_CMD: Var = output("thrust_cmd", "N");
    /// Feed-forward body rate omega_Bref/I in the reference body frame B_ref (sec. 3.4, backward
    /// differencing on SO(3))
    pub const ANGULAR_VELOCITY_REF: Var = output("angular_velocity_ref", "rad/s")
        .vector(3)
        .components(XYZ);
    /// Feed-forward angular acceleration in the reference body frame B_ref (sec. 3.4)
    pub const ANGULAR_ACCELERATION_REF: Var = output("angular_acceleration_ref", "rad/s2")
        .vector(3)
        .components(XYZ);
    /// Commanded angle of attack alpha^cmd of the allocation (41)-(43)
    pub const ANGLE_OF_ATTACK_CMD: Var = output("angle_of_attack_cmd", "rad").display_unit("deg");
    /// Airspeed of the allocation, |v_ref - wind_estimate|
    pub const AIRSPEED: Var = output("airspeed", "m/s");
    /// Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z);
    /// for annular_attitude_control.attitude_ref
    pub const ATTITUDE_REF: Var = output("attitude_ref", "1").vector(4).components(WXYZ);
    /// Commanded acceleration a_cmd of the PID eq. (36), world NED
    pub const ACCELERATION_CMD: Var = output("acceleration_cmd", "m/s2").vector(3).components(NED);
    /// Newton/bisection steps of the command allocation at the last sample
    pub const ALLOCATION_ITERATIONS: Var = integer("allocation_iterations", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// 0 solved; 1 commanded force out of reach of (41) (command held, integrator frozen next
    /// sample); 2 reference force out of reach (reference attitude and rates held); 3 other failure
    /// (all held)
    pub const ALLOCATION_STATUS: Var = integer("allocation_status", 0)
        .discrete_output()
        .depends_on(INPUTS);
    /// Reference velocity relative to the air, v_ref - wind_estimate, world NED: the air velocity
    /// of every allocation; for annular_inner_allocation.velocity_ref and
    /// annular_motor_control.velocity
    pub const AIR_VELOCITY_REF: Var = output("air_velocity_ref", "m/s").vector(3).components(NED);
    /// Sample period (500 Hz, the paper's fast thread); must be > 0
    #[vr(50)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(super::DEFAULT_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    /// Square root of the proportional gain: k_pp = kp_frequency^2 (1/s^2), eq. (36) (default 48
    /// 1/s^2: triple pole at -4 rad/s)
    pub const KP_FREQUENCY: Var = real("kp_frequency", "1/s")
        .parameter()
        .range(&GAIN_FREQUENCY);
    /// Cube root of the integral gain: k_pi = ki_frequency^3 (1/s^3), eq. (36) (default 64 1/s^3)
    pub const KI_FREQUENCY: Var = real("ki_frequency", "1/s")
        .parameter()
        .range(&GAIN_FREQUENCY);
    /// Derivative (velocity) gain k_pd of eq. (36)
    pub const KD: Var = real("kd", "1/s").parameter().range(&PositionParams::KD);
    /// Bound on each component of the integral term k_pi * int(p_ref - p) dt (anti-windup; the
    /// library's integral_limit = this / k_pi)
    pub const MAX_INTEGRAL_ACCEL: Var = real("max_integral_accel", "m/s2")
        .parameter()
        .min(0.0)
        .max(*limits::ACCELERATION.end());
    /// Bound on the norm of the feedback part of (36) (conditional integration while active); must
    /// be > 0; set it to its maximum to disable
    pub const MAX_FEEDBACK_ACCEL: Var = real("max_feedback_accel", "m/s2")
        .parameter()
        .min(1e-3)
        .max(*limits::ACCELERATION.end());
    /// Wing fit of the allocation's wing force (19)-(20): 0 = white (flat plate), 1 = blue
    /// (E169-il), Table 2
    pub const VEHICLE: Var = integer("vehicle", 0).min(0.0).max(1.0);
    /// Vehicle mass m of (37) (white: 0.71 kg); must be > 0
    pub const MASS: Var = real("mass", "kg").parameter().range(&limits::MASS);
    /// Air density rho of (41); must be > 0
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Upper bound of the collective thrust (Fig. 12: 25 N); must be > 0
    pub const MAX_THRUST: Var = real("max_thrust", "N")
        .parameter()
        .range(&OuterAllocationParams::MAX_THRUST);
    /// Tolerance on the force residual of (42); must be > 0
    pub const ALLOCATION_TOLERANCE: Var = real("allocation_tolerance", "N")
        .parameter()
        .range(&OuterAllocationParams::TOLERANCE);
    /// Newton/bisection iterations per bracket of the allocation
    pub const ALLOCATION_MAX_ITERATIONS: Var = integer("allocation_max_iterations", 0)
        .min(1.0)
        .max(*OuterAllocationParams::MAX_ITERATIONS.end() as f64);
    /// Gravity g, world NED
    pub const GRAVITY: Var = real("gravity", "m/s2")
        .parameter()
        .vector(3)
        .range(&limits::GRAVITY)
        .components(NED);
    /// Time constant of the first-order low-pass on the feed-forward body rate (its difference is
    /// the feed-forward angular acceleration), against the kinks of the wing fit; 0 = plain
    /// backward differencing
    pub const FEEDFORWARD_FILTER: Var = real("feedforward_filter", "s")
        .parameter()
        .range(&FeedForwardShaping::FILTER_TIME_CONSTANT);
    /// Bound on the norm of the feed-forward angular acceleration (set it to its maximum, 1e6, to
    /// disable)
    pub const MAX_FEEDFORWARD_ANGULAR_ACCELERATION: Var =
        real("max_feedforward_angular_acceleration", "rad/s2")
            .parameter()
            .min(0.0)
            .max(*limits::ANGULAR_ACCELERATION.end());
    /// Half-width of the smoothing of each knot of the wing fits (19)-(20) in the allocation (sec.
    /// 3.3), capped at 0.45 x the distance to the next knot; 0 = the fits as printed
    pub const KNOT_SMOOTHING: Var = real("knot_smoothing", "rad")
        .parameter()
        .range(&OuterAllocationParams::KNOT_SMOOTHING);
}

/// The library's position gains from the FMU parameters (see the module notes).
pub fn position_params(v: &Values) -> Result<PositionParams, Error> {
    let (fp, fi, kd) = (v.real(KP_FREQUENCY), v.real(KI_FREQUENCY), v.real(KD));
    let max_int = v.real(MAX_INTEGRAL_ACCEL);
    for (name, x) in [
        ("kp_frequency", fp),
        ("ki_frequency", fi),
        ("kd", kd),
        ("max_integral_accel", max_int),
    ] {
        if !(x.is_finite() && x >= 0.0) {
            return Err(Error::new(format!(
                "parameter '{name}' = {x}: must be finite and >= 0"
            )));
        }
    }
    let ki = fi * fi * fi;
    let max_fb = v.real(MAX_FEEDBACK_ACCEL);
    if max_fb.is_nan() || max_fb <= 0.0 {
        return Err(Error::new(format!(
            "parameter 'max_feedback_accel' = {max_fb}: must be > 0 (may be infinite)"
        )));
    }
    let p = PositionParams {
        kp: fp * fp,
        ki,
        kd,
        integral_limit: if ki > 0.0 { max_int / ki } else { 0.0 },
        max_feedback_accel: max_fb,
    };
    p.validate().map_err(|e| lib_error(&e))?;
    Ok(p)
}

/// The library's outer-allocation parameters from the FMU parameters.
pub fn allocation_params(v: &Values) -> Result<OuterAllocationParams, Error> {
    let mut veh = unit_params::annular::vehicle(v.integer(VEHICLE))?;
    veh.mass = v.real(MASS);
    veh.air_density = v.real(AIR_DENSITY);
    veh.gravity = Vector3::from(v.array::<3>(GRAVITY));
    let iterations = v.integer(ALLOCATION_MAX_ITERATIONS);
    if iterations < 1 {
        return Err(Error::new(format!(
            "parameter 'allocation_max_iterations' = {iterations}: must be >= 1"
        )));
    }
    let p = OuterAllocationParams {
        max_thrust: v.real(MAX_THRUST),
        tolerance: v.real(ALLOCATION_TOLERANCE),
        max_iterations: iterations as usize,
        knot_smoothing: v.real(KNOT_SMOOTHING),
        ..OuterAllocationParams::from_vehicle(&veh)
    };
    p.validate().map_err(|e| lib_error(&e))?;
    Ok(p)
}

/// A library error as an FMU error, the parameter named as the FMU names it.
fn lib_error(e: &AnnularError) -> Error {
    unit_params::annular::controller_error(
        e,
        &[
            ("tolerance", "allocation_tolerance"),
            ("max_iterations", "allocation_max_iterations"),
            ("kp", "kp_frequency"),
            ("ki", "ki_frequency"),
            ("integral_limit", "max_integral_accel"),
            ("filter_time_constant", "feedforward_filter"),
            (
                "max_angular_acceleration",
                "max_feedforward_angular_acceleration",
            ),
        ],
    )
}

fn write_quat(v: &mut Values, output: Var, q: &UnitQuaternion<f64>) {
    let q = q.quaternion();
    v.set_array(output, &[q.w, q.i, q.j, q.k]);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PositionControl {
    outer: OuterLoop,
    period: f64,
    clock: SampleClock,
    warned_out_of_reach: bool,
    warned_reference: bool,
    warned_failed: bool,
}

impl Unit for PositionControl {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let gains = CascadeGains::for_vehicle(&p).expect("valid default design");
        let (pp, alloc, ff) = (gains.position, gains.outer, gains.feedforward);
        let hq = hover_attitude(0.0);
        let hq = hq.quaternion();
        let hover = [hq.w, hq.i, hq.j, hq.k];
        ModelInfo::new(
            "annular_position_control",
            "Annular-wing position control (Gill & D'Andrea 2020): PID eq. (36), outer allocation eq. (37)-(43) by Newton, feed-forward body rates sec. 3.4; sampled, NED world, body k_B = thrust axis",
        )
        .vars(VARIABLES)
        .set_starts(ATTITUDE_CMD, &hover)
        .set_start(THRUST_CMD, p.mass * p.gravity.z)
        .set_starts(ATTITUDE_REF, &hover)
        .set_start(KP_FREQUENCY, pp.kp.sqrt())
        .set_start(KI_FREQUENCY, pp.ki.cbrt())
        .set_start(KD, pp.kd)
        .set_start(MAX_INTEGRAL_ACCEL, pp.ki * pp.integral_limit)
        .set_start(MAX_FEEDBACK_ACCEL, pp.max_feedback_accel)
        .set_start(MASS, p.mass)
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(MAX_THRUST, alloc.max_thrust)
        .set_start(ALLOCATION_TOLERANCE, alloc.tolerance)
        .set_start(ALLOCATION_MAX_ITERATIONS, alloc.max_iterations as f64)
        .set_starts(GRAVITY, p.gravity.as_slice())
        .set_start(FEEDFORWARD_FILTER, ff.filter_time_constant)
        .set_start(KNOT_SMOOTHING, alloc.knot_smoothing)
        .set_start(MAX_FEEDFORWARD_ANGULAR_ACCELERATION, ff.max_angular_acceleration)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let period = unit_params::sample_period(v, SAMPLE_PERIOD)?;
        let shaping = FeedForwardShaping {
            filter_time_constant: v.real(FEEDFORWARD_FILTER),
            max_angular_acceleration: v.real(MAX_FEEDFORWARD_ANGULAR_ACCELERATION),
        };
        let outer = OuterLoop::new(position_params(v)?, allocation_params(v)?, shaping)
            .map_err(|e| lib_error(&e))?;
        Ok(PositionControl {
            outer,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_out_of_reach: false,
            warned_reference: false,
            warned_failed: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl PositionControl {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let inputs = OuterLoopInputs {
            set_point: SetPoint {
                acceleration: Vector3::from(v.array::<3>(ACCELERATION_REF)),
                velocity: Vector3::from(v.array::<3>(VELOCITY_REF)),
                ..SetPoint::rest(Vector3::from(v.array::<3>(POSITION_REF)))
            },
            heading: v.real(HEADING_REF),
            position: Vector3::from(v.array::<3>(POSITION)),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            wind: Vector3::from(v.array::<3>(WIND_ESTIMATE)),
        };
        let o = match self.outer.step(self.period, &inputs) {
            Ok(o) => o,
            Err(e) => {
                let message =
                    format!("position control at t = {t} s: {e}; holding the last command");
                unit_params::warn_once(&mut self.warned_failed, log, &message);
                v.set_integer(ALLOCATION_STATUS, OuterLoopStatus::Failed as i32);
                return;
            }
        };
        match o.status {
            // `Failed` is never a step's output: the error above.
            OuterLoopStatus::Solved | OuterLoopStatus::Failed => {}
            OuterLoopStatus::OutOfReach => unit_params::warn_once(
                &mut self.warned_out_of_reach,
                log,
                &format!(
                    "outer allocation at t = {t} s: the commanded force is out of reach of eq. (41); holding the last command and freezing the integrator"
                ),
            ),
            OuterLoopStatus::ReferenceOutOfReach => unit_params::warn_once(
                &mut self.warned_reference,
                log,
                &format!(
                    "reference allocation (on acceleration_ref) at t = {t} s: the reference force is out of reach of eq. (41); holding the reference attitude and rates"
                ),
            ),
        }
        v.set_array(ACCELERATION_CMD, o.acceleration_cmd.as_slice());
        write_quat(v, ATTITUDE_CMD, &o.attitude_cmd);
        v.set_real(THRUST_CMD, o.thrust_cmd);
        v.set_real(ANGLE_OF_ATTACK_CMD, o.angle_of_attack_cmd);
        v.set_real(AIRSPEED, o.airspeed);
        v.set_array(AIR_VELOCITY_REF, o.air_velocity_ref.as_slice());
        v.set_integer(ALLOCATION_ITERATIONS, o.iterations as i32);
        write_quat(v, ATTITUDE_REF, &o.attitude_ref);
        v.set_array(ANGULAR_VELOCITY_REF, o.angular_velocity_ref.as_slice());
        v.set_array(
            ANGULAR_ACCELERATION_REF,
            o.angular_acceleration_ref.as_slice(),
        );
        v.set_integer(ALLOCATION_STATUS, o.status as i32);
    }
}

export_fmi2!(PositionControl);
