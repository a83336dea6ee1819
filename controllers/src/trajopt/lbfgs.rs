//! A small, deterministic L-BFGS minimiser for the trajectory optimiser's costs.
//!
//! The trajectory optimiser turns its constraints into smoothed-L1 penalties, so its cost is C¹
//! but has regions of very high curvature ("kinks") next to flat ones, and it may be undefined
//! (`f64::INFINITY`) at some points. [`minimize`] is built for that:
//!
//! * **Direction**: the two-loop recursion of L-BFGS (Nocedal & Wright 2006, Alg. 7.4) over the
//!   last [`LbfgsOptions::memory`] pairs `s = x_{k+1} − x_k`, `y = g_{k+1} − g_k`, with the
//!   initial Hessian `γ I`, `γ = sᵀy / yᵀy` of the newest pair.
//! * **Cautious update** (Li & Fukushima 2001, with their exponent α = 1): a pair is stored only
//!   if `yᵀs > ε ‖g_k‖₂ sᵀs`, `g_k` the gradient at the point the step *leaves*, `ε` =
//!   [`LbfgsOptions::cautious_epsilon`]. Far from a solution this drops pairs whose curvature is
//!   tiny for the length of the step (they would make the inverse Hessian huge along `s`); near
//!   one `‖g_k‖ → 0` and the test becomes the plain `yᵀs > 0`, so the local convergence of
//!   L-BFGS is kept. The Wolfe curvature test already gives `yᵀs ≥ (1 − c₂)|g_kᵀs| > 0`, so
//!   the cautious test only bites on long steps or on directions nearly orthogonal to `g_k`.
//! * **Line search**: weak Wolfe conditions found by the bracketing/bisection scheme of Lewis &
//!   Overton (2013, "Nonsmooth optimization via quasi-Newton methods", §4.2): an Armijo failure
//!   (or a non-finite cost or gradient) shrinks the upper bracket, a curvature failure raises
//!   the lower one, the step doubles while there is no upper bracket and bisects once there is.
//!   The weak (not strong) Wolfe test never asks `|gᵀd|` to be small, which a kink cannot give,
//!   yet still guarantees `yᵀs > 0`. The first trial step is 1 along a quasi-Newton direction
//!   (already scaled by `γ`) and `1/‖g‖∞` along the steepest descent, which carries no scale of
//!   its own: a move of one unit in the largest coordinate.
//! * **Recovery**: a failed quasi-Newton line search is retried once from the same point along
//!   the steepest descent with the memory cleared; only when that fails too does the run end in
//!   [`Termination::LineSearchFailed`], with `x` the best point ever evaluated (never worse than
//!   the point the failed step left).
//!
//! Everything is allocated in [`minimize`] before the first iteration (`(2m + 5) n` floats for
//! `n` variables and memory `m`); the iterations only read and write those buffers. All sums run
//! in index order on one thread, so the same inputs give bit-identical results.

use std::mem;

/// Tuning of [`minimize`]. The [`Default`] suits the trajectory optimiser's penalised costs.
#[derive(Clone, Debug, PartialEq)]
pub struct LbfgsOptions {
    /// Number of `(s, y)` pairs kept (default 8): enough curvature for a smooth cost at `2mn`
    /// floats of memory; must be at least 1.
    pub memory: usize,
    /// Most accepted steps (default 200), so a badly posed problem still returns.
    pub max_iterations: usize,
    /// Armijo constant `c₁` of `f(x + t d) ≤ f(x) + c₁ t gᵀd` (default 1e-4): small, so that the
    /// full quasi-Newton step is accepted whenever it decreases the cost reasonably. In (0, 1).
    pub armijo: f64,
    /// Curvature constant `c₂` of the weak Wolfe test `g(x + t d)ᵀd ≥ c₂ gᵀd` (default 0.9):
    /// loose, so line searches stay short, and `c₂ < 1` is what makes `yᵀs > 0`. In (`c₁`, 1).
    pub wolfe: f64,
    /// Stop with [`Termination::Converged`] when `(f_{k−past} − f_k) / max(1, |f_k|)` is below
    /// this (default 1e-5): on a penalised cost the decrease stalls long before the gradient
    /// vanishes, so the decrease is the reliable test. At least 0 (0 disables it).
    pub relative_tolerance: f64,
    /// Window of the relative-decrease test, in iterations (default 3): one short step alone
    /// does not end the run. At least 1.
    pub past: usize,
    /// Stop with [`Termination::Gradient`] when `‖g‖∞ / max(1, ‖x‖∞) ≤` this (default 1e-8):
    /// relative to `x` so the test does not depend on where the origin is for large
    /// coordinates. At least 0.
    pub gradient_tolerance: f64,
    /// Trial points per line search (default 40): 40 bisections shrink the step by 2⁻⁴⁰ ≈ 1e-12,
    /// past which rounding decides the tests. At least 1.
    pub max_line_search: usize,
    /// `ε` of the cautious update `yᵀs > ε ‖g_k‖₂ sᵀs` (default 1e-6): see the module
    /// documentation. At least 0 (0 stores every pair with `yᵀs > 0`).
    pub cautious_epsilon: f64,
}

