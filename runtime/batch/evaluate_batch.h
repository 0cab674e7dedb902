// Batch evaluation - one function of many states, split over SIMD lanes (packet.h) and threads.
//
// Threads are std::thread rather than OpenMP: nothing beyond the C++ standard library and no
// compiler flag a user's build must also set. Packets are fixed runs of N consecutive states and each
// is computed alike in any thread, so every result is deterministic however the threads share them.
// A caller with many batches keeps a batch::Workers (workers.h) and passes it in the options.
//
//   std::vector<Vec6> poses = ...;  std::vector<Vec6> lengths(poses.size());
//   batch::Workers workers;  // optional: threads kept across calls
//   batch::evaluate_batch<8>(batch::inputs(poses), batch::outputs(lengths), {0, &workers},
//                            [](const auto& pose, auto& L) { L = gen_default::leg_lengths(pose); });
//
// Needs Eigen and the C++20 standard library only.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "runtime/batch/options.h"
#include "runtime/batch/packet.h"
#include "runtime/batch/workers.h"

namespace flightsim::batch {

/// Threads `options` asks for (0: all of its workers', else the machine's hardware threads; at least 1).
inline unsigned requested_threads(const Options& options) {
  if (options.workers) return std::min(options.workers->size(), options.threads > 0 ? options.threads : ~0u);
  return options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
}

/// Calls body(first, valid) for consecutive packets of N states covering 0 .. count - 1 (valid = N
/// but for a shorter last packet). Each thread - the calling one, those of options.workers or threads
/// started for this call - owns an equal contiguous slice of the packets and works through it in runs
/// taken from the slice's counter; a thread that has finished its own slice takes runs from the
/// others' until none is left, so a thread on a busier core simply takes fewer. The slices are the same
/// from call to call, so a thread finds the states of its slice in its own core's caches when a
/// caller evaluates the same arrays again. Which thread computes a state never changes its value.
/// `body` must be safe to call concurrently on different states and must not throw (an exception
/// escaping a thread ends the program).
template <int N, typename Body>
void for_each_packet(std::size_t count, const Options& options, Body&& body) {
  static_assert(N >= 1, "a packet has at least one lane");
  const std::size_t packets = (count + N - 1) / N;
  if (packets == 0) return;
  const std::size_t threads = std::min<std::size_t>(requested_threads(options), packets);
  // About 64 runs per slice: a thread takes runs from its own slice's counter (a cache line no other
  // core touches until it steals), so small runs cost little, and the threads finish at most one small
  // run apart. Runs this small from one shared counter would move the states between the cores from
  // call to call (two cores gave 1.4-1.6 x one instead of 1.7-1.95 x: benchmarks/RESULTS.md, "Batch").
  const std::size_t run_length = std::max<std::size_t>(1, packets / (64 * threads));
  struct alignas(64) Slice {  // a cache line each: threads take runs from their own counter
    std::atomic<std::size_t> next;
    std::size_t end;
  };
  std::vector<Slice> slices(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    slices[t].next.store(packets * t / threads);
    slices[t].end = packets * (t + 1) / threads;
  }
  const auto take_runs = [&body, &slices, count, threads, run_length](std::size_t part) {
    for (std::size_t k = 0; k < threads; ++k) {
      Slice& slice = slices[(part + k) % threads];
      for (std::size_t begin = slice.next.fetch_add(run_length); begin < slice.end;
           begin = slice.next.fetch_add(run_length)) {
        for (std::size_t p = begin; p < std::min(slice.end, begin + run_length); ++p) {
          const std::size_t first = p * N;
          body(first, static_cast<int>(std::min<std::size_t>(N, count - first)));
        }
      }
    }
  };
  if (threads == 1) return take_runs(0);
  if (options.workers) return options.workers->run(threads, take_runs);
  std::vector<std::jthread> workers;
  workers.reserve(threads - 1);
  for (std::size_t part = 1; part < threads; ++part) workers.emplace_back(take_runs, part);
  take_runs(0);
}  // the jthreads join here

/// The spans of `containers` (std::vector, std::array, std::span, ...) for evaluate_batch's inputs.
template <typename... Containers>
auto inputs(const Containers&... containers) {
  return std::make_tuple(std::span<const typename Containers::value_type>(containers)...);
}

/// The spans of `containers` for evaluate_batch's outputs.
template <typename... Containers>
auto outputs(Containers&... containers) {
  return std::make_tuple(std::span<typename Containers::value_type>(containers)...);
}

namespace detail {

template <typename>
struct PacketOf;
template <typename T, int R, int C, int Options, int MaxR, int MaxC>
struct PacketOf<Eigen::Matrix<T, R, C, Options, MaxR, MaxC>> {
  template <int N>
  using type = PacketMatrix<T, N, R, C>;
};

template <typename Tuple>
std::size_t common_size(const Tuple& spans, std::size_t expected, const char* what) {
  std::apply(
      [&](const auto&... s) {
        if (((s.size() != expected) || ...))
          throw std::invalid_argument(std::string("evaluate_batch: every ") + what +
                                      " must hold as many states as the first input");
      },
      spans);
  return expected;
}

}  // namespace detail

/// For every state k < count: function(in_0[k], ..., in_m[k], out_0[k], ..., out_n[k]), evaluated N
/// states per call with packet scalars (the inputs as PacketMatrix, the outputs as PacketMatrix
/// references, every one of which it must write). `function` is a generic callable such as a lambda with auto
/// parameters calling a generated function; ins and outs are tuples of spans of fixed-size Eigen matrices (inputs(),
/// outputs()). Throws std::invalid_argument when the spans differ in length. The values are those of
/// the scalar call state by state (bit for bit where both are compiled with the same FMA fusion).
template <int N, typename... In, typename... Out, typename Function>
void evaluate_batch(const std::tuple<std::span<const In>...>& ins, const std::tuple<std::span<Out>...>& outs,
                    const Options& options, Function&& function) {
  static_assert(sizeof...(In) >= 1, "evaluate_batch: at least one input");
  const std::size_t count = std::get<0>(ins).size();
  detail::common_size(ins, count, "input");
  detail::common_size(outs, count, "output");
  for_each_packet<N>(count, options, [&](std::size_t first, int valid) {
    std::apply(
        [&](const auto&... in) {
          std::tuple<typename detail::PacketOf<Out>::template type<N>...> results;
          std::apply([&](auto&... result) { function(load<N>(in, first, valid)..., result...); }, results);
          std::apply(
              [&](const auto&... result) {
                std::apply([&](const auto&... out) { (store<N>(result, out, first, valid), ...); }, outs);
              },
              results);
        },
        ins);
  });
}

}  // namespace flightsim::batch
