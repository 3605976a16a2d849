//! `ref-tire`: the identification workflow of the paper's Sec. 3 for any tire.
//!
//! - `ref-tire identify measured.json [--out params.json]`: fit EI, k_w, k_v to measured modal
//!   frequencies of the standing tire, print the residuals, write a parameter file.
//! - `ref-tire frequencies params.json [--omega W]`: Eq. 9, the rotating and fixed-frame pairs at a
//!   wheel speed, and the critical speed of Eq. 39.
//!
//! - `ref-tire road --class C --length 500 --spacing 0.05 --seed 7 --out road.rdf`: a random road
//!   of an ISO 8608 class, written as a TeimOrbit poly_line (.rdf) or an `x,z` CSV (.csv).
//! - `ref-tire road classify FILE [--v V]`: the ISO 8608 class of a road file's profile (on the
//!   track v of an OpenCRG file), with the fitted G_d(n0), waviness and band.
//! - `ref-tire road sample FILE [--v V] --u U1,U2,...`: the height and slope of a road file at
//!   road coordinates u, as CSV.
//!
//! The parameter file formats are documented in `docs/parameter-files.md`, the road files in
//! `docs/roads.md`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// println! that ends the program quietly when stdout is a closed pipe (`ref-tire ... | head -1`):
/// the reader wanted no more, which is not an error; any other write error is reported.
macro_rules! out {
    ($($arg:tt)*) => {
        if let Err(e) = writeln!(std::io::stdout(), $($arg)*) {
            stdout_failed(e)
        }
    };
}

#[cold]
fn stdout_failed(e: std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    eprintln!("ref-tire: error: writing to stdout: {e}");
    std::process::exit(1)
}

use clap::{Parser, Subcommand};
use ref_ring::frame::paper_omega;
use ref_ring::identify::{FixedStiffnesses, Identification, MeasuredFrequency, identify};
use ref_ring::params_file::{Base, MeasuredFile, ParameterFile, with_path};
use ref_ring::{Parameter, TireParameters, modal};
use ref_road::{GenerateError, Road, RoadClass, Shape, classify_road, iso8608};

/// Condition number above which `identify` warns. The fit's rows are scaled so that a residual is a
/// relative frequency error, and its columns to unit norm; a relative error d in the measured
/// frequencies changes the right-hand side by about 2 d, so a parameter can move by up to
/// 2 d times the condition number. Modal frequencies are typically measured to about 0.1 %: at a
/// condition number of 1000 that bound reaches 200 %, and the data no longer determine the fit.
const MAX_CONDITION: f64 = 1e3;

/// Largest |fitted - measured| / measured [%] before `identify` warns that the model misses the data.
const MAX_RESIDUAL_PERCENT: f64 = 1.0;

/// The measurement error the sensitivity table assumes: 0.1 % of each frequency, typical of a modal
/// test on a standing tire (0.1 Hz at 100 Hz).
const FREQUENCY_ERROR: f64 = 1e-3;

/// Worst-case change [%] of a fitted parameter under [`FREQUENCY_ERROR`] in every frequency (first
/// order, worst signs) above which `identify` warns that the data do not determine it.
const MAX_SENSITIVITY_PERCENT: f64 = 10.0;

