// In-process tests of the flightsim CLI (runtime/cli/app.h): printed JSON round-trips exactly, both
// engines agree through the CLI, id -> fd through printed text recovers qdd, and no command line
// (seeded random ones included) ends in an internal error or a printed non-finite number.
#include "runtime/cli/app.h"

#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cli_json.h"
#include "cli/cli_run.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/engine/solver.h"

namespace {

using flightsim::test::CliRun;

using flightsim::Engine;
using flightsim::Solver;
using flightsim::cli::run_cli;
namespace ref = flightsim::ref;
namespace params = flightsim::params;

constexpr std::uint64_t kStateSeed = 4242;
constexpr int kStateSamples = 25;
constexpr std::uint64_t kFuzzSeed = 99;
constexpr int kFuzzSamples = 1500;
// Generated and reference engines evaluate the same model in different operation orders; leg
// forces go through a 6x6 solve with condition number ~1e2 in this workspace, so they agree to
// ~1e2 * eps relative. 1e-10 relative (of the largest force) leaves a 4-digit margin.
constexpr double kEngineRelativeTolerance = 1e-10;
// id then fd: two well-conditioned solves (leg wrench matrix, mass matrix, condition numbers of
// order 1e2..1e3 here) on exactly transported numbers, so q̈ returns to ~1e3 * eps * |q̈|.
constexpr double kRoundTripTolerance = 1e-9;
// fk stops at a leg residual of kFkTolerance; |dq| <= |J^-1| * residual with |J^-1| = O(1) near
// home, so 1e-10 m or rad is a generous bound. Newton converges quadratically from home for poses
// a few cm and degrees away: a handful of steps.
constexpr double kFkPoseTolerance = 1e-10;
constexpr int kFkMaxExpectedIterations = 10;

CliRun run(const std::vector<std::string>& arguments) { return flightsim::test::run_flightsim(arguments); }

using flightsim::test::check_success;
using flightsim::test::join;
using flightsim::test::to_vector;

// A state inside the default leg limits: pose within a few cm / a few degrees of home.
params::Vec9 random_state(std::mt19937_64& generator, double position_scale, double angle_scale) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  params::Vec9 q;
  for (int i = 0; i < 9; ++i) {
    q[i] = unit(generator) * (i < 3 ? position_scale : angle_scale);
  }
  return q;
}

}  // namespace

TEST_CASE("printed leg lengths parse back to exactly the solver's doubles", "[cli]") {
  const Solver solver(params::default_params(), Engine::Generated);
  std::mt19937_64 generator(kStateSeed);
  for (int sample = 0; sample < kStateSamples; ++sample) {
    const params::Vec6 pose = random_state(generator, 0.05, 0.1).head<6>();
    CAPTURE(kStateSeed, sample, pose.transpose());
    const nlohmann::json json = check_success({"ik", "--pose", join(pose)});
    CHECK(to_vector(json.at("L")) == solver.leg_lengths(pose));
  }
}

TEST_CASE("both engines give the same leg forces and torques through the CLI", "[cli]") {
  std::mt19937_64 generator(kStateSeed + 1);
  for (int sample = 0; sample < kStateSamples; ++sample) {
    const std::string q = join(random_state(generator, 0.05, 0.1));
    const std::string qd = join(random_state(generator, 0.2, 0.5));
    const std::string qdd = join(random_state(generator, 1.0, 2.0));
    CAPTURE(kStateSeed + 1, sample, q, qd, qdd);
    const std::vector<std::string> command{"id", "--q", q, "--qd", qd, "--qdd", qdd, "--engine"};
    auto generated_command = command;
    generated_command.emplace_back("generated");
    auto reference_command = command;
    reference_command.emplace_back("reference");
    const nlohmann::json generated = check_success(generated_command);
    const nlohmann::json reference = check_success(reference_command);
    const Eigen::VectorXd f_gen = to_vector(generated.at("F"));
    const Eigen::VectorXd f_ref = to_vector(reference.at("F"));
    const double scale = f_ref.cwiseAbs().maxCoeff();
    CAPTURE(f_gen.transpose(), f_ref.transpose());
    CHECK((f_gen - f_ref).cwiseAbs().maxCoeff() <= kEngineRelativeTolerance * scale);
    const Eigen::VectorXd m_gen = to_vector(generated.at("M"));
    const Eigen::VectorXd m_ref = to_vector(reference.at("M"));
    CAPTURE(m_gen.transpose(), m_ref.transpose());
    CHECK((m_gen - m_ref).cwiseAbs().maxCoeff() <= kEngineRelativeTolerance * scale);
  }
}

