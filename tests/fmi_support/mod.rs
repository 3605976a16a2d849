//! The tire on the kit's in-process harness (fmu_kit::testing::Fmu, through the generic fmi2
//! functions), with what the conformance suite must know of the tire ([`Tire`]).
#![allow(dead_code, unused_imports)]

use fmu_kit::fmi2::*;
use ref_tire::fmi::TireModel;
use std::ffi::CString;

pub use fmu_kit::FmiState as State;
pub use fmu_kit::log_capture::{callbacks, take_messages};
pub use fmu_kit::testing::{
    Conformance, DISCARD, ERROR, OK, SNAPSHOT_HEADER, STATES, WARNING, envelope, forge, last_message, settable_reals,
};

/// The tire's instance on the harness.
pub type Fmu = fmu_kit::testing::Fmu<Tire>;

pub fn vr(name: &str) -> u32 {
    Fmu::vr(name)
}

pub fn guid() -> CString {
    CString::new(ref_tire::model_description::guid()).unwrap()
}

/// The scalar outputs, in a fixed order.
pub const SCALAR_OUTPUTS: [&str; 6] = ["axle.Fx", "axle.Fz", "axle.My", "contact.w", "contact.v", "contact.dw"];

/// Every output: the six scalars and the 72-point profile, in value-reference order.
pub fn output_vrs() -> Vec<u32> {
    Tire::checked_outputs()
}

/// The tire for the conformance suite: the default parameters and inputs; steps of 0.1 ms.
pub struct Tire;

impl Conformance for Tire {
    type Model = TireModel;

    fn guid() -> String {
        ref_tire::model_description::guid().to_owned()
    }

    /// No params.json is there: the default parameters.
    fn resource_location() -> Option<String> {
        Some("file:///tmp/resources".into())
    }

    /// omega_critical is +inf by definition where no critical speed exists.
    fn may_be_infinite(var: &fmu_kit::Variable<<TireModel as fmu_kit::FmuModel>::Binding>) -> bool {
        var.name == "omega_critical"
    }

    /// A profile point too large for a double; no equilibrium (init.equilibrium) or modes that do
    /// not fit the parameters found at initialization.
    fn output_refusal_expected(message: &str) -> bool {
        message.contains("too large to represent")
            || message.contains("no equilibrium")
            || message.contains("modes")
            || message.contains("has no static stiffness")
    }

    /// The inputs and parameters most worth changing.
    fn fuzz_names() -> Vec<String> {
        [
            "omega",
            "contact.Fz",
            "contact.Fx",
            "hub.ax",
            "hub.az",
            "damping.zeta",
            "ring.r",
            "sidewall.kw",
            "modes",
            "propagator",
            "init.equilibrium",
            "contact.phi",
            "axle.Fz",
            "omega_critical",
        ]
        .map(String::from)
        .to_vec()
    }

    fn fuzz_edit(which: u8, b: &mut fmu_kit::testing::fuzz::Bytes, p: &mut serde_json::Value) -> bool {
        if which == 0 {
            let modes = b.pick(&fmu_kit::testing::fuzz::INTEGERS);
            p["params"]["modes"] = modes.into();
            // Refused unless the count is unchanged (with a tire, its modes must match).
            !(1..=1000).contains(&modes)
        } else {
            let omega = b.real();
            // The inputs are the core's: in the tire's state after initialization, in the
            // pending step inputs before.
            let inputs = if p["tire"].is_object() {
                &mut p["tire"]["inputs"]
            } else if p["inputs"].is_object() {
                &mut p["inputs"]["inputs"]
            } else {
                return false;
            };
            inputs["omega"] = omega.into();
            // JSON has no NaN or infinity: serde_json writes them as null, which is refused.
            !omega.is_finite()
        }
    }

    /// The tire's own refusals between steps: fixed parameters, a second-order derivative, a
    /// speed whose step overflows.
    fn barrage(fmu: &Fmu, t: f64) {
        let refused = |what: &str, status: fmi2Status| {
            assert_eq!(status, ERROR, "{what} at t = {t}");
            assert!(!last_message().is_empty(), "{what}: no log line");
        };
        refused("fixed parameter", fmu.set_real("ring.r", 0.3));
        refused("modes", fmu.set_integer("modes", 0));
        refused("equilibrium", fmu.set_boolean("init.equilibrium", true));
        let vrs = [vr("contact.Fz"), vr("omega")];
        // SAFETY: arrays of two.
        let status = unsafe {
            fmu_kit::exports::fmi2SetRealInputDerivatives::<TireModel>(
                fmu.c,
                vrs.as_ptr(),
                2,
                [1, 2].as_ptr(),
                [1e6, 0.0].as_ptr(),
            )
        };
        refused("order", status);
        // Accepted, then refused at the step, then put back.
        assert_eq!(fmu.set_real("omega", 1e307), OK);
        refused("overflowing speed", fmu.do_step(t, 1e-4));
        assert_eq!(fmu.set_real("omega", 200.0), OK);
    }
}
