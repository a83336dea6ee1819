//! The co-simulation master: fixed communication step, Gauss-Seidel or Jacobi.
//!
//! Sequence (FMI 2.0 CS state machine): instantiate every component, `fmi2SetupExperiment`,
//! apply the SSD parameter bindings and then the caller's start values, enter initialization
//! mode, propagate outputs to inputs (a few Gauss-Seidel passes of set/get, no stepping, until
//! nothing changes), exit initialization mode, propagate once more, record `t0`; then per
//! communication step `t_k = t0 + k·h` (computed, not accumulated, so there is no drift): set
//! the connected inputs (one batched `fmi2SetReal` per component), `fmi2DoStep(t_k, h)`, get all
//! outputs (one batched `fmi2GetReal` straight into the signal vector), record.
//!
//! Gauss-Seidel steps components in [`crate::order`]'s dependency order, each reading the
//! outputs its producers computed for `t_{k+1}`; Jacobi sets every input from `t_k` first, then
//! steps all, then reads all (what fmpy's `simulate_ssp` does).
//!
//! The loop works on precomputed index tables only: no allocation, hashing or strings per step.

use std::collections::BTreeMap;
use std::fmt;
use std::str::FromStr;
use std::time::{Duration, Instant};

use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

use crate::error::{Error, Result};
use crate::fmu::set_start_value;
use crate::logging;
use crate::recording::Recording;
use crate::system::{ComponentPlan, System};
use crate::value::{Value, split_qualified};

/// Co-simulation algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Sequential, in dependency order; consumers see their producers' new outputs.
    #[default]
    GaussSeidel,
    /// Parallel-in-principle: every component sees the previous communication point.
    Jacobi,
}

impl FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "gauss-seidel" | "gauss_seidel" | "gaussseidel" | "gs" => Ok(Algorithm::GaussSeidel),
            "jacobi" => Ok(Algorithm::Jacobi),
            other => Err(format!(
                "unknown algorithm '{other}' (gauss-seidel or jacobi)"
            )),
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Jacobi => "jacobi",
        })
    }
}

/// What to run; unset fields come from the system's `DefaultExperiment`.
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step: Option<f64>,
    pub algorithm: Option<Algorithm>,
    /// Record every N-th communication point (and the last); 0 or 1 records all.
    pub record_every: usize,
    /// Start values `component.variable` = value, applied after the SSD bindings, in order.
    pub start_values: Vec<(String, Value)>,
}

/// Stop time used when neither the options nor the system give one.
pub const DEFAULT_STOP_TIME: f64 = 10.0;

/// The outcome of a run: the rows recorded up to the end or the failure.
#[derive(Debug)]
pub struct Run {
    pub recording: Recording,
    /// Why the run stopped early, if it did.
    pub error: Option<Error>,
    /// Communication steps completed.
    pub steps: usize,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    pub algorithm: Algorithm,
    /// Simulated time reached, from the start time.
    pub sim_time: f64,
    /// Wall-clock time of the stepping loop (not of loading or initialization).
    pub wall_time: Duration,
    /// Wall-clock time of initialization (enter/exit initialization mode, propagation).
    pub init_time: Duration,
}

impl Run {
    /// Whether the run reached its stop time.
    pub fn completed(&self) -> bool {
        self.error.is_none()
    }

    /// Simulated seconds per wall-clock second.
    pub fn realtime_factor(&self) -> f64 {
        let w = self.wall_time.as_secs_f64();
        if w > 0.0 {
            self.sim_time / w
        } else {
            f64::INFINITY
        }
    }

    /// The recording, or the error that stopped the run.
    pub fn into_result(self) -> Result<Recording> {
        match self.error {
            None => Ok(self.recording),
            Some(e) => Err(e),
        }
    }
}

/// Per-component run-time state: the instance and its scratch buffers.
struct Slot {
    inst: InstanceCS,
    in_real: Vec<f64>,
    in_int: Vec<i32>,
    in_bool: Vec<i32>,
    out_int: Vec<i32>,
    out_bool: Vec<i32>,
}

