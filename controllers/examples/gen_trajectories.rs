//! Writes the example flat-output trajectories of `vtol_controllers::trajectory::catalog` into
//! `examples/trajectories/` (or the directory given as the first argument) and prints their
//! kinematics and the range of the Hong Hu flatness transform's `a_T` and `‖ω‖` along them
//! (no wind, 1 ms steps). `cargo run -p vtol-controllers --example gen_trajectories`.
//!
//! It also solves every plan of `examples/plans/` (trajectory optimization, `vtol plan`) into
//! the file of the same name.
//!
//! Tests (`controllers/tests/trajectory.rs`, `controllers/tests/trajopt_plans.rs`) check that
//! the committed files equal this output.

use std::path::PathBuf;
use vtol_controllers::flatness::Flatness;
use vtol_controllers::trajectory::catalog::{catalog, flatness_summary, summarize};
use vtol_controllers::trajopt::plan::{Plan, plan_files};
use vtol_controllers::trajopt::solver_options;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args_os().nth(1).map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/trajectories"),
        PathBuf::from,
    );
    std::fs::create_dir_all(&dir)?;
    println!(
        "{:<24} {:>6} {:>6} {:>10} {:>10} {:>10} {:>10} {:>7} {:>16} {:>16} {:>14}",
        "file",
        "pieces",
        "T s",
        "max|v| m/s",
        "max|a| m/s2",
        "max|a-g|",
        "min|a-g|",
        "max|j|",
        "min a_T (t)",
        "max a_T (t)",
        "max|w| (t)"
    );
    for entry in catalog()? {
        let path = dir.join(format!("{}.json", entry.name));
        std::fs::write(&path, entry.trajectory.to_json())?;
        let s = summarize(&entry.trajectory, 0.001);
        let f = match flatness_summary(&entry.trajectory, 0.001) {
            Ok(f) => format!(
                "{:>8.3} ({:>5.2}) {:>8.3} ({:>5.2}) {:>6.3} ({:>5.2})",
                f.min_thrust_accel.0,
                f.min_thrust_accel.1,
                f.max_thrust_accel.0,
                f.max_thrust_accel.1,
                f.max_angular_rate.0,
                f.max_angular_rate.1
            ),
            Err((t, e)) => format!("flatness fails at t = {t} s: {e}"),
        };
        println!(
            "{:<24} {:>6} {:>6.2} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>7.2} {f}",
            format!("{}.json", entry.name),
            entry.trajectory.pieces.len(),
            s.duration,
            s.max_speed,
            s.max_acceleration,
            s.max_specific_force,
            s.min_specific_force,
            s.max_jerk
        );
    }
    write_planned(&dir)?;
    println!("written to {}", dir.display());
    Ok(())
}

/// Solves every plan of `examples/plans/` (problem (48) per segment) into `<plan>.json`.
fn write_planned(dir: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let plans = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/plans");
    let paths = plan_files(&plans)?;
    let flatness = Flatness::honghu();
    for path in paths {
        let plan = Plan::from_toml(&std::fs::read_to_string(&path)?)?;
        let solution = plan.solve(&flatness, &solver_options())?;
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("plan");
        std::fs::write(
            dir.join(format!("{stem}.json")),
            solution.trajectory.to_json(),
        )?;
        let worst = solution
            .segments
            .iter()
            .map(|s| s.extremes.worst_violation)
            .fold(0.0, f64::max);
        println!(
            "{:<24} {:>6} {:>6.2}  planned, {} segments, worst bound violation {:.2} %",
            format!("{stem}.json"),
            solution.trajectory.pieces.len(),
            solution.trajectory.duration(),
            solution.segments.len(),
            100.0 * worst
        );
    }
    Ok(())
}
