//! Tests of the wind model: mean wind, Dryden turbulence (MIL-F-8785C low altitude) by the
//! spectral representation, and the 1-cosine gust.

use nalgebra::Vector3;
use vtol_models::wind::{
    FOOT, KNOT, W20_LIGHT, W20_MODERATE, W20_SEVERE, WindError, WindField, WindParams,
    dryden_cumulative, dryden_psd, one_minus_cosine_gust, turbulence_length_law,
};

fn turbulent(seed: u64, w20: f64) -> WindParams {
    WindParams {
        mean_wind: Vector3::new(3.0, 4.0, 0.0),
        turbulence_w20: w20,
        seed,
        ..WindParams::default()
    }
}

/// Turbulence axes for a mean wind: u along its horizontal direction, v = down × u, w down.
fn uvw_axes(mean: &Vector3<f64>) -> [Vector3<f64>; 3] {
    let u = Vector3::new(mean.x, mean.y, 0.0).normalize();
    let w = Vector3::z();
    [u, w.cross(&u), w]
}

/// A record of the turbulence components (u, v, w) at fixed altitude: `n` samples every `dt`.
fn record(field: &WindField, altitude: f64, dt: f64, n: usize) -> [Vec<f64>; 3] {
    let mean = field.params().mean_wind;
    let axes = uvw_axes(&mean);
    let pos = Vector3::new(10.0, -5.0, -altitude);
    let mut out: [Vec<f64>; 3] = Default::default();
    for i in 0..n {
        let d = field.velocity(i as f64 * dt, &pos) - mean;
        for (o, a) in out.iter_mut().zip(&axes) {
            o.push(d.dot(a));
        }
    }
    out
}

fn mean_var(x: &[f64]) -> (f64, f64) {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    let v = x.iter().map(|y| (y - m) * (y - m)).sum::<f64>() / x.len() as f64;
    (m, v)
}

/// Sample autocorrelation coefficient at a lag of `lag` samples.
fn autocorr(x: &[f64], lag: usize) -> f64 {
    let (m, v) = mean_var(x);
    let n = x.len() - lag;
    let c = (0..n).map(|i| (x[i] - m) * (x[i + lag] - m)).sum::<f64>() / n as f64;
    c / v
}

/// Dryden correlation functions (MIL-F-8785C): u `e^{−s}`, v and w `(1 − s/2) e^{−s}`, s = Vτ/L.
fn dryden_rho(axis: usize, s: f64) -> f64 {
    if axis == 0 {
        (-s).exp()
    } else {
        (1.0 - 0.5 * s) * (-s).exp()
    }
}

#[test]
fn all_off_is_zero() {
    let f = WindField::new(&WindParams::default()).unwrap();
    for t in [0.0, 0.5, 10.0, 1e4] {
        for z in [0.0, -50.0, 5.0, -1e6] {
            assert_eq!(f.velocity(t, &Vector3::new(1.0, 2.0, z)), Vector3::zeros());
        }
    }
}

#[test]
fn mean_only_is_mean() {
    let mean = Vector3::new(-2.0, 3.5, 0.4);
    let f = WindField::new(&WindParams {
        mean_wind: mean,
        ..WindParams::default()
    })
    .unwrap();
    for t in [0.0, 1.25, 300.0] {
        assert_eq!(f.velocity(t, &Vector3::new(0.0, 0.0, -80.0)), mean);
    }
}

#[test]
fn same_seed_reproduces_different_seed_differs() {
    let a = WindField::new(&turbulent(7, W20_MODERATE)).unwrap();
    let b = WindField::new(&turbulent(7, W20_MODERATE)).unwrap();
    let c = WindField::new(&turbulent(8, W20_MODERATE)).unwrap();
    let pos = Vector3::new(0.0, 0.0, -30.0);
    let mut max_diff = 0.0_f64;
    for i in 0..200 {
        let t = 0.37 * i as f64;
        assert_eq!(a.velocity(t, &pos), b.velocity(t, &pos));
        max_diff = max_diff.max((a.velocity(t, &pos) - c.velocity(t, &pos)).norm());
    }
    assert!(
        max_diff > 0.5,
        "seeds 7 and 8 gave nearly the same wind ({max_diff})"
    );
    // The three axes are drawn from different streams: not copies of each other.
    let r = record(&a, 30.0, 0.1, 500);
    assert_ne!(r[0], r[1]);
    assert_ne!(r[1], r[2]);
}

