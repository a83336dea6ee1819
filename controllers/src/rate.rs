//! Low-level body-rate controller of Lu et al. (2023) §8.1 (the `rate_controller` unit,
//! ARCHITECTURE.md §5).
//!
//! Three decoupled discrete PID loops, one per body axis, compare the angular-velocity
//! command with the measurement every `sample_period` (400 Hz in the paper) and output a
//! *normalized* torque in [−1, 1], scaled to N·m by `max_torque`. The Coriolis term
//! `ω × Jω` and the aerodynamic moment are left to the integrators, as in the paper. The
//! thrust-acceleration command maps to throttle by `thr = k_T a_T`, `k_T = thr_h / 9.81`
//! (thr_h the hover throttle, 43 % for Hong Hu), i.e. a collective thrust of
//! `thr · 4 T_max`; thrust and torque are then mixed into four motor commands by
//! [`propulsion::Mixer`] ("the standard quadrotor configuration"), with its torque-priority
//! saturation strategy. The paper's notch filters against propeller vibration are not
//! modelled (the plant here has no flexible modes).
//!
//! Per axis: `u = k_p e + I + D`, `e = r − ω`, where `r = F(s) ω_cmd` is the command through
//! the prefilter `F(s) = (b s + z)/(s + z)`, `z = k_i/k_p`: a two-degree-of-freedom PID
//! (Åström & Hägglund, "Advanced PID Control" §3.4). Its command response equals that of
//! set-point weighting `k_p (b ω_cmd − ω)`, the zero the integrator puts in the command
//! response moves onto the slow closed-loop pole and a rate step does not overshoot, while
//! feedback and disturbance rejection stay those of the plain PID; unlike set-point
//! weighting, `r = ω_cmd` in steady state, so the (limited) integrator carries only the
//! disturbances. `b = 1` is the textbook PID;
//! `D` is the derivative *of the measurement* (no kick on command steps) through a first-order
//! filter `k_d s / (T_f s + 1)`, discretised by backward Euler;
//! `I` integrates `k_i e` by forward Euler, clamped to `±integrator_limit` and frozen while the
//! axis is saturated (controller clamp or mixer scaling) in the direction of the error
//! (conditional integration: no wind-up, no long overshoot after saturation).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vtol_models::honghu;
use vtol_models::limits::{self, Range};
use vtol_models::propulsion::{self, MixResult, Mixer, PropulsionError, PropulsionParams};
use vtol_models::tailsitter_aero::TailsitterAero;
use vtol_models::trim;

/// A parameter that failed [`RateParams::validate`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RateError {
    #[error("invalid rate-controller parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
    #[error("rate-controller propulsion model: {0}")]
    Propulsion(#[from] PropulsionError),
}

fn invalid(field: &'static str, value: String, reason: impl Into<String>) -> RateError {
    RateError::InvalidParameter {
        field,
        value,
        reason: reason.into(),
    }
}

/// Gains and limits of the rate loop. Gains act on rad/s and produce normalized torque.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateParams {
    /// Sample period h, s (1/400 nominal, 1/1000 ideal; ARCHITECTURE.md §10).
    pub sample_period: f64,
    /// Proportional gains per body axis (x, y, z), 1/(rad/s).
    pub kp: [f64; 3],
    /// Integral gains, 1/rad.
    pub ki: [f64; 3],
    /// Derivative gains, s²/rad (normalized torque per rad/s²).
    pub kd: [f64; 3],
    /// Command weights b of the prefilter `(b s + z)/(s + z)`, z = k_i/k_p (1 = plain PID).
    pub setpoint_weight: [f64; 3],
    /// Time constant T_f of the derivative filter, s (0: unfiltered difference).
    pub d_filter: f64,
    /// Bound on each integrator, normalized torque (PX4's `MC_*R_INT_LIM` default 0.3).
    pub integrator_limit: [f64; 3],
    /// Torque per unit normalized torque, N·m, per axis.
    pub max_torque: [f64; 3],
    /// Throttle at hover, thr_h (`k_T = thr_h / 9.81`).
    pub hover_throttle: f64,
    /// The controller's model of the propulsion, used for mixing.
    pub propulsion: PropulsionParams,
    /// Airspeed schedule of the airframe's own rate-induced moments (off in the hover band).
    pub airspeed: AirspeedSchedule,
}

