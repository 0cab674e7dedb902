// Single-DOF excursions: pure heave of the symmetric default machine solved by hand, the caps, the
// stopping limit's name, and bad inputs.
#include "runtime/workspace/excursions.h"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"

namespace {

using flightsim::params::Params;
using flightsim::params::Vec6;
namespace ws = flightsim::workspace;

// Horizontal distance d between a leg's hinge points at home; the default hexagons are symmetric, so
// it is the same for every leg, and in pure heave L(q3) = sqrt(d² + (h + q3)²).
double horizontal_offset(const Params& p) {
  const double dx = p.platform_hinges[0][0] - p.base_hinges[0][0];
  const double dy = p.platform_hinges[0][1] - p.base_hinges[0][1];
  return std::hypot(dx, dy);
}

// The excursion is the inside end of a bracket narrower than the tolerance around the true boundary.
void check_bracketed(double value, double boundary) {
  INFO("excursion " << value << ", boundary " << boundary);
  CHECK(std::abs(value) <= std::abs(boundary) + 1e-12);
  CHECK(std::abs(boundary - value) <= ws::kExcursionTolerance);
}

}  // namespace

TEST_CASE("The default machine's legs all have one horizontal offset", "[workspace][excursions]") {
  const Params p = flightsim::params::default_params();
  const double d = horizontal_offset(p);
  const Vec6 legs = flightsim::ref::leg_lengths(flightsim::ref::mechanism_of(p), Vec6::Zero());
  for (int i = 0; i < 6; ++i) CHECK(legs[i] == Approx(std::hypot(d, p.h)).epsilon(1e-14));
}

TEST_CASE("Pure heave stops where the leg length reaches the stroke, solved by hand", "[workspace][excursions]") {
  const Params p = flightsim::params::default_params();
  const double d = horizontal_offset(p);
  const ws::Limits limits(p);
  for (const double resolution : {0.05, 0.013, 1.0}) {
    INFO("resolution " << resolution);
    const auto excursions = ws::single_dof_excursions(limits, resolution);
    const ws::CoordinateExcursion& heave = excursions[2];
    // L = leg_max: h + q3 = sqrt(leg_max² − d²); L = leg_min: h + q3 = sqrt(leg_min² − d²).
    check_bracketed(heave.max.value, std::sqrt(1.40 * 1.40 - d * d) - p.h);
    check_bracketed(heave.min.value, std::sqrt(0.90 * 0.90 - d * d) - p.h);
    // All six legs reach the end together; whichever is reported, it is the right end.
    CHECK(heave.max.limit.find(" at leg_max") != std::string::npos);
    CHECK(heave.min.limit.find(" at leg_min") != std::string::npos);
    CHECK(heave.max.index >= 0);
    CHECK(heave.max.index < 6);
  }
}

TEST_CASE("A joint-angle limit stops the heave down first, at tan θ = d / (h + q3)", "[workspace][excursions]") {
  Params p = flightsim::params::default_params();
  p.limits->base_joint_angle = 0.6;  // binds at q3 = d / tan 0.6 − h ≈ −0.19, before leg_min (≈ −0.29)
  const double d = horizontal_offset(p);
  const auto excursions = ws::single_dof_excursions(ws::Limits(p), 0.02);
  check_bracketed(excursions[2].min.value, d / std::tan(0.6) - p.h);
  CHECK(excursions[2].min.limit.rfind("base joint ", 0) == 0);
  CHECK(excursions[2].min.limit.find(" angle") != std::string::npos);
  // Upwards the legs straighten: the stroke still limits.
  check_bracketed(excursions[2].max.value, std::sqrt(1.40 * 1.40 - d * d) - p.h);
}

TEST_CASE("An excursion that reaches its cap reports the cap and \"none\"", "[workspace][excursions]") {
  Params p = flightsim::params::default_params();
  // A stroke no yaw can leave: every leg stays between h = 1 m and |b| + |a| + h.
  p.limits = flightsim::params::LegLimits{0.5, 4.0};
  const auto excursions = ws::single_dof_excursions(ws::Limits(p), 0.05);
  CHECK(excursions[5].max.value == std::numbers::pi);
  CHECK(excursions[5].min.value == -std::numbers::pi);
  CHECK(excursions[5].max.limit == "none");
  CHECK(excursions[5].max.index == -1);
  // With a condition limit the yaw stops before the singularity at π/2.
  p.limits->max_condition = 50.0;
  const auto conditioned = ws::single_dof_excursions(ws::Limits(p), 0.05);
  CHECK(conditioned[5].max.limit == "condition number");
  CHECK(conditioned[5].max.value > 0.5);
  CHECK(conditioned[5].max.value < std::numbers::pi / 2);
  const Vec6 stop = (Vec6() << 0, 0, 0, 0, 0, conditioned[5].max.value).finished();
  CHECK(ws::homogeneous_condition(p, stop) <= 50.0);
  const Vec6 beyond = (Vec6() << 0, 0, 0, 0, 0, conditioned[5].max.value + ws::kExcursionTolerance).finished();
  CHECK(ws::homogeneous_condition(p, beyond) > 50.0);
}

TEST_CASE("Every excursion's value holds and a step beyond it does not", "[workspace][excursions]") {
  Params p = flightsim::params::default_params();
  p.limits->base_joint_angle = 0.9;
  p.limits->platform_joint_angle = 0.9;
  p.limits->leg_diameter = 0.05;
  p.limits->max_condition = 40.0;
  const ws::Limits limits(p);
  const auto excursions = ws::single_dof_excursions(limits, 0.02);
  for (int j = 0; j < 6; ++j) {
    for (const ws::Excursion* e :
         {&excursions[static_cast<std::size_t>(j)].min, &excursions[static_cast<std::size_t>(j)].max}) {
      INFO("q" << j + 1 << " " << e->value << " stopped by " << e->limit);
      Vec6 pose = Vec6::Zero();
      pose[j] = e->value;
      CHECK(limits.smallest(pose).margin >= 0.0);
      if (e->index < 0) continue;
      pose[j] = e->value + std::copysign(ws::kExcursionTolerance, e->value);
      // The stopping limit itself is violated there (by name it may tie with a symmetric leg's).
      CHECK(limits.margins(pose)[static_cast<std::size_t>(e->index)] < 0.0);
      CHECK(limits.describe({0.0, e->index}, pose) == e->limit);
    }
  }
}

TEST_CASE("Bad excursion inputs are refused with a message", "[workspace][excursions]") {
  const ws::Limits limits(flightsim::params::default_params());
  for (const double bad : {0.0, -0.01, std::numeric_limits<double>::infinity(), std::nan("")}) {
    CHECK_THROWS_AS(ws::single_dof_excursions(limits, bad), flightsim::params::InputError);
  }
  CHECK_THROWS_WITH(ws::single_dof_excursions(limits, -0.01),
                    Catch::Contains("resolution") && Catch::Contains("-0.01"));
  // A stroke that home itself violates: no excursion, the message names the leg.
  Params p = flightsim::params::default_params();
  p.limits = flightsim::params::LegLimits{1.2, 1.4};
  CHECK_THROWS_AS(ws::single_dof_excursions(ws::Limits(p), 0.01), ws::HomeOutsideLimits);
  CHECK_THROWS_WITH(ws::single_dof_excursions(ws::Limits(p), 0.01), Catch::Contains("at leg_min"));
}
