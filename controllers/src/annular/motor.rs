//! Motor speed controller (Gill & D'Andrea §3.7, eq. (69)): PI feedback plus feed-forward,
//! one loop per rotor, commanding the motor voltage `u_i`.
//!
//! ```text
//! u_i = k_{p,Ω} (Ω_i^cmd − Ω̂_i) + k_{i,Ω} ∫(Ω_i^cmd − Ω̂_i) dt + u_ff(Ω_i^cmd)              (69)
//! u_ff = K_m Ω^cmd + (R_m/K_m) Q(−v_{B^ref/I}^{B^cmd}, Ω^cmd)
//! ```
//!
//! Readings of (69), against the motor model (9) as `vtol_models::annular::motor` implements
//! it (`J_P Ω̇ = K_m (u − K_m Ω)/R_m − Q`, speeds as magnitudes):
//! * *Feedback sign.* (69) prints `k_{p,Ω}(Ω̂ − Ω^cmd)`: with positive gains that is positive
//!   feedback. We write the error as `Ω^cmd − Ω̂` with positive gains (the paper's law with
//!   `k_{p,Ω}, k_{i,Ω} < 0`).
//! * *Feed-forward.* (69) has only `(R_m/K_m) M_PQ`, the voltage that drives the load current
//!   `Q/K_m` through `R_m` (with `M_PQ` taken as the drag-torque magnitude `Q` of (33), which
//!   opposes the rotation). The steady state of (9) also needs the back-EMF `K_m Ω`, about
//!   85 % of the hover voltage; without it the integrator must build that up after every
//!   change of the set-point. We add it (`u_ff` is then the exact steady-state inverse of (9),
//!   `vtol_models::annular::motor::steady_state_voltage`); `back_emf_feedforward = false`
//!   gives (69) literally.
//! * The air velocity of `Q` is the reference one in the commanded body frame, as for the
//!   inner allocation (no wind, approximation (10)).
//!
//! The voltage is clamped to `[0, supply_voltage]` (the ESC cannot reverse, as in the plant);
//! while a rotor is clamped its integrator is frozen if integrating would push further into
//! the limit (conditional integration).

use nalgebra::{UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use vtol_models::annular::motor::{steady_state_voltage, time_constant};
use vtol_models::annular::params::AnnularParams;
use vtol_models::annular::propeller::{hover_thrust_coefficient, rotor_coefficients};

use super::{AnnularError, check_dt, check_param, check_quat, check_range, check_vec3, non_finite};
use vtol_models::limits::Range;

/// Gains of (69).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorGains {
    /// `k_{p,Ω}`, V·s/rad.
    pub kp: f64,
    /// `k_{i,Ω}`, V/rad.
    pub ki: f64,
    /// Include the back-EMF `K_m Ω^cmd` in the feed-forward (see the module notes).
    pub back_emf_feedforward: bool,
}

impl MotorGains {
    /// PI by pole–zero cancellation about the hover point of `vehicle`: the plant (9)
    /// linearised there is `Ω/u = (K_m/R_m) / (J_P s + β)`, `β = K_m²/R_m + dQ/dΩ` (time
    /// constant `J_P/β`, 37 ms for the white vehicle); `k_i/k_p = β/J_P` cancels its pole and
    /// `k_p = ω_c J_P R_m / K_m` leaves the loop `ω_c/s`: a first-order speed response of
    /// bandwidth `ω_c`.
    pub fn design(vehicle: &AnnularParams, bandwidth: f64) -> Result<Self, AnnularError> {
        check_param("bandwidth", bandwidth, true)?;
        vehicle
            .validate()
            .map_err(|e| AnnularError::Model(e.to_string()))?;
        let w_hover = (vehicle.mass * vehicle.gravity.norm()
            / (4.0 * hover_thrust_coefficient(vehicle)))
        .sqrt();
        let tau = time_constant(vehicle, w_hover, Vector3::zeros());
        let kp =
            bandwidth * vehicle.rotor_inertia * vehicle.motor_resistance / vehicle.motor_constant;
        Ok(Self {
            kp,
            ki: kp / tau,
            back_emf_feedforward: true,
        })
    }

