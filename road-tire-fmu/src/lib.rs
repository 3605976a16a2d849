//! The road-mode tire (`road_tire::RoadTire` on the REF ring) as an FMI 2.0 co-simulation FMU on
//! fmu-kit: the variable table ([`description`]), the model ([`RoadTireModel`]) and the exported
//! fmi2 functions ([`exports`]). docs/road.md gives the physics, the defaults and how to wire it
//! into a vehicle model.
//!
//! The rules are those of the other FMUs: fmu-kit refuses what the table forbids (type,
//! causality, a fixed parameter after initialization, a non-finite Real, an Integer out of range,
//! calls out of sequence); the model refuses values out of range, and road files that cannot be
//! read, with a message naming the variable (or the file and line) and the value.

pub mod description;

use description::{
    Binding, INFO, PROFILE_POINTS, PROPAGATOR_EXACT, PROPAGATOR_PERTURBATION, RoadVariable, SPIN_FREE, SPIN_PRESCRIBED,
    variables,
};
use fmu_kit::{CallResult, FmiState, FmuModel, Generated, Logger, ModelInfo, OK, WARNING};
use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::Road;
use road_tire::{ContactParameters, HubMotion, PatchOutputs, RingPatch, RoadSurface, RoadTire};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

/// The variable table, built once per process (immutable).
pub fn table() -> &'static [RoadVariable] {
    static TABLE: OnceLock<Vec<RoadVariable>> = OnceLock::new();
    TABLE.get_or_init(variables)
}

/// The generated modelDescription.xml, GUID and README table of the table.
pub fn generated() -> &'static Generated {
    static GENERATED: OnceLock<Generated> = OnceLock::new();
    // The table is checked by the tests; a failure here is a bug of description.rs.
    GENERATED.get_or_init(|| Generated::of(&INFO, table()).expect("the road tire's variable table is valid"))
}

/// The GUID; fmi2Instantiate refuses any other.
pub fn guid() -> &'static str {
    &generated().guid
}

/// Penetration beyond which the first-order geometry no longer holds [m]: the step goes on, with
/// a warning.
pub const DEEP_PENETRATION: f64 = 0.1;

/// The disagreement between a set position's change over a step and the velocities that the
/// FMU allows before it warns, in speed [m/s]: [`hub_jump`] adds the velocities' own change.
pub const HUB_JUMP_SPEED: f64 = 0.05;
/// ... and that fraction of the speed.
pub const HUB_JUMP_FRACTION: f64 = 0.05;

/// Where the hub's set positions disagree with its velocities over the step from `before` (the
/// hub at the start of the last step, of `step` seconds) to `now` (the hub as set for the next):
/// the position's change over the step implies a mean velocity (x1 - x0) / h, which any
/// consistent integration of the velocities puts within (v0, v1) widened by |a0| h. It is
/// compared with (v0 + v1) / 2, allowing [`HUB_JUMP_SPEED`] + [`HUB_JUMP_FRACTION`] max |v| +
/// |v1 - v0| + |a0| h. Positions the master does not set are dead-reckoned and always agree.
/// Returns the position's name, its implied velocity and the mean velocity given.
pub fn hub_jump(before: &HubMotion, step: f64, now: &HubMotion) -> Option<(&'static str, f64, f64)> {
    let axes = [
        ("hub.x", before.x, now.x, before.vx, now.vx, before.ax),
        ("hub.z", before.z, now.z, before.vz, now.vz, before.az),
    ];
    axes.into_iter().find_map(|(name, x0, x1, v0, v1, a0)| {
        let implied = (x1 - x0) / step;
        let given = 0.5 * (v0 + v1);
        let tolerance = HUB_JUMP_SPEED + HUB_JUMP_FRACTION * v0.abs().max(v1.abs()) + (v1 - v0).abs() + a0.abs() * step;
        ((implied - given).abs() > tolerance).then_some((name, implied, given))
    })
}

type Tire = RoadTire<RingPatch, Arc<RoadSurface>>;

/// One instance's road-mode tire: what an FMU state holds.
#[derive(Clone, Debug)]
pub struct RoadTireModel {
    ring: TireParameters,
    propagator: PropagatorKind,
    gravity: f64,
    init_equilibrium: bool,
    contact: ContactParameters,
    road_file: String,
    /// road.v: the track on an OpenCRG road [m].
    road_v: f64,
    /// The road of `road_file` on the track `road_v`, read when either was set.
    road: Arc<RoadSurface>,
    /// The FMU's resources folder, for relative road files.
    resources: Option<PathBuf>,
    /// The hub and spin as set before initialization; from then on the tire holds them.
    pending: (HubMotion, f64),
    /// wheel.torque and wheel.brake as set before initialization.
    pending_wheel: (f64, f64),
    /// Input derivatives set for the next step, in the order of [`derivative_slot`].
    derivatives: [Option<f64>; 4],
    start_time: f64,
    tire: Option<Tire>,
    warned_deep: bool,
    /// Whether the FMU has warned that the patch left an OpenCRG road's grid.
    warned_outside: bool,
    warned_supercritical: bool,
    warned_travel: bool,
    /// The hub at the start of the last step taken (as set, with its input derivatives) and the
    /// step's size: what the next step's set positions are checked against.
    last_step: Option<(HubMotion, f64)>,
    warned_jump: bool,
    /// `init.Fz`: the axle load of the start [N]; 0 = start at hub.z.
    init_load: f64,
    /// `init.hub.z` once initialized: the hub height of the start.
    start_hub_z: f64,
}

