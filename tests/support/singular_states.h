// Tests - states at and near the mechanism's singularities: the platform's torsion singularity at
// q6 = pi/2 (default machine, symmetric anchors) and the gimbal singularity at q8 = ±pi/2.
#pragma once

#include <numbers>

#include "runtime/reference/reference.h"

namespace flightsim::test {

inline constexpr double kQuarterTurn = std::numbers::pi / 2;

/// The home pose turned by q6 (rad) about the platform's z axis.
inline params::Vec6 yawed(double q6) {
  params::Vec6 pose = params::Vec6::Zero();
  pose(5) = q6;
  return pose;
}

/// Coordinates with platform `pose`, middle ring at q8 (rad), the other rings at 0.
inline params::Vec9 state(const params::Vec6& pose, double q8) {
  params::Vec9 q = params::Vec9::Zero();
  q.head<6>() = pose;
  q(7) = q8;
  return q;
}

}  // namespace flightsim::test
