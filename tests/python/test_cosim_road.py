"""The road-mode tire FMU on the quarter-car FMU in road mode as a system (systems/quarter-car-road):
libcosim from the OSP and the SSP file and fmpy (the project's loop over fmpy's FMU2Slave, with
libcosim's exchange), against the in-process master and the monolithic reference of
examples/road_cosim_reference.rs. docs/road.md ("Co-simulation") quotes the figures.

The system extrapolates the axle force in the car (axle.extrapolation = 1) and gives the tire the
car's hub.az_mid: second order in the coupling. Its error at 1 ms is 1.69 % of the axle-force
swing; the tire's own substep error (contact.h = 1e-4 s: 0.39 %) is the floor below 2e-4 s.
"""

from __future__ import annotations

import io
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
FMUS = {"ref_tire_road.fmu": "ref-tire-road", "quarter_car.fmu": "quarter-car"}
REFERENCE = ROOT / "target" / "release" / "examples" / "road_cosim_reference"
SYSTEM = cs.ROAD_MODE
H = SYSTEM.step  # 1e-3 s
REFERENCE_STEP = 1e-4  # the reference's sampling: every H of the study is a multiple


@pytest.fixture(scope="module")
def fmu_dir(fmu_path, tmp_path_factory) -> Path:
    """The road tire and quarter-car FMUs (built if missing), and the tire FMU under test (for
    the point-contact system beside it)."""
    d = tmp_path_factory.mktemp("road_fmus")
    shutil.copyfile(fmu_path, d / "ref_tire.fmu")
    for name, model in FMUS.items():
        path = cs.FMU_DIR / name
        if not path.exists():
            proc = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", model],
                                  cwd=ROOT, capture_output=True, text=True)
            assert proc.returncode == 0, f"fmu-build --model {model} failed:\n{proc.stdout}\n{proc.stderr}"
        shutil.copyfile(path, d / name)
    return d


@pytest.fixture(scope="module")
def run(fmu_dir, tmp_path_factory):
    """run(engine, *sets, step=H, stop=) -> columns of the run's CSV (cached). The system is
    packed at the run's step (an OSP file fixes it)."""
    cache: dict = {}

    def go(engine: str, *sets: str, step: float = H, stop: float = SYSTEM.stop):
        key = (engine, sets, step, stop)
        if key not in cache:
            work = tmp_path_factory.mktemp("road_run")
            ssp, osp_dir = SYSTEM.with_step(step).pack(fmu_dir, ssp=work / "road.ssp", osp_dir=work / "osp")
            target = osp_dir if engine == "libcosim-osp" else ssp
            cmd = [sys.executable, str(RUNNER), engine, str(target), str(work / "out.csv"), "--system", SYSTEM.name,
                   "--stop", repr(stop), "--step", repr(step)]
            for s in sets:
                cmd += ["--set", s]
            # A subprocess: libcosim aborts the process on an fmi2Error in initialization.
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
            assert proc.returncode == 0, proc.stdout + proc.stderr
            cache[key] = read_csv(work / "out.csv")
        return cache[key]

    return go


