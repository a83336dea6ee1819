//! The coefficient grid: CSV parsing, validation and the tensor-product spline
//! (periodic cubic in α, natural cubic in β) that interpolates it.

use std::f64::consts::{PI, TAU};
use std::fmt::Write as _;

use num_dual::DualNum;
use serde::{Deserialize, Serialize};

use super::spline;
use super::{AeroError, Coefficients, Longitudinal};
use crate::dual::{DualScalar, abs, clamp, with_value};
use crate::limits;

/// The column names of a coefficient CSV, in order.
pub const CSV_HEADER: [&str; 8] = ["alpha_deg", "beta_deg", "CL", "CD", "CY", "Cl", "Cm", "Cn"];
const COEFFICIENT_NAMES: [&str; 6] = ["CL", "CD", "CY", "Cl", "Cm", "Cn"];
/// Tolerance on the grid ends (±180°) and on the equality of the two wrap rows.
const WRAP_TOLERANCE: f64 = 1e-9;

/// The raw grid of an [`AeroTable`]: what its CSV holds and what serde stores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AeroTableData {
    /// Angles of attack, degrees, strictly increasing from −180 to 180.
    pub alpha_deg: Vec<f64>,
    /// Sideslip angles, degrees, strictly increasing within [−90, 90].
    pub beta_deg: Vec<f64>,
    /// `[C_L, C_D, C_Y, C_l, C_m, C_n]` at `(alpha_deg[i], beta_deg[j])`, index `i·n_β + j`.
    pub coefficients: Vec<[f64; 6]>,
}

impl AeroTableData {
    /// The table as CSV text: `comment` (each line prefixed with `# `), the header, then
    /// one row per grid point, α-major. Values are rounded to 6 decimals; −0 prints as 0.
    pub fn to_csv(&self, comment: &str) -> String {
        let mut out = String::new();
        for line in comment.lines() {
            if line.is_empty() {
                out.push_str("#\n");
            } else {
                let _ = writeln!(out, "# {line}");
            }
        }
        out.push_str(&CSV_HEADER.join(","));
        out.push('\n');
        let nb = self.beta_deg.len();
        for (i, a) in self.alpha_deg.iter().enumerate() {
            for (j, b) in self.beta_deg.iter().enumerate() {
                let _ = write!(out, "{},{}", fmt_angle(*a), fmt_angle(*b));
                for v in &self.coefficients[i * nb + j] {
                    let _ = write!(out, ",{}", fmt_coefficient(*v));
                }
                out.push('\n');
            }
        }
        out
    }
}

