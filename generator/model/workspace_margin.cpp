// flightsim::model - the normalised margins of MODEL.md "Workspace", reduced by a branch-free arg-min.
#include "generator/model/workspace_margin.h"

#include "generator/model/geometry.h"
#include "generator/sym/branch_free.h"
#include "generator/sym/geometry_branch_free.h"

namespace flightsim::model {
namespace {

using sym::Expr;

/// Below every valid limit value (they are positive lengths, angles and condition numbers > 1).
constexpr double kUnstated = 1e-30;
/// MODEL.md: hinge points closer than this count as one point (m).
constexpr double kCoincident = 1e-9;

/// 1 where the runtime input `value` states its limit (> 0), 0 where it is 0; a baked value folds to 1.
Expr stated(const Expr& value) { return sym::is_less(sym::constant(value.graph(), kUnstated), value); }

/// 1 where points x and y are distinct (MODEL.md: at least kCoincident apart), else 0.
Expr distinct(const sym::Vector3& x, const sym::Vector3& y) {
  return 1.0 - sym::is_less(sym::squared_norm(x - y), sym::constant(x.graph(), kCoincident * kCoincident));
}

/// Offers `margin` unless `weight` folded to 0 (a baked decision: no code at all).
void offer(sym::ArgMin& smallest, const Expr& margin, int index, const Expr& weight) {
  const sym::Graph& g = weight.graph();
  if (g.is_constant_value(weight.id(), 0.0)) return;
  if (g.is_constant_value(weight.id(), 1.0)) return smallest.offer(margin, index);
  smallest.offer(margin, index, weight);
}

/// The leg Jacobian of MODEL.md's homogeneous condition number: rows (s_i, (R_P a_i x s_i) / l), l the
/// mean distance |a_i| of the platform hinges from A.
sym::Matrix<6, 6> scaled_twist_jacobian(sym::Graph& g, const HingePoints& hinges, const Legs& legs) {
  Expr length_sum = sym::constant(g, 0.0);
  for (const sym::Vector3& a : hinges.platform) length_sum = length_sum + sym::norm(a);
  const Expr inv_length = 6.0 / length_sum;
  sym::Matrix<6, 6> j(g);
  for (int i = 0; i < 6; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const sym::Vector3 moment = sym::cross(legs.arm[k], legs.unit[k]);
    for (int r = 0; r < 3; ++r) {
      j.set(i, r, legs.unit[k][r]);
      j.set(i, 3 + r, inv_length * moment[r]);
    }
  }
  return j;
}

}  // namespace

sym::Expr inverse_condition(sym::Graph& g, const ModelParameters& p, const Legs& legs) {
  return sym::inverse_condition(scaled_twist_jacobian(g, hinge_points(p), legs));
}

WorkspaceMargin workspace_margin(sym::Graph& g, const ModelParameters& p, const LimitParameters& limits,
                                 const Coordinates& c, const Legs& legs) {
  const Expr one = sym::constant(g, 1.0);
  const HingePoints hinges = hinge_points(p);

  // Legs: the nearer stroke end, as a fraction of the stroke.
  const Expr inv_stroke = 1.0 / (limits.leg_max - limits.leg_min);
  const auto leg_margin = [&](int i) {
    const Expr length = legs.length[i];
    return sym::min(length - limits.leg_min, limits.leg_max - length) * inv_stroke;
  };
  sym::ArgMin smallest(leg_margin(0), kLegLimit);
  for (int i = 1; i < 6; ++i) smallest.offer(leg_margin(i), kLegLimit + i);

  // A runtime input of 0 becomes 1 in the denominators, so a left-out margin stays finite.
  const auto safe = [&one](const Expr& value, const Expr& weight) { return value + (one - weight); };

  // Joints: (limit - angle) / limit, the angle between the leg and its hinge's mounting axis.
  const auto joints = [&](const std::optional<Expr>& limit, int first, bool platform) {
    if (!limit) return;
    const Expr weight = stated(*limit), inv_limit = 1.0 / safe(*limit, weight);
    const sym::Matrix3 rotation = body_frames(p, c).platform.rotation;
    for (std::size_t i = 0; i < 6; ++i) {
      const sym::Vector3& s = legs.unit[i];
      const Expr angle = platform ? sym::angle_between(-s, rotation * limits.platform_hinge_axes[i])
                                  : sym::angle_between(s, limits.base_hinge_axes[i]);
      offer(smallest, (*limit - angle) * inv_limit, first + static_cast<int>(i), weight);
    }
  };
  joints(limits.base_joint_angle, kBaseJointLimit, false);
  joints(limits.platform_joint_angle, kPlatformJointLimit, true);

  // Leg pairs without a common hinge: (distance - leg_diameter) / leg_diameter.
  if (limits.leg_diameter) {
    const Expr diameter = *limits.leg_diameter, weight = stated(diameter), inv_diameter = 1.0 / safe(diameter, weight);
    const sym::Vector3 position = platform_position(p, c);
    std::array<sym::Vector3, 6> leg{sym::Vector3(g), sym::Vector3(g), sym::Vector3(g),
                                    sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)};
    std::array<Expr, 6> inv_length2{one, one, one, one, one, one};
    for (std::size_t i = 0; i < 6; ++i) {
      leg[i] = (position - hinges.base[i]) + legs.arm[i];  // as in legs(): the same nodes
      inv_length2[i] = 1.0 / sym::square(legs.length[static_cast<int>(i)]);
    }
    int index = kLegPairLimit;
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = i + 1; j < 6; ++j, ++index) {
        const Expr pair_weight =
            weight * distinct(hinges.base[i], hinges.base[j]) * distinct(hinges.platform[i], hinges.platform[j]);
        if (g.is_constant_value(pair_weight.id(), 0.0)) continue;
        const Expr distance = sym::sqrt(sym::segment_distance_squared(hinges.base[i], leg[i], inv_length2[i],
                                                                      hinges.base[j], leg[j], inv_length2[j]));
        offer(smallest, (distance - diameter) * inv_diameter, index, pair_weight);
      }
    }
  }

  // Condition number: max_condition / kappa - 1, -1 at a singularity.
  if (limits.max_condition) {
    const Expr limit = *limits.max_condition, weight = stated(limit);
    offer(smallest, limit * inverse_condition(g, p, legs) - 1.0, kConditionLimit, weight);
  }
  return {smallest.value(), smallest.index()};
}

}  // namespace flightsim::model