/// What fmi2SetXxx changes, saved so that a refused call keeps none of it.
#[derive(Clone, Debug)]
pub struct Settable {
    ring: TireParameters,
    propagator: PropagatorKind,
    gravity: f64,
    init_equilibrium: bool,
    contact: ContactParameters,
    road_file: String,
    road_v: f64,
    road: Arc<RoadSurface>,
    pending: (HubMotion, f64),
    pending_wheel: (f64, f64),
    derivatives: [Option<f64>; 4],
    hub: Option<(HubMotion, f64)>,
    wheel: Option<(f64, f64)>,
    init_load: f64,
}

const OVERFLOW: &str = "the value is too large to represent (an extreme parameter or input); restore an earlier FMU \
                        state or reset";

/// The flat road of an empty `road.file`.
fn flat_road() -> Arc<RoadSurface> {
    Arc::new(RoadSurface::new(Road::flat()))
}

/// The order-1 input derivatives the FMU honours: those of hub.x, hub.z, hub.vx and hub.vz are
/// the velocity and acceleration of the hub's path over the next step.
fn derivative_slot(binding: Binding) -> Option<usize> {
    match binding {
        Binding::HubX => Some(0),
        Binding::HubZ => Some(1),
        Binding::HubVx => Some(2),
        Binding::HubVz => Some(3),
        _ => None,
    }
}

fn hub_field(hub: &mut HubMotion, binding: Binding) -> Option<&mut f64> {
    Some(match binding {
        Binding::HubX => &mut hub.x,
        Binding::HubZ => &mut hub.z,
        Binding::HubVx => &mut hub.vx,
        Binding::HubVz => &mut hub.vz,
        Binding::HubAx => &mut hub.ax,
        Binding::HubAz => &mut hub.az,
        _ => return None,
    })
}

impl RoadTireModel {
    fn new(resources: Option<PathBuf>) -> Self {
        let ring = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
        Self {
            ring,
            propagator: PropagatorKind::FullDamping,
            gravity: description::GRAVITY_START,
            init_equilibrium: true,
            contact: ContactParameters::default(),
            road_file: String::new(),
            road_v: 0.0,
            road: flat_road(),
            resources,
            pending: (HubMotion { z: ring.radius, ..Default::default() }, 0.0),
            pending_wheel: (0.0, 0.0),
            derivatives: [None; 4],
            start_time: 0.0,
            tire: None,
            warned_deep: false,
            warned_outside: false,
            warned_supercritical: false,
            warned_travel: false,
            last_step: None,
            warned_jump: false,
            init_load: 0.0,
            start_hub_z: ring.radius,
        }
    }

    /// wheel.torque and wheel.brake: the tire's once it exists.
    fn wheel_torques(&self) -> (f64, f64) {
        match &self.tire {
            Some(t) => (t.wheel().torque, t.wheel().brake),
            None => self.pending_wheel,
        }
    }

    /// The hub and spin: the tire's once it exists.
    fn hub(&self) -> (HubMotion, f64) {
        match &self.tire {
            Some(t) => (*t.hub(), t.omega()),
            None => self.pending,
        }
    }

    /// Resolves `road.file`: absolute as given; else in the FMU's resources folder, then in the
    /// working directory.
    fn resolve(&self, file: &str) -> Result<PathBuf, String> {
        let path = Path::new(file);
        if path.is_absolute() {
            return Ok(path.to_owned());
        }
        let candidates: Vec<PathBuf> = self.resources.iter().map(|r| r.join(path)).chain([path.to_owned()]).collect();
        candidates.iter().find(|p| p.is_file()).cloned().ok_or_else(|| {
            let tried: Vec<String> = candidates.iter().map(|p| p.display().to_string()).collect();
            format!("road.file = \"{file}\": no such file (tried {}); the value was not set", tried.join(", "))
        })
    }

    /// The road of `file` on the track `v` (road.v).
    fn read_road(&self, file: &str, v: f64) -> Result<Arc<RoadSurface>, String> {
        if file.is_empty() {
            return Ok(flat_road());
        }
        let path = self.resolve(file)?;
        let road = Road::from_file(&path).map_err(|e| format!("road.file = \"{file}\": {e}; the value was not set"))?;
        let road = road.on_track(v).map_err(|e| format!("road.v = {v}: {e}; the value was not set"))?;
        Ok(Arc::new(RoadSurface::new(road)))
    }

