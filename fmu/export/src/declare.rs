//! The one declaration of a variable, as a constant.
//!
//! A unit writes its variables as `const NAME: Var = …;` items in a module marked
//! [`#[variables]`](crate::variables). Each item says everything the model description says
//! about the variable (name, type, unit, causality, dimensions, start, range, dependencies);
//! its doc comment is its description, and its value reference follows from the declaration
//! order. The constants are then what the unit's code reads and writes through
//! (`v.array::<3>(VELOCITY.vr)`), so no value reference is ever written twice.
//!
//! ```
//! #[fmu_export::variables]
//! mod vars {
//!     use fmu_export::declare::{Var, real};
//!     /// Total thrust along the body x axis
//!     pub const THRUST: Var = real("thrust", "N").input().start(23.5);
//!     /// Body rates
//!     pub const RATE: Var = real("rate", "rad/s").output().vector(3).depends_on(&[THRUST.span()]);
//!     /// Rigid-body parameters start a block of their own
//!     #[vr(10)]
//!     pub const MASS: Var = real("mass", "kg").parameter().start(2.4);
//! }
//! assert_eq!((vars::THRUST.vr, vars::RATE.vr, vars::MASS.vr), (0, 1, 10));
//! assert_eq!(vars::VARIABLES.len(), 3);
//! ```

use crate::model::{self, Builder, Causality, Initial, Variability, Vr};
use std::ops::RangeInclusive;

/// The type of a variable, with what only a Real has.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Type {
    Real {
        unit: &'static str,
        display_unit: Option<&'static str>,
        nominal: Option<f64>,
    },
    Integer,
    Boolean,
    String,
    /// A parameter block declared elsewhere (`unit_params`), placed here as a whole.
    Block,
}

/// A start value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    /// One value for every scalar of the variable.
    Value(f64),
    /// One value per scalar, in value-reference order.
    Each(&'static [f64]),
    Text(&'static str),
}

/// Consecutive value references `vr..vr + len`: a whole variable as a dependency.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    pub vr: Vr,
    pub len: u32,
}

impl Span {
    pub fn iter(self) -> std::ops::Range<Vr> {
        self.vr..self.vr + self.len
    }
}

/// One declared variable: a scalar, a vector `name[i]` or a matrix `name[j,i]` (row-major).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    pub name: &'static str,
    /// The first value reference (set by `#[variables]` from the declaration order).
    pub vr: Vr,
    pub description: &'static str,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Rows and columns: `[1, 1]` a scalar, `[n, 1]` a vector, `[r, c]` a matrix.
    pub dims: [u32; 2],
    /// Whether the variable is an array (a vector of one element is still `name[1]`).
    pub array: bool,
    pub start: Start,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For a state derivative: the first value reference of its state.
    pub derivative_of: Option<Vr>,
    /// For outputs and derivatives: the inputs and states they depend on.
    pub depends_on: Option<&'static [Span]>,
    /// A state output depends on its own state (besides `depends_on`).
    pub depends_on_itself: bool,
    /// Element `i` also depends on element `i` of each of these (of the same length): rotors
    /// or axes that do not couple.
    pub depends_on_each: Option<&'static [Span]>,
    /// Element `i` of a state output depends on element `i` of itself only, not on the whole
    /// state (independent axes or rotors).
    pub independent_elements: bool,
    /// Names of the components (per column of a matrix), added to the descriptions.
    pub components: Option<&'static [&'static str]>,
}

const fn base(name: &'static str, ty: Type) -> Var {
    Var {
        name,
        vr: 0,
        description: "",
        ty,
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: None,
        dims: [1, 1],
        array: false,
        start: Start::None,
        min: None,
        max: None,
        derivative_of: None,
        depends_on: None,
        depends_on_itself: false,
        depends_on_each: None,
        independent_elements: false,
        components: None,
    }
}

/// A Real variable with unit `unit`; causality local until said otherwise.
pub const fn real(name: &'static str, unit: &'static str) -> Var {
    base(
        name,
        Type::Real {
            unit,
            display_unit: None,
            nominal: None,
        },
    )
}

