"""The ride study (reftire.ride_study, scripts/ride_study.py, docs/ride.md): the half-car system
files, two instances of the road tire in one process, the arguments and the exit status, the
cluster against --serial (the script's LocalCluster, and docs/ride.md's scheduler and two workers
started as commands), a worker killed while it executes a run, and plausibility (body modes from
the car's parameters, a_w on a class C road).

The studies here are short (30 m roads, 2 speeds, 2 classes, 2 tires and a file that is not a tire
parameter file): about 5 s each on one core.
"""

from __future__ import annotations

import os
import re
import shlex
import signal
import socket
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from reftire import half_car_system as hs
from reftire import ride
from reftire import ride_study as rs
from reftire.fmu import half_car_description, road_tire_description

# REF_TIRE_FMU_DIR: the directory with half_car.fmu and ref_tire_road.fmu (default target/fmu).
FMU_DIR = Path(os.environ.get("REF_TIRE_FMU_DIR", ROOT / "target" / "fmu"))
CLI = Path(os.environ.get("REF_TIRE_CLI", rs.CLI))
PARAMS = ROOT / "params"
STUDY = ["--speeds", "20,30", "--classes", "B,C", "--length", "30", "--quiet",
         "--variants", str(PARAMS / "195-70R14-published.json"), str(PARAMS / "195-70R14-identified.json"),
         str(PARAMS / "table2-measured.json")]


@pytest.fixture(scope="module")
def fmus() -> tuple[Path, Path]:
    for model, name in (("half-car", hs.CAR_FMU), ("ref-tire-road", hs.TIRE_FMU)):
        if not (FMU_DIR / name).exists():
            proc = subprocess.run(["cargo", "run", "--release", "-q", "-p", "fmu-build", "--", "--model", model],
                                  cwd=ROOT, capture_output=True, text=True)
            assert proc.returncode == 0, f"fmu-build --model {model} failed:\n{proc.stdout}\n{proc.stderr}"
    return FMU_DIR / hs.CAR_FMU, FMU_DIR / hs.TIRE_FMU


@pytest.fixture(scope="module")
def cli() -> Path:
    return rs.cli_binary(CLI)


def study_args(out: Path, *extra: str) -> list[str]:
    return [*STUDY, "--fmu-dir", str(FMU_DIR), "--cli", str(CLI), "--out", str(out), *extra]


