//! The tire on a road: the ring, the tread contact patch and the hub's path over a
//! communication step (docs/road.md).

use crate::geometry::{HubMotion, PointGeometry, RoundedEdges, Surface, point_geometry_in_direction};
use crate::params::{ContactParameterError, ContactParameters};
use crate::shear::{self, ShearPoint, ShearState, ShearWorkspace};
use crate::solve::{self, SolveReport, Workspace};
use multiversion::multiversion;
use std::fmt;

/// End-of-step ring displacement per unit held point load, from a state at rest: entry
/// `[i * k + j]` is the response at angle i to a unit load at angle j. Radial loads push toward
/// the hub; tangential ones act along e_t.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Influence {
    pub points: usize,
    pub w_radial: Vec<f64>,
    pub w_tangential: Vec<f64>,
    pub dw_radial: Vec<f64>,
    pub dw_tangential: Vec<f64>,
}

impl Influence {
    pub fn zeros(points: usize) -> Self {
        let z = vec![0.0; points * points];
        Self { points, w_radial: z.clone(), w_tangential: z.clone(), dw_radial: z.clone(), dw_tangential: z }
    }
}

/// What the contact patch needs of the ring: it is a load on the ring like any other. The
/// ring's tire implements this through its own API (see `ring_api`).
pub trait PatchRing: Clone {
    /// Mean ring radius [m].
    fn radius(&self) -> f64;
    /// Wheel spin [rad/s] and hub acceleration [m/s^2] (ISO, without gravity), held over the
    /// next steps.
    fn set_motion(&mut self, omega: f64, hub_ax: f64, hub_az: f64) -> Result<(), String>;
    /// The influence of held point loads at `angles` over a step of `h`.
    fn influence(&mut self, h: f64, angles: &[f64], out: &mut Influence);
    /// w and dw at `angles` at the end of a step of `h` without patch loads; the state is kept.
    fn free_response(&mut self, h: f64, angles: &[f64], w: &mut [f64], dw: &mut [f64]) -> Result<(), String>;
    /// w at `angles` now.
    fn deflection(&mut self, angles: &[f64], w: &mut [f64]);
    /// The tangential displacement v at `angles` now (along e_t).
    fn tangential_deflection(&mut self, angles: &[f64], v: &mut [f64]);
    /// v at `angles` at the end of a step of `h` without patch loads; the state is kept.
    fn free_tangential(&mut self, h: f64, angles: &[f64], v: &mut [f64]) -> Result<(), String>;
    /// The end-of-step v at angle i per unit held load at angle j (entry `[i * k + j]`), radial
    /// (toward the hub) and tangential, over a step of `h` from rest; the state is kept.
    fn tangential_influence(&mut self, h: f64, angles: &[f64], radial: &mut [f64], tangential: &mut [f64]);
    /// Steps by `h` with the held loads at `angles` (radial toward the hub, and tangential).
    fn step_loaded(&mut self, h: f64, angles: &[f64], radial: &[f64], tangential: &[f64]) -> Result<(), String>;
    /// Remembers the state, for [`PatchRing::rollback`].
    fn checkpoint(&mut self);
    /// Puts the state of the last checkpoint back.
    fn rollback(&mut self);
    /// A time after which every mode has decayed to nothing (e^-50 of its start), or `None`
    /// for an undamped ring, which has no steady state to settle into.
    fn settling_time(&mut self) -> Option<f64>;
    /// The ring's moment on the hub (the rim) about y, ISO 8855 [N m]: `axle.My`.
    fn hub_moment(&self) -> f64;
    /// The ring's polar moment of inertia about the axle [kg m^2].
    fn polar_inertia(&self) -> f64;
}

/// The free wheel's state and inputs (docs/road.md, "The wheel").
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelState {
    /// The rim's angle [rad], positive rolling forward, from the start.
    pub angle: f64,
    /// Drive torque on the rim about +y [N m].
    pub torque: f64,
    /// The brake's friction torque capacity [N m, >= 0].
    pub brake: f64,
    /// The spin the influence was built at (see [`SPIN_TOLERANCE`]).
    pub spin_of_influence: f64,
}

/// The road force on the tire and the patch, after a step.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PatchOutputs {
    /// Resultant road force on the tire, ISO 8855 [N].
    pub fx: f64,
    pub fz: f64,
    /// Centre of pressure, x relative to the wheel centre [m] (0 without contact).
    pub x: f64,
    /// Loaded length of the patch [m], between the zero crossings of the penetration.
    pub length: f64,
    /// Largest penetration of a point into the road [m] (0 without contact).
    pub penetration: f64,
    /// Points in contact.
    pub points_in_contact: usize,
    /// The solves of the step that hit the iteration limit.
    pub unconverged_solves: usize,
    /// The share of the loaded length that slides (0 without shear).
    #[serde(default)]
    pub sliding: f64,
    /// The longitudinal slip at the end of the step (ISO 8855, [`slip`]).
    #[serde(default)]
    pub slip: f64,
    /// The wheel's spin at the end of the step [rad/s] (the prescribed one, or the free state).
    #[serde(default)]
    pub spin: f64,
}

/// Below this hub speed [m/s] the slip is 0: it is a ratio to the speed, the shear a state that
/// needs none.
pub const SLIP_SPEED_FLOOR: f64 = 0.1;

/// The longitudinal slip (ISO 8855: negative braking) `(omega re - vx) / |vx|` of the hub speed
/// along the road `vx` at the spin `omega` and rolling radius `re` (docs/road.md, "Tread shear");
/// 0 below [`SLIP_SPEED_FLOOR`].
pub fn slip(vx: f64, omega: f64, re: f64) -> f64 {
    if vx.abs() < SLIP_SPEED_FLOOR { 0.0 } else { (omega * re - vx) / vx.abs() }
}

#[derive(Clone, Debug, PartialEq)]
pub enum RoadTireError {
    Parameter(ContactParameterError),
    NonFiniteInput {
        name: &'static str,
        value: f64,
    },
    InvalidStep(f64),
    Ring(String),
    /// The ring has no damping: nothing settles.
    Undamped,
    /// A communication step that would take more than [`MAX_SUBSTEPS`] substeps.
    TooManySubsteps {
        step: f64,
        substep: f64,
    },
    /// A saved patch that does not fit this tire.
    InvalidPatch(&'static str),
    /// A brake torque that is negative or not finite.
    NegativeBrake(f64),
}

/// What of the patch a saved state carries beyond the ring: the outputs of the last step and
/// the points in contact (the next solve's first guess).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedPatch {
    pub outputs: PatchOutputs,
    pub active: Vec<bool>,
    /// The bristles (empty for a tire without shear).
    #[serde(default)]
    pub shear: ShearState,
    /// The free wheel (zero for a prescribed spin).
    #[serde(default)]
    pub wheel: WheelState,
}

impl fmt::Display for RoadTireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RoadTireError::Parameter(e) => e.fmt(f),
            RoadTireError::NonFiniteInput { name, value } => write!(f, "input {name} = {value} is not finite"),
            RoadTireError::InvalidStep(h) => write!(f, "step size {h} must be finite and > 0"),
            RoadTireError::Ring(e) => write!(f, "{e}"),
            RoadTireError::Undamped => {
                write!(f, "the ring has no damping (damping.zeta = 0), so it has no steady state to settle into")
            }
            RoadTireError::InvalidPatch(why) => write!(f, "invalid saved patch: {why}"),
            RoadTireError::NegativeBrake(b) => {
                write!(
                    f,
                    "input wheel.brake = {b} is out of range: it must be finite and >= 0 (a friction torque capacity)"
                )
            }
            RoadTireError::TooManySubsteps { step, substep } => write!(
                f,
                "a step of {step} s in substeps of contact.h = {substep} s would take more than {MAX_SUBSTEPS} substeps; \
                 take shorter communication steps or a longer contact.h"
            ),
        }
    }
}

