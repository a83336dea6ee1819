//! Tests of the flatness transform (Lu et al. 2023 §4, Algorithm 1) against the plant model:
//! open-loop replay through eq. (1) and (46), coordinated flight, det(N) closed forms
//! (Theorems 3–5), derivatives against finite differences, branch continuity, wind, errors.
//!
//! Trajectories are closed-form (polynomials and circles), so these tests do not depend on the
//! trajectory module beyond its `FlatOutput` type. Run with `--nocapture` to see the numbers.

mod so3;

use so3::log_rel;
use std::f64::consts::PI;

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use vtol_controllers::flatness::{
    Branch, Flatness, FlatnessError, FlatnessParams, Memory, Reference,
};
use vtol_controllers::trajectory::FlatOutput;
use vtol_models::rigid_body::{self, BodyWrench, RigidBodyParams, RigidBodyState};
use vtol_models::tailsitter_aero::TailsitterAero;

const NORTH: Vector3<f64> = Vector3::new(1.0, 0.0, 0.0);
const EAST: Vector3<f64> = Vector3::new(0.0, 1.0, 0.0);
const DOWN: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

fn up() -> Vector3<f64> {
    -DOWN
}

// ---------------------------------------------------------------------------------------------
// Closed-form flat outputs
// ---------------------------------------------------------------------------------------------

/// A flat-output path: a sum of polynomials along fixed directions, plus optionally a circle.
#[derive(Clone, Debug)]
struct Path {
    /// `p(t) = Σ dir · Σ_k c_k t^k`.
    poly: Vec<(Vector3<f64>, Vec<f64>)>,
    circle: Option<Circle>,
}

/// `center + radius (cos φ u + sin φ w)`, `φ = phase + rate t`.
#[derive(Clone, Copy, Debug)]
struct Circle {
    center: Vector3<f64>,
    u: Vector3<f64>,
    w: Vector3<f64>,
    radius: f64,
    rate: f64,
    phase: f64,
}

impl Circle {
    /// Starting at `center + radius u` and moving toward `w`, at `rate` rad/s.
    fn new(center: Vector3<f64>, u: Vector3<f64>, w: Vector3<f64>, radius: f64, rate: f64) -> Self {
        Circle {
            center,
            u,
            w,
            radius,
            rate,
            phase: 0.0,
        }
    }
}

impl Path {
    fn poly(poly: Vec<(Vector3<f64>, Vec<f64>)>) -> Self {
        Path { poly, circle: None }
    }

    fn eval(&self, t: f64) -> FlatOutput {
        let mut d = [Vector3::zeros(); 5];
        for (dir, c) in &self.poly {
            for (k, ck) in c.iter().enumerate() {
                // d^n/dt^n of t^k.
                let mut coef = *ck;
                for (n, dn) in d.iter_mut().enumerate() {
                    if n > k {
                        break;
                    }
                    *dn += dir * (coef * t.powi((k - n) as i32));
                    coef *= (k - n) as f64;
                }
            }
        }
        if let Some(c) = self.circle {
            let phi = c.phase + c.rate * t;
            d[0] += c.center;
            for (n, dn) in d.iter_mut().enumerate() {
                let a = phi + n as f64 * 0.5 * PI;
                *dn += (c.u * a.cos() + c.w * a.sin()) * (c.radius * c.rate.powi(n as i32));
            }
        }
        FlatOutput {
            position: d[0],
            velocity: d[1],
            acceleration: d[2],
            jerk: d[3],
            snap: d[4],
        }
    }
}

/// Velocity `V σ(t/T)` along `dir` with the quintic smoothstep σ = 10τ³ − 15τ⁴ + 6τ⁵:
/// from hover (v = v̇ = v̈ = 0) to `V` at `T`; position `V T (2.5τ⁴ − 3τ⁵ + τ⁶)`.
fn smooth_transition(dir: Vector3<f64>, speed: f64, duration: f64) -> Path {
    let t = duration;
    Path::poly(vec![(
        dir,
        vec![
            0.0,
            0.0,
            0.0,
            0.0,
            2.5 * speed / t.powi(3),
            -3.0 * speed / t.powi(4),
            speed / t.powi(5),
        ],
    )])
}

struct Case {
    name: &'static str,
    path: Path,
    memory: Memory,
    /// Replay window `[t0, t0 + duration]`.
    t0: f64,
    duration: f64,
}

/// Horizontal heading 35° east of north: keeps every vector component non-trivial.
fn heading() -> Vector3<f64> {
    let a = 35f64.to_radians();
    Vector3::new(a.cos(), a.sin(), 0.0)
}

/// Right wing `y_b = z_b × x_b` of level flight along `dir` (z_b down).
fn right_of(dir: Vector3<f64>) -> Vector3<f64> {
    DOWN.cross(&dir)
}

/// The replay cases. The transitions from hover cross `‖v_a‖ = v_min` with the aerodynamics
/// that (35) neglects; they are replayed from the first regular instant (see
/// `replay_across_v_min_is_bounded` for the replay through the switch).
fn cases() -> Vec<Case> {
    let d = heading();
    let level_memory = Memory::new(right_of(d), DOWN, 0.2);
    vec![
        Case {
            name: "hover",
            path: Path::poly(vec![]),
            memory: Memory::hover(d),
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "vertical climb",
            path: Path::poly(vec![(up(), vec![0.0, 1.0, 0.5, 0.05])]),
            memory: Memory::new(right_of(d), d, 0.0),
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "vertical descent",
            path: Path::poly(vec![(DOWN, vec![0.0, 1.0, 0.25, 0.05])]),
            memory: Memory::new(right_of(d), d, PI),
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "climb from hover",
            path: Path::poly(vec![(up(), vec![0.0, 0.0, 0.0, 0.5])]),
            memory: Memory::hover(d),
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "transition hover to 18 m/s",
            path: smooth_transition(d, 18.0, 2.5),
            memory: Memory::hover(d),
            t0: 0.4,
            duration: 2.0,
        },
        Case {
            name: "inverted transition to 15 m/s",
            path: smooth_transition(d, 15.0, 2.5),
            memory: Memory::hover(-d),
            t0: 0.45,
            duration: 2.0,
        },
        Case {
            name: "climb into transition",
            path: Path::poly(vec![(up(), vec![0.0, 3.0]), (d, vec![0.0, 0.0, 0.0, 0.5])]),
            memory: Memory::new(right_of(d), d, 0.0),
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "banked turn 15 m/s r 30 m",
            path: Path {
                poly: vec![],
                circle: Some(Circle::new(30.0 * right_of(d), -right_of(d), d, 30.0, 0.5)),
            },
            memory: level_memory,
            t0: 0.0,
            duration: 2.0,
        },
        Case {
            name: "full loop 12 m/s r 6 m",
            path: Path {
                poly: vec![],
                circle: Some(Circle::new(6.0 * up(), DOWN, d, 6.0, 2.0)),
            },
            memory: level_memory,
            t0: 0.0,
            duration: PI,
        },
    ]
}

