// Batch evaluation - threads kept alive across evaluate_batch calls.
//
// Starting a thread per call is enough for one large batch, but a new thread needs time to reach an
// idle core: on this project's 2-vCPU VM two threads started per call gave 0.5-1.45 x one thread's
// speed for calls of 0.1-1 ms of work and 1.4-2.1 x for calls of 2-18 ms (benchmarks/RESULTS.md, "Batch").
// A caller that evaluates batch after batch (a simulation loop, a workspace scan in chunks) keeps one
// Workers and passes it in batch::Options. Between calls each worker spins for a short while before it
// sleeps (the wait policy of OpenMP runtimes), so back-to-back calls find it already running on its
// core; a worker that has slept is woken by C++20 atomic notify. The spin starts with the CPU's pause
// hint and turns to yielding the core after kPauseSpin: a pause loop sees the next call sooner (an
// empty run on two threads 1.4-1.7 -> 0.7-1.1 us), yielding lets a thread that shares the core run.
//
// Needs the C++20 standard library only.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace flightsim::batch {

class Workers {
 public:
  /// How long an idle worker spins before it sleeps, and for how much of that with the pause hint only.
  static constexpr std::chrono::microseconds kSpin{2000};
  static constexpr std::chrono::microseconds kPauseSpin{50};

  /// `threads` threads in all, the caller of run() included (0: std::thread::hardware_concurrency(), at
  /// least 1), so threads - 1 are started here.
  explicit Workers(unsigned threads = 0) {
    const unsigned total = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    threads_.reserve(total - 1);
    for (unsigned k = 1; k < total; ++k) threads_.emplace_back([this, k] { serve(k); });
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  ~Workers() {
    stopping_.store(true);
    generation_.fetch_add(1);
    generation_.notify_all();
  }  // the jthreads join here

  /// Threads that share a run, the caller included.
  unsigned size() const { return static_cast<unsigned>(threads_.size()) + 1; }

  /// Calls task(part) for every part < min(parts, size()), part 0 on the calling thread, and returns when
  /// all have returned. `task` must not throw, nor call run() of the same Workers (it would wait for
  /// itself). Calls from several threads at once are taken one at a time.
  void run(std::size_t parts, const std::function<void(std::size_t)>& task) {
    const std::lock_guard<std::mutex> one_run_at_a_time(run_mutex_);
    parts_ = std::min<std::size_t>(parts, size());
    if (parts_ == 0) return;
    task_ = &task;
    pending_.store(static_cast<int>(threads_.size()));  // every worker checks in, so none still reads task_
    generation_.fetch_add(1);                           // publishes task_ and parts_ to the workers
    generation_.notify_all();
    task(0);
    wait_while_not(pending_, 0);
    task_ = nullptr;
  }

 private:
  template <typename Integer>
  static bool spin_while(const std::atomic<Integer>& value, Integer current) {
    const auto start = std::chrono::steady_clock::now();
    bool yielding = false;
    for (unsigned round = 1; value.load() == current; ++round) {
      if (!yielding) {
        pause();
        if (round % 64 == 0)  // the clock read every 64th round only
          yielding = std::chrono::steady_clock::now() - start > kPauseSpin;
        continue;
      }
      if (std::chrono::steady_clock::now() - start > kSpin) return false;
      std::this_thread::yield();  // lets a thread that shares this core (a loaded machine) finish its part
    }
    return true;
  }

  /// The CPU's spin-wait hint (x86 pause: fewer wasted cycles and no memory-order stall on exit).
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  // Returns when `value` reads `wanted`, spinning first, then sleeping on atomic wait.
  static void wait_while_not(std::atomic<int>& value, int wanted) {
    for (int seen = value.load(); seen != wanted; seen = value.load())
      if (!spin_while(value, seen)) value.wait(seen);
  }

  void serve(std::size_t index) {
    std::uint64_t seen = 0;
    for (;;) {
      if (!spin_while(generation_, seen)) generation_.wait(seen);
      seen = generation_.load();
      if (stopping_.load()) return;
      if (index < parts_) (*task_)(index);
      if (pending_.fetch_sub(1) == 1) pending_.notify_one();
    }
  }

  std::mutex run_mutex_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t parts_ = 0;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stopping_{false};
  std::vector<std::jthread> threads_;  // last: started after, joined before, the members they read
};

}  // namespace flightsim::batch
