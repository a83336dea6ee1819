//! Phases and controller comparisons: `[[phase]]` tables parsed and refused by name, the
//! altitude error measured per phase, and the comparison's table and figure name.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{UnitQuaternion, Vector3};
use vtol::compare::{Flown, figure_name, groups, markdown};
use vtol::recording::Recording;
use vtol::scenario::Scenario;
use vtol::summary::{PhaseResult, Reference, altitude_errors, phase_results};

const HEAD: &str = r#"
name = "p"
vehicle = "tailsitter"
profile = "nominal"
system = "s.ssd"
comparison = "Lu Fig. 17"
[reference]
kind = "recorded"
source = "lt"
"#;

fn parse(extra: &str) -> Result<Scenario, String> {
    Scenario::parse(&format!("{HEAD}{extra}"), Path::new("p.toml")).map_err(|e| e.to_string())
}

#[test]
fn phases_parse_in_order_with_the_papers_figures() {
    let s = parse(
        "[[phase]]\nname = \"forward\"\nfrom = 2.0\nto = 8.0\npaper_altitude_error_max_m = 0.41\n\
         [[phase]]\nname = \"backward\"\nfrom = 20.0\nto = 30.0\n",
    )
    .unwrap();
    assert_eq!(s.comparison.as_deref(), Some("Lu Fig. 17"));
    assert_eq!(s.phases.len(), 2);
    assert_eq!(s.phases[0].name, "forward");
    assert_eq!(s.phases[0].paper_altitude_error_max_m, Some(0.41));
    assert_eq!(s.phases[1].from, 20.0);
}

