//! Closing the connections of a system of linearized components: plain matrices in, plain
//! matrices out, so the algebra is tested on its own.
//!
//! With all component states `x`, all component Real inputs `v` and all component Real outputs
//! `y` stacked, the components give (block-diagonally)
//!
//! ```text
//! ẋ = A x + B v,    y = C x + D v,
//! ```
//!
//! and the SSP connections (SSP 1.0 §5.3.4: a connection copies one output onto one input,
//! gain 1) plus the system's own inputs `u` (the inputs no connection drives) give
//! `v = L y + M u`. Substituting, `y = C x + D (L y + M u)`, so
//!
//! ```text
//! y = (I − D L)⁻¹ (C x + D M u) = C_s x + D_s u
//! ẋ = A x + B L y + B M u = (A + B L C_s) x + (B L D_s + B M) u.
//! ```
//!
//! `I − D L` is singular exactly when the direct feedthroughs around a loop of connections
//! multiply to one: an algebraic loop without a unique solution, reported as an error naming the
//! outputs that take part in it.

use nalgebra::DMatrix;

use crate::error::{Error, Result};

/// A linear time-invariant model `ẋ = A x + B u`, `y = C x + D u`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// Checks that the four matrices agree in size: A n×n, B n×m, C p×n, D p×m.
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>, c: DMatrix<f64>, d: DMatrix<f64>) -> Result<Self> {
        let (n, m, p) = (a.nrows(), b.ncols(), c.nrows());
        let ok =
            a.ncols() == n && b.nrows() == n && c.ncols() == n && d.nrows() == p && d.ncols() == m;
        if !ok {
            return Err(Error::Config(format!(
                "state-space sizes disagree: A {}×{}, B {}×{}, C {}×{}, D {}×{}",
                a.nrows(),
                a.ncols(),
                b.nrows(),
                b.ncols(),
                c.nrows(),
                c.ncols(),
                d.nrows(),
                d.ncols()
            )));
        }
        Ok(StateSpace { a, b, c, d })
    }

    /// Number of states.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.b.ncols()
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.c.nrows()
    }
}

/// The components side by side, unconnected: block-diagonal A, B, C, D in the given order.
pub fn block_diagonal(blocks: &[StateSpace]) -> StateSpace {
    let n: usize = blocks.iter().map(StateSpace::states).sum();
    let m: usize = blocks.iter().map(StateSpace::inputs).sum();
    let p: usize = blocks.iter().map(StateSpace::outputs).sum();
    let mut s = StateSpace {
        a: DMatrix::zeros(n, n),
        b: DMatrix::zeros(n, m),
        c: DMatrix::zeros(p, n),
        d: DMatrix::zeros(p, m),
    };
    let (mut i, mut j, mut k) = (0, 0, 0);
    for blk in blocks {
        let (bn, bm, bp) = (blk.states(), blk.inputs(), blk.outputs());
        s.a.view_mut((i, i), (bn, bn)).copy_from(&blk.a);
        s.b.view_mut((i, j), (bn, bm)).copy_from(&blk.b);
        s.c.view_mut((k, i), (bp, bn)).copy_from(&blk.c);
        s.d.view_mut((k, j), (bp, bm)).copy_from(&blk.d);
        i += bn;
        j += bm;
        k += bp;
    }
    s
}

/// Relative size of the smallest singular value of `I − D L` below which the loop is taken to
/// be algebraic (singular to working precision, with a margin for the rounding of `D`).
const SINGULAR_TOLERANCE: f64 = 1e-10;

/// The closed system of `open` (the stacked components) under `v = L y + M u`.
///
/// `l` is (inputs of `open`) × (outputs of `open`), `m` is (inputs of `open`) × (system
/// inputs). `output_names` (one per output of `open`) only serve the error message: a singular
/// `I − D L` is refused naming the outputs of the loop (the largest entries of its null vector).
pub fn close_loop(
    open: &StateSpace,
    l: &DMatrix<f64>,
    m: &DMatrix<f64>,
    output_names: &[String],
) -> Result<StateSpace> {
    let (nv, ny) = (open.inputs(), open.outputs());
    if l.shape() != (nv, ny) || m.nrows() != nv {
        return Err(Error::Config(format!(
            "connection matrices: L is {}×{} and M {}×{}, expected {nv}×{ny} and {nv}×k",
            l.nrows(),
            l.ncols(),
            m.nrows(),
            m.ncols()
        )));
    }
    let loop_matrix = DMatrix::identity(ny, ny) - &open.d * l;
    check_not_singular(&loop_matrix, output_names)?;
    let lu = loop_matrix.lu();
    let cs = lu
        .solve(&open.c)
        .ok_or_else(|| algebraic_loop_error(&[], 0.0))?;
    let ds = lu
        .solve(&(&open.d * m))
        .ok_or_else(|| algebraic_loop_error(&[], 0.0))?;
    let bl = &open.b * l;
    let a = &open.a + &bl * &cs;
    let b = &bl * &ds + &open.b * m;
    Ok(StateSpace { a, b, c: cs, d: ds })
}

/// Refuses a numerically singular `I − D L` (an empty one is fine).
fn check_not_singular(loop_matrix: &DMatrix<f64>, output_names: &[String]) -> Result<()> {
    if loop_matrix.is_empty() {
        return Ok(());
    }
    let svd = loop_matrix.clone().svd(false, true);
    let (mut i_min, mut s_min, mut s_max) = (0, f64::INFINITY, 0.0_f64);
    for (i, &s) in svd.singular_values.iter().enumerate() {
        s_max = s_max.max(s);
        if s < s_min {
            (i_min, s_min) = (i, s);
        }
    }
    if s_min.is_finite() && s_min > SINGULAR_TOLERANCE * s_max.max(1.0) {
        return Ok(());
    }
    // The right singular vector of the smallest singular value: the outputs y with
    // (I − D L) y = 0, i.e. the signals that circulate around the loop.
    let v_t = svd.v_t.expect("requested");
    let row = v_t.row(i_min);
    let peak = row.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let names: Vec<&str> = row
        .iter()
        .enumerate()
        .filter(|(_, x)| x.abs() >= 0.1 * peak)
        .map(|(k, _)| output_names.get(k).map(String::as_str).unwrap_or("?"))
        .collect();
    Err(algebraic_loop_error(&names, s_min))
}

fn algebraic_loop_error(outputs: &[&str], sigma: f64) -> Error {
    Error::Config(format!(
        "algebraic loop: I − D·L is singular (smallest singular value {sigma:.3e}), so the \
         connected outputs have no unique linearization; the loop runs through {}",
        if outputs.is_empty() {
            "unknown outputs".to_string()
        } else {
            outputs.join(", ")
        }
    ))
}