impl Default for LbfgsOptions {
    fn default() -> Self {
        Self {
            memory: 8,
            max_iterations: 200,
            armijo: 1e-4,
            wolfe: 0.9,
            relative_tolerance: 1e-5,
            past: 3,
            gradient_tolerance: 1e-8,
            max_line_search: 40,
            cautious_epsilon: 1e-6,
        }
    }
}

impl LbfgsOptions {
    /// Checks every option against the range in its documentation, so that a typo fails loudly
    /// instead of silently disabling a safeguard.
    pub fn validate(&self) -> Result<(), LbfgsError> {
        let nonnegative = |v: f64| v.is_finite() && v >= 0.0;
        let checks = [
            ("memory", self.memory as f64, self.memory >= 1),
            (
                "armijo",
                self.armijo,
                self.armijo > 0.0 && self.armijo < 1.0,
            ),
            (
                "wolfe",
                self.wolfe,
                self.wolfe > self.armijo && self.wolfe < 1.0,
            ),
            (
                "relative_tolerance",
                self.relative_tolerance,
                nonnegative(self.relative_tolerance),
            ),
            ("past", self.past as f64, self.past >= 1),
            (
                "gradient_tolerance",
                self.gradient_tolerance,
                nonnegative(self.gradient_tolerance),
            ),
            (
                "max_line_search",
                self.max_line_search as f64,
                self.max_line_search >= 1,
            ),
            (
                "cautious_epsilon",
                self.cautious_epsilon,
                nonnegative(self.cautious_epsilon),
            ),
        ];
        match checks.into_iter().find(|&(_, _, ok)| !ok) {
            Some((name, value, _)) => Err(LbfgsError::InvalidOption { name, value }),
            None => Ok(()),
        }
    }
}

/// Why [`minimize`] stopped; every variant returns a usable point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Termination {
    /// The relative decrease over [`LbfgsOptions::past`] iterations fell below
    /// [`LbfgsOptions::relative_tolerance`]: the usual end on a penalised cost.
    Converged,
    /// The scaled gradient fell below [`LbfgsOptions::gradient_tolerance`].
    Gradient,
    /// [`LbfgsOptions::max_iterations`] steps were taken without meeting a tolerance.
    MaxIterations,
    /// Neither the quasi-Newton nor the steepest-descent line search found a weak Wolfe point,
    /// typically because rounding dominates the cost's decrease; `x` is the best point found.
    LineSearchFailed,
}

/// Outcome of [`minimize`], for logging and for tuning the options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LbfgsReport {
    /// Cost at the returned `x`.
    pub cost: f64,
    /// Accepted steps (a failed final line search is not counted).
    pub iterations: usize,
    /// Calls of the objective, the real cost of a run.
    pub evaluations: usize,
    /// Why the run stopped.
    pub termination: Termination,
}

