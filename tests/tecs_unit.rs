//! The `tecs` unit against the plain-Rust `vtol_controllers::tailsitter::tecs::TecsController`
//! it wraps: equal commands and diagnostics sample by sample in Co-Simulation and at the time
//! events of Model Exchange, bad parameters refused by name (package the FMUs first; the tests
//! read `$CARGO_TARGET_DIR/fmu/<id>.fmu`).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiInstance;
use nalgebra::{UnitQuaternion, Vector3};
use vtol_controllers::tailsitter::tecs::{NavState, TecsConfig, TecsController};

const DT: f64 = 0.01;

/// The measured state at sample `k`: 60 m from the circle's centre (10 m outside), 1 m below
/// its altitude and climbing, 17 m/s along a curve, nose pitched and banked, the pitot
/// reading a slowly varying airspeed. Not a flight, but every loop sees an error that changes.
fn input(k: usize) -> (NavState, f64) {
    let t = k as f64 * DT;
    let psi = 0.3 * t;
    let c = TecsConfig::default().loiter.center;
    let position = c + Vector3::new(-60.0 * psi.cos(), -60.0 * psi.sin(), 1.0 - 0.2 * t);
    let velocity = Vector3::new(17.0 * psi.sin(), -17.0 * psi.cos(), -0.2);
    let attitude = UnitQuaternion::from_euler_angles(0.3 * (2.0 * t).sin(), 0.25, psi - 1.5);
    let airspeed = 17.0 + 0.5 * (1.3 * t).sin();
    (
        NavState {
            position,
            velocity,
            attitude,
        },
        airspeed,
    )
}

fn set_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, k: usize) {
    let (s, airspeed) = input(k);
    let q = s.attitude.quaternion();
    set_vector(imp, inst, "position", s.position.as_slice());
    set_vector(imp, inst, "velocity", s.velocity.as_slice());
    set_vector(imp, inst, "attitude", &[q.w, q.i, q.j, q.k]);
    inst.set_real(&[vr(imp, "airspeed")], &[airspeed]).unwrap();
}

const OUTPUTS: [&str; 14] = [
    "thrust_accel_cmd",
    "angular_velocity_cmd[1]",
    "angular_velocity_cmd[2]",
    "angular_velocity_cmd[3]",
    "position_ref[1]",
    "position_ref[2]",
    "position_ref[3]",
    "attitude_ref[1]",
    "attitude_ref[2]",
    "attitude_ref[3]",
    "attitude_ref[4]",
    "pitch_setpoint",
    "bank_setpoint",
    "total_energy_rate_error",
];

fn outputs<I: Common>(imp: &Fmi2Import, inst: &mut I) -> Vec<f64> {
    let mut v = vec![0.0; OUTPUTS.len()];
    inst.get_real(&vrs(imp, &OUTPUTS), &mut v).unwrap();
    v
}

/// The library controller over samples 0..n: the outputs after each.
fn library(n: usize) -> Vec<Vec<f64>> {
    let mut c = TecsController::new(TecsConfig::default()).unwrap();
    (0..n)
        .map(|k| {
            let (s, airspeed) = input(k);
            // The start sample does not seed the loops (`TecsController::preview`).
            let out = if k == 0 {
                c.preview(DT, &s, airspeed)
            } else {
                c.step(DT, &s, airspeed)
            };
            let d = out.diagnostics;
            let q = d.attitude_ref.quaternion();
            let mut v = vec![out.thrust_accel];
            v.extend_from_slice(out.angular_velocity.as_slice());
            v.extend_from_slice(d.position_ref.as_slice());
            v.extend_from_slice(&[q.w, q.i, q.j, q.k]);
            v.extend_from_slice(&[d.energy.pitch, d.guidance.bank, d.energy.total_rate_error]);
            v
        })
        .collect()
}

/// Equal to rounding: the cdylib and this test are compiled apart.
fn same(fmu: &[f64], lib: &[f64], what: &str) {
    for ((a, b), name) in fmu.iter().zip(lib).zip(OUTPUTS) {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1.0),
            "{what}: {name} FMU {a}, library {b}"
        );
    }
}

#[test]
fn tecs_cs_samples_are_the_library_controller() {
    let n = 800;
    let want = library(n);
    let imp = import("tecs");
    let mut cs = imp.instantiate_cs("tecs_cs", false, true).unwrap();
    set_inputs(&imp, &mut cs, 0);
    FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    same(
        &outputs(&imp, &mut cs),
        &want[0],
        "sample 0 at initialization",
    );
    for (k, w) in want.iter().enumerate().skip(1) {
        set_inputs(&imp, &mut cs, k);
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
    // The loops did work: the thrust and the bank moved.
    let thrust: Vec<f64> = want.iter().map(|w| w[0]).collect();
    let spread = thrust.iter().cloned().fold(f64::MIN, f64::max)
        - thrust.iter().cloned().fold(f64::MAX, f64::min);
    assert!(spread > 0.1, "thrust spread {spread}");
    assert!(
        want.iter().all(|w| w[12] > 0.0),
        "bank right towards the centre"
    );
}

#[test]
fn tecs_me_time_events_sample_the_same_sequence() {
    let n = 300;
    let want = library(n);
    let imp = import("tecs");
    let mut me = imp.instantiate_me("tecs_me", false, true).unwrap();
    me_follows_samples(
        &mut me,
        DT,
        &want,
        &|me, k| set_inputs(&imp, me, k),
        &|me| outputs(&imp, me),
        &|a, b, what| same(a, b, what),
    );
}

#[test]
fn bad_parameters_are_refused_by_name() {
    rejects_parameter("tecs", "time_constant", 0.0);
    rejects_parameter("tecs", "integrator_gain_throttle", -0.1);
    rejects_parameter("tecs", "speed_weight", 3.0);
    rejects_parameter("tecs", "thrust_trim", 40.0);
    rejects_parameter("tecs", "pitch_max", -1.0);
    rejects_parameter("tecs", "radius", 0.0);
    rejects_parameter("tecs", "direction", 0.5);
    rejects_parameter("tecs", "l1_period", f64::NAN);
    rejects_parameter("tecs", "sample_period", 0.0);
    rejects_parameter("tecs", "airspeed_setpoint", -5.0);
    rejects_parameter("tecs", "attitude_gain[3]", -1.0);
}
