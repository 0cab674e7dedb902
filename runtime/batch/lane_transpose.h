// Batch evaluation - N states of K values each, stored one after the other (an array of structures),
// turned into K vectors of N lanes (lane l of vector k = value k of state l) and back, in AVX-512
// registers: K vector loads, a fixed network of two-source lane permutes and blends, K vector stores.
// Copying lane by lane costs a scalar load and an insert per value (measured, one AVX-512 register
// per packet: six values of 16 float states in and out 23.5 -> 7.2 ns, of 8 double states 11.0 ->
// 7.0 ns).
//
// The network is planned at compile time: for output vector o, the input vectors that hold one of its
// lanes are taken two at a time; each pair gives one permute that puts its values at their final
// lanes, and blends merge the pairs' lanes. Only where the compiler targets AVX-512
// (kLaneTransposeInRegisters); packet.h falls back to lane-by-lane copies elsewhere.
#pragma once

#include <type_traits>

namespace flightsim::batch {

/// Whether to_lanes and to_states below are defined for packets of N values of T: where the compiler
/// targets AVX-512 and the packet is one register.
template <typename T, int N>
inline constexpr bool kLaneTransposeInRegisters =
#if defined(__AVX512F__)
    (std::is_same_v<T, float> && N == 16) || (std::is_same_v<T, double> && N == 8);
#else
    false;
#endif

/// lanes[k][l] = states[l K + k] for the N states of K values at `states`. Only where
/// kLaneTransposeInRegisters<T, N>. Both directions are always inlined: the compiler then keeps the
/// lanes in registers instead of storing them to `lanes` and loading them back into the packets
/// (packets of leg_lengths, ns per state: double 8.7 -> 8.3, float 4.3 -> 4.1).
template <typename T, int N, int K>
inline void to_lanes(const T* states, T (&lanes)[K][N]);

/// states[l K + k] = lanes[k][l]: the inverse of to_lanes.
template <typename T, int N, int K>
inline void to_states(const T (&lanes)[K][N], T* states);

}  // namespace flightsim::batch

#if defined(__AVX512F__)
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

#include <immintrin.h>

namespace flightsim::batch {
namespace lane_transpose_detail {

template <typename T>
struct Register;
template <>
struct Register<float> {
  using Vector = __m512;
  using Mask = __mmask16;
  using Index = std::int32_t;
  static Vector load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, Vector v) { _mm512_storeu_ps(p, v); }
  static Vector permute(Vector a, __m512i index, Vector b) { return _mm512_permutex2var_ps(a, index, b); }
  static Vector blend(Mask take_second, Vector a, Vector b) { return _mm512_mask_blend_ps(take_second, a, b); }
};
template <>
struct Register<double> {
  using Vector = __m512d;
  using Mask = __mmask8;
  using Index = std::int64_t;
  static Vector load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, Vector v) { _mm512_storeu_pd(p, v); }
  static Vector permute(Vector a, __m512i index, Vector b) { return _mm512_permutex2var_pd(a, index, b); }
  static Vector blend(Mask take_second, Vector a, Vector b) { return _mm512_mask_blend_pd(take_second, a, b); }
};

/// One permute of the network: inputs first and second, the source of each lane (0 .. N-1 from
/// first, N .. 2N-1 from second), and which lanes it supplies.
template <typename Index, int N>
struct Step {
  int first = 0;
  int second = 0;
  std::array<Index, N> source{};
  std::uint32_t lanes = 0;
};

/// The network for K outputs of N lanes, each output needing at most N inputs, so at most N/2 steps.
template <typename Index, int N, int K>
struct Network {
  std::array<std::array<Step<Index, N>, N / 2>, K> steps{};
  std::array<int, K> step_count{};
};

