// flightsim::model - coupled Newton-Euler inverse dynamics, generalised forces and the energy, for
// any hinge layout, 0..3 rings about any axes and mass centres off the joints (MODEL.md "Inverse
// dynamics", "Forward dynamics", "General mechanisms").
#pragma once

#include <vector>

#include "generator/model/kinematics.h"

namespace flightsim::model {

/// A mass centre in motion: its mass, position r, velocity ṙ and acceleration r̈ in B, and its arm
/// r − p from the platform centre A. Rings whose mass centres coincide (every c_k zero: all at C)
/// share one PointMass carrying their summed mass, as MODEL.md's m_r.
struct PointMass {
  sym::Expr mass;
  sym::Vector3 position, velocity, acceleration;
  sym::Vector3 arm_from_platform;
};

/// Everything the dynamics needs, derived from positions by time differentiation.
struct BodyMotion {
  BodyFrames frames;
  PointMass platform_mass;             ///< the platform's mass centre r_0 = p + R_P c_0
  std::vector<PointMass> ring_masses;  ///< the rings' mass centres r_k = c + R_k c_k, grouped
  // The rotational terms are in each body's own coordinates (Rᵀ times the B vector): see momentum_rate_in_body.
  sym::Vector3 platform_momentum_rate;            ///< R_Pᵀ Ḣ_0, Ḣ_0 about r_0 (N·m)
  std::vector<sym::Vector3> ring_momentum_rate;   ///< R_kᵀ Ḣ_k, Ḣ_k about r_k (N·m)
  std::vector<sym::Vector3> ring_gravity_moment;  ///< R_kᵀ ((R_k c_k) x m_k (r̈_k - g)) about C; zero if c_k = 0
};
BodyMotion body_motion(const ModelParameters& p, const Coordinates& c);

/// The 6x6 leg-force system (paper eq. 25, with the rings' reaction and every offset), written for
/// x_i = F_i / L_i and with moments about leg 1's platform hinge H_1 = p + R_P a_1 instead of A:
/// column i of A is (l_i ; (R_P a_i − R_P a_1) x l_i) = L_i (s_i ; ...), so A x = b is the paper's
/// system with its columns scaled by the leg lengths and its moment rows shifted by a multiple of its
/// force rows (b's moment likewise). The scaling costs nothing here (no unit vectors, six divisions
/// fewer) and changes nothing in the solve: Householder QR is invariant to column scaling, and
/// F_i = L_i x_i (leg_forces) is one rounding. The shift leaves the solution as it is and makes column 1
/// (l_1 ; 0), which the solve's first reflection exploits; it moves moments by |R_P a_1|, the platform's
/// radius, so the condition number stays that of the moments about A (within 1.5 x over the default
/// machine's workspace).
struct LegForceSystem {
  sym::Matrix<6, 6> matrix;  ///< column i: (l_i ; (R_P a_i − R_P a_1) x l_i)
  sym::Vector<6> rhs;        ///< (force ; moment about H_1) the legs must supply
};
LegForceSystem leg_force_system(const ModelParameters& p, const Legs& legs, const BodyMotion& motion);

/// The leg forces F_i = L_i x_i (N) from a solution x of the leg-force system.
sym::Vector<6> leg_forces(const Legs& legs, const sym::Vector<6>& solution);

/// Motor torques M_k about the ring axes R_{k-1} u_k (N·m), each carrying the rings outboard of it
/// and the gravity moments of off-centre mass centres; one per ring.
std::vector<sym::Expr> ring_torques(const ModelParameters& p, const BodyMotion& motion);

/// Generalised forces Q_j(q, q̇, q̈), j = 1..6+n, the actuators must deliver, by virtual power (Kane):
/// Q_j = Σ_bodies m (r̈ − g)·∂ṙ/∂q̇_j + Ḣ·∂ω/∂q̇_j. Q = (J_Lᵀ F ; M1..Mn) for the efforts of inverse
/// dynamics. Affine in q̈: M(q) = ∂Q/∂q̈, h(q, q̇) = Q at q̈ = 0.
std::vector<sym::Expr> generalized_forces(const ModelParameters& p, const Coordinates& c, const BodyMotion& motion);

/// MODEL.md's equations of motion M(q) q̈ + h(q, q̇) = B(q) u for the efforts u = (F ; M1..Mn).
template <int N>
struct EquationsOfMotion {
  sym::Matrix<N, N> mass;       ///< M(q) = ∂Q/∂q̈, symmetric positive definite
  sym::Vector<N> bias;          ///< h(q, q̇) = Q(q, q̇, 0): velocity and gravity terms
  sym::Matrix<N, N> actuation;  ///< B(q) = diag(J_Lᵀ, I): Q = (J_Lᵀ F ; M1..Mn) by virtual work
};

/// The equations of motion of a machine with N = 6 + n coordinates, from its generalised forces.
template <int N>
EquationsOfMotion<N> equations_of_motion(const ModelParameters& p, const Coordinates& c, const BodyMotion& motion,
                                         const sym::Matrix<6, 6>& leg_jacobian);

/// The efforts u = (F1..F6 ; M1..Mn) as one vector, in the order of the coordinates they drive.
template <int N>
sym::Vector<N> efforts(const sym::Vector<6>& leg_forces, const std::vector<sym::Expr>& ring_torques);

/// Forward dynamics: q̈ = M⁻¹ (B u − h), by a branch-free LDLᵀ factorisation of M.
template <int N>
sym::Vector<N> accelerations(const EquationsOfMotion<N>& equations, const sym::Vector<N>& efforts);

/// E = kinetic + potential energy (MODEL.md power balance), J.
sym::Expr energy(const ModelParameters& p, const BodyMotion& motion);

}  // namespace flightsim::model
