// Benchmarks - dynamics (inverse dynamics, forward dynamics, mass matrix): the generated solvers
// (double, float, parameterized), the hand-written reference and the SymPy/GiNaC peers.
#include "benchmarks/benchmark_main.h"

int main(int argc, char** argv) {
  return flightsim::bench::benchmark_main(argc, argv, &flightsim::bench::dynamics_kernels);
}
