#!/usr/bin/env bash
# Fuzz the case loader and the run-format reader with libFuzzer (clang, ASan + UBSan), each for a bounded time;
# fails on any crash, leak or report.
# Usage: ci/fuzz.sh [SECONDS]   (default 60, per target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash ci/install_deps.sh fuzz
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DWCBSMPM_BUILD_TESTS=OFF -DWCBSMPM_BUILD_BENCHMARKS=OFF -DWCBSMPM_FUZZ=ON >/dev/null
cmake --build build/fuzz --target case_loader_fuzzer run_format_fuzzer
# fuzz NAME CORPUS: one target on its corpus folder.
fuzz() {
  local name=$1 corpus=$2 log=build/fuzz/$1.log
  # -rss_limit_mb: the loaders refuse inputs too large to allocate, so memory must stay small.
  if ! "build/fuzz/verification/fuzz/$name" "$corpus" -max_total_time="$seconds" -rss_limit_mb=1024 \
       -timeout=10 -print_final_stats=1 -artifact_prefix="build/fuzz/$name-" > "$log" 2>&1; then
    tail -40 "$log" >&2
    echo "fuzz $name: FAILED (artifact in build/fuzz/)" >&2
    exit 1
  fi
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  echo "fuzz $name: ${seconds} s, ${runs} executions, no crash, leak or sanitizer report"
}
corpus=build/fuzz/corpus
rm -rf "$corpus" && mkdir -p "$corpus"
find verification/bad_inputs verification/cases -maxdepth 1 -type f -name "*.toml" -exec cp {} "$corpus"/ \;
fuzz case_loader_fuzzer "$corpus"
# The run-format corpus: each malformed folder as one input, run.json, a line "---", probes.csv.
run_corpus=build/fuzz/run_format_corpus
rm -rf "$run_corpus" && mkdir -p "$run_corpus"
for d in verification/bad_inputs/run_format/*/; do
  name=$(basename "$d")
  { cat "$d/run.json" 2>/dev/null || true; printf '\n---\n'; cat "$d/probes.csv"; } > "$run_corpus/$name"
done
fuzz run_format_fuzzer "$run_corpus"
