//! TECS baseline of the tail-sitter (Lu et al. 2023 §8.3.2, Fig. 22): PX4's total energy
//! control system in level flight, with L1 loiter guidance ([`super::l1`]) and the shared
//! attitude loop ([`super::attitude`]) in front of the rate loop.
//!
//! # Energy control (PX4's TECS)
//!
//! Specific energies are per unit **mass** (J/kg = m²/s², PX4's convention): potential
//! `SPE = g h`, `h = −z`, kinetic `SKE = V²/2`, `V` the airspeed. Their rates are
//! `SPE' = g ḣ` (`ḣ = −v_z`, the measured velocity) and `SKE' = V V̇`, with `V` and `V̇` from a
//! second-order complementary filter of the pitot reading (PX4's `FW_T_SPD_OMEGA` filter,
//! without the accelerometer term).
//!
//! - Set-points. The altitude reference slews to the commanded altitude at no more than
//!   `climb_rate_max` up and `sink_rate_max` down; the height-rate set-point is
//!   `ḣ_sp = (h_ref − h)/time_constant + ḣ_ref`, clamped to `[−sink_rate_max, climb_rate_max]`.
//!   The airspeed-rate set-point is `V̇_sp = (V_sp − V)/airspeed_time_constant`, clamped so its
//!   kinetic-energy rate stays within `[−g sink_rate_min, g climb_rate_max]` (the energy rates
//!   full and idle thrust give, PX4's `STE_rate_max/min`).
//! - Thrust (the total energy loop): the total energy rate set-point
//!   `STE'_sp = SPE'_sp + SKE'_sp + roll_to_thrust (1/cos φ − 1)` and its error
//!   `e_T = STE'_sp − STE'` give `a_T = a_T,trim + (STE'_sp + throttle_damping e_T + I_T)/V`,
//!   `I_T = ∫ integrator_gain_throttle e_T dt`, clamped to `[thrust_min, thrust_max]`. PX4
//!   scales energy rate to throttle by its calibration (`FW_T_CLMB_MAX`, `FW_T_SINK_MIN`);
//!   here the command is the thrust acceleration itself, and the work rate of thrust per unit
//!   mass is `a_T V` (thrust along the flight path to `cos α`), so the scale is `1/V`.
//! - Pitch (the energy balance loop): with `w_K = clamp(speed_weight, 0, 1)` and
//!   `w_P = clamp(2 − speed_weight, 0, 1)`, the balance rate `SEB' = w_P SPE' − w_K SKE'`, its
//!   set-point likewise and its error `e_B` give
//!   `θ_sp = θ_trim + (SEB'_sp + pitch_damping e_B + I_B)/(g V)`,
//!   `I_B = ∫ integrator_gain_pitch e_B dt`, clamped to `[pitch_min, pitch_max]`; `g V` is
//!   PX4's `climb_angle_to_SEB_rate` (a flight-path change `dγ` changes `SPE'` by `g V dγ`).
//! - Anti-windup (PX4's): each integrator is clamped so that it alone cannot push its command
//!   beyond the limit the other terms leave, `I ∈ [min(0, lo − u₀), max(0, hi − u₀)]`.
//!
//! Signs, as PX4 documents them: climbing to a higher altitude raises the thrust and the
//! pitch; accelerating to a higher airspeed raises the thrust and lowers the pitch.
//!
//! # Attitude
//!
//! The set-point is `tailsitter_attitude(heading, θ_sp, φ_sp)`: the heading is the nose's own
//! (no yaw error), the bank `φ_sp` is L1's; PX4's fixed-wing attitude loop likewise leaves the
//! yaw to turn coordination. A heading set to the ground course would crab the nose into the
//! wind's drift: in the 3 m/s crosswind of the nominal profile a sideslip of `asin(3/18)` ≈ 10°
//! (measured in straight flight: 10.1° RMS with the course, 1.6° with the nose heading). A
//! coordinated-turn yaw rate `ψ̇ = g tan φ_sp / V` (world down axis) is fed forward through
//! the set-point attitude to the body rates, and [`AttitudeLoop::rate_command`] closes the
//! loop.
//!
//! # Tuning (the defaults; `baseline_tecs_loiter_18ms_nominal`)
//!
//! As Lu et al. §8.3.2 tuned PX4's TECS: the loops in sequence, inner to outer, each by
//! Ziegler–Nichols in closed-loop flight of the nominal loiter through the FMUs (`vtol run …
//! --set tecs.<param>=…`), the loops not yet tuned at their first estimates.
//!
//! 0. Trim (PX4 calibrates `FW_THR_TRIM` and `FW_PSP_OFF` in level flight): a straight flight
//!    (`radius` 5000 m) settles at a thrust command of 9.8 m/s² and 13.5° of pitch; the
//!    thrust trim is that command (the model's 2.2 m/s² left 7.6 m/s² to the integrator),
//!    the pitch trim stays the model's 13°.
//! 1. Attitude loop, P (PX4's attitude P): roll and pitch gain K, yaw K/2, raised until the
//!    body-rate command oscillates steadily. The pitch axis goes first: rate-command RMS
//!    0.42 rad/s at K = 20, 1.6 at 22, saturated beyond 26; `K_u` = 22, `T_u` = 0.24 s. ZN P:
//!    `K = 0.5 K_u` = 11 (yaw 5.5). Roll did not oscillate up to K = 80.
//! 2. Energy balance loop, PI on the balance rate error (`pitch_damping`, with
//!    `integrator_gain_pitch` = 0): pitch set-point RMS 0.057 rad at 2.5, 0.21 at 3, saturated
//!    at 3.5; `K_u` = 3, `T_u` = 0.50 s. ZN PI: `K_p = 0.45 K_u` = 1.35,
//!    `K_i = K_p/(T_u/1.2)` = 3.2 1/s.
//! 3. Total energy loop, PI on the total energy rate error (`throttle_damping`, with
//!    `integrator_gain_throttle` = 0): thrust-command RMS 0.9 m/s² at 8, 5.2 (oscillating,
//!    saturated) at 16; `K_u` = 16, `T_u` = 0.57 s. ZN PI: `K_p` = 7.2, `K_i` = 15 1/s.
//! 4. Refinement for the nominal sensor noise: the full ZN integrators hold altitude as well
//!    (|h_ref − h| mean 0.04 m, max 0.35 m) but move the thrust command by 1.0 m/s² RMS;
//!    halved (`K_i` = 1.6 and 7.5 1/s) they give mean 0.05 m, max 0.38 m at 0.86 m/s² RMS, and
//!    are the defaults. The altitude time constant (2 s) and the L1 period (8 s) were not
//!    tuned.
//!
//! With them the nominal loiter holds altitude to a few decimetres (the scenario's header
//! has the measured figures; Lu et al. report a 1.5 m mean, 2.5 m maximum drop for PX4's
//! TECS on their vehicle). The limits are those documented on each field.
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, ParameterError, Range};

