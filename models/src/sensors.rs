//! State measurement with seeded Gaussian noise (the `sensors` unit; the "nominal" profile of
//! ARCHITECTURE.md §10: position 2 cm, velocity 5 cm/s, attitude 0.5°).
//!
//! The noise is a stateless function of `(seed, sample index k)`: each sample seeds its own
//! `Pcg64` from a SplitMix64 hash of the pair (a counter-based generator), so a Co-Simulation
//! and a Model-Exchange run, a rerun, or a restored FMU state see the same noise at the same
//! sample, and samples may be evaluated in any order (ARCHITECTURE.md §3.6: every run a pure
//! function of its seed). Channels are independent draws of the same generator, in the fixed
//! order position, velocity, attitude, angular velocity (x, y, z each), drawn whether or not a
//! σ is zero so that changing one σ does not change the others' noise.
//!
//! With `correlation_time` τ > 0 the noise is a first-order Gauss–Markov process instead of
//! white: `η_k = a η_{k−1} + √(1 − a²) z_k`, `a = exp(−T/τ)`, started in its stationary
//! distribution, with the same σ. That is the error of a state estimator's output (what a
//! controller actually sees), which is correlated over the filter's time constant; the white
//! case (τ = 0) is `η_k = z_k`, the stateless [`measure`]. [`Sensor`] carries η.
//!
//! Attitude noise is a small body-frame rotation, `q_meas = q ⊗ Exp(n)`, `n ~ N(0, σ² I)`
//! (rotation vector, rad): the error an estimator reports about its own body axes.
//!
//! The airspeed sensor is a pitot on the nose (Hong Hu carries "a uniaxial airspeed sensor",
//! Lu et al. 2023 §8.1): it reads the airspeed along the body x axis, `x_bᵀ (v − w)` with `w`
//! the wind at the vehicle, plus a constant bias and its own noise. The reading is signed: a
//! real pitot senses the dynamic pressure, which is the same for flow from the nose and has no
//! meaning for flow from behind, where a user should not trust it. Its noise is the 13th draw
//! of the sample's generator, after the twelve of the state, so the state's noise is the same
//! with or without it.

use nalgebra::{UnitQuaternion, Vector3};
use rand::Rng;
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

use crate::limits;
use crate::rigid_body::RigidBodyState;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// A measured state: the same fields as the truth (the FMU names them `*_measured`).
pub type Measured = RigidBodyState;

/// A parameter that failed [`SensorParams::validate`]; names the field and its value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SensorError {
    #[error("invalid sensor parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

/// Noise standard deviations (per axis) and the seed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorParams {
    /// Position noise σ, m, per world axis.
    pub position_std: f64,
    /// Velocity noise σ, m/s, per world axis.
    pub velocity_std: f64,
    /// Attitude noise σ, rad, per body axis of the rotation vector.
    pub attitude_std: f64,
    /// Body angular-velocity noise σ, rad/s, per axis.
    pub angular_velocity_std: f64,
    /// Seed of the noise sequence.
    pub seed: u64,
    /// Correlation time τ of the noise, s; 0 = white.
    #[serde(default)]
    pub correlation_time: f64,
    /// Airspeed (pitot) noise σ, m/s.
    #[serde(default)]
    pub airspeed_std: f64,
    /// Constant bias of the airspeed reading, m/s.
    #[serde(default)]
    pub airspeed_bias: f64,
}

impl Default for SensorParams {
    /// No noise ("ideal" profile): the truth passes through exactly.
    fn default() -> Self {
        Self {
            position_std: 0.0,
            velocity_std: 0.0,
            attitude_std: 0.0,
            angular_velocity_std: 0.0,
            seed: 1,
            correlation_time: 0.0,
            airspeed_std: 0.0,
            airspeed_bias: 0.0,
        }
    }
}

