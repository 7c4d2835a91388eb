#!/usr/bin/env bash
# The checked build: AddressSanitizer + UndefinedBehaviorSanitizer (SAND_SANITIZE) in a second
# build folder, build-asan/ (RelWithDebInfo, no GUI, warnings as errors), running the unit
# tests there; any report fails the run. Called by .ci/run after scripts/test.sh.
# Usage: scripts/test-sanitize.sh      (JOBS=N to set the parallelism)
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
start=$(date +%s)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSAND_SANITIZE=ON -DSAND_GUI=OFF \
  -DSAND_WERROR=ON >/dev/null
# Only what the unit tests run (their executables are named as the tests, and sand-run):
# the benchmarks and the stability cases are not run here.
targets=$(cd build-asan && ctest -N -L unit | sed -n 's/^ *Test *#[0-9]*: *//p')
cmake --build build-asan -j "${JOBS}" --target sand-run ${targets}
built=$(date +%s)
# Leaks are reported too; the first error of either sanitizer ends the test with a failure.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd build-asan
ctest --output-on-failure -j "${JOBS}" -L unit
echo "sanitizer build: $((built - start)) s to build, $(($(date +%s) - built)) s of tests"
