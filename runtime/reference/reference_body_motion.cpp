// Reference body motion of the ring chain (MODEL.md "General mechanisms"): every body's rotation,
// angular velocity and acceleration, its mass centre's motion, and the gimbal determinant.
#include <stdexcept>
#include <string>

#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {
namespace detail {

void require_size(const char* name, Eigen::Index size, int expected) {
  if (size != expected) {
    throw std::invalid_argument(std::string("flightsim::ref: ") + name + " has " + std::to_string(size) +
                                " entries, the mechanism needs " + std::to_string(expected));
  }
}

}  // namespace detail
namespace {

/// A body point at `arm` = R ρ from a reference point moving with (velocity, acceleration), on a body
/// turning with (ω, α): ẋ = v + ω × arm, ẍ = a + α × arm + ω × (ω × arm) (ρ is fixed in the body).
void move_point(BodyState& body, const Vec3& origin, const Vec3& velocity, const Vec3& acceleration,
                const Vec3& body_offset) {
  const Vec3 arm = body.rotation * body_offset;
  body.com = origin + arm;
  body.com_velocity = velocity + body.omega.cross(arm);
  body.com_acceleration = acceleration + body.alpha.cross(arm) + body.omega.cross(body.omega.cross(arm));
}

}  // namespace

BodyMotion body_motion(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd) {
  const int n = mech.ring_count();
  detail::require_size("q", q.size(), 6 + n);
  detail::require_size("q rates", qd.size(), 6 + n);
  detail::require_size("q accelerations", qdd.size(), 6 + n);
  const Vec6 pose = q.head<6>(), rate = qd.head<6>(), acc = qdd.head<6>();
  BodyMotion m;
  m.bodies.resize(static_cast<std::size_t>(1 + n));

  BodyState& platform = m.bodies[0];
  platform.rotation = platform_rotation(pose);
  platform.omega = detail::platform_omega(pose, rate);
  platform.alpha = detail::platform_epsilon(pose, rate, acc);
  const Vec3 p = detail::platform_position(mech, pose);
  const Vec3 platform_com = mech.platform ? mech.platform->com_offset : Vec3::Zero();
  move_point(platform, p, rate.head<3>(), acc.head<3>(), platform_com);

  // c = p + R_P d, d fixed in the platform: the same rule as a platform mass centre.
  BodyState center = platform;
  move_point(center, p, rate.head<3>(), acc.head<3>(), mech.center_offset);
  m.center = center.com;
  m.center_velocity = center.com_velocity;
  m.center_acceleration = center.com_acceleration;

  // R_k = R_{k−1} Rot(u_k, q_{6+k}); the joint axis e_k = R_{k−1} u_k is fixed in the carrier, so
  // ė_k = ω_{k−1} × e_k, ω_k = ω_{k−1} + e_k q̇_{6+k} and α_k = α_{k−1} + e_k q̈_{6+k} + q̇_{6+k} ω_{k−1} × e_k.
  for (int k = 1; k <= n; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const Ring& ring = mech.rings[index - 1];
    const BodyState& carrier = m.bodies[index - 1];
    const Vec3 axis = carrier.rotation * ring.axis;
    BodyState& body = m.bodies[index];
    body.rotation = carrier.rotation * axis_rotation(ring.axis, q[5 + k]);
    body.omega = carrier.omega + axis * qd[5 + k];
    body.alpha = carrier.alpha + axis * qdd[5 + k] + carrier.omega.cross(axis) * qd[5 + k];
    // Every ring turns about C, so its mass centre is c + R_k c_k.
    move_point(body, m.center, m.center_velocity, m.center_acceleration, ring.body.com_offset);
    m.joint_axes.push_back(axis);
  }
  return m;
}

double gimbal_determinant(const Mechanism& mech, const VecQ& q) {
  detail::require_size("q", q.size(), mech.coordinate_count());
  if (mech.ring_count() < 3) return 1.0;
  const VecQ zero = VecQ::Zero(q.size());
  const BodyMotion m = body_motion(mech, q, zero, zero);
  Mat3 w;
  w << m.joint_axes[0], m.joint_axes[1], m.joint_axes[2];
  return w.determinant();
}

}  // namespace flightsim::ref
