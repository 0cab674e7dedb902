// What id and fd print at and near a singularity (runtime/cli/commands.h over runtime/engine/conditioning.h):
// the singular pose refused, a near-singular one flagged while its result is still printed.
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "runtime/cli/commands.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/engine/solver.h"
#include "support/singular_states.h"

namespace {

using flightsim::Engine;
using flightsim::Solver;
namespace cli = flightsim::cli;
namespace ref = flightsim::ref;
namespace params = flightsim::params;

using flightsim::test::kQuarterTurn;
using flightsim::test::state;
using flightsim::test::yawed;

struct Printed {
  int status = -1;
  std::string out;
  std::string err;
};

/// The default machine without stroke limits: with them, q6 = pi/2 is out of reach (legs 2, 4, 6
/// at 1.64 m > 1.4 m), and a machine whose singularity lies inside its limits is what is tested here.
params::Params unlimited_params() {
  params::Params params = params::default_params();
  params.limits.reset();
  return params;
}

Printed id_at(const Solver& solver, const params::Vec9& q) {
  std::ostringstream out, err;
  const int status = cli::run_id(solver, q, params::Vec9::Zero(), params::Vec9::Zero(), out, err);
  return {status, out.str(), err.str()};
}

Printed fd_at(const Solver& solver, const params::Vec9& q) {
  std::ostringstream out, err;
  const params::Vec6 forces = params::Vec6::Constant(470.0);
  const int status = cli::run_fd(solver, q, params::Vec9::Zero(), forces, params::Vec3::Zero(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace

TEST_CASE("id refuses the singular pose, and flags a near-singular one while printing its forces", "[cli]") {
  for (const Engine engine : {Engine::Generated, Engine::Reference}) {
    const Solver solver(unlimited_params(), engine);
    const Printed singular = id_at(solver, state(yawed(kQuarterTurn), 0.0));
    CAPTURE(singular.out, singular.err);
    CHECK(singular.status == cli::kExitNumericalFailure);
    CHECK(singular.out.empty());
    CHECK(singular.err.find("singular leg Jacobian (condition number") != std::string::npos);

    const Printed near = id_at(solver, state(yawed(kQuarterTurn - 1e-4), 0.0));
    CAPTURE(near.out, near.err);
    REQUIRE(near.status == cli::kExitOk);
    const auto json = nlohmann::json::parse(near.out);
    REQUIRE(json.contains("warnings"));
    REQUIRE(json["warnings"].size() == 1);
    CHECK(json["warnings"][0].get<std::string>().find("near a leg singularity") != std::string::npos);
    CHECK(near.err.find("warning: near a leg singularity") != std::string::npos);
    // Holding a torsion singularity's neighbourhood against gravity takes large forces: the
    // amplification the warning is about.
    CHECK(json["F"][0].get<double>() > 10 * 466.93);

    const Printed limited = id_at(Solver(params::default_params(), engine), state(yawed(kQuarterTurn), 0.0));
    CHECK(limited.err.find("pose outside the leg limits") != std::string::npos);  // checked first

    const Printed home = id_at(solver, state(params::Vec6::Zero(), 0.0));
    CHECK(home.status == cli::kExitOk);
    CHECK(home.err.empty());
    CHECK_FALSE(nlohmann::json::parse(home.out).contains("warnings"));
  }
}

TEST_CASE("id and fd flag the gimbal singularity but still print the (well-defined) result", "[cli]") {
  const Solver solver(params::default_params(), Engine::Generated);
  for (const double q8 : {kQuarterTurn, -kQuarterTurn, 3 * kQuarterTurn - 1e-5}) {
    CAPTURE(q8);
    for (const Printed& printed :
         {id_at(solver, state(params::Vec6::Zero(), q8)), fd_at(solver, state(params::Vec6::Zero(), q8))}) {
      CAPTURE(printed.out, printed.err);
      REQUIRE(printed.status == cli::kExitOk);
      const auto json = nlohmann::json::parse(printed.out);
      CHECK(json["warnings"].size() == 1);
      CHECK(printed.err.find("warning: near the gimbal singularity") != std::string::npos);
    }
  }
}