def example(*args: str) -> Path:
    if not REFERENCE.exists():
        subprocess.run(["cargo", "build", "--release", "-q", "--example", "road_cosim_reference"], cwd=ROOT, check=True)
    out = Path(args[0])
    cmd = [str(REFERENCE), *args, "--deflection", repr(cs.TIRE_STATIC_DEFLECTION)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """reference(step) -> the monolithic reference's columns at t = k step, k = 1 ..."""
    out = example(str(tmp_path_factory.mktemp("road_reference")), "--step", repr(REFERENCE_STEP))
    ref = read_csv(out / "monolithic.csv")

    def at(step: float) -> dict[str, np.ndarray]:
        k = round(step / REFERENCE_STEP)
        return {c: v[k - 1 :: k] for c, v in ref.items()}

    return at


def error(res, ref) -> tuple[float, float]:
    """(largest |axle.Fz - reference|, that relative to the reference's swing)."""
    assert len(res["time"]) == len(ref["time"]) and np.max(np.abs(res["time"] - ref["time"])) < 1e-9
    e = float(np.max(np.abs(res["tire.axle.Fz"] - ref["axle.Fz"])))
    return e, e / float(np.ptp(ref["axle.Fz"]))


# ---------------------------------------------------------------------------------------------
# The system file


def test_the_system_matches_the_fmus(fmu_dir):
    from fmpy import read_model_description

    md = {c: read_model_description(str(fmu_dir / fmu)) for c, (fmu, _) in SYSTEM.components.items()}
    var = {c: {v.name: v for v in m.modelVariables} for c, m in md.items()}
    for comp, (_, values) in SYSTEM.components.items():
        for name, (vtype, _) in values.items():
            assert var[comp][name].causality in ("parameter", "input"), (comp, name)
            assert var[comp][name].type == vtype, (comp, name)
    for (a, ca), (b, cb) in SYSTEM.connections:
        assert var[a][ca].causality == "output" and var[b][cb].causality == "input", (a, ca, b, cb)
    # The car rests on its own start value of the deflection: the FMU's, the road tire's statics
    # (quarter-car-fmu/tests/road_tire_statics.rs).
    assert SYSTEM.components["qc"][1]["tire.static_deflection"][1] == float(
        var["qc"]["tire.static_deflection"].start) == cs.TIRE_STATIC_DEFLECTION
    assert abs(cs.TIRE_STATIC_DEFLECTION - 0.016573) < 1e-6


def test_the_road_file_travels_in_the_fmu_and_is_the_cars_cleat(fmu_dir, tmp_path):
    ssp, osp_dir = SYSTEM.pack(fmu_dir, ssp=tmp_path / "road.ssp", osp_dir=tmp_path / "osp")
    road = (cs.ROADS_DIR / cs.ROAD_FILE).read_bytes()
    with zipfile.ZipFile(osp_dir / "ref_tire_road.fmu") as fmu:
        assert fmu.read(f"resources/{cs.ROAD_FILE}") == road
    with zipfile.ZipFile(ssp) as z, zipfile.ZipFile(io.BytesIO(z.read("resources/ref_tire_road.fmu"))) as fmu:
        assert fmu.read(f"resources/{cs.ROAD_FILE}") == road
    # The file samples the car's cleat (road.profile 2 with its height, length, start) exactly at
    # its points (rounding of the 17 digits written: 1e-15 m).
    x, z = np.loadtxt(cs.ROADS_DIR / cs.ROAD_FILE, delimiter=",", comments="#", skiprows=3, unpack=True)
    qc = SYSTEM.components["qc"][1]
    assert qc["road.profile"][1] == 2
    h, length, start = qc["road.height"][1], qc["road.length"][1], qc["road.start"][1]
    s = np.clip((x - start) / length, 0.0, 1.0)
    assert np.max(np.abs(z - h * (1 - np.cos(2 * np.pi * s)) / 2)) < 1e-15
    assert x[0] <= 0.0 and x[-1] >= start + length


# ---------------------------------------------------------------------------------------------
# The runs


@pytest.mark.parametrize("engine", ["libcosim-osp", "libcosim-ssp", "fmpy-loop"])
def test_each_master_is_the_in_process_master(run, tmp_path, engine):
    # The same physics and the same exchange as the in-process Jacobi master of the example:
    # equal to rounding. Bounds 1e-6 N and 1e-12 m (measured 8e-10 N and 4e-16 m in libcosim,
    # 3e-12 N in the fmpy loop); the held axle force differs by 117 N.
    res = run(engine)
    ref = read_csv(example(str(tmp_path), "--step", repr(H), "--extrapolation", "1", "--contact-h",
                           repr(cs.ROAD_CONTACT_H), "--no-reference") / "jacobi.csv")
    assert np.max(np.abs(res["tire.axle.Fz"] - ref["axle.Fz"])) < 1e-6
    assert np.max(np.abs(res["qc.hub.z"] - ref["hub.z"])) < 1e-12


@pytest.mark.parametrize("engine", ["libcosim-osp", "libcosim-ssp", "fmpy-loop"])
def test_stable_at_1_ms_within_2_percent_of_the_swing(run, reference, engine):
    res, ref = run(engine), reference(H)
    e, rel = error(res, ref)
    # Issue 14: at most 2 % at 1 ms; measured 1.685 % (53.7 N of a 3189 N swing): coupling
    # 1.53 % plus the tire's substep error. Held (axle.extrapolation = 0) the coupling alone is
    # 3.54 % (test_the_coupling_is_second_order_extrapolated_and_first_order_held).
    assert rel <= 0.02, (e, rel)
    assert rel > 0.012, "far better than measured: is the reference the run itself?"
    # Stable: after the cleat (t > 0.2 s) the error has decayed to 0.5 % of the swing (measured
    # 0.05 %); a step beyond the limit (1.8 ms, docs/road.md) grows at the Nyquist frequency instead.
    late = res["time"] > 0.2
    assert np.all(np.isfinite(res["tire.axle.Fz"]))
    assert np.max(np.abs(res["tire.axle.Fz"] - ref["axle.Fz"])[late]) < 0.005 * np.ptp(ref["axle.Fz"])


def test_the_coupling_is_second_order_extrapolated_and_first_order_held(run, reference):
    # The coupling alone: the tire's substep at 1e-5 s (its own error about 0.04 %, a tenth of its
    # 0.39 % at 1e-4 s). Extrapolated:
    # 1.534 % at 1 ms, 0.389 % at 0.5 ms, order 1.98. Held (with hub.az_mid still connected):
    # 3.54 % and 1.71 %, order 1.05. Bands 1.7-2.3 and 0.8-1.2: a first-order extrapolation
    # fails the first, a lost hold the second.
    fine = "tire.contact.h=1e-5"
    for sets, band in [((fine,), (1.7, 2.3)), ((fine, "qc.axle.extrapolation=0"), (0.8, 1.2))]:
        e1 = error(run("libcosim-ssp", *sets, step=1e-3), reference(1e-3))[1]
        e2 = error(run("libcosim-ssp", *sets, step=5e-4), reference(5e-4))[1]
        order = np.log2(e1 / e2)
        assert band[0] < order < band[1], (sets, e1, e2, order)


def test_fmpy_loop_converges_as_libcosim(run, reference):
    # The shipped system (contact.h = 1e-4 s) at 0.5 ms in fmpy: 0.545 % (libcosim's to 1e-9 N);
    # below 2e-4 s the tire's substep error (0.39 % at 1e-4 s) is the floor. Bound 0.6 %.
    assert error(run("fmpy-loop", step=5e-4), reference(5e-4))[1] < 0.006


@pytest.mark.parametrize("engine", ["libcosim-osp", "fmpy-loop"])
def test_equilibrium_start_holds_still_on_a_flat_road(run, engine):
    # A flat road (empty road.file; the car's road.profile 0): 0.2 s at 1 ms from the
    # equilibrium start. The axle force stays at the static (body.m + hub.m) gravity = 3237.3 N:
    # measured within 1e-8 N, hub.z within 5e-14 m. Bounds 1e-3 N and 1e-9 m: the start
    # deflection's 12 digits give 3e-7 N, while the old point-load start value (9.523 mm) is
    # 1.76 kN off and a 1 um error 0.3 N.
    res = run(engine, "tire.road.file=", "qc.road.profile=0", stop=0.2)
    assert len(res["time"]) == 200
    static = (cs.BODY_M + cs.HUB_M) * cs.GRAVITY
    assert np.max(np.abs(res["tire.axle.Fz"] - static)) < 1e-3
    assert np.ptp(res["qc.hub.z"]) < 1e-9 and np.ptp(res["qc.body.z"]) < 1e-9
    # The road carries the whole car, the ring included: contact.Fz0 (to 1e-3 N likewise).
    assert np.max(np.abs(res["tire.contact.Fz"] - cs.CONTACT_FZ0)) < 1e-3


def test_road_cleat_run_writes_the_main_job_results(fmu_dir, tmp_path):
    out = tmp_path / "road"
    cmd = [sys.executable, str(ROOT / "scripts" / "road_cleat_run.py"), "--out", str(out), "--fmu-dir", str(fmu_dir),
           "--reference", str(REFERENCE)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in ["road_cleat.csv", "point_cleat.csv", "road_cleat_forces.png", "road_cleat_motion.png",
                 "road_cleat_summary.json"]:
        assert (out / name).exists() and (out / name).stat().st_size > 100, name
    assert (out / "road_cleat_forces.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import json

    summary = json.loads((out / "road_cleat_summary.json").read_text())
    road, point = summary["road_mode"], summary["point_contact"]
    assert (road["step_s"], point["step_s"]) == (1e-3, 1e-4)
    # The road mode's error as in test_stable_at_1_ms_within_2_percent_of_the_swing.
    assert 0.012 < road["reference"]["error_of_swing"] <= 0.02
    # Both carry the same static load; the road-mode tire envelops the cleat, so its peak axle
    # force is lower than the point contact's (measured 5054 N against 6351 N).
    assert abs(road["axle.Fz"]["static"] - point["axle.Fz"]["static"]) < 1e-3
    assert road["axle.Fz"]["max"] < point["axle.Fz"]["max"]


def test_fmpy_simulate_ssp_is_refused_for_the_road_system(fmu_dir, tmp_path):
    # simulate_ssp cannot set the String road.file and starts the tire's hub.z at 0 (docs/road.md,
    # "fmpy"): the runner says so and names the engine to use.
    ssp, _ = SYSTEM.pack(fmu_dir, ssp=tmp_path / "road.ssp", osp_dir=tmp_path / "osp")
    proc = subprocess.run([sys.executable, str(RUNNER), "fmpy", str(ssp), str(tmp_path / "out.csv"), "--system",
                           SYSTEM.name], capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0 and "use fmpy-loop" in proc.stderr, proc.stderr
