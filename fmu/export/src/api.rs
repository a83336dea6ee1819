//! The FMI 2.0 C API, generic over the unit. [`crate::export_fmi2!`] defines the `fmi2*`
//! symbols as one-line calls into these functions.
//!
//! Every function checks its arguments and the state machine, runs inside `catch_unwind`
//! ([`crate::guard`]), and reports failures through the FMI logger with the function and
//! variable named.

use crate::description::Description;
use crate::ffi::*;
use crate::guard::{guarded, install_hook};
use crate::instance::{Instance, Interface, Mode, allowed};
use crate::state::{StateBox, StateHeader};
use crate::{Error, Exported, Log, clip, resources, state};
use std::ffi::{CStr, CString, c_char};

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Run `f` on the instance behind `c` if the state machine allows `function` now.
unsafe fn with<U: Exported>(
    c: Component,
    function: &'static str,
    modes: u32,
    f: impl FnOnce(&mut Instance<U>) -> Result<Status, Error>,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    let inst = c as *mut Instance<U>;
    let result = guarded(|| {
        let inst = unsafe { &mut *inst };
        inst.check_mode(modes, function)?;
        f(inst)
    });
    let inst = unsafe { &mut *inst };
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(e)) => {
            inst.log.error(&format!("{function}: {e}"));
            Status::Error
        }
        Err(panic) => {
            // A bug in the FMU, never a user error: the instance must be reset.
            inst.mode = Mode::Error;
            inst.log.fatal(&format!(
                "{function}: internal error ({}); the instance must be reset",
                clip(&panic)
            ));
            Status::Error
        }
    }
}

unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Result<&'a [T], Error> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(Error::new("null array argument"))
    } else {
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Result<&'a mut [T], Error> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(Error::new("null array argument"))
    } else {
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

unsafe fn string_arg(p: FmiString) -> Option<String> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

fn ok(_: ()) -> Status {
    Status::Ok
}

// ---- Common functions ----

/// # Safety
/// `categories` must point to `n` valid C strings.
pub unsafe fn set_debug_logging<U: Exported>(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const FmiString,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetDebugLogging", allowed::ANY, |inst| {
            let cats = slice(categories, n)?
                .iter()
                .map(|&p| string_arg(p).unwrap_or_default())
                .collect::<Vec<_>>();
            inst.log
                .set_debug_logging(logging_on != FALSE, &cats)
                .map_err(Error::new)?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2Instantiate`.
pub unsafe fn instantiate<U: Exported>(
    instance_name: FmiString,
    fmu_type: FmiType,
    guid: FmiString,
    resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    install_hook();
    let callbacks = (!functions.is_null()).then(|| unsafe { *functions });
    let name = unsafe { string_arg(instance_name) }.unwrap_or_default();
    let log = Log::new(callbacks, &name, logging_on != FALSE);
    let result = guarded(|| unsafe {
        let fail = |msg: String| {
            log.error(&format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        let desc: &'static Description = match U::description() {
            Ok(d) => d,
            Err(e) => return fail(format!("invalid model declaration: {e}")),
        };
        if callbacks.is_none() {
            return fail("functions (fmi2CallbackFunctions) is null".into());
        }
        if name.is_empty() {
            return fail("instanceName is null or empty".into());
        }
        let interface = match fmu_type {
            MODEL_EXCHANGE => Interface::ModelExchange,
            CO_SIMULATION => Interface::CoSimulation,
            other => return fail(format!("unknown fmuType {other}")),
        };
        match string_arg(guid) {
            Some(g) if g == desc.guid => {}
            Some(g) => {
                return fail(format!(
                    "GUID '{}' does not match this binary's '{}' (modelDescription.xml and binary \
                     from different builds?)",
                    clip(&g),
                    desc.guid
                ));
            }
            None => return fail("fmuGUID is null".into()),
        }
        let resources = match string_arg(resource_location) {
            Some(uri) if !uri.is_empty() => match resources::parse_resource_location(&uri) {
                Ok(p) => Some(p),
                Err(e) => return fail(e),
            },
            _ => None,
        };
        log.event(&format!(
            "instantiated {} as {interface:?}",
            desc.info.model_identifier
        ));
        let inst = Box::new(Instance::<U>::new(desc, interface, log.clone(), resources));
        Box::into_raw(inst) as Component
    });
    result.unwrap_or_else(|panic| {
        log.fatal(&format!(
            "fmi2Instantiate: internal error ({})",
            clip(&panic)
        ));
        std::ptr::null_mut()
    })
}

/// # Safety
/// `c` must come from `instantiate::<U>` and not be used afterwards.
pub unsafe fn free_instance<U: Exported>(c: Component) {
    if c.is_null() {
        return;
    }
    let _ = guarded(|| unsafe {
        drop(Box::from_raw(c as *mut Instance<U>));
    });
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn setup_experiment<U: Exported>(
    c: Component,
    tolerance_defined: Boolean,
    tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetupExperiment", allowed::INSTANTIATED, |inst| {
            inst.setup_experiment(
                (tolerance_defined != FALSE).then_some(tolerance),
                start_time,
                (stop_time_defined != FALSE).then_some(stop_time),
            )
            .map(ok)
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn enter_initialization_mode<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(
            c,
            "fmi2EnterInitializationMode",
            allowed::INSTANTIATED,
            |inst| {
                inst.mode = Mode::InitializationMode;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn exit_initialization_mode<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2ExitInitializationMode", allowed::INIT, |inst| {
            inst.exit_initialization().map(ok)
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn terminate<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2Terminate", allowed::TERMINATE, |inst| {
            inst.mode = Mode::Terminated;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn reset<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2Reset", allowed::ANY, |inst| {
            inst.reset();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn get_real<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Real,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetReal", allowed::GET, |inst| {
            inst.get_reals(slice(vr, n)?, slice_mut(value, n)?).map(ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn get_integer<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Integer,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetInteger", allowed::GET, |inst| {
            inst.get_integers(slice(vr, n)?, slice_mut(value, n)?)
                .map(ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn get_boolean<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Boolean,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetBoolean", allowed::GET, |inst| {
            let vrs = slice(vr, n)?;
            let out = slice_mut(value, n)?;
            let mut b = vec![false; n];
            inst.get_booleans(vrs, &mut b)?;
            for (o, v) in out.iter_mut().zip(b) {
                *o = if v { TRUE } else { FALSE };
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`; the returned strings live until the next call on this instance.
pub unsafe fn get_string<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut FmiString,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetString", allowed::GET, |inst| {
            let vrs = slice(vr, n)?;
            let out = slice_mut(value, n)?;
            let strings = inst.get_strings(vrs)?;
            inst.string_out = strings
                .into_iter()
                .map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())
                .collect();
            for (o, s) in out.iter_mut().zip(&inst.string_out) {
                *o = s.as_ptr();
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn set_real<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Real,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetReal", allowed::SET, |inst| {
            inst.set_reals(slice(vr, n)?, slice(value, n)?).map(ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn set_integer<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Integer,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetInteger", allowed::SET_DISCRETE, |inst| {
            inst.set_integers(slice(vr, n)?, slice(value, n)?).map(ok)
        })
    }
}

