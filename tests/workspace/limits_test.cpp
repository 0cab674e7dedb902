// Limits: joint angles, clearances and the condition number against direct computation on hand-built
// configurations, the margin formulas, indices and names of the shared contract.
#include "runtime/workspace/limits.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"

namespace {

using flightsim::params::Params;
using flightsim::params::Point3;
using flightsim::params::Vec3;
using flightsim::params::Vec6;
using flightsim::workspace::homogeneous_condition;
using flightsim::workspace::LimitMargin;
using flightsim::workspace::Limits;
namespace ws = flightsim::workspace;

Vec3 vec(const Point3& p) { return {p[0], p[1], p[2]}; }

// The default machine with every optional limit stated.
Params all_limits() {
  Params p = flightsim::params::default_params();
  p.limits->base_joint_angle = 0.9;
  p.limits->platform_joint_angle = 0.8;
  p.limits->leg_diameter = 0.05;
  p.limits->max_condition = 40.0;
  return p;
}

// A hand-built machine (h = 1, hinge points in z = 0 planes) whose legs at home are, in B:
//   leg 1 (-0.5, 0, 0) -> (0.5, 0, 1) and leg 2 (0.5, 0.1, 0) -> (-0.5, 0.1, 1): crossing, 0.1 apart;
//   leg 3 (2, 0, 0) -> (2, 0, 1) and leg 4 (2.3, 0, 0) -> (2.3, 0, 1): parallel, 0.3 apart;
//   legs 5 and 6 from one base point (-2, 0, 0) to (-2, ±0.5, 1): a shared hinge.
Params hand_built() {
  Params p = flightsim::params::default_params();
  p.hexagon.reset();
  p.h = 1.0;
  p.base_hinges = {{{-0.5, 0, 0}, {0.5, 0.1, 0}, {2, 0, 0}, {2.3, 0, 0}, {-2, 0, 0}, {-2, 0, 0}}};
  p.platform_hinges = {{{0.5, 0, 0}, {-0.5, 0.1, 0}, {2, 0, 0}, {2.3, 0, 0}, {-2, 0.5, 0}, {-2, -0.5, 0}}};
  p.limits = flightsim::params::LegLimits{0.5, 2.0};
  p.limits->leg_diameter = 0.08;
  return p;
}

int pair_index(int i, int j) {
  for (int k = 0; k < 15; ++k)
    if (ws::leg_pair(k) == std::array<int, 2>{i, j}) return ws::kClearanceLimit + k;
  return -1;
}

}  // namespace

TEST_CASE("Leg pairs are numbered lexicographically", "[workspace][limits]") {
  CHECK(ws::leg_pair(0) == std::array<int, 2>{0, 1});
  CHECK(ws::leg_pair(4) == std::array<int, 2>{0, 5});
  CHECK(ws::leg_pair(5) == std::array<int, 2>{1, 2});
  CHECK(ws::leg_pair(14) == std::array<int, 2>{4, 5});
  CHECK(ws::kClearanceLimit + 15 == ws::kConditionLimit);
  CHECK(ws::kLimitCount == 34);
}

TEST_CASE("Leg margins are the normalised distance to the nearer stroke end", "[workspace][limits]") {
  const Params p = all_limits();
  const Limits limits(p);
  const flightsim::ref::Mechanism mech = flightsim::ref::mechanism_of(p);
  for (const Vec6& pose : {Vec6(Vec6::Zero()), Vec6((Vec6() << 0.05, -0.1, 0.2, 0.1, -0.05, 0.3).finished())}) {
    const Vec6 legs = flightsim::ref::leg_lengths(mech, pose);
    const std::vector<double> m = limits.margins(pose);
    REQUIRE(m.size() == 34);
    for (int i = 0; i < 6; ++i) {
      const double expected = std::min(legs[i] - 0.90, 1.40 - legs[i]) / 0.50;
      CHECK(m[static_cast<std::size_t>(i)] == Approx(expected).margin(1e-14));
    }
  }
}

