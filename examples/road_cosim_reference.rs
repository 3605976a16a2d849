//! The road-mode quarter car's references (systems/quarter-car-road: the road tire FMU
//! `ref_tire_road` on the quarter-car FMU with `contact.mode` = 2), for
//! tests/python/test_cosim_road.py and scripts/road_cleat_run.py (docs/road.md, "Co-simulation"):
//!
//! - `monolithic.csv`: the monolithic reference. The quarter car (`ContactModel::External`) and
//!   the road tire (`RoadTire`, one substep per step) stepped together at a fine step h, in
//!   dependency order (the tire's axle force of t_j, then the car's hub motion with it), at h and
//!   h/2 and extrapolated (Richardson, 2 y(h/2) - y(h)): both the coupling and the tire's substep
//!   are first order in h. With `--levels 3` also at h/4, and the change of the extrapolation
//!   from (h, h/2) to (h/2, h/4) is printed: an estimate of the reference's error.
//! - `jacobi.csv`: the in-process master with libcosim's exchange (every output read before any
//!   input is set) at `--step`, the tire's substep `--contact-h`, the axle force held or
//!   extrapolated by the car (`--extrapolation 0|1`, the FMU's `axle.extrapolation`), the
//!   tire's hub.az the car's hub.az or (`--mid 1`, the default when extrapolating) its
//!   hub.az_mid, as systems/quarter-car-road connects them.
//!
//! `--no-reference` writes `jacobi.csv` only. Both start as the FMUs do: the car at rest on
//! `--deflection` (the FMU's `tire.static_deflection`), the tire settled under that hub. Rows at
//! t_k = k step, k = 1 .. stop/step. `--static-deflection` prints the road tire's static deflection under the car's
//! static load on a flat road (secant iterations on the settled axle force) and exits.
//!
//!     cargo run --release --example road_cosim_reference -- OUT_DIR [--road FILE] [--stop 0.256]
//!         [--step 1e-3] [--contact-h 2.5e-4] [--extrapolation 0|1] [--mid 0|1] [--fine 1e-5]
//!         [--levels 2|3] [--no-reference] [--deflection D] [--omega 60]
//!     cargo run --release --example road_cosim_reference -- --static-deflection [--omega 60]

use quarter_car::{AxleForce, ContactModel, Inputs, Outputs, QuarterCar, QuarterCarParameters, RoadProfile};
use ref_ring::{PropagatorKind, RingTire, TireParameters};
use ref_road::Road;
use road_tire::{ContactParameters, HubMotion, RingPatch, RoadSurface, RoadTire};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

type Tire = RoadTire<RingPatch, Arc<RoadSurface>>;

const USAGE: &str = "usage: road_cosim_reference OUT_DIR [--road FILE] [--stop S] [--step H] [--contact-h S] \
                     [--extrapolation 0|1] [--mid 0|1] [--fine H] [--levels 2|3] [--no-reference] [--deflection D] [--omega W]\n       \
                     road_cosim_reference --static-deflection [--omega W]";
const COLUMNS: &str = "time,hub.z,hub.vz,hub.az,body.z,axle.Fz,contact.Fz,contact.penetration,road.z";
const GRAVITY: f64 = 9.81;

/// The car of the system file: the defaults in road mode, the cleat's shape for its road.z.
fn car_parameters(omega: f64) -> QuarterCarParameters {
    QuarterCarParameters {
        contact: ContactModel::External,
        road: RoadProfile::default_cleat(),
        omega,
        ..Default::default()
    }
}

fn new_tire(road: Arc<RoadSurface>, contact: ContactParameters) -> Result<Tire, String> {
    // As the road tire FMU builds it (road-tire-fmu: no point-contact angle, exact propagator).
    let params = TireParameters { contact_angle: 0.0, ..TireParameters::default() };
    let mut ring = RingTire::new(params, PropagatorKind::FullDamping).map_err(|e| e.to_string())?;
    ring.set_gravity(GRAVITY).map_err(|e| e.to_string())?;
    RoadTire::new(RingPatch::new(ring), road, contact).map_err(|e| e.to_string())
}

