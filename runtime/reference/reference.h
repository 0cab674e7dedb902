// Hand-written numeric reference of MODEL.md (Eigen, double) for any mechanism of its "General
// mechanisms" family: kinematics, virtual-power dynamics, mass matrix, energy, gimbal determinant and
// forward kinematics. Written for clarity, not speed.
//
// It is the independent second opinion the generated solvers are tested against: every formula here
// is transcribed from MODEL.md by hand, rates and accelerations are derived by hand (product rule on
// the angular-velocity formulas), and nothing uses finite differences.
//
// Conventions (MODEL.md): q = (q1..q(6+n)) for a mechanism with n rings; pose = q1..q6;
// p = (q1, q2, h + q3); R_P = Rx(q4) Ry(q5) Rz(q6), R_k = R_{k−1} Rot(u_k, q_{6+k}); all vectors in B.
// Preconditions common to all functions: the mechanism comes from a valid parameter set, inputs are
// finite. A q, q̇, q̈ or M of the wrong length for the mechanism's ring count throws
// std::invalid_argument (a programming error). Functions that solve the 6×6 leg system additionally
// need a non-singular pose; the dynamics need the platform's masses (params::InputError naming
// "platform" when the file has none).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/reference/mechanism.h"

namespace flightsim::ref {

// The reference computes on the shared parameter and value types.
using params::Efforts;
using params::Mat6;
using params::Mat9;
using params::MatQ;
using params::Params;
using params::Vec6;
using params::Vec9;
using params::VecM;
using params::VecQ;

// --- Rotations ------------------------------------------------------------------------------------

/// Active rotations about the x, y, z axes by `angle` rad (MODEL.md "Generalised coordinates").
Mat3 rot_x(double angle);
Mat3 rot_y(double angle);
Mat3 rot_z(double angle);

/// Rot(u, θ) = I + sin θ [u]× + (1 − cos θ) [u]×² (Rodrigues) about the unit axis u.
Mat3 axis_rotation(const Vec3& axis, double angle);

/// R_P = Rx(q4) Ry(q5) Rz(q6): platform frame to B.
Mat3 platform_rotation(const Vec6& pose);

// --- Kinematics (MODEL.md "Kinematics"; pose-only, any 3-D hinge points) ---------------------------

/// L_i = |p + R_P a_i − b_i| (m).
Vec6 leg_lengths(const Mechanism& mech, const Vec6& pose);

/// ∂L_i/∂q_j (row i, column j = 1..6): m/m for q1..q3, m/rad for q4..q6. Analytic.
Mat6 leg_jacobian(const Mechanism& mech, const Vec6& pose);

/// L̇ (m/s) for pose rates q̇1..q̇6 (m/s, rad/s).
Vec6 leg_rates(const Mechanism& mech, const Vec6& pose, const Vec6& pose_rate);

/// L̈ (m/s²) for pose accelerations q̈1..q̈6 (m/s², rad/s²).
Vec6 leg_accelerations(const Mechanism& mech, const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc);

/// Motion of one body, everything in B.
struct BodyState {
  Mat3 rotation;                             ///< body frame to B
  Vec3 omega, alpha;                         ///< angular velocity (rad/s) and acceleration (rad/s²)
  Vec3 com, com_velocity, com_acceleration;  ///< mass centre r_k (m), ṙ_k, r̈_k
};

/// Every body's motion: body 0 is the platform (alpha = ε_P), body k = 1..n ring k.
struct BodyMotion {
  std::vector<BodyState> bodies;
  std::vector<Vec3> joint_axes;  ///< e_k = R_{k−1} u_k, k = 1..n (index k−1): ring k's axis in B
  Vec3 center, center_velocity, center_acceleration;  ///< c = p + R_P d (m), ċ, c̈
};

/// MODEL.md "General mechanisms": rotations, ω, α and the mass centres' motion for the state
/// (q, q̇, q̈) of length 6 + n. A kinematics-only mechanism puts the platform's mass centre at A.
BodyMotion body_motion(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd);

/// det W, W = [R_P u_1, R_1 u_2, R_2 u_3] (unit world axes as columns), for 3 rings: zero at the gimbal
/// singularity, cos q8 for the default axes. With fewer rings the ring rates can always be produced
/// (MODEL.md: no gimbal singularity), and the function returns 1, the value of an orthogonal gimbal.
double gimbal_determinant(const Mechanism& mech, const VecQ& q);

// --- Dynamics (MODEL.md "Inverse dynamics", "Forward dynamics") -------------------------------------

/// Full: MODEL.md's coupled model. PaperNeglected: the paper's simplification (eq. 24/25): the rings act on
/// the platform only as point masses at their mass centres (their m_k·(r̈_k − g) kept), their angular-
/// momentum rates Ḣ_1..Ḣ_n dropped from the leg-force moment equation; ring torques still MODEL.md's.
enum class Coupling { Full, PaperNeglected };

/// Efforts (F, M of length n) that produce q̈ at (q, q̇). Precondition: the leg wrench matrix at q is
/// non-singular. With off-centre masses M includes the gravity moments about the ring axes.
Efforts inverse_dynamics(const Mechanism& mech, const VecQ& q, const VecQ& qd, const VecQ& qdd,
                         Coupling coupling = Coupling::Full);

/// MODEL.md power-balance energy E = Σ_k ½ m_k|ṙ_k|² + ½ ω_kᵀ J_kw ω_k + m_k g0 z(r_k) (J), bodies
/// k = 0..n; potential is zero at z = 0 of B.
double energy(const Mechanism& mech, const VecQ& q, const VecQ& qd);

/// Q = (J_Lᵀ F ; M1..Mn): generalised forces of the efforts (N for q1..q3, N·m for q4..q(6+n)).
VecQ generalized_forces(const Mechanism& mech, const VecQ& q, const Efforts& efforts);

/// M(q) of M(q) q̈ + h(q, q̇) = Q (kg, kg·m, kg·m² blocks), (6+n)×(6+n). Symmetric positive definite.
MatQ mass_matrix(const Mechanism& mech, const VecQ& q);

/// h(q, q̇): velocity-product and gravity terms, so that Q = M q̈ + h.
VecQ bias_forces(const Mechanism& mech, const VecQ& q, const VecQ& qd);

/// q̈ solving M(q) q̈ = Q(F, M) − h(q, q̇) (LDLT). Preconditions as inverse_dynamics.
VecQ forward_dynamics(const Mechanism& mech, const VecQ& q, const VecQ& qd, const Vec6& F, const VecM& M);

// --- Assembly mode (README "Forward kinematics: the machine's assembly mode") -----------------------

/// Rows (s_iᵀ, (r_i × s_i)ᵀ): the Plücker coordinates of the six leg lines (unit vector, moment about
/// the platform centre), so ∂L/∂q = leg_line_matrix · diag(I, U(q4, q5)). Unlike det ∂L/∂q, whose sign
/// also flips with cos q5 (the angle parameterization), its determinant depends on the physical pose
/// only and vanishes exactly at the mechanism's parallel singularities.
Mat6 leg_line_matrix(const Mechanism& mech, const Vec6& pose);

/// The three tests that put a pose in the machine's own assembly mode, each a dimensionless margin:
/// 1 at home, positive inside the mode, zero on its border.
struct AssemblyModeMargins {
  double leg_lines = 0;       ///< det leg_line_matrix(pose) / det leg_line_matrix(home): no singularity crossed
  double base_clearance = 0;  ///< min_i l_i,z / l_i,z(home): every platform hinge above its base hinge
  double facing = 0;          ///< (R_P e_z)·e_z: the platform's top still faces up
  /// The smallest of the three: positive exactly when the pose is in the machine's mode.
  double min() const;
};

AssemblyModeMargins assembly_mode_margins(const Mechanism& mech, const Vec6& pose);

/// What the margins that are not positive mean, joined by "; " (empty inside the mode), e.g.
/// "a platform hinge below the base plane (clearance margin -0.99)".
std::string assembly_mode_violations(const AssemblyModeMargins& margins);

/// The same R_P with q4, q6 in (−π, π] and q5 in [−π/2, π/2] (the pose's other angle triple
/// (q4 + π, π − q5, q6 + π) is used when |q5| > π/2); q1..q3 unchanged.
Vec6 canonical_pose(const Vec6& pose);

// --- Forward kinematics ---------------------------------------------------------------------------

/// Outcome of forward_kinematics (a result value: non-convergence is not an error).
struct FkResult {
  Vec6 pose;               ///< last iterate (the solution when converged)
  int iterations = 0;      ///< Newton steps taken
  double residual = 0;     ///< max_i |L_i(pose) − legs_i| (m)
  bool converged = false;  ///< residual <= tolerance
  bool singular = false;   ///< stopped because ∂L/∂q was numerically singular (kFkSingularRatio)
};

/// ∂L/∂q counts as numerically singular when σ_min <= kFkSingularRatio · σ_max: the usual numerical
/// rank test (matrix size × machine epsilon), below which a Newton step is noise.
inline constexpr double kFkSingularRatio = 6 * 2.220446049250313e-16;

/// Newton–Raphson on L(q) − legs with the analytic Jacobian, from `guess`; residual = max |L_i(pose) − legs_i| (m).
/// Stops when converged, when the Jacobian is singular, when the residual is not finite, or after
/// max_iterations steps.
FkResult forward_kinematics(const Mechanism& mech, const Vec6& legs, const Vec6& guess, int max_iterations = 50,
                            double tolerance = 1e-12);

}  // namespace flightsim::ref
