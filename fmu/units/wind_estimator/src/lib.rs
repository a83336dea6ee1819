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

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, boolean, export_fmi2, real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::wind_estimation::{AirspeedSample, WindEstimator, WindEstimatorParams};
use vtol_models::limits;

const VELOCITY: Vr = 0;
const ATTITUDE: Vr = 3;
const AIRSPEED: Vr = 7;
const WIND_ESTIMATE: Vr = 10;
const WIND_VARIANCE: Vr = 13;
const UPDATING: Vr = 15;
const SURROGATE_WIND: Vr = 16;
const SAMPLE_PERIOD: Vr = 20;
const PROCESS_NOISE: Vr = 21;
const AIRSPEED_NOISE_STD: Vr = 22;
const INITIAL_STD: Vr = 23;
const AIRSPEED_MIN: Vr = 24;
const COMPENSATE: Vr = 25;
const HOLD_AT_LOW_AIRSPEED: Vr = 26;

const NED: &[&str] = &["north", "east", "down"];
const NE: &[&str] = &["north", "east"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

const ABOUT: &str = "Horizontal wind estimate (Lu et al. 2023, sec. 8.1, after Johansen et al. 2015): Kalman filter on a constant-wind model, updated by the pitot on the nose while the airspeed |v - w_estimate| exceeds airspeed_min";
const ABOUT_ESTIMATE: &str = "Estimated wind (north, east, 0), world NED: 0 until the first update, held while the airspeed is low";
const ABOUT_SURROGATE: &str = "Surrogate wind w_bar (north, east, 0) for flatness.wind_estimate and mpc.wind_estimate: wind_estimate, or 0 when compensate is false (or below airspeed_min without hold_at_low_airspeed)";
const ABOUT_PROCESS: &str =
    "Spectral density q of the wind's random walk per horizontal axis (P grows by q T per sample)";
const ABOUT_NOISE: &str = "Standard deviation of the airspeed the constant-wind model does not explain: pitot noise, turbulence, projected velocity and attitude errors";
const ABOUT_HOLD: &str = "true: below airspeed_min surrogate_wind holds the estimate; false: it is 0 there (no compensation at low speed, Lu sec. 8.1)";
const ABOUT_COMPENSATE: &str =
    "false: surrogate_wind is 0 (no wind compensation) while the filter keeps estimating";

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
        let inputs: Vec<Vr> = (VELOCITY..=AIRSPEED).collect();
        ModelInfo::new("wind_estimator", ABOUT)
            .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Measured inertial velocity, world NED"))
            .var(real("attitude", ATTITUDE, "1").input().starts(&[1.0, 0.0, 0.0, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Measured attitude quaternion (w, x, y, z), body to world"))
            .var(real("airspeed", AIRSPEED, "m/s").input().range(&limits::VELOCITY).describe("Pitot reading: airspeed along the nose x_b (sensors.airspeed_measured)"))
            .var(real("wind_estimate", WIND_ESTIMATE, "m/s").discrete_output().vector(3).components(NED).depends_on(inputs.clone()).describe(ABOUT_ESTIMATE))
            .var(real("wind_variance", WIND_VARIANCE, "m2/s2").discrete_output().vector(2).components(NE).depends_on(inputs.clone()).describe("Variances of the north and east estimates (the covariance diagonal)"))
            .var(real("surrogate_wind", SURROGATE_WIND, "m/s").discrete_output().vector(3).components(NED).depends_on(inputs.clone()).describe(ABOUT_SURROGATE))
            .var(boolean("updating", UPDATING, false).discrete_output().depends_on(inputs).describe("The last sample updated the estimate (airspeed |v - w_estimate| above airspeed_min, flow from the nose)"))
            .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(d.sample_period).range(&limits::SAMPLE_PERIOD).describe("Sample period of the filter"))
            .var(real("process_noise", PROCESS_NOISE, "m2/s3").parameter().start(d.process_noise).range(&WindEstimatorParams::PROCESS_NOISE).describe(ABOUT_PROCESS))
            .var(real("airspeed_noise_std", AIRSPEED_NOISE_STD, "m/s").parameter().start(d.airspeed_noise_std).range(&WindEstimatorParams::STD).describe(ABOUT_NOISE))
            .var(real("initial_std", INITIAL_STD, "m/s").parameter().start(d.initial_std).range(&WindEstimatorParams::STD).describe("Standard deviation of the initial estimate 0, per axis"))
            .var(real("airspeed_min", AIRSPEED_MIN, "m/s").parameter().start(d.airspeed_min).range(&WindEstimatorParams::AIRSPEED_MIN).describe("A sample updates only when the airspeed |v - w_estimate| exceeds this (5 m/s in Lu sec. 8.1)"))
            .var(boolean("compensate", COMPENSATE, true).describe(ABOUT_COMPENSATE))
            .var(boolean("hold_at_low_airspeed", HOLD_AT_LOW_AIRSPEED, true).describe(ABOUT_HOLD))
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
