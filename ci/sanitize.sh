#!/usr/bin/env bash
# Builds with AddressSanitizer + UBSan (preset debug-asan: -O1, assertions on) and runs the unit, transfer,
# hydrostatic and reliability labels under it. The hydrostatic label is sanitizer-sized (WCBSMPM_SANITIZER_SIZED:
# every check, shorter runs; verification/hydrostatic/CMakeLists.txt). About 17 minutes on 2 slow cores from fresh
# (2026-12-22: build 7.9 min, 447 tests 535 s; verification/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh
cmake --preset debug-asan >/dev/null
# Only what the labels run: the CLI (the case-run fixtures) and their test executables.
labels=(unit transfer hydrostatic reliability)
targets=(wcbsmpm)
# The test executables the sanitizer-sized tree defines (it leaves some out: verification/hydrostatic/CMakeLists.txt).
defined=$(ninja -C build/debug-asan -t targets all | sed -n 's/^\([a-z_0-9]*\): phony$/\1/p')
for l in "${labels[@]}"; do
  for t in $(grep -ho 'wcbsmpm_gtest([a-z_0-9]*' "verification/$l/CMakeLists.txt" | sed 's/wcbsmpm_gtest(//'); do
    if grep -qx "$t" <<< "$defined"; then targets+=("$t"); fi
  done
done
cmake --build --preset debug-asan --target "${targets[@]}"
# halt_on_error: any report fails the test that produced it.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
run_ctest() { ctest --test-dir build/debug-asan -j2 --output-on-failure "$@"; }
run_ctest -L 'unit|transfer|hydrostatic|reliability'
