//! `vtol linearize`: the interconnection algebra, the eigen analysis, the mode names, the
//! operating-point files, and the refusal of FMUs without directional derivatives.

use std::path::{Path, PathBuf};

use nalgebra::{Complex, DMatrix, DVector, UnitQuaternion, Vector3, dmatrix};

use vtol::Error;
use vtol::linearize::eigen::{self, eigen_decomposition};
use vtol::linearize::interconnect::{StateSpace, block_diagonal, close_loop};
use vtol::linearize::jacobian::seeded_knowns;
use vtol::linearize::modes::{ModeKind, Perturbation, RigidBody, classify, perturbation};
use vtol::linearize::point::{self, NamedPoint, OperatingPoint, parse_at, parse_point};
use vtol::linearize::{LinearizeOptions, linearize};
use vtol::value::Value;

/// `assert_relative_eq!` without the approx crate: |a − b| ≤ epsilon, or relative with
/// `max_relative`.
macro_rules! assert_relative_eq {
    ($a:expr, $b:expr, epsilon = $e:expr) => {{
        let (a, b) = (&$a, &$b);
        let d = Close::distance(a, b);
        assert!(d <= $e, "{:?} vs {:?}: differ by {}", a, b, d);
    }};
    ($a:expr, $b:expr, max_relative = $e:expr) => {{
        let (a, b): (f64, f64) = ($a, $b);
        assert!((a - b).abs() <= $e * a.abs().max(b.abs()), "{} vs {}", a, b);
    }};
    ($a:expr, $b:expr) => {
        assert_relative_eq!($a, $b, epsilon = 1e-12)
    };
}

trait Close {
    fn distance(&self, other: &Self) -> f64;
}

impl Close for f64 {
    fn distance(&self, other: &f64) -> f64 {
        (self - other).abs()
    }
}

impl Close for DMatrix<f64> {
    fn distance(&self, other: &Self) -> f64 {
        assert_eq!(self.shape(), other.shape());
        (self - other).amax()
    }
}

impl Close for DVector<f64> {
    fn distance(&self, other: &Self) -> f64 {
        (self - other).amax()
    }
}

fn ss(a: DMatrix<f64>, b: DMatrix<f64>, c: DMatrix<f64>, d: DMatrix<f64>) -> StateSpace {
    StateSpace::new(a, b, c, d).unwrap()
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

// ---- interconnection ----

/// Plant ẋ = a x + b v1, y1 = x; controller y2 = k (r − v2); v1 = y2, v2 = y1, r external:
/// ẋ = (a − b k) x + b k r, y1 = x, y2 = −k x + k r.
#[test]
fn feedback_of_a_plant_and_a_gain_closes_to_the_textbook_loop() {
    let (a, b, k) = (0.5, 2.0, 3.0);
    let plant = ss(dmatrix![a], dmatrix![b], dmatrix![1.0], dmatrix![0.0]);
    // Controller inputs: v2 (measurement), r (reference).
    let gain = ss(
        DMatrix::zeros(0, 0),
        DMatrix::zeros(0, 2),
        DMatrix::zeros(1, 0),
        dmatrix![-k, k],
    );
    let open = block_diagonal(&[plant, gain]);
    assert_eq!(open.inputs(), 3);
    assert_eq!(open.outputs(), 2);
    // v = [v1, v2, r], y = [y1, y2].
    let l = dmatrix![0.0, 1.0; 1.0, 0.0; 0.0, 0.0];
    let m = dmatrix![0.0; 0.0; 1.0];
    let closed = close_loop(&open, &l, &m, &names(&["plant.y", "gain.y"])).unwrap();
    assert_relative_eq!(closed.a, dmatrix![a - b * k], epsilon = 1e-14);
    assert_relative_eq!(closed.b, dmatrix![b * k], epsilon = 1e-14);
    assert_relative_eq!(closed.c, dmatrix![1.0; -k], epsilon = 1e-14);
    assert_relative_eq!(closed.d, dmatrix![0.0; k], epsilon = 1e-14);
}

/// For arbitrary blocks with feedthrough, the closed matrices satisfy the connection equations
/// at a random point: y = C x + D (L y + M u), ẋ = A x + B (L y + M u).
#[test]
fn closed_loop_satisfies_the_connection_equations() {
    let p1 = ss(
        dmatrix![-1.0, 0.3; 0.2, -2.0],
        dmatrix![1.0, 0.0; 0.5, 1.0],
        dmatrix![1.0, 0.0; 0.0, 2.0],
        dmatrix![0.1, 0.0; 0.0, 0.2],
    );
    let p2 = ss(
        dmatrix![-3.0],
        dmatrix![1.0, -1.0],
        dmatrix![0.7],
        dmatrix![0.3, 0.4],
    );
    let open = block_diagonal(&[p1.clone(), p2.clone()]);
    // Inputs [p1.v1, p1.v2, p2.v1, p2.v2], outputs [p1.y1, p1.y2, p2.y1].
    let mut l = DMatrix::zeros(4, 3);
    l[(0, 2)] = 1.0; // p1.v1 = p2.y1
    l[(2, 0)] = 1.0; // p2.v1 = p1.y1
    l[(3, 1)] = 1.0; // p2.v2 = p1.y2
    let mut m = DMatrix::zeros(4, 1);
    m[(1, 0)] = 1.0; // p1.v2 external
    let closed = close_loop(&open, &l, &m, &names(&["a", "b", "c"])).unwrap();
    let x = DVector::from_vec(vec![0.3, -1.2, 0.8]);
    let u = DVector::from_vec(vec![0.6]);
    let y = &closed.c * &x + &closed.d * &u;
    let v = &l * &y + &m * &u;
    assert_relative_eq!(y, &open.c * &x + &open.d * &v, epsilon = 1e-12);
    let xdot = &closed.a * &x + &closed.b * &u;
    assert_relative_eq!(xdot, &open.a * &x + &open.b * &v, epsilon = 1e-12);
}

#[test]
fn an_algebraic_loop_is_refused_naming_its_outputs() {
    // Two unit feedthroughs in a ring: y1 = v1, y2 = v2, v1 = y2, v2 = y1.
    let pass = || {
        ss(
            DMatrix::zeros(0, 0),
            DMatrix::zeros(0, 1),
            DMatrix::zeros(1, 0),
            dmatrix![1.0],
        )
    };
    let open = block_diagonal(&[pass(), pass()]);
    let l = dmatrix![0.0, 1.0; 1.0, 0.0];
    let m = DMatrix::zeros(2, 0);
    let e = close_loop(&open, &l, &m, &names(&["one.y", "two.y"])).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("algebraic loop"), "{text}");
    assert!(text.contains("one.y") && text.contains("two.y"), "{text}");
}

