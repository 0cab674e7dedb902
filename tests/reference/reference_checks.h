// Shared checks of the reference tests: a reporting comparison and the central-difference steps with
// the tolerances they allow for a mechanism of the paper's size (~1 m, rates up to ~10 rad/s).
#pragma once

#include <string>

#include <catch2/catch.hpp>

namespace flightsim::ref::testing {

// ∂L/∂q by central differences with step kPoseStep ≈ eps^(1/3): truncation kPoseStep²/6·|L'''| with
// |L'''| ≲ 1 (m per m³ or rad³ for a ~1 m mechanism) gives 2e-11, rounding eps·L/kPoseStep 3e-11.
inline constexpr double kPoseStep = 1e-5;
inline constexpr double kJacobianTolerance = 1e-9;
// d/dt by central differences with step kTimeStep along all_axes_trajectory or general_trajectory: the
// fastest term (3 rad at 1.5 rad/s, ring rates up to ~10 rad/s) gives |f'''| ≲ 1e3 in SI units, so
// truncation ≲ kTimeStep²/6·1e3 = 1.7e-8; rounding eps·|f|/kTimeStep ≲ 2.2e-16·10/1e-5 = 2e-10.
inline constexpr double kTimeStep = 1e-5;
inline constexpr double kTimeDerivativeTolerance = 1e-7;

/// CHECKs max |actual − expected| <= tolerance, reporting input, result and expectation together.
template <typename Actual, typename Expected>
void check_close(const std::string& what, const Actual& actual, const Expected& expected, double tolerance) {
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  INFO(what << "\nactual:\n"
            << actual << "\nexpected:\n"
            << expected << "\nmax error " << error << " > tolerance " << tolerance);
  CHECK(error <= tolerance);
}

}  // namespace flightsim::ref::testing
