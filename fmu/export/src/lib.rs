//! The FMI 2.0 export layer of vtol-fmu, written once.
//!
//! A unit crate implements [`Unit`] — it declares its variables ([`ModelInfo`]), builds itself
//! from its parameters, and evaluates its outputs and state derivatives — and calls
//! [`export_fmi2!`]. This crate supplies everything else: every `fmi2*` function of the
//! standard for Co-Simulation and Model Exchange, the state machine, GUID check, resource-URI
//! parsing, logging, FMU state get/set/serialize (with the unit's identity), rejection of NaN/Inf
//! and out-of-range input, the finiteness check of everything a unit computes, `catch_unwind` at
//! the boundary, time events for sampled units, the generic fixed-step integrator of `doStep`
//! with its work bound ([`MAX_STEPS_PER_CALL`]), and the modelDescription.xml. Each instance owns
//! its values; the only process-wide state is the panic hook that keeps caught panics off the
//! host's stderr ([`api`]).

extern crate self as fmu_export;

pub mod api;
pub mod declare;
pub mod derivatives;
pub mod description;
pub mod ffi;
pub mod guard;
pub mod instance;
pub mod log;
pub mod model;
pub mod package;
pub mod resources;
pub mod state;
pub mod values;

pub use derivatives::{DualValues, Store};
pub use description::{Description, VarType};
pub use fmu_export_macros::variables;
pub use instance::Instance;
pub use log::Log;
pub use model::{DefaultExperiment, ModelInfo, Vr};
pub use values::{Place, Values};

use serde::{Serialize, de::DeserializeOwned};
use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// The internal steps one `fmi2DoStep` may take: RK4 substeps plus the samples of a sampled
/// unit (ARCHITECTURE.md §4.9). A step that needs more is refused before any work, so that no
/// call runs unbounded; a unit whose sample is memoryless ([`Unit::sample_is_memoryless`])
/// jumps over its samples instead and is not limited by them.
pub const MAX_STEPS_PER_CALL: u64 = 100_000;

/// The characters [`clip`] keeps of a value echoed in a message.
pub const CLIP_CHARS: usize = 200;

/// A user-supplied value as it may appear in a message: at most [`CLIP_CHARS`] characters, then
/// `… (N characters)` with the full length, so that a 1 MB string parameter or path costs a
/// short line in the log. Every value the layer echoes goes through here.
pub fn clip(value: &str) -> Cow<'_, str> {
    clip_to(value, CLIP_CHARS)
}

/// The characters a whole log message keeps: a unit's own error text may quote a parameter
/// whole (an inertia matrix printed in full), so the logger cuts every message here too.
pub const MESSAGE_CHARS: usize = 500;

/// `value` cut after `chars` characters, then `… (N characters)` with the full length.
pub fn clip_to(value: &str, chars: usize) -> Cow<'_, str> {
    match value.char_indices().nth(chars) {
        None => Cow::Borrowed(value),
        Some((cut, _)) => Cow::Owned(format!(
            "{}… ({} characters)",
            &value[..cut],
            value.chars().count()
        )),
    }
}

/// An error a unit reports; the layer logs it through the FMI logger and returns `fmi2Error`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct Error(pub String);

impl Error {
    pub fn new(message: impl Into<String>) -> Self {
        Error(message.into())
    }
}

/// What a unit sees while it builds itself from its parameters.
pub struct Setup<'a> {
    pub values: &'a Values,
    pub log: &'a Log,
    /// The FMU's `resources/` folder, from the resource location given at instantiation.
    pub resources: Option<&'a Path>,
    pub start_time: f64,
}

impl Setup<'_> {
    /// Resolve a file parameter (ARCHITECTURE.md §4.5): a bare name is looked up in `resources/`
    /// and must stay inside it (after `..` and symlinks), an absolute path or a `file://` URI is
    /// used as given. The file must exist.
    pub fn resolve_file(&self, parameter: &str, value: &str) -> Result<PathBuf, Error> {
        resources::resolve_file(self.resources, parameter, value)
    }
}

