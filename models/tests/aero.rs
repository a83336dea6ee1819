//! Tail-sitter aerodynamics: table, interpolation, air data and forces (Lu et al. eq. (3)–(11)).

use std::f64::consts::PI;

use approx::assert_relative_eq;
use nalgebra::{UnitQuaternion, Vector3};
use num_dual::{Dual2_64, Dual64};
use vtol_models::tailsitter_aero::{
    AeroError, AeroParams, AeroTable, EnvelopeModel, HONGHU_TABLE_CSV, TailsitterAero, air_data,
    honghu_alpha_grid, honghu_table_csv,
};

const DEG: f64 = PI / 180.0;

fn table() -> AeroTable {
    AeroTable::honghu()
}

/// α samples: knots, midpoints and odd points over more than one period.
fn alpha_samples() -> Vec<f64> {
    (-400..=400).map(|k| k as f64 * 0.47 * DEG).collect()
}

#[test]
fn committed_csv_equals_generator() {
    let generated = honghu_table_csv();
    assert!(
        generated == HONGHU_TABLE_CSV,
        "models/data/honghu_aero.csv is stale: run `cargo run -p vtol-models --example \
         gen_honghu_aero`"
    );
}

#[test]
fn default_grid_resolution() {
    let a = honghu_alpha_grid();
    assert_eq!((a[0], *a.last().unwrap()), (-180.0, 180.0));
    for w in a.windows(2) {
        let step = w[1] - w[0];
        let inner = w[0] >= -30.0 && w[1] <= 30.0;
        assert!(step <= if inner { 1.0 } else { 2.0 }, "{w:?}");
    }
    let t = table();
    assert_eq!(t.data().beta_deg.first(), Some(&-90.0));
    assert_eq!(t.data().beta_deg.last(), Some(&90.0));
}

#[test]
fn symmetry_eq_10_11_holds_exactly() {
    let t = table();
    let betas: Vec<f64> = (0..=90).map(|k| k as f64 * 1.03 * DEG).collect();
    for &a in &alpha_samples() {
        let c0 = t.coefficients(a, 0.0);
        assert_eq!(c0.side, 0.0, "C_Y(α, 0) at α = {a}");
        assert_eq!(c0.roll, 0.0);
        assert_eq!(c0.yaw, 0.0);
        for &b in &betas {
            let (p, m) = (t.coefficients(a, b), t.coefficients(a, -b));
            assert_eq!(p.lift, m.lift, "C_L even in β at α = {a}, β = {b}");
            assert_eq!(p.drag, m.drag, "C_D even");
            assert_eq!(p.pitch, m.pitch, "C_m even");
            assert_eq!(p.side, -m.side, "C_Y odd");
            assert_eq!(p.roll, -m.roll, "C_l odd");
            assert_eq!(p.yaw, -m.yaw, "C_n odd");
        }
        // (11a): ∂C_L/∂β = ∂C_D/∂β = 0 at β = 0, so (11b): ∂c/∂β = [0, ∂c_y/∂β, 0].
        let h = 1e-6;
        let (p, m) = (t.coefficients(a, h), t.coefficients(a, -h));
        assert_eq!((p.lift - m.lift) / (2.0 * h), 0.0);
        assert_eq!((p.drag - m.drag) / (2.0 * h), 0.0);
        let dcy = (p.side - m.side) / (2.0 * h);
        let lon = t.longitudinal(a);
        assert!(
            (dcy - lon.dc_y_dbeta).abs() < 1e-6,
            "{dcy} vs {}",
            lon.dc_y_dbeta
        );
        assert!(lon.dc_y_dbeta < 0.0, "side force opposes sideslip");
    }
}

#[test]
fn moment_signs_are_stable() {
    let t = table();
    // Static pitch stability about the CG with C_m(0) = 0.
    assert_eq!(t.coefficients(0.0, 0.0).pitch, 0.0);
    assert!(t.coefficients(5.0 * DEG, 0.0).pitch < 0.0);
    assert!(t.coefficients(-5.0 * DEG, 0.0).pitch > 0.0);
    // Dihedral effect and weathercock for wind from the right (β > 0).
    let c = t.coefficients(5.0 * DEG, 10.0 * DEG);
    assert!(c.roll < 0.0 && c.yaw > 0.0 && c.side < 0.0, "{c:?}");
    // Zero lift at α = 0, symmetric lift curve (inverted flight).
    assert_eq!(t.coefficients(0.0, 0.0).lift, 0.0);
    assert_eq!(
        t.coefficients(8.0 * DEG, 0.0).lift,
        -t.coefficients(-8.0 * DEG, 0.0).lift
    );
}

