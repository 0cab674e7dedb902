// Value types shared by every layer: the fixed-size vectors of the 9-DOF state and the actuator
// efforts. Units are SI; index 0 is q1 (MODEL.md "Generalised coordinates").
#pragma once

#include <Eigen/Dense>

namespace flightsim::params {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Actuator efforts: leg forces F (N, F > 0 pushes the platform away from the base) and ring motor
/// torques M = (M1, M2, M3) (N·m) about the joint axes R_P ex, R_1 ey, R_2 ez.
struct Efforts {
  Vec6 F;
  Vec3 M;
};

}  // namespace flightsim::params
