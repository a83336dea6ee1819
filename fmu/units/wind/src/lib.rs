//! `wind`: mean wind, Dryden turbulence (MIL-F-8785C low altitude) and a 1-cosine gust.
//!
//! The turbulence is a sum of sinusoids with seeded phases: a stateless function of time,
//! altitude and seed, so Co-Simulation, Model Exchange and reruns all see the same wind.

use fmu_export::{DualValues, Error, Log, ModelInfo, Setup, Store, Unit, Values, export_fmi2};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vars::*;
use vtol_models::wind::{WindField, WindParams};

/// The unit's variables, one declaration each; value references follow the order. The
/// defaults of the turbulence and gust are `WindParams::default()`, set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Var, integer, real};
    use vtol_models::limits;

    const NED: &[&str] = &["north", "east", "down"];

    /// Vehicle position, world NED (altitude = -position[3] sets the turbulence scale)
    pub const POSITION: Var = real("position", "m")
        .input()
        .vector(3)
        .range(&limits::POSITION)
        .components(NED);
    /// Wind velocity w, world NED
    pub const WIND: Var = real("wind", "m/s")
        .output()
        .vector(3)
        .components(NED)
        .depends_on(&[POSITION.span()]);
    /// Mean (steady) wind velocity, world NED
    #[vr(10)]
    pub const MEAN_WIND: Var = real("mean_wind", "m/s")
        .parameter()
        .vector(3)
        .range(&limits::WIND)
        .components(NED);
    /// Wind speed at 20 ft setting the turbulence intensity (MIL-F-8785C: light 7.7, moderate
    /// 15.4, severe 23.2 m/s); 0 = no turbulence; at most 50 (the turbulence power grows as
    /// W20^2)
    pub const TURBULENCE_W20: Var = real("turbulence_w20", "m/s")
        .parameter()
        .range(&limits::TURBULENCE_W20);
    /// Nominal airspeed V converting the Dryden spatial spectra to time (frozen turbulence)
    pub const TURBULENCE_AIRSPEED: Var = real("turbulence_airspeed", "m/s")
        .parameter()
        .range(&limits::TURBULENCE_AIRSPEED);
    /// Seed of the turbulence phases: same seed, same wind
    pub const SEED: Var = integer("seed", 0).min(0.0).max(i32::MAX as f64);
    /// Sinusoids per axis in the turbulence sum
    pub const COMPONENTS: Var = integer("components", 0).min(1.0).max(1024.0);
    /// Peak of the 1-cosine gust, world NED
    pub const GUST_AMPLITUDE: Var = real("gust_amplitude", "m/s")
        .parameter()
        .vector(3)
        .range(&limits::WIND)
        .components(NED);
    /// Time the gust begins
    pub const GUST_START: Var = real("gust_start", "s").parameter().range(&limits::TIME);
    /// Length of the gust (0 = no gust)
    pub const GUST_DURATION: Var = real("gust_duration", "s")
        .parameter()
        .range(&limits::DURATION);
}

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
        .vars(VARIABLES)
        .set_start(TURBULENCE_W20, d.turbulence_w20)
        .set_start(TURBULENCE_AIRSPEED, d.turbulence_airspeed)
        .set_start(SEED, d.seed as f64)
        .set_start(COMPONENTS, d.components as f64)
        .set_start(GUST_START, d.gust_start)
        .set_start(GUST_DURATION, d.gust_duration)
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

    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate(&mut self, time: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        self.continuous(time, v);
        Ok(())
    }

    fn evaluate_dual(&self, time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        self.continuous(time, v);
        Some(Ok(()))
    }
}

impl Wind {
    /// The wind at the vehicle, written once for the evaluation (f64) and its directional
    /// derivatives (dual numbers): only the altitude enters, through the Dryden scales.
    fn continuous<S: Store>(&self, time: f64, v: &mut S) {
        let p = Vector3::from(v.array::<3>(POSITION));
        v.set_array(WIND, self.field.velocity_generic(time, &p).as_slice());
    }
}

export_fmi2!(Wind);
