"""PySPH Application: 2D dam break of Lobovsky et al. (2014), H = 300 mm.

Tank 1.61 m x 0.6 m, closed (floor, left and right walls, ceiling); water
column 0.6 m x 0.3 m against the left wall, dry bed, g = 9.81 m/s^2,
rho0 = 1000 kg/m^3, instantaneous release (no gate), to t = 1.4 s by default.
Scheme: pysph.sph.scheme.WCSPHScheme (weakly compressible SPH, Tait EOS),
with or without its delta-SPH terms (--delta-sph / --no-delta-sph).

Geometry: the wall faces are the tank's lines x = 0, x = 1.61, y = 0,
y = 0.6. Fluid particles sit on the cell centres of a dx lattice,
x = (i + 1/2) dx, y = (j + 1/2) dx (so the column is exactly
[0, 0.6] x [0, 0.3] and its first centres are dx/2 off the walls); the solid
(boundary) particles are N layers (--wall-layers, default 3) outside the
faces at (k + 1/2) dx. Along the floor/ceiling (resp. the side walls) the
boundary spacing is 1.61/round(1.61/dx) (resp. 0.6/round(0.6/dx)), which
equals dx whenever dx divides the length. Fluid density is initialised
hydrostatically (Tait), m = rho sx sy (sx, sy the lattice spacings,
0.6/round(0.6/dx) and 0.3/round(0.3/dx), = dx when dx divides both); the
solid particles start at rho0 with m = rho0 dx^2.

During the run the probes of dambreak_probes.py are sampled every
--sample-dt (2 ms) of simulated time in a post-step callback (the first
step ending at or after each sample time; the state after the step, at
t + dt), and written to <output_dir>/probes_raw.csv. PySPH's own particle
output is kept sparse: frames at every --frame-dt (0.1 s; PySPH lands its
step on these times) plus the initial and final states. At the same
instants the app writes compact numpy frames <output_dir>/frames/
frame_<step>.npz (fluid only), readable without PySPH or h5py (PySPH
itself writes .hdf5 here, as h5py is installed). At the end
<output_dir>/pysph_run_meta.json records every option, the scheme's
settings, the dt rule, the step count and the timings.

Run with Debian's /usr/bin/python3 (PySPH 1.0b1):

    /usr/bin/python3 dambreak_lobovsky_h300.py --dx 0.02 --no-delta-sph -d OUT --tf 1.4
"""

import json
import math
import os
import platform
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import dambreak_probes as probes  # noqa: E402

import pysph  # noqa: E402
from pysph.base.kernels import WendlandQuintic  # noqa: E402
from pysph.base.utils import get_particle_array  # noqa: E402
from pysph.solver.application import Application  # noqa: E402
from pysph.sph.scheme import WCSPHScheme  # noqa: E402
from pysph.sph.integrator import PECIntegrator  # noqa: E402

G = probes.G
RHO0 = probes.RHO0
H0 = probes.H0
TANK_X = probes.TANK_X
TANK_Y = probes.TANK_Y
COL_X = 0.6
VREF = math.sqrt(2.0 * G * H0)   # 2.426 m/s, the Ritter front-speed scale
GAMMA = 7.0
# Artificial sound speed. PySPH's dam_break_2d uses 10 sqrt(2 g h0) (24.26 m/s here); with it both variants
# blow up at dx = 0.01 m (and 0.005 m) after the impact on the right wall. 40 m/s (16.5 sqrt(2 g h0)) keeps
# the delta-SPH variant stable at dx = 0.01 m; see README.md.
C0_DEFAULT = 40.0


def _centres(length, dx):
    """Cell centres of round(length/dx) equal cells on [0, length]."""
    n = max(1, int(round(length / dx)))
    s = length / n
    return (np.arange(n) + 0.5) * s


