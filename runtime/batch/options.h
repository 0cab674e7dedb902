// Batch evaluation - how many threads share a batch (kept apart from packet.h, so that interfaces can
// name the options without including the SIMD headers).
#pragma once

namespace flightsim::batch {

/// How a batch is split over the machine's cores.
struct Options {
  /// Threads to use at most, the calling thread included; 0: std::thread::hardware_concurrency().
  /// A batch never uses more threads than it has packets.
  unsigned threads = 0;
};

}  // namespace flightsim::batch
