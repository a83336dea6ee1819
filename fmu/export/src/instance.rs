//! One FMU instance: the FMI 2.0 state machine over a [`Unit`] and its [`Values`].

use crate::description::{Description, VarType};
use crate::model::{Causality, Variability, Variable, Vr};
use crate::{Error, Log, MAX_STEPS_PER_CALL, Setup, Unit, Values, time_eps};
use serde::{Deserialize, Serialize};
use std::ops::Range;
use std::path::PathBuf;

/// The largest sample index a step may reach: beyond 2^53 consecutive indices (and so sample
/// instants) are no longer distinct in double precision.
const MAX_SAMPLE_INDEX: f64 = 9_007_199_254_740_992.0;

/// How `fmi2DoStep` will do a step it accepted ([`Instance::plan_step`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepPlan {
    /// Integrate and take every sample, within [`MAX_STEPS_PER_CALL`].
    Integrate,
    /// A memoryless sampled unit: count the samples before this one as taken, then take it.
    JumpTo(u64),
}

/// Are all of `values` finite? On the hot path of every step, so branch-free: `x · 0` is ±0 for
/// a finite `x` and NaN for ±inf and NaN (IEEE 754, which the compiler may not fold away), and
/// NaN survives every sum. Two independent sums compile to one vector operation per pair, with
/// little set-up for the short runs a unit has.
#[inline]
fn all_finite(values: &[f64]) -> bool {
    let (pairs, rest) = values.as_chunks::<2>();
    let mut lanes = [0.0f64; 2];
    for p in pairs {
        lanes[0] += p[0] * 0.0;
        lanes[1] += p[1] * 0.0;
    }
    let sum = rest.iter().fold(lanes[0] + lanes[1], |s, x| s + x * 0.0);
    sum == 0.0
}

/// The first value reference in `runs` whose value is not finite.
#[inline]
fn first_non_finite(values: &Values, runs: &[Range<usize>]) -> Option<Vr> {
    for r in runs {
        let slice = values.reals.get(r.clone()).unwrap_or(&[]);
        if !all_finite(slice) {
            let i = slice.iter().position(|x| !x.is_finite()).unwrap_or(0);
            return Some((r.start + i) as Vr);
        }
    }
    None
}

/// RK4 substeps of `doStep` over `span`: `ceil(span / max_step)`, at least 1, as a float so that
/// no span can overflow a cast (the caller bounds it by [`MAX_STEPS_PER_CALL`] first).
pub fn substeps(span: f64, max_step: f64) -> f64 {
    ((span / max_step) - 1e-9).ceil().max(1.0)
}

/// A number for a message: plain where a person reads it so, in exponent form when it is huge or
/// tiny (Rust's `Display` writes 1e308 with 309 digits).
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A count of internal steps for a message: exact while it is an integer a person reads.
fn count_text(n: f64) -> String {
    if n < 1e15 {
        format!("{n:.0}")
    } else if n.is_finite() {
        format!("{n:.3e}")
    } else {
        format!("more than {:.1e}", f64::MAX)
    }
}

/// Whether the importer instantiated us for Model Exchange or Co-Simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// The states of the FMI 2.0 state machines (ME §3.2.3, CS §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepComplete = 1 << 4,
    StepFailed = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
}

