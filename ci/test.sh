#!/usr/bin/env bash
# The README's test command: install dependencies, build (Release), run the whole ctest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh
bash ci/install_deps.sh browser
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release "$@"
