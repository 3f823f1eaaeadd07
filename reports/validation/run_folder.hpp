// A run folder read into the curves and settings the validation needs: any solver's folder of the run format
// (probes.csv + run.json, run_format.hpp), or a `wcbsmpm run` folder, whose manifest.json gives the full case.
#pragma once

#include "validation/metrics.hpp"
#include "validation/run_format.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

/// Two nominal cell sizes (case.domain.cell, m) closer than this are the same grid.
inline constexpr double same_cell_m = 1e-9;
inline bool same_cell(double a_m, double b_m) { return std::abs(a_m - b_m) < same_cell_m; }

/// The settings of a run that the metrics and claims depend on. For a `wcbsmpm run` folder they are read from
/// the manifest's resolved "case" (so --set overrides are taken into account); for any other solver's folder
/// from run.json, and what run.json does not state is left at 0 (native false).
struct RunSettings {
  int order = 0;                  ///< case.basis.order
  double cell_m = 0.0;            ///< case.domain.cell, the nominal Δ (m)
  double spacing_x_m = 0.0;       ///< grid.spacing_m[0], the actual x spacing L/N (m)
  double tank_length_m = 0.0;     ///< case.domain.size[0]
  double tank_height_m = 0.6;     ///< case.domain.size[1]
  double h0_m = 0.0;              ///< case.reference.h0
  int particles_per_cell = 0;     ///< case.block[0].ppc
  bool has_gate = false;          ///< a [gate] table exists
  double gate_speed_m_per_s = 0;  ///< case.gate.speed (0: instantaneous removal)
  double sound_speed_m_per_s = 0; ///< case.fluid.c
  double rho0_kg_per_m3 = 1000.0; ///< case.fluid.rho0
  double gravity_m_per_s2 = 9.81; ///< |case.gravity[1]|
  double fixed_dt_s = 0.0;        ///< case.time.dt, 0 if the run is CFL-controlled
  double cfl = 0.0;               ///< case.time.cfl, 0 if the run has a fixed Δt
  double front_gap_cells = 0.0;   ///< case.probes.front_gap_cells
  bool clamp_negative_pressure = false;
  std::string gate_contact = "extent";      ///< case.gate.contact (SPEC §2.4)
  std::string wall_contact = "separable";   ///< case.walls.contact (SPEC §2.4)
  std::string placement = "uniform";        ///< case.block[0].placement
  double bed_drag = 0.0;                    ///< case.walls.bed_drag, C_f (0: the paper's slip bed)
  int dim = 2;
  /// The solver and refinement series (run.json "solver", "series"); a wcbsmpm run's series is
  /// "wcbsmpm-q<order>" unless its run.json names another.
  std::string solver = "wcbsmpm";
  std::string series;
  bool native = true;        ///< a `wcbsmpm run` folder (manifest.json): the full case is known
  bool states_order = true;  ///< `order` is a B-spline order (a wcbsmpm run, or run.json's "bspline_order")
  /// Distance (m) from the right wall at which the front stands when the water is against it (run.json
  /// "wall_standoff_m"); NaN: half the initial particle spacing, where a wcbsmpm particle's centre is then.
  double wall_standoff_m = std::numeric_limits<double>::quiet_NaN();

  /// L* of the downstream wall, tank_length / h0.
  double wall_l_star() const { return tank_length_m / h0_m; }
  /// L* at which the front touches the wall: the wall less the standoff; by default a front particle's centre
  /// is half an initial particle spacing from the wall, as the first particles are from the left wall at t = 0.
  double wall_contact_l_star() const {
    const double standoff = std::isnan(wall_standoff_m) ? 0.5 * spacing_x_m / particles_per_cell : wall_standoff_m;
    return (tank_length_m - standoff) / h0_m;
  }
  /// The refinement series: `series`, or "wcbsmpm-q<order>" where it is unset (a RunSettings made by hand).
  std::string series_name() const;
  /// A member of its refinement series: any solver's run as its run.json states it; a wcbsmpm run only in the
  /// paper's set-up (its sensitivity variants are not refinement studies).
  bool in_series() const { return !native || is_paper_setup(); }
  /// The paper's set-up (SPEC §3.1) apart from order and Δ: gate at 2 m/s,
  /// c = 100 m/s, fixed Δt = 1e-5 s, unclamped pressure, 2 particles per cell, 2D,
  /// with SPEC §2.4's boundary model (gate contact at the extent, separable walls,
  /// no bed drag) and the paper's particle layout.
  bool is_paper_setup() const;
  /// Short description of what differs from the paper's set-up ("" if nothing).
  std::string variant() const;
};

/// Cost figures of the manifest (indicative only unless taken on an idle machine).
struct RunCost {
  double ms_per_step = 0.0;
  double wall_time_s = 0.0;
  long long n_steps = 0;
  int threads = 0;
  long long n_particles = 0;
};

/// A particle snapshot (CSV) at time t: positions and velocities.
struct Snapshot {
  double time_s = 0.0;
  std::vector<double> x, y, vx, vy;
};

struct RunData {
  std::string folder;
  std::string label;  ///< e.g. "q2_d0.02", "q2_d0.02_gate0" for a variant, "<series>_d<resolution>" for a peer
  RunDescription description;  ///< run.json (for a wcbsmpm folder without one: what its manifest implies)
  RunSettings settings;
  RunCost cost;
  std::string status;  ///< manifest "status"
  Series front;        ///< L*(T*), the paper's rule (largest x, spray excluded)
  std::map<std::string, Series> gauges;  ///< gauge name (H1…) → H*(T*), the paper's rule (spray excluded)
  /// The robust rules beside them (issue 15), empty for runs written before them: the depth front
  /// L_star_depth and the volume depth at each gauge, Hvol_<gauge> (solver/include/wcbsmpm/probes.hpp).
  Series front_depth;
  std::map<std::string, Series> gauges_volume;
  /// probes.csv's P_<sensor> (Pa) at front.t_star, for the sensors S1–S4 it has.
  std::map<std::string, std::vector<double>> wall_pressure_pa;
  std::vector<std::string> snapshot_files;  ///< snapshots/*.csv, sorted
};

/// Reads a run folder. With folder/manifest.json (a `wcbsmpm run` folder): the manifest, run.json if there, and
/// probes.csv with H_<gauge> for every gauge of the case. Without it: run.json (run_format.hpp) and probes.csv
/// with the columns it has (H_<gauge> for any gauge, L_star_depth and Hvol_<gauge> if given). probes.csv is
/// checked by read_probe_table. \throws std::runtime_error with one line naming the file and the key, row or
/// column on a missing file, key or column or a value it refuses.
RunData load_run(const std::string& folder);

/// Settings from the manifest's "case" object. \throws std::runtime_error naming the key.
RunSettings settings_from_case(const nlohmann::json& case_json);

/// Reads a 2D particle snapshot CSV (header x,y,vx,vy,...; its first comment
/// line holds "t = <seconds> s"). \throws std::runtime_error naming the file.
Snapshot read_snapshot(const std::string& path);

/// The snapshot of run whose time is within tolerance_s of time_s, read from
/// disk; throws std::runtime_error if none.
Snapshot snapshot_at(const RunData& run, double time_s, double tolerance_s);

/// The run as read by the robust rules: front_depth as its front, gauges_volume as its gauges;
/// nullopt for a run without them.
std::optional<RunData> with_robust_rules(const RunData& run);

/// Time (s) stated in a snapshot CSV's first line, NaN if it has none.
double snapshot_time(const std::string& path);

}  // namespace wcbsmpm::validation
