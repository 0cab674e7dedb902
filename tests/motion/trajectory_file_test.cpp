// Tests - trajectory CSV files: spline derivatives of an analytic motion, and every kind of bad input.
#include "runtime/motion/trajectory_file.h"

#include <array>
#include <cmath>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "params/params.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace flightsim {
namespace {

// Motion q_j = A_j sin(ω_j t + φ_j), sampled every kRowStep. Spline error bounds are Hall–Meyer's for the
// complete cubic spline, h^p · sup|q''''| · (5/384, 1/24, 3/8) for value, q̇, q̈, times kNotAKnotFactor:
// not-a-knot has the same orders but larger constants in its end intervals (measured ≈ 2, 4, 1.7 × in the
// asymptotic regime); cubic_spline_test.cpp checks the orders themselves.
constexpr double kRowStep = 0.02;  // s
constexpr double kNotAKnotFactor = 5.0;
constexpr std::array<double, 9> kAmplitude{0.05, 0.04, 0.03, 0.1, 0.2, 0.15, 0.5, 0.5, 0.3};
constexpr std::array<double, 9> kOmega{1.0, 1.5, 2.0, 1.2, 0.8, 2.5, 3.0, 2.0, 1.0};
constexpr std::array<double, 9> kPhase{0.0, 0.4, 1.0, 0.2, 2.0, 0.7, 0.3, 1.5, 0.1};

std::string analytic_csv(double t0, int rows) {
  std::string text = "t,q1,q2,q3,q4,q5,q6,q7,q8,q9\n";
  for (int i = 0; i < rows; ++i) {
    const double t = t0 + i * kRowStep;
    text += fmt::format("{}", t);
    for (std::size_t j = 0; j < 9; ++j) text += fmt::format(",{}", kAmplitude[j] * std::sin(kOmega[j] * t + kPhase[j]));
    text += "\n";
  }
  return text;
}

std::string rows_csv(const std::string& header, const std::vector<std::string>& rows) {
  std::string text = header + "\n";
  for (const auto& r : rows) text += r + "\n";
  return text;
}

const std::string kHeader = "t,q1,q2,q3,q4,q5,q6,q7,q8,q9";
const std::string kRow0 = "0,0,0,0,0,0,0,0,0,0";
const std::string kRow1 = "0.1,0,0,0,0,0,0,0,0,0";
const std::string kRow2 = "0.2,0,0,0,0,0,0,0,0,0";
const std::string kRow3 = "0.3,0,0,0,0,0,0,0,0,0";

void check_rejected(const std::string& text, const std::string& line_and_column) {
  INFO(text);
  CHECK_THAT(test::input_error_message([&] { parse_trajectory_csv(text, "motion.csv", 9); }),
             Catch::Matchers::StartsWith("motion.csv: " + line_and_column));
}

}  // namespace

TEST_CASE("A trajectory file of an analytic motion gives its derivatives within the spline error bound",
          "[simulation][trajectory]") {
  const test::TempDir dir("trajectory-analytic");
  const double t0 = 1.5;  // simulation time starts at the first row
  const std::string path = dir.write("motion.csv", analytic_csv(t0, 251));
  const Motion motion = trajectory_motion(read_trajectory_file(path, 9));
  CHECK(motion.default_duration == Approx(250 * kRowStep));
  CHECK(motion.max_duration == motion.default_duration);
  CHECK_THAT(motion.label, Catch::Matchers::Contains("file time 1.5 s"));
  const double h = kRowStep;
  for (int k = 0; k <= 500; ++k) {
    const double tau = k * 0.01;
    const double t = t0 + tau;
    const MotionState s = motion.evaluate(tau);
    for (std::size_t j = 0; j < 9; ++j) {
      const double a = kAmplitude[j], w = kOmega[j], phase = w * t + kPhase[j];
      const double fourth = a * w * w * w * w;  // sup|q''''|
      INFO("tau = " << tau << " s, q" << j + 1);
      const auto jj = static_cast<int>(j);
      CHECK(std::abs(s.q[jj] - a * std::sin(phase)) <= kNotAKnotFactor * 5.0 / 384.0 * h * h * h * h * fourth);
      CHECK(std::abs(s.qd[jj] - a * w * std::cos(phase)) <= kNotAKnotFactor / 24.0 * h * h * h * fourth);
      CHECK(std::abs(s.qdd[jj] + a * w * w * std::sin(phase)) <= kNotAKnotFactor * 3.0 / 8.0 * h * h * fourth);
    }
  }
}

