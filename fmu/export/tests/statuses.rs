//! The status queries are Co-Simulation functions, and fmi2SetupExperiment refuses a stop time
//! or tolerance that is defined but not a number the experiment can use.

mod common;

use common::Fmu;
use common::units::Sampler;
use fmu_export::api;
use fmu_export::ffi::*;

/// The five status queries on `fmu`, each with its legal kind.
fn statuses(fmu: &Fmu<Sampler>) -> [Status; 5] {
    let c = fmu.c;
    unsafe {
        [
            api::get_status::<Sampler>(c, DO_STEP_STATUS, &mut Status::Ok),
            api::get_real_status::<Sampler>(c, LAST_SUCCESSFUL_TIME, &mut 0.0),
            api::get_integer_status::<Sampler>(c, DO_STEP_STATUS, &mut 0),
            api::get_boolean_status::<Sampler>(c, TERMINATED, &mut 0),
            api::get_string_status::<Sampler>(c, PENDING_STATUS, &mut std::ptr::null()),
        ]
    }
}

#[test]
fn status_queries_on_a_model_exchange_instance_are_errors_in_every_mode() {
    let fmu = Fmu::<Sampler>::new(MODEL_EXCHANGE);
    assert_eq!(statuses(&fmu), [Status::Error; 5], "instantiated");
    fmu.init();
    assert_eq!(statuses(&fmu), [Status::Error; 5], "event mode");
    assert_eq!(unsafe { api::terminate::<Sampler>(fmu.c) }, Status::Ok);
    fmu.clear();
    assert_eq!(statuses(&fmu), [Status::Error; 5], "terminated");
    let texts: Vec<String> = fmu.messages().into_iter().map(|m| m.text).collect();
    for (i, f) in [
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ]
    .iter()
    .enumerate()
    {
        assert_eq!(
            texts[i],
            format!("{f}: {f} is not available: instantiated for ModelExchange")
        );
    }
}

#[test]
fn co_simulation_answers_the_two_status_queries_it_defines() {
    let fmu = Fmu::<Sampler>::new(CO_SIMULATION);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 0.25), Status::Ok);
    assert_eq!(fmu.time(), 0.25);
    let mut terminated = TRUE;
    assert_eq!(
        unsafe { api::get_boolean_status::<Sampler>(fmu.c, TERMINATED, &mut terminated) },
        Status::Ok
    );
    assert_eq!(terminated, FALSE);
    let s = statuses(&fmu);
    assert_eq!(
        s,
        [
            Status::Error,
            Status::Ok,
            Status::Error,
            Status::Ok,
            Status::Error
        ]
    );
}

#[test]
fn setup_experiment_refuses_a_defined_stop_time_or_tolerance_it_cannot_use() {
    let fmu = Fmu::<Sampler>::new(CO_SIMULATION);
    let setup = |tol_defined, tol, start, stop_defined, stop| unsafe {
        api::setup_experiment::<Sampler>(fmu.c, tol_defined, tol, start, stop_defined, stop)
    };
    for (stop, why) in [
        (
            f64::NAN,
            "stopTime = NaN must be finite and >= startTime = 1",
        ),
        (f64::INFINITY, "stopTime = inf must be finite"),
        (0.5, "stopTime = 0.5 must be finite and >= startTime = 1"),
    ] {
        fmu.clear();
        assert_eq!(setup(FALSE, 0.0, 1.0, TRUE, stop), Status::Error, "{stop}");
        assert!(fmu.last().contains(why), "{}", fmu.last());
    }
    for (tol, why) in [
        (f64::NAN, "tolerance = NaN must be finite and >= 0"),
        (-1e-6, "tolerance = -1e-6 must be finite and >= 0"),
        (f64::INFINITY, "tolerance = inf must be finite"),
    ] {
        fmu.clear();
        assert_eq!(setup(TRUE, tol, 1.0, FALSE, 0.0), Status::Error, "{tol}");
        assert!(fmu.last().contains(why), "{}", fmu.last());
    }
    // Undefined values are ignored, whatever they are.
    assert_eq!(setup(FALSE, f64::NAN, 1.0, FALSE, f64::NAN), Status::Ok);
    assert_eq!(
        setup(TRUE, 1e-6, 1.0, TRUE, 1.0),
        Status::Ok,
        "stop = start"
    );
    assert_eq!(setup(TRUE, 0.0, 1.0, TRUE, 3.0), Status::Ok);
    assert_eq!(setup(FALSE, 0.0, f64::NAN, FALSE, 0.0), Status::Error);
}
