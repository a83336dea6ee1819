//! The `tailsitter_propulsion` unit through its FMI 2.0 C API (in process, the functions the
//! FMU exports): the default physical model hovers at 43 % throttle, `initial_thrust` starts
//! the rotors at the steady speed of the inputs' airspeed, model 0 is the first-order lag,
//! the per-rotor outputs agree with the library, and a bad `model` is refused.

use fmu_export::ffi::*;
use fmu_export::{Exported, api};
use nalgebra::{UnitQuaternion, Vector3};
use std::ffi::{CStr, CString, c_char};
use std::sync::Mutex;
use tailsitter_propulsion::Propulsion;
use vtol_models::honghu;
use vtol_models::propulsion::{PropulsionModel, axial_airspeed, rotor_speed_for_thrust};

const WEIGHT: f64 = honghu::MASS * honghu::GRAVITY;

/// Every message the units logged, in order (the tests run in parallel, so each test looks
/// for its own instance name).
static MESSAGES: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

/// The logger: the layer passes complete messages and no variadic arguments, so a function
/// with the five fixed parameters receives them as the variadic `fmi2CallbackLogger` would
/// (SysV x86-64 and AArch64 pass a variadic call's fixed arguments as a plain call's).
unsafe extern "C" fn record(
    _env: ComponentEnvironment,
    instance: FmiString,
    _status: Status,
    _category: FmiString,
    message: FmiString,
) {
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    MESSAGES
        .lock()
        .unwrap()
        .push((text(instance), text(message)));
}

fn callbacks() -> CallbackFunctions {
    type Plain =
        unsafe extern "C" fn(ComponentEnvironment, FmiString, Status, FmiString, FmiString);
    CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<Plain, LoggerFn>(record as Plain) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn messages_of(instance: &str) -> Vec<String> {
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|(i, _)| i == instance)
        .map(|(_, m)| m.clone())
        .collect()
}

struct Fmu(Component);

fn vr(name: &str) -> u32 {
    Propulsion::description()
        .unwrap()
        .info
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable '{name}'"))
        .vr
}

impl Fmu {
    fn new(instance: &str) -> Self {
        let name = CString::new(instance).unwrap();
        let cb = callbacks();
        let guid = CString::new(Propulsion::description().unwrap().guid.clone()).unwrap();
        let c = unsafe {
            api::instantiate::<Propulsion>(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                FALSE,
                FALSE,
            )
        };
        assert!(!c.is_null());
        Fmu(c)
    }
    fn set(&self, name: &str, x: f64) {
        let r = vr(name);
        assert_eq!(
            unsafe { api::set_real::<Propulsion>(self.0, &r, 1, &x) },
            Status::Ok,
            "{name}"
        );
    }
    fn set_int(&self, name: &str, x: i32) -> Status {
        let r = vr(name);
        unsafe { api::set_integer::<Propulsion>(self.0, &r, 1, &x) }
    }
    fn set_all(&self, base: &str, xs: &[f64]) {
        for (i, x) in xs.iter().enumerate() {
            self.set(&format!("{base}[{}]", i + 1), *x);
        }
    }
    fn get(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut x = f64::NAN;
        assert_eq!(
            unsafe { api::get_real::<Propulsion>(self.0, &r, 1, &mut x) },
            Status::Ok,
            "{name}"
        );
        x
    }
    fn get_all<const N: usize>(&self, base: &str) -> [f64; N] {
        std::array::from_fn(|i| self.get(&format!("{base}[{}]", i + 1)))
    }
    fn init(&self) -> Status {
        unsafe {
            assert_eq!(
                api::setup_experiment::<Propulsion>(self.0, FALSE, 0.0, 0.0, FALSE, 0.0),
                Status::Ok
            );
            match api::enter_initialization_mode::<Propulsion>(self.0) {
                Status::Ok => api::exit_initialization_mode::<Propulsion>(self.0),
                refused => refused,
            }
        }
    }
    fn step(&self, t: f64, h: f64) {
        assert_eq!(
            unsafe { api::do_step::<Propulsion>(self.0, t, h, TRUE) },
            Status::Ok
        );
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { api::free_instance::<Propulsion>(self.0) };
    }
}

