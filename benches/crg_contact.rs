//! The contact's cost on an OpenCRG road against a poly_line road of the same length: the road
//! tire rolling over the Belgian block's track (tests/data/opencrg/belgian_block.crg, v = 0, 10 m
//! of 1 cm cross sections) and over the poly line through the same heights at the same u, at
//! 10 m/s, the hub held 19 mm below the unloaded radius above the mean height, 100 steps of 1 ms
//! from u = 732 m. The bar: the CRG pass costs at most 10 % more.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::{PolyLine, Road, Shape};
use road_tire::{ContactParameters, HubMotion, RingPatch, RoadSurface, RoadTire};
use std::hint::black_box;
use std::sync::Arc;

const SPEED: f64 = 10.0;
const H: f64 = 1e-3;

fn tire(road: Road, mean: f64) -> RoadTire<RingPatch, Arc<RoadSurface>> {
    let p = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
    let mut ring = RingTire::new(p, PropagatorKind::FullDamping).unwrap();
    ring.set_gravity(9.81).unwrap();
    let mut tire =
        RoadTire::new(RingPatch::new(ring), Arc::new(RoadSurface::new(road)), ContactParameters::default()).unwrap();
    let z = mean + p.radius - 0.019;
    tire.set_hub(HubMotion { x: 732.0, z, vx: SPEED, ..Default::default() }).unwrap();
    tire.set_omega(SPEED / (p.radius - 0.006)).unwrap();
    tire.settle().unwrap();
    tire
}

fn pass(c: &mut Criterion) {
    let crg = Road::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/opencrg/belgian_block.crg")).unwrap();
    let Shape::Crg(track) = crg.shape() else { panic!("a CRG track") };
    let u = track.nodes().to_vec();
    let z: Vec<f64> = u.iter().map(|&u| crg.height(u)).collect();
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let poly = Road::new(Shape::PolyLine(PolyLine::new(u, z).unwrap()));
    let mut group = c.benchmark_group("contact");
    for (name, road) in [("poly_line", poly), ("crg", crg)] {
        let start = tire(road, mean);
        group.bench_function(name, |b| {
            b.iter_batched(
                || start.clone(),
                |mut tire| {
                    for _ in 0..100 {
                        tire.step(H).unwrap();
                        let mut hub = *tire.hub();
                        hub.x += SPEED * H;
                        tire.set_hub(hub).unwrap();
                    }
                    black_box(tire.outputs().fz)
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = pass
}
criterion_main!(benches);
