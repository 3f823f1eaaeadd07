#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run the whole ctest suite, then
# ci/sanitize.sh (ASan + UBSan) and the case-loader fuzzer for 60 s (ci/fuzz.sh).
# Usage: ci/test.sh [--fast] [CTEST ARGS...]   (--fast: the Release ctest only; arguments go to that ctest)
# About 28 minutes on a fresh 2-core machine as slow as CI's (installs ≈ 0–2, Release build ≈ 7, ctest ≈ 5, sanitizer
# build and tests ≈ 15, fuzzer ≈ 1.5; a fresh clone of git 8d5cb17 took 28.0 min on 2026-12-22, packages installed).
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
step "fuzzing the case loader and the run-format reader"
bash ci/fuzz.sh 60
