//! SO(3) helpers shared by the flatness tests.

use nalgebra::{Matrix3, Vector3};

/// `Log(R_aᵀ R_b)` (angles < π/2), accurate at small angles (nalgebra's acos-based angle
/// loses half the digits there).
pub fn log_rel(a: &Matrix3<f64>, b: &Matrix3<f64>) -> Vector3<f64> {
    let m = a.transpose() * b;
    let w = 0.5
        * Vector3::new(
            m[(2, 1)] - m[(1, 2)],
            m[(0, 2)] - m[(2, 0)],
            m[(1, 0)] - m[(0, 1)],
        );
    let s = w.norm();
    if s == 0.0 {
        return w;
    }
    w * (s.atan2(0.5 * (m.trace() - 1.0)) / s)
}
