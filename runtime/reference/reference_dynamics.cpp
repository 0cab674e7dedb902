// Reference dynamics in virtual-power form (MODEL.md "General mechanisms"): inverse dynamics, energy,
// generalised forces, M(q), h(q, q̇) and forward dynamics, for any hinge points, ring axes and mass
// centres. With every mass centre on its joint this is MODEL.md's coupled Newton–Euler form.
#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {
namespace {

const MassProperties& platform_of(const Mechanism& mech) {
  if (!mech.platform) {
    throw params::InputError(
        "the dynamics need the platform's mass and inertia: the parameter file has no "
        "\"platform\" key (it describes kinematics only)");
  }
  return *mech.platform;
}

/// Body k's mass properties, k = 0 (platform) .. n.
const MassProperties& mass_of(const Mechanism& mech, std::size_t body) {
  return body == 0 ? platform_of(mech) : mech.rings[body - 1].body;
}

/// What body k asks of the bodies that carry it: the force f_k = m_k (r̈_k − g) at its mass centre and
/// the rate of angular momentum about that centre Ḣ_k = J_kw α_k + ω_k × (J_kw ω_k).
struct InertialLoad {
  Vec3 force, momentum_rate;
};

std::vector<InertialLoad> inertial_loads(const Mechanism& mech, const BodyMotion& m) {
  const Vec3 g(0.0, 0.0, -mech.gravity);
  std::vector<InertialLoad> loads;
  for (std::size_t k = 0; k < m.bodies.size(); ++k) {
    const BodyState& body = m.bodies[k];
    const MassProperties& mass = mass_of(mech, k);
    const Mat3 jw = body.rotation * mass.inertia * body.rotation.transpose();
    loads.push_back({mass.mass * (body.com_acceleration - g), jw * body.alpha + body.omega.cross(jw * body.omega)});
  }
  return loads;
}

/// The virtual-power sums Σ_k [f_k · ∂ṙ_k/∂v + Ḣ_k · ∂ω_k/∂v] for the platform's twist and the ring rates.
/// A twist (v_A, ω_P) moves every body rigidly about A (∂ṙ_k/∂ω_P = [·] × (r_k − p)), ring rate q̇_{6+k}
/// turns bodies k..n about the axis e_k through C; so the sums are resultants and moments of the loads.
struct GeneralizedLoads {
  Vec3 force;   ///< Σ f_k: pairs with v_A = (q̇1, q̇2, q̇3)
  Vec3 moment;  ///< Σ (r_k − p) × f_k + Ḣ_k about A: pairs with ω_P
  VecM ring;    ///< e_k · Σ_{j>=k} (r_j − c) × f_j + Ḣ_j: pairs with q̇_{6+k}
};

GeneralizedLoads generalized_loads(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd,
                                   Coupling coupling) {
  const BodyMotion m = body_motion(mech, q, qd, qdd);
  const std::vector<InertialLoad> loads = inertial_loads(mech, m);
  const Vec3 p = detail::platform_position(mech, q.head<6>());
  const int n = mech.ring_count();
  GeneralizedLoads out{Vec3::Zero(), Vec3::Zero(), VecM::Zero(n)};
  // Ring torques from the innermost ring outwards: motor k carries ring k and every ring inside it.
  Vec3 carried = Vec3::Zero();  // Σ_{j>=k} about C
  for (int k = n; k >= 1; --k) {
    const auto j = static_cast<std::size_t>(k);
    carried += (m.bodies[j].com - m.center).cross(loads[j].force) + loads[j].momentum_rate;
    out.ring[k - 1] = m.joint_axes[j - 1].dot(carried);
  }
  for (std::size_t k = 0; k < loads.size(); ++k) {
    out.force += loads[k].force;
    out.moment += (m.bodies[k].com - p).cross(loads[k].force);
    // PaperNeglected: the rings load the platform only as point masses at their mass centres.
    if (k == 0 || coupling == Coupling::Full) out.moment += loads[k].momentum_rate;
  }
  return out;
}

/// Q(q, q̇, q̈) in q coordinates: Q_{1..3} = Σ f_k, Q_{4..6} = Uᵀ (moment about A) as ω_P = U q̇_{4..6},
/// Q_{6+k} = the ring sums.
VecQ generalized_inertial_forces(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd) {
  const GeneralizedLoads loads = generalized_loads(mech, q, qd, qdd, Coupling::Full);
  VecQ forces(mech.coordinate_count());
  forces << loads.force, detail::angular_velocity_map(q.head<6>()).transpose() * loads.moment, loads.ring;
  return forces;
}

// Columns (s_i ; r_i × s_i): the wrench about A of a unit force along leg i (paper eq. 25's [S; R]).
Mat6 leg_wrench_matrix(const Mechanism& mech, const Vec6& pose) {
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  Mat6 wrenches;
  for (int i = 0; i < 6; ++i) {
    const Vec3 s = legs.leg[i].normalized();
    wrenches.col(i) << s, legs.lever[i].cross(s);
  }
  return wrenches;
}

}  // namespace

