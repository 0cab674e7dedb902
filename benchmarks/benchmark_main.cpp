// Benchmarks - the shared main of the per-area Google Benchmark executables (see benchmark_main.h).
#include "benchmarks/benchmark_main.h"

#include <string>

#include <benchmark/benchmark.h>

namespace flightsim::bench {
namespace {

void run_kernel(benchmark::State& state, const Kernel& kernel, std::size_t pool_size) {
  Sink sink;
  std::size_t k = 0;
  for (auto _ : state) {
    kernel.run(k, sink);
    benchmark::DoNotOptimize(sink);
    if (++k == pool_size) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

int benchmark_main(int argc, char** argv, std::vector<Kernel> (*table)(const Pool&)) {
  const Pool pool = make_pool(params::default_params());
  const std::vector<Kernel> kernels = table(pool);
  const std::size_t pool_size = pool.d.pose.size();
  for (const Kernel& kernel : kernels) {
    benchmark::RegisterBenchmark(
        kernel.name().c_str(), [&kernel, pool_size](benchmark::State& state) { run_kernel(state, kernel, pool_size); });
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("flightsim_flags", FLIGHTSIM_BENCH_FLAGS);
  benchmark::AddCustomContext("flightsim_pool",
                              std::to_string(pool_size) + " states, seed " + std::to_string(kPoolSeed));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace flightsim::bench
