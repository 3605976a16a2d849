//! The quarter car (`quarter_car::QuarterCar`) as an FMI 2.0 co-simulation FMU on fmu-kit: the
//! variable table ([`description`]), the model ([`QuarterCarModel`]) and the exported fmi2
//! functions ([`exports`]). Build the FMU with `cargo run --release -p fmu-build -- --model
//! quarter-car` (target/fmu/quarter_car.fmu).
//!
//! The rules are the tire's (src/fmi/model.rs): fmu-kit refuses what the table forbids (wrong
//! type, a fixed parameter after initialization, a non-finite Real, an Integer out of range,
//! calls out of sequence); the model refuses parameters out of range with the quarter-car crate's
//! message ([`quarter_car::ParameterError`]).
//!
//! Initialization (`init.equilibrium` = true, docs/cosimulation.md): in Initialization Mode and at
//! fmi2ExitInitializationMode the car is placed at rest in the static equilibrium for its current
//! input `contact.w` ([`QuarterCar::place_at_equilibrium`]). In Initialization Mode its outputs are
//! those of that equilibrium with the static held inputs (axle.Fz = `axle.Fz0`, contact.dw = 0):
//! `contact.Fz` = `contact.Fz0` and `hub.az` = 0 whatever the inputs, so initialization has no
//! algebraic loop with the tire's `init.equilibrium`. From fmi2ExitInitializationMode on, the
//! outputs use the inputs as set (held over each step).
//!
//! Road mode (`contact.mode` = 2, [`quarter_car::ContactModel::External`]): a road-mode tire
//! carries the road; this FMU has no contact (`contact.Fz` = `contact.penetration` = 0), takes
//! only `axle.Fz` and gives the tire `hub.x`, `hub.z`, `hub.vx`, `hub.vz`, `hub.az`. Its
//! equilibrium start puts the hub at road.z(0) + `ring.r` - `tire.static_deflection`, or, with
//! `init.from_tire`, at the input `init.hub.z`: the height at which the road-mode tire, given the
//! car's static axle force through the output `init.Fz` (its `init.Fz`), carries it settled on its
//! own road (its `init.hub.z`). The exchange flows car -> tire -> car once: no loop
//! (docs/half-car.md, "Start on any road").
//!
//! `axle.extrapolation` = 1 ([`quarter_car::AxleForce::Extrapolated`]) extrapolates axle.Fz
//! linearly from the values set at the last two communication points; until a new value is set
//! after a step, the outputs use the force the ramp has reached (a Jacobi master reads them
//! first). `hub.az_mid` is the hub acceleration predicted for the middle of the next step. With
//! both, a road-mode tire couples at second order (docs/road.md, "Co-simulation").

pub mod description;

use description::{Binding, INFO, variables};
use fmu_kit::{CallResult, Causality, FmiState, FmuModel, Generated, Logger, ModelInfo, OK, Variable};
use quarter_car::{AxleForce, ContactModel, Inputs, Outputs, ParameterError, QuarterCar, QuarterCarParameters, State};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The variable table, built once per process (immutable).
pub fn table() -> &'static [Variable<Binding>] {
    static TABLE: OnceLock<Vec<Variable<Binding>>> = OnceLock::new();
    TABLE.get_or_init(variables)
}

/// The generated modelDescription.xml, GUID and README table of the table.
pub fn generated() -> &'static Generated {
    static GENERATED: OnceLock<Generated> = OnceLock::new();
    // The table is checked by the tests; a failure here is a bug of description.rs.
    GENERATED.get_or_init(|| Generated::of(&INFO, table()).expect("the quarter car's variable table is valid"))
}

/// The GUID; fmi2Instantiate refuses any other.
pub fn guid() -> &'static str {
    &generated().guid
}

/// The parameters of the table's start values (they are `QuarterCarParameters::default()`; the
/// tests check it).
pub fn default_parameters() -> QuarterCarParameters {
    QuarterCarParameters::default()
}

/// The inputs' start values.
pub fn default_inputs() -> Inputs {
    Inputs { axle_fz: description::AXLE_FZ_START, contact_w: description::CONTACT_W_START, contact_dw: 0.0 }
}

