// Solver facade: holds its parameters and answers through the reference (both engines, for now).
#include "runtime/engine/solver.h"

#include <catch2/catch.hpp>

#include "reference/reference_fixtures.h"

namespace {

using namespace flightsim;
using ref::testing::State;

// The facade must forward, not recompute: results are bit-identical.
void check_same_as_reference(const Solver& solver, const State& s) {
  const params::Params& p = solver.params();
  const params::Vec6 pose = s.q.head<6>(), rate = s.qd.head<6>(), acc = s.qdd.head<6>();
  CHECK(solver.leg_lengths(pose) == ref::leg_lengths(ref::mechanism_of(p), pose));
  CHECK(solver.leg_jacobian(pose) == ref::leg_jacobian(ref::mechanism_of(p), pose));
  CHECK(solver.leg_rates(pose, rate) == ref::leg_rates(ref::mechanism_of(p), pose, rate));
  CHECK(solver.leg_accelerations(pose, rate, acc) == ref::leg_accelerations(ref::mechanism_of(p), pose, rate, acc));
  const params::Efforts efforts = solver.inverse_dynamics(s.q, s.qd, s.qdd);
  const params::Efforts expected = ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd);
  CHECK(efforts.F == expected.F);
  CHECK(efforts.M == expected.M);
  CHECK(solver.forward_dynamics(s.q, s.qd, expected.F, expected.M) ==
        ref::forward_dynamics(ref::mechanism_of(p), s.q, s.qd, expected.F, expected.M));
  const ref::FkResult fk =
      solver.forward_kinematics(ref::leg_lengths(ref::mechanism_of(p), pose), params::Vec6::Zero());
  CHECK(fk.pose == ref::forward_kinematics(ref::mechanism_of(p), ref::leg_lengths(ref::mechanism_of(p), pose),
                                           params::Vec6::Zero())
                       .pose);
}

}  // namespace

TEST_CASE("The solver keeps its parameters and engine", "[reference]") {
  const params::Params p = ref::testing::offset_params();
  const Solver solver(p, Engine::Reference);
  CHECK(solver.params() == p);
  CHECK(solver.engine() == Engine::Reference);
  CHECK(Solver(p, Engine::Generated).engine() == Engine::Generated);
}

TEST_CASE("The reference engine answers exactly as the reference functions", "[reference]") {
  const unsigned seed = 31;
  ref::testing::RandomStates random(seed);
  const Solver solver(ref::testing::offset_params(), Engine::Reference);
  for (int sample = 0; sample < 5; ++sample) {
    const State s = random.state();
    CAPTURE(seed, sample, s.q.transpose());
    check_same_as_reference(solver, s);
  }
}
