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
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–2 | `position_ref[3]` m, NED | input |
//! | 3–5 | `velocity_ref[3]` m/s, NED | input |
//! | 6–8 | `acceleration_ref[3]` m/s², NED | input |
//! | 9 | `heading_ref` rad (twist ψ_ref) | input |
//! | 10–12 | `position[3]` m, NED | input |
//! | 13–15 | `velocity[3]` m/s, NED | input |
//! | 16–18 | `wind_estimate[3]` m/s, NED | input |
//! | 20–23 | `attitude_cmd[4]` (w, x, y, z), body → NED | discrete output |
//! | 24 | `thrust_cmd` N | discrete output |
//! | 25–27 | `angular_velocity_ref[3]` rad/s, body of B_ref | discrete output |
//! | 28–30 | `angular_acceleration_ref[3]` rad/s², body of B_ref | discrete output |
//! | 31 | `angle_of_attack_cmd` rad | discrete output |
//! | 32 | `airspeed` m/s (‖v_ref − ŵ‖) | discrete output |
//! | 33–36 | `attitude_ref[4]` (w, x, y, z), reference attitude B_ref | discrete output |
//! | 37–39 | `acceleration_cmd[3]` m/s², NED, eq. (36) | discrete output |
//! | 40 | `allocation_iterations` (Integer) | discrete output |
//! | 41 | `allocation_status` (Integer, see [`STATUS_OK`] …) | discrete output |
//! | 42–44 | `air_velocity_ref[3]` m/s, NED (`v_ref − ŵ`) | discrete output |
//! | 50 | `sample_period` s | parameter |
//! | 51 | `kp_frequency` 1/s (`k_pp = kp_frequency²`) | parameter |
//! | 52 | `ki_frequency` 1/s (`k_pi = ki_frequency³`) | parameter |
//! | 53 | `kd` 1/s | parameter |
//! | 54 | `max_integral_accel` m/s² | parameter |
//! | 55 | `max_feedback_accel` m/s² | parameter |
//! | 56 | `vehicle` (Integer: 0 white, 1 blue wing fit) | parameter |
//! | 57 | `mass` kg | parameter |
//! | 58 | `air_density` kg/m³ | parameter |
//! | 59 | `max_thrust` N | parameter |
//! | 60 | `allocation_tolerance` N | parameter |
//! | 61 | `allocation_max_iterations` (Integer) | parameter |
//! | 62–64 | `gravity[3]` m/s², NED | parameter |
//! | 65 | `feedforward_filter` s | parameter |
//! | 66 | `max_feedforward_angular_acceleration` rad/s² | parameter |
//! | 67 | `knot_smoothing` rad | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, integer, real,
};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::cascade::CascadeGains;
use vtol_controllers::annular::feedforward::FeedForwardShaping;
use vtol_controllers::annular::outer_allocation::OuterAllocationParams;
use vtol_controllers::annular::outer_loop::{OuterLoop, OuterLoopInputs, OuterLoopStatus};
use vtol_controllers::annular::position::PositionParams;
use vtol_controllers::annular::trajectory::SetPoint;
use vtol_controllers::annular::{AnnularError, hover_attitude};
use vtol_models::annular::AnnularParams;
use vtol_models::limits;

pub const POSITION_REF: Vr = 0;
pub const VELOCITY_REF: Vr = 3;
pub const ACCELERATION_REF: Vr = 6;
pub const HEADING_REF: Vr = 9;
pub const POSITION: Vr = 10;
pub const VELOCITY: Vr = 13;
pub const WIND_ESTIMATE: Vr = 16;
pub const ATTITUDE_CMD: Vr = 20;
pub const THRUST_CMD: Vr = 24;
pub const ANGULAR_VELOCITY_REF: Vr = 25;
pub const ANGULAR_ACCELERATION_REF: Vr = 28;
pub const ANGLE_OF_ATTACK_CMD: Vr = 31;
pub const AIRSPEED: Vr = 32;
pub const ATTITUDE_REF: Vr = 33;
pub const ACCELERATION_CMD: Vr = 37;
/// Integer.
pub const ALLOCATION_ITERATIONS: Vr = 40;
/// Integer.
pub const ALLOCATION_STATUS: Vr = 41;
pub const AIR_VELOCITY_REF: Vr = 42;
pub const SAMPLE_PERIOD: Vr = 50;
pub const KP_FREQUENCY: Vr = 51;
pub const KI_FREQUENCY: Vr = 52;
pub const KD: Vr = 53;
pub const MAX_INTEGRAL_ACCEL: Vr = 54;
pub const MAX_FEEDBACK_ACCEL: Vr = 55;
/// Integer.
pub const VEHICLE: Vr = 56;
pub const MASS: Vr = 57;
pub const AIR_DENSITY: Vr = 58;
pub const MAX_THRUST: Vr = 59;
pub const ALLOCATION_TOLERANCE: Vr = 60;
/// Integer.
pub const ALLOCATION_MAX_ITERATIONS: Vr = 61;
pub const GRAVITY: Vr = 62;
pub const FEEDFORWARD_FILTER: Vr = 65;
pub const MAX_FEEDFORWARD_ANGULAR_ACCELERATION: Vr = 66;
pub const KNOT_SMOOTHING: Vr = 67;

