//! Eigenvalues and eigenvectors of a real state matrix, and what a flight-dynamics reader wants
//! from each: natural frequency, damping, time constant or period.
//!
//! nalgebra gives the eigenvalues of a general real matrix (real Schur form) but no
//! eigenvectors, so each distinct eigenvalue `λ` (repeated ones grouped) gets its eigenspace
//! as the null space of `A − λI` from a complex SVD. A rigid body has repeated eigenvalues
//! (three position integrators, heading, the quaternion's norm direction) and, without
//! aerodynamic damping, defective ones (Jordan chains position → velocity → attitude → rate),
//! whose computed eigenvalues scatter around the true one by `ε^{1/k}`: such a cluster is
//! recognized by its mean (well conditioned) and radius, snapped to its mean, and given the null
//! space of `(A − λI)^j` (the generalized eigenspace) for the smallest `j` that has the
//! cluster's dimension. The basis of a repeated eigenvalue is then rotated to the sparsest one
//! (reduced row echelon form with the largest pivots), so that the three position integrators
//! come out as three position vectors rather than arbitrary mixtures.

use nalgebra::{Complex, DMatrix, DVector};

/// One eigenvalue with its (generalized) eigenvector, normalized so that its largest
/// component is 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigen {
    pub value: Complex<f64>,
    pub vector: DVector<Complex<f64>>,
}

impl Eigen {
    /// Natural frequency ω_n = |λ|, rad/s.
    pub fn natural_frequency(&self) -> f64 {
        self.value.norm()
    }

    /// Damping ratio ζ = −Re λ / |λ| (NaN for λ = 0).
    pub fn damping(&self) -> f64 {
        let w = self.natural_frequency();
        if w > 0.0 {
            -self.value.re / w
        } else {
            f64::NAN
        }
    }

    /// Time constant of a real eigenvalue, −1/λ s (negative for an unstable one); `None` for an
    /// oscillatory or zero one.
    pub fn time_constant(&self) -> Option<f64> {
        (self.value.im == 0.0 && self.value.re != 0.0).then(|| -1.0 / self.value.re)
    }

    /// Period of an oscillatory eigenvalue, 2π/|Im λ| s.
    pub fn period(&self) -> Option<f64> {
        (self.value.im != 0.0).then(|| std::f64::consts::TAU / self.value.im.abs())
    }
}

