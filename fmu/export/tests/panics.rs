//! A panic inside an FMI call is caught, logged as logStatusFatal "internal error (…)" with the
//! place it happened, and kept off the host's stderr; panics outside FMI calls still reach the
//! process's own panic hook.

mod common;

use common::Fmu;
use common::units::{Faulty, faulty};
use fmu_export::api;
use fmu_export::ffi::{CO_SIMULATION, Status};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// One test, because it installs a panic hook for the whole process first.
#[test]
fn a_caught_panic_is_logged_as_fatal_and_stays_off_the_hosts_panic_hook() {
    let seen: Arc<Mutex<Vec<String>>> = Arc::default();
    let outside = Arc::new(AtomicUsize::new(0));
    {
        let (seen, outside) = (seen.clone(), outside.clone());
        std::panic::set_hook(Box::new(move |info| {
            outside.fetch_add(1, Ordering::SeqCst);
            seen.lock().unwrap().push(info.to_string());
        }));
    }
    // The layer installs its hook at the first fmi2Instantiate, over the host's.
    let fmu = Fmu::<Faulty>::new(CO_SIMULATION);
    fmu.init();
    assert_eq!(fmu.set(faulty::U, -1.0), Status::Ok);
    fmu.clear();
    let (status, _) = fmu.get_status(faulty::Y);
    assert_eq!(status, Status::Error);
    let m = fmu.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].category, "logStatusFatal");
    assert_eq!(m[0].status, Status::Fatal);
    let text = &m[0].text;
    assert!(
        text.starts_with(
            "fmi2GetReal: internal error (index out of bounds: the len is 2 but the index is 7, \
             at fmu/export/tests/common/units.rs:"
        ),
        "{text}"
    );
    assert!(text.ends_with("); the instance must be reset"), "{text}");
    assert_eq!(
        outside.load(Ordering::SeqCst),
        0,
        "the host's hook never saw it"
    );

    // The instance is in Error until reset, and works again after.
    assert_eq!(fmu.do_step(0.0, 0.01), Status::Error);
    assert!(
        fmu.last().contains("must not be called in Error"),
        "{}",
        fmu.last()
    );
    assert_eq!(unsafe { api::reset::<Faulty>(fmu.c) }, Status::Ok);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 0.01), Status::Ok, "{:?}", fmu.messages());

    // A panic of the host itself goes to the host's hook, as before.
    let r = std::panic::catch_unwind(|| panic!("the host's own panic"));
    assert!(r.is_err());
    assert_eq!(outside.load(Ordering::SeqCst), 1);
    assert!(seen.lock().unwrap()[0].contains("the host's own panic"));
    let _ = std::panic::take_hook();
}
