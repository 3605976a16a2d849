//! One FMU instance: the FMI state machine, parameters and inputs, and the get/set dispatch from
//! the variable table. Safe Rust; the C boundary is in `exports`.

use super::logger::Logger;
use super::resources::Defaults;
use crate::physics::{
    Damping, DynamicState, Inputs, Parameter, ParameterError, PropagatorKind, RefTire, TireError, TireParameters, modal,
};
use crate::variables::{
    Binding, Causality, Kind, PROFILE_POINTS, PROPAGATOR_EXACT, PROPAGATOR_PERTURBATION, Variable, variables,
};
use fmi_sys::fmi2::{fmi2Status, fmi2Status_fmi2OK, fmi2Status_fmi2Warning};
use std::f64::consts::TAU;
use std::sync::OnceLock;

/// The FMI 2.0 co-simulation states (Sec. 4.2.4 of the standard).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    /// Slave initialized, between steps (stepComplete).
    StepComplete,
    Terminated,
    /// After an internal failure (a caught panic): only reset, free and get are allowed.
    Error,
}

/// Which states allow a call.
#[derive(Clone, Copy, Debug)]
pub struct Allowed(pub &'static [FmiState]);

use FmiState::*;

// The masks follow the co-simulation state table of the FMI 2.0 standard (Sec. 4.2.4), without
// the states this FMU never enters (stepInProgress, stepFailed, stepCanceled: fmi2DoStep is
// synchronous and never returns fmi2Discard).
pub const ANY: Allowed = Allowed(&[Instantiated, InitializationMode, StepComplete, Terminated, Error]);
pub const BEFORE_INIT: Allowed = Allowed(&[Instantiated]);
pub const IN_INIT: Allowed = Allowed(&[InitializationMode]);
pub const STEPPING: Allowed = Allowed(&[StepComplete]);
pub const GETTABLE: Allowed = Allowed(&[InitializationMode, StepComplete, Terminated, Error]);
pub const SETTABLE: Allowed = Allowed(&[Instantiated, InitializationMode, StepComplete]);
/// fmi2GetStatus and its typed variants: only between steps and after termination.
pub const STATUS: Allowed = Allowed(&[StepComplete, Terminated]);

impl Allowed {
    pub fn contains(self, state: FmiState) -> bool {
        self.0.contains(&state)
    }
}

/// The variable table, built once per process (immutable).
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(variables)
}

/// Result of an FMI call body: a status (OK or Warning) or an error message to log.
pub type CallResult = Result<fmi2Status, String>;

/// Everything a snapshot of the instance holds besides the logger.
#[derive(Clone, Debug)]
pub struct Model {
    pub state: FmiState,
    pub params: TireParameters,
    pub propagator: PropagatorKind,
    pub init_equilibrium: bool,
    pub inputs: Inputs,
    pub input_rates: Inputs,
    pub start_time: f64,
    pub tire: Option<RefTire>,
    pub warned_supercritical: bool,
}

impl Model {
    pub fn new() -> Self {
        Self::with_parameters(TireParameters::default())
    }

    /// A model just after fmi2Instantiate, with `params` as its parameters (those of the FMU's
    /// parameter file, see [`super::resources`]).
    pub fn with_parameters(params: TireParameters) -> Self {
        Self {
            state: Instantiated,
            params,
            propagator: PropagatorKind::Perturbation,
            init_equilibrium: false,
            inputs: Inputs::paper_case(),
            input_rates: Inputs::default(),
            start_time: 0.0,
            tire: None,
            warned_supercritical: false,
        }
    }
}

impl Default for Model {
    fn default() -> Self {
        Self::new()
    }
}

pub struct Instance {
    pub logger: Logger,
    pub model: Model,
    /// What fmi2Instantiate gave this instance: its parameters (fmi2Reset returns to them) and GUID.
    pub defaults: Defaults,
}

