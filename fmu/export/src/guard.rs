//! `catch_unwind` at the C boundary, quietly (ARCHITECTURE.md §4.6).
//!
//! A panic inside an FMI call is caught and logged through the importer's logger. Rust's
//! default panic hook would also print it to the host's stderr, and with `RUST_BACKTRACE=1`
//! capture and symbolize a backtrace first (tens of MB for the first one). The hook installed
//! here records where a panic happened instead, but only for panics inside an FMI call on this
//! thread; every other panic of the process goes to the hook that was there before.

use std::cell::{Cell, RefCell};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

thread_local! {
    /// FMI calls under way on this thread (a logger callback may call back into the FMU).
    static DEPTH: Cell<u32> = const { Cell::new(0) };
    /// `file:line` of the last panic caught on this thread.
    static LOCATION: RefCell<Option<String>> = const { RefCell::new(None) };
}

static HOOK: Once = Once::new();

/// Install the quiet hook once per process (per copy of this crate: each FMU's shared library
/// has its own). Called by `fmi2Instantiate`, before any other call can reach an instance.
pub fn install_hook() {
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if DEPTH.try_with(Cell::get).unwrap_or(0) > 0 {
                let at = info
                    .location()
                    .map(|l| format!("{}:{}:{}", l.file(), l.line(), l.column()));
                let _ = LOCATION.try_with(|l| l.replace(at));
            } else {
                previous(info);
            }
        }));
    });
}

/// Run `f` as (part of) an FMI call: a panic is caught, not printed, and returned as its
/// message with the place it happened.
#[inline]
pub fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    // One thread-local access per call (it is a function call in a shared library); null only
    // while the thread's locals are being destroyed, when the call runs without the flag.
    let depth = DEPTH
        .try_with(|d| d as *const Cell<u32>)
        .unwrap_or(std::ptr::null());
    // SAFETY: a thread's locals outlive every call made on that thread before their
    // destruction began.
    let depth = unsafe { depth.as_ref() };
    if let Some(d) = depth {
        d.set(d.get() + 1);
    }
    let result = catch_unwind(AssertUnwindSafe(f));
    if let Some(d) = depth {
        d.set(d.get().saturating_sub(1));
    }
    result.map_err(|payload| {
        let what = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".into());
        match LOCATION.try_with(|l| l.take()).ok().flatten() {
            Some(at) => format!("{what}, at {at}"),
            None => what,
        }
    })
}
