// runtime/batch/lane_transpose.h, and packet.h's full packets through it. Compiled for AVX-512 (tests/
// CMakeLists.txt: only where the build machine has it), where the other batch tests take the
// lane-by-lane copies. Data movement only, so every comparison is exact.
#include "runtime/batch/lane_transpose.h"

#include <cstddef>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "runtime/batch/evaluate_batch.h"
#include "support/random_state.h"

namespace flightsim {
namespace {

static_assert(batch::kLaneTransposeInRegisters<float, 16> && batch::kLaneTransposeInRegisters<double, 8>,
              "this file must be compiled for AVX-512");
static_assert(!batch::kLaneTransposeInRegisters<double, 4> && !batch::kLaneTransposeInRegisters<float, 8>);

template <typename T, int R, int C = 1>
using Mat = Eigen::Matrix<T, R, C>;

// A value that tells state and position apart: 1000 state + position + 1.
template <typename T>
T tagged(int state, int position) {
  return static_cast<T>(1000 * state + position + 1);
}

template <typename T, int K>
void check_round_trip() {
  constexpr int N = batch::kDefaultLanes<T>;
  INFO(K << " values per state, " << N << " lanes");
  std::vector<T> states(static_cast<std::size_t>(N * K));
  for (int l = 0; l < N; ++l)
    for (int k = 0; k < K; ++k) states[static_cast<std::size_t>(l * K + k)] = tagged<T>(l, k);
  alignas(64) T lanes[K][N];
  batch::to_lanes<T, N, K>(states.data(), lanes);
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < N; ++l) REQUIRE(lanes[k][l] == tagged<T>(l, k));
  std::vector<T> back(states.size(), T(-1));
  batch::to_states<T, N, K>(lanes, back.data());
  REQUIRE(back == states);
}

template <typename T, int... K>
void check_round_trips(std::integer_sequence<int, K...>) {
  (check_round_trip<T, K + 1>(), ...);
}

TEMPLATE_TEST_CASE("to_lanes puts value k of state l in lane l of vector k, and to_states undoes it", "[batch]", float,
                   double) {
  check_round_trips<TestType>(std::make_integer_sequence<int, 17>{});  // 1 .. 17 values: fewer and more than N
  check_round_trip<TestType, 36>();                                    // a 6 x 6 matrix per state
}

TEMPLATE_TEST_CASE("Full packets load and store through the registers, partial ones lane by lane", "[batch]", float,
                   double) {
  using T = TestType;
  constexpr int N = batch::kDefaultLanes<T>;
  static_assert(batch::transposes_in_registers<T, N, 2, 3>() && batch::transposes_in_registers<T, N, 6, 1>());
  static_assert(!batch::transposes_in_registers<T, N, 9, 1>());  // measured slower (packet.h)
  const int count = 3 * N - 5;                                   // two full packets and a partial one
  std::vector<Mat<T, 2, 3>> states(static_cast<std::size_t>(count));
  for (int s = 0; s < count; ++s)
    for (int i = 0; i < 6; ++i) states[static_cast<std::size_t>(s)].data()[i] = tagged<T>(s, i);
  std::vector<Mat<T, 2, 3>> out(states.size(), Mat<T, 2, 3>::Constant(T(-1)));
  for (int first = 0; first < count; first += N) {
    const int valid = std::min(N, count - first);
    const auto packet = batch::load<N>(std::span<const Mat<T, 2, 3>>(states), static_cast<std::size_t>(first), valid);
    for (int lane = 0; lane < N; ++lane)
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c)
          REQUIRE(packet(r, c)[lane] == states[static_cast<std::size_t>(first + std::min(lane, valid - 1))](r, c));
    batch::store<N>(packet, std::span<Mat<T, 2, 3>>(out), static_cast<std::size_t>(first), valid);
  }
  CHECK(out == states);
}

TEMPLATE_TEST_CASE("leg_lengths on full and partial packets gives the scalar call's values bit for bit", "[batch]",
                   float, double) {
  using T = TestType;
  const std::size_t count = GENERATE(1u, 40u, 203u);
  test_support::RandomStates random(count);
  std::vector<Mat<T, 6>> poses;
  for (std::size_t k = 0; k < count; ++k) poses.push_back(random.pose().cast<T>());
  std::vector<Mat<T, 6>> lengths(count, Mat<T, 6>::Constant(T(-1)));
  batch::evaluate_batch<batch::kDefaultLanes<T>>(batch::inputs(poses), batch::outputs(lengths), {1},
                                                 [](const auto& pose, auto& L) { L = gen_default::leg_lengths(pose); });
  for (std::size_t k = 0; k < count; ++k) {
    INFO("state " << k << " of " << count);
    CHECK(lengths[k] == gen_default::leg_lengths(poses[k]));
  }
}

}  // namespace
}  // namespace flightsim
