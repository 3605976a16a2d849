//! The REF tire: modal state, exact stepping, and outputs on demand.

use super::frame::{self, AxleLoad, Input, Inputs, StepInputs};
use super::kernel::{
    Basis, DEFORMATION_CHUNK, Eigenbasis, KernelVariant, LANES, Lane, ModalLoads, ModalState, OutputTable,
    PROFILE_CHUNK, StepLoads, StepTable, TabledWeights, advance, advance_loaded, contact_sums, deflections_tabled,
    deformations, deformations_tabled, influences, kernel_variant, lanes_by_angles, lanes_by_block,
    radial_displacement, radial_displacements, rate_influences, state_in_eigencoordinates, values_of_lanes,
};
use super::modal::{critical_speed, modal_coefficients};
use super::params::{ParameterError, TireParameters};
use super::propagator::{ModeModel, PropagatorKind};
use nalgebra::Vector2;
use num_complex::Complex64;
use std::f64::consts::{PI, TAU};
use std::fmt;
use std::hint::cold_path;

type C = Complex64;
const I: C = C::new(0.0, 1.0);

/// One mode's state in the ring's rotating frame (Eq. 11): v = a_n cos n theta + b_n sin n theta.
/// For n = 0 only `a` (the rigid rotation of the ring against the hub) is used.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModeState {
    pub a: f64,
    pub b: f64,
    pub a_dot: f64,
    pub b_dot: f64,
}

/// Radial and tangential ring displacement at the contact point and the rate of the radial one,
/// in the fixed frame [m], [m/s]. `w` is positive outward (negative under load); `v` is positive
/// along the tangent in the direction of contact.Fx.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactDeformation {
    pub w: f64,
    pub v: f64,
    /// d/dt of `w`, the time derivative of the displacement state for both propagators. (The
    /// perturbation propagator's own rate state differs from it by O(zeta); see docs/model.md.)
    pub dw: f64,
}

/// One scalar output of a state: an index into [`RingTire::scalar_outputs`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ScalarOutput {
    AxleFx,
    AxleFz,
    AxleMy,
    ContactW,
    ContactV,
    ContactDw,
}

/// The axle load and the contact deformation as one array, by [`ScalarOutput`].
fn scalar_outputs_of(axle: AxleLoad, contact: ContactDeformation) -> [f64; 6] {
    [axle.fx, axle.fz, axle.my, contact.w, contact.v, contact.dw]
}

/// A point load on the ring, in addition to contact.Fz and contact.Fx at contact.phi, held over
/// a step or ramped (first-order hold) like the inputs (Eq. 20, 21 for each point).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointLoad {
    /// Fixed-frame angle [rad], ISO 8855: from the downward vertical, positive toward the front.
    pub angle: f64,
    /// Radial force [N], positive toward the hub (as contact.Fz).
    pub fz: f64,
    /// Tangential force [N], along the ring's tangent in the direction of increasing angle (as
    /// contact.Fx).
    pub fx: f64,
    /// d/dt of `fz` [N/s] over a step.
    pub fz_rate: f64,
    /// d/dt of `fx` [N/s] over a step.
    pub fx_rate: f64,
}

impl PointLoad {
    /// A load held over the step.
    pub fn held(angle: f64, fz: f64, fx: f64) -> Self {
        Self { angle, fz, fx, ..Default::default() }
    }

    /// The same load ramped at the given rates.
    pub fn ramped(self, fz_rate: f64, fx_rate: f64) -> Self {
        Self { fz_rate, fx_rate, ..self }
    }

    fn named(&self) -> [(&'static str, f64); 5] {
        [("angle", self.angle), ("fz", self.fz), ("fx", self.fx), ("fz_rate", self.fz_rate), ("fx_rate", self.fx_rate)]
    }
}

/// The end-of-step radial displacement w at angle i per unit load at angle j, for one step size,
/// ring speed and set of K angles (row-major K x K matrices, entry i K + j): per unit radial
/// force (fz) and tangential force (fx) held over the step, and per unit change of each over the
/// step (first-order hold from 0 to 1). The end-of-step w at angle i is the w of the step without
/// those loads plus sum_j (radial_hold fz_j + radial_ramp dfz_j + tangential_hold fx_j +
/// tangential_ramp dfx_j). Filled by [`RingTire::influence`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Influence {
    size: usize,
    radial_hold: Vec<f64>,
    radial_ramp: Vec<f64>,
    tangential_hold: Vec<f64>,
    tangential_ramp: Vec<f64>,
    radial_hold_rate: Vec<f64>,
    tangential_hold_rate: Vec<f64>,
}

impl Influence {
    /// K, the number of angles.
    pub fn size(&self) -> usize {
        self.size
    }

    /// dw_i / dfz_j held (entry i K + j) [m/N].
    pub fn radial_hold(&self) -> &[f64] {
        &self.radial_hold
    }

    /// dw_i / d(change of fz_j over the step) [m/N].
    pub fn radial_ramp(&self) -> &[f64] {
        &self.radial_ramp
    }

    /// dw_i / dfx_j held [m/N].
    pub fn tangential_hold(&self) -> &[f64] {
        &self.tangential_hold
    }

    /// dw_i / d(change of fx_j over the step) [m/N].
    pub fn tangential_ramp(&self) -> &[f64] {
        &self.tangential_ramp
    }

    /// d(dw_i/dt) / dfz_j held [m/(N s)]: the end-of-step rate of w (at the fixed angle).
    pub fn radial_hold_rate(&self) -> &[f64] {
        &self.radial_hold_rate
    }

    /// d(dw_i/dt) / dfx_j held [m/(N s)].
    pub fn tangential_hold_rate(&self) -> &[f64] {
        &self.tangential_hold_rate
    }

    fn resize(&mut self, size: usize) {
        self.size = size;
        for m in [
            &mut self.radial_hold,
            &mut self.radial_ramp,
            &mut self.tangential_hold,
            &mut self.tangential_ramp,
            &mut self.radial_hold_rate,
            &mut self.tangential_hold_rate,
        ] {
            m.resize(size * size, 0.0);
        }
    }
}

/// Everything that evolves in time, for FMU state snapshots.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DynamicState {
    pub time: f64,
    /// Ring rotation angle in the paper's frame, in [0, 2 pi).
    pub ring_angle: f64,
    /// Ring speed of the last step in the paper's frame [rad/s].
    pub ring_speed: f64,
    /// The inputs as set (hub.az without gravity), their rates and gravity.
    pub inputs: Inputs,
    pub input_rates: Inputs,
    pub gravity: f64,
    /// Modes n = 0..=N exactly as the tire holds them, four numbers each: in the contact frame
    /// y = (a + i b) e^{-i n theta0} (theta0 = phi0 - ring_angle) and y', as [re y, im y, re y',
    /// im y'], or the eigencoordinates [re q1, im q1, re q2, im q2] of y and y', as
    /// `held_bases` says. [`RingTire::mode_state`] gives the rotating-frame values.
    pub held_modes: Vec<[f64; 4]>,
    /// The basis of each of `held_modes`: `None` for (y, y'), or [re nu1, im nu1, re nu2, im nu2]
    /// for eigencoordinates, y = q1 + q2 and y' = nu1 q1 + nu2 q2. With it the state means the
    /// same to every build: a tire that holds a mode in another basis converts it.
    pub held_bases: Vec<Option<[f64; 4]>>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TireError {
    Parameter(ParameterError),
    /// An input (or input rate) that is NaN or infinite.
    NonFiniteInput {
        name: &'static str,
        value: f64,
    },
    /// A field of point load `index` (or its value at the end of a ramped step) that is NaN or
    /// infinite.
    NonFinitePointLoad {
        index: usize,
        field: &'static str,
        value: f64,
    },
    /// A step size that is not finite and > 0.
    InvalidStep(f64),
    /// The state would overflow: the response grows without bound (above the critical speed
    /// with damping, Sec. 6.2).
    Diverged {
        time: f64,
    },
    /// No steady state exists under the current inputs (a mode without stiffness is loaded).
    NoEquilibrium {
        mode: usize,
    },
    /// hub.az + gravity, the acceleration the ring feels, overflows.
    GravityOverflow {
        hub_az: f64,
        gravity: f64,
    },
    /// A dynamic state that does not fit this model.
    InvalidState(&'static str),
    /// A kernel variant this CPU cannot run.
    KernelUnavailable(KernelVariant),
    /// An output of the stepped state would not be finite (an extreme parameter or input).
    OutputOverflow {
        time: f64,
        output: &'static str,
        value: f64,
    },
}

impl fmt::Display for TireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TireError::Parameter(e) => e.fmt(f),
            TireError::NonFiniteInput { name, value } => write!(f, "input {name} = {value} is not finite"),
            TireError::NonFinitePointLoad { index, field, value } => {
                write!(f, "point load {index}: {field} = {value} is not finite")
            }
            TireError::InvalidStep(h) => write!(f, "step size {h} must be finite and > 0"),
            TireError::Diverged { time } => write!(
                f,
                "the response grows without bound at t = {time} s (ring speed above the critical speed with damping); the state was not updated"
            ),
            TireError::NoEquilibrium { mode } => {
                write!(f, "no equilibrium exists under the current inputs: mode n = {mode} has no stiffness")
            }
            TireError::GravityOverflow { hub_az, gravity } => {
                write!(
                    f,
                    "hub.az + gravity = {hub_az} + {gravity} is too large to represent; the state was not updated"
                )
            }
            TireError::InvalidState(why) => write!(f, "invalid state: {why}"),
            TireError::KernelUnavailable(v) => write!(f, "the {v:?} kernel needs AVX2 and FMA, which this CPU lacks"),
            TireError::OutputOverflow { time, output, value } => write!(
                f,
                "at t = {time} s the step would make {output} = {value}, too large to represent (an extreme parameter or input, or a response that grows without bound above the critical speed with damping); the state was not updated"
            ),
        }
    }
}

