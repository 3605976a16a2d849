//! The half car (`half_car::HalfCar`) as an FMI 2.0 co-simulation FMU on fmu-kit: the variable
//! table ([`description`]), the model ([`HalfCarModel`]) and the exported fmi2 functions
//! ([`exports`]). Each axle is driven by one road-mode tire FMU (`ref_tire_road`): the tire takes
//! its hub's `hub.x`, `hub.z`, `hub.vx`, `hub.vz`, `hub.ax`, `hub.az` and `wheel.omega` (as its
//! `omega`) and gives back `axle.Fz` (docs/half-car.md).
//!
//! The rules are the quarter car's (quarter-car-fmu): fmu-kit refuses what the table forbids
//! (wrong type, a fixed parameter after initialization, a non-finite Real, calls out of
//! sequence); the model refuses parameters out of range with the half-car crate's message
//! ([`half_car::ParameterError`]).
//!
//! Initialization (`init.equilibrium` = true): in Initialization Mode and at
//! fmi2ExitInitializationMode the car is placed at rest in the static equilibrium
//! ([`HalfCar::place_at_equilibrium`]). With `init.from_tires` its hubs stand at the inputs
//! `front.init.hub.z`, `rear.init.hub.z`: the heights at which the road-mode tires, given the
//! car's static axle forces through the outputs `front.init.Fz`, `rear.init.Fz` (their
//! `init.Fz`), carry them settled on their roads (their `init.hub.z`). The exchange flows car ->
//! tire -> car once: no loop (docs/half-car.md, "Start on any road"). Without it, on the
//! parameters `front/rear.tire.static_deflection` and `front/rear.road.z0`:
//! hub.z = road + ring.r - deflection at each axle. In Initialization Mode the outputs are those of that equilibrium
//! with the static held inputs (`front.axle.Fz0`, `rear.axle.Fz0`): the hub accelerations are 0
//! whatever the axle-force inputs. From fmi2ExitInitializationMode on, the outputs use the inputs
//! as set (held or extrapolated over each step).
//!
//! `axle.extrapolation` = 1 ([`half_car::AxleForce::Extrapolated`]) extrapolates each axle force
//! linearly from the values set at the last two communication points; until a new value is set
//! after a step, the outputs use the force its ramp has reached (a Jacobi master reads them
//! first). `front.hub.az_mid` and `rear.hub.az_mid` are the hub accelerations predicted for the
//! middle of the next step. With both, road-mode tires couple at second order, as on the quarter
//! car (docs/road.md, "Co-simulation"; docs/half-car.md, "Coupling step").

pub mod description;

use description::{Axle, Binding, INFO, variables};
use fmu_kit::description::format_real;
use fmu_kit::{CallResult, Causality, FmiState, FmuModel, Generated, Logger, ModelInfo, OK, Variable};
use half_car::{AxleForce, HalfCar, HalfCarParameters, Inputs, Outputs, ParameterError, PerAxle, State};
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
    GENERATED.get_or_init(|| Generated::of(&INFO, table()).expect("the half car's variable table is valid"))
}

/// The GUID; fmi2Instantiate refuses any other.
pub fn guid() -> &'static str {
    &generated().guid
}

/// The parameters of the table's start values (they are `HalfCarParameters::default()`; the
/// tests check it).
pub fn default_parameters() -> HalfCarParameters {
    HalfCarParameters::default()
}

/// The inputs' start values (rates 0: the inputs are held over a step).
pub fn default_inputs() -> Inputs {
    let axle_fz = description::axle_fz_start();
    Inputs { front_fz: axle_fz.front, rear_fz: axle_fz.rear, ..Inputs::default() }
}

