//! Vehicle data of the two annular-wing quadrotors of Gill & D'Andrea (2020): the foam
//! flat-plate "white" vehicle and the E169-il "blue" vehicle.
//!
//! Every number is quoted from the paper (table, section or equation named in its comment) or
//! derived here from quoted numbers by the arithmetic shown; the few that the paper does not
//! give (motor electrical constants, rotor and vehicle inertia, arm length, rotor height, the
//! wing pitching-moment amplitude) are estimates and say so.
//!
//! Body frame (Gill Fig. 3): origin at the centre of mass, which is the quarter-chord point of
//! the ring and the crossing point of the two carbon arms; `k_B` the ring's axis, pointing
//! where the propellers push (and toward the wing's leading edge); `i_B`, `j_B` in the rotor
//! plane, *between* the rotor arms (the layout for which eq. (53)–(54) are written).

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::limits;
use crate::rigid_body::{RigidBodyError, RigidBodyParams};

const DEG: f64 = PI / 180.0;

/// A parameter that failed validation; names the field and its value so the FMU layer can
/// report it through the FMI logger.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("invalid annular-wing parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

pub(crate) fn invalid(field: &'static str, value: String, reason: impl Into<String>) -> ParamError {
    ParamError::InvalidParameter {
        field,
        value,
        reason: reason.into(),
    }
}

/// `v` in its physical range `range` (so finite); the error names `field`.
fn within(
    field: &'static str,
    v: f64,
    range: &limits::Range,
    unit: &str,
) -> Result<(), ParamError> {
    limits::check(v, range, unit).map_err(|r| invalid(field, v.to_string(), r))
}

// ---------------------------------------------------------------------------------------------
// Quoted data
// ---------------------------------------------------------------------------------------------

/// Mass of the white (foam flat-plate wing) vehicle, kg (Table 1; §2.1 "the white one (0.71 kg)").
pub const WHITE_MASS: f64 = 0.71;
/// Mass of the blue (E169-il wing) vehicle, kg (Table 1; §2.1 "the blue vehicle (0.75 kg)").
pub const BLUE_MASS: f64 = 0.75;
/// Gravity magnitude, m/s² (after eq. (9): `g^I = (0, 0, 9.81)`).
pub const GRAVITY: f64 = 9.81;
/// Air density, kg/m³. The paper gives none; ISA sea level (the flights were near 0 °C at
/// ≈ 500 m in Zurich, where ρ ≈ 1.23, so the difference is below 1 %).
pub const AIR_DENSITY: f64 = 1.225;
/// Wing diameter D, m (§2.1: "fixed to 70 cm as a design parameter"; Fig. 2).
pub const WING_DIAMETER: f64 = 0.70;
/// Propeller radius R, m: Master Airscrew MR 8×4.5 (Table 1), 8 in diameter → 4 × 0.0254.
pub const PROP_RADIUS: f64 = 4.0 * 0.0254;
/// §2.1 sizing point: airspeed, m/s ("target operating condition of 10 m/s").
pub const SIZING_AIRSPEED: f64 = 10.0;
/// §2.1 sizing point: angle of attack, rad ("12 degrees angle of attack").
pub const SIZING_ANGLE_OF_ATTACK: f64 = 12.0 * DEG;
/// §2.1 sizing point: lift, N ("7 N (about the target weight of the vehicle)").
pub const SIZING_LIFT: f64 = 7.0;
/// Colored-noise time constant τ of eq. (18), s (Table 2, shared by both wings).
pub const NOISE_TIME_CONSTANT: f64 = 0.02;
/// `Var[η_u]` of eq. (18)/(23), Table 2 (shared by both wings); see [`NOISE_STD`].
pub const NOISE_INPUT_VARIANCE: f64 = 100.0;
/// Sampling period T_s of the wind-tunnel data behind eq. (23)–(25), s (§2.2.1: 1 kHz).
pub const NOISE_SAMPLE_PERIOD: f64 = 0.001;

/// Stationary standard deviation of each wing-coefficient noise η, dimensionless: 0.0320.
///
/// Eq. (23) and (25) put `T_s` on opposite sides of the Euler step of eq. (18): (23) divides
/// the input by `T_s`, the Euler step of (18) multiplies it by `T_s`. The two literal readings
/// give absurd coefficient noise with Table 2's `Var[η_u] = 100`: innovations `η_u/T_s` have
/// σ = 10⁴ (stationary σ_η ≈ 3·10⁴), and continuous white noise of intensity 100 has
/// `σ_η² = 100 τ / 2 = 1`, i.e. noise as large as C_L itself — neither resembles the measured
/// sequence of Fig. 7 nor the tight scatter of Fig. 5. The reading consistent with eq. (18)
/// is its Euler step `η[k+1] = a η[k] + T_s η_u[k]` with `a = 1 − T_s/τ` = 0.95 (and (25) as
/// `η_u = (η[k] − a η[k−1]) / T_s`, so that Fig. 6's histogram has variance 100): innovations
/// of σ = T_s·√100 = 0.01 per millisecond sample, stationary variance
/// `T_s² Var[η_u] / (1 − a²)` = 1e-4 / 0.0975 = 1.026e-3, σ_η = 0.0320: a few hundredths on
/// coefficients of order one, the size of aeroelastic buzz on a load cell with a 0.02 N noise
/// floor (0.004 in C at 10 m/s). We keep this stationary σ and Table 2's τ and simulate the
/// process exactly for any step (`noise.rs`); the AR(1) model's own correlation time,
/// `−T_s/ln a` = 19.5 ms, differs from τ by 2.5 %.
pub const NOISE_STD: f64 = 0.032_025_630_761_017_42;

