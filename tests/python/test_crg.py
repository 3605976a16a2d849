"""OpenCRG heights: the reader's (`ref-tire road sample`) against the ASAM OpenCRG C API's
`crgEvaluv2z` through `pycrg` (requirements.txt), on the ASAM sample files (tests/data/opencrg/)
and on roads written by pycrg in all four data formats with slope, banking, modifiers and border
options. Within 1e-9 m at (u, v) over the grid, on its borders and beyond them.

REF_TIRE_CLI overrides the command (default: target/release/ref-tire, built first by
`cargo build --release -q -p ref-tire-cli`).
"""

from __future__ import annotations

import os
import shlex
import subprocess
from pathlib import Path

import numpy as np
import pycrg
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "opencrg"
SAMPLES = ["handmade_straight", "handmade_sloped", "handmade_banked", "handmade_curved", "belgian_block"]
_CLI: list[str] = []
# The C API works in double precision from the same single- or double-precision grid values;
# the two differ only by the rounding of a few operations on heights of order 1 m (1e-15 m).
TOLERANCE = 1e-9


def cli() -> list[str]:
    """The ref-tire command, built once."""
    if not _CLI:
        if "REF_TIRE_CLI" in os.environ:
            _CLI.extend(shlex.split(os.environ["REF_TIRE_CLI"]))
        else:
            subprocess.run(["cargo", "build", "--release", "-q", "-p", "ref-tire-cli"], cwd=ROOT, check=True)
            _CLI.append(str(ROOT / "target" / "release" / "ref-tire"))
    return _CLI


def sample(path: Path, v: float, us: np.ndarray) -> np.ndarray:
    """Heights of our reader at (u, v) for every u, through the CLI."""
    u_list = ",".join(repr(float(u)) for u in us)
    proc = subprocess.run([*cli(), "road", "sample", str(path), f"--v={v!r}", f"--u={u_list}"],
                          cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    rows = [line.split(",") for line in proc.stdout.splitlines()[1:]]
    assert [float(r[0]) for r in rows] == [float(u) for u in us]
    return np.array([float(r[1]) for r in rows])


def points(road) -> tuple[np.ndarray, list[float]]:
    """u over the grid, its ends and 1 m beyond them; v on every border and beyond them."""
    (u0, u1), (v0, v1) = road.u_range(), road.v_range()
    rng = np.random.default_rng(8608)
    us = np.concatenate([np.linspace(u0, u1, 57), rng.uniform(u0, u1, 40), [u0 - 1.0, u0 - 1e-3, u1 + 1e-3, u1 + 1.0]])
    vs = [v0 - 0.3, v0, 0.5 * v0 + 0.013, 0.0, 0.41 * v1, v1, v1 + 0.3]
    return us, vs


def compare(path: Path) -> float:
    worst = 0.0
    with pycrg.RoadSurface.open(path) as road:
        us, vs = points(road)
        for v in vs:
            ours = sample(path, v, us)
            theirs = np.array([road.uv_to_z(float(u), v) for u in us])
            error = np.abs(ours - theirs)
            assert np.all(error <= TOLERANCE), f"{path.name} at v = {v}: {error.max()} m at u = {us[error.argmax()]}"
            worst = max(worst, float(error.max()))
    return worst


@pytest.mark.parametrize("name", SAMPLES)
def test_heights_equal_the_c_apis_on_the_asam_samples(name):
    compare(DATA / f"{name}.crg")


@pytest.mark.parametrize("fmt", ["LRFI", "LDFI", "KRBI", "KDBI"])
@pytest.mark.parametrize("opts", [{}, {"border_mode_u": 1, "border_offset_u": 0.02, "border_mode_v": 3},
                                  {"border_mode_u": 4, "border_mode_v": 4, "border_offset_v": -0.01},
                                  {"border_mode_u": 3, "border_smooth_ubeg": 2.0, "border_smooth_uend": 3.0}])
def test_heights_equal_the_c_apis_in_every_format_with_modifiers_and_options(tmp_path, fmt, opts):
    rng = np.random.default_rng(27)
    nu, v = 121, np.array([-1.2, -0.7, -0.25, 0.0, 0.3, 0.8, 1.25])
    z = np.cumsum(rng.normal(0.0, 2e-3, (nu, len(v))), axis=0)
    path = tmp_path / f"road_{fmt}.crg"
    pycrg.write(path, z, 0.1, v, phi=np.linspace(0.0, 0.2, nu), u0=5.0, slope=0.01 * np.sin(np.arange(nu - 1) / 9.0),
                banking=0.02 * np.cos(np.arange(nu) / 13.0), fmt=fmt, opts=opts,
                mods={"scale_z_grid": 1.5, "scale_slope": 0.8, "scale_banking": 1.25, "refline_offset_z": 0.125})
    compare(path)
