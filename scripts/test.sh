#!/usr/bin/env bash
# Runs every test: formatting and lints, the Rust tests (physics, FMI layer, generated files), the
# Python tests that drive the built FMUs through fmpy and libcosimpy, the FMI call fuzzer under
# AddressSanitizer and the fmpy runs under valgrind. Each phase prints its time; a table of them
# closes the run.
#
#   bash scripts/test.sh            everything (what CI runs)
#   bash scripts/test.sh --quick    the Rust tests and the Python tests against the built FMUs:
#                                   no lints, no fuzz, no valgrind
#
# One optimized build serves everything: the Rust tests run in the release profile
# (`cargo test --release`), so the test binaries, the examples the Python tests use and the FMUs'
# describe binaries share one set of compiled dependencies. The FMI layer's debug assertions
# still run, under AddressSanitizer, in the fuzz phase (scripts/asan-fuzz.sh: the test profile).
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  *) echo "usage: bash scripts/test.sh [--quick]" >&2; exit 2 ;;
esac

phases=()
run_started=$SECONDS
# phase NAME COMMAND...: runs the command, prints its time, and records it for the closing table.
phase() {
  local name=$1 started=$SECONDS
  shift
  echo "== test.sh: $name"
  "$@"
  phases+=("$(printf '%-12s %5d s' "$name" $((SECONDS - started)))")
  echo "== test.sh: $name done in $((SECONDS - started)) s"
}

python_tests() {
  # Two workers (pytest-xdist): the tests are independent, and most of them wait on one FMU run.
  .venv/bin/python -m pytest -q -n 2 tests/python
}

phase setup bash scripts/setup.sh
phase fmt cargo fmt --all -- --check
if [ "$quick" = 0 ]; then
  phase clippy cargo clippy --workspace --all-targets -- -D warnings
fi
# The test binaries, the examples (the Python tests' references) and the binaries, in release.
phase build cargo test --workspace --release --no-run -q
# The FMUs: fmu-build/tests/ and the Python tests load target/fmu/*.fmu.
phase fmus cargo run --release -q -p fmu-build -- --model ref-tire --model quarter-car --model ref-tire-road \
  --model half-car
phase rust-tests cargo test --workspace --release
phase python-tests python_tests
if [ "$quick" = 0 ]; then
  # Reliability (docs/reliability.md): the FMI call fuzzer under AddressSanitizer for 60 s (its own
  # build in target/asan), and the paper's case and the road tire's cleat run through fmpy under
  # valgrind memcheck.
  phase asan-fuzz bash scripts/asan-fuzz.sh
  phase valgrind bash scripts/valgrind-fmpy.sh
fi

echo "== test.sh: all passed in $((SECONDS - run_started)) s"
printf '   %s\n' "${phases[@]}"
