// flightsim::model - coupled Newton-Euler inverse dynamics, generalised forces, mass matrix and
// bias, and the energy (MODEL.md "Inverse dynamics", "Forward dynamics").
#pragma once

#include "generator/model/kinematics.h"

namespace flightsim::model {

/// Everything the dynamics needs, derived from positions by time differentiation.
struct BodyMotion {
  BodyFrames frames;
  sym::Vector3 platform_acceleration;       ///< p̈ (m/s²)
  sym::Vector3 center;                      ///< c (m)
  sym::Vector3 center_velocity;             ///< ċ (m/s)
  sym::Vector3 center_acceleration;         ///< c̈ (m/s²)
  sym::Vector3 platform_angular_acceleration;  ///< ε_P (rad/s²)
  std::array<sym::Vector3, 3> ring_angular_acceleration;  ///< α_k (rad/s²)
  sym::Vector3 platform_momentum_rate;      ///< Ḣ_P about A (N·m)
  std::array<sym::Vector3, 3> ring_momentum_rate;  ///< Ḣ_k about C (N·m)
};
BodyMotion body_motion(const ModelParameters& p, const Coordinates& c);

/// The 6x6 leg-force system A F = b (paper eq. 25, with the rings' reaction and the offset d).
struct LegForceSystem {
  sym::Matrix<6, 6> matrix;   ///< column i: (s_i ; R_P a_i x s_i)
  sym::Vector<6> rhs;         ///< (force ; moment about A) the legs must supply
};
LegForceSystem leg_force_system(const ModelParameters& p, const Legs& legs, const BodyMotion& motion);

/// Motor torques M1..M3 about the ring axes (N·m), each carrying the rings outboard of it.
sym::Vector3 ring_torques(const BodyMotion& motion);

/// Generalised forces Q(q, q̇, q̈) the actuators must deliver, by virtual power (Kane):
/// Q_j = Σ_bodies m (a − g)·∂v/∂q̇_j + Ḣ·∂ω/∂q̇_j. Q = (J_Lᵀ F ; M1, M2, M3) for the efforts of
/// inverse dynamics. Affine in q̈: M(q) = ∂Q/∂q̈, h(q, q̇) = Q at q̈ = 0.
sym::Vector<9> generalized_forces(const ModelParameters& p, const Coordinates& c, const BodyMotion& motion);

/// E = kinetic + potential energy (MODEL.md power balance), J.
sym::Expr energy(const ModelParameters& p, const Coordinates& c, const BodyMotion& motion);

}  // namespace flightsim::model
