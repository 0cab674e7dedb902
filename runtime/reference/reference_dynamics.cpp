// Reference dynamics: coupled Newton–Euler inverse dynamics, energy, generalised forces, M(q), h(q, q̇)
// and forward dynamics (MODEL.md "Inverse dynamics", "Forward dynamics").
#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {
namespace {

double ring_mass(const Params& params) {
  return params.rings[0].mass + params.rings[1].mass + params.rings[2].mass;
}

Vec3 gravity_vector(const Params& params) { return {0.0, 0.0, -params.gravity}; }

// Ḣ = J_w α + ω × (J_w ω): rate of angular momentum about the mass centre (MODEL.md "Inverse dynamics").
Vec3 angular_momentum_rate(const Mat3& rotation, const InertiaEntries& inertia, const Vec3& omega,
                           const Vec3& alpha) {
  const Mat3 jw = detail::world_inertia(rotation, inertia);
  return jw * alpha + omega.cross(jw * omega);
}

// Columns (s_i ; r_i × s_i): the wrench about A of a unit force along leg i (paper eq. 25's [S; R]).
Mat6 leg_wrench_matrix(const Params& params, const Vec6& pose) {
  const detail::LegVectors legs = detail::leg_vectors(params, pose);
  Mat6 wrenches;
  for (int i = 0; i < 6; ++i) {
    const Vec3 s = legs.leg[i].normalized();
    wrenches.col(i) << s, legs.lever[i].cross(s);
  }
  return wrenches;
}

}  // namespace

Efforts inverse_dynamics(const Params& params, const Vec9& q, const Vec9& qd, const Vec9& qdd, Coupling coupling) {
  const BodyMotion m = body_motion(params, q, qd, qdd);
  const Vec3 g = gravity_vector(params);
  const double m_r = ring_mass(params);
  const Vec3 platform_force = params.platform_mass * (qdd.head<3>() - g);
  // The turntable's mass centre is C, so the rings load the platform with m_r (c̈ − g) at C.
  const Vec3 ring_force = m_r * (m.center_acceleration - g);
  const Vec3 offset = m.rotation[0] * Eigen::Map<const Vec3>(params.center_offset.data());

  std::array<Vec3, 3> ring_h_dot;  // Ḣ_1, Ḣ_2, Ḣ_3 about C
  for (std::size_t k = 0; k < 3; ++k) {
    ring_h_dot[k] =
        angular_momentum_rate(m.rotation[k + 1], params.rings[k].inertia, m.omega_ring[k], m.alpha_ring[k]);
  }
  const Vec3 platform_h_dot =
      angular_momentum_rate(m.rotation[0], params.platform_inertia, m.omega_platform, m.epsilon_platform);

  // MODEL.md "Inverse dynamics", six leg forces: Σ F_i s_i = m0 (p̈ − g) + m_r (c̈ − g) and
  // Σ F_i (r_i × s_i) = Ḣ_P + Ḣ_1 + Ḣ_2 + Ḣ_3 + r_d × m_r (c̈ − g). PaperNeglected drops Ḣ_1..Ḣ_3.
  Vec3 moment = platform_h_dot + offset.cross(ring_force);
  if (coupling == Coupling::Full) moment += ring_h_dot[0] + ring_h_dot[1] + ring_h_dot[2];
  Vec6 rhs;
  rhs << platform_force + ring_force, moment;

  Efforts efforts;
  // Column-pivoting QR: rank-revealing and backward stable, so near-singular poses degrade gracefully.
  efforts.F = leg_wrench_matrix(params, q.head<6>()).colPivHouseholderQr().solve(rhs);
  // MODEL.md ring torques: each motor carries its own ring and every ring inside it.
  const Vec3 axis1 = m.rotation[0].col(0), axis2 = m.rotation[1].col(1), axis3 = m.rotation[2].col(2);
  efforts.M << axis1.dot(ring_h_dot[0] + ring_h_dot[1] + ring_h_dot[2]),  //
      axis2.dot(ring_h_dot[1] + ring_h_dot[2]),                             //
      axis3.dot(ring_h_dot[2]);
  return efforts;
}

double energy(const Params& params, const Vec9& q, const Vec9& qd) {
  // MODEL.md "Inverse dynamics", power balance: E = ½ m0|ṗ|² + ½ ω_Pᵀ J0w ω_P
  //   + Σ_k (½ m_k'|ċ|² + ½ ω_kᵀ J_kw ω_k) + g0 (m0 p_z + m_r c_z).
  const BodyMotion m = body_motion(params, q, qd, Vec9::Zero());
  const Vec3& omega_p = m.omega_platform;
  double kinetic = 0.5 * params.platform_mass * qd.head<3>().squaredNorm() +
                   0.5 * omega_p.dot(detail::world_inertia(m.rotation[0], params.platform_inertia) * omega_p);
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3& omega = m.omega_ring[k];
    kinetic += 0.5 * params.rings[k].mass * m.center_velocity.squaredNorm() +
               0.5 * omega.dot(detail::world_inertia(m.rotation[k + 1], params.rings[k].inertia) * omega);
  }
  const double p_z = params.h + q[2];
  const double potential = params.gravity * (params.platform_mass * p_z + ring_mass(params) * m.center.z());
  return kinetic + potential;
}

Vec9 generalized_forces(const Params& params, const Vec9& q, const Efforts& efforts) {
  // MODEL.md "Forward dynamics": Q = (J_Lᵀ F ; M1, M2, M3), by virtual work with L̇ = J_L q̇_{1..6}.
  Vec9 forces;
  forces << leg_jacobian(params, q.head<6>()).transpose() * efforts.F, efforts.M;
  return forces;
}

// Q(q, q̇, q̈) = generalized_forces(inverse_dynamics(q, q̇, q̈)) equals M(q) q̈ + h(q, q̇) and is affine
// in q̈ (the leg system's matrix does not depend on q̈; its right-hand side and the ring torques are
// affine in q̈). So column j of M is Q at q̇ = 0, q̈ = e_j with gravity switched off (then h = 0
// exactly: no velocity products and no weight), and h is Q at q̈ = 0 with gravity kept.
Mat9 mass_matrix(const Params& params, const Vec9& q) {
  Params weightless = params;
  weightless.gravity = 0.0;
  Mat9 mass;
  for (int j = 0; j < 9; ++j) {
    const Vec9 unit = Vec9::Unit(j);
    mass.col(j) = generalized_forces(weightless, q, inverse_dynamics(weightless, q, Vec9::Zero(), unit));
  }
  return mass;
}

Vec9 bias_forces(const Params& params, const Vec9& q, const Vec9& qd) {
  return generalized_forces(params, q, inverse_dynamics(params, q, qd, Vec9::Zero()));
}

Vec9 forward_dynamics(const Params& params, const Vec9& q, const Vec9& qd, const Vec6& F, const Vec3& M) {
  // MODEL.md "Forward dynamics": M(q) q̈ = Q − h. M is symmetric in exact arithmetic; averaging it with
  // its transpose removes the rounding asymmetry before LDLT reads one triangle.
  const Mat9 mass = mass_matrix(params, q);
  const Mat9 symmetric = 0.5 * (mass + mass.transpose());
  const Vec9 rhs = generalized_forces(params, q, Efforts{F, M}) - bias_forces(params, q, qd);
  return symmetric.ldlt().solve(rhs);
}

}  // namespace flightsim::ref
