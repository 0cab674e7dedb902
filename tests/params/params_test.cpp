// Parameter files: defaults, round trip, and one rejection per validation rule of INTERFACE.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "params/params.h"

namespace {

using flightsim::params::InputError;
using flightsim::params::Params;
using Json = nlohmann::ordered_json;

constexpr const char* kSource = "test.json";

// INTERFACE.md's example file, mutated by each case.
Json example_file() {
  return Json::parse(R"({
    "geometry": { "n1": 0.90, "m1": 0.20, "n2": 1.30, "m2": 0.25, "h": 1.00 },
    "gravity": 9.80665,
    "platform": { "mass": 80.0, "inertia": [12, 12, 22, 0, 0, 0] },
    "turntable": {
      "center_offset": [0, 0, 0],
      "rings": [
        { "name": "outer",  "mass": 40.0,  "inertia": [9, 7, 7, 0, 0, 0] },
        { "name": "middle", "mass": 30.0,  "inertia": [6, 7, 6, 0, 0, 0] },
        { "name": "inner",  "mass": 100.0, "inertia": [14, 14, 10, 0, 0, 0] }
      ]
    },
    "limits": { "leg_min": 0.90, "leg_max": 1.40 }
  })");
}

Json mutated(const std::function<void(Json&)>& change) {
  Json file = example_file();
  change(file);
  return file;
}

// Expects `text` to be rejected with a message "test.json: <key>: ...<reason>...".
void check_rejected(const std::string& text, const std::string& key, const std::string& reason) {
  INFO("file text: " << text);
  INFO("expected key: " << key << ", reason containing: " << reason);
  try {
    flightsim::params::parse_params(text, kSource);
    FAIL("accepted");
  } catch (const InputError& error) {
    const std::string message = error.what();
    INFO("message: " << message);
    CHECK(message.rfind(std::string(kSource) + ": " + key + ": ", 0) == 0);
    CHECK(message.find(reason) != std::string::npos);
  }
}

void check_rejected(const Json& file, const std::string& key, const std::string& reason) {
  check_rejected(file.dump(), key, reason);
}

Params parse(const Json& file) { return flightsim::params::parse_params(file.dump(), kSource); }

}  // namespace

TEST_CASE("The committed default parameter file holds MODEL.md's defaults", "[params]") {
  const Params from_file = flightsim::params::load_params_file(FLIGHTSIM_DEFAULT_PARAMS_FILE);
  CHECK(from_file == flightsim::params::default_params());
  CHECK(parse(example_file()) == flightsim::params::default_params());
}

TEST_CASE("Default parameters are MODEL.md's table with limits 0.90/1.40", "[params]") {
  const Params p = flightsim::params::default_params();
  CHECK(p.n1 == 0.90);
  CHECK(p.m1 == 0.20);
  CHECK(p.n2 == 1.30);
  CHECK(p.m2 == 0.25);
  CHECK(p.h == 1.00);
  CHECK(p.gravity == 9.80665);
  CHECK(p.platform_mass == 80.0);
  CHECK(p.platform_inertia == flightsim::params::InertiaEntries{12, 12, 22, 0, 0, 0});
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
    p.n1 = 0.1 + 0.2;  // 0.30000000000000004 needs 17 digits
    p.m1 = 1.0 / 3.0;
    p.h = 1e-3 * 1234.5678901234567;
    p.gravity = 0.0;
    p.platform_inertia = {12.25, 13.0 / 7.0 + 11, 22, 0.8, -0.5, 0.3};
    p.center_offset = {0.02, -1.0 / 30.0, 0.15};
    p.rings[1].mass = 30.000000000000004;
  }
  SECTION("no limits") { p.limits.reset(); }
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
  check_rejected(mutated([](Json& f) { f.erase("platform"); }), "platform", "missing key");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][2].erase("mass"); }), "turntable.rings[2].mass",
                 "missing key");
  check_rejected(mutated([](Json& f) { f["limits"].erase("leg_max"); }), "limits.leg_max", "missing key");
}

TEST_CASE("An unknown key is rejected by name", "[params]") {
  check_rejected(mutated([](Json& f) { f["geometry"]["n3"] = 1.0; }), "geometry.n3", "unknown key");
  check_rejected(mutated([](Json& f) { f["limit"] = f["limits"]; }), "limit", "unknown key");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"][0]["color"] = "red"; }),
                 "turntable.rings[0].color", "unknown key");
}

TEST_CASE("A value of the wrong type is rejected", "[params]") {
  check_rejected(mutated([](Json& f) { f["gravity"] = "9.8"; }), "gravity", "expected a number, got string");
  check_rejected(mutated([](Json& f) { f["geometry"]["n1"] = true; }), "geometry.n1", "expected a number, got boolean");
  check_rejected(mutated([](Json& f) { f["geometry"] = 3; }), "geometry", "expected an object, got number");
  check_rejected(mutated([](Json& f) { f["platform"]["inertia"] = {12, 12, 22, 0, 0}; }), "platform.inertia",
                 "expected an array of 6 numbers, got 5 elements");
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
    CHECK_THROWS_WITH(parse(file),
                      "test.json: turntable.rings[1].inertia: not positive definite (principal moments 6, -1, 7 kg·m²)");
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
                 "degenerate hexagons");
  CHECK_NOTHROW(parse(mutated([](Json& f) { f["geometry"]["m2"] = 5.0; })));
}

TEST_CASE("Rings must be exactly outer, middle, inner in that order", "[params]") {
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"].erase(1); }), "turntable.rings",
                 "expected exactly three rings (outer, middle, inner), got 2 rings");
  check_rejected(mutated([](Json& f) { f["turntable"]["rings"].push_back(f["turntable"]["rings"][0]); }),
                 "turntable.rings", "got 4 rings");
  check_rejected(mutated([](Json& f) { std::swap(f["turntable"]["rings"][1], f["turntable"]["rings"][2]); }),
                 "turntable.rings[1].name", "expected \"middle\", got \"inner\"");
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