/// Why [`minimize`] could not start.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum LbfgsError {
    /// The cost or a gradient component at the start is NaN or infinite: there is no descent
    /// direction to follow, so the caller must pick a start where the objective is defined.
    #[error("L-BFGS start is not finite (cost {cost}, or a gradient component): start elsewhere")]
    NonFiniteStart {
        /// The cost at the start (finite if only the gradient is not).
        cost: f64,
    },
    /// An option outside the range given in [`LbfgsOptions`].
    #[error("L-BFGS option {name} = {value} is out of range (see LbfgsOptions)")]
    InvalidOption {
        /// Field name of the option.
        name: &'static str,
        /// Its value (a count as `f64`).
        value: f64,
    },
}

/// Minimises `objective` from `x`, leaving the result in `x`.
///
/// `objective(x, g)` returns `f(x)` and writes `∇f(x)` into `g` (same length as `x`); it may
/// return `f64::INFINITY` (or NaN) where `f` is undefined, and the line search then backtracks.
/// It must be finite, with a finite gradient, at the start; on an error `x` is unchanged. The
/// run is deterministic and does not allocate after its set-up; see the module documentation
/// for the method.
pub fn minimize<F>(
    x: &mut [f64],
    objective: F,
    options: &LbfgsOptions,
) -> Result<LbfgsReport, LbfgsError>
where
    F: FnMut(&[f64], &mut [f64]) -> f64,
{
    options.validate()?;
    let mut solver = Solver::new(objective, options, x.len());
    let mut cost = (solver.objective)(x, &mut solver.g);
    solver.evaluations = 1;
    if !cost.is_finite() || !solver.g.iter().all(|v| v.is_finite()) {
        return Err(LbfgsError::NonFiniteStart { cost });
    }
    solver.costs[0] = cost;
    let mut termination = Termination::MaxIterations;
    let mut iterations = 0;
    if solver.gradient_small(x) {
        termination = Termination::Gradient;
    } else {
        while iterations < options.max_iterations {
            match solver.step(x, cost) {
                Step::Accepted(new_cost) => cost = new_cost,
                Step::Failed(best_cost) => {
                    cost = best_cost;
                    termination = Termination::LineSearchFailed;
                    break;
                }
            }
            iterations += 1;
            if solver.gradient_small(x) {
                termination = Termination::Gradient;
                break;
            }
            if solver.stalled(iterations, cost) {
                termination = Termination::Converged;
                break;
            }
        }
    }
    Ok(LbfgsReport {
        cost,
        iterations,
        evaluations: solver.evaluations,
        termination,
    })
}

/// Result of one outer step.
enum Step {
    /// A weak Wolfe point was accepted, with this cost.
    Accepted(f64),
    /// Both line searches failed; `x` is the best point found, with this cost.
    Failed(f64),
}

/// Result of one line search.
enum Search {
    /// `x` is a weak Wolfe point with this cost, its gradient in `Solver::g_trial`.
    Accepted(f64),
    /// No weak Wolfe point; the lowest cost seen and its step (0 and the start cost if none
    /// decreased it).
    Failed { step: f64, cost: f64 },
}

/// The objective, the options and every buffer of a run, allocated once.
struct Solver<'o, F> {
    objective: F,
    options: &'o LbfgsOptions,
    evaluations: usize,
    /// Gradient at the current iterate.
    g: Vec<f64>,
    /// Gradient at the latest trial point.
    g_trial: Vec<f64>,
    /// Iterate the current step leaves from.
    x_start: Vec<f64>,
    /// Search direction.
    d: Vec<f64>,
    /// Best point of the failed line searches of the current step.
    x_best: Vec<f64>,
    /// `costs[k % past]` is `f_k`, for the relative-decrease test.
    costs: Vec<f64>,
    memory: Memory,
}

