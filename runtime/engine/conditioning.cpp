// Singular-value conditioning of the leg Jacobian and the gimbal determinant.
#include "runtime/engine/conditioning.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>
#include <fmt/format.h>

namespace flightsim {

double condition_number(const params::Mat6& matrix) {
  if (!matrix.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::JacobiSVD<params::Mat6> svd(matrix);
  const auto& sigma = svd.singularValues();  // descending
  const double smallest = sigma(sigma.size() - 1);
  return smallest > 0.0 ? sigma(0) / smallest : std::numeric_limits<double>::infinity();
}

double leg_jacobian_condition(const Solver& solver, const params::Vec6& pose) {
  return condition_number(solver.leg_jacobian(pose));
}

StateConditioning conditioning_of(const Solver& solver, const params::VecQ& q) {
  return {leg_jacobian_condition(solver, q.head<6>()), solver.gimbal_determinant(q)};
}

std::optional<std::string> singular_leg_jacobian(const StateConditioning& state) {
  const double condition = state.leg_condition;
  if (condition <= kSingularCondition) return std::nullopt;
  return fmt::format(
      "singular leg Jacobian (condition number {:.3g} > {:.3g}): the pose is a singularity "
      "of the platform, where leg forces are not determined",
      condition, kSingularCondition);
}

std::vector<std::string> singularity_warnings(const StateConditioning& state) {
  std::vector<std::string> warnings;
  const double condition = state.leg_condition;
  if (condition > kNearSingularCondition) {
    warnings.push_back(
        fmt::format("near a leg singularity: leg Jacobian condition number {:.3g} > {:.3g}; "
                    "leg forces are amplified and sensitive to errors in the pose",
                    condition, kNearSingularCondition));
  }
  const double determinant = std::abs(state.gimbal_determinant);
  if (determinant < kGimbalDeterminant) {
    warnings.push_back(
        fmt::format("near the gimbal singularity: |det W| = {:.3g} < {:.3g} (W: the three ring axes); "
                    "two ring axes nearly align",
                    determinant, kGimbalDeterminant));
  }
  return warnings;
}

}  // namespace flightsim
