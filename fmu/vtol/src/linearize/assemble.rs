//! Linearizing a system: the master's initialization, one Model Exchange linearization per
//! component at the values it leaves, and the connections closed.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::DMatrix;

use crate::error::{Error, Result};
use crate::fmu::VarType;
use crate::master::{Options, initial_outputs};
use crate::system::System;
use crate::value::{Value, split_qualified};

use super::interconnect::{StateSpace, block_diagonal, close_loop};
use super::jacobian::{self, Layout, PointValues};
use super::point::NamedPoint;
use super::{Linearization, LinearizeOptions, fmu_start, latest, point_label, point_values};

/// One component's linearization with its names (bare).
struct Part {
    name: String,
    layout: Layout,
    model: StateSpace,
    at: PointValues,
}

pub(super) fn linearize_system(target: &Path, options: &LinearizeOptions) -> Result<Linearization> {
    let system = System::load(target)?;
    for c in &system.components {
        jacobian::require_directional_derivatives(&system.fmus[c.fmu])
            .map_err(|e| Error::Config(format!("component '{}': {e}", c.name)))?;
    }
    let values = system_point(&system, options)?;
    let master = Options {
        start_values: values.clone(),
        ..Default::default()
    };
    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    let signals = initial_outputs(&system, &master, &names)?;
    let t0 = system.structure.default_experiment.start_time;
    let mut parts = Vec::with_capacity(system.components.len());
    for ci in 0..system.components.len() {
        let starts = component_starts(&system, ci, &values, &signals)?;
        let plan = &system.components[ci];
        let fmu = &system.fmus[plan.fmu];
        let (model, at) = jacobian::linearize_fmu(fmu, &plan.name, &starts, t0)?;
        parts.push(Part {
            name: plan.name.clone(),
            layout: Layout::of(fmu)?,
            model,
            at,
        });
    }
    close_system(&system, target, options, values, &parts)
}

/// The operating point's start values, qualified `component.variable`, then `--set`.
fn system_point(system: &System, options: &LinearizeOptions) -> Result<Vec<(String, Value)>> {
    let dynamics = |named: NamedPoint| -> Result<&str> {
        let model = named.dynamics_model();
        let by_model = system
            .components
            .iter()
            .find(|c| system.fmus[c.fmu].model_name == model)
            .or_else(|| system.components.iter().find(|c| c.name == "dynamics"));
        by_model.map(|c| c.name.as_str()).ok_or_else(|| {
            Error::Config(format!(
                "--at {named}: the system has no {model} component (nor one called 'dynamics')"
            ))
        })
    };
    let trim_component = match &options.at {
        super::OperatingPoint::Named(n) => Some(dynamics(*n)?),
        _ => None,
    };
    let lookup = |name: &str| -> Option<f64> {
        let c = trim_component?;
        let key = format!("{c}.{name}");
        latest(&options.set, &key)
            .or_else(|| system.binding(c, name).and_then(Value::to_real))
            .or_else(|| fmu_start(system.fmu_of(c)?, name))
    };
    let qualify = |named: NamedPoint, name: &str| -> Result<Option<String>> {
        let c = dynamics(named)?;
        let fmu = system.fmu_of(c).expect("a component of the system");
        Ok(fmu.variable(name).map(|_| format!("{c}.{name}")))
    };
    point_values(options, &lookup, &qualify)
}