class DamBreakLobovsky(Application):

    def initialize(self):
        self._t_next = 0.0
        self._raw = None
        self._dt_min = math.inf
        self._dt_max = 0.0
        self._n_samples = 0
        self._n_frames = 0

    def add_user_options(self, group):
        group.add_argument("--dx", action="store", type=float, dest="dx", default=0.02,
                           help="Particle spacing dx (m), default 0.02.")
        group.add_argument("--hdx", action="store", type=float, dest="hdx", default=1.3,
                           help="h/dx ratio (default 1.3, as PySPH's dam_break_2d).")
        group.add_argument("--c0", action="store", type=float, dest="c0", default=C0_DEFAULT,
                           help="Artificial sound speed (m/s); default %g (PySPH's dam_break_2d rule, "
                                "10 sqrt(2 g h0) = 24.26, blows up at dx <= 0.01)." % C0_DEFAULT)
        group.add_argument("--wall-layers", action="store", type=int, dest="wall_layers", default=3,
                           help="Layers of solid particles outside each wall (default 3).")
        group.add_argument("--sample-dt", action="store", type=float, dest="sample_dt", default=0.002,
                           help="Probe sampling interval of simulated time (s), default 0.002.")
        group.add_argument("--frame-dt", action="store", type=float, dest="frame_dt", default=0.1,
                           help="Interval of PySPH particle output (s), default 0.1; 0: initial/final only.")
        group.add_argument("--use-openmp", action="store_true", dest="use_openmp", default=False,
                           help="Compile and run with OpenMP (threads from OMP_NUM_THREADS). "
                                "PySPH 1.0b1 (Debian) offers only --no-openmp.")

    def consume_user_options(self):
        o = self.options
        self.dx = o.dx
        self.hdx = o.hdx
        self.h = self.hdx * self.dx
        self.c0 = o.c0
        if o.use_openmp:
            from compyle.config import get_config
            get_config().use_openmp = True

    def create_scheme(self):
        # Defaults of the scheme's own constructor are kept except where
        # PySPH's dam_break_2d example sets them (hdx, c0, hg_correction,
        # update_h); h0/c0 are replaced in configure_scheme from --dx/--c0.
        return WCSPHScheme(
            ["fluid"], ["boundary"], dim=2, rho0=RHO0, c0=10.0 * VREF,
            h0=1.3 * 0.02, hdx=1.3, gamma=GAMMA, gy=-G, alpha=0.1, beta=0.0,
            delta=0.1, nu=0.0, tensile_correction=False, hg_correction=True,
            update_h=True, delta_sph=False, summation_density=False,
        )

    def configure_scheme(self):
        o = self.options
        kw = dict(h0=self.h, hdx=self.hdx, c0=self.c0)
        # PySPH 1.0b1's WCSPHScheme.consume_user_options ignores --delta; pass it here.
        if getattr(o, "delta", None) is not None:
            kw["delta"] = o.delta
        self.scheme.configure(**kw)
        # WendlandQuintic as PySPH's dam_break_2d (PySPH's --kernel overrides it).
        self.kernel = WendlandQuintic(dim=2)
        tf = o.final_time if o.final_time is not None else 1.4
        self.tf = tf
        if o.frame_dt and o.frame_dt > 0:
            n = int(math.floor(tf / o.frame_dt + 1e-9))
            times = [round(k * o.frame_dt, 12) for k in range(1, n + 1) if k * o.frame_dt < tf - 1e-12]
        else:
            times = []
        self.frame_times = times
        self.dt0 = 0.125 * self.h / self.c0
        skw = dict(integrator_cls=PECIntegrator, tf=tf, dt=self.dt0, adaptive_timestep=True,
                   n_damp=50, fixed_h=False, pfreq=1 << 30, output_at_times=times,
                   kernel=self.kernel)
        self.scheme.configure_solver(**skw)

    def create_particles(self):
        dx = self.dx
        nl = self.options.wall_layers
        # Fluid: cell centres of the column, hydrostatic density.
        xf, yf = np.meshgrid(_centres(COL_X, dx), _centres(H0, dx), indexing="ij")
        xf, yf = xf.ravel(), yf.ravel()
        b = RHO0 * self.c0 ** 2 / GAMMA
        rhof = RHO0 * (1.0 + RHO0 * G * (H0 - yf) / b) ** (1.0 / GAMMA)
        # The lattice spacing is 0.6/round(0.6/dx) along x and 0.3/round(0.3/dx) along y (= dx when dx
        # divides both, as 0.02, 0.01, 0.005 do; 0.01395 x 0.01429 m for dx = 0.014); the mass uses it.
        self.spacing = (COL_X / max(1, int(round(COL_X / dx))), H0 / max(1, int(round(H0 / dx))))
        fluid = get_particle_array(name="fluid", x=xf, y=yf, h=self.h,
                                   m=rhof * self.spacing[0] * self.spacing[1], rho=rhof)
        # Solid: nl layers outside each face, corners filled.
        out_lo = -(np.arange(nl)[::-1] + 0.5) * dx
        xs = np.concatenate([out_lo, _centres(TANK_X, dx), TANK_X + (np.arange(nl) + 0.5) * dx])
        ys = np.concatenate([out_lo, _centres(TANK_Y, dx), TANK_Y + (np.arange(nl) + 0.5) * dx])
        xb, yb = np.meshgrid(xs, ys, indexing="ij")
        xb, yb = xb.ravel(), yb.ravel()
        keep = (xb < 0) | (xb > TANK_X) | (yb < 0) | (yb > TANK_Y)
        xb, yb = xb[keep], yb[keep]
        boundary = get_particle_array(name="boundary", x=xb, y=yb, h=self.h, m=RHO0 * dx * dx, rho=RHO0)
        self.scheme.setup_properties([fluid, boundary])
        self.n_fluid = fluid.get_number_of_particles()
        self.n_boundary = boundary.get_number_of_particles()
        return [fluid, boundary]

    # ---- probe sampling ---------------------------------------------------
    def _fluid(self):
        for pa in self.particles:
            if pa.name == "fluid":
                return pa
        raise RuntimeError("no fluid array")

    def _sample(self, t, step):
        f = self._fluid()
        kname = type(self.solver.kernel).__name__
        d = probes.sample(t, step, f.x.copy(), f.y.copy(), f.rho.copy(), f.m.copy(), self.dx, self.h,
                          self.c0, self.scheme.gamma, RHO0, kernel=kname)
        self._raw.write(probes.format_raw_row(d) + "\n")
        self._raw.flush()
        self._n_samples += 1

    def _open_raw(self):
        if self._raw is None:
            path = os.path.join(self.output_dir, "probes_raw.csv")
            self._raw = open(path, "w")
            self._raw.write("# raw probe samples of the PySPH dam-break run, SI units (m, s, Pa); "
                            "see dambreak_probes.sample for the rules\n")
            self._raw.write("# dx = %r h = %r c0 = %r kernel = %s\n"
                            % (self.dx, self.h, self.c0, type(self.solver.kernel).__name__))
            self._raw.write(",".join(probes.RAW_COLUMNS) + "\n")

    def _write_frame(self, t, step):
        """Compact frame (numpy only to read): the fluid's x, y, u, v, p, rho,
        m, h, tag, and t, step, dx, h_kernel, c0, gamma, rho0, kernel."""
        f = self._fluid()
        path = os.path.join(self.output_dir, "frames", "frame_%06d.npz" % step)
        np.savez_compressed(
            path, t=np.float64(t), step=np.int64(step), dx=np.float64(self.dx),
            h_kernel=np.float64(self.h), c0=np.float64(self.c0), gamma=np.float64(self.scheme.gamma),
            rho0=np.float64(RHO0), kernel=np.array(type(self.solver.kernel).__name__),
            x=f.x.copy(), y=f.y.copy(), u=f.u.copy(), v=f.v.copy(), p=f.p.copy(),
            rho=f.rho.copy(), m=f.m.copy(), h=f.h.copy(), tag=f.tag.copy())
        self._n_frames += 1

    def pre_step(self, solver):
        if self._raw is None:
            self._open_raw()
            os.makedirs(os.path.join(self.output_dir, "frames"), exist_ok=True)
            self._sample(solver.t, solver.count)
            self._write_frame(solver.t, solver.count)
            self._t_next = solver.t + self.options.sample_dt

    def _check_sane(self, t):
        """Stop the run (RuntimeError, non-zero exit) when it has blown up:
        a non-finite or escaped fluid particle (beyond the solid layers) or a
        density outside [0.8, 1.25] rho0. PySPH 1.0b1 otherwise segfaults in
        its NNPS or hangs (run_peer.sh also has a wall-time limit)."""
        f = self._fluid()
        x, y, rho = f.x, f.y, f.rho
        reach = self.options.wall_layers * self.dx
        bad = None
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y)) and np.all(np.isfinite(rho))):
            bad = "non-finite fluid state"
        elif x.min() < -reach or x.max() > TANK_X + reach or y.min() < -reach or y.max() > TANK_Y + reach:
            bad = "a fluid particle left the tank through the solid layers"
        elif rho.min() < 0.8 * RHO0 or rho.max() > 1.25 * RHO0:
            k = int(np.argmax(np.abs(rho - RHO0)))
            bad = "density outside [0.8, 1.25] rho0 (%.1f..%.1f; worst at x = %.4f, y = %.4f m)" % (
                rho.min(), rho.max(), x[k], y[k])
        if bad:
            raise RuntimeError("dam break blew up at t = %.5f s (step %d): %s" % (t, self.solver.count, bad))

    def post_step(self, solver):
        dt = solver.dt
        self._dt_min = min(self._dt_min, dt)
        self._dt_max = max(self._dt_max, dt)
        t_new = solver.t + dt   # post-step callbacks run before PySPH advances solver.t
        frame = any(abs(t_new - ft) < 1e-9 for ft in self.frame_times + [self.tf])
        if t_new >= self._t_next - 1e-12 or frame:
            self._check_sane(t_new)
            # a frame time is always sampled too, so frames and samples can be compared
            self._sample(t_new, solver.count + 1)
            while self._t_next <= t_new + 1e-12:
                self._t_next += self.options.sample_dt
        if frame:
            self._write_frame(t_new, solver.count + 1)

    # ---- meta data ---------------------------------------------------------
    def write_meta(self, setup_s, solve_s):
        from compyle.config import get_config
        s = self.scheme
        use_omp = bool(get_config().use_openmp)
        threads = int(os.environ.get("OMP_NUM_THREADS", os.cpu_count() or 1)) if use_omp else 1
        o = self.options
        try:
            import subprocess
            deb = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "python3-pysph"],
                                 capture_output=True, text=True, timeout=20).stdout.strip()
            deb = "python3-pysph " + deb if deb else "unknown"
        except Exception:
            deb = "unknown"
        meta = {
            "pysph_version": pysph.__version__,
            "debian_package": deb,
            "numpy_version": np.__version__,
            "python": platform.python_version(),
            "argv": sys.argv,
            "dx": self.dx, "h": self.h, "hdx": self.hdx,
            "fluid_lattice_spacing_m": list(self.spacing),
            "n_fluid": int(self.n_fluid), "n_boundary": int(self.n_boundary),
            "wall_layers": o.wall_layers,
            "n_steps": int(self.solver.count),
            "t_end": float(self.solver.t),
            "tf": self.tf,
            "setup_time_s": setup_s,
            "solve_time_s": solve_s,
            "openmp": use_omp, "threads": threads,
            "n_samples": self._n_samples, "n_frames": self._n_frames,
            "sample_dt": o.sample_dt, "frame_dt": o.frame_dt, "frame_times": self.frame_times,
            "dt_min": self._dt_min, "dt_max": self._dt_max,
            "kernel": type(self.solver.kernel).__name__,
            "integrator": type(self.solver.integrator).__name__,
            "scheme": {
                "class": "pysph.sph.scheme.WCSPHScheme",
                "rho0": s.rho0, "c0": s.c0, "gamma": s.gamma, "h0": s.h0, "hdx": s.hdx,
                "alpha": s.alpha, "beta": s.beta, "delta": s.delta, "nu": s.nu,
                "gx": s.gx, "gy": s.gy, "gz": s.gz,
                "tensile_correction": bool(s.tensile_correction), "hg_correction": bool(s.hg_correction),
                "update_h": bool(s.update_h), "delta_sph": bool(s.delta_sph),
                "summation_density": bool(s.summation_density),
            },
            "dt_rule": ("adaptive (PySPH Integrator.compute_time_step): dt = cfl * min(h_min/max_i(c0 + "
                        "max_j |h v_ij.x_ij/r_ij^2|), sqrt(h_min/max_i |a_i|)), cfl = %g; damped over the "
                        "first n_damp = 50 steps from dt0 = 0.125 h/c0 = %.6g s; steps shortened to land "
                        "on the frame times" % (o.cfl, self.dt0)),
            "cfl": o.cfl,
            "adaptive_timestep": True, "n_damp": 50, "dt0": self.dt0,
            "initial_density": ("hydrostatic (Tait), m = rho sx sy with the fluid lattice spacings sx, sy; "
                                "solid particles rho0, m = rho0 dx^2"),
            "release": "instantaneous",
        }
        with open(os.path.join(self.output_dir, "pysph_run_meta.json"), "w") as f:
            json.dump(meta, f, indent=2)
            f.write("\n")


def main():
    app = DamBreakLobovsky(fname="dambreak_lobovsky_h300")
    t0 = time.time()
    app.setup()
    t1 = time.time()
    app.solve()
    t2 = time.time()
    app._raw.close()
    app.write_meta(t1 - t0, t2 - t1)


if __name__ == "__main__":
    main()
