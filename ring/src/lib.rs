//! The REF tire ring: the model of Wei, Nasdala and Rothert (2009), with no FMI in sight.
//!
//! - [`params`]: parameters (Table 1) and their validation.
//! - [`spec`]: the one declaration of each parameter: name, unit, range, description, field.
//! - [`params_file`]: the JSON tire parameter files and measured-frequency files.
//! - [`modal`]: modal coefficients (Eq. 13, 30), frequencies (Eq. 9, Tables 3, 4), Eq. 39.
//! - [`identify`]: EI, k_w, k_v from measured frequencies (Sec. 3).
//! - [`propagator`]: exact per-step propagators, perturbation (Eq. 32) and exact.
//! - [`tire`]: the stepped model and its outputs.
//! - [`frame`]: the one mapping between ISO 8855 and the paper's frame.
//!
//! No `unsafe` but the generated dispatch of the kernel's x86-64-v3 clones (`multiversion`).

#![deny(unsafe_code)]

pub mod frame;
pub mod identify;
mod kernel;
pub mod modal;
pub mod params;
pub mod params_file;
pub mod phi;
pub mod propagator;
pub mod spec;
pub mod tire;

pub use frame::{AxleLoad, Input, Inputs, StepInputs};
pub use kernel::{KERNEL_VARIABLE, KernelSelection, KernelVariant, kernel_selection, kernel_variant};
pub use params::{Damping, MAX_MODES, ParameterError, StiffnessError, TireParameters};
pub use propagator::PropagatorKind;
pub use spec::{Access, PARAMETERS, Parameter, ParameterSpec, Range};
pub use tire::{
    AngleHarmonics, ContactDeformation, DynamicState, Influence, ModeState, PointLoad, RingTire, ScalarOutput,
    TireError,
};
