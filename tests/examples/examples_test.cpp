// Every example of examples/ is a machine flightsim accepts: each .json parses (the parser's checks,
// a regular leg Jacobian at home included) and its home pose lies inside its leg limits; each .hal
// imports through `flightsim import genhexkins` into a file that parses.
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "cli/cli_run.h"
#include "params/params.h"
#include "runtime/engine/solver.h"

namespace {

namespace fs = std::filesystem;
namespace params = flightsim::params;

std::vector<fs::path> examples_with(const std::string& extension) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(FLIGHTSIM_EXAMPLES))
    if (entry.path().extension() == extension) files.push_back(entry.path());
  return files;
}

}  // namespace

TEST_CASE("every example parameter file parses and its home pose is inside its leg limits", "[examples]") {
  const auto files = examples_with(".json");
  CHECK(files.size() >= 3);  // the README's general 6-6, plain hexapod and two-axis cabin
  for (const fs::path& file : files) {
    CAPTURE(file);
    const params::Params machine = params::load_params_file(file.string());
    const flightsim::Solver solver(machine, flightsim::Engine::Reference);
    const params::Vec6 legs = solver.leg_lengths(params::Vec6::Zero());
    if (machine.limits) {
      CHECK(legs.minCoeff() > machine.limits->leg_min);
      CHECK(legs.maxCoeff() < machine.limits->leg_max);
    }
  }
}

TEST_CASE("every example HAL file imports into a parameter file that parses", "[examples]") {
  const auto files = examples_with(".hal");
  CHECK(files.size() >= 1);
  for (const fs::path& file : files) {
    const auto run = flightsim::test::run_flightsim(
        {"import", "genhexkins", file.string(), "--scale", "0.0254", "--home-height", "0.508"});
    CAPTURE(file, run.err);
    REQUIRE(run.exit_status == 0);
    CHECK_NOTHROW(params::parse_params(run.out, file.string()));
  }
}
