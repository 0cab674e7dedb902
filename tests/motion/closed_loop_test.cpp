// Tests - the closed loop (closed_loop.h): convergence from a perturbed start, exact tracking without
// one, the inverse run's efforts reproduced, option checks; its CSV and report (closed_loop_csv.h,
// tracking_report.h) and the whole pipeline (closed_loop_simulate.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "runtime/motion/closed_loop.h"
#include "runtime/output/closed_loop_csv.h"
#include "runtime/pipeline/closed_loop_simulate.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/tracking_report.h"
#include "support/csv_reader.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace flightsim {
namespace {

// Tracking error of RK4 on the paper scenario without perturbation. The controller makes the error
// dynamics linear and exact, so only RK4's truncation remains: O(h⁴ |q_ref⁽⁴⁾|) with the rings'
// 0.5 (π/2)⁴ = 3.0 rad/s⁴ and h = 2.5 ms (100 Hz × 4 substeps): 1.2e-10 rad; measured 5.6e-11 rad.
constexpr double kTrackingBound = 2e-10;     // rad, m
// After 10 s the transient e0 (1 + ωn t) e^{−ωn t} is 4e-42 e0, so the final error is tracking error only.
constexpr double kFinalErrorBound = kTrackingBound;
// RK4's amplification of the decay mode differs from e^{hλ} by (hλ)⁵/120 = 8e-11 per step at hλ = −0.025;
// over the 400 steps of 1 s that is 3e-8 relative to the closed form; 1e-6 leaves room for the h⁴
// tracking error added on top.
constexpr double kTransientRelative = 1e-6;
// Leg forces of the forward run vs the inverse run: the commanded acceleration differs from q̈_ref by
// Kp ε + Kd ε̇ ≈ 1.3e2 · kTrackingBound = 2.6e-8 rad/s², and a leg force moves by at most ~50 N per
// rad/s² of ring or platform acceleration (inertias 6..22 kg·m² over hinge levers of ~0.4 m): 1.3e-6 N.
constexpr double kForceTolerance = 2e-6;  // N (and N·m for the ring torques)
constexpr double kRate = 100.0;           // Hz
constexpr double kOmegaN = 10.0;          // rad/s, √kDefaultKp

ref::Vec9 perturbation() {
  ref::Vec9 p;
  p << 0.01, -0.005, 0.004, 0.02, -0.01, 0.015, 0.05, -0.04, 0.03;
  return p;
}

ClosedLoopRun run_paper(double duration, const ClosedLoopOptions& options, Engine engine = Engine::Generated) {
  const Solver solver(ref::default_params(), engine);
  const MotionFunction reference = paper_motion;
  return simulate_closed_loop(solver, reference, make_sample_grid(duration, kRate), options);
}

double max_abs_error(const ClosedLoopRun& run) {
  double worst = 0.0;
  for (const ref::Vec9& e : run.errors) worst = std::max(worst, e.cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

TEST_CASE("The closed loop converges to the paper scenario from a perturbed start", "[simulation][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const ClosedLoopRun run = run_paper(10.0, options);
  REQUIRE(run.samples.size() == 1001);
  CHECK(run.rk4_steps == 4000);
  CHECK(run.errors.front().isApprox(-perturbation()));  // e = q_ref − q
  const ref::Vec9 final_error = run.errors.back().cwiseAbs();
  CAPTURE(final_error.transpose());
  CHECK(final_error.maxCoeff() <= kFinalErrorBound);

  // The closed form of the critically damped error, e(t) = e0 (1 + ωn t) e^{−ωn t}, at t = 1 s (sample 100).
  const double t = run.samples[100].t;
  const ref::Vec9 expected = -perturbation() * (1.0 + kOmegaN * t) * std::exp(-kOmegaN * t);
  for (int i = 0; i < 9; ++i) {
    CAPTURE(i, run.errors[100][i], expected[i]);
    CHECK(std::abs(run.errors[100][i] - expected[i]) <= kTransientRelative * std::abs(expected[i]) + kTrackingBound);
  }
}

TEST_CASE("Without perturbation the closed loop tracks up to RK4's h^4 error", "[simulation][closed-loop]") {
  ClosedLoopOptions coarse;
  ClosedLoopOptions fine;
  fine.substeps = 2 * coarse.substeps;
  const double coarse_error = max_abs_error(run_paper(10.0, coarse));
  const double fine_error = max_abs_error(run_paper(10.0, fine));
  CAPTURE(coarse_error, fine_error);
  CHECK(coarse_error <= kTrackingBound);
  // Halving h divides a truncation error by 2⁴ = 16.
  CHECK(coarse_error / fine_error > 12.0);
  CHECK(coarse_error / fine_error < 22.0);
}

TEST_CASE("A forward run without perturbation reproduces the inverse run's efforts", "[simulation][closed-loop]") {
  for (const Engine engine : {Engine::Generated, Engine::Reference}) {
    CAPTURE(engine == Engine::Generated ? "generated" : "reference");
    const Solver solver(ref::default_params(), engine);
    const SampleGrid grid = make_sample_grid(10.0, kRate);
    const std::vector<Sample> inverse = sample_motion(solver, paper_motion, grid);
    const ClosedLoopRun forward = simulate_closed_loop(solver, paper_motion, grid, ClosedLoopOptions{});
    double force_gap = 0.0, torque_gap = 0.0;
    for (std::size_t k = 0; k < grid.count; ++k) {
      force_gap = std::max(force_gap, (forward.samples[k].F - inverse[k].F).cwiseAbs().maxCoeff());
      torque_gap = std::max(torque_gap, (forward.samples[k].M - inverse[k].M).cwiseAbs().maxCoeff());
    }
    CAPTURE(force_gap, torque_gap);
    CHECK(force_gap <= kForceTolerance);
    CHECK(torque_gap <= kForceTolerance);
  }
}

TEST_CASE("The commanded acceleration is the feed-forward plus PD feedback", "[simulation][closed-loop]") {
  MotionState reference;
  reference.q = ref::Vec9::Constant(1.0);
  reference.qd = ref::Vec9::Constant(2.0);
  reference.qdd = ref::Vec9::Constant(3.0);
  const ref::Vec9 qdd = commanded_acceleration(reference, ref::Vec9::Zero(), ref::Vec9::Zero(), {4.0, 5.0});
  CHECK(qdd.isApprox(ref::Vec9::Constant(3.0 + 5.0 * 2.0 + 4.0 * 1.0)));
}

TEST_CASE("Closed-loop options are checked and name the offending option", "[simulation][closed-loop]") {
  using Catch::Matchers::Contains;
  ClosedLoopOptions options;
  CHECK_NOTHROW(check_closed_loop_options(options, kRate));
  options.gains.kp = -1.0;
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate); }), Contains("--kp"));
  options.gains = {100.0, std::nan("")};
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate); }), Contains("--kd"));
  options.gains = {};
  options.substeps = 0;
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate); }), Contains("--substeps"));
  options.substeps = 1;
  options.perturbation[4] = std::numeric_limits<double>::infinity();
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate); }),
             Contains("--perturb: element 5"));
}

