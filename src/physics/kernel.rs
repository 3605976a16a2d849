//! The per-step arithmetic over all modes.
//!
//! The state is held in the contact frame: y = z e^{-i n theta0}, y' = z' e^{-i n theta0}, with z
//! the rotating-frame state of Eq. 11 and theta0 = phi0 - Theta the contact angle seen from the
//! ring. The contact load is then constant over a step, and one step of mode n (see
//! [`super::propagator`]) is
//!
//! ```text
//! y+  = e^{i n Omega h} (T00 y + T01 y') + H0 Q + R0 dQ
//! y'+ = e^{i n Omega h} (T10 y + T11 y') + H1 Q + R1 dQ,   Q = kappa_n (F_t + i n f)
//! ```
//!
//! with kappa_n = 1/(pi r) (1/(2 pi r) for n = 0) and dQ the change of Q over the step
//! (first-order hold). The rotation factor is folded into the cached transition, and the hold and
//! ramp columns are stored per unit F_t and per unit f. The contact-point outputs are summed in
//! the same pass.
//!
//! Modes are stored [`LANES`] to a block, real and imaginary parts in separate lanes, and the
//! lanes are computed as SSE2 vectors (`wide::f64x2`, the baseline x86-64 target without
//! `-C target-cpu`). Padding modes stay at rest.

use num_complex::Complex64;
use wide::f64x2;

type C = Complex64;

/// Modes per block.
pub(crate) const LANES: usize = 2;
type Lane = f64x2;

#[inline(always)]
fn scale(a: Lane, s: f64) -> Lane {
    a * f64x2::splat(s)
}

/// (a_re + i a_im)(b_re + i b_im), lane by lane.
#[inline(always)]
fn cmul(a_re: Lane, a_im: Lane, b_re: Lane, b_im: Lane) -> (Lane, Lane) {
    (a_re * b_re - a_im * b_im, a_re * b_im + a_im * b_re)
}

/// Sets lane k of a vector.
fn set_lane(vector: &mut Lane, k: usize, value: f64) {
    let mut lanes = vector.to_array();
    lanes[k] = value;
    *vector = f64x2::from(lanes);
}

/// y and y' of [`LANES`] modes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct StateBlock {
    y_re: Lane,
    y_im: Lane,
    u_re: Lane,
    u_im: Lane,
}

/// (y, y') of every mode.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ModalState {
    blocks: Vec<StateBlock>,
    modes: usize,
}

fn block_count(modes: usize) -> usize {
    modes.div_ceil(LANES)
}

impl ModalState {
    pub fn zeros(modes: usize) -> Self {
        Self { blocks: vec![StateBlock::default(); block_count(modes)], modes }
    }

    /// Number of modes (n = 0..len).
    pub fn len(&self) -> usize {
        self.modes
    }

    pub fn y(&self, n: usize) -> C {
        let (b, k) = (&self.blocks[n / LANES], n % LANES);
        C::new(b.y_re.to_array()[k], b.y_im.to_array()[k])
    }

    pub fn y_dot(&self, n: usize) -> C {
        let (b, k) = (&self.blocks[n / LANES], n % LANES);
        C::new(b.u_re.to_array()[k], b.u_im.to_array()[k])
    }

    pub fn set(&mut self, n: usize, y: C, y_dot: C) {
        assert!(n < self.modes, "mode {n} of {}", self.modes);
        let (b, k) = (&mut self.blocks[n / LANES], n % LANES);
        set_lane(&mut b.y_re, k, y.re);
        set_lane(&mut b.y_im, k, y.im);
        set_lane(&mut b.u_re, k, y_dot.re);
        set_lane(&mut b.u_im, k, y_dot.im);
    }

    pub fn fill_zero(&mut self) {
        self.blocks.fill(StateBlock::default());
    }
}

/// The response of (y, y') to one input, per unit of it: Re and Im in y, then in y'.
type InputColumn = [Lane; 4];