impl std::error::Error for RoadTireError {}

/// The most substeps one communication step may take (about a second of computing).
pub const MAX_SUBSTEPS: f64 = 1e5;

/// The most long substeps [`RoadTire::settle`] takes to find the road under the settled tread.
pub const SETTLE_PASSES: usize = 8;

/// Per-point working storage of a substep, sized once.
#[derive(Clone, Debug, Default)]
struct Buffers {
    geometry: Vec<PointGeometry>,
    /// The ring's deflection at the points at the start of the substep: where the road is sampled.
    w_now: Vec<f64>,
    w_free: Vec<f64>,
    dw_free: Vec<f64>,
    /// dw/dphi of the free response.
    free_slopes: Vec<f64>,
    /// The influence's w at i per unit held load at j, radial and tangential, column-major
    /// (entry `[j * k + i]`), and the tread force k w + c (dw - omega dw/dphi) the same way
    /// (from the influence: kept while it is).
    w_radial: Vec<f64>,
    w_tangential: Vec<f64>,
    tread_radial: Vec<f64>,
    tread_tangential: Vec<f64>,
    /// The tread force row-major (entry `[i * k + j]`), for the rows of the maps.
    tread_radial_rows: Vec<f64>,
    tread_tangential_rows: Vec<f64>,
    force_offset: Vec<f64>,
    /// The maps of the solve, column-major: entry `[j * k + i]` is the force (depth) at i per
    /// unit normal force at j.
    force_map: Vec<f64>,
    depth_offset: Vec<f64>,
    depth_map: Vec<f64>,
    forces: Vec<f64>,
    radial: Vec<f64>,
    tangential: Vec<f64>,
    /// The bits of each point's (radial, tangential) projection the K x K maps were built for;
    /// empty or `None` when they must be rebuilt (new influence).
    maps_of: Option<Vec<(u64, u64)>>,
    /// The points whose projection changed since the maps were built.
    changed: Vec<usize>,
    /// Each point's hint of where it lies on the road (see [`Surface::height_and_slope`]).
    road_cursors: Vec<usize>,
    /// Each point's radial and tangential projection, and the radial one times the point's
    /// arc length.
    radials: Vec<f64>,
    tangentials: Vec<f64>,
    arc_radials: Vec<f64>,
    /// A row of a map, before it is stored into its column-major place.
    row: Vec<f64>,
    /// The shear's storage (sized when the shear acts).
    shear: ShearBuffers,
}

/// Per-point working storage of the shear (docs/road.md, "Tread shear").
#[derive(Clone, Debug, Default)]
struct ShearBuffers {
    /// v at the points now, and at the end of the substep without patch loads.
    v_now: Vec<f64>,
    v_free: Vec<f64>,
    /// w of the free response before the last substep's shear loads were added to it.
    w_free_plain: Vec<f64>,
    /// v per unit held load, radial and tangential (row-major, kept with the influence).
    v_radial: Vec<f64>,
    v_tangential: Vec<f64>,
    /// The points in contact, their problem, compliance (row-major on them) and solution.
    contact: Vec<usize>,
    points: Vec<ShearPoint>,
    compliance: Vec<f64>,
    sigma0: Vec<f64>,
    /// The share of the substep each point in contact was in contact (below 1 where the
    /// material entered within it).
    slip_share: Vec<f64>,
    transported: Vec<f64>,
    forces: Vec<f64>,
    sticking: Vec<bool>,
    /// Each point's shear force along the road's tangent (0 out of contact).
    point_forces: Vec<f64>,
    work: ShearWorkspace,
}

impl Buffers {
    fn with_points(k: usize) -> Self {
        let (v, m) = (vec![0.0; k], vec![0.0; k * k]);
        Self {
            geometry: vec![PointGeometry::default(); k],
            w_now: v.clone(),
            w_free: v.clone(),
            dw_free: v.clone(),
            free_slopes: v.clone(),
            w_radial: m.clone(),
            w_tangential: m.clone(),
            tread_radial: m.clone(),
            tread_tangential: m.clone(),
            tread_radial_rows: m.clone(),
            tread_tangential_rows: m.clone(),
            force_offset: v.clone(),
            force_map: m.clone(),
            depth_offset: v.clone(),
            depth_map: m,
            forces: v.clone(),
            radial: v.clone(),
            tangential: v,
            maps_of: None,
            changed: Vec::with_capacity(k),
            road_cursors: vec![0; k],
            radials: Vec::with_capacity(k),
            tangentials: Vec::with_capacity(k),
            arc_radials: Vec::with_capacity(k),
            row: vec![0.0; k],
            shear: ShearBuffers::default(),
        }
    }
}

/// The ring on a road.
#[derive(Clone, Debug)]
pub struct RoadTire<R, S> {
    ring: R,
    road: S,
    params: ContactParameters,
    angles: Vec<f64>,
    /// (sin, cos) of each angle.
    directions: Vec<(f64, f64)>,
    /// Tributary arc length of each point [m] (trapezoidal: half at the ends).
    arc_lengths: Vec<f64>,
    hub: HubMotion,
    omega: f64,
    time: f64,
    influence: Influence,
    influence_key: Option<(u64, u64)>,
    buffers: Buffers,
    work: Workspace,
    outputs: PatchOutputs,
    /// The solver's active set at the start of the step, put back with the outputs if a later
    /// substep fails (storage reused).
    active_at_step_start: Vec<bool>,
    /// The bristles, and their state at the start of the step (put back like the active set).
    shear: ShearState,
    shear_at_step_start: ShearState,
    wheel: WheelState,
    /// The spin the influence was built at, in free spin (kept while the spin stays within
    /// [`SPIN_TOLERANCE`] of it).
    influence_omega: f64,
}

/// The relative change of a free spin beyond which the influence is rebuilt (and 0.05 rad/s at
/// the least): the ring's step is exact at every spin, the solve's maps one rebuild behind.
pub const SPIN_TOLERANCE: f64 = 5e-3;

impl<R: PatchRing, S: Surface> RoadTire<R, S> {
    pub fn new(ring: R, road: S, params: ContactParameters) -> Result<Self, RoadTireError> {
        params.validate().map_err(RoadTireError::Parameter)?;
        let k = params.points;
        let angles: Vec<f64> = params.angles().collect();
        let spacing = ring.radius() * params.spacing();
        let arc_lengths = (0..k).map(|j| if j == 0 || j == k - 1 { 0.5 * spacing } else { spacing }).collect();
        Ok(Self {
            ring,
            road,
            params,
            directions: angles.iter().map(|a| a.sin_cos()).collect(),
            angles,
            arc_lengths,
            hub: HubMotion::default(),
            omega: 0.0,
            time: 0.0,
            influence: Influence::zeros(k),
            influence_key: None,
            buffers: Buffers::with_points(k),
            work: Workspace::with_points(k),
            active_at_step_start: Vec::with_capacity(k),
            shear: ShearState::with_points(k),
            shear_at_step_start: ShearState::with_points(k),
            wheel: WheelState::default(),
            influence_omega: 0.0,
            outputs: PatchOutputs::default(),
        })
    }

