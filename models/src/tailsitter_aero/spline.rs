//! Cubic-spline second derivatives (natural and periodic) and the cell weights that evaluate
//! them. A cubic spline on `[x_i, x_{i+1}]` with `t = (x − x_i)/h` is
//! `A y_i + B y_{i+1} + C M_i + D M_{i+1}`, `A = 1 − t`, `B = t`, `C = (A³ − A) h²/6`,
//! `D = (B³ − B) h²/6`, where `M` are the second derivatives at the knots.

use crate::dual::{DualScalar, clamp};

/// Solves the tridiagonal system `a_i x_{i−1} + b_i x_i + c_i x_{i+1} = r_i` (Thomas).
fn thomas(a: &[f64], b: &[f64], c: &[f64], r: &[f64], x: &mut [f64]) {
    let n = b.len();
    let mut cp = vec![0.0; n];
    let mut denom = b[0];
    cp[0] = c[0] / denom;
    x[0] = r[0] / denom;
    for i in 1..n {
        denom = b[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / denom;
        x[i] = (r[i] - a[i] * x[i - 1]) / denom;
    }
    for i in (0..n - 1).rev() {
        x[i] -= cp[i] * x[i + 1];
    }
}

/// Second derivatives of the natural cubic spline (`M = 0` at both ends) through `(x, y)`.
pub(crate) fn natural(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let k = n - 2;
    let (mut a, mut b, mut c, mut r) = (vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]);
    for j in 0..k {
        let i = j + 1;
        let h0 = x[i] - x[i - 1];
        let h1 = x[i + 1] - x[i];
        a[j] = if j > 0 { h0 } else { 0.0 };
        b[j] = 2.0 * (h0 + h1);
        c[j] = if j + 1 < k { h1 } else { 0.0 };
        r[j] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    }
    thomas(&a, &b, &c, &r, &mut m[1..n - 1]);
    m
}

/// Second derivatives of the periodic cubic spline through `(x, y)` with `y[n] = y[0]`
/// (period `x[n] − x[0]`); returns `M` with `M[n] = M[0]`. Needs at least 3 intervals.
/// The cyclic system is solved by Sherman–Morrison (Numerical Recipes §2.7).
pub(crate) fn periodic(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len() - 1;
    debug_assert!(n >= 3);
    let h = |i: usize| x[i + 1] - x[i];
    let (mut a, mut b, mut c, mut r) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let im = if i == 0 { n - 1 } else { i - 1 };
        let (h0, h1) = (h(im), h(i));
        a[i] = h0;
        b[i] = 2.0 * (h0 + h1);
        c[i] = h1;
        let y_prev = if i == 0 { y[n - 1] } else { y[i - 1] };
        r[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y_prev) / h0);
    }
    // Corners: A[0][n−1] = a[0] (beta), A[n−1][0] = c[n−1] (alpha).
    let beta = a[0];
    let alpha = c[n - 1];
    let gamma = -b[0];
    let mut bb = b.clone();
    bb[0] = b[0] - gamma;
    bb[n - 1] = b[n - 1] - alpha * beta / gamma;
    a[0] = 0.0;
    c[n - 1] = 0.0;
    let mut xs = vec![0.0; n];
    thomas(&a, &bb, &c, &r, &mut xs);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = alpha;
    let mut z = vec![0.0; n];
    thomas(&a, &bb, &c, &u, &mut z);
    let fact = (xs[0] + beta * xs[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    let mut m: Vec<f64> = xs.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect();
    m.push(m[0]);
    m
}

/// Index of the cell `[x_i, x_{i+1}]` holding `v` (clamped to the grid) and `t ∈ [0, 1]`.
///
/// Generic: the cell comes from the real part; at a knot `t` carries the derivative of the cell
/// to its right (the one-sided derivative of the piece taken), outside the grid 0.
#[inline]
pub(crate) fn locate<T: DualScalar>(x: &[f64], v: T) -> (usize, T) {
    let n = x.len();
    if n < 2 {
        return (0, T::zero());
    }
    let i = x.partition_point(|&xi| xi <= v.re()).clamp(1, n - 1) - 1;
    let t = clamp((v - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0);
    (i, t)
}

/// Spline weights of one cell: value `[A, B, C, D]`, first and second derivative weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Weights {
    pub w: [f64; 4],
    pub d1: [f64; 4],
    pub d2: [f64; 4],
}

#[inline]
pub(crate) fn value_weights<T: DualScalar>(t: T, h: f64) -> [T; 4] {
    let a = T::one() - t;
    let b = t;
    let h6 = h * h / 6.0;
    [a, b, (a * a * a - a) * h6, (b * b * b - b) * h6]
}

#[inline]
pub(crate) fn weights(t: f64, h: f64) -> Weights {
    let a = 1.0 - t;
    let b = t;
    Weights {
        w: value_weights(t, h),
        d1: [
            -1.0 / h,
            1.0 / h,
            -(3.0 * a * a - 1.0) * h / 6.0,
            (3.0 * b * b - 1.0) * h / 6.0,
        ],
        d2: [0.0, 0.0, a, b],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(x: &[f64], y: &[f64], m: &[f64], v: f64) -> (f64, f64, f64) {
        let (i, t) = locate(x, v);
        let w = weights(t, x[i + 1] - x[i]);
        let f = |k: &[f64; 4]| k[0] * y[i] + k[1] * y[i + 1] + k[2] * m[i] + k[3] * m[i + 1];
        (f(&w.w), f(&w.d1), f(&w.d2))
    }

    #[test]
    fn periodic_spline_reproduces_sine_on_uneven_grid() {
        let tau = std::f64::consts::TAU;
        let mut x: Vec<f64> = (0..=40)
            .map(|i| -tau / 2.0 + tau * i as f64 / 40.0)
            .collect();
        x[7] += 0.03;
        x[20] -= 0.05;
        let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
        let mut y = y;
        y[40] = y[0];
        let m = periodic(&x, &y);
        for k in 0..200 {
            let v = -3.1 + 6.2 * k as f64 / 199.0;
            let (f, d, dd) = eval(&x, &y, &m, v);
            assert!((f - v.sin()).abs() < 1e-4, "{v}");
            assert!((d - v.cos()).abs() < 3e-3, "{v}");
            assert!((dd + v.sin()).abs() < 5e-2, "{v}");
        }
        // Periodic: derivatives match across the wrap.
        let (_, d0, dd0) = eval(&x, &y, &m, x[0]);
        let (_, d1, dd1) = eval(&x, &y, &m, x[40]);
        assert!((d0 - d1).abs() < 1e-12 && (dd0 - dd1).abs() < 1e-12);
    }

    #[test]
    fn natural_spline_is_exact_for_lines() {
        let x = [-1.0, -0.2, 0.0, 0.5, 2.0];
        let y: Vec<f64> = x.iter().map(|v| 3.0 * v - 1.0).collect();
        let m = natural(&x, &y);
        assert!(m.iter().all(|v| v.abs() < 1e-12));
    }
}
