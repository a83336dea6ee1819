//! Horizontal wind from a uniaxial airspeed sensor (the `wind_estimator` unit).
//!
//! Lu et al. 2023 §8.1: "only the wind speed components in the world frame X-Y plane is
//! estimated by an EKF that propagates a constant wind speed model based on the airspeed sensor
//! measurement and the vehicle inertial velocity and attitude" (after Johansen et al. 2015),
//! updated only while `‖v_a‖ > 5 m/s`.
//!
//! - State `w = (w_N, w_E)`, the horizontal wind in the world frame; the vertical wind is taken
//!   as 0.
//! - Process: the wind is constant up to a random walk of spectral density `q` per axis,
//!   `P ← P + q T I` per sample of period `T`.
//! - Measurement: the pitot on the nose reads the airspeed along the body x axis,
//!   `y = x_bᵀ (v − w̃) + ν`, `w̃ = (w_N, w_E, 0)`, `ν ~ N(0, σ²)`, with `x_b` the first column of
//!   the measured attitude and `v` the measured inertial velocity. `y` is affine in `w`, so the
//!   EKF's Jacobian `H = −(x_b,N, x_b,E)` is exact and the filter is the Kalman filter of this
//!   model; `σ` carries the sensor's own noise, the turbulence the constant model does not
//!   explain and the projected velocity and attitude errors.
//! - Gate: a sample updates only when the airspeed magnitude the filter knows,
//!   `‖v − w̃‖`, exceeds `airspeed_min` (5 m/s, §8.1), and the pitot reads flow from the nose
//!   (`y > 0`). The pitot alone cannot give `‖v_a‖`: at the angles of attack of a slow
//!   tail-sitter (60° at 9 m/s in a banked loiter) it reads `‖v_a‖ cos α`. Below the gate, at
//!   hover and in the slow parts of the transitions, the estimate is held and only its
//!   covariance grows. The paper zeroes the compensated wind below 5 m/s; holding it instead
//!   keeps the surrogate wind `w̄` of the flatness transform continuous (a step in `w̄` steps the
//!   reference attitude), and a vehicle that hovers in wind does see that airspeed. (The
//!   `wind_estimator` unit offers the paper's zeroing as an option.)
//! - Before the first update the estimate is its initial value, 0: no compensation, `w̄ = 0`.
//!
//! The covariance is updated in Joseph form, which stays symmetric and positive definite.

use nalgebra::{Matrix2, UnitQuaternion, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::limits::{self, ParameterError, Range};

/// Tuning of the filter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindEstimatorParams {
    /// Sample period `T`, s.
    pub sample_period: f64,
    /// Spectral density `q` of the wind's random walk per horizontal axis, m²/s³.
    pub process_noise: f64,
    /// Standard deviation `σ` of the airspeed measurement the model does not explain, m/s.
    pub airspeed_noise_std: f64,
    /// Standard deviation of the initial estimate (0) per axis, m/s.
    pub initial_std: f64,
    /// Airspeed `‖v − w̃‖` above which a sample updates the estimate, m/s (5 in Lu §8.1).
    pub airspeed_min: f64,
}

impl Default for WindEstimatorParams {
    /// The filter of the nominal tail-sitter scenarios.
    ///
    /// - 100 Hz, the rate of the MPC that uses the estimate.
    /// - `q` = 0.01 m²/s³: the estimate follows changes of the mean wind over about ten
    ///   seconds (a random walk of 0.1 m/s per √s), and not the turbulence's seconds-long
    ///   gusts.
    /// - `σ` = 0.5 m/s: light turbulence (`turbulence_w20` = 1 m/s gives ≈ 0.1–0.4 m/s per
    ///   axis at the flight altitudes), the pitot's noise, 5 cm/s of velocity error, and
    ///   0.5° of attitude error at 18 m/s (0.16 m/s).
    /// - An initial σ of 3 m/s: a light wind, and the filter's first updates are not
    ///   overconfident.
    fn default() -> Self {
        Self {
            sample_period: 0.01,
            process_noise: 0.01,
            airspeed_noise_std: 0.5,
            initial_std: 3.0,
            airspeed_min: 5.0,
        }
    }
}

