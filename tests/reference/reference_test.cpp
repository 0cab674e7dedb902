// Reference kinematics: MODEL.md's published numbers, geometry, rotations, and every hand-derived
// derivative (∂L/∂q, ω, ε_P, α_k, ċ, c̈, L̇, L̈) against central differences.
#include "runtime/reference/reference.h"

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/reference_checks.h"
#include "reference/reference_fixtures.h"

namespace {

using namespace flightsim::ref;
namespace params = flightsim::params;
using flightsim::ref::testing::central_difference;
using flightsim::ref::testing::check_close;
using flightsim::ref::testing::kJacobianTolerance;
using flightsim::ref::testing::kPoseStep;
using flightsim::ref::testing::kTimeDerivativeTolerance;
using flightsim::ref::testing::kTimeStep;
using flightsim::ref::testing::State;

// MODEL.md prints 1.1427 m and 466.93 N: half a unit of the last printed digit.
constexpr double kPublishedLengthMargin = 0.5e-4;  // m
constexpr double kPublishedForceMargin = 0.5e-2;   // N
// Geometry and rotations of O(1 m) and O(1): a few roundings each, so ~50 ulps.
constexpr double kRoundingTolerance = 1e-14;
// Two ways of writing the same product (J_L q̇ vs s·(ṗ + ω × r)): both rounded, O(1) values.
constexpr double kIdentityTolerance = 1e-13;

}  // namespace

TEST_CASE("With the default parameters every home leg is 1.1427 m long", "[reference]") {
  const Vec6 lengths = leg_lengths(mechanism_of(params::default_params()), Vec6::Zero());
  for (int i = 0; i < 6; ++i) CHECK(lengths[i] == Approx(1.1427).margin(kPublishedLengthMargin));
}

TEST_CASE("At rest in the home pose every leg carries 466.93 N and the ring motors nothing", "[reference]") {
  const Efforts efforts =
      inverse_dynamics(mechanism_of(params::default_params()), Vec9::Zero(), Vec9::Zero(), Vec9::Zero());
  for (int i = 0; i < 6; ++i) CHECK(efforts.F[i] == Approx(466.93).margin(kPublishedForceMargin));
  CHECK(efforts.M.cwiseAbs().maxCoeff() <= kRoundingTolerance);
}

TEST_CASE("Both hexagons lie on one circle with alternating sides", "[reference]") {
  const std::vector<std::pair<double, double>> sides = {{0.90, 0.20}, {1.30, 0.25}, {0.20, 0.90},
                                                        {1.0, 1.0},   {2.0, 0.01},  {0.5, 0.3}};
  for (const auto& [n, m] : sides) {
    const Mechanism points = mechanism_of(params::with_hexagon(params::default_params(), {n, m, n, m}));
    CAPTURE(n, m);
    const double radius = std::sqrt((n * n + n * m + m * m) / 3);
    for (int i = 0; i < 6; ++i) {
      CAPTURE(i);
      CHECK(points.platform_hinges[i].norm() == Approx(radius).margin(kRoundingTolerance));
      CHECK(points.base_hinges[i].norm() == Approx(radius).margin(kRoundingTolerance));
      CHECK(points.platform_hinges[i].z() == 0.0);
      CHECK(points.base_hinges[i].z() == 0.0);
      // Side from point i to i+1: platform n1 after odd-numbered points (a1a2, a3a4, a5a6), base m2.
      const int next = (i + 1) % 6;
      const bool after_odd = i % 2 == 0;
      CHECK((points.platform_hinges[next] - points.platform_hinges[i]).norm() ==
            Approx(after_odd ? n : m).margin(kRoundingTolerance));
      CHECK((points.base_hinges[next] - points.base_hinges[i]).norm() ==
            Approx(after_odd ? m : n).margin(kRoundingTolerance));
    }
  }
}

TEST_CASE("Rotation matrices are orthonormal, proper and turn the right way", "[reference]") {
  const double quarter = std::numbers::pi / 2;
  check_close("Rx(π/2) ey", rot_x(quarter) * Vec3::UnitY(), Vec3::UnitZ(), kRoundingTolerance);
  check_close("Ry(π/2) ez", rot_y(quarter) * Vec3::UnitZ(), Vec3::UnitX(), kRoundingTolerance);
  check_close("Rz(π/2) ex", rot_z(quarter) * Vec3::UnitX(), Vec3::UnitY(), kRoundingTolerance);
  const unsigned seed = 11;
  testing::RandomStates random(seed);
  for (int sample = 0; sample < 50; ++sample) {
    const State s = random.state();
    CAPTURE(seed, sample, s.q.transpose());
    const BodyMotion motion = body_motion(mechanism_of(params::default_params()), s.q, s.qd, s.qdd);
    check_close("R_P = Rx Ry Rz", motion.bodies[0].rotation, rot_x(s.q[3]) * rot_y(s.q[4]) * rot_z(s.q[5]),
                kRoundingTolerance);
    for (const BodyState& body : motion.bodies) {
      const Mat3& r = body.rotation;
      check_close("R Rᵀ", r * r.transpose(), Mat3::Identity(), kRoundingTolerance);
      CHECK(r.determinant() == Approx(1.0).margin(kRoundingTolerance));
    }
  }
}

