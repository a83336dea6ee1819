//! The full cascade of Gill & D'Andrea §3 (Fig. 10) in one stateful block, and a closed-loop
//! simulation helper against the plant of `vtol_models::annular`.
//!
//! # Blocks and rates
//! One [`Cascade::step`] runs, in order and all at the same fixed controller period
//! (default 2 ms = the 500 Hz fast thread of the paper's §4):
//!
//! 1. position PID (36) ([`super::position`]) → `a_cmd`;
//! 2. outer allocation (37)–(43) on `a_cmd` ([`super::outer_allocation`]) → `T^cmd`, `R_{B^cmd}`;
//! 3. feed-forward §3.4: the outer allocation again on `a_ref` → `R_{B^ref}`, backward
//!    differenced, low-passed and bounded ([`super::feedforward`]) → `ω_ref`, `ω̇_ref`;
//! 4. tilt-prioritized attitude law (48) ([`super::attitude`]) → `τ^cmd`;
//! 5. inner allocation ([`super::inner_allocation`]): Algorithm 1 warm-started from the
//!    previous step's solution carried to the new command by a Newton predictor
//!    ([`AllocationMode::Algorithm1`]), or the hover solution Ω_H of
//!    (61) ([`AllocationMode::Hover`], the comparison of Fig. 14) → `Ω^cmd`;
//! 6. motor PI (69) ([`super::motor`]) → motor voltages.
//!
//! The paper runs every law of §3 in the one 500 Hz thread; so does this block. The
//! bandwidths are nested apart instead: position 4 rad/s, tilt 16 rad/s, motor 120 rad/s
//! ([`CascadeGains::for_vehicle`]); the paper reports no gains.
//!
//! If the outer allocation reports [`AnnularError::OutOfReach`] the previous `T^cmd`,
//! `R_{B^cmd}` are held and the position integrator is frozen on the next sample (the
//! anti-windup hook of [`super::position`]); [`CascadeOutput::out_of_reach`] flags it.
//!
//! # Simulation
//! [`simulate`] integrates the plant with `rk4_step_closed` at a fixed step (1 ms in the
//! tests), the controller sampled every `control_period` (zero-order hold on the voltages),
//! in the wind of [`Disturbances`] (mean plus 1-cosine gusts, [`Gust`]) and with the wing's
//! colored coefficient noise (17)–(18) (`vtol_models::annular::noise`). The controller
//! measures the true state (no estimator; the paper's EKF is not modelled) and, as §3.3
//! assumes, knows nothing of the wind.

use std::f64::consts::TAU;

use nalgebra::{UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use vtol_models::annular::dynamics::{AnnularState, rk4_step_closed};
use vtol_models::annular::motor::steady_state_speed;
use vtol_models::annular::noise::WingNoise;
use vtol_models::annular::params::AnnularParams;

use super::attitude::{AttitudeController, AttitudeInputs, AttitudeParams};
use super::feedforward::{FeedForwardRates, FeedForwardShaping};
use super::inner_allocation::{InnerAllocation, InnerAllocationParams, InnerInputs};
use super::motor::{MotorController, MotorGains, MotorInputs};
use super::outer_allocation::{OuterAllocation, OuterAllocationParams, OuterInputs, OuterOutput};
use super::position::{PositionController, PositionInputs, PositionParams};
use super::trajectory::SetPoint;
use super::{AnnularError, check_param, check_scalar, check_vec3, hover_attitude, invalid_input};

/// Which inner allocation turns `(τ^cmd, T^cmd)` into rotor speeds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AllocationMode {
    /// Algorithm 1 (63), warm-started from the previous step's solution (§3.6).
    #[default]
    Algorithm1,
    /// The standard quadrotor hover allocation Ω_H (61), ignoring the axial flow (Fig. 14).
    Hover,
}

