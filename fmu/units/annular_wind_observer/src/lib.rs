//! `annular_wind_observer`: the wind estimate the allocations of the annular-wing cascade use
//! (`vtol_controllers::annular::wind_observer`), the extension Gill & D'Andrea name in their
//! §6. It compares the measured acceleration (through a velocity observer, no differencing)
//! with the vehicle model of §2 driven by the measured state, and adapts the horizontal wind
//! `ŵ` so that the two agree (a damped Gauss–Newton step on the residual); where the loads
//! hardly depend on the wind (hover) the damping holds the estimate.
//!
//! Connect `wind_estimate` to `annular_position_control.wind_estimate`; the position unit then
//! hands `v_ref − ŵ` to the inner allocation and the motor loop as `air_velocity_ref`.
//!
//! Sampled at `sample_period` (500 Hz, as the cascade); outputs held between samples. A zero
//! `attitude` is read as the identity with a warning; a failed sample (a non-finite input)
//! holds the estimate with a warning and `status` 1.

use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, export_fmi2};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_controllers::annular::cascade::MeasuredState;
use vtol_controllers::annular::wind_observer::{WindObserver, WindObserverParams};
use vtol_controllers::annular::{AnnularError, SampleStatus, hover_attitude};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient};

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

/// The unit's variables, one declaration each; value references follow the order. The hover
/// attitude and rotor speeds, the vehicle's and the observer's defaults
/// (`WindObserverParams::default()`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, integer, real};
    use vtol_controllers::annular::wind_observer::WindObserverParams;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];
    const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

    /// Measured velocity, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity
    /// with a warning
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .vector(4)
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Measured body rate, body frame
    pub const ANGULAR_VELOCITY: Var = real("angular_velocity", "rad/s")
        .input()
        .vector(3)
        .range(&limits::ANGULAR_VELOCITY)
        .components(XYZ);
    /// Measured rotor speed magnitudes (default: hover)
    pub const ROTOR_SPEED: Var = real("rotor_speed", "rad/s")
        .input()
        .vector(4)
        .range(&limits::SIGNED_ROTOR_SPEED)
        .components(ROTORS);

    /// Every input: the observer's model is driven by all of them.
    const INPUTS: &[Span] = &[
        VELOCITY.span(),
        ATTITUDE.span(),
        ANGULAR_VELOCITY.span(),
        ROTOR_SPEED.span(),
    ];

    /// Estimated wind w (velocity of the air), world NED, horizontal (down component 0); for
    /// annular_position_control.wind_estimate
    #[vr(20)]
    pub const WIND_ESTIMATE: Var = real("wind_estimate", "m/s")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(INPUTS);
    /// Acceleration the model with the estimate does not explain, world NED (low-passed at
    /// velocity_gain)
    pub const RESIDUAL: Var = real("residual", "m/s2")
        .discrete_output()
        .vector(3)
        .components(NED)
        .depends_on(INPUTS);
    /// 0 ok; 1 the sample failed (a non-finite input): estimate held
    pub const STATUS: Var = integer("status", 0).discrete_output().depends_on(INPUTS);
    /// Sample period (500 Hz, the cascade's: a held estimate would step the allocations' command);
    /// must be > 0
    #[vr(50)]
    pub const SAMPLE_PERIOD: Var = real("sample_period", "s")
        .parameter()
        .start(super::DEFAULT_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    /// Vehicle model of the loads (wing fit, Table 2; propellers, Table 3): 0 = white, 1 = blue
    pub const VEHICLE: Var = integer("vehicle", 0).min(0.0).max(1.0);
    /// Air density rho of the load model; must be > 0
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Velocity-observer gain l: the residual is the acceleration error low-passed at this
    /// bandwidth
    pub const VELOCITY_GAIN: Var = real("velocity_gain", "1/s")
        .parameter()
        .range(&WindObserverParams::GAIN);
    /// Adaptation rate k_w: the bandwidth at which the estimate follows the wind; 0 freezes it
    pub const ADAPTATION_RATE: Var = real("adaptation_rate", "1/s")
        .parameter()
        .range(&WindObserverParams::GAIN);
    /// Levenberg-Marquardt damping lambda: below this sensitivity |da/dw| (hover) the estimate is
    /// held rather than adapted; must be > 0
    pub const DAMPING: Var = real("damping", "1/s")
        .parameter()
        .range(&WindObserverParams::DAMPING);
    /// Bound on the norm of the estimate
    pub const MAX_WIND: Var = real("max_wind", "m/s")
        .parameter()
        .range(&WindObserverParams::MAX_WIND);
    /// Vehicle mass m of the model, eq. (6) (white: 0.71 kg); must be > 0
    pub const MASS: Var = real("mass", "kg").parameter().range(&limits::MASS);
    /// Gravity g, world NED
    pub const GRAVITY: Var = real("gravity", "m/s2")
        .parameter()
        .vector(3)
        .range(&limits::GRAVITY)
        .components(NED);
}

