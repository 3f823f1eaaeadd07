"""Probe measurements of the Lobovsky et al. (2014) H = 300 mm dam break for
particle solvers (here: the PySPH peer), and the writer of the run format
``dambreak-run/1`` (probes.csv + run.json).

Pure numpy: this module never imports PySPH, so the conversion of saved
particle files works on machines without PySPH (CI).

Conventions (all SI, x from the left wall, y from the bed):

* tank [0, 1.61] x [0, 0.6] m, h0 = 0.3 m, g = 9.81 m/s^2;
* T* = t sqrt(g/h0), L* = x_front/h0, H* = h/h0;
* ``dx`` is the initial particle spacing of the fluid (m).

Every rule below restates the corresponding function of this project's own
solver (solver/include/wcbsmpm/probes.hpp) for a particle set, so that both
solvers are measured the same way.
"""

import json
import math

import numpy as np

G = 9.81
H0 = 0.3
RHO0 = 1000.0
TANK_X = 1.61
TANK_Y = 0.6

#: Water-level gauges of the experiment (x from the left wall, m).
GAUGES = (("H1", 0.300), ("H2", 0.865), ("H3", 1.114), ("H4", 1.3625))
#: Pressure sensors on the right wall x = 1.61 m (height above the bed, m).
SENSORS = (("S1", 0.003), ("S2", 0.015), ("S3", 0.030), ("S4", 0.080))

#: Raw sample columns written by the PySPH application (one row per sample).
RAW_COLUMNS = (
    ["t", "step", "n_fluid", "front_x"]
    + ["level_%s" % g for g, _ in GAUGES] + ["level_HW"]
    + ["nband_%s" % g for g, _ in GAUGES] + ["nband_HW"]
    + ["level1_%s" % g for g, _ in GAUGES]
    + ["vol_%s" % g for g, _ in GAUGES]
    + ["depth_front_x"]
    + ["p_%s" % s for s, _ in SENSORS]
    + ["gap_right", "gap_right_min", "gap_left"]
)


def t_star(t):
    """T* = t sqrt(g/h0)."""
    return np.asarray(t, dtype=float) * math.sqrt(G / H0)


def surge_front(x, gap):
    """Surge front L (m): the largest fluid particle centre x, spray excluded.

    Walking the particles by increasing x from the leftmost one, the front is
    the last x before the first gap wider than ``gap`` (m) between
    neighbouring x values (probes.hpp ``surge_front``; the peer uses
    gap = 2 dx). gap <= 0 gives max(x). Front rule "centre": the value is the
    leading particle's centre, no half spacing added. 0 for no particles.
    """
    x = np.sort(np.asarray(x, dtype=float))
    if x.size == 0:
        return 0.0
    if gap <= 0.0:
        return float(x[-1])
    jumps = np.nonzero(np.diff(x) > gap)[0]
    return float(x[jumps[0]]) if jumps.size else float(x[-1])


def band_count(x, x_gauge, half_width):
    """Number of particles with |x - x_gauge| <= half_width."""
    return int(np.count_nonzero(np.abs(np.asarray(x) - x_gauge) <= half_width))