/// Plans the network in which lane l of output o is element element_of(o, l) of the K * N inputs
/// taken as one array (input i holds elements i N .. i N + N - 1).
template <typename Index, int N, int K, typename ElementOf>
constexpr Network<Index, N, K> plan(ElementOf element_of) {
  Network<Index, N, K> network{};
  for (int o = 0; o < K; ++o) {
    std::array<bool, K> needed{};
    for (int l = 0; l < N; ++l) needed[static_cast<std::size_t>(element_of(o, l) / N)] = true;
    std::array<int, K> inputs{};
    int input_count = 0;
    for (int i = 0; i < K; ++i)
      if (needed[static_cast<std::size_t>(i)]) inputs[static_cast<std::size_t>(input_count++)] = i;
    for (int pair = 0; pair < input_count; pair += 2) {
      Step<Index, N>& step = network.steps[static_cast<std::size_t>(o)]
                                          [static_cast<std::size_t>(network.step_count[static_cast<std::size_t>(o)]++)];
      step.first = inputs[static_cast<std::size_t>(pair)];
      step.second = pair + 1 < input_count ? inputs[static_cast<std::size_t>(pair + 1)] : step.first;
      for (int l = 0; l < N; ++l) {
        const int element = element_of(o, l);
        const int input = element / N;
        const int position = element % N;
        if (input != step.first && input != step.second) continue;  // another step's lane
        step.source[static_cast<std::size_t>(l)] = static_cast<Index>(input == step.first ? position : position + N);
        step.lanes |= 1u << l;
      }
    }
  }
  return network;
}

template <typename T, int K, const auto& network, int o, int s>
[[gnu::always_inline]] inline typename Register<T>::Vector step(const typename Register<T>::Vector (&in)[K]) {
  constexpr auto& step = network.steps[o][s];
  return Register<T>::permute(in[step.first], _mm512_loadu_si512(step.source.data()), in[step.second]);
}

template <typename T, int K, const auto& network, int o, int... later>
[[gnu::always_inline]] inline typename Register<T>::Vector output(const typename Register<T>::Vector (&in)[K],
                                                                  std::integer_sequence<int, later...>) {
  using R = Register<T>;
  typename R::Vector lanes = step<T, K, network, o, 0>(in);
  ((lanes = R::blend(static_cast<typename R::Mask>(network.steps[o][later + 1].lanes), lanes,
                     step<T, K, network, o, later + 1>(in))),
   ...);
  return lanes;
}

template <typename T, int K, const auto& network, int... o>
[[gnu::always_inline]] inline void run(const typename Register<T>::Vector (&in)[K],
                                       typename Register<T>::Vector (&out)[K], std::integer_sequence<int, o...>) {
  ((out[o] = output<T, K, network, o>(in, std::make_integer_sequence<int, network.step_count[o] - 1>{})), ...);
}

template <typename T, int N, int K>
inline constexpr auto kToLanes = plan<typename Register<T>::Index, N, K>([](int value, int lane) {
  return lane * K + value;
});
// Output i lane p is element i N + p of the states, value (i N + p) % K of state (i N + p) / K, which is
// lane (i N + p) / K of input (the lane vector) (i N + p) % K.
template <typename T, int N, int K>
inline constexpr auto kToStates = plan<typename Register<T>::Index, N, K>([](int output, int position) {
  const int element = output * N + position;
  return (element % K) * N + element / K;
});

/// K vectors of one register each from `from` to `to` through the network.
template <typename T, int K, const auto& network>
[[gnu::always_inline]] inline void transpose(const T* from, T* to) {
  using R = Register<T>;
  constexpr int N = static_cast<int>(64 / sizeof(T));
  typename R::Vector in[K], out[K];
  for (int i = 0; i < K; ++i) in[i] = R::load(from + i * N);
  run<T, K, network>(in, out, std::make_integer_sequence<int, K>{});
  for (int i = 0; i < K; ++i) R::store(to + i * N, out[i]);
}

}  // namespace lane_transpose_detail

template <typename T, int N, int K>
[[gnu::always_inline]] inline void to_lanes(const T* states, T (&lanes)[K][N]) {
  static_assert(kLaneTransposeInRegisters<T, N>);
  lane_transpose_detail::transpose<T, K, lane_transpose_detail::kToLanes<T, N, K>>(states, &lanes[0][0]);
}

template <typename T, int N, int K>
[[gnu::always_inline]] inline void to_states(const T (&lanes)[K][N], T* states) {
  static_assert(kLaneTransposeInRegisters<T, N>);
  lane_transpose_detail::transpose<T, K, lane_transpose_detail::kToStates<T, N, K>>(&lanes[0][0], states);
}

}  // namespace flightsim::batch

#endif  // __AVX512F__
