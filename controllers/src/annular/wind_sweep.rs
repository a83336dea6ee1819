//! The annular wing's §5 manoeuvres (Gill & D'Andrea 2020) flown in wind from every
//! direction: the cases, the flight of one case with the library cascade, and the figures
//! each case is judged by.
//!
//! - Manoeuvres: the 60 m straight line to 10 m/s and back, and two laps of the 10 m circle
//!   at 10 m/s ([`Manoeuvre`]).
//! - Cases ([`sweep`]): calm air; a steady wind of 1.5 and 3 m/s from 8 directions; and the
//!   §5 wind (2 m/s mean, a 2 s 1-cosine gust of 3 m/s on top, along the mean) from 8
//!   directions at 3 onsets. The wing's coefficient noise (17)–(18) is on in every case but
//!   the calm reference of the ideal flights.
//! - Figures ([`CaseResult`]): position RMS and maximum over the flight, and the body-rate RMS
//!   from the gust's onset to the end of the flight (the whole flight without a gust) against
//!   the same span of the calm flight with noise. The RMS over the first 5 s after the onset
//!   is reported too: in hover the vehicle must tilt by 30–40° to stand in a 5 m/s gust,
//!   which alone doubles the body rates of a quiet hover over those 5 s.

use std::f64::consts::TAU;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use vtol_models::annular::params::AnnularParams;

use super::AnnularError;
use super::cascade::{
    AllocationMode, Cascade, CascadeGains, Disturbances, FlightStats, Gust, Sample, simulate,
};
use super::trajectory::{
    CircleTrajectory, HarmonicJerkTrajectory, MotionLimits, SetPoint, Waypoint,
};

/// Plant step of the sweep, s (RK4; the controller runs at its own 2 ms).
pub const PLANT_STEP: f64 = 1e-3;
/// Seed of the wing noise in every case.
pub const NOISE_SEED: u64 = 7;
/// The short window after a gust's onset whose body rates are reported, s.
pub const GUST_WINDOW: f64 = 5.0;

/// A §5 manoeuvre.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Manoeuvre {
    /// 60 m north and back, harmonic jerk (70) to 10 m/s, 3 s dwell at the far end.
    Line,
    /// Two laps of radius 10 m at 10 m/s (harmonic-jerk speed along the arc).
    Circle,
}

/// A manoeuvre's set-points, evaluated by [`Path::evaluate`].
#[derive(Clone, Debug)]
pub enum Path {
    Line(HarmonicJerkTrajectory),
    Circle(CircleTrajectory),
}

impl Path {
    pub fn evaluate(&self, t: f64) -> SetPoint {
        match self {
            Path::Line(l) => l.evaluate(t),
            Path::Circle(c) => c.evaluate(t),
        }
    }
}

impl Manoeuvre {
    pub const ALL: [Manoeuvre; 2] = [Manoeuvre::Line, Manoeuvre::Circle];

    /// Where both start, in hover: 20 m up at the origin.
    pub fn start() -> Vector3<f64> {
        Vector3::new(0.0, 0.0, -20.0)
    }

    /// The set-point trajectory and the flight's duration (3 s past its end), s.
    pub fn path(self) -> Result<(Path, f64), AnnularError> {
        let p0 = Self::start();
        let limits = MotionLimits::straight_line();
        Ok(match self {
            Manoeuvre::Line => {
                let far = Waypoint {
                    position: p0 + Vector3::new(60.0, 0.0, 0.0),
                    dwell: 3.0,
                };
                let home = Waypoint {
                    position: p0,
                    dwell: 0.0,
                };
                let t = HarmonicJerkTrajectory::new(1.0, p0, &[far, home], &limits)?;
                let d = t.end_time() + 3.0;
                (Path::Line(t), d)
            }
            Manoeuvre::Circle => {
                let c = CircleTrajectory::new(p0 - Vector3::x() * 10.0, 10.0, 2.0, 1.0, &limits)?;
                let d = c.end_time() + 3.0;
                (Path::Circle(c), d)
            }
        })
    }

    /// Gust onsets, s: on the line at top speed outbound, in the dwell at the far end, and at
    /// top speed on the way back; on the circle while accelerating, and twice at cruise
    /// (10 m/s from t ≈ 7 s), half a lap apart.
    pub fn gust_onsets(self) -> [f64; 3] {
        match self {
            Manoeuvre::Line => [6.0, 14.0, 21.0],
            Manoeuvre::Circle => [5.0, 8.5, 11.5],
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Manoeuvre::Line => "line",
            Manoeuvre::Circle => "circle",
        }
    }
}

