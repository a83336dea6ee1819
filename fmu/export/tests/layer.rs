//! The export layer against a small test unit, through the generic C API (no shared library):
//! a damped oscillator (continuous states, RK4 in doStep) with a sampled output (time events).

use fmu_export::ffi::*;
use fmu_export::{
    Error, Exported, Log, ModelInfo, SampleClock, Setup, Unit, Values, Vr, api, export_fmi2,
    model::real,
};
use serde::{Deserialize, Serialize};
use std::ffi::CString;

const U: Vr = 0;
const X: Vr = 1; // position, velocity
const SAMPLED: Vr = 3;
const OMEGA: Vr = 4;
const PERIOD: Vr = 5;
const DER: Vr = 10;

/// x'' = -ω² x + u, with `sampled` = x held at the sample instants k·T.
#[derive(Clone, Serialize, Deserialize)]
struct Oscillator {
    omega: f64,
    clock: SampleClock,
}

impl Unit for Oscillator {
    fn model_info() -> ModelInfo {
        ModelInfo::new(
            "oscillator",
            "Test unit: harmonic oscillator with a sample-and-hold output",
        )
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
                .describe("x held at k T"),
        )
        .var(
            real("omega", OMEGA, "rad/s")
                .parameter()
                .start(2.0)
                .min(0.0)
                .describe("natural frequency"),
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
            omega: s.values.real(OMEGA),
            clock: SampleClock::new(s.start_time, s.values.real(PERIOD)),
        })
    }
    fn evaluate(&mut self, _t: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        let [x, xd] = v.array::<2>(X);
        v.set_array(DER, &[xd, -self.omega * self.omega * x + v.real(U)]);
        // The first sample is taken at the start time, when the outputs are first computed.
        if self.clock.take_start_sample() {
            v.set_real(SAMPLED, x);
        }
        Ok(())
    }
    fn next_event_time(&self) -> Option<f64> {
        Some(self.clock.next_event_time())
    }
    fn sample_clock(&mut self) -> Option<&mut SampleClock> {
        Some(&mut self.clock)
    }
    fn event_update(&mut self, _t: f64, v: &mut Values, _log: &Log) -> Result<(), Error> {
        self.clock.advance();
        v.set_real(SAMPLED, v.real(X));
        Ok(())
    }
}

export_fmi2!(Oscillator);