TEST_CASE("Joint angles match a direct computation, also with tilted hinge axes", "[workspace][limits]") {
  Params p = all_limits();
  SECTION("default axes +Z / -Z") {}
  SECTION("tilted axes") {
    for (std::size_t i = 0; i < 6; ++i) {
      const double t = 0.2 * static_cast<double>(i);
      p.base_hinge_axes[i] = {std::sin(t) * std::cos(t), std::sin(t) * std::sin(t), std::cos(t)};
      p.platform_hinge_axes[i] = {0.0, std::sin(0.3), -std::cos(0.3)};
    }
  }
  const Limits limits(p);
  const Vec6 pose = (Vec6() << 0.1, 0.05, -0.1, 0.15, -0.1, 0.4).finished();
  const Eigen::Matrix3d rotation = flightsim::ref::platform_rotation(pose);
  const Vec3 position(pose[0], pose[1], p.h + pose[2]);
  const std::vector<double> m = limits.margins(pose);
  for (std::size_t i = 0; i < 6; ++i) {
    // Direct: the angle between two vectors by atan2(|a × b|, a · b), accurate at every angle.
    const Vec3 leg = position + rotation * vec(p.platform_hinges[i]) - vec(p.base_hinges[i]);
    const Vec3 nb = vec(p.base_hinge_axes[i]);
    const Vec3 np = rotation * vec(p.platform_hinge_axes[i]);
    const double base_angle = std::atan2(leg.cross(nb).norm(), leg.dot(nb));
    const double platform_angle = std::atan2((-leg).cross(np).norm(), (-leg).dot(np));
    INFO("leg " << i + 1 << ": base " << base_angle << " rad, platform " << platform_angle << " rad");
    CHECK(m[ws::kBaseJointLimit + i] == Approx((0.9 - base_angle) / 0.9).margin(1e-13));
    CHECK(m[ws::kPlatformJointLimit + i] == Approx((0.8 - platform_angle) / 0.8).margin(1e-13));
  }
}

TEST_CASE("A vertical leg has joint angle 0 at both hinges with the default axes", "[workspace][limits]") {
  Params p = hand_built();
  p.limits->base_joint_angle = 0.5;
  p.limits->platform_joint_angle = 0.25;
  const std::vector<double> m = Limits(p).margins(Vec6::Zero());
  CHECK(m[ws::kBaseJointLimit + 2] == 1.0);  // leg 3 is vertical
  CHECK(m[ws::kPlatformJointLimit + 3] == 1.0);
  // Leg 1 leans 45 degrees: (0.5 - π/4) / 0.5 at the base.
  CHECK(m[ws::kBaseJointLimit + 0] == Approx((0.5 - std::numbers::pi / 4) / 0.5).epsilon(1e-14));
}

TEST_CASE("Clearances of crossing, parallel and hinge-sharing legs", "[workspace][limits]") {
  const Params p = hand_built();
  const Limits limits(p);
  const std::vector<double> m = limits.margins(Vec6::Zero());
  // Crossing legs 1, 2: 0.1 apart; parallel legs 3, 4: 0.3 apart; diameter 0.08.
  CHECK(m[static_cast<std::size_t>(pair_index(0, 1))] == Approx((0.1 - 0.08) / 0.08).epsilon(1e-13));
  CHECK(m[static_cast<std::size_t>(pair_index(2, 3))] == Approx((0.3 - 0.08) / 0.08).epsilon(1e-13));
  // Legs 5 and 6 share their base hinge: no clearance limit, NaN, not active.
  CHECK(std::isnan(m[static_cast<std::size_t>(pair_index(4, 5))]));
  CHECK_FALSE(limits.active(pair_index(4, 5)));
  CHECK(limits.active(pair_index(0, 1)));
  // Leg 1 ((-0.5,0,0)-(0.5,0,1)) and leg 5 ((-2,0,0)-(-2,0.5,1)): both in view of a direct check.
  const double d15 = 1.5;  // the nearest points are b_1 = (-0.5, 0, 0) and b_5 = (-2, 0, 0)
  CHECK(m[static_cast<std::size_t>(pair_index(0, 4))] == Approx((d15 - 0.08) / 0.08).epsilon(1e-13));
  // Lifting the platform by 0.2 keeps 3 and 4 parallel and 0.3 apart.
  const Vec6 up = (Vec6() << 0, 0, 0.2, 0, 0, 0).finished();
  CHECK(limits.margins(up)[static_cast<std::size_t>(pair_index(2, 3))] == Approx((0.3 - 0.08) / 0.08).epsilon(1e-13));
}

