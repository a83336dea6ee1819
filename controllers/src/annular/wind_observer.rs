//! Onboard wind estimate for the allocation blocks of the annular-wing cascade: the
//! extension Gill & D'Andrea name as future work in their §6 ("incorporating an onboard wind
//! speed estimate in the control allocation blocks").
//!
//! # Why
//! §3.3 makes the allocations assume still air (`v_{A/I} ≈ 0`) and leaves the wind to the
//! position loop (36). At 10 m/s that is a large, fast force error: the ring turns a 2 m/s
//! crosswind into a side force of about 5 N against a weight of 7 N, and a 3 m/s wind along
//! the circle changes the airspeed between 7 and 13 m/s, the wing force by a factor 0.5–1.7.
//! The feedback of (36) then saturates (its 1 g bound) or meets the wing past its lift peak
//! (the allocation picks α for air along `v_ref`, the real α is tens of degrees away), and the
//! flight leaves the ±1 m band. Given the true wind, the same cascade flies every case of the
//! wind sweep within 5 cm ([`super::wind_sweep`]).
//!
//! # How
//! The observer compares the measured motion with the vehicle model of §2 driven by the
//! measured state and the wind estimate `ŵ` (horizontal, world NED):
//!
//! ```text
//! a_m(ŵ) = g + R F(x̂, ŵ)/m                              eq. (6), F of (11)–(15), (26)–(33)
//! v̂' = a_m(ŵ) + l (v̂_meas − v̂)                          velocity observer
//! r = l (v̂_meas − v̂)                                   residual acceleration (→ a − a_m)
//! ŵ' = k_w (JᵀJ + λ² I)⁻¹ Jᵀ r,  J = ∂a_m/∂ŵ           Levenberg–Marquardt step on r
//! ```
//!
//! `r` is the measured acceleration error filtered at `l` (no differentiation of the
//! measurements); `J` (3×2) is formed by central differences of the load model. Linearized,
//! `r ≈ J (w − ŵ)`, so `ŵ` follows the wind at the rate `k_w` wherever the loads depend on it
//! (`λ ≪ σ(J)`), and the damping `λ` holds it where they hardly do (hover: the wing force
//! vanishes with the airspeed). The wing's coefficient noise (17)–(18) and any model error
//! also enter `r` and are read as wind; that is what the allocation needs anyway.
//!
//! The estimate is bounded in norm by `max_wind`.

use nalgebra::{Matrix2, Matrix3x2, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::annular::dynamics::{AnnularState, aero_and_propulsion_loads};
use vtol_models::annular::noise::WingCoefficientNoise;
use vtol_models::annular::params::AnnularParams;
use vtol_models::limits::Range;

use super::cascade::MeasuredState;
use super::{AnnularError, check_dt, check_range};

/// Gains and bounds of the observer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindObserverParams {
    /// Velocity-observer gain `l`, 1/s: the residual is the acceleration error low-passed at
    /// this bandwidth.
    pub velocity_gain: f64,
    /// Adaptation rate `k_w`, 1/s: the bandwidth at which `ŵ` follows the wind.
    pub adaptation_rate: f64,
    /// Levenberg–Marquardt damping `λ`, 1/s: below this sensitivity `‖∂a/∂w‖` the estimate
    /// is held rather than adapted.
    pub damping: f64,
    /// Bound on `‖ŵ‖`, m/s.
    pub max_wind: f64,
    /// `J` is formed anew on every this many samples and held in between (it moves with the
    /// flight condition, on the scale of the manoeuvre, not of a sample).
    pub sensitivity_every: usize,
}

impl WindObserverParams {
    /// Range of `velocity_gain` and `adaptation_rate`, 1/s (0 switches the observer off).
    pub const GAIN: Range = 0.0..=1e3;
    /// Range of `damping`, 1/s (> 0).
    pub const DAMPING: Range = 1e-6..=1e3;
    /// Range of `max_wind`, m/s.
    pub const MAX_WIND: Range = 0.0..=100.0;
    /// Range of `sensitivity_every`.
    pub const SENSITIVITY_EVERY: std::ops::RangeInclusive<usize> = 1..=1000;

    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("velocity_gain", self.velocity_gain, &Self::GAIN)?;
        check_range("adaptation_rate", self.adaptation_rate, &Self::GAIN)?;
        check_range("damping", self.damping, &Self::DAMPING)?;
        check_range("max_wind", self.max_wind, &Self::MAX_WIND)?;
        if !Self::SENSITIVITY_EVERY.contains(&self.sensitivity_every) {
            return Err(super::invalid_parameter(
                "sensitivity_every",
                self.sensitivity_every,
                "must be in 1..=1000",
            ));
        }
        Ok(())
    }
}

