//! `summary.json` (ARCHITECTURE.md §6.4) and the error metrics against a reference.
//!
//! Metrics are taken over every recorded row (the initial one included), so they depend on
//! `record_every` only through sampling. The attitude error is the geodesic angle
//! `2·acos|⟨q, q_ref⟩|` (the rotation that takes one attitude to the other; sign-free, so q and
//! −q count as the same attitude). Reference trajectories are straight lines `p0 + v·(t − t0)`.

use std::path::Path;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::Serialize;

use crate::error::Result;
use crate::recording::{Recording, write_atomic};

/// Contents of `summary.json`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Summary {
    pub scenario: String,
    pub vehicle: String,
    /// `ideal` / `nominal`, null for a bare system.
    pub profile: Option<String>,
    pub description: Option<String>,
    /// The system file that was run.
    pub system: String,
    pub completed: bool,
    /// Why the run failed (absent when it completed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub start_time_s: f64,
    pub stop_time_s: f64,
    pub step_s: f64,
    /// Simulated time reached from the start time.
    pub sim_time_s: f64,
    /// Wall-clock time of the stepping loop only.
    pub wall_time_s: f64,
    pub realtime_factor: f64,
    pub steps: usize,
    pub algorithm: String,
    pub position_rms_m: Option<f64>,
    pub position_max_m: Option<f64>,
    pub attitude_rms_deg: Option<f64>,
    pub sideslip_rms_deg: Option<f64>,
    pub altitude_error_max_m: Option<f64>,
    /// RMS of the horizontal wind-estimate error once the estimator has converged
    /// ([`wind_estimate_error_rms`]); absent without a wind estimator.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wind_estimate_error_rms_mps: Option<f64>,
    /// Sideslip RMS over the same rows ([`sideslip_rms_converged_deg`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sideslip_rms_converged_deg: Option<f64>,
    /// The position RMS the scenario file states as its target (null without one).
    pub target_position_rms_m: Option<f64>,
    /// Whether the run reached its stop time with `position_rms_m` within the target and,
    /// where given, `position_max_m` and `attitude_rms_deg` within the paper's figures: null
    /// without any, false when not completed ([`summary_target_met`]).
    pub target_met: Option<bool>,
    /// The paper's figure this scenario compares with, and its source (ARCHITECTURE.md §7).
    pub paper_position_rms_m: Option<f64>,
    /// The paper's largest position error (Lu §8.4), a limit `target_met` holds the run to.
    pub paper_position_max_m: Option<f64>,
    /// The paper's attitude RMS (Lu Tab. 2 δθ_RMS), a limit `target_met` holds the run to.
    pub paper_attitude_rms_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper_source: Option<String>,
    /// Final position of the vehicle component (NED, m), when one was found.
    pub final_position_m: Option<[f64; 3]>,
    /// The comparison the scenario belongs to (`vtol report` sets its phases side by side).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comparison: Option<String>,
    /// The scenario's `[[phase]]` tables as flown.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<PhaseResult>,
    /// Start values applied on top of the system's bindings (trim, `[parameters]`, `--set`),
    /// in order, so that a run can be reproduced from the summary alone.
    pub start_values: Vec<(String, serde_json::Value)>,
}

impl Summary {
    /// Write `summary.json` atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        write_atomic(path, |w| {
            serde_json::to_writer_pretty(&mut *w, self).map_err(std::io::Error::other)?;
            std::io::Write::write_all(w, b"\n")
        })
    }
}

/// What one component's `position[1..3]`, `attitude[1..4]` are compared with.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// Component whose `position[1..3]`, `attitude[1..4]` are compared.
    pub component: String,
    pub path: ReferencePath,
}

/// Reference positions and, where known, attitudes, one per recorded row.
pub type ReferenceSamples = (Vec<Vector3<f64>>, Option<Vec<UnitQuaternion<f64>>>);

#[derive(Debug, Clone, PartialEq)]
pub enum ReferencePath {
    /// A straight line from the initial position at constant velocity (NED, m/s) and attitude.
    Line {
        velocity: Vector3<f64>,
        attitude: UnitQuaternion<f64>,
    },
    /// Recorded outputs `<source>.position_ref[1..3]` and `<source>.attitude_ref[1..4]` (a
    /// trajectory or flatness unit in the system).
    Recorded { source: String },
}

