//! Tests of the rigid body of Lu et al. eq. (1a)–(1d): closed-form trajectories, conservation
//! laws, consistency of `derivatives` with `rk4_step`, RK4 order, and parameter validation.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use vtol_models::rigid_body::{
    BodyWrench, RigidBodyError, RigidBodyParams, RigidBodyState, angular_momentum_world,
    derivatives, kinetic_energy, rk4_step, specific_force,
};

const G: f64 = 9.81;

fn params(inertia: Matrix3<f64>) -> RigidBodyParams {
    RigidBodyParams {
        mass: 2.4,
        inertia,
        gravity: Vector3::new(0.0, 0.0, G),
    }
}

fn asym() -> RigidBodyParams {
    params(Matrix3::from_diagonal(&Vector3::new(0.1, 0.2, 0.3)))
}

/// A full, non-diagonal inertia (symmetric, PD, triangle inequalities hold).
fn full_inertia() -> RigidBodyParams {
    params(Matrix3::new(
        0.12, -0.01, 0.02, //
        -0.01, 0.25, 0.015, //
        0.02, 0.015, 0.31,
    ))
}

/// Tail-sitter hover attitude: nose x_b pointing up (world −z), pitch +90° about y.
fn hover_attitude() -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2)
}

fn integrate(
    p: &RigidBodyParams,
    x0: &RigidBodyState,
    u: &BodyWrench,
    h: f64,
    steps: usize,
) -> RigidBodyState {
    (0..steps).fold(*x0, |x, _| rk4_step(p, &x, u, h))
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

#[test]
fn free_fall_is_parabola() {
    // Spinning, tilted body with no force but gravity: translation is p0 + v0 t + ½ g t²
    // whatever the rotation does (RK4 is exact for this quadratic).
    let p = asym();
    let x0 = RigidBodyState {
        position: Vector3::new(1.0, -2.0, -100.0),
        velocity: Vector3::new(3.0, 1.5, -4.0),
        attitude: UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0),
        angular_velocity: Vector3::new(0.5, -1.0, 2.0),
    };
    let h = 0.01;
    let n = 300;
    let x = integrate(&p, &x0, &BodyWrench::default(), h, n);
    let t = h * n as f64;
    let expect = x0.position + x0.velocity * t + 0.5 * p.gravity * t * t;
    let err = (x.position - expect).norm();
    assert!(err < 1e-9, "position error {err}");
    let verr = (x.velocity - (x0.velocity + p.gravity * t)).norm();
    assert!(verr < 1e-9, "velocity error {verr}");
}

