#!/usr/bin/env python3
"""Runs the FMU in libcosim (DNV's co-simulation master, the Open Simulation Platform's) through
libcosimpy, and writes the outputs at every communication point as CSV.

    .venv/bin/python scripts/cosim_run.py FMU OUT.csv [--stop 0.05] [--step 1e-4] [--set name=value ...]

Times in libcosim are int64 nanoseconds: a step of 1e-4 s is 100000 ns. libcosim aborts the whole
process when an FMU returns fmi2Error during initialization, so callers (the tests) run this script
in a subprocess. Values given with --set are start values: ints for Integer variables,
true/false for Boolean ones, floats otherwise.
"""

from __future__ import annotations

import argparse
import csv
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

OUTPUTS = ["axle.Fx", "axle.Fz", "axle.My", "contact.w", "contact.v", "contact.dw"] + [
    f"ring.w[{k}]" for k in range(1, 73)
]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu")
    ap.add_argument("out")
    ap.add_argument("--stop", type=float, default=0.05)
    ap.add_argument("--step", type=float, default=1e-4)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--log", default="WARNING", choices=[lv.name for lv in CosimLogLevel])
    args = ap.parse_args(argv)
    log_output_level(CosimLogLevel[args.log])

    step_ns = round(args.step * 1e9)
    steps = round(args.stop * 1e9) // step_ns
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = CosimLocalSlave(fmu_path=args.fmu, instance_name="tire")
    index = execution.add_local_slave(local_slave=slave)
    if index < 0:
        print("cosim_run: libcosim could not load the FMU", file=sys.stderr)
        return 1
    variables = {v.name.decode(): v for v in execution.slave_variables(index)}

    for item in args.set:
        name, _, text = item.partition("=")
        v = variables[name]
        vtype = CosimVariableType(v.type)
        if vtype == CosimVariableType.INTEGER:
            ok = execution.integer_initial_value(index, v.reference, int(text))
        elif vtype == CosimVariableType.BOOLEAN:
            ok = execution.boolean_initial_value(index, v.reference, text.lower() in ("1", "true"))
        else:
            ok = execution.real_initial_value(index, v.reference, float(text))
        if not ok:
            print(f"cosim_run: could not set {name} = {text}", file=sys.stderr)
            return 1

    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    refs = [variables[n].reference for n in OUTPUTS]
    with open(args.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + OUTPUTS)
        for i in range(1, steps + 1):
            if not execution.step():
                print(f"cosim_run: step {i} failed", file=sys.stderr)
                return 1
            t = execution.status().current_time * 1e-9
            w.writerow([repr(t)] + [repr(x) for x in observer.last_real_values(index, refs)])
    print(f"cosim_run: {steps} steps of {step_ns} ns written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
