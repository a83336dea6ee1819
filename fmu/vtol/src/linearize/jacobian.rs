//! The Jacobians of one FMU instance from its exact directional derivatives.
//!
//! FMI 2.0 §2.1.9: `fmi2GetDirectionalDerivative(unknowns, knowns, Δknowns) = J·Δknowns`, where
//! the unknowns are state derivatives or outputs and the knowns states or inputs. With the
//! seed `e_j` on one known, one call returns column `j` of `[A; C]` (known = state `j`) or of
//! `[B; D]` (known = input `j`). No finite differences are ever taken: an FMU that does not
//! declare `providesDirectionalDerivative="true"` is refused.

use fmi::fmi2::instance::{Common, InstanceME, ModelExchange};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;
use nalgebra::DMatrix;

use crate::error::{Error, Result};
use crate::fmu::{Causality, Fmu, VarType, set_start_value};
use crate::logging;
use crate::value::Value;

use super::interconnect::StateSpace;

/// The Real variables a linearization of `fmu` is about, by value reference and name.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Continuous states in `ModelStructure/Derivatives` order (the order of
    /// `fmi2GetContinuousStates`): the state's value reference and name.
    pub states: Vec<(u32, String)>,
    /// The value reference of each state's derivative, same order.
    pub derivatives: Vec<u32>,
    /// Real inputs, in `ModelVariables` order.
    pub inputs: Vec<(u32, String)>,
    /// Real outputs, in `ModelVariables` order.
    pub outputs: Vec<(u32, String)>,
}

impl Layout {
    /// Read the layout from the model description.
    pub fn of(fmu: &Fmu) -> Result<Layout> {
        let md = fmu.import.model_description();
        let vars = &md.model_variables.variables;
        let bad = |m: String| Error::FmuImport {
            path: fmu.path.clone(),
            message: m,
        };
        let (mut states, mut derivatives) = (Vec::new(), Vec::new());
        for u in &md.model_structure.derivatives.unknowns {
            let der = (u.index as usize)
                .checked_sub(1)
                .and_then(|i| vars.get(i))
                .ok_or_else(|| bad(format!("ModelStructure/Derivatives: bad index {}", u.index)))?;
            let state_index = match &der.elem {
                ScalarVariableElement::Real(r) => r.derivative,
                _ => None,
            };
            let state = state_index
                .and_then(|i| (i as usize).checked_sub(1))
                .and_then(|i| vars.get(i))
                .ok_or_else(|| {
                    bad(format!(
                        "derivative '{}' names no state (attribute 'derivative')",
                        der.name
                    ))
                })?;
            states.push((state.value_reference, state.name.clone()));
            derivatives.push(der.value_reference);
        }
        let real_with = |c: Causality| -> Vec<(u32, String)> {
            fmu.variables
                .iter()
                .filter(|v| v.ty == VarType::Real && v.causality == c)
                .map(|v| (v.value_reference, v.name.clone()))
                .collect()
        };
        Ok(Layout {
            states,
            derivatives,
            inputs: real_with(Causality::Input),
            outputs: real_with(Causality::Output),
        })
    }
}

/// Refuses an FMU without Model Exchange or without exact directional derivatives.
pub fn require_directional_derivatives(fmu: &Fmu) -> Result<()> {
    let md = fmu.import.model_description();
    let me = md.model_exchange.as_ref().ok_or_else(|| Error::FmuImport {
        path: fmu.path.clone(),
        message: "no Model Exchange interface: linearize needs the continuous states and their \
                  derivatives"
            .into(),
    })?;
    if me.provides_directional_derivative != Some(true) {
        return Err(Error::FmuImport {
            path: fmu.path.clone(),
            message: format!(
                "'{}' does not provide directional derivatives (providesDirectionalDerivative \
                 is not \"true\" in <ModelExchange>); linearize uses the FMU's exact \
                 fmi2GetDirectionalDerivative (FMI 2.0 §2.1.9) and takes no finite differences",
                me.model_identifier
            ),
        });
    }
    Ok(())
}

/// The values of one instance at its operating point, beside its Jacobians.
#[derive(Debug, Clone)]
pub struct PointValues {
    pub states: Vec<f64>,
    pub inputs: Vec<f64>,
    pub outputs: Vec<f64>,
}

/// Instantiate `fmu` as Model Exchange as `name`, apply `start_values` (bindings first, the
/// caller's order), initialize at `t0`, enter continuous-time mode and return the Jacobians
/// with the values at that point.
pub fn linearize_fmu(
    fmu: &Fmu,
    name: &str,
    start_values: &[(String, Value)],
    t0: f64,
) -> Result<(StateSpace, PointValues)> {
    require_directional_derivatives(fmu)?;
    let layout = Layout::of(fmu)?;
    let starts = fmu.start_variables(start_values)?;
    logging::install();
    logging::clear();
    let serr = |m: String| Error::Setup {
        component: name.to_owned(),
        message: logging::failure_text(name, &m),
    };
    let mut inst = fmu.import.instantiate_me(name, false, false).map_err(|e| {
        serr(format!(
            "cannot instantiate: {}",
            crate::fmu::fmi_error_text(&e)
        ))
    })?;
    let cats = fmu.error_categories();
    if !cats.is_empty() {
        let _ = Common::set_debug_logging(&mut inst, true, &cats);
    }
    Common::setup_experiment(&mut inst, None, t0, None)
        .map_err(|e| serr(format!("fmi2SetupExperiment: {e:?}")))?;
    for (var, v) in starts {
        set_start_value(&mut inst, var, v).map_err(&serr)?;
    }
    enter_continuous_time(&mut inst, t0).map_err(&serr)?;
    let values = point_values(&mut inst, &layout).map_err(&serr)?;
    let ss = jacobians(&inst, &layout).map_err(&serr)?;
    let _ = Common::terminate(&mut inst);
    Ok((ss, values))
}

