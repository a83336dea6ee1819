//! The work bound of `fmi2DoStep` (MAX_STEPS_PER_CALL internal steps: RK4 substeps plus
//! samples), the jump of a memoryless sampled unit, and the refusal of steps whose end is not a
//! new finite time. A refused step leaves the instance as it was, in stepComplete.

mod common;

use common::Fmu;
use common::units::{Faulty, Oscillator, Sampler, oscillator, sampler};
use fmu_export::ffi::{CO_SIMULATION, Status};
use fmu_export::instance::substeps;
use fmu_export::{MAX_STEPS_PER_CALL, SampleClock};

#[test]
fn the_bound_is_one_hundred_thousand_and_counts_cannot_overflow() {
    assert_eq!(MAX_STEPS_PER_CALL, 100_000);
    assert_eq!(substeps(0.03, 1e-3), 30.0);
    assert_eq!(substeps(1e-3, 1e-3), 1.0);
    assert_eq!(substeps(1e-9, 1e-3), 1.0);
    assert_eq!(substeps(100.0, 1e-3), 100_000.0);
    assert_eq!(substeps(100.001, 1e-3), 100_001.0);
    // A float, never a saturated or wrapped integer: 1e308 s of 1 ms substeps is infinite.
    assert_eq!(substeps(1e308, 1e-3), f64::INFINITY);
    assert_eq!(substeps(1e9, 1e-3), 1e12);
}

#[test]
fn the_last_sample_of_a_step_mirrors_the_event_loop() {
    let mut clock = SampleClock::new(0.0, 1e-3);
    assert_eq!(clock.last_sample_before(0.0105), 10.0);
    // An instant due at the end of the step (within 1e-12 relative) is taken in it.
    assert_eq!(clock.last_sample_before(0.01), 10.0);
    assert_eq!(clock.last_sample_before(0.01 - 1e-15), 10.0);
    assert_eq!(clock.last_sample_before(0.0099), 9.0);
    assert_eq!(clock.last_sample_before(100.0), 100_000.0);
    assert!(clock.last_sample_before(1e308) > 2f64.powi(53));
    // Never before what was taken already.
    clock.skip_to(50);
    assert_eq!(clock.last_sample_before(0.0105), 50.0);
    assert_eq!(clock.advance(), 51.0 * 1e-3);
    clock.skip_to(20);
    assert_eq!(clock.samples(), 51, "skip_to never goes back");
    // The grid start + k·T, not an accumulated sum.
    let offset = SampleClock::new(0.25, 0.1);
    assert_eq!(offset.instant(3.0), 0.25 + 3.0 * 0.1);
    assert_eq!(offset.last_sample_before(0.55), 3.0);
}

/// The samples the event loop of `doStep` takes from `clock` in a step to `t_end`, one by one.
fn taken_by_the_event_loop(mut clock: SampleClock, t_end: f64) -> f64 {
    let eps = |t: f64| 1e-12 * t.abs().max(1.0);
    loop {
        let te = clock.next_event_time();
        let t_now = if te < t_end - eps(t_end) { te } else { t_end };
        if t_now >= te - eps(te) {
            clock.advance();
        }
        if t_now >= t_end {
            return clock.samples() as f64;
        }
    }
}

#[test]
fn the_count_agrees_with_the_event_loop_also_where_the_tolerance_exceeds_the_period() {
    // At 2e9 s the event tolerance (1e-12 relative) is 2 ms: two periods of 1 ms.
    for (start, period, t_end) in [
        (0.0, 1e-3, 0.0105),
        (0.0, 1e-3, 0.01),
        (0.25, 0.1, 7.35),
        (-3.0, 0.0125, 4.0),
        (0.0, 1e-3, 2e9 + 0.3),
        (0.0, 1e-3, 2e9 + 0.0005),
        (5.0, 1e-6, 1e8 + 1.0),
        (0.0, 0.7, 1e12 + 0.35),
    ] {
        let mut clock = SampleClock::new(start, period);
        // Start a few hundred samples before the end, so the loop is short.
        clock.skip_to((((t_end - start) / period).floor() as u64).saturating_sub(300));
        assert_eq!(
            clock.last_sample_before(t_end),
            taken_by_the_event_loop(clock, t_end),
            "start {start}, period {period}, t_end {t_end}"
        );
    }
}

