//! The annular-wing controller FMUs (`harmonic_jerk_trajectory`, `annular_position_control`,
//! `annular_attitude_control`, `annular_inner_allocation`, `annular_motor_control`,
//! `annular_wind_observer`) against the
//! plain-Rust controllers they wrap (`vtol_controllers::annular`, Gill & D'Andrea 2020 §3):
//! equal outputs sample by sample, outputs held between samples, Model Exchange time events
//! sampling the same sequence, FMU state restore, parameter errors, the warm-started inner
//! allocation (package the FMUs first; the tests read `$CARGO_TARGET_DIR/fmu/<id>.fmu`).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS, ModelExchange};
use fmi::traits::{FmiInstance, FmiStatus};
use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector4};
use vtol_controllers::annular::attitude::{AttitudeInputs, AttitudeParams, attitude_control};
use vtol_controllers::annular::cascade::{CascadeGains, MeasuredState};
use vtol_controllers::annular::feedforward::{FeedForwardRates, FeedForwardShaping};
use vtol_controllers::annular::inner_allocation::{
    InnerAllocation, InnerAllocationParams, InnerInputs,
};
use vtol_controllers::annular::motor::{MotorController, MotorGains, MotorInputs};
use vtol_controllers::annular::outer_allocation::{
    OuterAllocation, OuterAllocationParams, OuterInputs,
};
use vtol_controllers::annular::position::{PositionController, PositionInputs, PositionParams};
use vtol_controllers::annular::trajectory::{
    CircleTrajectory, HarmonicJerkTrajectory, MotionLimits, SetPoint, Waypoint,
};
use vtol_controllers::annular::wind_observer::{WindObserver, WindObserverParams};
use vtol_controllers::annular::{attitude_from_thrust_axis, hover_attitude};
use vtol_models::annular::{AnnularParams, hover_thrust_coefficient};

// ---------------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------------

/// `base[1]` … `base[n]`.
fn names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

fn set<I: Common>(imp: &Fmi2Import, inst: &mut I, base: &str, values: &[f64]) {
    let n = names(base, values.len());
    let refs: Vec<&str> = n.iter().map(String::as_str).collect();
    inst.set_real(&vrs(imp, &refs), values)
        .unwrap_or_else(|e| panic!("set {base}: {e:?}"));
}

fn set1<I: Common>(imp: &Fmi2Import, inst: &mut I, name: &str, value: f64) {
    inst.set_real(&[vr(imp, name)], &[value])
        .unwrap_or_else(|e| panic!("set {name}: {e:?}"));
}

fn get<I: Common>(imp: &Fmi2Import, inst: &mut I, base: &str, n: usize) -> Vec<f64> {
    let nm = names(base, n);
    let refs: Vec<&str> = nm.iter().map(String::as_str).collect();
    let mut v = vec![0.0; n];
    inst.get_real(&vrs(imp, &refs), &mut v).unwrap();
    v
}

fn get1<I: Common>(imp: &Fmi2Import, inst: &mut I, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(imp, name)], &mut v).unwrap();
    v[0]
}

fn get_int<I: Common>(imp: &Fmi2Import, inst: &mut I, name: &str) -> i32 {
    let mut v = [0];
    inst.get_integer(&[vr(imp, name)], &mut v).unwrap();
    v[0]
}

fn get_bool<I: Common>(imp: &Fmi2Import, inst: &mut I, name: &str) -> bool {
    let mut v = [0];
    inst.get_boolean(&[vr(imp, name)], &mut v).unwrap();
    v[0] != 0
}

fn init<I: FmiInstance>(inst: &mut I) {
    FmiInstance::enter_initialization_mode(inst, None, 0.0, None).unwrap();
}

fn start<I: FmiInstance + Common>(inst: &mut I) {
    init(inst);
    Common::exit_initialization_mode(inst).unwrap();
}

fn quat(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let q = q.quaternion();
    [q.w, q.i, q.j, q.k]
}

fn close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * y.abs().max(1.0),
            "{what}[{i}]: FMU {x} vs library {y} (|diff| {:e})\nFMU {a:?}\nlib {b:?}",
            (x - y).abs()
        );
    }
}

/// The Real outputs `(base, n)` of an instance, concatenated.
fn outputs<I: Common>(imp: &Fmi2Import, inst: &mut I, list: &[(&str, usize)]) -> Vec<f64> {
    list.iter()
        .flat_map(|(b, n)| {
            if *n == 0 {
                vec![get1(imp, inst, b)]
            } else {
                get(imp, inst, b, *n)
            }
        })
        .collect()
}

/// Attitude in cruise along north with the thrust axis `alpha` above the velocity.
fn cruise_attitude(alpha: f64) -> UnitQuaternion<f64> {
    attitude_from_thrust_axis(&Vector3::new(alpha.cos(), 0.0, -alpha.sin()), 0.0)
}

fn hover_speed(p: &AnnularParams) -> f64 {
    (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(p))).sqrt()
}

/// Set a Real parameter and expect it refused with an error naming `expect`: at once if it is
/// outside the declared range, else by `exit_initialization_mode`.
fn rejects(id: &str, param: &str, value: f64, expect: &str) {
    let imp = import(id);
    let name = format!("{id}_bad_{param}");
    let mut inst = imp.instantiate_cs(&name, false, true).unwrap();
    if inst.set_real(&[vr(&imp, param)], &[value]).is_ok() {
        init(&mut inst);
        assert!(
            Common::exit_initialization_mode(&mut inst).is_err(),
            "{id}: {param} = {value} accepted"
        );
    }
    let msgs = messages(&name);
    assert!(
        msgs.iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains(&format!("'{expect}'"))),
        "{id}: no error naming '{expect}': {msgs:?}"
    );
}

/// Run a sampled CS instance over samples `k0+1 ..= k0+n` (period `dt`): before sample k,
/// `inputs(inst, k)`; two half steps, the outputs checked unchanged after the first (held), and
/// recorded after the second (sample k at `k dt`).
fn run_sampled(
    imp: &Fmi2Import,
    inst: &mut InstanceCS,
    dt: f64,
    k0: usize,
    n: usize,
    inputs: &dyn Fn(&Fmi2Import, &mut InstanceCS, usize),
    list: &[(&str, usize)],
) -> Vec<Vec<f64>> {
    let mut out = Vec::new();
    for k in k0 + 1..=k0 + n {
        let before = outputs(imp, inst, list);
        inputs(imp, inst, k);
        let t = (k - 1) as f64 * dt;
        inst.do_step(t, 0.5 * dt, true).unwrap();
        assert_eq!(
            outputs(imp, inst, list),
            before,
            "outputs changed between samples (before sample {k})"
        );
        inst.do_step(t + 0.5 * dt, 0.5 * dt, true).unwrap();
        out.push(outputs(imp, inst, list));
    }
    out
}

