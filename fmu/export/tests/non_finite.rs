//! Whatever the cause, a unit whose outputs, states or derivatives become non-finite answers
//! fmi2Error naming the variable, its value and the time, never fmi2OK.

mod common;

use common::Fmu;
use common::units::{Faulty, faulty};
use fmu_export::api;
use fmu_export::ffi::{CO_SIMULATION, MODEL_EXCHANGE, Status};

#[test]
fn a_non_finite_output_fails_every_get_and_the_step_until_the_input_is_fixed() {
    let fmu = Fmu::<Faulty>::new(CO_SIMULATION);
    assert_eq!(fmu.set(faulty::GAIN, 1e308), Status::Ok);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 0.01), Status::Ok);
    assert_eq!(fmu.set(faulty::U, 10.0), Status::Ok);
    for _ in 0..2 {
        fmu.clear();
        assert_eq!(fmu.get_status(faulty::Y).0, Status::Error);
        assert_eq!(
            fmu.last(),
            "fmi2GetReal: 'y' became non-finite (inf) at t = 0.01"
        );
    }
    // doStep evaluates the outputs at t first: refused before any work, still usable.
    assert_eq!(fmu.do_step(0.01, 0.01), Status::Error);
    assert!(
        fmu.last()
            .contains("'y' became non-finite (inf) at t = 0.01")
    );
    assert_eq!(fmu.time(), 0.01);
    assert_eq!(fmu.set(faulty::U, 1.5), Status::Ok);
    assert_eq!(fmu.do_step(0.01, 0.01), Status::Ok, "{:?}", fmu.messages());
    assert_eq!(fmu.get(faulty::Y), 1.5e308);
}

#[test]
fn a_state_that_overflows_inside_a_step_fails_it_naming_the_state_and_the_time() {
    let fmu = Fmu::<Faulty>::new(CO_SIMULATION);
    // ds/dt = 1e6 s: RK4 multiplies s by about 4.2e10 per 1 ms substep, past 1e308 in the 29th.
    assert_eq!(fmu.set(faulty::RATE, 1e6), Status::Ok);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 0.1), Status::Error);
    let m = fmu.last();
    assert_eq!(m, "fmi2DoStep: 's' became non-finite (inf) at t = 0.029");
    // Failed part-way: Error mode, where a get hands the value out for diagnosis, not as OK.
    let (status, s) = fmu.get_status(faulty::S);
    assert_eq!((status, s), (Status::Error, f64::INFINITY));
    assert_eq!(fmu.do_step(0.1, 0.1), Status::Error);
    assert!(
        fmu.last().contains("must not be called in Error"),
        "{}",
        fmu.last()
    );
}

#[test]
fn a_non_finite_derivative_fails_fmi2_get_derivatives() {
    let fmu = Fmu::<Faulty>::new(MODEL_EXCHANGE);
    assert_eq!(fmu.set(faulty::RATE, 10.0), Status::Ok);
    fmu.init();
    unsafe {
        assert_eq!(api::enter_continuous_time_mode::<Faulty>(fmu.c), Status::Ok);
        let x = [1e308];
        assert_eq!(
            api::set_continuous_states::<Faulty>(fmu.c, x.as_ptr(), 1),
            Status::Ok
        );
        let mut dx = [0.0];
        assert_eq!(
            api::get_derivatives::<Faulty>(fmu.c, dx.as_mut_ptr(), 1),
            Status::Error
        );
        assert_eq!(
            fmu.last(),
            "fmi2GetDerivatives: 'der(s)' became non-finite (inf) at t = 0"
        );
        let x = [1.0];
        assert_eq!(
            api::set_continuous_states::<Faulty>(fmu.c, x.as_ptr(), 1),
            Status::Ok
        );
        assert_eq!(
            api::get_derivatives::<Faulty>(fmu.c, dx.as_mut_ptr(), 1),
            Status::Ok
        );
        assert_eq!(dx, [10.0]);
    }
}
