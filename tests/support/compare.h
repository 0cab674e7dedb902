// Relative error of a computed vector or matrix against a reference one, and the worst case over a sweep
// (printed by the cross-check tests so that the measured maxima are visible in the test log).
#pragma once

#include <cmath>
#include <iostream>
#include <string>
#include <utility>

#include <Eigen/Core>

namespace flightsim::test_support {

/// max_ij |actual − expected| / max_ij |expected|: the error relative to the largest magnitude of the
/// output, so that entries which happen to be near zero are not held to a relative bound they cannot
/// meet. Falls back to the absolute error when `expected` is exactly zero. Both sides are compared in
/// double precision.
template <typename Actual, typename Expected>
double relative_error(const Eigen::MatrixBase<Actual>& actual, const Eigen::MatrixBase<Expected>& expected) {
  const auto a = actual.template cast<double>().eval();
  const auto e = expected.template cast<double>().eval();
  const double scale = e.cwiseAbs().maxCoeff();
  const double error = (a - e).cwiseAbs().maxCoeff();
  return scale > 0 ? error / scale : error;
}

/// |actual − expected| / |expected| for scalars (absolute when expected is zero).
inline double relative_error(double actual, double expected) {
  const double scale = std::abs(expected);
  return scale > 0 ? std::abs(actual - expected) / scale : std::abs(actual - expected);
}

/// Largest value seen over a sweep; `report` prints it as one "[crosscheck] what: value" line.
class WorstCase {
 public:
  explicit WorstCase(std::string what) : what_(std::move(what)) {}
  /// NaN sticks, so a non-finite result cannot hide behind a finite maximum.
  void update(double value) {
    if (!(value <= worst_)) worst_ = value;
  }
  double value() const { return worst_; }
  void report() const { std::cout << "[crosscheck] " << what_ << ": " << worst_ << "\n"; }

 private:
  std::string what_;
  double worst_ = 0.0;
};

/// Prints one "[crosscheck] what: value" line (a measured quantity that is not a worst case).
inline void report(const std::string& what, double value) {
  std::cout << "[crosscheck] " << what << ": " << value << "\n";
}

}  // namespace flightsim::test_support
