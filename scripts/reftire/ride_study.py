"""The ride study: the half car on two road-mode REF tires over ISO 8608 random roads, for every
speed, road class and tire parameter file, with the ISO 2631-1 comfort metrics (docs/ride.md).

    .venv/bin/python scripts/ride_study.py --speeds 10,20,30 --classes A,B,C \\
        --variants params/195-70R14-*.json --out results/ride

Each run: the road of its class (`ref-tire road --class C --length L --spacing 0.05 --seed S`),
shifted to start --lead-in metres ahead of the front hub behind a flat lead-in, under both tires;
the half-car FMU and two instances of the road-tire FMU from the static equilibrium (the tire's
static deflections solved with the tire FMU for each variant), stepped at H = --step by fmpy in the
worker process (reftire.ride) until the front hub reaches the road's end. The metrics are taken
from the moment the front wheel leaves the lead-in.

Where it runs:
  (default)                  a dask.distributed LocalCluster of --workers processes, started here
  --scheduler tcp://HOST:8786  an existing cluster: its scheduler and workers started from the
                               venv that scripts/setup.sh makes (it holds this package), the FMUs
                               at the same paths on every machine (docs/ride.md)
  --serial                   in this process, no dask

The arguments are checked before anything runs. Writes into --out (target/ride-study unless
given): ride.csv (one row per run, in grid order: speed, road_class, variant, seed,
wk_rms, we_rms, vdv, crest, peak_axle_Fz_front, peak_axle_Fz_rear, error), runs/<run>.csv (time,
seat_az, pitch_acc, axle_Fz_front, axle_Fz_rear), roads/ (the roads as run), timing.csv (wall time
per run), ride_wk_rms.png (a_w against speed) and ride_psd.png (PSD of the seat acceleration). A
run that fails has its error in ride.csv and the study goes on; a run whose worker dies is retried
(--retries) on another worker. The exit status is 1 when any run failed.

scripts/ride_study.py is the command; the tasks that dask sends are this module's run_task, which
the scheduler and workers import from the installed package.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import comfort, ride
from . import half_car_system as hs
from .fmu import ROOT, log, road_tire_description

CLI = ROOT / "target" / "release" / "ref-tire"
# The default --out: not results/ride, which the main job writes.
OUT = ROOT / "target" / "ride-study"
CLASSES = "ABCDEFGH"  # ISO 8608
# The metrics' weighting filters need a sampling rate above twice their band-limiting frequency
# f2 (100 Hz for Wk and We, reftire.comfort.weight): the communication step must be below this.
MAX_STEP = 1.0 / (2.0 * max(comfort.WK.f2, comfort.WE.f2))
COLUMNS = ["speed", "road_class", "variant", "seed", "wk_rms", "we_rms", "vdv", "crest", "peak_axle_Fz_front",
           "peak_axle_Fz_rear", "error"]
METRICS = COLUMNS[4:10]
DEFAULT_VARIANT = "default"
# Defaults (docs/ride.md).
LENGTH = 200.0  # m of road per run
SEED = 1
SPACING = 0.05  # m: the generator's default
LEAD_IN = 5.0  # m of flat road ahead of the front hub: the start at rest, then the road
# ISO 2631-1:1997 Annex C.2.3: the likely reactions to a_w [m/s^2] in public transport.
COMFORT_SCALE = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
]


@dataclass(frozen=True)
class Point:
    speed: float
    road_class: str
    variant: str
    seed: int

    @property
    def name(self) -> str:
        return f"v{self.speed:g}_{self.road_class}_{self.variant}_s{self.seed}"


# --------------------------------------------------------------------------------------------
# Roads and tire variants (prepared here, once; every error becomes the error of its runs)


def cli_binary(path: Path | None) -> Path:
    path = Path(path) if path else CLI
    if not path.exists():
        log("building the ref-tire tool (cargo build --release -p ref-tire-cli)")
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "ref-tire-cli"], cwd=ROOT, check=True)
    return path


def make_road(cli: Path, road_class: str, length: float, spacing: float, seed: int, lead_in: float,
              out_dir: Path) -> tuple[str, float]:
    """(the road as run, CSV text; the length of the generated road [m]). The generated road is
    shifted to start body.a + lead_in ahead of the CG's start and lowered by its first height,
    so that both hubs start on a flat road at height 0 (before its first point a road holds it)."""
    raw = out_dir / f"iso8608_{road_class}_{length:g}m_seed{seed}.csv"
    cmd = [str(cli), "road", "--class", road_class, "--length", repr(length), "--spacing", repr(spacing),
           "--seed", str(seed), "--out", str(raw)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise ValueError(proc.stderr.strip() or f"{' '.join(cmd)} failed ({proc.returncode})")
    data = np.loadtxt(raw, delimiter=",", skiprows=1, ndmin=2)
    x0 = hs.CAR.start("body.a") + lead_in
    lines = ["x,z"] + [f"{float(x + x0)!r},{float(z - data[0, 1])!r}" for x, z in data]
    return "\n".join(lines) + "\n", float(data[-1, 0])


def read_variant(cli: Path, path: Path) -> dict[str, tuple[str, object]]:
    """The road tire's parameters {name: (type, value)} from a tire parameter file. The file is
    read by the project's one reader (`ref-tire frequencies FILE`, ring/src/params_file.rs: every
    field, unit and range checked); its fields are the FMU's variables of the same names
    (docs/parameter-files.md). contact.phi has no meaning on a road (the patch finds its contact)
    and is not passed."""
    proc = subprocess.run([str(cli), "frequencies", str(path), "--json"], capture_output=True, text=True)
    if proc.returncode != 0:
        message = " ".join(proc.stderr.strip().removeprefix("ref-tire: error: ").split())
        try:
            measured = "base" in json.loads(Path(path).read_text())
        except (OSError, ValueError):
            measured = False
        if measured:
            message += " (a measured-frequency file: `ref-tire identify` makes a tire parameter file of it)"
        raise ValueError(message)
    doc = json.loads(Path(path).read_text())
    tire = road_tire_description()
    out: dict[str, tuple[str, object]] = {}

    def walk(prefix: str, node: dict) -> None:
        for key, value in node.items():
            name = f"{prefix}{key}"
            if key in ("format_version", "name", "notes") and not prefix:
                continue
            if isinstance(value, dict) and "value" in value:
                if name == "contact.phi":
                    continue
                unit = tire.unit(name)
                if value.get("unit") != unit:
                    raise ValueError(f"{path}: {name}: unit {value.get('unit')!r}, the FMU's is {unit!r}")
                out[name] = ("Real", float(value["value"]))
            elif isinstance(value, dict):
                walk(f"{name}.", value)
            else:
                out[name] = (tire.variable(name).type, value)

    walk("", doc)
    return out


# --------------------------------------------------------------------------------------------
# The runs


def tasks(args, cli: Path, out: Path) -> list[dict]:
    """One task per point of the grid, in grid order (speed, class, variant). A road that the
    generator refuses ends the study here, before any run (the arguments are wrong); a variant that
    cannot be read or solved becomes the error of its runs."""
    roads_dir = out / "roads"
    roads_dir.mkdir(parents=True, exist_ok=True)
    roads: dict[str, tuple[str, float]] = {}
    for c in args.classes:
        try:
            roads[c] = make_road(cli, c, args.length, args.spacing, args.seed, args.lead_in, roads_dir)
        except (ValueError, OSError) as e:
            raise SystemExit(f"ride_study: the class {c} road: {e}") from None
        (roads_dir / f"ride_{c}_{args.length:g}m_seed{args.seed}.csv").write_text(roads[c][0])
    variants: dict[str, dict | str] = {}
    if not args.variants:
        variants[DEFAULT_VARIANT] = {}
    for path in args.variants:
        name = Path(path).stem
        try:
            variants[name] = read_variant(cli, Path(path))
        except (ValueError, OSError, KeyError) as e:
            variants[name] = str(e)
    statics: dict[str, dict | str] = {}
    for name, tire in variants.items():
        if isinstance(tire, str):
            statics[name] = tire
            continue
        try:
            ring = {k: v for k, v in hs.components(tire=tire)["car"][1].items() if k in ("ring.m", "ring.r")}
            fz0 = ride.static_axle_forces(args.car_fmu, ring=ring)
            statics[name] = {a: ride.static_deflection(args.tire_fmu, fz0[a], tire) for a in hs.AXLES}
        except ride.RunError as e:
            statics[name] = f"{name}: the static deflections: {e}"
    out_tasks = []
    for v in args.speeds:
        for c in args.classes:
            for name, tire in variants.items():
                point = Point(v, c, name, args.seed)
                task = {"point": point, "name": point.name}
                if isinstance(statics[name], str):
                    task["error"] = statics[name]
                else:
                    text, length = roads[c]
                    task.update(
                        road_text=text,
                        components=hs.components(speed=v, road_file="", deflection=statics[name], tire=tire,
                                                 extrapolation=args.extrapolation),
                        car_fmu=str(args.car_fmu),
                        tire_fmu=str(args.tire_fmu),
                        step=args.step,
                        # The front hub from body.a to the road's end; the metrics from the road's start.
                        stop=(args.lead_in + length) / v,
                        t_start=args.lead_in / v,
                    )
                out_tasks.append(task)
    return out_tasks


_ROAD_FILES: dict[int, str] = {}


def road_file(text: str) -> str:
    """A file with the road's text, written once per process (tasks carry the road, so a remote
    worker needs no shared road directory)."""
    key = hash(text)
    if key not in _ROAD_FILES:
        import tempfile

        fd, path = tempfile.mkstemp(prefix="ride-road-", suffix=".csv")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        _ROAD_FILES[key] = path
    return _ROAD_FILES[key]


def run_task(task: dict) -> dict:
    """One run: {"row": the ride.csv row, "series": the time series or None, "seconds": wall time}.
    Every error of the run is caught and named in the row."""
    p: Point = task["point"]
    row = {"speed": p.speed, "road_class": p.road_class, "variant": p.variant, "seed": p.seed, "error": ""}
    t0 = time.perf_counter()
    series = None
    try:
        if "error" in task:
            raise ride.RunError(task["error"])
        comps = {k: (fmu, dict(values)) for k, (fmu, values) in task["components"].items()}
        path = road_file(task["road_text"])
        for axle in hs.AXLES:
            comps[axle][1]["road.file"] = ("String", path)
        setup = ride.RideSetup(Path(task["car_fmu"]), Path(task["tire_fmu"]), p.speed, path, task["step"], task["stop"])
        series = ride.run(setup, comps)
        row.update(ride.metrics(series, task["t_start"]))
    except Exception as e:  # a failing run is a row with its error; the study goes on
        row["error"] = f"{type(e).__name__}: {e}" if not isinstance(e, ride.RunError) else str(e)
        row["error"] = " ".join(row["error"].split())
    return {"row": row, "series": series, "seconds": time.perf_counter() - t0}


def run_serial(items: list[dict], progress) -> list[dict]:
    results = []
    for task in items:
        results.append(run_task(task))
        progress()
    return results


def run_dask(items: list[dict], client, retries: int, progress) -> list[dict]:
    """Every task on the cluster (retried `retries` times after an error that escapes run_task,
    and on another worker when its worker dies); the results in the tasks' order."""
    from dask.distributed import as_completed

    futures = [client.submit(run_task, t, key=f"ride-{i}-{t['name']}", retries=retries, pure=False)
               for i, t in enumerate(items)]
    index = {f.key: i for i, f in enumerate(futures)}
    results: list[dict | None] = [None] * len(items)
    for fut in as_completed(futures):
        i = index[fut.key]
        try:
            results[i] = fut.result()
        except Exception as e:  # the task failed on every try (e.g. its workers kept dying)
            p = items[i]["point"]
            results[i] = {"row": {"speed": p.speed, "road_class": p.road_class, "variant": p.variant,
                                  "seed": p.seed, "error": " ".join(f"{type(e).__name__}: {e}".split())},
                          "series": None, "seconds": math.nan}
        progress()
    return results  # type: ignore[return-value]