/// The step coefficients of [`LANES`] modes.
#[derive(Clone, Copy, Debug, Default)]
struct StepBlock {
    /// e^{i n Omega h} T: re and im of T00, T01, T10, T11.
    transition: [Lane; 8],
    tangential_hold: InputColumn,
    radial_hold: InputColumn,
}

#[derive(Clone, Copy, Debug, Default)]
struct RampBlock {
    tangential: InputColumn,
    radial: InputColumn,
}

/// The cached discrete propagator of every mode for one (h, Omega), in the contact frame.
#[derive(Clone, Debug, Default)]
pub(crate) struct StepTable {
    blocks: Vec<StepBlock>,
    ramps: Vec<RampBlock>,
    /// Hold and ramp of mode n = 1 per unit modal load (y, y'), for the hub-acceleration load.
    hub_hold: [C; 2],
    hub_ramp: [C; 2],
}

fn set_column(column: &mut InputColumn, k: usize, to_y: C, to_y_dot: C) {
    for (lane, value) in column.iter_mut().zip([to_y.re, to_y.im, to_y_dot.re, to_y_dot.im]) {
        set_lane(lane, k, value);
    }
}

impl StepTable {
    pub fn zeros(modes: usize) -> Self {
        let count = block_count(modes);
        Self {
            blocks: vec![StepBlock::default(); count],
            ramps: vec![RampBlock::default(); count],
            hub_hold: [C::new(0.0, 0.0); 2],
            hub_ramp: [C::new(0.0, 0.0); 2],
        }
    }

    /// Mode n's entries: `rotation` = e^{i n Omega h}; `tangential` and `radial` are the modal
    /// loads per unit F_t and per unit f (kappa_n and i kappa_n n).
    pub fn set(&mut self, n: usize, step: &super::propagator::ModeStep, rotation: C, tangential: C, radial: C) {
        let (b, k) = (n / LANES, n % LANES);
        let block = &mut self.blocks[b];
        for (entry, value) in [(0, 0), (0, 1), (1, 0), (1, 1)].into_iter().enumerate() {
            let t = rotation * step.transition[value];
            set_lane(&mut block.transition[2 * entry], k, t.re);
            set_lane(&mut block.transition[2 * entry + 1], k, t.im);
        }
        let (hold, ramp) = (&step.hold, &step.ramp);
        set_column(&mut block.tangential_hold, k, hold[0] * tangential, hold[1] * tangential);
        set_column(&mut block.radial_hold, k, hold[0] * radial, hold[1] * radial);
        let ramp_block = &mut self.ramps[b];
        set_column(&mut ramp_block.tangential, k, ramp[0] * tangential, ramp[1] * tangential);
        set_column(&mut ramp_block.radial, k, ramp[0] * radial, ramp[1] * radial);
        if n == 1 {
            self.hub_hold = [hold[0], hold[1]];
            self.hub_ramp = [ramp[0], ramp[1]];
        }
    }
}

/// Contact-point output weights of [`LANES`] modes: w = sum w_y Im y, v = sum Re y,
/// dw = sum (d_re Re y + d_im Im y + d'_re Re y' + d'_im Im y').
#[derive(Clone, Copy, Debug, Default)]
struct OutputBlock {
    w_y: Lane,
    /// d_re, d_im, d'_re, d'_im.
    dw: [Lane; 4],
}

/// The weights of the contact-point outputs at one ring speed.
#[derive(Clone, Debug, Default)]
pub(crate) struct OutputTable {
    blocks: Vec<OutputBlock>,
}

impl OutputTable {
    pub fn zeros(modes: usize) -> Self {
        Self { blocks: vec![OutputBlock::default(); block_count(modes)] }
    }