/// One instance's quarter car: what an FMU state holds.
#[derive(Clone, Debug)]
pub struct QuarterCarModel {
    params: QuarterCarParameters,
    init_equilibrium: bool,
    /// `tire.static_deflection` [m]: the road-mode equilibrium's tire deflection.
    tire_static_deflection: f64,
    /// `init.from_tire` and `init.hub.z` [m]: in road mode the hub at the tire's start height.
    from_tire: (bool, f64),
    /// The inputs as set; the car holds them over each step (axle.Fz: as `axle.extrapolation` says).
    inputs: Inputs,
    /// `axle.extrapolation`.
    axle_force: AxleForce,
    /// axle.Fz was set since the last step. If not, the car's own axle force acts (extrapolated
    /// along its ramp with `axle.extrapolation` = 1, else the value held).
    axle_fz_set: bool,
    start_time: f64,
    /// Built at fmi2ExitInitializationMode.
    car: Option<QuarterCar>,
}

/// What fmi2SetXxx changes, saved so that a refused call keeps none of it.
pub type Settable = (QuarterCarParameters, bool, f64, (bool, f64), Inputs, AxleForce, bool);

impl Default for QuarterCarModel {
    fn default() -> Self {
        Self {
            params: default_parameters(),
            init_equilibrium: true,
            tire_static_deflection: description::TIRE_STATIC_DEFLECTION_START,
            from_tire: (false, default_parameters().radius - description::TIRE_STATIC_DEFLECTION_START),
            inputs: default_inputs(),
            axle_force: default_axle_force(),
            axle_fz_set: false,
            start_time: 0.0,
            car: None,
        }
    }
}

/// `axle.extrapolation`'s start value.
fn default_axle_force() -> AxleForce {
    AxleForce::from_code(description::AXLE_EXTRAPOLATION_START).unwrap_or_default()
}

/// "parameter axle.extrapolation = 2 is not allowed: ...".
fn axle_force_from_code(code: i32) -> Result<AxleForce, String> {
    AxleForce::from_parameter(code).map_err(|e| e.to_string())
}

/// "hub.m = 0 ...; the value was not set", with the quarter-car crate's message.
fn parameter_message(e: &ParameterError) -> String {
    format!("{e}; the value was not set")
}

/// `tire.static_deflection` must be finite and >= 0 (a loaded tire is compressed).
fn check_static_deflection(value: f64) -> Result<(), String> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(format!("parameter tire.static_deflection = {value} is not allowed: it must be finite and >= 0"))
    }
}

const OVERFLOW: &str = "the value is too large to represent (an extreme parameter or input); restore an earlier FMU \
                        state or reset";

impl QuarterCarModel {
    /// The tire's static contact.w the equilibrium start uses: the input `contact.w` with the
    /// point contact; in road mode minus `tire.static_deflection`, or with `init.from_tire` what
    /// puts the hub at `init.hub.z` (hub.z = road.z + ring.r + contact.w).
    fn equilibrium_contact_w(&self, car: &QuarterCar) -> f64 {
        match (self.params.contact, self.from_tire) {
            (ContactModel::Point, _) => self.inputs.contact_w,
            (ContactModel::External, (true, hub_z)) => hub_z - car.outputs().road_z - self.params.radius,
            (ContactModel::External, (false, _)) => -self.tire_static_deflection,
        }
    }

    /// A car from the current parameters at the start time, placed as `init.equilibrium` says.
    /// At equilibrium its held inputs are the static ones; unloaded, the inputs as set.
    fn placed_car(&self) -> Result<QuarterCar, String> {
        let mut car = QuarterCar::new(self.params).map_err(|e| e.to_string())?;
        car.set_time(self.start_time);
        car.set_axle_force(self.axle_force);
        if self.init_equilibrium {
            // Legal but extreme masses or gravity: the static forces overflow (else the car's
            // check would blame the static axle.Fz it makes of them).
            let p = &self.params;
            let fz = p.static_contact_force();
            if !(fz.is_finite() && p.static_axle_force().is_finite()) {
                return Err(format!(
                    "init.equilibrium = true: the static contact force (body.m + hub.m + ring.m) gravity = ({} + {} \
                     + {}) {} = {fz}: {OVERFLOW}",
                    p.body_mass, p.hub_mass, p.ring_mass, p.gravity
                ));
            }
            let w = self.equilibrium_contact_w(&car);
            car.place_at_equilibrium(w).map_err(|e| format!("init.equilibrium = true: {e}"))?;
        } else {
            car.set_inputs(self.inputs).map_err(|e| e.to_string())?;
        }
        Ok(car)
    }

