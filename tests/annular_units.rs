//! The annular-wing FMUs (`annular_dynamics`, `annular_wing_aero`, `annular_propellers`)
//! against the plain-Rust models they wrap (`vtol_models::annular`, Gill & D'Andrea 2020):
//! equal outputs, the hover trim, parameter errors, and the seeded wing noise
//! (package the FMUs first; the tests read `$CARGO_TARGET_DIR/fmu/<id>.fmu`).

mod common;

use common::*;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS, ModelExchange};
use fmi::traits::{FmiInstance, FmiStatus};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector4};
use vtol_models::annular::{
    self, AnnularInput, AnnularParams, AnnularState, WingCoefficientNoise, WingFit, WingNoise,
    hover_thrust_coefficient, rotor_loads, steady_state_voltage, total_loads, wing_loads,
};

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

fn init<I: FmiInstance>(inst: &mut I) {
    FmiInstance::enter_initialization_mode(inst, None, 0.0, None).unwrap();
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

/// The hover attitude of `AnnularState::default()` (k_B up), the FMUs' default.
fn hover_attitude() -> UnitQuaternion<f64> {
    AnnularState::default().attitude
}

/// White vehicle, V = 0: `4 k_T,0 w² = m g`; the voltage that holds it (eq. (9)).
fn hover_speed_and_voltage(p: &AnnularParams) -> (f64, f64) {
    let w = (p.mass * p.gravity.z / (4.0 * hover_thrust_coefficient(p))).sqrt();
    (w, steady_state_voltage(p, w, Vector3::zeros()))
}

// ---------------------------------------------------------------------------------------------
// annular_dynamics
// ---------------------------------------------------------------------------------------------

fn tumbling_state() -> AnnularState {
    AnnularState {
        position: Vector3::new(1.0, -2.0, -10.0),
        velocity: Vector3::new(3.0, 0.5, -1.0),
        attitude: UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0) * hover_attitude(),
        angular_velocity: Vector3::new(0.4, -0.3, 0.8),
        rotor_speed: Vector4::new(450.0, 500.0, 470.0, 520.0),
    }
}

fn some_input() -> AnnularInput {
    AnnularInput {
        motor_input: Vector4::new(3.5, 4.0, 3.7, 4.2),
        force_body: Vector3::new(0.5, -0.3, 7.2),
        moment_body: Vector3::new(0.01, -0.02, 0.005),
        rotor_torque: Vector4::new(0.020, 0.025, 0.022, 0.027),
    }
}

fn set_state<I: Common>(imp: &Fmi2Import, inst: &mut I, x: &AnnularState) {
    set(imp, inst, "position", x.position.as_slice());
    set(imp, inst, "velocity", x.velocity.as_slice());
    set(imp, inst, "attitude", &quat(&x.attitude));
    set(imp, inst, "angular_velocity", x.angular_velocity.as_slice());
    set(imp, inst, "rotor_speed", x.rotor_speed.as_slice());
}

fn set_input<I: Common>(imp: &Fmi2Import, inst: &mut I, u: &AnnularInput) {
    set(imp, inst, "motor_voltage", u.motor_input.as_slice());
    set(imp, inst, "force", u.force_body.as_slice());
    set(imp, inst, "moment", u.moment_body.as_slice());
    set(imp, inst, "rotor_torque", u.rotor_torque.as_slice());
}

/// The 17 states in the order of `AnnularState::to_array`.
fn get_state<I: Common>(imp: &Fmi2Import, inst: &mut I) -> Vec<f64> {
    let mut x = get(imp, inst, "position", 3);
    x.extend(get(imp, inst, "velocity", 3));
    x.extend(get(imp, inst, "attitude", 4));
    x.extend(get(imp, inst, "angular_velocity", 3));
    x.extend(get(imp, inst, "rotor_speed", 4));
    x
}

fn tilt(q: &UnitQuaternion<f64>) -> f64 {
    (-(q * Vector3::z()).z).clamp(-1.0, 1.0).acos()
}