/// How the car starts: `init.equilibrium` and what the equilibrium needs of the tires and road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    pub equilibrium: bool,
    /// `front/rear.tire.static_deflection` [m], > 0 compressed.
    pub tire_deflection: PerAxle,
    /// `front/rear.road.z0` [m].
    pub road_z: PerAxle,
    /// `init.from_tires`: the hubs at `hub_z` rather than on the deflections and road heights.
    pub from_tires: bool,
    /// `front/rear.init.hub.z` [m]: the tires' start heights (inputs).
    pub hub_z: PerAxle,
}

impl Default for Start {
    fn default() -> Self {
        Self {
            equilibrium: true,
            tire_deflection: PerAxle::new(
                description::FRONT_TIRE_STATIC_DEFLECTION_START,
                description::REAR_TIRE_STATIC_DEFLECTION_START,
            ),
            road_z: PerAxle::default(),
            from_tires: false,
            hub_z: PerAxle::new(
                HalfCarParameters::default().radius - description::FRONT_TIRE_STATIC_DEFLECTION_START,
                HalfCarParameters::default().radius - description::REAR_TIRE_STATIC_DEFLECTION_START,
            ),
        }
    }
}

/// One instance's half car: what an FMU state holds.
#[derive(Clone, Debug)]
pub struct HalfCarModel {
    params: HalfCarParameters,
    start: Start,
    /// The inputs as set; the car holds them over each step (or extrapolates them, as
    /// `axle.extrapolation` says).
    inputs: Inputs,
    /// `axle.extrapolation`.
    axle_force: AxleForce,
    /// [front, rear]: that axle.Fz was set since the last step. If not, the car's own axle force
    /// acts (extrapolated along its ramp with `axle.extrapolation` = 1, else the value held).
    axle_fz_set: [bool; 2],
    start_time: f64,
    /// Built at fmi2ExitInitializationMode.
    car: Option<HalfCar>,
}

/// What fmi2SetXxx changes, saved so that a refused call keeps none of it.
pub type Settable = (HalfCarParameters, Start, Inputs, AxleForce, [bool; 2]);

impl Default for HalfCarModel {
    fn default() -> Self {
        Self {
            params: default_parameters(),
            start: Start::default(),
            inputs: default_inputs(),
            axle_force: default_axle_force(),
            axle_fz_set: [false; 2],
            start_time: 0.0,
            car: None,
        }
    }
}

/// `axle.extrapolation`'s start value.
fn default_axle_force() -> AxleForce {
    AxleForce::from_code(description::AXLE_EXTRAPOLATION_START).unwrap_or_default()
}

/// "body.Iy = 0 ...; the value was not set", with the half-car crate's message.
fn parameter_message(e: &ParameterError) -> String {
    format!("{e}; the value was not set")
}

const OVERFLOW: &str = "the value is too large to represent (an extreme parameter or input); restore an earlier FMU \
                        state or reset";

/// A static tire deflection must be finite and >= 0 (a loaded tire is compressed).
fn check_deflection(axle: Axle, value: f64) -> Result<(), String> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        let p = axle.prefix();
        Err(format!("parameter {p}.tire.static_deflection = {value} is not allowed: it must be finite and >= 0"))
    }
}

/// The inputs as set, but the car's own axle force (`own`) at an axle whose axle.Fz was not set
/// since the last step ([front, rear] in `set`): the same value when held, the ramp's end when
/// extrapolated.
fn acting_inputs(inputs: &Inputs, set: [bool; 2], own: &Inputs) -> Inputs {
    Inputs {
        front_fz: if set[0] { inputs.front_fz } else { own.front_fz },
        rear_fz: if set[1] { inputs.rear_fz } else { own.rear_fz },
        ..*inputs
    }
}

fn axle_value(values: &PerAxle, axle: Axle) -> f64 {
    match axle {
        Axle::Front => values.front,
        Axle::Rear => values.rear,
    }
}

fn axle_field(values: &mut PerAxle, axle: Axle) -> &mut f64 {
    match axle {
        Axle::Front => &mut values.front,
        Axle::Rear => &mut values.rear,
    }
}

