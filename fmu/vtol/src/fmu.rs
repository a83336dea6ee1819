//! One imported FMU: the unpacked archive plus what the master needs from its
//! `modelDescription.xml`, in plain types.
//!
//! The `fmi` crate parses the model description, but its dependency lists lose the difference
//! between an absent `dependencies` attribute (the output depends on *all* inputs, FMI 2.0
//! §2.2.8) and an empty one (depends on none). Direct feedthrough decides the Gauss-Seidel order,
//! so `ModelStructure/Outputs` is read again here from the raw XML.

use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::Common;
use fmi::fmi2::schema::{Causality as SCausality, ScalarVariableElement};
use fmi::traits::FmiImport;

use crate::error::{Error, Result};
use crate::value::Value;

/// FMI 2 base type of a variable (Enumeration is set and read as Integer).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// The attribute text.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// One scalar variable.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub description: Option<String>,
}

/// An imported FMU with its model description digested.
pub struct Fmu {
    /// The `.fmu` file it came from.
    pub path: PathBuf,
    /// The unpacked archive and its parsed model description (owns the temporary directory,
    /// which must outlive every instance because it holds the binary and the resources).
    pub import: Fmi2Import,
    /// All variables in `ModelVariables` order (index + 1 is the FMI variable index).
    pub variables: Vec<Variable>,
    by_name: HashMap<String, usize>,
    /// For each output (variable index): the variable indices it depends on, `None` = all.
    output_dependencies: Vec<(usize, Option<Vec<usize>>)>,
    /// Log categories declared by the FMU.
    pub log_categories: Vec<String>,
    /// `DefaultExperiment` of the FMU: start, stop, step.
    pub default_start: Option<f64>,
    pub default_stop: Option<f64>,
    pub default_step: Option<f64>,
    /// Number of continuous states and event indicators (Model Exchange).
    pub num_states: usize,
    pub num_event_indicators: usize,
    pub has_co_simulation: bool,
    pub has_model_exchange: bool,
    pub model_name: String,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.path)
            .field("model_name", &self.model_name)
            .field("variables", &self.variables.len())
            .finish()
    }
}

impl Fmu {
    /// Unpack and read an FMU.
    pub fn load(path: &Path) -> Result<Fmu> {
        let ferr = |m: String| Error::FmuImport {
            path: path.to_path_buf(),
            message: m,
        };
        if !path.is_file() {
            return Err(ferr("file not found".into()));
        }
        let import: Fmi2Import =
            fmi::import::from_path(path).map_err(|e| ferr(fmi_error_text(&e)))?;
        Self::from_import(import, path)
    }

    /// Import an FMU held in memory (a member of a `.ssp`); `path` names it in errors.
    pub fn from_bytes(bytes: Vec<u8>, path: &Path) -> Result<Fmu> {
        let import: Fmi2Import =
            fmi::import::new(std::io::Cursor::new(bytes)).map_err(|e| Error::FmuImport {
                path: path.to_path_buf(),
                message: fmi_error_text(&e),
            })?;
        Self::from_import(import, path)
    }

