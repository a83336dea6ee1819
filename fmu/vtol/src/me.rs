//! Model Exchange: run one FMU with the master's own integrator.
//!
//! This is what the model-exchange unit tests call: it exercises the FMU's `fmi2GetDerivatives`,
//! event handling and `InitialUnknowns` the way an external ODE solver would, without the FMU's
//! own Co-Simulation integrator in the loop.
//!
//! Integration is classical fixed-step RK4 on the continuous states with the inputs held at their
//! start values. Time events are honoured exactly: a step is cut at `nextEventTime`, the FMU is
//! put in event mode and `fmi2NewDiscreteStates` is iterated until it needs no more; then
//! continuous-time mode resumes (re-reading the states if they were re-initialized). State events
//! are detected by a sign change of an event indicator over a step and handled at the step's end
//! (no root finding: the event is located to within one step). `fmi2CompletedIntegratorStep` is
//! called after every accepted step and its `enterEventMode` honoured.

use std::path::Path;

use fmi::EventFlags;
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::instance::{Common, InstanceME, ModelExchange};
use fmi::traits::FmiImport;

use crate::error::{Error, Result};
use crate::fmu::{Fmu, VarType, set_start_value};
use crate::logging;
use crate::master::time_grid;
use crate::recording::Recording;
use crate::value::Value;

/// Settings for [`simulate`]; unset fields come from the FMU's `DefaultExperiment`.
#[derive(Debug, Clone, Default)]
pub struct MeOptions {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// Integration step (also the output interval); default the FMU's `stepSize`, else 1 ms.
    pub step: Option<f64>,
    /// Start values by variable name, applied before initialization in order.
    pub start_values: Vec<(String, Value)>,
    /// Record every N-th step (and the last); 0 or 1 records all.
    pub record_every: usize,
}

/// Event iterations allowed at one time instant before giving up.
const MAX_EVENT_ITERATIONS: usize = 1000;

/// Import `path` and simulate it as Model Exchange. Columns are the FMU's output names.
pub fn simulate(path: impl AsRef<Path>, options: &MeOptions) -> Result<Recording> {
    let fmu = Fmu::load(path.as_ref())?;
    simulate_fmu(&fmu, options)
}

