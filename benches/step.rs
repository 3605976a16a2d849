//! Step cost of the exact propagators, the bare kernel they are measured against, the C ABI path,
//! propagator rebuilds, and direct integration to the same accuracy. Inputs are seeded.
//! Results and the machine are recorded in docs/performance.md.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use fmi_sys::fmi2::*;
use ode_solvers::{DVector, Dop853, OutputType, System};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use ref_ring::modal::{ModalCoefficients, modal_coefficients};
use ref_ring::{Inputs, PropagatorKind, RingTire, TireParameters};
use ref_tire::fmi::exports::*;
use ref_tire::variables::{PROFILE_POINTS, variables};
use std::f64::consts::{PI, TAU};
use std::hint::black_box;
use std::time::Duration;

const H: f64 = 1e-4;
const MODES: [usize; 4] = [1, 30, 100, 500];

/// 1024 seeded contact loads around the paper's 10 kN, cycled through by the benchmarks.
fn seeded_loads() -> Vec<Inputs> {
    let mut rng = StdRng::seed_from_u64(2009);
    (0..1024)
        .map(|_| Inputs {
            contact_fz: 1e4 + rng.random_range(-2e3..2e3),
            contact_fx: rng.random_range(-5e2..5e2),
            ..Inputs::paper_case()
        })
        .collect()
}

fn tire(modes: usize) -> RingTire {
    let p = TireParameters { modes, ..Default::default() };
    let mut t = RingTire::new(p, PropagatorKind::Perturbation).unwrap();
    t.set_inputs(Inputs::paper_case()).unwrap();
    t.step(H).unwrap();
    t
}

fn step_cost(c: &mut Criterion) {
    let loads = seeded_loads();
    let angles: Vec<f64> = (0..PROFILE_POINTS).map(|k| TAU * k as f64 / PROFILE_POINTS as f64).collect();
    let mut group = c.benchmark_group("step");
    for n in MODES {
        let mut t = tire(n);
        let mut k = 0;
        group.bench_function(BenchmarkId::new("scalar_outputs", n), |b| {
            b.iter(|| {
                t.set_inputs(loads[k & 1023]).unwrap();
                k += 1;
                t.step(H).unwrap();
                black_box((t.axle_load(), t.contact_deformation()))
            })
        });
        let mut profile = [0.0; PROFILE_POINTS];
        group.bench_function(BenchmarkId::new("with_profile", n), |b| {
            b.iter(|| {
                t.set_inputs(loads[k & 1023]).unwrap();
                k += 1;
                t.step(H).unwrap();
                t.radial_profile(&angles, &mut profile);
                black_box((t.axle_load(), t.contact_deformation(), profile[0], profile[PROFILE_POINTS - 1]))
            })
        });
    }
    group.finish();
}

/// The least arithmetic an exact discrete propagator needs: per mode a 4x4 real state update
/// plus an input term (two inputs). Stored as one array per matrix entry (structure of arrays),
/// so that the loop over modes vectorizes as the model's does.
struct BareKernel {
    phi: [Vec<f64>; 16],
    gain: [Vec<f64>; 8],
    x: [Vec<f64>; 4],
    out: [Vec<f64>; 4],
}

impl BareKernel {
    fn new(modes: usize) -> Self {
        let mut rng = StdRng::seed_from_u64(7);
        let count = modes + 1;
        let mut column = |scale: f64| (0..count).map(|_| rng.random_range(-scale..scale)).collect::<Vec<f64>>();
        Self {
            phi: std::array::from_fn(|_| column(0.25)),
            gain: std::array::from_fn(|_| column(1e-6)),
            x: std::array::from_fn(|_| column(1e-3)),
            out: std::array::from_fn(|_| vec![0.0; count]),
        }
    }

    fn step(&mut self, u0: f64, u1: f64) {
        self.step_with::<false>(u0, u1)
    }

    /// The same with fused multiply-adds, compiled for AVX2 + FMA (the wide kernel's width).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx,avx2,fma")]
    fn step_wide(&mut self, u0: f64, u1: f64) {
        self.step_with::<true>(u0, u1)
    }

