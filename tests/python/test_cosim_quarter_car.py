"""The tire FMU on the quarter-car FMU as a system (systems/quarter-car): the system files, libcosim
from the OSP and the SSP file, fmpy's simulate_ssp, and the cleat example, against the Rust side's
in-process co-simulation master and monolithic reference (examples/cosim_reference.rs, which
includes tests/cosim_support). docs/cosimulation.md ("Running the system") quotes the figures.

libcosim's fixed-step algorithm steps every simulator, then copies outputs to inputs: a Jacobi
exchange. Its result must therefore be the in-process master's with `Exchange::Jacobi` (to
rounding) and be off the monolithic reference by the Jacobi scheme's first-order error.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import cosim_system as cs
from conftest import ROOT
from reftire.fmu import read_csv

RUNNER = ROOT / "scripts" / "cosim_system_run.py"
QC_FMU = ROOT / "target" / "fmu" / "quarter_car.fmu"
REFERENCE = ROOT / "target" / "release" / "examples" / "cosim_reference"
H = cs.STEP
# libcosim column -> reference column, for the comparisons.
PAIRS = {"qc.hub.z": "hub.z", "tire.axle.Fz": "axle.Fz", "qc.contact.Fz": "contact.Fz", "tire.contact.w": "contact.w",
         "qc.hub.az": "hub.az", "qc.body.z": "body.z", "qc.contact.penetration": "contact.penetration"}
# docs/cosimulation.md, Accuracy: the ordered exchange's error at H is C H with C = 0.32 m/s
# (hub.z), 1.3e5 N/s (axle.Fz), 2.1e5 N/s (contact.Fz); the Jacobi exchange's is 1.25, 9.8 and
# 4.2 times that. At H = 1e-4 s: 4.0e-5 m, 127 N, 88 N.
JACOBI_ERROR_AT_H = {"qc.hub.z": 1.25 * 0.32 * H, "tire.axle.Fz": 9.8 * 1.3e5 * H, "qc.contact.Fz": 4.2 * 2.1e5 * H}


@pytest.fixture(scope="module")
def fmu_dir(fmu_path, tmp_path_factory) -> Path:
    """A directory with the tire FMU under test and the quarter-car FMU (built if missing)."""
    if not QC_FMU.exists():
        proc = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", "quarter-car"],
                              cwd=ROOT, capture_output=True, text=True)
        assert proc.returncode == 0, f"fmu-build --model quarter-car failed:\n{proc.stdout}\n{proc.stderr}"
    d = tmp_path_factory.mktemp("fmus")
    shutil.copyfile(fmu_path, d / "ref_tire.fmu")
    shutil.copyfile(QC_FMU, d / "quarter_car.fmu")
    return d


@pytest.fixture(scope="module")
def system(fmu_dir, tmp_path_factory):
    """(the .ssp, the OSP directory), packed from the FMUs under test."""
    work = tmp_path_factory.mktemp("system")
    return cs.pack(fmu_dir, ssp=work / "quarter_car.ssp", osp_dir=work / "osp")


@pytest.fixture(scope="module")
def run(system, tmp_path_factory):
    """run(engine, *sets, stop=, step=) -> columns of the run's CSV (cached)."""
    ssp, osp_dir = system
    cache: dict = {}

    def go(engine: str, *sets: str, stop: float = cs.STOP, step: float = H):
        key = (engine, sets, stop, step)
        if key not in cache:
            out = tmp_path_factory.mktemp("run") / "out.csv"
            target = osp_dir if engine == "libcosim-osp" else ssp
            cmd = [sys.executable, str(RUNNER), engine, str(target), str(out), "--stop", repr(stop), "--step", repr(step)]
            for s in sets:
                cmd += ["--set", s]
            # A subprocess: libcosim aborts the process on an fmi2Error in initialization.
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
            assert proc.returncode == 0, proc.stdout + proc.stderr
            cache[key] = read_csv(out)
        return cache[key]

    return go


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """reference(road, step) -> {monolithic, jacobi, gauss_seidel: columns, from t = H}."""
    if not REFERENCE.exists():
        subprocess.run(["cargo", "build", "--release", "-q", "--example", "cosim_reference"], cwd=ROOT, check=True)
    cache: dict = {}

    def go(road: str = "cleat", step: float = H, stop: float = cs.STOP):
        key = (road, step, stop)
        if key not in cache:
            out = tmp_path_factory.mktemp("reference")
            proc = subprocess.run([str(REFERENCE), str(out), "--road", road, "--stop", repr(stop), "--step", repr(step)],
                                  capture_output=True, text=True, timeout=120)
            assert proc.returncode == 0, proc.stdout + proc.stderr
            cache[key] = {n: {k: v[1:] for k, v in read_csv(out / f"{n}.csv").items()}
                          for n in ("monolithic", "jacobi", "gauss_seidel")}
        return cache[key]

    return go


