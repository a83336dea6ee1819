//! The value store of one instance: every variable's current value, indexed by value reference.

use crate::model::{Kind, ModelInfo, Vr};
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
    pub fn real(&self, vr: Vr) -> f64 {
        self.reals[vr as usize]
    }
    #[inline]
    pub fn set_real(&mut self, vr: Vr, value: f64) {
        self.reals[vr as usize] = value;
    }
    /// `N` consecutive reals from `vr` (a vector variable).
    #[inline]
    pub fn array<const N: usize>(&self, vr: Vr) -> [f64; N] {
        let i = vr as usize;
        self.reals[i..i + N]
            .try_into()
            .expect("N consecutive reals")
    }
    #[inline]
    pub fn set_array(&mut self, vr: Vr, values: &[f64]) {
        let i = vr as usize;
        self.reals[i..i + values.len()].copy_from_slice(values);
    }
    #[inline]
    pub fn integer(&self, vr: Vr) -> i32 {
        self.integers[vr as usize]
    }
    #[inline]
    pub fn set_integer(&mut self, vr: Vr, value: i32) {
        self.integers[vr as usize] = value;
    }
    #[inline]
    pub fn boolean(&self, vr: Vr) -> bool {
        self.booleans[vr as usize]
    }
    #[inline]
    pub fn set_boolean(&mut self, vr: Vr, value: bool) {
        self.booleans[vr as usize] = value;
    }
    pub fn string(&self, vr: Vr) -> &str {
        &self.strings[vr as usize]
    }
    pub fn set_string(&mut self, vr: Vr, value: &str) {
        self.strings[vr as usize] = value.to_string();
    }
}

fn grow<T: Default + Clone>(v: &mut Vec<T>, i: usize) {
    if v.len() <= i {
        v.resize(i + 1, T::default());
    }
}
