//! One FMU instance: the FMI state machine around a model, and the generic checks of the get/set
//! dispatch. Safe Rust; the C boundary is in `exports`.

use crate::logger::Logger;
use crate::model::{CallResult, FmuModel};
use crate::state::FmiState::{self, *};
use crate::table::{Causality, FmiType, Kind, Variability, Variable};
use fmi_sys::fmi2::fmi2Status_fmi2OK;

pub struct Instance<M: FmuModel> {
    pub logger: Logger,
    pub state: FmiState,
    pub model: M,
    /// The GUID the instance was created with; its serialized FMU states carry it.
    pub guid: String,
    /// Per value reference, what fmi2SetReal and fmi2GetReal may take without the full checks.
    real_access: Box<[RealAccess]>,
}

/// What a value reference is to the Real calls' fast paths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum RealAccess {
    NotReal,
    Real,
    /// A Real input that the model takes at every finite value ([`FmuModel::may_refuse`] false):
    /// settable in every state the kit lets fmi2SetReal through.
    FreeInput,
    /// A free input that the model writes by its slot ([`FmuModel::input_slot`]).
    SlottedInput(u8),
}

impl RealAccess {
    fn of<B>(var: &Variable<B>, may_refuse: bool, slot: Option<u8>) -> Self {
        match (var.kind.fmi_type(), var.causality) {
            (FmiType::Real, Causality::Input) if !may_refuse => {
                slot.map_or(RealAccess::FreeInput, RealAccess::SlottedInput)
            }
            (FmiType::Real, _) => RealAccess::Real,
            _ => RealAccess::NotReal,
        }
    }
}

type Var<M> = Variable<<M as FmuModel>::Binding>;

/// The most values an fmi2SetReal takes by the shortest path (a step's inputs are a few).
const SHORT_SET: usize = 8;

impl<M: FmuModel> Instance<M> {
    pub fn new(logger: Logger, guid: String, model: M) -> Self {
        let access = |var| RealAccess::of(var, M::may_refuse(var), M::input_slot(var));
        let real_access = M::table().iter().map(access).collect();
        Self { logger, state: Instantiated, model, guid, real_access }
    }

