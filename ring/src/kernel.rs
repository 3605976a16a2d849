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
//! Where the generator of a mode n >= 2 has well separated eigenvalues s_1, s_2 with
//! eigenvectors (1, nu_1), (1, nu_2), the mode is held in its eigencoordinates instead (a
//! [`Basis`]): y = q1 + q2, y' = nu_1 q1 + nu_2 q2. The transition is then diagonal,
//! q_k+ = e^{i n Omega h} e^{s_k h} q_k + (inputs), half the arithmetic of the full 2x2 update.
//! Modes n = 0, 1 (which carry the hub load and the axle outputs) are always held as (y, y').
//!
//! Modes are stored [`LANES`] to a block, real and imaginary parts in separate lanes. A block all
//! of whose modes are in eigencoordinates takes the diagonal update; any other (block 0, and
//! blocks with a mode near critical damping) the full 2x2 update, where an eigencoordinate lane
//! has the transition diag(mu_1, mu_2). Padding modes stay at rest.
//!
//! Two compiled variants of the kernel exist ([`KernelVariant`]): the baseline x86-64 (SSE2,
//! `wide::f64x4` as two SSE2 halves) and x86-64-v3 (AVX2 with FMA: 256-bit lanes and fused
//! multiply-adds), chosen once per process from the CPU and [`KERNEL_VARIABLE`] (`multiversion`
//! does the dispatch, [`mod@v3`]). They do the same operations in the same order and differ only
//! by the rounding of the fused multiply-adds (docs/performance.md, "Kernel variants").

use num_complex::Complex64;
use std::ops::{Add, AddAssign, Mul, Sub};
use std::sync::OnceLock;

type C = Complex64;

/// Modes per block.
pub(crate) const LANES: usize = 4;
const _: () = assert!(LANES == 4, "Fused is written out for four lanes");

/// One number of each of a block's [`LANES`] modes, aligned for 256-bit loads.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct Lane([f64; LANES]);

impl Lane {
    const fn splat(value: f64) -> Self {
        Self([value; LANES])
    }

    fn get(&self, k: usize) -> f64 {
        self.0[k]
    }

    fn set(&mut self, k: usize, value: f64) {
        self.0[k] = value;
    }
}

/// A compiled variant of the step kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum KernelVariant {
    /// Baseline x86-64 (SSE2), on every x86-64 CPU: bitwise reproducible across machines.
    Baseline,
    /// x86-64-v3: AVX2 with FMA (256-bit lanes, fused multiply-adds), where the CPU has them.
    Wide,
}

impl KernelVariant {
    /// Whether this CPU can run the variant.
    pub fn is_available(self) -> bool {
        match self {
            KernelVariant::Baseline => true,
            KernelVariant::Wide => wide_is_available(),
        }
    }
}

fn wide_is_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The environment variable that chooses the kernel variant: `baseline` forces the baseline
/// kernel (bitwise reproducible across machines), `wide` or `auto` (or unset) takes the wide one
/// where the CPU has AVX2 and FMA. Read once per process.
pub const KERNEL_VARIABLE: &str = "REF_TIRE_KERNEL";

/// The process's kernel variant and why it was chosen.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KernelSelection {
    pub variant: KernelVariant,
    /// E.g. "REF_TIRE_KERNEL is unset and the CPU has AVX2 and FMA".
    pub reason: String,
}

/// The kernel variant new tires use: from [`KERNEL_VARIABLE`] and the CPU, decided once per
/// process. An unknown value of the variable selects the baseline kernel (and says so in the
/// reason).
pub fn kernel_selection() -> &'static KernelSelection {
    static SELECTION: OnceLock<KernelSelection> = OnceLock::new();
    SELECTION.get_or_init(|| select(std::env::var(KERNEL_VARIABLE).ok().as_deref(), wide_is_available()))
}

/// [`kernel_selection`]'s variant.
pub fn kernel_variant() -> KernelVariant {
    kernel_selection().variant
}

fn select(setting: Option<&str>, wide: bool) -> KernelSelection {
    use KernelVariant::{Baseline, Wide};
    let cpu = if wide { "the CPU has AVX2 and FMA" } else { "the CPU lacks AVX2 or FMA" };
    let (variant, reason) = match setting.map(str::trim) {
        None | Some("") => (if wide { Wide } else { Baseline }, format!("{KERNEL_VARIABLE} is unset and {cpu}")),
        Some(s) if s.eq_ignore_ascii_case("auto") || s.eq_ignore_ascii_case("wide") => {
            (if wide { Wide } else { Baseline }, format!("{KERNEL_VARIABLE} = {s} and {cpu}"))
        }
        Some(s) if s.eq_ignore_ascii_case("baseline") => (Baseline, format!("{KERNEL_VARIABLE} = {s}")),
        Some(s) => (
            Baseline,
            format!("{KERNEL_VARIABLE} = '{s}' is none of baseline, wide, auto: the baseline kernel is used"),
        ),
    };
    KernelSelection { variant, reason }
}

/// The lane arithmetic of a kernel variant: [`Self::WIDTH`] numbers at a time, a block's
/// [`LANES`] in [`Self::PARTS`] vectors.
trait Vector: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + AddAssign {
    /// Lanes per vector.
    const WIDTH: usize;
    /// Vectors per block.
    const PARTS: usize = LANES / Self::WIDTH;
    /// Lanes `part * WIDTH ..` of `lane`.
    fn load(lane: &Lane, part: usize) -> Self;
    fn store(self, lane: &mut Lane, part: usize);
    fn splat(value: f64) -> Self;
    /// self b + c (fused in the wide variant).
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// c - self b (fused in the wide variant).
    fn neg_mul_add(self, b: Self, c: Self) -> Self;
}

/// [`Vector`]'s splat and its multiply-adds, unfused (a * b + c, two roundings), for a `wide` type.
macro_rules! unfused_arithmetic {
    ($wide:ty) => {
        #[inline(always)]
        fn splat(value: f64) -> Self {
            <$wide>::splat(value)
        }
        #[inline(always)]
        fn mul_add(self, b: Self, c: Self) -> Self {
            self * b + c
        }
        #[inline(always)]
        fn neg_mul_add(self, b: Self, c: Self) -> Self {
            c - self * b
        }
    };
}

/// The baseline variant of the step kernel: a block as two SSE2 halves of two modes each, one
/// half after the other (four modes at once spill the 16 SSE2 registers), unfused.
type Baseline = wide::f64x2;

impl Vector for Baseline {
    const WIDTH: usize = 2;
    // Through the lane as two aligned vectors (the lane is 32-byte aligned), so that the loads
    // are aligned and fold into the arithmetic; unused halves are optimized away.
    #[inline(always)]
    fn load(lane: &Lane, part: usize) -> Self {
        bytemuck::cast::<[f64; LANES], [wide::f64x2; 2]>(lane.0)[part]
    }
    #[inline(always)]
    fn store(self, lane: &mut Lane, part: usize) {
        let mut halves = bytemuck::cast::<[f64; LANES], [wide::f64x2; 2]>(lane.0);
        halves[part] = self;
        lane.0 = bytemuck::cast(halves);
    }
    unfused_arithmetic!(wide::f64x2);
}

/// The baseline variant of the point-load sums: four modes at once as two SSE2 halves, unfused.
type BaselineFour = wide::f64x4;

impl Vector for BaselineFour {
    const WIDTH: usize = LANES;
    #[inline(always)]
    fn load(lane: &Lane, _part: usize) -> Self {
        wide::f64x4::from(lane.0)
    }
    #[inline(always)]
    fn store(self, lane: &mut Lane, _part: usize) {
        *lane = Lane(self.to_array());
    }
    unfused_arithmetic!(wide::f64x4);
}

/// The wide variant: plain arrays that LLVM turns into 256-bit vectors under AVX2, with fused
/// multiply-adds (`f64::mul_add`, one rounding).
#[derive(Clone, Copy)]
struct Fused([f64; LANES]);

