#!/usr/bin/env python3
"""The road-mode cleat run: the road-mode tire FMU (ref_tire_road, road.file = cleat.csv: the
default cleat, a (1 - cos) bump 10 mm high and 0.3 m long, 1 m ahead) on the quarter-car FMU in
road mode, at 60 rad/s (17.1 m/s), in libcosim from systems/quarter-car-road at H = 1e-3 s;
beside it the point-contact system (systems/quarter-car: the tire FMU on the quarter car's point
contact) over the same cleat at its H = 1e-4 s. 0.256 s each.

    .venv/bin/python scripts/road_cleat_run.py [--out results/road] [--reference target/release/examples/road_cosim_reference]

Writes into --out: road_cleat.csv and point_cleat.csv (every recorded value of both FMUs at every
communication point, from scripts/cosim_system_run.py), road_cleat_forces.png (axle.Fz of both
systems and the road-mode monolithic reference; the road-mode tire's contact.Fz),
road_cleat_motion.png (hub and body heights from their static ones), and road_cleat_summary.json (peaks; the road-mode
run's error against its monolithic reference, relative to the swing of axle.Fz). The reference is
examples/road_cosim_reference.rs (built with cargo if missing; --reference none skips it).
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
from reftire.fmu import log, monolithic_reference, peak, read_csv  # noqa: E402
from reftire.plot import finish  # noqa: E402

ROOT = cs.ROOT
RUNNER = ROOT / "scripts" / "cosim_system_run.py"


def run_system(system: cs.System, fmu_dir: Path, work: Path, out: Path) -> dict[str, np.ndarray]:
    _, osp_dir = system.pack(fmu_dir, ssp=work / f"{system.name}.ssp", osp_dir=work / system.name)
    # libcosim in a subprocess: it aborts the process on an fmi2Error in initialization.
    cmd = [sys.executable, str(RUNNER), "libcosim-osp", str(osp_dir), str(out), "--system", system.name]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"road_cleat_run: libcosim failed on {system.name}:\n{proc.stdout}{proc.stderr}")
    return read_csv(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "road")
    ap.add_argument("--fmu-dir", type=Path, default=cs.FMU_DIR)
    ap.add_argument("--reference", default=None, help="the road_cosim_reference binary, or none")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    with tempfile.TemporaryDirectory(prefix="road_cleat_run_") as tmp:
        work = Path(tmp)
        road = run_system(cs.ROAD_MODE, args.fmu_dir, work, args.out / "road_cleat.csv")
        point = run_system(cs.POINT_CONTACT, args.fmu_dir, work, args.out / "point_cleat.csv")
        ref = monolithic_reference("road_cosim_reference", args.reference, work, [
            "--road", str(cs.ROADS_DIR / cs.ROAD_FILE), "--stop", repr(cs.ROAD_MODE.stop),
            "--step", repr(cs.ROAD_MODE.step), "--deflection", repr(cs.TIRE_STATIC_DEFLECTION)])
    t, tp = road["time"], point["time"]

    summary: dict = {
        "road_mode": {"system": "systems/quarter-car-road", "engine": "libcosim (OspSystemStructure.xml)",
                      "step_s": cs.ROAD_MODE.step, "stop_s": cs.ROAD_MODE.stop,
                      "axle_extrapolation": cs.ROAD_MODE.components["qc"][1].get("axle.extrapolation", ("", 0))[1],
                      "axle.Fz": peak(t, road["tire.axle.Fz"]), "contact.Fz": peak(t, road["tire.contact.Fz"]),
                      "hub.z": peak(t, road["qc.hub.z"])},
        "point_contact": {"system": "systems/quarter-car", "engine": "libcosim (OspSystemStructure.xml)",
                          "step_s": cs.POINT_CONTACT.step, "stop_s": cs.POINT_CONTACT.stop,
                          "axle.Fz": peak(tp, point["tire.axle.Fz"]), "contact.Fz": peak(tp, point["qc.contact.Fz"]),
                          "hub.z": peak(tp, point["qc.hub.z"])},
    }
    log(f"== road-mode cleat run: libcosim, H = {cs.ROAD_MODE.step} s, {len(t)} steps; point contact at "
        f"H = {cs.POINT_CONTACT.step} s, {len(tp)} steps")
    for key, label in [("road_mode", "road mode    "), ("point_contact", "point contact")]:
        a = summary[key]["axle.Fz"]
        log(f"  {label} axle.Fz peak {a['max']:8.1f} N at t = {a['t_max']:.4f} s, minimum {a['min']:7.1f} N at "
            f"{a['t_min']:.4f} s (static {a['static']:.2f} N)")
    if ref is not None:
        assert len(ref["time"]) == len(t) and np.max(np.abs(ref["time"] - t)) < 1e-12
        swing = float(np.ptp(ref["axle.Fz"]))
        err = float(np.max(np.abs(road["tire.axle.Fz"] - ref["axle.Fz"])))
        summary["road_mode"]["reference"] = {"axle.Fz": peak(t, ref["axle.Fz"]), "swing_N": swing,
                                             "max_abs_error_N": err, "error_of_swing": err / swing}
        log(f"  road mode against its monolithic reference: largest axle.Fz error {err:.2f} N = "
            f"{100 * err / swing:.2f} % of the swing {swing:.1f} N")

    fig, axes = plt.subplots(2, 1, figsize=(7, 5.6), sharex=True)
    ax = axes[0]
    ax.plot(t * 1e3, road["tire.axle.Fz"], label=f"road-mode tire, libcosim, H = {cs.ROAD_MODE.step:g} s")
    if ref is not None:
        ax.plot(t * 1e3, ref["axle.Fz"], "--", lw=1, label="road mode, monolithic reference")
    ax.plot(tp * 1e3, point["tire.axle.Fz"], lw=1, label=f"point contact, libcosim, H = {cs.POINT_CONTACT.step:g} s")
    ax.set_ylabel("axle.Fz [N]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Quarter car over the 10 mm cleat at 17.1 m/s: road-mode tire and point contact", fontsize=9)
    ax = axes[1]
    ax.plot(t * 1e3, road["tire.contact.Fz"], label="road-mode tire: road force contact.Fz")
    ax.plot(tp * 1e3, point["qc.contact.Fz"], lw=1, label="point contact: contact.Fz")
    ax.set_ylabel("contact.Fz [N]")
    ax.set_xlabel("t [ms]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out / "road_cleat_forces.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.4))
    for res, tt, label, lw in [(road, t, "road mode", 1.5), (point, tp, "point contact", 1.0)]:
        for name in ["hub.z", "body.z"]:
            x = res[f"qc.{name}"]
            ax.plot(tt * 1e3, (x - x[0]) * 1e3, lw=lw, label=f"{name} - static, {label}")
    finish(fig, ax, "t [ms]", "[mm]", "Hub and body over the cleat, from their static heights")
    fig.savefig(args.out / "road_cleat_motion.png", dpi=120)
    plt.close(fig)

    (args.out / "road_cleat_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    names = ["road_cleat.csv", "point_cleat.csv", "road_cleat_forces.png", "road_cleat_motion.png",
             "road_cleat_summary.json"]
    log(f"  written: {', '.join(str(args.out / n) for n in names)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
