"""The FMU driven by fmpy gives the physics core's outputs (examples/reference.rs) to 1e-12.

The reference example steps the core between fmpy's communication points t_i = i h, so the
comparison is not blurred by the rounding of the step sizes.
"""

import pytest

import paper_cases as pc
from conftest import rel_diff

STOP = 0.05
TOL = 1e-12

CASES = {
    "perturbation zeta 0.1": (dict(zeta=0.1, propagator=1), ["--zeta", "0.1", "--propagator", "perturbation"]),
    "exact zeta 0.1": (dict(zeta=0.1, propagator=2), ["--zeta", "0.1", "--propagator", "exact"]),
    "undamped": (dict(zeta=0.0, propagator=1), ["--zeta", "0"]),
    "exact zeta 0.01, off-centre contact, braking force, rolling backward": (
        {**dict(zeta=0.01, propagator=2), "contact.phi": 0.3, "contact.Fx": -2000.0, "omega": -150.0},
        ["--zeta", "0.01", "--propagator", "exact", "--phi", "0.3", "--fx", "-2000", "--omega", "-150"],
    ),
}


def start_values(kw):
    kw = dict(kw)
    extra = {k: kw.pop(k) for k in list(kw) if k in ("contact.phi", "contact.Fx", "omega")}
    values = pc.start_values(**kw)
    values.update(extra)
    return values


@pytest.mark.parametrize("case", CASES)
def test_fmpy_equals_core(fmu, core, case):
    kw, args = CASES[case]
    res = fmu.simulate(STOP, **start_values(kw))
    ref, _ = core("--stop", str(STOP), *args)
    assert len(res) == len(ref["time"])
    assert max(abs(res["time"] - ref["time"])) < 1e-15
    worst = {n: rel_diff(res[n], ref[n], n, ref) for n in pc.OUTPUTS}
    bad = {n: d for n, d in worst.items() if not d <= TOL}
    assert not bad, f"{case}: relative differences above {TOL}: {bad}"


@pytest.mark.parametrize("propagator", ["perturbation", "exact"])
def test_init_equilibrium_is_the_cores_steady_state(fmu, core, propagator):
    prop = 1 if propagator == "perturbation" else 2
    res = fmu.simulate(10 * pc.STEP, **pc.start_values(0.1, prop, equilibrium=True))
    ref, summary = core("--stop", str(10 * pc.STEP), "--zeta", "0.1", "--propagator", propagator, "--equilibrium")
    for n in pc.OUTPUTS:
        assert rel_diff(res[n], ref[n], n, ref) <= TOL, n
    steady = summary["equilibrium"][propagator]
    assert abs(res["contact.w"][0] - steady["contact.w"]) <= TOL * abs(steady["contact.w"])
    # The steady state stays put under constant inputs.
    assert max(abs(res["axle.Fz"] - res["axle.Fz"][0])) <= 1e-9 * abs(res["axle.Fz"][0])


def test_omega_critical(fmu, core):
    res = fmu.simulate(pc.STEP, outputs=["omega_critical"], **pc.start_values(0.1))
    _, summary = core("--stop", "0", "--zeta", "0.1")
    assert abs(res["omega_critical"][0] - summary["critical_speed_rad_s"]) <= 1e-12 * 504.77
    assert abs(res["omega_critical"][0] - 504.77) < 0.01
