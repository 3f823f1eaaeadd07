# The layered verification suite. ctest labels: unit, transfer, hydrostatic,
# convergence, validation (the dam break), report, reliability, smoke (solver end-to-end).
find_package(GTest REQUIRED)
include(GoogleTest)

# Support code shared by the checks and the report: tolerances, oracles, the refinement-study fit
# (ConvergenceStudy) and the 1D Lagrangian reference of the grid-crossing study.
add_library(wcbsmpm_verification_support STATIC support/convergence_study.cpp support/lagrangian_1d.cpp)
target_include_directories(wcbsmpm_verification_support PUBLIC support)
target_link_libraries(wcbsmpm_verification_support
  PUBLIC wcbsmpm_tables wcbsmpm_solver Threads::Threads fmt::fmt PRIVATE wcbsmpm_warnings)

set(WCBSMPM_RUNS_DIR ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(WCBSMPM_CASES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cases)

# wcbsmpm_case_run(NAME CASE [GROUP G] [SET k=v ...]): a CTest fixture that runs a case
# once into runs/NAME; the tests that check it declare FIXTURES_REQUIRED NAME, or the
# GROUP name shared by several runs (gtest_discover_tests cannot pass a list of
# fixtures through PROPERTIES, so checks of several runs require their group).
function(wcbsmpm_case_run name case_file)
  cmake_parse_arguments(ARG "" "LABELS;THREADS;GROUP" "SET" ${ARGN})
  if(NOT ARG_THREADS)
    set(ARG_THREADS 1)
  endif()
  set(args)
  foreach(s IN LISTS ARG_SET)
    list(APPEND args --set ${s})
  endforeach()
  add_test(NAME run.${name}
    COMMAND wcbsmpm run ${WCBSMPM_CASES_DIR}/${case_file} --out ${WCBSMPM_RUNS_DIR}/${name} --quiet --threads ${ARG_THREADS} ${args})
  set_tests_properties(run.${name} PROPERTIES FIXTURES_SETUP "${name};${ARG_GROUP}" LABELS "${ARG_LABELS}" PROCESSORS ${ARG_THREADS})
endfunction()

# A gtest executable whose tests get a label; fixtures are attached by the caller.
function(wcbsmpm_gtest target label)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE wcbsmpm_verification_support GTest::gtest_main wcbsmpm_warnings)
  target_compile_definitions(${target} PRIVATE
    WCBSMPM_RUNS_DIR="${WCBSMPM_RUNS_DIR}"
    WCBSMPM_CASES_DIR="${WCBSMPM_CASES_DIR}"
    WCBSMPM_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference_data"
    WCBSMPM_CLI="$<TARGET_FILE:wcbsmpm>")
endfunction()

add_subdirectory(smoke)
add_subdirectory(unit)
add_subdirectory(transfer)
add_subdirectory(hydrostatic)
add_subdirectory(validation)
add_subdirectory(convergence)
add_subdirectory(reliability)
add_subdirectory(report)
