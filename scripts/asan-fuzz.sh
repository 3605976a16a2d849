#!/usr/bin/env bash
# Runs the FMI call-sequence fuzz test of the conformance suite (fmu_kit::testing::fuzz: random
# call sequences through the generic fmi2 functions) under AddressSanitizer and LeakSanitizer for
# a bounded time, FUZZ_SECONDS in all (default 60): two fifths for the tire (tests/fmi_conformance.rs,
# with its seed corpus in tests/fuzz_corpus/), a tenth each for the quarter car
# (quarter-car-fmu/tests/fmi_lifecycle.rs) and the half car (half-car-fmu/tests/conformance.rs),
# and two fifths for the road-mode tire
# (road-tire-fmu/tests/conformance.rs, its road.file set to example and broken road files; its
# sequences cost about 100 times the tire's), after the in-process FMI tests. Any invalid access
# or leak fails the run. `bash scripts/asan-fuzz.sh --build` only builds the test binaries.
#
# Stable Rust: RUSTC_BOOTSTRAP=1 lets it take -Zsanitizer=address; on x86_64 Linux neither nightly
# nor -Zbuild-std is needed. --target keeps the flag off build scripts and proc macros. The build
# has its own target directory (target/asan).
set -euo pipefail
cd "$(dirname "$0")/.."
export RUSTC_BOOTSTRAP=1
export RUSTFLAGS="-Zsanitizer=address"
export CARGO_TARGET_DIR=target/asan
# Less optimization than the normal test profile builds faster; the run is bounded by time anyway.
export CARGO_PROFILE_TEST_OPT_LEVEL=1
export CARGO_PROFILE_TEST_DEBUG=line-tables-only
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1"
target=x86_64-unknown-linux-gnu
seconds="${FUZZ_SECONDS:-60}"
tire_seconds=$((seconds * 2 / 5))
quarter_car_seconds=$((seconds / 10))
half_car_seconds=$((seconds / 10))
road_seconds=$((seconds - tire_seconds - quarter_car_seconds - half_car_seconds))
# The test binaries, each built by the cargo call that runs it below (the same packages and
# targets, so the same features). `--build` stops here: scripts/test.sh builds them while other
# tests run.
cargo test -q --no-run --target "$target" --test fmi_lifecycle --test reliability_bad_input \
    --test reliability_concurrency --test fmi_conformance
cargo test -q --no-run --target "$target" -p road-tire-fmu --test reliability_bad_input \
    --test reliability_concurrency --test conformance
cargo test -q --no-run --target "$target" -p half-car-fmu --test conformance
cargo test -q --no-run --target "$target" -p quarter-car-fmu --test fmi_lifecycle
if [ "${1:-}" = --build ]; then
  exit 0
fi
# The in-process FMI tests first (the suites but their fuzz tests, bad input in every state and
# road files, threads): about 15 s for the tire, 10 s for the road tire.
cargo test -q --target "$target" --test fmi_lifecycle --test reliability_bad_input --test reliability_concurrency \
    --test fmi_conformance -- --skip random_call_sequences
cargo test -q --target "$target" -p road-tire-fmu --test reliability_bad_input --test reliability_concurrency \
    --test conformance -- --skip random_call_sequences
cargo test -q --target "$target" -p half-car-fmu --test conformance -- --skip random_call_sequences
FUZZ_SECONDS="$tire_seconds" cargo test -q --target "$target" --test fmi_conformance random_call_sequences \
    -- --test-threads 2 --nocapture
FUZZ_SECONDS="$quarter_car_seconds" cargo test -q --target "$target" -p quarter-car-fmu --test fmi_lifecycle \
    random_call_sequences -- --nocapture
FUZZ_SECONDS="$half_car_seconds" cargo test -q --target "$target" -p half-car-fmu --test conformance \
    random_call_sequences -- --nocapture
FUZZ_SECONDS="$road_seconds" cargo test -q --target "$target" -p road-tire-fmu --test conformance \
    random_call_sequences -- --nocapture