#[test]
fn inconsistent_sizes_are_refused() {
    let e = StateSpace::new(
        DMatrix::zeros(2, 2),
        DMatrix::zeros(3, 1),
        DMatrix::zeros(1, 2),
        DMatrix::zeros(1, 1),
    )
    .unwrap_err();
    assert!(e.to_string().contains("B 3×1"), "{e}");
}

// ---- eigen analysis ----

#[test]
fn second_order_system_has_its_frequency_damping_and_period() {
    let (wn, zeta) = (3.0, 0.2);
    let a = dmatrix![0.0, 1.0; -wn * wn, -2.0 * zeta * wn];
    let eig = eigen_decomposition(&a);
    assert_eq!(eig.len(), 2);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    for e in &eig {
        assert_relative_eq!(e.value.re, -zeta * wn, epsilon = 1e-12);
        assert_relative_eq!(e.value.im.abs(), wd, epsilon = 1e-12);
        assert_relative_eq!(e.natural_frequency(), wn, epsilon = 1e-12);
        assert_relative_eq!(e.damping(), zeta, epsilon = 1e-12);
        assert_relative_eq!(
            e.period().unwrap(),
            std::f64::consts::TAU / wd,
            epsilon = 1e-12
        );
        assert!(e.time_constant().is_none());
        // A v = λ v.
        let av = a.map(|x| Complex::new(x, 0.0)) * &e.vector;
        assert_relative_eq!((av - &e.vector * e.value).norm(), 0.0, epsilon = 1e-12);
    }
    let first = eigen_decomposition(&dmatrix![-2.0]);
    assert_relative_eq!(first[0].time_constant().unwrap(), 0.5);
    assert_relative_eq!(first[0].damping(), 1.0);
}

#[test]
fn repeated_zero_eigenvalues_get_one_vector_per_state() {
    // Three integrators of a stable velocity: ṗ = v, v̇ = −v (per axis).
    let mut a = DMatrix::zeros(6, 6);
    for i in 0..3 {
        a[(i, 3 + i)] = 1.0;
        a[(3 + i, 3 + i)] = -1.0;
    }
    let eig = eigen_decomposition(&a);
    let zeros: Vec<_> = eig.iter().filter(|e| e.value.norm() == 0.0).collect();
    assert_eq!(zeros.len(), 3);
    for axis in 0..3 {
        assert!(
            zeros
                .iter()
                .any(|e| (e.vector[axis].norm() - 1.0).abs() < 1e-12
                    && e.vector.iter().filter(|x| x.norm() > 1e-9).count() == 1),
            "no pure position vector along axis {axis}"
        );
    }
}