    /// A tire built from the parameters, at the pending hub and spin, settled if
    /// `init.equilibrium` says so.
    fn build_tire(&self) -> Result<Tire, String> {
        self.ring.check_static_stiffness().map_err(|e| e.to_string())?;
        let mut ring = RingTire::new(self.ring, self.propagator).map_err(|e| e.to_string())?;
        ring.set_gravity(self.gravity).map_err(|e| e.to_string())?;
        ring.set_time(self.start_time);
        let mut tire =
            RoadTire::new(RingPatch::new(ring), Arc::clone(&self.road), self.contact).map_err(|e| e.to_string())?;
        let (hub, omega) = self.pending;
        tire.set_hub(hub).map_err(|e| e.to_string())?;
        tire.set_omega(omega).map_err(|e| e.to_string())?;
        tire.set_wheel_torques(self.pending_wheel.0, self.pending_wheel.1).map_err(|e| e.to_string())?;
        tire.set_time(self.start_time);
        if self.init_equilibrium && self.init_load > 0.0 {
            tire.settle_under_load(self.init_load, |t| t.ring().ring().axle_load().fz)
                .map_err(|e| format!("init.equilibrium = true, init.Fz = {}: {e}", self.init_load))?;
        } else if self.init_equilibrium {
            tire.settle().map_err(|e| format!("init.equilibrium = true: {e}"))?;
        }
        Ok(tire)
    }

    fn settable(&self) -> Settable {
        Settable {
            ring: self.ring,
            propagator: self.propagator,
            gravity: self.gravity,
            init_equilibrium: self.init_equilibrium,
            contact: self.contact,
            road_file: self.road_file.clone(),
            road_v: self.road_v,
            road: Arc::clone(&self.road),
            pending: self.pending,
            pending_wheel: self.pending_wheel,
            derivatives: self.derivatives,
            hub: self.tire.as_ref().map(|t| (*t.hub(), t.omega())),
            wheel: self.tire.as_ref().map(|t| (t.wheel().torque, t.wheel().brake)),
            init_load: self.init_load,
        }
    }

    fn set_ring_parameter(&mut self, parameter: ref_ring::Parameter, value: f64) -> Result<(), String> {
        let spec = parameter.spec();
        let mut ring = self.ring;
        spec.set(&mut ring, value);
        spec.check(&ring).map_err(|e| format!("{e}; the value was not set"))?;
        ring.validate().map_err(|e| format!("{e}; the value was not set"))?;
        self.ring = ring;
        Ok(())
    }

    fn set_contact(&mut self, binding: Binding, value: f64) -> Result<(), String> {
        let mut c = self.contact;
        match binding {
            Binding::TreadStiffness => c.tread_stiffness = value,
            Binding::TreadDamping => c.tread_damping = value,
            Binding::TreadEdgeRadius => c.edge_radius = value,
            Binding::ContactArc => c.arc = value,
            Binding::ContactSubstep => c.substep = value,
            Binding::ContactPoints => c.points = value as usize,
            Binding::TreadShearStiffness => c.shear.stiffness = value,
            Binding::TreadShearDamping => c.shear.damping = value,
            Binding::TreadMu => c.shear.mu = value,
            Binding::TreadMuSlide => c.shear.mu_slide = value,
            Binding::WheelInertia => c.wheel.inertia = value,
            _ => return Err("not a contact parameter".into()),
        }
        c.validate().map_err(|e| format!("{e}; the value was not set"))?;
        self.contact = c;
        Ok(())
    }

    /// The Real outputs, from the tire (`None` before initialization: from a tire built for the
    /// purpose).
    fn output(&self, tire: &Tire, binding: Binding) -> f64 {
        let (patch, axle) = (tire.outputs(), tire.ring().ring().axle_load());
        match binding {
            Binding::AxleFx => axle.fx,
            Binding::AxleFz => axle.fz,
            Binding::AxleMy => axle.my,
            Binding::ContactFx => patch.fx,
            Binding::ContactFz => patch.fz,
            Binding::ContactX => patch.x,
            Binding::ContactLength => patch.length,
            Binding::ContactPenetration => patch.penetration,
            Binding::RoadZ => tire.road_height(),
            Binding::InitHubZ if self.tire.is_some() => self.start_hub_z,
            Binding::InitHubZ => tire.hub().z,
            Binding::RingW(k) => tire.ring().ring().radial_displacement_at(TAU * k as f64 / PROFILE_POINTS as f64),
            Binding::ContactSliding => patch.sliding,
            Binding::SlipKappa => patch.slip,
            Binding::WheelRe => self.ring.radius,
            Binding::WheelOmega => patch.spin,
            Binding::WheelAngle => tire.wheel().angle,
            _ => f64::NAN,
        }
    }

