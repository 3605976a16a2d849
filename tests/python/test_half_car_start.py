"""The half-car system starts at rest on any road, with any parameters (docs/half-car.md, "Start on
any road"): in libcosim, from system files written by reftire.half_car_system with the car's
init.from_tires, on a generated ISO 8608 class C road as the generator writes it (its first point
27.6 mm above the datum, the front tire on the rough road from the start), with a body 30 % heavier
and a tread 50 % stiffer set in the system file. Nothing of the equilibrium is computed outside:
each tire settles under the car's static axle force in the initialization exchange.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from reftire import half_car_system as hs
from reftire import ride_study as rs

FMU_DIR = Path(os.environ.get("REF_TIRE_FMU_DIR", ROOT / "target" / "fmu"))
CLI = Path(os.environ.get("REF_TIRE_CLI", rs.CLI))
STEPS = 1000  # 1 s at the system's 1 ms: 20 m of road at 20 m/s

LIBCOSIM_RUN = """
import json, sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
log_output_level(CosimLogLevel.WARNING)
ex = CosimExecution.from_osp_config_file(sys.argv[1])
index = {n: ex.slave_index_from_instance_name(n) for n in ("car", "front", "rear")}
refs = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in index.items()}
obs = CosimObserver.create_last_value()
ex.add_observer(obs)
out = {"front": [], "rear": [], "loads": None, "road": []}
for k in range(int(sys.argv[2])):
    assert ex.step()
    if out["loads"] is None:
        out["loads"] = obs.last_real_values(index["car"], [refs["car"]["front.init.Fz"], refs["car"]["rear.init.Fz"]])
    for a in ("front", "rear"):
        out[a].append(obs.last_real_values(index[a], [refs[a]["axle.Fz"]])[0])
    out["road"].append(obs.last_real_values(index["front"], [refs["front"]["road.z"]])[0])
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def fmus() -> None:
    for model, name in (("half-car", hs.CAR_FMU), ("ref-tire-road", hs.TIRE_FMU)):
        if not (FMU_DIR / name).exists():
            proc = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", model],
                                  cwd=ROOT, capture_output=True, text=True)
            assert proc.returncode == 0, f"fmu-build --model {model} failed:\n{proc.stdout}\n{proc.stderr}"


def class_c_road(tmp_path: Path) -> Path:
    road = tmp_path / "class_c_60m_seed1.csv"
    cmd = [str(rs.cli_binary(CLI)), "road", "--class", "C", "--length", "60", "--seed", "1", "--out", str(road)]
    subprocess.run(cmd, check=True, capture_output=True)
    return road


def run_libcosim(comps, tmp_path: Path) -> dict:
    _, osp_dir = hs.system(comps).pack(FMU_DIR, ssp=tmp_path / "half_car.ssp", osp_dir=tmp_path / "osp")
    proc = subprocess.run([sys.executable, "-c", LIBCOSIM_RUN, str(osp_dir), str(STEPS)], capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_the_half_car_starts_at_rest_on_a_class_c_road_heavier_and_stiffer(fmus, tmp_path):
    road = class_c_road(tmp_path)
    first = np.loadtxt(road, delimiter=",", skiprows=1, max_rows=1)
    assert first[0] == 0.0 and abs(first[1]) > 0.02, first  # the road starts 27.6 mm up
    tire = {"tread.k": ("Real", 1.5 * hs.TIRE.start("tread.k"))}
    comps = hs.components(road_file=str(road), tire=tire, from_tires=True)
    comps["car"][1]["body.m"] = ("Real", 1.3 * hs.CAR.start("body.m"))
    # Nothing of the start is set from outside: no deflection, road height or hub height.
    assert not {"front.tire.static_deflection", "front.road.z0", "rear.tire.static_deflection"} & set(comps["car"][1])
    assert "hub.z" not in comps["front"][1] and "hub.z" not in comps["rear"][1]
    out = run_libcosim(comps, tmp_path)
    loads = dict(zip(hs.AXLES, out["loads"]))
    # The heavier body's static axle forces (body.m g b/L + hub.m g): 30 % more body.
    g, (a, b) = hs.GRAVITY, (hs.CAR.start("body.a"), hs.CAR.start("body.b"))
    m_b = 1.3 * hs.CAR.start("body.m")
    assert abs(loads["front"] - (m_b * g * b / (a + b) + hs.CAR.start("front.hub.m") * g)) < 1e-9 * loads["front"]
    fz = {axle: np.array(out[axle]) for axle in hs.AXLES}
    print("first step", {axle: (fz[axle][0], loads[axle]) for axle in hs.AXLES})
    for axle in hs.AXLES:
        # The first step's axle forces within 2 % of the static loads (issue: 11.5 kN, 3.2 times
        # the static load, from the baked-in flat-road start).
        assert abs(fz[axle][0] - loads[axle]) < 0.02 * loads[axle], (axle, fz[axle][0], loads[axle])
    # No transient larger than the road's own: over the first 0.1 s (2 m of road, the front tire
    # rolling into the rough road it stands on, the rear still on the constant height before the
    # road's first point) each axle force stays closer to its static load than the road drives it
    # afterwards (0.1-1 s).
    start, rest = slice(0, 100), slice(100, None)
    for axle in hs.AXLES:
        transient = np.max(np.abs(fz[axle][start] - loads[axle]))
        road_driven = np.max(np.abs(fz[axle][rest] - loads[axle]))
        print(axle, "start", transient, "road", road_driven)
        assert transient < road_driven, (axle, transient, road_driven)
