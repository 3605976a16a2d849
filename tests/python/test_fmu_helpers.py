"""scripts/reftire/fmu.py: the committed model descriptions as read by it equal what fmpy reads from
the built FMUs, and the typed start values of the libcosim and system-file helpers."""

from __future__ import annotations

import pytest

import cosim_system as cs
from conftest import ROOT
from reftire import fmu as rf

QC_FMU = ROOT / "target" / "fmu" / "quarter_car.fmu"


def fmpy_view(path):
    """{name: (type, causality, unit, start as typed)} and {unit: exponents} as fmpy 0.3.32 reads them."""
    from fmpy import read_model_description

    md = read_model_description(str(path))
    variables = {
        v.name: (v.type, v.causality, v.unit, None if v.start is None else rf.typed_value(v.type, v.start))
        for v in md.modelVariables
    }
    units = {
        u.name: {k: int(getattr(u.baseUnit, k)) for k in rf.SI_BASE if int(getattr(u.baseUnit, k) or 0) != 0}
        for u in md.unitDefinitions
    }
    return variables, units


def own_view(description: rf.ModelDescription):
    variables = {n: (v.type, v.causality, v.unit, v.start) for n, v in description.variables.items()}
    return variables, description.units


def test_the_tire_description_reads_as_fmpy_reads_the_built_fmu(fmu_path):
    # The built FMU carries the committed file (tests/generated_files.rs): every variable's type,
    # causality, unit and start value, and every unit, alike.
    assert own_view(rf.tire_description()) == fmpy_view(fmu_path)


def test_the_quarter_car_description_reads_as_fmpy_reads_the_built_fmu():
    if not QC_FMU.exists():
        pytest.skip("the quarter-car FMU is not built (cargo run --release -p fmu-build -- --model quarter-car)")
    assert own_view(rf.quarter_car_description()) == fmpy_view(QC_FMU)


def test_the_system_takes_the_tire_defaults_and_units_from_the_descriptions():
    tire = rf.tire_description()
    assert (cs.TIRE_RING_R, cs.TIRE_RING_RHO, cs.TIRE_RING_A) == (0.285, 2280.0, 0.0016)
    assert cs.TIRE_RING_R == tire.start("ring.r") and tire.unit("ring.r") == "m"
    # The units the system file's connectors use, and their SI exponents.
    assert cs.unit_definitions() == {
        "N": dict(kg=1, m=1, s=-2), "N.m": dict(kg=1, m=2, s=-2), "m": dict(m=1), "m/s": dict(m=1, s=-1),
        "m/s2": dict(m=1, s=-2), "rad/s": dict(rad=1, s=-1),
    }
    assert cs.connector_unit("qc", "hub.az", "output") == "m/s2"
    assert cs.connector_unit("tire", "omega", "input") == "rad/s"
    assert cs.connector_unit("qc", "omega", "parameter") is None


def test_a_missing_variable_is_named():
    with pytest.raises(KeyError, match="no variable 'ring.x'"):
        rf.tire_description().start("ring.x")


@pytest.mark.parametrize(
    "kind, text, value",
    [("Boolean", "true", True), ("Boolean", "0", False), ("Boolean", " False ", False), ("Integer", "30", 30),
     ("Real", "1e-4", 1e-4), ("Boolean", 1, True), ("Integer", 2.0, 2), ("String", "cleat.csv", "cleat.csv")],
)
def test_typed_value(kind, text, value):
    got = rf.typed_value(kind, text)
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize(
    "kind, text, message",
    [("Boolean", "yes", "init.equilibrium = 'yes' is not a valid Boolean"),
     ("Integer", "1.5", "init.equilibrium = '1.5' is not a valid Integer"),
     ("Enumeration", "x", "variables of type Enumeration cannot be set")],
)
def test_a_bad_value_is_named(kind, text, message):
    with pytest.raises(ValueError, match=message):
        rf.typed_value(kind, text, "init.equilibrium")
