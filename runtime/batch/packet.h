// Batch evaluation - a SIMD packet as the scalar type of the generated solvers, so that one call
// evaluates N states at once (structure of arrays: lane k of every value belongs to state k).
//
// The packet is flightsim::batch::Packet<T, N>: N lanes of T in one vector of the GCC / Clang vector
// extension, with the operators and <cmath> functions the generated code uses, in a namespace of its
// own (where the generated code's unqualified calls find sqrt, copysign, sin and cos by argument-
// dependent lookup). The compiler maps the vector onto the machine's registers (64 bytes: one AVX-512
// register, two AVX or four SSE ones). It replaced std::experimental::fixed_size_simd<T, N>, whose
// operators GCC 12 inlines less eagerly: the default solver's leg_lengths on packets of 8 doubles, kernel
// alone, took 6.15 ns per state with fixed_size_simd and 5.12 with the vector extension (a scratch
// benchmark, 2026-12-24). sqrt is the correctly rounded vector instruction (a loop over std::sqrt
// stays scalar because std::sqrt may set errno), copysign two bitwise operations; sin and cos are
// std::sin and std::cos lane by lane (the generated default is its own arithmetic sincos, vectorised
// like every other operation, so these serve only solvers generated to call the standard library).
// Lane for lane a packet performs the scalar code's IEEE operations, so the results are identical bit
// for bit wherever the compiler fuses multiply-adds alike in both (always when it fuses none).
//
// Full packets move between states and lanes through lane_transpose.h's register network where the
// compiler targets AVX-512. Needs Eigen, the C++20 standard library and GCC or Clang (the vector
// extension), and the compiler's <immintrin.h> on x86.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "runtime/batch/lane_transpose.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace flightsim::batch {

namespace packet_detail {

/// Integers of T's size, for copysign's bit operations.
template <typename T>
using BitsOf = std::conditional_t<sizeof(T) == 8, std::int64_t, std::int32_t>;

/// Bytes of the widest vector register the compiler targets (16 where it is not x86, as on NEON).
inline constexpr std::size_t kRegisterBytes =
#if defined(__AVX512F__)
    64;
#elif defined(__AVX__)
    32;
#else
    16;
#endif

/// sqrt of the Bytes / sizeof(T) values at `x`: the x86 vector instruction where there is one of that
/// width, else std::sqrt value by value.
template <typename T, std::size_t Bytes>
inline void sqrt_chunk(const T* x, T* out) {
#if defined(__AVX512F__)
  if constexpr (Bytes == 64) {
    if constexpr (std::is_same_v<T, double>)
      _mm512_storeu_pd(out, _mm512_sqrt_pd(_mm512_loadu_pd(x)));
    else
      _mm512_storeu_ps(out, _mm512_sqrt_ps(_mm512_loadu_ps(x)));
    return;
  }
#endif
#if defined(__AVX__)
  if constexpr (Bytes == 32) {
    if constexpr (std::is_same_v<T, double>)
      _mm256_storeu_pd(out, _mm256_sqrt_pd(_mm256_loadu_pd(x)));
    else
      _mm256_storeu_ps(out, _mm256_sqrt_ps(_mm256_loadu_ps(x)));
    return;
  }
#endif
#if defined(__SSE2__)
  if constexpr (Bytes == 16) {
    if constexpr (std::is_same_v<T, double>)
      _mm_storeu_pd(out, _mm_sqrt_pd(_mm_loadu_pd(x)));
    else
      _mm_storeu_ps(out, _mm_sqrt_ps(_mm_loadu_ps(x)));
    return;
  }
#endif
  for (std::size_t i = 0; i < Bytes / sizeof(T); ++i) out[i] = std::sqrt(x[i]);
}

}  // namespace packet_detail