impl std::error::Error for TireError {}

impl From<ParameterError> for TireError {
    fn from(e: ParameterError) -> Self {
        TireError::Parameter(e)
    }
}

/// The ring on elastic foundation with N + 1 modes, stepped by one of the propagators of
/// [`PropagatorKind`] (each exact over a step for held or ramped inputs).
#[derive(Clone, Debug)]
pub struct RingTire {
    params: TireParameters,
    kind: PropagatorKind,
    models: Vec<ModeModel>,
    models_omega: f64,
    steps: StepTable,
    steps_key: Option<(f64, f64)>,
    /// Contact-point output weights at the ring speed of `models`.
    output_weights: OutputTable,
    /// How `state` holds each mode, from `models`.
    basis: Basis,
    /// The storage of the previous basis, reused by the next rebuild.
    spare_basis: Basis,
    /// Modal load per unit F_t and per unit f: kappa_n and i kappa_n n.
    tangential_gains: Vec<C>,
    radial_gains: Vec<C>,
    /// The state in the contact frame: y = z e^{-i n theta0}, y' = z' e^{-i n theta0}, with z, z'
    /// the rotating-frame state of Eq. 11 and theta0 = phi0 - Theta (see [`super::kernel`]).
    state: ModalState,
    next: ModalState,
    /// The state as held before a step that changed the basis, to put back if it is refused.
    before_rebase: ModalState,
    /// The outputs of the current state, by [`ScalarOutput`].
    outputs: [f64; 6],
    /// Whether every one of `outputs` is finite (a step checks them; a state set from outside
    /// may overflow them).
    outputs_finite: bool,
    time: f64,
    ring_angle: f64,
    /// Omega (paper frame) of the last step: the ring speed the state moves with.
    ring_speed: f64,
    critical_speed: Option<f64>,
    /// The hub load per unit hub acceleration, i m_1 e^{-i phi0} (see [`Self::hub_load`]).
    hub_gain: C,
    /// The inputs, their rates and gravity: the one copy.
    drive: StepInputs,
    /// Point loads beyond contact.Fz/Fx, e^{i (angle - phi0)} of each, and the modal loads of
    /// those away from phi0 (storage reused from step to step).
    point_loads: Vec<PointLoad>,
    point_rotors: Vec<C>,
    point_modal_loads: ModalLoads,
    /// (index, F_t, f) of the tabled point loads with a force, for [`Self::step_with_tabled_loads`].
    tabled_points: Vec<(usize, f64, f64)>,
    /// The compiled kernel variant the steps use.
    kernel: KernelVariant,
    /// The axle load of modes 0 and 1 (see [`Self::axle_load_of`]), per unit of each number.
    axle_gains: AxleGains,
}

/// The hub force Z + i X = y1 gain[0] + y1' gain[1] (i pi r (k y1 + c y1') e^{i phi0}, the
/// sidewall's springs and dampers on n = 1) and the torque T = Re y0 torque[0] + Re y0'
/// torque[1] (2 pi r^2 (k_t y0 + c_t y0') on n = 0), with the constants multiplied out once.
#[derive(Clone, Copy, Debug)]
struct AxleGains {
    force: [C; 2],
    torque: [f64; 2],
}

impl AxleGains {
    fn new(params: &TireParameters) -> Self {
        let r = params.radius;
        let hub_stiffness = params.radial_stiffness + params.tangential_stiffness;
        let hub_damping = super::modal::modal_damping(params, 1);
        let force = I * PI * r * C::from_polar(1.0, params.contact_angle);
        let torque = 2.0 * PI * r * r;
        let torque_damping = super::modal::modal_damping(params, 0);
        Self {
            force: [force * hub_stiffness, force * hub_damping],
            torque: [torque * params.tangential_stiffness, torque * torque_damping],
        }
    }
}

/// nu_1, nu_2 as the four numbers of [`DynamicState::held_bases`].
fn eigenvector_numbers([nu1, nu2]: [C; 2]) -> [f64; 4] {
    [nu1.re, nu1.im, nu2.re, nu2.im]
}

/// (w, v, dw) of `state` at `angles` (see [`RingTire::deformation_at`]), phi0 the contact angle.
fn deformations_of(
    kernel: KernelVariant,
    state: &ModalState,
    outputs: &OutputTable,
    basis: &Basis,
    phi0: f64,
    angles: &[f64],
    out: &mut [ContactDeformation],
) {
    let mut rotors = [C::new(0.0, 0.0); DEFORMATION_CHUNK];
    let mut values = [[0.0; 3]; DEFORMATION_CHUNK];
    for (angles, out) in angles.chunks(DEFORMATION_CHUNK).zip(out.chunks_mut(DEFORMATION_CHUNK)) {
        let count = angles.len().min(out.len());
        for (rotor, angle) in rotors.iter_mut().zip(angles) {
            *rotor = C::from_polar(1.0, phi0 - angle);
        }
        deformations(kernel, state, outputs, basis, &rotors[..count], &mut values[..count]);
        for (out, [w, v, dw]) in out.iter_mut().zip(values) {
            *out = ContactDeformation { w, v, dw };
        }
    }
}

/// cos and sin of n (phi0 - angle) for the modes n and a set of fixed-frame angles, entry
/// `[n * angles + i]`, for [`RingTire::peek_deflection`].
#[derive(Clone, Debug, Default)]
pub struct AngleHarmonics {
    angles: Vec<f64>,
    phi0: f64,
    modes: usize,
    cos: Vec<f64>,
    sin: Vec<f64>,
    /// The weights of cos and sin in w and in dw.
    weights: TabledWeights,
    /// Whether every angle is finite.
    finite: bool,
    /// cos and sin by block of modes (see [`lanes_by_block`]), for the point loads.
    cos_lanes: Vec<Lane>,
    sin_lanes: Vec<Lane>,
    /// cos and sin by four angles and mode (see [`lanes_by_angles`]), for w and dw, and w and
    /// dw by four angles.
    cos_rows: Vec<Lane>,
    sin_rows: Vec<Lane>,
    w_lanes: Vec<Lane>,
    dw_lanes: Vec<Lane>,
}

/// Refuses the first angle that is not finite, named by its index.
fn check_angles(angles: &[f64]) -> Result<(), TireError> {
    match angles.iter().enumerate().find(|(_, a)| !a.is_finite()) {
        Some((index, &value)) => Err(TireError::NonFinitePointLoad { index, field: "angle", value }),
        None => Ok(()),
    }
}

impl AngleHarmonics {
    /// Computes the table again unless it is that of these angles, phi0 and modes (to the bit).
    fn prepare(&mut self, angles: &[f64], phi0: f64, modes: usize) {
        // The angles to the bit, as one comparison of their bytes.
        let same = self.modes == modes
            && self.phi0.to_bits() == phi0.to_bits()
            && bytemuck::cast_slice::<f64, u64>(&self.angles) == bytemuck::cast_slice::<f64, u64>(angles);
        if same {
            return;
        }
        (self.phi0, self.modes) = (phi0, modes);
        self.finite = angles.iter().all(|a| a.is_finite());
        self.angles.clear();
        self.angles.extend_from_slice(angles);
        self.cos.clear();
        self.sin.clear();
        for n in 0..modes {
            for &angle in angles {
                let (sin, cos) = (n as f64 * (phi0 - angle)).sin_cos();
                self.cos.push(cos);
                self.sin.push(sin);
            }
        }
        let k = angles.len();
        lanes_by_block(&self.cos, k, modes, &mut self.cos_lanes);
        lanes_by_block(&self.sin, k, modes, &mut self.sin_lanes);
        lanes_by_angles(&self.cos, k, modes, &mut self.cos_rows);
        lanes_by_angles(&self.sin, k, modes, &mut self.sin_rows);
        let chunks = k.div_ceil(LANES);
        self.w_lanes.resize(chunks, Lane::default());
        self.dw_lanes.resize(chunks, Lane::default());
    }
}

/// A step computed into the tire's `next` state, before it is taken.
struct Advanced {
    ring_angle: f64,
    omega: f64,
    /// The inputs at the end of a ramped step (None when they are held).
    ramped_inputs: Option<Inputs>,
    /// Point loads were applied (their ramps advance with the step).
    point_loads: bool,
    contact: ContactDeformation,
    axle: AxleLoad,
}

/// The error of an axle load that is not finite, naming the first such output.
#[cold]
fn axle_overflow(time: f64, axle: AxleLoad) -> TireError {
    let forces = [("axle.Fx", axle.fx), ("axle.Fz", axle.fz), ("axle.My", axle.my)];
    let (output, value) = forces.into_iter().find(|(_, v)| !v.is_finite()).unwrap_or(("axle.Fx", axle.fx));
    TireError::OutputOverflow { time, output, value }
}

/// theta mod 2 pi in [0, 2 pi): rem_euclid alone can round a tiny negative angle up to 2 pi.
fn wrap_angle(theta: f64) -> f64 {
    // The common case, without the division (rem_euclid is the identity there).
    if (0.0..TAU).contains(&theta) {
        return theta;
    }
    let wrapped = theta.rem_euclid(TAU);
    if wrapped < TAU { wrapped } else { 0.0 }
}