@pytest.fixture(scope="module")
def serial(fmus, cli, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("serial")
    # 1: the four runs of table2-measured.json fail (test_serial_table_is_complete_and_names_failures).
    assert rs.main(study_args(out, "--serial", "--no-plots")) == 1
    return out


def rows(path: Path) -> list[dict]:
    import csv

    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# --------------------------------------------------------------------------------------------
# The system files


def test_system_files_are_current():
    assert hs.SYSTEM.stale() == [], "systems/half-car is stale: run scripts/half_car_system.py"


def test_every_input_is_connected_and_both_tires_are_one_fmu():
    comps = hs.SYSTEM.components
    assert comps["front"][0] == comps["rear"][0] == hs.TIRE_FMU
    inputs = {name: {cb for _, (b, cb) in hs.CONNECTIONS if b == name} for name in comps}
    # wheel.torque and wheel.brake drive a free spin (wheel.spin = 2); the system's tires have their
    # spin prescribed by omega (the car's wheel.omega), which the defaults keep.
    free_spin_inputs = {"wheel.torque", "wheel.brake"}
    tire_inputs = {n for n, v in road_tire_description().variables.items() if v.causality == "input"}
    assert free_spin_inputs <= tire_inputs
    tire_inputs -= free_spin_inputs
    car_inputs = {n for n, v in half_car_description().variables.items() if v.causality == "input"}
    assert inputs["front"] == inputs["rear"] == tire_inputs
    assert inputs["car"] == car_inputs
    for axle in hs.AXLES:  # each tire on its own axle
        # The hub motion, and for the initialization exchange the static axle force.
        assert {ca for (a, ca), (b, _) in hs.CONNECTIONS if a == "car" and b == axle} == {
            f"{axle}.{s}" for s in (*ride.hub_outputs(1), "wheel.omega", "init.Fz")}
        assert ((axle, "axle.Fz"), ("car", f"{axle}.axle.Fz")) in hs.CONNECTIONS
        assert ((axle, "init.hub.z"), ("car", f"{axle}.init.hub.z")) in hs.CONNECTIONS
        # Second order: the car extrapolates, and the tire's hub.az is the car's mid-step value.
        assert (("car", f"{axle}.hub.az_mid"), (axle, "hub.az")) in hs.CONNECTIONS
    assert comps["car"][1]["axle.extrapolation"] == ("Integer", 1)
    assert ride.hub_outputs(0) == hs.HUB_SIGNALS


def test_the_ssp_holds_the_tire_fmu_once(fmus, tmp_path):
    ssp, osp_dir = hs.SYSTEM.pack(FMU_DIR, ssp=tmp_path / "half_car.ssp", osp_dir=tmp_path / "osp")
    with zipfile.ZipFile(ssp) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/half_car.fmu", "resources/ref_tire_road.fmu"]
    assert sorted(p.name for p in osp_dir.iterdir()) == ["OspSystemStructure.xml", "half_car.fmu", "ref_tire_road.fmu"]


LIBCOSIM_REST = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
log_output_level(CosimLogLevel.WARNING)
ex = CosimExecution.from_osp_config_file(sys.argv[1])
car = ex.slave_index_from_instance_name("car")
ref = {v.name.decode(): v.reference for v in ex.slave_variables(car)}
obs = CosimObserver.create_last_value()
ex.add_observer(obs)
worst = [0.0, 0.0]
for k in range(400):
    assert ex.step()
    seat, fz = obs.last_real_values(car, [ref["seat.az"], ref["front.axle.Fz"]])
    worst = [max(worst[0], abs(seat)), max(worst[1], abs(fz - 3598.3161543973474))]
print(*worst)
"""


def test_libcosim_runs_the_committed_system_at_rest(fmus, tmp_path):
    """The OSP file as committed (flat road, 20 m/s, H = 1e-3 s) in libcosim for 0.4 s: the two
    tire instances start on the static equilibrium and the car stays at rest. The seat moves by the rolling tire's
    start transient only, 1.3e-3 m/s^2 at 20 m/s in the fmpy master (test_a_run_starts_at_rest); the
    front axle force stays within 2 N of the static 3598.3 N (the rolling tire's start offset is
    1.2 N). libcosim aborts its process on an initialization error: a subprocess."""
    _, osp_dir = hs.SYSTEM.pack(FMU_DIR, ssp=tmp_path / "half_car.ssp", osp_dir=tmp_path / "osp")
    proc = subprocess.run([sys.executable, "-c", LIBCOSIM_REST, str(osp_dir)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    seat, fz = (float(x) for x in proc.stdout.split()[-2:])
    print("libcosim at rest", seat, fz)
    assert seat < 5e-3 and fz < 2.0, (seat, fz)


# --------------------------------------------------------------------------------------------
# The start


def test_static_deflections_are_the_tires(fmus):
    """The committed deflections give the car's static axle forces through the tire FMU: they are
    the secant solution to 1e-8 N, and 1e-6 N is 4e-12 m at the tire's 274 kN/m."""
    car, tire = fmus
    fz0 = ride.static_axle_forces(car)
    for axle in hs.AXLES:
        assert abs(ride.settled_axle_force(tire, hs.STATIC_DEFLECTION[axle]) - fz0[axle]) < 1e-6
        assert abs(ride.static_deflection(tire, fz0[axle]) - hs.STATIC_DEFLECTION[axle]) < 1e-11


def test_a_run_starts_at_rest(fmus):
    """1 s on the flat road at 30 m/s, the fastest of the default grid. The rolling tire settles
    from its standing equilibrium (its axle force is 2.7 N off at 30 m/s): measured a_w 4.8e-4
    m/s^2. Allowed 1e-3 m/s^2, under 1 % of the smallest a_w of the default grid (class A at 10
    m/s, 0.16 m/s^2), so the start does not show in the metrics."""
    car, tire = fmus
    r = ride.run(ride.RideSetup(car, tire, 30.0, "", hs.STEP, 1.0), hs.components(speed=30.0))
    from reftire import comfort

    assert comfort.rms(r["time"], comfort.weight(r["seat_az"], 1.0 / hs.STEP)) < 1e-3


# --------------------------------------------------------------------------------------------
# 1. Two instances of the tire in one process are independent


def test_two_tire_instances_are_independent(fmus, cli, tmp_path):
    """The coupled run (car + front + rear in this process, class C road, 0.4 s: the front wheel on
    the road from 0.25 s) against each tire alone, a fresh single instance driven by the inputs the
    coupled run gave it: every output at every communication point equal, bit for bit (the same
    inputs through the same code must give the same doubles; any shared state would show)."""
    car, tire = fmus
    text, _ = rs.make_road(cli, "C", 30.0, 0.05, 1, rs.LEAD_IN, tmp_path)
    road = tmp_path / "road.csv"
    road.write_text(text)
    comps = hs.components(speed=20.0, road_file=str(road))
    coupled = ride.run(ride.RideSetup(car, tire, 20.0, str(road), hs.STEP, 0.4), comps, record_inputs=True)
    n = len(coupled["time"]) - 1
    assert np.max(np.abs(coupled["front.axle.Fz"] - coupled["rear.axle.Fz"])) > 100.0  # different loads and roads
    for axle in hs.AXLES:
        alone = ride.Instance(tire, f"{axle}-alone")
        try:
            s = alone.slave
            alone.set({k: v for k, v in comps[axle][1].items() if k not in ride.TIRE_INPUTS})
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.setReal(alone.refs(ride.TIRE_INPUTS), list(coupled[f"{axle}.init_inputs"]))
            s.exitInitializationMode()
            ins = np.column_stack([coupled[f"{axle}.{name}"] for name in ride.TIRE_INPUTS])
            outs = alone.refs(ride.TIRE_OUTPUTS)
            got = np.empty((n + 1, len(outs)))
            got[0] = s.getReal(outs)
            for k in range(n):
                s.setReal(alone.refs(ride.TIRE_INPUTS), list(ins[k]))
                s.doStep(k * hs.STEP, hs.STEP)
                got[k + 1] = s.getReal(outs)
        finally:
            alone.free()
        for j, name in enumerate(ride.TIRE_OUTPUTS):
            np.testing.assert_array_equal(got[:, j], coupled[f"{axle}.{name}"], err_msg=f"{axle}.{name}")


# --------------------------------------------------------------------------------------------
# 2. The cluster gives the table of --serial; failures are rows


def test_serial_table_is_complete_and_names_failures(serial):
    table = rows(serial / "ride.csv")
    assert len(table) == 2 * 2 * 3
    assert [(r["speed"], r["road_class"], r["variant"]) for r in table] == [
        (v, c, t) for v in ("20.0", "30.0") for c in "BC"
        for t in ("195-70R14-published", "195-70R14-identified", "table2-measured")]
    for r in table:
        if r["variant"] == "table2-measured":  # a measured-frequency file, not a tire parameter file
            assert "table2-measured.json" in r["error"] and "ring: missing" in r["error"], r
            assert r["wk_rms"] == ""
        else:
            assert r["error"] == "", r
            assert float(r["wk_rms"]) > 0 and float(r["peak_axle_Fz_front"]) > 3598.3
    names = sorted(p.name for p in (serial / "runs").iterdir())
    assert len(names) == 8 and names[0] == "v20_B_195-70R14-identified_s1.csv"
    series = rs_read(serial / "runs" / names[0])
    assert list(series) == ["time", *ride.SERIES]


def rs_read(path: Path) -> dict[str, np.ndarray]:
    from reftire.fmu import read_csv

    return read_csv(path)


def test_a_two_worker_cluster_gives_the_serial_table_bit_for_bit(serial, tmp_path):
    """The script as a user runs it: its own LocalCluster of two worker processes. Four of its
    twelve runs fail (a measured-frequency file): the exit status is 1 and stderr says how many."""
    out = tmp_path / "cluster"
    cmd = [sys.executable, str(ROOT / "scripts" / "ride_study.py"), *study_args(out, "--workers", "2")]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "ride_study: 4 of 12 runs failed" in proc.stderr, proc.stderr
    assert (out / "ride.csv").read_bytes() == (serial / "ride.csv").read_bytes()
    for name in ("ride_wk_rms.png", "ride_psd.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for p in (serial / "runs").iterdir():
        assert (out / "runs" / p.name).read_bytes() == p.read_bytes(), p.name


# --------------------------------------------------------------------------------------------
# 3. The arguments and the exit status


@pytest.mark.parametrize("bad", [
    ["--classes", "Z"],  # ISO 8608 has A to H
    ["--classes", "B,b"],  # the same class twice
    ["--step", "0.1"],  # the Wk and We filters need more than 200 samples a second
    ["--step", "0.005"],  # 200 Hz exactly: not above it
    ["--speeds", "20,-1"],
    ["--length", "0"],
    ["--workers", "0"],
])
def test_bad_arguments_are_refused_before_anything_runs(bad, tmp_path, capsys):
    """argparse refuses them (exit 2, the argument named): no output directory, no road, no run."""
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as e:
        rs.main(study_args(out, "--serial", *bad))
    assert e.value.code == 2
    assert f"argument {bad[0]}" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("bad, message", [
    (["--length", "0.04"], "--length 0.04 m must exceed --spacing 0.05 m"),
    (["--variants", "params/no-such-tire.json"], "no such file: params/no-such-tire.json"),
])
def test_inconsistent_arguments_are_refused_before_anything_runs(bad, message, fmus, tmp_path):
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as e:
        rs.main([*study_args(out, "--serial"), *bad])
    assert message in str(e.value.code)
    assert not out.exists()


def test_a_scheduler_that_cannot_be_reached_is_named():
    """No scheduler on the port: the study stops with the address (2 s here; 60 s by default)."""
    address = f"tcp://127.0.0.1:{free_port()}"
    with pytest.raises(SystemExit) as e:
        rs.connect(address, timeout=2)
    assert f"--scheduler {address}: cannot connect" in str(e.value.code)


def test_the_default_output_is_not_the_main_jobs():
    """The main job writes results/ride/ with --out; a study without --out writes elsewhere."""
    out = rs.parser().parse_args([]).out.resolve()
    assert not out.is_relative_to(ROOT / "results"), out


# --------------------------------------------------------------------------------------------
# 4. docs/ride.md's cluster: a scheduler and two workers as commands, the study against them


def documented_commands(port: int) -> list[list[str]]:
    """The shell lines of docs/ride.md's cluster block (the one with `dask scheduler`), each split
    as the shell does, with the documented port 8786 replaced by `port`; the trailing `&` gone."""
    text = (ROOT / "docs" / "ride.md").read_text()
    blocks = [b for b in re.findall(r"```sh\n(.*?)```", text, re.S) if "dask scheduler" in b]
    assert len(blocks) == 1, "docs/ride.md: no single block with the cluster commands"
    commands = []
    for line in blocks[0].splitlines():
        words = shlex.split(line, comments=True)
        if words:
            words = words[:-1] if words[-1] == "&" else words
            commands.append([w.replace("8786", str(port)) for w in words])
    assert [c[:2] for c in commands] == [[".venv/bin/dask", "scheduler"], [".venv/bin/dask", "worker"],
                                         [".venv/bin/dask", "worker"], [".venv/bin/python", "scripts/ride_study.py"]]
    return commands


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def study_command(command: list[str], out: Path) -> list[str]:
    """The documented study command writing into `out`, and with this run's FMUs and tool where
    REF_TIRE_FMU_DIR and REF_TIRE_CLI move them away from the defaults it relies on."""
    cmd = list(command)
    cmd[cmd.index("--out") + 1] = str(out)
    if FMU_DIR.resolve() != hs.FMU_DIR.resolve():
        cmd += ["--fmu-dir", str(FMU_DIR)]
    if CLI.resolve() != rs.CLI.resolve():
        cmd += ["--cli", str(CLI)]
    return cmd


class Processes:
    """Processes started here, each in a session of its own, and stopped by their ids: SIGTERM to
    the process (a worker's nanny then stops its worker), SIGKILL to its process group (the nanny's
    worker is in it) if it has not ended in 20 s."""

    def __init__(self, logs: Path):
        self.logs = logs
        self.started: list[subprocess.Popen] = []

    def start(self, cmd: list[str], name: str) -> subprocess.Popen:
        log = open(self.logs / f"{name}.log", "w")
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=True)
        log.close()
        self.started.append(proc)
        return proc

    def log(self) -> str:
        return "".join(f"--- {p.name}\n{p.read_text()[-3000:]}" for p in sorted(self.logs.glob("*.log")))

    def stop(self) -> None:
        """The ones started after the first (the workers) together, then the first (the
        scheduler): a worker told to close by its nanny and its scheduler at once can hang."""
        for batch in (self.started[1:], self.started[:1]):
            for proc in batch:
                if proc.poll() is None:
                    proc.send_signal(signal.SIGTERM)
            for proc in batch:
                try:
                    proc.wait(timeout=20)
                except subprocess.TimeoutExpired:  # its group (a nanny's worker is in it), not yet reaped
                    os.killpg(proc.pid, signal.SIGKILL)
                    proc.wait(timeout=20)


@pytest.fixture(scope="module")
def documented_cluster(fmus, cli, tmp_path_factory):
    """docs/ride.md's scheduler and two workers, started as documented on a free port; after the
    module's tests every process is stopped by its id, and it is checked that none is left."""
    from dask.distributed import Client

    port = free_port()
    commands = documented_commands(port)
    procs = Processes(tmp_path_factory.mktemp("cluster-logs"))
    client = None
    worker_pids: set[int] = set()
    try:
        procs.start(commands[0], "scheduler")
        client = Client(f"tcp://127.0.0.1:{port}", timeout=60)
        procs.start(commands[1], "worker-1")
        procs.start(commands[2], "worker-2")
        client.wait_for_workers(2, timeout=120)
        yield {"port": port, "commands": commands, "client": client, "procs": procs, "worker_pids": worker_pids}
    finally:
        if client is not None:
            worker_pids.update(client.run(os.getpid).values())
            client.close()
        procs.stop()
        left = [pid for pid in worker_pids | {p.pid for p in procs.started} if alive(pid)]
        assert not left, f"processes left running: {left}"


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie (ended, its parent not yet told) counts as ended.
    try:
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


@pytest.fixture(scope="module")
def documented_serial(documented_cluster, tmp_path_factory) -> Path:
    """The documented study command with --serial in place of --scheduler ADDRESS."""
    command = documented_cluster["commands"][3]
    i = command.index("--scheduler")
    out = tmp_path_factory.mktemp("documented-serial")
    cmd = study_command([*command[:i], "--serial", *command[i + 2:]], out)
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out


def test_the_documented_cluster_gives_the_serial_table_bit_for_bit(documented_cluster, documented_serial, tmp_path):
    """docs/ride.md's study command against its scheduler and two workers: the scheduler and the
    workers unpickle reftire.ride_study's tasks from the venv's package (no PYTHONPATH). Every run
    succeeds (exit 0), both workers ran some, and ride.csv is --serial's, bit for bit."""
    client = documented_cluster["client"]
    client.get_task_stream()  # starts the scheduler's task-stream record
    start = time.time()
    cmd = study_command(documented_cluster["commands"][3], tmp_path / "cluster")
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr + documented_cluster["procs"].log()
    assert (tmp_path / "cluster" / "ride.csv").read_bytes() == (documented_serial / "ride.csv").read_bytes()
    stream = [t for t in client.get_task_stream(start=start) if str(t["key"]).startswith("ride-")]
    assert len(stream) == 4 and len({t["worker"] for t in stream}) == 2, stream


def test_a_worker_killed_while_it_executes_a_run_leaves_the_table_complete(documented_cluster, documented_serial,
                                                                          tmp_path):
    """The documented study command; as soon as a worker is executing a run (the worker's own
    state: the task is in its executing set, not merely assigned to it), that worker's process is
    killed (SIGKILL). The scheduler gives the run to another worker (the nanny restarts the dead
    one): the task stream shows that run computed after the kill on a worker other than the dead
    one, the study exits 0 and its ride.csv is --serial's, bit for bit."""
    client = documented_cluster["client"]
    pids = client.run(os.getpid)
    documented_cluster["worker_pids"].update(pids.values())
    client.get_task_stream()
    start = time.time()
    cmd = study_command(documented_cluster["commands"][3], tmp_path / "killed")
    study = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             start_new_session=True)
    killed = None
    try:
        def executing(dask_worker=None):
            return [str(ts.key) for ts in dask_worker.state.executing]

        deadline = time.time() + 120
        while killed is None and study.poll() is None and time.time() < deadline:
            for worker, keys in client.run(executing).items():
                runs = [k for k in keys if k.startswith("ride-")]
                if runs and worker in pids:
                    os.kill(pids[worker], signal.SIGKILL)
                    killed = {"worker": worker, "key": runs[0], "pid": pids[worker], "at": time.time()}
                    break
            time.sleep(0.01)
        output, _ = study.communicate(timeout=300)
    finally:
        if study.poll() is None:
            os.killpg(study.pid, signal.SIGKILL)
            study.wait(timeout=20)
    assert killed, "no worker was seen executing a run"
    print("killed", killed)
    assert study.returncode == 0, output + documented_cluster["procs"].log()
    assert not alive(killed["pid"])
    again = [t for t in client.get_task_stream(start=start) if t["key"] == killed["key"]]
    assert any(t["worker"] != killed["worker"] and t["status"] == "OK"
               and min(s["start"] for s in t["startstops"]) >= killed["at"] for t in again), (killed, again)
    assert (tmp_path / "killed" / "ride.csv").read_bytes() == (documented_serial / "ride.csv").read_bytes()
    client.wait_for_workers(2, timeout=120)  # the nanny's new worker
    documented_cluster["worker_pids"].update(client.run(os.getpid).values())