#[test]
fn lift_curve_shape() {
    let t = table();
    let cl = |a: f64| t.coefficients(a * DEG, 0.0).lift;
    // Pre-stall slope ≈ Helmbold (the renormalized blend vanishes at α = 0).
    let slope = (cl(2.0) - cl(-2.0)) / (4.0 * DEG);
    assert!(
        (slope - vtol_models::honghu::LIFT_SLOPE).abs() < 0.05,
        "{slope}"
    );
    // Gentle stall: the lift keeps high values post-stall (Lu et al. Fig. 2), a plateau
    // C_L ≥ 1 from 20° to 45° with its maximum inside, and never above the attached line.
    let (cl_max, a_max) = (0..=900)
        .map(|k| (cl(k as f64 * 0.1), k as f64 * 0.1))
        .fold((0.0, 0.0), |m, v| if v.0 > m.0 { v } else { m });
    println!("C_L,max = {cl_max:.4} at {a_max:.1}°");
    assert!((20.0..=40.0).contains(&a_max), "stall at {a_max}°");
    assert!((1.0..1.4).contains(&cl_max), "C_L,max {cl_max}");
    for k in 20..=45 {
        let a = k as f64;
        assert!(cl(a) >= 1.0 && cl(a) <= cl_max, "C_L({a}°) = {}", cl(a));
    }
    for k in 1..=30 {
        let a = k as f64;
        assert!(
            cl(a) <= vtol_models::honghu::LIFT_SLOPE * a * DEG,
            "C_L({a}°) above the line"
        );
    }
    // Flat plate well past stall: C_L → 2 sin α cos α.
    for k in 35..=90 {
        let a = 2.0 * k as f64;
        let plate = (2.0 * a * DEG).sin();
        assert!(
            (cl(a) - plate).abs() < 0.005,
            "C_L({a}°) = {} vs {plate}",
            cl(a)
        );
    }
    // Drag C_D0 + C_D90 sin²α past stall: at 90° exactly their sum.
    assert_relative_eq!(
        t.coefficients(90.0 * DEG, 0.0).drag,
        vtol_models::honghu::ZERO_LIFT_DRAG + vtol_models::honghu::NORMAL_DRAG,
        epsilon = 1e-4
    );
    assert_relative_eq!(
        t.coefficients(0.0, 0.0).drag,
        vtol_models::honghu::ZERO_LIFT_DRAG,
        epsilon = 1e-6
    );
}

/// `G(α) = C_L + C_D tan α = −c_z / cos α` and `G′(α)` from the table's spline (eq. (22) with
/// γ = 90°: `h cos α + c_z = 0` ⇔ `G(α) = h`).
fn level_function(t: &AeroTable, a: f64) -> (f64, f64) {
    let l = t.longitudinal(a);
    let (s, c) = a.sin_cos();
    (-l.c_z / c, -(l.dc_z * c + l.c_z * s) / (c * c))
}

#[test]
fn level_flight_function_is_strictly_increasing() {
    // The design requirement of the Hong Hu stall tuning (models/src/honghu.rs): G′ > 0 on
    // (0°, 90°), so the level trim G(α) = h has exactly one root for every airspeed, and with
    // margin (G′ ≥ 1/rad keeps the trim α(V) moving by < 1° per 0.1 m/s, see the trim tests).
    let t = table();
    let model = EnvelopeModel::honghu();
    let (mut min, mut at) = (f64::INFINITY, 0.0);
    for k in 1..9000 {
        let a = k as f64 * 0.01 * DEG;
        let (g, dg) = level_function(&t, a);
        let (gm, dgm) = level_function(&t, -a);
        // Odd in α: the inverted branch mirrors exactly.
        assert!((gm + g).abs() < 1e-12 && (dgm - dg).abs() < 1e-9, "at {a}");
        assert!(dg > 0.0, "G′({}°) = {dg}", a / DEG);
        if dg < min {
            (min, at) = (dg, a);
        }
        // The spline reproduces the generating model.
        assert!(
            (g - model.level_function(a)).abs() < 2e-4 * (1.0 + g),
            "G({}°) = {g} vs {}",
            a / DEG,
            model.level_function(a)
        );
    }
    let (model_min, model_at) = model.level_slope_min();
    println!(
        "min G′ on (0°, 90°): table {min:.4} /rad at {:.2}°, model {model_min:.4} /rad at {:.2}°",
        at / DEG,
        model_at / DEG
    );
    assert!(min >= 1.0, "min G′ = {min} at {}°", at / DEG);
    assert!((min - model_min).abs() < 0.02);
    // G runs from 0 to ∞: a root exists for every h > 0.
    assert_eq!(level_function(&t, 0.0).0, 0.0);
    assert!(level_function(&t, 89.99 * DEG).0 > 1000.0);
}

