#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run the whole ctest suite, then
# ci/sanitize.sh (ASan + UBSan) and the case-loader fuzzer for 60 s (ci/fuzz.sh).
# Usage: ci/test.sh [--fast] [CTEST ARGS...]   (--fast: the Release ctest only; arguments go to that ctest)
# About 26–30 minutes on a fresh 2-core machine (installs ≈ 0–2, Release build ≈ 4.7–5.5, ctest ≈ 2.7–3.2, sanitizer build
# and tests ≈ 15–17, fuzzer ≈ 1.5; a fresh clone of git c5b4b55 took 26 min 19 s on 2026-12-17, packages installed).
set -euo pipefail
cd "$(dirname "$0")/.."
fast=0
if [ "${1:-}" = "--fast" ]; then fast=1; shift; fi
step() { printf '\n== %s (%s) ==\n' "$*" "$(date +%H:%M:%S)" >&2; }
step "dependencies"
bash ci/install_deps.sh browser fuzz
step "Release build"
cmake --preset release >/dev/null
cmake --build --preset release
step "ctest, every label"
ctest --preset release "$@"
[ $fast = 1 ] && exit 0
step "ASan + UBSan: unit, transfer, hydrostatic, reliability"
bash ci/sanitize.sh
step "fuzzing the case loader"
bash ci/fuzz.sh 60
