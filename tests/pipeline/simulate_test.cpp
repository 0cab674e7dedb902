// Tests - run_simulate end to end: files written, outcomes, trajectory files, the closed loop, gnuplot missing
// or present.
#include "runtime/pipeline/simulate.h"

#include <cstdlib>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "params/params.h"
#include "runtime/io/run_program.h"
#include "runtime/output/figures.h"
#include "runtime/output/report.h"
#include "runtime/output/trajectory_csv.h"
#include "runtime/output/viewer_bundle.h"
#include "runtime/pipeline/view_pose.h"
#include "support/csv_reader.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace flightsim {
namespace {

constexpr double kPi = std::numbers::pi;

std::set<std::string> files_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// Sets an environment variable for one scope (tests run sequentially in one process).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

struct RunResult {
  SimulationOutcome outcome;
  std::string out, err;
};

RunResult run(const SimulateOptions& options, const params::Params& params = params::default_params()) {
  const Solver solver(params, Engine::Reference);
  std::ostringstream out, err;
  const SimulationOutcome outcome = run_simulate(solver, options, out, err);
  return {outcome, out.str(), err.str()};
}

SimulateOptions options_in(const test::TempDir& dir, double duration, double rate) {
  SimulateOptions o;
  o.duration = duration;
  o.rate = rate;
  o.out_dir = (dir.path() / "out").string();
  o.plots = false;
  return o;
}

}  // namespace

TEST_CASE("simulate writes trajectory.csv with the header and one row per sample, and report.md",
          "[simulation][simulate]") {
  const test::TempDir dir("simulate-basic");
  const RunResult r = run(options_in(dir, 2.0, 50.0));
  CHECK(r.outcome.completed());
  const auto out = dir.path() / "out";
  CHECK(files_in(out) == std::set<std::string>{"trajectory.csv", "report.md"});  // no temporary files left
  const test::CsvTable table = test::parse_csv(test::read_text(out / "trajectory.csv"));
  CHECK(table.header == trajectory_csv_header());
  CHECK(table.rows.size() == 101);
  CHECK(table.rows.back()[0] == 2.0);
  CHECK(test::read_text(out / "report.md") == r.out);
  CHECK_THAT(r.out, Catch::Matchers::Contains("paper scenario") && Catch::Matchers::Contains("101"));
}

TEST_CASE("A spin run turns the rings past 2 pi and reports the close gimbal approach", "[simulation][simulate]") {
  const test::TempDir dir("simulate-spin");
  SimulateOptions options = options_in(dir, 60.0, 20.0);
  options.scenario = "spin";
  const RunResult r = run(options);
  REQUIRE(r.outcome.completed());
  const test::CsvTable table = test::parse_csv(test::read_text(dir.path() / "out" / "trajectory.csv"));
  double max_q7 = 0, max_q9 = 0, min_cos = 1;
  for (const auto& row : table.rows) {
    max_q7 = std::max(max_q7, std::abs(row[7]));
    max_q9 = std::max(max_q9, std::abs(row[9]));
    min_cos = std::min(min_cos, std::abs(std::cos(row[8])));
  }
  CHECK(max_q7 >= 2 * kPi);
  CHECK(max_q9 >= 2 * kPi);
  CHECK(min_cos > 0.0);
  CHECK(min_cos < 0.1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("min |det W| = 0.0871557 at t = 18 s"));
}

TEST_CASE("Legs outside the limits give exit code 3 with the report still written", "[simulation][simulate]") {
  const test::TempDir dir("simulate-limits");
  params::Params params = params::default_params();
  params.limits = params::LegLimits{0.90, 1.15};  // the paper scenario lengthens some legs past 1.15 m
  const RunResult r = run(options_in(dir, 50.0, 20.0), params);
  CHECK(r.outcome.status == SimulationStatus::LegLimitViolation);
  CHECK_THAT(r.outcome.message, Catch::Matchers::Contains("above leg_max") && Catch::Matchers::Contains("report.md"));
  CHECK_THAT(test::read_text(dir.path() / "out" / "report.md"), Catch::Matchers::Contains("Limit violations"));
  CHECK(std::filesystem::exists(dir.path() / "out" / "trajectory.csv"));
}

