//! Raw `fmi2*` calls on the packaged FMUs, shared by the hardening and fuzz tests: each FMU's
//! variables as its modelDescription.xml declares them, instances driven through the C
//! functions of its shared library, the log messages of every instance, and child runs of the
//! test binary under a watchdog that kills a child whose current call does not return (a hung
//! call cannot be stopped inside the process, and a crash must not take the other units' results
//! with it).

#![allow(dead_code)]

use fmi::fmi2::binding as b;
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char};
use std::io::{BufRead, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock, mpsc};
use std::time::{Duration, Instant};

pub use b::{fmi2Component as Component, fmi2FMUstate as FmuState, fmi2Status as Status};

pub const OK: Status = b::fmi2Status_fmi2OK;
pub const WARNING: Status = b::fmi2Status_fmi2Warning;
pub const ERROR: Status = b::fmi2Status_fmi2Error;
pub const FATAL: Status = b::fmi2Status_fmi2Fatal;
pub const ME: b::fmi2Type = b::fmi2Type_fmi2ModelExchange;
pub const CS: b::fmi2Type = b::fmi2Type_fmi2CoSimulation;

/// The internal steps (RK4 substeps plus samples) one `fmi2DoStep` may take: the export layer's
/// `MAX_STEPS_PER_CALL`, restated so that these tests also build against a layer without it.
pub const MAX_STEPS_PER_CALL: u64 = 100_000;
/// The longest log message any input may produce: echoed values are cut to 200 characters.
pub const MAX_MESSAGE_CHARS: usize = 600;
/// The text of a caught panic in the log (category logStatusFatal).
pub const PANIC_TEXT: &str = "internal error";
/// No single fmi2 call may take longer (generous: a loaded 2-core machine must never reach it).
pub const CALL_LIMIT: Duration = Duration::from_secs(10);
/// A child that reports nothing for this long is stuck outside the watched calls.
const SILENCE_LIMIT: Duration = Duration::from_secs(120);

pub fn status_name(s: Status) -> &'static str {
    ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
        .get(s as usize)
        .copied()
        .unwrap_or("invalid status")
}

// ---- Model description ----

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

pub const TYPES: [Ty; 4] = [Ty::Real, Ty::Integer, Ty::Boolean, Ty::String];

/// One `<ScalarVariable>` with the attributes the tests use.
#[derive(Clone, Debug, Default)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: Option<Ty>,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
    pub description: String,
    pub is_derivative: bool,
}

impl Var {
    pub fn ty(&self) -> Ty {
        self.ty.expect("typed variable")
    }
    pub fn is(&self, causality: &str) -> bool {
        self.causality == causality
    }
    pub fn start_real(&self) -> Option<f64> {
        self.start.as_deref().and_then(|s| s.parse().ok())
    }
}

