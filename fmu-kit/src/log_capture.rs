//! Callbacks for driving an FMU in-process (tests, benchmarks): the FMU's messages go through
//! fmi-sys's logger callback to the `log` crate, where a recorder keeps them per thread.

use fmi_sys::fmi2::fmi2CallbackFunctions;
use std::cell::RefCell;
use std::sync::Once;

thread_local! {
    static MESSAGES: RefCell<Vec<(log::Level, String)>> = const { RefCell::new(Vec::new()) };
}

struct Recorder;

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        MESSAGES.with(|m| m.borrow_mut().push((record.level(), record.args().to_string())));
    }
    fn flush(&self) {}
}

static RECORDER: Recorder = Recorder;
static INSTALL: Once = Once::new();

/// FMI callbacks whose logger records into this thread's messages (the recorder is installed as
/// the process's `log` logger on first use).
pub fn callbacks() -> fmi2CallbackFunctions {
    INSTALL.call_once(|| {
        log::set_logger(&RECORDER).expect("one logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Messages logged on this thread since the last call, with their levels.
pub fn take_messages() -> Vec<(log::Level, String)> {
    MESSAGES.with(|m| std::mem::take(&mut *m.borrow_mut()))
}

/// The texts of [`take_messages`], one per line.
pub fn take_text() -> String {
    take_messages().into_iter().map(|(_, m)| m).collect::<Vec<_>>().join("\n")
}
