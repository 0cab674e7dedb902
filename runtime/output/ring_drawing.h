// Output - how a ring is drawn when the parameter file gives it no size: the figures and the 3-D page
// agree on it.
//
// Each ring is a circle in a plane of its own frame that contains its joint axis, so its turning shows:
// outer ring in its X-Y plane (joint axis X), middle ring in its Y-Z plane (axis Y), inner ring in its Z-X
// plane (axis Z). The radii are 0.8, 0.65 and 0.5 times the platform's circumradius, so the nested
// rings stay apart and fit above the platform.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "params/value_types.h"

namespace flightsim {

inline constexpr std::array<double, 3> kRingRadiusFactor{0.8, 0.65, 0.5};
/// Body axes (columns of the ring's rotation) spanning each ring's drawing plane.
inline constexpr std::array<std::array<int, 2>, 3> kRingPlaneAxes{{{0, 1}, {1, 2}, {2, 0}}};
/// The drawn radius of ring `ring` (0 outer, 1 middle, 2 inner), m, for the platform hinge points a_i.
inline double drawn_ring_radius(std::size_t ring, const std::array<params::Vec3, 6>& platform_hinges) {
  double circumradius = 0.0;
  for (const auto& a : platform_hinges) circumradius = std::max(circumradius, a.norm());
  return kRingRadiusFactor[ring] * circumradius;
}
/// The body axis each ring turns about (MODEL.md: R_1 = R_P Rx(q7), R_2 = R_1 Ry(q8), R_3 = R_2 Rz(q9)).
inline constexpr std::array<int, 3> kRingJointAxis{0, 1, 2};

}  // namespace flightsim
