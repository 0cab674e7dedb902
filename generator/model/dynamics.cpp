// flightsim::model - Newton-Euler terms as MODEL.md writes them.
#include "generator/model/dynamics.h"

#include "generator/sym/rotation.h"

namespace flightsim::model {
namespace {

sym::Vector3 gravity_vector(const ModelParameters& p) {
  sym::Graph& g = p.gravity.graph();
  return sym::Vector3(g, {sym::constant(g, 0.0), sym::constant(g, 0.0), -p.gravity});  // MODEL.md: g = (0, 0, -g0)
}

/// Ḣ = J_w α + ω x (J_w ω) with J_w = R J Rᵀ (MODEL.md), evaluated as R (J α_b + ω_b x J ω_b) with
/// body-frame rates ω_b = Rᵀ ω, α_b = Rᵀ α: the same vector, without forming R J Rᵀ.
sym::Vector3 momentum_rate(const Frame& frame, const sym::Vector3& alpha, const sym::Matrix3& inertia) {
  const sym::Matrix3 to_body = frame.rotation.transpose();
  const sym::Vector3 omega_b = to_body * frame.angular_velocity;
  const sym::Vector3 alpha_b = to_body * alpha;
  return frame.rotation * (inertia * alpha_b + sym::cross(omega_b, inertia * omega_b));
}

sym::Vector3 axis_of(const sym::Matrix3& rotation, int axis) { return rotation.column(axis); }

}  // namespace

BodyMotion body_motion(const ModelParameters& p, const Coordinates& c) {
  const BodyFrames frames = body_frames(c);
  const sym::Vector3 position = platform_position(p, c);
  const sym::Vector3 center = turntable_center(p, c, frames);
  const sym::Vector3 center_velocity = sym::time_derivative(center, c.rates);
  const sym::Vector3 platform_acc = sym::time_derivative(sym::time_derivative(position, c.rates), c.rates);
  const sym::Vector3 epsilon = sym::time_derivative(frames.platform.angular_velocity, c.rates);  // ε_P = dω_P/dt
  std::array<sym::Vector3, 3> alpha{sym::Vector3(p.h.graph()), sym::Vector3(p.h.graph()), sym::Vector3(p.h.graph())};
  std::array<sym::Vector3, 3> ring_h = alpha;
  for (std::size_t k = 0; k < 3; ++k) {
    alpha[k] = sym::time_derivative(frames.rings[k].angular_velocity, c.rates);  // α_k = dω_k/dt
    ring_h[k] = momentum_rate(frames.rings[k], alpha[k], p.ring_inertia[k]);
  }
  return BodyMotion{frames, platform_acc, center, center_velocity, sym::time_derivative(center_velocity, c.rates),
                    epsilon, alpha, momentum_rate(frames.platform, epsilon, p.platform_inertia), ring_h};
}

LegForceSystem leg_force_system(const ModelParameters& p, const Legs& legs, const BodyMotion& m) {
  sym::Graph& g = p.h.graph();
  LegForceSystem system{sym::Matrix<6, 6>(g), sym::Vector<6>(g)};
  for (int i = 0; i < 6; ++i) {
    const auto leg = static_cast<std::size_t>(i);
    const sym::Vector3 moment_arm = sym::cross(legs.arm[leg], legs.unit[leg]);  // R_P a_i x s_i
    for (int r = 0; r < 3; ++r) {
      system.matrix.set(r, i, legs.unit[leg][r]);
      system.matrix.set(r + 3, i, moment_arm[r]);
    }
  }
  const sym::Vector3 g_vec = gravity_vector(p);
  const sym::Vector3 ring_load = p.ring_total_mass * (m.center_acceleration - g_vec);       // m_r (c̈ - g)
  const sym::Vector3 force = p.platform_mass * (m.platform_acceleration - g_vec) + ring_load;
  const sym::Vector3 offset = m.frames.platform.rotation * p.center_offset;         // R_P d
  const sym::Vector3 moment = m.platform_momentum_rate + m.ring_momentum_rate[0] + m.ring_momentum_rate[1] +
                              m.ring_momentum_rate[2] + sym::cross(offset, ring_load);
  for (int r = 0; r < 3; ++r) {
    system.rhs.set(r, force[r]);
    system.rhs.set(r + 3, moment[r]);
  }
  return system;
}

sym::Vector3 ring_torques(const BodyMotion& m) {
  const auto& h = m.ring_momentum_rate;
  const sym::Expr m3 = sym::dot(axis_of(m.frames.rings[1].rotation, 2), h[2]);                // (R_2 ez)·Ḣ_3
  const sym::Expr m2 = sym::dot(axis_of(m.frames.rings[0].rotation, 1), h[1] + h[2]);         // (R_1 ey)·(Ḣ_2+Ḣ_3)
  const sym::Expr m1 = sym::dot(axis_of(m.frames.platform.rotation, 0), h[0] + h[1] + h[2]);  // (R_P ex)·ΣḢ
  return sym::Vector3(m3.graph(), {m1, m2, m3});
}

sym::Vector<9> generalized_forces(const ModelParameters& p, const Coordinates& c, const BodyMotion& m) {
  const sym::Vector3 g_vec = gravity_vector(p);
  const sym::Vector3 position_rate = sym::time_derivative(platform_position(p, c), c.rates);
  // Partial velocities ∂v/∂q̇_j and ∂ω/∂q̇_j are Jacobians with respect to the rate symbols.
  const auto pv_platform = sym::jacobian(position_rate, c.qd);
  const auto pv_center = sym::jacobian(m.center_velocity, c.qd);
  const auto pw_platform = sym::jacobian(m.frames.platform.angular_velocity, c.qd);
  const sym::Vector3 platform_force = p.platform_mass * (m.platform_acceleration - g_vec);
  const sym::Vector3 ring_force = p.ring_total_mass * (m.center_acceleration - g_vec);
  sym::Vector<9> q_force = pv_platform.transpose() * platform_force + pv_center.transpose() * ring_force +
                           pw_platform.transpose() * m.platform_momentum_rate;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto pw_ring = sym::jacobian(m.frames.rings[k].angular_velocity, c.qd);
    q_force = q_force + pw_ring.transpose() * m.ring_momentum_rate[k];
  }
  return q_force;
}

sym::Expr energy(const ModelParameters& p, const Coordinates& c, const BodyMotion& m) {
  // E = ½ m0|ṗ|² + ½ ω_Pᵀ J0w ω_P + Σ_k (½ m_k|ċ|² + ½ ω_kᵀ J_kw ω_k) + g0 (m0 p_z + m_r c_z)
  const auto rotational = [](const Frame& f, const sym::Matrix3& inertia) {
    const sym::Vector3 omega_b = f.rotation.transpose() * f.angular_velocity;
    return 0.5 * sym::dot(omega_b, inertia * omega_b);
  };
  const sym::Vector3 position = platform_position(p, c);
  sym::Expr e = 0.5 * p.platform_mass * sym::squared_norm(sym::time_derivative(position, c.rates)) +
                rotational(m.frames.platform, p.platform_inertia) +
                0.5 * p.ring_total_mass * sym::squared_norm(m.center_velocity) +
                p.gravity * (p.platform_mass * position[2] + p.ring_total_mass * m.center[2]);
  for (std::size_t k = 0; k < 3; ++k) e = e + rotational(m.frames.rings[k], p.ring_inertia[k]);
  return e;
}

}  // namespace flightsim::model