/// FMU state: saved after `k_save` samples, the continuation reproduced after restoring it and
/// in another instance after (de)serializing it.
fn state_restores(
    id: &str,
    dt: f64,
    inputs: &dyn Fn(&Fmi2Import, &mut InstanceCS, usize),
    list: &[(&str, usize)],
) {
    let imp = import(id);
    let mut inst = imp
        .instantiate_cs(&format!("{id}_state"), false, true)
        .unwrap();
    inputs(&imp, &mut inst, 0);
    start(&mut inst);
    run_sampled(&imp, &mut inst, dt, 0, 20, inputs, list);
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let first = run_sampled(&imp, &mut inst, dt, 20, 20, inputs, list);
    inst.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(
        run_sampled(&imp, &mut inst, dt, 20, 20, inputs, list),
        first,
        "{id}: restored"
    );
    let mut other = imp
        .instantiate_cs(&format!("{id}_state2"), false, true)
        .unwrap();
    start(&mut other);
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(
        run_sampled(&imp, &mut other, dt, 20, 20, inputs, list),
        first,
        "{id}: deserialized"
    );
}

/// Model Exchange: with constant inputs, the outputs after each announced time event equal the
/// CS outputs after the same sample.
fn model_exchange_samples_like_cs(
    id: &str,
    dt: f64,
    inputs: &dyn Fn(&Fmi2Import, &mut InstanceCS, usize),
    set_me: &dyn Fn(&Fmi2Import, &mut fmi::fmi2::instance::InstanceME),
    list: &[(&str, usize)],
) {
    let imp = import(id);
    let mut cs = imp
        .instantiate_cs(&format!("{id}_mecs"), false, true)
        .unwrap();
    inputs(&imp, &mut cs, 0);
    start(&mut cs);
    let constant = |_: &Fmi2Import, _: &mut InstanceCS, _: usize| {};
    let want = run_sampled(&imp, &mut cs, dt, 0, 10, &constant, list);
    let mut me = imp
        .instantiate_me(&format!("{id}_me"), false, true)
        .unwrap();
    set_me(&imp, &mut me);
    init(&mut me);
    Common::exit_initialization_mode(&mut me).unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    for (k, w) in want.iter().enumerate() {
        let te = flags.next_event_time.expect("time event announced");
        assert!(
            (te - (k + 1) as f64 * dt).abs() < 1e-12,
            "{id}: event {k} at {te}"
        );
        me.enter_continuous_time_mode().unwrap();
        // Held in continuous time before the event.
        me.set_time(te - 0.25 * dt).unwrap();
        let (mut enter, mut term) = (false, false);
        me.completed_integrator_step(true, &mut enter, &mut term)
            .unwrap();
        if k > 0 {
            assert_eq!(&outputs(&imp, &mut me, list), &want[k - 1], "{id}: held");
        }
        me.set_time(te).unwrap();
        me.completed_integrator_step(true, &mut enter, &mut term)
            .unwrap();
        me.enter_event_mode().unwrap();
        me.new_discrete_states(&mut flags).unwrap();
        assert_eq!(
            &outputs(&imp, &mut me, list),
            w,
            "{id}: ME sample {}",
            k + 1
        );
    }
}

// ---------------------------------------------------------------------------------------------
// harmonic_jerk_trajectory
// ---------------------------------------------------------------------------------------------

const SETPOINT: [(&str, usize); 6] = [
    ("position_ref", 3),
    ("velocity_ref", 3),
    ("acceleration_ref", 3),
    ("jerk_ref", 3),
    ("snap_ref", 3),
    ("duration", 0),
];

fn library_setpoint(tr: &HarmonicJerkTrajectory, t0: f64, t: f64) -> Vec<f64> {
    setpoint_row(&tr.evaluate(t), tr.end_time() - t0)
}

fn setpoint_row(s: &SetPoint, duration: f64) -> Vec<f64> {
    [
        s.position.as_slice(),
        s.velocity.as_slice(),
        s.acceleration.as_slice(),
        s.jerk.as_slice(),
        s.snap.as_slice(),
        &[duration],
    ]
    .concat()
}

#[test]
fn trajectory_default_is_the_section_5_straight_line_and_equals_the_library() {
    let imp = import("harmonic_jerk_trajectory");
    let lib = HarmonicJerkTrajectory::new(
        0.0,
        Vector3::new(0.0, 0.0, -10.0),
        &[Waypoint {
            position: Vector3::new(60.0, 0.0, -10.0),
            dwell: 0.0,
        }],
        &MotionLimits::straight_line(),
    )
    .unwrap();
    let mut inst = imp.instantiate_cs("traj_default", false, true).unwrap();
    start(&mut inst);
    close(
        &outputs(&imp, &mut inst, &SETPOINT),
        &library_setpoint(&lib, 0.0, 0.0),
        0.0,
        "t = 0",
    );
    let h = 0.05;
    let mut peak: f64 = 0.0;
    for k in 0..280 {
        let t = k as f64 * h;
        inst.do_step(t, h, true).unwrap();
        let o = outputs(&imp, &mut inst, &SETPOINT);
        assert_eq!(o, library_setpoint(&lib, 0.0, t + h), "t = {}", t + h);
        peak = peak.max(o[3]);
    }
    assert!((peak - 10.0).abs() < 1e-9, "peak speed {peak}");
    assert!((get1(&imp, &mut inst, "duration") - 12.0).abs() < 1e-9);
    assert_eq!(
        get(&imp, &mut inst, "position_ref", 3),
        vec![60.0, 0.0, -10.0]
    );

    // Model Exchange: the same algebraic outputs at any time.
    let mut me = imp.instantiate_me("traj_me", false, true).unwrap();
    start(&mut me);
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    me.enter_continuous_time_mode().unwrap();
    for t in [0.3, 2.0, 5.9, 6.0, 11.99, 20.0] {
        me.set_time(t).unwrap();
        assert_eq!(
            outputs(&imp, &mut me, &SETPOINT),
            library_setpoint(&lib, 0.0, t),
            "ME t = {t}"
        );
    }
}

