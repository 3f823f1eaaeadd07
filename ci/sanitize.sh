#!/usr/bin/env bash
# Builds with AddressSanitizer + UBSan (preset debug-asan: -O2, assertions on) and runs the unit, transfer,
# hydrostatic and reliability labels under it. The hydrostatic label is sanitizer-sized (WCBSMPM_SANITIZER_SIZED:
# every check, shorter runs; verification/hydrostatic/CMakeLists.txt). About 15–17 minutes on 2 cores from fresh (16.8 at git c5b4b55).
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh
cmake --preset debug-asan >/dev/null
# Only what the labels run: the CLI (the case-run fixtures) and their test executables.
labels=(unit transfer hydrostatic reliability)
targets=(wcbsmpm)
for l in "${labels[@]}"; do
  targets+=($(grep -ho 'wcbsmpm_gtest([a-z_0-9]*' "verification/$l/CMakeLists.txt" | sed 's/wcbsmpm_gtest(//'))
done
cmake --build --preset debug-asan --target "${targets[@]}"
# halt_on_error: any report fails the test that produced it.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
run_ctest() { ctest --test-dir build/debug-asan -j2 --output-on-failure "$@"; }
run_ctest -L 'unit|transfer|hydrostatic|reliability'
