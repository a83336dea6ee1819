//! `plot.png`: one picture of a run, laid out as flight-test plots are.
//!
//! Panels, each drawn when the recording has what it needs (three columns, as many rows as
//! needed):
//! - the 3-D path flown against the reference (north, east, altitude up; equal scales);
//! - the tracking error `p − p_ref`, its norm and components, with the RMS and maximum that
//!   `summary.json` reports written on the panel (absolute positions on a bare system);
//! - the attitude as a person reads it: for the tail-sitter the pitch and roll of Lu et al.
//!   ([`body_angles`]), for the annular wing the tilt of eq. (71), against their references;
//! - angle of attack and sideslip against the flatness transform's `angle_of_attack_ref`
//!   (β's reference is coordinated flight, 0);
//! - speed and airspeed, body rates, velocity, each against its reference;
//! - thrust and motor commands with their limits (the MPC's thrust-acceleration bounds, the
//!   rate loop's full throttle, 0 and 1 for motor commands, 0 and the supply voltage for the
//!   annular motors), so saturation shows.
//!
//! Flown values are solid, references dashed in a darker shade, controller commands thin
//! solid, limits thin black. Text is rendered with `ab_glyph` (pure Rust) from DejaVu Sans
//! compiled into the binary (the `dejavu` crate), so neither building nor plotting needs a
//! system font.

use std::path::Path;
use std::sync::OnceLock;

use nalgebra::{UnitQuaternion, Vector3};
use plotters::coord::Shift;
use plotters::coord::ranged3d::Cartesian3d;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{Error, Result};
use crate::recording::Recording;
use crate::scenario::Vehicle;
use crate::summary::{self, Reference};

const FAMILY: &str = "sans-serif";
/// Width of the picture and height of one row of panels, pixels.
const WIDTH: u32 = 1800;
const ROW_HEIGHT: u32 = 440;
const TITLE_HEIGHT: u32 = 50;
const COLUMNS: usize = 3;
const COLORS: [RGBColor; 4] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0x94, 0x67, 0xbd),
];
/// Standard gravity, m/s²: the rate loop's `k_T = thr_h / 9.81`.
const RATE_LOOP_GRAVITY: f64 = 9.81;

/// Register the compiled-in DejaVu Sans once per process; plotters keeps fonts in a global table.
fn ensure_font() -> Result<()> {
    static FONT: OnceLock<std::result::Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        plotters::style::register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular())
            .map_err(|_| "the compiled-in DejaVu Sans did not parse".to_string())
    })
    .clone()
    .map_err(Error::Plot)
}

/// What a plot is drawn from besides the recording.
pub struct PlotInput<'a> {
    /// The picture's title: the scenario.
    pub title: &'a str,
    /// Which aircraft: chooses pitch/roll (tail-sitter) or tilt (annular wing).
    pub airframe: Vehicle,
    /// The component with the rigid-body outputs (`position[1..3]`, `attitude[1..4]`, …).
    pub vehicle: Option<&'a str>,
    /// What the position is compared with (the tracking-error panel and the dashed lines).
    pub reference: Option<&'a Reference>,
    /// The value a parameter ran with, by `component.variable` (the limit lines); `None` when
    /// unknown, and then no line is drawn.
    pub parameter: &'a dyn Fn(&str) -> Option<f64>,
}

/// Attitude angles of a body → NED quaternion, rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyAngles {
    /// Pitch θ of the nose `x_b` above the horizon, in the body's symmetry plane, in (−π, π]:
    /// 90° in hover, 13° in level flight at 18 m/s, past 90° in inverted flight (Lu et al.
    /// Fig. 15: 90° → 146°).
    pub pitch: f64,
    /// Roll φ: the right wing `y_b` below the horizon, in [−π/2, π/2].
    pub roll: f64,
    /// Tilt of `k_B` = body z from the vertical up, in [0, π]: eq. (71) of Gill & D'Andrea
    /// (0 in the annular wing's hover, where `k_B` points up).
    pub tilt: f64,
}

/// Pitch, roll and tilt of `q` (body → NED).
///
/// Pitch and roll are the Euler angles of the sequence yaw ψ about down, roll φ about the
/// rotated north, pitch θ about the body `y_b`, `R = R_z(ψ) R_x(φ) R_y(θ)`, whose bottom row is
/// `(−cos φ sin θ, sin φ, cos φ cos θ)`: singular only with the wing vertical (φ = ±90°), never
/// in hover, where the usual yaw-pitch-roll sequence is singular (θ = 90°) and its roll and
/// yaw jump.
pub fn body_angles(q: &UnitQuaternion<f64>) -> BodyAngles {
    let down = q.inverse() * Vector3::z(); // the down components of x_b, y_b, z_b
    BodyAngles {
        pitch: (-down.x).atan2(down.z),
        roll: down.y.clamp(-1.0, 1.0).asin(),
        tilt: (-down.z).clamp(-1.0, 1.0).acos(),
    }
}

