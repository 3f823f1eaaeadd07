#!/usr/bin/env bash
# Builds the solver, runs the validation cases (reusing fresh outputs), and writes the validation report.
#
# Usage: reports/generate_report.sh [--quick] [--out DIR] [--jobs N] [--build DIR] [--no-build] [--convergence DIR]
#   --quick        Δ = 0.04 m to T* = 8, a reduced grid study (Δ = 0.06, 0.03, 0.015 m to t = 0.5 s), the reduced
#                  convergence study and a short benchmark: under a minute once built on a quiet machine
#   --out          output folder (default: report/ at the repository root)
#   --jobs         cases run at once, one thread each (default 2, the machine's cores)
#   --build        build tree (default build/release, configured by `cmake --preset release`)
#   --no-build     use the binaries already in the build tree (the ctest fixture of label `report`)
#   --convergence  folder of convergence tables to report, used as is (default: the job runs the studies itself)
# Convergence studies (verification/convergence): the full report runs `ctest -L convergence` (40 s on 2 jobs) into
# BUILD/verification/runs/convergence; quick mode runs a reduced study, the same 13 refinement studies on their 3
# coarsest levels (convergence_runs --coarsest 3, about 10 s) and the LiteratureClaims test on them, into
# BUILD/verification/runs/convergence_reduced. Either is reused while every table is newer than the test binaries,
# the cases and the study list; quick mode uses fresh full tables when there are some.
# The full report runs q = 1, 2, 3 at Δ = 0.04, 0.02, 0.01, 0.005 m to T* = 8 (the grid study of issue 16 on
# all four), thirteen sensitivity variants (most at q = 2, Δ = 0.02 m; the tall tank, the Gauss layout and the bed
# drag at Δ = 0.01 m too) and the cost benchmark, longest cases first.
# Quick mode runs q = 1, 2, 3 at Δ = 0.04 m to T* = 8 (figures, ledger) and, for the grid study only,
# dambreak_q{q}_d{Δ}_end0.5s at Δ = 0.06, 0.03, 0.015 m to t = 0.5 s (T* = 2.86): the front L* at
# T* = 1, 1.5, 2, the front arrival (where the front reaches the wall by then), the gauges' first arrivals
# and the front RMS; the gauge window means and RMS need T* = 5.5–6 and the report marks them not given.
# A case is re-run only if its inputs or the solver binary changed since its last completed run (a stamp
# in each run folder).
# The runs' wall pressure (pressure.csv, S1-S4) gives the impact-pressure section from validation/impact_pressure.json
# and fig_pressure_s2 (Lobovský's Fig. 31) at Δ = 0.02 m (quick mode: 0.04 m).
# Writes OUT/index.html, OUT/report.md, OUT/metrics.json, OUT/figures/, OUT/runs/, OUT/bench/, OUT/validation/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/report"
quick=0
jobs=2
build=""
no_build=0
convergence=""
args_given="$*"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --out) out=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --build) build=$2; shift ;;
    --no-build) no_build=1 ;;
    --convergence) convergence=$2; shift ;;
    -h|--help) sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "generate_report.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
  shift
done
# Stop before anything long if the figures cannot be drawn.
if ! command -v gnuplot >/dev/null 2>&1; then
  echo "error: gnuplot is needed for the figures: install it with 'sudo apt-get install gnuplot-nox' (or run bash ci/install_deps.sh)" >&2
  exit 1