def max_diff(a: dict, b: dict, pairs=PAIRS) -> dict[str, float]:
    assert len(a["time"]) == len(b["time"]) and np.max(np.abs(a["time"] - b["time"])) < 1e-12
    return {k: float(np.max(np.abs(a[k] - b[r]))) for k, r in pairs.items()}


# ---------------------------------------------------------------------------------------------
# The system files


def test_committed_system_files_are_current():
    # Both systems: systems/quarter-car and systems/quarter-car-road.
    assert {s.name for s in cs.SYSTEMS} == {"quarter-car", "quarter-car-road"}
    assert cs.stale() == [], "systems/ is stale: run .venv/bin/python scripts/cosim_system.py"


@pytest.mark.parametrize("system", cs.SYSTEMS, ids=lambda s: s.name)
def test_system_files_are_valid(tmp_path, system):
    from fmpy.ssp.ssd import read_ssd
    from lxml import etree

    # The SSD against fmpy's SSP 1.0 schema (read_ssd validates), in an archive of its own.
    ssp = tmp_path / "ssd_only.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(system.ssd_path, "SystemStructure.ssd")
    ssd = read_ssd(str(ssp))
    assert [c.name for c in ssd.system.elements] == list(system.components)
    # The OSP file against the schema libcosim validates it with (embedded in libcosimc).
    import libcosimpy

    lib = (Path(libcosimpy.__file__).parent / "libcosimc" / "libcosimc.so").read_bytes()
    i = lib.find(b"<xs:schema")
    j = lib.find(b"</xs:schema>", i) + len(b"</xs:schema>")
    assert 0 < i < j, "no OSP schema found in libcosimc.so"
    schema = etree.XMLSchema(etree.fromstring(lib[i:j]))
    assert schema.validate(etree.parse(str(system.osp_path))), schema.error_log


