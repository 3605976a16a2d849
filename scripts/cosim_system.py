#!/usr/bin/env python3
"""The quarter-car system (tire FMU + quarter-car FMU) as system files, from one source of truth.

    .venv/bin/python scripts/cosim_system.py           # (re)write systems/quarter-car/*
    .venv/bin/python scripts/cosim_system.py --check   # exit 1 if the committed files are stale
    .venv/bin/python scripts/cosim_system.py --pack    # also target/ssp/quarter_car.ssp and
                                                       # target/osp/quarter-car/ (files + FMUs)

Everything about the system is in this file: the two components, the parameter set (PARAMETERS),
the connections (CONNECTIONS), the communication step (STEP) and the stop time (STOP). From it:

- systems/quarter-car/SystemStructure.ssd: SSP 1.0. Components with their connectors, inline
  parameter bindings (ssd:ParameterValues / ssv:ParameterSet, names relative to the component),
  connections, and the default experiment with the OSP annotation for libcosim's fixed step. The
  namespace prefixes are exactly ssd/ssc/ssv: libcosim's SSP parser (boost property tree) matches
  them literally. fmpy 0.3.32's simulate_ssp applies no parameter binding of the file itself (only
  its `parameter_set` argument); scripts/cosim_system_run.py passes it the file's bindings.
- systems/quarter-car/OspSystemStructure.xml: the OSP system structure (libcosim's own format),
  the same components, start values and connections. Its sources are file names: the file is meant
  to sit next to the FMUs, as in target/osp/quarter-car/ (written by --pack).

The start values of the tire's inputs: contact.Fz = the quarter car's static contact force
contact.Fz0 = (body.m + hub.m + ring.m) gravity (docs/cosimulation.md, "Starting at equilibrium
across two FMUs"), omega = the quarter car's omega. ring.m is 2 pi r rho A of the tire's defaults,
computed here in the quarter car's own order of operations, so the two agree to the last bit.
The tire's defaults and every connector's unit come from the FMUs' committed model descriptions
(modelDescription/modelDescription.xml, quarter-car-fmu/modelDescription/modelDescription.xml).
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reftire.fmu import quarter_car_description, tire_description  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SYSTEM_DIR = ROOT / "systems" / "quarter-car"
SSD = SYSTEM_DIR / "SystemStructure.ssd"
OSP = SYSTEM_DIR / "OspSystemStructure.xml"
FMU_DIR = ROOT / "target" / "fmu"
SSP_OUT = ROOT / "target" / "ssp" / "quarter_car.ssp"
OSP_OUT_DIR = ROOT / "target" / "osp" / "quarter-car"

STEP = 1e-4  # s: the recommended communication step (docs/cosimulation.md)
STOP = 0.256  # s: the cleat (reached at 58 ms, crossed in 17.5 ms) and three wheel-hop periods

# The tire's defaults that the quarter car must copy.
TIRE_RING_R = tire_description().start("ring.r")
TIRE_RING_RHO = tire_description().start("ring.rho")
TIRE_RING_A = tire_description().start("ring.A")
RING_MASS = 2.0 * math.pi * TIRE_RING_R * (TIRE_RING_RHO * TIRE_RING_A)  # 6.5325 kg, TireParameters::ring_mass's order

GRAVITY = 9.81
OMEGA = 60.0  # rad/s: 17.1 m/s road speed
BODY_M, HUB_M = 300.0, 30.0
CONTACT_FZ0 = (BODY_M + HUB_M + RING_MASS) * GRAVITY  # 3301.38 N, QuarterCarParameters order

# Component name -> (FMU file name, {variable: (type, value)}). Types: Real, Integer, Boolean.
# Values are parameters, or start values of inputs (contact.Fz, omega of the tire).
COMPONENTS: dict[str, tuple[str, dict[str, tuple[str, object]]]] = {
    "tire": (
        "ref_tire.fmu",
        {
            "ring.r": ("Real", TIRE_RING_R),
            "ring.rho": ("Real", TIRE_RING_RHO),
            "ring.A": ("Real", TIRE_RING_A),
            "damping.zeta": ("Real", 0.1),
            "modes": ("Integer", 30),
            "propagator": ("Integer", 2),  # exact: the one for a vehicle model (README)
            "gravity": ("Real", GRAVITY),
            "init.equilibrium": ("Boolean", True),
            "contact.Fz": ("Real", CONTACT_FZ0),  # input start value = qc's contact.Fz0
            "omega": ("Real", OMEGA),  # input start value = qc's omega
        },
    ),
    "qc": (
        "quarter_car.fmu",
        {
            "body.m": ("Real", BODY_M),
            "hub.m": ("Real", HUB_M),
            "ring.m": ("Real", RING_MASS),
            "ring.r": ("Real", TIRE_RING_R),
            "suspension.k": ("Real", 20000.0),
            "suspension.c": ("Real", 1500.0),
            "suspension.l0": ("Real", 0.3),
            "gravity": ("Real", GRAVITY),
            "omega": ("Real", OMEGA),
            "contact.k": ("Real", 3.5e6),
            "contact.c": ("Real", 200.0),
            "road.profile": ("Integer", 2),  # the cleat; the flat-road run overrides it with 0
            "road.height": ("Real", 0.01),
            "road.length": ("Real", 0.3),
            "road.start": ("Real", 1.0),
            "init.equilibrium": ("Boolean", True),
        },
    ),
}

# (from component, output) -> (to component, input).
CONNECTIONS = [
    (("tire", "axle.Fz"), ("qc", "axle.Fz")),
    (("tire", "contact.w"), ("qc", "contact.w")),
    (("tire", "contact.dw"), ("qc", "contact.dw")),
    (("qc", "contact.Fz"), ("tire", "contact.Fz")),
    (("qc", "hub.az"), ("tire", "hub.az")),
    (("qc", "wheel.omega"), ("tire", "omega")),
]

# Outputs declared as connectors besides the connected ones, so that SSP tools (fmpy) record
# them. No unconnected input is declared: fmpy 0.3.32 would connect it to a stale connection.
EXTRA_OUTPUTS = {
    "tire": ["axle.Fx", "axle.My", "contact.v"],
    "qc": [
        "hub.z", "hub.vz", "body.z", "body.vz", "body.az", "suspension.F",
        "contact.penetration", "road.z", "road.x",
    ],
}

DESCRIPTIONS = {"tire": tire_description, "qc": quarter_car_description}

SSD_NS = (
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
    'xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"'
)
HEADER = "Generated by scripts/cosim_system.py; do not edit by hand."


def text(value: object) -> str:
    """A value as XML text: repr for floats (round trip), true/false for booleans."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def connectors(component: str) -> list[tuple[str, str]]:
    """(name, kind) of the component's connectors: inputs, outputs, then bound parameters."""
    ins = [(cb, "input") for _, (b, cb) in CONNECTIONS if b == component]
    outs = [(ca, "output") for (a, ca), _ in CONNECTIONS if a == component]
    outs = list(dict.fromkeys(outs)) + [(n, "output") for n in EXTRA_OUTPUTS[component]]
    inputs = {n for n, _ in ins}
    params = [(n, "parameter") for n in COMPONENTS[component][1] if n not in inputs]
    return ins + outs + params


