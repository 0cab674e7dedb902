// The consumer projects' program: leg lengths and inverse dynamics of the user's own solver, in float.
// tests/packaging/consumer_case.cmake runs it and compares with `flightsim ik` / `flightsim id` for the
// same parameter file and the same state (kept equal to the one below).
#include <cstdio>

#include "my_rig_solver.hpp"

int main() {
  using Vec6 = Eigen::Matrix<float, 6, 1>;
  using Vec9 = Eigen::Matrix<float, 9, 1>;
  Vec6 pose;
  pose << 0.02f, -0.01f, 0.03f, 0.05f, -0.04f, 0.1f;
  Vec9 q, qd, qdd;
  q << pose, 0.3f, 0.2f, -0.5f;
  qd << 0.1f, -0.05f, 0.02f, 0.1f, 0.05f, -0.1f, 1.0f, -0.5f, 2.0f;
  qdd << -0.2f, 0.1f, 0.3f, 0.2f, -0.1f, 0.05f, 0.5f, 1.0f, -1.5f;

  const Vec6 legs = acme::rig::leg_lengths(pose);
  Vec6 forces;
  Eigen::Matrix<float, 3, 1> torques;
  acme::rig::inverse_dynamics(q, qd, qdd, forces, torques);

  std::printf("L:");
  for (int i = 0; i < 6; ++i) std::printf(" %.9g", static_cast<double>(legs[i]));
  std::printf("\nF:");
  for (int i = 0; i < 6; ++i) std::printf(" %.9g", static_cast<double>(forces[i]));
  std::printf("\nM:");
  for (int i = 0; i < 3; ++i) std::printf(" %.9g", static_cast<double>(torques[i]));
  std::printf("\n");
  return 0;
}