TEST_CASE("Hinge points closer than 1e-9 m are shared, farther ones are not", "[workspace][limits]") {
  Params p = hand_built();
  SECTION("5e-10 m apart: shared") {
    p.base_hinges[5] = {-2.0, 5e-10, 0.0};
    CHECK_FALSE(Limits(p).active(pair_index(4, 5)));
  }
  SECTION("2e-9 m apart: a real pair, nearly touching") {
    p.base_hinges[5] = {-2.0, 2e-9, 0.0};
    const Limits limits(p);
    CHECK(limits.active(pair_index(4, 5)));
    // Legs 5 and 6 now lie in one plane and cross 2e-9 m above the base: distance 0 to rounding.
    const double margin = limits.margins(Vec6::Zero())[static_cast<std::size_t>(pair_index(4, 5))];
    CHECK(margin >= -1.0);
    CHECK(margin <= (2e-9 - 0.08) / 0.08);
  }
  SECTION("shared platform hinge") {
    p.platform_hinges[4] = p.platform_hinges[5];
    p.base_hinges[4] = {-2.0, 0.5, 0.0};
    CHECK_FALSE(Limits(p).active(pair_index(4, 5)));
  }
}

TEST_CASE("Only stated limits are evaluated and take part", "[workspace][limits]") {
  const Params p = flightsim::params::default_params();  // the stroke only
  const Limits limits(p);
  const std::vector<double> m = limits.margins(Vec6::Zero());
  for (int k = 6; k < ws::kLimitCount; ++k) {
    CHECK(std::isnan(m[static_cast<std::size_t>(k)]));
    CHECK_FALSE(limits.active(k));
  }
  const LimitMargin home = limits.smallest(Vec6::Zero());
  // All six legs are equally long at home (up to rounding): one of them, nearer leg_min.
  CHECK(home.index >= 0);
  CHECK(home.index < 6);
  CHECK(home.margin == Approx((1.1427306477614632 - 0.90) / 0.5).epsilon(1e-12));
  CHECK(limits.describe(home, Vec6::Zero()).ends_with(" at leg_min"));
}

TEST_CASE("smallest is the minimum of the stated margins", "[workspace][limits]") {
  const Limits limits(all_limits());
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = offset(random);
    const std::vector<double> m = limits.margins(pose);
    const LimitMargin s = limits.smallest(pose);
    REQUIRE(limits.active(s.index));
    for (int k = 0; k < ws::kLimitCount; ++k)
      if (limits.active(k)) CHECK(s.margin <= m[static_cast<std::size_t>(k)]);
    CHECK(s.margin == m[static_cast<std::size_t>(s.index)]);
  }
}

TEST_CASE("Limit names follow the contract", "[workspace][limits]") {
  const Limits limits(all_limits());
  const Vec6 up = (Vec6() << 0, 0, 0.25, 0, 0, 0).finished();
  const Vec6 down = (Vec6() << 0, 0, -0.25, 0, 0, 0).finished();
  CHECK(limits.describe({0.0, 2}, up) == "leg 3 at leg_max");
  CHECK(limits.describe({0.0, 2}, down) == "leg 3 at leg_min");
  CHECK(limits.describe({0.0, 2}) == "leg 3 stroke");
  CHECK(limits.describe({0.0, ws::kBaseJointLimit + 1}) == "base joint 2 angle");
  CHECK(limits.describe({0.0, ws::kPlatformJointLimit + 1}, up) == "platform joint 2 angle");
  CHECK(limits.describe({0.0, pair_index(0, 3)}) == "legs 1 and 4 clearance");
  CHECK(limits.describe({0.0, ws::kConditionLimit}) == "condition number");
  CHECK(limits.describe({0.0, -1}) == "none");
}

TEST_CASE("A parameter set without limits is refused by name", "[workspace][limits]") {
  Params p = flightsim::params::default_params();
  p.limits.reset();
  CHECK_THROWS_AS(Limits(p), flightsim::params::InputError);
  CHECK_THROWS_WITH(Limits(p), Catch::Contains("\"limits\"") && Catch::Contains("leg_min"));
}

