//! The value store of one instance: every variable's current value, indexed by value reference.

use crate::declare::Var;
use crate::model::{Kind, ModelInfo, Vr};

/// Where a value lives: a declared variable ([`Var`], its first scalar) or a bare value
/// reference (an element computed from one, `PREVIEW.row(r)`).
pub trait Place: Copy {
    fn vr(self) -> Vr;
    /// The scalars the place covers, where known (checked when an array is read or written).
    fn scalars(self) -> Option<u32> {
        None
    }
}

impl Place for Vr {
    #[inline]
    fn vr(self) -> Vr {
        self
    }
}

impl Place for Var {
    #[inline]
    fn vr(self) -> Vr {
        self.vr
    }
    #[inline]
    fn scalars(self) -> Option<u32> {
        Some(Var::len(&self))
    }
}

impl Place for &Var {
    #[inline]
    fn vr(self) -> Vr {
        self.vr
    }
    #[inline]
    fn scalars(self) -> Option<u32> {
        Some(Var::len(self))
    }
}

/// An array access must stay inside a declared variable.
#[inline]
fn check_len(place: impl Place, n: usize) {
    if let Some(len) = place.scalars() {
        debug_assert!(n <= len as usize, "{n} values at a variable of {len}");
    }
}
use serde::{Deserialize, Serialize};

/// Current values of all variables, one dense array per type, indexed by value reference.
///
/// Units read parameters, inputs and states from here and write outputs and derivatives back.
/// Vectors occupy consecutive value references, so [`Values::array`] reads `position[1..3]`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub(crate) reals: Vec<f64>,
    pub(crate) integers: Vec<i32>,
    pub(crate) booleans: Vec<bool>,
    pub(crate) strings: Vec<String>,
}

impl Values {
    /// The start values of a model.
    pub fn from_starts(info: &ModelInfo) -> Self {
        let mut v = Values::default();
        for var in &info.variables {
            let i = var.vr as usize;
            match &var.kind {
                Kind::Real { start, .. } => {
                    grow(&mut v.reals, i);
                    v.reals[i] = start.unwrap_or(0.0);
                }
                Kind::Integer { start, .. } => {
                    grow(&mut v.integers, i);
                    v.integers[i] = start.unwrap_or(0);
                }
                Kind::Boolean { start } => {
                    grow(&mut v.booleans, i);
                    v.booleans[i] = start.unwrap_or(false);
                }
                Kind::String { start } => {
                    grow(&mut v.strings, i);
                    v.strings[i] = start.clone().unwrap_or_default();
                }
            }
        }
        v
    }

    /// Lengths of the four arrays (checked when a deserialized FMU state is restored).
    pub fn shape(&self) -> [usize; 4] {
        [
            self.reals.len(),
            self.integers.len(),
            self.booleans.len(),
            self.strings.len(),
        ]
    }

    #[inline]
    pub fn real(&self, at: impl Place) -> f64 {
        self.reals[at.vr() as usize]
    }
    #[inline]
    pub fn set_real(&mut self, at: impl Place, value: f64) {
        self.reals[at.vr() as usize] = value;
    }
    /// `N` consecutive reals from `vr` (a vector variable).
    #[inline]
    pub fn array<const N: usize>(&self, at: impl Place) -> [f64; N] {
        check_len(at, N);
        let i = at.vr() as usize;
        self.reals[i..i + N]
            .try_into()
            .expect("N consecutive reals")
    }
    #[inline]
    pub fn set_array(&mut self, at: impl Place, values: &[f64]) {
        check_len(at, values.len());
        let i = at.vr() as usize;
        self.reals[i..i + values.len()].copy_from_slice(values);
    }
    #[inline]
    pub fn integer(&self, at: impl Place) -> i32 {
        self.integers[at.vr() as usize]
    }
    #[inline]
    pub fn set_integer(&mut self, at: impl Place, value: i32) {
        self.integers[at.vr() as usize] = value;
    }
    #[inline]
    pub fn boolean(&self, at: impl Place) -> bool {
        self.booleans[at.vr() as usize]
    }
    #[inline]
    pub fn set_boolean(&mut self, at: impl Place, value: bool) {
        self.booleans[at.vr() as usize] = value;
    }
    pub fn string(&self, at: impl Place) -> &str {
        &self.strings[at.vr() as usize]
    }
    pub fn set_string(&mut self, at: impl Place, value: &str) {
        self.strings[at.vr() as usize] = value.to_string();
    }
}

fn grow<T: Default + Clone>(v: &mut Vec<T>, i: usize) {
    if v.len() <= i {
        v.resize(i + 1, T::default());
    }
}
