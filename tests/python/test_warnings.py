"""Warnings a user sees by default: `fmpy simulate` without --debug-logging (fmpy passes
loggingOn = false and prints every message the FMU logs) shows each FMU warning."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

def fmpy_simulate(fmu: Path, *args: str, tmp_path: Path) -> str:
    """stdout and stderr of `fmpy simulate FMU ARGS` as a user types it (no --debug-logging)."""
    proc = subprocess.run(
        [sys.executable, "-m", "fmpy", "simulate", str(fmu), "--output-file", str(tmp_path / "out.csv"), *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    return proc.stdout + proc.stderr


def warnings(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.startswith("[WARNING]")]


def test_supercritical_ref_tire_warns_without_debug_logging(fmu_path, tmp_path):
    out = fmpy_simulate(fmu_path, "--start-values", "omega", "600", "--stop-time", "0.01", tmp_path=tmp_path)
    found = warnings(out)
    assert len(found) == 1, out
    assert "omega = 600 rad/s exceeds omega_critical = 504.7" in found[0], found


def test_supercritical_road_tire_warns_without_debug_logging(road_fmu, tmp_path):
    # The hub at rest under 15 mm of deflection on a flat road, spinning above Eq. 39.
    out = fmpy_simulate(road_fmu, "--start-values", "hub.z", "0.27", "omega", "600", "--stop-time", "0.01",
                        tmp_path=tmp_path)
    found = warnings(out)
    assert len(found) == 1, out
    assert "omega = 600 rad/s exceeds omega_critical = 504.7" in found[0], found


def test_a_hub_jumping_a_plank_in_one_substep_warns_without_debug_logging(road_fmu, tmp_path):
    # 30 m/s with substeps of 1 ms: 30 mm a substep, more than the 11.4 mm between the contact
    # points, and than the 20 mm plank of roads/plank.rdf.
    starts = ["road.file", str(ROOT / "roads" / "plank.rdf"), "hub.x", "0.7", "hub.z", "0.266", "hub.vx", "30",
              "omega", str(30 / 0.266), "contact.h", "1e-3"]
    out = fmpy_simulate(road_fmu, "--start-values", *starts, "--stop-time", "0.03", tmp_path=tmp_path)
    found = warnings(out)
    assert len(found) == 1, out
    assert "the hub travels 0.03 m along the road in one substep" in found[0], found


def test_a_hub_driven_from_a_table_against_its_velocity_warns_without_debug_logging(road_fmu, tmp_path):
    # hub.x from a table at 5 m/s, hub.vx left at 0: the hub jumps 5 mm a step.
    table = tmp_path / "travel.csv"
    table.write_text("time,hub.x\n0,0\n0.1,0.5\n")
    out = fmpy_simulate(road_fmu, "--start-values", "hub.z", "0.27", "--input-file", str(table), "--stop-time",
                        "0.02", tmp_path=tmp_path)
    found = warnings(out)
    assert len(found) == 1, out
    assert "hub.x was set to move at 5" in found[0] and "hub.vx says 0 m/s: the hub jumps" in found[0], found
    # The same table with its velocity is quiet.
    out = fmpy_simulate(road_fmu, "--start-values", "hub.z", "0.27", "hub.vx", "5", "--input-file", str(table),
                        "--stop-time", "0.02", tmp_path=tmp_path)
    assert not warnings(out), out


def test_a_quiet_run_prints_nothing(fmu_path, tmp_path):
    # The events (instantiated, initialized) stay behind loggingOn.
    out = fmpy_simulate(fmu_path, "--stop-time", "0.01", tmp_path=tmp_path)
    assert "[OK]" not in out and not warnings(out), out


@pytest.mark.parametrize("debug", [False, True])
def test_debug_logging_adds_the_events(fmu_path, tmp_path, debug):
    extra = ["--debug-logging"] if debug else []
    out = fmpy_simulate(fmu_path, "--stop-time", "0.01", *extra, tmp_path=tmp_path)
    assert ("[OK] initialized" in out) == debug, out


LIBCOSIM_RUN = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave

log_output_level(CosimLogLevel.WARNING)  # as scripts/cosim_system_run.py
execution = CosimExecution.from_step_size(step_size=100_000)
slave = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=sys.argv[1], instance_name="tire"))
vr = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
for name, value in zip(sys.argv[2::2], sys.argv[3::2]):
    execution.real_initial_value(slave, vr[name], float(value))
execution.simulate_until(target_time=10_000_000)
"""


def libcosim_run(fmu: Path, *starts: str) -> str:
    """What libcosim prints for 10 ms of one FMU with the given Real start values."""
    proc = subprocess.run(
        [sys.executable, "-c", LIBCOSIM_RUN, str(fmu), *starts], capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout + proc.stderr


def test_libcosim_shows_the_warning_at_its_warning_level(fmu_path):
    out = libcosim_run(fmu_path, "omega", "600")
    found = [line for line in out.splitlines() if "[warning]" in line and "exceeds omega_critical" in line]
    assert len(found) == 1, out
    assert "initialized" not in out, "the events are logged at trace"
