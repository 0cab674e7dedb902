// Tests - the closed-loop source (runtime/motion/closed_loop.h): convergence from a perturbed start, exact
// tracking without one, the inverse run's efforts reproduced, option checks. Its CSV columns and report
// section are tested in tests/output/tracking_output_test.cpp, the pipeline in tests/pipeline/.
#include "runtime/motion/closed_loop.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include <catch2/catch.hpp>

#include "runtime/motion/scenario.h"
#include "support/input_error.h"

namespace flightsim {
namespace {

// Tracking error of RK4 on the paper scenario without perturbation. The controller makes the error
// dynamics linear and exact, so only RK4's truncation remains: O(h⁴ |q_ref⁽⁴⁾|) with the rings'
// 0.5 (π/2)⁴ = 3.0 rad/s⁴ and h = 2.5 ms (100 Hz × 4 substeps): 1.2e-10 rad; measured 5.6e-11 rad.
constexpr double kTrackingBound = 2e-10;  // rad, m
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

params::Vec9 perturbation() {
  params::Vec9 p;
  p << 0.01, -0.005, 0.004, 0.02, -0.01, 0.015, 0.05, -0.04, 0.03;
  return p;
}

Run run_paper(double duration, const ClosedLoopOptions& options, Engine engine = Engine::Generated) {
  const Solver solver(params::default_params(), engine);
  const MotionFunction reference = paper_motion;
  return simulate_closed_loop(solver, reference, make_sample_grid(duration, kRate), options);
}

double max_abs_error(const Run& run) {
  double worst = 0.0;
  for (const params::VecQ& e : run.tracking_errors) worst = std::max(worst, e.cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

TEST_CASE("The closed loop converges to the paper scenario from a perturbed start", "[simulation][closed-loop]") {
  ClosedLoopOptions options;
  options.perturbation = perturbation();
  const Run run = run_paper(10.0, options);
  REQUIRE(run.samples.size() == 1001);
  REQUIRE(run.tracking_errors.size() == 1001);
  CHECK(rk4_steps(options, run.samples.size()) == 4000);
  CHECK(run.tracking_errors.front().isApprox(-perturbation()));  // e = q_ref − q
  const params::Vec9 final_error = run.tracking_errors.back().cwiseAbs();
  CAPTURE(final_error.transpose());
  CHECK(final_error.maxCoeff() <= kFinalErrorBound);

  // The closed form of the critically damped error, e(t) = e0 (1 + ωn t) e^{−ωn t}, at t = 1 s (sample 100).
  const double t = run.samples[100].t;
  const params::Vec9 expected = -perturbation() * (1.0 + kOmegaN * t) * std::exp(-kOmegaN * t);
  for (int i = 0; i < 9; ++i) {
    CAPTURE(i, run.tracking_errors[100][i], expected[i]);
    CHECK(std::abs(run.tracking_errors[100][i] - expected[i]) <=
          kTransientRelative * std::abs(expected[i]) + kTrackingBound);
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
    const Solver solver(params::default_params(), engine);
    const SampleGrid grid = make_sample_grid(10.0, kRate);
    const std::vector<Sample> inverse = sample_motion(solver, paper_motion, grid);
    const Run forward = simulate_closed_loop(solver, paper_motion, grid, ClosedLoopOptions{});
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
  reference.q = params::Vec9::Constant(1.0);
  reference.qd = params::Vec9::Constant(2.0);
  reference.qdd = params::Vec9::Constant(3.0);
  const params::Vec9 qdd = commanded_acceleration(reference, params::Vec9::Zero(), params::Vec9::Zero(), {4.0, 5.0});
  CHECK(qdd.isApprox(params::Vec9::Constant(3.0 + 5.0 * 2.0 + 4.0 * 1.0)));
}

TEST_CASE("Closed-loop options are checked and name the offending option", "[simulation][closed-loop]") {
  using Catch::Matchers::Contains;
  ClosedLoopOptions options;
  CHECK_NOTHROW(check_closed_loop_options(options, kRate, 9));
  options.gains.kp = -1.0;
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate, 9); }), Contains("--kp"));
  options.gains = {100.0, std::nan("")};
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate, 9); }), Contains("--kd"));
  options.gains = {};
  options.substeps = 0;
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate, 9); }), Contains("--substeps"));
  options.substeps = 1;
  options.perturbation = params::VecQ::Zero(9);
  options.perturbation[4] = std::numeric_limits<double>::infinity();
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate, 9); }),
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
  CHECK_THAT(test::input_error_message([&] { check_closed_loop_options(options, kRate, 9); }),
             Catch::Matchers::Contains("use --substeps 4 or more"));
}

}  // namespace flightsim
