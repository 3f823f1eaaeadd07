#!/usr/bin/python3
"""Self-contained test of the PySPH peer's conversion (no PySPH, no pytest:
/usr/bin/python3 + numpy). Exit status 0 if every check passes, 1 otherwise.

It converts the committed PySPH output
reference_data/pysph_lobovsky2014_h300/pysph_out (dx = 0.02 m) twice, from
the in-run samples and from the saved frames, into temporary run folders,
and checks:

* probes.csv: '#' comment lines, then one header row with the expected
  columns, then numeric rows of the same width, no NaN/inf; T_star strictly
  increasing and equal to t sqrt(g/h0);
* L_star equals an independent computation (plain Python loops here, not the
  converter's numpy) of the front rule on every saved frame, both in the
  from-frames table and in the in-run table's row at the frame's time;
* every gauge value obeys the gauge band rule (|x - x_g| <= dx/2, spray gap
  2 dx), checked independently on every frame;
* the hand-checked numbers of reference_data/pysph_lobovsky2014_h300/README.md;
* run.json: every required key with the right type, "format":
  "dambreak-run/1" and the fixed values.

    /usr/bin/python3 peers/pysph/test_convert.py [PYSPH_OUT_DIR]
"""

import glob
import json
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import convert  # noqa: E402

REF = os.path.join(HERE, "..", "..", "reference_data", "pysph_lobovsky2014_h300", "pysph_out")
H0, G = 0.3, 9.81
GAUGES = {"H1": 0.300, "H2": 0.865, "H3": 1.114, "H4": 1.3625}
COLUMNS = ["T_star", "L_star", "t", "H_H1", "H_H2", "H_H3", "H_H4", "P_S1", "P_S2", "P_S3", "P_S4",
           "Hvol_H1", "Hvol_H2", "Hvol_H3", "Hvol_H4", "L_star_depth"]