/// # Safety
/// Arrays of length `n`.
pub unsafe fn set_boolean<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Boolean,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetBoolean", allowed::SET_DISCRETE, |inst| {
            let b: Vec<bool> = slice(value, n)?.iter().map(|&v| v != FALSE).collect();
            inst.set_booleans(slice(vr, n)?, &b).map(ok)
        })
    }
}

/// # Safety
/// Arrays of length `n` of C strings.
pub unsafe fn set_string<U: Exported>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const FmiString,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetString", allowed::SET_DISCRETE, |inst| {
            let strings = slice(value, n)?
                .iter()
                .map(|&p| string_arg(p).ok_or_else(|| Error::new("null string value")))
                .collect::<Result<Vec<_>, _>>()?;
            inst.set_strings(slice(vr, n)?, &strings).map(ok)
        })
    }
}

/// The identity every FMU state of this instance carries ([`crate::state`]).
fn header<U: Exported>(inst: &Instance<U>) -> StateHeader {
    StateHeader::new(inst.desc, inst.interface)
}

/// # Safety
/// `state` points to a state pointer (null for a new state).
pub unsafe fn get_fmu_state<U: Exported>(c: Component, state: *mut FmuState) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetFMUstate", allowed::STATE, |inst| {
            if state.is_null() {
                return Err(Error::new("FMUstate argument is null"));
            }
            let snapshot = inst.snapshot();
            if (*state).is_null() {
                let boxed = Box::new(StateBox::new(header(inst), snapshot));
                *state = Box::into_raw(boxed) as FmuState;
            } else {
                StateBox::<U>::from_ptr(*state, &header(inst))?.snapshot = snapshot;
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `state` from `get_fmu_state::<U>` or `de_serialize_fmu_state::<U>`.
pub unsafe fn set_fmu_state<U: Exported>(c: Component, state: FmuState) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetFMUstate", allowed::STATE, |inst| {
            let saved = StateBox::<U>::from_ptr(state, &header(inst))?;
            inst.restore(&saved.snapshot);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `state` from `get_fmu_state::<U>`; set to null on return.
pub unsafe fn free_fmu_state<U: Exported>(c: Component, state: *mut FmuState) -> Status {
    unsafe {
        with::<U>(c, "fmi2FreeFMUstate", allowed::STATE, |inst| {
            if !state.is_null() && !(*state).is_null() {
                StateBox::<U>::free(*state, &header(inst))?;
                *state = std::ptr::null_mut();
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `state` valid, `size` writable.
pub unsafe fn serialized_fmu_state_size<U: Exported>(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SerializedFMUstateSize", allowed::STATE, |inst| {
            if size.is_null() {
                return Err(Error::new("size argument is null"));
            }
            let saved = StateBox::<U>::from_ptr(state, &header(inst))?;
            let guid = &inst.desc.guid;
            *size = state::serialize(&saved.snapshot, guid, inst.interface)?.len();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `bytes` holds `size` bytes.
pub unsafe fn serialize_fmu_state<U: Exported>(
    c: Component,
    state: FmuState,
    bytes: *mut Byte,
    size: usize,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SerializeFMUstate", allowed::STATE, |inst| {
            let saved = StateBox::<U>::from_ptr(state, &header(inst))?;
            let data = state::serialize(&saved.snapshot, &inst.desc.guid, inst.interface)?;
            if data.len() > size {
                return Err(Error::new(format!(
                    "buffer of {size} bytes is smaller than the state ({} bytes)",
                    data.len()
                )));
            }
            slice_mut(bytes as *mut u8, data.len())?.copy_from_slice(&data);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `bytes` holds `size` bytes; `state` writable (null, or a state of this FMU to overwrite).
pub unsafe fn de_serialize_fmu_state<U: Exported>(
    c: Component,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuState,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2DeSerializeFMUstate", allowed::STATE, |inst| {
            if state.is_null() {
                return Err(Error::new("FMUstate argument is null"));
            }
            let bytes = slice(bytes as *const u8, size)?;
            let snapshot = state::deserialize::<U>(bytes, &inst.desc.guid, inst.interface)?;
            snapshot.check_fits(inst.desc, inst.interface)?;
            if (*state).is_null() {
                let boxed = Box::new(StateBox::new(header(inst), snapshot));
                *state = Box::into_raw(boxed) as FmuState;
            } else {
                StateBox::<U>::from_ptr(*state, &header(inst))?.snapshot = snapshot;
            }
            Ok(Status::Ok)
        })
    }
}

/// `dvUnknown = J·dvKnown` (FMI 2.0 §2.1.9), exact, where the unit provides it
/// ([`Unit::DIRECTIONAL_DERIVATIVES`](crate::Unit::DIRECTIONAL_DERIVATIVES)).
///
/// # Safety
/// `c` from `instantiate::<U>`; arrays of lengths `nu`, `nk`, `nk`, `nu`.
pub unsafe fn get_directional_derivative<U: Exported>(
    c: Component,
    unknowns: *const ValueReference,
    nu: usize,
    knowns: *const ValueReference,
    nk: usize,
    seed: *const Real,
    out: *mut Real,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetDirectionalDerivative", allowed::GET, |inst| {
            inst.directional_derivative(
                slice(unknowns, nu)?,
                slice(knowns, nk)?,
                slice(seed, nk)?,
                slice_mut(out, nu)?,
            )
            .map(ok)
        })
    }
}

// ---- Model Exchange ----

fn require<U: Exported>(
    inst: &Instance<U>,
    interface: Interface,
    function: &str,
) -> Result<(), Error> {
    if inst.interface == interface {
        Ok(())
    } else {
        Err(Error::new(format!(
            "{function} is not available: instantiated for {:?}",
            inst.interface
        )))
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn enter_event_mode<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2EnterEventMode", allowed::EVENT_CONT, |inst| {
            require(inst, Interface::ModelExchange, "fmi2EnterEventMode")?;
            inst.mode = Mode::EventMode;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `info` writable.
pub unsafe fn new_discrete_states<U: Exported>(c: Component, info: *mut EventInfo) -> Status {
    unsafe {
        with::<U>(c, "fmi2NewDiscreteStates", allowed::EVENT, |inst| {
            require(inst, Interface::ModelExchange, "fmi2NewDiscreteStates")?;
            if info.is_null() {
                return Err(Error::new("eventInfo is null"));
            }
            let next = inst.new_discrete_states()?;
            *info = EventInfo {
                new_discrete_states_needed: FALSE,
                terminate_simulation: FALSE,
                nominals_of_continuous_states_changed: FALSE,
                values_of_continuous_states_changed: FALSE,
                next_event_time_defined: if next.is_some() { TRUE } else { FALSE },
                next_event_time: next.unwrap_or(0.0),
            };
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn enter_continuous_time_mode<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2EnterContinuousTimeMode", allowed::EVENT, |inst| {
            require(
                inst,
                Interface::ModelExchange,
                "fmi2EnterContinuousTimeMode",
            )?;
            inst.mode = Mode::ContinuousTimeMode;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// Output pointers writable.
pub unsafe fn completed_integrator_step<U: Exported>(
    c: Component,
    _no_set_prior: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2CompletedIntegratorStep", allowed::CONT, |inst| {
            require(
                inst,
                Interface::ModelExchange,
                "fmi2CompletedIntegratorStep",
            )?;
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err(Error::new("null output argument"));
            }
            // Only time events exist (announced through nextEventTime): no step events.
            *enter_event_mode = FALSE;
            *terminate_simulation = FALSE;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn set_time<U: Exported>(c: Component, time: Real) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetTime", allowed::EVENT_CONT, |inst| {
            require(inst, Interface::ModelExchange, "fmi2SetTime")?;
            inst.set_time(time).map(ok)
        })
    }
}

/// # Safety
/// `x` holds `nx` values.
pub unsafe fn set_continuous_states<U: Exported>(
    c: Component,
    x: *const Real,
    nx: usize,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetContinuousStates", allowed::CONT, |inst| {
            require(inst, Interface::ModelExchange, "fmi2SetContinuousStates")?;
            inst.set_continuous_states(slice(x, nx)?).map(ok)
        })
    }
}

/// # Safety
/// `dx` holds `nx` values.
pub unsafe fn get_derivatives<U: Exported>(c: Component, dx: *mut Real, nx: usize) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetDerivatives", allowed::ME_READ, |inst| {
            require(inst, Interface::ModelExchange, "fmi2GetDerivatives")?;
            inst.get_derivatives(slice_mut(dx, nx)?).map(ok)
        })
    }
}