    #[inline(always)]
    fn step_with<const FUSED: bool>(&mut self, u0: f64, u1: f64) {
        let len = self.x[0].len();
        let (p, g) = (&self.phi, &self.gain);
        let [x0, x1, x2, x3] = &self.x;
        let (x0, x1, x2, x3) = (&x0[..len], &x1[..len], &x2[..len], &x3[..len]);
        for (i, out) in self.out.iter_mut().enumerate() {
            let out = &mut out[..len];
            let (p0, p1, p2, p3) = (&p[4 * i][..len], &p[4 * i + 1][..len], &p[4 * i + 2][..len], &p[4 * i + 3][..len]);
            let (g0, g1) = (&g[2 * i][..len], &g[2 * i + 1][..len]);
            for n in 0..len {
                out[n] = if FUSED {
                    let x = g1[n].mul_add(u1, g0[n] * u0);
                    p3[n].mul_add(x3[n], p2[n].mul_add(x2[n], p1[n].mul_add(x1[n], p0[n].mul_add(x0[n], x))))
                } else {
                    p0[n] * x0[n] + p1[n] * x1[n] + p2[n] * x2[n] + p3[n] * x3[n] + g0[n] * u0 + g1[n] * u1
                };
            }
        }
        std::mem::swap(&mut self.x, &mut self.out);
    }
}

fn bare_kernel(c: &mut Criterion) {
    let loads = seeded_loads();
    let mut group = c.benchmark_group("bare_kernel");
    for n in [1, 30, 100, 200, 500] {
        let mut kernel = BareKernel::new(n);
        let mut k = 0;
        group.bench_function(BenchmarkId::from_parameter(n), |b| {
            b.iter(|| {
                let load = loads[k & 1023];
                k += 1;
                kernel.step(load.contact_fz, load.contact_fx);
                black_box(&kernel.x[1][1]);
            })
        });
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            group.bench_function(BenchmarkId::new("wide", n), |b| {
                b.iter(|| {
                    let load = loads[k & 1023];
                    k += 1;
                    // SAFETY: the CPU has AVX2 and FMA (checked above).
                    unsafe { kernel.step_wide(load.contact_fz, load.contact_fx) };
                    black_box(&kernel.x[1][1]);
                })
            });
        }
    }
    group.finish();
}

