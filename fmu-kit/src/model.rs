//! What a model implements to become an FMU: [`FmuModel`].

use crate::description::ModelInfo;
use crate::logger::Logger;
use crate::state::FmiState;
use crate::table::Variable;
use fmi_sys::fmi2::fmi2Status;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// Result of an FMI call body: a status (OK or Warning) or an error message to log.
pub type CallResult = Result<fmi2Status, String>;

/// A model behind the kit's fmi2 functions ([`export_fmi2!`](crate::export_fmi2)).
///
/// The kit owns the state machine, the call-sequence checks, NULL checks, logging, FMU states
/// and their envelope. Before calling a model method it has checked what the table says: the
/// value reference exists, the type matches, the variable may be set in the current state, a
/// Real is finite, an Integer within [min, max]; the model checks the rest (its own ranges,
/// with its own messages). A model logs its own messages through the `log` it is given.
pub trait FmuModel: Clone + Sized + 'static {
    /// What a variable is bound to in the model.
    type Binding: Copy + PartialEq + std::fmt::Debug + 'static;
    /// The values the fmi2SetXxx functions change, saved so that a refused call keeps none of them.
    type Settable;
    /// The model inside a serialized FMU state (the kit adds the GUID and the FMI state).
    type Snapshot: Serialize + DeserializeOwned;

    /// Name, identifier, units, log categories, FMU-state magic, ...
    const INFO: ModelInfo<'static>;

    /// The variable table in value-reference order; built once (it must not change).
    fn table() -> &'static [Variable<Self::Binding>];

    /// fmi2Instantiate with `guid` (not NULL) and the resourceLocation, if given. The model
    /// refuses a GUID that is not its own (see [`Generated::guid`](crate::Generated)).
    fn instantiate(guid: &str, resource_location: Option<&str>, log: &Logger) -> Result<Self, String>;

    /// fmi2SetupExperiment, with a finite start time and a stop time >= start time.
    fn setup_experiment(&mut self, _start_time: f64, _stop_time: Option<f64>) -> Result<(), String> {
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    fn enter_initialization(&mut self, _log: &Logger) -> CallResult {
        Ok(fmi_sys::fmi2::fmi2Status_fmi2OK)
    }

    /// fmi2ExitInitializationMode; on success the instance is in step complete.
    fn exit_initialization(&mut self, log: &Logger) -> CallResult;

    /// fmi2DoStep from `time` = [`Self::time`] (to the kit's tolerance) by `h` (finite, > 0).
    fn do_step(&mut self, time: f64, h: f64, log: &Logger) -> CallResult;

    /// The model time: the start time before initialization, then the time of the last step.
    fn time(&self) -> f64;

    /// fmi2Reset: back to the model fmi2Instantiate made.
    fn reset(&mut self);

    /// Real values of `vrs`, each a known Real variable.
    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String>;
    /// fmi2GetReal's fast path, tried before the kit checks the references: writes `values` and
    /// returns true only if every reference is a Real that the model reads here without a
    /// refusal. On false the kit checks the references and calls [`Self::get_reals`], which
    /// writes every value again. The default has no fast path.
    #[inline]
    fn get_reals_fast(&self, _vrs: &[u32], _values: &mut [f64]) -> bool {
        false
    }
    /// The value of an Integer variable (`None`: the model has none there).
    fn get_integer(&self, var: &Variable<Self::Binding>) -> Option<i32>;
    /// The value of a Boolean variable.
    fn get_boolean(&self, var: &Variable<Self::Binding>) -> Option<bool>;
    /// The value of a String variable.
    fn get_string(&self, _var: &Variable<Self::Binding>) -> Option<String> {
        None
    }

    fn set_real(&mut self, var: &Variable<Self::Binding>, value: f64) -> Result<(), String>;
    fn set_integer(&mut self, var: &Variable<Self::Binding>, value: i32) -> Result<(), String>;
    fn set_boolean(&mut self, var: &Variable<Self::Binding>, value: bool) -> Result<(), String>;
    fn set_string(&mut self, var: &Variable<Self::Binding>, _value: &str) -> Result<(), String> {
        Err(var.not_of_type("String"))
    }
    /// fmi2SetRealInputDerivatives of order 1 (finite) for a Real input; only called when
    /// [`ModelInfo::can_interpolate_inputs`] is set.
    fn set_real_input_derivative(&mut self, var: &Variable<Self::Binding>, _value: f64) -> Result<(), String> {
        Err(format!("{} takes no input derivative", var.name))
    }

    /// Whether a set of `var` may refuse a value that passed the kit's checks. A multi-value
    /// fmi2SetXxx whose variables all answer `false` is applied without [`Self::save_settable`],
    /// so `false` must hold in every state and for every such value. `true` is always correct.
    fn may_refuse(_var: &Variable<Self::Binding>) -> bool {
        true
    }

    /// fmi2SetReal's fast path: the slot of a Real input that [`Self::set_input_slot`] writes,
    /// for an input that [`Self::may_refuse`] says is never refused. The default has none.
    fn input_slot(_var: &Variable<Self::Binding>) -> Option<u8> {
        None
    }
    /// Sets the input of `slot` (from [`Self::input_slot`]) to a finite value; never refused.
    fn set_input_slot(&mut self, _slot: u8, _value: f64) {}

    fn save_settable(&self) -> Self::Settable;
    fn restore_settable(&mut self, saved: Self::Settable);

    /// The model as it goes into a serialized FMU state.
    fn snapshot(&self) -> Self::Snapshot;
    /// A model from a deserialized FMU state taken in `state`, with `self` the instance's current
    /// model (for what fmi2Instantiate gave it). Refuses content it cannot trust.
    fn restore(&self, state: FmiState, snapshot: Self::Snapshot) -> Result<Self, String>;
}

/// fmi2Instantiate's check of the GUID for a model with one: refused, with the message every FMU
/// of this workspace logs, unless `given` is `own`.
pub fn check_guid(given: &str, own: &str) -> Result<(), String> {
    if given == own {
        return Ok(());
    }
    Err(format!("fmuGUID {given} is not this FMU's ({own}): the modelDescription.xml does not belong to this binary"))
}