impl HalfCarModel {
    /// A car from the current parameters at the start time, placed as `init.equilibrium` says.
    /// At equilibrium its held inputs are the static ones; unloaded, the inputs as set.
    fn placed_car(&self) -> Result<HalfCar, String> {
        let mut car = HalfCar::new(self.params).map_err(|e| e.to_string())?;
        car.set_time(self.start_time);
        car.set_axle_force(self.axle_force);
        if self.start.equilibrium {
            // Legal but extreme masses or gravity: the static loads overflow.
            let p = &self.params;
            let loads = p.static_contact_forces();
            if !(loads.front.is_finite() && loads.rear.is_finite()) {
                let f = format_real;
                return Err(format!(
                    "init.equilibrium = true: the static wheel loads from body.m = {}, front.hub.m = {}, rear.hub.m = \
                     {}, ring.m = {} and gravity = {} are ({}, {}) N: {OVERFLOW}",
                    f(p.body_mass),
                    f(p.hub_mass.front),
                    f(p.hub_mass.rear),
                    f(p.ring_mass),
                    f(p.gravity),
                    loads.front,
                    loads.rear
                ));
            }
            // From the tires: hub.z = road + ring.r - deflection with the road at the hub height
            // less ring.r and no deflection.
            let (deflection, road_z) = if self.start.from_tires {
                let r = p.radius;
                (PerAxle::default(), PerAxle::new(self.start.hub_z.front - r, self.start.hub_z.rear - r))
            } else {
                (self.start.tire_deflection, self.start.road_z)
            };
            car.place_at_equilibrium(deflection, road_z).map_err(|e| format!("init.equilibrium = true: {e}"))?;
            // Legal but extreme road heights or deflections: the placed body overflows.
            if car.set_state(car.state()).is_err() {
                let (r, d) = (self.start.road_z, self.start.tire_deflection);
                if self.start.from_tires {
                    let h = self.start.hub_z;
                    return Err(format!(
                        "init.equilibrium = true: the equilibrium on front.init.hub.z = {}, rear.init.hub.z = {} is \
                         not finite: {OVERFLOW}",
                        format_real(h.front),
                        format_real(h.rear)
                    ));
                }
                return Err(format!(
                    "init.equilibrium = true: the equilibrium on front.road.z0 = {}, rear.road.z0 = {}, \
                     front.tire.static_deflection = {} and rear.tire.static_deflection = {} is not finite: {OVERFLOW}",
                    format_real(r.front),
                    format_real(r.rear),
                    format_real(d.front),
                    format_real(d.rear)
                ));
            }
        } else {
            car.set_inputs(self.inputs).map_err(|e| e.to_string())?;
        }
        Ok(car)
    }

    /// The outputs and the state now: of the initialized car with the inputs as set, or, before
    /// initialization is over, of the car as it would be placed.
    fn outputs(&self) -> Result<(Outputs, State), String> {
        match &self.car {
            Some(car) => {
                let mut car = car.clone();
                car.set_inputs(acting_inputs(&self.inputs, self.axle_fz_set, car.inputs()))
                    .map_err(|e| e.to_string())?;
                Ok((car.outputs(), car.state()))
            }
            None => {
                let car = self.placed_car()?;
                Ok((car.outputs(), car.state()))
            }
        }
    }

    /// The car, once initialized (for tests and tools: the physics state behind the outputs).
    pub fn car(&self) -> Option<&HalfCar> {
        self.car.as_ref()
    }
}