TEST_CASE("The condition number is infinite exactly at a leg singularity, margin -1", "[workspace][condition]") {
  Params p = all_limits();
  p.limits = flightsim::params::LegLimits{0.1, 5.0};  // the stroke must not hide the singular pose
  p.limits->max_condition = 40.0;
  // q6 = π/2: the default machine's yaw singularity (its leg Jacobian loses rank there).
  const Vec6 singular = (Vec6() << 0, 0, 0, 0, 0, std::numbers::pi / 2).finished();
  CHECK(homogeneous_condition(p, singular) == std::numeric_limits<double>::infinity());
  const Limits limits(p);
  CHECK(limits.margins(singular)[ws::kConditionLimit] == -1.0);
  // Approaching it the condition number is finite and grows like 1 / distance.
  const double near_a = homogeneous_condition(p, (Vec6() << 0, 0, 0, 0, 0, std::numbers::pi / 2 - 1e-3).finished());
  const double near_b = homogeneous_condition(p, (Vec6() << 0, 0, 0, 0, 0, std::numbers::pi / 2 - 1e-4).finished());
  REQUIRE(std::isfinite(near_b));
  CHECK(near_b / near_a == Approx(10.0).epsilon(0.01));
  const double home = homogeneous_condition(p, Vec6::Zero());
  CHECK(home >= 1.0);
  CHECK(home < 10.0);
}

TEST_CASE("The condition number matches ∂L/∂q mapped to twists and does not depend on the angles",
          "[workspace][condition]") {
  const Params p = flightsim::params::default_params();
  const flightsim::ref::Mechanism mech = flightsim::ref::mechanism_of(p);
  double length = 0;
  for (const Point3& a : p.platform_hinges) length += vec(a).norm() / 6;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> offset(-0.25, 0.25);
  for (int trial = 0; trial < 100; ++trial) {
    Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = offset(random);
    // Independent path: ∂L/∂q = J_twist · diag(I, U), U = [ex, Rx(q4) ey, Rx(q4) Ry(q5) ez].
    Eigen::Matrix3d u;
    u.col(0) = Vec3::UnitX();
    u.col(1) = flightsim::ref::rot_x(pose[3]) * Vec3::UnitY();
    u.col(2) = flightsim::ref::rot_x(pose[3]) * flightsim::ref::rot_y(pose[4]) * Vec3::UnitZ();
    flightsim::params::Mat6 twist = flightsim::ref::leg_jacobian(mech, pose);
    twist.rightCols<3>() = twist.rightCols<3>() * u.inverse() / length;
    const Eigen::JacobiSVD<flightsim::params::Mat6> svd(twist);
    const double expected = svd.singularValues()(0) / svd.singularValues()(5);
    const double kappa = homogeneous_condition(p, pose);
    CHECK(kappa == Approx(expected).epsilon(1e-10));
    // The other Euler triple of the same rotation, (q4 + π, π − q5, q6 + π), and q6 + 2π.
    Vec6 other = pose;
    other.tail<3>() << pose[3] + std::numbers::pi, std::numbers::pi - pose[4], pose[5] + std::numbers::pi;
    CHECK(homogeneous_condition(p, other) == Approx(kappa).epsilon(1e-11));
    Vec6 turned = pose;
    turned[5] += 2 * std::numbers::pi;
    CHECK(homogeneous_condition(p, turned) == Approx(kappa).epsilon(1e-11));
  }
}

TEST_CASE("The homogeneous condition number does not depend on the length unit", "[workspace][condition]") {
  const Params p = flightsim::params::default_params();
  Params scaled = p;
  scaled.hexagon.reset();
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t c = 0; c < 3; ++c) {
      scaled.base_hinges[i][c] *= 1000.0;
      scaled.platform_hinges[i][c] *= 1000.0;
    }
  scaled.h *= 1000.0;
  const Vec6 pose = (Vec6() << 0.1, -0.05, 0.08, 0.2, -0.1, 0.3).finished();
  Vec6 scaled_pose = pose;
  scaled_pose.head<3>() *= 1000.0;
  CHECK(homogeneous_condition(scaled, scaled_pose) == Approx(homogeneous_condition(p, pose)).epsilon(1e-11));
}