// ---------------------------------------------------------------------------------------------
// Wing coefficient fits (Table 2)
// ---------------------------------------------------------------------------------------------

/// Constants of the piecewise-linear lift and drag fits eq. (19)–(20) and the sinusoidal
/// pitching moment eq. (22), for `α ∈ [0, π]` (odd/even extension elsewhere, see
/// [`coefficients`](super::wing::coefficients)). All slopes in 1/rad, angles in rad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WingFit {
    /// `c_{l,α,0}`: lift slope on `[0, α_{l,0}]`.
    pub cl_slope_0: f64,
    /// `c_{l,α,1}`: lift slope on `[α_{l,0}, α_{l,1}]`.
    pub cl_slope_1: f64,
    /// `c_{l,α,2}`: lift slope on `[α_{l,1}, π − α_{l,1}]`.
    pub cl_slope_2: f64,
    /// `c_{l,0,1}`: lift offset on `[α_{l,0}, α_{l,1}]`.
    pub cl_offset_1: f64,
    /// `c_{l,0,2}`: lift offset on `[α_{l,1}, π − α_{l,1}]`.
    pub cl_offset_2: f64,
    /// `α_{l,0}`: first lift knot.
    pub alpha_l0: f64,
    /// `α_{l,1}`: second lift knot.
    pub alpha_l1: f64,
    /// `c_{d,α,0}`: drag slope on `[0, α_{d,0}]`.
    pub cd_slope_0: f64,
    /// `c_{d,α,1}`: drag slope on `[α_{d,0}, π/2]`.
    pub cd_slope_1: f64,
    /// `c_{d,0}`: drag offset on `[0, α_{d,0}]` (the zero-lift drag).
    pub cd_offset_0: f64,
    /// `c_{d,1}`: drag offset on `[α_{d,0}, π/2]`.
    pub cd_offset_1: f64,
    /// `α_{d,0}`: drag knot.
    pub alpha_d0: f64,
    /// `c_{p,α}` of eq. (22), `C̄_WP = c_{p,α} sin α` (negative = nose down).
    pub cp_amplitude: f64,
}

/// Table 2, white (flat-plate foam) wing, exactly as printed. The printed values are rounded
/// and do not make eq. (19)–(20) continuous (gaps up to 0.0075); use [`WingFit::white`].
/// Table 2 has no `c_{p,α}`; it is 0 here.
pub const TABLE2_WHITE: WingFit = WingFit {
    cl_slope_0: 8.78,
    cl_slope_1: 0.42,
    cl_slope_2: -1.97,
    cl_offset_1: 1.13,
    cl_offset_2: 3.10,
    alpha_l0: 0.135,
    alpha_l1: 0.825,
    cd_slope_0: 1.90,
    cd_slope_1: -2.16,
    cd_offset_0: 0.31,
    cd_offset_1: 4.87,
    alpha_d0: 1.125,
    cp_amplitude: 0.0,
};

/// Table 2, blue (E169-il) wing, exactly as printed (see [`TABLE2_WHITE`]; gaps up to 0.006).
pub const TABLE2_BLUE: WingFit = WingFit {
    cl_slope_0: 7.45,
    cl_slope_1: -0.12,
    cl_slope_2: -1.79,
    cl_offset_1: 1.38,
    cl_offset_2: 2.81,
    alpha_l0: 0.182,
    alpha_l1: 0.860,
    cd_slope_0: 1.90,
    cd_slope_1: -0.66,
    cd_offset_0: 0.16,
    cd_offset_1: 2.80,
    alpha_d0: 1.031,
    cp_amplitude: 0.0,
};

impl WingFit {
    /// White wing: Table 2 made continuous by [`reconciled`](Self::reconciled)
    /// (`c_{l,0,1}` 1.13 → 1.1286, `c_{l,0,2}` 3.10 → 3.0945, `α_{l,1}` 0.825 → 0.8225,
    /// `c_{d,1}` 4.87 → 4.8775), with the estimated `c_{p,α}` = −0.371 of
    /// [`estimated_moment_amplitude`](Self::estimated_moment_amplitude).
    pub fn white() -> Self {
        TABLE2_WHITE.reconciled().with_estimated_moment()
    }

    /// Blue wing: Table 2 made continuous by [`reconciled`](Self::reconciled)
    /// (`c_{l,0,1}` 1.38 → 1.3777, `c_{l,0,2}` 2.81 → 2.8117, `α_{l,1}` 0.860 → 0.8587,
    /// `c_{d,1}` 2.80 → 2.7994), with the estimated `c_{p,α}` = −0.441.
    pub fn blue() -> Self {
        TABLE2_BLUE.reconciled().with_estimated_moment()
    }

