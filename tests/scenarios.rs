//! The example scenarios flown through the packaged FMUs by the `vtol` master, with the
//! figures they are held to (run `cargo xtask fmus` first).

mod common;

fn fly(scenario: &str) -> vtol::summary::Summary {
    fly_report(scenario).summary
}

/// Flies `examples/scenarios/<scenario>` (no plot, output in a temporary directory) and
/// checks that it completed; the report keeps the run and its recording.
fn fly_report(scenario: &str) -> vtol::runner::RunReport {
    fly_recorded(scenario, None)
}

/// [`fly_report`] with the scenario's `record_every` overridden (`Some(1)`: every step).
fn fly_recorded(scenario: &str, record_every: Option<usize>) -> vtol::runner::RunReport {
    common::fly_scenario(scenario, record_every, &[])
}

#[test]
fn hover_trim_stays_put() {
    let s = fly("hover_trim.toml");
    assert!(s.position_max_m.unwrap() < 1e-6, "{:?}", s.position_max_m);
}

#[test]
fn level_trim_holds_altitude_for_two_seconds() {
    let s = fly("level_trim_18ms.toml");
    assert!(s.altitude_error_max_m.unwrap() < 0.5);
    assert!(s.position_max_m.unwrap() < 0.01, "{:?}", s.position_max_m);
}

#[test]
fn flatness_feedforward_follows_the_transition_open_loop() {
    // Lu et al. §4.4 open loop: Algorithm 1's thrust and torque, sampled at 1 kHz, drive the
    // plant through the first 2 s of the hover→18 m/s transition.
    let s = fly("feedforward_transition_18ms.toml");
    assert!(
        s.position_max_m.unwrap() < 0.10,
        "drift {:?} m",
        s.position_max_m
    );
    assert!(
        s.attitude_rms_deg.unwrap() < 1.0,
        "{:?}",
        s.attitude_rms_deg
    );
}

/// Tail-sitter closed loop (Lu et al. §7–8), profile "ideal": position RMS <= 3 cm. The scenarios
/// that do not reach it yet (level 20 m/s, loiter 18 m/s, the windows, the loop) are flown by the
/// report test and tabulated in examples/results.md with their figures.
#[test]
fn closed_loop_ideal_scenarios_track_within_3_cm() {
    for scenario in [
        "mpc_level_5ms_ideal.toml",
        "mpc_level_8ms_ideal.toml",
        "mpc_level_12ms_ideal.toml",
        "mpc_level_15ms_ideal.toml",
        "mpc_level_18ms_ideal.toml",
        "mpc_loiter_8ms_ideal.toml",
        "mpc_loiter_12ms_ideal.toml",
        "mpc_inverted_transition_ideal.toml",
        "mpc_banked_turn_ideal.toml",
    ] {
        let s = fly(scenario);
        let rms = s.position_rms_m.unwrap();
        assert!(rms <= 0.03, "{scenario}: position RMS {rms:.4} m");
        assert!(
            s.attitude_rms_deg.unwrap() < 2.0,
            "{scenario}: attitude RMS {:?} deg",
            s.attitude_rms_deg
        );
        if let Some(beta) = s.sideslip_rms_deg {
            assert!(beta < 3.0, "{scenario}: sideslip RMS {beta:.2} deg");
        }
    }
}

