// LinuxCNC's own default genhexkins machine (examples/linuxcnc_default.hal, the numbers of its
// genhexkins.h), imported: every pose gives the leg lengths of genhexkins' published formula, through
// both engines, and `flightsim fk` recovers the pose from them (coincident base joints: a 3-6 platform).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "import/genhexkins_formula.h"
#include "params/params.h"
#include "runtime/cli/commands.h"
#include "runtime/engine/solver.h"
#include "runtime/import/genhexkins_convention.h"
#include "runtime/import/genhexkins_hal.h"
#include "support/temp_dir.h"

namespace {

namespace import = flightsim::import;
namespace params = flightsim::params;
using flightsim::Engine;
using flightsim::Solver;
using params::Vec6;

constexpr std::uint64_t kSeed = 2024;
constexpr int kSamples = 40;
constexpr double kScale = 0.0254;  // genhexkins.h states no unit: read as inches
constexpr double kHome = 0.508;    // 20 in: legs of about 0.76 m at home
// Both sides evaluate |p + R a − b| (|·| about 1 m, every term below 1 m) in different operation
// orders, plus the scaling of each coordinate: a few eps of 1 m each.
constexpr double kLegTolerance = 1e-14;

std::string fixture() { return std::string(FLIGHTSIM_EXAMPLES) + "/linuxcnc_default.hal"; }

// Poses a few cm and degrees from home, well inside the machine's assembly mode.
Vec6 random_pose(std::mt19937_64& generator) {
  std::uniform_real_distribution<double> position(-0.05, 0.05);
  std::uniform_real_distribution<double> angle(-0.15, 0.15);
  return (Vec6() << position(generator), position(generator), position(generator), angle(generator), angle(generator),
          angle(generator))
      .finished();
}

std::string join(const Vec6& values) {
  return fmt::format("{},{},{},{},{},{}", values[0], values[1], values[2], values[3], values[4], values[5]);
}

}  // namespace

TEST_CASE("LinuxCNC's default machine gives genhexkins' own leg lengths through both engines", "[import]") {
  const import::GenhexkinsJoints joints = import::load_genhexkins_hal_file(fixture());
  const params::Params machine =
      params::parse_params(params::to_json_text(import::genhexkins_machine(joints, kScale, kHome)), "imported");
  for (const Engine engine : {Engine::Generated, Engine::Reference}) {
    const Solver solver(machine, engine);
    std::mt19937_64 generator(kSeed);
    for (int sample = 0; sample < kSamples; ++sample) {
      const Vec6 q = random_pose(generator);
      const import::GenhexkinsPose pose = import::genhexkins_pose(q, kScale, kHome);
      const Vec6 expected = kScale * flightsim::test::genhexkins_strut_lengths(joints, pose.position, pose.abc_degrees);
      const Vec6 legs = solver.leg_lengths(q);
      CAPTURE(engine == Engine::Generated, kSeed, sample, q.transpose(), legs.transpose(), expected.transpose());
      CHECK((legs - expected).cwiseAbs().maxCoeff() <= kLegTolerance);
    }
  }
}

TEST_CASE("flightsim fk recovers the pose from genhexkins' leg lengths on LinuxCNC's default machine", "[import]") {
  const flightsim::test::TempDir dir("import-linuxcnc-fk");
  const std::string config = (dir.path() / "linuxcnc.json").string();
  const auto imported =
      flightsim::test::run_flightsim({"import", "genhexkins", fixture(), "--scale", fmt::format("{}", kScale),
                                      "--home-height", fmt::format("{}", kHome), "--out", config});
  REQUIRE(imported.exit_status == 0);
  const import::GenhexkinsJoints joints = import::load_genhexkins_hal_file(fixture());
  const Solver solver(params::load_params_file(config), Engine::Reference);
  std::mt19937_64 generator(kSeed + 1);
  for (int sample = 0; sample < kSamples; ++sample) {
    const Vec6 q = random_pose(generator);
    const import::GenhexkinsPose pose = import::genhexkins_pose(q, kScale, kHome);
    const Vec6 legs = kScale * flightsim::test::genhexkins_strut_lengths(joints, pose.position, pose.abc_degrees);
    for (const char* engine : {"generated", "reference"}) {
      const auto run =
          flightsim::test::run_flightsim({"fk", "--config", config, "--legs", join(legs), "--engine", engine});
      CAPTURE(engine, kSeed + 1, sample, q.transpose(), run.out, run.err);
      REQUIRE(run.exit_status == 0);
      const auto json = nlohmann::json::parse(run.out);
      const std::vector<double> found = json.at("pose").get<std::vector<double>>();
      const Vec6 recovered = Eigen::Map<const Vec6>(found.data());
      // |Δq| <= |J⁻¹| |ΔL|: ΔL is fk's residual (at most kFkTolerance per leg) plus the leg lengths'
      // own rounding (kLegTolerance); doubled for the Newton step's own rounding.
      const double inverse_norm = 1.0 / Eigen::JacobiSVD<params::Mat6>(solver.leg_jacobian(q)).singularValues()[5];
      const double bound = 2.0 * inverse_norm * std::sqrt(6.0) * (flightsim::cli::kFkTolerance + kLegTolerance);
      CAPTURE(recovered.transpose(), inverse_norm, bound);
      CHECK((recovered - q).cwiseAbs().maxCoeff() <= bound);
    }
  }
}
