//! Exact directional derivatives through `fmi2GetDirectionalDerivative` and the layer's
//! adjoint: a unit with a known Jacobian, written once over `Store`, declared with
//! `#[variables]`.

mod common;

use common::Fmu;
use fmu_export::declare::Var;
use fmu_export::ffi::{CO_SIMULATION, MODEL_EXCHANGE, Status};
use fmu_export::{
    DualValues, Error, Exported, Log, ModelInfo, Setup, Store, Unit, Values, Vr, api,
};
use nalgebra::ComplexField;
use serde::{Deserialize, Serialize};

#[fmu_export::variables]
mod vars {
    use fmu_export::declare::{Var, real};
    /// Input u
    pub const U: Var = real("u", "1").input().vector(2);
    /// State x
    pub const X: Var = real("x", "1").state_output().vector(2).starts(&[0.7, -0.3]);
    /// y = x1 sin(u1) + u2^2
    pub const Y: Var = real("y", "1").output().depends_on(&[X.span(), U.span()]);
    /// A gain (a parameter: not a known of the derivatives)
    pub const GAIN: Var = real("gain", "1").parameter().start(2.0);
    /// der(x): (-x1 u2 + gain x2, cos(x1) u1)
    pub const DER_X: Var = real("der(x)", "1")
        .derivative_of(X)
        .depends_on(&[X.span(), U.span()]);
}
use vars::*;

#[derive(Clone, Serialize, Deserialize)]
struct Analytic {
    gain: f64,
}

impl Analytic {
    /// The map, once, for f64 and dual numbers.
    fn continuous<S: Store>(&self, v: &mut S) {
        let [u1, u2] = v.array::<2>(U);
        let [x1, x2] = v.array::<2>(X);
        v.set_real(Y, x1 * u1.sin() + u2 * u2);
        v.set_array(DER_X, &[-x1 * u2 + x2 * self.gain, x1.cos() * u1]);
    }

    /// ∂(y, der(x)) / ∂(u1, u2, x1, x2) at the current point.
    fn jacobian(&self, u: [f64; 2], x: [f64; 2]) -> [[f64; 4]; 3] {
        [
            [x[0] * u[0].cos(), 2.0 * u[1], u[0].sin(), 0.0],
            [0.0, -x[0], -u[1], self.gain],
            [x[0].cos(), 0.0, -x[0].sin() * u[0], 0.0],
        ]
    }
}

impl Unit for Analytic {
    const DIRECTIONAL_DERIVATIVES: bool = true;
    fn model_info() -> ModelInfo {
        ModelInfo::new("analytic", "Test unit with a known Jacobian").vars(VARIABLES)
    }
    fn new(s: &Setup<'_>) -> Result<Self, Error> {
        Ok(Analytic {
            gain: s.values.real(GAIN),
        })
    }
    fn evaluate(&mut self, _t: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        self.continuous(v);
        Ok(())
    }
    fn evaluate_dual(&self, _t: f64, v: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        self.continuous(v);
        Some(Ok(()))
    }
}
exported!(Analytic);

/// The same map without derivatives.
#[derive(Clone, Serialize, Deserialize)]
struct Plain;
impl Unit for Plain {
    fn model_info() -> ModelInfo {
        Analytic::model_info()
    }
    fn new(_s: &Setup<'_>) -> Result<Self, Error> {
        Ok(Plain)
    }
    fn evaluate(&mut self, _t: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        Analytic { gain: 2.0 }.continuous(v);
        Ok(())
    }
}
exported!(Plain);

const UNKNOWNS: [Var; 2] = [Y, DER_X];

fn unknown_vrs() -> Vec<Vr> {
    UNKNOWNS.iter().flat_map(|v| v.span().iter()).collect()
}
fn known_vrs() -> Vec<Vr> {
    [U, X].iter().flat_map(|v| v.span().iter()).collect()
}