    /// The outputs now: of the initialized car with the inputs as set, or, before
    /// initialization is over, of the car as it would be placed.
    fn outputs(&self) -> Result<Outputs, String> {
        match &self.car {
            Some(car) => {
                let mut car = car.clone();
                car.set_inputs(self.acting_inputs(&car)).map_err(|e| e.to_string())?;
                Ok(car.outputs())
            }
            None => Ok(self.placed_car()?.outputs()),
        }
    }

    /// The inputs as set, but the car's own axle force if axle.Fz was not set since the last
    /// step (the same value when held; the ramp's end when extrapolated).
    fn acting_inputs(&self, car: &QuarterCar) -> Inputs {
        if self.axle_fz_set { self.inputs } else { Inputs { axle_fz: car.inputs().axle_fz, ..self.inputs } }
    }

    fn input_field(&mut self, binding: Binding) -> Option<&mut f64> {
        let i = &mut self.inputs;
        match binding {
            Binding::AxleFz => Some(&mut i.axle_fz),
            Binding::ContactW => Some(&mut i.contact_w),
            Binding::ContactDw => Some(&mut i.contact_dw),
            _ => None,
        }
    }
}

/// The parameter field a Real parameter is bound to.
fn parameter_field(p: &mut QuarterCarParameters, binding: Binding) -> Option<&mut f64> {
    Some(match binding {
        Binding::BodyMass => &mut p.body_mass,
        Binding::HubMass => &mut p.hub_mass,
        Binding::RingMass => &mut p.ring_mass,
        Binding::Radius => &mut p.radius,
        Binding::SuspensionStiffness => &mut p.suspension_stiffness,
        Binding::SuspensionDamping => &mut p.suspension_damping,
        Binding::SuspensionLength => &mut p.suspension_length,
        Binding::Gravity => &mut p.gravity,
        Binding::Omega => &mut p.omega,
        Binding::ContactStiffness => &mut p.contact_stiffness,
        Binding::ContactDamping => &mut p.contact_damping,
        Binding::RoadHeight => &mut p.road.height,
        Binding::RoadLength => &mut p.road.length,
        Binding::RoadStart => &mut p.road.start,
        _ => return None,
    })
}

impl FmuModel for QuarterCarModel {
    type Binding = Binding;
    type Settable = Settable;
    type Snapshot = Payload;

    const INFO: ModelInfo<'static> = INFO;

