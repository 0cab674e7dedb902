// Parameter files: defaults, round trip, and one rejection per validation rule of INTERFACE.md.
#include "params/params.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "params/param_file_cases.h"

using flightsim::params::InputError;
using flightsim::params::Params;
using flightsim::test_support::check_rejected;
using flightsim::test_support::example_file;
using flightsim::test_support::kSource;
using flightsim::test_support::mutated;
using flightsim::test_support::parse;
using Json = nlohmann::ordered_json;

TEST_CASE("The committed default parameter file holds MODEL.md's defaults", "[params]") {
  const Params from_file = flightsim::params::load_params_file(FLIGHTSIM_DEFAULT_PARAMS_FILE);
  CHECK(from_file == flightsim::params::default_params());
  CHECK(parse(example_file()) == flightsim::params::default_params());
}

TEST_CASE("Default parameters are MODEL.md's table with limits 0.90/1.40", "[params]") {
  const Params p = flightsim::params::default_params();
  REQUIRE(p.hexagon.has_value());
  CHECK(*p.hexagon == flightsim::params::Hexagon{0.90, 0.20, 1.30, 0.25});
  CHECK(p.h == 1.00);
  CHECK(p.gravity == 9.80665);
  REQUIRE(p.platform.has_value());
  CHECK(p.platform->mass == 80.0);
  CHECK(p.platform->inertia == flightsim::params::InertiaEntries{12, 12, 22, 0, 0, 0});
  CHECK(p.platform->com_offset == flightsim::params::Point3{0, 0, 0});
  REQUIRE(p.rings.size() == 3);
  CHECK(p.rings[0].axis == flightsim::params::Point3{1, 0, 0});
  CHECK(p.rings[1].axis == flightsim::params::Point3{0, 1, 0});
  CHECK(p.rings[2].axis == flightsim::params::Point3{0, 0, 1});
  // The hexagon table of MODEL.md, e.g. b_1 = (k(n2 + 2 m2), n2/2, 0) with k = √3/6 (erratum 1).
  CHECK(p.base_hinges[0][0] == Approx(std::sqrt(3.0) / 6 * (1.30 + 2 * 0.25)).epsilon(1e-15));
  CHECK(p.base_hinges[0][1] == 0.65);
  CHECK(p.platform_hinges[2][1] == 0.45);
  CHECK(p.rings[0].name == "outer");
  CHECK(p.rings[2].mass == 100.0);
  CHECK(p.rings[1].inertia == flightsim::params::InertiaEntries{6, 7, 6, 0, 0, 0});
  REQUIRE(p.limits.has_value());
  CHECK(p.limits->leg_min == 0.90);
  CHECK(p.limits->leg_max == 1.40);
}

TEST_CASE("to_json_text round-trips every value exactly", "[params]") {
  Params p = flightsim::params::default_params();
  SECTION("defaults") {}
  SECTION("awkward numbers, off-diagonal inertia and a centre offset") {
    // 0.30000000000000004 needs 17 digits
    p = flightsim::params::with_hexagon(p, {0.1 + 0.2, 1.0 / 3.0, 1.30, 0.25});
    p.h = 1e-3 * 1234.5678901234567;
    p.gravity = 0.0;
    p.platform->inertia = {12.25, 13.0 / 7.0 + 11, 22, 0.8, -0.5, 0.3};
    p.center_offset = {0.02, -1.0 / 30.0, 0.15};
    p.rings[1].mass = 30.000000000000004;
  }
  SECTION("no limits") { p.limits.reset(); }
  SECTION("hinge points, off-centre masses, one ring about a tilted axis") {
    p.hexagon.reset();
    p.base_hinges[2] = {-0.7, 0.1, 0.05};
    p.platform_hinges[4] = {-0.2, -0.5 + 1e-17, -0.01};
    p.platform->com_offset = {0.01, 0.0, -0.2};
    p.rings.resize(1);
    const double norm = std::sqrt(0.3 * 0.3 + 0.7 * 0.7 + 1.1 * 1.1);
    p.rings[0].axis = {0.3 / norm, -0.7 / norm, 1.1 / norm};  // normalised, as the reader stores it
    p.rings[0].com_offset = {0.0, 0.3, 0.0};
  }
  SECTION("kinematics only, no turntable") {
    p.platform.reset();
    p.rings.clear();
  }
  const std::string text = flightsim::params::to_json_text(p);
  INFO(text);
  CHECK(flightsim::params::parse_params(text, kSource) == p);
}

TEST_CASE("Optional keys take their defaults", "[params]") {
  const Params p = parse(mutated([](Json& f) {
    f["turntable"].erase("center_offset");
    f.erase("limits");
  }));
  CHECK(p.center_offset == std::array<double, 3>{0, 0, 0});
  CHECK_FALSE(p.limits.has_value());
  const Params zero_g = parse(mutated([](Json& f) { f["gravity"] = 0; }));
  CHECK(zero_g.gravity == 0.0);
}