#[test]
fn dynamics_cs_steps_are_the_library_rk4() {
    let imp = import("annular_dynamics");
    let p = AnnularParams::white();
    let (x0, u) = (tumbling_state(), some_input());
    let mut inst = imp.instantiate_cs("dyn_rk4", false, true).unwrap();
    set_state(&imp, &mut inst, &x0);
    set_input(&imp, &mut inst, &u);
    init(&mut inst);
    Common::exit_initialization_mode(&mut inst).unwrap();
    close(
        &get_state(&imp, &mut inst),
        &x0.to_array(),
        1e-15,
        "initial state",
    );

    let mut lib = x0;
    let h = 1e-3;
    // 300 communication steps of 1 ms, then 20 of 10 ms (10 internal 1 ms RK4 steps each).
    let mut t = 0.0;
    for k in 0..300 {
        t = k as f64 * h;
        inst.do_step(t, h, true).unwrap();
        lib = annular::rk4_step(&p, &lib, &u, h);
    }
    t += h;
    close(
        &get_state(&imp, &mut inst),
        &lib.to_array(),
        1e-9,
        "after 0.3 s",
    );
    for k in 0..20 {
        inst.do_step(t + k as f64 * 0.01, 0.01, true).unwrap();
        for _ in 0..10 {
            lib = annular::rk4_step(&p, &lib, &u, h);
        }
    }
    let got = get_state(&imp, &mut inst);
    close(&got, &lib.to_array(), 1e-9, "after 0.5 s");
    // It moved: the comparison is not of a resting state.
    assert!((lib.angular_velocity - x0.angular_velocity).norm() > 1e-2);
    assert!((lib.rotor_speed - x0.rotor_speed).norm() > 1.0);
    let got_tilt = get1(&imp, &mut inst, "tilt");
    assert!(
        (got_tilt - tilt(&lib.attitude)).abs() < 1e-9,
        "tilt {got_tilt}"
    );
}

#[test]
fn dynamics_me_derivatives_are_the_library_derivatives() {
    let imp = import("annular_dynamics");
    let p = AnnularParams::white();
    let u = some_input();
    let mut me = imp.instantiate_me("dyn_me", false, true).unwrap();
    set_input(&imp, &mut me, &u);
    init(&mut me);
    Common::exit_initialization_mode(&mut me).unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    assert_eq!(flags.next_event_time, None, "no time events");
    me.enter_continuous_time_mode().unwrap();
    // A quaternion off the unit sphere, as an ME solver holds it: q̇ uses the raw q.
    let mut x = tumbling_state().to_array();
    for q in &mut x[6..10] {
        *q *= 1.01;
    }
    me.set_continuous_states(&x).unwrap();
    let mut dx = [0.0; 17];
    me.get_derivatives(&mut dx).unwrap();
    let s = AnnularState::from_array(&x);
    let mut d = annular::derivatives(&p, &s, &u);
    d.attitude =
        Quaternion::new(x[6], x[7], x[8], x[9]) * Quaternion::from_imag(s.angular_velocity) * 0.5;
    close(&dx, &d.to_array(), 1e-12, "derivatives");
    // The state order is the library's: position, velocity, attitude, rates, rotor speeds.
    let mut states = [0.0; 17];
    me.get_continuous_states(&mut states).unwrap();
    assert_eq!(states, x);
    assert!((get1(&imp, &mut me, "tilt") - tilt(&s.attitude)).abs() < 1e-12);
}

#[test]
fn dynamics_defaults_hover_in_place_for_one_second() {
    let imp = import("annular_dynamics");
    let mut inst = imp.instantiate_cs("dyn_default", false, true).unwrap();
    init(&mut inst);
    Common::exit_initialization_mode(&mut inst).unwrap();
    let x0 = get_state(&imp, &mut inst);
    for k in 0..100 {
        inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
    }
    let x1 = get_state(&imp, &mut inst);
    close(&x1, &x0, 1e-9, "hover trim defaults after 1 s");
    assert!(get1(&imp, &mut inst, "tilt").abs() < 1e-12);
    let p = AnnularParams::white();
    let (w, u) = hover_speed_and_voltage(&p);
    close(&x0[13..17], &[w; 4], 1e-12, "default rotor speed = hover");
    close(
        &get(&imp, &mut inst, "motor_voltage", 4),
        &[u; 4],
        1e-12,
        "default voltage = hover",
    );
}