/// Bound on α̂, rad: beyond it the linear airframe model is no longer meaningful.
const MAX_ALPHA_ESTIMATE: f64 = 0.5;

/// Number of airspeed breakpoints of an [`AirspeedSchedule`].
pub const SCHEDULE_POINTS: usize = 5;

/// Airspeed scheduling of the rate loop by the airframe's rate-induced aerodynamic moments.
///
/// # Why not PX4's `(V_trim/V)²`
/// PX4's fixed-wing rate controller multiplies its gains by `(V_trim/V)²` (feedback) and
/// `V_trim/V` (feed-forward) (`src/modules/fw_rate_control/FixedwingRateControl.cpp`,
/// `FW_ARSP_SCALE_EN`, "enable for planes (aerodynamic surfaces)"): the torque of a control
/// surface grows with the dynamic pressure, so the loop gain is held by dividing it out. Here
/// the torques come from rotor thrust differences (pitch about `y_b`, yaw about `z_b`) and
/// rotor drag torques (roll about `x_b`), which do not scale with dynamic pressure: the
/// control effectiveness `max_torque / J` is the same at every airspeed, and dividing the gains
/// by `(V/V_trim)²` would halve the hover loop gain at 1.4 V_trim. What does change is the
/// *plant*: the airframe opposes its own rotation with moments that grow with airspeed,
///
/// `ΔM_x = −c_x p`, `ΔM_y = −c_y q − k_y Δα`, `ΔM_z = −c_z r`,
///
/// the rate damping `c = ½ρVS (b²/2 |C_lp|, c̄²/2 |C_mq|, b²/2 |C_nr|)` (∝ V) and the pitch
/// stiffness `k_y = −∂M_y/∂α = q̄ S c̄ |C_mα|` (∝ V²), where the angle of attack follows a
/// pitch rotation as in the short-period approximation, `Δα̇ = q − Z_α Δα`,
/// `Z_α = (∂L/∂α + T cos α)/(m V)` (∝ V; the flight path turns with the lift). For Hong Hu
/// at the 18 m/s trim: c = (0.43, 0.0095, 0.034) N·m·s, k_y = 0.79 N·m/rad, Z_α = 1.8 1/s;
/// per unit inertia the roll damping (4.9 1/s) and the pitch spring (23 1/s²) are of the
/// order of the 20 rad/s crossover, and the hover-tuned loop answers a rate step at 20 m/s
/// with a slow tail (89 % after 1 s instead of a 5 % overshoot).
///
/// # The scaling
/// The loop adds back what the airframe takes away, estimated from the measured rate:
/// `u += (c ω + (0, k_y α̂, 0)) / max_torque`, `α̂` integrating `α̂̇ = q − Z_α α̂` (exact
/// discretisation, bounded to ±0.5 rad and reset in the hover band). With the model exact the
/// closed loop then sees the hover plant `max_torque / (J s)` at every airspeed, so it keeps
/// the hover design's poles and overshoot: on the measurement path the proportional gain drops
/// by `c/max_torque` (the airframe supplies that damping) and an integral-like term drops by
/// the stiffness, while the command path is untouched. `c`, `k_y`, `Z_α` are tabulated at the
/// trims of `vtol_models::trim::level_flight` and interpolated linearly in the airspeed
/// (clamped to the table's range), so the change of the trim angle of attack (80° at 6 m/s,
/// 48° at 12 m/s, 13° at 18 m/s) is kept.
///
/// Sideslip stiffness (weathercock `C_nβ`, dihedral `C_lβ`) is *not* compensated: the
/// sideslip of a rate about `z_b` depends on whether the lift turns the flight path (in a
/// coordinated turn it does and β stays 0), which the measured rate alone cannot tell. Its
/// restoring moment is left to the integrators, as in hover.
///
/// # Off by default
/// [`RateParams::honghu`] tabulates the Hong Hu derivatives with `blend = 0`. The α̂ model
/// holds for perturbations about a trim; in the closed MPC flights the reference itself pitches
/// for seconds (the transition) and α̂ integrates that rate although the trim α barely moves,
/// and with the compensation on the 20 m/s level flight diverged in pitch (measured through
/// the FMUs); with the damping alone (`pitch_stiffness` = 0) the flights were unchanged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AirspeedSchedule {
    /// Weight of the compensation, 0..1 (0: the hover loop at every airspeed).
    pub blend: f64,
    /// Hover band, m/s: at and below it the loop is exactly the hover loop (Lu et al.'s PIDs).
    pub airspeed_min: f64,
    /// Breakpoints, m/s, strictly increasing.
    pub breakpoints: [f64; SCHEDULE_POINTS],
    /// Rate damping `c` per axis at each breakpoint, N·m per rad/s.
    pub damping: [[f64; 3]; SCHEDULE_POINTS],
    /// Pitch stiffness `k_y = −∂M_y/∂α` at each breakpoint, N·m/rad.
    pub pitch_stiffness: [f64; SCHEDULE_POINTS],
    /// Rate `Z_α` at which the angle of attack returns after a pitch rotation, 1/s.
    pub alpha_washout: [f64; SCHEDULE_POINTS],
}

