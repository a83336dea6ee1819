//! Logging through the importer's `fmi2CallbackLogger`.

use crate::ffi::{CallbackFunctions, Status};
use std::ffi::CString;

/// The log categories every unit declares (`<LogCategories>`).
pub const CATEGORIES: [(&str, &str); 5] = [
    (
        "logEvents",
        "Events: initialization, time events, state changes",
    ),
    (
        "logStatusWarning",
        "Warnings: inputs that were corrected, fallbacks taken",
    ),
    (
        "logStatusError",
        "Errors: bad inputs, parameters, files and call sequences",
    ),
    ("logStatusFatal", "Fatal errors: internal failures"),
    ("logAll", "Everything"),
];

const EVENTS: usize = 0;
const WARNING: usize = 1;
const ERROR: usize = 2;
const FATAL: usize = 3;
const ALL: usize = 4;

/// The logger of one instance. Warnings and errors reach the importer unless it switched their
/// category off; events only with `loggingOn`.
#[derive(Clone, Debug)]
pub struct Log {
    callbacks: Option<CallbackFunctions>,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 5],
}

// The callbacks are plain C function pointers and an opaque environment pointer that the
// importer owns; FMI requires the importer to serialize calls per instance.
unsafe impl Send for Log {}

impl Log {
    pub fn new(
        callbacks: Option<CallbackFunctions>,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        // The name goes with every message: a huge one is clipped like any echoed value.
        let name = crate::clip(instance_name).replace('\0', "");
        Log {
            callbacks,
            instance_name: CString::new(name).unwrap_or_default(),
            logging_on,
            enabled: [logging_on, true, true, true, logging_on],
        }
    }

    /// A logger that discards everything (for tests of the models through the layer).
    pub fn silent() -> Self {
        Log::new(None, "silent", false)
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// `fmi2SetDebugLogging`: no categories means all of them.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        self.logging_on = on;
        if categories.is_empty() {
            self.enabled = [on; 5];
            // Errors stay visible unless explicitly switched off by name.
            self.enabled[ERROR] = true;
            self.enabled[FATAL] = true;
            self.enabled[WARNING] |= !on;
            return Ok(());
        }
        for c in categories {
            let i = CATEGORIES
                .iter()
                .position(|(n, _)| n == c)
                .ok_or_else(|| format!("unknown log category '{}'", crate::clip(c)))?;
            self.enabled[i] = on;
        }
        Ok(())
    }

    pub fn event(&self, message: &str) {
        if self.logging_on && (self.enabled[EVENTS] || self.enabled[ALL]) {
            self.emit(Status::Ok, CATEGORIES[EVENTS].0, message);
        }
    }

    pub fn warning(&self, message: &str) {
        if self.enabled[WARNING] || (self.logging_on && self.enabled[ALL]) {
            self.emit(Status::Warning, CATEGORIES[WARNING].0, message);
        }
    }

    pub fn error(&self, message: &str) {
        if self.enabled[ERROR] || (self.logging_on && self.enabled[ALL]) {
            self.emit(Status::Error, CATEGORIES[ERROR].0, message);
        }
    }

    pub fn fatal(&self, message: &str) {
        self.emit(Status::Fatal, CATEGORIES[FATAL].0, message);
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(cb) = self.callbacks else { return };
        let Some(logger) = cb.logger else { return };
        // The message is a printf format string for the importer: escape '%'.
        let message = crate::clip_to(message, crate::MESSAGE_CHARS);
        let text = CString::new(message.replace('\0', "").replace('%', "%%")).unwrap_or_default();
        let category = CString::new(category).unwrap_or_default();
        unsafe {
            logger(
                cb.component_environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                text.as_ptr(),
            );
        }
    }
}
