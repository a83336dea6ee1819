//! A brushless DC motor behind an ideal ESC, driving one propeller (the T-MOTOR MN5006 KV450
//! of Hong Hu, [`MotorParams::honghu`]).
//!
//! Quasi-static electrics (the winding's L/R ≈ 0.1 ms is far below the 1 ms substep), dynamic
//! mechanics:
//!
//! `V_m = u V_bat`,   `I = clamp((V_m − K_e ω) / R, I_min, I_max)`,
//! `J_r ω̇ = K_t (I − I_0 s(ω)) − Q_prop(ω, V)`,
//!
//! with `K_e = K_t` (SI), R the resistance of the whole motor circuit (winding, ESC, wiring,
//! pack), I_0 the no-load current (friction and iron losses as a constant torque `K_t I_0`,
//! faded out by `s(ω) = tanh(ω / 10 rad/s)` below ≈ 100 rpm so that a stopped rotor rests
//! instead of chattering), and `I_max` the current limit.
//!
//! **Regeneration.** With `regenerative_braking` (the default) the ESC rectifies
//! synchronously, as multirotor ESCs with active freewheeling ("damped light") do: when the
//! back-EMF exceeds the applied voltage the current reverses (`I_min = −I_max`) and brakes the
//! rotor, so the speed follows a throttle reduction as fast as it follows an increase, and a
//! windmilling propeller is held near `u V_bat / K_e`. Without it (`I_min = 0`, diode
//! freewheeling) a throttle cut leaves the rotor to the propeller's drag and, in forward
//! flight, to windmilling.
//!
//! The shaft torque `K_t (I − I_0 s(ω))` reacts on the airframe; in steady state it equals
//! the propeller torque, in a spin-up it is larger by `J_r ω̇`.

use serde::{Deserialize, Serialize};

use crate::dual::{DualScalar, clamp, tanh};
use crate::honghu;
use crate::limits;

use super::{PropulsionError, invalid};

/// Speed below which the no-load friction fades out, rad/s.
const FRICTION_FADE_SPEED: f64 = 10.0;

/// Constants of one motor, its ESC and the battery.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorParams {
    /// Torque constant K_t = back-EMF constant K_e, N·m/A (= V·s/rad; `60/(2π KV)`).
    pub torque_constant: f64,
    /// Total resistance of the motor circuit, Ω.
    pub resistance: f64,
    /// No-load current I_0, A.
    pub no_load_current: f64,
    /// Axial moment of inertia of the rotor (propeller and motor bell) J_r, kg·m².
    pub rotor_inertia: f64,
    /// Loaded battery voltage V_bat, V.
    pub supply_voltage: f64,
    /// Largest motor current magnitude, A.
    pub current_limit: f64,
    /// Whether the ESC lets the current reverse (see the module docs).
    pub regenerative_braking: bool,
}

impl MotorParams {
    /// The MN5006 KV450 on Hong Hu's 6S pack (numbers and sources in [`honghu`]): K_t =
    /// 0.02122 N·m/A, R = 0.22 Ω, I_0 = 0.9 A, J_r = 1.74e-4 kg·m², V_bat = 22.42 V, 26 A,
    /// regenerative braking.
    pub fn honghu() -> Self {
        Self {
            torque_constant: honghu::MOTOR_TORQUE_CONSTANT,
            resistance: honghu::MOTOR_RESISTANCE,
            no_load_current: honghu::MOTOR_NO_LOAD_CURRENT,
            rotor_inertia: honghu::ROTOR_INERTIA,
            supply_voltage: honghu::SUPPLY_VOLTAGE,
            current_limit: honghu::MOTOR_CURRENT_LIMIT,
            regenerative_braking: true,
        }
    }

