// In-process command-line cases of the flightsim CLI (runtime/cli/app.h): for each documented behaviour
// the exit status (INTERFACE.md: 0 ok, 2 bad input, 3 numerical failure), the JSON on stdout and the
// message on stderr. tests/cli/CMakeLists.txt keeps a few of them as runs of the built executable, to
// prove that the binary wires run_cli to the process (exit status, stdout, stderr).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli/cli_run.h"
#include "runtime/cli/app.h"
#include "runtime/cli/exit_codes.h"
#include "support/temp_dir.h"

namespace {

using flightsim::test::CliRun;

namespace cli = flightsim::cli;

const std::string kFixtures = FLIGHTSIM_CLI_FIXTURES;
const std::string kZeros6 = "0,0,0,0,0,0";
const std::string kZeros9 = "0,0,0,0,0,0,0,0,0";

// MODEL.md: home leg length 1.1427 m, static leg force 466.93 N; more digits from the closed form
// L = |(k(2n1+m1) - k(n2+2m2), (m1-n2)/2, h)| = 1.1427306477614632 m and
// F = (m0 + m_r) g0 L / (6 h) = 466.93164611958133 N. A leg length is a handful of roundings from the
// parameters (error ~1e-15 m), so 13 decimals must agree; a leg force goes through a 6x6 solve (error
// ~cond * eps * 467 N, well below 1e-10 N at home), so 9 decimals must agree.
const std::string kHomeLeg = R"(1\.1427306477614[0-9]*)";
const std::string kHomeForce = R"(466\.931646119[0-9]*)";
const std::string kNumber = R"(-?[0-9][0-9.e+-]*)";
// Bounds for results that must vanish. fk stops at a leg residual of 1e-12 m and dq ~ J^-1 dL with
// |J^-1| = O(1) at home, so the pose is below 1e-11. fd of id's own forces: Q is exact to
// ~eps * |J^T F| ~ 1e-12 and M(q) has eigenvalues of order 1..250, so qdd is below 1e-10 with a wide
// margin for conditioning. Static ring torques are sums of products with zero rates.
constexpr double kPoseTiny = 1e-11;
constexpr double kQddTiny = 1e-10;
constexpr double kTorqueTiny = 1e-10;

CliRun run(const std::vector<std::string>& arguments) { return flightsim::test::run_flightsim(arguments); }

bool matches(const std::string& text, const std::string& pattern) {
  return std::regex_search(text, std::regex(pattern, std::regex::ECMAScript));
}

std::string repeated(const std::string& element, int count) {
  std::string text = element;
  for (int i = 1; i < count; ++i) text += "," + element;
  return text;
}

// One command line: exit status, then stdout (a failure prints nothing there) and stderr patterns.
void check_case(const std::vector<std::string>& arguments, int exit_status, const std::string& stdout_pattern,
                const std::string& stderr_pattern = "") {
  const CliRun result = run(arguments);
  CAPTURE(arguments, result.exit_status, result.out, result.err, stdout_pattern, stderr_pattern);
  CHECK(result.exit_status == exit_status);
  if (exit_status != cli::kExitOk) CHECK(result.out.empty());
  if (!stdout_pattern.empty()) CHECK(matches(result.out, stdout_pattern));
  if (!stderr_pattern.empty()) CHECK(matches(result.err, stderr_pattern));
}

void check_failure(const std::vector<std::string>& arguments, int exit_status, const std::string& stderr_pattern) {
  check_case(arguments, exit_status, "", stderr_pattern);
}

// Runs a command that must succeed and returns its JSON.
nlohmann::json json_of(const std::vector<std::string>& arguments) {
  const CliRun result = run(arguments);
  CAPTURE(arguments, result.out, result.err);
  REQUIRE(result.exit_status == cli::kExitOk);
  return nlohmann::json::parse(result.out);
}

// The numbers of a JSON array as printed (round-trip precision), comma-separated, for the next command.
std::string printed(const nlohmann::json& array) {
  std::string text;
  for (const auto& value : array) text += (text.empty() ? "" : ",") + value.dump();
  return text;
}

void check_tiny(const nlohmann::json& values, double bound) {
  for (const auto& value : values.is_array() ? values : nlohmann::json::array({values})) {
    CAPTURE(value.dump(), bound);
    CHECK(std::abs(value.get<double>()) < bound);
  }
}

}  // namespace