// Lane by lane, written out (no loops or closures), so that the SLP vectorizer sees four
// isomorphic operations and makes one 256-bit operation of them.
macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Fused {
            type Output = Fused;
            #[inline(always)]
            fn $method(self, other: Fused) -> Fused {
                let (a, b) = (self.0, other.0);
                Fused([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);

impl AddAssign for Fused {
    #[inline(always)]
    fn add_assign(&mut self, other: Fused) {
        *self = *self + other;
    }
}

impl Vector for Fused {
    const WIDTH: usize = LANES;
    #[inline(always)]
    fn load(lane: &Lane, _part: usize) -> Self {
        Fused(lane.0)
    }
    #[inline(always)]
    fn store(self, lane: &mut Lane, _part: usize) {
        *lane = Lane(self.0);
    }
    #[inline(always)]
    fn splat(value: f64) -> Self {
        Fused([value; LANES])
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        let (a, b, c) = (self.0, b.0, c.0);
        Fused([a[0].mul_add(b[0], c[0]), a[1].mul_add(b[1], c[1]), a[2].mul_add(b[2], c[2]), a[3].mul_add(b[3], c[3])])
    }
    #[inline(always)]
    fn neg_mul_add(self, b: Self, c: Self) -> Self {
        let (a, b, c) = (self.0, b.0, c.0);
        Fused([
            (-a[0]).mul_add(b[0], c[0]),
            (-a[1]).mul_add(b[1], c[1]),
            (-a[2]).mul_add(b[2], c[2]),
            (-a[3]).mul_add(b[3], c[3]),
        ])
    }
}

/// (a_re + i a_im)(b_re + i b_im), lane by lane.
#[inline(always)]
fn cmul<V: Vector>(a_re: V, a_im: V, b_re: V, b_im: V) -> (V, V) {
    (a_im.neg_mul_add(b_im, a_re * b_re), a_re.mul_add(b_im, a_im * b_re))
}

/// acc + (a_re + i a_im)(b_re + i b_im), lane by lane.
#[inline(always)]
fn cmul_add<V: Vector>((acc_re, acc_im): (V, V), a_re: V, a_im: V, b_re: V, b_im: V) -> (V, V) {
    (a_im.neg_mul_add(b_im, a_re.mul_add(b_re, acc_re)), a_im.mul_add(b_re, a_re.mul_add(b_im, acc_im)))
}

/// The four numbers of each of [`LANES`] modes: (y, y'), or (q1, q2) in eigencoordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct StateBlock {
    p_re: Lane,
    p_im: Lane,
    r_re: Lane,
    r_im: Lane,
}

/// One part of a [`StateBlock`] in registers.
#[derive(Clone, Copy)]
struct Block<V> {
    p_re: V,
    p_im: V,
    r_re: V,
    r_im: V,
}

impl<V: Vector> Block<V> {
    #[inline(always)]
    fn load(s: &StateBlock, part: usize) -> Self {
        let load = |lane: &Lane| V::load(lane, part);
        Self { p_re: load(&s.p_re), p_im: load(&s.p_im), r_re: load(&s.r_re), r_im: load(&s.r_im) }
    }

    #[inline(always)]
    fn store(self, s: &mut StateBlock, part: usize) {
        self.p_re.store(&mut s.p_re, part);
        self.p_im.store(&mut s.p_im, part);
        self.r_re.store(&mut s.r_re, part);
        self.r_im.store(&mut s.r_im, part);
    }
}

/// One mode's eigencoordinates: (y, y') = (1, nu_1) q1 + (1, nu_2) q2 and q_k = rows[k] . (y, y'),
/// with s_k the eigenvalues of its generator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Eigenbasis {
    eigenvalues: [C; 2],
    nu: [C; 2],
    rows: [[C; 2]; 2],
}

impl Eigenbasis {
    /// The basis of eigenvectors (1, nu_k) of eigenvalues s_k; nu_1 != nu_2.
    pub fn new(eigenvalues: [C; 2], nu: [C; 2]) -> Self {
        let d = nu[1] - nu[0];
        let rows = [[nu[1] / d, -1.0 / d], [-nu[0] / d, 1.0 / d]];
        Self { eigenvalues, nu, rows }
    }

    /// Whether the eigenvectors are far enough from parallel that the basis change costs at most
    /// about a digit: |nu_1 - nu_2| >= 0.15 max |nu_k| (a condition number of ~13 or less).
    /// Near critical damping they are nearly parallel (0.1 apart for zeta = 0.999); an
    /// underdamped mode's are nearly opposite (2 apart).
    fn is_well_conditioned(&self) -> bool {
        (self.nu[0] - self.nu[1]).norm() >= 0.15 * self.nu[0].norm().max(self.nu[1].norm())
    }

    fn coordinates_of(&self, y: C, y_dot: C) -> (C, C) {
        let [q1, q2] = self.rows.map(|row| row[0] * y + row[1] * y_dot);
        (q1, q2)
    }

    fn state_of(&self, q1: C, q2: C) -> (C, C) {
        state_in_eigencoordinates(self.nu, q1, q2)
    }

    /// nu_1, nu_2.
    pub fn eigenvectors(&self) -> [C; 2] {
        self.nu
    }
}

/// (y, y') of eigencoordinates q1, q2 with eigenvectors (1, nu_1), (1, nu_2).
#[inline(always)]
pub(crate) fn state_in_eigencoordinates(nu: [C; 2], q1: C, q2: C) -> (C, C) {
    (q1 + q2, nu[0] * q1 + nu[1] * q2)
}

/// How each mode is held: modes n >= 2 with an [`Eigenbasis`] in eigencoordinates where every
/// such mode of their block has one, the others as (y, y'); and which blocks are all in
/// eigencoordinates (the diagonal update; block 0 never is).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Basis {
    modes: Vec<Option<Eigenbasis>>,
    diagonal: Vec<bool>,
}

impl Basis {
    /// Every mode as (y, y').
    pub fn plain(modes: usize) -> Self {
        Self { modes: vec![None; modes], diagonal: vec![false; block_count(modes)] }
    }

    #[cfg(test)]
    pub fn new(eigenbases: Vec<Option<Eigenbasis>>) -> Self {
        let mut basis = Self::default();
        basis.assign(eigenbases.into_iter());
        basis
    }

    /// Becomes the basis of the given per-mode eigenbases, reusing its storage (a rebuild for a
    /// new ring speed allocates nothing).
    pub fn assign(&mut self, eigenbases: impl Iterator<Item = Option<Eigenbasis>>) {
        self.modes.clear();
        self.modes.extend(eigenbases.enumerate().map(|(n, e)| e.filter(|e| n >= 2 && e.is_well_conditioned())));
        let modes = self.modes.len();
        self.diagonal.clear();
        for b in 0..block_count(modes) {
            // A block's modes (n >= 2) are all in eigencoordinates or none is: a mode whose
            // neighbours are near critical damping is itself close to it, and its basis change
            // costs digits.
            let lanes = (b * LANES).max(2)..((b + 1) * LANES).min(modes);
            let all = lanes.clone().all(|n| self.modes[n].is_some());
            if !all {
                lanes.for_each(|n| self.modes[n] = None);
            }
            self.diagonal.push(b > 0 && all);
        }
    }

    /// The eigenbasis mode n is held in, if it is held in one.
    pub fn mode(&self, n: usize) -> Option<&Eigenbasis> {
        self.modes[n].as_ref()
    }
}

/// The state of every mode, as held in a [`Basis`].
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

    /// Mode n's two complex numbers as held.
    pub fn held(&self, n: usize) -> (C, C) {
        let (b, k) = (&self.blocks[n / LANES], n % LANES);
        (C::new(b.p_re.get(k), b.p_im.get(k)), C::new(b.r_re.get(k), b.r_im.get(k)))
    }

    pub fn set_held(&mut self, n: usize, p: C, r: C) {
        assert!(n < self.modes, "mode {n} of {}", self.modes);
        let (b, k) = (&mut self.blocks[n / LANES], n % LANES);
        b.p_re.set(k, p.re);
        b.p_im.set(k, p.im);
        b.r_re.set(k, r.re);
        b.r_im.set(k, r.im);
    }

    /// (y, y') of modes n = 0 and 1, read from block 0 with no basis to apply: they are
    /// always held as (y, y') ([`Basis::assign`]).
    #[inline(always)]
    pub fn hub_modes(&self) -> [(C, C); 2] {
        let b = &self.blocks[0];
        [0, 1].map(|k| (C::new(b.p_re.get(k), b.p_im.get(k)), C::new(b.r_re.get(k), b.r_im.get(k))))
    }

    /// (y, y') of mode n.
    pub fn get(&self, n: usize, basis: &Basis) -> (C, C) {
        let (p, r) = self.held(n);
        basis.mode(n).map_or((p, r), |e| e.state_of(p, r))
    }

    /// y of mode n.
    pub fn y(&self, n: usize, basis: &Basis) -> C {
        self.get(n, basis).0
    }

    pub fn set(&mut self, n: usize, y: C, y_dot: C, basis: &Basis) {
        let (p, r) = basis.mode(n).map_or((y, y_dot), |e| e.coordinates_of(y, y_dot));
        self.set_held(n, p, r);
    }

    /// Re-expresses the state held in `from` in `to`.
    pub fn rebase(&mut self, from: &Basis, to: &Basis) {
        if from == to {
            return;
        }
        for n in 0..self.modes {
            let (y, y_dot) = self.get(n, from);
            self.set(n, y, y_dot, to);
        }
    }

    /// Becomes a copy of `other` (of the same size) without allocating.
    pub fn copy_from(&mut self, other: &ModalState) {
        self.blocks.copy_from_slice(&other.blocks);
        self.modes = other.modes;
    }

    pub fn fill_zero(&mut self) {
        self.blocks.fill(StateBlock::default());
    }
}

/// The response of a state block to one input, per unit of it, lane by lane.
type InputColumn = [Lane; 4];