TEST_CASE("A trajectory file sets the default duration, and a longer one is refused", "[simulation][simulate]") {
  const test::TempDir dir("simulate-file");
  std::string csv = "t,q1,q2,q3,q4,q5,q6,q7,q8,q9\n";
  for (int i = 0; i <= 20; ++i) csv += fmt::format("{},0.01,0,0,0,0,0,{},0,0\n", 0.1 * i, 0.2 * i);
  SimulateOptions options = options_in(dir, 0.0, 10.0);
  options.duration.reset();
  options.trajectory_file = dir.write("motion.csv", csv);
  options.scenario = "ignored-with-a-file";
  const RunResult r = run(options);
  CHECK(r.outcome.completed());
  CHECK(test::parse_csv(test::read_text(dir.path() / "out" / "trajectory.csv")).rows.size() == 21);
  options.duration = 2.5;
  CHECK_THAT(test::input_error_message([&] { run(options); }), Catch::Matchers::Contains("--duration"));
}

TEST_CASE("Bad simulate options are input errors naming the option", "[simulation][simulate]") {
  const test::TempDir dir("simulate-bad");
  using Catch::Matchers::Contains;
  SimulateOptions options = options_in(dir, 1.0, 100.0);
  options.scenario = "loop";
  CHECK_THAT(test::input_error_message([&] { run(options); }), Contains("--scenario"));
  options = options_in(dir, 1.0, -5.0);
  CHECK_THAT(test::input_error_message([&] { run(options); }), Contains("--rate"));
  options = options_in(dir, 1.0, 100.0);
  options.out_dir = dir.write("a-file", "x");
  CHECK_THAT(test::input_error_message([&] { run(options); }), Contains("--out"));
}

TEST_CASE("A missing gnuplot skips the figures with an install hint, CSV and report still written",
          "[simulation][simulate][plot]") {
  const test::TempDir dir("simulate-nognuplot");
  const ScopedEnv env("FLIGHTSIM_GNUPLOT", "/nonexistent/bin/gnuplot");
  SimulateOptions options = options_in(dir, 2.0, 50.0);
  options.plots = true;
  const RunResult r = run(options);
  CHECK(r.outcome.completed());
  CHECK_THAT(r.err, Catch::Matchers::Contains("apt-get install gnuplot-nox") &&
                        Catch::Matchers::Contains("/nonexistent/bin/gnuplot"));
  const auto names = files_in(dir.path() / "out");
  CHECK(names.count("trajectory.csv") == 1);
  CHECK(names.count("report.md") == 1);
  CHECK(names.count("leg_forces.gp") == 1);  // kept so that the user can plot later
  for (const auto& name : names) CHECK(name.find(".png") == std::string::npos);
  for (const auto& name : names) CHECK(name.find(".tmp") == std::string::npos);
}

TEST_CASE("A gnuplot that fails is reported per figure, and the run still succeeds", "[simulation][simulate][plot]") {
  const test::TempDir dir("simulate-badgnuplot");
  const ScopedEnv env("FLIGHTSIM_GNUPLOT", "false");  // runs, exits 1, draws nothing
  SimulateOptions options = options_in(dir, 1.0, 10.0);
  options.plots = true;
  const RunResult r = run(options);
  CHECK(r.outcome.completed());
  CHECK_THAT(r.err, Catch::Matchers::Contains("failed on leg_forces.gp") &&
                        Catch::Matchers::Contains("failed on mechanism.gp") &&
                        Catch::Matchers::Contains("apt-get install gnuplot-nox"));
  CHECK(std::filesystem::exists(dir.path() / "out" / "report.md"));
}

TEST_CASE("With gnuplot installed the four figures are drawn", "[simulation][simulate][plot]") {
  const ProgramResult probe = run_program(gnuplot_program(), {"--version"}, ".");
  if (!probe.started) {
    WARN("gnuplot not found (" << probe.output << "): figure drawing not tested");
    return;
  }
  const test::TempDir dir("simulate-gnuplot");
  SimulateOptions options = options_in(dir, 4.0, 25.0);
  options.plots = true;
  const RunResult r = run(options);
  INFO(r.err);
  CHECK(r.outcome.completed());
  for (const char* name : {"leg_forces.png", "ring_torques.png", "leg_lengths.png", "mechanism.png"}) {
    const std::string png = test::read_text(dir.path() / "out" / name);
    INFO(name);
    REQUIRE(png.size() > 8);
    CHECK(png.substr(1, 3) == "PNG");
  }
}

