//! Tests of `vtol_controllers::trajectory`: evaluation, file format, minimum snap, arcs and the
//! shipped example trajectories.

use nalgebra::Vector3;
use std::f64::consts::PI;
use vtol_controllers::flatness::{Flatness, Memory, Reference};
use vtol_controllers::trajectory::catalog::{self, CatalogEntry, flatness_summary, summarize};
use vtol_controllers::trajectory::{
    ARC_MAX_SWEEP, CircularArc, FlatOutput, MinSnapOptions, Piece, Trajectory, TrajectoryError,
    Waypoint, concat, constant_velocity, min_snap, min_snap_with,
};

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

fn catalog() -> Vec<CatalogEntry> {
    catalog::catalog().expect("the catalog builds")
}

/// A 3-D window-traversal-like problem: rest → through a point with given velocity → free
/// waypoints → rest.
fn sample_waypoints() -> Vec<Waypoint> {
    vec![
        Waypoint::at_rest(0.0, v(0.0, 0.0, -50.0)),
        Waypoint::new(2.5, v(8.0, 3.0, -52.0)).with_velocity(v(6.0, 1.0, -0.5)),
        Waypoint::new(4.0, v(15.0, 9.0, -53.0)),
        Waypoint::new(7.0, v(20.0, 25.0, -49.0)),
        Waypoint::at_rest(10.0, v(12.0, 30.0, -50.0)),
    ]
}

fn order7() -> MinSnapOptions {
    MinSnapOptions {
        order: 7,
        ..MinSnapOptions::default()
    }
}

/// Sample times strictly inside the pieces (at least `margin` from every knot).
fn interior_times(t: &Trajectory, per_piece: usize, margin: f64) -> Vec<f64> {
    let knots = t.knot_times();
    let mut out = Vec::new();
    for w in knots.windows(2) {
        for i in 0..per_piece {
            let s = (i as f64 + 0.5) / per_piece as f64;
            let time = w[0] + s * (w[1] - w[0]);
            if time - w[0] > margin && w[1] - time > margin {
                out.push(time);
            }
        }
    }
    out
}

/// Largest |p⁽ᵏ⁾| over samples (any k), for relative tolerances.
fn derivative_scale(t: &Trajectory, k: usize) -> f64 {
    let n = 200;
    t.pieces
        .iter()
        .flat_map(|p| {
            (0..=n).map(move |i| p.derivative(p.duration * i as f64 / n as f64, k).amax())
        })
        .fold(0.0, f64::max)
}

#[test]
fn evaluate_derivatives_match_central_differences() {
    let mut cases = vec![
        min_snap(&sample_waypoints()).unwrap(),
        min_snap_with(&sample_waypoints(), &order7()).unwrap(),
    ];
    cases.extend(catalog().into_iter().map(|e| e.trajectory));
    let h = 1e-4;
    for traj in &cases {
        for k in 1..=4 {
            let scale = 1.0 + derivative_scale(traj, k);
            for &time in &interior_times(traj, 7, 2.0 * h) {
                let fd = (traj.evaluate(time + h).derivatives()[k - 1]
                    - traj.evaluate(time - h).derivatives()[k - 1])
                    / (2.0 * h);
                let exact = traj.evaluate(time).derivatives()[k];
                let err = (fd - exact).amax();
                assert!(
                    err <= 1e-5 * scale,
                    "{}: p^({k}) at t = {time}: finite difference {fd:?} vs {exact:?}",
                    traj.description
                );
            }
        }
    }
}

#[test]
fn piece_horner_matches_naive_sum() {
    let traj = min_snap(&sample_waypoints()).unwrap();
    for piece in &traj.pieces {
        for i in 0..=10 {
            let tau = piece.duration * i as f64 / 10.0;
            let f = piece.evaluate(tau).derivatives();
            for (k, fk) in f.iter().enumerate() {
                let mut naive = Vector3::zeros();
                for (j, c) in piece.coefficients.iter().enumerate().skip(k) {
                    let ff: f64 = ((j - k + 1)..=j).map(|x| x as f64).product();
                    naive += Vector3::from(*c) * ff * tau.powi((j - k) as i32);
                }
                assert!(
                    (fk - naive).amax() <= 1e-10 * (1.0 + naive.amax()),
                    "k = {k}"
                );
                assert!((piece.derivative(tau, k) - naive).amax() <= 1e-10 * (1.0 + naive.amax()));
            }
        }
    }
}

/// Relative jump of p⁽ᵏ⁾ at every knot, scaled by the magnitude of p⁽ᵏ⁾ on the trajectory.
fn relative_jumps(t: &Trajectory, max_k: usize) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for k in 0..=max_k {
        let scale = 1.0 + derivative_scale(t, k);
        for (i, w) in t.pieces.windows(2).enumerate() {
            let jump = (w[0].derivative(w[0].duration, k) - w[1].derivative(0.0, k)).amax();
            out.push((i + 1, k, jump / scale));
        }
    }
    out
}

#[test]
fn min_snap_is_c4_at_knots() {
    for options in [MinSnapOptions::default(), order7()] {
        let traj = min_snap_with(&sample_waypoints(), &options).unwrap();
        assert_eq!(traj.pieces.len(), 4);
        assert!(
            traj.pieces
                .iter()
                .all(|p| p.coefficients.len() == options.order + 1)
        );
        let worst = relative_jumps(&traj, 4)
            .iter()
            .map(|j| j.2)
            .fold(0.0, f64::max);
        eprintln!("order {}: worst relative C4 jump {worst:e}", options.order);
        for (knot, k, rel) in relative_jumps(&traj, 4) {
            assert!(
                rel <= 1e-9,
                "order {}: knot {knot} p^({k}) relative jump {rel:e}",
                options.order
            );
        }
        assert!(traj.continuity_error(4) <= 1e-8);
    }
    // Order 7: where velocity, acceleration and jerk are free the optimum is C⁶ (the
    // optimality conditions of ∫‖p⁽⁴⁾‖²): knots 2 and 3. At knot 1 the velocity is fixed, so
    // p⁽⁶⁾ may jump there, but p⁽⁵⁾ may not.
    let traj = min_snap_with(&sample_waypoints(), &order7()).unwrap();
    for (knot, k, rel) in relative_jumps(&traj, 6) {
        if k <= 5 || knot != 1 {
            assert!(
                rel <= 1e-8,
                "order 7: knot {knot} p^({k}) relative jump {rel:e}"
            );
        }
    }
    let (_, _, jump6_knot1) = relative_jumps(&traj, 6)
        .into_iter()
        .find(|&(knot, k, _)| knot == 1 && k == 6)
        .unwrap();
    assert!(
        jump6_knot1 > 1e-6,
        "the fixed velocity at knot 1 makes p^(6) jump"
    );
}