/// The step coefficients of [`LANES`] modes.
#[derive(Clone, Copy, Debug, Default)]
struct StepBlock {
    /// e^{i n Omega h} T: re and im of T00, T01, T10, T11 (an eigencoordinate lane: T00 = mu_1,
    /// T11 = mu_2); in a diagonal block re and im of mu_k = e^{i n Omega h} e^{s_k h}, then zeros.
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

fn set_column(column: &mut InputColumn, k: usize, to_p: C, to_r: C) {
    for (lane, value) in column.iter_mut().zip([to_p.re, to_p.im, to_r.re, to_r.im]) {
        lane.set(k, value);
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

    /// Mode n's entries for a step h, held as `basis` says: `rotation` = n Omega h;
    /// `tangential` and `radial` are the modal loads per unit F_t and per unit f (kappa_n and
    /// i kappa_n n).
    pub fn set(
        &mut self,
        n: usize,
        (step, h): (&super::propagator::ModeStep, f64),
        basis: &Basis,
        rotation: f64,
        tangential: C,
        radial: C,
    ) {
        let (b, k) = (n / LANES, n % LANES);
        let block = &mut self.blocks[b];
        let eigen = basis.mode(n);
        let zero = C::new(0.0, 0.0);
        let entries: [C; 4] = match eigen {
            // e^{i n Omega h} e^{s h} with one rounding of the phase.
            Some(e) => {
                let [mu1, mu2] = e.eigenvalues.map(|s| C::from_polar((s.re * h).exp(), s.im * h + rotation));
                if basis.diagonal[b] { [mu1, mu2, zero, zero] } else { [mu1, zero, zero, mu2] }
            }
            None => {
                let rotor = C::from_polar(1.0, rotation);
                [(0, 0), (0, 1), (1, 0), (1, 1)].map(|entry| rotor * step.transition[entry])
            }
        };
        for (entry, t) in entries.into_iter().enumerate() {
            block.transition[2 * entry].set(k, t.re);
            block.transition[2 * entry + 1].set(k, t.im);
        }
        let held = |v: &nalgebra::Vector2<C>| eigen.map_or((v[0], v[1]), |e| e.coordinates_of(v[0], v[1]));
        let (hold, ramp) = (held(&step.hold), held(&step.ramp));
        set_column(&mut block.tangential_hold, k, hold.0 * tangential, hold.1 * tangential);
        set_column(&mut block.radial_hold, k, hold.0 * radial, hold.1 * radial);
        let ramp_block = &mut self.ramps[b];
        set_column(&mut ramp_block.tangential, k, ramp.0 * tangential, ramp.1 * tangential);
        set_column(&mut ramp_block.radial, k, ramp.0 * radial, ramp.1 * radial);
        if n == 1 {
            assert!(eigen.is_none(), "n = 1 is held as (y, y')");
            self.hub_hold = [step.hold[0], step.hold[1]];
            self.hub_ramp = [step.ramp[0], step.ramp[1]];
        }
    }
}

/// Contact-point output weights of [`LANES`] modes: w = sum w_y Im y, v = sum Re y,
/// dw = sum (d_0 p_re + d_1 p_im + d_2 r_re + d_3 r_im) over the held lanes. In a block that is
/// not diagonal, y = p + r_weight r (r_weight 1 on an eigencoordinate lane, else 0).
#[derive(Clone, Copy, Debug, Default)]
struct OutputBlock {
    w_y: Lane,
    dw: [Lane; 4],
    r_weight: Lane,
}

/// The weights of the contact-point outputs at one ring speed.
#[derive(Clone, Debug, Default)]
pub(crate) struct OutputTable {
    blocks: Vec<OutputBlock>,
    /// [`Self::rates`] of each block's modes, lane by lane: re and im of alpha_p, then of
    /// alpha_r. Apart from `blocks`, which the step reads, so that the step's stream of weights
    /// carries no bytes it does not use.
    rate_blocks: Vec<[Lane; 4]>,
    /// Per mode, (alpha_p, alpha_r) with dy/dt + i n Omega y = alpha_p p + alpha_r r on the held
    /// (p, r): the rate of the fixed-frame field, for the outputs away from the contact point.
    rates: Vec<[C; 2]>,
}

impl OutputTable {
    pub fn zeros(modes: usize) -> Self {
        let blocks = block_count(modes);
        Self {
            blocks: vec![OutputBlock::default(); blocks],
            rate_blocks: vec![[Lane::default(); 4]; blocks],
            rates: vec![[C::new(0.0, 0.0); 2]; modes],
        }
    }

    /// Mode n with dz/dt = rate_y z + rate_y_dot z' (row 0 of its generator) at ring speed
    /// `omega`, held as `basis` says: w = -n Im y, dw = -n Im(rate_y y + rate_y_dot y' + i n Omega y).
    pub fn set(&mut self, n: usize, rate_y: C, rate_y_dot: C, omega: f64, basis: &Basis) {
        let (block, k, nf) = (&mut self.blocks[n / LANES], n % LANES, n as f64);
        block.w_y.set(k, -nf);
        block.r_weight.set(k, if basis.mode(n).is_some() { 1.0 } else { 0.0 });
        // dw on (Re y, Im y, Re y', Im y').
        let d = [-nf * (rate_y.im + nf * omega), -nf * rate_y.re, -nf * rate_y_dot.im, -nf * rate_y_dot.re];
        let held = match basis.mode(n) {
            // Re y = Re q1 + Re q2, Im y = Im q1 + Im q2, y' = nu_1 q1 + nu_2 q2.
            Some(e) => {
                let on = |nu: C| [d[0] + d[2] * nu.re + d[3] * nu.im, d[1] - d[2] * nu.im + d[3] * nu.re];
                let ([q1_re, q1_im], [q2_re, q2_im]) = (on(e.nu[0]), on(e.nu[1]));
                [q1_re, q1_im, q2_re, q2_im]
            }
            None => d,
        };
        for (lane, value) in block.dw.iter_mut().zip(held) {
            lane.set(k, value);
        }
        let rate = rate_y + C::new(0.0, nf * omega);
        self.rates[n] = match basis.mode(n) {
            Some(e) => e.nu.map(|nu| rate + rate_y_dot * nu),
            None => [rate, rate_y_dot],
        };
        let [alpha_p, alpha_r] = self.rates[n];
        let rate_block = &mut self.rate_blocks[n / LANES];
        for (lane, value) in rate_block.iter_mut().zip([alpha_p.re, alpha_p.im, alpha_r.re, alpha_r.im]) {
            lane.set(k, value);
        }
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

/// Modal loads of point loads away from the contact point, per mode in the contact frame as
/// multipliers of the tangential columns (Eq. 21 for each point, summed):
/// L_n = sum_j e^{i n (phi_j - phi0)} (F_t,j + i n f_j), and its change over the step dL_n. The
/// tangential column is kappa_n times the response per unit modal load, so L_n enters exactly as
/// F_t + i n f of one point at phi0 does (F_t times the tangential column plus f times the radial
/// column i n kappa_n).
#[derive(Clone, Debug, Default)]
pub(crate) struct ModalLoads {
    blocks: Vec<LoadBlock>,
    ramped: bool,
}

#[derive(Clone, Copy, Debug, Default)]
struct LoadBlock {
    re: Lane,
    im: Lane,
    change_re: Lane,
    change_im: Lane,
}

impl ModalLoads {
    pub fn zeros(modes: usize) -> Self {
        Self { blocks: vec![LoadBlock::default(); block_count(modes)], ramped: false }
    }

    pub fn clear(&mut self) {
        self.blocks.fill(LoadBlock::default());
        self.ramped = false;
    }

    /// Adds a point load at e^{i (phi_j - phi0)} = `rotor`: tangential F_t and radial f held, and
    /// their changes over the step. The powers rotor^n come from repeated multiplication (a
    /// relative rounding of about n eps, as in the Horner sums of the profile).
    pub fn add_point(&mut self, kernel: KernelVariant, rotor: C, held: (f64, f64), change: (f64, f64)) {
        self.ramped |= change.0 != 0.0 || change.1 != 0.0;
        match kernel {
            KernelVariant::Baseline => add_point_baseline(&mut self.blocks, rotor, held, change),
            KernelVariant::Wide => v3::add_point_wide(&mut self.blocks, rotor, held, change),
        }
    }
}

impl ModalLoads {
    /// Adds held point loads at the K angles of a harmonics table (`cos`, `sin`: the lanes of
    /// cos, sin n (phi0 - phi_i) of each block of modes, entry `[b * K + i]`, from
    /// [`lanes_by_block`]): for each (i, F_t, f) of `points`, L_n += (c_ni - i s_ni)(F_t + i n f),
    /// the term of [`Self::add_point`] with rotor^n = e^{-i n (phi0 - phi_i)} taken from the
    /// table (4 N multiply-adds per point).
    pub fn add_tabled_points(
        &mut self,
        kernel: KernelVariant,
        table: (&[Lane], &[Lane]),
        points: &[(usize, f64, f64)],
    ) {
        match kernel {
            KernelVariant::Baseline => add_tabled_points::<BaselineFour>(&mut self.blocks, table, points),
            KernelVariant::Wide => v3::add_tabled_points_wide(&mut self.blocks, table, points),
        }
    }
}

/// The lanes of a table of mode n's values at K angles (entry `[n * K + i]`, `modes` rows) by
/// block of modes: entry `[b * K + i]` holds modes LANES b .. LANES (b + 1) at angle i (padding
/// modes zero).
pub(crate) fn lanes_by_block(table: &[f64], k: usize, modes: usize, out: &mut Vec<Lane>) {
    out.clear();
    out.resize(block_count(modes) * k, Lane::default());
    for (n, row) in table.chunks_exact(k.max(1)).take(modes).enumerate() {
        let (block, lane) = (n / LANES, n % LANES);
        for (out, &value) in out[block * k..(block + 1) * k].iter_mut().zip(row) {
            out.set(lane, value);
        }
    }
}

#[inline(always)]
fn add_tabled_points<V: Vector>(
    blocks: &mut [LoadBlock],
    (cos, sin): (&[Lane], &[Lane]),
    points: &[(usize, f64, f64)],
) {
    const { assert!(V::PARTS == 1, "the point-load sums take a block at once") };
    let k = if blocks.is_empty() { 0 } else { cos.len() / blocks.len() };
    let zero = V::splat(0.0);
    for (b, (block, (cos, sin))) in
        blocks.iter_mut().zip(cos.chunks_exact(k.max(1)).zip(sin.chunks_exact(k.max(1)))).enumerate()
    {
        // sum c F_t, s f, c f, s F_t over the points, then L = (c F_t + n s f) + i (n c f - s F_t).
        let (mut cos_t, mut sin_f, mut cos_f, mut sin_t) = (zero, zero, zero, zero);
        for &(i, tangential, radial) in points {
            let (c, s) = (V::load(&cos[i], 0), V::load(&sin[i], 0));
            let (t, f) = (V::splat(tangential), V::splat(radial));
            cos_t = c.mul_add(t, cos_t);
            sin_f = s.mul_add(f, sin_f);
            cos_f = c.mul_add(f, cos_f);
            sin_t = s.mul_add(t, sin_t);
        }
        let order = V::load(&Lane(std::array::from_fn(|l| (b * LANES + l) as f64)), 0);
        (V::load(&block.re, 0) + order.mul_add(sin_f, cos_t)).store(&mut block.re, 0);
        (V::load(&block.im, 0) + (order * cos_f - sin_t)).store(&mut block.im, 0);
    }
}

fn add_point_baseline(blocks: &mut [LoadBlock], rotor: C, held: (f64, f64), change: (f64, f64)) {
    add_point::<BaselineFour>(blocks, rotor, held, change)
}

#[inline(always)]
fn add_point<V: Vector>(
    blocks: &mut [LoadBlock],
    rotor: C,
    (tangential, radial): (f64, f64),
    (tangential_change, radial_change): (f64, f64),
) {
    const { assert!(V::PARTS == 1, "the point-load sums take a block at once") };
    let ramped = tangential_change != 0.0 || radial_change != 0.0;
    let mut lanes = [C::new(1.0, 0.0); LANES];
    for k in 1..LANES {
        lanes[k] = lanes[k - 1] * rotor;
    }
    let (mut power_re, mut power_im) = (V::load(&Lane(lanes.map(|p| p.re)), 0), V::load(&Lane(lanes.map(|p| p.im)), 0));
    let stride = lanes[LANES - 1] * rotor;
    let (stride_re, stride_im) = (V::splat(stride.re), V::splat(stride.im));
    let mut order = V::load(&Lane(std::array::from_fn(|k| k as f64)), 0);
    let lanes_f = V::splat(LANES as f64);
    let (t, f) = (V::splat(tangential), V::splat(radial));
    let (dt, df) = (V::splat(tangential_change), V::splat(radial_change));
    for block in blocks {
        // (F_t + i n f) rotor^n.
        let nf = order * f;
        let (re, im) = cmul_add((V::load(&block.re, 0), V::load(&block.im, 0)), power_re, power_im, t, nf);
        re.store(&mut block.re, 0);
        im.store(&mut block.im, 0);
        if ramped {
            let ndf = order * df;
            let acc = (V::load(&block.change_re, 0), V::load(&block.change_im, 0));
            let (re, im) = cmul_add(acc, power_re, power_im, dt, ndf);
            re.store(&mut block.change_re, 0);
            im.store(&mut block.change_im, 0);
        }
        (power_re, power_im) = cmul(power_re, power_im, stride_re, stride_im);
        order += lanes_f;
    }
}

/// Contact-point outputs of a step. Every held lane enters dw with a finite weight (0 * NaN and
/// 0 * inf are NaN), so [`Self::finite`] is false if a new state value is not finite or an
/// output overflows: no separate check of the state is needed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepSums {
    pub w: f64,
    pub v: f64,
    pub dw: f64,
}

impl StepSums {
    #[inline(always)]
    fn of((w, v, dw): (f64, f64, f64)) -> Self {
        StepSums { w, v, dw }
    }

    /// 0 if the three are finite, NaN otherwise (x * 0 is 0 only for finite x): to be checked
    /// with other values in one test.
    #[inline(always)]
    pub fn zero_if_finite(&self) -> f64 {
        self.w * 0.0 + self.v * 0.0 + self.dw * 0.0
    }

    #[inline(always)]
    pub fn finite(&self) -> bool {
        self.zero_if_finite() == 0.0
    }

    /// The sums of the wide kernel's accumulator lanes, in the caller: the lanes pass through
    /// memory once (a call to sum them and a second result in memory lengthened the chain from
    /// the kernel's last block to the step's check).
    #[inline(always)]
    fn of_lanes(lanes: &[Lane; 3]) -> Self {
        Self::of(sum_lanes(lanes))
    }
}

/// The contact sums, lane by lane: the parts of a block add into the same accumulators (three
/// vectors in registers; the baseline's halves then sum lanes 0 and 2, 1 and 3 together).
#[derive(Clone, Copy)]
struct Accumulators<V> {
    w: V,
    v: V,
    dw: V,
}

impl<V: Vector> Accumulators<V> {
    #[inline(always)]
    fn zero() -> Self {
        Self { w: V::splat(0.0), v: V::splat(0.0), dw: V::splat(0.0) }
    }

    #[inline(always)]
    fn add<const DIAGONAL: bool>(&mut self, s: &Block<V>, o: &OutputBlock, part: usize) {
        let load = |lane: &Lane| V::load(lane, part);
        let w_y = load(&o.w_y);
        if DIAGONAL {
            self.w = w_y.mul_add(s.p_im + s.r_im, self.w);
            self.v += s.p_re + s.r_re;
        } else {
            let r_weight = load(&o.r_weight);
            self.w = w_y.mul_add(r_weight.mul_add(s.r_im, s.p_im), self.w);
            self.v += r_weight.mul_add(s.r_re, s.p_re);
        }
        let d = |k: usize| load(&o.dw[k]);
        self.dw += d(3).mul_add(s.r_im, d(2).mul_add(s.r_re, d(1).mul_add(s.p_im, d(0) * s.p_re)));
    }

    /// The accumulators, lane by lane (w, v, dw).
    #[inline(always)]
    fn lanes(&self) -> [Lane; 3] {
        let mut lanes = [Lane::default(); 3];
        self.w.store(&mut lanes[0], 0);
        self.v.store(&mut lanes[1], 0);
        self.dw.store(&mut lanes[2], 0);
        lanes
    }

    #[inline(always)]
    fn total(&self) -> (f64, f64, f64) {
        let lanes = self.lanes();
        if V::PARTS == 2 {
            // Two-lane accumulators (the rest of each lane is zero): summed in line, as
            // lane_sums would, to the sign of a zero.
            let sum = |x: &Lane| x.0[0] + x.0[1];
            return (sum(&lanes[0]), sum(&lanes[1]), sum(&lanes[2]));
        }
        lane_sums(&lanes)
    }
}

/// The sums of the lanes, in lane order. Not inlined: where LLVM sees the accumulators end in a
/// horizontal sum, its SLP vectorizer splits their 256-bit lanes into 128-bit and scalar pieces.
#[inline(never)]
fn lane_sums(lanes: &[Lane; 3]) -> (f64, f64, f64) {
    sum_lanes(lanes)
}

/// [`lane_sums`] in line, where no 256-bit code is around it.
#[inline(always)]
fn sum_lanes([w, v, dw]: &[Lane; 3]) -> (f64, f64, f64) {
    let sum = |x: &Lane| x.0.iter().sum();
    (sum(w), sum(v), sum(dw))
}

/// `$body` for each part of a block (the second only where `$second` holds), written out with
/// `$part` a constant (so that each part's offsets and accumulators are constants; a closure
/// called twice is not always inlined).
macro_rules! for_each_part {
    ($vector:ty, $second:expr, |$part:ident| $body:block) => {{
        const { assert!(<$vector>::PARTS == 1 || <$vector>::PARTS == 2) };
        {
            let $part: usize = 0;
            $body
        }
        if <$vector>::PARTS == 2 && $second {
            let $part: usize = 1;
            $body
        }
    }};
}

/// Whether block b has modes in its second part: not the last block of `modes` where they fit in
/// its first (the padding there stays at rest).
#[inline(always)]
fn second_part_used<V: Vector>(modes: usize, b: usize) -> bool {
    V::PARTS < 2 || b + 1 < block_count(modes) || !(1..=LANES / 2).contains(&(modes % LANES))
}

/// column * input added to a part of a state block.
#[inline(always)]
fn add_input<V: Vector>(s: &mut Block<V>, column: &InputColumn, input: f64, part: usize) {
    let input = V::splat(input);
    let c = |k: usize| V::load(&column[k], part);
    s.p_re = c(0).mul_add(input, s.p_re);
    s.p_im = c(1).mul_add(input, s.p_im);
    s.r_re = c(2).mul_add(input, s.r_re);
    s.r_im = c(3).mul_add(input, s.r_im);
}

/// column * (load_re + i load_im) added to a part of a state block: the column's (p, r) are
/// complex.
#[inline(always)]
fn add_complex_input<V: Vector>(s: &mut Block<V>, column: &InputColumn, (re, im): (&Lane, &Lane), part: usize) {
    let c = |k: usize| V::load(&column[k], part);
    let (load_re, load_im) = (V::load(re, part), V::load(im, part));
    (s.p_re, s.p_im) = cmul_add((s.p_re, s.p_im), c(0), c(1), load_re, load_im);
    (s.r_re, s.r_im) = cmul_add((s.r_re, s.r_im), c(2), c(3), load_re, load_im);
}

/// One step of every mode from `state` into `next`, with the contact-point outputs of `next`.
/// If `finite` is false, `next` holds a non-finite value and must not be used. A state of one
/// block (N <= 2) takes the baseline code in either variant: one block has no width to gain,
/// and the baseline code, inlined into the step, is the shorter path (62 against 74 ns a step).
#[inline(always)]
pub(crate) fn advance(
    kernel: KernelVariant,
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
) -> StepSums {
    match kernel {
        KernelVariant::Wide if state.blocks.len() > 1 => {
            let l = loads;
            StepSums::of_lanes(&v3::advance_wide(
                state,
                next,
                tables,
                (l.tangential, l.radial),
                (l.tangential_change, l.radial_change),
                (l.hub.re, l.hub.im),
                (l.hub_change.re, l.hub_change.im),
            ))
        }
        _ => advance_baseline(state, next, tables, loads),
    }
}

// Inlined into the step (as the kernel was before it had a wide variant): no call, and the
// tables' pointers stay in registers.
#[inline(always)]
fn advance_baseline(
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
) -> StepSums {
    StepSums::of(advance_any::<Baseline>(state, next, tables, loads).total())
}

#[inline(always)]
fn advance_any<V: Vector>(
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
) -> Accumulators<V> {
    let none = ModalLoads::default();
    if loads.tangential_change != 0.0 || loads.radial_change != 0.0 || loads.hub_change != C::new(0.0, 0.0) {
        advance_general::<V, true, false>(state, next, tables, loads, &none)
    } else {
        advance_general::<V, false, false>(state, next, tables, loads, &none)
    }
}

/// [`advance`] with the modal loads of point loads away from the contact point added.
pub(crate) fn advance_loaded(
    kernel: KernelVariant,
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: StepLoads,
    points: &ModalLoads,
) -> StepSums {
    // The loads by value: a reference would keep the plain step's loads in memory too.
    match kernel {
        KernelVariant::Baseline => advance_loaded_baseline(state, next, tables, &loads, points),
        KernelVariant::Wide => StepSums::of_lanes(&v3::advance_loaded_wide(state, next, tables, &loads, points)),
    }
}

fn advance_loaded_baseline(
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
    points: &ModalLoads,
) -> StepSums {
    StepSums::of(advance_loaded_any::<Baseline>(state, next, tables, loads, points).total())
}

#[inline(always)]
fn advance_loaded_any<V: Vector>(
    state: &ModalState,
    next: &mut ModalState,
    tables: (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
    points: &ModalLoads,
) -> Accumulators<V> {
    let ramped = points.ramped
        || loads.tangential_change != 0.0
        || loads.radial_change != 0.0
        || loads.hub_change != C::new(0.0, 0.0);
    if ramped {
        advance_general::<V, true, true>(state, next, tables, loads, points)
    } else {
        advance_general::<V, false, true>(state, next, tables, loads, points)
    }
}

/// One part of a block's step (without the hub load), with the ramp terms compiled in or out.
#[inline(always)]
fn step_block<V: Vector, const DIAGONAL: bool, const RAMP: bool>(
    (s, part): (&StateBlock, usize),
    step: &StepBlock,
    ramp: &RampBlock,
    loads: &StepLoads,
) -> Block<V> {
    step_block_at::<V, DIAGONAL, RAMP>((s, part), step, ramp, loads, 2)
}

/// [`step_block`], with mu_2 of a diagonal update at `transition[mu_2]` (2 in a diagonal
/// block, 6 (T11) for eigencoordinate lanes of a block that is not: its T01 and T10 are zero).
#[inline(always)]
fn step_block_at<V: Vector, const DIAGONAL: bool, const RAMP: bool>(
    (s, part): (&StateBlock, usize),
    step: &StepBlock,
    ramp: &RampBlock,
    loads: &StepLoads,
    mu_2: usize,
) -> Block<V> {
    let t = |k: usize| V::load(&step.transition[k], part);
    let s = Block::<V>::load(s, part);
    let mut n = if DIAGONAL {
        let (p_re, p_im) = cmul(t(0), t(1), s.p_re, s.p_im);
        let (r_re, r_im) = cmul(t(mu_2), t(mu_2 + 1), s.r_re, s.r_im);
        Block { p_re, p_im, r_re, r_im }
    } else {
        let (p_re, p_im) = cmul_add(cmul(t(0), t(1), s.p_re, s.p_im), t(2), t(3), s.r_re, s.r_im);
        let (r_re, r_im) = cmul_add(cmul(t(4), t(5), s.p_re, s.p_im), t(6), t(7), s.r_re, s.r_im);
        Block { p_re, p_im, r_re, r_im }
    };
    add_input(&mut n, &step.tangential_hold, loads.tangential, part);
    add_input(&mut n, &step.radial_hold, loads.radial, part);
    if RAMP {
        add_input(&mut n, &ramp.tangential, loads.tangential_change, part);
        add_input(&mut n, &ramp.radial, loads.radial_change, part);
    }
    n
}

/// The modal loads of the point loads added to one part of a stepped block.
#[inline(always)]
fn add_point_loads<V: Vector, const RAMP: bool>(
    mut n: Block<V>,
    (step, ramp): (&StepBlock, &RampBlock),
    p: &LoadBlock,
    part: usize,
) -> Block<V> {
    add_complex_input(&mut n, &step.tangential_hold, (&p.re, &p.im), part);
    if RAMP {
        add_complex_input(&mut n, &ramp.tangential, (&p.change_re, &p.change_im), part);
    }
    n
}

/// [`advance`], with the ramp terms and the point loads compiled in or out.
#[inline(always)]
fn advance_general<V: Vector, const RAMP: bool, const POINTS: bool>(
    state: &ModalState,
    next: &mut ModalState,
    (table, outputs, basis): (&StepTable, &OutputTable, &Basis),
    loads: &StepLoads,
    points: &ModalLoads,
) -> Accumulators<V> {
    let count = state.blocks.len();
    let (old, new) = (&state.blocks[..count], &mut next.blocks[..count]);
    let (steps, ramps, weights) = (&table.blocks[..count], &table.ramps[..count], &outputs.blocks[..count]);
    let diagonal = &basis.diagonal[..count];
    let point_blocks = if POINTS { &points.blocks[..count] } else { &[] };
    // A macro, not a closure: a closure that is not inlined is compiled for the baseline target,
    // without the clone's FMA (its mul_add then calls the C library's software fma).
    macro_rules! with_points {
        ($n:expr, $b:expr, $part:expr) => {
            if POINTS { add_point_loads::<V, RAMP>($n, (&steps[$b], &ramps[$b]), &point_blocks[$b], $part) } else { $n }
        };
    }
    let mut sums = Accumulators::<V>::zero();
    // Modes 2 and 3 of block 0 are both in eigencoordinates or both not (Basis::assign).
    let upper_half_diagonal = V::PARTS == 2 && basis.modes.get(2).is_some_and(Option::is_some);
    for_each_part!(V, second_part_used::<V>(state.modes, 0), |part| {
        // Block 0: modes 0 and 1 held as (y, y'), with the hub load; in two halves, modes 2 and
        // 3 with the diagonal update where they are in eigencoordinates (to the sign of a zero).
        if part == 1 && upper_half_diagonal {
            let step = step_block_at::<V, true, RAMP>((&old[0], part), &steps[0], &ramps[0], loads, 6);
            let upper = with_points!(step, 0, part);
            sums.add::<true>(&upper, &weights[0], part);
            upper.store(&mut new[0], part);
        } else {
            let mut first =
                with_points!(step_block::<V, false, RAMP>((&old[0], part), &steps[0], &ramps[0], loads), 0, part);
            // A hub at rest (the common case) adds nothing: skipped, but for the sign of a zero.
            let zero = C::new(0.0, 0.0);
            if part == 0 && (loads.hub != zero || RAMP && loads.hub_change != zero) {
                add_hub_load(&mut first, table, loads, RAMP);
            }
            sums.add::<false>(&first, &weights[0], part);
            first.store(&mut new[0], part);
        }
    });
    for b in 1..count {
        if diagonal[b] {
            for_each_part!(V, second_part_used::<V>(state.modes, b), |part| {
                let n =
                    with_points!(step_block::<V, true, RAMP>((&old[b], part), &steps[b], &ramps[b], loads), b, part);
                sums.add::<true>(&n, &weights[b], part);
                n.store(&mut new[b], part);
            });
        } else {
            for_each_part!(V, second_part_used::<V>(state.modes, b), |part| {
                let n =
                    with_points!(step_block::<V, false, RAMP>((&old[b], part), &steps[b], &ramps[b], loads), b, part);
                sums.add::<false>(&n, &weights[b], part);
                n.store(&mut new[b], part);
            });
        }
    }
    sums
}

/// The hub-acceleration load on mode n = 1 (lane 1 of block 0, in part 0).
#[inline(always)]
fn add_hub_load<V: Vector>(block: &mut Block<V>, table: &StepTable, loads: &StepLoads, ramp: bool) {
    const { assert!(LANES >= 2) };
    let mut y = table.hub_hold[0] * loads.hub;
    let mut y_dot = table.hub_hold[1] * loads.hub;
    if ramp {
        y += table.hub_ramp[0] * loads.hub_change;
        y_dot += table.hub_ramp[1] * loads.hub_change;
    }
    let lane_1 = |value: f64| {
        let mut lane = Lane::splat(0.0);
        lane.set(1, value);
        V::load(&lane, 0)
    };
    block.p_re += lane_1(y.re);
    block.p_im += lane_1(y.im);
    block.r_re += lane_1(y_dot.re);
    block.r_im += lane_1(y_dot.im);
}

/// The contact-point outputs (w, v, dw) of a state, summed as [`advance`] sums them.
pub(crate) fn contact_sums(
    kernel: KernelVariant,
    state: &ModalState,
    outputs: &OutputTable,
    basis: &Basis,
) -> (f64, f64, f64) {
    match kernel {
        KernelVariant::Baseline => contact_sums_any::<Baseline>(state, outputs, basis),
        KernelVariant::Wide => v3::contact_sums_wide(state, outputs, basis),
    }
}

#[inline(always)]
fn contact_sums_any<V: Vector>(state: &ModalState, outputs: &OutputTable, basis: &Basis) -> (f64, f64, f64) {
    let mut sums = Accumulators::<V>::zero();
    for (b, ((s, o), &diagonal)) in state.blocks.iter().zip(&outputs.blocks).zip(&basis.diagonal).enumerate() {
        for_each_part!(V, second_part_used::<V>(state.modes, b), |part| {
            let s = Block::<V>::load(s, part);
            if diagonal {
                sums.add::<true>(&s, o, part);
            } else {
                sums.add::<false>(&s, o, part);
            }
        });
    }
    sums.total()
}
/// -sum n Im(y_n rotor^n): the radial displacement where rotor = e^{i (phi0 - angle)}, by Horner's
/// rule on the polynomial with coefficients n y_n.
pub(crate) fn radial_displacement(state: &ModalState, basis: &Basis, rotor: C) -> f64 {
    let mut sum = C::new(0.0, 0.0);
    for n in (1..state.len()).rev() {
        sum = sum * rotor + state.y(n, basis) * n as f64;
    }
    -(sum * rotor).im
}

/// [`radial_displacement`] for up to [`PROFILE_CHUNK`] rotors at once: the Horner chains of the
/// angles are interleaved, so that they do not wait on each other.
pub(crate) fn radial_displacements(
    kernel: KernelVariant,
    state: &ModalState,
    basis: &Basis,
    rotors: &[C],
    out: &mut [f64],
) {
    match kernel {
        KernelVariant::Baseline => radial_displacements_any(state, basis, rotors, out),
        KernelVariant::Wide => v3::radial_displacements_wide(state, basis, rotors, out),
    }
}

// The baseline's form: a complex number fills one SSE2 register.
#[inline(always)]
fn radial_displacements_any(state: &ModalState, basis: &Basis, rotors: &[C], out: &mut [f64]) {
    for (rotors, out) in rotors.chunks(PROFILE_CHUNK).zip(out.chunks_mut(PROFILE_CHUNK)) {
        let mut sums = [C::new(0.0, 0.0); PROFILE_CHUNK];
        for n in (1..state.len()).rev() {
            let coefficient = state.y(n, basis) * n as f64;
            for (sum, rotor) in sums.iter_mut().zip(rotors) {
                *sum = *sum * rotor + coefficient;
            }
        }
        for ((w, sum), rotor) in out.iter_mut().zip(sums).zip(rotors) {
            *w = -(sum * rotor).im;
        }
    }
}

// The wide clone's form: the real and imaginary parts of the sums and rotors in separate
// lanes, so that no shuffles enter the Horner chains (in the baseline's form LLVM shuffles
// them in the clone, which then takes 1.35x the baseline's time at N = 500; in the baseline
// build this form is slower than that one). The operations are those of `C`'s `*` and `+` in
// the same order: the result equals the baseline's, and `radial_displacement`'s, to the bit.
#[inline(always)]
fn radial_displacements_split(state: &ModalState, basis: &Basis, rotors: &[C], out: &mut [f64]) {
    const HALF: usize = PROFILE_CHUNK / 2;
    let halves = |x: [f64; PROFILE_CHUNK]| {
        [wide::f64x4::from([x[0], x[1], x[2], x[3]]), wide::f64x4::from([x[4], x[5], x[6], x[7]])]
    };
    for (rotors, out) in rotors.chunks(PROFILE_CHUNK).zip(out.chunks_mut(PROFILE_CHUNK)) {
        let (mut rotor_re, mut rotor_im) = ([0.0; PROFILE_CHUNK], [0.0; PROFILE_CHUNK]);
        for (k, rotor) in rotors.iter().enumerate() {
            (rotor_re[k], rotor_im[k]) = (rotor.re, rotor.im);
        }
        let (rotor_re, rotor_im) = (halves(rotor_re), halves(rotor_im));
        let (mut re, mut im) = ([wide::f64x4::splat(0.0); 2], [wide::f64x4::splat(0.0); 2]);
        for n in (1..state.len()).rev() {
            let coefficient = state.y(n, basis) * n as f64;
            let (c_re, c_im) = (wide::f64x4::splat(coefficient.re), wide::f64x4::splat(coefficient.im));
            for h in 0..2 {
                let (a, b) = (re[h], im[h]);
                re[h] = (a * rotor_re[h] - b * rotor_im[h]) + c_re;
                im[h] = (a * rotor_im[h] + b * rotor_re[h]) + c_im;
            }
        }
        let w = |h: usize| (re[h] * rotor_im[h] + im[h] * rotor_re[h]).to_array();
        let (low, high) = (w(0), w(1));
        for (k, w) in out.iter_mut().enumerate().take(rotors.len()) {
            *w = -if k < HALF { low[k] } else { high[k - HALF] };
        }
    }
}

/// Angles evaluated together by [`radial_displacements`].
pub(crate) const PROFILE_CHUNK: usize = 8;

/// Angles evaluated together by [`deformations`] (three sums each).
pub(crate) const DEFORMATION_CHUNK: usize = 4;

/// (w, v, dw) where rotor = e^{i (phi0 - angle)}, for up to [`DEFORMATION_CHUNK`] rotors at
/// once, by Horner's rule (Eq. 11 with w = -v'): w = -Im sum n y_n rotor^n (as
/// [`radial_displacement`], to the bit), v = Re sum y_n rotor^n, dw = -Im sum n D_n rotor^n with
/// D_n = dy_n/dt + i n Omega y_n the rate of mode n in the fixed frame.
pub(crate) fn deformations(
    kernel: KernelVariant,
    state: &ModalState,
    outputs: &OutputTable,
    basis: &Basis,
    rotors: &[C],
    out: &mut [[f64; 3]],
) {
    match kernel {
        KernelVariant::Baseline => deformations_any(state, outputs, basis, rotors, out),
        KernelVariant::Wide => v3::deformations_wide(state, outputs, basis, rotors, out),
    }
}

#[inline(always)]
fn deformations_any(state: &ModalState, outputs: &OutputTable, basis: &Basis, rotors: &[C], out: &mut [[f64; 3]]) {
    let zero = C::new(0.0, 0.0);
    for (rotors, out) in rotors.chunks(DEFORMATION_CHUNK).zip(out.chunks_mut(DEFORMATION_CHUNK)) {
        let (mut w, mut v, mut dw) = ([zero; DEFORMATION_CHUNK], [zero; DEFORMATION_CHUNK], [zero; DEFORMATION_CHUNK]);
        for n in (0..state.len()).rev() {
            let (p, r) = state.held(n);
            let y = basis.mode(n).map_or(p, |_| p + r);
            let [alpha_p, alpha_r] = outputs.rates[n];
            let rate = alpha_p * p + alpha_r * r;
            let nf = n as f64;
            for k in 0..rotors.len() {
                v[k] = v[k] * rotors[k] + y;
                if n > 0 {
                    w[k] = w[k] * rotors[k] + y * nf;
                    dw[k] = dw[k] * rotors[k] + rate * nf;
                }
            }
        }
        for (k, out) in out.iter_mut().enumerate() {
            *out = [-(w[k] * rotors[k]).im, v[k].re, -(dw[k] * rotors[k]).im];
        }
    }
}

/// w and dw at K angles from the tables cos, sin n (phi0 - angle) of the modes (`tables`, lanes
/// by four angles and mode, [`lanes_by_angles`]; `out` lanes of four angles): per mode
/// w = -n Im(y e^{i n theta}) and dw the same of the rate D = alpha_p p + alpha_r r of the
/// fixed-frame field (Eq. 11, the output table's rates), so w = sum_n (w_cos c + w_sin s), dw
/// alike, n >= 1 (see `RingTire::peek_deflection`). `weights` is scratch.
pub(crate) fn deformations_tabled(
    kernel: KernelVariant,
    fields: (&ModalState, &OutputTable, &Basis),
    tables: (&[Lane], &[Lane]),
    weights: &mut TabledWeights,
    out: (&mut [Lane], &mut [Lane]),
) {
    match kernel {
        KernelVariant::Baseline => deformations_tabled_any::<BaselineFour, true>(fields, tables, weights, out.0, out.1),
        KernelVariant::Wide => v3::deformations_tabled_wide(fields, tables, weights, out.0, out.1),
    }
}

/// [`deformations_tabled`]'s w alone (2 N multiply-adds per angle).
pub(crate) fn deflections_tabled(
    kernel: KernelVariant,
    fields: (&ModalState, &OutputTable, &Basis),
    tables: (&[Lane], &[Lane]),
    weights: &mut TabledWeights,
    w: &mut [Lane],
) {
    match kernel {
        KernelVariant::Baseline => deformations_tabled_any::<BaselineFour, false>(fields, tables, weights, w, &mut []),
        KernelVariant::Wide => v3::deflections_tabled_wide(fields, tables, weights, w),
    }
}

/// The weights of cos and sin n (phi0 - angle) in w and dw (w_cos, w_sin, dw_cos, dw_sin): per
/// block of modes (a mode in each lane), then per mode (in every lane).
#[derive(Clone, Debug, Default)]
pub(crate) struct TabledWeights {
    blocks: Vec<[Lane; 4]>,
    modes: Vec<[Lane; 4]>,
}

/// The lanes of a table of mode n's values at K angles (entry `[n * K + i]`, `modes` rows) by
/// four angles at a time and mode: entry `[c * modes + n]` holds angles 4 c .. 4 c + 4 of mode
/// n (padding angles zero).
pub(crate) fn lanes_by_angles(table: &[f64], k: usize, modes: usize, out: &mut Vec<Lane>) {
    out.clear();
    out.resize(k.div_ceil(LANES) * modes, Lane::default());
    if k == 0 {
        return;
    }
    for (n, row) in table.chunks_exact(k).take(modes).enumerate() {
        for (i, &value) in row.iter().enumerate() {
            out[(i / LANES) * modes + n].set(i % LANES, value);
        }
    }
}

/// The values of lanes of four angles each, into `out`.
pub(crate) fn values_of_lanes(lanes: &[Lane], out: &mut [f64]) {
    for (out, lane) in out.chunks_mut(LANES).zip(lanes) {
        for (out, &value) in out.iter_mut().zip(&lane.0) {
            *out = value;
        }
    }
}

/// w_cos c + w_sin s (fused where `V` is), the weights from memory.
#[inline(always)]
fn tabled_term<V: Vector>(cos_weight: &Lane, c: V, sin_weight: &Lane, s: V) -> V {
    V::load(cos_weight, 0).mul_add(c, V::load(sin_weight, 0) * s)
}

/// `V` four wide: with fused multiply-adds (one rounding) in the wide variant; `RATES`: dw too
/// (else `dw` is not touched). The tables are lanes by four angles and mode
/// ([`lanes_by_angles`]), w and dw lanes of four angles. The weights are formed a block of
/// modes at once, with the operations of the complex arithmetic mode by mode; each four angles'
/// sums then run over the modes in order (the same bits as mode by mode over all angles).
#[inline(always)]
fn deformations_tabled_any<V: Vector, const RATES: bool>(
    (state, outputs, _): (&ModalState, &OutputTable, &Basis),
    (cos, sin): (&[Lane], &[Lane]),
    weights: &mut TabledWeights,
    w: &mut [Lane],
    dw: &mut [Lane],
) {
    const { assert!(V::PARTS == 1, "the weights take a block at once") };
    // Loops, not closures: a closure that is not inlined is compiled for the baseline target.
    let modes = state.len();
    // -n in each lane (n = 0 as -0 or 0: unused).
    let mut order = V::load(&Lane([0.0, -1.0, -2.0, -3.0]), 0);
    let four = V::splat(LANES as f64);
    weights.blocks.clear();
    for ((s, o), rates) in state.blocks.iter().zip(&outputs.blocks).zip(&outputs.rate_blocks) {
        let (p_re, p_im) = (V::load(&s.p_re, 0), V::load(&s.p_im, 0));
        let (r_re, r_im) = (V::load(&s.r_re, 0), V::load(&s.r_im, 0));
        // y = p + r in eigencoordinates (r_weight 1), else p; D = alpha_p p + alpha_r r.
        let r_weight = V::load(&o.r_weight, 0);
        let (y_re, y_im) = (p_re + r_weight * r_re, p_im + r_weight * r_im);
        let mut lanes = [Lane::default(); 4];
        (order * y_im).store(&mut lanes[0], 0);
        (order * y_re).store(&mut lanes[1], 0);
        if RATES {
            let (ap_re, ap_im) = (V::load(&rates[0], 0), V::load(&rates[1], 0));
            let (ar_re, ar_im) = (V::load(&rates[2], 0), V::load(&rates[3], 0));
            let d_re = (ap_re * p_re - ap_im * p_im) + (ar_re * r_re - ar_im * r_im);
            let d_im = (ap_re * p_im + ap_im * p_re) + (ar_re * r_im + ar_im * r_re);
            (order * d_im).store(&mut lanes[2], 0);
            (order * d_re).store(&mut lanes[3], 0);
        }
        weights.blocks.push(lanes);
        order = order - four;
    }
    // Each mode's weights in every lane, in a pass of their own (a pass that does both is
    // compiled lane by lane).
    weights.modes.clear();
    weights.modes.resize(modes, [Lane::default(); 4]);
    for (n, mode) in weights.modes.iter_mut().enumerate() {
        let (block, lane) = (&weights.blocks[n / LANES], n % LANES);
        mode[0] = Lane::splat(block[0].get(lane));
        mode[1] = Lane::splat(block[1].get(lane));
        if RATES {
            mode[2] = Lane::splat(block[2].get(lane));
            mode[3] = Lane::splat(block[3].get(lane));
        }
    }
    let weights = &weights.modes;
    let chunks = w.len();
    if modes == 0 || cos.len() < chunks * modes || sin.len() < chunks * modes || weights.len() < modes {
        w.fill(Lane::default());
        dw.fill(Lane::default());
        return;
    }
    let (cos, sin) = (cos.chunks_exact(modes), sin.chunks_exact(modes));
    if RATES {
        for (((w, dw), cos), sin) in w.iter_mut().zip(dw.iter_mut()).zip(cos).zip(sin) {
            let (mut w_sum, mut dw_sum) = (V::splat(0.0), V::splat(0.0));
            for ((c, s), [w_cos, w_sin, dw_cos, dw_sin]) in cos[1..].iter().zip(&sin[1..]).zip(&weights[1..]) {
                let (c, s) = (V::load(c, 0), V::load(s, 0));
                w_sum += tabled_term(w_cos, c, w_sin, s);
                dw_sum += tabled_term(dw_cos, c, dw_sin, s);
            }
            w_sum.store(w, 0);
            dw_sum.store(dw, 0);
        }
    } else {
        for ((w, cos), sin) in w.iter_mut().zip(cos).zip(sin) {
            let mut w_sum = V::splat(0.0);
            for ((c, s), [w_cos, w_sin, ..]) in cos[1..].iter().zip(&sin[1..]).zip(&weights[1..]) {
                w_sum += tabled_term(w_cos, V::load(c, 0), w_sin, V::load(s, 0));
            }
            w_sum.store(w, 0);
        }
    }
}

/// Influence of a unit load at angle phi_j on the end-of-step w at phi_i, with rotor =
/// e^{i (phi_j - phi_i)}, for up to [`DEFORMATION_CHUNK`] rotors at once: [radial hold, radial
/// ramp, tangential hold, tangential ramp]. A load at phi_j adds g_n e^{i n (phi_j - phi0)}
/// (F_t + i n f) to y_n (g_n from [`unit_responses`]), and w at phi_i reads
/// -Im sum n y_n e^{i n (phi0 - phi_i)}: the influence depends on phi_j - phi_i only.
pub(crate) fn influences(
    kernel: KernelVariant,
    (table, basis): (&StepTable, &Basis),
    modes: usize,
    rotors: &[C],
    out: &mut [[f64; 4]],
) {
    match kernel {
        KernelVariant::Baseline => influences_any(table, basis, modes, rotors, out),
        KernelVariant::Wide => v3::influences_wide(table, basis, modes, rotors, out),
    }
}

#[inline(always)]
fn influences_any(table: &StepTable, basis: &Basis, modes: usize, rotors: &[C], out: &mut [[f64; 4]]) {
    let zero = C::new(0.0, 0.0);
    for (rotors, out) in rotors.chunks(DEFORMATION_CHUNK).zip(out.chunks_mut(DEFORMATION_CHUNK)) {
        let mut sums = [[zero; 4]; DEFORMATION_CHUNK];
        for n in (1..modes).rev() {
            let (hold, ramp) = unit_responses(table, basis, n);
            let nf = n as f64;
            // n g_n times (i n) per unit f, times 1 per unit F_t.
            let radial = C::new(0.0, nf * nf);
            let coefficients = [hold * radial, ramp * radial, hold * nf, ramp * nf];
            for (sum, rotor) in sums.iter_mut().zip(rotors) {
                for (s, c) in sum.iter_mut().zip(coefficients) {
                    *s = *s * rotor + c;
                }
            }
        }
        for ((out, sum), rotor) in out.iter_mut().zip(sums).zip(rotors) {
            *out = sum.map(|s| -(s * rotor).im);
        }
    }
}

/// The end-of-step dw at phi_i per unit held load at phi_j (rotor = e^{i (phi_j - phi_i)}):
/// [radial, tangential], as [`influences`] gives w, with the fixed-frame rate
/// D_n = alpha_p p + alpha_r r of the held response (p, r) in place of its y.
pub(crate) fn rate_influences(
    kernel: KernelVariant,
    (table, outputs, _basis): (&StepTable, &OutputTable, &Basis),
    modes: usize,
    rotors: &[C],
    out: &mut [[f64; 2]],
) {
    match kernel {
        KernelVariant::Baseline => rate_influences_any(table, outputs, modes, rotors, out),
        KernelVariant::Wide => v3::rate_influences_wide(table, outputs, modes, rotors, out),
    }
}

#[inline(always)]
fn rate_influences_any(table: &StepTable, outputs: &OutputTable, modes: usize, rotors: &[C], out: &mut [[f64; 2]]) {
    let zero = C::new(0.0, 0.0);
    for (rotors, out) in rotors.chunks(DEFORMATION_CHUNK).zip(out.chunks_mut(DEFORMATION_CHUNK)) {
        let mut sums = [[zero; 2]; DEFORMATION_CHUNK];
        for n in (1..modes).rev() {
            let (b, k) = (n / LANES, n % LANES);
            let c = table.blocks[b].tangential_hold.map(|x| x.get(k));
            let (p, r) = (C::new(c[0], c[1]), C::new(c[2], c[3]));
            let [alpha_p, alpha_r] = outputs.rates[n];
            let rate = alpha_p * p + alpha_r * r;
            let nf = n as f64;
            let coefficients = [rate * C::new(0.0, nf * nf), rate * nf];
            for (sum, rotor) in sums.iter_mut().zip(rotors) {
                for (s, c) in sum.iter_mut().zip(coefficients) {
                    *s = *s * rotor + c;
                }
            }
        }
        for ((out, sum), rotor) in out.iter_mut().zip(sums).zip(rotors) {
            *out = sum.map(|s| -(s * rotor).im);
        }
    }
}

/// The y part of the held response per unit multiplier L of the tangential columns (see
/// [`ModalLoads`]), mode n: (hold, ramp).
#[inline(always)]
fn unit_responses(table: &StepTable, basis: &Basis, n: usize) -> (C, C) {
    let (b, k) = (n / LANES, n % LANES);
    let lane = |column: &InputColumn| column.map(|x| x.get(k));
    let y_of = |c: [f64; 4]| {
        let (p, r) = (C::new(c[0], c[1]), C::new(c[2], c[3]));
        basis.mode(n).map_or(p, |_| p + r)
    };
    (y_of(lane(&table.blocks[b].tangential_hold)), y_of(lane(&table.ramps[b].tangential)))
}

/// The x86-64-v3 clones (AVX2 + FMA) of the kernels, each called only where
/// [`KernelVariant::Wide`] was chosen. `multiversion` generates the clone and its dispatch: on
/// the first call a check of the CPU's features, then a call through the cached function pointer
/// (`dispatcher = "indirect"`), which needs `unsafe` because the clone is a `#[target_feature]`
/// function. That generated call is the crate's only `unsafe`.
#[allow(unsafe_code, reason = "multiversion's generated dispatch to the target_feature clones")]
mod v3 {
    use super::*;
    use multiversion::multiversion;

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn add_point_wide(blocks: &mut [LoadBlock], rotor: C, held: (f64, f64), change: (f64, f64)) {
        add_point::<Fused>(blocks, rotor, held, change)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn add_tabled_points_wide(
        blocks: &mut [LoadBlock],
        table: (&[Lane], &[Lane]),
        points: &[(usize, f64, f64)],
    ) {
        add_tabled_points::<Fused>(blocks, table, points)
    }

    /// The loads come in registers, each on its own: the kernel's vector loads of a StepLoads
    /// the step has just stored in 16-byte pieces would wait for both stores to retire (a
    /// store-to-load forward that fails, at the start of every step).
    #[allow(clippy::too_many_arguments, reason = "the loads, one register each")]
    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn advance_wide(
        state: &ModalState,
        next: &mut ModalState,
        tables: (&StepTable, &OutputTable, &Basis),
        (tangential, radial): (f64, f64),
        (tangential_change, radial_change): (f64, f64),
        (hub_re, hub_im): (f64, f64),
        (hub_change_re, hub_change_im): (f64, f64),
    ) -> [Lane; 3] {
        let loads = StepLoads {
            tangential,
            radial,
            tangential_change,
            radial_change,
            hub: C::new(hub_re, hub_im),
            hub_change: C::new(hub_change_re, hub_change_im),
        };
        advance_any::<Fused>(state, next, tables, &loads).lanes()
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn advance_loaded_wide(
        state: &ModalState,
        next: &mut ModalState,
        tables: (&StepTable, &OutputTable, &Basis),
        loads: &StepLoads,
        points: &ModalLoads,
    ) -> [Lane; 3] {
        advance_loaded_any::<Fused>(state, next, tables, loads, points).lanes()
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn contact_sums_wide(state: &ModalState, outputs: &OutputTable, basis: &Basis) -> (f64, f64, f64) {
        contact_sums_any::<Fused>(state, outputs, basis)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn radial_displacements_wide(state: &ModalState, basis: &Basis, rotors: &[C], out: &mut [f64]) {
        radial_displacements_split(state, basis, rotors, out)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn deformations_wide(
        state: &ModalState,
        outputs: &OutputTable,
        basis: &Basis,
        rotors: &[C],
        out: &mut [[f64; 3]],
    ) {
        deformations_any(state, outputs, basis, rotors, out)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn deformations_tabled_wide(
        fields: (&ModalState, &OutputTable, &Basis),
        tables: (&[Lane], &[Lane]),
        weights: &mut TabledWeights,
        w: &mut [Lane],
        dw: &mut [Lane],
    ) {
        deformations_tabled_any::<Fused, true>(fields, tables, weights, w, dw)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn deflections_tabled_wide(
        fields: (&ModalState, &OutputTable, &Basis),
        tables: (&[Lane], &[Lane]),
        weights: &mut TabledWeights,
        w: &mut [Lane],
    ) {
        deformations_tabled_any::<Fused, false>(fields, tables, weights, w, &mut [])
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn influences_wide(table: &StepTable, basis: &Basis, modes: usize, rotors: &[C], out: &mut [[f64; 4]]) {
        influences_any(table, basis, modes, rotors, out)
    }

    #[multiversion(targets("x86_64+avx+avx2+fma"), dispatcher = "indirect")]
    pub(super) fn rate_influences_wide(
        table: &StepTable,
        outputs: &OutputTable,
        modes: usize,
        rotors: &[C],
        out: &mut [[f64; 2]],
    ) {
        rate_influences_any(table, outputs, modes, rotors, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The variants this CPU runs.
    fn variants() -> Vec<KernelVariant> {
        [KernelVariant::Baseline, KernelVariant::Wide].into_iter().filter(|v| v.is_available()).collect()
    }

    /// A table whose step copies the state, with zero inputs and unit output weights, held in
    /// a plain basis or (blocks after the first) in a made-up eigenbasis.
    fn identity(modes: usize, eigen: bool) -> (StepTable, OutputTable, Basis) {
        let made_up = Eigenbasis::new([C::new(0.0, 0.0); 2], [C::new(-0.5, 2.0), C::new(-0.5, -3.0)]);
        let basis = if eigen { Basis::new(vec![Some(made_up); modes]) } else { Basis::plain(modes) };
        let mut table = StepTable::zeros(modes);
        let mut outputs = OutputTable::zeros(modes);
        for (b, block) in table.blocks.iter_mut().enumerate() {
            block.transition[0] = Lane::splat(1.0);
            block.transition[if basis.diagonal[b] { 2 } else { 6 }] = Lane::splat(1.0);
        }
        for n in 0..modes {
            outputs.set(n, C::new(0.0, 0.0), C::new(1.0, 0.0), 0.0, &basis);
        }
        (table, outputs, basis)
    }

    #[test]
    fn eigencoordinates_invert() {
        // rows are the inverse of [[1, 1], [nu_1, nu_2]] (to rounding).
        let (_, _, basis) = identity(4, true);
        let e = basis.mode(2).unwrap();
        let (y, y_dot) = (C::new(0.3, -1.2), C::new(40.0, 7.0));
        let (q1, q2) = e.coordinates_of(y, y_dot);
        let (y2, y_dot2) = e.state_of(q1, q2);
        assert!((y2 - y).norm() < 1e-14 && (y_dot2 - y_dot).norm() < 1e-13, "{y2} {y_dot2}");
        assert!(basis.mode(1).is_none(), "block 0 stays plain");
    }

    #[test]
    fn non_finite_values_are_caught_in_every_component() {
        for (kernel, eigen) in variants().into_iter().flat_map(|k| [(k, false), (k, true)]) {
            for modes in [1, 2, 3, 7, 31] {
                let (table, outputs, basis) = identity(modes, eigen);
                for bad in 0..modes {
                    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                        for component in 0..4 {
                            let mut state = ModalState::zeros(modes);
                            let mut parts = [0.0; 4];
                            parts[component] = value;
                            state.set_held(bad, C::new(parts[0], parts[1]), C::new(parts[2], parts[3]));
                            let mut next = ModalState::zeros(modes);
                            let sums =
                                advance(kernel, &state, &mut next, (&table, &outputs, &basis), &StepLoads::default());
                            assert!(!sums.finite(), "modes {modes}, mode {bad}, component {component}: {value}");
                        }
                    }
                }
                let mut state = ModalState::zeros(modes);
                for n in 0..modes {
                    state.set_held(n, C::new(1e300, -1e300), C::new(-1e300, 1e300));
                }
                let mut next = ModalState::zeros(modes);
                let sums = advance(kernel, &state, &mut next, (&table, &outputs, &basis), &StepLoads::default());
                // Large but finite lanes whose weighted sums cancel are accepted.
                if !eigen {
                    assert!(sums.finite());
                }
                assert_eq!(next, state);
            }
        }
    }

    #[test]
    fn step_sums_equal_the_sums_of_the_new_state() {
        // The fused sums and contact_sums add in the same order: equal to the bit.
        for (kernel, eigen) in variants().into_iter().flat_map(|k| [(k, false), (k, true)]) {
            let modes = 31;
            let (table, mut outputs, basis) = identity(modes, eigen);
            let mut state = ModalState::zeros(modes);
            for n in 0..modes {
                let x = n as f64;
                state.set(n, C::new(x.sin(), x.cos()), C::new((2.0 * x).cos(), 0.3 * x), &basis);
                outputs.set(n, C::new(-x, 0.5), C::new(1.0, 0.1 * x), 200.0, &basis);
            }
            let mut next = ModalState::zeros(modes);
            let sums = advance(kernel, &state, &mut next, (&table, &outputs, &basis), &StepLoads::default());
            assert_eq!((sums.w, sums.v, sums.dw), contact_sums(kernel, &next, &outputs, &basis));
            // Against the sums of (y, y') directly (rounding of the basis change, ~1e-13 of 30).
            let direct_w: f64 = (0..modes).map(|n| -(n as f64) * state.y(n, &basis).im).sum();
            let direct_dw: f64 = (0..modes)
                .map(|n| {
                    let (x, (y, y_dot)) = (n as f64, state.get(n, &basis));
                    -x * (C::new(-x, 0.5) * y + C::new(1.0, 0.1 * x) * y_dot + C::new(0.0, x * 200.0) * y).im
                })
                .sum();
            assert!((sums.w - direct_w).abs() < 1e-12 * direct_w.abs().max(1.0), "{eigen}");
            assert!((sums.dw - direct_dw).abs() < 1e-12 * direct_dw.abs().max(1.0), "{eigen}: {} {direct_dw}", sums.dw);
        }
    }

    #[test]
    fn horner_sum_matches_direct_evaluation() {
        // 500 modes of unit size: the two orders of summation agree to rounding (~1e-10 of the
        // sum of |n y_n| = 1.25e5).
        let modes = 501;
        let basis = Basis::plain(modes);
        let mut state = ModalState::zeros(modes);
        for n in 0..modes {
            state.set(n, C::new((0.37 * n as f64).cos(), (0.91 * n as f64).sin()), C::new(0.0, 0.0), &basis);
        }
        for angle in [0.0, 0.3, 2.0, -1.1] {
            let rotor = C::from_polar(1.0, angle);
            let direct: f64 =
                (0..modes).map(|n| -(state.y(n, &basis) * C::from_polar(1.0, angle * n as f64)).im * n as f64).sum();
            let horner = radial_displacement(&state, &basis, rotor);
            assert!((horner - direct).abs() < 1e-8, "angle {angle}: {horner} vs {direct}");
        }
        // The interleaved chains do the same arithmetic per angle: equal to the bit, for a count
        // of angles that is not a multiple of the chunk.
        let rotors: Vec<C> = (0..19).map(|k| C::from_polar(1.0, 0.1 + 0.3 * k as f64)).collect();
        for kernel in variants() {
            let mut batch = vec![0.0; rotors.len()];
            radial_displacements(kernel, &state, &basis, &rotors, &mut batch);
            for (w, rotor) in batch.iter().zip(&rotors) {
                assert_eq!(*w, radial_displacement(&state, &basis, *rotor));
            }
        }
    }
}

#[cfg(test)]
mod selection_tests {
    use super::*;

    #[test]
    fn the_variable_selects_the_variant() {
        use KernelVariant::{Baseline, Wide};
        for (setting, wide, variant) in [
            (None, true, Wide),
            (None, false, Baseline),
            (Some("auto"), true, Wide),
            (Some("wide"), false, Baseline),
            (Some("Baseline"), true, Baseline),
            (Some(" baseline "), true, Baseline),
        ] {
            assert_eq!(select(setting, wide).variant, variant, "{setting:?} {wide}");
        }
        let unknown = select(Some("avx512"), true);
        assert_eq!(unknown.variant, Baseline);
        assert_eq!(
            unknown.reason,
            "REF_TIRE_KERNEL = 'avx512' is none of baseline, wide, auto: the baseline kernel is used"
        );
    }
}