/// Remove the 360° jumps of an angle series (degrees) where it wraps at ±180°, so that a
/// loop reads as a continuous pitch.
pub fn unwrap_degrees(angles: &mut [f64]) {
    let mut offset = 0.0;
    let mut prev: Option<f64> = None;
    for a in angles.iter_mut() {
        if !a.is_finite() {
            continue;
        }
        if let Some(p) = prev {
            let jump = *a + offset - p;
            offset -= 360.0 * (jump / 360.0).round();
        }
        *a += offset;
        prev = Some(*a);
    }
}

/// `RMS …, max …` of a position error, in cm below 1 m of maximum error and in m above.
pub fn error_label(rms_m: f64, max_m: f64) -> String {
    let (scale, unit) = error_unit(max_m);
    format!(
        "RMS {:.2} {unit}, max {:.2} {unit}",
        rms_m * scale,
        max_m * scale
    )
}

fn error_unit(max_m: f64) -> (f64, &'static str) {
    if max_m < 1.0 {
        (100.0, "cm")
    } else {
        (1.0, "m")
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Style {
    Flown,
    Reference,
    Command,
    Limit,
}

/// One line of a panel.
struct Line {
    label: String,
    points: Vec<(f64, f64)>,
    color: RGBColor,
    style: Style,
}

struct Panel {
    title: String,
    y_label: String,
    lines: Vec<Line>,
}

/// The 3-D path, NED, m.
struct PathPanel {
    flown: Vec<Vector3<f64>>,
    reference: Option<Vec<Vector3<f64>>>,
}

enum Figure {
    Series(Panel),
    Path(PathPanel),
}

/// A darker shade of `c`: the reference line of the flown line drawn in `c`.
fn shade(c: RGBColor) -> RGBColor {
    let d = |x: u8| (f64::from(x) * 0.55) as u8;
    RGBColor(d(c.0), d(c.1), d(c.2))
}

impl Panel {
    fn new(title: impl Into<String>, y_label: &str) -> Self {
        Panel {
            title: title.into(),
            y_label: y_label.to_owned(),
            lines: Vec::new(),
        }
    }

    fn push(&mut self, label: impl Into<String>, t: &[f64], y: &[f64], i: usize, style: Style) {
        let base = COLORS[i % COLORS.len()];
        let color = match style {
            Style::Reference => shade(base),
            Style::Limit => BLACK,
            Style::Flown | Style::Command => base,
        };
        self.lines.push(Line {
            label: label.into(),
            points: t.iter().copied().zip(y.iter().copied()).collect(),
            color,
            style,
        });
    }

    /// Horizontal lines at `values` over the time axis `t`, one legend entry.
    fn limits(&mut self, label: &str, t: &[f64], values: &[f64]) {
        let (Some(&t0), Some(&t1)) = (t.first(), t.last()) else {
            return;
        };
        for (k, &v) in values.iter().enumerate() {
            self.lines.push(Line {
                label: if k == 0 {
                    label.to_owned()
                } else {
                    String::new()
                },
                points: vec![(t0, v), (t1, v)],
                color: BLACK,
                style: Style::Limit,
            });
        }
    }

    fn has_data(&self) -> bool {
        self.lines.iter().any(|l| l.style != Style::Limit)
    }
}

/// The recording and what is known about it, with column look-ups.
struct Signals<'a> {
    rec: &'a Recording,
    t: &'a [f64],
    input: &'a PlotInput<'a>,
    /// The component whose `*_ref` outputs are the reference (flatness, trajectory).
    source: Option<&'a str>,
}

impl<'a> Signals<'a> {
    fn col(&self, name: &str) -> Option<Vec<f64>> {
        self.rec.column(name)
    }

    /// The full name of the first column ending in `.{variable}`, the reference source's first.
    fn find(&self, variable: &str) -> Option<String> {
        let suffix = format!(".{variable}");
        if let Some(s) = self.source {
            let name = format!("{s}{suffix}");
            if self.rec.column_index(&name).is_some() {
                return Some(name);
            }
        }
        self.rec
            .names()
            .iter()
            .find(|n| n.ends_with(&suffix))
            .cloned()
    }

    /// The columns `base[1]..base[n]` (`base` a full name without the index).
    fn vector(&self, base: &str, n: usize) -> Option<Vec<Vec<f64>>> {
        (1..=n).map(|i| self.col(&format!("{base}[{i}]"))).collect()
    }

    /// `base[1..3]` rows as vectors.
    fn vectors(&self, base: &str) -> Option<Vec<Vector3<f64>>> {
        let c = self.vector(base, 3)?;
        Some(
            (0..self.t.len())
                .map(|r| Vector3::new(c[0][r], c[1][r], c[2][r]))
                .collect(),
        )
    }

    fn quaternions(&self, base: &str) -> Option<Vec<UnitQuaternion<f64>>> {
        let c = self.vector(base, 4)?;
        Some(
            (0..self.t.len())
                .map(|r| summary::quaternion(c[0][r], c[1][r], c[2][r], c[3][r]))
                .collect(),
        )
    }

    /// The base name (`component.variable`) of the first vector column ending in `.{variable}[1]`.
    fn find_vector(&self, variable: &str) -> Option<String> {
        self.find(&format!("{variable}[1]"))
            .map(|n| n[..n.len() - 3].to_owned())
    }

    fn component_of(name: &str) -> &str {
        name.split_once('.').map_or(name, |(c, _)| c)
    }

    fn parameter(&self, name: &str) -> Option<f64> {
        (self.input.parameter)(name).filter(|x| x.is_finite())
    }
}

/// Draw the plot of `rec` into `path`.
pub fn plot(rec: &Recording, path: &Path, input: &PlotInput) -> Result<()> {
    ensure_font()?;
    let source = input.reference.and_then(|r| match &r.path {
        summary::ReferencePath::Recorded { source } => Some(source.as_str()),
        summary::ReferencePath::Line { .. } => None,
    });
    let s = Signals {
        rec,
        t: rec.time(),
        input,
        source,
    };
    let mut figures = Vec::new();
    if input.vehicle.is_some() {
        let reference = input.reference.and_then(|r| r.samples(rec));
        if let Some(flown) = input
            .vehicle
            .and_then(|v| s.vectors(&format!("{v}.position")))
        {
            figures.push(Figure::Path(PathPanel {
                flown,
                reference: reference.as_ref().map(|(p, _)| p.clone()),
            }));
        }
        let error = input.reference.and_then(|r| error_panel(&s, r));
        let have_error = error.is_some();
        figures.extend(error.map(Figure::Series));
        if !have_error {
            figures.extend(position_panel(&s).map(Figure::Series));
        }
        let attitude_ref = reference.and_then(|(_, q)| q);
        let series = [
            attitude_panel(&s, attitude_ref),
            aero_angle_panel(&s),
            speed_panel(&s),
            rates_panel(&s),
            thrust_panel(&s),
            motor_panel(&s),
            velocity_panel(&s),
        ];
        figures.extend(series.into_iter().flatten().map(Figure::Series));
    }
    if figures.is_empty() {
        figures.extend(fallback_panels(&s).into_iter().map(Figure::Series));
    }
    draw(path, input.title, &figures, rec.time()).map_err(Error::Plot)
}

/// One panel of a comparison figure: lines (label, points (x, y)) on a shared x axis.
pub struct ComparisonPanel {
    pub title: String,
    pub y_label: String,
    pub lines: Vec<(String, Vec<(f64, f64)>)>,
}

/// Draw comparison panels (one line per flight, each flight in the same colour in every
/// panel) into `path`; the x axis spans every point.
pub fn comparison_plot(path: &Path, title: &str, panels: &[ComparisonPanel]) -> Result<()> {
    ensure_font()?;
    let figures: Vec<Figure> = panels
        .iter()
        .map(|p| {
            let mut panel = Panel::new(p.title.clone(), &p.y_label);
            for (i, (label, points)) in p.lines.iter().enumerate() {
                panel.lines.push(Line {
                    label: label.clone(),
                    points: points.clone(),
                    color: COLORS[i % COLORS.len()],
                    style: Style::Flown,
                });
            }
            Figure::Series(panel)
        })
        .collect();
    let xs = panels
        .iter()
        .flat_map(|p| {
            p.lines
                .iter()
                .flat_map(|(_, pts)| pts.iter().map(|(x, _)| *x))
        })
        .filter(|x| x.is_finite());
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let span = if lo < hi { vec![lo, hi] } else { vec![] };
    draw(path, title, &figures, &span).map_err(Error::Plot)
}

/// The tracking error `p − p_ref`: norm and components, RMS and maximum in the caption.
fn error_panel(s: &Signals, reference: &Reference) -> Option<Panel> {
    let errors = summary::position_errors(s.rec, reference)?;
    let (rms, max) = summary::rms_and_max(&errors);
    let (scale, unit) = error_unit(max);
    let mut p = Panel::new(
        format!("Tracking error ‖p − p_ref‖: {}", error_label(rms, max)),
        &format!("position error [{unit}]"),
    );
    let norm: Vec<f64> = errors.iter().map(|e| e.norm() * scale).collect();
    for (i, axis) in ["north", "east", "down"].iter().enumerate() {
        let y: Vec<f64> = errors.iter().map(|e| e[i] * scale).collect();
        p.push(*axis, s.t, &y, i, Style::Flown);
    }
    p.lines.push(Line {
        label: "‖p − p_ref‖".into(),
        points: s.t.iter().copied().zip(norm).collect(),
        color: BLACK,
        style: Style::Flown,
    });
    Some(p)
}

/// Absolute position, for a run without a reference.
fn position_panel(s: &Signals) -> Option<Panel> {
    let v = s.input.vehicle?;
    let c = s.vector(&format!("{v}.position"), 3)?;
    let mut p = Panel::new("Position (NED)", "position [m]");
    for (i, axis) in ["north", "east", "down"].iter().enumerate() {
        p.push(*axis, s.t, &c[i], i, Style::Flown);
    }
    Some(p)
}

/// Which angle of [`BodyAngles`].
type Pick = fn(&BodyAngles) -> f64;

/// Degrees of one angle of [`body_angles`] over a quaternion series, unwrapped.
fn angle_series(q: &[UnitQuaternion<f64>], pick: Pick) -> Vec<f64> {
    let mut a: Vec<f64> = q
        .iter()
        .map(|q| pick(&body_angles(q)).to_degrees())
        .collect();
    unwrap_degrees(&mut a);
    a
}

/// Tail-sitter: pitch and roll against the reference attitude; annular wing: tilt (71)
/// against the reference and the commanded attitude.
fn attitude_panel(s: &Signals, reference: Option<Vec<UnitQuaternion<f64>>>) -> Option<Panel> {
    let q = s.quaternions(&format!("{}.attitude", s.input.vehicle?))?;
    let reference = reference.or_else(|| s.quaternions(&s.find_vector("attitude_ref")?));
    let mut p;
    match s.input.airframe {
        Vehicle::Tailsitter => {
            p = Panel::new("Attitude: pitch θ of the nose, roll φ", "angle [deg]");
            let angles: [(&str, Pick); 2] = [("pitch θ", |a| a.pitch), ("roll φ", |a| a.roll)];
            for (i, (name, pick)) in angles.into_iter().enumerate() {
                p.push(name, s.t, &angle_series(&q, pick), i, Style::Flown);
                if let Some(r) = &reference {
                    p.push(
                        format!("{name} ref"),
                        s.t,
                        &angle_series(r, pick),
                        i,
                        Style::Reference,
                    );
                }
            }
        }
        Vehicle::AnnularWing => {
            p = Panel::new("Tilt of k_B from vertical, eq. (71)", "tilt [deg]");
            let tilt = |a: &BodyAngles| a.tilt;
            p.push("tilt", s.t, &angle_series(&q, tilt), 0, Style::Flown);
            if let Some(r) = &reference {
                p.push("tilt ref", s.t, &angle_series(r, tilt), 0, Style::Reference);
            }
            if let Some(c) = s
                .find_vector("attitude_cmd")
                .and_then(|b| s.quaternions(&b))
            {
                p.push("tilt cmd", s.t, &angle_series(&c, tilt), 1, Style::Command);
            }
        }
    }
    Some(p)
}

/// The component that computes the aerodynamic angles (`aero`, `wing`).
fn aero_component(s: &Signals) -> Option<String> {
    s.rec
        .names()
        .iter()
        .find_map(|n| n.strip_suffix(".angle_of_attack"))
        .map(str::to_owned)
}

fn degrees(x: Vec<f64>) -> Vec<f64> {
    x.into_iter().map(f64::to_degrees).collect()
}

/// Airspeed below which the aerodynamic angles are not drawn, m/s: they are the direction of
/// a vanishing relative wind there, and jump (Lu et al. Figs. 15, 19 show them from 2 m/s).
pub const AERO_ANGLE_MIN_AIRSPEED: f64 = 2.0;

/// Angle of attack against the flatness transform's (or the commanded) angle of attack, and
/// sideslip against coordinated flight, in degrees where the airspeed is at least
/// [`AERO_ANGLE_MIN_AIRSPEED`].
fn aero_angle_panel(s: &Signals) -> Option<Panel> {
    let aero = aero_component(s)?;
    let airspeed = s.col(&format!("{aero}.airspeed"));
    let shown = |x: Vec<f64>| -> Vec<f64> {
        x.iter()
            .enumerate()
            .map(|(k, a)| match &airspeed {
                // Not shown below the threshold, nor where the airspeed is unknown (NaN).
                Some(v) if v[k].is_nan() || v[k] < AERO_ANGLE_MIN_AIRSPEED => f64::NAN,
                _ => a.to_degrees(),
            })
            .collect()
    };
    let title = format!("Aerodynamic angles (airspeed ≥ {AERO_ANGLE_MIN_AIRSPEED} m/s)");
    let mut p = Panel::new(title, "angle [deg]");
    let alpha = s.col(&format!("{aero}.angle_of_attack"))?;
    p.push("angle of attack α", s.t, &shown(alpha), 0, Style::Flown);
    let alpha_ref = s.find("angle_of_attack_ref").and_then(|n| s.col(&n));
    if let Some(r) = &alpha_ref {
        p.push("α ref", s.t, &shown(r.clone()), 0, Style::Reference);
    } else if let Some(c) = s.find("angle_of_attack_cmd").and_then(|n| s.col(&n)) {
        p.push("α cmd", s.t, &shown(c), 0, Style::Command);
    }
    if let Some(beta) = s.col(&format!("{aero}.sideslip")) {
        p.push("sideslip β", s.t, &shown(beta), 1, Style::Flown);
        if alpha_ref.is_some() {
            let zero = shown(vec![0.0; s.t.len()]);
            p.push("β ref (coordinated)", s.t, &zero, 1, Style::Reference);
        }
    }
    Some(p)
}

/// Ground speed and airspeed against their references.
fn speed_panel(s: &Signals) -> Option<Panel> {
    let v = s.vectors(&format!("{}.velocity", s.input.vehicle?))?;
    let mut p = Panel::new("Speed", "speed [m/s]");
    let norm = |v: Vec<Vector3<f64>>| v.iter().map(|v| v.norm()).collect::<Vec<_>>();
    p.push("speed ‖v‖", s.t, &norm(v), 0, Style::Flown);
    if let Some(r) = s.find_vector("velocity_ref").and_then(|b| s.vectors(&b)) {
        p.push("speed ref", s.t, &norm(r), 0, Style::Reference);
    }
    if let Some(aero) = aero_component(s)
        && let Some(a) = s.col(&format!("{aero}.airspeed"))
    {
        p.push("airspeed", s.t, &a, 1, Style::Flown);
        if let Some(r) = s.find("airspeed_ref").and_then(|n| s.col(&n)) {
            p.push("airspeed ref", s.t, &r, 1, Style::Reference);
        }
    }
    Some(p)
}

/// Body rates against the reference body rates.
fn rates_panel(s: &Signals) -> Option<Panel> {
    let w = s.vector(&format!("{}.angular_velocity", s.input.vehicle?), 3)?;
    let reference = s
        .find_vector("angular_velocity_ref")
        .and_then(|b| s.vector(&b, 3));
    let mut p = Panel::new("Body rates", "angular velocity [deg/s]");
    for (i, axis) in ["p (x_b)", "q (y_b)", "r (z_b)"].iter().enumerate() {
        p.push(*axis, s.t, &degrees(w[i].clone()), i, Style::Flown);
        if let Some(r) = &reference {
            p.push(
                format!("{} ref", &axis[..1]),
                s.t,
                &degrees(r[i].clone()),
                i,
                Style::Reference,
            );
        }
    }
    Some(p)
}

/// Tail-sitter: thrust acceleration a_T (MPC command, flatness reference, delivered T/m) with
/// the MPC's bounds and the rate loop's full throttle; annular wing: collective thrust
/// (command, delivered) with 0 and `max_thrust`.
fn thrust_panel(s: &Signals) -> Option<Panel> {
    if let Some(cmd) = s.find("thrust_cmd") {
        return annular_thrust_panel(s, &cmd);
    }
    let cmd = s.find("thrust_accel_cmd");
    let reference = s.find("thrust_accel_ref");
    if cmd.is_none() && reference.is_none() {
        return None;
    }
    let mut p = Panel::new("Thrust acceleration a_T", "a_T [m/s²]");
    if let Some(c) = &cmd {
        let label = format!("a_T cmd ({})", Signals::component_of(c));
        p.push(label, s.t, &s.col(c)?, 0, Style::Command);
    }
    if let Some(r) = reference.and_then(|n| s.col(&n)) {
        p.push("a_T ref", s.t, &r, 0, Style::Reference);
    }
    let mass = s
        .input
        .vehicle
        .and_then(|v| s.parameter(&format!("{v}.mass")));
    if let (Some(thrust), Some(m)) = (s.find("thrust").and_then(|n| s.col(&n)), mass) {
        let a: Vec<f64> = thrust.iter().map(|t| t / m).collect();
        p.push("T/m delivered", s.t, &a, 1, Style::Flown);
    }
    if let Some(c) = &cmd {
        let mpc = Signals::component_of(c);
        let bounds: Vec<f64> = ["thrust_accel_min", "thrust_accel_max"]
            .iter()
            .filter_map(|b| s.parameter(&format!("{mpc}.{b}")))
            .collect();
        p.limits(&format!("{mpc} a_T bounds"), s.t, &bounds);
        let full = s
            .find("motor_command[1]")
            .and_then(|m| s.parameter(&format!("{}.hover_throttle", Signals::component_of(&m))))
            .filter(|&h| h > 0.0)
            .map(|h| RATE_LOOP_GRAVITY / h)
            .filter(|f| bounds.iter().all(|b| (b - f).abs() > 1e-9 * f));
        if let Some(f) = full {
            p.limits("full throttle", s.t, &[f]);
        }
    }
    Some(p)
}

fn annular_thrust_panel(s: &Signals, cmd: &str) -> Option<Panel> {
    let mut p = Panel::new("Collective thrust", "thrust [N]");
    p.push("thrust cmd", s.t, &s.col(cmd)?, 0, Style::Command);
    let rotors: Option<Vec<Vec<f64>>> = (1..=4)
        .map(|i| s.find(&format!("thrust[{i}]")).and_then(|n| s.col(&n)))
        .collect();
    if let Some(r) = rotors {
        let total: Vec<f64> = (0..s.t.len())
            .map(|k| r.iter().map(|c| c[k]).sum())
            .collect();
        p.push("thrust delivered", s.t, &total, 1, Style::Flown);
    }
    let component = Signals::component_of(cmd);
    let mut limits = vec![0.0];
    limits.extend(s.parameter(&format!("{component}.max_thrust")));
    p.limits("limits", s.t, &limits);
    Some(p)
}

/// Motor commands with their range: `motor_command` in [0, 1] (tail-sitter rate loop) or
/// `motor_voltage` in [0, supply_voltage] (annular motor controllers); the title says how
/// often the controller reported saturation.
fn motor_panel(s: &Signals) -> Option<Panel> {
    let (base, unit, upper) = if let Some(b) = s.find_vector("motor_command") {
        (b, "motor command [-]", Some(1.0))
    } else {
        let b = s.find_vector("motor_voltage")?;
        let supply = s.parameter(&format!("{}.supply_voltage", Signals::component_of(&b)));
        (b, "motor voltage [V]", supply)
    };
    let c = s.vector(&base, 4)?;
    let component = Signals::component_of(&base);
    let mut title = format!("Motor commands ({component})");
    if let Some(sat) = s.col(&format!("{component}.saturated")) {
        let share = sat.iter().filter(|&&x| x != 0.0).count() as f64 / sat.len().max(1) as f64;
        title.push_str(&format!(": saturated {:.1} % of samples", 100.0 * share));
    }
    let mut p = Panel::new(title, unit);
    for (i, m) in c.iter().enumerate() {
        p.push(format!("motor {}", i + 1), s.t, m, i, Style::Command);
    }
    let mut limits = vec![0.0];
    limits.extend(upper);
    p.limits("limits", s.t, &limits);
    Some(p)
}

/// Velocity (NED) against the reference velocity.
fn velocity_panel(s: &Signals) -> Option<Panel> {
    let v = s.vector(&format!("{}.velocity", s.input.vehicle?), 3)?;
    let reference = s.find_vector("velocity_ref").and_then(|b| s.vector(&b, 3));
    let mut p = Panel::new("Velocity (NED)", "velocity [m/s]");
    for (i, axis) in ["north", "east", "down"].iter().enumerate() {
        p.push(*axis, s.t, &v[i], i, Style::Flown);
        if let Some(r) = &reference {
            p.push(format!("{axis} ref"), s.t, &r[i], i, Style::Reference);
        }
    }
    Some(p)
}

/// No recognizable vehicle: the first few signals, so that the file is still useful.
fn fallback_panels(s: &Signals) -> Vec<Panel> {
    let mut panels = Vec::new();
    for name in s.rec.names().iter().take(6) {
        if let Some(y) = s.col(name) {
            let mut p = Panel::new(name.clone(), "value [SI]");
            p.push(name.clone(), s.t, &y, 0, Style::Flown);
            panels.push(p);
        }
    }
    panels
}

type DrawResult = std::result::Result<(), String>;

fn text<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn draw(path: &Path, title: &str, figures: &[Figure], t: &[f64]) -> DrawResult {
    let rows = figures.len().div_ceil(COLUMNS).max(1);
    let size = (WIDTH, TITLE_HEIGHT + ROW_HEIGHT * rows as u32);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(text)?;
    let root = root
        .titled(title, (FAMILY, 28).into_font().color(&BLACK))
        .map_err(text)?;
    let areas = root.split_evenly((rows, COLUMNS));
    let (t0, t1) = match (t.first(), t.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        (Some(&a), _) => (a, a + 1.0),
        _ => (0.0, 1.0),
    };
    for (figure, area) in figures.iter().zip(areas.iter()) {
        match figure {
            Figure::Series(p) if p.has_data() => draw_series(area, p, (t0, t1))?,
            Figure::Series(_) => {}
            Figure::Path(p) => draw_path(area, p)?,
        }
    }
    root.present().map_err(text)
}

/// The y range of a panel: every finite value (limits included), a little margin, and a
/// readable span for a flat signal.
fn y_range(panel: &Panel) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(_, y) in panel.lines.iter().flat_map(|l| &l.points) {
        if y.is_finite() {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 1.0);
    }
    let half = ((hi - lo) / 2.0)
        .max(1e-3)
        .max(1e-3 * lo.abs().max(hi.abs()));
    let mid = (hi + lo) / 2.0;
    (mid - 1.08 * half, mid + 1.08 * half)
}

