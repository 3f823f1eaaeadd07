// in_parallel_region(): how the solver enters OpenMP, once per step rather than once per kernel;
// thread_block(): the contiguous share of a loop that each thread of the region takes; seconds_now(): the clock of
// the threads' times (thread_times.hpp).
#pragma once

#include <chrono>
#include <cstddef>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wcbsmpm {

/// Run f() by every thread of one parallel region when more than one thread
/// is set, and on the calling thread alone otherwise. The kernels of
/// transfer.hpp share out their loops among the threads of the region
/// (thread_block, StripSchedule), so either way they do the same work in the
/// same order per DOF. No region at all on one thread: libgomp ends every
/// region and every barrier with a futex wake-up even in a team of one, and
/// a region per kernel cost 12 system calls per step, 18 % of a q = 1,
/// Δ = 0.04 m step on this machine.
template <class F>
void in_parallel_region(F&& f) {
#ifdef _OPENMP
  if (omp_get_max_threads() > 1) {
#pragma omp parallel
    f();
    return;
  }
#endif
  f();
}

/// The number of threads of the calling region (1 outside one).
inline int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

/// The calling thread's number in its region (0 outside one).
inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// The threads that in_parallel_region() will start.
inline int region_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Indices [begin, end) of a loop of n.
struct IndexBlock {
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// Thread t of T takes [n·t/T, n·(t+1)/T): contiguous blocks in thread order.
/// Unlike `omp for schedule(static)`, whose split the standard leaves to the
/// implementation, two loops of the same n give each thread the same block,
/// so a thread may read what it wrote in an earlier loop without a barrier.
inline IndexBlock thread_block(std::size_t n, int thread = thread_index(), int threads = team_size()) {
  const auto t = static_cast<std::size_t>(thread), T = static_cast<std::size_t>(threads);
  return {n * t / T, n * (t + 1) / T};
}

/// Seconds on the monotonic clock (the ThreadTimes of a step): about 20
/// reads per thread per step; their cost is in docs/performance_threads.md.
inline double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace wcbsmpm
