// How close a state is to the mechanism's singularities, so that results there are flagged (CLI id/fd,
// the simulate report) instead of being presented as ordinary numbers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/engine/solver.h"

namespace flightsim {

/// Condition number (2-norm, SI units: columns in m/m and m/rad) above which a pose is reported as
/// near a leg singularity. Over the workspace box of the default machine the largest value is 4.3,
/// and past 1e3 a float32 solver (unit roundoff 6e-8, about ten roundings per result) can no longer
/// promise the 1e-4 relative accuracy of the firmware section: cond * 6e-8 * 10 > 1e-4 / 2.
inline constexpr double kNearSingularCondition = 1e3;

/// Above this the leg Jacobian is numerically singular: sigma_min <= 6 u sigma_max (the rank
/// threshold n u of a 6x6 in double). Leg forces are then noise and are not printed.
inline constexpr double kSingularCondition = 1.0 / (6.0 * 1.1102230246251565e-16);

/// |det W| (W: the three unit ring axes in B as columns, Solver::gimbal_determinant) below which a
/// state is reported as near the gimbal singularity (two ring axes aligned): the ring rates that
/// produce a cabin angular velocity then scale like 1 / |det W|, the same 1e3 amplification as
/// kNearSingularCondition. For the default axes det W = cos q8.
inline constexpr double kGimbalDeterminant = 1.0 / kNearSingularCondition;

/// sigma_max / sigma_min (infinite when sigma_min is 0 or an entry is not finite).
double condition_number(const params::Mat6& matrix);

/// condition_number of the leg Jacobian at `pose`.
double leg_jacobian_condition(const Solver& solver, const params::Vec6& pose);

/// What the checks below read of a state, computed once (one SVD of the leg Jacobian).
struct StateConditioning {
  double leg_condition = 1.0;       ///< leg_jacobian_condition at q1..q6
  double gimbal_determinant = 1.0;  ///< Solver::gimbal_determinant at q (1 with fewer than 3 rings)
};
/// q of length 6 + n.
StateConditioning conditioning_of(const Solver& solver, const params::VecQ& q);

/// Warnings for a valid but ill-conditioned state: near a leg singularity (condition number in
/// (kNearSingularCondition, kSingularCondition]) and near the gimbal singularity.
std::vector<std::string> singularity_warnings(const StateConditioning& state);

/// A failure message when the leg Jacobian is numerically singular, else nullopt.
std::optional<std::string> singular_leg_jacobian(const StateConditioning& state);

}  // namespace flightsim
