# label reliability: bad input never crashes, the key reference is current, the step loop does not allocate,
# interrupts and blow-ups lose nothing, a rerun into an old folder leaves nothing of the old run.
wcbsmpm_gtest(bad_input_test reliability bad_input_test.cpp)
target_compile_definitions(bad_input_test PRIVATE
  WCBSMPM_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../bad_inputs"
  WCBSMPM_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(bad_input_test PROPERTIES LABELS reliability)

wcbsmpm_gtest(step_allocation_test reliability step_allocation_test.cpp)
gtest_discover_tests(step_allocation_test PROPERTIES LABELS reliability)

wcbsmpm_gtest(interrupt_restart_test reliability interrupt_restart_test.cpp)
# The dam break each run simulates: 0.25 s (25 000 steps, about a second in Release, long enough to be caught in
# its first third); the sanitizer-sized build, 16 times slower, 0.1 s (the run, cut and restart took 100 s to 0.25 s).
if(WCBSMPM_SANITIZER_SIZED)
  target_compile_definitions(interrupt_restart_test PRIVATE WCBSMPM_RUN_END_S="0.1")
else()
  target_compile_definitions(interrupt_restart_test PRIVATE WCBSMPM_RUN_END_S="0.25")
endif()
# Each on 1 and 2 threads (the 2-thread runs step in one parallel region, Stepper::step_while).
gtest_discover_tests(interrupt_restart_test PROPERTIES LABELS reliability PROCESSORS 2)

wcbsmpm_gtest(output_folder_test reliability output_folder_test.cpp)
gtest_discover_tests(output_folder_test PROPERTIES LABELS reliability)