def local_cluster(workers: int):
    """A LocalCluster of `workers` single-threaded worker processes (they import this package from
    the venv, as the client does)."""
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return cluster, Client(cluster)


def connect(address: str, timeout: float = 60.0):
    """A client of the scheduler at `address` that has at least one worker."""
    from dask.distributed import Client

    try:
        client = Client(address, timeout=timeout)
    except (OSError, TimeoutError) as e:
        raise SystemExit(f"ride_study: --scheduler {address}: cannot connect ({e})") from None
    try:
        client.wait_for_workers(1, timeout=timeout)
    except TimeoutError:
        client.close()
        raise SystemExit(f"ride_study: --scheduler {address}: no worker joined in {timeout:g} s") from None
    return client


# --------------------------------------------------------------------------------------------
# Output


def cell(value) -> str:
    if isinstance(value, float):
        return repr(value)
    return str(value)


def write_table(path: Path, rows: Sequence[dict]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([cell(r.get(c, "")) for c in COLUMNS])


def write_series(path: Path, series: dict[str, np.ndarray]) -> None:
    names = ["time", *ride.SERIES]
    data = np.column_stack([series[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def plot(out: Path, results: list[dict], t_start: Callable[[float], float]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plot import finish

    ok = [r for r in results if not r["row"]["error"]]
    written = []
    classes = list(dict.fromkeys(r["row"]["road_class"] for r in results))
    variants = list(dict.fromkeys(r["row"]["variant"] for r in results))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = ["-", "--", ":", "-."]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    top = 0.0
    for ci, c in enumerate(classes):
        for vi, v in enumerate(variants):
            pts = sorted((r["row"]["speed"], r["row"]["wk_rms"]) for r in ok
                         if r["row"]["road_class"] == c and r["row"]["variant"] == v)
            if pts:
                xs, ys = zip(*pts)
                top = max(top, *ys)
                ax.plot(xs, ys, styles[vi % 4], marker="o", color=colors[ci % len(colors)], label=f"class {c}, {v}")
    for lo, hi, label in COMFORT_SCALE[:4]:
        if 0 < lo < max(top, 0.7) * 1.1:
            ax.axhline(lo, color="0.6", lw=0.6)
            ax.text(ax.get_xlim()[0] if ok else 0, lo, f" {lo} ({label} from here)", fontsize=6, va="bottom",
                    color="0.4")
    finish(fig, ax, "speed [m/s]", "a_w, Wk-weighted seat r.m.s. [m/s^2]",
           "Weighted r.m.s. seat acceleration (ISO 2631-1), lines: ISO 2631-1 Annex C comfort scale")
    path = out / "ride_wk_rms.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)

    fig, axes = plt.subplots(1, max(1, len(classes)), figsize=(4 * max(1, len(classes)), 3.8), squeeze=False)
    for ci, c in enumerate(classes):
        ax = axes[0, ci]
        for r in ok:
            row = r["row"]
            if row["road_class"] != c or row["variant"] != variants[0]:
                continue
            s = r["series"]
            m = s["time"] >= t_start(row["speed"])
            fs = 1.0 / (s["time"][1] - s["time"][0])
            f, p = ride.psd(s["seat_az"][m], fs, segment=int(round(4.0 * fs)))
            keep = (f >= 0.25) & (f <= 100)
            ax.loglog(f[keep], p[keep], label=f"{row['speed']:g} m/s")
        finish(fig, ax, "frequency [Hz]", "PSD of seat.az [(m/s^2)^2/Hz]", f"class {c}, {variants[0]}",
               legend=any(r["row"]["road_class"] == c for r in ok))
    path = out / "ride_psd.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)
    return written


# --------------------------------------------------------------------------------------------


def floats(text: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of numbers") from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise argparse.ArgumentTypeError(f"{text!r}: every speed must be finite and > 0")
    if len(set(values)) != len(values):
        raise argparse.ArgumentTypeError(f"{text!r}: a speed is given twice")
    return values


def road_classes(text: str) -> list[str]:
    """ISO 8608 classes A to H (either case; the table says them in capitals)."""
    values = [x.strip().upper() for x in text.split(",") if x.strip()]
    if not values:
        raise argparse.ArgumentTypeError("give at least one road class, e.g. A,B,C")
    bad = [x for x in values if len(x) != 1 or x not in CLASSES]
    if bad:
        raise argparse.ArgumentTypeError(f"{', '.join(bad)}: not an ISO 8608 road class (A to H)")
    if len(set(values)) != len(values):
        raise argparse.ArgumentTypeError(f"{text!r}: a class is given twice")
    return values


def number(low: float, high: float = math.inf, low_open: bool = True, kind=float, why: str = ""):
    """An argparse type: a finite number of `kind` in (low, high), or [low, high) if not low_open."""

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None
        above = value > low if low_open else value >= low
        if not (math.isfinite(value) and above and value < high):
            bounds = f"{'>' if low_open else '>='} {low:g}" + (f" and < {high:g}" if high < math.inf else "")
            raise argparse.ArgumentTypeError(f"{text}: must be {bounds}{why}")
        return value

    return parse


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="ride_study.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speeds", type=floats, default=[10.0, 20.0, 30.0], help="m/s, comma-separated [10,20,30]")
    ap.add_argument("--classes", type=road_classes, default=["A", "B", "C"], help="ISO 8608 classes A-H [A,B,C]")
    ap.add_argument("--variants", nargs="*", default=[], type=Path,
                    help="tire parameter files (docs/parameter-files.md) [the FMU's default tire]")
    ap.add_argument("--out", type=Path, default=OUT, help=f"output directory [{OUT.relative_to(ROOT)}]")
    ap.add_argument("--length", type=number(0.0), default=LENGTH, help=f"m of road per run [{LENGTH:g}]")
    ap.add_argument("--seed", type=number(0, low_open=False, kind=int), default=SEED, help=f"the roads' seed [{SEED}]")
    ap.add_argument("--spacing", type=number(0.0), default=SPACING, help=f"m between road samples [{SPACING:g}]")
    ap.add_argument("--lead-in", type=number(0.0, low_open=False), default=LEAD_IN,
                    help=f"m of flat road before the road [{LEAD_IN:g}]")
    ap.add_argument("--step", type=number(0.0, MAX_STEP, why=": the metrics' weighting filters need a sampling rate "
                                          f"above {1 / MAX_STEP:g} Hz (twice their band limit)"),
                    default=hs.STEP, help=f"communication step H [s], below {MAX_STEP:g} [{hs.STEP:g}]")
    ap.add_argument("--extrapolation", type=int, choices=(0, 1), default=hs.EXTRAPOLATION,
                    help="the car's axle.extrapolation: 1 the axle forces extrapolated and hub.az_mid to the tires "
                         f"(second order), 0 held and hub.az (first order) [{hs.EXTRAPOLATION}]")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of an existing dask scheduler, e.g. tcp://HOST:8786")
    where.add_argument("--serial", action="store_true", help="run in this process, without dask")
    ap.add_argument("--workers", type=number(1, low_open=False, kind=int), default=2,
                    help="worker processes of the local cluster [2]")
    ap.add_argument("--retries", type=number(0, low_open=False, kind=int), default=2,
                    help="dask retries of a task that fails [2]")
    ap.add_argument("--fmu-dir", type=Path, default=hs.FMU_DIR)
    ap.add_argument("--cli", type=Path, default=None, help="the ref-tire tool [target/release/ref-tire]")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def check(args) -> None:
    """What the argument types cannot check alone, before anything runs or is written: the FMUs,
    the variants' files and names, the road's length against its spacing."""
    args.car_fmu = (args.fmu_dir / hs.CAR_FMU).resolve()
    args.tire_fmu = (args.fmu_dir / hs.TIRE_FMU).resolve()
    for p in (args.car_fmu, args.tire_fmu):
        if not p.exists():
            raise SystemExit(f"ride_study: {p} is missing: build it with {hs.SYSTEM.build_hint}")
    missing = [str(p) for p in args.variants if not Path(p).is_file()]
    if missing:
        raise SystemExit(f"ride_study: --variants: no such file: {', '.join(missing)}")
    stems = [Path(p).stem for p in args.variants]
    if len(set(stems)) != len(stems):
        raise SystemExit(f"ride_study: --variants: two files have the same name (stem), which names the variant: {stems}")
    if not args.length > args.spacing:
        raise SystemExit(f"ride_study: --length {args.length:g} m must exceed --spacing {args.spacing:g} m")


def study(args, client=None) -> list[dict]:
    """Runs the study of the parsed arguments (on `client` if given, else as the arguments say),
    writes its files and returns the results in grid order. Wrong arguments, missing FMUs and a
    scheduler that cannot be reached end it (SystemExit) before any run."""
    from tqdm import tqdm

    check(args)
    cli = cli_binary(args.cli)
    own_client = None
    cluster = None
    try:
        if client is None and args.scheduler:
            client = own_client = connect(args.scheduler)
        out: Path = args.out
        out.mkdir(parents=True, exist_ok=True)
        items = tasks(args, cli, out)
        bar = tqdm(total=len(items), desc="ride study", unit="run", disable=args.quiet, file=sys.stderr)
        t0 = time.perf_counter()
        try:
            if client is None and not args.serial:
                cluster, client = local_cluster(args.workers)
                own_client = client
            if client is not None:
                results = run_dask(items, client, args.retries, bar.update)
            else:
                results = run_serial(items, bar.update)
        finally:
            bar.close()
    finally:
        if own_client is not None:
            own_client.close()
        if cluster is not None:
            cluster.close()
    wall = time.perf_counter() - t0
    runs = out / "runs"
    runs.mkdir(exist_ok=True)
    write_table(out / "ride.csv", [r["row"] for r in results])
    with open(out / "timing.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "seconds", "steps", "us_per_step"])
        for task, r in zip(items, results):
            steps = round(task["stop"] / task["step"]) if "stop" in task else 0
            us = r["seconds"] / steps * 1e6 if steps else math.nan
            w.writerow([task["name"], f"{r['seconds']:.3f}", steps, f"{us:.1f}"])
    for task, r in zip(items, results):
        if r["series"] is not None:
            write_series(runs / f"{task['name']}.csv", r["series"])
    failed = [r["row"] for r in results if r["row"]["error"]]
    log(f"ride_study: {len(results)} runs in {wall:.1f} s, {len(failed)} failed; {out / 'ride.csv'}")
    for row in failed:
        log(f"  failed: {row['speed']:g} m/s, class {row['road_class']}, {row['variant']}: {row['error']}")
    if not args.no_plots:
        for path in plot(out, results, lambda v: args.lead_in / v):
            log(f"ride_study: wrote {path}")
    return results


def main(argv=None) -> int:
    """The command: 0 when every run gave its metrics, 1 when any failed (each named in ride.csv
    with its error), 2 for arguments that argparse refuses."""
    args = parser().parse_args(argv)
    results = study(args)
    failed = sum(1 for r in results if r["row"]["error"])
    if failed:
        print(f"ride_study: {failed} of {len(results)} runs failed; their errors are in {args.out / 'ride.csv'}",
              file=sys.stderr, flush=True)
        return 1
    return 0