/// The variables and GUID of a modelDescription.xml.
pub fn parse_model_description(xml: &str) -> (String, Vec<Var>) {
    use quick_xml::events::{BytesStart, Event};
    fn attrs(e: &BytesStart) -> HashMap<String, String> {
        e.attributes()
            .filter_map(Result::ok)
            .map(|a| {
                let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
                (
                    key,
                    a.unescape_value()
                        .map(|v| v.into_owned())
                        .unwrap_or_default(),
                )
            })
            .collect()
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut guid, mut vars) = (String::new(), Vec::<Var>::new());
    let mut in_variable = false;
    loop {
        match reader.read_event().expect("modelDescription.xml parses") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let a = attrs(&e);
                match e.name().as_ref() {
                    b"fmiModelDescription" => guid = a["guid"].clone(),
                    b"ScalarVariable" => {
                        in_variable = true;
                        vars.push(Var {
                            name: a["name"].clone(),
                            vr: a["valueReference"].parse().expect("valueReference"),
                            causality: a.get("causality").cloned().unwrap_or("local".into()),
                            variability: a
                                .get("variability")
                                .cloned()
                                .unwrap_or("continuous".into()),
                            initial: a.get("initial").cloned(),
                            description: a.get("description").cloned().unwrap_or_default(),
                            ..Var::default()
                        });
                    }
                    tag @ (b"Real" | b"Integer" | b"Boolean" | b"String") if in_variable => {
                        let v = vars.last_mut().expect("inside a ScalarVariable");
                        v.ty = Some(match tag {
                            b"Real" => Ty::Real,
                            b"Integer" => Ty::Integer,
                            b"Boolean" => Ty::Boolean,
                            _ => Ty::String,
                        });
                        v.start = a.get("start").cloned();
                        v.min = a.get("min").and_then(|s| s.parse().ok());
                        v.max = a.get("max").and_then(|s| s.parse().ok());
                        v.unit = a.get("unit").cloned();
                        v.is_derivative = a.contains_key("derivative");
                        in_variable = false;
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    (guid, vars)
}

// ---- FMUs and instances ----

/// A packaged FMU, extracted and loaded.
pub struct Fmu {
    pub id: String,
    pub guid: String,
    pub vars: Vec<Var>,
    pub n_states: usize,
    pub resource_uri: String,
    pub resources: PathBuf,
    pub archive: PathBuf,
    pub lib: b::Fmi2Binding,
    import: Fmi2Import,
}

impl Fmu {
    pub fn load(id: &str) -> Fmu {
        install_log_sink();
        let path = fmu_file(id);
        let import: Fmi2Import = fmi::import::from_path(&path)
            .unwrap_or_else(|e| panic!("import {}: {e}", path.display()));
        let archive = import.archive_path().to_path_buf();
        let xml = std::fs::read_to_string(archive.join("modelDescription.xml")).unwrap();
        let (guid, vars) = parse_model_description(&xml);
        let lib = import.binding(id).expect("load the shared library");
        Fmu {
            id: id.to_string(),
            guid,
            n_states: vars.iter().filter(|v| v.is_derivative).count(),
            vars,
            resource_uri: import.canonical_resource_path_string(),
            resources: import.resource_path(),
            archive,
            lib,
            import,
        }
    }

    pub fn var(&self, name: &str) -> &Var {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no variable '{name}'", self.id))
    }

    pub fn has(&self, name: &str) -> bool {
        self.vars.iter().any(|v| v.name == name)
    }

    pub fn vars_where(&self, f: impl Fn(&Var) -> bool) -> Vec<&Var> {
        self.vars.iter().filter(|v| f(v)).collect()
    }

    /// Value references of every Real variable (what a debugger or master may read).
    pub fn real_vrs(&self) -> Vec<u32> {
        self.vars
            .iter()
            .filter(|v| v.ty == Some(Ty::Real))
            .map(|v| v.vr)
            .collect()
    }

    /// Real variables that are outputs.
    pub fn output_vrs(&self) -> Vec<u32> {
        self.vars
            .iter()
            .filter(|v| v.ty == Some(Ty::Real) && v.is("output"))
            .map(|v| v.vr)
            .collect()
    }

    pub fn name_of(&self, ty: Ty, vr: u32) -> &str {
        self.vars
            .iter()
            .find(|v| v.ty == Some(ty) && v.vr == vr)
            .map_or("?", |v| v.name.as_str())
    }

    /// Sample period of a sampled unit (its smallest `*period` parameter), or `None`.
    pub fn sample_period(&self) -> Option<f64> {
        self.vars
            .iter()
            .filter(|v| v.is("parameter") && v.name.ends_with("period"))
            .filter_map(Var::start_real)
            .reduce(f64::min)
    }
}

/// `$CARGO_TARGET_DIR/fmu/<id>.fmu` (or `target/fmu`), written by `cargo xtask fmus`.
pub fn fmu_file(id: &str) -> PathBuf {
    let p = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"))
        .join("fmu")
        .join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

/// Every unit crate under `fmu/units/`, sorted (the list the packager builds).
pub fn units() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fmu/units");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(Result::ok)
        .filter(|e| e.path().join("Cargo.toml").is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(!names.is_empty(), "no unit crates under {}", dir.display());
    names
}

pub fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "")).unwrap()
}

/// A `file://` URI of a local folder.
pub fn file_uri(p: &Path) -> String {
    url::Url::from_directory_path(p)
        .expect("absolute path")
        .to_string()
}

/// One instance, freed on drop. Every method is one raw `fmi2*` call and returns its status.
pub struct Inst<'f> {
    pub fmu: &'f Fmu,
    pub c: Component,
    pub name: String,
    pub kind: b::fmi2Type,
    _callbacks: Box<fmi::fmi2::CallbackFunctions>,
}