impl Default for WindObserverParams {
    /// `l` = 25 1/s, `k_w` = 5 1/s (a 2 s gust is followed with a lag of 0.2 s; the two
    /// bandwidths five apart so the residual filter does not destabilize the adaptation),
    /// `λ` = 0.3 1/s (the sensitivity `‖∂a/∂w‖` is ≈ 1 1/s at 10 m/s, ≈ 0.1 1/s near hover),
    /// `‖ŵ‖` ≤ 15 m/s; `J` every 10 samples (20 ms at the cascade's 500 Hz: the observer then
    /// costs 1.4 load evaluations a sample instead of 5, and the sweep's figures move by
    /// < 1 mm). The estimate must move smoothly at the cascade's rate: held over 10 ms, its
    /// steps become steps of the allocations' command, and Algorithm 1's warm start needs up
    /// to 50 iterations after them.
    fn default() -> Self {
        Self {
            velocity_gain: 25.0,
            adaptation_rate: 5.0,
            damping: 0.3,
            max_wind: 15.0,
            sensitivity_every: 10,
        }
    }
}

/// What one sample produces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindObserverOutput {
    /// `ŵ`, world NED (down component 0), m/s.
    pub wind: Vector3<f64>,
    /// `r`, the acceleration the model with `ŵ` does not explain, world NED, m/s².
    pub residual: Vector3<f64>,
}

/// The observer and its state (`v̂`, `ŵ`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindObserver {
    vehicle: AnnularParams,
    params: WindObserverParams,
    velocity: Option<Vector3<f64>>,
    wind: Vector2<f64>,
    /// `J` and the samples since it was formed.
    sensitivity: Option<(Matrix3x2<f64>, usize)>,
}

/// Step of the central differences of `J`, m/s.
const DIFFERENCE_STEP: f64 = 0.05;

impl WindObserver {
    /// The observer for the controller's model `vehicle`.
    pub fn new(vehicle: AnnularParams, params: WindObserverParams) -> Result<Self, AnnularError> {
        params.validate()?;
        Ok(Self {
            vehicle,
            params,
            velocity: None,
            wind: Vector2::zeros(),
            sensitivity: None,
        })
    }

    pub fn params(&self) -> &WindObserverParams {
        &self.params
    }

    /// The current estimate, world NED, m/s.
    pub fn wind(&self) -> Vector3<f64> {
        Vector3::new(self.wind.x, self.wind.y, 0.0)
    }

    /// Back to still air and no velocity history.
    pub fn reset(&mut self) {
        self.velocity = None;
        self.wind = Vector2::zeros();
        self.sensitivity = None;
    }

    /// The model's acceleration `a_m(w)` for the measured state, world NED, m/s².
    pub fn model_acceleration(&self, state: &AnnularState, wind: &Vector2<f64>) -> Vector3<f64> {
        let w = Vector3::new(wind.x, wind.y, 0.0);
        let (force, _) =
            aero_and_propulsion_loads(&self.vehicle, state, w, &WingCoefficientNoise::default());
        self.vehicle.gravity + state.attitude.transform_vector(&force) / self.vehicle.mass
    }

    /// `J = ∂a_m/∂w` (north and east columns) by central differences.
    pub fn sensitivity(&self, state: &AnnularState, wind: &Vector2<f64>) -> Matrix3x2<f64> {
        let column = |axis: Vector2<f64>| {
            let h = axis * DIFFERENCE_STEP;
            (self.model_acceleration(state, &(wind + h))
                - self.model_acceleration(state, &(wind - h)))
                / (2.0 * DIFFERENCE_STEP)
        };
        Matrix3x2::from_columns(&[column(Vector2::x()), column(Vector2::y())])
    }

    /// One sample `dt` after the previous one.
    pub fn step(
        &mut self,
        dt: f64,
        measured: &MeasuredState,
    ) -> Result<WindObserverOutput, AnnularError> {
        check_dt(dt)?;
        measured.check()?;
        let state = AnnularState::from(measured);
        let p = self.params;
        let v_hat = *self.velocity.get_or_insert(measured.velocity);
        let residual = p.velocity_gain * (measured.velocity - v_hat);
        let a_m = self.model_acceleration(&state, &self.wind);
        self.velocity = Some(v_hat + dt * (a_m + residual));
        let j = match self.sensitivity {
            Some((j, age)) if age < p.sensitivity_every => {
                self.sensitivity = Some((j, age + 1));
                j
            }
            _ => {
                let j = self.sensitivity(&state, &self.wind);
                self.sensitivity = Some((j, 1));
                j
            }
        };
        let normal = j.transpose() * j + Matrix2::identity() * (p.damping * p.damping);
        if let Some(inverse) = normal.try_inverse() {
            let step = inverse * (j.transpose() * residual);
            let w = self.wind + dt * p.adaptation_rate * step;
            let n = w.norm();
            self.wind = if n > p.max_wind {
                w * (p.max_wind / n)
            } else {
                w
            };
        }
        Ok(WindObserverOutput {
            wind: self.wind(),
            residual,
        })
    }
}
