// Reference kinematics: rotations, leg lengths/Jacobian/rates/accelerations (pose-only).
#include <cmath>

#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {

Mat3 rot_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 r;
  r << 1, 0, 0,  //
      0, c, -s,  //
      0, s, c;
  return r;
}

Mat3 rot_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 r;
  r << c, 0, s,  //
      0, 1, 0,   //
      -s, 0, c;
  return r;
}

Mat3 rot_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 r;
  r << c, -s, 0,  //
      s, c, 0,    //
      0, 0, 1;
  return r;
}

Mat3 axis_rotation(const Vec3& axis, double angle) {
  Mat3 skew;
  skew << 0, -axis.z(), axis.y(),  //
      axis.z(), 0, -axis.x(),      //
      -axis.y(), axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * skew + (1 - std::cos(angle)) * skew * skew;
}

Mat3 platform_rotation(const Vec6& pose) { return rot_x(pose[3]) * rot_y(pose[4]) * rot_z(pose[5]); }

namespace detail {

Vec3 platform_position(const Mechanism& mech, const Vec6& pose) { return {pose[0], pose[1], mech.h + pose[2]}; }

Mat3 angular_velocity_map(const Vec6& pose) {
  // MODEL.md "Kinematics": ω_P = ex q̇4 + Rx(q4) ey q̇5 + Rx(q4) Ry(q5) ez q̇6.
  const Mat3 rx = rot_x(pose[3]);
  Mat3 u;
  u.col(0) = Vec3::UnitX();
  u.col(1) = rx * Vec3::UnitY();
  u.col(2) = rx * rot_y(pose[4]) * Vec3::UnitZ();
  return u;
}

Vec3 platform_omega(const Vec6& pose, const Vec6& pose_rate) {
  return angular_velocity_map(pose) * pose_rate.tail<3>();
}

Vec3 platform_epsilon(const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc) {
  // Product rule on ω_P = u1 q̇4 + u2 q̇5 + u3 q̇6. Each axis u_j is fixed in the frame of the rotations
  // before it, so u̇_j = (angular velocity of that frame) × u_j: u̇1 = 0, u̇2 = (u1 q̇4) × u2,
  // u̇3 = (u1 q̇4 + u2 q̇5) × u3.
  const Mat3 u = angular_velocity_map(pose);
  const double qd4 = pose_rate[3], qd5 = pose_rate[4], qd6 = pose_rate[5];
  const Vec3 u2_dot = (u.col(0) * qd4).cross(u.col(1));
  const Vec3 u3_dot = (u.col(0) * qd4 + u.col(1) * qd5).cross(u.col(2));
  return u * pose_acc.tail<3>() + u2_dot * qd5 + u3_dot * qd6;
}

LegVectors leg_vectors(const Mechanism& mech, const Vec6& pose) {
  // MODEL.md "Kinematics": l_i = p + R_P a_i − b_i.
  const Mat3 rp = platform_rotation(pose);
  const Vec3 p = platform_position(mech, pose);
  LegVectors out;
  for (std::size_t i = 0; i < 6; ++i) {
    out.lever[i] = rp * mech.platform_hinges[i];
    out.leg[i] = p + out.lever[i] - mech.base_hinges[i];
  }
  return out;
}

}  // namespace detail

Vec6 leg_lengths(const Mechanism& mech, const Vec6& pose) {
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  Vec6 lengths;
  for (int i = 0; i < 6; ++i) lengths[i] = legs.leg[i].norm();
  return lengths;
}

Mat6 leg_jacobian(const Mechanism& mech, const Vec6& pose) {
  // ∂l_i/∂p = I and ∂l_i/∂q_{3+j} = u_j × r_i, so ∂L_i/∂q = (s_i ; Uᵀ (r_i × s_i)).
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  const Mat3 u = detail::angular_velocity_map(pose);
  Mat6 jacobian;
  for (int i = 0; i < 6; ++i) {
    const Vec3 s = legs.leg[i].normalized();
    jacobian.block<1, 3>(i, 0) = s.transpose();
    jacobian.block<1, 3>(i, 3) = (u.transpose() * legs.lever[i].cross(s)).transpose();
  }
  return jacobian;
}

Vec6 leg_rates(const Mechanism& mech, const Vec6& pose, const Vec6& pose_rate) {
  // MODEL.md "Kinematics": L̇_i = s_i · (ṗ + ω_P × R_P a_i).
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  const Vec3 omega = detail::platform_omega(pose, pose_rate);
  const Vec3 p_dot = pose_rate.head<3>();
  Vec6 rates;
  for (int i = 0; i < 6; ++i) rates[i] = legs.leg[i].normalized().dot(p_dot + omega.cross(legs.lever[i]));
  return rates;
}

Vec6 leg_accelerations(const Mechanism& mech, const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc) {
  // L = |l| gives L̇ = l·l̇ / L and L̈ = (|l̇|² + l·l̈ − L̇²) / L, with
  // l̇ = ṗ + ω × r and l̈ = p̈ + ε × r + ω × (ω × r) (r = R_P a_i rotates with the platform).
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  const Vec3 omega = detail::platform_omega(pose, pose_rate);
  const Vec3 epsilon = detail::platform_epsilon(pose, pose_rate, pose_acc);
  Vec6 accelerations;
  for (int i = 0; i < 6; ++i) {
    const Vec3& r = legs.lever[i];
    const Vec3& l = legs.leg[i];
    const Vec3 l_dot = pose_rate.head<3>() + omega.cross(r);
    const Vec3 l_ddot = pose_acc.head<3>() + epsilon.cross(r) + omega.cross(omega.cross(r));
    const double length = l.norm();
    const double rate = l.dot(l_dot) / length;
    accelerations[i] = (l_dot.squaredNorm() + l.dot(l_ddot) - rate * rate) / length;
  }
  return accelerations;
}

}  // namespace flightsim::ref