impl RingTire {
    /// A tire at rest at t = 0 with zero inputs.
    pub fn new(params: TireParameters, kind: PropagatorKind) -> Result<Self, TireError> {
        params.validate()?;
        let count = params.modes + 1;
        let projection = |n: usize| if n == 0 { 0.5 } else { 1.0 } / (PI * params.radius);
        let mut tire = Self {
            params,
            kind,
            models: Vec::with_capacity(count),
            models_omega: f64::NAN,
            steps: StepTable::zeros(count),
            steps_key: None,
            output_weights: OutputTable::zeros(count),
            basis: Basis::plain(count),
            spare_basis: Basis::plain(count),
            tangential_gains: (0..count).map(|n| C::new(projection(n), 0.0)).collect(),
            radial_gains: (0..count).map(|n| C::new(0.0, projection(n) * n as f64)).collect(),
            state: ModalState::zeros(count),
            next: ModalState::zeros(count),
            before_rebase: ModalState::zeros(count),
            outputs: [0.0; 6],
            outputs_finite: true,
            time: 0.0,
            ring_angle: 0.0,
            ring_speed: 0.0,
            critical_speed: critical_speed(&params),
            hub_gain: I * super::modal::modal_mass(&params, 1) * C::from_polar(1.0, params.contact_angle).conj(),
            drive: StepInputs::default(),
            point_loads: Vec::new(),
            point_rotors: Vec::new(),
            point_modal_loads: ModalLoads::zeros(count),
            tabled_points: Vec::new(),
            kernel: kernel_variant(),
            axle_gains: AxleGains::new(&params),
        };
        tire.rebuild_models(0.0);
        tire.refresh_outputs();
        Ok(tire)
    }

    pub fn parameters(&self) -> &TireParameters {
        &self.params
    }

    pub fn propagator(&self) -> PropagatorKind {
        self.kind
    }

    /// The propagator mode n actually uses (see [`ModeModel::kind`]).
    pub fn mode_propagator(&self, n: usize) -> PropagatorKind {
        self.models[n].kind
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The inputs as set: hub.az without gravity.
    pub fn inputs(&self) -> &Inputs {
        self.drive.inputs()
    }

    /// Sets the inputs held over the next step. Rejected, leaving the tire unchanged, if any is
    /// not finite.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), TireError> {
        self.drive.set_inputs(inputs)
    }

    /// Sets one input (see [`Self::set_inputs`]).
    #[inline]
    pub fn set_input(&mut self, input: Input, value: f64) -> Result<(), TireError> {
        self.drive.set(input, value)
    }

    /// Rates of the inputs: a step then ramps each input linearly (first-order hold), and every
    /// later step too, until the rates are set again. The rate of omega is ignored: the ring
    /// speed is held per step and Omega-dot terms are neglected, as in the paper.
    pub fn set_input_rates(&mut self, rates: Inputs) -> Result<(), TireError> {
        self.drive.set_input_rates(rates)
    }

    pub fn input_rates(&self) -> &Inputs {
        self.drive.input_rates()
    }

    /// Gravitational acceleration [m/s^2], downward (-z ISO 8855); 0 unless set. The ring feels
    /// it as an upward hub acceleration (see [`StepInputs`]); [`Self::inputs`] keeps hub.az as set.
    pub fn set_gravity(&mut self, gravity: f64) -> Result<(), TireError> {
        self.drive.set_gravity(gravity)
    }

    pub fn gravity(&self) -> f64 {
        self.drive.gravity()
    }

    /// Whether a step can start from the inputs: refused if hub.az + gravity, what the ring
    /// feels, overflows (each is finite, the sum need not be).
    pub fn check_inputs(&self) -> Result<(), TireError> {
        self.drive.felt(self.drive.inputs()).map(|_| ())
    }

    /// The inputs, their rates and gravity.
    pub fn step_inputs(&self) -> &StepInputs {
        &self.drive
    }

    /// The inputs, their rates and gravity, to set (every setter of [`StepInputs`] checks).
    #[inline]
    pub fn step_inputs_mut(&mut self) -> &mut StepInputs {
        &mut self.drive
    }

    /// The critical speed of Eq. 39 [rad/s], if any mode has one.
    pub fn critical_speed(&self) -> Option<f64> {
        self.critical_speed
    }

    /// True when |omega| exceeds the critical speed.
    pub fn is_supercritical(&self) -> bool {
        self.critical_speed().is_some_and(|w| self.inputs().omega.abs() > w)
    }

    /// Builds the models, the basis and the output weights for `omega_paper`, and re-expresses
    /// the state in the new basis.
    fn rebuild_models(&mut self, omega_paper: f64) {
        self.rebuild_models_holding(omega_paper, true);
    }

    /// [`Self::rebuild_models`], with eigencoordinates where possible or with none.
    fn rebuild_models_holding(&mut self, omega_paper: f64, eigencoordinates: bool) {
        self.models.clear();
        for n in 0..=self.params.modes {
            let mc = modal_coefficients(&self.params, n, omega_paper);
            self.models.push(ModeModel::new(&mc, self.kind));
        }
        let eigenbases = self
            .models
            .iter()
            .map(|m| Some(Eigenbasis::new(m.eigenvalues()?, m.eigenvectors()?)).filter(|_| eigencoordinates));
        let mut basis = std::mem::take(&mut self.spare_basis);
        basis.assign(eigenbases);
        self.state.rebase(&self.basis, &basis);
        self.spare_basis = std::mem::replace(&mut self.basis, basis);
        for (n, model) in self.models.iter().enumerate() {
            let g = model.generator();
            self.output_weights.set(n, g[(0, 0)], g[(0, 1)], omega_paper, &self.basis);
        }
        self.models_omega = omega_paper;
        self.steps_key = None;
    }

    /// Builds (or reuses) the propagators for a step h at ring speed `omega_paper`. Stepping
    /// calls this itself; call it ahead to keep the rebuild out of a timed loop.
    #[inline]
    pub fn prepare_step(&mut self, h: f64, omega_paper: f64) {
        // The common case, inlined into the step: the cached models and step table fit.
        let models_fit = self.models_omega.to_bits() == omega_paper.to_bits();
        if models_fit && self.steps_key.is_some_and(|(kh, _)| kh.to_bits() == h.to_bits()) {
            return;
        }
        self.rebuild_for_step(h, omega_paper);
    }

    /// [`Self::prepare_step`] where the models or the step table must be rebuilt.
    #[inline(never)]
    fn rebuild_for_step(&mut self, h: f64, omega_paper: f64) {
        if self.models_omega.to_bits() != omega_paper.to_bits() {
            self.rebuild_models(omega_paper);
        }
        if self.steps_key.is_some_and(|(kh, _)| kh.to_bits() == h.to_bits()) {
            return;
        }
        for (n, model) in self.models.iter().enumerate() {
            let rotation = n as f64 * omega_paper * h;
            let (tangential, radial) = (self.tangential_gains[n], self.radial_gains[n]);
            self.steps.set(n, (&model.step(n, omega_paper, h), h), &self.basis, rotation, tangential, radial);
        }
        self.steps_key = Some((h, omega_paper));
    }

    /// The inertial load of an accelerating hub, i m_1 a, on n = 1 only (Eq. 14 with a uniform
    /// body force). Rotating frame: times e^{-i Theta}; contact frame: times e^{-i phi0}.
    fn hub_load(&self, hub_acceleration: C) -> C {
        self.hub_gain * hub_acceleration
    }

    /// Advances the state by h with the tire's propagator. On error nothing changes: time,
    /// inputs, rates and state stay as they were, bit for bit.
    pub fn step(&mut self, h: f64) -> Result<(), TireError> {
        self.step_from(self.time, h)
    }

    /// [`Self::step`] from `time` instead of the tire's own time (an importer's communication
    /// point); on success the time is `time + h`, on error it is unchanged.
    pub fn step_from(&mut self, time: f64, h: f64) -> Result<(), TireError> {
        let a = self.advance_next(time, h, None)?;
        self.take(a, time, h);
        Ok(())
    }

    /// [`Self::step`] with, beyond the point loads of [`Self::set_point_loads`], loads held over
    /// the step at `angles`: radial `fz[i]` and tangential `fx[i]` (zero where a slice ends;
    /// values past the angles are not used).
    /// Their modal loads (Eq. 21 per point) come from the harmonics kept in `harmonics` (see
    /// [`Self::peek_deflection`]): 4 N multiply-adds per point with a force, nothing per angle
    /// computed again, equal to rounding to the same loads set with [`Self::set_point_loads`].
    /// Rejected, changing nothing, if an angle or a force is not finite.
    pub fn step_with_tabled_loads(
        &mut self,
        h: f64,
        angles: &[f64],
        harmonics: &mut AngleHarmonics,
        fz: &[f64],
        fx: &[f64],
    ) -> Result<(), TireError> {
        harmonics.prepare(angles, self.contact_angle(), self.state.len());
        if !harmonics.finite {
            check_angles(angles)?;
        }
        let force = |values: &[f64], i: usize| values.get(i).copied().unwrap_or(0.0);
        self.tabled_points.clear();
        // Room for every point at once: no allocation once it has held as many angles.
        self.tabled_points.reserve(angles.len());
        for i in 0..angles.len() {
            let (radial, tangential) = (force(fz, i), force(fx, i));
            if radial != 0.0 || tangential != 0.0 {
                self.tabled_points.push((i, tangential, radial));
            }
        }
        // A non-finite force is in the list (it is not zero): refused, the first one named.
        if self.tabled_points.iter().any(|&(_, t, f)| !(t.is_finite() && f.is_finite())) {
            for (field, values) in [("fz", fz), ("fx", fx)] {
                let mut used = values.iter().take(angles.len()).enumerate();
                if let Some((index, &value)) = used.find(|(_, v)| !v.is_finite()) {
                    return Err(TireError::NonFinitePointLoad { index, field, value });
                }
            }
        }
        let a = self.advance_next(self.time, h, Some(harmonics))?;
        self.take(a, self.time, h);
        Ok(())
    }