#[test]
fn bad_phases_are_refused_by_name() {
    let e = parse("[[phase]]\nname = \"forward\"\nfrom = 8.0\nto = 2.0\n").unwrap_err();
    assert!(e.contains("'forward'") && e.contains("'from'"), "{e}");
    let e = parse("[[phase]]\nname = \" \"\nfrom = 0.0\nto = 1.0\n").unwrap_err();
    assert!(e.contains("'name' is empty"), "{e}");
    let e = parse("[[phase]]\nname = \"f\"\nfrom = 0.0\nto = 1.0\nbogus = 1\n").unwrap_err();
    assert!(e.contains("bogus"), "{e}");
    let no_reference = HEAD.replace("[reference]\nkind = \"recorded\"\nsource = \"lt\"\n", "");
    let e = Scenario::parse(
        &format!("{no_reference}[[phase]]\nname = \"f\"\nfrom = 0.0\nto = 1.0\n"),
        Path::new("p.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("needs a [reference]"), "{e}");
}

/// Level flight north at 10 m/s for 10 s, the reference at 50 m: from 2 s to 4 s the vehicle
/// sinks to 0.5 m below, linearly, and climbs back by 6 s.
fn flight() -> (Recording, Reference) {
    let names = [
        "d.position[1]",
        "d.position[2]",
        "d.position[3]",
        "r.position_ref[1]",
        "r.position_ref[2]",
        "r.position_ref[3]",
        "r.attitude_ref[1]",
        "r.attitude_ref[2]",
        "r.attitude_ref[3]",
        "r.attitude_ref[4]",
    ];
    let mut rec = Recording::new(names.iter().map(|s| s.to_string()).collect());
    let q = UnitQuaternion::from_euler_angles(0.0, 0.2, 0.0).into_inner();
    for i in 0..=1000 {
        let t = i as f64 * 0.01;
        let drop = if t < 2.0 {
            0.0
        } else if t < 4.0 {
            0.25 * (t - 2.0)
        } else if t < 6.0 {
            0.5 - 0.25 * (t - 4.0)
        } else {
            0.0
        };
        let p = Vector3::new(10.0 * t, 0.0, -50.0 + drop);
        rec.push(t, &[p.x, p.y, p.z, p.x, 0.0, -50.0, q.w, q.i, q.j, q.k]);
    }
    (rec, Reference::recorded("d", "r"))
}

#[test]
fn a_phase_measures_its_own_altitude_error() {
    let (rec, reference) = flight();
    let errors = altitude_errors(&rec, &reference).unwrap();
    assert!(
        (errors[400].1 - 0.5).abs() < 1e-9,
        "below the reference is positive"
    );
    let s = parse(
        "[[phase]]\nname = \"sink\"\nfrom = 2.0\nto = 6.0\npaper_altitude_error_max_m = 0.4\n\
         [[phase]]\nname = \"level\"\nfrom = 7.0\nto = 10.0\n",
    )
    .unwrap();
    let phases = phase_results(&rec, &reference, &s.phases);
    assert!((phases[0].altitude_error_max_m.unwrap() - 0.5).abs() < 1e-9);
    // A triangle of height 0.5 over the whole phase: mean 0.25.
    assert!((phases[0].altitude_error_mean_m.unwrap() - 0.25).abs() < 2e-3);
    assert_eq!(phases[0].paper_altitude_error_max_m, Some(0.4));
    assert!(phases[1].altitude_error_max_m.unwrap() < 1e-9);
    // A phase past the end of the flight has no rows, no figures.
    let late = parse("[[phase]]\nname = \"late\"\nfrom = 20.0\nto = 30.0\n").unwrap();
    assert_eq!(
        phase_results(&rec, &reference, &late.phases)[0].altitude_error_max_m,
        None
    );
}

fn flown(scenario: &str, comparison: Option<&str>, max: f64) -> Flown {
    let summary = vtol::Summary {
        scenario: scenario.into(),
        vehicle: "tailsitter".into(),
        profile: Some("nominal".into()),
        description: None,
        system: "s.ssd".into(),
        completed: true,
        error: None,
        start_time_s: 0.0,
        stop_time_s: 10.0,
        step_s: 0.001,
        sim_time_s: 10.0,
        wall_time_s: 0.1,
        realtime_factor: 100.0,
        steps: 10_000,
        algorithm: "gauss-seidel".into(),
        position_rms_m: None,
        position_max_m: None,
        attitude_rms_deg: None,
        sideslip_rms_deg: None,
        altitude_error_max_m: None,
        wind_estimate_error_rms_mps: None,
        sideslip_rms_converged_deg: None,
        target_position_rms_m: None,
        target_met: None,
        paper_position_rms_m: None,
        paper_position_max_m: None,
        paper_attitude_rms_deg: None,
        paper_source: None,
        final_position_m: None,
        comparison: comparison.map(Into::into),
        phases: vec![PhaseResult {
            name: "forward transition".into(),
            from_s: 0.0,
            to_s: 5.0,
            altitude_error_max_m: Some(max),
            altitude_error_mean_m: Some(max / 2.0),
            paper_altitude_error_max_m: Some(0.41),
            paper_altitude_error_mean_m: None,
        }],
        start_values: Vec::new(),
    };
    Flown {
        summary,
        altitude_error: vec![(0.0, 0.0), (1.0, max)],
    }
}

#[test]
fn comparisons_group_by_name_and_tabulate_each_phase() {
    assert_eq!(
        figure_name("Lu Fig. 17: transition, altitude"),
        "lu_fig_17_transition_altitude.png"
    );
    let g = groups(vec![
        flown("mpc", Some("Lu Fig. 17"), 0.2),
        flown("alone", None, 9.0),
        flown("linear", Some("Lu Fig. 17"), 0.6),
    ]);
    assert_eq!(g.len(), 1);
    assert_eq!(g["Lu Fig. 17"].len(), 2);
    let md = markdown(&g, "results/");
    assert!(
        md.contains("| forward transition | mpc | 0.20 | 0.41 | 0.10 | – |"),
        "{md}"
    );
    assert!(
        md.contains("| forward transition | linear | 0.60 | 0.41 | 0.30 | – |"),
        "{md}"
    );
    assert!(md.contains("](results/lu_fig_17.png)"), "{md}");
    assert!(!md.contains("alone"));
    assert_eq!(markdown(&BTreeMap::new(), ""), "");
}