    /// [`design`](Self::design) at 120 rad/s (speed loop ≈ 8 ms, well inside the 16 rad/s
    /// attitude loop and well below the 500 Hz sampling of the paper's fast thread; the paper
    /// gives no gains).
    pub fn for_vehicle(vehicle: &AnnularParams) -> Result<Self, AnnularError> {
        Self::design(vehicle, 120.0)
    }

    /// Range of `kp`, V·s/rad (the white vehicle's design: 0.040).
    pub const KP: Range = 0.0..=1e3;
    /// Range of `ki`, V/rad (the design: 1.07; the `annular_motor_control` unit's
    /// `kp / integral_time` with `integral_time` ≥ 1 µs).
    pub const KI: Range = 0.0..=1e9;

    /// `kp` in [`Self::KP`], `ki` in [`Self::KI`].
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("kp", self.kp, &Self::KP)?;
        check_range("ki", self.ki, &Self::KI)
    }
}

/// Inputs of one sample, per rotor (speed magnitudes, rad/s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorInputs {
    /// `Ω^cmd` from the inner allocation.
    pub speed_cmd: Vector4<f64>,
    /// Measured `Ω̂`.
    pub speed: Vector4<f64>,
    /// Air velocity relative to the body for the feed-forward torque, body axes, m/s
    /// ([`MotorInputs::air_velocity`]).
    pub air_velocity: Vector3<f64>,
}

impl MotorInputs {
    /// `−v_{B^ref/I}^{B^cmd} = −R_cmdᵀ v_ref`, the air velocity of (69) (no wind).
    pub fn air_velocity(
        velocity_ref: &Vector3<f64>,
        attitude_cmd: &UnitQuaternion<f64>,
    ) -> Result<Vector3<f64>, AnnularError> {
        check_vec3("velocity_ref", velocity_ref)?;
        check_quat("attitude_cmd", attitude_cmd)?;
        Ok(-(attitude_cmd.inverse() * velocity_ref))
    }
}

/// Output of one sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorOutput {
    /// Motor voltages `u_i^cmd`, V, in `[0, supply_voltage]`.
    pub voltage: Vector4<f64>,
    /// The feed-forward part, V.
    pub feedforward: Vector4<f64>,
    /// Rotors whose voltage was clamped.
    pub saturated: [bool; 4],
}

/// The four PI loops of (69) and their integrators.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotorController {
    /// The controller's model of the motors and propellers (feed-forward).
    vehicle: AnnularParams,
    gains: MotorGains,
    integral: Vector4<f64>,
}

impl MotorController {
    pub fn new(vehicle: AnnularParams, gains: MotorGains) -> Result<Self, AnnularError> {
        vehicle
            .validate()
            .map_err(|e| AnnularError::Model(e.to_string()))?;
        gains.validate()?;
        Ok(Self {
            vehicle,
            gains,
            integral: Vector4::zeros(),
        })
    }

    pub fn gains(&self) -> &MotorGains {
        &self.gains
    }

    /// Integrator states `∫(Ω^cmd − Ω̂) dt`, rad.
    pub fn integral(&self) -> Vector4<f64> {
        self.integral
    }

    pub fn reset(&mut self) {
        self.integral = Vector4::zeros();
    }

    /// Feed-forward voltage of one rotor at `speed_cmd` (rad/s).
    pub fn feedforward(&self, speed_cmd: f64, air_velocity: &Vector3<f64>) -> f64 {
        let p = &self.vehicle;
        if self.gains.back_emf_feedforward {
            steady_state_voltage(p, speed_cmd, *air_velocity)
        } else {
            let q = rotor_coefficients(p, *air_velocity).drag_torque(speed_cmd);
            p.motor_resistance / p.motor_constant * q
        }
    }