/// fmi2SetReal (inputs) + fmi2DoStep + fmi2GetReal (axle force, contact deformation) through
/// the exported C functions, as an importer calls them.
/// The C ABI path runs the process's kernel variant (REF_TIRE_KERNEL, docs/performance.md).
fn through_c_abi(c: &mut Criterion) {
    eprintln!("kernel: {:?} ({})", ref_ring::kernel_variant(), ref_ring::kernel_selection().reason);
    let loads = seeded_loads();
    let vr = |name: &str| variables().iter().find(|v| v.name == name).unwrap().value_reference;
    let inputs = [vr("contact.Fz"), vr("contact.Fx")];
    let outputs = [vr("axle.Fx"), vr("axle.Fz"), vr("axle.My"), vr("contact.w"), vr("contact.v"), vr("contact.dw")];
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(ref_tire::model_description::guid()).unwrap();
    let mut group = c.benchmark_group("fmi2DoStep_and_fmi2GetReal");
    for n in [1i32, 30, 100, 200, 500] {
        // SAFETY: valid strings, callbacks that outlive the instance, value references from the
        // table, arrays of the stated lengths; the instance is freed at the end.
        unsafe {
            let fmu = fmi2Instantiate(
                c"bench".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            );
            let modes_vr = vr("modes");
            assert_eq!(fmi2SetInteger(fmu, &modes_vr, 1, &n), fmi2Status_fmi2OK);
            fmi2SetupExperiment(fmu, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(fmu);
            fmi2ExitInitializationMode(fmu);
            let mut t = 0.0;
            let mut k = 0;
            let mut values = [0.0; 6];
            group.bench_function(BenchmarkId::from_parameter(n), |b| {
                b.iter(|| {
                    let load = loads[k & 1023];
                    k += 1;
                    fmi2SetReal(fmu, inputs.as_ptr(), 2, [load.contact_fz, load.contact_fx].as_ptr());
                    fmi2DoStep(fmu, t, H, 1);
                    t += H;
                    fmi2GetReal(fmu, outputs.as_ptr(), outputs.len(), values.as_mut_ptr());
                    black_box(&values);
                })
            });
            // fmi2DoStep alone (inputs as last set), for the ratio to the bare kernel.
            group.bench_function(BenchmarkId::new("fmi2DoStep_only", n), |b| {
                b.iter(|| {
                    black_box(fmi2DoStep(fmu, t, H, 1));
                    t += H;
                })
            });
            fmi2FreeInstance(fmu);
        }
    }
    group.finish();
}

/// A road contact's step: K point loads set, a step, w, v, dw at the K angles; and the
/// influence matrix of the K angles.
fn point_loads(c: &mut Criterion) {
    use ref_ring::{ContactDeformation, Influence, PointLoad};
    let mut group = c.benchmark_group("point_loads");
    for (n, k) in [(30, 9), (200, 9)] {
        let mut t = tire(n);
        let angles: Vec<f64> = (0..k).map(|j| -0.2 + 0.05 * j as f64).collect();
        let mut loads: Vec<PointLoad> = angles.iter().map(|&a| PointLoad::held(a, 1e3, 10.0)).collect();
        let mut at = vec![ContactDeformation::default(); k];
        let mut step = 0;
        group.bench_function(BenchmarkId::new(format!("step_K{k}"), n), |b| {
            b.iter(|| {
                step += 1;
                loads[0].fz = 1e3 + (step & 1023) as f64;
                t.set_point_loads(&loads).unwrap();
                t.step(H).unwrap();
                t.deformation_at(&angles, &mut at);
                black_box(&at);
            })
        });
        let mut influence = Influence::default();
        group.bench_function(BenchmarkId::new(format!("influence_K{k}"), n), |b| {
            b.iter(|| {
                t.influence(H, &angles, &mut influence).unwrap();
                black_box(influence.radial_hold()[0]);
            })
        });
    }
    group.finish();
}

fn rebuild(c: &mut Criterion) {
    let mut group = c.benchmark_group("rebuild");
    for n in [30, 200] {
        let mut t = tire(n);
        let mut omega = 200.0;
        group.bench_function(BenchmarkId::new("new_omega", n), |b| {
            b.iter(|| {
                omega = if omega == 200.0 { 201.0 } else { 200.0 };
                t.prepare_step(H, -omega);
            })
        });
        let mut h = H;
        group.bench_function(BenchmarkId::new("new_h", n), |b| {
            b.iter(|| {
                h = if h == H { 2.0 * H } else { H };
                t.prepare_step(h, -200.0);
            })
        });
    }
    group.finish();
}

// ---------------------------------------------------------------------------------------------
// Direct integration of Eq. 28 for the paper's case (N = 30, 0.2 s), to 1e-6 relative on contact.w.

const STOP: f64 = 0.2;
const OMEGA_PAPER: f64 = -200.0;
const LOAD: f64 = 1e4;

struct Eq28 {
    modes: Vec<ModalCoefficients>,
    radius: f64,
}

impl Eq28 {
    fn new() -> Self {
        let p = TireParameters::default();
        Self { modes: (0..=p.modes).map(|n| modal_coefficients(&p, n, OMEGA_PAPER)).collect(), radius: p.radius }
    }

    fn contact_w(&self, t: f64, y: &DVector<f64>) -> f64 {
        let theta0 = -OMEGA_PAPER * t;
        (1..self.modes.len())
            .map(|n| {
                let (s, c) = (n as f64 * theta0).sin_cos();
                n as f64 * (y[4 * n] * s - y[4 * n + 1] * c)
            })
            .sum()
    }
}

impl System<f64, DVector<f64>> for Eq28 {
    /// y = (a_n, b_n, a_n', b_n') per mode; radial load f at theta0 = -Omega t (Eq. 21).
    fn system(&self, t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let theta0 = -OMEGA_PAPER * t;
        for (n, m) in self.modes.iter().enumerate() {
            let (s, c) = (n as f64 * theta0).sin_cos();
            let amplitude = n as f64 * LOAD / (PI * self.radius);
            let (xi, zeta) = (-amplitude * s, amplitude * c);
            let (a, b, da, db) = (y[4 * n], y[4 * n + 1], y[4 * n + 2], y[4 * n + 3]);
            dy[4 * n] = da;
            dy[4 * n + 1] = db;
            dy[4 * n + 2] = (xi - m.damping * da - m.gyroscopic * db - m.stiffness * a) / m.mass;
            dy[4 * n + 3] = (zeta - m.damping * db + m.gyroscopic * da - m.stiffness * b) / m.mass;
        }
    }
}

/// contact.w every H over 0.2 s from the exact propagator.
fn exact_trace() -> Vec<f64> {
    let mut t = RingTire::new(TireParameters::default(), PropagatorKind::FullDamping).unwrap();
    t.set_inputs(Inputs::paper_case()).unwrap();
    let steps = (STOP / H).round() as usize;
    (0..steps)
        .map(|_| {
            t.step(H).unwrap();
            t.contact_deformation().w
        })
        .collect()
}

fn relative_error(trace: &[f64], reference: &[f64]) -> f64 {
    let scale = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    trace.iter().zip(reference).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())) / scale
}

