//! Tests of the L-BFGS minimiser of the trajectory optimiser: classic smooth problems, a badly
//! scaled quadratic against a direct solve, a smoothed-L1 penalty, an objective undefined on part
//! of the space, determinism, failed line searches and the errors.

use nalgebra::{DMatrix, DVector};
use vtol_controllers::trajopt::lbfgs::{
    LbfgsError, LbfgsOptions, LbfgsReport, Termination, minimize,
};

/// Extended Rosenbrock (Moré, Garbow & Hillstrom 1981): independent pairs
/// `100 (x₂ᵢ₊₁ − x₂ᵢ²)² + (1 − x₂ᵢ)²`, minimum 0 at all ones.
fn rosenbrock(x: &[f64], g: &mut [f64]) -> f64 {
    let mut f = 0.0;
    for i in (0..x.len()).step_by(2) {
        let (a, b) = (x[i], x[i + 1]);
        let r = b - a * a;
        f += 100.0 * r * r + (1.0 - a) * (1.0 - a);
        g[i] = -400.0 * r * a - 2.0 * (1.0 - a);
        g[i + 1] = 200.0 * r;
    }
    f
}

/// The classic start (−1.2, 1), repeated.
fn rosenbrock_start(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| if i % 2 == 0 { -1.2 } else { 1.0 })
        .collect()
}

/// Options that stop on the gradient only: the default relative decrease of 1e-5 ends a run
/// at the cost resolution the trajectory optimiser needs, not at 1e-5 in `x`.
fn tight() -> LbfgsOptions {
    LbfgsOptions {
        relative_tolerance: 0.0,
        gradient_tolerance: 1e-10,
        ..LbfgsOptions::default()
    }
}

