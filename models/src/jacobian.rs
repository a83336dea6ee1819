//! Directional derivatives and Jacobians of generic maps by forward-mode dual numbers.
//!
//! A map written once over [`DualScalar`](crate::dual::DualScalar), `f(x: &[T]) -> Vec<T>`,
//! gives `J v` exactly (to rounding) in one `Dual64` pass seeded with `v`, and the full
//! Jacobian in one pass per column. This is what a directional or adjoint derivative of an FMU
//! needs (`Jᵀ w` from the full Jacobian); nothing here knows about FMI.

use nalgebra::DMatrix;
use num_dual::Dual64;

/// `(f(x), J(x) v)`: one evaluation of `f` on `x + ε v`.
pub fn directional_derivative<F>(f: F, x: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>)
where
    F: Fn(&[Dual64]) -> Vec<Dual64>,
{
    assert_eq!(x.len(), v.len(), "seed and point of different length");
    let xd: Vec<Dual64> = x.iter().zip(v).map(|(&a, &b)| Dual64::new(a, b)).collect();
    let y = f(&xd);
    (
        y.iter().map(|d| d.re).collect(),
        y.iter().map(|d| d.eps).collect(),
    )
}

/// `(f(x), J(x))` with `J[(i, j)] = ∂f_i/∂x_j`: one [`directional_derivative`] per column
/// (seed `e_j`).
pub fn jacobian<F>(f: F, x: &[f64]) -> (Vec<f64>, DMatrix<f64>)
where
    F: Fn(&[Dual64]) -> Vec<Dual64>,
{
    let mut value = Vec::new();
    let mut columns = Vec::with_capacity(x.len());
    for j in 0..x.len() {
        let mut e = vec![0.0; x.len()];
        e[j] = 1.0;
        let (y, col) = directional_derivative(&f, x, &e);
        value = y;
        columns.push(col);
    }
    if x.is_empty() {
        value = directional_derivative(&f, x, &[]).0;
    }
    let m = value.len();
    let jac = DMatrix::from_fn(m, x.len(), |i, j| columns[j][i]);
    (value, jac)
}

/// `Jᵀ(x) w`, the adjoint derivative, from the full [`jacobian`].
pub fn adjoint_derivative<F>(f: F, x: &[f64], w: &[f64]) -> Vec<f64>
where
    F: Fn(&[Dual64]) -> Vec<Dual64>,
{
    let (y, jac) = jacobian(f, x);
    assert_eq!(y.len(), w.len(), "adjoint seed of the wrong length");
    (0..x.len())
        .map(|j| (0..y.len()).map(|i| jac[(i, j)] * w[i]).sum())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::{DualScalar, sin_cos};

    fn f<T: DualScalar>(x: &[T]) -> Vec<T> {
        let (s, c) = sin_cos(x[0]);
        vec![s * x[1], c + x[1] * x[1] * 3.0]
    }

    #[test]
    fn jacobian_of_a_small_map_is_exact() {
        let x = [0.7, -1.3];
        let (y, j) = jacobian(f, &x);
        assert_eq!(y, f(&x));
        let (s, c) = x[0].sin_cos();
        let expect = [[c * x[1], s], [-s, 6.0 * x[1]]];
        for (r, row) in expect.iter().enumerate() {
            for (k, e) in row.iter().enumerate() {
                assert!((j[(r, k)] - e).abs() < 1e-15, "({r}, {k})");
            }
        }
        let (_, jv) = directional_derivative(f, &x, &[2.0, -1.0]);
        assert!((jv[0] - (2.0 * expect[0][0] - expect[0][1])).abs() < 1e-14);
        let a = adjoint_derivative(f, &x, &[1.0, 0.5]);
        assert!((a[1] - (expect[0][1] + 0.5 * expect[1][1])).abs() < 1e-14);
    }
}