#[test]
fn stateless_in_time_order() {
    // Evaluation order does not matter (an ME solver steps back and forth).
    let f = WindField::new(&turbulent(3, W20_LIGHT)).unwrap();
    let pos = Vector3::new(0.0, 0.0, -40.0);
    let ts: Vec<f64> = (0..100).map(|i| 0.013 * i as f64).collect();
    let fwd: Vec<_> = ts.iter().map(|&t| f.velocity(t, &pos)).collect();
    let bwd: Vec<_> = ts.iter().rev().map(|&t| f.velocity(t, &pos)).collect();
    assert!(fwd.iter().eq(bwd.iter().rev()));
    let g = f.clone();
    assert_eq!(g.velocity(1.5, &pos), f.velocity(1.5, &pos));
}

#[test]
fn psd_is_one_sided_with_variance_sigma_squared() {
    // ∫₀^∞ Φ dω = σ² (one-sided in ω, rad/s): midpoint rule in x = atan(Lω/V) space.
    let (sigma, len, v) = (1.7, 120.0, 12.0);
    for axis in 0..3 {
        let n = 200_000;
        let mut total = 0.0;
        for i in 0..n {
            // ω = (V/L) tan θ, dω = (V/L) sec²θ dθ, θ ∈ (0, π/2)
            let th = (i as f64 + 0.5) / n as f64 * std::f64::consts::FRAC_PI_2;
            let w = v / len * th.tan();
            let dw = v / len / th.cos().powi(2) * std::f64::consts::FRAC_PI_2 / n as f64;
            total += dryden_psd(axis, w, sigma, len, v) * dw;
        }
        assert!(
            (total / (sigma * sigma) - 1.0).abs() < 1e-6,
            "axis {axis}: ∫Φ/σ² = {}",
            total / (sigma * sigma)
        );
        assert!((dryden_cumulative(axis, 1e12, len, v) - 1.0).abs() < 1e-9);
        // Cumulative is the integral of the PSD (check the derivative at one point).
        let (w, h) = (0.3, 1e-6);
        let d = (dryden_cumulative(axis, w + h, len, v) - dryden_cumulative(axis, w - h, len, v))
            / (2.0 * h);
        assert!((d * sigma * sigma - dryden_psd(axis, w, sigma, len, v)).abs() < 1e-6);
    }
}

#[test]
fn sample_variance_matches_sigma_squared_at_50_m() {
    // 2000 s at 0.05 s, three seeds; each axis within 15 % of σ².
    for seed in [1, 2, 3] {
        let f = WindField::new(&turbulent(seed, W20_MODERATE)).unwrap();
        let sigma = f.turbulence_sigma(50.0);
        let r = record(&f, 50.0, 0.05, 40_000);
        let mut ratios = [0.0; 3];
        for axis in 0..3 {
            let (_, var) = mean_var(&r[axis]);
            ratios[axis] = var / (sigma[axis] * sigma[axis]);
        }
        eprintln!("seed {seed}: sample var / σ² (u, v, w) = {ratios:.3?}");
        for (axis, ratio) in ratios.iter().enumerate() {
            assert!(
                (ratio - 1.0).abs() < 0.15,
                "seed {seed} axis {axis}: variance ratio {ratio}"
            );
        }
    }
}

/// First lag (s, linear interpolation) at which a correlation sequence drops below `level`.
fn crossing(rho: &[f64], dt: f64, level: f64) -> f64 {
    let i = rho
        .iter()
        .position(|&r| r < level)
        .expect("correlation never drops");
    let (a, b) = (rho[i - 1], rho[i]);
    ((i - 1) as f64 + (a - level) / (a - b)) * dt
}