impl SensorParams {
    /// The "nominal" profile (ARCHITECTURE.md §10): 2 cm, 5 cm/s, 0.5°, 0.5 °/s on the body
    /// rates and 0.2 m/s on the airspeed. The rate σ is our choice: an MPU-class gyro (noise density ≈ 0.01 °/s/√Hz, the PX4
    /// Mini's class of IMU) gives ≈ 0.1 °/s RMS over a 100 Hz band; ×5 for propeller vibration left
    /// after filtering (Lu et al. §8.1 had to add notch filters for it). The airspeed σ is an
    /// estimate too: a digital differential-pressure sensor of the MS4525DO class (PX4's
    /// usual airspeed sensor) resolves ≈ 1 Pa, 0.1 m/s at 10 m/s; ×2 for the probe's
    /// installation and the propeller wash over the nose.
    pub fn nominal(seed: u64) -> Self {
        Self {
            position_std: 0.02,
            velocity_std: 0.05,
            attitude_std: 0.5 * DEG,
            angular_velocity_std: 0.5 * DEG,
            seed,
            correlation_time: 0.0,
            airspeed_std: 0.2,
            airspeed_bias: 0.0,
        }
    }

    /// Every σ in [`limits::NOISE_STD`], `correlation_time` in
    /// [`limits::FILTER_TIME_CONSTANT`] (0 = white); the error names the field.
    pub fn validate(&self) -> Result<(), SensorError> {
        for (field, v, range, unit) in [
            ("position_std", self.position_std, &limits::NOISE_STD, "m"),
            ("velocity_std", self.velocity_std, &limits::NOISE_STD, "m/s"),
            ("attitude_std", self.attitude_std, &limits::NOISE_STD, "rad"),
            (
                "angular_velocity_std",
                self.angular_velocity_std,
                &limits::NOISE_STD,
                "rad/s",
            ),
            (
                "correlation_time",
                self.correlation_time,
                &limits::FILTER_TIME_CONSTANT,
                "s",
            ),
            ("airspeed_std", self.airspeed_std, &limits::NOISE_STD, "m/s"),
            ("airspeed_bias", self.airspeed_bias, &limits::WIND, "m/s"),
        ] {
            limits::check(v, range, unit).map_err(|reason| SensorError::InvalidParameter {
                field,
                value: v.to_string(),
                reason,
            })?;
        }
        Ok(())
    }
}

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
#[inline]
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The generator of sample `k`: a 128-bit PCG state hashed from `(seed, k)`.
fn sample_rng(seed: u64, k: u64) -> Pcg64 {
    let s = splitmix64(seed);
    let hi = splitmix64(s ^ splitmix64(k));
    let lo = splitmix64(hi ^ s.rotate_left(29));
    Pcg64::new(((hi as u128) << 64) | lo as u128, 0x5851_F42D_4C95_7F2D)
}

/// Draws per sample: twelve for the state, one for the airspeed and its Box–Muller partner.
const DRAWS: usize = 14;

/// Standard normals by Box–Muller (rand 0.9 has no normal distribution without `rand_distr`);
/// `1 − U` keeps the logarithm's argument in (0, 1].
fn normals(rng: &mut Pcg64) -> [f64; DRAWS] {
    let mut z = [0.0; DRAWS];
    for pair in z.chunks_exact_mut(2) {
        let u1 = 1.0 - rng.random::<f64>();
        let u2: f64 = rng.random();
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
        pair[0] = r * c;
        pair[1] = r * s;
    }
    z
}

#[inline]
fn add_noise(v: &Vector3<f64>, sigma: f64, z: &[f64]) -> Vector3<f64> {
    if sigma == 0.0 {
        *v
    } else {
        v + sigma * Vector3::new(z[0], z[1], z[2])
    }
}

/// The measurement of `truth` at sample `k` with white noise. Deterministic in
/// `(params.seed, k)`; a zero σ passes its channel through bit-exactly; the attitude stays a
/// unit quaternion.
pub fn measure(params: &SensorParams, k: u64, truth: &RigidBodyState) -> Measured {
    apply(params, &normals(&mut sample_rng(params.seed, k)), truth)
}

