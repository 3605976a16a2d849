//! `RoadTire::settle_under_load`: the hub height at which the settled tire carries a given axle
//! load, against an independent solution (the flat-road deflection under the half car's front axle
//! force, solved by secant iterations on the FMU's settled axle.Fz: docs/ride.md, "The vehicle"),
//! on raised and rough roads, and its refusals.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use road_tire::statics::{LOAD_TOLERANCE, MAX_DEFLECTION};
use road_tire::{ContactParameters, FlatRoad, HubMotion, RingPatch, RoadTire, SettleUnderLoadError, Surface};

/// The half car's default front axle force [N] (body.m g b / L + front.hub.m g).
const FRONT_LOAD: f64 = 3598.3161543973474;
/// The road tire's deflection under it standing [m], solved with the FMU to 1e-8 N
/// (`reftire.ride.static_deflection`).
const FRONT_DEFLECTION: f64 = 0.01789336055602892;
/// The half car's default speed [m/s].
const SPEED: f64 = 20.0;

/// A road of `mean` height with a sine of `amplitude` and `wavelength` on it.
struct Wavy {
    mean: f64,
    amplitude: f64,
    wavelength: f64,
}

impl Surface for Wavy {
    fn height(&self, x: f64) -> f64 {
        self.mean + self.amplitude * (std::f64::consts::TAU * x / self.wavelength).sin()
    }
    fn slope(&self, x: f64) -> f64 {
        let k = std::f64::consts::TAU / self.wavelength;
        self.amplitude * k * (k * x).cos()
    }
}

/// The road tire FMU's default tire (no point-contact angle, exact propagator, gravity 9.81)
/// rolling at `speed` with its hub at x = 1.2 m, 5 cm above its unloaded height and moving.
fn tire<S: Surface>(road: S, contact: ContactParameters, speed: f64) -> RoadTire<RingPatch, S> {
    let params = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(9.81).unwrap();
    let mut t = RoadTire::new(RingPatch::new(ring), road, contact).unwrap();
    t.set_hub(HubMotion { x: 1.2, z: params.radius + 0.05, vx: speed, vz: 0.3, az: 2.0, ..Default::default() })
        .unwrap();
    t.set_omega(speed / params.radius).unwrap();
    t
}

fn axle_fz<S: Surface>(t: &RoadTire<RingPatch, S>) -> f64 {
    t.ring().ring().axle_load().fz
}

fn radius() -> f64 {
    TireParameters::default().radius
}

#[test]
fn on_a_flat_road_it_is_the_secant_solution() {
    let mut t = tire(FlatRoad, ContactParameters::default(), 0.0);
    let h = t.settle_under_load(FRONT_LOAD, axle_fz).unwrap();
    // The two solutions' force tolerances (1e-9 of the load here, 1e-8 N there) over the tangent
    // stiffness of 274 kN/m: 1.4e-11 m. Bound 1e-10 m.
    assert!((radius() - h - FRONT_DEFLECTION).abs() < 1e-10, "{}", radius() - h);
    // Left settled there, the hub at rest and where it was along the road.
    assert!((axle_fz(&t) - FRONT_LOAD).abs() <= LOAD_TOLERANCE * FRONT_LOAD, "{}", axle_fz(&t));
    assert_eq!((t.hub().z, t.hub().x, t.hub().vx, t.hub().vz, t.hub().az), (h, 1.2, 0.0, 0.0, 0.0));
    // Rolling at 20 m/s the tread damper's transport term lifts the tire by a few micrometres
    // (docs/road.md, "Co-simulation": 2.8 um at 17.1 m/s): higher, by less than 10 um.
    let mut rolling = tire(FlatRoad, ContactParameters::default(), SPEED);
    let lift = rolling.settle_under_load(FRONT_LOAD, axle_fz).unwrap() - h;
    assert!(lift > 1e-6 && lift < 1e-5, "{lift}");
}

#[test]
fn a_raised_road_raises_the_hub_by_its_height() {
    // A level road 27.6 mm up (the first point of `ref-tire road --class C --length 60 --seed 1`):
    // the same deflection, within the tolerances above.
    let road = Wavy { mean: 0.0276, amplitude: 0.0, wavelength: 1.0 };
    let mut t = tire(road, ContactParameters::default(), 0.0);
    let h = t.settle_under_load(FRONT_LOAD, axle_fz).unwrap();
    assert!((0.0276 + radius() - h - FRONT_DEFLECTION).abs() < 1e-10, "{h}");
}

#[test]
fn on_a_rough_road_and_a_stiffer_tread_it_carries_the_load() {
    // A 5 mm sine of 0.3 m under the patch and a tread 50 % stiffer, 30 % more load: the settled
    // force is the load to the tolerance, and the deflection is neither the flat road's nor the
    // default tread's (the flat-road answer is > 0.3 mm off, 80 N at 274 kN/m: more than 2 %).
    let road = Wavy { mean: 0.0276, amplitude: 0.005, wavelength: 0.3 };
    let stiff =
        ContactParameters { tread_stiffness: 1.5 * ContactParameters::default().tread_stiffness, ..Default::default() };
    let load = 1.3 * FRONT_LOAD;
    let mut t = tire(road, stiff, SPEED);
    let h = t.settle_under_load(load, axle_fz).unwrap();
    assert!((axle_fz(&t) - load).abs() <= LOAD_TOLERANCE * load, "{} vs {load}", axle_fz(&t));
    let mut flat = tire(FlatRoad, stiff, SPEED);
    let h_flat = flat.settle_under_load(load, axle_fz).unwrap();
    let under_hub = 0.0276 + 0.005 * (std::f64::consts::TAU * 1.2 / 0.3).sin();
    assert!((h - (h_flat + under_hub)).abs() > 3e-4, "{h} vs {}", h_flat + under_hub);
    // Monotonic: 1 mm higher carries less, 1 mm lower more.
    for (dz, more) in [(1e-3, false), (-1e-3, true)] {
        t.set_hub(HubMotion { z: h + dz, ..*t.hub() }).unwrap();
        t.settle().unwrap();
        assert_eq!(axle_fz(&t) > load, more, "{dz}");
    }
}

#[test]
fn impossible_loads_are_refused() {
    let mut t = tire(FlatRoad, ContactParameters::default(), SPEED);
    for load in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = t.settle_under_load(load, axle_fz).unwrap_err();
        assert!(matches!(e, SettleUnderLoadError::InvalidLoad(_)), "{load}: {e}");
        assert!(e.to_string().contains("must be finite and > 0"), "{e}");
    }
    // 10 MN: beyond MAX_DEFLECTION of travel.
    let e = t.settle_under_load(1e7, axle_fz).unwrap_err();
    assert!(matches!(e, SettleUnderLoadError::TooHeavy { .. }), "{e}");
    assert!(e.to_string().contains(&format!("{MAX_DEFLECTION} m below the unloaded height")), "{e}");
}
