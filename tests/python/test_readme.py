"""The README's snippets run as written, and what it says about the binary holds."""

import re
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

README = (ROOT / "README.md").read_text()


def snippet(name: str) -> str:
    m = re.search(rf"<!-- snippet:{name} -->\s*```\w*\n(.*?)```", README, re.S)
    assert m, f"README.md lacks the snippet {name}"
    return m.group(1)


@pytest.fixture
def workdir(tmp_path, fmu_path):
    """A directory with the FMU at target/fmu/ref_tire.fmu, where the snippets' paths point."""
    (tmp_path / "target" / "fmu").mkdir(parents=True)
    shutil.copy(fmu_path, tmp_path / "target" / "fmu" / "ref_tire.fmu")
    return tmp_path


def run_python(code: str, cwd) -> str:
    proc = subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def numbers(text: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+\.\d+(?:e-?\d+)?", text)]


def test_fmpy_road_snippet():
    """The road-mode tire's snippet, from the repository root (its FMU and roads/plank.rdf)."""
    fmu = ROOT / "target" / "fmu" / "ref_tire_road.fmu"
    if not fmu.exists():
        subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", "ref-tire-road"],
                       cwd=ROOT, check=True)
    flat, peak = numbers(run_python(snippet("fmpy-road"), ROOT))[:2]
    # 20 mm on the flat road: 4292 N of road force less the ring's 64.1 N weight (docs/road.md,
    # statics, rounded there to 1 N); the plank adds some 10 % at its peak (measured 9 %, its
    # edges met with the 5 mm tread.edge_radius).
    assert abs(flat - (4292 - 64.1)) < 10, flat
    assert 1.05 * flat < peak < 1.5 * flat, (flat, peak)


def test_fmpy_snippet(workdir):
    fz, w = numbers(run_python(snippet("fmpy"), workdir))[:2]
    assert abs(fz - 9989) < 1 and abs(w + 0.0284) < 5e-5


def test_libcosimpy_snippet(workdir):
    code = "from libcosimpy.CosimLogging import log_output_level, CosimLogLevel\n"
    code += "log_output_level(CosimLogLevel.WARNING)\n" + snippet("libcosimpy")
    fz, w = numbers(run_python(code, workdir))[:2]
    assert abs(fz - 1e4) < 1e-6 and abs(w + 0.0284) < 5e-5


def test_osp_system_structure_snippet(workdir):
    osp = workdir / "target" / "fmu"
    (osp / "OspSystemStructure.xml").write_text(snippet("osp"))
    code = f"""
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
log_output_level(CosimLogLevel.WARNING)
execution = CosimExecution.from_osp_config_file({str(osp)!r})
tire = execution.slave_index_from_instance_name("tire")
ref = {{v.name.decode(): v.reference for v in execution.slave_variables(tire)}}
observer = CosimObserver.create_last_value()
execution.add_observer(observer)
assert execution.step(10)
print(*observer.last_real_values(tire, [ref["axle.Fz"], ref["contact.w"]]))
"""
    fz, w = numbers(run_python(code, workdir))[:2]
    assert abs(fz - 1e4) < 1e-6 and abs(w + 0.0284) < 5e-5


def test_glibc_requirement_is_the_binarys(fmu_path):
    import zipfile

    with zipfile.ZipFile(fmu_path) as z:
        so = z.read("binaries/linux64/ref_tire.so")
    needed = max(int(v) for v in re.findall(rb"GLIBC_2\.(\d+)", so))
    assert f"glibc 2.{needed} or newer" in README, f"the binary needs glibc 2.{needed}"


def test_two_commands():
    section = README.split("## The two commands", 1)[1].split("\n## ", 1)[0]
    commands = re.findall(r"^    (\S.*)$", section, re.M)
    assert commands == ["bash scripts/main-job.sh", "bash scripts/test.sh"]