use super::attitude::{AttitudeLoop, tailsitter_attitude};
use super::l1::{self, L1Params, Loiter};

/// Gains and limits of the energy loops. Each field names the PX4 parameter it stands for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TecsParams {
    /// Altitude time constant `τ_h`, s: the height-rate set-point is the altitude error over
    /// it (PX4 `FW_T_TIME_CONST`, `FW_T_ALT_TC` since 1.14).
    pub time_constant: f64,
    /// Airspeed time constant `τ_V`, s (PX4 `FW_T_TAS_TC`).
    pub airspeed_time_constant: f64,
    /// Damping of the total energy loop: thrust per total-energy-rate error (PX4
    /// `FW_T_THR_DAMP`).
    pub throttle_damping: f64,
    /// Integrator gain of the total energy loop, 1/s (PX4 `FW_T_I_GAIN_THR`).
    pub integrator_gain_throttle: f64,
    /// Integrator gain of the energy balance loop, 1/s (PX4 `FW_T_I_GAIN_PIT`).
    pub integrator_gain_pitch: f64,
    /// Damping of the energy balance loop (PX4 `FW_T_PTCH_DAMP`).
    pub pitch_damping: f64,
    /// Climb rate at full thrust and the largest climb-rate demand, m/s (PX4 `FW_T_CLMB_MAX`).
    pub climb_rate_max: f64,
    /// Largest sink-rate demand, m/s (PX4 `FW_T_SINK_MAX`).
    pub sink_rate_max: f64,
    /// Sink rate at idle thrust, m/s (PX4 `FW_T_SINK_MIN`).
    pub sink_rate_min: f64,
    /// Speed weight 0..2: 0 pitch holds altitude only, 2 pitch holds airspeed only, 1 both
    /// (PX4 `FW_T_SPDWEIGHT`).
    pub speed_weight: f64,
    /// Natural frequency of the airspeed filter, rad/s (PX4 `FW_T_SPD_OMEGA`).
    pub airspeed_filter_omega: f64,
    /// Extra total energy rate per unit load factor above 1 in a turn, m²/s³ (PX4
    /// `FW_T_RLL2THR`).
    pub roll_to_thrust: f64,
    /// Thrust-acceleration **command** of level flight at the set-point airspeed, m/s² (PX4
    /// `FW_THR_TRIM`, which PX4 likewise has measured in level flight): 9.8 through the rate
    /// loop's map `thr = k_T a_T`, which loses most of the thrust to the propeller inflow at
    /// 18 m/s (the plant then makes 2.5 m/s², the model's trim 2.2).
    pub thrust_trim: f64,
    /// Smallest thrust acceleration, m/s² (PX4 `FW_THR_MIN`).
    pub thrust_min: f64,
    /// Largest thrust acceleration, m/s² (PX4 `FW_THR_MAX`).
    pub thrust_max: f64,
    /// Nose elevation of level flight at the set-point airspeed, rad (PX4 `FW_PSP_OFF`);
    /// also the angle of attack the pitot reading is corrected by.
    pub pitch_trim: f64,
    /// Lowest pitch set-point, rad (PX4 `FW_P_LIM_MIN`).
    pub pitch_min: f64,
    /// Highest pitch set-point, rad (PX4 `FW_P_LIM_MAX`).
    pub pitch_max: f64,
    /// Gravity `|g|`, m/s².
    pub gravity: f64,
}

