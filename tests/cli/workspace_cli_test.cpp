// Tests - `flightsim workspace` in process: its files and printed report, and exit statuses 2 and 3
// with the culprit named.
#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "params/params.h"
#include "support/temp_dir.h"

namespace flightsim {
namespace {

using test::run_flightsim;

std::string machine_file(const test::TempDir& dir, const std::string& name,
                         const std::optional<params::LegLimits>& limits) {
  params::Params p = params::default_params();
  p.limits = limits;
  return dir.write(name, params::to_json_text(p));
}

TEST_CASE("workspace writes workspace.json, report.md and prints the report", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli");
  const std::string out = (dir.path() / "ws").string();
  const test::CliRun run = run_flightsim({"workspace", "--out", out, "--resolution", "9", "--no-plots"});
  INFO(run.err);
  REQUIRE(run.exit_status == 0);
  CHECK_THAT(run.out, Catch::Contains("# Workspace datasheet (parameters: built-in defaults)"));
  CHECK(test::read_text(dir.path() / "ws" / "report.md") == run.out);
  const auto j = nlohmann::json::parse(test::read_text(dir.path() / "ws" / "workspace.json"));
  CHECK(j.at("resolution") == 9);
  CHECK(j.at("translation_volume").get<double>() > 0);
  CHECK(j.at("orientation_volume").get<double>() > 0);
  CHECK(j.at("excursions").size() == 6);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "ws" / "translation_slices.gp"));
}

TEST_CASE("workspace --progress draws the bar on the error stream", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli-progress");
  const test::CliRun run =
      run_flightsim({"workspace", "--out", dir.path().string(), "--resolution", "5", "--no-plots", "--progress"});
  REQUIRE(run.exit_status == 0);
  CHECK_THAT(run.err, Catch::Contains("translation workspace"));
  CHECK_THAT(run.err, Catch::Contains("100%"));
}

TEST_CASE("workspace exits 2 for a file without leg limits, saying so", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli-nolimits");
  const std::string file = machine_file(dir, "free.json", std::nullopt);
  const test::CliRun run = run_flightsim({"workspace", "--config", file, "--out", dir.path().string()});
  CHECK(run.exit_status == 2);
  CHECK_THAT(run.err, Catch::Contains("free.json"));
  CHECK_THAT(run.err, Catch::Contains("leg_min and leg_max"));
  CHECK(run.out.empty());
}

TEST_CASE("workspace exits 2 for a bad --resolution, --attitude or --position", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli-bad");
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--resolution", "4"},
                                              {"--resolution", "20.5"},
                                              {"--resolution", "x"},
                                              {"--attitude", "0,0"},
                                              {"--position", "0,0,nan"}}) {
    std::vector<std::string> arguments{"workspace", "--out", dir.path().string()};
    arguments.insert(arguments.end(), bad.begin(), bad.end());
    const test::CliRun run = run_flightsim(arguments);
    INFO(bad[0] << " " << bad[1]);
    CHECK(run.exit_status == 2);
    CHECK_THAT(run.err, Catch::Contains(bad[0]));
  }
}

TEST_CASE("workspace exits 3 when home violates a limit, naming it", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli-home");
  // Home leg length is 1.1427 m (MODEL.md): a stroke from 1.2 m excludes home.
  const std::string file = machine_file(dir, "short.json", params::LegLimits(1.2, 1.5));
  const test::CliRun run = run_flightsim({"workspace", "--config", file, "--out", dir.path().string()});
  CHECK(run.exit_status == 3);
  CHECK_THAT(run.err, Catch::Contains("home"));
  CHECK_THAT(run.err, Catch::Contains("at leg_min"));
  CHECK(run.out.empty());
}

TEST_CASE("workspace exits 3 when the seed at --attitude violates a limit, naming it", "[workspace][cli]") {
  const test::TempDir dir("workspace-cli-attitude");
  const test::CliRun run = run_flightsim({"workspace", "--attitude", "0,0,1.5", "--out", dir.path().string()});
  CHECK(run.exit_status == 3);
  CHECK_THAT(run.err, Catch::Contains("--attitude"));
  CHECK_THAT(run.err, Catch::Contains("leg "));
}

}  // namespace
}  // namespace flightsim
