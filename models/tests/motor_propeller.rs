//! Tests of the physical propulsion model (DC motor + APC 13×10E in axial flow): the
//! propeller against APC's data, the hover throttle of the paper, the motor/propeller torque
//! balance and a spin-up onto it, continuity of the coefficients past the data, the inverse
//! `rotor_speed_for_thrust`, windmilling, the wrench and parameter validation.

use nalgebra::{UnitQuaternion, Vector3};
use vtol_models::honghu;
use vtol_models::propulsion::propeller::{self, PropellerParams, coefficients, loads};
use vtol_models::propulsion::{
    ModelKind, PropulsionError, PropulsionModel, axial_airspeed, rotor_speed_for_thrust,
};

const MPH: f64 = 0.44704;

fn rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::TAU / 60.0
}

fn weight() -> f64 {
    honghu::MASS * honghu::GRAVITY
}

/// The propeller at the density APC computed its file with.
fn apc_air() -> PropellerParams {
    PropellerParams {
        air_density: honghu::APC_DATA_AIR_DENSITY,
        ..PropellerParams::honghu()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn thrust_and_torque_match_apc_newtons() {
    // (rpm, V mph, T N, Q N·m, thrust tol, torque tol): SI columns of PER3_13x10E.dat v2022.
    // The 6000 rpm block is the model's table (tolerance: 4-digit rounding of C_T, C_P); the
    // 4000 and 8000 rpm static rows test the single-block assumption (≤ 1 % thrust, ≤ 3 %
    // torque, the Reynolds-number drift of C_P).
    let cases = [
        (6000.0, 0.00, 15.846, 0.341, 0.003, 0.003),
        (6000.0, 28.26, 12.827, 0.414, 0.003, 0.003),
        (6000.0, 44.75, 8.398, 0.348, 0.003, 0.003),
        (6000.0, 56.52, 4.226, 0.225, 0.003, 0.003),
        (4000.0, 0.00, 7.010, 0.155, 0.01, 0.03),
        (8000.0, 0.00, 28.335, 0.600, 0.01, 0.03),
    ];
    let p = apc_air();
    for (rpm, v, t_apc, q_apc, tt, tq) in cases {
        let (t, q) = loads(&p, rad_s(rpm), v * MPH);
        assert!(rel(t, t_apc) < tt, "{rpm} rpm {v} mph: T {t} vs {t_apc}");
        assert!(rel(q, q_apc) < tq, "{rpm} rpm {v} mph: Q {q} vs {q_apc}");
    }
    // At ISA density the thrust is lower by the density ratio.
    let (t_isa, _) = loads(&PropellerParams::honghu(), rad_s(6000.0), 0.0);
    assert!(rel(t_isa, 15.846 * 1.225 / 1.2265) < 0.003, "{t_isa}");
}

/// Throttle at which the physical model holds `omega` in steady state (bisection).
fn throttle_for_speed(m: &PropulsionModel, omega: f64, v: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if m.steady_state_speed(mid, v) < omega {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn hovers_at_43_percent_throttle() {
    let m = PropulsionModel::honghu();
    m.validate().unwrap();
    let w = rotor_speed_for_thrust(&m, weight() / 4.0, 0.0);
    let (t, _) = m.rotor_loads(w, 0.0);
    assert!(rel(t, weight() / 4.0) < 1e-9, "{t}");
    let rpm = w * 60.0 / std::f64::consts::TAU;
    assert!((rpm - 3658.0).abs() < 2.0, "{rpm}");
    let u = throttle_for_speed(&m, w, 0.0);
    assert!(
        (u - honghu::HOVER_THROTTLE).abs() < 1e-3,
        "hover throttle {u}"
    );
    // And the other way round: 43 % on all four gives the weight.
    let out = m.evaluate(&[m.steady_state_speed(0.43, 0.0); 4], &[0.43; 4], 0.0);
    assert!(rel(out.thrust, weight()) < 2e-3, "{}", out.thrust);
    assert!(out.torque.norm() < 1e-9, "{}", out.torque);
    // The thrust is far from linear in throttle: full throttle gives ≈ 4 × the weight, not
    // 1/0.43 = 2.3 ×.
    let full = 4.0 * m.rotor_loads(m.steady_state_speed(1.0, 0.0), 0.0).0 / weight();
    assert!((3.5..4.8).contains(&full), "T/W at full throttle {full}");
}

#[test]
fn steady_state_balances_motor_and_propeller_torque() {
    let m = PropulsionModel::honghu();
    for (u, v) in [
        (0.43, 0.0),
        (0.2, 0.0),
        (0.9, 5.0),
        (0.44, 17.5),
        (0.1, 17.5),
        (0.0, 18.0),
    ] {
        let w = m.steady_state_speed(u, v);
        let out = m.evaluate(&[w; 4], &[u; 4], v);
        for i in 0..4 {
            assert!(
                out.acceleration[i].abs() < 1e-6,
                "u {u} V {v}: w {w}, dw/dt {}",
                out.acceleration[i]
            );
        }
    }
}

/// Classic RK4 on the physical model at 1 ms, commands held.
fn spin(m: &PropulsionModel, w0: f64, u: f64, v: f64, seconds: f64) -> Vec<f64> {
    let h = 1e-3;
    let f = |w: f64| m.evaluate(&[w; 4], &[u; 4], v).acceleration[0];
    let mut w = w0;
    let mut out = vec![w];
    for _ in 0..(seconds / h).round() as usize {
        let k1 = f(w);
        let k2 = f(w + 0.5 * h * k1);
        let k3 = f(w + 0.5 * h * k2);
        let k4 = f(w + h * k3);
        w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        out.push(w);
    }
    out
}

#[test]
fn a_spin_up_settles_on_the_torque_balance() {
    let m = PropulsionModel::honghu();
    for (u, v) in [(0.43, 0.0), (0.8, 10.0), (0.44, 17.5)] {
        let target = m.steady_state_speed(u, v);
        let w = spin(&m, 0.0, u, v, 1.5);
        let last = *w.last().unwrap();
        assert!(rel(last, target) < 1e-6, "u {u} V {v}: {last} vs {target}");
        // No overshoot (first-order mechanics), and a time constant of tens of ms: 63 % of
        // the way between 10 and 150 ms of simulated time.
        assert!(w.iter().all(|&x| x <= target * (1.0 + 1e-9)));
        let k = w.iter().position(|&x| x >= 0.632 * target).unwrap();
        assert!((10..=150).contains(&k), "u {u} V {v}: 63 % at {k} ms");
    }
    // Spin-down at hover from 0.6 to 0.43 ends at the hover speed too (regenerative ESC).
    let start = m.steady_state_speed(0.6, 0.0);
    let w = spin(&m, start, 0.43, 0.0, 1.5);
    let target = m.steady_state_speed(0.43, 0.0);
    assert!(rel(*w.last().unwrap(), target) < 1e-6);
}

#[test]
fn coefficients_are_continuous_across_the_data_end_and_every_branch() {
    let end = honghu::APC_13X10E[29];
    let eps = 1e-9;
    for j in [0.0, end[0], 0.95, 1.1, 2.0, 3.0] {
        let (a, b) = (coefficients(j - eps), coefficients(j + eps));
        assert!(
            (a.0 - b.0).abs() < 1e-8 && (a.1 - b.1).abs() < 1e-8,
            "J {j}: {a:?} {b:?}"
        );
    }
    assert_eq!(coefficients(end[0]), (end[1], end[2]));
    assert_eq!(coefficients(-0.5), coefficients(0.0));
    // Past zero thrust the propeller makes drag and then drives the shaft (windmilling).
    let (ct, cp) = coefficients(1.2);
    assert!(ct < 0.0 && cp < 0.0, "{ct} {cp}");
    // Fine scan: no jump anywhere on [−1, 8].
    let mut prev = coefficients(-1.0);
    for k in 1..=90_000 {
        let c = coefficients(-1.0 + k as f64 * 1e-4);
        assert!(
            (c.0 - prev.0).abs() < 2e-4 && (c.1 - prev.1).abs() < 2e-4,
            "{k}"
        );
        prev = c;
    }
    // The loads are continuous in (ω, V) through the stopped rotor and zero airspeed.
    let p = PropellerParams::honghu();
    for v in [-5.0, 0.0, 18.0] {
        let (t0, q0) = loads(&p, 0.0, v);
        for w in [1e-7, -1e-7] {
            let (t, q) = loads(&p, w, v);
            assert!(
                (t - t0).abs() < 1e-9 && (q - q0).abs() < 1e-9,
                "V {v} w {w}"
            );
        }
    }
    // A stopped rotor in an 18 m/s wind has drag and is driven round.
    let (t, q) = loads(&p, 0.0, 18.0);
    assert!(t < -0.1 && q < -0.01, "{t} {q}");
    // At the J = 3 switch between the tabulated and the ρV²D² forms.
    let w3 = std::f64::consts::TAU * 18.0 / (3.0 * p.diameter);
    let (a, b) = (
        loads(&p, w3 * (1.0 - 1e-9), 18.0),
        loads(&p, w3 * (1.0 + 1e-9), 18.0),
    );
    assert!(
        (a.0 - b.0).abs() < 1e-7 && (a.1 - b.1).abs() < 1e-7,
        "{a:?} {b:?}"
    );
}

#[test]
fn rotor_speed_for_thrust_inverts_the_thrust() {
    let m = PropulsionModel::honghu();
    for v in [-3.0, 0.0, 5.0, 17.5, 25.0] {
        for t in [0.5, 1.3, 5.886, 15.0] {
            let w = rotor_speed_for_thrust(&m, t, v);
            let (got, _) = m.rotor_loads(w, v);
            assert!(rel(got, t) < 1e-9, "V {v} T {t}: {got} at {w}");
        }
    }
    // Zero (and negative) thrust: the zero-thrust advance ratio.
    let w0 = rotor_speed_for_thrust(&m, 0.0, 18.0);
    let j = propeller::advance_ratio(&m.propeller, w0, 18.0);
    assert!(
        (j - propeller::ZERO_THRUST_ADVANCE_RATIO).abs() < 1e-12,
        "{j}"
    );
    assert_eq!(rotor_speed_for_thrust(&m, -1.0, 18.0), w0);
    assert_eq!(rotor_speed_for_thrust(&m, 0.0, 0.0), 0.0);
    // The ideal model: √(T/k_f), independent of the airspeed.
    let ideal = PropulsionModel::honghu_ideal(0.005);
    let w = rotor_speed_for_thrust(&ideal, 5.886, 18.0);
    assert!((w - (5.886 / ideal.rotors.thrust_coefficient).sqrt()).abs() < 1e-12);
}

#[test]
fn forward_flight_unloads_the_propeller() {
    let m = PropulsionModel::honghu();
    // Hover throttle at 18 m/s along the axis: faster rotor, far less thrust.
    let w0 = m.steady_state_speed(0.43, 0.0);
    let w18 = m.steady_state_speed(0.43, 18.0);
    assert!(w18 > w0 * 1.03, "{w0} {w18}");
    let (t18, _) = m.rotor_loads(w18, 18.0);
    assert!(t18 < 0.25 * weight() / 4.0, "{t18}");
    // Throttle cut at cruise: windmilling, braked by the regenerative ESC (negative current).
    let w = m.steady_state_speed(0.0, 18.0);
    let out = m.evaluate(&[w; 4], &[0.0; 4], 18.0);
    assert!(out.rotor_thrust[0] < 0.0 && out.rotor_torque[0] < 0.0);
    assert!(out.current[0] < 0.0, "{}", out.current[0]);
    // Without regeneration the current cannot reverse: the rotor freewheels near zero torque,
    // past zero thrust (J a little above APC's 0.928).
    let mut free = m;
    free.motor.regenerative_braking = false;
    let w = free.steady_state_speed(0.0, 18.0);
    let out = free.evaluate(&[w; 4], &[0.0; 4], 18.0);
    assert_eq!(out.current[0], 0.0);
    let j = out.advance_ratio[0];
    assert!((0.93..1.05).contains(&j), "freewheeling J {j}");
}

#[test]
fn wrench_has_the_geometry_and_the_shaft_reaction() {
    let m = PropulsionModel::honghu();
    let w = m.steady_state_speed(0.43, 0.0);
    // Faster clockwise pair (2, 3, spin +1), each rotor in its steady state: roll torque
    // +x; pitch and yaw stay zero.
    let u = throttle_for_speed(&m, w * 1.1, 0.0);
    let speeds = [w, w, w * 1.1, w * 1.1];
    let out = m.evaluate(&speeds, &[0.43, 0.43, u, u], 0.0);
    assert!(out.torque.x > 0.0, "{}", out.torque);
    assert!(out.torque.y.abs() < 1e-12 && out.torque.z.abs() < 1e-12);
    // Thrust: each rotor's, summed.
    let sum: f64 = out.rotor_thrust.iter().sum();
    assert!((out.thrust - sum).abs() < 1e-12);
    // While a rotor accelerates the airframe takes Q + J_r ω̇, more than Q alone.
    let out = m.evaluate(&[w; 4], &[0.43, 0.43, 0.8, 0.8], 0.0);
    let shaft = out.rotor_torque[2] + m.motor.rotor_inertia * out.acceleration[2];
    let expected_x = 2.0 * shaft - 2.0 * out.rotor_torque[0];
    assert!((out.torque.x - expected_x).abs() < 1e-9 * expected_x.abs());
    assert!(out.torque.x > 2.0 * (out.rotor_torque[2] - out.rotor_torque[0]));
}

#[test]
fn axial_airspeed_is_the_airspeed_along_the_thrust_axis() {
    // Hover attitude (x_b up): climbing 2 m/s (v_down = −2) meets the air from ahead.
    let up = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2);
    let v = axial_airspeed(&up, &Vector3::new(0.0, 0.0, -2.0), &Vector3::zeros());
    assert!((v - 2.0).abs() < 1e-12, "{v}");
    // Level flight north at 18 m/s with a 3 m/s head wind: 21 m/s along x_b.
    let level = UnitQuaternion::identity();
    let v = axial_airspeed(
        &level,
        &Vector3::new(18.0, 0.0, 0.0),
        &Vector3::new(-3.0, 0.0, 0.0),
    );
    assert!((v - 21.0).abs() < 1e-12, "{v}");
}

#[test]
fn invalid_parameters_are_named() {
    let name = |e: PropulsionError| {
        let PropulsionError::InvalidParameter { field, .. } = e;
        field
    };
    assert_eq!(name(ModelKind::from_index(2).unwrap_err()), "model");
    assert_eq!(ModelKind::from_index(1).unwrap(), ModelKind::MotorPropeller);
    let mut m = PropulsionModel::honghu();
    m.motor.rotor_inertia = 1e-7; // J_r R / K_t² = 49 µs: too stiff for the 1 ms substep
    assert_eq!(name(m.validate().unwrap_err()), "rotor_inertia");
    let mut m = PropulsionModel::honghu();
    m.motor.no_load_current = 30.0;
    assert_eq!(name(m.validate().unwrap_err()), "no_load_current");
    let mut m = PropulsionModel::honghu();
    m.propeller.diameter = 0.0;
    assert_eq!(name(m.validate().unwrap_err()), "propeller_diameter");
    let mut m = PropulsionModel::honghu();
    m.motor.supply_voltage = f64::NAN;
    assert_eq!(name(m.validate().unwrap_err()), "supply_voltage");
}
