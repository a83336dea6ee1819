//! Seeded random fmi2 call sequences over every packaged unit, Co-Simulation and Model Exchange
//! side by side: random functions from the whole FMI 2.0 API in random order, value references
//! valid and invalid of every type, values at the edges of the doubles (NaN, ±inf, ±1e308,
//! denormals), huge, empty and non-UTF-8 strings, null pointers, step sizes of 1e308, NaN, 0 and
//! negative, FMU states got, set, freed, serialized and deserialized (also across the two
//! interfaces and from other units), reset, terminate, free and instantiate again.
//!
//! Asserted for every call: it returns within `CALL_LIMIT` (each unit runs in a child process
//! under a watchdog, which kills it and reports the call); no caught panic and no over-long
//! message is logged; a call the FMI 2.0 state machine does not allow in the instance's state
//! (ME §3.2.3, CS §4.2.4, with the capability flags of the modelDescription), or with arguments
//! the standard or this FMU's documented contract rejects, returns fmi2Error; no Real read with
//! fmi2OK is non-finite. The model of the state machine follows the standard's tables, with this
//! FMU's documented rule that a refused call leaves the state unchanged; after a permitted call
//! that fails while computing (doStep, initialization, an evaluation) the instance may be in the
//! error state, and the model keeps both possibilities until a later status tells them apart.
//!
//! Environment (for longer local runs; CI uses the defaults):
//! - `FMI_FUZZ_SEED`: the base seed (decimal or 0x-hex), default `0x5eed_f022`; each unit's
//!   sequence is seeded from it and the unit's name, so one unit reproduces alone;
//! - `FMI_FUZZ_CALLS`: calls per unit, default `DEFAULT_CALLS`;
//! - `FMI_FUZZ_UNITS`: a comma-separated subset of the units.

mod fmi2_raw;

use fmi2_raw::*;
use rand::prelude::*;
use rand_pcg::Pcg64;
use std::collections::BTreeMap;
use std::ffi::{CString, c_char};
use std::ptr::{null, null_mut};

const TEST: &str = "random_call_sequences_follow_the_fmi2_state_machine";
const DEFAULT_SEED: u64 = 0x5eed_f022;
/// Calls per unit in CI: the 17 units run in well under a minute of CPU in release mode.
const DEFAULT_CALLS: usize = 20_000;
/// A unit's sequence stops after this many failures (the first ones are the informative ones).
const MAX_FAILURES: usize = 40;

// The states of the FMI 2.0 state machines this FMU can be in (it never returns fmi2Discard or
// fmi2Pending, so stepFailed, stepInProgress and stepCanceled are not reachable).
const INSTANTIATED: u8 = 1;
const INIT: u8 = 2;
const EVENT: u8 = 4;
const CONT: u8 = 8;
const STEP: u8 = 16;
const TERMINATED: u8 = 32;
const ERROR_STATE: u8 = 64;
const ALL: u8 = 127;

/// The states an instance of `kind` can be in.
fn universe(kind: u32) -> u8 {
    if kind == ME {
        INSTANTIATED | INIT | EVENT | CONT | TERMINATED | ERROR_STATE
    } else {
        INSTANTIATED | INIT | STEP | TERMINATED | ERROR_STATE
    }
}
const MODE_NAMES: [&str; 7] = [
    "instantiated",
    "initializationMode",
    "eventMode",
    "continuousTimeMode",
    "stepComplete",
    "terminated",
    "error",
];