/// Gains and settings of every block, and the controller period.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CascadeGains {
    /// (36).
    pub position: PositionParams,
    /// (37)–(43) (used for both `a_cmd` and the feed-forward `a_ref`).
    pub outer: OuterAllocationParams,
    /// (48).
    pub attitude: AttitudeParams,
    /// Algorithm 1 (tolerance, iteration cap).
    pub inner: InnerAllocationParams,
    /// (69).
    pub motor: MotorGains,
    /// Desired twist ψ^ref, rad (arbitrary by symmetry, §3.3).
    pub heading: f64,
    /// Period of one [`Cascade::step`], s (every block runs at this rate).
    pub control_period: f64,
    /// Low-pass and bound on the feed-forward rates of §3.4, against the kinks of the wing
    /// fit ([`FeedForwardShaping`]).
    pub feedforward: FeedForwardShaping,
}

impl CascadeGains {
    /// The gains used for the §5 flights (the paper reports none): position triple pole at
    /// 4 rad/s ([`PositionParams::design`]), tilt 16 / twist 4 rad/s with damping 0.8
    /// ([`AttitudeParams::design`]), motor speed loop 120 rad/s ([`MotorGains::design`]),
    /// Algorithm 1 to 1e-6 (50 iterations at most), heading 0, period 2 ms (500 Hz).
    ///
    /// Tuning (straight line and circle of `tests/annular_flights.rs`): at 2 rad/s the
    /// position RMS is 6 cm (line) / 11 cm (circle) in calm air, at 3 rad/s 2.3 / 4.0 cm, at
    /// 4 rad/s 1.0 / 1.8 cm; beyond (5–6 rad/s with tilt 20–25 rad/s) the gust runs saturate
    /// the rotors and get worse.
    pub fn for_vehicle(vehicle: &AnnularParams) -> Result<Self, AnnularError> {
        Ok(Self {
            position: PositionParams::design(4.0)?,
            outer: OuterAllocationParams::from_vehicle(vehicle),
            attitude: AttitudeParams::design(vehicle.inertia, 16.0, 4.0, 0.8)?,
            inner: InnerAllocationParams::default(),
            motor: MotorGains::design(vehicle, 120.0)?,
            heading: 0.0,
            control_period: 0.002,
            feedforward: FeedForwardShaping::default(),
        })
    }
}

/// What the cascade measures (here: the true plant state).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeasuredState {
    /// `p̂`, world NED, m.
    pub position: Vector3<f64>,
    /// `v̂`, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// `R_{B̂}^I` (body → world).
    pub attitude: UnitQuaternion<f64>,
    /// `ω̂`, body, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// `Ω̂_i` magnitudes, rad/s.
    pub rotor_speed: Vector4<f64>,
}

impl From<&AnnularState> for MeasuredState {
    fn from(x: &AnnularState) -> Self {
        Self {
            position: x.position,
            velocity: x.velocity,
            attitude: x.attitude,
            angular_velocity: x.angular_velocity,
            rotor_speed: x.rotor_speed,
        }
    }
}

/// Everything one step produces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CascadeOutput {
    /// Motor voltages `u^cmd` (69), V, in `[0, supply_voltage]`.
    pub motor_voltage: Vector4<f64>,
    /// `a_{B^cmd/I}` (36), world NED, m/s².
    pub acceleration_cmd: Vector3<f64>,
    /// `R_{B^cmd}` (43).
    pub attitude_cmd: UnitQuaternion<f64>,
    /// `R_{B^ref}` (§3.4).
    pub attitude_ref: UnitQuaternion<f64>,
    /// `α^cmd`, rad.
    pub angle_of_attack_cmd: f64,
    /// `T^cmd`, N.
    pub thrust_cmd: f64,
    /// `τ^cmd` (48), body, N·m.
    pub torque_cmd: Vector3<f64>,
    /// `Ω^cmd`, rad/s (Algorithm 1 or Ω_H by the mode).
    pub rotor_speed_cmd: Vector4<f64>,
    /// Ω_H (61) of the same command, rad/s.
    pub hover_speeds: Vector4<f64>,
    /// Applications of f in Algorithm 1 this step (0 in [`AllocationMode::Hover`]).
    pub inner_iterations: usize,
    /// Newton steps of the warm start's predictor before them
    /// ([`super::inner_allocation::InnerAllocation`]).
    pub inner_predictor_steps: usize,
    /// Relative residual of (52) at `rotor_speed_cmd` (for Ω_H too: how far it is off).
    pub inner_residual: f64,
    /// Algorithm 1 met its tolerance (always false for Ω_H unless exact).
    pub inner_converged: bool,
    /// The command asked a rotor for negative thrust (a radicand of (63), or an entry of
    /// Ω_H², clamped at 0): no exact allocation exists, the residual cannot reach the
    /// tolerance.
    pub inner_saturated: bool,
    /// The outer allocation was out of reach this step (previous command held).
    pub out_of_reach: bool,
}

