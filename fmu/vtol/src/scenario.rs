//! Scenario files (TOML): which system to fly, for how long, from which start state (the
//! reference at the start time, a trim, or the FMUs' defaults), with which start values, and
//! what reference to measure against.
//!
//! ```toml
//! name = "level_trim_18ms"
//! vehicle = "tailsitter"          # or "annular_wing"
//! profile = "ideal"               # or "nominal" (ARCHITECTURE.md §10)
//! description = "Open-loop level-flight trim at 18 m/s"
//! system = "../systems/tailsitter_plant.ssd"   # relative to this file; .ssd or .ssp
//! start_time = 0.0                # optional, else the system's DefaultExperiment
//! stop_time = 2.0                 # optional, else the system's DefaultExperiment
//! step = 0.001                    # optional, else the system's annotation or 1 ms
//! algorithm = "gauss-seidel"      # optional: "gauss-seidel" | "jacobi"
//! record_every = 1                # optional: record every N-th communication point
//! target_position_rms_m = 0.01    # optional: the position RMS that meets the target (m);
//!                                 # needs [reference]; summary.json `target_met`
//! paper_position_rms_m = 0.13     # optional: the paper's figure the report compares with (m)
//! paper_source = "Lu et al. Fig. 16"   # optional: where that figure is from
//! paper_position_max_m = 1.0      # optional: the paper's largest position error (m); target_met
//!                                 # also holds the run to it
//! paper_attitude_rms_deg = 6.4    # optional: the paper's attitude RMS (deg), likewise
//!
//! [start]                         # optional: where the plant starts; every key optional
//! from = "reference"              # "reference" | "trim" | "defaults"; unset: "trim" with a
//!                                 # [trim] table, else "reference" when the system has the
//!                                 # component `source`, else "defaults" (the FMUs' own);
//!                                 # "reference"/"defaults" and a [trim] table exclude each other
//! source = "flatness"             # the component with the *_ref outputs (default "flatness")
//! component = "dynamics"          # the plant (default "dynamics")
//! propulsion = "propulsion"       # initial_thrust = thrust_ref if its FMU declares it
//! position_offset = [0.6, 0.0, -0.8]      # m, world NED, added to position_ref
//! velocity_offset = [0.0, 0.0, 0.0]       # m/s, world NED, added to velocity_ref
//! attitude_offset_deg = [0.0, 20.0, 0.0]  # roll, pitch, yaw (deg) about the reference body
//!                                         # axes: R = R_ref·Rz(yaw)·Ry(pitch)·Rx(roll)
//! angular_velocity_offset = [0.0, 0.0, 0.0]  # rad/s, body, added to angular_velocity_ref
//!
//! [trim]                          # optional: vtol_models::trim, applied as start values
//! kind = "level"                  # "hover" | "level" | "inverted_level"
//! airspeed = 18.0                 # m/s (level kinds)
//! heading = 0.0                   # rad, from north towards east
//! altitude = 50.0                 # m above the origin: position = (0, 0, -altitude)
//! component = "dynamics"          # default "dynamics"
//!
//! [parameters]                    # start values, "component.variable" = number | bool | string
//! "wind.mean_wind[1]" = 0.0
//!
//! comparison = "Lu Fig. 17"       # optional: `vtol report` tabulates and plots the phases of
//!                                 # every scenario with the same comparison side by side
//!
//! [[phase]]                       # optional, repeatable: a stretch of the flight measured on
//! name = "forward transition"     # its own (summary.json `phases`; needs [reference])
//! from = 2.0                      # s
//! to = 8.0                        # s
//! paper_altitude_error_max_m = 0.41    # optional: the paper's figures for this phase
//! paper_altitude_error_mean_m = 0.2
//!
//! [reference]                     # optional, enables the error metrics of summary.json
//! kind = "trim"                   # "trim": p0 + v_trim·t at the trim attitude;
//!                                 # "initial": p0 + v0·t at the initial attitude;
//!                                 # "recorded": the outputs position_ref[1..3] and
//!                                 # attitude_ref[1..4] of the component `source`
//! component = "dynamics"          # default "dynamics"
//! source = "flatness"             # with kind = "recorded"
//! ```
//!
//! The trim gives the trim component `position[1..3]`, `velocity[1..3]`, `attitude[1..4]`
//! (w, x, y, z) as initial state and `thrust`, `torque[1..3]` as input start values. The mass is
//! `<component>.mass` from the command line, `[parameters]` or the system's bindings, else
//! [`vtol_models::honghu::MASS`]; gravity likewise from `gravity[1..3]`, else (0, 0, 9.81).
//!
//! The reference start reads the outputs `position_ref[1..3]`, `velocity_ref[1..3]`,
//! `attitude_ref[1..4]`, `angular_velocity_ref[1..3]` (and `thrust_ref`) of `source` at the start
//! time: that component and every component driving it through the system's connections are
//! instantiated with the run's start values (bindings, `[parameters]`, `--set`) and initialized,
//! without a step ([`crate::master::initial_outputs`]). They become the start values of
//! `component`'s `position`, `velocity`, `attitude`, `angular_velocity`, plus the offsets (which
//! need `from = "reference"`), and, only when the `propulsion` FMU declares `initial_thrust`,
//! `propulsion.initial_thrust = thrust_ref` (the rotors start at the reference thrust). The FMUs'
//! own start values are left alone: a master that ignores these start values flies from them.
//!
//! Start values are applied in the order: system bindings, start state (trim or reference),
//! `[parameters]`, `--set`, so each can override the one before.
//!
//! `profile` is a label carried to `summary.json` and the report: the scenario's own parameters
//! (wind, noise, model mismatch) are what make a run "nominal".

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::master::{Algorithm, Options, initial_outputs};
use crate::system::System;
use crate::value::{Value, split_qualified};

