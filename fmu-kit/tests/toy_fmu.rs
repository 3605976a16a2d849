//! The kit's generic layer through the C ABI, with a toy model that has what the tire lacks: an
//! output with direct feedthrough (y = k u), a String parameter, no input derivatives, and a
//! way to panic inside a call (u = 13 in fmi2DoStep).

use fmu_kit::exports::*;
use fmu_kit::fmi2::*;
use fmu_kit::testing::{Conformance, ERROR};
use fmu_kit::{
    CallResult, DefaultExperiment, FmiState, FmuModel, Generated, Kind, Logger, ModelInfo, OK, TableBuilder, Unit,
    Variable,
};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::OnceLock;

#[derive(Clone, Copy, Debug, PartialEq)]
enum B {
    K,
    N,
    Flag,
    Label,
    U,
    Y,
    X,
}

#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct Toy {
    k: f64,
    n: i32,
    flag: bool,
    label: String,
    u: f64,
    x: f64,
    time: f64,
}

const UNITS: &[Unit] = &[Unit { name: "1", kg: 0, m: 0, s: 0, rad: 0 }];

fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| Generated::of(&Toy::INFO, Toy::table()).unwrap().guid)
}

impl FmuModel for Toy {
    type Binding = B;
    type Settable = (f64, i32, bool, String, f64);
    type Snapshot = Toy;

    const INFO: ModelInfo<'static> = ModelInfo {
        model_name: "Toy",
        model_identifier: "toy",
        package: "toy",
        description: "y = k u, x' = u",
        version: "1.0",
        license: "MIT",
        generation_tool: "test",
        table_source: "tests/toy_fmu.rs",
        units: UNITS,
        log_categories: [("logEvents", "e"), ("logStatusWarning", "w"), ("logStatusError", "x")],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
        can_interpolate_inputs: false,
        state_magic: *b"TOYFMU\0\0",
    };

    fn table() -> &'static [Variable<B>] {
        static TABLE: OnceLock<Vec<Variable<B>>> = OnceLock::new();
        TABLE.get_or_init(|| {
            use fmu_kit::Causality::*;
            let real = |start| Kind::Real { unit: "1", start };
            let mut t = TableBuilder::new();
            t.push("k", Parameter, real(Some(2.0)), B::K, "gain");
            t.push("n", Parameter, Kind::Integer { start: 3, min: 0, max: 10 }, B::N, "count");
            t.push("flag", Parameter, Kind::Boolean { start: false }, B::Flag, "flag");
            t.push("label", Parameter, Kind::String { start: "toy" }, B::Label, "label");
            t.push("u", Input, real(Some(0.0)), B::U, "input");
            t.push("y", Output, real(None), B::Y, "k u").dependencies = Some(vec!["u".into()]);
            t.push("x", Output, real(None), B::X, "integral of u");
            t.build()
        })
    }

    fn instantiate(given: &str, _: Option<&str>, log: &Logger) -> Result<Self, String> {
        if given != guid() {
            return Err(format!("fmuGUID = {given} is not {}", guid()));
        }
        log.log(OK, "instantiated");
        Ok(Toy { k: 2.0, n: 3, flag: false, label: "toy".into(), u: 0.0, x: 0.0, time: 0.0 })
    }

    fn setup_experiment(&mut self, start_time: f64, _: Option<f64>) -> Result<(), String> {
        self.time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Logger) -> CallResult {
        Ok(OK)
    }

    fn do_step(&mut self, _: f64, h: f64, _: &Logger) -> CallResult {
        assert!(self.u != 13.0, "unlucky");
        self.x += self.u * h;
        self.time += h;
        Ok(OK)
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn reset(&mut self) {
        *self = Toy { k: 2.0, n: 3, flag: false, label: "toy".into(), u: 0.0, x: 0.0, time: 0.0 };
    }

    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        for (&vr, value) in vrs.iter().zip(values) {
            *value = match Self::table()[vr as usize].binding {
                B::K => self.k,
                B::U => self.u,
                B::Y if !(self.k * self.u).is_finite() => return Err("y = k u is too large to represent".into()),
                B::Y => self.k * self.u,
                B::X if !self.x.is_finite() => return Err("x = the integral of u is too large to represent".into()),
                B::X => self.x,
                _ => return Err("not a Real".into()),
            };
        }
        Ok(())
    }

    fn get_integer(&self, var: &Variable<B>) -> Option<i32> {
        (var.binding == B::N).then_some(self.n)
    }

    fn get_boolean(&self, var: &Variable<B>) -> Option<bool> {
        (var.binding == B::Flag).then_some(self.flag)
    }

    fn get_string(&self, var: &Variable<B>) -> Option<String> {
        (var.binding == B::Label).then(|| self.label.clone())
    }

    fn set_real(&mut self, var: &Variable<B>, value: f64) -> Result<(), String> {
        match var.binding {
            B::K if value < 0.0 => return Err(format!("k = {value} must be >= 0")),
            B::K => self.k = value,
            _ => self.u = value,
        }
        Ok(())
    }

    fn set_integer(&mut self, _: &Variable<B>, value: i32) -> Result<(), String> {
        self.n = value;
        Ok(())
    }

    fn set_boolean(&mut self, _: &Variable<B>, value: bool) -> Result<(), String> {
        self.flag = value;
        Ok(())
    }

    fn set_string(&mut self, _: &Variable<B>, value: &str) -> Result<(), String> {
        self.label = value.to_owned();
        Ok(())
    }

    /// Only k has a check of the model's own.
    fn may_refuse(var: &Variable<B>) -> bool {
        var.binding == B::K
    }

    fn save_settable(&self) -> Self::Settable {
        (self.k, self.n, self.flag, self.label.clone(), self.u)
    }

    fn restore_settable(&mut self, saved: Self::Settable) {
        (self.k, self.n, self.flag, self.label, self.u) = saved;
    }

    fn snapshot(&self) -> Toy {
        self.clone()
    }

    fn restore(&self, _: FmiState, snapshot: Toy) -> Result<Self, String> {
        if !snapshot.k.is_finite() {
            return Err("k is not finite".into());
        }
        Ok(snapshot)
    }
}

