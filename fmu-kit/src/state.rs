//! The FMI 2.0 co-simulation state machine: the states and which calls each allows.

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

impl FmiState {
    /// The name in call-sequence messages ("... is not allowed in state instantiated").
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initialization mode",
            FmiState::StepComplete => "slave initialized (step complete)",
            FmiState::Terminated => "terminated",
            FmiState::Error => "error",
        }
    }
}

/// Which states allow a call: a bit per state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Allowed(u8);

use FmiState::*;

// The masks follow the co-simulation state table of the FMI 2.0 standard (Sec. 4.2.4), without
// the states the kit never enters (stepInProgress, stepFailed, stepCanceled: fmi2DoStep is
// synchronous and never returns fmi2Discard).
pub const ANY: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, Terminated, Error]);
pub const BEFORE_INIT: Allowed = Allowed::of(&[Instantiated]);
pub const IN_INIT: Allowed = Allowed::of(&[InitializationMode]);
pub const STEPPING: Allowed = Allowed::of(&[StepComplete]);
pub const GETTABLE: Allowed = Allowed::of(&[InitializationMode, StepComplete, Terminated, Error]);
pub const SETTABLE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete]);
/// fmi2GetStatus and its typed variants: only between steps and after termination.
pub const STATUS: Allowed = Allowed::of(&[StepComplete, Terminated]);

impl Allowed {
    /// The mask of `states`.
    pub const fn of(states: &[FmiState]) -> Allowed {
        let mut bits = 0;
        let mut k = 0;
        while k < states.len() {
            bits |= 1 << states[k] as u8;
            k += 1;
        }
        Allowed(bits)
    }

    #[inline]
    pub fn contains(self, state: FmiState) -> bool {
        self.0 & (1 << state as u8) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The co-simulation state table of FMI 2.0 (Sec. 4.2.4), restricted to the states the kit
    /// has: which of (instantiated, initialization mode, step complete, terminated, error)
    /// allow each group of functions.
    #[test]
    fn masks_follow_the_standard() {
        let table: [(&str, Allowed, [bool; 5]); 7] = [
            ("fmi2Reset, fmi2FreeInstance, fmi2GetFMUstate, ...", ANY, [true; 5]),
            ("fmi2SetupExperiment, fmi2EnterInitializationMode", BEFORE_INIT, [true, false, false, false, false]),
            ("fmi2ExitInitializationMode", IN_INIT, [false, true, false, false, false]),
            ("fmi2DoStep, fmi2Terminate", STEPPING, [false, false, true, false, false]),
            ("fmi2GetReal, ...", GETTABLE, [false, true, true, true, true]),
            ("fmi2SetReal, ...", SETTABLE, [true, true, true, false, false]),
            ("fmi2GetStatus, ...", STATUS, [false, false, true, true, false]),
        ];
        let states = [Instantiated, InitializationMode, StepComplete, Terminated, Error];
        for (what, mask, expected) in table {
            for (state, allowed) in states.into_iter().zip(expected) {
                assert_eq!(mask.contains(state), allowed, "{what} in state {}", state.name());
            }
        }
    }
}