#[test]
fn min_snap_is_accurate_with_uneven_times_and_many_waypoints() {
    // Segment times from 0.2 s to 15 s, and 41 waypoints on a circle of radius 50 m (a
    // min-snap loiter approximation, compared with the exact circle).
    let uneven = vec![
        Waypoint::at_rest(0.0, v(0.0, 0.0, -50.0)),
        Waypoint::new(0.2, v(0.1, 0.0, -50.1)),
        Waypoint::new(15.2, v(80.0, 40.0, -60.0)),
        Waypoint::new(16.0, v(85.0, 42.0, -60.0)).with_velocity(v(6.0, 2.0, 0.0)),
        Waypoint::at_rest(30.0, v(100.0, 0.0, -50.0)),
    ];
    let (r, speed) = (50.0, 12.0);
    let w = speed / r;
    let circle = |t: f64| v(r * (w * t).sin(), r - r * (w * t).cos(), -50.0);
    let n = 40;
    let period = 2.0 * PI / w;
    let mut ring: Vec<Waypoint> = (0..=n)
        .map(|i| {
            Waypoint::new(
                period * i as f64 / n as f64,
                circle(period * i as f64 / n as f64),
            )
        })
        .collect();
    let edge = FlatOutput {
        position: circle(0.0),
        velocity: v(speed, 0.0, 0.0),
        acceleration: v(0.0, speed * w, 0.0),
        jerk: v(-speed * w * w, 0.0, 0.0),
        snap: v(0.0, -speed * w * w * w, 0.0),
    };
    ring[0] = Waypoint::from_state(0.0, &edge);
    ring[n] = Waypoint::from_state(period, &edge);
    for (name, wps) in [("uneven", uneven), ("ring", ring)] {
        for options in [MinSnapOptions::default(), order7()] {
            if name == "ring" && options.order == 7 {
                continue; // snap given at the ends
            }
            let traj = min_snap_with(&wps, &options).unwrap();
            for (i, wp) in wps.iter().enumerate() {
                let e = (traj.evaluate(wp.time).position - wp.position).amax();
                assert!(
                    e <= 1e-9,
                    "{name} order {} waypoint {i}: {e:e}; {:?}",
                    options.order,
                    traj.end_state()
                );
            }
            for (knot, k, rel) in relative_jumps(&traj, 4) {
                assert!(
                    rel <= 1e-9,
                    "{name} order {}: knot {knot} p^({k}) {rel:e}",
                    options.order
                );
            }
            if name == "ring" {
                let mut err: f64 = 0.0;
                for i in 0..=4000 {
                    let t = period * i as f64 / 4000.0;
                    let p = traj.evaluate(t).position;
                    err = err.max(((p - v(0.0, r, -50.0)).norm() - r).abs());
                }
                eprintln!("min-snap ring of {n} points, r = {r} m: radius error {err:e} m");
                assert!(err <= 1e-4, "{err}");
            }
        }
    }
}

#[test]
fn min_snap_meets_waypoints_and_boundary_states() {
    for options in [MinSnapOptions::default(), order7()] {
        let wps = sample_waypoints();
        let traj = min_snap_with(&wps, &options).unwrap();
        assert_eq!(traj.start_time, 0.0);
        assert!((traj.end_time() - 10.0).abs() <= 1e-12);
        for (i, w) in wps.iter().enumerate() {
            // Right side (evaluate) and left side (end of the previous piece).
            let mut sides = vec![traj.evaluate(w.time)];
            if i > 0 {
                sides.push(traj.pieces[i - 1].end_state());
            }
            for s in sides {
                assert!((s.position - w.position).amax() <= 1e-9, "waypoint {i}");
                if let Some(vel) = w.velocity {
                    assert!((s.velocity - vel).amax() <= 1e-9, "waypoint {i} velocity");
                }
            }
        }
        // Boundaries at rest: v, a, j (and s for order 9) zero.
        for s in [traj.start_state(), traj.end_state()] {
            let d = s.derivatives();
            let top = if options.order >= 9 { 4 } else { 3 };
            for (k, dk) in d.iter().enumerate().take(top + 1).skip(1) {
                assert!(
                    dk.amax() <= 1e-9,
                    "order {}: p^({k}) = {dk:?}",
                    options.order
                );
            }
        }
    }
}

#[test]
fn boundary_states_and_partial_constraints_are_honoured() {
    let a = v(1.0, -2.0, 0.5);
    let j = v(0.3, 0.1, -0.2);
    let wps = vec![
        Waypoint::new(1.0, v(0.0, 0.0, -50.0))
            .with_velocity(v(3.0, 0.0, 0.0))
            .with_acceleration(a)
            .with_jerk(j),
        Waypoint::new(3.0, v(9.0, 1.0, -51.0))
            .with_velocity(v(4.0, 1.0, 0.0))
            .with_acceleration(v(0.0, 0.5, 0.0)),
        Waypoint::new(5.0, v(16.0, 4.0, -50.0)).with_velocity(v(3.0, 0.0, 0.0)),
    ];
    for options in [MinSnapOptions::default(), order7()] {
        let traj = min_snap_with(&wps, &options).unwrap();
        assert_eq!(traj.start_time, 1.0);
        let s = traj.start_state();
        assert!((s.velocity - v(3.0, 0.0, 0.0)).amax() <= 1e-9);
        assert!((s.acceleration - a).amax() <= 1e-9);
        assert!((s.jerk - j).amax() <= 1e-9);
        let m = traj.pieces[0].end_state();
        assert!((m.acceleration - v(0.0, 0.5, 0.0)).amax() <= 1e-9);
        let e = traj.end_state();
        assert!((e.position - v(16.0, 4.0, -50.0)).amax() <= 1e-9);
        assert!((e.velocity - v(3.0, 0.0, 0.0)).amax() <= 1e-9);
        assert!(e.acceleration.amax() <= 1e-9 && e.jerk.amax() <= 1e-9);
        for (knot, k, rel) in relative_jumps(&traj, 4) {
            assert!(rel <= 1e-9, "knot {knot} p^({k}) {rel:e}");
        }
    }
}

#[test]
fn rest_to_rest_single_segment_is_the_closed_form_smoothstep() {
    let p0 = v(1.0, -2.0, -50.0);
    let p1 = v(11.0, 3.0, -60.0);
    let t = 4.0;
    let delta = p1 - p0;
    let cases: [(usize, &[(usize, f64)]); 2] = [
        (7, &[(4, 35.0), (5, -84.0), (6, 70.0), (7, -20.0)]),
        (
            9,
            &[(5, 126.0), (6, -420.0), (7, 540.0), (8, -315.0), (9, 70.0)],
        ),
    ];
    for (order, shape) in cases {
        let traj = min_snap_with(
            &[Waypoint::new(0.0, p0), Waypoint::new(t, p1)],
            &MinSnapOptions {
                order,
                ..MinSnapOptions::default()
            },
        )
        .unwrap();
        let c = &traj.pieces[0].coefficients;
        assert_eq!(c.len(), order + 1);
        for (k, ck) in c.iter().enumerate() {
            let expected = if k == 0 {
                p0
            } else {
                let w = shape.iter().find(|(j, _)| *j == k).map_or(0.0, |(_, w)| *w);
                delta * w / t.powi(k as i32)
            };
            for a in 0..3 {
                assert!(
                    (ck[a] - expected[a]).abs() <= 1e-9 * (1.0 + expected[a].abs()),
                    "order {order} c{k}[{a}] = {} vs {}",
                    ck[a],
                    expected[a]
                );
            }
        }
    }
}

