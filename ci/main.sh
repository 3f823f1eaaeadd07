#!/usr/bin/env bash
# The README's main command: install dependencies, then build, run the validation cases and write the report
# (reports/generate_report.sh; arguments are passed on, e.g. --quick or --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/install_deps.sh peer && exec bash reports/generate_report.sh "$@"