fn rk4_trace(substeps: usize) -> Vec<f64> {
    let system = Eq28::new();
    let len = 4 * system.modes.len();
    let mut y = DVector::zeros(len);
    let (mut k1, mut k2, mut k3, mut k4) = (y.clone(), y.clone(), y.clone(), y.clone());
    let dt = H / substeps as f64;
    (1..=(STOP / H).round() as usize)
        .map(|k| {
            for s in 0..substeps {
                let t = (k - 1) as f64 * H + s as f64 * dt;
                system.system(t, &y, &mut k1);
                system.system(t + dt / 2.0, &(&y + &k1 * (dt / 2.0)), &mut k2);
                system.system(t + dt / 2.0, &(&y + &k2 * (dt / 2.0)), &mut k3);
                system.system(t + dt, &(&y + &k3 * dt), &mut k4);
                y += (&k1 + &k2 * 2.0 + &k3 * 2.0 + &k4) * (dt / 6.0);
            }
            system.contact_w(k as f64 * H, &y)
        })
        .collect()
}

/// DOP853 (ode_solvers), stopped at every communication point (every H) as an FMU with an
/// internal integrator must be, with sparse output: its dense output is wrong by orders of magnitude
/// on this problem (see docs/performance.md).
fn dop853_trace(tolerance: f64) -> Vec<f64> {
    let system = Eq28::new();
    let mut y = DVector::zeros(4 * system.modes.len());
    (1..=(STOP / H).round() as usize)
        .map(|k| {
            let t0 = (k - 1) as f64 * H;
            let mut solver = Dop853::from_param(
                Eq28::new(),
                t0,
                t0 + H,
                0.0,
                y.clone(),
                tolerance,
                tolerance * 1e-3,
                0.9,
                0.0,
                0.333,
                6.0,
                H,
                0.0,
                10_000_000,
                u32::MAX, // no stiffness test: the high modes are resolved, not stiff-solved
                OutputType::Sparse,
            );
            solver.integrate().unwrap();
            y = solver.results().get().1.last().unwrap().clone();
            system.contact_w(k as f64 * H, &y)
        })
        .collect()
}

fn direct_integration(c: &mut Criterion) {
    let reference = exact_trace();
    // Coarsest settings that reach 1e-6 relative on contact.w (searched before timing).
    let rk4_substeps = [2, 5, 10, 20, 40, 80]
        .into_iter()
        .find(|&s| relative_error(&rk4_trace(s), &reference) < 1e-6)
        .expect("RK4 reaches 1e-6");
    let dop_tol = [1e-8, 3e-9, 1e-9, 3e-10]
        .into_iter()
        .find(|&tol| {
            let trace = dop853_trace(tol);
            trace.len() == reference.len() && relative_error(&trace, &reference) < 1e-6
        })
        .expect("DOP853 reaches 1e-6");
    eprintln!(
        "direct integration to 1e-6: RK4 dt = {:e} s (error {:.2e}); DOP853 rtol = {dop_tol:e} (error {:.2e})",
        H / rk4_substeps as f64,
        relative_error(&rk4_trace(rk4_substeps), &reference),
        relative_error(&dop853_trace(dop_tol), &reference)
    );
    let mut group = c.benchmark_group("paper_case_0.2s_N30");
    group.sample_size(10).measurement_time(Duration::from_secs(20));
    group.bench_function("exact_propagator", |b| b.iter(|| black_box(exact_trace())));
    group.bench_function("perturbation_propagator", |b| {
        b.iter(|| {
            let mut t = RingTire::new(TireParameters::default(), PropagatorKind::Perturbation).unwrap();
            t.set_inputs(Inputs::paper_case()).unwrap();
            for _ in 0..(STOP / H).round() as usize {
                t.step(H).unwrap();
                black_box(t.contact_deformation().w);
            }
        })
    });
    group.bench_function("rk4", |b| b.iter(|| black_box(rk4_trace(rk4_substeps))));
    group.bench_function("dop853", |b| b.iter(|| black_box(dop853_trace(dop_tol))));
    group.finish();
}

criterion_group!(benches, step_cost, bare_kernel, through_c_abi, point_loads, rebuild, direct_integration);
criterion_main!(benches);
