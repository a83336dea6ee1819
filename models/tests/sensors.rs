//! Tests of the seeded state measurement: pass-through without noise, noise statistics,
//! determinism in (seed, sample index), unit attitude, validation.

use nalgebra::{UnitQuaternion, Vector3};
use vtol_models::rigid_body::RigidBodyState;
use vtol_models::sensors::{Sensor, SensorError, SensorParams, measure, sample_index};

fn truth() -> RigidBodyState {
    RigidBodyState {
        position: Vector3::new(12.5, -3.25, -50.0),
        velocity: Vector3::new(8.0, 0.5, -1.0),
        attitude: UnitQuaternion::from_euler_angles(0.3, 1.2, -2.0),
        angular_velocity: Vector3::new(0.4, -0.1, 1.3),
    }
}

#[test]
fn zero_noise_is_identity() {
    let x = truth();
    let p = SensorParams::default();
    p.validate().unwrap();
    for k in [0, 1, 17, u64::MAX] {
        assert_eq!(measure(&p, k, &x), x);
    }
    // One channel noisy leaves the others exact.
    let p = SensorParams {
        velocity_std: 0.05,
        ..SensorParams::default()
    };
    let m = measure(&p, 3, &x);
    assert_eq!(m.position, x.position);
    assert_eq!(m.attitude, x.attitude);
    assert_eq!(m.angular_velocity, x.angular_velocity);
    assert_ne!(m.velocity, x.velocity);
}

/// Sample mean and standard deviation of each component of `n` error vectors.
fn stats(n: usize, err: impl Fn(u64) -> Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let mut sum = Vector3::zeros();
    let mut sq = Vector3::zeros();
    for k in 0..n as u64 {
        let e = err(k);
        sum += e;
        sq += e.component_mul(&e);
    }
    let mean = sum / n as f64;
    let var = (sq / n as f64 - mean.component_mul(&mean)) * (n as f64 / (n as f64 - 1.0));
    (mean, var.map(f64::sqrt))
}

#[test]
fn noise_has_the_requested_standard_deviation() {
    let x = truth();
    let p = SensorParams::nominal(42);
    p.validate().unwrap();
    let n = 20_000;
    let check = |name: &str, sigma: f64, err: &dyn Fn(u64) -> Vector3<f64>| {
        let (mean, std) = stats(n, err);
        println!("{name}: σ {sigma:.6}, sample std {:.6?}", std.as_slice());
        for i in 0..3 {
            assert!(
                (std[i] / sigma - 1.0).abs() < 0.05,
                "{name}[{i}]: std {} vs σ {sigma}",
                std[i]
            );
            // Mean within 5 standard errors of zero.
            assert!(
                mean[i].abs() < 5.0 * sigma / (n as f64).sqrt(),
                "{name}[{i}] mean {}",
                mean[i]
            );
        }
    };
    check("position", p.position_std, &|k| {
        measure(&p, k, &x).position - x.position
    });
    check("velocity", p.velocity_std, &|k| {
        measure(&p, k, &x).velocity - x.velocity
    });
    check("angular_velocity", p.angular_velocity_std, &|k| {
        measure(&p, k, &x).angular_velocity - x.angular_velocity
    });
    // Attitude error as the body-frame rotation vector Log(q⁻¹ q_meas).
    check("attitude", p.attitude_std, &|k| {
        (x.attitude.inverse() * measure(&p, k, &x).attitude).scaled_axis()
    });
    // Consecutive samples are uncorrelated (lag-1 autocorrelation of position x).
    let e: Vec<f64> = (0..n as u64)
        .map(|k| measure(&p, k, &x).position.x - x.position.x)
        .collect();
    let r1: f64 =
        e.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / e.iter().map(|v| v * v).sum::<f64>();
    assert!(r1.abs() < 4.0 / (n as f64).sqrt(), "lag-1 correlation {r1}");
    // Channels are uncorrelated with each other (position x vs velocity x).
    let v: Vec<f64> = (0..n as u64)
        .map(|k| measure(&p, k, &x).velocity.x - x.velocity.x)
        .collect();
    let c: f64 = e.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>()
        / (e.iter().map(|a| a * a).sum::<f64>() * v.iter().map(|b| b * b).sum::<f64>()).sqrt();
    assert!(c.abs() < 4.0 / (n as f64).sqrt(), "cross correlation {c}");
}

#[test]
fn same_seed_and_index_same_output() {
    let x = truth();
    let p = SensorParams::nominal(7);
    let a = measure(&p, 1234, &x);
    // Any order, any number of times.
    let _ = measure(&p, 99, &x);
    assert_eq!(measure(&p, 1234, &x), a);
    // Different index or seed: different noise.
    assert_ne!(measure(&p, 1235, &x), a);
    assert_ne!(measure(&SensorParams::nominal(8), 1234, &x), a);
    // A σ changes only its own channel's noise (fixed draw order).
    let q = SensorParams {
        position_std: 1.0,
        ..p
    };
    let b = measure(&q, 1234, &x);
    assert_eq!(b.velocity, a.velocity);
    assert_eq!(b.attitude, a.attitude);
    assert_eq!(b.angular_velocity, a.angular_velocity);
    let scale = (b.position - x.position).x / (a.position - x.position).x;
    assert!((scale - 1.0 / p.position_std).abs() < 1e-9);
}

#[test]
fn attitude_stays_unit() {
    let x = truth();
    let p = SensorParams {
        attitude_std: 0.3, // large, to stress the composition
        ..SensorParams::nominal(3)
    };
    for k in 0..5000 {
        let q = measure(&p, k, &x).attitude;
        assert!((q.quaternion().norm() - 1.0).abs() < 1e-14, "{k}");
    }
}

