// Motion - not-a-knot cubic spline: moment (s'') equations solved by the Thomas algorithm.
#include "runtime/motion/cubic_spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flightsim {
namespace {

void check_knots(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 4)
    throw std::invalid_argument("bug: CubicSpline needs x and y of equal size >= 4");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("bug: CubicSpline given a non-finite value");
    if (i > 0 && !(x[i] > x[i - 1])) throw std::invalid_argument("bug: CubicSpline knots not strictly increasing");
  }
}

// Moments M_i = s''(x_i). Interior rows: h_{i-1} M_{i-1} + 2(h_{i-1}+h_i) M_i + h_i M_{i+1}
// = 6(δ_i − δ_{i-1}), δ_i = (y_{i+1} − y_i)/h_i. Not-a-knot (s''' continuous at x_1 and x_{n-2})
// eliminates M_0 = ((h_0+h_1) M_1 − h_0 M_2)/h_1 and the mirror image for M_{n-1}; the reduced system
// stays strictly diagonally dominant, so elimination without pivoting is stable.
std::vector<double> solve_moments(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  const std::size_t m = n - 2;  // unknowns M_1..M_{n-2}
  std::vector<double> h(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    slope[i] = (y[i + 1] - y[i]) / h[i];
  }
  std::vector<double> sub(m), diag(m), sup(m), rhs(m);
  for (std::size_t r = 0; r < m; ++r) {
    const std::size_t i = r + 1;
    sub[r] = h[i - 1];
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    sup[r] = h[i];
    rhs[r] = 6.0 * (slope[i] - slope[i - 1]);
  }
  const double h0 = h[0], h1 = h[1];
  diag[0] += h0 * (h0 + h1) / h1;
  sup[0] -= h0 * h0 / h1;
  const double a = h[n - 3], b = h[n - 2];
  diag[m - 1] += b * (a + b) / a;
  sub[m - 1] -= b * b / a;

  for (std::size_t r = 1; r < m; ++r) {  // forward elimination
    const double f = sub[r] / diag[r - 1];
    diag[r] -= f * sup[r - 1];
    rhs[r] -= f * rhs[r - 1];
  }
  std::vector<double> moments(n);
  moments[m] = rhs[m - 1] / diag[m - 1];
  for (std::size_t r = m - 1; r-- > 0;)  // back substitution, M_{r+1}
    moments[r + 1] = (rhs[r] - sup[r] * moments[r + 2]) / diag[r];
  moments[0] = ((h0 + h1) * moments[1] - h0 * moments[2]) / h1;
  moments[n - 1] = ((a + b) * moments[n - 2] - b * moments[n - 3]) / a;
  return moments;
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  check_knots(x_, y_);
  moments_ = solve_moments(x_, y_);
}

SplinePoint CubicSpline::evaluate(double x) const {
  const auto upper = std::upper_bound(x_.begin(), x_.end(), x);
  const auto last_interval = static_cast<std::ptrdiff_t>(x_.size()) - 2;
  const auto i = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(upper - x_.begin() - 1, 0, last_interval));
  const double h = x_[i + 1] - x_[i];
  const double left = x_[i + 1] - x;  // distance to the right knot
  const double right = x - x_[i];     // distance from the left knot
  const double m0 = moments_[i], m1 = moments_[i + 1];
  // s = M_i left³/6h + M_{i+1} right³/6h + (y_i − M_i h²/6) left/h + (y_{i+1} − M_{i+1} h²/6) right/h
  SplinePoint p;
  p.value = (m0 * left * left * left + m1 * right * right * right) / (6.0 * h) + (y_[i] - m0 * h * h / 6.0) * left / h +
            (y_[i + 1] - m1 * h * h / 6.0) * right / h;
  p.first = (m1 * right * right - m0 * left * left) / (2.0 * h) + (y_[i + 1] - y_[i]) / h - (m1 - m0) * h / 6.0;
  p.second = (m0 * left + m1 * right) / h;
  return p;
}

}  // namespace flightsim
