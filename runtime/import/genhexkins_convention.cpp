// Import - genhexkins' frames, unit and fixed-axis angles vs this project's (see genhexkins_convention.h).
#include "runtime/import/genhexkins_convention.h"

#include <cmath>
#include <numbers>

#include "runtime/reference/reference.h"

namespace flightsim::import {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Below this cos of the middle angle the outer two angles turn about the same axis (gimbal lock) and
// only their sum is defined: the first is set to 0.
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
  return machine;
}

GenhexkinsPose genhexkins_pose(const params::Vec6& q, double scale, double home_height) {
  const params::Mat3 r = ref::platform_rotation(q);
  // R = Rz(c) Ry(b) Rx(a): R(2,0) = −sin b, R(2,1..2) = cos b (sin a, cos a), R(0..1,0) = cos b (cos c, sin c).
  const double cos_b = std::hypot(r(0, 0), r(1, 0));
  const double b = std::atan2(-r(2, 0), cos_b);
  const bool locked = cos_b < kLockedCosine;
  const double a = locked ? 0.0 : std::atan2(r(2, 1), r(2, 2));
  const double c = locked ? std::atan2(-r(0, 1), r(1, 1)) : std::atan2(r(1, 0), r(0, 0));
  GenhexkinsPose pose;
  pose.position = params::Vec3(q[0], q[1], q[2] + home_height) / scale;
  pose.abc_degrees = params::Vec3(a, b, c) / kDegree;
  return pose;
}

params::Vec6 project_pose(const GenhexkinsPose& pose, double scale, double home_height) {
  const params::Vec3 abc = pose.abc_degrees * kDegree;
  const params::Mat3 r = ref::rot_z(abc[2]) * ref::rot_y(abc[1]) * ref::rot_x(abc[0]);
  // R = Rx(q4) Ry(q5) Rz(q6): R(0,2) = sin q5, R(1..2,2) = cos q5 (−sin q4, cos q4),
  // R(0,0..1) = cos q5 (cos q6, −sin q6).
  const double cos_q5 = std::hypot(r(1, 2), r(2, 2));
  const bool locked = cos_q5 < kLockedCosine;
  params::Vec6 q;
  q.head<3>() = pose.position * scale - params::Vec3(0.0, 0.0, home_height);
  q[3] = locked ? 0.0 : std::atan2(-r(1, 2), r(2, 2));
  q[4] = std::atan2(r(0, 2), cos_q5);
  q[5] = locked ? std::atan2(r(1, 0), r(1, 1)) : std::atan2(-r(0, 1), r(0, 0));
  return q;
}

}  // namespace flightsim::import