# --------------------------------------------------------------------------------------------
# 5. Plausibility


def four_dof_frequencies(kt: dict[str, float]) -> np.ndarray:
    """Undamped frequencies [Hz] of the half car's 4-DOF model (docs/half-car.md, "Natural
    frequencies") from the FMU's parameters, on tires of vertical stiffness kt [N/m] per axle;
    the hubs carry the tire's ring (it moves with the hub below its own 80 Hz modes)."""
    p = {n: half_car_description().start(n) for n in (
        "body.m", "body.Iy", "body.a", "body.b", "front.suspension.k", "rear.suspension.k", "front.hub.m",
        "rear.hub.m", "ring.m")}
    a, b, kf, kr = p["body.a"], p["body.b"], p["front.suspension.k"], p["rear.suspension.k"]
    k = np.array([
        [kf + kr, -a * kf + b * kr, -kf, -kr],
        [-a * kf + b * kr, a * a * kf + b * b * kr, a * kf, -b * kr],
        [-kf, a * kf, kf + kt["front"], 0.0],
        [-kr, -b * kr, 0.0, kr + kt["rear"]],
    ])
    m = np.diag([p["body.m"], p["body.Iy"], p["front.hub.m"] + p["ring.m"], p["rear.hub.m"] + p["ring.m"]])
    return np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(m, k)).real)) / (2 * np.pi)