/// # Safety
/// `z` holds `ni` values.
pub unsafe fn get_event_indicators<U: Exported>(c: Component, _z: *mut Real, ni: usize) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetEventIndicators", allowed::ME_READ, |inst| {
            require(inst, Interface::ModelExchange, "fmi2GetEventIndicators")?;
            if ni != 0 {
                return Err(Error::new(format!(
                    "ni = {ni}, but there are no event indicators"
                )));
            }
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `x` holds `nx` values.
pub unsafe fn get_continuous_states<U: Exported>(c: Component, x: *mut Real, nx: usize) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetContinuousStates", allowed::ME_READ, |inst| {
            require(inst, Interface::ModelExchange, "fmi2GetContinuousStates")?;
            inst.get_continuous_states(slice_mut(x, nx)?).map(ok)
        })
    }
}

/// # Safety
/// `x` holds `nx` values.
pub unsafe fn get_nominals_of_continuous_states<U: Exported>(
    c: Component,
    x: *mut Real,
    nx: usize,
) -> Status {
    unsafe {
        with::<U>(
            c,
            "fmi2GetNominalsOfContinuousStates",
            allowed::NOMINALS,
            |inst| {
                require(
                    inst,
                    Interface::ModelExchange,
                    "fmi2GetNominalsOfContinuousStates",
                )?;
                inst.get_nominals(slice_mut(x, nx)?).map(ok)
            },
        )
    }
}

