//! Outer control allocation (Gill & D'Andrea §3.3, eq. (37)–(43), Fig. 11–12): from the
//! commanded acceleration to the collective thrust `T^cmd` and the attitude `R_{B^cmd}`.
//!
//! # The problem
//! With the H-force neglected and no wind (`v_{A/I} ≈ 0`, so the air velocity is
//! `−v_{B^ref/I}`), (37) asks for thrust plus mean wing force to equal the commanded force
//! `F = m (a_cmd − g)` (NED; the paper's z-up `m (a + g^I)`). By the symmetry of the ring
//! this is planar, in the frame `A^cmd` of (38)–(40):
//!
//! ```text
//! i_A = n(v_ref),   k_A = n(F − ⟨F, i_A⟩ i_A),   j_A = k_A × i_A                  (38)–(40)
//! f_x(T, α) = −C̄_WD(α) q S + T cos α,   f_z(T, α) = C̄_WL(α) q S + T sin α,   q = ½ρ‖v_ref‖²   (41)
//! f_x(T, α) = ⟨F, i_A⟩,   f_z(T, α) = ⟨F, k_A⟩                                       (42)
//! k_B = cos α i_A + sin α k_A                                                        (43)
//! ```
//!
//! *Sign of `k_A`.* (39) as printed, `j_A = n(i_A × F)`, `k_A = i_A × j_A`, makes `k_A` point
//! *away* from the normal part of `F` (`i × (i × F) = −F_⊥`), so `f_z ≤ 0` and the solution has
//! `α^cmd ≤ 0`. Lift being odd and drag even in α, `(T, α)` solves (42) in that frame iff
//! `(T, −α)` solves it with `k_A` reversed, and both give the same `k_B` by (43). We take
//! `k_A = n(F_⊥)` so that `f_z ≥ 0` and `α^cmd` is the physical angle of attack (16) of the
//! commanded attitude, the one of Fig. 13 (15°) and of the inner allocation's (56)–(58).
//!
//! # The solver: Newton's method, safe at the knots
//! `T` enters (41) linearly. For a given α, (42) is met along `e(α) = (cos α, sin α)` by
//! `T(α) = ⟨f − a(α), e(α)⟩` with `a(α) = qS (−C̄_WD, C̄_WL)`, and the remaining condition is
//! the scalar
//!
//! ```text
//! g(α) = ⟨f − a(α), e⊥(α)⟩ = cos α (f_z − L(α)) − sin α (f_x + D(α)) = 0,   T(α) ∈ [0, T_max]
//! ```
//!
//! (the residual of (42) at `(T(α), α)` is exactly `|g(α)|`). Newton's method is run on `g`,
//! i.e. on (42) with `T` eliminated. The fits (19)–(20) are piecewise linear, continuous but
//! not differentiable at the knots (§3.3). The paper offers two remedies, and both are used:
//!
//! - *Smoothing* ("the piece-wise linear curves can be made smooth"): each kink is replaced
//!   by the fit averaged over `[α − w, α + w]` ([`OuterAllocationParams::knot_smoothing`],
//!   0.15 rad, capped at 0.45 × the distance to the next knot), a parabola joining the two
//!   lines with matching slope. Without it, α(t) has a kink wherever it crosses a knot, and
//!   near the fold at the drag knot α_{d,0} ≈ 64° (braking) its rate jumps sevenfold in one
//!   2 ms sample. That jump reaches the rotors through the feed-forward rates of §3.4. On
//!   the four §5 flights of `tests/annular_flights.rs` it saturated them on 30 steps and cost
//!   Algorithm 1 up to 19 iterations. With the smoothing, no step saturates there and at
//!   most 6 iterations are needed.
//! - *Safe steps at the knots* (the "simple heuristics"): the α axis is cut at every knot
//!   (±α_{l,0}, ±α_{l,1}, ±(π − α_{l,1}), …, ±π/2), at 32 pieces across each smoothing
//!   zone, and further into pieces of at most [`MAX_PIECE_WIDTH`]. On each piece `L` and `D`
//!   are affine (the chord of the smoothed fit, exact outside the zones), `g` is analytic and
//!   its Newton step exact. Newton never steps across a piece boundary:
//!
//! 1. plain Newton from the initial guess (the previous solution, or else the hover solution
//!    `α = atan2(f_z, f_x)`), confined to the guess's piece — in closed loop this is the whole
//!    solve, 1–3 steps;
//! 2. if it leaves the piece: bracketing. Pieces are visited outward from the guess's, a root
//!    is bracketed on one piece by a sign change of `g` between its ends (both evaluated with
//!    that piece's own lines, the grid's sines and cosines precomputed), and Newton is
//!    safeguarded by bisection inside the bracket.
//!
//! The first admissible root (`0 ≤ T ≤ T_max`) is taken, so the solution follows a continuous
//! branch from sample to sample.
//!
//! Where the map `(T, α) ↦ (f_x, f_z)` folds (its Jacobian `T + L' cos α + D' sin α` changes
//! sign, e.g. near α ≈ 65°–90° at small T, or across a knot, where the kink itself can fold
//! it), a force can have several solutions. Step 1 keeps to the one next to the guess; in
//! step 2 two roots in one piece cancel in the sign test and are skipped in favour of a root
//! elsewhere. If no
//! piece has an admissible root the force is outside the range of (41), Fig. 12:
//! [`AnnularError::OutOfReach`]. [`OuterAllocationModel::reachable_boundary`] traces that
//! range's outer boundary for a given airspeed.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::{Matrix3, UnitQuaternion, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use vtol_models::annular::params::{AnnularParams, WingFit};
use vtol_models::annular::wing;
use vtol_models::limits::{self, Range};

use super::{
    AnnularError, attitude_from_thrust_axis, check_dt, check_param, check_range, check_scalar,
    check_vec3, invalid_parameter,
};

/// Widest piece of the α grid, rad (the grid is cut at every knot and then subdivided so
/// that one piece rarely holds two roots of `g`).
pub const MAX_PIECE_WIDTH: f64 = 0.1;

