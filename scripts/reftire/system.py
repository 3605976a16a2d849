"""Co-simulation system files from one Python description: an SSP 1.0 SystemStructure.ssd and an OSP
system structure (libcosim's own format), a staleness check and the packing into target/.

    from reftire.system import System

scripts/cosim_system.py (the quarter car) and scripts/half_car_system.py (the half car on two
road-mode tires) each describe their system as a `System` and call its `main`.

- SystemStructure.ssd: SSP 1.0. Components with their connectors, inline parameter bindings
  (ssd:ParameterValues / ssv:ParameterSet, names relative to the component), connections, and the
  default experiment with the OSP annotation for libcosim's fixed step. The namespace prefixes are
  exactly ssd/ssc/ssv: libcosim's SSP parser (boost property tree) matches them literally. fmpy
  0.3.32's simulate_ssp applies no parameter binding of the file itself (only its `parameter_set`
  argument); scripts/cosim_system_run.py passes it the file's bindings.
- OspSystemStructure.xml: the same components, start values and connections. Its sources are file
  names: the file is meant to sit next to the FMUs (written there by `pack`).

Several components may share one FMU file (two instances of one tire): it is packed once. Files
of `resources` go into the packed FMU's resources/ folder (a road file for the road-mode tire,
whose relative road.file it looks up there first).

Packing is reproducible, as fmu-build's FMUs are: an FMU without added resources is copied byte
for byte; every entry this module writes (the added resources, the repacked FMU's own entries,
the .ssp's) has the fixed time 1980-01-01 00:00:00 and mode 0644 (`zip_entry`), so that the bytes
depend on the files' contents only, not on when they were checked out or packed.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import sys
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .fmu import ModelDescription

ZIP_TIME = (1980, 1, 1, 0, 0, 0)  # the earliest time a zip entry can carry; fmu-build's too


def zip_entry(name: str) -> zipfile.ZipInfo:
    """An entry with the fixed time and mode: none of the packing clock, the checkout's mtime or umask."""
    info = zipfile.ZipInfo(name, date_time=ZIP_TIME)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = 0o100644 << 16
    info.create_system = 3  # Unix, as fmu-build's entries
    return info

SSD_NS = (
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
    'xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations"'
)

# Component name -> (FMU file name, {variable: (type, value)}). Types: Real, Integer, Boolean, String.
Components = dict[str, tuple[str, dict[str, tuple[str, object]]]]
# (from component, output) -> (to component, input).
Connections = list[tuple[tuple[str, str], tuple[str, str]]]


