#!/usr/bin/python3
"""Convert a finished PySPH dam-break output directory into a run-format
folder (dambreak-run/1: probes.csv + run.json).

Needs numpy only (no PySPH), so it runs on CI machines.

Two sources of probe rows:

* default: the probe samples taken during the run (``probes_raw.csv``,
  every 2 ms of simulated time);
* ``--from-frames``: the probes recomputed from the saved particle frames
  (the app's compact ``frames/frame_<step>.npz``; PySPH's own ``.npz``
  files are read too, with numpy's allow_pickle; PySPH's ``.hdf5`` only if
  h5py is installed), one row per frame.

The run's settings come from ``pysph_run_meta.json`` (written by
dambreak_lobovsky_h300.py) and, if present, ``run_peer.json`` (written by
run_peer.sh: total wall time, threads, host).

    /usr/bin/python3 convert.py PYSPH_OUT_DIR RUN_DIR [--from-frames] [--gauge-band full|half]

The gauge band is +-dx by default (full), +-dx/2 with --gauge-band half.
"""

import argparse
import glob
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import dambreak_probes as probes  # noqa: E402


def load_frame(path):
    """One saved frame as a dict: t, step, and the fluid's x, y, rho, m
    (plus dx, h_kernel, c0, gamma, rho0, kernel when the app's compact
    format carries them). Reads the app's compact .npz, PySPH's own .npz
    (version 2, pickled dicts of plain numpy arrays: allow_pickle) and
    PySPH's .hdf5 (needs h5py)."""
    if path.endswith(".hdf5"):
        import h5py  # optional
        with h5py.File(path, "r") as f:
            fa = f["particles"]["fluid"]["arrays"]
            d = {k: np.array(fa[k]) for k in ("x", "y", "rho", "m")}
            sd = f["solver_data"].attrs
            d["t"] = float(sd["t"])
            d["step"] = int(sd["count"])
        return d
    data = np.load(path, allow_pickle=True)
    if "x" in data.files:   # the app's compact frame
        d = {k: data[k] for k in data.files}
        for k in ("t", "dx", "h_kernel", "c0", "gamma", "rho0"):
            d[k] = float(d[k])
        d["step"] = int(d["step"])
        d["kernel"] = str(d["kernel"])
        return d
    # PySPH's own npz (version 2)
    particles = data["particles"].reshape(1)[0]
    solver_data = data["solver_data"].reshape(1)[0]
    fa = particles["fluid"]["arrays"]
    d = {k: np.asarray(fa[k]) for k in ("x", "y", "rho", "m")}
    d["t"] = float(solver_data["t"])
    d["step"] = int(solver_data["count"])
    return d


def frame_files(out_dir):
    """The saved frames of a run, by step: compact frames if any, else
    PySPH's own .npz, else PySPH's .hdf5."""
    for pattern in ("frames/frame_*.npz", "*_[0-9]*.npz", "*_[0-9]*.hdf5"):
        files = glob.glob(os.path.join(out_dir, pattern))
        if files:
            return sorted(files, key=lambda p: int(os.path.splitext(p)[0].rsplit("_", 1)[1]))
    return []


def samples_from_frames(out_dir, meta):
    """Recompute the raw probe samples (dambreak_probes.sample) from the
    saved frames; returns the dict of column arrays (as read_raw)."""
    rows = []
    for path in frame_files(out_dir):
        fr = load_frame(path)
        dx = fr.get("dx", meta["dx"])
        h = fr.get("h_kernel", meta["h"])
        c0 = fr.get("c0", meta["scheme"]["c0"])
        gamma = fr.get("gamma", meta["scheme"]["gamma"])
        rho0 = fr.get("rho0", meta["scheme"]["rho0"])
        kernel = fr.get("kernel", meta["kernel"])
        rows.append(probes.sample(fr["t"], fr["step"], fr["x"], fr["y"], fr["rho"], fr["m"],
                                  dx, h, c0, gamma, rho0, kernel))
    if not rows:
        raise SystemExit("convert.py: no saved frames in %s" % out_dir)
    rows.sort(key=lambda r: r["t"])
    return {c: np.array([r[c] for r in rows], dtype=float) for c in probes.RAW_COLUMNS}