impl Default for TecsParams {
    /// The pitch trim is the controllers' model at 18 m/s (`vtol_models::trim`, Lu Fig. 15:
    /// 13°), the thrust trim the command measured in level flight (field doc); the limits PX4's
    /// defaults where they fit the airframe; the gains tuned here (module doc).
    fn default() -> Self {
        Self {
            time_constant: 2.0,
            airspeed_time_constant: 2.0,
            throttle_damping: 7.2,
            integrator_gain_throttle: 7.5,
            integrator_gain_pitch: 1.6,
            pitch_damping: 1.35,
            climb_rate_max: 5.0,
            sink_rate_max: 5.0,
            sink_rate_min: 2.0,
            speed_weight: 1.0,
            airspeed_filter_omega: 2.0,
            roll_to_thrust: 15.0,
            thrust_trim: 9.8,
            thrust_min: 0.5,
            thrust_max: 15.0,
            pitch_trim: 13f64.to_radians(),
            pitch_min: -5f64.to_radians(),
            pitch_max: 45f64.to_radians(),
            gravity: 9.81,
        }
    }
}

impl TecsParams {
    /// Range of a time constant, s.
    pub const TIME_CONSTANT: Range = 0.01..=100.0;
    /// Range of a damping or integrator gain.
    pub const GAIN: Range = 0.0..=100.0;
    /// Range of a climb or sink rate, m/s.
    pub const RATE: Range = 0.1..=100.0;
    /// Range of the speed weight.
    pub const SPEED_WEIGHT: Range = 0.0..=2.0;
    /// Range of the airspeed filter frequency, rad/s.
    pub const OMEGA: Range = 0.01..=100.0;
    /// Range of the roll-to-thrust gain, m²/s³.
    pub const ROLL_TO_THRUST: Range = 0.0..=1000.0;
    /// Range of a thrust acceleration, m/s².
    pub const THRUST: Range = 0.0..=100.0;
    /// Range of a pitch angle, rad.
    pub const PITCH: Range = -1.5..=1.5;
    /// Range of gravity, m/s².
    pub const GRAVITY: Range = 0.1..=100.0;