/// Tail-sitter closed loop (Lu et al. §7–8), profile "nominal" (model mismatch, DC motors
/// driving the propellers in axial flow, 400 Hz, 3 m/s wind with turbulence outdoors, sensor
/// noise, the surrogate wind estimated from the pitot): position RMS no worse than the paper's
/// real-flight figure, and in the loiters sideslip RMS <= 3 deg once the wind estimate has
/// converged (half a turn of headings). A straight level flight leaves the crosswind
/// unobserved by a pitot on the nose, so its sideslip is not held to 3 deg (README, known
/// limits). At 18 m/s the linear thrust map's error in forward flow keeps the level flight and
/// the loiter above the paper's 0.13 m and 0.26 m; they are held to Fig. 16's bound of 0.5 m
/// below, and the windows' sideslip is not yet within 3 deg.
#[test]
fn closed_loop_nominal_scenarios_are_no_worse_than_the_paper() {
    for scenario in [
        "mpc_level_18ms_nominal.toml",
        "mpc_loiter_18ms_nominal.toml",
    ] {
        let s = fly(scenario);
        let rms = s.position_rms_m.unwrap();
        assert!(
            rms <= 0.5,
            "{scenario}: position RMS {rms:.3} m, Fig. 16 bound 0.5 m"
        );
        if scenario.contains("loiter") {
            let beta = s.sideslip_rms_converged_deg.unwrap();
            assert!(beta <= 3.0, "{scenario}: sideslip RMS {beta:.2} deg");
        }
    }
    for scenario in [
        "mpc_level_5ms_nominal.toml",
        "mpc_level_8ms_nominal.toml",
        "mpc_level_12ms_nominal.toml",
        "mpc_level_15ms_nominal.toml",
        "mpc_level_20ms_nominal.toml",
        "mpc_loiter_8ms_nominal.toml",
        "mpc_loiter_12ms_nominal.toml",
    ] {
        let s = fly(scenario);
        let (rms, paper) = (s.position_rms_m.unwrap(), s.paper_position_rms_m.unwrap());
        assert!(
            rms <= paper,
            "{scenario}: position RMS {rms:.3} m, paper {paper} m"
        );
        if scenario.contains("loiter") {
            let beta = s.sideslip_rms_converged_deg.unwrap();
            assert!(beta <= 3.0, "{scenario}: sideslip RMS {beta:.2} deg");
            let wind = s.wind_estimate_error_rms_mps.unwrap();
            assert!(
                wind <= 0.5,
                "{scenario}: wind estimate error {wind:.2} m/s RMS"
            );
        }
    }
    // Windows (indoor, no wind): position within Lu Tab. 2.
    for scenario in [
        "mpc_window_single_nominal.toml",
        "mpc_window_double_nominal.toml",
    ] {
        let s = fly(scenario);
        let (rms, paper) = (s.position_rms_m.unwrap(), s.paper_position_rms_m.unwrap());
        assert!(
            rms <= paper,
            "{scenario}: position RMS {rms:.3} m, paper {paper} m"
        );
    }
}

/// Optimized trajectories (`examples/plans/`) flown nominal: the window rows of Lu Tab. 2 that
/// meet both the paper's position and attitude RMS, and the Loop, the Wingover and the Vertical
/// Eight within the paper's largest errors, 1 m, 0.75 m and 1 m (Lu §8.4). The other rows do not yet
/// (examples/results.md).
#[test]
fn optimized_flights_meet_the_paper_where_they_do() {
    for scenario in [
        "mpc_window_0deg_8ms_nominal.toml",
        "mpc_window_20deg_3ms_nominal.toml",
        "mpc_window_20deg_5ms_nominal.toml",
        "mpc_window_20deg_8ms_nominal.toml",
        "aerobatic_loop_nominal.toml",
        "aerobatic_wingover_nominal.toml",
        "aerobatic_vertical_eight_nominal.toml",
    ] {
        let s = fly(scenario);
        assert_eq!(
            s.target_met,
            Some(true),
            "{scenario}: RMS {:?} m, max {:?} m, attitude RMS {:?} deg",
            s.position_rms_m,
            s.position_max_m,
            s.attitude_rms_deg
        );
    }
}

/// Lu et al. Fig. 21: compensating the estimated wind (w̄ = the estimate in flatness and
/// MPC) cuts the sideslip by at least 5× against w̄ = 0 once the estimate has converged, and
/// reduces the attitude and position errors, in the same 3 m/s wind.
#[test]
fn wind_compensation_reduces_sideslip_and_attitude_error() {
    let with = fly("mpc_loiter_12ms_nominal.toml");
    let without = fly("mpc_loiter_12ms_nominal_no_wind_compensation.toml");
    let (b1, b0) = (
        with.sideslip_rms_converged_deg.unwrap(),
        without.sideslip_rms_converged_deg.unwrap(),
    );
    assert!(
        b1 < 0.2 * b0,
        "sideslip RMS {b1:.2} deg with, {b0:.2} deg without"
    );
    // The filter estimates in both flights; only the first compensates.
    for s in [&with, &without] {
        let e = s.wind_estimate_error_rms_mps.unwrap();
        assert!(
            e <= 0.5,
            "{}: wind estimate error {e:.2} m/s RMS",
            s.scenario
        );
    }
    let (a1, a0) = (
        with.attitude_rms_deg.unwrap(),
        without.attitude_rms_deg.unwrap(),
    );
    assert!(
        a1 < a0,
        "attitude RMS {a1:.2} deg with, {a0:.2} deg without"
    );
    assert!(with.position_rms_m.unwrap() < without.position_rms_m.unwrap());
}

