#!/usr/bin/env bash
# CI - the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (FLIGHTSIM_SANITIZE=ON,
# every finding fatal) in build-asan. Benchmarks are not built, so their smoke tests do not run.
# Usage: bash .ci/sanitize.sh        (env: SANITIZE_BUILD_DIR=build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ]; then
  bash .ci/install-deps
fi

build=${SANITIZE_BUILD_DIR:-build-asan}
# -O1 (the optimisation ASan documents) compiles the long straight-line generated functions about
# twice as fast as Release's -O3 (crosscheck/dynamics_test.cpp: 63 s -> 28 s); -g1 keeps file:line
# in the reports. No NDEBUG: Eigen's own index and size assertions stay on as one more checker.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS="-O1 -g1" -DFLIGHTSIM_SANITIZE=ON \
  -DFLIGHTSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2

# halt_on_error/abort_on_error: a finding fails the test instead of scrolling past in its log.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The packaging tests build separate consumer projects (a build-system check, already run by the
# main suite); under the sanitizers they would only rebuild the generator uninstrumented. The browser
# test (label browser) checks the page in Chromium, already run by the main suite; the page's data
# writer runs here in output_test.
ctest --test-dir "$build" --output-on-failure --no-tests=error -j2 --timeout 600 -E 'benchmark|_smoke|^packaging\.' \
  -LE browser