TEST_CASE("fd of id's printed efforts returns the accelerations id was given", "[cli]") {
  std::mt19937_64 generator(kStateSeed + 2);
  for (int sample = 0; sample < kStateSamples; ++sample) {
    const std::string q = join(random_state(generator, 0.05, 0.1));
    const std::string qd = join(random_state(generator, 0.2, 0.5));
    const params::Vec9 qdd = random_state(generator, 1.0, 2.0);
    CAPTURE(kStateSeed + 2, sample, q, qd, qdd.transpose());
    const nlohmann::json efforts = check_success({"id", "--q", q, "--qd", qd, "--qdd", join(qdd)});
    const nlohmann::json result = check_success(
        {"fd", "--q", q, "--qd", qd, "--F", join(to_vector(efforts.at("F"))), "--M", join(to_vector(efforts.at("M")))});
    const Eigen::VectorXd recovered = to_vector(result.at("qdd"));
    CAPTURE(recovered.transpose());
    CHECK((recovered - qdd).cwiseAbs().maxCoeff() <= kRoundTripTolerance * (1.0 + qdd.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("fk recovers a random pose from its printed leg lengths", "[cli]") {
  std::mt19937_64 generator(kStateSeed + 3);
  for (int sample = 0; sample < kStateSamples; ++sample) {
    const params::Vec6 pose = random_state(generator, 0.05, 0.1).head<6>();
    CAPTURE(kStateSeed + 3, sample, pose.transpose());
    const nlohmann::json legs = check_success({"ik", "--pose", join(pose)});
    const nlohmann::json result = check_success({"fk", "--legs", join(to_vector(legs.at("L")))});
    CHECK(result.at("residual").get<double>() <= flightsim::cli::kFkTolerance);
    CHECK(result.at("iterations").get<int>() <= kFkMaxExpectedIterations);
    CHECK((to_vector(result.at("pose")) - pose).cwiseAbs().maxCoeff() <= kFkPoseTolerance);
  }
}

TEST_CASE("help exits 0 and prints to stdout; errors exit 2 and print to stderr only", "[cli]") {
  const CliRun help = run({"--help"});
  CHECK(help.exit_status == flightsim::cli::kExitOk);
  CHECK(help.out.find("Exit status") != std::string::npos);
  const CliRun fd_help = run({"fd", "--help"});
  CHECK(fd_help.exit_status == flightsim::cli::kExitOk);
  CHECK(fd_help.out.find("Example") != std::string::npos);
  const CliRun missing = run({"id", "--q", "0,0,0,0,0,0,0,0,0"});
  CHECK(missing.exit_status == flightsim::cli::kExitBadInput);
  CHECK(missing.out.empty());
  CHECK(missing.err.find("--qd is required") != std::string::npos);
}

TEST_CASE("an empty file or directory name is rejected rather than read as the default", "[cli]") {
  // run_cli_case.cmake cannot pass an empty argument (CMake drops empty list elements), so here.
  const std::vector<std::vector<std::string>> command_lines{{"ik", "--pose", "0,0,0,0,0,0", "--config", ""},
                                                            {"simulate", "--out", "", "--no-plots"},
                                                            {"simulate", "--trajectory", "", "--no-plots"}};
  for (const auto& arguments : command_lines) {
    const CliRun result = run(arguments);
    CAPTURE(arguments, result.out, result.err);
    CHECK(result.exit_status == flightsim::cli::kExitBadInput);
    CHECK(result.out.empty());
    CHECK(result.err.find("must not be empty") != std::string::npos);
  }
}

TEST_CASE("no random command line ends in an internal error or prints a non-finite number", "[cli]") {
  // Command lines are built as a command plus each of its options with probability 0.8, every
  // value drawn from a list that hits each parser path (good and bad vectors of each length,
  // values that overflow the model, junk), plus now and then a stray word.
  const std::vector<std::vector<std::string>> options{{"ik", "--pose"},
                                                      {"fk", "--legs", "--guess"},
                                                      {"id", "--q", "--qd", "--qdd"},
                                                      {"fd", "--q", "--qd", "--F", "--M"}};
  const std::vector<std::string> values{"0,0,0,0,0,0",
                                        "1.1,1.1,1.1,1.1,1.1,1.1",
                                        "5,5,5,5,5,5",
                                        "0,0,0.3,0,0,0",
                                        "1e308,1e308,1e308,1e308,1e308,1e308",
                                        "0.5,5,0.5,5,0.5,5",
                                        "0,0,0,0,0,0,0,0,0",
                                        "1e200,0,0,0,0,0,0,0,0",
                                        "0.01,-0.02,0.03,0.1,-0.1,0.2,1,2,3",
                                        "0,0,0",
                                        "1,-2,3",
                                        "nan,0,0",
                                        "1,2",
                                        "",
                                        ",",
                                        "-",
                                        "x",
                                        "0,0,0,0,0,inf"};
  const std::vector<std::string> strays{"--engine", "reference", "--config", "/nonexistent.json", "--help",
                                        "--bogus",  "ik",        "--",       "simulate"};
  std::mt19937_64 generator(kFuzzSeed);
  std::bernoulli_distribution include_option(0.8);
  std::bernoulli_distribution add_stray(0.1);
  std::uniform_int_distribution<std::size_t> pick_command(0, options.size() - 1);
  std::uniform_int_distribution<std::size_t> pick_value(0, values.size() - 1);
  std::uniform_int_distribution<std::size_t> pick_stray(0, strays.size() - 1);
  std::array<int, 4> status_counts{};
  for (int sample = 0; sample < kFuzzSamples; ++sample) {
    const std::vector<std::string>& command = options[pick_command(generator)];
    std::vector<std::string> arguments{command.front()};
    for (std::size_t i = 1; i < command.size(); ++i) {
      if (include_option(generator)) {
        arguments.push_back(command[i]);
        arguments.push_back(values[pick_value(generator)]);
      }
      if (add_stray(generator)) {
        arguments.push_back(strays[pick_stray(generator)]);
      }
    }
    CAPTURE(kFuzzSeed, sample, arguments);
    const CliRun result = run(arguments);
    CAPTURE(result.exit_status, result.out, result.err);
    REQUIRE(result.exit_status >= 0);
    REQUIRE(result.exit_status <= flightsim::cli::kExitNumericalFailure);
    REQUIRE(result.exit_status != flightsim::cli::kExitInternalError);
    ++status_counts[static_cast<std::size_t>(result.exit_status)];
    if (result.exit_status != flightsim::cli::kExitOk) {
      CHECK(result.out.empty());
      CHECK_FALSE(result.err.empty());
    } else if (!result.out.empty() && result.out.front() == '{') {
      // nlohmann::json prints non-finite numbers as null; a result must never contain one.
      CHECK(result.out.find("null") == std::string::npos);
    }
  }
  // The lists must reach results, input errors and numerical failures, or the test is idle.
  CAPTURE(status_counts);
  CHECK(status_counts[flightsim::cli::kExitOk] > 0);
  CHECK(status_counts[flightsim::cli::kExitBadInput] > 0);
  CHECK(status_counts[flightsim::cli::kExitNumericalFailure] > 0);
}