// ---- Co-Simulation ----

/// Not supported (`canInterpolateInputs="false"`).
///
/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn set_real_input_derivatives<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2SetRealInputDerivatives", allowed::ANY, |_| {
            Err(Error::new("not supported (canInterpolateInputs = false)"))
        })
    }
}

/// Not supported (`maxOutputDerivativeOrder="0"`).
///
/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn get_real_output_derivatives<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetRealOutputDerivatives", allowed::ANY, |_| {
            Err(Error::new("not supported (maxOutputDerivativeOrder = 0)"))
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn do_step<U: Exported>(
    c: Component,
    t: Real,
    h: Real,
    _no_set_prior: Boolean,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2DoStep", allowed::STEP, |inst| {
            require(inst, Interface::CoSimulation, "fmi2DoStep")?;
            // Refused before any work: the instance stays as it was, in stepComplete.
            let plan = inst.plan_step(t, h)?;
            inst.step(t, h, plan).map(ok).inspect_err(|_| {
                // The step failed part-way: only get, reset, set-FMU-state and free remain.
                inst.mode = Mode::Error;
            })
        })
    }
}

/// # Safety
/// `c` from `instantiate::<U>`.
pub unsafe fn cancel_step<U: Exported>(c: Component) -> Status {
    unsafe {
        with::<U>(c, "fmi2CancelStep", allowed::ANY, |_| {
            Err(Error::new(
                "no asynchronous step to cancel (canRunAsynchronuously = false)",
            ))
        })
    }
}

