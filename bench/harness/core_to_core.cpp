// core_to_core_ns(): a cache line ping-ponged between two pinned threads.
#include "wcbsmpm/core_to_core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace wcbsmpm {
namespace {

#ifdef __linux__
constexpr std::chrono::milliseconds budget{25};  // of a round

// The first two CPUs of the calling thread's affinity mask, or {-1, -1}.
std::pair<int, int> first_two_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return {-1, -1};
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE && cpus.size() < 2; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus.size() == 2 ? std::pair{cpus[0], cpus[1]} : std::pair{-1, -1};
}

bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

const double none = std::numeric_limits<double>::quiet_NaN();

// core_to_core_ns() between CPUs a and b (a < 0: none).
double one_way_ns(int a, int b, int round_trips, int rounds) {
  if (a < 0 || round_trips < 1 || rounds < 1) return none;
  std::vector<double> one_way;
  for (int r = 0; r < rounds; ++r) {
    // Odd values are written by the first thread, even ones by the second: each waits for the other's. A round
    // stops after `budget` (checked between round trips), so that on a machine whose CPUs are taken, where a
    // trip can wait for a time slice, the measurement stays short.
    // The line on a cache line of its own: the flags and counters beside it on the stack, written by one of
    // the threads, added their own transfers to each trip and read 1.7 times the standalone ping-pong's time
    // (docs/performance_threads.md).
    struct alignas(64) Line {
      std::atomic<long> value{0};
    };
    static_assert(sizeof(Line) == 64);
    Line line;
    std::atomic<bool> pinned_a{true}, pinned_b{true}, stop{false};
    std::atomic<int> ready{0};  // both pinned and running before the clock starts
    const auto wait_for_both = [&] {
      ready.fetch_add(1);
      while (ready.load() < 2) {
      }
    };
    double seconds = 0.0;
    long trips = 0;
    const long last = 2L * round_trips;
    std::thread second([&] {
      pinned_b = pin_to(b);
      wait_for_both();
      for (long v = 2; v <= last; v += 2) {
        while (line.value.load(std::memory_order_acquire) != v - 1)
          if (stop.load(std::memory_order_relaxed)) return;
        line.value.store(v, std::memory_order_release);
      }
    });
    std::thread first([&] {
      pinned_a = pin_to(a);
      wait_for_both();
      const auto start = std::chrono::steady_clock::now();
      long done = 0;  // a local, in a register: not on the stack beside the line
      for (long v = 1; v < last; v += 2) {
        line.value.store(v, std::memory_order_release);
        while (line.value.load(std::memory_order_acquire) != v + 1) {
        }
        ++done;  // a clock read every 64 trips: about 0.5 ns a trip
        if (done % 64 == 0 && std::chrono::steady_clock::now() - start > budget) break;
      }
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      trips = done;
      stop = true;
    });
    first.join();
    second.join();
    if (!pinned_a || !pinned_b) return none;
    one_way.push_back(1e9 * seconds / static_cast<double>(2 * trips));
  }
  std::nth_element(one_way.begin(), one_way.begin() + rounds / 2, one_way.end());
  return one_way[static_cast<std::size_t>(rounds / 2)];
}
#endif

}  // namespace

double core_to_core_ns(int round_trips, int rounds) {
#ifdef __linux__
  const auto [a, b] = first_two_cpus();
  return one_way_ns(a, b, round_trips, rounds);
#else
  (void)round_trips;
  (void)rounds;
  return std::numeric_limits<double>::quiet_NaN();
#endif
}

std::string core_to_core_description() {
  const std::string not_measured = "not measured (fewer than two CPUs, or threads not pinnable)";
#ifdef __linux__
  const auto [a, b] = first_two_cpus();
  const double ns = one_way_ns(a, b, core_to_core_round_trips, core_to_core_rounds);
  return std::isnan(ns) ? not_measured : fmt::format("{:.1f} ns (CPUs {} and {})", ns, a, b);
#else
  return not_measured;
#endif
}

}  // namespace wcbsmpm