fn variable(vr: u32) -> Result<&'static Variable, String> {
    table().get(vr as usize).ok_or_else(|| format!("unknown value reference {vr}"))
}

/// The FMU variable that carries a physics parameter.
fn variable_name(parameter: Parameter) -> &'static str {
    let binding = match parameter {
        Parameter::Radius => Binding::Radius,
        Parameter::Width => Binding::Width,
        Parameter::Thickness => Binding::Thickness,
        Parameter::Area => Binding::Area,
        Parameter::Density => Binding::Density,
        Parameter::BendingStiffness => Binding::BendingStiffness,
        Parameter::Pressure => Binding::Pressure,
        Parameter::RadialStiffness => Binding::RadialStiffness,
        Parameter::TangentialStiffness => Binding::TangentialStiffness,
        Parameter::DampingRatio | Parameter::RadialDamping | Parameter::TangentialDamping => Binding::DampingRatio,
        Parameter::Modes => Binding::Modes,
        Parameter::ContactAngle => Binding::ContactAngle,
    };
    table().iter().find(|v| v.binding == binding).map_or("?", |v| v.name.as_str())
}

/// "ring.r = -1 is out of range: it must be finite and > 0; the value was not set".
fn parameter_message(e: &ParameterError) -> String {
    format!(
        "{} = {} is out of range: it must be {}; the value was not set",
        variable_name(e.parameter),
        e.value,
        e.allowed
    )
}

const OVERFLOW: &str = "the value is too large to represent (an extreme parameter or input, or, above the critical \
     speed with damping, a response that grows without bound); restore an earlier FMU state or reset";

/// The first scalar output of the tire that is not finite, if any.
fn non_finite_output(tire: &RefTire) -> Option<(&'static str, f64)> {
    let a = tire.axle_load();
    let c = tire.contact_deformation();
    [
        ("axle.Fx", a.fx),
        ("axle.Fz", a.fz),
        ("axle.My", a.my),
        ("contact.w", c.w),
        ("contact.v", c.v),
        ("contact.dw", c.dw),
    ]
    .into_iter()
    .find(|(_, v)| !v.is_finite())
}

/// Puts a tire back as it was before a refused step: time, inputs, and the modal state where the
/// step changed it (`saved`). The core keeps its models consistent with the state itself.
fn undo_step(tire: &mut RefTire, (time, inputs, rates): (f64, Inputs, Inputs), saved: Option<&DynamicState>) {
    tire.set_time(time);
    // All three were accepted by this tire before, so they are accepted again.
    let _ = tire.set_inputs(inputs);
    let _ = tire.set_input_rates(rates);
    if let Some(state) = saved {
        let _ = tire.set_dynamic_state(state);
    }
}

/// The field of `inputs` (or of their rates) that an input variable is bound to.
fn input_field(inputs: &mut Inputs, binding: Binding) -> Option<&mut f64> {
    match binding {
        Binding::Omega => Some(&mut inputs.omega),
        Binding::ContactFz => Some(&mut inputs.contact_fz),
        Binding::ContactFx => Some(&mut inputs.contact_fx),
        Binding::HubAx => Some(&mut inputs.hub_ax),
        Binding::HubAz => Some(&mut inputs.hub_az),
        _ => None,
    }
}

fn propagator_code(kind: PropagatorKind) -> i32 {
    match kind {
        PropagatorKind::Perturbation => PROPAGATOR_PERTURBATION,
        PropagatorKind::Exact => PROPAGATOR_EXACT,
    }
}

impl Instance {
    pub fn new(logger: Logger, defaults: Defaults) -> Self {
        Self { logger, model: Model::with_parameters(defaults.parameters), defaults }
    }

    pub fn state(&self) -> FmiState {
        self.model.state
    }