/// One case of the sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindCase {
    pub manoeuvre: Manoeuvre,
    /// Steady wind, world NED, m/s.
    pub wind_mean: Vector3<f64>,
    /// The gust on top of it, if any.
    pub gust: Option<Gust>,
    /// The wing's coefficient noise on.
    pub noise: bool,
}

/// The horizontal unit vector the air moves toward, `k` eighths of a turn from north toward
/// east.
pub fn direction(k: usize) -> Vector3<f64> {
    let a = TAU * k as f64 / 8.0;
    Vector3::new(a.cos(), a.sin(), 0.0)
}

impl WindCase {
    /// Calm air, noise on or off.
    pub fn calm(manoeuvre: Manoeuvre, noise: bool) -> Self {
        Self {
            manoeuvre,
            wind_mean: Vector3::zeros(),
            gust: None,
            noise,
        }
    }

    /// A steady wind of `speed` m/s toward [`direction`]`(k)`, noise on.
    pub fn steady(manoeuvre: Manoeuvre, speed: f64, k: usize) -> Self {
        Self {
            manoeuvre,
            wind_mean: direction(k) * speed,
            gust: None,
            noise: true,
        }
    }

    /// The §5 wind toward [`direction`]`(k)`: 2 m/s mean and a 2 s gust of 3 m/s along it at
    /// `onset` s, noise on.
    pub fn section5_gust(manoeuvre: Manoeuvre, k: usize, onset: f64) -> Self {
        let d = direction(k);
        Self {
            manoeuvre,
            wind_mean: d * 2.0,
            gust: Some(Gust {
                start: onset,
                duration: 2.0,
                amplitude: 3.0,
                direction: d,
            }),
            noise: true,
        }
    }

    pub fn disturbances(&self) -> Disturbances {
        Disturbances {
            wind_mean: self.wind_mean,
            gusts: self.gust.into_iter().collect(),
            noise_enabled: self.noise,
            seed: NOISE_SEED,
        }
    }

    /// A short label: `line gust→135° @ 6 s`, `circle 3.0 m/s→90°`, `line calm`.
    pub fn label(&self) -> String {
        let heading = |v: &Vector3<f64>| v.y.atan2(v.x).to_degrees().rem_euclid(360.0).round();
        let m = self.manoeuvre.name();
        match (&self.gust, self.wind_mean.norm()) {
            (Some(g), _) => format!("{m} gust→{}° @ {} s", heading(&g.direction), g.start),
            (None, s) if s > 0.0 => format!("{m} {s:.1} m/s→{}°", heading(&self.wind_mean)),
            _ => format!("{m} calm"),
        }
    }
}

/// Every case: per manoeuvre the calm flight with noise, steady 1.5 and 3 m/s winds from 8
/// directions, and the §5 gust from 8 directions at each of 3 onsets (41 per manoeuvre).
pub fn sweep() -> Vec<WindCase> {
    let mut cases = Vec::new();
    for m in Manoeuvre::ALL {
        cases.push(WindCase::calm(m, true));
        for speed in [1.5, 3.0] {
            cases.extend((0..8).map(|k| WindCase::steady(m, speed, k)));
        }
        for onset in m.gust_onsets() {
            cases.extend((0..8).map(|k| WindCase::section5_gust(m, k, onset)));
        }
    }
    cases
}

/// Flies `case` with the default cascade on the white vehicle; every controller sample.
pub fn fly(case: &WindCase, mode: AllocationMode) -> Result<Vec<Sample>, AnnularError> {
    fly_with(
        case,
        &CascadeGains::for_vehicle(&AnnularParams::white())?,
        mode,
    )
}

/// Flies `case` with the cascade of `gains` on the white vehicle (for instance with
/// `wind_observer: None`, the paper's still-air allocations).
pub fn fly_with(
    case: &WindCase,
    gains: &CascadeGains,
    mode: AllocationMode,
) -> Result<Vec<Sample>, AnnularError> {
    let vehicle = AnnularParams::white();
    let mut cascade = Cascade::new(vehicle.clone(), *gains, mode)?;
    let (path, duration) = case.manoeuvre.path()?;
    simulate(
        &vehicle,
        &mut cascade,
        |t| path.evaluate(t),
        &case.disturbances(),
        duration,
        PLANT_STEP,
    )
}

/// RMS of `‖ω‖` over the samples with `t ∈ [from, to)`, rad/s.
pub fn body_rate_rms(samples: &[Sample], from: f64, to: f64) -> f64 {
    let (sum, n) = samples
        .iter()
        .filter(|s| s.time >= from && s.time < to)
        .fold((0.0, 0usize), |(sum, n), s| {
            (sum + s.angular_velocity.norm_squared(), n + 1)
        });
    if n == 0 { 0.0 } else { (sum / n as f64).sqrt() }
}

