// Tests - `flightsim simulate --dynamics forward` end to end: the built CLI run as a program.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "runtime/io/run_program.h"
#include "runtime/output/trajectory_csv.h"
#include "support/csv_reader.h"
#include "support/temp_dir.h"

namespace flightsim {
namespace {

// Exit statuses of INTERFACE.md.
constexpr int kOk = 0;
constexpr int kBadInput = 2;

ProgramResult flightsim(const test::TempDir& dir, std::vector<std::string> arguments) {
  return run_program(FLIGHTSIM_CLI, arguments, dir.path().string());
}

void check_rejected(const test::TempDir& dir, const std::vector<std::string>& arguments, const std::string& message) {
  const ProgramResult r = flightsim(dir, arguments);
  INFO(r.output);
  CHECK(r.exit_code == kBadInput);
  CHECK_THAT(r.output, Catch::Matchers::Contains(message));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out"));
}

}  // namespace

TEST_CASE("simulate --dynamics forward --perturb writes the CSV with the error columns",
          "[simulation][closed-loop][cli]") {
  const test::TempDir dir("forward-cli");
  const ProgramResult r = flightsim(dir, {"simulate", "--dynamics", "forward", "--duration", "2", "--perturb",
                                          "0.01,0,0,0,0,0,0.05,0,0", "--no-plots", "--out", "out"});
  INFO(r.output);
  REQUIRE(r.exit_code == kOk);
  const test::CsvTable table = test::parse_csv(test::read_text(dir.path() / "out" / "trajectory.csv"));
  CHECK(table.header == trajectory_csv_header(CsvColumns::WithTrackingErrors));
  REQUIRE(table.rows.size() == 201);
  CHECK(table.rows.front()[kCsvColumnError - 1] == Approx(-0.01));  // e1 = q_ref − q at t = 0
  CHECK(table.rows.front()[kCsvColumnError + 5] == Approx(-0.05));  // e7
  CHECK_THAT(r.output, Catch::Matchers::Contains("## Tracking"));
}

TEST_CASE("simulate --help states the tracking law", "[simulation][closed-loop][cli]") {
  const test::TempDir dir("forward-cli-help");
  const ProgramResult r = flightsim(dir, {"simulate", "--help"});
  CHECK(r.exit_code == kOk);
  CHECK_THAT(r.output, Catch::Matchers::Contains("--dynamics") &&
                           Catch::Matchers::Contains("q''* = q''_ref + Kd (q'_ref - q') + Kp (q_ref - q)"));
}

TEST_CASE("Bad forward-dynamics options exit 2 naming the option", "[simulation][closed-loop][cli]") {
  const test::TempDir dir("forward-cli-bad");
  const std::vector<std::string> forward{"simulate", "--dynamics", "forward", "--duration",
                                         "1",        "--no-plots", "--out",   "out"};
  auto with = [&forward](std::vector<std::string> extra) {
    std::vector<std::string> arguments = forward;
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  };
  check_rejected(dir, with({"--kp=-5"}), "--kp: must be a finite number >= 0");
  check_rejected(dir, with({"--kp", "fast"}), "--kp: value 'fast' is not a number");
  check_rejected(dir, with({"--kd", "nan"}), "--kd");
  check_rejected(dir, with({"--substeps", "2.5"}), "--substeps: must be a whole number");
  check_rejected(dir, with({"--perturb", "0.1,0"}), "--perturb: expected 9");
  check_rejected(dir, with({"--kp", "1e6", "--kd", "2000", "--substeps", "1"}), "use --substeps 4 or more");
  check_rejected(dir, {"simulate", "--kp", "10", "--duration", "1", "--out", "out"},
                 "--kp: applies only to --dynamics forward");
  check_rejected(dir, {"simulate", "--dynamics", "sideways", "--out", "out"}, "--dynamics");
}

}  // namespace flightsim