/// Airframe derivatives at one airspeed, interpolated from an [`AirspeedSchedule`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirframeDerivatives {
    pub damping: [f64; 3],
    pub pitch_stiffness: f64,
    pub alpha_washout: f64,
}

impl AirspeedSchedule {
    /// Default breakpoints, m/s: hover and the level trims of Lu et al. Fig. 16's range.
    pub const BREAKPOINTS: [f64; SCHEDULE_POINTS] = [0.0, 6.0, 12.0, 18.0, 24.0];
    /// Default hover band, m/s: below it the flatness reference treats the vehicle as hovering
    /// (its `v_min` is 0.5 m/s) and the rotor-induced flow dominates the free stream.
    pub const HOVER_BAND: f64 = 1.0;

    /// Off: the hover loop at every airspeed.
    pub fn off() -> Self {
        Self {
            blend: 0.0,
            airspeed_min: Self::HOVER_BAND,
            breakpoints: Self::BREAKPOINTS,
            damping: [[0.0; 3]; SCHEDULE_POINTS],
            pitch_stiffness: [0.0; SCHEDULE_POINTS],
            alpha_washout: [0.0; SCHEDULE_POINTS],
        }
    }

    /// The derivatives of `aero` at the level trims of [`Self::BREAKPOINTS`] (hover at 0):
    /// damping from the damping derivatives, `k_y` by a central difference of the pitching
    /// moment in α at the trim, `Z_α` from the lift slope there and the trim thrust.
    pub fn from_aero(aero: &TailsitterAero, mass: f64) -> Self {
        let mut s = Self {
            blend: 1.0,
            ..Self::off()
        };
        let g = Vector3::new(0.0, 0.0, honghu::GRAVITY);
        for (k, &v) in Self::BREAKPOINTS.iter().enumerate() {
            let Ok(t) = trim::level_flight(aero, mass, &g, v, 0.0) else {
                continue; // V = 0 (hover: no airframe moments) or no trim: nothing to add
            };
            let p = &aero.params;
            let damp = 0.5 * p.air_density * v * p.wing_area;
            s.damping[k] = [
                -damp * 0.5 * p.span * p.span * p.roll_damping,
                -damp * 0.5 * p.mean_chord * p.mean_chord * p.pitch_damping,
                -damp * 0.5 * p.span * p.span * p.yaw_damping,
            ];
            let qs = 0.5 * p.air_density * v * v * p.wing_area;
            let e = 1e-4;
            let coeff = |a: f64| aero.table.coefficients(a, 0.0);
            let (hi, lo) = (coeff(t.angle_of_attack + e), coeff(t.angle_of_attack - e));
            if t.angle_of_attack > honghu::STALL_ANGLE {
                continue; // thrust-borne: Δα̇ = q − Z_α Δα does not describe the flow
            }
            s.pitch_stiffness[k] = -qs * p.mean_chord * (hi.pitch - lo.pitch) / (2.0 * e);
            let lift_slope = qs * (hi.lift - lo.lift) / (2.0 * e);
            s.alpha_washout[k] =
                ((lift_slope + t.thrust * t.angle_of_attack.cos()) / (mass * v)).max(0.0);
        }
        s
    }

