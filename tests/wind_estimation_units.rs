//! Wind estimation through the FMUs: the pitot of `sensors` (`airspeed_measured`) and the
//! `wind_estimator` unit against the plain-Rust `vtol_models::sensors` and
//! `vtol_controllers::wind_estimation` they wrap. Equal outputs sample by sample in
//! Co-Simulation and at the time events of Model Exchange, the surrogate wind 0 without
//! compensation and held or 0 below the gate, bad parameters refused by name (package the FMUs first; the tests read
//! `$CARGO_TARGET_DIR/fmu/<id>.fmu`).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiInstance;
use nalgebra::{UnitQuaternion, Vector3};
use vtol_controllers::wind_estimation::{AirspeedSample, WindEstimator, WindEstimatorParams};
use vtol_models::rigid_body::RigidBodyState;
use vtol_models::sensors::{SensorParams, measure_airspeed};

const DT: f64 = 0.01;
const WIND: Vector3<f64> = Vector3::new(-2.0, 2.5, 0.0);

/// The truth at sample `k`: hover (nose up, the pitot reads nothing) for the first second,
/// then a circle of radius 40 m at 10 m/s airspeed, nose 0.2 rad above the air velocity.
fn truth(k: usize) -> RigidBodyState {
    let t = k as f64 * DT;
    let (velocity, attitude) = if t < 1.0 {
        (
            Vector3::new(0.1, 0.0, 0.0),
            UnitQuaternion::from_euler_angles(0.0, std::f64::consts::FRAC_PI_2, 0.3),
        )
    } else {
        let psi = 10.0 / 40.0 * (t - 1.0);
        let air = Vector3::new(psi.cos(), psi.sin(), 0.0) * 10.0;
        (air + WIND, UnitQuaternion::from_euler_angles(0.0, 0.2, psi))
    };
    RigidBodyState {
        position: Vector3::new(0.0, 0.0, -30.0),
        velocity,
        attitude,
        angular_velocity: Vector3::zeros(),
    }
}

fn pitot() -> SensorParams {
    SensorParams {
        airspeed_std: 0.3,
        airspeed_bias: 0.1,
        seed: 11,
        ..SensorParams::default()
    }
}

/// The estimator's inputs at sample `k`: the true velocity and attitude, the library pitot.
fn sample(k: usize) -> AirspeedSample {
    let x = truth(k);
    AirspeedSample {
        velocity: x.velocity,
        attitude: x.attitude,
        airspeed: measure_airspeed(&pitot(), k as u64, &x, &WIND),
    }
}

fn set_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, s: &AirspeedSample) {
    set_vector(imp, inst, "velocity", s.velocity.as_slice());
    set_vector(imp, inst, "attitude", &wxyz(&s.attitude));
    inst.set_real(&[vr(imp, "airspeed")], &[s.airspeed])
        .unwrap();
}

/// wind_estimate[1..3], wind_variance[1..2], updating.
fn outputs<I: Common>(imp: &Fmi2Import, inst: &mut I) -> (Vec<f64>, bool) {
    let names = [
        "wind_estimate[1]",
        "wind_estimate[2]",
        "wind_estimate[3]",
        "wind_variance[1]",
        "wind_variance[2]",
    ];
    let mut v = vec![0.0; names.len()];
    inst.get_real(&vrs(imp, &names), &mut v).unwrap();
    let mut b = [0];
    inst.get_boolean(&[vr(imp, "updating")], &mut b).unwrap();
    (v, b[0] != 0)
}

/// The same outputs to rounding: the FMU's cdylib and this test are compiled apart, and the
/// compiler may fuse or reorder a multiply-add differently in each.
fn same(fmu: &(Vec<f64>, bool), lib: &(Vec<f64>, bool), what: &str) {
    assert_eq!(fmu.1, lib.1, "{what}: updating");
    for (a, b) in fmu.0.iter().zip(&lib.0) {
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1.0),
            "{what}: FMU {fmu:?}, library {lib:?}"
        );
    }
}