    /// The fit with its offsets and second lift knot recomputed so that eq. (19)–(20) are
    /// continuous; slopes, `α_{l,0}`, `c_{d,0}`, `α_{d,0}` and `c_{p,α}` are kept.
    ///
    /// Eq. (21) constrains continuity at `α_{l,0}` and `α_{l,1}`; the mirrored pieces of
    /// eq. (19) are continuous at `π − α_{l,1}` only if the middle line crosses zero at π/2.
    /// Hence `c_{l,0,1} = (c_{l,α,0} − c_{l,α,1}) α_{l,0}`, `c_{l,0,2} = −c_{l,α,2} π/2` and
    /// `α_{l,1} = (c_{l,0,2} − c_{l,0,1}) / (c_{l,α,1} − c_{l,α,2})`; for drag, continuity at
    /// `α_{d,0}` gives `c_{d,1} = (c_{d,α,0} − c_{d,α,1}) α_{d,0} + c_{d,0}` (continuity at
    /// π/2 holds by the mirror). For both wings of Table 2 every recomputed value agrees with
    /// the printed one to within 0.0075, i.e. about the printed rounding.
    pub fn reconciled(&self) -> Self {
        let cl_offset_1 = (self.cl_slope_0 - self.cl_slope_1) * self.alpha_l0;
        let cl_offset_2 = -self.cl_slope_2 * FRAC_PI_2;
        let alpha_l1 = (cl_offset_2 - cl_offset_1) / (self.cl_slope_1 - self.cl_slope_2);
        let cd_offset_1 = (self.cd_slope_0 - self.cd_slope_1) * self.alpha_d0 + self.cd_offset_0;
        Self {
            cl_offset_1,
            cl_offset_2,
            alpha_l1,
            cd_offset_1,
            ..*self
        }
    }

    /// Estimate of the missing `c_{p,α}` (Table 2 lists none): `−C̄_WD(π/2) / 4`.
    ///
    /// At α = π/2 the ring is in pure cross-flow; the force is then the drag
    /// `C̄_WD(π/2) q S` and, the flow being fore-aft symmetric along the chord, it acts at
    /// mid-chord, c/4 behind the quarter-chord reference point (Fig. 5 caption), a nose-down
    /// moment `−C̄_WD(π/2) q S c/4`. Eq. (22) is then matched at its peak, α = π/2. White:
    /// −1.4846/4 = −0.371; blue: −1.7626/4 = −0.441. The sign agrees with the tail-sitter
    /// being statically stable (moment about the quarter chord pitches the nose down).
    pub fn estimated_moment_amplitude(&self) -> f64 {
        -(self.cd_slope_1 * FRAC_PI_2 + self.cd_offset_1) / 4.0
    }

    fn with_estimated_moment(self) -> Self {
        Self {
            cp_amplitude: self.estimated_moment_amplitude(),
            ..self
        }
    }

