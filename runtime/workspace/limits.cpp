// The limit margins of a pose (MODEL.md "Workspace") and their names.
#include "runtime/workspace/limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "runtime/engine/conditioning.h"
#include "runtime/reference/reference.h"
#include "runtime/workspace/segment_distance.h"

namespace flightsim::workspace {
namespace {

using params::Vec3;
using params::Vec6;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kPairCount = 15;

Vec3 vec(const params::Point3& p) { return {p[0], p[1], p[2]}; }

std::array<Vec3, 6> vectors(const std::array<params::Point3, 6>& points) {
  std::array<Vec3, 6> out;
  for (std::size_t i = 0; i < 6; ++i) out[i] = vec(points[i]);
  return out;
}

double mean_lever_length(const ref::Mechanism& mechanism) {
  double sum = 0.0;
  for (const Vec3& a : mechanism.platform_hinges) sum += a.norm();
  return sum / 6.0;
}

/// The pose's leg geometry in B: base points b_i, platform points p + R_P a_i, legs l_i between them.
struct LegGeometry {
  params::Mat3 rotation;
  std::array<Vec3, 6> platform_points;
  std::array<Vec3, 6> legs;
};

LegGeometry leg_geometry(const ref::Mechanism& mechanism, const Vec6& pose) {
  LegGeometry g;
  g.rotation = ref::platform_rotation(pose);
  const Vec3 position(pose[0], pose[1], mechanism.h + pose[2]);
  for (std::size_t i = 0; i < 6; ++i) {
    g.platform_points[i] = position + g.rotation * mechanism.platform_hinges[i];
    g.legs[i] = g.platform_points[i] - mechanism.base_hinges[i];
  }
  return g;
}

/// The angle (rad) between the leg direction `leg` and the unit `axis`, acos of the clamped cosine
/// (the generated margin uses the same formula); a leg of zero length has no direction and counts as
/// the worst angle, π.
double joint_angle(const Vec3& leg, const Vec3& axis) {
  const double length = leg.norm();
  if (!(length > 0.0)) return std::numbers::pi;
  return std::acos(std::clamp(leg.dot(axis) / length, -1.0, 1.0));
}

/// κ of the scaled twist Jacobian, ∞ when numerically singular (homogeneous_condition).
double condition_of(const ref::Mechanism& mechanism, const Vec6& pose, double characteristic_length) {
  params::Mat6 jacobian = ref::leg_line_matrix(mechanism, pose);
  jacobian.rightCols<3>() /= characteristic_length;
  return condition_or_singular(condition_number(jacobian));
}

std::string leg_name(int leg) { return "leg " + std::to_string(leg + 1); }

}  // namespace

std::array<int, 2> leg_pair(int k) {
  for (int i = 0; i < 6; ++i) {
    const int pairs_from_i = 5 - i;
    if (k < pairs_from_i) return {i, i + 1 + k};
    k -= pairs_from_i;
  }
  return {-1, -1};
}

Limits::Limits(const params::Params& params)
    : mechanism_(ref::mechanism_of(params)),
      base_axes_(vectors(params.base_hinge_axes)),
      platform_axes_(vectors(params.platform_hinge_axes)),
      characteristic_length_(mean_lever_length(mechanism_)) {
  if (!params.limits) {
    throw params::InputError(
        "the parameter file states no \"limits\": the workspace needs at least the leg stroke "
        "(limits.leg_min, limits.leg_max)");
  }
  limits_ = *params.limits;
  for (int i = 0; i < 6; ++i) {
    active_[static_cast<std::size_t>(kLegLimit + i)] = true;
    active_[static_cast<std::size_t>(kBaseJointLimit + i)] = limits_.base_joint_angle.has_value();
    active_[static_cast<std::size_t>(kPlatformJointLimit + i)] = limits_.platform_joint_angle.has_value();
  }
  for (int k = 0; k < kPairCount; ++k) {
    const auto [i, j] = leg_pair(k);
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    // The platform points are compared in the platform frame: a rigid body keeps them coincident.
    const bool shared = (mechanism_.base_hinges[a] - mechanism_.base_hinges[b]).norm() < kCoincidentHinges ||
                        (mechanism_.platform_hinges[a] - mechanism_.platform_hinges[b]).norm() < kCoincidentHinges;
    active_[static_cast<std::size_t>(kClearanceLimit + k)] = limits_.leg_diameter.has_value() && !shared;
  }
  active_[kConditionLimit] = limits_.max_condition.has_value();
}

bool Limits::active(int index) const {
  return index >= 0 && index < kLimitCount && active_[static_cast<std::size_t>(index)];
}

std::vector<double> Limits::margins(const Vec6& pose) const {
  std::vector<double> out(kLimitCount, kNaN);
  const LegGeometry g = leg_geometry(mechanism_, pose);
  const double stroke = limits_.leg_max - limits_.leg_min;
  for (std::size_t i = 0; i < 6; ++i) {
    const double length = g.legs[i].norm();
    out[kLegLimit + i] = std::min(length - limits_.leg_min, limits_.leg_max - length) / stroke;
    if (limits_.base_joint_angle) {
      const double limit = *limits_.base_joint_angle;
      out[kBaseJointLimit + i] = (limit - joint_angle(g.legs[i], base_axes_[i])) / limit;
    }
    if (limits_.platform_joint_angle) {
      // θ_p,i is the angle between −s_i (platform towards base) and R_P n_p,i.
      const double limit = *limits_.platform_joint_angle;
      out[kPlatformJointLimit + i] = (limit - joint_angle(-g.legs[i], g.rotation * platform_axes_[i])) / limit;
    }
  }
  if (limits_.leg_diameter) {
    const double diameter = *limits_.leg_diameter;
    for (int k = 0; k < kPairCount; ++k) {
      if (!active(kClearanceLimit + k)) continue;
      const auto [i, j] = leg_pair(k);
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      const double distance = segment_distance(mechanism_.base_hinges[a], g.platform_points[a],
                                               mechanism_.base_hinges[b], g.platform_points[b]);
      out[static_cast<std::size_t>(kClearanceLimit + k)] = (distance - diameter) / diameter;
    }
  }
  if (limits_.max_condition) {
    // max_condition / ∞ − 1 = −1: a singular pose has a finite, clearly negative margin.
    out[kConditionLimit] = *limits_.max_condition / condition_of(mechanism_, pose, characteristic_length_) - 1.0;
  }
  return out;
}

LimitMargin Limits::smallest(const Vec6& pose) const {
  const std::vector<double> all = margins(pose);
  LimitMargin best{std::numeric_limits<double>::infinity(), -1};
  for (int k = 0; k < kLimitCount; ++k) {
    if (!active(k)) continue;
    const double m = all[static_cast<std::size_t>(k)];
    if (std::isnan(m)) return {m, k};
    if (m < best.margin) best = {m, k};
  }
  return best;
}

std::string Limits::describe(const LimitMargin& limit, const Vec6& pose) const {
  if (limit.index >= kLegLimit && limit.index < kLegLimit + 6) {
    const double length = leg_geometry(mechanism_, pose).legs[static_cast<std::size_t>(limit.index)].norm();
    const bool near_max = limits_.leg_max - length < length - limits_.leg_min;
    return leg_name(limit.index) + (near_max ? " at leg_max" : " at leg_min");
  }
  return describe(limit);
}

std::string Limits::describe(const LimitMargin& limit) const {
  const int k = limit.index;
  if (k >= kLegLimit && k < kBaseJointLimit) return leg_name(k - kLegLimit) + " stroke";
  if (k >= kBaseJointLimit && k < kPlatformJointLimit)
    return "base joint " + std::to_string(k - kBaseJointLimit + 1) + " angle";
  if (k >= kPlatformJointLimit && k < kClearanceLimit)
    return "platform joint " + std::to_string(k - kPlatformJointLimit + 1) + " angle";
  if (k >= kClearanceLimit && k < kConditionLimit) {
    const auto [i, j] = leg_pair(k - kClearanceLimit);
    return "legs " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " clearance";
  }
  if (k == kConditionLimit) return "condition number";
  return "none";
}

double condition_or_singular(double kappa) {
  return kappa > kSingularCondition ? std::numeric_limits<double>::infinity() : kappa;
}

double Limits::condition(const Vec6& pose) const { return condition_of(mechanism_, pose, characteristic_length_); }

double homogeneous_condition(const params::Params& params, const Vec6& pose) {
  const ref::Mechanism mechanism = ref::mechanism_of(params);
  return condition_of(mechanism, pose, mean_lever_length(mechanism));
}

}  // namespace flightsim::workspace