/// Which aircraft a scenario flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Vehicle {
    Tailsitter,
    AnnularWing,
}

impl Vehicle {
    pub fn as_str(self) -> &'static str {
        match self {
            Vehicle::Tailsitter => "tailsitter",
            Vehicle::AnnularWing => "annular_wing",
        }
    }
}

/// Disturbance profile (ARCHITECTURE.md §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Profile {
    Ideal,
    Nominal,
}

impl Profile {
    pub fn as_str(self) -> &'static str {
        match self {
            Profile::Ideal => "ideal",
            Profile::Nominal => "nominal",
        }
    }
}

/// Which trim to start from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimKind {
    Hover,
    Level,
    InvertedLevel,
}

fn default_component() -> String {
    "dynamics".into()
}

/// `[trim]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrimSpec {
    pub kind: TrimKind,
    #[serde(default)]
    pub airspeed: f64,
    #[serde(default)]
    pub heading: f64,
    #[serde(default)]
    pub altitude: f64,
    #[serde(default = "default_component")]
    pub component: String,
}

/// Where the plant starts (`[start] from`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartFrom {
    /// The state of the reference unit `source` at the start time (plus the offsets).
    Reference,
    /// The `[trim]` table's trim point.
    Trim,
    /// The FMUs' own start values (and the scenario's `[parameters]`).
    Defaults,
}

impl StartFrom {
    pub fn as_str(self) -> &'static str {
        match self {
            StartFrom::Reference => "reference",
            StartFrom::Trim => "trim",
            StartFrom::Defaults => "defaults",
        }
    }
}

fn default_source() -> String {
    "flatness".into()
}

fn default_propulsion() -> String {
    "propulsion".into()
}

/// `[start]` table: where the plant starts. Every key is optional.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartSpec {
    /// Unset: `trim` with a `[trim]` table, else `reference` when the system has the component
    /// `source`, else `defaults`.
    #[serde(default)]
    pub from: Option<StartFrom>,
    /// The component whose `*_ref` outputs give the start state (a `flatness` unit).
    #[serde(default = "default_source")]
    pub source: String,
    /// The plant whose `position`, `velocity`, `attitude`, `angular_velocity` start there.
    #[serde(default = "default_component")]
    pub component: String,
    /// Gets `initial_thrust = thrust_ref` when its FMU declares `initial_thrust`.
    #[serde(default = "default_propulsion")]
    pub propulsion: String,
    /// Added to `position_ref` (m, world NED).
    #[serde(default)]
    pub position_offset: [f64; 3],
    /// Added to `velocity_ref` (m/s, world NED).
    #[serde(default)]
    pub velocity_offset: [f64; 3],
    /// Roll, pitch, yaw (deg) about the reference body axes: R = R_ref · Rz(yaw) Ry(pitch) Rx(roll).
    #[serde(default)]
    pub attitude_offset_deg: [f64; 3],
    /// Added to `angular_velocity_ref` (rad/s, body frame).
    #[serde(default)]
    pub angular_velocity_offset: [f64; 3],
}

