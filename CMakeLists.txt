cmake_minimum_required(VERSION 3.25)
project(wcbsmpm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WCBSMPM_BUILD_TESTS "Build the verification suite" ON)
option(WCBSMPM_BUILD_BENCHMARKS "Build the Google Benchmark kernels (bench/kernels_benchmark)" ON)
option(WCBSMPM_SANITIZER_SIZED "Shorter runs for the hydrostatic label (the sanitizer build; verification/README.md)" OFF)
option(WCBSMPM_FUZZ "Build the libFuzzer target of the case loader (clang)" OFF)

# Every dependency is a Debian package (ci/install_deps.sh); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Architecture (-march, option WCBSMPM_ARCH) and floating-point contraction (WCBSMPM_FP_CONTRACT) for every target,
# so a plain `cmake -DCMAKE_BUILD_TYPE=Release` build and the presets compile the same code (docs/build_flags.md).
include(cmake/WcbsmpmBuildFlags.cmake)

# Warnings as an interface target, not global flags.
add_library(wcbsmpm_warnings INTERFACE)
target_compile_options(wcbsmpm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

add_subdirectory(solver)
add_subdirectory(bench)  # the harness of `wcbsmpm bench` always; the kernel benchmarks with WCBSMPM_BUILD_BENCHMARKS
add_subdirectory(reports)
if(WCBSMPM_FUZZ)
  add_subdirectory(verification/fuzz)
endif()
if(WCBSMPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(verification)
endif()