#[test]
fn an_integrating_step_beyond_the_bound_is_refused_and_the_instance_is_unchanged() {
    let fmu = Fmu::<Faulty>::new(CO_SIMULATION);
    fmu.init();
    // Exactly the bound: 100 s of 1 ms RK4 substeps.
    assert_eq!(fmu.do_step(0.0, 100.0), Status::Ok, "{:?}", fmu.messages());
    assert_eq!(fmu.time(), 100.0);
    for h in [100.002, 1e9, 1e308] {
        fmu.clear();
        assert_eq!(fmu.do_step(100.0, h), Status::Error, "h = {h}");
        let m = fmu.last();
        assert!(m.starts_with("fmi2DoStep: communicationStepSize = "), "{m}");
        assert!(m.contains("MAX_STEPS_PER_CALL = 100000"), "{m}");
        assert!(m.contains("RK4 substeps of at most 0.001 s"), "{m}");
        assert_eq!(fmu.time(), 100.0, "refused before any work");
    }
    fmu.clear();
    assert_eq!(fmu.do_step(100.0, 100.002), Status::Error);
    assert!(
        fmu.last()
            .contains("= 100.002 s needs 100002 internal steps"),
        "{}",
        fmu.last()
    );
    fmu.clear();
    assert_eq!(fmu.do_step(100.0, 1e308), Status::Error);
    assert!(
        fmu.last().contains("= 1e308 s needs more than"),
        "{}",
        fmu.last()
    );
    // Still in stepComplete: the next step is taken.
    assert_eq!(fmu.do_step(100.0, 0.5), Status::Ok, "{:?}", fmu.messages());
    assert_eq!(fmu.time(), 100.5);
    assert_eq!(fmu.get(common::units::faulty::S), 1.0);
}

#[test]
fn a_sampled_unit_with_memory_takes_every_sample_up_to_the_bound() {
    let fmu = Fmu::<Sampler>::new(CO_SIMULATION);
    assert_eq!(fmu.set_bool(sampler::MEMORYLESS, false), Status::Ok);
    fmu.init();
    assert_eq!(fmu.get(sampler::TAKEN), 1.0, "the start sample");
    assert_eq!(fmu.do_step(0.0, 100.0), Status::Ok, "{:?}", fmu.messages());
    assert_eq!(fmu.get(sampler::TAKEN), 100_001.0);
    for h in [100.0015, 1e12, 1e308] {
        fmu.clear();
        assert_eq!(fmu.do_step(100.0, h), Status::Error, "h = {h}");
        let m = fmu.last();
        assert!(
            m.contains("samples every 0.001 s") || m.contains("2^53"),
            "h = {h}: {m}"
        );
        assert_eq!(fmu.time(), 100.0);
        assert_eq!(fmu.get(sampler::TAKEN), 100_001.0, "no sample taken");
    }
    assert_eq!(fmu.do_step(100.0, 0.01), Status::Ok);
    assert_eq!(fmu.get(sampler::TAKEN), 100_011.0);
}

