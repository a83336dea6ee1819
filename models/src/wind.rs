//! Wind: mean wind + Dryden turbulence (MIL-F-8785C, low altitude) + 1-cosine discrete gust.
//!
//! The wind is a deterministic, stateless function of `(t, position, seed)`: a Co-Simulation
//! and a Model-Exchange run of the FMU, or any rerun, see exactly the same wind, and an ODE
//! solver may evaluate it at any time in any order. Turbulence is therefore not a filtered
//! white-noise state but the spectral (sum-of-sinusoids) representation of Shinozuka & Deodatis
//! (1991), *Simulation of stochastic processes by spectral representation*, Appl. Mech. Rev. 44:
//!
//! `x(t) = Σ_k A_k cos(ω_k t + φ_k)`, `A_k = sqrt(2 Φ(ω_k) Δω_k)`,
//!
//! per axis, with `N` log-spaced frequency bands, the component frequency `ω_k` jittered
//! (log-uniformly) over the middle half of its band, and `φ_k` uniform in [0, 2π), both drawn once from a
//! `Pcg64` seeded by `(seed, axis)`. Instead of the midpoint product `Φ(ω_k) Δω_k` the band
//! power is the exact integral of the Dryden PSD over the band (closed form, see
//! [`dryden_cumulative`]), and the two spectral tails outside the band range are folded into
//! the first and last band, so the variance `Σ A_k²/2` is exactly σ² for every altitude,
//! airspeed and jitter draw.
//!
//! "Frozen turbulence" (Taylor): the spatial spectrum is converted into a temporal one with the
//! nominal airspeed `V` (a parameter), so the field varies in time and, through σ(h) and L(h),
//! smoothly with altitude; it does not vary with the horizontal position.

use std::f64::consts::{FRAC_1_PI, FRAC_2_PI, PI, TAU};

use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

use crate::dual::{DualScalar, atan, clamp, lift3, max_c, powf, sqrt};
use crate::limits;

/// One international foot, m.
pub const FOOT: f64 = 0.3048;
/// One knot, m/s.
pub const KNOT: f64 = 1852.0 / 3600.0;
/// MIL-F-8785C §3.7.2.1 / MIL-HDBK-1797: wind speed at 20 ft for "light" turbulence, 15 kt.
pub const W20_LIGHT: f64 = 15.0 * KNOT;
/// MIL-F-8785C / MIL-HDBK-1797: W20 for "moderate" turbulence, 30 kt.
pub const W20_MODERATE: f64 = 30.0 * KNOT;
/// MIL-F-8785C / MIL-HDBK-1797: W20 for "severe" turbulence, 45 kt.
pub const W20_SEVERE: f64 = 45.0 * KNOT;

/// Lowest band edge of the spectral representation, rad/s (power below it is folded into the
/// first band).
pub const OMEGA_MIN: f64 = 0.01;
/// Highest band edge, rad/s (power above it is folded into the last band).
pub const OMEGA_MAX: f64 = 50.0;

/// Altitude range of the MIL-F-8785C low-altitude model, ft. Below 10 ft the 10 ft values are
/// used (the formulas degenerate at the ground), above 1000 ft the 1000 ft values (the model
/// is isotropic there and a tail-sitter flies lower; medium/high altitude is not modelled).
const H_MIN_FT: f64 = 10.0;
const H_MAX_FT: f64 = 1000.0;
/// The airspeed used in the Dryden spectra is clamped to at least this, m/s (V → 0 makes the
/// temporal spectrum infinitely narrow).
const V_MIN: f64 = 1.0;

/// A parameter that failed [`WindParams::validate`]; names the field and value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WindError {
    #[error("invalid wind parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        reason: String,
    },
}

fn invalid(field: &'static str, value: String, reason: &str) -> WindError {
    WindError::InvalidParameter {
        field,
        value,
        reason: reason.to_string(),
    }
}

