"""Driving the project's FMUs from Python: the committed model descriptions, fmpy runs, libcosim
start values and stepping, the reference examples, CSV files.

    from reftire.fmu import Fmu, tire_description, read_csv, write_csv

fmpy and libcosimpy are imported only by the functions that use them.
"""

from __future__ import annotations

import csv
import functools
import subprocess
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
# The generated model descriptions (fmu-build writes them; tests/generated_files.rs keeps them current).
TIRE_DESCRIPTION = ROOT / "modelDescription" / "modelDescription.xml"
QUARTER_CAR_DESCRIPTION = ROOT / "quarter-car-fmu" / "modelDescription" / "modelDescription.xml"
HALF_CAR_DESCRIPTION = ROOT / "half-car-fmu" / "modelDescription" / "modelDescription.xml"
ROAD_TIRE_DESCRIPTION = ROOT / "road-tire-fmu" / "modelDescription" / "modelDescription.xml"
EXAMPLES_DIR = ROOT / "target" / "release" / "examples"

# FMI 2.0 (2.2.2) BaseUnit exponents, in the standard's order.
SI_BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def log(msg: str) -> None:
    print(msg, flush=True)


# --------------------------------------------------------------------------------------------
# Model descriptions


@dataclass(frozen=True)
class Variable:
    name: str
    type: str  # Real, Integer, Boolean, String or Enumeration
    causality: str
    unit: str | None
    start: float | int | bool | str | None


@dataclass(frozen=True)
class ModelDescription:
    path: Path
    variables: dict[str, Variable]
    units: dict[str, dict[str, int]]  # unit name -> nonzero SI base-unit exponents

    def variable(self, name: str) -> Variable:
        if name not in self.variables:
            raise KeyError(f"{self.path}: no variable {name!r}")
        return self.variables[name]

    def start(self, name: str):
        v = self.variable(name)
        if v.start is None:
            raise KeyError(f"{self.path}: variable {name!r} has no start value")
        return v.start

    def unit(self, name: str) -> str | None:
        return self.variable(name).unit


def typed_value(kind: str, value, name: str = "value"):
    """value (text, or a number) as the Python value of an FMI `kind` (Real, Integer, Boolean,
    String)."""
    try:
        if kind == "Integer":
            return int(value)
        if kind == "Boolean":
            if isinstance(value, str):
                text = value.strip().lower()
                if text not in ("true", "false", "1", "0"):
                    raise ValueError("not true, false, 1 or 0")
                return text in ("true", "1")
            return bool(value)
        if kind == "Real":
            return float(value)
        if kind == "String":
            return str(value)
    except ValueError as e:
        raise ValueError(f"{name} = {value!r} is not a valid {kind}: {e}") from None
    raise ValueError(f"{name}: variables of type {kind} cannot be set here")


@functools.lru_cache(maxsize=None)
def read_model_description(path: Path) -> ModelDescription:
    """The variables (type, causality, unit, start value) and unit definitions of an FMI 2.0
    modelDescription.xml."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ValueError(f"{path}: cannot read the model description: {e}") from None
    units = {}
    for unit in root.iterfind("UnitDefinitions/Unit"):
        base = unit.find("BaseUnit")
        attrs = {} if base is None else base.attrib
        if float(attrs.get("factor", 1)) != 1 or float(attrs.get("offset", 0)) != 0:
            raise ValueError(f"{path}: unit {unit.get('name')!r} has a factor or offset, which is not supported")
        units[unit.get("name")] = {k: int(attrs[k]) for k in SI_BASE if k in attrs and int(attrs[k]) != 0}
    variables = {}
    for sv in root.iterfind("ModelVariables/ScalarVariable"):
        name = sv.get("name")
        kinds = [child for child in sv if child.tag in TYPES]
        if len(kinds) != 1:
            raise ValueError(f"{path}: variable {name!r} has no single type element")
        element = kinds[0]
        text = element.get("start")
        start = None if text is None or element.tag not in ("Real", "Integer", "Boolean") else typed_value(
            element.tag, text, f"{path}: start of {name}"
        )
        variables[name] = Variable(name, element.tag, sv.get("causality", "local"), element.get("unit"), start)
    return ModelDescription(path, variables, units)


def tire_description() -> ModelDescription:
    """The tire FMU's committed model description (modelDescription/modelDescription.xml)."""
    return read_model_description(TIRE_DESCRIPTION)


def quarter_car_description() -> ModelDescription:
    """The quarter-car FMU's (quarter-car-fmu/modelDescription/modelDescription.xml)."""
    return read_model_description(QUARTER_CAR_DESCRIPTION)


def half_car_description() -> ModelDescription:
    """The half-car FMU's (half-car-fmu/modelDescription/modelDescription.xml)."""
    return read_model_description(HALF_CAR_DESCRIPTION)


def road_tire_description() -> ModelDescription:
    """The road-mode tire FMU's (road-tire-fmu/modelDescription/modelDescription.xml)."""
    return read_model_description(ROAD_TIRE_DESCRIPTION)


# --------------------------------------------------------------------------------------------
# fmpy


