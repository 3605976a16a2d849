"""A smoke run of the main job (scripts/paper_cases.py --smoke): every figure is written and the
summary's numbers are the physics core's."""

import json
import subprocess
import sys

import pytest

from conftest import ROOT

FIGURES = [
    "fig02_steady_shape_undamped",
    "fig03_steady_profile_undamped",
    "fig04_wheel_load_undamped",
    "fig05_contact_w_undamped",
    "fig06_steady_shape_damped",
    "fig07_steady_profile_damped",
    "fig08_wheel_load_damped",
    "fig09_contact_w_damped",
    "fig10_shape_history_damped",
    "fig11_modal_n1",
    "fig12_modal_n10",
    "fig13_modal_n30",
    "fig14_perturbation_vs_exact",
]


@pytest.fixture(scope="module")
def smoke(fmu_path, reference_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    docs = tmp_path_factory.mktemp("docs")
    cmd = [sys.executable, str(ROOT / "scripts" / "paper_cases.py"), "--smoke", "--out", str(out)]
    cmd += ["--fmu", str(fmu_path), "--reference", str(reference_bin), "--docs", str(docs)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out, docs, proc.stdout, json.loads((out / "summary.json").read_text())


def test_every_figure_is_written(smoke):
    out, docs, stdout, _ = smoke
    for name in FIGURES:
        for ext in ("png", "csv"):
            f = out / f"{name}.{ext}"
            assert f.exists() and f.stat().st_size > 100, f
        assert (docs / f"{name}.png").exists()
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for name in ["table2.csv", "mode_convergence.csv", "mode_convergence.png", "summary.json"]:
        assert (out / name).exists(), name
    assert "=== summary" in stdout and "[1/" in stdout


def test_summary_matches_the_core(smoke, core):
    _, _, _, s = smoke
    assert s["fmpy_validate_problems"] == []
    _, ref0 = core("--stop", "0", "--zeta", "0")
    _, ref1 = core("--stop", "0", "--zeta", "0.1")
    # Eq. 26: the wheel-load frequency 80.3 Hz, read off the undamped result by zero crossings.
    assert abs(s["hub_frequency_hz"] - 80.3) < 0.1
    assert abs(s["hub_frequency_hz"] - ref0["hub_frequency_hz"]) < 1e-3
    assert abs(s["omega_critical_rad_s"] - ref0["critical_speed_rad_s"]) < 1e-9
    u = s["undamped"]
    assert abs(u["steady_axle.Fz_N"] - 1e4) < 1e-6
    assert abs(u["steady_contact.w_m"] - ref0["equilibrium"]["exact"]["contact.w"]) < 1e-12
    assert abs(u["steady_contact.w_m"] + 0.02902) < 5e-6  # 29.02 mm at 30 modes
    assert abs(u["peak_overshoot_percent"] - 100.0) < 0.1  # Eq. 26: F = f (1 - cos w t)
    assert u["eq26_max_abs_diff_N"] < 1e-6
    assert u["axle.Fx_max_abs_N"] < 1e-6
    d = s["damped"]["zeta 0.1 exact"]
    assert abs(d["steady_axle.Fz_N"] - 1e4) < 1e-6  # steady hub force = applied load
    assert abs(d["steady_contact.w_m"] - ref1["equilibrium"]["exact"]["contact.w"]) < 1e-12
    p = s["damped"]["zeta 0.1 perturbation"]
    assert abs(p["steady_contact.w_m"] - ref1["equilibrium"]["perturbation"]["contact.w"]) < 1e-12
    assert abs(p["steady_axle.Fz_N"] - ref1["equilibrium"]["perturbation"]["axle.Fz"]) < 1e-6
    conv = {c["modes"]: c["steady_contact.w_m"] for c in s["mode_convergence"]}
    assert abs(conv[200] + 0.02945) < 5e-6  # 29.45 mm at 200 modes
    core_conv = {c["modes"]: c["contact.w"] for c in ref0["mode_convergence"]}
    for n, w in conv.items():
        assert abs(w - core_conv[n]) < 1e-12, n
    assert max(u["fmu_vs_core_max_rel_diff"].values()) <= 1e-12
    assert max(s["direct_rk4_vs_fmu_exact_max_rel_diff"].values()) < 1e-8