/// An instantiated system with its start values applied, ready to [`run`](Simulation::run).
pub struct Simulation<'s> {
    system: &'s System,
    slots: Vec<Slot>,
    signals: Vec<f64>,
    start_time: f64,
    stop_time: f64,
    step: f64,
    n_steps: usize,
    last_step: f64,
    algorithm: Algorithm,
    record_every: usize,
    state: State,
    init_time: Duration,
}

/// Where a [`Simulation`] is in its one-shot life.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    New,
    Initialized,
    Failed,
    Done,
}

impl<'s> Simulation<'s> {
    /// Instantiate every component and apply the start values (bindings, then `options`).
    pub fn new(system: &'s System, options: &Options) -> Result<Self> {
        logging::install();
        let x = Experiment::resolve(system, options)?;
        let (n_steps, last_step) = time_grid(x.start_time, x.stop_time, x.step);
        let extra = resolve_start_values(system, options)?;
        logging::clear();
        let slots = (0..system.components.len())
            .map(|ci| instantiate(system, ci, &x, &extra[ci]))
            .collect::<Result<Vec<_>>>()?;
        Ok(Simulation {
            system,
            slots,
            signals: vec![0.0; system.signal_names.len()],
            start_time: x.start_time,
            stop_time: x.stop_time,
            step: x.step,
            n_steps,
            last_step,
            algorithm: x.algorithm,
            record_every: options.record_every.max(1),
            state: State::New,
            init_time: Duration::ZERO,
        })
    }

    /// Communication steps the run will take.
    pub fn steps(&self) -> usize {
        self.n_steps
    }

    /// Initialize (unless [`initialize`](Simulation::initialize) was called), step to the stop
    /// time, terminate the FMUs, and return what was recorded (also on failure). Runs once: the
    /// FMUs are not reset, so a second call returns an error.
    pub fn run(&mut self) -> Run {
        let mut recording = Recording::new(self.system.signal_names.clone());
        recording.reserve(self.n_steps / self.record_every + 2);
        let mut run = Run {
            recording,
            error: None,
            steps: 0,
            start_time: self.start_time,
            stop_time: self.stop_time,
            step: self.step,
            algorithm: self.algorithm,
            sim_time: 0.0,
            wall_time: Duration::ZERO,
            init_time: Duration::ZERO,
        };
        match self.state {
            State::New => {
                if let Err(e) = self.initialize() {
                    run.init_time = self.init_time;
                    run.error = Some(e);
                    return run;
                }
            }
            State::Initialized => {}
            State::Failed | State::Done => {
                run.error = Some(Error::Config(
                    "this simulation already ran or failed to initialize; create a new one".into(),
                ));
                return run;
            }
        }
        self.state = State::Done;
        run.init_time = self.init_time;
        run.recording.push(self.start_time, &self.signals);

        let started = Instant::now();
        let result = self.step_loop(&mut run);
        run.wall_time = started.elapsed();
        match result {
            Ok(()) => {
                run.sim_time = self.stop_time - self.start_time;
                for s in &mut self.slots {
                    let _ = Common::terminate(&mut s.inst);
                }
            }
            Err(e) => run.error = Some(e),
        }
        run
    }

    fn step_loop(&mut self, run: &mut Run) -> Result<()> {
        let sys = self.system;
        let (t0, h, n) = (self.start_time, self.step, self.n_steps);
        let every = self.record_every;
        for k in 0..n {
            let t = t0 + k as f64 * h;
            let (h_k, t_next) = if k + 1 == n {
                (self.last_step, self.stop_time)
            } else {
                (h, t0 + (k + 1) as f64 * h)
            };
            let r = match self.algorithm {
                Algorithm::GaussSeidel => {
                    let mut r = Ok(());
                    for &ci in &sys.order {
                        let plan = &sys.components[ci];
                        let slot = &mut self.slots[ci];
                        if let Err(e) = step_one(plan, slot, &mut self.signals, t, h_k) {
                            r = Err((ci, e));
                            break;
                        }
                    }
                    r
                }
                Algorithm::Jacobi => self.jacobi_step(t, h_k),
            };
            if let Err((ci, e)) = r {
                run.sim_time = t - t0;
                return Err(self.fmu_error(ci, t, "fmi2DoStep", e));
            }
            run.steps = k + 1;
            if (k + 1) % every == 0 || k + 1 == n {
                run.recording.push(t_next, &self.signals);
            }
        }
        Ok(())
    }

