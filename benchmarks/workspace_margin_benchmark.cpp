// Benchmarks - the per-cycle workspace check beside the leg lengths: workspace_margin of the committed
// default solver (leg limits only), of a solver baked from a file stating every limit
// (tests/crosscheck/workspace_limits.json) and of the runtime-parameter solver bound to that file, in
// double and float, each next to the same solver's leg_lengths.
#include <array>
#include <random>

#include <benchmark/benchmark.h>

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
#include "params/params.h"
#include "runtime/engine/generated_params.h"
#include "workspace_limits_solver.hpp"

namespace {

using namespace flightsim;

/// 256 poses of the workspace box of the other benchmarks (±0.1 m, ±0.08 m heave, ±0.25 rad), cycled.
template <typename T>
const std::array<Eigen::Matrix<T, 6, 1>, 256>& poses() {
  static const auto table = [] {
    std::array<Eigen::Matrix<T, 6, 1>, 256> out;
    std::mt19937_64 engine(20261217);
    const double box[6] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25};
    for (auto& pose : out)
      for (int j = 0; j < 6; ++j)
        pose[j] = static_cast<T>(std::uniform_real_distribution<double>(-box[j], box[j])(engine));
    return out;
  }();
  return table;
}

template <typename T, typename Call>
void run(benchmark::State& state, Call call) {
  const auto& p = poses<T>();
  std::size_t k = 0;
  for (auto _ : state) {
    call(p[k]);
    k = (k + 1) % p.size();
  }
}

template <typename T>
const gen::Params<T>& bound_all_limits() {
  static const gen::Params<T> p =
      generated_engine::to_generated<T>(params::load_params_file(FLIGHTSIM_WORKSPACE_LIMITS_PARAMS));
  return p;
}

template <typename T>
void margin_out(T margin, T limit) {
  benchmark::DoNotOptimize(margin);
  benchmark::DoNotOptimize(limit);
}

template <typename T>
void leg_lengths_default(benchmark::State& state) {
  run<T>(state, [](const auto& q) { benchmark::DoNotOptimize(gen_default::leg_lengths<T>(q)); });
}
template <typename T>
void workspace_margin_default(benchmark::State& state) {
  run<T>(state, [](const auto& q) {
    T margin, limit;
    gen_default::workspace_margin<T>(q, margin, limit);
    margin_out(margin, limit);
  });
}
template <typename T>
void leg_lengths_all_limits_baked(benchmark::State& state) {
  run<T>(state, [](const auto& q) { benchmark::DoNotOptimize(gen_workspace_limits::leg_lengths<T>(q)); });
}
template <typename T>
void workspace_margin_all_limits_baked(benchmark::State& state) {
  run<T>(state, [](const auto& q) {
    T margin, limit;
    gen_workspace_limits::workspace_margin<T>(q, margin, limit);
    margin_out(margin, limit);
  });
}
template <typename T>
void leg_lengths_all_limits_parameterized(benchmark::State& state) {
  const gen::Params<T>& p = bound_all_limits<T>();
  run<T>(state, [&p](const auto& q) { benchmark::DoNotOptimize(gen::leg_lengths<T>(p, q)); });
}
template <typename T>
void workspace_margin_all_limits_parameterized(benchmark::State& state) {
  const gen::Params<T>& p = bound_all_limits<T>();
  run<T>(state, [&p](const auto& q) {
    T margin, limit;
    gen::workspace_margin<T>(p, q, margin, limit);
    margin_out(margin, limit);
  });
}

BENCHMARK_TEMPLATE(leg_lengths_default, double);
BENCHMARK_TEMPLATE(workspace_margin_default, double);
BENCHMARK_TEMPLATE(leg_lengths_all_limits_baked, double);
BENCHMARK_TEMPLATE(workspace_margin_all_limits_baked, double);
BENCHMARK_TEMPLATE(leg_lengths_all_limits_parameterized, double);
BENCHMARK_TEMPLATE(workspace_margin_all_limits_parameterized, double);
BENCHMARK_TEMPLATE(leg_lengths_default, float);
BENCHMARK_TEMPLATE(workspace_margin_default, float);
BENCHMARK_TEMPLATE(leg_lengths_all_limits_baked, float);
BENCHMARK_TEMPLATE(workspace_margin_all_limits_baked, float);
BENCHMARK_TEMPLATE(leg_lengths_all_limits_parameterized, float);
BENCHMARK_TEMPLATE(workspace_margin_all_limits_parameterized, float);

}  // namespace

BENCHMARK_MAIN();