#[test]
fn trajectory_waypoints_dwell_and_departure_equal_the_library() {
    let imp = import("harmonic_jerk_trajectory");
    let mut inst = imp.instantiate_cs("traj_wp", false, true).unwrap();
    let wps = [
        (Vector3::new(10.0, 5.0, -12.0), 1.5),
        (Vector3::new(10.0, 5.0, -20.0), 0.0),
        (Vector3::new(-3.0, 0.0, -15.0), 2.0),
    ];
    inst.set_integer(&[vr(&imp, "waypoint_count")], &[3])
        .unwrap();
    for (j, (p, d)) in wps.iter().enumerate() {
        for i in 0..3 {
            set1(
                &imp,
                &mut inst,
                &format!("waypoint[{},{}]", j + 1, i + 1),
                p[i],
            );
        }
        set1(&imp, &mut inst, &format!("dwell[{}]", j + 1), *d);
    }
    set(&imp, &mut inst, "start_position", &[1.0, 2.0, -3.0]);
    set1(&imp, &mut inst, "departure_time", 0.7);
    set1(&imp, &mut inst, "max_velocity", 4.0);
    set1(&imp, &mut inst, "max_acceleration", 2.0);
    set1(&imp, &mut inst, "max_jerk", 3.0);
    start(&mut inst);
    let lib = HarmonicJerkTrajectory::new(
        0.7,
        Vector3::new(1.0, 2.0, -3.0),
        &wps.map(|(position, dwell)| Waypoint { position, dwell }),
        &MotionLimits {
            velocity: 4.0,
            acceleration: 2.0,
            jerk: 3.0,
        },
    )
    .unwrap();
    assert_eq!(lib.moves().len(), 3);
    let h = 0.1;
    let n = ((lib.end_time() + 1.0) / h) as usize;
    for k in 0..n {
        let t = k as f64 * h;
        inst.do_step(t, h, true).unwrap();
        assert_eq!(
            outputs(&imp, &mut inst, &SETPOINT),
            library_setpoint(&lib, 0.7, t + h),
            "t = {}",
            t + h
        );
    }
    assert_eq!(
        get(&imp, &mut inst, "position_ref", 3),
        vec![-3.0, 0.0, -15.0]
    );
}

#[test]
fn trajectory_circle_equals_the_library_and_is_the_section_5_circle() {
    let imp = import("harmonic_jerk_trajectory");
    let mut inst = imp.instantiate_cs("traj_circle", false, true).unwrap();
    set1(&imp, &mut inst, "circle_laps", 2.0);
    set1(&imp, &mut inst, "departure_time", 1.0);
    start(&mut inst);
    let p0 = Vector3::new(0.0, 0.0, -10.0);
    let lib = CircleTrajectory::new(
        p0 - Vector3::new(10.0, 0.0, 0.0),
        10.0,
        2.0,
        1.0,
        &MotionLimits::straight_line(),
    )
    .unwrap();
    let h = 0.05;
    let n = ((lib.end_time() + 1.0) / h) as usize;
    let mut peak: f64 = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        inst.do_step(t, h, true).unwrap();
        let o = outputs(&imp, &mut inst, &SETPOINT);
        assert_eq!(
            o,
            setpoint_row(&lib.evaluate(t + h), lib.end_time() - 1.0),
            "t = {}",
            t + h
        );
        // On the circle of radius 10 m about (−10, 0, −10) at every instant.
        let r = (Vector3::new(o[0], o[1], o[2]) - Vector3::new(-10.0, 0.0, -10.0)).norm();
        assert!((r - 10.0).abs() < 1e-9, "radius {r}");
        peak = peak.max(Vector3::new(o[3], o[4], o[5]).norm());
    }
    assert!((peak - 10.0).abs() < 1e-9, "peak speed {peak}");
    // Back at rest at the start after two laps.
    close(
        &get(&imp, &mut inst, "position_ref", 3),
        p0.as_slice(),
        1e-9,
        "end",
    );
    assert_eq!(get(&imp, &mut inst, "velocity_ref", 3), vec![0.0; 3]);
    // Bad circle parameters are refused by name.
    rejects(
        "harmonic_jerk_trajectory",
        "circle_laps",
        -1.0,
        "circle_laps",
    );
    let mut bad = imp.instantiate_cs("traj_bad_circle", false, true).unwrap();
    set1(&imp, &mut bad, "circle_laps", 1.0);
    assert!(bad.set_real(&[vr(&imp, "circle_radius")], &[0.0]).is_err());
    assert!(
        messages("traj_bad_circle")
            .iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains("'circle_radius'")),
        "no error naming circle_radius"
    );
}

// ---------------------------------------------------------------------------------------------
// annular_position_control
// ---------------------------------------------------------------------------------------------

const POSITION_DT: f64 = 0.002;

const POSITION_OUT: [(&str, usize); 8] = [
    ("attitude_cmd", 4),
    ("thrust_cmd", 0),
    ("angular_velocity_ref", 3),
    ("angular_acceleration_ref", 3),
    ("angle_of_attack_cmd", 0),
    ("airspeed", 0),
    ("attitude_ref", 4),
    ("acceleration_cmd", 3),
];

/// Inputs of sample k: accelerating along north-east-ish, with an offset estimate.
#[allow(clippy::type_complexity)]
fn position_inputs(k: usize) -> ([f64; 3], [f64; 3], [f64; 3], f64, [f64; 3], [f64; 3]) {
    let t = k as f64 * POSITION_DT;
    let a = [3.0, 0.5, -0.2];
    let v0 = [4.0, 1.0, 0.0];
    let v = [0, 1, 2].map(|i| v0[i] + a[i] * t);
    let p = [0, 1, 2].map(|i| [0.0, 0.0, -10.0][i] + v0[i] * t + 0.5 * a[i] * t * t);
    let heading = 0.2 + 0.5 * t;
    let pe = [p[0] - 0.3, p[1] + 0.1, p[2] + 0.05 * (3.0 * t).sin()];
    let ve = [v[0] - 0.2, v[1] + 0.05, v[2] - 0.1];
    (p, v, a, heading, pe, ve)
}

/// The wind estimate of sample k, world NED, m/s: a turning 2 m/s wind (0 for the first 50
/// samples, the paper's still air).
fn position_wind(k: usize) -> [f64; 3] {
    if k < 50 {
        return [0.0; 3];
    }
    let t = k as f64 * POSITION_DT;
    [2.0 * (0.5 * t).cos(), 2.0 * (0.5 * t).sin(), 0.0]
}

fn set_position_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, k: usize) {
    set(imp, inst, "wind_estimate", &position_wind(k));
    let (p, v, a, h, pe, ve) = position_inputs(k);
    set(imp, inst, "position_ref", &p);
    set(imp, inst, "velocity_ref", &v);
    set(imp, inst, "acceleration_ref", &a);
    set1(imp, inst, "heading_ref", h);
    set(imp, inst, "position", &pe);
    set(imp, inst, "velocity", &ve);
}

/// The cascade block as the unit composes it, from the library.
struct PositionLibrary {
    pid: PositionController,
    command: OuterAllocation,
    reference: OuterAllocation,
    feedforward: FeedForwardRates,
    hold: bool,
    last: Vec<f64>,
    iterations: i32,
}

