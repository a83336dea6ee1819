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
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–2 | `velocity[3]` m/s, NED | input |
//! | 3–6 | `attitude[4]` (w, x, y, z), body → NED | input |
//! | 7–9 | `angular_velocity[3]` rad/s, body | input |
//! | 10–13 | `rotor_speed[4]` rad/s | input |
//! | 20–22 | `wind_estimate[3]` m/s, NED | discrete output |
//! | 23–25 | `residual[3]` m/s², NED | discrete output |
//! | 26 | `status` (Integer: 0 ok, 1 failed, held) | discrete output |
//! | 50 | `sample_period` s | parameter |
//! | 51 | `vehicle` (Integer: 0 white, 1 blue) | parameter |
//! | 52 | `air_density` kg/m³ | parameter |
//! | 53 | `velocity_gain` 1/s | parameter |
//! | 54 | `adaptation_rate` 1/s | parameter |
//! | 55 | `damping` 1/s | parameter |
//! | 56 | `max_wind` m/s | parameter |
//! | 57 | `mass` kg | parameter |
//! | 58–60 | `gravity[3]` m/s², NED | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, export_fmi2, integer, real,
};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_controllers::annular::AnnularError;
use vtol_controllers::annular::cascade::MeasuredState;
use vtol_controllers::annular::hover_attitude;
use vtol_controllers::annular::wind_observer::{WindObserver, WindObserverParams};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient};
use vtol_models::limits;

pub const VELOCITY: Vr = 0;
pub const ATTITUDE: Vr = 3;
pub const ANGULAR_VELOCITY: Vr = 7;
pub const ROTOR_SPEED: Vr = 10;
pub const WIND_ESTIMATE: Vr = 20;
pub const RESIDUAL: Vr = 23;
/// Integer.
pub const STATUS: Vr = 26;
pub const SAMPLE_PERIOD: Vr = 50;
/// Integer.
pub const VEHICLE: Vr = 51;
pub const AIR_DENSITY: Vr = 52;
pub const VELOCITY_GAIN: Vr = 53;
pub const ADAPTATION_RATE: Vr = 54;
pub const DAMPING: Vr = 55;
pub const MAX_WIND: Vr = 56;
pub const MASS: Vr = 57;
pub const GRAVITY: Vr = 58;

/// Default sample period, s (500 Hz).
pub const DEFAULT_SAMPLE_PERIOD: f64 = 0.002;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];
const ROTORS: &[&str] = &["rotor 0", "rotor 1", "rotor 2", "rotor 3"];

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
        let inputs: Vec<Vr> = (VELOCITY..ROTOR_SPEED + 4).collect();
        let out = |name: &str, vr: Vr, unit: &'static str| {
            real(name, vr, unit)
                .discrete_output()
                .depends_on(inputs.clone())
        };
        ModelInfo::new(
            "annular_wind_observer",
            "Annular-wing wind estimate for the allocations (Gill & D'Andrea 2020, sec. 6 future work): measured motion against the vehicle model of sec. 2, damped Gauss-Newton on the acceleration residual; sampled",
        )
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Measured velocity, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[hq.w, hq.i, hq.j, hq.k]).range(&limits::QUATERNION).components(WXYZ).describe("Measured attitude, quaternion (w, x, y, z), body to world NED; zero is read as the identity with a warning"))
        .var(real("angular_velocity", ANGULAR_VELOCITY, "rad/s").input().vector(3).range(&limits::ANGULAR_VELOCITY).components(XYZ).describe("Measured body rate, body frame"))
        .var(real("rotor_speed", ROTOR_SPEED, "rad/s").input().starts(&[w_h; 4]).range(&limits::SIGNED_ROTOR_SPEED).components(ROTORS).describe("Measured rotor speed magnitudes (default: hover)"))
        .var(out("wind_estimate", WIND_ESTIMATE, "m/s").vector(3).components(NED).describe("Estimated wind w (velocity of the air), world NED, horizontal (down component 0); for annular_position_control.wind_estimate"))
        .var(out("residual", RESIDUAL, "m/s2").vector(3).components(NED).describe("Acceleration the model with the estimate does not explain, world NED (low-passed at velocity_gain)"))
        .var(integer("status", STATUS, 0).discrete_output().depends_on(inputs).describe("0 ok; 1 the sample failed (a non-finite input): estimate held"))
        .var(real("sample_period", SAMPLE_PERIOD, "s").parameter().start(DEFAULT_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("Sample period (500 Hz, the cascade's: a held estimate would step the allocations' command); must be > 0"))
        .var(integer("vehicle", VEHICLE, 0).min(0.0).max(1.0).describe("Vehicle model of the loads (wing fit, Table 2; propellers, Table 3): 0 = white, 1 = blue"))
        .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho of the load model; must be > 0"))
        .var(real("velocity_gain", VELOCITY_GAIN, "1/s").parameter().start(d.velocity_gain).range(&WindObserverParams::GAIN).describe("Velocity-observer gain l: the residual is the acceleration error low-passed at this bandwidth"))
        .var(real("adaptation_rate", ADAPTATION_RATE, "1/s").parameter().start(d.adaptation_rate).range(&WindObserverParams::GAIN).describe("Adaptation rate k_w: the bandwidth at which the estimate follows the wind; 0 freezes it"))
        .var(real("damping", DAMPING, "1/s").parameter().start(d.damping).range(&WindObserverParams::DAMPING).describe("Levenberg-Marquardt damping lambda: below this sensitivity |da/dw| (hover) the estimate is held rather than adapted; must be > 0"))
        .var(real("max_wind", MAX_WIND, "m/s").parameter().start(d.max_wind).range(&WindObserverParams::MAX_WIND).describe("Bound on the norm of the estimate"))
        .var(real("mass", MASS, "kg").parameter().start(p.mass).range(&limits::MASS).describe("Vehicle mass m of the model, eq. (6) (white: 0.71 kg); must be > 0"))
        .var(real("gravity", GRAVITY, "m/s2").parameter().starts(p.gravity.as_slice()).range(&limits::GRAVITY).components(NED).describe("Gravity g, world NED"))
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
                v.set_integer(STATUS, 0);
            }
            Err(e) => {
                let message = format!("wind observer at t = {t} s: {e}; holding the estimate");
                unit_params::warn_once(&mut self.warned_failed, log, &message);
                v.set_integer(STATUS, 1);
            }
        }
    }
}

export_fmi2!(WindObserverUnit);
