// runtime/batch/packet.h: the generated functions on packet scalars give, lane by lane, the scalar
// call's values. The tolerance is zero (bit for bit): a lane performs the same IEEE operations in the
// same order as the scalar code, and this file is compiled with -ffp-contract=off (tests/CMakeLists.txt)
// so that neither path fuses multiply-adds where the other does not.
#include "runtime/batch/packet.h"

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"
#include "support/random_state.h"

namespace flightsim {
namespace {

namespace gd = gen_default;
template <typename T, int R, int C = 1>
using Mat = Eigen::Matrix<T, R, C>;

constexpr std::size_t kStates = 203;  // not a multiple of any lane count: the last packet is partial

// States from the tests' workspace box and ring angles of two turns, rounded to T.
template <typename T>
struct States {
  std::vector<Mat<T, 9>> q, qd, qdd;
  std::vector<Mat<T, 6>> poses, forces;
  std::vector<Mat<T, 3>> torques;
  explicit States(std::uint64_t seed) {
    test_support::RandomStates random(seed);
    for (std::size_t k = 0; k < kStates; ++k) {
      const test_support::State s = random.state();
      q.push_back(s.q.cast<T>());
      qd.push_back(s.qd.cast<T>());
      qdd.push_back(s.qdd.cast<T>());
      poses.push_back(s.q.head<6>().cast<T>());
      forces.push_back((Mat<double, 6>::Constant(450.0) + 50.0 * s.qdd.head<6>()).cast<T>());
      torques.push_back(s.qd.tail<3>().cast<T>());
    }
  }
};

// For each packet of N states: function(packet inputs) against function(scalar inputs) state by state.
template <int N, typename Scalar, typename Packet, typename... In>
void require_lanes_equal(std::size_t count, const Scalar& scalar_call, const Packet& packet_call,
                         const std::vector<In>&... inputs) {
  for (std::size_t first = 0; first < count; first += N) {
    const int valid = static_cast<int>(std::min<std::size_t>(N, count - first));
    const auto packets = packet_call(batch::load<N>(std::span<const In>(inputs), first, valid)...);
    for (int lane = 0; lane < valid; ++lane) {
      const std::size_t k = first + static_cast<std::size_t>(lane);
      const auto expected = scalar_call(inputs[k]...);
      INFO("state " << k << " (lane " << lane << " of a packet of " << N << ")");
      for (int i = 0; i < expected.size(); ++i) REQUIRE(packets.data()[i][lane] == expected.data()[i]);
    }
  }
}

TEMPLATE_TEST_CASE("Packets of the default solver give each state's scalar values bit for bit", "[batch]", float,
                   double) {
  using T = TestType;
  constexpr int N = batch::kDefaultLanes<T>;
  const States<T> s(20261217);
  const auto scalar_efforts = [](const auto& q, const auto& qd, const auto& qdd) {
    using S = typename std::decay_t<decltype(q)>::Scalar;
    Mat<S, 6> F;
    Mat<S, 3> M;
    gd::inverse_dynamics(q, qd, qdd, F, M);
    Mat<S, 9> efforts;
    efforts << F, M;
    return efforts;
  };
  SECTION("leg_lengths") {
    require_lanes_equal<N>(
        kStates, [](const auto& p) { return gd::leg_lengths(p); }, [](const auto& p) { return gd::leg_lengths(p); },
        s.poses);
  }
  SECTION("leg_jacobian") {
    require_lanes_equal<N>(
        kStates, [](const auto& p) { return gd::leg_jacobian(p); }, [](const auto& p) { return gd::leg_jacobian(p); },
        s.poses);
  }
  SECTION("inverse_dynamics") { require_lanes_equal<N>(kStates, scalar_efforts, scalar_efforts, s.q, s.qd, s.qdd); }
  SECTION("forward_dynamics") {
    const auto call = [](const auto& q, const auto& qd, const auto& F, const auto& M) {
      return gd::forward_dynamics(q, qd, F, M);
    };
    require_lanes_equal<N>(kStates, call, call, s.q, s.qd, s.forces, s.torques);
  }
  SECTION("a packet of 4 lanes is no different") {
    require_lanes_equal<4>(kStates, scalar_efforts, scalar_efforts, s.q, s.qd, s.qdd);
  }
}

TEST_CASE("The parameterized solver on packets uses its Params broadcast to every lane", "[batch]") {
  constexpr int N = batch::kDefaultLanes<double>;
  const States<double> s(7);
  gen::Params<double> params = gen::default_params<double>();
  params.h *= 1.05;  // not the defaults, so the broadcast visibly carries the values
  const auto packet_params = batch::broadcast<batch::Packet<double, N>>(params);
  require_lanes_equal<N>(
      kStates, [&](const auto& p) { return gen::leg_lengths(params, p); },
      [&](const auto& p) { return gen::leg_lengths(packet_params, p); }, s.poses);
  const auto efforts = [](const auto& p, const auto& q, const auto& qd, const auto& qdd) {
    using S = typename std::decay_t<decltype(q)>::Scalar;
    Mat<S, 6> F;
    Mat<S, 3> M;
    gen::inverse_dynamics(p, q, qd, qdd, F, M);
    Mat<S, 9> both;
    both << F, M;
    return both;
  };
  require_lanes_equal<N>(
      kStates, [&](const auto&... a) { return efforts(params, a...); },
      [&](const auto&... a) { return efforts(packet_params, a...); }, s.q, s.qd, s.qdd);
}

// The packet's own functions against the standard library's, lane by lane and bit for bit, at the
// values where they are easiest to get wrong: signed zeros, infinities, NaN, subnormals. Widths of
// one SSE register, one AVX-512 register and four of them (sqrt works in register-sized chunks).
template <typename T>
std::vector<T> edge_values() {
  const T inf = std::numeric_limits<T>::infinity();
  return {T(0),
          -T(0),
          T(1),
          -T(2.5),
          T(0.25),
          inf,
          -inf,
          std::numeric_limits<T>::quiet_NaN(),
          -std::numeric_limits<T>::quiet_NaN(),
          std::numeric_limits<T>::denorm_min(),
          std::numeric_limits<T>::max(),
          -std::numeric_limits<T>::min(),
          T(1e-3),
          T(7),
          T(-1e30f),
          T(3)};
}

template <typename T>
auto bits(T value) {
  return std::bit_cast<std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>>(value);
}

template <typename T, int N>
void require_lane_functions_match_std() {
  using P = batch::Packet<T, N>;
  const std::vector<T> values = edge_values<T>();
  for (std::size_t shift = 0; shift < values.size(); ++shift) {
    const auto value = [&](std::size_t lane) { return values[(lane + shift) % values.size()]; };
    const P x([&](auto lane) { return value(lane); });
    const P y([&](auto lane) { return value(lane + 5); });
    const P root = sqrt(x), signed_x = copysign(x, y), negated = -x;
    for (std::size_t lane = 0; lane < static_cast<std::size_t>(N); ++lane) {
      INFO(N << " lanes, lane " << lane << ": x = " << value(lane) << ", y = " << value(lane + 5));
      REQUIRE(bits(root[lane]) == bits(std::sqrt(value(lane))));
      REQUIRE(bits(signed_x[lane]) == bits(std::copysign(value(lane), value(lane + 5))));
      REQUIRE(bits(negated[lane]) == bits(-value(lane)));
    }
  }
  P written(T(-0.0));
  REQUIRE(bits(written[0]) == bits(-T(0)));  // the broadcast keeps the sign of zero
  written[N - 1] = T(4);
  REQUIRE(written[N - 1] == T(4));
  REQUIRE(bits(written[0]) == bits(-T(0)));
}

TEMPLATE_TEST_CASE("A packet's sqrt, copysign and negation give std's bits in every lane", "[batch]", float, double) {
  require_lane_functions_match_std<TestType, 16 / sizeof(TestType)>();
  require_lane_functions_match_std<TestType, 64 / sizeof(TestType)>();
  require_lane_functions_match_std<TestType, 256 / sizeof(TestType)>();
}

TEST_CASE("Unused lanes of a partial packet repeat its last state", "[batch]") {
  const std::vector<Mat<double, 2>> states{Mat<double, 2>(1.0, 2.0), Mat<double, 2>(3.0, 4.0)};
  const auto packet = batch::load<4>(std::span<const Mat<double, 2>>(states), 0, 2);
  for (int lane = 0; lane < 4; ++lane) {
    CHECK(packet(0)[lane] == (lane == 0 ? 1.0 : 3.0));
    CHECK(packet(1)[lane] == (lane == 0 ? 2.0 : 4.0));
  }
  std::vector<Mat<double, 2>> out(3, Mat<double, 2>::Constant(-1.0));
  batch::store<4>(packet, std::span<Mat<double, 2>>(out), 1, 2);  // writes out[1], out[2] only
  CHECK(out[0] == Mat<double, 2>::Constant(-1.0));
  CHECK(out[1] == states[0]);
  CHECK(out[2] == states[1]);
}

}  // namespace
}  // namespace flightsim
