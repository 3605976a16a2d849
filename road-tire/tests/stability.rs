//! The implicit contact solve with the REF ring (docs/road.md, "The solve"): stable at any
//! substep and any tread stiffness, rolling over a sharp plank, and back at the flat road's
//! settled force after it.

use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::{Plank, Road, Shape};
use road_tire::{ContactParameters, HubMotion, RingPatch, RoadSurface, RoadTire};

const SPEED: f64 = 10.0;
const DEFLECTION: f64 = 0.02;

fn tire(contact: ContactParameters, road: Road) -> RoadTire<RingPatch, RoadSurface> {
    let mut ring = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(9.81).unwrap();
    RoadTire::new(RingPatch::new(ring), RoadSurface::new(road), contact).unwrap()
}

/// The plank of roads/plank.rdf: 10 mm high, 20 mm long, sharp edges, from x = 1 m.
fn plank() -> Road {
    Road::new(Shape::Plank(Plank {
        height: 0.01,
        start: 1.0,
        length: 0.02,
        bevel_edge_length: 0.0,
        edge_rounded: false,
    }))
}

/// The largest |axle.Fz| of a roll at SPEED from x = 0.8 m over the plank with steps of `h`, the
/// hub held DEFLECTION down, and axle.Fz at the end (x = 5.8 m, 0.478 s past the plank), with
/// the settled axle.Fz of the same tire at the end's position on the flat road.
fn roll(contact: ContactParameters, h: f64) -> (f64, f64, f64) {
    let r = TireParameters::default().radius;
    let mut t = tire(contact, plank());
    let mut largest: f64 = 0.0;
    let record = |t: &RoadTire<RingPatch, RoadSurface>| {
        let fz = t.ring().ring().axle_load().fz;
        assert!(fz.is_finite(), "{contact:?} at {h}");
        largest = largest.max(fz.abs());
    };
    t.roll_at_fixed_height((r - DEFLECTION, SPEED), (0.8, 5.8), h, record).unwrap();
    let end = t.ring().ring().axle_load().fz;
    let mut settled = tire(contact, Road::flat());
    settled.set_omega(SPEED / r).unwrap();
    settled.set_hub(HubMotion { x: 5.8, z: r - DEFLECTION, vx: SPEED, ..Default::default() }).unwrap();
    settled.settle().unwrap();
    (largest, end, settled.ring().ring().axle_load().fz)
}

#[test]
fn the_contact_is_stable_at_any_substep_and_any_tread_stiffness() {
    // From the default tread to one ten thousand times stiffer (k ds h^2 / m of the ring's mass
    // per point about 1e2 at 1 ms: an explicit penalty loop would diverge at once), substeps from
    // the default to the whole communication step of 1 ms and a long step of 10 ms. Every run is
    // finite, and 0.478 s past the plank it has settled back to the flat road's force to 1e-3
    // (the slowest mode, 80 Hz at 10 % damping, decays by e^-24 over that time): nothing grows.
    for k in [3e6, 1e8, 3e10] {
        for (substep, h) in [(2.5e-4, 1e-3), (1e-3, 1e-3), (1e-2, 1e-2)] {
            let contact = ContactParameters { tread_stiffness: k, substep, ..Default::default() };
            let (largest, end, settled) = roll(contact, h);
            assert!((end - settled).abs() < 1e-3 * settled, "k {k}, h {substep}: {end} against {settled}");
            // Where the hub moves at most a point's spacing (11 mm) in a substep, the peak over
            // the plank stays below ten times the flat-road force (10 mm on the plank adds a
            // share of the load; the ring gives way). At 10 ms the hub crosses the plank within
            // a substep whose geometry is taken at its start (a face's normal held while the hub
            // moves 10 cm into it): finite, not accurate (docs/road.md, "The solve").
            if substep * SPEED <= 0.0114 {
                assert!(largest < 10.0 * settled, "k {k}, h {substep}: {largest} against {settled}");
            }
        }
    }
}
