//! Continuity of the flatness reference (Lu et al. 2023, Algorithm 1) along every shipped
//! trajectory, stepped at 1 ms from the start memory as the `flatness` unit steps it: where
//! the branches meet (‖v_a‖ = v_min, γ = γ_min) the attitude moves by what ω says, ω by what
//! ω̇ says, and eq. (1b) holds with the plant's aerodynamic force. Run with `--nocapture` for
//! the figures.

mod so3;

use so3::log_rel;
use std::path::PathBuf;

use nalgebra::Vector3;
use vtol_controllers::flatness::{Branch, Flatness, FlatnessParams, Memory, Reference};
use vtol_controllers::trajectory::Trajectory;
use vtol_models::tailsitter_aero::TailsitterAero;

const DT: f64 = 1e-3;

fn shipped() -> Vec<(String, Trajectory)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/trajectories");
    let mut out: Vec<(String, Trajectory)> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "json").then(|| {
                let text = std::fs::read_to_string(&p).unwrap();
                let name = p.file_stem().unwrap().to_string_lossy().into_owned();
                (name, Trajectory::from_json(&text).unwrap())
            })
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 18, "{} trajectories", out.len());
    out
}

fn trajectory(name: &str) -> Trajectory {
    shipped().into_iter().find(|(n, _)| n == name).unwrap().1
}

/// References at 1 ms over the whole trajectory, memory carried from `memory`.
fn run(f: &Flatness, t: &Trajectory, memory: Memory) -> Vec<(f64, Reference)> {
    let mut memory = memory;
    let n = ((t.end_time() - t.start_time) / DT).round() as usize;
    (0..=n)
        .map(|k| {
            let time = t.start_time + k as f64 * DT;
            let r = f
                .transform(&t.evaluate(time), &Vector3::zeros(), &mut memory)
                .unwrap_or_else(|e| panic!("t = {time}: {e}"));
            (time, r)
        })
        .collect()
}

/// The worst sample of `‖Log(R_kᵀR_{k+1})‖/Δt − (‖ω_k‖ + ‖ω_{k+1}‖)/2`: (mismatch, t_k, step).
fn worst_rate_mismatch(refs: &[(f64, Reference)]) -> (f64, f64, f64) {
    refs.windows(2)
        .map(|w| {
            let ((t, a), (_, b)) = (&w[0], &w[1]);
            let step = log_rel(&a.rotation, &b.rotation).norm();
            let mean = 0.5 * (a.angular_velocity.norm() + b.angular_velocity.norm());
            ((step / DT - mean).abs(), *t, step)
        })
        .fold((0.0, 0.0, 0.0), |w, x| if x.0 > w.0 { x } else { w })
}

/// The worst `‖(ω_{k+1} − ω_k)/Δt − (ω̇_k + ω̇_{k+1})/2‖`, rad/s², and when.
fn worst_acceleration_mismatch(refs: &[(f64, Reference)]) -> (f64, f64) {
    refs.windows(2)
        .map(|w| {
            let ((t, a), (_, b)) = (&w[0], &w[1]);
            let fd = (b.angular_velocity - a.angular_velocity) / DT;
            let mean = 0.5 * (a.angular_acceleration + b.angular_acceleration);
            ((fd - mean).norm(), *t)
        })
        .fold((0.0, 0.0), |w, x| if x.0 > w.0 { x } else { w })
}

/// The worst residual of eq. (1b), `‖g + R (a_T e₁ + f_a/m) − p̈‖` with f_a the plant's
/// aerodynamic force at the reference state (the same model, sideslip included), and when.
fn worst_translational_residual(
    f: &Flatness,
    t: &Trajectory,
    refs: &[(f64, Reference)],
    in_blend: bool,
) -> (f64, f64) {
    let p = f.params();
    refs.iter()
        .filter(|(_, r)| (r.branch == Branch::Blend) == in_blend)
        .map(|(time, r)| {
            let fa = f
                .aero()
                .evaluate(
                    &r.velocity,
                    &r.attitude,
                    &r.angular_velocity,
                    &Vector3::zeros(),
                )
                .force_body;
            let acc = p.gravity + r.rotation * (Vector3::x() * r.thrust_accel + fa / p.mass);
            ((acc - t.evaluate(*time).acceleration).norm(), *time)
        })
        .fold((0.0, 0.0), |w, x| if x.0 > w.0 { x } else { w })
}