#[test]
fn correlation_is_consistent_with_dryden_scale_lengths() {
    // Ensemble of 8 seeds, 2000 s records at 0.1 s, 50 m altitude. The mean sample
    // autocorrelation must match the Dryden correlation functions at lags of ¼, ½, 1 and 2 L/V
    // within 0.05, and the lag where it drops to 1/e (theory: s = Vτ/L = 1 for u, 0.625 for v,
    // w) must give L within 10 %. One record alone scatters by ~10 % in L (60 seeds).
    let altitude = 50.0;
    let (dt, n, seeds) = (0.1, 20_000, 1..=8u64);
    let s_e = [1.0, 0.625_2, 0.625_2];
    let probe = WindField::new(&turbulent(1, W20_LIGHT)).unwrap();
    let v = probe.turbulence_airspeed();
    let lens = probe.turbulence_length(altitude);
    let max_lag = [0, 1, 2].map(|a| (2.5 * lens[a] / v / dt) as usize);
    let mut rho: [Vec<f64>; 3] = [0, 1, 2].map(|a| vec![0.0; max_lag[a] + 1]);
    let count = seeds.clone().count() as f64;
    for seed in seeds {
        let r = record(
            &WindField::new(&turbulent(seed, W20_LIGHT)).unwrap(),
            altitude,
            dt,
            n,
        );
        for axis in 0..3 {
            for (lag, acc) in rho[axis].iter_mut().enumerate() {
                *acc += autocorr(&r[axis], lag) / count;
            }
        }
    }
    for axis in 0..3 {
        let tl = lens[axis] / v; // L/V, s
        let mut worst = 0.0_f64;
        for k in [0.25, 0.5, 1.0, 2.0] {
            let lag = (k * tl / dt).round() as usize;
            let err = (rho[axis][lag] - dryden_rho(axis, lag as f64 * dt / tl)).abs();
            worst = worst.max(err);
        }
        let l_hat = crossing(&rho[axis], dt, (-1.0_f64).exp()) / s_e[axis] * v;
        eprintln!(
            "axis {axis}: L = {:.1} m (L/V = {tl:.2} s), max |ρ̄ − ρ| = {worst:.3}, \
             L from 1/e crossing = {l_hat:.1} m (ratio {:.3})",
            lens[axis],
            l_hat / lens[axis]
        );
        assert!(worst < 0.05, "axis {axis}: |ρ̄ − ρ| = {worst}");
        assert!(
            (l_hat / lens[axis] - 1.0).abs() < 0.1,
            "axis {axis}: L estimate {l_hat} vs {}",
            lens[axis]
        );
    }
}

#[test]
fn sigma_and_length_follow_the_low_altitude_law() {
    let f = WindField::new(&turbulent(1, W20_LIGHT)).unwrap();
    assert!((W20_LIGHT - 15.0 * KNOT).abs() < 1e-12 && (KNOT - 0.514_444).abs() < 1e-6);
    assert!((W20_MODERATE / W20_LIGHT - 2.0).abs() < 1e-12);
    assert!((W20_SEVERE / W20_LIGHT - 3.0).abs() < 1e-12);
    for h_m in [5.0, 20.0, 50.0, 150.0, 300.0] {
        let h = h_m / FOOT;
        let sw = 0.1 * W20_LIGHT;
        let su = sw / (0.177 + 0.000823 * h).powf(0.4);
        let s = f.turbulence_sigma(h_m);
        assert!(
            (s - Vector3::new(su, su, sw)).norm() < 1e-12,
            "h = {h_m} m: {s}"
        );
        let lu = h / (0.177 + 0.000823 * h).powf(1.2) * FOOT;
        let l = f.turbulence_length(h_m);
        assert!(
            (l - Vector3::new(lu, lu, h_m)).norm() < 1e-9,
            "h = {h_m} m: {l}"
        );
    }
    // At 1000 ft the model is isotropic: σu = σw, Lu = Lw = 1000 ft.
    let s = f.turbulence_sigma(1000.0 * FOOT);
    assert!((s.x - s.z).abs() < 1e-12);
    let l = turbulence_length_law(1000.0 * FOOT);
    assert!((l.x - 1000.0 * FOOT).abs() < 1e-9);
    // Clamped outside [10, 1000] ft.
    assert_eq!(f.turbulence_sigma(-5.0), f.turbulence_sigma(10.0 * FOOT));
    assert_eq!(f.turbulence_sigma(1e9), f.turbulence_sigma(1000.0 * FOOT));

    // The generated wind follows the law too: u variance ratio at 10 m vs 250 m.
    for h_m in [10.0, 250.0] {
        let r = record(&f, h_m, 0.05, 40_000);
        let sigma = f.turbulence_sigma(h_m);
        for axis in [0, 2] {
            let (_, var) = mean_var(&r[axis]);
            let ratio = var / (sigma[axis] * sigma[axis]);
            eprintln!("h = {h_m} m axis {axis}: sample var / σ² = {ratio:.3}");
            assert!(
                (ratio - 1.0).abs() < 0.2,
                "h = {h_m} m axis {axis}: {ratio}"
            );
        }
    }
}