impl PositionLibrary {
    fn new() -> Self {
        let d = CascadeGains::for_vehicle(&AnnularParams::white())
            .unwrap()
            .position;
        // The unit's parameterization: k_pp = f², k_pi = f³, integral bound on the term.
        let (fp, fi) = (d.kp.sqrt(), d.ki.cbrt());
        let ki = fi * fi * fi;
        let params = PositionParams {
            kp: fp * fp,
            ki,
            kd: d.kd,
            integral_limit: d.ki * d.integral_limit / ki,
            max_feedback_accel: d.max_feedback_accel,
        };
        let alloc = OuterAllocationParams::from_vehicle(&AnnularParams::white());
        let p = AnnularParams::white();
        let h = quat(&hover_attitude(0.0));
        let last = [
            &h[..],
            &[p.mass * p.gravity.z],
            &[0.0; 8],
            &h[..],
            &[0.0; 3],
        ]
        .concat();
        PositionLibrary {
            pid: PositionController::new(params).unwrap(),
            command: OuterAllocation::new(alloc).unwrap(),
            reference: OuterAllocation::new(alloc).unwrap(),
            // The unit's default: the shaping of the sec. 5 flights.
            feedforward: FeedForwardRates::with_shaping(FeedForwardShaping::default()).unwrap(),
            hold: false,
            last,
            iterations: 0,
        }
    }

    /// One sample; the outputs in the order of [`POSITION_OUT`] and the status.
    fn step(&mut self, k: usize) -> (Vec<f64>, i32) {
        let (p, v, a, heading, pe, ve) = position_inputs(k);
        self.step_in_wind(p, v, a, heading, pe, ve, position_wind(k))
    }

    fn step_with(
        &mut self,
        p: [f64; 3],
        v: [f64; 3],
        a: [f64; 3],
        heading: f64,
        pe: [f64; 3],
        ve: [f64; 3],
    ) -> (Vec<f64>, i32) {
        self.step_in_wind(p, v, a, heading, pe, ve, [0.0; 3])
    }

    /// One sample; the allocations see the air velocity `v_ref − wind`.
    #[allow(clippy::too_many_arguments)]
    fn step_in_wind(
        &mut self,
        p: [f64; 3],
        v: [f64; 3],
        a: [f64; 3],
        heading: f64,
        pe: [f64; 3],
        ve: [f64; 3],
        wind: [f64; 3],
    ) -> (Vec<f64>, i32) {
        let dt = POSITION_DT;
        let v_ref = Vector3::from(v);
        let air = v_ref - Vector3::from(wind);
        let pid = self
            .pid
            .step(
                dt,
                &PositionInputs {
                    position_ref: Vector3::from(p),
                    velocity_ref: v_ref,
                    acceleration_ref: Vector3::from(a),
                    position: Vector3::from(pe),
                    velocity: Vector3::from(ve),
                    hold_integrator: self.hold,
                },
            )
            .unwrap();
        let mut out = self.last.clone();
        out[17..20].copy_from_slice(pid.acceleration_cmd.as_slice());
        out[12] = air.norm();
        let mut status = 0;
        match self.command.step(
            dt,
            &OuterInputs {
                velocity_ref: air,
                acceleration: pid.acceleration_cmd,
                heading,
            },
        ) {
            Ok(o) => {
                self.hold = false;
                out[0..4].copy_from_slice(&quat(&o.attitude));
                out[4] = o.thrust;
                out[11] = o.angle_of_attack;
                self.iterations = o.iterations as i32;
            }
            Err(_) => {
                self.hold = true;
                self.iterations = 0;
                status = 1;
            }
        }
        match self.reference.step(
            dt,
            &OuterInputs {
                velocity_ref: air,
                acceleration: Vector3::from(a),
                heading,
            },
        ) {
            Ok(o) => {
                let r = self.feedforward.step(dt, &o.attitude).unwrap();
                out[5..8].copy_from_slice(r.angular_velocity.as_slice());
                out[8..11].copy_from_slice(r.angular_acceleration.as_slice());
                out[13..17].copy_from_slice(&quat(&o.attitude));
            }
            Err(_) => {
                if status == 0 {
                    status = 2;
                }
            }
        }
        self.last = out.clone();
        (out, status)
    }
}

#[test]
fn position_control_fmu_equals_the_library_sample_by_sample_and_holds() {
    let imp = import("annular_position_control");
    let mut inst = imp.instantiate_cs("pos_lib", false, true).unwrap();
    let mut lib = PositionLibrary::new();
    set_position_inputs(&imp, &mut inst, 0);
    start(&mut inst);
    let (want, status) = lib.step(0);
    close(
        &outputs(&imp, &mut inst, &POSITION_OUT),
        &want,
        1e-12,
        "start sample",
    );
    assert_eq!(get_int(&imp, &mut inst, "allocation_status"), status);
    let set_k =
        |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_position_inputs(imp, inst, k);
    for k in 1..=200 {
        let got = run_sampled(
            &imp,
            &mut inst,
            POSITION_DT,
            k - 1,
            1,
            &set_k,
            &POSITION_OUT,
        );
        let (want, status) = lib.step(k);
        close(&got[0], &want, 1e-12, &format!("sample {k}"));
        assert_eq!(get_int(&imp, &mut inst, "allocation_status"), status);
        assert_eq!(status, 0, "sample {k}");
        assert_eq!(
            get_int(&imp, &mut inst, "allocation_iterations"),
            lib.iterations
        );
    }
    // In forward flight the feed-forward rates are live (the heading turns at 0.5 rad/s).
    let w = get(&imp, &mut inst, "angular_velocity_ref", 3);
    assert!(Vector3::from_column_slice(&w).norm() > 0.1, "{w:?}");
    let tilt = get1(&imp, &mut inst, "angle_of_attack_cmd");
    assert!(tilt.is_finite());
}

#[test]
fn position_control_out_of_reach_holds_the_command_and_warns_once() {
    let imp = import("annular_position_control");
    let name = "pos_reach";
    let mut inst = imp.instantiate_cs(name, false, true).unwrap();
    let mut lib = PositionLibrary::new();
    set_position_inputs(&imp, &mut inst, 0);
    start(&mut inst);
    lib.step(0);
    let good = outputs(&imp, &mut inst, &POSITION_OUT);
    // 20 g upward: beyond max_thrust = 25 N.
    let (p, v, _, h, pe, ve) = position_inputs(0);
    let a = [0.0, 0.0, -200.0];
    set(&imp, &mut inst, "acceleration_ref", &a);
    for k in 1..=5 {
        inst.do_step((k - 1) as f64 * POSITION_DT, POSITION_DT, true)
            .unwrap();
        let (want, status) = lib.step_with(p, v, a, h, pe, ve);
        assert_eq!(status, 1);
        assert_eq!(get_int(&imp, &mut inst, "allocation_status"), 1);
        let got = outputs(&imp, &mut inst, &POSITION_OUT);
        close(&got, &want, 1e-12, &format!("out of reach {k}"));
        assert_eq!(got[..5], good[..5], "command held");
    }
    let warnings = messages(name)
        .into_iter()
        .filter(|(l, m)| *l == log::Level::Warn && m.starts_with("outer allocation"))
        .count();
    assert_eq!(warnings, 1, "{:?}", messages(name));
    // Back in reach: solved again (the integrator was frozen meanwhile, as in the library).
    let (_, _, a0, ..) = position_inputs(0);
    set(&imp, &mut inst, "acceleration_ref", &a0);
    inst.do_step(5.0 * POSITION_DT, POSITION_DT, true).unwrap();
    let (want, status) = lib.step_with(p, v, a0, h, pe, ve);
    assert_eq!(status, 0);
    assert_eq!(get_int(&imp, &mut inst, "allocation_status"), 0);
    close(
        &outputs(&imp, &mut inst, &POSITION_OUT),
        &want,
        1e-12,
        "recovered",
    );
}

