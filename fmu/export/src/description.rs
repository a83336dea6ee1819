//! A validated [`ModelInfo`]: lookup tables for the API and the generated modelDescription.xml.

use crate::model::{Causality, Initial, Kind, ModelInfo, Variability, Variable, Vr};
use serde::Serialize;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::ops::Range;

/// Which array of the value store a variable lives in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// No variable at this value reference (in [`Description`]'s dense tables).
const NONE: u32 = u32::MAX;
/// Largest value reference a unit may declare.
const MAX_VR: Vr = 65_535;

/// The compiled declaration of a unit, shared (read-only) by all its instances.
#[derive(Debug)]
pub struct Description {
    pub info: ModelInfo,
    pub guid: String,
    /// Value reference → index into `info.variables` (unique across types).
    by_vr: HashMap<Vr, usize>,
    /// The same per type as a dense table indexed by value reference (`NONE` where there is no
    /// variable): the get/set path of a unit with hundreds of connectors (the MPC preview) is a
    /// few array reads per value, not a hash per value.
    dense: [Vec<u32>; 4],
    /// Value references of the continuous states, in state order.
    pub states: Vec<Vr>,
    /// Value references of the state derivatives, in the same order.
    pub derivatives: Vec<Vr>,
    /// Nominal values of the states.
    pub state_nominals: Vec<f64>,
    /// The 64-bit checksum of the GUID, the identity in the header of in-memory FMU states.
    pub guid_hash: u64,
    /// Every Real the unit computes (outputs, locals with the states and derivatives,
    /// calculated parameters) as runs of consecutive value references: what the finiteness
    /// check after an evaluation and at the end of a Co-Simulation step scans (inputs and
    /// parameters are checked when they are set).
    pub computed: Vec<Range<usize>>,
    /// The states alone, checked after every RK4 substep but the last of a step's segment.
    pub state_runs: Vec<Range<usize>>,
    /// Lengths of the value store's Real, Integer, Boolean and String arrays.
    pub shape: [usize; 4],
    xml: String,
}

/// Sorted, deduplicated value references as runs `a..b` of consecutive ones.
fn runs(mut vrs: Vec<Vr>) -> Vec<Range<usize>> {
    vrs.sort_unstable();
    vrs.dedup();
    let mut out: Vec<Range<usize>> = Vec::new();
    for vr in vrs.into_iter().map(|v| v as usize) {
        match out.last_mut() {
            Some(r) if r.end == vr => r.end = vr + 1,
            _ => out.push(vr..vr + 1),
        }
    }
    out
}

pub(crate) fn var_type(v: &Variable) -> VarType {
    match v.kind {
        Kind::Real { .. } => VarType::Real,
        Kind::Integer { .. } => VarType::Integer,
        Kind::Boolean { .. } => VarType::Boolean,
        Kind::String { .. } => VarType::String,
    }
}

