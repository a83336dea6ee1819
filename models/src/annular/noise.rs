//! Colored noise on the wing coefficients, eq. (17)–(18): `C(α, t) = C̄(α) + η(t)` with `η` a
//! first-order Gauss–Markov (Ornstein–Uhlenbeck) process.
//!
//! Eq. (18) prints `η̇ = τ η + η_u`; with τ = 0.02 s a time constant (eq. (23) uses
//! `a = 1 − T_s/τ`), the stable process meant is `η̇ = −η/τ + η_u`. Its scale is set by the
//! stationary standard deviation σ; [`NOISE_STD`](super::params::NOISE_STD) explains how
//! σ = 0.032 follows from Table 2 (eq. (23)–(25) print an inconsistent `T_s` scaling).
//!
//! # Exact discretisation
//! Over any step `dt` the OU process is exactly
//! `η(t + dt) = φ η(t) + σ √(1 − φ²) ξ`, `φ = e^{−dt/τ}`, `ξ ~ N(0, 1)`,
//! so variance (σ²) and autocorrelation (`e^{−|lag|/τ}`) do not depend on the step. The
//! process starts in its stationary distribution, so it is stationary from t = 0.
//!
//! # Reproducibility
//! The normal draw of step `k` comes from a `Pcg64` seeded by a SplitMix64 hash of
//! `(seed, k)` (a counter-based generator, as in `sensors.rs`): the whole state is
//! `(value, k)` plus the parameters, plain data that serialises, so an FMU can save and
//! restore it (`fmi2Get/SetFMUstate`, serialisation) and a restored run continues bit-exactly.

use rand::Rng;
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

use super::params::{AnnularParams, ParamError, invalid};
use crate::limits;

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
#[inline]
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// One standard normal for draw `k` of stream `seed` (Box–Muller; rand 0.9 has no normal
/// distribution without `rand_distr`; `1 − U` keeps the logarithm's argument in (0, 1]).
fn standard_normal(seed: u64, k: u64) -> f64 {
    let s = splitmix64(seed);
    let hi = splitmix64(s ^ splitmix64(k));
    let lo = splitmix64(hi ^ s.rotate_left(29));
    let mut rng = Pcg64::new(((hi as u128) << 64) | lo as u128, 0xA076_1D64_78BD_642F);
    let u1 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A seedable, switchable first-order Gauss–Markov process (eq. (18)) with time constant τ
/// and stationary standard deviation σ, simulated exactly for any step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ColoredNoise {
    tau: f64,
    std: f64,
    seed: u64,
    enabled: bool,
    value: f64,
    /// Index of the next normal draw (draw 0 set the initial value).
    draws: u64,
}

impl ColoredNoise {
    /// A process with time constant `tau` (s, in [`limits::TIME_CONSTANT`]) and stationary
    /// standard deviation `std` (in [`limits::COEFFICIENT_NOISE_STD`]), its draws seeded by
    /// `seed`. When `enabled` is false the value is
    /// exactly 0 forever. The initial value is a draw from the stationary distribution
    /// N(0, σ²).
    pub fn new(tau: f64, std: f64, seed: u64, enabled: bool) -> Result<Self, ParamError> {
        limits::check(tau, &limits::TIME_CONSTANT, "s")
            .map_err(|r| invalid("wing_noise_time_constant", tau.to_string(), r))?;
        limits::check(std, &limits::COEFFICIENT_NOISE_STD, "")
            .map_err(|r| invalid("wing_noise_std", std.to_string(), r))?;
        let value = if enabled {
            std * standard_normal(seed, 0)
        } else {
            0.0
        };
        Ok(Self {
            tau,
            std,
            seed,
            enabled,
            value,
            draws: 1,
        })
    }

