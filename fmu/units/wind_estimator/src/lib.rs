//! `wind_estimator`: the horizontal wind of Lu et al. 2023 §8.1, estimated from the pitot on the
//! nose, the inertial velocity and the attitude by the Kalman filter of
//! `vtol_controllers::wind_estimation` (constant-wind model, updates only while the airspeed
//! `‖v − w̃‖` exceeds `airspeed_min`).
//!
//! Two outputs, as the paper's Fig. 21 separates them: `wind_estimate`, the filter's estimate
//! (0 until the first update, held while the airspeed is low), and `surrogate_wind`, the `w̄`
//! that `flatness` and `mpc` compensate. `w̄` is the estimate, or 0 with `compensate` false: the
//! filter keeps estimating, the controllers compensate nothing (the paper's indoor flights, and
//! the first part of its Fig. 21). Below the gate `w̄` holds the estimate, so it stays continuous
//! through the transitions; with `hold_at_low_airspeed` false it is 0 there instead, the letter
//! of §8.1 ("when the vehicle speed is below this threshold … no wind speed is compensated").

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::wind_estimation::{AirspeedSample, WindEstimator, WindEstimatorParams};

const ABOUT: &str = "Horizontal wind estimate (Lu et al. 2023, sec. 8.1, after Johansen et al. 2015): Kalman filter on a constant-wind model, updated by the pitot on the nose while the airspeed |v - w_estimate| exceeds airspeed_min";

/// The unit's variables, one declaration each; value references follow the order. The filter
/// defaults (`WindEstimatorParams::default()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, boolean, real};
    use vtol_controllers::wind_estimation::WindEstimatorParams;
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    const NE: &[&str] = &["north", "east"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    /// Every input: each sample of the filter reads all of them.
    const INPUTS: &[Span] = &[VELOCITY.span(), ATTITUDE.span(), AIRSPEED.span()];

    /// Measured inertial velocity, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Measured attitude quaternion (w, x, y, z), body to world
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[1.0, 0.0, 0.0, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)
    pub const AIRSPEED: Var = real("airspeed", "m/s").input().range(&limits::VELOCITY);
    /// Estimated wind (north, east, 0), world NED: 0 until the first update, held while the
    /// airspeed is low
    #[vr(10)]
    pub const WIND_ESTIMATE: Var = real("wind_estimate", "m/s")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(INPUTS);
    /// Variances of the north and east estimates (the covariance diagonal)
    pub const WIND_VARIANCE: Var = real("wind_variance", "m2/s2")
        .discrete_output()
        .vector(2)
        .components(NE)
        .depends_on(INPUTS);
    /// The last sample updated the estimate (airspeed |v - w_estimate| above airspeed_min, flow
    /// from the nose)
    pub const UPDATING: Var = boolean("updating", false)
        .discrete_output()
        .depends_on(INPUTS);
    /// Surrogate wind w_bar (north, east, 0) for flatness.wind_estimate and mpc.wind_estimate:
    /// wind_estimate, or 0 when compensate is false (or below airspeed_min without
    /// hold_at_low_airspeed)
    pub const SURROGATE_WIND: Var = real("surrogate_wind", "m/s")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(INPUTS);
    /// Sample period of the filter
    #[vr(20)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .range(&limits::SAMPLE_PERIOD);
    /// Spectral density q of the wind's random walk per horizontal axis (P grows by q T per
    /// sample)
    pub const PROCESS_NOISE: Var = real("process_noise", "m2/s3")
        .parameter()
        .range(&WindEstimatorParams::PROCESS_NOISE);
    /// Standard deviation of the airspeed the constant-wind model does not explain: pitot noise,
    /// turbulence, projected velocity and attitude errors
    pub const AIRSPEED_NOISE_STD: Var = real("airspeed_noise_std", "m/s")
        .parameter()
        .range(&WindEstimatorParams::STD);
    /// Standard deviation of the initial estimate 0, per axis
    pub const INITIAL_STD: Var = real("initial_std", "m/s")
        .parameter()
        .range(&WindEstimatorParams::STD);
    /// A sample updates only when the airspeed |v - w_estimate| exceeds this (5 m/s in Lu sec.
    /// 8.1)
    pub const AIRSPEED_MIN: Var = real("airspeed_min", "m/s")
        .parameter()
        .range(&WindEstimatorParams::AIRSPEED_MIN);
    /// false: surrogate_wind is 0 (no wind compensation) while the filter keeps estimating
    pub const COMPENSATE: Var = boolean("compensate", true);
    /// true: below airspeed_min surrogate_wind holds the estimate; false: it is 0 there (no
    /// compensation at low speed, Lu sec. 8.1)
    pub const HOLD_AT_LOW_AIRSPEED: Var = boolean("hold_at_low_airspeed", true);
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WindEstimatorUnit {
    filter: WindEstimator,
    clock: SampleClock,
    compensate: bool,
    hold_at_low_airspeed: bool,
    warned_zero_attitude: bool,
}

impl Unit for WindEstimatorUnit {
    fn model_info() -> ModelInfo {
        let d = WindEstimatorParams::default();
        ModelInfo::new("wind_estimator", ABOUT)
            .vars(VARIABLES)
            .set_start(SAMPLE_PERIOD, d.sample_period)
            .set_start(PROCESS_NOISE, d.process_noise)
            .set_start(AIRSPEED_NOISE_STD, d.airspeed_noise_std)
            .set_start(INITIAL_STD, d.initial_std)
            .set_start(AIRSPEED_MIN, d.airspeed_min)
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = WindEstimatorParams {
            sample_period: v.real(SAMPLE_PERIOD),
            process_noise: v.real(PROCESS_NOISE),
            airspeed_noise_std: v.real(AIRSPEED_NOISE_STD),
            initial_std: v.real(INITIAL_STD),
            airspeed_min: v.real(AIRSPEED_MIN),
        };
        let filter = WindEstimator::new(params).map_err(|e| Error::new(e.to_string()))?;
        Ok(WindEstimatorUnit {
            filter,
            clock: SampleClock::new(setup.start_time, params.sample_period),
            compensate: v.boolean(COMPENSATE),
            hold_at_low_airspeed: v.boolean(HOLD_AT_LOW_AIRSPEED),
            warned_zero_attitude: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl WindEstimatorUnit {
    fn sample(&mut self, _t: f64, v: &mut Values, log: &Log) {
        let sample = AirspeedSample {
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude: unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log),
            airspeed: v.real(AIRSPEED),
        };
        let updated = self.filter.step(&sample);
        let compensated = self.compensate && (updated || self.hold_at_low_airspeed);
        let surrogate = if compensated {
            self.filter.wind()
        } else {
            Vector3::zeros()
        };
        v.set_array(WIND_ESTIMATE, self.filter.wind().as_slice());
        v.set_array(SURROGATE_WIND, surrogate.as_slice());
        v.set_array(WIND_VARIANCE, self.filter.variance().as_slice());
        v.set_boolean(UPDATING, updated);
    }
}

export_fmi2!(WindEstimatorUnit);