impl Reference {
    pub fn line(component: &str, velocity: Vector3<f64>, attitude: UnitQuaternion<f64>) -> Self {
        Reference {
            component: component.to_owned(),
            path: ReferencePath::Line { velocity, attitude },
        }
    }

    pub fn recorded(component: &str, source: &str) -> Self {
        Reference {
            component: component.to_owned(),
            path: ReferencePath::Recorded {
                source: source.to_owned(),
            },
        }
    }

    /// Reference position and (if known) attitude at every row of `rec`.
    pub fn samples(&self, rec: &Recording) -> Option<ReferenceSamples> {
        if rec.is_empty() {
            return None;
        }
        let t = rec.time();
        match &self.path {
            ReferencePath::Line { velocity, attitude } => {
                let (pn, _, _) = state_columns(&self.component);
                let p = columns(rec, &pn)?;
                let p0 = Vector3::new(p[0][0], p[1][0], p[2][0]);
                let pos = t.iter().map(|&ti| p0 + velocity * (ti - t[0])).collect();
                Some((pos, Some(vec![*attitude; t.len()])))
            }
            ReferencePath::Recorded { source } => {
                let pn: [String; 3] =
                    std::array::from_fn(|i| format!("{source}.position_ref[{}]", i + 1));
                let an: [String; 4] =
                    std::array::from_fn(|i| format!("{source}.attitude_ref[{}]", i + 1));
                let p = columns(rec, &pn)?;
                let pos = (0..t.len())
                    .map(|r| Vector3::new(p[0][r], p[1][r], p[2][r]))
                    .collect();
                let att = columns(rec, &an).map(|q| {
                    (0..t.len())
                        .map(|r| quaternion(q[0][r], q[1][r], q[2][r], q[3][r]))
                        .collect()
                });
                Some((pos, att))
            }
        }
    }
}

/// Error metrics against a reference.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Metrics {
    pub position_rms_m: Option<f64>,
    pub position_max_m: Option<f64>,
    pub attitude_rms_deg: Option<f64>,
    pub altitude_error_max_m: Option<f64>,
}

/// The `(position, velocity, attitude)` column names of `component`.
pub fn state_columns(component: &str) -> ([String; 3], [String; 3], [String; 4]) {
    (
        std::array::from_fn(|i| format!("{component}.position[{}]", i + 1)),
        std::array::from_fn(|i| format!("{component}.velocity[{}]", i + 1)),
        std::array::from_fn(|i| format!("{component}.attitude[{}]", i + 1)),
    )
}

fn columns<const N: usize>(rec: &Recording, names: &[String; N]) -> Option<[Vec<f64>; N]> {
    let cols: Vec<Vec<f64>> = names.iter().map(|n| rec.column(n)).collect::<Option<_>>()?;
    cols.try_into().ok()
}

/// Attitude from `(w, x, y, z)` samples, normalized (an all-zero sample gives the identity).
pub fn quaternion(w: f64, x: f64, y: f64, z: f64) -> UnitQuaternion<f64> {
    let q = Quaternion::new(w, x, y, z);
    if q.norm() > 0.0 {
        UnitQuaternion::from_quaternion(q)
    } else {
        UnitQuaternion::identity()
    }
}

/// Geodesic angle between two attitudes, rad.
pub fn attitude_error(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    let d = a.quaternion().dot(b.quaternion()).abs().min(1.0);
    2.0 * d.acos()
}

/// `p − p_ref` of `reference.component` at every row of `rec`, NED, m. `None` when the
/// component's position columns or the reference are missing, or nothing was recorded.
pub fn position_errors(rec: &Recording, reference: &Reference) -> Option<Vec<Vector3<f64>>> {
    if rec.is_empty() {
        return None;
    }
    let (pn, _, _) = state_columns(&reference.component);
    let p = columns(rec, &pn)?;
    let (p_ref, _) = reference.samples(rec)?;
    Some(
        (0..rec.len())
            .map(|r| Vector3::new(p[0][r], p[1][r], p[2][r]) - p_ref[r])
            .collect(),
    )
}

