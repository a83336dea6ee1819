//! `sensors`: the state the controllers see (noise of the nominal profile: ARCHITECTURE.md §10):
//! position, velocity, attitude and body rates sampled at `sample_period` with seeded Gaussian
//! noise, and the pitot on the nose (`airspeed_measured`, the airspeed along `x_b` in the wind
//! at the vehicle). The noise of sample k is a pure function of (seed, k), so CS, ME and reruns agree; zero σ
//! passes the truth through.

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, integer, real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::limits;
use vtol_models::rigid_body::RigidBodyState;
use vtol_models::sensors::{Sensor, SensorParams};

const POSITION: Vr = 0;
const VELOCITY: Vr = 3;
const ATTITUDE: Vr = 6;
const ANGULAR_VELOCITY: Vr = 10;
const OUT: Vr = 20;
const POSITION_STD: Vr = 40;
const VELOCITY_STD: Vr = 41;
const ATTITUDE_STD: Vr = 42;
const ANGULAR_VELOCITY_STD: Vr = 43;
const SEED: Vr = 44;
const SAMPLE_PERIOD: Vr = 45;
const CORRELATION_TIME: Vr = 46;
const AIRSPEED_STD: Vr = 47;
const AIRSPEED_BIAS: Vr = 48;
const WIND: Vr = 50;
const AIRSPEED_MEASURED: Vr = 33;

const NED: &[&str] = &["north", "east", "down"];
const XYZ: &[&str] = &["x", "y", "z"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Sensors {
    sensor: Sensor,
    clock: SampleClock,
    /// `correlation_time` = 0: the noise of sample k is a pure function of (seed, k).
    white_noise: bool,
    warned_zero_attitude: bool,
}

impl Unit for Sensors {
    fn model_info() -> ModelInfo {
        let inputs: Vec<Vr> = (POSITION..ANGULAR_VELOCITY + 3).collect();
        let air_inputs: Vec<Vr> = (VELOCITY..ATTITUDE + 4).chain(WIND..WIND + 3).collect();
        let hover = std::f64::consts::FRAC_1_SQRT_2;
        ModelInfo::new("sensors", "State measurement for the controllers: sampled, with seeded Gaussian noise")
            .var(real("position", POSITION, "m").input().starts(&[0.0, 0.0, -50.0]).range(&limits::POSITION).components(NED).describe("True position, world NED"))
            .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("True velocity, world NED"))
            .var(real("attitude", ATTITUDE, "1").input().starts(&[hover, 0.0, hover, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("True attitude quaternion (w, x, y, z), body to world"))
            .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("True body angular velocity"))
            .var(real("position_measured", OUT, "m").discrete_output().vector(3).components(NED).depends_on(inputs.clone()).describe("Measured position"))
            .var(real("velocity_measured", OUT + 3, "m/s").discrete_output().vector(3).components(NED).depends_on(inputs.clone()).describe("Measured velocity"))
            .var(real("attitude_measured", OUT + 6, "1").discrete_output().vector(4).components(WXYZ).depends_on(inputs.clone()).describe("Measured attitude q Exp(n), unit quaternion"))
            .var(real("wind", WIND, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("True wind at the vehicle, world NED (from the wind unit; the pitot reads the airspeed in it)"))
            .var(real("angular_velocity_measured", OUT + 10, "rad/s").discrete_output().vector(3).components(XYZ).depends_on(inputs).describe("Measured body rates"))
            .var(real("airspeed_measured", AIRSPEED_MEASURED, "m/s").discrete_output().depends_on(air_inputs).describe("Pitot reading: airspeed along the nose x_b, x_b . (v - w), plus bias and noise (signed; meaningless for flow from behind)"))
            .var(real("position_std", POSITION_STD, "m").parameter().start(0.0).range(&limits::NOISE_STD).describe("Position noise sigma per axis (nominal profile 0.02)"))
            .var(real("velocity_std", VELOCITY_STD, "m/s").parameter().start(0.0).range(&limits::NOISE_STD).describe("Velocity noise sigma per axis (nominal 0.05)"))
            .var(real("attitude_std", ATTITUDE_STD, "rad").parameter().start(0.0).range(&limits::NOISE_STD).display_unit("deg").describe("Attitude noise sigma per body axis (nominal 0.5 deg)"))
            .var(real("angular_velocity_std", ANGULAR_VELOCITY_STD, "rad/s").parameter().start(0.0).range(&limits::NOISE_STD).display_unit("deg/s").describe("Body-rate noise sigma per axis (nominal 0.5 deg/s)"))
            .var(integer("seed", SEED, 1).min(0.0).max(i32::MAX.into()).describe("Noise seed: same seed, same noise"))
            .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(0.001).range(&limits::SAMPLE_PERIOD).describe("Sample period of the measurement"))
            .var(real("airspeed_std", AIRSPEED_STD, "m/s").parameter().start(0.0).range(&limits::NOISE_STD).describe("Airspeed noise sigma (nominal 0.2)"))
            .var(real("airspeed_bias", AIRSPEED_BIAS, "m/s").parameter().start(0.0).range(&limits::WIND).describe("Constant bias of the airspeed reading"))
            .var(real("correlation_time", CORRELATION_TIME, "s").parameter().start(0.0).range(&limits::FILTER_TIME_CONSTANT).describe("Correlation time of the noise (first-order Gauss-Markov, the error of a state estimate); 0 = white"))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = SensorParams {
            position_std: v.real(POSITION_STD),
            velocity_std: v.real(VELOCITY_STD),
            attitude_std: v.real(ATTITUDE_STD),
            angular_velocity_std: v.real(ANGULAR_VELOCITY_STD),
            seed: v.integer(SEED) as u64,
            correlation_time: v.real(CORRELATION_TIME),
            airspeed_std: v.real(AIRSPEED_STD),
            airspeed_bias: v.real(AIRSPEED_BIAS),
        };
        let sensor =
            Sensor::new(params, v.real(SAMPLE_PERIOD)).map_err(|e| Error::new(e.to_string()))?;
        Ok(Sensors {
            sensor,
            clock: SampleClock::new(setup.start_time, v.real(SAMPLE_PERIOD)),
            white_noise: params.correlation_time == 0.0,
            warned_zero_attitude: false,
        })
    }

    fmu_export::sample_and_hold!();

    /// With white noise a sample is the truth (the inputs) plus the noise of (seed, k), k the
    /// sample index (`Sensor::measure` keeps η but does not read it when white): memoryless,
    /// so a long step jumps to its last sample. Gauss–Markov noise carries η from sample to
    /// sample and is stepped.
    fn sample_is_memoryless(&self) -> bool {
        self.white_noise
    }
}

impl Sensors {
    fn sample(&mut self, _t: f64, v: &mut Values, log: &Log) {
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        let truth = RigidBodyState {
            position: Vector3::from(v.array::<3>(POSITION)),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude,
            angular_velocity: Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
        };
        let wind = Vector3::from(v.array::<3>(WIND));
        let (m, airspeed) = self
            .sensor
            .measure_with_airspeed(self.clock.samples(), &truth, &wind);
        let q = m.attitude.quaternion();
        v.set_array(OUT, m.position.as_slice());
        v.set_array(OUT + 3, m.velocity.as_slice());
        v.set_array(OUT + 6, &[q.w, q.i, q.j, q.k]);
        v.set_array(OUT + 10, m.angular_velocity.as_slice());
        v.set_real(AIRSPEED_MEASURED, airspeed);
    }
}

export_fmi2!(Sensors);