    /// The derivatives at `airspeed` (linear in the airspeed between breakpoints, held beyond
    /// the ends), times `blend`; zero in the hover band.
    pub fn at(&self, airspeed: f64) -> AirframeDerivatives {
        let zero = AirframeDerivatives {
            damping: [0.0; 3],
            pitch_stiffness: 0.0,
            alpha_washout: 0.0,
        };
        if airspeed.is_nan() || airspeed <= self.airspeed_min || self.blend == 0.0 {
            return zero;
        }
        let b = &self.breakpoints;
        let v = airspeed.clamp(b[0], b[SCHEDULE_POINTS - 1]);
        let j = (1..SCHEDULE_POINTS)
            .find(|&j| v <= b[j])
            .unwrap_or(SCHEDULE_POINTS - 1);
        let w = (v - b[j - 1]) / (b[j] - b[j - 1]);
        let lerp = |a: f64, c: f64| a + w * (c - a);
        AirframeDerivatives {
            damping: std::array::from_fn(|i| {
                self.blend * lerp(self.damping[j - 1][i], self.damping[j][i])
            }),
            pitch_stiffness: self.blend
                * lerp(self.pitch_stiffness[j - 1], self.pitch_stiffness[j]),
            alpha_washout: lerp(self.alpha_washout[j - 1], self.alpha_washout[j]),
        }
    }
}

/// Rate-loop crossover the default gains are designed for, rad/s: well below the 400 Hz
/// Nyquist rate, and a fast inner loop for the MPC at 100 Hz.
pub const CROSSOVER_BANDWIDTH: f64 = 20.0;

impl RateParams {
    /// Hong Hu at 400 Hz, gains from [`RateParams::design`] for 20 rad/s with the 30 ms motor
    /// lag and `honghu::inertia()`; `max_torque` is the torque authority at hover thrust,
    /// `(c, z, y)·m g` = (0.506, 4.00, 5.18) N·m ([`propulsion::torque_authority`]).
    pub fn honghu() -> Self {
        let prop = PropulsionParams::honghu();
        let authority = propulsion::torque_authority(&prop, honghu::MASS * honghu::GRAVITY);
        let j = honghu::inertia().diagonal();
        // Tabulated but off by default (blend 0): in the closed MPC flights the α̂ estimate
        // integrates the reference's own steady pitch rates (transition, turns), which do not
        // change α, and the 20 m/s level flight diverges with it on.
        let schedule = AirspeedSchedule {
            blend: 0.0,
            ..AirspeedSchedule::from_aero(&TailsitterAero::honghu(), honghu::MASS)
        };
        Self {
            airspeed: schedule,
            ..Self::design(
                CROSSOVER_BANDWIDTH,
                honghu::MOTOR_TIME_CONSTANT,
                &[j.x, j.y, j.z],
                &[authority.x, authority.y, authority.z],
                prop,
            )
        }
    }

    /// The "ideal" profile (ARCHITECTURE.md §10): 1 kHz, gains designed for the 5 ms motor lag.
    pub fn honghu_ideal() -> Self {
        let nominal = Self::honghu();
        let j = honghu::inertia().diagonal();
        Self {
            sample_period: honghu::RATE_LOOP_PERIOD_IDEAL,
            airspeed: nominal.airspeed,
            ..Self::design(
                CROSSOVER_BANDWIDTH,
                honghu::MOTOR_TIME_CONSTANT_IDEAL,
                &[j.x, j.y, j.z],
                &nominal.max_torque,
                nominal.propulsion,
            )
        }
    }

