// Tests - the bulk pose evaluation on the generated scan kernels (scan_kernels.h) against the pose-by-pose
// one on workspace::Limits: the default machine (leg limits only: stroke_margin, κ inside only), the same
// with max_condition (stroke_margin and κ everywhere) and a machine stating every limit with two tilted
// hinge axes (geometric_margin), on poses of a box wider than the workspace and on poses within rounding
// of its boundary; and non-finite poses.
#include "runtime/workspace/pose_evaluation.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "params/params.h"
#include "support/workspace_tolerances.h"

namespace flightsim::workspace {
namespace {

/// Uniform poses of the box |q1..q3| <= translation, |q4..q6| <= rotation.
std::vector<params::Vec6> box_poses(std::mt19937_64& rng, std::size_t count, double translation, double rotation) {
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<params::Vec6> poses(count);
  for (params::Vec6& pose : poses)
    for (int j = 0; j < 6; ++j) pose[j] = unit(rng) * (j < 3 ? translation : rotation);
  return poses;
}

/// Poses at and within a few ulps to 1e-6 (relative) of the boundary: along random rays from home,
/// the crossing of Limits' smallest margin through 0 found by bisection.
std::vector<params::Vec6> boundary_poses(std::mt19937_64& rng, const Limits& limits, std::size_t rays) {
  std::vector<params::Vec6> poses;
  for (const params::Vec6& direction : box_poses(rng, rays, 1.0, 1.0)) {
    double inside = 0, outside = 1;
    if (limits.smallest(direction).margin >= 0) continue;  // the box corner is inside: no crossing found
    for (int step = 0; step < 60; ++step) {
      const double middle = (inside + outside) / 2;
      (limits.smallest(middle * direction).margin >= 0 ? inside : outside) = middle;
    }
    for (double offset : {0.0, 4e-16, -4e-16, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6})
      poses.push_back((inside * (1 + offset)) * direction);
  }
  return poses;
}

struct Agreement {
  std::size_t inside = 0, index_checked = 0, condition_checked = 0, condition_limit = 0;
};

/// One pose: the kernel evaluation against Limits' margins and condition number, within the
/// tolerances derived in support/workspace_tolerances.h (the runtime solver is double).
void check_against_limits(const PoseEvaluator& evaluator, const params::Vec6& pose, const PoseEvaluation& kernel,
                          Agreement& agreement) {
  const Limits& limits = evaluator.limits();
  const params::Params& p = evaluator.params();
  const std::vector<double> reference = limits.margins(pose);
  const test_support::MarginTolerances tol = test_support::margin_tolerances<double>(p, pose, reference);
  const auto [best, second] = test_support::two_smallest(limits, reference);
  const auto r = [&](int k) { return reference[static_cast<std::size_t>(k)]; };
  const auto e = [&](int k) { return tol.of[static_cast<std::size_t>(k)]; };
  const int index = kernel.smallest.index;
  INFO("pose " << pose.transpose() << ": kernel " << kernel.smallest.margin << " at " << index << ", Limits " << r(best)
               << " at " << best);
  REQUIRE(limits.active(index));
  if (index == kConditionLimit) ++agreement.condition_limit;
  REQUIRE(std::abs(kernel.smallest.margin - r(index)) <= e(index));
  REQUIRE(std::abs(kernel.smallest.margin - r(best)) <= e(index) + e(best));
  if (std::abs(r(best)) > e(best)) REQUIRE(kernel.inside() == (r(best) >= 0));
  if (second < 0 || r(second) - r(best) > e(best) + e(second)) {
    REQUIRE(index == best);
    ++agreement.index_checked;
  }
  if (!kernel.inside()) {
    REQUIRE(std::isnan(kernel.condition));
    return;
  }
  ++agreement.inside;
  // κ: relative within κ times the inverse's tolerance (first order, where that is below 1/2).
  const double kappa = limits.condition(pose);
  const double inverse_tol = test_support::inverse_condition_tolerance<double>(p, pose);
  INFO("kernel kappa " << kernel.condition << ", Limits kappa " << kappa);
  REQUIRE(kernel.condition >= 1);
  if (std::isfinite(kappa) && kappa * inverse_tol < 0.5) {
    REQUIRE(std::abs(kernel.condition - kappa) <=
            test_support::condition_relative_tolerance(kappa, inverse_tol) * kappa);
    ++agreement.condition_checked;
  }
}

Agreement check_machine(const params::Params& p, std::uint64_t seed, double translation, double rotation) {
  const PoseEvaluator evaluator(p);
  std::mt19937_64 rng(seed);
  std::vector<params::Vec6> poses = box_poses(rng, 3000, translation, rotation);
  const std::vector<params::Vec6> near = boundary_poses(rng, evaluator.limits(), 300);
  poses.insert(poses.end(), near.begin(), near.end());
  std::vector<PoseEvaluation> kernel(poses.size());
  evaluator.evaluate(poses, kernel);
  Agreement agreement;
  for (std::size_t k = 0; k < poses.size(); ++k) check_against_limits(evaluator, poses[k], kernel[k], agreement);
  std::cout << "[pose_evaluation] " << poses.size() << " poses (" << near.size()
            << " at the boundary): " << agreement.inside << " inside, index compared at " << agreement.index_checked
            << ", kappa at " << agreement.condition_checked << ", condition limit smallest at "
            << agreement.condition_limit << "\n";
  CHECK(near.size() >= 9 * 200);  // most rays cross the boundary
  CHECK(agreement.inside >= poses.size() / 10);
  CHECK(agreement.index_checked >= poses.size() / 2);
  CHECK(agreement.condition_checked >= agreement.inside * 9 / 10);
  return agreement;
}

/// tests/crosscheck/workspace_limits.json (every limit stated) with base hinge 6 and platform hinge 2
/// mounted off their default axes.
params::Params all_limits_machine() {
  params::Params p = params::load_params_file(FLIGHTSIM_WORKSPACE_ALL_LIMITS);
  const params::Vec3 base = params::Vec3(0.1, 0, 1).normalized(), platform = params::Vec3(0, 0.15, -1).normalized();
  p.base_hinge_axes[5] = {base.x(), base.y(), base.z()};
  p.platform_hinge_axes[1] = {platform.x(), platform.y(), platform.z()};
  return p;
}

TEST_CASE("the kernels agree with Limits on the default machine (leg limits only)") {
  check_machine(params::default_params(), 1406, 0.6, 0.8);
}

TEST_CASE("the kernels agree with Limits on the default machine with a condition limit") {
  params::Params p = params::default_params();
  p.limits->max_condition = 3.0;  // binds inside the stroke (κ reaches ~3.3 there)
  CHECK(check_machine(p, 1409, 0.6, 0.8).condition_limit > 100);
}

TEST_CASE("the kernels agree with Limits on a machine stating every limit, two hinge axes tilted") {
  check_machine(all_limits_machine(), 1407, 0.4, 0.6);
}

TEST_CASE("non-finite poses come out outside the limits") {
  const PoseEvaluator evaluator(all_limits_machine());
  constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<params::Vec6> poses(6, params::Vec6::Zero());
  poses[0][0] = nan;
  poses[1][2] = inf;
  poses[2][3] = -inf;
  poses[3][5] = nan;
  poses[4][4] = inf;
  std::vector<PoseEvaluation> out(poses.size());
  evaluator.evaluate(poses, out);
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    INFO("pose " << poses[k].transpose());
    CHECK_FALSE(out[k].inside());
    CHECK(std::isnan(out[k].condition));
  }
  CHECK(out.back().inside());  // home, in the same packet as the others
}

TEST_CASE("evaluate_poses: the chunks give the same values as one call, progress rises to the total") {
  const PoseEvaluator evaluator(params::default_params());
  std::mt19937_64 rng(1408);
  const std::vector<params::Vec6> poses = box_poses(rng, 70001, 0.5, 0.6);  // five chunks of 16384 at most
  std::vector<PoseEvaluation> whole(poses.size());
  evaluator.evaluate(poses, whole);
  std::vector<std::size_t> reports;
  const std::vector<PoseEvaluation> chunked =
      evaluate_poses(evaluator, poses, [&reports](std::size_t done, std::size_t total) {
        CHECK(total == 70001);
        reports.push_back(done);
      });
  REQUIRE(chunked.size() == poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    REQUIRE(chunked[k].smallest.index == whole[k].smallest.index);
    REQUIRE(chunked[k].smallest.margin == whole[k].smallest.margin);
    REQUIRE((chunked[k].condition == whole[k].condition ||
             (std::isnan(chunked[k].condition) && std::isnan(whole[k].condition))));
  }
  CHECK(reports == std::vector<std::size_t>{16384, 32768, 49152, 65536, 70001});
}

TEST_CASE("a file without leg limits has no workspace") {
  params::Params p = params::default_params();
  p.limits.reset();
  CHECK_THROWS_AS(PoseEvaluator(p), params::InputError);
}

}  // namespace
}  // namespace flightsim::workspace
