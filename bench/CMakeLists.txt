# Google Benchmark micro-benchmarks of the kernels (not run by ctest: performance is measured, not asserted).
find_package(benchmark REQUIRED)
add_executable(kernels_benchmark kernels_benchmark.cpp)
target_link_libraries(kernels_benchmark PRIVATE wcbsmpm_solver benchmark::benchmark wcbsmpm_warnings)
target_compile_definitions(kernels_benchmark PRIVATE WCBSMPM_CASES_DIR="${PROJECT_SOURCE_DIR}/verification/cases")
