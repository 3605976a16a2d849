//! The exported FMI 2.0 functions. Each one is a thin wrapper: [`guard`] checks the component
//! pointer and the call sequence, catches panics and logs errors; argument pointers are turned into
//! slices by [`input_slice`] / [`output_slice`], which refuse NULL. Each signature is pinned
//! against its `fmi2XxxTYPE` from fmi-sys.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::instance::{
    ANY, Allowed, BEFORE_INIT, CallResult, FmiState, GETTABLE, IN_INIT, Instance, Model, SETTABLE, STATUS, STEPPING,
};
use super::logger::Logger;
use super::{resources, snapshot};
use fmi_sys::fmi2::*;
use std::collections::HashSet;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;

/// Marks a live component, so that a stale or foreign pointer is less likely to be used.
const COMPONENT_TAG: u64 = 0x5245_4654_4952_4531;

/// What an fmi2Component points to.
struct Component {
    tag: u64,
    instance: Instance,
    /// FMU states created by this instance and not yet freed (their addresses).
    snapshots: HashSet<usize>,
}

/// An FMU state: a copy of the model.
struct Snapshot {
    model: Model,
}

fn state_name(state: FmiState) -> &'static str {
    match state {
        FmiState::Instantiated => "instantiated",
        FmiState::InitializationMode => "initialization mode",
        FmiState::StepComplete => "slave initialized (step complete)",
        FmiState::Terminated => "terminated",
        FmiState::Error => "error",
    }
}

/// The one guard every call with a component goes through.
fn guard(
    c: fmi2Component,
    function: &str,
    allowed: Allowed,
    body: impl FnOnce(&mut Component) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-NULL fmi2Component is, by the FMI contract, a pointer returned by
    // fmi2Instantiate (a Box<Component>) and not yet passed to fmi2FreeInstance; the tag check
    // catches some violations of that contract.
    let component = unsafe { &mut *(c as *mut Component) };
    if component.tag != COMPONENT_TAG {
        return ERROR;
    }
    let state = component.instance.state();
    if !allowed.contains(state) {
        component.instance.logger.log(ERROR, &format!("{function} is not allowed in state {}", state_name(state)));
        return ERROR;
    }
    match catch_unwind(AssertUnwindSafe(|| body(component))) {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            component.instance.logger.log(ERROR, &format!("{function}: {message}"));
            ERROR
        }
        Err(_) => {
            component.instance.model.state = FmiState::Error;
            component
                .instance
                .logger
                .log(ERROR, &format!("{function}: internal error; the instance is now in state error"));
            ERROR
        }
    }
}

/// A slice from an argument array; NULL is refused unless the length is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `len` valid values, as the FMI contract requires.
unsafe fn input_slice<'a, T>(ptr: *const T, len: usize, what: &str) -> Result<&'a [T], String> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL with {len} elements"));
    }
    // SAFETY: non-NULL, and the caller guarantees `len` readable elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// A mutable slice from an argument array; NULL is refused unless the length is 0.
///
/// # Safety
/// A non-NULL `ptr` must point to `len` writable values, as the FMI contract requires.
unsafe fn output_slice<'a, T>(ptr: *mut T, len: usize, what: &str) -> Result<&'a mut [T], String> {
    if len == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL with {len} elements"));
    }
    // SAFETY: non-NULL, and the caller guarantees `len` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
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

fn not_supported(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    guard(c, function, ANY, |_| Err(format!("not supported: {why}")))
}

const MODEL_EXCHANGE: &str = "this FMU implements co-simulation only";