TEST_CASE("With plots simulate writes view.html, with --no-plots not", "[simulation][simulate][view]") {
  const test::TempDir dir("simulate-view");
  const ScopedEnv env("FLIGHTSIM_GNUPLOT", "/nonexistent/bin/gnuplot");  // the figures are not the point here
  SimulateOptions options = options_in(dir, 1.0, 50.0);
  run(options);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out" / "view.html"));
  options.plots = true;
  const RunResult r = run(options);
  if (!viewer_bundle()) {
    CHECK_THAT(r.err,
               Catch::Matchers::Contains("view.html not written") && Catch::Matchers::Contains("FLIGHTSIM_VIEWER"));
    return;
  }
  const std::string page = test::read_text(dir.path() / "out" / "view.html");
  CHECK_THAT(page, Catch::Matchers::StartsWith("<!DOCTYPE html>") &&
                       Catch::Matchers::Contains("\"format\":\"flightsim-view 1\",\"mode\":\"replay\"") &&
                       Catch::Matchers::Contains("\"sample_count\":51,"));
}

TEST_CASE("The pose of flightsim view stands still: L and the static leg forces of that pose", "[pipeline][view]") {
  const Solver solver(params::default_params(), Engine::Generated);
  const params::Vec6 pose(0.01, -0.02, 0.05, 0.03, -0.04, 0.2);
  const Sample s = pose_sample(solver, pose);
  params::Vec9 q = params::Vec9::Zero();
  q.head<6>() = pose;
  CHECK(s.q == q);
  CHECK(s.qd.isZero());
  CHECK(s.qdd.isZero());
  CHECK(s.L == solver.leg_lengths(pose));
  CHECK(s.F == solver.inverse_dynamics(q, params::Vec9::Zero(), params::Vec9::Zero()).F);
}

TEST_CASE("The closed-loop source goes through the same CSV writer, report and outcome", "[pipeline][closed-loop]") {
  const test::TempDir dir("closed-loop-pipeline");
  SimulateOptions options = options_in(dir, 2.0, 100.0);
  options.closed_loop = ClosedLoopOptions{};
  options.closed_loop->perturbation.resize(9);  // 6 + 3 rings of the default machine
  options.closed_loop->perturbation << 0.01, -0.005, 0.004, 0.02, -0.01, 0.015, 0.05, -0.04, 0.03;
  const RunResult r = run(options, params::default_params());
  CHECK(r.outcome.completed());
  const test::CsvTable table = test::parse_csv(test::read_text(dir.path() / "out" / "trajectory.csv"));
  CHECK(table.header == trajectory_csv_header(CsvColumns::WithTrackingErrors));
  CHECK(table.rows.size() == 201);
  CHECK(test::read_text(dir.path() / "out" / "report.md") == r.out);
  CHECK_THAT(r.out, Catch::Matchers::Contains("## Tracking") && Catch::Matchers::Contains("closed-loop"));
  CHECK_THAT(r.err, Catch::Matchers::Contains("RK4 steps"));
}

TEST_CASE("Closed-loop options are checked before any file is written", "[pipeline][closed-loop]") {
  const test::TempDir dir("closed-loop-bad");
  SimulateOptions options = options_in(dir, 1.0, 100.0);
  options.closed_loop = ClosedLoopOptions{};
  options.closed_loop->gains.kp = -5.0;
  CHECK_THAT(test::input_error_message([&] { run(options); }), Catch::Matchers::Contains("--kp"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST_CASE("A diverging closed loop ends as non-finite samples, the files still written", "[pipeline][closed-loop]") {
  const test::TempDir dir("closed-loop-diverged");
  SimulateOptions options = options_in(dir, 1.0, 100.0);
  options.closed_loop = ClosedLoopOptions{};
  options.closed_loop->perturbation = params::VecQ::Zero(9);
  options.closed_loop->perturbation[2] = 1e200;  // the legs' lengths overflow: the state is not finite
  const RunResult r = run(options, params::default_params());
  CHECK(r.outcome.status == SimulationStatus::NonFiniteSamples);
  CHECK_THAT(r.outcome.message, Catch::Matchers::Contains("non-finite") && Catch::Matchers::Contains("closed loop"));
  CHECK(std::filesystem::exists(dir.path() / "out" / "report.md"));
}

}  // namespace flightsim
