//! `vtol report` (ARCHITECTURE.md §6.6): fly every scenario of a folder and tabulate the summaries
//! beside the papers' figures, as `report.json` (the summaries) and `report.md`.
//!
//! Each scenario's outputs go to `DIR/<scenario>/` (`results.csv`, `summary.json`,
//! `plot.png`). A flight that diverges or misses its target is a result, not an error: it is
//! tabulated with ✗. Errors are what keeps a scenario from being reported at all: a scenario
//! or system that cannot be loaded, an output that cannot be written.

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::compare;
use crate::error::{Error, Result};
use crate::recording::write_atomic;
use crate::runner::{RunRequest, run};
use crate::scenario::Scenario;
use crate::summary::Summary;

/// The scenario files of `dir`, sorted by name.
pub fn scenarios(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// How `report.md` is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReportOptions {
    /// Link each scenario's name to its plot, `<scenario>/plot.png` (relative to `report.md`).
    /// Without links the table says how to draw the plots instead: the form committed as
    /// `examples/results.md`, where the plots are not.
    pub plot_links: bool,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions { plot_links: true }
    }
}

/// One scenario flown (or not) by [`report_with`].
#[derive(Debug)]
pub struct Progress<'a> {
    /// 1-based position and the number of scenarios.
    pub index: usize,
    pub total: usize,
    /// The scenario file.
    pub file: &'a Path,
    /// Its summary, when there is one (also for a scenario that failed to load).
    pub summary: Option<&'a Summary>,
    /// Seconds from the start of this scenario to its outputs written.
    pub elapsed_s: f64,
    /// What kept it from being reported fully, if anything.
    pub error: Option<&'a str>,
}

/// What [`report_with`] did.
#[derive(Debug, Default)]
pub struct Outcome {
    /// The summaries in file order, one per scenario that got as far as a `summary.json`.
    pub summaries: Vec<Summary>,
    /// `(scenario file, message)` for every scenario that could not be loaded or whose
    /// outputs could not be written.
    pub errors: Vec<(PathBuf, String)>,
}

/// [`report_with`] with links to the plots and no progress: the summaries, or the first error.
pub fn report(scenario_dir: &Path, out: &Path) -> Result<Vec<Summary>> {
    let outcome = report_with(scenario_dir, out, ReportOptions::default(), &mut |_| {})?;
    match outcome.errors.into_iter().next() {
        None => Ok(outcome.summaries),
        Some((file, message)) => Err(Error::Config(format!("{}: {message}", file.display()))),
    }
}

/// Fly each scenario of `scenario_dir` into `out/<name>/`, calling `progress` after each, and
/// write `out/report.json` and `out/report.md`. A scenario that fails is recorded in
/// [`Outcome::errors`] and the others still fly; `Err` only when the report itself cannot be
/// written (or the folder not read).
pub fn report_with(
    scenario_dir: &Path,
    out: &Path,
    options: ReportOptions,
    progress: &mut dyn FnMut(&Progress),
) -> Result<Outcome> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let files = scenarios(scenario_dir)?;
    let mut outcome = Outcome::default();
    let mut flown = Vec::new();
    for (i, file) in files.iter().enumerate() {
        let started = Instant::now();
        let Flight {
            summary,
            error,
            altitude_error,
        } = fly(file, out);
        let elapsed_s = started.elapsed().as_secs_f64();
        progress(&Progress {
            index: i + 1,
            total: files.len(),
            file,
            summary: summary.as_ref(),
            elapsed_s,
            error: error.as_deref(),
        });
        if let (Some(s), Some(series)) = (&summary, altitude_error) {
            flown.push(compare::Flown {
                summary: s.clone(),
                altitude_error: series,
            });
        }
        outcome.summaries.extend(summary);
        if let Some(e) = error {
            outcome.errors.push((file.clone(), e));
        }
    }
    let comparisons = compare::groups(flown);
    for (name, flights) in &comparisons {
        if let Err(e) = compare::draw(out, name, flights) {
            outcome
                .errors
                .push((out.join(compare::figure_name(name)), e.to_string()));
        }
    }
    // The committed report (without plot links) sits in examples/, its figures in results/.
    let figure_dir = if options.plot_links { "" } else { "results/" };
    let md = markdown(&outcome.summaries, options) + &compare::markdown(&comparisons, figure_dir);
    write_atomic(&out.join("report.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &outcome.summaries).map_err(std::io::Error::other)?;
        std::io::Write::write_all(w, b"\n")
    })?;
    write_atomic(&out.join("report.md"), |w| {
        std::io::Write::write_all(w, md.as_bytes())
    })?;
    Ok(outcome)
}