/// Wing, propellers and rigid body wired as a master would (Jacobi, 1 ms), with the hover
/// voltages of the library: the vehicle stays put for 1 s.
#[test]
fn three_units_in_closed_loop_hold_the_library_hover_trim() {
    let p = AnnularParams::white();
    let (w_h, u_h) = hover_speed_and_voltage(&p);
    let (imp_d, imp_w, imp_p) = (
        import("annular_dynamics"),
        import("annular_wing_aero"),
        import("annular_propellers"),
    );
    let mut dy = imp_d.instantiate_cs("loop_dyn", false, true).unwrap();
    let mut wi = imp_w.instantiate_cs("loop_wing", false, true).unwrap();
    let mut pr = imp_p.instantiate_cs("loop_props", false, true).unwrap();
    let x0 = AnnularState {
        position: Vector3::new(0.0, 0.0, -10.0),
        rotor_speed: Vector4::repeat(w_h),
        ..AnnularState::default()
    };
    set_state(&imp_d, &mut dy, &x0);
    set(&imp_d, &mut dy, "motor_voltage", &[u_h; 4]);
    init(&mut dy);
    init(&mut wi);
    init(&mut pr);

    let exchange = |dy: &mut InstanceCS, wi: &mut InstanceCS, pr: &mut InstanceCS| {
        let x = get_state(&imp_d, dy);
        let (v, q, om, w) = (&x[3..6], &x[6..10], &x[10..13], &x[13..17]);
        set(&imp_w, wi, "velocity", v);
        set(&imp_w, wi, "attitude", q);
        set(&imp_p, pr, "velocity", v);
        set(&imp_p, pr, "attitude", q);
        set(&imp_p, pr, "angular_velocity", om);
        set(&imp_p, pr, "rotor_speed", w);
        let (fw, mw) = (get(&imp_w, wi, "force", 3), get(&imp_w, wi, "moment", 3));
        let (fp, mp) = (get(&imp_p, pr, "force", 3), get(&imp_p, pr, "moment", 3));
        let q_rotor = get(&imp_p, pr, "rotor_torque", 4);
        set(&imp_d, dy, "wing_force", &fw);
        set(&imp_d, dy, "wing_moment", &mw);
        set(&imp_d, dy, "force", &fp);
        set(&imp_d, dy, "moment", &mp);
        set(&imp_d, dy, "rotor_torque", &q_rotor);
        fp
    };
    let f0 = exchange(&mut dy, &mut wi, &mut pr);
    for inst in [&mut dy, &mut wi, &mut pr] {
        Common::exit_initialization_mode(inst).unwrap();
    }
    // The propellers carry the weight.
    close(
        &f0,
        &[0.0, 0.0, p.mass * p.gravity.z],
        1e-12,
        "hover thrust",
    );
    let h = 1e-3;
    for k in 0..1000 {
        let t = k as f64 * h;
        for inst in [&mut dy, &mut wi, &mut pr] {
            inst.do_step(t, h, true).unwrap();
        }
        exchange(&mut dy, &mut wi, &mut pr);
    }
    let x = get_state(&imp_d, &mut dy);
    close(&x[0..3], x0.position.as_slice(), 1e-9, "position after 1 s");
    close(&x[3..6], &[0.0; 3], 1e-9, "velocity after 1 s");
    close(&x[10..13], &[0.0; 3], 1e-9, "body rates after 1 s");
    close(&x[13..17], &[w_h; 4], 1e-9, "rotor speeds after 1 s");
}

// ---------------------------------------------------------------------------------------------
// annular_wing_aero
// ---------------------------------------------------------------------------------------------

