//! What a unit declares: its variables, states, default experiment and resources.
//!
//! A unit builds a [`ModelInfo`] once; the export layer derives the modelDescription.xml, the
//! value store and every check of the FMI API from it, so the two can never disagree.

use crate::ffi::ValueReference;

pub type Vr = ValueReference;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The type of a variable and its start value.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    Real {
        start: Option<f64>,
        unit: &'static str,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
        /// For a state derivative: the value reference of its state.
        derivative_of: Option<Vr>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

/// One scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: Vr,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind,
    /// For outputs and derivatives: the inputs and states they depend on
    /// (`ModelStructure` dependencies). `None` is an error at build time for those.
    pub depends_on: Option<Vec<Vr>>,
    /// The array this scalar is an element of (FMI 2 scalarizes arrays as `name[i]` or
    /// `name[j,i]`; FMI 3 declares the array once, at the value reference of its first element).
    pub array: Option<ArrayElement>,
}

/// Where a scalar sits in its array variable.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayElement {
    /// The array's name (`position`, `der(position)`).
    pub name: String,
    /// Its dimensions: `[n]` for a vector, `[rows, cols]` for a matrix (row-major).
    pub dims: Vec<usize>,
    /// This element's 0-based position in row-major order.
    pub index: usize,
    /// The array's description, without the component suffix.
    pub description: String,
}

impl Variable {
    pub fn type_name(&self) -> &'static str {
        match self.kind {
            Kind::Real { .. } => "Real",
            Kind::Integer { .. } => "Integer",
            Kind::Boolean { .. } => "Boolean",
            Kind::String { .. } => "String",
        }
    }

    pub fn is_real(&self) -> bool {
        matches!(self.kind, Kind::Real { .. })
    }

    pub fn derivative_of(&self) -> Option<Vr> {
        match self.kind {
            Kind::Real { derivative_of, .. } => derivative_of,
            _ => None,
        }
    }

    pub fn unit(&self) -> Option<&'static str> {
        match self.kind {
            Kind::Real { unit, .. } => Some(unit),
            _ => None,
        }
    }

    /// Bounds of a Real or Integer variable, for range checks on set.
    pub fn bounds(&self) -> (Option<f64>, Option<f64>) {
        match self.kind {
            Kind::Real { min, max, .. } => (min, max),
            Kind::Integer { min, max, .. } => (min.map(f64::from), max.map(f64::from)),
            _ => (None, None),
        }
    }
}

/// Builder for a Real variable (or, with [`Builder::vector`], a scalarized vector of them).
#[derive(Clone, Debug)]
pub struct Builder {
    var: Variable,
    starts: Option<Vec<f64>>,
    len: Option<usize>,
    /// Columns of a matrix variable `name[j,i]` (row-major value references).
    cols: Option<usize>,
    component_names: Option<&'static [&'static str]>,
    /// Element-wise dependencies: element `i` also depends on element `i` of each.
    each: Vec<crate::declare::Span>,
}

/// A Real variable `name` at value reference `vr` with unit `unit`. Causality defaults to local.
pub fn real(name: &str, vr: Vr, unit: &'static str) -> Builder {
    Builder {
        var: Variable {
            name: name.to_string(),
            vr,
            description: String::new(),
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Real {
                start: None,
                unit,
                display_unit: None,
                min: None,
                max: None,
                nominal: None,
                derivative_of: None,
            },
            depends_on: None,
            array: None,
        },
        starts: None,
        len: None,
        cols: None,
        component_names: None,
        each: Vec::new(),
    }
}

/// An Integer parameter.
pub fn integer(name: &str, vr: Vr, start: i32) -> Builder {
    let mut b = real(name, vr, "");
    b.var.kind = Kind::Integer {
        start: Some(start),
        min: None,
        max: None,
    };
    b.parameter()
}

/// A Boolean parameter.
pub fn boolean(name: &str, vr: Vr, start: bool) -> Builder {
    let mut b = real(name, vr, "");
    b.var.kind = Kind::Boolean { start: Some(start) };
    b.parameter()
}

