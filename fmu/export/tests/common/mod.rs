//! Helpers of the export layer's tests: test units driven through the generic C API
//! (`fmu_export::api`, no shared library), and an importer's logger that records every message
//! with its status and category.

#![allow(dead_code)]

pub mod units;

use fmu_export::ffi::*;
use fmu_export::{Exported, Vr, api};
use std::ffi::{CStr, CString, c_char};
use std::marker::PhantomData;
use std::sync::Mutex;

/// One message as the importer's logger received it.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: Status,
    pub category: String,
    pub text: String,
}

/// `Exported` for a test unit without `export_fmi2!`, so that one test binary can hold several
/// units (the macro also defines the `fmi2*` symbols, once per binary).
#[macro_export]
macro_rules! exported {
    ($unit:ty) => {
        impl fmu_export::Exported for $unit {
            fn description() -> Result<&'static fmu_export::Description, &'static str> {
                static D: std::sync::OnceLock<Result<fmu_export::Description, String>> =
                    std::sync::OnceLock::new();
                D.get_or_init(|| {
                    fmu_export::Description::build(<$unit as fmu_export::Unit>::model_info())
                })
                .as_ref()
                .map_err(|e| e.as_str())
            }
        }
    };
}

type Sink = Mutex<Vec<Message>>;

/// The logger every test instance gets. The layer always passes a complete message and no
/// variadic arguments, so a function with the five fixed parameters receives them as the
/// variadic `fmi2CallbackLogger` would (SysV x86-64 and AArch64 pass a variadic call's fixed
/// arguments as a plain call's).
unsafe extern "C" fn record(
    env: ComponentEnvironment,
    _instance: FmiString,
    status: Status,
    category: FmiString,
    message: FmiString,
) {
    let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    let sink = unsafe { &*(env as *const Sink) };
    sink.lock().unwrap().push(Message {
        status,
        category: text(category),
        // Undo the printf escape a formatting logger would undo.
        text: text(message).replace("%%", "%"),
    });
}

fn callbacks(sink: &Sink) -> CallbackFunctions {
    type Plain =
        unsafe extern "C" fn(ComponentEnvironment, FmiString, Status, FmiString, FmiString);
    CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<Plain, LoggerFn>(record as Plain) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const Sink as ComponentEnvironment,
    }
}

/// One instance of the test unit `U`, freed on drop.
pub struct Fmu<U: Exported> {
    pub c: Component,
    sink: Box<Sink>,
    unit: PhantomData<U>,
}

impl<U: Exported> Fmu<U> {
    /// A fresh instance without a resource location.
    pub fn new(kind: FmiType) -> Self {
        Self::with_resources(kind, None).expect("instantiate")
    }

    /// `fmi2Instantiate` with the unit's GUID; `None` if it returned NULL.
    pub fn with_resources(kind: FmiType, resources: Option<&str>) -> Option<Self> {
        let sink = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&sink);
        let name = CString::new("test").unwrap();
        let guid = CString::new(U::description().unwrap().guid.clone()).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            api::instantiate::<U>(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &cb,
                FALSE,
                TRUE,
            )
        };
        (!c.is_null()).then_some(Fmu {
            c,
            sink,
            unit: PhantomData,
        })
    }

    /// Through initialization; panics unless every call returns OK.
    pub fn init(&self) -> &Self {
        self.init_at(0.0)
    }

    /// Through initialization with the experiment starting at `t0`.
    pub fn init_at(&self, t0: f64) -> &Self {
        unsafe {
            assert_eq!(
                api::setup_experiment::<U>(self.c, FALSE, 0.0, t0, FALSE, 0.0),
                Status::Ok
            );
            assert_eq!(api::enter_initialization_mode::<U>(self.c), Status::Ok);
            assert_eq!(
                api::exit_initialization_mode::<U>(self.c),
                Status::Ok,
                "{:?}",
                self.messages()
            );
        }
        self
    }

    pub fn messages(&self) -> Vec<Message> {
        self.sink.lock().unwrap().clone()
    }

    /// The text of the last message logged.
    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    pub fn clear(&self) {
        self.sink.lock().unwrap().clear();
    }

    pub fn get_status(&self, vr: Vr) -> (Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { api::get_real::<U>(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    pub fn get(&self, vr: Vr) -> f64 {
        let (s, v) = self.get_status(vr);
        assert_eq!(s, Status::Ok, "get {vr}: {:?}", self.messages());
        v
    }

    pub fn get_int(&self, vr: Vr) -> i32 {
        let mut v = 0;
        let s = unsafe { api::get_integer::<U>(self.c, &vr, 1, &mut v) };
        assert_eq!(s, Status::Ok, "get {vr}: {:?}", self.messages());
        v
    }

    pub fn set(&self, vr: Vr, x: f64) -> Status {
        unsafe { api::set_real::<U>(self.c, &vr, 1, &x) }
    }

    pub fn set_bool(&self, vr: Vr, x: bool) -> Status {
        let b = if x { TRUE } else { FALSE };
        unsafe { api::set_boolean::<U>(self.c, &vr, 1, &b) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { api::do_step::<U>(self.c, t, h, TRUE) }
    }

    /// The FMU time as `fmi2GetRealStatus(fmi2LastSuccessfulTime)` reports it.
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        let s = unsafe { api::get_real_status::<U>(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        assert_eq!(s, Status::Ok, "{:?}", self.messages());
        t
    }

    pub fn get_state(&self) -> FmuState {
        let mut s: FmuState = std::ptr::null_mut();
        assert_eq!(
            unsafe { api::get_fmu_state::<U>(self.c, &mut s) },
            Status::Ok
        );
        s
    }

    pub fn serialize(&self, state: FmuState) -> Vec<u8> {
        let mut n = 0usize;
        unsafe {
            assert_eq!(
                api::serialized_fmu_state_size::<U>(self.c, state, &mut n),
                Status::Ok
            );
            let mut bytes = vec![0u8; n];
            assert_eq!(
                api::serialize_fmu_state::<U>(self.c, state, bytes.as_mut_ptr() as *mut Byte, n),
                Status::Ok
            );
            bytes
        }
    }

    /// `fmi2DeSerializeFMUstate` into a new state: the status and the state (null if refused).
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let status = unsafe {
            api::de_serialize_fmu_state::<U>(
                self.c,
                bytes.as_ptr() as *const Byte,
                bytes.len(),
                &mut s,
            )
        };
        (status, s)
    }

    pub fn set_state(&self, state: FmuState) -> Status {
        unsafe { api::set_fmu_state::<U>(self.c, state) }
    }

    pub fn free_state(&self, mut state: FmuState) -> Status {
        unsafe { api::free_fmu_state::<U>(self.c, &mut state) }
    }
}

impl<U: Exported> Drop for Fmu<U> {
    fn drop(&mut self) {
        unsafe { api::free_instance::<U>(self.c) };
    }
}
