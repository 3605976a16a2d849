//! The call-sequence fuzz test: random sequences of FMI calls with random arguments, driven
//! through the generic fmi2 functions.
//!
//! A call sequence is a byte string, decoded op by op (see `Driver::op`): the same form for the
//! random inputs proptest generates (and shrinks), for a model's committed seed corpus
//! ([`replay_corpus`]), and for the failures proptest records next to the test file. Two
//! instances, their FMU states and serialized states are tracked alongside the
//! [`oracle`](super::oracle). After every call:
//!
//! - the status is a valid fmi2Status (OK, Warning, Discard or Error) and no panic was caught
//!   (no "internal error" in the log);
//! - a call the oracle forbids, or one that must fail (NULL with nvr > 0, an unknown value
//!   reference or one of another type, an output set, a non-finite value, an Integer out of its
//!   range, a bad step, corrupted bytes, a foreign FMU state, an unsupported function), returns
//!   fmi2Error with a log line;
//! - fmi2GetReal never returns a NaN or an infinity with fmi2OK (but where
//!   [`Conformance::may_be_infinite`]), and no parameter or input is ever NaN.
//!
//! `PROPTEST_CASES` sets the number of sequences (2048 by default); `FUZZ_SECONDS` instead keeps
//! generating sequences for that long (scripts/asan-fuzz.sh runs it under AddressSanitizer).

use super::*;
use crate::table::FmiType;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError, TestRunner};
use std::ptr::null;
use std::time::Instant;

type M<C> = <C as Conformance>::Model;

/// Reads the fields of an op; past the end every field is 0.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
    /// The table of [`Bytes::real`] ([`Conformance::fuzz_reals`]).
    reals: Vec<f64>,
}

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    pub fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    pub fn pick<T: Copy>(&mut self, choices: &[T]) -> T {
        choices[self.u8() as usize % choices.len()]
    }

    pub fn u64(&mut self) -> u64 {
        (0..8).fold(0, |acc, _| acc << 8 | self.u8() as u64)
    }

    /// A value from a table of interesting ones, or (index 255) arbitrary bits.
    pub fn real(&mut self) -> f64 {
        match self.u8() {
            255 => f64::from_bits(self.u64()),
            i => self.reals[i as usize % self.reals.len()],
        }
    }
}

/// The default table of Real values a field byte picks from (index 255: arbitrary bits).
pub const REALS: [f64; 28] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-4,
    0.1,
    0.285,
    0.5,
    0.99,
    200.0,
    -200.0,
    450.0,
    600.0,
    1e3,
    1e4,
    -1e4,
    2e5,
    1e6,
    1e-300,
    5e-324,
    1e300,
    -1e300,
    1e307,
    f64::MAX,
    f64::MIN,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// The step sizes a field byte picks from.
pub const STEPS: [f64; 14] =
    [1e-4, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e-9, 1e6, 5e-324, 0.0, -1e-4, f64::NAN, f64::INFINITY, f64::MAX];

/// The Integer values a field byte picks from (index 255: arbitrary bits).
pub const INTEGERS: [i32; 12] = [0, 1, 2, 3, 5, 30, 1000, 1001, -1, 100_000_000, i32::MAX, i32::MIN];

/// Op codes: the first byte of each op, modulo [`OPS`].
pub mod op {
    pub const INSTANTIATE: u8 = 0;
    pub const FREE: u8 = 1;
    pub const SETUP: u8 = 2;
    pub const ENTER: u8 = 3;
    pub const EXIT: u8 = 4;
    pub const TERMINATE: u8 = 5;
    pub const RESET: u8 = 6;
    pub const SET_REAL: u8 = 7;
    pub const SET_INTEGER: u8 = 8;
    pub const SET_BOOLEAN: u8 = 9;
    pub const SET_STRING: u8 = 10;
    pub const GET_REAL: u8 = 11;
    pub const GET_OTHER: u8 = 12;
    pub const DO_STEP: u8 = 13;
    pub const RUN: u8 = 14;
    pub const SET_DERIVATIVES: u8 = 15;
    pub const GET_STATE: u8 = 16;
    pub const SET_STATE: u8 = 17;
    pub const FREE_STATE: u8 = 18;
    pub const SERIALIZE: u8 = 19;
    pub const DESERIALIZE: u8 = 20;
    pub const DEBUG_LOGGING: u8 = 21;
    pub const STATUS: u8 = 22;
    pub const UNSUPPORTED: u8 = 23;
    pub const OPS: u8 = 24;
}

struct Slot<C: Conformance> {
    fmu: Fmu<C>,
    state: FmiState,
}