/// The library filter over samples 0..n: the outputs after each.
fn library(n: usize, params: WindEstimatorParams) -> Vec<(Vec<f64>, bool)> {
    let mut filter = WindEstimator::new(params).unwrap();
    (0..n)
        .map(|k| {
            let updated = filter.step(&sample(k));
            let mut v = filter.wind().as_slice().to_vec();
            v.extend_from_slice(filter.variance().as_slice());
            (v, updated)
        })
        .collect()
}

#[test]
fn estimator_cs_samples_are_the_library_filter() {
    let n = 1500;
    let want = library(n, WindEstimatorParams::default());
    let imp = import("wind_estimator");
    let mut cs = imp.instantiate_cs("west_cs", false, true).unwrap();
    set_inputs(&imp, &mut cs, &sample(0));
    FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    same(
        &outputs(&imp, &mut cs),
        &want[0],
        "sample 0 at initialization",
    );
    for (k, w) in want.iter().enumerate().skip(1) {
        set_inputs(&imp, &mut cs, &sample(k));
        let t = (k - 1) as f64 * DT;
        cs.do_step(t, 0.5 * DT, true).unwrap();
        same(
            &outputs(&imp, &mut cs),
            &want[k - 1],
            &format!("held before sample {k}"),
        );
        cs.do_step(t + 0.5 * DT, 0.5 * DT, true).unwrap();
        same(&outputs(&imp, &mut cs), w, &format!("sample {k}"));
    }
    // The flight exercised both sides of the gate, and the estimate converged.
    assert!(!want[50].1 && want[n - 1].1);
    let last = &want[n - 1].0;
    assert!((last[0] - WIND.x).hypot(last[1] - WIND.y) < 0.3, "{last:?}");
}

#[test]
fn estimator_me_time_events_sample_the_same_sequence() {
    let n = 400;
    let want = library(n, WindEstimatorParams::default());
    let imp = import("wind_estimator");
    let mut me = imp.instantiate_me("west_me", false, true).unwrap();
    me_follows_samples(
        &mut me,
        DT,
        &want,
        &|me, k| set_inputs(&imp, me, &sample(k)),
        &|me| outputs(&imp, me),
        &same,
    );
}

fn surrogate<I: Common>(imp: &Fmi2Import, inst: &mut I) -> [f64; 3] {
    let names = [
        "surrogate_wind[1]",
        "surrogate_wind[2]",
        "surrogate_wind[3]",
    ];
    let mut v = [0.0; 3];
    inst.get_real(&vrs(imp, &names), &mut v).unwrap();
    v
}

#[test]
fn without_compensation_the_surrogate_wind_is_zero_and_the_filter_still_estimates() {
    let want = library(600, WindEstimatorParams::default());
    let imp = import("wind_estimator");
    let mut cs = imp.instantiate_cs("west_off", false, true).unwrap();
    cs.set_boolean(&[vr(&imp, "compensate")], &[0]).unwrap();
    set_inputs(&imp, &mut cs, &sample(0));
    FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    for (k, w) in want.iter().enumerate().skip(1) {
        set_inputs(&imp, &mut cs, &sample(k));
        cs.do_step((k - 1) as f64 * DT, DT, true).unwrap();
        same(&outputs(&imp, &mut cs), w, &format!("sample {k}"));
        assert_eq!(surrogate(&imp, &mut cs), [0.0; 3], "sample {k}");
    }
    assert!(want[599].1, "the filter updated");
}

/// Circle for 4 s, then back in hover (the pitot reads 0) for 1 s.
fn circle_then_hover(k: usize) -> AirspeedSample {
    if k < 400 { sample(k + 100) } else { sample(0) }
}

