#!/usr/bin/env python3
"""Enveloping: the road-mode tire FMU rolled quasi-statically at 1 m/s over the plank of
roads/plank_bevelled.rdf (10 mm high, 20 mm long, 1 m ahead, its edges bevelled at 45 degrees over
BEVEL_EDGE_LENGTH = 5 mm), over the sharp-edged plank of roads/plank.rdf and over a 50 mm step,
its hub held 16.5 mm below the unloaded radius (about the quarter car's static wheel load), beside
the point-contact quarter car (systems/quarter-car in libcosim, H = 1e-4 s) over the sharp plank
and the step at the same speed. The planks are rolled at the default 31 contact points and at 121;
the tire meets sharp edges with its default tread.edge_radius of 5 mm (docs/road.md, "Sharp edges").

    .venv/bin/python scripts/enveloping_run.py [--out results/road]

Writes into --out: enveloping.csv (travel, axle.Fz and axle.Fx of the road tire and axle.Fx
low-passed, axle.Fz of the point-contact quarter car, for each obstacle), enveloping_plank.png,
enveloping_plank_sharp.png, enveloping_step.png and enveloping_summary.json, and prints where
each force starts to rise and the mean axle.Fx while the wheel climbs and comes down
(docs/road.md, "Enveloping").
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_system as cs  # noqa: E402
from reftire.fmu import fmpy_slave, log, read_csv, road_tire_description, write_csv  # noqa: E402

ROOT = cs.ROOT
RUNNER = ROOT / "scripts" / "cosim_system_run.py"
SPEED = 1.0  # m/s: quasi-static
DEFLECTION = 0.0165  # m: the road tire's hub below its unloaded radius, about 3.3 kN
START, X0, X1 = 1.0, 0.5, 1.5  # m: the obstacle's leading edge, the travel shown
H_TIRE = 1e-3  # s: the road tire's communication step (1 mm of travel)
OBSTACLES = {
    # name: (road file of the road tire, quarter-car road profile: height, length, or None for a
    # bevelled plank, which the quarter car's profile has not)
    "plank": (ROOT / "roads" / "plank_bevelled.rdf", None),
    "plank_sharp": (ROOT / "roads" / "plank.rdf", (0.010, 0.020)),
    "step": (None, (0.050, 100.0)),  # a plank longer than the run: a step with a sharp edge
}
PLANK_CENTRE = START + 0.010  # m
# m: the plank ahead of the hub within the tread's reach (0.123 m plus half the plank): climbing
WINDOW = 0.14
POINTS = (31, 121)  # contact.points of the plank runs: the default and a resolved patch
AVERAGE = 25  # samples (25 ms, 25 mm): one pass of the moving average of low_pass

STEP_RDF = """[MDI_HEADER]
FILE_TYPE = 'rdf'
FILE_VERSION = 5.00
[UNITS]
LENGTH = 'meter'
[MODEL]
ROAD_TYPE = 'plank'
[PARAMETERS]
HEIGHT = 0.05
START = 1.0
LENGTH = 100.0
BEVEL_EDGE_LENGTH = 0.0
"""


def low_pass(v: np.ndarray) -> np.ndarray:
    """Two passes of a centred moving average over AVERAGE samples (shorter at the ends): a
    triangular window of 49 ms at 1 mm per 1 ms sample, zero at 40 and 80 Hz (the ring's fore-aft
    mode) and 0.007 at the 88 Hz at which the 31 default points, 11.4 mm apart, pass the plank
    (as road-tire/tests/enveloping.rs)."""
    box = np.ones(AVERAGE)
    for _ in range(2):
        v = np.convolve(v, box, "same") / np.convolve(np.ones_like(v), box, "same")
    return v


def fore_aft(x: np.ndarray, fx: np.ndarray) -> dict[str, float]:
    """The mean axle.Fx while the plank is ahead of the hub (climbing) and behind it (coming
    down), and the low-passed force's extremes and the share of the 0.1 m on either side of the
    plank over which it pushes back (ahead) and forward (behind)."""
    lp = low_pass(fx)
    climb = (x > PLANK_CENTRE - WINDOW) & (x <= PLANK_CENTRE)
    descent = (x > PLANK_CENTRE) & (x <= PLANK_CENTRE + WINDOW)
    near_climb = (x > PLANK_CENTRE - 0.1) & (x <= PLANK_CENTRE)
    near_descent = (x > PLANK_CENTRE) & (x <= PLANK_CENTRE + 0.1)
    return {
        "fx_climb_mean_N": float(fx[climb].mean()),
        "fx_descent_mean_N": float(fx[descent].mean()),
        "fx_lp_min_N": float(lp.min()),
        "fx_lp_min_at_m": float(x[np.argmin(lp)]),
        "fx_lp_max_N": float(lp.max()),
        "fx_lp_max_at_m": float(x[np.argmax(lp)]),
        "fx_lp_back_share_climbing": float((lp[near_climb] < 0).mean()),
        "fx_lp_forward_share_coming_down": float((lp[near_descent] > 0).mean()),
    }


def road_tire_roll(fmu: Path, road_file: Path, work: Path, points: int | None = None) -> dict[str, np.ndarray]:
    """The road tire FMU through fmpy, hub held at its height, rolling from X0 to X1, at
    `points` contact points (None: the default)."""
    slave, vr = fmpy_slave(fmu, work, "road_tire")
    r = road_tire_description().start("ring.r")
    hub = ["hub.x", "hub.z", "hub.vx"]
    slave.setString([vr["road.file"]], [str(road_file)])
    if points is not None:
        slave.setInteger([vr["contact.points"]], [points])
    slave.setReal([vr["omega"]], [SPEED / r])
    slave.setReal([vr[n] for n in hub], [X0, r - DEFLECTION, SPEED])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    outputs = ["axle.Fz", "axle.Fx", "contact.Fz", "contact.length"]
    steps = int(round((X1 - X0) / (SPEED * H_TIRE)))
    rows = []
    for k in range(steps):
        t = k * H_TIRE
        slave.setReal([vr["hub.x"]], [X0 + SPEED * t])
        slave.doStep(t, H_TIRE)
        rows.append([X0 + SPEED * (t + H_TIRE), *slave.getReal([vr[n] for n in outputs])])
    slave.terminate()
    slave.freeInstance()
    a = np.array(rows)
    return {"x": a[:, 0], **{n: a[:, i + 1] for i, n in enumerate(outputs)}}


def quarter_car_roll(fmu_dir: Path, height: float, length: float, work: Path, name: str) -> dict[str, np.ndarray]:
    """The point-contact quarter car (tire FMU + quarter-car FMU) in libcosim over the obstacle."""
    _, osp_dir = cs.pack(fmu_dir, ssp=work / f"{name}.ssp", osp_dir=work / f"osp_{name}")
    omega = SPEED / cs.TIRE_RING_R
    sets = ["qc.road.profile=4", f"qc.road.height={height!r}", f"qc.road.length={length!r}",
            f"qc.road.start={START!r}", f"qc.omega={omega!r}", f"tire.omega={omega!r}"]
    out = work / f"qc_{name}.csv"
    cmd = [sys.executable, str(RUNNER), "libcosim-osp", str(osp_dir), str(out), "--stop", repr(X1 / SPEED)]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"enveloping_run: libcosim failed:\n{proc.stdout}{proc.stderr}")
    res = read_csv(out)
    keep = res["qc.road.x"] >= X0
    return {"x": res["qc.road.x"][keep], "axle.Fz": res["tire.axle.Fz"][keep]}


def onset(x: np.ndarray, fz: np.ndarray, share: float = 0.02) -> float:
    """The first travel at which the force has risen by `share` of its largest rise."""
    rise = fz - fz[0]
    return float(x[np.argmax(rise > share * rise.max())])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "road")
    ap.add_argument("--fmu-dir", type=Path, default=cs.FMU_DIR)
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    summary: dict = {"speed_m_s": SPEED, "hub_deflection_m": DEFLECTION, "obstacle_start_m": START}
    columns: dict[str, np.ndarray] = {}
    with tempfile.TemporaryDirectory(prefix="enveloping_") as tmp:
        work = Path(tmp)
        for name, (road_file, qc_plank) in OBSTACLES.items():
            if road_file is None:
                road_file = work / "step_50mm.rdf"
                road_file.write_text(STEP_RDF)
            plank = name.startswith("plank")
            runs = {p: road_tire_roll(args.fmu_dir / "ref_tire_road.fmu", road_file, work / f"{name}_{p}", p)
                    for p in (POINTS if plank else (None,))}
            tire = runs[POINTS[0] if plank else None]
            columns[f"{name}.x"] = tire["x"]
            columns[f"{name}.road_tire.axle.Fz"] = tire["axle.Fz"]
            columns[f"{name}.road_tire.axle.Fx"] = tire["axle.Fx"]
            s = {
                "road_tire_onset_m": onset(tire["x"], tire["axle.Fz"]),
                "road_tire_peak_rise_N": float(tire["axle.Fz"].max() - tire["axle.Fz"][0]),
                "road_tire_fx_min_N": float(tire["axle.Fx"].min()),
                "road_tire_fx_max_N": float(tire["axle.Fx"].max()),
                "half_patch_m": float(0.5 * tire["contact.length"][0]),
            }
            qc_fz = None
            if qc_plank is not None:
                qc = quarter_car_roll(args.fmu_dir, *qc_plank, work, name)
                qc_fz = np.interp(tire["x"], qc["x"], qc["axle.Fz"])
                columns[f"{name}.point_contact_quarter_car.axle.Fz"] = qc_fz
                s["point_contact_onset_m"] = onset(tire["x"], qc_fz)
                s["point_contact_peak_rise_N"] = float(qc_fz.max() - qc_fz[0])
            if plank:
                for p, run in runs.items():
                    columns[f"{name}.road_tire_{p}_points.axle.Fx_low_passed"] = low_pass(run["axle.Fx"])
                    s[f"points_{p}"] = fore_aft(run["x"], run["axle.Fx"])
                    s[f"points_{p}"]["peak_rise_N"] = float(run["axle.Fz"].max() - run["axle.Fz"][0])
            summary[name] = s
            msg = (f"== {name}: road tire rises at x = {s['road_tire_onset_m']:.3f} m "
                   f"(half patch {s['half_patch_m']:.3f} m), by {s['road_tire_peak_rise_N']:.0f} N")
            if qc_fz is not None:
                msg += (f"; point contact at {s['point_contact_onset_m']:.3f} m, "
                        f"by {s['point_contact_peak_rise_N']:.0f} N")
            log(msg)
            for p in runs if plank else ():
                f = s[f"points_{p}"]
                log(f"   {p} points: mean axle.Fx {f['fx_climb_mean_N']:+.1f} N climbing, "
                    f"{f['fx_descent_mean_N']:+.1f} N coming down; low-passed {f['fx_lp_min_N']:+.1f} N "
                    f"at x = {f['fx_lp_min_at_m']:.3f} m, {f['fx_lp_max_N']:+.1f} N at {f['fx_lp_max_at_m']:.3f} m")

            if plank:
                fig, (ax_z, ax_raw, ax_x) = plt.subplots(3, 1, figsize=(7, 7.6), sharex=True)
            else:
                fig, (ax_z, ax_x) = plt.subplots(2, 1, figsize=(7, 5.6), sharex=True)
            label = "road-mode tire, hub held" + (f", {POINTS[0]} points" if plank else "")
            ax_z.plot(tire["x"], tire["axle.Fz"], label=label)
            if plank:
                ax_z.plot(runs[POINTS[1]]["x"], runs[POINTS[1]]["axle.Fz"], lw=1, label=f"{POINTS[1]} points")
            if qc_fz is not None:
                ax_z.plot(tire["x"], qc_fz, "--", lw=1, label="point-contact quarter car (libcosim, H = 1e-4 s)")
            ax_z.axvline(START, color="k", lw=0.6, ls=":")
            ax_z.set_ylabel("axle.Fz [N]")
            ax_z.legend(fontsize=7)
            ax_z.grid(alpha=0.3)
            if plank:
                for p, run in runs.items():
                    ax_raw.plot(run["x"], run["axle.Fx"], lw=0.6, label=f"{p} points")
                    ax_x.plot(run["x"], low_pass(run["axle.Fx"]), lw=1.2, label=f"{p} points")
                ax_raw.set_ylabel("axle.Fx [N]")
                ax_raw.legend(fontsize=7)
                ax_raw.grid(alpha=0.3)
                ax_raw.axvline(START, color="k", lw=0.6, ls=":")
                ax_x.axhline(0.0, color="k", lw=0.5)
                ax_x.axvline(PLANK_CENTRE, color="0.5", lw=0.6)
                ax_x.legend(fontsize=7, title=f"low-passed: 2 passes of a {AVERAGE} ms moving average",
                            title_fontsize=7)
            else:
                ax_x.plot(tire["x"], tire["axle.Fx"], label="road-mode tire, hub held")
            ax_x.axvline(START, color="k", lw=0.6, ls=":")
            ax_x.set_ylabel("axle.Fx low-passed [N]" if plank else "axle.Fx [N]")
            ax_x.set_xlabel("hub travel x [m] (obstacle's leading edge at the dotted line)")
            ax_x.grid(alpha=0.3)
            what = {"plank": "plank 10 mm x 20 mm, 5 mm bevels", "plank_sharp": "plank 10 mm x 20 mm, sharp edges (met with the 5 mm tread.edge_radius)",
                    "step": "50 mm step"}[name]
            ax_z.set_title(f"Enveloping a {what} at 1 m/s", fontsize=9)
            fig.tight_layout()
            fig.savefig(args.out / f"enveloping_{name}.png", dpi=120)
            plt.close(fig)
    write_csv(args.out / "enveloping.csv", columns)
    (args.out / "enveloping_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    log(f"  written: {args.out}/enveloping.csv, enveloping_plank.png, enveloping_plank_sharp.png, enveloping_step.png, "
        "enveloping_summary.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