#[test]
fn a_defective_zero_cluster_is_snapped_and_spans_its_generalized_eigenspace() {
    // A chain of four integrators (position ← velocity ← angle ← rate, no damping).
    let mut a = DMatrix::zeros(4, 4);
    a[(0, 1)] = 1.0;
    a[(1, 2)] = 9.81;
    a[(2, 3)] = 1.0;
    let eig = eigen_decomposition(&a);
    assert_eq!(eig.len(), 4);
    assert!(eig.iter().all(|e| e.value == Complex::new(0.0, 0.0)));
    let basis = DMatrix::from_columns(&eig.iter().map(|e| e.vector.clone()).collect::<Vec<_>>());
    assert_eq!(basis.rank(1e-9), 4);
}

#[test]
fn a_slow_mode_next_to_zero_stays_apart() {
    let a = DMatrix::from_diagonal(&DVector::from_vec(vec![0.0, 0.0, -0.02, -5.0]));
    let values: Vec<Complex<f64>> = eigen_decomposition(&a).iter().map(|e| e.value).collect();
    assert!(values.iter().any(|v| (v.re + 0.02).abs() < 1e-14));
    assert_eq!(values.iter().filter(|v| v.norm() == 0.0).count(), 2);
    let clusters = eigen::clusters(&[Complex::new(1e-300, 0.0), Complex::new(-0.02, 0.0)], 5.0);
    assert_eq!(clusters.len(), 2);
}

// ---- mode names ----

fn pert(f: impl FnOnce(&mut Perturbation)) -> Perturbation {
    let mut p = Perturbation::default();
    f(&mut p);
    p
}

#[test]
fn synthetic_rigid_body_modes_get_their_flight_dynamics_names() {
    let osc = Complex::new(-3.0, 4.0);
    let slow_osc = Complex::new(-0.02, 0.4);
    let cases = [
        (
            "short period",
            osc,
            pert(|p| (p.q, p.w, p.u, p.pitch) = (1.0, 0.3, 0.05, 0.2)),
            ModeKind::ShortPeriod,
        ),
        (
            "phugoid",
            slow_osc,
            pert(|p| (p.u, p.pitch, p.q, p.w) = (1.0, 0.8, 0.3, 0.05)),
            ModeKind::Phugoid,
        ),
        (
            "heavily damped short period",
            Complex::new(-8.0, 0.0),
            pert(|p| (p.q, p.pitch, p.w) = (1.0, 0.12, 0.1)),
            ModeKind::ShortPeriod,
        ),
        (
            "roll subsidence",
            Complex::new(-9.0, 0.0),
            pert(|p| (p.p, p.roll, p.v) = (1.0, 0.11, 0.05)),
            ModeKind::RollSubsidence,
        ),
        (
            "spiral",
            Complex::new(-0.03, 0.0),
            pert(|p| (p.roll, p.yaw, p.r, p.p) = (1.0, 0.7, 0.02, 0.03)),
            ModeKind::Spiral,
        ),
        (
            "dutch roll",
            Complex::new(-0.5, 2.5),
            pert(|p| (p.r, p.v, p.p, p.yaw) = (1.0, 0.4, 0.5, 0.4)),
            ModeKind::DutchRoll,
        ),
    ];
    for (what, lambda, p, want) in cases {
        assert_eq!(classify(lambda, &p), want, "{what}");
    }
}

#[test]
fn synthetic_neutral_rotor_and_other_modes_are_named_as_such() {
    let zero = Complex::new(0.0, 0.0);
    let cases = [
        (
            "position",
            zero,
            pert(|p| p.position = 1.0),
            ModeKind::Kinematic,
        ),
        (
            "heading",
            zero,
            pert(|p| (p.roll, p.yaw, p.heading) = (0.2, 0.98, 1.0)),
            ModeKind::Heading,
        ),
        (
            "norm",
            zero,
            pert(|p| (p.quaternion_norm, p.position) = (1.0, 0.1)),
            ModeKind::QuaternionNorm,
        ),
        (
            "rotor",
            Complex::new(-33.0, 0.0),
            pert(|p| (p.rotor, p.q) = (1.0, 0.1)),
            ModeKind::RotorLag,
        ),
        (
            "wind filter",
            Complex::new(-0.5, 0.0),
            pert(|p| (p.other, p.other_name) = (1.0, Some("wind.x1".into()))),
            ModeKind::Other("wind.x1".into()),
        ),
        (
            "neutral velocity",
            zero,
            pert(|p| (p.u, p.v) = (1.0, 1.0)),
            ModeKind::Neutral("velocity".into()),
        ),
    ];
    for (what, lambda, p, want) in cases {
        assert_eq!(classify(lambda, &p), want, "{what}");
    }
    assert_eq!(ModeKind::Heading.to_string(), "neutral (heading)");
    assert_eq!(ModeKind::Kinematic.to_string(), "kinematic (position)");
}