/// An FMU state pointer as the importer holds it.
#[derive(Clone, Copy)]
struct Handle {
    ptr: fmi2FMUstate,
    owner: usize,
    live: bool,
    state: FmiState,
}

struct Driver<C: Conformance> {
    slots: [Option<Slot<C>>; 2],
    handles: Vec<Handle>,
    /// Serialized states, with the state machine state they hold.
    buffers: Vec<(Vec<u8>, FmiState)>,
    /// Real variables that are parameters or inputs.
    settable: Vec<u32>,
    /// The variables of [`Conformance::fuzz_names`].
    named: Vec<u32>,
    /// The Real inputs that take derivatives.
    derivatives: Vec<u32>,
    /// The texts of [`Conformance::fuzz_strings`], and whether each must be refused.
    strings: Vec<(CString, bool)>,
    first_unknown: u32,
}

thread_local! {
    /// How often each function returned each status, over all sequences run on this thread.
    static SEEN: std::cell::RefCell<std::collections::BTreeMap<(String, fmi2Status), u64>> =
        const { std::cell::RefCell::new(std::collections::BTreeMap::new()) };
}

pub fn seen(f: &str, status: fmi2Status) -> u64 {
    SEEN.with(|s| s.borrow().get(&(f.to_owned(), status)).copied().unwrap_or(0))
}

fn is_status(s: fmi2Status) -> bool {
    [OK, WARNING, DISCARD, ERROR].contains(&s)
}

impl<C: Conformance> Driver<C> {
    fn new() -> Self {
        take_messages();
        let interpolates = M::<C>::INFO.can_interpolate_inputs;
        Driver {
            slots: [None, None],
            handles: Vec::new(),
            buffers: Vec::new(),
            settable: settable_reals::<M<C>>(),
            named: C::fuzz_names().iter().map(|n| vr::<M<C>>(n)).collect(),
            derivatives: if interpolates { real_inputs::<M<C>>() } else { Vec::new() },
            strings: C::fuzz_strings().into_iter().map(|(s, refused)| (CString::new(s).unwrap(), refused)).collect(),
            first_unknown: M::<C>::table().len() as u32,
        }
    }

