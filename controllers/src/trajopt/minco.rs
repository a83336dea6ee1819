//! MINCO for `s = 4` (Wang et al. 2022, "Geometrically constrained trajectory optimization for
//! multicopters", §IV): the piecewise polynomial that minimises `∫‖p⁽⁴⁾‖² dt` through given
//! intermediate points at given piece durations, with `p⁽⁰:³⁾` fixed at both ends, is the unique
//! solution of a banded linear system `A(T) c = b(q)`: 7th-order pieces, C⁶ at every knot.
//!
//! That map `(q, T) ↦ c` is the parameterization of Lu et al. 2023 §6.2: the optimizer moves
//! the points `q` and durations `T`, and any cost of the coefficients `c` is carried back by
//! the adjoint of the same factorization, `Aᵀλ = ∂K/∂c`:
//! `∂K/∂qᵢ = λ_(waypoint row i)` and `∂K/∂Tᵢ = ∂K/∂Tᵢ|explicit − λᵀ (∂A/∂Tᵢ) c`.
//!
//! # Ends with the snap fixed
//! The trajectory file format asks for C⁴ everywhere, and a plan joins several optimized
//! segments at states where only `p⁽⁰:³⁾` is given. With [`EndCondition::Snap`] an end also
//! fixes `p⁽⁴⁾` (0 at steady boundary states), so consecutive segments and the
//! constant-velocity extrapolation beyond a trajectory's ends join C⁴. The end piece then
//! carries one coefficient more (order 8; order 9 when a single piece has both ends so) so
//! that the system stays square; inner knots are unchanged.

use super::banded::BandMatrix;
use crate::trajectory::{Piece, Trajectory, TrajectoryError, falling_factorial};
use nalgebra::Vector3;

/// Sub- and super-diagonals of MINCO's system for the row order used here (at most 9; see
/// [`Minco::assemble`]).
pub const BANDWIDTH: usize = 9;

/// Which derivatives of the flat output an end of the trajectory fixes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndCondition {
    /// `p⁽⁰:³⁾` (MINCO `s = 4`).
    Jerk,
    /// `p⁽⁰:⁴⁾`: the end piece gains one coefficient.
    Snap,
}

impl EndCondition {
    fn count(self) -> usize {
        match self {
            EndCondition::Jerk => 4,
            EndCondition::Snap => 5,
        }
    }
}

/// The linear condition one row of `A c = b` states.
#[derive(Clone, Copy, Debug)]
enum Row {
    /// `p₀⁽ᵈ⁾(0) = head_d`.
    Head(usize),
    /// `pᵢ(Tᵢ) = qᵢ`.
    Waypoint(usize),
    /// `pᵢ⁽ᵈ⁾(Tᵢ) − pᵢ₊₁⁽ᵈ⁾(0) = 0`.
    Continuity(usize, usize),
    /// `p_{M−1}⁽ᵈ⁾(T_{M−1}) = tail_d`.
    Tail(usize),
}

/// Why MINCO has no solution.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MincoError {
    /// Wrong number of points or durations, or a duration not finite and > 0.
    #[error("MINCO input: {0}")]
    Input(String),
    /// A zero pivot (a duration too small or too large for the factorization).
    #[error("MINCO system is singular at row {0} (a piece duration out of range)")]
    Singular(usize),
}

/// MINCO for `M` pieces: the ends, the band factors and the coefficients of the last
/// [`Minco::solve`]. Reused across evaluations without reallocating.
#[derive(Clone, Debug)]
pub struct Minco {
    head: [[f64; 3]; 5],
    tail: [[f64; 3]; 5],
    head_condition: EndCondition,
    tail_condition: EndCondition,
    counts: Vec<usize>,
    offsets: Vec<usize>,
    rows: Vec<Row>,
    durations: Vec<f64>,
    matrix: BandMatrix,
    coefficients: Vec<[f64; 3]>,
    adjoint: Vec<[f64; 3]>,
}

impl Minco {
    /// MINCO with `pieces ≥ 1` pieces between `head` and `tail` (`p⁽⁰:⁴⁾`; the snap is used only
    /// where the condition is [`EndCondition::Snap`]).
    pub fn new(
        pieces: usize,
        head: [Vector3<f64>; 5],
        head_condition: EndCondition,
        tail: [Vector3<f64>; 5],
        tail_condition: EndCondition,
    ) -> Self {
        assert!(pieces >= 1, "MINCO needs at least one piece");
        let (h, t) = (head_condition.count(), tail_condition.count());
        let counts: Vec<usize> = (0..pieces)
            .map(|i| 8 + usize::from(i == 0) * (h - 4) + usize::from(i == pieces - 1) * (t - 4))
            .collect();
        let offsets = counts
            .iter()
            .scan(0, |acc, &n| {
                let o = *acc;
                *acc += n;
                Some(o)
            })
            .collect();
        let n: usize = counts.iter().sum();
        Self {
            head: head.map(|v| v.into()),
            tail: tail.map(|v| v.into()),
            head_condition,
            tail_condition,
            rows: row_order(pieces, h, t),
            counts,
            offsets,
            durations: vec![0.0; pieces],
            matrix: BandMatrix::zeros(n, BANDWIDTH, BANDWIDTH),
            coefficients: vec![[0.0; 3]; n],
            adjoint: vec![[0.0; 3]; n],
        }
    }