#[test]
fn force_and_moment_vanish_at_zero_airspeed() {
    let aero = TailsitterAero::honghu();
    let q = UnitQuaternion::from_euler_angles(0.3, -0.7, 2.0);
    let w = Vector3::new(3.0, -1.0, 2.0);
    let v = Vector3::new(1.0, 2.0, -3.0);
    let out = aero.evaluate(&v, &q, &Vector3::new(5.0, -2.0, 1.0), &v);
    assert_eq!(out.force_body, Vector3::zeros());
    assert_eq!(out.moment_body, Vector3::zeros());
    assert_eq!(
        (out.air.angle_of_attack, out.air.sideslip, out.air.airspeed),
        (0.0, 0.0, 0.0)
    );
    let out = aero.evaluate(&Vector3::zeros(), &q, &w, &Vector3::zeros());
    assert_eq!(out.force_body, Vector3::zeros());
    assert_eq!(out.moment_body, Vector3::zeros());
    // Tiny airspeed: finite and tiny (force ~ V², damping ~ V).
    for tiny in [1e-300, 1e-150, 1e-12] {
        let out = aero.evaluate(&Vector3::new(tiny, tiny, -tiny), &q, &w, &Vector3::zeros());
        assert!(
            out.force_body
                .iter()
                .chain(out.moment_body.iter())
                .all(|x| x.is_finite())
        );
        assert!(
            out.force_body.norm() < 1e-20 && out.moment_body.norm() < 1e-10,
            "{tiny}"
        );
        assert!(out.air.angle_of_attack.is_finite() && out.air.sideslip.is_finite());
    }
}

#[test]
fn air_data_for_known_attitudes() {
    let level = UnitQuaternion::identity();
    let none = Vector3::zeros();
    // Nose into the wind.
    let a = air_data(&Vector3::new(15.0, 0.0, 0.0), &level, &none);
    assert_eq!(
        (a.angle_of_attack, a.sideslip, a.airspeed),
        (0.0, 0.0, 15.0)
    );
    // Nose into a 5 m/s head wind while hovering in place.
    let a = air_data(&none, &level, &Vector3::new(-5.0, 0.0, 0.0));
    assert_eq!((a.angle_of_attack, a.sideslip, a.airspeed), (0.0, 0.0, 5.0));
    // Pitched up 10° in level flight: α = 10°.
    let up10 = UnitQuaternion::from_euler_angles(0.0, 10.0 * DEG, 0.0);
    let a = air_data(&Vector3::new(15.0, 0.0, 0.0), &up10, &none);
    assert_relative_eq!(a.angle_of_attack, 10.0 * DEG, epsilon = 1e-14);
    assert_relative_eq!(a.sideslip, 0.0, epsilon = 1e-14);
    // Wind from the right (blowing west) while flying north: β > 0.
    let a = air_data(
        &Vector3::new(10.0, 0.0, 0.0),
        &level,
        &Vector3::new(0.0, -10.0, 0.0),
    );
    assert_relative_eq!(a.sideslip, 45.0 * DEG, epsilon = 1e-14);
    assert_relative_eq!(a.angle_of_attack, 0.0, epsilon = 1e-14);
    // Pure lateral airflow: β = 90°, α = 0 (no NaN).
    let a = air_data(&Vector3::new(0.0, 3.0, 0.0), &level, &none);
    assert_relative_eq!(a.sideslip, 90.0 * DEG, epsilon = 1e-14);
    assert_eq!(a.angle_of_attack, 0.0);
    // Hover attitude (x_b up), climbing: α = 0; descending: flow from the tail, α = 180°.
    let hover = UnitQuaternion::from_euler_angles(0.0, 90.0 * DEG, 0.0);
    let a = air_data(&Vector3::new(0.0, 0.0, -2.0), &hover, &none);
    assert_relative_eq!(a.angle_of_attack, 0.0, epsilon = 1e-12);
    let a = air_data(&Vector3::new(0.0, 0.0, 2.0), &hover, &none);
    assert_relative_eq!(a.angle_of_attack.abs(), PI, epsilon = 1e-12);
    // Hover attitude in forward flight north (belly first): α = 90°.
    let a = air_data(&Vector3::new(5.0, 0.0, 0.0), &hover, &none);
    assert_relative_eq!(a.angle_of_attack, 90.0 * DEG, epsilon = 1e-12);
    // Flying backwards: α = ±180° (full atan2 range).
    let a = air_data(&Vector3::new(-5.0, 0.0, 0.0), &level, &none);
    assert_relative_eq!(a.angle_of_attack.abs(), PI, epsilon = 1e-15);
    // Body-frame airspeed is Rᵀ v_a.
    let q = UnitQuaternion::from_euler_angles(0.2, 0.3, -1.0);
    let v = Vector3::new(4.0, -2.0, 1.0);
    let a = air_data(&v, &q, &none);
    assert_relative_eq!(q * a.airspeed_body, v, epsilon = 1e-14);
}