/// The cascade of §3 with all its state (integrators, warm starts, differencing history).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cascade {
    gains: CascadeGains,
    mode: AllocationMode,
    position: PositionController,
    outer: OuterAllocation,
    outer_ref: OuterAllocation,
    feedforward: FeedForwardRates,
    attitude: AttitudeController,
    inner: InnerAllocation,
    motor: MotorController,
    hold_integrator: bool,
}

impl Cascade {
    /// The cascade for the controller's model `vehicle` of the aircraft.
    pub fn new(
        vehicle: AnnularParams,
        gains: CascadeGains,
        mode: AllocationMode,
    ) -> Result<Self, AnnularError> {
        check_param("control_period", gains.control_period, true)?;
        check_scalar("heading", gains.heading)?;
        Ok(Self {
            position: PositionController::new(gains.position)?,
            outer: OuterAllocation::new(gains.outer)?,
            outer_ref: OuterAllocation::new(gains.outer)?,
            feedforward: FeedForwardRates::with_shaping(gains.feedforward)?,
            attitude: AttitudeController::new(gains.attitude)?,
            inner: InnerAllocation::new(vehicle.clone(), gains.inner)?,
            motor: MotorController::new(vehicle, gains.motor)?,
            hold_integrator: false,
            gains,
            mode,
        })
    }

    /// The default gains of [`CascadeGains::for_vehicle`].
    pub fn for_vehicle(vehicle: AnnularParams, mode: AllocationMode) -> Result<Self, AnnularError> {
        let gains = CascadeGains::for_vehicle(&vehicle)?;
        Self::new(vehicle, gains, mode)
    }

    pub fn gains(&self) -> &CascadeGains {
        &self.gains
    }

    pub fn mode(&self) -> AllocationMode {
        self.mode
    }

    /// The controller period, s.
    pub fn control_period(&self) -> f64 {
        self.gains.control_period
    }

    /// Forget all state: integrators, warm starts, the feed-forward history.
    pub fn reset(&mut self) {
        self.position.reset();
        self.outer.reset();
        self.outer_ref.reset();
        self.feedforward.reset();
        self.attitude.reset();
        self.inner.reset();
        self.motor.reset();
        self.hold_integrator = false;
    }

    /// Outer allocation with hold-on-failure: `(output, out_of_reach)`.
    fn allocate(
        block: &mut OuterAllocation,
        dt: f64,
        inputs: &OuterInputs,
    ) -> Result<(OuterOutput, bool), AnnularError> {
        match block.step(dt, inputs) {
            Ok(o) => Ok((o, false)),
            Err(e @ AnnularError::OutOfReach { .. }) => match block.previous() {
                Some(prev) => Ok((*prev, true)),
                None => Err(e),
            },
            Err(e) => Err(e),
        }
    }

