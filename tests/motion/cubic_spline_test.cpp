// Tests - not-a-knot cubic spline: exact on cubics, orders of convergence 4/3/2 on smooth data.
#include "runtime/motion/cubic_spline.h"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

namespace flightsim {
namespace {

// A cubic is reproduced exactly; only rounding remains: the moment solve is diagonally dominant
// (condition number < 3), values are O(10), so a few hundred ε is ample.
constexpr double kExactTolerance = 1e-11;
// Halving h must divide the error by 2^p (p = 4 value, 3 first, 2 second derivative). In the
// asymptotic regime the measured ratios are within a few % of 2^p; 0.8·2^p still fails at one order lower.
constexpr double kOrderSlack = 0.8;
constexpr int kEvaluations = 20000;

struct Errors {
  double value = 0, first = 0, second = 0;
};

// Max errors of the spline of sin(t + 0.3) on [0, 4] with n uniform knots.
Errors sine_errors(int n) {
  const double h = 4.0 / (n - 1);
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    x.push_back(i * h);
    y.push_back(std::sin(i * h + 0.3));
  }
  const CubicSpline spline(x, y);
  Errors e;
  for (int k = 0; k <= kEvaluations; ++k) {
    const double t = 4.0 * k / kEvaluations;
    const SplinePoint p = spline.evaluate(t);
    e.value = std::max(e.value, std::abs(p.value - std::sin(t + 0.3)));
    e.first = std::max(e.first, std::abs(p.first - std::cos(t + 0.3)));
    e.second = std::max(e.second, std::abs(p.second + std::sin(t + 0.3)));
  }
  return e;
}

void check_cubic(const std::vector<double>& x) {
  auto f = [](double t) { return 2.0 - 1.5 * t + 0.75 * t * t - 0.125 * t * t * t; };
  auto df = [](double t) { return -1.5 + 1.5 * t - 0.375 * t * t; };
  auto ddf = [](double t) { return 1.5 - 0.75 * t; };
  std::vector<double> y;
  for (const double t : x) y.push_back(f(t));
  const CubicSpline spline(x, y);
  for (double t = x.front(); t <= x.back(); t += 0.0731) {
    const SplinePoint p = spline.evaluate(t);
    INFO("knots " << x.size() << ", t = " << t << ": " << p.value << ", " << p.first << ", " << p.second);
    CHECK(std::abs(p.value - f(t)) <= kExactTolerance);
    CHECK(std::abs(p.first - df(t)) <= kExactTolerance);
    CHECK(std::abs(p.second - ddf(t)) <= kExactTolerance);
  }
}

}  // namespace

TEST_CASE("The not-a-knot spline reproduces a cubic exactly, with four or many uneven knots", "[simulation][spline]") {
  check_cubic({0.0, 0.7, 1.1, 3.0});
  check_cubic({-1.0, -0.2, 0.1, 0.5, 1.6, 1.7, 2.9, 3.3, 4.0, 6.0});
}

TEST_CASE("The spline converges with orders 4, 3 and 2 in value, slope and curvature", "[simulation][spline]") {
  for (const int n : {41, 81}) {
    const Errors coarse = sine_errors(n);
    const Errors fine = sine_errors(2 * n - 1);  // h halved
    INFO("n = " << n << ": value " << coarse.value << " -> " << fine.value << ", first " << coarse.first << " -> "
                << fine.first << ", second " << coarse.second << " -> " << fine.second);
    CHECK(coarse.value / fine.value >= kOrderSlack * 16.0);
    CHECK(coarse.first / fine.first >= kOrderSlack * 8.0);
    CHECK(coarse.second / fine.second >= kOrderSlack * 4.0);
  }
}

TEST_CASE("The spline passes through its knots", "[simulation][spline]") {
  const std::vector<double> x{0.0, 1.0, 2.5, 3.0, 4.5};
  const std::vector<double> y{1.0, -2.0, 0.5, 4.0, 3.0};
  const CubicSpline spline(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(spline.evaluate(x[i]).value == Approx(y[i]).margin(1e-14));
}

}  // namespace flightsim