/// The tail-sitter closed loop recovers from a 1 m / 20° offset (through the FMUs, paper weights).
#[test]
fn closed_loop_recovers_from_a_1_m_20_degree_offset() {
    let report = fly_report("mpc_recovery_hover_ideal.toml");
    assert!(report.completed());
    let rec = report.run.expect("ran").recording;
    let col = |n: &str| rec.column_at(rec.column_index(n).unwrap());
    let (p, r): (Vec<_>, Vec<_>) = (1..=3)
        .map(|i| {
            (
                col(&format!("dynamics.position[{i}]")),
                col(&format!("flatness.position_ref[{i}]")),
            )
        })
        .unzip();
    let err = |k: usize| ((0..3).map(|i| (p[i][k] - r[i][k]).powi(2)).sum::<f64>()).sqrt();
    let n = rec.len();
    assert!((err(0) - 1.0).abs() < 1e-9, "starts 1 m off: {}", err(0));
    // The paper's weights damp the hover modes lightly (Q_v = 5): the error rings down rather
    // than settling at once. Over the last second it is within a quarter of the offset.
    let last_second = (n - 100..n).map(err).fold(0.0, f64::max);
    assert!(
        last_second < 0.25,
        "max error over the last second {last_second:.3} m"
    );
    let first_second = (0..100).map(err).fold(0.0, f64::max);
    assert!(last_second < 0.3 * first_second);
}

/// The annular-wing closed loop through the ten FMUs: the sec. 5 straight line ideal (<= 3 cm) and
/// as flown there (2 m/s wind, gust to 5 m/s, coloured noise on: RMS <= 0.3 m, max <= 1 m, tilt
/// spanning roughly 0-80 deg as in Fig. 19).
#[test]
fn annular_wing_flies_the_section_5_straight_line() {
    let s = fly("annular_straight_line_ideal.toml");
    assert!(
        s.position_rms_m.unwrap() <= 0.03,
        "ideal {:?}",
        s.position_rms_m
    );
    let report = fly_report("annular_straight_line_section5.toml");
    let s = &report.summary;
    assert!(
        s.completed && s.position_rms_m.unwrap() <= 0.3,
        "{:?}",
        s.position_rms_m
    );
    assert!(s.position_max_m.unwrap() <= 1.0, "{:?}", s.position_max_m);
    let rec = report.run.expect("ran").recording;
    let tilt = rec.column_at(rec.column_index("dynamics.tilt").unwrap());
    let (lo, hi) = tilt
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(
        lo.to_degrees() < 5.0 && hi.to_degrees() > 75.0,
        "tilt {:.1}-{:.1} deg",
        lo.to_degrees(),
        hi.to_degrees()
    );
}

/// The largest of `‖(c[1], c[2], c[3])‖` over a recording, for the vector column `base`.
fn max_norm(rec: &vtol::recording::Recording, base: &str) -> f64 {
    let cols: Vec<Vec<f64>> = (1..=3)
        .map(|i| rec.column_at(rec.column_index(&format!("{base}[{i}]")).unwrap()))
        .collect();
    (0..cols[0].len())
        .map(|k| (cols[0][k].powi(2) + cols[1][k].powi(2) + cols[2][k].powi(2)).sqrt())
        .fold(0.0, f64::max)
}

/// Annular wing, Algorithm 1 warm-started through the FMUs (every 1 ms row recorded): at every
/// 2 ms sample of the calm sec. 5 flights at most 3 iterations to 1e-6; in the sec. 5 wind the
/// few samples whose torque the rotors cannot give are scaled back (`torque_scale` < 1) and
/// take more, counted over every round of the scaling (measured: at most 5 on the circle);
/// no sample of any flight saturates a rotor.
#[test]
fn annular_inner_allocation_needs_at_most_3_iterations_in_calm_air_and_never_saturates() {
    for (scenario, most) in [
        ("annular_straight_line_ideal.toml", 3.0),
        ("annular_straight_line_section5.toml", 8.0),
        ("annular_circle_ideal.toml", 3.0),
        ("annular_circle_section5.toml", 8.0),
    ] {
        let report = fly_recorded(scenario, Some(1));
        let rec = report.run.expect("ran").recording;
        let col = |name: &str| rec.column_at(rec.column_index(name).unwrap());
        let (iterations, saturated, residual) = (
            col("allocation.iterations"),
            col("allocation.saturated"),
            col("allocation.residual"),
        );
        assert!(
            iterations.len() > 10_000,
            "{scenario}: {} rows",
            iterations.len()
        );
        // Row 0 is the cold start (from the hover solution, at rest: 0 iterations).
        let worst = iterations[1..].iter().cloned().fold(0.0, f64::max);
        let limited = col("allocation.torque_scale")
            .iter()
            .filter(|&&s| s < 1.0)
            .count();
        eprintln!("{scenario}: at most {worst} iterations, {limited} rows torque-limited");
        assert!(worst <= most, "{scenario}: {worst} iterations");
        assert!(saturated.iter().all(|&x| x == 0.0), "{scenario}: saturated");
        let r = residual.iter().cloned().fold(0.0, f64::max);
        assert!(r <= 1e-6, "{scenario}: residual {r}");
    }
}

