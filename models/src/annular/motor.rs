//! Motor electrical dynamics eq. (9): a DC motor model of the brushless motor and ESC, driven
//! by the motor voltage `u_i` (the paper's input, also what its motor controller eq. (69)
//! commands), loaded by the propeller's drag torque.
//!
//! Eq. (9) prints `(J_P ω̇_{P_i/B})_2 = (u_i − K_m Ω_i)/R_m + M_PQ`; the first term is the
//! motor *current*, A, not a torque. The torque is the current times the torque constant,
//! `K_m (u_i − K_m Ω_i)/R_m` (for a DC machine the torque constant in N·m/A equals the
//! back-EMF constant in V·s/rad, so one `K_m` serves both). This is also what the
//! feed-forward of eq. (69), `(R_m/K_m) M_PQ`, presumes: the voltage that drives the current
//! `M_PQ/K_m` through `R_m`. In the speed-magnitude convention of `propeller.rs`
//! (`Ω_i = s_i w_i`, `u_i` → `s_i u_i`, `M_PQ = −s_i Q`) eq. (9) becomes
//!
//! `J_P ẇ_i = K_m (u_i − K_m w_i)/R_m − Q_i`,
//!
//! with approximation (10) for the air velocity that sets `Q_i`. As in the paper the rotor's
//! share of the body's angular acceleration about `k_B` (`J_P ω̇_{B,z}`) is not in (9).
//! The ESC's complementary PWM (SimonK, Table 1) also brakes, so the current may be negative
//! when the back-EMF exceeds `u_i`.

use nalgebra::Vector3;

use super::params::AnnularParams;
use super::propeller::rotor_coefficients;
use crate::dual::DualScalar;

/// Motor current `(u − K_m w)/R_m`, A, at speed `rotor_speed` (rad/s) and voltage `voltage` (V).
pub fn motor_current(p: &AnnularParams, rotor_speed: f64, voltage: f64) -> f64 {
    motor_current_generic(p, rotor_speed, voltage)
}

/// [`motor_current`] over any [`DualScalar`] (linear).
pub fn motor_current_generic<T: DualScalar>(p: &AnnularParams, rotor_speed: T, voltage: T) -> T {
    (voltage - rotor_speed * p.motor_constant) / p.motor_resistance
}

/// Motor torque `K_m (u − K_m w)/R_m`, N·m, on the rotor in its spin direction.
pub fn motor_torque(p: &AnnularParams, rotor_speed: f64, voltage: f64) -> f64 {
    motor_current_generic(p, rotor_speed, voltage) * p.motor_constant
}

/// Rotor acceleration eq. (9), rad/s²: `(K_m (u − K_m w)/R_m − load_torque) / J_P`, where
/// `load_torque` is the aerodynamic drag torque opposing the rotation (N·m,
/// `RotorLoads::drag_torque`) and `voltage` the motor voltage `u_i` (V, as applied: the plant
/// in `dynamics.rs` clamps it to `[0, supply_voltage]`).
pub fn rotor_acceleration(
    p: &AnnularParams,
    rotor_speed: f64,
    voltage: f64,
    load_torque: f64,
) -> f64 {
    rotor_acceleration_generic(p, rotor_speed, voltage, load_torque)
}

/// [`rotor_acceleration`] over any [`DualScalar`] (Gill & D'Andrea 2020, eq. (9); linear).
pub fn rotor_acceleration_generic<T: DualScalar>(
    p: &AnnularParams,
    rotor_speed: T,
    voltage: T,
    load_torque: T,
) -> T {
    (motor_current_generic(p, rotor_speed, voltage) * p.motor_constant - load_torque)
        / p.rotor_inertia
}

/// The speed at which eq. (9) is in equilibrium, rad/s: the torque balance
/// `K_m (u − K_m w)/R_m = Q(w)` with the propeller drag torque of eq. (33) in the air
/// velocity `air_velocity` (relative to the rotor, body axes). `Q` is quadratic in `w`, so
/// the balance is `k_{τ,0} w² + (k_{τ,λc} + K_m²/R_m) w + (k_{τ,λc²} + k_{τ,μ²} − K_m u/R_m) = 0`;
/// the larger root is the stable one (there `ẇ` decreases with `w`). Returns 0 if there is no
/// equilibrium at `w ≥ 0` (the voltage cannot turn the rotor against the air). With Table 3
/// the constant drag terms are ≤ 0, so every `u ≥ 0` has one.
pub fn steady_state_speed(p: &AnnularParams, voltage: f64, air_velocity: Vector3<f64>) -> f64 {
    let k = rotor_coefficients(p, air_velocity);
    let km = p.motor_constant;
    let a = k.k_q0;
    let b = k.k_q_lambda + km * km / p.motor_resistance;
    let c = k.k_q_lambda2 + k.k_q_mu2 - km * voltage / p.motor_resistance;
    let disc = b * b - 4.0 * a * c;
    // NaN-safe: also rejects NaN discriminant or coefficient.
    if disc.is_nan() || disc < 0.0 || a.is_nan() || a <= 0.0 {
        return 0.0;
    }
    let sq = disc.sqrt();
    // Larger root without cancellation.
    let w = if b >= 0.0 {
        -2.0 * c / (b + sq)
    } else {
        (-b + sq) / (2.0 * a)
    };
    if w.is_finite() { w.max(0.0) } else { 0.0 }
}