#[test]
fn force_directions_match_eq_3() {
    let aero = TailsitterAero::honghu();
    let p = aero.params;
    let none = Vector3::zeros();
    for (alpha_deg, beta_deg) in [
        (0.0, 0.0),
        (8.0, 0.0),
        (20.0, 0.0),
        (-35.0, 0.0),
        (120.0, 0.0),
        (8.0, 12.0),
        (-60.0, -25.0),
    ] {
        let (alpha, beta) = (alpha_deg * DEG, beta_deg * DEG);
        let speed = 17.0;
        // Attitude so that the body sees (α, β): v_a^B = V (cos α cos β, sin β, sin α cos β).
        let vb = speed
            * Vector3::new(
                alpha.cos() * beta.cos(),
                beta.sin(),
                alpha.sin() * beta.cos(),
            );
        let q = UnitQuaternion::from_euler_angles(0.4, -0.2, 1.1);
        let out = aero.evaluate(&(q * vb), &q, &none, &none);
        assert_relative_eq!(out.air.angle_of_attack, alpha, epsilon = 1e-12);
        assert_relative_eq!(out.air.sideslip, beta, epsilon = 1e-12);
        let c = aero.table.coefficients(alpha, beta);
        let qs = 0.5 * p.air_density * speed * speed * p.wing_area;
        let f = out.force_body;
        // Drag opposes the airspeed (its x–z part), side force along y_b.
        assert_relative_eq!(
            f.dot(&vb),
            qs * speed * (-c.drag * beta.cos() + c.side * beta.sin()),
            max_relative = 1e-12,
            epsilon = 1e-12
        );
        // Lift perpendicular to v_a in the x–z plane.
        let lift_dir = Vector3::new(alpha.sin(), 0.0, -alpha.cos());
        assert_relative_eq!(f.dot(&lift_dir), qs * c.lift, epsilon = 1e-11);
        assert_relative_eq!(f.y, qs * c.side, epsilon = 1e-12);
        // Moments without rates: q S [b C_l, c̄ C_m, b C_n].
        let m = out.moment_body;
        assert_relative_eq!(m.x, qs * p.span * c.roll, epsilon = 1e-12);
        assert_relative_eq!(m.y, qs * p.mean_chord * c.pitch, epsilon = 1e-12);
        assert_relative_eq!(m.z, qs * p.span * c.yaw, epsilon = 1e-12);
    }
    // Nose into the wind: pure drag along −x_b.
    let out = aero.evaluate(
        &Vector3::new(18.0, 0.0, 0.0),
        &UnitQuaternion::identity(),
        &none,
        &none,
    );
    assert!(out.force_body.x < 0.0);
    assert_eq!((out.force_body.y, out.force_body.z), (0.0, 0.0));
    // Positive α lifts (−z_b).
    let up = UnitQuaternion::from_euler_angles(0.0, 8.0 * DEG, 0.0);
    assert!(
        aero.evaluate(&Vector3::new(18.0, 0.0, 0.0), &up, &none, &none)
            .force_body
            .z
            < 0.0
    );
}