    /// Number of pieces.
    pub fn pieces(&self) -> usize {
        self.counts.len()
    }

    /// Conditions at the start and end.
    pub fn end_conditions(&self) -> (EndCondition, EndCondition) {
        (self.head_condition, self.tail_condition)
    }

    /// Durations of the last solve.
    pub fn durations(&self) -> &[f64] {
        &self.durations
    }

    /// Coefficients of piece `i` (ascending powers of local time).
    pub fn piece(&self, i: usize) -> &[[f64; 3]] {
        &self.coefficients[self.offsets[i]..self.offsets[i] + self.counts[i]]
    }

    /// Solves for the coefficients through `points` (`M − 1` inner points) with `durations`
    /// (`M`, finite and > 0).
    pub fn solve(&mut self, points: &[Vector3<f64>], durations: &[f64]) -> Result<(), MincoError> {
        let m = self.pieces();
        if points.len() + 1 != m || durations.len() != m {
            return Err(MincoError::Input(format!(
                "{} pieces need {} inner points and {m} durations, got {} and {}",
                m,
                m - 1,
                points.len(),
                durations.len()
            )));
        }
        if let Some((i, t)) = durations
            .iter()
            .enumerate()
            .find(|(_, t)| !(t.is_finite() && **t > 0.0))
        {
            return Err(MincoError::Input(format!(
                "duration {i} = {t} must be finite and > 0"
            )));
        }
        self.durations.copy_from_slice(durations);
        self.assemble();
        self.matrix.factor().map_err(MincoError::Singular)?;
        for (r, row) in self.rows.iter().enumerate() {
            self.coefficients[r] = match *row {
                Row::Head(d) => self.head[d],
                Row::Tail(d) => self.tail[d],
                Row::Waypoint(i) => points[i].into(),
                Row::Continuity(..) => [0.0; 3],
            };
        }
        self.matrix.solve(&mut self.coefficients);
        Ok(())
    }

    /// Writes `A(T)`. Row order (GCOPTER's): the head rows pivot on the first coefficients of
    /// piece 0; at each knot four rows pivot on the remaining high coefficients of the left
    /// piece (`d = 4, 5, 6` and the waypoint; with a fixed head snap `d = 5, 6`, the waypoint,
    /// `d = 4`) and the continuity of `p⁽⁰:³⁾` on `c₀…c₃` of the right piece; the tail rows on
    /// the last coefficients. Every pivot is then a leading entry and no pivoting is needed.
    fn assemble(&mut self) {
        let n = self.coefficients.len();
        self.matrix.reset(n);
        for r in 0..self.rows.len() {
            match self.rows[r] {
                Row::Head(d) => *self.matrix.at(r, self.offsets[0] + d) = falling_factorial(d, d),
                Row::Tail(d) => self.write_end(r, self.pieces() - 1, d, 1.0),
                Row::Waypoint(i) => self.write_end(r, i, 0, 1.0),
                Row::Continuity(i, d) => {
                    self.write_end(r, i, d, 1.0);
                    *self.matrix.at(r, self.offsets[i + 1] + d) = -falling_factorial(d, d);
                }
            }
        }
    }

    /// `sign · pᵢ⁽ᵈ⁾(Tᵢ)` as row `r`: entries `k!/(k−d)! Tᵢ^(k−d)`.
    fn write_end(&mut self, r: usize, i: usize, d: usize, sign: f64) {
        let t = self.durations[i];
        let mut power = 1.0;
        for k in d..self.counts[i] {
            *self.matrix.at(r, self.offsets[i] + k) = sign * falling_factorial(k, d) * power;
            power *= t;
        }
    }

    /// `pᵢ⁽ᵈ⁾(τ)` of the current solution.
    pub fn derivative(&self, i: usize, tau: f64, d: usize) -> Vector3<f64> {
        let c = self.piece(i);
        let mut acc = Vector3::zeros();
        for k in (d..c.len()).rev() {
            acc = acc * tau + Vector3::from(c[k]) * falling_factorial(k, d);
        }
        acc
    }