/// On every shipped trajectory, from [`Flatness::start_memory`]: the attitude step of every
/// 1 ms sample agrees with ω within 0.05 rad/s, ω's step with ω̇ within 1.5 rad/s² (the
/// loop's 1.1 rad/s² is in the regular branch, away from any switch), and eq. (1b) holds to
/// 2e-2 m/s² (0.15 m/s² in the blend band).
#[test]
fn reference_is_continuous_on_every_shipped_trajectory() {
    let f = Flatness::honghu();
    for (name, t) in shipped() {
        let refs = run(&f, &t, f.start_memory(&t, &Vector3::zeros()));
        let (rate, t_rate, step) = worst_rate_mismatch(&refs);
        let (acc, t_acc) = worst_acceleration_mismatch(&refs);
        let (res, t_res) = worst_translational_residual(&f, &t, &refs, false);
        let (res_blend, t_blend) = worst_translational_residual(&f, &t, &refs, true);
        let blend = refs
            .iter()
            .filter(|(_, r)| r.branch == Branch::Blend)
            .count();
        println!(
            "{name:20} |step/Δt − ω| ≤ {rate:.2e} rad/s (t {t_rate:.3} s, step {step:.2e} rad); \
             |Δω/Δt − ω̇| ≤ {acc:.2e} rad/s² (t {t_acc:.3} s); (1b) ≤ {res:.2e} m/s² (t \
             {t_res:.3} s), {res_blend:.2e} m/s² in the blend band ({blend} samples)"
        );
        assert!(
            rate <= 0.05,
            "{name}: attitude step vs ω {rate} rad/s at t = {t_rate}"
        );
        assert!(
            acc <= 1.5,
            "{name}: ω step vs ω̇ {acc} rad/s² at t = {t_acc}"
        );
        assert!(
            res <= 2e-2,
            "{name}: eq. (1b) residual {res} m/s² at t = {t_res}"
        );
        // In the blend band y_b leaves the coordinated direction, so the plant's f_a carries a
        // side force the transform's (β = 0) does not: the Wingover's long γ-blend at 90° of
        // bank shows 0.11 m/s².
        assert!(
            res_blend <= 0.15,
            "{name}: eq. (1b) residual in the blend band {res_blend} m/s² at t = {t_blend}"
        );
    }
}

/// The cause of the 0.87 rad step on `window_single` with the paper's switch (no bands, f_a
/// neglected below v_min: the transform before the blend) and the hover memory of
/// `initial_body_z` = north: the flight leaves hover 49° east of north, so when ‖v_a‖ reaches
/// v_min, (17) puts `y_b` ⊥ v_a, 49° (in yaw) from the `y_b` that (36) held ⊥ `z_b^fix`. The
/// step is that angle; with `z_b^fix` from [`Flatness::departure_body_z`] the paper's switch
/// leaves only the ≈1.4 mrad tilt of (35) neglecting f_a.
#[test]
fn window_single_step_is_the_held_yaw() {
    let t = trajectory("window_single");
    let paper = Flatness::new(
        FlatnessParams {
            v_blend: 0.0,
            gamma_blend: 0.0,
            ..FlatnessParams::honghu()
        },
        TailsitterAero::honghu(),
    )
    .unwrap();
    let hover = Memory::hover(t.initial_body_z_or_default());
    let refs = run(&paper, &t, hover);
    let k = refs
        .windows(2)
        .position(|w| w[0].1.branch == Branch::LowAirspeed && w[1].1.branch == Branch::Regular)
        .unwrap();
    let (a, b) = (&refs[k].1, &refs[k + 1].1);
    let step = log_rel(&a.rotation, &b.rotation).norm();
    let yaw = a.rotation.column(1).angle(&b.rotation.column(1));
    let v = b.velocity;
    let heading = v.y.atan2(v.x);
    println!(
        "paper switch at t = {:.3} s: step {step:.3} rad, y_b turns {yaw:.3} rad, departure \
         heading {:.1}°",
        refs[k + 1].0,
        heading.to_degrees()
    );
    assert!(
        (refs[k + 1].0 - 1.685).abs() < 2e-3,
        "t = {}",
        refs[k + 1].0
    );
    assert!((step - 0.87).abs() < 0.02, "step {step}");
    assert!(
        (step - yaw).abs() < 0.01 && (yaw - heading).abs() < 0.03,
        "{yaw} {heading}"
    );

    let z = paper.departure_body_z(&t, &Vector3::zeros(), &Vector3::x());
    let refs = run(&paper, &t, Memory::hover(z));
    let (_, _, step) = worst_rate_mismatch(&refs[..k + 10]);
    println!("paper switch with z_b^fix along the departure: step {step:.2e} rad");
    assert!(step < 2e-3, "{step}");
}

