//! The tire as an FMU model: parameters and inputs, the physics core's [`RingTire`], and the
//! get/set dispatch from the variable table. fmu-kit has already checked what the table says
//! (type, causality, state, finiteness, integer range); the checks here are the tire's own.

use super::resources;
use crate::model_description::INFO;
use crate::variables::{Binding, Causality, PROFILE_POINTS, PROPAGATOR_EXACT, PROPAGATOR_PERTURBATION, Variable};
use fmu_kit::{CallResult, FmiState, FmuModel, Logger, ModelInfo, OK, WARNING};
use ref_ring::{
    Access, Damping, Input, Inputs, ParameterError, PropagatorKind, Range, RingTire, StepInputs, TireError,
    TireParameters, modal,
};
use std::f64::consts::TAU;
use std::sync::OnceLock;

/// The variable table, built once per process (immutable).
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(crate::variables::variables)
}

/// Per value reference, the index of its output in [`RingTire::scalar_outputs`] (`u8::MAX` if
/// it is none of them): one byte to read on fmi2GetReal's path instead of the table row.
fn scalar_output_slots() -> &'static [u8] {
    static SLOTS: OnceLock<Vec<u8>> = OnceLock::new();
    SLOTS.get_or_init(|| {
        let slot = |var: &Variable| match var.binding {
            Binding::Scalar(output) => output as u8,
            _ => u8::MAX,
        };
        table().iter().map(slot).collect()
    })
}

/// fmi2GetReal's call of every step: if every reference is a scalar output and every output is
/// finite, writes them and returns true; otherwise returns false (having written some values),
/// and [`TireModel::reals`] reads the call again (and names what it refuses).
#[inline]
fn scalar_reals(tire: &RingTire, vrs: &[u32], values: &mut [f64]) -> bool {
    let (outputs, slots) = (tire.scalar_outputs(), scalar_output_slots());
    // The core knows whether its outputs are finite: one flag, where a test of the values would
    // wait for the step's last results (a chain of 3 cycles per value).
    if !tire.scalar_outputs_finite() {
        return false;
    }
    // Each value read alone from the core: the step has just stored them, not all in the same
    // pieces, and a copy's wider load over two of them waits for both stores to retire (a
    // store-to-load forward that fails: some 5 ns a call).
    for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
        match slots.get(vr as usize).and_then(|&slot| outputs.get(slot as usize)) {
            Some(&x) => *value = x,
            None => return false,
        }
    }
    true
}

/// One instance's tire: what an FMU state holds.
#[derive(Clone, Debug)]
pub struct TireModel {
    /// The parameters fmi2Instantiate gave (those of the FMU's parameter file, see
    /// [`resources`]); fmi2Reset returns to them.
    pub(super) defaults: TireParameters,
    pub(super) params: TireParameters,
    pub(super) propagator: PropagatorKind,
    pub(super) init_equilibrium: bool,
    pub(super) start_time: f64,
    pub(super) core: Core,
    pub(super) warned_supercritical: bool,
}

/// The physics core, which holds the inputs, their rates and gravity (one copy of them).
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant, reason = "the tire is the running case: no indirection on the step path")]
pub enum Core {
    /// Before fmi2ExitInitializationMode: the inputs the tire will be built with.
    Pending(StepInputs),
    Running(RingTire),
}

/// What fmi2SetXxx changes, saved so that a refused call keeps none of it.
pub type Settable = (TireParameters, PropagatorKind, bool, StepInputs);

impl TireModel {
    /// A model just after fmi2Instantiate, with `params` as its parameters.
    pub fn with_parameters(params: TireParameters) -> Self {
        Self {
            defaults: params,
            params,
            propagator: PropagatorKind::Perturbation,
            init_equilibrium: false,
            start_time: 0.0,
            core: Core::Pending(StepInputs::new(Inputs::paper_case()).expect("finite")),
            warned_supercritical: false,
        }
    }