    /// Every field in its range and the limits ordered; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        use limits::check_field as f;
        f(
            "time_constant",
            self.time_constant,
            &Self::TIME_CONSTANT,
            "s",
        )?;
        f(
            "airspeed_time_constant",
            self.airspeed_time_constant,
            &Self::TIME_CONSTANT,
            "s",
        )?;
        f("throttle_damping", self.throttle_damping, &Self::GAIN, "")?;
        f(
            "integrator_gain_throttle",
            self.integrator_gain_throttle,
            &Self::GAIN,
            "1/s",
        )?;
        f(
            "integrator_gain_pitch",
            self.integrator_gain_pitch,
            &Self::GAIN,
            "1/s",
        )?;
        f("pitch_damping", self.pitch_damping, &Self::GAIN, "")?;
        f("climb_rate_max", self.climb_rate_max, &Self::RATE, "m/s")?;
        f("sink_rate_max", self.sink_rate_max, &Self::RATE, "m/s")?;
        f("sink_rate_min", self.sink_rate_min, &Self::RATE, "m/s")?;
        f("speed_weight", self.speed_weight, &Self::SPEED_WEIGHT, "")?;
        f(
            "airspeed_filter_omega",
            self.airspeed_filter_omega,
            &Self::OMEGA,
            "rad/s",
        )?;
        f(
            "roll_to_thrust",
            self.roll_to_thrust,
            &Self::ROLL_TO_THRUST,
            "m2/s3",
        )?;
        f("thrust_min", self.thrust_min, &Self::THRUST, "m/s2")?;
        f(
            "thrust_max",
            self.thrust_max,
            &(self.thrust_min..=100.0),
            "m/s2",
        )?;
        f(
            "thrust_trim",
            self.thrust_trim,
            &(self.thrust_min..=self.thrust_max),
            "m/s2",
        )?;
        f("pitch_min", self.pitch_min, &Self::PITCH, "rad")?;
        f("pitch_max", self.pitch_max, &(self.pitch_min..=1.5), "rad")?;
        f(
            "pitch_trim",
            self.pitch_trim,
            &(self.pitch_min..=self.pitch_max),
            "rad",
        )?;
        f("gravity", self.gravity, &Self::GRAVITY, "m/s2")
    }

    /// `(w_P, w_K)`: the weights of the potential and kinetic energy in the balance.
    pub fn weights(&self) -> (f64, f64) {
        (
            (2.0 - self.speed_weight).clamp(0.0, 1.0),
            self.speed_weight.clamp(0.0, 1.0),
        )
    }
}

/// Specific energy rates (per unit mass, m²/s³) and their split.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EnergyRates {
    /// `SPE' = g ḣ`.
    pub potential: f64,
    /// `SKE' = V V̇`.
    pub kinetic: f64,
}

impl EnergyRates {
    /// From the height rate, airspeed and its rate.
    pub fn new(gravity: f64, height_rate: f64, airspeed: f64, airspeed_rate: f64) -> Self {
        Self {
            potential: gravity * height_rate,
            kinetic: airspeed * airspeed_rate,
        }
    }
    /// `STE' = SPE' + SKE'`.
    pub fn total(&self) -> f64 {
        self.potential + self.kinetic
    }
    /// `SEB' = w_P SPE' − w_K SKE'`.
    pub fn balance(&self, weights: (f64, f64)) -> f64 {
        weights.0 * self.potential - weights.1 * self.kinetic
    }
}

/// Airspeed and its rate from the pitot: `e = y − V̂`, `V̇̂ += ω² e dt`, `V̂ += (V̇̂ + 2ω e) dt`
/// (critically damped; PX4's airspeed filter with `FW_T_SPD_OMEGA`, no accelerometer).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AirspeedFilter {
    /// Filtered airspeed, m/s.
    pub airspeed: f64,
    /// Airspeed rate, m/s².
    pub rate: f64,
}

impl AirspeedFilter {
    /// One sample of period `dt`.
    pub fn update(&mut self, measured: f64, omega: f64, dt: f64) {
        let e = measured - self.airspeed;
        self.rate += omega * omega * e * dt;
        self.airspeed += (self.rate + 2.0 * omega * e) * dt;
    }
}