/// What the car gives the tire: its hub's road coordinate, height, velocities, acceleration.
fn hub_motion(o: &Outputs) -> HubMotion {
    HubMotion { x: o.hub_x, z: o.hub_z, vx: o.hub_vx, vz: o.hub_vz, ax: 0.0, az: o.hub_az }
}

fn axle_fz(tire: &Tire) -> f64 {
    tire.ring().ring().axle_load().fz
}

/// The road tire's settled axle force on a flat road with the hub `deflection` below the
/// unloaded radius, rolling at `omega`.
fn flat_road_axle_force(deflection: f64, omega: f64) -> Result<f64, String> {
    let flat = Arc::new(RoadSurface::new(Road::flat()));
    let mut tire = new_tire(flat, ContactParameters::default())?;
    let r = tire.ring().ring().parameters().radius;
    tire.set_hub(HubMotion { z: r - deflection, vx: omega * r, ..Default::default() }).map_err(|e| e.to_string())?;
    tire.set_omega(omega).map_err(|e| e.to_string())?;
    tire.settle().map_err(|e| e.to_string())?;
    Ok(axle_fz(&tire))
}

/// The deflection at which the settled axle force is the car's static (m_s + m_h) g: secant
/// iterations to 1e-9 N. Returns (deflection, its residual force).
fn static_deflection(omega: f64) -> Result<(f64, f64), String> {
    let target = car_parameters(omega).static_axle_force();
    let f = |d: f64| flat_road_axle_force(d, omega).map(|fz| fz - target);
    let (mut d0, mut d1) = (0.015, 0.017);
    let (mut f0, mut f1) = (f(d0)?, f(d1)?);
    for _ in 0..30 {
        if f1.abs() < 1e-9 || f1 == f0 {
            break;
        }
        let d2 = d1 - f1 * (d1 - d0) / (f1 - f0);
        (d0, f0, d1) = (d1, f1, d2);
        f1 = f(d1)?;
    }
    Ok((d1, f1))
}

/// The two models after the FMUs' initialization: the car at rest on `deflection`, the tire
/// settled under its hub (hub.az = 0, as the car gives it in Initialization Mode), the car's
/// axle force the tire's.
fn start(
    road: &Arc<RoadSurface>,
    contact: ContactParameters,
    deflection: f64,
    omega: f64,
    axle_force: AxleForce,
) -> Result<(QuarterCar, Tire), String> {
    let mut car = QuarterCar::new(car_parameters(omega)).map_err(|e| e.to_string())?;
    car.place_at_equilibrium(-deflection).map_err(|e| e.to_string())?;
    car.set_axle_force(axle_force);
    let mut tire = new_tire(Arc::clone(road), contact)?;
    tire.set_hub(HubMotion { az: 0.0, ..hub_motion(&car.outputs()) }).map_err(|e| e.to_string())?;
    tire.set_omega(car.parameters().omega).map_err(|e| e.to_string())?;
    tire.settle().map_err(|e| e.to_string())?;
    car.set_inputs(Inputs { axle_fz: axle_fz(&tire), ..*car.inputs() }).map_err(|e| e.to_string())?;
    Ok((car, tire))
}

/// A row of the CSV files; the car's hub.az with its input as it stands.
fn row(t: f64, car: &QuarterCar, tire: &Tire) -> [f64; 9] {
    let o = car.outputs();
    let patch = tire.outputs();
    [t, o.hub_z, o.hub_vz, o.hub_az, o.body_z, axle_fz(tire), patch.fz, patch.penetration, tire.road_height()]
}

struct Run {
    road: Arc<RoadSurface>,
    deflection: f64,
    omega: f64,
    stop: f64,
    step: f64,
}

impl Run {
    fn steps(&self) -> usize {
        (self.stop / self.step).round() as usize
    }

