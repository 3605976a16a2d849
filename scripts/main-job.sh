#!/usr/bin/env bash
# The main job, on a fresh machine: set-up (Debian's libclang-dev, the pinned Python venv), the
# FMU, the physics core's reference example, and the paper's cases run through the FMU with fmpy.
# Writes results/ (one CSV and one PNG per figure, table2.csv, mode_convergence.*, summary.json).
# Then the cleat run: the tire FMU on the quarter-car FMU in libcosim (systems/quarter-car), into
# results/cosim/ (cleat.csv, cleat_forces.png, cleat_deflection.png, cleat_summary.json), and the
# road-mode cleat run: the road-mode tire FMU on the quarter car in road mode at H = 1 ms
# (systems/quarter-car-road) beside the point contact at 1e-4 s, into results/road/
# (road_cleat.csv, point_cleat.csv, road_cleat_forces.png, road_cleat_motion.png,
# road_cleat_summary.json), and the enveloping runs: the road-mode tire rolled at 1 m/s over a
# bevelled plank, a sharp one and a 50 mm step, the last two beside the point-contact quarter car,
# into results/road/ (enveloping.csv, enveloping_plank.png, enveloping_plank_sharp.png,
# enveloping_step.png, enveloping_summary.json).
# Then a small ride study: the half car on two road-mode tires over ISO 8608 roads, on a local
# dask cluster of two workers, into results/ride/ (ride.csv, runs/, ride_wk_rms.png, ride_psd.png).
# Extra arguments go to scripts/paper_cases.py, e.g. `--docs docs/figures` (the figures of
# docs/validation.md) or `--smoke` (0.02 s instead of 0.2 s).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0

echo "== main job: set-up"
bash scripts/setup.sh

echo "== main job: building the FMU (cargo run --release -p fmu-build)"
fmu=$(cargo run --release -q -p fmu-build | tail -n 1)
if [ ! -f "$fmu" ]; then
  echo "main job: fmu-build did not print the path of an FMU (got '$fmu')" >&2
  exit 1
fi
echo "FMU: $fmu"

echo "== main job: building the physics core's reference example"
cargo build --release -q --example reference

echo "== main job: the paper's cases through fmpy"
.venv/bin/python scripts/paper_cases.py --out results/ --fmu "$fmu" --reference target/release/examples/reference "$@"

echo "== main job: the quarter-car and road-tire FMUs and the system files (target/ssp/, target/osp/)"
cargo run --release -q -p fmu-build -- --model quarter-car >/dev/null
cargo run --release -q -p fmu-build -- --model ref-tire-road >/dev/null
cargo build --release -q --example cosim_reference --example road_cosim_reference
.venv/bin/python scripts/cosim_system.py --pack

echo "== main job: the cleat run through libcosim"
.venv/bin/python scripts/cleat_run.py --out results/cosim --reference target/release/examples/cosim_reference

echo "== main job: the road-mode cleat run through libcosim, beside the point contact"
.venv/bin/python scripts/road_cleat_run.py --out results/road --reference target/release/examples/road_cosim_reference

echo "== main job: enveloping: the road-mode tire over a bevelled and a sharp plank and a 50 mm step, beside the point contact"
.venv/bin/python scripts/enveloping_run.py --out results/road

echo "== main job: flat-road statics of the road-mode tire (force, stiffness and contact length against the load)"
.venv/bin/python scripts/road_statics.py --out results/road

echo "== main job: the ride study (half car, two road-mode tires; results/ride/)"
cargo run --release -q -p fmu-build -- --model half-car >/dev/null
cargo build --release -q -p ref-tire-cli
.venv/bin/python scripts/half_car_system.py --pack
.venv/bin/python scripts/ride_study.py --speeds 15,25 --classes B,C --length 60 --out results/ride \
  --variants params/195-70R14-published.json params/195-70R14-identified.json

echo "== main job: done in ${SECONDS} s; results in results/"