/// One FMU: its declaration and its behaviour. Physics and control live in `models/` and
/// `controllers/`; an implementation only maps variables onto them.
pub trait Unit: Sized + Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The declaration: variables, states, default experiment, resources.
    fn model_info() -> ModelInfo;

    /// Build the unit from its parameters (and start values) in `setup.values`. Called when
    /// initialization needs the first outputs; a bad parameter or file is an `Err` that names it.
    fn new(setup: &Setup<'_>) -> Result<Self, Error>;

    /// Compute the outputs and state derivatives at `time` from the parameters, inputs and
    /// states in `values`.
    fn evaluate(&mut self, time: f64, values: &mut Values, log: &Log) -> Result<(), Error>;

    /// Called once as initialization ends (`fmi2ExitInitializationMode`), after the unit was
    /// evaluated with the final parameters, inputs and start values: a unit may set its states
    /// from its inputs here (a steady state at the inputs the master propagated). The layer
    /// evaluates again afterwards, so the first outputs agree with the states.
    fn exit_initialization(
        &mut self,
        _time: f64,
        _values: &mut Values,
        _log: &Log,
    ) -> Result<(), Error> {
        Ok(())
    }

    /// Whether the unit provides exact directional derivatives through
    /// [`Unit::evaluate_dual`] (`providesDirectionalDerivative` in the model description).
    const DIRECTIONAL_DERIVATIVES: bool = false;

    /// The continuous part of [`Unit::evaluate`] (outputs and state derivatives from inputs and
    /// states) run on dual numbers, for exact directional derivatives
    /// ([`derivatives`]). A unit that provides them writes that part once, generic over
    /// [`Store`], calls it from both, and sets [`Unit::DIRECTIONAL_DERIVATIVES`]. It must not
    /// change the unit (`&self`): a derivative is a question, not a step.
    fn evaluate_dual(&self, _time: f64, _values: &mut DualValues<'_>) -> Option<Result<(), Error>> {
        None
    }

    /// Bring the states back onto their manifold after a Co-Simulation integration step
    /// (e.g. normalize a quaternion). Model Exchange leaves the states to the solver.
    fn project_states(&self, _values: &mut Values) {}

    /// The next sample instant of a sampled unit (strictly after the last event handled).
    fn next_event_time(&self) -> Option<f64> {
        None
    }

    /// The clock behind [`Unit::next_event_time`] while the unit samples, so that a
    /// Co-Simulation step can count its samples before it starts (and a memoryless unit can
    /// jump over them). A unit that announces time events must return it: the layer refuses a
    /// step across a time event whose clock it cannot see. [`sample_and_hold!`] writes it.
    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        None
    }

    /// True if the unit's outputs at a sample are a function of its inputs and the sample time
    /// only (nothing carried from one sample to the next). Inputs are held over a
    /// Co-Simulation step, so then only the last sample of the step matters, and `doStep`
    /// jumps straight to it: any finite step costs one sample, with the outputs of stepping
    /// every sample. The default is "has memory": every sample is taken and counted against
    /// [`MAX_STEPS_PER_CALL`]. A unit with continuous states never jumps.
    fn sample_is_memoryless(&self) -> bool {
        false
    }

    /// Handle the time event at `time` (sample and hold). Called in Model Exchange event mode
    /// and inside a Co-Simulation `doStep` at each sample instant.
    fn event_update(&mut self, _time: f64, _values: &mut Values, _log: &Log) -> Result<(), Error> {
        Ok(())
    }
}

/// A [`Unit`] with its compiled description, implemented by [`export_fmi2!`].
pub trait Exported: Unit {
    fn description() -> Result<&'static Description, &'static str>;
}

/// The three sampling methods of a [`Unit`] that samples and holds (ARCHITECTURE.md §4.10), written
/// once: the first sample at the start time when the outputs are first needed, time events
/// at the [`SampleClock`] instants, and each sample at its exact grid time. Use inside
/// `impl Unit for T`, where `T` has a field `clock: SampleClock` and a method
/// `fn sample(&mut self, t: f64, values: &mut Values, log: &Log)`.
#[macro_export]
macro_rules! sample_and_hold {
    () => {
        fn evaluate(
            &mut self,
            time: f64,
            values: &mut $crate::Values,
            log: &$crate::Log,
        ) -> ::std::result::Result<(), $crate::Error> {
            if self.clock.take_start_sample() {
                self.sample(time, values, log);
            }
            Ok(())
        }

        fn next_event_time(&self) -> ::std::option::Option<f64> {
            Some(self.clock.next_event_time())
        }

        fn sample_clock(&mut self) -> ::std::option::Option<&mut $crate::SampleClock> {
            Some(&mut self.clock)
        }

        fn event_update(
            &mut self,
            _time: f64,
            values: &mut $crate::Values,
            log: &$crate::Log,
        ) -> ::std::result::Result<(), $crate::Error> {
            let t = self.clock.advance();
            self.sample(t, values, log);
            Ok(())
        }
    };
}

