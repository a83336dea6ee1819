//! The operating point of a linearization (`--at`): start values from a file, or a trim of
//! the vehicle computed by the library.
//!
//! A point file is a JSON object or a TOML table of start values by name, `component.variable`
//! for a system and the bare variable name for one FMU:
//!
//! ```toml
//! "dynamics.velocity[1]" = 18.0
//! "dynamics.attitude" = [0.994, 0.0, 0.113, 0.0]   # an array sets attitude[1..4]
//! ```
//!
//! Nested tables are joined with dots (`[dynamics]` then `"velocity[1]" = 18.0` is the same
//! name). The values are applied in name order as start values before initialization, after
//! the SSD bindings and before `--set`, exactly as `vtol run` applies start values
//! (ARCHITECTURE.md §6.2).
//!
//! A named point is a trim:
//! - `hover`, `level:<airspeed m/s>`: the tail-sitter's hover and wings-level flight at that
//!   airspeed (Lu et al. 2023 §4.2, [`vtol_models::trim`]) with the Hong Hu aerodynamics
//!   ([`TailsitterAero::honghu`]): the dynamics' velocity and attitude, and its `thrust` and
//!   `torque` inputs (with `aero_force`/`aero_moment` too, which a system's connections then
//!   overwrite by the aero unit's own values at the same state);
//! - `annular-hover`: the annular-wing quadrotor hovering in calm air (Gill & D'Andrea 2020):
//!   `k_B` up, four rotors at the speed whose thrust `4 k_{T,0} Ω²` carries the weight
//!   ([`vtol_controllers::annular::cascade::hover_state`]), the voltage that holds that speed
//!   (eq. (9) in equilibrium) and the rotor drag torque, the body force `m g` along `k_B`.
//!
//! Mass and gravity of a trim are those the run will use: `--set` or the point file, else the
//! SSD binding, else the FMU's start value, else the vehicle's library value.

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use vtol_models::tailsitter_aero::TailsitterAero;

use crate::error::{Error, Result};
use crate::scenario::quaternion_wxyz;
use crate::value::Value;

/// What `--at` names.
#[derive(Debug, Clone, PartialEq)]
pub enum OperatingPoint {
    /// The start values of the FMU or system as they are.
    Defaults,
    /// Start values from a JSON or TOML file.
    File(PathBuf),
    /// A trim computed from the library.
    Named(NamedPoint),
}

/// The trims `--at` can name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NamedPoint {
    /// Tail-sitter hover, nose up.
    Hover,
    /// Tail-sitter wings-level flight at this airspeed, m/s.
    Level(f64),
    /// Annular-wing hover.
    AnnularHover,
}

impl NamedPoint {
    /// The model name of the dynamics unit this trim is for.
    pub fn dynamics_model(self) -> &'static str {
        match self {
            NamedPoint::Hover | NamedPoint::Level(_) => "tailsitter_dynamics",
            NamedPoint::AnnularHover => "annular_dynamics",
        }
    }
}

impl std::fmt::Display for NamedPoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NamedPoint::Hover => f.write_str("hover"),
            NamedPoint::Level(v) => write!(f, "level:{v}"),
            NamedPoint::AnnularHover => f.write_str("annular-hover"),
        }
    }
}

/// Parse `--at`: `hover`, `level:<m/s>`, `annular-hover`, or a `.json`/`.toml` file.
pub fn parse_at(text: &str) -> Result<OperatingPoint> {
    let t = text.trim();
    match t {
        "hover" => return Ok(OperatingPoint::Named(NamedPoint::Hover)),
        "annular-hover" | "annular_hover" => {
            return Ok(OperatingPoint::Named(NamedPoint::AnnularHover));
        }
        _ => {}
    }
    if let Some(speed) = t.strip_prefix("level:") {
        let v: f64 = speed
            .trim()
            .parse()
            .map_err(|_| Error::Config(format!("--at {t}: '{speed}' is not an airspeed in m/s")))?;
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::Config(format!(
                "--at {t}: the airspeed must be finite and > 0 m/s"
            )));
        }
        return Ok(OperatingPoint::Named(NamedPoint::Level(v)));
    }
    let ext = Path::new(t)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("json") | Some("toml") => Ok(OperatingPoint::File(PathBuf::from(t))),
        _ => Err(Error::Config(format!(
            "--at '{t}': expected hover, level:<airspeed m/s>, annular-hover, or a .json or \
             .toml file of start values"
        ))),
    }
}

/// Read a point file (format by extension).
pub fn read_point_file(path: &Path) -> Result<Vec<(String, Value)>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let json = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    parse_point(&text, json, path)
}

/// Parse the text of a point file, JSON when `json`, else TOML; `path` names it in errors.
pub fn parse_point(text: &str, json: bool, path: &Path) -> Result<Vec<(String, Value)>> {
    let bad = |m: String| Error::Config(format!("operating point {}: {m}", path.display()));
    let root: serde_json::Value = if json {
        serde_json::from_str(text).map_err(|e| bad(format!("not valid JSON: {e}")))?
    } else {
        let table: toml::Table = toml::from_str(text).map_err(|e| bad(format!("{e}")))?;
        serde_json::to_value(table).map_err(|e| bad(format!("{e}")))?
    };
    let serde_json::Value::Object(map) = root else {
        return Err(bad("expected an object of start values by name".into()));
    };
    let mut out = Vec::new();
    flatten("", &map, &mut out).map_err(bad)?;
    if out.is_empty() {
        return Err(bad("no start values".into()));
    }
    Ok(out)
}