    /// The tire, once initialized.
    pub(super) fn tire(&self) -> Option<&RingTire> {
        match &self.core {
            Core::Running(tire) => Some(tire),
            Core::Pending(_) => None,
        }
    }

    /// The inputs, their rates and gravity, wherever the core holds them.
    pub(super) fn step_inputs(&self) -> &StepInputs {
        match &self.core {
            Core::Running(tire) => tire.step_inputs(),
            Core::Pending(inputs) => inputs,
        }
    }

    #[inline]
    fn step_inputs_mut(&mut self) -> &mut StepInputs {
        match &mut self.core {
            Core::Running(tire) => tire.step_inputs_mut(),
            Core::Pending(inputs) => inputs,
        }
    }

    /// A tire built from the current parameters and inputs, started at rest or at equilibrium.
    fn build_tire(&self) -> Result<RingTire, String> {
        self.params.check_static_stiffness().map_err(|e| e.to_string())?;
        let mut tire = RingTire::new(self.params, self.propagator).map_err(|e| core_message(&e))?;
        *tire.step_inputs_mut() = *self.step_inputs();
        tire.set_time(self.start_time);
        if self.init_equilibrium {
            tire.set_at_equilibrium().map_err(|e| format!("init.equilibrium = true: {}", core_message(&e)))?;
        } else {
            // The tire runs on what it feels: refuse inputs that cannot be stepped from.
            tire.check_inputs().map_err(|e| core_message(&e))?;
        }
        Ok(tire)
    }

    /// fmi2SetReal of a parameter or of gravity.
    fn set_real_parameter(&mut self, var: &Variable, value: f64) -> Result<(), String> {
        match var.binding {
            Binding::Parameter(p) if matches!(p.spec().access, Access::Real { .. }) => self.set_parameter(p, value),
            Binding::Gravity if !Range::NonNegative.allows(value) => Err(format!(
                "{} = {value} is out of range: it must be {}; the value was not set",
                var.name,
                Range::NonNegative
            )),
            Binding::Gravity => self.step_inputs_mut().set_gravity(value).map_err(|e| core_message(&e)),
            _ => Err(format!("{} cannot be set", var.name)),
        }
    }

    /// Sets a tire parameter, checked as a whole parameter set.
    fn set_parameter(&mut self, parameter: ref_ring::Parameter, value: f64) -> Result<(), String> {
        let mut params = self.params;
        parameter.spec().set(&mut params, value);
        params.validate().map_err(|e| parameter_message(&e))?;
        self.params = params;
        Ok(())
    }

    /// fmi2GetReal before fmi2ExitInitializationMode: outputs come from a tire built for the
    /// purpose.
    #[inline(never)]
    fn reals_before_initialization(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let table = table();
        if vrs.iter().any(|&vr| table[vr as usize].causality == Causality::Output) {
            self.reals(Some(&self.build_tire()?), vrs, values)
        } else {
            self.reals(None, vrs, values)
        }
    }