/// What the energy loops command at one sample, and why.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EnergyCommand {
    /// Thrust acceleration `a_T`, m/s².
    pub thrust_accel: f64,
    /// Pitch set-point, rad above the horizon.
    pub pitch: f64,
    /// Altitude reference (slewed set-point), m.
    pub altitude_ref: f64,
    /// Set-point energy rates.
    pub setpoint: EnergyRates,
    /// Estimated energy rates.
    pub estimate: EnergyRates,
    /// Total specific energy error `g (h_ref − h) + (V_sp² − V²)/2`, m²/s².
    pub total_error: f64,
    /// Energy balance error `w_P g (h_ref − h) − w_K (V_sp² − V²)/2`, m²/s².
    pub balance_error: f64,
    /// Total energy rate error `e_T`, m²/s³.
    pub total_rate_error: f64,
    /// Balance rate error `e_B`, m²/s³.
    pub balance_rate_error: f64,
}

/// The measured quantities the energy loops read at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyInput {
    /// Altitude `h = −z`, m.
    pub altitude: f64,
    /// Height rate `ḣ = −v_z`, m/s.
    pub height_rate: f64,
    /// Airspeed (already corrected for the angle of attack), m/s.
    pub airspeed: f64,
    /// Bank of the set-point, rad (for the turn's load factor).
    pub bank: f64,
}

/// The energy loops: their state (altitude reference, airspeed filter, integrators).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tecs {
    params: TecsParams,
    altitude_ref: Option<f64>,
    filter: Option<AirspeedFilter>,
    integrator_thrust: f64,
    integrator_pitch: f64,
}