impl<'o, F> Solver<'o, F>
where
    F: FnMut(&[f64], &mut [f64]) -> f64,
{
    fn new(objective: F, options: &'o LbfgsOptions, n: usize) -> Self {
        Self {
            objective,
            options,
            evaluations: 0,
            g: vec![0.0; n],
            g_trial: vec![0.0; n],
            x_start: vec![0.0; n],
            d: vec![0.0; n],
            x_best: vec![0.0; n],
            costs: vec![0.0; options.past],
            memory: Memory::new(n, options.memory),
        }
    }

    /// `‖g‖∞ / max(1, ‖x‖∞) ≤ gradient_tolerance` at the current iterate.
    fn gradient_small(&self, x: &[f64]) -> bool {
        norm_inf(&self.g) / norm_inf(x).max(1.0) <= self.options.gradient_tolerance
    }

    /// Records `f_k` and tells whether the decrease since `f_{k−past}` is below tolerance.
    fn stalled(&mut self, k: usize, cost: f64) -> bool {
        let slot = k % self.options.past;
        let stalled = k >= self.options.past
            && (self.costs[slot] - cost) / cost.abs().max(1.0) < self.options.relative_tolerance;
        self.costs[slot] = cost;
        stalled
    }

    /// One outer step from `x` (cost `cost`, gradient `g`): the quasi-Newton line search, then
    /// if needed the steepest-descent one; on success the memory and `g` move to the new point.
    fn step(&mut self, x: &mut [f64], cost: f64) -> Step {
        self.x_start.copy_from_slice(x);
        let mut best_cost = cost;
        if self.memory.len > 0 {
            let slope = self.memory.direction(&self.g, &mut self.d);
            if slope < 0.0 && slope.is_finite() {
                match self.line_search(x, cost, slope, 1.0) {
                    Search::Accepted(new_cost) => return self.accept(x, new_cost),
                    Search::Failed { step, cost: found } => {
                        self.keep_best(step, found, &mut best_cost)
                    }
                }
            }
            self.memory.clear();
        }
        for (d, g) in self.d.iter_mut().zip(&self.g) {
            *d = -g;
        }
        let slope = -dot(&self.g, &self.g);
        let first_step = 1.0 / norm_inf(&self.g);
        let first_step = if first_step.is_finite() {
            first_step
        } else {
            1.0
        };
        if slope < 0.0 {
            match self.line_search(x, cost, slope, first_step) {
                Search::Accepted(new_cost) => return self.accept(x, new_cost),
                Search::Failed { step, cost: found } => self.keep_best(step, found, &mut best_cost),
            }
        }
        let best = if best_cost < cost {
            &self.x_best
        } else {
            &self.x_start
        };
        x.copy_from_slice(best);
        Step::Failed(best_cost)
    }

    /// Stores the pair of the accepted step and makes the trial gradient the current one.
    fn accept(&mut self, x: &[f64], cost: f64) -> Step {
        let epsilon = self.options.cautious_epsilon;
        self.memory
            .push(x, &self.x_start, &self.g_trial, &self.g, epsilon);
        mem::swap(&mut self.g, &mut self.g_trial);
        Step::Accepted(cost)
    }

    /// After a failed line search: if its best point beats `best_cost`, writes it to `x_best`
    /// (before the direction is overwritten) and lowers `best_cost`.
    fn keep_best(&mut self, step: f64, cost: f64, best_cost: &mut f64) {
        if cost < *best_cost {
            *best_cost = cost;
            for ((b, x0), d) in self.x_best.iter_mut().zip(&self.x_start).zip(&self.d) {
                *b = x0 + step * d;
            }
        }
    }

    /// Lewis–Overton weak Wolfe search along `d` from `x_start` (cost `cost0`, slope
    /// `slope0 = g₀ᵀd < 0`), first trial at step `step`. Writes each trial point into `x`.
    fn line_search(&mut self, x: &mut [f64], cost0: f64, slope0: f64, mut step: f64) -> Search {
        let (c1, c2) = (self.options.armijo, self.options.wolfe);
        let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
        let (mut best_step, mut best_cost) = (0.0, cost0);
        for _ in 0..self.options.max_line_search {
            for ((xi, x0), d) in x.iter_mut().zip(&self.x_start).zip(&self.d) {
                *xi = x0 + step * d;
            }
            let cost = (self.objective)(x, &mut self.g_trial);
            self.evaluations += 1;
            // A non-finite gradient makes the slope non-finite (0 · ∞ is NaN), so it is caught
            // here with a non-finite cost, as an Armijo failure.
            let slope = dot(&self.g_trial, &self.d);
            if cost < best_cost {
                (best_step, best_cost) = (step, cost);
            }
            if !(cost.is_finite() && slope.is_finite() && cost <= cost0 + c1 * step * slope0) {
                hi = step;
            } else if slope < c2 * slope0 {
                lo = step;
            } else {
                return Search::Accepted(cost);
            }
            let next = if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                2.0 * lo
            };
            if next == lo || next == hi || !next.is_finite() {
                break; // the bracket is below the resolution of f64
            }
            step = next;
        }
        Search::Failed {
            step: best_step,
            cost: best_cost,
        }
    }
}