#[test]
fn rate_damping_opposes_rotation() {
    let aero = TailsitterAero::honghu();
    let p = aero.params;
    let none = Vector3::zeros();
    let v = Vector3::new(12.0, 0.0, 0.0);
    let q = UnitQuaternion::identity();
    let still = aero.evaluate(&v, &q, &none, &none).moment_body;
    let w = Vector3::new(1.0, -2.0, 0.5);
    let m = aero.evaluate(&v, &q, &w, &none).moment_body - still;
    let d = 0.5 * p.air_density * 12.0 * p.wing_area;
    assert_relative_eq!(
        m.x,
        d * 0.5 * p.span.powi(2) * p.roll_damping * w.x,
        epsilon = 1e-12
    );
    assert_relative_eq!(
        m.y,
        d * 0.5 * p.mean_chord.powi(2) * p.pitch_damping * w.y,
        epsilon = 1e-12
    );
    assert_relative_eq!(
        m.z,
        d * 0.5 * p.span.powi(2) * p.yaw_damping * w.z,
        epsilon = 1e-12
    );
    assert!(m.x < 0.0 && m.y > 0.0 && m.z < 0.0);
}

/// Left and right limits at `a` of value, ∂/∂α and ∂²/∂α² of c_x and c_z.
fn one_sided(t: &AeroTable, a: f64, eps: f64) -> ([f64; 6], [f64; 6]) {
    let pick = |x: f64| {
        let l = t.longitudinal(x);
        [l.c_x, l.c_z, l.dc_x, l.dc_z, l.d2c_x, l.d2c_z]
    };
    (pick(a - eps), pick(a + eps))
}

#[test]
fn continuity_across_knots_and_the_wrap() {
    let t = table();
    let eps = 1e-10;
    for k in honghu_alpha_grid() {
        let (l, r) = one_sided(&t, k * DEG, eps);
        for (n, (a, b)) in l.iter().zip(&r).enumerate() {
            let tol = [1e-8, 1e-8, 1e-6, 1e-6, 1e-4, 1e-4][n];
            assert!((a - b).abs() < tol, "knot {k}°, quantity {n}: {a} vs {b}");
        }
    }
    // Across ±180°: left limit at 180° equals right limit at −180°.
    let left = t.longitudinal(PI - eps);
    let right = t.longitudinal(-PI + eps);
    assert!((left.c_x - right.c_x).abs() < 1e-8);
    assert!((left.c_z - right.c_z).abs() < 1e-8);
    assert!((left.dc_x - right.dc_x).abs() < 1e-6 && (left.dc_z - right.dc_z).abs() < 1e-6);
    assert!((left.d2c_x - right.d2c_x).abs() < 1e-4 && (left.d2c_z - right.d2c_z).abs() < 1e-4);
    // Wrapping: α and α ± 2π give the same coefficients.
    for a in [0.3, 2.9, -3.1, PI] {
        let (x, y) = (t.longitudinal(a), t.longitudinal(a + 2.0 * PI));
        assert!((x.c_z - y.c_z).abs() < 1e-12 && (x.d2c_x - y.d2c_x).abs() < 1e-9);
        let (x, y) = (t.coefficients(a, 0.2), t.coefficients(a - 4.0 * PI, 0.2));
        assert!((x.lift - y.lift).abs() < 1e-12 && (x.yaw - y.yaw).abs() < 1e-12);
    }
    // The 2-D interpolant is continuous in α and β off the knots too.
    for &a in &alpha_samples() {
        for b in [3.0, 7.5, 33.0, 80.0] {
            let (l, r) = (
                t.coefficients(a - eps, b * DEG),
                t.coefficients(a + eps, b * DEG),
            );
            assert!((l.lift - r.lift).abs() < 1e-8 && (l.drag - r.drag).abs() < 1e-8);
        }
    }
    for b in [-60.0, -5.0, 0.0, 5.0, 30.0] {
        let (l, r) = (
            t.coefficients(0.3, b * DEG - eps),
            t.coefficients(0.3, b * DEG + eps),
        );
        assert!(
            (l.side - r.side).abs() < 1e-8 && (l.lift - r.lift).abs() < 1e-8,
            "β knot {b}"
        );
    }
}

