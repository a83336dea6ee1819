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

use fmu_export::{
    DualValues, Error, Log, ModelInfo, SampleClock, Setup, Store, Unit, Values, export_fmi2,
};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
pub use vars::*;
use vtol_models::annular::wing::{coefficients_generic, wing_loads_generic};
use vtol_models::annular::{AnnularParams, ParamError, WingCoefficientNoise, WingFit, WingNoise};
use vtol_models::dual;

/// `wing` values.
pub const WING_WHITE: i32 = 0;
pub const WING_BLUE: i32 = 1;
pub const WING_CUSTOM: i32 = 2;

/// The unit's variables, one declaration each; value references follow the order. The white
/// vehicle's wing parameters and fit (the defaults of `custom_wing.*`) are set in `model_info`.
#[fmu_export::variables]
pub mod vars {
    use fmu_export::declare::{Span, Var, boolean, integer, real};
    use vtol_models::annular::params::NOISE_SAMPLE_PERIOD as DEFAULT_NOISE_SAMPLE_PERIOD;
    use vtol_models::limits;

    const XYZ: &[&str] = &["x", "y", "z"];
    const NED: &[&str] = &["north", "east", "down"];
    const WXYZ: &[&str] = &["w", "x", "y", "z"];

    /// A slope or offset of the custom fit.
    const fn coefficient(name: &'static str, unit: &'static str) -> Var {
        real(name, unit).parameter().range(&limits::COEFFICIENT)
    }

    /// A knot angle of the custom fit.
    const fn knot(name: &'static str) -> Var {
        real(name, "rad").parameter().range(&limits::KNOT_ANGLE)
    }

    /// Vehicle velocity v_B/I, world NED
    pub const VELOCITY: Var = real("velocity", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);
    /// Attitude quaternion (w, x, y, z), body to world NED (default: hover, k_B up); a zero
    /// quaternion is read as the identity with a warning
    pub const ATTITUDE: Var = real("attitude", "1")
        .input()
        .starts(&[0.0, 1.0, 0.0, 0.0])
        .range(&limits::QUATERNION)
        .components(WXYZ);
    /// Wind (velocity of the air) v_A/I, world NED; v_A/B^B = R^T (wind - v), eq. (1)
    pub const WIND: Var = real("wind", "m/s")
        .input()
        .vector(3)
        .range(&limits::VELOCITY)
        .components(NED);

    /// Every input: the loads depend on all of them.
    const INPUTS: &[Span] = &[VELOCITY.span(), ATTITUDE.span(), WIND.span()];