/// Sets of modes in which a function may be called.
pub mod allowed {
    use super::Mode::*;
    pub const ANY: u32 = 0xff;
    pub const INSTANTIATED: u32 = Instantiated as u32;
    pub const INIT: u32 = InitializationMode as u32;
    pub const EVENT: u32 = EventMode as u32;
    pub const CONT: u32 = ContinuousTimeMode as u32;
    pub const STEP: u32 = StepComplete as u32;
    pub const EVENT_CONT: u32 = EVENT | CONT;
    /// After initialization has started: values can be read.
    pub const GET: u32 =
        INIT | EVENT | CONT | STEP | StepFailed as u32 | Terminated as u32 | Error as u32;
    pub const SET: u32 = INSTANTIATED | INIT | EVENT | CONT | STEP;
    /// `fmi2SetInteger`/`Boolean`/`String`: not in continuous-time mode, where only continuous
    /// Real inputs may change (the FMI 2.0 Model Exchange state machine), whatever the number of values.
    pub const SET_DISCRETE: u32 = INSTANTIATED | INIT | EVENT | STEP;
    pub const STATE: u32 = INSTANTIATED
        | INIT
        | EVENT
        | CONT
        | STEP
        | StepFailed as u32
        | Terminated as u32
        | Error as u32;
    pub const TERMINATE: u32 = EVENT | CONT | STEP | StepFailed as u32;
    pub const ME_READ: u32 = INIT | EVENT | CONT | Terminated as u32 | Error as u32;
    pub const NOMINALS: u32 = INSTANTIATED | EVENT | CONT | Terminated as u32 | Error as u32;
    pub const CS_STATUS: u32 = STEP | StepFailed as u32 | Terminated as u32;
}

/// What `fmi2GetFMUstate` saves and `fmi2SetFMUstate` restores (behind the identity header of
/// [`crate::state`]).
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<U> {
    mode: Mode,
    time: f64,
    values: Values,
    unit: Option<U>,
    rebuild: bool,
    stale: bool,
}

pub struct Instance<U: Unit> {
    pub desc: &'static Description,
    pub interface: Interface,
    pub log: Log,
    pub mode: Mode,
    pub values: Values,
    pub(crate) unit: Option<U>,
    /// A parameter changed since the unit was built.
    rebuild: bool,
    /// Inputs, states or time changed since the last evaluation.
    stale: bool,
    pub time: f64,
    start_time: f64,
    resources: Option<PathBuf>,
    /// RK4 work arrays (no allocation in `doStep`).
    x0: Vec<f64>,
    k: [Vec<f64>; 4],
    /// Keeps the strings returned by `fmi2GetString` alive until the next call.
    pub(crate) string_out: Vec<std::ffi::CString>,
    /// The Reals as dual numbers for a directional derivative (no allocation per call).
    pub(crate) dual_scratch: Vec<crate::derivatives::Dual64>,
}

impl<U: Unit> Instance<U> {
    pub fn new(
        desc: &'static Description,
        interface: Interface,
        log: Log,
        resources: Option<PathBuf>,
    ) -> Self {
        let n = desc.states.len();
        Instance {
            desc,
            interface,
            log,
            mode: Mode::Instantiated,
            values: Values::from_starts(&desc.info),
            unit: None,
            rebuild: true,
            stale: true,
            time: desc.info.default_experiment.start_time,
            start_time: desc.info.default_experiment.start_time,
            resources,
            x0: vec![0.0; n],
            k: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            string_out: Vec::new(),
            dual_scratch: Vec::new(),
        }
    }

    /// The unit, built from the current parameters.
    pub fn unit(&self) -> Option<&U> {
        self.unit.as_ref()
    }

    /// Fail with a logged error unless the instance is in one of the `allowed` modes.
    pub fn check_mode(&self, allowed: u32, function: &str) -> Result<(), Error> {
        if self.mode as u32 & allowed != 0 {
            Ok(())
        } else {
            Err(Error::new(format!(
                "{function} must not be called in {:?} (FMI 2.0 state machine)",
                self.mode
            )))
        }
    }

    /// `fmi2SetupExperiment`: the tolerance and stop time only when they are defined.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Error> {
        if !start_time.is_finite() {
            return Err(Error::new(format!(
                "startTime = {start_time} is not finite"
            )));
        }
        let start = num(start_time);
        if let Some(tol) = tolerance
            && !(tol.is_finite() && tol >= 0.0)
        {
            return Err(Error::new(format!(
                "tolerance = {} must be finite and >= 0 (toleranceDefined = true)",
                num(tol)
            )));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(Error::new(format!(
                "stopTime = {} must be finite and >= startTime = {start} (stopTimeDefined = \
                 true)",
                num(stop)
            )));
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stale = true;
        Ok(())
    }