fn flatten(
    prefix: &str,
    map: &serde_json::Map<String, serde_json::Value>,
    out: &mut Vec<(String, Value)>,
) -> std::result::Result<(), String> {
    for (key, value) in map {
        if key.trim().is_empty() {
            return Err(format!("empty name under '{prefix}'"));
        }
        let name = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            serde_json::Value::Object(inner) => flatten(&name, inner, out)?,
            serde_json::Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let element = format!("{name}[{}]", i + 1);
                    out.push((element.clone(), scalar(&element, item)?));
                }
            }
            other => out.push((name.clone(), scalar(&name, other)?)),
        }
    }
    Ok(())
}

fn scalar(name: &str, v: &serde_json::Value) -> std::result::Result<Value, String> {
    match v {
        serde_json::Value::Bool(b) => Ok(Value::Boolean(*b)),
        serde_json::Value::Number(n) => match n.as_i64() {
            Some(i) => Ok(Value::Integer(i)),
            None => match n.as_f64() {
                Some(x) if x.is_finite() => Ok(Value::Real(x)),
                _ => Err(format!("'{name}': {n} is not a finite number")),
            },
        },
        serde_json::Value::String(s) => Ok(Value::String(s.clone())),
        serde_json::Value::Null => Err(format!("'{name}': null is not a start value")),
        serde_json::Value::Array(_) | serde_json::Value::Object(_) => Err(format!(
            "'{name}': expected a number, boolean or string (arrays only one level deep)"
        )),
    }
}

/// Where a trim's mass and gravity come from: a lookup of a dynamics variable by its bare name
/// (the latest start value, binding or FMU start value), `None` when nothing gives one.
pub type Lookup<'a> = &'a dyn Fn(&str) -> Option<f64>;

/// The start values of a named trim, by the dynamics unit's bare variable names.
pub fn named_start_values(point: NamedPoint, lookup: Lookup<'_>) -> Result<Vec<(String, Value)>> {
    match point {
        NamedPoint::Hover | NamedPoint::Level(_) => tailsitter_trim(point, lookup),
        NamedPoint::AnnularHover => annular_hover(lookup),
    }
}

fn gravity(lookup: Lookup<'_>, default_down: f64) -> Vector3<f64> {
    Vector3::new(
        lookup("gravity[1]").unwrap_or(0.0),
        lookup("gravity[2]").unwrap_or(0.0),
        lookup("gravity[3]").unwrap_or(default_down),
    )
}

fn tailsitter_trim(point: NamedPoint, lookup: Lookup<'_>) -> Result<Vec<(String, Value)>> {
    use vtol_models::{honghu, trim};
    let mass = lookup("mass").unwrap_or(honghu::MASS);
    let g = gravity(lookup, honghu::GRAVITY);
    let aero = TailsitterAero::honghu();
    let t = match point {
        NamedPoint::Level(v) => trim::level_flight(&aero, mass, &g, v, 0.0)
            .map_err(|e| Error::Trim(format!("{point}: {e}")))?,
        _ => trim::hover(mass, &g, 0.0),
    };
    let loads = aero.evaluate(
        &t.velocity,
        &t.attitude,
        &Vector3::zeros(),
        &Vector3::zeros(),
    );
    let mut v = Vec::with_capacity(17);
    put(&mut v, "velocity", t.velocity.as_slice());
    put(&mut v, "attitude", &quaternion_wxyz(&t.attitude));
    put(&mut v, "angular_velocity", &[0.0; 3]);
    v.push(("thrust".into(), Value::Real(t.thrust)));
    put(&mut v, "torque", t.torque.as_slice());
    put(&mut v, "aero_force", loads.force_body.as_slice());
    put(&mut v, "aero_moment", loads.moment_body.as_slice());
    Ok(v)
}

fn annular_hover(lookup: Lookup<'_>) -> Result<Vec<(String, Value)>> {
    use vtol_models::annular::{AnnularParams, rotor_coefficients, steady_state_voltage};
    let mut p = AnnularParams::white();
    p.mass = lookup("mass").unwrap_or(p.mass);
    p.gravity = gravity(lookup, p.gravity.z);
    if !(p.mass.is_finite() && p.mass > 0.0 && p.gravity.norm() > 0.0) {
        return Err(Error::Trim(format!(
            "annular-hover: mass {} kg and gravity {:?} m/s² must be positive",
            p.mass,
            p.gravity.as_slice()
        )));
    }
    let hover = vtol_controllers::annular::cascade::hover_state(&p, Vector3::zeros(), 0.0);
    let w = hover.rotor_speed[0];
    let u = steady_state_voltage(&p, w, Vector3::zeros());
    let q = rotor_coefficients(&p, Vector3::zeros()).drag_torque(w);
    let mut v = Vec::with_capacity(32);
    put(&mut v, "velocity", &[0.0; 3]);
    put(&mut v, "attitude", &quaternion_wxyz(&hover.attitude));
    put(&mut v, "angular_velocity", &[0.0; 3]);
    put(&mut v, "rotor_speed", &[w; 4]);
    put(&mut v, "motor_voltage", &[u; 4]);
    put(&mut v, "rotor_torque", &[q; 4]);
    // k_B is up in hover: the weight is carried along +k_B.
    put(&mut v, "force", &[0.0, 0.0, p.mass * p.gravity.norm()]);
    put(&mut v, "moment", &[0.0; 3]);
    put(&mut v, "wing_force", &[0.0; 3]);
    put(&mut v, "wing_moment", &[0.0; 3]);
    Ok(v)
}

fn put(v: &mut Vec<(String, Value)>, name: &str, xs: &[f64]) {
    for (i, x) in xs.iter().enumerate() {
        v.push((format!("{name}[{}]", i + 1), Value::Real(*x)));
    }
}