#[test]
fn a_memoryless_unit_jumps_to_the_last_sample_with_the_outputs_of_stepping() {
    let jumping = Fmu::<Sampler>::new(CO_SIMULATION);
    let stepping = Fmu::<Sampler>::new(CO_SIMULATION);
    assert_eq!(stepping.set_bool(sampler::MEMORYLESS, false), Status::Ok);
    for f in [&jumping, &stepping] {
        assert_eq!(f.set(sampler::U, 0.5), Status::Ok);
        f.init();
    }
    // 12.3456 s: 12345 samples, the last at 12.345 s; then steps that end on a sample instant
    // and just before one.
    for (t, h) in [(0.0, 12.3456), (12.3456, 0.6544), (13.0, 0.0099999)] {
        assert_eq!(
            jumping.do_step(t, h),
            Status::Ok,
            "{:?}",
            jumping.messages()
        );
        assert_eq!(
            stepping.do_step(t, h),
            Status::Ok,
            "{:?}",
            stepping.messages()
        );
        assert_eq!(
            jumping.get(sampler::Y).to_bits(),
            stepping.get(sampler::Y).to_bits(),
            "t + h = {}",
            t + h
        );
    }
    assert_eq!(jumping.get(sampler::Y), 0.5 + 13009.0 / 1000.0);
    assert_eq!(stepping.get(sampler::TAKEN), 13_010.0);
    assert_eq!(
        jumping.get(sampler::TAKEN),
        4.0,
        "one sample per step, and the start one"
    );
    // Far beyond the bound of a unit with memory: a million seconds, a billion samples, one
    // of them taken (the last, at 1000013.010 s).
    assert_eq!(jumping.do_step(13.0099999, 1e6 + 0.0005), Status::Ok);
    assert_eq!(jumping.get(sampler::TAKEN), 5.0);
    assert_eq!(jumping.get(sampler::Y), 0.5 + 1_000_013_010.0 / 1000.0);
    // Any step up to 2^53 samples: 1e12 s.
    let t = jumping.time();
    assert_eq!(
        jumping.do_step(t, 1e12),
        Status::Ok,
        "{:?}",
        jumping.messages()
    );
    assert_eq!(jumping.get(sampler::TAKEN), 6.0);
    // Past 2^53 samples the instants are no longer distinct: refused, unchanged.
    let t = jumping.time();
    assert_eq!(jumping.do_step(t, 1e308), Status::Error);
    assert!(jumping.last().contains("2^53"), "{}", jumping.last());
    assert_eq!(jumping.time(), t);
}

#[test]
fn a_unit_with_states_and_samples_counts_both() {
    let fmu = Fmu::<Oscillator>::new(CO_SIMULATION);
    fmu.init();
    // 99 s: 99 000 substeps of 1 ms and 990 samples of 0.1 s.
    assert_eq!(fmu.do_step(0.0, 99.0), Status::Ok, "{:?}", fmu.messages());
    // 99.9 s more: 99 900 + 999 > 100 000, though each count alone is below the bound.
    assert_eq!(fmu.do_step(99.0, 99.9), Status::Error);
    let m = fmu.last();
    assert!(m.contains("needs 100899 internal steps"), "{m}");
    assert!(
        m.contains("samples every 0.1 s and RK4 substeps of at most 0.001 s"),
        "{m}"
    );
    assert_eq!(fmu.time(), 99.0);
    let x = fmu.get(oscillator::X);
    assert_eq!(fmu.do_step(99.0, 0.05), Status::Ok);
    assert!((fmu.get(oscillator::X) - x).abs() < 0.2);
}

#[test]
fn a_step_that_does_not_reach_a_new_finite_time_is_refused() {
    let fmu = Fmu::<Faulty>::new(CO_SIMULATION);
    fmu.init_at(1e6);
    // ulp(1e6) is 1.2e-10: t + h == t.
    assert_eq!(fmu.do_step(1e6, 1e-12), Status::Error);
    assert!(
        fmu.last().contains("too small to advance the time"),
        "{}",
        fmu.last()
    );
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.do_step(1e6, h), Status::Error, "h = {h}");
        assert!(
            fmu.last().contains("must be finite and > 0"),
            "{}",
            fmu.last()
        );
    }
    assert_eq!(fmu.time(), 1e6);
    assert_eq!(fmu.do_step(1e6, 1e-3), Status::Ok, "still usable");

    let late = Fmu::<Sampler>::new(CO_SIMULATION);
    late.init_at(1.5e308);
    assert_eq!(late.do_step(1.5e308, 1e308), Status::Error);
    assert!(late.last().contains("is not finite"), "{}", late.last());
    assert_eq!(late.time(), 1.5e308);
}