/// Default [`OuterAllocationParams::knot_smoothing`]: 0.15 rad (8.6°), capped per knot at
/// 0.45 × the distance to the next knot (so at α_{l,0} = 0.135 rad of the white wing, where
/// the next knot is 0 by symmetry, the zone is narrower).
pub const DEFAULT_KNOT_SMOOTHING: f64 = 0.15;

/// Pieces per smoothed knot zone `[k − w, k + w]`: the chords' slope steps are 1/32 of the
/// kink's (near the fold at α_{d,0} even an eighth of it still showed as a step of ω̇_ref).
const ZONE_PIECES: usize = 32;

/// Parameters of the allocation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterAllocationParams {
    /// Vehicle mass m, kg.
    pub mass: f64,
    /// Gravity, world NED, m/s².
    pub gravity: Vector3<f64>,
    /// Air density ρ, kg/m³.
    pub air_density: f64,
    /// Wing reference area S, m².
    pub wing_area: f64,
    /// Mean lift/drag fits (19)–(20) (the noise-free `F̄_W` of (37)).
    pub wing: WingFit,
    /// Upper bound of the collective thrust, N (Fig. 12 plots T ∈ [0, 25] N).
    pub max_thrust: f64,
    /// Tolerance on the force residual of (42), N.
    pub tolerance: f64,
    /// Newton/bisection iterations per bracket.
    pub max_iterations: usize,
    /// Below this reference speed the frame (38) is arbitrary (wing force < 1e-9 N), m/s.
    pub min_airspeed: f64,
    /// Half-width `w` of the smoothing of each knot of the fits, rad (0: the fits as
    /// printed). §3.3: "the piece-wise linear curves can be made smooth"; here each kink is
    /// replaced by the parabola of the fit averaged over `[α − w, α + w]`, which joins the
    /// lines with matching slope (C¹). Why: at a kink the solution α(t) of (42) has a kink
    /// too, and near a fold of (41) (the drag knot α_{d,0} ≈ 64° while braking) its rate jumps
    /// several-fold in one sample — a jump of the feed-forward rate of §3.4 that no rotor can
    /// follow. Capped at 0.45 × the smallest knot spacing.
    #[serde(default)]
    pub knot_smoothing: f64,
}

impl OuterAllocationParams {
    /// Range of `max_thrust`, N (> 0; Fig. 12: 25 N).
    pub const MAX_THRUST: Range = 1e-3..=1e7;
    /// Range of `tolerance`, N (> 0; default 1e-9).
    pub const TOLERANCE: Range = 1e-15..=10.0;
    /// Range of `knot_smoothing`, rad (0: the fits as printed; capped per knot anyway).
    pub const KNOT_SMOOTHING: Range = 0.0..=std::f64::consts::FRAC_PI_2;
    /// Range of `max_iterations`: at least one, and a bound on the work of a sample.
    pub const MAX_ITERATIONS: std::ops::RangeInclusive<usize> = 1..=10_000;

    /// From a vehicle of `vtol_models::annular`, with `max_thrust` 25 N (Fig. 12), tolerance
    /// 1e-9 N, 60 iterations, `min_airspeed` 1e-6 m/s.
    pub fn from_vehicle(p: &AnnularParams) -> Self {
        Self {
            mass: p.mass,
            gravity: p.gravity,
            air_density: p.air_density,
            wing_area: p.wing_area,
            wing: p.wing,
            max_thrust: 25.0,
            tolerance: 1e-9,
            max_iterations: 60,
            min_airspeed: 1e-6,
            knot_smoothing: DEFAULT_KNOT_SMOOTHING,
        }
    }

    /// Checks every field; the error names it.
    pub fn validate(&self) -> Result<(), AnnularError> {
        check_range("mass", self.mass, &limits::MASS)?;
        for g in self.gravity.iter() {
            limits::check(*g, &limits::GRAVITY, "m/s² per component").map_err(|r| {
                invalid_parameter(
                    "gravity",
                    [self.gravity.x, self.gravity.y, self.gravity.z],
                    r,
                )
            })?;
        }
        check_range("air_density", self.air_density, &limits::AIR_DENSITY)?;
        check_range("wing_area", self.wing_area, &limits::AREA)?;
        check_range("max_thrust", self.max_thrust, &Self::MAX_THRUST)?;
        check_range("tolerance", self.tolerance, &Self::TOLERANCE)?;
        check_param("min_airspeed", self.min_airspeed, true)?;
        check_range("knot_smoothing", self.knot_smoothing, &Self::KNOT_SMOOTHING)?;
        if !Self::MAX_ITERATIONS.contains(&self.max_iterations) {
            return Err(invalid_parameter(
                "max_iterations",
                self.max_iterations,
                "must be in 1..=10000",
            ));
        }
        self.wing
            .validate()
            .map_err(|e| AnnularError::Model(e.to_string()))
    }
}

/// One piece of the α grid: `[lo, hi]` with the affine fits `C̄_WL = cl0 + cl1 α`,
/// `C̄_WD = cd0 + cd1 α` valid on it (the chord of the smoothed fit).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Piece {
    lo: f64,
    hi: f64,
    /// sin, cos at lo and hi (the grid is fixed: no trigonometry to bracket).
    sc_lo: (f64, f64),
    sc_hi: (f64, f64),
    cl: (f64, f64),
    cd: (f64, f64),
}

/// Solution of the planar problem (42).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneSolution {
    /// `T^cmd`, N, in `[0, max_thrust]`.
    pub thrust: f64,
    /// `α^cmd`, rad in (−π, π].
    pub angle_of_attack: f64,
    /// `‖f(T, α) − f_des‖`, N.
    pub residual: f64,
    /// Newton/bisection steps taken (0 if the guess already solved it).
    pub iterations: usize,
}

