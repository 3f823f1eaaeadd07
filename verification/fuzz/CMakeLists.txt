# libFuzzer target for the case loader (clang only): see ci/fuzz.sh.
add_executable(case_loader_fuzzer case_loader_fuzzer.cpp)
target_link_libraries(case_loader_fuzzer PRIVATE wcbsmpm_case)
target_compile_options(case_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(case_loader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