#[test]
fn smooth_in_time_and_altitude() {
    let f = WindField::new(&turbulent(5, W20_SEVERE)).unwrap();
    let pos = Vector3::new(0.0, 0.0, -60.0);
    // |dw/dt| is bounded by Σ A_k ω_k; a 1 µs step moves the wind by micrometres per second.
    for i in 0..100 {
        let t = 1.7 * i as f64;
        let d = (f.velocity(t + 1e-6, &pos) - f.velocity(t, &pos)).norm();
        assert!(d < 1e-3, "jump {d} at t = {t}");
        let dz =
            (f.velocity(t, &(pos + Vector3::new(0.0, 0.0, 1e-4))) - f.velocity(t, &pos)).norm();
        assert!(dz < 1e-4, "altitude jump {dz} at t = {t}");
        // Horizontal position does not matter (frozen, temporal spectrum).
        let far = Vector3::new(500.0, -300.0, pos.z);
        assert_eq!(f.velocity(t, &far), f.velocity(t, &pos));
    }
}

#[test]
fn gust_profile() {
    let amp = Vector3::new(2.0, -1.0, 0.5);
    let (t0, d) = (3.0, 2.0);
    let p = WindParams {
        gust_amplitude: amp,
        gust_start: t0,
        gust_duration: d,
        ..WindParams::default()
    };
    let f = WindField::new(&p).unwrap();
    let o = Vector3::new(0.0, 0.0, -20.0);
    assert!(
        (f.velocity(t0 + 0.5 * d, &o) - amp).norm() < 1e-15,
        "peak at mid-duration"
    );
    assert!((f.velocity(t0 + 0.25 * d, &o) - amp * 0.5).norm() < 1e-12);
    for t in [0.0, t0 - 1e-9, t0 + d + 1e-9, 100.0] {
        assert_eq!(f.velocity(t, &o), Vector3::zeros(), "t = {t}");
    }
    // Continuous at both ends: zero at the ends, O(ε²) just inside.
    assert!(f.velocity(t0, &o).norm() < 1e-15);
    assert!(f.velocity(t0 + d, &o).norm() < 1e-12);
    let eps = 1e-6;
    assert!(f.velocity(t0 + eps, &o).norm() < 1e-10);
    assert!(f.velocity(t0 + d - eps, &o).norm() < 1e-10);
    // Never exceeds the amplitude.
    for i in 0..=1000 {
        let g = one_minus_cosine_gust(&amp, t0, d, t0 + d * i as f64 / 1000.0);
        assert!(g.norm() <= amp.norm() * (1.0 + 1e-15));
    }
    // Zero duration or zero amplitude: off.
    assert_eq!(one_minus_cosine_gust(&amp, t0, 0.0, t0), Vector3::zeros());
    let off = WindField::new(&WindParams {
        gust_amplitude: Vector3::zeros(),
        ..p.clone()
    })
    .unwrap();
    assert_eq!(off.velocity(t0 + 0.5 * d, &o), Vector3::zeros());
    // Gust adds to mean wind and turbulence.
    let mut all = turbulent(4, W20_LIGHT);
    all.gust_amplitude = amp;
    all.gust_start = t0;
    all.gust_duration = d;
    let with = WindField::new(&all).unwrap();
    all.gust_amplitude = Vector3::zeros();
    let without = WindField::new(&all).unwrap();
    let t = t0 + 0.5 * d;
    assert!((with.velocity(t, &o) - without.velocity(t, &o) - amp).norm() < 1e-12);
}

#[test]
fn no_nan_at_any_altitude() {
    let f = WindField::new(&turbulent(9, W20_SEVERE)).unwrap();
    let ground = f.velocity(12.0, &Vector3::new(0.0, 0.0, 0.0));
    for z in [0.0, 1.0, 100.0, -1e6, -1e12, 1e12, f64::MAX, -f64::MAX] {
        for t in [0.0, 12.0, 1e5] {
            let w = f.velocity(t, &Vector3::new(0.0, 0.0, z));
            assert!(w.iter().all(|x| x.is_finite()), "z = {z}, t = {t}: {w}");
        }
    }
    // Below 10 ft (and under ground) the 10 ft turbulence is used.
    assert_eq!(f.velocity(12.0, &Vector3::new(0.0, 0.0, 50.0)), ground);
    assert!(f.turbulence_sigma(f64::NAN).iter().all(|x| x.is_finite()));
}