/// The parameter field a Real parameter of the physics is bound to.
fn parameter_field(p: &mut HalfCarParameters, binding: Binding) -> Option<&mut f64> {
    Some(match binding {
        Binding::BodyMass => &mut p.body_mass,
        Binding::PitchInertia => &mut p.pitch_inertia,
        Binding::CgToFrontAxle => &mut p.cg_to_front_axle,
        Binding::CgToRearAxle => &mut p.cg_to_rear_axle,
        Binding::SuspensionStiffness(axle) => axle_field(&mut p.suspension_stiffness, axle),
        Binding::SuspensionDamping(axle) => axle_field(&mut p.suspension_damping, axle),
        Binding::SuspensionLength(axle) => axle_field(&mut p.suspension_length, axle),
        Binding::HubMass(axle) => axle_field(&mut p.hub_mass, axle),
        Binding::RingMass => &mut p.ring_mass,
        Binding::Radius => &mut p.radius,
        Binding::Gravity => &mut p.gravity,
        Binding::Speed => &mut p.speed,
        Binding::SeatX => &mut p.seat_x,
        _ => return None,
    })
}

/// The value of an output from the outputs and the state.
fn output_value(o: &Outputs, s: &State, p: &HalfCarParameters, binding: Binding) -> Option<f64> {
    let hub = |axle| if axle == Axle::Front { &o.front } else { &o.rear };
    Some(match binding {
        Binding::HubX(axle) => hub(axle).x,
        Binding::HubZ(axle) => hub(axle).z,
        Binding::HubVx(axle) => hub(axle).vx,
        Binding::HubVz(axle) => hub(axle).vz,
        Binding::HubAx(axle) => hub(axle).ax,
        Binding::HubAz(axle) => hub(axle).az,
        Binding::HubAzMid(axle) => hub(axle).az_mid,
        // A free-rolling wheel: the tread's speed over the road is the car's.
        Binding::WheelOmega(_) => p.speed / p.radius,
        Binding::SuspensionForce(axle) => axle_value(&o.suspension_force, axle),
        Binding::BodyX => s.x,
        Binding::BodyZ => o.body_z,
        Binding::BodyVz => o.body_vz,
        Binding::BodyAz => o.body_az,
        Binding::Pitch => o.pitch,
        Binding::PitchRate => o.pitch_rate,
        Binding::PitchAcceleration => o.pitch_acceleration,
        Binding::SeatAz => o.seat_az,
        _ => return None,
    })
}