/// Wind model parameters. Everything world NED, SI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindParams {
    /// Mean wind velocity (the velocity of the air), NED, m/s. Altitude-independent.
    pub mean_wind: Vector3<f64>,
    /// Turbulence intensity as the wind speed at 20 ft, W20, m/s (MIL-F-8785C); 0 = off.
    /// See [`W20_LIGHT`], [`W20_MODERATE`], [`W20_SEVERE`].
    pub turbulence_w20: f64,
    /// Nominal airspeed `V` of the vehicle through the turbulence, m/s (clamped to ≥ 1).
    pub turbulence_airspeed: f64,
    /// Seed of the turbulence phases and frequencies.
    pub seed: u64,
    /// Number of sinusoids per axis, 1..=1024.
    pub components: usize,
    /// Peak of the 1-cosine gust, NED, m/s; zero = off.
    pub gust_amplitude: Vector3<f64>,
    /// Gust onset time, s.
    pub gust_start: f64,
    /// Gust length in time, s; zero = off.
    pub gust_duration: f64,
}

impl Default for WindParams {
    /// Calm air: no mean wind, no turbulence, no gust; seed 1, 64 components, V = 10 m/s.
    fn default() -> Self {
        Self {
            mean_wind: Vector3::zeros(),
            turbulence_w20: 0.0,
            turbulence_airspeed: 10.0,
            seed: 1,
            components: 64,
            gust_amplitude: Vector3::zeros(),
            gust_start: 0.0,
            gust_duration: 0.0,
        }
    }
}

fn fmt_vector(v: &Vector3<f64>) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

impl WindParams {
    /// Checks every field against its physical range ([`limits::WIND`] for the mean wind and
    /// the gust, [`limits::TURBULENCE_W20`], [`limits::TURBULENCE_AIRSPEED`],
    /// [`limits::TIME`] for the gust onset, [`limits::DURATION`] for its length) and
    /// `components` in 1..=1024. The error names the field and its value.
    pub fn validate(&self) -> Result<(), WindError> {
        let within = |field: &'static str, value: String, v: f64, range, unit| {
            limits::check(v, range, unit).map_err(|r| invalid(field, value, &r))
        };
        for x in self.mean_wind.iter() {
            within(
                "mean_wind",
                fmt_vector(&self.mean_wind),
                *x,
                &limits::WIND,
                "m/s per component",
            )?;
        }
        let w20 = self.turbulence_w20;
        within(
            "turbulence_w20",
            w20.to_string(),
            w20,
            &limits::TURBULENCE_W20,
            "m/s (0 = off)",
        )?;
        let v = self.turbulence_airspeed;
        within(
            "turbulence_airspeed",
            v.to_string(),
            v,
            &limits::TURBULENCE_AIRSPEED,
            "m/s (values below 1 are used as 1)",
        )?;
        if !(1..=1024).contains(&self.components) {
            return Err(invalid(
                "components",
                self.components.to_string(),
                "must be in 1..=1024",
            ));
        }
        for x in self.gust_amplitude.iter() {
            within(
                "gust_amplitude",
                fmt_vector(&self.gust_amplitude),
                *x,
                &limits::WIND,
                "m/s per component",
            )?;
        }
        let t0 = self.gust_start;
        within("gust_start", t0.to_string(), t0, &limits::TIME, "s")?;
        let d = self.gust_duration;
        within(
            "gust_duration",
            d.to_string(),
            d,
            &limits::DURATION,
            "s (0 = off)",
        )?;
        Ok(())
    }
}

/// Altitude in ft used by the low-altitude model: clamped to [10, 1000] ft (NaN → 10 ft).
/// Generic: outside the clamp (and for NaN) the derivative is 0.
#[inline]
fn altitude_ft<T: DualScalar>(altitude_m: T) -> T {
    let h = altitude_m / FOOT;
    if h.re().is_nan() {
        T::from(H_MIN_FT)
    } else {
        clamp(h, H_MIN_FT, H_MAX_FT)
    }
}

