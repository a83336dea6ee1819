//! The `mpc` FMU against the plain-Rust MPC it wraps (Lu et al. §7), its fallbacks, and its
//! FMU state (run `cargo xtask fmus` first).

mod common;

use common::*;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiInstance, FmiStatus};
use nalgebra::{UnitQuaternion, Vector3};
use vtol_controllers::flatness::{Flatness, Memory};
use vtol_controllers::mpc::{Mpc, PreviewPoint, State, preview_from_trajectory};
use vtol_controllers::trajectory::catalog;

const ROWS: usize = 13;

/// The reference and preview of transition_18ms at `t` (as the flatness FMU computes them).
fn preview(t: f64) -> Vec<PreviewPoint> {
    let traj = catalog::transition_18ms().unwrap().trajectory;
    let flatness = Flatness::honghu();
    let mut memory = Memory::hover(Vector3::x());
    let mut out = Vec::new();
    // Advance the memory along the trajectory up to t, as the sampled unit does.
    let mut s = 0.0;
    while s < t - 1e-9 {
        flatness
            .transform(&traj.evaluate(s), &Vector3::zeros(), &mut memory)
            .unwrap();
        s += 1e-3;
    }
    preview_from_trajectory(
        &flatness,
        &traj,
        t,
        0.01,
        ROWS - 1,
        &Vector3::zeros(),
        &mut memory,
        &mut out,
    )
    .unwrap();
    out
}

fn set_preview(imp: &fmi::fmi2::import::Fmi2Import, inst: &mut InstanceCS, rows: &[PreviewPoint]) {
    let (mut names, mut values) = (Vec::new(), Vec::new());
    for (j, r) in rows.iter().enumerate() {
        let q = r.attitude.quaternion();
        let row = j + 1;
        for (i, x) in r.position.iter().enumerate() {
            names.push(format!("preview_position[{row},{}]", i + 1));
            values.push(*x);
        }
        for (i, x) in r.velocity.iter().enumerate() {
            names.push(format!("preview_velocity[{row},{}]", i + 1));
            values.push(*x);
        }
        for (i, x) in [q.w, q.i, q.j, q.k].iter().enumerate() {
            names.push(format!("preview_attitude[{row},{}]", i + 1));
            values.push(*x);
        }
        names.push(format!("preview_thrust_accel[{row}]"));
        values.push(r.thrust_accel);
        for (i, x) in r.angular_velocity.iter().enumerate() {
            names.push(format!("preview_angular_velocity[{row},{}]", i + 1));
            values.push(*x);
        }
    }
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    inst.set_real(&vrs(imp, &refs), &values).unwrap();
}

fn set_state(imp: &fmi::fmi2::import::Fmi2Import, inst: &mut InstanceCS, s: &State) {
    let q = s.attitude.quaternion();
    let names = [
        "position[1]",
        "position[2]",
        "position[3]",
        "velocity[1]",
        "velocity[2]",
        "velocity[3]",
        "attitude[1]",
        "attitude[2]",
        "attitude[3]",
        "attitude[4]",
    ];
    let v = [
        s.position.x,
        s.position.y,
        s.position.z,
        s.velocity.x,
        s.velocity.y,
        s.velocity.z,
        q.w,
        q.i,
        q.j,
        q.k,
    ];
    inst.set_real(&vrs(imp, &names), &v).unwrap();
}

const COMMAND: [&str; 5] = [
    "thrust_accel_cmd",
    "angular_velocity_cmd[1]",
    "angular_velocity_cmd[2]",
    "angular_velocity_cmd[3]",
    "solve_time",
];

fn command(imp: &fmi::fmi2::import::Fmi2Import, inst: &mut InstanceCS) -> ([f64; 4], i32) {
    let mut v = [0.0; 5];
    inst.get_real(&vrs(imp, &COMMAND), &mut v).unwrap();
    let mut status = [0];
    inst.get_integer(&[vr(imp, "solver_status")], &mut status)
        .unwrap();
    ([v[0], v[1], v[2], v[3]], status[0])
}

/// A state 1 m and 20° off the reference at `t` (the recovery case of
/// `mpc_recovery_hover_ideal.toml`).
fn offset_state(r: &PreviewPoint) -> State {
    State {
        position: r.position + Vector3::new(0.6, -0.5, 0.6),
        velocity: r.velocity + Vector3::new(0.3, 0.0, -0.2),
        attitude: r.attitude * UnitQuaternion::from_euler_angles(0.2, 0.25, -0.2),
    }
}

