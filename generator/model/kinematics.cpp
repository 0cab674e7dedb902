// flightsim::model - kinematics as MODEL.md writes it.
#include "generator/model/kinematics.h"

#include <optional>

#include "generator/sym/rotation.h"
#include "generator/sym/simplify.h"

namespace flightsim::model {
namespace {

/// The elementary rotation by `angle` about `axis` if that is the constant ±e_x, ±e_y or ±e_z.
std::optional<sym::Matrix3> elementary_rotation(const sym::Vector3& axis, const sym::Expr& angle) {
  const sym::Graph& g = axis.graph();
  for (int k = 0; k < 3; ++k) {
    for (const double sign : {1.0, -1.0}) {
      bool match = true;
      for (int r = 0; r < 3; ++r) match = match && g.is_constant_value(axis[r].id(), r == k ? sign : 0.0);
      if (!match) continue;
      const sym::Expr turn = sign > 0.0 ? angle : -angle;  // Rot(-e, θ) = Rot(e, -θ)
      return k == 0 ? sym::rot_x(turn) : k == 1 ? sym::rot_y(turn) : sym::rot_z(turn);
    }
  }
  return std::nullopt;
}

/// The frame of a ring turning by q = `angle` about `axis` (carrier frame) on `carrier`. About a
/// coordinate axis the joint is an elementary rotation whose angular velocity is derived by
/// differentiation (rotation.h). About any other unit axis it is Rodrigues' Rot(u, q), whose relative
/// angular velocity is u q̇ (in either frame, as Rot(u, q) u = u): deriving that from Rᵀ Ṙ needs
/// |u| = 1, which the graph cannot know of symbols.
Frame ring_frame(const Frame& carrier, const sym::Vector3& axis, const sym::Expr& angle, const sym::Expr& rate,
                 const sym::RateMap& rates) {
  if (const auto joint = elementary_rotation(axis, angle)) return compose(carrier, *joint, rates);
  return compose(carrier, sym::rot_axis(axis, angle), rate * axis);
}

}  // namespace

sym::Vector3 platform_position(const ModelParameters& p, const Coordinates& c) {
  return sym::Vector3(c.q[0].graph(), {c.q[0], c.q[1], p.h + c.q[2]});  // MODEL.md: p = (q1, q2, h + q3)
}

BodyFrames body_frames(const ModelParameters& p, const Coordinates& c) {
  // MODEL.md: R_P = Rx(q4) Ry(q5) Rz(q6); R_k = R_{k-1} Rot(u_k, q_{6+k}).
  const Frame base = base_frame(c.q[0].graph());
  const Frame after_x = compose(base, sym::rot_x(c.q[3]), c.rates);
  const Frame after_y = compose(after_x, sym::rot_y(c.q[4]), c.rates);
  BodyFrames frames{compose(after_y, sym::rot_z(c.q[5]), c.rates), {}};
  for (std::size_t k = 0; k < p.rings.size(); ++k) {
    const Frame& carrier = k == 0 ? frames.platform : frames.rings[k - 1];
    frames.rings.push_back(ring_frame(carrier, p.rings[k].axis, c.q[6 + k], c.qd[6 + k], c.rates));
  }
  return frames;
}

sym::Vector3 ring_axis_in_base(const ModelParameters& p, const BodyFrames& frames, std::size_t k) {
  const sym::Matrix3& carrier = k == 0 ? frames.platform.rotation : frames.rings[k - 1].rotation;
  const sym::Vector3& u = p.rings[k].axis;
  const sym::Graph& g = u.graph();
  for (int axis = 0; axis < 3; ++axis) {  // R e_k is a column of R: no products by 0 and 1
    bool match = true;
    for (int r = 0; r < 3; ++r) match = match && g.is_constant_value(u[r].id(), r == axis ? 1.0 : 0.0);
    if (match) return carrier.column(axis);
  }
  return carrier * u;
}

Legs legs(sym::Graph& g, const ModelParameters& p, const Coordinates& c) {
  const HingePoints hinges = hinge_points(p);
  const sym::Vector3 position = platform_position(p, c);
  const sym::Matrix3 rotation = body_frames(p, c).platform.rotation;
  Legs out{{sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)},
           {sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)},
           {sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)},
           sym::Vector<6>(g)};
  // Where a triangle of platform points closes (the semi-regular hexagons: a_1 + a_3 + a_5 = 0 and
  // a_2 + a_4 + a_6 = 0, verified on the numbers by closed_triangles), its third arm is minus the sum
  // of the other two: three fewer products per triangle in every function that needs the arms.
  const std::vector<ClosedTriangle> closed = closed_triangles(hinges);
  std::array<bool, 6> derived{};
  for (const ClosedTriangle& t : closed) derived[t.closing] = true;
  for (std::size_t i = 0; i < 6; ++i)
    if (!derived[i]) out.arm[i] = rotation * hinges.platform[i];
  for (const ClosedTriangle& t : closed) out.arm[t.closing] = -(out.arm[t.first] + out.arm[t.second]);
  for (std::size_t i = 0; i < 6; ++i) {
    // MODEL.md: l_i = p + R_P a_i - b_i, summed as (p - b_i) + R_P a_i: hinges with a common base
    // coordinate then share p - b_i (the hexagons are mirror-symmetric).
    const sym::Vector3 leg = (position - hinges.base[i]) + out.arm[i];
    const sym::Expr length = sym::norm(leg);  // eq. 8: L_i = |l_i|
    out.length.set(static_cast<int>(i), length);
    out.leg_vector[i] = leg;
    out.unit[i] = (1.0 / length) * leg;  // eq. 20: s_i = l_i / L_i
  }
  return out;
}

sym::Matrix<6, 6> leg_jacobian(const Legs& legs, const Coordinates& c) {
  return sym::jacobian(legs.length, vector_part<6>(c.q));
}

sym::Vector3 turntable_center(const ModelParameters& p, const Coordinates& c, const BodyFrames& frames) {
  return platform_position(p, c) + frames.platform.rotation * p.center_offset;  // MODEL.md: c = p + R_P d
}

LegRates leg_rates(const Legs& legs, const Coordinates& c) {
  const sym::Vector<6> rate = sym::time_derivative(legs.length, c.rates);
  return {rate, sym::time_derivative(rate, c.rates)};
}

sym::Expr gimbal_determinant(const ModelParameters& p, const Coordinates& c) {
  // det W = det(R_P [u_1, J_1 u_2, J_1 J_2 u_3]) with the joint rotations J_k, and det R_P = 1: so it
  // is built in the platform frame from q7, q8 alone, then sin² + cos² = 1 is applied.
  FLIGHTSIM_CHECK(p.rings.size() == 3 && c.count() == 9, "gimbal_determinant: three rings");
  sym::Graph& g = p.h.graph();
  Coordinates at_home_pose = c;
  for (std::size_t i = 3; i < 6; ++i) at_home_pose.q[i] = sym::constant(g, 0.0);  // R_P = I
  const BodyFrames frames = body_frames(p, at_home_pose);
  const sym::Vector3 u1 = ring_axis_in_base(p, frames, 0), u2 = ring_axis_in_base(p, frames, 1),
                     u3 = ring_axis_in_base(p, frames, 2);
  return sym::simplify_trig(sym::Vector<1>(g, {sym::dot(u1, sym::cross(u2, u3))}))[0];
}

}  // namespace flightsim::model
