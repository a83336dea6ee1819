//! One problem (48) of Lu et al. 2023: a segment between two boundary states through fixed
//! waypoints, parameterized by MINCO (free points between the waypoints, piece durations),
//! with cost `∫(W_a a_T² + W_ω ‖ω‖²) dt + ρ T` and the bounds (48e), (49), (50) as smoothed
//! penalties sampled per piece.

use super::minco::{EndCondition, Minco};
use super::penalty::{duration_of, smoothed_l1, tau_of};
use crate::flatness::{Flatness, FlatnessError, Memory};
use crate::trajectory::FlatOutput;
use nalgebra::{SMatrix, Vector3, Vector4};
use serde::Deserialize;

/// Bounds of (48e), (49), (50); the `[bounds]` table of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    /// `[a_T,min, a_T,max]`, m/s².
    pub thrust_accel: [f64; 2],
    /// Bound on `‖ω‖` (the norm, so the bound does not depend on the body axes), rad/s.
    pub angular_velocity_max: f64,
    /// `v_max` of (49) on the inertial speed, m/s.
    pub speed_max: f64,
    /// `ε` of (50), m/s² (0.1 when a plan omits it).
    #[serde(default = "default_min_specific_force")]
    pub min_specific_force: f64,
}

fn default_min_specific_force() -> f64 {
    0.1
}

/// Weights of the cost (48a) and of the penalties; the `[weights]` table of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Weights {
    /// `W` on `a_T²`, per (m/s²)² s.
    pub thrust_accel: f64,
    /// `W` on `‖ω‖²`, per (rad/s)² s.
    pub angular_velocity: f64,
    /// `ρ` on the flight time, per s.
    pub time: f64,
    /// Weight of every penalty, per (relative violation · s).
    pub penalty: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Self {
            thrust_accel: 1.0,
            angular_velocity: 30.0,
            time: 10.0,
            penalty: 1e4,
        }
    }
}

/// Fraction by which the optimizer tightens each bound, so that the smoothing of the
/// penalties ([`super::penalty::SMOOTHING`]) leaves the result inside the stated bound.
pub const BOUND_MARGIN: f64 = 0.01;

/// How many times denser the pieces that leave or reach hover are sampled.
pub const REST_SAMPLE_FACTOR: usize = 4;

/// A waypoint inside a segment: a fixed position, optionally at a fixed time after the
/// segment start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentWaypoint {
    /// Position, m (NED).
    pub position: Vector3<f64>,
    /// Time after the segment start, s.
    pub time: Option<f64>,
}

/// One problem (48).
#[derive(Clone, Debug)]
pub struct Segment {
    /// `p⁽⁰:⁴⁾` at the start (the snap is used with [`EndCondition::Snap`]).
    pub start: FlatOutput,
    /// `p⁽⁰:⁴⁾` at the end.
    pub end: FlatOutput,
    /// Derivatives fixed at the ends.
    pub ends: (EndCondition, EndCondition),
    /// Waypoints in order.
    pub waypoints: Vec<SegmentWaypoint>,
    /// Duration of the whole segment when fixed, s.
    pub duration: Option<f64>,
    /// MINCO free points per leg (between consecutive fixed points).
    pub free_points: usize,
    /// Bounds.
    pub bounds: Bounds,
    /// Weights.
    pub weights: Weights,
    /// Surrogate wind `w̄` of the flatness transform, m/s.
    pub wind: Vector3<f64>,
    /// Memory the flatness transform starts the segment with.
    pub memory: Memory,
    /// Samples (intervals) per piece of the quadrature and the penalties.
    pub samples_per_piece: usize,
    /// Speed of the initial guess of the untimed legs, m/s.
    pub initial_speed: f64,
}