/// `allocation_status`: both allocations solved.
pub const STATUS_OK: i32 = OuterLoopStatus::Solved as i32;
/// The commanded force is out of reach of (41): command held, integrator frozen next sample.
pub const STATUS_OUT_OF_REACH: i32 = OuterLoopStatus::OutOfReach as i32;
/// The reference force (on `a_ref`) is out of reach: reference attitude and rates held.
pub const STATUS_REFERENCE_OUT_OF_REACH: i32 = OuterLoopStatus::ReferenceOutOfReach as i32;
/// Any other failure (an input so large that (36) overflows): everything held.
pub const STATUS_FAILED: i32 = 3;

/// Range of `kp_frequency` and `ki_frequency`, 1/s: their square and cube are the library's
/// `PositionParams::KP` and `PositionParams::KI` ranges.
const GAIN_FREQUENCY: limits::Range = 0.0..=1e3;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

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

fn write_quat(v: &mut Values, vr: Vr, q: &UnitQuaternion<f64>) {
    let q = q.quaternion();
    v.set_array(vr, &[q.w, q.i, q.j, q.k]);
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
        let hover = hover_attitude(0.0);
        let hq = hover.quaternion();
        let inputs: Vec<Vr> = (POSITION_REF..WIND_ESTIMATE + 3).collect();
        let out = |name: &str, vr: Vr, unit: &'static str| {
            real(name, vr, unit)
                .discrete_output()
                .depends_on(inputs.clone())
        };
        ModelInfo::new(
            "annular_position_control",
            "Annular-wing position control (Gill & D'Andrea 2020): PID eq. (36), outer allocation eq. (37)-(43) by Newton, feed-forward body rates sec. 3.4; sampled, NED world, body k_B = thrust axis",
        )
        .var(real("position_ref", POSITION_REF, "m").input().starts(&[0.0, 0.0, -10.0]).range(&limits::POSITION).components(NED).describe("Reference position p_ref, world NED"))
        .var(real("velocity_ref", VELOCITY_REF, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Reference velocity v_ref, world NED; with wind_estimate also sets the air frame (38) and the wing force"))
        .var(real("acceleration_ref", ACCELERATION_REF, "m/s2").input().vector(3).range(&limits::ACCELERATION).components(NED).describe("Reference acceleration a_ref, world NED (feed-forward of (36) and the reference attitude of sec. 3.4)"))
        .var(real("heading_ref", HEADING_REF, "rad").input().start(0.0).range(&limits::HEADING).describe("Desired twist psi_ref: heading of i_B once untilted, from north toward east"))
        .var(real("position", POSITION, "m").input().starts(&[0.0, 0.0, -10.0]).range(&limits::POSITION).components(NED).describe("Estimated position, world NED"))
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Estimated velocity, world NED"))
        .var(real("wind_estimate", WIND_ESTIMATE, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Wind estimate w (velocity of the air), world NED, from annular_wind_observer: the allocations take the air velocity v_ref - w; 0 is the paper's still-air assumption (sec. 3.3)"))
        .var(out("attitude_cmd", ATTITUDE_CMD, "1").starts(&[hq.w, hq.i, hq.j, hq.k]).components(WXYZ).describe("Commanded attitude R_B^cmd as a quaternion (w, x, y, z), body to world NED, eq. (43)"))
        .var(out("thrust_cmd", THRUST_CMD, "N").start(p.mass * p.gravity.z).describe("Commanded collective thrust T^cmd along k_B, eq. (41)-(42)"))
        .var(out("angular_velocity_ref", ANGULAR_VELOCITY_REF, "rad/s").vector(3).components(XYZ).describe("Feed-forward body rate omega_Bref/I in the reference body frame B_ref (sec. 3.4, backward differencing on SO(3))"))
        .var(out("angular_acceleration_ref", ANGULAR_ACCELERATION_REF, "rad/s2").vector(3).components(XYZ).describe("Feed-forward angular acceleration in the reference body frame B_ref (sec. 3.4)"))
        .var(out("angle_of_attack_cmd", ANGLE_OF_ATTACK_CMD, "rad").display_unit("deg").describe("Commanded angle of attack alpha^cmd of the allocation (41)-(43)"))
        .var(out("airspeed", AIRSPEED, "m/s").describe("Airspeed of the allocation, |v_ref - wind_estimate|"))
        .var(out("attitude_ref", ATTITUDE_REF, "1").starts(&[hq.w, hq.i, hq.j, hq.k]).components(WXYZ).describe("Reference attitude R_B^ref (the allocation run on a_ref, sec. 3.4), quaternion (w, x, y, z); for annular_attitude_control.attitude_ref"))
        .var(out("acceleration_cmd", ACCELERATION_CMD, "m/s2").vector(3).components(NED).describe("Commanded acceleration a_cmd of the PID eq. (36), world NED"))
        .var(out("air_velocity_ref", AIR_VELOCITY_REF, "m/s").vector(3).components(NED).describe("Reference velocity relative to the air, v_ref - wind_estimate, world NED: the air velocity of every allocation; for annular_inner_allocation.velocity_ref and annular_motor_control.velocity"))
        .var(integer("allocation_iterations", ALLOCATION_ITERATIONS, 0).discrete_output().depends_on(inputs.clone()).describe("Newton/bisection steps of the command allocation at the last sample"))
        .var(integer("allocation_status", ALLOCATION_STATUS, 0).discrete_output().depends_on(inputs.clone()).describe("0 solved; 1 commanded force out of reach of (41) (command held, integrator frozen next sample); 2 reference force out of reach (reference attitude and rates held); 3 other failure (all held)"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(DEFAULT_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("Sample period (500 Hz, the paper's fast thread); must be > 0"))
        .var(real("kp_frequency", KP_FREQUENCY, "1/s").parameter().start(pp.kp.sqrt()).range(&GAIN_FREQUENCY).describe("Square root of the proportional gain: k_pp = kp_frequency^2 (1/s^2), eq. (36) (default 48 1/s^2: triple pole at -4 rad/s)"))
        .var(real("ki_frequency", KI_FREQUENCY, "1/s").parameter().start(pp.ki.cbrt()).range(&GAIN_FREQUENCY).describe("Cube root of the integral gain: k_pi = ki_frequency^3 (1/s^3), eq. (36) (default 64 1/s^3)"))
        .var(real("kd", KD, "1/s").parameter().start(pp.kd).range(&PositionParams::KD).describe("Derivative (velocity) gain k_pd of eq. (36)"))
        .var(real("max_integral_accel", MAX_INTEGRAL_ACCEL, "m/s2").parameter().start(pp.ki * pp.integral_limit).min(0.0).max(*limits::ACCELERATION.end()).describe("Bound on each component of the integral term k_pi * int(p_ref - p) dt (anti-windup; the library's integral_limit = this / k_pi)"))
        .var(real("max_feedback_accel", MAX_FEEDBACK_ACCEL, "m/s2").parameter().start(pp.max_feedback_accel).min(1e-3).max(*limits::ACCELERATION.end()).describe("Bound on the norm of the feedback part of (36) (conditional integration while active); must be > 0; set it to its maximum to disable"))
        .var(integer("vehicle", VEHICLE, 0).min(0.0).max(1.0).describe("Wing fit of the allocation's wing force (19)-(20): 0 = white (flat plate), 1 = blue (E169-il), Table 2"))
        .var(real("mass", MASS, "kg").parameter().start(p.mass).range(&limits::MASS).describe("Vehicle mass m of (37) (white: 0.71 kg); must be > 0"))
        .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho of (41); must be > 0"))
        .var(real("max_thrust", MAX_THRUST, "N").parameter().start(alloc.max_thrust).range(&OuterAllocationParams::MAX_THRUST).describe("Upper bound of the collective thrust (Fig. 12: 25 N); must be > 0"))
        .var(real("allocation_tolerance", ALLOCATION_TOLERANCE, "N").parameter().start(alloc.tolerance).range(&OuterAllocationParams::TOLERANCE).describe("Tolerance on the force residual of (42); must be > 0"))
        .var(integer("allocation_max_iterations", ALLOCATION_MAX_ITERATIONS, alloc.max_iterations as i32).min(1.0).max(*OuterAllocationParams::MAX_ITERATIONS.end() as f64).describe("Newton/bisection iterations per bracket of the allocation"))
        .var(real("gravity", GRAVITY, "m/s2").parameter().starts(p.gravity.as_slice()).range(&limits::GRAVITY).components(NED).describe("Gravity g, world NED"))
        .var(real("feedforward_filter", FEEDFORWARD_FILTER, "s").parameter().start(ff.filter_time_constant).range(&FeedForwardShaping::FILTER_TIME_CONSTANT).describe("Time constant of the first-order low-pass on the feed-forward body rate (its difference is the feed-forward angular acceleration), against the kinks of the wing fit; 0 = plain backward differencing"))
        .var(real("knot_smoothing", KNOT_SMOOTHING, "rad").parameter().start(alloc.knot_smoothing).range(&OuterAllocationParams::KNOT_SMOOTHING).describe("Half-width of the smoothing of each knot of the wing fits (19)-(20) in the allocation (sec. 3.3), capped at 0.45 x the distance to the next knot; 0 = the fits as printed"))
        .var(real("max_feedforward_angular_acceleration", MAX_FEEDFORWARD_ANGULAR_ACCELERATION, "rad/s2").parameter().start(ff.max_angular_acceleration).min(0.0).max(*limits::ANGULAR_ACCELERATION.end()).describe("Bound on the norm of the feed-forward angular acceleration (set it to its maximum, 1e6, to disable)"))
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
                v.set_integer(ALLOCATION_STATUS, STATUS_FAILED);
                return;
            }
        };
        match o.status {
            OuterLoopStatus::Solved => {}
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