// ---------------------------------------------------------------------------------------------
// Common functions

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetDebugLogging", ANY, |component| {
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
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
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
        let logger = Logger::new(callbacks.logger, callbacks.componentEnvironment, name, loggingOn != 0);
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
        let defaults = match resources::defaults_for(unsafe { text(fmuGUID) }, resources) {
            Ok(defaults) => defaults,
            Err(message) => return refuse(message),
        };
        match &defaults.source {
            None => logger.log(
                OK,
                &format!("instantiated (resourceLocation = {}; no resources are needed)", resources.unwrap_or("none")),
            ),
            Some((path, tire)) => logger
                .log(OK, &format!("instantiated with the parameters of the tire \"{tire}\" from {}", path.display())),
        }
        let component =
            Component { tag: COMPONENT_TAG, instance: Instance::new(logger, defaults), snapshots: HashSet::new() };
        Box::into_raw(Box::new(component)) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if guard(c, "fmi2FreeInstance", ANY, |_| Ok(OK)) != OK {
        return;
    }
    // SAFETY: the guard accepted c as a live Box<Component> from fmi2Instantiate; it is freed once
    // here, and its tag is cleared first so that a second free is refused while the memory lasts.
    let mut component = unsafe { Box::from_raw(c as *mut Component) };
    component.tag = 0;
    for address in component.snapshots.drain() {
        // SAFETY: every registered address is a live Box<Snapshot> made by this instance.
        drop(unsafe { Box::from_raw(address as *mut Snapshot) });
    }
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetupExperiment", BEFORE_INIT, |component| {
        component.instance.setup_experiment(startTime, (stopTimeDefined != 0).then_some(stopTime))
    })
}
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterInitializationMode", BEFORE_INIT, |component| component.instance.enter_initialization())
}
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", IN_INIT, |component| component.instance.exit_initialization())
}
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", STEPPING, |component| component.instance.terminate())
}
const _: fmi2TerminateTYPE = Some(fmi2Terminate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", ANY, |component| component.instance.reset())
}
const _: fmi2ResetTYPE = Some(fmi2Reset);

// ---------------------------------------------------------------------------------------------
// Getting and setting variables

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetReal", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        component.instance.get_reals(vrs, values)?;
        Ok(OK)
    })
}
const _: fmi2GetRealTYPE = Some(fmi2GetReal);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetInteger", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        for (r, v) in vrs.iter().zip(values.iter_mut()) {
            *v = component.instance.get_integer(*r)?;
        }
        Ok(OK)
    })
}
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBoolean", GETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        for (r, v) in vrs.iter().zip(values.iter_mut()) {
            *v = component.instance.get_boolean(*r)? as fmi2Boolean;
        }
        Ok(OK)
    })
}
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetString", GETTABLE, |_| {
        // SAFETY: the importer passes nvr value references and room for nvr values.
        let (vrs, _) = unsafe { (input_slice(vr, nvr, "vr")?, output_slice(value, nvr, "value")?) };
        match vrs.first() {
            Some(&r) => Err(Instance::no_string(r)),
            None => Ok(OK),
        }
    })
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

/// Sets values one by one; if one is refused, none of them is kept.
fn set_each<T: Copy>(
    component: &mut Component,
    vrs: &[fmi2ValueReference],
    values: &[T],
    mut set: impl FnMut(&mut Instance, u32, T) -> Result<(), String>,
) -> CallResult {
    component.instance.all_or_nothing(|instance| {
        for (&r, &v) in vrs.iter().zip(values) {
            set(instance, r, v)?;
        }
        Ok(OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetReal", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        set_each(component, vrs, values, Instance::set_real)
    })
}
const _: fmi2SetRealTYPE = Some(fmi2SetReal);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2SetInteger", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        set_each(component, vrs, values, Instance::set_integer)
    })
}
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2SetBoolean", SETTABLE, |component| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, values) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        set_each(component, vrs, values, |instance, r, v: fmi2Boolean| instance.set_boolean(r, v != 0))
    })
}
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetString", SETTABLE, |_| {
        // SAFETY: the importer passes nvr value references and nvr values.
        let (vrs, _) = unsafe { (input_slice(vr, nvr, "vr")?, input_slice(value, nvr, "value")?) };
        match vrs.first() {
            Some(&r) => Err(Instance::no_string(r)),
            None => Ok(OK),
        }
    })
}
const _: fmi2SetStringTYPE = Some(fmi2SetString);