#[test]
fn position_control_state_restores_and_model_exchange_samples_alike() {
    let set_k =
        |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_position_inputs(imp, inst, k);
    state_restores(
        "annular_position_control",
        POSITION_DT,
        &set_k,
        &POSITION_OUT,
    );
    let set0 =
        |imp: &Fmi2Import, inst: &mut InstanceCS, _: usize| set_position_inputs(imp, inst, 3);
    let set_me = |imp: &Fmi2Import, inst: &mut fmi::fmi2::instance::InstanceME| {
        set_position_inputs(imp, inst, 3)
    };
    model_exchange_samples_like_cs(
        "annular_position_control",
        POSITION_DT,
        &set0,
        &set_me,
        &POSITION_OUT,
    );
}

// ---------------------------------------------------------------------------------------------
// annular_attitude_control
// ---------------------------------------------------------------------------------------------

const ATTITUDE_DT: f64 = 0.002;
const ATTITUDE_OUT: [(&str, usize); 4] = [
    ("torque_cmd", 3),
    ("tilt_error", 0),
    ("twist_error", 0),
    ("lyapunov", 0),
];

/// The unit's default gains: the library design with `K_D = diag(J_ii d_i)`.
fn attitude_params() -> AttitudeParams {
    let p = AttitudeParams::for_vehicle(&AnnularParams::white()).unwrap();
    let d = Vector3::from_fn(|i, _| p.k_d[(i, i)] / p.inertia[(i, i)]);
    AttitudeParams {
        k_d: Matrix3::from_diagonal(&Vector3::from_fn(|i, _| p.inertia[(i, i)] * d[i])),
        ..p
    }
}

fn attitude_inputs(k: usize) -> AttitudeInputs {
    let t = k as f64 * ATTITUDE_DT;
    let cmd = cruise_attitude(0.3 + 0.5 * t);
    AttitudeInputs {
        attitude: cmd * UnitQuaternion::from_euler_angles(0.2 * (5.0 * t).cos(), -0.15, 0.4 - t),
        angular_velocity: Vector3::new(0.3, -0.2 + t, 0.1),
        attitude_cmd: cmd,
        attitude_ref: cruise_attitude(0.25 + 0.5 * t),
        angular_velocity_ref: Vector3::new(0.0, 0.5, 0.05 * t),
        angular_acceleration_ref: Vector3::new(0.1, -0.3, 0.0),
    }
}

fn set_attitude_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, u: &AttitudeInputs) {
    set(imp, inst, "attitude", &quat(&u.attitude));
    set(imp, inst, "angular_velocity", u.angular_velocity.as_slice());
    set(imp, inst, "attitude_cmd", &quat(&u.attitude_cmd));
    set(imp, inst, "attitude_ref", &quat(&u.attitude_ref));
    set(
        imp,
        inst,
        "angular_velocity_ref",
        u.angular_velocity_ref.as_slice(),
    );
    set(
        imp,
        inst,
        "angular_acceleration_ref",
        u.angular_acceleration_ref.as_slice(),
    );
}

fn attitude_library(u: &AttitudeInputs) -> Vec<f64> {
    // The FMU reads the quaternions back from (w, x, y, z) and renormalizes.
    let re = |q: &UnitQuaternion<f64>| {
        let [w, x, y, z] = quat(q);
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z))
    };
    let u = AttitudeInputs {
        attitude: re(&u.attitude),
        attitude_cmd: re(&u.attitude_cmd),
        attitude_ref: re(&u.attitude_ref),
        ..*u
    };
    let o = attitude_control(&attitude_params(), &u).unwrap();
    vec![
        o.torque.x,
        o.torque.y,
        o.torque.z,
        o.decomposition.tilt_angle(),
        o.decomposition.twist_angle(),
        o.lyapunov,
    ]
}

#[test]
fn attitude_control_fmu_equals_the_library_and_holds() {
    let imp = import("annular_attitude_control");
    let mut inst = imp.instantiate_cs("att_lib", false, true).unwrap();
    set_attitude_inputs(&imp, &mut inst, &attitude_inputs(0));
    start(&mut inst);
    close(
        &outputs(&imp, &mut inst, &ATTITUDE_OUT),
        &attitude_library(&attitude_inputs(0)),
        1e-12,
        "start",
    );
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| {
        set_attitude_inputs(imp, inst, &attitude_inputs(k))
    };
    let got = run_sampled(&imp, &mut inst, ATTITUDE_DT, 0, 100, &set_k, &ATTITUDE_OUT);
    for (k, g) in got.iter().enumerate() {
        close(
            g,
            &attitude_library(&attitude_inputs(k + 1)),
            1e-12,
            &format!("sample {}", k + 1),
        );
    }
    assert!(got.last().unwrap()[3] > 0.05, "a tilt error is present");
    assert_eq!(get_int(&imp, &mut inst, "status"), 0);

    // attitude_ref left at zero: the reference rates are rotated with attitude_cmd instead.
    let name = "att_zero_ref";
    let mut inst = imp.instantiate_cs(name, false, true).unwrap();
    let u = attitude_inputs(7);
    set_attitude_inputs(&imp, &mut inst, &u);
    set(&imp, &mut inst, "attitude_ref", &[0.0; 4]);
    start(&mut inst);
    close(
        &outputs(&imp, &mut inst, &ATTITUDE_OUT),
        &attitude_library(&AttitudeInputs {
            attitude_ref: u.attitude_cmd,
            ..u
        }),
        1e-12,
        "zero attitude_ref",
    );
    assert!(
        messages(name)
            .iter()
            .any(|(l, m)| *l == log::Level::Warn && m.contains("'attitude_ref'")),
        "{:?}",
        messages(name)
    );
}

#[test]
fn attitude_control_state_restores_and_model_exchange_samples_alike() {
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| {
        set_attitude_inputs(imp, inst, &attitude_inputs(k))
    };
    state_restores(
        "annular_attitude_control",
        ATTITUDE_DT,
        &set_k,
        &ATTITUDE_OUT,
    );
    let set0 = |imp: &Fmi2Import, inst: &mut InstanceCS, _: usize| {
        set_attitude_inputs(imp, inst, &attitude_inputs(5))
    };
    let set_me = |imp: &Fmi2Import, inst: &mut fmi::fmi2::instance::InstanceME| {
        set_attitude_inputs(imp, inst, &attitude_inputs(5))
    };
    model_exchange_samples_like_cs(
        "annular_attitude_control",
        ATTITUDE_DT,
        &set0,
        &set_me,
        &ATTITUDE_OUT,
    );
}

