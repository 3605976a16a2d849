//! A copy of the importer's logger callback, with loggingOn and the log categories (which switch
//! the events; warnings and errors always go through).

use fmi_sys::fmi2::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2Status_fmi2Discard, fmi2Status_fmi2Error,
    fmi2Status_fmi2Fatal, fmi2Status_fmi2Warning,
};
use std::ffi::CString;

/// Log categories (name, description) of events, warnings and errors, in that order.
pub type Categories = [(&'static str, &'static str); 3];

/// Index in [`Categories`] of the category a status is logged in.
fn category_of(status: fmi2Status) -> usize {
    match status {
        s if s == fmi2Status_fmi2Error || s == fmi2Status_fmi2Fatal => 2,
        s if s == fmi2Status_fmi2Warning || s == fmi2Status_fmi2Discard => 1,
        _ => 0,
    }
}

pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    categories: Categories,
    enabled: [bool; 3],
}

/// Text safe to pass through C: interior NULs would cut it, so they are replaced.
fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', "?")).unwrap_or_default()
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        categories: Categories,
    ) -> Self {
        Self { callback, environment, instance_name: c_text(instance_name), logging_on, categories, enabled: [true; 3] }
    }

    /// fmi2SetDebugLogging. No categories: all follow `logging_on`. Categories with `logging_on`:
    /// only those are logged. Categories without it: those are switched off.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Result<(), String> {
        let mut listed = [false; 3];
        for name in categories {
            let index = self
                .categories
                .iter()
                .position(|(c, _)| c == name)
                .ok_or_else(|| format!("unknown log category \"{name}\""))?;
            listed[index] = true;
        }
        if categories.is_empty() {
            self.logging_on = logging_on;
            self.enabled = [true; 3];
        } else if logging_on {
            self.logging_on = true;
            self.enabled = listed;
        } else {
            for (enabled, listed) in self.enabled.iter_mut().zip(listed) {
                *enabled &= !listed;
            }
        }
        Ok(())
    }

    /// Errors and warnings (every status but OK) always reach the importer, whatever loggingOn and
    /// the categories say: importers show them by default (fmpy prints every message it is given),
    /// and a warning the user never sees is a wrong result without a sign. Events (OK) only with
    /// loggingOn and their category on.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let category = category_of(status);
        let wanted = category != 0 || (self.logging_on && self.enabled[category]);
        let Some(callback) = self.callback else { return };
        if !wanted {
            return;
        }
        let category_text = c_text(self.categories[category].0);
        let message_text = c_text(message);
        // SAFETY: the callback is the importer's fmi2CallbackLogger, given at fmi2Instantiate; every
        // string is a valid NUL-terminated CString that outlives the call, and the format is the
        // constant "%s" with exactly one string argument, so user text is never a format string.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category_text.as_ptr(),
                c"%s".as_ptr(),
                message_text.as_ptr(),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::log_capture::{callbacks, take_messages};
    use fmi_sys::fmi2::fmi2Status_fmi2OK;

    const CATEGORIES: Categories = [("logEvents", "e"), ("logStatusWarning", "w"), ("logStatusError", "x")];

    fn logger(logging_on: bool) -> Logger {
        let c = callbacks();
        Logger::new(c.logger, c.componentEnvironment, "test", logging_on, CATEGORIES)
    }

    fn logged(logger: &Logger) -> Vec<String> {
        take_messages();
        for (status, text) in [
            (fmi2Status_fmi2OK, "event"),
            (fmi2Status_fmi2Warning, "warning"),
            (fmi2Status_fmi2Discard, "discard"),
            (fmi2Status_fmi2Error, "error"),
        ] {
            logger.log(status, text);
        }
        take_messages().into_iter().map(|(_, m)| m).collect()
    }

    #[test]
    fn warnings_and_errors_reach_the_importer_whatever_logging_on_says() {
        assert_eq!(logged(&logger(false)), ["warning", "discard", "error"], "loggingOn = false");
        assert_eq!(logged(&logger(true)), ["event", "warning", "discard", "error"], "loggingOn = true");
        let mut errors_only = logger(true);
        errors_only.set_debug_logging(true, &["logStatusError".to_owned()]).unwrap();
        assert_eq!(logged(&errors_only), ["warning", "discard", "error"], "only logStatusError listed");
        let mut events_off = logger(true);
        events_off.set_debug_logging(false, &["logEvents".to_owned(), "logStatusWarning".to_owned()]).unwrap();
        assert_eq!(logged(&events_off), ["warning", "discard", "error"], "events and warnings switched off");
        let mut all_off = logger(true);
        all_off.set_debug_logging(false, &[]).unwrap();
        assert_eq!(logged(&all_off), ["warning", "discard", "error"], "loggingOn switched off");
    }
}
