"""An FMU built from a parameter file (`fmu-build --params params/195-70R14-identified.json`):
its start values are the file's, its GUID differs from the default FMU's, the parameter file inside
it reproduces Table 2's REF row through `ref-tire frequencies`, and it simulates in fmpy with the
file's parameters."""

from __future__ import annotations

import json
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import ROOT

PARAMS = ROOT / "params" / "195-70R14-identified.json"

# Table 2 of the paper, REF row (n = 2..8) [Hz].
TABLE2_REF = {2: 108.53, 3: 132.38, 4: 157.83, 5: 185.36, 6: 214.78, 7: 245.88, 8: 278.54}

# The FMU variables of each parameter-file field, with the file's path to it.
FIELDS = {
    "ring.r": ("ring", "r"),
    "ring.b": ("ring", "b"),
    "ring.h": ("ring", "h"),
    "ring.A": ("ring", "A"),
    "ring.rho": ("ring", "rho"),
    "ring.EI": ("ring", "EI"),
    "p0": ("p0",),
    "sidewall.kw": ("sidewall", "kw"),
    "sidewall.kv": ("sidewall", "kv"),
    "damping.zeta": ("damping", "zeta"),
    "contact.phi": ("contact", "phi"),
}


def _cargo(*args: str) -> str:
    proc = subprocess.run(["cargo", *args], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, f"cargo {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


@pytest.fixture(scope="module")
def params_fmu() -> Path:
    out = _cargo("run", "--release", "-q", "-p", "fmu-build", "--", "--params", str(PARAMS))
    path = Path(out.strip().splitlines()[-1])
    assert path.name == "ref_tire.fmu" and path.parent.name == "195-70R14-identified", path
    return path


def ref_tire(*args: str) -> str:
    return _cargo("run", "--release", "-q", "-p", "ref-tire-cli", "--", *args)


def file_value(doc: dict, name: str) -> float:
    node = doc
    for key in FIELDS[name]:
        node = node[key]
    return node["value"]


def test_fmpy_validate_reports_no_problem(params_fmu):
    problems = validate_fmu(str(params_fmu))
    assert problems == [], "\n".join(problems)


def test_start_values_are_the_files_and_the_guid_differs(params_fmu, fmu_path):
    doc = json.loads(PARAMS.read_text())
    md = read_model_description(str(params_fmu))
    by_name = {v.name: v for v in md.modelVariables}
    for name in FIELDS:
        assert float(by_name[name].start) == file_value(doc, name), name
    assert int(by_name["modes"].start) == doc["modes"]
    assert float(by_name["ring.EI"].start) == 1.4277
    assert float(by_name["sidewall.kw"].start) == 1.6437e6 and float(by_name["sidewall.kv"].start) == 2.1483e5
    assert md.guid != read_model_description(str(fmu_path)).guid
    assert md.coSimulation.modelIdentifier == "ref_tire"
    assert "195/70R14 (identified)" in md.description


def test_the_params_file_inside_reproduces_the_ref_row(params_fmu, tmp_path):
    with zipfile.ZipFile(params_fmu) as z:
        inside = z.read("resources/params.json")
    path = tmp_path / "params.json"
    path.write_bytes(inside)
    # The FMU carries the file as written by the library, with the same values.
    assert json.loads(inside) == json.loads(PARAMS.read_text())
    doc = json.loads(ref_tire("frequencies", str(path), "--json"))
    for n, expected in TABLE2_REF.items():
        got = doc["modes"][n]["eq9_hz"]
        assert abs(got / expected - 1) < 2e-4, (n, got, expected)


def test_simulates_in_fmpy_with_the_files_parameters(params_fmu, tmp_path):
    result = simulate_fmu(str(params_fmu), stop_time=0.01, output_interval=1e-4, output=["axle.Fz", "contact.w"])
    assert len(result) == 101 and abs(result["time"][-1] - 0.01) < 1e-12
    assert 0 < result["axle.Fz"][-1] < 2e4 and result["contact.w"][-1] < 0

    expected = json.loads(ref_tire("frequencies", str(PARAMS), "--json"))["omega_critical"]
    md = read_model_description(str(params_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(str(params_fmu), str(tmp_path / "unzipped")),
        modelIdentifier="ref_tire",
        instanceName="tire",
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    critical, ei, kv = slave.getReal([vr["omega_critical"], vr["ring.EI"], vr["sidewall.kv"]])
    slave.terminate()
    slave.freeInstance()
    assert (ei, kv) == (1.4277, 2.1483e5)
    assert abs(critical / expected - 1) < 1e-12, (critical, expected)
    # The default tire's critical speed is another one (504.774 vs 504.711 rad/s).
    assert abs(critical - 504.774) > 0.05