    /// `Σᵢ ∫₀^Tᵢ ‖pᵢ⁽⁴⁾‖² dτ`, closed form.
    pub fn snap_energy(&self) -> f64 {
        (0..self.pieces())
            .map(|i| {
                let (c, t) = (self.piece(i), self.durations[i]);
                let mut e = 0.0;
                for k in 4..c.len() {
                    for l in 4..c.len() {
                        let p = (k + l - 7) as i32;
                        let dot = Vector3::from(c[k]).dot(&Vector3::from(c[l]));
                        e += falling_factorial(k, 4) * falling_factorial(l, 4) * dot * t.powi(p)
                            / p as f64;
                    }
                }
                e
            })
            .sum()
    }

    /// Adds `∂E/∂c` and the explicit `∂E/∂T` of [`snap_energy`](Self::snap_energy).
    pub fn add_snap_energy_gradient(&self, grad_c: &mut [[f64; 3]], grad_t: &mut [f64]) {
        for (i, grad_t) in grad_t.iter_mut().enumerate().take(self.pieces()) {
            let (c, t, o) = (self.piece(i), self.durations[i], self.offsets[i]);
            for k in 4..c.len() {
                for l in 4..c.len() {
                    let p = (k + l - 7) as i32;
                    let w = falling_factorial(k, 4) * falling_factorial(l, 4);
                    for a in 0..3 {
                        grad_c[o + k][a] += 2.0 * w * c[l][a] * t.powi(p) / p as f64;
                    }
                    let dot = Vector3::from(c[k]).dot(&Vector3::from(c[l]));
                    *grad_t += w * dot * t.powi(p - 1);
                }
            }
        }
    }

    /// Index of the first coefficient of piece `i` in the flat coefficient vector (what
    /// `grad_c` of [`propagate`](Self::propagate) is indexed by).
    pub fn offset(&self, i: usize) -> usize {
        self.offsets[i]
    }

    /// Number of coefficients in all.
    pub fn coefficient_count(&self) -> usize {
        self.coefficients.len()
    }

    /// Carries a cost gradient through the factorization: given `∂K/∂c` (consumed) and the
    /// explicit `∂K/∂T` in `grad_t`, adds `−λᵀ(∂A/∂Tᵢ)c` to `grad_t[i]` and writes
    /// `∂K/∂qᵢ` into `grad_points`.
    pub fn propagate(
        &mut self,
        grad_c: &[[f64; 3]],
        grad_t: &mut [f64],
        grad_points: &mut [Vector3<f64>],
    ) {
        self.adjoint.copy_from_slice(grad_c);
        self.matrix.solve_transposed(&mut self.adjoint);
        for (r, row) in self.rows.iter().enumerate() {
            let lambda = Vector3::from(self.adjoint[r]);
            let (i, d) = match *row {
                Row::Head(_) => continue,
                Row::Waypoint(i) => {
                    grad_points[i] = lambda;
                    (i, 0)
                }
                Row::Continuity(i, d) => (i, d),
                Row::Tail(d) => (self.pieces() - 1, d),
            };
            // ∂/∂Tᵢ of pᵢ⁽ᵈ⁾(Tᵢ) is pᵢ⁽ᵈ⁺¹⁾(Tᵢ).
            grad_t[i] -= lambda.dot(&self.derivative(i, self.durations[i], d + 1));
        }
    }

    /// The solution as a trajectory file's pieces from `start_time`.
    pub fn trajectory(
        &self,
        start_time: f64,
        initial_body_z: Option<[f64; 3]>,
        description: impl Into<String>,
    ) -> Result<Trajectory, TrajectoryError> {
        let pieces = (0..self.pieces())
            .map(|i| Piece::new(self.durations[i], self.piece(i).to_vec()))
            .collect();
        Trajectory::new(start_time, pieces, initial_body_z, description)
    }
}

/// The rows of `A` in pivot order (see [`Minco::assemble`]).
fn row_order(pieces: usize, head: usize, tail: usize) -> Vec<Row> {
    let mut rows: Vec<Row> = (0..head).map(Row::Head).collect();
    for i in 0..pieces - 1 {
        let high = if i == 0 && head == 5 {
            [
                Row::Continuity(i, 5),
                Row::Continuity(i, 6),
                Row::Waypoint(i),
                Row::Continuity(i, 4),
            ]
        } else {
            [
                Row::Continuity(i, 4),
                Row::Continuity(i, 5),
                Row::Continuity(i, 6),
                Row::Waypoint(i),
            ]
        };
        rows.extend(high);
        rows.extend((0..4).map(|d| Row::Continuity(i, d)));
    }
    rows.extend((0..tail).map(Row::Tail));
    rows
}