    /// fmi2GetReal of known Real variables, from `tire` (`None`: no output is read).
    #[inline(never)]
    fn reals(&self, tire: Option<&RingTire>, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let (table, slots) = (table(), scalar_output_slots());
        // The core keeps the scalar outputs of its state (Binding::Scalar).
        let scalars = tire.map_or([0.0; 6], |tire| *tire.scalar_outputs());
        // Every ring.w of the call, in one pass over the modes on the first one read.
        let mut profile: Option<[f64; PROFILE_POINTS]> = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            // The outputs of every step by their slot, the rest out of line.
            if let Some(&scalar) = scalars.get(slots[vr as usize] as usize) {
                *value = scalar;
                if !scalar.is_finite() {
                    return Err(overflowed(&table[vr as usize], scalar));
                }
                continue;
            }
            let var = &table[vr as usize];
            *value = match var.binding {
                Binding::RingW(k) => profile.get_or_insert_with(|| self.ring_profile(tire, vrs))[k],
                _ => self.other_real(var)?,
            };
            // An overflowed output is refused, never returned (omega_critical is +inf on purpose
            // where no critical speed exists).
            if !value.is_finite() && var.causality == Causality::Output {
                return Err(overflowed(var, *value));
            }
        }
        Ok(())
    }

    /// ring.w[k + 1] (at contact.phi + 2 pi k / 72) for every ring.w in `vrs`, computed together
    /// (`RingTire::radial_profile`, eight angles interleaved); 0 without a tire.
    #[inline(never)]
    fn ring_profile(&self, tire: Option<&RingTire>, vrs: &[u32]) -> [f64; PROFILE_POINTS] {
        let mut profile = [0.0; PROFILE_POINTS];
        let Some(tire) = tire else { return profile };
        let mut wanted = [false; PROFILE_POINTS];
        for &vr in vrs {
            if let Binding::RingW(k) = table()[vr as usize].binding {
                wanted[k] = true;
            }
        }
        let (mut angles, mut points) = ([0.0; PROFILE_POINTS], [0; PROFILE_POINTS]);
        let mut count = 0;
        for k in (0..PROFILE_POINTS).filter(|&k| wanted[k]) {
            (angles[count], points[count]) = (self.params.contact_angle + TAU * k as f64 / PROFILE_POINTS as f64, k);
            count += 1;
        }
        let mut w = [0.0; PROFILE_POINTS];
        tire.radial_profile(&angles[..count], &mut w[..count]);
        for (&k, &w) in points[..count].iter().zip(&w) {
            profile[k] = w;
        }
        profile
    }

    /// A Real value other than the axle and contact outputs and ring.w (which [`Self::reals`]
    /// reads).
    #[inline(never)]
    fn other_real(&self, var: &Variable) -> Result<f64, String> {
        let (p, i) = (&self.params, self.step_inputs().inputs());
        Ok(match var.binding {
            // NaN where the parameter does not apply (zeta under distributed damping).
            Binding::Parameter(q) if matches!(q.spec().access, Access::Real { .. }) => {
                q.spec().get(p).unwrap_or(f64::NAN)
            }
            Binding::Gravity => self.step_inputs().gravity(),
            Binding::Input(input) => i.get(input),
            Binding::OmegaCritical => modal::critical_speed(p).unwrap_or(f64::INFINITY),
            _ => return Err(var.not_of_type("Real")),
        })
    }

    /// Warns once when the tire runs above its critical speed; on every step's path.
    #[inline]
    fn warn_if_supercritical(&mut self, log: &Logger) -> fmi_sys::fmi2::fmi2Status {
        if self.warned_supercritical {
            return OK;
        }
        match &self.core {
            Core::Running(tire) if tire.is_supercritical() => self.warn_supercritical(log),
            _ => OK,
        }
    }

    #[cold]
    fn warn_supercritical(&mut self, log: &Logger) -> fmi_sys::fmi2::fmi2Status {
        let Core::Running(tire) = &self.core else { return OK };
        self.warned_supercritical = true;
        let critical = tire.critical_speed().unwrap_or(f64::INFINITY);
        let damped = match self.params.damping {
            Damping::ModalRatio(z) => z > 0.0,
            Damping::Distributed { radial, tangential } => radial + tangential > 0.0,
        };
        let consequence = if damped {
            "with damping the n = 1 response grows exponentially (Sec. 6.2); results are not physical"
        } else {
            "the undamped ring stays bounded, but any damping would make it grow"
        };
        let omega = tire.inputs().omega;
        log.log(WARNING, &format!("omega = {omega} rad/s exceeds omega_critical = {critical} rad/s: {consequence}"));
        WARNING
    }
}

