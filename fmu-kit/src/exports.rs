//! The FMI 2.0 functions, generic over the model. [`export_fmi2!`](crate::export_fmi2) defines the
//! exported `extern "C"` symbols, each a one-line call of its namesake here.
//!
//! Each function is a thin wrapper: `guard` checks the component pointer and the call sequence,
//! catches panics and logs errors; argument pointers are turned into slices by `input_slice` /
//! `output_slice`, which refuse NULL.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use crate::instance::Instance;
use crate::logger::Logger;
use crate::model::{CallResult, FmuModel};
use crate::snapshot;
use crate::state::{ANY, Allowed, BEFORE_INIT, FmiState, GETTABLE, IN_INIT, SETTABLE, STATUS, STEPPING};
use fmi_sys::fmi2::*;
use std::collections::HashSet;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;

/// What an fmi2Component points to.
struct Component<M: FmuModel> {
    /// [`tag`] while live, so that a stale or foreign pointer is less likely to be used.
    tag: u64,
    instance: Instance<M>,
    /// FMU states created by this instance and not yet freed (their addresses).
    snapshots: HashSet<usize>,
    /// The strings of the last fmi2GetString, which the importer reads until its next call.
    strings: Vec<CString>,
}

/// The tag of a live component of `M`: its FMU-state magic.
fn tag<M: FmuModel>() -> u64 {
    u64::from_le_bytes(M::INFO.state_magic)
}

/// An FMU state: a copy of the model and of the FMI state.
struct Snapshot<M> {
    state: FmiState,
    model: M,
}

/// The one guard every call with a component goes through. Inlined into each fmi2 function; its
/// refusals are logged out of line.
#[inline(always)]
fn guard<M: FmuModel>(
    c: fmi2Component,
    function: &str,
    allowed: Allowed,
    body: impl FnOnce(&mut Component<M>) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-NULL fmi2Component is, by the FMI contract, a pointer returned by
    // fmi2Instantiate (a Box<Component<M>>) and not yet passed to fmi2FreeInstance; the tag check
    // catches some violations of that contract.
    let component = unsafe { &mut *(c as *mut Component<M>) };
    if component.tag != tag::<M>() {
        return ERROR;
    }
    let state = component.instance.state;
    if !allowed.contains(state) {
        return refuse_in_state(&component.instance.logger, function, state);
    }
    // The closure returns the status alone: catch_unwind passes its result through memory, and a
    // CallResult there is written in 4-byte and read in 8-byte pieces (a store-to-load forward
    // that fails, some 10 cycles on every call).
    let run = || match body(component) {
        Ok(status) => status,
        Err(message) => refuse(&component.instance.logger, function, &message),
    };
    match catch_unwind(AssertUnwindSafe(run)) {
        Ok(status) => status,
        Err(_) => internal_error(&mut component.instance, function),
    }
}

#[cold]
#[inline(never)]
fn refuse_in_state(logger: &Logger, function: &str, state: FmiState) -> fmi2Status {
    logger.log(ERROR, &format!("{function} is not allowed in state {}", state.name()));
    ERROR
}

#[cold]
#[inline(never)]
fn refuse(logger: &Logger, function: &str, message: &str) -> fmi2Status {
    logger.log(ERROR, &format!("{function}: {message}"));
    ERROR
}

#[cold]
#[inline(never)]
fn internal_error<M: FmuModel>(instance: &mut Instance<M>, function: &str) -> fmi2Status {
    instance.state = FmiState::Error;
    instance.logger.log(ERROR, &format!("{function}: internal error; the instance is now in state error"));
    ERROR
}

/// A slice from an argument array; NULL is refused unless the length is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `len` valid values, as the FMI contract requires.
#[inline]
unsafe fn input_slice<'a, T>(ptr: *const T, len: usize, what: &str) -> Result<&'a [T], String> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(null_array(what, len));
    }
    // SAFETY: non-NULL, and the caller guarantees `len` readable elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// A mutable slice from an argument array; NULL is refused unless the length is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `len` writable values, as the FMI contract requires.
#[inline]
unsafe fn output_slice<'a, T>(ptr: *mut T, len: usize, what: &str) -> Result<&'a mut [T], String> {
    if len == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(null_array(what, len));
    }
    // SAFETY: non-NULL, and the caller guarantees `len` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

#[cold]
fn null_array(what: &str, len: usize) -> String {
    format!("{what} is NULL with {len} elements")
}