    /// Wing force F_W^B = R_A^B (F_WD, 0, F_WL), eq. (11), body frame
    pub const FORCE: Var = real("force", "N")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Wing moment M_W^B = R_A^B (0, M_WP, 0), eq. (12), body frame, about the centre of mass
    /// (quarter chord)
    pub const MOMENT: Var = real("moment", "N.m")
        .output()
        .vector(3)
        .components(XYZ)
        .depends_on(INPUTS);
    /// Airspeed V_inf = |wind - v|
    pub const AIRSPEED: Var = real("airspeed", "m/s")
        .output()
        .depends_on(&[VELOCITY.span(), WIND.span()]);
    /// Angle of attack alpha = arccos(-v_A/B,z^B / V_inf) in [0, pi], eq. (16); 0, with zero loads,
    /// below an airspeed of 1e-3 m/s (at hover the airflow is rounding noise of arbitrary
    /// direction, and the loads there are ~1e-7 N)
    pub const ANGLE_OF_ATTACK: Var = real("angle_of_attack", "rad")
        .output()
        .display_unit("deg")
        .depends_on(INPUTS);
    /// Lift coefficient C_WL(alpha, t) = mean fit eq. (19) + noise, eq. (17)
    pub const LIFT_COEFFICIENT: Var = real("lift_coefficient", "1").output().depends_on(INPUTS);
    /// Drag coefficient C_WD(alpha, t) = mean fit eq. (20) + noise
    pub const DRAG_COEFFICIENT: Var = real("drag_coefficient", "1").output().depends_on(INPUTS);
    /// Pitching-moment coefficient C_WP(alpha, t) = mean fit eq. (22) + noise
    pub const MOMENT_COEFFICIENT: Var = real("moment_coefficient", "1").output().depends_on(INPUTS);
    /// Air density rho (ISA sea level 1.225); must be > 0
    #[vr(30)]
    pub const AIR_DENSITY: Var = real("air_density", "kg/m3")
        .parameter()
        .range(&limits::AIR_DENSITY);
    /// Wing diameter D (0.70 m, section 2.1); the reference area is S = D c
    pub const DIAMETER: Var = real("diameter", "m").parameter().range(&limits::LENGTH);
    /// Wing chord c, the pitching-moment reference length (sized for 7 N at 10 m/s and 12 deg,
    /// section 2.1)
    pub const CHORD: Var = real("chord", "m").parameter().range(&limits::LENGTH);
    /// Time constant tau of the noise process eq. (18) (Table 2: 0.02 s); must be > 0
    pub const NOISE_TIME_CONSTANT: Var = real("noise_time_constant", "s")
        .parameter()
        .range(&limits::TIME_CONSTANT);
    /// Stationary standard deviation of each coefficient noise (0.032 from Table 2's Var[eta_u] =
    /// 100, see models/src/annular/params.rs NOISE_STD); must be >= 0
    pub const NOISE_STD: Var = real("noise_std", "1")
        .parameter()
        .range(&limits::COEFFICIENT_NOISE_STD);
    /// The noise advances (exactly, for this step) at every multiple of this period and is held in
    /// between (time events in ME); must be > 0
    pub const NOISE_SAMPLE_PERIOD: Var = real("noise_sample_period", "s")
        .parameter()
        .start(DEFAULT_NOISE_SAMPLE_PERIOD)
        .range(&limits::SAMPLE_PERIOD);
    // The 13 constants of the custom fit, in the order of `fit_to_array`.
    /// c_l,alpha,0 of eq. (19): lift slope on [0, alpha_l0]; used only when wing = 2 (default: the
    /// white fit)
    #[vr(40)]
    pub const CUSTOM_WING_CL_SLOPE_0: Var = coefficient("custom_wing.cl_slope_0", "1/rad");
    /// c_l,alpha,1 of eq. (19): lift slope on [alpha_l0, alpha_l1]; used only when wing = 2
    /// (default: the white fit)
    pub const CUSTOM_WING_CL_SLOPE_1: Var = coefficient("custom_wing.cl_slope_1", "1/rad");
    /// c_l,alpha,2 of eq. (19): lift slope on [alpha_l1, pi - alpha_l1]; used only when wing = 2
    /// (default: the white fit)
    pub const CUSTOM_WING_CL_SLOPE_2: Var = coefficient("custom_wing.cl_slope_2", "1/rad");
    /// c_l,0,1 of eq. (19): lift offset on [alpha_l0, alpha_l1]; used only when wing = 2 (default:
    /// the white fit)
    pub const CUSTOM_WING_CL_OFFSET_1: Var = coefficient("custom_wing.cl_offset_1", "1");
    /// c_l,0,2 of eq. (19): lift offset on [alpha_l1, pi - alpha_l1]; used only when wing = 2
    /// (default: the white fit)
    pub const CUSTOM_WING_CL_OFFSET_2: Var = coefficient("custom_wing.cl_offset_2", "1");
    /// alpha_l,0 of eq. (19): first lift knot (0 < alpha_l0 < alpha_l1); used only when wing = 2
    /// (default: the white fit)
    pub const CUSTOM_WING_ALPHA_L0: Var = knot("custom_wing.alpha_l0");
    /// alpha_l,1 of eq. (19): second lift knot (< pi/2); used only when wing = 2 (default: the
    /// white fit)
    pub const CUSTOM_WING_ALPHA_L1: Var = knot("custom_wing.alpha_l1");
    /// c_d,alpha,0 of eq. (20): drag slope on [0, alpha_d0]; used only when wing = 2 (default: the
    /// white fit)
    pub const CUSTOM_WING_CD_SLOPE_0: Var = coefficient("custom_wing.cd_slope_0", "1/rad");
    /// c_d,alpha,1 of eq. (20): drag slope on [alpha_d0, pi/2]; used only when wing = 2 (default:
    /// the white fit)
    pub const CUSTOM_WING_CD_SLOPE_1: Var = coefficient("custom_wing.cd_slope_1", "1/rad");
    /// c_d,0 of eq. (20): zero-lift drag; used only when wing = 2 (default: the white fit)
    pub const CUSTOM_WING_CD_OFFSET_0: Var = coefficient("custom_wing.cd_offset_0", "1");
    /// c_d,1 of eq. (20): drag offset on [alpha_d0, pi/2]; used only when wing = 2 (default: the
    /// white fit)
    pub const CUSTOM_WING_CD_OFFSET_1: Var = coefficient("custom_wing.cd_offset_1", "1");
    /// alpha_d,0 of eq. (20): drag knot (0 < alpha_d0 < pi/2); used only when wing = 2 (default:
    /// the white fit)
    pub const CUSTOM_WING_ALPHA_D0: Var = knot("custom_wing.alpha_d0");
    /// c_p,alpha of eq. (22): C_WP = c_p,alpha sin(alpha), negative = nose down (not in Table 2;
    /// estimated); used only when wing = 2 (default: the white fit)
    pub const CUSTOM_WING_CP_AMPLITUDE: Var = coefficient("custom_wing.cp_amplitude", "1");
    /// Coefficient fit: 0 = white (flat plate), 1 = blue (E169-il), Table 2 made continuous with an
    /// estimated c_p,alpha; 2 = the custom_wing.* parameters
    #[vr(60)]
    pub const WING: Var = integer("wing", super::WING_WHITE).min(0.0).max(2.0);
    /// Noise seed: the same seed gives the same noise
    pub const NOISE_SEED: Var = integer("noise_seed", 1).min(0.0).max(i32::MAX as f64);
    /// Add the colored coefficient noise of eq. (17)-(18); false = exactly the mean model
    pub const NOISE_ENABLED: Var = boolean("noise_enabled", false);
}