/// An Integer parameter with start value `start`.
pub const fn integer(name: &'static str, start: i32) -> Var {
    base(name, Type::Integer).parameter().start(start as f64)
}

/// A Boolean parameter with start value `start`.
pub const fn boolean(name: &'static str, start: bool) -> Var {
    base(name, Type::Boolean)
        .parameter()
        .start(if start { 1.0 } else { 0.0 })
}

/// A String parameter (file names and the like) with start value `start`.
pub const fn string(name: &'static str, start: &'static str) -> Var {
    let mut v = base(name, Type::String).parameter();
    v.start = Start::Text(start);
    v
}

/// The place of a parameter block declared in another module (its `VARIABLES`): it takes the
/// value references up to the block's last one, and the unit adds the block's variables
/// itself (`unit_params::<block>::declare`).
pub const fn block(variables: &[Var]) -> Var {
    let mut v = base("", Type::Block);
    v.dims = [extent(variables), 1];
    v
}

/// Whether `variables` follow one another without a gap, so that code may read or write them
/// as one array (`const _: () = assert!(contiguous(&[A, B, C]));`).
pub const fn contiguous(variables: &[Var]) -> bool {
    let mut i = 1;
    while i < variables.len() {
        if variables[i].vr != variables[i - 1].next_vr() {
            return false;
        }
        i += 1;
    }
    true
}

/// One past the last value reference of `variables`.
pub const fn extent(variables: &[Var]) -> u32 {
    let mut end = 0;
    let mut i = 0;
    while i < variables.len() {
        let e = variables[i].next_vr();
        if e > end {
            end = e;
        }
        i += 1;
    }
    end
}

impl Var {
    /// The number of scalars (value references) the variable takes.
    pub const fn len(&self) -> u32 {
        self.dims[0] * self.dims[1]
    }
    pub const fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The value reference right after this variable: where the next one starts.
    pub const fn next_vr(&self) -> Vr {
        self.vr + self.len()
    }
    /// All of this variable's value references.
    pub const fn span(&self) -> Span {
        Span {
            vr: self.vr,
            len: self.len(),
        }
    }
    /// The value reference of element `i` (0-based, row-major for a matrix).
    pub const fn at_index(&self, i: u32) -> Vr {
        assert!(i < self.len(), "index beyond the variable");
        self.vr + i
    }
    /// The value reference of row `row` (0-based) of a matrix.
    pub const fn row(&self, row: u32) -> Vr {
        assert!(row < self.dims[0], "row beyond the matrix");
        self.vr + row * self.dims[1]
    }

