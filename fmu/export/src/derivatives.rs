//! Exact partial derivatives of a unit's continuous map: `fmi2GetDirectionalDerivative`
//! (FMI 2.0 §2.1.9), `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`
//! (FMI 3.0 §2.2.11).
//!
//! A unit that provides them writes its evaluation once, generic over a [`Store`]: on
//! [`Values`] it is the evaluation itself (f64), on [`DualValues`] the same code runs on
//! forward-mode dual numbers (`num_dual::Dual64`), with the seed of each known (input or
//! state) in the dual part. One pass gives `J·v` for one seed `v`, exact to rounding, with no
//! step size to choose; the adjoint `vᵀJ` takes one pass per known. The derivatives are those
//! of the branch the evaluation takes: at a kink of a table or a clamp, the one-sided one.

use crate::model::{Causality, Vr};
use crate::{Error, Place, Unit, VarType};
use num_dual::DualNum;

pub use num_dual::Dual64;

/// Where a unit's evaluation reads its inputs and states and writes its outputs and
/// derivatives, generic over the scalar.
pub trait Store {
    type Scalar: DualNum<Primitive = f64> + nalgebra::RealField + Copy;
    fn real(&self, at: impl Place) -> Self::Scalar;
    fn array<const N: usize>(&self, at: impl Place) -> [Self::Scalar; N];
    fn set_real(&mut self, at: impl Place, value: Self::Scalar);
    fn set_array(&mut self, at: impl Place, values: &[Self::Scalar]);
    /// Integers, Booleans and Strings are parameters or discrete: not differentiated.
    fn integer(&self, at: impl Place) -> i32;
    fn boolean(&self, at: impl Place) -> bool;
}

impl Store for crate::Values {
    type Scalar = f64;
    #[inline]
    fn real(&self, at: impl Place) -> f64 {
        crate::Values::real(self, at)
    }
    #[inline]
    fn array<const N: usize>(&self, at: impl Place) -> [f64; N] {
        crate::Values::array(self, at)
    }
    #[inline]
    fn set_real(&mut self, at: impl Place, value: f64) {
        crate::Values::set_real(self, at, value)
    }
    #[inline]
    fn set_array(&mut self, at: impl Place, values: &[f64]) {
        crate::Values::set_array(self, at, values)
    }
    #[inline]
    fn integer(&self, at: impl Place) -> i32 {
        crate::Values::integer(self, at)
    }
    #[inline]
    fn boolean(&self, at: impl Place) -> bool {
        crate::Values::boolean(self, at)
    }
}

/// The values with every Real as a dual number: value as now, dual part the seed.
pub struct DualValues<'a> {
    base: &'a crate::Values,
    reals: &'a mut [Dual64],
}

impl<'a> DualValues<'a> {
    /// The dual part of the Real at `at` after an evaluation.
    pub fn derivative(&self, at: impl Place) -> f64 {
        self.reals[at.vr() as usize].eps
    }
}

impl Store for DualValues<'_> {
    type Scalar = Dual64;
    #[inline]
    fn real(&self, at: impl Place) -> Dual64 {
        self.reals[at.vr() as usize]
    }
    #[inline]
    fn array<const N: usize>(&self, at: impl Place) -> [Dual64; N] {
        let i = at.vr() as usize;
        std::array::from_fn(|k| self.reals[i + k])
    }
    #[inline]
    fn set_real(&mut self, at: impl Place, value: Dual64) {
        self.reals[at.vr() as usize] = value;
    }
    #[inline]
    fn set_array(&mut self, at: impl Place, values: &[Dual64]) {
        let i = at.vr() as usize;
        self.reals[i..i + values.len()].copy_from_slice(values);
    }
    #[inline]
    fn integer(&self, at: impl Place) -> i32 {
        self.base.integer(at)
    }
    #[inline]
    fn boolean(&self, at: impl Place) -> bool {
        self.base.boolean(at)
    }
}

impl<U: Unit> crate::Instance<U> {
    /// `J·seed` for the unknowns (outputs, state derivatives) with respect to the knowns
    /// (inputs, continuous states) at the current values, into `out`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[Vr],
        knowns: &[Vr],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.prepare_partials(unknowns, knowns, seed)?;
        self.seeded_pass(knowns, seed)?;
        for (o, &u) in out.iter_mut().zip(unknowns) {
            *o = self.dual_scratch[u as usize].eps;
        }
        Ok(())
    }

    /// `seedᵀ·J` (one entry per known) for the same unknowns and knowns, into `out`: one
    /// forward pass per known.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[Vr],
        knowns: &[Vr],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.prepare_partials(unknowns, knowns, seed)?;
        for (j, o) in out.iter_mut().enumerate() {
            self.seeded_pass(&knowns[j..=j], &[1.0])?;
            *o = unknowns
                .iter()
                .zip(seed)
                .map(|(&u, s)| s * self.dual_scratch[u as usize].eps)
                .sum();
        }
        Ok(())
    }

    /// The checks both derivatives make, then the values brought up to date.
    fn prepare_partials(
        &mut self,
        unknowns: &[Vr],
        knowns: &[Vr],
        seed: &[f64],
    ) -> Result<(), Error> {
        self.check_partials(unknowns, knowns)?;
        if let Some(&bad) = seed.iter().find(|s| !s.is_finite()) {
            return Err(Error::new(format!("seed value {bad} is not finite")));
        }
        self.refresh()
    }

    /// Evaluate on dual numbers with `seed` on `knowns` (the rest of the dual parts 0).
    fn seeded_pass(&mut self, knowns: &[Vr], seed: &[f64]) -> Result<(), Error> {
        let reals = &self.values.reals;
        self.dual_scratch.clear();
        self.dual_scratch
            .extend(reals.iter().map(|&x| Dual64::new(x, 0.0)));
        for (&k, &s) in knowns.iter().zip(seed) {
            self.dual_scratch[k as usize].eps += s;
        }
        let unit = self.unit.as_ref().expect("built by refresh");
        let mut values = DualValues {
            base: &self.values,
            reals: &mut self.dual_scratch,
        };
        match unit.evaluate_dual(self.time, &mut values) {
            Some(result) => result,
            None => Err(Error::new(format!(
                "{} provides no directional derivatives",
                self.desc.info.model_identifier
            ))),
        }
    }

    /// Unknowns must be outputs or state derivatives, knowns Real inputs or continuous states.
    fn check_partials(&self, unknowns: &[Vr], knowns: &[Vr]) -> Result<(), Error> {
        if !U::DIRECTIONAL_DERIVATIVES {
            return Err(Error::new(
                "not supported (providesDirectionalDerivative = false)",
            ));
        }
        for &u in unknowns {
            let v = self.real_variable(u, "unknown")?;
            if v.causality != Causality::Output && v.derivative_of().is_none() {
                return Err(Error::new(format!(
                    "unknown '{}' is neither an output nor a state derivative",
                    v.name
                )));
            }
        }
        for &k in knowns {
            let v = self.real_variable(k, "known")?;
            if v.causality != Causality::Input && !self.desc.states.contains(&k) {
                return Err(Error::new(format!(
                    "known '{}' is neither an input nor a continuous state: derivatives with \
                     respect to parameters are not provided",
                    v.name
                )));
            }
        }
        Ok(())
    }

    fn real_variable(&self, vr: Vr, role: &str) -> Result<&'static crate::model::Variable, Error> {
        self.desc.variable(VarType::Real, vr).ok_or_else(|| {
            Error::new(format!(
                "{role} value reference {vr} is not a Real of {}",
                self.desc.info.model_identifier
            ))
        })
    }
}