// ---------------------------------------------------------------------------------------------
// FMU states

/// Refuses a state pointer this instance did not create or already freed.
fn check_snapshot(component: &Component, state: fmi2FMUstate) -> Result<(), String> {
    if state.is_null() || !component.snapshots.contains(&(state as usize)) {
        return Err(format!("FMUstate {state:p} was not created by this instance or was already freed"));
    }
    Ok(())
}

/// Registers a new snapshot and returns its pointer.
fn register(component: &mut Component, model: Model) -> fmi2FMUstate {
    let pointer = Box::into_raw(Box::new(Snapshot { model })) as fmi2FMUstate;
    component.snapshots.insert(pointer as usize);
    pointer
}

/// # Safety
/// `state` must have passed [`check_snapshot`] for this component.
unsafe fn snapshot_of<'a>(state: fmi2FMUstate) -> &'a mut Snapshot {
    // SAFETY: registered pointers are live Box<Snapshot>s owned by this component.
    unsafe { &mut *(state as *mut Snapshot) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2GetFMUstate", ANY, |component| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".into());
        }
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        let model = component.instance.model.clone();
        if slot.is_null() {
            *slot = register(component, model);
        } else {
            check_snapshot(component, *slot)?;
            // SAFETY: checked just above.
            unsafe { snapshot_of(*slot) }.model = model;
        }
        Ok(OK)
    })
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2SetFMUstate", ANY, |component| {
        check_snapshot(component, FMUstate)?;
        // SAFETY: checked just above.
        component.instance.model = unsafe { snapshot_of(FMUstate) }.model.clone();
        Ok(OK)
    })
}
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2FreeFMUstate", ANY, |component| {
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
        // SAFETY: a registered, live Box<Snapshot>, now unregistered and freed once.
        drop(unsafe { Box::from_raw(*slot as *mut Snapshot) });
        *slot = std::ptr::null_mut();
        Ok(OK)
    })
}
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard(c, "fmi2SerializedFMUstateSize", ANY, |component| {
        check_snapshot(component, FMUstate)?;
        if size.is_null() {
            return Err("size is NULL".into());
        }
        // SAFETY: checked just above.
        let bytes = snapshot::serialize(&unsafe { snapshot_of(FMUstate) }.model, &component.instance.defaults.guid)?;
        // SAFETY: non-NULL pointer to the importer's size_t.
        unsafe { *size = bytes.len() };
        Ok(OK)
    })
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, "fmi2SerializeFMUstate", ANY, |component| {
        check_snapshot(component, FMUstate)?;
        // SAFETY: checked just above.
        let bytes = snapshot::serialize(&unsafe { snapshot_of(FMUstate) }.model, &component.instance.defaults.guid)?;
        if size != bytes.len() {
            return Err(format!("size = {size}, but the serialized state has {} bytes", bytes.len()));
        }
        // SAFETY: the importer provides `size` writable bytes (NULL refused).
        let out = unsafe { output_slice(serializedState as *mut u8, size, "serializedState") }?;
        out.copy_from_slice(&bytes);
        Ok(OK)
    })
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2DeSerializeFMUstate", ANY, |component| {
        if FMUstate.is_null() {
            return Err("FMUstate is NULL".into());
        }
        // SAFETY: the importer provides `size` readable bytes (NULL refused).
        let bytes = unsafe { input_slice(serializedState as *const u8, size, "serializedState") }?;
        let model = snapshot::deserialize(bytes, &component.instance.defaults.guid)?;
        // SAFETY: non-NULL pointer to the importer's fmi2FMUstate variable.
        let slot = unsafe { &mut *FMUstate };
        if !slot.is_null() && check_snapshot(component, *slot).is_ok() {
            // SAFETY: checked just above.
            unsafe { snapshot_of(*slot) }.model = model;
        } else {
            *slot = register(component, model);
        }
        Ok(OK)
    })
}
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    not_supported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false")
}
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