    #[inline]
    fn variable(vr: u32) -> Result<&'static Var<M>, String> {
        M::table().get(vr as usize).ok_or_else(|| unknown(vr))
    }

    /// The variable of `vr`, refused unless of type `wanted`.
    #[inline]
    fn typed(vr: u32, wanted: FmiType) -> Result<&'static Var<M>, String> {
        let var = Self::variable(vr)?;
        if var.kind.fmi_type() != wanted {
            return Err(not_of_type(var, wanted));
        }
        Ok(var)
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return Err(format!("stopTime = {stop} must be finite and >= startTime = {start_time}"));
        }
        self.model.setup_experiment(start_time, stop_time)?;
        Ok(fmi2Status_fmi2OK)
    }

    pub fn enter_initialization(&mut self) -> CallResult {
        let status = self.model.enter_initialization(&self.logger)?;
        self.state = InitializationMode;
        Ok(status)
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        let status = self.model.exit_initialization(&self.logger)?;
        self.state = StepComplete;
        Ok(status)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.state = Terminated;
        Ok(fmi2Status_fmi2OK)
    }

    pub fn reset(&mut self) -> CallResult {
        self.model.reset();
        self.state = Instantiated;
        self.logger.log(fmi2Status_fmi2OK, "reset to the state after fmi2Instantiate");
        Ok(fmi2Status_fmi2OK)
    }

    #[inline]
    pub fn do_step(&mut self, communication_point: f64, step: f64) -> CallResult {
        // One test on the path: step > 0, and the step, its start and its end finite (x * 0 is 0
        // only for finite x; NaN fails every comparison).
        let end = communication_point + step;
        if !((step > 0.0) & (communication_point * 0.0 + end * 0.0 == 0.0)) {
            return Err(bad_step_values(communication_point, step));
        }
        let time = self.model.time();
        // Both finite here: the larger magnitude by one comparison (f64::max handles NaN too).
        let (time_size, point_size) = (time.abs(), communication_point.abs());
        let tolerance = 1e-9 * if time_size > point_size { time_size } else { point_size } + 1e-6 * step;
        if (communication_point - time).abs() > tolerance {
            return Err(time_mismatch(communication_point, time));
        }
        self.model.do_step(communication_point, step, &self.logger)
    }

    #[inline]
    fn require_settable(&self, var: &Var<M>, value: impl std::fmt::Display) -> Result<(), String> {
        let refused = match var.causality {
            Causality::Input => false,
            Causality::Parameter => {
                var.variability == Variability::Fixed && !matches!(self.state, Instantiated | InitializationMode)
            }
            Causality::Output | Causality::CalculatedParameter => true,
        };
        if refused {
            return Err(not_settable(var, value));
        }
        Ok(())
    }

    /// Runs a multi-value fmi2SetXxx: if any value is refused, none of the call is kept. Used
    /// where [`Self::set_checked`] does not fit; it always saves the settable values.
    pub fn all_or_nothing(&mut self, body: impl FnOnce(&mut Self) -> CallResult) -> CallResult {
        let saved = self.model.save_settable();
        let result = body(self);
        if result.is_err() {
            self.model.restore_settable(saved);
        }
        result
    }

    /// Runs a multi-value fmi2SetXxx as if value by value: the first value refused (in order) is
    /// reported, and none of the call is kept. `check` is the kit's check of one value: it changes
    /// nothing and does not depend on the model, so all of them run first; `apply` is the model's
    /// set. The settable values are saved only if the model may refuse one of the values
    /// ([`FmuModel::may_refuse`]); otherwise nothing is applied unless every value passed.
    #[inline]
    fn set_checked<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Self, u32, T) -> Result<&'static Var<M>, String>,
        mut apply: impl FnMut(&mut M, &Var<M>, T) -> Result<(), String>,
    ) -> CallResult {
        let (mut checked, mut refusal, mut fallible) = (0, None, false);
        for (&vr, &value) in vrs.iter().zip(values) {
            match check(self, vr, value) {
                Ok(var) => fallible |= M::may_refuse(var),
                Err(e) => {
                    refusal = Some(e);
                    break;
                }
            }
            checked += 1;
        }
        let table = M::table();
        let mut checked_values = vrs[..checked].iter().zip(values).map(|(&vr, &value)| (&table[vr as usize], value));
        if !fallible {
            if let Some(e) = refusal {
                return Err(e);
            }
            checked_values.try_for_each(|(var, value)| apply(&mut self.model, var, value))?;
            return Ok(fmi2Status_fmi2OK);
        }
        let saved = self.model.save_settable();
        let result = checked_values
            .try_for_each(|(var, value)| apply(&mut self.model, var, value))
            .and(refusal.map_or(Ok(()), Err));
        if result.is_err() {
            self.model.restore_settable(saved);
        }
        result.map(|()| fmi2Status_fmi2OK)
    }

    #[inline]
    fn check_real(&self, vr: u32, value: f64) -> Result<&'static Var<M>, String> {
        let var = Self::typed(vr, FmiType::Real)?;
        self.require_settable(var, value)?;
        if !value.is_finite() {
            return Err(not_finite(var, value));
        }
        Ok(var)
    }

    /// fmi2SetReal. The step's call (finite values of inputs the model never refuses) needs only
    /// those two checks; any other goes through [`Self::set_checked`].
    #[inline]
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        if self.set_slotted_inputs(vrs, values) {
            return Ok(fmi2Status_fmi2OK);
        }
        self.set_reals_in_general(vrs, values)
    }

    /// fmi2SetReal's shortest path: if every reference is an input with a slot and every value
    /// is finite (and there are at most [`SHORT_SET`] of them), sets them and returns true;
    /// otherwise changes nothing and returns false.
    #[inline(always)]
    fn set_slotted_inputs(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        if vrs.len() > SHORT_SET {
            return false;
        }
        // The slots found by the check, so that the sets look nothing up again.
        let mut slots = [0; SHORT_SET];
        for ((&vr, value), slot) in vrs.iter().zip(values).zip(&mut slots) {
            match self.real_access.get(vr as usize) {
                Some(&RealAccess::SlottedInput(found)) if value.is_finite() => *slot = found,
                _ => return false,
            }
        }
        for (&slot, &value) in slots.iter().zip(values) {
            self.model.set_input_slot(slot, value);
        }
        true
    }

    #[inline(never)]
    fn set_reals_in_general(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let access = &self.real_access;
        let free = |(&vr, value): (&u32, &f64)| {
            matches!(access.get(vr as usize), Some(RealAccess::FreeInput | RealAccess::SlottedInput(_)))
                && value.is_finite()
        };
        if vrs.iter().zip(values).all(free) {
            let table = M::table();
            for (&vr, &value) in vrs.iter().zip(values) {
                M::set_real(&mut self.model, &table[vr as usize], value)?;
            }
            return Ok(fmi2Status_fmi2OK);
        }
        self.set_checked(vrs, values, Self::check_real, M::set_real)
    }

    pub fn set_real_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String> {
        let var = Self::variable(vr)?;
        if var.causality != Causality::Input || !matches!(var.kind, Kind::Real { .. }) {
            return Err(format!("{} is not a Real input: no input derivative can be set", var.name));
        }
        if !M::INFO.can_interpolate_inputs {
            return Err(format!("{}: input derivatives are not supported (canInterpolateInputs is false)", var.name));
        }
        if order != 1 {
            return Err(format!("{}: derivative order {order} is not supported (only 1)", var.name));
        }
        if !value.is_finite() {
            return Err(format!("derivative of {} = {value} is not finite; it was not set", var.name));
        }
        self.model.set_real_input_derivative(var, value)
    }

    fn check_integer(&self, vr: u32, value: i32) -> Result<&'static Var<M>, String> {
        let var = Self::variable(vr)?;
        let Kind::Integer { min, max, .. } = var.kind else { return Err(var.not_of_type("Integer")) };
        self.require_settable(var, value)?;
        if !(min..=max).contains(&value) {
            return Err(format!("{} = {value} is out of range: it must be from {min} to {max}", var.name));
        }
        Ok(var)
    }

    /// fmi2SetInteger.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_checked(vrs, values, Self::check_integer, M::set_integer)
    }

    fn check_boolean(&self, vr: u32, value: bool) -> Result<&'static Var<M>, String> {
        let var = Self::typed(vr, FmiType::Boolean)?;
        self.require_settable(var, value)?;
        Ok(var)
    }

    /// fmi2SetBoolean, with the values as the importer passed them (nonzero is true).
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_checked(
            vrs,
            values,
            |instance, vr, v| instance.check_boolean(vr, v != 0),
            |model, var, v| model.set_boolean(var, v != 0),
        )
    }

    /// The String variable of `vr` (its value is read only once the type is right).
    pub fn string_variable(vr: u32) -> Result<&'static Var<M>, String> {
        Self::typed(vr, FmiType::String)
    }

    pub fn set_string(&mut self, var: &Var<M>, value: &str) -> Result<(), String> {
        self.require_settable(var, value)?;
        self.model.set_string(var, value)
    }

    /// Reads Real values: every reference is checked before the model computes any.
    #[inline]
    pub fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        if self.model.get_reals_fast(vrs, values) {
            return Ok(());
        }
        self.get_reals_checked(vrs, values)
    }

    #[inline(never)]
    fn get_reals_checked(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        for &vr in vrs {
            if self.real_access.get(vr as usize).is_none_or(|&access| access == RealAccess::NotReal) {
                Self::typed(vr, FmiType::Real)?;
            }
        }
        self.model.get_reals(vrs, values)
    }

    pub fn get_integer(&self, vr: u32) -> Result<i32, String> {
        let var = Self::variable(vr)?;
        let value = matches!(var.kind, Kind::Integer { .. }).then(|| self.model.get_integer(var)).flatten();
        value.ok_or_else(|| var.not_of_type("Integer"))
    }

    pub fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        let var = Self::variable(vr)?;
        let value = matches!(var.kind, Kind::Boolean { .. }).then(|| self.model.get_boolean(var)).flatten();
        value.ok_or_else(|| var.not_of_type("Boolean"))
    }

    pub fn get_string(&self, vr: u32) -> Result<String, String> {
        let var = Self::variable(vr)?;
        let value = matches!(var.kind, Kind::String { .. }).then(|| self.model.get_string(var)).flatten();
        value.ok_or_else(|| var.not_of_type("String"))
    }
}

