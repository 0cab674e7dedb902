// Firmware side of the Cortex-M4F consumer: C entry points a control loop would call.
#include "my_rig_solver.hpp"

using Vec3 = Eigen::Matrix<float, 3, 1>;
using Vec6 = Eigen::Matrix<float, 6, 1>;
using Vec9 = Eigen::Matrix<float, 9, 1>;

extern "C" void rig_leg_lengths(const float* pose, float* legs) {
  Eigen::Map<Vec6> out(legs);
  out = acme::rig::leg_lengths(Eigen::Map<const Vec6>(pose));
}

extern "C" void rig_inverse_dynamics(const float* q, const float* qd, const float* qdd, float* forces, float* torques) {
  Vec6 f;
  Vec3 m;
  acme::rig::inverse_dynamics(Eigen::Map<const Vec9>(q), Eigen::Map<const Vec9>(qd), Eigen::Map<const Vec9>(qdd), f, m);
  Eigen::Map<Vec6> forces_out(forces);
  Eigen::Map<Vec3> torques_out(torques);
  forces_out = f;
  torques_out = m;
}