    /// Whether the lower arc of the ring around hub.x reaches beyond an OpenCRG road's grid,
    /// where its border mode decides the height.
    fn outside_the_grid(&self, hub_x: f64) -> bool {
        // Once a step: the grid's range is read without allocating (not Road::extent).
        let Some((first, last)) = self.road.road().grid_extent() else { return false };
        let reach = self.ring.radius * self.contact.arc.sin();
        hub_x - reach < first || hub_x + reach > last
    }

    #[cold]
    fn warn_outside(&mut self, log: &Logger, hub_x: f64) -> fmi_sys::fmi2::fmi2Status {
        self.warned_outside = true;
        let (first, last) = self.road.road().grid_extent().unwrap_or_default();
        log.log(
            WARNING,
            &format!(
                "hub.x = {hub_x} m: the contact patch leaves the OpenCRG grid of road.file (u = {first} to {last} m); \
                 beyond it the file's border mode gives the height (by default the end heights held); warned once"
            ),
        );
        WARNING
    }

    /// The critical speed of Eq. 39 of the ring's parameters [rad/s]; infinite where no mode has one.
    fn omega_critical(&self) -> f64 {
        ref_ring::modal::critical_speed(&self.ring).unwrap_or(f64::INFINITY)
    }

    /// Warns once when the spin exceeds the ring's critical speed (Eq. 39), as ref_tire does; the
    /// step is taken all the same.
    #[inline]
    fn warn_if_supercritical(&mut self, log: &Logger) -> fmi_sys::fmi2::fmi2Status {
        let Some(tire) = &self.tire else { return OK };
        match tire.ring().ring().critical_speed() {
            Some(critical) if !self.warned_supercritical && tire.omega().abs() > critical => {
                self.warn_supercritical(log, tire.omega(), critical)
            }
            _ => OK,
        }
    }

    #[cold]
    fn warn_supercritical(&mut self, log: &Logger, omega: f64, critical: f64) -> fmi_sys::fmi2::fmi2Status {
        self.warned_supercritical = true;
        let damped = match self.ring.damping {
            ref_ring::Damping::ModalRatio(z) => z > 0.0,
            ref_ring::Damping::Distributed { radial, tangential } => radial + tangential > 0.0,
        };
        let consequence = if damped {
            "with damping the n = 1 response grows exponentially (Sec. 6.2); the forces are not physical"
        } else {
            "the undamped ring stays bounded, but any damping would make it grow"
        };
        log.log(WARNING, &format!("omega = {omega} rad/s exceeds omega_critical = {critical} rad/s: {consequence}"));
        WARNING
    }

    /// Warns once when the hub travels further along the road in one substep than the contact
    /// points are apart (r times their angular spacing): a road feature shorter than that can be
    /// passed between two substeps without being felt. The step is taken all the same.
    #[inline]
    fn warn_if_travel_exceeds_spacing(
        &mut self,
        log: &Logger,
        start: &HubMotion,
        step: f64,
    ) -> fmi_sys::fmi2::fmi2Status {
        if self.warned_travel {
            return OK;
        }
        let substep = step / self.contact.substeps(step);
        // |vx| is largest at an end of the step (vx is linear in time over it).
        let speed = start.vx.abs().max((start.vx + start.ax * step).abs());
        let (travel, spacing) = (speed * substep, self.ring.radius * self.contact.spacing());
        if travel <= spacing {
            return OK;
        }
        self.warn_travel(log, speed, substep, travel, spacing)
    }

    #[cold]
    fn warn_travel(
        &mut self,
        log: &Logger,
        speed: f64,
        substep: f64,
        travel: f64,
        spacing: f64,
    ) -> fmi_sys::fmi2::fmi2Status {
        self.warned_travel = true;
        log.log(
            WARNING,
            &format!(
                "the hub travels {travel} m along the road in one substep of {substep} s (at hub.vx = {speed} m/s), more \
                 than the contact points' spacing of {spacing} m (ring.r times 2 contact.arc / (contact.points - 1)): \
                 road features shorter than that can be skipped; set contact.h below {} s",
                spacing / speed
            ),
        );
        WARNING
    }

    /// Warns once when the positions set for the next step disagree with the velocities
    /// ([`hub_jump`]): the hub jumps while its velocity says otherwise (a position driven from a
    /// table with its velocity left at 0). The step is taken all the same.
    #[inline]
    fn warn_if_hub_jumps(&mut self, log: &Logger, now: &HubMotion) -> fmi_sys::fmi2::fmi2Status {
        match self.last_step {
            Some((before, step)) if !self.warned_jump => match hub_jump(&before, step, now) {
                Some((name, implied, given)) => self.warn_jump(log, name, implied, given, step),
                None => OK,
            },
            _ => OK,
        }
    }