/// Export `$unit` as an FMI 2.0 FMU: implements [`Exported`] and defines every `fmi2*` C
/// function of the standard in the calling (cdylib) crate.
#[macro_export]
macro_rules! export_fmi2 {
    ($unit:ty) => {
        impl $crate::Exported for $unit {
            fn description() -> ::std::result::Result<&'static $crate::Description, &'static str> {
                static DESCRIPTION: ::std::sync::OnceLock<
                    ::std::result::Result<$crate::Description, String>,
                > = ::std::sync::OnceLock::new();
                DESCRIPTION
                    .get_or_init(|| {
                        $crate::Description::build(
                            <$unit as $crate::Unit>::model_info().directional_derivatives(
                                <$unit as $crate::Unit>::DIRECTIONAL_DERIVATIVES,
                            ),
                        )
                    })
                    .as_ref()
                    .map_err(|e| e.as_str())
            }
        }
        $crate::__fmi2_functions!($unit);
    };
}

/// The sample instants `start + n·period` of a sampled unit (ARCHITECTURE.md §4.10): the first
/// sample is taken when the outputs are first computed, the rest at the time events it announces.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampleClock {
    start: f64,
    period: f64,
    samples: u64,
    sampled_at_start: bool,
}

impl SampleClock {
    pub fn new(start: f64, period: f64) -> Self {
        SampleClock {
            start,
            period,
            samples: 0,
            sampled_at_start: false,
        }
    }

    /// True once: at the first evaluation, when the sample at the start time is due.
    pub fn take_start_sample(&mut self) -> bool {
        !std::mem::replace(&mut self.sampled_at_start, true)
    }

    /// For [`Unit::next_event_time`].
    pub fn next_event_time(&self) -> f64 {
        self.start + (self.samples + 1) as f64 * self.period
    }

    /// For [`Unit::event_update`]: count the sample and return its exact grid time.
    pub fn advance(&mut self) -> f64 {
        self.samples += 1;
        self.start + self.samples as f64 * self.period
    }

    /// Samples taken since the start (0 at the start sample).
    pub fn samples(&self) -> u64 {
        self.samples
    }

    pub fn start(&self) -> f64 {
        self.start
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    /// The instant of sample `k`, `start + k·period` (the formula of [`Self::next_event_time`]).
    pub fn instant(&self, k: f64) -> f64 {
        self.start + k * self.period
    }

    /// The index of the last sample a Co-Simulation step to `t_end` takes, as a float (it may
    /// exceed every integer type), at least [`Self::samples`]. It mirrors the event loop of
    /// `doStep`: every instant before `t_end − ε(t_end)` is taken at its own time, and the first
    /// one after that too if it is due at `t_end` within ε (`time_eps`).
    pub fn last_sample_before(&self, t_end: f64) -> f64 {
        let taken = self.samples as f64;
        let bound = t_end - time_eps(t_end);
        let before = |k: f64| self.instant(k) < bound;
        let mut k = ((bound - self.start) / self.period).floor();
        if k.is_nan() || k <= taken {
            k = taken;
        }
        // The division is within an ulp or two of the grid: correct it by at most two steps
        // each way (a fixed number, so that a degenerate grid cannot loop).
        for _ in 0..2 {
            if before(k + 1.0) {
                k += 1.0;
            }
        }
        for _ in 0..2 {
            if k > taken && !before(k) {
                k -= 1.0;
            }
        }
        let next = self.instant(k + 1.0);
        if next - time_eps(next) <= t_end {
            k += 1.0;
        }
        k
    }

    /// Count the samples up to `samples` as taken without taking them (the jump of a memoryless
    /// unit): the next [`Self::advance`] gives sample `samples + 1`. Never goes back.
    pub fn skip_to(&mut self, samples: u64) {
        self.samples = self.samples.max(samples);
    }
}

/// Tolerance for comparing event times built as `start + n·T` with communication points.
pub(crate) fn time_eps(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}
