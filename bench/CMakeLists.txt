# The cost harness of `wcbsmpm bench` (always built: the CLI links it) and, with WCBSMPM_BUILD_BENCHMARKS, the
# Google Benchmark micro-benchmarks of the kernels (not run by ctest: performance is measured, not asserted).
add_library(wcbsmpm_bench_harness harness/cost_benchmark.cpp)
target_include_directories(wcbsmpm_bench_harness PUBLIC harness/include)
target_link_libraries(wcbsmpm_bench_harness PUBLIC wcbsmpm_solver PRIVATE fmt::fmt wcbsmpm_warnings)
# Where `wcbsmpm bench` finds its shipped cases when it is run outside the project root.
target_compile_definitions(wcbsmpm_bench_harness PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")

if(WCBSMPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(kernels_benchmark kernels_benchmark.cpp)
  target_link_libraries(kernels_benchmark PRIVATE wcbsmpm_solver benchmark::benchmark wcbsmpm_warnings)
  target_compile_definitions(kernels_benchmark PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")
  # The floor under the step's waits: equal work between the step's synchronisations (two threads).
  add_executable(team_sync_benchmark team_sync_benchmark.cpp)
  target_link_libraries(team_sync_benchmark PRIVATE wcbsmpm_solver benchmark::benchmark wcbsmpm_warnings)
  target_compile_definitions(team_sync_benchmark PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")
endif()