    /// Checks every slope and offset is in [`limits::COEFFICIENT`] and the knots are in
    /// [`limits::KNOT_ANGLE`] with `α_{l,0} < α_{l,1}`, so that the pieces of eq. (19)–(20)
    /// tile `[0, π]`. Continuity is not required: [`coefficients`] evaluates the pieces as
    /// given (use [`reconciled`](Self::reconciled) for a continuous fit).
    ///
    /// [`coefficients`]: super::wing::coefficients
    pub fn validate(&self) -> Result<(), ParamError> {
        let coefficients: [(&'static str, f64, &str); 10] = [
            ("wing.cl_slope_0", self.cl_slope_0, "1/rad"),
            ("wing.cl_slope_1", self.cl_slope_1, "1/rad"),
            ("wing.cl_slope_2", self.cl_slope_2, "1/rad"),
            ("wing.cl_offset_1", self.cl_offset_1, ""),
            ("wing.cl_offset_2", self.cl_offset_2, ""),
            ("wing.cd_slope_0", self.cd_slope_0, "1/rad"),
            ("wing.cd_slope_1", self.cd_slope_1, "1/rad"),
            ("wing.cd_offset_0", self.cd_offset_0, ""),
            ("wing.cd_offset_1", self.cd_offset_1, ""),
            ("wing.cp_amplitude", self.cp_amplitude, ""),
        ];
        for (f, v, unit) in coefficients {
            within(f, v, &limits::COEFFICIENT, unit)?;
        }
        within("wing.alpha_l0", self.alpha_l0, &limits::KNOT_ANGLE, "rad")?;
        within("wing.alpha_l1", self.alpha_l1, &limits::KNOT_ANGLE, "rad")?;
        within("wing.alpha_d0", self.alpha_d0, &limits::KNOT_ANGLE, "rad")?;
        if self.alpha_l0 >= self.alpha_l1 {
            return Err(invalid(
                "wing.alpha_l0",
                self.alpha_l0.to_string(),
                format!("must be < alpha_l1 = {}", self.alpha_l1),
            ));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Propeller coefficients (Table 3)
// ---------------------------------------------------------------------------------------------

/// The twelve constants of the oblique-flow propeller model eq. (28)–(33), dimensionless.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PropellerCoefficients {
    /// `c_{PT,0}`.
    pub thrust_0: f64,
    /// `c_{PT,λc}`.
    pub thrust_lambda: f64,
    /// `c_{PT,μ²}`.
    pub thrust_mu2: f64,
    /// `c_{PT,λc²}`.
    pub thrust_lambda2: f64,
    /// `c_{PH,μ}`.
    pub h_force_mu: f64,
    /// `c_{PQ,0}`.
    pub torque_0: f64,
    /// `c_{PQ,λc}`.
    pub torque_lambda: f64,
    /// `c_{PQ,μ²}`.
    pub torque_mu2: f64,
    /// `c_{PQ,λc²}`.
    pub torque_lambda2: f64,
    /// `c_{PR,μ}`.
    pub roll_mu: f64,
    /// `c_{PP,μ}`.
    pub pitch_mu: f64,
    /// `c_{PP,λcμ}`.
    pub pitch_lambda_mu: f64,
}

impl PropellerCoefficients {
    /// Table 3 (Master Airscrew MR 8×4.5 measured on the vehicle in the wind tunnel).
    ///
    /// Normalisation: eq. (28)–(33) print `(1/2) ρ (πR)² (ΩR)²`; we read `(πR)²` as the disk
    /// area `πR²`, the usual rotor normalisation `T = C_T ρ A (ΩR)²`. With `(πR)²` = π²R² the
    /// hover figure of merit would be `FM = C_T^{3/2} / (√2 C_Q)` = 1.30 > 1 (more thrust than
    /// momentum theory allows for the shaft power); with `πR²` it is 0.73, typical of a good
    /// small propeller, and the static thrust coefficient in propeller form,
    /// `T/(ρ n² D⁴) = c_{PT,0} π³/8` = 0.143, is in the usual 0.1–0.15 range of 8×4.5 props.
    pub fn table3() -> Self {
        Self {
            thrust_0: 0.0368,
            thrust_lambda: -0.107,
            thrust_mu2: 0.060,
            thrust_lambda2: -0.306,
            h_force_mu: 0.0883,
            torque_0: 0.00483,
            torque_lambda: 0.00202,
            torque_mu2: -0.0299,
            torque_lambda2: -0.111,
            roll_mu: 0.0594,
            pitch_mu: -0.00758,
            pitch_lambda_mu: 0.0,
        }
    }

    /// Checks every constant is in [`limits::ROTOR_COEFFICIENT`], and `c_{PT,0}`, `c_{PQ,0}`
    /// in [`limits::STATIC_ROTOR_COEFFICIENT`] (> 0: the hover model must give thrust and a
    /// drag torque that opposes the rotation).
    pub fn validate(&self) -> Result<(), ParamError> {
        let fields: [(&'static str, f64); 10] = [
            ("propeller.thrust_lambda", self.thrust_lambda),
            ("propeller.thrust_mu2", self.thrust_mu2),
            ("propeller.thrust_lambda2", self.thrust_lambda2),
            ("propeller.h_force_mu", self.h_force_mu),
            ("propeller.torque_lambda", self.torque_lambda),
            ("propeller.torque_mu2", self.torque_mu2),
            ("propeller.torque_lambda2", self.torque_lambda2),
            ("propeller.roll_mu", self.roll_mu),
            ("propeller.pitch_mu", self.pitch_mu),
            ("propeller.pitch_lambda_mu", self.pitch_lambda_mu),
        ];
        for (f, v) in fields {
            within(f, v, &limits::ROTOR_COEFFICIENT, "")?;
        }
        let statics = &limits::STATIC_ROTOR_COEFFICIENT;
        within("propeller.thrust_0", self.thrust_0, statics, "")?;
        within("propeller.torque_0", self.torque_0, statics, "")?;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Estimated data
// ---------------------------------------------------------------------------------------------

/// Motor torque (= back-EMF) constant K_m of eq. (9), N·m/A = V·s/rad. Estimate: Table 1's
/// "Cobra 1400" read as a Cobra multirotor motor of K_V = 1400 rpm/V (Cobra names these by
/// K_V), `K_m = 60 / (2π · 1400)` = 6.821e-3.
pub const MOTOR_CONSTANT: f64 = 60.0 / (2.0 * PI * 1400.0);
/// Motor winding resistance R_m of eq. (9), Ω. Estimate: 22xx-size, 1400 rpm/V outrunners
/// measure 0.1–0.2 Ω phase to phase; 0.15 Ω.
pub const MOTOR_RESISTANCE: f64 = 0.15;
/// Largest motor voltage the ESC can apply, V. Estimate: 3S LiPo, 11.1 V nominal. Check: the
/// static full-voltage balance `K_m(11.1 − K_m Ω)/R_m = k_{τ,0} Ω²` gives Ω = 1178 rad/s,
/// 10.5 N per rotor (thrust/weight ≈ 6) at (11.1 − 8.03)/0.15 = 20.5 A, the rating of the
/// SN20A ESC of Table 1.
pub const SUPPLY_VOLTAGE: f64 = 11.1;
/// Axial moment of inertia J_P of one propeller with the motor's rotating bell, kg·m².
/// Estimate: an 8 in two-blade prop of ≈ 8 g with its mass concentrated toward the hub,
/// `m R²/6` = 0.008 · 0.1016² / 6 = 1.38e-5, plus a 22xx bell (≈ 10 g at ≈ 12 mm) 1.2e-6:
/// 1.5e-5. With eq. (9) this gives a speed time constant of 37 ms at hover (see `motor.rs`),
/// in the 20–50 ms range usual for 8 in props and close to the nominal profile's 30 ms
/// (ARCHITECTURE.md §10).
pub const ROTOR_INERTIA: f64 = 1.5e-5;
/// Distance `l_arm` from the centre to each rotor hub, m: 0.1871. Estimate from the geometry
/// (Fig. 2's dimensions are not in the text): the four props must fit inside the ring and not
/// touch each other, `√2 R ≤ l ≤ D/2 − R`, i.e. 0.144–0.248 m; we take the layout with equal
/// clearance tip-to-tip and tip-to-ring, `√2 l − 2R = D/2 − l − R`, so
/// `l = (D/2 + R)/(1 + √2)` = (0.35 + 0.1016)/2.4142 = 0.1871 (61 mm clearance each).
pub const ARM_LENGTH: f64 = (WING_DIAMETER / 2.0 + PROP_RADIUS) / (1.0 + std::f64::consts::SQRT_2);
/// Height of the propeller plane above the centre of mass along `k_B`, m. Estimate: props sit
/// on 22xx motors on top of the carbon arms, which cross at the centre of mass; motor plus
/// prop adapter ≈ 25 mm. The plane then lies inside the ring (leading edge at +c/4 = 30 mm),
/// as the enshrouded props of Fig. 1 do.
pub const ROTOR_HEIGHT: f64 = 0.025;

/// Mass of the white foam wing, kg. Estimate: a 70 cm ring of 0.12 m chord in ≈ 6 mm foam
/// (≈ 1.6 l at 30–40 kg/m³) plus tape and glue.
pub const WHITE_WING_MASS: f64 = 0.080;
/// Mass of the blue printed-rib, film-covered wing, kg: the white wing plus the 0.04 kg by
/// which the blue vehicle is heavier (Table 1), since "the two vehicles are the same except
/// for the wings" (Fig. 1 caption).
pub const BLUE_WING_MASS: f64 = WHITE_WING_MASS + (BLUE_MASS - WHITE_MASS);
/// Mass of one rotor unit at the end of an arm, kg. Estimate: 22xx motor 25 g, 8 in prop 8 g,
/// SN20A ESC 10 g.
pub const ROTOR_UNIT_MASS: f64 = 0.043;
/// Height of a rotor unit's centre of mass above the centre of mass, m (estimate: the motor
/// body, between arm and prop plane).
pub const ROTOR_UNIT_HEIGHT: f64 = 0.010;
/// Mass of one of the two carbon arms, kg. Estimate: 8 mm tube, ≈ 22 g/m, spanning the ring
/// (0.70 m).
pub const ARM_MASS: f64 = 0.0154;
/// Radius of the central fuselage (battery, flight computer, GPS), modelled as a solid
/// cylinder along `k_B`, m (estimate).
pub const FUSELAGE_RADIUS: f64 = 0.03;
/// Length of the central fuselage cylinder, m (estimate).
pub const FUSELAGE_LENGTH: f64 = 0.16;

/// Chord sized per §2.1, m: the chord that gives [`SIZING_LIFT`] = 7 N at 10 m/s and 12°.
///
/// §2.1 sized the chord with the theoretical model of Appendix A, whose stall constants M and
/// α₀ (eq. (A7)) are not printed, so it cannot be re-evaluated. Its small-angle slope is
/// known, though: with `α_dw ≈ α |cos θ|` and `C_dwL ≈ 4 α_dw`, eq. (A5) gives
/// `C_WL ≈ ½ ∫₀^{2π} 4 α |cos θ| dθ = 8 α`, which the measured slopes of Table 2 confirm
/// (7.45 blue, 8.78 white). We therefore size with the measured fit of the blue wing, the
/// E169-il wing that Appendix A models: `C̄_WL(12°) = c_{l,α,1}·0.20944 + c_{l,0,1}` =
/// −0.12·0.20944 + 1.37774 = 1.35261 (12° > α_{l,0} = 10.4°), and
/// `c = L / (C̄_WL ½ ρ V² D)` = 7 / (1.35261 · ½ · 1.225 · 10² · 0.70) = 7 / 57.993 =
/// 0.12070 m. Cross-check: with this chord the blue vehicle trims in level flight at 10 m/s at
/// α ≈ 10.5° (thrust carries the rest of the weight), a tilt of ≈ 80°, the largest tilt of
/// the straight-line flight (Fig. 19). The white wing gives 6.30 N at the sizing point.
pub fn sized_chord() -> f64 {
    let cl = super::wing::coefficients(&WingFit::blue(), SIZING_ANGLE_OF_ATTACK).lift;
    SIZING_LIFT / (cl * 0.5 * AIR_DENSITY * SIZING_AIRSPEED * SIZING_AIRSPEED * WING_DIAMETER)
}

/// Inertia of the vehicle about its centre of mass in body axes, kg·m², built from the
/// estimated component masses above (the paper gives no inertia), for a vehicle of total mass
/// `mass` whose wing weighs `wing_mass`:
///
/// - wing: thin cylindrical shell of radius D/2, length c, centred at mid-chord, c/4 behind
///   the centre of mass (`−k_B`): `J_zz = m a²`, `J_xx = m (a²/2 + c²/12) + m z²`;
/// - four rotor units: point masses at `l_arm` and [`ROTOR_UNIT_HEIGHT`];
/// - two carbon arms of length D through the centre, at ±45° to `i_B`:
///   `J_zz = 2 m L²/12`, `J_xx = J_yy = m L²/12`;
/// - fuselage: the rest of the mass, a solid cylinder along `k_B`, placed so that the centre
///   of mass is at the quarter chord (§2.1).
///
/// The fourfold symmetry makes the tensor diagonal with `J_xx = J_yy`. White:
/// diag(0.0097, 0.0097, 0.0173); blue: diag(0.0123, 0.0123, 0.0222).
pub fn estimated_inertia(mass: f64, wing_mass: f64, chord: f64) -> Matrix3<f64> {
    let a = WING_DIAMETER / 2.0;
    let z_wing = -chord / 4.0;
    let l = ARM_LENGTH;
    let m_units = 4.0 * ROTOR_UNIT_MASS;
    let m_arms = 2.0 * ARM_MASS;
    let m_fus = mass - wing_mass - m_units - m_arms;
    // Σ m z = 0 about the centre of mass fixes the fuselage height.
    let z_fus = -(wing_mass * z_wing + m_units * ROTOR_UNIT_HEIGHT) / m_fus;
    let (r_f, l_f) = (FUSELAGE_RADIUS, FUSELAGE_LENGTH);

    let jxx = wing_mass * (a * a / 2.0 + chord * chord / 12.0 + z_wing * z_wing)
        + m_units * (l * l / 2.0 + ROTOR_UNIT_HEIGHT * ROTOR_UNIT_HEIGHT)
        + m_arms * WING_DIAMETER * WING_DIAMETER / 24.0
        + m_fus * ((3.0 * r_f * r_f + l_f * l_f) / 12.0 + z_fus * z_fus);
    let jzz = wing_mass * a * a
        + m_units * l * l
        + m_arms * WING_DIAMETER * WING_DIAMETER / 12.0
        + m_fus * r_f * r_f / 2.0;
    Matrix3::from_diagonal(&Vector3::new(jxx, jxx, jzz))
}

/// Rotor hub positions about the centre of mass, body frame, m: `l_arm/√2 · (±1, ±1)` at
/// height [`ROTOR_HEIGHT`]. The order and sides follow eq. (53): its roll row
/// `l_arm k_{T,0}/√2 · (−, −, +, +)` is `τ_x = Σ y_i T_i` and its pitch row `(−, +, +, −)` is
/// `τ_y = −Σ x_i T_i`, so rotor 0 is at `(+, −)`, 1 at `(−, −)`, 2 at `(−, +)`, 3 at `(+, +)`.
pub fn rotor_positions() -> [Vector3<f64>; 4] {
    let s = ARM_LENGTH * FRAC_1_SQRT_2;
    let h = ROTOR_HEIGHT;
    [
        Vector3::new(s, -s, h),
        Vector3::new(-s, -s, h),
        Vector3::new(-s, s, h),
        Vector3::new(s, s, h),
    ]
}

/// Spin direction of each rotor about `+k_B` (+1 counter-clockwise seen from the tip of
/// `k_B`, i.e. the paper's `Ω_i > 0`). Eq. (53)'s yaw row `k_{τ,0} (+, −, +, −)` with eq. (33)'s
/// reaction `M_PQ ∝ sign(−Ω_i)` means rotors 0 and 2 turn with `Ω < 0`: spins (−1, +1, −1, +1).
pub const ROTOR_SPIN: [f64; 4] = [-1.0, 1.0, -1.0, 1.0];

// ---------------------------------------------------------------------------------------------
// The parameter set
// ---------------------------------------------------------------------------------------------

/// Everything the annular-wing models need. SI units; vectors in the body frame unless said.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnnularParams {
    /// Vehicle mass m, kg (eq. (6)).
    pub mass: f64,
    /// Inertia `J_B^B` of the whole vehicle (propellers included, as if not spinning) about
    /// the centre of mass, body axes, kg·m² (eq. (8)).
    pub inertia: Matrix3<f64>,
    /// Gravity in world NED, m/s² (`[0, 0, 9.81]`; the paper's `g^I` in its z-up frame).
    pub gravity: Vector3<f64>,
    /// Air density ρ, kg/m³ (eq. (13)–(15), (28)–(33)).
    pub air_density: f64,
    /// Wing diameter D, m (§2.1).
    pub diameter: f64,
    /// Wing chord c, m (§2.1 sizing, see [`sized_chord`]); the reference length of eq. (15).
    pub chord: f64,
    /// Wing reference area S, m² (eq. (13)–(15); the paper defines `S := D c`).
    pub wing_area: f64,
    /// Lift, drag and pitching-moment fits of the chosen wing (Table 2).
    pub wing: WingFit,
    /// Colored-noise time constant τ, s (eq. (18), Table 2).
    pub wing_noise_time_constant: f64,
    /// Stationary standard deviation of each wing-coefficient noise (eq. (17), see
    /// [`NOISE_STD`]).
    pub wing_noise_std: f64,
    /// Rotor hub positions `p_{P_i/B}^B` about the centre of mass, m.
    pub rotor_position: [Vector3<f64>; 4],
    /// Spin direction of each rotor about `+k_B`, ±1 (the sign of the paper's `Ω_i`).
    pub rotor_spin: [f64; 4],
    /// Axial inertia `(J_P)_{zz}` of one rotor (prop + motor bell), kg·m² (eq. (8)–(9); only
    /// the axial moment enters, since `ω_{P_i/B} = (0, 0, Ω_i)`).
    pub rotor_inertia: f64,
    /// Propeller radius R, m.
    pub prop_radius: f64,
    /// Oblique-flow propeller constants (Table 3).
    pub propeller: PropellerCoefficients,
    /// Motor torque/back-EMF constant K_m, N·m/A (eq. (9)).
    pub motor_constant: f64,
    /// Motor resistance R_m, Ω (eq. (9)).
    pub motor_resistance: f64,
    /// Largest motor voltage, V: the plant clamps `u_i` to `[0, supply_voltage]`.
    pub supply_voltage: f64,
    /// `false` (the paper): every rotor sees the body's air velocity, approximation (10).
    /// `true`: rotor i sees `v_{A/B} − ω × p_{P_i/B}` (the definition before eq. (10)), which
    /// adds the propellers' rate damping.
    pub exact_rotor_inflow: bool,
}

impl AnnularParams {
    fn common(mass: f64, wing: WingFit, wing_mass: f64) -> Self {
        let chord = sized_chord();
        Self {
            mass,
            inertia: estimated_inertia(mass, wing_mass, chord),
            gravity: Vector3::new(0.0, 0.0, GRAVITY),
            air_density: AIR_DENSITY,
            diameter: WING_DIAMETER,
            chord,
            // Eq. (13)–(15): S := D c.
            wing_area: WING_DIAMETER * chord,
            wing,
            wing_noise_time_constant: NOISE_TIME_CONSTANT,
            wing_noise_std: NOISE_STD,
            rotor_position: rotor_positions(),
            rotor_spin: ROTOR_SPIN,
            rotor_inertia: ROTOR_INERTIA,
            prop_radius: PROP_RADIUS,
            propeller: PropellerCoefficients::table3(),
            motor_constant: MOTOR_CONSTANT,
            motor_resistance: MOTOR_RESISTANCE,
            supply_voltage: SUPPLY_VOLTAGE,
            exact_rotor_inflow: false,
        }
    }

    /// The white vehicle: 0.71 kg, flat-plate foam wing (Table 1, Table 2 "White").
    pub fn white() -> Self {
        Self::common(WHITE_MASS, WingFit::white(), WHITE_WING_MASS)
    }

    /// The blue vehicle: 0.75 kg, E169-il wing (Table 1, Table 2 "Blue").
    pub fn blue() -> Self {
        Self::common(BLUE_MASS, WingFit::blue(), BLUE_WING_MASS)
    }

    /// Rotor disk area `A = π R²`, m² (the reading of eq. (28)'s `(πR)²`, see
    /// [`PropellerCoefficients::table3`]).
    pub fn disk_area(&self) -> f64 {
        PI * self.prop_radius * self.prop_radius
    }

    /// Distance of rotor `i`'s hub from the `k_B` axis, m (`l_arm` of eq. (53)); 0 for `i ≥ 4`.
    pub fn arm_length(&self, i: usize) -> f64 {
        self.rotor_position
            .get(i)
            .map_or(0.0, |r| (r.x * r.x + r.y * r.y).sqrt())
    }

    /// Checks the parameters: mass, inertia and gravity as [`RigidBodyParams::validate`];
    /// every other field in its range of [`limits`]: `air_density`; `diameter`, `chord` and
    /// `prop_radius` ([`limits::LENGTH`]); `wing_area`; `wing_noise_time_constant`
    /// ([`limits::TIME_CONSTANT`]) and `wing_noise_std` ([`limits::COEFFICIENT_NOISE_STD`]);
    /// rotor positions ([`limits::OFFSET`]); `rotor_inertia`, `motor_constant`,
    /// `motor_resistance`, `supply_voltage`; spins ±1; the wing fit and propeller constants as
    /// their own `validate`. The error names the field.
    pub fn validate(&self) -> Result<(), ParamError> {
        RigidBodyParams {
            mass: self.mass,
            inertia: self.inertia,
            gravity: self.gravity,
        }
        .validate()
        .map_err(|e| match e {
            RigidBodyError::InvalidParameter {
                field,
                value,
                reason,
            } => invalid(field, value, reason),
        })?;
        within(
            "air_density",
            self.air_density,
            &limits::AIR_DENSITY,
            "kg/m³",
        )?;
        within("diameter", self.diameter, &limits::LENGTH, "m")?;
        within("chord", self.chord, &limits::LENGTH, "m")?;
        within("wing_area", self.wing_area, &limits::AREA, "m²")?;
        within(
            "wing_noise_time_constant",
            self.wing_noise_time_constant,
            &limits::TIME_CONSTANT,
            "s",
        )?;
        within(
            "wing_noise_std",
            self.wing_noise_std,
            &limits::COEFFICIENT_NOISE_STD,
            "",
        )?;
        for c in self.rotor_position.iter().flat_map(|r| r.iter()) {
            limits::check(*c, &limits::OFFSET, "m per component").map_err(|r| {
                invalid(
                    "rotor_position",
                    format!("{:?}", self.rotor_position.map(|r| [r.x, r.y, r.z])),
                    r,
                )
            })?;
        }
        if self.rotor_spin.iter().any(|&s| s != 1.0 && s != -1.0) {
            return Err(invalid(
                "rotor_spin",
                format!("{:?}", self.rotor_spin),
                "each entry must be +1 or -1",
            ));
        }
        within(
            "rotor_inertia",
            self.rotor_inertia,
            &limits::ROTOR_INERTIA,
            "kg·m²",
        )?;
        within("prop_radius", self.prop_radius, &limits::LENGTH, "m")?;
        within(
            "motor_constant",
            self.motor_constant,
            &limits::MOTOR_CONSTANT,
            "N·m/A",
        )?;
        within(
            "motor_resistance",
            self.motor_resistance,
            &limits::MOTOR_RESISTANCE,
            "Ω",
        )?;
        within(
            "supply_voltage",
            self.supply_voltage,
            &limits::SUPPLY_VOLTAGE,
            "V",
        )?;
        self.wing.validate()?;
        self.propeller.validate()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn both_vehicles_validate() {
        AnnularParams::white().validate().unwrap();
        AnnularParams::blue().validate().unwrap();
    }

    #[test]
    fn masses_match_table_1() {
        assert_eq!(AnnularParams::white().mass, 0.71);
        assert_eq!(AnnularParams::blue().mass, 0.75);
        assert_eq!(AnnularParams::white().wing, WingFit::white());
        assert_eq!(AnnularParams::blue().wing, WingFit::blue());
    }

    #[test]
    fn derived_numbers_match_their_comments() {
        let p = AnnularParams::blue();
        assert_relative_eq!(p.chord, 0.12070, epsilon = 1e-5);
        assert_relative_eq!(p.wing_area, 0.70 * p.chord, epsilon = 1e-15);
        assert_relative_eq!(ARM_LENGTH, 0.1871, epsilon = 1e-4);
        assert_relative_eq!(p.arm_length(0), ARM_LENGTH, epsilon = 1e-12);
        assert_relative_eq!(MOTOR_CONSTANT, 6.821e-3, epsilon = 1e-6);
        assert_relative_eq!(PROP_RADIUS, 0.1016, epsilon = 1e-15);
        // σ_η² = T_s² Var[η_u] / (1 − a²), a = 1 − T_s/τ.
        let a = 1.0 - NOISE_SAMPLE_PERIOD / NOISE_TIME_CONSTANT;
        let var = NOISE_SAMPLE_PERIOD.powi(2) * NOISE_INPUT_VARIANCE / (1.0 - a * a);
        assert_relative_eq!(NOISE_STD, var.sqrt(), epsilon = 1e-15);
        assert_relative_eq!(WingFit::white().cp_amplitude, -0.371, epsilon = 1e-3);
        assert_relative_eq!(WingFit::blue().cp_amplitude, -0.441, epsilon = 1e-3);
        // Props fit inside the ring and clear each other by the same margin.
        let tip_tip = 2.0_f64.sqrt() * ARM_LENGTH - 2.0 * PROP_RADIUS;
        let tip_ring = WING_DIAMETER / 2.0 - ARM_LENGTH - PROP_RADIUS;
        assert_relative_eq!(tip_tip, tip_ring, epsilon = 1e-12);
        assert!(tip_ring > 0.05);
    }

    #[test]
    fn reconciled_fits_stay_within_the_printed_rounding() {
        for (printed, fit) in [
            (TABLE2_WHITE, WingFit::white()),
            (TABLE2_BLUE, WingFit::blue()),
        ] {
            assert!((fit.cl_offset_1 - printed.cl_offset_1).abs() < 0.0025);
            assert!((fit.cl_offset_2 - printed.cl_offset_2).abs() < 0.006);
            assert!((fit.alpha_l1 - printed.alpha_l1).abs() < 0.003);
            assert!((fit.cd_offset_1 - printed.cd_offset_1).abs() < 0.008);
            assert_eq!(fit.cl_slope_0, printed.cl_slope_0);
            assert_eq!(fit.cl_slope_1, printed.cl_slope_1);
            assert_eq!(fit.cl_slope_2, printed.cl_slope_2);
            assert_eq!(fit.alpha_l0, printed.alpha_l0);
            assert_eq!(fit.alpha_d0, printed.alpha_d0);
        }
    }

    #[test]
    fn inertia_estimate_is_physical() {
        for p in [AnnularParams::white(), AnnularParams::blue()] {
            let j = p.inertia;
            assert!(j[(2, 2)] > j[(0, 0)] && j[(0, 0)] == j[(1, 1)]);
            assert!(2.0 * j[(0, 0)] >= j[(2, 2)]);
        }
        let w = AnnularParams::white().inertia;
        assert_relative_eq!(w[(0, 0)], 0.0097, epsilon = 1e-4);
        assert_relative_eq!(w[(2, 2)], 0.0173, epsilon = 1e-4);
        let b = AnnularParams::blue().inertia;
        assert_relative_eq!(b[(0, 0)], 0.0123, epsilon = 1e-4);
        assert_relative_eq!(b[(2, 2)], 0.0222, epsilon = 1e-4);
    }

    #[test]
    fn validate_names_the_bad_field() {
        let field_of = |p: &AnnularParams| match p.validate() {
            Err(ParamError::InvalidParameter { field, .. }) => field,
            Ok(()) => "ok",
        };
        let mut p = AnnularParams::white();
        p.chord = 0.0;
        assert_eq!(field_of(&p), "chord");
        let mut p = AnnularParams::white();
        p.mass = f64::NAN;
        assert_eq!(field_of(&p), "mass");
        let mut p = AnnularParams::white();
        p.motor_resistance = -1.0;
        assert_eq!(field_of(&p), "motor_resistance");
        let mut p = AnnularParams::white();
        p.rotor_spin[2] = 0.5;
        assert_eq!(field_of(&p), "rotor_spin");
        let mut p = AnnularParams::white();
        p.rotor_position[1].z = f64::INFINITY;
        assert_eq!(field_of(&p), "rotor_position");
        let mut p = AnnularParams::white();
        p.wing.alpha_l1 = 2.0;
        assert_eq!(field_of(&p), "wing.alpha_l1");
        let mut p = AnnularParams::white();
        p.propeller.thrust_0 = -0.01;
        assert_eq!(field_of(&p), "propeller.thrust_0");
        let mut p = AnnularParams::white();
        p.wing_noise_std = -0.1;
        assert_eq!(field_of(&p), "wing_noise_std");
        let mut p = AnnularParams::white();
        p.inertia[(0, 1)] = 1.0;
        assert_eq!(field_of(&p), "inertia");
    }

    #[test]
    fn params_implement_serde() {
        // Compile-time check: the serde derives cover every field (nalgebra types included).
        fn assert_serde<T: Serialize + for<'de> Deserialize<'de>>() {}
        assert_serde::<AnnularParams>();
    }
}
