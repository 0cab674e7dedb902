// MODEL.md "Errata": the paper's printed eqs. 2, 12 and 13, typed in as printed, disagree with the
// model; the corrected forms (the reference) agree. Each test would fail if the printed formula were right.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "params/hexagon.h"
#include "reference/reference_fixtures.h"
#include "runtime/reference/reference.h"

namespace {

using namespace flightsim::ref;
namespace params = flightsim::params;
using flightsim::ref::testing::State;
using params::PlanarHexagon;

constexpr double kRoundingTolerance = 1e-14;  // O(1 m) geometry, a few roundings
// Central differences in time, step kTimeStep, along all_axes_trajectory: error ≲ 2e-8 (see
// reference_test.cpp for the estimate).
constexpr double kTimeStep = 1e-5;
constexpr double kTimeDerivativeTolerance = 1e-7;
// A printed formula is wrong if it misses the true value by this much somewhere (≫ the FD error).
constexpr double kClearlyWrong = 1e-2;

// Paper eq. 2 as printed: the base hinge points, y of point 1 = m2/2.
PlanarHexagon printed_base_hexagon(double n2, double m2) {
  const double k = std::sqrt(3.0) / 6.0;
  return {{{k * (n2 + 2 * m2), m2 / 2},
           {k * (n2 - m2), (m2 + n2) / 2},
           {-k * (2 * n2 + m2), m2 / 2},
           {-k * (2 * n2 + m2), -m2 / 2},
           {k * (n2 - m2), -(m2 + n2) / 2},
           {k * (n2 + 2 * m2), -n2 / 2}}};
}

// Paper eq. 12 as printed: ω = [[c6 c5, −s5, 0], [s6 c5, c6, 0], [−s5, 0, 1]] (q̇4, q̇5, q̇6).
Vec3 printed_omega(const Vec9& q, const Vec9& qd) {
  const double c5 = std::cos(q[4]), s5 = std::sin(q[4]), c6 = std::cos(q[5]), s6 = std::sin(q[5]);
  Mat3 map;
  map << c6 * c5, -s5, 0,  //
      s6 * c5, c6, 0,      //
      -s5, 0, 1;
  return map * qd.segment<3>(3);
}

// Paper eq. 13 as printed.
Vec3 printed_epsilon(const Vec9& q, const Vec9& qd, const Vec9& qdd) {
  const double c4 = std::cos(q[3]), s4 = std::sin(q[3]), c5 = std::cos(q[4]), s5 = std::sin(q[4]);
  const double qd4 = qd[3], qd5 = qd[4], qd6 = qd[5], qdd5 = qdd[4], qdd6 = qdd[5];
  return {qdd5 * c4 - qd5 * qd4 * s4 + qdd6 * s4 * s5 + qd6 * qd4 * c4 * s5 + qd6 * qd5 * s4 * c5,
          qdd5 * s4 - qd5 * qd4 * c4 - qdd6 * c4 * s5 + qd6 * qd4 * s4 * s5 + qd6 * qd5 * c4 * s5,
          qdd6 * c5 - qd6 * qd5 * s5};
}

// Largest deviation from one common radius, and whether the sides alternate long/short as in MODEL.md.
double radius_spread(const PlanarHexagon& points) {
  double smallest = 1e300, largest = 0.0;
  for (const auto& point : points) {
    const double r = std::hypot(point[0], point[1]);
    smallest = std::min(smallest, r);
    largest = std::max(largest, r);
  }
  return largest - smallest;
}

bool sides_alternate(const PlanarHexagon& points, double after_odd, double after_even) {
  for (int i = 0; i < 6; ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % 6];
    const double side = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (std::abs(side - (i % 2 == 0 ? after_odd : after_even)) > kRoundingTolerance) return false;
  }
  return true;
}

// vee(Ṙ_P R_Pᵀ) by central differences along the trajectory.
Vec3 omega_from_rotation(double t) {
  const auto rotation_at = [](double time) {
    return platform_rotation(testing::all_axes_trajectory(time).q.head<6>());
  };
  const Mat3 r_dot = testing::central_difference(rotation_at, t, kTimeStep);
  return testing::vee(r_dot * rotation_at(t).transpose());
}

}  // namespace

TEST_CASE("Erratum 1: the printed base hexagon (y1 = m2/2) is not on one circle and its sides do not alternate",
          "[reference][errata]") {
  const params::Hexagon p = *params::default_params().hexagon;
  const PlanarHexagon printed = printed_base_hexagon(p.n2, p.m2);
  INFO("printed radius spread " << radius_spread(printed) << " m");
  CHECK(radius_spread(printed) > kClearlyWrong);
  CHECK_FALSE(sides_alternate(printed, p.m2, p.n2));
  const PlanarHexagon corrected = params::base_hexagon(p.n2, p.m2);
  CHECK(radius_spread(corrected) <= kRoundingTolerance);
  CHECK(sides_alternate(corrected, p.m2, p.n2));
}

TEST_CASE("Erratum 4: the printed eq. 12 is not the angular velocity of R_P = Rx Ry Rz", "[reference][errata]") {
  double printed_error = 0.0, model_error = 0.0;
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const State s = testing::all_axes_trajectory(t);
    const Vec3 truth = omega_from_rotation(t);
    printed_error = std::max(printed_error, (printed_omega(s.q, s.qd) - truth).cwiseAbs().maxCoeff());
    const BodyMotion motion = body_motion(mechanism_of(params::default_params()), s.q, s.qd, s.qdd);
    model_error = std::max(model_error, (motion.bodies[0].omega - truth).cwiseAbs().maxCoeff());
  }
  INFO("largest error: printed eq. 12 " << printed_error << " rad/s, MODEL.md " << model_error << " rad/s");
  CHECK(printed_error > kClearlyWrong);
  CHECK(model_error <= kTimeDerivativeTolerance);
}

TEST_CASE("Erratum 5: the printed eq. 13 is not the time derivative of the true ω_P", "[reference][errata]") {
  const auto omega_at = [](double time) {
    const State s = testing::all_axes_trajectory(time);
    return body_motion(mechanism_of(params::default_params()), s.q, s.qd, s.qdd).bodies[0].omega;
  };
  double printed_error = 0.0, model_error = 0.0;
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const State s = testing::all_axes_trajectory(t);
    const Vec3 truth = testing::central_difference(omega_at, t, kTimeStep);
    printed_error = std::max(printed_error, (printed_epsilon(s.q, s.qd, s.qdd) - truth).cwiseAbs().maxCoeff());
    const BodyMotion motion = body_motion(mechanism_of(params::default_params()), s.q, s.qd, s.qdd);
    model_error = std::max(model_error, (motion.bodies[0].alpha - truth).cwiseAbs().maxCoeff());
  }
  INFO("largest error: printed eq. 13 " << printed_error << " rad/s², MODEL.md " << model_error << " rad/s²");
  CHECK(printed_error > kClearlyWrong);
  CHECK(model_error <= kTimeDerivativeTolerance);
}
