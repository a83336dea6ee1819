//! `vtol run`: a scenario or a bare system to an output directory with `results.csv`,
//! `summary.json` and `plot.png`.
//!
//! Failure at any stage still leaves a `summary.json` (with `completed = false` and the error)
//! and, once the FMUs were loaded, a complete CSV of the rows recorded so far: a batch of runs
//! (ARCHITECTURE.md §3.6) can always tell what happened to each one.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::master::{Algorithm, Options, Run, Simulation};
use crate::plot;
use crate::scenario::{ReferenceKind, Scenario, Vehicle};
use crate::summary::{self, Reference, Summary};
use crate::system::System;
use crate::value::Value;

/// What `vtol run` was asked to do.
#[derive(Debug, Clone, Default)]
pub struct RunRequest {
    /// A scenario `.toml`, or a system `.ssd` / `.ssp`.
    pub target: PathBuf,
    /// Output directory; default `out/<name>`.
    pub out_dir: Option<PathBuf>,
    pub stop_time: Option<f64>,
    pub step: Option<f64>,
    pub algorithm: Option<Algorithm>,
    pub record_every: Option<usize>,
    /// `--set component.variable=value`, applied last.
    pub set: Vec<(String, Value)>,
    /// Skip `plot.png` (batch runs that only want numbers).
    pub no_plot: bool,
}

/// What a `vtol run` produced.
#[derive(Debug)]
pub struct RunReport {
    pub out_dir: PathBuf,
    pub summary: Summary,
    /// The run itself, when it got as far as the FMUs.
    pub run: Option<Run>,
    /// `results.csv` could not be written (the summary says so too, as not completed).
    pub csv_error: Option<Error>,
    /// The plot failed (the run itself may have completed).
    pub plot_error: Option<Error>,
}

impl RunReport {
    /// Whether the simulation completed.
    pub fn completed(&self) -> bool {
        self.summary.completed
    }
}

fn is_scenario(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
}

/// A bare system's vehicle, from its FMU sources (the annular-wing units are named so).
fn guess_vehicle(system: &System) -> Vehicle {
    if system
        .structure
        .components
        .iter()
        .any(|c| c.source.contains("annular"))
    {
        Vehicle::AnnularWing
    } else {
        Vehicle::Tailsitter
    }
}

/// The value the Real parameter `component.variable` ran with: the last start value given
/// for it (trim, `[parameters]`, `--set`), else the system's binding, else the FMU's start.
fn parameter_value(system: &System, start_values: &[(String, Value)], name: &str) -> Option<f64> {
    if let Some((_, v)) = start_values.iter().rev().find(|(k, _)| k == name) {
        return v.to_real();
    }
    let (component, variable) = crate::value::split_qualified(name)?;
    if let Some(v) = system.binding(component, variable) {
        return v.to_real();
    }
    let fmu = system.fmu_of(component)?;
    let md = fmi::traits::FmiImport::model_description(&fmu.import);
    md.model_variables
        .variables
        .iter()
        .find(|v| v.name == variable)
        .and_then(|v| match &v.elem {
            fmi::fmi2::schema::ScalarVariableElement::Real(r) => r.start,
            _ => None,
        })
}