    /// Takes the step `a` computed into `next`.
    #[inline(always)]
    fn take(&mut self, a: Advanced, time: f64, h: f64) {
        self.outputs = scalar_outputs_of(a.axle, a.contact);
        self.outputs_finite = true;
        std::mem::swap(&mut self.state, &mut self.next);
        self.ring_angle = a.ring_angle;
        self.ring_speed = a.omega;
        self.time = time + h;
        if let Some(end) = a.ramped_inputs {
            self.drive.advance_to(end);
        }
        if a.point_loads {
            for load in &mut self.point_loads {
                (load.fz, load.fx) = (load.fz + load.fz_rate * h, load.fx + load.fx_rate * h);
            }
        }
    }

    /// w, v and dw at `angles` at the end of a step of h with the present inputs and point
    /// loads, without taking it: time, inputs and the state's values stay (the state may be
    /// re-expressed in the basis of a new ring speed, as the step would). Costs a step plus
    /// 3 N complex multiply-adds per angle.
    pub fn peek_deformation(
        &mut self,
        h: f64,
        angles: &[f64],
        out: &mut [ContactDeformation],
    ) -> Result<(), TireError> {
        self.advance_next(self.time, h, None)?;
        deformations_of(self.kernel, &self.next, &self.output_weights, &self.basis, self.contact_angle(), angles, out);
        Ok(())
    }

    /// w and dw at `angles` at the end of a step of h, as [`Self::peek_deformation`] gives them
    /// (equal to rounding), without taking the step, from the harmonics cos, sin n (phi0 - angle)
    /// kept in `harmonics` (computed again when the angles, phi0 or the number of modes
    /// change): 4 N real multiply-adds per angle instead of the 3 N complex ones of Horner's
    /// rule, and without v. No allocation once `harmonics` has held these angles.
    pub fn peek_deflection(
        &mut self,
        h: f64,
        angles: &[f64],
        harmonics: &mut AngleHarmonics,
        w: &mut [f64],
        dw: &mut [f64],
    ) -> Result<(), TireError> {
        harmonics.prepare(angles, self.contact_angle(), self.state.len());
        if !harmonics.finite {
            check_angles(angles)?;
        }
        self.advance_next(self.time, h, None)?;
        // Per mode n: w = -n Im(y e^{i n theta}), dw the same of D = dy/dt + i n Omega y (the
        // rates of the output table, Eq. 11).
        let table = harmonics;
        let fields = (&self.next, &self.output_weights, &self.basis);
        let out = (&mut table.w_lanes[..], &mut table.dw_lanes[..]);
        deformations_tabled(self.kernel, fields, (&table.cos_rows, &table.sin_rows), &mut table.weights, out);
        values_of_lanes(&table.w_lanes, w);
        values_of_lanes(&table.dw_lanes, dw);
        Ok(())
    }

    /// w at `angles` now, as [`Self::radial_profile`] gives it (equal to rounding), from the
    /// harmonics kept in `harmonics` (see [`Self::peek_deflection`]): 2 N real multiply-adds per
    /// angle instead of N complex ones and the rotors' sines. Non-finite angles give NaN.
    pub fn deflection_tabled(&self, angles: &[f64], harmonics: &mut AngleHarmonics, w: &mut [f64]) {
        harmonics.prepare(angles, self.contact_angle(), self.state.len());
        let table = harmonics;
        let fields = (&self.state, &self.output_weights, &self.basis);
        let rows = (&table.cos_rows[..], &table.sin_rows[..]);
        deflections_tabled(self.kernel, fields, rows, &mut table.weights, &mut table.w_lanes);
        values_of_lanes(&table.w_lanes, w);
    }

    /// Computes the step into `next` and its outputs, without taking it; on error the tire is
    /// as it was. With `tabled`, the loads of `tabled_points` at its angles are added. Inlined
    /// into the step, so that its result is not passed through memory.
    #[inline(always)]
    fn advance_next(&mut self, time: f64, h: f64, tabled: Option<&AngleHarmonics>) -> Result<Advanced, TireError> {
        // Finite and > 0: h * 0 is 0 only for finite h, and NaN fails both (four instructions;
        // `h < inf` becomes a longer test of the bits).
        if !((h > 0.0) & (h * 0.0 == 0.0)) {
            cold_path();
            return Err(TireError::InvalidStep(h));
        }
        // Inputs held over the step (no rates: the common case) need no second set of loads.
        let ramped = self.drive.ramped();
        let ramped_inputs = if ramped {
            cold_path();
            Some(self.drive.advanced(h)?)
        } else {
            None
        };
        // At phi0 (to the bit) a point load adds to the contact pair: (F_t, f, dF_t, df).
        let mut at_contact = if self.point_loads.is_empty() { None } else { Some(self.gather_point_loads(h)?) };
        if let Some(table) = tabled.filter(|_| !self.tabled_points.is_empty()) {
            let (pair, away) = at_contact.unwrap_or(([0.0; 4], false));
            if !away {
                self.point_modal_loads.clear();
            }
            let lanes = (&table.cos_lanes[..], &table.sin_lanes[..]);
            self.point_modal_loads.add_tabled_points(self.kernel, lanes, &self.tabled_points);
            at_contact = Some((pair, true));
        }
        let start = frame::to_paper(&self.drive.felt(self.drive.inputs())?);
        let end = match &ramped_inputs {
            Some(end_inputs) => frame::to_paper(&self.drive.felt(end_inputs)?),
            None => start,
        };
        let rebased = self.models_omega.to_bits() != start.omega.to_bits();
        if rebased {
            cold_path();
            self.before_rebase.copy_from(&self.state);
        }
        self.prepare_step(h, start.omega);
        let hub = self.hub_load(start.hub_acceleration);
        let loads = if ramped {
            StepLoads {
                tangential: start.tangential,
                radial: start.radial,
                tangential_change: end.tangential - start.tangential,
                radial_change: end.radial - start.radial,
                hub,
                hub_change: self.hub_load(end.hub_acceleration - start.hub_acceleration),
            }
        } else {
            StepLoads { tangential: start.tangential, radial: start.radial, hub, ..Default::default() }
        };
        let tables = (&self.steps, &self.output_weights, &self.basis);
        let (loads, away) = match at_contact {
            None => (loads, false),
            Some((pair, away)) => {
                let loads = StepLoads {
                    tangential: loads.tangential + pair[0],
                    radial: loads.radial + pair[1],
                    tangential_change: loads.tangential_change + pair[2],
                    radial_change: loads.radial_change + pair[3],
                    ..loads
                };
                (loads, away)
            }
        };
        let sums = if away {
            advance_loaded(self.kernel, &self.state, &mut self.next, tables, loads, &self.point_modal_loads)
        } else {
            advance(self.kernel, &self.state, &mut self.next, tables, &loads)
        };
        let contact = ContactDeformation { w: sums.w, v: sums.v, dw: sums.dw };
        let ring_angle = wrap_angle(self.ring_angle + start.omega * h);
        let axle = self.axle_load_of(&self.next);
        // x * 0 is 0 for finite x and NaN otherwise: one test for the contact sums and the
        // axle load together, made once the kernel's two variants have joined (a flag of each
        // went through memory, late on the step's longest chain).
        let axle_zero = axle.fx * 0.0 + axle.fz * 0.0 + axle.my * 0.0;
        let refused = if sums.zero_if_finite() + axle_zero == 0.0 {
            Ok((contact, axle))
        } else if !sums.finite() {
            Err(TireError::Diverged { time })
        } else {
            Err(axle_overflow(time, axle))
        };
        match refused {
            Ok((contact, axle)) => Ok(Advanced {
                ring_angle,
                omega: start.omega,
                ramped_inputs,
                point_loads: at_contact.is_some(),
                contact,
                axle,
            }),
            Err(error) => {
                cold_path();
                // The outputs use the models of the state's ring speed: put them back, and the
                // state exactly as it was held (not as rebased twice).
                self.sync_models();
                if rebased {
                    std::mem::swap(&mut self.state, &mut self.before_rebase);
                }
                Err(error)
            }
        }
    }

    /// Sets the point loads applied from the next step on, in addition to contact.Fz and
    /// contact.Fx (an empty slice removes them). They stay applied until set again; a ramped
    /// load advances by its rate times h at every step, like the inputs. The storage is reused:
    /// no allocation once it has held as many loads. Rejected, leaving the loads unchanged, if a
    /// value is not finite.
    pub fn set_point_loads(&mut self, loads: &[PointLoad]) -> Result<(), TireError> {
        for (index, load) in loads.iter().enumerate() {
            if let Some((field, value)) = load.named().into_iter().find(|(_, v)| !v.is_finite()) {
                return Err(TireError::NonFinitePointLoad { index, field, value });
            }
        }
        let phi0 = self.contact_angle();
        // A load at the angle (to the bit) of the load it replaces keeps its rotor.
        self.point_rotors.truncate(loads.len());
        for (index, load) in loads.iter().enumerate() {
            let rotor = || C::from_polar(1.0, load.angle - phi0);
            match (self.point_loads.get(index), self.point_rotors.get_mut(index)) {
                (Some(old), Some(_)) if old.angle.to_bits() == load.angle.to_bits() => {}
                (_, Some(kept)) => *kept = rotor(),
                (_, None) => self.point_rotors.push(rotor()),
            }
        }
        self.point_loads.clear();
        self.point_loads.extend_from_slice(loads);
        Ok(())
    }