/// MIL-F-8785C low-altitude turbulence intensities `(σu, σv, σw)`, m/s, for W20 in m/s:
/// `σw = 0.1 W20`, `σu = σv = σw / (0.177 + 0.000823 h)^0.4`, h in ft (MIL-HDBK-1797 fig. 262).
pub fn turbulence_sigma_law(w20: f64, altitude_m: f64) -> Vector3<f64> {
    turbulence_sigma_law_generic(w20, altitude_m)
}

/// [`turbulence_sigma_law`] over any [`DualScalar`] altitude (smooth inside [10, 1000] ft).
pub fn turbulence_sigma_law_generic<T: DualScalar>(w20: f64, altitude_m: T) -> Vector3<T> {
    let h = altitude_ft(altitude_m);
    let sw = 0.1 * w20;
    let su = T::from(sw) / powf(h * 0.000823 + 0.177, 0.4);
    Vector3::new(su, su, T::from(sw))
}

/// MIL-F-8785C low-altitude scale lengths `(Lu, Lv, Lw)`, m: `Lw = h`,
/// `Lu = Lv = h / (0.177 + 0.000823 h)^1.2`, h in ft (converted back to m).
pub fn turbulence_length_law(altitude_m: f64) -> Vector3<f64> {
    turbulence_length_law_generic(altitude_m)
}

/// [`turbulence_length_law`] over any [`DualScalar`] altitude (smooth inside [10, 1000] ft).
pub fn turbulence_length_law_generic<T: DualScalar>(altitude_m: T) -> Vector3<T> {
    let h = altitude_ft(altitude_m);
    let lu = h / powf(h * 0.000823 + 0.177, 1.2);
    Vector3::new(lu, lu, h) * T::from(FOOT)
}

/// Dryden one-sided temporal PSD, (m/s)²/(rad/s), normalised so that `∫₀^∞ Φ(ω) dω = σ²`
/// (MIL-F-8785C §3.7.2.2 with Ω = ω/V):
/// longitudinal (`axis` 0) `Φu = σ² (2L/(πV)) / (1 + (Lω/V)²)`;
/// lateral and vertical (`axis` 1, 2) `Φ = σ² (L/(πV)) (1 + 3(Lω/V)²) / (1 + (Lω/V)²)²`.
pub fn dryden_psd(axis: usize, omega: f64, sigma: f64, length: f64, airspeed: f64) -> f64 {
    let a = length / airspeed;
    let x2 = (a * omega) * (a * omega);
    if axis == 0 {
        sigma * sigma * 2.0 * a / PI / (1.0 + x2)
    } else {
        sigma * sigma * a / PI * (1.0 + 3.0 * x2) / ((1.0 + x2) * (1.0 + x2))
    }
}

/// Cumulative Dryden power `∫₀^ω Φ(ω') dω'` as a fraction of σ², with `x = Lω/V`:
/// longitudinal `(2/π) atan x`; lateral/vertical `(1/π)(2 atan x − x/(1 + x²))`.
/// Both tend to 1 as ω → ∞ (this is the normalisation check of [`dryden_psd`]).
pub fn dryden_cumulative(axis: usize, omega: f64, length: f64, airspeed: f64) -> f64 {
    let x = length / airspeed * omega;
    if axis == 0 {
        FRAC_2_PI * x.atan()
    } else {
        FRAC_1_PI * (2.0 * x.atan() - x / (1.0 + x * x))
    }
}

/// The 1-cosine discrete gust of MIL-F-8785C §3.7.3 in time:
/// `A/2 (1 − cos(2π (t − t0)/d))` for `t0 ≤ t ≤ t0 + d`, else 0; `d = 0` is off.
pub fn one_minus_cosine_gust(amplitude: &Vector3<f64>, t0: f64, d: f64, t: f64) -> Vector3<f64> {
    if d > 0.0 && t >= t0 && t <= t0 + d {
        amplitude * (0.5 * (1.0 - (TAU * (t - t0) / d).cos()))
    } else {
        Vector3::zeros()
    }
}