fn fmt_angle(v: f64) -> String {
    if v == v.round() {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

fn fmt_coefficient(v: f64) -> String {
    let r = (v * 1e6).round() / 1e6;
    let r = if r == 0.0 { 0.0 } else { r };
    format!("{r:.6}")
}

/// Spline data at one grid node: value, ∂²/∂α², ∂²/∂β², ∂⁴/∂α²∂β² of each coefficient.
#[derive(Clone, Copy, Debug, Default)]
struct Node {
    y: [f64; 6],
    ma: [f64; 6],
    mb: [f64; 6],
    mab: [f64; 6],
}

/// The restriction of the spline to β = 0: `[C_L, C_D, ∂C_Y/∂β]` and their ∂²/∂α².
#[derive(Clone, Copy, Debug, Default)]
struct Row0 {
    y: [f64; 3],
    m: [f64; 3],
}

/// Symmetry in β detected in the data; used to make (10)–(11) hold exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Parity {
    None,
    Even,
    Odd,
}

/// A parsed coefficient grid with its interpolating spline.
///
/// Interpolation is a tensor-product cubic spline: periodic in α over the ±180° wrap (so the
/// value, ∂/∂α and ∂²/∂α² are continuous everywhere, as the flatness transform needs) and
/// natural in β (C²). α wraps; β is clamped to the grid's range. Where the data are exactly
/// even or odd in β on a symmetric β grid (as eq. (10) requires), the evaluation folds β
/// so that the symmetry also holds exactly for the interpolant.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "AeroTableData", into = "AeroTableData")]
pub struct AeroTable {
    data: AeroTableData,
    alpha: Vec<f64>,
    beta: Vec<f64>,
    nodes: Vec<Node>,
    row0: Vec<Row0>,
    parity: [Parity; 6],
}

/// A grid problem: what was expected, located by its row index `i·n_β + j` and field (0 α,
/// 1 β, 2.. the coefficients) where it has one.
struct GridError {
    row: Option<usize>,
    field: usize,
    message: String,
}

fn grid_error(row: Option<usize>, field: usize, message: impl Into<String>) -> GridError {
    GridError {
        row,
        field,
        message: message.into(),
    }
}

/// Wraps an angle into [−π, π].
#[inline]
pub(crate) fn wrap_angle(a: f64) -> f64 {
    if (-PI..=PI).contains(&a) {
        a
    } else {
        a - TAU * ((a + PI) / TAU).floor()
    }
}

impl TryFrom<AeroTableData> for AeroTable {
    type Error = AeroError;
    fn try_from(data: AeroTableData) -> Result<Self, AeroError> {
        AeroTable::from_grid(data)
    }
}

impl From<AeroTable> for AeroTableData {
    fn from(table: AeroTable) -> Self {
        table.data
    }
}

impl AeroTable {
    /// Builds the table from a raw grid; errors name the offending grid row.
    pub fn from_grid(data: AeroTableData) -> Result<Self, AeroError> {
        let nb = data.beta_deg.len().max(1);
        let (alpha, beta) = (data.alpha_deg.clone(), data.beta_deg.clone());
        let coefficients_len = data.coefficients.len();
        Self::build(data).map_err(|e| match e.row {
            Some(r) if r < coefficients_len && r / nb < alpha.len() && r % nb < beta.len() => {
                AeroError::Grid(format!(
                    "row {r} (alpha_deg {}, beta_deg {}): expected {}",
                    alpha[r / nb],
                    beta[r % nb],
                    e.message
                ))
            }
            _ => AeroError::Grid(format!("expected {}", e.message)),
        })
    }

    /// Parses a coefficient CSV: `#` comment lines and blank lines anywhere, then the header
    /// `alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn`, then one row per grid point sorted by α, then
    /// by β, on a rectangular grid with α from −180 to 180 (the two end rows equal: the table
    /// wraps).
    ///
    /// An error is an [`AeroError::Csv`]: the 1-based line and column and what was expected
    /// there. It never quotes the text: a file that is not a table (a wrong path, a secret)
    /// must not reach the log. Only numbers that parsed are named.
    pub fn from_csv(text: &str) -> Result<Self, AeroError> {
        let (rows, last_line) = parse_rows(text)?;
        let data = grid_from_rows(&rows)?;
        Self::build(data).map_err(|e| match e.row {
            Some(r) => csv_err(rows[r].line, rows[r].column[e.field], e.message),
            None => csv_err(last_line, 1, e.message),
        })
    }

    /// Checks the grid (see [`check_grid`]) and builds the spline. The two wrap rows (±180°)
    /// are made exactly equal.
    fn build(mut data: AeroTableData) -> Result<Self, GridError> {
        check_grid(&data)?;
        let na = data.alpha_deg.len();
        let nb = data.beta_deg.len();
        for j in 0..nb {
            data.coefficients[(na - 1) * nb + j] = data.coefficients[j];
        }

        let mut alpha: Vec<f64> = data.alpha_deg.iter().map(|a| a.to_radians()).collect();
        alpha[0] = -PI;
        alpha[na - 1] = PI;
        let beta: Vec<f64> = data.beta_deg.iter().map(|b| b.to_radians()).collect();
        let y = |i: usize, j: usize, k: usize| data.coefficients[i * nb + j][k];

        let mut nodes = vec![Node::default(); na * nb];
        for i in 0..na {
            for j in 0..nb {
                nodes[i * nb + j].y = data.coefficients[i * nb + j];
            }
        }
        for k in 0..6 {
            for j in 0..nb {
                let col: Vec<f64> = (0..na).map(|i| y(i, j, k)).collect();
                for (i, m) in spline::periodic(&alpha, &col).into_iter().enumerate() {
                    nodes[i * nb + j].ma[k] = m;
                }
            }
            for i in 0..na {
                let row: Vec<f64> = (0..nb).map(|j| y(i, j, k)).collect();
                let rma: Vec<f64> = (0..nb).map(|j| nodes[i * nb + j].ma[k]).collect();
                let mb = spline::natural(&beta, &row);
                let mab = spline::natural(&beta, &rma);
                for j in 0..nb {
                    nodes[i * nb + j].mb[k] = mb[j];
                    nodes[i * nb + j].mab[k] = mab[j];
                }
            }
        }

        let symmetric_beta = (0..nb).all(|j| data.beta_deg[j] == -data.beta_deg[nb - 1 - j]);
        let mut parity = [Parity::None; 6];
        if symmetric_beta {
            for (k, p) in parity.iter_mut().enumerate() {
                let mirrored = |f: &dyn Fn(f64, f64) -> bool| {
                    (0..na).all(|i| (0..nb).all(|j| f(y(i, j, k), y(i, nb - 1 - j, k))))
                };
                if mirrored(&|a, b| a == b) {
                    *p = Parity::Even;
                } else if mirrored(&|a, b| a == -b) {
                    *p = Parity::Odd;
                }
            }
        }

        let mut table = AeroTable {
            data,
            alpha,
            beta,
            nodes,
            row0: Vec::new(),
            parity,
        };
        let (j, j1, w) = table.beta_spline_weights(0.0);
        let nb = table.beta.len();
        table.row0 = (0..na)
            .map(|i| {
                let (n0, n1) = (&table.nodes[i * nb + j], &table.nodes[i * nb + j1]);
                let apply = |w: &[f64; 4], k: usize| {
                    (
                        w[0] * n0.y[k] + w[1] * n1.y[k] + w[2] * n0.mb[k] + w[3] * n1.mb[k],
                        w[0] * n0.ma[k] + w[1] * n1.ma[k] + w[2] * n0.mab[k] + w[3] * n1.mab[k],
                    )
                };
                let (cl, cl_m) = apply(&w.w, 0);
                let (cd, cd_m) = apply(&w.w, 1);
                let (dcy, dcy_m) = apply(&w.d1, 2);
                Row0 {
                    y: [cl, cd, dcy],
                    m: [cl_m, cd_m, dcy_m],
                }
            })
            .collect();
        Ok(table)
    }

    /// The raw grid (degrees and coefficients) this table was built from.
    /// The table with C_L and C_D multiplied by `lift` and `drag` (every grid value, so the
    /// spline scales exactly): the model mismatch of the nominal profile, ARCHITECTURE.md §10
    /// (C_L +10 %, C_D +15 %). Both factors in [`limits::COEFFICIENT_SCALE`].
    pub fn scaled(&self, lift: f64, drag: f64) -> Result<Self, AeroError> {
        for (name, value) in [("lift_scale", lift), ("drag_scale", drag)] {
            limits::check(value, &limits::COEFFICIENT_SCALE, "").map_err(|reason| {
                AeroError::Parameter {
                    name,
                    value,
                    reason,
                }
            })?;
        }
        let mut data = self.data.clone();
        for c in &mut data.coefficients {
            c[0] *= lift;
            c[1] *= drag;
        }
        AeroTable::from_grid(data)
    }

    pub fn data(&self) -> &AeroTableData {
        &self.data
    }

    /// Cell and spline weights in β (clamped to the grid) for the β splines.
    #[inline]
    fn beta_spline_weights(&self, beta: f64) -> (usize, usize, spline::Weights) {
        let nb = self.beta.len();
        if nb == 1 {
            let w = spline::Weights {
                w: [1.0, 0.0, 0.0, 0.0],
                d1: [0.0; 4],
                d2: [0.0; 4],
            };
            return (0, 0, w);
        }
        let b = beta.clamp(self.beta[0], self.beta[nb - 1]);
        let (j, t) = spline::locate(&self.beta, b);
        (
            j,
            j + 1,
            spline::weights(t, self.beta[j + 1] - self.beta[j]),
        )
    }

    #[inline]
    fn beta_value_weights<T: DualScalar>(&self, beta: T) -> (usize, usize, [T; 4]) {
        let nb = self.beta.len();
        if nb == 1 {
            return (0, 0, [T::one(), T::zero(), T::zero(), T::zero()]);
        }
        let b = clamp(beta, self.beta[0], self.beta[nb - 1]);
        let (j, t) = spline::locate(&self.beta, b);
        (
            j,
            j + 1,
            spline::value_weights(t, self.beta[j + 1] - self.beta[j]),
        )
    }

    /// The six coefficients at (α, β), radians. α wraps; β is clamped to the grid.
    pub fn coefficients(&self, alpha: f64, beta: f64) -> Coefficients {
        Coefficients::from_array(self.coefficients_generic(alpha, beta))
    }

    /// `[C_L, C_D, C_Y, C_l, C_m, C_n]` at (α, β) (eq. (5)) over any [`DualScalar`], the
    /// spline of [`coefficients`](Self::coefficients) differentiated exactly: C² in α
    /// everywhere (periodic spline), C² in β inside the grid. The cells come from the real
    /// parts; at a knot the dual part is the derivative of the cell above it (the spline is C²
    /// there, so both sides agree to rounding). Beyond the β grid (clamped) it is 0. A folded
    /// (even or odd) coefficient at β = 0 uses the derivative of `+β`, which is exact for odd
    /// data and 0 to rounding for even data.
    pub fn coefficients_generic<T: DualScalar>(&self, alpha: T, beta: T) -> [T; 6] {
        let a = with_value(wrap_angle(alpha.re()), alpha);
        let (i, t) = spline::locate(&self.alpha, a);
        let wa = spline::value_weights(t, self.alpha[i + 1] - self.alpha[i]);
        let raw = self.beta_value_weights(beta);
        let folded = self.beta_value_weights(abs(beta));
        let sign = if beta.re() < 0.0 { -1.0 } else { 1.0 };
        let nb = self.beta.len();
        let mut out = [T::zero(); 6];
        for (k, o) in out.iter_mut().enumerate() {
            let ((j, j1, wb), s) = match self.parity[k] {
                Parity::Even => (folded, 1.0),
                Parity::Odd => (folded, sign),
                Parity::None => (raw, 1.0),
            };
            let corner = |n: &Node, ai: T, ci: T, bj: T, dj: T| {
                ai * (bj * n.y[k] + dj * n.mb[k]) + ci * (bj * n.ma[k] + dj * n.mab[k])
            };
            let (n00, n01) = (&self.nodes[i * nb + j], &self.nodes[i * nb + j1]);
            let (n10, n11) = (
                &self.nodes[(i + 1) * nb + j],
                &self.nodes[(i + 1) * nb + j1],
            );
            *o = (corner(n00, wa[0], wa[2], wb[0], wb[2])
                + corner(n01, wa[0], wa[2], wb[1], wb[3])
                + corner(n10, wa[1], wa[3], wb[0], wb[2])
                + corner(n11, wa[1], wa[3], wb[1], wb[3]))
                * s;
        }
        out
    }

    /// Longitudinal coefficients at β = 0: `c_x`, `c_z` (eq. (7b), (7d)) with their first and
    /// second α-derivatives, and `∂c_y/∂β` at β = 0 (eq. (11b)). C² in α, α wraps.
    pub fn longitudinal(&self, alpha: f64) -> Longitudinal {
        let a = wrap_angle(alpha);
        let (i, t) = spline::locate(&self.alpha, a);
        let w = spline::weights(t, self.alpha[i + 1] - self.alpha[i]);
        let (r0, r1) = (&self.row0[i], &self.row0[i + 1]);
        let f = |w: &[f64; 4], k: usize| {
            w[0] * r0.y[k] + w[1] * r1.y[k] + w[2] * r0.m[k] + w[3] * r1.m[k]
        };
        let (cl, cl1, cl2) = (f(&w.w, 0), f(&w.d1, 0), f(&w.d2, 0));
        let (cd, cd1, cd2) = (f(&w.w, 1), f(&w.d1, 1), f(&w.d2, 1));
        let (s, c) = a.sin_cos();
        Longitudinal {
            lift: cl,
            drag: cd,
            c_x: -cd * c + cl * s,
            c_z: -cd * s - cl * c,
            dc_x: -cd1 * c + cd * s + cl1 * s + cl * c,
            dc_z: -cd1 * s - cd * c - cl1 * c + cl * s,
            d2c_x: -cd2 * c + 2.0 * cd1 * s + cd * c + cl2 * s + 2.0 * cl1 * c - cl * s,
            d2c_z: -cd2 * s - 2.0 * cd1 * c + cd * s - cl2 * c + 2.0 * cl1 * s + cl * c,
            dc_y_dbeta: f(&w.w, 2),
        }
    }

    /// `(c_x, c_z)` at β = 0 (eq. (7b), (7d)) for any dual-number scalar, so that callers can
    /// differentiate through the table; the spline cell is chosen from `alpha.re()`.
    pub fn longitudinal_generic<T: DualNum<Primitive = f64> + Copy>(&self, alpha: T) -> (T, T) {
        let (c_x, c_z, ..) = self.longitudinal_derivatives_generic(alpha);
        (c_x, c_z)
    }

    /// `(c_x, c_z, ∂c_x/∂α, ∂c_z/∂α, ∂c_y/∂β)` at β = 0 (eq. (7b), (7d), (11b), (11c)) for any
    /// dual-number scalar: the f64 parts equal [`longitudinal`](Self::longitudinal), and the
    /// dual parts carry the second derivatives (∂²c/∂α², ∂²c_y/∂β∂α) that eq. (31) and
    /// Appendix C need. The spline cell is chosen from `alpha.re()`.
    pub fn longitudinal_derivatives_generic<T: DualNum<Primitive = f64> + Copy>(
        &self,
        alpha: T,
    ) -> (T, T, T, T, T) {
        let re = alpha.re();
        let a = alpha + (wrap_angle(re) - re);
        let (i, _) = spline::locate(&self.alpha, a.re());
        let h = self.alpha[i + 1] - self.alpha[i];
        let tb = (a - self.alpha[i]) / h;
        let ta = -tb + 1.0;
        let h6 = h * h / 6.0;
        // Value weights [A, B, C, D] and their α-derivatives (see `spline`).
        let wc = (ta * ta * ta - ta) * h6;
        let wd = (tb * tb * tb - tb) * h6;
        let dwc = -(ta * ta * 3.0 - 1.0) * (h / 6.0);
        let dwd = (tb * tb * 3.0 - 1.0) * (h / 6.0);
        let (r0, r1) = (&self.row0[i], &self.row0[i + 1]);
        let f = |k: usize| ta * r0.y[k] + tb * r1.y[k] + wc * r0.m[k] + wd * r1.m[k];
        let df = |k: usize| dwc * r0.m[k] + dwd * r1.m[k] + (r1.y[k] - r0.y[k]) / h;
        let (cl, cd, dcy) = (f(0), f(1), f(2));
        let (cl1, cd1) = (df(0), df(1));
        let (s, c) = a.sin_cos();
        (
            cl * s - cd * c,
            -(cd * s + cl * c),
            -(cd1 * c) + cd * s + cl1 * s + cl * c,
            -(cd1 * s) - cd * c - cl1 * c + cl * s,
            dcy,
        )
    }
}

/// What a grid must be: non-empty and rectangular; α strictly increasing from −180 to 180 with
/// at least 4 values; β strictly increasing within [−90, 90]; every coefficient finite; the
/// two wrap rows (±180°) equal within [`WRAP_TOLERANCE`].
fn check_grid(data: &AeroTableData) -> Result<(), GridError> {
    let na = data.alpha_deg.len();
    let nb = data.beta_deg.len();
    if na == 0 || nb == 0 {
        return Err(grid_error(None, 0, "a non-empty grid"));
    }
    if data.coefficients.len() != na * nb {
        return Err(grid_error(
            None,
            0,
            format!(
                "{} coefficient rows for a grid of {na} α × {nb} β values, found {}",
                na * nb,
                data.coefficients.len()
            ),
        ));
    }
    for (i, a) in data.alpha_deg.iter().enumerate() {
        if !a.is_finite() {
            return Err(grid_error(Some(i * nb), 0, "a finite alpha_deg"));
        }
        if i > 0 && *a <= data.alpha_deg[i - 1] {
            return Err(grid_error(
                Some(i * nb),
                0,
                format!(
                    "alpha_deg greater than {} (sorted, strictly increasing)",
                    data.alpha_deg[i - 1]
                ),
            ));
        }
    }
    for (j, b) in data.beta_deg.iter().enumerate() {
        if !b.is_finite() || !(-90.0..=90.0).contains(b) {
            return Err(grid_error(Some(j), 1, "beta_deg within [-90, 90]"));
        }
        if j > 0 && *b <= data.beta_deg[j - 1] {
            return Err(grid_error(
                Some(j),
                1,
                format!(
                    "beta_deg greater than {} (sorted, strictly increasing)",
                    data.beta_deg[j - 1]
                ),
            ));
        }
    }
    for (r, c) in data.coefficients.iter().enumerate() {
        if let Some(k) = c.iter().position(|v| !v.is_finite()) {
            let name = COEFFICIENT_NAMES[k];
            return Err(grid_error(Some(r), 2 + k, format!("a finite {name}")));
        }
    }
    let (a_first, a_last) = (data.alpha_deg[0], data.alpha_deg[na - 1]);
    let first_off = (a_first + 180.0).abs() > WRAP_TOLERANCE;
    if first_off || (a_last - 180.0).abs() > WRAP_TOLERANCE {
        return Err(grid_error(
            Some(if first_off { 0 } else { (na - 1) * nb }),
            0,
            format!(
                "alpha_deg to run from -180 to 180 (the full envelope, wrapping at ±180°); it \
                 covers [{a_first}, {a_last}]"
            ),
        ));
    }
    if na < 4 {
        return Err(grid_error(
            None,
            0,
            format!("at least 4 alpha_deg values, found {na}"),
        ));
    }
    for j in 0..nb {
        let (lo, hi) = (data.coefficients[j], data.coefficients[(na - 1) * nb + j]);
        for k in 0..6 {
            if (lo[k] - hi[k]).abs() > WRAP_TOLERANCE * lo[k].abs().max(1.0) {
                return Err(grid_error(
                    Some((na - 1) * nb + j),
                    2 + k,
                    format!(
                        "{} at alpha_deg 180 equal to its value {} at alpha_deg -180 (the table \
                         wraps), found {}",
                        COEFFICIENT_NAMES[k], lo[k], hi[k]
                    ),
                ));
            }
        }
    }
    Ok(())
}

fn csv_err(line: usize, column: usize, expected: impl Into<String>) -> AeroError {
    AeroError::Csv {
        line,
        column,
        expected: expected.into(),
    }
}

/// One data row of a coefficient CSV: its line, the 1-based column of each field, the values.
struct CsvRow {
    line: usize,
    column: [usize; 8],
    values: [f64; 8],
}

/// The fields of one line (at most `CSV_HEADER.len() + 1`, so that a huge line costs no
/// memory) with the 1-based character column where each starts (after leading blanks).
fn split_fields(raw: &str) -> Vec<(usize, &str)> {
    let mut fields = Vec::with_capacity(CSV_HEADER.len() + 1);
    let mut column = 1;
    for piece in raw.splitn(CSV_HEADER.len() + 1, ',') {
        let trimmed = piece.trim_start();
        let blanks = piece[..piece.len() - trimmed.len()].chars().count();
        fields.push((column + blanks, trimmed.trim_end()));
        column += piece.chars().count() + 1;
    }
    fields
}

/// The header must be exactly [`CSV_HEADER`]; the error points at the first field that is not.
fn check_header(line: usize, raw: &str, fields: &[(usize, &str)]) -> Result<(), AeroError> {
    let names: Vec<&str> = fields.iter().map(|f| f.1).collect();
    if names == CSV_HEADER {
        return Ok(());
    }
    let header = CSV_HEADER.join(",");
    let missing: Vec<&str> = CSV_HEADER
        .iter()
        .filter(|c| !names.contains(c))
        .copied()
        .collect();
    let detail = if missing.is_empty() {
        "columns out of order or extra columns".to_string()
    } else {
        format!("missing column(s) {}", missing.join(", "))
    };
    let k = (0..CSV_HEADER.len())
        .find(|&k| names.get(k) != Some(&CSV_HEADER[k]))
        .unwrap_or(CSV_HEADER.len());
    let column = fields
        .get(k)
        .map_or_else(|| raw.chars().count() + 1, |f| f.0);
    Err(csv_err(
        line,
        column,
        format!("the header line `{header}` ({detail})"),
    ))
}

/// One data line: eight finite numbers.
fn parse_row(line: usize, raw: &str, fields: &[(usize, &str)]) -> Result<CsvRow, AeroError> {
    let n = CSV_HEADER.len();
    if fields.len() != n {
        let (column, found) = match fields.get(n) {
            Some(extra) => (extra.0, format!("more than {n}")),
            None => (raw.chars().count() + 1, fields.len().to_string()),
        };
        return Err(csv_err(
            line,
            column,
            format!(
                "{n} comma-separated values ({}), found {found}",
                CSV_HEADER.join(",")
            ),
        ));
    }
    let mut row = CsvRow {
        line,
        column: [0; 8],
        values: [0.0; 8],
    };
    for (c, &(column, field)) in fields.iter().enumerate() {
        let v: f64 = field.parse().map_err(|_| {
            csv_err(
                line,
                column,
                format!("a number in column {}", CSV_HEADER[c]),
            )
        })?;
        if !v.is_finite() {
            return Err(csv_err(
                line,
                column,
                format!("a finite number in column {}", CSV_HEADER[c]),
            ));
        }
        row.column[c] = column;
        row.values[c] = v;
    }
    Ok(row)
}

/// The header and data rows of a coefficient CSV, and the number of its last line.
fn parse_rows(text: &str) -> Result<(Vec<CsvRow>, usize), AeroError> {
    let mut header_seen = false;
    let mut rows = Vec::new();
    let mut last_line = 0;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        last_line = line;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let fields = split_fields(raw);
        if header_seen {
            rows.push(parse_row(line, raw, &fields)?);
        } else {
            check_header(line, raw, &fields)?;
            header_seen = true;
        }
    }
    if !header_seen {
        return Err(csv_err(
            last_line.max(1),
            1,
            format!("the header line `{}`", CSV_HEADER.join(",")),
        ));
    }
    if rows.is_empty() {
        return Err(csv_err(last_line + 1, 1, "data rows after the header"));
    }
    Ok((rows, last_line))
}