/// A String parameter (file names and the like).
pub fn string(name: &str, vr: Vr, start: &str) -> Builder {
    let mut b = real(name, vr, "");
    b.var.kind = Kind::String {
        start: Some(start.to_string()),
    };
    b.parameter()
}

impl Builder {
    pub fn describe(mut self, text: &str) -> Self {
        self.var.description = text.to_string();
        self
    }
    /// Input, continuous, start value required.
    pub fn input(mut self) -> Self {
        self.var.causality = Causality::Input;
        self.var.variability = if self.var.is_real() {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        self.var.initial = None;
        self
    }
    /// Output computed from states and inputs (initial calculated).
    pub fn output(mut self) -> Self {
        self.var.causality = Causality::Output;
        self.var.variability = if self.var.is_real() {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        self.var.initial = Some(Initial::Calculated);
        self
    }
    /// Discrete-time output (held between samples), initial calculated.
    pub fn discrete_output(mut self) -> Self {
        self.var.causality = Causality::Output;
        self.var.variability = Variability::Discrete;
        self.var.initial = Some(Initial::Calculated);
        self
    }
    /// Output that is a continuous state: its start value is the initial state.
    pub fn state_output(mut self) -> Self {
        self.var.causality = Causality::Output;
        self.var.variability = Variability::Continuous;
        self.var.initial = Some(Initial::Exact);
        self
    }
    /// Fixed parameter.
    pub fn parameter(mut self) -> Self {
        self.var.causality = Causality::Parameter;
        self.var.variability = Variability::Fixed;
        self.var.initial = Some(Initial::Exact);
        self
    }
    /// The time derivative of the state at `state` (a local, calculated variable).
    pub fn derivative_of(mut self, state: Vr) -> Self {
        self.var.causality = Causality::Local;
        self.var.variability = Variability::Continuous;
        self.var.initial = Some(Initial::Calculated);
        if let Kind::Real { derivative_of, .. } = &mut self.var.kind {
            *derivative_of = Some(state);
        }
        self
    }
    pub fn start(mut self, value: f64) -> Self {
        match &mut self.var.kind {
            Kind::Real { start, .. } => *start = Some(value),
            Kind::Integer { start, .. } => *start = Some(value as i32),
            Kind::Boolean { start } => *start = Some(value != 0.0),
            Kind::String { .. } => {}
        }
        self
    }
    pub fn min(mut self, value: f64) -> Self {
        match &mut self.var.kind {
            Kind::Real { min, .. } => *min = Some(value),
            Kind::Integer { min, .. } => *min = Some(value as i32),
            _ => {}
        }
        self
    }
    pub fn max(mut self, value: f64) -> Self {
        match &mut self.var.kind {
            Kind::Real { max, .. } => *max = Some(value),
            Kind::Integer { max, .. } => *max = Some(value as i32),
            _ => {}
        }
        self
    }
    pub fn nominal(mut self, value: f64) -> Self {
        if let Kind::Real { nominal, .. } = &mut self.var.kind {
            *nominal = Some(value);
        }
        self
    }
    pub fn display_unit(mut self, unit: &'static str) -> Self {
        if let Kind::Real { display_unit, .. } = &mut self.var.kind {
            *display_unit = Some(unit);
        }
        self
    }
    /// The inputs and states this output or derivative depends on (value references).
    pub fn depends_on(mut self, vrs: impl IntoIterator<Item = Vr>) -> Self {
        self.var.depends_on = Some(vrs.into_iter().collect());
        self
    }
    /// Make this a vector of `n` scalars `name[1]..name[n]` at `vr..vr+n` (ARCHITECTURE.md §3.4).
    pub fn vector(mut self, n: usize) -> Self {
        self.len = Some(n);
        self
    }
    /// Make this a `rows × cols` matrix of scalars `name[j,i]` (1-based, row-major from `vr`).
    pub fn matrix(mut self, rows: usize, cols: usize) -> Self {
        self.len = Some(rows * cols);
        self.cols = Some(cols);
        self
    }
    /// Per-component start values of a vector.
    pub fn starts(mut self, values: &[f64]) -> Self {
        self.len = Some(values.len());
        self.starts = Some(values.to_vec());
        self
    }
    /// Names of the vector components for the descriptions (e.g. `["north", "east", "down"]`).
    pub fn components(mut self, names: &'static [&'static str]) -> Self {
        self.component_names = Some(names);
        self
    }

    /// Everything a [`Var`](crate::declare::Var) declares, applied to the builder of its type.
    pub(crate) fn with_declaration(mut self, d: &crate::declare::Var) -> Self {
        use crate::declare::{Start, Type};
        self.var.description = d.description.to_string();
        self.var.causality = d.causality;
        self.var.variability = d.variability;
        self.var.initial = d.initial;
        let itself = (d.depends_on_itself && !d.independent_elements).then_some(d.span());
        self.each = d.depends_on_each.map(<[_]>::to_vec).unwrap_or_default();
        if d.depends_on_itself && d.independent_elements {
            self.each.push(d.span());
        }
        self.var.depends_on = match (itself, d.depends_on, self.each.is_empty()) {
            (None, None, true) => None,
            (itself, spans, _) => Some(
                itself
                    .iter()
                    .chain(spans.unwrap_or_default())
                    .flat_map(|s| s.iter())
                    .collect(),
            ),
        };
        match d.start {
            Start::None => {}
            Start::Value(x) => self = self.start(x),
            Start::Each(values) => self.starts = Some(values.to_vec()),
            Start::Text(t) => {
                if let Kind::String { start } = &mut self.var.kind {
                    *start = Some(t.to_string());
                }
            }
        }
        if let Some(x) = d.min {
            self = self.min(x);
        }
        if let Some(x) = d.max {
            self = self.max(x);
        }
        if let Type::Real {
            display_unit,
            nominal,
            ..
        } = d.ty
        {
            if let Some(u) = display_unit {
                self = self.display_unit(u);
            }
            if let Some(x) = nominal {
                self = self.nominal(x);
            }
        }
        if let (Some(state), Kind::Real { derivative_of, .. }) =
            (d.derivative_of, &mut self.var.kind)
        {
            *derivative_of = Some(state);
        }
        if d.array {
            self.len = Some(d.len() as usize);
            if d.dims[1] > 1 {
                self.cols = Some(d.dims[1] as usize);
            }
        }
        self.component_names = d.components;
        self
    }

    /// The scalar variables this builder stands for.
    pub fn build(self) -> Vec<Variable> {
        let Some(n) = self.len else {
            let mut v = self.var;
            if let Some(deps) = &mut v.depends_on {
                deps.extend(self.each.iter().map(|s| s.vr));
            }
            return vec![v];
        };
        (0..n)
            .map(|i| {
                let mut v = self.var.clone();
                // A vector's derivatives are named der(x[i]) (FMI 2.0 structured names).
                let index = match self.cols {
                    Some(c) => format!("{},{}", i / c + 1, i % c + 1),
                    None => format!("{}", i + 1),
                };
                v.name = match self
                    .var
                    .name
                    .strip_prefix("der(")
                    .and_then(|n| n.strip_suffix(')'))
                {
                    Some(base) => format!("der({base}[{index}])"),
                    None => format!("{}[{index}]", self.var.name),
                };
                v.vr = self.var.vr + i as Vr;
                v.array = Some(ArrayElement {
                    name: self.var.name.clone(),
                    dims: match self.cols {
                        Some(c) => vec![n / c, c],
                        None => vec![n],
                    },
                    index: i,
                    description: self.var.description.clone(),
                });
                let component = i % self.cols.unwrap_or(usize::MAX);
                if let Some(c) = self.component_names.and_then(|names| names.get(component)) {
                    v.description = format!("{} ({c})", self.var.description);
                }
                if let Some(deps) = &mut v.depends_on {
                    deps.extend(self.each.iter().map(|s| s.vr + i as Vr));
                }
                if let (Some(starts), Kind::Real { start, .. }) = (&self.starts, &mut v.kind) {
                    *start = Some(starts[i]);
                }
                if let Kind::Real {
                    derivative_of: Some(d),
                    ..
                } = &mut v.kind
                {
                    *d += i as Vr;
                }
                v
            })
            .collect()
    }
}

impl From<Builder> for Vec<Variable> {
    fn from(b: Builder) -> Self {
        b.build()
    }
}

/// `<DefaultExperiment>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

impl Default for DefaultExperiment {
    fn default() -> Self {
        Self {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 1e-3,
        }
    }
}

/// Everything a unit declares about itself.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// The model identifier (`<id>.fmu`, `binaries/linux64/<id>.so`).
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<Variable>,
    pub default_experiment: DefaultExperiment,
    /// Largest internal integration step of a Co-Simulation `doStep` (s).
    pub max_internal_step: f64,
    /// Files shipped in the FMU's `resources/` folder.
    pub resources: Vec<(&'static str, &'static [u8])>,
    /// `providesDirectionalDerivative` (from [`crate::Unit::DIRECTIONAL_DERIVATIVES`]).
    pub directional_derivatives: bool,
}

