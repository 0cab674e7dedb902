// Workspace - every stated limit and the homogeneous condition number at many poses, on all cores.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/workspace/limits.h"

namespace flightsim::workspace {

/// One pose's verdict: the smallest normalised margin (>= 0 inside, limits.h) and, inside only, κ.
struct PoseEvaluation {
  LimitMargin smallest{};
  double condition = 0;  ///< homogeneous condition number (MODEL.md); NaN for a pose outside the limits
  bool inside() const { return smallest.margin >= 0; }
};

/// Called now and then with the number of poses done and the total, from the calling thread.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/// A machine's limits and conditioning, evaluated pose by pose.
class PoseEvaluator {
 public:
  /// Throws params::InputError when `params` states no leg limits (Limits' own checks apply too).
  explicit PoseEvaluator(params::Params params);
  PoseEvaluation operator()(const params::Vec6& pose) const;
  const Limits& limits() const { return limits_; }
  const params::Params& params() const { return params_; }

 private:
  params::Params params_;
  Limits limits_;
};

/// Threads evaluate_poses runs on: every hardware thread.
unsigned evaluation_threads();

/// evaluator(poses[i]) for every i, spread over evaluation_threads() threads (the one place that chooses how
/// poses are evaluated in bulk). `progress` may be empty.
std::vector<PoseEvaluation> evaluate_poses(const PoseEvaluator& evaluator, std::span<const params::Vec6> poses,
                                           const Progress& progress);

}  // namespace flightsim::workspace
