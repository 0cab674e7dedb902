// Benchmarks - a tiny driver around the benchmark kernels, for what Google Benchmark cannot give:
//   --list                     every kernel name, one a line ("<function>/<variant>");
//   --kernel NAME --calls N    N calls of one kernel inside flightsim_bench_measured_calls, the region
//                              run_benchmarks.py counts with `valgrind --tool=callgrind --toggle-collect`;
//   --check                    every variant against the reference at every pool state (exit 1 on a
//                              mismatch), plus the forward-kinematics residuals and iteration counts.
// Exit status: 0 success, 1 a --check mismatch, 2 bad usage.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "benchmarks/kernel.h"
#include "runtime/reference/reference.h"

extern "C" {
/// Calls `kernel` `calls` times walking the pool; kept out of line (and C-named) so that callgrind can
/// toggle collection exactly around it. Instructions per call = callgrind total / calls.
[[gnu::noinline]] void flightsim_bench_measured_calls(const flightsim::bench::Kernel* kernel, std::size_t calls,
                                                      std::size_t pool_size, flightsim::bench::Sink* sink) {
  std::size_t k = 0;
  for (std::size_t n = 0; n < calls; ++n) {
    kernel->run(k, *sink);
    asm volatile("" : : "r"(sink) : "memory");  // the results escape, as with benchmark::DoNotOptimize
    if (++k == pool_size) k = 0;
  }
}
}

