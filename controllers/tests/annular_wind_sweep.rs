//! The annular wing in wind from every direction (`vtol_controllers::annular::wind_sweep`):
//! the §5 line and circle in calm air, in steady 1.5 and 3 m/s winds from 8 directions, and in
//! the §5 wind (2 m/s, a 2 s gust of 3 m/s) from 8 directions at 3 onsets each, the wing
//! noise on: 82 flights with the library cascade and its wind observer.
//!
//! Targets for every case: position RMS ≤ 0.3 m and max ≤ 1 m, and the body-rate RMS from
//! the gust on within 2× of the calm flight's. The figures go to stderr
//! (`cargo test --release -p vtol-controllers --test annular_wind_sweep -- --nocapture`).

use vtol_controllers::annular::cascade::{AllocationMode, CascadeGains, FlightStats};
use vtol_controllers::annular::wind_sweep::{self, Manoeuvre, WindCase};
use vtol_models::annular::params::AnnularParams;

#[test]
fn every_case_of_the_wind_sweep_meets_the_targets() {
    let results = wind_sweep::run(AllocationMode::Algorithm1, |_| {}).unwrap();
    assert_eq!(results.len(), 82);
    for r in &results {
        eprintln!(
            "{:<28} rms {:.3} m  max {:.3} m  ω rms {:.3} (calm {:.3}) rad/s, first 5 s {:.3} (calm {:.3})",
            r.case.label(),
            r.stats.position_rms,
            r.stats.position_max,
            r.body_rate_rms,
            r.calm_body_rate_rms,
            r.body_rate_rms_window,
            r.calm_body_rate_rms_window,
        );
    }
    eprintln!("{}", wind_sweep::worst_per_direction_table(&results));
    let missed: Vec<String> = results
        .iter()
        .filter(|r| !r.meets_targets())
        .map(|r| r.case.label())
        .collect();
    assert!(missed.is_empty(), "cases missing the targets: {missed:?}");
}

/// The mechanism: without the wind estimate (the paper's `v_{A/I} ≈ 0` of §3.3) the same
/// cascade leaves the ±1 m band in a 3 m/s crosswind on the line and in 3 m/s of wind on the
/// circle, where the feedback of (36) meets its 1 g bound or the wing past its lift peak.
#[test]
fn without_the_wind_estimate_crosswind_breaks_the_targets() {
    let gains = CascadeGains {
        wind_observer: None,
        ..CascadeGains::for_vehicle(&AnnularParams::white()).unwrap()
    };
    for case in [
        WindCase::steady(Manoeuvre::Line, 3.0, 2),
        WindCase::steady(Manoeuvre::Circle, 3.0, 0),
        WindCase::section5_gust(Manoeuvre::Line, 2, 6.0),
    ] {
        let samples = wind_sweep::fly_with(&case, &gains, AllocationMode::Algorithm1).unwrap();
        let stats = FlightStats::of(&samples);
        eprintln!(
            "{} without the estimate: rms {:.3} m, max {:.3} m",
            case.label(),
            stats.position_rms,
            stats.position_max
        );
        assert!(stats.position_max > 1.0, "{}: {stats:?}", case.label());
    }
}