    /// Loop shaping per axis for the plant `β / (s (τ_m s + 1))`, `β = max_torque / J`
    /// (normalized torque → angular acceleration, motor lag τ_m):
    /// `k_p = ω_c / β` puts the crossover at ω_c once `k_d = τ_m k_p` has cancelled the motor
    /// pole (the PD zero at 1/τ_m); `k_i = k_p ω_c / 8` puts the PI zero z = ω_c/8 well below
    /// the crossover (≈ 7° of phase), and `T_f = 1/(10 ω_c)` keeps the derivative filter's lag
    /// at the crossover to ≈ 6°: phase margin ≈ 75°. The loop is then `ω_c (s + z)/s²`, with
    /// closed-loop poles `s² + ω_c s + ω_c z = 0` (−2.9 and −17.1 rad/s at ω_c = 20); the
    /// command weight `b = z / |p_slow|` = 0.854 cancels the slow pole in the command
    /// response, which becomes first order, `b ω_c / (s + b ω_c)` (17 rad/s, 10–90 % in
    /// 0.13 s; 0.135 s and 4.6 % overshoot measured with sampling and filter lags).
    ///
    /// Roll (x, about the thrust axis) is PI only, `k_d = 0`: its authority is the rotor drag
    /// torque, 11–20× less than yaw and pitch per unit inertia, so its `k_p` is 11–20× theirs
    /// and a derivative term would multiply the gyro noise on the motors several-fold; PX4
    /// leaves the D gain of a quadrotor's drag-torque axis (its yaw) at 0 for the same reason.
    /// Its crossover drops to ≈ 17 rad/s with ≈ 53° phase margin (small steps overshoot 7 %).
    /// All axes: 400 Hz, hover throttle 0.43, integrators limited to ±0.3.
    pub fn design(
        bandwidth: f64,
        motor_time_constant: f64,
        inertia: &[f64; 3],
        max_torque: &[f64; 3],
        propulsion: PropulsionParams,
    ) -> Self {
        let kp: [f64; 3] = std::array::from_fn(|i| bandwidth * inertia[i] / max_torque[i]);
        let z = bandwidth / 8.0;
        let slow_pole = 0.5 * (bandwidth - (bandwidth * bandwidth - 4.0 * bandwidth * z).sqrt());
        Self {
            sample_period: honghu::RATE_LOOP_PERIOD,
            kp,
            ki: kp.map(|k| k * bandwidth / 8.0),
            kd: [
                0.0,
                kp[1] * motor_time_constant,
                kp[2] * motor_time_constant,
            ],
            setpoint_weight: [z / slow_pole; 3],
            d_filter: 0.1 / bandwidth,
            integrator_limit: [0.3; 3],
            max_torque: *max_torque,
            hover_throttle: honghu::HOVER_THROTTLE,
            propulsion,
            airspeed: AirspeedSchedule::off(),
        }
    }

    /// `k_T = thr_h / 9.81`, throttle per m/s² of thrust acceleration (Lu et al. §8.1).
    pub fn throttle_per_accel(&self) -> f64 {
        self.hover_throttle / honghu::GRAVITY
    }