    pub fn ring(&self) -> &R {
        &self.ring
    }

    pub fn ring_mut(&mut self) -> &mut R {
        &mut self.ring
    }

    pub fn road(&self) -> &S {
        &self.road
    }

    pub fn parameters(&self) -> &ContactParameters {
        &self.params
    }

    /// The contact points' fixed-frame angles [rad].
    pub fn angles(&self) -> &[f64] {
        &self.angles
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    pub fn hub(&self) -> &HubMotion {
        &self.hub
    }

    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// The hub's motion at the start of the next step. Refused, changing nothing, if a value is
    /// not finite.
    pub fn set_hub(&mut self, hub: HubMotion) -> Result<(), RoadTireError> {
        if let Some((name, value)) = hub.named().into_iter().find(|(_, v)| !v.is_finite()) {
            return Err(RoadTireError::NonFiniteInput { name, value });
        }
        self.hub = hub;
        Ok(())
    }

    pub fn set_omega(&mut self, omega: f64) -> Result<(), RoadTireError> {
        if !omega.is_finite() {
            return Err(RoadTireError::NonFiniteInput { name: "omega", value: omega });
        }
        self.omega = omega;
        Ok(())
    }

    /// The free wheel's drive torque and brake capacity [N m], held over the next steps; refused,
    /// changing nothing, if not finite or the brake negative.
    pub fn set_wheel_torques(&mut self, torque: f64, brake: f64) -> Result<(), RoadTireError> {
        if !torque.is_finite() {
            return Err(RoadTireError::NonFiniteInput { name: "wheel.torque", value: torque });
        }
        if !(brake.is_finite() && brake >= 0.0) {
            return Err(RoadTireError::NegativeBrake(brake));
        }
        (self.wheel.torque, self.wheel.brake) = (torque, brake);
        Ok(())
    }

    /// The free wheel's angle and inputs.
    pub fn wheel(&self) -> &WheelState {
        &self.wheel
    }

    /// The patch of the last step.
    pub fn outputs(&self) -> &PatchOutputs {
        &self.outputs
    }

    /// The road height below the wheel centre [m].
    pub fn road_height(&self) -> f64 {
        self.road.height(self.hub.x)
    }

    /// Advances by `step` in substeps of at most `contact.h`, the hub along its quadratic path.
    /// On error the tire is unchanged.
    pub fn step(&mut self, step: f64) -> Result<(), RoadTireError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(RoadTireError::InvalidStep(step));
        }
        let count = self.params.substeps(step);
        if count > MAX_SUBSTEPS {
            return Err(RoadTireError::TooManySubsteps { step, substep: self.params.substep });
        }
        let h = step / count;
        let start = self.hub;
        self.ring.set_motion(self.omega, start.ax, start.az).map_err(RoadTireError::Ring)?;
        self.ring.checkpoint();
        // The substeps that succeed before one fails leave the outputs and the first guess of
        // the next solve: both are put back with the ring.
        let outputs = self.outputs;
        self.active_at_step_start.clear();
        self.active_at_step_start.extend_from_slice(self.work.active());
        let shear = self.params.shear.active();
        if shear {
            self.shear_at_step_start.clone_from(&self.shear);
        }
        let free = self.params.wheel.free;
        let (omega_at_start, wheel_at_start) = (self.omega, self.wheel);
        let mut unconverged = 0;
        for s in 1..=count as usize {
            let from = start.advanced(h * (s - 1) as f64);
            let result = if free {
                self.ring.set_motion(self.omega, start.ax, start.az).map_err(RoadTireError::Ring).and_then(|()| {
                    let report = self.substep(h, &start.advanced(h * s as f64), shear.then_some(&from))?;
                    self.advance_spin(h);
                    Ok(report)
                })
            } else {
                self.substep(h, &start.advanced(h * s as f64), shear.then_some(&from))
            };
            match result {
                Ok(report) => unconverged += usize::from(!report.converged),
                Err(e) => {
                    self.ring.rollback();
                    self.outputs = outputs;
                    self.work.restore_active(&self.active_at_step_start);
                    if shear {
                        self.shear.clone_from(&self.shear_at_step_start);
                    }
                    (self.omega, self.wheel) = (omega_at_start, wheel_at_start);
                    return Err(e);
                }
            }
        }
        self.outputs.unconverged_solves = unconverged;
        self.hub = start.advanced(step);
        self.outputs.slip = slip(self.hub.vx, self.omega, self.ring.radius());
        self.outputs.spin = self.omega;
        self.time += step;
        Ok(())
    }

    /// Puts the tire in its steady state under the hub's present position and spin, the hub held
    /// (its vertical velocity and accelerations taken as zero): one substep so long that every
    /// mode has decayed, solved like any other, repeated while the road sampled at the settled
    /// deflection differs from the road it was solved on (at most [`SETTLE_PASSES`] times; once
    /// on a plane). Time and hub are unchanged. The bristles start undeflected and take no part
    /// (the steady shear of free rolling, omega = v_x / r, is none).
    pub fn settle(&mut self) -> Result<(), RoadTireError> {
        let long = self.ring.settling_time().ok_or(RoadTireError::Undamped)?;
        self.shear.clear();
        let hub = HubMotion { vz: 0.0, ax: 0.0, az: 0.0, ..self.hub };
        self.ring.set_motion(self.omega, 0.0, 0.0).map_err(RoadTireError::Ring)?;
        for _ in 0..SETTLE_PASSES {
            self.ring.checkpoint();
            if let Err(e) = self.substep(long, &hub, None) {
                self.ring.rollback();
                return Err(e);
            }
            let solved_on = self.buffers.geometry.clone();
            self.sample_road(&hub);
            let b = &self.buffers;
            // 1 nm and 1e-9 of the normal: far below a piece of road the tread moved onto (a cleat's
            // millimetres), above the second-order change of a curved road between passes.
            let same = solved_on.iter().zip(&b.geometry).zip(&b.w_now).all(|((old, new), &w)| {
                let depth = |g: &PointGeometry| g.depth + g.radial * w;
                (depth(old) - depth(new)).abs() < 1e-9
                    && (old.normal[0] - new.normal[0]).abs() < 1e-9
                    && (old.normal[1] - new.normal[1]).abs() < 1e-9
            });
            if same {
                break;
            }
        }
        Ok(())
    }

    /// A roll at `speed` [m/s] with the hub at the fixed `height` [m], rolling without slip
    /// (omega = speed / radius), as the enveloping test rolls it (docs/road.md, "Enveloping"):
    /// the tire settled with the hub at `from`, then stepped by `h` until the hub reaches `to`,
    /// `record` called after each step. The hub is set at the start of each step and moves at
    /// `speed` within it.
    pub fn roll_at_fixed_height(
        &mut self,
        (height, speed): (f64, f64),
        (from, to): (f64, f64),
        h: f64,
        mut record: impl FnMut(&Self),
    ) -> Result<(), RoadTireError> {
        self.set_omega(speed / self.ring.radius())?;
        let hub = |x: f64| HubMotion { x, z: height, vx: speed, ..Default::default() };
        self.set_hub(hub(from))?;
        self.settle()?;
        let steps = ((to - from) / (speed * h)).round() as usize;
        for k in 1..=steps {
            self.set_hub(hub(from + (k - 1) as f64 * speed * h))?;
            self.step(h)?;
            record(self);
        }
        Ok(())
    }

    /// The patch beyond the ring, for a saved state.
    pub fn saved_patch(&self) -> SavedPatch {
        let shear = if self.params.shear.active() { self.shear.clone() } else { ShearState::default() };
        let wheel = WheelState { spin_of_influence: self.influence_omega, ..self.wheel };
        SavedPatch { outputs: self.outputs, active: self.work.active().to_vec(), shear, wheel }
    }

    /// The bristles' state (docs/road.md, "Tread shear").
    pub fn shear_state(&self) -> &ShearState {
        &self.shear
    }

    /// Restores [`Self::saved_patch`]; refused, changing nothing, if it does not fit.
    pub fn restore_patch(&mut self, saved: &SavedPatch) -> Result<(), RoadTireError> {
        let o = &saved.outputs;
        if saved.active.len() != self.params.points {
            return Err(RoadTireError::InvalidPatch("the number of contact points differs"));
        }
        if ![o.fx, o.fz, o.x, o.length, o.penetration, o.sliding, o.slip, o.spin].iter().all(|v| v.is_finite()) {
            return Err(RoadTireError::InvalidPatch("a value is not finite"));
        }
        let k = self.params.points;
        let no_shear = saved.shear == ShearState::default();
        if !no_shear && !saved.shear.fits(k) {
            return Err(RoadTireError::InvalidPatch(
                "the shear state does not fit the contact points or is not finite",
            ));
        }
        let w = &saved.wheel;
        if ![w.angle, w.torque, w.brake, w.spin_of_influence].iter().all(|v| v.is_finite()) || w.brake < 0.0 {
            return Err(RoadTireError::InvalidPatch("the wheel's state is not finite or its brake negative"));
        }
        self.wheel = *w;
        self.influence_omega = w.spin_of_influence;
        self.outputs = *o;
        self.work.set_active(&saved.active);
        if no_shear {
            self.shear.clear();
        } else {
            self.shear.clone_from(&saved.shear);
        }
        Ok(())
    }

    /// Each point's geometry against the road where its tread is now (the ring's present
    /// deflection), with the hub at `hub`.
    fn sample_road(&mut self, hub: &HubMotion) {
        let (r, b) = (self.ring.radius(), &mut self.buffers);
        // The edges are rounded only where a face is within reach of the points (2 r covers the
        // tread's bulge): elsewhere the road is taken as it is, without a search per point.
        let mut face_near = false;
        let reach = 2.0 * r + self.params.edge_radius;
        self.road.faces(hub.x - reach, hub.x + reach, &mut |_, _, _| face_near = true);
        let radius = if face_near { self.params.edge_radius } else { 0.0 };
        let road = RoundedEdges { road: &self.road, radius };
        self.ring.deflection(&self.angles, &mut b.w_now);
        let points = b.geometry.iter_mut().zip(&self.directions).zip(&b.w_now).zip(&mut b.road_cursors);
        for (((g, &direction), &w_now), cursor) in points {
            *g = point_geometry_in_direction(&road, hub, self.omega, r, w_now, direction, cursor);
        }
    }

    /// One substep of `h` that ends with the hub at `hub`: the free response, the implicit
    /// tread solve, then the ring stepped with the solved loads. With the hub's start `from`
    /// (the shear acting), the bristles are solved too (docs/road.md, "Tread shear").
    fn substep(&mut self, h: f64, hub: &HubMotion, from: Option<&HubMotion>) -> Result<SolveReport, RoadTireError> {
        // A free spin changes at every substep: the influence follows it beyond a tolerance.
        let key_omega = if self.params.wheel.free {
            let kept = self.influence_omega;
            // At rest exactly: a wheel held by its brake must not creep on maps of a spin it had.
            let stopped = self.omega == 0.0 && kept != 0.0;
            if stopped || (self.omega - kept).abs() > SPIN_TOLERANCE * self.omega.abs().max(10.0) {
                self.influence_omega = self.omega;
            }
            self.influence_omega
        } else {
            self.omega
        };
        let key = (h.to_bits(), key_omega.to_bits());
        let (k, omega) = (self.params.points, self.omega);
        // dw/dphi by differences between neighbouring points (one-sided at the ends).
        let spacing = self.params.spacing();
        let derivative = |values: &[f64], i: usize, stride: usize, j: usize| {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(k - 1));
            (values[hi * stride + j] - values[lo * stride + j]) / ((hi - lo) as f64 * spacing)
        };
        let (stiffness, damping) = (self.params.tread_stiffness, self.params.tread_damping);
        if self.influence_key != Some(key) {
            // In free spin the influence is that of the kept spin, which a restored state builds
            // too: on a copy of the ring at that spin (the ring's own basis untouched).
            let mut probe = None;
            if self.params.wheel.free && key_omega.to_bits() != omega.to_bits() {
                let mut copy = self.ring.clone();
                copy.set_motion(key_omega, hub.ax, hub.az).map_err(RoadTireError::Ring)?;
                probe = Some(copy);
            }
            let ring = probe.as_mut().unwrap_or(&mut self.ring);
            ring.influence(h, &self.angles, &mut self.influence);
            self.influence_key = Some(key);
            let (inf, b) = (&self.influence, &mut self.buffers);
            for i in 0..k {
                for j in 0..k {
                    let (e, column_major) = (i * k + j, j * k + i);
                    let tread = |w: &[f64], dw: &[f64]| {
                        stiffness * w[e] + damping * (dw[e] - key_omega * derivative(w, i, k, j))
                    };
                    b.tread_radial_rows[e] = tread(&inf.w_radial, &inf.dw_radial);
                    b.tread_tangential_rows[e] = tread(&inf.w_tangential, &inf.dw_tangential);
                    b.tread_radial[column_major] = b.tread_radial_rows[e];
                    b.tread_tangential[column_major] = b.tread_tangential_rows[e];
                    b.w_radial[column_major] = inf.w_radial[e];
                    b.w_tangential[column_major] = inf.w_tangential[e];
                }
            }
            if let Some(maps) = b.maps_of.as_mut() {
                maps.clear();
            }
            if from.is_some() {
                let sb = &mut b.shear;
                sb.v_radial.resize(k * k, 0.0);
                sb.v_tangential.resize(k * k, 0.0);
                let ring = probe.as_mut().unwrap_or(&mut self.ring);
                ring.tangential_influence(h, &self.angles, &mut sb.v_radial, &mut sb.v_tangential);
            }
        } else if from.is_some() && self.buffers.shear.v_radial.len() != k * k {
            let sb = &mut self.buffers.shear;
            sb.v_radial.resize(k * k, 0.0);
            sb.v_tangential.resize(k * k, 0.0);
            self.ring.tangential_influence(h, &self.angles, &mut sb.v_radial, &mut sb.v_tangential);
        }
        let b = &mut self.buffers;
        self.ring.free_response(h, &self.angles, &mut b.w_free, &mut b.dw_free).map_err(RoadTireError::Ring)?;
        if from.is_some() {
            // The last substep's shear loads, held into this one, in the normal solve's free response.
            let sb = &mut b.shear;
            sb.v_now.resize(k, 0.0);
            sb.v_free.resize(k, 0.0);
            self.ring.tangential_deflection(&self.angles, &mut sb.v_now);
            self.ring.free_tangential(h, &self.angles, &mut sb.v_free).map_err(RoadTireError::Ring)?;
            sb.w_free_plain.clone_from(&b.w_free);
            let inf = &self.influence;
            let (radial, tangential) = (&self.shear.radial_load, &self.shear.tangential_load);
            for j in (0..k).filter(|&j| radial[j] != 0.0 || tangential[j] != 0.0) {
                for i in 0..k {
                    let e = i * k + j;
                    b.w_free[i] += inf.w_radial[e] * radial[j] + inf.w_tangential[e] * tangential[j];
                    b.dw_free[i] += inf.dw_radial[e] * radial[j] + inf.dw_tangential[e] * tangential[j];
                }
            }
        }
        self.sample_road(hub);
        let b = &mut self.buffers;
        // The K x K maps depend on the influence and on the points' projections only: entry
        // (i, j) on point i's and point j's (the load at j acts along the road's normal there,
        // the depth and force at i are along it at i). Only the rows and columns of the points
        // whose projection changed since the last substep are rebuilt (none on a flat stretch).
        let bits = |g: &PointGeometry| (g.radial.to_bits(), g.tangential.to_bits());
        b.changed.clear();
        match b.maps_of.as_ref() {
            Some(maps) if maps.len() == k => b.changed.extend((0..k).filter(|&i| maps[i] != bits(&b.geometry[i]))),
            _ => b.changed.extend(0..k),
        }
        if !b.changed.is_empty() {
            let (geometry, arcs, inf) = (&b.geometry, &self.arc_lengths, &self.influence);
            let (depth_map, force_map) = (&mut b.depth_map, &mut b.force_map);
            let (w_radial, w_tangential) = (&b.w_radial, &b.w_tangential);
            let (tread_radial, tread_tangential) = (&b.tread_radial, &b.tread_tangential);
            b.radials.clear();
            b.radials.extend(geometry.iter().map(|g| g.radial));
            b.tangentials.clear();
            b.tangentials.extend(geometry.iter().map(|g| g.tangential));
            b.arc_radials.clear();
            b.arc_radials.extend(geometry.iter().zip(arcs).map(|(g, ds)| ds * g.radial));
            // Entry (i, j): at i per unit normal force at j; column j from the column-major
            // influence and tread, row i from the row-major ones.
            let column = |j: usize, depth_column: &mut [f64], force_column: &mut [f64]| {
                let range = j * k..(j + 1) * k;
                let inputs = ColumnInputs {
                    scales: (&b.radials, &b.arc_radials),
                    load: (geometry[j].radial, geometry[j].tangential),
                    influence: (&w_radial[range.clone()], &w_tangential[range.clone()]),
                    tread: (&tread_radial[range.clone()], &tread_tangential[range]),
                };
                map_columns(&inputs, depth_column, force_column);
            };
            if 4 * b.changed.len() < k {
                let loads = (&b.radials[..], &b.tangentials[..]);
                for &c in &b.changed {
                    let range = c * k..(c + 1) * k;
                    column(c, &mut depth_map[range.clone()], &mut force_map[range.clone()]);
                    let influence = (&inf.w_radial[range.clone()], &inf.w_tangential[range.clone()]);
                    map_row(b.radials[c], loads, influence, &mut b.row);
                    for (entry, &value) in depth_map[c..].iter_mut().step_by(k).zip(&b.row) {
                        *entry = value;
                    }
                    let tread = (&b.tread_radial_rows[range.clone()], &b.tread_tangential_rows[range]);
                    map_row(b.arc_radials[c], loads, tread, &mut b.row);
                    for (entry, &value) in force_map[c..].iter_mut().step_by(k).zip(&b.row) {
                        *entry = value;
                    }
                }
            } else {
                let columns = depth_map.chunks_exact_mut(k).zip(force_map.chunks_exact_mut(k));
                for (j, (depth_column, force_column)) in columns.enumerate() {
                    column(j, depth_column, force_column);
                }
            }
            self.work.mark_changed(&b.changed);
            let maps = b.maps_of.get_or_insert_with(|| Vec::with_capacity(k));
            maps.clear();
            maps.extend(b.geometry.iter().map(bits));
        }
        // The free response's dw/dphi as `derivative` gives it, the inner points in one pass.
        b.free_slopes[0] = derivative(&b.w_free, 0, 1, 0);
        b.free_slopes[k - 1] = derivative(&b.w_free, k - 1, 1, 0);
        let two_spacings = 2.0 * spacing;
        for (slope, w) in b.free_slopes[1..k - 1].iter_mut().zip(b.w_free.windows(3)) {
            *slope = (w[2] - w[0]) / two_spacings;
        }
        let free = b.w_free.iter().zip(&b.dw_free).zip(&b.free_slopes);
        let offsets = b.depth_offset.iter_mut().zip(b.force_offset.iter_mut());
        for (((g, &ds), ((&w, &dw), &free_slope)), (depth_offset, force_offset)) in
            b.geometry.iter().zip(&self.arc_lengths).zip(free).zip(offsets)
        {
            let depth = g.depth + g.radial * w;
            let rate = g.depth_rate + g.radial * (dw - omega * free_slope);
            *depth_offset = depth;
            *force_offset = ds * (stiffness * depth + damping * rate);
        }
        let report =
            solve::solve(&b.force_offset, &b.force_map, &b.depth_offset, &b.depth_map, &mut self.work, &mut b.forces);
        for ((g, u), (radial, tangential)) in
            b.geometry.iter().zip(&b.forces).zip(b.radial.iter_mut().zip(b.tangential.iter_mut()))
        {
            *radial = u * g.radial;
            *tangential = u * g.tangential;
        }
        if let Some(from) = from {
            self.solve_shear(h, from, hub);
        }
        let b = &mut self.buffers;
        self.ring.step_loaded(h, &self.angles, &b.radial, &b.tangential).map_err(RoadTireError::Ring)?;
        self.outputs = patch_outputs(b, self.work.depths());
        if from.is_some() {
            self.add_shear_outputs();
        }
        Ok(report)
    }

    /// The free spin over a substep of `h` after the ring's step (docs/road.md, "The wheel"):
    /// `I domega/dt = torque + axle.My - brake`, the brake a friction torque that opposes the
    /// spin, never reverses it, and holds the rim at rest up to its capacity. I is the rim's and
    /// the ring's (whose rigid rotation follows the rim: the ring carries no Euler term).
    fn advance_spin(&mut self, h: f64) {
        let inertia = self.params.wheel.inertia + self.ring.polar_inertia();
        let (omega, brake) = (self.omega, self.wheel.brake);
        let net = self.wheel.torque + self.ring.hub_moment();
        let next = if omega == 0.0 {
            if net.abs() <= brake { 0.0 } else { h * (net - brake * net.signum()) / inertia }
        } else {
            let braked = omega + h * (net - brake * omega.signum()) / inertia;
            // Through zero within the substep: the rim stops there if the brake holds it.
            if braked.signum() != omega.signum() && net.abs() <= brake { 0.0 } else { braked }
        };
        self.wheel.angle += 0.5 * h * (omega + next);
        self.omega = next;
    }

    /// The bristles over a substep of `h` with the hub from `from` to `to`, the normal forces
    /// solved (docs/road.md, "Tread shear", "The solve"): transported, solved with the ring's
    /// compliance, and their loads added to the ring's (`buffers.radial`, `buffers.tangential`).
    fn solve_shear(&mut self, h: f64, from: &HubMotion, to: &HubMotion) {
        let k = self.params.points;
        let p = self.params.shear;
        let (omega, r, spacing) = (self.omega, self.ring.radius(), self.params.spacing());
        let (b, state, inf) = (&mut self.buffers, &mut self.shear, &self.influence);
        let sb = &mut b.shear;
        // 1. Transport: the material at phi_i now was at phi_i + omega h at the substep's start.
        sb.transported.clear();
        let first = self.angles[0];
        sb.transported
            .extend(self.angles.iter().map(|&a| shear::interpolate(&state.deflection, first, spacing, a + omega * h)));
        // 2. The points in contact and the slip displacement without shear forces.
        sb.contact.clear();
        sb.contact.extend((0..k).filter(|&j| b.forces[j] > 0.0));
        let s = sb.contact.len();
        // At a point whose upstream neighbour is out of contact the material entered at the
        // penetration's zero crossing between the two, a share `e` of the spacing upstream: its
        // deflection is linear from 0 there, and if it entered within the substep (the transport
        // over it, `courant` spacings, reaches beyond the crossing) it slipped only for the share
        // e / courant of the substep.
        let courant = omega.abs() * h / spacing;
        let depths = self.work.depths();
        sb.slip_share.clear();
        for &i in &sb.contact {
            let upstream = if omega > 0.0 { (i + 1 < k).then_some(i + 1) } else { i.checked_sub(1) };
            let entry = match upstream {
                Some(u) if omega != 0.0 && b.forces[u] <= 0.0 => {
                    let (di, du) = (depths[i], depths[u]);
                    Some(if di - du > 0.0 { (di / (di - du)).clamp(0.0, 1.0) } else { 1.0 })
                }
                _ => None,
            };
            sb.slip_share.push(match entry {
                Some(e) if courant >= e => {
                    sb.transported[i] = 0.0;
                    e / courant
                }
                Some(e) => {
                    sb.transported[i] = state.deflection[i] * (1.0 - courant / e);
                    1.0
                }
                None => 1.0,
            });
        }
        sb.sigma0.clear();
        sb.compliance.clear();
        sb.compliance.resize(s * s, 0.0);
        let tangent = |g: &PointGeometry| (g.normal[1], -g.normal[0]);
        let (dx, dz) = (to.x - from.x, to.z - from.z);
        for (row, &i) in sb.contact.iter().enumerate() {
            let gi = &b.geometry[i];
            let (c, t) = (gi.radial, gi.tangential);
            let (mut w_end, mut v_end) = (sb.w_free_plain[i], sb.v_free[i]);
            for &j in &sb.contact {
                let e = i * k + j;
                let (lr, lt) = (b.radial[j], b.tangential[j]);
                w_end += inf.w_radial[e] * lr + inf.w_tangential[e] * lt;
                v_end += sb.v_radial[e] * lr + sb.v_tangential[e] * lt;
            }
            let (tx, tz) = tangent(gi);
            let share = sb.slip_share[row];
            let slip = tx * dx + tz * dz - omega * r * h + c * (v_end - sb.v_now[i]) + t * (w_end - b.w_now[i]);
            sb.sigma0.push(share * slip);
            for (column, &j) in sb.contact.iter().enumerate() {
                let e = i * k + j;
                let gj = &b.geometry[j];
                // A unit shear force at j: radial load -t_j (toward the hub), tangential c_j.
                let (lr, lt) = (-gj.tangential, gj.radial);
                let dv = sb.v_radial[e] * lr + sb.v_tangential[e] * lt;
                let dw = inf.w_radial[e] * lr + inf.w_tangential[e] * lt;
                sb.compliance[row * s + column] = share * (c * dv + t * dw);
            }
        }
        // 3. The sticking and sliding forces.
        let damping_rate = p.damping / h;
        sb.points.clear();
        for (row, &i) in sb.contact.iter().enumerate() {
            let (ds, u) = (self.arc_lengths[i], b.forces[i]);
            let kappa = ds * (p.stiffness + damping_rate);
            let slid = state.sliding[i];
            sb.points.push(ShearPoint {
                free_force: ds * p.stiffness * sb.transported[i] - kappa * sb.sigma0[row],
                kappa,
                limit: if slid { p.mu_slide } else { p.mu } * u,
                slide: p.mu_slide * u,
                stuck: !slid,
            });
        }
        sb.forces.clear();
        sb.forces.resize(s, 0.0);
        sb.sticking.clear();
        sb.sticking.resize(s, true);
        shear::solve_shear(&sb.points, &sb.compliance, &mut sb.work, &mut sb.forces, &mut sb.sticking);
        // 4. The new deflections and the loads on the ring.
        state.clear();
        sb.point_forces.clear();
        sb.point_forces.resize(k, 0.0);
        for (row, &i) in sb.contact.iter().enumerate() {
            let f = sb.forces[row];
            let ds = self.arc_lengths[i];
            let sigma = sb.sigma0[row]
                + sb.compliance[row * s..(row + 1) * s].iter().zip(&sb.forces).map(|(g, f)| g * f).sum::<f64>();
            state.deflection[i] = if sb.sticking[row] {
                sb.transported[i] - sigma
            } else {
                (f / ds + damping_rate * sb.transported[i]) / (p.stiffness + damping_rate)
            };
            state.sliding[i] = !sb.sticking[row];
            let g = &b.geometry[i];
            state.radial_load[i] = -f * g.tangential;
            state.tangential_load[i] = f * g.radial;
            b.radial[i] += state.radial_load[i];
            b.tangential[i] += state.tangential_load[i];
            sb.point_forces[i] = f;
        }
    }

    /// The shear's part of the road force and the sliding share, after [`Self::solve_shear`].
    fn add_shear_outputs(&mut self) {
        let b = &self.buffers;
        let (mut loaded, mut sliding) = (0.0, 0.0);
        for &i in &b.shear.contact {
            let (g, f) = (&b.geometry[i], b.shear.point_forces[i]);
            self.outputs.fx += f * g.normal[1];
            self.outputs.fz -= f * g.normal[0];
            loaded += self.arc_lengths[i];
            if self.shear.sliding[i] {
                sliding += self.arc_lengths[i];
            }
        }
        self.outputs.sliding = if loaded > 0.0 { sliding / loaded } else { 0.0 };
    }
}

