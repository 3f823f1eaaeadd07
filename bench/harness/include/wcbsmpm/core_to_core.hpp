// How long a cache line takes to pass from one core to another: the cost of every line the threads of a split
// step hand each other (a barrier's count and generation, the DOFs at a slab edge, a grid record one thread
// updates and the other reads). On a VM it can change about threefold within the hour, and the two-thread step
// follows it; independent runs, which share no line, do not (docs/performance_threads.md).
// bench.csv's '#' lines give it before and after the study, so that a reader can tell which hours a table is of.
#pragma once

#include <string>

namespace wcbsmpm {

/// One-way time (ns) of a cache line passed back and forth between the first two CPUs of this process's
/// affinity mask: two threads, each pinned to one of them, take turns to write a counter the other waits for;
/// the median over `rounds` of the mean over `round_trips` round trips, halved. NaN with fewer than two CPUs
/// or where threads cannot be pinned (not Linux).
inline constexpr int core_to_core_round_trips = 20000, core_to_core_rounds = 5;
double core_to_core_ns(int round_trips = core_to_core_round_trips, int rounds = core_to_core_rounds);

/// The same (default rounds) as text for bench.csv's '#' lines: "61.2 ns (CPUs 0 and 1)", or "not measured
/// (fewer than two CPUs, or threads not pinnable)".
std::string core_to_core_description();

}  // namespace wcbsmpm
