// The 2-norm condition number of a square matrix, the scale of the tests' solve tolerances.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>

namespace flightsim::test_support {

/// sigma_max / sigma_min by JacobiSVD (infinite for a singular matrix).
inline double condition_number(const Eigen::MatrixXd& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const Eigen::VectorXd& s = svd.singularValues();
  return s(0) / s(s.size() - 1);
}

}  // namespace flightsim::test_support
