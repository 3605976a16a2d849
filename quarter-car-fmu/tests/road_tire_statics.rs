//! The start value of `tire.static_deflection` is the default road-mode tire's static deflection
//! under the default quarter car (docs/road.md, "Co-simulation"): on a flat road, rolling at the
//! default omega, the tire settled with its hub that far below the unloaded radius carries the
//! static axle force (body.m + hub.m) gravity.

use quarter_car::{ContactModel, QuarterCarParameters};
use quarter_car_fmu::description::TIRE_STATIC_DEFLECTION_START;
use ref_ring::{PropagatorKind, RingTire, TireParameters};
use road_tire::{ContactParameters, FlatRoad, HubMotion, RingPatch, RoadTire};

/// The settled axle force of the road tire FMU's default tire with the hub `deflection` below
/// the unloaded radius, rolling at `omega`.
fn settled_axle_force(deflection: f64, omega: f64) -> f64 {
    // As road-tire-fmu builds it: no point-contact angle, the exact propagator, gravity 9.81.
    let params = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(9.81).unwrap();
    let r = params.radius;
    let mut tire = RoadTire::new(RingPatch::new(ring), FlatRoad, ContactParameters::default()).unwrap();
    tire.set_hub(HubMotion { z: r - deflection, vx: omega * r, ..Default::default() }).unwrap();
    tire.set_omega(omega).unwrap();
    tire.settle().unwrap();
    tire.ring().ring().axle_load().fz
}

#[test]
fn the_start_deflection_carries_the_static_axle_force() {
    let car = QuarterCarParameters { contact: ContactModel::External, ..Default::default() };
    let target = car.static_axle_force();
    let fz = settled_axle_force(TIRE_STATIC_DEFLECTION_START, car.omega);
    // The start value has 12 decimals (1e-12 m); the tire's stiffness there is 274 kN/m (measured
    // below), so rounding leaves 3e-7 N. Bound 1e-4 N: an equilibrium start then moves
    // the hub by under 1e-9 m. The old point-load estimate (9.523 mm) misses by 1.76 kN.
    assert!((fz - target).abs() < 1e-4, "{fz} vs {target}");
    let stiffness = (settled_axle_force(TIRE_STATIC_DEFLECTION_START + 1e-5, car.omega) - fz) / 1e-5;
    assert!((2.5e5..3.5e5).contains(&stiffness), "{stiffness}");
    assert!((settled_axle_force(0.009523038, car.omega) - target).abs() > 1e3);
    // Standing, the tire sits 2.8 um deeper (the tread damper's transport term at 60 rad/s
    // lifts it): the start value is for the rolling car, not interchangeable at this precision.
    assert!((settled_axle_force(TIRE_STATIC_DEFLECTION_START, 0.0) - target).abs() > 0.1);
}