impl Default for StartSpec {
    fn default() -> Self {
        StartSpec {
            from: None,
            source: default_source(),
            component: default_component(),
            propulsion: default_propulsion(),
            position_offset: [0.0; 3],
            velocity_offset: [0.0; 3],
            attitude_offset_deg: [0.0; 3],
            angular_velocity_offset: [0.0; 3],
        }
    }
}

impl StartSpec {
    /// The offsets by key, in the order of the table.
    fn offsets(&self) -> [(&'static str, &[f64; 3]); 4] {
        [
            ("position_offset", &self.position_offset),
            ("velocity_offset", &self.velocity_offset),
            ("attitude_offset_deg", &self.attitude_offset_deg),
            ("angular_velocity_offset", &self.angular_velocity_offset),
        ]
    }
}

/// Reference trajectory kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReferenceKind {
    /// Straight line from the initial position with the trim velocity, at the trim attitude.
    Trim,
    /// Straight line from the initial position with the initial velocity and attitude.
    Initial,
    /// The outputs `position_ref[1..3]`, `attitude_ref[1..4]` of the component `source`
    /// (a `flatness` or `trajectory` unit of the system).
    Recorded,
}

/// `[reference]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSpec {
    pub kind: ReferenceKind,
    #[serde(default = "default_component")]
    pub component: String,
    /// For `kind = "recorded"`: the component whose `*_ref` outputs are the reference.
    #[serde(default)]
    pub source: Option<String>,
}

/// `[[phase]]`: a stretch of the flight measured on its own (altitude error against the
/// reference), with the paper's figures for it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhaseSpec {
    pub name: String,
    /// Start and end, s.
    pub from: f64,
    pub to: f64,
    #[serde(default)]
    pub paper_altitude_error_max_m: Option<f64>,
    #[serde(default)]
    pub paper_altitude_error_mean_m: Option<f64>,
}

/// A parsed scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    pub vehicle: Vehicle,
    pub profile: Profile,
    #[serde(default)]
    pub description: Option<String>,
    /// As written: relative to the scenario file.
    pub system: PathBuf,
    #[serde(default)]
    pub start_time: Option<f64>,
    #[serde(default)]
    pub stop_time: Option<f64>,
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub algorithm: Option<Algorithm>,
    #[serde(default)]
    pub record_every: Option<usize>,
    #[serde(default)]
    pub trim: Option<TrimSpec>,
    #[serde(default)]
    pub start: Option<StartSpec>,
    #[serde(default)]
    pub parameters: BTreeMap<String, toml::Value>,
    #[serde(default)]
    pub reference: Option<ReferenceSpec>,
    /// The paper's figure this scenario compares with (`vtol report`), e.g. a real-flight
    /// position RMS from Lu et al. Tab. 2, and where it is from.
    #[serde(default)]
    pub paper_position_rms_m: Option<f64>,
    #[serde(default)]
    pub paper_source: Option<String>,
    /// The paper's largest position error (m, Lu §8.4) and attitude RMS (deg, Lu Tab. 2):
    /// `target_met` also holds the run to them.
    #[serde(default)]
    pub paper_position_max_m: Option<f64>,
    #[serde(default)]
    pub paper_attitude_rms_deg: Option<f64>,
    /// The position RMS this scenario must fly within to meet its target (`target_met` in
    /// `summary.json`); needs a `[reference]`.
    #[serde(default)]
    pub target_position_rms_m: Option<f64>,
    /// Scenarios with the same comparison are set side by side by `vtol report`.
    #[serde(default)]
    pub comparison: Option<String>,
    /// The `[[phase]]` tables, measured on their own.
    #[serde(default, rename = "phase")]
    pub phases: Vec<PhaseSpec>,
    /// The file it was read from (not part of the TOML).
    #[serde(skip)]
    pub file: PathBuf,
}

/// Start values `component.variable` = value in application order, and the trim among them.
pub type StartValues = (Vec<(String, Value)>, Option<AppliedTrim>);

/// A trim point as applied, with what it was computed from.
#[derive(Debug, Clone, PartialEq)]
pub struct AppliedTrim {
    pub component: String,
    pub trim: vtol_models::trim::Trim,
    pub position: Vector3<f64>,
    pub mass: f64,
}