    pub fn reset(&mut self) {
        self.mode = Mode::Instantiated;
        self.values = Values::from_starts(&self.desc.info);
        self.unit = None;
        self.rebuild = true;
        self.stale = true;
        self.time = self.desc.info.default_experiment.start_time;
        self.start_time = self.time;
    }

    /// Build the unit if parameters changed and evaluate it if inputs, states or time did.
    #[inline]
    pub fn refresh(&mut self) -> Result<(), Error> {
        if self.rebuild || self.stale || self.unit.is_none() {
            self.rebuild_and_evaluate()
        } else {
            Ok(())
        }
    }

    fn rebuild_and_evaluate(&mut self) -> Result<(), Error> {
        if self.rebuild || self.unit.is_none() {
            let setup = Setup {
                values: &self.values,
                log: &self.log,
                resources: self.resources.as_deref(),
                start_time: self.start_time,
            };
            self.unit = Some(U::new(&setup)?);
            self.rebuild = false;
            self.stale = true;
        }
        if self.stale {
            let unit = self.unit.as_mut().expect("built above");
            unit.evaluate(self.time, &mut self.values, &self.log)?;
            // A failed check leaves `stale` set: every later get evaluates and reports it again.
            self.check_finite(&self.desc.computed, self.time)?;
            self.stale = false;
        }
        Ok(())
    }

    /// Every Real in `runs` must be finite after an evaluation; the error names the first
    /// that is not. Scans only what the unit computed, without allocating.
    #[inline]
    fn check_finite(&self, runs: &[Range<usize>], t: f64) -> Result<(), Error> {
        match first_non_finite(&self.values, runs) {
            None => Ok(()),
            Some(vr) => Err(self.non_finite(vr, t)),
        }
    }

    #[cold]
    fn non_finite(&self, vr: Vr, t: f64) -> Error {
        let name = self
            .desc
            .variable(VarType::Real, vr)
            .map_or("?", |v| v.name.as_str());
        Error::new(format!(
            "'{name}' became non-finite ({}) at t = {}",
            self.values.real(vr),
            num(t)
        ))
    }