    fn jacobi_step(&mut self, t: f64, h: f64) -> std::result::Result<(), (usize, Fmi2Error)> {
        let sys = self.system;
        for (ci, plan) in sys.components.iter().enumerate() {
            set_inputs(plan, &mut self.slots[ci], &self.signals).map_err(|e| (ci, e))?;
        }
        for (ci, slot) in self.slots.iter_mut().enumerate() {
            slot.inst.do_step(t, h, true).map_err(|e| (ci, e))?;
        }
        for (ci, plan) in sys.components.iter().enumerate() {
            get_outputs(plan, &mut self.slots[ci], &mut self.signals).map_err(|e| (ci, e))?;
        }
        Ok(())
    }

    /// Enter and exit initialization mode and propagate the initial outputs. [`run`] does this
    /// itself; calling it first separates its cost (an FMU may load its data files here) from
    /// the stepping, as the benchmark does. Call at most once.
    ///
    /// [`run`]: Simulation::run
    pub fn initialize(&mut self) -> Result<()> {
        if self.state != State::New {
            return Err(Error::Config(
                "initialize may be called once, before run".into(),
            ));
        }
        logging::clear();
        let started = Instant::now();
        let r = self.initialize_inner();
        self.init_time = started.elapsed();
        self.state = if r.is_ok() {
            State::Initialized
        } else {
            State::Failed
        };
        r
    }

    fn initialize_inner(&mut self) -> Result<()> {
        let sys = self.system;
        let identity: Vec<usize> = (0..sys.components.len()).collect();
        initialize_slots(
            sys,
            &sys.order,
            &identity,
            &mut self.slots,
            &mut self.signals,
            self.start_time,
        )
    }

    fn fmu_error(&self, ci: usize, t: f64, call: &str, e: Fmi2Error) -> Error {
        fmu_error(self.system, ci, t, call, e)
    }
}

/// Start, stop, step and algorithm of a run: `options`, else the system's `DefaultExperiment`.
struct Experiment {
    start_time: f64,
    stop_time: f64,
    step: f64,
    algorithm: Algorithm,
}

impl Experiment {
    fn resolve(system: &System, options: &Options) -> Result<Experiment> {
        let de = &system.structure.default_experiment;
        let start_time = options.start_time.unwrap_or(de.start_time);
        let stop_time = options
            .stop_time
            .or(de.stop_time)
            .unwrap_or(DEFAULT_STOP_TIME.max(start_time));
        let step = options
            .step
            .or(de.step_size)
            .unwrap_or(crate::ssd::DEFAULT_STEP);
        let algorithm = options.algorithm.or(de.algorithm).unwrap_or_default();
        if !(step.is_finite() && step > 0.0) {
            return Err(Error::Config(format!("step {step} must be positive")));
        }
        if !(start_time.is_finite() && stop_time.is_finite()) || stop_time < start_time {
            return Err(Error::Config(format!(
                "stop time {stop_time} must not be before start time {start_time}"
            )));
        }
        Ok(Experiment {
            start_time,
            stop_time,
            step,
            algorithm,
        })
    }
}

/// A start value resolved to its component: (variable index, value, the name as given).
type ResolvedStart<'a> = (usize, &'a Value, &'a str);