    /// Mode n with dz/dt = rate_y z + rate_y_dot z' (row 0 of its generator) at ring speed
    /// `omega`: w = -n Im y, dw = -n Im(rate_y y + rate_y_dot y' + i n Omega y).
    pub fn set(&mut self, n: usize, rate_y: C, rate_y_dot: C, omega: f64) {
        let (block, k, nf) = (&mut self.blocks[n / LANES], n % LANES, n as f64);
        set_lane(&mut block.w_y, k, -nf);
        set_lane(&mut block.dw[0], k, -nf * (rate_y.im + nf * omega));
        set_lane(&mut block.dw[1], k, -nf * rate_y.re);
        set_lane(&mut block.dw[2], k, -nf * rate_y_dot.im);
        set_lane(&mut block.dw[3], k, -nf * rate_y_dot.re);
    }
}

/// The contact loads held over a step (and their change over it), and the hub-acceleration
/// modal load on n = 1 (contact frame).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepLoads {
    pub tangential: f64,
    pub radial: f64,
    pub tangential_change: f64,
    pub radial_change: f64,
    pub hub: C,
    pub hub_change: C,
}

/// Contact-point outputs, and `finite`: false if a new state value is not finite (y' is checked
/// directly; y through w and v, since each Im y_n enters w with weight -n, 0 * NaN included, and
/// each Re y_n enters v) or if w or v overflows.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepSums {
    pub w: f64,
    pub v: f64,
    pub dw: f64,
    pub finite: bool,
}

#[derive(Clone, Copy, Default)]
struct Accumulators {
    w: Lane,
    v: Lane,
    dw: Lane,
}

impl Accumulators {
    #[inline(always)]
    fn add(&mut self, s: &StateBlock, o: &OutputBlock) {
        self.w += o.w_y * s.y_im;
        self.v += s.y_re;
        self.dw += (o.dw[0] * s.y_re + o.dw[1] * s.y_im) + (o.dw[2] * s.u_re + o.dw[3] * s.u_im);
    }

    fn total(&self) -> (f64, f64, f64) {
        let sum = |x: Lane| x.to_array().iter().sum();
        (sum(self.w), sum(self.v), sum(self.dw))
    }
}

/// column * input added to a state block.
#[inline(always)]
fn add_input(s: &mut StateBlock, column: &InputColumn, input: f64) {
    let input = f64x2::splat(input);
    s.y_re += column[0] * input;
    s.y_im += column[1] * input;
    s.u_re += column[2] * input;
    s.u_im += column[3] * input;
}

/// One step of every mode from `state` into `next`, with the contact-point outputs of `next`.
/// If `finite` is false, `next` holds a non-finite value and must not be used.
pub(crate) fn advance(
    state: &ModalState,
    next: &mut ModalState,
    table: &StepTable,
    outputs: &OutputTable,
    loads: &StepLoads,
) -> StepSums {
    if loads.tangential_change != 0.0 || loads.radial_change != 0.0 || loads.hub_change != C::new(0.0, 0.0) {
        advance_modes::<true>(state, next, table, outputs, loads)
    } else {
        advance_modes::<false>(state, next, table, outputs, loads)
    }
}

