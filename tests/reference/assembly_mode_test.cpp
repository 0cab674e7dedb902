// Reference assembly-mode margins: home, the mirror image through the base plane, the turned-over
// platform and the canonical angle triple.
#include <cmath>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"
#include "support/random_state.h"
#include "support/workspace_poses.h"

namespace {

using namespace flightsim::ref;
using flightsim::params::default_params;
using flightsim::test_support::mirrored;
using flightsim::test_support::pose_distance;
using flightsim::test_support::workspace_pose;

}  // namespace

TEST_CASE("home is inside the assembly mode with every margin 1", "[assembly_mode]") {
  const AssemblyModeMargins m = assembly_mode_margins(mechanism_of(default_params()), Vec6::Zero());
  CHECK(m.leg_lines == Approx(1.0).epsilon(1e-12));
  CHECK(m.base_clearance == Approx(1.0).epsilon(1e-12));
  CHECK(m.facing == Approx(1.0).epsilon(1e-12));
  CHECK(assembly_mode_violations(m).empty());
}

TEST_CASE("the mirror image through the base plane fails the determinant and clearance tests", "[assembly_mode]") {
  const Params p = default_params();
  const Mechanism mech = mechanism_of(p);
  flightsim::test_support::RandomStates random(1701);
  for (int n = 0; n < 200; ++n) {
    const Vec6 pose = workspace_pose(p, random);
    const Vec6 mirror = mirrored(p, pose);
    INFO(n);
    REQUIRE((leg_lengths(mech, mirror) - leg_lengths(mech, pose)).cwiseAbs().maxCoeff() < 1e-13);
    const AssemblyModeMargins m = assembly_mode_margins(mech, mirror);
    CHECK(m.leg_lines < 0);  // the reflection has determinant -1 in (p, angles): det N changes sign
    CHECK(m.base_clearance < 0);
    CHECK(assembly_mode_violations(m).find("below the base plane") != std::string::npos);
  }
}

TEST_CASE("a platform turned over fails the facing test", "[assembly_mode]") {
  Vec6 pose = Vec6::Zero();
  pose[3] = std::numbers::pi;
  pose[2] = 0.5;  // well above the base
  const AssemblyModeMargins m = assembly_mode_margins(mechanism_of(default_params()), pose);
  CHECK(m.facing < 0);
  CHECK(assembly_mode_violations(m).find("turned over") != std::string::npos);
}

TEST_CASE("canonical_pose keeps the rotation and wraps the angles", "[assembly_mode]") {
  flightsim::test_support::RandomStates random(42);
  for (int n = 0; n < 1000; ++n) {
    Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = random.uniform(-10, 10);
    const Vec6 c = canonical_pose(pose);
    INFO(n);
    CHECK(pose_distance(c, pose) < 1e-12);
    for (int j = 3; j < 6; ++j) {
      CHECK(c[j] > -std::numbers::pi);
      CHECK(c[j] <= std::numbers::pi);
    }
    CHECK(std::abs(c[4]) <= std::numbers::pi / 2);
  }
  Vec6 at_minus_pi = Vec6::Zero();
  at_minus_pi[3] = -std::numbers::pi;
  CHECK(canonical_pose(at_minus_pi)[3] == std::numbers::pi);
}