fn modes_text(bits: u8) -> String {
    let names: Vec<&str> = (0..7)
        .filter(|i| bits & (1 << i) != 0)
        .map(|i| MODE_NAMES[i])
        .collect();
    format!("{{{}}}", names.join(", "))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum F {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominals,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// How often each function is drawn (fmi2Instantiate comes whenever a slot is empty).
const WEIGHTS: [(F, u32); 42] = [
    (F::GetTypesPlatform, 1),
    (F::GetVersion, 1),
    (F::SetDebugLogging, 2),
    (F::FreeInstance, 2),
    (F::SetupExperiment, 6),
    (F::EnterInit, 6),
    (F::ExitInit, 6),
    (F::Terminate, 2),
    (F::Reset, 3),
    (F::GetReal, 14),
    (F::GetInteger, 5),
    (F::GetBoolean, 4),
    (F::GetString, 3),
    (F::SetReal, 16),
    (F::SetInteger, 4),
    (F::SetBoolean, 3),
    (F::SetString, 3),
    (F::GetFmuState, 5),
    (F::SetFmuState, 5),
    (F::FreeFmuState, 3),
    (F::SerializeFmuState, 4),
    (F::DeSerializeFmuState, 5),
    (F::GetDirectionalDerivative, 1),
    (F::EnterEventMode, 4),
    (F::NewDiscreteStates, 4),
    (F::EnterContinuousTimeMode, 4),
    (F::CompletedIntegratorStep, 3),
    (F::SetTime, 5),
    (F::SetContinuousStates, 3),
    (F::GetDerivatives, 5),
    (F::GetEventIndicators, 1),
    (F::GetContinuousStates, 2),
    (F::GetNominals, 1),
    (F::SetRealInputDerivatives, 1),
    (F::GetRealOutputDerivatives, 1),
    (F::DoStep, 20),
    (F::CancelStep, 1),
    (F::GetStatus, 1),
    (F::GetRealStatus, 2),
    (F::GetIntegerStatus, 1),
    (F::GetBooleanStatus, 1),
    (F::GetStringStatus, 1),
];

/// The states in which the standard allows `f` on an instance of `kind` (FMI 2.0 tables of
/// §3.2.3 and §4.2.4); functions of the other interface and functions whose capability flag is
/// false (directional derivatives, input derivatives, output derivatives, asynchronous steps)
/// are allowed nowhere.
fn allowed(f: F, kind: u32) -> u8 {
    let me = kind == ME;
    let only = |on: bool, m: u8| if on { m } else { 0 };
    match f {
        F::GetTypesPlatform | F::GetVersion => ALL,
        F::SetDebugLogging | F::FreeInstance | F::Reset => ALL,
        F::SetupExperiment | F::EnterInit => INSTANTIATED,
        F::ExitInit => INIT,
        F::Terminate => EVENT | CONT | STEP,
        F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => {
            INIT | EVENT | CONT | STEP | TERMINATED | ERROR_STATE
        }
        F::SetReal => INSTANTIATED | INIT | EVENT | CONT | STEP,
        F::SetInteger | F::SetBoolean | F::SetString => INSTANTIATED | INIT | EVENT | STEP,
        F::GetFmuState
        | F::SetFmuState
        | F::FreeFmuState
        | F::SerializeFmuState
        | F::DeSerializeFmuState => ALL,
        F::GetDirectionalDerivative
        | F::SetRealInputDerivatives
        | F::GetRealOutputDerivatives
        | F::CancelStep => 0,
        F::EnterEventMode | F::SetTime => only(me, EVENT | CONT),
        F::NewDiscreteStates | F::EnterContinuousTimeMode => only(me, EVENT),
        F::CompletedIntegratorStep | F::SetContinuousStates => only(me, CONT),
        F::GetEventIndicators | F::GetContinuousStates => {
            only(me, INIT | EVENT | CONT | TERMINATED | ERROR_STATE)
        }
        F::GetDerivatives => only(me, EVENT | CONT | TERMINATED | ERROR_STATE),
        F::GetNominals => only(me, INSTANTIATED | EVENT | CONT | TERMINATED | ERROR_STATE),
        F::DoStep => only(!me, STEP),
        F::GetStatus
        | F::GetRealStatus
        | F::GetIntegerStatus
        | F::GetBooleanStatus
        | F::GetStringStatus => only(!me, STEP | TERMINATED),
    }
}

/// States in which the standard's table is read differently by different implementations:
/// nothing is asserted there. fmi2GetDerivatives in initialization mode: the state-mask
/// transcriptions of the table (fmusdk, the Test-FMUs) exclude it, while §3.2.3 lets the
/// environment inquire state derivatives during initialization (fmi2GetReal footnote 2).
fn unclear(f: F, kind: u32) -> u8 {
    match f {
        F::GetDerivatives if kind == ME => INIT,
        _ => 0,
    }
}

/// Calls whose failure may leave the instance in the error state (they compute).
fn computes(f: F) -> bool {
    matches!(
        f,
        F::ExitInit
            | F::DoStep
            | F::GetReal
            | F::GetInteger
            | F::GetBoolean
            | F::GetDerivatives
            | F::NewDiscreteStates
    )
}

/// The state after `f` returned OK in `mode`.
fn next_mode(f: F, mode: u8, kind: u32) -> u8 {
    match f {
        F::EnterInit => INIT,
        F::ExitInit if kind == ME => EVENT,
        F::ExitInit => STEP,
        F::Terminate => TERMINATED,
        F::Reset => INSTANTIATED,
        F::EnterEventMode => EVENT,
        F::EnterContinuousTimeMode => CONT,
        _ => mode,
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Legality {
    Legal,
    Illegal,
    /// The standard is not explicit (inputs before initialization): nothing asserted.
    Unclear,
}

/// May `v` be set in `mode` (FMI 2.0 footnotes of the fmi2SetXXX rows)?
fn settable(v: &Var, mode: u8) -> Legality {
    use Legality::*;
    if v.variability == "constant" {
        return Illegal;
    }
    let input = v.is("input");
    let tunable = v.is("parameter") && v.variability == "tunable";
    let initial = v.initial.as_deref();
    let yes = |b: bool| if b { Legal } else { Illegal };
    match mode {
        INSTANTIATED if input => Unclear,
        INSTANTIATED if initial.is_none() => Unclear,
        INSTANTIATED => yes(matches!(initial, Some("exact" | "approx"))),
        INIT => yes(input || initial == Some("exact")),
        EVENT | STEP => yes(input || tunable),
        CONT => yes(input && v.variability == "continuous"),
        _ => Illegal,
    }
}

/// An in-memory FMU state held by the test, with what the model knew when it was taken.
#[derive(Clone, Copy)]
struct Held {
    ptr: FmuState,
    modes: u8,
    time: Option<f64>,
}

/// A serialized state and where it came from.
struct Blob {
    bytes: Vec<u8>,
    /// The slot whose instance serialized it, or `None` for another unit.
    slot: Option<usize>,
    modes: u8,
    time: Option<f64>,
}

/// One instance (or none) of the unit for one interface, and the model of its state.
struct Slot<'f> {
    kind: u32,
    inst: Option<Inst<'f>>,
    modes: u8,
    /// The FMU's Co-Simulation time, when the model knows it exactly.
    time: Option<f64>,
    /// The last known time, used for communication points when `time` is unknown.
    guess: f64,
    /// The start time fmi2ExitInitializationMode will set.
    start: f64,
    held: Vec<Held>,
}

struct Fuzzer<'f> {
    fmu: &'f Fmu,
    rng: Pcg64,
    slots: [Slot<'f>; 2],
    blobs: Vec<Blob>,
    fails: Vec<String>,
    /// The last calls (slot, call, status, modes after), shown with a failure.
    recent: std::collections::VecDeque<String>,
    calls: usize,
    statuses: BTreeMap<&'static str, usize>,
    /// Strings a String parameter may take: resource files, paths out of resources/, garbage.
    strings: Vec<String>,
    default_start: f64,
}

fn new_slot<'f>(kind: u32) -> Slot<'f> {
    Slot {
        kind,
        inst: None,
        modes: 0,
        time: None,
        guess: 0.0,
        start: 0.0,
        held: Vec::new(),
    }
}

/// What a random call did, for [`Fuzzer::settle`].
struct Outcome {
    desc: String,
    status: Status,
    /// The arguments are such that the call must fail whatever the state.
    bad_args: bool,
    /// Variables set by the call (their causality decides where setting is allowed).
    set_vars: Vec<Var>,
}

impl<'f> Fuzzer<'f> {
    fn new(fmu: &'f Fmu, seed: u64, foreign: Vec<Vec<u8>>) -> Fuzzer<'f> {
        let mut strings: Vec<String> = std::fs::read_dir(&fmu.resources)
            .map(|d| {
                d.flatten()
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        strings.extend([
            String::new(),
            "../modelDescription.xml".into(),
            "/etc/passwd".into(),
            "/proc/self/environ".into(),
            "/nonexistent/file.csv".into(),
            "file:///nonexistent/x.json".into(),
            "%s%s%s%n%d".into(),
            "a".repeat(1 << 20),
        ]);
        if let Some(f) = strings.first().cloned() {
            strings.push(fmu.resources.join(f).display().to_string());
        }
        let start = fmu.vars.first().map_or(0.0, |_| default_start_time(fmu));
        Fuzzer {
            fmu,
            rng: Pcg64::seed_from_u64(seed),
            slots: [new_slot(CS), new_slot(ME)],
            blobs: foreign
                .into_iter()
                .map(|bytes| Blob {
                    bytes,
                    slot: None,
                    modes: 0,
                    time: None,
                })
                .collect(),
            fails: Vec::new(),
            recent: Default::default(),
            calls: 0,
            statuses: BTreeMap::new(),
            strings,
            default_start: start,
        }
    }

    /// Record a failure and report it at once (a later hang or crash must not lose it).
    fn fail(&mut self, text: String) {
        if self.fails.len() < MAX_FAILURES {
            let recent: Vec<&str> = self.recent.iter().map(String::as_str).collect();
            let line = format!("call {}: {text} (after: {})", self.calls, recent.join("; "));
            fail_now(&line);
            self.fails.push(line);
        }
    }

    fn remember(&mut self, s: usize, desc: &str, status: Status) {
        let text = format!(
            "[{}] {} = {} → {}",
            interface_name(self.slots[s].kind),
            clip(desc, 80),
            status_name(status),
            modes_text(self.slots[s].modes)
        );
        self.recent.push_back(text);
        if self.recent.len() > 5 {
            self.recent.pop_front();
        }
    }

    /// One random call.
    fn step(&mut self) {
        let s = self.rng.random_range(0..2);
        if self.slots[s].inst.is_none() {
            self.instantiate(s);
            return;
        }
        // Mostly a call the standard allows in a state the instance may be in (so sequences
        // get deep into the run), otherwise any function at all.
        let (kind, modes) = (self.slots[s].kind, self.slots[s].modes);
        let guided = self.rng.random_bool(0.6);
        let candidates: Vec<(F, u32)> = WEIGHTS
            .iter()
            .copied()
            .filter(|(f, _)| !guided || (allowed(*f, kind) | unclear(*f, kind)) & modes != 0)
            .collect();
        let f = candidates
            .choose_weighted(&mut self.rng, |(_, w)| *w)
            .map(|(f, _)| *f)
            .unwrap_or(F::Reset);
        self.calls += 1;
        self.call(s, f);
    }
}

fn interface_name(kind: u32) -> &'static str {
    if kind == CS { "CS" } else { "ME" }
}

fn default_start_time(fmu: &Fmu) -> f64 {
    let xml = std::fs::read_to_string(fmu.archive.join("modelDescription.xml")).unwrap();
    xml.split("<DefaultExperiment")
        .nth(1)
        .and_then(|rest| rest.split("startTime=\"").nth(1))
        .and_then(|v| v.split('"').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0)
}

/// The states in a bit set, one by one.
fn bits(modes: u8) -> impl Iterator<Item = u8> {
    (0..7).map(|i| 1u8 << i).filter(move |b| modes & b != 0)
}

impl<'f> Fuzzer<'f> {
    /// Judge a call against the model, then update the model. True when the call succeeded and
    /// was allowed (the caller then records what it produced).
    fn settle(&mut self, s: usize, f: F, o: Outcome) -> bool {
        *self.statuses.entry(status_name(o.status)).or_default() += 1;
        let kind = self.slots[s].kind;
        let before = self.slots[s].modes;
        let (mut unclear_var, mut unclear_mode) = (false, false);
        let legal_in = bits(before)
            .filter(|&m| {
                if unclear(f, kind) & m != 0 {
                    unclear_mode = true;
                    return true;
                }
                if allowed(f, kind) & m == 0 {
                    return false;
                }
                let worst = o.set_vars.iter().map(|v| settable(v, m));
                let l = worst.fold(Legality::Legal, |a, b| match (a, b) {
                    (Legality::Illegal, _) | (_, Legality::Illegal) => Legality::Illegal,
                    (Legality::Unclear, _) | (_, Legality::Unclear) => Legality::Unclear,
                    _ => Legality::Legal,
                });
                unclear_var |= l == Legality::Unclear;
                l != Legality::Illegal
            })
            .fold(0u8, |a, m| a | m);
        let must_fail = o.bad_args || legal_in == 0;
        let name = self.slots[s].inst.as_ref().map(|i| i.name.clone());
        let ok = match o.status {
            OK | WARNING if must_fail => {
                let why = if o.bad_args {
                    "its arguments make"
                } else {
                    "the state makes"
                };
                self.fail(format!(
                    "{} = {} in {}, but {why} it illegal: must be fmi2Error",
                    o.desc,
                    status_name(o.status),
                    modes_text(before)
                ));
                // What the FMU did with an illegal call is unknown: any state, any time.
                let slot = &mut self.slots[s];
                slot.modes = universe(kind);
                slot.time = None;
                false
            }
            OK | WARNING => {
                // An OK in a state where the table is unclear tells nothing: keep every state.
                let from = if unclear_mode { before } else { legal_in };
                let slot = &mut self.slots[s];
                slot.modes = bits(from).fold(0, |a, m| a | next_mode(f, m, kind));
                true
            }
            ERROR => {
                if !must_fail && !unclear_var && !unclear_mode && computes(f) {
                    self.slots[s].modes |= ERROR_STATE;
                }
                false
            }
            other => {
                self.fail(format!(
                    "{} = {}: never an expected status",
                    o.desc,
                    status_name(other)
                ));
                false
            }
        };
        if let Some(name) = name {
            for p in message_problems(&take_messages(&name)) {
                self.fail(format!("{}: {p}", o.desc));
            }
        }
        self.remember(s, &o.desc, o.status);
        ok
    }

    /// May a Real read with fmi2OK be checked for finiteness? Not in the error state, where the
    /// standard allows reads for debugging only.
    fn finite_required(&self, s: usize) -> bool {
        self.slots[s].modes & ERROR_STATE == 0
    }

    fn check_finite(&mut self, s: usize, desc: &str, what: &[(String, f64)]) {
        if !self.finite_required(s) {
            return;
        }
        if let Some((name, x)) = what.iter().find(|(_, x)| !x.is_finite()) {
            self.fail(format!("{desc}: '{name}' = {x} read with fmi2OK"));
        }
    }

    fn inst(&self, s: usize) -> &Inst<'f> {
        self.slots[s].inst.as_ref().expect("an instance")
    }

    fn outcome(desc: String, status: Status, bad_args: bool) -> Outcome {
        Outcome {
            desc,
            status,
            bad_args,
            set_vars: Vec::new(),
        }
    }

    /// Run one fmi2 call under the watchdog.
    fn watch<T>(&self, s: usize, desc: &str, f: impl FnOnce(&Inst<'f>) -> T) -> T {
        let inst = self.inst(s);
        watched(
            || format!("{} {}: {desc}", self.fmu.id, inst.name),
            || f(inst),
        )
    }

    fn call(&mut self, s: usize, f: F) {
        match f {
            F::GetTypesPlatform | F::GetVersion => self.platform_and_version(f),
            F::SetDebugLogging => self.set_debug_logging(s),
            F::FreeInstance => self.free_instance(s),
            F::SetupExperiment => self.setup_experiment(s),
            F::EnterInit | F::ExitInit | F::Terminate | F::Reset => self.lifecycle(s, f),
            F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => self.get_values(s, f),
            F::SetReal | F::SetInteger | F::SetBoolean | F::SetString => self.set_values(s, f),
            F::GetFmuState => self.get_state(s),
            F::SetFmuState => self.set_state(s),
            F::FreeFmuState => self.free_state(s),
            F::SerializeFmuState => self.serialize_state(s),
            F::DeSerializeFmuState => self.deserialize_state(s),
            F::EnterEventMode | F::EnterContinuousTimeMode => self.lifecycle(s, f),
            F::NewDiscreteStates | F::CompletedIntegratorStep => self.event_calls(s, f),
            F::SetTime => self.set_time(s),
            F::SetContinuousStates => self.set_continuous_states(s),
            F::GetDerivatives | F::GetEventIndicators | F::GetContinuousStates | F::GetNominals => {
                self.get_arrays(s, f)
            }
            F::DoStep => self.do_step(s),
            F::GetStatus
            | F::GetRealStatus
            | F::GetIntegerStatus
            | F::GetBooleanStatus
            | F::GetStringStatus => self.status(s, f),
            F::GetDirectionalDerivative
            | F::SetRealInputDerivatives
            | F::GetRealOutputDerivatives
            | F::CancelStep => self.unsupported(s, f),
        }
    }

    fn platform_and_version(&mut self, f: F) {
        let lib = &self.fmu.lib;
        let (got, want) = unsafe {
            match f {
                F::GetTypesPlatform => (c_text(lib.fmi2GetTypesPlatform()), "default"),
                _ => (c_text(lib.fmi2GetVersion()), "2.0"),
            }
        };
        if got.as_deref() != Some(want) {
            self.fail(format!("{f:?} = {got:?}, must be {want:?}"));
        }
    }

    fn instantiate(&mut self, s: usize) {
        self.calls += 1;
        let kind = self.slots[s].kind;
        let fmu = self.fmu;
        let name = unique_name(fmu, if kind == CS { "cs" } else { "me" });
        let variant = self.rng.random_range(0..100);
        let (guid, resources, ty, must_fail) = match variant {
            0..5 => (
                Some("{00000000-0000-0000-0000-000000000000}".to_string()),
                Some(fmu.resource_uri.clone()),
                kind,
                true,
            ),
            5..8 => (None, Some(fmu.resource_uri.clone()), kind, true),
            8..11 => (
                Some(fmu.guid.clone()),
                Some(fmu.resource_uri.clone()),
                7,
                true,
            ),
            11..14 => (Some(fmu.guid.clone()), None, kind, false),
            14..16 => (
                Some(fmu.guid.clone()),
                Some("not a URI at all".into()),
                kind,
                false,
            ),
            _ => (
                Some(fmu.guid.clone()),
                Some(fmu.resource_uri.clone()),
                kind,
                false,
            ),
        };
        let desc = format!("fmi2Instantiate(type {ty}, GUID {guid:?}, resources {resources:?})");
        let inst = watched(
            || format!("{} {name}: {desc}", fmu.id),
            || Inst::instantiate(fmu, ty, &name, guid.as_deref(), resources.as_deref()),
        );
        for p in message_problems(&take_messages(&name)) {
            self.fail(format!("{desc}: {p}"));
        }
        match inst {
            Some(_) if must_fail => self.fail(format!("{desc} returned an instance")),
            Some(i) if ty == kind => {
                let slot = &mut self.slots[s];
                *slot = new_slot(kind);
                slot.inst = Some(i);
                slot.modes = INSTANTIATED;
                slot.start = self.default_start;
            }
            _ => {}
        }
    }

    /// Free the held states (fmi2FreeFMUstate, as the standard asks before freeing) and the
    /// instance.
    fn free_instance(&mut self, s: usize) {
        while let Some(mut h) = self.slots[s].held.pop() {
            let status = self.watch(s, "fmi2FreeFMUstate before fmi2FreeInstance", |i| {
                i.free_fmu_state(&mut h.ptr)
            });
            let o = Self::outcome("fmi2FreeFMUstate (own state)".into(), status, false);
            self.settle(s, F::FreeFmuState, o);
        }
        let inst = self.slots[s].inst.take().expect("an instance");
        let name = inst.name.clone();
        watched(
            || format!("{} {name}: fmi2FreeInstance", self.fmu.id),
            || drop(inst),
        );
        for p in message_problems(&take_messages(&name)) {
            self.fail(format!("fmi2FreeInstance: {p}"));
        }
        self.slots[s] = new_slot(self.slots[s].kind);
    }

    fn set_debug_logging(&mut self, s: usize) {
        let mut names: Vec<String> = log_categories()
            .into_iter()
            .filter(|_| self.rng.random_bool(0.3))
            .collect();
        let mut unclear = false;
        if self.rng.random_bool(0.1) {
            names.push(
                ["logNothing", ""]
                    .choose(&mut self.rng)
                    .unwrap()
                    .to_string(),
            );
            unclear = true;
        }
        let on = self.rng.random_bool(0.6) as i32;
        let owned: Vec<CString> = names.iter().map(|n| cstring(n)).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        let null_array = self.rng.random_bool(0.1);
        let n = ptrs.len();
        let desc = format!(
            "fmi2SetDebugLogging({on}, {names:?}{})",
            if null_array { ", null array" } else { "" }
        );
        let status = self.watch(s, &desc, |i| unsafe {
            let p = if null_array { null() } else { ptrs.as_ptr() };
            i.fmu.lib.fmi2SetDebugLogging(i.c, on, n, p)
        });
        if unclear && status == ERROR {
            *self.statuses.entry("Error").or_default() += 1;
            return;
        }
        let o = Self::outcome(desc, status, null_array && n > 0);
        self.settle(s, F::SetDebugLogging, o);
    }

    fn setup_experiment(&mut self, s: usize) {
        let r = &mut self.rng;
        let start = *[0.0, 0.0, 0.0, 0.5, -2.0, 1e6, f64::NAN, f64::INFINITY]
            .choose(r)
            .unwrap();
        let stop = *[
            start + 10.0,
            start + 1e-3,
            start,
            start - 1.0,
            f64::NAN,
            f64::INFINITY,
        ]
        .choose(r)
        .unwrap();
        let tolerance = *[1e-6, 1e-4, f64::NAN, -1.0].choose(r).unwrap();
        let (tol_def, stop_def) = (r.random_bool(0.5), r.random_bool(0.5));
        let bad = !start.is_finite()
            || (stop_def && !(stop.is_finite() && stop >= start))
            || (tol_def && (tolerance.is_nan() || tolerance < 0.0));
        let desc =
            format!("fmi2SetupExperiment({tol_def}, {tolerance}, {start}, {stop_def}, {stop})");
        let status = self.watch(s, &desc, |i| {
            i.setup_experiment(tol_def, tolerance, start, stop_def, stop)
        });
        if self.settle(s, F::SetupExperiment, Self::outcome(desc, status, bad)) {
            self.slots[s].start = start;
        }
    }

    fn lifecycle(&mut self, s: usize, f: F) {
        let desc = format!("fmi2{f:?}");
        let status = self.watch(s, &desc, |i| match f {
            F::EnterInit => i.enter_init(),
            F::ExitInit => i.exit_init(),
            F::Terminate => i.terminate(),
            F::Reset => i.reset(),
            F::EnterEventMode => i.enter_event_mode(),
            _ => i.enter_continuous_time_mode(),
        });
        if self.settle(s, f, Self::outcome(desc, status, false)) {
            let slot = &mut self.slots[s];
            match f {
                F::ExitInit => {
                    slot.time = Some(slot.start);
                    slot.guess = slot.start;
                }
                F::Reset => {
                    slot.time = None;
                    slot.start = self.default_start;
                }
                _ => {}
            }
        }
    }
}

fn log_categories() -> Vec<String> {
    [
        "logEvents",
        "logStatusWarning",
        "logStatusError",
        "logStatusFatal",
        "logAll",
    ]
    .map(String::from)
    .to_vec()
}

/// Doubles at the edges: non-finite, overflowing, denormal, signed zero.
const SPECIAL_REALS: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN,
    5e-324,
    -5e-324,
    1e-300,
    0.0,
    -0.0,
    1e300,
    -1e9,
];

impl<'f> Fuzzer<'f> {
    fn vars_of(&self, ty: Ty) -> Vec<&'f Var> {
        let fmu: &'f Fmu = self.fmu;
        fmu.vars.iter().filter(|v| v.ty == Some(ty)).collect()
    }

    /// Value references for a call on type `ty`: mostly valid, some of another type or none at
    /// all. Returns them with the variables they name (`None`: invalid for `ty`).
    fn random_vrs(&mut self, ty: Ty) -> Vec<(u32, Option<&'f Var>)> {
        let vars = self.vars_of(ty);
        let n = *[0usize, 1, 1, 1, 1, 1, 2, 3, 5]
            .choose(&mut self.rng)
            .unwrap();
        let max_vr = self.fmu.vars.iter().map(|v| v.vr).max().unwrap_or(0);
        (0..n)
            .map(|_| {
                if !vars.is_empty() && self.rng.random_bool(0.9) {
                    let v = *vars.choose(&mut self.rng).unwrap();
                    return (v.vr, Some(v));
                }
                let vr = match self.rng.random_range(0..3) {
                    0 => u32::MAX,
                    1 => max_vr + self.rng.random_range(1..100),
                    _ => self.fmu.vars.choose(&mut self.rng).map_or(0, |v| v.vr),
                };
                (vr, vars.iter().find(|v| v.vr == vr).copied())
            })
            .collect()
    }

    /// A Real for `v`, and whether setting it must be refused (not finite, or outside its range).
    fn random_real(&mut self, v: Option<&Var>) -> (f64, bool) {
        let start = v.and_then(Var::start_real).unwrap_or(0.0);
        let (lo, hi) = (v.and_then(|v| v.min), v.and_then(|v| v.max));
        let x = match self.rng.random_range(0..100) {
            0..60 => {
                let g: f64 = self.rng.random_range(-1.0..1.0);
                let near = start * (1.0 + 0.05 * g) + 0.05 * self.rng.random_range(-1.0..1.0);
                near.clamp(lo.unwrap_or(f64::MIN), hi.unwrap_or(f64::MAX))
            }
            60..70 => match (lo, hi) {
                (Some(a), Some(b)) if a.is_finite() && b.is_finite() && a < b => {
                    self.rng.random_range(a..=b)
                }
                _ => start,
            },
            70..75 => *[lo.unwrap_or(start), hi.unwrap_or(start)]
                .choose(&mut self.rng)
                .unwrap(),
            _ => *SPECIAL_REALS.choose(&mut self.rng).unwrap(),
        };
        let bad = !x.is_finite() || lo.is_some_and(|l| x < l) || hi.is_some_and(|h| x > h);
        (x, bad)
    }

    fn random_integer(&mut self, v: Option<&Var>) -> (i32, bool) {
        let start: i32 = v
            .and_then(|v| v.start.as_deref()?.parse().ok())
            .unwrap_or(0);
        let x = match self.rng.random_range(0..10) {
            0..4 => start,
            4..6 => start.saturating_add(self.rng.random_range(-2..=2)),
            6 => i32::MIN,
            7 => i32::MAX,
            _ => self.rng.random_range(-1000..1000),
        };
        let (lo, hi) = (v.and_then(|v| v.min), v.and_then(|v| v.max));
        let bad = lo.is_some_and(|l| f64::from(x) < l) || hi.is_some_and(|h| f64::from(x) > h);
        (x, bad)
    }

    /// A string for a String parameter: a resource, a path out of resources/, a format string,
    /// 1 MB, random bytes (not always UTF-8), or the empty string.
    fn random_string(&mut self) -> CString {
        if self.rng.random_bool(0.2) {
            let n = self.rng.random_range(1..40);
            let bytes: Vec<u8> = (0..n).map(|_| self.rng.random_range(1..=255u8)).collect();
            return CString::new(bytes).unwrap();
        }
        cstring(self.strings.choose(&mut self.rng).unwrap())
    }

    fn get_values(&mut self, s: usize, f: F) {
        let ty = match f {
            F::GetReal => Ty::Real,
            F::GetInteger => Ty::Integer,
            F::GetBoolean => Ty::Boolean,
            _ => Ty::String,
        };
        let refs = self.random_vrs(ty);
        let vrs: Vec<u32> = refs.iter().map(|(vr, _)| *vr).collect();
        let nulls = self.rng.random_bool(0.05);
        let n = vrs.len();
        let bad = refs.iter().any(|(_, v)| v.is_none()) || (nulls && n > 0);
        let desc = format!(
            "fmi2Get{ty:?}({vrs:?}{})",
            if nulls { ", null arrays" } else { "" }
        );
        let mut reals = vec![0.0f64; n];
        let mut ints = vec![0i32; n];
        let mut strs: Vec<*const c_char> = vec![null(); n];
        let mut copied: Vec<Option<String>> = Vec::new();
        let status = self.watch(s, &desc, |i| unsafe {
            let (lib, c) = (&i.fmu.lib, i.c);
            let vp = if nulls { null() } else { vrs.as_ptr() };
            let r = match ty {
                Ty::Real => lib.fmi2GetReal(
                    c,
                    vp,
                    n,
                    if nulls {
                        null_mut()
                    } else {
                        reals.as_mut_ptr()
                    },
                ),
                Ty::Integer => {
                    lib.fmi2GetInteger(c, vp, n, if nulls { null_mut() } else { ints.as_mut_ptr() })
                }
                Ty::Boolean => {
                    lib.fmi2GetBoolean(c, vp, n, if nulls { null_mut() } else { ints.as_mut_ptr() })
                }
                Ty::String => {
                    lib.fmi2GetString(c, vp, n, if nulls { null_mut() } else { strs.as_mut_ptr() })
                }
            };
            // The strings live until the next call on the instance: copy them now.
            copied = strs.iter().map(|&p| c_text(p)).collect();
            r
        });
        let check = self.finite_required(s);
        if !self.settle(s, f, Self::outcome(desc.clone(), status, bad)) {
            return;
        }
        match ty {
            Ty::Real if check => {
                let named: Vec<(String, f64)> = refs
                    .iter()
                    .zip(&reals)
                    .map(|((vr, _), x)| (self.fmu.name_of(Ty::Real, *vr).to_string(), *x))
                    .collect();
                self.check_finite(s, &desc, &named);
            }
            Ty::Boolean if ints.iter().any(|b| *b != 0 && *b != 1) => {
                self.fail(format!(
                    "{desc}: Booleans {ints:?} are not fmi2True/fmi2False"
                ));
            }
            Ty::String if copied.iter().any(Option::is_none) => {
                self.fail(format!("{desc}: a null string with fmi2OK"));
            }
            _ => {}
        }
    }

    fn set_values(&mut self, s: usize, f: F) {
        let ty = match f {
            F::SetReal => Ty::Real,
            F::SetInteger => Ty::Integer,
            F::SetBoolean => Ty::Boolean,
            _ => Ty::String,
        };
        let refs = self.random_vrs(ty);
        let vrs: Vec<u32> = refs.iter().map(|(vr, _)| *vr).collect();
        let n = vrs.len();
        let nulls = self.rng.random_bool(0.04);
        let mut bad = refs.iter().any(|(_, v)| v.is_none()) || (nulls && n > 0);
        let (mut reals, mut ints, mut strings) = (Vec::new(), Vec::new(), Vec::new());
        for (_, v) in &refs {
            match ty {
                Ty::Real => {
                    let (x, b) = self.random_real(*v);
                    reals.push(x);
                    bad |= b;
                }
                Ty::Integer => {
                    let (x, b) = self.random_integer(*v);
                    ints.push(x);
                    bad |= b;
                }
                Ty::Boolean => ints.push(*[0, 1, 1, 0, 2, -1].choose(&mut self.rng).unwrap()),
                Ty::String => strings.push(self.random_string()),
            }
        }
        let mut ptrs: Vec<*const c_char> = strings.iter().map(|c| c.as_ptr()).collect();
        if ty == Ty::String && n > 0 && self.rng.random_bool(0.05) {
            ptrs[0] = null();
            bad = true;
        }
        let shown: Vec<String> = match ty {
            Ty::Real => reals.iter().map(|x| format!("{x:e}")).collect(),
            Ty::String => strings
                .iter()
                .map(|c| clip(&c.to_string_lossy(), 40))
                .collect(),
            _ => ints.iter().map(|x| x.to_string()).collect(),
        };
        let desc = format!(
            "fmi2Set{ty:?}({vrs:?}, {shown:?}{})",
            if nulls { ", null arrays" } else { "" }
        );
        let status = self.watch(s, &desc, |i| unsafe {
            let (lib, c) = (&i.fmu.lib, i.c);
            let vp = if nulls { null() } else { vrs.as_ptr() };
            match ty {
                Ty::Real => lib.fmi2SetReal(c, vp, n, if nulls { null() } else { reals.as_ptr() }),
                Ty::Integer => {
                    lib.fmi2SetInteger(c, vp, n, if nulls { null() } else { ints.as_ptr() })
                }
                Ty::Boolean => {
                    lib.fmi2SetBoolean(c, vp, n, if nulls { null() } else { ints.as_ptr() })
                }
                Ty::String => {
                    lib.fmi2SetString(c, vp, n, if nulls { null() } else { ptrs.as_ptr() })
                }
            }
        });
        let mut o = Self::outcome(desc, status, bad);
        o.set_vars = refs.iter().filter_map(|(_, v)| v.cloned()).collect();
        self.settle(s, f, o);
    }
}

impl<'f> Fuzzer<'f> {
    fn other(s: usize) -> usize {
        1 - s
    }

    fn get_state(&mut self, s: usize) {
        let held = self.slots[s].held.len();
        let (update, null_arg) = (
            held > 0 && self.rng.random_bool(0.2),
            self.rng.random_bool(0.05),
        );
        let which = if update {
            self.rng.random_range(0..held)
        } else {
            0
        };
        let mut ptr: FmuState = if update {
            self.slots[s].held[which].ptr
        } else {
            null_mut()
        };
        let desc = format!(
            "fmi2GetFMUstate({})",
            if null_arg {
                "null"
            } else if update {
                "update a held state"
            } else {
                "new"
            }
        );
        let status = self.watch(s, &desc, |i| unsafe {
            i.fmu
                .lib
                .fmi2GetFMUstate(i.c, if null_arg { null_mut() } else { &mut ptr })
        });
        let (modes, time) = (self.slots[s].modes, self.slots[s].time);
        if self.settle(s, F::GetFmuState, Self::outcome(desc, status, null_arg)) {
            let h = Held { ptr, modes, time };
            if update {
                self.slots[s].held[which] = h;
            } else if !ptr.is_null() {
                self.slots[s].held.push(h);
            }
        }
        if self.slots[s].held.len() > 6 {
            let mut h = self.slots[s].held.remove(0);
            let status = self.watch(s, "fmi2FreeFMUstate (oldest)", |i| {
                i.free_fmu_state(&mut h.ptr)
            });
            self.settle(
                s,
                F::FreeFmuState,
                Self::outcome("fmi2FreeFMUstate (oldest)".into(), status, false),
            );
        }
    }

    /// A held state: of this instance (true) or of the other interface's instance (false).
    fn pick_held(&mut self, s: usize) -> Option<(usize, usize)> {
        let own = !self.slots[s].held.is_empty() && self.rng.random_bool(0.85);
        let from = if own { s } else { Self::other(s) };
        let n = self.slots[from].held.len();
        (n > 0).then(|| (from, self.rng.random_range(0..n)))
    }

    fn set_state(&mut self, s: usize) {
        let pick = self.pick_held(s);
        let ptr = pick.map_or(null_mut(), |(f, k)| self.slots[f].held[k].ptr);
        let foreign = pick.is_some_and(|(f, _)| f != s);
        let desc = format!(
            "fmi2SetFMUstate({})",
            match pick {
                None => "null".to_string(),
                Some((f, _)) if f == s => "own state".into(),
                Some(_) => "a state of the other interface".into(),
            }
        );
        let status = self.watch(s, &desc, |i| i.set_fmu_state(ptr));
        if self.settle(
            s,
            F::SetFmuState,
            Self::outcome(desc, status, pick.is_none() || foreign),
        ) && let Some((f, k)) = pick
        {
            let h = self.slots[f].held[k];
            let slot = &mut self.slots[s];
            // The state carries its mode (and time) with it; the model keeps both possibilities.
            slot.modes |= h.modes;
            slot.time = h.time;
            if let Some(t) = h.time {
                slot.guess = t;
            }
        }
    }

    fn free_state(&mut self, s: usize) {
        let pick = self.pick_held(s);
        let mut ptr = pick.map_or(null_mut(), |(f, k)| self.slots[f].held[k].ptr);
        let foreign = pick.is_some_and(|(f, _)| f != s);
        let desc = format!(
            "fmi2FreeFMUstate({})",
            match pick {
                None => "a null state: ignored",
                Some((f, _)) if f == s => "own state",
                Some(_) => "a state of the other interface",
            }
        );
        let status = self.watch(s, &desc, |i| i.free_fmu_state(&mut ptr));
        let ok = self.settle(
            s,
            F::FreeFmuState,
            Self::outcome(desc.clone(), status, foreign),
        );
        if let Some((f, k)) = pick {
            if ok && !ptr.is_null() {
                self.fail(format!(
                    "{desc} = OK but the state pointer was not set to null"
                ));
            }
            if ptr.is_null() {
                // Freed (rightly or not): the handle is gone.
                self.slots[f].held.remove(k);
            }
        }
    }

    fn serialize_state(&mut self, s: usize) {
        let pick = self.pick_held(s).filter(|(f, _)| *f == s);
        let variant = self.rng.random_range(0..10);
        let ptr = pick.map_or(null_mut(), |(f, k)| self.slots[f].held[k].ptr);
        let desc = format!(
            "fmi2SerializedFMUstateSize + fmi2SerializeFMUstate({}{})",
            if pick.is_some() { "own state" } else { "null" },
            if variant == 0 {
                ", buffer one byte short"
            } else {
                ""
            }
        );
        let mut bytes = Vec::new();
        let status = self.watch(s, &desc, |i| unsafe {
            let mut size = 0usize;
            let r = i.fmu.lib.fmi2SerializedFMUstateSize(i.c, ptr, &mut size);
            if r != OK {
                return r;
            }
            let size = if variant == 0 {
                size.saturating_sub(1)
            } else {
                size
            };
            bytes = vec![0u8; size];
            i.fmu
                .lib
                .fmi2SerializeFMUstate(i.c, ptr, bytes.as_mut_ptr() as *mut c_char, size)
        });
        let bad = pick.is_none() || variant == 0;
        if self.settle(s, F::SerializeFmuState, Self::outcome(desc, status, bad))
            && let Some((f, k)) = pick
        {
            let h = self.slots[f].held[k];
            self.blobs.push(Blob {
                bytes,
                slot: Some(s),
                modes: h.modes,
                time: h.time,
            });
            if self.blobs.len() > 12 {
                self.blobs
                    .remove(self.rng.random_range(0..self.blobs.len()));
            }
        }
    }

    /// Bytes to deserialize: a blob of this instance's interface, of the other one or of another
    /// unit, a corrupted one, or random bytes. Returns (bytes, blob if usable, label).
    fn random_bytes(&mut self, s: usize) -> (Vec<u8>, Option<usize>, String) {
        let n = self.blobs.len();
        let k = (n > 0).then(|| self.rng.random_range(0..n));
        match (self.rng.random_range(0..10), k) {
            (0..6, Some(k)) => {
                let b = &self.blobs[k];
                let label = match b.slot {
                    Some(o) if o == s => "a state of this interface",
                    Some(_) => "a state of the other interface",
                    None => "a state of another unit",
                };
                let usable = (b.slot == Some(s)).then_some(k);
                (b.bytes.clone(), usable, label.into())
            }
            (6..8, Some(k)) if !self.blobs[k].bytes.is_empty() => {
                let mut v = self.blobs[k].bytes.clone();
                let p = self.rng.random_range(0..v.len());
                let how = match self.rng.random_range(0..3) {
                    0 => {
                        v[p] ^= 1 << self.rng.random_range(0..8);
                        format!("bit flipped at byte {p}")
                    }
                    1 => {
                        v.truncate(p);
                        format!("truncated to {p} bytes")
                    }
                    _ => {
                        v.push(self.rng.random());
                        "one byte appended".into()
                    }
                };
                (v, None, format!("a state with a {how}"))
            }
            _ => {
                let len = self.rng.random_range(0..300);
                let v: Vec<u8> = (0..len).map(|_| self.rng.random()).collect();
                (v, None, format!("{len} random bytes"))
            }
        }
    }

    fn deserialize_state(&mut self, s: usize) {
        let (bytes, usable, label) = self.random_bytes(s);
        let held = self.slots[s].held.len();
        let reuse = held > 0 && self.rng.random_bool(0.2);
        let which = if reuse {
            self.rng.random_range(0..held)
        } else {
            0
        };
        let mut ptr: FmuState = if reuse {
            self.slots[s].held[which].ptr
        } else {
            null_mut()
        };
        let desc = format!("fmi2DeSerializeFMUstate({label}, {} bytes)", bytes.len());
        let status = self.watch(s, &desc, |i| i.deserialize(&bytes, &mut ptr));
        self.settle(
            s,
            F::DeSerializeFmuState,
            Self::outcome(desc, status, usable.is_none()),
        );
        if status == OK && !ptr.is_null() {
            let unknown = (universe(self.slots[s].kind), None);
            let (modes, time) =
                usable.map_or(unknown, |k| (self.blobs[k].modes, self.blobs[k].time));
            let h = Held { ptr, modes, time };
            if reuse {
                self.slots[s].held[which] = h;
            } else {
                self.slots[s].held.push(h);
            }
        } else if reuse && ptr != self.slots[s].held[which].ptr {
            // Refused, but the handle passed in changed: it is no longer the held state.
            self.fail(
                "fmi2DeSerializeFMUstate refused the bytes but replaced the state handle".into(),
            );
            self.slots[s].held.remove(which);
        }
    }
}

impl<'f> Fuzzer<'f> {
    fn event_calls(&mut self, s: usize, f: F) {
        let null_arg = self.rng.random_bool(0.1);
        let desc = format!("fmi2{f:?}({})", if null_arg { "null" } else { "…" });
        let mut info = fmi::fmi2::binding::fmi2EventInfo::default();
        let (mut enter, mut terminate) = (0, 0);
        let status = self.watch(s, &desc, |i| unsafe {
            let lib = &i.fmu.lib;
            match (f, null_arg) {
                (F::NewDiscreteStates, false) => lib.fmi2NewDiscreteStates(i.c, &mut info),
                (F::NewDiscreteStates, true) => lib.fmi2NewDiscreteStates(i.c, null_mut()),
                (_, false) => lib.fmi2CompletedIntegratorStep(i.c, 1, &mut enter, &mut terminate),
                (_, true) => lib.fmi2CompletedIntegratorStep(i.c, 1, null_mut(), null_mut()),
            }
        });
        let check = self.finite_required(s);
        if self.settle(s, f, Self::outcome(desc.clone(), status, null_arg))
            && f == F::NewDiscreteStates
            && check
            && info.nextEventTimeDefined != 0
            && !info.nextEventTime.is_finite()
        {
            self.fail(format!(
                "{desc}: nextEventTime = {} with fmi2OK",
                info.nextEventTime
            ));
        }
    }

    fn set_time(&mut self, s: usize) {
        let t = *[
            0.0,
            1e-3,
            0.01,
            0.5,
            2.0,
            1e9,
            1e308,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]
        .choose(&mut self.rng)
        .unwrap();
        let desc = format!("fmi2SetTime({t})");
        let status = self.watch(s, &desc, |i| i.set_time(t));
        self.settle(s, F::SetTime, Self::outcome(desc, status, !t.is_finite()));
    }

    /// The sizes of an array argument: right, wrong, and null with a length.
    fn array_arguments(&mut self, right: usize) -> (usize, bool, bool) {
        match self.rng.random_range(0..10) {
            0 => (right + 1, false, true),
            1 if right > 0 => (right - 1, false, true),
            2 => (right.max(1), true, true),
            _ => (right, false, false),
        }
    }

    fn set_continuous_states(&mut self, s: usize) {
        let (n, nulls, mut bad) = self.array_arguments(self.fmu.n_states);
        let x: Vec<f64> = (0..n)
            .map(|_| {
                if self.rng.random_bool(0.03) {
                    *SPECIAL_REALS.choose(&mut self.rng).unwrap()
                } else {
                    self.rng.random_range(-2.0..2.0)
                }
            })
            .collect();
        bad |= x.iter().any(|v| !v.is_finite());
        let desc = format!(
            "fmi2SetContinuousStates({}{n} values)",
            if nulls { "null, " } else { "" }
        );
        let status = self.watch(s, &desc, |i| unsafe {
            i.fmu
                .lib
                .fmi2SetContinuousStates(i.c, if nulls { null() } else { x.as_ptr() }, n)
        });
        self.settle(s, F::SetContinuousStates, Self::outcome(desc, status, bad));
    }

    fn get_arrays(&mut self, s: usize, f: F) {
        let right = if f == F::GetEventIndicators {
            0
        } else {
            self.fmu.n_states
        };
        let (n, nulls, bad) = self.array_arguments(right);
        let mut x = vec![0.0f64; n];
        let desc = format!("fmi2{f:?}({}{n})", if nulls { "null, " } else { "" });
        let status = self.watch(s, &desc, |i| unsafe {
            let (lib, c) = (&i.fmu.lib, i.c);
            let p = if nulls { null_mut() } else { x.as_mut_ptr() };
            match f {
                F::GetDerivatives => lib.fmi2GetDerivatives(c, p, n),
                F::GetEventIndicators => lib.fmi2GetEventIndicators(c, p, n),
                F::GetContinuousStates => lib.fmi2GetContinuousStates(c, p, n),
                _ => lib.fmi2GetNominalsOfContinuousStates(c, p, n),
            }
        });
        let check = self.finite_required(s);
        if self.settle(s, f, Self::outcome(desc.clone(), status, bad)) && check {
            let named: Vec<(String, f64)> = x
                .iter()
                .enumerate()
                .map(|(k, v)| (format!("{f:?}[{k}]"), *v))
                .collect();
            self.check_finite(s, &desc, &named);
            if f == F::GetNominals && x.iter().any(|v| *v <= 0.0) {
                self.fail(format!("{desc}: nominals {x:?} must be > 0"));
            }
        }
    }

    /// A communication step: mostly ordinary, sometimes huge, vanishing, zero, negative or NaN,
    /// sometimes at a communication point that is not the FMU's time.
    fn do_step(&mut self, s: usize) {
        let period = self.fmu.sample_period().unwrap_or(1e-3);
        let guess = self.slots[s].guess;
        let h = match self.rng.random_range(0..100) {
            0..45 => period * *[1.0, 0.5, 2.0, 3.0, 10.0].choose(&mut self.rng).unwrap(),
            45..65 => self.rng.random_range(1e-4..0.05),
            65..70 => 1.0,
            70..73 => 0.0,
            73..75 => -0.0,
            75..78 => -1e-3,
            78..80 => f64::NAN,
            80..82 => f64::INFINITY,
            82..84 => f64::NEG_INFINITY,
            84..87 => 1e308,
            87..90 => 1e9,
            90..92 => f64::MAX,
            92..95 => guess.abs().max(1.0) * f64::EPSILON * 0.25,
            _ => 1e6,
        };
        let t = match self.rng.random_range(0..20) {
            0 => guess + 1.0,
            1 => f64::NAN,
            _ => guess,
        };
        let time = self.slots[s].time;
        let off_time =
            t.is_nan() || time.is_some_and(|now| (t - now).abs() > 1e-6 * now.abs().max(1.0));
        // FMI 2.0 §4.2.2: h > 0, at the FMU's current time.
        let bad = !(h > 0.0 && h.is_finite()) || off_time;
        let desc = format!("fmi2DoStep({t}, {h:e})");
        let status = self.watch(s, &desc, |i| i.do_step(t, h));
        let ok = self.settle(s, F::DoStep, Self::outcome(desc, status, bad));
        let slot = &mut self.slots[s];
        if ok {
            slot.time = Some(t + h);
            slot.guess = t + h;
        } else if status == ERROR && !bad {
            // Refused before any work (the instance unchanged) or failed part-way.
            slot.time = None;
        }
    }

    fn status(&mut self, s: usize, f: F) {
        let kind = self.rng.random_range(0..4u32);
        let null_arg = self.rng.random_bool(0.1);
        let desc = format!(
            "fmi2{f:?}(kind {kind}{})",
            if null_arg { ", null" } else { "" }
        );
        let (mut st, mut r, mut i32v, mut text) = (0u32, 0.0f64, 0i32, null::<c_char>());
        let status = self.watch(s, &desc, |i| unsafe {
            let (lib, c) = (&i.fmu.lib, i.c);
            match (f, null_arg) {
                (F::GetStatus, false) => lib.fmi2GetStatus(c, kind, &mut st),
                (F::GetRealStatus, false) => lib.fmi2GetRealStatus(c, kind, &mut r),
                (F::GetIntegerStatus, false) => lib.fmi2GetIntegerStatus(c, kind, &mut i32v),
                (F::GetBooleanStatus, false) => lib.fmi2GetBooleanStatus(c, kind, &mut i32v),
                (_, false) => lib.fmi2GetStringStatus(c, kind, &mut text),
                (F::GetStatus, true) => lib.fmi2GetStatus(c, kind, null_mut()),
                (F::GetRealStatus, true) => lib.fmi2GetRealStatus(c, kind, null_mut()),
                (F::GetIntegerStatus, true) => lib.fmi2GetIntegerStatus(c, kind, null_mut()),
                (F::GetBooleanStatus, true) => lib.fmi2GetBooleanStatus(c, kind, null_mut()),
                (_, true) => lib.fmi2GetStringStatus(c, kind, null_mut()),
            }
        });
        let check = self.finite_required(s);
        if self.settle(s, f, Self::outcome(desc.clone(), status, null_arg)) {
            if f == F::GetRealStatus && check && !r.is_finite() {
                self.fail(format!("{desc} = OK with {r}"));
            }
            if f == F::GetBooleanStatus && i32v != 0 && i32v != 1 {
                self.fail(format!("{desc} = OK with Boolean {i32v}"));
            }
        }
    }

    /// Functions the capability flags rule out: always fmi2Error, whatever the arguments.
    fn unsupported(&mut self, s: usize, f: F) {
        let desc = format!("fmi2{f:?}");
        let (vr, order, mut value, dv) = ([0u32; 2], [1i32; 2], [0.0f64; 2], [1.0f64; 2]);
        let status = self.watch(s, &desc, |i| unsafe {
            let (lib, c) = (&i.fmu.lib, i.c);
            match f {
                F::GetDirectionalDerivative => lib.fmi2GetDirectionalDerivative(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    dv.as_ptr(),
                    value.as_mut_ptr(),
                ),
                F::SetRealInputDerivatives => {
                    lib.fmi2SetRealInputDerivatives(c, vr.as_ptr(), 1, order.as_ptr(), dv.as_ptr())
                }
                F::GetRealOutputDerivatives => lib.fmi2GetRealOutputDerivatives(
                    c,
                    vr.as_ptr(),
                    1,
                    order.as_ptr(),
                    value.as_mut_ptr(),
                ),
                _ => lib.fmi2CancelStep(c),
            }
        });
        self.settle(s, f, Self::outcome(desc, status, true));
    }

    /// Free every state and instance (at the end of the sequence).
    fn finish(&mut self) {
        for s in 0..2 {
            if self.slots[s].inst.is_some() {
                self.free_instance(s);
            }
        }
    }
}

/// States of two other units (CS and ME), to be refused by this one.
fn foreign_states(id: &str, rng: &mut Pcg64) -> Vec<Vec<u8>> {
    let others: Vec<String> = units().into_iter().filter(|u| u != id).collect();
    others
        .choose_multiple(rng, 2)
        .flat_map(|other| {
            let fmu = Fmu::load(other);
            [CS, ME]
                .into_iter()
                .filter_map(|kind| {
                    let inst = Inst::new(&fmu, kind, "foreign");
                    (inst.init(0.0) == OK).then(|| inst.state_bytes())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

fn env_number(name: &str) -> Option<u64> {
    let v = std::env::var(name).ok()?;
    let v = v.trim().replace('_', "");
    match v.strip_prefix("0x") {
        Some(hex) => u64::from_str_radix(hex, 16).ok(),
        None => v.parse().ok(),
    }
    .or_else(|| panic!("{name} = {v:?} is not a number"))
}

/// The seed of one unit's sequence: the base seed and the unit's name (FNV-1a).
fn unit_seed(base: u64, id: &str) -> u64 {
    id.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    }) ^ base
}

fn fuzz_unit(id: &str) -> Vec<String> {
    let base = env_number("FMI_FUZZ_SEED").unwrap_or(DEFAULT_SEED);
    let calls = env_number("FMI_FUZZ_CALLS").map_or(DEFAULT_CALLS, |n| n as usize);
    let seed = unit_seed(base, id);
    let fmu = Fmu::load(id);
    let mut rng = Pcg64::seed_from_u64(seed);
    let foreign = foreign_states(id, &mut rng);
    let mut fuzzer = Fuzzer::new(&fmu, seed, foreign);
    while fuzzer.calls < calls && fuzzer.fails.len() < MAX_FAILURES {
        fuzzer.step();
    }
    fuzzer.finish();
    note(&format!(
        "{} calls, seed {seed:#x} (FMI_FUZZ_SEED={base:#x}): statuses {:?}",
        fuzzer.calls, fuzzer.statuses
    ));
    // The failures were reported one by one as they happened.
    Vec::new()
}

#[test]
fn random_call_sequences_follow_the_fmi2_state_machine() {
    let only: Option<Vec<String>> = std::env::var("FMI_FUZZ_UNITS")
        .ok()
        .map(|v| v.split(',').map(|s| s.trim().to_string()).collect());
    let all: Vec<String> = units()
        .into_iter()
        .filter(|u| only.as_ref().is_none_or(|o| o.contains(u)))
        .collect();
    assert!(!all.is_empty(), "FMI_FUZZ_UNITS selects no unit");
    run_children(TEST, &all, fuzz_unit);
}