#[test]
fn any_component_count_keeps_the_variance() {
    // The band powers are exact integrals with the tails folded in: Σ A_k²/2 = σ² for any N.
    for n in [1, 8, 1024] {
        let f = WindField::new(&WindParams {
            components: n,
            ..turbulent(11, W20_LIGHT)
        })
        .unwrap();
        let sigma = f.turbulence_sigma(50.0);
        let r = record(&f, 50.0, 0.05, 40_000);
        let (_, var) = mean_var(&r[2]);
        let ratio = var / (sigma.z * sigma.z);
        eprintln!("N = {n}: w sample var / σ² = {ratio:.3}");
        assert!((ratio - 1.0).abs() < 0.2, "N = {n}: {ratio}");
    }
}

#[test]
fn north_axis_in_calm_mean_wind() {
    // Without mean wind u is north: the u record is the north component.
    let p = WindParams {
        turbulence_w20: W20_LIGHT,
        ..WindParams::default()
    };
    let f = WindField::new(&p).unwrap();
    let g = WindField::new(&WindParams {
        mean_wind: Vector3::new(0.0, 5.0, 0.0),
        ..p.clone()
    })
    .unwrap();
    let pos = Vector3::new(0.0, 0.0, -50.0);
    for i in 0..50 {
        let t = 0.9 * i as f64;
        let a = f.velocity(t, &pos);
        let b = g.velocity(t, &pos) - Vector3::new(0.0, 5.0, 0.0);
        // Mean wind east: u (north in calm air) now points east, v (east) points south.
        assert!((b.y - a.x).abs() < 1e-12 && (b.x + a.y).abs() < 1e-12);
        assert!((b.z - a.z).abs() < 1e-12);
    }
}

fn rejected(p: WindParams) -> (&'static str, String) {
    let e = p.validate().unwrap_err();
    assert_eq!(WindField::new(&p).unwrap_err(), e);
    let msg = e.to_string();
    match e {
        WindError::InvalidParameter { field, .. } => (field, msg),
    }
}

#[test]
fn validate_names_field_and_value() {
    WindParams::default().validate().unwrap();
    let d = WindParams::default;
    let cases: Vec<(WindParams, &str, &str)> = vec![
        (
            WindParams {
                components: 0,
                ..d()
            },
            "components",
            "0",
        ),
        (
            WindParams {
                components: 2000,
                ..d()
            },
            "components",
            "2000",
        ),
        (
            WindParams {
                turbulence_w20: -1.0,
                ..d()
            },
            "turbulence_w20",
            "-1",
        ),
        (
            WindParams {
                turbulence_w20: f64::NAN,
                ..d()
            },
            "turbulence_w20",
            "NaN",
        ),
        // Finite but beyond any turbulence: σ² = (0.1 W20)² would overflow.
        (
            WindParams {
                turbulence_w20: 1e308,
                ..d()
            },
            "turbulence_w20",
            "must be in [0, 50] m/s",
        ),
        (
            WindParams {
                gust_amplitude: Vector3::new(0.0, 0.0, -151.0),
                ..d()
            },
            "gust_amplitude",
            "must be in [-150, 150]",
        ),
        (
            WindParams {
                turbulence_airspeed: -3.0,
                ..d()
            },
            "turbulence_airspeed",
            "-3",
        ),
        (
            WindParams {
                mean_wind: Vector3::new(1.0, f64::INFINITY, 0.0),
                ..d()
            },
            "mean_wind",
            "inf",
        ),
        (
            WindParams {
                gust_amplitude: Vector3::new(f64::NAN, 0.0, 0.0),
                ..d()
            },
            "gust_amplitude",
            "NaN",
        ),
        (
            WindParams {
                gust_start: f64::NAN,
                ..d()
            },
            "gust_start",
            "NaN",
        ),
        (
            WindParams {
                gust_duration: -0.5,
                ..d()
            },
            "gust_duration",
            "-0.5",
        ),
    ];
    for (p, name, value) in cases {
        let (field, msg) = rejected(p);
        assert_eq!(field, name, "{msg}");
        assert!(
            msg.contains(&format!("`{name}`")) && msg.contains(value),
            "{msg}"
        );
    }
}
