#!/usr/bin/env python3
"""The longitudinal slip curve of the road-mode tire FMU through fmpy (docs/road.md, "Tread
shear"): `tread.shear` on, the spin prescribed, the hub 19 mm down (4 kN) rolling at 10 m/s on a
flat road, kappa from -1 to 1, the default tread damper; at each slip 0.4 s of 1 ms steps, the means of contact.Fx,
contact.Fz and contact.sliding over the last 0.1 s; at 31 and 61 contact points. The brush
model's slope 2 kx a^2 (a the patch's half length along the belt) is drawn at the origin.

    .venv/bin/python scripts/road_slip_curve.py [--out results/road] [--fmu target/fmu/ref_tire_road.fmu]

Writes into --out: slip_curve.csv (kappa, Fx/Fz and the sliding share per point count),
slip_curve.png and slip_curve_summary.json (the slope at zero, the peaks, the tail).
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

KAPPAS = np.concatenate([-np.logspace(0, -3, 16), [0.0], np.logspace(-3, 0, 16)])
POINTS = (31, 61)
SPEED, DEFLECTION, STEP, DURATION, TAIL = 10.0, 0.019, 1e-3, 0.4, 0.1


def curve(fmu: Path, work: Path, points: int) -> dict[str, np.ndarray]:
    """Fx/Fz, Fz, the sliding share and the loaded length at each of KAPPAS."""
    slave, vr = fmpy_slave(fmu, work, f"slip_curve_{points}")
    r = road_tire_description().start("ring.r")
    rows = []
    steps, tail = round(DURATION / STEP), round(TAIL / STEP)
    names = ["contact.Fx", "contact.Fz", "contact.sliding", "contact.length"]
    for kappa in KAPPAS:
        slave.reset()
        slave.setBoolean([vr["tread.shear"]], [True])
        slave.setInteger([vr["contact.points"]], [points])
        slave.setReal([vr["hub.z"], vr["hub.vx"], vr["omega"]], [r - DEFLECTION, SPEED, (1 + kappa) * SPEED / r])
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        sums = np.zeros(len(names))
        for k in range(steps):
            slave.setReal([vr["hub.x"]], [SPEED * STEP * k])
            slave.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
            if k >= steps - tail:
                sums += slave.getReal([vr[n] for n in names])
        fx, fz, sliding, length = sums / tail
        rows.append((kappa, fx / fz, fz, sliding, length))
    slave.terminate()
    slave.freeInstance()
    a = np.array(rows)
    return {"kappa": a[:, 0], "Fx_over_Fz": a[:, 1], "Fz_N": a[:, 2], "sliding": a[:, 3], "length_m": a[:, 4]}


def summary(c: dict[str, np.ndarray], kx: float, r: float, mu: float, mu_slide: float) -> dict:
    small = np.abs(c["kappa"]) == 1e-3
    slope = float(np.mean(c["Fx_over_Fz"][small] * c["Fz_N"][small] / c["kappa"][small]))
    a = float(r * np.arcsin(np.mean(c["length_m"][small]) / (2 * r)))
    brush = 2 * kx * a * a
    return {
        "slope_N": slope,
        "brush_2kxa2_N": brush,
        "slope_error": slope / brush - 1,
        "C_Fkappa_over_Fz": slope / float(np.mean(c["Fz_N"][small])),
        "peak_braking": float(-c["Fx_over_Fz"].min()),
        "peak_driving": float(c["Fx_over_Fz"].max()),
        "tail_at_kappa_1": [float(c["Fx_over_Fz"][0]), float(c["Fx_over_Fz"][-1])],
        "mu": mu,
        "mu_slide": mu_slide,
    }


def plot(runs: dict[int, dict[str, np.ndarray]], summaries: dict[int, dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax_s) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for points, c in runs.items():
        ax.plot(c["kappa"], c["Fx_over_Fz"], marker=".", label=f"{points} points")
        ax_s.plot(c["kappa"], c["sliding"], marker=".", label=f"{points} points")
    s = summaries[POINTS[0]]
    k = np.linspace(-1e-2, 1e-2, 3)  # the linear part of the symlog axis
    ax.plot(k, k * s["brush_2kxa2_N"] / np.mean(runs[POINTS[0]]["Fz_N"]), "k--", lw=0.8, label="brush slope 2 kx a^2")
    for level, style in ((s["mu"], ":"), (s["mu_slide"], "-.")):
        for sign in (-1, 1):
            ax.axhline(sign * level, color="0.5", lw=0.7, ls=style)
    ax.set_xscale("symlog", linthresh=1e-2)
    ax.set_ylabel("contact.Fx / contact.Fz")
    ax.set_title(f"Slip curve, spin prescribed, {SPEED:.0f} m/s, 4 kN (mu {s['mu']}, mu_slide {s['mu_slide']})", fontsize=9)
    ax_s.set_ylabel("contact.sliding")
    ax_s.set_xlabel("slip.kappa (ISO 8855)")
    for a in (ax, ax_s):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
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
    md = road_tire_description()
    kx, r = md.start("tread.kx"), md.start("ring.r")
    mu, mu_slide = md.start("tread.mu"), md.start("tread.mu_slide")
    log(f"slip curve: {len(KAPPAS)} slips at {' and '.join(map(str, POINTS))} points through {args.fmu.name}")
    with tempfile.TemporaryDirectory() as work:
        runs = {points: curve(args.fmu, Path(work), points) for points in POINTS}
    summaries = {points: summary(c, kx, r, mu, mu_slide) for points, c in runs.items()}
    columns = {"kappa": runs[POINTS[0]]["kappa"]}
    for points, c in runs.items():
        columns[f"Fx_over_Fz_{points}"] = c["Fx_over_Fz"]
        columns[f"sliding_{points}"] = c["sliding"]
    write_csv(args.out / "slip_curve.csv", columns)
    plot(runs, summaries, args.out / "slip_curve.png")
    (args.out / "slip_curve_summary.json").write_text(json.dumps(summaries, indent=1))
    for points, s in summaries.items():
        log(f"  {points} points: C_Fkappa {s['slope_N']:.0f} N ({s['C_Fkappa_over_Fz']:.1f} Fz) against 2 kx a^2 = "
            f"{s['brush_2kxa2_N']:.0f} N ({100 * s['slope_error']:+.2f} %); peaks {s['peak_braking']:.3f} braking, "
            f"{s['peak_driving']:.3f} driving; at kappa -1, 1: {s['tail_at_kappa_1']}")
    log(f"  written: {args.out}/slip_curve.csv, slip_curve.png, slip_curve_summary.json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
