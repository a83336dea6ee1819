//! Every unit's parameters, inputs and initial states have physical ranges, checked at set
//! time through the C ABI: an absurd value (±1e308, or a denormal for a strictly positive
//! quantity) is refused naming the variable, the declared start value is accepted, and so is
//! every value the example scenarios and systems bind.

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Initial, ScalarVariableElement};
use fmi::traits::FmiImport;
use std::path::Path;
use vtol::Value;
use vtol::scenario::Scenario;
use vtol::ssd::SystemStructure;

/// Inputs that are clamped by the unit (motor saturation), so any finite value has a meaning.
const CLAMPED: [&str; 2] = ["motor_command[", "motor_voltage["];

/// The Real and Integer variables a master may set before initialization: parameters, inputs,
/// and the start values of exact states.
fn settable(imp: &Fmi2Import) -> Vec<(String, u32, ScalarVariableElement)> {
    imp.model_description()
        .get_model_variables()
        .filter(|v| {
            matches!(v.causality, Causality::Parameter | Causality::Input)
                || v.initial == Some(Initial::Exact)
        })
        .filter(|v| {
            matches!(
                v.elem,
                ScalarVariableElement::Real(_) | ScalarVariableElement::Integer(_)
            )
        })
        .map(|v| (v.name.clone(), v.value_reference, v.elem.clone()))
        .collect()
}

fn refused_naming(inst: &str, name: &str) -> bool {
    messages(inst)
        .iter()
        .any(|(l, m)| *l == log::Level::Error && m.contains(&format!("'{name}' = ")))
}

#[test]
fn absurd_values_are_refused_when_set_and_start_values_accepted() {
    for id in units() {
        let imp = import(&id);
        let label = format!("{id}_ranges");
        let mut inst: InstanceCS = imp.instantiate_cs(&label, false, true).unwrap();
        for (name, vr, elem) in settable(&imp) {
            match elem {
                ScalarVariableElement::Real(r) => {
                    if let Some(start) = r.start {
                        inst.set_real(&[vr], &[start]).unwrap_or_else(|e| {
                            panic!("{id}.{name}: start {start} refused: {e:?}")
                        });
                    }
                    if CLAMPED.iter().any(|c| name.starts_with(c)) {
                        continue;
                    }
                    for absurd in [1e308, -1e308] {
                        assert!(
                            inst.set_real(&[vr], &[absurd]).is_err(),
                            "{id}.{name} = {absurd} accepted"
                        );
                    }
                    assert!(refused_naming(&label, &name), "{id}.{name}: not named");
                }
                ScalarVariableElement::Integer(i) => {
                    let start = i.start.unwrap_or(0);
                    inst.set_integer(&[vr], &[start])
                        .unwrap_or_else(|e| panic!("{id}.{name}: start {start} refused: {e:?}"));
                }
                _ => unreachable!(),
            }
        }
    }
}

/// The cases found by fuzzing, each of which gave NaN outputs with fmi2OK.
#[test]
fn the_fuzzed_overflow_cases_are_refused_by_name() {
    for (id, name, value) in [
        ("wind", "turbulence_w20", 1e308),
        ("rate_controller", "max_rotor_speed", 5e-324),
        ("tailsitter_propulsion", "max_rotor_speed", 5e-324),
        ("tailsitter_aero", "velocity[1]", 1e308),
        ("tailsitter_aero", "wind[3]", -1e308),
        ("annular_wing_aero", "velocity[2]", -1e308),
        ("annular_wing_aero", "wind[1]", 1e308),
        ("annular_propellers", "velocity[3]", 1e308),
        ("annular_propellers", "wind[2]", -1e308),
    ] {
        let imp = import(id);
        let label = format!("{id}_fuzzed_{name}");
        let mut inst: InstanceCS = imp.instantiate_cs(&label, false, true).unwrap();
        assert!(
            inst.set_real(&[vr(&imp, name)], &[value]).is_err(),
            "{id}.{name} = {value} accepted"
        );
        assert!(
            refused_naming(&label, name),
            "{id}.{name}: {:?}",
            messages(&label)
        );
        let text = messages(&label).last().unwrap().1.clone();
        assert!(text.contains("outside its range"), "{text}");
    }
}

/// Sets `values` on a fresh instance of the FMU behind `source` (`resources/<id>.fmu`).
fn accepts(source: &str, values: &[(String, Value)], what: &str) {
    let id = Path::new(source).file_stem().unwrap().to_str().unwrap();
    let imp = import(id);
    let mut inst: InstanceCS = imp.instantiate_cs(what, false, true).unwrap();
    for (name, value) in values {
        let ok = match value {
            Value::Real(x) => inst.set_real(&[vr(&imp, name)], &[*x]).is_ok(),
            Value::Integer(n) => inst
                .set_integer(&[vr(&imp, name)], &[i32::try_from(*n).unwrap()])
                .is_ok(),
            Value::Boolean(_) | Value::String(_) => true,
        };
        assert!(
            ok,
            "{what}: {id}.{name} = {value:?} refused: {:?}",
            messages(what)
        );
    }
}

#[test]
fn every_example_binding_lies_inside_the_ranges() {
    let examples = workspace().join("examples");
    let mut checked = 0;
    for entry in std::fs::read_dir(examples.join("systems")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "ssd") {
            let system = SystemStructure::from_file(&path).unwrap();
            for c in &system.components {
                let values: Vec<_> = c
                    .parameters
                    .iter()
                    .map(|p| (p.name.clone(), p.value.clone()))
                    .collect();
                checked += values.len();
                accepts(&c.source, &values, &format!("{}_{}", system.name, c.name));
            }
        }
    }
    for entry in std::fs::read_dir(examples.join("scenarios")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let scenario = Scenario::load(&path).unwrap();
        let system = SystemStructure::from_file(&scenario.system_path()).unwrap();
        for c in &system.components {
            let prefix = format!("{}.", c.name);
            let values: Vec<_> = scenario
                .parameter_values()
                .into_iter()
                .filter_map(|(k, v)| k.strip_prefix(&prefix).map(|n| (n.to_string(), v)))
                .collect();
            checked += values.len();
            let stem = path.file_stem().unwrap().to_string_lossy();
            accepts(&c.source, &values, &format!("{stem}_{}", c.name));
        }
    }
    assert!(checked > 300, "only {checked} bindings found");
}