#[test]
fn mpc_fmu_commands_what_the_library_commands() {
    let imp = import("mpc");
    for t in [2.5, 6.0] {
        let rows = preview(t);
        let state = offset_state(&rows[0]);
        let mut lib = Mpc::honghu();
        let want = lib.step(&state, &rows, &Vector3::zeros());
        assert!(want.status.is_ok());

        let mut inst = imp.instantiate_cs("mpc_lib", false, false).unwrap();
        FmiInstance::enter_initialization_mode(&mut inst, None, t, None).unwrap();
        set_state(&imp, &mut inst, &state);
        set_preview(&imp, &mut inst, &rows);
        Common::exit_initialization_mode(&mut inst).unwrap();
        let (got, status) = command(&imp, &mut inst);
        assert_eq!(status, 0, "solved");
        let w = want.input();
        for i in 0..4 {
            assert!(
                (got[i] - w[i]).abs() < 1e-9 * w[i].abs().max(1.0),
                "t = {t}: FMU {got:?} vs library {w:?}"
            );
        }
        // The command corrects the offset: it differs from the reference input.
        assert!((got[0] - rows[0].thrust_accel).abs() > 0.1 || (got[2] - w[2]).abs() > 0.0);
    }
}

#[test]
fn mpc_fmu_samples_at_100_hz_and_holds_in_between() {
    let imp = import("mpc");
    let t0 = 3.0;
    let rows = preview(t0);
    let mut inst = imp.instantiate_cs("mpc_hold", false, false).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, t0, None).unwrap();
    set_state(&imp, &mut inst, &offset_state(&rows[0]));
    set_preview(&imp, &mut inst, &rows);
    Common::exit_initialization_mode(&mut inst).unwrap();
    let (first, _) = command(&imp, &mut inst);
    // A new state within the sample period changes nothing until the next sample at t0 + 0.01.
    set_state(&imp, &mut inst, &offset_state(&preview(t0 + 0.01)[0]));
    for k in 0..9 {
        inst.do_step(t0 + k as f64 * 1e-3, 1e-3, true).unwrap();
        assert_eq!(command(&imp, &mut inst).0, first, "held at step {k}");
    }
    inst.do_step(t0 + 0.009, 1e-3, true).unwrap();
    assert_ne!(command(&imp, &mut inst).0, first, "sampled at t0 + 10 ms");
}

#[test]
fn mpc_fmu_without_a_preview_holds_hover_and_says_so() {
    let imp = import("mpc");
    let mut inst = imp.instantiate_cs("mpc_nopreview", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let (u, status) = command(&imp, &mut inst);
    assert_eq!(u, [9.81, 0.0, 0.0, 0.0], "hover, not NaN");
    assert_eq!(status, 7, "preview missing");
    for k in 0..20 {
        inst.do_step(k as f64 * 1e-3, 1e-3, true).unwrap();
    }
    let (u, status) = command(&imp, &mut inst);
    assert_eq!((u, status), ([9.81, 0.0, 0.0, 0.0], 7));
    let msgs = messages("mpc_nopreview");
    assert_eq!(
        msgs.iter()
            .filter(|(l, m)| *l == log::Level::Warn && m.contains("preview missing"))
            .count(),
        1,
        "one warning after the start: {msgs:?}"
    );
}

#[test]
fn mpc_fmu_rejects_bad_weights_and_bounds() {
    let imp = import("mpc");
    // R must be > 0: refused when set (outside the declared range), by name.
    let mut inst = imp.instantiate_cs("mpc_badr", false, true).unwrap();
    assert!(inst.set_real(&[vr(&imp, "r_diag[1]")], &[0.0]).is_err());
    let msgs = messages("mpc_badr");
    assert!(
        msgs.iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains("'r_diag[1]'")),
        "{msgs:?}"
    );
    // Bounds each in range but crossed: refused at initialization.
    let mut inst = imp.instantiate_cs("mpc_badu", false, true).unwrap();
    inst.set_real(&[vr(&imp, "thrust_accel_min")], &[30.0])
        .unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    let msgs = messages("mpc_badu");
    assert!(
        msgs.iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains("u_min < u_max")),
        "{msgs:?}"
    );
}

#[test]
fn mpc_fmu_state_restores_the_run_exactly() {
    let imp = import("mpc");
    let t0 = 2.5;
    let mut inst = imp.instantiate_cs("mpc_state", false, false).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, t0, None).unwrap();
    let rows = preview(t0);
    set_state(&imp, &mut inst, &offset_state(&rows[0]));
    set_preview(&imp, &mut inst, &rows);
    Common::exit_initialization_mode(&mut inst).unwrap();
    for k in 0..25 {
        inst.do_step(t0 + k as f64 * 1e-3, 1e-3, true).unwrap();
    }
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let later = preview(t0 + 0.03);
    let run = |inst: &mut InstanceCS| {
        set_preview(&imp, inst, &later);
        set_state(&imp, inst, &offset_state(&later[0]));
        for k in 25..45 {
            inst.do_step(t0 + k as f64 * 1e-3, 1e-3, true).unwrap();
        }
        command(&imp, inst).0
    };
    let first = run(&mut inst);
    inst.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(run(&mut inst), first, "restored state");
    let mut other = imp.instantiate_cs("mpc_state2", false, false).unwrap();
    FmiInstance::enter_initialization_mode(&mut other, None, t0, None).unwrap();
    Common::exit_initialization_mode(&mut other).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(run(&mut other), first, "deserialized state");
}
