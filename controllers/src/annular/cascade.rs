//! The full cascade of Gill & D'Andrea §3 (Fig. 10) in one stateful block, and a closed-loop
//! simulation helper against the plant of `vtol_models::annular`.
//!
//! # Blocks and rates
//! One [`Cascade::step`] runs, in order and all at the same fixed controller period
//! (default 2 ms = the 500 Hz fast thread of the paper's §4):
//!
//! 0. wind observer ([`super::wind_observer`], the paper's §6 extension) → `ŵ`;
//! 1. the outer loop ([`super::outer_loop`], the block the `annular_position_control` unit
//!    runs too): position PID (36) → `a_cmd`; outer allocation (37)–(43) on `a_cmd` →
//!    `T^cmd`, `R_{B^cmd}`; the same on `a_ref` → `R_{B^ref}`, backward differenced,
//!    low-passed and bounded ([`super::feedforward`]) → `ω_ref`, `ω̇_ref`; both allocations
//!    for the air velocity `v_ref − ŵ`;
//! 2. tilt-prioritized attitude law (48) ([`super::attitude`]) → `τ^cmd`;
//! 3. inner allocation ([`super::inner_allocation`], the block of the
//!    `annular_inner_allocation` unit): Algorithm 1 warm-started by a Newton predictor, a
//!    torque the rotors cannot give scaled back along its direction
//!    ([`AllocationMode::Algorithm1`]), or the hover solution Ω_H of (61)
//!    ([`AllocationMode::Hover`], the comparison of Fig. 14) → `Ω^cmd`;
//! 4. motor PI (69) ([`super::motor`]) → motor voltages.
//!
//! The paper runs every law of §3 in the one 500 Hz thread; so does this block. The
//! bandwidths are nested apart instead; the paper reports no gains.
//!
//! # Every gain and limit, and why
//! [`CascadeGains::for_vehicle`] is the one place the defaults come from; the unit crates
//! take their parameter defaults from it.
//!
//! | block | gain or limit | value | why |
//! |---|---|---|---|
//! | position (36) | triple pole | 4 rad/s (`k_pp` 48, `k_pi` 64, `k_pd` 12) | 1.0 / 1.8 cm RMS on the calm line / circle; 5–6 rad/s saturates the rotors in gusts |
//! | position (36) | integral bound | 2 m·s per axis (128 m/s² of integral term) | anti-windup; the wind estimate, not the integrator, carries the wind |
//! | position (36) | feedback bound | 1 g, conditional integration | keeps `a_cmd` inside the reachable set of (41) at 10 m/s |
//! | outer (37)–(43) | thrust range | 0–25 N (Fig. 12) | the rotors' range |
//! | outer (37)–(43) | knot smoothing | 0.15 rad | the wing fit's knots (7.7° and 47° on the white lift curve, 64° on its drag) would make α^cmd and the differenced rates jump |
//! | feed-forward §3.4 | low-pass, bound | 20 ms, 30 rad/s² | the kinks of the fit in the differenced `R_{B^ref}` |
//! | attitude (48) | tilt, twist, damping | 16, 4 rad/s, 0.8 | four times the position loop; twist is a comfort axis by symmetry |
//! | inner (63) | tolerance, cap | 1e-6, 50 | below the model's accuracy; ≤ 3 iterations warm-started in calm air |
//! | inner (63) | torque margin | each rotor ≥ √0.1 of its torque-free speed | a torque no rotor set gives is scaled back along its direction, the thrust kept |
//! | motor (69) | speed loop | 120 rad/s, integral zero on the motor pole | well inside 500 Hz, well above the tilt loop |
//! | wind observer | `l`, `k_w`, `λ`, bound | 25, 5, 0.3 1/s, 15 m/s, at 500 Hz | a 2 s gust followed with 0.2 s lag; held where `‖∂a/∂w‖` < 0.3 1/s (hover); at the cascade's rate, as its steps would be steps of the command |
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
//! measures the true state (no estimator; the paper's EKF is not modelled); the wind it
//! learns only through its observer (set [`CascadeGains::wind_observer`] to `None` for the
//! paper's still-air allocations of §3.3).

use std::f64::consts::TAU;

