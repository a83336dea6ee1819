//! The committed plans (`examples/plans/*.toml`): each committed trajectory
//! (`examples/trajectories/<plan>.json`) is the plan's solution, keeps within the plan's
//! bounds when sampled every 1 ms, solves are deterministic, and bad plans are errors
//! that name the field.

use std::path::{Path, PathBuf};
use vtol_controllers::flatness::Flatness;
use vtol_controllers::trajopt::plan::{Plan, plan_files};
use vtol_controllers::trajopt::solver_options;

/// The feasibility target: every bound within 2 % along the 1 ms check.
const FEASIBILITY: f64 = 0.02;

fn plans() -> Vec<PathBuf> {
    let v = plan_files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/plans")).unwrap();
    assert!(v.len() >= 9, "the window plans of Tab. 2 are committed");
    v
}

fn read(path: &Path) -> Plan {
    Plan::from_toml(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn every_committed_plan_keeps_its_bounds() {
    let flatness = Flatness::honghu();
    let mut failures = vec![];
    for path in plans() {
        let plan = read(&path);
        let solution = plan.solve(&flatness, &solver_options()).unwrap();
        let stem = path.file_stem().unwrap().to_str().unwrap();
        let file = path
            .parent()
            .unwrap()
            .join(format!("../trajectories/{stem}.json"));
        let committed = std::fs::read_to_string(&file).unwrap_or_default();
        assert!(
            committed == solution.trajectory.to_json(),
            "{} is missing or stale; run `cargo run --release -p vtol-controllers --example gen_trajectories`",
            file.display()
        );
        for (k, (_, e)) in solution.segments.iter().enumerate() {
            assert!(e.specific_force >= plan.bounds.min_specific_force);
            // A continuous reference turns at ‖ω‖: the step rate of the 1 ms check equals the
            // largest ‖ω‖ to within what ω̇ changes in one step.
            assert!(
                (e.attitude_rate - e.angular_velocity).abs() <= 0.02 * e.angular_velocity + 0.05,
                "{} segment {k}: attitude turns at {:.3} rad/s, largest |omega| {:.3} rad/s",
                path.display(),
                e.attitude_rate,
                e.angular_velocity
            );
            if e.worst_violation > FEASIBILITY {
                failures.push(format!(
                    "{} segment {k}: {:.2} % ({} at {:.3} s)",
                    path.display(),
                    100.0 * e.worst_violation,
                    e.worst.0,
                    e.worst.1
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "bounds broken:\n{}",
        failures.join("\n")
    );
}

#[test]
fn the_same_plan_gives_the_same_file_bit_for_bit() {
    let flatness = Flatness::honghu();
    let path = &plans()[0];
    let a = read(path).solve(&flatness, &solver_options()).unwrap();
    let b = read(path).solve(&flatness, &solver_options()).unwrap();
    assert_eq!(a.trajectory.to_json(), b.trajectory.to_json());
}

fn error_of(text: &str) -> String {
    match Plan::from_toml(text) {
        Err(e) => e.to_string(),
        Ok(plan) => plan
            .solve(&Flatness::honghu(), &solver_options())
            .expect_err("a bad plan must be an error")
            .to_string(),
    }
}

const GOOD: &str = r#"
[bounds]
thrust_accel = [6.0, 16.0]
angular_velocity_max = 3.49
speed_max = 12.0
[start]
position = [0.0, 0.0, -50.0]
[[segment]]
[segment.end]
position = [20.0, 0.0, -50.0]
"#;

#[test]
fn bad_plans_name_the_field() {
    let cases = [
        (GOOD.replace("[6.0, 16.0]", "[16.0, 6.0]"), "bounds.thrust_accel"),
        (GOOD.replace("3.49", "nan"), "bounds.angular_velocity_max"),
        (GOOD.replace("speed_max = 12.0", "speed_max = 12.0\nspeed_min = 1.0"), "speed_min"),
        (GOOD.replace("[0.0, 0.0, -50.0]", "[0.0, nan, -50.0]"), "start"),
        (
            GOOD.replace(
                "[[segment]]",
                "[[segment]]\nwaypoints = [{ position = [5.0, 0.0, -50.0], time = 3.0 }, { position = [10.0, 0.0, -50.0], time = 2.0 }]",
            ),
            "waypoints[1].time",
        ),
        (GOOD.replace("position = [20.0, 0.0, -50.0]", "position = [20.0, 0.0, -50.0]\nbank_deg = 10.0"), "segment[0].end"),
        (GOOD.replace("[[segment]]\n[segment.end]\nposition = [20.0, 0.0, -50.0]\n", ""), "segment"),
    ];
    for (text, field) in cases {
        let e = error_of(&text);
        assert!(
            e.contains(field),
            "expected an error naming {field}, got: {e}"
        );
    }
    // The good plan itself solves.
    let plan = Plan::from_toml(GOOD).unwrap();
    assert!(plan.solve(&Flatness::honghu(), &solver_options()).is_ok());
}