/// Fly one scenario into `out/<name>/`: its summary (if one was written) and the error
/// that makes it a failed report entry (not loaded, an output not written).
/// One scenario flown by [`fly`].
struct Flight {
    summary: Option<Summary>,
    /// What makes it a failed report entry (not loaded, an output not written).
    error: Option<String>,
    /// `(t, h_ref − h)` of a scenario in a comparison, from its recording in memory.
    altitude_error: Option<Vec<(f64, f64)>>,
}

fn fly(file: &Path, out: &Path) -> Flight {
    // The directory is the scenario's name, which report.md links; a file that does not parse
    // fails in `run` below and leaves its summary under the file's stem.
    let scenario = Scenario::load(file).ok();
    let name = scenario
        .as_ref()
        .map(|s| s.name.clone())
        .unwrap_or_else(|| {
            file.file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        });
    let request = RunRequest {
        target: file.to_path_buf(),
        out_dir: Some(out.join(&name)),
        ..Default::default()
    };
    match run(&request) {
        Err(e) => Flight {
            summary: None,
            error: Some(e.to_string()),
            altitude_error: None,
        },
        Ok(r) => {
            let error = if r.run.is_none() {
                Some(format!(
                    "not loaded: {}",
                    r.summary.error.as_deref().unwrap_or("unknown error")
                ))
            } else {
                r.csv_error
                    .as_ref()
                    .or(r.plot_error.as_ref())
                    .map(ToString::to_string)
            };
            let altitude_error = scenario
                .as_ref()
                .filter(|s| s.comparison.is_some())
                .zip(r.run.as_ref())
                .and_then(|(s, run)| compare::altitude_error_series(s, &run.recording));
            Flight {
                summary: Some(r.summary),
                error,
                altitude_error,
            }
        }
    }
}

/// A length in cm below 1 m, in m from 1 m (a diverged flight reads as such).
fn length(m: f64) -> String {
    if m.abs() < 1.0 {
        format!("{:.2} cm", m * 100.0)
    } else {
        format!("{m:.2} m")
    }
}

/// ✓ / ✗ for a target met or missed, – without a target.
pub fn verdict(target_met: Option<bool>) -> &'static str {
    match target_met {
        Some(true) => "✓",
        Some(false) => "✗",
        None => "–",
    }
}

/// The progress line of one scenario: `[n/N] <scenario> … <elapsed> s, RMS <…> <✓/✗>`, and
/// what went wrong when it did not complete or could not be reported.
pub fn progress_line(p: &Progress) -> String {
    let stem = p.file.file_stem().unwrap_or_default().to_string_lossy();
    let name = p.summary.map_or(stem.as_ref(), |s| s.scenario.as_str());
    let mut line = format!("[{}/{}] {name} … {:.1} s", p.index, p.total, p.elapsed_s);
    if let Some(s) = p.summary {
        let rms = s.position_rms_m.map_or("–".into(), length);
        line.push_str(&format!(", RMS {rms} {}", verdict(s.target_met)));
        if !s.completed
            && p.error.is_none()
            && let Some(e) = &s.error
        {
            line.push_str(&format!(" (not completed: {e})"));
        }
    }
    if let Some(e) = p.error {
        line.push_str(&format!(", error: {e}"));
    }
    line
}

fn cell(x: Option<f64>, scale: f64, digits: usize) -> String {
    x.map_or("–".into(), |v| format!("{:.*}", digits, v * scale))
}

/// A target in cm with the digits it was given (0.095 m → 9.5).
fn target_cell(x: Option<f64>) -> String {
    x.map_or("–".into(), |v| {
        let s = format!("{:.4}", v * 100.0);
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    })
}

/// `n of N scenarios meet their target`, and how many have none.
pub fn count_line(summaries: &[Summary]) -> String {
    let met = summaries
        .iter()
        .filter(|s| s.target_met == Some(true))
        .count();
    let without = summaries.iter().filter(|s| s.target_met.is_none()).count();
    let mut line = format!("{met} of {} scenarios meet their target", summaries.len());
    match without {
        0 => {}
        1 => line.push_str(" (1 has none)"),
        n => line.push_str(&format!(" ({n} have none)")),
    }
    line
}

/// The paper's figures of a row: RMS, largest error and attitude RMS where given, then the
/// source.
fn paper_cell(r: &Summary) -> String {
    let mut parts = vec![];
    if let Some(v) = r.paper_position_rms_m {
        parts.push(format!("RMS {:.1}", v * 100.0));
    }
    if let Some(v) = r.paper_position_max_m {
        parts.push(format!("max {:.0}", v * 100.0));
    }
    if let Some(v) = r.paper_attitude_rms_deg {
        parts.push(format!("attitude {v:.1}°"));
    }
    match (parts.is_empty(), &r.paper_source) {
        (true, _) => "–".into(),
        (false, Some(src)) => format!("{} ({src})", parts.join(", ")),
        (false, None) => parts.join(", "),
    }
}