#[test]
fn sample_index_rounds_to_the_nearest_instant() {
    let h = 1.0 / 400.0;
    assert_eq!(sample_index(0.0, h), 0);
    assert_eq!(sample_index(3.0 * h, h), 3);
    assert_eq!(sample_index(0.1 - 1e-12, h), 40);
    assert_eq!(sample_index(-1.0, h), 0);
    assert_eq!(sample_index(f64::NAN, h), 0);
}

#[test]
fn validate_names_the_bad_field() {
    let field = |p: SensorParams| match p.validate() {
        Err(SensorError::InvalidParameter { field, .. }) => field,
        Ok(()) => "ok",
    };
    let n = SensorParams::nominal(1);
    assert_eq!(field(n), "ok");
    assert_eq!(
        field(SensorParams {
            position_std: -0.1,
            ..n
        }),
        "position_std"
    );
    assert_eq!(
        field(SensorParams {
            velocity_std: f64::NAN,
            ..n
        }),
        "velocity_std"
    );
    assert_eq!(
        field(SensorParams {
            attitude_std: f64::INFINITY,
            ..n
        }),
        "attitude_std"
    );
    assert_eq!(
        field(SensorParams {
            angular_velocity_std: -1.0,
            ..n
        }),
        "angular_velocity_std"
    );
}

#[test]
fn white_sensor_equals_the_stateless_measurement() {
    let x = truth();
    let p = SensorParams::nominal(5);
    let mut s = Sensor::new(p, 1e-3).unwrap();
    for k in 0..50 {
        assert_eq!(s.measure(k, &x), measure(&p, k, &x));
    }
}

#[test]
fn correlated_noise_has_the_requested_sigma_and_correlation_time() {
    // First-order Gauss-Markov: stationary σ unchanged, lag-m autocorrelation exp(-m T / τ).
    let x = truth();
    let (period, tau) = (1e-3, 0.05);
    let p = SensorParams {
        correlation_time: tau,
        ..SensorParams::nominal(9)
    };
    let mut s = Sensor::new(p, period).unwrap();
    let n = 400_000;
    let e: Vec<f64> = (0..n as u64)
        .map(|k| s.measure(k, &x).position.x - x.position.x)
        .collect();
    let var = e.iter().map(|v| v * v).sum::<f64>() / n as f64;
    let sigma = var.sqrt();
    assert!((sigma - 0.02).abs() < 0.02 * 0.05, "σ {sigma}");
    for lag in [10usize, 50] {
        let c = e.iter().zip(&e[lag..]).map(|(a, b)| a * b).sum::<f64>() / (n - lag) as f64 / var;
        let want = (-(lag as f64) * period / tau).exp();
        assert!((c - want).abs() < 0.03, "lag {lag}: {c} vs {want}");
    }
    assert!(
        Sensor::new(
            SensorParams {
                correlation_time: -1.0,
                ..p
            },
            period
        )
        .is_err()
    );
    assert!(Sensor::new(p, 0.0).is_err());
}

#[test]
fn pitot_reads_the_airspeed_along_the_nose() {
    let x = truth();
    let wind = Vector3::new(-2.0, 3.0, 0.5);
    let x_b = x.attitude * Vector3::x();
    let exact = x_b.dot(&(x.velocity - wind));
    let mut p = SensorParams::default();
    let clean = vtol_models::sensors::measure_airspeed(&p, 5, &x, &wind);
    assert!((clean - exact).abs() < 1e-12, "{clean} vs {exact}");
    p.airspeed_bias = 0.7;
    let biased = vtol_models::sensors::measure_airspeed(&p, 5, &x, &wind);
    assert!((biased - exact - 0.7).abs() < 1e-12);
    // Noise of the requested σ, and the state's noise is the same with or without it.
    let noisy = SensorParams {
        airspeed_std: 0.2,
        ..SensorParams::nominal(9)
    };
    let quiet = SensorParams {
        airspeed_std: 0.0,
        ..noisy
    };
    let n = 20_000;
    let (mean, std) = stats(n, |k| {
        let e = vtol_models::sensors::measure_airspeed(&noisy, k, &x, &wind) - exact;
        Vector3::new(e, 0.0, 0.0)
    });
    assert!(
        mean.x.abs() < 4.0 * 0.2 / (n as f64).sqrt(),
        "mean {}",
        mean.x
    );
    assert!((std.x - 0.2).abs() < 0.01, "std {}", std.x);
    for k in [0, 1, 999] {
        assert_eq!(measure(&noisy, k, &x), measure(&quiet, k, &x));
    }
    // The stepped sensor agrees with the stateless functions when white.
    let mut sensor = Sensor::new(noisy, 0.001).unwrap();
    let (m, a) = sensor.measure_with_airspeed(42, &x, &wind);
    assert_eq!(m, measure(&noisy, 42, &x));
    assert_eq!(
        a,
        vtol_models::sensors::measure_airspeed(&noisy, 42, &x, &wind)
    );
}

#[test]
fn bad_airspeed_noise_is_refused_by_name() {
    for (p, field) in [
        (
            SensorParams {
                airspeed_std: -0.1,
                ..SensorParams::default()
            },
            "airspeed_std",
        ),
        (
            SensorParams {
                airspeed_bias: f64::NAN,
                ..SensorParams::default()
            },
            "airspeed_bias",
        ),
    ] {
        match p.validate() {
            Err(SensorError::InvalidParameter { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
}