    /// Advances the process by `dt` seconds and returns the new value. `dt ≤ 0` or non-finite
    /// leaves it unchanged (and draws nothing). Disabled: always exactly 0.
    pub fn step(&mut self, dt: f64) -> f64 {
        if !(self.enabled && dt.is_finite() && dt > 0.0) {
            return self.value;
        }
        let phi = (-dt / self.tau).exp();
        // √(1 − φ²) via exp_m1 keeps precision for dt ≪ τ.
        let gain = self.std * (-(-2.0 * dt / self.tau).exp_m1()).sqrt();
        self.value = phi * self.value + gain * standard_normal(self.seed, self.draws);
        self.draws += 1;
        self.value
    }

    /// The current value η.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// Whether the process is switched on.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Time constant τ, s.
    pub fn time_constant(&self) -> f64 {
        self.tau
    }

    /// Stationary standard deviation σ.
    pub fn std_dev(&self) -> f64 {
        self.std
    }
}

/// The noise values `η_{C_WL}`, `η_{C_WD}`, `η_{C_WP}` added to the mean coefficients in
/// eq. (17). `Default` is zero: the mean model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WingCoefficientNoise {
    pub lift: f64,
    pub drag: f64,
    pub moment: f64,
}

/// The three independent coefficient noise processes of eq. (17) ("a similar approach is used
/// for the remaining coefficients"), with Table 2's common τ and σ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WingNoise {
    pub lift: ColoredNoise,
    pub drag: ColoredNoise,
    pub moment: ColoredNoise,
}

