#!/usr/bin/env bash
# CI - firmware readiness in build-fw: the Cortex-M4F cross-build check of the committed float solver
# (no heap, exceptions or software double; flash, stack and, on QEMU's Cortex-M4F board, instructions
# per call) and the host float robustness test.
# Usage: bash .ci/firmware.sh        (env: FIRMWARE_BUILD_DIR=build-fw)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ]; then
  bash .ci/install-deps   # its list has gcc-arm-none-eabi and libstdc++-arm-none-eabi-newlib
  bash .ci/install-deps qemu-system-arm   # only this script needs the emulator
fi
if ! command -v arm-none-eabi-g++ >/dev/null; then
  echo "firmware.sh: arm-none-eabi-g++ not found (apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)" >&2
  exit 1
fi

build=${FIRMWARE_BUILD_DIR:-build-fw}
# The committed generated/ is what ships (install(DIRECTORY generated/flightsim)), so check exactly it;
# generated.up_to_date in the main suite keeps it equal to the generator's output.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFLIGHTSIM_BUILD_BENCHMARKS=OFF -DFLIGHTSIM_REGENERATE=OFF >/dev/null
targets=(robustness_test firmware_user_solvers)
if command -v qemu-system-arm >/dev/null && command -v python3 >/dev/null; then
  targets+=(m4_probe_host)
else
  echo "firmware.sh: qemu-system-arm or python3 not found: no instruction counts (apt-get install qemu-system-arm)" >&2
fi
cmake --build "$build" -j2 --target "${targets[@]}"
ctest --test-dir "$build" --output-on-failure --no-tests=error --timeout 600 -R '^(firmware\.|robustness_test: )'
echo "=== $build/firmware-table.md"
cat "$build/firmware-table.md"
