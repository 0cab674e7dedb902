// Reference kinematics: geometry, rotations, leg lengths/Jacobian/rates/accelerations, body motion.
#include <cmath>

#include "params/hexagon.h"
#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {

HingePoints hinge_points(const Params& params) {
  // MODEL.md "Geometry": the planar table, lifted to z = 0.
  const params::PlanarHexagon a = params::platform_hexagon(params.n1, params.m1);
  const params::PlanarHexagon b = params::base_hexagon(params.n2, params.m2);
  HingePoints points;
  for (std::size_t i = 0; i < 6; ++i) {
    points.platform[i] = Vec3(a[i][0], a[i][1], 0.0);
    points.base[i] = Vec3(b[i][0], b[i][1], 0.0);
  }
  return points;
}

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

Mat3 platform_rotation(const Vec6& pose) { return rot_x(pose[3]) * rot_y(pose[4]) * rot_z(pose[5]); }

Mat3 inertia_tensor(const InertiaEntries& e) {
  Mat3 j;
  j << e[0], e[3], e[4],  //
      e[3], e[1], e[5],   //
      e[4], e[5], e[2];
  return j;
}

namespace detail {

Vec3 platform_position(const Params& params, const Vec6& pose) { return {pose[0], pose[1], params.h + pose[2]}; }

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

LegVectors leg_vectors(const Params& params, const Vec6& pose) {
  // MODEL.md "Kinematics": l_i = p + R_P a_i − b_i.
  const HingePoints points = hinge_points(params);
  const Mat3 rp = platform_rotation(pose);
  const Vec3 p = platform_position(params, pose);
  LegVectors out;
  for (std::size_t i = 0; i < 6; ++i) {
    out.lever[i] = rp * points.platform[i];
    out.leg[i] = p + out.lever[i] - points.base[i];
  }
  return out;
}

Mat3 world_inertia(const Mat3& rotation, const InertiaEntries& entries) {
  return rotation * inertia_tensor(entries) * rotation.transpose();
}

}  // namespace detail

Vec6 leg_lengths(const Params& params, const Vec6& pose) {
  const detail::LegVectors legs = detail::leg_vectors(params, pose);
  Vec6 lengths;
  for (int i = 0; i < 6; ++i) lengths[i] = legs.leg[i].norm();
  return lengths;
}

Mat6 leg_jacobian(const Params& params, const Vec6& pose) {
  // ∂l_i/∂p = I and ∂l_i/∂q_{3+j} = u_j × r_i, so ∂L_i/∂q = (s_i ; Uᵀ (r_i × s_i)).
  const detail::LegVectors legs = detail::leg_vectors(params, pose);
  const Mat3 u = detail::angular_velocity_map(pose);
  Mat6 jacobian;
  for (int i = 0; i < 6; ++i) {
    const Vec3 s = legs.leg[i].normalized();
    jacobian.block<1, 3>(i, 0) = s.transpose();
    jacobian.block<1, 3>(i, 3) = (u.transpose() * legs.lever[i].cross(s)).transpose();
  }
  return jacobian;
}

Vec6 leg_rates(const Params& params, const Vec6& pose, const Vec6& pose_rate) {
  // MODEL.md "Kinematics": L̇_i = s_i · (ṗ + ω_P × R_P a_i).
  const detail::LegVectors legs = detail::leg_vectors(params, pose);
  const Vec3 omega = detail::platform_omega(pose, pose_rate);
  const Vec3 p_dot = pose_rate.head<3>();
  Vec6 rates;
  for (int i = 0; i < 6; ++i) rates[i] = legs.leg[i].normalized().dot(p_dot + omega.cross(legs.lever[i]));
  return rates;
}

Vec6 leg_accelerations(const Params& params, const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc) {
  // L = |l| gives L̇ = l·l̇ / L and L̈ = (|l̇|² + l·l̈ − L̇²) / L, with
  // l̇ = ṗ + ω × r and l̈ = p̈ + ε × r + ω × (ω × r) (r = R_P a_i rotates with the platform).
  const detail::LegVectors legs = detail::leg_vectors(params, pose);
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

BodyMotion body_motion(const Params& params, const Vec9& q, const Vec9& qd, const Vec9& qdd) {
  const Vec6 pose = q.head<6>(), rate = qd.head<6>(), acc = qdd.head<6>();
  BodyMotion m;
  // MODEL.md "Generalised coordinates": R_1 = R_P Rx(q7), R_2 = R_1 Ry(q8), R_3 = R_2 Rz(q9).
  m.rotation[0] = platform_rotation(pose);
  m.rotation[1] = m.rotation[0] * rot_x(q[6]);
  m.rotation[2] = m.rotation[1] * rot_y(q[7]);
  m.rotation[3] = m.rotation[2] * rot_z(q[8]);
  m.omega_platform = detail::platform_omega(pose, rate);
  m.epsilon_platform = detail::platform_epsilon(pose, rate, acc);
  // MODEL.md "Kinematics": ω_k = ω_{k−1} + e_k q̇_{6+k}, joint axes e_1 = R_P ex, e_2 = R_1 ey,
  // e_3 = R_2 ez. Each axis is fixed in the carrier body k−1, so ė_k = ω_{k−1} × e_k and
  // α_k = α_{k−1} + e_k q̈_{6+k} + q̇_{6+k} ω_{k−1} × e_k.
  Vec3 omega_carrier = m.omega_platform, alpha_carrier = m.epsilon_platform;
  for (int k = 0; k < 3; ++k) {
    const Vec3 axis = m.rotation[k].col(k);
    m.omega_ring[k] = omega_carrier + axis * qd[6 + k];
    m.alpha_ring[k] = alpha_carrier + axis * qdd[6 + k] + omega_carrier.cross(axis) * qd[6 + k];
    omega_carrier = m.omega_ring[k];
    alpha_carrier = m.alpha_ring[k];
  }
  // MODEL.md "Kinematics": c = p + R_P d, d fixed in the platform.
  const Vec3 offset = m.rotation[0] * Eigen::Map<const Vec3>(params.center_offset.data());
  const Vec3 omega = m.omega_platform;
  m.center = detail::platform_position(params, pose) + offset;
  m.center_velocity = rate.head<3>() + omega.cross(offset);
  m.center_acceleration = acc.head<3>() + m.epsilon_platform.cross(offset) + omega.cross(omega.cross(offset));
  return m;
}

}  // namespace flightsim::ref
