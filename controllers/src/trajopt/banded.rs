//! A square banded matrix factored `A = LU` without pivoting, with solves for `A` and `Aᵀ`.
//!
//! MINCO's system (module [`super::minco`]) is banded with both bandwidths at most
//! [`super::minco::BANDWIDTH`] and is ordered so that every pivot is a leading coefficient of
//! its row (GCOPTER's ordering), so no pivoting is needed and the factorization stays inside
//! the band: O(n·b²) work, O(n·b) storage. The same factors solve the adjoint system that
//! carries cost gradients back to points and durations.

/// `n × n` matrix with `lower` sub- and `upper` super-diagonals, stored row by row.
#[derive(Clone, Debug)]
pub struct BandMatrix {
    n: usize,
    lower: usize,
    upper: usize,
    data: Vec<f64>,
}

impl BandMatrix {
    /// A zero matrix.
    pub fn zeros(n: usize, lower: usize, upper: usize) -> Self {
        Self {
            n,
            lower,
            upper,
            data: vec![0.0; n * (lower + upper + 1)],
        }
    }

    /// Resets every entry to zero and the order to `n` (keeps the allocation when it fits).
    pub fn reset(&mut self, n: usize) {
        self.n = n;
        self.data.clear();
        self.data.resize(n * (self.lower + self.upper + 1), 0.0);
    }

    fn index(&self, i: usize, j: usize) -> usize {
        debug_assert!(
            j + self.lower >= i && j <= i + self.upper,
            "({i}, {j}) outside the band"
        );
        i * (self.lower + self.upper + 1) + (j + self.lower - i)
    }

    /// Entry `(i, j)`, which must lie in the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[self.index(i, j)]
    }

    /// Mutable entry `(i, j)`, which must lie in the band.
    pub fn at(&mut self, i: usize, j: usize) -> &mut f64 {
        let k = self.index(i, j);
        &mut self.data[k]
    }

    /// Factors in place into unit-lower `L` (below the diagonal) and `U`. Returns the index of
    /// the first zero (or non-finite) pivot.
    pub fn factor(&mut self) -> Result<(), usize> {
        for k in 0..self.n {
            let pivot = self.get(k, k);
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(k);
            }
            let last_row = (k + self.lower).min(self.n - 1);
            let last_col = (k + self.upper).min(self.n - 1);
            for i in k + 1..=last_row {
                let l = self.get(i, k) / pivot;
                *self.at(i, k) = l;
                if l == 0.0 {
                    continue;
                }
                for j in k + 1..=last_col {
                    let u = self.get(k, j);
                    *self.at(i, j) -= l * u;
                }
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place for the factored matrix; `b` has `n` rows of `m` columns.
    pub fn solve<const M: usize>(&self, b: &mut [[f64; M]]) {
        let n = self.n;
        for i in 0..n {
            for j in i.saturating_sub(self.lower)..i {
                let l = self.get(i, j);
                let src = b[j];
                for (x, s) in b[i].iter_mut().zip(src) {
                    *x -= l * s;
                }
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..=(i + self.upper).min(n - 1) {
                let u = self.get(i, j);
                let src = b[j];
                for (x, s) in b[i].iter_mut().zip(src) {
                    *x -= u * s;
                }
            }
            let d = self.get(i, i);
            for x in b[i].iter_mut() {
                *x /= d;
            }
        }
    }

    /// Solves `Aᵀ x = b` in place for the factored matrix (`Uᵀ` forward, then `Lᵀ` backward).
    pub fn solve_transposed<const M: usize>(&self, b: &mut [[f64; M]]) {
        let n = self.n;
        for i in 0..n {
            for j in i.saturating_sub(self.upper)..i {
                let u = self.get(j, i);
                let src = b[j];
                for (x, s) in b[i].iter_mut().zip(src) {
                    *x -= u * s;
                }
            }
            let d = self.get(i, i);
            for x in b[i].iter_mut() {
                *x /= d;
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..=(i + self.lower).min(n - 1) {
                let l = self.get(j, i);
                let src = b[j];
                for (x, s) in b[i].iter_mut().zip(src) {
                    *x -= l * s;
                }
            }
        }
    }
}
