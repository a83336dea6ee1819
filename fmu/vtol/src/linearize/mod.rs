//! `vtol linearize`: the linear model of an FMU or an SSP system at an operating point, its
//! eigenvalues and their flight-dynamics names.
//!
//! One FMU is instantiated as Model Exchange, given the operating point as start values,
//! initialized and put in continuous-time mode; then `A = ∂ẋ/∂x`, `B = ∂ẋ/∂u`, `C = ∂y/∂x`,
//! `D = ∂y/∂u` (x the continuous states of `ModelStructure/Derivatives`, u the Real inputs, y the
//! Real outputs) come from its exact directional derivatives, one call per column (FMI 2.0
//! §2.1.9, [`jacobian`]). An FMU without them is refused: finite differences of units that
//! clamp, saturate and switch tables would silently give a different model.
//!
//! A system is initialized by the master exactly as `vtol run` does (ARCHITECTURE.md §6.2), so
//! every connected input holds the output that drives it; each component is then linearized as
//! above at those values, and the connections are closed ([`interconnect`]). The system's inputs
//! are the Real inputs no connection drives, its outputs every component output
//! (`component.variable`), its states every component state.
//!
//! The eigenvalues of A ([`eigen`]) are named by [`modes`]; [`write`] writes `A.csv`, `B.csv`,
//! `C.csv`, `D.csv`, `eigenvalues.csv` and `linearization.json`.

pub mod eigen;
pub mod interconnect;
pub mod jacobian;
pub mod modes;
pub mod point;
pub mod write;

mod assemble;

use std::path::{Path, PathBuf};

use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;
use nalgebra::Complex;

use crate::error::{Error, Result};
use crate::fmu::Fmu;
use crate::value::Value;

pub use eigen::Eigen;
pub use interconnect::{StateSpace, block_diagonal, close_loop};
pub use modes::{ModeKind, Perturbation, RigidBody, classify};
pub use point::{NamedPoint, OperatingPoint, parse_at};

/// What to linearize about.
#[derive(Debug, Clone)]
pub struct LinearizeOptions {
    /// `--at`.
    pub at: OperatingPoint,
    /// `--set` values, applied after the operating point.
    pub set: Vec<(String, Value)>,
}

/// A linearized FMU or system with its modes.
#[derive(Debug, Clone)]
pub struct Linearization {
    /// The `.fmu`, `.ssd` or `.ssp` file.
    pub target: PathBuf,
    /// The FMU's model name or the system's name.
    pub name: String,
    /// How the operating point was given (`defaults`, `level:18`, the file).
    pub point: String,
    /// The start values applied on top of the FMU's or system's own, in order.
    pub start_values: Vec<(String, Value)>,
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    /// Values of the states, inputs and outputs at the operating point.
    pub state_values: Vec<f64>,
    pub input_values: Vec<f64>,
    pub output_values: Vec<f64>,
    pub model: StateSpace,
    /// Every eigenvalue of A with its vector, repeated and conjugate ones included.
    pub eigen: Vec<Eigen>,
    /// The modes: real eigenvalues and conjugate pairs (once, Im λ > 0), named.
    pub modes: Vec<Mode>,
}

/// One mode: a real eigenvalue or a conjugate pair.
#[derive(Debug, Clone)]
pub struct Mode {
    pub eigen: Eigen,
    /// λ stands for λ and its conjugate.
    pub pair: bool,
    pub kind: ModeKind,
    /// The states with the largest |component| of the eigenvector (largest = 1), at least 0.1.
    pub dominant: Vec<(String, f64)>,
    pub perturbation: Perturbation,
}

/// Linearize the `.fmu`, `.ssd` or `.ssp` file `target`.
pub fn linearize(target: &Path, options: &LinearizeOptions) -> Result<Linearization> {
    let ext = target
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let mut lin = match ext.as_deref() {
        Some("fmu") => linearize_single(target, options)?,
        Some("ssd") | Some("ssp") | Some("xml") => assemble::linearize_system(target, options)?,
        _ => {
            return Err(Error::Config(format!(
                "{}: expected an .fmu, .ssd or .ssp file",
                target.display()
            )));
        }
    };
    lin.eigen = eigen::eigen_decomposition(&lin.model.a);
    lin.modes = name_modes(&lin.eigen, &lin.states, &lin.state_values);
    Ok(lin)
}

