// The workspace keys of a parameter file: the optional limits and the hinge mounting axes (MODEL.md
// "Workspace"), their defaults, validation messages and round trip.
#include <cmath>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "params/param_file_cases.h"
#include "params/params.h"

using flightsim::params::Params;
using flightsim::params::Point3;
using flightsim::test_support::check_rejected;
using flightsim::test_support::kSource;
using flightsim::test_support::mutated;
using flightsim::test_support::parse;
using Json = nlohmann::ordered_json;

namespace {

Json six(const Json& vector) { return Json::array({vector, vector, vector, vector, vector, vector}); }

}  // namespace

TEST_CASE("Without workspace keys no optional limit is stated and the hinge axes are +Z / -Z", "[params][workspace]") {
  const Params p = parse(flightsim::test_support::example_file());
  REQUIRE(p.limits.has_value());
  CHECK_FALSE(p.limits->base_joint_angle);
  CHECK_FALSE(p.limits->platform_joint_angle);
  CHECK_FALSE(p.limits->leg_diameter);
  CHECK_FALSE(p.limits->max_condition);
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(p.base_hinge_axes[i] == Point3{0, 0, 1});
    CHECK(p.platform_hinge_axes[i] == Point3{0, 0, -1});
  }
  CHECK(flightsim::params::default_params().base_hinge_axes == p.base_hinge_axes);
  CHECK(flightsim::params::default_params().platform_hinge_axes == p.platform_hinge_axes);
}

TEST_CASE("The optional limits are read as stated", "[params][workspace]") {
  const Params p = parse(mutated([](Json& f) {
    f["limits"]["base_joint_angle"] = 0.7;
    f["limits"]["platform_joint_angle"] = 1.1;
    f["limits"]["leg_diameter"] = 0.08;
    f["limits"]["max_condition"] = 50;
  }));
  CHECK(p.limits->base_joint_angle == 0.7);
  CHECK(p.limits->platform_joint_angle == 1.1);
  CHECK(p.limits->leg_diameter == 0.08);
  CHECK(p.limits->max_condition == 50.0);
  // One stated limit leaves the others unstated.
  const Params only_diameter = parse(mutated([](Json& f) { f["limits"]["leg_diameter"] = 0.05; }));
  CHECK(only_diameter.limits->leg_diameter == 0.05);
  CHECK_FALSE(only_diameter.limits->base_joint_angle);
  CHECK_FALSE(only_diameter.limits->max_condition);
}

TEST_CASE("Optional limits outside their ranges are rejected naming the key", "[params][workspace]") {
  const auto with = [](const char* key, double value) {
    return mutated([key, value](Json& f) { f["limits"][key] = value; });
  };
  check_rejected(with("base_joint_angle", 0.0), "limits.base_joint_angle", "strictly between 0 and π rad, got 0 rad");
  check_rejected(with("base_joint_angle", -0.2), "limits.base_joint_angle", "got -0.2 rad");
  check_rejected(with("platform_joint_angle", 4.0), "limits.platform_joint_angle", "strictly between 0 and π");
  // π itself (its nearest double lies below π, the next double above it) is outside the open interval.
  check_rejected(with("platform_joint_angle", std::nextafter(std::numbers::pi, 4.0)), "limits.platform_joint_angle",
                 "strictly between 0 and π");
  check_rejected(with("leg_diameter", 0.0), "limits.leg_diameter", "must be positive, got 0 m");
  check_rejected(with("leg_diameter", -0.01), "limits.leg_diameter", "must be positive");
  check_rejected(with("max_condition", 1.0), "limits.max_condition", "must be greater than 1, got 1");
  check_rejected(with("max_condition", 0.5), "limits.max_condition", "got 0.5");
  check_rejected(mutated([](Json& f) { f["limits"]["leg_diameter"] = "thin"; }), "limits.leg_diameter",
                 "expected a number, got string");
  check_rejected(mutated([](Json& f) { f["limits"]["leg_radius"] = 0.1; }), "limits.leg_radius", "unknown key");
  // The stroke stays required inside "limits".
  check_rejected(mutated([](Json& f) {
                   f["limits"] = Json::object();
                   f["limits"]["max_condition"] = 10;
                 }),
                 "limits.leg_min", "missing key");
  CHECK(parse(with("base_joint_angle", 3.14)).limits->base_joint_angle == 3.14);
}