/// (velocity, attitude, wind) cases: hover, forward flight at several angles of attack, wind.
fn flight_cases() -> Vec<(Vector3<f64>, UnitQuaternion<f64>, Vector3<f64>)> {
    let pitched = |a: f64| {
        // k_B pitched a above the horizon toward north: α = 90° − a flying north.
        let k_b = Vector3::new(a.cos(), 0.0, -a.sin());
        UnitQuaternion::rotation_between(&Vector3::z(), &k_b).unwrap()
    };
    vec![
        (Vector3::zeros(), hover_attitude(), Vector3::zeros()),
        (
            Vector3::new(10.0, 0.0, 0.0),
            pitched(0.21),
            Vector3::zeros(),
        ),
        (
            Vector3::new(8.0, -2.0, 0.5),
            pitched(0.6),
            Vector3::new(-1.0, 2.0, 0.3),
        ),
        (
            Vector3::new(3.0, 1.0, -1.0),
            UnitQuaternion::from_euler_angles(0.4, -1.1, 2.0),
            Vector3::new(2.0, -3.0, 0.0),
        ),
        (
            Vector3::new(0.0, 0.0, 0.0),
            hover_attitude(),
            Vector3::new(0.0, 5.0, 0.0),
        ),
        (
            Vector3::new(-4.0, 0.0, 6.0),
            pitched(-0.3),
            Vector3::zeros(),
        ),
    ]
}

fn air_velocity(v: &Vector3<f64>, q: &UnitQuaternion<f64>, wind: &Vector3<f64>) -> Vector3<f64> {
    // The FMUs normalise the attitude input as unit_params::attitude_input does.
    let q = UnitQuaternion::from_quaternion(*q.quaternion());
    q.inverse_transform_vector(&(wind - v))
}

fn set_flight<I: Common>(
    imp: &Fmi2Import,
    inst: &mut I,
    c: &(Vector3<f64>, UnitQuaternion<f64>, Vector3<f64>),
) {
    set(imp, inst, "velocity", c.0.as_slice());
    set(imp, inst, "attitude", &quat(&c.1));
    set(imp, inst, "wind", c.2.as_slice());
}

struct WingOut {
    force: Vec<f64>,
    moment: Vec<f64>,
    scalars: Vec<f64>,
}

fn wing_out<I: Common>(imp: &Fmi2Import, inst: &mut I) -> WingOut {
    WingOut {
        force: get(imp, inst, "force", 3),
        moment: get(imp, inst, "moment", 3),
        scalars: [
            "airspeed",
            "angle_of_attack",
            "lift_coefficient",
            "drag_coefficient",
            "moment_coefficient",
        ]
        .iter()
        .map(|n| get1(imp, inst, n))
        .collect(),
    }
}

fn wing_library(p: &AnnularParams, air: Vector3<f64>, noise: &WingCoefficientNoise) -> WingOut {
    let l = wing_loads(p, air, noise);
    let mean = annular::coefficients(&p.wing, l.angle_of_attack);
    WingOut {
        force: l.force_body.as_slice().to_vec(),
        moment: l.moment_body.as_slice().to_vec(),
        scalars: vec![
            air.norm(),
            l.angle_of_attack,
            mean.lift + noise.lift,
            mean.drag + noise.drag,
            mean.moment + noise.moment,
        ],
    }
}

