//! Writes the example flat-output trajectories of `vtol_controllers::trajectory::catalog` into
//! `examples/trajectories/` (or the directory given as the first argument) and prints their
//! kinematics and the range of the Hong Hu flatness transform's `a_T` and `‖ω‖` along them
//! (no wind, 1 ms steps). `cargo run -p vtol-controllers --example gen_trajectories`.
//!
//! A test (`controllers/tests/trajectory.rs`) checks that the committed files equal this output.

use std::path::PathBuf;
use vtol_controllers::trajectory::catalog::{catalog, flatness_summary, summarize};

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
    println!("written to {}", dir.display());
    Ok(())
}