    #[cold]
    fn warn_jump(
        &mut self,
        log: &Logger,
        name: &str,
        implied: f64,
        given: f64,
        step: f64,
    ) -> fmi_sys::fmi2::fmi2Status {
        self.warned_jump = true;
        let velocity = if name == "hub.x" { "hub.vx" } else { "hub.vz" };
        log.log(
            WARNING,
            &format!(
                "{name} was set to move at {implied} m/s over the last step of {step} s, but {velocity} says {given} m/s: \
                 the hub jumps. The contact feels {velocity} (the tread damper, the hub's path within a step), so \
                 set the velocities that go with the positions; a position that is not set again is dead-reckoned \
                 from the velocities (docs/road.md, \"The hub inputs\")"
            ),
        );
        WARNING
    }

    #[cold]
    fn warn_deep(&mut self, log: &Logger, patch: &PatchOutputs) -> fmi_sys::fmi2::fmi2Status {
        self.warned_deep = true;
        log.log(
            WARNING,
            &format!(
                "contact.penetration = {} m exceeds {DEEP_PENETRATION} m: the hub is driven far into the road, beyond \
                 the first-order contact geometry; the forces stay finite but are not physical",
                patch.penetration
            ),
        );
        WARNING
    }
}

impl FmuModel for RoadTireModel {
    type Binding = Binding;
    type Settable = Settable;
    type Snapshot = Payload;

    const INFO: ModelInfo<'static> = INFO;

