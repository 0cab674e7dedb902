// Workspace - pose evaluation in bulk (see pose_evaluation.h).
#include "runtime/workspace/pose_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "runtime/batch/workers.h"

namespace flightsim::workspace {
namespace {

/// Poses per progress report at least (a few ms of kernel work: the workers stay awake between chunks).
constexpr std::size_t kSmallestChunk = 16384;
/// At most this many chunks (progress reports) per scan.
constexpr std::size_t kMostChunks = 50;

const params::Params& with_leg_limits(const params::Params& params) {
  if (!params.limits)
    throw params::InputError(
        "the parameter file states no \"limits\": the workspace needs at least leg_min and leg_max (m)");
  return params;
}

double condition_from_inverse(double inverse) { return condition_or_singular(1.0 / inverse); }

}  // namespace

PoseEvaluator::PoseEvaluator(params::Params params)
    : params_(std::move(params)), limits_(with_leg_limits(params_)), kernels_(params_) {}

PoseEvaluation PoseEvaluator::operator()(const params::Vec6& pose) const {
  PoseEvaluation result{limits_.smallest(pose), std::nan("")};
  if (result.inside()) result.condition = limits_.condition(pose);
  return result;
}

void PoseEvaluator::evaluate(std::span<const params::Vec6> poses, std::span<PoseEvaluation> out,
                             const batch::Options& options) const {
  if (out.size() != poses.size()) throw std::invalid_argument("PoseEvaluator::evaluate: one result per pose");
  constexpr double kOutside = std::numeric_limits<double>::quiet_NaN();
  std::vector<LimitMargin> margins(poses.size());
  kernels_.geometric_margins(poses, margins, options);
  if (const std::optional<double> max_condition = limits_.stated().max_condition) {
    std::vector<double> inverse(poses.size());
    kernels_.inverse_conditions(poses, inverse, options);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      // The generated workspace_margin's condition limit, offered last: it wins when smaller, and a NaN of
      // either side stays NaN (outside).
      const double condition_margin = *max_condition * inverse[k] - 1.0;
      const bool condition_wins = !std::isnan(margins[k].margin) && !(condition_margin >= margins[k].margin);
      const LimitMargin smallest = condition_wins ? LimitMargin{condition_margin, kConditionLimit} : margins[k];
      out[k] = {smallest, kOutside};
      if (out[k].inside()) out[k].condition = condition_from_inverse(inverse[k]);
    }
    return;
  }
  std::vector<params::Vec6> inside;
  std::vector<std::size_t> where;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    out[k] = {margins[k], kOutside};
    if (out[k].inside()) {
      inside.push_back(poses[k]);
      where.push_back(k);
    }
  }
  std::vector<double> inverse(inside.size());
  kernels_.inverse_conditions(inside, inverse, options);
  for (std::size_t i = 0; i < inside.size(); ++i) out[where[i]].condition = condition_from_inverse(inverse[i]);
}

unsigned evaluation_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::vector<PoseEvaluation> evaluate_poses(const PoseEvaluator& evaluator, std::span<const params::Vec6> poses,
                                           const Progress& progress) {
  std::vector<PoseEvaluation> results(poses.size());
  batch::Workers workers(evaluation_threads());
  const std::size_t chunk = std::max(kSmallestChunk, (poses.size() + kMostChunks - 1) / kMostChunks);
  for (std::size_t begin = 0; begin < poses.size(); begin += chunk) {
    const std::size_t count = std::min(chunk, poses.size() - begin);
    evaluator.evaluate(poses.subspan(begin, count), std::span(results).subspan(begin, count),
                       batch::Options{0, &workers});
    if (progress) progress(begin + count, poses.size());
  }
  if (progress && poses.empty()) progress(0, 0);
  return results;
}

}  // namespace flightsim::workspace
