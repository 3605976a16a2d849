#!/usr/bin/env bash
# Runs an fmpy simulation of the paper's case through the built tire FMU, and one of the road-mode
# tire over the cleat, under valgrind memcheck, and fails if any memcheck error, or any definite
# or indirect leak, involves either FMU's binary.
#
# The case (Sec. 4.3/5.3): 10 kN at the bottom of a ring spinning at 200 rad/s, 30 modes, modal
# damping 0.1, steps of 1e-4 s; 0.01 s only, since valgrind runs about 50 times slower. Then, on
# a second instance, FMU states are taken, serialized, deserialized and restored, and a refused
# call (a NaN input) is made, so that the error paths run under memcheck too. The road-mode tire
# (ref_tire_road.fmu): 50 ms rolling over roads/cleat.csv at 60 rad/s in steps of 1 ms, then a
# second instance refuses a broken road file, takes a good one, steps, round-trips an FMU state
# and refuses a NaN input.
#
# Python itself reports errors and leaks under valgrind (its allocator, its modules), so the
# records are filtered to those with a frame in ref_tire.so or ref_tire_road.so;
# PYTHONMALLOC=malloc makes Python's own allocations visible to memcheck. fmpy's dlclose of the
# FMU is skipped (the library stays mapped until exit) so that memcheck can still name the FMU's
# frames when it reports leaks.
set -euo pipefail
cd "$(dirname "$0")/.."
fmu="${1:-target/fmu/ref_tire.fmu}"
road_fmu="${2:-target/fmu/ref_tire_road.fmu}"
python="${PYTHON:-.venv/bin/python}"
[ -f "$fmu" ] || cargo run --release -q -p fmu-build >/dev/null
[ -f "$road_fmu" ] || cargo run --release -q -p fmu-build -- --model ref-tire-road >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cat >"$work/case.py" <<'PY'
import math
import sys

import fmpy.fmi1
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

fmpy.fmi1.freeLibrary = lambda handle: None  # keep ref_tire.so mapped: memcheck names its frames


def steps_states_and_a_nan(slave, h, nan_input):
    """20 steps of h, an FMU state taken, serialized, deserialized and restored, and a NaN
    input refused; returns the time reached."""
    t = 0.0
    for _ in range(20):
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    state = slave.getFMUstate()
    copy = slave.deSerializeFMUstate(slave.serializeFMUstate(state))
    slave.setFMUstate(copy)
    slave.freeFMUstate(copy)
    slave.freeFMUstate(state)
    try:
        slave.setReal([nan_input], [float("nan")])
        raise SystemExit("a NaN input was accepted")
    except FMICallException:
        pass
    return t


path = sys.argv[1]
start = {"omega": 200.0, "contact.Fz": 1e4, "damping.zeta": 0.1, "modes": 30}
result = simulate_fmu(path, start_values=start, stop_time=0.01, output_interval=1e-4,
                      output=["axle.Fz", "axle.Fx", "contact.w", "ring.w[1]"])
assert len(result) >= 100 and all(math.isfinite(v) for row in result for v in row), result[-1]
print("paper case: %d rows, axle.Fz(0.01 s) = %.1f N" % (len(result), result["axle.Fz"][-1]))

md = read_model_description(path)
vr = {v.name: v.valueReference for v in md.modelVariables}
unzipped = extract(path)
slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="valgrind")
slave.instantiate()
slave.setupExperiment(startTime=0.0)
slave.enterInitializationMode()
slave.exitInitializationMode()
t = steps_states_and_a_nan(slave, 1e-4, vr["contact.Fz"])
try:
    slave.doStep(currentCommunicationPoint=t + 1.0, communicationStepSize=1e-4)
    raise SystemExit("a gap in time was accepted")
except FMICallException:
    pass
slave.doStep(currentCommunicationPoint=t, communicationStepSize=1e-4)
print("states and refused calls: axle.Fz = %.1f N" % slave.getReal([vr["axle.Fz"]])[0])
slave.terminate()
slave.freeInstance()

# The road-mode tire: rolling over the cleat (the hub moves on by its own hub.vx between steps).
road_path = sys.argv[2]
start = {"road.file": "roads/cleat.csv", "hub.x": 0.7, "hub.z": 0.266, "hub.vx": 17.0, "omega": 60.0}
result = simulate_fmu(road_path, start_values=start, stop_time=0.05, output_interval=1e-3,
                      output=["axle.Fz", "axle.Fx", "contact.Fz", "ring.w[1]"])
assert len(result) >= 50 and all(math.isfinite(v) for row in result for v in row), result[-1]
assert max(result["contact.Fz"]) > 5e3, max(result["contact.Fz"])
print("cleat run: %d rows, peak contact.Fz = %.1f N" % (len(result), max(result["contact.Fz"])))

md = read_model_description(road_path)
vr = {v.name: v.valueReference for v in md.modelVariables}
slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(road_path), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="valgrind-road")
slave.instantiate()
try:
    slave.setString([vr["road.file"]], ["road-tire-fmu/tests/roads/x_not_increasing.csv"])
    raise SystemExit("a broken road file was accepted")
except FMICallException:
    pass
slave.setString([vr["road.file"]], ["roads/plank.rdf"])
slave.setReal([vr["hub.x"], vr["hub.z"], vr["hub.vx"], vr["omega"]], [0.9, 0.266, 10.0, 35.0])
slave.setupExperiment(startTime=0.0)
slave.enterInitializationMode()
slave.exitInitializationMode()
t = steps_states_and_a_nan(slave, 1e-3, vr["hub.z"])
slave.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
print("road tire, states and refused calls: axle.Fz = %.1f N" % slave.getReal([vr["axle.Fz"]])[0])
slave.terminate()
slave.freeInstance()
PY

PYTHONMALLOC=malloc valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect \
  --num-callers=50 --xml=yes --xml-file="$work/memcheck.xml" "$python" "$work/case.py" "$fmu" "$road_fmu"

"$python" - "$work/memcheck.xml" <<'PY'
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
errors = root.findall("error")
ours = []
road = 0
for error in errors:
    frames = error.findall(".//frame")
    where = [(f.findtext("obj") or "") + (f.findtext("fn") or "") for f in frames]
    if any("ref_tire" in w for w in where):
        ours.append(error)
        road += any("ref_tire_road" in w for w in where)
for error in ours:
    what = error.findtext("kind"), error.findtext("what") or error.findtext("xwhat/text")
    stack = [f.findtext("fn") or f.findtext("obj") for f in error.findall(".//frame")][:12]
    print("memcheck:", *what, *stack, sep="\n  ")
print(f"valgrind-fmpy: {len(errors)} memcheck records in all (Python's own included), {len(ours)} in ref_tire "
      f"or ref_tire_road ({road} in ref_tire_road)")
sys.exit(1 if ours else 0)
PY