class Fmu:
    """An FMU unpacked once, simulated many times with fmpy (start values by name, typed by fmpy)."""

    def __init__(self, path: Path, workdir: Path, outputs: Sequence[str], step: float, required: Sequence[str] = ()):
        from fmpy import extract, read_model_description as fmpy_description

        self.path = Path(path)
        self.dir = Path(extract(str(self.path), unzipdir=str(Path(workdir) / "fmu")))
        self.model_description = fmpy_description(str(self.dir))
        self.names = {v.name for v in self.model_description.modelVariables}
        self.outputs, self.step = list(outputs), step
        missing = [n for n in [*self.outputs, *required] if n not in self.names]
        if missing:
            raise SystemExit(f"{self.path}: the FMU lacks the variables {missing}")

    def simulate(self, stop: float, step: float | None = None, outputs=None, **start_values) -> np.ndarray:
        """A run from 0 to stop, one output row every step (default: the constructor's), from t = 0."""
        from fmpy import simulate_fmu

        return simulate_fmu(
            str(self.dir),
            validate=False,
            start_time=0.0,
            stop_time=stop,
            output_interval=self.step if step is None else step,
            start_values=start_values,
            output=list(self.outputs if outputs is None else outputs),
            model_description=self.model_description,
        )


def fmpy_slave(fmu: Path, work: Path, instance: str):
    """The FMU unpacked into work/instance and instantiated by fmpy's FMU2Slave: the slave and the
    value references by name."""
    from fmpy import extract, read_model_description as fmpy_description
    from fmpy.fmi2 import FMU2Slave

    unzipped = extract(str(fmu), unzipdir=str(Path(work) / instance))
    md = fmpy_description(unzipped)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=instance)
    slave.instantiate()
    return slave, {v.name: v.valueReference for v in md.modelVariables}


# --------------------------------------------------------------------------------------------
# libcosim (libcosimpy)


def libcosim_variables(execution, index: int) -> dict:
    """{name: variable description} of the slave at index."""
    return {v.name.decode(): v for v in execution.slave_variables(index)}


def set_initial_value(execution, index: int, variable, value) -> None:
    """Sets the start value of a slave's variable with the setter of its type (Integer, Boolean,
    Real, String); value is text (as on a command line) or a number. RuntimeError if libcosim refuses it."""
    from libcosimpy.CosimEnums import CosimVariableType

    name = variable.name.decode()
    vtype = CosimVariableType(variable.type)
    if vtype == CosimVariableType.INTEGER:
        ok = execution.integer_initial_value(index, variable.reference, typed_value("Integer", value, name))
    elif vtype == CosimVariableType.BOOLEAN:
        ok = execution.boolean_initial_value(index, variable.reference, typed_value("Boolean", value, name))
    elif vtype == CosimVariableType.REAL:
        ok = execution.real_initial_value(index, variable.reference, typed_value("Real", value, name))
    elif vtype == CosimVariableType.STRING:
        ok = execution.string_initial_value(index, variable.reference, typed_value("String", value, name))
    else:
        raise ValueError(f"{name}: variables of type {vtype.name} cannot be set here")
    if not ok:
        raise RuntimeError(f"could not set {name} = {value}")


def step_rows(execution, observer, recorded: Sequence[tuple[int, Sequence[int]]], steps: int) -> Iterator[list[float]]:
    """Steps the execution `steps` times; after each step yields [t, the observer's last real
    values of each (slave index, value references) in `recorded`...]. RuntimeError if a step fails."""
    for k in range(1, steps + 1):
        if not execution.step():
            raise RuntimeError(f"libcosim step {k} failed")
        row = [execution.status().current_time * 1e-9]
        for index, refs in recorded:
            row += observer.last_real_values(index, list(refs))
        yield row


# --------------------------------------------------------------------------------------------
# The reference examples and CSV files


def example_binary(name: str, path: Path | None = None) -> Path:
    """The example's binary (target/release/examples/NAME unless path), built with cargo if missing."""
    path = Path(path) if path else EXAMPLES_DIR / name
    if not path.exists():
        log(f"building the {name} example (cargo build --release --example {name})")
        subprocess.run(["cargo", "build", "--release", "-q", "--example", name], cwd=ROOT, check=True)
    return path


def monolithic_reference(name: str, binary: str | None, work: Path, args: Sequence[str]) -> dict[str, np.ndarray] | None:
    """The monolithic.csv that the reference example `name` writes into work/reference with `args`
    (its binary: `binary`, or built with cargo if missing); None if binary is "none"."""
    if binary == "none":
        return None
    out = Path(work) / "reference"
    subprocess.run([str(example_binary(name, binary)), str(out), *args], check=True, capture_output=True, text=True)
    return read_csv(out / "monolithic.csv")


def peak(t: np.ndarray, x: np.ndarray) -> dict:
    """The largest and smallest values of a series, their times, and its first (static) value."""
    i, j = int(np.argmax(x)), int(np.argmin(x))
    return {"max": float(x[i]), "t_max": float(t[i]), "min": float(x[j]), "t_min": float(t[j]), "static": float(x[0])}


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """A CSV with a header row, as a dict of float columns."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(x) for x in row] for row in reader], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def write_rows(path: Path, header: Sequence[str], rows: Iterable[Sequence[float]]) -> int:
    """Writes a CSV (floats as repr, which round-trips); returns the number of rows."""
    n = 0
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(header))
        for row in rows:
            w.writerow([repr(float(x)) for x in row])
            n += 1
    return n


def write_csv(path: Path, columns: dict[str, np.ndarray]) -> None:
    """Writes columns of equal length as a CSV with a header row."""
    names = list(columns)
    write_rows(path, names, np.column_stack([np.asarray(columns[n], dtype=float) for n in names]))