impl Scenario {
    /// Read and check a scenario file.
    pub fn load(path: impl AsRef<Path>) -> Result<Scenario> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::parse(&text, path)
    }

    /// Parse scenario text; `file` names it in errors and anchors the relative system path.
    pub fn parse(text: &str, file: &Path) -> Result<Scenario> {
        let err = |m: String| Error::Scenario {
            file: file.to_path_buf(),
            message: m,
        };
        let mut s: Scenario = toml::from_str(text).map_err(|e| err(e.to_string()))?;
        s.file = file.to_path_buf();
        if s.name.trim().is_empty() {
            return Err(err("'name' is empty".into()));
        }
        if s.name.contains(['/', '\\']) {
            return Err(err(format!(
                "'name' = '{}' must not contain a path separator",
                s.name
            )));
        }
        for (k, x) in [
            ("start_time", s.start_time),
            ("stop_time", s.stop_time),
            ("step", s.step),
        ] {
            if let Some(x) = x
                && !x.is_finite()
            {
                return Err(err(format!("'{k}' = {x} is not finite")));
            }
        }
        s.check_target().map_err(err)?;
        if let Some(h) = s.step
            && h <= 0.0
        {
            return Err(err(format!("'step' = {h} must be positive")));
        }
        if let (Some(a), Some(b)) = (s.start_time, s.stop_time)
            && b < a
        {
            return Err(err(format!("'stop_time' {b} is before 'start_time' {a}")));
        }
        for key in s.parameters.keys() {
            if split_qualified(key).is_none() {
                return Err(err(format!(
                    "[parameters] '{key}': expected \"component.variable\""
                )));
            }
        }
        for (key, v) in &s.parameters {
            toml_to_value(v).map_err(|m| err(format!("[parameters] '{key}': {m}")))?;
        }
        if let Some(t) = &s.trim {
            if s.vehicle != Vehicle::Tailsitter {
                return Err(err(format!(
                    "[trim] is computed for the tail-sitter only (vehicle = '{}')",
                    s.vehicle.as_str()
                )));
            }
            if t.kind != TrimKind::Hover && !(t.airspeed.is_finite() && t.airspeed > 0.0) {
                return Err(err(format!(
                    "[trim] kind = {:?} needs 'airspeed' > 0 (m/s)",
                    t.kind
                )));
            }
            if !t.heading.is_finite() || !t.altitude.is_finite() {
                return Err(err("[trim] 'heading' and 'altitude' must be finite".into()));
            }
        }
        if let Some(st) = &s.start {
            check_start(st, s.trim.is_some()).map_err(err)?;
        }
        check_phases(&s).map_err(err)?;
        if let Some(r) = &s.reference
            && r.kind == ReferenceKind::Recorded
            && r.source.is_none()
        {
            return Err(err(
                "[reference] kind = \"recorded\" needs 'source', the component with the *_ref outputs".into(),
            ));
        }
        if let Some(r) = &s.reference
            && r.kind == ReferenceKind::Trim
            && s.trim.is_none()
        {
            return Err(err(
                "[reference] kind = \"trim\" needs a [trim] table".into()
            ));
        }
        Ok(s)
    }

    /// The target and the paper's figure are positive distances; a target needs a reference.
    fn check_target(&self) -> std::result::Result<(), String> {
        for (k, x) in [
            ("target_position_rms_m", self.target_position_rms_m),
            ("paper_position_rms_m", self.paper_position_rms_m),
            ("paper_position_max_m", self.paper_position_max_m),
            ("paper_attitude_rms_deg", self.paper_attitude_rms_deg),
        ] {
            if let Some(x) = x
                && !(x.is_finite() && x > 0.0)
            {
                return Err(format!("'{k}' = {x} must be a positive distance (m)"));
            }
        }
        if self.target_position_rms_m.is_some() && self.reference.is_none() {
            return Err(
                "'target_position_rms_m' needs a [reference] to measure the position against"
                    .into(),
            );
        }
        Ok(())
    }

    /// The system file, resolved against the scenario's directory.
    pub fn system_path(&self) -> PathBuf {
        if self.system.is_absolute() {
            return self.system.clone();
        }
        self.file
            .parent()
            .map(|d| d.join(&self.system))
            .unwrap_or_else(|| self.system.clone())
    }

    /// `[parameters]` as start values.
    pub fn parameter_values(&self) -> Vec<(String, Value)> {
        self.parameters
            .iter()
            .map(|(k, v)| (k.clone(), toml_to_value(v).expect("checked at parse")))
            .collect()
    }

    /// The `[start]` table, or its defaults when there is none.
    pub fn start_spec(&self) -> StartSpec {
        self.start.clone().unwrap_or_default()
    }

    /// Where a run of `system` starts: `[start] from`, else the trim with a `[trim]` table,
    /// else the reference when the system has the `[start] source` component, else the
    /// defaults.
    pub fn start_from(&self, system: &System) -> StartFrom {
        let spec = self.start_spec();
        match spec.from {
            Some(f) => f,
            None if self.trim.is_some() => StartFrom::Trim,
            None if system.fmu_of(&spec.source).is_some() => StartFrom::Reference,
            None => StartFrom::Defaults,
        }
    }

    /// All start values for a run of `system`: the start state (trim or reference), then
    /// `[parameters]`, then `overrides` (the command line). Returns the trim applied, if any.
    pub fn start_values(
        &self,
        system: &System,
        overrides: &[(String, Value)],
    ) -> Result<StartValues> {
        let params = self.parameter_values();
        let mut out = Vec::new();
        let mut applied = None;
        match self.start_from(system) {
            StartFrom::Trim => {
                let t = self.trim.as_ref().ok_or_else(|| {
                    self.error("[start] from = \"trim\" needs a [trim] table".into())
                })?;
                let (values, trim) = self.trim_start(t, system, &params, overrides)?;
                out.extend(values);
                applied = Some(trim);
            }
            StartFrom::Reference => {
                out.extend(self.reference_start(system, &params, overrides)?);
            }
            StartFrom::Defaults => {
                let spec = self.start_spec();
                if let Some((key, _)) = spec.offsets().iter().find(|(_, v)| **v != [0.0; 3]) {
                    return Err(self.error(format!(
                        "[start] '{key}' needs from = \"reference\", but the system has no \
                         component '{}' (set 'source')",
                        spec.source
                    )));
                }
            }
        }
        out.extend(params);
        out.extend(overrides.iter().cloned());
        Ok((out, applied))
    }

    fn error(&self, message: String) -> Error {
        Error::Scenario {
            file: self.file.clone(),
            message,
        }
    }

    /// The `[trim]` start values, computed with the mass and gravity the run will have.
    fn trim_start(
        &self,
        t: &TrimSpec,
        system: &System,
        params: &[(String, Value)],
        overrides: &[(String, Value)],
    ) -> Result<(Vec<(String, Value)>, AppliedTrim)> {
        if system.fmu_of(&t.component).is_none() {
            return Err(self.error(format!(
                "[trim] component '{}' is not in the system",
                t.component
            )));
        }
        // Latest wins: overrides, then [parameters], then the system's bindings.
        let lookup = |var: &str| -> Option<f64> {
            let key = format!("{}.{var}", t.component);
            overrides
                .iter()
                .rev()
                .chain(params.iter().rev())
                .find(|(k, _)| *k == key)
                .and_then(|(_, v)| v.to_real())
                .or_else(|| system.binding(&t.component, var).and_then(Value::to_real))
        };
        let mass = lookup("mass").unwrap_or(vtol_models::honghu::MASS);
        let gravity = Vector3::new(
            lookup("gravity[1]").unwrap_or(0.0),
            lookup("gravity[2]").unwrap_or(0.0),
            lookup("gravity[3]").unwrap_or(vtol_models::honghu::GRAVITY),
        );
        let trim = compute_trim(t, mass, &gravity)?;
        let position = Vector3::new(0.0, 0.0, -t.altitude);
        let values = trim_start_values(&t.component, &trim, &position);
        let applied = AppliedTrim {
            component: t.component.clone(),
            trim,
            position,
            mass,
        };
        Ok((values, applied))
    }

    /// The start values that put the plant in the reference state at the start time: the
    /// outputs of the `[start] source` unit at `t0`, read by instantiating and initializing it
    /// (and whatever drives it) with the run's own start values, plus the offsets.
    fn reference_start(
        &self,
        system: &System,
        params: &[(String, Value)],
        overrides: &[(String, Value)],
    ) -> Result<Vec<(String, Value)>> {
        let spec = self.start_spec();
        for (key, name) in [("source", &spec.source), ("component", &spec.component)] {
            if system.fmu_of(name).is_none() {
                return Err(self.error(format!(
                    "[start] from = \"reference\": {key} '{name}' is not a component of the system"
                )));
            }
        }
        let options = Options {
            start_time: self.start_time,
            stop_time: self.stop_time,
            step: self.step,
            algorithm: self.algorithm,
            record_every: 1,
            start_values: params.iter().chain(overrides).cloned().collect(),
        };
        let outputs = initial_outputs(system, &options, &[&spec.source]).map_err(|e| {
            self.error(format!(
                "[start] reading the reference state of '{}' at the start time: {e}",
                spec.source
            ))
        })?;
        let read = |name: &str| -> Result<f64> {
            let key = format!("{}.{name}", spec.source);
            outputs.get(&key).copied().ok_or_else(|| {
                self.error(format!("[start] '{}' has no output '{name}'", spec.source))
            })
        };
        let read3 = |base: &str| -> Result<Vector3<f64>> {
            Ok(Vector3::new(
                read(&format!("{base}[1]"))?,
                read(&format!("{base}[2]"))?,
                read(&format!("{base}[3]"))?,
            ))
        };
        let reference = ReferenceState {
            position: read3("position_ref")?,
            velocity: read3("velocity_ref")?,
            attitude: [1, 2, 3, 4]
                .map(|i| read(&format!("attitude_ref[{i}]")))
                .into_iter()
                .collect::<Result<Vec<_>>>()?
                .try_into()
                .expect("four components"),
            angular_velocity: read3("angular_velocity_ref")?,
        };
        let mut values = reference.offset_by(&spec).start_values(&spec.component);
        let declares_initial_thrust = system
            .fmu_of(&spec.propulsion)
            .is_some_and(|f| f.variable("initial_thrust").is_some());
        if declares_initial_thrust {
            values.push((
                format!("{}.initial_thrust", spec.propulsion),
                Value::Real(read("thrust_ref")?),
            ));
        }
        Ok(values)
    }
}