#[test]
fn longitudinal_derivatives_match_finite_differences() {
    let t = table();
    for &a in &alpha_samples() {
        let l = t.longitudinal(a);
        let h = 1e-5;
        let (p, m) = (t.longitudinal(a + h), t.longitudinal(a - h));
        let scale = 1.0 + l.dc_x.abs().max(l.dc_z.abs());
        assert!(
            ((p.c_x - m.c_x) / (2.0 * h) - l.dc_x).abs() < 1e-6 * scale,
            "dc_x at {a}"
        );
        assert!(
            ((p.c_z - m.c_z) / (2.0 * h) - l.dc_z).abs() < 1e-6 * scale,
            "dc_z at {a}"
        );
        let scale2 = 1.0 + l.d2c_x.abs().max(l.d2c_z.abs());
        assert!(
            ((p.dc_x - m.dc_x) / (2.0 * h) - l.d2c_x).abs() < 1e-5 * scale2,
            "d2c_x at {a}"
        );
        assert!(
            ((p.dc_z - m.dc_z) / (2.0 * h) - l.d2c_z).abs() < 1e-5 * scale2,
            "d2c_z at {a}"
        );
        let h2 = 1e-4;
        let (p2, m2) = (t.longitudinal(a + h2), t.longitudinal(a - h2));
        let fd2 = (p2.c_z - 2.0 * l.c_z + m2.c_z) / (h2 * h2);
        assert!(
            (fd2 - l.d2c_z).abs() < 1e-3 * scale2,
            "second difference of c_z at {a}"
        );
        // c_x, c_z from C_L, C_D (eq. (7b), (7d)).
        let c = t.coefficients(a, 0.0);
        let (s, co) = a.sin_cos();
        assert!((l.c_x - (-c.drag * co + c.lift * s)).abs() < 1e-12);
        assert!((l.c_z - (-c.drag * s - c.lift * co)).abs() < 1e-12);
        assert!((l.lift - c.lift).abs() < 1e-12 && (l.drag - c.drag).abs() < 1e-12);
    }
}

#[test]
fn generic_longitudinal_matches_and_differentiates() {
    let t = table();
    for &a in &alpha_samples() {
        let l = t.longitudinal(a);
        let (cx, cz) = t.longitudinal_generic(a);
        assert!(
            (cx - l.c_x).abs() < 1e-13 && (cz - l.c_z).abs() < 1e-13,
            "at {a}"
        );
        let (cx, cz) = t.longitudinal_generic(Dual64::new(a, 1.0));
        assert!((cx.re - l.c_x).abs() < 1e-13);
        assert!(
            (cx.eps - l.dc_x).abs() < 1e-10 && (cz.eps - l.dc_z).abs() < 1e-10,
            "at {a}"
        );
        let (cx, cz) = t.longitudinal_generic(Dual2_64::new(a, 1.0, 0.0));
        assert!((cx.v1 - l.dc_x).abs() < 1e-10 && (cz.v1 - l.dc_z).abs() < 1e-10);
        assert!(
            (cx.v2 - l.d2c_x).abs() < 1e-8 && (cz.v2 - l.d2c_z).abs() < 1e-8,
            "at {a}"
        );
    }
}

/// The committed CSV with its data lines edited by `edit` (gets 1-based line numbers).
fn edited(edit: impl Fn(usize, &str) -> Option<String>) -> String {
    let mut out = String::new();
    for (k, line) in HONGHU_TABLE_CSV.lines().enumerate() {
        if let Some(l) = edit(k + 1, line) {
            out.push_str(&l);
            out.push('\n');
        }
    }
    out
}

fn line_of(prefix: &str) -> usize {
    HONGHU_TABLE_CSV
        .lines()
        .position(|l| l.starts_with(prefix))
        .unwrap()
        + 1
}

