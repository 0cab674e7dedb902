// runtime/batch/evaluate_batch.h: every state is evaluated exactly once, whatever the count (0, 1, not a
// multiple of the lanes) and the threads (1, 2, more than packets), with the scalar call's values.
#include "runtime/batch/evaluate_batch.h"

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "support/random_state.h"

namespace flightsim {
namespace {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

TEST_CASE("for_each_packet visits every state once, in packets of N but for a shorter last one", "[batch]") {
  // 3077 states: 385 packets, so that the threads' slices differ in length and are taken in runs of
  // several packets.
  const std::size_t count = GENERATE(0u, 1u, 7u, 8u, 9u, 61u, 3077u);
  const unsigned threads = GENERATE(1u, 2u, 5u);
  INFO(count << " states on " << threads << " threads");
  std::vector<std::atomic<int>> visits(count);
  std::atomic<int> packets = 0, misshapen = 0;  // counted here, checked on this thread (Catch2's are not thread-safe)
  batch::for_each_packet<8>(count, {threads}, [&](std::size_t first, int valid) {
    ++packets;
    if (first % 8 != 0 || valid != static_cast<int>(std::min<std::size_t>(8, count - first))) ++misshapen;
    for (int lane = 0; lane < valid; ++lane) ++visits[first + static_cast<std::size_t>(lane)];
  });
  CHECK(misshapen == 0);
  CHECK(packets == static_cast<int>((count + 7) / 8));
  for (std::size_t k = 0; k < count; ++k) CHECK(visits[k] == 1);
}

TEST_CASE("evaluate_batch gives the scalar call's values for any count and thread count", "[batch]") {
  const std::size_t count = GENERATE(0u, 1u, 13u, 64u, 101u);
  const unsigned threads = GENERATE(1u, 2u);
  INFO(count << " states on " << threads << " threads");
  test_support::RandomStates random(count + 1000 * threads);
  std::vector<Vec9> q, qd, qdd;
  for (std::size_t k = 0; k < count; ++k) {
    const test_support::State s = random.state();
    q.push_back(s.q);
    qd.push_back(s.qd);
    qdd.push_back(s.qdd);
  }
  std::vector<Vec6> forces(count, Vec6::Constant(-1.0));
  std::vector<Vec3> torques(count, Vec3::Constant(-1.0));
  batch::evaluate_batch<batch::kDefaultLanes<double>>(batch::inputs(q, qd, qdd), batch::outputs(forces, torques),
                                                      {threads},
                                                      [](const auto& a, const auto& b, const auto& c, auto& F,
                                                         auto& M) { gen_default::inverse_dynamics(a, b, c, F, M); });
  for (std::size_t k = 0; k < count; ++k) {
    Vec6 F;
    Vec3 M;
    gen_default::inverse_dynamics(q[k], qd[k], qdd[k], F, M);
    INFO("state " << k);
    CHECK(forces[k] == F);
    CHECK(torques[k] == M);
  }
}

TEST_CASE("evaluate_batch refuses spans of different lengths before evaluating anything", "[batch]") {
  const std::vector<Vec6> poses(5, Vec6::Zero());
  std::vector<Vec6> too_few(4);
  bool called = false;
  CHECK_THROWS_AS(batch::evaluate_batch<8>(batch::inputs(poses), batch::outputs(too_few), {1},
                                           [&called](const auto& pose, auto& L) {
                                             called = true;
                                             L = pose;
                                           }),
                  std::invalid_argument);
  CHECK_FALSE(called);
}

}  // namespace
}  // namespace flightsim