fn rigid_body_names() -> Vec<String> {
    let mut v = Vec::new();
    for (base, n) in [
        ("position", 3),
        ("velocity", 3),
        ("attitude", 4),
        ("angular_velocity", 3),
    ] {
        for i in 1..=n {
            v.push(format!("dynamics.{base}[{i}]"));
        }
    }
    v.push("dynamics.rotor_speed[1]".into());
    v
}

/// The state at level flight: flying north at 18 m/s, nose pitched up α about y_b (east).
fn level_state(alpha: f64) -> (Vec<String>, Vec<f64>, UnitQuaternion<f64>) {
    let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), alpha);
    let c = q.quaternion().coords;
    let mut x = vec![0.0; 14];
    x[3] = 18.0;
    x[6..10].copy_from_slice(&[c[3], c[0], c[1], c[2]]);
    (rigid_body_names(), x, q)
}

#[test]
fn eigenvectors_are_read_in_body_axes() {
    let (names, x, q0) = level_state(0.2);
    let body = RigidBody::find(&names, &x).expect("a rigid body");
    assert_eq!(body.prefix, "dynamics.");
    let c = |x: f64| Complex::new(x, 0.0);
    // Heading: the whole vehicle turned about the world vertical (velocity turned with it).
    let dpsi = 1e-3;
    let turned = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), dpsi) * q0;
    let dq = (turned.quaternion().coords - q0.quaternion().coords) / dpsi;
    let mut v = DVector::from_element(14, c(0.0));
    v[4] = c(18.0); // δv_w = ẑ × v_w
    for (k, i) in [3, 0, 1, 2].into_iter().enumerate() {
        v[6 + k] = c(dq[i]);
    }
    let p = perturbation(&v, &names, Some(&body));
    assert_relative_eq!(p.heading, 1.0, epsilon = 1e-3);
    assert!(p.u.hypot(p.v).hypot(p.w) < 1e-3, "{p:?}");
    assert_eq!(classify(Complex::new(0.0, 0.0), &p), ModeKind::Heading);
    // The quaternion's own direction.
    let mut v = DVector::from_element(14, c(0.0));
    for (k, i) in [3, 0, 1, 2].into_iter().enumerate() {
        v[6 + k] = c(q0.quaternion().coords[i]);
    }
    let p = perturbation(&v, &names, Some(&body));
    assert_relative_eq!(p.quaternion_norm, 1.0, epsilon = 1e-12);
    assert_eq!(
        classify(Complex::new(-1.0, 0.0), &p),
        ModeKind::QuaternionNorm
    );
    // A world-down velocity change is, in body axes, mostly α (w/V) with a little δu.
    let mut v = DVector::from_element(14, c(0.0));
    v[5] = c(18.0);
    let p = perturbation(&v, &names, Some(&body));
    assert_relative_eq!(p.w, 0.2_f64.cos(), epsilon = 1e-12);
    assert_relative_eq!(p.u, 0.2_f64.sin(), epsilon = 1e-12);
    // The rotor state is counted as such.
    let mut v = DVector::from_element(14, c(0.0));
    v[13] = c(1.0);
    assert_eq!(perturbation(&v, &names, Some(&body)).rotor, 1.0);
}

// ---- operating points ----

#[test]
fn point_files_are_read_as_start_values() {
    let json = r#"{"dynamics.velocity[1]": 18.0, "dynamics": {"thrust": 9}, "wind.enabled": false,
                   "dynamics.attitude": [1, 0, 0, 0]}"#;
    let v = parse_point(json, true, Path::new("p.json")).unwrap();
    assert!(v.contains(&("dynamics.velocity[1]".into(), Value::Real(18.0))));
    assert!(v.contains(&("dynamics.thrust".into(), Value::Integer(9))));
    assert!(v.contains(&("wind.enabled".into(), Value::Boolean(false))));
    assert!(v.contains(&("dynamics.attitude[4]".into(), Value::Integer(0))));
    let toml = "\"velocity[1]\" = 18.0\n[dynamics]\n\"torque[2]\" = -0.1\n";
    let v = parse_point(toml, false, Path::new("p.toml")).unwrap();
    assert_eq!(v.len(), 2);
    assert!(v.contains(&("velocity[1]".into(), Value::Real(18.0))));
    assert!(v.contains(&("dynamics.torque[2]".into(), Value::Real(-0.1))));
}

