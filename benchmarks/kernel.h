// Benchmarks - one measurable call ("kernel"): a function of the model in one variant (generated,
// reference, SymPy, GiNaC, hand-written), reading its inputs from a state pool and writing its result to a Sink.
//
// Every variant is reached the same way, through one std::function call from a loop in another
// translation unit, so no variant gains from being inlined into the benchmark loop and the dispatch
// cost (a few ns, measured by the `overhead/empty` kernel of benchmark_driver) is the same for all.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "benchmarks/bench_pool.h"

namespace flightsim::bench {

/// Where kernels write their results: one slot per result shape and scalar. Benchmarks hand it to
/// benchmark::DoNotOptimize after every call, which keeps every store alive.
struct Sink {
  Vec3T<double> v3;
  Vec6T<double> v6;
  Vec9T<double> v9;
  Eigen::Matrix<double, 6, 6> m6;
  Eigen::Matrix<double, 9, 9> m9;
  Vec3T<float> v3f;
  Vec6T<float> v6f;
  Vec9T<float> v9f;
  Eigen::Matrix<float, 6, 6> m6f;
  Eigen::Matrix<float, 9, 9> m9f;
  int iterations = 0;  ///< Newton steps of an iterate-to-convergence forward kinematics
};

/// The pool's columns in scalar T (double or float).
template <typename T>
const States<T>& states_of(const Pool& pool) {
  if constexpr (std::is_same_v<T, float>) {
    return pool.f;
  } else {
    return pool.d;
  }
}

/// The sink slots of scalar T (double or float).
template <typename T>
Vec3T<T>& v3_of(Sink& sink) {
  if constexpr (std::is_same_v<T, float>) {
    return sink.v3f;
  } else {
    return sink.v3;
  }
}
template <typename T>
Vec6T<T>& v6_of(Sink& sink) {
  if constexpr (std::is_same_v<T, float>) {
    return sink.v6f;
  } else {
    return sink.v6;
  }
}
template <typename T>
Vec9T<T>& v9_of(Sink& sink) {
  if constexpr (std::is_same_v<T, float>) {
    return sink.v9f;
  } else {
    return sink.v9;
  }
}
template <typename T>
Eigen::Matrix<T, 6, 6>& m6_of(Sink& sink) {
  if constexpr (std::is_same_v<T, float>) {
    return sink.m6f;
  } else {
    return sink.m6;
  }
}
template <typename T>
Eigen::Matrix<T, 9, 9>& m9_of(Sink& sink) {
  if constexpr (std::is_same_v<T, float>) {
    return sink.m9f;
  } else {
    return sink.m9;
  }
}

/// Variant names, as they appear in benchmark names `<function>/<variant>` and in RESULTS.md.
inline constexpr const char* kGenerated = "generated";             ///< gen_default, double
inline constexpr const char* kGeneratedFloat = "generated_float";  ///< gen_default, float
inline constexpr const char* kGeneratedParam = "generated_param";  ///< gen with a runtime Params<double>
inline constexpr const char* kReference = "reference";             ///< hand-written flightsim::ref
inline constexpr const char* kSympy = "sympy";                     ///< flightsim::peers::sympy
inline constexpr const char* kGinac = "ginac";                     ///< flightsim::peers::ginac
inline constexpr const char* kHand = "hand";                       ///< flightsim::peers::hand, double
inline constexpr const char* kHandFloat = "hand_float";            ///< flightsim::peers::hand, float
/// gen_default generated with --trig std (std::sin / std::cos instead of the inline sin_cos kernel)
inline constexpr const char* kGeneratedStdTrig = "generated_std_trig";
inline constexpr const char* kGeneratedStdTrigFloat = "generated_std_trig_float";

/// True for the single-precision variants (their names end in "_float"; they fill the sink's float slots).
inline bool is_single_precision(const std::string& variant) {
  const std::string suffix = "_float";
  return variant.size() >= suffix.size() && variant.compare(variant.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// One function in one variant. `run(k, sink)` evaluates the function at state k of the pool the
/// kernel was made with (k < pool size; the pool must outlive the kernel) and stores into `sink`.
struct Kernel {
  std::string function;  ///< e.g. "leg_lengths"
  std::string variant;   ///< one of the k* names above
  std::function<void(std::size_t, Sink&)> run;

  /// "<function>/<variant>", the benchmark name.
  std::string name() const { return function + "/" + variant; }
};

/// The kernels of one area (kinematics: leg_lengths, leg_jacobian, leg_rates, forward_kinematics;
/// dynamics: inverse_dynamics, forward_dynamics, mass_matrix) in every variant this build has. Peer
/// variants are present only when their targets were built (FLIGHTSIM_HAVE_*_PEER).
std::vector<Kernel> kinematics_kernels(const Pool& pool);
std::vector<Kernel> dynamics_kernels(const Pool& pool);

// Per-variant halves of the tables above, one translation unit each (kernels_*.cpp).
std::vector<Kernel> kinematics_generated_kernels(const Pool& pool);
std::vector<Kernel> kinematics_reference_kernels(const Pool& pool);
std::vector<Kernel> kinematics_peer_kernels(const Pool& pool);
std::vector<Kernel> dynamics_generated_kernels(const Pool& pool);
std::vector<Kernel> dynamics_reference_kernels(const Pool& pool);
std::vector<Kernel> dynamics_peer_kernels(const Pool& pool);
// leg_lengths and inverse_dynamics of the --trig std solver (kernels_std_trig.cpp).
std::vector<Kernel> kinematics_std_trig_kernels(const Pool& pool);
std::vector<Kernel> dynamics_std_trig_kernels(const Pool& pool);

}  // namespace flightsim::bench
