// Singularity measures (runtime/engine/conditioning.h): the leg Jacobian's condition number over
// the workspace and towards the platform's torsion singularity (q6 = pi/2 for the default machine,
// whose anchors are symmetric) and the gimbal distance of q8.
#include "runtime/engine/conditioning.h"

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/singular_states.h"

namespace {

using flightsim::Engine;
using flightsim::Solver;
namespace ref = flightsim::ref;
namespace params = flightsim::params;

using flightsim::test::kQuarterTurn;
using flightsim::test::state;
using flightsim::test::yawed;

std::vector<std::string> warnings_at(const Solver& solver, const params::Vec9& q) {
  return flightsim::singularity_warnings(flightsim::conditioning_of(solver, q));
}

std::optional<std::string> singular_at(const Solver& solver, const params::Vec6& pose) {
  return flightsim::singular_leg_jacobian(flightsim::conditioning_of(solver, state(pose, 0.0)));
}

}  // namespace

TEST_CASE("The leg Jacobian is well conditioned over the workspace box and at home", "[engine]") {
  const Solver solver(params::default_params(), Engine::Generated);
  CHECK(flightsim::leg_jacobian_condition(solver, params::Vec6::Zero()) == Approx(3.09).epsilon(0.01));
  std::mt19937_64 generator(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int sample = 0; sample < 2000; ++sample) {
    params::Vec6 pose;
    pose << 0.1 * unit(generator), 0.1 * unit(generator), 0.08 * unit(generator), 0.25 * unit(generator),
        0.25 * unit(generator), 0.25 * unit(generator);
    worst = std::max(worst, flightsim::leg_jacobian_condition(solver, pose));
  }
  CHECK(worst < 10.0);  // far below the warning threshold: no false flags in normal use
  CHECK(warnings_at(solver, state(params::Vec6::Zero(), 0.3)).empty());
}

TEST_CASE("Turning the platform towards q6 = pi/2 raises the condition number like 1/distance", "[engine]") {
  const Solver solver(params::default_params(), Engine::Reference);
  // Near a simple singularity sigma_min is proportional to the distance, so cond * distance is constant.
  const double at_1e2 = flightsim::leg_jacobian_condition(solver, yawed(kQuarterTurn - 1e-2)) * 1e-2;
  const double at_1e4 = flightsim::leg_jacobian_condition(solver, yawed(kQuarterTurn - 1e-4)) * 1e-4;
  CHECK(at_1e4 == Approx(at_1e2).epsilon(0.05));
  CHECK(flightsim::leg_jacobian_condition(solver, yawed(kQuarterTurn)) > flightsim::kSingularCondition);
  CHECK(singular_at(solver, yawed(kQuarterTurn)).has_value());
  CHECK_FALSE(singular_at(solver, yawed(kQuarterTurn - 1e-4)).has_value());
}

TEST_CASE("The gimbal singularity is flagged within |cos q8| < 1e-3", "[engine]") {
  const Solver solver(params::default_params(), Engine::Generated);
  for (const double q8 : {kQuarterTurn, -kQuarterTurn, 3 * kQuarterTurn - 1e-5}) {
    CAPTURE(q8);
    const auto warnings = warnings_at(solver, state(params::Vec6::Zero(), q8));
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find("near the gimbal singularity") != std::string::npos);
  }
  // 2e-3 rad away (|cos q8| = 2e-3) is not flagged: the threshold is |cos q8| < 1e-3.
  CHECK(warnings_at(solver, state(params::Vec6::Zero(), kQuarterTurn - 2e-3)).empty());
}
