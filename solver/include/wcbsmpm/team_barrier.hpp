// TeamBarrier: the barrier of the step's parallel region, a counter and a generation number spun on.
#pragma once

#include "wcbsmpm/spin_wait.hpp"

#include <atomic>

namespace wcbsmpm {

/// A barrier for the threads of one parallel region: the last of the T
/// threads to arrive resets the count and starts the next generation, the
/// others spin until it has (spin_until). Everything a thread wrote before it arrived is
/// visible to every thread after it leaves (the count's acquire-release
/// increments, then the generation's release store and the waiters'
/// acquire loads). The step's six synchronisations use it instead of
/// `#pragma omp barrier`: libgomp's barrier takes 1.35–1.46 µs on two threads
/// of this 2-core VM, this one 0.46–0.54 µs (docs/performance_threads.md),
/// and a 2D step at Δ = 0.01 m lasts about 0.2 ms on two threads.
class TeamBarrier {
 public:
  /// Called by each of the `threads` threads of the team; returns when all have called it.
  void arrive_and_wait(int threads) {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads - 1) {
      arrived_.store(0, std::memory_order_relaxed);  // ordered before the release below: the next generation sees 0
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    spin_until(threads, [&] { return generation_.load(std::memory_order_acquire) != generation; });
  }

 private:
  alignas(64) std::atomic<int> arrived_{0};          // threads of this generation that have arrived
  alignas(64) std::atomic<unsigned> generation_{0};  // a cache line apart: the spinning readers do not slow the count
};

}  // namespace wcbsmpm