impl Tecs {
    /// Loops at rest; the first sample initializes the altitude reference and the filter.
    pub fn new(params: TecsParams) -> Result<Self, ParameterError> {
        params.validate()?;
        Ok(Self {
            params,
            altitude_ref: None,
            filter: None,
            integrator_thrust: 0.0,
            integrator_pitch: 0.0,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &TecsParams {
        &self.params
    }

    /// One sample of period `dt` towards `altitude_sp` (m) and `airspeed_sp` (m/s).
    pub fn step(
        &mut self,
        dt: f64,
        input: &EnergyInput,
        altitude_sp: f64,
        airspeed_sp: f64,
    ) -> EnergyCommand {
        let p = self.params;
        let g = p.gravity;
        let (h_ref, h_ref_rate) = self.altitude_reference(dt, input.altitude, altitude_sp);
        let filter = self.filter.get_or_insert(AirspeedFilter {
            airspeed: input.airspeed,
            rate: 0.0,
        });
        filter.update(input.airspeed, p.airspeed_filter_omega, dt);
        let v = filter.airspeed.max(1.0);
        let estimate = EnergyRates::new(g, input.height_rate, v, filter.rate);
        let h_rate_sp = ((h_ref - input.altitude) / p.time_constant + h_ref_rate)
            .clamp(-p.sink_rate_max, p.climb_rate_max);
        let (ste_min, ste_max) = (-g * p.sink_rate_min, g * p.climb_rate_max);
        let v_rate_sp =
            ((airspeed_sp - v) / p.airspeed_time_constant).clamp(ste_min / v, ste_max / v);
        let setpoint = EnergyRates::new(g, h_rate_sp, v, v_rate_sp);
        let weights = p.weights();
        let spe_error = g * (h_ref - input.altitude);
        let ske_error = 0.5 * (airspeed_sp * airspeed_sp - v * v);
        let mut cmd = EnergyCommand {
            altitude_ref: h_ref,
            setpoint,
            estimate,
            total_error: spe_error + ske_error,
            balance_error: weights.0 * spe_error - weights.1 * ske_error,
            total_rate_error: setpoint.total() - estimate.total(),
            balance_rate_error: setpoint.balance(weights) - estimate.balance(weights),
            ..EnergyCommand::default()
        };
        let load = 1.0 / input.bank.cos().max(0.1) - 1.0;
        cmd.thrust_accel = self.thrust(dt, v, setpoint.total() + p.roll_to_thrust * load, &cmd);
        cmd.pitch = self.pitch(dt, v, setpoint.balance(weights), &cmd);
        cmd
    }

    /// The altitude reference slewed towards the set-point at the climb and sink limits, and
    /// its rate.
    fn altitude_reference(&mut self, dt: f64, altitude: f64, altitude_sp: f64) -> (f64, f64) {
        let p = &self.params;
        let h = self.altitude_ref.get_or_insert(altitude);
        let step = (altitude_sp - *h).clamp(-p.sink_rate_max * dt, p.climb_rate_max * dt);
        *h += step;
        (*h, step / dt)
    }

    /// The total energy loop: `a_T` from the total energy rate set-point (with the turn's
    /// load) and its error.
    fn thrust(&mut self, dt: f64, v: f64, ste_rate_sp: f64, cmd: &EnergyCommand) -> f64 {
        let p = &self.params;
        let e = cmd.total_rate_error;
        let base = p.thrust_trim + (ste_rate_sp + p.throttle_damping * e) / v;
        self.integrator_thrust += p.integrator_gain_throttle * e * dt / v;
        self.integrator_thrust =
            anti_windup(self.integrator_thrust, base, p.thrust_min, p.thrust_max);
        (base + self.integrator_thrust).clamp(p.thrust_min, p.thrust_max)
    }

    /// The energy balance loop: the pitch set-point from the balance rate set-point and its
    /// error.
    fn pitch(&mut self, dt: f64, v: f64, seb_rate_sp: f64, cmd: &EnergyCommand) -> f64 {
        let p = &self.params;
        let scale = 1.0 / (p.gravity * v);
        let e = cmd.balance_rate_error;
        let base = p.pitch_trim + (seb_rate_sp + p.pitch_damping * e) * scale;
        self.integrator_pitch += p.integrator_gain_pitch * e * dt * scale;
        self.integrator_pitch = anti_windup(self.integrator_pitch, base, p.pitch_min, p.pitch_max);
        (base + self.integrator_pitch).clamp(p.pitch_min, p.pitch_max)
    }

    /// The filtered airspeed, m/s (0 before the first sample).
    pub fn airspeed(&self) -> f64 {
        self.filter.map_or(0.0, |f| f.airspeed)
    }

    /// The integrators, thrust (m/s²) and pitch (rad).
    pub fn integrators(&self) -> (f64, f64) {
        (self.integrator_thrust, self.integrator_pitch)
    }
}

/// PX4's integrator limit: the integrator may not push `base + i` beyond `[lo, hi]`, but is
/// never forced to the wrong sign.
fn anti_windup(i: f64, base: f64, lo: f64, hi: f64) -> f64 {
    i.clamp((lo - base).min(0.0), (hi - base).max(0.0))
}

/// Everything the TECS baseline flies by: the loiter, the airspeed, and every loop's tuning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TecsConfig {
    /// The energy loops.
    pub tecs: TecsParams,
    /// The lateral guidance.
    pub l1: L1Params,
    /// The circle (its centre's `z` is the altitude).
    pub loiter: Loiter,
    /// Airspeed set-point, m/s.
    pub airspeed_setpoint: f64,
    /// The attitude loop.
    pub attitude: AttitudeLoop,
}

impl Default for TecsConfig {
    /// The 18 m/s, 50 m loiter of `loiter_18ms.json` (centre (60, 50, −50) m, clockwise); the
    /// attitude loop tuned here (module doc).
    fn default() -> Self {
        Self {
            tecs: TecsParams::default(),
            l1: L1Params::default(),
            loiter: Loiter {
                center: Vector3::new(60.0, 50.0, -50.0),
                radius: 50.0,
                direction: 1.0,
            },
            airspeed_setpoint: 18.0,
            attitude: AttitudeLoop {
                gain: Vector3::new(11.0, 11.0, 5.5),
                max_rate: Vector3::new(3.0, 3.0, 2.0),
            },
        }
    }
}

impl TecsConfig {
    /// Range of the airspeed set-point, m/s.
    pub const AIRSPEED: Range = 1.0..=100.0;

    /// Every part valid; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.tecs.validate()?;
        self.l1.validate()?;
        self.loiter.validate()?;
        limits::check_field(
            "airspeed_setpoint",
            self.airspeed_setpoint,
            &Self::AIRSPEED,
            "m/s",
        )?;
        self.attitude.validate()
    }
}

/// The measured state the controller reads (world NED, body to world).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavState {
    /// Position, m.
    pub position: Vector3<f64>,
    /// Velocity, m/s.
    pub velocity: Vector3<f64>,
    /// Attitude.
    pub attitude: UnitQuaternion<f64>,
}