/// Where each piece's end point and duration come from.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    /// Per inner point: `Some(k)` is free point `k` of the decision vector, `None` a waypoint.
    pub points: Vec<Option<usize>>,
    /// The fixed inner points (waypoints where `points` is `None`).
    pub fixed_points: Vec<Vector3<f64>>,
    /// Per piece: `Ok(k)` is free duration `k`, `Err(t)` a fixed duration.
    pub durations: Vec<Result<usize, f64>>,
    /// Number of free points.
    pub free_points: usize,
    /// Quadrature intervals per piece.
    pub samples: Vec<usize>,
}

impl Layout {
    pub fn pieces(&self) -> usize {
        self.durations.len()
    }

    /// Length of the decision vector.
    pub fn dimension(&self) -> usize {
        3 * self.free_points + self.durations.iter().filter(|d| d.is_ok()).count()
    }
}

impl Segment {
    /// The fixed points and the times known at them (start at 0, waypoints, end).
    fn fixed_points(&self) -> Vec<(Vector3<f64>, Option<f64>)> {
        let mut f = vec![(self.start.position, Some(0.0))];
        f.extend(self.waypoints.iter().map(|w| (w.position, w.time)));
        f.push((self.end.position, self.duration));
        f
    }

    pub(crate) fn layout(&self) -> Layout {
        let fixed = self.fixed_points();
        let per_leg = self.free_points + 1;
        let (mut points, mut fixed_points, mut durations) = (vec![], vec![], vec![]);
        let (mut free, mut free_t) = (0, 0);
        for (leg, pair) in fixed.windows(2).enumerate() {
            let timed = match (pair[0].1, pair[1].1) {
                (Some(a), Some(b)) => Some((b - a) / per_leg as f64),
                _ => None,
            };
            for j in 0..per_leg {
                durations.push(match timed {
                    Some(t) => Err(t),
                    None => {
                        free_t += 1;
                        Ok(free_t - 1)
                    }
                });
                let last_piece = leg == fixed.len() - 2 && j == per_leg - 1;
                if last_piece {
                    continue;
                }
                if j == per_leg - 1 {
                    points.push(None);
                    fixed_points.push(pair[1].0);
                } else {
                    points.push(Some(free));
                    fixed_points.push(Vector3::zeros());
                    free += 1;
                }
            }
        }
        // The pieces that leave or reach hover pass through the low-airspeed blend of the
        // transform, where the attitude turns fast over a short time: sample them densely so
        // that the rate bound sees the peak.
        let m = durations.len();
        let samples = (0..m)
            .map(|i| {
                let at_rest = (i == 0 && self.start.velocity == Vector3::zeros())
                    || (i == m - 1 && self.end.velocity == Vector3::zeros());
                self.samples_per_piece * if at_rest { REST_SAMPLE_FACTOR } else { 1 }
            })
            .collect();
        Layout {
            points,
            fixed_points,
            durations,
            free_points: free,
            samples,
        }
    }

