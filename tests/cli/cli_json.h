// Tests - vectors to and from the CLI's text: comma-joined arguments, printed JSON arrays, and one
// command that must succeed, parsed.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "runtime/cli/exit_codes.h"

namespace flightsim::test {

/// "v1,v2,...", each at round-trip precision (fmt's {}).
inline std::string join(const Eigen::VectorXd& values) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i) text += fmt::format("{}{}", i == 0 ? "" : ",", values[i]);
  return text;
}

/// A printed JSON array of numbers.
inline Eigen::VectorXd to_vector(const nlohmann::json& array) {
  const auto values = array.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

/// Runs one command that must succeed (exit 0, nothing on stderr) and returns its parsed stdout.
inline nlohmann::json check_success(const std::vector<std::string>& arguments) {
  const CliRun result = run_flightsim(arguments);
  CAPTURE(arguments, result.out, result.err);
  REQUIRE(result.exit_status == cli::kExitOk);
  REQUIRE(result.err.empty());
  return nlohmann::json::parse(result.out);
}

}  // namespace flightsim::test