impl Description {
    /// Validate the declaration and derive everything from it. An `Err` names the problem.
    pub fn build(info: ModelInfo) -> Result<Self, String> {
        let h = info.max_internal_step;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "max_internal_step = {h} must be finite and > 0 (s)"
            ));
        }
        let mut lookup = HashMap::new();
        let mut vrs = HashMap::new();
        let mut names = HashSet::new();
        for (i, v) in info.variables.iter().enumerate() {
            if !names.insert(v.name.clone()) {
                return Err(format!("duplicate variable name '{}'", v.name));
            }
            // Unique across types too: a dependency list names a value reference alone.
            if let Some(other) = vrs.insert(v.vr, i) {
                return Err(format!(
                    "value reference {} of '{}' is also that of '{}'",
                    v.vr, v.name, info.variables[other].name
                ));
            }
            lookup.insert((var_type(v), v.vr), i);
            if v.vr > MAX_VR {
                return Err(format!(
                    "'{}': value reference {} above {MAX_VR} (the lookup tables are dense)",
                    v.name, v.vr
                ));
            }
            if v.description.is_empty() {
                return Err(format!("variable '{}' has no description", v.name));
            }
            if let Some(u) = v.unit()
                && unit_base(u).is_none()
            {
                return Err(format!("variable '{}': unknown unit '{u}'", v.name));
            }
        }
        let real = |vr: Vr| {
            lookup
                .get(&(VarType::Real, vr))
                .map(|&i| &info.variables[i])
        };
        let mut states = Vec::new();
        let mut derivatives = Vec::new();
        let mut state_nominals = Vec::new();
        for v in &info.variables {
            if let Some(s) = v.derivative_of() {
                let state = real(s).ok_or_else(|| {
                    format!(
                        "'{}' is the derivative of unknown value reference {s}",
                        v.name
                    )
                })?;
                states.push(s);
                derivatives.push(v.vr);
                state_nominals.push(match state.kind {
                    Kind::Real { nominal, .. } => nominal.unwrap_or(1.0),
                    _ => 1.0,
                });
            }
        }
        let state_set: HashSet<Vr> = states.iter().copied().collect();
        for v in &info.variables {
            let needs_deps = v.causality == Causality::Output || v.derivative_of().is_some();
            match (&v.depends_on, needs_deps) {
                (None, true) => {
                    return Err(format!("'{}' must declare its dependencies", v.name));
                }
                (Some(deps), _) => {
                    for d in deps {
                        let ok = vrs.get(d).is_some_and(|&i| {
                            info.variables[i].causality == Causality::Input || state_set.contains(d)
                        });
                        if !ok {
                            return Err(format!(
                                "'{}' depends on value reference {d}, which is neither an input nor a state",
                                v.name
                            ));
                        }
                    }
                }
                _ => {}
            }
        }
        let guid = guid(&info);
        let guid_hash = crate::state::checksum(guid.as_bytes());
        let computed_vrs: Vec<Vr> = info
            .variables
            .iter()
            .filter(|v| {
                v.is_real()
                    && matches!(
                        v.causality,
                        Causality::Output | Causality::Local | Causality::CalculatedParameter
                    )
            })
            .map(|v| v.vr)
            .chain(states.iter().copied())
            .collect();
        let shape = crate::Values::from_starts(&info).shape();
        let state_runs = runs(states.clone());
        let mut dense: [Vec<u32>; 4] = Default::default();
        for (&(ty, vr), &i) in &lookup {
            let table = &mut dense[ty as usize];
            if table.len() <= vr as usize {
                table.resize(vr as usize + 1, NONE);
            }
            table[vr as usize] = i as u32;
        }
        let mut d = Description {
            info,
            guid,
            by_vr: vrs,
            dense,
            states,
            derivatives,
            state_nominals,
            guid_hash,
            computed: runs(computed_vrs),
            state_runs,
            shape,
            xml: String::new(),
        };
        d.xml = d.render_xml()?;
        Ok(d)
    }

    /// The variable of `ty` at `vr`.
    pub fn variable(&self, ty: VarType, vr: Vr) -> Option<&Variable> {
        match self.dense[ty as usize].get(vr as usize) {
            Some(&i) if i != NONE => Some(&self.info.variables[i as usize]),
            _ => None,
        }
    }

    pub fn model_description_xml(&self) -> &str {
        &self.xml
    }

    /// 1-based index of a variable in `<ModelVariables>` (value references are unique across
    /// types, checked in [`Description::build`]).
    fn index_of(&self, vr: Vr) -> usize {
        self.by_vr.get(&vr).map_or(0, |i| i + 1)
    }

    fn render_xml(&self) -> Result<String, String> {
        let info = &self.info;
        let mut units: BTreeMap<&str, ()> = BTreeMap::new();
        for v in &info.variables {
            if let Some(u) = v.unit() {
                units.insert(unit_name(u), ());
            }
        }
        let unit_definitions = UnitDefinitions {
            unit: units
                .keys()
                .map(|u| {
                    let (base, displays) = unit_base(u).expect("checked in build");
                    XUnit {
                        name: u.to_string(),
                        base_unit: base,
                        display_unit: displays
                            .iter()
                            .map(|(n, f)| XDisplayUnit {
                                name: n.to_string(),
                                factor: num(*f),
                            })
                            .collect(),
                    }
                })
                .collect(),
        };
        let scalar_variables = info
            .variables
            .iter()
            .map(|v| self.scalar_variable(v))
            .collect();

        let deps = |list: &Option<Vec<Vr>>| -> Option<String> {
            list.as_ref().map(|l| {
                let mut idx: Vec<usize> = l.iter().map(|vr| self.index_of(*vr)).collect();
                idx.sort_unstable();
                idx.dedup();
                idx.iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            })
        };
        let outputs: Vec<XUnknown> = info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, v)| XUnknown {
                index: i + 1,
                dependencies: deps(&v.depends_on),
            })
            .collect();
        let derivatives: Vec<XUnknown> = self
            .derivatives
            .iter()
            .map(|vr| {
                let v = self.variable(VarType::Real, *vr).expect("derivative");
                XUnknown {
                    index: self.index_of(*vr),
                    dependencies: deps(&v.depends_on),
                }
            })
            .collect();
        // Initial unknowns (FMI 2.0 §3.3.1): calculated/approx outputs, calculated parameters,
        // and the state derivatives. In Initialization Mode they depend on the inputs and
        // exact states they depend on at run time, and on the parameters.
        let parameters: Vec<Vr> = info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.is_real())
            .map(|v| v.vr)
            .collect();
        let initial_unknowns: Vec<XUnknown> = info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                (v.causality == Causality::Output
                    && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                    || v.causality == Causality::CalculatedParameter
                    || v.derivative_of().is_some()
            })
            .map(|(i, v)| {
                let mut d = v.depends_on.clone().unwrap_or_default();
                d.extend(&parameters);
                XUnknown {
                    index: i + 1,
                    dependencies: deps(&Some(d)),
                }
            })
            .collect();
        let non_empty = |v: Vec<XUnknown>| (!v.is_empty()).then_some(XUnknowns { unknown: v });
        let de = info.default_experiment;
        let md = ModelDescription {
            fmi_version: "2.0",
            model_name: info.model_identifier.to_string(),
            guid: self.guid.clone(),
            description: info.description.to_string(),
            generation_tool: concat!("vtol-fmu ", env!("CARGO_PKG_VERSION")),
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT OR Apache-2.0",
            variable_naming_convention: "structured",
            number_of_event_indicators: 0,
            model_exchange: XModelExchange {
                model_identifier: info.model_identifier.to_string(),
                needs_execution_tool: false,
                completed_integrator_step_not_needed: true,
                can_be_instantiated_only_once_per_process: false,
                can_not_use_memory_management_functions: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                provides_directional_derivative: info.directional_derivatives,
            },
            co_simulation: XCoSimulation {
                model_identifier: info.model_identifier.to_string(),
                needs_execution_tool: false,
                can_handle_variable_communication_step_size: true,
                can_interpolate_inputs: false,
                max_output_derivative_order: 0,
                can_run_asynchronuously: false,
                can_be_instantiated_only_once_per_process: false,
                can_not_use_memory_management_functions: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                provides_directional_derivative: info.directional_derivatives,
            },
            unit_definitions,
            log_categories: XLogCategories {
                category: crate::log::CATEGORIES
                    .iter()
                    .map(|(n, d)| XCategory {
                        name: n,
                        description: d,
                    })
                    .collect(),
            },
            default_experiment: XDefaultExperiment {
                start_time: num(de.start_time),
                stop_time: num(de.stop_time),
                tolerance: num(de.tolerance),
                step_size: num(de.step_size),
            },
            model_variables: XModelVariables {
                scalar_variable: scalar_variables,
            },
            model_structure: XModelStructure {
                outputs: non_empty(outputs),
                derivatives: non_empty(derivatives),
                initial_unknowns: non_empty(initial_unknowns),
            },
        };
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
            .map_err(|e| e.to_string())?;
        ser.indent(' ', 2);
        md.serialize(ser).map_err(|e| e.to_string())?;
        Ok(format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
        ))
    }

    fn scalar_variable(&self, v: &Variable) -> XScalarVariable {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        };
        let variability = match v.variability {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let initial = v.initial.map(|i| match i {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        });
        // Start values are required for inputs and exact/approx variables, and forbidden for
        // calculated ones (FMI 2.0 §2.2.7).
        let with_start = v.causality == Causality::Input
            || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
        let mut sv = XScalarVariable {
            name: v.name.clone(),
            value_reference: v.vr,
            description: v.description.clone(),
            causality,
            variability,
            initial,
            real: None,
            integer: None,
            boolean: None,
            string: None,
        };
        match &v.kind {
            Kind::Real {
                start,
                unit,
                display_unit,
                min,
                max,
                nominal,
                derivative_of,
            } => {
                sv.real = Some(XReal {
                    declared_unit: unit_name(unit).to_string(),
                    display_unit: display_unit.map(str::to_string),
                    start: with_start.then(|| num(start.unwrap_or(0.0))),
                    min: min.map(num),
                    max: max.map(num),
                    nominal: nominal.map(num),
                    derivative: derivative_of.map(|s| self.index_of(s)),
                })
            }
            Kind::Integer { start, min, max } => {
                sv.integer = Some(XInteger {
                    start: with_start.then(|| start.unwrap_or(0).to_string()),
                    min: min.map(|s| s.to_string()),
                    max: max.map(|s| s.to_string()),
                })
            }
            Kind::Boolean { start } => {
                sv.boolean = Some(XBoolean {
                    start: with_start.then(|| start.unwrap_or(false).to_string()),
                })
            }
            Kind::String { start } => {
                sv.string = Some(XString {
                    start: with_start.then(|| start.clone().unwrap_or_default()),
                })
            }
        }
        sv
    }
}

