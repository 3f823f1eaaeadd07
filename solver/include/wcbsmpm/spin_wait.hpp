// spin_until(): how a thread of the step's region waits for the others (TeamBarrier, the strip flags of
// StripSchedule): spinning on the flag, then yielding its core between looks.
#pragma once

#include <cctype>
#include <cstdlib>
#include <string>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

namespace wcbsmpm {

/// The CPUs this process may run on (its affinity mask on Linux, as libgomp counts them).
inline int available_cpus() {
#ifdef __linux__
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
#endif
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

/// The OpenMP wait policy a user asked for (OMP_WAIT_POLICY, read as libgomp reads it: either word in any case).
enum class WaitPolicy { unset, active, passive };

inline WaitPolicy wait_policy_from(const char* value) {
  if (value == nullptr) return WaitPolicy::unset;
  std::string word(value);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word == "passive") return WaitPolicy::passive;
  if (word == "active") return WaitPolicy::active;
  return WaitPolicy::unset;
}

/// Spins before a waiting thread starts to yield its core, in a team of `threads` on `cpus` CPUs. A team that
/// fits the CPUs spins 2^17 times (about 35 µs on this VM, longer than the step's waits): each `sched_yield` is a
/// system call, and a thread inside one sees the flag late. With 1000 spins (0.27 µs) the 2D q = 1 step at
/// Δ = 0.01 m on two threads took 1.05× longer and waited 3 points more of it (docs/performance_threads.md,
/// "Spinning before yielding"). A team larger than the CPUs yields after 1000: the thread waited for may not be
/// running. libgomp does the same (GOMP_SPINCOUNT 300 000, and 100 when the threads outnumber the CPUs). With the
/// passive policy a waiting thread yields at once, for a user who shares the cores with other work.
inline int spins_before_yield(int threads, int cpus, WaitPolicy policy) {
  if (policy == WaitPolicy::passive) return 0;
  return threads <= cpus ? 1 << 17 : 1000;
}

/// The same for this process: its CPUs and its OMP_WAIT_POLICY, read once.
inline int spins_before_yield(int threads) {
  static const int cpus = available_cpus();
  static const WaitPolicy policy = wait_policy_from(std::getenv("OMP_WAIT_POLICY"));
  return spins_before_yield(threads, cpus, policy);
}

/// Returns once done() is true; a thread of a team of `threads` spins on it, then yields between looks.
template <class Done>
void spin_until(int threads, Done&& done) {
  const int spins_before = spins_before_yield(threads);
  for (int spins = 0; !done(); ++spins)
    if (spins > spins_before) std::this_thread::yield();
}

}  // namespace wcbsmpm
