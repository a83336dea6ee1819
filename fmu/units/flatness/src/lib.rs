//! `flatness`: stage one of Lu et al. (§4.4, Algorithm 1). Plays a flat-output trajectory and
//! maps it, with the surrogate wind w̄, to the full reference state and input: position,
//! velocity, attitude, thrust acceleration, body rates and torque now, and the MPC's horizon
//! preview at `t + k·preview_step`, k = 0..N (its layout, shared with `mpc`: [`preview`]).
//!
//! Algorithm 1 carries memory (y_b^prev, z_b^fix, α_prev), so the unit is sampled: it
//! transforms at `t0 + n·sample_period` and holds its outputs in between (time events in
//! Model Exchange). The preview is recomputed at the multiples of `preview_step`, where the
//! 100 Hz MPC samples it.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vtol_controllers::flatness::{Flatness, FlatnessParams, Memory, Reference};
use vtol_controllers::trajectory::Trajectory;

mod declaration;
pub mod preview;
pub use declaration::vars;
pub use vars::*;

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
        declaration::model_info()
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
        let trajectory = unit_params::trajectory::load(setup, TRAJECTORY)?;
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
            for j in 0..preview::ROWS {
                if j > 0 && j as usize <= self.horizon {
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
        v.set_integer(BRANCH, r.branch as i32);
        Ok(())
    }
}

/// Row `j` (0-based) of the preview.
fn write_preview(v: &mut Values, j: u32, r: &Reference) {
    let q = r.attitude.quaternion();
    v.set_array(PREVIEW_POSITION.row(j), r.position.as_slice());
    v.set_array(PREVIEW_VELOCITY.row(j), r.velocity.as_slice());
    v.set_array(PREVIEW_ATTITUDE.row(j), &[q.w, q.i, q.j, q.k]);
    v.set_real(PREVIEW_THRUST_ACCEL.at_index(j), r.thrust_accel);
    v.set_array(
        PREVIEW_ANGULAR_VELOCITY.row(j),
        r.angular_velocity.as_slice(),
    );
}

export_fmi2!(FlatnessUnit);
