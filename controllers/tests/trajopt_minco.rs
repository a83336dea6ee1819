//! MINCO (`s = 4`) alone: the minimum-snap solution, its energy, and the adjoint gradients.

use nalgebra::Vector3;
use vtol_controllers::trajectory::{FlatOutput, MinSnapOptions, Waypoint, min_snap_with};
use vtol_controllers::trajopt::minco::{EndCondition, Minco};

fn head() -> FlatOutput {
    FlatOutput {
        position: Vector3::new(0.0, 0.0, -50.0),
        velocity: Vector3::new(2.0, -1.0, 0.5),
        acceleration: Vector3::new(0.3, 0.2, -0.4),
        jerk: Vector3::new(0.1, -0.2, 0.05),
        snap: Vector3::new(0.02, 0.01, -0.03),
    }
}

fn tail() -> FlatOutput {
    FlatOutput {
        position: Vector3::new(30.0, 8.0, -55.0),
        velocity: Vector3::new(6.0, 1.0, -0.5),
        acceleration: Vector3::new(-0.5, 0.4, 0.1),
        jerk: Vector3::new(0.0, 0.1, -0.1),
        snap: Vector3::new(-0.05, 0.0, 0.04),
    }
}

fn points() -> Vec<Vector3<f64>> {
    vec![
        Vector3::new(6.0, 1.0, -51.0),
        Vector3::new(13.0, 4.0, -50.0),
        Vector3::new(22.0, 5.0, -53.0),
    ]
}

const DURATIONS: [f64; 4] = [1.3, 0.8, 2.1, 1.6];

fn minco(head_c: EndCondition, tail_c: EndCondition, pieces: usize) -> Minco {
    Minco::new(
        pieces,
        head().derivatives(),
        head_c,
        tail().derivatives(),
        tail_c,
    )
}

#[test]
fn minco_equals_the_closed_form_minimum_snap_of_the_builder() {
    let mut m = minco(EndCondition::Jerk, EndCondition::Jerk, 4);
    m.solve(&points(), &DURATIONS).unwrap();
    let mut t = 0.0;
    let mut waypoints = vec![Waypoint::from_state(0.0, &head())];
    waypoints[0].snap = None;
    for (p, d) in points().iter().zip(DURATIONS) {
        t += d;
        waypoints.push(Waypoint::new(t, *p));
    }
    let mut last = Waypoint::from_state(t + DURATIONS[3], &tail());
    last.snap = None;
    waypoints.push(last);
    let options = MinSnapOptions {
        order: 7,
        rest_boundaries: false,
    };
    let builder = min_snap_with(&waypoints, &options).unwrap();
    let ours = m.trajectory(0.0, None, "minco").unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..=580 {
        let t = k as f64 * 0.01;
        let (a, b) = (ours.evaluate(t), builder.evaluate(t));
        for (x, y) in a.derivatives().iter().zip(b.derivatives()) {
            worst = worst.max((x - y).amax());
        }
    }
    assert!(worst < 1e-7, "MINCO and the builder differ by {worst:e}");
    assert!((m.snap_energy() - builder.snap_cost()).abs() < 1e-8 * builder.snap_cost());
}

#[test]
fn minco_meets_its_end_conditions_and_is_c6_at_the_knots() {
    for (h, t, pieces) in [
        (EndCondition::Jerk, EndCondition::Jerk, 4),
        (EndCondition::Snap, EndCondition::Snap, 4),
        (EndCondition::Snap, EndCondition::Jerk, 2),
        (EndCondition::Snap, EndCondition::Snap, 1),
    ] {
        let mut m = minco(h, t, pieces);
        m.solve(&points()[..pieces - 1], &DURATIONS[..pieces])
            .unwrap();
        let fixed = |c: EndCondition| if c == EndCondition::Snap { 5 } else { 4 };
        for d in 0..fixed(h) {
            let e = (m.derivative(0, 0.0, d) - head().derivatives()[d]).amax();
            assert!(e < 1e-9, "{h:?}/{t:?}/{pieces}: head p^({d}) off by {e:e}");
        }
        let last = pieces - 1;
        for d in 0..fixed(t) {
            let e = (m.derivative(last, DURATIONS[last], d) - tail().derivatives()[d]).amax();
            assert!(e < 1e-8, "{h:?}/{t:?}/{pieces}: tail p^({d}) off by {e:e}");
        }
        for (i, (&t, q)) in DURATIONS.iter().zip(points()).enumerate().take(last) {
            assert!((m.derivative(i, t, 0) - q).amax() < 1e-9);
            for d in 0..=6 {
                let jump = m.derivative(i, t, d) - m.derivative(i + 1, 0.0, d);
                assert!(jump.amax() < 1e-7 * (1.0 + m.derivative(i, t, d).amax()));
            }
        }
    }
}

/// `E(q, T)` and its gradient by the adjoint, against central differences.
#[test]
fn snap_energy_gradient_matches_finite_differences() {
    for (h, t) in [
        (EndCondition::Jerk, EndCondition::Jerk),
        (EndCondition::Snap, EndCondition::Snap),
    ] {
        let mut m = minco(h, t, 4);
        let energy = |m: &mut Minco, q: &[Vector3<f64>], d: &[f64]| {
            m.solve(q, d).unwrap();
            m.snap_energy()
        };
        m.solve(&points(), &DURATIONS).unwrap();
        let mut grad_c = vec![[0.0; 3]; m.coefficient_count()];
        let mut grad_t = vec![0.0; 4];
        m.add_snap_energy_gradient(&mut grad_c, &mut grad_t);
        let mut grad_q = vec![Vector3::zeros(); 3];
        m.propagate(&grad_c, &mut grad_t, &mut grad_q);
        let e0 = m.snap_energy();
        for i in 0..3 {
            for a in 0..3 {
                let h = 1e-5;
                let (mut qp, mut qm) = (points(), points());
                qp[i][a] += h;
                qm[i][a] -= h;
                let fd =
                    (energy(&mut m, &qp, &DURATIONS) - energy(&mut m, &qm, &DURATIONS)) / (2.0 * h);
                assert!(
                    (fd - grad_q[i][a]).abs() < 1e-5 * (1.0 + e0),
                    "dE/dq[{i}][{a}]: {fd} vs {}",
                    grad_q[i][a]
                );
            }
        }
        for i in 0..4 {
            let h = 1e-6;
            let (mut tp, mut tm) = (DURATIONS, DURATIONS);
            tp[i] += h;
            tm[i] -= h;
            let fd = (energy(&mut m, &points(), &tp) - energy(&mut m, &points(), &tm)) / (2.0 * h);
            assert!(
                (fd - grad_t[i]).abs() < 1e-5 * (1.0 + e0),
                "dE/dT[{i}]: {fd} vs {}",
                grad_t[i]
            );
        }
    }
}

#[test]
fn bad_inputs_are_errors() {
    let mut m = minco(EndCondition::Jerk, EndCondition::Jerk, 4);
    assert!(m.solve(&points()[..2], &DURATIONS).is_err());
    let mut d = DURATIONS;
    d[2] = 0.0;
    assert!(
        m.solve(&points(), &d)
            .unwrap_err()
            .to_string()
            .contains("duration 2")
    );
    d[2] = f64::NAN;
    assert!(m.solve(&points(), &d).is_err());
}
