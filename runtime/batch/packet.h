// Batch evaluation - a SIMD packet as the scalar type of the generated solvers, so that one call
// evaluates N states at once (structure of arrays: lane k of every value belongs to state k).
//
// The packet is flightsim::batch::Packet<T, N>, a std::experimental::fixed_size_simd<T, N> (Parallelism
// TS v2, in libstdc++ since GCC 11) in a namespace of its own. fixed_size_simd was chosen over the
// alternatives because its sqrt is the correctly rounded vector instruction (Eigen's AVX-512 packet
// sqrt is an estimate refined by a Newton step under its default EIGEN_FAST_MATH, and a loop over
// std::sqrt in an own lanes type stays scalar because std::sqrt may set errno) and its copysign is two
// bitwise operations. The own namespace is where the generated code's unqualified calls find sqrt,
// copysign, sin and cos by argument-dependent lookup; sin and cos are std::sin and std::cos lane by
// lane (the generated default is its own arithmetic sincos, vectorised like every other operation, so
// these serve only solvers generated to call the standard library). Lane for lane a packet performs
// the scalar code's IEEE operations, so the results are identical bit for bit wherever the compiler
// fuses multiply-adds alike in both (always when it fuses none).
//
// Full packets move between states and lanes through lane_transpose.h's register network where the
// compiler targets AVX-512. Needs Eigen and the C++20 standard library (GCC's libstdc++:
// <experimental/simd>) only, and the compiler's <immintrin.h> for AVX-512.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <experimental/simd>

#include "runtime/batch/lane_transpose.h"

