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
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFLIGHTSIM_SANITIZE=ON -DFLIGHTSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2

# halt_on_error/abort_on_error: a finding fails the test instead of scrolling past in its log.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" --output-on-failure --no-tests=error -j2 --timeout 600 -E 'benchmark|_smoke'