/// The table of `report.md` (also committed as `examples/results.md`, without plot links).
pub fn markdown(summaries: &[Summary], options: ReportOptions) -> String {
    let plots = if options.plot_links {
        "Each scenario's name links its plot, `<scenario>/plot.png`."
    } else {
        "Plots: `vtol report --out DIR` draws each scenario's plot as `DIR/<scenario>/plot.png`; \
         `vtol run examples/scenarios/<scenario>.toml` draws one in `out/<scenario>/`."
    };
    let mut s = format!(
        "# Scenario results\n\n**{}.**\n\nWritten by `vtol report --out DIR` (every scenario \
         in `examples/scenarios/`). Position errors are against the scenario's reference. The \
         target is the position RMS the scenario file states (`target_position_rms_m`) and, \
         where the file gives them, the paper's largest position error and attitude RMS \
         (`paper_position_max_m`, `paper_attitude_rms_deg`): ✓ when the run completed within \
         all of them, ✗ when not. \"paper\" is the real-flight figure it compares with, where \
         one exists. {plots}\n\n\
         | scenario | vehicle | profile | completed | target met | position RMS (cm) | \
         target RMS (cm) | position max (cm) | attitude RMS (°) | sideslip RMS (°) | \
         paper (cm, °) | wall time (s) | real-time factor |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        count_line(summaries)
    );
    for r in summaries {
        let name = if options.plot_links {
            format!("[{0}]({0}/plot.png)", r.scenario)
        } else {
            r.scenario.clone()
        };
        s.push_str(&format!(
            "| {name} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} | {:.0} |\n",
            r.vehicle,
            r.profile.as_deref().unwrap_or("–"),
            if r.completed { "yes" } else { "**no**" },
            verdict(r.target_met),
            cell(r.position_rms_m, 100.0, 2),
            target_cell(r.target_position_rms_m),
            cell(r.position_max_m, 100.0, 2),
            cell(r.attitude_rms_deg, 1.0, 2),
            cell(r.sideslip_rms_deg, 1.0, 2),
            paper_cell(r),
            r.wall_time_s,
            r.realtime_factor,
        ));
    }
    s.push_str(&wind_estimation_table(summaries));
    let failed: Vec<&str> = summaries
        .iter()
        .filter(|r| !r.completed)
        .map(|r| r.scenario.as_str())
        .collect();
    if !failed.is_empty() {
        s.push_str(&format!("\nNot completed: {}.\n", failed.join(", ")));
    }
    s
}

/// Whether the run compensated its wind estimate: false when a `*.compensate` start value is
/// false.
fn compensated(r: &Summary) -> bool {
    !r.start_values
        .iter()
        .any(|(k, v)| k.ends_with(".compensate") && *v == serde_json::Value::Bool(false))
}

/// The wind-estimation table: every run not of the ideal profile (which has no wind) whose
/// estimator converged (a half turn of headings while it updated;
/// `summary::wind_estimator_converged_row`). Empty when none did.
fn wind_estimation_table(summaries: &[Summary]) -> String {
    let rows: Vec<&Summary> = summaries
        .iter()
        .filter(|r| {
            r.wind_estimate_error_rms_mps.is_some() && r.profile.as_deref() != Some("ideal")
        })
        .collect();
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\n## Wind estimation\n\nThe runs whose `wind_estimator` saw half a turn of headings \
         while it updated (a pitot on the nose observes only the wind along the nose, so a \
         straight flight leaves the crosswind unobserved). From that row on: the RMS of the \
         horizontal error between the estimate and the true wind at the vehicle (turbulence \
         included), and the sideslip RMS (airspeed ≥ 5 m/s), next to the whole flight's. \
         Compensated: `w̄` is the estimate; not: `w̄ = 0` while the filter keeps estimating \
         (the two halves of Lu et al. Fig. 21).\n\n\
         | scenario | w̄ compensated | estimate error RMS (m/s) | sideslip RMS, converged (°) | \
         sideslip RMS, whole flight (°) |\n|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            r.scenario,
            if compensated(r) { "yes" } else { "no" },
            cell(r.wind_estimate_error_rms_mps, 1.0, 3),
            cell(r.sideslip_rms_converged_deg, 1.0, 2),
            cell(r.sideslip_rms_deg, 1.0, 2),
        ));
    }
    s
}
