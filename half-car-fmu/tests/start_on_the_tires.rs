//! The half car starts at rest on its road-mode tires: the start values of the static deflections
//! are the default road tire's under the car's static axle forces, and with `init.from_tires` the
//! car stands at the heights the tires settled at under its `init.Fz` (docs/half-car.md, "Start on
//! any road").

use fmu_kit::{FmuModel, Logger, Variable};
use half_car::{HalfCarParameters, PerAxle};
use half_car_fmu::HalfCarModel;
use half_car_fmu::description::{Binding, LOG_CATEGORIES, variables};
use ref_ring::{PropagatorKind, RingTire, TireParameters};
use road_tire::{ContactParameters, FlatRoad, HubMotion, RingPatch, RoadTire, Surface};

fn log() -> Logger {
    Logger::new(None, std::ptr::null_mut(), "car", false, LOG_CATEGORIES)
}

fn var(name: &str) -> Variable<Binding> {
    variables().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}"))
}

fn get(m: &HalfCarModel, name: &str) -> f64 {
    let mut value = [f64::NAN];
    m.get_reals(&[var(name).value_reference], &mut value).unwrap_or_else(|e| panic!("{name}: {e}"));
    value[0]
}

fn set(m: &mut HalfCarModel, name: &str, value: f64) {
    m.set_real(&var(name), value).unwrap_or_else(|e| panic!("{name}: {e}"));
}

/// A level road `height` above the datum.
struct Level(f64);

impl Surface for Level {
    fn height(&self, _x: f64) -> f64 {
        self.0
    }
    fn slope(&self, _x: f64) -> f64 {
        0.0
    }
}

/// The road tire FMU's default tire (no point-contact angle, the exact propagator, gravity 9.81)
/// on `road`, rolling at `speed` with its hub at `x`.
fn road_tire<S: Surface>(road: S, contact: ContactParameters, speed: f64, x: f64) -> RoadTire<RingPatch, S> {
    let params = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(9.81).unwrap();
    let mut tire = RoadTire::new(RingPatch::new(ring), road, contact).unwrap();
    tire.set_hub(HubMotion { x, z: params.radius, vx: speed, ..Default::default() }).unwrap();
    tire.set_omega(speed / params.radius).unwrap();
    tire
}

fn axle_fz<S: Surface>(t: &RoadTire<RingPatch, S>) -> f64 {
    t.ring().ring().axle_load().fz
}

#[test]
fn the_default_deflections_are_the_road_tires() {
    // Alone, the car's defaults stand on the default road tire: settled with its hub that far below
    // the unloaded radius on a flat road, rolling at the default speed, each tire carries the car's
    // static axle force. The start values have 15 decimals (5e-16 m at 274 kN/m: 1.4e-10 N); bound
    // 1e-4 N. (The point-load estimates 10.56 / 8.54 mm gave 1707 / 1263 N; the standing tire's
    // 17.893 / 15.328 mm, 1.2 / 0.9 N more.)
    let m = HalfCarModel::instantiate(half_car_fmu::guid(), None, &log()).unwrap();
    let p = HalfCarParameters::default();
    for (axle, load) in [("front", p.static_axle_forces().front), ("rear", p.static_axle_forces().rear)] {
        let deflection = get(&m, &format!("{axle}.tire.static_deflection"));
        let mut tire = road_tire(FlatRoad, ContactParameters::default(), p.speed, 0.0);
        tire.set_hub(HubMotion { z: p.radius - deflection, ..*tire.hub() }).unwrap();
        tire.settle().unwrap();
        assert!((axle_fz(&tire) - load).abs() < 1e-4, "{axle}: {} vs {load}", axle_fz(&tire));
        // The road tire's own solution under that load: the same height within 1e-10 m (its force
        // tolerance 1e-9 of the load, 3.6e-6 N, over 274 kN/m: 1.3e-11 m at most; bound 1e-10 m).
        let h = tire.settle_under_load(load, axle_fz).unwrap();
        assert!((h - (p.radius - deflection)).abs() < 1e-10, "{axle}: {h}");
    }
}

#[test]
fn from_the_tires_the_car_starts_at_rest_on_a_raised_road_with_a_heavier_body_and_stiffer_tread() {
    // A body 30 % heavier, a tread 50 % stiffer and a road 27.6 mm above the datum: the tires settle
    // under the car's init.Fz, the car stands at their init.hub.z, and the axle forces of the
    // settled tires are the car's static ones; stepping, the car does not move.
    let mut m = HalfCarModel::instantiate(half_car_fmu::guid(), None, &log()).unwrap();
    let p = HalfCarParameters { body_mass: 1.3 * 600.0, ..HalfCarParameters::default() };
    set(&mut m, "body.m", p.body_mass);
    m.set_boolean(&var("init.from_tires"), true).unwrap();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization(&log()).unwrap();
    let contact =
        ContactParameters { tread_stiffness: 1.5 * ContactParameters::default().tread_stiffness, ..Default::default() };
    let mut settled = Vec::new();
    for (axle, x) in [("front", p.cg_to_front_axle), ("rear", -p.cg_to_rear_axle)] {
        let load = get(&m, &format!("{axle}.init.Fz"));
        assert_eq!(load, get(&m, &format!("{axle}.axle.Fz0")));
        let mut tire = road_tire(Level(0.0276), contact, p.speed, x);
        let h = tire.settle_under_load(load, axle_fz).unwrap();
        // The settled force within the solver's 1e-9 of the load.
        assert!((axle_fz(&tire) - load).abs() <= 1e-9 * load, "{axle}: {} vs {load}", axle_fz(&tire));
        // Stiffer and more loaded than the defaults: on the default deflection the tire would
        // carry more than 2 % off the load.
        let default = get(&m, &format!("{axle}.tire.static_deflection"));
        let mut probe = road_tire(Level(0.0276), contact, p.speed, x);
        probe.set_hub(HubMotion { z: 0.0276 + p.radius - default, ..*probe.hub() }).unwrap();
        probe.settle().unwrap();
        assert!((axle_fz(&probe) - load).abs() > 0.02 * load, "{axle}: {} vs {load}", axle_fz(&probe));
        set(&mut m, &format!("{axle}.init.hub.z"), h);
        settled.push(h);
    }
    // The equilibrium's hub heights are the tires' (to the rounding of (h - r) + r, 1e-16 m).
    assert!((get(&m, "front.hub.z") - settled[0]).abs() < 1e-15);
    assert!((get(&m, "rear.hub.z") - settled[1]).abs() < 1e-15);
    let statics = PerAxle::new(get(&m, "front.axle.Fz0"), get(&m, "rear.axle.Fz0"));
    set(&mut m, "front.axle.Fz", statics.front);
    set(&mut m, "rear.axle.Fz", statics.rear);
    m.exit_initialization(&log()).unwrap();
    let h = 1e-3;
    for k in 0..1000 {
        set(&mut m, "front.axle.Fz", statics.front);
        set(&mut m, "rear.axle.Fz", statics.rear);
        m.do_step(k as f64 * h, h, &log()).unwrap();
    }
    // One second on the static forces: rounding only (the equilibrium test's bounds, 1e-12 m).
    assert!((get(&m, "front.hub.z") - settled[0]).abs() < 1e-12, "{}", get(&m, "front.hub.z"));
    assert!((get(&m, "rear.hub.z") - settled[1]).abs() < 1e-12, "{}", get(&m, "rear.hub.z"));
    assert!(get(&m, "seat.az").abs() < 1e-10);
}