static INSTANCE_COUNTER: AtomicU64 = AtomicU64::new(0);

/// An instance name no other instance of this process uses, so its messages are its own.
pub fn unique_name(fmu: &Fmu, purpose: &str) -> String {
    let n = INSTANCE_COUNTER.fetch_add(1, Ordering::Relaxed);
    format!("{}.{purpose}.{n}", fmu.id)
}

impl<'f> Inst<'f> {
    /// `fmi2Instantiate` with everything under the caller's control; `None` when it returns null.
    pub fn instantiate(
        fmu: &'f Fmu,
        kind: b::fmi2Type,
        name: &str,
        guid: Option<&str>,
        resource_uri: Option<&str>,
    ) -> Option<Inst<'f>> {
        let callbacks = Box::new(fmi::fmi2::CallbackFunctions::default());
        let (n, g, r) = (cstring(name), guid.map(cstring), resource_uri.map(cstring));
        let c = unsafe {
            fmu.lib.fmi2Instantiate(
                n.as_ptr(),
                kind,
                g.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
                r.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks as *const _ as *const b::fmi2CallbackFunctions,
                0,
                0,
            )
        };
        (!c.is_null()).then(|| Inst {
            fmu,
            c,
            name: name.to_string(),
            kind,
            _callbacks: callbacks,
        })
    }

    /// An instance of the FMU as packaged (its GUID and resources).
    pub fn new(fmu: &'f Fmu, kind: b::fmi2Type, purpose: &str) -> Inst<'f> {
        let name = unique_name(fmu, purpose);
        Inst::instantiate(fmu, kind, &name, Some(&fmu.guid), Some(&fmu.resource_uri))
            .unwrap_or_else(|| panic!("{}: fmi2Instantiate failed: {:?}", fmu.id, messages(&name)))
    }

    pub fn cs(fmu: &'f Fmu, purpose: &str) -> Inst<'f> {
        Inst::new(fmu, CS, purpose)
    }

    pub fn me(fmu: &'f Fmu, purpose: &str) -> Inst<'f> {
        Inst::new(fmu, ME, purpose)
    }

    pub fn messages(&self) -> Vec<(log::Level, String)> {
        messages(&self.name)
    }

    pub fn setup(&self, start: f64) -> Status {
        self.setup_experiment(false, 0.0, start, false, 0.0)
    }

    pub fn setup_experiment(
        &self,
        tolerance_defined: bool,
        tolerance: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> Status {
        unsafe {
            self.fmu.lib.fmi2SetupExperiment(
                self.c,
                tolerance_defined as i32,
                tolerance,
                start,
                stop_defined as i32,
                stop,
            )
        }
    }

    pub fn enter_init(&self) -> Status {
        unsafe { self.fmu.lib.fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit_init(&self) -> Status {
        unsafe { self.fmu.lib.fmi2ExitInitializationMode(self.c) }
    }

    /// setupExperiment(start) + enter + exit; the first status that is not OK, or OK.
    pub fn init(&self, start: f64) -> Status {
        for s in [self.setup(start), self.enter_init(), self.exit_init()] {
            if s != OK {
                return s;
            }
        }
        OK
    }

    pub fn terminate(&self) -> Status {
        unsafe { self.fmu.lib.fmi2Terminate(self.c) }
    }

    pub fn reset(&self) -> Status {
        unsafe { self.fmu.lib.fmi2Reset(self.c) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { self.fmu.lib.fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let s = unsafe {
            self.fmu
                .lib
                .fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        };
        (s, v)
    }

    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        unsafe {
            self.fmu
                .lib
                .fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }

    pub fn set_real(&self, name: &str, value: f64) -> Status {
        self.set_reals(&[self.fmu.var(name).vr], &[value])
    }

    pub fn get_integers(&self, vrs: &[u32]) -> (Status, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let s = unsafe {
            self.fmu
                .lib
                .fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        };
        (s, v)
    }

    pub fn set_integer(&self, name: &str, value: i32) -> Status {
        let vr = self.fmu.var(name).vr;
        unsafe { self.fmu.lib.fmi2SetInteger(self.c, &vr, 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> Status {
        let vr = self.fmu.var(name).vr;
        let v = value as i32;
        unsafe { self.fmu.lib.fmi2SetBoolean(self.c, &vr, 1, &v) }
    }

    pub fn set_string(&self, name: &str, value: &str) -> Status {
        let vr = self.fmu.var(name).vr;
        let s = cstring(value);
        let p = s.as_ptr();
        unsafe { self.fmu.lib.fmi2SetString(self.c, &vr, 1, &p) }
    }

    /// Set a parameter or input by name from its text (`"1.5"`, `"true"`, a file name).
    pub fn set_text(&self, name: &str, value: &str) -> Status {
        match self.fmu.var(name).ty() {
            Ty::Real => self.set_real(name, value.parse().expect("a number")),
            Ty::Integer => self.set_integer(name, value.parse().expect("an integer")),
            Ty::Boolean => self.set_boolean(name, value == "true"),
            Ty::String => self.set_string(name, value),
        }
    }

    pub fn get_fmu_state(&self, state: &mut FmuState) -> Status {
        unsafe { self.fmu.lib.fmi2GetFMUstate(self.c, state) }
    }

    pub fn set_fmu_state(&self, state: FmuState) -> Status {
        unsafe { self.fmu.lib.fmi2SetFMUstate(self.c, state) }
    }

    pub fn free_fmu_state(&self, state: &mut FmuState) -> Status {
        unsafe { self.fmu.lib.fmi2FreeFMUstate(self.c, state) }
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&self, state: FmuState) -> (Status, Vec<u8>) {
        let mut size = 0usize;
        let s = unsafe {
            self.fmu
                .lib
                .fmi2SerializedFMUstateSize(self.c, state, &mut size)
        };
        if s != OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let s = unsafe {
            self.fmu.lib.fmi2SerializeFMUstate(
                self.c,
                state,
                bytes.as_mut_ptr() as *mut b::fmi2Byte,
                size,
            )
        };
        (s, bytes)
    }

    /// A state taken now and serialized; the in-memory state is freed.
    pub fn state_bytes(&self) -> Vec<u8> {
        let mut state: FmuState = std::ptr::null_mut();
        assert_eq!(self.get_fmu_state(&mut state), OK, "{}", self.name);
        let (s, bytes) = self.serialize(state);
        assert_eq!(s, OK, "{}: serialize {:?}", self.name, self.messages());
        self.free_fmu_state(&mut state);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8], state: &mut FmuState) -> Status {
        unsafe {
            self.fmu.lib.fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const b::fmi2Byte,
                bytes.len(),
                state,
            )
        }
    }

    pub fn enter_event_mode(&self) -> Status {
        unsafe { self.fmu.lib.fmi2EnterEventMode(self.c) }
    }

    pub fn enter_continuous_time_mode(&self) -> Status {
        unsafe { self.fmu.lib.fmi2EnterContinuousTimeMode(self.c) }
    }

    pub fn get_derivatives(&self) -> (Status, Vec<f64>) {
        let mut dx = vec![0.0; self.fmu.n_states];
        let s = unsafe {
            self.fmu
                .lib
                .fmi2GetDerivatives(self.c, dx.as_mut_ptr(), dx.len())
        };
        (s, dx)
    }

    pub fn set_time(&self, t: f64) -> Status {
        unsafe { self.fmu.lib.fmi2SetTime(self.c, t) }
    }

    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories.iter().map(|c| cstring(c)).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            self.fmu
                .lib
                .fmi2SetDebugLogging(self.c, on as i32, ptrs.len(), ptrs.as_ptr())
        }
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { self.fmu.lib.fmi2FreeInstance(self.c) }
    }
}

/// A C string returned by the FMU, copied.
pub fn c_text(p: *const c_char) -> Option<String> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

// ---- Log capture ----

/// The `fmi` crate forwards each instance's FMI logger to `log` (target = instance name).
struct Sink;

/// Messages per instance name.
type Messages = HashMap<String, Vec<(log::Level, String)>>;

static SINK: OnceLock<Mutex<Messages>> = OnceLock::new();

fn sink() -> &'static Mutex<Messages> {
    SINK.get_or_init(Default::default)
}

impl log::Log for Sink {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.module_path() == Some("logger") {
            let mut map = sink().lock().unwrap_or_else(|e| e.into_inner());
            map.entry(record.target().to_string())
                .or_default()
                .push((record.level(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

pub fn install_log_sink() {
    static INIT: OnceLock<()> = OnceLock::new();
    INIT.get_or_init(|| {
        log::set_boxed_logger(Box::new(Sink)).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance called `instance`.
pub fn messages(instance: &str) -> Vec<(log::Level, String)> {
    let map = sink().lock().unwrap_or_else(|e| e.into_inner());
    map.get(instance).cloned().unwrap_or_default()
}

/// Messages logged by `instance`, removed from the capture.
pub fn take_messages(instance: &str) -> Vec<(log::Level, String)> {
    let mut map = sink().lock().unwrap_or_else(|e| e.into_inner());
    map.remove(instance).unwrap_or_default()
}

/// Problems of any message, whatever the call: a caught panic, or a message too long to be
/// anything but an echoed value.
pub fn message_problems(msgs: &[(log::Level, String)]) -> Vec<String> {
    let mut out = Vec::new();
    for (_, m) in msgs {
        if m.contains(PANIC_TEXT) {
            out.push(format!("panic logged: {}", clip(m, 300)));
        }
        let n = m.chars().count();
        if n > MAX_MESSAGE_CHARS {
            out.push(format!("message of {n} characters: {}", clip(m, 120)));
        }
    }
    out
}

/// At most `n` characters of `s`, for failure reports.
pub fn clip(s: &str, n: usize) -> String {
    let mut out: String = s.chars().take(n).collect();
    if s.chars().count() > n {
        out.push('…');
    }
    out
}

// ---- Child runs under a watchdog ----

const CHILD_ENV: &str = "VTOL_FMI_TEST_CHILD";
const MARK: char = '\u{1f}';

/// In a child run started by [`run_children`] for `test`, the argument of that child.
pub fn child_arg(test: &str) -> Option<String> {
    let v = std::env::var(CHILD_ENV).ok()?;
    let (t, arg) = v.split_once('\t')?;
    (t == test).then(|| arg.to_string())
}

fn tell(kind: &str, text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{MARK}{kind} {}", text.replace('\n', " | "));
    let _ = out.flush();
}

/// Run `f`, one fmi2 call (or a few), under the parent's watchdog: in a child run, the parent
/// kills this process and reports `what` if `f` does not return within [`CALL_LIMIT`].
pub fn watched<T>(what: impl FnOnce() -> String, f: impl FnOnce() -> T) -> T {
    let child = std::env::var_os(CHILD_ENV).is_some();
    if child {
        tell("CALL", &what());
    }
    let r = f();
    if child {
        tell("DONE", "");
    }
    r
}

/// Report a failure at once (in a child run; elsewhere it is printed): it reaches the parent
/// even if a later call crashes the process or hangs.
pub fn fail_now(text: &str) {
    if std::env::var_os(CHILD_ENV).is_some() {
        tell("FAIL", text);
    } else {
        println!("FAIL {text}");
    }
}

/// A line for the parent's report (e.g. how many calls ran).
pub fn note(text: &str) {
    tell("NOTE", text);
}

/// What one child found.
#[derive(Debug, Default)]
pub struct ChildReport {
    pub arg: String,
    pub failures: Vec<String>,
    pub notes: Vec<String>,
}

/// Run `body(arg)` in this process if it is the child for `arg`, else start one child run of
/// this test per argument, one after the other, and fail with every child's failures.
pub fn run_children(
    test: &str,
    args: &[String],
    body: fn(&str) -> Vec<String>,
) -> Vec<ChildReport> {
    if let Some(arg) = child_arg(test) {
        for f in body(&arg) {
            tell("FAIL", &f);
        }
        return Vec::new();
    }
    let reports: Vec<ChildReport> = args.iter().map(|a| run_child(test, a)).collect();
    let mut summary = String::new();
    for r in &reports {
        for n in &r.notes {
            println!("{test} [{}] {n}", r.arg);
        }
        if !r.failures.is_empty() {
            summary += &format!("\n[{}] {} failure(s):", r.arg, r.failures.len());
            for f in r.failures.iter().take(12) {
                summary += &format!("\n    {}", clip(f, 400));
            }
            if r.failures.len() > 12 {
                summary += &format!("\n    … and {} more", r.failures.len() - 12);
            }
        }
    }
    assert!(summary.is_empty(), "{test}:{summary}");
    reports
}

fn run_child(test: &str, arg: &str) -> ChildReport {
    let mut report = ChildReport {
        arg: arg.to_string(),
        ..Default::default()
    };
    let mut child = Command::new(std::env::current_exe().expect("test binary"))
        .args([test, "--exact", "--nocapture", "--test-threads", "1"])
        .env(CHILD_ENV, format!("{test}\t{arg}"))
        .env("RUST_BACKTRACE", "0")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start a child run of the test binary");
    let (tx, rx) = mpsc::channel();
    let stdout = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let mut stderr = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        let mut text = Vec::new();
        let _ = stderr.read_to_end(&mut text);
        String::from_utf8_lossy(&text).into_owned()
    });
    let (killed, call) = watch_child(&mut child, &rx, &mut report);
    let status = child.wait().expect("wait for the child");
    let stderr = err_reader.join().unwrap_or_default();
    if !killed && !status.success() {
        use std::os::unix::process::ExitStatusExt;
        let tail: String = {
            let chars: Vec<char> = stderr.chars().collect();
            chars[chars.len().saturating_sub(1500)..].iter().collect()
        };
        report.failures.push(match status.signal() {
            Some(sig) => format!(
                "crashed with signal {sig}{}: {tail}",
                call.map(|(w, _)| format!(" in {w}")).unwrap_or_default()
            ),
            None => format!("child failed ({status}): {tail}"),
        });
    }
    report
}

/// Follow a child's marker lines; kill it when its current call exceeds [`CALL_LIMIT`].
/// Returns whether it was killed, and the call it was in when its output ended.
fn watch_child(
    child: &mut std::process::Child,
    rx: &mpsc::Receiver<String>,
    report: &mut ChildReport,
) -> (bool, Option<(String, Instant)>) {
    let mut call: Option<(String, Instant)> = None;
    let mut last = Instant::now();
    loop {
        let wait = match &call {
            Some((_, t0)) => CALL_LIMIT.saturating_sub(t0.elapsed()),
            None => SILENCE_LIMIT.saturating_sub(last.elapsed()),
        };
        match rx.recv_timeout(wait.max(Duration::from_millis(10))) {
            Ok(line) => {
                last = Instant::now();
                // libtest may print its own text on the same line first.
                let Some(at) = line.find(MARK) else {
                    continue;
                };
                let rest = &line[at + MARK.len_utf8()..];
                let (kind, text) = rest.split_once(' ').unwrap_or((rest, ""));
                match kind {
                    "CALL" => call = Some((text.to_string(), Instant::now())),
                    "DONE" => call = None,
                    "FAIL" => report.failures.push(text.to_string()),
                    "NOTE" => report.notes.push(text.to_string()),
                    _ => {}
                }
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                if let Some((what, t0)) = &call
                    && t0.elapsed() >= CALL_LIMIT
                {
                    report.failures.push(format!(
                        "{what}: did not return within {} s (child killed)",
                        CALL_LIMIT.as_secs()
                    ));
                    let _ = child.kill();
                    return (true, call);
                }
                if call.is_none() && last.elapsed() >= SILENCE_LIMIT {
                    report.failures.push(format!(
                        "no progress for {} s outside the watched calls (child killed)",
                        SILENCE_LIMIT.as_secs()
                    ));
                    let _ = child.kill();
                    return (true, call);
                }
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    (false, call)
}