    /// The initial guess: each leg's duration from the mean of the speeds at its ends (with a
    /// margin), then the free points where MINCO with one piece per leg puts them at equal
    /// fractions of the leg's time. Points on the straight line with equal times would ask a
    /// leg entered fast to stop and come back, through the singular low-airspeed branches.
    pub(crate) fn initial_guess(&self, layout: &Layout) -> Vec<f64> {
        let fixed = self.fixed_points();
        let per_leg = self.free_points + 1;
        let legs = fixed.len() - 1;
        let leg_times: Vec<f64> = fixed
            .windows(2)
            .enumerate()
            .map(|(leg, pair)| match (pair[0].1, pair[1].1) {
                (Some(a), Some(b)) => b - a,
                _ => {
                    let speed_a = if leg == 0 {
                        self.start.velocity.norm()
                    } else {
                        self.initial_speed
                    };
                    let speed_b = if leg == legs - 1 {
                        self.end.velocity.norm()
                    } else {
                        self.initial_speed
                    };
                    let mean = (0.5 * (speed_a + speed_b)).max(0.25 * self.initial_speed);
                    // A leg to or from rest gets 30 % more: a guess that arrives too early
                    // overshoots and reverses through the low-airspeed branches.
                    let margin = if speed_a == 0.0 || speed_b == 0.0 {
                        1.3
                    } else {
                        1.0
                    };
                    (margin * (pair[1].0 - pair[0].0).norm() / mean).max(0.5)
                }
            })
            .collect();
        let mut coarse = Minco::new(
            legs,
            self.start.derivatives(),
            self.ends.0,
            self.end.derivatives(),
            self.ends.1,
        );
        let inner: Vec<Vector3<f64>> = fixed[1..legs].iter().map(|f| f.0).collect();
        let solved = coarse.solve(&inner, &leg_times).is_ok();
        let mut x = vec![0.0; layout.dimension()];
        for leg in 0..legs {
            let (a, b) = (fixed[leg].0, fixed[leg + 1].0);
            for j in 0..per_leg {
                let piece = leg * per_leg + j;
                if let Ok(k) = layout.durations[piece] {
                    x[3 * layout.free_points + k] = tau_of(leg_times[leg] / per_leg as f64);
                }
                if j + 1 < per_leg {
                    let k = layout.points[piece].expect("a free point inside a leg");
                    let fraction = (j + 1) as f64 / per_leg as f64;
                    let p = match solved {
                        true => coarse.derivative(leg, fraction * leg_times[leg], 0),
                        false => a + (b - a) * fraction,
                    };
                    x[3 * k..3 * k + 3].copy_from_slice(p.as_slice());
                }
            }
        }
        x
    }

    /// A MINCO for this segment's ends.
    pub(crate) fn minco(&self, layout: &Layout) -> Minco {
        Minco::new(
            layout.pieces(),
            self.start.derivatives(),
            self.ends.0,
            self.end.derivatives(),
            self.ends.1,
        )
    }
}

/// Scratch of one evaluation, allocated once per solve.
pub(crate) struct Workspace {
    pub minco: Minco,
    points: Vec<Vector3<f64>>,
    durations: Vec<f64>,
    grad_c: Vec<[f64; 3]>,
    grad_t: Vec<f64>,
    grad_points: Vec<Vector3<f64>>,
}

impl Workspace {
    pub fn new(segment: &Segment, layout: &Layout) -> Self {
        let minco = segment.minco(layout);
        let n = minco.coefficient_count();
        let m = layout.pieces();
        Self {
            minco,
            points: layout.fixed_points.clone(),
            durations: vec![0.0; m],
            grad_c: vec![[0.0; 3]; n],
            grad_t: vec![0.0; m],
            grad_points: vec![Vector3::zeros(); m - 1],
        }
    }

    /// Decodes `x` and solves MINCO; returns `dT/dτ` per piece (0 for fixed durations).
    pub fn decode(&mut self, layout: &Layout, x: &[f64], slopes: &mut [f64]) -> bool {
        for (i, p) in layout.points.iter().enumerate() {
            if let Some(k) = p {
                self.points[i] = Vector3::new(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
            }
        }
        for (i, d) in layout.durations.iter().enumerate() {
            (self.durations[i], slopes[i]) = match *d {
                Ok(k) => duration_of(x[3 * layout.free_points + k]),
                Err(t) => (t, 0.0),
            };
        }
        self.minco.solve(&self.points, &self.durations).is_ok()
    }
}

/// The integrand at one sample: cost and penalties, with their gradients in `u = (a_T, ω)`,
/// in `v` and in `v̇`.
pub(crate) struct NodeCost {
    pub value: f64,
    pub du: Vector4<f64>,
    pub dv: Vector3<f64>,
    pub da: Vector3<f64>,
}

/// Bounds tightened by [`BOUND_MARGIN`], in the form the penalties use.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limits {
    thrust: [f64; 2],
    omega_sq: f64,
    speed_sq: f64,
    specific_sq: f64,
}