#[test]
fn bad_point_files_are_refused_naming_the_field() {
    let bad = |text: &str, json: bool| {
        parse_point(text, json, Path::new("at.json"))
            .unwrap_err()
            .to_string()
    };
    let e = bad(r#"{"dynamics.velocity[1]": null}"#, true);
    assert!(
        e.contains("'dynamics.velocity[1]'") && e.contains("at.json"),
        "{e}"
    );
    let e = bad(r#"{"dynamics.attitude": [[1, 0]]}"#, true);
    assert!(e.contains("'dynamics.attitude[1]'"), "{e}");
    let e = bad("[1, 2]", true);
    assert!(e.contains("expected an object"), "{e}");
    let e = bad("{}", true);
    assert!(e.contains("no start values"), "{e}");
    let e = bad("velocity = ", false);
    assert!(e.contains("at.json"), "{e}");
}

#[test]
fn at_names_trims_and_files() {
    assert_eq!(
        parse_at("hover").unwrap(),
        OperatingPoint::Named(NamedPoint::Hover)
    );
    assert_eq!(
        parse_at("level:18").unwrap(),
        OperatingPoint::Named(NamedPoint::Level(18.0))
    );
    assert_eq!(
        parse_at("annular-hover").unwrap(),
        OperatingPoint::Named(NamedPoint::AnnularHover)
    );
    assert_eq!(
        parse_at("points/cruise.toml").unwrap(),
        OperatingPoint::File(PathBuf::from("points/cruise.toml"))
    );
    for bad in ["level:-3", "level:fast", "cruise", "point.csv"] {
        assert!(parse_at(bad).is_err(), "{bad}");
    }
}

fn real(values: &[(String, Value)], name: &str) -> f64 {
    values
        .iter()
        .find(|(n, _)| n == name)
        .and_then(|(_, v)| v.to_real())
        .unwrap_or_else(|| panic!("no {name}"))
}

#[test]
fn named_trims_balance_the_vehicle() {
    let none = |_: &str| None;
    let hover = point::named_start_values(NamedPoint::Hover, &none).unwrap();
    let weight = vtol_models::honghu::MASS * vtol_models::honghu::GRAVITY;
    assert_relative_eq!(real(&hover, "thrust"), weight, epsilon = 1e-9);
    assert_eq!(real(&hover, "velocity[1]"), 0.0);
    let level = point::named_start_values(NamedPoint::Level(18.0), &none).unwrap();
    assert_relative_eq!(real(&level, "velocity[1]"), 18.0, epsilon = 1e-12);
    // Thrust and lift share the weight: thrust well below it at cruise.
    let thrust = real(&level, "thrust");
    assert!(thrust > 0.0 && thrust < 0.5 * weight, "{thrust}");
    // The torque cancels the aerodynamic moment.
    for i in 1..=3 {
        let sum =
            real(&level, &format!("torque[{i}]")) + real(&level, &format!("aero_moment[{i}]"));
        assert!(sum.abs() < 1e-12, "axis {i}: {sum}");
    }
    // A lookup overrides the mass.
    let heavy = |n: &str| (n == "mass").then_some(3.0);
    let h = point::named_start_values(NamedPoint::Hover, &heavy).unwrap();
    assert_relative_eq!(
        real(&h, "thrust"),
        3.0 * vtol_models::honghu::GRAVITY,
        epsilon = 1e-9
    );
    // Annular hover: four rotors carrying the weight along k_B (up).
    let a = point::named_start_values(NamedPoint::AnnularHover, &none).unwrap();
    let p = vtol_models::annular::AnnularParams::white();
    let w = real(&a, "rotor_speed[1]");
    let k_t0 = vtol_models::annular::hover_thrust_coefficient(&p);
    assert_relative_eq!(
        4.0 * k_t0 * w * w,
        p.mass * p.gravity.norm(),
        max_relative = 1e-6
    );
    assert_relative_eq!(
        real(&a, "force[3]"),
        p.mass * p.gravity.norm(),
        epsilon = 1e-12
    );
}

#[test]
fn seeds_are_padded_to_the_length_of_the_unknowns() {
    let (vrs, seed) = seeded_knowns(&[10, 11, 12], 1, 4);
    assert_eq!(vrs, vec![10, 10, 10, 11]);
    assert_eq!(seed, vec![0.0, 0.0, 0.0, 1.0]);
    let (vrs, seed) = seeded_knowns(&[7], 0, 3);
    assert_eq!(vrs, vec![7, 7, 7]);
    assert_eq!(seed, vec![0.0, 0.0, 1.0]);
}

#[test]
fn matrices_are_written_with_their_names() {
    let mut out = Vec::new();
    let m = dmatrix![1.0, -0.5; 0.0, 2.25];
    vtol::linearize::write::matrix_csv(
        &mut out,
        "A",
        &m,
        &names(&["x", "inertia_products[1,2]"]),
        &names(&["x", "y"]),
    )
    .unwrap();
    assert_eq!(
        String::from_utf8(out).unwrap(),
        "A,x,y\nx,1.0,-0.5\n\"inertia_products[1,2]\",0.0,2.25\n"
    );
}

// ---- with the built FMUs ----

fn fmu_dir() -> Option<PathBuf> {
    let mut candidates = Vec::new();
    if let Some(d) = std::env::var_os("VTOL_FMU_DIR") {
        candidates.push(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR") {
        candidates.push(PathBuf::from(d).join("fmu"));
    }
    candidates.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"));
    candidates.into_iter().find(|d| d.is_dir())
}

#[test]
fn an_fmu_without_directional_derivatives_is_refused() {
    let Some(dir) = fmu_dir() else {
        eprintln!("skipped: no FMU directory (run `cargo xtask fmus`)");
        return;
    };
    let fmu = dir.join("rate_controller.fmu");
    if !fmu.is_file() {
        eprintln!("skipped: {} not built", fmu.display());
        return;
    }
    let options = LinearizeOptions {
        at: OperatingPoint::Defaults,
        set: Vec::new(),
    };
    let e = linearize(&fmu, &options).unwrap_err();
    assert!(matches!(e, Error::FmuImport { .. }), "{e}");
    let text = e.to_string();
    assert!(text.contains("providesDirectionalDerivative"), "{text}");
    assert!(text.contains("rate_controller"), "{text}");
}

/// Enabled once the tail-sitter dynamics provides `fmi2GetDirectionalDerivative`.
#[test]
fn tailsitter_dynamics_linearizes_at_level_flight() {
    let dir = fmu_dir().expect("FMUs built");
    let options = LinearizeOptions {
        at: OperatingPoint::Named(NamedPoint::Level(18.0)),
        set: Vec::new(),
    };
    let lin = linearize(&dir.join("tailsitter_dynamics.fmu"), &options).unwrap();
    assert_eq!(lin.states.len(), 13);
    assert_eq!(lin.model.a.shape(), (13, 13));
    assert_eq!(lin.model.b.ncols(), lin.inputs.len());
    // ṗ = v: the position rows of A are the velocity columns.
    for i in 0..3 {
        assert_relative_eq!(lin.model.a[(i, 3 + i)], 1.0, epsilon = 1e-12);
    }
    // ∂v̇/∂thrust = x_b / m (trim attitude, Hong Hu mass).
    let thrust = lin.inputs.iter().position(|n| n == "thrust").unwrap();
    let x_b = vtol_models::trim::level_flight(
        &vtol_models::tailsitter_aero::TailsitterAero::honghu(),
        vtol_models::honghu::MASS,
        &Vector3::new(0.0, 0.0, vtol_models::honghu::GRAVITY),
        18.0,
        0.0,
    )
    .unwrap()
    .attitude
        * Vector3::x();
    for i in 0..3 {
        assert_relative_eq!(
            lin.model.b[(3 + i, thrust)],
            x_b[i] / vtol_models::honghu::MASS,
            epsilon = 1e-9
        );
    }
    // Without aerodynamics in the loop, the vehicle alone is at equilibrium: every mode is
    // neutral or the quaternion's norm.
    assert!(
        lin.modes.iter().all(|m| m.eigen.value.re.abs() < 1e-6),
        "{:?}",
        lin.modes
    );
    let out = tempfile::tempdir().unwrap();
    let files = vtol::linearize::write::write_all(&lin, out.path()).unwrap();
    assert_eq!(files.len(), 7);
}

/// The Hong Hu tail-sitter at 18 m/s from the library models (rigid body, eq. (1), with the
/// Hong Hu aerodynamics at the state, trim thrust and torque held), linearized by central
/// differences here in the test only, as a stand-in for the FMUs' exact derivatives: A, the
/// state names and the state.
fn library_cruise() -> (DMatrix<f64>, Vec<String>, [f64; 13]) {
    use vtol_models::rigid_body::{BodyWrench, RigidBodyParams, derivatives};
    use vtol_models::tailsitter_aero::TailsitterAero;
    use vtol_models::{honghu, trim};
    let g = Vector3::new(0.0, 0.0, honghu::GRAVITY);
    let aero = TailsitterAero::honghu();
    let t = trim::level_flight(&aero, honghu::MASS, &g, 18.0, 0.0).unwrap();
    let params = RigidBodyParams {
        mass: honghu::MASS,
        inertia: honghu::inertia(),
        gravity: g,
    };
    let f = |x: &[f64; 13]| -> [f64; 13] {
        let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(x[6], x[7], x[8], x[9]));
        let v = Vector3::new(x[3], x[4], x[5]);
        let w = Vector3::new(x[10], x[11], x[12]);
        let loads = aero.evaluate(&v, &q, &w, &Vector3::zeros());
        let u = BodyWrench {
            thrust: t.thrust,
            torque: t.torque,
            aero_force: loads.force_body,
            aero_moment: loads.moment_body,
        };
        derivatives(&params, x, &u)
    };
    let c = t.attitude.quaternion().coords;
    let x0 = [
        0.0, 0.0, -50.0, 18.0, 0.0, 0.0, c[3], c[0], c[1], c[2], 0.0, 0.0, 0.0,
    ];
    let f0 = f(&x0);
    assert!(
        f0.iter().skip(3).all(|d| d.abs() < 1e-9),
        "not trimmed: {f0:?}"
    );
    let mut a = DMatrix::zeros(13, 13);
    for j in 0..13 {
        let h = 1e-6;
        let (mut xp, mut xm) = (x0, x0);
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for i in 0..13 {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    (a, rigid_body_names()[..13].to_vec(), x0)
}

/// The decomposition and the classifier find the classical modes of the library tail-sitter.
#[test]
fn the_library_tailsitter_at_cruise_has_the_classical_modes() {
    let (a, states, x0) = library_cruise();
    let modes = vtol::linearize::name_modes(&eigen_decomposition(&a), &states, &x0);
    let kinds: Vec<ModeKind> = modes.iter().map(|m| m.kind.clone()).collect();
    let count = |k: ModeKind| kinds.iter().filter(|x| **x == k).count();
    let table: Vec<String> = modes
        .iter()
        .map(|m| {
            format!(
                "{} {:.4}{:+.4}i {:?}",
                m.kind, m.eigen.value.re, m.eigen.value.im, m.dominant
            )
        })
        .collect();
    let shown = table.join("\n");
    assert_eq!(count(ModeKind::Kinematic), 3, "{shown}");
    assert_eq!(count(ModeKind::Heading), 1, "{shown}");
    assert_eq!(count(ModeKind::QuaternionNorm), 1, "{shown}");
    for k in [
        ModeKind::ShortPeriod,
        ModeKind::Phugoid,
        ModeKind::RollSubsidence,
        ModeKind::Spiral,
        ModeKind::DutchRoll,
    ] {
        assert!(count(k.clone()) >= 1, "no {k}:\n{shown}");
    }
}

/// The table and the files of a linearization (the library tail-sitter as A, C = I).
#[test]
fn the_files_hold_the_matrices_modes_and_point() {
    let (a, states, x0) = library_cruise();
    let modes = vtol::linearize::name_modes(&eigen_decomposition(&a), &states, &x0);
    let model = StateSpace::new(
        a,
        DMatrix::zeros(13, 0),
        DMatrix::identity(13, 13),
        DMatrix::zeros(13, 0),
    )
    .unwrap();
    let lin = vtol::linearize::Linearization {
        target: PathBuf::from("library"),
        name: "honghu".into(),
        point: "level:18".into(),
        start_values: vec![("velocity[1]".into(), Value::Real(18.0))],
        states: states.clone(),
        inputs: Vec::new(),
        outputs: states.clone(),
        state_values: x0.to_vec(),
        input_values: Vec::new(),
        output_values: x0.to_vec(),
        eigen: eigen_decomposition(&model.a),
        model,
        modes,
    };
    let table = vtol::linearize::write::table(&lin);
    eprintln!("{table}");
    assert!(
        table.contains("dutch roll") && table.contains(" ± "),
        "{table}"
    );
    let dir = tempfile::tempdir().unwrap();
    vtol::linearize::write::write_all(&lin, dir.path()).unwrap();
    let eig = std::fs::read_to_string(dir.path().join("eigenvalues.csv")).unwrap();
    assert!(
        eig.starts_with(vtol::linearize::write::MODES_HEADER),
        "{eig}"
    );
    assert_eq!(eig.lines().count(), 1 + lin.modes.len());
    let a_csv = std::fs::read_to_string(dir.path().join("A.csv")).unwrap();
    assert!(a_csv.starts_with("A,dynamics.position[1],"), "{a_csv}");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("linearization.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(json["eigenvalues"].as_array().unwrap().len(), 13);
    assert_eq!(json["A"].as_array().unwrap().len(), 13);
    assert!(
        json["modes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m["name"] == "short period")
    );
    assert_eq!(
        json["operating_point"]["states"]["dynamics.velocity[1]"],
        18.0
    );
}

/// Enabled once the plant's units provide `fmi2GetDirectionalDerivative`: the closed plant
/// (dynamics, aero, wind) at cruise has the classical modes of the library model above.
#[test]
fn tailsitter_plant_linearizes_to_the_classical_modes() {
    let ssd = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/systems/tailsitter_plant.ssd");
    let options = LinearizeOptions {
        at: OperatingPoint::Named(NamedPoint::Level(18.0)),
        set: Vec::new(),
    };
    let lin = linearize(&ssd, &options).unwrap();
    assert!(
        lin.inputs.iter().any(|n| n == "dynamics.thrust"),
        "{:?}",
        lin.inputs
    );
    assert!(
        !lin.inputs.iter().any(|n| n == "dynamics.aero_force[1]"),
        "connected"
    );
    assert_eq!(lin.model.c.nrows(), lin.outputs.len());
    let kinds: Vec<ModeKind> = lin.modes.iter().map(|m| m.kind.clone()).collect();
    for k in [
        ModeKind::ShortPeriod,
        ModeKind::Phugoid,
        ModeKind::RollSubsidence,
        ModeKind::DutchRoll,
        ModeKind::Heading,
    ] {
        assert!(
            kinds.contains(&k),
            "no {k}:\n{}",
            vtol::linearize::write::table(&lin)
        );
    }
}

/// The tail-sitter hovering: the aerodynamic loads of Lu et al. eq. (3)–(5) scale with V and
/// V², so at zero airspeed they and their derivatives vanish, and the plant is a chain of
/// integrators from thrust and torque to position: every eigenvalue is 0.
#[test]
fn tailsitter_plant_in_hover_is_a_chain_of_integrators() {
    let ssd = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/systems/tailsitter_plant.ssd");
    let options = LinearizeOptions {
        at: OperatingPoint::Named(NamedPoint::Hover),
        set: Vec::new(),
    };
    let lin = linearize(&ssd, &options).unwrap();
    assert_eq!(lin.modes.iter().filter(|m| m.pair).count(), 0);
    for m in &lin.modes {
        assert_eq!(
            m.eigen.value.norm(),
            0.0,
            "{}",
            vtol::linearize::write::table(&lin)
        );
    }
}

/// The annular-wing plant (rigid body, motors, wing, propellers) hovering: four motor lags at
/// the white vehicle's 37 ms motor time constant, a heave subsidence, and the rotorcraft's
/// unstable hover oscillation in each horizontal axis (the loop the cascade closes).
#[test]
fn annular_plant_in_hover_has_motor_lags_heave_and_hover_oscillations() {
    let ssd =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/systems/annular_plant.ssd");
    let options = LinearizeOptions {
        at: OperatingPoint::Named(NamedPoint::AnnularHover),
        set: Vec::new(),
    };
    let lin = linearize(&ssd, &options).unwrap();
    let table = vtol::linearize::write::table(&lin);
    let of = |k: ModeKind| lin.modes.iter().filter(move |m| m.kind == k);
    let lags: Vec<f64> = of(ModeKind::RotorLag)
        .map(|m| -1.0 / m.eigen.value.re)
        .collect();
    assert_eq!(lags.len(), 4, "{table}");
    for tau in lags {
        assert!(
            (tau - 0.037).abs() < 0.002,
            "motor time constant {tau} s\n{table}"
        );
    }
    let heave: Vec<_> = of(ModeKind::HeaveSubsidence).collect();
    assert!(heave.len() == 1 && heave[0].eigen.value.re < 0.0, "{table}");
    let oscillations: Vec<_> = of(ModeKind::HoverOscillation).collect();
    assert_eq!(oscillations.len(), 2, "{table}");
    for m in oscillations {
        assert!(
            m.pair && m.eigen.value.re > 0.0 && m.eigen.value.im != 0.0,
            "{table}"
        );
    }
}