// ---------------------------------------------------------------------------------------------
// Model exchange: not implemented

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    not_supported(c, "fmi2EnterEventMode", MODEL_EXCHANGE)
}
const _: fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, _eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    not_supported(c, "fmi2NewDiscreteStates", MODEL_EXCHANGE)
}
const _: fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    not_supported(c, "fmi2EnterContinuousTimeMode", MODEL_EXCHANGE)
}
const _: fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    _enterEventMode: *mut fmi2Boolean,
    _terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    not_supported(c, "fmi2CompletedIntegratorStep", MODEL_EXCHANGE)
}
const _: fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
    not_supported(c, "fmi2SetTime", MODEL_EXCHANGE)
}
const _: fmi2SetTimeTYPE = Some(fmi2SetTime);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, _x: *const fmi2Real, _nx: usize) -> fmi2Status {
    not_supported(c, "fmi2SetContinuousStates", MODEL_EXCHANGE)
}
const _: fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, _derivatives: *mut fmi2Real, _nx: usize) -> fmi2Status {
    not_supported(c, "fmi2GetDerivatives", MODEL_EXCHANGE)
}
const _: fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    _ni: usize,
) -> fmi2Status {
    not_supported(c, "fmi2GetEventIndicators", MODEL_EXCHANGE)
}
const _: fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, _x: *mut fmi2Real, _nx: usize) -> fmi2Status {
    not_supported(c, "fmi2GetContinuousStates", MODEL_EXCHANGE)
}
const _: fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    _x_nominal: *mut fmi2Real,
    _nx: usize,
) -> fmi2Status {
    not_supported(c, "fmi2GetNominalsOfContinuousStates", MODEL_EXCHANGE)
}
const _: fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);

// ---------------------------------------------------------------------------------------------
// Co-simulation

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetRealInputDerivatives", SETTABLE, |component| {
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
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    not_supported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0")
}
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2DoStep", STEPPING, |component| {
        component.instance.do_step(currentCommunicationPoint, communicationStepSize)
    })
}
const _: fmi2DoStepTYPE = Some(fmi2DoStep);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    not_supported(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending")
}
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

/// Writes a status value through a checked pointer.
fn write_status<T>(pointer: *mut T, value: T) -> CallResult {
    if pointer.is_null() {
        return Err("value is NULL".into());
    }
    // SAFETY: non-NULL pointer to the importer's variable of type T.
    unsafe { *pointer = value };
    Ok(OK)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    guard(c, "fmi2GetStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2DoStepStatus {
            component.instance.logger.log(DISCARD, "fmi2GetStatus: only fmi2DoStepStatus is provided");
            return Ok(DISCARD);
        }
        write_status(value, OK)
    })
}
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    guard(c, "fmi2GetRealStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            component.instance.logger.log(DISCARD, "fmi2GetRealStatus: only fmi2LastSuccessfulTime is provided");
            return Ok(DISCARD);
        }
        let time = component.instance.model.tire.as_ref().map_or(component.instance.model.start_time, |t| t.time());
        write_status(value, time)
    })
}
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetIntegerStatus", STATUS, |component| {
        component.instance.logger.log(DISCARD, "fmi2GetIntegerStatus: no integer status is provided");
        Ok(DISCARD)
    })
}
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBooleanStatus", STATUS, |component| {
        if s != fmi2StatusKind_fmi2Terminated {
            component.instance.logger.log(DISCARD, "fmi2GetBooleanStatus: only fmi2Terminated is provided");
            return Ok(DISCARD);
        }
        write_status(value, fmi2False as fmi2Boolean)
    })
}
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetStringStatus", STATUS, |component| {
        component.instance.logger.log(DISCARD, "fmi2GetStringStatus: no string status is provided");
        Ok(DISCARD)
    })
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