/// "ring.r = -1 is out of range: it must be finite and > 0; the value was not set".
fn parameter_message(e: &ParameterError) -> String {
    format!(
        "{} = {} is out of range: it must be {}; the value was not set",
        e.parameter.spec().name,
        e.value,
        e.allowed
    )
}

/// The refusal of an output that overflowed (never returned).
#[cold]
fn overflowed(var: &Variable, value: f64) -> String {
    format!("{} = {value}: {OVERFLOW}", var.name)
}

const OVERFLOW: &str = "the value is too large to represent (an extreme parameter or input, or, above the critical \
     speed with damping, a response that grows without bound); restore an earlier FMU state or reset";

/// The message of a refusal by the core.
#[cold]
fn core_message(e: &TireError) -> String {
    match e {
        TireError::Parameter(p) => parameter_message(p),
        TireError::GravityOverflow { hub_az, gravity } => {
            format!("hub.az + gravity = {hub_az} + {gravity}: {OVERFLOW}")
        }
        other => other.to_string(),
    }
}

/// The message of a step the core refused.
#[cold]
fn step_message(communication_point: f64, e: &TireError) -> String {
    format!("at t = {communication_point}: {}", core_message(e))
}

/// The input an input variable is bound to.
#[inline]
fn input_of(binding: Binding) -> Option<Input> {
    match binding {
        Binding::Input(input) => Some(input),
        _ => None,
    }
}

fn propagator_code(kind: PropagatorKind) -> i32 {
    match kind {
        PropagatorKind::Perturbation => PROPAGATOR_PERTURBATION,
        PropagatorKind::FullDamping => PROPAGATOR_EXACT,
    }
}

impl FmuModel for TireModel {
    type Binding = Binding;
    type Settable = Settable;
    type Snapshot = super::snapshot::Payload;

    const INFO: ModelInfo<'static> = INFO;

