// Benchmarks - batch evaluation (runtime/batch/): ns per state of the default solver's leg_lengths and
// inverse_dynamics, in double and float, as one scalar call per state, as packets of kDefaultLanes
// states on one thread, and as packets on two threads, side by side in one run. Two threads come either
// started by each call or kept in a batch::Workers across calls, each on batches of 16384 and 262144
// states (what a thread costs to start shows in the small ones). Each iteration evaluates the same
// states (array of structures in, array of structures out, so the batch rows include the transposition
// to and from lanes that evaluate_batch does). A last row times a cache line's round trip between the
// two cores, the context of the two-thread rows. benchmarks/batch_table.py turns a run into the table of
// benchmarks/RESULTS.md.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "flightsim/default_solver.hpp"
#include "runtime/batch/evaluate_batch.h"

namespace {

using namespace flightsim;
template <typename T, int R>
using Vec = Eigen::Matrix<T, R, 1>;

// The states of one batch; kLargeBatch for the rows that start their threads per call.
constexpr std::size_t kPoolStates = 16384;
constexpr std::size_t kLargeBatch = 16 * kPoolStates;

// States in the other benchmarks' workspace box: pose within ±0.1 m, ±0.08 m, ±0.25 rad, ring angles
// any, rates and accelerations U(±2).
template <typename T>
struct Pool {
  std::vector<Vec<T, 6>> poses, lengths, forces;
  std::vector<Vec<T, 9>> q, qd, qdd;
  std::vector<Vec<T, 3>> torques;
  explicit Pool(std::size_t states)
      : poses(states), lengths(states), forces(states), q(states), qd(states), qdd(states), torques(states) {
    std::mt19937_64 engine(20261217);
    const auto uniform = [&engine](double bound) {
      return static_cast<T>(std::uniform_real_distribution<double>(-bound, bound)(engine));
    };
    const double box[9] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25, 3.14159, 3.14159, 3.14159};
    for (std::size_t k = 0; k < states; ++k) {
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
Pool<T>& pool(std::size_t states) {
  if (states == kPoolStates) {
    static Pool<T> small(kPoolStates);
    return small;
  }
  static Pool<T> large(kLargeBatch);  // built only when a large-batch row runs
  return large;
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

void per_state(benchmark::State& state, std::size_t states) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * states));
  state.counters["ns_per_state"] = benchmark::Counter(static_cast<double>(state.iterations() * states) * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// N = 1: one scalar call per state.
template <typename Function, typename T>
void scalar_calls(benchmark::State& state) {
  Pool<T>& p = pool<T>(kPoolStates);
  const auto ins = Function::inputs(p);
  const auto outs = Function::outputs(p);
  for (auto _ : state) {
    for (std::size_t k = 0; k < kPoolStates; ++k)
      std::apply([&](const auto&... in) { std::apply([&](auto&... out) { Function{}(in[k]..., out[k]...); }, outs); },
                 ins);
    benchmark::ClobberMemory();
  }
  per_state(state, kPoolStates);
}

// Packets of kDefaultLanes<T> states through evaluate_batch on state.range(0) threads started by each
// call, batches of state.range(1) states.
template <typename Function, typename T>
void packets(benchmark::State& state) {
  const auto states = static_cast<std::size_t>(state.range(1));
  Pool<T>& p = pool<T>(states);
  const batch::Options options{static_cast<unsigned>(state.range(0))};
  for (auto _ : state) {
    batch::evaluate_batch<batch::kDefaultLanes<T>>(Function::inputs(p), Function::outputs(p), options, Function{});
    benchmark::ClobberMemory();
  }
  per_state(state, states);
}

// The same on state.range(0) threads kept in a batch::Workers across calls.
template <typename Function, typename T>
void packets_on_workers(benchmark::State& state) {
  const auto states = static_cast<std::size_t>(state.range(1));
  Pool<T>& p = pool<T>(states);
  batch::Workers workers(static_cast<unsigned>(state.range(0)));
  const batch::Options options{0, &workers};
  for (auto _ : state) {
    batch::evaluate_batch<batch::kDefaultLanes<T>>(Function::inputs(p), Function::outputs(p), options, Function{});
    benchmark::ClobberMemory();
  }
  per_state(state, states);
}

// Context for the two-thread rows: the time for a cache line to go to the other core and back, two
// threads taking turns to bump one counter. On a VM it shows where the host has put the two vCPUs: on
// this project's machine about 100 ns (one L3) in some periods and 350-520 ns in others, and the
// two-thread rows on 16384 states moved with it (benchmarks/RESULTS.md, "Batch").
void core_to_core_round_trip(benchmark::State& state) {
  constexpr int kRoundTrips = 1000;
  struct alignas(64) Line {  // a cache line of its own: only the turn moves between the cores
    std::atomic<std::int64_t> turn{0};
  };
  Line line;
  std::atomic<bool> stop{false};
  std::jthread partner([&line, &stop] {
    for (std::int64_t mine = 1;; mine += 2) {
      while (line.turn.load(std::memory_order_acquire) != mine)
        if (stop.load(std::memory_order_relaxed)) return;
      line.turn.store(mine + 1, std::memory_order_release);
    }
  });
  std::int64_t turn = 0;
  for (auto _ : state) {
    for (int k = 0; k < kRoundTrips; ++k) {
      line.turn.store(turn + 1, std::memory_order_release);
      while (line.turn.load(std::memory_order_acquire) != turn + 2) {
      }
      turn += 2;
    }
  }
  stop.store(true);
  state.counters["ns_per_round_trip"] = benchmark::Counter(static_cast<double>(state.iterations() * kRoundTrips) * 1e-9,
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(core_to_core_round_trip)->UseRealTime();

void batch_shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "states"});
  for (const std::int64_t threads : {1, 2})
    for (const std::int64_t states : {kPoolStates, kLargeBatch}) b->Args({threads, states});
  b->UseRealTime();
}

#define FLIGHTSIM_BATCH_ROWS(Function, T)                        \
  BENCHMARK_TEMPLATE(scalar_calls, Function, T)->UseRealTime();  \
  BENCHMARK_TEMPLATE(packets, Function, T)->Apply(batch_shapes); \
  BENCHMARK_TEMPLATE(packets_on_workers, Function, T)->Apply(batch_shapes)

FLIGHTSIM_BATCH_ROWS(LegLengths, double);
FLIGHTSIM_BATCH_ROWS(LegLengths, float);
FLIGHTSIM_BATCH_ROWS(InverseDynamics, double);
FLIGHTSIM_BATCH_ROWS(InverseDynamics, float);

}  // namespace

BENCHMARK_MAIN();