// ---------------------------------------------------------------------------------------------
// annular_inner_allocation
// ---------------------------------------------------------------------------------------------

const INNER_DT: f64 = 0.002;
const INNER_OUT: [(&str, usize); 3] = [
    ("rotor_speed_cmd", 4),
    ("hover_rotor_speed", 4),
    ("residual", 0),
];

/// A slowly varying command: accelerating from hover to 10 m/s in 2 s while pitching over to
/// 15° angle of attack, with small torques.
fn inner_inputs(k: usize) -> InnerInputs {
    let t = k as f64 * INNER_DT;
    let s = (t / 2.0).min(1.0);
    let alpha = (90.0 - 75.0 * s).to_radians();
    InnerInputs {
        torque: Vector3::new(0.01 * (3.0 * t).sin(), -0.02 * s, 0.005 * (2.0 * t).cos()),
        thrust: 6.97 - 3.0 * s,
        velocity_ref: Vector3::new(10.0 * s, 0.0, 0.0),
        attitude_cmd: cruise_attitude(alpha),
    }
}

fn set_inner_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, u: &InnerInputs) {
    set(imp, inst, "torque_cmd", u.torque.as_slice());
    set1(imp, inst, "thrust_cmd", u.thrust);
    set(imp, inst, "velocity_ref", u.velocity_ref.as_slice());
    set(imp, inst, "attitude_cmd", &quat(&u.attitude_cmd));
}

/// The input as the FMU sees it (the quaternion read back from its four components).
fn inner_reread(u: &InnerInputs) -> InnerInputs {
    let [w, x, y, z] = quat(&u.attitude_cmd);
    InnerInputs {
        attitude_cmd: UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z)),
        ..*u
    }
}

/// Slowly varying cruise set-points (as the library's warm-start test): 10 m/s, 15° angle of
/// attack, thrust 1.5 N, growing by 0.2 m/s, 1° and 0.1 N over 5 s, small torque sinusoids.
fn cruise_inputs(k: usize) -> InnerInputs {
    let t = k as f64 * INNER_DT;
    InnerInputs {
        torque: Vector3::new(
            2e-3 * (0.5 * t).sin(),
            -1.5e-3 * (0.4 * t).cos(),
            5e-4 * (0.3 * t).sin(),
        ),
        thrust: 1.5 + 0.02 * t,
        velocity_ref: Vector3::new(10.0 + 0.04 * t, 0.0, 0.0),
        attitude_cmd: cruise_attitude((15.0 + 0.2 * t).to_radians()),
    }
}

/// Runs the FMU and the library block along `inputs(k)`, k = 0..=n, comparing every sample;
/// returns the iterations of samples 1..=n.
fn inner_run(name: &str, n: usize, inputs: fn(usize) -> InnerInputs) -> Vec<i32> {
    let imp = import("annular_inner_allocation");
    let mut inst = imp.instantiate_cs(name, false, true).unwrap();
    let mut lib =
        InnerAllocation::new(AnnularParams::white(), InnerAllocationParams::default()).unwrap();
    set_inner_inputs(&imp, &mut inst, &inputs(0));
    start(&mut inst);
    let check = |inst: &mut InstanceCS, lib: &mut InnerAllocation, k: usize| {
        let o = lib.step(INNER_DT, &inner_reread(&inputs(k))).unwrap();
        let want = [
            o.rotor_speeds.as_slice(),
            o.hover_speeds.as_slice(),
            &[o.relative_residual],
        ]
        .concat();
        close(
            &outputs(&imp, inst, &INNER_OUT),
            &want,
            1e-12,
            &format!("{name} sample {k}"),
        );
        let it = get_int(&imp, inst, "iterations");
        assert_eq!(it, o.iterations as i32, "{name} sample {k}");
        assert_eq!(
            get_int(&imp, inst, "predictor_steps"),
            o.predictor_steps as i32,
            "{name} sample {k}"
        );
        assert_eq!(o.predictor_steps > 0, k > 0, "{name} sample {k}");
        assert_eq!(get_bool(&imp, inst, "converged"), o.converged);
        assert!(o.converged, "{name} sample {k}");
        assert_eq!(get_int(&imp, inst, "status"), 0);
        it
    };
    check(&mut inst, &mut lib, 0);
    let set_k =
        |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_inner_inputs(imp, inst, &inputs(k));
    let mut iterations = Vec::with_capacity(n);
    for k in 1..=n {
        run_sampled(&imp, &mut inst, INNER_DT, k - 1, 1, &set_k, &INNER_OUT);
        iterations.push(check(&mut inst, &mut lib, k));
    }
    // In cruise the oblique-flow solution differs from the hover allocation (Fig. 13-14).
    let o = outputs(&imp, &mut inst, &INNER_OUT);
    let (omega, hover) = (
        Vector4::from_column_slice(&o[0..4]),
        Vector4::from_column_slice(&o[4..8]),
    );
    assert!((omega - hover).norm() > 1.0, "{omega:?} vs {hover:?}");
    iterations
}

#[test]
fn inner_allocation_fmu_equals_the_library_and_warm_starts_in_at_most_3_iterations() {
    // Slowly varying cruise (5 s at 500 Hz): warm-started, at most 3 applications of (63).
    let it = inner_run("inner_cruise", 2500, cruise_inputs);
    let worst = *it.iter().max().unwrap();
    assert!(worst <= 3, "warm-started iterations up to {worst}");
    // A cold start (the first sample, from Ω_H) in cruise needs more.
    let imp = import("annular_inner_allocation");
    let mut cold = imp.instantiate_cs("inner_cold", false, true).unwrap();
    set_inner_inputs(&imp, &mut cold, &cruise_inputs(0));
    start(&mut cold);
    assert!(get_int(&imp, &mut cold, "iterations") > 3);
}

#[test]
fn inner_allocation_fmu_equals_the_library_through_a_fast_transition() {
    // Hover to 10 m/s and 90° to 15° angle of attack in 2 s: still equal to the library and
    // converged at every sample; the warm start then needs up to 6 iterations (not <= 3: the
    // command moves ~20x faster than in the cruise case above).
    let it = inner_run("inner_transition", 1100, inner_inputs);
    assert!(*it.iter().max().unwrap() <= 8, "{:?}", it.iter().max());
}