fn csv_error(text: &str) -> (usize, String) {
    let (line, _, expected) = csv_error_at(text);
    (line, expected)
}

/// Line, column and what was expected of a CSV error.
fn csv_error_at(text: &str) -> (usize, usize, String) {
    match AeroTable::from_csv(text) {
        Err(AeroError::Csv {
            line,
            column,
            expected,
        }) => (line, column, expected),
        other => panic!("expected a CSV error, got {other:?}"),
    }
}

#[test]
fn csv_errors_name_the_line() {
    let header = line_of("alpha_deg");
    // Missing column.
    let text = edited(|n, l| {
        Some(if n == header {
            "alpha_deg,beta_deg,CL,CD,CY,Cl,Cm".into()
        } else {
            l.into()
        })
    });
    let (line, msg) = csv_error(&text);
    assert_eq!(line, header);
    assert!(msg.contains("missing column(s) Cn"), "{msg}");
    let err = AeroTable::from_csv(&text).unwrap_err().to_string();
    assert!(
        err.contains(&format!("line {header}, column 34: expected")),
        "{err}"
    );
    // A data row with a field missing.
    let row = line_of("13,5,");
    let (line, msg) = csv_error(&edited(|n, l| {
        Some(if n == row {
            l.rsplit_once(',').unwrap().0.into()
        } else {
            l.into()
        })
    }));
    assert_eq!(line, row);
    assert!(msg.contains("found 7"), "{msg}");
    // Ragged grid: one row missing in the α = 13° block (the next row moves up to `row`).
    let (line, msg) = csv_error(&edited(|n, l| (n != row).then(|| l.into())));
    assert_eq!(line, row);
    assert!(
        msg.contains("beta_deg 5 at alpha_deg 13") && msg.contains("value 9"),
        "{msg}"
    );
    assert!(msg.contains("rectangular grid"), "{msg}");
    // NaN and garbage.
    let set_field = |l: &str, k: usize, v: &str| {
        let mut f: Vec<&str> = l.split(',').collect();
        f[k] = v;
        f.join(",")
    };
    let (line, msg) = csv_error(&edited(|n, l| {
        Some(if n == row {
            set_field(l, 2, "NaN")
        } else {
            l.into()
        })
    }));
    assert_eq!(line, row);
    assert_eq!(msg, "a finite number in column CL");
    let (line, msg) = csv_error(&edited(|n, l| {
        Some(if n == row {
            set_field(l, 3, "0.2x")
        } else {
            l.into()
        })
    }));
    assert_eq!(line, row);
    assert_eq!(msg, "a number in column CD");
    let (line, msg) = csv_error(&edited(|n, l| {
        Some(if n == row {
            format!("{},nan", l.rsplit_once(',').unwrap().0)
        } else {
            l.into()
        })
    }));
    assert_eq!(line, row);
    assert_eq!(msg, "a finite number in column Cn");
    // Not covering ±180°: drop the −180° block.
    let (line, msg) = csv_error(&edited(|_, l| (!l.starts_with("-180,")).then(|| l.into())));
    assert_eq!(line, header + 1);
    assert!(msg.contains("-180") && msg.contains("180"), "{msg}");
    // Drop the +180° block.
    let (line, msg) = csv_error(&edited(|_, l| (!l.starts_with("180,")).then(|| l.into())));
    assert_eq!(line, line_of("178,-90,"));
    assert!(msg.contains("to run from -180 to 180"), "{msg}");
    // Unsorted α: swap two blocks' α labels.
    let (line, msg) = csv_error(&edited(|_, l| {
        Some(if let Some(rest) = l.strip_prefix("13,") {
            format!("11,{rest}")
        } else {
            l.into()
        })
    }));
    assert_eq!(line, line_of("13,-90,"));
    assert!(
        msg.contains("alpha_deg greater than") && msg.contains("sorted"),
        "{msg}"
    );
    // The wrap rows disagree.
    let last = line_of("180,0,");
    let (line, msg) = csv_error(&edited(|n, l| {
        Some(if n == last {
            set_field(l, 3, "0.250000")
        } else {
            l.into()
        })
    }));
    assert_eq!(line, last);
    assert!(msg.contains("CD") && msg.contains("wraps"), "{msg}");
    // No header at all.
    let (_, msg) = csv_error("# nothing\n1,2,3,4,5,6,7,8\n");
    assert!(msg.contains("header"), "{msg}");
}