impl WindEstimatorParams {
    /// Range of `q`, m²/s³.
    pub const PROCESS_NOISE: Range = 0.0..=1e3;
    /// Range of `σ` and of the initial σ, m/s; positive, as the filter divides by `σ²`.
    pub const STD: Range = 1e-6..=1e3;
    /// Range of the gate, m/s.
    pub const AIRSPEED_MIN: Range = 0.0..=1e3;

    /// Every field in its range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        use limits::check_field;
        check_field(
            "sample_period",
            self.sample_period,
            &limits::SAMPLE_PERIOD,
            "s",
        )?;
        check_field(
            "process_noise",
            self.process_noise,
            &Self::PROCESS_NOISE,
            "m²/s³",
        )?;
        check_field(
            "airspeed_noise_std",
            self.airspeed_noise_std,
            &Self::STD,
            "m/s",
        )?;
        check_field("initial_std", self.initial_std, &Self::STD, "m/s")?;
        check_field(
            "airspeed_min",
            self.airspeed_min,
            &Self::AIRSPEED_MIN,
            "m/s",
        )
    }
}

/// What the filter reads at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirspeedSample {
    /// Measured inertial velocity, world NED, m/s.
    pub velocity: Vector3<f64>,
    /// Measured attitude, body to world.
    pub attitude: UnitQuaternion<f64>,
    /// Pitot reading: airspeed along the body x axis (the nose), m/s.
    pub airspeed: f64,
}

/// The filter: the estimate, its covariance, and how many samples have updated it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindEstimator {
    params: WindEstimatorParams,
    wind: Vector2<f64>,
    covariance: Matrix2<f64>,
    updates: u64,
}

impl WindEstimator {
    /// A filter at `w = 0` with covariance `initial_std² I`.
    pub fn new(params: WindEstimatorParams) -> Result<Self, ParameterError> {
        params.validate()?;
        Ok(Self {
            params,
            wind: Vector2::zeros(),
            covariance: Matrix2::identity() * params.initial_std.powi(2),
            updates: 0,
        })
    }

    /// One sample: the prediction of the constant-wind model, then the update by the pitot if
    /// the sample passes the gate (module doc) and is finite. Returns whether it updated.
    pub fn step(&mut self, sample: &AirspeedSample) -> bool {
        let p = &self.params;
        self.covariance += Matrix2::identity() * (p.process_noise * p.sample_period);
        if !self.passes_gate(sample) {
            return false;
        }
        self.update(sample);
        true
    }

    /// `‖v − w̃‖ > airspeed_min`, flow from the nose, every number finite.
    fn passes_gate(&self, sample: &AirspeedSample) -> bool {
        let finite = sample.velocity.iter().all(|x| x.is_finite())
            && sample.attitude.coords.iter().all(|x| x.is_finite())
            && sample.airspeed.is_finite();
        finite
            && sample.airspeed > 0.0
            && (sample.velocity - self.wind_3d()).norm() > self.params.airspeed_min
    }

    /// The Kalman update of `w` by one pitot reading.
    fn update(&mut self, sample: &AirspeedSample) {
        let x_b = sample.attitude * Vector3::x();
        let h = Vector2::new(-x_b.x, -x_b.y);
        let predicted = x_b.dot(&(sample.velocity - self.wind_3d()));
        let innovation = sample.airspeed - predicted;
        let r = self.params.airspeed_noise_std.powi(2);
        let ph = self.covariance * h;
        let gain = ph / (h.dot(&ph) + r);
        self.wind += gain * innovation;
        let i_kh = Matrix2::identity() - gain * h.transpose();
        self.covariance = i_kh * self.covariance * i_kh.transpose() + gain * gain.transpose() * r;
        self.updates += 1;
    }

    fn wind_3d(&self) -> Vector3<f64> {
        Vector3::new(self.wind.x, self.wind.y, 0.0)
    }

    /// The estimate `(w_N, w_E, 0)`, m/s: 0 until the first update.
    pub fn wind(&self) -> Vector3<f64> {
        self.wind_3d()
    }

    /// Variances of `w_N` and `w_E`, m²/s².
    pub fn variance(&self) -> Vector2<f64> {
        self.covariance.diagonal()
    }

    /// How many samples have updated the estimate.
    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// The tuning.
    pub fn params(&self) -> &WindEstimatorParams {
        &self.params
    }
}
