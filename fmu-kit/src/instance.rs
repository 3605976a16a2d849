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
}

type Var<M> = Variable<<M as FmuModel>::Binding>;

impl<M: FmuModel> Instance<M> {
    pub fn new(logger: Logger, guid: String, model: M) -> Self {
        Self { logger, state: Instantiated, model, guid }
    }

    fn variable(vr: u32) -> Result<&'static Var<M>, String> {
        M::table().get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))
    }

    /// The variable of `vr`, refused unless of type `wanted`.
    fn typed(vr: u32, wanted: FmiType) -> Result<&'static Var<M>, String> {
        let var = Self::variable(vr)?;
        if var.kind.fmi_type() != wanted {
            return Err(var.not_of_type(wanted.name()));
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

    pub fn do_step(&mut self, communication_point: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize = {step} must be finite and > 0"));
        }
        if !(communication_point + step).is_finite() {
            return Err(format!(
                "currentCommunicationPoint + communicationStepSize = {communication_point} + {step} is not finite"
            ));
        }
        let time = self.model.time();
        let tolerance = 1e-9 * time.abs().max(communication_point.abs()) + 1e-6 * step;
        if !communication_point.is_finite() || (communication_point - time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {communication_point} does not match the FMU time {time} (a gap or overlap in time)"
            ));
        }
        self.model.do_step(communication_point, step, &self.logger)
    }

    fn require_settable(&self, var: &Var<M>, value: &dyn std::fmt::Display) -> Result<(), String> {
        let initializing = matches!(self.state, Instantiated | InitializationMode);
        match var.causality {
            Causality::Parameter if var.variability == Variability::Fixed && !initializing => Err(format!(
                "{} is a fixed parameter and cannot be set after initialization (the value {value} was not set)",
                var.name
            )),
            Causality::Output | Causality::CalculatedParameter => Err(format!(
                "{} is an {} and cannot be set (the value {value} was not set)",
                var.name,
                var.causality.as_str()
            )),
            _ => Ok(()),
        }
    }

    /// Runs a multi-value fmi2SetXxx: if any value is refused, none of the call is kept.
    pub fn all_or_nothing(&mut self, body: impl FnOnce(&mut Self) -> CallResult) -> CallResult {
        let saved = self.model.save_settable();
        let result = body(self);
        if result.is_err() {
            self.model.restore_settable(saved);
        }
        result
    }

    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let var = Self::typed(vr, FmiType::Real)?;
        self.require_settable(var, &value)?;
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite; the value was not set", var.name));
        }
        self.model.set_real(var, value)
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

    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        let var = Self::variable(vr)?;
        let Kind::Integer { min, max, .. } = var.kind else { return Err(var.not_of_type("Integer")) };
        self.require_settable(var, &value)?;
        if !(min..=max).contains(&value) {
            return Err(format!("{} = {value} is out of range: it must be from {min} to {max}", var.name));
        }
        self.model.set_integer(var, value)
    }

    pub fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        let var = Self::typed(vr, FmiType::Boolean)?;
        self.require_settable(var, &value)?;
        self.model.set_boolean(var, value)
    }

    /// The String variable of `vr` (its value is read only once the type is right).
    pub fn string_variable(vr: u32) -> Result<&'static Var<M>, String> {
        Self::typed(vr, FmiType::String)
    }

    pub fn set_string(&mut self, var: &Var<M>, value: &str) -> Result<(), String> {
        self.require_settable(var, &value)?;
        self.model.set_string(var, value)
    }

    /// Reads Real values: every reference is checked before the model computes any.
    pub fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        // No allocation: this is on every step's path.
        for &vr in vrs {
            Self::typed(vr, FmiType::Real)?;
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
