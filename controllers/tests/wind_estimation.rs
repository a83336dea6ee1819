//! The wind estimator of Lu §8.1: convergence on a circle, the covariance, the low-airspeed
//! hold, equality with batch least squares, and its parameter errors.

use nalgebra::{Matrix2, UnitQuaternion, Vector2, Vector3};
use vtol_controllers::wind_estimation::{AirspeedSample, WindEstimator, WindEstimatorParams};
use vtol_models::rigid_body::RigidBodyState;
use vtol_models::sensors::{SensorParams, measure_airspeed};

/// Level flight along heading ψ at airspeed `speed` in the wind `wind`, nose pitched `pitch`
/// above the airspeed (an angle of attack), as the truth of one sample.
fn flying(psi: f64, speed: f64, pitch: f64, wind: &Vector3<f64>) -> RigidBodyState {
    let air = Vector3::new(psi.cos(), psi.sin(), 0.0) * speed;
    RigidBodyState {
        position: Vector3::new(0.0, 0.0, -50.0),
        velocity: air + wind,
        attitude: UnitQuaternion::from_euler_angles(0.0, pitch, psi),
        angular_velocity: Vector3::zeros(),
    }
}

/// The filter's input at sample `k`: truth plus the pitot of `sensors` (seeded noise).
fn sample(
    truth: &RigidBodyState,
    wind: &Vector3<f64>,
    noise: &SensorParams,
    k: u64,
) -> AirspeedSample {
    AirspeedSample {
        velocity: truth.velocity,
        attitude: truth.attitude,
        airspeed: measure_airspeed(noise, k, truth, wind),
    }
}

const WIND: Vector3<f64> = Vector3::new(1.0, 3.0, 0.0);

/// One turn of a circle r = 50 m at 12 m/s (26.2 s), sampled at 100 Hz; returns the filter
/// and the largest variance seen after the first quarter turn.
fn one_turn(filter: &mut WindEstimator, noise: &SensorParams) -> f64 {
    let (radius, speed, period) = (50.0, 12.0, filter.params().sample_period);
    let samples = (std::f64::consts::TAU * radius / speed / period) as u64;
    let mut worst = 0.0_f64;
    for k in 0..samples {
        let psi = speed / radius * k as f64 * period;
        let truth = flying(psi, speed, 0.15, &WIND);
        assert!(filter.step(&sample(&truth, &WIND, noise, k)));
        if k > samples / 4 {
            worst = worst.max(filter.variance().max());
        }
    }
    worst
}

#[test]
fn converges_on_a_constant_wind_from_a_circle() {
    let mut filter = WindEstimator::new(WindEstimatorParams::default()).unwrap();
    let noise = SensorParams::nominal(3);
    let worst_variance = one_turn(&mut filter, &noise);
    let error = (filter.wind() - WIND).norm();
    println!(
        "after one turn: estimate {:?}, error {error:.4} m/s, variance {:?}",
        filter.wind().as_slice(),
        filter.variance().as_slice()
    );
    assert!(error < 0.1, "error {error} m/s");
    assert_eq!(filter.wind().z, 0.0);
    // The covariance shrinks from 9 m²/s² to what the filter claims, and the claim holds. The
    // direction across the nose goes unobserved for up to a quarter turn (6.5 s), in which the
    // random walk adds q·t = 0.065 m²/s²: the variance stays below 0.1 (σ < 0.32 m/s).
    assert!(worst_variance < 0.1, "variance {worst_variance}");
    let sigma = filter.variance().map(f64::sqrt);
    for i in 0..2 {
        assert!(
            (filter.wind()[i] - WIND[i]).abs() < 5.0 * sigma[i],
            "axis {i}: error {} against σ {}",
            filter.wind()[i] - WIND[i],
            sigma[i]
        );
    }
}