/// The allocation model: parameters plus the α grid of the fits (immutable; see
/// [`OuterAllocation`] for the stateful block).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterAllocationModel {
    params: OuterAllocationParams,
    pieces: Vec<Piece>,
}

fn wrap(a: f64) -> f64 {
    let a = a.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

impl OuterAllocationModel {
    /// Validates the parameters and tabulates the fits piece by piece.
    pub fn new(params: OuterAllocationParams) -> Result<Self, AnnularError> {
        params.validate()?;
        let f = &params.wing;
        let mut cuts = vec![0.0, FRAC_PI_2, PI, f.alpha_l0, f.alpha_l1, f.alpha_d0];
        cuts.extend([PI - f.alpha_l1, PI - f.alpha_l0, PI - f.alpha_d0]);
        let half = cuts.clone();
        cuts.extend(half.iter().map(|a| -a));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        // The kinks: (knot, slope jump of C̄_WL, of C̄_WD), each knot once on (−π, π].
        let eps = 1e-9;
        let kinks: Vec<(f64, f64, f64)> = cuts
            .iter()
            .filter(|&&k| k > -PI + 1e-12)
            .filter_map(|&k| {
                let (l, r) = (
                    wing::coefficient_slopes(f, k - eps),
                    wing::coefficient_slopes(f, k + eps),
                );
                let (dl, dd) = (r.lift - l.lift, r.drag - l.drag);
                (params.knot_smoothing > 0.0 && dl.abs() + dd.abs() > 1e-12).then_some((k, dl, dd))
            })
            .collect();
        // Each kink's half-width: at most 0.45 × the distance to its neighbouring kinks, so
        // that the zones stay apart.
        let kinks: Vec<(f64, f64, f64, f64)> = kinks
            .iter()
            .enumerate()
            .map(|(i, &(k, dl, dd))| {
                let n = kinks.len();
                let (prev, next) = (kinks[(i + n - 1) % n].0, kinks[(i + 1) % n].0);
                let gap = wrap(k - prev).abs().min(wrap(next - k).abs());
                let gap = if n == 1 { TAU } else { gap };
                (k, params.knot_smoothing.min(0.45 * gap), dl, dd)
            })
            .collect();
        // The smoothed fit: C̄ + Σ Δs φ(α − k), φ(x) = (x + w)²/(4w) − max(x, 0) on |x| < w
        // (the ramp averaged over the window, minus the ramp).
        let smoothed = |alpha: f64| {
            let c = wing::coefficients(f, alpha);
            let (mut lift, mut drag) = (c.lift, c.drag);
            for &(k, w, dl, dd) in &kinks {
                let x = wrap(alpha - k);
                if x.abs() < w {
                    let phi = (x + w) * (x + w) / (4.0 * w) - x.max(0.0);
                    lift += dl * phi;
                    drag += dd * phi;
                }
            }
            (lift, drag)
        };
        let mut edges = cuts.clone();
        for &(k, w, _, _) in &kinks {
            for j in 0..=ZONE_PIECES {
                let a = k - w + 2.0 * w * j as f64 / ZONE_PIECES as f64;
                edges.push(if a > PI {
                    a - TAU
                } else if a < -PI {
                    a + TAU
                } else {
                    a
                });
            }
        }
        edges.push(-PI);
        edges.sort_by(f64::total_cmp);
        edges.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        let mut pieces = Vec::new();
        for e in edges.windows(2) {
            let (a, b) = (e[0], e[1]);
            let n = ((b - a) / MAX_PIECE_WIDTH).ceil().max(1.0) as usize;
            for k in 0..n {
                let lo = a + (b - a) * k as f64 / n as f64;
                let hi = a + (b - a) * (k + 1) as f64 / n as f64;
                // The chord of the (smoothed) fit: exact where it is affine, the interpolant
                // of its parabola in a knot's zone.
                let ((l1, d1), (l2, d2)) = (smoothed(lo), smoothed(hi));
                let cl1 = (l2 - l1) / (hi - lo);
                let cd1 = (d2 - d1) / (hi - lo);
                pieces.push(Piece {
                    lo,
                    hi,
                    sc_lo: lo.sin_cos(),
                    sc_hi: hi.sin_cos(),
                    cl: (l1 - cl1 * lo, cl1),
                    cd: (d1 - cd1 * lo, cd1),
                });
            }
        }
        Ok(Self { params, pieces })
    }

    /// From a vehicle ([`OuterAllocationParams::from_vehicle`]).
    pub fn from_vehicle(p: &AnnularParams) -> Result<Self, AnnularError> {
        Self::new(OuterAllocationParams::from_vehicle(p))
    }

    pub fn params(&self) -> &OuterAllocationParams {
        &self.params
    }

    fn dynamic_pressure_area(&self, airspeed: f64) -> f64 {
        0.5 * self.params.air_density * airspeed * airspeed * self.params.wing_area
    }

    fn piece_index(&self, alpha: f64) -> usize {
        let a = wrap(alpha);
        // The first piece with a <= hi (pieces are sorted and contiguous).
        self.pieces
            .partition_point(|p| p.hi < a)
            .min(self.pieces.len() - 1)
    }

    /// The mean coefficients `(C̄_WL, C̄_WD)` the allocation solves with: the fits (19)–(20),
    /// smoothed at the knots by [`OuterAllocationParams::knot_smoothing`] (in a knot's zone
    /// the chords of its parabola over 32 pieces).
    pub fn lift_drag(&self, alpha: f64) -> (f64, f64) {
        let a = wrap(alpha);
        let p = &self.pieces[self.piece_index(a)];
        (p.cl.0 + p.cl.1 * a, p.cd.0 + p.cd.1 * a)
    }

    /// (41): `(f_x, f_z)` for thrust `thrust` (N) and angle of attack `alpha` (rad) at
    /// `airspeed` (m/s), with the mean fits (19)–(20) as [`lift_drag`](Self::lift_drag).
    pub fn plane_force(&self, thrust: f64, alpha: f64, airspeed: f64) -> Vector2<f64> {
        let (lift, drag) = self.lift_drag(alpha);
        let qs = self.dynamic_pressure_area(airspeed);
        let (s, co) = alpha.sin_cos();
        Vector2::new(-drag * qs + thrust * co, lift * qs + thrust * s)
    }

    /// Solves (42) for `(T, α)` given the desired `(f_x, f_z)` (any sign of `f_z`) and the
    /// airspeed, starting from `guess` (rad; `None`: the hover solution `atan2(f_z, f_x)`).
    pub fn solve_plane(
        &self,
        force: Vector2<f64>,
        airspeed: f64,
        guess: Option<f64>,
    ) -> Result<PlaneSolution, AnnularError> {
        check_scalar("force.f_x", force.x)?;
        check_scalar("force.f_z", force.y)?;
        check_scalar("airspeed", airspeed)?;
        if let Some(g) = guess {
            check_scalar("guess", g)?;
        }
        let (fx, fz) = (force.x, force.y);
        let p = &self.params;
        let qs = self.dynamic_pressure_area(airspeed);
        let tol = p.tolerance;
        let t_max = p.max_thrust;
        let admissible = |t: f64| t >= -tol && t <= t_max + tol;
        let out_of_reach = || AnnularError::OutOfReach {
            f_x: fx,
            f_z: fz,
            airspeed: airspeed.abs(),
            max_thrust: t_max,
        };
        if qs == 0.0 || airspeed.abs() < p.min_airspeed {
            // No wing force: the thrust alone, along the force.
            let t = force.norm();
            if t > t_max + tol {
                return Err(out_of_reach());
            }
            let alpha = if t > 0.0 {
                fz.atan2(fx)
            } else {
                guess.map_or(0.0, wrap)
            };
            return Ok(PlaneSolution {
                thrust: t.min(t_max),
                angle_of_attack: alpha,
                residual: (force - Vector2::new(t * alpha.cos(), t * alpha.sin())).norm(),
                iterations: 0,
            });
        }
        let alpha0 = wrap(guess.unwrap_or_else(|| fz.atan2(fx)));

        // g and T on one piece, at α with (sin, cos) = sc.
        let eval = |pc: &Piece, a: f64, sc: (f64, f64)| {
            let (s, c) = sc;
            let l = qs * (pc.cl.0 + pc.cl.1 * a);
            let d = qs * (pc.cd.0 + pc.cd.1 * a);
            let g = c * (fz - l) - s * (fx + d);
            let t = c * (fx + d) + s * (fz - l);
            (g, t)
        };

        // The guess may already solve it (warm start at a steady point).
        let i0 = self.piece_index(alpha0);
        {
            let pc = &self.pieces[i0];
            let (g, t) = eval(pc, alpha0, alpha0.sin_cos());
            if g.abs() <= tol && admissible(t) {
                return Ok(PlaneSolution {
                    thrust: t.clamp(0.0, t_max),
                    angle_of_attack: alpha0,
                    residual: g.abs(),
                    iterations: 0,
                });
            }
        }

        // g' on a piece at α.
        let slope = |pc: &Piece, a: f64, (s, c): (f64, f64)| {
            let l = qs * (pc.cl.0 + pc.cl.1 * a);
            let d = qs * (pc.cd.0 + pc.cd.1 * a);
            -s * (fz - l) - c * qs * pc.cl.1 - c * (fx + d) - s * qs * pc.cd.1
        };

        let mut iterations = 0;
        // 1. Plain Newton from the guess, confined to its piece: converges to the root next to
        //    the guess (the continuation of the previous solution) even where a piece holds
        //    two roots that the sign test below cannot see.
        {
            let pc = &self.pieces[i0];
            let mut x = alpha0;
            for _ in 0..8 {
                iterations += 1;
                let sc = x.sin_cos();
                let (g, t) = eval(pc, x, sc);
                if g.abs() <= tol {
                    if admissible(t) {
                        return Ok(PlaneSolution {
                            thrust: t.clamp(0.0, t_max),
                            angle_of_attack: wrap(x),
                            residual: g.abs(),
                            iterations,
                        });
                    }
                    break;
                }
                let dg = slope(pc, x, sc);
                let next = x - g / dg;
                if !(next >= pc.lo && next <= pc.hi) {
                    break;
                }
                x = next;
            }
        }

        let n = self.pieces.len();
        // 2. Bracketing, outward from the guess's piece: i0, i0+1, i0−1, i0+2, … (circular).
        for k in 0..n {
            let step = k.div_ceil(2);
            let idx = if k % 2 == 1 {
                (i0 + step) % n
            } else {
                (i0 + n - step % n) % n
            };
            let pc = &self.pieces[idx];
            let (g_lo, t_lo) = eval(pc, pc.lo, pc.sc_lo);
            let (g_hi, t_hi) = eval(pc, pc.hi, pc.sc_hi);
            // A root on a knot itself (where the sign test may see rounding on both sides).
            for (g, t, at) in [(g_lo, t_lo, pc.lo), (g_hi, t_hi, pc.hi)] {
                if g.abs() <= tol && admissible(t) {
                    return Ok(PlaneSolution {
                        thrust: t.clamp(0.0, t_max),
                        angle_of_attack: wrap(at),
                        residual: g.abs(),
                        iterations,
                    });
                }
            }
            if g_lo * g_hi > 0.0 {
                continue;
            }
            // Safeguarded Newton on the bracket [a, b], g(a) ≤ 0 ≤ g(b) after orientation.
            let (mut a, mut b) = if g_lo <= 0.0 {
                (pc.lo, pc.hi)
            } else {
                (pc.hi, pc.lo)
            };
            let mut x = if idx == i0 && alpha0 > pc.lo && alpha0 < pc.hi {
                alpha0
            } else if g_hi != g_lo {
                // Regula falsi start.
                pc.lo - g_lo * (pc.hi - pc.lo) / (g_hi - g_lo)
            } else {
                0.5 * (pc.lo + pc.hi)
            };
            let mut root = None;
            for _ in 0..p.max_iterations {
                iterations += 1;
                let (s, c) = x.sin_cos();
                let (g, t) = eval(pc, x, (s, c));
                if g.abs() <= tol {
                    root = Some((x, t, g.abs()));
                    break;
                }
                if g < 0.0 {
                    a = x;
                } else {
                    b = x;
                }
                let dg = slope(pc, x, (s, c));
                let newton = x - g / dg;
                let (lo, hi) = if a < b { (a, b) } else { (b, a) };
                let next = if dg != 0.0 && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (a + b)
                };
                if (next - x).abs() <= 4.0 * f64::EPSILON * (1.0 + x.abs()) {
                    // Bracket collapsed to rounding: accept if the residual is near tolerance.
                    let (g2, t2) = eval(pc, next, next.sin_cos());
                    root = Some((next, t2, g2.abs()));
                    break;
                }
                x = next;
            }
            if let Some((alpha, t, res)) = root
                && admissible(t)
                && res <= 10.0 * tol
            {
                return Ok(PlaneSolution {
                    thrust: t.clamp(0.0, t_max),
                    angle_of_attack: wrap(alpha),
                    residual: res,
                    iterations,
                });
            }
        }
        Err(out_of_reach())
    }

    /// The frame (38)–(40) (columns `i_A`, `j_A`, `k_A`, world) for the reference velocity
    /// and commanded force, with `k_A = n(F_⊥)` (see the module notes). Where (38)–(39) leave
    /// it arbitrary, `i_A` is the previous one (else the horizontal part of `F`'s normal,
    /// else north) and `k_A` the previous one made normal to `i_A` (else up, else north).
    pub fn air_frame(
        &self,
        velocity_ref: &Vector3<f64>,
        force: &Vector3<f64>,
        previous: Option<&Matrix3<f64>>,
    ) -> Matrix3<f64> {
        let perp = |v: &Vector3<f64>, i: &Vector3<f64>| v - i * i.dot(v);
        let speed = velocity_ref.norm();
        let i_a = if speed >= self.params.min_airspeed {
            velocity_ref / speed
        } else {
            previous
                .map(|m| m.column(0).into_owned())
                .or_else(|| {
                    Vector3::new(force.x, force.y, 0.0).try_normalize(1e-9 * (1.0 + force.norm()))
                })
                .unwrap_or_else(Vector3::x)
        };
        let f_perp = perp(force, &i_a);
        let scale = 1e-12 * (1.0 + force.norm());
        let k_a = f_perp
            .try_normalize(scale)
            .or_else(|| {
                previous.and_then(|m| perp(&m.column(2).into_owned(), &i_a).try_normalize(1e-6))
            })
            .or_else(|| perp(&super::UP, &i_a).try_normalize(1e-6))
            .or_else(|| perp(&Vector3::x(), &i_a).try_normalize(1e-6))
            .unwrap_or_else(Vector3::y);
        let j_a = k_a.cross(&i_a);
        Matrix3::from_columns(&[i_a, j_a, k_a])
    }

    /// The whole block: (38)–(43) for the reference velocity `velocity_ref` (world) and the
    /// commanded acceleration `acceleration` (world), with twist `heading` (see
    /// [`attitude_from_thrust_axis`]). `previous` warm-starts α and fixes the arbitrary frame
    /// directions.
    pub fn allocate(
        &self,
        velocity_ref: &Vector3<f64>,
        acceleration: &Vector3<f64>,
        heading: f64,
        previous: Option<&OuterOutput>,
    ) -> Result<OuterOutput, AnnularError> {
        check_vec3("velocity_ref", velocity_ref)?;
        check_vec3("acceleration", acceleration)?;
        check_scalar("heading", heading)?;
        let p = &self.params;
        // (37): m (a + g^I) of the z-up paper is m (a − g) in NED.
        let force = p.mass * (acceleration - p.gravity);
        let frame = self.air_frame(velocity_ref, &force, previous.map(|o| &o.air_frame));
        let i_a = frame.column(0).into_owned();
        let k_a = frame.column(2).into_owned();
        let f_plane = Vector2::new(force.dot(&i_a), force.dot(&k_a));
        let airspeed = velocity_ref.norm();
        let guess = previous.map(|o| o.angle_of_attack);
        let sol = self.solve_plane(f_plane, airspeed, guess)?;
        let (s, c) = sol.angle_of_attack.sin_cos();
        // (43).
        let thrust_axis = (i_a * c + k_a * s).normalize();
        let attitude = attitude_from_thrust_axis(&thrust_axis, heading);
        Ok(OuterOutput {
            thrust: sol.thrust,
            angle_of_attack: sol.angle_of_attack,
            thrust_axis,
            attitude,
            air_frame: frame,
            force_plane: f_plane,
            force,
            airspeed,
            residual: sol.residual,
            iterations: sol.iterations,
        })
    }

    /// Outer boundary of the range of (41) for `T ∈ [0, max_thrust]`, α ∈ (−π, π] at
    /// `airspeed` (Fig. 12), as `n` points `r(θ) (cos θ, sin θ)` in the `(f_x, f_z)` plane,
    /// θ = −π … π(1 − 2/n).
    ///
    /// Construction, independent of [`solve_plane`](Self::solve_plane) (against which it is
    /// tested): the range is swept by the segments `S(α) = {a(α) + T e(α), 0 ≤ T ≤ T_max}`;
    /// with α on a grid (8192 per turn plus every knot of the fits) consecutive segments
    /// bound quadrilaterals whose union approximates the range to O(Δα²). `r(θ)` is the
    /// farthest point where the ray θ meets an edge of one of them (a segment, a chord of the
    /// `T = T_max` curve or of the polar `T = 0`). The set is symmetric in `f_z` and contains
    /// the origin (α = 0, `T = C̄_WD(0) q S`) while that thrust is below `max_thrust`; for the
    /// fits of Table 2 it is star-shaped about the origin (the paper calls it convex), so this
    /// is its boundary.
    pub fn reachable_boundary(
        &self,
        airspeed: f64,
        n: usize,
    ) -> Result<Vec<Vector2<f64>>, AnnularError> {
        check_scalar("airspeed", airspeed)?;
        if n < 3 {
            return Err(super::invalid_input(
                "n",
                n,
                "need at least 3 boundary points",
            ));
        }
        let t_max = self.params.max_thrust;
        let mut alphas: Vec<f64> = (0..8192).map(|k| -PI + TAU * k as f64 / 8192.0).collect();
        alphas.extend(self.pieces.iter().map(|p| p.lo));
        alphas.sort_by(f64::total_cmp);
        alphas.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        // Base a(α) and tip c(α) = a(α) + T_max e(α) of every segment.
        let ends: Vec<(Vector2<f64>, Vector2<f64>)> = alphas
            .iter()
            .map(|&a| {
                let base = self.plane_force(0.0, a, airspeed);
                (base, base + t_max * Vector2::new(a.cos(), a.sin()))
            })
            .collect();
        let cross = |u: &Vector2<f64>, v: &Vector2<f64>| u.x * v.y - u.y * v.x;
        // Distance along the unit ray u to the segment p→q, if they meet.
        let hit = |u: &Vector2<f64>, p: &Vector2<f64>, q: &Vector2<f64>| -> Option<f64> {
            let d = q - p;
            let den = cross(u, &d);
            if den.abs() < 1e-300 {
                return None;
            }
            let r = cross(p, &d) / den;
            let s = cross(p, u) / den;
            (r >= 0.0 && (-1e-12..=1.0 + 1e-12).contains(&s)).then_some(r)
        };
        let m = ends.len();
        let out = (0..n)
            .map(|j| {
                let theta = -PI + TAU * j as f64 / n as f64;
                let u = Vector2::new(theta.cos(), theta.sin());
                let mut r_max = 0.0f64;
                for k in 0..m {
                    let (a0, c0) = &ends[k];
                    let (a1, c1) = &ends[(k + 1) % m];
                    for (p, q) in [(a0, c0), (c0, c1), (a0, a1)] {
                        if let Some(r) = hit(&u, p, q) {
                            r_max = r_max.max(r);
                        }
                    }
                }
                u * r_max
            })
            .collect();
        Ok(out)
    }
}

