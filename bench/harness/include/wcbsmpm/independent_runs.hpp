// What the machine gives T threads of the same work: T independent 1-thread runs of the same configuration,
// stepping together, each on a thread of its own with nothing shared and nothing to wait for. What they reach
// over one thread alone is what the cores give that much work at that moment; a split of one run over T
// threads can come to it and no further, whatever its balance (docs/performance_threads.md: on this VM two
// such runs reach 1.9-2.0× one thread also in the hours in which the split of one run gave only 1.5-1.7×).
#pragma once

#include "wcbsmpm/parallel_region.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <atomic>
#include <cstddef>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

namespace wcbsmpm {

/// What one independent run did in a window: its steps, and the seconds from the common release to its end.
struct RunTime {
  long long steps = 0;
  double seconds = 0.0;
};

/// The speed-up over one thread that independent runs reached together: the sum of their rates (steps a
/// second) times the 1-thread row's seconds a step. T runs on T free cores as fast as one alone give T; two
/// runs time-sharing one core give 1, plus up to the last step each takes after the window's time is up.
inline double combined_speedup(double one_thread_s_per_step, const std::vector<RunTime>& runs) {
  double steps_per_s = 0.0;
  for (const RunTime& run : runs)
    if (run.seconds > 0.0) steps_per_s += static_cast<double>(run.steps) / run.seconds;
  return steps_per_s * one_thread_s_per_step;
}

/// Steps each of `steppers` on a std::thread of its own (no OpenMP team: each thread is its own initial
/// thread, set to one OpenMP thread, so its stepper runs without a region), all released at once, each
/// until `seconds` have passed since the release (at least one step), and returns their RunTimes. A run's
/// seconds count from the common release, not from its own start: a run the scheduler starts late has had
/// less of the window, not a window of its own. A stepper that has failed takes no step. An exception in a
/// run is rethrown after all have ended.
template <class Stepper>
std::vector<RunTime> step_independently(const std::vector<std::unique_ptr<Stepper>>& steppers, double dt,
                                        double seconds) {
  const std::size_t n = steppers.size();
  std::vector<RunTime> times(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> ready{0};
  std::atomic<bool> go{false};
  double release = 0.0;  // written before go is set, read after it is seen
  std::vector<std::thread> runs;
  runs.reserve(n);
  for (std::size_t r = 0; r < n; ++r)
    runs.emplace_back([&, r] {
#ifdef _OPENMP
      omp_set_num_threads(1);  // this thread's own setting: Stepper::step_while then opens no region
#endif
      ready.fetch_add(1);
      while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
      long long steps = 0;
      try {
        if (!steppers[r]->failure().failed)
          steppers[r]->step_while(dt, [&] { return ++steps, seconds_now() - release < seconds ? dt : 0.0; });
      } catch (...) {
        errors[r] = std::current_exception();
      }
      times[r] = {steps, seconds_now() - release};
    });
  while (ready.load() < n) std::this_thread::yield();
  release = seconds_now();
  go.store(true, std::memory_order_release);
  for (std::thread& run : runs) run.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return times;
}

}  // namespace wcbsmpm