    fn table() -> &'static [RoadVariable] {
        table()
    }

    fn instantiate(guid: &str, resource_location: Option<&str>, log: &Logger) -> Result<Self, String> {
        fmu_kit::check_guid(guid, self::guid())?;
        let resources = resource_location.and_then(fmu_kit::resource_dir);
        log.log(OK, &format!("instantiated (resourceLocation = {})", resource_location.unwrap_or("none")));
        Ok(Self::new(resources))
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<(), String> {
        self.start_time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> CallResult {
        let tire = self.build_tire()?;
        self.start_hub_z = tire.hub().z;
        self.tire = Some(tire);
        let road = if self.road_file.is_empty() { "a flat road".to_owned() } else { format!("\"{}\"", self.road_file) };
        let how = if self.init_equilibrium { "settled" } else { "at rest" };
        log.log(OK, &format!("initialized on {road}, the ring {how}"));
        Ok(self.warn_if_supercritical(log))
    }

    fn do_step(&mut self, communication_point: f64, step: f64, log: &Logger) -> CallResult {
        let derivatives = std::mem::take(&mut self.derivatives);
        let Some(tire) = self.tire.as_mut() else { return Err("the model is not initialized".into()) };
        let before = *tire.hub();
        let mut hub = before;
        for (slot, value) in derivatives.iter().enumerate() {
            if let Some(v) = value {
                *[&mut hub.vx, &mut hub.vz, &mut hub.ax, &mut hub.az][slot] = *v;
            }
        }
        tire.set_hub(hub).map_err(|e| e.to_string())?;
        tire.set_time(communication_point);
        if let Err(e) = tire.step(step) {
            // RoadTire::step leaves the tire unchanged on error.
            let _ = tire.set_hub(before);
            return Err(format!("at t = {communication_point}: {e}; the step was not taken"));
        }
        let (patch, hub_x) = (*tire.outputs(), tire.hub().x);
        let jump = self.warn_if_hub_jumps(log, &hub);
        self.last_step = Some((hub, step));
        let travel = self.warn_if_travel_exceeds_spacing(log, &hub, step);
        let supercritical = self.warn_if_supercritical(log);
        if patch.penetration > DEEP_PENETRATION && !self.warned_deep {
            return Ok(self.warn_deep(log, &patch));
        }
        let outside =
            if !self.warned_outside && self.outside_the_grid(hub_x) { self.warn_outside(log, hub_x) } else { OK };
        // One status: every warning above has been logged.
        Ok([jump, travel, supercritical, outside].into_iter().find(|&s| s != OK).unwrap_or(OK))
    }

    fn time(&self) -> f64 {
        self.tire.as_ref().map_or(self.start_time, RoadTire::time)
    }

    fn reset(&mut self) {
        *self = Self::new(self.resources.clone());
    }

    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let table = table();
        let built;
        let tire = match &self.tire {
            Some(t) => Some(t),
            None if vrs.iter().any(|&vr| table[vr as usize].causality == fmu_kit::Causality::Output) => {
                built = self.build_tire()?;
                Some(&built)
            }
            None => None,
        };
        let (mut hub, omega) = self.hub();
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let var = &table[vr as usize];
            *value = match var.binding {
                Binding::Ring(p) => p.spec().get(&self.ring).unwrap_or(0.0),
                Binding::Gravity => self.gravity,
                Binding::RoadV => self.road_v,
                Binding::TreadStiffness => self.contact.tread_stiffness,
                Binding::TreadDamping => self.contact.tread_damping,
                Binding::TreadEdgeRadius => self.contact.edge_radius,
                Binding::ContactArc => self.contact.arc,
                Binding::ContactSubstep => self.contact.substep,
                Binding::TreadShearStiffness => self.contact.shear.stiffness,
                Binding::TreadShearDamping => self.contact.shear.damping,
                Binding::TreadMu => self.contact.shear.mu,
                Binding::TreadMuSlide => self.contact.shear.mu_slide,
                Binding::WheelInertia => self.contact.wheel.inertia,
                Binding::WheelTorque => self.wheel_torques().0,
                Binding::WheelBrake => self.wheel_torques().1,
                Binding::Omega => omega,
                // Infinite where no mode has a critical speed: the one value not refused as such.
                Binding::OmegaCritical => {
                    *value = self.omega_critical();
                    continue;
                }
                Binding::InitLoad => self.init_load,
                b => match (hub_field(&mut hub, b), tire) {
                    (Some(field), _) => *field,
                    (None, Some(tire)) if var.causality == fmu_kit::Causality::Output => self.output(tire, b),
                    _ => return Err(var.not_of_type("Real")),
                },
            };
            if !value.is_finite() {
                return Err(format!("{} = {}: {OVERFLOW}", var.name, *value));
            }
        }
        Ok(())
    }

    fn get_integer(&self, var: &RoadVariable) -> Option<i32> {
        match var.binding {
            Binding::Ring(p) => p.spec().get(&self.ring).map(|v| v as i32),
            Binding::Propagator => Some(match self.propagator {
                PropagatorKind::Perturbation => PROPAGATOR_PERTURBATION,
                PropagatorKind::FullDamping => PROPAGATOR_EXACT,
            }),
            Binding::ContactPoints => Some(self.contact.points as i32),
            Binding::WheelSpin => Some(if self.contact.wheel.free { SPIN_FREE } else { SPIN_PRESCRIBED }),
            _ => None,
        }
    }

    fn get_boolean(&self, var: &RoadVariable) -> Option<bool> {
        match var.binding {
            Binding::InitEquilibrium => Some(self.init_equilibrium),
            Binding::TreadShear => Some(self.contact.shear.enabled),
            _ => None,
        }
    }

    fn get_string(&self, var: &RoadVariable) -> Option<String> {
        (var.binding == Binding::RoadFile).then(|| self.road_file.clone())
    }

    fn set_real(&mut self, var: &RoadVariable, value: f64) -> Result<(), String> {
        match var.binding {
            Binding::Omega => match self.tire.as_mut() {
                // A free spin is a state: omega was its start value.
                Some(_) if self.contact.wheel.free => Ok(()),
                Some(t) => t.set_omega(value).map_err(|e| e.to_string()),
                None => {
                    self.pending.1 = value;
                    Ok(())
                }
            },
            Binding::InitLoad if !ref_ring::Range::NonNegative.allows(value) => Err(format!(
                "init.Fz = {value} is out of range: it must be finite and >= 0 (0: start at hub.z); the value was not set"
            )),
            Binding::InitLoad => {
                self.init_load = value;
                Ok(())
            }
            Binding::Ring(p) => self.set_ring_parameter(p, value),
            Binding::Gravity if !ref_ring::Range::NonNegative.allows(value) => {
                Err(format!("gravity = {value} is out of range: it must be finite and >= 0; the value was not set"))
            }
            Binding::Gravity => {
                self.gravity = value;
                Ok(())
            }
            Binding::RoadV => {
                // The track of the road now: a track that meets no surface is refused here.
                self.road = Arc::new(RoadSurface::new(
                    self.road
                        .road()
                        .clone()
                        .on_track(value)
                        .map_err(|e| format!("road.v = {value}: {e}; the value was not set"))?,
                ));
                self.road_v = value;
                Ok(())
            }
            b @ (Binding::TreadStiffness
            | Binding::TreadDamping
            | Binding::TreadEdgeRadius
            | Binding::ContactArc
            | Binding::ContactSubstep
            | Binding::TreadShearStiffness
            | Binding::TreadShearDamping
            | Binding::TreadMu
            | Binding::TreadMuSlide
            | Binding::WheelInertia) => self.set_contact(b, value),
            b @ (Binding::WheelTorque | Binding::WheelBrake) => {
                let (mut torque, mut brake) = self.wheel_torques();
                if b == Binding::WheelTorque {
                    torque = value
                } else {
                    brake = value
                }
                match self.tire.as_mut() {
                    Some(t) => t.set_wheel_torques(torque, brake).map_err(|e| e.to_string()),
                    None if brake >= 0.0 => {
                        self.pending_wheel = (torque, brake);
                        Ok(())
                    }
                    None => Err(format!(
                        "input wheel.brake = {brake} is out of range: it must be finite and >= 0 (a friction torque \
                         capacity)"
                    )),
                }
            }
            b => {
                let mut hub = self.hub().0;
                let Some(field) = hub_field(&mut hub, b) else { return Err(format!("{} cannot be set", var.name)) };
                *field = value;
                match self.tire.as_mut() {
                    Some(t) => t.set_hub(hub).map_err(|e| e.to_string()),
                    None => {
                        self.pending.0 = hub;
                        Ok(())
                    }
                }
            }
        }
    }

    fn set_integer(&mut self, var: &RoadVariable, value: i32) -> Result<(), String> {
        match var.binding {
            Binding::Ring(p) => self.set_ring_parameter(p, value as f64),
            Binding::Propagator => {
                self.propagator =
                    if value == PROPAGATOR_EXACT { PropagatorKind::FullDamping } else { PropagatorKind::Perturbation };
                Ok(())
            }
            Binding::ContactPoints => self.set_contact(Binding::ContactPoints, value as f64),
            Binding::WheelSpin => {
                // The kit keeps the value within the table's 1..=2.
                self.contact.wheel.free = value == SPIN_FREE;
                Ok(())
            }
            _ => Err(var.not_of_type("Integer")),
        }
    }

    fn set_boolean(&mut self, var: &RoadVariable, value: bool) -> Result<(), String> {
        match var.binding {
            Binding::InitEquilibrium => self.init_equilibrium = value,
            Binding::TreadShear => self.contact.shear.enabled = value,
            _ => return Err(var.not_of_type("Boolean")),
        }
        Ok(())
    }

    fn set_string(&mut self, var: &RoadVariable, value: &str) -> Result<(), String> {
        match var.binding {
            Binding::RoadFile => {
                // Read now: a bad file is refused here, naming its line, and nothing is kept.
                self.road = self.read_road(value, self.road_v)?;
                self.road_file = value.to_owned();
                Ok(())
            }
            _ => Err(var.not_of_type("String")),
        }
    }

    /// The order-1 derivatives of hub.x, hub.z, hub.vx and hub.vz give the hub's path over the
    /// next step; the others (of hub.ax, hub.az and omega) are accepted and not used: the path is
    /// quadratic and the spin is held over a step.
    fn set_real_input_derivative(&mut self, var: &RoadVariable, value: f64) -> Result<(), String> {
        match derivative_slot(var.binding) {
            Some(slot) => self.derivatives[slot] = Some(value),
            None if var.causality == fmu_kit::Causality::Input => {}
            None => return Err(format!("{} is not a Real input", var.name)),
        }
        Ok(())
    }

    /// The inputs (hub.*, omega and wheel.torque) refuse only values that are not finite, which the
    /// kit refuses before: a set of inputs needs no saved copy (no allocation on the step path).
    /// wheel.brake and init.Fz refuse negative values too.
    fn may_refuse(var: &RoadVariable) -> bool {
        var.causality != fmu_kit::Causality::Input || matches!(var.binding, Binding::WheelBrake | Binding::InitLoad)
    }

    fn save_settable(&self) -> Settable {
        self.settable()
    }

    fn restore_settable(&mut self, s: Settable) {
        (self.ring, self.propagator, self.gravity, self.init_equilibrium, self.contact) =
            (s.ring, s.propagator, s.gravity, s.init_equilibrium, s.contact);
        (self.road_file, self.road_v, self.road, self.pending, self.derivatives) =
            (s.road_file, s.road_v, s.road, s.pending, s.derivatives);
        self.pending_wheel = s.pending_wheel;
        self.init_load = s.init_load;
        if let (Some(tire), Some((hub, omega))) = (self.tire.as_mut(), s.hub) {
            // Both were accepted by this tire before.
            let _ = tire.set_hub(hub);
            let _ = tire.set_omega(omega);
        }
        if let (Some(tire), Some((torque, brake))) = (self.tire.as_mut(), s.wheel) {
            let _ = tire.set_wheel_torques(torque, brake);
        }
    }

    fn snapshot(&self) -> Payload {
        Payload::of(self)
    }

    fn restore(&self, state: FmiState, snapshot: Payload) -> Result<Self, String> {
        snapshot.restore(state, self)
    }
}