TEST_CASE("ik and id at home give the home leg lengths and the static leg forces on both engines", "[cli]") {
  for (const std::string engine : {"generated", "reference"}) {
    CAPTURE(engine);
    check_case({"ik", "--pose", kZeros6, "--engine", engine}, cli::kExitOk,
               R"(^\{"L":\[)" + repeated(kHomeLeg, 6) + R"(\]\}\n$)");
    check_case({"id", "--q", kZeros9, "--qd", kZeros9, "--qdd", kZeros9, "--engine", engine}, cli::kExitOk,
               R"(^\{"F":\[)" + repeated(kHomeForce, 6) + R"(\],"M":\[)" + repeated(kNumber, 3) + R"(\]\}\n$)");
    check_tiny(json_of({"id", "--q", kZeros9, "--qd", kZeros9, "--qdd", kZeros9, "--engine", engine})["M"],
               kTorqueTiny);
  }
}

TEST_CASE("fk of ik's printed home legs and fd of id's printed static forces return home and rest", "[cli]") {
  const std::vector<std::pair<std::string, std::string>> engines{
      {"generated", "reference"}, {"reference", "generated"}, {"generated", "generated"}};
  for (const auto& [first, second] : engines) {
    CAPTURE(first, second);
    const nlohmann::json legs = json_of({"ik", "--pose", kZeros6, "--engine", first});
    const CliRun fk = run({"fk", "--legs", printed(legs["L"]), "--engine", second});
    CAPTURE(fk.out, fk.err);
    REQUIRE(fk.exit_status == cli::kExitOk);
    CHECK(matches(fk.out, R"(^\{"pose":\[)" + repeated(kNumber, 6) + R"(\],"iterations":[0-3],"residual":)" + kNumber +
                              R"(\}\n$)"));
    const nlohmann::json pose = nlohmann::json::parse(fk.out);
    check_tiny(pose["pose"], kPoseTiny);
    check_tiny(pose["residual"], kPoseTiny);

    const nlohmann::json efforts =
        json_of({"id", "--q", kZeros9, "--qd", kZeros9, "--qdd", kZeros9, "--engine", first});
    const CliRun fd = run({"fd", "--q", kZeros9, "--qd", kZeros9, "--F", printed(efforts["F"]), "--M",
                           printed(efforts["M"]), "--engine", second});
    CAPTURE(fd.out, fd.err);
    REQUIRE(fd.exit_status == cli::kExitOk);
    CHECK(matches(fd.out, R"(^\{"qdd":\[)" + repeated(kNumber, 9) + R"(\]\}\n$)"));
    check_tiny(nlohmann::json::parse(fd.out)["qdd"], kQddTiny);
  }
}

TEST_CASE("ik takes a config file and a negative first element; fk starts from --guess", "[cli]") {
  check_case({"ik", "--config", kFixtures + "/no_limits.json", "--pose", "-0.01,0,0,0,0,0"}, cli::kExitOk,
             R"(^\{"L":\[)" + repeated(R"(1\.1[0-9.e-]*)", 6) + R"(\]\}\n$)");
  const std::string pose = "0.01,0.02,0.03,0.04,0.05,0.06";
  const nlohmann::json legs = json_of({"ik", "--pose", pose});
  check_case({"fk", "--legs", printed(legs["L"]), "--guess", pose}, cli::kExitOk,
             R"(^\{"pose":\[0\.0(1|09999999)[0-9]*,0\.0(2|19999999)[0-9]*,)");
}

TEST_CASE("Help lists the commands, units and exit statuses, and every command shows an example", "[cli]") {
  check_case({"--help"}, cli::kExitOk,
             R"(ik[\s\S]*fk[\s\S]*id[\s\S]*fd[\s\S]*simulate[\s\S]*rad[\s\S]*N·m[\s\S]*Exit status)");
  for (const std::string command : {"ik", "fk", "id", "fd", "simulate"}) {
    CAPTURE(command);
    check_case({command, "--help"}, cli::kExitOk,
               R"(--config[\s\S]*--engine[\s\S]*Example[\s\S]*flightsim )" + command + " ");
  }
}