    fn variable(&self, ty: VarType, vr: Vr) -> Result<&'static Variable, Error> {
        self.desc.variable(ty, vr).ok_or_else(|| {
            Error::new(format!(
                "{} value reference {vr} does not exist in {}",
                match ty {
                    VarType::Real => "Real",
                    VarType::Integer => "Integer",
                    VarType::Boolean => "Boolean",
                    VarType::String => "String",
                },
                self.desc.info.model_identifier
            ))
        })
    }

    /// May `v` be set now? (FMI 2.0 §2.2.7 table of allowed `fmi2SetXXX` calls.)
    fn check_settable(&self, v: &Variable) -> Result<(), Error> {
        let before_init_end = matches!(self.mode, Mode::Instantiated | Mode::InitializationMode);
        let ok = match v.causality {
            Causality::Input => match self.mode {
                Mode::ContinuousTimeMode => v.variability == Variability::Continuous,
                _ => true,
            },
            Causality::Parameter => {
                before_init_end
                    || (v.variability == Variability::Tunable
                        && matches!(self.mode, Mode::EventMode | Mode::StepComplete))
            }
            // Start values of exact/approx states and outputs, before initialization ends.
            _ => {
                before_init_end
                    && v.initial
                        .is_some_and(|i| i != crate::model::Initial::Calculated)
            }
        };
        if ok {
            Ok(())
        } else {
            Err(Error::new(format!(
                "variable '{}' ({:?}, {:?}) cannot be set in {:?}",
                v.name, v.causality, v.variability, self.mode
            )))
        }
    }

    fn mark_set(&mut self, v: &Variable) {
        if v.causality == Causality::Parameter {
            self.rebuild = true;
        }
        self.stale = true;
    }

    /// `fmi2SetReal`: all-or-nothing; NaN, Inf and out-of-range values are rejected with the
    /// variable named, and nothing is stored.
    pub fn set_reals(&mut self, vrs: &[Vr], values: &[f64]) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::Real, vr)?;
            self.check_settable(v)?;
            if !x.is_finite() {
                return Err(Error::new(format!(
                    "'{}' = {x} is not a finite number; value rejected",
                    v.name
                )));
            }
            let (lo, hi) = v.bounds();
            if lo.is_some_and(|lo| x < lo) || hi.is_some_and(|hi| x > hi) {
                return Err(Error::new(format!(
                    "'{}' = {} is outside its range [{}, {}]; value rejected",
                    v.name,
                    num(x),
                    lo.map_or("-inf".into(), |l| l.to_string()),
                    hi.map_or("inf".into(), |h| h.to_string())
                )));
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::Real, vr)?;
            // Skip unchanged values so that a master re-sending inputs costs no re-evaluation.
            if self.values.real(vr) != x || v.causality == Causality::Parameter {
                self.values.set_real(vr, x);
                self.mark_set(v);
            }
        }
        Ok(())
    }

    pub fn set_integers(&mut self, vrs: &[Vr], values: &[i32]) -> Result<(), Error> {
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::Integer, vr)?;
            self.check_settable(v)?;
            let (lo, hi) = v.bounds();
            let xf = f64::from(x);
            if lo.is_some_and(|lo| xf < lo) || hi.is_some_and(|hi| xf > hi) {
                return Err(Error::new(format!(
                    "'{}' = {x} is outside its range; value rejected",
                    v.name
                )));
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::Integer, vr)?;
            self.values.set_integer(vr, x);
            self.mark_set(v);
        }
        Ok(())
    }

    pub fn set_booleans(&mut self, vrs: &[Vr], values: &[bool]) -> Result<(), Error> {
        for &vr in vrs {
            let v = self.variable(VarType::Boolean, vr)?;
            self.check_settable(v)?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::Boolean, vr)?;
            self.values.set_boolean(vr, x);
            self.mark_set(v);
        }
        Ok(())
    }

    pub fn set_strings(&mut self, vrs: &[Vr], values: &[String]) -> Result<(), Error> {
        for &vr in vrs {
            let v = self.variable(VarType::String, vr)?;
            self.check_settable(v)?;
        }
        for (&vr, x) in vrs.iter().zip(values) {
            let v = self.variable(VarType::String, vr)?;
            self.values.set_string(vr, x);
            self.mark_set(v);
        }
        Ok(())
    }

    /// Values are computed on demand: getting after a set re-evaluates (direct feedthrough).
    pub fn get_reals(&mut self, vrs: &[Vr], out: &mut [f64]) -> Result<(), Error> {
        for &vr in vrs {
            self.variable(VarType::Real, vr)?;
        }
        let diagnosis = matches!(self.mode, Mode::Error | Mode::Terminated);
        if !diagnosis {
            self.refresh()?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.real(vr);
        }
        // After an error the values are handed out as they are, for diagnosis, but never
        // with fmi2OK when one of them is not a number.
        if diagnosis && let Some(&vr) = vrs.iter().find(|&&vr| !self.values.real(vr).is_finite()) {
            return Err(self.non_finite(vr, self.time));
        }
        Ok(())
    }

    pub fn get_integers(&mut self, vrs: &[Vr], out: &mut [i32]) -> Result<(), Error> {
        for &vr in vrs {
            self.variable(VarType::Integer, vr)?;
        }
        if self.mode != Mode::Error && self.mode != Mode::Terminated {
            self.refresh()?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.integer(vr);
        }
        Ok(())
    }

    pub fn get_booleans(&mut self, vrs: &[Vr], out: &mut [bool]) -> Result<(), Error> {
        for &vr in vrs {
            self.variable(VarType::Boolean, vr)?;
        }
        if self.mode != Mode::Error && self.mode != Mode::Terminated {
            self.refresh()?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.boolean(vr);
        }
        Ok(())
    }

    pub fn get_strings(&mut self, vrs: &[Vr]) -> Result<Vec<String>, Error> {
        for &vr in vrs {
            self.variable(VarType::String, vr)?;
        }
        Ok(vrs
            .iter()
            .map(|&vr| self.values.string(vr).to_string())
            .collect())
    }

    pub fn exit_initialization(&mut self) -> Result<(), Error> {
        self.refresh()?;
        if let Some(unit) = self.unit.as_mut() {
            unit.exit_initialization(self.time, &mut self.values, &self.log)?;
            self.stale = true;
            self.refresh()?;
        }
        self.log.event(&format!("initialized at t = {}", self.time));
        self.mode = match self.interface {
            Interface::ModelExchange => Mode::EventMode,
            Interface::CoSimulation => Mode::StepComplete,
        };
        Ok(())
    }

    // ---- Model Exchange ----

    pub fn set_time(&mut self, t: f64) -> Result<(), Error> {
        if !t.is_finite() {
            return Err(Error::new(format!("time = {t} is not finite")));
        }
        if t != self.time {
            self.time = t;
            self.stale = true;
        }
        Ok(())
    }

    fn check_nx(&self, n: usize, function: &str) -> Result<(), Error> {
        if n == self.desc.states.len() {
            Ok(())
        } else {
            Err(Error::new(format!(
                "{function}: nx = {n}, but {} has {} continuous states",
                self.desc.info.model_identifier,
                self.desc.states.len()
            )))
        }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Error> {
        self.check_nx(x.len(), "fmi2SetContinuousStates")?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = &self
                .desc
                .variable(VarType::Real, self.desc.states[i])
                .expect("state")
                .name;
            return Err(Error::new(format!(
                "state '{name}' = {} is not finite; states rejected",
                x[i]
            )));
        }
        for (&vr, &v) in self.desc.states.iter().zip(x) {
            self.values.set_real(vr, v);
        }
        self.stale = true;
        Ok(())
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<(), Error> {
        self.check_nx(x.len(), "fmi2GetContinuousStates")?;
        for (o, &vr) in x.iter_mut().zip(&self.desc.states) {
            *o = self.values.real(vr);
        }
        Ok(())
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), Error> {
        self.check_nx(dx.len(), "fmi2GetDerivatives")?;
        self.refresh()?;
        for (o, &vr) in dx.iter_mut().zip(&self.desc.derivatives) {
            *o = self.values.real(vr);
        }
        Ok(())
    }

    pub fn get_nominals(&self, x: &mut [f64]) -> Result<(), Error> {
        self.check_nx(x.len(), "fmi2GetNominalsOfContinuousStates")?;
        x.copy_from_slice(&self.desc.state_nominals);
        Ok(())
    }

    /// `fmi2NewDiscreteStates`: handle a due time event; returns the next event time.
    pub fn new_discrete_states(&mut self) -> Result<Option<f64>, Error> {
        self.refresh()?;
        let unit = self.unit.as_mut().expect("refreshed");
        if let Some(te) = unit.next_event_time()
            && self.time >= te - time_eps(te)
        {
            self.log.event(&format!("time event at t = {}", self.time));
            unit.event_update(self.time, &mut self.values, &self.log)?;
            unit.evaluate(self.time, &mut self.values, &self.log)?;
            if let Err(e) = self.check_finite(&self.desc.computed, self.time) {
                self.stale = true;
                return Err(e);
            }
        }
        Ok(self.unit.as_ref().and_then(|u| u.next_event_time()))
    }

    pub fn next_event_time(&self) -> Option<f64> {
        self.unit.as_ref().and_then(|u| u.next_event_time())
    }

    // ---- Co-Simulation ----

    /// `fmi2DoStep`: integrate from `t` to `t + h` with the inputs held, in equal substeps no
    /// longer than the unit's maximum internal step, stopping at the unit's sample instants.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let plan = self.plan_step(t, h)?;
        self.step(t, h, plan)
    }

    /// The arguments of `fmi2DoStep`: a rejected call leaves the instance as it was.
    #[inline]
    pub fn check_step(&self, t: f64, h: f64) -> Result<(), Error> {
        let t_end = t + h;
        let ok = h.is_finite()
            && h > 0.0
            && t.is_finite()
            && (t - self.time).abs() <= 1e-9 * t.abs().max(1.0)
            && t_end.is_finite()
            && t_end > t;
        if ok {
            Ok(())
        } else {
            Err(self.step_refused(t, h))
        }
    }

    /// Why [`Self::check_step`] refused `t` and `h`.
    #[cold]
    fn step_refused(&self, t: f64, h: f64) -> Error {
        let (ts, hs) = (num(t), num(h));
        Error::new(if !(h.is_finite() && h > 0.0) {
            format!("communicationStepSize = {hs} must be finite and > 0")
        } else if !t.is_finite() || (t - self.time).abs() > 1e-9 * t.abs().max(1.0) {
            format!(
                "currentCommunicationPoint = {ts} does not match the FMU time {}",
                num(self.time)
            )
        } else if !(t + h).is_finite() {
            format!(
                "currentCommunicationPoint + communicationStepSize = {ts} + {hs} is not finite; \
                 step refused"
            )
        } else {
            format!(
                "communicationStepSize = {hs} is too small to advance the time from t = {ts} (t + \
                 h == t in double precision); step refused"
            )
        })
    }

    /// Everything `fmi2DoStep` checks before it does any work: the arguments, the outputs at
    /// `t`, and the internal steps it needs against [`MAX_STEPS_PER_CALL`]. An `Err` leaves the
    /// instance as it was (still usable in its mode).
    #[inline]
    pub fn plan_step(&mut self, t: f64, h: f64) -> Result<StepPlan, Error> {
        self.check_step(t, h)?;
        self.refresh()?;
        let desc = self.desc;
        let t_end = t + h;
        let max_step = desc.info.max_internal_step;
        let has_states = !desc.states.is_empty();
        let unit = self.unit.as_mut().expect("refreshed");
        let due = unit
            .next_event_time()
            .is_some_and(|te| te - time_eps(te) <= t_end);
        if !due {
            // Without states a step is one evaluation at t + h.
            if has_states {
                bound(h, substeps(h, max_step), || {
                    format!("RK4 substeps of at most {max_step} s")
                })?;
            }
            return Ok(StepPlan::Integrate);
        }
        let memoryless = unit.sample_is_memoryless();
        let Some(clock) = unit.sample_clock() else {
            return Err(Error::new(format!(
                "{} announces a time event before t + h = {} but exposes no sample clock \
                 (Unit::sample_clock), so the step cannot be bounded; step refused",
                desc.info.model_identifier,
                num(t_end)
            )));
        };
        let clock = *clock;
        let last = clock.last_sample_before(t_end);
        let jumps = memoryless && !has_states;
        let samples = last - clock.samples() as f64;
        let what = || format!("samples every {} s", clock.period());
        // A unit that takes every sample is refused by the work bound first, which says what
        // to do (take smaller steps); only a jump can reach the end of the sample indices.
        if !jumps {
            bound(h, samples, what)?;
        }
        if last.is_nan() || last > MAX_SAMPLE_INDEX {
            return Err(Error::new(format!(
                "communicationStepSize = {} s reaches sample {} of period {} s; sample indices \
                 stop at 2^53, where consecutive sample instants are no longer distinct; step \
                 refused",
                num(h),
                count_text(last),
                clock.period()
            )));
        }
        if jumps {
            return Ok(StepPlan::JumpTo(last as u64));
        }
        if has_states {
            let n = samples + segment_substeps(&clock, last, t, t_end, max_step);
            bound(h, n, || {
                format!("{} and RK4 substeps of at most {max_step} s", what())
            })?;
        }
        Ok(StepPlan::Integrate)
    }

    /// Integrate from `t` to `t + h` as planned by [`Self::plan_step`].
    pub fn step(&mut self, t: f64, h: f64, plan: StepPlan) -> Result<(), Error> {
        if let StepPlan::JumpTo(last) = plan
            && let Some(clock) = self.unit.as_mut().and_then(|u| u.sample_clock())
        {
            // Only the last sample of the step matters (Unit::sample_is_memoryless).
            clock.skip_to(last.saturating_sub(1));
        }
        let t_end = t + h;
        let mut t_now = t;
        // A backstop against a unit whose events disagree with its clock: never unbounded.
        let mut events = 0u64;
        loop {
            let event = self.unit.as_ref().and_then(|u| u.next_event_time());
            let segment_end = match event {
                Some(te) if te < t_end - time_eps(t_end) => te,
                _ => t_end,
            };
            self.integrate(t_now, segment_end)?;
            t_now = segment_end;
            self.time = t_now;
            if let Some(te) = event
                && t_now >= te - time_eps(te)
            {
                events += 1;
                if events > MAX_STEPS_PER_CALL {
                    return Err(Error::new(format!(
                        "more than {MAX_STEPS_PER_CALL} samples before t = {t_end}: the unit's \
                         time events disagree with its sample clock"
                    )));
                }
                let unit = self.unit.as_mut().expect("refreshed");
                unit.event_update(t_now, &mut self.values, &self.log)?;
                unit.evaluate(t_now, &mut self.values, &self.log)?;
                if unit.next_event_time().is_some_and(|n| n <= te) {
                    return Err(Error::new(format!(
                        "sampled unit did not advance its next sample time past t = {te}"
                    )));
                }
            }
            if t_now >= t_end {
                break;
            }
        }
        self.time = t_end;
        self.stale = false;
        self.check_finite(&self.desc.computed, t_end)
    }

    /// Classic RK4 over the declared states, inputs held; ends with outputs evaluated at `t1`.
    fn integrate(&mut self, t0: f64, t1: f64) -> Result<(), Error> {
        let unit = self.unit.as_mut().expect("refreshed");
        let span = t1 - t0;
        if self.desc.states.is_empty() || span <= 0.0 {
            return unit.evaluate(t1, &mut self.values, &self.log);
        }
        let n = substeps(span, self.desc.info.max_internal_step);
        if n.is_nan() || n > MAX_STEPS_PER_CALL as f64 {
            // plan_step refuses such a step; never cast an unbounded count.
            return Err(Error::new(format!(
                "{} RK4 substeps from t = {t0} to {t1} exceed MAX_STEPS_PER_CALL = \
                 {MAX_STEPS_PER_CALL}",
                count_text(n)
            )));
        }
        let n = n as u64;
        let h = span / n as f64;
        let (states, ders) = (&self.desc.states, &self.desc.derivatives);
        for i in 0..n {
            // Time as t0 + i·h, never accumulated.
            let ti = t0 + i as f64 * h;
            for (x0, &vr) in self.x0.iter_mut().zip(states) {
                *x0 = self.values.real(vr);
            }
            // Stage s evaluates at ti + c·h with the states x0 + c·h·k[s-1] (classic RK4).
            for (s, c) in [0.0, 0.5, 0.5, 1.0].into_iter().enumerate() {
                if s > 0 {
                    for (j, &vr) in states.iter().enumerate() {
                        self.values
                            .set_real(vr, self.x0[j] + c * h * self.k[s - 1][j]);
                    }
                }
                unit.evaluate(ti + c * h, &mut self.values, &self.log)?;
                for (j, &vr) in ders.iter().enumerate() {
                    self.k[s][j] = self.values.real(vr);
                }
            }
            for (j, &vr) in states.iter().enumerate() {
                let dx =
                    (self.k[0][j] + 2.0 * self.k[1][j] + 2.0 * self.k[2][j] + self.k[3][j]) / 6.0;
                self.values.set_real(vr, self.x0[j] + h * dx);
            }
            unit.project_states(&mut self.values);
            // The states after the last substep are checked with everything else at the end
            // of the step (Self::step), once.
            if i + 1 < n
                && let Some(vr) = first_non_finite(&self.values, &self.desc.state_runs)
            {
                return Err(self.non_finite(vr, ti + h));
            }
        }
        let unit = self.unit.as_mut().expect("refreshed");
        unit.evaluate(t1, &mut self.values, &self.log)
    }

    // ---- FMU state ----

    pub fn snapshot(&self) -> Snapshot<U> {
        Snapshot {
            mode: self.mode,
            time: self.time,
            values: self.values.clone(),
            unit: self.unit.clone(),
            rebuild: self.rebuild,
            stale: self.stale,
        }
    }

    /// Restore a snapshot whose identity header matched this instance.
    pub fn restore(&mut self, s: &Snapshot<U>) {
        self.mode = s.mode;
        self.time = s.time;
        self.values.clone_from(&s.values);
        self.unit.clone_from(&s.unit);
        self.rebuild = s.rebuild;
        self.stale = s.stale;
    }
}