/// The contiguous finite stretches of a line: a gap (NaN, an angle not shown) breaks it.
pub fn finite_runs(points: &[(f64, f64)]) -> Vec<&[(f64, f64)]> {
    points
        .split(|(t, y)| !(t.is_finite() && y.is_finite()))
        .filter(|r| !r.is_empty())
        .collect()
}

/// Draw one line, labelled once; returns whether it was (a line without a finite point is
/// not). Lines 2 px wide are drawn as two 1-px passes a pixel apart: plotters fills a wide
/// path as one polygon, which a hairpin in the data (an angle jumping at low airspeed) turns
/// into a spike across the picture.
fn draw_line<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    l: &Line,
    pixel: (f64, f64),
) -> std::result::Result<bool, String> {
    let wide = matches!(l.style, Style::Flown | Style::Reference);
    let style = l.color.stroke_width(1);
    let passes: &[(f64, f64)] = if wide {
        &[(0.0, 0.0), (0.0, 1.0)]
    } else {
        &[(0.0, 0.0)]
    };
    let mut labelled = l.label.is_empty();
    for run in finite_runs(&l.points) {
        for &(dx, dy) in passes {
            let points = run
                .iter()
                .map(move |&(t, y)| (t + dx * pixel.0, y + dy * pixel.1));
            let anno = if l.style == Style::Reference {
                chart.draw_series(DashedLineSeries::new(points, 7, 5, style))
            } else {
                chart.draw_series(LineSeries::new(points, style))
            }
            .map_err(text)?;
            if !labelled {
                let (kind, mark) = (l.style, l.color.stroke_width(if wide { 2 } else { 1 }));
                anno.label(l.label.as_str())
                    .legend(move |c| legend_mark(c, kind, mark));
                labelled = true;
            }
        }
    }
    Ok(labelled && !l.label.is_empty())
}

