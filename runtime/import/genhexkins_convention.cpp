// Import - genhexkins' frames, unit and fixed-axis angles vs this project's (see genhexkins_convention.h).
#include "runtime/import/genhexkins_convention.h"

#include <cmath>
#include <numbers>

#include "runtime/reference/reference.h"

namespace flightsim::import {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Below this cos of the middle angle the outer two angles turn about the same axis (gimbal lock): only
// their sum or difference is defined, and the first is set to 0.
constexpr double kLockedCosine = 1e-12;

params::Point3 scaled(const params::Point3& point, double scale) {
  return {point[0] * scale, point[1] * scale, point[2] * scale};
}

}  // namespace

params::Params genhexkins_machine(const GenhexkinsJoints& joints, double scale, double home_height) {
  params::Params machine;
  for (std::size_t i = 0; i < 6; ++i) {
    machine.base_hinges[i] = scaled(joints.base[i], scale);
    machine.platform_hinges[i] = scaled(joints.platform[i], scale);
  }
  machine.h = home_height;
  // Axes are directions: no unit to scale; the parameter reader normalises them.
  if (joints.base_axes) machine.base_hinge_axes = *joints.base_axes;
  if (joints.platform_axes) machine.platform_hinge_axes = *joints.platform_axes;
  return machine;
}

GenhexkinsPose genhexkins_pose(const params::Vec6& q, double scale, double home_height) {
  const params::Mat3 r = ref::platform_rotation(q);
  // R = Rz(c) Ry(b) Rx(a): R(2,0) = −sin b, R(2,1..2) = cos b (sin a, cos a). c is then read from
  // R Rx(a)ᵀ = Rz(c) Ry(b), whose (0,1), (1,1) entries are −sin c, cos c: well conditioned even where
  // a is not (near the lock), so the three angles always rebuild R.
  const double cos_b = std::hypot(r(2, 1), r(2, 2));
  const double b = std::atan2(-r(2, 0), cos_b);
  const double a = cos_b < kLockedCosine ? 0.0 : std::atan2(r(2, 1), r(2, 2));
  const params::Mat3 without_a = r * ref::rot_x(a).transpose();
  const double c = std::atan2(-without_a(0, 1), without_a(1, 1));
  GenhexkinsPose pose;
  pose.position = params::Vec3(q[0], q[1], q[2] + home_height) / scale;
  pose.abc_degrees = params::Vec3(a, b, c) / kDegree;
  return pose;
}

params::Vec6 project_pose(const GenhexkinsPose& pose, double scale, double home_height) {
  const params::Vec3 abc = pose.abc_degrees * kDegree;
  const params::Mat3 r = ref::rot_z(abc[2]) * ref::rot_y(abc[1]) * ref::rot_x(abc[0]);
  // R = Rx(q4) Ry(q5) Rz(q6): R(0,2) = sin q5, R(1..2,2) = cos q5 (−sin q4, cos q4); q6 from
  // Rx(q4)ᵀ R = Ry(q5) Rz(q6), whose (1,0), (1,1) entries are sin q6, cos q6 (as above).
  const double cos_q5 = std::hypot(r(1, 2), r(2, 2));
  params::Vec6 q;
  q.head<3>() = pose.position * scale - params::Vec3(0.0, 0.0, home_height);
  q[3] = cos_q5 < kLockedCosine ? 0.0 : std::atan2(-r(1, 2), r(2, 2));
  q[4] = std::atan2(r(0, 2), cos_q5);
  const params::Mat3 without_q4 = ref::rot_x(q[3]).transpose() * r;
  q[5] = std::atan2(without_q4(1, 0), without_q4(1, 1));
  return q;
}

}  // namespace flightsim::import
