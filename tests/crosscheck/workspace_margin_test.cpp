// The generated workspace_margin against runtime/workspace's Limits (the CLI's limit checks): the baked
// solver of a file stating every limit, the committed default solver (leg limits only) and the
// runtime-parameter solver on random general mechanisms with random hinge axes, in float and double.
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
#include "runtime/reference/reference.h"
#include "runtime/workspace/limits.h"
#include "support/generated_params.h"
#include "support/mechanism_params.h"
#include "workspace_limits_solver.hpp"

namespace flightsim {
namespace {

using workspace::kLimitCount;

/// How far a generated margin may be from the reference one, per limit (units of the margin, 1), for a
/// solver in T: the propagated rounding of both sides, bounded as follows (u: T's unit roundoff; scale: the
/// size of the coordinates, |p| + max |a_i| + max |b_i|; L: the shortest leg).
/// - legs: each coordinate of l_i takes up to ~8 roundings of numbers of size `scale` and the norm 2 more,
///   |dL| <= 16 u scale, over the stroke.
/// - joints: the unit vectors move by |dl| / L, the axes by u, the half-angle steps and the series add a
///   few ulps of pi; the double reference's acos(clamped dot) errs by u_d / sin(theta), at most
///   sqrt(2 u_d) at 0 and pi. Over the limit angle.
/// - pairs: the distance is 1-Lipschitz in the segments' end points (64 u scale covers both ends and the
///   candidates' sums). Over leg_diameter.
/// - condition: the scaled Jacobian's entries carry ~16 u scale / L relative error, each Jacobi rotation
///   ~4 u of the two rows it turns (30 rotations per row), so ||dJ|| <= (16 scale / L + 120) u ||J||_F
///   <= that times sqrt(6) sigma_max; Weyl's bound moves sigma_min / sigma_max by twice that, and the
///   margin max_condition / kappa - 1 by max_condition times it (plus the reference's own 6 u_d rank
///   threshold). The reference's kappa is from a double SVD.
struct Tolerances {
  std::array<double, kLimitCount> of{};
};
template <typename T>
Tolerances tolerances(const params::Params& p, const params::Vec6& pose, const std::vector<double>& reference) {
  constexpr double u = std::numeric_limits<T>::epsilon() / 2;
  constexpr double u_d = std::numeric_limits<double>::epsilon() / 2;
  const ref::Mechanism mech = ref::mechanism_of(p);
  double hinges = 0;
  for (std::size_t i = 0; i < 6; ++i)
    hinges = std::max(hinges, mech.base_hinges[i].norm() + mech.platform_hinges[i].norm());
  const double scale = pose.head<3>().norm() + p.h + hinges;
  const double shortest = ref::leg_lengths(mech, pose).minCoeff();
  const double dl = 16 * u * scale;
  Tolerances t;
  for (int i = 0; i < 6; ++i)
    t.of[static_cast<std::size_t>(i)] = (dl + 4 * u) / (p.limits->leg_max - p.limits->leg_min);
  const auto joint = [&](std::optional<double> limit, int first) {
    if (!limit) return;
    for (int i = 0; i < 6; ++i) {
      const double margin = reference[static_cast<std::size_t>(first + i)];
      const double theta = (1 - margin) * *limit;
      const double acos_error = std::min(8 * u_d / std::max(std::sin(theta), 1e-300), std::sqrt(16 * u_d));
      t.of[static_cast<std::size_t>(first + i)] =
          (2 * dl / shortest + 4 * u + 32 * u * std::numbers::pi + acos_error) / *limit;
    }
  };
  joint(p.limits->base_joint_angle, workspace::kBaseJointLimit);
  joint(p.limits->platform_joint_angle, workspace::kPlatformJointLimit);
  if (p.limits->leg_diameter)
    for (int k = 0; k < 15; ++k)
      t.of[static_cast<std::size_t>(workspace::kClearanceLimit + k)] = 64 * u * scale / *p.limits->leg_diameter + 8 * u;
  if (p.limits->max_condition)
    t.of[workspace::kConditionLimit] =
        *p.limits->max_condition *
            (2 * std::sqrt(6.0) * std::sqrt(6.0) * (16 * scale / shortest + 120) * u + 12 * u_d) +
        4 * u;
  return t;
}

/// Counts which limit was the smallest, to show that the sample exercises several kinds.
using Winners = std::map<int, int>;

/// One pose: sign, index (where the two smallest reference margins are apart by more than their
/// tolerances) and value of the generated (margin, limit) against the reference margins.
template <typename T>
void check_pose(const params::Params& p, const workspace::Limits& limits, const params::Vec6& pose, T margin, T limit,
                Winners& winners) {
  const std::vector<double> reference = limits.margins(pose);
  const Tolerances tol = tolerances<T>(p, pose, reference);
  int best = -1, second = -1;
  for (int k = 0; k < kLimitCount; ++k) {
    if (!limits.active(k)) continue;
    const double m = reference[static_cast<std::size_t>(k)];
    if (best < 0 || m < reference[static_cast<std::size_t>(best)]) {
      second = best;
      best = k;
    } else if (second < 0 || m < reference[static_cast<std::size_t>(second)]) {
      second = k;
    }
  }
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
  using ref::testing::HingeLayout;
  Winners winners;
  for (int m = 0; m < 40; ++m) {
    const HingeLayout layout = std::array{HingeLayout::SixSix, HingeLayout::ThreeThree, HingeLayout::SixThree,
                                          HingeLayout::ThreeSix}[static_cast<std::size_t>(m % 4)];
    params::Params p = with_all_limits(test_support::params_of(random.mechanism(layout, 3)));
    for (std::size_t i = 0; i < 6; ++i) {  // mounting axes tilted up to ~0.3 rad from the defaults
      params::Vec3 nb(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3), 1.0), np(nb.y(), -nb.x(), -1.0);
      nb.normalize();
      np.normalize();
      p.base_hinge_axes[i] = {nb.x(), nb.y(), nb.z()};
      p.platform_hinge_axes[i] = {np.x(), np.y(), np.z()};
    }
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

}  // namespace
}  // namespace flightsim
