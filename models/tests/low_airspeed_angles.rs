//! The aerodynamic angles at near-zero airspeed: defined as 0 below a small airspeed, so that a
//! hover whose velocity is rounding noise reports the same angles in every master, and the
//! atan2 / arccos of the real airflow above it.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, PI};

use approx::assert_relative_eq;
use nalgebra::{UnitQuaternion, Vector3};
use vtol_models::annular::wing::AIRSPEED_EPSILON;
use vtol_models::annular::{AnnularParams, WingCoefficientNoise, angle_of_attack, wing_loads};
use vtol_models::tailsitter_aero::{ANGLE_MIN_AIRSPEED, TailsitterAero, air_data};

/// Directions of a rounding-noise airspeed, among them the ones whose atan2 is ±π (flow from
/// the tail, with a signed zero across) and arccos is π.
fn noise_directions() -> Vec<Vector3<f64>> {
    vec![
        Vector3::new(-1.0, 0.0, 0.0),
        Vector3::new(-1.0, 0.0, -0.0),
        Vector3::new(-1.0, 0.0, 1e-3),
        Vector3::new(-1.0, 0.0, -1e-3),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(0.0, 0.0, -1.0),
        Vector3::new(0.3, -0.5, 0.8),
    ]
}

/// The tail-sitter hover attitude: nose (x_b) up.
fn hover() -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        FRAC_1_SQRT_2,
        0.0,
        FRAC_1_SQRT_2,
        0.0,
    ))
}

#[test]
fn tailsitter_angles_are_zero_below_the_threshold() {
    let aero = TailsitterAero::honghu();
    let level = UnitQuaternion::identity();
    let rate = Vector3::new(0.5, -0.3, 0.2);
    for speed in [1e-300, 1e-16, 1e-9, 0.999 * ANGLE_MIN_AIRSPEED] {
        for d in noise_directions() {
            for q in [level, hover()] {
                // The same airflow once as vehicle motion, once as wind.
                let v = q.transform_vector(&(d.normalize() * speed));
                for (velocity, wind) in [(v, Vector3::zeros()), (Vector3::zeros(), -v)] {
                    let a = air_data(&velocity, &q, &wind);
                    assert_eq!((a.angle_of_attack, a.sideslip), (0.0, 0.0), "{speed} {d}");
                    assert_relative_eq!(a.airspeed, speed, max_relative = 1e-12);
                    let out = aero.evaluate(&velocity, &q, &rate, &wind);
                    assert_eq!(
                        (out.air.angle_of_attack, out.air.sideslip),
                        (0.0, 0.0),
                        "{speed} {d}"
                    );
                    // ½ρV²S ≈ 8.5e-8 N per unit coefficient at the threshold.
                    assert!(out.force_body.norm() < 3e-7, "{}", out.force_body);
                }
            }
        }
    }
}

#[test]
fn tailsitter_angles_follow_the_airflow_above_the_threshold() {
    let level = UnitQuaternion::identity();
    let v0 = 1.001 * ANGLE_MIN_AIRSPEED;
    let none = Vector3::zeros();
    // Flow from the tail: α = ±π, the atan2 branch of eq. (9).
    let a = air_data(&Vector3::new(-v0, 0.0, 0.0), &level, &none);
    assert_eq!(a.angle_of_attack.abs(), PI);
    // Belly first: α = π/2; sideways: β = π/2; 45° between x and y: β = π/4.
    let a = air_data(&Vector3::new(0.0, 0.0, v0), &level, &none);
    assert_relative_eq!(a.angle_of_attack, FRAC_PI_2, epsilon = 1e-15);
    let a = air_data(&Vector3::new(0.0, v0, 0.0), &level, &none);
    assert_relative_eq!(a.sideslip, FRAC_PI_2, epsilon = 1e-15);
    let a = air_data(&Vector3::new(v0, v0, 0.0), &level, &none);
    assert_relative_eq!(a.sideslip, FRAC_PI_4, epsilon = 1e-12);
    // Exactly at the threshold the angles are the airflow's.
    let a = air_data(&Vector3::new(0.0, 0.0, ANGLE_MIN_AIRSPEED), &level, &none);
    assert_relative_eq!(a.angle_of_attack, FRAC_PI_2, epsilon = 1e-15);
    // Across the threshold the force changes by no more than ½ρV²S·ΔC, a few 1e-7 N.
    let aero = TailsitterAero::honghu();
    let w = Vector3::zeros();
    for d in noise_directions() {
        let d = d.normalize();
        let below = aero.evaluate(&(d * 0.999_999 * ANGLE_MIN_AIRSPEED), &level, &w, &none);
        let above = aero.evaluate(&(d * ANGLE_MIN_AIRSPEED), &level, &w, &none);
        assert!((above.force_body - below.force_body).norm() < 5e-7, "{d}");
    }
}

#[test]
fn annular_angle_is_zero_below_the_threshold() {
    let p = AnnularParams::white();
    let mean = WingCoefficientNoise::default();
    for speed in [1e-300, 1e-16, 1e-9, 0.999 * AIRSPEED_EPSILON] {
        for d in noise_directions() {
            let air = d.normalize() * speed;
            assert_eq!(angle_of_attack(air), 0.0, "{speed} {d}");
            let l = wing_loads(&p, air, &mean);
            assert_eq!(l.angle_of_attack, 0.0);
            assert_eq!(
                (l.force_body, l.moment_body),
                (Vector3::zeros(), Vector3::zeros())
            );
        }
    }
}

#[test]
fn annular_angle_follows_the_airflow_above_the_threshold() {
    assert_eq!(
        AIRSPEED_EPSILON, ANGLE_MIN_AIRSPEED,
        "one threshold for both vehicles"
    );
    let p = AnnularParams::white();
    let mean = WingCoefficientNoise::default();
    let v0 = 1.001 * AIRSPEED_EPSILON;
    // Eq. (16): head-on along −k_B is 0, edgewise π/2, from behind π.
    for (air, alpha) in [
        (Vector3::new(0.0, 0.0, -v0), 0.0),
        (Vector3::new(v0, 0.0, 0.0), FRAC_PI_2),
        (Vector3::new(0.0, v0, 0.0), FRAC_PI_2),
        (Vector3::new(0.0, 0.0, v0), PI),
        (Vector3::new(v0, 0.0, -v0), FRAC_PI_4),
    ] {
        assert_relative_eq!(angle_of_attack(air), alpha, epsilon = 1e-12);
        let l = wing_loads(&p, air, &mean);
        assert_relative_eq!(l.angle_of_attack, alpha, epsilon = 1e-12);
        // ½ρV²S ≈ 5.2e-8 N per unit coefficient: the loads dropped below are smaller.
        assert!(
            l.force_body.norm() > 0.0 && l.force_body.norm() < 5e-7,
            "{air}"
        );
    }
}
