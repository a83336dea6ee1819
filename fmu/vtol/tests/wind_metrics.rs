//! The wind-estimation metrics of `summary.json`: the estimate error and the sideslip RMS from
//! the row where the estimator has seen half a turn of headings.

use vtol::recording::Recording;
use vtol::summary::{
    sideslip_rms_converged_deg, wind_estimate_error_rms, wind_estimator_converged_row,
};

const COLUMNS: [&str; 10] = [
    "dynamics.velocity[1]",
    "dynamics.velocity[2]",
    "west.wind_estimate[1]",
    "west.wind_estimate[2]",
    "west.updating",
    "wind.wind[1]",
    "wind.wind[2]",
    "aero.sideslip",
    "aero.airspeed",
    "other.position[1]",
];

/// 10 s of hover (not updating, the heading of a near-zero velocity spinning), then a circle
/// at 0.5 rad/s for 10 s (updating) with an estimate 0.3 m/s off in north, sideslip 0.02 rad
/// in the circle and 0.5 rad in hover. Rows every 0.01 s.
fn flight() -> Recording {
    let mut rec = Recording::new(COLUMNS.iter().map(|s| s.to_string()).collect());
    for k in 0..2000 {
        let t = k as f64 * 0.01;
        let row = if t < 10.0 {
            let spin = 7.0 * t;
            [
                1e-3 * spin.cos(),
                1e-3 * spin.sin(),
                0.0,
                0.0,
                0.0,
                1.0,
                2.0,
                0.5,
                2.0,
                0.0,
            ]
        } else {
            let psi = 0.5 * (t - 10.0);
            [
                10.0 * psi.cos(),
                10.0 * psi.sin(),
                1.3,
                2.0,
                1.0,
                1.0,
                2.0,
                0.02,
                10.0,
                0.0,
            ]
        };
        rec.push(t, &row);
    }
    rec
}

#[test]
fn converged_after_half_a_turn_of_updates() {
    let rec = flight();
    let row = wind_estimator_converged_row(&rec, "dynamics").unwrap();
    // Updates start at row 1000; half a turn at 0.5 rad/s takes 2π s = 628.3 rows.
    assert_eq!(row, 1000 + 629);
    let e = wind_estimate_error_rms(&rec, "dynamics").unwrap();
    assert!((e - 0.3).abs() < 1e-12, "{e}");
    let beta = sideslip_rms_converged_deg(&rec, "dynamics").unwrap();
    assert!((beta - 0.02_f64.to_degrees()).abs() < 1e-9, "{beta}");
}

#[test]
fn no_metric_without_a_half_turn_or_an_estimator() {
    let mut rec = Recording::new(COLUMNS.iter().map(|s| s.to_string()).collect());
    for k in 0..1000 {
        // Straight flight, updating: the crosswind is never observed.
        rec.push(
            k as f64 * 0.01,
            &[10.0, 0.0, 1.0, 0.0, 1.0, 1.0, 2.0, 0.1, 10.0, 0.0],
        );
    }
    assert_eq!(wind_estimator_converged_row(&rec, "dynamics"), None);
    assert_eq!(wind_estimate_error_rms(&rec, "dynamics"), None);
    let plain = Recording::new(vec!["dynamics.velocity[1]".into()]);
    assert_eq!(wind_estimate_error_rms(&plain, "dynamics"), None);
    assert_eq!(wind_estimate_error_rms(&flight(), "no_such_vehicle"), None);
}