/// The start values of `options`: the point file's, or a named trim's (computed with the mass
/// and gravity `lookup` gives, each bare name turned by `qualify` into the target's name, or
/// dropped when the target has no such variable), then `--set`.
pub(crate) fn point_values(
    options: &LinearizeOptions,
    lookup: point::Lookup<'_>,
    qualify: &dyn Fn(NamedPoint, &str) -> Result<Option<String>>,
) -> Result<Vec<(String, Value)>> {
    let mut values = match &options.at {
        OperatingPoint::Defaults => Vec::new(),
        OperatingPoint::File(path) => point::read_point_file(path)?,
        OperatingPoint::Named(named) => {
            let mut out = Vec::new();
            for (name, value) in point::named_start_values(*named, lookup)? {
                if let Some(full) = qualify(*named, &name)? {
                    out.push((full, value));
                }
            }
            if out.is_empty() {
                return Err(Error::Config(format!(
                    "--at {named}: the target has none of the {} variables this trim sets",
                    named.dynamics_model()
                )));
            }
            out
        }
    };
    values.extend(options.set.iter().cloned());
    Ok(values)
}

/// The start value the model description gives Real variable `name`.
pub(crate) fn fmu_start(fmu: &Fmu, name: &str) -> Option<f64> {
    let i = fmu.index_of(name)?;
    match &fmu.import.model_description().model_variables.variables[i].elem {
        ScalarVariableElement::Real(r) => r.start,
        _ => None,
    }
}

/// The latest of `values` called `name`, as a Real.
pub(crate) fn latest(values: &[(String, Value)], name: &str) -> Option<f64> {
    values
        .iter()
        .rev()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| v.to_real())
}

fn point_label(at: &OperatingPoint) -> String {
    match at {
        OperatingPoint::Defaults => "defaults".into(),
        OperatingPoint::File(p) => p.display().to_string(),
        OperatingPoint::Named(n) => n.to_string(),
    }
}

fn linearize_single(target: &Path, options: &LinearizeOptions) -> Result<Linearization> {
    let fmu = Fmu::load(target)?;
    jacobian::require_directional_derivatives(&fmu)?;
    let lookup = |name: &str| latest(&options.set, name).or_else(|| fmu_start(&fmu, name));
    let qualify = |_: NamedPoint, name: &str| Ok(fmu.variable(name).map(|_| name.to_owned()));
    let values = point_values(options, &lookup, &qualify)?;
    let name = fmu
        .import
        .model_description()
        .model_exchange
        .as_ref()
        .map(|m| m.model_identifier.clone())
        .unwrap_or_else(|| fmu.model_name.clone());
    let t0 = fmu.default_start.unwrap_or(0.0);
    let (model, at) = jacobian::linearize_fmu(&fmu, &name, &values, t0)?;
    let layout = jacobian::Layout::of(&fmu)?;
    let names = |v: &[(u32, String)]| v.iter().map(|(_, n)| n.clone()).collect::<Vec<_>>();
    Ok(Linearization {
        target: target.to_path_buf(),
        name,
        point: point_label(&options.at),
        start_values: values,
        states: names(&layout.states),
        inputs: names(&layout.inputs),
        outputs: names(&layout.outputs),
        state_values: at.states,
        input_values: at.inputs,
        output_values: at.outputs,
        model,
        eigen: Vec::new(),
        modes: Vec::new(),
    })
}

/// One [`Mode`] per real eigenvalue and per conjugate pair of `eigen` (the decomposition of the
/// state matrix whose states are `states`, at the values `state_values`).
pub fn name_modes(eigen: &[Eigen], states: &[String], state_values: &[f64]) -> Vec<Mode> {
    let body = RigidBody::find(states, state_values);
    eigen
        .iter()
        .filter(|e| e.value.im >= 0.0)
        .map(|e| {
            let perturbation = modes::perturbation(&e.vector, states, body.as_ref());
            Mode {
                kind: classify(e.value, &perturbation),
                pair: e.value.im > 0.0,
                dominant: dominant_states(&e.vector, states),
                perturbation,
                eigen: e.clone(),
            }
        })
        .collect()
}

/// Names and |components| (largest 1) of the states with |component| ≥ 0.1, largest first, at
/// most five.
pub fn dominant_states(
    v: &nalgebra::DVector<Complex<f64>>,
    names: &[String],
) -> Vec<(String, f64)> {
    let peak = v.iter().map(|x| x.norm()).fold(0.0, f64::max);
    if peak == 0.0 {
        return Vec::new();
    }
    let mut list: Vec<(String, f64)> = v
        .iter()
        .zip(names)
        .map(|(x, n)| (n.clone(), x.norm() / peak))
        .filter(|(_, m)| *m >= 0.1)
        .collect();
    list.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap_or(std::cmp::Ordering::Equal));
    list.truncate(5);
    list
}
