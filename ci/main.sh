#!/usr/bin/env bash
# The README's main command: install dependencies, build, run the validation cases, write the report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
out=${1:-report}
mkdir -p "$out"
for q in 1 2 3; do
  echo "== dam break, order $q, Δ = 0.02 m (2D) ==" >&2
  build/release/solver/wcbsmpm run verification/cases/dambreak_lobovsky_h300.toml --out "$out/runs/dambreak_q$q" --set basis.order=$q --threads 2
done
echo "outputs in $out/runs" >&2
