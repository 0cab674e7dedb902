// Per-call cost of the CLI's two engines (Solver, runtime/engine/solver.h) on a parameter file of the
// user's: a chrono loop, not a test. Usage: engine_per_call FILE.json [calls]. Prints ns per call of
// leg_lengths and inverse_dynamics for --engine generated and --engine reference.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "params/params.h"
#include "runtime/engine/solver.h"

namespace {

using Clock = std::chrono::steady_clock;

// ns per call of `call(k)`; the sum of its results is printed so that no call is optimised away.
template <typename Call>
double nanoseconds_per_call(long calls, Call&& call) {
  double sink = 0.0;
  const auto start = Clock::now();
  for (long k = 0; k < calls; ++k) sink += call(k);
  const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / static_cast<double>(calls);
  std::fprintf(stderr, "(checksum %.6g)\n", sink);
  return ns;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: engine_per_call FILE.json [calls]\n");
    return 2;
  }
  flightsim::params::Params p;
  try {
    p = flightsim::params::load_params_file(argv[1]);
  } catch (const flightsim::params::InputError& error) {
    std::fprintf(stderr, "engine_per_call: %s\n", error.what());
    return 2;
  }
  const long calls = argc > 2 ? std::atol(argv[2]) : 200000;
  const int n = p.coordinate_count();
  for (const auto engine : {flightsim::Engine::Generated, flightsim::Engine::Reference}) {
    const flightsim::Solver solver(p, engine);
    const char* name = engine == flightsim::Engine::Generated ? "generated" : "reference";
    const double legs = nanoseconds_per_call(calls, [&solver](long k) {
      flightsim::params::Vec6 pose = flightsim::params::Vec6::Constant(1e-3 * static_cast<double>(k % 7));
      return solver.leg_lengths(pose)[0];
    });
    const double dynamics =
        p.platform ? nanoseconds_per_call(calls,
                                          [&solver, n](long k) {
                                            const flightsim::params::VecQ q =
                                                flightsim::params::VecQ::Constant(n, 1e-3 * static_cast<double>(k % 7));
                                            return solver.inverse_dynamics(q, q, q).F[0];
                                          })
                   : 0.0;
    std::printf("%s: leg_lengths %.0f ns/call, inverse_dynamics %.0f ns/call (%d coordinates)\n", name, legs, dynamics,
                n);
  }
  return 0;
}