def test_system_matches_the_fmus(fmu_dir):
    """Every bound value and connection end exists in the FMUs with the right causality, and the
    tire's contact.Fz start value is the quarter car's calculated contact.Fz0."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = {c: read_model_description(str(fmu_dir / fmu)) for c, (fmu, _) in cs.COMPONENTS.items()}
    var = {c: {v.name: v for v in m.modelVariables} for c, m in md.items()}
    for comp, (_, values) in cs.COMPONENTS.items():
        for name, (vtype, _) in values.items():
            assert var[comp][name].causality in ("parameter", "input"), (comp, name)
            assert var[comp][name].type == vtype, (comp, name)
    for (a, ca), (b, cb) in cs.CONNECTIONS:
        assert var[a][ca].causality == "output" and var[b][cb].causality == "input", (a, ca, b, cb)
    for comp in cs.EXTRA_OUTPUTS:
        for name in cs.EXTRA_OUTPUTS[comp]:
            assert var[comp][name].causality == "output", (comp, name)
    # contact.Fz0 as the quarter-car FMU computes it, with the system's parameters.
    m = md["qc"]
    unzip = extract(str(fmu_dir / "quarter_car.fmu"))
    fmu = FMU2Slave(guid=m.guid, unzipDirectory=unzip, modelIdentifier=m.coSimulation.modelIdentifier, instanceName="qc")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    for name, (vtype, value) in cs.COMPONENTS["qc"][1].items():
        vr = [var["qc"][name].valueReference]
        {"Real": fmu.setReal, "Integer": fmu.setInteger, "Boolean": fmu.setBoolean}[vtype](vr, [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fz0 = fmu.getReal([var["qc"]["contact.Fz0"].valueReference])[0]
    fmu.terminate()
    fmu.freeInstance()
    # Same sum in the same order: equal to the last bit (or within one rounding).
    assert abs(fz0 - cs.CONTACT_FZ0) <= 1e-12 * fz0, (fz0, cs.CONTACT_FZ0)
    assert cs.COMPONENTS["tire"][1]["contact.Fz"][1] == cs.CONTACT_FZ0
    assert abs(cs.CONTACT_FZ0 - 3301.38) < 0.01


# ---------------------------------------------------------------------------------------------
# libcosim


def test_libcosim_from_equilibrium_stays_flat_on_a_flat_road(run):
    # 1 s (10000 steps) on a flat road from the init.equilibrium start. Nothing moves but
    # rounding: the Rust in-process master measures 4e-15 m, 1.4e-9 N and 1.7e-11 m/s2 over 1 s
    # (docs/cosimulation.md). Bounds 1e-12 m, 1e-7 N, 1e-9 m/s2: rounding with margin, while a
    # hand-off error fails them by orders. If the quarter car placed itself from its own
    # contact.w start (-0.009523 m, rounded to 4 digits: 3.8e-8 m off the tire's) instead of the
    # tire's equilibrium value, contact.Fz would jump by k_c 3.8e-8 m = 0.13 N; fmpy's start
    # (every input 0 for the first step) moves hub.z by 0.13 mm.
    res = run("libcosim-osp", "qc.road.profile=0", stop=1.0)
    assert len(res["time"]) == 10000
    drift = {k: float(np.max(np.abs(res[k] - res[k][0]))) for k in PAIRS}
    assert drift["qc.hub.z"] < 1e-12 and drift["tire.contact.w"] < 1e-12 and drift["qc.body.z"] < 1e-12, drift
    assert drift["tire.axle.Fz"] < 1e-7 and drift["qc.contact.Fz"] < 1e-7, drift
    assert drift["qc.hub.az"] < 1e-9, drift
    # And it is the static equilibrium: the contact carries (m_s + m_h + m_ring) g, the axle
    # (m_s + m_h) g (to 1e-8 N: the penetration times k_c, rounded), the tire's w_s 9.523 mm.
    assert abs(res["qc.contact.Fz"][0] - cs.CONTACT_FZ0) < 1e-8
    assert abs(res["tire.axle.Fz"][0] - (cs.BODY_M + cs.HUB_M) * cs.GRAVITY) < 1e-8
    assert abs(res["tire.contact.w"][0] + 0.009523) < 5e-7


@pytest.mark.parametrize("engine", ["libcosim-osp", "libcosim-ssp"])
def test_libcosim_cleat_is_the_in_process_jacobi_master(run, reference, engine):
    res = run(engine)
    ref = reference()
    # The in-process master with the Jacobi exchange does the same arithmetic (the same Rust
    # physics behind both FMUs, the same exchange): equal to rounding. Bound 1e-11 of each
    # quantity's scale (6e-8 N, 3e-12 m); measured 5e-10 N, 3e-16 m. The other exchange order
    # (Gauss-Seidel) differs by 126 N and 7e-5 m, so a change of libcosim's order fails.
    diff = max_diff(res, ref["jacobi"])
    bad = {k: d for k, d in diff.items() if not d <= 1e-11 * np.max(np.abs(ref["jacobi"][PAIRS[k]]))}
    assert not bad, f"{engine} vs the in-process Jacobi master: {bad} (all: {diff})"
    gs = max_diff(res, ref["gauss_seidel"])
    assert gs["tire.axle.Fz"] > 50 and gs["qc.hub.z"] > 2e-5, gs


def test_libcosim_cleat_is_first_order_off_the_monolithic_reference(run, reference):
    res = run("libcosim-osp")
    ref = reference()
    err = max_diff(res, ref["monolithic"])
    # Within the documented Jacobi error at H = 1e-4 s (JACOBI_ERROR_AT_H: 4.0e-5 m, 127 N,
    # 88 N), with 12 % for the two-digit constants; measured 3.99e-5 m, 128 N, 90 N.
    for k, bound in JACOBI_ERROR_AT_H.items():
        assert err[k] <= 1.12 * bound, (k, err[k], bound)
    # First order: at H/2 (the SSP run with libcosim's step set to 5e-5 s) the error halves.
    # Measured against the same reference on the 1e-4 grid (every other row of the fine run).
    fine = run("libcosim-ssp", step=H / 2)
    fine = {k: v[1::2] for k, v in fine.items()}
    err2 = max_diff(fine, ref["monolithic"])
    for k in JACOBI_ERROR_AT_H:
        order = np.log2(err[k] / err2[k])
        assert 0.9 < order < 1.1, (k, err[k], err2[k], order)


# ---------------------------------------------------------------------------------------------
# fmpy


def test_fmpy_simulate_ssp_start_transient_then_libcosim(run):
    """fmpy 0.3.32's simulate_ssp starts every connector at 0.0 and sets every connected input from
    it before the first step, over the start values: the first step runs the tire with
    contact.Fz = 0, hub.az = 0 and omega = 0, and the quarter car with axle.Fz = 0 and
    contact.w = 0 (tread undeformed: 9.5 mm more penetration). Then it is the same Jacobi loop as
    libcosim's (step all, then copy outputs to inputs)."""
    fm, fm_flat = run("fmpy"), run("fmpy", "qc.road.profile=0")
    lc, lc_flat = run("libcosim-osp"), run("libcosim-osp", "qc.road.profile=0")
    t = lc["time"]
    # The kick: after the first step the quarter car's contact.Fz is k_c (0.94 + 9.52 mm) = 36.6
    # kN instead of 3301 N, and the contact then opens (contact.Fz = 0) for a few steps.
    assert fm["qc.contact.Fz"][0] > 3e4
    assert 0 < np.sum(fm["qc.contact.Fz"] == 0.0) < 50 and np.all(fm["qc.contact.Fz"][t > 0.002] > 0)
    assert np.max(np.abs(fm_flat["qc.hub.z"] - lc_flat["qc.hub.z"])) > 5e-5  # 0.13 mm
    # After the kick the system is linear again (the contact closed), and the kick is the same
    # with and without the cleat (which starts at 58 ms): the cleat's response, fmpy's cleat run
    # minus its flat run, is libcosim's to rounding. Bounds 1e-8 N and 1e-12 m (measured 2e-9 N,
    # 4e-15 m); a different exchange order (126 N) or step would fail by orders.
    for k in PAIRS:
        d = np.max(np.abs((fm[k] - fm_flat[k]) - (lc[k] - lc_flat[k])))
        bound = 1e-8 if k in ("tire.axle.Fz", "qc.contact.Fz") else 1e-10 if k == "qc.hub.az" else 1e-12
        assert d < bound, (k, d)
    # Directly, fmpy's run is libcosim's once the kick has died out: it decays with the wheel
    # hop (15 Hz) and, slowest, the body bounce (1.3 Hz, decay 2.5 /s). Measured for t >= 0.2 s:
    # 0.51 N (contact.Fz), 0.44 N (axle.Fz), 1.6 um (hub.z), 9.1 um (body.z). Bounds twice that.
    late = t >= 0.2
    d = {k: float(np.max(np.abs(fm[k] - lc[k])[late])) for k in PAIRS}
    assert d["qc.contact.Fz"] < 1.0 and d["tire.axle.Fz"] < 1.0, d
    assert d["qc.hub.z"] < 3.2e-6 and d["qc.body.z"] < 2e-5, d