Efforts inverse_dynamics(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd, Coupling coupling) {
  const GeneralizedLoads loads = generalized_loads(mech, q, qd, qdd, coupling);
  // Q_{1..6} = J_Lᵀ F with J_L = (leg wrench matrix)ᵀ diag(I, U): in twist coordinates the leg forces
  // balance (Σ f_k ; moment about A) directly, which needs no inverse of U (singular at cos q5 = 0).
  Vec6 wrench;
  wrench << loads.force, loads.moment;
  Efforts efforts;
  // Column-pivoting QR: rank-revealing and backward stable, so near-singular poses degrade gracefully.
  efforts.F = leg_wrench_matrix(mech, q.head<6>()).colPivHouseholderQr().solve(wrench);
  efforts.M = loads.ring;
  return efforts;
}

double energy(const Mechanism& mech, const VecQ& q, const VecQ& qd) {
  const BodyMotion m = body_motion(mech, q, qd, VecQ::Zero(q.size()));
  double total = 0;
  for (std::size_t k = 0; k < m.bodies.size(); ++k) {
    const BodyState& body = m.bodies[k];
    const MassProperties& mass = mass_of(mech, k);
    const Vec3 spin = body.rotation.transpose() * body.omega;  // ω in the body frame: ωᵀ J_w ω = spinᵀ J spin
    total += 0.5 * mass.mass * body.com_velocity.squaredNorm() + 0.5 * spin.dot(mass.inertia * spin) +
             mass.mass * mech.gravity * body.com.z();
  }
  return total;
}

VecQ generalized_forces(const Mechanism& mech, const VecQ& q, const Efforts& efforts) {
  // MODEL.md "Forward dynamics": Q = (J_Lᵀ F ; M1..Mn), by virtual work with L̇ = J_L q̇_{1..6}.
  detail::require_size("q", q.size(), mech.coordinate_count());
  detail::require_size("M", efforts.M.size(), mech.ring_count());
  VecQ forces(mech.coordinate_count());
  forces << leg_jacobian(mech, q.head<6>()).transpose() * efforts.F, efforts.M;
  return forces;
}

// Q(q, q̇, q̈) = M(q) q̈ + h(q, q̇) is affine in q̈ (the loads are), so column j of M is Q at q̇ = 0,
// q̈ = e_j with gravity switched off (then h = 0 exactly: no velocity products and no weight), and h is
// Q at q̈ = 0 with gravity kept.
MatQ mass_matrix(const Mechanism& mech, const VecQ& q) {
  Mechanism weightless = mech;
  weightless.gravity = 0.0;
  const int size = mech.coordinate_count();
  MatQ mass(size, size);
  for (int j = 0; j < size; ++j) {
    mass.col(j) = generalized_inertial_forces(weightless, q, VecQ::Zero(size), VecQ::Unit(size, j));
  }
  return mass;
}

VecQ bias_forces(const Mechanism& mech, const VecQ& q, const VecQ& qd) {
  return generalized_inertial_forces(mech, q, qd, VecQ::Zero(mech.coordinate_count()));
}

VecQ forward_dynamics(const Mechanism& mech, const VecQ& q, const VecQ& qd, const Vec6& F, const VecM& M) {
  // MODEL.md "Forward dynamics": M(q) q̈ = Q − h. M is symmetric in exact arithmetic; averaging it with
  // its transpose removes the rounding asymmetry before LDLT reads one triangle.
  const MatQ mass = mass_matrix(mech, q);
  const MatQ symmetric = 0.5 * (mass + mass.transpose());
  const VecQ rhs = generalized_forces(mech, q, Efforts{F, M}) - bias_forces(mech, q, qd);
  return symmetric.ldlt().solve(rhs);
}

}  // namespace flightsim::ref
