//! `vtol` command line: see `fmu/vtol/README.md`.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{ArgAction, Args, Parser, Subcommand};

use vtol::Algorithm;
use vtol::me::MeOptions;
use vtol::runner::{RunRequest, run};
use vtol::value::{Value, parse_assignment};

#[derive(Parser)]
#[command(
    name = "vtol",
    version,
    about = "Co-simulation master for the vtol-fmu units (FMI 2.0, SSP 1.0)"
)]
struct Cli {
    /// More output on stderr (-v: FMU info messages, -vv: debug).
    #[arg(short, long, action = ArgAction::Count, global = true)]
    verbose: u8,
    /// Only errors on stderr.
    #[arg(short, long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (.toml) or a system (.ssd / .ssp); writes results.csv, summary.json and
    /// plot.png.
    Run(RunArgs),
    /// Run one FMU as Model Exchange with the master's RK4 integrator; writes results.csv.
    Me(MeArgs),
    /// Fly every scenario of a folder; writes DIR/report.json, DIR/report.md and DIR/<name>/.
    Report(ReportArgs),
    /// Optimize a trajectory plan (.toml, problem (48) of Lu et al. per segment); writes the
    /// trajectory file and prints per segment time, iterations, cost and bound violations.
    Plan(PlanArgs),
    /// Linearize an FMU (.fmu) or a system (.ssd / .ssp) at an operating point with the FMUs'
    /// exact directional derivatives; writes A/B/C/D.csv, eigenvalues.csv and
    /// linearization.json, and prints the modes.
    Linearize(LinearizeArgs),
}