    fn from_import(import: Fmi2Import, path: &Path) -> Result<Fmu> {
        let ferr = |m: String| Error::FmuImport {
            path: path.to_path_buf(),
            message: m,
        };
        let md = import.model_description();
        if !md.fmi_version.starts_with("2.") {
            return Err(ferr(format!(
                "fmiVersion '{}' is not supported (FMI 2.0 expected)",
                md.fmi_version
            )));
        }
        let mut variables = Vec::with_capacity(md.model_variables.variables.len());
        let mut by_name = HashMap::new();
        for (i, v) in md.model_variables.variables.iter().enumerate() {
            let ty = match &v.elem {
                ScalarVariableElement::Real(_) => VarType::Real,
                ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                    VarType::Integer
                }
                ScalarVariableElement::Boolean(_) => VarType::Boolean,
                ScalarVariableElement::String => VarType::String,
            };
            let causality = match v.causality {
                SCausality::Parameter => Causality::Parameter,
                SCausality::CalculatedParameter => Causality::CalculatedParameter,
                SCausality::Input => Causality::Input,
                SCausality::Output => Causality::Output,
                SCausality::Local => Causality::Local,
                SCausality::Independent => Causality::Independent,
            };
            by_name.insert(v.name.clone(), i);
            variables.push(Variable {
                name: v.name.clone(),
                value_reference: v.value_reference,
                ty,
                causality,
                description: v.description.clone(),
            });
        }
        let xml_path = import.archive_path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path).map_err(|e| ferr(e.to_string()))?;
        let raw_outputs = read_output_dependencies(&xml).map_err(ferr)?;
        let mut output_dependencies = Vec::with_capacity(raw_outputs.len());
        for (index, deps) in raw_outputs {
            let idx = (index as usize)
                .checked_sub(1)
                .filter(|&i| i < variables.len())
                .ok_or_else(|| ferr(format!("ModelStructure/Outputs: bad index {index}")))?;
            let deps = match deps {
                None => None,
                Some(list) => Some(
                    list.into_iter()
                        .map(|d| {
                            (d as usize)
                                .checked_sub(1)
                                .filter(|&i| i < variables.len())
                                .ok_or_else(|| {
                                    ferr(format!(
                                        "ModelStructure/Outputs: bad dependency index {d}"
                                    ))
                                })
                        })
                        .collect::<Result<Vec<_>>>()?,
                ),
            };
            output_dependencies.push((idx, deps));
        }
        let log_categories = md
            .log_categories
            .as_ref()
            .map(|c| c.categories.iter().map(|c| c.name.clone()).collect())
            .unwrap_or_default();
        let de = md.default_experiment.as_ref();
        Ok(Fmu {
            path: path.to_path_buf(),
            default_start: de.and_then(|d| d.start_time),
            default_stop: de.and_then(|d| d.stop_time),
            default_step: de.and_then(|d| d.step_size),
            num_states: md.num_states(),
            num_event_indicators: md.num_event_indicators(),
            has_co_simulation: md.co_simulation.is_some(),
            has_model_exchange: md.model_exchange.is_some(),
            model_name: md.model_name.clone(),
            variables,
            by_name,
            output_dependencies,
            log_categories,
            import,
        })
    }

    /// Index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.index_of(name).map(|i| &self.variables[i])
    }

    /// Each start value with its variable; an unknown name is an error naming it and the FMU.
    pub fn start_variables<'a>(
        &self,
        start_values: &'a [(String, Value)],
    ) -> Result<Vec<(&Variable, &'a Value)>> {
        start_values
            .iter()
            .map(|(n, v)| {
                let var = self.variable(n).ok_or_else(|| {
                    Error::Config(format!(
                        "'{n}': {} has no such variable",
                        self.path.display()
                    ))
                })?;
                Ok((var, v))
            })
            .collect()
    }

    /// Indices of the outputs, in declaration order.
    pub fn outputs(&self) -> impl Iterator<Item = usize> + '_ {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i)
    }

    /// Whether output `output` depends directly on input `input` (direct feedthrough). An
    /// output missing from `ModelStructure/Outputs` is taken to depend on everything, the safe
    /// assumption for ordering.
    pub fn feedthrough(&self, output: usize, input: usize) -> bool {
        match self.output_dependencies.iter().find(|(o, _)| *o == output) {
            Some((_, Some(deps))) => deps.contains(&input),
            Some((_, None)) | None => true,
        }
    }

    /// Whether any of `outputs` depends directly on any of `inputs` (variable indices).
    pub fn any_feedthrough(&self, outputs: &[usize], inputs: &[usize]) -> bool {
        outputs
            .iter()
            .any(|&o| inputs.iter().any(|&i| self.feedthrough(o, i)))
    }

    /// The log categories worth switching on so that errors and warnings reach the logger
    /// without the per-step chatter of `logAll`.
    pub fn error_categories(&self) -> Vec<&str> {
        self.log_categories
            .iter()
            .map(String::as_str)
            .filter(|c| {
                matches!(
                    *c,
                    "logStatusError" | "logStatusWarning" | "logStatusFatal" | "logStatusDiscard"
                )
            })
            .collect()
    }
}