/// SplitMix64 finaliser: spreads a user seed over all bits before it seeds the PCG.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A wind field ready for evaluation: the parameters plus the per-axis frequencies and phases
/// drawn once at construction.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WindField {
    params: WindParams,
    /// Band edges, rad/s, `components + 1` of them, log-spaced from [`OMEGA_MIN`] to [`OMEGA_MAX`].
    edges: Vec<f64>,
    /// Component frequencies per turbulence axis (u, v, w), rad/s.
    omega: [Vec<f64>; 3],
    /// Component phases per turbulence axis, rad.
    phase: [Vec<f64>; 3],
    /// Columns: the turbulence axes u (along the horizontal mean wind), v (lateral), w (down)
    /// in NED.
    axes: Matrix3<f64>,
    /// Clamped airspeed, m/s.
    airspeed: f64,
}

impl WindField {
    /// Validates the parameters and draws the spectral representation. Axis `i` (0 = u,
    /// 1 = v, 2 = w) uses `Pcg64` stream `i` with a state derived from `seed`, so the axes
    /// are independent and each depends only on `(seed, axis, components)`.
    pub fn new(p: &WindParams) -> Result<Self, WindError> {
        p.validate()?;
        let n = p.components;
        let ratio = (OMEGA_MAX / OMEGA_MIN).ln() / n as f64;
        let edges: Vec<f64> = (0..=n)
            .map(|k| OMEGA_MIN * (ratio * k as f64).exp())
            .collect();
        let draw = |axis: usize| {
            let state = ((splitmix64(p.seed) as u128) << 64) | splitmix64(!p.seed) as u128;
            let mut rng = Pcg64::new(state, axis as u128);
            let mut om = Vec::with_capacity(n);
            let mut ph = Vec::with_capacity(n);
            for e in &edges[..n] {
                // Log-uniform jitter over the middle half of band k: breaks the periodicity
                // of a fixed grid, yet keeps neighbours at least half a band apart, so that
                // their slow beat does not inflate the scatter of a record's variance.
                let r: f64 = rng.random();
                om.push(e * (ratio * (0.25 + 0.5 * r)).exp());
                ph.push(TAU * rng.random::<f64>());
            }
            (om, ph)
        };
        let (o0, p0) = draw(0);
        let (o1, p1) = draw(1);
        let (o2, p2) = draw(2);

        // u along the horizontal mean wind (north in calm air), v = down × u (east for u north),
        // w down: a right-handed triad.
        let horiz = Vector3::new(p.mean_wind.x, p.mean_wind.y, 0.0);
        let u_dir = if horiz.norm() > 1e-6 {
            horiz.normalize()
        } else {
            Vector3::x()
        };
        let w_dir = Vector3::z();
        let v_dir = w_dir.cross(&u_dir);
        Ok(Self {
            params: p.clone(),
            edges,
            omega: [o0, o1, o2],
            phase: [p0, p1, p2],
            axes: Matrix3::from_columns(&[u_dir, v_dir, w_dir]),
            airspeed: p.turbulence_airspeed.max(V_MIN),
        })
    }

    /// The parameters this field was built from.
    pub fn params(&self) -> &WindParams {
        &self.params
    }

    /// Turbulence intensities `(σu, σv, σw)` at an altitude (m, positive up), m/s
    /// ([`turbulence_sigma_law`] with this field's W20).
    pub fn turbulence_sigma(&self, altitude_m: f64) -> Vector3<f64> {
        turbulence_sigma_law(self.params.turbulence_w20, altitude_m)
    }

    /// Dryden scale lengths `(Lu, Lv, Lw)` at an altitude, m ([`turbulence_length_law`]).
    pub fn turbulence_length(&self, altitude_m: f64) -> Vector3<f64> {
        turbulence_length_law(altitude_m)
    }

    /// The clamped airspeed `V` used in the Dryden spectra, m/s.
    pub fn turbulence_airspeed(&self) -> f64 {
        self.airspeed
    }