TEST_CASE("The leg Jacobian matches central differences of the leg lengths", "[reference]") {
  const unsigned seed = 12;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    for (int sample = 0; sample < 40; ++sample) {
      const Vec6 pose = random.pose();
      CAPTURE(seed, sample, pose.transpose());
      Mat6 numeric;
      for (int j = 0; j < 6; ++j) {
        const auto lengths_along_j = [&](double x) {
          Vec6 moved = pose;
          moved[j] = x;
          return leg_lengths(p, moved);
        };
        numeric.col(j) = central_difference(lengths_along_j, pose[j], kPoseStep);
      }
      check_close("∂L/∂q", leg_jacobian(p, pose), numeric, kJacobianTolerance);
    }
  }
}

TEST_CASE("Leg rates equal the leg Jacobian times the pose rates", "[reference]") {
  const unsigned seed = 13;
  testing::RandomStates random(seed);
  for (int sample = 0; sample < 40; ++sample) {
    const State s = random.state();
    CAPTURE(seed, sample, s.q.transpose(), s.qd.transpose());
    const Mechanism p = mechanism_of(testing::offset_params());
    check_close("L̇", leg_rates(p, s.q.head<6>(), s.qd.head<6>()),
                (leg_jacobian(p, s.q.head<6>()) * s.qd.head<6>()).eval(), kIdentityTolerance);
  }
}

TEST_CASE("Angular velocities equal vee(Ṙ Rᵀ) of their rotation matrices", "[reference]") {
  const Mechanism p = mechanism_of(testing::offset_params());
  for (double t = 0.0; t < 10.0; t += 0.37) {
    CAPTURE(t);
    const State s = testing::all_axes_trajectory(t);
    const BodyMotion motion = body_motion(p, s.q, s.qd, s.qdd);
    for (int body = 0; body < 4; ++body) {
      CAPTURE(body);
      const auto rotation_at = [&](double time) {
        const State moved = testing::all_axes_trajectory(time);
        return body_motion(p, moved.q, moved.qd, moved.qdd).bodies[body].rotation;
      };
      const Mat3 r_dot = central_difference(rotation_at, t, kTimeStep);
      const Vec3 expected = testing::vee(r_dot * motion.bodies[body].rotation.transpose());
      const Vec3 actual = motion.bodies[body].omega;
      check_close("ω of body (0 = platform, 1..3 = rings)", actual, expected, kTimeDerivativeTolerance);
    }
  }
}

TEST_CASE("ε_P, α_k and the centre's motion match central differences along a smooth trajectory", "[reference]") {
  const Mechanism p = mechanism_of(testing::offset_params());
  const auto motion_at = [&](double time) {
    const State s = testing::all_axes_trajectory(time);
    return body_motion(p, s.q, s.qd, s.qdd);
  };
  for (double t = 0.0; t < 10.0; t += 0.37) {
    CAPTURE(t);
    const BodyMotion motion = motion_at(t);
    const auto d_dt = [&](auto member) {
      return central_difference([&](double time) { return member(motion_at(time)); }, t, kTimeStep);
    };
    for (std::size_t k = 0; k < motion.bodies.size(); ++k) {
      CAPTURE(k);
      check_close("α_k (k = 0: ε_P)", motion.bodies[k].alpha,
                  d_dt([k](const BodyMotion& m) { return m.bodies[k].omega; }), kTimeDerivativeTolerance);
    }
    check_close("ċ", motion.center_velocity, d_dt([](const BodyMotion& m) { return m.center; }),
                kTimeDerivativeTolerance);
    check_close("c̈", motion.center_acceleration, d_dt([](const BodyMotion& m) { return m.center_velocity; }),
                kTimeDerivativeTolerance);
  }
}

TEST_CASE("Leg rates and accelerations match central differences of the leg lengths", "[reference]") {
  for (const Mechanism& p : testing::both_mechanisms()) {
    const auto lengths_at = [&](double time) { return leg_lengths(p, testing::all_axes_trajectory(time).q.head<6>()); };
    const auto rates_at = [&](double time) {
      const State s = testing::all_axes_trajectory(time);
      return leg_rates(p, s.q.head<6>(), s.qd.head<6>());
    };
    for (double t = 0.0; t < 10.0; t += 0.37) {
      CAPTURE(t);
      const State s = testing::all_axes_trajectory(t);
      check_close("L̇", leg_rates(p, s.q.head<6>(), s.qd.head<6>()), central_difference(lengths_at, t, kTimeStep),
                  kTimeDerivativeTolerance);
      check_close("L̈", leg_accelerations(p, s.q.head<6>(), s.qd.head<6>(), s.qdd.head<6>()),
                  central_difference(rates_at, t, kTimeStep), kTimeDerivativeTolerance);
    }
  }
}