    /// One controller sample at time `t` (informational) `dt` after the previous one
    /// (normally [`control_period`](Self::control_period)).
    pub fn step(
        &mut self,
        t: f64,
        dt: f64,
        set_point: &SetPoint,
        measured: &MeasuredState,
    ) -> Result<CascadeOutput, AnnularError> {
        check_scalar("t", t)?;
        // (36).
        let pos = self.position.step(
            dt,
            &PositionInputs {
                position_ref: set_point.position,
                velocity_ref: set_point.velocity,
                acceleration_ref: set_point.acceleration,
                position: measured.position,
                velocity: measured.velocity,
                hold_integrator: self.hold_integrator,
            },
        )?;
        // (37)–(43) on a_cmd.
        let (outer, out_of_reach) = Self::allocate(
            &mut self.outer,
            dt,
            &OuterInputs {
                velocity_ref: set_point.velocity,
                acceleration: pos.acceleration_cmd,
                heading: self.gains.heading,
            },
        )?;
        self.hold_integrator = out_of_reach;
        // §3.4: the same on a_ref, differenced.
        let (outer_ref, _) = Self::allocate(
            &mut self.outer_ref,
            dt,
            &OuterInputs {
                velocity_ref: set_point.velocity,
                acceleration: set_point.acceleration,
                heading: self.gains.heading,
            },
        )?;
        let rates = self.feedforward.step(dt, &outer_ref.attitude)?;
        // (48).
        let att = self.attitude.step(
            dt,
            &AttitudeInputs {
                attitude: measured.attitude,
                angular_velocity: measured.angular_velocity,
                attitude_cmd: outer.attitude,
                attitude_ref: outer_ref.attitude,
                angular_velocity_ref: rates.angular_velocity,
                angular_acceleration_ref: rates.angular_acceleration,
            },
        )?;
        // (49)–(63).
        let inner_inputs = InnerInputs {
            torque: att.torque,
            thrust: outer.thrust,
            velocity_ref: set_point.velocity,
            attitude_cmd: outer.attitude,
        };
        let (speed_cmd, hover_speeds, iterations, predictor_steps, residual, converged, saturated) =
            match self.mode {
                AllocationMode::Algorithm1 => {
                    let o = self.inner.step(dt, &inner_inputs)?;
                    (
                        o.rotor_speeds,
                        o.hover_speeds,
                        o.iterations,
                        o.predictor_steps,
                        o.relative_residual,
                        o.converged,
                        o.saturated,
                    )
                }
                AllocationMode::Hover => {
                    let model = self.inner.model();
                    let w = model.hover_allocation(&att.torque, outer.thrust)?;
                    let problem = model.problem(&inner_inputs)?;
                    let r = problem.b - problem.a * w;
                    let nb = problem.b.norm();
                    let res = (w.component_mul(&w) - r).norm() / if nb > 0.0 { nb } else { 1.0 };
                    let saturated = problem.hover_squared.iter().any(|&x| x < 0.0);
                    (
                        w,
                        w,
                        0,
                        0,
                        res,
                        res <= self.gains.inner.tolerance,
                        saturated,
                    )
                }
            };
        // (69).
        let motor = self.motor.step(
            dt,
            &MotorInputs {
                speed_cmd,
                speed: measured.rotor_speed,
                air_velocity: MotorInputs::air_velocity(&set_point.velocity, &outer.attitude)?,
            },
        )?;
        Ok(CascadeOutput {
            motor_voltage: motor.voltage,
            acceleration_cmd: pos.acceleration_cmd,
            attitude_cmd: outer.attitude,
            attitude_ref: outer_ref.attitude,
            angle_of_attack_cmd: outer.angle_of_attack,
            thrust_cmd: outer.thrust,
            torque_cmd: att.torque,
            rotor_speed_cmd: speed_cmd,
            hover_speeds,
            inner_iterations: iterations,
            inner_predictor_steps: predictor_steps,
            inner_residual: residual,
            inner_converged: converged,
            inner_saturated: saturated,
            out_of_reach,
        })
    }
}

/// A 1-cosine gust: `amplitude (1 − cos(2π (t − start)/duration))/2 · direction` for
/// `t ∈ [start, start + duration]`, added to the mean wind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gust {
    /// Onset, s.
    pub start: f64,
    /// Length, s.
    pub duration: f64,
    /// Peak added wind speed, m/s.
    pub amplitude: f64,
    /// Direction the added air moves toward, world NED (normalised on use).
    pub direction: Vector3<f64>,
}