impl FmuModel for HalfCarModel {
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
        self.axle_fz_set = [false; 2];
        let how = if self.start.equilibrium && self.start.from_tires {
            let h = self.start.hub_z;
            format!("at equilibrium on the tires' start heights {} m (front), {} m (rear)", h.front, h.rear)
        } else if self.start.equilibrium {
            let d = self.start.tire_deflection;
            format!("at equilibrium on the tire deflections {} m (front), {} m (rear)", d.front, d.rear)
        } else {
            "unloaded".to_string()
        };
        log.log(OK, &format!("initialized {how}"));
        Ok(OK)
    }

    fn do_step(&mut self, communication_point: f64, step: f64, _log: &Logger) -> CallResult {
        let (inputs, set) = (self.inputs, self.axle_fz_set);
        let Some(car) = self.car.as_mut() else { return Err("the model is not initialized".into()) };
        let before = (car.time(), *car.inputs());
        car.set_inputs(acting_inputs(&inputs, set, &before.1)).map_err(|e| e.to_string())?;
        car.set_time(communication_point);
        if let Err(e) = car.step(step) {
            // HalfCar::step leaves the state unchanged on error.
            car.set_time(before.0);
            let _ = car.set_inputs(before.1);
            return Err(format!("at t = {communication_point}: {e}; the step was not taken"));
        }
        self.axle_fz_set = [false; 2];
        Ok(OK)
    }

    fn time(&self) -> f64 {
        self.car.as_ref().map_or(self.start_time, HalfCar::time)
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let table = table();
        let needs_outputs = vrs.iter().any(|&vr| table[vr as usize].causality == Causality::Output);
        let (o, s) = if needs_outputs { self.outputs()? } else { (Outputs::default(), State::default()) };
        let p = &self.params;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let var = &table[vr as usize];
            *value = match var.binding {
                Binding::StaticAxleFz(axle) => axle_value(&p.static_axle_forces(), axle),
                Binding::StaticContactFz(axle) => axle_value(&p.static_contact_forces(), axle),
                Binding::AxleFz(Axle::Front) => self.inputs.front_fz,
                Binding::AxleFz(Axle::Rear) => self.inputs.rear_fz,
                Binding::TireStaticDeflection(axle) => axle_value(&self.start.tire_deflection, axle),
                Binding::StartRoadZ(axle) => axle_value(&self.start.road_z, axle),
                Binding::InitFz(axle) => axle_value(&p.static_axle_forces(), axle),
                Binding::InitHubZ(axle) => axle_value(&self.start.hub_z, axle),
                binding => match output_value(&o, &s, p, binding) {
                    Some(v) => v,
                    None => {
                        let mut p = *p;
                        match parameter_field(&mut p, binding) {
                            Some(field) => *field,
                            None => return Err(var.not_of_type("Real")),
                        }
                    }
                },
            };
            // An overflowed output or calculated parameter is refused, never returned.
            if !value.is_finite() {
                return Err(format!("{} = {}: {OVERFLOW}", var.name, *value));
            }
        }
        Ok(())
    }

    fn get_integer(&self, var: &Variable<Binding>) -> Option<i32> {
        (var.binding == Binding::AxleExtrapolation).then_some(self.axle_force.code())
    }

    fn get_boolean(&self, var: &Variable<Binding>) -> Option<bool> {
        match var.binding {
            Binding::InitEquilibrium => Some(self.start.equilibrium),
            Binding::InitFromTires => Some(self.start.from_tires),
            _ => None,
        }
    }

    fn set_real(&mut self, var: &Variable<Binding>, value: f64) -> Result<(), String> {
        match var.binding {
            Binding::AxleFz(Axle::Front) => (self.inputs.front_fz, self.axle_fz_set[0]) = (value, true),
            Binding::AxleFz(Axle::Rear) => (self.inputs.rear_fz, self.axle_fz_set[1]) = (value, true),
            Binding::StartRoadZ(axle) => *axle_field(&mut self.start.road_z, axle) = value,
            Binding::InitHubZ(axle) => *axle_field(&mut self.start.hub_z, axle) = value,
            Binding::TireStaticDeflection(axle) => {
                check_deflection(axle, value).map_err(|e| format!("{e}; the value was not set"))?;
                *axle_field(&mut self.start.tire_deflection, axle) = value;
            }
            binding => {
                let mut params = self.params;
                let Some(field) = parameter_field(&mut params, binding) else {
                    return Err(format!("{} cannot be set", var.name));
                };
                *field = value;
                params.validate().map_err(|e| parameter_message(&e))?;
                self.params = params;
            }
        }
        Ok(())
    }

    fn set_integer(&mut self, var: &Variable<Binding>, value: i32) -> Result<(), String> {
        match var.binding {
            Binding::AxleExtrapolation => {
                self.axle_force =
                    AxleForce::from_parameter(value).map_err(|e| format!("{e}; the value was not set"))?;
                Ok(())
            }
            _ => Err(var.not_of_type("Integer")),
        }
    }

    fn set_boolean(&mut self, var: &Variable<Binding>, value: bool) -> Result<(), String> {
        match var.binding {
            Binding::InitEquilibrium => self.start.equilibrium = value,
            Binding::InitFromTires => self.start.from_tires = value,
            _ => return Err(var.not_of_type("Boolean")),
        }
        Ok(())
    }

    /// The inputs, the start road heights and init.equilibrium take every value the kit accepts.
    fn may_refuse(var: &Variable<Binding>) -> bool {
        !matches!(
            var.binding,
            Binding::AxleFz(_)
                | Binding::StartRoadZ(_)
                | Binding::InitEquilibrium
                | Binding::InitFromTires
                | Binding::InitHubZ(_)
        )
    }

    fn save_settable(&self) -> Settable {
        (self.params, self.start, self.inputs, self.axle_force, self.axle_fz_set)
    }

    fn restore_settable(&mut self, saved: Settable) {
        (self.params, self.start, self.inputs, self.axle_force, self.axle_fz_set) = saved;
    }

    fn snapshot(&self) -> Payload {
        Payload::of(self)
    }

    fn restore(&self, state: FmiState, snapshot: Payload) -> Result<Self, String> {
        snapshot.restore(state)
    }
}

