//! `annular_wing_aero`: the aerodynamic loads of the annular wing (and fuselage) of Gill &
//! D'Andrea (2020), eq. (11)–(22) with the Table 2 fits of the white or blue wing, and the
//! seeded, switchable colored coefficient noise of eq. (17)–(18)
//! (`vtol_models::annular::{wing, noise}`).
//!
//! The air velocity relative to the body is `v_{A/B}^B = R^T (wind − v)` (eq. (1)); the loads
//! are body-frame force and moment about the centre of mass (the quarter chord).
//!
//! # Noise
//! Each coefficient gets an independent first-order Gauss–Markov process (eq. (18), read as
//! `η̇ = −η/τ + η_u`, stationary σ = `noise_std`, see `vtol_models::annular::params::NOISE_STD`
//! for why 0.032). With `noise_enabled` the processes advance by one exact OU step at every
//! sample instant `start + k · noise_sample_period` and are held in between: Co-Simulation
//! samples inside `doStep`, Model Exchange announces the instants as time events, so both give
//! the same sequence. The draw of sample k is a pure function of (`noise_seed`, k). Disabled
//! (the default), the loads are exactly the mean model and the unit has no time events.
//!
//! # Value references
//! | vr | variable | causality |
//! |---|---|---|
//! | 0–2 | `velocity[3]` m/s, NED | input |
//! | 3–6 | `attitude[4]` (w, x, y, z) | input |
//! | 7–9 | `wind[3]` m/s, NED | input |
//! | 10–12 | `force[3]` N, body | output |
//! | 13–15 | `moment[3]` N·m, body, about the CM | output |
//! | 16 | `airspeed` m/s | output |
//! | 17 | `angle_of_attack` rad, eq. (16) | output |
//! | 18–20 | `lift_coefficient`, `drag_coefficient`, `moment_coefficient` (noise included) | output |
//! | 30 | `air_density` kg/m³ | parameter |
//! | 31 | `diameter` m | parameter |
//! | 32 | `chord` m | parameter |
//! | 33 | `noise_time_constant` s | parameter |
//! | 34 | `noise_std` | parameter |
//! | 35 | `noise_sample_period` s | parameter |
//! | 40–52 | `custom_wing.*` (the 13 fit constants, used when `wing` = 2) | parameter |
//! | 60 | `wing` (Integer: 0 white, 1 blue, 2 custom) | parameter |
//! | 61 | `noise_seed` (Integer) | parameter |
//! | 62 | `noise_enabled` (Boolean) | parameter |

