// The generated workspace_margin against runtime/workspace's Limits (the CLI's limit checks): the baked
// solver of a file stating every limit, the committed default solver (leg limits only) and the
// runtime-parameter solver on random general mechanisms with random hinge axes, in float and double; and
// the workspace scans' kernels (stroke_margin, geometric_margin, inverse_condition) on such mechanisms.
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
#include "params/params.h"
#include "reference/random_mechanism.h"
#include "runtime/engine/generated_params.h"
#include "runtime/reference/reference.h"
#include "runtime/workspace/limits.h"
#include "support/generated_params.h"
#include "support/mechanism_params.h"
#include "support/workspace_tolerances.h"
#include "workspace_limits_solver.hpp"
#include "workspace_scan_kernels.hpp"

namespace flightsim {
namespace {

using workspace::kLimitCount;

/// Counts which limit was the smallest, to show that the sample exercises several kinds.
using Winners = std::map<int, int>;

/// One pose: sign, index (where the two smallest reference margins are apart by more than their
/// tolerances) and value of the generated (margin, limit) against the reference margins.
template <typename T>
void check_pose(const params::Params& p, const workspace::Limits& limits, const params::Vec6& pose, T margin, T limit,
                Winners& winners) {
  const std::vector<double> reference = limits.margins(pose);
  const test_support::MarginTolerances tol = test_support::margin_tolerances<T>(p, pose, reference);
  const auto [best, second] = test_support::two_smallest(limits, reference);
  const int index = static_cast<int>(limit);
  INFO("pose " << pose.transpose() << ": generated " << static_cast<double>(margin) << " at " << index << ", reference "
               << reference[static_cast<std::size_t>(best)] << " at " << best);
  REQUIRE(static_cast<T>(index) == limit);
  REQUIRE(index >= 0);
  REQUIRE(index < kLimitCount);
  REQUIRE(limits.active(index));
  const auto r = [&](int k) { return reference[static_cast<std::size_t>(k)]; };
  const auto e = [&](int k) { return tol.of[static_cast<std::size_t>(k)]; };
  // Value: the generated margin is its limit's margin, and that limit is the smallest within rounding.
  REQUIRE(std::abs(static_cast<double>(margin) - r(index)) <= e(index));
  REQUIRE(r(index) <= r(best) + e(index) + e(best));
  if (std::abs(r(best)) > e(best)) REQUIRE((margin >= 0) == (r(best) >= 0));  // sign, outside rounding of 0
  if (second < 0 || r(second) - r(best) > e(best) + e(second)) REQUIRE(index == best);
  ++winners[best];
}

/// Poses of a box larger than the workspace, so that every kind of limit is crossed.
params::Vec6 wide_pose(ref::testing::RandomMechanisms& random, double translation, double rotation) {
  params::Vec6 pose;
  for (int j = 0; j < 6; ++j) pose[j] = random.uniform(-1, 1) * (j < 3 ? translation : rotation);
  return pose;
}

params::Params with_all_limits(params::Params p) {
  p.limits = params::LegLimits{0.9, 1.4};
  p.limits->base_joint_angle = 0.6;
  p.limits->platform_joint_angle = 0.6;
  p.limits->leg_diameter = 0.08;
  p.limits->max_condition = 50;
  return p;
}

using ref::testing::HingeLayout;

/// The layouts in turn: 6-6, 3-3, 6-3, 3-6.
HingeLayout layout_of(int m) {
  return std::array{HingeLayout::SixSix, HingeLayout::ThreeThree, HingeLayout::SixThree,
                    HingeLayout::ThreeSix}[static_cast<std::size_t>(m % 4)];
}

/// A random mechanism of `layout` stating every limit, its hinge mounting axes tilted up to ~0.3 rad
/// from the defaults.
params::Params tilted_mechanism(ref::testing::RandomMechanisms& random, HingeLayout layout) {
  params::Params p = with_all_limits(test_support::params_of(random.mechanism(layout, 3)));
  for (std::size_t i = 0; i < 6; ++i) {
    params::Vec3 nb(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3), 1.0), np(nb.y(), -nb.x(), -1.0);
    nb.normalize();
    np.normalize();
    p.base_hinge_axes[i] = {nb.x(), nb.y(), nb.z()};
    p.platform_hinge_axes[i] = {np.x(), np.y(), np.z()};
  }
  return p;
}

std::string summary(const Winners& w) {
  std::string out;
  for (const auto& [index, count] : w) out += " " + std::to_string(index) + ":" + std::to_string(count);
  return out;
}

TEMPLATE_TEST_CASE("workspace_margin of a baked solver stating every limit agrees with workspace::Limits", "", float,
                   double) {
  const params::Params p = params::load_params_file(FLIGHTSIM_WORKSPACE_LIMITS_PARAMS);
  const workspace::Limits limits(p);
  ref::testing::RandomMechanisms random(1401);
  Winners winners;
  for (int k = 0; k < 3000; ++k) {
    const params::Vec6 pose = wide_pose(random, 0.4, 0.6).template cast<TestType>().template cast<double>();
    TestType margin, limit;
    gen_workspace_limits::workspace_margin<TestType>(pose.template cast<TestType>(), margin, limit);
    check_pose<TestType>(p, limits, pose, margin, limit, winners);
  }
  std::cout << "[workspace_margin] baked, smallest limit counts:" << summary(winners) << "\n";
  CHECK(winners.size() >= 4);  // legs, joints, pairs and the condition number all occur
}

TEMPLATE_TEST_CASE("workspace_margin of the committed default solver checks the leg limits alone", "", float, double) {
  const params::Params p = params::default_params();
  const workspace::Limits limits(p);
  ref::testing::RandomMechanisms random(1402);
  Winners winners;
  for (int k = 0; k < 1000; ++k) {
    const params::Vec6 pose = wide_pose(random, 0.4, 0.6).template cast<TestType>().template cast<double>();
    TestType margin, limit;
    gen_default::workspace_margin<TestType>(pose.template cast<TestType>(), margin, limit);
    check_pose<TestType>(p, limits, pose, margin, limit, winners);
  }
  CHECK(winners.rbegin()->first < 6);
}

TEMPLATE_TEST_CASE("workspace_margin of the runtime-parameter solver agrees on random general mechanisms", "", float,
                   double) {
  ref::testing::RandomMechanisms random(1403);
  Winners winners;
  for (int m = 0; m < 40; ++m) {
    const HingeLayout layout = layout_of(m);
    params::Params p = tilted_mechanism(random, layout);
    if (m % 3 == 1) {  // limits that bind often, so that clearances and the condition number win too
      p.limits->base_joint_angle.reset();
      p.limits->platform_joint_angle.reset();
      p.limits->leg_diameter = 0.5;
      p.limits->max_condition = 6;
    }
    if (m % 5 == 4) p.limits->leg_diameter.reset();  // an unstated limit: 0 in Params<T>
    if (m % 7 == 6) p.limits->max_condition.reset();
    if constexpr (std::is_same_v<TestType, float>) p = test_support::rounded_to_float(p);
    const workspace::Limits limits(p);
    const gen::Params<TestType> bound = test_support::to_generated<TestType>(p);
    for (int k = 0; k < 150; ++k) {
      const params::Vec6 pose = wide_pose(random, 0.3, 0.5).template cast<TestType>().template cast<double>();
      TestType margin, limit;
      gen::workspace_margin<TestType>(bound, pose.template cast<TestType>(), margin, limit);
      INFO("mechanism " << m << " (" << ref::testing::layout_name(layout) << ")");
      check_pose<TestType>(p, limits, pose, margin, limit, winners);
    }
  }
  std::cout << "[workspace_margin] runtime parameters, smallest limit counts:" << summary(winners) << "\n";
  CHECK(winners.size() >= 4);
  CHECK(winners.upper_bound(workspace::kClearanceLimit - 1) != winners.lower_bound(workspace::kConditionLimit));
  CHECK(winners.contains(workspace::kConditionLimit));
}

/// The generated 1 / κ against the reference's homogeneous_condition (JacobiSVD): the inverse within
/// inverse_condition_tolerance, and so κ within that times κ relative (first order, checked where it
/// is below 1/2); a reference singularity (κ = ∞) must come out at most the tolerance.
template <typename T>
void check_inverse_condition(const params::Params& p, const params::Vec6& pose, T generated) {
  const double kappa = workspace::homogeneous_condition(p, pose);
  const double tol = test_support::inverse_condition_tolerance<T>(p, pose);
  INFO("pose " << pose.transpose() << ": generated 1/kappa " << static_cast<double>(generated) << ", reference kappa "
               << kappa << ", tolerance " << tol);
  REQUIRE(std::isfinite(static_cast<double>(generated)));
  REQUIRE(std::abs(static_cast<double>(generated) - 1.0 / kappa) <= tol);
  if (std::isfinite(kappa) && kappa * tol < 0.5) {
    const double relative = test_support::condition_relative_tolerance(kappa, tol);
    REQUIRE(std::abs(1.0 / static_cast<double>(generated) - kappa) <= relative * kappa);
  }
}

/// p as the scan kernels' hexapod Params<T> (their limits ignore the rings).
template <typename T>
gen_workspace_scan::Params<T> scan_params(params::Params p) {
  p.rings.clear();
  return generated_engine::filled_from(p, gen_workspace_scan::default_params<T>());
}

/// p with only the limits stroke_margin covers (the stroke) or geometric_margin covers (all but κ).
params::Params stroke_limits(params::Params p) {
  p.limits = params::LegLimits{p.limits->leg_min, p.limits->leg_max};
  return p;
}
params::Params geometric_limits(params::Params p) {
  p.limits->max_condition.reset();
  return p;
}

TEMPLATE_TEST_CASE("the workspace scan kernels agree with Limits and homogeneous_condition on random mechanisms", "",
                   float, double) {
  ref::testing::RandomMechanisms random(1405);
  Winners stroke_winners, geometric_winners;
  for (int m = 0; m < 20; ++m) {
    const HingeLayout layout = layout_of(m);
    params::Params p = tilted_mechanism(random, layout);
    if (m % 3 == 1) p.limits->leg_diameter = 0.5;        // clearances that bind often
    if (m % 5 == 4) p.limits->base_joint_angle.reset();  // an unstated limit: 0 in Params<T>
    if constexpr (std::is_same_v<TestType, float>) p = test_support::rounded_to_float(p);
    const params::Params stroke = stroke_limits(p), geometric = geometric_limits(p);
    const workspace::Limits stroke_check(stroke), geometric_check(geometric);
    const gen_workspace_scan::Params<TestType> bound = scan_params<TestType>(p);
    for (int k = 0; k < 100; ++k) {
      const params::Vec6 pose = wide_pose(random, 0.3, 0.5).template cast<TestType>().template cast<double>();
      const Eigen::Matrix<TestType, 6, 1> q = pose.template cast<TestType>();
      INFO("mechanism " << m << " (" << ref::testing::layout_name(layout) << ")");
      TestType margin, limit;
      gen_workspace_scan::stroke_margin<TestType>(bound, q, margin, limit);
      check_pose<TestType>(stroke, stroke_check, pose, margin, limit, stroke_winners);
      gen_workspace_scan::geometric_margin<TestType>(bound, q, margin, limit);
      check_pose<TestType>(geometric, geometric_check, pose, margin, limit, geometric_winners);
      check_inverse_condition<TestType>(p, pose, gen_workspace_scan::inverse_condition<TestType>(bound, q));
    }
  }
  std::cout << "[scan kernels] smallest limit counts, stroke_margin:" << summary(stroke_winners)
            << "; geometric_margin:" << summary(geometric_winners) << "\n";
  CHECK(stroke_winners.size() >= 4);
  CHECK_FALSE(geometric_winners.contains(workspace::kConditionLimit));
  CHECK(geometric_winners.upper_bound(workspace::kClearanceLimit - 1) != geometric_winners.end());
  CHECK(geometric_winners.lower_bound(workspace::kBaseJointLimit) !=
        geometric_winners.lower_bound(workspace::kClearanceLimit));
}

TEMPLATE_TEST_CASE("inverse_condition of the scan kernels is 0 within rounding at an exact singularity", "", float,
                   double) {
  // The default machine's exact singularity (MODEL.md: a yaw of pi/2 lines the legs up pairwise).
  const params::Params defaults = params::default_params();
  params::Vec6 singular = params::Vec6::Zero();
  singular[5] = std::numbers::pi / 2;
  CHECK(std::isinf(workspace::homogeneous_condition(defaults, singular)));
  const params::Vec6 rounded = singular.template cast<TestType>().template cast<double>();
  check_inverse_condition<TestType>(defaults, rounded,
                                    gen_workspace_scan::inverse_condition<TestType>(scan_params<TestType>(defaults),
                                                                                    rounded.template cast<TestType>()));
}

}  // namespace
}  // namespace flightsim