    /// Placed at `vr` (done by `#[variables]`).
    pub const fn at(mut self, vr: Vr) -> Self {
        self.vr = vr;
        self
    }
    /// The description (done by `#[variables]` from the doc comment).
    pub const fn describe(mut self, text: &'static str) -> Self {
        self.description = text;
        self
    }
    /// Input; Real inputs are continuous, the others discrete.
    pub const fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.variability = self.input_variability();
        self.initial = None;
        self
    }
    /// Output computed from states and inputs (initial calculated).
    pub const fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = self.input_variability();
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Discrete-time output (held between samples), initial calculated.
    pub const fn discrete_output(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = Variability::Discrete;
        self.initial = Some(Initial::Calculated);
        self
    }
    /// Output that is a continuous state: its start value is the initial state, and it
    /// depends on itself.
    pub const fn state_output(mut self) -> Self {
        self.depends_on_itself = true;
        self.causality = Causality::Output;
        self.variability = Variability::Continuous;
        self.initial = Some(Initial::Exact);
        self
    }
    /// Fixed parameter.
    pub const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }
    /// The time derivative of `state` (a local, calculated variable of the same shape).
    pub const fn derivative_of(mut self, state: Var) -> Self {
        self.causality = Causality::Local;
        self.variability = Variability::Continuous;
        self.initial = Some(Initial::Calculated);
        self.derivative_of = Some(state.vr);
        self.dims = state.dims;
        self.array = state.array;
        self
    }
    const fn input_variability(&self) -> Variability {
        match self.ty {
            Type::Real { .. } => Variability::Continuous,
            _ => Variability::Discrete,
        }
    }

    /// A vector of `n` scalars `name[1]..name[n]`.
    pub const fn vector(mut self, n: u32) -> Self {
        self.dims = [n, 1];
        self.array = true;
        self
    }
    /// A `rows × cols` matrix of scalars `name[j,i]`, row-major.
    pub const fn matrix(mut self, rows: u32, cols: u32) -> Self {
        self.dims = [rows, cols];
        self.array = true;
        self
    }
    /// The start value of every scalar (for an Integer or Boolean, its value as a number).
    pub const fn start(mut self, value: f64) -> Self {
        self.start = Start::Value(value);
        self
    }
    /// Per-scalar start values; makes the variable a vector of their number unless it is
    /// already an array of that many.
    pub const fn starts(mut self, values: &'static [f64]) -> Self {
        if !(self.array && self.len() as usize == values.len()) {
            self = self.vector(values.len() as u32);
        }
        self.start = Start::Each(values);
        self
    }
    /// The start text of a String variable.
    pub const fn start_text(mut self, text: &'static str) -> Self {
        self.start = Start::Text(text);
        self
    }
    pub const fn min(mut self, value: f64) -> Self {
        self.min = Some(value);
        self
    }
    pub const fn max(mut self, value: f64) -> Self {
        self.max = Some(value);
        self
    }
    /// `min` and `max` from a physical range (`vtol_models::limits`), checked at every set.
    pub const fn range(self, range: &RangeInclusive<f64>) -> Self {
        self.min(*range.start()).max(*range.end())
    }
    pub const fn nominal(mut self, value: f64) -> Self {
        if let Type::Real { nominal, .. } = &mut self.ty {
            *nominal = Some(value);
        }
        self
    }
    pub const fn display_unit(mut self, unit: &'static str) -> Self {
        if let Type::Real { display_unit, .. } = &mut self.ty {
            *display_unit = Some(unit);
        }
        self
    }
    /// The inputs and states this output or derivative depends on (whole variables).
    pub const fn depends_on(mut self, on: &'static [Span]) -> Self {
        self.depends_on = Some(on);
        self
    }
    /// Element `i` depends on element `i` of each of `on` (whole variables of this one's
    /// length), besides `depends_on`: `der(rotor_speed[i])` on `motor_voltage[i]`.
    pub const fn depends_on_each(mut self, on: &'static [Span]) -> Self {
        let mut k = 0;
        while k < on.len() {
            assert!(on[k].len == self.len(), "depends_on_each: lengths differ");
            k += 1;
        }
        self.depends_on_each = Some(on);
        self
    }
    /// A state output whose element `i` depends on element `i` of itself only.
    pub const fn independent_elements(mut self) -> Self {
        self.independent_elements = true;
        self
    }
    /// Names of the vector components for the descriptions (e.g. `["north", "east", "down"]`).
    pub const fn components(mut self, names: &'static [&'static str]) -> Self {
        self.components = Some(names);
        self
    }

    /// The same variable moved by `offset` value references (a shared block placed in a unit),
    /// its dependencies with it.
    pub const fn offset(mut self, offset: Vr) -> Self {
        self.vr += offset;
        if let Some(d) = self.derivative_of {
            self.derivative_of = Some(d + offset);
        }
        self
    }

    /// The runtime builder the model description is generated from.
    pub fn builder(&self) -> Builder {
        let b = match self.ty {
            Type::Real { unit, .. } => model::real(self.name, self.vr, unit),
            Type::Integer => model::integer(self.name, self.vr, 0),
            Type::Boolean => model::boolean(self.name, self.vr, false),
            Type::String => model::string(self.name, self.vr, ""),
            Type::Block => panic!("a block is declared by its own module"),
        };
        b.with_declaration(self)
    }
}

impl From<Var> for Builder {
    fn from(v: Var) -> Self {
        v.builder()
    }
}