    /// Turbulence alone in its own axes `(u, v, w)`, m/s. Allocation-free: per axis one
    /// cosine and one square root per component, plus one `atan` per band edge for the
    /// (u, v) pair and for w.
    pub fn turbulence_uvw(&self, t: f64, altitude_m: f64) -> Vector3<f64> {
        self.turbulence_uvw_generic(t, altitude_m)
    }

    /// [`turbulence_uvw`](Self::turbulence_uvw) over any [`DualScalar`] altitude. The
    /// frequencies and phases are fixed at construction (the sampled, seeded part), so for a
    /// given `t` the turbulence is a deterministic function of the altitude, smooth inside
    /// [10, 1000] ft and constant outside (the clamp of the MIL-F-8785C law).
    pub fn turbulence_uvw_generic<T: DualScalar>(&self, t: f64, altitude_m: T) -> Vector3<T> {
        if self.params.turbulence_w20 == 0.0 {
            return Vector3::zeros();
        }
        let sigma = turbulence_sigma_law_generic(self.params.turbulence_w20, altitude_m);
        let len = turbulence_length_law_generic(altitude_m);
        let n = self.edges.len() - 1;
        let (s2u, s2w) = (sigma.x * sigma.x, sigma.z * sigma.z);
        let a_uv = len.x / self.airspeed;
        let a_w = len.z / self.airspeed;
        let (mut u, mut v, mut w) = (T::zero(), T::zero(), T::zero());
        // Cumulative fractions at the lower edge of the current band; the first band starts
        // at ω = 0 so the low-frequency tail is kept.
        let (mut fu0, mut fv0, mut fw0) = (T::zero(), T::zero(), T::zero());
        for k in 0..n {
            let (fu1, fv1, fw1) = if k + 1 == n {
                // Last band extends to ω = ∞: the high-frequency tail is kept.
                (T::one(), T::one(), T::one())
            } else {
                let e = self.edges[k + 1];
                let x = a_uv * e;
                let at = atan(x);
                let y = a_w * e;
                (
                    at * FRAC_2_PI,
                    (at * 2.0 - x / (x * x + 1.0)) * FRAC_1_PI,
                    (atan(y) * 2.0 - y / (y * y + 1.0)) * FRAC_1_PI,
                )
            };
            // A_k = sqrt(2 ∫_band Φ dω) (Shinozuka; the exact form of sqrt(2 Φ(ω_k) Δω_k)).
            let au = sqrt(max_c(s2u * 2.0 * (fu1 - fu0), 0.0));
            let av = sqrt(max_c(s2u * 2.0 * (fv1 - fv0), 0.0));
            let aw = sqrt(max_c(s2w * 2.0 * (fw1 - fw0), 0.0));
            u += au * (self.omega[0][k] * t + self.phase[0][k]).cos();
            v += av * (self.omega[1][k] * t + self.phase[1][k]).cos();
            w += aw * (self.omega[2][k] * t + self.phase[2][k]).cos();
            (fu0, fv0, fw0) = (fu1, fv1, fw1);
        }
        Vector3::new(u, v, w)
    }

    /// Wind velocity (velocity of the air) at time `t` and NED `position`, m/s: mean wind +
    /// Dryden turbulence rotated into NED + 1-cosine gust. Altitude is `−position.z`.
    pub fn velocity(&self, t: f64, position: &Vector3<f64>) -> Vector3<f64> {
        self.velocity_generic(t, position)
    }

    /// [`velocity`](Self::velocity) over any [`DualScalar`] position: the wind unit's map.
    /// Only the altitude enters (through the turbulence scales; the mean wind and the gust
    /// depend on time alone), so the derivative is along `position.z` only, and exact.
    pub fn velocity_generic<T: DualScalar>(&self, t: f64, position: &Vector3<T>) -> Vector3<T> {
        let p = &self.params;
        let turbulence = self.axes.map(T::from) * self.turbulence_uvw_generic(t, -position.z);
        let gust = one_minus_cosine_gust(&p.gust_amplitude, p.gust_start, p.gust_duration, t);
        lift3::<T>(&p.mean_wind) + turbulence + lift3::<T>(&gust)
    }
}