/// Perturbing the free derivatives of the optimum (fixing them at `x* ± δ` and re-optimising
/// the rest, which stays inside the constraint set) raises the cost by the same second-order
/// amount on both sides: no first-order term, so `x*` is the constrained minimum.
#[test]
fn min_snap_is_optimal_under_perturbation() {
    for options in [MinSnapOptions::default(), order7()] {
        let wps = sample_waypoints();
        let best = min_snap_with(&wps, &options).unwrap();
        let j0 = best.snap_cost();
        assert!(j0 > 0.0);
        let knot = 2; // velocity and acceleration free there
        let star = best.evaluate(wps[knot].time);
        for (deriv, axis) in [(1, 0), (1, 2), (2, 1)] {
            let delta = 0.05;
            let mut costs = [0.0; 2];
            for (s, sign) in [1.0, -1.0].iter().enumerate() {
                let mut w = wps.clone();
                let mut d = Vector3::zeros();
                d[axis] = sign * delta;
                if deriv == 1 {
                    w[knot].velocity = Some(star.velocity + d);
                } else {
                    w[knot].acceleration = Some(star.acceleration + d);
                }
                costs[s] = min_snap_with(&w, &options).unwrap().snap_cost();
                assert!(
                    costs[s] > j0 * (1.0 + 1e-9),
                    "order {}: perturbed cost {} not above {j0}",
                    options.order,
                    costs[s]
                );
            }
            let (up, down) = (costs[0] - j0, costs[1] - j0);
            assert!(
                (up - down).abs() <= 1e-4 * up.max(down),
                "order {}: first-order term present: +δ {up:e}, −δ {down:e}",
                options.order
            );
        }
    }
    // Order 9: perturb the snap at a free knot directly with Hermite pieces (all knot
    // derivatives fixed): a point of the feasible set, so its cost can't be lower.
    let best = min_snap(&sample_waypoints()).unwrap();
    let knots = best.knot_times();
    let mut states: Vec<FlatOutput> = best.pieces.iter().map(Piece::start_state).collect();
    states.push(best.end_state());
    for sign in [1.0, -1.0] {
        let mut s = states.clone();
        s[3].snap.y += sign * 0.5;
        let pieces: Vec<Piece> = (0..best.pieces.len())
            .map(|i| Piece::hermite(knots[i + 1] - knots[i], &s[i], &s[i + 1]))
            .collect();
        let perturbed = Trajectory::new(0.0, pieces, None, "perturbed").unwrap();
        assert!(perturbed.snap_cost() > best.snap_cost() * (1.0 + 1e-9));
    }
}

#[test]
fn snap_cost_matches_quadrature() {
    let traj = min_snap(&sample_waypoints()).unwrap();
    let n = 200_000;
    let (t0, t1) = (traj.start_time, traj.end_time());
    let h = (t1 - t0) / n as f64;
    let mut q = 0.0;
    for i in 0..n {
        let t = t0 + (i as f64 + 0.5) * h;
        q += traj.evaluate(t).snap.norm_squared() * h;
    }
    assert!(
        (q - traj.snap_cost()).abs() <= 1e-6 * q,
        "{q} vs {}",
        traj.snap_cost()
    );
}