    /// Each constant in its range of [`limits`]; the no-load current below the limit; and the
    /// electromechanical time constant `J_r R / K_t²` (the speed's time constant when the
    /// propeller is unloaded) at least [`limits::MOTOR_TIME_CONSTANT`]'s 1 ms, the
    /// Co-Simulation substep for which RK4 is stable. The error names the parameter.
    pub fn validate(&self) -> Result<(), PropulsionError> {
        let within = |field: &'static str, v: f64, range: &limits::Range, unit: &str| {
            limits::check(v, range, unit).map_err(|r| invalid(field, v.to_string(), r))
        };
        within(
            "torque_constant",
            self.torque_constant,
            &limits::MOTOR_CONSTANT,
            "N·m/A",
        )?;
        within(
            "motor_resistance",
            self.resistance,
            &limits::MOTOR_RESISTANCE,
            "Ω",
        )?;
        within(
            "no_load_current",
            self.no_load_current,
            &limits::CURRENT,
            "A",
        )?;
        within(
            "rotor_inertia",
            self.rotor_inertia,
            &limits::ROTOR_INERTIA,
            "kg·m²",
        )?;
        within(
            "supply_voltage",
            self.supply_voltage,
            &limits::SUPPLY_VOLTAGE,
            "V",
        )?;
        within(
            "current_limit",
            self.current_limit,
            &limits::CURRENT_LIMIT,
            "A",
        )?;
        if self.no_load_current >= self.current_limit {
            return Err(invalid(
                "no_load_current",
                self.no_load_current.to_string(),
                format!(
                    "must be below current_limit = {} A (the motor could not turn)",
                    self.current_limit
                ),
            ));
        }
        let tau = self.electromechanical_time_constant();
        if tau < *limits::MOTOR_TIME_CONSTANT.start() {
            return Err(invalid(
                "rotor_inertia",
                self.rotor_inertia.to_string(),
                format!(
                    "with motor_resistance = {} Ω and torque_constant = {} N·m/A the rotor's \
                     time constant J_r R / K_t² = {tau:e} s is below 1 ms, the substep for \
                     which the integration is stable",
                    self.resistance, self.torque_constant
                ),
            ));
        }
        Ok(())
    }

    /// `J_r R / K_t²`, s: the speed's time constant from the electrical damping alone.
    pub fn electromechanical_time_constant(&self) -> f64 {
        self.rotor_inertia * self.resistance / (self.torque_constant * self.torque_constant)
    }

    /// Motor current, A, at throttle `u` (clamped to [0, 1]; NaN reads as 0) and speed
    /// `omega`, rad/s.
    #[inline]
    pub fn current(&self, u: f64, omega: f64) -> f64 {
        self.current_generic(u, omega)
    }

    /// [`current`](Self::current) over any [`DualScalar`]: linear in `u` and `omega` between
    /// the clamps; a clamped throttle or current (including a NaN throttle, read as 0) has a
    /// zero derivative, at the clamp bounds themselves the derivative of the linear law.
    #[inline]
    pub fn current_generic<T: DualScalar>(&self, u: T, omega: T) -> T {
        let u = if u.re().is_nan() {
            T::zero()
        } else {
            clamp(u, 0.0, 1.0)
        };
        let i = (u * self.supply_voltage - omega * self.torque_constant) / self.resistance;
        let floor = if self.regenerative_braking {
            -self.current_limit
        } else {
            0.0
        };
        clamp(i, floor, self.current_limit)
    }

    /// Shaft torque delivered to the propeller (and reacted by the airframe), N·m:
    /// `K_t (I − I_0 s(ω))`.
    #[inline]
    pub fn shaft_torque(&self, current: f64, omega: f64) -> f64 {
        self.shaft_torque_generic(current, omega)
    }

    /// [`shaft_torque`](Self::shaft_torque) over any [`DualScalar`] (smooth).
    #[inline]
    pub fn shaft_torque_generic<T: DualScalar>(&self, current: T, omega: T) -> T {
        let friction = T::from(self.no_load_current) * tanh(omega / FRICTION_FADE_SPEED);
        (current - friction) * self.torque_constant
    }
}
