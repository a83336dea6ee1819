//! The outer loop of the annular-wing cascade (Gill & D'Andrea §3.2–3.4, Fig. 10) as one
//! block: position PID (36) → outer allocation (37)–(43) on `a_cmd` → the same allocation on
//! `a_ref` → feed-forward rates (§3.4). The library's [`super::cascade::Cascade`] and the
//! `annular_position_control` unit both run this block, so their sequencing and their rules
//! on failure are one.
//!
//! # Air velocity
//! The allocations read the wing force for the reference velocity relative to the air,
//! `v_ref − ŵ` (38): `ŵ` is the wind estimate of [`super::wind_observer`], or zero for the
//! paper's `v_{A/I} ≈ 0` (§3.3). [`OuterLoopOutput::air_velocity_ref`] hands the same vector
//! to the inner allocation and the motor loop.
//!
//! # When an allocation fails
//! - Commanded force out of reach of (41) (Fig. 12): the last command is held, the PID
//!   integrator is frozen on the next sample, [`OuterLoopStatus::OutOfReach`].
//! - Reference force out of reach: the reference attitude and rates are held (that sample is
//!   then missing from the backward differences), [`OuterLoopStatus::ReferenceOutOfReach`].
//! - Before any command was solved the held command is hover at the vehicle's weight.
//! - Any other failure (a non-finite input, an input so large that (36) overflows) is an
//!   error; the caller holds its outputs.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::feedforward::{FeedForwardRates, FeedForwardShaping};
use super::outer_allocation::{OuterAllocation, OuterAllocationParams, OuterInputs};
use super::position::{PositionController, PositionInputs, PositionParams};
use super::trajectory::SetPoint;
use super::{AnnularError, check_scalar, check_vec3, hover_attitude};

/// What the outer loop reports about its allocations (the `allocation_status` output of the
/// `annular_position_control` unit).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum OuterLoopStatus {
    /// Both allocations solved.
    #[default]
    Solved = 0,
    /// The commanded force is out of reach: command held, integrator frozen next sample.
    OutOfReach = 1,
    /// The reference force is out of reach: reference attitude and rates held.
    ReferenceOutOfReach = 2,
    /// Any other failure (an input so large that (36) overflows): [`OuterLoop::step`] returns
    /// an error, so this is never in an [`OuterLoopOutput`]; the `annular_position_control` unit
    /// reports it for a failed sample, everything held.
    Failed = 3,
}

/// Inputs of one sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterLoopInputs {
    /// `p_ref`, `v_ref`, `a_ref` (higher derivatives unused), world NED.
    pub set_point: SetPoint,
    /// Desired twist ψ^ref, rad.
    pub heading: f64,
    /// `p̂`, world NED, m.
    pub position: Vector3<f64>,
    /// `v̂`, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// `ŵ`, world NED, m/s (zero: still air, §3.3).
    pub wind: Vector3<f64>,
}

/// Outputs of one sample (held ones included).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterLoopOutput {
    /// `a_cmd` (36), world NED, m/s².
    pub acceleration_cmd: Vector3<f64>,
    /// `R_{B^cmd}` (43).
    pub attitude_cmd: UnitQuaternion<f64>,
    /// `T^cmd` (41)–(42), N.
    pub thrust_cmd: f64,
    /// `α^cmd`, rad.
    pub angle_of_attack_cmd: f64,
    /// `‖v_ref − ŵ‖`, m/s.
    pub airspeed: f64,
    /// `v_ref − ŵ`, world NED, m/s: the air velocity every allocation assumes.
    pub air_velocity_ref: Vector3<f64>,
    /// `R_{B^ref}` (§3.4).
    pub attitude_ref: UnitQuaternion<f64>,
    /// `ω_ref`, body of `B_ref`, rad/s.
    pub angular_velocity_ref: Vector3<f64>,
    /// `ω̇_ref`, body of `B_ref`, rad/s².
    pub angular_acceleration_ref: Vector3<f64>,
    /// Solver steps of the command allocation this sample (0 when held).
    pub iterations: usize,
    pub status: OuterLoopStatus,
}

/// Position PID, both allocations and the feed-forward, with their state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterLoop {
    position: PositionController,
    /// Allocation of `a_cmd`: thrust and commanded attitude.
    command: OuterAllocation,
    /// Allocation of `a_ref`: the reference attitude of §3.4.
    reference: OuterAllocation,
    feedforward: FeedForwardRates,
    /// The command allocation failed last sample: freeze the PID integrator.
    hold_integrator: bool,
    /// The outputs held when an allocation fails.
    held: OuterLoopOutput,
    /// Thrust of the hover command held before any solution, N.
    weight: f64,
}