fn flatness() -> Flatness {
    Flatness::honghu()
}

/// Memory after running the transform at 1 ms from 0 up to (not including) `t0`.
fn memory_at(f: &Flatness, path: &Path, memory: Memory, wind: &Vector3<f64>, t0: f64) -> Memory {
    let mut m = memory;
    let n = (t0 / 1e-3).round() as usize;
    for k in 0..n {
        f.transform(&path.eval(k as f64 * 1e-3), wind, &mut m)
            .unwrap_or_else(|e| panic!("t = {}: {e}", k as f64 * 1e-3));
    }
    m
}

/// References at `t0 + k·dt`, k = 0..=n, memory carried in order from `memory` at `t0`.
fn run(
    f: &Flatness,
    path: &Path,
    memory: Memory,
    wind: &Vector3<f64>,
    t0: f64,
    dt: f64,
    n: usize,
) -> Vec<Reference> {
    let mut m = memory;
    (0..=n)
        .map(|k| {
            let t = t0 + k as f64 * dt;
            f.transform(&path.eval(t), wind, &mut m)
                .unwrap_or_else(|e| panic!("t = {t}: {e}"))
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Replay through the plant
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Default)]
struct ReplayStats {
    position_max: f64,
    attitude_max: f64,
    /// max |β| and |v_a,y^B| over steps whose reference is in [regular, low, γ, blend].
    beta_max: [f64; 4],
    vay_max: [f64; 4],
    /// max |β| over all steps.
    beta_any: f64,
}

fn branch_index(b: Branch) -> usize {
    match b {
        Branch::Regular => 0,
        Branch::LowAirspeed => 1,
        Branch::GammaSingular => 2,
        Branch::Blend => 3,
    }
}

fn rigid(f: &Flatness) -> RigidBodyParams {
    let p = f.params();
    RigidBodyParams {
        mass: p.mass,
        inertia: p.inertia,
        gravity: p.gravity,
    }
}

fn wrench(
    aero: &TailsitterAero,
    mass: f64,
    x: &[f64; 13],
    r: &Reference,
    wind: &Vector3<f64>,
) -> BodyWrench {
    let st = RigidBodyState::from_array(x);
    let out = aero.evaluate(&st.velocity, &st.attitude, &st.angular_velocity, wind);
    BodyWrench {
        thrust: mass * r.thrust_accel,
        torque: r.torque,
        aero_force: out.force_body,
        aero_moment: out.moment_body,
    }
}

fn axpy<const N: usize>(x: &[f64; N], a: f64, k: &[f64; N]) -> [f64; N] {
    let mut o = *x;
    for i in 0..N {
        o[i] += a * k[i];
    }
    o
}

/// Classic RK4 with the stage index (0: t, 1: t + h/2, 2: t + h) handed to `f`.
fn rk4<const N: usize>(
    x: &[f64; N],
    h: f64,
    mut f: impl FnMut(usize, &[f64; N]) -> [f64; N],
) -> [f64; N] {
    let k1 = f(0, x);
    let k2 = f(1, &axpy(x, 0.5 * h, &k1));
    let k3 = f(1, &axpy(x, 0.5 * h, &k2));
    let k4 = f(2, &axpy(x, h, &k3));
    let mut o = *x;
    for i in 0..N {
        o[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    o
}

#[derive(Clone, Copy, PartialEq)]
enum Model {
    /// Eq. (1): thrust m·a_T and τ from the transform; f_a, M_a from the plant.
    Full,
    /// Eq. (46): a_T and ω as inputs; f_a from the plant.
    Kinematic,
}

/// Integrates eq. (1) or (46) by RK4 at 0.1 ms with the transform's inputs at each stage time,
/// f_a and M_a from `TailsitterAero::evaluate` on the integrated state with the true `wind`,
/// from the transform's state at `t0`; compares with the flat output.
#[allow(clippy::too_many_arguments)]
fn replay(
    f: &Flatness,
    path: &Path,
    memory: Memory,
    t0: f64,
    duration: f64,
    wind_bar: &Vector3<f64>,
    wind: &Vector3<f64>,
    model: Model,
) -> ReplayStats {
    let h = 1e-4;
    let steps = (duration / h).round() as usize;
    let memory = memory_at(f, path, memory, wind_bar, t0);
    let refs = run(f, path, memory, wind_bar, t0, 0.5 * h, 2 * steps);
    let aero = f.aero();
    let rb = rigid(f);
    let m = rb.mass;
    let r0 = &refs[0];
    let mut x = RigidBodyState {
        position: r0.position,
        velocity: r0.velocity,
        attitude: r0.attitude,
        angular_velocity: r0.angular_velocity,
    }
    .to_array();
    let mut stats = ReplayStats::default();
    for i in 0..steps {
        let stage = |s: usize| &refs[2 * i + s];
        match model {
            Model::Kinematic => {
                let mut y = [0.0; 10];
                y.copy_from_slice(&x[..10]);
                let y1 = rk4(&y, h, |s, y| {
                    let r = stage(s);
                    let v = Vector3::new(y[3], y[4], y[5]);
                    let qr = Quaternion::new(y[6], y[7], y[8], y[9]);
                    let q = UnitQuaternion::from_quaternion(qr);
                    let fa = aero.evaluate(&v, &q, &r.angular_velocity, wind).force_body;
                    let vdot = rb.gravity + q * (Vector3::x() * r.thrust_accel + fa / m);
                    let qdot = qr * Quaternion::from_imag(r.angular_velocity) * 0.5;
                    [
                        y[3], y[4], y[5], vdot.x, vdot.y, vdot.z, qdot.w, qdot.i, qdot.j, qdot.k,
                    ]
                });
                let qn = Quaternion::new(y1[6], y1[7], y1[8], y1[9]).normalize();
                x[..6].copy_from_slice(&y1[..6]);
                x[6..10].copy_from_slice(&[qn.w, qn.i, qn.j, qn.k]);
                let w = stage(2).angular_velocity;
                x[10..13].copy_from_slice(&[w.x, w.y, w.z]);
            }
            Model::Full => {
                x = rk4(&x, h, |s, xs| {
                    rigid_body::derivatives(&rb, xs, &wrench(aero, m, xs, stage(s), wind))
                });
                x = RigidBodyState::from_array(&x).to_array();
            }
        }
        let r = stage(2);
        let st = RigidBodyState::from_array(&x);
        stats.position_max = stats.position_max.max((st.position - r.position).norm());
        stats.attitude_max = stats.attitude_max.max(st.attitude.angle_to(&r.attitude));
        let air = aero
            .evaluate(&st.velocity, &st.attitude, &st.angular_velocity, wind)
            .air;
        let b = branch_index(r.branch);
        if air.airspeed > 0.0 {
            stats.beta_max[b] = stats.beta_max[b].max(air.sideslip.abs());
            stats.vay_max[b] = stats.vay_max[b].max(air.airspeed_body.y.abs());
            stats.beta_any = stats.beta_any.max(air.sideslip.abs());
        }
    }
    stats
}

fn branches(refs: &[Reference]) -> [bool; 4] {
    let mut seen = [false; 4];
    for r in refs {
        seen[branch_index(r.branch)] = true;
    }
    seen
}

/// Eq. (1) and (46) replays reproduce p(t) to 1 mm over the window, every branch is
/// exercised, and the flight is coordinated (β, v_a,y^B ≤ 1e-6) in the regular branch and in
/// the γ branch of these paths (each singular phase stays in the plane of `z_b^fix`, so
/// (36) gives `y_b ⊥ v_a`). In the low-airspeed branch β is reported, not bounded (the
/// airspeed there is 0 or along x_b for these paths).
#[test]
fn replay_through_plant_reproduces_position() {
    let f = flatness();
    let zero = Vector3::zeros();
    let mut all = [false; 4];
    for case in cases() {
        let memory = memory_at(&f, &case.path, case.memory, &zero, case.t0);
        let refs = run(&f, &case.path, memory, &zero, case.t0, 0.01, 200);
        let seen = branches(&refs);
        for (a, s) in all.iter_mut().zip(seen) {
            *a |= s;
        }
        let (p, m0, t0, d) = (&case.path, case.memory, case.t0, case.duration);
        let full = replay(&f, p, m0, t0, d, &zero, &zero, Model::Full);
        let kin = replay(&f, p, m0, t0, d, &zero, &zero, Model::Kinematic);
        println!(
            "{:30} [reg low γ blend] {:?} t0 {t0}: eq.(1) |Δp| {:.2e} m |ΔR| {:.1e} rad \
             β {:.1e}/{:.1e}/{:.1e}/{:.1e} rad |v_a,y| {:.1e}/{:.1e}/{:.1e}/{:.1e} m/s; \
             eq.(46) |Δp| {:.2e} m",
            case.name,
            seen,
            full.position_max,
            full.attitude_max,
            full.beta_max[0],
            full.beta_max[1],
            full.beta_max[2],
            full.beta_max[3],
            full.vay_max[0],
            full.vay_max[1],
            full.vay_max[2],
            full.vay_max[3],
            kin.position_max
        );
        assert!(
            full.position_max <= 1e-3,
            "{}: eq. (1) replay |Δp| = {} m",
            case.name,
            full.position_max
        );
        assert!(
            kin.position_max <= 1e-3,
            "{}: eq. (46) replay |Δp| = {} m",
            case.name,
            kin.position_max
        );
        for b in [0, 2] {
            assert!(
                full.beta_max[b] <= 1e-6 && full.vay_max[b] <= 1e-6,
                "{}: branch {b}: β = {}, v_a,y = {}",
                case.name,
                full.beta_max[b],
                full.vay_max[b]
            );
        }
    }
    assert_eq!(
        all, [true; 4],
        "every branch and the blend band are exercised"
    );
}

/// The first instant (1 ms grid) at which the branch changes from `from`: (index, refs).
fn switch(
    f: &Flatness,
    path: &Path,
    memory: Memory,
    duration: f64,
    from: Branch,
) -> (usize, Vec<Reference>) {
    let dt = 1e-3;
    let refs = run(
        f,
        path,
        memory,
        &Vector3::zeros(),
        0.0,
        dt,
        (duration / dt) as usize,
    );
    let k = refs
        .windows(2)
        .position(|w| w[0].branch == from && w[1].branch != from)
        .expect("the branch switches");
    (k, refs)
}

/// Angle of `R_aᵀ R_b`, rad.
fn rotation_angle(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    log_rel(a, b).norm()
}

/// Largest ‖c(α)‖ = √(c_x² + c_z²) over the envelope.
fn c_max(f: &Flatness) -> f64 {
    (0..=3600)
        .map(|k| {
            let l = f
                .aero()
                .table
                .longitudinal(-PI + 2.0 * PI * k as f64 / 3600.0);
            l.c_x.hypot(l.c_z)
        })
        .fold(0.0, f64::max)
}

/// Bounds at the `‖v_a‖ = v_min` switch out of the low-airspeed branch (departure in the plane
/// of `z_b^fix`, so `y_b` is the same on both sides). (35) puts `x_b` on `v̇ − g`; (24a) tilts
/// it by `δ = γ − α` with `sin δ = −c_z(α)/h` (22), so
/// `|ΔR| ≤ asin(c_max ρ v_min² S / (2 m ‖v̇ − g‖)) + ‖ω‖ Δt`, which for Hong Hu at 0.5 m/s
/// and ‖v̇ − g‖ ≈ g is 1.4 mrad (0.08°), whatever the envelope point. ω changes by
/// `|δ̇| ≤ [|∂c_z/∂α| |α̇| + |c_z| |ḣ|/h] / (h cos δ)` with `|α̇| ≤ ‖v̇‖/V + ‖v̈‖/‖v̇ − g‖`,
/// `|ḣ|/h ≤ ‖v̈‖/‖v̇ − g‖ + 2‖v̇‖/V` at V = v_min, plus `‖ω̇‖ Δt`.
fn v_min_bounds(
    f: &Flatness,
    before: &Reference,
    after: &Reference,
    flat: &FlatOutput,
) -> (f64, f64) {
    let p = f.params();
    let a = &f.aero().params;
    let s = flat.acceleration - p.gravity;
    let sn = s.norm();
    let dt = 1e-3;
    let h = 2.0 * p.mass * sn / (a.air_density * p.v_min * p.v_min * a.wing_area);
    let tilt = (c_max(f) / h).asin();
    let r_bound = tilt
        + before
            .angular_velocity
            .norm()
            .max(after.angular_velocity.norm())
            * dt;
    assert!(tilt < 2e-3, "tilt bound {tilt} rad");
    let l = f.aero().table.longitudinal(after.angle_of_attack);
    let v = p.v_min;
    let (an, jn) = (flat.acceleration.norm(), flat.jerk.norm());
    let alpha_dot = an / v + jn / sn;
    let h_rate = jn / sn + 2.0 * an / v;
    let w_bound = (l.dc_z.abs() * alpha_dot + l.c_z.abs() * h_rate) / (h * tilt.cos())
        + before
            .angular_acceleration
            .norm()
            .max(after.angular_acceleration.norm())
            * dt;
    (r_bound, w_bound)
}

/// Across `‖v_a‖ = v_min` and `γ = γ_min` the reference is continuous up to the bounds derived
/// in [`v_min_bounds`] (v_min) and up to the ordinary 1 ms change `‖ω‖Δt`, `‖ω̇‖Δt` (γ_min:
/// with `z_b^fix = z_b` of the last regular step, or the held one on a planar path, (17) and
/// (36) give the same `y_b`, and α solves the same (22)).
#[test]
fn branch_switches_are_continuous() {
    let f = flatness();
    let d = heading();
    let dt = 1e-3;
    let v_min_cases = [
        (
            "transition",
            smooth_transition(d, 18.0, 2.5),
            Memory::hover(d),
        ),
        (
            "inverted transition",
            smooth_transition(d, 15.0, 2.5),
            Memory::hover(-d),
        ),
        (
            "climb from hover",
            Path::poly(vec![(up(), vec![0.0, 0.0, 0.0, 0.5])]),
            Memory::hover(d),
        ),
    ];
    for (name, path, memory) in v_min_cases {
        let (k, refs) = switch(&f, &path, memory, 2.0, Branch::LowAirspeed);
        let (a, b) = (&refs[k], &refs[k + 1]);
        let flat = path.eval((k + 1) as f64 * dt);
        let jump_r = rotation_angle(&a.rotation, &b.rotation);
        let jump_w = (b.angular_velocity - a.angular_velocity).norm();
        let (r_bound, w_bound) = v_min_bounds(&f, a, b, &flat);
        // The ordinary step next to the switch, for scale.
        let next_r = rotation_angle(&refs[k + 1].rotation, &refs[k + 2].rotation);
        println!(
            "{name:22} v_min switch {:?}→{:?} at t = {:.3} s: |ΔR| {:.2e} rad (bound {:.2e}, \
             next step {:.2e}), |Δω| {:.2e} rad/s (bound {:.2e}), Δα {:.2e} rad",
            a.branch,
            b.branch,
            (k + 1) as f64 * dt,
            jump_r,
            r_bound,
            next_r,
            jump_w,
            w_bound,
            (b.angle_of_attack - a.angle_of_attack).abs()
        );
        assert!(jump_r <= r_bound, "{name}: |ΔR| = {jump_r} > {r_bound}");
        assert!(jump_w <= w_bound, "{name}: |Δω| = {jump_w} > {w_bound}");
        assert!(w_bound < 0.05, "{name}: ω bound {w_bound}");
    }
    // γ = γ_min: climb into a transition (γ branch → regular).
    let path = Path::poly(vec![(up(), vec![0.0, 3.0]), (d, vec![0.0, 0.0, 0.0, 0.5])]);
    let (k, refs) = switch(
        &f,
        &path,
        Memory::new(right_of(d), d, 0.0),
        2.0,
        Branch::GammaSingular,
    );
    let (a, b) = (&refs[k], &refs[k + 1]);
    let jump_r = rotation_angle(&a.rotation, &b.rotation);
    let jump_w = (b.angular_velocity - a.angular_velocity).norm();
    let r_bound = 1.01 * a.angular_velocity.norm().max(b.angular_velocity.norm()) * dt + 1e-12;
    let w_bound = 1.01
        * a.angular_acceleration
            .norm()
            .max(b.angular_acceleration.norm())
        * dt
        + 1e-9;
    println!(
        "γ_min switch {:?}→{:?} at t = {:.3} s (γ {:.2}° → {:.2}°): |ΔR| {:.2e} rad (bound \
         {:.2e}), |Δω| {:.2e} rad/s (bound {:.2e})",
        a.branch,
        b.branch,
        (k + 1) as f64 * dt,
        a.flight_path_angle.to_degrees(),
        b.flight_path_angle.to_degrees(),
        jump_r,
        r_bound,
        jump_w,
        w_bound
    );
    assert!(jump_r <= r_bound, "γ_min: |ΔR| = {jump_r} > {r_bound}");
    assert!(jump_w <= w_bound, "γ_min: |Δω| = {jump_w} > {w_bound}");
}

/// Through the v_min switch the replay error is what the attitude and rate steps there
/// explain: kinematic (46) `|Δp| ≲ a_T (|ΔR| τ²/2 + |Δω| τ³/6)` over the τ after the switch,
/// plus the drag that (35) neglects below v_min. Checked with a factor 1.5 on that estimate.
#[test]
fn replay_across_v_min_is_bounded() {
    let f = flatness();
    let zero = Vector3::zeros();
    let d = heading();
    let path = smooth_transition(d, 18.0, 2.5);
    let memory = Memory::hover(d);
    let (k, refs) = switch(&f, &path, memory, 2.0, Branch::LowAirspeed);
    let t_switch = (k + 1) as f64 * 1e-3;
    let (a, b) = (&refs[k], &refs[k + 1]);
    let jump_r = rotation_angle(&a.rotation, &b.rotation);
    let jump_w = (b.angular_velocity - a.angular_velocity).norm();
    let duration = 2.0;
    let tau = duration - t_switch;
    let a_t = refs.iter().map(|r| r.thrust_accel).fold(0.0, f64::max);
    let estimate_kin = a_t * jump_r * tau * tau / 2.0;
    let estimate_full = estimate_kin + a_t * jump_w * tau.powi(3) / 6.0;
    // Up to the switch: the low branch alone.
    let before = replay(
        &f,
        &path,
        memory,
        0.0,
        t_switch - 1e-3,
        &zero,
        &zero,
        Model::Full,
    );
    let kin = replay(
        &f,
        &path,
        memory,
        0.0,
        duration,
        &zero,
        &zero,
        Model::Kinematic,
    );
    let full = replay(&f, &path, memory, 0.0, duration, &zero, &zero, Model::Full);
    println!(
        "transition replayed from hover through v_min (switch at {t_switch:.3} s): low branch \
         alone |Δp| {:.2e} m; eq.(46) |Δp| {:.2e} m (estimate {:.2e}); eq.(1) |Δp| {:.2e} m \
         (estimate {:.2e})",
        before.position_max, kin.position_max, estimate_kin, full.position_max, estimate_full
    );
    assert!(before.position_max <= 1e-3, "{}", before.position_max);
    assert!(
        kin.position_max <= 1.5 * estimate_kin + 1e-3,
        "{}",
        kin.position_max
    );
    assert!(
        full.position_max <= 1.5 * estimate_full + 1e-3,
        "{}",
        full.position_max
    );
}

// ---------------------------------------------------------------------------------------------
// det(N): Theorems 3–5
// ---------------------------------------------------------------------------------------------

/// det(N) against (33), (40), (42)–(43). (33) is written with ‖v_a × (v̇ − g)‖; Appendix D's
/// own (85) gives `−ψ₃₂ V ‖v̇ − g‖ sin γ`, which is the signed form: for γ < 0 (inverted, r = −1
/// in (16)) the sign of (33) flips. Checked with sin γ, and |det| against (33) literally.
#[test]
fn det_n_matches_closed_forms() {
    let f = flatness();
    let p = f.params();
    let a = &f.aero().params;
    let zero = Vector3::zeros();
    let mut counted = [0usize; 4];
    let mut negative_gamma = 0;
    for case in cases() {
        let mut m = case.memory;
        for k in 0..=200 {
            let t = k as f64 * 0.01;
            let flat = case.path.eval(t);
            let z_fix = m.z_b_fix;
            let r = f.transform(&flat, &zero, &mut m).unwrap();
            let s = flat.acceleration - p.gravity;
            let sn = s.norm();
            let v = r.airspeed;
            let q = a.air_density * a.wing_area * v * v / (2.0 * p.mass);
            let (al, ga) = (r.angle_of_attack, r.flight_path_angle);
            let l = f.aero().table.longitudinal(al);
            let h = if v > 0.0 { sn / q } else { 0.0 };
            let df = -h * (ga - al).cos() + l.dc_z;
            let k_fix = z_fix.cross(&s).norm();
            let expected = match r.branch {
                Branch::Regular => {
                    let literal = q * df * flat.velocity.cross(&s).norm();
                    assert!(
                        (r.det_n.abs() - literal.abs()).abs() <= 1e-9 * literal.abs(),
                        "{} t {t}: |det N| {} vs |(33)| {literal}",
                        case.name,
                        r.det_n
                    );
                    if ga < 0.0 {
                        negative_gamma += 1;
                    }
                    -q * df * v * sn * ga.sin()
                }
                // (40) where (35) neglects f_a; above the cutoff the low branch keeps f_a in
                // the (41) form, whose determinant is (42).
                Branch::LowAirspeed if r.aero_force == Vector3::zeros() => {
                    -r.thrust_accel.powi(2) * k_fix
                }
                // The band has no closed form in the paper; its N is checked through ω
                // against finite differences instead.
                Branch::Blend => continue,
                Branch::LowAirspeed | Branch::GammaSingular => {
                    let psi23 = sn * (ga - al).cos() - q * l.dc_y_dbeta * al.cos();
                    q * df * k_fix * psi23
                }
            };
            counted[branch_index(r.branch)] += 1;
            assert!(
                (r.det_n - expected).abs() <= 1e-9 * expected.abs().max(1e-12),
                "{} t {t} {:?}: det N {} vs closed form {expected}",
                case.name,
                r.branch,
                r.det_n
            );
        }
    }
    println!("det(N) checked at {counted:?} [regular, low, γ] points, {negative_gamma} with γ < 0");
    assert!(counted[..3].iter().all(|&c| c > 50) && negative_gamma > 50);
}

// ---------------------------------------------------------------------------------------------
// Derivatives against finite differences
// ---------------------------------------------------------------------------------------------

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn close3(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64) -> bool {
    (a - b).norm() <= tol * (1.0 + b.norm())
}

/// ω (29), ȧ_T, ω̇ and ä_T (31), Ṅ and ḣ (dual numbers) match central differences in time
/// (ω from `Log(R(t)ᵀR(t ± δ))`), δ = 2e-5 s, wherever t ± δ stay in one branch.
#[test]
fn rates_match_finite_differences() {
    let f = flatness();
    let zero = Vector3::zeros();
    // 2e-5: across the γ band (5° wide) N changes fast enough that 1e-4 leaves an O(δ²) error
    // of 1e-5 in the central difference of Ṅ.
    let delta = 2e-5;
    let mut checked = [0usize; 4];
    for case in cases() {
        for k in 1..=9 {
            let t = case.t0 + 0.2 * k as f64;
            let m = memory_at(&f, &case.path, case.memory, &zero, t);
            let eval = |t: f64| {
                let mut mm = m;
                f.transform(&case.path.eval(t), &zero, &mut mm).unwrap()
            };
            let (r0, rp, rm) = (eval(t), eval(t + delta), eval(t - delta));
            if rp.branch != r0.branch || rm.branch != r0.branch {
                continue;
            }
            checked[branch_index(r0.branch)] += 1;
            let w_fd = (log_rel(&r0.rotation, &rp.rotation) - log_rel(&r0.rotation, &rm.rotation))
                / (2.0 * delta);
            let at_fd = (rp.thrust_accel - rm.thrust_accel) / (2.0 * delta);
            let wd_fd = (rp.angular_velocity - rm.angular_velocity) / (2.0 * delta);
            let atd_fd = (rp.thrust_accel_rate - rm.thrust_accel_rate) / (2.0 * delta);
            let ctx = format!("{} t {t:.2} {:?}", case.name, r0.branch);
            assert!(
                close3(&r0.angular_velocity, &w_fd, 1e-6),
                "{ctx}: ω {} vs FD {}",
                r0.angular_velocity,
                w_fd
            );
            assert!(
                close(r0.thrust_accel_rate, at_fd, 1e-6),
                "{ctx}: ȧ_T {} vs FD {at_fd}",
                r0.thrust_accel_rate
            );
            assert!(
                close3(&r0.angular_acceleration, &wd_fd, 1e-6),
                "{ctx}: ω̇ {} vs FD {}",
                r0.angular_acceleration,
                wd_fd
            );
            assert!(
                close(r0.thrust_accel_second_derivative, atd_fd, 1e-6),
                "{ctx}: ä_T {} vs FD {atd_fd}",
                r0.thrust_accel_second_derivative
            );
            let ls = |t: f64| f.linear_system(&case.path.eval(t), &zero, &m).unwrap();
            let (l0, lp, lm) = (ls(t), ls(t + delta), ls(t - delta));
            let n_fd = (lp.n - lm.n) / (2.0 * delta);
            let h_fd = (lp.h - lm.h) / (2.0 * delta);
            assert!(
                (l0.n_dot - n_fd).norm() <= 1e-6 * (1.0 + n_fd.norm()),
                "{ctx}: Ṅ {} vs FD {}",
                l0.n_dot,
                n_fd
            );
            assert!(
                (l0.h_dot - h_fd).norm() <= 1e-6 * (1.0 + h_fd.norm()),
                "{ctx}: ḣ {} vs FD {}",
                l0.h_dot,
                h_fd
            );
        }
    }
    println!("rates checked at {checked:?} [regular, low, γ, blend] points");
    assert!(checked[..3].iter().all(|&c| c >= 3), "{checked:?}");
}

/// `∂u/∂(p⁽¹⁾, p⁽²⁾, p⁽³⁾)` from one `DualSVec64<9>` pass matches central differences, and u
/// equals the transform's (a_T, ω).
#[test]
fn input_gradient_matches_finite_differences() {
    let f = flatness();
    let zero = Vector3::zeros();
    let mut checked = [0usize; 4];
    for case in cases() {
        for k in 1..=4 {
            let t = case.t0 + 0.45 * k as f64;
            let m = memory_at(&f, &case.path, case.memory, &zero, t);
            let flat = case.path.eval(t);
            let (u, grad) = f.input_gradient(&flat, &zero, &mut m.clone()).unwrap();
            let r = f.transform(&flat, &zero, &mut m.clone()).unwrap();
            assert!((u[0] - r.thrust_accel).abs() <= 1e-12 * (1.0 + r.thrust_accel));
            assert!(
                (u.fixed_rows::<3>(1) - r.angular_velocity).norm()
                    <= 1e-10 * (1.0 + r.angular_velocity.norm())
            );
            let mut ok = true;
            let mut fd = nalgebra::SMatrix::<f64, 4, 9>::zeros();
            for i in 0..9 {
                let eps = 1e-6;
                let perturbed = |sgn: f64| {
                    let mut p = flat;
                    let target = match i / 3 {
                        0 => &mut p.velocity,
                        1 => &mut p.acceleration,
                        _ => &mut p.jerk,
                    };
                    target[i % 3] += sgn * eps;
                    p
                };
                let up_ = f.input_gradient(&perturbed(1.0), &zero, &mut m.clone());
                let dn_ = f.input_gradient(&perturbed(-1.0), &zero, &mut m.clone());
                match (up_, dn_) {
                    (Ok((a, _)), Ok((b, _))) => fd.set_column(i, &((a - b) / (2.0 * eps))),
                    _ => ok = false,
                }
            }
            if !ok {
                continue;
            }
            checked[branch_index(r.branch)] += 1;
            assert!(
                (grad - fd).norm() <= 1e-5 * (1.0 + fd.norm()),
                "{} t {t:.2} {:?}: ∂u/∂P {grad} vs FD {fd}",
                case.name,
                r.branch
            );
        }
    }
    println!("gradients checked at {checked:?} [regular, low, γ, blend] points");
    assert!(checked[..3].iter().all(|&c| c >= 2), "{checked:?}");
}

/// The generic core in plain f64 reproduces the transform (N⁻¹h by LU in T).
#[test]
fn generic_core_in_f64_matches_transform() {
    let f = flatness();
    let zero = Vector3::zeros();
    for case in cases() {
        let t = case.t0 + 1.0;
        let m = memory_at(&f, &case.path, case.memory, &zero, t);
        let flat = case.path.eval(t);
        let plan = f.plan(&flat, &zero, &m).unwrap();
        let core = f.core::<f64>(&flat.velocity, &flat.acceleration, &flat.jerk, &zero, &plan);
        let b = core.solve().unwrap();
        let r = f.transform(&flat, &zero, &mut m.clone()).unwrap();
        assert!((core.rotation - r.rotation).norm() < 1e-12, "{}", case.name);
        assert!((b[0] - r.thrust_accel_rate).abs() < 1e-9 * (1.0 + b[0].abs()));
        assert!(
            (b.fixed_rows::<3>(1) - r.angular_velocity).norm()
                < 1e-9 * (1.0 + r.angular_velocity.norm())
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Physics checks, wind, inverted flight, errors
// ---------------------------------------------------------------------------------------------

/// At the end of the transitions (v̇ = 0, 18 / 15 m/s level) the reference is the level trim:
/// α = 12.96° at 18 m/s, z_b down; inverted with z_fix reversed: α < 0, z_b up.
#[test]
fn transitions_end_in_level_trim_normal_and_inverted() {
    let f = flatness();
    let zero = Vector3::zeros();
    let d = heading();
    let run_to_end = |speed: f64, memory: Memory| {
        let path = smooth_transition(d, speed, 2.5);
        let refs = run(&f, &path, memory, &zero, 0.0, 1e-3, 2500);
        *refs.last().unwrap()
    };
    let normal = run_to_end(18.0, Memory::hover(d));
    assert_eq!(normal.branch, Branch::Regular);
    assert!(
        (normal.angle_of_attack.to_degrees() - 12.96).abs() < 0.01,
        "{}",
        normal.angle_of_attack.to_degrees()
    );
    assert!(normal.rotation.column(2).dot(&DOWN) > 0.97);
    let inverted = run_to_end(15.0, Memory::hover(-d));
    assert!(inverted.angle_of_attack < 0.0);
    assert!(inverted.rotation.column(2).dot(&up()) > 0.9);
    assert!(inverted.flight_path_angle < 0.0);
    let trim = vtol_models::trim::inverted_level_flight(
        f.aero(),
        f.params().mass,
        &f.params().gravity,
        15.0,
        0.0,
    )
    .unwrap();
    assert!((inverted.angle_of_attack - trim.angle_of_attack).abs() < 1e-6);
}

/// With `w̄ = w` in a constant 3 m/s crosswind the replay through the plant (with that wind)
/// stays coordinated (β ≤ 1e-6, position ≤ 1 mm); with `w̄ = 0` the plant sees β ≈ 9°.
#[test]
fn wind_compensation_keeps_sideslip_zero() {
    let f = flatness();
    let d = heading();
    let wind = Vector3::new(0.0, 3.0, 0.0);
    let zero = Vector3::zeros();
    let cases = [
        (
            "level 18 m/s",
            Path::poly(vec![(d, vec![0.0, 18.0])]),
            Memory::new(right_of(d), DOWN, 0.2),
        ),
        (
            "banked turn",
            Path {
                poly: vec![],
                circle: Some(Circle::new(30.0 * right_of(d), -right_of(d), d, 30.0, 0.5)),
            },
            Memory::new(right_of(d), DOWN, 0.2),
        ),
        (
            "hover in wind",
            Path::poly(vec![]),
            Memory::new(right_of(d), d, 1.3),
        ),
    ];
    for (name, path, memory) in cases {
        let with = replay(&f, &path, memory, 0.0, 2.0, &wind, &wind, Model::Full);
        let without = replay(&f, &path, memory, 0.0, 2.0, &zero, &wind, Model::Full);
        println!(
            "{name:14} w̄ = w: β max {:.1e} rad |Δp| {:.1e} m; w̄ = 0: β max {:.3} rad",
            with.beta_any, with.position_max, without.beta_any
        );
        assert!(with.beta_any <= 1e-6, "{name}: β = {}", with.beta_any);
        assert!(
            with.position_max <= 1e-3,
            "{name}: |Δp| = {}",
            with.position_max
        );
        assert!(without.beta_any > 0.05, "{name}: β = {}", without.beta_any);
    }
}

#[test]
fn free_fall_and_non_finite_inputs_are_errors() {
    let f = flatness();
    let g = f.params().gravity;
    let zero = Vector3::zeros();
    for velocity in [
        Vector3::zeros(),
        Vector3::new(0.3, 0.0, 0.0),
        12.0 * heading(),
    ] {
        let flat = FlatOutput {
            position: zero,
            velocity,
            acceleration: g,
            jerk: Vector3::new(0.1, 0.2, 0.3),
            snap: zero,
        };
        let mut m = Memory::hover(NORTH);
        let before = m;
        let e = f.transform(&flat, &zero, &mut m).unwrap_err();
        assert!(matches!(e, FlatnessError::FreeFall { .. }), "{e:?}");
        assert!(e.to_string().contains("free fall"), "{e}");
        assert_eq!(m, before, "memory untouched on error");
        assert!(matches!(
            f.input_gradient(&flat, &zero, &mut m),
            Err(FlatnessError::FreeFall { .. })
        ));
    }
    // Nearly free fall: finite or an error, never NaN.
    for k in 1..40 {
        let a = g + Vector3::new(0.0, 0.0, -1e-3 * k as f64);
        let flat = FlatOutput {
            position: zero,
            velocity: Vector3::new(5.0, 1.0, 0.0),
            acceleration: a,
            jerk: Vector3::new(0.0, 0.1, 0.0),
            snap: Vector3::new(0.01, 0.0, 0.0),
        };
        if let Ok(r) = f.transform(&flat, &zero, &mut Memory::new(EAST, DOWN, 0.0)) {
            assert!(
                r.torque
                    .iter()
                    .chain(r.rotation.iter())
                    .all(|x| x.is_finite())
            );
        }
    }
    let ok = FlatOutput::hover(zero);
    let mut bad_inputs = Vec::new();
    for i in 0..5 {
        let mut b = ok;
        let v = [
            &mut b.position,
            &mut b.velocity,
            &mut b.acceleration,
            &mut b.jerk,
            &mut b.snap,
        ];
        v.into_iter().nth(i).unwrap()[1] = f64::NAN;
        bad_inputs.push(b);
    }
    for b in bad_inputs {
        let e = f
            .transform(&b, &zero, &mut Memory::hover(NORTH))
            .unwrap_err();
        assert!(matches!(e, FlatnessError::NonFinite { .. }), "{e:?}");
    }
    let e = f
        .transform(
            &ok,
            &Vector3::new(f64::INFINITY, 0.0, 0.0),
            &mut Memory::hover(NORTH),
        )
        .unwrap_err();
    assert!(
        matches!(e, FlatnessError::NonFinite { name: "wind", .. }),
        "{e:?}"
    );
    let mut m = Memory::hover(NORTH);
    m.z_b_fix.x = f64::NAN;
    assert!(f.transform(&ok, &zero, &mut m).is_err());
    // z_b^fix along gravity in hover: (36) undefined.
    let e = f
        .transform(&ok, &zero, &mut Memory::new(EAST, DOWN, 0.0))
        .unwrap_err();
    assert!(matches!(e, FlatnessError::ZFixParallel { .. }), "{e:?}");
}

#[test]
fn invalid_parameters_are_rejected() {
    let aero = TailsitterAero::honghu();
    let base = FlatnessParams::honghu();
    let bad = [
        FlatnessParams { mass: 0.0, ..base },
        FlatnessParams {
            v_min: -1.0,
            ..base
        },
        FlatnessParams {
            gamma_min: 2.0,
            ..base
        },
        FlatnessParams {
            min_specific_force: f64::NAN,
            ..base
        },
        FlatnessParams {
            gravity: Vector3::zeros(),
            ..base
        },
    ];
    for p in bad {
        assert!(Flatness::new(p, aero.clone()).is_err(), "{p:?}");
    }
    assert!(Flatness::new(base, aero).is_ok());
}

/// Root choice of (22): Newton warm start and the bracketing fallback give the root nearest
/// α_prev, over the envelope.
#[test]
fn alpha_root_is_nearest_previous() {
    let f = flatness();
    for &(h, gamma) in &[
        (0.86, 0.5 * PI),
        (5.0, 1.2),
        (300.0, 0.3),
        (0.2, -2.0),
        (40.0, 3.1),
    ] {
        for k in 0..24 {
            let prev = -PI + 2.0 * PI * k as f64 / 24.0;
            let a = f.solve_alpha(h, gamma, prev).expect("a root");
            let l = f.aero().table.longitudinal(a);
            let res = h * (gamma - a).sin() + l.c_z;
            assert!(
                res.abs() < 1e-9 * (1.0 + h),
                "h {h} γ {gamma} prev {prev}: F = {res}"
            );
            // No sign change of F strictly between prev and the root.
            let n = 2000;
            let mut last = None;
            for i in 0..n {
                let x = prev + (a - prev) * i as f64 / n as f64;
                let l = f.aero().table.longitudinal(x);
                let fx = h * (gamma - x).sin() + l.c_z;
                if let Some(lf) = last {
                    assert!(
                        f64::signum(fx) == f64::signum(lf) || i == n - 1 || fx == 0.0,
                        "h {h} γ {gamma} prev {prev}: a root between prev and {a} near {x}"
                    );
                }
                last = Some(fx);
            }
        }
    }
}

/// Off the plane of `z_b^fix` the γ branch is not coordinated: (36) makes `y_b ⊥ v̇ − g`
/// but not `⊥ v_a`. Since `v_a` is within γ_min of `±(v̇ − g)`, the reference sideslip obeys
/// `|β| ≤ γ_min`; (24a) is applied to the part of `v_a` ⊥ `y_b`, so R stays a rotation.
#[test]
fn gamma_branch_off_plane_sideslip_is_bounded() {
    let f = flatness();
    let zero = Vector3::zeros();
    // Climb at 3 m/s with a small sideways weave: γ ≈ 2°, the (v_a, v̇ − g) plane rotates.
    let path = Path::poly(vec![
        (up(), vec![0.0, 3.0]),
        (EAST, vec![0.0, 0.1, 0.0, -0.1 / 6.0]),
    ]);
    let refs = run(
        &f,
        &path,
        Memory::new(EAST, NORTH, 0.0),
        &zero,
        0.0,
        0.01,
        200,
    );
    let mut beta_max: f64 = 0.0;
    for r in &refs {
        assert_eq!(r.branch, Branch::GammaSingular);
        let orthonormal = (r.rotation.transpose() * r.rotation - Matrix3::identity()).norm();
        assert!(orthonormal < 1e-12 && (r.rotation.determinant() - 1.0).abs() < 1e-12);
        let air = f
            .aero()
            .evaluate(&r.velocity, &r.attitude, &r.angular_velocity, &zero)
            .air;
        beta_max = beta_max.max(air.sideslip.abs());
    }
    println!("γ branch off the z_b^fix plane: reference |β| max {beta_max:.3e} rad");
    assert!(beta_max > 1e-3, "the path does leave the plane");
    assert!(beta_max <= f.params().gamma_min, "|β| = {beta_max}");
}