/// Simulate an already imported FMU as Model Exchange.
pub fn simulate_fmu(fmu: &Fmu, options: &MeOptions) -> Result<Recording> {
    logging::install();
    let md = fmu.import.model_description();
    let me = md.model_exchange.as_ref().ok_or_else(|| Error::FmuImport {
        path: fmu.path.clone(),
        message: "no Model Exchange interface".into(),
    })?;
    let name = me.model_identifier.clone();
    let t0 = options.start_time.or(fmu.default_start).unwrap_or(0.0);
    let stop = options.stop_time.or(fmu.default_stop).unwrap_or(1.0);
    let h = options.step.or(fmu.default_step).unwrap_or(1e-3);
    if !(h.is_finite() && h > 0.0) {
        return Err(Error::Config(format!("step {h} must be positive")));
    }
    if !(t0.is_finite() && stop.is_finite()) || stop < t0 {
        return Err(Error::Config(format!(
            "stop time {stop} must not be before start time {t0}"
        )));
    }
    let every = options.record_every.max(1);

    // Output tables, as in the co-simulation master.
    let mut names = Vec::new();
    let (mut real_vrs, mut int_vrs, mut bool_vrs) = (Vec::new(), Vec::new(), Vec::new());
    for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
        for oi in fmu.outputs() {
            let v = &fmu.variables[oi];
            if v.ty == ty {
                names.push(v.name.clone());
                match ty {
                    VarType::Real => real_vrs.push(v.value_reference),
                    VarType::Integer => int_vrs.push(v.value_reference),
                    _ => bool_vrs.push(v.value_reference),
                }
            }
        }
    }
    let starts = fmu.start_variables(&options.start_values)?;

    logging::clear();
    let serr = |m: String| Error::Setup {
        component: name.clone(),
        message: logging::failure_text(&name, &m),
    };
    let mut inst = fmu
        .import
        .instantiate_me(&name, false, false)
        .map_err(|e| {
            serr(format!(
                "cannot instantiate: {}",
                crate::fmu::fmi_error_text(&e)
            ))
        })?;
    let cats = fmu.error_categories();
    if !cats.is_empty() {
        let _ = Common::set_debug_logging(&mut inst, true, &cats);
    }
    Common::setup_experiment(&mut inst, None, t0, Some(stop))
        .map_err(|e| serr(format!("fmi2SetupExperiment: {e:?}")))?;
    for (var, v) in starts {
        set_start_value(&mut inst, var, v).map_err(serr)?;
    }

    let mut run = MeRun {
        inst,
        x: vec![0.0; fmu.num_states],
        dx: vec![0.0; fmu.num_states],
        k: [
            vec![0.0; fmu.num_states],
            vec![0.0; fmu.num_states],
            vec![0.0; fmu.num_states],
            vec![0.0; fmu.num_states],
        ],
        xs: vec![0.0; fmu.num_states],
        z: vec![0.0; fmu.num_event_indicators],
        z_prev: vec![0.0; fmu.num_event_indicators],
        flags: EventFlags::default(),
        next_event: None,
        out: vec![0.0; names.len()],
        int_buf: vec![0; int_vrs.len()],
        bool_buf: vec![0; bool_vrs.len()],
        real_vrs,
        int_vrs,
        bool_vrs,
    };

    let (n_steps, _) = time_grid(t0, stop, h);
    let mut rec = Recording::new(names);
    rec.reserve(n_steps / every + 2);

    let at = |t: f64, call: &str, e: Fmi2Error| Error::Fmu {
        component: name.clone(),
        time: t,
        message: logging::failure_text(&name, &format!("{call} returned {e:?}")),
    };
    Common::enter_initialization_mode(&mut run.inst)
        .map_err(|e| at(t0, "fmi2EnterInitializationMode", e))?;
    Common::exit_initialization_mode(&mut run.inst)
        .map_err(|e| at(t0, "fmi2ExitInitializationMode", e))?;
    let mut terminated = run
        .event_iteration()
        .map_err(|e| at(t0, "fmi2NewDiscreteStates", e))?;
    run.inst
        .enter_continuous_time_mode()
        .map_err(|e| at(t0, "fmi2EnterContinuousTimeMode", e))?;
    run.refresh_states()
        .map_err(|e| at(t0, "fmi2GetContinuousStates", e))?;
    run.outputs().map_err(|e| at(t0, "fmi2GetReal", e))?;
    rec.push(t0, &run.out);

    let mut t = t0;
    for k in 0..n_steps {
        if terminated {
            break;
        }
        let t_grid = if k + 1 == n_steps {
            stop
        } else {
            t0 + (k + 1) as f64 * h
        };
        // Integrate to the grid point, cutting at time events.
        while t < t_grid {
            let tol = 1e-12 * t_grid.abs().max(1.0);
            let mut t_end = t_grid;
            if let Some(te) = run.next_event
                && te > t + tol
                && te < t_end
            {
                t_end = te;
            }
            run.rk4(t, t_end - t)
                .map_err(|e| at(t, "fmi2GetDerivatives", e))?;
            t = if (t_grid - t_end).abs() <= tol {
                t_grid
            } else {
                t_end
            };
            run.inst.set_time(t).map_err(|e| at(t, "fmi2SetTime", e))?;
            if !run.x.is_empty() {
                run.inst
                    .set_continuous_states(&run.x)
                    .map_err(|e| at(t, "fmi2SetContinuousStates", e))?;
            }
            let (mut enter, mut term) = (false, false);
            run.inst
                .completed_integrator_step(true, &mut enter, &mut term)
                .map_err(|e| at(t, "fmi2CompletedIntegratorStep", e))?;
            if term {
                terminated = true;
                break;
            }
            let state_event = run
                .state_event()
                .map_err(|e| at(t, "fmi2GetEventIndicators", e))?;
            let time_event = run.next_event.is_some_and(|te| t >= te - tol);
            if enter || state_event || time_event {
                run.inst
                    .enter_event_mode()
                    .map_err(|e| at(t, "fmi2EnterEventMode", e))?;
                terminated = run
                    .event_iteration()
                    .map_err(|e| at(t, "fmi2NewDiscreteStates", e))?;
                run.inst
                    .enter_continuous_time_mode()
                    .map_err(|e| at(t, "fmi2EnterContinuousTimeMode", e))?;
                run.refresh_states()
                    .map_err(|e| at(t, "fmi2GetContinuousStates", e))?;
                if terminated {
                    break;
                }
            }
        }
        if (k + 1) % every == 0 || k + 1 == n_steps || terminated {
            run.outputs().map_err(|e| at(t, "fmi2GetReal", e))?;
            rec.push(t, &run.out);
        }
    }
    let _ = Common::terminate(&mut run.inst);
    Ok(rec)
}