TEST_CASE("A trajectory file accepts CRLF line ends, spaces around numbers and trailing blank lines",
          "[simulation][trajectory]") {
  const std::string text = kHeader +
                           "\r\n0, 1,0,0,0,0,0,0,0,0\r\n1,+2,0,0,0,0,0,0,0,0\r\n2,3,0,0,0,0,0,0,0,0\r\n"
                           "3,4e0,0,0,0,0,0,0,0,0\r\n\r\n\n";
  const TrajectoryTable table = parse_trajectory_csv(text, "ok.csv", 9);
  CHECK(table.t == std::vector<double>{0, 1, 2, 3});
  CHECK(table.q[0] == std::vector<double>{1, 2, 3, 4});
  const MotionState s = trajectory_motion(table).evaluate(1.5);  // a straight line: exact
  CHECK(s.q[0] == Approx(2.5));
  CHECK(s.qd[0] == Approx(1.0));
  CHECK(s.qdd[0] == Approx(0.0).margin(1e-12));
}

TEST_CASE("Bad trajectory files are rejected naming line and column", "[simulation][trajectory]") {
  SECTION("bad header") {
    check_rejected(rows_csv("t,q1,q2,q3,q4,q5,q6,q7,q8,q10", {kRow0, kRow1, kRow2, kRow3}), "line 1, column 10");
    check_rejected(rows_csv("t,q1,q2,q3,q4,q5,q6,q7,q8", {kRow0, kRow1, kRow2, kRow3}), "line 1, column 10");
    check_rejected(rows_csv(kHeader + ",x", {kRow0, kRow1, kRow2, kRow3}), "line 1, column 11");
    check_rejected("", "line 1");
  }
  SECTION("rows out of order") {
    check_rejected(rows_csv(kHeader, {kRow0, kRow2, kRow1, kRow3}), "line 4, column 1 (t)");
    check_rejected(rows_csv(kHeader, {kRow0, kRow1, kRow1, kRow3}), "line 4, column 1 (t)");
  }
  SECTION("too few rows") { check_rejected(rows_csv(kHeader, {kRow0, kRow1, kRow2}), "line 5, column 1 (t)"); }
  SECTION("non-finite value") {
    check_rejected(rows_csv(kHeader, {kRow0, "0.1,0,0,0,0,inf,0,0,0,0", kRow2, kRow3}), "line 3, column 6 (q5)");
    check_rejected(rows_csv(kHeader, {kRow0, kRow1, kRow2, "nan,0,0,0,0,0,0,0,0,0"}), "line 5, column 1 (t)");
  }
  SECTION("not a number") {
    check_rejected(rows_csv(kHeader, {kRow0, "0.1,0,abc,0,0,0,0,0,0,0", kRow2, kRow3}), "line 3, column 3 (q2)");
    check_rejected(rows_csv(kHeader, {kRow0, kRow1, "0.2,0,0,0,0,0,0,0,0,1.5x", kRow3}), "line 4, column 10 (q9)");
    check_rejected(rows_csv(kHeader, {kRow0, kRow1, "0.2,0,0,,0,0,0,0,0,0", kRow3}), "line 4, column 4 (q3)");
  }
  SECTION("wrong number of columns or a blank line inside") {
    check_rejected(rows_csv(kHeader, {kRow0, "0.1,0,0", kRow2, kRow3}), "line 3, column 4");
    check_rejected(rows_csv(kHeader, {kRow0, "", kRow2, kRow3}), "line 3, column 1 (t)");
  }
}

TEST_CASE("An unreadable trajectory file is an input error naming it", "[simulation][trajectory]") {
  CHECK_THAT(test::input_error_message([&] { read_trajectory_file("/nonexistent/motion.csv", 9); }),
             Catch::Matchers::Contains("--trajectory") && Catch::Matchers::Contains("/nonexistent/motion.csv"));
}

}  // namespace flightsim