/// The legend swatch of a line style, relative to its anchor: three segments, joined for a
/// solid line, apart for a dashed one.
fn swatch(style: Style) -> [Vec<(i32, i32)>; 3] {
    let segments: [(i32, i32); 3] = match style {
        Style::Reference => [(0, 5), (8, 13), (16, 20)],
        Style::Flown | Style::Command | Style::Limit => [(0, 7), (7, 14), (14, 20)],
    };
    segments.map(|(a, b)| vec![(a, 0), (b, 0)])
}

/// A legend entry drawn at `c` in `style`.
fn legend_mark<'b, DB: DrawingBackend + 'b>(
    c: (i32, i32),
    kind: Style,
    style: ShapeStyle,
) -> impl IntoDynElement<'b, DB, (i32, i32)> {
    let [a, b, d] = swatch(kind);
    EmptyElement::at(c)
        + PathElement::new(a, style)
        + PathElement::new(b, style)
        + PathElement::new(d, style)
}

fn draw_series<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    (t0, t1): (f64, f64),
) -> DrawResult {
    let (lo, hi) = y_range(panel);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FAMILY, 17))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(text)?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc(panel.y_label.as_str())
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 15))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(text)?;
    // One pixel in data units, for the second pass of a 2-px line.
    let (w, h) = chart.plotting_area().dim_in_pixel();
    let pixel = (
        (t1 - t0) / f64::from(w.max(1)),
        (hi - lo) / f64::from(h.max(1)),
    );
    let mut labelled = false;
    for l in &panel.lines {
        labelled |= draw_line(&mut chart, l, pixel)?;
    }
    if !labelled {
        return Ok(());
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FAMILY, 12))
        .background_style(WHITE.mix(0.8))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(text)?;
    Ok(())
}