/// What a column of the depth and force maps is made of: the rows' scales (radial projection,
/// and it times the arc length), the load's projection (pr, pt), and the influence's and the
/// tread's columns (radial, tangential).
struct ColumnInputs<'a> {
    scales: (&'a [f64], &'a [f64]),
    load: (f64, f64),
    influence: (&'a [f64], &'a [f64]),
    tread: (&'a [f64], &'a [f64]),
}

/// A column of both maps: out_i = scale_i (radial_i pr + tangential_i pt), from the influence
/// into `depth` and from the tread into `force` (compiled for AVX2 too, without fused
/// multiply-adds: the same bits).
#[multiversion(targets("x86_64+avx+avx2"), dispatcher = "indirect")]
fn map_columns(inputs: &ColumnInputs, depth: &mut [f64], force: &mut [f64]) {
    let ((depth_scale, force_scale), (pr, pt)) = (inputs.scales, inputs.load);
    let (w_radial, w_tangential) = inputs.influence;
    let (tread_radial, tread_tangential) = inputs.tread;
    let influence = depth_scale.iter().zip(w_radial).zip(w_tangential);
    let tread = force_scale.iter().zip(tread_radial).zip(tread_tangential);
    for ((depth, force), (((s, r), t), ((fs, fr), ft))) in
        depth.iter_mut().zip(force.iter_mut()).zip(influence.zip(tread))
    {
        *depth = s * (r * pr + t * pt);
        *force = fs * (fr * pr + ft * pt);
    }
}

