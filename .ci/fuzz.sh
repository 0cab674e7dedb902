#!/usr/bin/env bash
# CI - fuzzes the user-input parsers (parameter files, CLI numeric arguments, trajectory CSV) with
# libFuzzer + ASan + UBSan: builds the clang fuzz targets in build-fuzz and runs each for FUZZ_SECONDS.
# A crash leaves its input in build-fuzz/fuzz-artifacts/ and fails the script; turn it into a
# regression input under tests/fuzz/regressions/<parser>/ (replayed by fuzz_replay_test).
# Usage: bash .ci/fuzz.sh        (env: FUZZ_SECONDS=60 per target, FUZZ_BUILD_DIR=build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ]; then
  bash .ci/install-deps clang-14 libclang-rt-14-dev
fi
clang=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$clang" ]; then
  echo "fuzz.sh: clang++ not found (install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi

build=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
parsers=(params vector trajectory)

# The fuzz targets compile only the parsers, so the committed generated/ is enough (no generator run).
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$clang" \
  -DFLIGHTSIM_BUILD_FUZZERS=ON -DFLIGHTSIM_BUILD_BENCHMARKS=OFF -DFLIGHTSIM_REGENERATE=OFF >/dev/null
cmake --build "$build" -j2 --target "${parsers[@]/#/fuzz_}"

artifacts="$build/fuzz-artifacts"
rm -rf "$artifacts" && mkdir -p "$artifacts"
status=0
summary=""
for parser in "${parsers[@]}"; do
  # A fresh working corpus each run (idempotent); the committed seeds are read, never written.
  work="$build/fuzz-corpus/$parser"
  rm -rf "$work" && mkdir -p "$work"
  log="$build/fuzz-$parser.log"
  echo "=== fuzz_$parser for ${seconds} s"
  # -timeout: an input taking 10 s is a hang; the outer timeout bounds a stuck process.
  if ! timeout $((seconds + 120)) "$build/bin/fuzz_$parser" "$work" "tests/fuzz/corpus/$parser" \
      -max_total_time="$seconds" -timeout=10 -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 \
      -dict="tests/fuzz/$parser.dict" -artifact_prefix="$artifacts/$parser-" >"$log" 2>&1; then
    status=1
    echo "fuzz_$parser FAILED; last lines of $log:"
    tail -n 40 "$log"
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 || true)
  summary+="fuzz_$parser: ${runs:-?} executions in ${seconds} s, ${coverage:-cov: ?}, corpus $(ls "$work" | wc -l) new inputs"$'\n'
done

echo "=== fuzz summary"
printf '%s' "$summary"
if [ -n "$(ls -A "$artifacts")" ]; then
  echo "fuzz.sh: crashing inputs saved in $artifacts:" && ls -l "$artifacts"
  status=1
fi
exit "$status"