/// The exported symbols: the macro expands for a model outside the kit (the tests below call the
/// generic functions instead).
mod exported {
    fmu_kit::export_fmi2!(super::Toy);
}

// ---------------------------------------------------------------------------------------------
// The conformance suite, and the harness for the toy's own tests.

struct ToyConformance;

impl Conformance for ToyConformance {
    type Model = Toy;

    fn guid() -> String {
        guid().to_owned()
    }

    /// Steps of 0.1 s (the default experiment's).
    const STEP: f64 = 0.1;

    fn output_refusal_expected(message: &str) -> bool {
        message.contains("is too large to represent")
    }

    fn drive(fmu: &Fmu, k: usize) {
        assert_eq!(fmu.set_real("u", (k as f64 * 0.7).sin()), OK);
    }
}

fmu_kit::conformance_suite!(ToyConformance);

type Fmu = fmu_kit::testing::Fmu<ToyConformance>;

fn messages() -> Vec<String> {
    fmu_kit::log_capture::take_messages().into_iter().map(|(_, m)| m).collect()
}

fn vr(name: &str) -> u32 {
    Fmu::vr(name)
}

/// An instance in state error, reached through a panic in fmi2DoStep.
fn panicked() -> Fmu {
    let fmu = Fmu::in_state(FmiState::StepComplete);
    assert_eq!(fmu.set_reals(&["u"], &[13.0]), OK);
    assert_eq!(fmu.do_step(0.3, 0.1), ERROR);
    assert!(messages().iter().any(|m| m.contains("fmi2DoStep: internal error")));
    fmu
}

// ---------------------------------------------------------------------------------------------