fn fit_array(f: &WingFit) -> [(&'static str, f64); 13] {
    [
        ("cl_slope_0", f.cl_slope_0),
        ("cl_slope_1", f.cl_slope_1),
        ("cl_slope_2", f.cl_slope_2),
        ("cl_offset_1", f.cl_offset_1),
        ("cl_offset_2", f.cl_offset_2),
        ("alpha_l0", f.alpha_l0),
        ("alpha_l1", f.alpha_l1),
        ("cd_slope_0", f.cd_slope_0),
        ("cd_slope_1", f.cd_slope_1),
        ("cd_offset_0", f.cd_offset_0),
        ("cd_offset_1", f.cd_offset_1),
        ("alpha_d0", f.alpha_d0),
        ("cp_amplitude", f.cp_amplitude),
    ]
}

#[test]
fn wing_aero_fmu_equals_the_library_model_for_both_wings() {
    let imp = import("annular_wing_aero");
    // wing = 0 (white), 1 (blue), 2 (custom constants = the blue fit).
    for (wing, params) in [
        (0, AnnularParams::white()),
        (1, AnnularParams::blue()),
        (2, AnnularParams::blue()),
    ] {
        // The FMU computes S = D c; the library's vehicles do the same.
        let mut p = AnnularParams::white();
        p.wing = params.wing;
        let mut inst = imp
            .instantiate_cs(&format!("wing_lib{wing}"), false, true)
            .unwrap();
        inst.set_integer(&[vr(&imp, "wing")], &[wing]).unwrap();
        if wing == 2 {
            for (name, value) in fit_array(&params.wing) {
                set1(&imp, &mut inst, &format!("custom_wing.{name}"), value);
            }
        }
        init(&mut inst);
        Common::exit_initialization_mode(&mut inst).unwrap();
        for (k, c) in flight_cases().iter().enumerate() {
            set_flight(&imp, &mut inst, c);
            let got = wing_out(&imp, &mut inst);
            let want = wing_library(
                &p,
                air_velocity(&c.0, &c.1, &c.2),
                &WingCoefficientNoise::default(),
            );
            close(
                &got.force,
                &want.force,
                1e-12,
                &format!("wing {wing} case {k} force"),
            );
            close(
                &got.moment,
                &want.moment,
                1e-12,
                &format!("wing {wing} case {k} moment"),
            );
            close(
                &got.scalars,
                &want.scalars,
                1e-12,
                &format!("wing {wing} case {k} V, alpha, C"),
            );
        }
        // Not vacuous: forward flight gives lift.
        set_flight(&imp, &mut inst, &flight_cases()[1]);
        assert!(
            get(&imp, &mut inst, "force", 3)
                .iter()
                .any(|f| f.abs() > 1.0)
        );
        assert!(
            messages(&format!("wing_lib{wing}"))
                .iter()
                .all(|(l, _)| *l > log::Level::Warn)
        );
    }
}

fn noisy_wing(imp: &Fmi2Import, name: &str, seed: i32, enabled: bool) -> InstanceCS {
    let mut inst = imp.instantiate_cs(name, false, true).unwrap();
    inst.set_boolean(&[vr(imp, "noise_enabled")], &[enabled as i32])
        .unwrap();
    inst.set_integer(&[vr(imp, "noise_seed")], &[seed]).unwrap();
    set_flight(imp, &mut inst, &flight_cases()[2]);
    init(&mut inst);
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst
}

/// Outputs after each of `n` communication steps of `h` from `t0`.
fn wing_run(imp: &Fmi2Import, inst: &mut InstanceCS, t0: f64, h: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            inst.do_step(t0 + k as f64 * h, h, true).unwrap();
            let o = wing_out(imp, inst);
            [o.force, o.moment, o.scalars].concat()
        })
        .collect()
}