/// Inputs of the outer allocation block.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterInputs {
    /// `v_{B^ref/I}`, world NED, m/s (sets the air frame and the wing force).
    pub velocity_ref: Vector3<f64>,
    /// `a_{B^cmd/I}` from (36) (or `a_ref` for the feed-forward attitude of §3.4), m/s².
    pub acceleration: Vector3<f64>,
    /// Desired twist ψ^ref, rad (heading of `i_B` once untilted).
    pub heading: f64,
}

/// Result of (37)–(43).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterOutput {
    /// `T^cmd`, N.
    pub thrust: f64,
    /// `α^cmd`, rad (≥ 0 in normal flight, see the module notes on `k_A`).
    pub angle_of_attack: f64,
    /// `k_{B^cmd}` (43), world, unit.
    pub thrust_axis: Vector3<f64>,
    /// `R_{B^cmd}` as a quaternion (body → world).
    pub attitude: UnitQuaternion<f64>,
    /// `[i_A j_A k_A]` (38)–(40), world.
    pub air_frame: Matrix3<f64>,
    /// `(⟨F, i_A⟩, ⟨F, k_A⟩)`, N.
    pub force_plane: Vector2<f64>,
    /// `F = m (a − g)`, world, N.
    pub force: Vector3<f64>,
    /// `‖v_ref‖`, m/s.
    pub airspeed: f64,
    /// Residual of (42), N.
    pub residual: f64,
    /// Solver steps.
    pub iterations: usize,
}