/// Buffers of one Model Exchange run (allocated once).
struct MeRun {
    inst: InstanceME,
    x: Vec<f64>,
    dx: Vec<f64>,
    k: [Vec<f64>; 4],
    xs: Vec<f64>,
    z: Vec<f64>,
    z_prev: Vec<f64>,
    flags: EventFlags,
    next_event: Option<f64>,
    out: Vec<f64>,
    int_buf: Vec<i32>,
    bool_buf: Vec<i32>,
    real_vrs: Vec<u32>,
    int_vrs: Vec<u32>,
    bool_vrs: Vec<u32>,
}

impl MeRun {
    /// `fmi2NewDiscreteStates` until the FMU needs no further iteration; returns whether it
    /// asked to terminate. Leaves `next_event` at the announced next time event.
    fn event_iteration(&mut self) -> std::result::Result<bool, Fmi2Error> {
        for _ in 0..MAX_EVENT_ITERATIONS {
            self.flags.reset();
            self.inst.new_discrete_states(&mut self.flags)?;
            if self.flags.terminate_simulation {
                return Ok(true);
            }
            if !self.flags.discrete_states_need_update {
                self.next_event = self.flags.next_event_time;
                return Ok(false);
            }
        }
        Err(Fmi2Error::Error)
    }

    /// Re-read states and event indicators (after initialization or an event).
    fn refresh_states(&mut self) -> std::result::Result<(), Fmi2Error> {
        if !self.x.is_empty() {
            self.inst.get_continuous_states(&mut self.x)?;
        }
        if !self.z.is_empty() {
            self.inst.get_event_indicators(&mut self.z_prev)?;
        }
        Ok(())
    }

    /// Whether an event indicator changed sign since the last accepted step.
    fn state_event(&mut self) -> std::result::Result<bool, Fmi2Error> {
        if self.z.is_empty() {
            return Ok(false);
        }
        self.inst.get_event_indicators(&mut self.z)?;
        let crossed = self
            .z
            .iter()
            .zip(&self.z_prev)
            .any(|(&a, &b)| (a > 0.0) != (b > 0.0));
        self.z_prev.copy_from_slice(&self.z);
        Ok(crossed)
    }

    fn derivatives(
        &mut self,
        t: f64,
        use_xs: bool,
        slot: usize,
    ) -> std::result::Result<(), Fmi2Error> {
        self.inst.set_time(t)?;
        let x = if use_xs { &self.xs } else { &self.x };
        self.inst.set_continuous_states(x)?;
        self.inst.get_derivatives(&mut self.dx)?;
        self.k[slot].copy_from_slice(&self.dx);
        Ok(())
    }

    /// One classical RK4 step of size `h` from `t`, updating `x`.
    fn rk4(&mut self, t: f64, h: f64) -> std::result::Result<(), Fmi2Error> {
        if self.x.is_empty() || h <= 0.0 {
            return Ok(());
        }
        self.derivatives(t, false, 0)?;
        for (stage, (c, a)) in [(0.5, 0.5), (0.5, 0.5), (1.0, 1.0)].into_iter().enumerate() {
            for i in 0..self.x.len() {
                self.xs[i] = self.x[i] + a * h * self.k[stage][i];
            }
            self.derivatives(t + c * h, true, stage + 1)?;
        }
        for i in 0..self.x.len() {
            self.x[i] +=
                h / 6.0 * (self.k[0][i] + 2.0 * self.k[1][i] + 2.0 * self.k[2][i] + self.k[3][i]);
        }
        Ok(())
    }

    /// All outputs into `out` (Reals, then Integers, then Booleans).
    fn outputs(&mut self) -> std::result::Result<(), Fmi2Error> {
        let nr = self.real_vrs.len();
        if nr > 0 {
            self.inst.get_real(&self.real_vrs, &mut self.out[..nr])?;
        }
        if !self.int_vrs.is_empty() {
            self.inst.get_integer(&self.int_vrs, &mut self.int_buf)?;
            for (d, &v) in self.out[nr..].iter_mut().zip(&self.int_buf) {
                *d = v as f64;
            }
        }
        if !self.bool_vrs.is_empty() {
            let off = nr + self.int_vrs.len();
            self.inst.get_boolean(&self.bool_vrs, &mut self.bool_buf)?;
            for (d, &v) in self.out[off..].iter_mut().zip(&self.bool_buf) {
                *d = (v != 0) as i32 as f64;
            }
        }
        Ok(())
    }
}
