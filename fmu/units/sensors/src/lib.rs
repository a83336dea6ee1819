//! `sensors`: the state the controllers see (noise of the nominal profile: ARCHITECTURE.md §10):
//! position, velocity, attitude and body rates sampled at `sample_period` with seeded Gaussian
//! noise, and the pitot on the nose (`airspeed_measured`, the airspeed along `x_b` in the wind
//! at the vehicle). The noise of sample k is a pure function of (seed, k), so CS, ME and reruns agree; zero σ
//! passes the truth through.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_models::rigid_body::RigidBodyState;
use vtol_models::sensors::{Sensor, SensorParams};

/// The unit's variables, one declaration each; value references follow the order.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, integer, real};
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];
    const XYZ: &[&str] = &["x", "y", "z"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const HOVER: f64 = std::f64::consts::FRAC_1_SQRT_2;
    /// The true rigid-body state, what every measured state depends on.
    const STATE: &[Span] = &[
        POSITION.span(),
        VELOCITY.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
    ];

    /// True position, world NED
    pub const POSITION: Var = real("position", "m")
        .input()
        .starts(&[0.0, 0.0, -50.0])
        .range(&limits::POSITION)
        .components(NED);
    /// True velocity, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// True attitude quaternion (w, x, y, z), body to world
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[HOVER, 0.0, HOVER, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// True body angular velocity
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Measured position
    #[vr(20)]
    pub const POSITION_MEASURED: Var = real("position_measured", "m")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(STATE);
    /// Measured velocity
    pub const VELOCITY_MEASURED: Var = real("velocity_measured", "m/s")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(STATE);
    /// Measured attitude q Exp(n), unit quaternion
    pub const ATTITUDE_MEASURED: Var = real("attitude_measured", "1")
        .discrete_output()
        .vector(4)
        .components(WXYZ)
        .depends_on(STATE);
    /// Measured body rates
    pub const ANGULAR_VELOCITY_MEASURED: Var = real("angular_velocity_measured", "rad/s")
        .discrete_output()
        .vector(3)
        .components(XYZ)
        .depends_on(STATE);
    /// Pitot reading: airspeed along the nose x_b, x_b . (v - w), plus bias and noise (signed;
    /// meaningless for flow from behind)
    pub const AIRSPEED_MEASURED: Var = real("airspeed_measured", "m/s")
        .discrete_output()
        .depends_on(&[VELOCITY.span(), ATTITUDE.span(), WIND.span()]);
    /// Position noise sigma per axis (nominal profile 0.02)
    #[vr(40)]
    pub const POSITION_STD: Var = real("position_std", "m")
        .parameter()
        .start(0.0)
        .range(&limits::NOISE_STD);
    /// Velocity noise sigma per axis (nominal 0.05)
    pub const VELOCITY_STD: Var = real("velocity_std", "m/s")
        .parameter()
        .start(0.0)
        .range(&limits::NOISE_STD);
    /// Attitude noise sigma per body axis (nominal 0.5 deg)
    pub const ATTITUDE_STD: Var = real("attitude_std", "rad")
        .parameter()
        .start(0.0)
        .range(&limits::NOISE_STD)
        .display_unit("deg");
    /// Body-rate noise sigma per axis (nominal 0.5 deg/s)
    pub const ANGULAR_VELOCITY_STD: Var = real("angular_velocity_std", "rad/s")
        .parameter()
        .start(0.0)
        .range(&limits::NOISE_STD)
        .display_unit("deg/s");
    /// Noise seed: same seed, same noise
    pub const SEED: Var = integer("seed", 1).min(0.0).max(i32::MAX as f64);
    /// Sample period of the measurement
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(0.001)
        .range(&limits::SAMPLE_PERIOD);
    /// Correlation time of the noise (first-order Gauss-Markov, the error of a state estimate);
    /// 0 = white
    pub const CORRELATION_TIME: Var = real("correlation_time", "s")
        .parameter()
        .start(0.0)
        .range(&limits::FILTER_TIME_CONSTANT);
    /// Airspeed noise sigma (nominal 0.2)
    pub const AIRSPEED_STD: Var = real("airspeed_std", "m/s")
        .parameter()
        .start(0.0)
        .range(&limits::NOISE_STD);
    /// Constant bias of the airspeed reading
    pub const AIRSPEED_BIAS: Var = real("airspeed_bias", "m/s")
        .parameter()
        .start(0.0)
        .range(&limits::WIND);
    /// True wind at the vehicle, world NED (from the wind unit; the pitot reads the airspeed in
    /// it)
    #[vr(50)]
    pub const WIND: Var = real("wind", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
}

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
        ModelInfo::new(
            "sensors",
            "State measurement for the controllers: sampled, with seeded Gaussian noise",
        )
        .vars(VARIABLES)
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
        v.set_array(POSITION_MEASURED, m.position.as_slice());
        v.set_array(VELOCITY_MEASURED, m.velocity.as_slice());
        v.set_array(ATTITUDE_MEASURED, &[q.w, q.i, q.j, q.k]);
        v.set_array(ANGULAR_VELOCITY_MEASURED, m.angular_velocity.as_slice());
        v.set_real(AIRSPEED_MEASURED, airspeed);
    }
}

export_fmi2!(Sensors);
