// Solver::machine_forward_kinematics over the default machine's workspace, both engines: fk(ik(pose))
// from home, mirror-image guesses refused, the certified box of guesses, agreement from far guesses.
#include <catch2/catch.hpp>

#include "runtime/engine/solver.h"
#include "runtime/reference/fk_algorithms.h"
#include "support/random_state.h"
#include "support/workspace_poses.h"

namespace {

using flightsim::Engine;
using flightsim::Solver;
using namespace flightsim::ref;
using flightsim::params::default_params;
using flightsim::test_support::mirrored;
using flightsim::test_support::pose_distance;
using flightsim::test_support::workspace_pose;

// fk's residual is 1e-12 m in leg length; dq ~ J^-1 dL with |J^-1| of order the condition number
// (below ~50 over this workspace), so poses agree to well below 1e-9.
constexpr double kPoseTolerance = 1e-9;

}  // namespace

TEST_CASE("fk(ik(pose)) from home returns every sampled workspace pose, both engines", "[assembly_mode][fk]") {
  const Params p = default_params();
  const Solver engines[] = {Solver(p, Engine::Generated), Solver(p, Engine::Reference)};
  flightsim::test_support::RandomStates random(2024);
  for (int n = 0; n < 500; ++n) {
    const Vec6 pose = workspace_pose(p, random);
    const Vec6 legs = leg_lengths(mechanism_of(p), pose);
    for (const Solver& solver : engines) {
      const MachineFkResult r = solver.machine_forward_kinematics(legs, Vec6::Zero());
      INFO(n << " engine " << (solver.engine() == Engine::Generated ? "generated" : "reference"));
      REQUIRE(r.answered());
      CHECK(pose_distance(r.fk.pose, pose) < kPoseTolerance);
    }
  }
}

TEST_CASE("a mirror-mode guess is refused, not answered, by both engines", "[assembly_mode][fk]") {
  const Params p = default_params();
  const Solver engines[] = {Solver(p, Engine::Generated), Solver(p, Engine::Reference)};
  flightsim::test_support::RandomStates random(77);
  for (int n = 0; n < 100; ++n) {
    const Vec6 pose = workspace_pose(p, random);
    for (const Solver& solver : engines) {
      const MachineFkResult r =
          solver.machine_forward_kinematics(leg_lengths(mechanism_of(p), pose), mirrored(p, pose));
      INFO(n);
      REQUIRE(r.fk.converged);
      CHECK_FALSE(r.answered());
      CHECK(r.margins.base_clearance < 0);
    }
  }
}

TEST_CASE("far guesses: both engines give the same answer or the same refusal", "[assembly_mode][fk]") {
  const Params p = default_params();
  const Solver generated(p, Engine::Generated), reference(p, Engine::Reference);
  flightsim::test_support::RandomStates random(9);
  int answered = 0;
  for (int n = 0; n < 300; ++n) {
    const Vec6 pose = workspace_pose(p, random);
    Vec6 guess;  // 2.7 times the certified box, so refusals occur too
    for (int j = 0; j < 6; ++j) guess[j] = j < 3 ? random.uniform(-0.6, 0.6) : random.uniform(-1.2, 1.2);
    const MachineFkResult a = generated.machine_forward_kinematics(leg_lengths(mechanism_of(p), pose), guess);
    const MachineFkResult b = reference.machine_forward_kinematics(leg_lengths(mechanism_of(p), pose), guess);
    INFO(n);
    REQUIRE(a.answered() == b.answered());
    REQUIRE(a.fk.converged == b.fk.converged);
    if (a.answered()) {
      ++answered;
      CHECK(pose_distance(a.fk.pose, pose) < kPoseTolerance);
      CHECK(pose_distance(b.fk.pose, pose) < kPoseTolerance);
    }
  }
  CHECK(answered > 0);
  CHECK(answered < 300);
}

TEST_CASE("any guess in the certified box finds the workspace pose, both engines", "[assembly_mode][fk]") {
  // README "fk": the certified box of guesses, |q1..q3| <= 0.225 m, |q4..q6| <= 0.45 rad, around home
  // (not around the answer); 10,000 sampled pairs were all answered correctly when it was chosen.
  const Params p = default_params();
  const Solver engines[] = {Solver(p, Engine::Generated), Solver(p, Engine::Reference)};
  flightsim::test_support::RandomStates random(4711);
  for (int n = 0; n < 300; ++n) {
    const Vec6 pose = workspace_pose(p, random);
    Vec6 guess;
    for (int j = 0; j < 6; ++j) guess[j] = j < 3 ? random.uniform(-0.225, 0.225) : random.uniform(-0.45, 0.45);
    for (const Solver& solver : engines) {
      const MachineFkResult r = solver.machine_forward_kinematics(leg_lengths(mechanism_of(p), pose), guess);
      INFO(n);
      REQUIRE(r.answered());
      CHECK(pose_distance(r.fk.pose, pose) < kPoseTolerance);
    }
  }
}