#[test]
fn hover_thrust_balances_gravity_and_double_thrust_climbs_at_g() {
    let p = asym();
    let x0 = RigidBodyState {
        attitude: hover_attitude(),
        ..RigidBodyState::default()
    };
    // R e1 is straight up.
    let up = x0.attitude * Vector3::x();
    assert!((up - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);

    let hover = BodyWrench {
        thrust: p.mass * G,
        ..Default::default()
    };
    let x = integrate(&p, &x0, &hover, 0.001, 5000);
    assert!(x.position.norm() < 1e-9, "hover drifted to {}", x.position);
    assert!(x.velocity.norm() < 1e-9);
    let f = specific_force(&p, &hover);
    assert!((f - Vector3::new(G, 0.0, 0.0)).norm() < 1e-12, "{f}");

    let climb = BodyWrench {
        thrust: 2.0 * p.mass * G,
        ..Default::default()
    };
    let t = 2.0;
    let x = integrate(&p, &x0, &climb, 0.001, 2000);
    let expect = Vector3::new(0.0, 0.0, -0.5 * G * t * t);
    assert!(
        (x.position - expect).norm() < 1e-9,
        "{} vs {expect}",
        x.position
    );
    assert!((x.velocity - Vector3::new(0.0, 0.0, -G * t)).norm() < 1e-9);
    // Attitude untouched without rates or torques.
    assert!(x.attitude.angle_to(&x0.attitude) < 1e-12);
}

/// Torque-free spin, 10 s at h = 1 ms; returns (max rel. energy error, max rel. momentum
/// error, max |‖q‖ − 1|, max |ω_final − ω_0| as a sign that the body really tumbled).
fn torque_free_run(p: &RigidBodyParams, w0: Vector3<f64>) -> (f64, f64, f64, f64) {
    let x0 = RigidBodyState {
        velocity: Vector3::new(1.0, 0.0, 0.0),
        attitude: UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
        angular_velocity: w0,
        ..RigidBodyState::default()
    };
    let p = RigidBodyParams {
        gravity: Vector3::zeros(),
        ..*p
    };
    let e0 = kinetic_energy(&p, &x0);
    let l0 = angular_momentum_world(&p, &x0);
    let (mut de, mut dl, mut dq, mut dw) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let mut x = x0;
    for _ in 0..10_000 {
        x = rk4_step(&p, &x, &BodyWrench::default(), 1e-3);
        de = de.max(((kinetic_energy(&p, &x) - e0) / e0).abs());
        dl = dl.max((angular_momentum_world(&p, &x) - l0).norm() / l0.norm());
        dq = dq.max((x.attitude.quaternion().norm() - 1.0).abs());
        dw = dw.max((x.angular_velocity - w0).norm());
    }
    eprintln!("ω0 = {w0:?}: |ΔE|/E ≤ {de:.2e}, |ΔL|/|L| ≤ {dl:.2e}, |‖q‖−1| ≤ {dq:.1e}");
    (de, dl, dq, dw)
}

#[test]
fn torque_free_spin_near_major_axis_conserves_energy_and_momentum() {
    let (de, dl, dq, _) = torque_free_run(&asym(), Vector3::new(0.05, 0.1, 5.0));
    assert!(de < 1e-8, "relative energy error {de}");
    assert!(dl < 1e-8, "relative angular momentum error {dl}");
    assert!(dq < 1e-12, "quaternion norm error {dq}");
}

#[test]
fn torque_free_tumble_about_intermediate_axis_conserves_energy_and_momentum() {
    // Dzhanibekov: a spin near the intermediate axis flips; the conservation laws still hold.
    let (de, dl, dq, dw) = torque_free_run(&asym(), Vector3::new(0.01, 5.0, 0.01));
    assert!(
        dw > 5.0,
        "expected the intermediate-axis spin to flip, |Δω| = {dw}"
    );
    assert!(de < 1e-8, "relative energy error {de}");
    assert!(dl < 1e-8, "relative angular momentum error {dl}");
    assert!(dq < 1e-12, "quaternion norm error {dq}");
}

#[test]
fn torque_free_full_inertia_conserves_momentum() {
    let (de, dl, dq, _) = torque_free_run(&full_inertia(), Vector3::new(1.0, -2.0, 3.0));
    assert!(de < 1e-8, "relative energy error {de}");
    assert!(dl < 1e-8, "relative angular momentum error {dl}");
    assert!(dq < 1e-12, "quaternion norm error {dq}");
}

fn generic_case() -> (RigidBodyParams, RigidBodyState, BodyWrench) {
    let x = RigidBodyState {
        position: Vector3::new(1.0, 2.0, -30.0),
        velocity: Vector3::new(5.0, -1.0, 0.5),
        attitude: UnitQuaternion::from_euler_angles(0.4, 1.1, -0.7),
        angular_velocity: Vector3::new(0.8, -1.3, 2.1),
    };
    let u = BodyWrench {
        thrust: 30.0,
        torque: Vector3::new(0.05, -0.1, 0.02),
        aero_force: Vector3::new(-2.0, 0.5, -8.0),
        aero_moment: Vector3::new(0.01, 0.3, -0.05),
    };
    (full_inertia(), x, u)
}

#[test]
fn derivatives_match_finite_difference_of_rk4() {
    let (p, x, u) = generic_case();
    let f = derivatives(&p, &x.to_array(), &u);
    let h = 1e-5;
    let xp = rk4_step(&p, &x, &u, h).to_array();
    let xm = rk4_step(&p, &x, &u, -h).to_array();
    let fd: Vec<f64> = xp
        .iter()
        .zip(&xm)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect();
    let err = max_abs_diff(&f, &fd);
    let scale = f.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    eprintln!("max |f − FD| = {err:.2e} (scale {scale:.2e})");
    assert!(err < 1e-7 * scale, "max |f − FD| = {err} (scale {scale})");

    // A hand-checked component: v̇ = g + R (T e1 + f_a)/m.
    let vdot =
        p.gravity + x.attitude * ((Vector3::new(u.thrust, 0.0, 0.0) + u.aero_force) / p.mass);
    assert!(max_abs_diff(&f[3..6], vdot.as_slice()) < 1e-12);
    // ω̇ = J⁻¹ (τ + M_a − ω × Jω).
    let w = x.angular_velocity;
    let wdot =
        p.inertia.try_inverse().unwrap() * (u.torque + u.aero_moment - w.cross(&(p.inertia * w)));
    assert!(max_abs_diff(&f[10..13], wdot.as_slice()) < 1e-12);
}

#[test]
fn derivatives_accept_unnormalised_and_zero_quaternion() {
    let (p, x, u) = generic_case();
    let a = x.to_array();
    let mut b = a;
    for v in &mut b[6..10] {
        *v *= 3.0;
    }
    let fa = derivatives(&p, &a, &u);
    let fb = derivatives(&p, &b, &u);
    // R comes from the normalised q: the translational and rotational rates are unchanged,
    // q̇ scales with the raw q.
    assert!(max_abs_diff(&fa[0..6], &fb[0..6]) < 1e-12);
    assert!(max_abs_diff(&fa[10..13], &fb[10..13]) < 1e-12);
    for i in 6..10 {
        assert!((3.0 * fa[i] - fb[i]).abs() < 1e-12);
    }
    // q̇ is tangent to the sphere: d‖q‖²/dt = 2 q·q̇ = 0.
    let dot: f64 = (6..10).map(|i| a[i] * fa[i]).sum();
    assert!(dot.abs() < 1e-14);

    let mut z = a;
    z[6..10].fill(0.0);
    let fz = derivatives(&p, &z, &u);
    assert!(fz.iter().all(|v| v.is_finite()));
    let identity = RigidBodyState {
        attitude: UnitQuaternion::identity(),
        ..x
    };
    let fi = derivatives(&p, &identity.to_array(), &u);
    assert!(max_abs_diff(&fz[3..6], &fi[3..6]) < 1e-12);
}

#[test]
fn array_round_trip_and_normalisation() {
    let (_, x, _) = generic_case();
    let a = x.to_array();
    assert_eq!(RigidBodyState::DIM, a.len());
    assert_eq!(
        a[6..10],
        [x.attitude.w, x.attitude.i, x.attitude.j, x.attitude.k]
    );
    let back = RigidBodyState::from_array(&a);
    assert!(max_abs_diff(&back.to_array(), &a) < 1e-15);

    let mut raw = a;
    raw[6..10].copy_from_slice(&[2.0, 0.0, 0.0, 2.0]);
    let s = RigidBodyState::from_array(&raw);
    let expect = UnitQuaternion::from_quaternion(Quaternion::new(1.0, 0.0, 0.0, 1.0));
    assert!(s.attitude.angle_to(&expect) < 1e-15);
    assert!((s.attitude.quaternion().norm() - 1.0).abs() < 1e-15);

    raw[6..10].fill(0.0);
    assert_eq!(
        RigidBodyState::from_array(&raw).attitude,
        UnitQuaternion::identity()
    );
    raw[7] = f64::NAN;
    assert_eq!(
        RigidBodyState::from_array(&raw).attitude,
        UnitQuaternion::identity()
    );
}

#[test]
fn rk4_is_fourth_order() {
    let (p, x0, u) = generic_case();
    let t = 1.0;
    let run = |n: usize| integrate(&p, &x0, &u, t / n as f64, n).to_array();
    let reference = run(1024);
    let errs: Vec<f64> = [16, 32, 64]
        .iter()
        .map(|&n| max_abs_diff(&run(n), &reference))
        .collect();
    eprintln!("RK4 global errors at h = 1/16, 1/32, 1/64 s: {errs:?}");
    for pair in errs.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (12.0..21.0).contains(&ratio),
            "error ratio {ratio} for halved h (errors {errs:?})"
        );
    }
}

