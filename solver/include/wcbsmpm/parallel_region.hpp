// in_parallel_region(): how the solver enters OpenMP, once per step rather than once per kernel.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wcbsmpm {

/// Run f() by every thread of one parallel region when more than one thread
/// is set, and on the calling thread alone otherwise. The kernels of
/// transfer.hpp share out their loops with orphaned worksharing, so either
/// way they do the same work in the same order per DOF. No region at all on
/// one thread: libgomp ends every region and every barrier with a futex
/// wake-up even in a team of one, and a region per kernel cost 12 system
/// calls per step, 18 % of a q = 1, Δ = 0.04 m step on this machine.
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

}  // namespace wcbsmpm