/// The figures of one case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    pub case: WindCase,
    pub stats: FlightStats,
    /// Body-rate RMS from the gust's onset to the end (the whole flight without a gust),
    /// rad/s.
    pub body_rate_rms: f64,
    /// The same span of the calm flight with noise, rad/s.
    pub calm_body_rate_rms: f64,
    /// Body-rate RMS over the [`GUST_WINDOW`] after the onset (the whole flight without a
    /// gust), rad/s: reported, not judged.
    pub body_rate_rms_window: f64,
    /// The same window of the calm flight, rad/s.
    pub calm_body_rate_rms_window: f64,
}

impl CaseResult {
    /// The targets: ≤ 0.3 m RMS, ≤ 1 m max, body-rate RMS within 2× of calm.
    pub fn meets_targets(&self) -> bool {
        meets_position_targets(&self.stats) && self.body_rate_rms <= 2.0 * self.calm_body_rate_rms
    }
}

/// The position targets of every case: ≤ 0.3 m RMS and ≤ 1 m max.
pub fn meets_position_targets(stats: &FlightStats) -> bool {
    stats.position_rms <= 0.3 && stats.position_max <= 1.0
}

/// Every case of [`sweep`], each judged against its manoeuvre's calm flight with noise;
/// `report` sees each result as it comes.
pub fn run(
    mode: AllocationMode,
    mut report: impl FnMut(&CaseResult),
) -> Result<Vec<CaseResult>, AnnularError> {
    let mut results = Vec::new();
    for m in Manoeuvre::ALL {
        let calm = fly(&WindCase::calm(m, true), mode)?;
        for case in sweep().iter().filter(|c| c.manoeuvre == m) {
            let r = evaluate(case, &calm, mode)?;
            report(&r);
            results.push(r);
        }
    }
    Ok(results)
}

/// When the body rates are compared: from the gust's onset, or the whole flight.
fn after_gust(case: &WindCase) -> f64 {
    case.gust.map_or(0.0, |g| g.start)
}

/// Flies `case` and judges it against `calm` (the same manoeuvre's calm flight with noise).
pub fn evaluate(
    case: &WindCase,
    calm: &[Sample],
    mode: AllocationMode,
) -> Result<CaseResult, AnnularError> {
    let samples = fly(case, mode)?;
    let from = after_gust(case);
    let to = if case.gust.is_some() {
        from + GUST_WINDOW
    } else {
        f64::INFINITY
    };
    Ok(CaseResult {
        case: *case,
        stats: FlightStats::of(&samples),
        body_rate_rms: body_rate_rms(&samples, from, f64::INFINITY),
        calm_body_rate_rms: body_rate_rms(calm, from, f64::INFINITY),
        body_rate_rms_window: body_rate_rms(&samples, from, to),
        calm_body_rate_rms_window: body_rate_rms(calm, from, to),
    })
}

/// Markdown table of the worst case per manoeuvre and wind direction: the largest position
/// RMS and maximum, and the largest ratio of body-rate RMS to calm, over the steady and gust
/// cases toward that direction.
pub fn worst_per_direction_table(results: &[CaseResult]) -> String {
    let mut t = String::from(
        "| manoeuvre | wind toward | cases | worst RMS (m) | worst max (m) | worst ω RMS / calm | all met |\n|---|---|---|---|---|---|---|\n",
    );
    for m in Manoeuvre::ALL {
        for k in 0..8 {
            let d = direction(k);
            let of_dir: Vec<&CaseResult> = results
                .iter()
                .filter(|r| r.case.manoeuvre == m && r.case.wind_mean.norm() > 0.0)
                .filter(|r| (r.case.wind_mean.normalize() - d).norm() < 1e-9)
                .collect();
            if of_dir.is_empty() {
                continue;
            }
            let worst =
                |f: &dyn Fn(&CaseResult) -> f64| of_dir.iter().map(|r| f(r)).fold(0.0f64, f64::max);
            t += &format!(
                "| {} | {}° | {} | {:.3} | {:.3} | {:.2} | {} |\n",
                m.name(),
                45 * k,
                of_dir.len(),
                worst(&|r| r.stats.position_rms),
                worst(&|r| r.stats.position_max),
                worst(&|r| r.body_rate_rms / r.calm_body_rate_rms.max(1e-12)),
                if of_dir.iter().all(|r| r.meets_targets()) {
                    "yes"
                } else {
                    "no"
                },
            );
        }
    }
    t
}
