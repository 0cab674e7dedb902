// Output - how a ring is drawn when the parameter file gives it no size: the figures and the 3-D page
// agree on it.
//
// Each ring is a circle about the turntable centre C in a plane of its own frame that contains its
// joint axis u, so its turning shows; the plane's second direction is the unit vector across u nearest
// the coordinate axis after u's largest component (x → y, y → z, z → x), so the default rings lie in
// their X-Y (outer, axis X), Y-Z (middle, axis Y) and Z-X (inner, axis Z) planes. The radii are 0.8,
// 0.65 and 0.5 times the platform's circumradius, so the nested rings stay apart and fit above the
// platform.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "params/value_types.h"

namespace flightsim {

inline constexpr std::array<double, 3> kRingRadiusFactor{0.8, 0.65, 0.5};

/// The drawn radius of ring `ring` (0 the outermost), m, for the platform hinge points a_i.
inline double drawn_ring_radius(std::size_t ring, const std::array<params::Vec3, 6>& platform_hinges) {
  double circumradius = 0.0;
  for (const auto& a : platform_hinges) circumradius = std::max(circumradius, a.norm());
  return kRingRadiusFactor[ring] * circumradius;
}

/// The unit vector that spans the ring's circle together with its unit joint axis `axis` (ring frame).
inline params::Vec3 ring_circle_across(const params::Vec3& axis) {
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  const params::Vec3 next = params::Vec3::Unit((largest + 1) % 3);
  return (next - next.dot(axis) * axis).normalized();
}

}  // namespace flightsim