    /// The variable of a known value reference.
    fn var(&self, r: u32) -> Option<&'static Variable<<M<C> as FmuModel>::Binding>> {
        M::<C>::table().get(r as usize)
    }

    /// Whether `r` is a variable of type `ty`.
    fn of_type(&self, r: u32, ty: FmiType) -> bool {
        self.var(r).is_some_and(|v| v.kind.fmi_type() == ty)
    }

    /// Whether `r` is a parameter or an input (else no fmi2SetXxx may change it).
    fn settable_causality(&self, r: u32) -> bool {
        self.var(r).is_some_and(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
    }

    /// Whether `value` is in the range of `r`, if an Integer.
    fn in_range(&self, r: u32, value: i32) -> bool {
        match self.var(r).map(|v| &v.kind) {
            Some(Kind::Integer { min, max, .. }) => (*min..=*max).contains(&value),
            _ => true,
        }
    }

    /// A value reference: mostly a named one, sometimes any known one, sometimes unknown.
    fn vr(&self, b: &mut Bytes) -> u32 {
        match b.u8() % 8 {
            0 => b.u8() as u32 % self.first_unknown,
            1 => self.first_unknown + b.u8() as u32,
            2 => b.pick(&[u32::MAX, 1 << 31, self.first_unknown]),
            _ => b.pick(&self.named),
        }
    }

    /// The slot an op acts on, instantiated if empty.
    fn slot(&mut self, b: &mut Bytes) -> usize {
        let k = (b.u8() % 2) as usize;
        if self.slots[k].is_none() {
            self.instantiate(k, true);
        }
        k
    }

    fn instantiate(&mut self, k: usize, logging_on: bool) {
        self.free(k);
        // Both instances share one name, as importers sometimes do.
        let fmu = Fmu::<C>::try_new(M::<C>::INFO.model_identifier, logging_on).expect("a valid instantiation");
        self.slots[k] = Some(Slot { fmu, state: FmiState::Instantiated });
    }

    fn free(&mut self, k: usize) {
        if self.slots[k].take().is_some() {
            // Its FMU states died with it; their addresses stay around as foreign pointers.
            for h in self.handles.iter_mut().filter(|h| h.owner == k) {
                h.live = false;
            }
        }
    }

    fn c(&self, k: usize) -> fmi2Component {
        self.slots[k].as_ref().map_or(null_mut(), |s| s.fmu.c)
    }

    fn state(&self, k: usize) -> FmiState {
        self.slots[k].as_ref().map_or(FmiState::Instantiated, |s| s.state)
    }

    fn set_state(&mut self, k: usize, state: FmiState) {
        if let Some(s) = self.slots[k].as_mut() {
            s.state = state;
        }
    }

    /// The FMU time, where the FMU reports it.
    fn time(&self, k: usize) -> f64 {
        let mut t = 0.0;
        // SAFETY: a live component (or NULL, refused) and a slot for the value.
        let status = unsafe { fmi2GetRealStatus::<M<C>>(self.c(k), fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
        take_messages();
        if status == OK { t } else { 0.0 }
    }

    /// A handle index for an op, if any handle exists.
    fn handle(&self, b: &mut Bytes) -> Option<usize> {
        let i = b.u8() as usize;
        (!self.handles.is_empty()).then(|| i % self.handles.len())
    }

    /// The live handle of instance `k` at `ptr`. A freed state's address may be reused by a new
    /// one, so ownership goes by address, as in the FMU.
    fn live(&self, ptr: fmi2FMUstate, k: usize) -> Option<usize> {
        self.handles.iter().position(|h| h.live && h.owner == k && h.ptr == ptr && !ptr.is_null())
    }

    /// Records a state the FMU just made (or overwrote) at `ptr` for instance `k`.
    fn record(&mut self, ptr: fmi2FMUstate, k: usize, state: FmiState) {
        match self.live(ptr, k) {
            Some(i) => self.handles[i].state = state,
            None => self.handles.push(Handle { ptr, owner: k, live: true, state }),
        }
    }

    /// Checks one call: a valid status, the state machine, must-fail cases, no caught panic.
    fn check(&self, f: &str, k: usize, state: FmiState, status: fmi2Status, must_fail: bool) {
        let messages = take_messages();
        SEEN.with(|s| *s.borrow_mut().entry((f.to_owned(), status)).or_default() += 1);
        assert!(is_status(status), "{f}: status {status}");
        assert!(!messages.iter().any(|(_, m)| m.contains("internal error")), "{f}: a caught panic: {messages:?}");
        if !oracle::allowed(f, state) {
            assert_eq!(status, ERROR, "{f} in state {state:?} (slot {k})");
            let expected = format!("{f} is not allowed in state {}", state.name());
            assert!(messages.iter().any(|(_, m)| *m == expected), "{f}: {messages:?}");
        } else if must_fail {
            assert_eq!(status, ERROR, "{f} must fail: {messages:?}");
        }
        if status == ERROR {
            assert!(!messages.is_empty(), "{f}: fmi2Error without a log line");
        }
    }

    /// After every op: nothing non-finite comes out, and nothing non-finite went in.
    fn check_values(&self, k: usize) {
        if self.slots[k].is_none() || self.state(k) == FmiState::Instantiated {
            return;
        }
        let fmu = &self.slots[k].as_ref().unwrap().fmu;
        match fmu.outputs() {
            Ok(values) => assert!(values.iter().all(|v| v.is_finite()), "outputs: {values:?}"),
            Err(status) => {
                assert_eq!(status, ERROR);
                let message = last_message();
                assert!(C::output_refusal_expected(&message), "outputs refused: {message}");
            }
        }
        let mut values = vec![0.0; self.settable.len()];
        // SAFETY: arrays of equal length.
        let status = unsafe { fmi2GetReal::<M<C>>(fmu.c, self.settable.as_ptr(), values.len(), values.as_mut_ptr()) };
        assert_eq!(status, OK, "{}", last_message());
        assert!(values.iter().all(|v| v.is_finite()), "parameters and inputs: {values:?}");
        take_messages();
    }

    /// Decodes and runs one op.
    fn op(&mut self, b: &mut Bytes) {
        let code = b.u8() % op::OPS;
        let k = self.slot(b);
        let c = self.c(k);
        let state = self.state(k);
        match code {
            op::INSTANTIATE => self.op_instantiate(k, b),
            op::FREE => {
                self.free(k);
                take_messages();
                return;
            }
            op::SETUP => {
                let (start, defined, stop) = (b.real(), b.u8() % 2, b.real());
                // SAFETY: live component.
                let status = unsafe { fmi2SetupExperiment::<M<C>>(c, 0, 0.0, start, defined as i32, stop) };
                let bad = !start.is_finite() || (defined == 1 && !(stop.is_finite() && stop >= start));
                self.check("fmi2SetupExperiment", k, state, status, bad);
            }
            op::ENTER => {
                // SAFETY: live component.
                let status = unsafe { fmi2EnterInitializationMode::<M<C>>(c) };
                self.check("fmi2EnterInitializationMode", k, state, status, false);
                if status == OK {
                    self.set_state(k, FmiState::InitializationMode);
                }
            }
            op::EXIT => {
                // SAFETY: live component.
                let status = unsafe { fmi2ExitInitializationMode::<M<C>>(c) };
                self.check("fmi2ExitInitializationMode", k, state, status, false);
                if status == OK || status == WARNING {
                    self.set_state(k, FmiState::StepComplete);
                }
            }
            op::TERMINATE => {
                // SAFETY: live component.
                let status = unsafe { fmi2Terminate::<M<C>>(c) };
                self.check("fmi2Terminate", k, state, status, false);
                if status == OK {
                    self.set_state(k, FmiState::Terminated);
                }
            }
            op::RESET => {
                // SAFETY: live component.
                let status = unsafe { fmi2Reset::<M<C>>(c) };
                self.check("fmi2Reset", k, state, status, false);
                assert_eq!(status, OK);
                self.set_state(k, FmiState::Instantiated);
            }
            op::SET_REAL => {
                let n = (b.u8() % 4) as usize;
                let vrs: Vec<u32> = (0..n).map(|_| self.vr(b)).collect();
                let values: Vec<f64> = (0..n).map(|_| b.real()).collect();
                let nulls = b.u8() % 4;
                let (vp, xp) =
                    (if nulls == 1 { null() } else { vrs.as_ptr() }, if nulls == 2 { null() } else { values.as_ptr() });
                // SAFETY: arrays of n elements, or NULL (refused for n > 0).
                let status = unsafe { fmi2SetReal::<M<C>>(c, vp, n, xp) };
                let bad = (n > 0 && !nulls.is_multiple_of(3))
                    || values.iter().any(|v| !v.is_finite())
                    || vrs.iter().any(|&r| !self.of_type(r, FmiType::Real) || !self.settable_causality(r));
                self.check("fmi2SetReal", k, state, status, bad);
            }
            op::SET_INTEGER => {
                let n = (b.u8() % 3) as usize;
                let vrs: Vec<u32> = (0..n).map(|_| self.vr(b)).collect();
                let values: Vec<i32> = (0..n)
                    .map(|_| match b.u8() {
                        255 => b.u64() as i32,
                        i => INTEGERS[i as usize % INTEGERS.len()],
                    })
                    .collect();
                let null_values = b.u8() % 4 == 1;
                let xp = if null_values { null() } else { values.as_ptr() };
                // SAFETY: arrays of n elements, or NULL (refused for n > 0).
                let status = unsafe { fmi2SetInteger::<M<C>>(c, vrs.as_ptr(), n, xp) };
                let bad = (n > 0 && null_values)
                    || vrs.iter().any(|&r| !self.of_type(r, FmiType::Integer) || !self.settable_causality(r))
                    || vrs.iter().zip(&values).any(|(&r, &v)| !self.in_range(r, v));
                self.check("fmi2SetInteger", k, state, status, bad);
            }
            op::SET_BOOLEAN => {
                let n = (b.u8() % 3) as usize;
                let vrs: Vec<u32> = (0..n).map(|_| self.vr(b)).collect();
                let values: Vec<i32> = (0..n).map(|_| b.pick(&[0, 1, 2, -1])).collect();
                // SAFETY: arrays of n elements.
                let status = unsafe { fmi2SetBoolean::<M<C>>(c, vrs.as_ptr(), n, values.as_ptr()) };
                let bad = vrs.iter().any(|&r| !self.of_type(r, FmiType::Boolean) || !self.settable_causality(r));
                self.check("fmi2SetBoolean", k, state, status, bad);
            }
            op::SET_STRING => {
                let n = (b.u8() % 2) as usize;
                let r = [self.vr(b)];
                // A field byte picks the text only where there is a choice, so that the sequences
                // of a model with one text decode as before.
                let pick = if self.strings.len() > 1 { b.u8() as usize % self.strings.len() } else { 0 };
                let (text, refused) = &self.strings[pick];
                let text = [text.as_ptr()];
                // SAFETY: arrays of n elements.
                let status = unsafe { fmi2SetString::<M<C>>(c, r.as_ptr(), n, text.as_ptr()) };
                let bad = n > 0 && (!self.of_type(r[0], FmiType::String) || !self.settable_causality(r[0]) || *refused);
                self.check("fmi2SetString", k, state, status, bad);
            }
            op::GET_REAL => {
                let n = (b.u8() % 5) as usize;
                let vrs: Vec<u32> = (0..n).map(|_| self.vr(b)).collect();
                let mut values = vec![f64::NAN; n];
                let null_out = b.u8() % 6 == 1;
                let out = if null_out { null_mut() } else { values.as_mut_ptr() };
                // SAFETY: arrays of n elements, or NULL (refused for n > 0).
                let status = unsafe { fmi2GetReal::<M<C>>(c, vrs.as_ptr(), n, out) };
                let bad = (n > 0 && null_out) || vrs.iter().any(|&r| !self.of_type(r, FmiType::Real));
                self.check("fmi2GetReal", k, state, status, bad);
                if status == OK {
                    for (&r, &v) in vrs.iter().zip(&values) {
                        let infinite = v.is_infinite() && self.var(r).is_some_and(C::may_be_infinite);
                        assert!(v.is_finite() || infinite, "vr {r} = {v} with fmi2OK");
                    }
                }
            }
            op::GET_OTHER => {
                let r = [self.vr(b)];
                let (mut i, mut x, mut s) = ([0], [0], [null()]);
                let which = b.u8() % 3;
                // SAFETY: one element each.
                let (f, ty, status) = unsafe {
                    match which {
                        0 => (
                            "fmi2GetInteger",
                            FmiType::Integer,
                            fmi2GetInteger::<M<C>>(c, r.as_ptr(), 1, i.as_mut_ptr()),
                        ),
                        1 => (
                            "fmi2GetBoolean",
                            FmiType::Boolean,
                            fmi2GetBoolean::<M<C>>(c, r.as_ptr(), 1, x.as_mut_ptr()),
                        ),
                        _ => {
                            ("fmi2GetString", FmiType::String, fmi2GetString::<M<C>>(c, r.as_ptr(), 1, s.as_mut_ptr()))
                        }
                    }
                };
                self.check(f, k, state, status, !self.of_type(r[0], ty));
            }
            op::DO_STEP => {
                let time = self.time(k);
                let cp = match b.u8() % 4 {
                    0 => b.real(),
                    1 => time + 1e-3,
                    _ => time,
                };
                let h = b.pick(&STEPS);
                // SAFETY: live component.
                let status = unsafe { fmi2DoStep::<M<C>>(c, cp, h, b.u8() as i32 % 2) };
                // The FMU accepts a mismatch of 1e-9 relative plus 1e-6 h; twice that must fail.
                let gap = (cp - time).abs();
                let tolerance = 1e-9 * time.abs().max(cp.abs()) + 1e-6 * h;
                let bad = !(h.is_finite() && h > 0.0 && (cp + h).is_finite()) || gap > 2.0 * tolerance;
                self.check("fmi2DoStep", k, state, status, bad);
            }
            op::RUN => {
                let n = b.u8() as usize % 64 + 1;
                let h = b.pick(&STEPS[..6]).min(C::FUZZ_LONGEST_RUN_STEP);
                for _ in 0..n {
                    let t = self.time(k);
                    // SAFETY: live component.
                    let status = unsafe { fmi2DoStep::<M<C>>(c, t, h, 1) };
                    self.check("fmi2DoStep", k, state, status, false);
                    if status != OK && status != WARNING {
                        break;
                    }
                }
            }
            op::SET_DERIVATIVES => {
                let n = (b.u8() % 3) as usize;
                let vrs: Vec<u32> = (0..n).map(|_| self.vr(b)).collect();
                let orders: Vec<i32> = (0..n).map(|_| b.pick(&[1, 1, 1, 0, 2, -1])).collect();
                let values: Vec<f64> = (0..n).map(|_| b.real()).collect();
                let null_orders = b.u8() % 5 == 1;
                let op_ptr = if null_orders { null() } else { orders.as_ptr() };
                // SAFETY: arrays of n elements, or NULL (refused for n > 0).
                let status =
                    unsafe { fmi2SetRealInputDerivatives::<M<C>>(c, vrs.as_ptr(), n, op_ptr, values.as_ptr()) };
                let bad = (n > 0 && null_orders)
                    || orders.iter().any(|&o| o != 1)
                    || values.iter().any(|v| !v.is_finite())
                    || vrs.iter().any(|r| !self.derivatives.contains(r));
                self.check("fmi2SetRealInputDerivatives", k, state, status, bad);
            }
            op::GET_STATE => {
                let existing = if b.u8().is_multiple_of(3) { self.handle(b) } else { None };
                let mut slot = existing.map_or(null_mut(), |i| self.handles[i].ptr);
                let owned = slot.is_null() || self.live(slot, k).is_some();
                // SAFETY: a slot for the state; a non-NULL one is checked by address by the FMU.
                let status = unsafe { fmi2GetFMUstate::<M<C>>(c, &mut slot) };
                self.check("fmi2GetFMUstate", k, state, status, !owned);
                if status == OK {
                    self.record(slot, k, state);
                }
            }
            op::SET_STATE => {
                let (ptr, expected) = match b.u8() % 6 {
                    0 => (null_mut(), None),
                    1 => ((0x1000 + 8 * b.u8() as usize) as fmi2FMUstate, None),
                    _ => match self.handle(b) {
                        Some(i) => {
                            let ptr = self.handles[i].ptr;
                            (ptr, self.live(ptr, k).map(|j| self.handles[j].state))
                        }
                        None => (null_mut(), None),
                    },
                };
                // SAFETY: the FMU checks the pointer by address before using it.
                let status = unsafe { fmi2SetFMUstate::<M<C>>(c, ptr) };
                self.check("fmi2SetFMUstate", k, state, status, expected.is_none());
                if let Some(restored) = expected.filter(|_| status == OK) {
                    self.set_state(k, restored);
                }
            }
            op::FREE_STATE => {
                if let Some(i) = self.handle(b) {
                    let ptr = self.handles[i].ptr;
                    let mut slot = ptr;
                    let owned = self.live(ptr, k);
                    // SAFETY: a slot holding a pointer the FMU checks by address.
                    let status = unsafe { fmi2FreeFMUstate::<M<C>>(c, &mut slot) };
                    self.check("fmi2FreeFMUstate", k, state, status, owned.is_none() && !ptr.is_null());
                    if let Some(j) = owned.filter(|_| status == OK) {
                        assert!(slot.is_null(), "the freed state's slot is cleared");
                        self.handles[j].live = false;
                    }
                }
            }
            op::SERIALIZE => {
                if let Some(i) = self.handle(b) {
                    let h = self.handles[i];
                    let owned = self.live(h.ptr, k).is_some();
                    let h = self.live(h.ptr, k).map_or(h, |j| self.handles[j]);
                    let mut size = 0usize;
                    // SAFETY: the FMU checks the state by address; a slot for the size.
                    let status = unsafe { fmi2SerializedFMUstateSize::<M<C>>(c, h.ptr, &mut size) };
                    self.check("fmi2SerializedFMUstateSize", k, state, status, !owned);
                    let offset = b.pick(&[0isize, 0, 0, -1, 1]);
                    let wrong = offset != 0;
                    let len = (size as isize + offset).max(0) as usize;
                    let mut bytes = vec![0u8; len];
                    // SAFETY: a buffer of `len` bytes; the FMU writes only with len equal to the size.
                    let status =
                        unsafe { fmi2SerializeFMUstate::<M<C>>(c, h.ptr, bytes.as_mut_ptr() as *mut fmi2Byte, len) };
                    self.check("fmi2SerializeFMUstate", k, state, status, !owned || wrong);
                    if status == OK {
                        self.buffers.push((bytes, h.state));
                    }
                }
            }
            op::DESERIALIZE => self.op_deserialize(k, state, b),
            op::DEBUG_LOGGING => {
                let on = b.u8() as i32 % 3;
                let categories = [c"logEvents".as_ptr(), c"logStatusWarning".as_ptr(), c"logStatusError".as_ptr()];
                let unknown = [c"logEverything".as_ptr()];
                let with_null = [c"logEvents".as_ptr(), null()];
                // SAFETY: arrays of the given counts, or NULL (refused for a count above 0).
                let (status, bad) = unsafe {
                    match b.u8() % 5 {
                        0 => (fmi2SetDebugLogging::<M<C>>(c, on, 0, null()), false),
                        1 => (fmi2SetDebugLogging::<M<C>>(c, on, (b.u8() % 4) as usize, categories.as_ptr()), false),
                        2 => (fmi2SetDebugLogging::<M<C>>(c, on, 1, unknown.as_ptr()), true),
                        3 => (fmi2SetDebugLogging::<M<C>>(c, on, 2, with_null.as_ptr()), true),
                        _ => (fmi2SetDebugLogging::<M<C>>(c, on, 3, null()), true),
                    }
                };
                self.check("fmi2SetDebugLogging", k, state, status, bad);
            }
            op::STATUS => {
                let kind = b.u8() as u32 % 5;
                let null_value = b.u8() % 4 == 1;
                let (mut s, mut x, mut i, mut f, mut t) = (OK, 0.0, 0, 0, null());
                // SAFETY: one value each, or NULL.
                let (name, status) = unsafe {
                    match b.u8() % 5 {
                        0 => (
                            "fmi2GetStatus",
                            fmi2GetStatus::<M<C>>(c, kind, if null_value { null_mut() } else { &mut s }),
                        ),
                        1 => (
                            "fmi2GetRealStatus",
                            fmi2GetRealStatus::<M<C>>(c, kind, if null_value { null_mut() } else { &mut x }),
                        ),
                        2 => ("fmi2GetIntegerStatus", fmi2GetIntegerStatus::<M<C>>(c, kind, &mut i)),
                        3 => {
                            let v = if null_value { null_mut() } else { &mut f };
                            ("fmi2GetBooleanStatus", fmi2GetBooleanStatus::<M<C>>(c, kind, v))
                        }
                        _ => ("fmi2GetStringStatus", fmi2GetStringStatus::<M<C>>(c, kind, &mut t)),
                    }
                };
                // Only the integer and string statuses never exist: Discard, never OK.
                let never = matches!(name, "fmi2GetIntegerStatus" | "fmi2GetStringStatus");
                self.check(name, k, state, status, false);
                assert!(!(never && status == OK), "{name}: OK");
                if status == OK {
                    assert!(x.is_finite(), "{name}: {x}");
                }
            }
            op::UNSUPPORTED => {
                // SAFETY: NULL arrays with counts of 0; the FMU refuses the call before any use.
                let status = unsafe {
                    match b.u8() % 13 {
                        0 => fmi2GetDirectionalDerivative::<M<C>>(c, null(), 0, null(), 0, null(), null_mut()),
                        1 => fmi2GetRealOutputDerivatives::<M<C>>(c, null(), 0, null(), null_mut()),
                        2 => fmi2CancelStep::<M<C>>(c),
                        3 => fmi2EnterEventMode::<M<C>>(c),
                        4 => fmi2NewDiscreteStates::<M<C>>(c, null_mut()),
                        5 => fmi2EnterContinuousTimeMode::<M<C>>(c),
                        6 => fmi2CompletedIntegratorStep::<M<C>>(c, 0, null_mut(), null_mut()),
                        7 => fmi2SetTime::<M<C>>(c, 0.0),
                        8 => fmi2SetContinuousStates::<M<C>>(c, null(), 0),
                        9 => fmi2GetDerivatives::<M<C>>(c, null_mut(), 0),
                        10 => fmi2GetEventIndicators::<M<C>>(c, null_mut(), 0),
                        11 => fmi2GetContinuousStates::<M<C>>(c, null_mut(), 0),
                        _ => fmi2GetNominalsOfContinuousStates::<M<C>>(c, null_mut(), 0),
                    }
                };
                self.check("unsupported", k, FmiState::Instantiated, status, true);
            }
            _ => unreachable!(),
        }
        self.check_values(k);
    }

    fn op_instantiate(&mut self, k: usize, b: &mut Bytes) {
        let variant = b.u8() % 10;
        let callbacks = log_capture::callbacks();
        let no_logger = fmi2CallbackFunctions { logger: None, ..callbacks };
        let g = CString::new(C::guid()).unwrap();
        let name = CString::new("fuzz").unwrap();
        let (n, guid, functions, kind): (fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Type) = match variant
        {
            4 => (name.as_ptr(), c"{not-this-fmu}".as_ptr(), &callbacks, fmi2Type_fmi2CoSimulation),
            5 => (null(), g.as_ptr(), &callbacks, fmi2Type_fmi2CoSimulation),
            6 => (c"".as_ptr(), g.as_ptr(), &callbacks, fmi2Type_fmi2CoSimulation),
            7 => (name.as_ptr(), g.as_ptr(), null(), fmi2Type_fmi2CoSimulation),
            8 => (name.as_ptr(), g.as_ptr(), &callbacks, fmi2Type_fmi2ModelExchange),
            9 => (name.as_ptr(), g.as_ptr(), &no_logger, fmi2Type_fmi2CoSimulation),
            _ => {
                self.instantiate(k, variant.is_multiple_of(2));
                take_messages();
                return;
            }
        };
        // SAFETY: NULL or valid strings and callbacks, all outliving the call.
        let c = unsafe { fmi2Instantiate::<M<C>>(n, kind, guid, null(), functions, 0, 1) };
        if !c.is_null() {
            // SAFETY: live component, freed once.
            unsafe { fmi2FreeInstance::<M<C>>(c) };
            panic!("fmi2Instantiate accepted invalid arguments (variant {variant})");
        }
        take_messages();
    }

    fn op_deserialize(&mut self, k: usize, state: FmiState, b: &mut Bytes) {
        let c = self.c(k);
        let corruption = b.u8() % 8;
        let (mut bytes, held) = match self.buffers.len() {
            0 => (Vec::new(), FmiState::Instantiated),
            n => self.buffers[b.u8() as usize % n].clone(),
        };
        let intact = !bytes.is_empty();
        let mut must_fail = !intact;
        let mut held = held;
        match corruption {
            1 if intact => {
                bytes.truncate(b.u8() as usize % bytes.len());
                must_fail = true;
            }
            2 if intact => {
                let at = (b.u8() as usize * 257 + b.u8() as usize) % bytes.len();
                bytes[at] ^= 1 << (b.u8() % 8);
                must_fail = true;
            }
            3 => {
                bytes = (0..b.u8() as usize * 4).map(|i| b.u8().wrapping_add(i as u8)).collect();
                must_fail = true;
            }
            4 if intact => {
                bytes = forge(&bytes, |p| p["state"] = "Error".into());
                held = FmiState::Error;
            }
            5 if intact => {
                bytes = forge(&bytes, |p| p["guid"] = "{another-fmu}".into());
                must_fail = true;
            }
            6 | 7 if intact => {
                // A model-specific edit of the content.
                bytes = forge(&bytes, |p| must_fail = C::fuzz_edit(corruption - 6, b, p));
            }
            _ => {}
        }
        let into_existing = b.u8().is_multiple_of(3);
        let existing = if into_existing { self.handle(b) } else { None };
        let mut slot = existing.map_or(null_mut(), |i| self.handles[i].ptr);
        // SAFETY: a buffer of bytes.len() bytes and a slot the FMU checks by address.
        let status =
            unsafe { fmi2DeSerializeFMUstate::<M<C>>(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut slot) };
        self.check("fmi2DeSerializeFMUstate", k, state, status, must_fail);
        if status == OK {
            self.record(slot, k, held);
            if corruption == 4 {
                self.buffers.push((bytes, held));
            }
        }
    }
}

/// Runs one call sequence; panics on a broken invariant.
pub fn run<C: Conformance>(data: &[u8]) {
    let mut driver = Driver::<C>::new();
    let mut b = Bytes { data, at: 0, reals: C::fuzz_reals() };
    while !b.done() {
        driver.op(&mut b);
    }
    // Free both instances: their FMU states go with them (checked for leaks under ASan).
    driver.free(0);
    driver.free(1);
    take_messages();
}

fn hex(data: &[u8]) -> String {
    data.iter().map(|b| format!("{b:02x}")).collect()
}

/// Random call sequences (proptest), each run by [`run`]; failures are kept in
/// `<source_file>.proptest-regressions` (with the extension replaced).
pub fn random_call_sequences<C: Conformance>(source_file: &'static str) {
    let budget = std::env::var("FUZZ_SECONDS").ok().and_then(|s| s.parse::<f64>().ok());
    // 2048 sequences take a few seconds; PROPTEST_CASES overrides it. With a time budget, batches
    // of 128 run until it is spent.
    let cases = match budget {
        Some(_) => 128,
        None => std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(2048),
    };
    let config = Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        source_file: Some(source_file),
        ..Config::default()
    };
    let strategy = proptest::collection::vec(proptest::num::u8::ANY, 0..400);
    let start = Instant::now();
    let mut sequences = 0u64;
    loop {
        let mut runner = TestRunner::new(config.clone());
        let result = runner.run(&strategy, |data| {
            let outcome = std::panic::catch_unwind(|| run::<C>(&data));
            outcome.map_err(|e| {
                let why = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                TestCaseError::fail(format!("{why}\nsequence (hex): {}", hex(&data)))
            })
        });
        if let Err(e) = result {
            panic!("{e}");
        }
        sequences += config.cases as u64;
        match budget {
            Some(seconds) if start.elapsed().as_secs_f64() < seconds => {}
            _ => break,
        }
    }
    eprintln!("fuzz: {sequences} sequences in {:.1} s", start.elapsed().as_secs_f64());
    if std::env::var_os("FUZZ_STATS").is_some() {
        SEEN.with(|s| s.borrow().iter().for_each(|((f, status), n)| eprintln!("{f:32} {status} {n:8}")));
    }
    // Random bytes do reach a stepping instance (a vacuous harness would pass everything).
    if cases >= 256 {
        assert!(seen("fmi2DoStep", OK) > 0 && seen("fmi2SetFMUstate", OK) > 0);
    }
}

/// Replays every `*.bin` file in `dir` (one call sequence each), in name order; returns how
/// many there were.
pub fn replay_corpus<C: Conformance>(dir: &std::path::Path) -> usize {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bin"))
        .collect();
    files.sort();
    for path in &files {
        let data = std::fs::read(path).unwrap();
        let outcome = std::panic::catch_unwind(|| run::<C>(&data));
        assert!(outcome.is_ok(), "{} failed", path.display());
    }
    files.len()
}