namespace flightsim::batch {

/// N lanes of T: fixed_size_simd's operators and lane access, built from one number (every lane, rounded
/// to T once, as the scalar code's T(literal)), from a function of the lane index, or from the result of
/// one of fixed_size_simd's operators.
template <typename T, int N>
struct Packet : std::experimental::fixed_size_simd<T, N> {
  using Lanes = std::experimental::fixed_size_simd<T, N>;
  using Scalar = T;  ///< the lanes' type, as Eigen's arrays name it (the generated sin_cos reads it)
  Packet() = default;
  Packet(const Lanes& lanes) : Lanes(lanes) {}  // implicit: `const T t = a * b;`
  template <typename U, std::enable_if_t<std::is_arithmetic_v<U>, int> = 0>
  explicit Packet(U value) : Lanes(static_cast<T>(value)) {}
  template <typename LaneValue,
            std::enable_if_t<std::is_invocable_v<LaneValue, std::integral_constant<std::size_t, 0>>, int> = 0>
  explicit Packet(LaneValue&& lane_value) : Lanes(std::forward<LaneValue>(lane_value)) {}
};

/// The <cmath> functions the generated code calls, lane by lane.
template <typename T, int N>
Packet<T, N> sqrt(const Packet<T, N>& x) {
  return std::experimental::sqrt(static_cast<const typename Packet<T, N>::Lanes&>(x));
}
template <typename T, int N>
Packet<T, N> copysign(const Packet<T, N>& magnitude, const Packet<T, N>& sign) {
  using Lanes = typename Packet<T, N>::Lanes;
  return std::experimental::copysign(static_cast<const Lanes&>(magnitude), static_cast<const Lanes&>(sign));
}
template <typename T, int N>
Packet<T, N> sin(const Packet<T, N>& x) {
  return Packet<T, N>([&x](auto lane) { return std::sin(x[lane]); });
}
template <typename T, int N>
Packet<T, N> cos(const Packet<T, N>& x) {
  return Packet<T, N>([&x](auto lane) { return std::cos(x[lane]); });
}

/// Lanes per packet by default: 64 bytes, one AVX-512 register (8 double, 16 float); on narrower
/// vector units a packet spans several registers, which also gives the CPU independent work.
template <typename T>
inline constexpr int kDefaultLanes = static_cast<int>(64 / sizeof(T));

/// A matrix of packets: the same values of N states.
template <typename T, int N, int R, int C>
using PacketMatrix = Eigen::Matrix<Packet<T, N>, R, C>;

/// Whether full packets of R x C matrices of T move through lane_transpose.h's register network: where
/// the compiler targets AVX-512, a packet is one register, and the states lie one after the other. Up to
/// six values per state (poses, leg lengths, forces, torques) only: with the nine of a joint vector the
/// network measured slower than lane copies (inverse_dynamics, ns per state: double 41 -> 46, where
/// each of a vector's 8 lanes comes from another input register; float 22.6 -> 26.7 on 262144 states).
template <typename T, int N, int R, int C>
constexpr bool transposes_in_registers() {
  constexpr int values = R * C;
  return kLaneTransposeInRegisters<T, N> && sizeof(Eigen::Matrix<T, R, C>) == sizeof(T) * values && values <= 6;
}

/// States first .. first + valid - 1 as one packet matrix, lane k holding states[first + k]. Lanes from
/// `valid` on repeat the last of them, so every lane computes a value of a real state (no spurious
/// NaN or overflow in the unused lanes). Precondition: 1 <= valid <= N, first + valid <= states.size().
template <int N, typename T, int R, int C>
PacketMatrix<T, N, R, C> load(std::span<const Eigen::Matrix<T, R, C>> states, std::size_t first, int valid) {
  PacketMatrix<T, N, R, C> packets;
  if constexpr (transposes_in_registers<T, N, R, C>())
    if (valid == N) {
      alignas(64) T lanes[R * C][N];
      to_lanes<T, N, R * C>(states[first].data(), lanes);
      for (int i = 0; i < R * C; ++i) packets(i % R, i / R).copy_from(lanes[i], std::experimental::vector_aligned);
      return packets;
    }
  const auto fill = [&packets, states](auto state_of_lane) {
    for (int i = 0; i < R * C; ++i)
      packets(i % R, i / R) = Packet<T, N>([&](auto lane) { return states[state_of_lane(lane)](i % R, i / R); });
  };
  if (valid == N)  // full packets without the register network: lane indices known at compile time
                   // (measured: 12.6 -> 7.2 ns for 8 six-vectors of double)
    fill([first](auto lane) { return first + lane; });
  else
    fill([first, valid](auto lane) {
      return first + static_cast<std::size_t>(std::min(static_cast<int>(lane), valid - 1));
    });
  return packets;
}

/// Writes lanes 0 .. valid - 1 of `packets` to states first .. first + valid - 1 of `out`.
template <int N, typename T, int R, int C>
void store(const PacketMatrix<T, N, R, C>& packets, std::span<Eigen::Matrix<T, R, C>> out, std::size_t first,
           int valid) {
  if constexpr (transposes_in_registers<T, N, R, C>())
    if (valid == N) {
      alignas(64) T lanes[R * C][N];
      for (int i = 0; i < R * C; ++i) packets(i % R, i / R).copy_to(lanes[i], std::experimental::vector_aligned);
      to_states<T, N, R * C>(lanes, out[first].data());
      return;
    }
  for (int lane = 0; lane < valid; ++lane) {
    Eigen::Matrix<T, R, C>& state = out[first + static_cast<std::size_t>(lane)];
    for (int i = 0; i < R * C; ++i) state(i % R, i / R) = packets(i % R, i / R)[lane];
  }
}

/// A parameterized solver's Params<T> with every value broadcast to all lanes of Packet, member by
/// member through the solver's generated for_each_field (found by argument-dependent lookup).
template <typename Packet, template <typename> class Params, typename T>
Params<Packet> broadcast(Params<T> values) {
  std::vector<std::span<const T>> members;  // the source members' coefficients, in declaration order
  for_each_field(values, [&members](auto, auto& member) {
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, T>)
      members.emplace_back(&member, 1);
    else
      members.emplace_back(member.data(), static_cast<std::size_t>(member.size()));
  });
  Params<Packet> packets;
  std::size_t next = 0;
  for_each_field(packets, [&members, &next](auto, auto& member) {
    const std::span<const T> source = members[next++];
    if constexpr (std::is_same_v<std::decay_t<decltype(member)>, Packet>)
      member = Packet(source[0]);
    else
      for (std::size_t i = 0; i < source.size(); ++i) member.data()[i] = Packet(source[i]);
  });
  return packets;
}

}  // namespace flightsim::batch

namespace Eigen {

/// Eigen's facts about a packet scalar: what its lanes are, so fixed-size matrices of packets work.
template <typename T, int N>
struct NumTraits<flightsim::batch::Packet<T, N>> : GenericNumTraits<T> {
  using Real = flightsim::batch::Packet<T, N>;
  using NonInteger = Real;
  using Literal = Real;
  using Nested = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1,
  };
};

}  // namespace Eigen