#[test]
fn default_model_hovers_at_43_percent_and_stays() {
    let f = Fmu::new("hover");
    assert_eq!(f.init(), Status::Ok);
    // The default start speeds are the physical model's hover in still air.
    assert!((f.get("thrust") - WEIGHT).abs() < 1e-9 * WEIGHT);
    for k in 0..500 {
        f.step(k as f64 * 1e-3, 1e-3);
    }
    // 43 % throttle holds it: the speeds moved by less than 0.1 %.
    let thrust = f.get("thrust");
    assert!((thrust - WEIGHT).abs() < 2e-3 * WEIGHT, "{thrust}");
    let der: [f64; 4] = std::array::from_fn(|i| f.get(&format!("der(rotor_speed[{}])", i + 1)));
    assert!(der.iter().all(|d| d.abs() < 5.0), "{der:?}");
    let current: [f64; 4] = f.get_all("motor_current");
    assert!(
        current.iter().all(|&i| (6.0..7.5).contains(&i)),
        "{current:?}"
    );
    assert_eq!(f.get("axial_airspeed"), 0.0);
}

#[test]
fn initial_thrust_starts_in_the_steady_state_of_the_inputs_airspeed() {
    // Level flight north at 18 m/s, nose 13° up, against a 2 m/s head wind.
    let attitude = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 13f64.to_radians());
    let q = attitude.quaternion();
    let (v, w) = (Vector3::new(18.0, 0.0, 0.0), Vector3::new(-2.0, 0.0, 0.0));
    let v_axial = axial_airspeed(&attitude, &v, &w);
    let f = Fmu::new("initial");
    f.set("initial_thrust", 5.26);
    f.set_all("attitude", &[q.w, q.i, q.j, q.k]);
    f.set_all("velocity", v.as_slice());
    f.set_all("wind", w.as_slice());
    assert_eq!(f.init(), Status::Ok);
    assert!((f.get("axial_airspeed") - v_axial).abs() < 1e-12);
    assert!((f.get("thrust") - 5.26).abs() < 1e-9, "{}", f.get("thrust"));
    let speeds: [f64; 4] = f.get_all("rotor_speed");
    let expected = rotor_speed_for_thrust(&PropulsionModel::honghu(), 5.26 / 4.0, v_axial);
    assert!(
        speeds.iter().all(|&s| (s - expected).abs() < 1e-9),
        "{speeds:?}"
    );
    let thrusts: [f64; 4] = f.get_all("rotor_thrust");
    assert!(thrusts.iter().all(|&t| (t - 5.26 / 4.0).abs() < 1e-9));
    // Inflow: J ≈ 0.8, and the propellers' torque per thrust is larger than in hover.
    let j: [f64; 4] = f.get_all("advance_ratio");
    assert!((0.7..0.9).contains(&j[0]), "{j:?}");
    let q: [f64; 4] = f.get_all("rotor_torque");
    assert!(q[0] / thrusts[0] > 1.5 * 0.0215, "{}", q[0] / thrusts[0]);
}

#[test]
fn model_0_is_the_first_order_lag() {
    let f = Fmu::new("ideal");
    assert_eq!(f.set_int("model", 0), Status::Ok);
    f.set("time_constant", 0.005);
    f.set("initial_thrust", WEIGHT);
    f.set_all("motor_command", &[0.6; 4]);
    // Airspeed has no effect on the ideal model.
    f.set_all("velocity", &[0.0, 0.0, -10.0]);
    assert_eq!(f.init(), Status::Ok);
    assert!((f.get("thrust") - WEIGHT).abs() < 1e-9 * WEIGHT);
    let w0 = f.get("rotor_speed[1]");
    let w_inf = w0 * (0.6 / honghu::HOVER_THROTTLE).sqrt();
    for k in 0..5 {
        f.step(k as f64 * 1e-3, 1e-3);
    }
    let frac = (f.get("rotor_speed[1]") - w0) / (w_inf - w0);
    assert!((frac - (1.0 - (-1.0f64).exp())).abs() < 2e-3, "{frac}");
    assert_eq!(f.get("motor_current[1]"), 0.0);
}

#[test]
fn an_unknown_model_is_refused_by_name() {
    let f = Fmu::new("unknown");
    assert_eq!(f.set_int("model", 2), Status::Error);
    let log = messages_of("unknown");
    assert!(log.iter().any(|m| m.contains("'model' = 2")), "{log:?}");
    // The instance still initializes with the default model.
    assert_eq!(f.init(), Status::Ok);
}

#[test]
fn a_too_stiff_rotor_is_refused_at_initialization() {
    let f = Fmu::new("stiff");
    f.set("rotor_inertia", 1e-7);
    assert_eq!(f.init(), Status::Error);
    let log = messages_of("stiff");
    assert!(
        log.iter()
            .any(|m| m.contains("`rotor_inertia` = 0.0000001") && m.contains("below 1 ms")),
        "{log:?}"
    );
}
