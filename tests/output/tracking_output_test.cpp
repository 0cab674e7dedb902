// Tests - the outputs of a closed-loop run: the tracking-error columns of trajectory.csv
// (runtime/output/trajectory_csv.h) and the tracking section of the report (tracking_report.h).
#include <sstream>

#include <catch2/catch.hpp>

#include "runtime/motion/closed_loop.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/report.h"
#include "runtime/output/trajectory_csv.h"
#include "support/csv_reader.h"

namespace flightsim {
namespace {

constexpr double kRate = 100.0;  // Hz

params::Vec9 perturbation() {
  params::Vec9 p;
  p << 0.01, -0.005, 0.004, 0.02, -0.01, 0.015, 0.05, -0.04, 0.03;
  return p;
}

Run run_paper(double duration, const ClosedLoopOptions& options) {
  const Solver solver(params::default_params(), Engine::Generated);
  return simulate_closed_loop(solver, paper_motion, make_sample_grid(duration, kRate), options);
}

}  // namespace

TEST_CASE("The closed-loop CSV appends e1..e9 to the trajectory columns", "[output][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const Run run = run_paper(0.5, options);
  std::ostringstream out;
  write_trajectory_csv(out, run.samples, run.tracking_errors);
  const test::CsvTable table = test::parse_csv(out.str());
  CHECK(table.header == trajectory_csv_header(CsvColumns::WithTrackingErrors));
  CHECK_THAT(table.header, Catch::Matchers::EndsWith(",M1,M2,M3,e1,e2,e3,e4,e5,e6,e7,e8,e9"));
  REQUIRE(table.rows.size() == run.samples.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    REQUIRE(table.rows[k].size() == static_cast<std::size_t>(kTrackingCsvColumns));
    for (int i = 0; i < 9; ++i) {
      CHECK(table.rows[k][static_cast<std::size_t>(kCsvColumnError - 1 + i)] ==
            run.tracking_errors[k][i]);  // round trip
      CHECK(table.rows[k][static_cast<std::size_t>(1 + i)] == run.samples[k].q[i]);
    }
  }
}

TEST_CASE("The tracking summary gives the largest and final error and the settling time", "[output][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const Run run = run_paper(3.0, options);
  const TrackingSummary summary = summarize_tracking(run, options, kRate);
  CHECK(summary.largest[6].value == Approx(0.05));
  CHECK(summary.largest[6].t == 0.0);
  CHECK(summary.final_error == run.tracking_errors.back().cwiseAbs());
  // The largest error (|e0| = 0.05, q7) falls below 1e-6 when (1 + 10 t) e^{−10 t} = 2e-5: t = 1.35 s.
  REQUIRE(summary.settled_at);
  CHECK(*summary.settled_at == Approx(1.35).margin(0.015));
  const std::string text = format_tracking_report(summary);
  CHECK_THAT(text, Catch::Matchers::Contains("q̈* = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q)"));
  CHECK_THAT(text, Catch::Matchers::Contains("| q7 | 0.05 rad | 0 |"));
}

TEST_CASE("A run without tracking errors keeps INTERFACE.md's columns", "[output]") {
  Run run = run_paper(0.1, ClosedLoopOptions{});
  run.tracking_errors.clear();
  std::ostringstream out;
  write_trajectory_csv(out, run.samples, run.tracking_errors);
  const test::CsvTable table = test::parse_csv(out.str());
  CHECK(table.header == trajectory_csv_header());
  CHECK_THAT(table.header, Catch::Matchers::EndsWith(",M1,M2,M3"));
  REQUIRE(table.rows.size() == run.samples.size());
  for (const auto& row : table.rows) CHECK(row.size() == static_cast<std::size_t>(kCsvColumns));
}

TEST_CASE("The report of a tracked run ends with the tracking section", "[output][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const Run run = run_paper(1.0, options);
  Report report = compute_report(params::default_params(), run.samples, {"paper scenario", "p", "generated", kRate});
  const std::string plain = format_report(report);
  CHECK(plain.find("## Tracking") == std::string::npos);
  report.tracking = summarize_tracking(run, options, kRate);
  CHECK(format_report(report) == plain + format_tracking_report(*report.tracking));
}

}  // namespace flightsim