fi
start_epoch=$(date +%s)
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$root"
log() { printf '[report %s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

default_build=0
if [ -z "$build" ]; then build="$root/build/release"; default_build=1; fi
build=$(mkdir -p "$build" && cd "$build" && pwd)
targets=(wcbsmpm wcbsmpm-validate wcbsmpm-report)
# The convergence suite's binaries exist only in a tree configured with the tests (WCBSMPM_BUILD_TESTS=ON).
conv_targets=(convergence_runs convergence_order_test convergence_study_test lagrangian_1d_test)
tests_on() { grep -q '^WCBSMPM_BUILD_TESTS:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; }
if [ $no_build = 0 ]; then
  if [ $default_build = 1 ]; then
    cmake --preset release >/dev/null
  elif [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  if [ -z "$convergence" ] && tests_on; then targets+=("${conv_targets[@]}"); fi
  # The roofline's kernel benchmark, in a tree configured with WCBSMPM_BUILD_BENCHMARKS (the default).
  if grep -q '^WCBSMPM_BUILD_BENCHMARKS:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then targets+=(kernels_benchmark); fi
  log "building ${targets[*]} in $build"
  cmake --build "$build" --parallel "$jobs" --target "${targets[@]}" >/dev/null
fi
bin="$build/solver/wcbsmpm"
validate="$build/reports/wcbsmpm-validate"
report="$build/reports/wcbsmpm-report"
for exe in "$bin" "$validate" "$report"; do
  [ -x "$exe" ] || { echo "error: $exe not found: build the tree first (or drop --no-build)" >&2; exit 1; }
done
convergence_given=$convergence
solver_hash=$(sha256sum "$bin" | cut -c1-16)

case_2d=verification/cases/dambreak_lobovsky_h300.toml
# Every run: one thread (jobs run side by side), no periodic VTU output (the Fig. 6 snapshots are
# the case's output.snapshot_times, written as CSV too).
common_sets="output.vtu_dt=0"
# NAME|CASE|--set arguments (space-separated key=value), longest first: xargs starts them in list order, so
# the long cases start at once and the short ones fill the two job slots at the end. Wall times on one
# core (2026-12-18, loaded machine): Δ = 0.005 m q = 3 ≈ 440 s, q = 1 ≈ 250 s, q = 2 ≈ 250 s (1.8–3.1 ms per
# step over 140 000 steps, 28 800 particles); the Gauss variant at 0.01 m 197 s; Δ = 0.01 m 62–90 s;
# Δ = 0.02 m 15–30 s; Δ = 0.04 m 4–6 s.
# CFL at Δ = 0.005 m with the fixed Δt = 1e-5 s and c = 100 m/s: C = Δt (c + |v|max)/Δ = 0.20 + 0.002·|v|max
# (|v|max in m/s); |v|max was 5.0, 6.9, 9.4 m/s at Δ = 0.04, 0.02, 0.01 m (manifests' max_cfl_observed
# 0.026, 0.053, 0.109), so C ≈ 0.22, under time.max_cfl = 0.5 (the solver checks C with |v| = 0 at set-up
# and records the largest C it saw, max_cfl_observed, which the report states).
runs=()
if [ $quick = 1 ]; then cells="0.04"; else cells="0.04 0.02 0.01 0.005"; fi
paper() { runs+=("dambreak_q${1}_d${2}|$case_2d|basis.order=$1 domain.cell=$2"); }
grid_runs=()  # the runs of the grid study (wcbsmpm-validate --grid-study)
if [ $quick = 1 ]; then
  # The reduced grid study: to t = 0.5 s (T* = 2.86), no snapshots; named apart from the T* = 8 runs at
  # Δ = 0.04 m, which the figures and the ledger use (two runs of one q and Δ must not meet in one ledger).
  short() {
    runs+=("dambreak_q${1}_d${2}_end0.5s|$case_2d|basis.order=$1 domain.cell=$2 time.end=0.5 output.snapshot_times=[]")
    grid_runs+=("dambreak_q${1}_d${2}_end0.5s")
  }
  # Δ = 0.06, 0.03, 0.015 m (ratio 2; 5, 10 and 20 cells over H, the water block on whole cells at each):
  # 0.04, 0.02, 0.01 m took 87 s of the job on a quiet machine, 60 s of it the three runs at 0.01 m (22–31 s each;
  # 10–13 s at 0.015 m).
  for cell in 0.015 0.03; do for q in 3 1 2; do short $q $cell; done; done
  for q in 3 1 2; do paper $q 0.04; done
  for q in 3 1 2; do short $q 0.06; done
else
  for q in 3 1 2; do paper $q 0.005; done
  runs+=("sensitivity_q3_d0.01_gauss|$case_2d|basis.order=3 domain.cell=0.01 block[0].placement=\"gauss\" block[0].ppc=3")
  for q in 3 1 2; do paper $q 0.01; done
  # At Δ = 0.01 m the run-up jet reaches the ceiling and a sheet falls across H4 (issue 15 note): the same run
  # with the ceiling out of reach (above), and the q = 3 Gauss layout of SPEC §7 (first).
  runs+=("sensitivity_q2_d0.01_tall_box|$case_2d|domain.cell=0.01 domain.size=[1.61,1.2]")
  # Not the paper's model: a bed shear stress, C_f = 0.002 (a smooth bed's turbulent skin friction, 1e-3 to 5e-3),
  # to test whether the film that runs ahead at Δ = 0.01 m is what the experiment's bed brakes (known finding 12).
  runs+=("sensitivity_q3_d0.01_bed_drag|$case_2d|basis.order=3 domain.cell=0.01 walls.bed_drag=0.002")
  runs+=("sensitivity_q2_d0.01_bed_drag|$case_2d|domain.cell=0.01 walls.bed_drag=0.002")
  runs+=("sensitivity_q2_d0.02_bed_drag|$case_2d|walls.bed_drag=0.002")
  runs+=("sensitivity_q3_d0.02_bed_drag|$case_2d|basis.order=3 walls.bed_drag=0.002")
  runs+=("sensitivity_c200|$case_2d|fluid.c=200.0 time.dt=5.0e-6")
  for q in 3 2 1; do paper $q 0.02; done
  runs+=("sensitivity_gate_instant|$case_2d|gate.speed=0.0")
  runs+=("sensitivity_gate_3.46|$case_2d|gate.speed=3.46")
  runs+=("sensitivity_c50|$case_2d|fluid.c=50.0")
  # The boundary model (SPEC §2.4): the first revision's gate contact at particle centres, and its holding walls.
  runs+=("sensitivity_gate_centre|$case_2d|gate.contact=\"centre\"")
  runs+=("sensitivity_walls_holding|$case_2d|walls.contact=\"holding\"")
  for q in 3 1 2; do paper $q 0.04; done
  runs+=("sensitivity_cfl|verification/cases/dambreak_lobovsky_h300_cfl.toml|")
  for cell in $cells; do for q in 1 2 3; do grid_runs+=("dambreak_q${q}_d${cell}"); done; done
fi

# run_case NAME CASE SETS: runs into $out/runs/NAME unless its stamp is current.
run_case() {
  local name=$1 file=$2 sets="$3 $common_sets" dir="$out/runs/$1" args=()
  local -
  set -f  # block[0].… and [1.61,1.2] are --set values, not file patterns
  for s in $sets; do args+=(--set "$s"); done
  local stamp
  stamp=$( { echo "$solver_hash"; sha256sum "$file"; echo "$sets"; } | sha256sum | cut -c1-32)
  if [ -f "$dir/stamp" ] && [ "$(cat "$dir/stamp")" = "$stamp" ] && grep -q '"status": "completed"' "$dir/manifest.json" 2>/dev/null; then
    touch "$dir/stamp"  # done in this job: the progress line counts stamps newer than the run list
    log "reuse  $name (inputs and solver unchanged)"
    return 0
  fi
  rm -rf "$dir"
  mkdir -p "$dir"
  date +%s > "$dir/start_epoch"
  sha256sum "$file" | cut -d' ' -f1 > "$dir/case_sha256.txt"
  echo "$sets" > "$dir/sets.txt"
  log "run    $name"
  if "$bin" run "$file" --out "$dir" --quiet --threads 1 "${args[@]}" 2> "$dir/stderr.txt"; then
    echo "$stamp" > "$dir/stamp"
    log "done   $name ($(grep -o '"ms_per_step": [0-9.e-]*' "$dir/manifest.json" | cut -d' ' -f2) ms/step, $(( $(date +%s) - $(cat "$dir/start_epoch") )) s)"
  else
    log "FAILED $name: $(tail -1 "$dir/stderr.txt")"
  fi
}

# progress: one line every 10 s while cases run — each running case's simulated time and ETA.
progress() {
  local total=$1 end_s=$2
  while sleep 10; do
    local line="" done_n=0 now
    now=$(date +%s)
    for r in "${runs[@]}"; do
      local name=${r%%|*} dir="$out/runs/${r%%|*}" e=$end_s
      if [ -f "$dir/stamp" ] && [ "$dir/stamp" -nt "$out/runs/list.txt" ]; then done_n=$((done_n + 1)); continue; fi
      [ -f "$dir/probes.csv.part" ] && [ -f "$dir/start_epoch" ] || continue
      # A run's own end time if its --set list has one (the quick grid study's runs).
      [[ $r =~ time\.end=([0-9.e+-]+) ]] && e=${BASH_REMATCH[1]}
      local t
      t=$(tail -n 1 "$dir/probes.csv.part" | cut -d, -f1)
      line+=$(awk -v n="$name" -v t="$t" -v e="$e" -v s="$(cat "$dir/start_epoch")" -v now="$now" \
        'BEGIN { if (t + 0 <= 0) { printf " %s starting;", n; exit }
                 f = t / e; el = now - s; printf " %s %.0f%% (ETA %.0f s);", n, 100 * f, el * (1 - f) / f }' 2>/dev/null || true)
    done
    log "cases ${done_n}/${total} done;${line:- waiting}"
  done
}

export -f run_case log
export out bin solver_hash common_sets
end_s=$(awk -F= '/^\[time\]/ { s = 1 } s && $1 ~ /^end *$/ { gsub(/ /, "", $2); print $2; exit }' "$case_2d")
log "${#runs[@]} cases, $jobs at a time, into $out/runs (each simulates ${end_s} s, or its time.end)"
# Each job reads its line of the list (xargs passes only the line number: a --set value such as
# gate.contact="centre" keeps its quotes). Written first: the progress line counts as done the stamps newer than it.
mkdir -p "$out/runs"
printf '%s\n' "${runs[@]}" > "$out/runs/list.txt"
progress "${#runs[@]}" "$end_s" &
progress_pid=$!
trap 'kill "$progress_pid" 2>/dev/null || true' EXIT
seq 1 "${#runs[@]}" | xargs -P "$jobs" -I{} bash -c 'IFS="|" read -r n f s < <(sed -n "{}p" "$out/runs/list.txt"); run_case "$n" "$f" "$s"'
kill "$progress_pid" 2>/dev/null || true
wait "$progress_pid" 2>/dev/null || true

# ---- Convergence studies (verification/convergence), after the cases, on the same job slots ----
conv_bin="$build/verification/convergence"
conv_list="$conv_bin/studies.txt"  # "NAME ARGS..." per study, written by verification/convergence/CMakeLists.txt
full_conv="$build/verification/runs/convergence"     # where ctest -L convergence writes
reduced_conv="$build/verification/runs/convergence_reduced"
# conv_fresh DIR: every study of the list has its levels.csv in DIR, and claims_literature.json is there, each newer
# than every binary of the suite, the cases the studies read and the list (a fresh result of those inputs).
conv_fresh() {
  local dir=$1 f i inputs=("$conv_list") outputs=("$1/claims_literature.json")
  for f in "${conv_targets[@]}"; do [ -f "$conv_bin/$f" ] && inputs+=("$conv_bin/$f"); done
  inputs+=($(grep -o -- '--case [^ ]*' "$conv_list" | cut -d' ' -f2 | sort -u))
  while read -r name _; do outputs+=("$dir/$name/levels.csv"); done < "$conv_list"
  for f in "${outputs[@]}"; do
    [ -f "$f" ] || return 1
    for i in "${inputs[@]}"; do [ "$f" -nt "$i" ] || return 1; done
  done
}
json_text() { sed 's/\\/\\\\/g; s/"/\\"/g' <<< "$1"; }
# main_job.json in DIR: what the report states about the tables (which study, how it was run, its outcome).
conv_record() {
  printf '{"study": "%s", "description": "%s"}\n' "$2" "$(json_text "$3")" > "$1/main_job.json"
}
run_full_convergence() {
  local t0 status=0 summary failed
  t0=$(date +%s)
  log "convergence studies: ctest -L convergence -j $jobs (about 40 s on two jobs)"
  rm -f "$full_conv/main_job.json"
  mkdir -p "$full_conv"
  ctest --test-dir "$build" -L convergence -j "$jobs" > "$full_conv/ctest.log" 2>&1 || status=$?
  summary=$(grep -m1 'tests passed' "$full_conv/ctest.log" || echo "ctest exit status $status")
  failed=$(sed -n '/The following tests FAILED/,$p' "$full_conv/ctest.log" | grep -E '^[[:space:]]+[0-9]+ - ' | sed 's/^[[:space:]]*[0-9]* - //' | paste -sd ';' - || true)
  [ $status = 0 ] || log "convergence: $summary (see $full_conv/ctest.log)"
  conv_record "$full_conv" full "The full convergence suite, \`ctest -L convergence -j $jobs\`, run by generate_report.sh at $(date -u +%Y-%m-%dT%H:%MZ) in $(( $(date +%s) - t0 )) s: $summary${failed:+ (failed: $failed)}."
}
run_reduced_convergence() {
  local t0 n checks levels cells status=0
  t0=$(date +%s)
  n=$(wc -l < "$conv_list")
  log "convergence studies, reduced: the $n studies of ctest -L convergence on their 3 coarsest levels"
  rm -rf "$reduced_conv"
  mkdir -p "$reduced_conv"
  # Longest first (the hydrostatic columns are listed last), one thread each, as the ctest fixtures run them.
  tac "$conv_list" > "$reduced_conv/studies.txt"
  seq 1 "$n" | OMP_NUM_THREADS=1 xargs -P "$jobs" -I{} bash -c 'read -r name args < <(sed -n "{}p" "$0/studies.txt")
    "$1/convergence_runs" $args --coarsest 3 --threads 1 --out "$0/$name" > "$0/$name.log" 2>&1 || echo "FAILED $name" >> "$0/failed.txt"' \
    "$reduced_conv" "$conv_bin" || true
  # L1 and L2 by the suite's own test, on these tables (it also writes tables.md there).
  WCBSMPM_CONVERGENCE_DIR="$reduced_conv" "$conv_bin/convergence_order_test" --gtest_filter='LiteratureClaims.*' \
    > "$reduced_conv/literature_claims.log" 2>&1 || status=$?
  [ $status = 0 ] || echo "FAILED LiteratureClaims (see literature_claims.log)" >> "$reduced_conv/failed.txt"
  checks=$(ctest --test-dir "$build" -N -L convergence 2>/dev/null | awk '/Total Tests:/ { print $3 - '"$n"' - 1 }')
  levels=$(grep -m1 -o -- '--levels [0-9,]*' "$conv_list" | cut -d' ' -f2 | cut -d, -f1-3 | sed 's/,/, /g')
  cells=$(grep -m1 -o -- '--cells [0-9.,]*' "$conv_list" | cut -d' ' -f2 | cut -d, -f1-3 | sed 's/,/, /g')
  conv_record "$reduced_conv" reduced "Reduced study (quick mode), run by generate_report.sh --quick at $(date -u +%Y-%m-%dT%H:%MZ) in $(( $(date +%s) - t0 )) s: the $n refinement studies of \`ctest -L convergence\` with their arguments, on their 3 coarsest levels only (\`convergence_runs --coarsest 3\`: the standing wave and the grid crossing at N = $levels, the hydrostatic column at Δ = $cells m; the finest level, about three quarters of the suite's run time, is left out). Each level's errors are those of the full study at that level; the orders are fitted over these three levels, not over the full study's three finest, so they are not the full study's orders. L1 and L2 are judged on them by the suite's LiteratureClaims test. The label's ${checks:-other} checks, whose bounds are set on the full study's finest levels, are not run here; the full report runs \`ctest -L convergence\`.$([ -f "$reduced_conv/failed.txt" ] && echo " Failed: $(paste -sd ';' "$reduced_conv/failed.txt").")"
}
if [ -n "$convergence_given" ]; then
  convergence=$convergence_given
  log "convergence tables: $convergence (given, used as is)"
elif ! tests_on || [ ! -f "$conv_list" ] || [ ! -x "$conv_bin/convergence_runs" ]; then
  convergence=$full_conv
  log "the build tree has no convergence suite (WCBSMPM_BUILD_TESTS=OFF or not built): the report says 'not yet measured'"
elif conv_fresh "$full_conv"; then
  convergence=$full_conv
  log "reuse  convergence studies (ctest -L convergence; every table newer than the suite's binaries)"
  [ -f "$full_conv/main_job.json" ] && [ "$full_conv/main_job.json" -nt "$full_conv/claims_literature.json" ] ||
    conv_record "$full_conv" full "The full convergence suite, written by \`ctest -L convergence\` before this job (claims_literature.json of $(date -u -r "$full_conv/claims_literature.json" +%Y-%m-%dT%H:%MZ)) and reused: every table is newer than the suite's binaries."
elif [ $quick = 0 ]; then
  convergence=$full_conv
  run_full_convergence
elif conv_fresh "$reduced_conv"; then
  convergence=$reduced_conv
  log "reuse  reduced convergence studies (every table newer than the suite's binaries)"
else
  convergence=$reduced_conv
  run_reduced_convergence
fi

log "cost benchmark (serial; run alone after the cases)"
mkdir -p "$out/bench"
bench_stamp=$(echo "$solver_hash $quick" | sha256sum | cut -c1-32)
if [ -f "$out/bench/stamp" ] && [ "$(cat "$out/bench/stamp")" = "$bench_stamp" ]; then
  log "reuse  bench"
else
  rm -f "$out/bench/bench.csv" "$out/bench/stamp"
  load_before=$(cut -d' ' -f1-3 /proc/loadavg)
  # Full: the first 0.1 s of flow (10 000 steps per configuration, 2D and 3D): 3 min serial on a slow machine
  # (the 3D Δ = 0.01 m rows are two thirds of it), half of --end 0.2 (355 s there, which put the job over 30 min).
  if [ $quick = 1 ]; then bench_args=(--end 0.02 --cells 0.04); else bench_args=(--end 0.1); fi
  # Exit status 2: bench.csv is written and some configuration's run failed; the report shows that row
  # as failed and the cost claims do not judge it, so the report goes on.
  bench_status=0
  "$bin" bench --out "$out/bench" --threads 1 "${bench_args[@]}" >/dev/null 2> "$out/bench/stderr.txt" || bench_status=$?
  if [ $bench_status = 2 ] && [ -f "$out/bench/bench.csv" ]; then
    log "bench: a configuration's run failed (the report shows it): $(grep -m1 '^error' "$out/bench/stderr.txt" || true)"
  elif [ $bench_status != 0 ]; then
    cat "$out/bench/stderr.txt" >&2
    echo "error: wcbsmpm bench exited with status $bench_status" >&2
    exit 1
  fi
  cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//' || echo unknown)
  echo "$(nproc) cores ($cpu); load average before ${load_before}, after $(cut -d' ' -f1-3 /proc/loadavg) (other processes on the machine slow the timings); wcbsmpm bench ${bench_args[*]}" \
    > "$out/bench/conditions.txt"
  echo "$bench_stamp" > "$out/bench/stamp"
fi
# The roofline (issue 19): the kernel benchmark alone on one thread, its JSON in bench/kernels.json. Full: every
# kernel at q = 1, 2, 3 in 2D and 3D and the two peaks, 0.1 s minimum each (17 s at load 6.9); quick: q = 2 and the
# peaks at 0.05 s (6 s). Reused while the benchmark binary and the mode are unchanged.
kernels_bin="$build/bench/kernels_benchmark"
if [ -x "$kernels_bin" ]; then
  kernels_stamp=$(echo "$(sha256sum < "$kernels_bin" | cut -c1-32) $quick" | sha256sum | cut -c1-32)
  if [ -f "$out/bench/kernels.json" ] && [ -f "$out/bench/kernels_stamp" ] && [ "$(cat "$out/bench/kernels_stamp")" = "$kernels_stamp" ]; then
    log "reuse  kernel benchmark"
  else
    log "kernel benchmark (roofline; one thread)"
    if [ $quick = 1 ]; then kernels_args=(--benchmark_filter='Peak|Stream|<[23], 2>' --benchmark_min_time=0.05); else kernels_args=(--benchmark_min_time=0.1); fi
    OMP_NUM_THREADS=1 "$kernels_bin" "${kernels_args[@]}" --benchmark_format=json --benchmark_out_format=json \
      --benchmark_out="$out/bench/kernels.json" > /dev/null 2> "$out/bench/kernels_stderr.txt"
    echo "$kernels_stamp" > "$out/bench/kernels_stamp"
  fi
else
  log "no $kernels_bin (WCBSMPM_BUILD_BENCHMARKS=OFF): the report's roofline says 'not measured'"
fi

# The peer solver (docs/run_format.md): PySPH's WCSPH, δ-SPH off and on, instantaneous release, in the run format
# (peers/pysph/run_peer.sh). Full: δ-SPH on at dx = 0.02, 0.014, 0.01 m (a grid study), δ-SPH off at 0.02 and
# 0.014 m: without density diffusion the scheme blows up at 0.01 m, and with it PySPH crashes at 0.005 m
# (peers/pysph/README.md); quick: 0.02 m only.
# A run is reused while its adapter scripts and spacing are unchanged. PySPH compiles each scheme's kernels into
# ~/.pysph on first use: the coarsest run of each variant goes first, alone, so that two runs never compile the same.
peer_dirs=()
if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import pysph' 2>/dev/null; then
  if [ $quick = 1 ]; then dx_nodelta="0.02" dx_delta="0.02"; else dx_nodelta="0.02 0.014" dx_delta="0.02 0.014 0.01"; fi
  peer_hash=$(cat peers/pysph/*.py peers/pysph/run_peer.sh | sha256sum | cut -c1-32)
  mkdir -p "$out/peers"
  peer_list="$out/peers/todo.txt"
  : > "$peer_list"
  for variant in nodelta delta; do
    series=pysph-wcsph; [ $variant = delta ] && series=pysph-wcsph-delta
    peer_dx=$dx_nodelta; [ $variant = delta ] && peer_dx=$dx_delta
    for dx in $peer_dx; do
      d="$out/peers/${series}_d$dx"
      peer_dirs+=("$d")
      if [ -f "$d/run.json" ] && [ "$(cat "$d.stamp" 2>/dev/null)" = "$peer_hash" ]; then
        log "reuse  peer ${series}_d$dx"
      else
        rm -rf "$d" "$d.stamp"
        echo "$dx $d $variant" >> "$peer_list"
      fi
    done
  done
  if [ -s "$peer_list" ]; then
    log "peer solver: PySPH, δ-SPH off at dx = $dx_nodelta m, on at $dx_delta m ($(wc -l < "$peer_list") runs)"
    peer_one() {  # DX DIR VARIANT
      if bash peers/pysph/run_peer.sh "$1" "$2" "$3" > "$2.log" 2>&1; then echo "$peer_hash" > "$2.stamp"
      else log "FAILED peer run $(basename "$2") (see $2.log)"; fi
    }
    # The coarsest run of each variant first, alone (the kernels' first compile), then the rest $jobs at a time.
    for variant in nodelta delta; do
      first=$(grep -m1 " $variant\$" "$peer_list" || true)
      [ -n "$first" ] || continue
      peer_one $first
      grep -vxF "$first" "$peer_list" > "$peer_list.rest" || true  # grep's status 1: no line left
      mv "$peer_list.rest" "$peer_list"
    done
    export -f peer_one log; export peer_hash
    [ -s "$peer_list" ] && xargs -P "$jobs" -L 1 bash -c 'peer_one "$@"' _ < "$peer_list"
  fi
  rm -f "$peer_list"
  completed=()
  for d in "${peer_dirs[@]}"; do [ -f "$d/run.json" ] && completed+=("$d"); done
  peer_dirs=("${completed[@]}")
else
  log "no PySPH (Debian python3-pysph) for /usr/bin/python3: the report has no peer solver"
fi

log "metrics and claims"
run_dirs=()  # the ledger's runs: every case to T* = 8 (the quick grid study's short runs stay out of it)
grid_dirs=()
for r in "${runs[@]}"; do
  d="$out/runs/${r%%|*}"
  [ -f "$d/manifest.json" ] && [ -f "$d/probes.csv" ] || continue
  if [[ " ${grid_runs[*]} " == *" ${r%%|*} "* ]]; then grid_dirs+=("$d"); fi
  [ $quick = 1 ] && [[ ${r%%|*} == *_end0.5s ]] || run_dirs+=("$d")
done
[ ${#run_dirs[@]} -gt 0 ] || { echo "error: no completed run to report on" >&2; exit 1; }
run_dirs+=("${peer_dirs[@]}")
rm -f "$out/validation/grid_study.json" "$out/validation/grid_study.md" "$out/validation/grid_study_runs.txt"
if [ $quick = 1 ]; then
  "$validate" "${run_dirs[@]}" --out "$out/validation" --reference reference_data --quiet
  # The grid study of the short runs on its own (their ledger in validation/grid_study_runs/ is not used).
  if [ ${#grid_dirs[@]} -gt 0 ]; then
    "$validate" "${grid_dirs[@]}" --out "$out/validation/grid_study_runs" --reference reference_data --quiet --grid-study
    mv "$out/validation/grid_study_runs/grid_study.json" "$out/validation/grid_study_runs/grid_study.md" "$out/validation/"
  fi
else
  # Only the paper's set-up at several Δ enters the grid study; the sensitivity runs are listed as skipped,
  # and those at q = 2, Δ = 0.02 m give its u_input (wcbsmpm-validate --grid-study).
  "$validate" "${run_dirs[@]}" --out "$out/validation" --reference reference_data --quiet --grid-study
fi
# The run folders of the study, for the report (its runs' end times; two runs may share a q and Δ in OUT/runs).
[ ${#grid_dirs[@]} -gt 0 ] && printf '%s\n' "${grid_dirs[@]}" > "$out/validation/grid_study_runs.txt"

log "figures"
mkdir -p "$out/figures"
: > "$out/figures/commands.txt"
# Fig. 6 is PNG only now (an SVG of every particle is tens of MB): no SVG of an earlier job stays behind.
rm -f "$out"/figures/fig6_snapshots_d*.svg
"$report" --out "$out" --figure-data --convergence "$convergence"
# fig STEM SCRIPT VARS: renders reports/figures/SCRIPT into figures/STEM.{png,svg}, recording the command.
fig() {
  local stem=$1 script=$2 vars="dir='reports/figures'; ref='reference_data/lobovsky2014_h300'; $3; out='$out/figures/$1'"
  printf '%s\tgnuplot -e "%s" reports/figures/%s\n' "$stem" "$vars" "$script" >> "$out/figures/commands.txt"
  gnuplot -e "$vars" "reports/figures/$script" || log "FAILED figure $stem"
}
# snapshot RUN T: the snapshot CSV of run folder RUN whose first line states t = T s.
snapshot() {
  local f
  for f in "$1"/snapshots/*.csv; do
    [ -f "$f" ] && head -n 1 "$f" | grep -q "t = $2 s" && { echo "$f"; return; }
  done
  echo "$1/snapshots/missing_t$2.csv"
}
# The grid study's finest Δ: its Figs. 4 and 5 get the ±U bars and bands (quick mode: 0.015 m, short runs only, no
# Fig. 4 or 5 at that Δ).
unc_cell=$(awk -F, 'NR == 2 { print $2; exit }' "$out/figures/data/front_uncertainty.csv")
gauge_unc_cell=$(awk -F, 'NR == 2 { print $2; exit }' "$out/figures/data/gauge_uncertainty.csv")
for cell in $cells; do
  r="$out/runs/dambreak_q1_d$cell $out/runs/dambreak_q2_d$cell $out/runs/dambreak_q3_d$cell"
  # The peer solver's runs at this Δ (folders <series>_d<Δ> of this script), dashed beside the orders.
  peer_vars="" peer_here="" peer_names=""
  for d in "${peer_dirs[@]}"; do
    name=$(basename "$d")
    [ "${name%_d"$cell"}" != "$name" ] || continue
    peer_here+="$d "; peer_names+="${name%_d"$cell"} "
  done
  [ -n "$peer_here" ] && peer_vars="; peers='${peer_here% }'; peer_names='${peer_names% }'"
  unc="" gauge_unc=""
  [ "$cell" = "$unc_cell" ] && unc="; unc='$out/figures/data/front_uncertainty.csv'"
  [ "$cell" = "$gauge_unc_cell" ] && gauge_unc="; unc='$out/figures/data/gauge_uncertainty.csv'"
  fig "fig4_front_d$cell" fig4_front.gp "runs='$r'; orders='1 2 3'$unc$peer_vars"
  fig "fig5_gauges_d$cell" fig5_gauges.gp \
    "runs='$r'; orders='1 2 3'; expband='$out/figures/data/gauge_experiment_band.csv'$gauge_unc$peer_vars"
  files=""
  for q in 1 2 3; do for t in 0.32 0.41 0.46; do files+="$(snapshot "$out/runs/dambreak_q${q}_d$cell" $t) "; done; done
  fig "fig6_snapshots_d$cell" fig6_snapshots.gp "files='$files'; orders='1 2 3'; times='0.32 0.41 0.46'; cell='$cell'"
done
[ -f "$out/bench/bench.csv" ] && fig fig7_cost fig7_cost.gp "bench='$out/bench/bench.csv'"
[ -f "$out/figures/data/roofline.csv" ] && fig fig_roofline fig_roofline.gp \
  "data='$out/figures/data/roofline.csv'; peaks='$out/figures/data/roofline_peaks.gp'"
if [ -f "$convergence/wave_q1_uniform_ppc2/displacement_T4.csv" ]; then
  fig fig_convergence fig_convergence.gp "conv='$convergence'"
else
  log "no convergence tables in $convergence: the report says 'not yet measured'"
fi
if [ "$(wc -l < "$out/figures/data/sensitivity.csv")" -gt 2 ]; then
  fig fig_sensitivity fig_sensitivity.gp "data='$out/figures/data/sensitivity.csv'"
fi
if [ "$(wc -l < "$out/figures/data/grid_study.csv")" -gt 1 ]; then
  fig fig_grid_convergence fig_grid_convergence.gp \
    "data='$out/figures/data/grid_study.csv'; ext='$out/figures/data/grid_study_extrapolated.csv'"
else
  log "no grid study in $out/validation/grid_study.json: no fig_grid_convergence"
fi
# Fig. 31 of Lobovský et al.: the S2 band and the simulated S2 per order at the cell wcbsmpm-report chose (Δ = 0.02 m
# when every order ran there, quick mode 0.04 m), from figures/data/pressure_s2_files.csv (order,cell_m,file).
pressure_list="$out/figures/data/pressure_s2_files.csv"
if [ -f "$pressure_list" ] && [ "$(wc -l < "$pressure_list")" -gt 1 ]; then
  pcell=$(awk -F, 'NR == 2 { print $2; exit }' "$pressure_list")
  pfiles=$(awk -F, -v o="$out" 'NR > 1 { printf "%s%s/%s", (NR > 2 ? " " : ""), o, $3 }' "$pressure_list")
  porders=$(awk -F, 'NR > 1 { printf "%s%s", (NR > 2 ? " " : ""), $1 }' "$pressure_list")
  peer_list="$out/figures/data/pressure_s2_peer_files.csv" ppeers=""
  if [ -f "$peer_list" ] && [ "$(wc -l < "$peer_list")" -gt 1 ]; then
    ppeers="; peer_files='$(awk -F, -v o="$out" 'NR > 1 { printf "%s%s/%s", (NR > 2 ? " " : ""), o, $3 }' "$peer_list")'"
    ppeers+="; peer_names='$(awk -F, 'NR > 1 { printf "%s%s", (NR > 2 ? " " : ""), $1 }' "$peer_list")'"
  fi
  fig "fig_pressure_s2_d$pcell" fig_pressure_s2.gp "files='$pfiles'; orders='$porders'; cell='$pcell'$ppeers"
else
  log "no impact pressure (validation/impact_pressure.json or the runs' pressure.csv): no fig_pressure_s2"
fi

log "report"
dpkg-query -W -f='${Package} ${Version}\n' libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev \
  libfccp-dev libgtest-dev libbenchmark-dev libcmark-gfm-dev gnuplot-nox g++ cmake ninja-build 2>/dev/null > "$out/dependency_versions.txt" || true
command="reports/generate_report.sh${args_given:+ $args_given}"
"$report" --out "$out" --mode "$([ $quick = 1 ] && echo quick || echo full)" --command "$command" \
  --convergence "$convergence" --elapsed "$(( $(date +%s) - start_epoch ))"
log "wrote $out/index.html, $out/report.md, $out/metrics.json in $(( $(date +%s) - start_epoch )) s"
