"""fmpy's validation of the built FMU: the model description, the binary, the variables."""

from fmpy import read_model_description
from fmpy.validation import validate_fmu

import paper_cases as pc


def test_fmpy_validate_reports_no_problem(fmu_path):
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_variable_contract(fmu_path):
    md = read_model_description(str(fmu_path))
    assert md.fmiVersion == "2.0" and md.coSimulation is not None
    by_name = {v.name: v for v in md.modelVariables}
    for name in pc.OUTPUTS:
        assert by_name[name].causality == "output", name
    for name in ["omega", "contact.Fz", "contact.Fx", "hub.ax", "hub.az"]:
        assert by_name[name].causality == "input", name
    assert by_name["omega_critical"].causality == "calculatedParameter"
    assert float(by_name["omega"].start) == 200.0 and float(by_name["contact.Fz"].start) == 1e4
    assert by_name["modes"].type == "Integer" and by_name["init.equilibrium"].type == "Boolean"
    ex = md.defaultExperiment
    assert float(ex.startTime) == 0.0 and float(ex.stopTime) == 0.2 and float(ex.stepSize) == 1e-4
