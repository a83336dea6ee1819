//! The `linear_transition` FMU against the plain-Rust
//! `vtol_controllers::tailsitter::linear_transition` it wraps: equal commands sample by sample
//! in Co-Simulation and at the time events of Model Exchange, through every phase of a short
//! schedule, and bad parameters refused by name (package the FMUs first; the tests read
//! `$CARGO_TARGET_DIR/fmu/<id>.fmu`).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiInstance;
use nalgebra::Vector3;
use vtol_controllers::tailsitter::attitude::tailsitter_attitude;
use vtol_controllers::tailsitter::linear_transition::{
    LinearTransition, LinearTransitionParams, Measurement,
};

const DT: f64 = 0.01;

/// A schedule that passes every phase in 4 s: forward ramp 0.5–1.5 s, level to 2 s, backward
/// ramp to 3 s, then the final hover.
const SCHEDULE: [(&str, f64); 4] = [
    ("transition_start", 0.5),
    ("ramp_duration", 1.0),
    ("level_duration", 0.5),
    ("ramp_duration_back", 1.0),
];

fn params() -> LinearTransitionParams {
    let mut p = LinearTransitionParams::default();
    p.schedule.transition_start = 0.5;
    p.schedule.ramp_duration = 1.0;
    p.schedule.level_duration = 0.5;
    p.schedule.ramp_duration_back = 1.0;
    p
}

/// The measured state at sample `k`: a vehicle that roughly follows the schedule, off the
/// altitude and the line by a few tenths of a metre, its attitude off the set-point.
fn measurement(k: usize) -> Measurement {
    let t = k as f64 * DT;
    let pitch = params().schedule.pitch(t) + 0.08 * (1.7 * t).sin();
    Measurement {
        position: Vector3::new(
            3.0 * t * t,
            0.4 * (0.9 * t).sin(),
            -50.0 + 0.6 * (1.3 * t).sin(),
        ),
        velocity: Vector3::new(6.0 * t, 0.36 * (0.9 * t).cos(), 0.78 * (1.3 * t).cos()),
        attitude: tailsitter_attitude(0.05 * (2.1 * t).sin(), pitch, 0.04 * (1.1 * t).cos()),
    }
}

fn set_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, m: &Measurement) {
    set_vector(imp, inst, "position", m.position.as_slice());
    set_vector(imp, inst, "velocity", m.velocity.as_slice());
    set_vector(imp, inst, "attitude", &wxyz(&m.attitude));
}

fn set_schedule<I: Common>(imp: &Fmi2Import, inst: &mut I) {
    for (name, value) in SCHEDULE {
        inst.set_real(&[vr(imp, name)], &[value]).unwrap();
    }
}

const OUTPUTS: [&str; 12] = [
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
    "pitch_ref",
];

/// The Real outputs in the order of `OUTPUTS`, and the phase.
fn outputs<I: Common>(imp: &Fmi2Import, inst: &mut I) -> (Vec<f64>, i32) {
    let mut v = vec![0.0; 12];
    inst.get_real(&vrs(imp, &OUTPUTS), &mut v).unwrap();
    let mut p = [0];
    inst.get_integer(&[vr(imp, "phase")], &mut p).unwrap();
    (v, p[0])
}

/// The library controller over samples 0..n: the outputs after each.
fn library(n: usize) -> Vec<(Vec<f64>, i32)> {
    let mut c = LinearTransition::new(params()).unwrap();
    (0..n)
        .map(|k| {
            let cmd = c.step(k as f64 * DT, &measurement(k));
            let mut v = vec![cmd.thrust_accel];
            v.extend_from_slice(cmd.angular_velocity.as_slice());
            v.extend_from_slice(cmd.position_ref.as_slice());
            v.extend_from_slice(&wxyz(&cmd.attitude_ref));
            v.push(cmd.pitch_ref);
            (v, cmd.phase as i32)
        })
        .collect()
}

/// The same outputs to rounding (the cdylib and this test are compiled apart).
fn same(fmu: &(Vec<f64>, i32), lib: &(Vec<f64>, i32), what: &str) {
    assert_eq!(fmu.1, lib.1, "{what}: phase");
    for (a, b) in fmu.0.iter().zip(&lib.0) {
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1.0),
            "{what}: FMU {fmu:?}, library {lib:?}"
        );
    }
}

#[test]
fn cs_samples_are_the_library_controller_through_every_phase() {
    let n = 400;
    let want = library(n);
    let imp = import("linear_transition");
    let mut cs = imp.instantiate_cs("lt_cs", false, true).unwrap();
    set_schedule(&imp, &mut cs);
    set_inputs(&imp, &mut cs, &measurement(0));
    FmiInstance::enter_initialization_mode(&mut cs, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    same(&outputs(&imp, &mut cs), &want[0], "sample 0");
    for (k, w) in want.iter().enumerate().skip(1) {
        set_inputs(&imp, &mut cs, &measurement(k));
        let t = (k - 1) as f64 * DT;
        cs.do_step(t, 0.5 * DT, true).unwrap();
        same(
            &outputs(&imp, &mut cs),
            &want[k - 1],
            &format!("held before {k}"),
        );
        cs.do_step(t + 0.5 * DT, 0.5 * DT, true).unwrap();
        same(&outputs(&imp, &mut cs), w, &format!("sample {k}"));
    }
    // The flight passed all five phases, and the thrust moved with them.
    let phases: Vec<i32> = want.iter().map(|w| w.1).collect();
    for p in 0..5 {
        assert!(phases.contains(&p), "phase {p} never reached");
    }
    assert!(
        want.iter().any(|w| w.0[0] > 15.0),
        "the level phase asks for more thrust"
    );
}

#[test]
fn me_time_events_sample_the_same_sequence() {
    let n = 350;
    let want = library(n);
    let imp = import("linear_transition");
    let mut me = imp.instantiate_me("lt_me", false, true).unwrap();
    set_schedule(&imp, &mut me);
    me_follows_samples(
        &mut me,
        DT,
        &want,
        &|me, k| set_inputs(&imp, me, &measurement(k)),
        &|me| outputs(&imp, me),
        &same,
    );
}

#[test]
fn bad_parameters_are_refused_by_name() {
    rejects_parameter("linear_transition", "ramp_duration", 0.0);
    rejects_parameter("linear_transition", "ramp_duration_back", -2.0);
    rejects_parameter("linear_transition", "level_pitch", 2.0);
    rejects_parameter("linear_transition", "altitude_kp", -1.0);
    rejects_parameter("linear_transition", "sample_period", 0.0);
    rejects_parameter("linear_transition", "max_tilt", f64::NAN);
    // Within its declared range but below thrust_accel_min (1 m/s²): refused at initialization.
    rejects_parameter("linear_transition", "thrust_accel_max", 0.5);
}