impl Limits {
    pub fn new(b: &Bounds) -> Self {
        let span = b.thrust_accel[1] - b.thrust_accel[0];
        let w = b.angular_velocity_max * (1.0 - BOUND_MARGIN);
        let v = b.speed_max * (1.0 - BOUND_MARGIN);
        let e = b.min_specific_force * (1.0 + BOUND_MARGIN);
        Self {
            thrust: [
                b.thrust_accel[0] + BOUND_MARGIN * span.min(b.thrust_accel[0].abs().max(1.0)),
                b.thrust_accel[1] - BOUND_MARGIN * b.thrust_accel[1].abs().max(1.0),
            ],
            omega_sq: w * w,
            speed_sq: v * v,
            specific_sq: e * e,
        }
    }
}

/// (48a)'s integrand plus the penalties of (48e), (49), (50) at one sample. Violations are
/// relative to the bound so that one smoothing width and one weight suit them all.
pub(crate) fn node_cost(
    u: &Vector4<f64>,
    velocity: &Vector3<f64>,
    specific_force: &Vector3<f64>,
    limits: &Limits,
    weights: &Weights,
) -> NodeCost {
    let omega = Vector3::new(u[1], u[2], u[3]);
    let mut value =
        weights.thrust_accel * u[0] * u[0] + weights.angular_velocity * omega.norm_squared();
    let mut du = Vector4::new(
        2.0 * weights.thrust_accel * u[0],
        2.0 * weights.angular_velocity * omega.x,
        2.0 * weights.angular_velocity * omega.y,
        2.0 * weights.angular_velocity * omega.z,
    );
    let rho = weights.penalty;
    let scale = limits.thrust[1].abs().max(1.0);
    let (hi, dhi) = smoothed_l1((u[0] - limits.thrust[1]) / scale);
    let (lo, dlo) = smoothed_l1((limits.thrust[0] - u[0]) / scale);
    value += rho * (hi + lo);
    du[0] += rho * (dhi - dlo) / scale;
    let (pw, dpw) = smoothed_l1(omega.norm_squared() / limits.omega_sq - 1.0);
    value += rho * pw;
    for k in 0..3 {
        du[k + 1] += rho * dpw * 2.0 * omega[k] / limits.omega_sq;
    }
    let (pv, dpv) = smoothed_l1(velocity.norm_squared() / limits.speed_sq - 1.0);
    let (ps, dps) = smoothed_l1(1.0 - specific_force.norm_squared() / limits.specific_sq);
    value += rho * (pv + ps);
    NodeCost {
        value,
        du,
        dv: velocity * (rho * dpv * 2.0 / limits.speed_sq),
        da: specific_force * (-rho * dps * 2.0 / limits.specific_sq),
    }
}

/// `τ^k` for `k < 11`.
fn powers(tau: f64) -> [f64; 11] {
    let mut p = [1.0; 11];
    for k in 1..11 {
        p[k] = p[k - 1] * tau;
    }
    p
}

/// The objective of the unconstrained problem and its gradient in `x`.
pub(crate) struct Objective<'a> {
    pub segment: &'a Segment,
    pub layout: &'a Layout,
    pub flatness: &'a Flatness,
    pub limits: Limits,
    pub work: Workspace,
    pub slopes: Vec<f64>,
}