    /// Range of `kp`, normalized torque per rad/s (Hong Hu: 0.17–3.5).
    pub const KP: Range = 0.0..=1e3;
    /// Range of `ki`, normalized torque per rad (Hong Hu: 0.43–8.8).
    pub const KI: Range = 0.0..=1e4;
    /// Range of `kd`, normalized torque per rad/s² (Hong Hu: ≤ 0.01).
    pub const KD: Range = 0.0..=100.0;
    /// Range of the command weight b of `(b s + z)/(s + z)` (1 = plain PID; Hong Hu 0.854).
    pub const SETPOINT_WEIGHT: Range = 0.0..=10.0;
    /// Range of the derivative filter time constant, s (0 = unfiltered).
    pub const D_FILTER: Range = 0.0..=10.0;
    /// Range of each integrator bound, normalized torque (the torque itself is clamped to ±1).
    pub const INTEGRATOR_LIMIT: Range = 0.0..=10.0;
    /// Range of the torque per unit normalized torque, N·m (> 0: the mixer divides by it).
    pub const MAX_TORQUE: Range = 1e-6..=1e4;
    /// Range of the hover throttle thr_h (> 0: k_T = thr_h / 9.81 maps a_T to throttle).
    pub const HOVER_THROTTLE: Range = 1e-3..=1.0;

    /// Checks every field against its range ([`limits::SAMPLE_PERIOD`] and the associated
    /// constants); the error names it. The propulsion model must be valid too.
    pub fn validate(&self) -> Result<(), RateError> {
        let check = |field: &'static str, v: f64, range: &Range, unit: &str| {
            limits::check(v, range, unit).map_err(|r| invalid(field, v.to_string(), r))
        };
        check(
            "sample_period",
            self.sample_period,
            &limits::SAMPLE_PERIOD,
            "s",
        )?;
        for (field, arr, range, unit) in [
            ("kp", &self.kp, &Self::KP, "1/(rad/s)"),
            ("ki", &self.ki, &Self::KI, "1/rad"),
            ("kd", &self.kd, &Self::KD, "s²/rad"),
            (
                "setpoint_weight",
                &self.setpoint_weight,
                &Self::SETPOINT_WEIGHT,
                "",
            ),
            (
                "integrator_limit",
                &self.integrator_limit,
                &Self::INTEGRATOR_LIMIT,
                "normalized",
            ),
            ("max_torque", &self.max_torque, &Self::MAX_TORQUE, "N·m"),
        ] {
            for &v in arr {
                limits::check(v, range, unit)
                    .map_err(|r| invalid(field, format!("{arr:?}"), format!("every entry {r}")))?;
            }
        }
        check("d_filter", self.d_filter, &Self::D_FILTER, "s")?;
        check(
            "hover_throttle",
            self.hover_throttle,
            &Self::HOVER_THROTTLE,
            "",
        )?;
        self.propulsion.validate()?;
        self.airspeed.validate()
    }
}

impl AirspeedSchedule {
    /// Range of `blend` (0 = off, 1 = the full airframe model).
    pub const BLEND: Range = 0.0..=1.0;
    /// Range of the breakpoints and of `airspeed_min`, m/s.
    pub const AIRSPEED: Range = 0.0..=1e4;
    /// Range of the tabulated damping (N·m·s/rad), stiffness (N·m/rad) and washout (1/s).
    pub const DERIVATIVE: Range = 0.0..=1e4;

    /// Checks every field against its range and the breakpoints for strict increase; the
    /// error names the field.
    pub fn validate(&self) -> Result<(), RateError> {
        let check = |field: &'static str, v: f64, range: &Range| {
            limits::check(v, range, "").map_err(|r| invalid(field, v.to_string(), r))
        };
        check("airspeed_blend", self.blend, &Self::BLEND)?;
        check("airspeed_min", self.airspeed_min, &Self::AIRSPEED)?;
        for &v in &self.breakpoints {
            check("schedule_airspeed", v, &Self::AIRSPEED)?;
        }
        if self.breakpoints.windows(2).any(|w| w[1] <= w[0]) {
            return Err(invalid(
                "schedule_airspeed",
                format!("{:?}", self.breakpoints),
                "the breakpoints must increase strictly",
            ));
        }
        for &v in self.damping.iter().flatten() {
            check("aero_damping", v, &Self::DERIVATIVE)?;
        }
        for &v in &self.pitch_stiffness {
            check("pitch_stiffness", v, &Self::DERIVATIVE)?;
        }
        for &v in &self.alpha_washout {
            check("alpha_washout", v, &Self::DERIVATIVE)?;
        }
        Ok(())
    }
}