def connector_type(component: str, name: str) -> str:
    values = COMPONENTS[component][1]
    return values[name][0] if name in values else "Real"


def connector_unit(component: str, name: str, kind: str) -> str | None:
    """The unit of an input or output connector: its variable's in the component's FMU."""
    if kind == "parameter" or connector_type(component, name) != "Real":
        return None
    return DESCRIPTIONS[component]().unit(name)


def unit_definitions() -> dict[str, dict[str, int]]:
    """{unit: SI base-unit exponents} of the units the connectors use, sorted by name, from the FMUs'
    unit definitions (which must agree where both define a unit)."""
    used: dict[str, dict[str, int]] = {}
    for comp in COMPONENTS:
        description = DESCRIPTIONS[comp]()
        for name, kind in connectors(comp):
            unit = connector_unit(comp, name, kind)
            if unit is None:
                continue
            if unit not in description.units:
                raise SystemExit(f"cosim_system: {description.path}: unit {unit!r} of {name} is not defined")
            base = description.units[unit]
            if used.setdefault(unit, base) != base:
                raise SystemExit(f"cosim_system: the FMUs define unit {unit!r} differently: {used[unit]} and {base}")
    return {u: dict(sorted(used[u].items())) for u in sorted(used)}


def ssd() -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {HEADER} -->"]
    lines.append(f'<ssd:SystemStructureDescription {SSD_NS} version="1.0" name="quarter-car">')
    lines.append('  <ssd:System name="quarter-car" description="REF tire FMU on a quarter car with a point-contact road">')
    lines.append("    <ssd:Elements>")
    for comp, (fmu, values) in COMPONENTS.items():
        lines.append(
            f'      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}">'
        )
        lines.append("        <ssd:Connectors>")
        for name, kind in connectors(comp):
            vtype = connector_type(comp, name)
            unit = connector_unit(comp, name, kind)
            unit = f' unit="{unit}"' if unit else ""
            lines.append(f'          <ssd:Connector name="{name}" kind="{kind}"><ssc:{vtype}{unit}/></ssd:Connector>')
        lines.append("        </ssd:Connectors>")
        lines.append("        <ssd:ParameterBindings>")
        lines.append("          <ssd:ParameterBinding>")
        lines.append("            <ssd:ParameterValues>")
        lines.append(f'              <ssv:ParameterSet version="1.0" name="{comp}">')
        lines.append("                <ssv:Parameters>")
        for name, (vtype, value) in values.items():
            lines.append(
                f'                  <ssv:Parameter name="{name}"><ssv:{vtype} value="{text(value)}"/></ssv:Parameter>'
            )
        lines.append("                </ssv:Parameters>")
        lines.append("              </ssv:ParameterSet>")
        lines.append("            </ssd:ParameterValues>")
        lines.append("          </ssd:ParameterBinding>")
        lines.append("        </ssd:ParameterBindings>")
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for (a, ca), (b, cb) in CONNECTIONS:
        lines.append(
            f'      <ssd:Connection startElement="{a}" startConnector="{ca}" endElement="{b}" endConnector="{cb}"/>'
        )
    lines.append("    </ssd:Connections>")
    lines.append("  </ssd:System>")
    lines.append("  <ssd:Units>")
    for unit, exps in unit_definitions().items():
        attrs = " ".join(f'{k}="{v}"' for k, v in exps.items())
        lines.append(f'    <ssc:Unit name="{unit}"><ssc:BaseUnit {attrs}/></ssc:Unit>')
    lines.append("  </ssd:Units>")
    lines.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{text(STOP)}">')
    lines.append("    <ssd:Annotations>")
    lines.append('      <ssc:Annotation type="com.opensimulationplatform">')
    lines.append(f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{text(STEP)}"/></osp:Algorithm>')
    lines.append("      </ssc:Annotation>")
    lines.append("    </ssd:Annotations>")
    lines.append("  </ssd:DefaultExperiment>")
    lines.append("</ssd:SystemStructureDescription>")
    return "\n".join(lines) + "\n"


def osp() -> str:
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {HEADER} -->"]
    lines.append(
        '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
    )
    lines.append("  <StartTime>0.0</StartTime>")
    lines.append(f"  <BaseStepSize>{text(STEP)}</BaseStepSize>")
    lines.append("  <Algorithm>fixedStep</Algorithm>")
    lines.append("  <Simulators>")
    for comp, (fmu, values) in COMPONENTS.items():
        lines.append(f'    <Simulator name="{comp}" source="{fmu}" stepSize="{text(STEP)}">')
        lines.append("      <InitialValues>")
        for name, (vtype, value) in values.items():
            lines.append(
                f"        <InitialValue variable={quoteattr(name)}><{vtype} value=\"{text(value)}\"/></InitialValue>"
            )
        lines.append("      </InitialValues>")
        lines.append("    </Simulator>")
    lines.append("  </Simulators>")
    lines.append("  <Connections>")
    for (a, ca), (b, cb) in CONNECTIONS:
        lines.append("    <VariableConnection>")
        lines.append(f'      <Variable simulator="{a}" name="{ca}"/>')
        lines.append(f'      <Variable simulator="{b}" name="{cb}"/>')
        lines.append("    </VariableConnection>")
    lines.append("  </Connections>")
    lines.append("</OspSystemStructure>")
    return "\n".join(lines) + "\n"


GENERATED = {SSD: ssd, OSP: osp}


def stale() -> list[Path]:
    """The committed system files that differ from what this script writes."""
    return [p for p, make in GENERATED.items() if not p.exists() or p.read_text() != make()]


def write() -> None:
    SYSTEM_DIR.mkdir(parents=True, exist_ok=True)
    for path, make in GENERATED.items():
        path.write_text(make())
        print(f"cosim_system: wrote {path.relative_to(ROOT)}")


def fmus(fmu_dir: Path) -> dict[str, Path]:
    paths = {fmu: fmu_dir / fmu for fmu, _ in COMPONENTS.values()}
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        raise SystemExit(
            f"cosim_system: missing {missing}: build them with `cargo run --release -p fmu-build` and "
            "`cargo run --release -p fmu-build -- --model quarter-car`"
        )
    return paths


def pack(fmu_dir: Path = FMU_DIR, ssp: Path = SSP_OUT, osp_dir: Path = OSP_OUT_DIR) -> tuple[Path, Path]:
    """target/ssp/quarter_car.ssp (SystemStructure.ssd + resources/*.fmu) and target/osp/quarter-car/
    (OspSystemStructure.xml next to copies of the FMUs). Returns (ssp, osp_dir)."""
    paths = fmus(fmu_dir)
    ssp.parent.mkdir(parents=True, exist_ok=True)
    tmp = ssp.with_suffix(".ssp.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd())
        for name, path in paths.items():
            z.write(path, f"resources/{name}")
    tmp.replace(ssp)
    osp_dir.mkdir(parents=True, exist_ok=True)
    (osp_dir / "OspSystemStructure.xml").write_text(osp())
    for name, path in paths.items():
        shutil.copyfile(path, osp_dir / name)
    return ssp, osp_dir


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="only check that the committed files are current")
    ap.add_argument("--pack", action="store_true", help="also pack the .ssp and the OSP directory under target/")
    ap.add_argument("--fmu-dir", type=Path, default=FMU_DIR)
    args = ap.parse_args(argv)
    if args.check:
        bad = stale()
        for p in bad:
            print(f"cosim_system: {p.relative_to(ROOT)} is stale: run scripts/cosim_system.py", file=sys.stderr)
        return 1 if bad else 0
    write()
    if args.pack:
        ssp, osp_dir = pack(args.fmu_dir)
        print(f"cosim_system: packed {ssp.relative_to(ROOT)} and {osp_dir.relative_to(ROOT)}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