impl Objective<'_> {
    /// Cost at `x` with its gradient, or ∞ where MINCO or the flatness transform has no answer
    /// (the line search then steps back).
    pub fn evaluate(&mut self, x: &[f64], grad: &mut [f64]) -> f64 {
        if !self.work.decode(self.layout, x, &mut self.slopes) {
            return f64::INFINITY;
        }
        self.work.grad_c.iter_mut().for_each(|g| *g = [0.0; 3]);
        let rho = self.segment.weights.time;
        for (i, d) in self.layout.durations.iter().enumerate() {
            self.work.grad_t[i] = if d.is_ok() { rho } else { 0.0 };
        }
        let mut cost: f64 = rho * self.work.durations.iter().sum::<f64>();
        match self.integrate() {
            Ok(c) => cost += c,
            Err(_) => return f64::INFINITY,
        }
        let w = &mut self.work;
        w.minco
            .propagate(&w.grad_c, &mut w.grad_t, &mut w.grad_points);
        for (i, p) in self.layout.points.iter().enumerate() {
            if let Some(k) = p {
                grad[3 * k..3 * k + 3].copy_from_slice(w.grad_points[i].as_slice());
            }
        }
        for (i, d) in self.layout.durations.iter().enumerate() {
            if let Ok(k) = d {
                grad[3 * self.layout.free_points + k] = w.grad_t[i] * self.slopes[i];
            }
        }
        if cost.is_finite() {
            cost
        } else {
            f64::INFINITY
        }
    }

    /// `Σ` trapezoid over every piece of the node cost; accumulates `∂/∂c` and the explicit
    /// `∂/∂T` into the workspace.
    fn integrate(&mut self) -> Result<f64, FlatnessError> {
        let segment = self.segment;
        let gravity = self.flatness.params().gravity;
        let mut memory = segment.memory;
        let mut cost = 0.0;
        for i in 0..self.layout.pieces() {
            let k_max = self.layout.samples[i];
            let t = self.work.durations[i];
            let offset = self.work.minco.offset(i);
            let count = self.work.minco.piece(i).len();
            for j in 0..=k_max {
                let tau = t * j as f64 / k_max as f64;
                let end = if j == 0 || j == k_max { 0.5 } else { 1.0 };
                let weight = end * t / k_max as f64;
                let m = &self.work.minco;
                let flat = FlatOutput {
                    position: Vector3::zeros(),
                    velocity: m.derivative(i, tau, 1),
                    acceleration: m.derivative(i, tau, 2),
                    jerk: m.derivative(i, tau, 3),
                    snap: m.derivative(i, tau, 4),
                };
                let (u, du_dp) = self
                    .flatness
                    .input_gradient(&flat, &segment.wind, &mut memory)?;
                let node = node_cost(
                    &u,
                    &flat.velocity,
                    &(flat.acceleration - gravity),
                    &self.limits,
                    &segment.weights,
                );
                cost += weight * node.value;
                let g = chain(&node, &du_dp);
                // d/dT of p⁽ᵈ⁾(jT/K) is p⁽ᵈ⁺¹⁾ · j/K; the weight is ∝ T.
                let along =
                    g[0].dot(&flat.acceleration) + g[1].dot(&flat.jerk) + g[2].dot(&flat.snap);
                self.work.grad_t[i] +=
                    node.value * weight / t + weight * along * (j as f64 / k_max as f64);
                let pw = powers(tau);
                for k in 1..count {
                    let mut row = g[0] * (k as f64 * pw[k - 1]);
                    if k >= 2 {
                        row += g[1] * ((k * (k - 1)) as f64 * pw[k - 2]);
                    }
                    if k >= 3 {
                        row += g[2] * ((k * (k - 1) * (k - 2)) as f64 * pw[k - 3]);
                    }
                    for a in 0..3 {
                        self.work.grad_c[offset + k][a] += weight * row[a];
                    }
                }
            }
        }
        Ok(cost)
    }
}

/// `∂g/∂(v, v̇, v̈)` from `∂g/∂u`, `∂u/∂(v, v̇, v̈)` and the direct terms.
fn chain(node: &NodeCost, du_dp: &SMatrix<f64, 4, 9>) -> [Vector3<f64>; 3] {
    let d = du_dp.transpose() * node.du;
    [
        Vector3::new(d[0], d[1], d[2]) + node.dv,
        Vector3::new(d[3], d[4], d[5]) + node.da,
        Vector3::new(d[6], d[7], d[8]),
    ]
}