/// Ring buffers of the last `m` pairs `(s, y)` and their `ρ = 1 / yᵀs`.
struct Memory {
    n: usize,
    /// Pair `i` is `s[i n .. (i + 1) n]`.
    s: Vec<f64>,
    y: Vec<f64>,
    rho: Vec<f64>,
    /// The two-loop coefficients `αᵢ = ρᵢ sᵢᵀq`.
    alpha: Vec<f64>,
    /// Slot the next pair is written to.
    head: usize,
    /// Number of pairs stored.
    len: usize,
    /// `sᵀy / yᵀy` of the newest pair: the initial inverse Hessian `γ I`.
    gamma: f64,
}

impl Memory {
    fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            s: vec![0.0; m * n],
            y: vec![0.0; m * n],
            rho: vec![0.0; m],
            alpha: vec![0.0; m],
            head: 0,
            len: 0,
            gamma: 1.0,
        }
    }

    fn capacity(&self) -> usize {
        self.rho.len()
    }

    fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    /// Stores `s = x − x_start`, `y = g_new − g_old` if it passes the cautious test
    /// `yᵀs > ε ‖g_old‖₂ sᵀs`; the test runs before the slot (possibly the oldest pair) is
    /// overwritten, so a rejected pair leaves the memory as it was.
    fn push(&mut self, x: &[f64], x_start: &[f64], g_new: &[f64], g_old: &[f64], epsilon: f64) {
        let (mut ys, mut ss, mut yy) = (0.0, 0.0, 0.0);
        for i in 0..self.n {
            let (s, y) = (x[i] - x_start[i], g_new[i] - g_old[i]);
            ys += y * s;
            ss += s * s;
            yy += y * y;
        }
        let threshold = epsilon * dot(g_old, g_old).sqrt() * ss;
        if !(ys > threshold && ys > 0.0 && yy.is_finite() && (1.0 / ys).is_finite()) {
            return;
        }
        let slot = self.head * self.n..(self.head + 1) * self.n;
        for (((s, y), (xi, x0)), (gn, go)) in self.s[slot.clone()]
            .iter_mut()
            .zip(&mut self.y[slot])
            .zip(x.iter().zip(x_start))
            .zip(g_new.iter().zip(g_old))
        {
            (*s, *y) = (xi - x0, gn - go);
        }
        self.rho[self.head] = 1.0 / ys;
        self.gamma = ys / yy;
        self.head = (self.head + 1) % self.capacity();
        self.len = (self.len + 1).min(self.capacity());
    }

    /// Two-loop recursion: writes `d = −H g` and returns the slope `gᵀd`.
    fn direction(&mut self, g: &[f64], d: &mut [f64]) -> f64 {
        let (n, m) = (self.n, self.capacity());
        d.copy_from_slice(g);
        for j in 0..self.len {
            let i = (self.head + m - 1 - j) % m;
            let (s, y) = (&self.s[i * n..(i + 1) * n], &self.y[i * n..(i + 1) * n]);
            self.alpha[i] = self.rho[i] * dot(s, d);
            axpy(-self.alpha[i], y, d);
        }
        for v in d.iter_mut() {
            *v *= self.gamma;
        }
        for j in 0..self.len {
            let i = (self.head + m - self.len + j) % m;
            let (s, y) = (&self.s[i * n..(i + 1) * n], &self.y[i * n..(i + 1) * n]);
            let beta = self.rho[i] * dot(y, d);
            axpy(self.alpha[i] - beta, s, d);
        }
        for v in d.iter_mut() {
            *v = -*v;
        }
        dot(g, d)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// `y += a x`.
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += a * x;
    }
}

/// `max |vᵢ|`, 0 for an empty slice; NaN entries are skipped (`f64::max`), which is harmless
/// because only finite gradients reach it.
fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}