/// # Safety
/// A non-NULL `ptr` must be a NUL-terminated string.
unsafe fn text<'a>(ptr: fmi2String) -> Option<&'a str> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the FMI contract.
    unsafe { CStr::from_ptr(ptr) }.to_str().ok()
}

fn not_supported<M: FmuModel>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    guard::<M>(c, function, ANY, |_| Err(format!("not supported: {why}")))
}

const MODEL_EXCHANGE: &str = "this FMU implements co-simulation only";

// ---------------------------------------------------------------------------------------------
// Common functions

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetDebugLogging", ANY, |component| {
        // SAFETY: the importer passes nCategories strings (checked for NULL by input_slice).
        let pointers = unsafe { input_slice(categories, nCategories, "categories") }?;
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            // SAFETY: each category is a NUL-terminated string or NULL.
            names.push(unsafe { text(p) }.ok_or("a category is NULL or not UTF-8")?.to_owned());
        }
        component.instance.logger.set_debug_logging(loggingOn != 0, &names)?;
        Ok(OK)
    })
}

pub unsafe fn fmi2Instantiate<M: FmuModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL, and by the FMI contract a valid fmi2CallbackFunctions; it is copied.
        let callbacks = unsafe { *functions };
        // SAFETY: instanceName is NULL or a NUL-terminated string.
        let name = unsafe { text(instanceName) }.unwrap_or("");
        let logger =
            Logger::new(callbacks.logger, callbacks.componentEnvironment, name, loggingOn != 0, M::INFO.log_categories);
        let refuse = |message: String| {
            logger.log(ERROR, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if callbacks.logger.is_none() {
            return std::ptr::null_mut();
        }
        if instanceName.is_null() || name.is_empty() {
            return refuse("instanceName is NULL or empty".into());
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return refuse(format!("fmuType = {fmuType}: {MODEL_EXCHANGE} (fmi2CoSimulation = 1)"));
        }
        // SAFETY: NULL or a NUL-terminated string.
        let resources = unsafe { text(fmuResourceLocation) };
        // SAFETY: fmuGUID is NULL or a NUL-terminated string.
        let Some(guid) = (unsafe { text(fmuGUID) }) else { return refuse("fmuGUID is NULL".into()) };
        let model = match M::instantiate(guid, resources, &logger) {
            Ok(model) => model,
            Err(message) => return refuse(message),
        };
        let instance = Instance::new(logger, guid.to_owned(), model);
        let component = Component { tag: tag::<M>(), instance, snapshots: HashSet::new(), strings: Vec::new() };
        Box::into_raw(Box::new(component)) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    if guard::<M>(c, "fmi2FreeInstance", ANY, |_| Ok(OK)) != OK {
        return;
    }
    // SAFETY: the guard accepted c as a live Box<Component<M>> from fmi2Instantiate; it is freed
    // once here, and its tag is cleared first so that a second free is refused while the memory lasts.
    let mut component = unsafe { Box::from_raw(c as *mut Component<M>) };
    component.tag = 0;
    for address in component.snapshots.drain() {
        // SAFETY: every registered address is a live Box<Snapshot<M>> made by this instance.
        drop(unsafe { Box::from_raw(address as *mut Snapshot<M>) });
    }
}

pub unsafe fn fmi2SetupExperiment<M: FmuModel>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetupExperiment", BEFORE_INIT, |component| {
        component.instance.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime))
    })
}

pub unsafe fn fmi2EnterInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, "fmi2EnterInitializationMode", BEFORE_INIT, |component| component.instance.enter_initialization())
}

pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, "fmi2ExitInitializationMode", IN_INIT, |component| component.instance.exit_initialization())
}

pub unsafe fn fmi2Terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, "fmi2Terminate", STEPPING, |component| component.instance.terminate())
}

pub unsafe fn fmi2Reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, "fmi2Reset", ANY, |component| component.instance.reset())
}

// ---------------------------------------------------------------------------------------------
// Getting and setting variables

pub unsafe fn fmi2GetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetReal", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        component.instance.get_reals(vrs, values)?;
        Ok(OK)
    })
}

pub unsafe fn fmi2GetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetInteger", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        for (r, v) in vrs.iter().zip(values.iter_mut()) {
            *v = component.instance.get_integer(*r)?;
        }
        Ok(OK)
    })
}

pub unsafe fn fmi2GetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetBoolean", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        for (r, v) in vrs.iter().zip(values.iter_mut()) {
            *v = component.instance.get_boolean(*r)? as fmi2Boolean;
        }
        Ok(OK)
    })
}

