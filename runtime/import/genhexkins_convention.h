// Import - how a genhexkins machine's frames, unit and angles map to this project's (README "Your own
// machine", LinuxCNC import).
//
// genhexkins places the platform origin at world position (x, y, z) with attitude
// Rz(c) Ry(b) Rx(a) (roll a, pitch b, yaw c in degrees, about the fixed world axes) and takes
// L_i = |(x, y, z) + R a_i − b_i|. Here B is genhexkins' base frame scaled to m, A its platform origin,
// and home is the genhexkins pose (0, 0, H / scale, 0, 0, 0): h = H, q1..q3 = scale·(x, y, z) − (0, 0, H),
// and Rx(q4) Ry(q5) Rz(q6) = Rz(c) Ry(b) Rx(a).
#pragma once

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/import/genhexkins_hal.h"

namespace flightsim::import {

/// A kinematics-only machine (hinge points, h; no platform, turntable or limits) from genhexkins joints
/// in the file's unit: `scale` converts that unit to m (> 0, finite), `home_height` is H in m (> 0).
/// The joint axes given (base-n, platform-n) become the hinge mounting axes as written; without them
/// the machine keeps the default axes.
/// Not validated here: parse it back (params::parse_params) for the home-regularity check.
params::Params genhexkins_machine(const GenhexkinsJoints& joints, double scale, double home_height);

/// A pose in genhexkins' terms: the platform origin in the world frame (the HAL file's unit) and
/// roll, pitch, yaw a, b, c in degrees (R = Rz(c) Ry(b) Rx(a)).
struct GenhexkinsPose {
  params::Vec3 position = params::Vec3::Zero();
  params::Vec3 abc_degrees = params::Vec3::Zero();
};

/// The genhexkins pose of this project's pose q1..q6 (m, rad) for the machine of
/// genhexkins_machine(joints, scale, home_height). b is in [−90°, 90°]; at |b| = 90° (gimbal lock of
/// the fixed-axis angles) a is 0 and c takes the whole rotation about z.
GenhexkinsPose genhexkins_pose(const params::Vec6& q, double scale, double home_height);

/// The inverse: q1..q6 (m, rad; |q5| <= π/2) of a genhexkins pose.
params::Vec6 project_pose(const GenhexkinsPose& pose, double scale, double home_height);

}  // namespace flightsim::import