TEST_CASE("Hinge axes are six axes each, normalised like ring axes", "[params][workspace]") {
  const Params p = parse(mutated([](Json& f) {
    f["geometry"]["base_hinge_axes"] = six(Json::array({0, 3, 4}));
    f["geometry"]["platform_hinge_axes"] = Json::array({"x", "y", "z", Json::array({0, 0, -2}), "z", "z"});
  }));
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(p.base_hinge_axes[i][0] == 0.0);
    CHECK(p.base_hinge_axes[i][1] == Approx(0.6).epsilon(1e-15));
    CHECK(p.base_hinge_axes[i][2] == Approx(0.8).epsilon(1e-15));
  }
  CHECK(p.platform_hinge_axes[0] == Point3{1, 0, 0});
  CHECK(p.platform_hinge_axes[1] == Point3{0, 1, 0});
  CHECK(p.platform_hinge_axes[3] == Point3{0, 0, -1});
  // The point form of the geometry takes them too.
  const Params points = parse(mutated([](Json& f) {
    const Params hexagon = parse(flightsim::test_support::example_file());
    f["geometry"] = Json::object();
    f["geometry"]["h"] = hexagon.h;
    f["geometry"]["base_hinges"] = Json(hexagon.base_hinges);
    f["geometry"]["platform_hinges"] = Json(hexagon.platform_hinges);
    f["geometry"]["platform_hinge_axes"] = six(Json::array({0, 0, 1}));
  }));
  CHECK(points.platform_hinge_axes[5] == Point3{0, 0, 1});
  CHECK(points.base_hinge_axes[5] == Point3{0, 0, 1});
}

TEST_CASE("Bad hinge axes are rejected naming the axis", "[params][workspace]") {
  Json five = mutated([](Json& f) {
    Json axes = six(Json::array({0, 0, 1}));
    axes.erase(axes.begin());
    f["geometry"]["base_hinge_axes"] = axes;
  });
  check_rejected(five, "geometry.base_hinge_axes", "expected an array of 6 points [x, y, z], got 5 elements");
  check_rejected(mutated([](Json& f) {
                   Json axes = six(Json::array({0, 0, -1}));
                   axes[2] = Json::array({0, 0, 0});
                   f["geometry"]["platform_hinge_axes"] = axes;
                 }),
                 "geometry.platform_hinge_axes[2]", "non-zero vector");
  check_rejected(mutated([](Json& f) {
                   Json axes = six(Json::array({0, 0, 1}));
                   axes[4] = "w";
                   f["geometry"]["base_hinge_axes"] = axes;
                 }),
                 "geometry.base_hinge_axes[4]", "expected \"x\", \"y\", \"z\" or [x, y, z]");
  check_rejected(mutated([](Json& f) {
                   Json axes = six(Json::array({0, 0, 1}));
                   axes[1] = Json::array({0, 1});
                   f["geometry"]["base_hinge_axes"] = axes;
                 }),
                 "geometry.base_hinge_axes[1]", "expected an array of 3 numbers, got 2 elements");
}

TEST_CASE("to_json_text round-trips the workspace keys exactly", "[params][workspace]") {
  Params p = flightsim::params::default_params();
  SECTION("every optional limit") {
    p.limits->base_joint_angle = std::numbers::pi / 3;
    p.limits->platform_joint_angle = 1.0 / 3.0;
    p.limits->leg_diameter = 0.1 + 0.2;
    p.limits->max_condition = 1.0 + 1e-15;
  }
  SECTION("one optional limit") { p.limits->leg_diameter = 0.07; }
  SECTION("tilted hinge axes, hexagon form") {
    const double norm = std::sqrt(0.1 * 0.1 + 0.2 * 0.2 + 1.0);
    p.base_hinge_axes[3] = {0.1 / norm, -0.2 / norm, 1.0 / norm};
    p.platform_hinge_axes[0] = {0.0, 0.0, 1.0};
  }
  SECTION("tilted hinge axes, point form") {
    p.hexagon.reset();
    p.platform_hinge_axes[5] = {0.6, 0.0, -0.8};
  }
  const std::string text = flightsim::params::to_json_text(p);
  INFO(text);
  CHECK(flightsim::params::parse_params(text, kSource) == p);
}

TEST_CASE("A file without workspace keys is written without them", "[params][workspace]") {
  const std::string text = flightsim::params::to_json_text(flightsim::params::default_params());
  CHECK(text.find("hinge_axes") == std::string::npos);
  CHECK(text.find("joint_angle") == std::string::npos);
  CHECK(text.find("leg_diameter") == std::string::npos);
}