#[test]
fn inner_allocation_use_hover_allocation_outputs_omega_h() {
    let imp = import("annular_inner_allocation");
    let mut inst = imp.instantiate_cs("inner_hover", false, true).unwrap();
    inst.set_boolean(&[vr(&imp, "use_hover_allocation")], &[1])
        .unwrap();
    set_inner_inputs(&imp, &mut inst, &inner_inputs(0));
    start(&mut inst);
    let model =
        InnerAllocation::new(AnnularParams::white(), InnerAllocationParams::default()).unwrap();
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| {
        set_inner_inputs(imp, inst, &inner_inputs(k))
    };
    let got = run_sampled(&imp, &mut inst, INNER_DT, 0, 1100, &set_k, &INNER_OUT);
    for (k, g) in got.iter().enumerate().step_by(50) {
        let u = inner_inputs(k + 1);
        let h = model.model().hover_allocation(&u.torque, u.thrust).unwrap();
        close(
            &g[0..4],
            h.as_slice(),
            1e-12,
            &format!("Omega_H sample {}", k + 1),
        );
        assert_eq!(g[0..4], g[4..8]);
    }
    // Algorithm 1 does not run: no iterations, the residual Omega_H leaves (as the library's
    // AllocationMode::Hover reports it).
    assert_eq!(get_int(&imp, &mut inst, "iterations"), 0);
    let u = inner_reread(&inner_inputs(1100));
    let hover = model
        .model()
        .hover_solution(&model.model().problem(&u).unwrap());
    let residual = get1(&imp, &mut inst, "residual");
    assert!(
        (residual - hover.relative_residual).abs() <= 1e-12 * (1.0 + residual),
        "{residual} vs {}",
        hover.relative_residual
    );
    assert!(residual > 1e-3, "Omega_H solves (52) in cruise: {residual}");
    // The Algorithm 1 solution of the same command differs in cruise.
    let mut normal = imp.instantiate_cs("inner_normal", false, true).unwrap();
    set_inner_inputs(&imp, &mut normal, &inner_inputs(1100));
    start(&mut normal);
    let a = get(&imp, &mut normal, "rotor_speed_cmd", 4);
    let b = got.last().unwrap();
    assert!(
        (Vector4::from_column_slice(&a) - Vector4::from_column_slice(&b[0..4])).norm() > 1.0,
        "{a:?} vs {b:?}"
    );
}

#[test]
fn inner_allocation_state_restores_the_warm_start_and_model_exchange_samples_alike() {
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| {
        set_inner_inputs(imp, inst, &inner_inputs(10 * k))
    };
    state_restores("annular_inner_allocation", INNER_DT, &set_k, &INNER_OUT);
    let set0 = |imp: &Fmi2Import, inst: &mut InstanceCS, _: usize| {
        set_inner_inputs(imp, inst, &inner_inputs(600))
    };
    let set_me = |imp: &Fmi2Import, inst: &mut fmi::fmi2::instance::InstanceME| {
        set_inner_inputs(imp, inst, &inner_inputs(600))
    };
    model_exchange_samples_like_cs(
        "annular_inner_allocation",
        INNER_DT,
        &set0,
        &set_me,
        &INNER_OUT,
    );
}

// ---------------------------------------------------------------------------------------------
// annular_motor_control
// ---------------------------------------------------------------------------------------------

const MOTOR_DT: f64 = 0.001;
const MOTOR_OUT: [(&str, usize); 2] = [("motor_voltage", 4), ("feedforward_voltage", 4)];

fn motor_inputs(k: usize) -> ([f64; 4], [f64; 4], [f64; 3], UnitQuaternion<f64>) {
    let t = k as f64 * MOTOR_DT;
    let w = hover_speed(&AnnularParams::white());
    let cmd = [0, 1, 2, 3].map(|i| w + 30.0 * (10.0 * t + i as f64).sin());
    let speed = [0, 1, 2, 3].map(|i| cmd[i] - 8.0 + 2.0 * i as f64);
    (cmd, speed, [8.0, 0.5, -0.3], cruise_attitude(0.4))
}

fn set_motor_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, k: usize) {
    let (c, s, v, q) = motor_inputs(k);
    set(imp, inst, "rotor_speed_cmd", &c);
    set(imp, inst, "rotor_speed", &s);
    set(imp, inst, "velocity", &v);
    set(imp, inst, "attitude", &quat(&q));
}

fn motor_library() -> MotorController {
    let p = AnnularParams::white();
    let g = MotorGains::for_vehicle(&p).unwrap();
    // The unit's parameterization: ki = kp / integral_time.
    let gains = MotorGains {
        ki: g.kp / (g.kp / g.ki),
        ..g
    };
    MotorController::new(p, gains).unwrap()
}

fn motor_step(lib: &mut MotorController, k: usize) -> Vec<f64> {
    let (c, s, v, q) = motor_inputs(k);
    let [w, x, y, z] = quat(&q);
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
    let air = MotorInputs::air_velocity(&Vector3::from(v), &q).unwrap();
    let o = lib
        .step(
            MOTOR_DT,
            &MotorInputs {
                speed_cmd: Vector4::from(c),
                speed: Vector4::from(s),
                air_velocity: air,
            },
        )
        .unwrap();
    [o.voltage.as_slice(), o.feedforward.as_slice()].concat()
}

#[test]
fn motor_control_fmu_equals_the_library_and_holds() {
    let imp = import("annular_motor_control");
    let mut inst = imp.instantiate_cs("motor_lib", false, true).unwrap();
    let mut lib = motor_library();
    set_motor_inputs(&imp, &mut inst, 0);
    start(&mut inst);
    close(
        &outputs(&imp, &mut inst, &MOTOR_OUT),
        &motor_step(&mut lib, 0),
        1e-12,
        "start",
    );
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_motor_inputs(imp, inst, k);
    let got = run_sampled(&imp, &mut inst, MOTOR_DT, 0, 300, &set_k, &MOTOR_OUT);
    for (k, g) in got.iter().enumerate() {
        close(
            g,
            &motor_step(&mut lib, k + 1),
            1e-12,
            &format!("sample {}", k + 1),
        );
    }
    assert_eq!(get_int(&imp, &mut inst, "status"), 0);
    // The integrators are live: the voltages differ from the feed-forward.
    let o = got.last().unwrap();
    assert!((o[0] - o[4]).abs() > 1e-3, "{o:?}");
}

#[test]
fn motor_control_state_restores_and_model_exchange_samples_alike() {
    let set_k = |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_motor_inputs(imp, inst, k);
    state_restores("annular_motor_control", MOTOR_DT, &set_k, &MOTOR_OUT);
    let set0 = |imp: &Fmi2Import, inst: &mut InstanceCS, _: usize| set_motor_inputs(imp, inst, 4);
    let set_me = |imp: &Fmi2Import, inst: &mut fmi::fmi2::instance::InstanceME| {
        set_motor_inputs(imp, inst, 4)
    };
    model_exchange_samples_like_cs(
        "annular_motor_control",
        MOTOR_DT,
        &set0,
        &set_me,
        &MOTOR_OUT,
    );
}

// ---------------------------------------------------------------------------------------------
// parameters
// ---------------------------------------------------------------------------------------------