pub unsafe fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetString", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        let mut strings = Vec::with_capacity(vrs.len());
        for &r in vrs {
            strings.push(CString::new(component.instance.get_string(r)?.replace('\0', "?")).unwrap_or_default());
        }
        for (s, v) in strings.iter().zip(values.iter_mut()) {
            *v = s.as_ptr();
        }
        // The pointers stay valid: moving the Vec does not move the strings' bytes.
        component.strings = strings;
        Ok(OK)
    })
}

pub unsafe fn fmi2SetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetReal", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        component.instance.set_reals(vrs, values)
    })
}

pub unsafe fn fmi2SetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetInteger", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        component.instance.set_integers(vrs, values)
    })
}

pub unsafe fn fmi2SetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetBoolean", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        component.instance.set_booleans(vrs, values)
    })
}

pub unsafe fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetString", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        component.instance.all_or_nothing(|instance| {
            for (&r, &v) in vrs.iter().zip(values) {
                let var = Instance::<M>::string_variable(r)?;
                // SAFETY: each value is a NUL-terminated string or NULL.
                let text =
                    unsafe { text(v) }.ok_or_else(|| format!("the value of {} is NULL or not UTF-8", var.name))?;
                instance.set_string(var, text)?;
            }
            Ok(OK)
        })
    })
}

// ---------------------------------------------------------------------------------------------
// FMU states

/// Refuses a state pointer this instance did not create or already freed.
fn check_snapshot<M: FmuModel>(component: &Component<M>, state: fmi2FMUstate) -> Result<(), String> {
    if state.is_null() || !component.snapshots.contains(&(state as usize)) {
        return Err(format!("FMUstate {state:p} was not created by this instance or was already freed"));
    }
    Ok(())
}

/// Registers a new snapshot and returns its pointer.
fn register<M: FmuModel>(component: &mut Component<M>, snapshot: Snapshot<M>) -> fmi2FMUstate {
    let pointer = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
    component.snapshots.insert(pointer as usize);
    pointer
}

/// # Safety
/// `state` must have passed [`check_snapshot`] for this component.
unsafe fn snapshot_of<'a, M>(state: fmi2FMUstate) -> &'a mut Snapshot<M> {
    // SAFETY: registered pointers are live Box<Snapshot<M>>s owned by this component.
    unsafe { &mut *(state as *mut Snapshot<M>) }
}

pub unsafe fn fmi2GetFMUstate<M: FmuModel>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard::<M>(c, "fmi2GetFMUstate", ANY, |component| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        let snapshot = Snapshot { state: component.instance.state, model: component.instance.model.clone() };
        if slot.is_null() {
            *slot = register(component, snapshot);
        } else {
            check_snapshot(component, *slot)?;
            // SAFETY: checked just above.
            *unsafe { snapshot_of::<M>(*slot) } = snapshot;
        }
        Ok(OK)
    })
}

pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guard::<M>(c, "fmi2SetFMUstate", ANY, |component| {
        check_snapshot(component, FMUstate)?;
        // SAFETY: checked just above.
        let snapshot = unsafe { snapshot_of::<M>(FMUstate) };
        component.instance.state = snapshot.state;
        component.instance.model = snapshot.model.clone();
        Ok(OK)
    })
}

pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard::<M>(c, "fmi2FreeFMUstate", ANY, |component| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            return Ok(OK);
        }
        check_snapshot(component, *slot)?;
        component.snapshots.remove(&(*slot as usize));
        // SAFETY: a registered, live Box<Snapshot<M>>, now unregistered and freed once.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot<M>) });
        *slot = std::ptr::null_mut();
        Ok(OK)
    })
}

/// The serialized bytes of a registered FMU state.
fn serialized<M: FmuModel>(component: &Component<M>, state: fmi2FMUstate) -> Result<Vec<u8>, String> {
    check_snapshot(component, state)?;
    // SAFETY: checked just above.
    let snapshot = unsafe { snapshot_of::<M>(state) };
    snapshot::serialize(snapshot.state, &snapshot.model, &component.instance.guid)
}

pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard::<M>(c, "fmi2SerializedFMUstateSize", ANY, |component| {
        check_snapshot(component, FMUstate)?;
        if size.is_null() {
            return Err("size is NULL".into());
        }
        let bytes = serialized(component, FMUstate)?;
        // SAFETY: non-NULL pointer to the importer's size_t.
        unsafe { *size = bytes.len() };
        Ok(OK)
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard::<M>(c, "fmi2SerializeFMUstate", ANY, |component| {
        let bytes = serialized(component, FMUstate)?;
        if size != bytes.len() {
            return Err(format!("size = {size}, but the serialized state has {} bytes", bytes.len()));
        }
        // SAFETY: the importer provides `size` writable bytes (NULL refused).
        let out = unsafe { output_slice(serializedState as *mut u8, size, "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(OK)
    })
}

pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, "fmi2DeSerializeFMUstate", ANY, |component| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".into());
        }
        // SAFETY: the importer provides `size` readable bytes (NULL refused).
        let bytes = unsafe { input_slice(serializedState as *const u8, size, "serializedState") }?;
        let instance = &component.instance;
        let (state, model) = snapshot::deserialize(bytes, &instance.guid, &instance.model)?;
        let snapshot = Snapshot { state, model };
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        if !slot.is_null() && check_snapshot(component, *slot).is_ok() {
            // SAFETY: checked just above.
            *unsafe { snapshot_of::<M>(*slot) } = snapshot;
        } else {
            *slot = register(component, snapshot);
        }
        Ok(OK)
    })
}

pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false")
}

// ---------------------------------------------------------------------------------------------
// Model exchange: not implemented

pub unsafe fn fmi2EnterEventMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    not_supported::<M>(c, "fmi2EnterEventMode", MODEL_EXCHANGE)
}

pub unsafe fn fmi2NewDiscreteStates<M: FmuModel>(c: fmi2Component, _eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    not_supported::<M>(c, "fmi2NewDiscreteStates", MODEL_EXCHANGE)
}

pub unsafe fn fmi2EnterContinuousTimeMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    not_supported::<M>(c, "fmi2EnterContinuousTimeMode", MODEL_EXCHANGE)
}

pub unsafe fn fmi2CompletedIntegratorStep<M: FmuModel>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    _enterEventMode: *mut fmi2Boolean,
    _terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    not_supported::<M>(c, "fmi2CompletedIntegratorStep", MODEL_EXCHANGE)
}

pub unsafe fn fmi2SetTime<M: FmuModel>(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
    not_supported::<M>(c, "fmi2SetTime", MODEL_EXCHANGE)
}

pub unsafe fn fmi2SetContinuousStates<M: FmuModel>(c: fmi2Component, _x: *const fmi2Real, _nx: usize) -> fmi2Status {
    not_supported::<M>(c, "fmi2SetContinuousStates", MODEL_EXCHANGE)
}

pub unsafe fn fmi2GetDerivatives<M: FmuModel>(c: fmi2Component, _derivatives: *mut fmi2Real, _nx: usize) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetDerivatives", MODEL_EXCHANGE)
}

pub unsafe fn fmi2GetEventIndicators<M: FmuModel>(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    _ni: usize,
) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetEventIndicators", MODEL_EXCHANGE)
}

pub unsafe fn fmi2GetContinuousStates<M: FmuModel>(c: fmi2Component, _x: *mut fmi2Real, _nx: usize) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetContinuousStates", MODEL_EXCHANGE)
}

pub unsafe fn fmi2GetNominalsOfContinuousStates<M: FmuModel>(
    c: fmi2Component,
    _x_nominal: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetNominalsOfContinuousStates", MODEL_EXCHANGE)
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard::<M>(c, "fmi2SetRealInputDerivatives", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references, orders and values.
        let (vrs, orders, values) = unsafe {
            (input_slice(vr, nvr, "vr")?, input_slice(order, nvr, "order")?, input_slice(value, nvr, "value")?)
        };
        component.instance.all_or_nothing(|instance| {
            for ((&r, &o), &v) in vrs.iter().zip(orders).zip(values) {
                instance.set_real_derivative(r, o, v)?;
            }
            Ok(OK)
        })
    })
}

pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    not_supported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0")
}

pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, "fmi2DoStep", STEPPING, |component| {
        component.instance.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

pub unsafe fn fmi2CancelStep<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    not_supported::<M>(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending")
}

/// Writes a status value through a checked pointer.
fn write_status<T>(pointer: *mut T, value: T) -> CallResult {
    if pointer.is_null() {
        return Err("value is NULL".into());
    }
    // SAFETY: non-NULL pointer to the importer's variable of type T.
    unsafe { *pointer = value };
    Ok(OK)
}

pub unsafe fn fmi2GetStatus<M: FmuModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    guard::<M>(c, "fmi2GetStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2DoStepStatus {
            component.instance.logger.log(DISCARD, "fmi2GetStatus: only fmi2DoStepStatus is provided");
            return Ok(DISCARD);
        }
        write_status(value, OK)
    })
}