/// The outer allocation as a stateful block: warm-started from its previous solution.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OuterAllocation {
    model: OuterAllocationModel,
    previous: Option<OuterOutput>,
}

impl OuterAllocation {
    pub fn new(params: OuterAllocationParams) -> Result<Self, AnnularError> {
        Ok(Self {
            model: OuterAllocationModel::new(params)?,
            previous: None,
        })
    }

    pub fn model(&self) -> &OuterAllocationModel {
        &self.model
    }

    /// The last successful output.
    pub fn previous(&self) -> Option<&OuterOutput> {
        self.previous.as_ref()
    }

    /// Forget the warm start.
    pub fn reset(&mut self) {
        self.previous = None;
    }

    /// One sample. On `OutOfReach` the warm start is kept (the caller may hold the previous
    /// output, [`previous`](Self::previous), and freeze the position integrator).
    pub fn step(&mut self, dt: f64, inputs: &OuterInputs) -> Result<OuterOutput, AnnularError> {
        check_dt(dt)?;
        let out = self.model.allocate(
            &inputs.velocity_ref,
            &inputs.acceleration,
            inputs.heading,
            self.previous.as_ref(),
        )?;
        self.previous = Some(out);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use vtol_models::annular::noise::WingCoefficientNoise;

    fn model() -> OuterAllocationModel {
        OuterAllocationModel::from_vehicle(&AnnularParams::white()).unwrap()
    }

    /// Jacobian determinant of (41) at (T, α).
    fn det(m: &OuterAllocationModel, t: f64, a: f64, v: f64) -> f64 {
        let s = wing::coefficient_slopes(&m.params.wing, a);
        let qs = m.dynamic_pressure_area(v);
        t + qs * (s.lift * a.cos() + s.drag * a.sin())
    }

    /// The model on the fits as printed (no knot smoothing).
    fn exact_model(p: &AnnularParams) -> OuterAllocationModel {
        OuterAllocationModel::new(OuterAllocationParams {
            knot_smoothing: 0.0,
            ..OuterAllocationParams::from_vehicle(p)
        })
        .unwrap()
    }

    #[test]
    fn knot_smoothing_is_c1_and_leaves_the_fits_elsewhere() {
        for p in [AnnularParams::white(), AnnularParams::blue()] {
            let m = OuterAllocationModel::from_vehicle(&p).unwrap();
            let f = &p.wing;
            let knots = [
                0.0,
                f.alpha_l0,
                f.alpha_l1,
                f.alpha_d0,
                FRAC_PI_2,
                PI - f.alpha_d0,
                PI - f.alpha_l1,
                PI - f.alpha_l0,
                PI,
            ];
            let near = |a: f64| {
                knots.iter().any(|k| {
                    wrap(a - k).abs() < DEFAULT_KNOT_SMOOTHING
                        || wrap(a + k).abs() < DEFAULT_KNOT_SMOOTHING
                })
            };
            // The largest slope jump of the fits at a knot, and of the smoothed table between
            // neighbouring pieces.
            let mut fit_jump: f64 = 0.0;
            for k in knots {
                let (l, r) = (
                    wing::coefficient_slopes(f, k - 1e-9),
                    wing::coefficient_slopes(f, k + 1e-9),
                );
                fit_jump = fit_jump
                    .max((r.drag - l.drag).abs())
                    .max((r.lift - l.lift).abs());
            }
            let mut table_jump: f64 = 0.0;
            for w in m.pieces.windows(2) {
                table_jump = table_jump
                    .max((w[1].cl.1 - w[0].cl.1).abs())
                    .max((w[1].cd.1 - w[0].cd.1).abs());
            }
            assert!(fit_jump > 0.5, "{fit_jump}");
            // Each kink spread over ZONE_PIECES pieces: no slope jump above 1/16 of the fits'.
            assert!(table_jump <= fit_jump / 16.0, "{table_jump} vs {fit_jump}");
            for k in 0..=20_000 {
                let a = -PI + TAU * k as f64 / 20_000.0;
                let (lift, drag) = m.lift_drag(a);
                let c = wing::coefficients(f, a);
                if near(a) {
                    // Within the parabola's offset Δs w / 4 of the kink.
                    let bound = fit_jump * DEFAULT_KNOT_SMOOTHING / 4.0 + 1e-9;
                    assert!((lift - c.lift).abs() <= bound && (drag - c.drag).abs() <= bound);
                } else {
                    assert_relative_eq!(lift, c.lift, epsilon = 1e-10);
                    assert_relative_eq!(drag, c.drag, epsilon = 1e-10);
                }
            }
        }
    }

    #[test]
    fn table_of_pieces_reproduces_the_fits() {
        for p in [AnnularParams::white(), AnnularParams::blue()] {
            let m = exact_model(&p);
            for k in 0..=10_000 {
                let a = -PI + TAU * k as f64 / 10_000.0;
                let pc = &m.pieces[m.piece_index(a)];
                assert!(wrap(a) >= pc.lo - 1e-12 && wrap(a) <= pc.hi + 1e-12);
                let c = wing::coefficients(&p.wing, a);
                assert_relative_eq!(pc.cl.0 + pc.cl.1 * wrap(a), c.lift, epsilon = 1e-10);
                assert_relative_eq!(pc.cd.0 + pc.cd.1 * wrap(a), c.drag, epsilon = 1e-10);
            }
        }
    }

    #[test]
    fn outer_allocation_inverts_eq_41_over_fig_12_grid() {
        let m = model();
        let wing = m.params.wing;
        let mut alphas: Vec<f64> = (0..=72).map(|k| -PI + TAU * k as f64 / 72.0).collect();
        // Solutions exactly at the knots of the fits.
        for a in [
            wing.alpha_l0,
            wing.alpha_l1,
            wing.alpha_d0,
            FRAC_PI_2,
            PI - wing.alpha_l1,
        ] {
            alphas.extend([a, -a]);
        }
        let mut solved = 0;
        let mut worst: f64 = 0.0;
        for v in [0.0, 5.0, 10.0, 15.0] {
            for ti in 0..=25 {
                let t = ti as f64;
                for &a in &alphas {
                    let f = m.plane_force(t, a, v);
                    let sol = m
                        .solve_plane(f, v, None)
                        .unwrap_or_else(|e| panic!("T = {t}, α = {a}, V = {v}: {e}"));
                    let back = m.plane_force(sol.thrust, sol.angle_of_attack, v);
                    let err = (back - f).norm();
                    worst = worst.max(err);
                    assert!(err <= 1e-8, "residual {err} at T = {t}, α = {a}, V = {v}");
                    assert!((0.0..=25.0).contains(&sol.thrust));
                    assert_relative_eq!(sol.residual, err, epsilon = 1e-9);
                    // Near the true solution, where (41) is locally invertible (Jacobian away
                    // from 0 on both sides, no knot in between: a kink can fold the map), a
                    // warm start recovers it exactly.
                    let knot_near = m
                        .pieces
                        .iter()
                        .any(|p| (wrap(a) - p.lo).abs() < 0.02 && p.lo != -PI);
                    let invertible = det(&m, t, a - 1e-3, v).abs() > 0.5
                        && det(&m, t, a + 1e-3, v).abs() > 0.5
                        && det(&m, t, a - 1e-3, v) * det(&m, t, a + 1e-3, v) > 0.0;
                    if t > 0.0 && invertible && !knot_near {
                        let w = m.solve_plane(f, v, Some(a + 0.01)).unwrap();
                        let da = wrap(w.angle_of_attack - a).abs();
                        assert!(
                            da < 1e-7 && (w.thrust - t).abs() < 1e-7,
                            "warm start at T = {t}, α = {a}, V = {v} went to ({}, {})",
                            w.thrust,
                            w.angle_of_attack
                        );
                    }
                    solved += 1;
                }
            }
        }
        assert!(solved > 7000);
        assert!(worst <= 1e-8);
    }

    #[test]
    fn outer_allocation_reports_out_of_reach() {
        let m = model();
        for v in [0.0, 5.0, 10.0, 15.0] {
            let boundary = m.reachable_boundary(v, 180).unwrap();
            for b in &boundary {
                let inside = m.solve_plane(b * 0.98, v, None);
                assert!(
                    inside.is_ok(),
                    "V = {v}: 0.98 × boundary {b:?} not solved: {inside:?}"
                );
                match m.solve_plane(b * 1.02, v, None) {
                    Err(AnnularError::OutOfReach { airspeed, .. }) => {
                        assert_eq!(airspeed, v)
                    }
                    other => panic!("V = {v}: 1.02 × boundary {b:?} gave {other:?}"),
                }
            }
            // Symmetric in f_z, and the hover disk at V = 0.
            for (k, b) in boundary.iter().enumerate().skip(1) {
                let mirror = boundary[180 - k];
                assert_relative_eq!(b.x, mirror.x, epsilon = 1e-6 * (1.0 + b.norm()));
                assert_relative_eq!(b.y, -mirror.y, epsilon = 1e-6 * (1.0 + b.norm()));
            }
            if v == 0.0 {
                for b in &boundary {
                    assert_relative_eq!(b.norm(), 25.0, max_relative = 1e-6);
                }
            }
        }
        let e = m
            .solve_plane(Vector2::new(0.0, 100.0), 10.0, None)
            .unwrap_err();
        assert!(e.to_string().contains("out of reach"), "{e}");
        // At the block level: a 5 g climb demand at 10 m/s is out of reach of 25 N.
        let e = m
            .allocate(
                &Vector3::new(10.0, 0.0, 0.0),
                &Vector3::new(0.0, 0.0, -50.0),
                0.0,
                None,
            )
            .unwrap_err();
        assert!(matches!(e, AnnularError::OutOfReach { .. }), "{e}");
    }

    #[test]
    fn outer_allocation_matches_the_wing_model_in_3d() {
        // Independent check with vtol_models' wing loads: R F̄_W(−Rᵀ v) + R (0, 0, T) = m (a − g).
        let vehicle = AnnularParams::white();
        let m = exact_model(&vehicle);
        let cases = [
            (Vector3::new(10.0, 0.0, 0.0), Vector3::zeros()), // level cruise at 10 m/s
            (Vector3::new(0.0, 7.0, -2.0), Vector3::new(1.0, -0.5, 0.3)),
            (Vector3::new(-3.0, 4.0, 0.0), Vector3::new(0.0, 5.0, 0.0)), // turning
            (Vector3::zeros(), Vector3::new(0.5, 0.0, -1.0)),            // hover
            (Vector3::new(0.0, 0.0, -3.0), Vector3::zeros()),            // vertical climb
            (Vector3::new(2.0, 0.0, 0.0), Vector3::new(-4.0, 0.0, 0.0)), // braking
        ];
        for (v, a) in cases {
            for heading in [0.0, 1.3] {
                let out = m.allocate(&v, &a, heading, None).unwrap();
                let r = out.attitude.to_rotation_matrix();
                let air_body = r.inverse() * (-v);
                let w = wing::wing_loads(&vehicle, air_body, &WingCoefficientNoise::default());
                let total = r * (w.force_body + Vector3::new(0.0, 0.0, out.thrust));
                let want = vehicle.mass * (a - vehicle.gravity);
                assert_relative_eq!(total, want, epsilon = 1e-7);
                assert_relative_eq!(
                    out.attitude * Vector3::z(),
                    out.thrust_axis,
                    epsilon = 1e-12
                );
                if v.norm() > 0.0 {
                    assert_relative_eq!(
                        w.angle_of_attack,
                        out.angle_of_attack.abs(),
                        epsilon = 1e-7
                    );
                }
            }
        }
        // Level flight at 10 m/s: the wing carries most of the weight, tilt ≈ 80° (Fig. 19),
        // α^cmd positive.
        let out = m
            .allocate(&Vector3::new(10.0, 0.0, 0.0), &Vector3::zeros(), 0.0, None)
            .unwrap();
        let tilt = super::super::tilt_angle(&out.attitude).to_degrees();
        assert!(out.angle_of_attack > 0.0);
        assert!((70.0..85.0).contains(&tilt), "tilt {tilt}°");
        // The white wing is draggy (C̄_WD(0) = 0.31): the thrust ≈ the drag, below the weight.
        assert!(out.thrust < vehicle.mass * 9.81, "thrust {}", out.thrust);
    }

    #[test]
    fn outer_allocation_block_warm_starts_and_checks_input() {
        let mut b =
            OuterAllocation::new(OuterAllocationParams::from_vehicle(&AnnularParams::blue()))
                .unwrap();
        let mut last_iters = usize::MAX;
        for k in 0..200 {
            let v = Vector3::new(8.0 + 0.01 * k as f64, 0.0, 0.0);
            let out = b
                .step(
                    0.002,
                    &OuterInputs {
                        velocity_ref: v,
                        acceleration: Vector3::new(0.2, 0.0, 0.0),
                        heading: 0.0,
                    },
                )
                .unwrap();
            if k > 0 {
                last_iters = out.iterations;
                assert!(
                    out.iterations <= 4,
                    "warm start took {} steps",
                    out.iterations
                );
            }
        }
        assert!(last_iters <= 4);
        let bad = OuterInputs {
            velocity_ref: Vector3::new(f64::NAN, 0.0, 0.0),
            acceleration: Vector3::zeros(),
            heading: 0.0,
        };
        let e = b.step(0.002, &bad).unwrap_err();
        assert!(e.to_string().contains("velocity_ref"), "{e}");
        assert!(b.previous().is_some());
        b.reset();
        assert!(b.previous().is_none());
        let mut p = OuterAllocationParams::from_vehicle(&AnnularParams::white());
        p.max_thrust = -1.0;
        let e = OuterAllocation::new(p).unwrap_err();
        assert!(e.to_string().contains("max_thrust"), "{e}");
    }
}
