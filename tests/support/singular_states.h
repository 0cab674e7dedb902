// Tests - states at and near the mechanism's singularities: the platform's torsion singularity at
// q6 = pi/2 (default machine, symmetric anchors) and the gimbal singularity at q8 = ±pi/2.
#pragma once

#include <numbers>

#include "runtime/reference/reference.h"

namespace flightsim::test {

inline constexpr double kQuarterTurn = std::numbers::pi / 2;

/// The home pose turned by q6 (rad) about the platform's z axis.
inline ref::Vec6 yawed(double q6) {
  ref::Vec6 pose = ref::Vec6::Zero();
  pose(5) = q6;
  return pose;
}

/// Coordinates with platform `pose`, middle ring at q8 (rad), the other rings at 0.
inline ref::Vec9 state(const ref::Vec6& pose, double q8) {
  ref::Vec9 q = ref::Vec9::Zero();
  q.head<6>() = pose;
  q(7) = q8;
  return q;
}

}  // namespace flightsim::test