/// [`advance`], with the ramp terms compiled in or out. Non-finite rates are caught by summing
/// x * 0 (NaN exactly for NaN and infinite x) in the same pass.
fn advance_modes<const RAMP: bool>(
    state: &ModalState,
    next: &mut ModalState,
    table: &StepTable,
    outputs: &OutputTable,
    loads: &StepLoads,
) -> StepSums {
    let count = state.blocks.len();
    let (old, new) = (&state.blocks[..count], &mut next.blocks[..count]);
    let (steps, ramps, weights) = (&table.blocks[..count], &table.ramps[..count], &outputs.blocks[..count]);
    let mut sums = Accumulators::default();
    let mut check = f64x2::ZERO;
    for b in 0..count {
        let (s, t) = (&old[b], &steps[b].transition);
        let (a_re, a_im) = cmul(t[0], t[1], s.y_re, s.y_im);
        let (b_re, b_im) = cmul(t[2], t[3], s.u_re, s.u_im);
        let (c_re, c_im) = cmul(t[4], t[5], s.y_re, s.y_im);
        let (d_re, d_im) = cmul(t[6], t[7], s.u_re, s.u_im);
        let mut n = StateBlock { y_re: a_re + b_re, y_im: a_im + b_im, u_re: c_re + d_re, u_im: c_im + d_im };
        add_input(&mut n, &steps[b].tangential_hold, loads.tangential);
        add_input(&mut n, &steps[b].radial_hold, loads.radial);
        if RAMP {
            add_input(&mut n, &ramps[b].tangential, loads.tangential_change);
            add_input(&mut n, &ramps[b].radial, loads.radial_change);
        }
        if b == 0 {
            add_hub_load(&mut n, table, loads, RAMP);
        }
        check += scale(n.u_re, 0.0) + scale(n.u_im, 0.0);
        sums.add(&n, &weights[b]);
        new[b] = n;
    }
    let (w, v, dw) = sums.total();
    StepSums { w, v, dw, finite: check.to_array().iter().sum::<f64>() == 0.0 && w.is_finite() && v.is_finite() }
}

/// The hub-acceleration load on mode n = 1 (lane 1 of block 0).
fn add_hub_load(block: &mut StateBlock, table: &StepTable, loads: &StepLoads, ramp: bool) {
    const { assert!(LANES >= 2) };
    let mut y = table.hub_hold[0] * loads.hub;
    let mut y_dot = table.hub_hold[1] * loads.hub;
    if ramp {
        y += table.hub_ramp[0] * loads.hub_change;
        y_dot += table.hub_ramp[1] * loads.hub_change;
    }
    let lane_1 = |value: f64| f64x2::from([0.0, value]);
    block.y_re += lane_1(y.re);
    block.y_im += lane_1(y.im);
    block.u_re += lane_1(y_dot.re);
    block.u_im += lane_1(y_dot.im);
}

/// The contact-point outputs (w, v, dw) of a state, summed as [`advance`] sums them.
pub(crate) fn contact_sums(state: &ModalState, outputs: &OutputTable) -> (f64, f64, f64) {
    let mut sums = Accumulators::default();
    for (s, o) in state.blocks.iter().zip(&outputs.blocks) {
        sums.add(s, o);
    }
    sums.total()
}

/// -sum n Im(y_n rotor^n): the radial displacement where rotor = e^{i (phi0 - angle)}, by Horner's
/// rule on the polynomial with coefficients n y_n.
pub(crate) fn radial_displacement(state: &ModalState, rotor: C) -> f64 {
    let mut sum = C::new(0.0, 0.0);
    for n in (1..state.len()).rev() {
        sum = sum * rotor + state.y(n) * n as f64;
    }
    -(sum * rotor).im
}

/// [`radial_displacement`] for up to [`PROFILE_CHUNK`] rotors at once: the Horner chains of the
/// angles are interleaved, so that they do not wait on each other.
pub(crate) fn radial_displacements(state: &ModalState, rotors: &[C], out: &mut [f64]) {
    for (rotors, out) in rotors.chunks(PROFILE_CHUNK).zip(out.chunks_mut(PROFILE_CHUNK)) {
        let mut sums = [C::new(0.0, 0.0); PROFILE_CHUNK];
        for n in (1..state.len()).rev() {
            let coefficient = state.y(n) * n as f64;
            for (sum, rotor) in sums.iter_mut().zip(rotors) {
                *sum = *sum * rotor + coefficient;
            }
        }
        for ((w, sum), rotor) in out.iter_mut().zip(sums).zip(rotors) {
            *w = -(sum * rotor).im;
        }
    }
}

/// Angles evaluated together by [`radial_displacements`].
pub(crate) const PROFILE_CHUNK: usize = 8;

#[cfg(test)]
mod tests {
    use super::*;

