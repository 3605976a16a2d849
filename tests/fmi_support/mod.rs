//! A small in-process harness over the exported C functions, with a logger that records what the
//! FMU logs on the calling thread.
#![allow(dead_code)]

use fmi_sys::fmi2::*;
use ref_tire::fmi::exports::*;
use ref_tire::variables::variables;
use std::ffi::CString;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Messages logged on this thread since the last call.
pub use fmu_kit::log_capture::{callbacks, take_messages};

/// The last message logged on this thread, if any (and clears them).
pub fn last_message() -> String {
    take_messages().pop().map(|(_, m)| m).unwrap_or_default()
}

pub fn vr(name: &str) -> u32 {
    variables().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

pub fn guid() -> CString {
    CString::new(ref_tire::model_description::guid()).unwrap()
}

/// An instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    pub fn try_new(name: &str, logging_on: bool) -> Option<Fmu> {
        let callbacks = Box::new(callbacks());
        let name = CString::new(name).unwrap();
        let guid = guid();
        // SAFETY: valid strings and callbacks that outlive the call.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &*callbacks,
                0,
                logging_on as fmi2Boolean,
            )
        };
        (!c.is_null()).then_some(Fmu { c, callbacks })
    }

    pub fn new() -> Fmu {
        Fmu::try_new("tire", true).expect("instantiate")
    }

    pub fn setup(&self, start: f64) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) }
    }

    pub fn enter_init(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// setup(0), enter and exit initialization; panics unless all are OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK);
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        let r = vr(name);
        // SAFETY: live component, one element each.
        unsafe { fmi2SetReal(self.c, &r, 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        let r = vr(name);
        // SAFETY: live component, one element each.
        unsafe { fmi2SetInteger(self.c, &r, 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        let r = vr(name);
        let v = value as fmi2Boolean;
        // SAFETY: live component, one element each.
        unsafe { fmi2SetBoolean(self.c, &r, 1, &v) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        self.try_get_real(name).expect("fmi2GetReal")
    }

    pub fn try_get_real(&self, name: &str) -> Result<f64, fmi2Status> {
        let r = vr(name);
        let mut v = f64::NAN;
        // SAFETY: live component, one element each.
        let status = unsafe { fmi2GetReal(self.c, &r, 1, &mut v) };
        if status == OK { Ok(v) } else { Err(status) }
    }

    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: live component, arrays of equal length.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(status, OK, "{}", last_message());
        values
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }

    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2Terminate(self.c) }
    }

    pub fn reset(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2Reset(self.c) }
    }

    /// n steps of h from t0, each required OK; returns the end time.
    pub fn run(&self, t0: f64, h: f64, n: usize) -> f64 {
        let mut t = t0;
        for _ in 0..n {
            let status = self.do_step(t, h);
            assert!(status == OK || status == WARNING, "doStep at {t}: {}", last_message());
            t += h;
        }
        t
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live component and a slot for the state.
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        // SAFETY: live component, a state it made, a slot for the size.
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) }, OK);
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a buffer of bytes.len() bytes and a slot for the state.
        let status = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
        if status == OK { Ok(s) } else { Err(status) }
    }
}

impl Fmu {
    /// fmi2FreeInstance now, instead of on drop.
    pub fn free(self) {
        let this = std::mem::ManuallyDrop::new(self);
        // SAFETY: the component is live and freed once: `this` is never dropped.
        unsafe { fmi2FreeInstance(this.c) };
        // SAFETY: read once out of the ManuallyDrop, which is not used again.
        drop(unsafe { std::ptr::read(&this.callbacks) });
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = &self.callbacks;
        // SAFETY: the component is live and freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// The scalar outputs, in a fixed order.
pub const SCALAR_OUTPUTS: [&str; 6] = ["axle.Fx", "axle.Fz", "axle.My", "contact.w", "contact.v", "contact.dw"];

/// The FMI 2.0 co-simulation states this FMU can be in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

impl State {
    pub const ALL: [State; 5] =
        [State::Instantiated, State::InitializationMode, State::StepComplete, State::Terminated, State::Error];

    /// The name the FMU uses in its call-sequence messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initialization mode",
            State::StepComplete => "slave initialized (step complete)",
            State::Terminated => "terminated",
            State::Error => "error",
        }
    }
}

/// Every output: the six scalars and the 72-point profile, in value-reference order.
pub fn output_vrs() -> Vec<u32> {
    variables()
        .iter()
        .filter(|v| v.causality == ref_tire::variables::Causality::Output)
        .map(|v| v.value_reference)
        .collect()
}

/// Layout of a serialized FMU state: magic (8), version (4), payload length (8), CRC-32 (4).
pub const SNAPSHOT_HEADER: usize = 24;

/// Re-envelopes a serialized state after editing its JSON payload: valid length and checksum, so
/// that only the content checks of fmi2DeSerializeFMUstate can refuse it.
pub fn forge(bytes: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let mut payload: serde_json::Value = serde_json::from_slice(&bytes[SNAPSHOT_HEADER..]).expect("a JSON payload");
    edit(&mut payload);
    let json = serde_json::to_vec(&payload).unwrap();
    let mut out = bytes[..12].to_vec();
    out.extend_from_slice(&(json.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(&json).to_le_bytes());
    out.extend_from_slice(&json);
    out
}

impl Fmu {
    /// A new instance driven into `state` with the default parameters and inputs. The error state
    /// cannot be reached through bad input (every refused call leaves the state as it was; only
    /// a caught panic leads there), so it is entered by restoring a forged FMU state whose
    /// payload says "Error".
    pub fn in_state(state: State) -> Fmu {
        let fmu = Fmu::new();
        match state {
            State::Instantiated => {}
            State::InitializationMode => assert_eq!(fmu.enter_init(), OK),
            State::StepComplete => {
                fmu.initialize();
                fmu.run(0.0, 1e-4, 3);
            }
            State::Terminated => {
                fmu.initialize();
                fmu.run(0.0, 1e-4, 3);
                assert_eq!(fmu.terminate(), OK);
            }
            State::Error => {
                let snapshot = fmu.get_state();
                let bytes = forge(&fmu.serialize(snapshot), |p| p["state"] = "Error".into());
                let forged = fmu.deserialize(&bytes).expect("a forged error state is well formed");
                assert_eq!(fmu.set_state(forged), OK);
            }
        }
        take_messages();
        fmu
    }

    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: live component; the FMU checks that it made the state.
        unsafe { fmi2SetFMUstate(self.c, state) }
    }

    /// The FMU time (fmi2LastSuccessfulTime), where fmi2GetRealStatus is allowed.
    pub fn time(&self) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: live component and a slot for the value.
        let status = unsafe { fmi2GetRealStatus(self.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
        (status == OK).then_some(t)
    }

    /// All outputs (see [`output_vrs`]), or the status of a refused fmi2GetReal.
    pub fn outputs(&self) -> Result<Vec<f64>, fmi2Status> {
        let vrs = output_vrs();
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: live component, arrays of equal length.
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        if status == OK { Ok(values) } else { Err(status) }
    }
}