/// The tire's dynamic state in a serialized FMU state.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct SavedTire {
    ring: ref_ring::DynamicState,
    hub: HubMotion,
    omega: f64,
    time: f64,
    patch: road_tire::tire::SavedPatch,
}

/// The road-mode tire inside a serialized FMU state: the JSON fields that fmu-kit's envelope
/// (magic, version, length, CRC-32, GUID, FMI state) carries. The road is saved as its file
/// name and read again on restore.
#[derive(Serialize, Deserialize)]
pub struct Payload {
    ring: TireParameters,
    propagator: PropagatorKind,
    gravity: f64,
    init_equilibrium: bool,
    contact: ContactParameters,
    road_file: String,
    /// road.v; absent in states saved before the FMU had it: 0.
    #[serde(default)]
    road_v: f64,
    pending: (HubMotion, f64),
    #[serde(default)]
    pending_wheel: (f64, f64),
    start_time: f64,
    warned_deep: bool,
    #[serde(default)]
    warned_outside: bool,
    #[serde(default)]
    warned_supercritical: bool,
    #[serde(default)]
    warned_travel: bool,
    #[serde(default)]
    last_step: Option<(HubMotion, f64)>,
    #[serde(default)]
    warned_jump: bool,
    tire: Option<SavedTire>,
    #[serde(default)]
    init_load: f64,
    #[serde(default)]
    start_hub_z: f64,
}

