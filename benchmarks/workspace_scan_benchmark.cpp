// Benchmarks - poses per second of `flightsim workspace`'s bulk evaluation (PoseEvaluator, built with the
// runtime's own flags as the CLI is): the generated scan kernels on packets (evaluate) against Limits pose
// by pose (the pre-kernel path: Eigen's JacobiSVD for κ), for the default machine (the stroke alone), the
// same with max_condition (κ at every pose) and a file stating every limit; one thread, and the kernels
// on two threads kept across calls (batch::Workers).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "params/params.h"
#include "runtime/batch/workers.h"
#include "runtime/workspace/pose_evaluation.h"

namespace {

using namespace flightsim;

/// 16384 poses of the default run's translation box at zero attitude (about a third inside for the
/// default machine), the same for every machine and row.
const std::vector<params::Vec6>& poses() {
  static const std::vector<params::Vec6> table = [] {
    std::vector<params::Vec6> out(16384, params::Vec6::Zero());
    std::mt19937_64 engine(20261218);
    const double low[3] = {-0.6, -0.54, -0.36}, high[3] = {0.95, 0.54, 0.36};
    for (params::Vec6& pose : out)
      for (int j = 0; j < 3; ++j) pose[j] = std::uniform_real_distribution<double>(low[j], high[j])(engine);
    return out;
  }();
  return table;
}

params::Params machine(int which) {
  params::Params p = params::default_params();
  if (which == 1) p.limits->max_condition = 3.0;
  if (which == 2) p = params::load_params_file(FLIGHTSIM_WORKSPACE_LIMITS_PARAMS);
  return p;
}

void set_label(benchmark::State& state) {
  static const char* const kNames[] = {"default machine (stroke)", "default + max_condition", "every limit"};
  state.SetLabel(kNames[state.range(0)]);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(poses().size()));
}

void scan_limits(benchmark::State& state) {
  const workspace::PoseEvaluator evaluator(machine(static_cast<int>(state.range(0))));
  for (auto _ : state)
    for (const params::Vec6& pose : poses()) benchmark::DoNotOptimize(evaluator(pose));
  set_label(state);
}

void scan_kernels(benchmark::State& state) {
  const workspace::PoseEvaluator evaluator(machine(static_cast<int>(state.range(0))));
  std::vector<workspace::PoseEvaluation> out(poses().size());
  batch::Workers workers(static_cast<unsigned>(state.range(1)));
  for (auto _ : state) {
    evaluator.evaluate(poses(), out, batch::Options{0, &workers});
    benchmark::DoNotOptimize(out.data());
  }
  set_label(state);
}

BENCHMARK(scan_limits)->ArgNames({"machine"})->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(scan_kernels)
    ->ArgNames({"machine", "threads"})
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
