"""Shared fixtures: the built FMU, the reference example (the physics core's outputs), helpers.

scripts/test.sh builds both before pytest runs; when run alone, the fixtures build what is missing
(`cargo run --release -p fmu-build`, `cargo build --release --example reference`).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

import paper_cases as pc  # noqa: E402
from reftire.fmu import Fmu, read_csv  # noqa: E402

# REF_TIRE_FMU overrides the FMU under test (default: what fmu-build writes).
FMU = Path(os.environ.get("REF_TIRE_FMU", ROOT / "target" / "fmu" / "ref_tire.fmu"))
REFERENCE = ROOT / "target" / "release" / "examples" / "reference"


def _build_fmu() -> Path:
    proc = subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "fmu-build"], cwd=ROOT, capture_output=True, text=True
    )
    assert proc.returncode == 0, f"fmu-build failed:\n{proc.stdout}\n{proc.stderr}"
    lines = [ln for ln in proc.stdout.splitlines() if ln.strip().endswith(".fmu")]
    return Path(lines[-1].strip()) if lines else FMU


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    path = FMU if FMU.exists() else _build_fmu()
    assert path.exists(), f"no FMU at {path}"
    return path


@pytest.fixture(scope="session")
def road_fmu() -> Path:
    """target/fmu/ref_tire_road.fmu, built if missing."""
    path = ROOT / "target" / "fmu" / "ref_tire_road.fmu"
    if not path.exists():
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", "ref-tire-road"],
                       cwd=ROOT, check=True)
    return path


@pytest.fixture(scope="session")
def reference_bin() -> Path:
    if not REFERENCE.exists():
        subprocess.run(["cargo", "build", "--release", "-q", "--example", "reference"], cwd=ROOT, check=True)
    return REFERENCE


@pytest.fixture(scope="session")
def fmu(fmu_path, tmp_path_factory) -> Fmu:
    return pc.open_fmu(fmu_path, tmp_path_factory.mktemp("fmu"))


@pytest.fixture(scope="session")
def core(reference_bin, tmp_path_factory):
    """core(*args) -> (columns of core.csv, core_summary.json) of the reference example."""
    cache: dict[tuple, tuple] = {}

    def run(*args: str):
        if args not in cache:
            out = tmp_path_factory.mktemp("core")
            summary = pc.run_reference(reference_bin, out, "--profile", *args)
            cache[args] = (read_csv(out / "core.csv"), summary)
        return cache[args]

    return run


def rel_diff(a, b, name: str, table) -> float:
    """max |a - b| / max |b|. axle.Fx and axle.My can be ~0 (rounding noise under a pure radial
    load): below 1e-3 of the axle.Fz scale they are measured against that scale instead."""
    import numpy as np

    fz = float(np.max(np.abs(table["axle.Fz"])))
    scale = None
    if name in ("axle.Fx", "axle.My") and float(np.max(np.abs(b))) < 1e-3 * fz:
        scale = table["axle.Fz"]
    return pc.max_rel_diff(a, b, scale)
