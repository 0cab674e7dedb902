// In-process CLI tests on machines other than the default: a plain hexapod (0 rings, hinge points
// off the plane, off-centre platform mass), one ring about a tilted axis, two rings with an
// off-centre cabin, and a kinematics-only file. Sizes of every argument and result follow the file's
// 6 + n coordinates, both engines answer for every ring count and agree, and bad input exits 2.
#include <cmath>
#include <filesystem>
#include <fstream>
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
#include "runtime/output/trajectory_csv.h"

namespace {

using flightsim::test::CliRun;
using flightsim::test::run_flightsim;

constexpr std::uint64_t kSeed = 6060;
constexpr int kStates = 10;
// As in app_test.cpp: the engines evaluate one model in different operation orders, and the results
// pass through a 6x6 leg solve and (fd) the mass-matrix solve, both of condition number ~1e2..1e3 at
// these states, so they agree to ~1e3 eps relative; 1e-10 leaves a margin of 4 digits. Ring torques
// are sums of the same terms as the leg moments (forces times lever arms of at most ~1 m), so their
// scale is max(|F| · 1 m, |M|).
constexpr double kEngineRelativeTolerance = 1e-10;
// id then fd through printed text (round-trip precision): two such solves, ~1e3 eps · |q̈|.
constexpr double kRoundTripTolerance = 1e-9;
// fk stops at a leg residual of kFkTolerance; near home |J⁻¹| = O(1), so 1e-10 m or rad.
constexpr double kFkPoseTolerance = 1e-10;

struct Machine {
  std::string file;
  int rings;
};

std::string fixture(const std::string& name) { return std::string(FLIGHTSIM_CLI_FIXTURES) + "/" + name; }

const std::vector<Machine>& machines() {
  static const std::vector<Machine> list{
      {fixture("plain_hexapod.json"), 0}, {fixture("tilted_ring.json"), 1}, {fixture("offset_cabin.json"), 2}};
  return list;
}

using flightsim::test::check_success;
using flightsim::test::join;
using flightsim::test::to_vector;

void check_bad_input(const std::vector<std::string>& arguments, const std::string& message) {
  const CliRun result = run_flightsim(arguments);
  CAPTURE(arguments, result.out, result.err);
  CHECK(result.exit_status == flightsim::cli::kExitBadInput);
  CHECK(result.out.empty());
  CHECK(result.err.find(message) != std::string::npos);
}

// A state of 6 + rings coordinates: the pose within a few cm and degrees of home, rings anywhere.
Eigen::VectorXd random_state(std::mt19937_64& generator, int rings, double pose_scale, double ring_scale) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd q(6 + rings);
  for (int i = 0; i < q.size(); ++i)
    q[i] = unit(generator) * (i < 3 ? pose_scale : i < 6 ? 2 * pose_scale : ring_scale);
  return q;
}

std::vector<std::string> with_engine(std::vector<std::string> arguments, const Machine& machine, const char* engine) {
  arguments.insert(arguments.end(), {"--config", machine.file, "--engine", engine});
  return arguments;
}

// fd's efforts arguments: no --M without rings.
std::vector<std::string> fd_arguments(const std::string& q, const std::string& qd, const nlohmann::json& efforts) {
  std::vector<std::string> arguments{"fd", "--q", q, "--qd", qd, "--F", join(to_vector(efforts.at("F")))};
  const Eigen::VectorXd torques = to_vector(efforts.at("M"));
  if (torques.size() > 0) arguments.insert(arguments.end(), {"--M", join(torques)});
  return arguments;
}

}  // namespace