/// The motor voltage that holds `rotor_speed` in equilibrium, V:
/// `u = K_m w + R_m Q(w)/K_m` (back-EMF plus the resistive drop of the load current).
pub fn steady_state_voltage(
    p: &AnnularParams,
    rotor_speed: f64,
    air_velocity: Vector3<f64>,
) -> f64 {
    let q = rotor_coefficients(p, air_velocity).drag_torque(rotor_speed);
    p.motor_constant * rotor_speed + p.motor_resistance * q / p.motor_constant
}

/// Time constant of the rotor speed linearised about `rotor_speed` at constant voltage, s:
/// `τ = J_P / (K_m²/R_m + dQ/dw)`.
///
/// For the white vehicle at hover (w = 480 rad/s, V = 0): `K_m²/R_m` = 3.10e-4 and
/// `dQ/dw = 2 k_{τ,0} w` = 0.97e-4 N·m·s/rad, so τ = 1.5e-5 / 4.07e-4 = 37 ms: the electrical
/// (back-EMF) damping dominates the aerodynamic one, and the figure sits in the 20–50 ms
/// range of 8 in multirotor props.
pub fn time_constant(p: &AnnularParams, rotor_speed: f64, air_velocity: Vector3<f64>) -> f64 {
    let k = rotor_coefficients(p, air_velocity);
    let km = p.motor_constant;
    p.rotor_inertia / (km * km / p.motor_resistance + k.drag_torque_slope(rotor_speed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::annular::propeller::hover_thrust_coefficient;
    use approx::assert_relative_eq;

    fn hover_speed(p: &AnnularParams) -> f64 {
        (p.mass * 9.81 / (4.0 * hover_thrust_coefficient(p))).sqrt()
    }

    #[test]
    fn integrating_the_ode_reaches_the_torque_balance() {
        let p = AnnularParams::white();
        for (u, v) in [
            (3.8, Vector3::zeros()),
            (6.0, Vector3::new(-3.0, 1.0, -10.0)),
            (11.1, Vector3::new(0.0, 0.0, 4.0)),
            (0.5, Vector3::new(-12.0, 0.0, 0.0)),
        ] {
            let ws = steady_state_speed(&p, u, v);
            let k = rotor_coefficients(&p, v);
            let f = |w: f64| rotor_acceleration(&p, w, u, k.drag_torque(w));
            // RK4 from rest for 2 s (≥ 40 time constants), h = 0.2 ms.
            let (mut w, h) = (0.0, 2e-4);
            for _ in 0..10_000 {
                let k1 = f(w);
                let k2 = f(w + 0.5 * h * k1);
                let k3 = f(w + 0.5 * h * k2);
                let k4 = f(w + h * k3);
                w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
            assert_relative_eq!(w, ws, max_relative = 1e-9);
            assert!(f(ws).abs() < 1e-6, "residual {}", f(ws));
            assert_relative_eq!(steady_state_voltage(&p, ws, v), u, max_relative = 1e-12);
        }
    }

    #[test]
    fn hover_operating_point_and_time_constant_are_plausible() {
        let p = AnnularParams::white();
        let wh = hover_speed(&p);
        assert_relative_eq!(wh, 480.4, epsilon = 0.1); // 4590 rpm
        let u = steady_state_voltage(&p, wh, Vector3::zeros());
        assert_relative_eq!(u, 3.79, epsilon = 0.01);
        assert!(u < p.supply_voltage);
        assert_relative_eq!(motor_current(&p, wh, u), 3.40, epsilon = 0.01);
        let tau = time_constant(&p, wh, Vector3::zeros());
        assert_relative_eq!(tau, 0.0369, epsilon = 5e-4);

        // A small voltage step: 63 % of the speed change after ≈ τ.
        let (u1, h) = (u + 0.05, 1e-5);
        let w_end = steady_state_speed(&p, u1, Vector3::zeros());
        let k = rotor_coefficients(&p, Vector3::zeros());
        let (mut w, mut t) = (wh, 0.0);
        while (w - wh) < 0.632 * (w_end - wh) {
            w += h * rotor_acceleration(&p, w, u1, k.drag_torque(w));
            t += h;
        }
        assert_relative_eq!(t, tau, max_relative = 0.02);
    }

    #[test]
    fn time_constant_matches_the_linearisation() {
        let p = AnnularParams::blue();
        let v = Vector3::new(-2.0, 0.0, -9.0);
        let k = rotor_coefficients(&p, v);
        let u = 5.0;
        let w = steady_state_speed(&p, u, v);
        let h = 1e-3;
        let f = |w: f64| rotor_acceleration(&p, w, u, k.drag_torque(w));
        let slope = (f(w + h) - f(w - h)) / (2.0 * h);
        assert_relative_eq!(-1.0 / slope, time_constant(&p, w, v), max_relative = 1e-7);
    }

    #[test]
    fn full_voltage_thrust_and_current_match_the_documented_check() {
        let p = AnnularParams::white();
        let w = steady_state_speed(&p, p.supply_voltage, Vector3::zeros());
        assert_relative_eq!(w, 1177.5, epsilon = 0.5);
        assert_relative_eq!(hover_thrust_coefficient(&p) * w * w, 10.46, epsilon = 0.01);
        assert_relative_eq!(
            motor_current(&p, w, p.supply_voltage),
            20.45,
            epsilon = 0.05
        );
        assert_eq!(steady_state_speed(&p, 0.0, Vector3::zeros()), 0.0);
    }
}