/// A rigid-body state as the reference unit gives it and the plant takes it: position and
/// velocity (world NED), attitude (w, x, y, z, body to world), body rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceState {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub attitude: [f64; 4],
    pub angular_velocity: Vector3<f64>,
}

impl ReferenceState {
    /// The state displaced by the `[start]` offsets. Without an attitude offset the attitude is
    /// passed through as given (no renormalisation), so the start equals the reference exactly.
    pub fn offset_by(&self, spec: &StartSpec) -> ReferenceState {
        let mut s = *self;
        s.position += Vector3::from(spec.position_offset);
        s.velocity += Vector3::from(spec.velocity_offset);
        s.angular_velocity += Vector3::from(spec.angular_velocity_offset);
        if spec.attitude_offset_deg != [0.0; 3] {
            let [w, x, y, z] = self.attitude;
            let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
            let [roll, pitch, yaw] = spec.attitude_offset_deg.map(f64::to_radians);
            let offset = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
            s.attitude = quaternion_wxyz(&(q * offset));
        }
        s
    }

    /// The start values of `component` (the `tailsitter_dynamics` state names).
    pub fn start_values(&self, component: &str) -> Vec<(String, Value)> {
        let mut v = Vec::with_capacity(13);
        let mut put = |name: &str, xs: &[f64]| {
            for (i, x) in xs.iter().enumerate() {
                v.push((format!("{component}.{name}[{}]", i + 1), Value::Real(*x)));
            }
        };
        put("position", self.position.as_slice());
        put("velocity", self.velocity.as_slice());
        put("attitude", &self.attitude);
        put("angular_velocity", self.angular_velocity.as_slice());
        v
    }
}

