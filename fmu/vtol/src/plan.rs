//! `vtol plan`: solves a trajectory plan (`examples/plans/*.toml`, format in
//! `vtol_controllers::trajopt::plan`) and writes the trajectory file.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use vtol_controllers::flatness::Flatness;
use vtol_controllers::trajopt::plan::{Plan, PlanSolution};
use vtol_controllers::trajopt::solver_options;

/// Reads, solves and writes one plan; returns the per-segment table.
pub fn plan_file(plan: &Path, out: &Path) -> Result<String, String> {
    let text = std::fs::read_to_string(plan).map_err(|e| format!("{}: {e}", plan.display()))?;
    let parsed = Plan::from_toml(&text).map_err(|e| format!("{}: {e}", plan.display()))?;
    let started = Instant::now();
    let solution = parsed
        .solve(&Flatness::honghu(), &solver_options())
        .map_err(|e| format!("{}: {e}", plan.display()))?;
    let wall = started.elapsed().as_secs_f64();
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(out, solution.trajectory.to_json())
        .map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(table(&parsed, &solution, wall))
}

/// One line per segment: duration, iterations, evaluations, cost, termination, extremes and the
/// largest bound violation of the 1 ms check.
pub fn table(plan: &Plan, solution: &PlanSolution, wall: f64) -> String {
    let mut s = String::new();
    let b = &plan.bounds;
    let _ = writeln!(
        s,
        "bounds: a_T [{}, {}] m/s^2, |omega| <= {:.0} deg/s, |v| <= {} m/s, |v' - g| >= {} m/s^2",
        b.thrust_accel[0],
        b.thrust_accel[1],
        b.angular_velocity_max.to_degrees(),
        b.speed_max,
        b.min_specific_force
    );
    let _ = writeln!(
        s,
        "segment  duration s  pieces  iterations  evaluations  cost  termination  a_T m/s^2  |omega| deg/s  |v| m/s  worst violation"
    );
    for (k, part) in solution.segments.iter().enumerate() {
        let e = &part.extremes;
        let solve = match &part.solve {
            Some(r) => format!(
                "{:>10}  {:>11}  {:.4e}  {:?}",
                r.iterations, r.evaluations, r.cost, r.termination
            ),
            None => format!("{:>10}  {:>11}  {:>10}  given", "-", "-", "-"),
        };
        let _ = writeln!(
            s,
            "{k:>7}  {:>10.3}  {:>6}  {solve}  [{:.2}, {:.2}]  {:.0}  {:.2}  {:.2} % ({} at {:.3} s)",
            part.duration,
            part.pieces,
            e.thrust_accel[0],
            e.thrust_accel[1],
            e.angular_velocity.to_degrees(),
            e.speed,
            100.0 * e.worst_violation,
            e.worst.0,
            e.worst.1
        );
    }
    let _ = write!(
        s,
        "{} segments solved in {wall:.3} s; {:.3} s of flight",
        solution.segments.len(),
        solution.trajectory.duration()
    );
    s
}
