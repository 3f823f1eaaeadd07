# Report tooling. validation/: the dam-break metrics and claims ledger (issue 4) and the
# wcbsmpm-validate tool that writes metrics.json, claims.json and claims.md from run folders.

# tables/: the reader of the project's CSV dialect (fast-cpp-csv-parser): reference tables, probes.csv, bench.csv.
add_library(wcbsmpm_tables STATIC tables/reference_table.cpp)
target_include_directories(wcbsmpm_tables PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tables>)
target_link_libraries(wcbsmpm_tables PRIVATE wcbsmpm_warnings)
# fast-cpp-csv-parser's error class copies file names with strncpy; its truncation warning is not ours.
target_compile_options(wcbsmpm_tables PRIVATE -Wno-stringop-truncation)

add_library(wcbsmpm_validation STATIC
  validation/metrics.cpp
  validation/experiment.cpp
  validation/markdown_text.cpp
  validation/run_format.cpp
  validation/run_folder.cpp
  validation/dambreak_metrics.cpp
  validation/velocity_field.cpp
  validation/verdict.cpp
  validation/claims.cpp
  validation/claims_markdown.cpp
  validation/grid_convergence.cpp
  validation/validation_uncertainty.cpp
  validation/dambreak_quantities.cpp
  validation/grid_study.cpp
  validation/input_uncertainty.cpp
  validation/impact_pressure.cpp)
target_include_directories(wcbsmpm_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wcbsmpm_validation
  PUBLIC wcbsmpm_tables wcbsmpm_case nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt wcbsmpm_warnings)

add_executable(wcbsmpm-validate validation/validate_main.cpp)
target_link_libraries(wcbsmpm-validate PRIVATE wcbsmpm_validation wcbsmpm_solver CLI11::CLI11 fmt::fmt wcbsmpm_warnings)
target_compile_definitions(wcbsmpm-validate PRIVATE WCBSMPM_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/reference_data")
# The report generator reads the verification suite's convergence studies (verification/support): built with it.
if(WCBSMPM_BUILD_TESTS)
  add_subdirectory(report)
endif()

# `cmake --install`: the validation tool and the reference tables it reads by default (share/wcbsmpm/reference_data,
# found beside the installed binary when the source tree is not there).
include(GNUInstallDirs)
install(TARGETS wcbsmpm-validate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference_data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wcbsmpm/reference_data
  PATTERN "pysph_*" EXCLUDE)
target_compile_definitions(wcbsmpm-validate PRIVATE
  WCBSMPM_INSTALLED_REFERENCE_DIR="../${CMAKE_INSTALL_DATADIR}/wcbsmpm/reference_data")