#[test]
fn bad_parameters_fail_initialization_with_an_error_naming_them() {
    rejects(
        "harmonic_jerk_trajectory",
        "max_velocity",
        0.0,
        "max_velocity",
    );
    rejects("harmonic_jerk_trajectory", "max_jerk", -1.0, "max_jerk");
    rejects("harmonic_jerk_trajectory", "dwell[1]", -1.0, "dwell[1]");
    rejects("annular_position_control", "kd", -1.0, "kd");
    rejects(
        "annular_position_control",
        "kp_frequency",
        -1.0,
        "kp_frequency",
    );
    rejects("annular_position_control", "mass", 0.0, "mass");
    rejects("annular_position_control", "max_thrust", -5.0, "max_thrust");
    rejects(
        "annular_position_control",
        "max_feedback_accel",
        0.0,
        "max_feedback_accel",
    );
    rejects("annular_attitude_control", "k_tilt", 0.0, "k_tilt");
    rejects("annular_attitude_control", "k_twist", -1.0, "k_twist");
    rejects(
        "annular_attitude_control",
        "inertia[1]",
        -0.01,
        "inertia[1]",
    );
    rejects(
        "annular_attitude_control",
        "rate_damping[2]",
        0.0,
        "rate_damping[2]",
    );
    rejects("annular_inner_allocation", "tolerance", 0.0, "tolerance");
    rejects(
        "annular_inner_allocation",
        "air_density",
        -1.0,
        "air_density",
    );
    rejects("annular_motor_control", "kp", -1.0, "kp");
    rejects(
        "annular_motor_control",
        "integral_time",
        0.0,
        "integral_time",
    );
    rejects(
        "annular_motor_control",
        "motor_resistance",
        0.0,
        "motor_resistance",
    );

    // Out of the declared Integer range: refused when set, naming it.
    let imp = import("harmonic_jerk_trajectory");
    let mut inst = imp.instantiate_cs("traj_bad_count", false, true).unwrap();
    assert!(
        inst.set_integer(&[vr(&imp, "waypoint_count")], &[9])
            .is_err()
    );
    assert!(
        messages("traj_bad_count")
            .iter()
            .any(|(_, m)| m.contains("'waypoint_count'"))
    );

    // A rejected instance recovers once the parameter is fixed (a product of inertia in its
    // range that makes J indefinite).
    let imp = import("annular_attitude_control");
    let mut inst = imp.instantiate_cs("att_fix", false, true).unwrap();
    set1(&imp, &mut inst, "inertia_products[1]", 1.0);
    init(&mut inst);
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    set1(&imp, &mut inst, "inertia_products[1]", 0.0);
    Common::exit_initialization_mode(&mut inst).expect("usable after fixing the inertia");
}

// ---------------------------------------------------------------------------------------------
// annular_wind_observer
// ---------------------------------------------------------------------------------------------

const OBSERVER_DT: f64 = 0.002;
const OBSERVER_OUT: [(&str, usize); 2] = [("wind_estimate", 3), ("residual", 3)];

/// A 10 m/s cruise with a slowly turning body and rotors that do not carry the weight
/// exactly: the model's residual is what the observer turns into wind.
fn observer_state(k: usize) -> MeasuredState {
    let t = k as f64 * OBSERVER_DT;
    let alpha = (10.0 + 2.0 * (0.5 * t).sin()).to_radians();
    let k_b = Vector3::new(alpha.cos(), 0.0, -alpha.sin());
    MeasuredState {
        position: Vector3::zeros(),
        velocity: Vector3::new(10.0, 0.3 * (0.7 * t).sin(), 0.1),
        attitude: attitude_from_thrust_axis(&k_b, 0.0),
        angular_velocity: Vector3::new(0.0, 0.02 * (0.5 * t).cos(), 0.0),
        rotor_speed: Vector4::repeat(600.0 + 5.0 * (0.3 * t).sin()),
    }
}

fn set_observer_inputs<I: Common>(imp: &Fmi2Import, inst: &mut I, k: usize) {
    let m = observer_state(k);
    set(imp, inst, "velocity", m.velocity.as_slice());
    set(imp, inst, "attitude", &quat(&m.attitude));
    set(imp, inst, "angular_velocity", m.angular_velocity.as_slice());
    set(imp, inst, "rotor_speed", m.rotor_speed.as_slice());
}

#[test]
fn wind_observer_fmu_equals_the_library_sample_by_sample() {
    let imp = import("annular_wind_observer");
    let mut inst = imp.instantiate_cs("observer", false, true).unwrap();
    set_observer_inputs(&imp, &mut inst, 0);
    start(&mut inst);
    let mut lib = WindObserver::new(AnnularParams::white(), WindObserverParams::default()).unwrap();
    // The start sample (k = 0, at the start time) reads the inputs set before it.
    let first = lib.step(OBSERVER_DT, &observer_state(0)).unwrap();
    let mut expect = vec![[first.wind.as_slice(), first.residual.as_slice()].concat()];
    let set_k =
        |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_observer_inputs(imp, inst, k);
    let got = run_sampled(&imp, &mut inst, OBSERVER_DT, 0, 400, &set_k, &OBSERVER_OUT);
    for k in 1..=400 {
        let o = lib.step(OBSERVER_DT, &observer_state(k)).unwrap();
        expect.push([o.wind.as_slice(), o.residual.as_slice()].concat());
    }
    for (k, g) in got.iter().enumerate() {
        close(
            g,
            &expect[k + 1],
            1e-12,
            &format!("observer sample {}", k + 1),
        );
    }
    // It has learnt a wind from the residual (the rotors do not match the trim).
    assert!(
        Vector3::from_column_slice(&got[399][0..3]).norm() > 0.1,
        "{:?}",
        got[399]
    );
}

#[test]
fn wind_observer_state_restores_and_model_exchange_samples_alike() {
    let set_k =
        |imp: &Fmi2Import, inst: &mut InstanceCS, k: usize| set_observer_inputs(imp, inst, k);
    state_restores("annular_wind_observer", OBSERVER_DT, &set_k, &OBSERVER_OUT);
    model_exchange_samples_like_cs(
        "annular_wind_observer",
        OBSERVER_DT,
        &set_k,
        &|imp, me| set_observer_inputs(imp, me, 0),
        &OBSERVER_OUT,
    );
}

#[test]
fn wind_observer_refuses_bad_parameters_by_name() {
    rejects(
        "annular_wind_observer",
        "velocity_gain",
        -1.0,
        "velocity_gain",
    );
    rejects("annular_wind_observer", "damping", 0.0, "damping");
    rejects("annular_wind_observer", "max_wind", -2.0, "max_wind");
    rejects("annular_wind_observer", "mass", 0.0, "mass");
    rejects(
        "annular_wind_observer",
        "sample_period",
        0.0,
        "sample_period",
    );
}
