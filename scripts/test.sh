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

# background NAME COMMAND...: starts the command while the next phases run, its output in
# target/test-logs/NAME.log; `finish NAME` waits for it, prints that log and its time, and fails
# as the command did. The tests leave cores idle (single-threaded tests, waits on subprocesses):
# the AddressSanitizer build and the valgrind runs take them.
declare -A jobs
background() {
  local name=$1
  shift
  mkdir -p target/test-logs
  echo "== test.sh: $name started in the background (target/test-logs/$name.log)"
  # A session of its own, so that a failed run can stop the job and every process it started.
  setsid bash -c 'SECONDS=0; "$@" && status=0 || status=$?; echo "== $0: $SECONDS s, exit status $status"; exit $status' \
    "$name" "$@" >"target/test-logs/$name.log" 2>&1 &
  jobs[$name]=$!
}
finish() {
  local status=0
  wait "${jobs[$1]}" || status=$?
  unset "jobs[$1]"
  cat "target/test-logs/$1.log"
  return $status
}
trap 'for pid in "${jobs[@]}"; do kill -- "-$pid" 2>/dev/null; done' EXIT

phase setup bash scripts/setup.sh
phase fmt cargo fmt --all -- --check
if [ "$quick" = 0 ]; then
  phase clippy cargo clippy --workspace --all-targets -- -D warnings
fi
# The FMUs first: fmu-build/tests/ and the Python tests load target/fmu/*.fmu. Their crates'
# cdylibs have no hash in their file names, so a build with other features (their describe
# binaries have none of the tests' dev-dependency features) overwrites the tests' build: built
# before it, the tests' build is the last and stays fresh.
phase fmus cargo run --release -q -p fmu-build -- --model ref-tire --model quarter-car --model ref-tire-road \
  --model half-car
# The test binaries, the examples (the Python tests' references) and the binaries, in release.
phase build cargo test --workspace --release --no-run -q
if [ "$quick" = 0 ]; then
  # Reliability (docs/reliability.md): the paper's case and the road tire's cleat run through fmpy
  # under valgrind memcheck, and the build of the FMI call fuzzer under AddressSanitizer, beside
  # the tests.
  background valgrind bash scripts/valgrind-fmpy.sh
  background asan-build bash scripts/asan-fuzz.sh --build
fi
phase rust-tests cargo test --workspace --release
phase python-tests python_tests
if [ "$quick" = 0 ]; then
  phase valgrind finish valgrind
  phase asan-build finish asan-build
  # The in-process FMI tests, then the fuzzer for 60 s, under AddressSanitizer.
  phase asan-fuzz bash scripts/asan-fuzz.sh
fi

echo "== test.sh: all passed in $((SECONDS - run_started)) s"
printf '   %s\n' "${phases[@]}"