#[derive(Args)]
struct LinearizeArgs {
    /// The .fmu file, or a system .ssd / .ssp.
    target: PathBuf,
    /// Operating point: hover, level:<airspeed m/s> (tail-sitter trims), annular-hover, or a
    /// .json / .toml file of start values by name [default: the start values as they are].
    #[arg(long, value_parser = parse_at)]
    at: Option<vtol::linearize::OperatingPoint>,
    /// Start value variable=value (component.variable for a system; repeatable; applied after
    /// the operating point).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_set)]
    set: Vec<(String, Value)>,
    /// Output directory [default: out/<name>_linearization].
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct PlanArgs {
    /// Plan .toml.
    plan: PathBuf,
    /// Trajectory file to write (.json).
    #[arg(long)]
    out: PathBuf,
}

#[derive(Args)]
struct ReportArgs {
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// Folder of scenario files.
    #[arg(long, default_value = "examples/scenarios")]
    scenarios: PathBuf,
    /// Do not link the plots from report.md; say how to draw them instead (the form committed
    /// as examples/results.md, where the plots are not).
    #[arg(long)]
    no_plot_links: bool,
}

#[derive(Args)]
struct RunArgs {
    /// Scenario .toml, or system .ssd / .ssp.
    target: PathBuf,
    /// Output directory [default: out/<name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Stop time, s [default: scenario, else the system's DefaultExperiment].
    #[arg(long)]
    stop_time: Option<f64>,
    /// Communication step, s [default: scenario, else the system's annotation, else 0.001].
    #[arg(long)]
    step: Option<f64>,
    /// Co-simulation algorithm: gauss-seidel or jacobi.
    #[arg(long)]
    algorithm: Option<Algorithm>,
    /// Record every N-th communication point.
    #[arg(long)]
    record_every: Option<usize>,
    /// Start value component.variable=value (repeatable; applied last).
    #[arg(long = "set", value_name = "COMPONENT.VARIABLE=VALUE", value_parser = parse_set)]
    set: Vec<(String, Value)>,
    /// Do not draw plot.png.
    #[arg(long)]
    no_plot: bool,
}

#[derive(Args)]
struct MeArgs {
    /// The .fmu file.
    fmu: PathBuf,
    /// Start time, s [default: the FMU's DefaultExperiment, else 0].
    #[arg(long)]
    start_time: Option<f64>,
    /// Stop time, s [default: the FMU's DefaultExperiment, else 1].
    #[arg(long)]
    stop_time: Option<f64>,
    /// Integration and output step, s [default: the FMU's stepSize, else 0.001].
    #[arg(long)]
    step: Option<f64>,
    /// Start value variable=value (repeatable).
    #[arg(long = "set", value_name = "VARIABLE=VALUE", value_parser = parse_set)]
    set: Vec<(String, Value)>,
    /// Record every N-th step.
    #[arg(long)]
    record_every: Option<usize>,
    /// Output directory [default: out/<model>_me].
    #[arg(long)]
    out: Option<PathBuf>,
}

fn parse_set(s: &str) -> Result<(String, Value), String> {
    parse_assignment(s)
}

fn parse_at(s: &str) -> Result<vtol::linearize::OperatingPoint, String> {
    vtol::linearize::parse_at(s).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    vtol::logging::install();
    vtol::logging::set_verbosity(if cli.quiet { 0 } else { 1 + cli.verbose });
    match cli.command {
        Command::Run(a) => cmd_run(a),
        Command::Me(a) => cmd_me(a),
        Command::Report(a) => cmd_report(a),
        Command::Plan(a) => cmd_plan(a),
        Command::Linearize(a) => cmd_linearize(a),
    }
}

fn cmd_linearize(a: LinearizeArgs) -> ExitCode {
    let options = vtol::linearize::LinearizeOptions {
        at: a.at.unwrap_or(vtol::linearize::OperatingPoint::Defaults),
        set: a.set,
    };
    let lin = match vtol::linearize::linearize(&a.target, &options) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let out = a
        .out
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}_linearization", lin.name)));
    if let Err(e) = vtol::linearize::write::write_all(&lin, &out) {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    print!("{}", vtol::linearize::write::table(&lin));
    println!(
        "{} at {}: {} states, {} inputs, {} outputs -> {}",
        lin.name,
        lin.point,
        lin.states.len(),
        lin.inputs.len(),
        lin.outputs.len(),
        out.display()
    );
    ExitCode::SUCCESS
}

fn cmd_plan(a: PlanArgs) -> ExitCode {
    match vtol::plan::plan_file(&a.plan, &a.out) {
        Ok(table) => {
            println!("{table} -> {}", a.out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Flies every scenario, one progress line each on stderr. Exits non-zero only when a
/// scenario could not be loaded or an output could not be written: a diverged flight or a
/// missed target is a result, shown in the table.
fn cmd_report(a: ReportArgs) -> ExitCode {
    let options = vtol::report::ReportOptions {
        plot_links: !a.no_plot_links,
    };
    let mut progress = |p: &vtol::report::Progress| eprintln!("{}", vtol::report::progress_line(p));
    match vtol::report::report_with(&a.scenarios, &a.out, options, &mut progress) {
        Ok(outcome) => {
            let s = &outcome.summaries;
            println!(
                "{}; {} of {} completed -> {}",
                vtol::report::count_line(s),
                s.iter().filter(|s| s.completed).count(),
                s.len(),
                a.out.join("report.md").display()
            );
            for (file, e) in &outcome.errors {
                eprintln!("error: {}: {e}", file.display());
            }
            if outcome.errors.is_empty() {
                ExitCode::SUCCESS
            } else {
                ExitCode::FAILURE
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn cmd_run(a: RunArgs) -> ExitCode {
    let request = RunRequest {
        target: a.target,
        out_dir: a.out,
        stop_time: a.stop_time,
        step: a.step,
        algorithm: a.algorithm,
        record_every: a.record_every,
        set: a.set,
        no_plot: a.no_plot,
    };
    let report = match run(&request) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let s = &report.summary;
    if let Some(e) = &report.plot_error {
        eprintln!("warning: {e}");
    }
    if s.completed {
        let mut line = format!(
            "{}: {:.3} s simulated in {:.3} s ({:.0}x real time, {} steps, {})",
            s.scenario, s.sim_time_s, s.wall_time_s, s.realtime_factor, s.steps, s.algorithm
        );
        if let (Some(rms), Some(max)) = (s.position_rms_m, s.position_max_m) {
            line.push_str(&format!(", position error RMS {rms:.3} m max {max:.3} m"));
        }
        if let Some(target) = s.target_position_rms_m {
            let verdict = vtol::report::verdict(s.target_met);
            line.push_str(&format!(", target {target} m {verdict}"));
        }
        println!("{line} -> {}", report.out_dir.display());
        ExitCode::SUCCESS
    } else {
        eprintln!(
            "error: {}: {}",
            s.scenario,
            s.error.as_deref().unwrap_or("failed")
        );
        eprintln!(
            "summary (and any rows recorded) in {}",
            report.out_dir.display()
        );
        ExitCode::FAILURE
    }
}

fn cmd_me(a: MeArgs) -> ExitCode {
    let options = MeOptions {
        start_time: a.start_time,
        stop_time: a.stop_time,
        step: a.step,
        start_values: a.set,
        record_every: a.record_every.unwrap_or(1),
    };
    let stem = a
        .fmu
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fmu".into());
    let out = a
        .out
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{stem}_me")));
    let started = std::time::Instant::now();
    let rec = match vtol::me::simulate(&a.fmu, &options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let wall = started.elapsed().as_secs_f64();
    if let Err(e) = std::fs::create_dir_all(&out)
        .map_err(|e| vtol::Error::io(&out, e))
        .and_then(|_| rec.write_csv(&out.join("results.csv")))
    {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    let t = rec.time();
    println!(
        "{stem} (model exchange): {} rows, t = {:.3}..{:.3} s in {wall:.3} s -> {}",
        rec.len(),
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(0.0),
        out.join("results.csv").display()
    );
    ExitCode::SUCCESS
}
