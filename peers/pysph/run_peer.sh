#!/bin/sh
# Run one PySPH dam-break run (Lobovsky 2014, H = 300 mm, 2D) and convert it to the run format dambreak-run/1.
#
#   peers/pysph/run_peer.sh DX OUT_DIR [delta|nodelta] [extra options of dambreak_lobovsky_h300.py ...]
#
# DX: particle spacing (m). OUT_DIR: the run-format folder to create (probes.csv, run.json); it must not exist.
# delta|nodelta: delta-SPH on or off (default nodelta). Environment:
#   PYSPH_TF         end time in s (default 1.4)
#   PYSPH_THREADS    OpenMP threads; unset or 1: serial (PySPH without OpenMP); > 1: --use-openmp
#   PYSPH_RAW_DIR    if set, PySPH's own output directory (probes_raw.csv, frames, hdf5, log) is kept there
#                    (must not exist); otherwise it is deleted
#   PYSPH_PYTHON     interpreter (default /usr/bin/python3, Debian's, which has PySPH)
#   PYSPH_TIMEOUT    wall-time limit of the PySPH run in s (default 3600; the run is killed and fails beyond it)
# Exit status 0 on success; non-zero on any failure, with PySPH's stderr kept in the work folder, whose path is
# printed. Nothing half-written: everything is written to a temporary folder next to OUT_DIR and moved into
# place at the end.
set -eu

usage() { echo "usage: $0 DX OUT_DIR [delta|nodelta] [app options...]" >&2; exit 2; }
[ $# -ge 2 ] || usage
DX=$1; OUT=$2; shift 2
VARIANT=nodelta
if [ $# -ge 1 ]; then
  case $1 in delta|nodelta) VARIANT=$1; shift ;; esac
fi
case $VARIANT in delta) DFLAG=--delta-sph ;; nodelta) DFLAG=--no-delta-sph ;; esac
PY=${PYSPH_PYTHON:-/usr/bin/python3}
TF=${PYSPH_TF:-1.4}
THREADS=${PYSPH_THREADS:-1}
TIMEOUT=${PYSPH_TIMEOUT:-3600}
HERE=$(cd "$(dirname "$0")" && pwd)

[ -e "$OUT" ] && { echo "run_peer.sh: $OUT exists" >&2; exit 2; }
if [ -n "${PYSPH_RAW_DIR:-}" ] && [ -e "$PYSPH_RAW_DIR" ]; then
  echo "run_peer.sh: $PYSPH_RAW_DIR exists" >&2; exit 2
fi
PARENT=$(dirname "$OUT")
mkdir -p "$PARENT"
WORK=$(mktemp -d "$PARENT/.pysph_run.XXXXXX")
RAW=$WORK/pysph_out

OMPFLAG=
if [ "$THREADS" -gt 1 ]; then OMPFLAG=--use-openmp; fi
export OMP_NUM_THREADS=$THREADS

CMD="$PY $HERE/dambreak_lobovsky_h300.py --dx $DX $DFLAG --tf $TF -d $RAW -q $OMPFLAG $*"
START=$(date +%s.%N)
# shellcheck disable=SC2086
if ! timeout "$TIMEOUT" $PY "$HERE/dambreak_lobovsky_h300.py" --dx "$DX" $DFLAG --tf "$TF" -d "$RAW" -q $OMPFLAG "$@" \
      >"$WORK/stdout.txt" 2>"$WORK/stderr.txt"; then
  echo "run_peer.sh: PySPH run failed; see $WORK/stderr.txt" >&2
  tail -n 20 "$WORK/stderr.txt" >&2 || true
  exit 1
fi
END=$(date +%s.%N)
[ -f "$RAW/pysph_run_meta.json" ] || { echo "run_peer.sh: no pysph_run_meta.json in $RAW" >&2; exit 1; }

"$PY" - "$RAW/run_peer.json" "$START" "$END" "$THREADS" "$CMD" <<'EOF'
import json, socket, sys, time
path, start, end, threads, cmd = sys.argv[1:6]
json.dump({"wall_time_total_s": float(end) - float(start), "threads": int(threads), "command": cmd,
           "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "host": socket.gethostname()},
          open(path, "w"), indent=2)
EOF

# PySPH logs a DEBUG line per step; keep the rest.
grep -v '^DEBUG|' "$RAW/dambreak_lobovsky_h300.log" >"$RAW/dambreak_lobovsky_h300.log.tmp" || true
mv "$RAW/dambreak_lobovsky_h300.log.tmp" "$RAW/dambreak_lobovsky_h300.log"

if ! "$PY" "$HERE/convert.py" "$RAW" "$WORK/run" >"$WORK/convert.txt" 2>>"$WORK/stderr.txt"; then
  echo "run_peer.sh: conversion failed; see $WORK/stderr.txt" >&2
  tail -n 20 "$WORK/stderr.txt" >&2 || true
  exit 1
fi
mv "$WORK/run" "$OUT"
if [ -n "${PYSPH_RAW_DIR:-}" ]; then
  mkdir -p "$(dirname "$PYSPH_RAW_DIR")"
  mv "$RAW" "$PYSPH_RAW_DIR"
fi
cat "$WORK/convert.txt"
rm -rf "$WORK"
echo "run_peer.sh: wrote $OUT"