    /// One sample of (69), `dt` after the previous one.
    pub fn step(&mut self, dt: f64, inputs: &MotorInputs) -> Result<MotorOutput, AnnularError> {
        check_dt(dt)?;
        if !inputs.speed_cmd.iter().all(|x| x.is_finite()) {
            return Err(non_finite("speed_cmd", inputs.speed_cmd.as_slice()));
        }
        if !inputs.speed.iter().all(|x| x.is_finite()) {
            return Err(non_finite("speed", inputs.speed.as_slice()));
        }
        check_vec3("air_velocity", &inputs.air_velocity)?;
        let g = &self.gains;
        let u_max = self.vehicle.supply_voltage;
        let mut out = MotorOutput {
            voltage: Vector4::zeros(),
            feedforward: Vector4::zeros(),
            saturated: [false; 4],
        };
        // Integrators committed only if all four loops succeed.
        let mut integral = self.integral;
        for i in 0..4 {
            let e = inputs.speed_cmd[i] - inputs.speed[i];
            let ff = self.feedforward(inputs.speed_cmd[i], &inputs.air_velocity);
            let candidate = integral[i] + e * dt;
            let u = ff + g.kp * e + g.ki * candidate;
            let clamped = u.clamp(0.0, u_max);
            let saturated = clamped != u;
            // Conditional integration: no integration into the limit.
            let winding = saturated && (u - clamped) * e > 0.0;
            let u = if winding {
                ff + g.kp * e + g.ki * integral[i]
            } else {
                integral[i] = candidate;
                u
            };
            if !u.is_finite() {
                // Finite inputs that overflow (|Ω| ~ 1e200): refuse rather than clamp NaN.
                return Err(super::invalid_input(
                    "speed_cmd/speed",
                    [inputs.speed_cmd[i], inputs.speed[i]],
                    "too large: the voltage of eq. (69) overflows",
                ));
            }
            out.voltage[i] = u.clamp(0.0, u_max);
            out.feedforward[i] = ff;
            out.saturated[i] = saturated;
        }
        self.integral = integral;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use vtol_models::annular::motor::{rotor_acceleration, steady_state_speed};

    /// Closed loop: the controller at 500 Hz (zero-order hold), the plant's eq. (9) by RK4 at
    /// 0.1 ms. Returns the speeds after `t_end` and the largest speed seen.
    fn run(
        plant: &AnnularParams,
        ctrl: &mut MotorController,
        cmd: Vector4<f64>,
        air: Vector3<f64>,
        w0: Vector4<f64>,
        t_end: f64,
    ) -> (Vector4<f64>, Vector4<f64>) {
        let k = rotor_coefficients(plant, air);
        let f = |w: f64, u: f64| {
            rotor_acceleration(
                plant,
                w,
                u.clamp(0.0, plant.supply_voltage),
                k.drag_torque(w),
            )
        };
        let (dt, sub) = (0.002, 20);
        let h = dt / sub as f64;
        let mut w = w0;
        let mut peak = w0;
        for _ in 0..(t_end / dt).round() as usize {
            let u = ctrl
                .step(
                    dt,
                    &MotorInputs {
                        speed_cmd: cmd,
                        speed: w,
                        air_velocity: air,
                    },
                )
                .unwrap()
                .voltage;
            for i in 0..4 {
                for _ in 0..sub {
                    let x = w[i];
                    let k1 = f(x, u[i]);
                    let k2 = f(x + 0.5 * h * k1, u[i]);
                    let k3 = f(x + 0.5 * h * k2, u[i]);
                    let k4 = f(x + h * k3, u[i]);
                    w[i] = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                }
                peak[i] = peak[i].max(w[i]);
            }
        }
        (w, peak)
    }

    #[test]
    fn motor_pi_reaches_commanded_speed_without_steady_state_error() {
        let plant = AnnularParams::white();
        let cruise_air = Vector3::new(-2.6, 0.0, -9.66); // 10 m/s at α = 15°
        let hover = Vector4::repeat(480.0);
        let cmd = Vector4::new(560.0, 600.0, 580.0, 620.0);
        // (a) matched model, (b) mismatched controller model (R_m +30 %, c_PQ,0 +10 %),
        // (c) the literal eq. (69) without back-EMF feed-forward.
        let mut mismatched = plant.clone();
        mismatched.motor_resistance *= 1.3;
        mismatched.propeller.torque_0 *= 1.1;
        let gains = MotorGains::for_vehicle(&plant).unwrap();
        let literal = MotorGains {
            back_emf_feedforward: false,
            ..gains
        };
        for (name, model, g) in [
            ("matched", plant.clone(), gains),
            ("mismatched", mismatched, gains),
            ("literal (69)", plant.clone(), literal),
        ] {
            let mut c = MotorController::new(model, g).unwrap();
            let (w, peak) = run(&plant, &mut c, cmd, cruise_air, hover, 1.5);
            for i in 0..4 {
                assert_relative_eq!(w[i], cmd[i], max_relative = 1e-6);
                assert!(peak[i] < 1.1 * cmd[i], "{name}: overshoot {}", peak[i]);
            }
            // The integrator carries exactly the feed-forward's error.
            if name == "matched" {
                assert!(
                    c.integral().abs().max() * g.ki < 1e-3,
                    "{name}: {:?}",
                    c.integral()
                );
            }
        }
        // Speed of response: with exact feed-forward the error obeys
        // J ë + (β + K k_p) ė + K k_i e = 0, poles −β/J (27/s) and −ω_c (100/s), so the linear
        // model has covered 78 % of a step after 10 ms.
        let mut c = MotorController::new(plant.clone(), gains).unwrap();
        let (w, _) = run(&plant, &mut c, cmd, cruise_air, hover, 0.01);
        let frac = (w[1] - hover[1]) / (cmd[1] - hover[1]);
        assert!((0.7..0.9).contains(&frac), "fraction after 10 ms: {frac}");
    }

    #[test]
    fn motor_feedforward_is_the_steady_state_inverse_and_saturates_cleanly() {
        let plant = AnnularParams::white();
        let c =
            MotorController::new(plant.clone(), MotorGains::for_vehicle(&plant).unwrap()).unwrap();
        let air = Vector3::new(-1.0, 0.5, -8.0);
        let u = c.feedforward(550.0, &air);
        assert_relative_eq!(
            steady_state_speed(&plant, u, air),
            550.0,
            max_relative = 1e-10
        );

        // An unreachable command: voltage at the supply limit, integrator not wound up.
        let mut c =
            MotorController::new(plant.clone(), MotorGains::for_vehicle(&plant).unwrap()).unwrap();
        let cmd = Vector4::repeat(3000.0);
        let (w, _) = run(
            &plant,
            &mut c,
            cmd,
            Vector3::zeros(),
            Vector4::repeat(480.0),
            1.0,
        );
        let w_max = steady_state_speed(&plant, plant.supply_voltage, Vector3::zeros());
        assert_relative_eq!(w[0], w_max, max_relative = 1e-3);
        let out = c
            .step(
                0.002,
                &MotorInputs {
                    speed_cmd: cmd,
                    speed: w,
                    air_velocity: Vector3::zeros(),
                },
            )
            .unwrap();
        assert_eq!(out.saturated, [true; 4]);
        assert_eq!(out.voltage, Vector4::repeat(plant.supply_voltage));
        assert_eq!(c.integral(), Vector4::zeros());
        // Bad input is named.
        let e = c
            .step(
                0.002,
                &MotorInputs {
                    speed_cmd: Vector4::new(1.0, f64::NAN, 0.0, 0.0),
                    speed: w,
                    air_velocity: Vector3::zeros(),
                },
            )
            .unwrap_err();
        assert!(e.to_string().contains("speed_cmd"), "{e}");
        c.reset();
        assert_eq!(c.integral(), Vector4::zeros());
    }
}
