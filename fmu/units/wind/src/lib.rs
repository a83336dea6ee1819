//! `wind`: mean wind, Dryden turbulence (MIL-F-8785C low altitude) and a 1-cosine gust.
//!
//! The turbulence is a sum of sinusoids with seeded phases: a stateless function of time,
//! altitude and seed, so Co-Simulation, Model Exchange and reruns all see the same wind.

use fmu_export::{Error, Log, ModelInfo, Setup, Unit, Values, Vr, export_fmi2, integer, real};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::limits;
use vtol_models::wind::{WindField, WindParams};

const POSITION: Vr = 0;
const WIND: Vr = 3;
const MEAN_WIND: Vr = 10;
const TURBULENCE_W20: Vr = 13;
const TURBULENCE_AIRSPEED: Vr = 14;
const SEED: Vr = 15;
const COMPONENTS: Vr = 16;
const GUST_AMPLITUDE: Vr = 17;
const GUST_START: Vr = 20;
const GUST_DURATION: Vr = 21;

const NED: &[&str] = &["north", "east", "down"];

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Wind {
    field: WindField,
}

impl Unit for Wind {
    fn model_info() -> ModelInfo {
        let d = WindParams::default();
        ModelInfo::new(
            "wind",
            "Wind velocity at the vehicle: mean wind + Dryden turbulence (MIL-F-8785C, low altitude) + 1-cosine gust, world NED",
        )
        .var(real("position", POSITION, "m").input().vector(3).range(&limits::POSITION).components(NED).describe("Vehicle position, world NED (altitude = -position[3] sets the turbulence scale)"))
        .var(real("wind", WIND, "m/s").output().vector(3).components(NED).depends_on(POSITION..POSITION + 3).describe("Wind velocity w, world NED"))
        .var(real("mean_wind", MEAN_WIND, "m/s").parameter().vector(3).range(&limits::WIND).components(NED).describe("Mean (steady) wind velocity, world NED"))
        .var(real("turbulence_w20", TURBULENCE_W20, "m/s").parameter().start(d.turbulence_w20).range(&limits::TURBULENCE_W20).describe("Wind speed at 20 ft setting the turbulence intensity (MIL-F-8785C: light 7.7, moderate 15.4, severe 23.2 m/s); 0 = no turbulence; at most 50 (the turbulence power grows as W20^2)"))
        .var(real("turbulence_airspeed", TURBULENCE_AIRSPEED, "m/s").parameter().start(d.turbulence_airspeed).range(&limits::TURBULENCE_AIRSPEED).describe("Nominal airspeed V converting the Dryden spatial spectra to time (frozen turbulence)"))
        .var(integer("seed", SEED, d.seed as i32).min(0.0).max(i32::MAX.into()).describe("Seed of the turbulence phases: same seed, same wind"))
        .var(integer("components", COMPONENTS, d.components as i32).min(1.0).max(1024.0).describe("Sinusoids per axis in the turbulence sum"))
        .var(real("gust_amplitude", GUST_AMPLITUDE, "m/s").parameter().vector(3).range(&limits::WIND).components(NED).describe("Peak of the 1-cosine gust, world NED"))
        .var(real("gust_start", GUST_START, "s").parameter().start(d.gust_start).range(&limits::TIME).describe("Time the gust begins"))
        .var(real("gust_duration", GUST_DURATION, "s").parameter().start(d.gust_duration).range(&limits::DURATION).describe("Length of the gust (0 = no gust)"))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let params = WindParams {
            mean_wind: Vector3::from(v.array::<3>(MEAN_WIND)),
            turbulence_w20: v.real(TURBULENCE_W20),
            turbulence_airspeed: v.real(TURBULENCE_AIRSPEED),
            seed: v.integer(SEED) as u64,
            components: v.integer(COMPONENTS) as usize,
            gust_amplitude: Vector3::from(v.array::<3>(GUST_AMPLITUDE)),
            gust_start: v.real(GUST_START),
            gust_duration: v.real(GUST_DURATION),
        };
        let field = WindField::new(&params).map_err(|e| Error::new(e.to_string()))?;
        Ok(Wind { field })
    }

    fn evaluate(&mut self, time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        let p = Vector3::from(v.array::<3>(POSITION));
        v.set_array(WIND, self.field.velocity(time, &p).as_slice());
        Ok(())
    }
}

export_fmi2!(Wind);
