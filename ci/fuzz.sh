#!/usr/bin/env bash
# Fuzz the case loader with libFuzzer (clang, ASan + UBSan) for a bounded time; fails on any crash, leak or report.
# Usage: ci/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash ci/install_deps.sh fuzz
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DWCBSMPM_BUILD_TESTS=OFF -DWCBSMPM_BUILD_BENCHMARKS=OFF -DWCBSMPM_FUZZ=ON >/dev/null
cmake --build build/fuzz --target case_loader_fuzzer
corpus=build/fuzz/corpus
rm -rf "$corpus" && mkdir -p "$corpus"
find verification/bad_inputs verification/cases -maxdepth 1 -type f -name "*.toml" -exec cp {} "$corpus"/ \;
log=build/fuzz/fuzz.log
# -rss_limit_mb: the loader refuses cases too large to allocate, so memory must stay small.
if ! build/fuzz/verification/fuzz/case_loader_fuzzer "$corpus" -max_total_time="$seconds" -rss_limit_mb=1024 \
     -timeout=10 -print_final_stats=1 -artifact_prefix=build/fuzz/ > "$log" 2>&1; then
  tail -40 "$log" >&2
  echo "fuzz: FAILED (artifact in build/fuzz/)" >&2
  exit 1
fi
runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
echo "fuzz: ${seconds} s, ${runs} executions, no crash, leak or sanitizer report"