    /// A tire built from the current parameters and inputs, started at rest or at equilibrium.
    fn build_tire(&self) -> Result<RefTire, String> {
        let m = &self.model;
        let mut tire = RefTire::new(m.params, m.propagator).map_err(|e| match e {
            TireError::Parameter(p) => parameter_message(&p),
            other => other.to_string(),
        })?;
        tire.set_inputs(m.inputs).map_err(|e| e.to_string())?;
        tire.set_input_rates(m.input_rates).map_err(|e| e.to_string())?;
        tire.set_time(m.start_time);
        if m.init_equilibrium {
            tire.set_at_equilibrium().map_err(|e| format!("init.equilibrium = true: {e}"))?;
        }
        Ok(tire)
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return Err(format!("stopTime = {stop} must be finite and >= startTime = {start_time}"));
        }
        self.model.start_time = start_time;
        Ok(fmi2Status_fmi2OK)
    }

    pub fn enter_initialization(&mut self) -> CallResult {
        self.model.state = InitializationMode;
        Ok(fmi2Status_fmi2OK)
    }

    pub fn exit_initialization(&mut self) -> CallResult {
        let tire = self.build_tire()?;
        self.model.tire = Some(tire);
        self.model.state = StepComplete;
        self.logger.log(fmi2Status_fmi2OK, "initialized");
        Ok(self.warn_if_supercritical())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.model.state = Terminated;
        Ok(fmi2Status_fmi2OK)
    }

    pub fn reset(&mut self) -> CallResult {
        self.model = Model::with_parameters(self.defaults.parameters);
        self.logger.log(fmi2Status_fmi2OK, "reset to the state after fmi2Instantiate");
        Ok(fmi2Status_fmi2OK)
    }

    fn warn_if_supercritical(&mut self) -> fmi2Status {
        let Some(tire) = &self.model.tire else { return fmi2Status_fmi2OK };
        if self.model.warned_supercritical || !tire.is_supercritical() {
            return fmi2Status_fmi2OK;
        }
        self.model.warned_supercritical = true;
        let critical = tire.critical_speed().unwrap_or(f64::INFINITY);
        let damped = match self.model.params.damping {
            Damping::ModalRatio(z) => z > 0.0,
            Damping::Distributed { radial, tangential } => radial + tangential > 0.0,
        };
        let consequence = if damped {
            "with damping the n = 1 response grows exponentially (Sec. 6.2); results are not physical"
        } else {
            "the undamped ring stays bounded, but any damping would make it grow"
        };
        self.logger.log(
            fmi2Status_fmi2Warning,
            &format!(
                "omega = {} rad/s exceeds omega_critical = {critical} rad/s: {consequence}",
                self.model.inputs.omega
            ),
        );
        fmi2Status_fmi2Warning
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
        let Some(tire) = self.model.tire.as_mut() else {
            return Err("the model is not initialized".into());
        };
        let time = tire.time();
        let tolerance = 1e-9 * time.abs().max(communication_point.abs()) + 1e-6 * step;
        if !communication_point.is_finite() || (communication_point - time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {communication_point} does not match the FMU time {time} (a gap or overlap in time)"
            ));
        }
        // Above the critical speed with damping the response grows until the outputs overflow,
        // before the state does: such a step is refused and undone, so the state is kept.
        let saved = self.model.warned_supercritical.then(|| tire.dynamic_state());
        let before = (tire.time(), *tire.inputs(), *tire.input_rates());
        tire.set_inputs(self.model.inputs).map_err(|e| e.to_string())?;
        tire.set_input_rates(self.model.input_rates).map_err(|e| e.to_string())?;
        tire.set_time(communication_point);
        let outcome = match tire.step(step) {
            Err(e) => Err(format!("at t = {communication_point}: {e}")),
            Ok(()) => match saved.as_ref().and_then(|_| non_finite_output(tire)) {
                Some((name, value)) => {
                    Err(format!("at t = {communication_point}: {name} = {value}: {OVERFLOW}; the step was not taken"))
                }
                None => Ok(()),
            },
        };
        if let Err(message) = outcome {
            undo_step(tire, before, saved.as_ref());
            return Err(message);
        }
        // The inputs ramped over the step; their rates apply to one step only.
        self.model.inputs = *tire.inputs();
        self.model.input_rates = Inputs::default();
        Ok(self.warn_if_supercritical())
    }

    fn require_settable(&self, var: &Variable, value: &dyn std::fmt::Display) -> Result<(), String> {
        match var.causality {
            Causality::Parameter if !matches!(self.model.state, Instantiated | InitializationMode) => Err(format!(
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
        let m = &self.model;
        let saved = (m.params, m.propagator, m.init_equilibrium, m.inputs, m.input_rates);
        let result = body(self);
        if result.is_err() {
            let m = &mut self.model;
            (m.params, m.propagator, m.init_equilibrium, m.inputs, m.input_rates) = saved;
        }
        result
    }

    fn wrong_type(var: &Variable, wanted: &str) -> String {
        format!("{} (value reference {}) is not of type {wanted}", var.name, var.value_reference)
    }

    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let var = variable(vr)?;
        if !matches!(var.kind, Kind::Real { .. }) {
            return Err(Self::wrong_type(var, "Real"));
        }
        self.require_settable(var, &value)?;
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite; the value was not set", var.name));
        }
        let mut params = self.model.params;
        let mut inputs = self.model.inputs;
        match var.binding {
            Binding::Radius => params.radius = value,
            Binding::Width => params.width = value,
            Binding::Thickness => params.thickness = value,
            Binding::Area => params.area = value,
            Binding::Density => params.density = value,
            Binding::BendingStiffness => params.bending_stiffness = value,
            Binding::Pressure => params.pressure = value,
            Binding::RadialStiffness => params.radial_stiffness = value,
            Binding::TangentialStiffness => params.tangential_stiffness = value,
            Binding::DampingRatio => params.damping = Damping::ModalRatio(value),
            Binding::ContactAngle => params.contact_angle = value,
            binding => match input_field(&mut inputs, binding) {
                Some(field) => *field = value,
                None => return Err(format!("{} cannot be set", var.name)),
            },
        }
        if let Err(e) = params.validate() {
            return Err(parameter_message(&e));
        }
        self.model.params = params;
        self.model.inputs = inputs;
        Ok(())
    }

    pub fn set_real_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String> {
        let var = variable(vr)?;
        if var.causality != Causality::Input {
            return Err(format!("{} is not a Real input: no input derivative can be set", var.name));
        }
        if order != 1 {
            return Err(format!("{}: derivative order {order} is not supported (only 1)", var.name));
        }
        if !value.is_finite() {
            return Err(format!("derivative of {} = {value} is not finite; it was not set", var.name));
        }
        // A rate of omega is kept but not applied: Omega is held per step (Omega-dot neglected).
        match input_field(&mut self.model.input_rates, var.binding) {
            Some(field) => *field = value,
            None => return Err(format!("{} is not a Real input", var.name)),
        }
        Ok(())
    }

    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        let var = variable(vr)?;
        let Kind::Integer { min, max, .. } = var.kind else { return Err(Self::wrong_type(var, "Integer")) };
        self.require_settable(var, &value)?;
        if !(min..=max).contains(&value) {
            return Err(format!("{} = {value} is out of range: it must be from {min} to {max}", var.name));
        }
        match var.binding {
            Binding::Modes => self.model.params.modes = value as usize,
            Binding::Propagator => {
                self.model.propagator =
                    if value == PROPAGATOR_EXACT { PropagatorKind::Exact } else { PropagatorKind::Perturbation }
            }
            _ => return Err(Self::wrong_type(var, "Integer")),
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        let var = variable(vr)?;
        if !matches!(var.kind, Kind::Boolean { .. }) {
            return Err(Self::wrong_type(var, "Boolean"));
        }
        self.require_settable(var, &value)?;
        match var.binding {
            Binding::InitEquilibrium => self.model.init_equilibrium = value,
            _ => return Err(Self::wrong_type(var, "Boolean")),
        }
        Ok(())
    }

    /// Reads Real values; outputs before initialization come from a tire built for the purpose.
    pub fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        // Validate first (no allocation: this is on every step's path).
        let mut needs_tire = false;
        for &vr in vrs {
            let var = variable(vr)?;
            if !matches!(var.kind, Kind::Real { .. }) {
                return Err(Self::wrong_type(var, "Real"));
            }
            needs_tire |= var.causality == Causality::Output;
        }
        let built;
        let tire = match (&self.model.tire, needs_tire) {
            (Some(t), _) => Some(t),
            (None, true) => {
                built = self.build_tire()?;
                Some(&built)
            }
            (None, false) => None,
        };
        // Each output group is computed once, and only if asked for.
        let (mut axle_cache, mut contact_cache) = (None, None);
        let mut axle = || *axle_cache.get_or_insert_with(|| tire.map(|t| t.axle_load()).unwrap_or_default());
        let mut contact =
            || *contact_cache.get_or_insert_with(|| tire.map(|t| t.contact_deformation()).unwrap_or_default());
        let (p, i) = (&self.model.params, &self.model.inputs);
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let var = &table()[vr as usize];
            *value = match var.binding {
                Binding::Radius => p.radius,
                Binding::Width => p.width,
                Binding::Thickness => p.thickness,
                Binding::Area => p.area,
                Binding::Density => p.density,
                Binding::BendingStiffness => p.bending_stiffness,
                Binding::Pressure => p.pressure,
                Binding::RadialStiffness => p.radial_stiffness,
                Binding::TangentialStiffness => p.tangential_stiffness,
                Binding::DampingRatio => match p.damping {
                    Damping::ModalRatio(z) => z,
                    Damping::Distributed { .. } => f64::NAN,
                },
                Binding::ContactAngle => p.contact_angle,
                Binding::Omega => i.omega,
                Binding::ContactFz => i.contact_fz,
                Binding::ContactFx => i.contact_fx,
                Binding::HubAx => i.hub_ax,
                Binding::HubAz => i.hub_az,
                Binding::AxleFx => axle().fx,
                Binding::AxleFz => axle().fz,
                Binding::AxleMy => axle().my,
                Binding::ContactW => contact().w,
                Binding::ContactV => contact().v,
                Binding::ContactDw => contact().dw,
                Binding::RingW(k) => tire.map_or(0.0, |t| {
                    t.radial_displacement_at(p.contact_angle + TAU * k as f64 / PROFILE_POINTS as f64)
                }),
                Binding::OmegaCritical => modal::critical_speed(p).unwrap_or(f64::INFINITY),
                _ => return Err(Self::wrong_type(var, "Real")),
            };
            // An overflowed output is refused, never returned (omega_critical is +inf on purpose
            // where no critical speed exists).
            if var.causality == Causality::Output && !value.is_finite() {
                return Err(format!("{} = {}: {OVERFLOW}", var.name, *value));
            }
        }
        Ok(())
    }

    pub fn get_integer(&self, vr: u32) -> Result<i32, String> {
        let var = variable(vr)?;
        match var.binding {
            Binding::Modes => Ok(self.model.params.modes as i32),
            Binding::Propagator => Ok(propagator_code(self.model.propagator)),
            _ => Err(Self::wrong_type(var, "Integer")),
        }
    }

    pub fn get_boolean(&self, vr: u32) -> Result<bool, String> {
        let var = variable(vr)?;
        match var.binding {
            Binding::InitEquilibrium => Ok(self.model.init_equilibrium),
            _ => Err(Self::wrong_type(var, "Boolean")),
        }
    }

    /// fmi2GetString / fmi2SetString: the FMU has no String variables.
    pub fn no_string(vr: u32) -> String {
        match variable(vr) {
            Ok(var) => Self::wrong_type(var, "String"),
            Err(e) => e,
        }
    }
}
