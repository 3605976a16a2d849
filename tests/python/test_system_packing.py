"""scripts/reftire/system.py packs reproducibly: the FMUs inside a system's .ssp and OSP folder are
target/fmu/'s bytes, or, where the system adds resources (the road tire's cleat.csv), bytes that
depend on the files' contents only, not on their mtimes or the time of packing."""

from __future__ import annotations

import dataclasses
import io
import os
import shutil
import time
import zipfile

import cosim_system as cs
from conftest import ROOT
from reftire.system import ZIP_TIME


def cleat_copy(directory, mtime: float):
    """roads/cleat.csv copied into `directory`, with the modification time `mtime`."""
    directory.mkdir()
    path = directory / "cleat.csv"
    shutil.copyfile(ROOT / "roads" / "cleat.csv", path)
    os.utime(path, (mtime, mtime))
    return path


def entries(data: bytes) -> dict[str, tuple[bytes, tuple]]:
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        return {i.filename: (z.read(i.filename), i.date_time) for i in z.infolist()}


def test_the_repacked_road_tire_depends_on_the_contents_only(road_fmu, tmp_path):
    # The same cleat.csv checked out at two times (1 Jan 2001 and 18 May 2033).
    packed = []
    for name, mtime in [("early", 978307200.0), ("late", 2e9)]:
        system = dataclasses.replace(cs.ROAD_SYSTEM, resources={"ref_tire_road.fmu": [cleat_copy(tmp_path / name, mtime)]})
        packed.append(system.fmu_bytes("ref_tire_road.fmu", road_fmu))
    assert packed[0] == packed[1]
    # target/fmu's entries, contents and times unchanged, and the cleat at the fixed time.
    built, repacked = entries(road_fmu.read_bytes()), entries(packed[0])
    assert {n: e for n, e in repacked.items() if n != "resources/cleat.csv"} == built
    assert repacked["resources/cleat.csv"] == ((ROOT / "roads" / "cleat.csv").read_bytes(), ZIP_TIME)


def test_an_fmu_without_added_resources_is_target_fmus_bytes(road_fmu):
    system = dataclasses.replace(cs.ROAD_SYSTEM, resources={})
    assert system.fmu_bytes("ref_tire_road.fmu", road_fmu) == road_fmu.read_bytes()


def test_the_ssp_and_the_osp_folder_do_not_depend_on_the_time_of_packing(road_fmu, tmp_path):
    # Both FMU files of the road-mode system from the road tire's bytes (only their packing is
    # checked here); packed twice, more than the zip format's 2 s time resolution apart.
    fmu_dir = tmp_path / "fmu"
    fmu_dir.mkdir()
    for name in ["ref_tire_road.fmu", "quarter_car.fmu"]:
        shutil.copyfile(road_fmu, fmu_dir / name)
    runs = []
    for k in range(2):
        if k:
            time.sleep(2.1)
        ssp, osp = cs.ROAD_SYSTEM.pack(fmu_dir, tmp_path / f"s{k}.ssp", tmp_path / f"osp{k}")
        runs.append((ssp.read_bytes(), {p.name: p.read_bytes() for p in sorted(osp.iterdir())}))
    assert runs[0] == runs[1]
    assert runs[0][1]["quarter_car.fmu"] == road_fmu.read_bytes(), "copied byte for byte"