/// Tire parameter files for the REF tire model: identification and modal frequencies.
#[derive(Parser, Debug)]
#[command(name = "ref-tire", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Fit EI, k_w and k_v to measured frequencies of the standing tire (Eq. 9) and write a parameter file.
    Identify {
        /// The measured-frequency file (JSON): modes with frequencies, optional weights, fixed stiffnesses.
        measured: PathBuf,
        /// Parameter file with the tire's other values (r, b, A, rho, p0, ...); overrides the file's "base".
        #[arg(long)]
        base: Option<PathBuf>,
        /// Where to write the identified parameter file [default: <measured stem>-identified.json].
        #[arg(short, long)]
        out: Option<PathBuf>,
        /// Name of the identified tire [default: the file's "name", else the base's with " (identified)"].
        #[arg(long)]
        name: Option<String>,
        /// Warn when the condition number of the fit exceeds this.
        #[arg(long, default_value_t = MAX_CONDITION)]
        max_condition: f64,
    },
    /// Print Eq. 9, the rotating-frame and fixed-frame frequency pairs, and the critical speed.
    Frequencies {
        /// The parameter file (JSON).
        params: PathBuf,
        /// Wheel spin omega [rad/s], ISO 8855 (positive = rolling forward; the paper's Omega = -omega).
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        omega: f64,
        /// Highest mode n to list [default: 8, or the file's number of modes if lower].
        #[arg(long)]
        max_mode: Option<usize>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Generate a random road of an ISO 8608 class and write it as a TeimOrbit poly_line (.rdf) or an x,z CSV (.csv);
    /// or classify or sample a road file.
    #[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
    Road {
        #[command(subcommand)]
        action: Option<RoadAction>,
        /// ISO 8608 road class, A (very good) to H (very poor).
        #[arg(long, default_value = "C")]
        class: String,
        /// Length of the road [m]; it is sampled from 0 to the last multiple of the spacing within it.
        #[arg(long, default_value_t = 500.0, allow_negative_numbers = true)]
        length: f64,
        /// Spacing of the samples [m].
        #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
        spacing: f64,
        /// Seed of the random phases: the same seed, class, length and spacing give the same road, bit for bit.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The file to write: .rdf (TeimOrbit road data file, metres) or .csv (x,z in metres).
        #[arg(short, long, required = true)]
        out: Option<PathBuf>,
    },
}

#[derive(Subcommand, Debug)]
enum RoadAction {
    /// Fit ISO 8608's G_d(n0) and waviness w to the Welch PSD of a road file's profile and print its class A-H.
    Classify {
        /// The road file: .rdf, .csv or .crg.
        file: PathBuf,
        /// Lateral position of the track on an OpenCRG road [m], positive left.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        v: f64,
    },
    /// Print the height z [m] and slope dz/du of a road file at road coordinates u, as CSV "u,z,slope".
    Sample {
        /// The road file: .rdf, .csv or .crg.
        file: PathBuf,
        /// Lateral position of the track on an OpenCRG road [m], positive left.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        v: f64,
        /// Road coordinates u [m], comma-separated (--u=-1,0,2.5 when the first is negative).
        #[arg(long, value_delimiter = ',', num_args = 1.., allow_negative_numbers = true, required = true)]
        u: Vec<f64>,
    },
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        Command::Identify { measured, base, out, name, max_condition } => {
            run_identify(&measured, base.as_deref(), out, name, max_condition)
        }
        Command::Frequencies { params, omega, max_mode, json } => run_frequencies(&params, omega, max_mode, json),
        Command::Road { action: Some(RoadAction::Classify { file, v }), .. } => run_classify(&file, v),
        Command::Road { action: Some(RoadAction::Sample { file, v, u }), .. } => run_sample(&file, v, &u),
        Command::Road { action: None, class, length, spacing, seed, out } => match out {
            Some(out) => run_road(&class, length, spacing, seed, &out),
            None => Err("road: --out is required to generate a road".into()),
        },
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ref-tire: error: {e}");
            ExitCode::FAILURE
        }
    }
}

type Result<T> = std::result::Result<T, String>;

fn symbol_and_field(p: Parameter) -> String {
    format!("{} ({})", p.symbol(), p.spec().name)
}

