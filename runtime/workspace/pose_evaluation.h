// Workspace - every stated limit and the homogeneous condition number at many poses: the generated scan
// kernels on SIMD lanes and all cores (scan_kernels.h, runtime/batch/).
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/batch/options.h"
#include "runtime/workspace/limits.h"
#include "runtime/workspace/scan_kernels.h"

namespace flightsim::workspace {

/// One pose's verdict: the smallest normalised margin (>= 0 inside, limits.h) and, inside only, κ.
struct PoseEvaluation {
  LimitMargin smallest{};
  double condition = 0;  ///< homogeneous condition number (MODEL.md); NaN for a pose outside the limits
  bool inside() const { return smallest.margin >= 0; }
};

/// Called now and then with the number of poses done and the total, from the calling thread.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/// A machine's limits and conditioning: one pose at a time through Limits (the names, the excursions'
/// bisection), and in bulk through the generated scan kernels, which compute the same margins with the
/// same indices (tests/workspace/pose_evaluation_test.cpp).
class PoseEvaluator {
 public:
  /// Throws params::InputError when `params` states no leg limits (Limits' own checks apply too).
  explicit PoseEvaluator(params::Params params);
  /// One pose through Limits (a JacobiSVD for κ).
  PoseEvaluation operator()(const params::Vec6& pose) const;
  /// Every pose through the generated kernels, spread as `options` says. The geometric limits come from
  /// one kernel; 1 / κ from inverse_condition, at every pose when the file states max_condition (the
  /// condition limit, index kConditionLimit, takes part like any other, the lower index winning a tie)
  /// and otherwise only at the poses inside. κ is condition_or_singular(1 / (1 / κ)) inside, NaN outside.
  /// Throws std::invalid_argument unless `out` holds poses.size() values.
  void evaluate(std::span<const params::Vec6> poses, std::span<PoseEvaluation> out,
                const batch::Options& options = {}) const;
  const Limits& limits() const { return limits_; }
  const params::Params& params() const { return params_; }

 private:
  params::Params params_;
  Limits limits_;
  ScanKernels kernels_;
};

/// Threads evaluate_poses runs on: every hardware thread.
unsigned evaluation_threads();

/// evaluator.evaluate of every pose on evaluation_threads() threads kept for the whole call, in chunks
/// that report progress between them (the one place that chooses how poses are evaluated in bulk).
/// `progress` may be empty.
std::vector<PoseEvaluation> evaluate_poses(const PoseEvaluator& evaluator, std::span<const params::Vec6> poses,
                                           const Progress& progress);

}  // namespace flightsim::workspace