def text(value: object) -> str:
    """A value as XML text: repr for floats (round trip), true/false for booleans."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


@dataclass
class System:
    """A system of FMUs: what its files are generated from."""

    name: str  # the system's name in the files, e.g. "quarter-car"
    description: str  # the ssd:System description
    generator: str  # the script that writes the files, for their header
    components: Components
    connections: Connections
    # Outputs declared as connectors besides the connected ones, so that SSP tools (fmpy) record
    # them. No unconnected input is declared: fmpy 0.3.32 would connect it to a stale connection.
    extra_outputs: dict[str, list[str]]
    descriptions: dict[str, Callable[[], ModelDescription]]  # component -> its FMU's committed description
    step: float  # s: the communication step
    stop: float  # s: the default experiment's stop time
    system_dir: Path  # where the committed files are (systems/NAME)
    ssp_out: Path  # the packed .ssp
    osp_out_dir: Path  # the OSP directory: OspSystemStructure.xml next to the FMUs
    build_hint: str  # how to build missing FMUs
    extra_files: dict[str, Callable[[], str]] = field(default_factory=dict)  # committed file name -> text
    resources: dict[str, list[Path]] = field(default_factory=dict)  # FMU file -> files for its resources/

    def with_step(self, step: float) -> System:
        """The same system at another communication step (an OSP file fixes the step)."""
        return dataclasses.replace(self, step=step)

    @property
    def ssd_path(self) -> Path:
        return self.system_dir / "SystemStructure.ssd"

    @property
    def osp_path(self) -> Path:
        return self.system_dir / "OspSystemStructure.xml"

    @property
    def header(self) -> str:
        return f"Generated by {self.generator}; do not edit by hand."

    def connectors(self, component: str) -> list[tuple[str, str]]:
        """(name, kind) of the component's connectors: inputs, outputs, then bound parameters."""
        ins = [(cb, "input") for _, (b, cb) in self.connections if b == component]
        outs = [(ca, "output") for (a, ca), _ in self.connections if a == component]
        outs = list(dict.fromkeys(outs)) + [(n, "output") for n in self.extra_outputs.get(component, [])]
        inputs = {n for n, _ in ins}
        params = [(n, "parameter") for n in self.components[component][1] if n not in inputs]
        return ins + outs + params

    def connector_type(self, component: str, name: str) -> str:
        values = self.components[component][1]
        return values[name][0] if name in values else "Real"

    def connector_unit(self, component: str, name: str, kind: str) -> str | None:
        """The unit of an input or output connector: its variable's in the component's FMU."""
        if kind == "parameter" or self.connector_type(component, name) != "Real":
            return None
        return self.descriptions[component]().unit(name)

    def unit_definitions(self) -> dict[str, dict[str, int]]:
        """{unit: SI base-unit exponents} of the units the connectors use, sorted by name, from the
        FMUs' unit definitions (which must agree where both define a unit)."""
        used: dict[str, dict[str, int]] = {}
        for comp in self.components:
            description = self.descriptions[comp]()
            for name, kind in self.connectors(comp):
                unit = self.connector_unit(comp, name, kind)
                if unit is None:
                    continue
                if unit not in description.units:
                    raise SystemExit(f"{self.generator}: {description.path}: unit {unit!r} of {name} is not defined")
                base = description.units[unit]
                if used.setdefault(unit, base) != base:
                    raise SystemExit(
                        f"{self.generator}: the FMUs define unit {unit!r} differently: {used[unit]} and {base}"
                    )
        return {u: dict(sorted(used[u].items())) for u in sorted(used)}

    def ssd(self) -> str:
        lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {self.header} -->"]
        lines.append(f'<ssd:SystemStructureDescription {SSD_NS} version="1.0" name="{self.name}">')
        lines.append(f'  <ssd:System name="{self.name}" description={quoteattr(self.description)}>')
        lines.append("    <ssd:Elements>")
        for comp, (fmu, values) in self.components.items():
            lines.append(
                f'      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}">'
            )
            lines.append("        <ssd:Connectors>")
            for name, kind in self.connectors(comp):
                vtype = self.connector_type(comp, name)
                unit = self.connector_unit(comp, name, kind)
                unit = f' unit="{unit}"' if unit else ""
                lines.append(
                    f'          <ssd:Connector name="{name}" kind="{kind}"><ssc:{vtype}{unit}/></ssd:Connector>'
                )
            lines.append("        </ssd:Connectors>")
            lines.append("        <ssd:ParameterBindings>")
            lines.append("          <ssd:ParameterBinding>")
            lines.append("            <ssd:ParameterValues>")
            lines.append(f'              <ssv:ParameterSet version="1.0" name="{comp}">')
            lines.append("                <ssv:Parameters>")
            for name, (vtype, value) in values.items():
                lines.append(
                    f'                  <ssv:Parameter name="{name}"><ssv:{vtype} value={quoteattr(text(value))}/>'
                    "</ssv:Parameter>"
                )
            lines.append("                </ssv:Parameters>")
            lines.append("              </ssv:ParameterSet>")
            lines.append("            </ssd:ParameterValues>")
            lines.append("          </ssd:ParameterBinding>")
            lines.append("        </ssd:ParameterBindings>")
            lines.append("      </ssd:Component>")
        lines.append("    </ssd:Elements>")
        lines.append("    <ssd:Connections>")
        for (a, ca), (b, cb) in self.connections:
            lines.append(
                f'      <ssd:Connection startElement="{a}" startConnector="{ca}" endElement="{b}" endConnector="{cb}"/>'
            )
        lines.append("    </ssd:Connections>")
        lines.append("  </ssd:System>")
        lines.append("  <ssd:Units>")
        for unit, exps in self.unit_definitions().items():
            attrs = " ".join(f'{k}="{v}"' for k, v in exps.items())
            lines.append(f'    <ssc:Unit name="{unit}"><ssc:BaseUnit {attrs}/></ssc:Unit>')
        lines.append("  </ssd:Units>")
        lines.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{text(self.stop)}">')
        lines.append("    <ssd:Annotations>")
        lines.append('      <ssc:Annotation type="com.opensimulationplatform">')
        lines.append(
            f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{text(self.step)}"/></osp:Algorithm>'
        )
        lines.append("      </ssc:Annotation>")
        lines.append("    </ssd:Annotations>")
        lines.append("  </ssd:DefaultExperiment>")
        lines.append("</ssd:SystemStructureDescription>")
        return "\n".join(lines) + "\n"

    def osp(self) -> str:
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {self.header} -->"]
        lines.append(
            '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
        )
        lines.append("  <StartTime>0.0</StartTime>")
        lines.append(f"  <BaseStepSize>{text(self.step)}</BaseStepSize>")
        lines.append("  <Algorithm>fixedStep</Algorithm>")
        lines.append("  <Simulators>")
        for comp, (fmu, values) in self.components.items():
            lines.append(f'    <Simulator name="{comp}" source="{fmu}" stepSize="{text(self.step)}">')
            lines.append("      <InitialValues>")
            for name, (vtype, value) in values.items():
                lines.append(
                    f"        <InitialValue variable={quoteattr(name)}><{vtype} value={quoteattr(text(value))}/>"
                    "</InitialValue>"
                )
            lines.append("      </InitialValues>")
            lines.append("    </Simulator>")
        lines.append("  </Simulators>")
        lines.append("  <Connections>")
        for (a, ca), (b, cb) in self.connections:
            lines.append("    <VariableConnection>")
            lines.append(f'      <Variable simulator="{a}" name="{ca}"/>')
            lines.append(f'      <Variable simulator="{b}" name="{cb}"/>')
            lines.append("    </VariableConnection>")
        lines.append("  </Connections>")
        lines.append("</OspSystemStructure>")
        return "\n".join(lines) + "\n"

    def generated(self) -> dict[Path, Callable[[], str]]:
        """The committed files and what writes each."""
        files = {self.ssd_path: self.ssd, self.osp_path: self.osp}
        files.update({self.system_dir / name: make for name, make in self.extra_files.items()})
        return files

    def stale(self) -> list[Path]:
        """The committed system files that differ from what the generator writes."""
        return [p for p, make in self.generated().items() if not p.exists() or p.read_text() != make()]

    def write(self, root: Path) -> None:
        self.system_dir.mkdir(parents=True, exist_ok=True)
        for path, make in self.generated().items():
            path.write_text(make())
            print(f"{Path(self.generator).stem}: wrote {path.relative_to(root)}")

    def fmus(self, fmu_dir: Path) -> dict[str, Path]:
        """{FMU file name: its path in fmu_dir}, each FMU once."""
        paths = {fmu: fmu_dir / fmu for fmu, _ in self.components.values()}
        missing = [str(p) for p in paths.values() if not p.exists()]
        if missing:
            raise SystemExit(f"{self.generator}: missing {missing}: build them with {self.build_hint}")
        return paths

    def pack(self, fmu_dir: Path, ssp: Path | None = None, osp_dir: Path | None = None) -> tuple[Path, Path]:
        """The .ssp (SystemStructure.ssd + resources/*.fmu) and the OSP directory
        (OspSystemStructure.xml next to copies of the FMUs). Returns (ssp, osp_dir)."""
        ssp = self.ssp_out if ssp is None else ssp
        osp_dir = self.osp_out_dir if osp_dir is None else osp_dir
        packed = {name: self.fmu_bytes(name, path) for name, path in self.fmus(fmu_dir).items()}
        ssp.parent.mkdir(parents=True, exist_ok=True)
        tmp = ssp.with_suffix(".ssp.tmp")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr(zip_entry("SystemStructure.ssd"), self.ssd())
            for name, data in packed.items():
                z.writestr(zip_entry(f"resources/{name}"), data)
        tmp.replace(ssp)
        osp_dir.mkdir(parents=True, exist_ok=True)
        (osp_dir / "OspSystemStructure.xml").write_text(self.osp())
        for name, data in packed.items():
            (osp_dir / name).write_bytes(data)
        return ssp, osp_dir

    def fmu_bytes(self, fmu: str, path: Path) -> bytes:
        """The FMU file as packed: with this system's `resources` for it in its resources/."""
        data = path.read_bytes()
        extra = self.resources.get(fmu, [])
        if not extra:
            return data
        added = {f"resources/{f.name}" for f in extra}
        buf = io.BytesIO()
        with zipfile.ZipFile(io.BytesIO(data)) as src, zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as dst:
            for item in src.infolist():
                if item.filename not in added:
                    dst.writestr(item, src.read(item.filename))
            for f in sorted(extra, key=lambda f: f.name):
                dst.writestr(zip_entry(f"resources/{f.name}"), f.read_bytes())
        return buf.getvalue()

    def main(self, argv, doc: str, root: Path, fmu_dir: Path) -> int:
        """The generator's command line: write the files, or --check them, or also --pack."""
        return main([self], argv, doc, root, fmu_dir)


def main(systems: Sequence[System], argv, doc: str, root: Path, fmu_dir: Path) -> int:
    """A generator's command line for its systems: write their files, or --check them, or also
    --pack each."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="only check that the committed files are current")
    ap.add_argument("--pack", action="store_true", help="also pack the .ssp and the OSP directory under target/")
    ap.add_argument("--fmu-dir", type=Path, default=fmu_dir)
    args = ap.parse_args(argv)
    if args.check:
        bad = 0
        for system in systems:
            for p in system.stale():
                print(f"{Path(system.generator).stem}: {p.relative_to(root)} is stale: run {system.generator}",
                      file=sys.stderr)
                bad += 1
        return 1 if bad else 0
    for system in systems:
        system.write(root)
    if args.pack:
        for system in systems:
            ssp, osp_dir = system.pack(args.fmu_dir)
            print(f"{Path(system.generator).stem}: packed {ssp.relative_to(root)} and {osp_dir.relative_to(root)}/")
    return 0