/// The rectangular grid of the rows: the β grid is the first α block, every later block must
/// repeat it.
fn grid_from_rows(rows: &[CsvRow]) -> Result<AeroTableData, AeroError> {
    let at =
        |r: &CsvRow, field: usize, expected: String| csv_err(r.line, r.column[field], expected);
    let first_alpha = rows[0].values[0];
    let mut beta_deg: Vec<f64> = Vec::new();
    for r in rows.iter().take_while(|r| r.values[0] == first_alpha) {
        if let Some(&prev) = beta_deg.last()
            && r.values[1] <= prev
        {
            return Err(at(
                r,
                1,
                format!(
                    "beta_deg greater than {prev} at alpha_deg {first_alpha}: rows sorted by \
                     alpha_deg, then by beta_deg (strictly increasing)"
                ),
            ));
        }
        beta_deg.push(r.values[1]);
    }
    let nb = beta_deg.len();
    let mut alpha_deg: Vec<f64> = Vec::new();
    let mut coefficients: Vec<[f64; 6]> = Vec::with_capacity(rows.len());
    for (k, r) in rows.iter().enumerate() {
        let (j, v) = (k % nb, &r.values);
        if j == 0 {
            if let Some(&prev) = alpha_deg.last()
                && v[0] <= prev
            {
                return Err(at(
                    r,
                    0,
                    format!(
                        "alpha_deg greater than {prev}: rows sorted by alpha_deg (strictly \
                         increasing), then by beta_deg"
                    ),
                ));
            }
            alpha_deg.push(v[0]);
        } else if let Some(&block) = alpha_deg.last()
            && v[0] != block
        {
            return Err(at(
                r,
                0,
                format!(
                    "alpha_deg {block} until its block has all {nb} beta_deg values (found \
                     {j}): a rectangular grid"
                ),
            ));
        }
        if v[1] != beta_deg[j] {
            return Err(at(
                r,
                1,
                format!(
                    "beta_deg {} at alpha_deg {} (value {} of the β grid {beta_deg:?} set by \
                     the first block): a rectangular grid",
                    beta_deg[j],
                    v[0],
                    j + 1
                ),
            ));
        }
        coefficients.push([v[2], v[3], v[4], v[5], v[6], v[7]]);
    }
    if !rows.len().is_multiple_of(nb) {
        let r = &rows[rows.len() - 1];
        return Err(csv_err(
            r.line + 1,
            1,
            format!(
                "the block of alpha_deg {} to go on after {} of {nb} beta_deg values: a \
                 rectangular grid",
                r.values[0],
                rows.len() % nb
            ),
        ));
    }
    Ok(AeroTableData {
        alpha_deg,
        beta_deg,
        coefficients,
    })
}