#[test]
fn below_the_gate_the_surrogate_wind_holds_the_estimate_or_is_zero() {
    let imp = import("wind_estimator");
    for hold in [true, false] {
        let mut cs = imp
            .instantiate_cs(&format!("west_hold_{hold}"), false, true)
            .unwrap();
        cs.set_boolean(&[vr(&imp, "hold_at_low_airspeed")], &[hold as i32])
            .unwrap();
        set_inputs(&imp, &mut cs, &circle_then_hover(0));
        FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
        Common::exit_initialization_mode(&mut cs).unwrap();
        let mut last_update = Vec::new();
        for k in 1..500 {
            set_inputs(&imp, &mut cs, &circle_then_hover(k));
            cs.do_step((k - 1) as f64 * DT, DT, true).unwrap();
            let (v, updating) = outputs(&imp, &mut cs);
            let w_bar = surrogate(&imp, &mut cs);
            assert_eq!(updating, k < 400, "sample {k}");
            if updating {
                last_update = v[..3].to_vec();
                assert!(last_update[0] != 0.0 && last_update[1] != 0.0);
                assert_eq!(&w_bar[..], &v[..3], "sample {k}");
            } else {
                // The estimate is held either way; w̄ holds it or is 0.
                assert_eq!(&v[..3], &last_update[..], "sample {k}");
                let want = if hold {
                    last_update.clone()
                } else {
                    vec![0.0; 3]
                };
                assert_eq!(&w_bar[..], &want[..], "hold {hold}, sample {k}");
            }
        }
    }
}

#[test]
fn sensors_pitot_is_the_library_reading() {
    let imp = import("sensors");
    let mut cs = imp.instantiate_cs("pitot_cs", false, true).unwrap();
    let p = pitot();
    let period = 0.01;
    for (name, value) in [
        ("airspeed_std", p.airspeed_std),
        ("airspeed_bias", p.airspeed_bias),
        ("sample_period", period),
    ] {
        cs.set_real(&[vr(&imp, name)], &[value]).unwrap();
    }
    cs.set_integer(&[vr(&imp, "seed")], &[p.seed as i32])
        .unwrap();
    let set_truth = |cs: &mut _, k: usize| {
        let x = truth(k);
        set_vector(&imp, cs, "velocity", x.velocity.as_slice());
        set_vector(&imp, cs, "attitude", &wxyz(&x.attitude));
        set_vector(&imp, cs, "wind", WIND.as_slice());
    };
    set_truth(&mut cs, 0);
    FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    let read = |cs: &mut _| {
        let mut v = [0.0];
        Common::get_real(cs, &[vr(&imp, "airspeed_measured")], &mut v).unwrap();
        v[0]
    };
    assert_eq!(read(&mut cs), measure_airspeed(&p, 0, &truth(0), &WIND));
    for k in 1..300 {
        set_truth(&mut cs, k);
        cs.do_step((k - 1) as f64 * period, period, true).unwrap();
        let want = measure_airspeed(&p, k as u64, &truth(k), &WIND);
        assert_eq!(read(&mut cs), want, "sample {k}");
    }
    // In the circle the reading is the airspeed along the nose, 10 cos 0.2 plus the bias.
    let mean = (200..300)
        .map(|k| measure_airspeed(&p, k, &truth(k as usize), &WIND))
        .sum::<f64>()
        / 100.0;
    assert!((mean - (10.0 * 0.2_f64.cos() + 0.1)).abs() < 0.1, "{mean}");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    rejects_parameter("wind_estimator", "process_noise", -0.1);
    rejects_parameter("wind_estimator", "airspeed_noise_std", 0.0);
    rejects_parameter("wind_estimator", "initial_std", f64::NAN);
    rejects_parameter("wind_estimator", "airspeed_min", -1.0);
    rejects_parameter("wind_estimator", "sample_period", 0.0);
    rejects_parameter("sensors", "airspeed_std", -0.2);
    rejects_parameter("sensors", "airspeed_bias", f64::INFINITY);
}