/// A row of a map: out_j = scale (radial_j pr_j + tangential_j pt_j) for the loads' projections
/// (pr_j, pt_j) (compiled like [`map_columns`]: the same bits as it gives the entry).
#[multiversion(targets("x86_64+avx+avx2"), dispatcher = "indirect")]
fn map_row(scale: f64, (pr, pt): (&[f64], &[f64]), (radial, tangential): (&[f64], &[f64]), out: &mut [f64]) {
    for ((((out, pr), pt), r), t) in out.iter_mut().zip(pr).zip(pt).zip(radial).zip(tangential) {
        *out = scale * (r * pr + t * pt);
    }
}

/// The resultant, centre of pressure, loaded length and largest penetration of solved forces,
/// with the `depths` of all points at them.
fn patch_outputs(b: &Buffers, depths: &[f64]) -> PatchOutputs {
    let k = b.forces.len();
    let mut out = PatchOutputs::default();
    let mut moment = 0.0;
    let depth = |i: usize| depths[i];
    let (mut first, mut last) = (None, None);
    for (i, (g, &u)) in b.geometry.iter().zip(&b.forces).enumerate() {
        if u > 0.0 {
            out.fx += u * g.normal[0];
            out.fz += u * g.normal[1];
            moment += u * g.normal[1] * g.x;
            out.points_in_contact += 1;
            out.penetration = out.penetration.max(depth(i));
            first.get_or_insert(i);
            last = Some(i);
        }
    }
    if let (Some(first), Some(last)) = (first, last) {
        out.x = if out.fz != 0.0 { moment / out.fz } else { 0.0 };
        // Each end of the patch lies where the penetration crosses zero toward the next point
        // out (linear between the two), or at the last point of the arc.
        let end = |inside: usize, outside: Option<usize>| match outside {
            Some(o) => {
                let (di, d_o) = (depth(inside), depth(o));
                let fraction = if di - d_o > 0.0 { (di / (di - d_o)).clamp(0.0, 1.0) } else { 0.0 };
                b.geometry[inside].x + fraction * (b.geometry[o].x - b.geometry[inside].x)
            }
            None => b.geometry[inside].x,
        };
        let rear = end(first, first.checked_sub(1));
        let front = end(last, (last + 1 < k).then_some(last + 1));
        out.length = (front - rear).max(0.0);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::FlatRoad;

    /// A stand-in ring for the patch logic: a rigid ring of mass m on a hub spring k and damper
    /// c in x and z (the ring's n = 1 mode alone), so w(phi) = X sin phi - Z cos phi. Stepped by
    /// RK4 in fixed substeps: a linear map, so its influence is exact for it.
    #[derive(Clone, Debug, Default)]
    struct RigidRing {
        state: [f64; 4],
        saved: [f64; 4],
        accel: [f64; 2],
        /// Loaded steps taken, and the one that fails (to test a refused step).
        loaded_steps: usize,
        failing_step: Option<usize>,
    }

    const M: f64 = 3.3;
    const K: f64 = 1.75e6;
    const C: f64 = 2000.0;
    const R: f64 = 0.3;

    impl RigidRing {
        fn advance(&self, h: f64, force: [f64; 2]) -> [f64; 4] {
            let f = |s: &[f64; 4]| {
                let a = |i: usize| (force[i] - K * s[i] - C * s[i + 2]) / M - self.accel[i];
                [s[2], s[3], a(0), a(1)]
            };
            let mut s = self.state;
            let n = 50;
            let dt = h / n as f64;
            for _ in 0..n {
                let k1 = f(&s);
                let k2 = f(&std::array::from_fn(|i| s[i] + 0.5 * dt * k1[i]));
                let k3 = f(&std::array::from_fn(|i| s[i] + 0.5 * dt * k2[i]));
                let k4 = f(&std::array::from_fn(|i| s[i] + dt * k3[i]));
                s = std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            }
            s
        }
        fn w(s: &[f64; 4], angle: f64) -> (f64, f64) {
            let (sin, cos) = angle.sin_cos();
            (s[0] * sin - s[1] * cos, s[2] * sin - s[3] * cos)
        }
        /// The translation's component along e_t.
        fn v(s: &[f64; 4], angle: f64) -> f64 {
            let (sin, cos) = angle.sin_cos();
            s[0] * cos + s[1] * sin
        }
        fn force(angles: &[f64], radial: &[f64], tangential: &[f64]) -> [f64; 2] {
            let mut f = [0.0; 2];
            for ((a, r), t) in angles.iter().zip(radial).zip(tangential) {
                let (sin, cos) = a.sin_cos();
                // -radial e_r + tangential e_t.
                f[0] += -r * sin + t * cos;
                f[1] += r * cos + t * sin;
            }
            f
        }
    }

    impl PatchRing for RigidRing {
        fn radius(&self) -> f64 {
            R
        }
        fn set_motion(&mut self, _omega: f64, ax: f64, az: f64) -> Result<(), String> {
            self.accel = [ax, az];
            Ok(())
        }
        fn influence(&mut self, h: f64, angles: &[f64], out: &mut Influence) {
            let k = angles.len();
            let rest = RigidRing { accel: [0.0; 2], ..Default::default() };
            for (j, &aj) in angles.iter().enumerate() {
                for (tangential, unit) in [(false, 1.0), (true, 1.0)] {
                    let (r, t) = if tangential { (0.0, unit) } else { (unit, 0.0) };
                    let s = rest.advance(h, Self::force(&[aj], &[r], &[t]));
                    for (i, &ai) in angles.iter().enumerate() {
                        let (w, dw) = Self::w(&s, ai);
                        let (wv, dwv) = if tangential {
                            (&mut out.w_tangential, &mut out.dw_tangential)
                        } else {
                            (&mut out.w_radial, &mut out.dw_radial)
                        };
                        wv[i * k + j] = w;
                        dwv[i * k + j] = dw;
                    }
                }
            }
        }
        fn free_response(&mut self, h: f64, angles: &[f64], w: &mut [f64], dw: &mut [f64]) -> Result<(), String> {
            let s = self.advance(h, [0.0; 2]);
            for (i, &a) in angles.iter().enumerate() {
                (w[i], dw[i]) = Self::w(&s, a);
            }
            Ok(())
        }
        fn deflection(&mut self, angles: &[f64], w: &mut [f64]) {
            for (w, &a) in w.iter_mut().zip(angles) {
                *w = Self::w(&self.state, a).0;
            }
        }
        fn tangential_deflection(&mut self, angles: &[f64], v: &mut [f64]) {
            for (v, &a) in v.iter_mut().zip(angles) {
                *v = Self::v(&self.state, a);
            }
        }
        fn free_tangential(&mut self, h: f64, angles: &[f64], v: &mut [f64]) -> Result<(), String> {
            let s = self.advance(h, [0.0; 2]);
            for (v, &a) in v.iter_mut().zip(angles) {
                *v = Self::v(&s, a);
            }
            Ok(())
        }
        fn tangential_influence(&mut self, h: f64, angles: &[f64], radial: &mut [f64], tangential: &mut [f64]) {
            let k = angles.len();
            let rest = RigidRing { accel: [0.0; 2], ..Default::default() };
            for (j, &aj) in angles.iter().enumerate() {
                let (sr, st) = (
                    rest.advance(h, Self::force(&[aj], &[1.0], &[0.0])),
                    rest.advance(h, Self::force(&[aj], &[0.0], &[1.0])),
                );
                for (i, &ai) in angles.iter().enumerate() {
                    radial[i * k + j] = Self::v(&sr, ai);
                    tangential[i * k + j] = Self::v(&st, ai);
                }
            }
        }
        fn step_loaded(&mut self, h: f64, angles: &[f64], radial: &[f64], tangential: &[f64]) -> Result<(), String> {
            self.loaded_steps += 1;
            if self.failing_step == Some(self.loaded_steps) {
                return Err("a failure on purpose".into());
            }
            self.state = self.advance(h, Self::force(angles, radial, tangential));
            Ok(())
        }
        fn checkpoint(&mut self) {
            self.saved = self.state;
        }
        fn rollback(&mut self) {
            self.state = self.saved;
        }
        fn settling_time(&mut self) -> Option<f64> {
            // e^-50 at the decay rate c / 2m.
            Some(50.0 * 2.0 * M / C)
        }
        fn hub_moment(&self) -> f64 {
            // A translation only: no moment on the hub.
            0.0
        }
        fn polar_inertia(&self) -> f64 {
            M * R * R
        }
    }

    fn settle(tire: &mut RoadTire<RigidRing, FlatRoad>, steps: usize) {
        for _ in 0..steps {
            tire.step(1e-3).unwrap();
        }
    }

    /// The static road force of the rigid stand-in on a flat road with the hub held at
    /// `hub_z`: the ring moves up by Z until K Z balances the tread, each point's penetration
    /// being r cos phi - hub_z + cos phi w with w = -Z cos phi (first order: the tangential part
    /// of the translation does not enter). Bisection to the last bit.
    fn static_road_force(params: &ContactParameters, hub_z: f64) -> f64 {
        let angles: Vec<f64> = params.angles().collect();
        let spacing = R * params.spacing();
        let k = angles.len();
        let tread = |z: f64| -> f64 {
            angles
                .iter()
                .enumerate()
                .map(|(j, a)| {
                    let ds = if j == 0 || j == k - 1 { 0.5 * spacing } else { spacing };
                    let depth = R * a.cos() - hub_z - z * a.cos() * a.cos();
                    if depth > 0.0 { params.tread_stiffness * ds * depth } else { 0.0 }
                })
                .sum()
        };
        let (mut lo, mut hi) = (0.0, R);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if K * mid < tread(mid) { lo = mid } else { hi = mid }
        }
        tread(lo)
    }

    #[test]
    fn a_held_hub_settles_where_the_hub_spring_and_the_tread_balance() {
        // Flat road, hub at 0.29 m: 10 mm of geometric penetration at the bottom.
        let params = ContactParameters { points: 41, ..Default::default() };
        let mut tire = RoadTire::new(RigidRing::default(), FlatRoad, params).unwrap();
        tire.set_hub(HubMotion { z: 0.29, ..Default::default() }).unwrap();
        settle(&mut tire, 400);
        let fz = static_road_force(&params, 0.29);
        let out = tire.outputs();
        // Settled over 0.4 s (the hub mode at 116 Hz with damping ratio 0.42 decays by e^-120):
        // the force agrees to 1e-6 relative (the bisection is exact; what is left is rounding).
        assert!((out.fz - fz).abs() < 1e-6 * fz, "{} vs {fz}", out.fz);
        assert!(out.fx.abs() < 1e-9 * fz && out.x.abs() < 1e-9);
        assert!(out.length > 0.0 && out.penetration > 0.0 && out.penetration < 0.01);
    }

    #[test]
    fn stiff_tread_and_long_substeps_stay_stable() {
        // A tread a thousand times stiffer than the default at 1 ms substeps: the implicit solve
        // stays bounded and settles at the static force (an explicit penalty loop would diverge
        // at once: k ds h^2 / m is about 3e3 here).
        let params = ContactParameters { tread_stiffness: 1e9, substep: 1e-3, ..Default::default() };
        let mut tire = RoadTire::new(RigidRing::default(), FlatRoad, params).unwrap();
        tire.set_hub(HubMotion { z: 0.295, ..Default::default() }).unwrap();
        settle(&mut tire, 500);
        let fz = static_road_force(&params, 0.295);
        assert!((tire.outputs().fz - fz).abs() < 1e-6 * fz, "{} vs {fz}", tire.outputs().fz);
    }

    #[test]
    fn a_step_refused_at_a_later_substep_leaves_no_trace() {
        // Two tires run alike; the ring of one fails at the third of a step's four substeps,
        // when the patch is growing (the hub moving down into the road).
        let params = ContactParameters { points: 41, ..Default::default() };
        let hub = HubMotion { z: 0.295, vz: -2.0, ..Default::default() };
        let mut tires = [(); 2].map(|()| {
            let mut tire = RoadTire::new(RigidRing::default(), FlatRoad, params).unwrap();
            tire.set_hub(hub).unwrap();
            settle(&mut tire, 3);
            tire
        });
        let [refused, plain] = &mut tires;
        let before = (refused.saved_patch(), refused.ring.state);
        refused.ring.failing_step = Some(refused.ring.loaded_steps + 3);
        assert!(matches!(refused.step(4.0 * params.substep), Err(RoadTireError::Ring(_))));
        assert_eq!((refused.saved_patch(), refused.ring.state), before);
        // The patch did change over the first two substeps (else this test shows nothing).
        let mut probe = RoadTire::new(RigidRing::default(), FlatRoad, params).unwrap();
        probe.set_hub(hub).unwrap();
        settle(&mut probe, 3);
        probe.step(2.0 * params.substep).unwrap();
        assert_ne!(probe.saved_patch(), before.0);
        // The step taken again: both tires alike, to the bit.
        for tire in [&mut *refused, &mut *plain] {
            tire.step(4.0 * params.substep).unwrap();
        }
        assert_eq!((refused.saved_patch(), refused.ring.state), (plain.saved_patch(), plain.ring.state));
    }

    #[test]
    fn a_hub_far_above_the_road_has_no_contact() {
        let mut tire = RoadTire::new(RigidRing::default(), FlatRoad, ContactParameters::default()).unwrap();
        tire.set_hub(HubMotion { z: 2.0, ..Default::default() }).unwrap();
        settle(&mut tire, 3);
        assert_eq!(*tire.outputs(), PatchOutputs::default());
    }

    #[test]
    fn non_finite_inputs_are_refused_and_change_nothing() {
        let mut tire = RoadTire::new(RigidRing::default(), FlatRoad, ContactParameters::default()).unwrap();
        let before = *tire.hub();
        let bad = HubMotion { vz: f64::NAN, ..Default::default() };
        assert_eq!(tire.set_hub(bad).unwrap_err().to_string(), "input hub.vz = NaN is not finite");
        assert_eq!(*tire.hub(), before);
        assert!(tire.step(0.0).is_err() && tire.step(f64::INFINITY).is_err());
    }
}