/// Refuse a step of `h` that needs `n` internal steps (`what`) if that is more than the bound.
/// `what` is only formatted for the message: the accepted step allocates nothing.
fn bound(h: f64, n: f64, what: impl FnOnce() -> String) -> Result<(), Error> {
    if n <= MAX_STEPS_PER_CALL as f64 {
        return Ok(());
    }
    refuse(h, n, what())
}

#[cold]
fn refuse(h: f64, n: f64, what: String) -> Result<(), Error> {
    Err(Error::new(format!(
        "communicationStepSize = {} s needs {} internal steps ({what}), more than \
         MAX_STEPS_PER_CALL = {MAX_STEPS_PER_CALL}; step refused, the FMU is unchanged (take \
         smaller steps)",
        num(h),
        count_text(n)
    )))
}

/// The RK4 substeps of a step from `t` to `t_end` cut at the samples of `clock` up to `last`,
/// as the event loop of [`Instance::step`] takes them (called with at most
/// [`MAX_STEPS_PER_CALL`] samples, so bounded).
fn segment_substeps(
    clock: &crate::SampleClock,
    last: f64,
    t: f64,
    t_end: f64,
    max_step: f64,
) -> f64 {
    let (mut n, mut t_now) = (0.0, t);
    let mut k = clock.samples() as f64 + 1.0;
    while k <= last {
        let te = clock.instant(k);
        if te < t_end - time_eps(t_end) && te > t_now {
            n += substeps(te - t_now, max_step);
            t_now = te;
        }
        k += 1.0;
    }
    if t_end > t_now {
        n += substeps(t_end - t_now, max_step);
    }
    n
}

impl<U: Unit> Snapshot<U> {
    /// A deserialized snapshot must fit this instance's value store and interface, so that
    /// restoring it cannot index out of bounds or leave the instance in a mode of the other
    /// interface.
    pub fn check_fits(&self, desc: &Description, interface: Interface) -> Result<(), Error> {
        if self.values.shape() != desc.shape {
            return Err(Error::new(format!(
                "the FMU state holds {:?} values (Real, Integer, Boolean, String), this FMU {:?}",
                self.values.shape(),
                desc.shape
            )));
        }
        let cs_only = matches!(self.mode, Mode::StepComplete | Mode::StepFailed);
        let me_only = matches!(self.mode, Mode::EventMode | Mode::ContinuousTimeMode);
        if (interface == Interface::ModelExchange && cs_only)
            || (interface == Interface::CoSimulation && me_only)
            || !self.time.is_finite()
        {
            return Err(Error::new(format!(
                "the FMU state's mode {:?} at t = {} is not a state of a {interface:?} instance",
                self.mode, self.time
            )));
        }
        Ok(())
    }
}