impl Gust {
    /// Added wind at `t`, world NED, m/s.
    pub fn wind(&self, t: f64) -> Vector3<f64> {
        let tau = t - self.start;
        if !(self.duration > 0.0 && tau > 0.0 && tau < self.duration) {
            return Vector3::zeros();
        }
        let d = self
            .direction
            .try_normalize(1e-12)
            .unwrap_or_else(Vector3::zeros);
        d * self.amplitude * 0.5 * (1.0 - (TAU * tau / self.duration).cos())
    }
}

/// Wind and noise of a simulated flight.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Disturbances {
    /// Mean wind (velocity of the air), world NED, m/s.
    pub wind_mean: Vector3<f64>,
    /// Gusts on top of the mean.
    pub gusts: Vec<Gust>,
    /// The wing's colored coefficient noise (17)–(18) on.
    pub noise_enabled: bool,
    /// Seed of the noise.
    pub seed: u64,
}

impl Disturbances {
    /// Calm air, no noise.
    pub fn ideal() -> Self {
        Self {
            wind_mean: Vector3::zeros(),
            gusts: Vec::new(),
            noise_enabled: false,
            seed: 0,
        }
    }

    /// The conditions of §5: a 2 m/s mean wind blowing toward `direction` (world NED,
    /// horizontal), 1-cosine gusts of 2 s along it that raise it to 5 m/s at the times
    /// `gust_times`, and the wing noise on with `seed`.
    pub fn section5(direction: Vector3<f64>, gust_times: &[f64], seed: u64) -> Self {
        Self::section5_with_gust_length(direction, gust_times, 2.0, seed)
    }

    /// [`section5`](Self::section5) with gusts of `gust_length` s.
    pub fn section5_with_gust_length(
        direction: Vector3<f64>,
        gust_times: &[f64],
        gust_length: f64,
        seed: u64,
    ) -> Self {
        let d = direction.try_normalize(1e-12).unwrap_or_else(Vector3::x);
        Self {
            wind_mean: 2.0 * d,
            gusts: gust_times
                .iter()
                .map(|&start| Gust {
                    start,
                    duration: gust_length,
                    amplitude: 3.0,
                    direction: d,
                })
                .collect(),
            noise_enabled: true,
            seed,
        }
    }

    /// Wind at `t`, world NED, m/s.
    pub fn wind(&self, t: f64) -> Vector3<f64> {
        self.gusts.iter().fold(self.wind_mean, |w, g| w + g.wind(t))
    }
}

/// One recorded controller sample of [`simulate`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// s.
    pub time: f64,
    pub position: Vector3<f64>,
    pub position_ref: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub velocity_ref: Vector3<f64>,
    /// Tilt angle (71) of the vehicle, rad ([`super::tilt_angle`]).
    pub tilt: f64,
    /// Tilt angle (71) of `R_{B^cmd}`, rad.
    pub tilt_cmd: f64,
    pub attitude: UnitQuaternion<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
    /// `Ω^cmd`, rad/s.
    pub rotor_speed_cmd: Vector4<f64>,
    pub thrust_cmd: f64,
    /// `τ^cmd` (48), body, N·m.
    pub torque_cmd: Vector3<f64>,
    /// Ω_H (61) of the command, rad/s.
    pub hover_speeds: Vector4<f64>,
    pub inner_iterations: usize,
    pub inner_predictor_steps: usize,
    pub inner_residual: f64,
    /// See [`CascadeOutput::inner_saturated`].
    pub inner_saturated: bool,
    pub out_of_reach: bool,
    /// Wind at this instant, world NED, m/s.
    pub wind: Vector3<f64>,
}

impl Sample {
    /// `‖p − p_ref‖`, m.
    pub fn position_error(&self) -> f64 {
        (self.position - self.position_ref).norm()
    }
}