/// # Safety
/// `value` writable.
pub unsafe fn get_status<U: Exported>(
    c: Component,
    _kind: StatusKind,
    _value: *mut Status,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetStatus", allowed::CS_STATUS, |inst| {
            require(inst, Interface::CoSimulation, "fmi2GetStatus")?;
            Err(Error::new(
                "fmi2DoStepStatus is only defined after fmi2Pending, which this FMU never returns",
            ))
        })
    }
}

/// # Safety
/// `value` writable.
pub unsafe fn get_real_status<U: Exported>(
    c: Component,
    kind: StatusKind,
    value: *mut Real,
) -> Status {
    unsafe {
        with::<U>(
            c,
            "fmi2GetRealStatus",
            allowed::CS_STATUS | Mode::Error as u32,
            |inst| {
                require(inst, Interface::CoSimulation, "fmi2GetRealStatus")?;
                if kind != LAST_SUCCESSFUL_TIME || value.is_null() {
                    return Err(Error::new(format!(
                        "status kind {kind} is not a Real status"
                    )));
                }
                *value = inst.time;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// `value` writable.
pub unsafe fn get_integer_status<U: Exported>(
    c: Component,
    kind: StatusKind,
    _value: *mut Integer,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetIntegerStatus", allowed::CS_STATUS, |inst| {
            require(inst, Interface::CoSimulation, "fmi2GetIntegerStatus")?;
            Err(Error::new(format!(
                "status kind {kind} is not an Integer status"
            )))
        })
    }
}

/// # Safety
/// `value` writable.
pub unsafe fn get_boolean_status<U: Exported>(
    c: Component,
    kind: StatusKind,
    value: *mut Boolean,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetBooleanStatus", allowed::CS_STATUS, |inst| {
            require(inst, Interface::CoSimulation, "fmi2GetBooleanStatus")?;
            if kind != TERMINATED || value.is_null() {
                return Err(Error::new(format!(
                    "status kind {kind} is not a Boolean status"
                )));
            }
            *value = FALSE;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// `value` writable.
pub unsafe fn get_string_status<U: Exported>(
    c: Component,
    kind: StatusKind,
    _value: *mut FmiString,
) -> Status {
    unsafe {
        with::<U>(c, "fmi2GetStringStatus", allowed::CS_STATUS, |inst| {
            require(inst, Interface::CoSimulation, "fmi2GetStringStatus")?;
            Err(Error::new(format!(
                "status kind {kind}: no pending step (never asynchronous)"
            )))
        })
    }
}

/// Defines every `fmi2*` symbol for `$unit` (used by [`crate::export_fmi2!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($unit:ty) => {
        const _: () = {
            use $crate::api as a;
            use $crate::ffi::*;
            type U = $unit;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> FmiString {
                a::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> FmiString {
                a::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Component,
                on: Boolean,
                n: usize,
                cats: *const FmiString,
            ) -> Status {
                unsafe { a::set_debug_logging::<U>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: FmiString,
                ty: FmiType,
                guid: FmiString,
                res: FmiString,
                f: *const CallbackFunctions,
                visible: Boolean,
                on: Boolean,
            ) -> Component {
                unsafe { a::instantiate::<U>(name, ty, guid, res, f, visible, on) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
                unsafe { a::free_instance::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Component,
                td: Boolean,
                tol: Real,
                t0: Real,
                sd: Boolean,
                t1: Real,
            ) -> Status {
                unsafe { a::setup_experiment::<U>(c, td, tol, t0, sd, t1) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
                unsafe { a::enter_initialization_mode::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
                unsafe { a::exit_initialization_mode::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
                unsafe { a::terminate::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
                unsafe { a::reset::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *mut Real,
            ) -> Status {
                unsafe { a::get_real::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *mut Integer,
            ) -> Status {
                unsafe { a::get_integer::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *mut Boolean,
            ) -> Status {
                unsafe { a::get_boolean::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *mut FmiString,
            ) -> Status {
                unsafe { a::get_string::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *const Real,
            ) -> Status {
                unsafe { a::set_real::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *const Integer,
            ) -> Status {
                unsafe { a::set_integer::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *const Boolean,
            ) -> Status {
                unsafe { a::set_boolean::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: Component,
                vr: *const ValueReference,
                n: usize,
                v: *const FmiString,
            ) -> Status {
                unsafe { a::set_string::<U>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, s: *mut FmuState) -> Status {
                unsafe { a::get_fmu_state::<U>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, s: FmuState) -> Status {
                unsafe { a::set_fmu_state::<U>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, s: *mut FmuState) -> Status {
                unsafe { a::free_fmu_state::<U>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Component,
                s: FmuState,
                n: *mut usize,
            ) -> Status {
                unsafe { a::serialized_fmu_state_size::<U>(c, s, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Component,
                s: FmuState,
                b: *mut Byte,
                n: usize,
            ) -> Status {
                unsafe { a::serialize_fmu_state::<U>(c, s, b, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Component,
                b: *const Byte,
                n: usize,
                s: *mut FmuState,
            ) -> Status {
                unsafe { a::de_serialize_fmu_state::<U>(c, b, n, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Component,
                u: *const ValueReference,
                nu: usize,
                k: *const ValueReference,
                nk: usize,
                dk: *const Real,
                du: *mut Real,
            ) -> Status {
                unsafe { a::get_directional_derivative::<U>(c, u, nu, k, nk, dk, du) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Component) -> Status {
                unsafe { a::enter_event_mode::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Component,
                i: *mut EventInfo,
            ) -> Status {
                unsafe { a::new_discrete_states::<U>(c, i) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> Status {
                unsafe { a::enter_continuous_time_mode::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Component,
                p: Boolean,
                e: *mut Boolean,
                t: *mut Boolean,
            ) -> Status {
                unsafe { a::completed_integrator_step::<U>(c, p, e, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: Component, t: Real) -> Status {
                unsafe { a::set_time::<U>(c, t) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Component,
                x: *const Real,
                n: usize,
            ) -> Status {
                unsafe { a::set_continuous_states::<U>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Component,
                dx: *mut Real,
                n: usize,
            ) -> Status {
                unsafe { a::get_derivatives::<U>(c, dx, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Component,
                z: *mut Real,
                n: usize,
            ) -> Status {
                unsafe { a::get_event_indicators::<U>(c, z, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Component,
                x: *mut Real,
                n: usize,
            ) -> Status {
                unsafe { a::get_continuous_states::<U>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Component,
                x: *mut Real,
                n: usize,
            ) -> Status {
                unsafe { a::get_nominals_of_continuous_states::<U>(c, x, n) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Component,
                _vr: *const ValueReference,
                _n: usize,
                _o: *const Integer,
                _v: *const Real,
            ) -> Status {
                unsafe { a::set_real_input_derivatives::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Component,
                _vr: *const ValueReference,
                _n: usize,
                _o: *const Integer,
                _v: *mut Real,
            ) -> Status {
                unsafe { a::get_real_output_derivatives::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Component,
                t: Real,
                h: Real,
                p: Boolean,
            ) -> Status {
                unsafe { a::do_step::<U>(c, t, h, p) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
                unsafe { a::cancel_step::<U>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Component,
                k: StatusKind,
                v: *mut Status,
            ) -> Status {
                unsafe { a::get_status::<U>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Component,
                k: StatusKind,
                v: *mut Real,
            ) -> Status {
                unsafe { a::get_real_status::<U>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Component,
                k: StatusKind,
                v: *mut Integer,
            ) -> Status {
                unsafe { a::get_integer_status::<U>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Component,
                k: StatusKind,
                v: *mut Boolean,
            ) -> Status {
                unsafe { a::get_boolean_status::<U>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Component,
                k: StatusKind,
                v: *mut FmiString,
            ) -> Status {
                unsafe { a::get_string_status::<U>(c, k, v) }
            }
        };
    };
}

/// The 44 functions of the FMI 2.0 API, for the export test (`nm`).
pub const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