/// The checks of a `[start]` table that need no system: consistency with `[trim]` and finite
/// Every phase named, with finite `from` < `to`, non-negative paper figures, and a
/// `[reference]` to measure against.
fn check_phases(s: &Scenario) -> std::result::Result<(), String> {
    if !s.phases.is_empty() && s.reference.is_none() {
        return Err("[[phase]] needs a [reference] to measure against".into());
    }
    for p in &s.phases {
        if p.name.trim().is_empty() {
            return Err("[[phase]] 'name' is empty".into());
        }
        if !(p.from.is_finite() && p.to.is_finite() && p.from < p.to) {
            return Err(format!(
                "[[phase]] '{}': 'from' = {} must be finite and before 'to' = {}",
                p.name, p.from, p.to
            ));
        }
        for (k, x) in [
            ("paper_altitude_error_max_m", p.paper_altitude_error_max_m),
            ("paper_altitude_error_mean_m", p.paper_altitude_error_mean_m),
        ] {
            if let Some(x) = x
                && !x.is_finite()
            {
                return Err(format!("[[phase]] '{}': '{k}' = {x} is not finite", p.name));
            }
        }
    }
    Ok(())
}

/// offsets.
fn check_start(st: &StartSpec, has_trim: bool) -> std::result::Result<(), String> {
    for (key, v) in st.offsets() {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(format!("[start] '{key}' = {v:?} is not finite"));
        }
    }
    let from = match (st.from, has_trim) {
        (Some(StartFrom::Trim), false) => {
            return Err("[start] from = \"trim\" needs a [trim] table".into());
        }
        (Some(f @ (StartFrom::Reference | StartFrom::Defaults)), true) => {
            return Err(format!(
                "[start] from = \"{}\" contradicts the [trim] table (remove one of them)",
                f.as_str()
            ));
        }
        (Some(f), _) => Some(f),
        (None, true) => Some(StartFrom::Trim),
        // Resolved against the system (reference when it has the source component).
        (None, false) => None,
    };
    let offset = st.offsets().into_iter().find(|(_, v)| **v != [0.0; 3]);
    if let (Some(f), Some((key, _))) = (from, offset)
        && f != StartFrom::Reference
    {
        return Err(format!(
            "[start] '{key}' is an offset from the reference: it needs from = \"reference\", \
             not \"{}\"",
            f.as_str()
        ));
    }
    Ok(())
}