/// The parameters in a serialized FMU state (the physics crate has no serde); per-axle values
/// as [front, rear].
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct SavedParameters {
    body_mass: f64,
    pitch_inertia: f64,
    cg_to_front_axle: f64,
    cg_to_rear_axle: f64,
    suspension_stiffness: [f64; 2],
    suspension_damping: [f64; 2],
    suspension_length: [f64; 2],
    hub_mass: [f64; 2],
    ring_mass: f64,
    radius: f64,
    gravity: f64,
    speed: f64,
    seat_x: f64,
}

fn pair(v: PerAxle) -> [f64; 2] {
    [v.front, v.rear]
}

fn per_axle([front, rear]: [f64; 2]) -> PerAxle {
    PerAxle::new(front, rear)
}

impl SavedParameters {
    fn of(p: &HalfCarParameters) -> Self {
        Self {
            body_mass: p.body_mass,
            pitch_inertia: p.pitch_inertia,
            cg_to_front_axle: p.cg_to_front_axle,
            cg_to_rear_axle: p.cg_to_rear_axle,
            suspension_stiffness: pair(p.suspension_stiffness),
            suspension_damping: pair(p.suspension_damping),
            suspension_length: pair(p.suspension_length),
            hub_mass: pair(p.hub_mass),
            ring_mass: p.ring_mass,
            radius: p.radius,
            gravity: p.gravity,
            speed: p.speed,
            seat_x: p.seat_x,
        }
    }

    fn parameters(&self) -> Result<HalfCarParameters, ParameterError> {
        let p = HalfCarParameters {
            body_mass: self.body_mass,
            pitch_inertia: self.pitch_inertia,
            cg_to_front_axle: self.cg_to_front_axle,
            cg_to_rear_axle: self.cg_to_rear_axle,
            suspension_stiffness: per_axle(self.suspension_stiffness),
            suspension_damping: per_axle(self.suspension_damping),
            suspension_length: per_axle(self.suspension_length),
            hub_mass: per_axle(self.hub_mass),
            ring_mass: self.ring_mass,
            radius: self.radius,
            gravity: self.gravity,
            speed: self.speed,
            seat_x: self.seat_x,
        };
        p.validate()?;
        Ok(p)
    }
}

/// The car's dynamic state and held inputs in a serialized FMU state.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct SavedCar {
    /// z_b, v_b, theta, theta', z_f, v_f, z_r, v_r, x.
    state: [f64; 9],
    time: f64,
    /// Fz_f, Fz_r, dFz_f, dFz_r.
    inputs: [f64; 4],
    /// [front, rear]: each axle force at the start of the last step and its length
    /// (axle.extrapolation = 1).
    #[serde(default)]
    last_axle_fz: [Option<(f64, f64)>; 2],
}

fn state_values(s: &State) -> [f64; 9] {
    [s.body_z, s.body_vz, s.pitch, s.pitch_rate, s.front_hub_z, s.front_hub_vz, s.rear_hub_z, s.rear_hub_vz, s.x]
}

fn state_of(v: [f64; 9]) -> State {
    let [body_z, body_vz, pitch, pitch_rate, front_hub_z, front_hub_vz, rear_hub_z, rear_hub_vz, x] = v;
    State { body_z, body_vz, pitch, pitch_rate, front_hub_z, front_hub_vz, rear_hub_z, rear_hub_vz, x }
}

fn input_values(i: &Inputs) -> [f64; 4] {
    [i.front_fz, i.rear_fz, i.front_fz_rate, i.rear_fz_rate]
}