/// Annular wing, the sec. 5 circle (r = 10 m at 10 m/s, two laps) through the ten FMUs, ideal
/// (<= 3 cm) and as flown there (wind, gust, noise: RMS <= 0.3 m, max <= 1 m).
#[test]
fn annular_wing_flies_the_section_5_circle() {
    let report = fly_report("annular_circle_ideal.toml");
    let s = &report.summary;
    assert!(
        s.position_rms_m.unwrap() <= 0.03,
        "ideal {:?}",
        s.position_rms_m
    );
    let rec = report.run.expect("ran").recording;
    let v = max_norm(&rec, "dynamics.velocity");
    assert!((9.9..10.1).contains(&v), "top speed {v}");
    let s = fly("annular_circle_section5.toml");
    assert!(s.position_rms_m.unwrap() <= 0.3, "{:?}", s.position_rms_m);
    assert!(s.position_max_m.unwrap() <= 1.0, "{:?}", s.position_max_m);
}

/// Fig. 14 through the FMUs: the same manoeuvre and gains with the rotors at the hover
/// solution Omega_H falls short of the 10 m/s reference; with Algorithm 1 it reaches it.
#[test]
fn annular_hover_allocation_falls_short_of_10_m_s() {
    let hover = fly_report("annular_straight_line_hover_allocation.toml");
    let alg1 = fly_report("annular_straight_line_ideal.toml");
    let v_hover = max_norm(&hover.run.as_ref().unwrap().recording, "dynamics.velocity");
    let v_alg1 = max_norm(&alg1.run.as_ref().unwrap().recording, "dynamics.velocity");
    let v_ref = max_norm(
        &alg1.run.as_ref().unwrap().recording,
        "trajectory.velocity_ref",
    );
    assert!((v_ref - 10.0).abs() < 1e-6, "reference {v_ref}");
    assert!(v_alg1 > 9.97, "Algorithm 1 top speed {v_alg1}");
    assert!(v_hover < 9.95, "Omega_H top speed {v_hover}");
    let (e_hover, e_alg1) = (
        hover.summary.position_max_m.unwrap(),
        alg1.summary.position_max_m.unwrap(),
    );
    assert!(e_hover > 5.0 * e_alg1, "max error {e_hover} vs {e_alg1}");
}

#[test]
fn report_flies_every_scenario_and_tabulates_them() {
    let dir = common::workspace().join("examples/scenarios");
    let out = tempfile::tempdir().unwrap();
    let summaries = vtol::report::report(&dir, out.path()).expect("report");
    let n = vtol::report::scenarios(&dir).unwrap().len();
    assert_eq!(summaries.len(), n);
    assert!(summaries.iter().all(|s| s.completed && s.profile.is_some()));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("report.json")).unwrap())
            .unwrap();
    let rows = json.as_array().unwrap();
    assert_eq!(rows.len(), n);
    assert!(
        rows.iter()
            .all(|r| r.get("paper_position_rms_m").is_some() && r["profile"].is_string())
    );
    // Every scenario states a target; the verdict is true or false, never missing.
    assert!(rows.iter().all(|r| r["target_met"].is_boolean()));
    let met = rows.iter().filter(|r| r["target_met"] == true).count();
    let loiter = rows
        .iter()
        .find(|r| r["scenario"] == "mpc_loiter_18ms_ideal")
        .unwrap();
    assert_eq!(
        loiter["target_met"], false,
        "the diverged loiter must not pass"
    );
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    // The scenario table, before the sections that follow it.
    let table = md.split("\n## ").next().unwrap();
    assert_eq!(
        table
            .lines()
            .filter(|l| l.starts_with("| ") && !l.starts_with("| scenario"))
            .count(),
        n
    );
    assert!(md.contains(&format!("**{met} of {n} scenarios meet their target.**")));
    for s in &summaries {
        assert!(
            out.path().join(&s.scenario).join("plot.png").is_file(),
            "{}",
            s.scenario
        );
        assert!(md.contains(&format!("[{0}]({0}/plot.png)", s.scenario)));
    }
}