    fn table() -> &'static [Variable<Binding>] {
        table()
    }

    fn instantiate(guid: &str, _resource_location: Option<&str>, log: &Logger) -> Result<Self, String> {
        fmu_kit::check_guid(guid, self::guid())?;
        log.log(OK, "instantiated (no resources are needed)");
        Ok(Self::default())
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<(), String> {
        self.start_time = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> CallResult {
        let mut car = self.placed_car()?;
        car.set_inputs(self.inputs).map_err(|e| e.to_string())?;
        self.car = Some(car);
        self.axle_fz_set = false;
        let how = match (self.init_equilibrium, self.params.contact) {
            (false, _) => "unloaded".to_string(),
            (true, ContactModel::Point) => "at equilibrium for the input contact.w".to_string(),
            (true, ContactModel::External) if self.from_tire.0 => {
                format!("in road mode at equilibrium on the tire's start height init.hub.z = {}", self.from_tire.1)
            }
            (true, ContactModel::External) => {
                format!("in road mode at equilibrium for tire.static_deflection = {}", self.tire_static_deflection)
            }
        };
        log.log(OK, &format!("initialized {how}"));
        Ok(OK)
    }

    fn do_step(&mut self, communication_point: f64, step: f64, _log: &Logger) -> CallResult {
        let Some(car) = self.car.as_mut() else { return Err("the model is not initialized".into()) };
        let before = (car.time(), *car.inputs());
        let inputs = if self.axle_fz_set { self.inputs } else { Inputs { axle_fz: before.1.axle_fz, ..self.inputs } };
        car.set_inputs(inputs).map_err(|e| e.to_string())?;
        car.set_time(communication_point);
        if let Err(e) = car.step(step) {
            // QuarterCar::step leaves the state unchanged on error.
            car.set_time(before.0);
            let _ = car.set_inputs(before.1);
            return Err(format!("at t = {communication_point}: {e}; the step was not taken"));
        }
        self.axle_fz_set = false;
        Ok(OK)
    }

    fn time(&self) -> f64 {
        self.car.as_ref().map_or(self.start_time, QuarterCar::time)
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let table = table();
        let needs_outputs = vrs.iter().any(|&vr| table[vr as usize].causality == Causality::Output);
        let o = if needs_outputs { self.outputs()? } else { Outputs::default() };
        let (p, i) = (&self.params, &self.inputs);
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let var = &table[vr as usize];
            *value = match var.binding {
                Binding::StaticContactFz => p.static_contact_force(),
                Binding::StaticAxleFz => p.static_axle_force(),
                Binding::AxleFz => i.axle_fz,
                Binding::ContactW => i.contact_w,
                Binding::ContactDw => i.contact_dw,
                Binding::HubZ => o.hub_z,
                Binding::HubVz => o.hub_vz,
                Binding::HubAz => o.hub_az,
                Binding::HubAzMid => o.hub_az_mid,
                Binding::BodyZ => o.body_z,
                Binding::BodyVz => o.body_vz,
                Binding::BodyAz => o.body_az,
                Binding::SuspensionForce => o.suspension_force,
                Binding::ContactFz => o.contact_fz,
                Binding::Penetration => o.penetration,
                Binding::RoadZ => o.road_z,
                Binding::RoadX => o.road_x,
                Binding::WheelOmega => p.omega,
                Binding::HubX => o.hub_x,
                Binding::HubVx => o.hub_vx,
                Binding::TireStaticDeflection => self.tire_static_deflection,
                Binding::InitFz => p.static_axle_force(),
                Binding::InitHubZ => self.from_tire.1,
                binding => {
                    let mut p = *p;
                    match parameter_field(&mut p, binding) {
                        Some(field) => *field,
                        None => return Err(var.not_of_type("Real")),
                    }
                }
            };
            // An overflowed output or calculated parameter is refused, never returned.
            if !value.is_finite() {
                return Err(format!("{} = {}: {OVERFLOW}", var.name, *value));
            }
        }
        Ok(())
    }

    fn get_integer(&self, var: &Variable<Binding>) -> Option<i32> {
        match var.binding {
            Binding::RoadProfile => Some(self.params.road.kind.code()),
            Binding::ContactMode => Some(self.params.contact.code()),
            Binding::AxleExtrapolation => Some(self.axle_force.code()),
            _ => None,
        }
    }

    fn get_boolean(&self, var: &Variable<Binding>) -> Option<bool> {
        match var.binding {
            Binding::InitEquilibrium => Some(self.init_equilibrium),
            Binding::InitFromTire => Some(self.from_tire.0),
            _ => None,
        }
    }

    fn set_real(&mut self, var: &Variable<Binding>, value: f64) -> Result<(), String> {
        if let Some(field) = self.input_field(var.binding) {
            *field = value;
            self.axle_fz_set |= var.binding == Binding::AxleFz;
            return Ok(());
        }
        if var.binding == Binding::InitHubZ {
            self.from_tire.1 = value;
            return Ok(());
        }
        if var.binding == Binding::TireStaticDeflection {
            check_static_deflection(value).map_err(|e| format!("{e}; the value was not set"))?;
            self.tire_static_deflection = value;
            return Ok(());
        }
        let mut params = self.params;
        let Some(field) = parameter_field(&mut params, var.binding) else {
            return Err(format!("{} cannot be set", var.name));
        };
        *field = value;
        params.validate().map_err(|e| parameter_message(&e))?;
        self.params = params;
        Ok(())
    }

    fn set_integer(&mut self, var: &Variable<Binding>, value: i32) -> Result<(), String> {
        match var.binding {
            Binding::RoadProfile => self.params.set_road_profile_code(value).map_err(|e| parameter_message(&e)),
            Binding::ContactMode => self.params.set_contact_mode_code(value).map_err(|e| parameter_message(&e)),
            Binding::AxleExtrapolation => {
                self.axle_force = axle_force_from_code(value).map_err(|e| format!("{e}; the value was not set"))?;
                Ok(())
            }
            _ => Err(var.not_of_type("Integer")),
        }
    }

    fn set_boolean(&mut self, var: &Variable<Binding>, value: bool) -> Result<(), String> {
        match var.binding {
            Binding::InitEquilibrium => self.init_equilibrium = value,
            Binding::InitFromTire => self.from_tire.0 = value,
            _ => return Err(var.not_of_type("Boolean")),
        }
        Ok(())
    }

    /// The inputs and init.equilibrium take every value the kit accepts.
    fn may_refuse(var: &Variable<Binding>) -> bool {
        !matches!(
            var.binding,
            Binding::AxleFz
                | Binding::ContactW
                | Binding::ContactDw
                | Binding::InitEquilibrium
                | Binding::InitFromTire
                | Binding::InitHubZ
        )
    }

    fn save_settable(&self) -> Settable {
        (
            self.params,
            self.init_equilibrium,
            self.tire_static_deflection,
            self.from_tire,
            self.inputs,
            self.axle_force,
            self.axle_fz_set,
        )
    }

    fn restore_settable(&mut self, saved: Settable) {
        (
            self.params,
            self.init_equilibrium,
            self.tire_static_deflection,
            self.from_tire,
            self.inputs,
            self.axle_force,
            self.axle_fz_set,
        ) = saved;
    }

    fn snapshot(&self) -> Payload {
        Payload::of(self)
    }

    fn restore(&self, state: FmiState, snapshot: Payload) -> Result<Self, String> {
        snapshot.restore(state)
    }
}