// The messages of refusals, out of the hot paths.

#[cold]
fn unknown(vr: u32) -> String {
    format!("unknown value reference {vr}")
}

#[cold]
fn not_of_type<B>(var: &Variable<B>, wanted: FmiType) -> String {
    var.not_of_type(wanted.name())
}

#[cold]
fn not_settable<B>(var: &Variable<B>, value: impl std::fmt::Display) -> String {
    if var.causality == Causality::Parameter {
        format!(
            "{} is a fixed parameter and cannot be set after initialization (the value {value} was not set)",
            var.name
        )
    } else {
        format!("{} is an {} and cannot be set (the value {value} was not set)", var.name, var.causality.as_str())
    }
}

#[cold]
fn not_finite<B>(var: &Variable<B>, value: f64) -> String {
    format!("{} = {value} is not finite; the value was not set", var.name)
}

/// The message of a refused step, as the checks would give it one by one.
#[cold]
fn bad_step_values(communication_point: f64, step: f64) -> String {
    if !(step > 0.0 && step < f64::INFINITY) { bad_step(step) } else { bad_step_end(communication_point, step) }
}

#[cold]
fn bad_step(step: f64) -> String {
    format!("communicationStepSize = {step} must be finite and > 0")
}

#[cold]
fn bad_step_end(communication_point: f64, step: f64) -> String {
    format!("currentCommunicationPoint + communicationStepSize = {communication_point} + {step} is not finite")
}

#[cold]
fn time_mismatch(communication_point: f64, time: f64) -> String {
    format!(
        "currentCommunicationPoint = {communication_point} does not match the FMU time {time} (a gap or overlap in time)"
    )
}
