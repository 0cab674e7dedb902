// The rounding a generated workspace kernel (workspace_margin, inverse_condition) may differ by from
// runtime/workspace's Limits, derived per limit: shared by the kernel crosschecks and the workspace
// scans' tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "params/params.h"
#include "runtime/reference/reference.h"
#include "runtime/workspace/limits.h"

namespace flightsim::test_support {

/// The size of the numbers a pose's leg geometry is computed from (m): |p| + h + max_i (|b_i| + |a_i|).
inline double workspace_scale(const params::Params& p, const params::Vec6& pose) {
  const ref::Mechanism mech = ref::mechanism_of(p);
  double hinges = 0;
  for (std::size_t i = 0; i < 6; ++i)
    hinges = std::max(hinges, mech.base_hinges[i].norm() + mech.platform_hinges[i].norm());
  return pose.head<3>().norm() + p.h + hinges;
}

/// How far the generated inverse_condition (a solver in T) may be from the reference's 1 / κ (a double
/// JacobiSVD), absolute: the scaled Jacobian's entries carry ~16 u scale / L relative error (L the
/// shortest leg), each of the 30 Jacobi rotations a row takes part in ~4 u of the rows it turns, so
/// ||dJ|| <= (16 scale / L + 120) u ||J||_F <= that times sqrt(6) sigma_max; Weyl's bound moves sigma_min
/// and sigma_max by ||dJ|| each, so sigma_min / sigma_max by twice that over sigma_max; plus 12 u_d for
/// the reference's own SVD.
template <typename T>
double inverse_condition_tolerance(const params::Params& p, const params::Vec6& pose) {
  constexpr double u = std::numeric_limits<T>::epsilon() / 2;
  constexpr double u_d = std::numeric_limits<double>::epsilon() / 2;
  const double shortest = ref::leg_lengths(ref::mechanism_of(p), pose).minCoeff();
  return 2 * std::sqrt(6.0) * std::sqrt(6.0) * (16 * workspace_scale(p, pose) / shortest + 120) * u + 12 * u_d;
}

/// How far, relative, κ may be from the reference when its inverse is within `inverse_tol` of 1 / κ:
/// 1 / (1/κ + d) - κ = -κ² d / (1 + κ d), so |dκ| / κ <= κ tol / (1 - κ tol). Meaningful where κ tol < 1;
/// the tests check it where κ tol < 1/2.
inline double condition_relative_tolerance(double kappa, double inverse_tol) {
  return kappa * inverse_tol / (1 - kappa * inverse_tol);
}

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
/// - condition: max_condition / kappa - 1 moves by max_condition times inverse_condition_tolerance.
struct MarginTolerances {
  std::array<double, workspace::kLimitCount> of{};
};
template <typename T>
MarginTolerances margin_tolerances(const params::Params& p, const params::Vec6& pose,
                                   const std::vector<double>& reference) {
  constexpr double u = std::numeric_limits<T>::epsilon() / 2;
  constexpr double u_d = std::numeric_limits<double>::epsilon() / 2;
  const double scale = workspace_scale(p, pose);
  const double shortest = ref::leg_lengths(ref::mechanism_of(p), pose).minCoeff();
  const double dl = 16 * u * scale;
  MarginTolerances t;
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
    t.of[workspace::kConditionLimit] = *p.limits->max_condition * inverse_condition_tolerance<T>(p, pose) + 4 * u;
  return t;
}

/// The indices of the smallest and second smallest margin of `reference` (Limits::margins) among the
/// limits `limits` applies; the second is -1 when only one applies.
inline std::array<int, 2> two_smallest(const workspace::Limits& limits, const std::vector<double>& reference) {
  int best = -1, second = -1;
  for (int k = 0; k < workspace::kLimitCount; ++k) {
    if (!limits.active(k)) continue;
    const double m = reference[static_cast<std::size_t>(k)];
    if (best < 0 || m < reference[static_cast<std::size_t>(best)]) {
      second = best;
      best = k;
    } else if (second < 0 || m < reference[static_cast<std::size_t>(second)]) {
      second = k;
    }
  }
  return {best, second};
}

}  // namespace flightsim::test_support
