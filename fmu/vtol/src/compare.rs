//! Controller comparisons of `vtol report`: the scenarios that name the same `comparison` set
//! side by side. For each of their `[[phase]]`s, the altitude error `h_ref − h` against the
//! paper's figures, and a figure of the altitude error against the time since the phase
//! began, one line per scenario (the form of Lu et al. Fig. 17 and Fig. 22).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::Result;
use crate::plot::{ComparisonPanel, comparison_plot};
use crate::recording::Recording;
use crate::scenario::{ReferenceKind, Scenario};
use crate::summary::{self, Reference, Summary};

/// A flown scenario of a comparison, with its altitude-error series.
pub struct Flown {
    pub summary: Summary,
    /// `(t, h_ref − h)` at every recorded row.
    pub altitude_error: Vec<(f64, f64)>,
}

/// The altitude-error series of `scenario`'s recording against its recorded reference.
/// `None` for a scenario without a recorded reference.
pub fn altitude_error_series(scenario: &Scenario, rec: &Recording) -> Option<Vec<(f64, f64)>> {
    let spec = scenario.reference.as_ref()?;
    if spec.kind != ReferenceKind::Recorded {
        return None;
    }
    let reference = Reference::recorded(&spec.component, spec.source.as_deref()?);
    summary::altitude_errors(rec, &reference)
}

/// The comparisons by name, each with its flights in report order.
pub fn groups(flown: Vec<Flown>) -> BTreeMap<String, Vec<Flown>> {
    let mut groups: BTreeMap<String, Vec<Flown>> = BTreeMap::new();
    for f in flown {
        if let Some(c) = f.summary.comparison.clone() {
            groups.entry(c).or_default().push(f);
        }
    }
    groups
}

/// The file name of a comparison's figure: its name in lower case, every run of other
/// characters than letters and digits one `_`.
pub fn figure_name(comparison: &str) -> String {
    let mut s = String::new();
    for c in comparison.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    format!("{}.png", s.trim_matches('_'))
}

/// The phase names of the flights, in order of first appearance.
fn phase_names(flights: &[Flown]) -> Vec<&str> {
    let mut phases: Vec<&str> = Vec::new();
    for f in flights {
        for p in &f.summary.phases {
            if !phases.contains(&p.name.as_str()) {
                phases.push(&p.name);
            }
        }
    }
    phases
}

/// Draw the figure of one comparison into `dir`: a panel per phase name, the altitude error
/// of each flight against the time since its phase began.
pub fn draw(dir: &Path, comparison: &str, flights: &[Flown]) -> Result<PathBuf> {
    let phases = phase_names(flights);
    let panels: Vec<ComparisonPanel> = phases
        .iter()
        .map(|name| ComparisonPanel {
            title: format!("{name}: altitude error h_ref − h"),
            y_label: "altitude error [m]".into(),
            lines: flights
                .iter()
                .filter_map(|f| {
                    let p = f.summary.phases.iter().find(|p| p.name == *name)?;
                    let points = f
                        .altitude_error
                        .iter()
                        .filter(|(t, _)| (p.from_s..=p.to_s).contains(t))
                        .map(|(t, e)| (t - p.from_s, *e))
                        .collect();
                    Some((f.summary.scenario.clone(), points))
                })
                .collect(),
        })
        .collect();
    let path = dir.join(figure_name(comparison));
    comparison_plot(&path, comparison, &panels)?;
    Ok(path)
}

fn metres(x: Option<f64>) -> String {
    x.map_or_else(|| "–".into(), |x| format!("{x:.2}"))
}

/// The markdown of every comparison: a table per comparison (phase, scenario, our altitude
/// error max and mean, the paper's) and its figure, linked as `figure_dir/<name>.png`.
pub fn markdown(groups: &BTreeMap<String, Vec<Flown>>, figure_dir: &str) -> String {
    if groups.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "\n## Controller comparisons\n\nScenarios that name the same `comparison` fly the same \
         plant, propulsion, rate loop and sensors with different controllers. Per phase: the \
         largest altitude error `|h_ref − h|` and the mean of `h_ref − h` (positive: below the \
         reference, the paper's \"altitude drop\"), against the paper's figures. The figure \
         plots `h_ref − h` against the time since the phase began.\n",
    );
    for (name, flights) in groups {
        s.push_str(&format!(
            "\n### {name}\n\n| phase | scenario | altitude error max (m) | paper max (m) | \
             mean h_ref − h (m) | paper mean (m) |\n|---|---|---|---|---|---|\n"
        ));
        let order = phase_names(flights);
        let mut rows: Vec<(&str, &Summary, &summary::PhaseResult)> = flights
            .iter()
            .flat_map(|f| {
                f.summary
                    .phases
                    .iter()
                    .map(move |p| (p.name.as_str(), &f.summary, p))
            })
            .collect();
        rows.sort_by_key(|(phase, _, _)| order.iter().position(|o| o == phase));
        for (phase, r, p) in rows {
            s.push_str(&format!(
                "| {phase} | {} | {} | {} | {} | {} |\n",
                r.scenario,
                metres(p.altitude_error_max_m),
                metres(p.paper_altitude_error_max_m),
                metres(p.altitude_error_mean_m),
                metres(p.paper_altitude_error_mean_m),
            ));
        }
        let fig = figure_name(name);
        s.push_str(&format!("\n![{name}]({figure_dir}{fig})\n"));
    }
    s
}