/// The parameters in a serialized FMU state (the physics crate has no serde).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct SavedParameters {
    body_mass: f64,
    hub_mass: f64,
    ring_mass: f64,
    suspension_stiffness: f64,
    suspension_damping: f64,
    suspension_length: f64,
    gravity: f64,
    omega: f64,
    radius: f64,
    contact_stiffness: f64,
    contact_damping: f64,
    road_profile: i32,
    road_height: f64,
    road_length: f64,
    road_start: f64,
    contact_mode: i32,
}

impl SavedParameters {
    fn of(p: &QuarterCarParameters) -> Self {
        Self {
            body_mass: p.body_mass,
            hub_mass: p.hub_mass,
            ring_mass: p.ring_mass,
            suspension_stiffness: p.suspension_stiffness,
            suspension_damping: p.suspension_damping,
            suspension_length: p.suspension_length,
            gravity: p.gravity,
            omega: p.omega,
            radius: p.radius,
            contact_stiffness: p.contact_stiffness,
            contact_damping: p.contact_damping,
            road_profile: p.road.kind.code(),
            road_height: p.road.height,
            road_length: p.road.length,
            road_start: p.road.start,
            contact_mode: p.contact.code(),
        }
    }

    fn parameters(&self) -> Result<QuarterCarParameters, ParameterError> {
        let mut p = QuarterCarParameters {
            body_mass: self.body_mass,
            hub_mass: self.hub_mass,
            ring_mass: self.ring_mass,
            suspension_stiffness: self.suspension_stiffness,
            suspension_damping: self.suspension_damping,
            suspension_length: self.suspension_length,
            gravity: self.gravity,
            omega: self.omega,
            radius: self.radius,
            contact_stiffness: self.contact_stiffness,
            contact_damping: self.contact_damping,
            ..Default::default()
        };
        p.road.height = self.road_height;
        p.road.length = self.road_length;
        p.road.start = self.road_start;
        p.set_road_profile_code(self.road_profile)?;
        p.set_contact_mode_code(self.contact_mode)?;
        p.validate()?;
        Ok(p)
    }
}

/// The car's dynamic state in a serialized FMU state.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct SavedCar {
    body_z: f64,
    body_vz: f64,
    hub_z: f64,
    hub_vz: f64,
    road_x: f64,
    time: f64,
    axle_fz: f64,
    contact_w: f64,
    contact_dw: f64,
    /// The axle force at the start of the last step and its length (axle.extrapolation = 1).
    #[serde(default)]
    last_axle_fz: Option<(f64, f64)>,
}