TEST_CASE("Bad usage and bad input exit 2 naming the argument, with nothing on stdout", "[cli]") {
  const int bad = cli::kExitBadInput;
  check_failure({"ik", "--pose", "1,2,3"}, bad, "--pose: expected 6 comma-separated numbers, got 3");
  check_failure({"id", "--q", kZeros9, "--qd", "0,0,0,0,0,0,0,0", "--qdd", kZeros9}, bad, "--qd: expected 9.*got 8");
  check_failure({"ik", "--pose", "0,0,0.1x,0,0,0"}, bad, R"(--pose: element 3 '0\.1x' is not a number)");
  check_failure({"fd", "--q", kZeros9, "--qd", kZeros9, "--F", kZeros6, "--M", "0,inf,0"}, bad,
                "--M: element 2 'inf' is not finite");
  check_failure({"fk", "--legs", "1.1,1.1,1.1,-1.1,1.1,1.1"}, bad, "--legs: element 4 must be a positive length");
  check_failure({"fd", "--q", kZeros9, "--qd", kZeros9, "--F", kZeros6}, bad, "--M is required");
  check_failure({"ik", "--pose", kZeros6, "--bogus", "1"}, bad, "--bogus");
  check_failure({"frobnicate"}, bad, "unknown command 'frobnicate'");
  check_failure({}, bad, "a command is required");
  check_failure({"ik", "--pose", kZeros6, "--engine", "fast"}, bad, "--engine");
  check_failure({"ik", "--config", kFixtures + "/not_json.json", "--pose", kZeros6}, bad,
                R"(not_json\.json: not JSON)");
  check_failure(
      {"id", "--config", kFixtures + "/missing_gravity.json", "--q", kZeros9, "--qd", kZeros9, "--qdd", kZeros9}, bad,
      R"(missing_gravity\.json: gravity: missing key)");
  check_failure({"ik", "--config", kFixtures + "/does_not_exist.json", "--pose", kZeros6}, bad,
                R"(does_not_exist\.json: cannot open)");
  check_failure({"ik", "--config", kFixtures, "--pose", kZeros6}, bad, "fixtures: ");
}

TEST_CASE("Numerical failures exit 3 with the reason on stderr and nothing on stdout", "[cli]") {
  const int failed = cli::kExitNumericalFailure;
  const std::string no_limits = kFixtures + "/no_limits.json";
  const std::string narrow = kFixtures + "/narrow_limits.json";
  // Legs 0.5 and 5 m alternate: |L2 - L1| exceeds the longest platform plus base side (0.9 + 1.3 m),
  // so no pose has these lengths and Newton can only stall or hit a singular Jacobian.
  check_failure({"fk", "--config", no_limits, "--legs", "0.5,5,0.5,5,0.5,5"}, failed,
                "fk: numerical failure: (not converged|singular leg Jacobian).*residual");
  check_failure({"fk", "--legs", "5,5,5,5,5,5"}, failed, R"(leg 1 length 5 m > leg_max 1\.4 m)");
  check_failure({"ik", "--pose", "0,0,0.4,0,0,0"}, failed,
                R"(ik: numerical failure: pose outside the leg limits: leg 1 length 1\.5[0-9]* m > leg_max 1\.4 m)");
  check_failure({"ik", "--pose", "0,0,-0.3,0,0,0"}, failed, R"(leg 6 length 0\.8[0-9]* m < leg_min 0\.9 m)");
  check_failure({"id", "--config", narrow, "--q", kZeros9, "--qd", kZeros9, "--qdd", kZeros9}, failed,
                R"(id: numerical failure: pose outside the leg limits: leg 1 length 1\.14[0-9]* m > leg_max 1\.1 m)");
  check_failure({"fd", "--config", narrow, "--q", kZeros9, "--qd", kZeros9, "--F", kZeros6, "--M", "0,0,0"}, failed,
                "fd: numerical failure: pose outside the leg limits");
  check_failure({"ik", "--pose", "1e200,0,0,0,0,0"}, failed,
                R"(ik: numerical failure: non-finite result \(L1 = inf\))");
  check_failure({"fd", "--q", kZeros9, "--qd", kZeros9, "--F", repeated("1e308", 6), "--M", "0,0,0"}, failed,
                R"(fd: numerical failure: non-finite result \(qdd[1-9] = )");
  check_failure({"fk", "--config", no_limits, "--legs", "1e300,1,1,1,1,1"}, failed,
                "fk: numerical failure: diverged: non-finite residual after 1 iteration");
}