/// Resolve the start values to components and variables before touching any FMU, so a typo
/// fails fast and clearly. Indexed by component.
fn resolve_start_values<'a>(
    system: &System,
    options: &'a Options,
) -> Result<Vec<Vec<ResolvedStart<'a>>>> {
    let mut extra: Vec<Vec<ResolvedStart<'a>>> = vec![Vec::new(); system.components.len()];
    for (name, value) in &options.start_values {
        let (c, v) = split_qualified(name)
            .ok_or_else(|| Error::Config(format!("'{name}': expected component.variable")))?;
        let ci = system
            .components
            .iter()
            .position(|p| p.name == c)
            .ok_or_else(|| {
                Error::Config(format!(
                    "'{name}': no component '{c}' (the system has {})",
                    component_list(system)
                ))
            })?;
        let fmu = &system.fmus[system.components[ci].fmu];
        let vi = fmu.index_of(v).ok_or_else(|| {
            Error::Config(format!("'{name}': component '{c}' has no variable '{v}'"))
        })?;
        extra[ci].push((vi, value, name.as_str()));
    }
    Ok(extra)
}

/// Instantiate component `ci`, set up the experiment, and apply its SSD bindings and then
/// `extra`.
fn instantiate(
    system: &System,
    ci: usize,
    x: &Experiment,
    extra: &[ResolvedStart<'_>],
) -> Result<Slot> {
    let plan = &system.components[ci];
    let fmu = &system.fmus[plan.fmu];
    let serr = |m: String| Error::Setup {
        component: plan.name.clone(),
        message: logging::failure_text(&plan.name, &m),
    };
    let mut inst = fmu
        .import
        .instantiate_cs(&plan.name, false, false)
        .map_err(|e| {
            serr(format!(
                "cannot instantiate {}: {}",
                fmu.path.display(),
                crate::fmu::fmi_error_text(&e)
            ))
        })?;
    let cats = fmu.error_categories();
    if !cats.is_empty() {
        // Errors and warnings only: `logAll` would log every step.
        let _ = Common::set_debug_logging(&mut inst, true, &cats);
    }
    Common::setup_experiment(&mut inst, None, x.start_time, Some(x.stop_time))
        .map_err(|e| serr(format!("fmi2SetupExperiment: {e:?}")))?;
    for (vi, value) in &plan.bindings {
        set_start_value(&mut inst, &fmu.variables[*vi], value)
            .map_err(|m| serr(format!("parameter binding: {m}")))?;
    }
    for (vi, value, name) in extra {
        set_start_value(&mut inst, &fmu.variables[*vi], value)
            .map_err(|m| serr(format!("{name}: {m}")))?;
    }
    Ok(Slot {
        inst,
        in_real: vec![0.0; plan.in_real_vrs.len()],
        in_int: vec![0; plan.in_int_vrs.len()],
        in_bool: vec![0; plan.in_bool_vrs.len()],
        out_int: vec![0; plan.out_int_vrs.len()],
        out_bool: vec![0; plan.out_bool_vrs.len()],
    })
}

/// Enter and exit initialization mode for the components `order` (Gauss-Seidel order;
/// `slots[slot_of[ci]]` is component `ci`'s instance), propagating outputs to inputs inside
/// initialization mode and once more after it.
fn initialize_slots(
    sys: &System,
    order: &[usize],
    slot_of: &[usize],
    slots: &mut [Slot],
    signals: &mut [f64],
    t0: f64,
) -> Result<()> {
    for &ci in order {
        Common::enter_initialization_mode(&mut slots[slot_of[ci]].inst)
            .map_err(|e| fmu_error(sys, ci, t0, "fmi2EnterInitializationMode", e))?;
    }
    // Inputs can be set and outputs read in initialization mode; doing it here lets the
    // FMUs leave initialization with consistent inputs instead of their start values.
    propagate(sys, order, slot_of, slots, signals, t0)?;
    for &ci in order {
        Common::exit_initialization_mode(&mut slots[slot_of[ci]].inst)
            .map_err(|e| fmu_error(sys, ci, t0, "fmi2ExitInitializationMode", e))?;
    }
    propagate(sys, order, slot_of, slots, signals, t0)
}

/// Read every output, then Gauss-Seidel passes of set-inputs/get-outputs until the signals
/// stop changing (at most one pass per component plus one, enough for any acyclic chain).
fn propagate(
    sys: &System,
    order: &[usize],
    slot_of: &[usize],
    slots: &mut [Slot],
    signals: &mut [f64],
    t0: f64,
) -> Result<()> {
    for &ci in order {
        get_outputs(&sys.components[ci], &mut slots[slot_of[ci]], signals)
            .map_err(|e| fmu_error(sys, ci, t0, "fmi2GetReal", e))?;
    }
    let mut previous = signals.to_vec();
    for _ in 0..=order.len() {
        for &ci in order {
            let plan = &sys.components[ci];
            let slot = &mut slots[slot_of[ci]];
            let r = match set_inputs(plan, slot, signals) {
                Ok(()) => get_outputs(plan, slot, signals),
                Err(e) => Err(e),
            };
            if let Err(e) = r {
                return Err(fmu_error(sys, ci, t0, "initial propagation", e));
            }
        }
        let same = previous
            .iter()
            .zip(signals.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits());
        if same {
            break;
        }
        previous.copy_from_slice(signals);
    }
    Ok(())
}

fn fmu_error(sys: &System, ci: usize, t: f64, call: &str, e: Fmi2Error) -> Error {
    let name = &sys.components[ci].name;
    Error::Fmu {
        component: name.clone(),
        time: t,
        message: logging::failure_text(name, &format!("{call} returned {e:?}")),
    }
}

/// The outputs of the components `targets` at the start time, as their FMUs give them after
/// initialization, without a step: only `targets` and the components upstream of them (through
/// the system's connections) are instantiated, with the SSD bindings and `options`' start
/// values. This is how a scenario reads a reference unit's state at `t0` to start the plant
/// in it (ARCHITECTURE.md §7). Keys are `<component>.<variable>`.
pub fn initial_outputs(
    system: &System,
    options: &Options,
    targets: &[&str],
) -> Result<BTreeMap<String, f64>> {
    logging::install();
    let x = Experiment::resolve(system, options)?;
    let members = upstream_of(system, targets)?;
    let extra = resolve_start_values(system, options)?;
    logging::clear();
    let mut slot_of = vec![usize::MAX; system.components.len()];
    let mut slots = Vec::with_capacity(members.len());
    for &ci in &members {
        slot_of[ci] = slots.len();
        slots.push(instantiate(system, ci, &x, &extra[ci])?);
    }
    let mut signals = vec![0.0; system.signal_names.len()];
    initialize_slots(
        system,
        &members,
        &slot_of,
        &mut slots,
        &mut signals,
        x.start_time,
    )?;
    for s in &mut slots {
        let _ = Common::terminate(&mut s.inst);
    }
    let mut out = BTreeMap::new();
    for &ci in &members {
        let plan = &system.components[ci];
        let n = plan.out_real_vrs.len() + plan.out_int_vrs.len() + plan.out_bool_vrs.len();
        let range = plan.signal_offset..plan.signal_offset + n;
        for (name, x) in system.signal_names[range.clone()]
            .iter()
            .zip(&signals[range])
        {
            out.insert(name.clone(), *x);
        }
    }
    Ok(out)
}

/// `targets` and every component that drives one of them, directly or through others, in
/// Gauss-Seidel order.
fn upstream_of(system: &System, targets: &[&str]) -> Result<Vec<usize>> {
    let index = |name: &str| system.components.iter().position(|c| c.name == name);
    let mut member = vec![false; system.components.len()];
    for t in targets {
        let ci = index(t).ok_or_else(|| {
            Error::Config(format!(
                "no component '{t}' (the system has {})",
                component_list(system)
            ))
        })?;
        member[ci] = true;
    }
    loop {
        let mut grew = false;
        for c in &system.structure.connections {
            let (s, e) = (index(&c.start_element), index(&c.end_element));
            if let (Some(s), Some(e)) = (s, e)
                && member[e]
                && !member[s]
            {
                member[s] = true;
                grew = true;
            }
        }
        if !grew {
            break;
        }
    }
    Ok(system
        .order
        .iter()
        .copied()
        .filter(|&ci| member[ci])
        .collect())
}

/// Number of steps and the size of the last one: `h` throughout when `h` divides the span (to
/// rounding), else a shorter final step that lands exactly on the stop time.
pub fn time_grid(start: f64, stop: f64, h: f64) -> (usize, f64) {
    let span = stop - start;
    if span <= 0.0 {
        return (0, h);
    }
    let ratio = span / h;
    let n = ratio.round();
    if n >= 1.0 && (ratio - n).abs() <= 1e-9 * ratio.max(1.0) {
        let n = n as usize;
        (n, stop - (start + (n - 1) as f64 * h))
    } else {
        let n = ratio.ceil() as usize;
        (n, stop - (start + (n - 1) as f64 * h))
    }
}

/// One Gauss-Seidel stage: inputs from the current signals, step, outputs back into them.
#[inline]
fn step_one(
    plan: &ComponentPlan,
    slot: &mut Slot,
    signals: &mut [f64],
    t: f64,
    h: f64,
) -> std::result::Result<(), Fmi2Error> {
    set_inputs(plan, slot, signals)?;
    slot.inst.do_step(t, h, true)?;
    get_outputs(plan, slot, signals)
}

#[inline]
fn set_inputs(
    plan: &ComponentPlan,
    slot: &mut Slot,
    signals: &[f64],
) -> std::result::Result<(), Fmi2Error> {
    if !plan.in_real_vrs.is_empty() {
        for (dst, &src) in slot.in_real.iter_mut().zip(&plan.in_real_src) {
            *dst = signals[src];
        }
        slot.inst.set_real(&plan.in_real_vrs, &slot.in_real)?;
    }
    if !plan.in_int_vrs.is_empty() {
        for (dst, &src) in slot.in_int.iter_mut().zip(&plan.in_int_src) {
            *dst = signals[src] as i32;
        }
        slot.inst.set_integer(&plan.in_int_vrs, &slot.in_int)?;
    }
    if !plan.in_bool_vrs.is_empty() {
        for (dst, &src) in slot.in_bool.iter_mut().zip(&plan.in_bool_src) {
            *dst = (signals[src] != 0.0) as i32;
        }
        slot.inst.set_boolean(&plan.in_bool_vrs, &slot.in_bool)?;
    }
    Ok(())
}

#[inline]
fn get_outputs(
    plan: &ComponentPlan,
    slot: &mut Slot,
    signals: &mut [f64],
) -> std::result::Result<(), Fmi2Error> {
    let mut off = plan.signal_offset;
    let nr = plan.out_real_vrs.len();
    if nr > 0 {
        slot.inst
            .get_real(&plan.out_real_vrs, &mut signals[off..off + nr])?;
        off += nr;
    }
    if !plan.out_int_vrs.is_empty() {
        slot.inst
            .get_integer(&plan.out_int_vrs, &mut slot.out_int)?;
        for (dst, &v) in signals[off..].iter_mut().zip(&slot.out_int) {
            *dst = v as f64;
        }
        off += plan.out_int_vrs.len();
    }
    if !plan.out_bool_vrs.is_empty() {
        slot.inst
            .get_boolean(&plan.out_bool_vrs, &mut slot.out_bool)?;
        for (dst, &v) in signals[off..].iter_mut().zip(&slot.out_bool) {
            *dst = (v != 0) as i32 as f64;
        }
    }
    Ok(())
}

fn component_list(system: &System) -> String {
    system
        .components
        .iter()
        .map(|c| format!("'{}'", c.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Load, run and return the recording of a system in one call.
pub fn simulate(path: impl AsRef<std::path::Path>, options: &Options) -> Result<Recording> {
    let system = System::load(path)?;
    Simulation::new(&system, options)?.run().into_result()
}
