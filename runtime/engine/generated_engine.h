// The generated parameterized solvers behind the Solver facade: one compiled variant per ring count,
// chosen by the file's number of rings and bound to its parameters once. Kept out of solver.h's
// includes of generated code, so that only the variants' translation units compile the large headers.
#pragma once

#include <functional>
#include <span>

#include "params/params.h"
#include "runtime/batch/options.h"
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim::generated_engine {

/// The functions of one generated solver with its Params<T> filled from one parameter set (sizes as
/// ref::: q of 6 + n, M of n).
struct BoundFunctions {
  std::function<params::Vec6(const params::Vec6& pose)> leg_lengths;
  std::function<params::Mat6(const params::Vec6& pose)> leg_jacobian;
  std::function<params::Vec6(const params::Vec6& pose, const params::Vec6& pose_rate)> leg_rates;
  std::function<params::Vec6(const params::Vec6& pose, const params::Vec6& pose_rate, const params::Vec6& pose_acc)>
      leg_accelerations;
  std::function<params::Efforts(const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd)>
      inverse_dynamics;
  std::function<params::VecQ(const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
                             const params::VecM& M)>
      forward_dynamics;
  /// det W of the ring axes at q: the generated function for three rings, 1 for fewer.
  std::function<double(const params::VecQ& q)> gimbal_determinant;

  // The same functions for every state of equal-length spans at once, on SIMD lanes and threads
  // (runtime/batch/): the values of one call per state.
  std::function<void(std::span<const params::Vec6> poses, std::span<params::Vec6> lengths, const batch::Options&)>
      leg_lengths_batch;
  std::function<void(std::span<const params::Vec6> poses, std::span<params::Mat6> jacobians, const batch::Options&)>
      leg_jacobian_batch;
  std::function<void(std::span<const params::Vec6> poses, std::span<const params::Vec6> pose_rates,
                     std::span<params::Vec6> leg_rates, const batch::Options&)>
      leg_rates_batch;
  std::function<void(std::span<const params::VecQ> q, std::span<const params::VecQ> qd,
                     std::span<const params::VecQ> qdd, std::span<params::Efforts> efforts, const batch::Options&)>
      inverse_dynamics_batch;
};

/// The generated solver for p's ring count with p's values converted to its Params<T>. Throws
/// params::InputError when no generated solver for that ring count is compiled in (it never answers
/// through the reference instead).
BoundFunctions bind(const params::Params& p);

}  // namespace flightsim::generated_engine
