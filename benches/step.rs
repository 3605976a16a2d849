use criterion::{Criterion, criterion_group, criterion_main};
use ref_tire::physics::{Inputs, PropagatorKind, RefTire, TireParameters};
use std::hint::black_box;

fn step_cost(c: &mut Criterion) {
    for n in [1usize, 30, 100, 500] {
        let p = TireParameters { modes: n, ..Default::default() };
        let mut tire = RefTire::new(p, PropagatorKind::Perturbation).unwrap();
        tire.set_inputs(Inputs::paper_case()).unwrap();
        tire.step(1e-4).unwrap();
        c.bench_function(&format!("step_only/{n}"), |b| {
            b.iter(|| {
                tire.step(1e-4).unwrap();
            })
        });
        c.bench_function(&format!("outputs_only/{n}"), |b| {
            b.iter(|| black_box((tire.axle_load(), tire.contact_deformation())))
        });
    }
}

criterion_group!(benches, step_cost);
criterion_main!(benches);
