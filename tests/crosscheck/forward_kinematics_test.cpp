// The generated fixed-step forward kinematics (gen and gen_default) over the workspace box, and the
// reference Newton iteration count that justifies the generator's step count kForwardKinematicsSteps.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/model/catalog.h"
#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/generated_params.h"
#include "support/random_state.h"
#include "support/solvers.h"

namespace {

using namespace flightsim;
using test_support::WorstCase;

// The generated header's promise (and the brief's): max_i |L_i(pose) − L_i| <= 1e-12 m after the fixed
// Newton steps from the home pose. Rounding floor: L ≈ 1.1 m is evaluated to ~4 ulps ≈ 1e-15 m, so the
// bound is met with three orders of margin once Newton has converged (quadratically: the step before
// the last leaves ~1e-7 m, the last ~1e-13 m or less).
constexpr double kLegTolerance = 1e-12;  // m
constexpr int kSteps = model::kForwardKinematicsSteps;

constexpr std::uint64_t kPoseSeed = 20220501;
constexpr int kPoses = 10000;

/// 10,000 seeded random poses in the box, then its 64 corners (where the rotation is largest).
std::vector<params::Vec6> box_poses() {
  std::vector<params::Vec6> poses;
  test_support::RandomStates random(kPoseSeed);
  for (int n = 0; n < kPoses; ++n) poses.push_back(random.pose());
  for (int pattern = 0; pattern < 64; ++pattern) {
    params::Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = ((pattern >> j) & 1 ? 1.0 : -1.0) * test_support::pose_box()[j];
    poses.push_back(pose);
  }
  return poses;
}

template <typename Solver>
void check_recovers_box(const Solver& solver, const std::string& label) {
  const params::Params p = params::default_params();
  WorstCase residual("forward_kinematics " + label + ", max leg-length residual over the box (m)");
  WorstCase pose_error("forward_kinematics " + label + ", max pose error over the box (m, rad)");
  const std::vector<params::Vec6> poses = box_poses();
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const params::Vec6 legs = ref::leg_lengths(ref::mechanism_of(p), poses[n]);
    const params::Vec6 pose = solver.forward_kinematics(legs, params::Vec6::Zero());
    const double r = (ref::leg_lengths(ref::mechanism_of(p), pose) - legs).cwiseAbs().maxCoeff();
    INFO("seed " << kPoseSeed << ", pose " << n << ": " << poses[n].transpose() << "\nrecovered " << pose.transpose()
                 << "\nresidual " << r << " m");
    CHECK(r <= kLegTolerance);
    residual.update(r);
    pose_error.update((pose - poses[n]).cwiseAbs().maxCoeff());
  }
  residual.report();
  pose_error.report();
}

}  // namespace

TEST_CASE("Generated forward kinematics recovers every pose of the box from home to 1e-12 m (gen and gen_default)",
          "[crosscheck]") {
  check_recovers_box(test_support::ParameterizedSolver<double>{gen::default_params<double>()}, "gen");
  check_recovers_box(test_support::BakedSolver<double>{}, "gen_default");
}

TEST_CASE("The reference needs exactly the generated step count somewhere in the box, and never more", "[crosscheck]") {
  // Newton from home on the same poses: the largest iteration count must not exceed the generated steps
  // (else the generated solver would stop short), and must equal it (else one step fewer would do, and
  // the generated code would waste a full Newton step on every call).
  const params::Params p = params::default_params();
  const std::vector<params::Vec6> poses = box_poses();
  int max_iterations = 0;
  int poses_needing_all = 0;
  double worst_short_residual = 0;  // after kSteps − 1 steps
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const params::Vec6 legs = ref::leg_lengths(ref::mechanism_of(p), poses[n]);
    const ref::FkResult full =
        ref::forward_kinematics(ref::mechanism_of(p), legs, params::Vec6::Zero(), 50, kLegTolerance);
    const ref::FkResult shorter =
        ref::forward_kinematics(ref::mechanism_of(p), legs, params::Vec6::Zero(), kSteps - 1, kLegTolerance);
    INFO("pose " << n << ": " << poses[n].transpose() << ", iterations " << full.iterations);
    CHECK(full.converged);
    CHECK_FALSE(full.singular);
    max_iterations = std::max(max_iterations, full.iterations);
    if (full.iterations == kSteps) ++poses_needing_all;
    worst_short_residual = std::max(worst_short_residual, shorter.residual);
  }
  test_support::report("reference forward_kinematics from home, max Newton iterations over the box", max_iterations);
  test_support::report("reference forward_kinematics, poses needing all generated steps", poses_needing_all);
  test_support::report("reference forward_kinematics after one step fewer, max residual (m)", worst_short_residual);
  CHECK(max_iterations <= kSteps);
  CHECK(max_iterations == kSteps);
  CHECK(worst_short_residual > kLegTolerance);
}

namespace {

/// gen's and gen_default's assembly_mode_ok against ref::assembly_mode_margins(...).min() at poses inside
/// and outside the mode: mirrored below the base, turned over, tilted past singularities.
template <typename Solver>
void check_assembly_mode_ok(const Solver& solver, const params::Params& p, const std::string& label) {
  test_support::RandomStates random(31337);
  WorstCase error("assembly_mode_ok " + label + ", max |generated - reference| margin");
  int inside = 0, outside = 0;
  for (int n = 0; n < 5000; ++n) {
    params::Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = j == 2 ? random.uniform(-2.5, 0.6) : random.uniform(-1.5, 1.5);
    const double expected = ref::assembly_mode_margins(ref::mechanism_of(p), pose).min();
    const double actual = solver.assembly_mode_ok(pose);
    INFO(label << " pose " << n << ": " << pose.transpose() << "\nreference " << expected << ", generated " << actual);
    // Both are a few hundred roundings of O(1) quantities (a 6x6 determinant ratio, heights over h):
    // 1e-12 is ~5000 ulps, far above that and far below any margin that matters.
    CHECK(std::abs(actual - expected) <= 1e-12 * std::max(1.0, std::abs(expected)));
    if (std::abs(expected) > 1e-9) CHECK((actual > 0) == (expected > 0));
    (expected > 0 ? inside : outside)++;
    error.update(std::abs(actual - expected));
  }
  CHECK(inside > 100);
  CHECK(outside > 100);
  error.report();
}

}  // namespace

TEST_CASE("generated assembly_mode_ok matches the reference margins (gen_default, gen)", "[crosscheck][fk]") {
  const params::Params defaults = params::default_params();
  check_assembly_mode_ok(test_support::BakedSolver<double>{}, defaults, "gen_default");
  check_assembly_mode_ok(test_support::ParameterizedSolver<double>{gen::default_params<double>()}, defaults, "gen");
  test_support::RandomStates random(4242);
  const params::Params other = random.params();
  check_assembly_mode_ok(test_support::ParameterizedSolver<double>{test_support::to_generated<double>(other)}, other,
                         "gen, random parameters");
}

TEST_CASE("assembly_mode_ok is 1 at home and negative for the mirrored home pose", "[crosscheck][fk]") {
  const double h = params::default_params().h;
  params::Vec6 mirror = params::Vec6::Zero();
  mirror[2] = -2 * h;
  CHECK(gen_default::assembly_mode_ok(params::Vec6(params::Vec6::Zero())) == Approx(1.0).epsilon(1e-12));
  CHECK(gen_default::assembly_mode_ok(mirror) < 0);
  CHECK(gen_default::assembly_mode_ok<float>(mirror.cast<float>()) < 0);
}