/// One `[[phase]]` as flown: the altitude error `h_ref − h` (positive: below the reference,
/// the paper's "altitude drop") over the rows with `from ≤ t ≤ to`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PhaseResult {
    pub name: String,
    pub from_s: f64,
    pub to_s: f64,
    /// Largest `|h_ref − h|`, m; null when no row falls in the phase.
    pub altitude_error_max_m: Option<f64>,
    /// Mean of `h_ref − h`, m.
    pub altitude_error_mean_m: Option<f64>,
    pub paper_altitude_error_max_m: Option<f64>,
    pub paper_altitude_error_mean_m: Option<f64>,
}

/// The altitude errors `h_ref − h` of `rec` against `reference`, with their times: the
/// series a comparison plots.
pub fn altitude_errors(rec: &Recording, reference: &Reference) -> Option<Vec<(f64, f64)>> {
    let e = position_errors(rec, reference)?;
    // NED: h = −z, so h_ref − h = z − z_ref.
    Some(rec.time().iter().zip(&e).map(|(t, e)| (*t, e.z)).collect())
}

/// Each phase of `phases` measured on `rec` against `reference`.
pub fn phase_results(
    rec: &Recording,
    reference: &Reference,
    phases: &[crate::scenario::PhaseSpec],
) -> Vec<PhaseResult> {
    let errors = altitude_errors(rec, reference).unwrap_or_default();
    phases
        .iter()
        .map(|p| {
            let inside: Vec<f64> = errors
                .iter()
                .filter(|(t, _)| (p.from..=p.to).contains(t))
                .map(|(_, e)| *e)
                .collect();
            let n = inside.len() as f64;
            PhaseResult {
                name: p.name.clone(),
                from_s: p.from,
                to_s: p.to,
                altitude_error_max_m: (!inside.is_empty())
                    .then(|| inside.iter().fold(0.0_f64, |m, e| m.max(e.abs()))),
                altitude_error_mean_m: (!inside.is_empty()).then(|| inside.iter().sum::<f64>() / n),
                paper_altitude_error_max_m: p.paper_altitude_error_max_m,
                paper_altitude_error_mean_m: p.paper_altitude_error_mean_m,
            }
        })
        .collect()
}

/// RMS and maximum of `‖e‖` over the samples, m (`(NaN, 0)` for none). A non-finite sample
/// makes the RMS non-finite: a diverged flight cannot pass for a tracked one.
pub fn rms_and_max(errors: &[Vector3<f64>]) -> (f64, f64) {
    let (mut sum2, mut max) = (0.0, 0.0_f64);
    for e in errors {
        let n = e.norm();
        sum2 += n * n;
        max = max.max(n);
    }
    ((sum2 / errors.len() as f64).sqrt(), max)
}

/// Whether a run met its position target: `None` without a target; `false` when it did not
/// complete or has no finite RMS within the target.
pub fn target_met(
    completed: bool,
    position_rms_m: Option<f64>,
    target_m: Option<f64>,
) -> Option<bool> {
    targets_met(completed, &[(position_rms_m, target_m)])
}

/// [`target_met`] over several `(measured, limit)` pairs: `None` when no pair has a limit;
/// otherwise whether the run completed with every limited figure finite and within its limit.
pub fn targets_met(completed: bool, pairs: &[(Option<f64>, Option<f64>)]) -> Option<bool> {
    let limited: Vec<_> = pairs
        .iter()
        .filter_map(|(m, l)| l.map(|l| (*m, l)))
        .collect();
    (!limited.is_empty())
        .then(|| completed && limited.iter().all(|(m, l)| m.is_some_and(|m| m <= *l)))
}

/// `target_met` of a summary: its position-RMS target and, where the scenario gives them,
/// the paper's position maximum and attitude RMS.
pub fn summary_target_met(s: &Summary) -> Option<bool> {
    let mut limits = vec![
        (s.position_rms_m, s.target_position_rms_m),
        (s.position_max_m, s.paper_position_max_m),
        (s.attitude_rms_deg, s.paper_attitude_rms_deg),
    ];
    // A phase with the paper's altitude error is held to it, as the paper's largest error.
    limits.extend(
        s.phases
            .iter()
            .map(|p| (p.altitude_error_max_m, p.paper_altitude_error_max_m)),
    );
    targets_met(s.completed, &limits)
}