#[cfg(test)]
mod generic_tests {
    use super::AeroTable;
    use num_dual::Dual64;

    /// `longitudinal_derivatives_generic` agrees with `longitudinal` in value and in the
    /// dual parts (second derivatives), over the full envelope including the wrap.
    #[test]
    fn derivatives_generic_match_longitudinal() {
        let t = AeroTable::honghu();
        for k in 0..=720 {
            let a = -3.3 + 6.6 * k as f64 / 720.0;
            let l = t.longitudinal(a);
            let (cx, cz, dcx, dcz, dcy) = t.longitudinal_derivatives_generic(Dual64::new(a, 1.0));
            for (x, y) in [
                (cx.re, l.c_x),
                (cz.re, l.c_z),
                (dcx.re, l.dc_x),
                (dcz.re, l.dc_z),
                (dcy.re, l.dc_y_dbeta),
                (cx.eps, l.dc_x),
                (cz.eps, l.dc_z),
                (dcx.eps, l.d2c_x),
                (dcz.eps, l.d2c_z),
            ] {
                assert!(
                    (x - y).abs() < 1e-12 * (1.0 + y.abs()),
                    "α = {a}: {x} vs {y}"
                );
            }
            let h = 1e-6;
            let fd =
                (t.longitudinal(a + h).dc_y_dbeta - t.longitudinal(a - h).dc_y_dbeta) / (2.0 * h);
            assert!(
                (dcy.eps - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                "α = {a}: {} vs {fd}",
                dcy.eps
            );
        }
    }
}
