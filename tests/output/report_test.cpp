// Tests - the report's numbers against the same quantities recomputed from trajectory.csv read back.
#include "runtime/output/report.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <catch2/catch.hpp>

#include "params/params.h"
#include "runtime/engine/conditioning.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/trajectory_csv.h"
#include "support/csv_reader.h"

namespace flightsim {
namespace {

// The report and the CSV hold the same doubles (shortest round-trip printing), so extremes must agree
// exactly. The static case's coupling difference is pure rounding of two 6×6 solves of ~500 N forces.
constexpr double kStaticCouplingTolerance = 1e-9;  // N

// Extreme of one CSV column over all rows; first occurrence wins, like the report.
Extreme column_extreme(const test::CsvTable& table, int column, bool largest, bool absolute) {
  Extreme e{table.rows.front()[static_cast<std::size_t>(column)], table.rows.front()[0]};
  for (const auto& row : table.rows) {
    const double v = row[static_cast<std::size_t>(column)];
    const double key = absolute ? std::abs(v) : v;
    const double best = absolute ? std::abs(e.value) : e.value;
    if (largest ? key > best : key < best) e = {v, row[0]};
  }
  return e;
}

void check_extreme(const Extreme& reported, const Extreme& recomputed, const std::string& what) {
  INFO(what << ": report " << reported.value << " at " << reported.t << " s, CSV " << recomputed.value << " at "
            << recomputed.t << " s");
  CHECK(reported.value == recomputed.value);
  CHECK(reported.t == recomputed.t);
}

Sample sample_with_legs(double t, double length_leg2) {
  Sample s;
  s.t = t;
  s.q.setZero(9);
  s.qd.setZero(9);
  s.qdd.setZero(9);
  s.L.setConstant(1.1);
  s.L[1] = length_leg2;
  s.Ld.setZero();
  s.F.setZero();
  s.M.setZero(3);
  return s;
}

}  // namespace

TEST_CASE("The report's extremes equal those recomputed from trajectory.csv read back", "[simulation][report]") {
  const params::Params params = params::default_params();
  const Solver solver(params, Engine::Reference);
  const std::vector<Sample> samples = sample_motion(solver, paper_motion, make_sample_grid(10.0, 50.0));
  const Report report = compute_report(params, samples, {"paper scenario", "built-in defaults", "reference", 50.0});
  std::ostringstream csv;
  write_trajectory_csv(csv, samples);
  const test::CsvTable table = test::parse_csv(csv.str());
  REQUIRE(table.rows.size() == samples.size());

  for (int i = 0; i < 6; ++i) {
    const auto leg = static_cast<std::size_t>(i);
    const std::string name = "leg " + std::to_string(i + 1);
    check_extreme(report.leg_forces[leg].max, column_extreme(table, kCsvColumnF - 1 + i, true, false), name + " max F");
    check_extreme(report.leg_forces[leg].min, column_extreme(table, kCsvColumnF - 1 + i, false, false),
                  name + " min F");
    check_extreme(report.leg_lengths[leg].max, column_extreme(table, kCsvColumnL - 1 + i, true, false),
                  name + " max L");
    check_extreme(report.leg_lengths[leg].min, column_extreme(table, kCsvColumnL - 1 + i, false, false),
                  name + " min L");
  }
  for (int k = 0; k < 3; ++k)
    check_extreme(report.ring_torques[static_cast<std::size_t>(k)],
                  column_extreme(table, kCsvColumnM - 1 + k, true, true), "ring " + std::to_string(k + 1));

  double min_cos = 2.0, at = -1.0;
  for (const auto& row : table.rows) {
    if (std::abs(std::cos(row[8])) < min_cos) {
      min_cos = std::abs(std::cos(row[8]));
      at = row[0];
    }
  }
  // |det W| is cos q8 for the default axes up to rounding: W's columns are unit vectors rotated by up to
  // three rotations (each entry within ~10 ε) and its determinant adds a dozen roundings, so 100 ε.
  // Equal minima (the paper's q8 peaks every 2 s) may then be told apart by rounding alone, so the
  // reported time is checked by |cos q8| there rather than against the first such time.
  constexpr double kDeterminantTolerance = 100 * std::numeric_limits<double>::epsilon();
  REQUIRE(report.gimbal);
  CHECK(std::abs(report.gimbal->min_abs_determinant - min_cos) <= kDeterminantTolerance);
  for (const auto& row : table.rows)
    if (row[0] == report.gimbal->t) CHECK(std::abs(std::cos(row[8])) <= min_cos + kDeterminantTolerance);
  CHECK(at >= 0.0);

  double max_force = 0.0;
  for (const auto& row : table.rows)
    for (int i = 0; i < 6; ++i)
      max_force = std::max(max_force, std::abs(row[static_cast<std::size_t>(kCsvColumnF - 1 + i)]));
  CHECK(report.coupling.max_abs_force == max_force);
  CHECK(report.coupling.max_difference > 0.0);  // the paper's rings move: their Ḣ matters
  CHECK(report.coupling.percent == Approx(100.0 * report.coupling.max_difference / max_force));
  CHECK(report.sample_count == 501);
  CHECK(report.duration == 10.0);
  CHECK(report.violations.empty());  // the paper scenario stays inside 0.90 – 1.40 m
  // The paper's poses stay far from any leg singularity (cond 3.1 at home, < 10 over the workspace box).
  CHECK(report.conditioning.max_condition > 3.0);
  CHECK(report.conditioning.max_condition < 10.0);
  CHECK(format_report(report).find("(well conditioned: warnings start above 1000)") != std::string::npos);
}

TEST_CASE("A run that turns the platform towards its torsion singularity is flagged", "[simulation][report]") {
  params::Params params = params::default_params();
  params.limits.reset();  // q6 = pi/2 lies beyond the default stroke limits
  const Solver solver(params, Engine::Reference);
  const MotionFunction yaw_up = [](double t) {
    MotionState m = MotionState::at_rest(9);
    m.q(5) = t;  // reaches 1.57 rad, 8e-4 rad short of pi/2
    m.qd(5) = 1.0;
    return m;
  };
  const std::vector<Sample> samples = sample_motion(solver, yaw_up, make_sample_grid(1.57, 100.0));
  const Report report = compute_report(params, samples, {"yaw", "no limits", "reference", 100.0});
  CHECK(report.conditioning.max_condition > kNearSingularCondition);
  CHECK(report.conditioning.t == samples.back().t);
  CHECK(format_report(report).find("**near a leg singularity**") != std::string::npos);
}

TEST_CASE("The neglected coupling vanishes when nothing moves", "[simulation][report]") {
  const params::Params params = params::default_params();
  const Solver solver(params, Engine::Reference);
  const MotionFunction at_rest = [](double) { return MotionState::at_rest(9); };
  const std::vector<Sample> samples = sample_motion(solver, at_rest, make_sample_grid(1.0, 10.0));
  const Report report = compute_report(params, samples, {"rest", "built-in defaults", "reference", 10.0});
  CHECK(report.coupling.max_difference <= kStaticCouplingTolerance);
  CHECK(report.gimbal->min_abs_determinant == 1.0);
}

TEST_CASE("Consecutive samples outside the leg limits are summarized as intervals", "[simulation][report]") {
  const std::vector<double> leg2{1.0, 1.2, 1.31, 1.35, 1.32, 1.2, 0.85, 0.8, 1.0, 1.33};
  std::vector<Sample> samples;
  for (std::size_t k = 0; k < leg2.size(); ++k)
    samples.push_back(sample_with_legs(0.1 * static_cast<double>(k), leg2[k]));
  const auto v = find_limit_violations(samples, {0.9, 1.3});
  REQUIRE(v.size() == 3);
  CHECK(v[0].leg == 2);
  CHECK_FALSE(v[0].below_min);
  CHECK(v[0].limit == 1.3);
  CHECK(v[0].t_start == samples[2].t);
  CHECK(v[0].t_end == samples[4].t);
  CHECK(v[0].samples == 3);
  CHECK(v[0].worst.value == 1.35);
  CHECK(v[0].worst.t == samples[3].t);
  CHECK(v[1].below_min);
  CHECK(v[1].samples == 2);
  CHECK(v[1].worst.value == 0.8);
  CHECK(v[2].t_start == samples[9].t);  // a run still open at the end is closed
  CHECK(v[2].samples == 1);
}

TEST_CASE("Samples with non-finite solver results are counted as a numerical failure", "[simulation][report]") {
  std::vector<Sample> samples;
  for (int k = 0; k < 4; ++k) samples.push_back(sample_with_legs(0.5 * k, 1.1));
  samples[2].F[3] = std::numeric_limits<double>::quiet_NaN();
  samples[3].M[0] = std::numeric_limits<double>::infinity();
  const Report report = compute_report(params::default_params(), samples, {"m", "p", "reference", 2.0});
  CHECK(report.non_finite.count == 2);
  CHECK(report.non_finite.first_t == 1.0);
  CHECK_THAT(format_report(report),
             Catch::Matchers::Contains("Numerical failure") && Catch::Matchers::Contains("first at t = 1 s"));
}

TEST_CASE("The markdown report states every quantity with its unit", "[simulation][report]") {
  const params::Params params = params::default_params();
  const Solver solver(params, Engine::Reference);
  const std::vector<Sample> samples = sample_motion(solver, spin_scenario().evaluate, make_sample_grid(60.0, 10.0));
  const std::string text =
      format_report(compute_report(params, samples, {"spin scenario", "p.json", "reference", 10.0}));
  using Catch::Matchers::Contains;
  CHECK_THAT(text, Contains("spin scenario") && Contains("p.json") && Contains("max F (N)") &&
                       Contains("largest abs M (N·m)") && Contains("leg_min = 0.9 m") && Contains("No leg leaves") &&
                       Contains("min |det W| = 0.0871557 at t = 18 s") && Contains("85°") &&
                       Contains("% of the largest |F|"));
}

}  // namespace flightsim