/// The observer's vehicle model from the FMU parameters (the same mass and gravity as
/// `annular_position_control`'s, so the two units model one vehicle).
pub fn vehicle_params(v: &Values) -> Result<AnnularParams, Error> {
    let mut p = unit_params::annular::vehicle(v.integer(VEHICLE))?;
    p.air_density = v.real(AIR_DENSITY);
    p.mass = v.real(MASS);
    p.gravity = Vector3::from(v.array::<3>(GRAVITY));
    p.validate().map_err(unit_params::annular::param_error)?;
    Ok(p)
}

/// The observer's gains from the FMU parameters.
pub fn observer_params(v: &Values) -> Result<WindObserverParams, Error> {
    let p = WindObserverParams {
        velocity_gain: v.real(VELOCITY_GAIN),
        adaptation_rate: v.real(ADAPTATION_RATE),
        damping: v.real(DAMPING),
        max_wind: v.real(MAX_WIND),
        ..WindObserverParams::default()
    };
    p.validate().map_err(|e| lib_error(&e))?;
    Ok(p)
}

fn lib_error(e: &AnnularError) -> Error {
    unit_params::annular::controller_error(e, &[])
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WindObserverUnit {
    observer: WindObserver,
    period: f64,
    clock: SampleClock,
    warned_attitude: bool,
    warned_failed: bool,
}

impl Unit for WindObserverUnit {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let d = WindObserverParams::default();
        let hq = hover_attitude(0.0);
        let hq = hq.quaternion();
        let w_h = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(&p))).sqrt();
        ModelInfo::new(
            "annular_wind_observer",
            "Annular-wing wind estimate for the allocations (Gill & D'Andrea 2020, sec. 6 future work): measured motion against the vehicle model of sec. 2, damped Gauss-Newton on the acceleration residual; sampled",
        )
        .vars(VARIABLES)
        .set_starts(ATTITUDE, &[hq.w, hq.i, hq.j, hq.k])
        .set_starts(ROTOR_SPEED, &[w_h; 4])
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(VELOCITY_GAIN, d.velocity_gain)
        .set_start(ADAPTATION_RATE, d.adaptation_rate)
        .set_start(DAMPING, d.damping)
        .set_start(MAX_WIND, d.max_wind)
        .set_start(MASS, p.mass)
        .set_starts(GRAVITY, p.gravity.as_slice())
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let period = unit_params::sample_period(v, SAMPLE_PERIOD)?;
        let params = observer_params(v)?;
        let vehicle = vehicle_params(v)?;
        let observer = WindObserver::new(vehicle, params).map_err(|e| lib_error(&e))?;
        Ok(WindObserverUnit {
            observer,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_attitude: false,
            warned_failed: false,
        })
    }

    fmu_export::sample_and_hold!();
}

impl WindObserverUnit {
    fn sample(&mut self, t: f64, v: &mut Values, log: &Log) {
        let measured = MeasuredState {
            position: Vector3::zeros(),
            velocity: Vector3::from(v.array::<3>(VELOCITY)),
            attitude: unit_params::attitude_input(v, ATTITUDE, &mut self.warned_attitude, log),
            angular_velocity: Vector3::from(v.array::<3>(ANGULAR_VELOCITY)),
            rotor_speed: Vector4::from(v.array::<4>(ROTOR_SPEED)),
        };
        match self.observer.step(self.period, &measured) {
            Ok(o) => {
                v.set_array(WIND_ESTIMATE, o.wind.as_slice());
                v.set_array(RESIDUAL, o.residual.as_slice());
                v.set_integer(STATUS, SampleStatus::Ok as i32);
            }
            Err(e) => {
                let message = format!("wind observer at t = {t} s: {e}; holding the estimate");
                unit_params::warn_once(&mut self.warned_failed, log, &message);
                v.set_integer(STATUS, SampleStatus::Failed as i32);
            }
        }
    }
}

export_fmi2!(WindObserverUnit);