/// What the controller reports besides its commands.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TecsDiagnostics {
    /// The energy loops' command and errors.
    pub energy: EnergyCommand,
    /// The guidance command.
    pub guidance: l1::L1Command,
    /// Heading set-point, rad.
    pub heading: f64,
    /// The closest point of the circle at the commanded altitude, m.
    pub position_ref: Vector3<f64>,
    /// The attitude set-point.
    pub attitude_ref: UnitQuaternion<f64>,
}

/// The commands of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TecsOutput {
    /// Thrust acceleration `a_T`, m/s² (the rate loop's `thrust_accel_cmd`).
    pub thrust_accel: f64,
    /// Body-rate command, rad/s (the rate loop's `angular_velocity_cmd`).
    pub angular_velocity: Vector3<f64>,
    /// Set-points and errors.
    pub diagnostics: TecsDiagnostics,
}

/// The TECS baseline: energy loops, L1 loiter guidance, attitude loop.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TecsController {
    config: TecsConfig,
    tecs: Tecs,
}

impl TecsController {
    /// A controller at rest, or the first invalid parameter by name.
    pub fn new(config: TecsConfig) -> Result<Self, ParameterError> {
        config.validate()?;
        Ok(Self {
            config,
            tecs: Tecs::new(config.tecs)?,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &TecsConfig {
        &self.config
    }

    /// One sample of period `dt` from the measured state and the pitot reading `airspeed`
    /// (along the nose: `V cos α`, corrected here by the trim angle of attack).
    pub fn step(&mut self, dt: f64, state: &NavState, airspeed: f64) -> TecsOutput {
        let c = &self.config;
        let g = c.tecs.gravity;
        let guidance = l1::loiter(&c.l1, &c.loiter, &state.position, &state.velocity, g);
        let input = EnergyInput {
            altitude: -state.position.z,
            height_rate: -state.velocity.z,
            airspeed: airspeed / c.tecs.pitch_trim.cos(),
            bank: guidance.bank,
        };
        let energy = self
            .tecs
            .step(dt, &input, -c.loiter.center.z, c.airspeed_setpoint);
        let heading = nose_heading(&state.attitude);
        let setpoint = tailsitter_attitude(heading, energy.pitch, guidance.bank);
        let v = self
            .tecs
            .filter
            .map_or(c.airspeed_setpoint, |f| f.airspeed)
            .max(1.0);
        let yaw_rate = g * guidance.bank.tan() / v;
        let feedforward = setpoint.inverse() * Vector3::new(0.0, 0.0, yaw_rate);
        let rates = c
            .attitude
            .rate_command(&state.attitude, &setpoint, &feedforward);
        TecsOutput {
            thrust_accel: energy.thrust_accel,
            angular_velocity: rates,
            diagnostics: TecsDiagnostics {
                energy,
                guidance,
                heading,
                position_ref: c.loiter.closest_point(&state.position),
                attitude_ref: setpoint,
            },
        }
    }

    /// The commands [`Self::step`] would give, without touching the controller's memory (the
    /// altitude reference, the airspeed filter, the integrators). A co-simulation master takes
    /// a sampled unit's start sample when it first reads the outputs, from the inputs' start
    /// values (ARCHITECTURE.md §4.10), not from the plant's start state: seeding the altitude
    /// reference and the airspeed filter there would have the loops chase a fictitious
    /// altitude (h = 0 for a vehicle at 50 m) for `h / climb_rate_max` seconds. The unit
    /// answers its start sample with this and seeds the memory at the first sample after it.
    pub fn preview(&self, dt: f64, state: &NavState, airspeed: f64) -> TecsOutput {
        self.clone().step(dt, state, airspeed)
    }

    /// The energy loops (their integrators, for inspection).
    pub fn energy_loops(&self) -> &Tecs {
        &self.tecs
    }
}

/// The heading of the nose (the `heading` of `tailsitter_attitude` that gives `attitude`).
fn nose_heading(attitude: &UnitQuaternion<f64>) -> f64 {
    let nose = attitude * Vector3::x();
    nose.y.atan2(nose.x)
}