    /// The point loads as they apply to the next step.
    pub fn point_loads(&self) -> &[PointLoad] {
        &self.point_loads
    }

    /// Sums the point loads for a step h: those at phi0 (to the bit) into the contact pair
    /// (F_t, f, dF_t, df), the others into `point_modal_loads`; true if there are others.
    /// Checks the ramped end values.
    fn gather_point_loads(&mut self, h: f64) -> Result<([f64; 4], bool), TireError> {
        let phi0 = self.contact_angle();
        let mut pair = [0.0; 4];
        let mut away = false;
        for (index, (load, &rotor)) in self.point_loads.iter().zip(&self.point_rotors).enumerate() {
            if load.fz == 0.0 && load.fx == 0.0 && load.fz_rate == 0.0 && load.fx_rate == 0.0 {
                // Adds nothing.
                continue;
            }
            // Changes as the inputs' (end - start), so that a load at phi0 is bit-equal to them.
            let (end_fz, end_fx) = (load.fz + load.fz_rate * h, load.fx + load.fx_rate * h);
            if let Some((field, value)) = [("fz", end_fz), ("fx", end_fx)].into_iter().find(|(_, v)| !v.is_finite()) {
                return Err(TireError::NonFinitePointLoad { index, field, value });
            }
            let (dfz, dfx) = (end_fz - load.fz, end_fx - load.fx);
            if load.angle.to_bits() == phi0.to_bits() {
                for (sum, x) in pair.iter_mut().zip([load.fx, load.fz, dfx, dfz]) {
                    *sum += x;
                }
                continue;
            }
            if !away {
                self.point_modal_loads.clear();
                away = true;
            }
            self.point_modal_loads.add_point(self.kernel, rotor, (load.fx, load.fz), (dfx, dfz));
        }
        Ok((pair, away))
    }