    /// Dependency order at the fine step h (the tire's substep h), sampled every `step`.
    fn tightly_coupled(&self, h: f64) -> Result<Vec<[f64; 9]>, String> {
        let per_sample = (self.step / h).round() as usize;
        if per_sample == 0 || ((per_sample as f64) * h - self.step).abs() > 1e-9 * self.step {
            return Err(format!("--fine {h} must divide --step {}", self.step));
        }
        let contact = ContactParameters { substep: h, ..Default::default() };
        let (mut car, mut tire) = start(&self.road, contact, self.deflection, self.omega, AxleForce::Held)?;
        let mut rows = Vec::with_capacity(self.steps());
        for k in 0..self.steps() {
            for j in 0..per_sample {
                let t = (k * per_sample + j) as f64 * h;
                car.set_inputs(Inputs { axle_fz: axle_fz(&tire), ..*car.inputs() }).map_err(|e| e.to_string())?;
                tire.set_hub(hub_motion(&car.outputs())).map_err(|e| e.to_string())?;
                tire.set_time(t);
                tire.step(h).map_err(|e| format!("reference at t = {t}: {e}"))?;
                car.step(h).map_err(|e| format!("reference at t = {t}: {e}"))?;
            }
            car.set_inputs(Inputs { axle_fz: axle_fz(&tire), ..*car.inputs() }).map_err(|e| e.to_string())?;
            rows.push(row((k + 1) as f64 * self.step, &car, &tire));
        }
        Ok(rows)
    }

    /// libcosim's exchange: step both, then read every output, then set every input. The
    /// tire's hub.az is the car's hub.az, or with `mid` its hub.az_mid.
    fn jacobi(&self, contact_h: f64, axle_force: AxleForce, mid: bool) -> Result<Vec<[f64; 9]>, String> {
        let contact = ContactParameters { substep: contact_h, ..Default::default() };
        let (mut car, mut tire) = start(&self.road, contact, self.deflection, self.omega, axle_force)?;
        let mut rows = Vec::with_capacity(self.steps());
        for k in 0..self.steps() {
            let t = k as f64 * self.step;
            tire.set_time(t);
            tire.step(self.step).map_err(|e| format!("jacobi at t = {t}: {e}"))?;
            car.step(self.step).map_err(|e| format!("jacobi at t = {t}: {e}"))?;
            // What the master reads after the step: the car's outputs with the axle force acting
            // (held, or the end of its ramp), before the new one is set.
            rows.push(row((k + 1) as f64 * self.step, &car, &tire));
            let o = car.outputs();
            let hub = HubMotion { az: if mid { o.hub_az_mid } else { o.hub_az }, ..hub_motion(&o) };
            let fz = axle_fz(&tire);
            tire.set_hub(hub).map_err(|e| e.to_string())?;
            car.set_inputs(Inputs { axle_fz: fz, ..*car.inputs() }).map_err(|e| e.to_string())?;
        }
        Ok(rows)
    }
}

fn richardson(coarse: &[[f64; 9]], fine: &[[f64; 9]]) -> Vec<[f64; 9]> {
    coarse
        .iter()
        .zip(fine)
        .map(|(c, f)| std::array::from_fn(|i| if i == 0 { f[0] } else { 2.0 * f[i] - c[i] }))
        .collect()
}

fn write_rows(path: &Path, rows: &[[f64; 9]]) -> Result<(), String> {
    let mut s = format!("{COLUMNS}\n");
    for r in rows {
        let cells: Vec<String> = r.iter().map(|v| format!("{v:e}")).collect();
        writeln!(s, "{}", cells.join(",")).unwrap();
    }
    std::fs::write(path, s).map_err(|e| format!("{}: {e}", path.display()))
}

