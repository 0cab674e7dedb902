// Motion - not-a-knot cubic spline interpolation with first and second derivatives.
//
// Used to turn a user's sampled trajectory into q, q̇, q̈ at arbitrary times. Not-a-knot (third
// derivative continuous at the second and second-to-last knots) instead of natural: a natural spline
// forces s'' = 0 at both ends, which would report zero acceleration at the start and end of any
// motion and so corrupt the inverse dynamics there. Not-a-knot imposes no boundary value; for smooth
// data it has the full orders of accuracy everywhere: O(h⁴) in value, O(h³) in s', O(h²) in s''.
// It reproduces any cubic polynomial exactly (with four knots it is that cubic).
#pragma once

#include <cstddef>
#include <vector>

namespace flightsim {

/// Value and derivatives of an interpolant at one abscissa.
struct SplinePoint {
  double value = 0.0;
  double first = 0.0;   ///< d/dx
  double second = 0.0;  ///< d²/dx²
};

/// C² piecewise cubic through (x_i, y_i) with not-a-knot end conditions. Immutable after construction.
class CubicSpline {
 public:
  /// Preconditions: x.size() == y.size() >= 4, x strictly increasing, all values finite (the caller
  /// validates user data; a violation here is a bug and throws std::invalid_argument).
  /// Cost: O(n) time and memory (one diagonally dominant tridiagonal solve).
  CubicSpline(std::vector<double> x, std::vector<double> y);

  /// The spline at x. For x outside [x_0, x_{n-1}] the end cubic is extended (callers clamp first).
  SplinePoint evaluate(double x) const;

  /// First and last knot.
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> moments_;  ///< s''(x_i)
};

}  // namespace flightsim