/// What one controller update produces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateOutput {
    /// Throttle commands of the four motors, in [0, 1].
    pub motor_command: [f64; 4],
    /// Torque requested from the mixer, N·m (normalized torque × `max_torque`).
    pub torque_cmd: Vector3<f64>,
    /// True if the normalized torque was clamped or the mixer could not meet the request.
    pub saturated: bool,
    /// True if an input was NaN or infinite: the output is then the previous one, held, and
    /// the controller state is untouched.
    pub input_invalid: bool,
}

/// Controller memory, serializable for FMU state save/restore.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateState {
    /// Integrator values, normalized torque.
    pub integral: [f64; 3],
    /// Low-passed command `z/(s + z) ω_cmd` of the prefilter, rad/s.
    pub filtered_command: [f64; 3],
    /// Filtered derivative term, normalized torque.
    pub derivative: [f64; 3],
    /// Previous valid measurement, rad/s (`None` before the first sample).
    pub previous_measurement: Option<[f64; 3]>,
    /// Estimated change of the angle of attack by the pitch rotation, α̂ of
    /// [`AirspeedSchedule`], rad (0 in the hover band).
    #[serde(default)]
    pub alpha_estimate: f64,
    /// Last output, held on invalid input.
    pub last_output: RateOutput,
}

impl Default for RateState {
    /// Zero integrators, no previous sample, motors off.
    fn default() -> Self {
        Self {
            integral: [0.0; 3],
            filtered_command: [0.0; 3],
            derivative: [0.0; 3],
            previous_measurement: None,
            alpha_estimate: 0.0,
            last_output: RateOutput {
                motor_command: [0.0; 4],
                torque_cmd: Vector3::zeros(),
                saturated: false,
                input_invalid: false,
            },
        }
    }
}

/// The rate controller: parameters, precomputed mixer and state (serializable, so an FMU can
/// save and restore it whole).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RateController {
    params: RateParams,
    mixer: Mixer,
    /// Prefilter pole factor `1 − e^{−z h}` per axis (exact discretisation of `z/(s + z)`).
    prefilter: [f64; 3],
    /// Collective thrust at full throttle of all four rotors, N.
    full_thrust: f64,
    /// Memory between samples; public so FMUs can save and restore it.
    pub state: RateState,
}

impl RateController {
    /// Validates the parameters and starts from [`RateState::default`].
    pub fn new(params: RateParams) -> Result<Self, RateError> {
        params.validate()?;
        let h = params.sample_period;
        let prefilter = std::array::from_fn(|i| {
            let z = if params.kp[i] > 0.0 {
                params.ki[i] / params.kp[i]
            } else {
                0.0
            };
            1.0 - (-z * h).exp()
        });
        Ok(Self {
            prefilter,
            mixer: Mixer::new(&params.propulsion),
            full_thrust: 4.0 * propulsion::max_rotor_thrust(&params.propulsion),
            params,
            state: RateState::default(),
        })
    }

    pub fn params(&self) -> &RateParams {
        &self.params
    }

    /// Back to the initial state (integrators and filters zeroed, motors off).
    pub fn reset(&mut self) {
        self.state = RateState::default();
    }

    /// One sample: body-rate command (rad/s), thrust-acceleration command `a_T` (m/s²) and
    /// measured body rate (rad/s) → motor commands. Call once per `sample_period`.
    pub fn update(
        &mut self,
        omega_cmd: &Vector3<f64>,
        thrust_accel_cmd: f64,
        omega_meas: &Vector3<f64>,
    ) -> RateOutput {
        self.update_at_airspeed(omega_cmd, thrust_accel_cmd, omega_meas, 0.0)
    }