def build_run_json(meta, raw, peer, gauge_band, source):
    dx = float(meta["dx"])
    sch = meta["scheme"]
    delta_on = bool(sch["delta_sph"])
    standoff = probes.measured_standoff(raw)
    standoff_note = ("median over the samples with T* >= 3 of the right-wall gap: the fluid with y < 0.1 m "
                     "and x > 1.51 m cut into rows of height dx, per row 1.61 m minus its largest centre x, "
                     "median over the rows")
    if not math.isfinite(standoff):
        # A run too short to reach the right wall: the stand-off of the initial column at the left wall.
        g = raw["gap_left"][np.isfinite(raw["gap_left"])]
        standoff = float(g[0]) if g.size else 0.5 * dx
        standoff_note = ("the run does not reach T* = 4 at the right wall: the left-wall value of the first "
                         "sample (smallest fluid centre x with y < 0.1 m) instead")
    sanity = probes.summary(raw, dx, standoff)
    threads = int(peer.get("threads", meta.get("threads", 1)))
    options = dict(sch)
    options.update({
        "kernel": meta["kernel"], "integrator": meta["integrator"], "dt_rule": meta["dt_rule"],
        "cfl": meta["cfl"], "adaptive_timestep": meta["adaptive_timestep"], "n_damp": meta["n_damp"],
        "dt0_s": meta["dt0"], "dt_min_s": meta["dt_min"], "dt_max_s": meta["dt_max"],
        "h_m": meta["h"], "h_over_dx": meta["hdx"], "wall_layers": meta["wall_layers"],
        "initial_density": meta["initial_density"], "openmp": meta["openmp"],
        "sample_dt_s": meta["sample_dt"], "frame_dt_s": meta["frame_dt"],
        "gauge_band_half_width": "dx/2" if gauge_band == "half" else "dx",
        "spray_gap": "2 dx", "volume_depth_hat_half_width": "dx", "depth_front_min_depth_m": 0.015,
        "gauge_band_reason": ("+-dx/2 is a knife edge on the initial lattice: for every dx dividing 0.3 m, H1 "
                              "(x = 0.300) lies exactly between two particle columns, each dx/2 away, so "
                              "rounding decides which particles count; +-dx always holds two columns and "
                              "matches this project's solver, whose band of +-half a cell is +- one particle "
                              "spacing at 2 particles per cell") if gauge_band == "full" else "as requested",
        "pressure_probe": "Shepard kernel average of the Tait pressure of rho within 2h of the sensor point",
        "end_time_s": meta["tf"],
    })
    wall = float(meta["solve_time_s"])
    notes = (
        "PySPH %s WCSPHScheme (%s), %s kernel, %s, 2D, instantaneous release (no gate), closed tank with %d "
        "layers of solid particles outside each wall (hg_correction on the solid EOS). Fluid on the dx lattice's "
        "cell centres, hydrostatic initial density. L_star: centre of the leading particle (gap rule 2 dx). "
        "wall_standoff_m: %s. wall_time_s is PySPH's solve loop only (setup incl. kernel compile: %.1f s; "
        "process total in wall_time_total_s if run by run_peer.sh). Probe rows from %s."
        % (meta["pysph_version"], "delta-SPH on, delta = %g" % sch["delta"] if delta_on else "delta-SPH off",
           meta["kernel"], meta["integrator"], meta["wall_layers"], standoff_note, meta["setup_time_s"],
           source))
    run = {
        "format": "dambreak-run/1",
        "solver": {
            "name": "PySPH", "version": meta["pysph_version"], "scheme": "WCSPH",
            "scheme_class": sch.get("class", "pysph.sph.scheme.WCSPHScheme"),
            "delta_sph": delta_on, "kernel": meta["kernel"], "integrator": meta["integrator"],
            "debian_package": meta.get("debian_package", "unknown"),
            "numpy": meta["numpy_version"], "python": meta["python"],
        },
        "case": "lobovsky2014_h300",
        "dimension": 2,
        "resolution_m": dx,
        "series": "pysph-wcsph-delta" if delta_on else "pysph-wcsph",
        "release": "instantaneous",
        "front_rule": "centre",
        "particle_spacing_m": dx,
        "wall_standoff_m": standoff,
        "wall_time_s": wall,
        "n_steps": int(meta["n_steps"]),
        "n_particles": int(meta["n_fluid"]),
        "threads": threads,
        "notes": notes,
        "options": options,
        "n_boundary_particles": int(meta["n_boundary"]),
        "setup_time_s": float(meta["setup_time_s"]),
        "ms_per_step": 1e3 * wall / max(1, int(meta["n_steps"])),
        "us_per_particle_step": 1e6 * wall / max(1, int(meta["n_steps"]) * int(meta["n_fluid"])),
        "us_per_particle_step_all": 1e6 * wall / max(1, int(meta["n_steps"])
                                                     * (int(meta["n_fluid"]) + int(meta["n_boundary"]))),
        "t_end_s": float(meta["t_end"]),
        "sanity": sanity,
        "probe_source": source,
    }
    if "wall_time_total_s" in peer:
        run["wall_time_total_s"] = float(peer["wall_time_total_s"])
    for k in ("command", "date", "host"):
        if k in peer:
            run[k] = peer[k]
    return run


def convert(out_dir, run_dir, from_frames=False, gauge_band="full"):
    with open(os.path.join(out_dir, "pysph_run_meta.json")) as f:
        meta = json.load(f)
    peer = {}
    pj = os.path.join(out_dir, "run_peer.json")
    if os.path.exists(pj):
        with open(pj) as f:
            peer = json.load(f)
    if from_frames:
        raw = samples_from_frames(out_dir, meta)
        source = "the saved particle frames (convert.py --from-frames)"
    else:
        raw = probes.read_raw(os.path.join(out_dir, "probes_raw.csv"))
        source = "the in-run samples every %g s (probes_raw.csv)" % meta["sample_dt"]
    cols = probes.probes_table(raw, gauge_band)
    run = build_run_json(meta, raw, peer, gauge_band, source)
    os.makedirs(run_dir, exist_ok=True)
    probes.write_probes_csv(os.path.join(run_dir, "probes.csv"), cols, float(meta["dx"]), gauge_band,
                            comments=["series %s, probe rows from %s" % (run["series"], source)])
    probes.write_run_json(os.path.join(run_dir, "run.json"), run)
    return run


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("pysph_out", help="PySPH output directory of dambreak_lobovsky_h300.py")
    ap.add_argument("run_dir", help="run-format folder to write (probes.csv, run.json)")
    ap.add_argument("--from-frames", action="store_true", help="recompute the probes from the saved frames")
    ap.add_argument("--gauge-band", choices=("half", "full"), default="full",
                    help="gauge band half-width: full = dx (default), half = dx/2 (see README.md: at every dx "
                         "dividing 0.3 m the gauge H1 lies exactly between two lattice columns, each dx/2 off)")
    a = ap.parse_args(argv)
    try:
        run = convert(a.pysph_out, a.run_dir, a.from_frames, a.gauge_band)
    except (OSError, ValueError, KeyError) as e:
        print("convert.py: %s" % e, file=sys.stderr)
        return 1
    print(json.dumps(run["sanity"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
