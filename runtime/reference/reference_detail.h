// Building blocks shared by the reference's translation units (not part of the public API).
#pragma once

#include "runtime/reference/reference.h"

namespace flightsim::ref::detail {

/// p = (q1, q2, h + q3) (m): position of the platform centre A in B.
Vec3 platform_position(const Mechanism& mech, const Vec6& pose);

/// U(q4, q5) = [ex, Rx(q4) ey, Rx(q4) Ry(q5) ez]: ω_P = U (q̇4, q̇5, q̇6).
Mat3 angular_velocity_map(const Vec6& pose);

/// ω_P (rad/s) and ε_P = dω_P/dt (rad/s²) of the platform.
Vec3 platform_omega(const Vec6& pose, const Vec6& pose_rate);
Vec3 platform_epsilon(const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc);

/// Lever arms r_i = R_P a_i and leg vectors l_i = p + r_i − b_i (m), in B.
struct LegVectors {
  std::array<Vec3, 6> lever;
  std::array<Vec3, 6> leg;
};
LegVectors leg_vectors(const Mechanism& mech, const Vec6& pose);

/// Throws std::invalid_argument unless `vector` has `expected` entries; `name` says which argument.
void require_size(const char* name, Eigen::Index size, int expected);

}  // namespace flightsim::ref::detail
