// runtime/engine/solver.h batches: on both engines and every ring count, a batch gives the values of
// one call per state (the generated engine's packets bit for bit: the same operations lane for lane,
// and the runtime is built without -march, so with no multiply-add fusion).
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/random_mechanism.h"
#include "runtime/engine/solver.h"
#include "support/mechanism_params.h"

namespace {

using namespace flightsim;
using ref::testing::HingeLayout;

constexpr std::size_t kStates = 21;  // two full packets of 8 and a partial one

}  // namespace

TEST_CASE("Solver batches equal one call per state on both engines with 0 to 3 rings", "[engine][batch]") {
  ref::testing::RandomMechanisms random(1217);
  for (int rings = 0; rings <= 3; ++rings) {
    const ref::Mechanism mech = random.mechanism(HingeLayout::SixThree, rings);
    const params::Params p = test_support::params_of(mech);
    std::vector<params::VecQ> q, qd, qdd;
    std::vector<params::Vec6> poses, rates;
    for (std::size_t k = 0; k < kStates; ++k) {
      const ref::testing::GeneralState s = random.state(mech);
      q.push_back(s.q);
      qd.push_back(s.qd);
      qdd.push_back(s.qdd);
      poses.push_back(s.q.head<6>());
      rates.push_back(s.qd.head<6>());
    }
    for (const Engine engine : {Engine::Generated, Engine::Reference}) {
      const Solver solver(p, engine);
      const unsigned threads = GENERATE(1u, 2u);
      INFO(rings << " rings, " << (engine == Engine::Generated ? "generated" : "reference") << " engine, " << threads
                 << " threads");
      std::vector<params::Vec6> lengths(kStates), leg_rates(kStates);
      std::vector<params::Mat6> jacobians(kStates);
      std::vector<params::Efforts> efforts(kStates);
      solver.leg_lengths(poses, lengths, {threads});
      solver.leg_jacobian(poses, jacobians, {threads});
      solver.leg_rates(poses, rates, leg_rates, {threads});
      solver.inverse_dynamics(q, qd, qdd, efforts, {threads});
      for (std::size_t k = 0; k < kStates; ++k) {
        INFO("state " << k);
        CHECK(lengths[k] == solver.leg_lengths(poses[k]));
        CHECK(jacobians[k] == solver.leg_jacobian(poses[k]));
        CHECK(leg_rates[k] == solver.leg_rates(poses[k], rates[k]));
        const params::Efforts expected = solver.inverse_dynamics(q[k], qd[k], qdd[k]);
        CHECK(efforts[k].F == expected.F);
        REQUIRE(efforts[k].M.size() == rings);
        CHECK(efforts[k].M == expected.M);
      }
      std::vector<params::Vec6> too_few(kStates - 1);
      CHECK_THROWS_AS(solver.leg_lengths(poses, too_few), std::invalid_argument);
    }
  }
}
