// Benchmarks - the shared main of the per-area Google Benchmark executables.
#pragma once

#include <vector>

#include "benchmarks/kernel.h"

namespace flightsim::bench {

/// Builds the pool (params::default_params(), kPoolSize states, kPoolSeed), registers one benchmark per
/// kernel of `table` named "<function>/<variant>", then runs Google Benchmark with argc/argv.
/// Each iteration is one call at the next state of the pool (in order, wrapping), its result kept
/// alive with benchmark::DoNotOptimize. Returns the process exit status (1 on unrecognised arguments).
int benchmark_main(int argc, char** argv, std::vector<Kernel> (*table)(const Pool&));

}  // namespace flightsim::bench