/// The pitot reading at sample `k` with white noise, in the wind `wind` (world NED, m/s):
/// `x_bᵀ (v − w)` + bias + noise.
pub fn measure_airspeed(
    params: &SensorParams,
    k: u64,
    truth: &RigidBodyState,
    wind: &Vector3<f64>,
) -> f64 {
    pitot(
        params,
        &normals(&mut sample_rng(params.seed, k)),
        truth,
        wind,
    )
}

/// `x_bᵀ (v − w)` plus the bias and `σ z₁₂`.
fn pitot(
    params: &SensorParams,
    z: &[f64; DRAWS],
    truth: &RigidBodyState,
    wind: &Vector3<f64>,
) -> f64 {
    let axial = (truth.attitude.inverse() * (truth.velocity - wind)).x;
    axial + params.airspeed_bias + params.airspeed_std * z[12]
}

/// `truth` plus the standard-normal noise `z` scaled by the σ of each channel.
fn apply(params: &SensorParams, z: &[f64; DRAWS], truth: &RigidBodyState) -> Measured {
    let attitude = if params.attitude_std == 0.0 {
        truth.attitude
    } else {
        let n = params.attitude_std * Vector3::new(z[6], z[7], z[8]);
        UnitQuaternion::new_normalize(
            (truth.attitude * UnitQuaternion::from_scaled_axis(n)).into_inner(),
        )
    };
    Measured {
        position: add_noise(&truth.position, params.position_std, &z[0..3]),
        velocity: add_noise(&truth.velocity, params.velocity_std, &z[3..6]),
        attitude,
        angular_velocity: add_noise(
            &truth.angular_velocity,
            params.angular_velocity_std,
            &z[9..12],
        ),
    }
}

/// A sensor sampled every `period`, with the noise state of the correlated case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensor {
    params: SensorParams,
    /// a = exp(−T/τ) (0 when white).
    decay: f64,
    /// η of the last sample, standard normal per channel; `None` before the first.
    eta: Option<[f64; DRAWS]>,
}

impl Sensor {
    /// Validates the parameters; `period` in [`limits::SAMPLE_PERIOD`].
    pub fn new(params: SensorParams, period: f64) -> Result<Self, SensorError> {
        params.validate()?;
        limits::check(period, &limits::SAMPLE_PERIOD, "s").map_err(|reason| {
            SensorError::InvalidParameter {
                field: "sample_period",
                value: period.to_string(),
                reason,
            }
        })?;
        let tau = params.correlation_time;
        Ok(Sensor {
            params,
            decay: if tau > 0.0 {
                (-period / tau).exp()
            } else {
                0.0
            },
            eta: None,
        })
    }

    /// The measurement at sample `k` (samples in increasing order). White noise equals
    /// [`measure`] exactly.
    pub fn measure(&mut self, k: u64, truth: &RigidBodyState) -> Measured {
        self.measure_with_airspeed(k, truth, &Vector3::zeros()).0
    }

    /// The measurement at sample `k` and the pitot reading in the wind `wind`. White noise
    /// equals [`measure`] and [`measure_airspeed`] exactly.
    pub fn measure_with_airspeed(
        &mut self,
        k: u64,
        truth: &RigidBodyState,
        wind: &Vector3<f64>,
    ) -> (Measured, f64) {
        let z = normals(&mut sample_rng(self.params.seed, k));
        let a = self.decay;
        let eta = match self.eta {
            Some(prev) if a > 0.0 => {
                let b = (1.0 - a * a).sqrt();
                std::array::from_fn(|i| a * prev[i] + b * z[i])
            }
            _ => z,
        };
        self.eta = Some(eta);
        (
            apply(&self.params, &eta, truth),
            pitot(&self.params, &eta, truth, wind),
        )
    }
}

/// Sample index of time `t` for a sensor sampled every `period` seconds from `t = 0`: the
/// nearest sample instant, so CS steps and ME event times that land on `n·period` up to
/// rounding agree. Negative or non-finite times give 0.
pub fn sample_index(t: f64, period: f64) -> u64 {
    let k = (t / period).round();
    if k.is_finite() && k > 0.0 {
        k as u64
    } else {
        0
    }
}
