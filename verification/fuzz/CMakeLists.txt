# libFuzzer targets (clang only): see ci/fuzz.sh. The case loader, and the run-format reader of the validation tool.
add_executable(case_loader_fuzzer case_loader_fuzzer.cpp)
target_link_libraries(case_loader_fuzzer PRIVATE wcbsmpm_case)
add_executable(run_format_fuzzer run_format_fuzzer.cpp)
target_link_libraries(run_format_fuzzer PRIVATE wcbsmpm_validation)
foreach(fuzzer case_loader_fuzzer run_format_fuzzer)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