    fn table() -> &'static [Variable] {
        table()
    }

    fn instantiate(guid: &str, resource_location: Option<&str>, log: &Logger) -> Result<Self, String> {
        let defaults = resources::defaults_for(Some(guid), resource_location)?;
        // Which compiled step kernel the process runs (REF_TIRE_KERNEL, docs/performance.md).
        let selection = ref_ring::kernel_selection();
        let kernel = format!("the {:?} step kernel ({})", selection.variant, selection.reason);
        match &defaults.source {
            None => log.log(
                OK,
                &format!(
                    "instantiated (resourceLocation = {}; no resources are needed); {kernel}",
                    resource_location.unwrap_or("none")
                ),
            ),
            Some((path, tire)) => log.log(
                OK,
                &format!("instantiated with the parameters of the tire \"{tire}\" from {}; {kernel}", path.display()),
            ),
        }
        Ok(Self::with_parameters(defaults.parameters))
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<(), String> {
        self.start_time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> CallResult {
        self.core = Core::Running(self.build_tire()?);
        log.log(OK, "initialized");
        Ok(self.warn_if_supercritical(log))
    }

    #[inline]
    fn do_step(&mut self, communication_point: f64, step: f64, log: &Logger) -> CallResult {
        let Core::Running(tire) = &mut self.core else {
            return Err("the model is not initialized".into());
        };
        // The core checks the step and refuses one that would overflow (above the critical speed
        // with damping the response grows until it does), keeping time, inputs and state.
        if let Err(e) = tire.step_from(communication_point, step) {
            return Err(step_message(communication_point, &e));
        }
        // Input rates apply to one step only.
        tire.step_inputs_mut().clear_input_rates();
        Ok(self.warn_if_supercritical(log))
    }

    fn time(&self) -> f64 {
        self.tire().map_or(self.start_time, RingTire::time)
    }

    fn reset(&mut self) {
        *self = Self::with_parameters(self.defaults);
    }

    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        match &self.core {
            Core::Running(tire) => self.reals(Some(tire), vrs, values),
            Core::Pending(_) => self.reals_before_initialization(vrs, values),
        }
    }

    #[inline]
    fn get_reals_fast(&self, vrs: &[u32], values: &mut [f64]) -> bool {
        matches!(&self.core, Core::Running(tire) if scalar_reals(tire, vrs, values))
    }

    fn get_integer(&self, var: &Variable) -> Option<i32> {
        match var.binding {
            Binding::Parameter(p) => match p.spec().access {
                Access::Integer { get, .. } => Some(get(&self.params) as i32),
                Access::Real { .. } => None,
            },
            Binding::Propagator => Some(propagator_code(self.propagator)),
            _ => None,
        }
    }

    fn get_boolean(&self, var: &Variable) -> Option<bool> {
        (var.binding == Binding::InitEquilibrium).then_some(self.init_equilibrium)
    }

    #[inline]
    fn set_real(&mut self, var: &Variable, value: f64) -> Result<(), String> {
        // An input (on every step's path): the core checks it.
        if let Some(input) = input_of(var.binding) {
            return self.step_inputs_mut().set(input, value).map_err(|e| core_message(&e));
        }
        self.set_real_parameter(var, value)
    }

    fn set_integer(&mut self, var: &Variable, value: i32) -> Result<(), String> {
        match var.binding {
            // fmu-kit has checked the value against the table's min and max: the spec's range.
            Binding::Parameter(p) if p.spec().integer_range().is_some() => self.set_parameter(p, value as f64)?,
            Binding::Propagator => {
                self.propagator =
                    if value == PROPAGATOR_EXACT { PropagatorKind::FullDamping } else { PropagatorKind::Perturbation }
            }
            _ => return Err(var.not_of_type("Integer")),
        }
        Ok(())
    }

    fn set_boolean(&mut self, var: &Variable, value: bool) -> Result<(), String> {
        match var.binding {
            Binding::InitEquilibrium => self.init_equilibrium = value,
            _ => return Err(var.not_of_type("Boolean")),
        }
        Ok(())
    }

    fn input_slot(var: &Variable) -> Option<u8> {
        input_of(var.binding).map(Input::number)
    }

    #[inline]
    fn set_input_slot(&mut self, slot: u8, value: f64) {
        if let Some(input) = Input::of_number(slot) {
            // The kit passes only finite values, which the core never refuses.
            let refused = self.step_inputs_mut().set(input, value).is_err();
            debug_assert!(!refused, "input slot {slot}: {value} refused");
        }
    }

    /// A rate of omega is kept but not applied: Omega is held per step (Omega-dot neglected).
    fn set_real_input_derivative(&mut self, var: &Variable, value: f64) -> Result<(), String> {
        match input_of(var.binding) {
            Some(input) => self.step_inputs_mut().set_rate(input, value).map_err(|e| core_message(&e)),
            None => Err(format!("{} is not a Real input", var.name)),
        }
    }

    /// The inputs, the integer parameters (modes), propagator and init.equilibrium take every value
    /// the kit accepts (their range is the table's min and max).
    fn may_refuse(var: &Variable) -> bool {
        match var.binding {
            Binding::Parameter(p) => p.spec().integer_range().is_none(),
            binding => !matches!(binding, Binding::Input(_) | Binding::Propagator | Binding::InitEquilibrium),
        }
    }

    fn save_settable(&self) -> Settable {
        (self.params, self.propagator, self.init_equilibrium, *self.step_inputs())
    }

    fn restore_settable(&mut self, saved: Settable) {
        let inputs;
        (self.params, self.propagator, self.init_equilibrium, inputs) = saved;
        // Saved from this model a moment ago: its values were accepted then.
        *self.step_inputs_mut() = inputs;
    }

    fn snapshot(&self) -> Self::Snapshot {
        super::snapshot::Payload::of(self)
    }

    fn restore(&self, state: FmiState, snapshot: Self::Snapshot) -> Result<Self, String> {
        snapshot.restore(state, self.defaults)
    }
}