fn num(x: f64) -> String {
    format!("{x:?}")
}

/// Dimensionless variables are declared with unit "" and written as "1".
fn unit_name(u: &str) -> &str {
    if u.is_empty() { "1" } else { u }
}

/// SI base-unit exponents (`<BaseUnit>`) and display units of the units the units use.
fn unit_base(u: &str) -> Option<(XBaseUnit, &'static [(&'static str, f64)])> {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    let b = XBaseUnit::default();
    let (base, displays): (XBaseUnit, &'static [(&'static str, f64)]) = match unit_name(u) {
        "1" => (b, &[]),
        "m" => (XBaseUnit { m: Some(1), ..b }, &[]),
        "m2" => (XBaseUnit { m: Some(2), ..b }, &[]),
        "s" => (XBaseUnit { s: Some(1), ..b }, &[("ms", 1e3)]),
        "Hz" => (XBaseUnit { s: Some(-1), ..b }, &[]),
        "1/s" => (XBaseUnit { s: Some(-1), ..b }, &[]),
        "1/s2" => (XBaseUnit { s: Some(-2), ..b }, &[]),
        "1/s3" => (XBaseUnit { s: Some(-3), ..b }, &[]),
        "kg" => (XBaseUnit { kg: Some(1), ..b }, &[]),
        "m/s" => (
            XBaseUnit {
                m: Some(1),
                s: Some(-1),
                ..b
            },
            &[],
        ),
        "m/s2" => (
            XBaseUnit {
                m: Some(1),
                s: Some(-2),
                ..b
            },
            &[],
        ),
        "m/s3" => (
            XBaseUnit {
                m: Some(1),
                s: Some(-3),
                ..b
            },
            &[],
        ),
        "m/s4" => (
            XBaseUnit {
                m: Some(1),
                s: Some(-4),
                ..b
            },
            &[],
        ),
        "m2/s2" => (
            XBaseUnit {
                m: Some(2),
                s: Some(-2),
                ..b
            },
            &[],
        ),
        "m2/s3" => (
            XBaseUnit {
                m: Some(2),
                s: Some(-3),
                ..b
            },
            &[],
        ),
        "kg/m3" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(-3),
                ..b
            },
            &[],
        ),
        "kg.m2" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                ..b
            },
            &[],
        ),
        "N" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(1),
                s: Some(-2),
                ..b
            },
            &[],
        ),
        "N.m" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-2),
                ..b
            },
            &[],
        ),
        "N.m.s" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-1),
                ..b
            },
            &[],
        ),
        "N.m.s2" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                ..b
            },
            &[],
        ),
        "N.s2" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(1),
                ..b
            },
            &[],
        ),
        "W" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-3),
                ..b
            },
            &[],
        ),
        "V" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-3),
                a: Some(-1),
                ..b
            },
            &[],
        ),
        "A" => (XBaseUnit { a: Some(1), ..b }, &[]),
        // Motor torque / back-EMF constant, N·m/A = V·s/rad.
        "N.m/A" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-2),
                a: Some(-1),
                ..b
            },
            &[],
        ),
        "Ohm" => (
            XBaseUnit {
                kg: Some(1),
                m: Some(2),
                s: Some(-3),
                a: Some(-2),
                ..b
            },
            &[],
        ),
        "s/rad" => (
            XBaseUnit {
                s: Some(1),
                rad: Some(-1),
                ..b
            },
            &[],
        ),
        "1/rad" => (XBaseUnit { rad: Some(-1), ..b }, &[]),
        "s2/rad" => (
            XBaseUnit {
                s: Some(2),
                rad: Some(-1),
                ..b
            },
            &[],
        ),
        "rad" => (XBaseUnit { rad: Some(1), ..b }, &[("deg", DEG)]),
        "rad/s" => (
            XBaseUnit {
                rad: Some(1),
                s: Some(-1),
                ..b
            },
            &[("deg/s", DEG), ("rpm", 30.0 / std::f64::consts::PI)],
        ),
        "rad/s2" => (
            XBaseUnit {
                rad: Some(1),
                s: Some(-2),
                ..b
            },
            &[("deg/s2", DEG)],
        ),
        _ => return None,
    };
    Some((base, displays))
}