fn run_identify(
    measured_path: &Path,
    base_override: Option<&Path>,
    out: Option<PathBuf>,
    name: Option<String>,
    max_condition: f64,
) -> Result<()> {
    let text =
        std::fs::read_to_string(measured_path).map_err(|e| format!("{}: cannot read: {e}", measured_path.display()))?;
    let measured = MeasuredFile::parse(&text).map_err(|e| with_path(measured_path, &e))?;
    let base = match (base_override, &measured.base) {
        (Some(path), _) => ParameterFile::read(path)?,
        (None, Some(Base::Path(rel))) => {
            let dir = measured_path.parent().unwrap_or(Path::new("."));
            ParameterFile::read(&dir.join(rel))?
        }
        (None, Some(Base::Inline(file))) => (**file).clone(),
        (None, None) => {
            return Err(format!(
                "{}: base: missing; give a parameter file there or with --base (r, b, A, rho and p0 enter Eq. 9)",
                measured_path.display()
            ));
        }
    };
    let fit = identify(&base.parameters, &measured.modes, &measured.fixed)
        .map_err(|e| format!("{}: {e}", measured_path.display()))?;

    print_identification(measured_path, &base, &measured.fixed, &fit);
    let sensitivity = sensitivity(&base.parameters, &measured.modes, &measured.fixed, &fit);
    print_sensitivity(&sensitivity);
    for w in identification_warnings(&fit, &sensitivity, max_condition) {
        eprintln!("ref-tire: warning: {w}");
    }

    let modes: Vec<String> = measured.modes.iter().map(|m| m.mode.to_string()).collect();
    let source =
        measured_path.file_name().map_or_else(|| measured_path.display().to_string(), |f| f.to_string_lossy().into());
    let identified = ParameterFile {
        name: name.or(measured.name).unwrap_or_else(|| format!("{} (identified)", base.name)),
        notes: Some(format!(
            "EI, k_w, k_v identified by `ref-tire identify` from n = {} of {source} (condition number {:.3}); \
             the other values from {}",
            modes.join(", "),
            fit.condition_number,
            base.name
        )),
        parameters: fit.parameters,
    };
    let out = out.unwrap_or_else(|| {
        let stem = measured_path.file_stem().map_or_else(|| "measured".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from(format!("{stem}-identified.json"))
    });
    identified.write(&out).map_err(|e| format!("cannot write the parameter file: {e}"))?;
    out!("wrote {}", out.display());
    Ok(())
}

/// `x` with `digits` significant digits, in plain notation from 1e-3 to 1e6.
fn sig(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-3..6).contains(&e) {
        format!("{x:.*}", (digits as i32 - 1 - e).max(0) as usize)
    } else {
        format!("{x:.*e}", digits - 1)
    }
}

/// A percentage for a table, with rounding noise shown as 0.
fn percent(x: f64, decimals: usize) -> String {
    let x = if x.abs() < 0.5 * 10f64.powi(-(decimals as i32)) { 0.0 } else { x };
    format!("{x:+.decimals$}")
}

