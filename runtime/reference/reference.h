// Hand-written numeric reference of MODEL.md (Eigen, double): kinematics, Newton–Euler dynamics,
// mass matrix, energy and forward kinematics. Written for clarity, not speed.
//
// It is the independent second opinion the generated solvers are tested against: every formula here
// is transcribed from MODEL.md by hand, rates and accelerations are derived by hand (product rule on
// the angular-velocity formulas), and nothing uses finite differences.
//
// Conventions (MODEL.md): q = (q1..q9); pose = q1..q6; p = (q1, q2, h + q3);
// R_P = Rx(q4) Ry(q5) Rz(q6), R_1 = R_P Rx(q7), R_2 = R_1 Ry(q8), R_3 = R_2 Rz(q9); all vectors in B.
// Preconditions common to all functions: params valid (as returned by parse_params/default_params),
// inputs finite. Functions that solve the 6×6 leg system additionally need a non-singular pose.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "params/params.h"
#include "params/value_types.h"

namespace flightsim::ref {

// The reference computes on the shared parameter and value types.
using params::InertiaEntries;
using params::Params;
using params::Efforts;
using params::Mat3;
using params::Mat6;
using params::Mat9;
using params::Vec3;
using params::Vec6;
using params::Vec9;

// --- Geometry and rotations ------------------------------------------------------------------------

/// Hinge points: a_i in the platform frame (z = 0), b_i in B (z = 0), m; index i−1 for leg i.
struct HingePoints {
  std::array<Vec3, 6> platform;
  std::array<Vec3, 6> base;
};

/// MODEL.md "Geometry" (paper eqs. 1–2 corrected).
HingePoints hinge_points(const Params& params);

/// Active rotations about the x, y, z axes by `angle` rad (MODEL.md "Generalised coordinates").
Mat3 rot_x(double angle);
Mat3 rot_y(double angle);
Mat3 rot_z(double angle);

/// R_P = Rx(q4) Ry(q5) Rz(q6): platform frame to B.
Mat3 platform_rotation(const Vec6& pose);

/// The 3×3 tensor [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] (kg·m²) of URDF-style entries.
Mat3 inertia_tensor(const InertiaEntries& entries);

// --- Kinematics (MODEL.md "Kinematics") -----------------------------------------------------------

/// L_i = |p + R_P a_i − b_i| (m).
Vec6 leg_lengths(const Params& params, const Vec6& pose);

/// ∂L_i/∂q_j (row i, column j = 1..6): m/m for q1..q3, m/rad for q4..q6. Analytic.
Mat6 leg_jacobian(const Params& params, const Vec6& pose);

/// L̇ (m/s) for pose rates q̇1..q̇6 (m/s, rad/s).
Vec6 leg_rates(const Params& params, const Vec6& pose, const Vec6& pose_rate);

/// L̈ (m/s²) for pose accelerations q̈1..q̈6 (m/s², rad/s²).
Vec6 leg_accelerations(const Params& params, const Vec6& pose, const Vec6& pose_rate, const Vec6& pose_acc);

/// Rotations, angular velocities/accelerations and the turntable centre's motion, everything in B.
struct BodyMotion {
  std::array<Mat3, 4> rotation;               ///< R_P, R_1, R_2, R_3
  Vec3 omega_platform, epsilon_platform;      ///< ω_P (rad/s), ε_P (rad/s²)
  std::array<Vec3, 3> omega_ring, alpha_ring; ///< ω_k, α_k (k = outer, middle, inner)
  Vec3 center, center_velocity, center_acceleration;  ///< c = p + R_P d (m), ċ, c̈
};

/// MODEL.md "Kinematics": ω and their exact time derivatives for the state (q, q̇, q̈).
BodyMotion body_motion(const Params& params, const Vec9& q, const Vec9& qd, const Vec9& qdd);

// --- Dynamics (MODEL.md "Inverse dynamics", "Forward dynamics") -------------------------------------

/// Full: MODEL.md's coupled model. PaperNeglected: the paper's simplification (eq. 24/25): rings act on the
/// platform only as point masses at C (their m·(c̈−g) kept), their angular-momentum rates Ḣ_1..Ḣ_3 dropped
/// from the leg-force moment equation; ring torques still MODEL.md's.
enum class Coupling { Full, PaperNeglected };

/// Efforts that produce q̈ at (q, q̇). Precondition: the leg wrench matrix at q is non-singular.
Efforts inverse_dynamics(const Params& params, const Vec9& q, const Vec9& qd, const Vec9& qdd,
                         Coupling coupling = Coupling::Full);

/// MODEL.md power-balance energy E = kinetic + potential (J); potential is zero at z = 0 of B.
double energy(const Params& params, const Vec9& q, const Vec9& qd);

/// Q = (J_Lᵀ F ; M1, M2, M3): generalised forces of the efforts (N for q1..q3, N·m for q4..q9).
Vec9 generalized_forces(const Params& params, const Vec9& q, const Efforts& efforts);

/// M(q) of M(q) q̈ + h(q, q̇) = Q (kg, kg·m, kg·m² blocks). Symmetric positive definite.
Mat9 mass_matrix(const Params& params, const Vec9& q);

/// h(q, q̇): velocity-product and gravity terms, so that Q = M q̈ + h.
Vec9 bias_forces(const Params& params, const Vec9& q, const Vec9& qd);

/// q̈ solving M(q) q̈ = Q(F, M) − h(q, q̇) (LDLT). Preconditions as inverse_dynamics.
Vec9 forward_dynamics(const Params& params, const Vec9& q, const Vec9& qd, const Vec6& F, const Vec3& M);

// --- Assembly mode (README "Forward kinematics: the machine's assembly mode") -----------------------

/// Rows (s_iᵀ, (r_i × s_i)ᵀ): the Plücker coordinates of the six leg lines (unit vector, moment about
/// the platform centre), so ∂L/∂q = leg_line_matrix · diag(I, U(q4, q5)). Unlike det ∂L/∂q, whose sign
/// also flips with cos q5 (the angle parameterization), its determinant depends on the physical pose
/// only and vanishes exactly at the mechanism's parallel singularities.
Mat6 leg_line_matrix(const Params& params, const Vec6& pose);

/// The three tests that put a pose in the machine's own assembly mode, each a dimensionless margin:
/// 1 at home, positive inside the mode, zero on its border.
struct AssemblyModeMargins {
  double leg_lines = 0;       ///< det leg_line_matrix(pose) / det leg_line_matrix(home): no singularity crossed
  double base_clearance = 0;  ///< min_i l_i,z / l_i,z(home): every platform hinge above its base hinge
  double facing = 0;          ///< (R_P e_z)·e_z: the platform's top still faces up
  /// The smallest of the three: positive exactly when the pose is in the machine's mode.
  double min() const;
};

AssemblyModeMargins assembly_mode_margins(const Params& params, const Vec6& pose);

/// What the margins that are not positive mean, joined by "; " (empty inside the mode), e.g.
/// "a platform hinge below the base plane (clearance margin -0.99)".
std::string assembly_mode_violations(const AssemblyModeMargins& margins);

/// The same R_P with q4, q6 in (−π, π] and q5 in [−π/2, π/2] (the pose's other angle triple
/// (q4 + π, π − q5, q6 + π) is used when |q5| > π/2); q1..q3 unchanged.
Vec6 canonical_pose(const Vec6& pose);

// --- Forward kinematics ---------------------------------------------------------------------------

/// Outcome of forward_kinematics (a result value: non-convergence is not an error).
struct FkResult {
  Vec6 pose;                ///< last iterate (the solution when converged)
  int iterations = 0;       ///< Newton steps taken
  double residual = 0;      ///< max_i |L_i(pose) − legs_i| (m)
  bool converged = false;   ///< residual <= tolerance
  bool singular = false;    ///< stopped because ∂L/∂q was numerically singular (kFkSingularRatio)
};

/// ∂L/∂q counts as numerically singular when σ_min <= kFkSingularRatio · σ_max: the usual numerical
/// rank test (matrix size × machine epsilon), below which a Newton step is noise.
inline constexpr double kFkSingularRatio = 6 * 2.220446049250313e-16;

/// Newton–Raphson on L(q) − legs with the analytic Jacobian, from `guess`; residual = max |L_i(pose) − legs_i| (m).
/// Stops when converged, when the Jacobian is singular, when the residual is not finite, or after
/// max_iterations steps.
FkResult forward_kinematics(const Params& params, const Vec6& legs, const Vec6& guess,
                            int max_iterations = 50, double tolerance = 1e-12);

}  // namespace flightsim::ref