impl WingNoise {
    /// Three processes with the same `tau` and `std`; their draws come from independent
    /// streams derived from `seed`.
    pub fn new(tau: f64, std: f64, seed: u64, enabled: bool) -> Result<Self, ParamError> {
        let sub = |k: u64| splitmix64(seed ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03));
        Ok(Self {
            lift: ColoredNoise::new(tau, std, sub(1), enabled)?,
            drag: ColoredNoise::new(tau, std, sub(2), enabled)?,
            moment: ColoredNoise::new(tau, std, sub(3), enabled)?,
        })
    }

    /// The processes of `p` (`wing_noise_time_constant`, `wing_noise_std`).
    pub fn from_params(p: &AnnularParams, seed: u64, enabled: bool) -> Result<Self, ParamError> {
        Self::new(p.wing_noise_time_constant, p.wing_noise_std, seed, enabled)
    }

    /// Advances all three by `dt` and returns the new values.
    pub fn step(&mut self, dt: f64) -> WingCoefficientNoise {
        WingCoefficientNoise {
            lift: self.lift.step(dt),
            drag: self.drag.step(dt),
            moment: self.moment.step(dt),
        }
    }

    /// The current values.
    pub fn value(&self) -> WingCoefficientNoise {
        WingCoefficientNoise {
            lift: self.lift.value(),
            drag: self.drag.value(),
            moment: self.moment.value(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn run(dt: f64, n: usize, seed: u64) -> Vec<f64> {
        let mut x = ColoredNoise::new(0.02, 0.032, seed, true).unwrap();
        let mut out = Vec::with_capacity(n);
        out.push(x.value());
        for _ in 1..n {
            out.push(x.step(dt));
        }
        out
    }

    fn mean_var(x: &[f64]) -> (f64, f64) {
        let n = x.len() as f64;
        let m = x.iter().sum::<f64>() / n;
        (m, x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / n)
    }

    fn autocorrelation(x: &[f64], lag: usize) -> f64 {
        let (m, v) = mean_var(x);
        let n = x.len() - lag;
        (0..n).map(|i| (x[i] - m) * (x[i + lag] - m)).sum::<f64>() / (n as f64 * v)
    }

    #[test]
    fn variance_and_autocorrelation_match_tau_and_sigma() {
        // dt = 5 ms: φ = e^{−0.25} = 0.7788. 400 000 samples ≈ 2000 s ≈ 10⁵ τ, so the
        // relative standard error of the variance is ≈ √(2 · 2τ/T) ≈ 0.6 % and that of the
        // autocorrelations ≈ 0.2 %; the tolerances are several times that.
        let x = run(0.005, 400_000, 7);
        let (m, v) = mean_var(&x);
        assert!(m.abs() < 0.032 * 0.02, "mean {m}");
        assert_relative_eq!(v.sqrt(), 0.032, max_relative = 0.02);
        assert_relative_eq!(autocorrelation(&x, 1), (-0.25_f64).exp(), epsilon = 0.01);
        // Lag τ (4 steps): e^{−1}.
        assert_relative_eq!(autocorrelation(&x, 4), (-1.0_f64).exp(), epsilon = 0.01);
    }

    #[test]
    fn statistics_do_not_depend_on_the_step() {
        // Same record length in time (1000 s), steps 1 ms and 20 ms = τ.
        for (dt, n) in [(0.001, 1_000_000), (0.02, 50_000)] {
            let x = run(dt, n, 11);
            let (_, v) = mean_var(&x);
            assert_relative_eq!(v.sqrt(), 0.032, max_relative = 0.03);
            let lag = (0.02 / dt).round() as usize;
            assert_relative_eq!(autocorrelation(&x, lag), (-1.0_f64).exp(), epsilon = 0.02);
        }
    }

    #[test]
    fn disabled_is_exactly_zero() {
        let mut x = ColoredNoise::new(0.02, 0.5, 3, false).unwrap();
        assert_eq!(x.value(), 0.0);
        for _ in 0..1000 {
            assert_eq!(x.step(0.01), 0.0);
        }
        let mut w = WingNoise::new(0.02, 0.5, 3, false).unwrap();
        assert_eq!(w.step(0.01), WingCoefficientNoise::default());
    }

    #[test]
    fn same_seed_same_sequence_and_restored_state_continues() {
        assert_eq!(run(0.003, 500, 42), run(0.003, 500, 42));
        assert_ne!(run(0.003, 500, 42), run(0.003, 500, 43));
        let mut a = ColoredNoise::new(0.02, 0.03, 9, true).unwrap();
        for _ in 0..100 {
            a.step(0.002);
        }
        let saved = a.clone();
        let tail: Vec<f64> = (0..50).map(|_| a.step(0.002)).collect();
        let mut b = saved;
        let again: Vec<f64> = (0..50).map(|_| b.step(0.002)).collect();
        assert_eq!(tail, again);
    }

    #[test]
    fn zero_or_bad_step_leaves_the_value() {
        let mut a = ColoredNoise::new(0.02, 0.03, 1, true).unwrap();
        let v = a.value();
        assert_eq!(a.step(0.0), v);
        assert_eq!(a.step(-1.0), v);
        assert_eq!(a.step(f64::NAN), v);
    }

    #[test]
    fn bad_parameters_are_errors() {
        assert!(ColoredNoise::new(0.0, 0.1, 1, true).is_err());
        assert!(ColoredNoise::new(f64::NAN, 0.1, 1, true).is_err());
        assert!(ColoredNoise::new(0.02, -0.1, 1, true).is_err());
        assert!(ColoredNoise::new(0.02, f64::INFINITY, 1, true).is_err());
    }

    #[test]
    fn the_three_coefficient_noises_are_independent() {
        let p = AnnularParams::white();
        let mut w = WingNoise::from_params(&p, 5, true).unwrap();
        let n = 100_000;
        let mut s = [[0.0; 3]; 3];
        for _ in 0..n {
            let v = w.step(0.02);
            let a = [v.lift, v.drag, v.moment];
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] += a[i] * a[j];
                }
            }
        }
        let sd = p.wing_noise_std;
        for (i, row) in s.iter().enumerate() {
            assert_relative_eq!((row[i] / n as f64).sqrt(), sd, max_relative = 0.03);
            for (j, sij) in row.iter().enumerate() {
                if i != j {
                    let rho = sij / (row[i] * s[j][j]).sqrt();
                    assert!(rho.abs() < 0.03, "corr {i}{j} = {rho}");
                }
            }
        }
    }
}