#[test]
fn zero_until_the_first_update_then_held_below_the_gate() {
    let params = WindEstimatorParams::default();
    let mut filter = WindEstimator::new(params).unwrap();
    let noise = SensorParams::nominal(4);
    // Hover: the nose points up, the pitot reads the (small) vertical airspeed.
    let hover = RigidBodyState {
        velocity: Vector3::new(0.0, 0.0, -0.5),
        attitude: UnitQuaternion::from_euler_angles(0.0, std::f64::consts::FRAC_PI_2, 0.3),
        ..flying(0.0, 0.0, 0.0, &WIND)
    };
    for k in 0..500 {
        assert!(!filter.step(&sample(&hover, &WIND, &noise, k)));
    }
    assert_eq!(filter.wind(), Vector3::zeros());
    assert_eq!(filter.updates(), 0);
    one_turn(&mut filter, &noise);
    let (held, variance) = (filter.wind(), filter.variance());
    // Slow flight with a reading that disagrees with the estimate: ignored, and the variance
    // grows by exactly q T per sample.
    let slow = flying(1.0, 4.0, 0.3, &Vector3::new(-5.0, 0.0, 0.0));
    let n = 300;
    for k in 0..n {
        assert!(!filter.step(&sample(&slow, &WIND, &noise, k)));
    }
    assert_eq!(filter.wind(), held);
    let growth = params.process_noise * params.sample_period * n as f64;
    assert!(
        (filter.variance() - variance - Vector2::repeat(growth))
            .abs()
            .max()
            < 1e-12
    );
}

#[test]
fn a_non_finite_sample_changes_nothing() {
    let mut filter = WindEstimator::new(WindEstimatorParams::default()).unwrap();
    one_turn(&mut filter, &SensorParams::nominal(5));
    let before = filter.wind();
    let mut s = sample(
        &flying(0.0, 12.0, 0.1, &WIND),
        &WIND,
        &SensorParams::default(),
        0,
    );
    s.airspeed = f64::NAN;
    assert!(!filter.step(&s));
    s.airspeed = 12.0;
    s.velocity.x = f64::INFINITY;
    assert!(!filter.step(&s));
    assert_eq!(filter.wind(), before);
}

/// Without process noise the filter is recursive least squares: its estimate equals the
/// batch solution `(P₀⁻¹ + Σ hhᵀ/σ²)⁻¹ Σ h (y − x_bᵀv)/σ²` with the prior 0.
#[test]
fn equals_batch_least_squares_without_process_noise() {
    let params = WindEstimatorParams {
        process_noise: 0.0,
        ..WindEstimatorParams::default()
    };
    let mut filter = WindEstimator::new(params).unwrap();
    let noise = SensorParams::nominal(6);
    let r = params.airspeed_noise_std.powi(2);
    let mut info = Matrix2::identity() / params.initial_std.powi(2);
    let mut rhs = Vector2::zeros();
    for k in 0..700 {
        let psi = 0.01 * k as f64;
        let truth = flying(psi, 10.0 + (k % 7) as f64, 0.2 - 0.001 * k as f64, &WIND);
        let s = sample(&truth, &WIND, &noise, k);
        filter.step(&s);
        let x_b = s.attitude * Vector3::x();
        let h = Vector2::new(-x_b.x, -x_b.y);
        info += h * h.transpose() / r;
        rhs += h * (s.airspeed - x_b.dot(&s.velocity)) / r;
    }
    let batch = info.try_inverse().unwrap() * rhs;
    let diff = (filter.wind().xy() - batch).norm();
    assert!(diff < 1e-9, "filter {:?} batch {:?}", filter.wind(), batch);
    let p = info.try_inverse().unwrap();
    assert!((filter.variance() - p.diagonal()).abs().max() < 1e-12);
}

#[test]
fn straight_flight_observes_only_the_wind_along_the_nose() {
    let mut filter = WindEstimator::new(WindEstimatorParams::default()).unwrap();
    let noise = SensorParams::nominal(7);
    for k in 0..2000 {
        filter.step(&sample(&flying(0.0, 15.0, 0.1, &WIND), &WIND, &noise, k));
    }
    let v = filter.variance();
    // North (along the nose) is learned, east is not: its variance only grows.
    assert!(
        (filter.wind().x - WIND.x).abs() < 0.1,
        "{:?}",
        filter.wind()
    );
    assert!(v.x < 0.01 && v.y > 9.0, "variance {v:?}");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let d = WindEstimatorParams::default();
    for (p, field) in [
        (
            WindEstimatorParams {
                process_noise: -0.1,
                ..d
            },
            "process_noise",
        ),
        (
            WindEstimatorParams {
                airspeed_noise_std: 0.0,
                ..d
            },
            "airspeed_noise_std",
        ),
        (
            WindEstimatorParams {
                initial_std: f64::NAN,
                ..d
            },
            "initial_std",
        ),
        (
            WindEstimatorParams {
                sample_period: 0.0,
                ..d
            },
            "sample_period",
        ),
        (
            WindEstimatorParams {
                airspeed_min: -1.0,
                ..d
            },
            "airspeed_min",
        ),
    ] {
        let e = WindEstimator::new(p).unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.to_string().contains(field), "{e}");
    }
}
