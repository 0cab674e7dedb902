// Tests - genhexkins' inverse kinematics as LinuxCNC publishes it (genhexkins.c kinematicsInverse with
// posemath's pmRpyMatConvert), transcribed independently of runtime/import: the oracle of the import.
#pragma once

#include <cmath>
#include <numbers>

#include "params/value_types.h"
#include "runtime/import/genhexkins_hal.h"

namespace flightsim::test {

/// pmRpyMatConvert of roll a, pitch b, yaw c (degrees here, as genhexkins' pose carries them): the
/// matrix Rz(c) Ry(b) Rx(a), written out entry by entry.
inline params::Mat3 genhexkins_rotation(const params::Vec3& abc_degrees) {
  const params::Vec3 angle = abc_degrees * (std::numbers::pi / 180.0);
  const double sr = std::sin(angle[0]), cr = std::cos(angle[0]);
  const double sp = std::sin(angle[1]), cp = std::cos(angle[1]);
  const double sy = std::sin(angle[2]), cy = std::cos(angle[2]);
  params::Mat3 r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
      -sp, cp * sr, cp * cr;
  return r;
}

/// Strut lengths L_i = |t + R a_i − b_i| in the HAL file's unit for the pose (t, a, b, c).
inline params::Vec6 genhexkins_strut_lengths(const import::GenhexkinsJoints& joints, const params::Vec3& position,
                                             const params::Vec3& abc_degrees) {
  const params::Mat3 r = genhexkins_rotation(abc_degrees);
  params::Vec6 lengths;
  for (int i = 0; i < 6; ++i) {
    const params::Vec3 a(joints.platform[i][0], joints.platform[i][1], joints.platform[i][2]);
    const params::Vec3 b(joints.base[i][0], joints.base[i][1], joints.base[i][2]);
    lengths[i] = (position + r * a - b).norm();
  }
  return lengths;
}

}  // namespace flightsim::test