fn max_error(x: &[f64], target: impl Fn(usize) -> f64) -> f64 {
    x.iter()
        .enumerate()
        .map(|(i, v)| (v - target(i)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn rosenbrock_2d_reaches_the_minimum() {
    let mut x = rosenbrock_start(2);
    let options = tight();
    let report = minimize(&mut x, rosenbrock, &options).unwrap();
    eprintln!("2-D Rosenbrock: {report:?}, x = {x:?}");
    assert_eq!(report.termination, Termination::Gradient);
    assert!(report.iterations < options.max_iterations);
    assert!(max_error(&x, |_| 1.0) < 1e-5, "x = {x:?}");
    assert!(report.cost < 1e-10);
}

#[test]
fn rosenbrock_2d_with_the_defaults_converges_on_the_decrease() {
    let mut x = rosenbrock_start(2);
    let report = minimize(&mut x, rosenbrock, &LbfgsOptions::default()).unwrap();
    eprintln!("2-D Rosenbrock, default options: {report:?}, x = {x:?}");
    assert!(
        matches!(
            report.termination,
            Termination::Converged | Termination::Gradient
        ),
        "{report:?}"
    );
    assert!(max_error(&x, |_| 1.0) < 1e-2, "x = {x:?}");
}

#[test]
fn rosenbrock_20d_reaches_the_minimum() {
    // From the standard start the ten pairs are identical and decoupled, so the run repeats the
    // 2-D one in every pair. A perturbed start makes the pairs differ: eight pairs of memory
    // must then stand for ten different 2×2 Hessians, and the run is several times longer
    // (about 240 iterations here), hence the larger budget.
    let standard = rosenbrock_start(20);
    let perturbed: Vec<f64> = standard
        .iter()
        .enumerate()
        .map(|(i, v)| v + 0.1 * (i as f64).sin())
        .collect();
    for (name, start, max_iterations) in
        [("standard", standard, 200), ("perturbed", perturbed, 500)]
    {
        let options = LbfgsOptions {
            max_iterations,
            ..tight()
        };
        let mut x = start;
        let report = minimize(&mut x, rosenbrock, &options).unwrap();
        eprintln!("20-D extended Rosenbrock, {name} start: {report:?}");
        assert_eq!(report.termination, Termination::Gradient, "{name}");
        assert!(report.iterations < options.max_iterations);
        assert!(max_error(&x, |_| 1.0) < 1e-5, "{name}: x = {x:?}");
    }
}

/// `A = Q D Qᵀ`, `Q` a Householder reflection and `D` log-spaced over [1, 1e4]: condition 1e4
/// with every eigenvector mixing all coordinates.
fn badly_scaled(n: usize) -> DMatrix<f64> {
    let v = DVector::from_fn(n, |i, _| 1.0 + (i as f64 * 0.7).sin());
    let q = DMatrix::identity(n, n) - 2.0 / v.norm_squared() * &v * v.transpose();
    let d = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| {
        10f64.powf(4.0 * i as f64 / (n - 1) as f64)
    }));
    &q * d * q.transpose()
}

#[test]
fn badly_scaled_quadratic_matches_the_linear_solve() {
    // The cost is evaluated as 0.5 xᵀ(Ax) − bᵀx, whose rounding error is about
    // ε ‖A‖ ‖x‖² ≈ 1e-16 · 1e4 · 50 ≈ 5e-11; the Armijo test cannot see a decrease below that, so
    // the accuracy attainable along the soft eigenvector (λ = 1) is about √(2 · 5e-11) ≈ 1e-5
    // in the worst case and much better in practice. Six variables keep the memory (8) above
    // the dimension; past the rounding floor the run ends with a failed line search, with `x`
    // the best point found.
    let n = 6;
    let a = badly_scaled(n);
    let b = DVector::from_fn(n, |i, _| (i as f64 + 1.0).cos() * 10.0);
    let solution = a.clone().cholesky().unwrap().solve(&b);
    let objective = |x: &[f64], g: &mut [f64]| {
        let x = DVector::from_column_slice(x);
        let ax = &a * &x;
        g.copy_from_slice((&ax - &b).as_slice());
        0.5 * x.dot(&ax) - b.dot(&x)
    };
    let options = LbfgsOptions {
        relative_tolerance: 0.0,
        ..LbfgsOptions::default()
    };
    let mut x = vec![0.0; n];
    let report = minimize(&mut x, objective, &options).unwrap();
    let error = max_error(&x, |i| solution[i]);
    eprintln!("quadratic, condition 1e4: {report:?}, error {error:e}");
    assert_ne!(report.termination, Termination::MaxIterations);
    assert!(error < 1e-6, "error {error:e}, {report:?}");
    assert_eq!(
        report.cost.to_bits(),
        objective(&x, &mut vec![0.0; n]).to_bits()
    );
}

/// Smoothed L1 with width `μ`: 0 below 0, `(μ − u/2)(u/μ)³` on [0, μ], `u − μ/2` above; C².
fn smoothed_l1(u: f64, mu: f64) -> (f64, f64) {
    if u <= 0.0 {
        (0.0, 0.0)
    } else if u < mu {
        let r = u / mu;
        (
            (mu - 0.5 * u) * r * r * r,
            (3.0 * mu * u * u - 2.0 * u * u * u) / (mu * mu * mu),
        )
    } else {
        (u - 0.5 * mu, 1.0)
    }
}

const MU: f64 = 1e-2;

#[test]
fn smoothed_l1_penalty_converges_to_the_constrained_optimum() {
    // (x − 3)² with the penalty of x ≤ 1: the optimum sits on the constraint, inside the
    // smoothing band, where the curvature reaches 1.5e6.
    let objective = |x: &[f64], g: &mut [f64]| {
        let (h, dh) = smoothed_l1(x[0] - 1.0, MU);
        g[0] = 2.0 * (x[0] - 3.0) + 1e4 * dh;
        (x[0] - 3.0).powi(2) + 1e4 * h
    };
    for start in [5.0, 0.0, -20.0] {
        let mut x = [start];
        let report = minimize(&mut x, objective, &LbfgsOptions::default()).unwrap();
        eprintln!("1-D smoothed L1 from {start}: {report:?}, x = {x:?}");
        assert_ne!(report.termination, Termination::MaxIterations);
        assert!((x[0] - 1.0).abs() < 2.0 * MU, "from {start}: x = {x:?}");
    }
}

#[test]
fn smoothed_l1_penalty_in_two_dimensions() {
    // (x − 3)² + (y − 2)² subject to x + y ≤ 1: the optimum is the projection (1, 0).
    let objective = |x: &[f64], g: &mut [f64]| {
        let (h, dh) = smoothed_l1(x[0] + x[1] - 1.0, MU);
        g[0] = 2.0 * (x[0] - 3.0) + 1e4 * dh;
        g[1] = 2.0 * (x[1] - 2.0) + 1e4 * dh;
        (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2) + 1e4 * h
    };
    let mut x = [4.0, 4.0];
    let report = minimize(&mut x, objective, &LbfgsOptions::default()).unwrap();
    eprintln!("2-D smoothed L1: {report:?}, x = {x:?}");
    assert_ne!(report.termination, Termination::MaxIterations);
    assert!(max_error(&x, |i| [1.0, 0.0][i]) < 2.0 * MU, "x = {x:?}");
}

#[test]
fn infinite_cost_is_backtracked_never_accepted() {
    // −ln x + x, undefined (infinite) for x ≤ 0, minimum 1 at x = 1. From x = 5 the secant
    // step overshoots far below 0, so the line search must backtrack out of the infinity.
    let mut infinite = 0;
    let mut finite_costs = Vec::new();
    let mut objective = |x: &[f64], g: &mut [f64]| {
        if x[0] <= 0.0 {
            infinite += 1;
            g[0] = f64::NAN;
            return f64::INFINITY;
        }
        g[0] = 1.0 - 1.0 / x[0];
        let f = x[0] - x[0].ln();
        finite_costs.push(f);
        f
    };
    let mut x = [5.0];
    let report = minimize(&mut x, &mut objective, &LbfgsOptions::default()).unwrap();
    eprintln!("−ln x + x: {report:?}, x = {x:?}, {infinite} infinite evaluations");
    assert!(infinite > 0, "the test did not reach the undefined region");
    assert!(report.cost.is_finite());
    assert!(x[0] > 0.0);
    assert_eq!(report.cost.to_bits(), (x[0] - x[0].ln()).to_bits());
    assert!((x[0] - 1.0).abs() < 1e-2, "x = {x:?}");
    assert!(report.cost <= finite_costs[0]);
}

#[test]
fn runs_are_bit_identical() {
    let run = || {
        let mut x = rosenbrock_start(20);
        x[3] += 0.3;
        let report = minimize(&mut x, rosenbrock, &LbfgsOptions::default()).unwrap();
        (x, report)
    };
    let bits = |(x, r): &(Vec<f64>, LbfgsReport)| {
        let xs: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
        (
            xs,
            r.cost.to_bits(),
            r.iterations,
            r.evaluations,
            r.termination,
        )
    };
    let (first, second) = (run(), run());
    assert_eq!(bits(&first), bits(&second));
}

#[test]
fn failed_line_search_returns_the_best_point_found() {
    // x² with a gradient that lies (always +1): every trial along −1 meets the Armijo test at
    // first but never the curvature test, so the search fails. The run must end on the lowest
    // cost it evaluated, not on the last trial.
    let mut lowest = f64::INFINITY;
    let mut objective = |x: &[f64], g: &mut [f64]| {
        g[0] = 1.0;
        let f = x[0] * x[0];
        lowest = lowest.min(f);
        f
    };
    let mut x = [5.0];
    let report = minimize(&mut x, &mut objective, &LbfgsOptions::default()).unwrap();
    eprintln!("lying gradient: {report:?}, x = {x:?}");
    assert_eq!(report.termination, Termination::LineSearchFailed);
    assert_eq!(report.iterations, 0);
    assert!(report.cost < 25.0);
    assert_eq!(report.cost, lowest);
    assert_eq!(report.cost.to_bits(), (x[0] * x[0]).to_bits());
}

#[test]
fn failed_quasi_newton_search_falls_back_once_to_steepest_descent() {
    // x² from 3 with an honest gradient for the first two evaluations: a steepest-descent step
    // to 2, a quasi-Newton step to the minimum 0. From then on the gradient lies (+1), so the
    // next quasi-Newton direction points away from 0 and no trial decreases the cost: that
    // search fails, the steepest-descent retry fails too, and the run stops at 0.
    let mut calls = 0;
    let mut objective = |x: &[f64], g: &mut [f64]| {
        calls += 1;
        g[0] = if calls <= 2 { 2.0 * x[0] } else { 1.0 };
        x[0] * x[0]
    };
    let options = LbfgsOptions::default();
    let mut x = [3.0];
    let report = minimize(&mut x, &mut objective, &options).unwrap();
    eprintln!("fallback: {report:?}, x = {x:?}");
    assert_eq!(report.termination, Termination::LineSearchFailed);
    assert_eq!(report.iterations, 2);
    // Start, two accepted trials, then one full quasi-Newton and one full steepest-descent
    // search: exactly one fallback.
    assert_eq!(report.evaluations, 3 + 2 * options.max_line_search);
    assert_eq!((x, report.cost), ([0.0], 0.0));
}

#[test]
fn ascent_gradient_leaves_the_start_untouched() {
    // The gradient has the wrong sign: every trial increases the cost, and the start is kept.
    let objective = |x: &[f64], g: &mut [f64]| {
        g[0] = -2.0 * (x[0] - 1.0);
        (x[0] - 1.0).powi(2)
    };
    let mut x = [3.0];
    let report = minimize(&mut x, objective, &LbfgsOptions::default()).unwrap();
    assert_eq!(report.termination, Termination::LineSearchFailed);
    assert_eq!(x, [3.0]);
    assert_eq!(report.cost, 4.0);
}

#[test]
fn non_finite_start_is_an_error() {
    let mut x = [-1.0];
    let log = |x: &[f64], g: &mut [f64]| {
        g[0] = -1.0 / x[0];
        -x[0].ln()
    };
    let err = minimize(&mut x, log, &LbfgsOptions::default()).unwrap_err();
    assert!(
        matches!(err, LbfgsError::NonFiniteStart { cost } if cost.is_nan()),
        "{err:?}"
    );

    let bad_gradient = |_: &[f64], g: &mut [f64]| {
        g[0] = f64::INFINITY;
        2.0
    };
    let err = minimize(&mut x, bad_gradient, &LbfgsOptions::default()).unwrap_err();
    assert_eq!(err, LbfgsError::NonFiniteStart { cost: 2.0 });
    assert_eq!(x, [-1.0]);
}

#[test]
fn invalid_options_are_errors() {
    let mut x = [0.0];
    let quadratic = |x: &[f64], g: &mut [f64]| {
        g[0] = 2.0 * x[0];
        x[0] * x[0]
    };
    let cases = [
        (
            LbfgsOptions {
                memory: 0,
                ..Default::default()
            },
            "memory",
            0.0,
        ),
        (
            LbfgsOptions {
                armijo: 0.95,
                ..Default::default()
            },
            "wolfe",
            0.9,
        ),
        (
            LbfgsOptions {
                armijo: 0.5,
                wolfe: 0.5,
                ..Default::default()
            },
            "wolfe",
            0.5,
        ),
        (
            LbfgsOptions {
                armijo: 0.0,
                ..Default::default()
            },
            "armijo",
            0.0,
        ),
        (
            LbfgsOptions {
                past: 0,
                ..Default::default()
            },
            "past",
            0.0,
        ),
        (
            LbfgsOptions {
                max_line_search: 0,
                ..Default::default()
            },
            "max_line_search",
            0.0,
        ),
        (
            LbfgsOptions {
                cautious_epsilon: -1.0,
                ..Default::default()
            },
            "cautious_epsilon",
            -1.0,
        ),
    ];
    for (options, name, value) in cases {
        let err = minimize(&mut x, quadratic, &options).unwrap_err();
        assert_eq!(err, LbfgsError::InvalidOption { name, value });
    }
    let nan = LbfgsOptions {
        relative_tolerance: f64::NAN,
        ..Default::default()
    };
    let err = minimize(&mut x, quadratic, &nan).unwrap_err();
    assert!(matches!(
        err,
        LbfgsError::InvalidOption {
            name: "relative_tolerance",
            ..
        }
    ));
}

#[test]
fn zero_gradient_start_stops_at_once() {
    let mut evaluations = 0;
    let mut objective = |x: &[f64], g: &mut [f64]| {
        evaluations += 1;
        g[0] = 2.0 * x[0];
        x[0] * x[0]
    };
    let mut x = [0.0];
    let report = minimize(&mut x, &mut objective, &LbfgsOptions::default()).unwrap();
    assert_eq!(report.termination, Termination::Gradient);
    assert_eq!(
        (report.iterations, report.evaluations, evaluations),
        (0, 1, 1)
    );
}