fn field_of(e: RigidBodyError) -> (&'static str, String) {
    let msg = e.to_string();
    match e {
        RigidBodyError::InvalidParameter { field, .. } => (field, msg),
    }
}

#[test]
fn validate_accepts_physical_bodies() {
    asym().validate().unwrap();
    full_inertia().validate().unwrap();
    // Flat plate (asym() is one too): J3 = J1 + J2 exactly is physical.
    params(Matrix3::from_diagonal(&Vector3::new(0.15, 0.25, 0.4)))
        .validate()
        .unwrap();
}

#[test]
fn validate_rejects_bad_mass() {
    for m in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let p = RigidBodyParams { mass: m, ..asym() };
        let (field, msg) = field_of(p.validate().unwrap_err());
        assert_eq!(field, "mass");
        assert!(
            msg.contains("`mass`") && msg.contains(&m.to_string()),
            "{msg}"
        );
    }
}

#[test]
fn validate_rejects_bad_inertia() {
    let cases = [
        (
            "negative",
            Matrix3::from_diagonal(&Vector3::new(0.1, -0.2, 0.3)),
        ),
        ("zero", Matrix3::zeros()),
        (
            "indefinite",
            Matrix3::new(0.1, 0.5, 0.0, 0.5, 0.2, 0.0, 0.0, 0.0, 0.3),
        ),
        (
            "asymmetric",
            Matrix3::new(0.1, 0.01, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.3),
        ),
        (
            "triangle",
            Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.3)),
        ),
        (
            "nan",
            Matrix3::from_diagonal(&Vector3::new(0.1, f64::NAN, 0.3)),
        ),
    ];
    for (name, j) in cases {
        let (field, msg) = field_of(params(j).validate().unwrap_err());
        assert_eq!(field, "inertia", "{name}: {msg}");
        assert!(msg.contains("`inertia`"), "{name}: {msg}");
    }
    let (_, msg) = field_of(
        params(Matrix3::from_diagonal(&Vector3::new(0.1, -0.2, 0.3)))
            .validate()
            .unwrap_err(),
    );
    assert!(
        msg.contains("-0.2") && msg.contains("moments of inertia (diagonal) must be in [1e-9, "),
        "{msg}"
    );
    // A negative principal moment from positive diagonal entries.
    let (_, msg) = field_of(
        params(Matrix3::new(0.1, 0.5, 0.0, 0.5, 0.2, 0.0, 0.0, 0.0, 0.3))
            .validate()
            .unwrap_err(),
    );
    assert!(msg.contains("positive definite"), "{msg}");
}

