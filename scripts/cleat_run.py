#!/usr/bin/env python3
"""The cleat run: the tire FMU on the quarter-car FMU over the default cleat (road.profile = 2, a
(1 - cos) bump 10 mm high and 0.3 m long, 1 m ahead, at 60 rad/s = 17.1 m/s), in libcosim from
systems/quarter-car/OspSystemStructure.xml, communication step H = 1e-4 s, 0.256 s.

    .venv/bin/python scripts/cleat_run.py [--out results/cosim] [--reference target/release/examples/cosim_reference]

Writes into --out: cleat.csv (every value of both FMUs at every communication point, from
scripts/cosim_system_run.py), cleat_forces.png (the vertical hub force = the tire's axle.Fz, and
the contact force), cleat_deflection.png (the tire's contact.w and the contact penetration) and
cleat_summary.json (the peak forces), and prints the peaks. With the reference example
(examples/cosim_reference.rs; built with cargo if missing, skipped with --reference none) it also
plots the monolithic reference and prints how far libcosim is from it.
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
# (name in the libcosim CSV, name in the reference CSV, label)
PEAKS = [("tire.axle.Fz", "axle.Fz", "vertical hub force axle.Fz [N]"), ("qc.contact.Fz", "contact.Fz", "contact force contact.Fz [N]")]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "cosim")
    ap.add_argument("--fmu-dir", type=Path, default=cs.FMU_DIR)
    ap.add_argument("--reference", default=None, help="the cosim_reference binary, or none")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    with tempfile.TemporaryDirectory(prefix="cleat_run_") as tmp:
        work = Path(tmp)
        _, osp_dir = cs.pack(args.fmu_dir, ssp=work / "quarter_car.ssp", osp_dir=work / "osp")
        csv_path = args.out / "cleat.csv"
        # libcosim in a subprocess: it aborts the process on an fmi2Error in initialization.
        proc = subprocess.run([sys.executable, str(RUNNER), "libcosim-osp", str(osp_dir), str(csv_path)],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise SystemExit(f"cleat_run: libcosim failed:\n{proc.stdout}{proc.stderr}")
        ref = monolithic_reference("cosim_reference", args.reference, work,
                                   ["--road", "cleat", "--stop", repr(cs.STOP), "--step", repr(cs.STEP)])
    res = read_csv(csv_path)
    t = res["time"]
    if ref is not None:
        ref = {k: v[1:] for k, v in ref.items()}  # from t = H, as libcosim's rows
        assert np.max(np.abs(ref["time"] - t)) < 1e-12

    summary: dict = {"step_s": cs.STEP, "stop_s": cs.STOP, "engine": "libcosim (OspSystemStructure.xml)", "peaks": {}}
    log(f"== cleat run: libcosim, H = {cs.STEP} s, {len(t)} steps; road.x of the cleat "
        f"{cs.COMPONENTS['qc'][1]['road.start'][1]} m (t = {1.0 / (cs.OMEGA * cs.TIRE_RING_R):.4f} s)")
    for col, rcol, label in PEAKS:
        p = peak(t, res[col])
        line = f"  {col:14s} peak {p['max']:8.1f} N at t = {p['t_max']:.4f} s, minimum {p['min']:7.1f} N at {p['t_min']:.4f} s (static {p['static']:.2f} N)"
        if ref is not None:
            rp = peak(t, ref[rcol])
            p["reference"] = rp
            p["max_abs_diff_vs_reference"] = float(np.max(np.abs(res[col] - ref[rcol])))
            line += f"; monolithic reference {rp['max']:.1f} / {rp['min']:.1f} N, largest difference {p['max_abs_diff_vs_reference']:.1f} N"
        summary["peaks"][col] = p
        log(line)
    defl = peak(t, -res["tire.contact.w"])
    summary["peaks"]["tire.contact.w"] = {"max_deflection_m": defl["max"], "t": defl["t_max"], "static_m": defl["static"]}
    log(f"  tire deflection -contact.w peak {defl['max'] * 1e3:.3f} mm at t = {defl['t_max']:.4f} s (static {defl['static'] * 1e3:.3f} mm); "
        f"penetration peak {res['qc.contact.penetration'].max() * 1e3:.3f} mm")

    fig, axes = plt.subplots(2, 1, figsize=(7, 5.6), sharex=True)
    for ax, (col, rcol, label) in zip(axes, PEAKS):
        ax.plot(t * 1e3, res[col], label=f"libcosim, H = {cs.STEP:g} s")
        if ref is not None:
            ax.plot(t * 1e3, ref[rcol], "--", lw=1, label="monolithic reference")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_title("Tire FMU on the quarter-car FMU over a 10 mm cleat at 17.1 m/s", fontsize=9)
    axes[1].set_xlabel("t [ms]")
    fig.tight_layout()
    fig.savefig(args.out / "cleat_forces.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.4))
    ax.plot(t * 1e3, -res["tire.contact.w"] * 1e3, label="tire deflection -contact.w")
    ax.plot(t * 1e3, res["qc.contact.penetration"] * 1e3, label="contact penetration")
    ax.plot(t * 1e3, res["qc.road.z"] * 1e3, ":", label="road height under the contact point")
    if ref is not None:
        ax.plot(t * 1e3, -ref["contact.w"] * 1e3, "--", lw=1, label="-contact.w, monolithic reference")
    finish(fig, ax, "t [ms]", "[mm]", "Deflection at the contact point over the cleat")
    fig.savefig(args.out / "cleat_deflection.png", dpi=120)
    plt.close(fig)

    (args.out / "cleat_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    log(f"  written: {', '.join(str(args.out / n) for n in ['cleat.csv', 'cleat_forces.png', 'cleat_deflection.png', 'cleat_summary.json'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
