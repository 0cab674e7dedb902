// Reference forward kinematics: Newton–Raphson on L(q) − L_measured with the analytic ∂L/∂q
// (MODEL.md "Kinematics", forward kinematics).
#include <Eigen/SVD>
#include <cmath>

#include "runtime/reference/reference.h"

namespace flightsim::ref {
namespace {

bool numerically_singular(const Mat6& jacobian) {
  const Eigen::JacobiSVD<Mat6> svd(jacobian);
  const auto& sigma = svd.singularValues();
  return !(sigma[5] > kFkSingularRatio * sigma[0]);
}

}  // namespace

FkResult forward_kinematics(const Params& params, const Vec6& legs, const Vec6& guess, int max_iterations,
                            double tolerance) {
  FkResult result;
  result.pose = guess;
  for (;;) {
    const Vec6 error = leg_lengths(params, result.pose) - legs;
    result.residual = error.cwiseAbs().maxCoeff();
    result.converged = result.residual <= tolerance;
    if (result.converged || !std::isfinite(result.residual) || result.iterations >= max_iterations) break;
    const Mat6 jacobian = leg_jacobian(params, result.pose);
    if (numerically_singular(jacobian)) {
      result.singular = true;
      break;
    }
    result.pose -= jacobian.colPivHouseholderQr().solve(error);
    ++result.iterations;
  }
  return result;
}

}  // namespace flightsim::ref
