// Tests - sample grid, sampling loop and the trajectory.csv writer.
#include "runtime/motion/sampling.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <catch2/catch.hpp>

#include "params/params.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/trajectory_csv.h"
#include "support/csv_reader.h"
#include "support/input_error.h"

namespace flightsim {
namespace {

// MODEL.md "Default parameters": home leg length and static leg force, quoted to 5 significant digits.
constexpr double kHomeLeg = 1.1427;      // m
constexpr double kStaticForce = 466.93;  // N
constexpr double kQuotedDigits = 1e-4;   // relative, for a 5-digit quote

const std::string kExpectedHeader =
    "t,q1,q2,q3,q4,q5,q6,q7,q8,q9,qd1,qd2,qd3,qd4,qd5,qd6,qd7,qd8,qd9,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,qdd7,qdd8,qdd9,"
    "L1,L2,L3,L4,L5,L6,Ld1,Ld2,Ld3,Ld4,Ld5,Ld6,F1,F2,F3,F4,F5,F6,M1,M2,M3";

std::vector<double> columns(const Sample& s) {
  std::vector<double> c{s.t};
  auto add = [&c](const auto& v) {
    for (int i = 0; i < v.size(); ++i) c.push_back(v[i]);
  };
  add(s.q);
  add(s.qd);
  add(s.qdd);
  add(s.L);
  add(s.Ld);
  add(s.F);
  add(s.M);
  return c;
}

}  // namespace

TEST_CASE("The sample grid runs from 0 to the duration inclusive at k / rate", "[simulation][sampling]") {
  const SampleGrid grid = make_sample_grid(2.0, 50.0);
  CHECK(grid.count == 101);
  CHECK(grid.time(0) == 0.0);
  CHECK(grid.time(1) == 1.0 / 50.0);
  CHECK(grid.time(100) == 2.0);
  CHECK(grid.duration() == 2.0);
  CHECK(make_sample_grid(0.07, 100.0).count == 8);  // 0.07·100 = 7.000000000000001 in doubles
  CHECK(make_sample_grid(50.0, 1000.0).count == 50001);
}

TEST_CASE("Durations and rates that do not give a whole number of samples are rejected", "[simulation][sampling]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(0.105, 100.0); }), Contains("--duration/--rate"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(-1.0, 100.0); }), Contains("--duration"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(0.0, 100.0); }), Contains("--duration"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(std::nan(""), 100.0); }), Contains("--duration"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(1.0, 0.0); }), Contains("--rate"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(1.0, std::numeric_limits<double>::infinity()); }),
             Contains("--rate"));
  CHECK_THAT(test::input_error_message([&] { make_sample_grid(1e6, 1000.0); }), Contains("at most"));
}

TEST_CASE("Sampling the spin scenario at rest reproduces MODEL.md's home leg length and static force",
          "[simulation][sampling]") {
  const Solver solver(params::default_params(), Engine::Reference);
  const std::vector<Sample> samples = sample_motion(solver, spin_scenario().evaluate, make_sample_grid(1.0, 10.0));
  REQUIRE(samples.size() == 11);
  CHECK(samples[3].t == 3.0 / 10.0);
  const Sample& home = samples.front();  // the spin profile starts at rest at home
  for (int i = 0; i < 6; ++i) {
    CHECK(home.L[i] == Approx(kHomeLeg).epsilon(kQuotedDigits));
    CHECK(home.F[i] == Approx(kStaticForce).epsilon(kQuotedDigits));
    CHECK(home.Ld[i] == 0.0);
  }
}

TEST_CASE("trajectory.csv has the interface header and round-trips every number exactly", "[simulation][csv]") {
  CHECK(trajectory_csv_header() == kExpectedHeader);
  const Solver solver(params::default_params(), Engine::Reference);
  std::vector<Sample> samples = sample_motion(solver, paper_motion, make_sample_grid(2.0, 50.0));
  samples[1].q[0] = -0.0;  // edge cases of number printing
  samples[2].q[1] = 1e-300;
  samples[3].q[2] = 0.1 + 0.2;
  std::ostringstream out;
  write_trajectory_csv(out, samples);
  const test::CsvTable table = test::parse_csv(out.str());
  CHECK(table.header == kExpectedHeader);
  REQUIRE(table.rows.size() == 101);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    INFO("row " << k + 2);
    REQUIRE(table.rows[k].size() == static_cast<std::size_t>(kCsvColumns));
    CHECK(table.rows[k] == columns(samples[k]));
  }
  CHECK(std::signbit(table.rows[1][1]));
}

}  // namespace flightsim
