//! The objective of problem (48) (cost through the flatness transform plus penalties) and its
//! gradient in the decision vector, against central differences.

use nalgebra::Vector3;
use vtol_controllers::flatness::{Flatness, Memory};
use vtol_controllers::trajectory::FlatOutput;
use vtol_controllers::trajopt::minco::EndCondition;
use vtol_controllers::trajopt::penalty::{duration_of, smoothed_l1, tau_of};
use vtol_controllers::trajopt::{
    Bounds, Segment, SegmentLayout, SegmentObjective, SegmentWaypoint, Weights,
};

/// A banked entry from level flight at 10 m/s to 14 m/s, tight bounds so that every penalty
/// is active somewhere along the initial guess.
fn segment(bounds: Bounds) -> Segment {
    let start =
        FlatOutput::constant_velocity(Vector3::new(0.0, 0.0, -50.0), Vector3::new(10.0, 0.0, 0.0));
    let mut end = FlatOutput::constant_velocity(
        Vector3::new(30.0, 12.0, -52.0),
        Vector3::new(8.0, 10.0, -1.0),
    );
    end.acceleration = Vector3::new(-2.0, 1.5, 0.0);
    Segment {
        start,
        end,
        ends: (EndCondition::Snap, EndCondition::Snap),
        waypoints: vec![SegmentWaypoint {
            position: Vector3::new(16.0, 3.0, -50.5),
            time: None,
        }],
        duration: None,
        free_points: 2,
        bounds,
        weights: Weights::default(),
        wind: Vector3::new(1.0, -0.5, 0.0),
        memory: Memory::hover(Vector3::x()),
        samples_per_piece: 8,
        initial_speed: 11.0,
    }
}

fn check_gradient(bounds: Bounds) {
    let flatness = Flatness::honghu();
    let s = segment(bounds);
    let layout = SegmentLayout::new(&s);
    let mut objective = SegmentObjective::new(&s, &flatness, &layout).unwrap();
    let x0: Vec<f64> = objective
        .initial_guess()
        .iter()
        .enumerate()
        .map(|(i, x)| x + 0.05 * (i as f64).sin())
        .collect();
    let n = x0.len();
    let mut grad = vec![0.0; n];
    let f0 = objective.evaluate(&x0, &mut grad);
    assert!(f0.is_finite());
    let mut scratch = vec![0.0; n];
    for i in 0..n {
        let h = 1e-6 * (1.0 + x0[i].abs());
        let (mut xp, mut xm) = (x0.clone(), x0.clone());
        xp[i] += h;
        xm[i] -= h;
        let fd = (objective.evaluate(&xp, &mut scratch) - objective.evaluate(&xm, &mut scratch))
            / (2.0 * h);
        let tol = 1e-4 * (1.0 + fd.abs().max(grad[i].abs()));
        assert!(
            (fd - grad[i]).abs() < tol,
            "component {i} of {n}: analytic {} vs central difference {fd} (f = {f0})",
            grad[i]
        );
    }
}

#[test]
fn objective_gradient_matches_finite_differences_without_active_penalties() {
    check_gradient(Bounds {
        thrust_accel: [0.0, 1e3],
        angular_velocity_max: 1e3,
        speed_max: 1e3,
        min_specific_force: 1e-3,
    });
}

#[test]
fn penalty_gradient_matches_finite_differences() {
    // a_T, ‖ω‖ and speed bounds tight enough to be violated along the guess.
    check_gradient(Bounds {
        thrust_accel: [8.5, 10.5],
        angular_velocity_max: 0.3,
        speed_max: 11.0,
        min_specific_force: 9.9,
    });
}

#[test]
fn smooth_maps_have_their_derivatives() {
    for x in [-0.3, 0.0, 1e-3, 5e-3, 9.9e-3, 0.02, 3.0] {
        let h = 1e-7;
        let fd = (smoothed_l1(x + h).0 - smoothed_l1(x - h).0) / (2.0 * h);
        assert!((fd - smoothed_l1(x).1).abs() < 1e-6, "smoothed_l1'({x})");
    }
    for tau in [-4.0, -1.0, -1e-3, 0.5, 3.0] {
        let h = 1e-7;
        let fd = (duration_of(tau + h).0 - duration_of(tau - h).0) / (2.0 * h);
        assert!(
            (fd - duration_of(tau).1).abs() < 1e-6 * (1.0 + fd.abs()),
            "duration_of'({tau})"
        );
        assert!((tau_of(duration_of(tau).0) - tau).abs() < 1e-12);
        assert!(duration_of(tau).0 > 0.0);
    }
}
