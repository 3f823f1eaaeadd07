// run_benchmarks(): the main() of the Google Benchmark binaries in bench/, each with its own default thread count.
#pragma once

#include <benchmark/benchmark.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstdlib>

namespace wcbsmpm {

/// Google Benchmark's main on `default_threads` OpenMP threads, unless OMP_NUM_THREADS says otherwise.
inline int run_benchmarks(int argc, char** argv, [[maybe_unused]] int default_threads) {
#ifdef _OPENMP
  if (!std::getenv("OMP_NUM_THREADS")) omp_set_num_threads(default_threads);
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace wcbsmpm
