#!/usr/bin/python3
"""Print the cost and sanity table of PySPH run-format folders (numpy-free).

    /usr/bin/python3 peers/pysph/cost_table.py RUN_DIR...

Columns: series, dx (m), fluid / solid particles, threads, n_steps, solve
wall time (s; PySPH's solve loop), total process time (s, if run by
run_peer.sh), setup (s; includes the one-time kernel compile when
~/.pysph has no cached build), ms per step, us per fluid-particle-step,
stand-off (m), front arrival T*, S2 peak (Pa) and its T*, mean S2 over
T* 3-5 (Pa).
"""

import json
import os
import sys


def row(d):
    with open(os.path.join(d, "run.json")) as f:
        r = json.load(f)
    s = r["sanity"]
    fa = s["front_arrival_T_star"]
    return ("| %s | %g | %d / %d | %d | %d | %.1f | %s | %.1f | %.2f | %.2f | %.4f | %s | %.0f @ %.3f | %s |" % (
        r["series"], r["resolution_m"], r["n_particles"], r["n_boundary_particles"], r["threads"],
        r["n_steps"], r["wall_time_s"],
        "%.1f" % r["wall_time_total_s"] if "wall_time_total_s" in r else "-",
        r["setup_time_s"], r["ms_per_step"], r["us_per_particle_step"], r["wall_standoff_m"],
        "%.3f" % fa if fa is not None else "-", s["S2_peak_Pa"], s["S2_peak_T_star"],
        "%.0f" % s["S2_mean_T_star_3_5_Pa"] if s["S2_mean_T_star_3_5_Pa"] is not None else "-"))


def main(argv):
    print("| series | dx (m) | fluid / solid | threads | n_steps | solve (s) | total (s) | setup (s) | ms/step "
          "| us per fluid particle-step | stand-off (m) | front arrival T* | S2 peak Pa @ T* | S2 mean T* 3-5 (Pa) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for d in argv:
        print(row(d))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
