// Parameter-file test cases: INTERFACE.md's example file, mutated per case, and the rejection check
// (message "test.json: <key>: ...<reason>...").
#pragma once

#include <functional>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "params/params.h"

namespace flightsim::test_support {

using flightsim::params::InputError;
using flightsim::params::Params;
using Json = nlohmann::ordered_json;

inline constexpr const char* kSource = "test.json";

// INTERFACE.md's example file, mutated by each case.
inline Json example_file() {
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

inline Json mutated(const std::function<void(Json&)>& change) {
  Json file = example_file();
  change(file);
  return file;
}

// Expects `text` to be rejected with a message "test.json: <key>: ...<reason>...".
inline void check_rejected(const std::string& text, const std::string& key, const std::string& reason) {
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

inline void check_rejected(const Json& file, const std::string& key, const std::string& reason) {
  check_rejected(file.dump(), key, reason);
}

inline Params parse(const Json& file) { return flightsim::params::parse_params(file.dump(), kSource); }

}  // namespace flightsim::test_support
