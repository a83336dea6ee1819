//! The verdict (`target_met`) and `vtol report`'s table and progress lines, without FMUs.

use std::path::Path;

use vtol::Summary;
use vtol::report::{Progress, ReportOptions, count_line, markdown, progress_line, verdict};
use vtol::summary::{target_met, targets_met};

fn summary(name: &str, completed: bool, rms: Option<f64>, target: Option<f64>) -> Summary {
    Summary {
        scenario: name.into(),
        vehicle: "tailsitter".into(),
        profile: Some("ideal".into()),
        description: None,
        system: "s.ssd".into(),
        completed,
        error: (!completed).then(|| "component 'mpc' at t = 3.000 s: diverged".into()),
        start_time_s: 0.0,
        stop_time_s: 10.0,
        step_s: 0.001,
        sim_time_s: if completed { 10.0 } else { 3.0 },
        wall_time_s: 0.1,
        realtime_factor: 100.0,
        steps: 10_000,
        algorithm: "gauss-seidel".into(),
        position_rms_m: rms,
        position_max_m: rms.map(|r| 3.0 * r),
        attitude_rms_deg: None,
        sideslip_rms_deg: None,
        altitude_error_max_m: None,
        wind_estimate_error_rms_mps: None,
        sideslip_rms_converged_deg: None,
        target_position_rms_m: target,
        target_met: target_met(completed, rms, target),
        paper_position_rms_m: None,
        paper_position_max_m: None,
        paper_attitude_rms_deg: None,
        paper_source: None,
        final_position_m: None,
        comparison: None,
        phases: Vec::new(),
        start_values: Vec::new(),
    }
}

#[test]
fn a_target_is_met_only_by_a_completed_run_within_it() {
    assert_eq!(target_met(true, Some(0.02), Some(0.03)), Some(true));
    assert_eq!(target_met(true, Some(0.03), Some(0.03)), Some(true));
    assert_eq!(target_met(true, Some(0.031), Some(0.03)), Some(false));
    // Diverged: a huge or non-finite RMS never passes.
    assert_eq!(target_met(true, Some(195.7), Some(0.03)), Some(false));
    assert_eq!(target_met(true, Some(f64::NAN), Some(0.03)), Some(false));
    // Not completed: false whatever the RMS so far; nothing measured: false.
    assert_eq!(target_met(false, Some(0.001), Some(0.03)), Some(false));
    assert_eq!(target_met(true, None, Some(0.03)), Some(false));
    // No target: no verdict.
    assert_eq!(target_met(true, Some(0.02), None), None);
    assert_eq!(target_met(false, None, None), None);
    // The paper's maximum and attitude RMS are limits too, each only where given.
    let pairs = |max: f64, att: f64| {
        [
            (Some(0.02), Some(0.03)),
            (Some(max), Some(1.0)),
            (Some(att), None),
        ]
    };
    assert_eq!(targets_met(true, &pairs(0.9, 50.0)), Some(true));
    assert_eq!(targets_met(true, &pairs(1.1, 50.0)), Some(false));
    assert_eq!(
        targets_met(true, &[(Some(7.0), Some(6.6)), (None, None)]),
        Some(false)
    );
    assert_eq!(targets_met(true, &[(None, Some(6.6))]), Some(false));
    assert_eq!(targets_met(true, &[(Some(1.0), None), (None, None)]), None);
}

#[test]
fn summary_json_carries_the_target_and_the_verdict() {
    let s = summary("loiter", true, Some(195.7), Some(0.03));
    let json = serde_json::to_value(&s).unwrap();
    assert_eq!(json["completed"], true);
    assert_eq!(json["target_position_rms_m"], 0.03);
    assert_eq!(json["target_met"], false);
    let json = serde_json::to_value(summary("bare", true, None, None)).unwrap();
    assert!(json["target_met"].is_null() && json["target_position_rms_m"].is_null());
}

fn table() -> Vec<Summary> {
    vec![
        summary("level", true, Some(0.0048), Some(0.03)),
        summary("loiter", true, Some(195.727), Some(0.03)),
        summary("window", false, Some(0.01), Some(0.095)),
        summary("plant", true, None, None),
    ]
}

fn rows(md: &str) -> Vec<&str> {
    md.lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| scenario"))
        .collect()
}

#[test]
fn the_table_says_which_scenarios_meet_their_target() {
    let md = markdown(&table(), ReportOptions::default());
    let mut lines = md.lines();
    assert_eq!(lines.next(), Some("# Scenario results"));
    assert_eq!(lines.next(), Some(""));
    assert_eq!(
        lines.next(),
        Some("**1 of 4 scenarios meet their target (1 has none).**")
    );
    let rows = rows(&md);
    assert_eq!(rows.len(), 4);
    let cells = |r: &str| r.split(" | ").map(str::to_owned).collect::<Vec<_>>();
    // scenario, vehicle, profile, completed, target met, RMS, target, ...
    let level = cells(rows[0]);
    assert_eq!(level[0], "| [level](level/plot.png)");
    assert_eq!(&level[3..7], ["yes", "✓", "0.48", "3"]);
    let loiter = cells(rows[1]);
    assert_eq!(&loiter[3..7], ["yes", "✗", "19572.70", "3"]);
    let window = cells(rows[2]);
    assert_eq!(&window[3..7], ["**no**", "✗", "1.00", "9.5"]);
    let plant = cells(rows[3]);
    assert_eq!(&plant[3..7], ["yes", "–", "–", "–"]);
    assert!(md.contains("Not completed: window."));
}

#[test]
fn the_committed_table_has_no_dead_links() {
    let md = markdown(&table(), ReportOptions { plot_links: false });
    assert!(!md.contains("plot.png)"), "{md}");
    assert!(md.contains("`vtol report --out DIR` draws each scenario's plot"));
    assert!(rows(&md)[0].starts_with("| level |"));
    assert_eq!(
        count_line(&table()[..2]),
        "1 of 2 scenarios meet their target"
    );
}

#[test]
fn progress_lines_show_time_rms_and_verdict() {
    let t = table();
    let p = |i: usize, error: Option<&str>| {
        progress_line(&Progress {
            index: i + 1,
            total: 4,
            file: Path::new("examples/scenarios/x.toml"),
            summary: Some(&t[i]),
            elapsed_s: 1.234,
            error,
        })
    };
    assert_eq!(p(0, None), "[1/4] level … 1.2 s, RMS 0.48 cm ✓");
    assert_eq!(p(1, None), "[2/4] loiter … 1.2 s, RMS 195.73 m ✗");
    assert_eq!(
        p(2, None),
        "[3/4] window … 1.2 s, RMS 1.00 cm ✗ (not completed: component 'mpc' at t = 3.000 s: \
         diverged)"
    );
    assert_eq!(p(3, None), "[4/4] plant … 1.2 s, RMS – –");
    let unloaded = progress_line(&Progress {
        index: 2,
        total: 4,
        file: Path::new("examples/scenarios/broken.toml"),
        summary: None,
        elapsed_s: 0.01,
        error: Some("scenario broken.toml: unknown field `stoptime`"),
    });
    assert_eq!(
        unloaded,
        "[2/4] broken … 0.0 s, error: scenario broken.toml: unknown field `stoptime`"
    );
    assert_eq!(verdict(None), "–");
}