fn directional<T: Exported>(fmu: &Fmu<T>, knowns: &[Vr], seed: &[f64]) -> (Status, Vec<f64>) {
    let unknowns = unknown_vrs();
    let mut out = vec![f64::NAN; unknowns.len()];
    let status = unsafe {
        api::get_directional_derivative::<T>(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (status, out)
}

fn model_exchange_at(u: [f64; 2], x: [f64; 2]) -> Fmu<Analytic> {
    let fmu = Fmu::<Analytic>::new(MODEL_EXCHANGE);
    fmu.init();
    let status = unsafe { api::enter_continuous_time_mode::<Analytic>(fmu.c) };
    assert_eq!(status, Status::Ok, "{}", fmu.last());
    fmu.set(U.vr, u[0]);
    fmu.set(U.vr + 1, u[1]);
    let status = unsafe { api::set_continuous_states::<Analytic>(fmu.c, x.as_ptr(), 2) };
    assert_eq!(status, Status::Ok, "{}", fmu.last());
    fmu
}

#[test]
fn each_column_is_the_analytic_jacobian() {
    let (u, x) = ([0.4, -1.3], [0.9, 0.25]);
    let fmu = model_exchange_at(u, x);
    let j = Analytic { gain: 2.0 }.jacobian(u, x);
    for (col, known) in known_vrs().into_iter().enumerate() {
        let (status, d) = directional(&fmu, &[known], &[1.0]);
        assert_eq!(status, Status::Ok, "{}", fmu.last());
        for row in 0..3 {
            assert!(
                (d[row] - j[row][col]).abs() <= 1e-15 * j[row][col].abs().max(1.0),
                "d{row}/d{col}: {} against {}",
                d[row],
                j[row][col]
            );
        }
    }
}

#[test]
fn a_seed_over_all_knowns_is_the_jacobian_times_it() {
    let (u, x) = ([1.1, 0.2], [-0.4, 2.0]);
    let fmu = model_exchange_at(u, x);
    let j = Analytic { gain: 2.0 }.jacobian(u, x);
    let seed = [0.3, -1.0, 2.5, 0.125];
    let (status, d) = directional(&fmu, &known_vrs(), &seed);
    assert_eq!(status, Status::Ok);
    for row in 0..3 {
        let want: f64 = (0..4).map(|c| j[row][c] * seed[c]).sum();
        assert!(
            (d[row] - want).abs() < 1e-14,
            "row {row}: {} vs {want}",
            d[row]
        );
    }
    // The values themselves are untouched by the dual pass.
    assert_eq!(fmu.get(Y.vr), x[0] * u[0].sin() + u[1] * u[1]);
}

#[test]
fn the_adjoint_is_the_transposed_jacobian() {
    let (u, x) = ([-0.7, 0.9], [0.3, -1.2]);
    let fmu = model_exchange_at(u, x);
    let j = Analytic { gain: 2.0 }.jacobian(u, x);
    let seed = [1.5, -0.5, 0.75];
    let (unknowns, knowns) = (unknown_vrs(), known_vrs());
    let mut out = [0.0; 4];
    let inst = unsafe { &mut *(fmu.c as *mut fmu_export::Instance<Analytic>) };
    inst.adjoint_derivative(&unknowns, &knowns, &seed, &mut out)
        .unwrap();
    for (c, o) in out.iter().enumerate() {
        let want: f64 = (0..3).map(|r| seed[r] * j[r][c]).sum();
        assert!((o - want).abs() < 1e-14, "column {c}: {o} vs {want}");
    }
}

#[test]
fn co_simulation_gives_outputs_with_respect_to_inputs() {
    let fmu = Fmu::<Analytic>::new(CO_SIMULATION);
    fmu.init();
    fmu.set(U.vr, 0.5);
    let (status, d) = directional(&fmu, &[U.vr], &[1.0]);
    assert_eq!(status, Status::Ok);
    assert!((d[0] - 0.7 * 0.5f64.cos()).abs() < 1e-15);
}

#[test]
fn bad_requests_are_refused_with_the_reason() {
    let fmu = model_exchange_at([0.1, 0.2], [0.3, 0.4]);
    assert_eq!(directional(&fmu, &[GAIN.vr], &[1.0]).0, Status::Error);
    assert!(
        fmu.last()
            .contains("'gain' is neither an input nor a continuous state")
    );
    assert_eq!(directional(&fmu, &[99], &[1.0]).0, Status::Error);
    assert!(fmu.last().contains("known value reference 99"));
    assert_eq!(directional(&fmu, &[U.vr], &[f64::NAN]).0, Status::Error);
    assert!(fmu.last().contains("not finite"));

    let mut out = [0.0];
    let status = unsafe {
        api::get_directional_derivative::<Analytic>(
            fmu.c,
            [U.vr].as_ptr(),
            1,
            [X.vr].as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(status, Status::Error);
    assert!(
        fmu.last()
            .contains("'u[1]' is neither an output nor a state derivative")
    );
    // Still usable.
    assert_eq!(directional(&fmu, &[U.vr], &[1.0]).0, Status::Ok);
}

#[test]
fn a_unit_without_derivatives_says_so() {
    let fmu = Fmu::<Plain>::new(MODEL_EXCHANGE);
    fmu.init();
    assert_eq!(directional(&fmu, &[U.vr], &[1.0]).0, Status::Error);
    assert!(fmu.last().contains("providesDirectionalDerivative = false"));
}