def spectral_peaks(t: np.ndarray, y: np.ndarray, lo: float, hi: float, count: int) -> list[float]:
    """The `count` highest local maxima [Hz] in [lo, hi] of the Hann-windowed spectrum of y,
    zero-padded 16 times (bins of 1/(16 T))."""
    y = y - y.mean()
    n = 16 * len(y)
    spec = np.abs(np.fft.rfft(y * np.hanning(len(y)), n))
    f = np.fft.rfftfreq(n, t[1] - t[0])
    idx = [i for i in range(1, len(f) - 1) if lo <= f[i] <= hi and spec[i] > spec[i - 1] and spec[i] > spec[i + 1]]
    return sorted(f[i] for i in sorted(idx, key=lambda i: -spec[i])[:count])


def test_body_modes_come_out_of_the_car_parameters(fmus, tmp_path):
    """The coupled FMUs with the suspension dampers off ring freely after a 10 mm (1 - cos) bump
    1 m long (10 m/s). The two spectral peaks of body.z and body.pitch below 2 Hz are bounce and
    pitch; they are the 4-DOF model's from the car's parameters, with the road tire's tangent
    stiffness at its static deflection measured through the FMU (274 kN/m: at both loads the same
    17 tread points are in contact, so the force is linear there). Measured 1.2072 / 1.4243 Hz
    against 1.2076 / 1.4236 Hz. Allowed 0.5 %: 10 times the measured difference, and far below
    what a wrong mass, spring or stiffness moves them (a 5 % spring is 2.5 %); the peaks' bins are
    0.003 Hz. The bounce lies in the 1-1.5 Hz comfort band and the pitch/bounce ratio within
    Olley's 1.2 (docs/half-car.md, "Targets")."""
    car, tire = fmus
    kt = {}
    for axle, d in hs.STATIC_DEFLECTION.items():
        kt[axle] = (ride.settled_axle_force(tire, d + 1e-4) - ride.settled_axle_force(tire, d - 1e-4)) / 2e-4
    bounce, pitch, *_ = four_dof_frequencies(kt)
    x = np.arange(0.0, 60.0, 0.02)
    z = np.where((x > 4.0) & (x < 5.0), 0.005 * (1.0 - np.cos(2.0 * np.pi * (x - 4.0))), 0.0)
    road = tmp_path / "bump.csv"
    road.write_text("x,z\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(x, z)))
    comps = hs.components(speed=10.0, road_file=str(road))
    for axle in hs.AXLES:
        comps["car"][1][f"{axle}.suspension.c"] = ("Real", 0.0)
    r = ride.run(ride.RideSetup(car, tire, 10.0, str(road), hs.STEP, 20.0), comps,
                 car_outputs=["body.z", "body.pitch"])
    keep = r["time"] > 1.0  # both wheels past the bump (the rear at 0.65 s)
    for name in ("car.body.z", "car.body.pitch"):
        found = spectral_peaks(r["time"][keep], r[name][keep], 0.8, 2.0, 2)
        assert abs(found[0] / bounce - 1) < 5e-3 and abs(found[1] / pitch - 1) < 5e-3, (name, found, bounce, pitch)
    assert 1.0 < bounce < 1.5 and 1.0 < pitch / bounce < 1.2


def test_weighted_rms_on_a_class_c_road_is_a_passenger_cars(serial):
    """a_w (Wk, seat vertical) at 20 m/s against published figures (docs/ride.md, "Measured
    figures"). Measured cars: "The mean vibration total value on the seat ranged from 0.3 to 0.5
    m/s2" (the survey in doi:10.1177/09574565261444069; ISO 2631-1 total value on the seat's
    cushion). Real roads are ISO 8608 classes A (typical) to C (low-quality 2nd and 3rd class
    roads; Múčka 2018, J. Test. Eval. 46:405-418). So class B, between them, must give a_w inside
    0.3-0.5 m/s^2 (measured 0.40 on the 30 m road here, 0.49 on 200 m), and class C, the rough
    end, more than their 0.5; below 1.6, the upper end of ISO 2631-1:1997 Annex C.2.3
    'uncomfortable' (measured 0.81 on 30 m, 0.97 on 200 m). The bounds are the cited figures as
    they stand: vertical only (below a total value) and no cushion (which takes off part of the
    10-20 Hz wheel hop, half of a_w here) pull opposite ways, by amounts not known here. And a
    class C road is a class B road of the same seed twice as high (ISO 8608: G_d four times): the
    car and tire are linear but for the tread's contact set, so a_w doubles; measured 1.998 and
    1.970 (20 and 30 m/s), allowed 2 %."""
    table = {(r["speed"], r["road_class"], r["variant"]): r for r in rows(serial / "ride.csv")}
    for variant in ("195-70R14-published", "195-70R14-identified"):
        b = float(table[("20.0", "B", variant)]["wk_rms"])
        assert 0.3 < b < 0.5, (variant, b)
        c = float(table[("20.0", "C", variant)]["wk_rms"])
        assert 0.5 < c < 1.6, (variant, c)
        for v in ("20.0", "30.0"):
            ratio = float(table[(v, "C", variant)]["wk_rms"]) / float(table[(v, "B", variant)]["wk_rms"])
            assert abs(ratio - 2.0) < 0.04, (v, variant, ratio)
