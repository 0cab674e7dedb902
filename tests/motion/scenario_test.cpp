// Tests - built-in scenarios: analytic derivatives against central differences, the spin profile's promises.
#include "runtime/motion/scenario.h"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "params/params.h"
#include "support/input_error.h"

namespace flightsim {
namespace {

// Central difference (f(t+h) − f(t−h))/2h has truncation error ≤ h²/6 · sup|f'''|. Applied to q it checks
// q̇ (needs sup|q'''|), applied to q̇ it checks q̈ (needs sup|q''''|). Bounds of those over both scenarios:
// paper: 0.5·(π/2)³ = 1.94 and 0.5·(π/2)⁴ = 3.04; spin smoothsteps: 60Δ/T³ ≤ 0.41 and 360Δ/T⁴ ≤ 0.41.
// Rounding adds ≈ ε·|q|/h ≤ 2.2e-16 · 4π / 1e-4 ≈ 3e-11.
constexpr double kStep = 1e-4;            // s
constexpr double kDerivativeBound = 3.1;  // covers sup|q'''| and sup|q''''| above
constexpr double kRounding = 1e-10;
constexpr double kDifferenceTolerance = kStep * kStep / 6.0 * kDerivativeBound + kRounding;
// At a spin waypoint q is C² but its third derivative jumps (smoothsteps are not C³), so the central
// difference of q̇ loses its symmetric cancellation there: its error is only bounded by h/2 · sup|q‴|.
constexpr double kSpinJerkBound = 0.42;  // rad/s³: 60Δ/T³ ≤ 0.41 over the spin segments
constexpr double kKnotTolerance = kStep / 2.0 * kSpinJerkBound + kRounding;
constexpr double kPi = std::numbers::pi;

void check_derivatives(const MotionFunction& motion, double t, double qdd_tolerance = kDifferenceTolerance) {
  const MotionState s = motion(t);
  const MotionState ahead = motion(t + kStep);
  const MotionState behind = motion(t - kStep);
  for (int j = 0; j < 9; ++j) {
    const double qd_fd = (ahead.q[j] - behind.q[j]) / (2.0 * kStep);
    const double qdd_fd = (ahead.qd[j] - behind.qd[j]) / (2.0 * kStep);
    INFO("t = " << t << " s, coordinate q" << j + 1 << ": qd " << s.qd[j] << " vs " << qd_fd << ", qdd " << s.qdd[j]
                << " vs " << qdd_fd);
    CHECK(std::abs(s.qd[j] - qd_fd) <= kDifferenceTolerance);
    CHECK(std::abs(s.qdd[j] - qdd_fd) <= qdd_tolerance);
  }
}

}  // namespace

TEST_CASE("The paper scenario follows MODEL.md's sines", "[simulation][scenario]") {
  const MotionState s = paper_motion(3.0);
  CHECK(s.q[0] == Approx(0.080 * std::sin(kPi * 3.0 / 25.0)));
  CHECK(s.q[5] == 0.0);
  CHECK(s.q[6] == Approx(0.5 * std::sin(kPi * 3.0 / 2.0)));
  CHECK(s.q[8] == Approx(0.3 * std::sin(kPi * 3.0 / 2.0)));
  CHECK(paper_scenario().default_duration == 50.0);
}

TEST_CASE("Scenario velocities and accelerations match central differences of q", "[simulation][scenario]") {
  const MotionFunction spin = spin_scenario().evaluate;
  for (double t = 0.2; t <= 60.0; t += 0.37) {  // avoids the waypoints, checked below
    check_derivatives(paper_motion, t);
    check_derivatives(spin, t);
  }
  // The spin profile's waypoints: derivatives must stay consistent across each junction.
  for (const double knot : {0.0, 12.0, 18.0, 24.0, 36.0, 42.0, 48.0, 54.0, 60.0})
    check_derivatives(spin, knot, kKnotTolerance);
}

TEST_CASE("The spin scenario turns outer and inner ring by at least 2 pi and nears q8 = 90 degrees once",
          "[simulation][scenario]") {
  const Motion spin = spin_scenario();
  CHECK(spin.default_duration == kSpinDuration);
  double max_q7 = 0, max_q9 = 0, max_abs_q8 = 0;
  int close_approaches = 0;
  bool was_close = false;
  for (int k = 0; k <= 60000; ++k) {
    const MotionState s = spin.evaluate(k * 1e-3);
    max_q7 = std::max(max_q7, std::abs(s.q[6]));
    max_q9 = std::max(max_q9, std::abs(s.q[8]));
    max_abs_q8 = std::max(max_abs_q8, std::abs(s.q[7]));
    const bool close = std::abs(s.q[7]) > 80.0 * kPi / 180.0;
    if (close && !was_close) ++close_approaches;
    was_close = close;
    INFO("t = " << k * 1e-3 << " s");
    REQUIRE(std::abs(s.q[0]) <= 0.06 + 1e-12);  // moderate translation only
    REQUIRE(std::abs(s.q[2]) <= 0.05 + 1e-12);
  }
  CHECK(max_q7 >= 2 * kPi);
  CHECK(max_q9 >= 2 * kPi);
  CHECK(max_abs_q8 == Approx(85.0 * kPi / 180.0));
  CHECK(max_abs_q8 < kPi / 2);
  CHECK(close_approaches == 1);
}

TEST_CASE("The spin scenario starts and ends at rest and holds its last pose", "[simulation][scenario]") {
  const MotionFunction spin = spin_scenario().evaluate;
  for (const double t : {0.0, 60.0, 75.0}) {
    const MotionState s = spin(t);
    INFO("t = " << t);
    CHECK(s.qd.cwiseAbs().maxCoeff() == 0.0);
    CHECK(s.qdd.cwiseAbs().maxCoeff() == 0.0);
  }
  CHECK(spin(75.0).q[6] == Approx(4 * kPi));
}

TEST_CASE("An unknown scenario name is rejected naming --scenario", "[simulation][scenario]") {
  CHECK(builtin_scenario("paper").label == "paper scenario");
  CHECK(builtin_scenario("spin").label == "spin scenario");
  CHECK_THAT(test::input_error_message([&] { builtin_scenario("loop"); }),
             Catch::Matchers::Contains("--scenario") && Catch::Matchers::Contains("loop"));
}

}  // namespace flightsim