use nalgebra::{UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use vtol_models::annular::dynamics::{AnnularState, rk4_step_closed};
use vtol_models::annular::motor::steady_state_speed;
use vtol_models::annular::noise::WingNoise;
use vtol_models::annular::params::AnnularParams;

use super::attitude::{AttitudeController, AttitudeInputs, AttitudeParams};
use super::feedforward::FeedForwardShaping;
use super::inner_allocation::{InnerAllocation, InnerAllocationParams, InnerInputs};
use super::motor::{MotorController, MotorGains, MotorInputs};
use super::outer_allocation::OuterAllocationParams;
use super::outer_loop::{OuterLoop, OuterLoopInputs, OuterLoopStatus};
use super::position::PositionParams;
use super::trajectory::SetPoint;
use super::wind_observer::{WindObserver, WindObserverParams};
use super::{
    AnnularError, check_param, check_quat, check_scalar, check_vec3, hover_attitude, invalid_input,
};

pub use super::inner_allocation::AllocationMode;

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
    /// The wind estimate the allocations use ([`super::wind_observer`]); `None` is the
    /// paper's still-air assumption `v_{A/I} ≈ 0` of §3.3.
    pub wind_observer: Option<WindObserverParams>,
}

impl CascadeGains {
    /// The gains used for the §5 flights (the paper reports none; the table of the module
    /// doc gives each with its reason): position triple pole at 4 rad/s
    /// ([`PositionParams::design`]), tilt 16 / twist 4 rad/s with damping 0.8
    /// ([`AttitudeParams::for_vehicle`]), motor speed loop 120 rad/s
    /// ([`MotorGains::for_vehicle`]), Algorithm 1 to 1e-6 (50 iterations at most), the wind
    /// observer's defaults ([`WindObserverParams::default`]), heading 0, period 2 ms (500 Hz).
    ///
    /// Tuning (straight line and circle of `tests/annular_flights.rs`): at 2 rad/s the
    /// position RMS is 6 cm (line) / 11 cm (circle) in calm air, at 3 rad/s 2.3 / 4.0 cm, at
    /// 4 rad/s 1.0 / 1.8 cm; beyond (5–6 rad/s with tilt 20–25 rad/s) the gust runs saturate
    /// the rotors and get worse.
    pub fn for_vehicle(vehicle: &AnnularParams) -> Result<Self, AnnularError> {
        Ok(Self {
            position: PositionParams::default(),
            outer: OuterAllocationParams::from_vehicle(vehicle),
            attitude: AttitudeParams::for_vehicle(vehicle)?,
            inner: InnerAllocationParams::default(),
            motor: MotorGains::for_vehicle(vehicle)?,
            heading: 0.0,
            control_period: 0.002,
            feedforward: FeedForwardShaping::default(),
            wind_observer: Some(WindObserverParams::default()),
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

impl From<&MeasuredState> for AnnularState {
    /// The plant state the measurements describe (what a model-based block evaluates).
    fn from(m: &MeasuredState) -> Self {
        Self {
            position: m.position,
            velocity: m.velocity,
            attitude: m.attitude,
            angular_velocity: m.angular_velocity,
            rotor_speed: m.rotor_speed,
        }
    }
}

impl MeasuredState {
    /// `Err(NonFinite)` naming the first non-finite field.
    pub fn check(&self) -> Result<(), AnnularError> {
        check_vec3("position", &self.position)?;
        check_vec3("velocity", &self.velocity)?;
        check_quat("attitude", &self.attitude)?;
        check_vec3("angular_velocity", &self.angular_velocity)?;
        if !self.rotor_speed.iter().all(|w| w.is_finite()) {
            return Err(super::non_finite("rotor_speed", self.rotor_speed));
        }
        Ok(())
    }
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
    /// Ω_H (61) of the command as allocated (the torque scaled back if it was), rad/s.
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
    /// The factor Algorithm 1 scaled the torque by to keep every rotor's thrust ≥ 0
    /// ([`InnerOutput::torque_scale`](super::inner_allocation::InnerOutput)).
    pub torque_scale: f64,
    /// The outer allocation was out of reach this step (previous command held).
    pub out_of_reach: bool,
    /// The wind the allocations assumed, world NED, m/s.
    pub wind_estimate: Vector3<f64>,
}

/// The cascade of §3 with all its state (integrators, warm starts, differencing history).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cascade {
    gains: CascadeGains,
    outer: OuterLoop,
    attitude: AttitudeController,
    inner: InnerAllocation,
    motor: MotorController,
    wind_observer: Option<WindObserver>,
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
            outer: OuterLoop::new(gains.position, gains.outer, gains.feedforward)?,
            attitude: AttitudeController::new(gains.attitude)?,
            inner: InnerAllocation::new(vehicle.clone(), gains.inner)?.with_mode(mode),
            wind_observer: gains
                .wind_observer
                .map(|p| WindObserver::new(vehicle.clone(), p))
                .transpose()?,
            motor: MotorController::new(vehicle, gains.motor)?,
            gains,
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
        self.inner.mode()
    }

    /// The controller period, s.
    pub fn control_period(&self) -> f64 {
        self.gains.control_period
    }

    /// Forget all state: integrators, warm starts, the feed-forward history.
    pub fn reset(&mut self) {
        self.outer.reset();
        self.attitude.reset();
        self.inner.reset();
        self.motor.reset();
        if let Some(o) = &mut self.wind_observer {
            o.reset();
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
        measured.check()?;
        let wind = match &mut self.wind_observer {
            Some(observer) => observer.step(dt, measured)?.wind,
            None => Vector3::zeros(),
        };
        // (36)–(43) and §3.4.
        let outer = self.outer.step(
            dt,
            &OuterLoopInputs {
                set_point: *set_point,
                heading: self.gains.heading,
                position: measured.position,
                velocity: measured.velocity,
                wind,
            },
        )?;
        // (48).
        let att = self.attitude.step(
            dt,
            &AttitudeInputs {
                attitude: measured.attitude,
                angular_velocity: measured.angular_velocity,
                attitude_cmd: outer.attitude_cmd,
                attitude_ref: outer.attitude_ref,
                angular_velocity_ref: outer.angular_velocity_ref,
                angular_acceleration_ref: outer.angular_acceleration_ref,
            },
        )?;
        // (49)–(63), or Ω_H (61).
        let inner = self.inner.step(
            dt,
            &InnerInputs {
                torque: att.torque,
                thrust: outer.thrust_cmd,
                velocity_ref: outer.air_velocity_ref,
                attitude_cmd: outer.attitude_cmd,
            },
        )?;
        // (69).
        let motor = self.motor.step(
            dt,
            &MotorInputs {
                speed_cmd: inner.rotor_speeds,
                speed: measured.rotor_speed,
                air_velocity: MotorInputs::air_velocity(
                    &outer.air_velocity_ref,
                    &outer.attitude_cmd,
                )?,
            },
        )?;
        Ok(CascadeOutput {
            motor_voltage: motor.voltage,
            acceleration_cmd: outer.acceleration_cmd,
            attitude_cmd: outer.attitude_cmd,
            attitude_ref: outer.attitude_ref,
            angle_of_attack_cmd: outer.angle_of_attack_cmd,
            thrust_cmd: outer.thrust_cmd,
            torque_cmd: att.torque,
            rotor_speed_cmd: inner.rotor_speeds,
            hover_speeds: inner.hover_speeds,
            inner_iterations: inner.iterations,
            inner_predictor_steps: inner.predictor_steps,
            inner_residual: inner.relative_residual,
            inner_converged: inner.converged,
            inner_saturated: inner.saturated,
            torque_scale: inner.torque_scale,
            out_of_reach: outer.status == OuterLoopStatus::OutOfReach,
            wind_estimate: wind,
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
    /// Body rate `ω`, body, rad/s.
    pub angular_velocity: Vector3<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed: Vector4<f64>,
    /// `Ω^cmd`, rad/s.
    pub rotor_speed_cmd: Vector4<f64>,
    pub thrust_cmd: f64,
    /// `a_cmd` (36), world NED, m/s².
    pub acceleration_cmd: Vector3<f64>,
    /// `R_{B^cmd}` (43).
    pub attitude_cmd: UnitQuaternion<f64>,
    /// `τ^cmd` (48), body, N·m.
    pub torque_cmd: Vector3<f64>,
    /// Ω_H (61) of the command, rad/s.
    pub hover_speeds: Vector4<f64>,
    pub inner_iterations: usize,
    pub inner_predictor_steps: usize,
    pub inner_residual: f64,
    /// See [`CascadeOutput::inner_saturated`].
    pub inner_saturated: bool,
    /// See [`CascadeOutput::torque_scale`].
    pub torque_scale: f64,
    pub out_of_reach: bool,
    /// Wind at this instant, world NED, m/s.
    pub wind: Vector3<f64>,
    /// The cascade's estimate of it ([`CascadeOutput::wind_estimate`]), m/s.
    pub wind_estimate: Vector3<f64>,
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
            angular_velocity: x.angular_velocity,
            rotor_speed: x.rotor_speed,
            rotor_speed_cmd: out.rotor_speed_cmd,
            thrust_cmd: out.thrust_cmd,
            acceleration_cmd: out.acceleration_cmd,
            attitude_cmd: out.attitude_cmd,
            torque_cmd: out.torque_cmd,
            hover_speeds: out.hover_speeds,
            inner_iterations: out.inner_iterations,
            inner_predictor_steps: out.inner_predictor_steps,
            inner_residual: out.inner_residual,
            inner_saturated: out.inner_saturated,
            torque_scale: out.torque_scale,
            out_of_reach: out.out_of_reach,
            wind: disturbances.wind(t),
            wind_estimate: out.wind_estimate,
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