/// `fmi::Error` prints its variant, which for schema failures hides the detail; add the source.
pub(crate) fn fmi_error_text(e: &fmi::Error) -> String {
    use std::error::Error as _;
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(inner) = src {
        let t = inner.to_string();
        if !s.contains(&t) {
            s.push_str(": ");
            s.push_str(&t);
        }
        src = inner.source();
    }
    s
}

/// `(index, dependencies)` of each `ModelStructure/Outputs/Unknown`; `None` when the
/// attribute is absent.
#[allow(clippy::type_complexity)]
fn read_output_dependencies(
    xml: &str,
) -> std::result::Result<Vec<(u32, Option<Vec<u32>>)>, String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut in_structure = false;
    let mut in_outputs = false;
    let mut out = Vec::new();
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        match ev {
            Event::Start(e) => match e.local_name().as_ref() {
                b"ModelStructure" => in_structure = true,
                b"Outputs" if in_structure => in_outputs = true,
                b"Unknown" if in_outputs => out.push(unknown_attrs(&e)?),
                _ => {}
            },
            Event::Empty(e) if in_outputs && e.local_name().as_ref() == b"Unknown" => {
                out.push(unknown_attrs(&e)?);
            }
            Event::End(e) => match e.local_name().as_ref() {
                b"ModelStructure" => in_structure = false,
                b"Outputs" => in_outputs = false,
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(out)
}

fn unknown_attrs(
    e: &quick_xml::events::BytesStart<'_>,
) -> std::result::Result<(u32, Option<Vec<u32>>), String> {
    let mut index = None;
    let mut deps = None;
    for a in e.attributes() {
        let a = a.map_err(|e| format!("modelDescription.xml: {e}"))?;
        let val = String::from_utf8_lossy(&a.value).into_owned();
        match a.key.as_ref() {
            b"index" => {
                index = Some(
                    val.trim()
                        .parse::<u32>()
                        .map_err(|_| format!("Unknown index '{val}'"))?,
                )
            }
            b"dependencies" => {
                deps = Some(
                    val.split_whitespace()
                        .map(|d| {
                            d.parse::<u32>()
                                .map_err(|_| format!("Unknown dependencies '{val}'"))
                        })
                        .collect::<std::result::Result<Vec<_>, _>>()?,
                )
            }
            _ => {}
        }
    }
    Ok((index.ok_or("Unknown without index")?, deps))
}

/// Apply one start value to an instance, coerced to the variable's type. Used before
/// initialization, so one call per value is fine.
pub(crate) fn set_start_value<I: Common>(
    instance: &mut I,
    var: &Variable,
    value: &Value,
) -> std::result::Result<(), String> {
    let vr = [var.value_reference];
    let bad = || {
        format!(
            "value {value} does not fit variable '{}' of type {:?}",
            var.name, var.ty
        )
    };
    let status = match var.ty {
        VarType::Real => {
            let x = value.to_real().ok_or_else(bad)?;
            instance.set_real(&vr, &[x]).map(|_| ())
        }
        VarType::Integer => {
            let x = value.to_integer().ok_or_else(bad)?;
            instance.set_integer(&vr, &[x]).map(|_| ())
        }
        VarType::Boolean => {
            let x = value.to_boolean().ok_or_else(bad)?;
            instance.set_boolean(&vr, &[x as i32]).map(|_| ())
        }
        VarType::String => {
            let s = CString::new(value.to_text())
                .map_err(|_| format!("string for '{}' contains a NUL byte", var.name))?;
            instance.set_string(&vr, &[s])
        }
    };
    status.map_err(|e| format!("setting '{}' = {value} failed ({e:?})", var.name))
}
