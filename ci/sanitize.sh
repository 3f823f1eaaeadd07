#!/usr/bin/env bash
# Builds with AddressSanitizer + UBSan (preset debug-asan, -O1) and runs the fast labels under it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh
cmake --preset debug-asan >/dev/null
cmake --build --preset debug-asan
# halt_on_error: any report fails the test that produced it.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --preset debug-asan "$@"
