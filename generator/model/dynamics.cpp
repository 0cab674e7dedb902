// flightsim::model - Newton-Euler terms as MODEL.md writes them.
#include "generator/model/dynamics.h"

#include "generator/sym/linear_solve.h"
#include "generator/sym/substitute.h"

namespace flightsim::model {
namespace {

sym::Vector3 gravity_vector(const ModelParameters& p) {
  sym::Graph& g = p.gravity.graph();
  return sym::Vector3(g, {sym::constant(g, 0.0), sym::constant(g, 0.0), -p.gravity});  // MODEL.md: g = (0, 0, -g0)
}

bool is_zero(const sym::Vector3& v) {
  const sym::Graph& g = v.graph();
  return g.is_constant_value(v[0].id(), 0.0) && g.is_constant_value(v[1].id(), 0.0) &&
         g.is_constant_value(v[2].id(), 0.0);
}

bool same(const sym::Vector3& a, const sym::Vector3& b) { return a.ids() == b.ids(); }

/// Ḣ = J_w α + ω x (J_w ω) with J_w = R J Rᵀ (MODEL.md), in body coordinates: Rᵀ Ḣ = J α_b + ω_b x J ω_b,
/// where α_b = Rᵀ α = dω_b/dt (d(R ω_b)/dt = R (ω_b x ω_b + ω̇_b)). The same vector, without forming
/// R J Rᵀ or differentiating the world-frame rates.
sym::Vector3 momentum_rate_in_body(const Frame& frame, const sym::Matrix3& inertia, const sym::RateMap& rates) {
  const sym::Vector3& omega_b = frame.angular_velocity_in_body;
  const sym::Vector3 alpha_b = sym::time_derivative(omega_b, rates);
  return inertia * alpha_b + sym::cross(omega_b, inertia * omega_b);
}

/// Σ_{j >= k} of each ring's `terms` (vectors in the ring's own coordinates), in ring k's coordinates:
/// the moment the motor of ring k carries, summed inward one joint at a time (v in frame j is J_j v in
/// frame j-1), so each ring adds one elementary turn instead of a full rotation to B.
sym::Vector3 carried_from(const BodyMotion& m, const std::vector<sym::Vector3>& terms, std::size_t k) {
  sym::Vector3 carried = terms.back();
  for (std::size_t j = terms.size() - 1; j > k; --j) carried = terms[j - 1] + m.frames.rings[j].joint * carried;
  return carried;
}

/// m (r̈ − g): the force the point mass needs.
sym::Vector3 needed_force(const ModelParameters& p, const PointMass& point) {
  return point.mass * (point.acceleration - gravity_vector(p));
}

PointMass moving_point(const Coordinates& c, const sym::Expr& mass, const sym::Vector3& position,
                       const sym::Vector3& arm_from_platform) {
  const sym::Vector3 velocity = sym::time_derivative(position, c.rates);
  return {mass, position, velocity, sym::time_derivative(velocity, c.rates), arm_from_platform};
}

}  // namespace

BodyMotion body_motion(const ModelParameters& p, const Coordinates& c) {
  sym::Graph& g = p.h.graph();
  BodyFrames frames = body_frames(p, c);
  const sym::Vector3 position = platform_position(p, c);
  const sym::Vector3 center = turntable_center(p, c, frames);
  const sym::Vector3 center_arm = frames.platform.rotation * p.center_offset;          // R_P d
  const sym::Vector3 platform_arm = frames.platform.rotation * p.platform.com_offset;  // R_P c_0
  BodyMotion m{frames, moving_point(c, p.platform.mass, position + platform_arm, platform_arm),
               {},     momentum_rate_in_body(frames.platform, p.platform.inertia, c.rates),
               {},     {}};
  for (std::size_t k = 0; k < p.rings.size(); ++k) {
    const Frame& frame = frames.rings[k];
    const BodyParameters& body = p.rings[k].body;
    m.ring_momentum_rate.push_back(momentum_rate_in_body(frame, body.inertia, c.rates));
    const sym::Vector3 com_arm = frame.rotation * body.com_offset;  // R_k c_k, zero for a centred ring
    const sym::Vector3 com = center + com_arm;
    // Rings with coinciding mass centres (the same expression, e.g. all at C) move as one point mass.
    bool joined = false;
    for (PointMass& point : m.ring_masses) {
      if (!same(point.position, com)) continue;
      point.mass = point.mass + body.mass;
      joined = true;
    }
    const PointMass own = moving_point(c, body.mass, com, center_arm + com_arm);
    if (!joined) m.ring_masses.push_back(own);
    // Rᵀ_k ((R_k c_k) x m_k (r̈_k - g)) = c_k x Rᵀ_k m_k (r̈_k - g): the ring's weight and inertia force
    // about C, in the ring's coordinates.
    sym::Vector3 moment(g);
    if (!is_zero(com_arm)) moment = sym::cross(body.com_offset, frame.rotation.transpose() * needed_force(p, own));
    m.ring_gravity_moment.push_back(moment);
  }
  return m;
}

LegForceSystem leg_force_system(const ModelParameters& p, const Legs& legs, const BodyMotion& m) {
  sym::Graph& g = p.h.graph();
  LegForceSystem system{sym::Matrix<6, 6>(g), sym::Vector<6>(g)};
  // Moments about leg 1's platform hinge H_1 = p + R_P a_1, a point of leg 1's line: column 1 is then
  // (l_1 ; 0) (the graph folds x - x and 0 · y), and the solve's first reflection acts on three rows
  // instead of six. Leg i's moment about H_1 is (R_P a_i - R_P a_1) x l_i, taken at its own platform hinge.
  for (int i = 0; i < 6; ++i) {
    const auto leg = static_cast<std::size_t>(i);
    const sym::Vector3 moment_arm = sym::cross(legs.arm[leg] - legs.arm[0], legs.leg_vector[leg]);
    for (int r = 0; r < 3; ++r) {
      system.matrix.set(r, i, legs.leg_vector[leg][r]);
      system.matrix.set(r + 3, i, moment_arm[r]);
    }
  }
  // Force: Σ m (r̈ − g) over the bodies; moment about A: Σ Ḣ + Σ (r − p) x m (r̈ − g), the Ḣ summed in
  // platform coordinates and turned to B once.
  const sym::Vector3 platform_force = needed_force(p, m.platform_mass);
  sym::Vector3 force = platform_force;
  sym::Vector3 spin = m.platform_momentum_rate;
  if (!m.ring_momentum_rate.empty()) spin = spin + m.frames.rings[0].joint * carried_from(m, m.ring_momentum_rate, 0);
  sym::Vector3 moment = m.frames.platform.rotation * spin;
  for (const PointMass& point : m.ring_masses) {
    const sym::Vector3 load = needed_force(p, point);
    force = force + load;
    moment = moment + sym::cross(point.arm_from_platform, load);
  }
  moment = moment + sym::cross(m.platform_mass.arm_from_platform, platform_force);
  moment = moment + sym::cross(force, legs.arm[0]);  // about H_1: τ_A + (A − H_1) x f, A − H_1 = −R_P a_1
  for (int r = 0; r < 3; ++r) {
    system.rhs.set(r, force[r]);
    system.rhs.set(r + 3, moment[r]);
  }
  return system;
}

sym::Vector<6> leg_forces(const Legs& legs, const sym::Vector<6>& solution) {
  sym::Vector<6> forces(solution.graph());
  for (int i = 0; i < 6; ++i) forces.set(i, legs.length[i] * solution[i]);
  return forces;
}

std::vector<sym::Expr> ring_torques(const ModelParameters& p, const BodyMotion& m) {
  // M_k = (R_{k-1} u_k) · Σ_{j >= k} (Ḣ_j + (R_j c_j) x m_j (r̈_j - g)): the motor carries every ring
  // outboard of it, about C on its own axis. In ring k's coordinates the axis is u_k itself
  // (Rot(u_k, q) u_k = u_k), so M_k = u_k · (the carried sum in frame k).
  std::vector<sym::Vector3> loads;
  for (std::size_t k = 0; k < p.rings.size(); ++k) loads.push_back(m.ring_momentum_rate[k] + m.ring_gravity_moment[k]);
  std::vector<sym::Expr> torques;
  for (std::size_t k = 0; k < p.rings.size(); ++k)
    torques.push_back(sym::dot(p.rings[k].axis, carried_from(m, loads, k)));
  return torques;
}

std::vector<sym::Expr> generalized_forces(const ModelParameters& p, const Coordinates& c, const BodyMotion& m) {
  // Partial velocities ∂v/∂q̇_j and ∂ω/∂q̇_j are derivatives with respect to the rate symbols.
  const auto partial = [](const sym::Vector3& v, const sym::Expr& rate) {
    sym::Graph& g = v.graph();
    const auto column = sym::directional_derivative(g, v.ids(), {{rate.id(), g.constant(1.0)}});
    return sym::Vector3(g, {sym::Expr(g, column[0]), sym::Expr(g, column[1]), sym::Expr(g, column[2])});
  };
  const sym::Vector3 platform_force = needed_force(p, m.platform_mass);
  std::vector<sym::Vector3> ring_forces;
  for (const PointMass& point : m.ring_masses) ring_forces.push_back(needed_force(p, point));
  std::vector<sym::Expr> q_force;
  for (const sym::Expr& rate : c.qd) {
    sym::Expr sum = sym::dot(partial(m.platform_mass.velocity, rate), platform_force);
    for (std::size_t g = 0; g < m.ring_masses.size(); ++g)
      sum = sum + sym::dot(partial(m.ring_masses[g].velocity, rate), ring_forces[g]);
    // ∂ω/∂q̇_j · Ḣ = (R ∂ω_b/∂q̇_j) · (R Rᵀ Ḣ): both in body coordinates.
    sum = sum + sym::dot(partial(m.frames.platform.angular_velocity_in_body, rate), m.platform_momentum_rate);
    for (std::size_t k = 0; k < m.frames.rings.size(); ++k)
      sum = sum + sym::dot(partial(m.frames.rings[k].angular_velocity_in_body, rate), m.ring_momentum_rate[k]);
    q_force.push_back(sum);
  }
  return q_force;
}

template <int N>
EquationsOfMotion<N> equations_of_motion(const ModelParameters& p, const Coordinates& c, const BodyMotion& motion,
                                         const sym::Matrix<6, 6>& leg_jacobian) {
  sym::Graph& g = p.h.graph();
  const sym::Vector<N> q_force = vector_part<N>(generalized_forces(p, c, motion));
  EquationsOfMotion<N> eom{sym::jacobian(q_force, vector_part<N>(c.qdd)), sym::Vector<N>(g), sym::Matrix<N, N>(g)};
  // Q is affine in q̈, so its value at q̈ = 0 is the rest of it.
  sym::Substitution at_rest;
  for (const sym::Expr& acceleration : c.qdd) at_rest.emplace(acceleration.id(), g.constant(0.0));
  const std::vector<sym::ExprId> bias = sym::substitute(g, q_force.ids(), at_rest);
  for (int i = 0; i < N; ++i) eom.bias.set(i, sym::Expr(g, bias[static_cast<std::size_t>(i)]));
  const sym::Matrix<6, 6> leg_part = leg_jacobian.transpose();
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      if (i < 6 && j < 6)
        eom.actuation.set(i, j, leg_part(i, j));
      else if (i == j)
        eom.actuation.set(i, j, sym::constant(g, 1.0));
  return eom;
}

template <int N>
sym::Vector<N> efforts(const sym::Vector<6>& leg_forces, const std::vector<sym::Expr>& ring_torques) {
  FLIGHTSIM_CHECK(ring_torques.size() == static_cast<std::size_t>(N - 6), "efforts: one torque per ring");
  sym::Vector<N> u(leg_forces.graph());
  for (int i = 0; i < N; ++i) u.set(i, i < 6 ? leg_forces[i] : ring_torques[static_cast<std::size_t>(i - 6)]);
  return u;
}

template <int N>
sym::Vector<N> accelerations(const EquationsOfMotion<N>& equations, const sym::Vector<N>& efforts) {
  return sym::ldlt_solve(equations.mass, equations.actuation * efforts - equations.bias);
}

// The machines have 0..3 rings.
#define FLIGHTSIM_INSTANTIATE_DYNAMICS(N)                                                                             \
  template EquationsOfMotion<N> equations_of_motion<N>(const ModelParameters&, const Coordinates&, const BodyMotion&, \
                                                       const sym::Matrix<6, 6>&);                                     \
  template sym::Vector<N> efforts<N>(const sym::Vector<6>&, const std::vector<sym::Expr>&);                           \
  template sym::Vector<N> accelerations<N>(const EquationsOfMotion<N>&, const sym::Vector<N>&);
FLIGHTSIM_INSTANTIATE_DYNAMICS(6)
FLIGHTSIM_INSTANTIATE_DYNAMICS(7)
FLIGHTSIM_INSTANTIATE_DYNAMICS(8)
FLIGHTSIM_INSTANTIATE_DYNAMICS(9)
#undef FLIGHTSIM_INSTANTIATE_DYNAMICS

sym::Expr energy(const ModelParameters& p, const BodyMotion& m) {
  // E = Σ_k [½ m_k |ṙ_k|² + ½ ω_kᵀ J_kw ω_k + m_k g0 z(r_k)] (MODEL.md "General mechanisms").
  const auto rotational = [](const Frame& f, const sym::Matrix3& inertia) {
    const sym::Vector3& omega_b = f.angular_velocity_in_body;  // ω_kᵀ J_kw ω_k = ω_bᵀ J ω_b
    return 0.5 * sym::dot(omega_b, inertia * omega_b);
  };
  const PointMass& platform = m.platform_mass;
  sym::Expr e =
      0.5 * platform.mass * sym::squared_norm(platform.velocity) + rotational(m.frames.platform, p.platform.inertia);
  sym::Expr weight = platform.mass * platform.position[2];
  for (const PointMass& point : m.ring_masses) {
    e = e + 0.5 * point.mass * sym::squared_norm(point.velocity);
    weight = weight + point.mass * point.position[2];
  }
  e = e + p.gravity * weight;
  for (std::size_t k = 0; k < p.rings.size(); ++k) e = e + rotational(m.frames.rings[k], p.rings[k].body.inertia);
  return e;
}

}  // namespace flightsim::model