# ---------------------------------------------------------------------------------------------
# The cleat example


def test_cleat_example_peaks(fmu_dir, reference, tmp_path):
    out = tmp_path / "cosim"
    cmd = [sys.executable, str(ROOT / "scripts" / "cleat_run.py"), "--out", str(out), "--fmu-dir", str(fmu_dir),
           "--reference", str(REFERENCE)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in ["cleat.csv", "cleat_summary.json", "cleat_forces.png", "cleat_deflection.png"]:
        assert (out / name).exists() and (out / name).stat().st_size > 100, name
    assert (out / "cleat_forces.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    peaks = json.loads((out / "cleat_summary.json").read_text())["peaks"]
    ref = reference()
    for col, rcol in [("tire.axle.Fz", "axle.Fz"), ("qc.contact.Fz", "contact.Fz")]:
        p = peaks[col]
        assert f"{col}" in proc.stdout and f"{p['max']:8.1f}" in proc.stdout
        # The printed peaks are the in-process Jacobi master's (to rounding, as above).
        assert abs(p["max"] - ref["jacobi"][rcol].max()) < 1e-7 and abs(p["min"] - ref["jacobi"][rcol].min()) < 1e-7
        # And the reference's within the run's error: |max a - max b| <= max |a - b|, which is at
        # most the documented Jacobi error (JACOBI_ERROR_AT_H, +12 %). Measured: axle.Fz peak
        # 6350.7 N vs 6340.5 N, contact.Fz 5945.1 N vs 5952.6 N.
        band = 1.12 * JACOBI_ERROR_AT_H[col]
        assert abs(p["max"] - ref["monolithic"][rcol].max()) <= band, (col, p, band)
        assert abs(p["min"] - ref["monolithic"][rcol].min()) <= band, (col, p, band)
    # The bump nearly doubles the static contact force (0.41 to 1.80 times, docs/cosimulation.md).
    c = peaks["qc.contact.Fz"]
    assert 1.7 < c["max"] / c["static"] < 1.9 and 0.35 < c["min"] / c["static"] < 0.47, c
