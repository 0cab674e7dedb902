// flightsim::model - kinematics as MODEL.md writes it.
#include "generator/model/kinematics.h"

#include "generator/sym/rotation.h"

namespace flightsim::model {

sym::Vector3 platform_position(const ModelParameters& p, const Coordinates& c) {
  return sym::Vector3(c.q.graph(), {c.q[0], c.q[1], p.h + c.q[2]});  // MODEL.md: p = (q1, q2, h + q3)
}

BodyFrames body_frames(const Coordinates& c) {
  // MODEL.md: R_P = Rx(q4) Ry(q5) Rz(q6); R_1 = R_P Rx(q7); R_2 = R_1 Ry(q8); R_3 = R_2 Rz(q9).
  const Frame base = base_frame(c.q.graph());
  const Frame after_x = compose(base, sym::rot_x(c.q[3]), c.rates);
  const Frame after_y = compose(after_x, sym::rot_y(c.q[4]), c.rates);
  const Frame platform = compose(after_y, sym::rot_z(c.q[5]), c.rates);
  const Frame outer = compose(platform, sym::rot_x(c.q[6]), c.rates);
  const Frame middle = compose(outer, sym::rot_y(c.q[7]), c.rates);
  const Frame inner = compose(middle, sym::rot_z(c.q[8]), c.rates);
  return {platform, {outer, middle, inner}};
}

Legs legs(sym::Graph& g, const ModelParameters& p, const Coordinates& c) {
  const HingePoints hinges = hinge_points(g, p);
  const sym::Vector3 position = platform_position(p, c);
  const sym::Matrix3 rotation = body_frames(c).platform.rotation;
  Legs out{{sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)},
           {sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)},
           sym::Vector<6>(g)};
  // Each triangle of the semi-regular hexagon closes (MODEL.md table: a_1 + a_3 + a_5 = 0 and
  // a_2 + a_4 + a_6 = 0 for every n1, m1), so two of the six arms R_P a_i are sums of the others:
  // six fewer products in every function that needs the arms.
  for (const std::size_t i : {0u, 2u, 3u, 5u}) out.arm[i] = rotation * hinges.platform[i];
  out.arm[4] = -(out.arm[0] + out.arm[2]);
  out.arm[1] = -(out.arm[3] + out.arm[5]);
  for (std::size_t i = 0; i < 6; ++i) {
    // MODEL.md: l_i = p + R_P a_i - b_i, summed as (p - b_i) + R_P a_i: hinges with a common base
    // coordinate then share p - b_i (the hexagons are mirror-symmetric).
    const sym::Vector3 leg = (position - hinges.base[i]) + out.arm[i];
    const sym::Expr length = sym::norm(leg);                          // eq. 8: L_i = |l_i|
    out.length.set(static_cast<int>(i), length);
    out.unit[i] = (1.0 / length) * leg;                                // eq. 20: s_i = l_i / L_i
  }
  return out;
}

sym::Matrix<6, 6> leg_jacobian(const Legs& legs, const Coordinates& c) {
  return sym::jacobian(legs.length, platform_part(c.q));
}

sym::Vector3 turntable_center(const ModelParameters& p, const Coordinates& c, const BodyFrames& frames) {
  return platform_position(p, c) + frames.platform.rotation * p.center_offset;  // MODEL.md: c = p + R_P d
}

}  // namespace flightsim::model
