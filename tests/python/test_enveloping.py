"""The enveloping runs through the FMUs (scripts/enveloping_run.py; docs/road.md, "Enveloping")."""

import json
import subprocess
import sys

from conftest import ROOT


def test_the_patch_feels_the_obstacles_early_and_envelops_the_plank(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "enveloping_run.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    s = json.loads((tmp_path / "enveloping_summary.json").read_text())
    start = s["obstacle_start_m"]
    for name in ["plank", "step"]:
        o = s[name]
        # The road tire's patch meets the obstacle ahead of the loaded half patch; the point
        # contact only when its one point is on it (1 mm of travel per sample).
        assert o["road_tire_onset_m"] < start - o["half_patch_m"], o
        assert o["point_contact_onset_m"] >= start, o
    # Enveloped: the plank adds 0.19 of the load through the FMU (as in road-tire/tests/
    # enveloping.rs), the point contact's spike exceeds the load (measured 3960 N).
    plank = s["plank"]
    assert plank["road_tire_peak_rise_N"] < 0.4 * 3216.5, plank
    assert plank["point_contact_peak_rise_N"] > 3 * plank["road_tire_peak_rise_N"], plank
    # The step's face pushes the hub back (ISO axle.Fx < 0) by more than a tenth of the load.
    assert s["step"]["road_tire_fx_min_N"] < -0.1 * 3216.5, s["step"]
    for f in ["enveloping.csv", "enveloping_plank.png", "enveloping_step.png"]:
        assert (tmp_path / f).stat().st_size > 0