/// Initialization and the first event iteration, as [`crate::me`] does before integrating.
fn enter_continuous_time(inst: &mut InstanceME, t0: f64) -> std::result::Result<(), String> {
    Common::enter_initialization_mode(inst)
        .map_err(|e| format!("fmi2EnterInitializationMode returned {e:?} at t = {t0}"))?;
    Common::exit_initialization_mode(inst)
        .map_err(|e| format!("fmi2ExitInitializationMode returned {e:?}"))?;
    let mut flags = fmi::EventFlags::default();
    for _ in 0..1000 {
        flags.reset();
        inst.new_discrete_states(&mut flags)
            .map_err(|e| format!("fmi2NewDiscreteStates returned {e:?}"))?;
        if !flags.discrete_states_need_update || flags.terminate_simulation {
            break;
        }
    }
    inst.enter_continuous_time_mode()
        .map_err(|e| format!("fmi2EnterContinuousTimeMode returned {e:?}"))?;
    Ok(())
}

fn point_values(
    inst: &mut InstanceME,
    layout: &Layout,
) -> std::result::Result<PointValues, String> {
    let mut get = |vars: &[(u32, String)]| -> std::result::Result<Vec<f64>, String> {
        let vrs: Vec<u32> = vars.iter().map(|(vr, _)| *vr).collect();
        let mut out = vec![0.0; vrs.len()];
        if !vrs.is_empty() {
            Common::get_real(inst, &vrs, &mut out)
                .map_err(|e| format!("fmi2GetReal returned {e:?}"))?;
        }
        Ok(out)
    };
    Ok(PointValues {
        states: get(&layout.states)?,
        inputs: get(&layout.inputs)?,
        outputs: get(&layout.outputs)?,
    })
}

/// A = ∂ẋ/∂x, B = ∂ẋ/∂u, C = ∂y/∂x, D = ∂y/∂u: one `fmi2GetDirectionalDerivative` per state
/// and per input, each returning a column of `[A; C]` or `[B; D]`.
fn jacobians(inst: &InstanceME, layout: &Layout) -> std::result::Result<StateSpace, String> {
    let (n, m, p) = (
        layout.states.len(),
        layout.inputs.len(),
        layout.outputs.len(),
    );
    let unknowns: Vec<u32> = layout
        .derivatives
        .iter()
        .copied()
        .chain(layout.outputs.iter().map(|(vr, _)| *vr))
        .collect();
    let knowns: Vec<(u32, &str)> = layout
        .states
        .iter()
        .chain(&layout.inputs)
        .map(|(vr, name)| (*vr, name.as_str()))
        .collect();
    let mut top = DMatrix::zeros(n + p, n + m);
    let mut column = vec![0.0; unknowns.len()];
    for (j, &(_, known)) in knowns.iter().enumerate() {
        if unknowns.is_empty() {
            break;
        }
        let all: Vec<u32> = knowns.iter().map(|(vr, _)| *vr).collect();
        let (kvrs, seed) = seeded_knowns(&all, j, unknowns.len());
        inst.get_directional_derivative(&unknowns, &kvrs, &seed, &mut column)
            .map_err(|e| {
                format!("fmi2GetDirectionalDerivative with respect to '{known}': {e:?}")
            })?;
        if let Some(i) = column.iter().position(|x| !x.is_finite()) {
            let what = if i < n {
                format!("der({})", layout.states[i].1)
            } else {
                layout.outputs[i - n].1.clone()
            };
            return Err(format!(
                "∂{what}/∂{known} = {} is not finite at the operating point",
                column[i]
            ));
        }
        top.set_column(j, &nalgebra::DVector::from_column_slice(&column));
    }
    Ok(StateSpace {
        a: top.view((0, 0), (n, n)).into_owned(),
        b: top.view((0, n), (n, m)).into_owned(),
        c: top.view((n, 0), (p, n)).into_owned(),
        d: top.view((n, n), (p, m)).into_owned(),
    })
}

/// The known value references and seed of the call for column `j` of `knowns`, `len` long.
///
/// The `fmi` crate 0.8 asserts that the list of knowns is as long as the list of unknowns, so
/// the seeded known is padded with knowns of seed 0. A zero seed adds nothing to `J·Δknowns`
/// (FMI 2.0 §2.1.9); the padding uses a known other than the seeded one where there is one, and
/// comes before the seeded entry, so that the result is the same whether an FMU sums the seeds of
/// a repeated known or keeps the last.
pub fn seeded_knowns(knowns: &[u32], j: usize, len: usize) -> (Vec<u32>, Vec<f64>) {
    let seeded = knowns[j];
    let pad = knowns
        .iter()
        .copied()
        .find(|&k| k != seeded)
        .unwrap_or(seeded);
    let len = len.max(1);
    let mut vrs = vec![pad; len];
    let mut seed = vec![0.0; len];
    vrs[len - 1] = seeded;
    seed[len - 1] = 1.0;
    (vrs, seed)
}