    /// A table whose step copies the state, with zero inputs and unit output weights.
    fn identity(modes: usize) -> (StepTable, OutputTable) {
        let mut table = StepTable::zeros(modes);
        let mut outputs = OutputTable::zeros(modes);
        for b in &mut table.blocks {
            b.transition[0] = f64x2::splat(1.0);
            b.transition[6] = f64x2::splat(1.0);
        }
        for n in 0..modes {
            outputs.set(n, C::new(0.0, 0.0), C::new(1.0, 0.0), 0.0);
        }
        (table, outputs)
    }

    #[test]
    fn non_finite_values_are_caught_in_every_component() {
        for modes in [1, 2, 3, 7, 31] {
            let (table, outputs) = identity(modes);
            for bad in 0..modes {
                for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    for component in 0..4 {
                        let mut state = ModalState::zeros(modes);
                        let mut parts = [0.0; 4];
                        parts[component] = value;
                        state.set(bad, C::new(parts[0], parts[1]), C::new(parts[2], parts[3]));
                        let mut next = ModalState::zeros(modes);
                        let sums = advance(&state, &mut next, &table, &outputs, &StepLoads::default());
                        assert!(!sums.finite, "modes {modes}, mode {bad}, component {component}: {value}");
                    }
                }
            }
            let mut state = ModalState::zeros(modes);
            for n in 0..modes {
                state.set(n, C::new(1e300, -1e300), C::new(-1e300, 1e300));
            }
            let mut next = ModalState::zeros(modes);
            assert!(advance(&state, &mut next, &table, &outputs, &StepLoads::default()).finite);
            assert_eq!(next, state);
        }
    }

    #[test]
    fn step_sums_equal_the_sums_of_the_new_state() {
        // The fused sums and contact_sums add in the same order: equal to the bit.
        let modes = 31;
        let (table, mut outputs) = identity(modes);
        let mut state = ModalState::zeros(modes);
        for n in 0..modes {
            let x = n as f64;
            state.set(n, C::new(x.sin(), x.cos()), C::new((2.0 * x).cos(), 0.3 * x));
            outputs.set(n, C::new(-x, 0.5), C::new(1.0, 0.1 * x), 200.0);
        }
        let mut next = ModalState::zeros(modes);
        let sums = advance(&state, &mut next, &table, &outputs, &StepLoads::default());
        assert_eq!((sums.w, sums.v, sums.dw), contact_sums(&next, &outputs));
        let direct_w: f64 = (0..modes).map(|n| -(n as f64) * state.y(n).im).sum();
        assert!((sums.w - direct_w).abs() < 1e-12 * direct_w.abs().max(1.0));
    }

    #[test]
    fn horner_sum_matches_direct_evaluation() {
        // 500 modes of unit size: the two orders of summation agree to rounding (~1e-10 of the
        // sum of |n y_n| = 1.25e5).
        let modes = 501;
        let mut state = ModalState::zeros(modes);
        for n in 0..modes {
            state.set(n, C::new((0.37 * n as f64).cos(), (0.91 * n as f64).sin()), C::new(0.0, 0.0));
        }
        for angle in [0.0, 0.3, 2.0, -1.1] {
            let rotor = C::from_polar(1.0, angle);
            let direct: f64 =
                (0..modes).map(|n| -(state.y(n) * C::from_polar(1.0, angle * n as f64)).im * n as f64).sum();
            let horner = radial_displacement(&state, rotor);
            assert!((horner - direct).abs() < 1e-8, "angle {angle}: {horner} vs {direct}");
        }
        // The interleaved chains do the same arithmetic per angle: equal to the bit, for a count
        // of angles that is not a multiple of the chunk.
        let rotors: Vec<C> = (0..19).map(|k| C::from_polar(1.0, 0.1 + 0.3 * k as f64)).collect();
        let mut batch = vec![0.0; rotors.len()];
        radial_displacements(&state, &rotors, &mut batch);
        for (w, rotor) in batch.iter().zip(&rotors) {
            assert_eq!(*w, radial_displacement(&state, *rotor));
        }
    }
}