/// Hover in calm air at `position`: `k_B` up with the cascade's heading, rotors at the speed
/// whose steady state carries the weight.
pub fn hover_state(vehicle: &AnnularParams, position: Vector3<f64>, heading: f64) -> AnnularState {
    let k_t0 = vtol_models::annular::propeller::hover_thrust_coefficient(vehicle);
    let w = (vehicle.mass * vehicle.gravity.norm() / (4.0 * k_t0)).sqrt();
    let u = vtol_models::annular::motor::steady_state_voltage(vehicle, w, Vector3::zeros());
    let w = steady_state_speed(vehicle, u, Vector3::zeros());
    AnnularState {
        position,
        attitude: hover_attitude(heading),
        rotor_speed: Vector4::repeat(w),
        ..AnnularState::default()
    }
}

/// Flies `cascade` on the plant `vehicle` along `trajectory` for `duration` s: the plant by
/// `rk4_step_closed` with step `dt` (s; the controller period must be a whole multiple of
/// it), wind and wing noise from `disturbances` (the noise advanced once per plant step and
/// held over it). Starts in hover at `trajectory(0)` with the cascade reset. One [`Sample`]
/// per controller step.
pub fn simulate<F: Fn(f64) -> SetPoint>(
    vehicle: &AnnularParams,
    cascade: &mut Cascade,
    trajectory: F,
    disturbances: &Disturbances,
    duration: f64,
    dt: f64,
) -> Result<Vec<Sample>, AnnularError> {
    check_param("duration", duration, false)?;
    check_param("dt", dt, true)?;
    check_vec3("wind_mean", &disturbances.wind_mean)?;
    let period = cascade.control_period();
    let ratio = period / dt;
    let sub = ratio.round();
    if sub < 1.0 || (ratio - sub).abs() > 1e-9 * ratio {
        return Err(invalid_input(
            "dt",
            dt,
            format!("the controller period {period} s must be a whole multiple of the plant step"),
        ));
    }
    let sub = sub as usize;
    let mut noise = WingNoise::from_params(vehicle, disturbances.seed, disturbances.noise_enabled)
        .map_err(|e| AnnularError::Model(e.to_string()))?;
    cascade.reset();
    let mut x = hover_state(vehicle, trajectory(0.0).position, cascade.gains.heading);
    let n_ctrl = (duration / period).round() as usize;
    let mut samples = Vec::with_capacity(n_ctrl + 1);
    for k in 0..=n_ctrl {
        let t = k as f64 * period;
        let sp = trajectory(t);
        let out = cascade.step(t, period, &sp, &MeasuredState::from(&x))?;
        samples.push(Sample {
            time: t,
            position: x.position,
            position_ref: sp.position,
            velocity: x.velocity,
            velocity_ref: sp.velocity,
            tilt: super::tilt_angle(&x.attitude),
            tilt_cmd: super::tilt_angle(&out.attitude_cmd),
            attitude: x.attitude,
            rotor_speed: x.rotor_speed,
            rotor_speed_cmd: out.rotor_speed_cmd,
            thrust_cmd: out.thrust_cmd,
            torque_cmd: out.torque_cmd,
            hover_speeds: out.hover_speeds,
            inner_iterations: out.inner_iterations,
            inner_predictor_steps: out.inner_predictor_steps,
            inner_residual: out.inner_residual,
            inner_saturated: out.inner_saturated,
            out_of_reach: out.out_of_reach,
            wind: disturbances.wind(t),
        });
        if k == n_ctrl {
            break;
        }
        for j in 0..sub {
            let tj = t + j as f64 * dt;
            // Wind at the step's midpoint, noise held over the step.
            let wind = disturbances.wind(tj + 0.5 * dt);
            let eta = noise.step(dt);
            x = rk4_step_closed(vehicle, &x, wind, &eta, out.motor_voltage, dt);
        }
        let s = x.to_array();
        if !s.iter().all(|v| v.is_finite()) {
            return Err(super::non_finite("plant state", s));
        }
    }
    Ok(samples)
}