/// A file that is not a coefficient table is refused at its first wrong line and column, and
/// the error quotes none of it: it may be any file the user pointed at by mistake.
#[test]
fn hostile_files_are_refused_without_quoting_them() {
    let passwd =
        "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
    let binary: String = (0u8..=255).map(char::from).chain(['\0'; 64]).collect();
    let huge_line = "SECRET".repeat(4 << 20);
    let huge_commas = format!("SECRET{}", ",".repeat(32 << 20));
    let environ = "HOME=/root\0PATH=/usr/bin\0TOKEN=SECRET\0";
    for (what, text, secrets) in [
        ("passwd", passwd, &["root", "x:0:0", "bash", "daemon"][..]),
        ("binary", binary.as_str(), &["\0", "\u{1}", "\u{ff}"][..]),
        ("huge line", huge_line.as_str(), &["SECRET"][..]),
        (
            "huge line of commas",
            huge_commas.as_str(),
            &["SECRET", ",,"][..],
        ),
        ("environ", environ, &["HOME", "TOKEN", "SECRET", "/usr"][..]),
    ] {
        let (line, column, expected) = csv_error_at(text);
        assert_eq!((line, column), (1, 1), "{what}");
        let message = AeroTable::from_csv(text).unwrap_err().to_string();
        assert!(message.len() < 200, "{what}: {} characters", message.len());
        assert!(
            expected.starts_with("the header line `alpha_deg,"),
            "{what}: {expected}"
        );
        for secret in secrets {
            assert!(
                !message.contains(secret),
                "{what}: {message:?} quotes {secret:?}"
            );
        }
    }
    // A table whose header is right but whose data is not: the column is found, the text not
    // quoted.
    let header = "alpha_deg,beta_deg,CL,CD,CY,Cl,Cm,Cn";
    let (line, column, expected) = csv_error_at(&format!("{header}\n0, 0,SECRET,0,0,0,0,0\n"));
    assert_eq!(
        (line, column, expected.as_str()),
        (2, 6, "a number in column CL")
    );
    let (line, column, expected) = csv_error_at(&format!(
        "# comment\n\n{header},SECRET\n-180,0,0,0,0,0,0,0\n"
    ));
    assert_eq!((line, column), (3, 38));
    assert!(!expected.contains("SECRET"), "{expected}");
    let (line, column, expected) = csv_error_at(&format!("{header}\n0,0,0,0,0,0,0,0,SECRET\n"));
    assert_eq!((line, column), (2, 17));
    assert!(expected.ends_with("found more than 8"), "{expected}");
    let (line, column, expected) = csv_error_at(&format!("{header}\n0,0,0\n"));
    assert_eq!((line, column), (2, 6));
    assert!(expected.ends_with("found 3"), "{expected}");
    // A header and nothing else: the rows are expected after the last line.
    assert_eq!(
        csv_error_at(&format!("{header}\n")),
        (2, 1, "data rows after the header".to_string())
    );
}

#[test]
fn grid_round_trip_and_errors() {
    let t = table();
    let back = AeroTable::try_from(t.data().clone()).unwrap();
    for &a in &alpha_samples() {
        assert_eq!(back.coefficients(a, 0.1), t.coefficients(a, 0.1));
    }
    let mut bad = t.data().clone();
    bad.coefficients[40][1] = f64::INFINITY;
    let err = AeroTable::try_from(bad).unwrap_err().to_string();
    assert!(err.contains("row 40") && err.contains("CD"), "{err}");
}

#[test]
fn parameter_validation_names_the_field() {
    assert!(AeroParams::honghu().validate().is_ok());
    let mut p = AeroParams::honghu();
    p.wing_area = -0.1;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("wing_area") && e.contains("-0.1"), "{e}");
    let mut p = AeroParams::honghu();
    p.air_density = f64::NAN;
    assert!(
        p.validate()
            .unwrap_err()
            .to_string()
            .contains("air_density")
    );
    let mut p = AeroParams::honghu();
    p.yaw_damping = 0.3;
    assert!(
        p.validate()
            .unwrap_err()
            .to_string()
            .contains("yaw_damping")
    );
}
