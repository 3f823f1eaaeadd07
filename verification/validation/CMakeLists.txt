# label: validation (see verification/README.md; the tools and the ledger: reports/README.md)
# The dam break of Lobovský et al. (2014), H = 300 mm, against the digitised curves (issue 4).
# The paper's set-up (Δ = 0.02 m, gate at 2 m/s, Δt = 1e-5 s, to T* = 8) is run once per order
# as a fixture and checked many times; the particle snapshots at the paper's Fig. 6 instants
# (case output.snapshot_times, CSV) are kept for claim C7, periodic VTU output is off.
# One thread per run (ctest -j2 runs two at once): on the shared 2-core machine a 2-thread
# OpenMP run under load took 5.1 ms/step against 0.15 ms/step for one thread when idle.
set(validation_runs)
foreach(q 1 2 3)
  wcbsmpm_case_run(validation_q${q}_d002 dambreak_lobovsky_h300.toml LABELS validation
    GROUP validation_d002 SET basis.order=${q} output.vtu_dt=0)
  list(APPEND validation_runs validation_q${q}_d002)
endforeach()

# The claims ledger of these runs: metrics.json, claims.json, claims.md.
set(validation_ledger_dir ${WCBSMPM_RUNS_DIR}/validation_ledger_d002)
set(validation_run_dirs)
foreach(run IN LISTS validation_runs)
  list(APPEND validation_run_dirs ${WCBSMPM_RUNS_DIR}/${run})
endforeach()
add_test(NAME validate.ledger_d002
  COMMAND wcbsmpm-validate ${validation_run_dirs} --out ${validation_ledger_dir} --quiet)
set_tests_properties(validate.ledger_d002 PROPERTIES
  FIXTURES_REQUIRED validation_d002 FIXTURES_SETUP validation_ledger_d002 LABELS validation)

