// genhexkins' fixed-axis roll/pitch/yaw vs this project's Rx·Ry·Rz: the same rotation matrix on random
// poses, and both conversions invert each other.
#include "runtime/import/genhexkins_convention.h"

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "import/genhexkins_formula.h"
#include "runtime/reference/reference.h"

namespace {

namespace import = flightsim::import;
namespace ref = flightsim::ref;
using flightsim::params::Vec6;

constexpr std::uint64_t kSeed = 1207;
constexpr int kSamples = 2000;
// Entries of products of three rotations whose angles atan2 recovered to a few ulp: each entry is a
// sum of at most two products of three sines/cosines, so a few tens of eps (1 ~ |entry| scale).
constexpr double kRotationTolerance = 1e-14;
constexpr double kScale = 0.0254;
constexpr double kHome = 0.508;

Vec6 random_pose(std::mt19937_64& generator) {
  std::uniform_real_distribution<double> position(-0.2, 0.2);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> pitch(-0.49 * std::numbers::pi, 0.49 * std::numbers::pi);
  return (Vec6() << position(generator), position(generator), position(generator), angle(generator), pitch(generator),
          angle(generator))
      .finished();
}

}  // namespace

TEST_CASE("genhexkins' a, b, c give the rotation Rx(q4) Ry(q5) Rz(q6) of the pose", "[import]") {
  std::mt19937_64 generator(kSeed);
  for (int sample = 0; sample < kSamples; ++sample) {
    const Vec6 q = random_pose(generator);
    const import::GenhexkinsPose pose = import::genhexkins_pose(q, kScale, kHome);
    CAPTURE(kSeed, sample, q.transpose(), pose.abc_degrees.transpose());
    const double error =
        (flightsim::test::genhexkins_rotation(pose.abc_degrees) - ref::platform_rotation(q)).cwiseAbs().maxCoeff();
    CHECK(error <= kRotationTolerance);
    CHECK(std::abs(pose.abc_degrees[1]) <= 90.0);
    CHECK((pose.position * kScale - q.head<3>() - flightsim::params::Vec3(0, 0, kHome)).cwiseAbs().maxCoeff() <= 1e-15);
  }
}

TEST_CASE("project_pose inverts genhexkins_pose, gimbal lock of the fixed-axis angles included", "[import]") {
  std::mt19937_64 generator(kSeed + 1);
  for (int sample = 0; sample < kSamples; ++sample) {
    Vec6 q = random_pose(generator);
    // At the lock |q5| = 90° and 1e-9 rad from it, where q4 and q6 alone are ill-conditioned.
    if (sample % 10 == 0) q[4] = (sample % 20 == 0 ? 0.5 : -0.5) * std::numbers::pi;
    if (sample % 10 == 5) q[4] = (sample % 20 == 5 ? 1.0 : -1.0) * (0.5 * std::numbers::pi - 1e-9);
    const import::GenhexkinsPose pose = import::genhexkins_pose(q, kScale, kHome);
    const Vec6 back = import::project_pose(pose, kScale, kHome);
    CAPTURE(kSeed + 1, sample, q.transpose(), back.transpose());
    // Angles are not unique at the lock; the rotation is.
    CHECK((ref::platform_rotation(back) - ref::platform_rotation(q)).cwiseAbs().maxCoeff() <= kRotationTolerance);
    CHECK((back.head<3>() - q.head<3>()).cwiseAbs().maxCoeff() <= 1e-15);
    if (std::abs(std::cos(q[4])) > 1e-3) CHECK((back.tail<3>() - q.tail<3>()).cwiseAbs().maxCoeff() <= 1e-12);
  }
}

TEST_CASE("genhexkins_pose stays exact at and next to the lock of its own angles, b = ±90°", "[import]") {
  std::mt19937_64 generator(kSeed + 2);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (int sample = 0; sample < 200; ++sample) {
    import::GenhexkinsPose locked;
    const double b = (sample % 2 == 0 ? 1.0 : -1.0) * (sample % 4 < 2 ? 90.0 : 90.0 - 1e-7);  // at and next to it
    locked.abc_degrees = flightsim::params::Vec3(angle(generator), b, angle(generator));
    const Vec6 q = import::project_pose(locked, kScale, kHome);
    const import::GenhexkinsPose pose = import::genhexkins_pose(q, kScale, kHome);
    CAPTURE(kSeed + 2, sample, locked.abc_degrees.transpose(), pose.abc_degrees.transpose());
    CHECK(std::abs(std::abs(pose.abc_degrees[1]) - 90.0) <= 1e-6);
    CHECK((flightsim::test::genhexkins_rotation(pose.abc_degrees) - ref::platform_rotation(q)).cwiseAbs().maxCoeff() <=
          kRotationTolerance);
  }
}