#[test]
fn the_generated_description_declares_the_feedthrough() {
    let xml = Generated::of(&Toy::INFO, Toy::table()).unwrap().xml;
    assert!(xml.contains(r#"<Unknown index="6" dependencies="5"/>"#), "{xml}");
    assert!(xml.contains(r#"<Unknown index="7" dependencies=""/>"#), "{xml}");
}

#[test]
fn a_feedthrough_output_follows_its_input_at_once() {
    let fmu = Fmu::in_state(FmiState::StepComplete);
    assert_eq!(fmu.set_reals(&["u"], &[1.5]), OK);
    // No step between: y = k u with k = 2.
    assert_eq!(fmu.try_get_real("y"), Ok(3.0));
    assert_eq!(fmu.try_get_real("x"), Ok(0.0));
    assert_eq!(fmu.do_step(0.3, 0.5), OK);
    assert_eq!(fmu.try_get_real("x"), Ok(0.75));
}

#[test]
fn a_caught_panic_leaves_state_error_and_reset_recovers() {
    let fmu = panicked();
    assert_eq!(fmu.try_get_real("y"), Ok(26.0), "values stay readable in state error");
    // SAFETY: a live component.
    assert_eq!(unsafe { fmi2Reset::<Toy>(fmu.c) }, OK);
    assert_eq!(fmu.try_get_real("u").err(), Some(ERROR), "instantiated: not gettable");
    assert_eq!(fmu.set_reals(&["u"], &[1.0]), OK);
}

#[test]
fn a_refused_value_keeps_none_of_the_call() {
    let fmu = Fmu::in_state(FmiState::InitializationMode);
    assert_eq!(fmu.set_reals(&["k", "u"], &[5.0, f64::NAN]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: u = NaN is not finite; the value was not set"]);
    assert_eq!(fmu.set_reals(&["u", "k"], &[4.0, -1.0]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: k = -1 must be >= 0"], "the model's own check");
    assert_eq!((fmu.try_get_real("k"), fmu.try_get_real("u")), (Ok(2.0), Ok(0.0)));
    assert_eq!(fmu.set_reals(&["y"], &[1.0]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: y is an output and cannot be set (the value 1 was not set)"]);
    let (n, bad) = (vr("n"), 11);
    // SAFETY: a live component, one element each.
    assert_eq!(unsafe { fmi2SetInteger::<Toy>(fmu.c, &n, 1, &bad) }, ERROR);
    assert_eq!(messages(), ["fmi2SetInteger: n = 11 is out of range: it must be from 0 to 10"]);
}

#[test]
fn a_refusal_keeps_none_of_the_call_without_a_saved_copy() {
    // u, n and flag take every value the kit accepts (Toy::may_refuse): such a call is applied
    // only once every value has passed the kit's checks.
    let fmu = Fmu::in_state(FmiState::InitializationMode);
    assert_eq!(fmu.set_reals(&["u", "u"], &[4.0, f64::INFINITY]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: u = inf is not finite; the value was not set"]);
    assert_eq!(fmu.set_reals(&["u", "y"], &[4.0, 1.0]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: y is an output and cannot be set (the value 1 was not set)"]);
    assert_eq!(fmu.try_get_real("u"), Ok(0.0));
    let (n, flag, mut read) = (vr("n"), vr("flag"), 0);
    // SAFETY: a live component and arrays of the stated lengths.
    unsafe {
        assert_eq!(fmi2SetInteger::<Toy>(fmu.c, [n, n].as_ptr(), 2, [5, 11].as_ptr()), ERROR);
        assert_eq!(fmi2GetInteger::<Toy>(fmu.c, &n, 1, &mut read), OK);
        assert_eq!(read, 3);
        assert_eq!(fmi2SetBoolean::<Toy>(fmu.c, [flag, vr("k")].as_ptr(), 2, [1, 1].as_ptr()), ERROR);
        assert_eq!(fmi2GetBoolean::<Toy>(fmu.c, &flag, 1, &mut read), OK);
        assert_eq!(read, 0);
    }
    let log = messages();
    assert_eq!(log[0], "fmi2SetInteger: n = 11 is out of range: it must be from 0 to 10");
    assert!(log[1].ends_with("k (value reference 0) is not of type Boolean"), "{log:?}");
    // The first refusal in order is reported: the model's own before a later one of the kit's.
    assert_eq!(fmu.set_reals(&["u", "k", "u"], &[4.0, -1.0, f64::NAN]), ERROR);
    assert_eq!(messages(), ["fmi2SetReal: k = -1 must be >= 0"]);
    assert_eq!((fmu.try_get_real("k"), fmu.try_get_real("u")), (Ok(2.0), Ok(0.0)));
    assert_eq!(fmu.set_reals(&["u", "k"], &[4.0, 3.0]), OK);
    assert_eq!((fmu.try_get_real("k"), fmu.try_get_real("u")), (Ok(3.0), Ok(4.0)));
}

#[test]
fn strings_are_set_and_read_back() {
    let fmu = Fmu::in_state(FmiState::InitializationMode);
    let (label, text) = (vr("label"), CString::new("ünïcode").unwrap());
    let (k, mut out) = (vr("k"), [null(); 2]);
    // SAFETY: a live component and arrays of the stated lengths; the returned pointers are read
    // before the next call on the instance.
    unsafe {
        assert_eq!(fmi2SetString::<Toy>(fmu.c, &label, 1, &text.as_ptr()), OK);
        assert_eq!(fmi2GetString::<Toy>(fmu.c, [label, label].as_ptr(), 2, out.as_mut_ptr()), OK);
        assert_eq!(CStr::from_ptr(out[1]).to_str(), Ok("ünïcode"));
        assert_eq!(fmi2GetString::<Toy>(fmu.c, &k, 1, out.as_mut_ptr()), ERROR);
        assert_eq!(fmi2SetString::<Toy>(fmu.c, &label, 1, &null()), ERROR);
    }
    let log = messages();
    assert!(log[0].ends_with("k (value reference 0) is not of type String"), "{log:?}");
    assert!(log[1].ends_with("the value of label is NULL or not UTF-8"), "{log:?}");
    // A fixed parameter, like any other.
    let fmu = Fmu::in_state(FmiState::StepComplete);
    // SAFETY: a live component, one element each.
    assert_eq!(unsafe { fmi2SetString::<Toy>(fmu.c, &label, 1, &c"late".as_ptr()) }, ERROR);
    assert_eq!(
        messages(),
        [
            "fmi2SetString: label is a fixed parameter and cannot be set after initialization (the value late was not set)"
        ]
    );
}

#[test]
fn input_derivatives_are_refused_without_can_interpolate_inputs() {
    let fmu = Fmu::in_state(FmiState::StepComplete);
    let (r, order, value) = (vr("u"), 1, 1.0);
    // SAFETY: a live component, one element each.
    assert_eq!(unsafe { fmi2SetRealInputDerivatives::<Toy>(fmu.c, &r, 1, &order, &value) }, ERROR);
    assert!(messages()[0].contains("canInterpolateInputs is false"));
}

#[test]
fn fmu_states_round_trip_and_foreign_bytes_are_refused() {
    let fmu = Fmu::in_state(FmiState::StepComplete);
    assert_eq!(fmu.set_reals(&["u"], &[2.0]), OK);
    assert_eq!(fmu.do_step(0.3, 0.25), OK);
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 0;
    // SAFETY: a live component, slots and buffers of the stated sizes.
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate::<Toy>(fmu.c, &mut state), OK);
        assert_eq!(fmi2SerializedFMUstateSize::<Toy>(fmu.c, state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi2SerializeFMUstate::<Toy>(fmu.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size), OK);
        bytes
    };
    assert_eq!(&bytes[..8], b"TOYFMU\0\0");
    let json: serde_json::Value = serde_json::from_slice(&bytes[24..]).unwrap();
    assert_eq!(
        (json["guid"].as_str(), json["state"].as_str(), json["x"].as_f64()),
        (Some(guid()), Some("StepComplete"), Some(0.5))
    );
    let other = Fmu::in_state(FmiState::Instantiated);
    let load = |bytes: &[u8]| {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: a live component and a buffer of bytes.len() bytes.
        let status =
            unsafe { fmi2DeSerializeFMUstate::<Toy>(other.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
        (status, s)
    };
    let (status, restored) = load(&bytes);
    assert_eq!(status, OK);
    // SAFETY: a state the instance made.
    assert_eq!(unsafe { fmi2SetFMUstate::<Toy>(other.c, restored) }, OK);
    assert_eq!(
        (other.try_get_real("x"), other.try_get_real("y")),
        (Ok(0.5), Ok(4.0)),
        "the state and the FMI state restored"
    );
    let mut foreign = bytes.clone();
    foreign[..8].copy_from_slice(b"REFTIRE\0");
    assert_eq!(load(&foreign).0, ERROR);
    let mut flipped = bytes.clone();
    *flipped.last_mut().unwrap() ^= 1;
    assert_eq!(load(&flipped).0, ERROR);
    let log = messages();
    assert!(log[0].ends_with("is not a toy FMU state"), "{log:?}");
    assert!(log[1].ends_with("checksum mismatch"), "{log:?}");
    // The state of one instance is refused by another.
    // SAFETY: a live component; the pointer belongs to another instance.
    assert_eq!(unsafe { fmi2SetFMUstate::<Toy>(other.c, state) }, ERROR);
}
