// Batch evaluation - how many threads share a batch (kept apart from packet.h, so that interfaces can
// name the options without including the SIMD headers).
#pragma once

namespace flightsim::batch {

class Workers;  // workers.h

/// How a batch is split over the machine's cores.
struct Options {
  /// Threads to use at most, the calling thread included; 0: std::thread::hardware_concurrency(), or
  /// with `workers` all of theirs. A batch never uses more threads than it has packets.
  unsigned threads = 0;
  /// Threads kept alive across calls (not owned; must outlive the call): without them each call starts
  /// and joins its own threads, which pays off only for large batches (workers.h says why).
  Workers* workers = nullptr;
};

}  // namespace flightsim::batch