/// `departure_body_z`: upright and inverted level flights leave north, so `z_b^fix` stays
/// ±north; `window_single` leaves 49° east of north; a vertical climb keeps `initial_body_z`;
/// a flight that starts in motion keeps it.
#[test]
fn departure_body_z_follows_the_departure() {
    let f = Flatness::honghu();
    let zero = Vector3::zeros();
    let z = |name: &str| {
        let t = trajectory(name);
        f.departure_body_z(&t, &zero, &t.initial_body_z_or_default())
    };
    // Along north, less the component along v̇ − g (which leans forward as it leaves).
    let (up, inv) = (z("level_18ms"), z("inverted_transition"));
    println!("level_18ms z_b^fix {up:?}, inverted_transition {inv:?}");
    assert!(up.y.abs() < 1e-12 && up.x > 0.99, "{up:?}");
    assert!(inv.y.abs() < 1e-12 && inv.x < -0.99, "{inv:?}");
    assert!((z("vertical_climb") - Vector3::x()).norm() < 1e-12);
    assert!((z("banked_turn") - Vector3::x()).norm() < 1e-12);
    let w = z("window_single");
    let heading = w.y.atan2(w.x).to_degrees();
    println!("window_single z_b^fix {w:?}, heading {heading:.1}°");
    assert!((heading - 49.0).abs() < 1.0, "{w:?}");
}

/// In the blend band ω, ȧ_T, ω̇ and ä_T are the time derivatives of R and a_T: central
/// differences (δ = 2e-5 s) at every band sample (10 ms apart) of the planar transitions out
/// of and into hover (`level_8ms`, `inverted_transition`) to 1e-5 relative. On
/// `window_single` the band has a little sideslip (`y_b ⊥ u`, not ⊥ v_a), where N of (41)
/// carries the side-force derivative of (26) that the β = 0 force of the transform lacks
/// (as in the paper's γ branch): 1e-3 relative over its departure (t < 3 s).
#[test]
fn blend_band_rates_match_finite_differences() {
    let f = Flatness::honghu();
    let zero = Vector3::zeros();
    let delta = 2e-5;
    let mut checked = 0;
    for (name, rel) in [
        ("level_8ms", 1e-5),
        ("inverted_transition", 1e-5),
        ("window_single", 1e-3),
    ] {
        let t = trajectory(name);
        let refs = run(&f, &t, f.start_memory(&t, &zero));
        let mut memory = f.start_memory(&t, &zero);
        for (k, (time, r)) in refs.iter().enumerate() {
            let before = memory;
            f.transform(&t.evaluate(*time), &zero, &mut memory).unwrap();
            let departure = name != "window_single" || *time < 3.0;
            if r.branch != Branch::Blend || k % 10 != 0 || !departure {
                continue;
            }
            let eval = |s: f64| {
                f.transform(&t.evaluate(s), &zero, &mut before.clone())
                    .unwrap()
            };
            let (rp, rm) = (eval(time + delta), eval(time - delta));
            if rp.branch != Branch::Blend || rm.branch != Branch::Blend {
                continue;
            }
            let w_fd = (log_rel(&r.rotation, &rp.rotation) - log_rel(&r.rotation, &rm.rotation))
                / (2.0 * delta);
            let wd_fd = (rp.angular_velocity - rm.angular_velocity) / (2.0 * delta);
            let at_fd = (rp.thrust_accel - rm.thrust_accel) / (2.0 * delta);
            let atd_fd = (rp.thrust_accel_rate - rm.thrust_accel_rate) / (2.0 * delta);
            let tol = |x: f64| rel * (1.0 + x);
            let ctx = format!("{name} t {time:.3} σ {:.3}", r.blend_weight);
            assert!(
                (r.angular_velocity - w_fd).norm() <= tol(w_fd.norm()),
                "{ctx}: ω {} vs {w_fd}",
                r.angular_velocity
            );
            assert!(
                (r.angular_acceleration - wd_fd).norm() <= tol(wd_fd.norm()),
                "{ctx}: ω̇ {} vs {wd_fd}",
                r.angular_acceleration
            );
            assert!(
                (r.thrust_accel_rate - at_fd).abs() <= tol(at_fd.abs()),
                "{ctx}"
            );
            assert!(
                (r.thrust_accel_second_derivative - atd_fd).abs() <= tol(atd_fd.abs()),
                "{ctx}"
            );
            assert!(r.blend_weight >= 0.0 && r.blend_weight < 1.0, "{ctx}");
            checked += 1;
        }
    }
    println!("{checked} band samples checked");
    assert!(checked >= 15, "{checked}");
}