use fmu_export::{
    Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, boolean, export_fmi2, integer,
    real,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use unit_params::Ranged;
use vtol_models::annular::{
    AnnularParams, ParamError, WingCoefficientNoise, WingFit, WingNoise, coefficients, wing_loads,
};
use vtol_models::limits;

pub const VELOCITY: Vr = 0;
pub const ATTITUDE: Vr = 3;
pub const WIND: Vr = 7;
pub const FORCE: Vr = 10;
pub const MOMENT: Vr = 13;
pub const AIRSPEED: Vr = 16;
pub const ANGLE_OF_ATTACK: Vr = 17;
pub const LIFT_COEFFICIENT: Vr = 18;
pub const DRAG_COEFFICIENT: Vr = 19;
pub const MOMENT_COEFFICIENT: Vr = 20;
pub const AIR_DENSITY: Vr = 30;
pub const DIAMETER: Vr = 31;
pub const CHORD: Vr = 32;
pub const NOISE_TIME_CONSTANT: Vr = 33;
pub const NOISE_STD: Vr = 34;
pub const NOISE_SAMPLE_PERIOD: Vr = 35;
/// `custom_wing.<field>` at `CUSTOM_WING + i`, in the order of [`FIT_FIELDS`].
pub const CUSTOM_WING: Vr = 40;
/// Integer.
pub const WING: Vr = 60;
/// Integer.
pub const NOISE_SEED: Vr = 61;
/// Boolean.
pub const NOISE_ENABLED: Vr = 62;

/// `wing` values.
pub const WING_WHITE: i32 = 0;
pub const WING_BLUE: i32 = 1;
pub const WING_CUSTOM: i32 = 2;

const XYZ: &[&str] = &["x", "y", "z"];
const NED: &[&str] = &["north", "east", "down"];
const WXYZ: &[&str] = &["w", "x", "y", "z"];

/// The fields of `WingFit` (Table 2, eq. (19)–(22)): name, unit, description.
pub const FIT_FIELDS: [(&str, &str, &str); 13] = [
    (
        "cl_slope_0",
        "1/rad",
        "c_l,alpha,0 of eq. (19): lift slope on [0, alpha_l0]",
    ),
    (
        "cl_slope_1",
        "1/rad",
        "c_l,alpha,1 of eq. (19): lift slope on [alpha_l0, alpha_l1]",
    ),
    (
        "cl_slope_2",
        "1/rad",
        "c_l,alpha,2 of eq. (19): lift slope on [alpha_l1, pi - alpha_l1]",
    ),
    (
        "cl_offset_1",
        "1",
        "c_l,0,1 of eq. (19): lift offset on [alpha_l0, alpha_l1]",
    ),
    (
        "cl_offset_2",
        "1",
        "c_l,0,2 of eq. (19): lift offset on [alpha_l1, pi - alpha_l1]",
    ),
    (
        "alpha_l0",
        "rad",
        "alpha_l,0 of eq. (19): first lift knot (0 < alpha_l0 < alpha_l1)",
    ),
    (
        "alpha_l1",
        "rad",
        "alpha_l,1 of eq. (19): second lift knot (< pi/2)",
    ),
    (
        "cd_slope_0",
        "1/rad",
        "c_d,alpha,0 of eq. (20): drag slope on [0, alpha_d0]",
    ),
    (
        "cd_slope_1",
        "1/rad",
        "c_d,alpha,1 of eq. (20): drag slope on [alpha_d0, pi/2]",
    ),
    ("cd_offset_0", "1", "c_d,0 of eq. (20): zero-lift drag"),
    (
        "cd_offset_1",
        "1",
        "c_d,1 of eq. (20): drag offset on [alpha_d0, pi/2]",
    ),
    (
        "alpha_d0",
        "rad",
        "alpha_d,0 of eq. (20): drag knot (0 < alpha_d0 < pi/2)",
    ),
    (
        "cp_amplitude",
        "1",
        "c_p,alpha of eq. (22): C_WP = c_p,alpha sin(alpha), negative = nose down (not in Table 2; estimated)",
    ),
];

/// The fit as the array of [`FIT_FIELDS`].
pub fn fit_to_array(f: &WingFit) -> [f64; 13] {
    [
        f.cl_slope_0,
        f.cl_slope_1,
        f.cl_slope_2,
        f.cl_offset_1,
        f.cl_offset_2,
        f.alpha_l0,
        f.alpha_l1,
        f.cd_slope_0,
        f.cd_slope_1,
        f.cd_offset_0,
        f.cd_offset_1,
        f.alpha_d0,
        f.cp_amplitude,
    ]
}

/// Inverse of [`fit_to_array`].
pub fn fit_from_array(a: &[f64; 13]) -> WingFit {
    WingFit {
        cl_slope_0: a[0],
        cl_slope_1: a[1],
        cl_slope_2: a[2],
        cl_offset_1: a[3],
        cl_offset_2: a[4],
        alpha_l0: a[5],
        alpha_l1: a[6],
        cd_slope_0: a[7],
        cd_slope_1: a[8],
        cd_offset_0: a[9],
        cd_offset_1: a[10],
        alpha_d0: a[11],
        cp_amplitude: a[12],
    }
}

/// A library parameter error as an FMU error naming the FMU variable.
fn param_error(e: ParamError) -> Error {
    let ParamError::InvalidParameter {
        field,
        value,
        reason,
    } = e;
    let name = match field {
        "wing_noise_time_constant" => "noise_time_constant".to_string(),
        "wing_noise_std" => "noise_std".to_string(),
        f if f.starts_with("wing.") => format!("custom_{f}"),
        f => f.to_string(),
    };
    Error::new(format!("parameter '{name}' = {value}: {reason}"))
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WingAero {
    params: AnnularParams,
    noise: WingNoise,
    enabled: bool,
    period: f64,
    clock: SampleClock,
    /// Warn once per instance about a zero attitude quaternion (fmpy's first Jacobi step).
    warned_zero_attitude: bool,
}

impl WingAero {
    /// The validated parameters (`wing`, `air_density`, `diameter`, `chord`, `wing_area = D c`,
    /// noise τ and σ).
    pub fn params(&self) -> &AnnularParams {
        &self.params
    }

    /// The current (held) coefficient noise.
    pub fn noise(&self) -> WingCoefficientNoise {
        self.noise.value()
    }
}

impl Unit for WingAero {
    fn model_info() -> ModelInfo {
        let p = AnnularParams::white();
        let inputs = || (VELOCITY..WIND + 3).collect::<Vec<_>>();
        let mut info = ModelInfo::new(
            "annular_wing_aero",
            "Annular-wing aerodynamic loads (Gill & D'Andrea 2020, eq. (11)-(22), Table 2 white/blue fits) with seeded colored coefficient noise eq. (17)-(18); NED world, body k_B = thrust axis",
        )
        .var(real("velocity", VELOCITY, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Vehicle velocity v_B/I, world NED"))
        .var(real("attitude", ATTITUDE, "1").input().starts(&[0.0, 1.0, 0.0, 0.0]).range(&limits::QUATERNION).components(WXYZ).describe("Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero quaternion is read as the identity with a warning"))
        .var(real("wind", WIND, "m/s").input().vector(3).range(&limits::VELOCITY).components(NED).describe("Wind (velocity of the air) v_A/I, world NED; v_A/B^B = R^T (wind - v), eq. (1)"))
        .var(real("force", FORCE, "N").output().vector(3).components(XYZ).depends_on(inputs()).describe("Wing force F_W^B = R_A^B (F_WD, 0, F_WL), eq. (11), body frame"))
        .var(real("moment", MOMENT, "N.m").output().vector(3).components(XYZ).depends_on(inputs()).describe("Wing moment M_W^B = R_A^B (0, M_WP, 0), eq. (12), body frame, about the centre of mass (quarter chord)"))
        .var(real("airspeed", AIRSPEED, "m/s").output().depends_on((VELOCITY..VELOCITY + 3).chain(WIND..WIND + 3)).describe("Airspeed V_inf = |wind - v|"))
        .var(real("angle_of_attack", ANGLE_OF_ATTACK, "rad").output().display_unit("deg").depends_on(inputs()).describe("Angle of attack alpha = arccos(-v_A/B,z^B / V_inf) in [0, pi], eq. (16); 0, with zero loads, below an airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary direction, and the loads there are ~1e-7 N)"))
        .var(real("lift_coefficient", LIFT_COEFFICIENT, "1").output().depends_on(inputs()).describe("Lift coefficient C_WL(alpha, t) = mean fit eq. (19) + noise, eq. (17)"))
        .var(real("drag_coefficient", DRAG_COEFFICIENT, "1").output().depends_on(inputs()).describe("Drag coefficient C_WD(alpha, t) = mean fit eq. (20) + noise"))
        .var(real("moment_coefficient", MOMENT_COEFFICIENT, "1").output().depends_on(inputs()).describe("Pitching-moment coefficient C_WP(alpha, t) = mean fit eq. (22) + noise"))
        .var(real("air_density", AIR_DENSITY, "kg/m3").parameter().start(p.air_density).range(&limits::AIR_DENSITY).describe("Air density rho (ISA sea level 1.225); must be > 0"))
        .var(real("diameter", DIAMETER, "m").parameter().start(p.diameter).range(&limits::LENGTH).describe("Wing diameter D (0.70 m, section 2.1); the reference area is S = D c"))
        .var(real("chord", CHORD, "m").parameter().start(p.chord).range(&limits::LENGTH).describe("Wing chord c, the pitching-moment reference length (sized for 7 N at 10 m/s and 12 deg, section 2.1)"))
        .var(integer("wing", WING, WING_WHITE).min(0.0).max(2.0).describe("Coefficient fit: 0 = white (flat plate), 1 = blue (E169-il), Table 2 made continuous with an estimated c_p,alpha; 2 = the custom_wing.* parameters"))
        .var(boolean("noise_enabled", NOISE_ENABLED, false).describe("Add the colored coefficient noise of eq. (17)-(18); false = exactly the mean model"))
        .var(integer("noise_seed", NOISE_SEED, 1).min(0.0).max(i32::MAX.into()).describe("Noise seed: the same seed gives the same noise"))
        .var(real("noise_time_constant", NOISE_TIME_CONSTANT, "s").parameter().start(p.wing_noise_time_constant).range(&limits::TIME_CONSTANT).describe("Time constant tau of the noise process eq. (18) (Table 2: 0.02 s); must be > 0"))
        .var(real("noise_std", NOISE_STD, "1").parameter().start(p.wing_noise_std).range(&limits::COEFFICIENT_NOISE_STD).describe("Stationary standard deviation of each coefficient noise (0.032 from Table 2's Var[eta_u] = 100, see models/src/annular/params.rs NOISE_STD); must be >= 0"))
        .var(real("noise_sample_period", NOISE_SAMPLE_PERIOD, "s").parameter().start(vtol_models::annular::params::NOISE_SAMPLE_PERIOD).range(&limits::SAMPLE_PERIOD).describe("The noise advances (exactly, for this step) at every multiple of this period and is held in between (time events in ME); must be > 0"));
        let white = fit_to_array(&WingFit::white());
        for (i, (name, unit, text)) in FIT_FIELDS.iter().enumerate() {
            info = info.var(
                real(&format!("custom_wing.{name}"), CUSTOM_WING + i as Vr, unit)
                    .parameter()
                    .start(white[i])
                    .range(if name.starts_with("alpha_") {
                        &limits::KNOT_ANGLE
                    } else {
                        &limits::COEFFICIENT
                    })
                    .describe(&format!(
                        "{text}; used only when wing = 2 (default: the white fit)"
                    )),
            );
        }
        info
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        let custom = v.array::<13>(CUSTOM_WING);
        let wing = v.integer(WING);
        let fit = match wing {
            WING_WHITE => WingFit::white(),
            WING_BLUE => WingFit::blue(),
            WING_CUSTOM => fit_from_array(&custom),
            other => {
                return Err(Error::new(format!(
                    "parameter 'wing' = {other}: must be 0 (white), 1 (blue) or 2 (custom_wing.*)"
                )));
            }
        };
        if wing != WING_CUSTOM && custom != fit_to_array(&WingFit::white()) {
            setup.log.warning(
                "custom_wing.* parameters are set but ignored: they are used only when wing = 2",
            );
        }
        let mut params = AnnularParams::white();
        params.wing = fit;
        params.air_density = v.real(AIR_DENSITY);
        params.diameter = v.real(DIAMETER);
        params.chord = v.real(CHORD);
        // Eq. (13)–(15): S := D c.
        params.wing_area = params.diameter * params.chord;
        params.wing_noise_time_constant = v.real(NOISE_TIME_CONSTANT);
        params.wing_noise_std = v.real(NOISE_STD);
        params.validate().map_err(param_error)?;
        let period = v.real(NOISE_SAMPLE_PERIOD);
        if !(period.is_finite() && period > 0.0) {
            return Err(Error::new(format!(
                "parameter 'noise_sample_period' = {period}: must be finite and > 0 (s)"
            )));
        }
        let seed = v.integer(NOISE_SEED);
        let seed = u64::try_from(seed)
            .map_err(|_| Error::new(format!("parameter 'noise_seed' = {seed}: must be >= 0")))?;
        let enabled = v.boolean(NOISE_ENABLED);
        let noise = WingNoise::from_params(&params, seed, enabled).map_err(param_error)?;
        Ok(WingAero {
            params,
            noise,
            enabled,
            period,
            clock: SampleClock::new(setup.start_time, period),
            warned_zero_attitude: false,
        })
    }

    fn evaluate(&mut self, _time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let attitude =
            unit_params::attitude_input(v, ATTITUDE, &mut self.warned_zero_attitude, log);
        let velocity = Vector3::from(v.array::<3>(VELOCITY));
        let wind = Vector3::from(v.array::<3>(WIND));
        // Eq. (1): the air velocity relative to the body, body axes.
        let air = attitude.inverse_transform_vector(&(wind - velocity));
        let noise = self.noise.value();
        let loads = wing_loads(&self.params, air, &noise);
        let mean = coefficients(&self.params.wing, loads.angle_of_attack);
        v.set_array(FORCE, loads.force_body.as_slice());
        v.set_array(MOMENT, loads.moment_body.as_slice());
        v.set_real(AIRSPEED, air.norm());
        v.set_real(ANGLE_OF_ATTACK, loads.angle_of_attack);
        v.set_real(LIFT_COEFFICIENT, mean.lift + noise.lift);
        v.set_real(DRAG_COEFFICIENT, mean.drag + noise.drag);
        v.set_real(MOMENT_COEFFICIENT, mean.moment + noise.moment);
        Ok(())
    }

    fn next_event_time(&self) -> Option<f64> {
        self.enabled.then(|| self.clock.next_event_time())
    }

    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        self.enabled.then_some(&mut self.clock)
    }

    /// A noise sample: advance the three processes by one period (exact OU step) and hold.
    fn event_update(&mut self, _time: f64, _v: &mut Values, _log: &Log) -> Result<(), Error> {
        if self.enabled {
            self.clock.advance();
            self.noise.step(self.period);
        }
        Ok(())
    }
}

export_fmi2!(WingAero);