def water_level(x, y, x_gauge, half_width, gap):
    """Water level h (m) at x_gauge: the largest particle centre y in the band
    |x - x_gauge| <= half_width, spray excluded (probes.hpp ``water_level``).

    Walking down the band from its top, a particle counts as water only if
    the next one below it (or the bed, y = 0) is within ``gap`` (m; the peer
    uses 2 dx). An empty band, or a band of spray only, reads 0. gap <= 0
    gives the plain top of the band.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ys = np.sort(y[np.abs(x - x_gauge) <= half_width])[::-1]
    if ys.size == 0:
        return 0.0
    if gap <= 0.0:
        return float(max(ys[0], 0.0))
    below = np.append(ys[1:], 0.0)
    ok = np.nonzero(ys - below <= gap)[0]
    return float(ys[ok[0]]) if ok.size else 0.0


def volume_depth(x, volume, x_station, half_width):
    """Volume depth h_V (m) at x_station: sum_p V_p hat(x_p - x_station),
    hat the tent of half-width ``half_width`` (the peer uses dx) and unit
    integral (probes.hpp ``volume_depth`` with cell = half_width, 2D).
    V_p = m_p/rho_p (m^2 per unit depth). A lattice of spacing dx reads
    n layers as n dx, i.e. the free surface, dx/2 above the top centre.
    """
    w = 1.0 - np.abs(np.asarray(x, dtype=float) - x_station) / half_width
    return float(np.sum(np.asarray(volume, dtype=float)[w > 0.0] * w[w > 0.0]) / half_width)


def depth_front(x, volume, half_width, min_depth=0.015, box_x=TANK_X):
    """Depth front (m): the largest x at which the volume depth (as in
    ``volume_depth``, hat half-width ``half_width``) reaches ``min_depth``,
    with h_V sampled at stations half_width/2 apart from x = 0 and the
    crossing interpolated linearly between the last station at or above
    min_depth and the next one (probes.hpp ``depth_front``). 0 if h_V stays
    below min_depth everywhere.
    """
    station = 0.5 * half_width
    n = int(math.ceil(box_x / station)) + 1
    xs = np.arange(n) * station
    x = np.asarray(x, dtype=float)
    v = np.asarray(volume, dtype=float)
    s = x / station
    k0 = np.floor(s).astype(int) - 1
    depth = np.zeros(n)
    for off in range(4):
        k = k0 + off
        w = 1.0 - 0.5 * np.abs(s - k)
        ok = (k >= 0) & (k < n) & (w > 0.0)
        np.add.at(depth, k[ok], v[ok] * w[ok] / half_width)
    idx = np.nonzero(depth >= min_depth)[0]
    if idx.size == 0:
        return 0.0
    k = idx[-1]
    if k + 1 == n:
        return box_x
    frac = (depth[k] - min_depth) / (depth[k] - depth[k + 1])
    return float(min(box_x, xs[k] + frac * station))


def kernel_2d(name, r, h):
    """Unnormalised 2D kernel value (the shape only: Shepard averages do not
    need the constant) of PySPH's ``WendlandQuintic`` or ``CubicSpline``,
    both of support 2h."""
    q = np.asarray(r, dtype=float) / h
    if name == "WendlandQuintic":
        t = np.clip(1.0 - 0.5 * q, 0.0, None)
        return t ** 4 * (2.0 * q + 1.0)
    if name == "CubicSpline":
        return np.where(q <= 1.0, 1.0 - 1.5 * q * q * (1.0 - 0.5 * q),
                        np.where(q <= 2.0, 0.25 * np.clip(2.0 - q, 0.0, None) ** 3, 0.0))
    raise ValueError("kernel %r not supported by the probes" % name)


def tait_pressure(rho, rho0, c0, gamma):
    """Gauge pressure (Pa) of the Tait equation of state as PySPH's TaitEOS
    with p0 = 0: p = B((rho/rho0)^gamma - 1), B = rho0 c0^2/gamma."""
    b = rho0 * c0 * c0 / gamma
    return b * ((np.asarray(rho, dtype=float) / rho0) ** gamma - 1.0)


def sensor_pressure(x, y, p, volume, xs, ys, h, kernel="WendlandQuintic"):
    """Pressure (Pa) at the sensor point (xs, ys): the Shepard-normalised
    kernel average of the fluid particles' pressure,
    sum_j p_j W_j V_j / sum_j W_j V_j over the fluid within the kernel's
    support 2h of the point (h the scheme's h = hdx dx, the named PySPH
    kernel). 0 when no fluid is within 2h (a dry sensor). The sensor's 4.2 mm
    face is smaller than the kernel and is not modelled further.
    """
    r = np.hypot(np.asarray(x, dtype=float) - xs, np.asarray(y, dtype=float) - ys)
    near = r < 2.0 * h
    if not np.any(near):
        return 0.0
    w = kernel_2d(kernel, r[near], h) * np.asarray(volume, dtype=float)[near]
    sw = np.sum(w)
    if sw <= 0.0:
        return 0.0
    return float(np.sum(w * np.asarray(p, dtype=float)[near]) / sw)


def wall_gap_right(x, y, dx, y_max=0.1, reach=0.1):
    """How far short of the right wall the centres of the water standing
    against it stop (m): the fluid with y < y_max and x > 1.61 - reach is
    cut into rows of height dx from the bed; in each non-empty row the gap
    is 1.61 - (the row's largest x); the value is the median over the rows
    (one particle squeezed closer than its neighbours does not decide it).
    NaN if no such particle."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    sel = (y < y_max) & (x > TANK_X - reach)
    if not np.any(sel):
        return float("nan")
    rows = np.floor(np.clip(y[sel], 0.0, None) / dx).astype(int)
    best = {}
    for r, xi in zip(rows, x[sel]):
        if xi > best.get(r, -np.inf):
            best[r] = xi
    return float(np.median([TANK_X - v for v in best.values()]))


def wall_gap_right_min(x, y, y_max=0.1, reach=0.1):
    """1.61 - (largest fluid x among the particles with y < y_max and
    x > 1.61 - reach): the closest approach of any fluid centre to the right
    wall (m). NaN if no such particle."""
    x = np.asarray(x, dtype=float)
    sel = (np.asarray(y) < y_max) & (x > TANK_X - reach)
    return float(TANK_X - x[sel].max()) if np.any(sel) else float("nan")


def wall_gap_left(x, y, y_max=0.1):
    """Smallest fluid x among the particles with y < y_max (m): the stand-off
    from the left wall. NaN if no such particle."""
    x = np.asarray(x, dtype=float)
    sel = np.asarray(y) < y_max
    return float(x[sel].min()) if np.any(sel) else float("nan")


def sample(t, step, x, y, rho, m, dx, h, c0, gamma, rho0=RHO0, kernel="WendlandQuintic"):
    """All probes of one fluid state, as a dict keyed by RAW_COLUMNS.

    x, y, rho, m: the fluid particles' arrays; dx the initial spacing; h the
    kernel's smoothing length for the pressure sensors; c0, gamma, rho0 the
    Tait parameters (the pressure is recomputed from rho, so a sample taken
    during the run and one recomputed from a saved frame agree). Gauge bands:
    level_* uses +-dx/2, level1_* uses +-dx; spray gap 2 dx; volume hat
    half-width dx; the depth front's threshold 0.015 m.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    vol = np.asarray(m, dtype=float) / np.asarray(rho, dtype=float)
    p = tait_pressure(rho, rho0, c0, gamma)
    gap = 2.0 * dx
    out = {"t": float(t), "step": int(step), "n_fluid": int(x.size),
           "front_x": surge_front(x, gap)}
    for g, xg in GAUGES:
        out["level_" + g] = water_level(x, y, xg, 0.5 * dx, gap)
        out["nband_" + g] = band_count(x, xg, 0.5 * dx)
        out["level1_" + g] = water_level(x, y, xg, dx, gap)
        out["vol_" + g] = volume_depth(x, vol, xg, dx)
    # HW: the two particle columns next to the right wall, [1.61 - 2 dx, 1.61].
    out["level_HW"] = water_level(x, y, TANK_X - dx, dx, gap)
    out["nband_HW"] = band_count(x, TANK_X - dx, dx)
    out["depth_front_x"] = depth_front(x, vol, dx)
    for s, ys in SENSORS:
        out["p_" + s] = sensor_pressure(x, y, p, vol, TANK_X, ys, h, kernel)
    out["gap_right"] = wall_gap_right(x, y, dx)
    out["gap_right_min"] = wall_gap_right_min(x, y)
    out["gap_left"] = wall_gap_left(x, y)
    return out


def format_raw_row(d):
    """One CSV line of RAW_COLUMNS (repr-exact floats)."""
    vals = []
    for c in RAW_COLUMNS:
        v = d[c]
        vals.append(str(int(v)) if c in ("step", "n_fluid") or c.startswith("nband_") else repr(float(v)))
    return ",".join(vals)


def read_raw(path):
    """Read a raw sample CSV (comment lines '#', one header) into a dict of
    numpy arrays."""
    with open(path) as f:
        lines = [ln for ln in f if ln.strip() and not ln.startswith("#")]
    header = lines[0].strip().split(",")
    data = np.array([[float(v) for v in ln.strip().split(",")] for ln in lines[1:]], dtype=float)
    data = data.reshape(-1, len(header))
    return {c: data[:, i] for i, c in enumerate(header)}


# --------------------------------------------------------------------------
# Summary numbers of a run (sanity checks, stand-off)
# --------------------------------------------------------------------------

def measured_standoff(raw, t_star_from=3.0):
    """The right-wall stand-off (m): median over the samples with
    T* >= t_star_from (water against the right wall after the first impact;
    the experiment's front arrives at T* ~ 2.5, the PySPH runs' by 2.9) of
    ``gap_right`` (the row-median gap of wall_gap_right). NaN if there is
    no such sample."""
    ts = t_star(raw["t"])
    g = raw["gap_right"][(ts >= t_star_from) & np.isfinite(raw["gap_right"])]
    return float(np.median(g)) if g.size else float("nan")


def summary(raw, dx, standoff):
    """Sanity numbers: first T* at which the front is within
    (standoff + dx/2) of the right wall; S2 peak (Pa) and its T*; the mean S2
    over T* in [3, 5]; the fraction of samples with an empty +-dx/2 band
    per gauge (after the water has arrived there)."""
    ts = t_star(raw["t"])
    out = {}
    reach = raw["front_x"] >= TANK_X - (standoff + 0.5 * dx)
    out["front_arrival_T_star"] = float(ts[np.argmax(reach)]) if np.any(reach) else None
    p2 = raw["p_S2"]
    k = int(np.argmax(p2))
    out["S2_peak_Pa"] = float(p2[k])
    out["S2_peak_T_star"] = float(ts[k])
    out["S2_peak_P_star"] = float(p2[k] / (RHO0 * G * H0))
    win = (ts >= 3.0) & (ts <= 5.0)
    out["S2_mean_T_star_3_5_Pa"] = float(np.mean(p2[win])) if np.any(win) else None
    empty = {}
    for g, xg in GAUGES:
        wet = raw["front_x"] >= xg
        n = int(np.count_nonzero(wet))
        empty[g] = float(np.count_nonzero(wet & (raw["nband_" + g] == 0)) / n) if n else None
    out["empty_band_fraction_dx_half"] = empty
    later = ts >= 3.0
    if np.any(later & np.isfinite(raw["gap_right"])):
        g = raw["gap_right"][later & np.isfinite(raw["gap_right"])]
        out["wall_gap_right_percentiles_T_star_ge_3_m"] = {
            "p5": float(np.percentile(g, 5)), "p25": float(np.percentile(g, 25)),
            "p50": float(np.percentile(g, 50)), "p75": float(np.percentile(g, 75)),
            "p95": float(np.percentile(g, 95))}
        by = {}
        for a, b in ((3, 4), (4, 5), (5, 6), (6, 7), (7, 8.1)):
            w = (ts >= a) & (ts < b) & np.isfinite(raw["gap_right"])
            if np.any(w):
                by["%g-%g" % (a, min(b, 8))] = float(np.median(raw["gap_right"][w]))
        out["wall_gap_right_median_by_T_star_m"] = by
        gm = raw["gap_right_min"][later & np.isfinite(raw["gap_right_min"])]
        out["wall_gap_right_closest_particle_median_m"] = float(np.median(gm))
    return out


# --------------------------------------------------------------------------
# The run format dambreak-run/1
# --------------------------------------------------------------------------

PROBE_COLUMNS = (["T_star", "L_star", "t"]
                 + ["H_%s" % g for g, _ in GAUGES]
                 + ["P_%s" % s for s, _ in SENSORS]
                 + ["Hvol_%s" % g for g, _ in GAUGES]
                 + ["L_star_depth"])


def probes_table(raw, gauge_band="full"):
    """The probes.csv columns (dict of arrays) from raw samples.

    gauge_band "half" takes the +-dx/2 gauge band (level_*), "full" the
    +-dx band (level1_*). Rows with a T* not strictly above the previous
    row's are dropped (none are expected). NaN never reaches the table
    (the gauge levels, pressures and fronts are finite by construction;
    a non-finite value raises)."""
    t = np.asarray(raw["t"], dtype=float)
    keep = np.ones(t.size, dtype=bool)
    last = -np.inf
    for i, ti in enumerate(t):
        if ti > last:
            last = ti
        else:
            keep[i] = False
    pre = "level_" if gauge_band == "half" else "level1_"
    cols = {"T_star": t_star(t[keep]), "L_star": raw["front_x"][keep] / H0, "t": t[keep]}
    for g, _ in GAUGES:
        cols["H_" + g] = raw[pre + g][keep] / H0
    for s, _ in SENSORS:
        cols["P_" + s] = raw["p_" + s][keep]
    for g, _ in GAUGES:
        cols["Hvol_" + g] = raw["vol_" + g][keep] / H0
    cols["L_star_depth"] = raw["depth_front_x"][keep] / H0
    for c, v in cols.items():
        if not np.all(np.isfinite(v)):
            raise ValueError("non-finite value in column %s" % c)
    return cols


def write_probes_csv(path, cols, dx, gauge_band="full", comments=()):
    """Write probes.csv: '#' comment lines (units and rules), one header row
    (PROBE_COLUMNS), numeric rows, every value printed with %.10g (enough
    digits for T* to stay strictly increasing at 2 ms sampling)."""
    hw = "dx/2" if gauge_band == "half" else "dx"
    lines = [
        "# PySPH peer run of the Lobovsky et al. (2014) H = 300 mm dam break (2D), run format dambreak-run/1",
        "# units: T_star = t sqrt(g/h0) [-], h0 = 0.3 m, g = 9.81 m/s^2; t [s]; L_star = x_front/h0 [-];"
        " H_<g>, Hvol_<g> = depth/h0 [-]; P_<s> = gauge pressure [Pa]; L_star_depth [-]",
        "# particle spacing dx = %.6g m" % dx,
        "# L_star: largest fluid particle centre x (front rule 'centre', nothing added), spray excluded:"
        " walking by increasing x, stop at the first gap > 2 dx",
        "# H_<g>: largest fluid particle centre y within |x - x_g| <= %s, spray excluded: walking down,"
        " a particle counts if the next below (or the bed) is within 2 dx; 0 if none" % hw,
        "# gauges x: H1 0.300, H2 0.865, H3 1.114, H4 1.3625 m",
        "# P_<s>: Shepard-normalised kernel average (the scheme's kernel, support 2h, h = hdx dx) of the fluid"
        " pressure (Tait EOS of rho, p0 = 0) about (1.61 m, y_s); S1..S4 y = 0.003, 0.015, 0.030, 0.080 m; 0 if dry",
        "# Hvol_<g>: sum_p (m_p/rho_p) hat(x_p - x_g), tent of half-width dx, unit integral, / h0",
        "# L_star_depth: largest x where the volume depth reaches 0.015 m (stations dx/2 apart, linear"
        " interpolation) / h0",
    ] + ["# " + c for c in comments]
    names = list(PROBE_COLUMNS)
    data = np.column_stack([cols[c] for c in names])
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
        f.write(",".join(names) + "\n")
        for row in data:
            f.write(",".join("%.10g" % v for v in row) + "\n")


#: Keys that run.json must have, with their JSON types.
RUN_JSON_REQUIRED = {
    "format": str, "solver": dict, "case": str, "dimension": int, "resolution_m": float,
    "series": str, "release": str, "front_rule": str, "particle_spacing_m": float,
    "wall_standoff_m": float, "wall_time_s": float, "n_steps": int, "n_particles": int,
    "threads": int, "notes": str, "options": dict,
}


def write_run_json(path, run):
    """Write run.json after checking the required keys and types (and
    finite numbers)."""
    for k, typ in RUN_JSON_REQUIRED.items():
        if k not in run:
            raise ValueError("run.json: missing key %s" % k)
        v = run[k]
        if typ is float:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError("run.json: %s must be a finite number, got %r" % (k, v))
        elif typ is int:
            if isinstance(v, bool) or not isinstance(v, int):
                raise ValueError("run.json: %s must be an integer, got %r" % (k, v))
        elif not isinstance(v, typ):
            raise ValueError("run.json: %s must be %s, got %r" % (k, typ.__name__, v))
    if run["format"] != "dambreak-run/1":
        raise ValueError("run.json: wrong format")
    with open(path, "w") as f:
        json.dump(run, f, indent=2, sort_keys=False, allow_nan=False)
        f.write("\n")
