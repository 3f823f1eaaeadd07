#!/usr/bin/env bash
# Builds with AddressSanitizer + UBSan (preset debug-asan, -O1) and runs the unit, transfer and reliability labels
# and the fast part of the hydrostatic label under it (about 10 minutes on 2 cores).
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
run_ctest -L 'unit|transfer|reliability'
# hydrostatic: the in-process wall-quadrature and placement checks and the whole solver on the Δ = 0.04 m column,
# q = 1 and 2 (45 s each here). The label's other runs take 2 to 17 minutes each under ASan on 2 cores (measured:
# q = 1 at Δ = 0.02 m 127 s, q = 3 Gauss at 0.04 m 201 s); they run unsanitised in the Release ctest.
run_ctest -L hydrostatic -R '^(WallQuadrature|ParticlePlacement|run[.]hydrostatic_q[12]_d004$)'