    /// [`update`](Self::update) at the measured airspeed `airspeed` (m/s).
    pub fn update_at_airspeed(
        &mut self,
        omega_cmd: &Vector3<f64>,
        thrust_accel_cmd: f64,
        omega_meas: &Vector3<f64>,
        airspeed: f64,
    ) -> RateOutput {
        let finite = omega_cmd
            .iter()
            .chain(omega_meas.iter())
            .all(|x| x.is_finite())
            && thrust_accel_cmd.is_finite()
            && airspeed.is_finite();
        if !finite {
            return RateOutput {
                input_invalid: true,
                ..self.state.last_output
            };
        }
        let p = &self.params;
        let h = p.sample_period;
        let s = &mut self.state;
        let first = s.previous_measurement.is_none();
        let prev = s
            .previous_measurement
            .unwrap_or([omega_meas.x, omega_meas.y, omega_meas.z]);

        let mut u = [0.0; 3];
        let mut e = [0.0; 3];
        for i in 0..3 {
            // Prefilter: r = b ω_cmd + (1 − b) x, x the low-passed command, started at the
            // measured rate (a command that differs from it at start is then a step).
            if first {
                s.filtered_command[i] = omega_meas[i];
            }
            let b = p.setpoint_weight[i];
            let r = b * omega_cmd[i] + (1.0 - b) * s.filtered_command[i];
            s.filtered_command[i] += self.prefilter[i] * (omega_cmd[i] - s.filtered_command[i]);
            e[i] = r - omega_meas[i];
            // Backward Euler of k_d s / (T_f s + 1) on −ω.
            s.derivative[i] = (p.d_filter * s.derivative[i] - p.kd[i] * (omega_meas[i] - prev[i]))
                / (p.d_filter + h);
            u[i] = p.kp[i] * e[i] + s.integral[i] + s.derivative[i];
        }
        // The airframe's rate-induced moments, added back (AirspeedSchedule).
        let air = p.airspeed.at(airspeed);
        if air.pitch_stiffness > 0.0 {
            let decay = (-air.alpha_washout * h).exp();
            let gain = if air.alpha_washout > 0.0 {
                (1.0 - decay) / air.alpha_washout
            } else {
                h
            };
            s.alpha_estimate = (decay * s.alpha_estimate + gain * omega_meas.y)
                .clamp(-MAX_ALPHA_ESTIMATE, MAX_ALPHA_ESTIMATE);
        } else {
            s.alpha_estimate = 0.0;
        }
        for i in 0..3 {
            let stiffness = if i == 1 {
                air.pitch_stiffness * s.alpha_estimate
            } else {
                0.0
            };
            u[i] += (air.damping[i] * omega_meas[i] + stiffness) / p.max_torque[i];
        }
        let u_sat = u.map(|v| v.clamp(-1.0, 1.0));
        let torque_cmd = Vector3::from_fn(|i, _| u_sat[i] * p.max_torque[i]);

        let throttle = p.throttle_per_accel() * thrust_accel_cmd;
        let mixed: MixResult = self
            .mixer
            .mix_detailed(throttle * self.full_thrust, &torque_cmd);
        let axis_scale = [
            mixed.roll_scale,
            mixed.pitch_yaw_scale,
            mixed.pitch_yaw_scale,
        ];

        // Conditional integration: hold an integrator whose axis is saturated and whose error
        // would push further into the saturation.
        let mut saturated = mixed.saturated;
        for i in 0..3 {
            let clamped = u[i].abs() > 1.0;
            let mixer_limited = axis_scale[i] < 1.0 && torque_cmd[i] != 0.0;
            saturated |= clamped;
            let winding = (clamped || mixer_limited) && e[i] * u[i] > 0.0;
            if !winding {
                s.integral[i] = (s.integral[i] + p.ki[i] * h * e[i])
                    .clamp(-p.integrator_limit[i], p.integrator_limit[i]);
            }
        }
        s.previous_measurement = Some([omega_meas.x, omega_meas.y, omega_meas.z]);
        let out = RateOutput {
            motor_command: mixed.command,
            torque_cmd,
            saturated,
            input_invalid: false,
        };
        s.last_output = out;
        out
    }
}