TEST_CASE("id and fd take and print 6 + n values, and both engines agree, for 0, 1 and 2 rings", "[cli][general]") {
  std::mt19937_64 generator(kSeed);
  for (const Machine& machine : machines()) {
    CAPTURE(machine.file);
    for (int sample = 0; sample < kStates; ++sample) {
      const std::string q = join(random_state(generator, machine.rings, 0.03, 3.0));
      const std::string qd = join(random_state(generator, machine.rings, 0.1, 1.0));
      const Eigen::VectorXd qdd = random_state(generator, machine.rings, 0.5, 2.0);
      CAPTURE(sample, q, qd, qdd.transpose());
      const std::vector<std::string> id{"id", "--q", q, "--qd", qd, "--qdd", join(qdd)};
      const nlohmann::json generated = check_success(with_engine(id, machine, "generated"));
      const nlohmann::json reference = check_success(with_engine(id, machine, "reference"));
      const Eigen::VectorXd f_gen = to_vector(generated.at("F")), f_ref = to_vector(reference.at("F"));
      const Eigen::VectorXd m_gen = to_vector(generated.at("M")), m_ref = to_vector(reference.at("M"));
      REQUIRE(m_gen.size() == machine.rings);
      REQUIRE(m_ref.size() == machine.rings);
      const double scale = std::max(f_ref.cwiseAbs().maxCoeff(), m_ref.size() ? m_ref.cwiseAbs().maxCoeff() : 0.0);
      CAPTURE(f_gen.transpose(), f_ref.transpose(), m_gen.transpose(), m_ref.transpose());
      CHECK((f_gen - f_ref).cwiseAbs().maxCoeff() <= kEngineRelativeTolerance * scale);
      if (machine.rings > 0) CHECK((m_gen - m_ref).cwiseAbs().maxCoeff() <= kEngineRelativeTolerance * scale);

      for (const char* engine : {"generated", "reference"}) {
        CAPTURE(engine);
        const nlohmann::json result = check_success(with_engine(fd_arguments(q, qd, reference), machine, engine));
        const Eigen::VectorXd recovered = to_vector(result.at("qdd"));
        REQUIRE(recovered.size() == 6 + machine.rings);
        CAPTURE(recovered.transpose());
        CHECK((recovered - qdd).cwiseAbs().maxCoeff() <= kRoundTripTolerance * (1.0 + qdd.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST_CASE("id on a plain hexapod prints an empty M", "[cli][general]") {
  const Machine& hexapod = machines().front();
  const std::string zeros = join(Eigen::VectorXd::Zero(6));
  for (const char* engine : {"generated", "reference"}) {
    const CliRun result =
        run_flightsim(with_engine({"id", "--q", zeros, "--qd", zeros, "--qdd", zeros}, hexapod, engine));
    CAPTURE(engine, result.err);
    REQUIRE(result.exit_status == flightsim::cli::kExitOk);
    CHECK(result.out.find("\"M\":[]") != std::string::npos);
  }
}

TEST_CASE("fk recovers poses from ik's legs for any hinge layout, with both engines", "[cli][general]") {
  std::mt19937_64 generator(kSeed + 1);
  for (const Machine& machine : machines()) {
    for (const char* engine : {"generated", "reference"}) {
      CAPTURE(machine.file, engine);
      for (int sample = 0; sample < kStates; ++sample) {
        const Eigen::VectorXd pose = random_state(generator, 0, 0.03, 0.0);
        CAPTURE(pose.transpose());
        const nlohmann::json legs = check_success(with_engine({"ik", "--pose", join(pose)}, machine, engine));
        const nlohmann::json result =
            check_success(with_engine({"fk", "--legs", join(to_vector(legs.at("L")))}, machine, engine));
        CHECK(result.at("residual").get<double>() <= flightsim::cli::kFkTolerance);
        CHECK((to_vector(result.at("pose")) - pose).cwiseAbs().maxCoeff() <= kFkPoseTolerance);
      }
    }
  }
}

TEST_CASE("A wrong number of values names the argument and this machine's count", "[cli][general]") {
  const Machine& two_rings = machines()[2];
  const std::string nine = join(Eigen::VectorXd::Zero(9)), eight = join(Eigen::VectorXd::Zero(8));
  check_bad_input({"id", "--config", two_rings.file, "--q", nine, "--qd", eight, "--qdd", eight},
                  fmt::format("--q: expected 8 values (6 + 2 rings of {}), got 9", two_rings.file));
  check_bad_input({"id", "--config", two_rings.file, "--q", eight, "--qd", eight, "--qdd", nine},
                  fmt::format("--qdd: expected 8 values (6 + 2 rings of {}), got 9", two_rings.file));
  check_bad_input({"fd", "--config", two_rings.file, "--q", eight, "--qd", eight, "--F", "0,0,0,0,0,0", "--M", "0,0,0"},
                  "--M: expected 2 values");
  check_bad_input({"fd", "--config", two_rings.file, "--q", eight, "--qd", eight, "--F", "0,0,0,0,0,0"},
                  "--M is required");
  const Machine& hexapod = machines().front();
  const std::string six = join(Eigen::VectorXd::Zero(6));
  check_bad_input({"fd", "--config", hexapod.file, "--q", six, "--qd", six, "--F", "0,0,0,0,0,0", "--M", "0"},
                  "--M: " + hexapod.file + " has no rings");
  check_bad_input({"id", "--config", hexapod.file, "--q", nine, "--qd", six, "--qdd", six},
                  fmt::format("--q: expected 6 values (6 + 0 rings of {}), got 9", hexapod.file));
  check_bad_input(
      {"simulate", "--config", hexapod.file, "--dynamics", "forward", "--perturb", nine, "--no-plots", "--duration",
       "0.02", "--out", (std::filesystem::temp_directory_path() / "flightsim_perturb").string()},
      "--perturb: expected 6 values");
}

TEST_CASE("A kinematics-only file serves ik and fk; id, fd and simulate exit 2 naming platform", "[cli][general]") {
  const std::string file = fixture("kinematics_only.json");
  const nlohmann::json legs = check_success({"ik", "--config", file, "--pose", "0.01,0,0.02,0,0.03,0"});
  check_success({"fk", "--config", file, "--legs", join(to_vector(legs.at("L")))});
  const std::string six = join(Eigen::VectorXd::Zero(6));
  check_bad_input({"id", "--config", file, "--q", six, "--qd", six, "--qdd", six}, "platform");
  check_bad_input({"fd", "--config", file, "--q", six, "--qd", six, "--F", "1,1,1,1,1,1"}, "platform");
  check_bad_input({"simulate", "--config", file, "--no-plots", "--duration", "0.1", "--out",
                   (std::filesystem::temp_directory_path() / "flightsim_kinematics_only").string()},
                  "platform");
}

TEST_CASE("simulate writes q1..q(6+n), M1..Mn and a report with only the rings that exist", "[cli][general]") {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "flightsim_machines_test";
  for (const Machine& machine : machines()) {
    for (const char* engine : {"generated", "reference"}) {
      CAPTURE(machine.file, engine);
      const std::filesystem::path dir = root / fmt::format("rings_{}_{}", machine.rings, engine);
      std::filesystem::remove_all(dir);
      const CliRun result =
          run_flightsim({"simulate", "--config", machine.file, "--engine", engine, "--scenario", "spin", "--duration",
                         "0.2", "--rate", "50", "--no-plots", "--out", dir.string()});
      CAPTURE(result.err);
      REQUIRE(result.exit_status == flightsim::cli::kExitOk);
      std::ifstream csv(dir / "trajectory.csv");
      std::string header, row;
      REQUIRE(std::getline(csv, header));
      CHECK(header == flightsim::trajectory_csv_header(flightsim::CsvColumns::Trajectory, machine.rings));
      CHECK(header.find(fmt::format(",q{},", 6 + machine.rings)) != std::string::npos);
      CHECK(header.find(fmt::format(",q{},", 7 + machine.rings)) == std::string::npos);
      std::size_t rows = 0;
      while (std::getline(csv, row)) {
        ++rows;
        CHECK(std::count(row.begin(), row.end(), ',') + 1 == flightsim::CsvLayout::of(machine.rings).columns);
      }
      CHECK(rows == 11);
      CHECK((result.out.find("## Ring torques") != std::string::npos) == (machine.rings > 0));
      CHECK(result.out.find("Gimbal singularity") == std::string::npos);  // only three rings have one
    }
  }
}

TEST_CASE("The default machine's CSV header is unchanged", "[cli][general]") {
  std::string expected = "t";
  for (const char* group : {"q", "qd", "qdd"})
    for (int i = 1; i <= 9; ++i) expected += fmt::format(",{}{}", group, i);
  for (const char* group : {"L", "Ld", "F"})
    for (int i = 1; i <= 6; ++i) expected += fmt::format(",{}{}", group, i);
  expected += ",M1,M2,M3";
  CHECK(flightsim::trajectory_csv_header() == expected);
}