/// Run a scenario or system and write its outputs. Errors only when even `summary.json` cannot
/// be written; a failed simulation is reported in the summary.
pub fn run(request: &RunRequest) -> Result<RunReport> {
    let target = &request.target;
    let scenario = if is_scenario(target) {
        match Scenario::load(target) {
            Ok(s) => Some(s),
            Err(e) => return fail_early(request, stem(target), None, e),
        }
    } else {
        None
    };
    let name = scenario
        .as_ref()
        .map(|s| s.name.clone())
        .unwrap_or_else(|| stem(target));
    let system_path = scenario
        .as_ref()
        .map(Scenario::system_path)
        .unwrap_or_else(|| target.clone());
    let started = std::time::Instant::now();
    let loaded = System::load(&system_path);
    log::info!("loaded {} in {:.1} ms", system_path.display(), ms(started));
    let system = match loaded {
        Ok(s) => s,
        Err(e) => return fail_early(request, name, scenario.as_ref(), e),
    };
    let name = if scenario.is_none() {
        system.name()
    } else {
        name
    };

    let mut options = Options {
        start_time: scenario.as_ref().and_then(|s| s.start_time),
        stop_time: request
            .stop_time
            .or(scenario.as_ref().and_then(|s| s.stop_time)),
        step: request.step.or(scenario.as_ref().and_then(|s| s.step)),
        algorithm: request
            .algorithm
            .or(scenario.as_ref().and_then(|s| s.algorithm)),
        record_every: request
            .record_every
            .or(scenario.as_ref().and_then(|s| s.record_every))
            .unwrap_or(1),
        start_values: request.set.clone(),
    };
    let mut reference = None;
    let mut preferred_vehicle = None;
    if let Some(s) = &scenario {
        match s.start_values(&system, &request.set) {
            Ok((values, trim)) => {
                options.start_values = values;
                if let Some(t) = &trim {
                    preferred_vehicle = Some(t.component.clone());
                }
                if let Some(r) = &s.reference {
                    preferred_vehicle = Some(r.component.clone());
                    if r.kind == ReferenceKind::Recorded {
                        let source = r.source.as_deref().expect("checked at parse");
                        reference = Some(Reference::recorded(&r.component, source));
                    } else if r.kind == ReferenceKind::Trim {
                        let t = trim.as_ref().expect("checked at parse");
                        reference = Some(Reference::line(
                            &r.component,
                            t.trim.velocity,
                            t.trim.attitude,
                        ));
                    }
                }
            }
            Err(e) => return fail_early(request, name, Some(s), e),
        }
    }

    let out_dir = out_dir(request, &name)?;
    let airframe = scenario
        .as_ref()
        .map(|s| s.vehicle)
        .unwrap_or_else(|| guess_vehicle(&system));
    let started = std::time::Instant::now();
    let sim = Simulation::new(&system, &options);
    log::info!("instantiated in {:.1} ms", ms(started));
    let mut sim = match sim {
        Ok(s) => s,
        Err(e) => {
            let mut summary = base_summary(&name, scenario.as_ref(), &system_path);
            summary.vehicle = airframe.as_str().to_owned();
            summary.error = Some(e.to_string());
            // No row yet, but the columns are known: a header-only CSV keeps the contract.
            let _ = crate::recording::Recording::new(system.signal_names().to_vec())
                .write_csv(&out_dir.join("results.csv"));
            summary.write(&out_dir.join("summary.json"))?;
            return Ok(RunReport {
                out_dir,
                summary,
                run: None,
                csv_error: None,
                plot_error: None,
            });
        }
    };
    let run = sim.run();
    log::info!(
        "initialized in {:.1} ms, {} steps in {:.1} ms",
        run.init_time.as_secs_f64() * 1e3,
        run.steps,
        run.wall_time.as_secs_f64() * 1e3
    );

    // Outputs: the CSV first (it is the data), then the summary, then the picture.
    let mut summary = base_summary(&name, scenario.as_ref(), &system_path);
    summary.vehicle = airframe.as_str().to_owned();
    summary.completed = run.completed();
    summary.error = run.error.as_ref().map(ToString::to_string);
    summary.start_time_s = run.start_time;
    summary.stop_time_s = run.stop_time;
    summary.step_s = run.step;
    summary.sim_time_s = run.sim_time;
    summary.wall_time_s = run.wall_time.as_secs_f64();
    summary.realtime_factor = if summary.wall_time_s > 0.0 {
        run.sim_time / summary.wall_time_s
    } else {
        0.0
    };
    summary.steps = run.steps;
    summary.algorithm = run.algorithm.to_string();
    summary.start_values = options
        .start_values
        .iter()
        .map(|(k, v)| (k.clone(), json_value(v)))
        .collect();

    let rec = &run.recording;
    let vehicle = summary::vehicle_component(rec, preferred_vehicle.as_deref());
    if reference.is_none()
        && let Some(s) = &scenario
        && let Some(r) = &s.reference
        && r.kind == ReferenceKind::Initial
    {
        reference = summary::initial_reference(rec, &r.component);
    }
    measure(&mut summary, rec, reference.as_ref(), vehicle.as_deref());
    if let (Some(r), Some(s)) = (&reference, &scenario) {
        summary.phases = summary::phase_results(rec, r, &s.phases);
    }
    let started = std::time::Instant::now();
    let csv_error = rec.write_csv(&out_dir.join("results.csv")).err();
    log::info!("results.csv written in {:.1} ms", ms(started));
    if let Some(e) = &csv_error {
        // The summary must say so: a completed run without its data is not a success.
        summary.completed = false;
        summary.error = Some(match summary.error.take() {
            Some(prev) => format!("{prev}; also: {e}"),
            None => e.to_string(),
        });
    }
    summary.target_met = summary::summary_target_met(&summary);
    summary.write(&out_dir.join("summary.json"))?;
    let plot_error = if request.no_plot || rec.is_empty() {
        None
    } else {
        let started = std::time::Instant::now();
        let parameter = |n: &str| parameter_value(&system, &options.start_values, n);
        let input = plot::PlotInput {
            title: &name,
            airframe,
            vehicle: vehicle.as_deref(),
            reference: reference.as_ref(),
            parameter: &parameter,
        };
        let e = plot::plot(rec, &out_dir.join("plot.png"), &input).err();
        log::info!("plot.png drawn in {:.1} ms", ms(started));
        e
    };
    Ok(RunReport {
        out_dir,
        summary,
        run: Some(run),
        csv_error,
        plot_error,
    })
}

