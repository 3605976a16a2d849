//! The FMI 2.0 conformance suite of the workspace's FMUs (feature `testing`).
//!
//! - [`Fmu`]: an instance driven in process through the generic functions of
//!   [`exports`](crate::exports) (no `fmi2*` symbols are needed, so one test binary can hold
//!   several models), with the messages it logs recorded per thread ([`log_capture`](crate::log_capture)).
//! - [`oracle`]: the co-simulation call-sequence table of the standard (Sec. 4.2.4), written out
//!   once, independently of the kit's masks in [`state`](crate::state).
//! - [`suite`] and [`fuzz`]: the bad-input, FMU-state and call-sequence tests, generic over a
//!   [`Conformance`] description of the model; [`conformance_suite!`](crate::conformance_suite)
//!   expands them into `#[test]` functions.

pub mod allocations;
pub mod fuzz;
pub mod generated_files;
pub mod oracle;
pub mod suite;
pub mod threads;

use crate::exports::*;
use crate::fmi2::*;
use crate::log_capture;
use crate::model::FmuModel;
use crate::state::FmiState;
use crate::table::{Causality, Kind, Variable};
use std::ffi::CString;
use std::marker::PhantomData;
use std::ptr::null_mut;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The co-simulation states the kit has, in the order of the standard's table.
pub const STATES: [FmiState; 5] = [
    FmiState::Instantiated,
    FmiState::InitializationMode,
    FmiState::StepComplete,
    FmiState::Terminated,
    FmiState::Error,
];

/// What the suite must know of a model beyond its [`FmuModel`] table. Implemented on a marker
/// type in the model's test crate; only [`Conformance::Model`] and [`Conformance::guid`] are
/// required.
pub trait Conformance: 'static {
    type Model: FmuModel;

    /// The GUID fmi2Instantiate is given (the model's own).
    fn guid() -> String;

    /// The fmuResourceLocation of a new instance (`None`: NULL).
    fn resource_location() -> Option<String> {
        None
    }

    /// A communication step size with which the instance of [`Conformance::prepare`] steps OK.
    const STEP: f64 = 1e-4;

    /// A valid setup of a new instance, before fmi2SetupExperiment (default: the start values).
    fn prepare(_fmu: &Fmu<Self>) {}

    /// Good inputs before step `k` of a run (default: the start values throughout).
    fn drive(_fmu: &Fmu<Self>, _k: usize) {}

    /// Model-specific calls that must all be refused (fmi2Error) by an instance between steps at
    /// time `t` with the inputs of [`Conformance::prepare`]; any accepted change must be put
    /// back. Run by [`suite::refused_calls_never_disturb_the_state`] after the generic ones.
    fn barrage(_fmu: &Fmu<Self>, _t: f64) {}

    /// The outputs checked for NaN and infinity (default: every Real output).
    fn checked_outputs() -> Vec<u32> {
        of_kind::<Self::Model>(|v| v.causality == Causality::Output && is_real(v))
    }

    /// A Real variable whose value may be +-infinity by its definition.
    fn may_be_infinite(_var: &Variable<<Self::Model as FmuModel>::Binding>) -> bool {
        false
    }

    /// Whether fmi2GetReal of the outputs may be refused with `message` after a sequence of
    /// accepted calls (for instance a value too large to represent).
    fn output_refusal_expected(_message: &str) -> bool {
        false
    }

    /// Fuzz: the variables most worth picking, by name (default: every variable).
    fn fuzz_names() -> Vec<String> {
        Self::Model::table().iter().map(|v| v.name.clone()).collect()
    }

    /// Fuzz: the Real values a field byte picks from (default: [`fuzz::REALS`]).
    fn fuzz_reals() -> Vec<f64> {
        fuzz::REALS.to_vec()
    }

    /// Fuzz: the longest step of a run of up to 64 steps (a single fmi2DoStep still takes any
    /// size), for a model whose long steps are costly (default: no limit).
    const FUZZ_LONGEST_RUN_STEP: f64 = f64::INFINITY;

    /// Fuzz: the texts fmi2SetString sets, each with whether it must be refused (default: one
    /// text, "text", that may be refused or not; with more than one a field byte picks it).
    fn fuzz_strings() -> Vec<(String, bool)> {
        vec![("text".to_owned(), false)]
    }

    /// Fuzz: a model-specific edit `which` (0 or 1) of the payload of a serialized state, reading
    /// its fields from `b`; returns whether the edited state must be refused.
    fn fuzz_edit(_which: u8, _b: &mut fuzz::Bytes, _payload: &mut serde_json::Value) -> bool {
        false
    }
}

fn is_real<B>(v: &Variable<B>) -> bool {
    matches!(v.kind, Kind::Real { .. })
}