// The custom fit is read as one array.
const _: () = assert!(CUSTOM_WING_CP_AMPLITUDE.next_vr() - CUSTOM_WING_CL_SLOPE_0.vr == 13);

/// The fit as an array, in the order of the `custom_wing.*` parameters.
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
        ModelInfo::new(
            "annular_wing_aero",
            "Annular-wing aerodynamic loads (Gill & D'Andrea 2020, eq. (11)-(22), Table 2 white/blue fits) with seeded colored coefficient noise eq. (17)-(18); NED world, body k_B = thrust axis",
        )
        .vars(VARIABLES)
        .set_start(AIR_DENSITY, p.air_density)
        .set_start(DIAMETER, p.diameter)
        .set_start(CHORD, p.chord)
        .set_start(NOISE_TIME_CONSTANT, p.wing_noise_time_constant)
        .set_start(NOISE_STD, p.wing_noise_std)
        // The 13 consecutive custom_wing.* constants.
        .set_starts(CUSTOM_WING_CL_SLOPE_0.vr, &fit_to_array(&WingFit::white()))
    }

    fn new(setup: &Setup<'_>) -> Result<Self, Error> {
        let v = setup.values;
        // The 13 consecutive custom_wing.* constants.
        let custom = v.array::<13>(CUSTOM_WING_CL_SLOPE_0.vr);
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
        self.continuous(v, &attitude);
        Ok(())
    }

    /// The derivatives are those of the wing at the held noise sample (the noise is a sampled
    /// process, constant between its events).
    const DIRECTIONAL_DERIVATIVES: bool = true;

    fn evaluate_dual(&self, _time: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        let attitude = unit_params::quaternion_of(v, ATTITUDE).unwrap_or_default();
        self.continuous(v, &attitude);
        Some(Ok(()))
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

impl WingAero {
    /// The wing loads of Gill & D'Andrea 2020 §2.2 at the inputs, written once for the
    /// evaluation (f64) and its directional derivatives (dual numbers).
    fn continuous<S: Store>(&self, v: &mut S, attitude: &UnitQuaternion<S::Scalar>) {
        let velocity = Vector3::from(v.array::<3>(VELOCITY));
        let wind = Vector3::from(v.array::<3>(WIND));
        // Eq. (1): the air velocity relative to the body, body axes.
        let air = attitude.inverse_transform_vector(&(wind - velocity));
        let noise = self.noise.value();
        let loads = wing_loads_generic(&self.params, air, &noise);
        let mean = coefficients_generic(&self.params.wing, loads.angle_of_attack);
        v.set_array(FORCE, loads.force_body.as_slice());
        v.set_array(MOMENT, loads.moment_body.as_slice());
        v.set_real(AIRSPEED, dual::norm(&air));
        v.set_real(ANGLE_OF_ATTACK, loads.angle_of_attack);
        v.set_real(LIFT_COEFFICIENT, mean.lift + noise.lift);
        v.set_real(DRAG_COEFFICIENT, mean.drag + noise.drag);
        v.set_real(MOMENT_COEFFICIENT, mean.moment + noise.moment);
    }
}

export_fmi2!(WingAero);
