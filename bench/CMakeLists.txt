# The cost harness of `wcbsmpm bench` (always built: the CLI links it) and, with WCBSMPM_BUILD_BENCHMARKS, the
# Google Benchmark micro-benchmarks of the kernels and of the team's synchronisations (not run by ctest: performance is measured, not asserted).
add_library(wcbsmpm_bench_harness harness/cost_benchmark.cpp harness/core_to_core.cpp)
target_include_directories(wcbsmpm_bench_harness PUBLIC harness/include)
find_package(Threads REQUIRED)  # the independent runs of the thread study (independent_runs.hpp), core_to_core.cpp
target_link_libraries(wcbsmpm_bench_harness PUBLIC wcbsmpm_solver Threads::Threads PRIVATE fmt::fmt wcbsmpm_warnings)
# Where `wcbsmpm bench` finds its shipped cases when it is run outside the project root.
target_compile_definitions(wcbsmpm_bench_harness PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")

if(WCBSMPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # kernels_benchmark: the kernels and the machine's peaks; team_sync_benchmark: the floor under the step's waits,
  # equal work between the step's synchronisations (two threads).
  foreach(name kernels_benchmark team_sync_benchmark)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE wcbsmpm_solver benchmark::benchmark wcbsmpm_warnings)
    target_compile_definitions(${name} PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")
  endforeach()
endif()