/// Value references of the variables of `M` for which `keep` holds.
pub fn of_kind<M: FmuModel>(keep: impl Fn(&Variable<M::Binding>) -> bool) -> Vec<u32> {
    M::table().iter().filter(|v| keep(v)).map(|v| v.value_reference).collect()
}

/// The value reference of `name`; panics if there is none.
pub fn vr<M: FmuModel>(name: &str) -> u32 {
    variable::<M>(name).value_reference
}

/// The variable `name`; panics if there is none.
pub fn variable<M: FmuModel>(name: &str) -> &'static Variable<M::Binding> {
    M::table().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// The Real parameters and inputs.
pub fn settable_reals<M: FmuModel>() -> Vec<u32> {
    of_kind::<M>(|v| is_real(v) && matches!(v.causality, Causality::Parameter | Causality::Input))
}

/// The Real inputs.
pub fn real_inputs<M: FmuModel>() -> Vec<u32> {
    of_kind::<M>(|v| is_real(v) && v.causality == Causality::Input)
}

/// The last message logged on this thread, if any (and clears them).
pub fn last_message() -> String {
    log_capture::take_messages().pop().map(|(_, m)| m).unwrap_or_default()
}

/// Messages logged on this thread since the last call.
pub use log_capture::take_messages;

/// Layout of a serialized FMU state: magic (8), version (4), payload length (8), CRC-32 (4).
pub const SNAPSHOT_HEADER: usize = crate::snapshot::HEADER_LEN;

/// Re-envelopes a serialized state after editing its JSON payload: valid length and checksum, so
/// that only the content checks of fmi2DeSerializeFMUstate can refuse it.
pub fn forge(bytes: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let mut payload: serde_json::Value = serde_json::from_slice(&bytes[SNAPSHOT_HEADER..]).expect("a JSON payload");
    edit(&mut payload);
    envelope(&bytes[..12], &serde_json::to_vec(&payload).unwrap())
}