# Metric definitions on synthetic curves and on the experimental tables (no run needed).
wcbsmpm_gtest(validation_metrics_test validation metrics_test.cpp)
target_link_libraries(validation_metrics_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(validation_metrics_test PROPERTIES LABELS validation)

# The verdict rule of every claim and check: a difference against k = 2 standard uncertainties (no run needed).
wcbsmpm_gtest(verdict_test validation verdict_test.cpp)
target_link_libraries(verdict_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(verdict_test PROPERTIES LABELS validation)

# The claims read as comparisons with uncertainties, on hand-made metrics and a hand-made grid study (no run needed).
wcbsmpm_gtest(claims_verdicts_test validation claims_verdicts_test.cpp)
target_link_libraries(claims_verdicts_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(claims_verdicts_test PROPERTIES LABELS validation)

# The claims ledger's decision rules on numbers with known answers (no run needed).
wcbsmpm_gtest(claims_rules_test validation claims_rules_test.cpp)
target_link_libraries(claims_rules_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(claims_rules_test PROPERTIES LABELS validation)

# Solution verification (issue 16): GCI, least-squares uncertainty and V&V 20 on known answers (no run needed).
wcbsmpm_gtest(grid_convergence_test validation grid_convergence_test.cpp)
target_link_libraries(grid_convergence_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(grid_convergence_test PROPERTIES LABELS validation)

# The dam-break SRQs and the grid study on synthetic runs of known order, and V&V 20 by hand (no run needed).
wcbsmpm_gtest(grid_study_test validation grid_study_test.cpp)
target_link_libraries(grid_study_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(grid_study_test PROPERTIES LABELS validation)

# The tolerances of issue 4 on the three runs.
wcbsmpm_gtest(dambreak_validation_test validation dambreak_validation_test.cpp)
target_link_libraries(dambreak_validation_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(dambreak_validation_test PROPERTIES LABELS validation FIXTURES_REQUIRED validation_d002)

# The impact-pressure definitions on synthetic sensor records and on the experiment's band (no run needed).
wcbsmpm_gtest(impact_metrics_test validation impact_metrics_test.cpp)
target_link_libraries(impact_metrics_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(impact_metrics_test PROPERTIES LABELS validation)

# The pressure sensors S1-S4 of the three runs against Lobovský's Table 2 and Fig. 31 band (issue 18).
wcbsmpm_gtest(impact_pressure_test validation impact_pressure_test.cpp)
target_link_libraries(impact_pressure_test PRIVATE wcbsmpm_validation)
gtest_discover_tests(impact_pressure_test PROPERTIES LABELS validation FIXTURES_REQUIRED validation_d002)

# The ledger written by wcbsmpm-validate: a verdict for every claim, consistent with its checks.
wcbsmpm_gtest(claims_ledger_test validation claims_ledger_test.cpp)
target_compile_definitions(claims_ledger_test PRIVATE WCBSMPM_LEDGER_DIR="${validation_ledger_dir}")
gtest_discover_tests(claims_ledger_test PROPERTIES LABELS validation FIXTURES_REQUIRED validation_ledger_d002)

# The run format dambreak-run/1 from the outside (docs/run_format.md): folders written by the test itself, the
# malformed folders of bad_inputs/run_format with their one-line errors, and the escaping of run.json's text.
wcbsmpm_gtest(run_format_test validation run_format_test.cpp)
target_link_libraries(run_format_test PRIVATE wcbsmpm_validation)
target_compile_definitions(run_format_test PRIVATE
  WCBSMPM_VALIDATE="$<TARGET_FILE:wcbsmpm-validate>"
  WCBSMPM_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../bad_inputs")
gtest_discover_tests(run_format_test PROPERTIES LABELS validation)

# The PySPH peer's adapter (peers/pysph/): its conversion of the committed PySPH output
# (reference_data/pysph_lobovsky2014_h300, dx = 0.02 m) to the run format, with Debian's python3 and numpy only
# (no PySPH on the CI machine); then the converted folder through wcbsmpm-validate.
set(peer_sample ${WCBSMPM_RUNS_DIR}/pysph_sample)
add_test(NAME peer.pysph_conversion COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/peers/pysph/test_convert.py)
set_tests_properties(peer.pysph_conversion PROPERTIES LABELS validation)
add_test(NAME peer.pysph_sample_validates
  COMMAND sh -c "rm -rf '${peer_sample}' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/peers/pysph/convert.py' '${PROJECT_SOURCE_DIR}/reference_data/pysph_lobovsky2014_h300/pysph_out' '${peer_sample}/run' && '$<TARGET_FILE:wcbsmpm-validate>' '${peer_sample}/run' --out '${peer_sample}/validation' --quiet && grep -q '\"series\": \"pysph-wcsph' '${peer_sample}/validation/metrics.json'")
set_tests_properties(peer.pysph_sample_validates PROPERTIES LABELS validation)
# Live: PySPH itself at the coarsest spacing, when Debian's python3 has it (label peer; minutes on first use, when
# PySPH compiles its kernels into ~/.pysph).
execute_process(COMMAND /usr/bin/python3 -c "import pysph" RESULT_VARIABLE pysph_missing OUTPUT_QUIET ERROR_QUIET)
if(pysph_missing EQUAL 0)
  set(peer_live ${WCBSMPM_RUNS_DIR}/pysph_live)
  add_test(NAME peer.pysph_live_d002
    COMMAND sh -c "rm -rf '${peer_live}' && bash '${PROJECT_SOURCE_DIR}/peers/pysph/run_peer.sh' 0.02 '${peer_live}/run' && '$<TARGET_FILE:wcbsmpm-validate>' '${peer_live}/run' --out '${peer_live}/validation' --quiet")
  set_tests_properties(peer.pysph_live_d002 PROPERTIES LABELS peer TIMEOUT 900)
endif()

# docs/run_format.md's 20-line writer, executed as written, and its folders through wcbsmpm-validate --grid-study.
add_test(NAME docs.run_format_example
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_format_example.py ${PROJECT_SOURCE_DIR}/docs/run_format.md
          $<TARGET_FILE:wcbsmpm-validate> ${WCBSMPM_RUNS_DIR}/run_format_example)
set_tests_properties(docs.run_format_example PROPERTIES LABELS validation)
