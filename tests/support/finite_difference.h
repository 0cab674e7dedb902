// Central-difference derivatives along one parameter, with the truncation/rounding error model that
// the tests use to choose their steps and tolerances.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

namespace flightsim::test_support {

inline constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

namespace detail {
// Scalars stay scalars; Eigen expressions are evaluated so that no reference to a temporary escapes.
template <typename Value>
auto evaluated(const Value& value) {
  if constexpr (std::is_arithmetic_v<Value>) {
    return value;
  } else {
    return value.eval();
  }
}
}  // namespace detail

/// f'(x) ≈ (f(x + h) − f(x − h)) / 2h. Error: h²/6·|f'''| (truncation) + ~eps·|f|/h (rounding).
/// `f` maps a double to a double or to an Eigen vector/matrix.
template <typename Function>
auto central_first(const Function& f, double x, double h) {
  return detail::evaluated((f(x + h) - f(x - h)) / (2 * h));
}

/// f''(x) ≈ (f(x + h) − 2 f(x) + f(x − h)) / h². Error: h²/12·|f''''| + ~4·eps·|f|/h².
template <typename Function>
auto central_second(const Function& f, double x, double h) {
  return detail::evaluated((f(x + h) - 2 * f(x) + f(x - h)) / (h * h));
}

/// Step of central_first that balances truncation against rounding, (3·eps·|f| / |f'''|)^(1/3), for
/// bounds |f| <= value_scale and |f'''| <= third_derivative_bound.
inline double balanced_first_step(double value_scale, double third_derivative_bound) {
  return std::cbrt(3 * kEpsilon * value_scale / third_derivative_bound);
}

/// Error bound of central_first with step h under the same bounds.
inline double first_difference_error(double value_scale, double third_derivative_bound, double h) {
  return h * h / 6 * third_derivative_bound + kEpsilon * value_scale / h;
}

/// Step of central_second that balances truncation against rounding, (48·eps·|f| / |f''''|)^(1/4).
inline double balanced_second_step(double value_scale, double fourth_derivative_bound) {
  return std::sqrt(std::sqrt(48 * kEpsilon * value_scale / fourth_derivative_bound));
}

/// Error bound of central_second with step h.
inline double second_difference_error(double value_scale, double fourth_derivative_bound, double h) {
  return h * h / 12 * fourth_derivative_bound + 4 * kEpsilon * value_scale / (h * h);
}

}  // namespace flightsim::test_support
