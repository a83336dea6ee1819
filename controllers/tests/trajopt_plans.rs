//! The committed plans (`examples/plans/*.toml`): each committed trajectory
//! (`examples/trajectories/<plan>.json`) is the plan's solution, keeps within the plan's
//! bounds when sampled every 1 ms, solves are deterministic, and bad plans are errors
//! that name the field.

use std::path::{Path, PathBuf};
use vtol_controllers::flatness::Flatness;
use vtol_controllers::trajopt::plan::{GivenPath, Plan, PlanPart, plan_files};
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
        for (k, e) in solution.segments.iter().map(|s| &s.extremes).enumerate() {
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

/// The loiter plans (Lu §8.3.2) fly their circle as given: the 50 m circle at the plan's speed,
/// level and right-hand, one full turn, to the accuracy of its order-9 pieces; the banked
/// transitions start and end at rest.
#[test]
fn loiter_plans_fly_their_circle_as_given() {
    let flatness = Flatness::honghu();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/plans");
    for speed in [8.0, 12.0, 18.0] {
        let plan = read(&dir.join(format!("loiter_{speed}ms.toml")));
        let parts = plan.segments(&flatness).unwrap();
        let PlanPart::Given(GivenPath::Arc(arc)) = parts[1] else {
            panic!("loiter_{speed}ms: the second segment is the circle");
        };
        assert!((arc.radius - 50.0).abs() < 1e-12 && (arc.speed() - speed).abs() < 1e-12);
        assert!((arc.sweep() - 2.0 * std::f64::consts::PI).abs() < 1e-12);
        assert!(
            arc.angular_rate > 0.0 && arc.u.cross(&arc.v).z > 0.0,
            "right-hand in NED"
        );
        let solution = plan.solve(&flatness, &solver_options()).unwrap();
        let t = &solution.trajectory;
        assert!(t.start_state().is_at_rest(0.0) && t.end_state().is_at_rest(1e-6));
        let t0 = solution.segments[0].duration;
        let (mut position, mut velocity) = (0.0_f64, 0.0_f64);
        for i in 0..=4000 {
            let tau = arc.duration * i as f64 / 4000.0;
            let (f, exact) = (t.evaluate(t0 + tau), arc.flat_output(tau));
            position = position.max((f.position - exact.position).norm());
            velocity = velocity.max((f.velocity.norm() - speed).abs());
            assert!((f.position.z + 50.0).abs() < 1e-6, "level");
        }
        assert!(
            position <= 1e-6 && velocity <= 1e-6,
            "loiter_{speed}ms: {position:e} m off the circle, speed off by {velocity:e} m/s"
        );
    }
}

/// A `[segment.line]` is flown as given: the cruise of a hover → 8 m/s → hover plan is the
/// straight line at 8 m/s, and the transitions join it C⁴.
#[test]
fn a_line_is_flown_as_given() {
    let text = format!(
        "{}{LINE}[[segment]]\n[segment.end]\nposition = [46.0, 0.0, -50.0]\n",
        open_ended()
    );
    let plan = Plan::from_toml(&text).unwrap();
    let solution = plan.solve(&Flatness::honghu(), &solver_options()).unwrap();
    let t = &solution.trajectory;
    assert!(solution.segments[1].solve.is_none() && solution.segments[1].duration == 2.0);
    let t0 = solution.segments[0].duration;
    for i in 0..=200 {
        let tau = 2.0 * i as f64 / 200.0;
        let f = t.evaluate(t0 + tau);
        let expected = nalgebra::Vector3::new(20.0 + 8.0 * tau, 0.0, -50.0);
        assert!(
            (f.position - expected).norm() < 1e-9,
            "{tau}: {:?}",
            f.position
        );
        assert!((f.velocity - nalgebra::Vector3::new(8.0, 0.0, 0.0)).norm() < 1e-9);
        assert!(f.acceleration.norm() < 1e-9);
    }
    assert!(t.continuity_error(4) <= 1e-6);
    assert!(t.start_state().is_at_rest(0.0) && t.end_state().is_at_rest(1e-6));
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

/// A level circle, to follow a segment without an end.
const ARC: &str = r#"[[segment]]
[segment.arc]
center = [20.0, 50.0, -50.0]
radius = 50.0
speed = 8.0
start_bearing_deg = 270.0
sweep_deg = 90.0
"#;

/// A straight line, to follow a segment without an end.
const LINE: &str = r#"[[segment]]
[segment.line]
start = [20.0, 0.0, -50.0]
velocity = [8.0, 0.0, 0.0]
duration = 2.0
"#;

/// GOOD whose only segment has no end, to be followed by an arc or a line.
fn open_ended() -> String {
    GOOD.replace("[segment.end]\nposition = [20.0, 0.0, -50.0]\n", "")
}

#[test]
fn bad_plans_name_the_field() {
    let open = open_ended();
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
        (format!("{GOOD}{ARC}"), "segment[0].end"),
        (GOOD.replace("[[segment]]\n[segment.end]\nposition = [20.0, 0.0, -50.0]\n", ARC), "segment[0]: a plan starts with a problem"),
        (format!("{}{}", open, ARC.replace("radius = 50.0", "radius = -50.0")), "segment[1].arc"),
        (format!("{}{}", open, ARC.replace("[[segment]]\n", "[[segment]]\nfree_points = 3\n")), "segment[1]"),
        (format!("{}{}", open, LINE.replace("duration = 2.0", "duration = -2.0")), "segment[1].line"),
        (format!("{}{ARC}{}", open, LINE.replace("[[segment]]\n", "")), "segment[1]: give either"),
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
