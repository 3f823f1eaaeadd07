# label: report — the validation report (issue 6) generated in --quick mode as a fixture, then its
# outputs checked: valid figures, metrics.json against the ledger and tolerances of the same run,
# index.html's references, and the page rendered by headless Chromium.
# The checkers decode and parse with libpng and libxml2 (Debian libpng-dev, libxml2-dev).
find_package(PNG REQUIRED)
find_package(LibXml2 REQUIRED)

set(report_quick_dir ${WCBSMPM_RUNS_DIR}/report_quick)
# The driver uses this build tree's binaries (--no-build) and its convergence tables, if any.
add_test(NAME report.generate_quick
  COMMAND bash ${PROJECT_SOURCE_DIR}/reports/generate_report.sh --quick --no-build --build ${CMAKE_BINARY_DIR}
    --out ${report_quick_dir})
set_tests_properties(report.generate_quick PROPERTIES
  FIXTURES_SETUP report_quick LABELS report PROCESSORS 2 TIMEOUT 900)
# When the convergence studies run in the same ctest invocation, the report reads their tables
# after they are written (DEPENDS orders only; it does not pull the studies into `ctest -L report`).
get_property(_convergence_tests DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../convergence PROPERTY TESTS)
set_tests_properties(report.generate_quick PROPERTIES
  DEPENDS "${_convergence_tests};LiteratureClaims.LedgerEntriesL1AndL2AreWrittenWithTheirNumbers")

# The checkers: thin wrappers over libpng and libxml2, tested on known inputs (the test writes its PNGs
# with libpng's encoder, so it links libpng itself).
add_library(wcbsmpm_report_checks STATIC png_image.cpp xml_check.cpp html_links.cpp page_text.cpp)
target_include_directories(wcbsmpm_report_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wcbsmpm_report_checks PRIVATE wcbsmpm_warnings PNG::PNG LibXml2::LibXml2)

wcbsmpm_gtest(report_checks_test report report_checks_test.cpp)
target_link_libraries(report_checks_test PRIVATE wcbsmpm_report_checks PNG::PNG)
gtest_discover_tests(report_checks_test PROPERTIES LABELS report)

# C5 and C6 on a bench.csv written by the bench harness's writer (no fixture: the rows are the test's own).
wcbsmpm_gtest(cost_claims_test report cost_claims_test.cpp)
target_link_libraries(cost_claims_test PRIVATE wcbsmpm_report wcbsmpm_bench_harness nlohmann_json::nlohmann_json)
gtest_discover_tests(cost_claims_test PROPERTIES LABELS report)

# The grid-study section on a hand-made study (no fixture: the study is the test's own).
wcbsmpm_gtest(grid_study_section_test report grid_study_section_test.cpp)
target_link_libraries(grid_study_section_test PRIVATE wcbsmpm_report nlohmann_json::nlohmann_json)
gtest_discover_tests(grid_study_section_test PROPERTIES LABELS report)

# The page on hand-made inputs: cmark-gfm's rendering, Markdown escaping, the claims' grid verdicts (no fixture).
wcbsmpm_gtest(report_page_test report report_page_test.cpp)
target_link_libraries(report_page_test PRIVATE wcbsmpm_report nlohmann_json::nlohmann_json)
gtest_discover_tests(report_page_test PROPERTIES LABELS report)

# Fig. 5's pointwise ±U band on synthetic gauge series of known order (no fixture).
wcbsmpm_gtest(gauge_uncertainty_test report gauge_uncertainty_test.cpp)
target_link_libraries(gauge_uncertainty_test PRIVATE wcbsmpm_report)
gtest_discover_tests(gauge_uncertainty_test PROPERTIES LABELS report)

foreach(t report_output_test report_browser_test)
  wcbsmpm_gtest(${t} report ${t}.cpp)
  target_link_libraries(${t} PRIVATE wcbsmpm_report_checks wcbsmpm_report nlohmann_json::nlohmann_json)
  target_compile_definitions(${t} PRIVATE WCBSMPM_REPORT_DIR="${report_quick_dir}" WCBSMPM_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${t} PROPERTIES LABELS report FIXTURES_REQUIRED report_quick)
endforeach()

# The roofline section on a kernel-benchmark JSON of the test's own, and bench/roofline_counts.hpp's record sizes
# against the solver's types (no fixture).
wcbsmpm_gtest(roofline_section_test report roofline_section_test.cpp)
target_link_libraries(roofline_section_test PRIVATE wcbsmpm_report wcbsmpm_solver nlohmann_json::nlohmann_json)
target_include_directories(roofline_section_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
gtest_discover_tests(roofline_section_test PROPERTIES LABELS report)

# The section on other solvers' runs (docs/run_format.md) on hand-made validation outputs (no fixture).
wcbsmpm_gtest(peer_section_test report peer_section_test.cpp)
target_link_libraries(peer_section_test PRIVATE wcbsmpm_report nlohmann_json::nlohmann_json)
gtest_discover_tests(peer_section_test PROPERTIES LABELS report)

# The peer solver's S2 series for the pressure figure: filtered as the suite's, its file name made safe.
wcbsmpm_gtest(peer_figure_data_test report peer_figure_data_test.cpp)
target_link_libraries(peer_figure_data_test PRIVATE wcbsmpm_report nlohmann_json::nlohmann_json)
gtest_discover_tests(peer_figure_data_test PROPERTIES LABELS report)
