// Benchmarks - what generality costs: the same functions for the default machine (gen_default, baked),
// for a general 6-6 machine with tilted ring axes and off-centre masses baked from its parameter file
// (gen_general_6_6, tests/crosscheck/mechanisms/general_6_6.json) and for the runtime-parameter solver
// (gen, hinge points, axes and offsets as inputs) with the default parameters, side by side in one run.
#include <array>
#include <random>

#include <benchmark/benchmark.h>

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
#include "general_6_6_solver.hpp"
#include "params/params.h"
#include "runtime/engine/generated_params.h"

namespace {

using namespace flightsim;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

/// 256 states in the workspace box of the other benchmarks (bench_pool.h): a pose within ±0.1 m,
/// ±0.08 m, ±0.25 rad, ring angles any, rates and accelerations U(±2); cycled so the branch
/// predictor and caches see what a control loop sees, not one repeated input.
struct States {
  std::array<Vec9, 256> q, qd, qdd;
  States() {
    std::mt19937_64 engine(20261217);
    const auto uniform = [&engine](double bound) {
      return std::uniform_real_distribution<double>(-bound, bound)(engine);
    };
    const double box[9] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25, 3.14159, 3.14159, 3.14159};
    for (std::size_t k = 0; k < q.size(); ++k) {
      for (int j = 0; j < 9; ++j) {
        q[k][j] = uniform(box[j]);
        qd[k][j] = uniform(2.0);
        qdd[k][j] = uniform(2.0);
      }
    }
  }
};

const States& states() {
  static const States s;
  return s;
}

template <typename Call>
void run(benchmark::State& state, Call call) {
  const States& s = states();
  std::size_t k = 0;
  for (auto _ : state) {
    call(s, k);
    k = (k + 1) % s.q.size();
  }
}

void leg_lengths_default(benchmark::State& state) {
  run(state, [](const States& s, std::size_t k) {
    benchmark::DoNotOptimize(gen_default::leg_lengths<double>(s.q[k].head<6>()));
  });
}
void leg_lengths_general(benchmark::State& state) {
  run(state, [](const States& s, std::size_t k) {
    benchmark::DoNotOptimize(gen_general_6_6::leg_lengths<double>(s.q[k].head<6>()));
  });
}
void leg_lengths_parameterized(benchmark::State& state) {
  const gen::Params<double> p = generated_engine::to_generated<double>(params::default_params());
  run(state,
      [&p](const States& s, std::size_t k) { benchmark::DoNotOptimize(gen::leg_lengths(p, Vec6(s.q[k].head<6>()))); });
}
void inverse_dynamics_default(benchmark::State& state) {
  Vec6 F;
  Eigen::Vector3d M;
  run(state, [&](const States& s, std::size_t k) {
    gen_default::inverse_dynamics<double>(s.q[k], s.qd[k], s.qdd[k], F, M);
    benchmark::DoNotOptimize(F);
    benchmark::DoNotOptimize(M);
  });
}
void inverse_dynamics_general(benchmark::State& state) {
  Vec6 F;
  Eigen::Vector3d M;
  run(state, [&](const States& s, std::size_t k) {
    gen_general_6_6::inverse_dynamics<double>(s.q[k], s.qd[k], s.qdd[k], F, M);
    benchmark::DoNotOptimize(F);
    benchmark::DoNotOptimize(M);
  });
}
void inverse_dynamics_parameterized(benchmark::State& state) {
  const gen::Params<double> p = generated_engine::to_generated<double>(params::default_params());
  Vec6 F;
  Eigen::Vector3d M;
  run(state, [&](const States& s, std::size_t k) {
    gen::inverse_dynamics(p, s.q[k], s.qd[k], s.qdd[k], F, M);
    benchmark::DoNotOptimize(F);
    benchmark::DoNotOptimize(M);
  });
}

BENCHMARK(leg_lengths_default);
BENCHMARK(leg_lengths_general);
BENCHMARK(leg_lengths_parameterized);
BENCHMARK(inverse_dynamics_default);
BENCHMARK(inverse_dynamics_general);
BENCHMARK(inverse_dynamics_parameterized);

}  // namespace

BENCHMARK_MAIN();