#[test]
fn min_snap_rejects_bad_input() {
    let p = v(0.0, 0.0, -50.0);
    let err = min_snap(&[Waypoint::new(0.0, p)]).unwrap_err();
    assert!(err.to_string().contains("at least 2"), "{err}");

    let err = min_snap(&[Waypoint::new(1.0, p), Waypoint::new(1.0, p)]).unwrap_err();
    assert!(
        matches!(err, TrajectoryError::Waypoint { index: 1, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("not after"), "{err}");

    let err = min_snap(&[
        Waypoint::new(0.0, p),
        Waypoint::new(1.0, v(f64::NAN, 0.0, 0.0)),
    ])
    .unwrap_err();
    assert!(err.to_string().contains("waypoint 1: position"), "{err}");

    // Order 7 can't fix an interior jerk (C⁴ would break) nor any snap.
    let wps = [
        Waypoint::new(0.0, p),
        Waypoint::new(1.0, p).with_jerk(Vector3::zeros()),
        Waypoint::new(2.0, p),
    ];
    let err = min_snap_with(&wps, &order7()).unwrap_err();
    assert!(err.to_string().contains("waypoint 1") && err.to_string().contains("jerk"));
    assert!(min_snap(&wps).is_ok(), "order 9 can");
    let err = min_snap_with(
        &[
            Waypoint::new(0.0, p).with_snap(Vector3::zeros()),
            Waypoint::new(1.0, p),
        ],
        &order7(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("snap"), "{err}");

    let err = min_snap_with(
        &wps,
        &MinSnapOptions {
            order: 8,
            ..MinSnapOptions::default()
        },
    )
    .unwrap_err();
    assert!(err.to_string().contains("order 8"), "{err}");

    // Free boundaries and only two positions: any cubic has zero snap — not unique.
    let err = min_snap_with(
        &[Waypoint::new(0.0, p), Waypoint::new(1.0, p + Vector3::x())],
        &MinSnapOptions {
            rest_boundaries: false,
            ..MinSnapOptions::default()
        },
    )
    .unwrap_err();
    assert!(matches!(err, TrajectoryError::MinSnap(_)), "{err}");
}

#[test]
fn free_boundaries_give_natural_conditions() {
    // Order 7 with the end acceleration and jerk free: the optimality (natural) conditions of
    // ∫‖p⁽⁴⁾‖² there are p⁽⁴⁾ = p⁽⁵⁾ = 0 (boundary terms of the integration by parts).
    let p = v(0.0, 0.0, -50.0);
    let traj = min_snap_with(
        &[
            Waypoint::at_rest(0.0, p),
            Waypoint::new(3.0, p + v(10.0, 2.0, 0.0)).with_velocity(v(5.0, 0.0, 0.0)),
        ],
        &MinSnapOptions {
            order: 7,
            rest_boundaries: false,
        },
    )
    .unwrap();
    let last = &traj.pieces[0];
    let e = last.end_state();
    assert!((e.velocity - v(5.0, 0.0, 0.0)).amax() <= 1e-9);
    let s4 = 1.0 + derivative_scale(&traj, 4);
    assert!(e.snap.amax() <= 1e-9 * s4, "{:?}", e.snap);
    assert!(
        last.derivative(3.0, 5).amax() <= 1e-9 * s4,
        "p^(5) at the free end"
    );
    // The start keeps its (given) rest state.
    assert!(traj.start_state().velocity.amax() == 0.0);
}

/// Equal up to the last bit or so of every number: serde_json's default float parser (the
/// `float_roundtrip` feature is not enabled in this workspace) may be 1 ulp off.
fn assert_same(a: &Trajectory, b: &Trajectory) {
    let close = |x: f64, y: f64| (x - y).abs() <= 4.5e-16 * x.abs().max(y.abs());
    assert_eq!(a.description, b.description);
    assert_eq!(a.initial_body_z, b.initial_body_z);
    assert!(close(a.start_time, b.start_time));
    assert_eq!(a.pieces.len(), b.pieces.len());
    for (i, (p, q)) in a.pieces.iter().zip(&b.pieces).enumerate() {
        assert!(close(p.duration, q.duration), "piece {i} duration");
        assert_eq!(p.coefficients.len(), q.coefficients.len());
        for (k, (c, d)) in p.coefficients.iter().zip(&q.coefficients).enumerate() {
            for axis in 0..3 {
                assert!(
                    close(c[axis], d[axis]),
                    "piece {i} c{k}[{axis}]: {} vs {}",
                    c[axis],
                    d[axis]
                );
            }
        }
    }
}

#[test]
fn json_round_trip() {
    let mut all: Vec<Trajectory> = catalog().into_iter().map(|e| e.trajectory).collect();
    let mut t = min_snap(&sample_waypoints()).unwrap();
    t.start_time = 3.25;
    t.description = "quote \" and unicode ≥ ‖v‖\nnewline".into();
    all.push(t);
    for t in all {
        let text = t.to_json();
        let back = Trajectory::from_json(&text).unwrap();
        assert_same(&back, &t);
        // The serde derive writes/reads the same format (through the same validation).
        let serde_text = serde_json::to_string(&t).unwrap();
        let back2: Trajectory = serde_json::from_str(&serde_text).unwrap();
        assert_same(&back2, &t);
        assert_eq!(Trajectory::from_json(&serde_text).unwrap(), back2);
        let value: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(value["format"], "vtol-fmu/flat-output-trajectory");
        assert_eq!(value["version"], 1);
    }
}

const GOOD: &str = r#"{
  "format": "vtol-fmu/flat-output-trajectory",
  "version": 1,
  "description": "two pieces",
  "start_time": 0,
  "initial_body_z": [1, 0, 0],
  "pieces": [
    {"duration": 2.0, "coefficients": [[0,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0]]},
    {"duration": 1.0, "coefficients": [[2,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0]]}
  ]
}"#;

#[test]
fn parses_a_minimal_file() {
    let t = Trajectory::from_json(GOOD).unwrap();
    assert_eq!(t.pieces.len(), 2);
    assert_eq!(t.duration(), 3.0);
    assert_eq!(t.initial_body_z, Some([1.0, 0.0, 0.0]));
    assert_eq!(t.evaluate(2.5).position, v(2.5, 0.0, -50.0));
    // Optional fields.
    let minimal = r#"{"format": "vtol-fmu/flat-output-trajectory", "version": 1,
        "pieces": [{"duration": 1, "coefficients": [[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0]]}]}"#;
    let t = Trajectory::from_json(minimal).unwrap();
    assert_eq!(
        (t.start_time, t.initial_body_z, t.description.as_str()),
        (0.0, None, "")
    );
    assert_eq!(t.initial_body_z_or_default(), Vector3::x());
}

fn parse_err(text: &str) -> (TrajectoryError, String) {
    let e = Trajectory::from_json(text).unwrap_err();
    let s = e.to_string();
    (e, s)
}

/// A file that is not a trajectory is refused at its line and column, and the error quotes
/// none of it (serde_json's own data messages would: `invalid type: string "…"`,
/// `unknown field `…``).
#[test]
fn hostile_files_are_refused_without_quoting_them() {
    let passwd =
        "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
    let binary: String = (0u8..=255).map(char::from).chain(['\0'; 64]).collect();
    let huge_line = "SECRET".repeat(4 << 20);
    // serde reads a struct from a sequence too: the string is taken as the format.
    let huge_string = format!("[\"{huge_line}\"]");
    let wrong_type = GOOD.replace("\"duration\": 2.0", "\"duration\": \"SECRET\"");
    let wrong_key = GOOD.replace("\"description\"", "\"SECRET\"");
    let wrong_format = GOOD.replace("vtol-fmu/flat-output-trajectory", "SECRET");
    let wrong_version = GOOD.replace("\"version\": 1", "\"version\": \"SECRET\"");
    let deep = format!("{}SECRET", "[".repeat(100_000));
    for (what, text, at, expected) in [
        ("passwd", passwd, (1, 1), "value"),
        ("binary", binary.as_str(), (1, 1), "value"),
        ("huge line", huge_line.as_str(), (1, 1), "value"),
        (
            "huge string",
            huge_string.as_str(),
            (1, 4 + huge_line.len()),
            "\"vtol-fmu/",
        ),
        ("wrong type", wrong_type.as_str(), (8, 25), "f64"),
        (
            "wrong key",
            wrong_key.as_str(),
            (4, 10),
            "one of `format`, `version`",
        ),
        (
            "wrong format",
            wrong_format.as_str(),
            (2, 20),
            "\"vtol-fmu/flat-output-trajectory\"",
        ),
        ("wrong version", wrong_version.as_str(), (3, 21), "u32"),
        ("deep nesting", deep.as_str(), (1, 1), "a string"),
    ] {
        let e = Trajectory::from_json(text).unwrap_err();
        let message = e.to_string();
        let TrajectoryError::Json {
            line,
            column,
            expected: found,
        } = &e
        else {
            panic!("{what}: {message}");
        };
        assert_eq!((*line, *column), at, "{what}: {message}");
        assert!(found.starts_with(expected), "{what}: {message}");
        assert!(message.len() < 200, "{what}: {} characters", message.len());
        for secret in ["SECRET", "root", "bash", "\0", "\u{1}"] {
            assert!(
                !message.contains(secret),
                "{what}: {message:?} quotes {secret:?}"
            );
        }
    }
}

#[test]
fn parse_errors_name_what_is_wrong() {
    let (e, s) = parse_err("{ \"format\": ");
    assert!(
        matches!(
            e,
            TrajectoryError::Json {
                line: 1,
                column: 12,
                ..
            }
        ),
        "{s}"
    );

    // Non-finite numbers can't be written in JSON; an overflowing literal is refused by the
    // parser with its position.
    let (e, s) = parse_err(&GOOD.replace(
        "[1,0,0],[0,0,0],[0,0,0],[0,0,0]]},\n",
        "[1e999,0,0],[0,0,0],[0,0,0],[0,0,0]]},\n",
    ));
    assert!(matches!(e, TrajectoryError::Json { line: 8, .. }), "{s}");
    assert!(s.ends_with("expected a finite number"), "{s}");

    // A position jump at knot 1.
    let (e, s) = parse_err(&GOOD.replace("[[2,0,-50]", "[[2.5,0,-50]"));
    assert!(
        matches!(
            e,
            TrajectoryError::Discontinuity {
                knot: 1,
                derivative: 0,
                axis: 0,
                ..
            }
        ),
        "{s}"
    );
    assert!(
        s.contains("knot 1") && s.contains("p^(0)") && s.contains("x (north)"),
        "{s}"
    );
    // A snap jump at knot 1 (order 4 coefficient of the second piece).
    let (e, s) = parse_err(&GOOD.replace(
        "[[2,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0]]",
        "[[2,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0.5]]",
    ));
    assert!(
        matches!(
            e,
            TrajectoryError::Discontinuity {
                knot: 1,
                derivative: 4,
                axis: 2,
                ..
            }
        ),
        "{s}"
    );
    assert!(s.contains("p^(4)") && s.contains("z (down)"), "{s}");

    let (e, s) = parse_err(&GOOD.replace("\"duration\": 1.0", "\"duration\": 0"));
    assert!(
        matches!(e, TrajectoryError::Duration { piece: 1, .. }),
        "{s}"
    );
    assert!(s.contains("piece 1") && s.contains("duration"), "{s}");

    let (e, s) = parse_err(&GOOD.replace(
        ",[0,0,0]]},\n    {\"duration\": 1.0",
        "]},\n    {\"duration\": 1.0",
    ));
    assert!(
        matches!(e, TrajectoryError::CoefficientCount { piece: 0, count: 4 }),
        "{s}"
    );

    // A wrong format is reported where it is, without quoting it.
    let (e, s) = parse_err(&GOOD.replace("flat-output-trajectory", "something-else"));
    assert!(
        matches!(e, TrajectoryError::Json { line: 2, .. })
            && s.contains("vtol-fmu/flat-output-trajectory")
            && !s.contains("something-else"),
        "{s}"
    );
    let (e, s) = parse_err(&GOOD.replace("\"version\": 1", "\"version\": 2"));
    assert!(matches!(e, TrajectoryError::Version { found: 2 }), "{s}");
    let (e, s) = parse_err(&GOOD.replace("\"pieces\"", "\"piece\""));
    assert!(
        matches!(e, TrajectoryError::Json { line: 7, .. }) && s.contains("`pieces`"),
        "{s}"
    );
    let (e, _) = parse_err(&GOOD.replace(
        r#"[
    {"duration": 2.0, "coefficients": [[0,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0]]},
    {"duration": 1.0, "coefficients": [[2,0,-50],[1,0,0],[0,0,0],[0,0,0],[0,0,0]]}
  ]"#,
        "[]",
    ));
    assert_eq!(e, TrajectoryError::Empty);
    let (e, s) = parse_err(&GOOD.replace("[1, 0, 0]", "[0, 0, 0]"));
    assert!(
        matches!(
            e,
            TrajectoryError::Field {
                field: "initial_body_z",
                ..
            }
        ),
        "{s}"
    );

    // Programmatic non-finite values are named by piece, power and axis.
    let mut t = Trajectory::from_json(GOOD).unwrap();
    t.pieces[1].coefficients[3][1] = f64::NAN;
    let e = t.validate().unwrap_err();
    assert!(
        matches!(
            e,
            TrajectoryError::NonFiniteCoefficient {
                piece: 1,
                index: 3,
                axis: 1,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("piece 1: coefficient c3 of axis y (east)"),
        "{e}"
    );
    t.pieces[1].coefficients[3][1] = 0.0;
    t.start_time = f64::INFINITY;
    assert!(t.validate().unwrap_err().to_string().contains("start_time"));
}

#[test]
fn holds_at_rest_and_extrapolates_in_motion() {
    // At rest at both ends: hold the boundary position with zero derivatives.
    let climb = catalog::vertical_climb().unwrap().trajectory;
    let (t0, t1) = (climb.start_time, climb.end_time());
    for dt in [1e-9, 0.5, 100.0] {
        assert_eq!(
            climb.evaluate(t0 - dt),
            FlatOutput::hover(v(0.0, 0.0, -50.0))
        );
        let after = climb.evaluate(t1 + dt);
        assert!((after.position - v(0.0, 0.0, -60.0)).amax() <= 1e-12);
        assert!(after.is_at_rest(0.0), "{after:?}");
    }
    // In motion: straight line at the boundary velocity, a = j = s = 0.
    let turn = catalog::banked_turn().unwrap().trajectory;
    let s = turn.start_state();
    let e = turn.end_state();
    assert!((s.velocity - v(12.0, 0.0, 0.0)).amax() <= 1e-12);
    assert!((e.velocity - v(-12.0, 0.0, 0.0)).amax() <= 1e-9);
    for dt in [0.25, 3.0, 40.0] {
        let before = turn.evaluate(turn.start_time - dt);
        assert_eq!(
            before,
            FlatOutput::constant_velocity(s.position - dt * s.velocity, s.velocity)
        );
        let after = turn.evaluate(turn.end_time() + dt);
        assert!((after.position - (e.position + dt * e.velocity)).amax() <= 1e-9);
        assert_eq!(after.velocity, e.velocity);
        assert_eq!(after.acceleration, Vector3::zeros());
        assert_eq!(after.jerk, Vector3::zeros());
        assert_eq!(after.snap, Vector3::zeros());
    }
    // Exactly at the end: the end of the last piece.
    assert_eq!(turn.evaluate(turn.end_time()), e);
    // The catalog's ends have a = j = s = 0, so the extrapolation joins C⁴.
    for entry in catalog() {
        let t = &entry.trajectory;
        for (inside, outside) in [
            (t.start_state(), t.evaluate(t.start_time - 1e-12)),
            (t.end_state(), t.evaluate(t.end_time() + 1e-12)),
        ] {
            for (k, (a, b)) in inside
                .derivatives()
                .iter()
                .zip(outside.derivatives())
                .enumerate()
            {
                assert!(
                    (a - b).amax() <= 1e-8,
                    "{}: p^({k}) {a:?} vs {b:?}",
                    entry.name
                );
            }
        }
    }
    assert!(turn.evaluate(f64::NAN).position.x.is_nan());
}

#[test]
fn evaluate_uses_the_right_piece_at_knots() {
    let t = Trajectory::from_json(GOOD).unwrap();
    assert_eq!(t.evaluate(0.0).position, v(0.0, 0.0, -50.0));
    assert_eq!(t.evaluate(2.0).position, v(2.0, 0.0, -50.0));
    assert_eq!(t.evaluate(3.0).position, v(3.0, 0.0, -50.0));
    assert_eq!(t.knot_times(), vec![0.0, 2.0, 3.0]);
    assert_eq!(t.end_time(), 3.0);
}

#[test]
fn transition_reaches_18_ms_and_stays_level() {
    let t = catalog::transition_18ms().unwrap().trajectory;
    assert_eq!(t.initial_body_z, Some([1.0, 0.0, 0.0]));
    // Hover 2 s, accelerate 7 s, cruise 6 s.
    assert!(t.evaluate(0.0).is_at_rest(0.0));
    let n = 24_000;
    let mut reached = None;
    for i in 0..=n + 2000 {
        let time = -1.0 + 26.0 * i as f64 / (n + 2000) as f64;
        let f = t.evaluate(time);
        assert!(
            (f.position.z + 50.0).abs() <= 1e-9,
            "altitude at t = {time}"
        );
        assert!(f.velocity.z.abs() <= 1e-9 && f.acceleration.z.abs() <= 1e-9);
        assert!(f.position.y.abs() <= 1e-9 && f.velocity.y.abs() <= 1e-9);
        let speed = f.velocity.norm();
        assert!(speed <= 18.0 + 1e-6, "t = {time}: {speed}");
        if reached.is_none() && (speed - 18.0).abs() <= 1e-6 {
            reached = Some(time);
        }
        if (9.0..=15.0).contains(&time) {
            assert!(
                (speed - 18.0).abs() <= 1e-6,
                "cruise at t = {time}: {speed}"
            );
            assert!(f.acceleration.norm() <= 1e-6);
        }
    }
    let reached = reached.unwrap();
    assert!(
        (8.0..=9.0 + 1e-9).contains(&reached),
        "18 m/s reached at {reached} s"
    );
    let end = t.end_state();
    assert!(end.is_at_rest(1e-9));
    assert!((end.position - v(234.0, 0.0, -50.0)).amax() <= 1e-9);
}

#[test]
fn inverted_transition_flies_12_ms_with_inverted_body_axis() {
    let t = catalog::inverted_transition().unwrap().trajectory;
    assert_eq!(t.initial_body_z, Some([-1.0, 0.0, 0.0]));
    for time in [8.0, 10.0, 13.0] {
        let f = t.evaluate(time);
        assert!((f.velocity - v(12.0, 0.0, 0.0)).amax() <= 1e-6);
        assert!((f.position.z + 50.0).abs() <= 1e-9);
    }
}

/// Radius deviation on the arcs of a catalog entry, and speed deviation.
fn arc_errors(entry: &CatalogEntry) -> (f64, f64) {
    let mut radius_err: f64 = 0.0;
    let mut speed_err: f64 = 0.0;
    for (t0, arc) in &entry.arcs {
        let n = 5000;
        for i in 0..=n {
            let tau = arc.duration * i as f64 / n as f64;
            let f = entry.trajectory.evaluate(t0 + tau);
            radius_err = radius_err.max(((f.position - arc.center).norm() - arc.radius).abs());
            speed_err = speed_err.max((f.velocity.norm() - arc.speed()).abs());
            // In the plane of the circle.
            let normal = arc.u.cross(&arc.v);
            assert!((f.position - arc.center).dot(&normal).abs() <= 1e-9);
        }
    }
    (radius_err, speed_err)
}

#[test]
fn loop_and_turn_radii_within_tolerance() {
    // Stated tolerance: 1e-9 m of radius and 1e-9 m/s of speed on the arcs (measured 4e-12 m
    // and 2e-12 m/s; the catalog's arcs use π/6 pieces).
    let turn = catalog::banked_turn().unwrap();
    let (arc_start, arc) = turn.arcs[0];
    assert!((arc.radius - 50.0).abs() < 1e-12 && (arc.speed() - 12.0).abs() < 1e-12);
    let heading_in = turn.trajectory.evaluate(arc_start).velocity;
    let heading_out = turn.trajectory.evaluate(arc_start + arc.duration).velocity;
    let swept = heading_in.angle(&heading_out);
    assert!(swept >= PI / 2.0, "≥ 90° of heading on the circle: {swept}");
    let total = turn
        .trajectory
        .start_state()
        .velocity
        .angle(&turn.trajectory.end_state().velocity);
    assert!((total - PI).abs() < 1e-9, "180° of heading in all");
    let (re, se) = arc_errors(&turn);
    eprintln!("turn: radius error {re:e} m, speed error {se:e} m/s");
    assert!(
        re <= 1e-9 && se <= 1e-9,
        "turn: radius error {re:e} m, speed error {se:e}"
    );
    let tr = &turn.trajectory;
    for i in 0..=2000 {
        let f = tr.evaluate(tr.duration() * i as f64 / 2000.0);
        assert!((f.position.z + 50.0).abs() <= 1e-9, "level");
        assert!(
            (f.velocity.norm() - 12.0).abs() <= 0.05 * 12.0,
            "speed {}",
            f.velocity.norm()
        );
    }

    let lp = catalog::loop_manoeuvre().unwrap();
    let (_, arc) = lp.arcs[0];
    assert!((arc.radius - 15.0).abs() < 1e-12 && (arc.speed() - 15.0).abs() < 1e-12);
    assert!(
        arc.sweep() > 1.5 * PI,
        "most of the loop is on the circle: {}",
        arc.sweep()
    );
    let (re, se) = arc_errors(&lp);
    eprintln!("loop: radius error {re:e} m, speed error {se:e} m/s");
    assert!(
        re <= 1e-9 && se <= 1e-9,
        "loop: radius error {re:e} m, speed error {se:e}"
    );
    // Back to level flight toward north at 50 m, 15 m/s; the top is ~30 m up.
    let e = lp.trajectory.end_state();
    assert!((e.velocity - v(15.0, 0.0, 0.0)).amax() <= 1e-9);
    assert!((e.position.z + 50.0).abs() <= 1e-9 && e.position.y.abs() <= 1e-12);
    let top = (0..=4000)
        .map(|i| {
            lp.trajectory
                .evaluate(lp.trajectory.duration() * i as f64 / 4000.0)
                .position
                .z
        })
        .fold(f64::INFINITY, f64::min);
    assert!(
        (-82.0..=-80.0).contains(&top),
        "top of the loop at z = {top}"
    );
}

#[test]
fn circular_arc_pieces_interpolate_the_circle() {
    // Hermite remainder r θ¹⁰/(10!·4⁵) (module docs): 2.4e-11·r for π/4, 4e-13·r for π/6,
    // 2.4e-8·r for π/2.
    let arc = CircularArc {
        center: v(10.0, 20.0, -50.0),
        radius: 50.0,
        u: v(0.0, -1.0, 0.0),
        v: v(1.0, 0.0, 0.0),
        start_angle: 0.3,
        angular_rate: -18.0 / 50.0,
        duration: 2.0 * PI * 50.0 / 18.0,
    };
    for (sweep, bound) in [(ARC_MAX_SWEEP, 3e-11), (PI / 6.0, 1e-12), (PI / 2.0, 3e-8)] {
        let pieces = arc.pieces(sweep);
        let t = Trajectory::new(0.0, pieces, None, "circle").unwrap();
        let mut err: f64 = 0.0;
        for i in 0..=20_000 {
            let tau = arc.duration * i as f64 / 20_000.0;
            let f = t.evaluate(tau);
            err = err.max(((f.position - arc.center).norm() - arc.radius).abs());
            err = err.max((f.position - arc.flat_output(tau).position).norm());
        }
        eprintln!("arc sweep {sweep:.4} rad: max error {err:e} m on r = 50 m");
        assert!(err <= bound * arc.radius, "sweep {sweep}: error {err:e} m");
        assert!(t.continuity_error(4) <= 1e-9);
    }
    // Exact derivatives of the circle.
    let f = arc.flat_output(1.0);
    let w = arc.angular_rate;
    let rel = f.position - arc.center;
    assert!((rel.norm() - 50.0).abs() < 1e-12);
    assert!((f.acceleration + w * w * rel).amax() < 1e-12);
    assert!((f.snap - w.powi(4) * rel).amax() < 1e-12);
    assert!((f.jerk + w * w * f.velocity).amax() < 1e-12);
}

#[test]
fn concat_joins_c4_and_names_the_bad_joint() {
    let p0 = v(0.0, 0.0, -50.0);
    let hover = Trajectory::hover(p0, 0.0, 2.0, Some([1.0, 0.0, 0.0]), "hover").unwrap();
    let go = min_snap(&[
        Waypoint::at_rest(5.0, p0),
        Waypoint::from_state(
            8.0,
            &FlatOutput::constant_velocity(p0 + v(15.0, 0.0, 0.0), v(10.0, 0.0, 0.0)),
        ),
    ])
    .unwrap();
    let cruise = Trajectory::new(
        0.0,
        vec![constant_velocity(
            p0 + v(15.0, 0.0, 0.0),
            v(10.0, 0.0, 0.0),
            4.0,
        )],
        None,
        "cruise",
    )
    .unwrap();
    let all = concat(&[hover.clone(), go.clone(), cruise.clone()]).unwrap();
    assert_eq!(all.start_time, 0.0);
    assert_eq!(all.pieces.len(), 3);
    assert_eq!(all.initial_body_z, Some([1.0, 0.0, 0.0]));
    assert!((all.end_time() - 9.0).abs() < 1e-12);
    assert!((all.evaluate(9.0).position - v(55.0, 0.0, -50.0)).amax() < 1e-9);
    assert!(all.continuity_error(4) < 1e-9);

    // A cruise at the wrong speed: velocity jump between parts 1 and 2.
    let fast = Trajectory::new(
        0.0,
        vec![constant_velocity(
            p0 + v(15.0, 0.0, 0.0),
            v(11.0, 0.0, 0.0),
            4.0,
        )],
        None,
        "",
    )
    .unwrap();
    let e = concat(&[hover.clone(), go.clone(), fast]).unwrap_err();
    assert!(
        matches!(
            e,
            TrajectoryError::Join {
                part: 2,
                derivative: 1,
                axis: 0,
                ..
            }
        ),
        "{e}"
    );
    assert!(
        e.to_string().contains("parts 1 and 2") && e.to_string().contains("p^(1)"),
        "{e}"
    );
    // Order 7 min snap ends with a non-zero snap: joining a cruise breaks C⁴ at the snap.
    let go7 = min_snap_with(
        &[
            Waypoint::at_rest(0.0, p0),
            Waypoint::new(3.0, p0 + v(15.0, 0.0, 0.0)).with_velocity(v(10.0, 0.0, 0.0)),
        ],
        &order7(),
    )
    .unwrap();
    let e = concat(&[go7, cruise]).unwrap_err();
    assert!(
        matches!(
            e,
            TrajectoryError::Join {
                part: 1,
                derivative: 4,
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(concat(&[]).unwrap_err(), TrajectoryError::NoParts);
}

#[test]
fn constant_velocity_piece_is_a_straight_line() {
    let p = constant_velocity(v(1.0, 2.0, -50.0), v(3.0, -1.0, 0.5), 4.0);
    assert_eq!(p.coefficients.len(), 8);
    let f = p.evaluate(2.0);
    assert_eq!(f.position, v(7.0, 0.0, -49.0));
    assert_eq!(f.velocity, v(3.0, -1.0, 0.5));
    assert!(f.acceleration == Vector3::zeros() && f.snap == Vector3::zeros());
}

#[test]
fn catalog_kinematics_are_realistic_for_hong_hu() {
    for entry in catalog() {
        let s = summarize(&entry.trajectory, 0.002);
        eprintln!("{}: {s:?}", entry.name);
        // The loop is the exception (Lu §8.4 reports 25.5 m/s² there): centripetal 15 m/s².
        let (horizontal, upper) = if entry.name == "loop" {
            (15.0 + 1e-6, 24.0)
        } else {
            (9.81, 16.0)
        };
        assert!(
            s.max_horizontal_acceleration <= horizontal,
            "{}: {s:?}",
            entry.name
        );
        assert!(s.min_specific_force >= 4.0, "{}: {s:?}", entry.name);
        assert!(s.max_specific_force <= upper, "{}: {s:?}", entry.name);
        // Hong Hu cruises at 18 m/s; Lu §8.3.1 flies level at up to 20 m/s (level_20ms). The
        // Hermite curvature ramps of a loiter overshoot the speed by a fraction of a per cent
        // (18.03 m/s for loiter_18ms).
        let top = match entry.name {
            "level_20ms" => 20.0 + 1e-6,
            "loiter_18ms" => 18.0 * 1.002,
            _ => 18.0 + 1e-6,
        };
        assert!(s.max_speed <= top, "{}: {s:?}", entry.name);
        // Everything at 50 m altitude at the start and the end.
        let (a, b) = (entry.trajectory.start_state(), entry.trajectory.end_state());
        if entry.name.starts_with("vertical") {
            assert!((a.position.z + 50.0).abs() < 1e-12);
        } else {
            assert!((a.position.z + 50.0).abs() < 1e-12 && (b.position.z + 50.0).abs() < 1e-9);
        }
        assert!(entry.trajectory.validate().is_ok());
    }
    let s = summarize(&catalog::transition_18ms().unwrap().trajectory, 0.002);
    assert!((s.max_speed - 18.0).abs() < 1e-6);
}

#[test]
fn committed_example_files_equal_the_generator_output() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/trajectories");
    let entries = catalog();
    for entry in &entries {
        let path = dir.join(format!("{}.json", entry.name));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run `cargo run -p vtol-controllers --example gen_trajectories`",
                path.display()
            )
        });
        assert_eq!(
            text,
            entry.trajectory.to_json(),
            "{} is stale; run `cargo run -p vtol-controllers --example gen_trajectories`",
            path.display()
        );
        assert_same(&Trajectory::from_json(&text).unwrap(), &entry.trajectory);
    }
    // No stray trajectory files the generator doesn't know.
    for f in std::fs::read_dir(&dir).unwrap() {
        let name = f.unwrap().file_name().into_string().unwrap();
        if let Some(stem) = name.strip_suffix(".json") {
            let planned = dir.join("../plans").join(format!("{stem}.toml")).exists();
            assert!(
                planned || entries.iter().any(|e| e.name == stem),
                "{name} in examples/trajectories is generated neither by the catalog nor from a \
                 plan in examples/plans (those are checked in tests/trajopt_plans.rs)"
            );
        }
    }
}

#[test]
fn level_examples_cruise_at_their_speed() {
    for speed in [5.0, 8.0, 12.0, 15.0, 18.0, 20.0] {
        let entry = catalog::level(speed).unwrap();
        let t = &entry.trajectory;
        assert_eq!(entry.name, format!("level_{speed}ms"));
        assert_eq!(t.initial_body_z, Some([1.0, 0.0, 0.0]));
        assert!(t.start_state().is_at_rest(0.0) && t.end_state().is_at_rest(1e-9));
        let ta = catalog::transition_time(speed);
        let tb = catalog::backward_transition_time(speed);
        assert!(2.1875 * speed / ta <= 4.0 + 1e-12 && 2.1875 * speed / tb <= 4.0 + 1e-12);
        let cruise_start = catalog::HOVER_HOLD + ta;
        let cruise_end = cruise_start + catalog::LEVEL_CRUISE;
        let n = 20_000;
        let mut steady = 0.0;
        for i in 0..=n {
            let time = t.duration() * i as f64 / n as f64;
            let f = t.evaluate(time);
            assert!(
                (f.position.z + 50.0).abs() <= 1e-9,
                "{speed}: altitude at {time}"
            );
            assert!(f.position.y.abs() <= 1e-9 && f.velocity.y.abs() <= 1e-9);
            assert!(f.velocity.norm() <= speed + 1e-6, "{speed}: {f:?}");
            if (cruise_start..=cruise_end).contains(&time) {
                assert!(
                    (f.velocity - v(speed, 0.0, 0.0)).amax() <= 1e-9
                        && f.acceleration.amax() <= 1e-9,
                    "{speed} m/s cruise at t = {time}: {f:?}"
                );
                steady += t.duration() / n as f64;
            }
        }
        assert!(steady >= 5.0, "{speed}: {steady} s steady");
        let s = summarize(t, 0.002);
        assert!(s.max_acceleration <= 4.0 + 1e-6, "{speed}: {s:?}");
        // The reference thrust stays positive (Hong Hu's propellers do not reverse).
        let f = flatness_summary(t, 0.005).unwrap();
        eprintln!("level {speed} m/s: {f:?}");
        assert!(f.min_thrust_accel.0 > 0.0, "{speed}: {f:?}");
    }
}

/// Steps the flatness transform from hover at 1 ms up to `until` (exactly) and returns the
/// reference there.
fn flatness_at(t: &Trajectory, until: f64) -> Reference {
    let flat = Flatness::honghu();
    let mut memory = Memory::hover(t.initial_body_z_or_default());
    let wind = Vector3::zeros();
    let n = (until / 0.001).floor() as usize;
    for i in 0..n {
        flat.transform(&t.evaluate(i as f64 * 0.001), &wind, &mut memory)
            .unwrap();
    }
    flat.transform(&t.evaluate(until), &wind, &mut memory)
        .unwrap()
}

#[test]
fn windows_are_traversed_with_the_planned_pose() {
    let cases = [
        (
            catalog::window_single().unwrap(),
            vec![catalog::WINDOW_SINGLE],
        ),
        (
            catalog::window_double().unwrap(),
            catalog::WINDOW_DOUBLE.to_vec(),
        ),
    ];
    for (entry, specs) in &cases {
        let t = &entry.trajectory;
        let times = catalog::window_times(entry.name);
        assert_eq!(times.len(), specs.len());
        assert!(t.start_state().is_at_rest(0.0) && t.end_state().is_at_rest(1e-9));
        assert!((t.start_state().position - v(0.0, 0.0, -50.0)).amax() < 1e-12);
        for (spec, &tw) in specs.iter().zip(&times) {
            let w = spec.state();
            assert!((w.position - Vector3::from(spec.center)).amax() < 1e-12);
            assert!((w.velocity - v(spec.speed, 0.0, 0.0)).amax() < 1e-12);
            let (lo, hi) = catalog::WINDOW_THRUST_BOUNDS;
            assert!((lo..=hi).contains(&w.thrust_accel));
            // R_t itself: x_b at 30° from v_t, y_b the long edge rolled by φ from horizontal.
            let x_b = w.rotation.column(0).into_owned();
            let y_b = w.rotation.column(1).into_owned();
            assert!((x_b.angle(&w.velocity).to_degrees() - 30.0).abs() < 1e-9);
            assert!((y_b.z.asin().to_degrees() - spec.roll_deg).abs() < 1e-9);
            assert!(y_b.dot(&w.velocity).abs() < 1e-9 && (y_b - w.long_edge).norm() < 1e-15);
            // The trajectory at the window.
            let f = t.evaluate(tw);
            assert!(
                (f.position - w.position).amax() <= 1e-9,
                "{}: {f:?}",
                entry.name
            );
            assert!(
                (f.velocity - w.velocity).amax() <= 1e-9,
                "{}: {f:?}",
                entry.name
            );
            assert!(
                (f.acceleration - w.acceleration).amax() <= 1e-8,
                "{}: {f:?}",
                entry.name
            );
            // The flatness transform's attitude there is R_t.
            let r = flatness_at(t, tw);
            let alpha = r.angle_of_attack.to_degrees();
            let y_ref = r.rotation.column(1).into_owned();
            let edge_err = y_ref.angle(&w.long_edge).to_degrees();
            let roll = y_ref.z.asin().to_degrees();
            let cos_err =
                (0.5 * ((r.rotation.transpose() * w.rotation).trace() - 1.0)).clamp(-1.0, 1.0);
            let att_err = cos_err.acos().to_degrees();
            eprintln!(
                "{} window at {tw} s: alpha {alpha:.4} deg, roll {roll:.4} deg, long-edge \
                 error {edge_err:.2e} deg, attitude error {att_err:.2e} deg, a_T {:.4} \
                 (a_T* {:.4}) m/s^2",
                entry.name, r.thrust_accel, w.thrust_accel
            );
            assert!((alpha - 30.0).abs() <= 0.5, "{}: alpha {alpha}", entry.name);
            assert!(edge_err <= 0.5, "{}: y_b {edge_err} deg off", entry.name);
            assert!(
                (roll - spec.roll_deg).abs() <= 0.5,
                "{}: roll {roll}",
                entry.name
            );
            assert!(
                att_err <= 0.5,
                "{}: attitude {att_err} deg off R_t",
                entry.name
            );
            assert!(
                (r.thrust_accel - w.thrust_accel).abs() <= 0.05,
                "{}",
                entry.name
            );
        }
    }
}

#[test]
fn windows_respect_thrust_and_rate_bounds() {
    // Lu §8.2: a_T within the actuator range, ‖ω‖ ≤ 200 °/s, along the whole trajectory
    // (Hong Hu flatness transform, no wind, 1 ms steps from hover).
    for entry in [
        catalog::window_single().unwrap(),
        catalog::window_double().unwrap(),
    ] {
        let f = flatness_summary(&entry.trajectory, 0.001).unwrap();
        eprintln!("{}: {f:?}", entry.name);
        assert!(f.min_thrust_accel.0 >= 0.5, "{}: {f:?}", entry.name);
        assert!(f.max_thrust_accel.0 <= 16.0, "{}: {f:?}", entry.name);
        assert!(
            f.max_angular_rate.0 <= 200f64.to_radians(),
            "{}: {f:?}",
            entry.name
        );
    }
}