pub unsafe fn fmi2GetRealStatus<M: FmuModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    guard::<M>(c, "fmi2GetRealStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            component.instance.logger.log(DISCARD, "fmi2GetRealStatus: only fmi2LastSuccessfulTime is provided");
            return Ok(DISCARD);
        }
        write_status(value, component.instance.model.time())
    })
}

pub unsafe fn fmi2GetIntegerStatus<M: FmuModel>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetIntegerStatus", STATUS, |component| {
        component.instance.logger.log(DISCARD, "fmi2GetIntegerStatus: no integer status is provided");
        Ok(DISCARD)
    })
}

pub unsafe fn fmi2GetBooleanStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetBooleanStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2Terminated {
            component.instance.logger.log(DISCARD, "fmi2GetBooleanStatus: only fmi2Terminated is provided");
            return Ok(DISCARD);
        }
        write_status(value, fmi2False as fmi2Boolean)
    })
}

pub unsafe fn fmi2GetStringStatus<M: FmuModel>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard::<M>(c, "fmi2GetStringStatus", STATUS, |component| {
        component.instance.logger.log(DISCARD, "fmi2GetStringStatus: no string status is provided");
        Ok(DISCARD)
    })
}

/// Defines the 44 exported FMI 2.0 functions for a model type (an [`FmuModel`]) in the calling
/// module. Invoke it once, in the model's cdylib crate; a binary must link one invocation only.
///
/// ```ignore
/// pub mod exports {
///     fmu_kit::export_fmi2!(crate::MyModel);
/// }
/// ```
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__export_fmi2_functions! { $model;
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE(c: fmi2Component, logging_on: fmi2Boolean,
                n_categories: usize, categories: (*const fmi2String)) -> fmi2Status;
            fmi2Instantiate: fmi2InstantiateTYPE(instance_name: fmi2String, fmu_type: fmi2Type, guid: fmi2String,
                resource_location: fmi2String, functions: (*const fmi2CallbackFunctions), visible: fmi2Boolean,
                logging_on: fmi2Boolean) -> fmi2Component;
            fmi2FreeInstance: fmi2FreeInstanceTYPE(c: fmi2Component) -> ();
            fmi2SetupExperiment: fmi2SetupExperimentTYPE(c: fmi2Component, tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real)
                -> fmi2Status;
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE(c: fmi2Component) -> fmi2Status;
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE(c: fmi2Component) -> fmi2Status;
            fmi2Terminate: fmi2TerminateTYPE(c: fmi2Component) -> fmi2Status;
            fmi2Reset: fmi2ResetTYPE(c: fmi2Component) -> fmi2Status;
            fmi2GetReal: fmi2GetRealTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*mut fmi2Real)) -> fmi2Status;
            fmi2GetInteger: fmi2GetIntegerTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*mut fmi2Integer)) -> fmi2Status;
            fmi2GetBoolean: fmi2GetBooleanTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*mut fmi2Boolean)) -> fmi2Status;
            fmi2GetString: fmi2GetStringTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*mut fmi2String)) -> fmi2Status;
            fmi2SetReal: fmi2SetRealTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*const fmi2Real)) -> fmi2Status;
            fmi2SetInteger: fmi2SetIntegerTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*const fmi2Integer)) -> fmi2Status;
            fmi2SetBoolean: fmi2SetBooleanTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*const fmi2Boolean)) -> fmi2Status;
            fmi2SetString: fmi2SetStringTYPE(c: fmi2Component, vr: (*const fmi2ValueReference), nvr: usize,
                value: (*const fmi2String)) -> fmi2Status;
            fmi2GetFMUstate: fmi2GetFMUstateTYPE(c: fmi2Component, state: (*mut fmi2FMUstate)) -> fmi2Status;
            fmi2SetFMUstate: fmi2SetFMUstateTYPE(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status;
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE(c: fmi2Component, state: (*mut fmi2FMUstate)) -> fmi2Status;
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE(c: fmi2Component, state: fmi2FMUstate,
                size: (*mut usize)) -> fmi2Status;
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE(c: fmi2Component, state: fmi2FMUstate,
                bytes: (*mut fmi2Byte), size: usize) -> fmi2Status;
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE(c: fmi2Component, bytes: (*const fmi2Byte),
                size: usize, state: (*mut fmi2FMUstate)) -> fmi2Status;
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE(c: fmi2Component,
                unknown: (*const fmi2ValueReference), n_unknown: usize, known: (*const fmi2ValueReference),
                n_known: usize, dv_known: (*const fmi2Real), dv_unknown: (*mut fmi2Real)) -> fmi2Status;
            fmi2EnterEventMode: fmi2EnterEventModeTYPE(c: fmi2Component) -> fmi2Status;
            fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE(c: fmi2Component, info: (*mut fmi2EventInfo))
                -> fmi2Status;
            fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE(c: fmi2Component) -> fmi2Status;
            fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE(c: fmi2Component,
                no_prior: fmi2Boolean, enter_event_mode: (*mut fmi2Boolean), terminate: (*mut fmi2Boolean))
                -> fmi2Status;
            fmi2SetTime: fmi2SetTimeTYPE(c: fmi2Component, time: fmi2Real) -> fmi2Status;
            fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE(c: fmi2Component, x: (*const fmi2Real), nx: usize)
                -> fmi2Status;
            fmi2GetDerivatives: fmi2GetDerivativesTYPE(c: fmi2Component, derivatives: (*mut fmi2Real), nx: usize)
                -> fmi2Status;
            fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE(c: fmi2Component, indicators: (*mut fmi2Real),
                ni: usize) -> fmi2Status;
            fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE(c: fmi2Component, x: (*mut fmi2Real), nx: usize)
                -> fmi2Status;
            fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE(c: fmi2Component,
                nominal: (*mut fmi2Real), nx: usize) -> fmi2Status;
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE(c: fmi2Component,
                vr: (*const fmi2ValueReference), nvr: usize, order: (*const fmi2Integer), value: (*const fmi2Real))
                -> fmi2Status;
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE(c: fmi2Component,
                vr: (*const fmi2ValueReference), nvr: usize, order: (*const fmi2Integer), value: (*mut fmi2Real))
                -> fmi2Status;
            fmi2DoStep: fmi2DoStepTYPE(c: fmi2Component, current: fmi2Real, step: fmi2Real, no_prior: fmi2Boolean)
                -> fmi2Status;
            fmi2CancelStep: fmi2CancelStepTYPE(c: fmi2Component) -> fmi2Status;
            fmi2GetStatus: fmi2GetStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: (*mut fmi2Status))
                -> fmi2Status;
            fmi2GetRealStatus: fmi2GetRealStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: (*mut fmi2Real))
                -> fmi2Status;
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE(c: fmi2Component, s: fmi2StatusKind,
                value: (*mut fmi2Integer)) -> fmi2Status;
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE(c: fmi2Component, s: fmi2StatusKind,
                value: (*mut fmi2Boolean)) -> fmi2Status;
            fmi2GetStringStatus: fmi2GetStringStatusTYPE(c: fmi2Component, s: fmi2StatusKind,
                value: (*mut fmi2String)) -> fmi2Status;
        }

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::exports::fmi2GetTypesPlatform()
        }
        const _: $crate::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::exports::fmi2GetVersion()
        }
        const _: $crate::fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    };
}

/// The 42 functions with a component or an instantiation: each forwards to its generic namesake
/// in [`exports`](crate::exports) and is pinned against its `fmi2XxxTYPE`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_functions {
    ($model:ty; $($name:ident : $pin:ident ($($arg:ident : $ty:tt),* $(,)?) -> $ret:tt;)*) => {
        $(
            #[unsafe(no_mangle)]
            #[allow(non_snake_case, clippy::missing_safety_doc, clippy::unused_unit)]
            pub unsafe extern "C" fn $name($($arg: $crate::__fmi2_type!($ty)),*) -> $crate::__fmi2_type!($ret) {
                // SAFETY: the importer's arguments go on unchanged, under the same FMI contract.
                unsafe { $crate::exports::$name::<$model>($($arg),*) }
            }
            const _: $crate::fmi2::$pin = Some($name);
        )*
    };
}

/// A type of the list above, with the fmi2 names taken from fmi-sys.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_type {
    (()) => { () };
    (usize) => { usize };
    ((*mut usize)) => { *mut usize };
    ((*const $t:ident)) => { *const $crate::fmi2::$t };
    ((*mut $t:ident)) => { *mut $crate::fmi2::$t };
    ($t:ident) => { $crate::fmi2::$t };
}