/// The quarter car inside a serialized FMU state: the JSON fields that fmu-kit's envelope (magic,
/// version, length, CRC-32, GUID, FMI state; see `fmu_kit::snapshot`) carries.
#[derive(Serialize, Deserialize)]
pub struct Payload {
    params: SavedParameters,
    init_equilibrium: bool,
    tire_static_deflection: f64,
    #[serde(default)]
    axle_extrapolation: i32,
    #[serde(default)]
    axle_fz_set: bool,
    axle_fz: f64,
    contact_w: f64,
    contact_dw: f64,
    start_time: f64,
    car: Option<SavedCar>,
    #[serde(default)]
    init_from_tire: bool,
    #[serde(default)]
    init_hub_z: f64,
}

impl Payload {
    fn of(m: &QuarterCarModel) -> Self {
        let car = m.car.as_ref().map(|c| {
            let (s, i) = (c.state(), c.inputs());
            SavedCar {
                body_z: s.body_z,
                body_vz: s.body_vz,
                hub_z: s.hub_z,
                hub_vz: s.hub_vz,
                road_x: c.road_x(),
                time: c.time(),
                axle_fz: i.axle_fz,
                contact_w: i.contact_w,
                contact_dw: i.contact_dw,
                last_axle_fz: c.last_axle_force(),
            }
        });
        Self {
            params: SavedParameters::of(&m.params),
            init_equilibrium: m.init_equilibrium,
            tire_static_deflection: m.tire_static_deflection,
            axle_extrapolation: m.axle_force.code(),
            axle_fz_set: m.axle_fz_set,
            axle_fz: m.inputs.axle_fz,
            contact_w: m.inputs.contact_w,
            contact_dw: m.inputs.contact_dw,
            start_time: m.start_time,
            car,
            init_from_tire: m.from_tire.0,
            init_hub_z: m.from_tire.1,
        }
    }

    /// Checks the content and rebuilds the model.
    fn restore(self, state: FmiState) -> Result<QuarterCarModel, String> {
        let params = self.params.parameters().map_err(|e| format!("serialized state has an invalid parameter: {e}"))?;
        let inputs = Inputs { axle_fz: self.axle_fz, contact_w: self.contact_w, contact_dw: self.contact_dw };
        if !(inputs.named().iter().all(|(_, v)| v.is_finite())
            && self.start_time.is_finite()
            && self.init_hub_z.is_finite())
        {
            return Err("serialized state holds a non-finite value".into());
        }
        check_static_deflection(self.tire_static_deflection).map_err(|e| format!("serialized state: {e}"))?;
        let axle_force = axle_force_from_code(self.axle_extrapolation).map_err(|e| format!("serialized state: {e}"))?;
        let car = match self.car {
            None => None,
            Some(s) => {
                let mut car = QuarterCar::new(params).map_err(|e| format!("serialized state: {e}"))?;
                let state = State { body_z: s.body_z, body_vz: s.body_vz, hub_z: s.hub_z, hub_vz: s.hub_vz };
                car.set_state(state, s.road_x).map_err(|e| format!("serialized state: {e}"))?;
                let held = Inputs { axle_fz: s.axle_fz, contact_w: s.contact_w, contact_dw: s.contact_dw };
                car.set_inputs(held).map_err(|e| format!("serialized state: {e}"))?;
                car.set_axle_force(axle_force);
                car.set_last_axle_force(s.last_axle_fz).map_err(|e| format!("serialized state: {e}"))?;
                if !s.time.is_finite() {
                    return Err("serialized state holds a non-finite value".into());
                }
                car.set_time(s.time);
                Some(car)
            }
        };
        let consistent = match state {
            FmiState::Instantiated | FmiState::InitializationMode => car.is_none(),
            FmiState::StepComplete | FmiState::Terminated => car.is_some(),
            // fmi2GetFMUstate is allowed in state error, before or after initialization.
            FmiState::Error => true,
        };
        if !consistent {
            return Err("serialized state is inconsistent: initialization state and model do not match".into());
        }
        Ok(QuarterCarModel {
            params,
            init_equilibrium: self.init_equilibrium,
            tire_static_deflection: self.tire_static_deflection,
            from_tire: (self.init_from_tire, self.init_hub_z),
            inputs,
            axle_force,
            axle_fz_set: self.axle_fz_set,
            start_time: self.start_time,
            car,
        })
    }
}

/// The exported FMI 2.0 functions: fmu-kit's, for the quarter car.
pub mod exports {
    fmu_kit::export_fmi2!(crate::QuarterCarModel);
}
