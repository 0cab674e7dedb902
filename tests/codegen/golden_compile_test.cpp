// The approved golden headers are real C++: they compile with the project's warnings and compute what
// their specs in emit_golden_test.cpp say.
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "codegen/golden/fixed_scalar_with_struct.h"
#include "codegen/golden/templated_functions.h"

namespace {

namespace golden = flightsim::golden::templated;

// Single operations on O(1) values: a few roundings.
constexpr double kTolerance = 1e-12;
constexpr float kFloatTolerance = 1e-6f;

/// Reports what was computed, the result and the expectation.
void check_close(const std::string& what, double actual, double expected, double tolerance) {
  INFO(what << ": golden header gives " << actual << ", spec says " << expected);
  CHECK(std::abs(actual - expected) <= tolerance);
}

}  // namespace

TEST_CASE("The golden rotate_2d and mixed_ops compute their specs", "[golden]") {
  const Eigen::Matrix<double, 1, 1> quarter_turn(std::numbers::pi / 2);
  const Eigen::Vector2d rotated = golden::rotate_2d(quarter_turn, Eigen::Vector2d(1.0, 2.0));
  check_close("rotate (1, 2) by pi/2, x", rotated[0], -2.0, kTolerance);
  check_close("rotate (1, 2) by pi/2, y", rotated[1], 1.0, kTolerance);
  const double u = -0.75, v = 1.5, w = 0.5;
  const double expected =
      std::copysign(u, v) / (w * w + 0.1) - 2.5 / (u * u * u) + std::sqrt(v * v + 1.0) - std::pow(w, 5);
  check_close("mixed_ops(-0.75, 1.5, 0.5)", golden::mixed_ops(Eigen::Vector3d(u, v, w))[0], expected, kTolerance);
}

TEST_CASE("The golden sum_of_turns takes sin and cos of each of its five angles", "[golden]") {
  Eigen::Matrix<double, 5, 1> turns;
  turns << 0.3, -1.2, 2.5, 40.0, -7.75;
  const Eigen::Vector2d sums = golden::sum_of_turns(turns);
  double sines = 0.0, cosines = 0.0;
  for (const double turn : turns) {
    sines += std::sin(turn);
    cosines += std::cos(turn);
  }
  check_close("sum of sines", sums[0], sines, kTolerance);
  check_close("sum of cosines", sums[1], cosines, kTolerance);
}

TEST_CASE("The golden out-parameter function and the fixed-float struct header compute their specs", "[golden]") {
  Eigen::Vector2d sum_and_difference;
  Eigen::Matrix2d outer;
  golden::split_outputs(Eigen::Vector2d(3.0, 0.5), Eigen::Matrix<double, 1, 1>(7.0), sum_and_difference, outer);
  check_close("a0 + a1", sum_and_difference[0], 3.5, kTolerance);
  check_close("a0 - a1", sum_and_difference[1], 2.5, kTolerance);
  check_close("outer(0, 0) = a0", outer(0, 0), 3.0, kTolerance);
  check_close("outer(1, 0) = a1 a0", outer(1, 0), 1.5, kTolerance);
  check_close("outer(1, 1) = 0.1", outer(1, 1), 0.1, kTolerance);
  const golden_fixed::Gains<float> gains = golden_fixed::default_gains<float>();
  const Eigen::Vector2f y = golden_fixed::apply_gain(gains, Eigen::Vector2f(2.0f, -1.0f));
  check_close("1.5 * 2 + 0.25", y[0], 3.25, kFloatTolerance);
  check_close("1.5 * -1 - 1e-7", y[1], -1.5000001, kFloatTolerance);
}
