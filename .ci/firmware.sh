#!/usr/bin/env bash
# CI - firmware readiness in build-fw: the Cortex-M4F cross-build check of the committed float solver
# (no heap, exceptions or software double; flash and stack table) and the host float robustness test.
# Usage: bash .ci/firmware.sh        (env: FIRMWARE_BUILD_DIR=build-fw)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ]; then
  bash .ci/install-deps   # its list has gcc-arm-none-eabi and libstdc++-arm-none-eabi-newlib
fi
if ! command -v arm-none-eabi-g++ >/dev/null; then
  echo "firmware.sh: arm-none-eabi-g++ not found (apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)" >&2
  exit 1
fi

build=${FIRMWARE_BUILD_DIR:-build-fw}
# The committed generated/ is what ships (install(DIRECTORY generated/flightsim)), so check exactly it;
# generated.up_to_date in the main suite keeps it equal to the generator's output.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFLIGHTSIM_BUILD_BENCHMARKS=OFF -DFLIGHTSIM_REGENERATE=OFF >/dev/null
cmake --build "$build" -j2 --target robustness_test
ctest --test-dir "$build" --output-on-failure --no-tests=error --timeout 600 -R '^(firmware\.|robustness_test: )'
echo "=== $build/firmware-table.md"
cat "$build/firmware-table.md"
