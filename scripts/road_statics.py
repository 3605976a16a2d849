#!/usr/bin/env python3
"""Flat-road statics of the road-mode tire FMU through fmpy (docs/road.md, "Statics"): the hub
held at deflections of 1 to 50 mm below the unloaded radius, the ring settled on the road by the
FMU's equilibrium start (init.equilibrium), the road force, the axle force and the loaded length
of the patch read after initialization, at the default 31 contact points and at 121 (the tangent
stiffness steps where a point enters the patch; more points make the steps smaller).

    .venv/bin/python scripts/road_statics.py [--out results/road] [--fmu target/fmu/ref_tire_road.fmu]

Writes into --out: road_statics.csv (deflection, contact.Fz, axle.Fz, contact.length, the tangent
stiffness), road_statics.png (force against deflection, stiffness and contact length against the
load, up to 10 kN and beyond) and road_statics_summary.json (the deflection, stiffness and length
at 4 kN and 10 kN).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from reftire.fmu import fmpy_slave, log, road_tire_description, write_csv  # noqa: E402

DEFLECTIONS = np.arange(1, 51) * 1e-3  # m: every millimetre from 1 to 50 mm
LOADS = (4000.0, 10000.0)  # N: the loads the summary reports
POINTS = (31, 121)  # contact.points: the default, and a finer patch


def settled(fmu: Path, work: Path, points: int) -> dict[str, np.ndarray]:
    """The settled outputs at each of DEFLECTIONS with `points` contact points, one instance of
    the FMU reset between them."""
    slave, vr = fmpy_slave(fmu, work, "road_statics")
    r = road_tire_description().start("ring.r")
    outputs = ["contact.Fz", "axle.Fz", "contact.length", "contact.penetration", "contact.Fx", "contact.x"]
    rows = []
    for d in DEFLECTIONS:
        slave.reset()
        slave.setInteger([vr["contact.points"]], [points])
        slave.setReal([vr["hub.z"]], [r - d])
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        rows.append(slave.getReal([vr[n] for n in outputs]))
    slave.terminate()
    slave.freeInstance()
    a = np.array(rows)
    s = {"deflection_m": DEFLECTIONS, **{n: a[:, i] for i, n in enumerate(outputs)}}
    # Central differences at 1 mm (one-sided at the ends).
    s["stiffness_N_per_m"] = np.gradient(s["contact.Fz"], s["deflection_m"])
    return s


def at_load(s: dict[str, np.ndarray], load: float) -> dict[str, float]:
    """Deflection, tangent stiffness and contact length at `load`, linear between the samples."""
    fz = s["contact.Fz"]
    return {
        "load_N": load,
        "deflection_mm": float(1e3 * np.interp(load, fz, s["deflection_m"])),
        "stiffness_kN_per_m": float(1e-3 * np.interp(load, fz, s["stiffness_N_per_m"])),
        "secant_stiffness_kN_per_m": float(1e-3 * load / np.interp(load, fz, s["deflection_m"])),
        "contact_length_m": float(np.interp(load, fz, s["contact.length"])),
    }


def plot(runs: dict[int, dict[str, np.ndarray]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = runs[POINTS[0]]
    fz_kn = 1e-3 * s["contact.Fz"]
    fig, (ax_f, ax_k, ax_l) = plt.subplots(3, 1, figsize=(7, 9))
    ax_f.plot(1e3 * s["deflection_m"], fz_kn, label="contact.Fz (road force)")
    ax_f.plot(1e3 * s["deflection_m"], 1e-3 * s["axle.Fz"], ls="--", label="axle.Fz (less the ring's weight)")
    ax_f.set_xlabel("deflection: hub below the unloaded radius [mm]")
    ax_f.set_ylabel("force [kN]")
    ax_f.set_title("Road-mode tire on a flat road, hub held, ring settled (195/70R14 of the paper)", fontsize=9)
    for points, run in runs.items():
        ax_k.plot(1e-3 * run["contact.Fz"], 1e-3 * run["stiffness_N_per_m"], lw=1.5 if points == POINTS[0] else 1,
                  label=f"tangent dFz/d(deflection), {points} points")
    ax_k.plot(fz_kn, 1e-3 * s["contact.Fz"] / s["deflection_m"], ls="--", label="secant Fz/deflection")
    ax_k.set_ylabel("vertical stiffness [kN/m]")
    ax_k.set_xlabel("load contact.Fz [kN]")
    for points, run in runs.items():
        ax_l.plot(1e-3 * run["contact.Fz"], 1e3 * run["contact.length"], label=f"{points} points")
    ax_l.set_ylabel("contact.length [mm]")
    ax_l.set_xlabel("load contact.Fz [kN]")
    for ax in (ax_f, ax_k, ax_l):
        ax.grid(alpha=0.3)
        if ax is not ax_f:
            ax.axvline(10.0, color="k", lw=0.6, ls=":")
    ax_f.axhline(10.0, color="k", lw=0.6, ls=":")
    ax_f.legend(fontsize=8)
    ax_k.legend(fontsize=8)
    ax_l.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "road")
    ap.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu" / "ref_tire_road.fmu")
    args = ap.parse_args(argv)
    if not args.fmu.exists():
        raise SystemExit(f"{args.fmu} is missing: cargo run --release -p fmu-build -- --model ref-tire-road")
    args.out.mkdir(parents=True, exist_ok=True)
    log(f"road statics: {len(DEFLECTIONS)} settled deflections from 1 to 50 mm through {args.fmu.name}, "
        f"at {' and '.join(map(str, POINTS))} points")
    with tempfile.TemporaryDirectory() as work:
        runs = {points: settled(args.fmu, Path(work), points) for points in POINTS}
    s = runs[POINTS[0]]
    write_csv(args.out / "road_statics.csv",
              {**s, **{f"{n}_{POINTS[1]}_points": runs[POINTS[1]][n] for n in ("contact.Fz", "contact.length")}})
    plot(runs, args.out / "road_statics.png")
    summary = {"loads": [at_load(s, load) for load in LOADS],
               "contact_Fz_at_mm": {f"{1e3 * d:.0f}": float(f) for d, f in zip(s["deflection_m"], s["contact.Fz"])},
               "largest_axle_gap_N": float(np.max(np.abs(s["contact.Fz"] - s["axle.Fz"])))}
    (args.out / "road_statics_summary.json").write_text(json.dumps(summary, indent=1))
    for p in summary["loads"]:
        log(f"  {p['load_N'] / 1e3:.0f} kN: {p['deflection_mm']:.1f} mm, stiffness {p['stiffness_kN_per_m']:.0f} kN/m "
            f"(secant {p['secant_stiffness_kN_per_m']:.0f}), contact length {p['contact_length_m']:.3f} m")
    log(f"  written: {args.out}/road_statics.csv, road_statics.png, road_statics_summary.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