/// Position and attitude errors against `reference`, from the recorded initial position.
/// `None` when the component's columns are missing or nothing was recorded.
pub fn metrics(rec: &Recording, reference: &Reference) -> Option<Metrics> {
    let errors = position_errors(rec, reference)?;
    let (_, _, an) = state_columns(&reference.component);
    let q = columns(rec, &an);
    let (_, q_ref) = reference.samples(rec)?;
    let (rms, max) = rms_and_max(&errors);
    let alt_max = errors.iter().fold(0.0_f64, |m, e| m.max(e.z.abs()));
    let mut att2 = 0.0;
    if let (Some(q), Some(q_ref)) = (&q, &q_ref) {
        for (r, q_ref) in q_ref.iter().enumerate() {
            let a = quaternion(q[0][r], q[1][r], q[2][r], q[3][r]);
            let d = attitude_error(&a, q_ref);
            att2 += d * d;
        }
    }
    let n = rec.len() as f64;
    Some(Metrics {
        position_rms_m: Some(rms),
        position_max_m: Some(max),
        attitude_rms_deg: (q.is_some() && q_ref.is_some()).then(|| (att2 / n).sqrt().to_degrees()),
        altitude_error_max_m: Some(alt_max),
    })
}

/// Airspeed from which sideslip counts, m/s: the slowest level flight of Lu et al. §8.3.1.
/// Below it (hover, the start of a transition) β is the direction of a small relative wind,
/// not a flight-path error.
pub const SIDESLIP_MIN_AIRSPEED: f64 = 5.0;

/// RMS of the first `*.sideslip` column, in degrees, over the rows where the same
/// component's `airspeed` is at least [`SIDESLIP_MIN_AIRSPEED`] (all rows if it has none);
/// `None` if no row qualifies.
pub fn sideslip_rms_deg(rec: &Recording) -> Option<f64> {
    sideslip_rms_from(rec, 0)
}

/// [`sideslip_rms_deg`] over the rows from `from` on.
fn sideslip_rms_from(rec: &Recording, from: usize) -> Option<f64> {
    if rec.is_empty() {
        return None;
    }
    let c = rec.names().iter().position(|n| n.ends_with(".sideslip"))?;
    let component = &rec.names()[c][..rec.names()[c].len() - ".sideslip".len()];
    let beta = rec.column_at(c);
    let airspeed = rec
        .column_index(&format!("{component}.airspeed"))
        .map(|a| rec.column_at(a));
    let (mut s2, mut n) = (0.0, 0usize);
    for (i, b) in beta.iter().enumerate().skip(from) {
        if airspeed
            .as_ref()
            .is_none_or(|v| v[i] >= SIDESLIP_MIN_AIRSPEED)
        {
            s2 += b * b;
            n += 1;
        }
    }
    (n > 0).then(|| (s2 / n as f64).sqrt().to_degrees())
}

/// The wind estimator of the recording: the first component that outputs both
/// `wind_estimate[1]` and `updating`.
fn wind_estimator_component(rec: &Recording) -> Option<&str> {
    rec.names().iter().find_map(|n| {
        let c = n.strip_suffix(".wind_estimate[1]")?;
        rec.column_index(&format!("{c}.updating")).map(|_| c)
    })
}

/// The row from which the wind estimator counts as converged: the heading of `vehicle`'s
/// velocity has swept a half turn over the rows where the estimator updates. A constant-wind filter
/// on a pitot along the nose sees only the wind along the nose, so it has observed both
/// horizontal axes once the nose has pointed along a half circle. (The loiters fly one turn; a
/// full turn would leave only the exit transition.) `None` without an estimator or a half turn.
pub fn wind_estimator_converged_row(rec: &Recording, vehicle: &str) -> Option<usize> {
    let estimator = wind_estimator_component(rec)?;
    let updating = rec.column(&format!("{estimator}.updating"))?;
    let v_n = rec.column(&format!("{vehicle}.velocity[1]"))?;
    let v_e = rec.column(&format!("{vehicle}.velocity[2]"))?;
    // Only rows that update count: in hover the heading of a near-zero velocity is noise.
    let rows: Vec<usize> = (0..rec.len()).filter(|&i| updating[i] != 0.0).collect();
    let v_n: Vec<f64> = rows.iter().map(|&i| v_n[i]).collect();
    let v_e: Vec<f64> = rows.iter().map(|&i| v_e[i]).collect();
    Some(rows[half_turn_end(&v_n, &v_e)?])
}

