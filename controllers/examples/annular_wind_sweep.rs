//! The annular wing's §5 line and circle in wind from 8 directions
//! (`vtol_controllers::annular::wind_sweep`): every case flown with the library cascade, with
//! its wind observer and with the paper's still-air allocations (§3.3), and the worst case per
//! direction written as `wind_sweep.md`, the "Annular wing in any wind" section that
//! `examples/results.md` ends with.
//!
//! ```text
//! cargo run --release -p vtol-controllers --example annular_wind_sweep [OUT_DIR]
//! ```
//!
//! `OUT_DIR` defaults to `examples/results/`; the section goes to `OUT_DIR/wind_sweep.md`
//! (and stdout), one line per case to stderr.

use std::error::Error;
use std::fmt::Write as _;
use std::path::PathBuf;

use vtol_controllers::annular::AnnularError;
use vtol_controllers::annular::cascade::{AllocationMode, CascadeGains, FlightStats};
use vtol_controllers::annular::wind_sweep::{self, CaseResult, WindCase};
use vtol_models::annular::params::AnnularParams;

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/results"));
    let results = sweep()?;
    let still_air = still_air_stats()?;
    let text = section(&results, &still_air)?;
    print!("{text}");
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("wind_sweep.md"), text)?;
    Ok(())
}

/// Every case with the default cascade, one line each to stderr.
fn sweep() -> Result<Vec<CaseResult>, AnnularError> {
    wind_sweep::run(AllocationMode::Algorithm1, |r| {
        eprintln!(
            "{:<28} rms {:.3} m  max {:.3} m  ω rms {:.3} (calm {:.3}) rad/s{}",
            r.case.label(),
            r.stats.position_rms,
            r.stats.position_max,
            r.body_rate_rms,
            r.calm_body_rate_rms,
            if r.meets_targets() { "" } else { "  MISSED" }
        )
    })
}

/// The position figures of every case with the paper's still-air allocations.
fn still_air_stats() -> Result<Vec<(WindCase, FlightStats)>, AnnularError> {
    let gains = CascadeGains {
        wind_observer: None,
        ..CascadeGains::for_vehicle(&AnnularParams::white())?
    };
    wind_sweep::sweep()
        .into_iter()
        .map(|case| {
            let samples = wind_sweep::fly_with(&case, &gains, AllocationMode::Algorithm1)?;
            Ok((case, FlightStats::of(&samples)))
        })
        .collect()
}

fn section(
    results: &[CaseResult],
    still_air: &[(WindCase, FlightStats)],
) -> Result<String, std::fmt::Error> {
    let mut t = String::new();
    writeln!(t, "## Annular wing in any wind\n")?;
    writeln!(
        t,
        "`cargo run --release -p vtol-controllers --example annular_wind_sweep` \
         (`vtol_controllers::annular::wind_sweep`; asserted by \
         `controllers/tests/annular_wind_sweep.rs`). The §5 line and circle with the library \
         cascade, the wing noise on: calm air; steady 1.5 and 3 m/s winds from 8 directions; \
         the §5 wind (2 m/s, a 2 s 1-cosine gust of 3 m/s on top) from 8 directions at 3 \
         onsets. Targets per case: position RMS ≤ 0.3 m and max ≤ 1 m, body-rate RMS from the \
         gust on within 2× of the calm flight's. Worst case per manoeuvre and direction \
         (wind toward, from north through east):\n"
    )?;
    writeln!(t, "{}", wind_sweep::worst_per_direction_table(results))?;
    let met = results.iter().filter(|r| r.meets_targets()).count();
    let worst =
        |f: &dyn Fn(&FlightStats) -> f64| results.iter().map(|r| f(&r.stats)).fold(0.0, f64::max);
    writeln!(
        t,
        "With the wind observer {met} of {} cases meet the targets (worst {:.3} m RMS, \
         {:.3} m max).",
        results.len(),
        worst(&|s| s.position_rms),
        worst(&|s| s.position_max),
    )?;
    let still_met = still_air
        .iter()
        .filter(|(_, s)| wind_sweep::meets_position_targets(s))
        .count();
    let (case, stats) = still_air
        .iter()
        .max_by(|a, b| a.1.position_max.total_cmp(&b.1.position_max))
        .expect("cases");
    writeln!(
        t,
        "With the paper's still-air allocations (§3.3, no observer) {still_met} of {} meet the \
         position targets; the worst, {}, has {:.3} m RMS and {:.3} m max.",
        still_air.len(),
        case.label(),
        stats.position_rms,
        stats.position_max,
    )?;
    Ok(t)
}
