"""The enveloping runs through the FMUs (scripts/enveloping_run.py; docs/road.md, "Enveloping")."""

import json
import subprocess
import sys

from conftest import ROOT


def test_the_patch_feels_the_obstacles_early_envelops_the_plank_and_the_planks_push_back_then_forward(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "enveloping_run.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    s = json.loads((tmp_path / "enveloping_summary.json").read_text())
    start = s["obstacle_start_m"]
    load = 3216.5  # N: axle.Fz on the flat road
    for name in ["plank", "plank_sharp", "step"]:
        o = s[name]
        # The road tire's patch meets the obstacle ahead of the loaded half patch; the point
        # contact only when its one point is on it (1 mm of travel per sample).
        assert o["road_tire_onset_m"] < start - o["half_patch_m"], o
        if name != "plank":
            assert o["point_contact_onset_m"] >= start, o
    # Enveloped: the sharp plank adds 0.2 of the load through the FMU (as in road-tire/tests/
    # enveloping.rs), the point contact's spike exceeds the load (measured 3960 N).
    plank = s["plank_sharp"]
    assert plank["road_tire_peak_rise_N"] < 0.4 * load, plank
    assert plank["point_contact_peak_rise_N"] > 3 * plank["road_tire_peak_rise_N"], plank
    # Both planks push the hub back while the wheel climbs and forward while it comes down, at
    # the default 31 points and at 121 (measured means: bevelled -13.8/+13.2 N and -11.3/+11.2 N,
    # sharp, its edges met with the default tread.edge_radius of 5 mm, -17.6/+11.3 N and
    # -10.6/+10.0 N; 0.002 of the load is 6.4 N, about half the resolved push; edges met sharp
    # gave -3.7/-1.4 N and +0.3/-1.2 N). Low-passed (road-tire/tests/enveloping.rs), its most
    # negative value comes before the plank's centre and its most positive after, and it has that
    # sign over most of the 0.1 m on either side (measured 0.82 and more; edges met sharp
    # 0.33-0.43).
    centre = start + 0.01
    for name in ["plank", "plank_sharp"]:
        for points in [31, 121]:
            f = s[name][f"points_{points}"]
            assert f["fx_climb_mean_N"] < -0.002 * load < 0.002 * load < f["fx_descent_mean_N"], (name, f)
            assert centre - 0.14 < f["fx_lp_min_at_m"] < centre < f["fx_lp_max_at_m"] < centre + 0.14, (name, f)
            assert f["fx_lp_back_share_climbing"] > 0.75 and f["fx_lp_forward_share_coming_down"] > 0.75, (name, f)
    # The step's face pushes the hub back (ISO axle.Fx < 0) by more than a tenth of the load.
    assert s["step"]["road_tire_fx_min_N"] < -0.1 * load, s["step"]
    for f in ["enveloping.csv", "enveloping_plank.png", "enveloping_plank_sharp.png", "enveloping_step.png"]:
        assert (tmp_path / f).stat().st_size > 0