fn guid(info: &ModelInfo) -> String {
    // Name-based (v5) UUID of everything that defines the interface: a changed variable list
    // gives a new GUID, the same build always the same one.
    let mut key = format!("{}|{}", info.model_identifier, env!("CARGO_PKG_VERSION"));
    for v in &info.variables {
        key.push_str(&format!(
            "|{}:{}:{:?}:{:?}:{:?}",
            v.name, v.vr, v.causality, v.variability, v.kind
        ));
    }
    format!(
        "{{{}}}",
        uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, key.as_bytes())
    )
}

// ---- XML schema (FMI 2.0 fmiModelDescription), serialized with quick-xml ----

#[derive(Serialize)]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@license")]
    license: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "ModelExchange")]
    model_exchange: XModelExchange,
    #[serde(rename = "CoSimulation")]
    co_simulation: XCoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: XLogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: XDefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: XModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: XModelStructure,
}

#[derive(Serialize)]
struct XModelExchange {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct XCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    unit: Vec<XUnit>,
}

#[derive(Serialize)]
struct XUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base_unit: XBaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display_unit: Vec<XDisplayUnit>,
}

#[derive(Serialize, Default, Clone, Copy, Debug)]
struct XBaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
}

#[derive(Serialize)]
struct XDisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: String,
}

#[derive(Serialize)]
struct XLogCategories {
    #[serde(rename = "Category")]
    category: Vec<XCategory>,
}

#[derive(Serialize)]
struct XCategory {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct XDefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@tolerance")]
    tolerance: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

#[derive(Serialize)]
struct XModelVariables {
    #[serde(rename = "ScalarVariable")]
    scalar_variable: Vec<XScalarVariable>,
}

#[derive(Serialize)]
struct XScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: Vr,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<XReal>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<XInteger>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<XBoolean>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    string: Option<XString>,
}

#[derive(Serialize)]
struct XReal {
    #[serde(rename = "@unit")]
    declared_unit: String,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<String>,
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<usize>,
}

#[derive(Serialize)]
struct XInteger {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
}

#[derive(Serialize)]
struct XBoolean {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct XString {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct XModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<XUnknowns>,
    #[serde(rename = "Derivatives", skip_serializing_if = "Option::is_none")]
    derivatives: Option<XUnknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<XUnknowns>,
}

#[derive(Serialize)]
struct XUnknowns {
    #[serde(rename = "Unknown")]
    unknown: Vec<XUnknown>,
}

#[derive(Serialize)]
struct XUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}