/// The ranges of `vtol_models::limits`, which the FMUs declare as min/max: the ends are
/// accepted, just beyond them refused.
#[test]
fn validate_enforces_the_physical_ranges() {
    use vtol_models::limits;
    let ok = |p: RigidBodyParams| p.validate().is_ok();
    for (m, accepted) in [(1e-3, true), (1e3, true), (0.99e-3, false), (1.01e3, false)] {
        assert_eq!(
            ok(RigidBodyParams { mass: m, ..asym() }),
            accepted,
            "mass {m}"
        );
    }
    assert_eq!(*limits::MASS.start(), 1e-3);
    let scaled = |k: f64| params(Matrix3::from_diagonal(&Vector3::new(0.15, 0.25, 0.4)) * k);
    assert!(ok(scaled(1e4 / 0.4)));
    assert!(!ok(scaled(1.01e4 / 0.4)));
    assert!(!ok(scaled(0.99e-9 / 0.15)));
    for (g, accepted) in [
        (100.0, true),
        (-100.0, true),
        (100.5, false),
        (1e308, false),
    ] {
        let p = RigidBodyParams {
            gravity: Vector3::new(0.0, 0.0, g),
            ..asym()
        };
        assert_eq!(ok(p), accepted, "gravity {g}");
    }
}

#[test]
fn validate_rejects_non_finite_gravity() {
    let p = RigidBodyParams {
        gravity: Vector3::new(0.0, f64::NAN, 9.81),
        ..asym()
    };
    let (field, msg) = field_of(p.validate().unwrap_err());
    assert_eq!(field, "gravity");
    assert!(msg.contains("NaN"), "{msg}");
}