/// `head` (magic and version) with the length and checksum of `json`, then `json`.
pub fn envelope(head: &[u8], json: &[u8]) -> Vec<u8> {
    let mut out = head.to_vec();
    out.extend_from_slice(&(json.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(json).to_le_bytes());
    out.extend_from_slice(json);
    out
}

/// An instance of `C::Model`, freed on drop.
pub struct Fmu<C: Conformance + ?Sized> {
    pub c: fmi2Component,
    callbacks: Box<fmi2CallbackFunctions>,
    model: PhantomData<C>,
}

type Model<C> = <C as Conformance>::Model;

impl<C: Conformance> Fmu<C> {
    /// fmi2Instantiate with the given name, GUID and resource location (all but the name may be
    /// anything; `None`: NULL), as co-simulation with recording callbacks.
    pub fn instantiate(name: &str, guid: &str, resources: Option<&str>, logging_on: bool) -> Option<Fmu<C>> {
        let callbacks = Box::new(log_capture::callbacks());
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let resources = resources.map(|r| CString::new(r).unwrap());
        let location = resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr());
        // SAFETY: valid strings and callbacks that outlive the call (the FMU copies them).
        let c = unsafe {
            fmi2Instantiate::<Model<C>>(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                location,
                &*callbacks,
                0,
                logging_on as fmi2Boolean,
            )
        };
        (!c.is_null()).then_some(Fmu { c, callbacks, model: PhantomData })
    }

    /// An instance with the model's GUID and resource location.
    pub fn try_new(name: &str, logging_on: bool) -> Option<Fmu<C>> {
        Fmu::instantiate(name, &C::guid(), C::resource_location().as_deref(), logging_on)
    }

    /// An instance with logging on; panics if refused.
    pub fn new() -> Fmu<C> {
        Fmu::try_new(Model::<C>::INFO.model_identifier, true)
            .unwrap_or_else(|| panic!("instantiate: {}", last_message()))
    }

    /// The value reference of `name`.
    pub fn vr(name: &str) -> u32 {
        vr::<Model<C>>(name)
    }

    pub fn setup(&self, start: f64) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2SetupExperiment::<Model<C>>(self.c, 0, 0.0, start, 0, 0.0) }
    }

    pub fn enter_init(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2EnterInitializationMode::<Model<C>>(self.c) }
    }

    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2ExitInitializationMode::<Model<C>>(self.c) }
    }

    /// setup(0), enter and exit initialization; panics unless all are OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0), OK, "{}", last_message());
        assert_eq!(self.enter_init(), OK, "{}", last_message());
        assert_eq!(self.exit_init(), OK, "{}", last_message());
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        self.set_reals_by_vr(&[Self::vr(name)], &[value])
    }

    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| Self::vr(n)).collect();
        self.set_reals_by_vr(&vrs, values)
    }

    pub fn set_reals_by_vr(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: live component, arrays of equal length.
        unsafe { fmi2SetReal::<Model<C>>(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// fmi2SetRealInputDerivatives of one input.
    pub fn set_input_derivative(&self, name: &str, order: i32, value: f64) -> fmi2Status {
        let r = Self::vr(name);
        // SAFETY: live component, one element each.
        unsafe { fmi2SetRealInputDerivatives::<Model<C>>(self.c, &r, 1, &order, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        let r = Self::vr(name);
        // SAFETY: live component, one element each.
        unsafe { fmi2SetInteger::<Model<C>>(self.c, &r, 1, &value) }
    }

    pub fn set_string(&self, name: &str, value: &str) -> fmi2Status {
        let (r, text) = (Self::vr(name), CString::new(value).expect("no NUL in the value"));
        let p = text.as_ptr();
        // SAFETY: live component, one element each; `text` outlives the call.
        unsafe { fmi2SetString::<Model<C>>(self.c, &r, 1, &p) }
    }

    pub fn get_string(&self, name: &str) -> String {
        let (r, mut text) = (Self::vr(name), std::ptr::null());
        // SAFETY: live component, one value reference and a slot for the string.
        let status = unsafe { fmi2GetString::<Model<C>>(self.c, &r, 1, &mut text) };
        assert_eq!(status, fmi2Status_fmi2OK, "fmi2GetString {name}: {}", last_message());
        // SAFETY: the FMU returns a NUL-terminated string that lives until its next call.
        unsafe { std::ffi::CStr::from_ptr(text) }.to_str().expect("UTF-8").to_owned()
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        let (r, v) = (Self::vr(name), value as fmi2Boolean);
        // SAFETY: live component, one element each.
        unsafe { fmi2SetBoolean::<Model<C>>(self.c, &r, 1, &v) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        self.try_get_real(name).unwrap_or_else(|s| panic!("fmi2GetReal {name}: {s} {}", last_message()))
    }

    pub fn try_get_real(&self, name: &str) -> Result<f64, fmi2Status> {
        self.try_get_reals_by_vr(&[Self::vr(name)]).map(|v| v[0])
    }

    /// The values of `names`; panics unless fmi2OK.
    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| Self::vr(n)).collect();
        self.try_get_reals_by_vr(&vrs).unwrap_or_else(|_| panic!("fmi2GetReal: {}", last_message()))
    }

    pub fn try_get_reals_by_vr(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: live component, arrays of equal length.
        let status = unsafe { fmi2GetReal::<Model<C>>(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        if status == OK { Ok(values) } else { Err(status) }
    }

    pub fn get_integer(&self, name: &str) -> Result<i32, fmi2Status> {
        let (r, mut v) = (Self::vr(name), 0);
        // SAFETY: live component, one element each.
        let status = unsafe { fmi2GetInteger::<Model<C>>(self.c, &r, 1, &mut v) };
        if status == OK { Ok(v) } else { Err(status) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2DoStep::<Model<C>>(self.c, t, h, 0) }
    }

    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2Terminate::<Model<C>>(self.c) }
    }

    pub fn reset(&self) -> fmi2Status {
        // SAFETY: live component.
        unsafe { fmi2Reset::<Model<C>>(self.c) }
    }

    /// n steps of h from t0, each required OK or Warning; returns the end time.
    pub fn run(&self, t0: f64, h: f64, n: usize) -> f64 {
        let mut t = t0;
        for _ in 0..n {
            let status = self.do_step(t, h);
            assert!(status == OK || status == WARNING, "doStep at {t}: {}", last_message());
            t += h;
        }
        t
    }

    /// A new FMU state; panics unless fmi2OK.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: live component and a slot for the state.
        assert_eq!(unsafe { fmi2GetFMUstate::<Model<C>>(self.c, &mut s) }, OK, "{}", last_message());
        s
    }

    // The FMU checks `state` by address before any use: any pointer is safe to pass.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: live component; the FMU checks that it made the state.
        unsafe { fmi2SetFMUstate::<Model<C>>(self.c, state) }
    }

    pub fn free_state(&self, mut state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: live component; the FMU checks that it made the state.
        unsafe { fmi2FreeFMUstate::<Model<C>>(self.c, &mut state) }
    }

    /// The serialized bytes of `state`; panics unless fmi2OK.
    // The FMU checks `state` by address before any use: any pointer is safe to pass.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        // SAFETY: live component, a state it made, a slot for the size.
        assert_eq!(unsafe { fmi2SerializedFMUstateSize::<Model<C>>(self.c, state, &mut size) }, OK);
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        let status =
            unsafe { fmi2SerializeFMUstate::<Model<C>>(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) };
        assert_eq!(status, OK, "{}", last_message());
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: a buffer of bytes.len() bytes and a slot for the state.
        let status = unsafe {
            fmi2DeSerializeFMUstate::<Model<C>>(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
        };
        if status == OK { Ok(s) } else { Err(status) }
    }

    /// The FMU time (fmi2LastSuccessfulTime), where fmi2GetRealStatus is allowed.
    pub fn time(&self) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: live component and a slot for the value.
        let status = unsafe { fmi2GetRealStatus::<Model<C>>(self.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
        (status == OK).then_some(t)
    }

    /// The checked outputs ([`Conformance::checked_outputs`]), or the status of a refused read.
    pub fn outputs(&self) -> Result<Vec<f64>, fmi2Status> {
        self.try_get_reals_by_vr(&C::checked_outputs())
    }

    /// Every Real parameter and input, read back; panics unless fmi2OK.
    pub fn settable_values(&self) -> Vec<f64> {
        self.try_get_reals_by_vr(&settable_reals::<Model<C>>())
            .unwrap_or_else(|_| panic!("fmi2GetReal: {}", last_message()))
    }

    /// A new instance ([`Conformance::prepare`]d) driven into `state`: stepped 3 times by
    /// [`Conformance::STEP`] for step complete and terminated. The error state cannot be reached
    /// through bad input (every refused call leaves the state as it was; only a caught panic leads
    /// there), so it is entered by restoring a forged FMU state whose payload says "Error".
    pub fn in_state(state: FmiState) -> Fmu<C> {
        let fmu = Fmu::new();
        C::prepare(&fmu);
        let initialize = || {
            fmu.initialize();
            fmu.run(0.0, C::STEP, 3);
        };
        match state {
            FmiState::Instantiated => {}
            FmiState::InitializationMode => {
                assert_eq!(fmu.setup(0.0), OK);
                assert_eq!(fmu.enter_init(), OK);
            }
            FmiState::StepComplete => initialize(),
            FmiState::Terminated => {
                initialize();
                assert_eq!(fmu.terminate(), OK);
            }
            FmiState::Error => {
                let snapshot = fmu.get_state();
                let bytes = forge(&fmu.serialize(snapshot), |p| p["state"] = "Error".into());
                let forged = fmu.deserialize(&bytes).unwrap_or_else(|_| panic!("forged: {}", last_message()));
                assert_eq!(fmu.set_state(forged), OK);
            }
        }
        take_messages();
        fmu
    }

    /// fmi2FreeInstance now, instead of on drop.
    pub fn free(self) {
        let this = std::mem::ManuallyDrop::new(self);
        // SAFETY: the component is live and freed once: `this` is never dropped.
        unsafe { fmi2FreeInstance::<Model<C>>(this.c) };
        // SAFETY: read once out of the ManuallyDrop, which is not used again.
        drop(unsafe { std::ptr::read(&this.callbacks) });
    }
}

impl<C: Conformance> Default for Fmu<C> {
    fn default() -> Self {
        Fmu::new()
    }
}

impl<C: Conformance + ?Sized> Drop for Fmu<C> {
    fn drop(&mut self) {
        let _ = &self.callbacks;
        // SAFETY: the component is live and freed once.
        unsafe { fmi2FreeInstance::<<C as Conformance>::Model>(self.c) };
    }
}

/// Expands into the conformance suite of a model, a `#[test]` function per check in a module
/// `conformance`: `fmu_kit::conformance_suite!(MyConformance);` with `MyConformance:`
/// [`Conformance`]. The fuzz test keeps its proptest failures next to the invoking file
/// (`<file>.proptest-regressions`).
#[macro_export]
macro_rules! conformance_suite {
    ($conformance:ty) => {
        #[allow(unused_imports)]
        mod conformance {
            use super::*;
            $crate::__conformance_tests! { $conformance;
                every_function_in_every_state_follows_the_fmi2_state_machine,
                every_function_refuses_a_null_component,
                the_error_state_is_left_only_by_reset_or_a_restored_state,
                odd_instantiation_arguments_are_refused,
                nan_and_inf_are_refused_for_every_real_variable_in_every_settable_state,
                out_of_range_integers_are_refused,
                null_arrays_with_nvr_above_zero_in_every_array_argument,
                unknown_value_references_in_every_get_and_set,
                values_of_the_wrong_type_are_refused,
                every_truncation_and_every_single_bit_flip_is_refused,
                foreign_bytes_are_refused,
                serialized_size_mismatches_are_refused,
                a_restored_state_continues_bit_for_bit,
                refused_calls_never_disturb_the_state,
                reset_in_every_state_then_a_fresh_initialization_equals_a_new_instance,
            }

            #[test]
            fn random_call_sequences_keep_every_invariant() {
                $crate::testing::fuzz::random_call_sequences::<$conformance>(file!());
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __conformance_tests {
    ($conformance:ty; $($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                $crate::testing::suite::$name::<$conformance>();
            }
        )*
    };
}