/// RMS of the horizontal wind-estimate error `‖(ŵ − w)_NE‖`, m/s, from the
/// [converged row](wind_estimator_converged_row) on. `ŵ` is the estimator's `wind_estimate`,
/// `w` the first `*.wind` output (the true wind at the vehicle, turbulence included).
pub fn wind_estimate_error_rms(rec: &Recording, vehicle: &str) -> Option<f64> {
    let from = wind_estimator_converged_row(rec, vehicle)?;
    let estimator = wind_estimator_component(rec)?;
    let wind = rec
        .names()
        .iter()
        .find_map(|n| n.strip_suffix(".wind[1]"))?;
    let col = |name: String| rec.column(&name);
    let est_n = col(format!("{estimator}.wind_estimate[1]"))?;
    let est_e = col(format!("{estimator}.wind_estimate[2]"))?;
    let w_n = col(format!("{wind}.wind[1]"))?;
    let w_e = col(format!("{wind}.wind[2]"))?;
    let n = rec.len() - from;
    let s2: f64 = (from..rec.len())
        .map(|i| (est_n[i] - w_n[i]).powi(2) + (est_e[i] - w_e[i]).powi(2))
        .sum();
    (n > 0).then(|| (s2 / n as f64).sqrt())
}

/// [`sideslip_rms_deg`] from the [converged row](wind_estimator_converged_row) on: the
/// comparison of Lu Fig. 21, which flies `w̄ = 0` and `w̄ = ŵ` on an estimate that has
/// converged.
pub fn sideslip_rms_converged_deg(rec: &Recording, vehicle: &str) -> Option<f64> {
    sideslip_rms_from(rec, wind_estimator_converged_row(rec, vehicle)?)
}

/// The first index at which the heading of the horizontal velocity (north, east) has swept a
/// half turn, in either direction, from the first sample.
fn half_turn_end(v_n: &[f64], v_e: &[f64]) -> Option<usize> {
    let mut swept = 0.0_f64;
    let mut last = v_e.first()?.atan2(*v_n.first()?);
    for (i, (n, e)) in v_n.iter().zip(v_e).enumerate().skip(1) {
        let heading = e.atan2(*n);
        let d = heading - last;
        // The change in (−π, π]: rows are far closer than half a turn apart.
        swept += d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round();
        last = heading;
        if swept.abs() >= std::f64::consts::PI {
            return Some(i);
        }
    }
    None
}

/// A reference from the recording's own first row: initial velocity and attitude held.
pub fn initial_reference(rec: &Recording, component: &str) -> Option<Reference> {
    if rec.is_empty() {
        return None;
    }
    let (_, vn, an) = state_columns(component);
    let row = |n: &String| rec.column_index(n).map(|c| rec.row(0)[c]);
    let v = Vector3::new(row(&vn[0])?, row(&vn[1])?, row(&vn[2])?);
    let a = quaternion(row(&an[0])?, row(&an[1])?, row(&an[2])?, row(&an[3])?);
    Some(Reference::line(component, v, a))
}

/// The component that looks like the vehicle: has `position[1]` and `attitude[1]` outputs.
/// `preferred` wins when it qualifies.
pub fn vehicle_component(rec: &Recording, preferred: Option<&str>) -> Option<String> {
    let qualifies = |c: &str| {
        rec.column_index(&format!("{c}.position[1]")).is_some()
            && rec.column_index(&format!("{c}.attitude[1]")).is_some()
    };
    if let Some(p) = preferred
        && qualifies(p)
    {
        return Some(p.to_owned());
    }
    rec.names().iter().find_map(|n| {
        let c = n.strip_suffix(".position[1]")?;
        qualifies(c).then(|| c.to_owned())
    })
}