impl OuterLoop {
    pub fn new(
        position: PositionParams,
        allocation: OuterAllocationParams,
        feedforward: FeedForwardShaping,
    ) -> Result<Self, AnnularError> {
        let command = OuterAllocation::new(allocation)?;
        let weight = allocation.mass * allocation.gravity.norm();
        Ok(Self {
            position: PositionController::new(position)?,
            reference: command.clone(),
            command,
            feedforward: FeedForwardRates::with_shaping(feedforward)?,
            hold_integrator: false,
            held: Self::hover_output(weight),
            weight,
        })
    }

    /// Hover at the weight, nothing else: the outputs before the first sample.
    fn hover_output(weight: f64) -> OuterLoopOutput {
        let hover = hover_attitude(0.0);
        OuterLoopOutput {
            acceleration_cmd: Vector3::zeros(),
            attitude_cmd: hover,
            thrust_cmd: weight,
            angle_of_attack_cmd: 0.0,
            airspeed: 0.0,
            air_velocity_ref: Vector3::zeros(),
            attitude_ref: hover,
            angular_velocity_ref: Vector3::zeros(),
            angular_acceleration_ref: Vector3::zeros(),
            iterations: 0,
            status: OuterLoopStatus::Solved,
        }
    }

    /// Forget integrators, warm starts and the differencing history.
    pub fn reset(&mut self) {
        self.position.reset();
        self.command.reset();
        self.reference.reset();
        self.feedforward.reset();
        self.hold_integrator = false;
        self.held = Self::hover_output(self.weight);
    }

    /// The PID integral state, m·s.
    pub fn integral(&self) -> Vector3<f64> {
        self.position.integral()
    }

    /// One sample `dt` after the previous one. On an error the PID's integral and the
    /// integrator hold are as before the sample (the warm starts move only on success).
    pub fn step(
        &mut self,
        dt: f64,
        inputs: &OuterLoopInputs,
    ) -> Result<OuterLoopOutput, AnnularError> {
        check_scalar("heading", inputs.heading)?;
        check_vec3("wind", &inputs.wind)?;
        let (integral, hold) = (self.position.integral(), self.hold_integrator);
        let out = self.sample(dt, inputs);
        if out.is_err() {
            self.position.set_integral(integral);
            self.hold_integrator = hold;
        }
        out
    }

    fn sample(
        &mut self,
        dt: f64,
        inputs: &OuterLoopInputs,
    ) -> Result<OuterLoopOutput, AnnularError> {
        let sp = &inputs.set_point;
        // (36).
        let pid = self.position.step(
            dt,
            &PositionInputs {
                position_ref: sp.position,
                velocity_ref: sp.velocity,
                acceleration_ref: sp.acceleration,
                position: inputs.position,
                velocity: inputs.velocity,
                hold_integrator: self.hold_integrator,
            },
        )?;
        let air_velocity_ref = sp.velocity - inputs.wind;
        if self.command.previous().is_none() {
            // Nothing solved yet: the hover held is that of the twist asked for.
            self.held.attitude_cmd = hover_attitude(inputs.heading);
        }
        let mut out = OuterLoopOutput {
            acceleration_cmd: pid.acceleration_cmd,
            airspeed: air_velocity_ref.norm(),
            air_velocity_ref,
            iterations: 0,
            status: OuterLoopStatus::Solved,
            ..self.held
        };
        // (37)–(43) on a_cmd.
        let command = OuterInputs {
            velocity_ref: air_velocity_ref,
            acceleration: pid.acceleration_cmd,
            heading: inputs.heading,
        };
        self.hold_integrator = false;
        match self.command.step(dt, &command) {
            Ok(o) => {
                out.attitude_cmd = o.attitude;
                out.thrust_cmd = o.thrust;
                out.angle_of_attack_cmd = o.angle_of_attack;
                out.iterations = o.iterations;
            }
            Err(AnnularError::OutOfReach { .. }) => {
                self.hold_integrator = true;
                out.status = OuterLoopStatus::OutOfReach;
            }
            Err(e) => return Err(e),
        }
        // §3.4: the same on a_ref, differenced.
        let reference = OuterInputs {
            acceleration: sp.acceleration,
            ..command
        };
        match self.reference.step(dt, &reference) {
            Ok(o) => {
                let rates = self.feedforward.step(dt, &o.attitude)?;
                out.attitude_ref = o.attitude;
                out.angular_velocity_ref = rates.angular_velocity;
                out.angular_acceleration_ref = rates.angular_acceleration;
            }
            Err(AnnularError::OutOfReach { .. }) => {
                if out.status == OuterLoopStatus::Solved {
                    out.status = OuterLoopStatus::ReferenceOutOfReach;
                }
            }
            Err(e) => return Err(e),
        }
        self.held = out;
        Ok(out)
    }
}
