"""Flat-road statics through the road-mode tire FMU (scripts/road_statics.py; docs/road.md, "Statics")."""

import json
import subprocess
import sys

from conftest import ROOT


def test_the_settled_force_deflection_curve_is_that_of_the_physics_crate_and_is_plotted(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "road_statics.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    s = json.loads((tmp_path / "road_statics_summary.json").read_text())
    # The table of docs/road.md, from road-tire/tests/statics.rs (the same settle in the physics
    # crate), rounded there to 1 N.
    table = {"5": 637, "10": 1640, "15": 2870, "20": 4292, "25": 5882, "30": 7630, "40": 11572, "50": 16065}
    for mm, fz in table.items():
        assert abs(s["contact_Fz_at_mm"][mm] - fz) < 1.0, (mm, s["contact_Fz_at_mm"][mm])
    # The axle carries the road force less the ring's weight (64.1 N) at every deflection, to
    # the settle's 1e-6 of the load (16 kN: 0.02 N).
    assert abs(s["largest_axle_gap_N"] - 64.1) < 0.1, s["largest_axle_gap_N"]
    at_4kn, at_10kn = s["loads"]
    # 4 kN at 19.0 mm and 10 kN at 36.2 mm (docs/road.md; 1 mm samples interpolated linearly,
    # whose error on this curve is below 0.05 mm); the tangent stiffness rises with the load.
    assert abs(at_4kn["deflection_mm"] - 19.0) < 0.1 and abs(at_10kn["deflection_mm"] - 36.2) < 0.1, s["loads"]
    assert 250 < at_4kn["stiffness_kN_per_m"] < at_10kn["stiffness_kN_per_m"] < 450, s["loads"]
    assert 0.17 < at_4kn["contact_length_m"] < at_10kn["contact_length_m"] < 0.27, s["loads"]
    for f in ["road_statics.csv", "road_statics.png"]:
        assert (tmp_path / f).stat().st_size > 0
