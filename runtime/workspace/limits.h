// The limits of a parameter file as numeric checks of a pose (MODEL.md "Workspace"): leg stroke, joint
// angles at both hinges, clearance between leg axes, homogeneous condition number. Each limit is a
// normalised margin, >= 0 inside and 0 on the boundary; the generated workspace_margin computes the same
// margins with the same formulas and indices.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/reference/mechanism.h"

namespace flightsim::workspace {

/// Limit indices: 0..5 leg i stroke, 6..11 base joint i, 12..17 platform joint i, 18..32 the leg pairs
/// (0,1), (0,2), ..., (4,5) in lexicographic order, 33 the condition number.
inline constexpr int kLegLimit = 0;
inline constexpr int kBaseJointLimit = 6;
inline constexpr int kPlatformJointLimit = 12;
inline constexpr int kClearanceLimit = 18;
inline constexpr int kConditionLimit = 33;
inline constexpr int kLimitCount = 34;

/// The leg pair (i, j), i < j (0-based), of clearance limit kClearanceLimit + k, k = 0..14.
std::array<int, 2> leg_pair(int k);

/// Hinge points closer than this (m) are one shared point: legs meeting there have no clearance limit.
inline constexpr double kCoincidentHinges = 1e-9;

/// The smallest margin of a pose and the limit it belongs to.
struct LimitMargin {
  double margin;
  int index;
};

/// The limits of one parameter set, prepared once (mechanism, stated limits, which leg pairs share a
/// hinge) and then evaluated for any number of poses; the pose is (q1..q6) of MODEL.md.
///
/// Geometry comes from the leg vectors l_i = p + R_P a_i − b_i computed directly (one rotation, six
/// matrix-vector products): every limit needs the directions, not only the lengths the generated
/// leg_lengths returns, so the generated engine would add a call without saving work. The condition
/// number is one JacobiSVD of the scaled twist Jacobian (homogeneous_condition).
class Limits {
 public:
  /// Throws params::InputError when `params` states no limits (the leg stroke is required).
  explicit Limits(const params::Params& params);

  /// The smallest margin over the stated limits (ties: the lowest index). A pose that makes a stated
  /// margin NaN (non-finite input) returns that NaN, which no `margin >= 0` test accepts.
  LimitMargin smallest(const params::Vec6& pose) const;

  /// All kLimitCount margins at `pose`; NaN for limits the file does not state and for leg pairs that
  /// share a hinge point.
  std::vector<double> margins(const params::Vec6& pose) const;

  /// homogeneous_condition at `pose`, on the mechanism prepared once (for scans of many poses).
  double condition(const params::Vec6& pose) const;

  /// The limits of the file (the stroke and the optional ones as stated).
  const params::LegLimits& stated() const { return limits_; }

  /// Whether limit `index` takes part in smallest() (stated, and for a pair: no shared hinge).
  bool active(int index) const;

  /// The limit's name: "leg 3 at leg_max" / "leg 3 at leg_min" (the nearer end of the stroke at
  /// `pose`, legs 1-based), "base joint 2 angle", "platform joint 2 angle", "legs 1 and 4 clearance",
  /// "condition number".
  std::string describe(const LimitMargin& limit, const params::Vec6& pose) const;

  /// The same name without a pose, which alone tells which end of a stroke is near: a leg limit
  /// reads "leg 3 stroke", every other limit as above.
  std::string describe(const LimitMargin& limit) const;

 private:
  ref::Mechanism mechanism_;
  params::LegLimits limits_;
  std::array<params::Vec3, 6> base_axes_;      ///< n_b,i in B, unit
  std::array<params::Vec3, 6> platform_axes_;  ///< n_p,i in the platform frame, unit
  std::array<bool, kLimitCount> active_{};
  double characteristic_length_ = 0;  ///< ℓ = mean |a_i|
};

/// MODEL.md's homogeneous condition number κ at `pose`: σ_max / σ_min of the twist Jacobian with rows
/// (s_iᵀ, (R_P a_i × s_i)ᵀ / ℓ). Infinite where the matrix is singular to working precision
/// (σ_min <= 6 u σ_max, the rank threshold of a 6×6 in double, kSingularCondition): beyond it the
/// computed σ_min is rounding noise, so the exact singularities (e.g. q6 = π/2 of the default machine)
/// read as ∞ rather than as an arbitrary 1e16.
double homogeneous_condition(const params::Params& params, const params::Vec6& pose);

/// `kappa` (σ_max / σ_min however computed), or ∞ past kSingularCondition: homogeneous_condition's rule,
/// shared by the scans that compute 1 / κ with the generated inverse_condition.
double condition_or_singular(double kappa);

}  // namespace flightsim::workspace