impl Payload {
    fn of(m: &RoadTireModel) -> Self {
        let tire = m.tire.as_ref().map(|t| SavedTire {
            ring: t.ring().ring().dynamic_state(),
            hub: *t.hub(),
            omega: t.omega(),
            time: t.time(),
            patch: t.saved_patch(),
        });
        Self {
            ring: m.ring,
            propagator: m.propagator,
            gravity: m.gravity,
            init_equilibrium: m.init_equilibrium,
            contact: m.contact,
            road_file: m.road_file.clone(),
            road_v: m.road_v,
            pending: m.pending,
            pending_wheel: m.pending_wheel,
            start_time: m.start_time,
            warned_deep: m.warned_deep,
            warned_outside: m.warned_outside,
            warned_supercritical: m.warned_supercritical,
            warned_travel: m.warned_travel,
            last_step: m.last_step,
            warned_jump: m.warned_jump,
            tire,
            init_load: m.init_load,
            start_hub_z: m.start_hub_z,
        }
    }

    /// Checks the content and rebuilds the model, in the instance `current` (its resources).
    fn restore(self, state: FmiState, current: &RoadTireModel) -> Result<RoadTireModel, String> {
        let invalid = |e: String| format!("serialized state has an invalid parameter: {e}");
        self.ring.validate().map_err(|e| invalid(e.to_string()))?;
        self.contact.validate().map_err(|e| invalid(e.to_string()))?;
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return Err(invalid(format!("gravity = {}", self.gravity)));
        }
        let finite = self.pending.0.named().iter().all(|(_, v)| v.is_finite())
            && self.pending.1.is_finite()
            && self.pending_wheel.0.is_finite()
            && self.pending_wheel.1.is_finite()
            && self.pending_wheel.1 >= 0.0
            && self.last_step.is_none_or(|(hub, step)| {
                hub.named().iter().all(|(_, v)| v.is_finite()) && step > 0.0 && step.is_finite()
            })
            && self.start_time.is_finite()
            && self.road_v.is_finite()
            && self.start_hub_z.is_finite()
            && self.init_load.is_finite()
            && self.init_load >= 0.0;
        if !finite {
            return Err("serialized state holds a non-finite value".into());
        }
        let mut model = RoadTireModel {
            ring: self.ring,
            propagator: self.propagator,
            gravity: self.gravity,
            init_equilibrium: self.init_equilibrium,
            contact: self.contact,
            road: current.read_road(&self.road_file, self.road_v).map_err(|e| format!("serialized state: {e}"))?,
            road_file: self.road_file,
            road_v: self.road_v,
            resources: current.resources.clone(),
            pending: self.pending,
            pending_wheel: self.pending_wheel,
            derivatives: [None; 4],
            start_time: self.start_time,
            tire: None,
            warned_deep: self.warned_deep,
            warned_outside: self.warned_outside,
            warned_supercritical: self.warned_supercritical,
            warned_travel: self.warned_travel,
            last_step: self.last_step,
            warned_jump: self.warned_jump,
            init_load: self.init_load,
            start_hub_z: self.start_hub_z,
        };
        if let Some(saved) = self.tire {
            let mut ring = RingTire::new(model.ring, model.propagator).map_err(|e| format!("serialized state: {e}"))?;
            ring.set_gravity(model.gravity).map_err(|e| format!("serialized state: {e}"))?;
            ring.set_dynamic_state(&saved.ring).map_err(|e| format!("serialized state: {e}"))?;
            let mut tire = RoadTire::new(RingPatch::new(ring), Arc::clone(&model.road), model.contact)
                .map_err(|e| format!("serialized state: {e}"))?;
            tire.set_hub(saved.hub).map_err(|e| format!("serialized state: {e}"))?;
            tire.set_omega(saved.omega).map_err(|e| format!("serialized state: {e}"))?;
            if !saved.time.is_finite() {
                return Err("serialized state holds a non-finite value".into());
            }
            tire.set_time(saved.time);
            tire.restore_patch(&saved.patch).map_err(|e| format!("serialized state: {e}"))?;
            model.tire = Some(tire);
        }
        let consistent = match state {
            FmiState::Instantiated | FmiState::InitializationMode => model.tire.is_none(),
            FmiState::StepComplete | FmiState::Terminated => model.tire.is_some(),
            FmiState::Error => true,
        };
        if !consistent {
            return Err("serialized state is inconsistent: initialization state and model do not match".into());
        }
        Ok(model)
    }
}

/// The exported FMI 2.0 functions: fmu-kit's, for the road-mode tire.
pub mod exports {
    fmu_kit::export_fmi2!(crate::RoadTireModel);
}