# The hand-checked numbers of the committed output are read from the table of
# reference_data/pysph_lobovsky2014_h300/README.md (rows "| expected | key | value |").

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def read_probes(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines = lines[:-1]
    i = 0
    while i < len(lines) and lines[i].startswith("#"):
        i += 1
    check(i > 0, "%s: no '#' comment lines" % path)
    check(i < len(lines), "%s: no header" % path)
    header = lines[i].split(",")
    check(header == COLUMNS, "%s: header %s" % (path, header))
    rows = []
    for ln in lines[i + 1:]:
        check(not ln.startswith("#"), "%s: comment after the header" % path)
        vals = ln.split(",")
        check(len(vals) == len(header), "%s: row width %d" % (path, len(vals)))
        try:
            rows.append([float(v) for v in vals])
        except ValueError:
            check(False, "%s: non-numeric row %r" % (path, ln))
    a = np.array(rows, dtype=float)
    check(a.size > 0 and np.all(np.isfinite(a)), "%s: empty or non-finite values" % path)
    return {c: a[:, k] for k, c in enumerate(header)}


def front_independent(x, dx):
    xs = sorted(float(v) for v in x)
    for a, b in zip(xs, xs[1:]):
        if b - a > 2.0 * dx:
            return a
    return xs[-1]


def gauge_independent(x, y, xg, half, dx):
    ys = sorted((float(yy) for xx, yy in zip(x, y) if abs(float(xx) - xg) <= half), reverse=True)
    for k, v in enumerate(ys):
        below = ys[k + 1] if k + 1 < len(ys) else 0.0
        if v - below <= 2.0 * dx:
            return v
    return 0.0


def check_run_json(path, dx):
    with open(path) as f:
        run = json.load(f)
    types = {"format": str, "solver": dict, "case": str, "dimension": int, "resolution_m": (int, float),
             "series": str, "release": str, "front_rule": str, "particle_spacing_m": (int, float),
             "wall_standoff_m": (int, float), "wall_time_s": (int, float), "n_steps": int,
             "n_particles": int, "threads": int, "notes": str, "options": dict}
    for k, t in types.items():
        check(k in run, "run.json: missing %s" % k)
        if k in run:
            check(isinstance(run[k], t) and not isinstance(run[k], bool), "run.json: %s has type %s"
                  % (k, type(run[k]).__name__))
    check(run.get("format") == "dambreak-run/1", "run.json: format")
    check(run.get("case") == "lobovsky2014_h300", "run.json: case")
    check(run.get("dimension") == 2, "run.json: dimension")
    check(run.get("series") in ("pysph-wcsph", "pysph-wcsph-delta"), "run.json: series")
    check(run.get("release") == "instantaneous", "run.json: release")
    check(run.get("front_rule") == "centre", "run.json: front_rule")
    check(abs(run.get("resolution_m", -1) - dx) < 1e-12, "run.json: resolution_m")
    check(abs(run.get("particle_spacing_m", -1) - dx) < 1e-12, "run.json: particle_spacing_m")
    s = run.get("solver", {})
    check(s.get("name") == "PySPH" and s.get("version") == "1.0b1" and s.get("scheme") == "WCSPH",
          "run.json: solver %r" % s)
    check(0.0 < run.get("wall_standoff_m", -1) < 2 * dx, "run.json: wall_standoff_m out of (0, 2 dx)")
    check(run.get("n_steps", 0) > 0 and run.get("n_particles", 0) > 0, "run.json: counts")
    for k in ("alpha", "beta", "gamma", "c0", "hdx", "delta", "delta_sph", "tensile_correction",
              "hg_correction", "update_h", "kernel", "integrator", "dt_rule"):
        check(k in run.get("options", {}), "run.json: options lacks %s" % k)
    return run


def read_expected(readme):
    """The README's table lines '| expected | key | value |'."""
    out = {}
    with open(readme) as f:
        for ln in f:
            parts = [p.strip() for p in ln.strip().strip("|").split("|")]
            if len(parts) == 3 and parts[0] == "expected":
                out[parts[1]] = float(parts[2])
    return out


def synthetic_checks():
    """Hand-made particle sets with answers worked out by hand (dx = 0.02, gap 0.04)."""
    import dambreak_probes as pr
    dx = 0.02
    # front: a detached droplet 0.15 m ahead of the body is spray; 0.05 is the front
    check(pr.surge_front([0.05, 0.01, 0.03, 0.20], 2 * dx) == 0.05, "synthetic front with spray")
    check(pr.surge_front([0.01, 0.03, 0.05, 0.09], 2 * dx) == 0.09, "synthetic front, gap exactly 2 dx is no gap")
    # gauge at x = 0.3: a column 0.01..0.05 under a droplet at 0.2 reads 0.05; a lone particle at 0.15 reads 0
    x = [0.30, 0.30, 0.30, 0.31, 0.40]
    check(pr.water_level(x, [0.01, 0.05, 0.2, 0.03, 0.5], 0.3, dx, 2 * dx) == 0.05, "synthetic gauge with spray")
    check(pr.water_level([0.3], [0.15], 0.3, dx, 2 * dx) == 0.0, "synthetic gauge, lone droplet")
    check(pr.water_level([0.3], [0.03], 0.3, dx, 2 * dx) == 0.03, "synthetic gauge, one particle on the bed")
    # volume depth: 3 layers of a dx lattice read 3 dx; a hydrostatic-free Shepard average of a constant is it
    xs = np.repeat(np.arange(-5, 6) * dx + 0.3, 3)
    v = np.full(xs.size, dx * dx)
    check(abs(pr.volume_depth(xs, v, 0.3, dx) - 3 * dx) < 1e-12, "synthetic volume depth")
    p = pr.sensor_pressure([1.60, 1.59], [0.01, 0.02], [5.0, 5.0], [1.0, 1.0], 1.61, 0.015, 0.026)
    check(abs(p - 5.0) < 1e-12, "synthetic sensor, constant pressure")
    check(pr.sensor_pressure([1.0], [0.01], [5.0], [1.0], 1.61, 0.015, 0.026) == 0.0, "synthetic dry sensor")


def main():
    synthetic_checks()
    ref = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else REF)
    with open(os.path.join(ref, "pysph_run_meta.json")) as f:
        meta = json.load(f)
    dx = float(meta["dx"])
    readme = os.path.join(ref, "..", "README.md")
    expected = read_expected(readme) if os.path.exists(readme) else {}
    check(len(expected) > 0 or len(sys.argv) > 1, "README.md: no expected numbers")
    with tempfile.TemporaryDirectory() as tmp:
        run_s = os.path.join(tmp, "samples")
        run_f = os.path.join(tmp, "frames")
        convert.convert(ref, run_s)
        convert.convert(ref, run_f, from_frames=True)
        ps = read_probes(os.path.join(run_s, "probes.csv"))
        pf = read_probes(os.path.join(run_f, "probes.csv"))
        for name, p in (("samples", ps), ("frames", pf)):
            check(np.all(np.diff(p["T_star"]) > 0), "%s: T_star not strictly increasing" % name)
            check(np.allclose(p["T_star"], p["t"] * math.sqrt(G / H0), rtol=1e-9, atol=1e-9),
                  "%s: T_star != t sqrt(g/h0)" % name)
            check(np.all(p["L_star"] > 0) and np.all(p["L_star"] <= 1.61 / H0 + 1e-9), "%s: L_star range" % name)
        run = check_run_json(os.path.join(run_s, "run.json"), dx)
        band = run["options"].get("gauge_band_half_width")
        check(band in ("dx", "dx/2"), "run.json: options.gauge_band_half_width %r" % band)
        half = dx if band == "dx" else 0.5 * dx
        check_run_json(os.path.join(run_f, "run.json"), dx)

        frames = sorted(glob.glob(os.path.join(ref, "frames", "frame_*.npz")))
        check(len(frames) >= 2, "fewer than 2 saved frames")
        check(len(frames) == len(pf["t"]), "frames table has %d rows for %d frames" % (len(pf["t"]), len(frames)))
        for fpath in frames:
            d = np.load(fpath)
            t = float(d["t"])
            x, y = d["x"], d["y"]
            front = front_independent(x, dx)
            kf = int(np.argmin(np.abs(pf["t"] - t)))
            check(abs(pf["t"][kf] - t) < 1e-9, "frames table lacks t = %g" % t)
            check(abs(pf["L_star"][kf] * H0 - front) < 1e-9 * max(1.0, front),
                  "t = %g: L_star (frames) %.10g != independent %.10g" % (t, pf["L_star"][kf], front / H0))
            ks = int(np.argmin(np.abs(ps["t"] - t)))
            check(abs(ps["t"][ks] - t) < 1e-9, "sample table lacks the frame time t = %g" % t)
            check(abs(ps["L_star"][ks] * H0 - front) < 1e-9 * max(1.0, front),
                  "t = %g: L_star (in-run sample) %.10g != independent %.10g" % (t, ps["L_star"][ks], front / H0))
            for g, xg in GAUGES.items():
                h = gauge_independent(x, y, xg, half, dx)
                for name, p, k in (("frames", pf, kf), ("samples", ps, ks)):
                    check(abs(p["H_" + g][k] * H0 - h) < 1e-9, "t = %g %s: H_%s %.10g != band rule %.10g"
                          % (t, name, g, p["H_" + g][k] * H0, h))
                    # the value is the y of a particle in the band, or 0
                    band_y = y[np.abs(x - xg) <= half]
                    check(h == 0.0 or np.any(np.abs(band_y - h) < 1e-12), "t = %g: H_%s not a band particle" % (t, g))
            key = "front_x_t_%g" % t
            if key in expected:
                check(abs(front - expected[key]) < 5e-7, "t = %g: front %.7f != README %.7f" % (t, front, expected[key]))
            for g in GAUGES:
                key = "level_%s_t_%g" % (g, t)
                if key in expected:
                    k = int(np.argmin(np.abs(pf["t"] - t)))
                    check(abs(pf["H_" + g][k] * H0 - expected[key]) < 5e-7, "t = %g: H_%s %.7f != README %.7f"
                          % (t, g, pf["H_" + g][k] * H0, expected[key]))
        if "n_sample_rows" in expected:
            check(len(ps["t"]) == int(expected["n_sample_rows"]), "sample rows %d != README %d"
                  % (len(ps["t"]), int(expected["n_sample_rows"])))
        if "n_steps" in expected:
            check(run["n_steps"] == int(expected["n_steps"]), "n_steps %d != README" % run["n_steps"])
        if "n_particles" in expected:
            check(run["n_particles"] == int(expected["n_particles"]), "n_particles != README")
        # the initial state is dry at the sensors and downstream gauges
        check(ps["P_S2"][0] == 0.0 and ps["H_H4"][0] == 0.0, "t = 0: sensors/gauges not dry")
    if failures:
        print("test_convert.py: %d check(s) failed" % len(failures))
        return 1
    print("test_convert.py: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