TEST_CASE("Text that is not JSON is rejected with its position", "[params]") {
  const std::string text = "{\n  \"gravity\": 9.8,,\n}";
  try {
    flightsim::params::parse_params(text, kSource);
    FAIL("accepted");
  } catch (const InputError& error) {
    const std::string message = error.what();
    INFO(message);
    CHECK(message.rfind("test.json: not JSON (line 2, column 18)", 0) == 0);
    CHECK(message.find("unexpected ','") != std::string::npos);
  }
  CHECK_THROWS_AS(flightsim::params::parse_params("", kSource), InputError);
  check_rejected(Json::array({1, 2}), "top level", "expected an object, got array");
}

TEST_CASE("A missing key is rejected by name", "[params]") {
  check_rejected(mutated([](Json& f) { f["geometry"].erase("h"); }), "geometry.h", "missing key");
  check_rejected(mutated([](Json& f) { f.erase("geometry"); }), "geometry", "missing key");
  check_rejected(mutated([](Json& f) { f["platform"].erase("mass"); }), "platform.mass", "missing key");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][2].erase("mass"); }), "turntable.rings[2].mass",
                 "missing key");
  check_rejected(mutated([](Json& f) { f["limits"].erase("leg_max"); }), "limits.leg_max", "missing key");
}

TEST_CASE("An unknown key is rejected by name", "[params]") {
  check_rejected(mutated([](Json& f) { f["geometry"]["n3"] = 1.0; }), "geometry.n3", "unknown key");
  check_rejected(mutated([](Json& f) { f["limit"] = f["limits"]; }), "limit", "unknown key");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][0]["color"] = "red"; }), "turntable.rings[0].color",
                 "unknown key");
}

TEST_CASE("A value of the wrong type is rejected", "[params]") {
  check_rejected(mutated([](Json& f) { f["gravity"] = "9.8"; }), "gravity", "expected a number, got string");
  check_rejected(mutated([](Json& f) { f["geometry"]["n1"] = true; }), "geometry.n1", "expected a number, got boolean");
  check_rejected(mutated([](Json& f) { f["geometry"] = 3; }), "geometry", "expected an object, got number");
  check_rejected(mutated([](Json& f) {
                   f["platform"]["inertia"] = {12, 12, 22, 0, 0};
                 }),
                 "platform.inertia", "expected an array of 6 numbers, got 5 elements");
  check_rejected(mutated([](Json& f) { f["platform"]["inertia"][4] = nullptr; }), "platform.inertia[4]",
                 "expected a number, got null");
  check_rejected(mutated([](Json& f) { f["turntable"]["center_offset"] = 0; }), "turntable.center_offset",
                 "expected an array of 3 numbers, got number");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][1]["name"] = 2; }), "turntable.rings[1].name",
                 "expected a string, got number");
}

TEST_CASE("A number that overflows a double is rejected as non-finite", "[params]") {
  std::string text = example_file().dump();
  SECTION("top-level value") {
    text.replace(text.find("9.80665"), 7, "1e400");
    check_rejected(text, "gravity", "not a finite number");
  }
  SECTION("array element") {
    text.replace(text.find("[12,12,22"), 9, "[12,12,-1e999");
    check_rejected(text, "platform.inertia[2]", "not a finite number");
  }
}

TEST_CASE("Non-positive lengths and masses are rejected", "[params]") {
  check_rejected(mutated([](Json& f) { f["geometry"]["n1"] = 0; }), "geometry.n1", "must be positive, got 0 m");
  check_rejected(mutated([](Json& f) { f["geometry"]["m1"] = -0.2; }), "geometry.m1", "must be positive");
  check_rejected(mutated([](Json& f) { f["geometry"]["n2"] = -1; }), "geometry.n2", "must be positive");
  check_rejected(mutated([](Json& f) { f["geometry"]["m2"] = 0; }), "geometry.m2", "must be positive");
  check_rejected(mutated([](Json& f) { f["geometry"]["h"] = 0; }), "geometry.h", "must be positive");
  check_rejected(mutated([](Json& f) { f["limits"]["leg_min"] = 0; }), "limits.leg_min", "must be positive");
  check_rejected(mutated([](Json& f) { f["limits"]["leg_max"] = -1.4; }), "limits.leg_max", "must be positive");
  check_rejected(mutated([](Json& f) { f["platform"]["mass"] = 0; }), "platform.mass", "must be positive, got 0 kg");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][1]["mass"] = -30; }), "turntable.rings[1].mass",
                 "must be positive");
}