/// Equal-scale axis ranges around `points` (north, east, altitude): the path's shape is not
/// distorted, and a straight line stays straight.
fn cube(points: &[Vector3<f64>]) -> [(f64, f64); 3] {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in points.iter().filter(|p| p.iter().all(|x| x.is_finite())) {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    if !lo.x.is_finite() {
        return [(-1.0, 1.0); 3];
    }
    let half = ((hi - lo).max() / 2.0).max(0.5) * 1.05;
    let mid = (hi + lo) / 2.0;
    [0, 1, 2].map(|i| (mid[i] - half, mid[i] + half))
}

/// North, east, altitude of a NED position: the plotting frame, altitude up.
fn nea(p: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(p.x, p.y, -p.z)
}

fn draw_path<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &PathPanel) -> DrawResult {
    let flown: Vec<Vector3<f64>> = panel.flown.iter().map(nea).collect();
    let reference: Option<Vec<Vector3<f64>>> = panel
        .reference
        .as_ref()
        .map(|r| r.iter().map(nea).collect());
    let all: Vec<Vector3<f64>> = flown
        .iter()
        .chain(reference.iter().flatten())
        .copied()
        .collect();
    let [n, e, h] = cube(&all);
    // plotters' 3-D y axis is up: (north, altitude, east) keeps north-east-up right-handed.
    let mut chart = ChartBuilder::on(area)
        .caption("Path (north, east, altitude up)", (FAMILY, 17))
        .margin(10)
        .build_cartesian_3d(n.0..n.1, h.0..h.1, e.0..e.1)
        .map_err(text)?;
    chart.with_projection(|mut pb| {
        pb.yaw = 0.6;
        pb.pitch = 0.35;
        pb.scale = 0.85;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .label_style((FAMILY, 11))
        .light_grid_style(RGBColor(230, 230, 230))
        .max_light_lines(2)
        .draw()
        .map_err(text)?;
    draw_path_lines(&mut chart, &flown, reference.as_deref(), h.0)?;
    let font = (FAMILY, 13).into_font().color(&BLACK);
    // Axis names beside the edges plotters labels (north along the front, east along the
    // right, altitude up the front-left), outside the tick labels.
    let (mid, out) = (|r: (f64, f64)| (r.0 + r.1) / 2.0, 0.3 * (n.1 - n.0));
    let names = [
        ("north [m]", (mid(n), h.0, e.1 + out)),
        ("east [m]", (n.1 + out, h.0, mid(e))),
        ("altitude [m]", (n.0, h.1 + 0.1 * out, e.1)),
    ];
    chart
        .draw_series(names.map(|(s, p)| Text::new(s, p, font.clone())))
        .map_err(text)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FAMILY, 12))
        .background_style(WHITE.mix(0.8))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(text)?;
    Ok(())
}