/// The error metrics against `reference` and the final position of `vehicle` into `summary`.
fn measure(
    summary: &mut Summary,
    rec: &crate::recording::Recording,
    reference: Option<&Reference>,
    vehicle: Option<&str>,
) {
    if let Some(r) = reference
        && let Some(m) = summary::metrics(rec, r)
    {
        summary.position_rms_m = m.position_rms_m;
        summary.position_max_m = m.position_max_m;
        summary.attitude_rms_deg = m.attitude_rms_deg;
        summary.altitude_error_max_m = m.altitude_error_max_m;
        summary.sideslip_rms_deg = summary::sideslip_rms_deg(rec);
    }
    if let Some(v) = vehicle {
        summary.wind_estimate_error_rms_mps = summary::wind_estimate_error_rms(rec, v);
        summary.sideslip_rms_converged_deg = summary::sideslip_rms_converged_deg(rec, v);
    }
    if let Some(v) = vehicle
        && !rec.is_empty()
    {
        let p = |i: usize| rec.last(&format!("{v}.position[{i}]"));
        if let (Some(a), Some(b), Some(c)) = (p(1), p(2), p(3)) {
            summary.final_position_m = Some([a, b, c]);
        }
    }
}

fn json_value(v: &Value) -> serde_json::Value {
    match v {
        Value::Real(x) => serde_json::json!(x),
        Value::Integer(i) => serde_json::json!(i),
        Value::Boolean(b) => serde_json::json!(b),
        Value::String(s) => serde_json::json!(s),
    }
}

fn ms(since: std::time::Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into())
}

fn out_dir(request: &RunRequest, name: &str) -> Result<PathBuf> {
    let dir = request
        .out_dir
        .clone()
        .unwrap_or_else(|| Path::new("out").join(name));
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    Ok(dir)
}

/// The limits of a scenario, none of them met yet: a run that never flew has not met them.
fn unmet_limits(scenario: Option<&Scenario>) -> Vec<(Option<f64>, Option<f64>)> {
    let Some(s) = scenario else {
        return Vec::new();
    };
    let mut limits = vec![
        (None, s.target_position_rms_m),
        (None, s.paper_position_max_m),
        (None, s.paper_attitude_rms_deg),
    ];
    limits.extend(
        s.phases
            .iter()
            .map(|p| (None, p.paper_altitude_error_max_m)),
    );
    limits
}

fn base_summary(name: &str, scenario: Option<&Scenario>, system: &Path) -> Summary {
    Summary {
        scenario: name.to_owned(),
        vehicle: scenario
            .map(|s| s.vehicle.as_str().to_owned())
            .unwrap_or_else(|| "tailsitter".into()),
        profile: scenario.map(|s| s.profile.as_str().to_owned()),
        description: scenario.and_then(|s| s.description.clone()),
        system: system.display().to_string(),
        completed: false,
        error: None,
        start_time_s: scenario.and_then(|s| s.start_time).unwrap_or(0.0),
        stop_time_s: scenario.and_then(|s| s.stop_time).unwrap_or(0.0),
        step_s: scenario.and_then(|s| s.step).unwrap_or(0.0),
        sim_time_s: 0.0,
        wall_time_s: 0.0,
        realtime_factor: 0.0,
        steps: 0,
        algorithm: scenario
            .and_then(|s| s.algorithm)
            .unwrap_or_default()
            .to_string(),
        position_rms_m: None,
        position_max_m: None,
        attitude_rms_deg: None,
        sideslip_rms_deg: None,
        altitude_error_max_m: None,
        wind_estimate_error_rms_mps: None,
        sideslip_rms_converged_deg: None,
        target_position_rms_m: scenario.and_then(|s| s.target_position_rms_m),
        // A run that never flew has not met its target.
        target_met: summary::targets_met(false, &unmet_limits(scenario)),
        paper_position_rms_m: scenario.and_then(|s| s.paper_position_rms_m),
        paper_position_max_m: scenario.and_then(|s| s.paper_position_max_m),
        paper_attitude_rms_deg: scenario.and_then(|s| s.paper_attitude_rms_deg),
        paper_source: scenario.and_then(|s| s.paper_source.clone()),
        final_position_m: None,
        comparison: scenario.and_then(|s| s.comparison.clone()),
        phases: Vec::new(),
        start_values: Vec::new(),
    }
}

/// A failure before any FMU ran: only `summary.json`.
fn fail_early(
    request: &RunRequest,
    name: String,
    scenario: Option<&Scenario>,
    error: Error,
) -> Result<RunReport> {
    let system = scenario
        .map(Scenario::system_path)
        .unwrap_or_else(|| request.target.clone());
    let out_dir = out_dir(request, &name)?;
    let mut summary = base_summary(&name, scenario, &system);
    summary.error = Some(error.to_string());
    summary.write(&out_dir.join("summary.json"))?;
    Ok(RunReport {
        out_dir,
        summary,
        run: None,
        csv_error: None,
        plot_error: None,
    })
}