TEST_CASE("Negative gravity is rejected", "[params]") {
  check_rejected(mutated([](Json& f) { f["gravity"] = -9.8; }), "gravity", "must not be negative");
}

TEST_CASE("An inertia that is not positive definite is rejected with its principal moments", "[params]") {
  SECTION("diagonal: the brief's example message") {
    const Json file = mutated([](Json& f) { f["turntable"]["rings"][1]["inertia"] = {6, -1, 7, 0, 0, 0}; });
    CHECK_THROWS_WITH(
        parse(file), "test.json: turntable.rings[1].inertia: not positive definite (principal moments 6, -1, 7 kg·m²)");
  }
  SECTION("positive diagonal, indefinite through an off-diagonal entry") {
    // [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has eigenvalues −1, 1, 3.
    check_rejected(mutated([](Json& f) { f["platform"]["inertia"] = {1, 1, 1, 2, 0, 0}; }), "platform.inertia",
                   "not positive definite");
  }
}

TEST_CASE("An inertia violating the triangle inequality is rejected, a flat plate is not", "[params]") {
  check_rejected(mutated([](Json& f) { f["platform"]["inertia"] = {1, 1, 3, 0, 0, 0}; }), "platform.inertia",
                 "violates the triangle inequality");
  check_rejected(mutated([](Json& f) { f["platform"]["inertia"] = {1, 1, 2 * (1 + 1e-9), 0, 0, 0}; }),
                 "platform.inertia", "violates the triangle inequality");
  CHECK_NOTHROW(parse(mutated([](Json& f) { f["platform"]["inertia"] = {1, 1, 2, 0, 0, 0}; })));
  // The plate diag(1, 1, 2) turned 30° about x: its entries are rounded, its eigenvalues computed, so
  // equality holds only to a few ulps; the relative 1e-12 slack must accept it.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const double iyy = c * c * 1 + s * s * 2, izz = s * s * 1 + c * c * 2, iyz = c * s * (1 - 2);
  CHECK_NOTHROW(parse(mutated([&](Json& f) { f["platform"]["inertia"] = {1, iyy, izz, 0, 0, iyz}; })));
}

TEST_CASE("Hexagons that make the home pose singular are rejected", "[params]") {
  // n1·n2 = m1·m2: the platform is a scaled copy of the base and nothing resists a yaw moment.
  check_rejected(mutated([](Json& f) { f["geometry"]["m2"] = 0.90 * 1.30 / 0.20; }), "geometry",
                 "the home pose is singular");
  check_rejected(mutated([](Json& f) { f["geometry"]["m2"] = 0.90 * 1.30 / 0.20; }), "geometry", "n1·n2 = m1·m2");
  CHECK_NOTHROW(parse(mutated([](Json& f) { f["geometry"]["m2"] = 5.0; })));
}

namespace {

/// The default machine's geometry written as hinge points (3 decimals, a valid 6-6 layout).
Json hinge_geometry() {
  return {{"h", 1.0},
          {"base_hinges",
           {{0.52, 0.65, 0},
            {0.303, 0.775, 0},
            {-0.823, 0.125, 0},
            {-0.823, -0.125, 0},
            {0.303, -0.775, 0},
            {0.52, -0.65, 0}}},
          {"platform_hinges",
           {{0.577, 0.1, 0},
            {-0.202, 0.55, 0},
            {-0.375, 0.45, 0},
            {-0.375, -0.45, 0},
            {-0.202, -0.55, 0},
            {0.577, -0.1, 0}}}};
}

}  // namespace

TEST_CASE("Hinge points are an alternative to the hexagons", "[params][general]") {
  const Params p = parse(mutated([](Json& f) { f["geometry"] = hinge_geometry(); }));
  CHECK_FALSE(p.hexagon.has_value());
  CHECK(p.base_hinges[1] == flightsim::params::Point3{0.303, 0.775, 0});
  CHECK(p.platform_hinges[5] == flightsim::params::Point3{0.577, -0.1, 0});
  check_rejected(mutated([](Json& f) { f["geometry"]["base_hinges"] = hinge_geometry()["base_hinges"]; }), "geometry",
                 "not both");
  check_rejected(mutated([](Json& f) {
                   f["geometry"] = hinge_geometry();
                   f["geometry"].erase("platform_hinges");
                 }),
                 "geometry.platform_hinges", "missing key");
  check_rejected(mutated([](Json& f) {
                   f["geometry"] = hinge_geometry();
                   f["geometry"]["base_hinges"].erase(5);
                 }),
                 "geometry.base_hinges", "expected an array of 6 points [x, y, z], got 5 elements");
  check_rejected(mutated([](Json& f) {
                   f["geometry"] = hinge_geometry();
                   f["geometry"]["platform_hinges"][3] = {1, 2};
                 }),
                 "geometry.platform_hinges[3]", "expected an array of 3 numbers");
  check_rejected(mutated([](Json& f) {
                   f["geometry"] = hinge_geometry();
                   f["geometry"]["platform_hinges"][3][2] = "up";
                 }),
                 "geometry.platform_hinges[3][2]", "expected a number, got string");
}