impl ModelInfo {
    pub fn new(model_identifier: &'static str, description: &'static str) -> Self {
        Self {
            model_identifier,
            description,
            variables: Vec::new(),
            default_experiment: DefaultExperiment::default(),
            max_internal_step: 1e-3,
            resources: Vec::new(),
            directional_derivatives: false,
        }
    }
    pub fn directional_derivatives(mut self, provided: bool) -> Self {
        self.directional_derivatives = provided;
        self
    }
    /// Add a variable (or a vector of them).
    pub fn var(mut self, b: impl Into<Builder>) -> Self {
        self.variables.extend(b.into().build());
        self
    }
    /// Add declared variables in order (a `#[variables]` module's `VARIABLES`); the places of
    /// parameter blocks are skipped, their modules add them.
    pub fn vars(mut self, declared: &[crate::declare::Var]) -> Self {
        for v in declared {
            if v.ty != crate::declare::Type::Block {
                self = self.var(*v);
            }
        }
        self
    }
    /// Declared variables placed from `at` on (a shared parameter block in a unit).
    pub fn vars_at(self, declared: &[crate::declare::Var], at: impl crate::Place) -> Self {
        let base = at.vr();
        self.vars(&declared.iter().map(|v| v.offset(base)).collect::<Vec<_>>())
    }
    /// The start value of the scalars from `at` on, where the default is computed (a
    /// library's defaults) rather than a constant of the declaration.
    pub fn set_starts(mut self, at: impl crate::Place, values: &[f64]) -> Self {
        for (i, value) in values.iter().enumerate() {
            let vr = at.vr() + i as Vr;
            let v = self
                .variables
                .iter_mut()
                .find(|v| v.vr == vr)
                .unwrap_or_else(|| panic!("set_starts: no variable at value reference {vr}"));
            match &mut v.kind {
                Kind::Real { start, .. } => *start = Some(*value),
                Kind::Integer { start, .. } => *start = Some(*value as i32),
                Kind::Boolean { start } => *start = Some(*value != 0.0),
                Kind::String { .. } => panic!("set_starts: '{}' is a String", v.name),
            }
        }
        self
    }
    /// [`ModelInfo::set_starts`] of one scalar.
    pub fn set_start(self, at: impl crate::Place, value: f64) -> Self {
        self.set_starts(at, &[value])
    }
    pub fn experiment(mut self, e: DefaultExperiment) -> Self {
        self.default_experiment = e;
        self
    }
    pub fn max_internal_step(mut self, h: f64) -> Self {
        self.max_internal_step = h;
        self
    }
    pub fn resource(mut self, name: &'static str, bytes: &'static [u8]) -> Self {
        self.resources.push((name, bytes));
        self
    }
}
