//! Small units that exercise the layer: a sampled unit with and without memory, an oscillator
//! (continuous states and samples), and a unit whose outputs, state or evaluation can be made to
//! fail on purpose.

use fmu_export::model::{boolean, real};
use fmu_export::{Error, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr};
use serde::{Deserialize, Serialize};

pub mod sampler {
    pub const U: super::Vr = 0;
    pub const Y: super::Vr = 1;
    pub const TAKEN: super::Vr = 2;
    pub const PERIOD: super::Vr = 3;
    pub const MEMORYLESS: super::Vr = 4;
}

/// Sampled, no states: at sample k, `y = u + k/1000` (a function of the input and the sample
/// index only) and `taken` = the samples really taken (the work, so tests see a jump).
/// `memoryless` says whether it lets `doStep` jump.
#[derive(Clone, Serialize, Deserialize)]
pub struct Sampler {
    clock: SampleClock,
    memoryless: bool,
    taken: u64,
}

impl Sampler {
    fn sample(&mut self, _t: f64, v: &mut Values, _log: &Log) {
        use sampler::*;
        self.taken += 1;
        v.set_real(Y, v.real(U) + self.clock.samples() as f64 / 1000.0);
        v.set_real(TAKEN, self.taken as f64);
    }
}

impl Unit for Sampler {
    fn model_info() -> ModelInfo {
        use sampler::*;
        ModelInfo::new("sampler", "Test unit: sample and hold of u + k/1000")
            .var(real("u", U, "1").input().describe("input"))
            .var(
                real("y", Y, "1")
                    .discrete_output()
                    .depends_on([U])
                    .describe("u + k/1000"),
            )
            .var(
                real("taken", TAKEN, "1")
                    .discrete_output()
                    .depends_on([U])
                    .describe("samples taken"),
            )
            .var(
                real("period", PERIOD, "s")
                    .parameter()
                    .start(1e-3)
                    .min(1e-6)
                    .describe("sample period"),
            )
            .var(boolean("memoryless", MEMORYLESS, true).describe("jump over samples"))
    }
    fn new(s: &Setup<'_>) -> Result<Self, Error> {
        use sampler::*;
        Ok(Sampler {
            clock: SampleClock::new(s.start_time, s.values.real(PERIOD)),
            memoryless: s.values.boolean(MEMORYLESS),
            taken: 0,
        })
    }
    fmu_export::sample_and_hold!();
    fn sample_is_memoryless(&self) -> bool {
        self.memoryless
    }
}
crate::exported!(Sampler);

pub mod oscillator {
    pub const U: super::Vr = 0;
    pub const X: super::Vr = 1;
    pub const SAMPLED: super::Vr = 3;
    pub const PERIOD: super::Vr = 5;
    pub const DER: super::Vr = 10;
}

/// x'' = −4 x + u (2 states, RK4 in doStep, 1 ms substeps), with `sampled` = x held at the
/// samples: states and samples, whose steps count both.
#[derive(Clone, Serialize, Deserialize)]
pub struct Oscillator {
    clock: SampleClock,
}

impl Oscillator {
    fn sample(&mut self, _t: f64, v: &mut Values, _log: &Log) {
        v.set_real(oscillator::SAMPLED, v.real(oscillator::X));
    }
}

impl Unit for Oscillator {
    fn model_info() -> ModelInfo {
        use oscillator::*;
        ModelInfo::new("oscillator", "Test unit: oscillator with a sampled output")
            .var(real("u", U, "m/s2").input().describe("forcing"))
            .var(
                real("x", X, "m")
                    .state_output()
                    .starts(&[1.0, 0.0])
                    .depends_on([X, X + 1])
                    .describe("position and velocity"),
            )
            .var(
                real("sampled", SAMPLED, "m")
                    .discrete_output()
                    .depends_on([X])
                    .describe("x held"),
            )
            .var(
                real("period", PERIOD, "s")
                    .parameter()
                    .start(0.1)
                    .min(1e-6)
                    .describe("sample period"),
            )
            .var(
                real("der(x)", DER, "m/s")
                    .derivative_of(X)
                    .vector(2)
                    .depends_on([X, X + 1, U])
                    .describe("derivative"),
            )
            .max_internal_step(1e-3)
    }
    fn new(s: &Setup<'_>) -> Result<Self, Error> {
        Ok(Oscillator {
            clock: SampleClock::new(s.start_time, s.values.real(oscillator::PERIOD)),
        })
    }
    fn evaluate(&mut self, time: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        use oscillator::*;
        let [x, xd] = v.array::<2>(X);
        v.set_array(DER, &[xd, -4.0 * x + v.real(U)]);
        if self.clock.take_start_sample() {
            self.sample(time, v, log);
        }
        Ok(())
    }
    fn next_event_time(&self) -> Option<f64> {
        Some(self.clock.next_event_time())
    }
    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        Some(&mut self.clock)
    }
    fn event_update(&mut self, _t: f64, v: &mut Values, log: &Log) -> Result<(), Error> {
        let t = self.clock.advance();
        self.sample(t, v, log);
        Ok(())
    }
}
crate::exported!(Oscillator);

pub mod faulty {
    pub const U: super::Vr = 0;
    pub const Y: super::Vr = 1;
    pub const S: super::Vr = 2;
    pub const GAIN: super::Vr = 3;
    pub const RATE: super::Vr = 4;
    pub const DER: super::Vr = 5;
}

/// `y = gain · u`, one state with `ds/dt = rate · s`, and a bug on purpose: a negative `u`
/// indexes out of bounds (a panic inside an FMI call).
#[derive(Clone, Serialize, Deserialize)]
pub struct Faulty;

impl Unit for Faulty {
    fn model_info() -> ModelInfo {
        use faulty::*;
        ModelInfo::new(
            "faulty",
            "Test unit: outputs and states that can overflow, and a panic",
        )
        .var(real("u", U, "1").input().describe("input; negative panics"))
        .var(
            real("y", Y, "1")
                .output()
                .depends_on([U])
                .describe("gain u"),
        )
        .var(
            real("s", S, "1")
                .state_output()
                .start(1.0)
                .depends_on([S])
                .describe("state"),
        )
        .var(
            real("gain", GAIN, "1")
                .parameter()
                .start(1.0)
                .describe("gain"),
        )
        .var(
            real("rate", RATE, "1/s")
                .parameter()
                .start(0.0)
                .describe("growth rate"),
        )
        .var(
            real("der(s)", DER, "1/s")
                .derivative_of(S)
                .depends_on([S])
                .describe("rate s"),
        )
    }
    fn new(_: &Setup<'_>) -> Result<Self, Error> {
        Ok(Faulty)
    }
    fn evaluate(&mut self, _t: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        use faulty::*;
        let u = v.real(U);
        if u < 0.0 {
            let table = [0.0; 2];
            let i = std::hint::black_box(7usize);
            v.set_real(Y, table[i]);
        }
        v.set_real(Y, v.real(GAIN) * u);
        v.set_real(DER, v.real(RATE) * v.real(S));
        Ok(())
    }
}
crate::exported!(Faulty);
