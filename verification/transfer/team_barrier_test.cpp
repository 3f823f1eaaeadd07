// TeamBarrier, the barrier of the step's parallel region: no thread leaves a generation before every thread has
// arrived, and each sees what the others wrote before they arrived; with as many threads as cores and with more.
// spin_until's count of spins before a yield, by team size and OMP_WAIT_POLICY.
#include "wcbsmpm/team_barrier.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

namespace wcbsmpm {
namespace {

// In each of `rounds` rounds every thread writes the round into its own plain (not atomic) slot and adds one to a
// shared count, passes the barrier, and reads every slot and the count; a second barrier ends the round, before
// anyone writes the next. Returns the reads that found a slot or the count behind the round: a thread let through
// before the last one arrived, or a write not made visible by the barrier.
long stale_reads(int threads, int rounds) {
  TeamBarrier barrier;
  std::vector<long> slot(static_cast<std::size_t>(threads), -1);
  std::atomic<long> arrivals{0};
  std::atomic<long> stale{0};
#pragma omp parallel num_threads(threads)
  {
    const int T = omp_get_num_threads();
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    for (long round = 0; round < rounds; ++round) {
      slot[t] = round;
      arrivals.fetch_add(1, std::memory_order_relaxed);
      barrier.arrive_and_wait(T);
      long behind = arrivals.load(std::memory_order_relaxed) < T * (round + 1);
      for (const long value : slot) behind += value != round;
      if (behind > 0) stale.fetch_add(behind, std::memory_order_relaxed);
      barrier.arrive_and_wait(T);
    }
  }
  return stale.load();
}

// With one thread, a thread per core, and more threads than cores (the waiting ones yield their core: this
// terminates only if they do). A barrier that lets threads through early fails here: a thread that does not wait
// reads the others' slots of the round before, which on two threads happened in nearly every round when the wait
// was taken out.
TEST(TeamBarrier, NoThreadLeavesBeforeAllArriveAndAllSeeEachOthersWrites) {
  for (const int threads : {1, 2, 3, 4}) EXPECT_EQ(stale_reads(threads, 20000), 0) << threads << " threads";
}

// The barrier holds no state between generations but the generation number: the same barrier serves teams of
// different sizes one after another, as the stepper's schedule does when the thread count changes between steps.
TEST(TeamBarrier, ServesTeamsOfDifferentSizesInTurn) {
  TeamBarrier barrier;
  for (const int threads : {2, 1, 3, 2}) {
    std::vector<int> slot(static_cast<std::size_t>(threads), 0);
    long stale = 0;
#pragma omp parallel num_threads(threads) reduction(+ : stale)
    {
      const int T = omp_get_num_threads();
      slot[static_cast<std::size_t>(omp_get_thread_num())] = 1;
      barrier.arrive_and_wait(T);
      for (const int value : slot) stale += value != 1;
      barrier.arrive_and_wait(T);
    }
    EXPECT_EQ(stale, 0) << threads << " threads";
  }
}

// The waits spin long while the team fits the CPUs (a yield is a system call, and late to see the flag) and yield
// soon once it does not (the thread waited for may not be running): on a 2-CPU machine the 3- and 4-thread rounds
// above take the short count.
TEST(SpinWait, YieldsSoonOnlyWhenTheTeamOutnumbersTheCpus) {
  const int cpus = available_cpus();
  ASSERT_GE(cpus, 1);
  if (const unsigned hardware = std::thread::hardware_concurrency(); hardware > 0) {
    EXPECT_LE(cpus, static_cast<int>(hardware));
  }
  EXPECT_EQ(spins_before_yield(2, 2, WaitPolicy::unset), spins_before_yield(1, 2, WaitPolicy::unset));
  EXPECT_GT(spins_before_yield(2, 2, WaitPolicy::unset), 100 * spins_before_yield(3, 2, WaitPolicy::unset));
  EXPECT_EQ(spins_before_yield(2, 2, WaitPolicy::active), spins_before_yield(2, 2, WaitPolicy::unset));
  EXPECT_EQ(spins_before_yield(3, 2, WaitPolicy::active), spins_before_yield(3, 2, WaitPolicy::unset));
  // This process's count is that of its CPUs and its environment.
  const WaitPolicy policy = wait_policy_from(std::getenv("OMP_WAIT_POLICY"));
  EXPECT_EQ(spins_before_yield(cpus), spins_before_yield(cpus, cpus, policy));
  EXPECT_EQ(spins_before_yield(cpus + 1), spins_before_yield(cpus + 1, cpus, policy));
}

// OMP_WAIT_POLICY=passive (either word in any case, as libgomp reads it) makes a waiting thread yield its core at
// once, in a team of any size; any other value leaves the counts above.
TEST(SpinWait, PassivePolicyYieldsAtOnce) {
  EXPECT_EQ(wait_policy_from("passive"), WaitPolicy::passive);
  EXPECT_EQ(wait_policy_from("PASSIVE"), WaitPolicy::passive);
  EXPECT_EQ(wait_policy_from("Active"), WaitPolicy::active);
  EXPECT_EQ(wait_policy_from(nullptr), WaitPolicy::unset);
  EXPECT_EQ(wait_policy_from("sleepy"), WaitPolicy::unset);
  EXPECT_EQ(spins_before_yield(1, 2, WaitPolicy::passive), 0);
  EXPECT_EQ(spins_before_yield(2, 2, WaitPolicy::passive), 0);
  EXPECT_EQ(spins_before_yield(3, 2, WaitPolicy::passive), 0);
}

}  // namespace
}  // namespace wcbsmpm
