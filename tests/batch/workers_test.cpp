// runtime/batch/workers.h: each run calls every part once and returns after all of them, run after run,
// whether the workers are still spinning or have gone to sleep; evaluate_batch on workers gives the
// values of the threads it starts itself.
#include "runtime/batch/workers.h"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "runtime/batch/evaluate_batch.h"
#include "support/random_state.h"

namespace flightsim {
namespace {

// Counts, per part, how often `workers` ran it in one run of `parts` parts.
std::vector<int> visits_of_one_run(batch::Workers& workers, std::size_t parts) {
  std::vector<std::atomic<int>> visits(parts);
  workers.run(parts, [&visits](std::size_t part) { ++visits[part]; });
  return std::vector<int>(visits.begin(), visits.end());
}

TEST_CASE("Workers run each part once, at most as many parts as they have threads", "[batch]") {
  const unsigned threads = GENERATE(1u, 2u, 3u);
  batch::Workers workers(threads);
  CHECK(workers.size() == threads);
  for (const std::size_t parts : {std::size_t{0}, std::size_t{1}, std::size_t{threads}}) {
    INFO(parts << " parts on " << threads << " threads");
    for (const int v : visits_of_one_run(workers, parts)) CHECK(v == 1);
  }
  std::vector<std::atomic<int>> visits(threads + 2);
  workers.run(threads + 2, [&visits](std::size_t part) { ++visits[part]; });
  for (std::size_t part = 0; part < visits.size(); ++part) CHECK(visits[part] == (part < threads ? 1 : 0));
}

TEST_CASE("Workers finish every part before run returns, over many back-to-back runs", "[batch]") {
  batch::Workers workers(2);
  std::atomic<long> total = 0;
  long expected = 0;
  for (int run = 0; run < 20000; ++run) {
    workers.run(2, [&total, run](std::size_t part) { total += run + static_cast<long>(part); });
    expected += 2 * run + 1;
    REQUIRE(total == expected);  // both parts are in before run returns
  }
}

TEST_CASE("Workers that have gone to sleep wake for the next run", "[batch]") {
  batch::Workers workers(2);
  for (int run = 0; run < 3; ++run) {
    std::this_thread::sleep_for(batch::Workers::kSpin * 3);  // past the spin: the worker sleeps
    for (const int v : visits_of_one_run(workers, 2)) CHECK(v == 1);
  }
}

TEST_CASE("evaluate_batch on Workers gives the values of the threads it starts itself", "[batch]") {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  test_support::RandomStates random(5);
  std::vector<Vec6> poses(301), on_workers(301), started(301);
  for (Vec6& pose : poses) pose = random.state().q.head<6>();
  const auto leg_lengths = [](const auto& pose, auto& lengths) { lengths = gen_default::leg_lengths(pose); };
  batch::Workers workers(2);
  batch::evaluate_batch<8>(batch::inputs(poses), batch::outputs(on_workers), {0, &workers}, leg_lengths);
  batch::evaluate_batch<8>(batch::inputs(poses), batch::outputs(started), {2}, leg_lengths);
  for (std::size_t k = 0; k < poses.size(); ++k) REQUIRE(on_workers[k] == started[k]);
}

}  // namespace
}  // namespace flightsim
