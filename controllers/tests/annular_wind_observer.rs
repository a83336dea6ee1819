//! The wind observer of the annular-wing cascade (`vtol_controllers::annular::wind_observer`):
//! its model against the plant's equations, its convergence in flight, its hold in hover, and
//! its refusals.

use nalgebra::{UnitQuaternion, Vector2, Vector3, Vector4};
use vtol_controllers::annular::cascade::{AllocationMode, MeasuredState, hover_state};
use vtol_controllers::annular::wind_observer::{WindObserver, WindObserverParams};
use vtol_controllers::annular::wind_sweep::{self, Manoeuvre, WindCase};
use vtol_controllers::annular::{AnnularError, attitude_from_thrust_axis};
use vtol_models::annular::dynamics::{AnnularState, derivatives, plant_input};
use vtol_models::annular::noise::WingCoefficientNoise;
use vtol_models::annular::params::AnnularParams;

/// Cruise-like state: 10 m/s north, thrust axis tilted 80° forward, rotors near trim.
fn cruise() -> AnnularState {
    let k_b = Vector3::new(80f64.to_radians().sin(), 0.0, -80f64.to_radians().cos());
    AnnularState {
        position: Vector3::new(0.0, 0.0, -20.0),
        velocity: Vector3::new(10.0, 0.0, 0.0),
        attitude: attitude_from_thrust_axis(&k_b, 0.0),
        angular_velocity: Vector3::new(0.1, -0.2, 0.05),
        rotor_speed: Vector4::new(620.0, 610.0, 630.0, 615.0),
    }
}

fn observer() -> WindObserver {
    WindObserver::new(AnnularParams::white(), WindObserverParams::default()).unwrap()
}

#[test]
fn model_acceleration_is_the_plants_translational_equation() {
    let p = AnnularParams::white();
    let x = cruise();
    let o = observer();
    for wind in [Vector2::zeros(), Vector2::new(2.0, -3.0)] {
        let w = Vector3::new(wind.x, wind.y, 0.0);
        let u = plant_input(
            &p,
            &x,
            w,
            &WingCoefficientNoise::default(),
            Vector4::zeros(),
        );
        let plant = derivatives(&p, &x, &u).velocity;
        let model = o.model_acceleration(&x, &wind);
        assert!((model - plant).norm() < 1e-12, "{model} vs {plant}");
    }
}

#[test]
fn sensitivity_matches_a_finer_difference_and_vanishes_in_hover() {
    let o = observer();
    let x = cruise();
    let w = Vector2::new(1.0, 2.0);
    let j = o.sensitivity(&x, &w);
    let h = 1e-4;
    for (k, axis) in [Vector2::x(), Vector2::y()].into_iter().enumerate() {
        let fine = (o.model_acceleration(&x, &(w + axis * h))
            - o.model_acceleration(&x, &(w - axis * h)))
            / (2.0 * h);
        assert!(
            (j.column(k) - fine).norm() < 1e-3 * (1.0 + fine.norm()),
            "{j} vs {fine}"
        );
    }
    // At 10 m/s the crosswind moves the side force by about 1 m/s² per m/s.
    assert!(j.norm() > 0.5, "{j}");
    let hover = hover_state(&AnnularParams::white(), Vector3::zeros(), 0.0);
    assert!(o.sensitivity(&hover, &Vector2::zeros()).norm() < 0.2 * j.norm());
}

#[test]
fn estimate_converges_in_crosswind_flight() {
    // 3 m/s toward the east across the line, and the §5 gust across it.
    for case in [
        WindCase::steady(Manoeuvre::Line, 3.0, 2),
        WindCase::section5_gust(Manoeuvre::Line, 2, 6.0),
    ] {
        let s = wind_sweep::fly(&case, AllocationMode::Algorithm1).unwrap();
        // At cruise (4–9 s out) and 1 s after the gust's end.
        let at = |t0: f64, t1: f64| {
            let e: Vec<f64> = s
                .iter()
                .filter(|x| x.time >= t0 && x.time < t1)
                .map(|x| (x.wind_estimate - x.wind).norm())
                .collect();
            e.iter().copied().fold(0.0, f64::max)
        };
        let cruise = if case.gust.is_some() {
            at(9.0, 10.0)
        } else {
            at(4.0, 9.0)
        };
        assert!(cruise < 0.15, "{}: {cruise} m/s", case.label());
    }
}

#[test]
fn estimate_holds_in_calm_hover() {
    let p = AnnularParams::white();
    let mut o = observer();
    let x = hover_state(&p, Vector3::new(0.0, 0.0, -20.0), 0.0);
    for _ in 0..1000 {
        o.step(0.002, &MeasuredState::from(&x)).unwrap();
    }
    assert!(o.wind().norm() < 1e-3, "{}", o.wind());
}

#[test]
fn refuses_bad_parameters_and_inputs_by_name() {
    let p = AnnularParams::white();
    for (name, params) in [
        (
            "velocity_gain",
            WindObserverParams {
                velocity_gain: -1.0,
                ..Default::default()
            },
        ),
        (
            "adaptation_rate",
            WindObserverParams {
                adaptation_rate: f64::NAN,
                ..Default::default()
            },
        ),
        (
            "damping",
            WindObserverParams {
                damping: 0.0,
                ..Default::default()
            },
        ),
        (
            "max_wind",
            WindObserverParams {
                max_wind: f64::INFINITY,
                ..Default::default()
            },
        ),
        (
            "sensitivity_every",
            WindObserverParams {
                sensitivity_every: 0,
                ..Default::default()
            },
        ),
    ] {
        let e = WindObserver::new(p.clone(), params).unwrap_err();
        assert!(
            matches!(&e, AnnularError::InvalidParameter { name: n, .. } if *n == name),
            "{e}"
        );
    }
    let mut o = observer();
    let mut m = MeasuredState::from(&cruise());
    m.velocity.y = f64::NAN;
    let e = o.step(0.002, &m).unwrap_err();
    assert!(e.to_string().contains("velocity"), "{e}");
    m = MeasuredState::from(&cruise());
    m.attitude = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(2.0, 0.0, 0.0, 0.0));
    assert!(o.step(0.002, &m).is_err());
    assert!(o.step(0.0, &MeasuredState::from(&cruise())).is_err());
    // Nothing was learnt from the refused samples.
    assert_eq!(o.wind(), Vector3::zeros());
}