TEST_CASE("fk answers only in the machine's assembly mode, on both engines", "[cli][fk]") {
  const int failed = cli::kExitNumericalFailure;
  const std::string legs = repeated("1.14", 6);
  for (const std::string engine : {"generated", "reference"}) {
    CAPTURE(engine);
    // Issue 17's two cases. A guess below the base converges to the mirror image of the answer.
    check_failure({"fk", "--legs", legs, "--guess", "0,0,-2,0,0,0", "--engine", engine}, failed,
                  R"(fk: numerical failure: converged to another assembly mode \(.*below the base plane)");
    // A guess on the far side of a singularity: its leg path cannot lead into the machine's mode.
    check_failure(
        {"fk", "--legs", legs, "--guess", "0.5,0.5,0.5,1,1,1", "--engine", engine}, failed,
        R"(fk: numerical failure: not converged.*the guess itself is in another assembly mode \(leg-line determinant)");
    // A far guess inside the mode finds the pose, angles wrapped.
    const std::string pose = "0.05,-0.04,0.03,0.1,-0.08,0.12";
    const nlohmann::json measured = json_of({"ik", "--pose", pose});
    const nlohmann::json found =
        json_of({"fk", "--legs", printed(measured["L"]), "--guess", "-0.2,0.2,-0.2,-0.4,0.4,-0.4", "--engine", engine});
    const std::vector<double> expected{0.05, -0.04, 0.03, 0.1, -0.08, 0.12};
    for (std::size_t j = 0; j < expected.size(); ++j)
      CHECK(std::abs(found["pose"][j].get<double>() - expected[j]) < kPoseTiny);
  }
}

TEST_CASE("At and near singularities id refuses or flags, fd flags, and both say so on stderr", "[cli]") {
  const std::string no_limits = kFixtures + "/no_limits.json";
  // The torsion singularity q6 = pi/2 of the default machine lies outside its stroke limits, so it is
  // reached with a file that has none.
  check_failure(
      {"id", "--config", no_limits, "--q", "0,0,0,0,0,1.5707963267948966,0,0,0", "--qd", kZeros9, "--qdd", kZeros9},
      cli::kExitNumericalFailure, R"(id: numerical failure: singular leg Jacobian \(condition number)");
  check_case({"id", "--config", no_limits, "--q", "0,0,0,0,0,1.5706,0,0,0", "--qd", kZeros9, "--qdd", kZeros9},
             cli::kExitOk, R"("F":.*"warnings":."near a leg singularity)", "id: warning: near a leg singularity");
  check_case({"fd", "--q", "0,0,0,0,0,0,0,1.5707963267948966,0", "--qd", kZeros9, "--F", repeated("466.93", 6), "--M",
              "0,0,0"},
             cli::kExitOk, R"("qdd":.*"warnings":."near the gimbal singularity)",
             "fd: warning: near the gimbal singularity");
}

TEST_CASE("simulate rejects bad options with exit 2 before writing anything", "[cli]") {
  const int bad = cli::kExitBadInput;
  const std::string out = "cli-command-cases-never-written";
  check_failure({"simulate", "--duration", "-5", "--no-plots", "--out", out}, bad,
                "--duration: must be a positive finite number of seconds, got -5");
  check_failure({"simulate", "--rate", "inf", "--no-plots", "--out", out}, bad, "--rate: value 'inf' is not finite");
  check_failure({"simulate", "--rate", "0", "--no-plots", "--out", out}, bad,
                "--rate: must be a positive finite number of Hz, got 0");
  check_failure({"simulate", "--scenario", "spin", "--trajectory", kFixtures + "/no_limits.json", "--out", out}, bad,
                "excludes");
  check_failure({"simulate", "--scenario", "loop", "--out", out}, bad, "--scenario");
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("simulate writes trajectory.csv with INTERFACE.md's header from t = 0", "[cli]") {
  const flightsim::test::TempDir dir("cli-simulate-csv");
  const std::string out = (dir.path() / "short").string();
  const CliRun result = run({"simulate", "--duration", "0.1", "--rate", "50", "--no-plots", "--out", out});
  CAPTURE(result.err);
  REQUIRE(result.exit_status == cli::kExitOk);
  std::ifstream file(dir.path() / "short" / "trajectory.csv");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  CHECK(matches(text, R"(^t,q1,q2,q3,q4,q5,q6,q7,q8,q9,qd1,[^\n]*,L1,[^\n]*,M1,M2,M3\n0(\.0)?,)"));
}