/// Key figures of a flight (over the samples given).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FlightStats {
    /// RMS of `‖p − p_ref‖`, m.
    pub position_rms: f64,
    /// Max of `‖p − p_ref‖`, m.
    pub position_max: f64,
    /// Tilt range (71), rad.
    pub tilt_min: f64,
    pub tilt_max: f64,
    /// Largest ground speed, m/s.
    pub speed_max: f64,
    /// Largest reference speed, m/s.
    pub speed_ref_max: f64,
    /// Most Algorithm 1 iterations in one step where the command was feasible (no rotor
    /// saturated).
    pub max_iterations: usize,
    /// Mean Algorithm 1 iterations per step (all steps).
    pub mean_iterations: f64,
    /// Steps whose warm start took the second Newton predictor step (a command jump).
    pub two_predictor_steps: usize,
    /// Largest relative residual of (52) left where the command was feasible.
    pub max_residual: f64,
    /// Steps where a rotor saturated (infeasible command; Algorithm 1 runs to its cap).
    pub saturated_steps: usize,
    /// Steps with the outer allocation out of reach.
    pub out_of_reach_steps: usize,
}

impl FlightStats {
    pub fn of(samples: &[Sample]) -> Self {
        let n = samples.len().max(1) as f64;
        let mut s = Self {
            position_rms: 0.0,
            position_max: 0.0,
            tilt_min: f64::INFINITY,
            tilt_max: f64::NEG_INFINITY,
            speed_max: 0.0,
            speed_ref_max: 0.0,
            max_iterations: 0,
            mean_iterations: 0.0,
            two_predictor_steps: 0,
            max_residual: 0.0,
            saturated_steps: 0,
            out_of_reach_steps: 0,
        };
        let mut sq = 0.0;
        for x in samples {
            let e = x.position_error();
            sq += e * e;
            s.position_max = s.position_max.max(e);
            s.tilt_min = s.tilt_min.min(x.tilt);
            s.tilt_max = s.tilt_max.max(x.tilt);
            s.speed_max = s.speed_max.max(x.velocity.norm());
            s.speed_ref_max = s.speed_ref_max.max(x.velocity_ref.norm());
            s.mean_iterations += x.inner_iterations as f64 / n;
            s.two_predictor_steps += (x.inner_predictor_steps >= 2) as usize;
            if x.inner_saturated {
                s.saturated_steps += 1;
            } else {
                s.max_iterations = s.max_iterations.max(x.inner_iterations);
                s.max_residual = s.max_residual.max(x.inner_residual);
            }
            s.out_of_reach_steps += x.out_of_reach as usize;
        }
        s.position_rms = (sq / n).sqrt();
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn gust_is_one_minus_cosine() {
        let d = Disturbances::section5(Vector3::new(0.0, 1.0, 0.0), &[3.0], 1);
        assert_relative_eq!(d.wind(0.0), Vector3::new(0.0, 2.0, 0.0));
        assert_relative_eq!(d.wind(4.0), Vector3::new(0.0, 5.0, 0.0), epsilon = 1e-12);
        assert_relative_eq!(d.wind(5.5), Vector3::new(0.0, 2.0, 0.0));
    }

    #[test]
    fn cascade_holds_hover() {
        let p = AnnularParams::white();
        let mut c = Cascade::for_vehicle(p.clone(), AllocationMode::Algorithm1).unwrap();
        let p0 = Vector3::new(0.0, 0.0, -10.0);
        let s = simulate(
            &p,
            &mut c,
            |_| SetPoint::rest(p0),
            &Disturbances::ideal(),
            2.0,
            1e-3,
        )
        .unwrap();
        let st = FlightStats::of(&s);
        assert!(st.position_max < 1e-3, "{st:?}");
        assert!(st.tilt_max < 1e-3, "{st:?}");
    }
}