/// The fitted stiffnesses with their value and unit.
fn stiffnesses(p: &TireParameters) -> [(Parameter, f64, &'static str); 3] {
    [Parameter::BendingStiffness, Parameter::RadialStiffness, Parameter::TangentialStiffness]
        .map(|q| (q, q.spec().get(p).unwrap_or(f64::NAN), q.spec().unit))
}

fn is_fixed(fixed: &FixedStiffnesses, p: Parameter) -> bool {
    match p {
        Parameter::BendingStiffness => fixed.bending_stiffness.is_some(),
        Parameter::RadialStiffness => fixed.radial_stiffness.is_some(),
        _ => fixed.tangential_stiffness.is_some(),
    }
}

fn print_identification(measured_path: &Path, base: &ParameterFile, fixed: &FixedStiffnesses, fit: &Identification) {
    out!(
        "Identification (Eq. 9) from {} modes of {}; the other parameters from \"{}\"",
        fit.residuals.len(),
        measured_path.display(),
        base.name
    );
    out!();
    out!("{:>4}  {:>14}  {:>12}  {:>10}", "n", "measured [Hz]", "fitted [Hz]", "error [%]");
    for r in &fit.residuals {
        out!("{:>4}  {:>14.3}  {:>12.3}  {:>10}", r.mode, r.measured_hz, r.fitted_hz, percent(100.0 * r.relative, 4));
    }
    let free = stiffnesses(&fit.parameters).iter().filter(|(p, ..)| !is_fixed(fixed, *p)).count();
    if fit.residuals.len() == free {
        out!("({free} modes for {free} unknowns: an exact fit, the residuals are zero by construction)");
    }
    out!();
    for (parameter, value, unit) in stiffnesses(&fit.parameters) {
        let how = if is_fixed(fixed, parameter) {
            "fixed"
        } else if fit.at_bound.contains(&parameter) {
            "fitted, at its bound 0"
        } else {
            "fitted"
        };
        out!("  {:<19} = {:>10} {unit:<5} ({how})", symbol_and_field(parameter), sig(value, 6));
    }
    out!("  condition number of the fit: {:.3}", fit.condition_number);
}

/// Change [%] of each fitted stiffness when one measured frequency is FREQUENCY_ERROR higher:
/// `rows[i][j]` for mode i and stiffness j (`None` for a fixed one); the fit is refitted for each.
struct Sensitivity {
    modes: Vec<usize>,
    rows: Vec<[Option<f64>; 3]>,
}

impl Sensitivity {
    /// First-order worst case over the signs of the errors: sum over the modes of |change|.
    fn worst(&self, j: usize) -> Option<f64> {
        self.rows.iter().map(|r| r[j].map(f64::abs)).sum()
    }
}

fn sensitivity(
    base: &TireParameters,
    measured: &[MeasuredFrequency],
    fixed: &FixedStiffnesses,
    fit: &Identification,
) -> Sensitivity {
    let nominal = stiffnesses(&fit.parameters);
    let rows = (0..measured.len())
        .map(|i| {
            let mut perturbed = measured.to_vec();
            perturbed[i].frequency_hz *= 1.0 + FREQUENCY_ERROR;
            let refit = identify(base, &perturbed, fixed).ok();
            let mut row = [None; 3];
            for (j, (parameter, value, _)) in nominal.iter().enumerate() {
                if is_fixed(fixed, *parameter) {
                    continue;
                }
                row[j] = Some(refit.as_ref().map_or(f64::NAN, |r| {
                    let new = stiffnesses(&r.parameters)[j].1;
                    if *value == 0.0 {
                        if new == 0.0 { 0.0 } else { f64::INFINITY }
                    } else {
                        100.0 * (new / value - 1.0)
                    }
                }));
            }
            row
        })
        .collect();
    Sensitivity { modes: measured.iter().map(|m| m.mode).collect(), rows }
}

fn print_sensitivity(s: &Sensitivity) {
    out!();
    out!("Change [%] of each stiffness for a {} % higher frequency of one mode:", 100.0 * FREQUENCY_ERROR);
    out!("{:>4}  {:>10}  {:>10}  {:>10}", "n", "EI", "k_w", "k_v");
    let cell = |v: Option<f64>| v.map_or_else(|| "fixed".to_owned(), |v| percent(v, 2));
    for (n, row) in s.modes.iter().zip(&s.rows) {
        out!("{n:>4}  {:>10}  {:>10}  {:>10}", cell(row[0]), cell(row[1]), cell(row[2]));
    }
    let worst = |j| s.worst(j).map_or_else(|| "fixed".to_owned(), |v| format!("{v:.2}"));
    out!("{:>4}  {:>10}  {:>10}  {:>10}", "all", worst(0), worst(1), worst(2));
    out!("(all: {} % in every frequency with the worst signs, to first order)", 100.0 * FREQUENCY_ERROR);
}

fn identification_warnings(fit: &Identification, sensitivity: &Sensitivity, max_condition: f64) -> Vec<String> {
    let mut out = Vec::new();
    if fit.condition_number > max_condition {
        out.push(format!(
            "the fit is ill-conditioned: condition number {:.3e} > {max_condition:.0e}; a {} % error in the \
             measured frequencies may move the parameters by up to {:.0} %. Use modes further apart (low and high n) \
             or hold one stiffness in \"fixed\".",
            fit.condition_number,
            100.0 * FREQUENCY_ERROR,
            2.0 * 100.0 * FREQUENCY_ERROR * fit.condition_number
        ));
    }
    for (j, (parameter, ..)) in stiffnesses(&fit.parameters).iter().enumerate() {
        if let Some(worst) = sensitivity.worst(j).filter(|w| w.is_nan() || *w > MAX_SENSITIVITY_PERCENT) {
            let hint = if *parameter == Parameter::TangentialStiffness {
                " Measure n = 0 (torsion, k_0 = k_v) or n = 1 (k_w + k_v), or hold it in \"fixed\"."
            } else {
                " Add modes where it matters more, or hold it in \"fixed\"."
            };
            out.push(format!(
                "{} is poorly determined: a {} % error in the measured frequencies can change it by {worst:.1} % \
                 (> {MAX_SENSITIVITY_PERCENT} %).{hint}",
                symbol_and_field(*parameter),
                100.0 * FREQUENCY_ERROR
            ));
        }
    }
    for &p in &fit.at_bound {
        out.push(format!(
            "{} hit its bound 0: the measured frequencies ask for a negative value, so it was held at 0 and the \
             others refitted. Check the data, drop modes, or hold it in \"fixed\".",
            symbol_and_field(p)
        ));
    }
    let worst = fit.residuals.iter().map(|r| 100.0 * r.relative.abs()).fold(0.0, f64::max);
    if worst > MAX_RESIDUAL_PERCENT {
        out.push(format!(
            "the fitted frequencies miss the measured ones by up to {worst:.2} % (> {MAX_RESIDUAL_PERCENT} %)"
        ));
    }
    out
}

fn run_frequencies(path: &Path, omega: f64, max_mode: Option<usize>, json: bool) -> Result<()> {
    let file = ParameterFile::read(path)?;
    let p = &file.parameters;
    if !omega.is_finite() {
        return Err(format!("--omega {omega}: must be finite"));
    }
    let max_mode = match max_mode {
        Some(m) if m > p.modes => {
            return Err(format!("--max-mode {m}: the tire in {} has {} modes", path.display(), p.modes));
        }
        Some(m) => m,
        None => p.modes.min(8),
    };
    // + 0.0 turns -0 into 0 for printing.
    let paper = paper_omega(omega) + 0.0;
    let critical = critical(p);
    if let Some((c, _)) = critical.filter(|(c, _)| omega.abs() > *c) {
        eprintln!(
            "ref-tire: warning: |omega| = {} rad/s is above omega_critical = {c:.3} rad/s: with damping the n = 1 \
             response grows (Sec. 6.2)",
            omega.abs()
        );
    }
    let rows: Vec<(usize, f64, [f64; 2], [f64; 2])> = (0..=max_mode)
        .map(|n| {
            (
                n,
                modal::natural_frequency_hz(p, n),
                modal::rotating_frequencies(p, n, paper),
                modal::fixed_frame_frequencies(p, n, paper),
            )
        })
        .collect();
    if json {
        let modes: Vec<serde_json::Value> = rows
            .iter()
            .map(|(n, f, rot, fixed)| {
                serde_json::json!({"n": n, "eq9_hz": f, "rotating_rad_s": rot, "fixed_frame_rad_s": fixed})
            })
            .collect();
        let doc = serde_json::json!({
            "name": file.name,
            "omega": omega,
            "omega_paper": paper,
            "modes": modes,
            "omega_critical": critical.map(|c| c.0),
            "critical_mode": critical.map(|c| c.1),
        });
        out!("{}", serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?);
        return Ok(());
    }
    out!("{} ({}, {} modes)", file.name, path.display(), p.modes);
    out!("Eq. 9: standing tire. Pairs at omega = {omega} rad/s (ISO 8855; paper Omega = {paper} rad/s):");
    out!("rotating frame omega_n1,2 (Table 3), fixed frame omega_hat_n1,2 = omega_n1 - n Omega, -omega_n2 - n Omega");
    out!();
    out!(
        "{:>4}  {:>12}  {:>14}  {:>14}  {:>16}  {:>16}",
        "n",
        "Eq. 9 [Hz]",
        "omega_n1",
        "omega_n2",
        "omega_hat_n1",
        "omega_hat_n2"
    );
    out!("{:>4}  {:>12}  {:>14}  {:>14}  {:>16}  {:>16}", "", "", "[rad/s]", "[rad/s]", "[rad/s]", "[rad/s]");
    for (n, f, [w1, w2], [h1, h2]) in &rows {
        out!("{n:>4}  {f:>12.3}  {w1:>14.3}  {w2:>14.3}  {h1:>16.3}  {h2:>16.3}");
    }
    out!();
    match critical {
        Some((c, n)) => {
            out!("omega_critical = {c:.3} rad/s (Eq. 39, mode n = {n}); above it the damped response grows")
        }
        None => out!("omega_critical: none (Eq. 39 has no real root for n = 1..{})", p.modes),
    }
    Ok(())
}

/// The critical speed of Eq. 39 and the mode it belongs to.
fn critical(p: &TireParameters) -> Option<(f64, usize)> {
    (1..=p.modes)
        .filter_map(|n| modal::critical_speed_of_mode(p, n).map(|c| (c, n)))
        .reduce(|a, b| if b.0 < a.0 { b } else { a })
}

fn run_road(class: &str, length: f64, spacing: f64, seed: u64, out: &Path) -> Result<()> {
    let class: RoadClass = class.parse().map_err(|e: GenerateError| format!("--class: {e}"))?;
    let extension = out.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    if !matches!(extension.as_deref(), Some("rdf" | "csv")) {
        return Err(format!("--out {}: the file must end in .rdf or .csv", out.display()));
    }
    let road = iso8608::generate(class, length, spacing, seed).map_err(|e| e.to_string())?;
    road.write_file(out).map_err(|e| e.to_string())?;
    out!(
        "wrote {}: ISO 8608 class {class} road, G_d(n0) = {:e} m^3, seed {seed}",
        out.display(),
        class.reference_psd()
    );
    if let Shape::PolyLine(line) = road.shape() {
        let (x, z) = (line.x(), line.z());
        let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
        out!("  {} points from 0 to {} m every {spacing} m, RMS height {:.2} mm", z.len(), x[x.len() - 1], 1e3 * rms);
    }
    Ok(())
}

/// A road file on the track v.
fn read_road(file: &Path, v: f64) -> Result<Road> {
    Road::from_file(file).and_then(|road| road.on_track(v)).map_err(|e| e.to_string())
}

fn run_classify(file: &Path, v: f64) -> Result<()> {
    let road = read_road(file, v)?;
    let fit = classify_road(&road).map_err(|e| format!("{}: {e}", file.display()))?;
    let track = road.track().map(|v| format!(" on the track v = {v} m")).unwrap_or_default();
    println!("{}{track}: ISO 8608 class {}", file.display(), fit.class);
    println!(
        "  G_d(n0) = {:.4e} m^3 (w = 2), n0 = 0.1 cycles/m; with w free: G_d(n0) = {:.4e} m^3, w = {:.3}",
        fit.reference_psd, fit.free_reference_psd, fit.waviness
    );
    println!(
        "  band {:.4} to {:.4} cycles/m (wavelengths {:.3} to {:.3} m), {} third-octave bands",
        fit.band.0,
        fit.band.1,
        1.0 / fit.band.1,
        1.0 / fit.band.0,
        fit.bands.len()
    );
    println!(
        "  Welch PSD of {:.3} m at {} m spacing: {} Hann segments of {:.3} m, half overlap",
        fit.length, fit.spacing, fit.segments, fit.segment_length
    );
    let (lower, upper) = fit.class.limits();
    let limit = |l: Option<f64>| l.map_or("-".to_owned(), |l| format!("{l:e}"));
    println!("  class {} limits: {} to {} m^3", fit.class, limit(lower), limit(upper));
    Ok(())
}

fn run_sample(file: &Path, v: f64, u: &[f64]) -> Result<()> {
    let road = read_road(file, v)?;
    println!("u,z,slope");
    for &u in u {
        // `{}` prints the shortest decimal that reads back to the same f64.
        println!("{u},{},{}", road.height(u), road.slope(u));
    }
    Ok(())
}