TEST_CASE("Substeps too few for RK4's stability region are refused with the number needed",
          "[simulation][closed-loop]") {
  // Kp = 1e6 /s², Kd = 2e3 /s: double eigenvalue −1000 /s. At 100 Hz RK4 needs h·1000 <= 2.785, i.e.
  // h <= 2.785 ms: 4 substeps (2.5 ms) are the least.
  const TrackingGains stiff{1e6, 2e3};
  CHECK(min_stable_substeps(stiff, kRate) == 4);
  CHECK(min_stable_substeps({}, kRate) == 1);
  ClosedLoopOptions options;
  options.gains = stiff;
  options.substeps = 3;
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate); }),
             Catch::Matchers::Contains("use --substeps 4 or more"));
}

TEST_CASE("The closed-loop CSV appends e1..e9 to the trajectory columns", "[simulation][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const ClosedLoopRun run = run_paper(0.5, options);
  std::ostringstream out;
  write_closed_loop_csv(out, run.samples, run.errors);
  const test::CsvTable table = test::parse_csv(out.str());
  CHECK(table.header == closed_loop_csv_header());
  CHECK_THAT(table.header, Catch::Matchers::EndsWith(",M1,M2,M3,e1,e2,e3,e4,e5,e6,e7,e8,e9"));
  REQUIRE(table.rows.size() == run.samples.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    REQUIRE(table.rows[k].size() == static_cast<std::size_t>(kClosedLoopCsvColumns));
    for (int i = 0; i < 9; ++i) {
      CHECK(table.rows[k][static_cast<std::size_t>(kCsvColumnError - 1 + i)] == run.errors[k][i]);  // round trip
      CHECK(table.rows[k][static_cast<std::size_t>(1 + i)] == run.samples[k].q[i]);
    }
  }
}

TEST_CASE("The tracking summary gives the largest and final error and the settling time",
          "[simulation][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const ClosedLoopRun run = run_paper(3.0, options);
  const TrackingSummary summary = summarize_tracking(run, options, kRate);
  CHECK(summary.largest[6].value == Approx(0.05));
  CHECK(summary.largest[6].t == 0.0);
  CHECK(summary.final_error == run.errors.back().cwiseAbs());
  // The largest error (|e0| = 0.05, q7) falls below 1e-6 when (1 + 10 t) e^{−10 t} = 2e-5: t = 1.35 s.
  REQUIRE(summary.settled_at);
  CHECK(*summary.settled_at == Approx(1.35).margin(0.015));
  const std::string text = format_tracking_report(summary);
  CHECK_THAT(text, Catch::Matchers::Contains("q̈* = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q)"));
  CHECK_THAT(text, Catch::Matchers::Contains("| q7 | 0.05 rad | 0 |"));
}

TEST_CASE("The closed-loop pipeline writes the CSV with error columns and a report with the tracking section",
          "[simulation][closed-loop]") {
  const test::TempDir dir("closed-loop-pipeline");
  SimulateOptions options;
  options.duration = 2.0;
  options.out_dir = (dir.path() / "out").string();
  options.plots = false;
  ClosedLoopOptions closed_loop;
  closed_loop.perturbation = perturbation();
  std::ostringstream out, err;
  const Solver solver(ref::default_params(), Engine::Generated);
  CHECK(run_closed_loop_simulate(solver, options, closed_loop, out, err) == kExitSuccess);
  const test::CsvTable table = test::parse_csv(test::read_text(dir.path() / "out" / "trajectory.csv"));
  CHECK(table.header == closed_loop_csv_header());
  CHECK(table.rows.size() == 201);
  CHECK(test::read_text(dir.path() / "out" / "report.md") == out.str());
  CHECK_THAT(out.str(), Catch::Matchers::Contains("## Tracking") && Catch::Matchers::Contains("closed-loop"));
  CHECK_THAT(err.str(), Catch::Matchers::Contains("RK4 steps"));
}

}  // namespace flightsim