    /// The end-of-step w at `angles` per unit point load at the same angles, for a step h at the
    /// ring speed of the current inputs, from the step table's columns (the state is not
    /// touched): see [`Influence`]. Builds the step table for (h, omega) if it is not the cached
    /// one (as the next step would). Costs 4 K^2 N complex multiply-adds (Horner's rule, four
    /// pairs of angles interleaved); the result depends only on h, omega and the angles, so it
    /// can be kept while they are unchanged. No allocation once `out` has held K angles.
    pub fn influence(&mut self, h: f64, angles: &[f64], out: &mut Influence) -> Result<(), TireError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(TireError::InvalidStep(h));
        }
        check_angles(angles)?;
        self.prepare_step(h, frame::paper_omega(self.inputs().omega));
        let k = angles.len();
        out.resize(k);
        let modes = self.state.len();
        let mut rotors = [C::new(0.0, 0.0); DEFORMATION_CHUNK];
        let mut values = [[0.0; 4]; DEFORMATION_CHUNK];
        let mut rates = [[0.0; 2]; DEFORMATION_CHUNK];
        for i in 0..k {
            for (start, chunk) in
                (0..k).step_by(DEFORMATION_CHUNK).map(|s| (s, &angles[s..k.min(s + DEFORMATION_CHUNK)]))
            {
                for (rotor, angle_j) in rotors.iter_mut().zip(chunk) {
                    *rotor = C::from_polar(1.0, angle_j - angles[i]);
                }
                influences(
                    self.kernel,
                    (&self.steps, &self.basis),
                    modes,
                    &rotors[..chunk.len()],
                    &mut values[..chunk.len()],
                );
                let tables = (&self.steps, &self.output_weights, &self.basis);
                rate_influences(self.kernel, tables, modes, &rotors[..chunk.len()], &mut rates[..chunk.len()]);
                for ((j, v), r) in (start..).zip(&values[..chunk.len()]).zip(&rates) {
                    out.radial_hold[i * k + j] = v[0];
                    out.radial_ramp[i * k + j] = v[1];
                    out.tangential_hold[i * k + j] = v[2];
                    out.tangential_ramp[i * k + j] = v[3];
                    out.radial_hold_rate[i * k + j] = r[0];
                    out.tangential_hold_rate[i * k + j] = r[1];
                }
            }
        }
        Ok(())
    }

    /// phi0 in the paper's frame (the same angle as in ISO 8855; see [`frame`]).
    fn contact_angle(&self) -> f64 {
        self.params.contact_angle
    }

    /// Puts every mode at rest.
    pub fn set_at_rest(&mut self) {
        self.state.fill_zero();
        self.refresh_outputs();
    }

    /// Puts every mode in the steady state of the current propagator under the current inputs,
    /// so that stepping with unchanged inputs leaves the outputs constant.
    pub fn set_at_equilibrium(&mut self) -> Result<(), TireError> {
        let loads = frame::to_paper(&self.drive.felt(self.drive.inputs())?);
        if self.models_omega.to_bits() != loads.omega.to_bits() {
            self.rebuild_models(loads.omega);
        }
        let mut states = Vec::with_capacity(self.state.len());
        for n in 0..self.state.len() {
            let contact = self.tangential_gains[n] * loads.tangential + self.radial_gains[n] * loads.radial;
            let force = if n == 1 { contact + self.hub_load(loads.hub_acceleration) } else { contact };
            let state = if force == C::new(0.0, 0.0) {
                Vector2::zeros()
            } else {
                self.models[n].steady_state(n, loads.omega, force).ok_or(TireError::NoEquilibrium { mode: n })?
            };
            states.push(state);
        }
        for (n, s) in states.into_iter().enumerate() {
            self.state.set(n, s[0], s[1], &self.basis);
        }
        self.ring_speed = loads.omega;
        self.refresh_outputs();
        Ok(())
    }

    /// Force and moment of the tire on the hub, ISO 8855. Only n = 1 loads the hub's force and
    /// n = 0 its moment: the sidewall springs and dampers integrated over the circumference.
    #[inline]
    pub fn axle_load(&self) -> AxleLoad {
        let [fx, fz, my, ..] = self.outputs;
        AxleLoad { fx, fz, my }
    }

    #[inline(always)]
    fn axle_load_of(&self, state: &ModalState) -> AxleLoad {
        // Rotating frame to fixed: times e^{i Theta} = e^{i phi0} e^{-i theta0} (in the gains).
        let [(y0, y0_dot), (y1, y1_dot)] = state.hub_modes();
        let AxleGains { force, torque } = self.axle_gains;
        frame::axle_to_iso(y1 * force[0] + y1_dot * force[1], y0.re * torque[0] + y0_dot.re * torque[1])
    }

    /// Ring displacement and radial rate at the contact point (Eq. 11 with w = -v'), from the
    /// state alone: the rate uses the ring speed of the last step, not a newly set omega.
    #[inline]
    pub fn contact_deformation(&self) -> ContactDeformation {
        let [.., w, v, dw] = self.outputs;
        ContactDeformation { w, v, dw }
    }

    /// [`Self::axle_load`] and [`Self::contact_deformation`] as one array, indexed by
    /// [`ScalarOutput`] (`as usize`): one value can be read alone.
    #[inline]
    pub fn scalar_outputs(&self) -> &[f64; 6] {
        &self.outputs
    }

    /// Whether every one of [`Self::scalar_outputs`] is finite: always after a step (a step
    /// whose outputs overflow is refused), not always after a state set from outside. One flag
    /// to test, where testing the values would wait for the step's last results.
    #[inline]
    pub fn scalar_outputs_finite(&self) -> bool {
        self.outputs_finite
    }

    /// Recomputes the outputs of the state, with the models of its ring speed.
    fn refresh_outputs(&mut self) {
        let (w, v, dw) = contact_sums(self.kernel, &self.state, &self.output_weights, &self.basis);
        self.outputs = scalar_outputs_of(self.axle_load_of(&self.state), ContactDeformation { w, v, dw });
        self.outputs_finite = self.outputs.iter().all(|x| x.is_finite());
    }

    /// Radial displacement w [m] at a fixed-frame angle (ISO, from the downward vertical,
    /// positive toward the front). Costs N per angle.
    pub fn radial_displacement_at(&self, angle: f64) -> f64 {
        radial_displacement(&self.state, &self.basis, C::from_polar(1.0, self.contact_angle() - angle))
    }

    /// `out[k]` = radial displacement at `angles[k]`, as [`Self::radial_displacement_at`] gives
    /// it, several angles at a time.
    pub fn radial_profile(&self, angles: &[f64], out: &mut [f64]) {
        let mut rotors = [C::new(0.0, 0.0); PROFILE_CHUNK];
        for (angles, out) in angles.chunks(PROFILE_CHUNK).zip(out.chunks_mut(PROFILE_CHUNK)) {
            for (rotor, angle) in rotors.iter_mut().zip(angles) {
                *rotor = C::from_polar(1.0, self.contact_angle() - angle);
            }
            radial_displacements(self.kernel, &self.state, &self.basis, &rotors[..angles.len().min(out.len())], out);
        }
    }

    /// `out[k]` = the ring displacement (w, v) and the rate dw at the fixed-frame angle
    /// `angles[k]` (ISO, as [`Self::radial_displacement_at`]), all in one pass over the modes
    /// (Eq. 11 with w = -v'; dw is d/dt of w at the fixed angle, the time derivative of the
    /// displacement state as for [`Self::contact_deformation`]). w equals
    /// [`Self::radial_displacement_at`] to the bit. Costs 3 N complex multiply-adds per angle.
    pub fn deformation_at(&self, angles: &[f64], out: &mut [ContactDeformation]) {
        deformations_of(self.kernel, &self.state, &self.output_weights, &self.basis, self.contact_angle(), angles, out);
    }

    /// The compiled kernel variant this tire's steps use; a new tire takes the process's
    /// ([`crate::kernel_variant`]).
    pub fn kernel_variant(&self) -> KernelVariant {
        self.kernel
    }

    /// Makes this tire's steps use `kernel` (for tests that compare the variants in one process).
    /// Refused, leaving it unchanged, if the CPU cannot run it. The variants hold the state alike
    /// and differ only by rounding, so a tire may switch between steps.
    pub fn set_kernel_variant(&mut self, kernel: KernelVariant) -> Result<(), TireError> {
        if !kernel.is_available() {
            return Err(TireError::KernelUnavailable(kernel));
        }
        self.kernel = kernel;
        Ok(())
    }

    /// The modal states n = 0..=N in the rotating frame.
    pub fn mode_states(&self) -> impl ExactSizeIterator<Item = ModeState> + '_ {
        (0..self.state.len()).map(|n| self.mode_state(n))
    }

    /// e^{i n theta0}: contact frame to rotating frame for mode n.
    fn contact_to_ring(&self, n: usize) -> C {
        C::from_polar(1.0, n as f64 * (self.contact_angle() - self.ring_angle))
    }

    /// Mode n in the rotating frame (Eq. 11).
    pub fn mode_state(&self, n: usize) -> ModeState {
        let rotor = self.contact_to_ring(n);
        let (y, y_dot) = self.state.get(n, &self.basis);
        let (z, z_dot) = (y * rotor, y_dot * rotor);
        ModeState { a: z.re, b: z.im, a_dot: z_dot.re, b_dot: z_dot.im }
    }

    /// Sets mode n from its rotating-frame state (Eq. 11). Rejected if a value is not finite.
    pub fn set_mode_state(&mut self, n: usize, state: ModeState) -> Result<(), TireError> {
        if n >= self.state.len() {
            return Err(TireError::InvalidState("the mode number exceeds this model's"));
        }
        if ![state.a, state.b, state.a_dot, state.b_dot].iter().all(|x| x.is_finite()) {
            return Err(TireError::InvalidState("a value is not finite or out of range"));
        }
        let rotor = self.contact_to_ring(n).conj();
        self.state.set(n, C::new(state.a, state.b) * rotor, C::new(state.a_dot, state.b_dot) * rotor, &self.basis);
        self.refresh_outputs();
        Ok(())
    }

    /// [`Self::dynamic_state`] into `out`, reusing its storage: no allocation once it has held
    /// this many modes.
    pub fn dynamic_state_into(&self, out: &mut DynamicState) {
        let basis = |n: usize| self.basis.mode(n).map(|e| eigenvector_numbers(e.eigenvectors()));
        (out.time, out.ring_angle, out.ring_speed) = (self.time, self.ring_angle, self.ring_speed);
        (out.inputs, out.input_rates, out.gravity) =
            (*self.drive.inputs(), *self.drive.input_rates(), self.drive.gravity());
        out.held_modes.clear();
        out.held_modes.extend((0..self.state.len()).map(|n| {
            let (p, r) = self.state.held(n);
            [p.re, p.im, r.re, r.im]
        }));
        out.held_bases.clear();
        out.held_bases.extend((0..self.state.len()).map(basis));
    }

    /// A time after which every mode, at the ring speed of the current inputs, has decayed to
    /// e^-50 of its start: 50 over the slowest decay rate -Re(lambda) of the modes' generators.
    /// `None` if a mode does not decay (no damping).
    pub fn settling_time(&mut self) -> Option<f64> {
        let omega = frame::paper_omega(self.inputs().omega);
        if self.models_omega.to_bits() != omega.to_bits() {
            self.rebuild_models(omega);
        }
        let mut slowest = f64::INFINITY;
        for model in &self.models {
            let g = model.generator();
            // The eigenvalues of the 2 x 2 generator: tr/2 +- sqrt((tr/2)^2 - det).
            let half_trace = (g[(0, 0)] + g[(1, 1)]) * 0.5;
            let root = (half_trace * half_trace - (g[(0, 0)] * g[(1, 1)] - g[(0, 1)] * g[(1, 0)])).sqrt();
            slowest = slowest.min(-(half_trace + root).re).min(-(half_trace - root).re);
        }
        (slowest > 0.0 && slowest.is_finite()).then(|| 50.0 / slowest)
    }

    pub fn dynamic_state(&self) -> DynamicState {
        let held = |n: usize| {
            let (p, r) = self.state.held(n);
            [p.re, p.im, r.re, r.im]
        };
        let basis = |n: usize| self.basis.mode(n).map(|e| eigenvector_numbers(e.eigenvectors()));
        DynamicState {
            time: self.time,
            ring_angle: self.ring_angle,
            ring_speed: self.ring_speed,
            inputs: *self.drive.inputs(),
            input_rates: *self.drive.input_rates(),
            gravity: self.drive.gravity(),
            held_modes: (0..self.state.len()).map(held).collect(),
            held_bases: (0..self.state.len()).map(basis).collect(),
        }
    }

    /// Restores a state from [`Self::dynamic_state`], of this build or another. A mode held in
    /// the basis this tire holds it in (bit for bit the same eigenvectors, or none) is taken as
    /// held, so that the restored tire continues bit for bit; a mode held in another basis is
    /// converted, through (y, y') as the writer computes it from its numbers, into this tire's
    /// (the change of variables of a change of ring speed, exact but for its rounding).
    /// Rejected, leaving the tire unchanged, if it has another number of modes, a degenerate
    /// basis, or anything non-finite.
    pub fn set_dynamic_state(&mut self, state: &DynamicState) -> Result<(), TireError> {
        let count = self.state.len();
        if state.held_modes.len() != count {
            return Err(TireError::InvalidState("the number of modes differs from this model's"));
        }
        if state.held_bases.len() != count {
            return Err(TireError::InvalidState("the number of mode bases differs from the number of modes"));
        }
        let all_finite = [state.time, state.ring_angle, state.ring_speed].iter().all(|x| x.is_finite())
            && state.held_modes.iter().flatten().all(|x| x.is_finite())
            && state.held_bases.iter().flatten().flatten().all(|x| x.is_finite());
        if !all_finite || !(0.0..TAU).contains(&state.ring_angle) {
            return Err(TireError::InvalidState("a value is not finite or out of range"));
        }
        let degenerate = |nu: &[f64; 4]| nu[0] == nu[2] && nu[1] == nu[3];
        if state.held_bases.iter().flatten().any(degenerate) {
            return Err(TireError::InvalidState("a mode basis is degenerate (equal eigenvectors)"));
        }
        let drive = StepInputs::with_rates(state.inputs, state.input_rates, state.gravity)?;
        self.time = state.time;
        self.ring_angle = state.ring_angle;
        self.ring_speed = state.ring_speed;
        self.drive = drive;
        // This tire's basis at the state's ring speed.
        self.sync_models();
        for (n, (m, stored)) in state.held_modes.iter().zip(&state.held_bases).enumerate() {
            let (p, r) = (C::new(m[0], m[1]), C::new(m[2], m[3]));
            let own = self.basis.mode(n).map(|e| eigenvector_numbers(e.eigenvectors()));
            let same = own.map(|nu| nu.map(f64::to_bits)) == stored.map(|nu| nu.map(f64::to_bits));
            if same {
                self.state.set_held(n, p, r);
            } else {
                let (y, y_dot) = match stored {
                    Some(nu) => state_in_eigencoordinates([C::new(nu[0], nu[1]), C::new(nu[2], nu[3])], p, r),
                    None => (p, r),
                };
                self.state.set(n, y, y_dot, &self.basis);
            }
        }
        self.refresh_outputs();
        Ok(())
    }

    /// Rebuilds the modal models for the ring speed of the state, which the rate output uses.
    fn sync_models(&mut self) {
        if self.models_omega.to_bits() != self.ring_speed.to_bits() {
            self.rebuild_models(self.ring_speed);
        }
    }

    /// Sets the time (for FMI's start time) without touching the state.
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_restored_state_reads_like_the_original() {
        // The perturbation rate output depends on the models of the ring speed; a fresh tire has
        // those of omega = 0, so restoring must rebuild them.
        let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
        tire.set_inputs(Inputs::paper_case()).unwrap();
        for _ in 0..20 {
            tire.step(1e-4).unwrap();
        }
        let mut fresh = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
        fresh.set_dynamic_state(&tire.dynamic_state()).unwrap();
        assert_eq!(fresh.contact_deformation(), tire.contact_deformation());
        assert_eq!(fresh.axle_load(), tire.axle_load());
    }

    #[test]
    fn eigencoordinates_step_like_the_plain_state() {
        // The same run held in eigencoordinates and as (y, y'): every output agrees to 1e-12
        // relative (each basis change costs at most about a digit; the runs differ only by
        // rounding). The default tire holds every mode beyond n = 1 in eigencoordinates; near
        // critical damping (zeta = 0.999, full-damping propagator, 5 rad/s) only the blocks of modes
        // whose eigenvectors are well apart are, the others stay (y, y') in the same step.
        let near_critical = TireParameters { damping: super::super::Damping::ModalRatio(0.999), ..Default::default() };
        let cases = [
            (TireParameters::default(), PropagatorKind::Perturbation, 150.0),
            (TireParameters::default(), PropagatorKind::FullDamping, 150.0),
            (near_critical, PropagatorKind::FullDamping, 5.0),
        ];
        for (params, kind, omega) in cases {
            let mut fast = RingTire::new(params, kind).unwrap();
            let inputs = Inputs { omega, contact_fz: 8e3, contact_fx: -1.2e3, hub_ax: 2.0, hub_az: -3.0 };
            fast.set_inputs(inputs).unwrap();
            fast.set_input_rates(Inputs { contact_fz: 2e4, hub_az: 50.0, ..Default::default() }).unwrap();
            let mut plain = fast.clone();
            plain.rebuild_models_holding(-omega, false);
            fast.prepare_step(1e-4, -omega);
            let held = (2..fast.state.len()).filter(|&n| fast.basis.mode(n).is_some()).count();
            if params == near_critical {
                assert!(held > 0 && held < fast.state.len() - 2, "mixed: {held}");
            } else {
                assert_eq!(held, fast.state.len() - 2, "{kind:?}");
            }
            assert!((0..plain.state.len()).all(|n| plain.basis.mode(n).is_none()));
            for _ in 0..300 {
                fast.step(1e-4).unwrap();
                plain.step(1e-4).unwrap();
            }
            let (a, b) = (fast.contact_deformation(), plain.contact_deformation());
            let (fa, fb) = (fast.axle_load(), plain.axle_load());
            for (x, y) in [(a.w, b.w), (a.v, b.v), (a.dw, b.dw), (fa.fx, fb.fx), (fa.fz, fb.fz), (fa.my, fb.my)] {
                assert!((x - y).abs() <= 1e-12 * y.abs().max(1e-9), "{kind:?}: {x} vs {y}");
            }
            for n in [2, 17, 30] {
                let (x, y) = (fast.mode_state(n), plain.mode_state(n));
                let size = y.a.abs().max(y.b.abs());
                assert!((x.a - y.a).abs() <= 1e-12 * size && (x.b - y.b).abs() <= 1e-12 * size, "{kind:?} n={n}");
            }
        }
    }

    /// A tire 40 steps into a ramped, loaded run at 150 rad/s, and the same tire holding every
    /// mode as (y, y') (the basis another build might choose).
    fn eigen_and_plain(kind: PropagatorKind) -> (RingTire, RingTire) {
        let mut eigen = RingTire::new(TireParameters::default(), kind).unwrap();
        eigen
            .set_inputs(Inputs { omega: 150.0, contact_fz: 8e3, contact_fx: -1.2e3, hub_ax: 2.0, hub_az: -3.0 })
            .unwrap();
        eigen.set_input_rates(Inputs { contact_fz: 2e4, hub_az: 50.0, ..Default::default() }).unwrap();
        eigen.set_gravity(9.81).unwrap();
        for _ in 0..40 {
            eigen.step(1e-4).unwrap();
        }
        let mut plain = eigen.clone();
        plain.rebuild_models_holding(-150.0, false);
        assert!(eigen.dynamic_state().held_bases.iter().filter(|b| b.is_some()).count() == eigen.state.len() - 2);
        assert!(plain.dynamic_state().held_bases.iter().all(Option::is_none));
        (eigen, plain)
    }

    /// |x - y| within `tol` of the mode's size, for every coordinate of every mode.
    fn modes_agree(a: &RingTire, b: &RingTire, tol: f64) -> bool {
        a.mode_states().zip(b.mode_states()).all(|(x, y)| {
            let size = [y.a, y.b, y.a_dot, y.b_dot].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let d = [x.a - y.a, x.b - y.b, x.a_dot - y.a_dot, x.b_dot - y.b_dot];
            d.iter().all(|d| d.abs() <= tol * size)
        })
    }

    #[test]
    fn a_state_held_in_another_basis_is_converted() {
        for kind in [PropagatorKind::Perturbation, PropagatorKind::FullDamping] {
            let (eigen, plain) = eigen_and_plain(kind);
            // Eigencoordinates read by a tire that holds (y, y'): the reader computes (y, y') from
            // the stored eigenvectors as the writer does, so the rotating-frame state is the
            // writer's bit for bit.
            let mut reader = plain.clone();
            reader.set_dynamic_state(&eigen.dynamic_state()).unwrap();
            assert!(reader.mode_states().eq(eigen.mode_states()), "{kind:?}");
            assert!((0..reader.state.len()).all(|n| reader.basis.mode(n).is_none()), "the reader keeps its basis");
            // (y, y') read by a tire that holds eigencoordinates: one change of basis, the rounding
            // of a change of ring speed (1e-13 of each mode's size; the tests of the eigencoordinates
            // allow 1e-12 after 300 steps).
            let mut reader = RingTire::new(TireParameters::default(), kind).unwrap();
            reader.set_dynamic_state(&plain.dynamic_state()).unwrap();
            assert!(reader.dynamic_state().held_bases.iter().any(Option::is_some), "eigencoordinates");
            assert!(modes_agree(&reader, &plain, 1e-13), "{kind:?}");
            assert_eq!(reader.inputs(), plain.inputs());
            assert_eq!(
                (reader.input_rates(), reader.gravity(), reader.time()),
                (plain.input_rates(), 9.81, plain.time())
            );
            // And both continue alike: 300 more ramped steps agree to 1e-12 of each output, as
            // the run held in eigencoordinates agrees with the plain one.
            let mut writer = plain.clone();
            for _ in 0..300 {
                reader.step(1e-4).unwrap();
                writer.step(1e-4).unwrap();
            }
            let (a, b) = (reader.contact_deformation(), writer.contact_deformation());
            let (fa, fb) = (reader.axle_load(), writer.axle_load());
            for (x, y) in [(a.w, b.w), (a.v, b.v), (a.dw, b.dw), (fa.fx, fb.fx), (fa.fz, fb.fz), (fa.my, fb.my)] {
                assert!((x - y).abs() <= 1e-12 * y.abs().max(1e-9), "{kind:?}: {x} vs {y}");
            }
            assert!(modes_agree(&reader, &writer, 1e-12), "{kind:?}");
        }
    }

    #[test]
    fn a_state_held_in_the_same_basis_is_taken_bit_for_bit() {
        let (eigen, _) = eigen_and_plain(PropagatorKind::FullDamping);
        let mut reader = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        reader.set_dynamic_state(&eigen.dynamic_state()).unwrap();
        assert_eq!(reader.dynamic_state(), eigen.dynamic_state());
    }

    #[test]
    fn a_state_with_a_bad_basis_is_refused_and_changes_nothing() {
        let (eigen, _) = eigen_and_plain(PropagatorKind::FullDamping);
        let mut reader = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        let before = reader.dynamic_state();
        let mut degenerate = eigen.dynamic_state();
        let nu = degenerate.held_bases[5].unwrap();
        degenerate.held_bases[5] = Some([nu[0], nu[1], nu[0], nu[1]]);
        let e = reader.set_dynamic_state(&degenerate).unwrap_err();
        assert_eq!(e.to_string(), "invalid state: a mode basis is degenerate (equal eigenvectors)");
        let mut short = eigen.dynamic_state();
        short.held_bases.pop();
        let e = reader.set_dynamic_state(&short).unwrap_err();
        assert!(e.to_string().contains("number of mode bases"), "{e}");
        let mut infinite = eigen.dynamic_state();
        infinite.held_bases[3] = Some([f64::INFINITY, 0.0, 1.0, 0.0]);
        assert!(reader.set_dynamic_state(&infinite).unwrap_err().to_string().contains("not finite"));
        assert_eq!(reader.dynamic_state(), before);
    }

    #[test]
    fn a_refused_step_leaves_everything_as_it_was() {
        // hub.az + gravity overflows at the end of a ramp: refused after the start was fine.
        let (mut tire, _) = eigen_and_plain(PropagatorKind::Perturbation);
        tire.set_gravity(f64::MAX).unwrap();
        tire.set_input_rates(Inputs { hub_az: 1e308, ..Default::default() }).unwrap();
        let mut hub = *tire.inputs();
        hub.hub_az = 0.0;
        tire.set_inputs(hub).unwrap();
        let before = (tire.dynamic_state(), tire.contact_deformation(), tire.axle_load());
        let e = tire.step_from(0.5, 1e-3).unwrap_err();
        assert!(matches!(e, TireError::GravityOverflow { .. }), "{e}");
        // A new ring speed (the models are rebuilt for it) with an overflowing response.
        tire.set_gravity(0.0).unwrap();
        tire.set_input_rates(Inputs::default()).unwrap();
        tire.set_inputs(Inputs { omega: 1e307, ..hub }).unwrap();
        let e = tire.step_from(0.5, 1e-3).unwrap_err();
        assert!(matches!(e, TireError::Diverged { .. } | TireError::OutputOverflow { .. }), "{e}");
        tire.set_inputs(hub).unwrap();
        tire.set_input_rates(Inputs { hub_az: 1e308, ..Default::default() }).unwrap();
        tire.set_gravity(f64::MAX).unwrap();
        assert_eq!((tire.dynamic_state(), tire.contact_deformation(), tire.axle_load()), before);
    }

    #[test]
    fn outputs_that_overflow_are_flagged_until_a_step_or_state_makes_them_finite() {
        let mut tire = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
        assert!(tire.scalar_outputs_finite());
        // A finite state whose sidewall force overflows: the flag follows the outputs.
        let huge = ModeState { a: f64::MAX, b: f64::MAX, a_dot: f64::MAX, b_dot: f64::MAX };
        tire.set_mode_state(1, huge).unwrap();
        assert!(tire.scalar_outputs().iter().any(|x| !x.is_finite()));
        assert!(!tire.scalar_outputs_finite());
        tire.set_mode_state(1, ModeState::default()).unwrap();
        assert!(tire.scalar_outputs_finite());
        tire.step(1e-4).unwrap();
        assert!(tire.scalar_outputs_finite() && tire.scalar_outputs().iter().all(|x| x.is_finite()));
    }

    #[test]
    fn the_tabled_deflection_agrees_with_horners_rule() {
        // Both tires, held in eigencoordinates and as (y, y'), with point loads away from phi0.
        for mut tire in <[RingTire; 2]>::from(eigen_and_plain(PropagatorKind::Perturbation)) {
            tire.set_point_loads(&[PointLoad::held(0.1, 2e3, -300.0), PointLoad::held(-0.05, 1e3, 0.0)]).unwrap();
            let mut harmonics = AngleHarmonics::default();
            for count in [25, 9] {
                let angles: Vec<f64> = (0..count).map(|i| -0.6 + 1.2 * i as f64 / (count - 1) as f64).collect();
                let mut horner = vec![ContactDeformation::default(); count];
                tire.peek_deformation(1e-4, &angles, &mut horner).unwrap();
                let before = tire.dynamic_state();
                let (mut w, mut dw) = (vec![0.0; count], vec![0.0; count]);
                tire.peek_deflection(1e-4, &angles, &mut harmonics, &mut w, &mut dw).unwrap();
                assert_eq!(tire.dynamic_state(), before, "the peek takes no step");
                // The same N terms summed two ways: each rounds at about N eps of the largest
                // value (N = 31: 7e-15); 1e-12 of it is far below any wrong term or sign.
                let scale =
                    |f: fn(&ContactDeformation) -> f64| horner.iter().map(f).fold(0.0f64, |m, x| m.max(x.abs()));
                let (w_scale, dw_scale) = (scale(|d| d.w), scale(|d| d.dw));
                assert!(w_scale > 1e-4 && dw_scale > 1e-3, "{w_scale} {dw_scale}");
                for (d, (w, dw)) in horner.iter().zip(w.iter().zip(&dw)) {
                    assert!((d.w - w).abs() < 1e-12 * w_scale, "{} vs {w}", d.w);
                    assert!((d.dw - dw).abs() < 1e-12 * dw_scale, "{} vs {dw}", d.dw);
                }
            }
        }
    }

    #[test]
    fn the_tabled_present_deflection_agrees_with_the_radial_profile() {
        // After loaded steps, both tires (eigencoordinates and plain), and the table kept across
        // steps (the angles do not change) and rebuilt for other angles.
        for mut tire in <[RingTire; 2]>::from(eigen_and_plain(PropagatorKind::Perturbation)) {
            tire.set_point_loads(&[PointLoad::held(0.1, 2e3, -300.0), PointLoad::held(-0.05, 1e3, 0.0)]).unwrap();
            let mut harmonics = AngleHarmonics::default();
            for count in [25, 25, 9] {
                tire.step(1e-4).unwrap();
                let angles: Vec<f64> = (0..count).map(|i| -0.6 + 1.2 * i as f64 / (count - 1) as f64).collect();
                let (mut profile, mut w) = (vec![0.0; count], vec![0.0; count]);
                tire.radial_profile(&angles, &mut profile);
                tire.deflection_tabled(&angles, &mut harmonics, &mut w);
                // N terms summed two ways, each rounding at about N eps of the largest (N = 31:
                // 7e-15); 1e-12 of it is far below any wrong term, sign or state (the step's).
                let scale = profile.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert!(scale > 1e-4, "{scale}");
                for (p, w) in profile.iter().zip(&w) {
                    assert!((p - w).abs() < 1e-12 * scale, "{p} vs {w}");
                }
            }
        }
    }

    #[test]
    fn loads_set_over_others_at_other_angles_step_as_the_loads_set_whole() {
        // Loads set over others at other angles (whose rotors are not kept) step to the bit as
        // the same loads set on a fresh tire.
        let fresh = || RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        let whole = [PointLoad::held(0.1, 2e3, -300.0), PointLoad::held(0.2, 5e2, 0.0)];
        let mut set_whole = fresh();
        set_whole.set_point_loads(&whole).unwrap();
        let mut set_over = fresh();
        set_over.set_point_loads(&[PointLoad::held(0.2, 1.0, 1.0), PointLoad::held(0.1, 1.0, 1.0)]).unwrap();
        set_over.set_point_loads(&whole).unwrap();
        for _ in 0..5 {
            for tire in [&mut set_whole, &mut set_over] {
                tire.step(1e-4).unwrap();
            }
        }
        assert_ne!(set_whole.dynamic_state(), fresh().dynamic_state(), "the loads deform the ring");
        assert_eq!(set_over.dynamic_state(), set_whole.dynamic_state());
    }

    #[test]
    fn tabled_loads_step_as_the_same_point_loads_to_rounding() {
        // Loads at fixed angles, one at phi0 (which set_point_loads adds to the contact pair),
        // one without force and one past the end of fx, stepped with the table; both tires
        // (eigencoordinates and plain), the table kept over the steps.
        let angles = [-0.3, -0.1, 0.0, 0.05, 0.2];
        let (fz, fx) = ([1.5e3, 0.0, 3e3, 8e2, 2e2], [-200.0, 0.0, 400.0, 50.0]);
        let loads: Vec<PointLoad> = (0..angles.len())
            .filter(|&i| fz[i] != 0.0)
            .map(|i| PointLoad::held(angles[i], fz[i], fx.get(i).copied().unwrap_or(0.0)))
            .collect();
        for mut tabled in <[RingTire; 2]>::from(eigen_and_plain(PropagatorKind::Perturbation)) {
            let mut loaded = tabled.clone();
            loaded.set_point_loads(&loads).unwrap();
            let mut harmonics = AngleHarmonics::default();
            for _ in 0..20 {
                tabled.step_with_tabled_loads(1e-4, &angles, &mut harmonics, &fz, &fx).unwrap();
                loaded.step(1e-4).unwrap();
            }
            let (a, b) = (tabled.axle_load(), loaded.axle_load());
            let profile = |tire: &RingTire| {
                let mut w = [0.0; 5];
                tire.radial_profile(&angles, &mut w);
                w
            };
            let (wa, wb) = (profile(&tabled), profile(&loaded));
            // The same modal loads summed two ways (powers of a rotor, rounding at about n eps,
            // against the table's sines) over 20 steps: agreement to 1e-12 of the largest value
            // is far below a wrong sign, angle or mode (each of order 1e-2 of it or more).
            let scale = a.fz.abs().max(a.fx.abs());
            assert!(scale > 100.0, "{a:?}");
            for (x, y) in [(a.fx, b.fx), (a.fz, b.fz), (a.my, b.my)] {
                assert!((x - y).abs() < 1e-12 * scale, "{a:?} vs {b:?}");
            }
            let w_scale = wb.iter().fold(0.0f64, |m, w| m.max(w.abs()));
            assert!(w_scale > 1e-4, "{wb:?}");
            for (x, y) in wa.iter().zip(&wb) {
                assert!((x - y).abs() < 1e-12 * w_scale, "{wa:?} vs {wb:?}");
            }
            // A non-finite force or angle is refused and changes nothing.
            let before = tabled.dynamic_state();
            let error = tabled.step_with_tabled_loads(1e-4, &angles, &mut harmonics, &fz, &[f64::NAN]).unwrap_err();
            assert_eq!(error.to_string(), "point load 0: fx = NaN is not finite");
            let error =
                tabled.step_with_tabled_loads(1e-4, &[0.1, f64::INFINITY], &mut harmonics, &[1.0], &[]).unwrap_err();
            assert_eq!(error.to_string(), "point load 1: angle = inf is not finite");
            assert_eq!(tabled.dynamic_state(), before);
        }
    }

    #[test]
    fn gravity_is_felt_as_an_upward_hub_acceleration_and_hub_az_reads_as_set() {
        let mut with_gravity = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
        let mut with_hub_az = with_gravity.clone();
        with_gravity.set_gravity(9.81).unwrap();
        with_gravity.set_inputs(Inputs { hub_az: 1.0, ..Inputs::paper_case() }).unwrap();
        with_hub_az.set_inputs(Inputs { hub_az: 1.0 + 9.81, ..Inputs::paper_case() }).unwrap();
        for _ in 0..50 {
            with_gravity.step(1e-4).unwrap();
            with_hub_az.step(1e-4).unwrap();
        }
        assert_eq!(with_gravity.axle_load(), with_hub_az.axle_load());
        assert_eq!(with_gravity.inputs().hub_az, 1.0);
    }

    #[test]
    fn ring_angle_stays_below_two_pi() {
        assert_eq!(wrap_angle(-1e-18), 0.0);
        assert!(wrap_angle(-1e-3) < TAU);
        assert_eq!(wrap_angle(TAU), 0.0);
        assert_eq!(wrap_angle(1.25), 1.25);
        assert_eq!(wrap_angle(TAU + 0.5), (TAU + 0.5).rem_euclid(TAU));
        assert_eq!(wrap_angle(-0.5), (-0.5f64).rem_euclid(TAU));
    }
}
