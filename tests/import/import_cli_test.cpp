// `flightsim import genhexkins` in process: the printed file parses to the imported machine, --out
// writes the same bytes, and every bad input exits 2 naming the culprit.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "cli/cli_run.h"
#include "params/params.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/import/genhexkins_convention.h"
#include "runtime/import/genhexkins_hal.h"
#include "support/temp_dir.h"

namespace {

namespace import = flightsim::import;
namespace params = flightsim::params;
using flightsim::test::run_flightsim;

std::string fixture() { return std::string(FLIGHTSIM_EXAMPLES) + "/linuxcnc_default.hal"; }

}  // namespace

TEST_CASE("import genhexkins prints a kinematics-only file of the scaled joints", "[import][cli]") {
  const auto run = run_flightsim({"import", "genhexkins", fixture(), "--scale", "0.001", "--home-height", "0.03"});
  CAPTURE(run.err);
  REQUIRE(run.exit_status == flightsim::cli::kExitOk);
  CHECK(run.err.empty());
  const params::Params machine = params::parse_params(run.out, "stdout");
  const auto joints = import::load_genhexkins_hal_file(fixture());
  CHECK(machine == import::genhexkins_machine(joints, 0.001, 0.03));
  CHECK(machine.base_hinges[3][1] == -26.5 * 0.001);
  CHECK(machine.platform_hinges[2][0] == 10.459 * 0.001);
  CHECK(machine.h == 0.03);
  CHECK_FALSE(machine.platform);
  CHECK(machine.rings.empty());
  CHECK_FALSE(machine.limits);
}

TEST_CASE("import genhexkins maps base-n / platform-n to the hinge axes, normalised", "[import][cli][axes]") {
  const flightsim::test::TempDir dir("import-axes");
  std::string text = flightsim::test::read_text(fixture());
  for (int strut = 0; strut < 6; ++strut) {
    // LinuxCNC's default axes: the base ones tilted 45° (written to six digits), the platform ones level.
    text += fmt::format(
        "setp genhexkins.base-n.{0}.x 0.0\nsetp genhexkins.base-n.{0}.y 0.707107\n"
        "setp genhexkins.base-n.{0}.z 0.707107\n",
        strut);
    text += fmt::format(
        "setp genhexkins.platform-n.{0}.x -2\nsetp genhexkins.platform-n.{0}.y 0\n"
        "setp genhexkins.platform-n.{0}.z 0\n",
        strut);
  }
  const auto run =
      run_flightsim({"import", "genhexkins", dir.write("axes.hal", text), "--scale", "0.001", "--home-height", "0.03"});
  CAPTURE(run.err);
  REQUIRE(run.exit_status == flightsim::cli::kExitOk);
  const params::Params machine = params::parse_params(run.out, "stdout");
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(machine.base_hinge_axes[i][0] == 0.0);
    CHECK(machine.base_hinge_axes[i][1] == Approx(std::sqrt(0.5)).epsilon(1e-15));
    CHECK(machine.base_hinge_axes[i][2] == Approx(std::sqrt(0.5)).epsilon(1e-15));
    CHECK(machine.platform_hinge_axes[i] == params::Point3{-1, 0, 0});
  }
  // The joints are imported as without the axes.
  const params::Params plain = import::genhexkins_machine(import::load_genhexkins_hal_file(fixture()), 0.001, 0.03);
  CHECK(machine.base_hinges == plain.base_hinges);
  CHECK(machine.platform_hinges == plain.platform_hinges);
  CHECK(plain.base_hinge_axes == params::kDefaultBaseHingeAxes);
}

TEST_CASE("import genhexkins --out writes the file it would print", "[import][cli]") {
  const flightsim::test::TempDir dir("import-out");
  const std::string out = (dir.path() / "machine.json").string();
  const std::vector<std::string> command{"import", "genhexkins",    fixture(), "--scale",
                                         "0.0254", "--home-height", "0.508"};
  const auto printed = run_flightsim(command);
  auto with_out = command;
  with_out.insert(with_out.end(), {"--out", out});
  const auto written = run_flightsim(with_out);
  REQUIRE(written.exit_status == flightsim::cli::kExitOk);
  CHECK(written.out.empty());
  CHECK(written.err == fmt::format("flightsim import genhexkins: wrote {}\n", out));
  CHECK(flightsim::test::read_text(out) == printed.out);
}

TEST_CASE("import genhexkins rejects bad input with exit 2 naming the culprit", "[import][cli]") {
  const flightsim::test::TempDir dir("import-bad");
  const std::string good = flightsim::test::read_text(fixture());
  const auto expect_bad = [](const std::vector<std::string>& arguments, const std::string& message) {
    const auto run = run_flightsim(arguments);
    CAPTURE(arguments, run.err);
    CHECK(run.exit_status == flightsim::cli::kExitBadInput);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::Contains(message));
  };
  const auto import_of = [](const std::string& file, const std::string& scale = "0.0254",
                            const std::string& height = "0.508") {
    return std::vector<std::string>{"import", "genhexkins", file, "--scale", scale, "--home-height", height};
  };
  expect_bad(import_of(fixture(), "0"), "--scale: must be positive, got 0");
  expect_bad(import_of(fixture(), "0.0254", "-1"), "--home-height: must be positive, got -1");
  expect_bad(import_of(fixture(), "mm"), "--scale");
  expect_bad({"import", "genhexkins", fixture(), "--scale", "0.001"}, "--home-height is required");
  expect_bad({"import", "urdf", fixture()}, "FORMAT: urdf not in {genhexkins}");
  expect_bad(import_of((dir.path() / "absent.hal").string()), "absent.hal: cannot open the HAL file");
  std::string missing = good;
  missing.erase(missing.find("setp genhexkins.platform.4.y"),
                std::string("setp genhexkins.platform.4.y  -6.616\n").size());
  expect_bad(import_of(dir.write("missing.hal", missing)), "missing.hal: missing genhexkins.platform.4.y");
  // Platform joints straight above the base joints: every leg vertical at home, so the platform can
  // turn about z without changing a length: the parser's home-singularity check refuses it.
  std::string vertical;
  for (int strut = 0; strut < 6; ++strut) {
    const double x = 20.0 * std::cos(strut * 1.0472), y = 20.0 * std::sin(strut * 1.0472);
    for (const char* body : {"base", "platform"})
      vertical +=
          fmt::format("setp genhexkins.{0}.{1}.x {2}\nsetp genhexkins.{0}.{1}.y {3}\nsetp genhexkins.{0}.{1}.z 0\n",
                      body, strut, x, y);
  }
  expect_bad(import_of(dir.write("vertical.hal", vertical)), "the parameter file imported from");
}
