//! The smooth maps of the unconstrained problem: the smoothed exact penalty of a constraint
//! violation and the positive map of a free duration.

/// Width of the smoothing of [`smoothed_l1`] in relative violation (1 %).
pub const SMOOTHING: f64 = 1e-2;

/// Smoothed L1 of a violation `x` (value, derivative): 0 for `x ≤ 0`, the cubic
/// `(μ − x/2)(x/μ)³` on `[0, μ]` (C² at 0, C¹ at μ) and `x − μ/2` beyond. An exact penalty:
/// with a weight above the constraint's multiplier the minimiser is feasible up to `μ`.
pub fn smoothed_l1(x: f64) -> (f64, f64) {
    let mu = SMOOTHING;
    if x <= 0.0 {
        (0.0, 0.0)
    } else if x < mu {
        let r = x / mu;
        ((mu - 0.5 * x) * r * r * r, r * r * (3.0 - 2.0 * r))
    } else {
        (x - 0.5 * mu, 1.0)
    }
}

/// Piece duration from its unconstrained variable (value, derivative): `τ²/2 + τ + 1` for
/// `τ > 0`, `1/(τ²/2 − τ + 1)` otherwise. C², positive, and linear-quadratic growth instead of
/// `e^τ`'s, which keeps the Hessian of long durations well conditioned.
pub fn duration_of(tau: f64) -> (f64, f64) {
    if tau > 0.0 {
        (0.5 * tau * tau + tau + 1.0, tau + 1.0)
    } else {
        let d = 0.5 * tau * tau - tau + 1.0;
        (1.0 / d, (1.0 - tau) / (d * d))
    }
}

/// Inverse of [`duration_of`] (`t > 0`).
pub fn tau_of(t: f64) -> f64 {
    if t > 1.0 {
        (2.0 * t - 1.0).sqrt() - 1.0
    } else {
        1.0 - (2.0 / t - 1.0).sqrt()
    }
}