/// N lanes of T (N a power of two): built from one number (every lane, rounded to T once, as the
/// scalar code's T(literal)) or from a function of the lane index; lane access by [].
template <typename T, int N>
struct Packet {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "lanes of float or double");
  static_assert(N >= 1 && (N & (N - 1)) == 0, "the vector extension needs a power-of-two lane count");
  typedef T Vector __attribute__((vector_size(sizeof(T) * N)));
  typedef packet_detail::BitsOf<T> Bits __attribute__((vector_size(sizeof(T) * N)));
  using Scalar = T;  ///< the lanes' type, as Eigen's arrays name it (the generated sin_cos reads it)

  Vector lanes;

  Packet() = default;
  template <typename U, std::enable_if_t<std::is_arithmetic_v<U>, int> = 0>
  explicit Packet(U value) noexcept : lanes(static_cast<T>(value) - Vector{}) {}  // value - 0 keeps -0
  template <typename LaneValue,
            std::enable_if_t<std::is_invocable_v<LaneValue, std::integral_constant<std::size_t, 0>>, int> = 0>
  explicit Packet(LaneValue&& lane_value) noexcept
      : Packet(lane_value, std::make_index_sequence<static_cast<std::size_t>(N)>()) {}
  static Packet from_vector(const Vector& v) noexcept {
    Packet p;
    p.lanes = v;
    return p;
  }

  T operator[](std::size_t lane) const noexcept { return lanes[lane]; }
  /// Lane `lane` as an lvalue (GCC and Clang let a vector's elements alias its element type).
  T& operator[](std::size_t lane) noexcept { return reinterpret_cast<T*>(&lanes)[lane]; }
  /// The lanes from / to the N values at `data`.
  void copy_from(const T* data) noexcept { std::memcpy(&lanes, data, sizeof lanes); }
  void copy_to(T* data) const noexcept { std::memcpy(data, &lanes, sizeof lanes); }

  Packet& operator+=(const Packet& b) noexcept { return lanes += b.lanes, *this; }
  Packet& operator-=(const Packet& b) noexcept { return lanes -= b.lanes, *this; }
  Packet& operator*=(const Packet& b) noexcept { return lanes *= b.lanes, *this; }
  Packet& operator/=(const Packet& b) noexcept { return lanes /= b.lanes, *this; }

 private:
  template <typename LaneValue, std::size_t... Lane>
  Packet(LaneValue& lane_value, std::index_sequence<Lane...>) noexcept
      : lanes{static_cast<T>(lane_value(std::integral_constant<std::size_t, Lane>()))...} {}
};

template <typename T, int N>
inline Packet<T, N> operator+(const Packet<T, N>& a, const Packet<T, N>& b) noexcept {
  return Packet<T, N>::from_vector(a.lanes + b.lanes);
}
template <typename T, int N>
inline Packet<T, N> operator-(const Packet<T, N>& a, const Packet<T, N>& b) noexcept {
  return Packet<T, N>::from_vector(a.lanes - b.lanes);
}
template <typename T, int N>
inline Packet<T, N> operator*(const Packet<T, N>& a, const Packet<T, N>& b) noexcept {
  return Packet<T, N>::from_vector(a.lanes * b.lanes);
}
template <typename T, int N>
inline Packet<T, N> operator/(const Packet<T, N>& a, const Packet<T, N>& b) noexcept {
  return Packet<T, N>::from_vector(a.lanes / b.lanes);
}
template <typename T, int N>
inline Packet<T, N> operator-(const Packet<T, N>& a) noexcept {
  return Packet<T, N>::from_vector(-a.lanes);
}

/// The <cmath> functions the generated code calls, lane by lane.
template <typename T, int N>
inline Packet<T, N> sqrt(const Packet<T, N>& x) noexcept {
  constexpr std::size_t bytes = sizeof(T) * static_cast<std::size_t>(N);
  constexpr std::size_t chunk = std::min(packet_detail::kRegisterBytes, bytes);
  T in[N];
  T out[N];
  x.copy_to(in);
  for (std::size_t offset = 0; offset < static_cast<std::size_t>(N); offset += chunk / sizeof(T))
    packet_detail::sqrt_chunk<T, chunk>(in + offset, out + offset);
  Packet<T, N> result;
  result.copy_from(out);
  return result;
}
template <typename T, int N>
inline Packet<T, N> copysign(const Packet<T, N>& magnitude, const Packet<T, N>& sign) noexcept {
  // __builtin_bit_cast, not std::bit_cast: a function returning a vector type by value makes GCC warn
  // (-Wpsabi) in every build whose target has no register of its size.
  using Bits = typename Packet<T, N>::Bits;
  const Bits sign_bit = __builtin_bit_cast(Bits, Packet<T, N>(T(-0.0)).lanes);
  const Bits bits =
      (__builtin_bit_cast(Bits, magnitude.lanes) & ~sign_bit) | (__builtin_bit_cast(Bits, sign.lanes) & sign_bit);
  return Packet<T, N>::from_vector(__builtin_bit_cast(typename Packet<T, N>::Vector, bits));
}
template <typename T, int N>
Packet<T, N> sin(const Packet<T, N>& x) {
  return Packet<T, N>([&x](auto lane) { return std::sin(x[lane]); });
}
template <typename T, int N>
Packet<T, N> cos(const Packet<T, N>& x) {
  return Packet<T, N>([&x](auto lane) { return std::cos(x[lane]); });
}

/// Lanes of T in one vector register of the compiler's target (8 doubles with AVX-512, 2 with SSE2).
template <typename T>
inline constexpr int kRegisterLanes = static_cast<int>(packet_detail::kRegisterBytes / sizeof(T));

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
      for (int i = 0; i < R * C; ++i) packets(i % R, i / R).copy_from(lanes[i]);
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
      for (int i = 0; i < R * C; ++i) packets(i % R, i / R).copy_to(lanes[i]);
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
