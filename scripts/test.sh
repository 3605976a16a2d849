#!/usr/bin/env bash
# Runs every test: formatting and lints, the Rust tests (physics, FMI layer, generated files),
# and the Python tests that drive the built FMU through fmpy and libcosimpy.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
# The FMU first: tests/fmu_import.rs and the Python tests load target/fmu/ref_tire.fmu.
for model in ref-tire quarter-car ref-tire-road half-car; do
  cargo run --release -q -p fmu-build -- --model "$model" >/dev/null
done
# The physics core's outputs, which the Python tests compare the FMU with.
cargo build --release -q --example reference
# The quarter-car systems' references (monolithic, in-process masters), for tests/python.
cargo build --release -q --example cosim_reference --example road_cosim_reference
cargo test --workspace
if ls tests/python/test_*.py >/dev/null 2>&1; then
  .venv/bin/python -m pytest -q tests/python
fi
# Reliability (docs/reliability.md): the FMI call fuzzer under AddressSanitizer for 60 s (its own
# build in target/asan, about 6 minutes from scratch), and the paper's case and the road tire's
# cleat run through fmpy under valgrind memcheck (about 25 s).
bash scripts/asan-fuzz.sh
bash scripts/valgrind-fmpy.sh