/// The reference (dashed), the flown path with its shadow at altitude `floor_h`, and the
/// start, in north-east-altitude coordinates.
fn draw_path_lines<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>,
    flown: &[Vector3<f64>],
    reference: Option<&[Vector3<f64>]>,
    floor_h: f64,
) -> DrawResult {
    let at = |p: &Vector3<f64>| (p.x, p.z, p.y);
    let finite = |p: &&Vector3<f64>| p.iter().all(|x| x.is_finite());
    if let Some(r) = reference {
        let style = shade(COLORS[0]).stroke_width(2);
        chart
            .draw_series(DashedLineSeries::new(
                r.iter().filter(finite).map(at),
                7,
                5,
                style,
            ))
            .map_err(text)?
            .label("reference")
            .legend(move |c| legend_mark(c, Style::Reference, style));
    }
    // The flown path's shadow on the floor of the box: where it is over the ground.
    let floor = |p: &Vector3<f64>| (p.x, floor_h, p.y);
    chart
        .draw_series(LineSeries::new(
            flown.iter().filter(finite).map(floor),
            RGBColor(170, 170, 170).stroke_width(1),
        ))
        .map_err(text)?;
    let style = COLORS[1].stroke_width(2);
    chart
        .draw_series(LineSeries::new(flown.iter().filter(finite).map(at), style))
        .map_err(text)?
        .label("flown")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    if let Some(start) = flown.iter().find(|p| finite(p)) {
        chart
            .draw_series([Circle::new(at(start), 4, BLACK.filled())])
            .map_err(text)?
            .label("start")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, BLACK.filled()));
    }
    Ok(())
}