/// Compute the trim point of a `[trim]` table.
pub fn compute_trim(
    t: &TrimSpec,
    mass: f64,
    gravity: &Vector3<f64>,
) -> Result<vtol_models::trim::Trim> {
    use vtol_models::tailsitter_aero::TailsitterAero;
    use vtol_models::trim;
    match t.kind {
        TrimKind::Hover => Ok(trim::hover(mass, gravity, t.heading)),
        TrimKind::Level => trim::level_flight(
            &TailsitterAero::honghu(),
            mass,
            gravity,
            t.airspeed,
            t.heading,
        )
        .map_err(|e| Error::Trim(e.to_string())),
        TrimKind::InvertedLevel => trim::inverted_level_flight(
            &TailsitterAero::honghu(),
            mass,
            gravity,
            t.airspeed,
            t.heading,
        )
        .map_err(|e| Error::Trim(e.to_string())),
    }
}

/// The start values a trim gives `component` (the `tailsitter_dynamics` variable names).
pub fn trim_start_values(
    component: &str,
    trim: &vtol_models::trim::Trim,
    position: &Vector3<f64>,
) -> Vec<(String, Value)> {
    let mut v = Vec::with_capacity(14);
    let mut put = |name: String, x: f64| v.push((format!("{component}.{name}"), Value::Real(x)));
    for i in 0..3 {
        put(format!("position[{}]", i + 1), position[i]);
    }
    for i in 0..3 {
        put(format!("velocity[{}]", i + 1), trim.velocity[i]);
    }
    for (i, q) in quaternion_wxyz(&trim.attitude).into_iter().enumerate() {
        put(format!("attitude[{}]", i + 1), q);
    }
    put("thrust".into(), trim.thrust);
    for i in 0..3 {
        put(format!("torque[{}]", i + 1), trim.torque[i]);
    }
    v
}

/// `(w, x, y, z)` of a unit quaternion, the FMU boundary order (ARCHITECTURE.md §3.2).
pub fn quaternion_wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let c = q.quaternion().coords; // nalgebra stores (i, j, k, w)
    [c[3], c[0], c[1], c[2]]
}

fn toml_to_value(v: &toml::Value) -> std::result::Result<Value, String> {
    match v {
        toml::Value::Float(x) => Ok(Value::Real(*x)),
        toml::Value::Integer(i) => Ok(Value::Integer(*i)),
        toml::Value::Boolean(b) => Ok(Value::Boolean(*b)),
        toml::Value::String(s) => Ok(Value::String(s.clone())),
        other => Err(format!(
            "expected a number, boolean or string, got {}",
            other.type_str()
        )),
    }
}