fn callbacks() -> CallbackFunctions {
    // fmi-sys's C logger formats the message and forwards it to the `log` crate.
    let logger: CallbackLogger = Some(unsafe {
        std::mem::transmute::<*const (), LoggerFn>(
            fmi_sys::fmi2::logger::callback_logger_handler as *const (),
        )
    });
    CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn instantiate(kind: FmiType, guid: &str) -> Component {
    let cb = Box::leak(Box::new(callbacks()));
    let name = CString::new("osc").unwrap();
    let guid = CString::new(guid).unwrap();
    unsafe {
        api::instantiate::<Oscillator>(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            cb,
            FALSE,
            TRUE,
        )
    }
}

fn guid() -> String {
    Oscillator::description().unwrap().guid.clone()
}

fn get(c: Component, vr: Vr) -> f64 {
    let mut v = 0.0;
    assert_eq!(
        unsafe { api::get_real::<Oscillator>(c, &vr, 1, &mut v) },
        Status::Ok
    );
    v
}

fn init(c: Component) {
    unsafe {
        assert_eq!(
            api::setup_experiment::<Oscillator>(c, FALSE, 0.0, 0.0, FALSE, 0.0),
            Status::Ok
        );
        assert_eq!(api::enter_initialization_mode::<Oscillator>(c), Status::Ok);
        assert_eq!(api::exit_initialization_mode::<Oscillator>(c), Status::Ok);
    }
}

#[test]
fn co_simulation_integrates_and_samples_with_steps_that_are_not_multiples() {
    let c = instantiate(CO_SIMULATION, &guid());
    assert!(!c.is_null());
    init(c);
    // Communication step 0.03 s: neither a multiple of the 1 ms internal step grid nor of T.
    let (h, n) = (0.03, 40);
    for k in 0..n {
        assert_eq!(
            unsafe { api::do_step::<Oscillator>(c, k as f64 * h, h, TRUE) },
            Status::Ok
        );
        let t: f64 = (k + 1) as f64 * h;
        // x(t) = cos(2t): RK4 with substeps ≤ 1 ms and split at sample instants.
        assert!((get(c, X) - (2.0 * t).cos()).abs() < 1e-9, "t = {t}");
        // The held output is x at the last sample instant ⌊t/T⌋·T.
        let ts = (t / 0.1 + 1e-9).floor() * 0.1;
        assert!(
            (get(c, SAMPLED) - (2.0 * ts).cos()).abs() < 1e-9,
            "t = {t}: held {} vs x({ts})",
            get(c, SAMPLED)
        );
    }
    unsafe { api::free_instance::<Oscillator>(c) };
}

#[test]
fn model_exchange_announces_time_events_and_samples_in_event_mode() {
    let c = instantiate(MODEL_EXCHANGE, &guid());
    init(c);
    let mut info = EventInfo::default();
    unsafe {
        assert_eq!(
            api::new_discrete_states::<Oscillator>(c, &mut info),
            Status::Ok
        );
        assert_eq!(info.next_event_time_defined, TRUE);
        assert!((info.next_event_time - 0.1).abs() < 1e-15);
        assert_eq!(api::enter_continuous_time_mode::<Oscillator>(c), Status::Ok);
        // Jump the state to the analytic solution at the event, as a solver would arrive there.
        let x = [(0.2f64).cos(), -2.0 * (0.2f64).sin()];
        assert_eq!(api::set_time::<Oscillator>(c, 0.1), Status::Ok);
        assert_eq!(
            api::set_continuous_states::<Oscillator>(c, x.as_ptr(), 2),
            Status::Ok
        );
        let mut dx = [0.0; 2];
        assert_eq!(
            api::get_derivatives::<Oscillator>(c, dx.as_mut_ptr(), 2),
            Status::Ok
        );
        assert!((dx[1] + 4.0 * x[0]).abs() < 1e-15);
        assert_eq!(get(c, SAMPLED), 1.0, "held until the event is handled");
        assert_eq!(api::enter_event_mode::<Oscillator>(c), Status::Ok);
        assert_eq!(
            api::new_discrete_states::<Oscillator>(c, &mut info),
            Status::Ok
        );
        assert_eq!(get(c, SAMPLED), x[0]);
        assert!((info.next_event_time - 0.2).abs() < 1e-15);
        api::free_instance::<Oscillator>(c);
    }
}

#[test]
fn model_description_is_valid_fmi2_and_lists_states_and_dependencies() {
    let desc = Oscillator::description().unwrap();
    let xml = desc.model_description_xml();
    use std::str::FromStr;
    let md = fmi_schema::fmi2::Fmi2ModelDescription::from_str(xml).expect("fmi-schema parses it");
    assert_eq!(md.num_states(), 2);
    assert_eq!(md.model_structure.derivatives.unknowns.len(), 2);
    // der(x[2]) (index 7) depends on x[1], x[2] and u (indices 2, 3, 1).
    let der2 = &md.model_structure.derivatives.unknowns[1];
    assert_eq!(
        md.get_model_variables()
            .nth(der2.index as usize - 1)
            .unwrap()
            .name,
        "der(x[2])"
    );
    assert_eq!(der2.dependencies, vec![1, 2, 3]);
    assert!(xml.contains(r#"name="der(x[1])""#));
    assert!(
        xml.contains(r#"<Real unit="m" start="1.0"/>"#),
        "state start value"
    );
    assert!(!xml.contains(r#"name="sampled" valueReference="3" description="x held at k T" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" start"#), "no start on calculated");
}

#[test]
fn declaration_errors_are_caught_at_build() {
    let dup = ModelInfo::new("bad", "bad")
        .var(real("a", 0, "m").parameter().describe("a"))
        .var(real("a", 1, "m").parameter().describe("a"));
    assert!(
        fmu_export::Description::build(dup)
            .unwrap_err()
            .contains("duplicate variable name")
    );
    let undeclared = ModelInfo::new("bad", "bad").var(real("y", 0, "m").output().describe("y"));
    assert!(
        fmu_export::Description::build(undeclared)
            .unwrap_err()
            .contains("dependencies")
    );
    let unit = ModelInfo::new("bad", "bad").var(real("a", 0, "furlong").parameter().describe("a"));
    assert!(
        fmu_export::Description::build(unit)
            .unwrap_err()
            .contains("unknown unit")
    );
    let dep = ModelInfo::new("bad", "bad")
        .var(real("p", 0, "m").parameter().describe("p"))
        .var(real("y", 1, "m").output().depends_on([0]).describe("y"));
    assert!(
        fmu_export::Description::build(dep)
            .unwrap_err()
            .contains("neither an input nor a state")
    );
}

#[test]
fn wrong_guid_null_callbacks_and_null_instance_are_refused() {
    assert!(instantiate(CO_SIMULATION, "{not-the-guid}").is_null());
    let name = CString::new("x").unwrap();
    let g = CString::new(guid()).unwrap();
    let c = unsafe {
        api::instantiate::<Oscillator>(
            name.as_ptr(),
            CO_SIMULATION,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            FALSE,
            FALSE,
        )
    };
    assert!(c.is_null(), "null callbacks");
    assert_eq!(
        unsafe { api::do_step::<Oscillator>(std::ptr::null_mut(), 0.0, 0.1, TRUE) },
        Status::Error
    );
}

#[test]
fn ffi_layouts_match_the_standard_headers() {
    use fmi_sys::fmi2 as sys;
    use std::mem::{align_of, offset_of, size_of};
    assert_eq!(
        size_of::<CallbackFunctions>(),
        size_of::<sys::fmi2CallbackFunctions>()
    );
    assert_eq!(
        align_of::<CallbackFunctions>(),
        align_of::<sys::fmi2CallbackFunctions>()
    );
    assert_eq!(
        offset_of!(CallbackFunctions, component_environment),
        offset_of!(sys::fmi2CallbackFunctions, componentEnvironment)
    );
    assert_eq!(
        offset_of!(CallbackFunctions, step_finished),
        offset_of!(sys::fmi2CallbackFunctions, stepFinished)
    );
    assert_eq!(size_of::<EventInfo>(), size_of::<sys::fmi2EventInfo>());
    assert_eq!(
        offset_of!(EventInfo, next_event_time),
        offset_of!(sys::fmi2EventInfo, nextEventTime)
    );
    assert_eq!(size_of::<Status>(), size_of::<sys::fmi2Status>());
    assert_eq!(Status::Discard as u32, sys::fmi2Status_fmi2Discard);
    assert_eq!(Status::Pending as u32, sys::fmi2Status_fmi2Pending);
    assert_eq!(MODEL_EXCHANGE, sys::fmi2Type_fmi2ModelExchange);
    assert_eq!(CO_SIMULATION, sys::fmi2Type_fmi2CoSimulation);
    assert_eq!(
        LAST_SUCCESSFUL_TIME,
        sys::fmi2StatusKind_fmi2LastSuccessfulTime
    );
    assert_eq!(TERMINATED, sys::fmi2StatusKind_fmi2Terminated);
}