namespace flightsim::bench {
namespace {

// The check is about wiring (a wrong argument, input column or variant is off by O(1)), the accuracy
// of each solver being the business of the crosscheck tests. Agreement with the reference is bounded
// by (condition number of the 6x6 and 9x9 solves in the sampled workspace, <= 1e2) x (depth of the
// dependent rounding chain, <= 1e2) x unit roundoff, times a margin of 10.
constexpr double kAmplification = 1e5;
constexpr double kDoubleTolerance = kAmplification * std::numeric_limits<double>::epsilon() / 2;
constexpr double kFloatTolerance = kAmplification * std::numeric_limits<float>::epsilon() / 2;
// Forward kinematics converges only to a leg-length residual of 1e-12 m (reference tolerance, and the
// generated solver's claim): poses agree to ||dq/dL|| (<= 1e2 here) x 2e-12 m, times a margin of 5.
constexpr double kForwardKinematicsTolerance = 1e-9;

/// The result blocks of `function` in a sink (each block compared with its own scale).
std::vector<std::vector<double>> results(const Sink& s, const std::string& function, bool single) {
  const auto flat = [](const auto& m) {
    std::vector<double> v(static_cast<std::size_t>(m.size()));
    for (Eigen::Index i = 0; i < m.size(); ++i) v[static_cast<std::size_t>(i)] = static_cast<double>(m(i));
    return v;
  };
  if (function == "leg_jacobian") return {single ? flat(s.m6f) : flat(s.m6)};
  if (function == "inverse_dynamics") return {single ? flat(s.v6f) : flat(s.v6), single ? flat(s.v3f) : flat(s.v3)};
  if (function == "forward_dynamics") return {single ? flat(s.v9f) : flat(s.v9)};
  if (function == "mass_matrix") return {single ? flat(s.m9f) : flat(s.m9)};
  return {single ? flat(s.v6f) : flat(s.v6)};  // leg_lengths, leg_rates, forward_kinematics
}

/// max over blocks of max|x - r| / max|r| (absolute for forward kinematics, whose poses can be ~0).
double distance(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& r, bool absolute) {
  double worst = 0;
  for (std::size_t b = 0; b < r.size(); ++b) {
    double scale = absolute ? 1.0 : std::numeric_limits<double>::min();
    if (!absolute) {
      for (const double v : r[b]) scale = std::max(scale, std::abs(v));
    }
    for (std::size_t i = 0; i < r[b].size(); ++i) worst = std::max(worst, std::abs(x[b][i] - r[b][i]) / scale);
  }
  return std::isnan(worst) ? std::numeric_limits<double>::infinity() : worst;
}

const Kernel* find(const std::vector<Kernel>& kernels, const std::string& function, const std::string& variant) {
  const auto it = std::find_if(kernels.begin(), kernels.end(),
                               [&](const Kernel& k) { return k.function == function && k.variant == variant; });
  return it == kernels.end() ? nullptr : &*it;
}

/// Leg-length residual max_i |L_i(pose) - legs_i| (m) of a forward-kinematics result, in double.
double leg_residual(const Pool& pool, std::size_t k, const Sink& s, bool single) {
  const params::Vec6 pose = single ? params::Vec6(s.v6f.cast<double>()) : s.v6;
  return (ref::leg_lengths(ref::mechanism_of(pool.params), pose) - pool.d.legs[k]).cwiseAbs().maxCoeff();
}

/// One kernel against the reference of its function at every state; prints what it found (the reference
/// itself only its forward-kinematics statistics) and returns true if it agrees.
bool check_kernel(const Pool& pool, const Kernel& kernel, const Kernel& reference) {
  const bool single = is_single_precision(kernel.variant);
  const bool fk = kernel.function == "forward_kinematics";
  const double tolerance = fk && !single ? kForwardKinematicsTolerance : single ? kFloatTolerance : kDoubleTolerance;
  double worst = 0, worst_residual = 0;
  long iterations = 0;
  std::size_t worst_state = 0;
  for (std::size_t k = 0; k < pool.d.pose.size(); ++k) {
    Sink got, want;
    kernel.run(k, got);
    reference.run(k, want);
    const double d = distance(results(got, kernel.function, single), results(want, kernel.function, false), fk);
    if (d > worst) worst = d, worst_state = k;
    if (fk) worst_residual = std::max(worst_residual, leg_residual(pool, k, got, single));
    iterations += got.iterations;
  }
  const bool ok = worst <= tolerance;
  if (&kernel != &reference) {
    std::printf("check %s max_error=%.3e tolerance=%.3e worst_state=%zu %s\n", kernel.name().c_str(), worst, tolerance,
                worst_state, ok ? "ok" : "MISMATCH");
  }
  if (fk && &kernel == &reference) {  // only the reference iterates to convergence
    std::printf("fk %s max_leg_residual=%.3e mean_iterations=%.2f\n", kernel.name().c_str(), worst_residual,
                static_cast<double>(iterations) / static_cast<double>(pool.d.pose.size()));
  } else if (fk) {
    std::printf("fk %s max_leg_residual=%.3e\n", kernel.name().c_str(), worst_residual);
  }
  return ok;
}

int check_all(const Pool& pool, const std::vector<Kernel>& kernels) {
  bool ok = true;
  for (const Kernel& kernel : kernels) {
    const Kernel* reference = find(kernels, kernel.function, kReference);
    if (reference == nullptr) continue;  // the overhead baseline
    ok = check_kernel(pool, kernel, *reference) && ok;
  }
  return ok ? 0 : 1;
}

int usage(const char* message) {
  std::fprintf(stderr, "benchmark_driver: %s\nusage: benchmark_driver --list | --check | --kernel NAME --calls N\n",
               message);
  return 2;
}

int run(const std::vector<std::string>& args) {
  const Pool pool = make_pool(params::default_params());
  std::vector<Kernel> kernels = kinematics_kernels(pool);
  for (Kernel& k : dynamics_kernels(pool)) kernels.push_back(std::move(k));
  kernels.push_back({"overhead", "empty", [](std::size_t, Sink&) {}});  // loop + dispatch cost alone

  if (args.size() == 1 && args[0] == "--list") {
    for (const Kernel& k : kernels) std::printf("%s\n", k.name().c_str());
    return 0;
  }
  if (args.size() == 1 && args[0] == "--check") return check_all(pool, kernels);
  if (args.size() == 4 && args[0] == "--kernel" && args[2] == "--calls") {
    const auto it = std::find_if(kernels.begin(), kernels.end(), [&](const Kernel& k) { return k.name() == args[1]; });
    if (it == kernels.end()) return usage(("unknown kernel '" + args[1] + "' (see --list)").c_str());
    char* end = nullptr;
    const unsigned long long calls = std::strtoull(args[3].c_str(), &end, 10);
    if (end == args[3].c_str() || *end != '\0') return usage(("--calls: not a count: '" + args[3] + "'").c_str());
    Sink sink;
    flightsim_bench_measured_calls(&*it, calls, pool.d.pose.size(), &sink);
    return 0;
  }
  return usage("bad arguments");
}

}  // namespace
}  // namespace flightsim::bench

int main(int argc, char** argv) { return flightsim::bench::run(std::vector<std::string>(argv + 1, argv + argc)); }