fn inputs_of([front_fz, rear_fz, front_fz_rate, rear_fz_rate]: [f64; 4]) -> Inputs {
    Inputs { front_fz, rear_fz, front_fz_rate, rear_fz_rate }
}

/// The half car inside a serialized FMU state: the JSON fields that fmu-kit's envelope (magic,
/// version, length, CRC-32, GUID, FMI state; see `fmu_kit::snapshot`) carries.
#[derive(Serialize, Deserialize)]
pub struct Payload {
    params: SavedParameters,
    init_equilibrium: bool,
    tire_static_deflection: [f64; 2],
    road_z0: [f64; 2],
    inputs: [f64; 4],
    #[serde(default)]
    axle_extrapolation: i32,
    #[serde(default)]
    axle_fz_set: [bool; 2],
    start_time: f64,
    car: Option<SavedCar>,
    #[serde(default)]
    init_from_tires: bool,
    #[serde(default)]
    init_hub_z: [f64; 2],
}

impl Payload {
    fn of(m: &HalfCarModel) -> Self {
        let car = m.car.as_ref().map(|c| SavedCar {
            state: state_values(&c.state()),
            time: c.time(),
            inputs: input_values(c.inputs()),
            last_axle_fz: c.last_axle_forces(),
        });
        Self {
            params: SavedParameters::of(&m.params),
            init_equilibrium: m.start.equilibrium,
            tire_static_deflection: pair(m.start.tire_deflection),
            road_z0: pair(m.start.road_z),
            inputs: input_values(&m.inputs),
            axle_extrapolation: m.axle_force.code(),
            axle_fz_set: m.axle_fz_set,
            start_time: m.start_time,
            car,
            init_from_tires: m.start.from_tires,
            init_hub_z: pair(m.start.hub_z),
        }
    }

    /// Checks the content and rebuilds the model.
    fn restore(self, state: FmiState) -> Result<HalfCarModel, String> {
        let params = self.params.parameters().map_err(|e| format!("serialized state has an invalid parameter: {e}"))?;
        let finite = self
            .inputs
            .iter()
            .chain(&self.road_z0)
            .chain(&self.init_hub_z)
            .chain([&self.start_time])
            .all(|v| v.is_finite());
        if !finite {
            return Err("serialized state holds a non-finite value".into());
        }
        for (axle, value) in Axle::BOTH.into_iter().zip(self.tire_static_deflection) {
            check_deflection(axle, value).map_err(|e| format!("serialized state: {e}"))?;
        }
        let axle_force =
            AxleForce::from_parameter(self.axle_extrapolation).map_err(|e| format!("serialized state: {e}"))?;
        let car = match self.car {
            None => None,
            Some(s) => {
                let mut car = HalfCar::new(params).map_err(|e| format!("serialized state: {e}"))?;
                car.set_axle_force(axle_force);
                car.set_last_axle_forces(s.last_axle_fz).map_err(|e| format!("serialized state: {e}"))?;
                car.set_state(state_of(s.state)).map_err(|e| format!("serialized state: {e}"))?;
                car.set_inputs(inputs_of(s.inputs)).map_err(|e| format!("serialized state: {e}"))?;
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
        Ok(HalfCarModel {
            params,
            start: Start {
                equilibrium: self.init_equilibrium,
                tire_deflection: per_axle(self.tire_static_deflection),
                road_z: per_axle(self.road_z0),
                from_tires: self.init_from_tires,
                hub_z: per_axle(self.init_hub_z),
            },
            inputs: inputs_of(self.inputs),
            axle_force,
            axle_fz_set: self.axle_fz_set,
            start_time: self.start_time,
            car,
        })
    }
}

/// The exported FMI 2.0 functions: fmu-kit's, for the half car.
pub mod exports {
    fmu_kit::export_fmi2!(crate::HalfCarModel);
}
