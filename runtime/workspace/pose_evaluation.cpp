// Workspace - pose evaluation in bulk (see pose_evaluation.h).
#include "runtime/workspace/pose_evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace flightsim::workspace {
namespace {

constexpr std::size_t kChunk = 512;  // poses per work item: long enough to amortise the atomic, short for balance

const params::Params& with_leg_limits(const params::Params& params) {
  if (!params.limits)
    throw params::InputError(
        "the parameter file states no \"limits\": the workspace needs at least leg_min and leg_max (m)");
  return params;
}

}  // namespace

PoseEvaluator::PoseEvaluator(params::Params params) : params_(std::move(params)), limits_(with_leg_limits(params_)) {}

PoseEvaluation PoseEvaluator::operator()(const params::Vec6& pose) const {
  PoseEvaluation result{limits_.smallest(pose), std::nan("")};
  if (result.inside()) result.condition = limits_.condition(pose);
  return result;
}

unsigned evaluation_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::vector<PoseEvaluation> evaluate_poses(const PoseEvaluator& evaluator, std::span<const params::Vec6> poses,
                                           const Progress& progress) {
  std::vector<PoseEvaluation> results(poses.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  auto work = [&](bool reports) {
    for (std::size_t begin = next.fetch_add(kChunk); begin < poses.size(); begin = next.fetch_add(kChunk)) {
      const std::size_t end = std::min(poses.size(), begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) results[i] = evaluator(poses[i]);
      const std::size_t finished = done.fetch_add(end - begin) + (end - begin);
      if (reports && progress) progress(finished, poses.size());
    }
  };
  const unsigned helpers = evaluation_threads() - 1;
  std::vector<std::jthread> threads;
  for (unsigned t = 0; t < helpers && t * kChunk < poses.size(); ++t) threads.emplace_back(work, false);
  work(true);
  threads.clear();  // joins
  if (progress) progress(poses.size(), poses.size());
  return results;
}

}  // namespace flightsim::workspace