fn parse<T: std::str::FromStr>(name: &str, value: String) -> Result<T, String>
where
    T::Err: std::fmt::Display,
{
    value.parse().map_err(|e| format!("{name} {value}: {e}"))
}

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1).peekable();
    let mut out: Option<PathBuf> = None;
    let mut road_file = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/roads/cleat.csv"));
    let (mut stop, mut step, mut contact_h, mut fine) = (0.256, 1e-3, ContactParameters::default().substep, 1e-5);
    let (mut extrapolation, mut levels, mut omega) = (0, 2, 60.0);
    let mut mid: Option<i32> = None;
    let mut with_reference = true;
    let mut deflection: Option<f64> = None;
    let mut only_statics = false;
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{arg} needs a value\n{USAGE}"));
        match arg.as_str() {
            "--road" => road_file = PathBuf::from(value()?),
            "--stop" => stop = parse("--stop", value()?)?,
            "--step" => step = parse("--step", value()?)?,
            "--contact-h" => contact_h = parse("--contact-h", value()?)?,
            "--fine" => fine = parse("--fine", value()?)?,
            "--levels" => levels = parse("--levels", value()?)?,
            "--extrapolation" => extrapolation = parse("--extrapolation", value()?)?,
            "--mid" => mid = Some(parse("--mid", value()?)?),
            "--no-reference" => with_reference = false,
            "--deflection" => deflection = Some(parse("--deflection", value()?)?),
            "--omega" => omega = parse("--omega", value()?)?,
            "--static-deflection" => only_statics = true,
            other if out.is_none() && !other.starts_with("--") => out = Some(PathBuf::from(other)),
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    if only_statics {
        let (d, residual) = static_deflection(omega)?;
        let (d0, _) = static_deflection(0.0)?;
        println!(
            "static deflection {d:.12} m at omega = {omega} rad/s (residual {residual:.3e} N); standing {d0:.12} m"
        );
        return Ok(());
    }
    let out = out.ok_or(USAGE)?;
    let axle_force = AxleForce::from_code(extrapolation).ok_or("--extrapolation: 0 (held) or 1 (extrapolated)")?;
    if !(2..=3).contains(&levels) {
        return Err("--levels: 2 or 3".into());
    }
    let road = Road::from_file(&road_file).map_err(|e| e.to_string())?;
    let deflection = match deflection {
        Some(d) => d,
        None => static_deflection(omega)?.0,
    };
    let run = Run { road: Arc::new(RoadSurface::new(road)), deflection, omega, stop, step };
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mid = mid.unwrap_or(extrapolation) == 1;
    write_rows(&out.join("jacobi.csv"), &run.jacobi(contact_h, axle_force, mid)?)?;
    if !with_reference {
        println!(
            "road_cosim_reference: {} steps of {step} s (deflection {deflection} m); written to {}",
            run.steps(),
            out.display()
        );
        return Ok(());
    }
    let (coarse, half) = (run.tightly_coupled(fine)?, run.tightly_coupled(fine / 2.0)?);
    let reference = richardson(&coarse, &half);
    if levels == 3 {
        let finer = richardson(&half, &run.tightly_coupled(fine / 4.0)?);
        let names: Vec<&str> = COLUMNS.split(',').collect();
        for i in [1, 5, 6] {
            let change = reference.iter().zip(&finer).map(|(a, b)| (a[i] - b[i]).abs()).fold(0.0, f64::max);
            let plain = coarse.iter().zip(&half).map(|(a, b)| (a[i] - b[i]).abs()).fold(0.0, f64::max);
            println!(
                "reference {}: extrapolated (h, h/2) vs (h/2, h/4) {change:.3e}; plain h vs h/2 {plain:.3e}",
                names[i]
            );
        }
    }
    write_rows(&out.join("monolithic.csv"), &reference)?;
    println!(
        "road_cosim_reference: {} steps of {step} s (deflection {deflection} m); reference at {fine} s and {} s; \
         written to {}",
        run.steps(),
        fine / 2.0,
        out.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("road_cosim_reference: {e}");
            ExitCode::FAILURE
        }
    }
}