/// Start values of component `ci`: its SSD bindings, the caller's values for it, then each
/// connected input at the value the initialized system gives the output that drives it.
fn component_starts(
    system: &System,
    ci: usize,
    values: &[(String, Value)],
    signals: &BTreeMap<String, f64>,
) -> Result<Vec<(String, Value)>> {
    let plan = &system.components[ci];
    let fmu = &system.fmus[plan.fmu];
    let mut out: Vec<(String, Value)> = plan
        .bindings
        .iter()
        .map(|(vi, v)| (fmu.variables[*vi].name.clone(), v.clone()))
        .collect();
    for (name, v) in values {
        if let Some((c, var)) = split_qualified(name)
            && c == plan.name
        {
            out.push((var.to_owned(), v.clone()));
        }
    }
    for conn in system
        .structure
        .connections
        .iter()
        .filter(|c| c.end_element == plan.name)
    {
        let source = format!("{}.{}", conn.start_element, conn.start_connector);
        let x = *signals.get(&source).ok_or_else(|| {
            Error::Config(format!(
                "connection {source}: no value after initialization"
            ))
        })?;
        let ty = fmu.variable(&conn.end_connector).map(|v| v.ty);
        let value = match ty {
            Some(VarType::Integer) => Value::Integer(x as i64),
            Some(VarType::Boolean) => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        };
        out.push((conn.end_connector.clone(), value));
    }
    Ok(out)
}

/// Stack the parts and close the connections.
fn close_system(
    system: &System,
    target: &Path,
    options: &LinearizeOptions,
    values: Vec<(String, Value)>,
    parts: &[Part],
) -> Result<Linearization> {
    let qualified = |p: &Part, v: &[(u32, String)]| -> Vec<String> {
        v.iter().map(|(_, n)| format!("{}.{n}", p.name)).collect()
    };
    let states: Vec<String> = parts
        .iter()
        .flat_map(|p| qualified(p, &p.layout.states))
        .collect();
    let inputs: Vec<String> = parts
        .iter()
        .flat_map(|p| qualified(p, &p.layout.inputs))
        .collect();
    let outputs: Vec<String> = parts
        .iter()
        .flat_map(|p| qualified(p, &p.layout.outputs))
        .collect();
    let blocks: Vec<StateSpace> = parts.iter().map(|p| p.model.clone()).collect();
    let open = block_diagonal(&blocks);
    let (l, m, external) = connection_matrices(system, &inputs, &outputs);
    let closed = close_loop(&open, &l, &m, &outputs)?;
    let all_inputs: Vec<f64> = parts.iter().flat_map(|p| p.at.inputs.clone()).collect();
    Ok(Linearization {
        target: target.to_path_buf(),
        name: system.name(),
        point: point_label(&options.at),
        start_values: values,
        states,
        inputs: external.iter().map(|&i| inputs[i].clone()).collect(),
        outputs,
        state_values: parts.iter().flat_map(|p| p.at.states.clone()).collect(),
        input_values: external.iter().map(|&i| all_inputs[i]).collect(),
        output_values: parts.iter().flat_map(|p| p.at.outputs.clone()).collect(),
        model: closed,
        eigen: Vec::new(),
        modes: Vec::new(),
    })
}

/// `L` (component inputs × component outputs: 1 where a connection copies the output onto the
/// input), `M` (component inputs × system inputs) and the indices of the system inputs: the Real
/// inputs no connection drives. A Real input driven by an Integer output is held: it is
/// neither.
fn connection_matrices(
    system: &System,
    inputs: &[String],
    outputs: &[String],
) -> (DMatrix<f64>, DMatrix<f64>, Vec<usize>) {
    let mut l = DMatrix::zeros(inputs.len(), outputs.len());
    let mut driven = vec![false; inputs.len()];
    for conn in &system.structure.connections {
        let end = format!("{}.{}", conn.end_element, conn.end_connector);
        let start = format!("{}.{}", conn.start_element, conn.start_connector);
        let Some(vi) = inputs.iter().position(|n| *n == end) else {
            continue;
        };
        driven[vi] = true;
        if let Some(yi) = outputs.iter().position(|n| *n == start) {
            l[(vi, yi)] = 1.0;
        }
    }
    let external: Vec<usize> = (0..inputs.len()).filter(|&i| !driven[i]).collect();
    let mut m = DMatrix::zeros(inputs.len(), external.len());
    for (k, &i) in external.iter().enumerate() {
        m[(i, k)] = 1.0;
    }
    (l, m, external)
}
