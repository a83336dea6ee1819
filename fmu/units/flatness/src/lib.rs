//! `flatness`: stage one of Lu et al. (§4.4, Algorithm 1). Plays a flat-output trajectory and
//! maps it, with the surrogate wind w̄, to the full reference state and input: position,
//! velocity, attitude, thrust acceleration, body rates and torque now, and the MPC's horizon
//! preview at `t + k·preview_step`, k = 0..N.
//!
//! Algorithm 1 carries memory (y_b^prev, z_b^fix, α_prev), so the unit is sampled: it
//! transforms at `t0 + n·sample_period` and holds its outputs in between (time events in
//! Model Exchange). The preview is recomputed at the multiples of `preview_step`, where the
//! 100 Hz MPC samples it.

use fmu_export::{
    DefaultExperiment, Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2,
    integer, real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::flatness::{Branch, Flatness, FlatnessParams, Memory, Reference};
use vtol_controllers::trajectory::Trajectory;
use vtol_models::limits;

const WIND_ESTIMATE: Vr = 0;
const POSITION_REF: Vr = 10;
const VELOCITY_REF: Vr = 13;
const ATTITUDE_REF: Vr = 16;
const THRUST_ACCEL_REF: Vr = 20;
const THRUST_REF: Vr = 21;
const ANGULAR_VELOCITY_REF: Vr = 22;
const ANGULAR_ACCELERATION_REF: Vr = 25;
const TORQUE_REF: Vr = 28;
const ANGLE_OF_ATTACK_REF: Vr = 31;
const AIRSPEED_REF: Vr = 32;
const BRANCH: Vr = 33;
/// Preview rows j = 1..=ROWS hold the reference at t + (j−1)·preview_step.
const ROWS: usize = 13;
const PREVIEW_POSITION: Vr = 100;
const PREVIEW_VELOCITY: Vr = 140;
const PREVIEW_ATTITUDE: Vr = 180;
const PREVIEW_THRUST_ACCEL: Vr = 240;
const PREVIEW_ANGULAR_VELOCITY: Vr = 260;
const TRAJECTORY_FILE: Vr = 400;
const HORIZON: Vr = 401;
const PREVIEW_STEP: Vr = 402;
const SAMPLE_PERIOD: Vr = 403;
const V_MIN: Vr = 404;
const GAMMA_MIN: Vr = 405;
const V_BLEND: Vr = 406;
const GAMMA_BLEND: Vr = 407;
const RIGID_BODY: Vr = 410;
const AERO: Vr = 430;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

#[derive(Clone, Serialize, Deserialize)]
pub struct FlatnessUnit {
    flatness: Flatness,
    params: FlatnessParams,
    trajectory: Trajectory,
    memory: Memory,
    clock: SampleClock,
    preview_step: f64,
    /// Samples between previews (preview_step / sample_period).
    preview_every: u64,
    horizon: usize,
}

impl Unit for FlatnessUnit {
    fn model_info() -> ModelInfo {
        let p = FlatnessParams::honghu();
        let w = [WIND_ESTIMATE, WIND_ESTIMATE + 1, WIND_ESTIMATE + 2];
        let info = ModelInfo::new(
            "flatness",
            "Differential-flatness transform of the tail-sitter (Lu et al. 2023, Algorithm 1): reference state, input and MPC preview from a flat-output trajectory",
        )
        .var(real("wind_estimate", WIND_ESTIMATE, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Surrogate wind w_bar compensated in the transform (sec. 4.4; 0 = no compensation)"))
        .var(real("position_ref", POSITION_REF, "m").discrete_output().vector(3).components(NED).depends_on(w).describe("Reference position p_d, world NED"))
        .var(real("velocity_ref", VELOCITY_REF, "m/s").discrete_output().vector(3).components(NED).depends_on(w).describe("Reference velocity v_d, world NED"))
        .var(real("attitude_ref", ATTITUDE_REF, "1").discrete_output().vector(4).components(WXYZ).depends_on(w).describe("Reference attitude R_d as a quaternion (w, x, y, z), eq. (24)"))
        .var(real("thrust_accel_ref", THRUST_ACCEL_REF, "m/s2").discrete_output().depends_on(w).describe("Reference thrust acceleration a_T, eq. (20a)/(35)"))
        .var(real("thrust_ref", THRUST_REF, "N").discrete_output().depends_on(w).describe("Reference thrust m a_T (drives tailsitter_dynamics.thrust open loop)"))
        .var(real("angular_velocity_ref", ANGULAR_VELOCITY_REF, "rad/s").discrete_output().vector(3).components(XYZ).depends_on(w).describe("Reference body rates omega_d, eq. (29)"))
        .var(real("angular_acceleration_ref", ANGULAR_ACCELERATION_REF, "rad/s2").discrete_output().vector(3).components(XYZ).depends_on(w).describe("Reference body angular acceleration, eq. (31)"))
        .var(real("torque_ref", TORQUE_REF, "N.m").discrete_output().vector(3).components(XYZ).depends_on(w).describe("Reference control torque tau_d, eq. (32)"))
        .var(real("angle_of_attack_ref", ANGLE_OF_ATTACK_REF, "rad").discrete_output().display_unit("deg").depends_on(w).describe("Reference angle of attack, root of F(alpha) = 0, eq. (22)"))
        .var(real("airspeed_ref", AIRSPEED_REF, "m/s").discrete_output().depends_on(w).describe("Reference airspeed |v_d - w_bar|"))
        .var(integer("branch", BRANCH, 0).discrete_output().depends_on(w).describe("Branch of Algorithm 1: 0 regular, 1 low airspeed (|v_a| < v_min), 2 gamma singular, 3 the blend band between them"))
        .var(real("preview_position", PREVIEW_POSITION, "m").discrete_output().matrix(ROWS, 3).components(NED).depends_on(w).describe("Preview: row j is p_d at t + (j-1) preview_step"))
        .var(real("preview_velocity", PREVIEW_VELOCITY, "m/s").discrete_output().matrix(ROWS, 3).components(NED).depends_on(w).describe("Preview: row j is v_d at t + (j-1) preview_step"))
        .var(real("preview_attitude", PREVIEW_ATTITUDE, "1").discrete_output().matrix(ROWS, 4).components(WXYZ).depends_on(w).describe("Preview: row j is the attitude quaternion at t + (j-1) preview_step"))
        .var(real("preview_thrust_accel", PREVIEW_THRUST_ACCEL, "m/s2").discrete_output().vector(ROWS).depends_on(w).describe("Preview: entry j is a_T at t + (j-1) preview_step"))
        .var(real("preview_angular_velocity", PREVIEW_ANGULAR_VELOCITY, "rad/s").discrete_output().matrix(ROWS, 3).components(XYZ).depends_on(w).describe("Preview: row j is omega_d at t + (j-1) preview_step"))
        .var(integer("horizon", HORIZON, (ROWS - 1) as i32).min(1.0).max((ROWS - 1) as f64).describe("MPC horizon N: preview rows beyond N + 1 repeat row N + 1"))
        .var(real("preview_step", PREVIEW_STEP, "s").parameter().start(0.01).range(&limits::SAMPLE_PERIOD).describe("Time between preview rows (the MPC sample period, 100 Hz)"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(0.001).range(&limits::SAMPLE_PERIOD).describe("Sample period of the reference now; preview_step must be a whole multiple"))
        .var(real("v_min", V_MIN, "m/s").parameter().start(p.v_min).range(&FlatnessParams::V_MIN).describe("Airspeed threshold of the low-airspeed branch (sec. 4.3.2)"))
        .var(real("gamma_min", GAMMA_MIN, "rad").parameter().start(p.gamma_min).range(&FlatnessParams::GAMMA_MIN).display_unit("deg").describe("Angle threshold of the set Gamma (sec. 4.3.3), strictly inside (0, pi/2)"))
        .var(real("v_blend", V_BLEND, "m/s").parameter().start(p.v_blend).range(&FlatnessParams::V_BLEND).describe("Airspeed band above v_min over which y_b moves smoothly from the held rule (36) to (17) (0 = the paper's switch)"))
        .var(real("gamma_blend", GAMMA_BLEND, "rad").parameter().start(p.gamma_blend).range(&FlatnessParams::GAMMA_BLEND).display_unit("deg").describe("Band of gamma above gamma_min over which y_b moves smoothly from (36) to (17) (0 = the paper's switch; gamma_min + gamma_blend < pi/2)"))
        .experiment(DefaultExperiment { stop_time: 12.0, ..Default::default() });
        let info = unit_params::trajectory::declare(info, TRAJECTORY_FILE);
        let info = unit_params::rigid_body::declare(info, RIGID_BODY);
        unit_params::aero::declare(info, AERO)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let body = unit_params::rigid_body::read(v, RIGID_BODY)?;
        let params = FlatnessParams {
            mass: body.mass,
            inertia: body.inertia,
            gravity: body.gravity,
            v_min: v.real(V_MIN),
            gamma_min: v.real(GAMMA_MIN),
            v_blend: v.real(V_BLEND),
            gamma_blend: v.real(GAMMA_BLEND),
            ..FlatnessParams::honghu()
        };
        let aero = unit_params::aero::load(setup, AERO)?;
        let flatness = Flatness::new(params, aero).map_err(|e| Error::new(e.to_string()))?;
        let trajectory = unit_params::trajectory::load(setup, TRAJECTORY_FILE)?;
        let (period, preview_step) = (v.real(SAMPLE_PERIOD), v.real(PREVIEW_STEP));
        let ratio = preview_step / period;
        if (ratio - ratio.round()).abs() > 1e-9 * ratio.max(1.0) {
            return Err(Error::new(format!(
                "preview_step = {preview_step} s must be a whole multiple of sample_period = {period} s"
            )));
        }
        let z_b_fix = trajectory
            .initial_body_z
            .map(Vector3::from)
            .unwrap_or_else(Vector3::x);
        Ok(FlatnessUnit {
            flatness,
            params,
            trajectory,
            memory: Memory::hover(z_b_fix.normalize()),
            clock: SampleClock::new(setup.start_time, period),
            preview_step,
            preview_every: ratio.round() as u64,
            horizon: v.integer(HORIZON) as usize,
        })
    }

    fn evaluate(&mut self, time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        // The first sample is taken when the outputs are first needed, at the start time,
        // from the hover memory whose z_b^fix is the direction the trajectory leaves in
        // (with the wind estimate then), so that the held yaw is the yaw of (17) at v_min.
        if self.clock.take_start_sample() {
            let wind = Vector3::from(v.array::<3>(WIND_ESTIMATE));
            self.memory = Memory::hover(self.flatness.departure_body_z(
                &self.trajectory,
                &wind,
                &self.memory.z_b_fix,
            ));
            self.sample(time, v)?;
        }
        Ok(())
    }

    fn next_event_time(&self) -> Option<f64> {
        Some(self.clock.next_event_time())
    }

    // Not memoryless (Unit::sample_is_memoryless stays false): each sample starts the root of
    // (22) from α_prev and keeps y_b^prev and z_b^fix (Memory), so the outputs depend on the
    // samples before; a step is bounded by MAX_STEPS_PER_CALL samples instead.
    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        Some(&mut self.clock)
    }

    fn event_update(&mut self, _time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        // Sample at the exact grid time start + n·T.
        let t = self.clock.advance();
        self.sample(t, v)
    }
}

impl FlatnessUnit {
    fn transform(
        &self,
        t: f64,
        wind: &Vector3<f64>,
        memory: &mut Memory,
    ) -> Result<Reference, Error> {
        let flat = self.trajectory.evaluate(t);
        self.flatness
            .transform(&flat, wind, memory)
            .map_err(|e| Error::new(format!("flatness transform at t = {t} s: {e}")))
    }

    fn sample(&mut self, t: f64, v: &mut Values) -> Result<(), Error> {
        let wind = Vector3::from(v.array::<3>(WIND_ESTIMATE));
        let mut memory = self.memory;
        let r = self.transform(t, &wind, &mut memory)?;
        if self.clock.samples().is_multiple_of(self.preview_every) {
            let mut m = memory;
            let mut row = r;
            for j in 0..ROWS {
                if j > 0 && j <= self.horizon {
                    row = self.transform(t + j as f64 * self.preview_step, &wind, &mut m)?;
                }
                write_preview(v, j, &row);
            }
        }
        self.memory = memory;
        let q = r.attitude.quaternion();
        v.set_array(POSITION_REF, r.position.as_slice());
        v.set_array(VELOCITY_REF, r.velocity.as_slice());
        v.set_array(ATTITUDE_REF, &[q.w, q.i, q.j, q.k]);
        v.set_real(THRUST_ACCEL_REF, r.thrust_accel);
        v.set_real(THRUST_REF, self.params.mass * r.thrust_accel);
        v.set_array(ANGULAR_VELOCITY_REF, r.angular_velocity.as_slice());
        v.set_array(ANGULAR_ACCELERATION_REF, r.angular_acceleration.as_slice());
        v.set_array(TORQUE_REF, r.torque.as_slice());
        v.set_real(ANGLE_OF_ATTACK_REF, r.angle_of_attack);
        v.set_real(AIRSPEED_REF, r.airspeed);
        v.set_integer(
            BRANCH,
            match r.branch {
                Branch::Regular => 0,
                Branch::LowAirspeed => 1,
                Branch::GammaSingular => 2,
                Branch::Blend => 3,
            },
        );
        Ok(())
    }
}

fn write_preview(v: &mut Values, j: usize, r: &Reference) {
    let q = r.attitude.quaternion();
    let j = j as Vr;
    v.set_array(PREVIEW_POSITION + 3 * j, r.position.as_slice());
    v.set_array(PREVIEW_VELOCITY + 3 * j, r.velocity.as_slice());
    v.set_array(PREVIEW_ATTITUDE + 4 * j, &[q.w, q.i, q.j, q.k]);
    v.set_real(PREVIEW_THRUST_ACCEL + j, r.thrust_accel);
    v.set_array(
        PREVIEW_ANGULAR_VELOCITY + 3 * j,
        r.angular_velocity.as_slice(),
    );
}

export_fmi2!(FlatnessUnit);