#[test]
fn wing_noise_reproduces_with_its_seed_and_disabled_is_the_mean_model() {
    let imp = import("annular_wing_aero");
    let p = AnnularParams::white();
    let c = flight_cases()[2];
    let air = air_velocity(&c.0, &c.1, &c.2);
    let (n, h) = (200, 1e-3);

    // Same seed, same sequence; another seed, another.
    let a = wing_run(&imp, &mut noisy_wing(&imp, "noise_a", 7, true), 0.0, h, n);
    let b = wing_run(&imp, &mut noisy_wing(&imp, "noise_b", 7, true), 0.0, h, n);
    let other = wing_run(&imp, &mut noisy_wing(&imp, "noise_c", 8, true), 0.0, h, n);
    assert_eq!(a, b, "same seed");
    assert!(
        a.iter().zip(&other).all(|(x, y)| x != y),
        "another seed differs at every sample"
    );

    // The sequence is the library's processes, one exact step per 1 ms sample.
    let mut lib = WingNoise::new(p.wing_noise_time_constant, p.wing_noise_std, 7, true).unwrap();
    for (k, out) in a.iter().enumerate() {
        let want = wing_library(&p, air, &lib.step(h));
        close(
            &out[..3],
            &want.force,
            1e-12,
            &format!("noisy force at sample {}", k + 1),
        );
        close(
            &out[8..],
            &want.scalars[2..],
            1e-12,
            &format!("noisy coefficients at sample {}", k + 1),
        );
    }
    // Sized as Fig. 7: a few hundredths on C_L.
    let cl: Vec<f64> = a.iter().map(|o| o[8]).collect();
    let mean = cl.iter().sum::<f64>() / n as f64;
    let sd = (cl.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    assert!(sd > 0.005 && sd < 0.1, "C_L noise sd {sd}");

    // Held between samples: 10 ms communication steps see the same values at 10 ms.
    let coarse = wing_run(
        &imp,
        &mut noisy_wing(&imp, "noise_coarse", 7, true),
        0.0,
        0.01,
        n / 10,
    );
    for (j, o) in coarse.iter().enumerate() {
        assert_eq!(o, &a[10 * j + 9], "coarse step {j}");
    }

    // Disabled: exactly the mean model, whatever the seed, at every step.
    let off = wing_run(
        &imp,
        &mut noisy_wing(&imp, "noise_off", 7, false),
        0.0,
        h,
        50,
    );
    let mean_model = wing_library(&p, air, &WingCoefficientNoise::default());
    let want = [mean_model.force, mean_model.moment, mean_model.scalars].concat();
    for o in &off {
        close(o, &want, 1e-12, "noise disabled");
    }
    let off2 = wing_run(
        &imp,
        &mut noisy_wing(&imp, "noise_off2", 99, false),
        0.0,
        h,
        50,
    );
    assert_eq!(off, off2, "seed irrelevant when disabled");
}

#[test]
fn wing_noise_state_restores_and_model_exchange_samples_the_same_sequence() {
    let imp = import("annular_wing_aero");
    let mut inst = noisy_wing(&imp, "noise_state", 3, true);
    let h = 1e-3;
    wing_run(&imp, &mut inst, 0.0, h, 100);
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let first = wing_run(&imp, &mut inst, 0.1, h, 50);
    inst.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(wing_run(&imp, &mut inst, 0.1, h, 50), first, "restored");
    let mut other = noisy_wing(&imp, "noise_state2", 11, true);
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(
        wing_run(&imp, &mut other, 0.1, h, 50),
        first,
        "deserialized"
    );

    // Model Exchange: the same samples at the announced time events.
    let cs = wing_run(&imp, &mut noisy_wing(&imp, "noise_cs", 3, true), 0.0, h, 30);
    let mut me = imp.instantiate_me("noise_me", false, true).unwrap();
    me.set_boolean(&[vr(&imp, "noise_enabled")], &[1]).unwrap();
    me.set_integer(&[vr(&imp, "noise_seed")], &[3]).unwrap();
    set_flight(&imp, &mut me, &flight_cases()[2]);
    init(&mut me);
    Common::exit_initialization_mode(&mut me).unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    for (k, want) in cs.iter().enumerate() {
        let te = flags.next_event_time.expect("time event announced");
        assert!((te - (k + 1) as f64 * h).abs() < 1e-15, "event {k} at {te}");
        me.enter_continuous_time_mode().unwrap();
        me.set_time(te).unwrap();
        let (mut enter, mut term) = (false, false);
        me.completed_integrator_step(true, &mut enter, &mut term)
            .unwrap();
        me.enter_event_mode().unwrap();
        me.new_discrete_states(&mut flags).unwrap();
        let o = wing_out(&imp, &mut me);
        assert_eq!(
            &[o.force, o.moment, o.scalars].concat(),
            want,
            "ME sample {}",
            k + 1
        );
    }
}

// ---------------------------------------------------------------------------------------------
// annular_propellers
// ---------------------------------------------------------------------------------------------

#[test]
fn propellers_fmu_equals_the_library_model() {
    let imp = import("annular_propellers");
    let speeds = [
        Vector4::new(480.0, 480.0, 480.0, 480.0),
        Vector4::new(430.0, 510.0, 470.0, 550.0),
        Vector4::new(0.0, 300.0, 600.0, 150.0),
    ];
    let omega = Vector3::new(0.7, -0.4, 1.2);
    for exact in [false, true] {
        let mut p = AnnularParams::white();
        p.exact_rotor_inflow = exact;
        let name = format!("props_lib{}", exact as u8);
        let mut inst = imp.instantiate_cs(&name, false, true).unwrap();
        inst.set_boolean(&[vr(&imp, "exact_rotor_inflow")], &[exact as i32])
            .unwrap();
        init(&mut inst);
        Common::exit_initialization_mode(&mut inst).unwrap();
        for (k, c) in flight_cases().iter().enumerate() {
            for (j, w) in speeds.iter().enumerate() {
                set_flight(&imp, &mut inst, c);
                set(&imp, &mut inst, "angular_velocity", omega.as_slice());
                set(&imp, &mut inst, "rotor_speed", w.as_slice());
                let air = air_velocity(&c.0, &c.1, &c.2);
                let (f, m) = total_loads(&p, w, air, omega);
                let what = format!("exact {exact} case {k} speeds {j}");
                close(
                    &get(&imp, &mut inst, "force", 3),
                    f.as_slice(),
                    1e-12,
                    &format!("{what} force"),
                );
                close(
                    &get(&imp, &mut inst, "moment", 3),
                    m.as_slice(),
                    1e-12,
                    &format!("{what} moment"),
                );
                let rotors: Vec<_> = (0..4)
                    .map(|i| rotor_loads(&p, i, w[i], air, omega))
                    .collect();
                let thrust: Vec<f64> = rotors.iter().map(|l| l.thrust).collect();
                let torque: Vec<f64> = rotors.iter().map(|l| l.drag_torque).collect();
                close(
                    &get(&imp, &mut inst, "thrust", 4),
                    &thrust,
                    1e-12,
                    &format!("{what} thrust"),
                );
                close(
                    &get(&imp, &mut inst, "rotor_torque", 4),
                    &torque,
                    1e-12,
                    &format!("{what} rotor_torque"),
                );
            }
        }
    }
    // The rate term matters only with exact inflow (not a vacuous switch).
    let (mut a, mut b) = (
        imp.instantiate_cs("props_rate0", false, true).unwrap(),
        imp.instantiate_cs("props_rate1", false, true).unwrap(),
    );
    b.set_boolean(&[vr(&imp, "exact_rotor_inflow")], &[1])
        .unwrap();
    for inst in [&mut a, &mut b] {
        init(inst);
        set(&imp, inst, "angular_velocity", &[2.0, 0.0, 0.0]);
        Common::exit_initialization_mode(inst).unwrap();
    }
    let (ma, mb) = (
        get(&imp, &mut a, "moment", 3),
        get(&imp, &mut b, "moment", 3),
    );
    assert!(
        ma[0].abs() < 1e-12 && mb[0] < -1e-4,
        "roll damping only when exact: {ma:?} {mb:?}"
    );
}

#[test]
fn aero_units_read_a_zero_attitude_as_the_identity_with_a_warning() {
    for id in ["annular_wing_aero", "annular_propellers"] {
        let imp = import(id);
        let name = format!("{id}_zeroq");
        let mut inst = imp.instantiate_cs(&name, false, true).unwrap();
        set(&imp, &mut inst, "attitude", &[0.0; 4]);
        set(&imp, &mut inst, "velocity", &[0.0, 0.0, 10.0]);
        init(&mut inst);
        Common::exit_initialization_mode(&mut inst).unwrap();
        let f = get(&imp, &mut inst, "force", 3);
        assert!(f.iter().all(|x| x.is_finite()), "{id}: {f:?}");
        inst.do_step(0.0, 0.01, true).unwrap();
        assert!(
            messages(&name)
                .iter()
                .any(|(l, m)| *l == log::Level::Warn && m.contains("zero quaternion")),
            "{id}: {:?}",
            messages(&name)
        );
    }
    // Identity attitude (k_B down), descending at 10 m/s: the air comes from −k_B (α = π).
    let imp = import("annular_wing_aero");
    let mut inst = imp.instantiate_cs("wing_zeroq_value", false, true).unwrap();
    set(&imp, &mut inst, "attitude", &[0.0; 4]);
    set(&imp, &mut inst, "velocity", &[0.0, 0.0, 10.0]);
    init(&mut inst);
    Common::exit_initialization_mode(&mut inst).unwrap();
    let want = wing_library(
        &AnnularParams::white(),
        Vector3::new(0.0, 0.0, -10.0),
        &WingCoefficientNoise::default(),
    );
    close(
        &get(&imp, &mut inst, "force", 3),
        &want.force,
        1e-12,
        "identity attitude",
    );
}

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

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

#[test]
fn bad_parameters_fail_initialization_with_an_error_naming_them() {
    rejects("annular_dynamics", "mass", -1.0, "mass");
    rejects("annular_dynamics", "inertia[1]", 1.0, "inertia"); // triangle inequality
    rejects(
        "annular_dynamics",
        "motor_resistance",
        0.0,
        "motor_resistance",
    );
    rejects("annular_dynamics", "rotor_spin[2]", 0.5, "rotor_spin");
    rejects("annular_wing_aero", "air_density", 0.0, "air_density");
    rejects("annular_wing_aero", "chord", -0.1, "chord");
    rejects("annular_wing_aero", "noise_std", -0.01, "noise_std");
    rejects(
        "annular_wing_aero",
        "noise_time_constant",
        0.0,
        "noise_time_constant",
    );
    rejects(
        "annular_wing_aero",
        "noise_sample_period",
        0.0,
        "noise_sample_period",
    );
    rejects("annular_propellers", "prop_radius", -0.1, "prop_radius");
    rejects(
        "annular_propellers",
        "propeller.thrust_0",
        0.0,
        "propeller.thrust_0",
    );
    rejects("annular_propellers", "rotor_spin[1]", 0.0, "rotor_spin");
    rejects("annular_propellers", "air_density", -1.0, "air_density");

    // A custom wing fit is checked when it is used, named as the FMU names it.
    let imp = import("annular_wing_aero");
    let mut inst = imp.instantiate_cs("wing_bad_custom", false, true).unwrap();
    inst.set_integer(&[vr(&imp, "wing")], &[2]).unwrap();
    // Each knot is in its declared range, but alpha_l0 < alpha_l1 does not hold.
    set1(&imp, &mut inst, "custom_wing.alpha_l0", 0.9);
    init(&mut inst);
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    assert!(
        messages("wing_bad_custom")
            .iter()
            .any(|(l, m)| *l == log::Level::Error && m.contains("'custom_wing.alpha_l0'")),
        "{:?}",
        messages("wing_bad_custom")
    );
    // ... and fixing it recovers the instance.
    set1(&imp, &mut inst, "custom_wing.alpha_l0", 0.135);
    Common::exit_initialization_mode(&mut inst).expect("usable after fixing the parameter");

    // Out of the declared Integer range: refused when set, naming it.
    let mut inst = imp.instantiate_cs("wing_bad_index", false, true).unwrap();
    assert!(inst.set_integer(&[vr(&imp, "wing")], &[3]).is_err());
    assert!(
        messages("wing_bad_index")
            .iter()
            .any(|(_, m)| m.contains("'wing'"))
    );

    // The dynamics recovers too once the inertia is fixed (each moment in range, together
    // violating J1 + J2 >= J3).
    let imp = import("annular_dynamics");
    let mut inst = imp.instantiate_cs("dyn_fix", false, true).unwrap();
    let jxx = AnnularParams::white().inertia[(0, 0)];
    set1(&imp, &mut inst, "inertia[1]", 1.0);
    init(&mut inst);
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
    set1(&imp, &mut inst, "inertia[1]", jxx);
    Common::exit_initialization_mode(&mut inst).expect("usable after fixing the inertia");
}
