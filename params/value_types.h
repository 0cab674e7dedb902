// Value types shared by every layer: the vectors of the (6 + n)-DOF state and the actuator efforts.
// Units are SI; index 0 is q1 (MODEL.md "Generalised coordinates", "General mechanisms").
#pragma once

#include <Eigen/Dense>

namespace flightsim::params {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

// Sized at run time by the ring count n = 0..3, stored in place (the maximum sizes bound them): no heap.
using VecQ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 9, 1>;               ///< q1..q(6+n)
using MatQ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 9, 9>;  ///< (6+n)×(6+n)
using VecM = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3, 1>;               ///< M1..Mn

/// Actuator efforts: leg forces F (N, F > 0 pushes the platform away from the base) and ring motor
/// torques M = (M1..Mn) (N·m), ring k's about its joint axis R_{k−1} u_k (R_P ex, R_1 ey, R_2 ez by default).
struct Efforts {
  Vec6 F;
  VecM M;
};

}  // namespace flightsim::params
