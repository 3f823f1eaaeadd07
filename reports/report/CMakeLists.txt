# wcbsmpm-report: assembles OUT/index.html, OUT/report.md and OUT/metrics.json from what
# reports/generate_report.sh left in OUT (runs, validation ledger, bench.csv, figures) and the
# convergence tables of the build tree. Needs wcbsmpm_validation (reports/CMakeLists.txt). The page is report.md
# rendered by cmark-gfm (Debian libcmark-gfm-dev and libcmark-gfm-extensions-dev; pkg-config libcmark-gfm, which
# links both).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
add_library(wcbsmpm_report STATIC
  text_format.cpp
  report_inputs.cpp
  cost_claims.cpp
  convergence_results.cpp
  grid_study_section.cpp
  gauge_uncertainty.cpp
  impact_pressure_section.cpp
  peer_section.cpp
  roofline_section.cpp
  report_document.cpp
  claims_summary.cpp
  appendices.cpp
  report_page.cpp
  html_page.cpp
  experiment_band.cpp)
target_include_directories(wcbsmpm_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wcbsmpm_report
  PUBLIC wcbsmpm_validation wcbsmpm_verification_support nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt wcbsmpm_warnings PkgConfig::CMARK_GFM)

add_executable(wcbsmpm-report report_main.cpp)
target_link_libraries(wcbsmpm-report PRIVATE wcbsmpm_report CLI11::CLI11 fmt::fmt wcbsmpm_warnings)
target_compile_definitions(wcbsmpm-report PRIVATE WCBSMPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Beside wcbsmpm-validate (build/<dir>/reports/), where reports/generate_report.sh looks for both.
set_target_properties(wcbsmpm-report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/..)
