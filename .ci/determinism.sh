#!/usr/bin/env bash
# CI - the generator's output must not depend on how or where the generator was built:
# builds flightsim-codegen at -O0 and at -O2 with GCC and at -O2 with clang, each in its own build
# directory, runs each from its own working directory with its own copy of the templates, and
# requires byte-identical headers, for the committed solvers and for a --config solver.
# Usage: bash .ci/determinism.sh     (env: DETERMINISM_CLANG=0 skips the clang build)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

if [ "${CI:-}" = true ] && [ "$(id -u)" -eq 0 ]; then
  bash .ci/install-deps clang-14
fi

variants=("gcc-O0:g++:-O0" "gcc-O2:g++:-O2")
# Another compiler evaluates operands in another order (`a*b - c*d` creates its products in an
# unspecified order), so the graph numbers nodes differently: the output must not care.
clang=$(command -v clang++-14 || command -v clang++ || true)
if [ "${DETERMINISM_CLANG:-1}" != 0 ]; then
  if [ -n "$clang" ]; then
    variants+=("clang-O2:$clang:-O2")
  else
    echo "NOTE: clang++ not found, skipping the clang build (install clang-14)"
  fi
fi

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for variant in "${variants[@]}"; do
  IFS=: read -r name compiler level <<<"$variant"
  build="build-det-$name"
  echo "=== $name: building flightsim-codegen in $build ($compiler $level)"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$level" \
    -DFLIGHTSIM_BUILD_TESTS=OFF -DFLIGHTSIM_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$build" -j2 --target flightsim-codegen >/dev/null
  # Own working directory and template copy: no absolute path or cwd may reach the output.
  run="$scratch/$name"
  mkdir -p "$run/work" && cp -r templates "$run/templates"
  (cd "$run/work" && "$root/$build/bin/flightsim-codegen" --out "$run/out" --templates "$run/templates" &&
    "$root/$build/bin/flightsim-codegen" --config "$root/params/default_params.json" --name custom \
      --namespace flightsim::gen_check --scalar float --out "$run/out-config" --templates "$run/templates")
done

status=0
reference=${variants[0]%%:*}
for variant in "${variants[@]:1}"; do
  name=${variant%%:*}
  for output in out out-config; do
    if diff -r "$scratch/$reference/$output" "$scratch/$name/$output" >"$scratch/diff.txt"; then
      echo "identical: $reference vs $name ($output, $(find "$scratch/$name/$output" -type f | wc -l) files)"
    else
      echo "DIFFERENT: $reference vs $name ($output):" && head -n 40 "$scratch/diff.txt"
      status=1
    fi
  done
done
# Not a determinism failure, but worth knowing: is the committed copy what this generator writes?
if diff -r generated "$scratch/$reference/out" -x CMakeLists.txt >/dev/null; then
  echo "committed generated/ equals the generator's output"
else
  echo "NOTE: committed generated/ differs from the generator's output (ctest generated.up_to_date fails)"
fi
exit "$status"