TEST_CASE("Coincident hinge points are valid when the home pose is regular, dependent legs are named",
          "[params][general]") {
  // A 6-3 layout: platform points pairwise coincident (legs 1-2, 3-4, 5-6 share a platform joint).
  CHECK_NOTHROW(parse(mutated([](Json& f) {
    f["geometry"] = hinge_geometry();
    f["geometry"]["platform_hinges"] = {{0.4, 0.3, 0},   {0.4, 0.3, 0},   {-0.46, 0.2, 0},
                                        {-0.46, 0.2, 0}, {0.06, -0.5, 0}, {0.06, -0.5, 0}};
  })));
  // Legs 1 and 2 on the same line (same base and platform points): their wrenches are equal.
  check_rejected(mutated([](Json& f) {
                   f["geometry"] = hinge_geometry();
                   f["geometry"]["base_hinges"][1] = f["geometry"]["base_hinges"][0];
                   f["geometry"]["platform_hinges"][1] = f["geometry"]["platform_hinges"][0];
                 }),
                 "geometry", "the wrenches of legs 1, 2 are linearly dependent");
}

TEST_CASE("A turntable has 0 to 3 rings with optional axes and mass-centre offsets", "[params][general]") {
  const Params none = parse(mutated([](Json& f) { f.erase("turntable"); }));
  CHECK(none.rings.empty());
  CHECK(none.coordinate_count() == 6);
  CHECK(parse(mutated([](Json& f) { f["turntable"]["rings"] = Json::array(); })).rings.empty());
  const Params two = parse(mutated([](Json& f) {
    f["turntable"]["rings"].erase(2);
    f["turntable"]["rings"][0]["axis"] = "z";
    f["turntable"]["rings"][1]["axis"] = {0, 3, 4};
    f["turntable"]["rings"][1]["com_offset"] = {0, 0, -0.25};
  }));
  REQUIRE(two.rings.size() == 2);
  CHECK(two.coordinate_count() == 8);
  CHECK(two.rings[0].axis == flightsim::params::Point3{0, 0, 1});
  CHECK(two.rings[1].axis == flightsim::params::Point3{0, 0.6, 0.8});
  CHECK(two.rings[1].com_offset == flightsim::params::Point3{0, 0, -0.25});
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"].push_back(f["turntable"]["rings"][0]); }),
                 "turntable.rings", "expected an array of 0 to 3 rings (outermost first), got 4 rings");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][2]["name"] = "outer"; }), "turntable.rings[2].name",
                 "already the name of ring 0");
  check_rejected(mutated([](Json& f) {
                   f["turntable"]["rings"][1]["axis"] = {0, 0, 0};
                 }),
                 "turntable.rings[1].axis", "non-zero");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][1]["axis"] = "w"; }), "turntable.rings[1].axis",
                 "expected \"x\", \"y\", \"z\" or [x, y, z], got \"w\"");
  check_rejected(mutated([](Json& f) {
                   f["turntable"]["rings"][0]["com_offset"] = {0, 1};
                 }),
                 "turntable.rings[0].com_offset", "expected an array of 3 numbers");
  check_rejected(mutated([](Json& f) {
                   f["platform"]["com_offset"] = {0, 0, "a"};
                 }),
                 "platform.com_offset[2]", "expected a number");
}

TEST_CASE("Without a platform the file describes kinematics only", "[params][general]") {
  const Params p = parse(mutated([](Json& f) {
    f.erase("platform");
    f.erase("gravity");
  }));
  CHECK_FALSE(p.platform.has_value());
  CHECK_THROWS_WITH(flightsim::params::require_platform(p, "id"),
                    Catch::Contains("id needs") && Catch::Contains("no \"platform\" key"));
  check_rejected(mutated([](Json& f) { f.erase("gravity"); }), "gravity", "missing key");
}

TEST_CASE("Leg limits need leg_min < leg_max", "[params]") {
  check_rejected(mutated([](Json& f) { f["limits"]["leg_min"] = 1.40; }), "limits",
                 "leg_min (1.4 m) must be less than leg_max (1.4 m)");
  check_rejected(mutated([](Json& f) { f["limits"]["leg_min"] = 1.5; }), "limits", "must be less than leg_max");
}

TEST_CASE("An unreadable parameter file is rejected by path", "[params]") {
  const std::string path = "/nonexistent-dir/params.json";
  CHECK_THROWS_WITH(flightsim::params::load_params_file(path), Catch::StartsWith(path + ": cannot open"));
}
