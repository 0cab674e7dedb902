// Benchmarks - batch evaluation (runtime/batch/): ns per state of the default solver's leg_lengths and
// inverse_dynamics, in double and float, as one scalar call per state, as packets of kDefaultLanes
// states on one thread, and as packets on two threads, side by side in one run. Each iteration
// evaluates the same pool of states (array of structures in, array of structures out, so the batch
// rows include the transposition to and from lanes that evaluate_batch does).
#include <cstddef>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "flightsim/default_solver.hpp"
#include "runtime/batch/evaluate_batch.h"

namespace {

using namespace flightsim;
template <typename T, int R>
using Vec = Eigen::Matrix<T, R, 1>;

// Enough states that starting a second thread (tens of microseconds) is small next to the work.
constexpr std::size_t kPoolStates = 16384;

// States in the other benchmarks' workspace box: pose within ±0.1 m, ±0.08 m, ±0.25 rad, ring angles
// any, rates and accelerations U(±2).
template <typename T>
struct Pool {
  std::vector<Vec<T, 6>> poses, lengths, forces;
  std::vector<Vec<T, 9>> q, qd, qdd;
  std::vector<Vec<T, 3>> torques;
  Pool()
      : poses(kPoolStates),
        lengths(kPoolStates),
        forces(kPoolStates),
        q(kPoolStates),
        qd(kPoolStates),
        qdd(kPoolStates),
        torques(kPoolStates) {
    std::mt19937_64 engine(20261217);
    const auto uniform = [&engine](double bound) {
      return static_cast<T>(std::uniform_real_distribution<double>(-bound, bound)(engine));
    };
    const double box[9] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25, 3.14159, 3.14159, 3.14159};
    for (std::size_t k = 0; k < kPoolStates; ++k) {
      for (int j = 0; j < 9; ++j) {
        q[k][j] = uniform(box[j]);
        qd[k][j] = uniform(2.0);
        qdd[k][j] = uniform(2.0);
      }
      poses[k] = q[k].template head<6>();
    }
  }
};

template <typename T>
Pool<T>& pool() {
  static Pool<T> p;
  return p;
}

// Leg lengths and inverse dynamics as generic calls, for scalars and packets alike.
struct LegLengths {
  template <typename T>
  static auto inputs(Pool<T>& p) {
    return batch::inputs(p.poses);
  }
  template <typename T>
  static auto outputs(Pool<T>& p) {
    return batch::outputs(p.lengths);
  }
  template <typename Pose, typename Lengths>
  void operator()(const Pose& pose, Lengths& L) const {
    L = gen_default::leg_lengths(pose);
  }
};
struct InverseDynamics {
  template <typename T>
  static auto inputs(Pool<T>& p) {
    return batch::inputs(p.q, p.qd, p.qdd);
  }
  template <typename T>
  static auto outputs(Pool<T>& p) {
    return batch::outputs(p.forces, p.torques);
  }
  template <typename Q, typename F, typename M>
  void operator()(const Q& q, const Q& qd, const Q& qdd, F& forces, M& torques) const {
    gen_default::inverse_dynamics(q, qd, qdd, forces, torques);
  }
};

void per_state(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoolStates));
  state.counters["ns_per_state"] = benchmark::Counter(static_cast<double>(state.iterations() * kPoolStates) * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// N = 1: one scalar call per state.
template <typename Function, typename T>
void scalar_calls(benchmark::State& state) {
  Pool<T>& p = pool<T>();
  const auto ins = Function::inputs(p);
  const auto outs = Function::outputs(p);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kPoolStates; ++k)
      std::apply([&](const auto&... in) { std::apply([&](auto&... out) { Function{}(in[k]..., out[k]...); }, outs); },
                 ins);
    benchmark::ClobberMemory();
  }
  per_state(state);
}

// Packets of kDefaultLanes<T> states through evaluate_batch on state.range(0) threads.
template <typename Function, typename T>
void packets(benchmark::State& state) {
  Pool<T>& p = pool<T>();
  const batch::Options options{static_cast<unsigned>(state.range(0))};
  for (auto _ : state) {
    batch::evaluate_batch<batch::kDefaultLanes<T>>(Function::inputs(p), Function::outputs(p), options, Function{});
    benchmark::ClobberMemory();
  }
  per_state(state);
}

BENCHMARK_TEMPLATE(scalar_calls, LegLengths, double)->UseRealTime();
BENCHMARK_TEMPLATE(packets, LegLengths, double)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_TEMPLATE(scalar_calls, LegLengths, float)->UseRealTime();
BENCHMARK_TEMPLATE(packets, LegLengths, float)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_TEMPLATE(scalar_calls, InverseDynamics, double)->UseRealTime();
BENCHMARK_TEMPLATE(packets, InverseDynamics, double)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_TEMPLATE(scalar_calls, InverseDynamics, float)->UseRealTime();
BENCHMARK_TEMPLATE(packets, InverseDynamics, float)->Arg(1)->Arg(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