/// Every eigenvalue of `a` with a vector (a repeated one once per multiplicity, each with its
/// own basis vector), sorted by decreasing |λ|.
pub fn eigen_decomposition(a: &DMatrix<f64>) -> Vec<Eigen> {
    let n = a.nrows();
    if n == 0 {
        return Vec::new();
    }
    let scale = a.norm().max(1.0);
    let values: Vec<Complex<f64>> = a.clone().complex_eigenvalues().iter().copied().collect();
    let mut out = Vec::with_capacity(n);
    for (center, k) in clusters(&values, scale) {
        let basis = eigenspace(a, center, k, scale);
        for v in basis {
            out.push(Eigen {
                value: center,
                vector: v,
            });
        }
    }
    out.sort_by(|x, y| {
        let key = |e: &Eigen| (e.value.norm(), e.value.im);
        key(y)
            .partial_cmp(&key(x))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    out
}

/// Groups the computed eigenvalues into (center, multiplicity): around each value, the largest
/// group of its nearest neighbours that [`is_cluster`] accepts; the center is the group's mean
/// (well conditioned even when the members are not), snapped to the real axis and to zero when
/// within rounding of them.
pub fn clusters(values: &[Complex<f64>], scale: f64) -> Vec<(Complex<f64>, usize)> {
    let mut remaining: Vec<Complex<f64>> = values.to_vec();
    let mut out = Vec::new();
    while let Some(&first) = remaining.first() {
        // Candidates near `first`, nearest first; take the largest group that passes.
        let mut near: Vec<(f64, usize)> = remaining
            .iter()
            .enumerate()
            .map(|(i, z)| ((z - first).norm(), i))
            .filter(|(d, _)| *d <= 0.1 * scale)
            .collect();
        near.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(std::cmp::Ordering::Equal));
        let mut chosen = vec![0usize];
        for k in (2..=near.len()).rev() {
            let members: Vec<usize> = near[..k].iter().map(|(_, i)| *i).collect();
            if is_cluster(&remaining, &members, scale) {
                chosen = members;
                break;
            }
        }
        let k = chosen.len();
        let mut mean = chosen.iter().map(|&i| remaining[i]).sum::<Complex<f64>>() / k as f64;
        if mean.im.abs() <= REPEATED * scale {
            mean.im = 0.0;
        }
        if mean.norm() <= REPEATED * scale {
            mean = Complex::new(0.0, 0.0);
        }
        chosen.sort_unstable_by(|a, b| b.cmp(a));
        for i in chosen {
            remaining.remove(i);
        }
        out.push((mean, k));
    }
    out
}

/// The longest Jordan chain expected: a rigid body without damping, position ← velocity ←
/// attitude ← rate.
const MAX_CHAIN: usize = 4;

/// Eigenvalues closer than this (relative to ‖A‖) are one repeated eigenvalue, and a center
/// this close to zero or to the real axis is put on it. It is far below any separation that
/// means something physically (a time constant of 10⁹/‖A‖ s), and above the noise of the
/// Jacobians (rounding in the FMU's arithmetic, or the truncation of a reference model's finite
/// differences in the tests).
const REPEATED: f64 = 1e-9;

/// Whether `members` of `values` are one eigenvalue, repeated or defective: a radius `r` about
/// their mean below [`REPEATED`]` ‖A‖` or, for a defective eigenvalue whose longest
/// Jordan chain has length `j ≤` [`MAX_CHAIN`], `(r/‖A‖)^j ≤ 10⁴ ε` (a Jordan block perturbed by
/// rounding δ ~ ε‖A‖ splits into a circle of radius `(δ ∏ couplings)^{1/j}`); and no other
/// eigenvalue within 1000 radii, which keeps a small physical eigenvalue (a slow spiral) out of
/// a scattered cluster at zero.
fn is_cluster(values: &[Complex<f64>], members: &[usize], scale: f64) -> bool {
    let eps = f64::EPSILON;
    let k = members.len();
    let mean = members.iter().map(|&i| values[i]).sum::<Complex<f64>>() / k as f64;
    let radius = members
        .iter()
        .map(|&i| (values[i] - mean).norm())
        .fold(0.0, f64::max);
    let rel = radius / scale;
    let tight = rel <= REPEATED || rel.powi(k.min(MAX_CHAIN) as i32) <= 1e4 * eps;
    let gap = values
        .iter()
        .enumerate()
        .filter(|(i, _)| !members.contains(i))
        .map(|(_, z)| (z - mean).norm())
        .fold(f64::INFINITY, f64::min);
    tight && gap >= 1e3 * radius
}

/// `k` vectors spanning the (generalized) eigenspace of `center`, sparsest basis first.
fn eigenspace(
    a: &DMatrix<f64>,
    center: Complex<f64>,
    k: usize,
    scale: f64,
) -> Vec<DVector<Complex<f64>>> {
    let n = a.nrows();
    let shifted: DMatrix<Complex<f64>> =
        a.map(|x| Complex::new(x, 0.0)) - DMatrix::identity(n, n) * center;
    let mut power = shifted.clone();
    let mut basis = smallest_singular_vectors(&power, k);
    for j in 1..k.max(1) {
        let tol = 1e-8 * scale.powi(j as i32);
        if basis.1 <= tol {
            break;
        }
        power = &power * &shifted;
        basis = smallest_singular_vectors(&power, k);
    }
    sparsest_basis(basis.0).into_iter().map(normalize).collect()
}

/// The right singular vectors of the `k` smallest singular values (columns) and the largest of
/// those `k` values.
fn smallest_singular_vectors(m: &DMatrix<Complex<f64>>, k: usize) -> (DMatrix<Complex<f64>>, f64) {
    let n = m.ncols();
    let svd = m.clone().svd(false, true);
    let v_t = svd.v_t.expect("requested");
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&i, &j| {
        svd.singular_values[i]
            .partial_cmp(&svd.singular_values[j])
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let k = k.min(order.len());
    let mut basis = DMatrix::zeros(n, k);
    for (c, &i) in order[..k].iter().enumerate() {
        for r in 0..n {
            basis[(r, c)] = v_t[(i, r)].conj();
        }
    }
    let worst = order[..k]
        .iter()
        .map(|&i| svd.singular_values[i])
        .fold(0.0, f64::max);
    (basis, worst)
}

/// Gauss-Jordan elimination of the basis (as rows) with the largest remaining entry as pivot:
/// each vector then has a 1 at its own pivot state and 0 at the others' pivots.
pub fn sparsest_basis(basis: DMatrix<Complex<f64>>) -> Vec<DVector<Complex<f64>>> {
    let mut rows = basis.transpose();
    let (k, n) = rows.shape();
    let mut used_cols = vec![false; n];
    for r in 0..k {
        let mut best = (0.0, r, 0);
        for rr in r..k {
            for c in (0..n).filter(|&c| !used_cols[c]) {
                let mag = rows[(rr, c)].norm();
                if mag > best.0 {
                    best = (mag, rr, c);
                }
            }
        }
        let (mag, pr, pc) = best;
        if mag == 0.0 {
            break;
        }
        rows.swap_rows(r, pr);
        used_cols[pc] = true;
        let pivot = rows[(r, pc)];
        let scaled = rows.row(r).map(|x| x / pivot);
        rows.set_row(r, &scaled);
        for rr in (0..k).filter(|&rr| rr != r) {
            let f = rows[(rr, pc)];
            if f != Complex::new(0.0, 0.0) {
                let sub = rows.row(r).map(|x| x * f);
                let new = rows.row(rr) - sub;
                rows.set_row(rr, &new);
            }
        }
    }
    (0..k).map(|r| rows.row(r).transpose()).collect()
}

/// Scales `v` so that its largest component is exactly 1; tiny components (below 1e-12 of it)
/// are set to 0 so that the dominant states read cleanly.
pub fn normalize(v: DVector<Complex<f64>>) -> DVector<Complex<f64>> {
    let Some((i, peak)) = v
        .iter()
        .enumerate()
        .map(|(i, x)| (i, x.norm()))
        .max_by(|a, b| a.1.partial_cmp(&b.1).unwrap_or(std::cmp::Ordering::Equal))
    else {
        return v;
    };
    if peak == 0.0 {
        return v;
    }
    let pivot = v[i];
    v.map(|x| {
        let y = x / pivot;
        if y.norm() < 1e-12 {
            Complex::new(0.0, 0.0)
        } else {
            y
        }
    })
}
