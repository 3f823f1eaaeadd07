// Reading a hydrostatic-column run (probes.csv, manifest.json, CSV snapshots) and its reference pressure profiles.
#pragma once

#include <string>
#include <vector>

namespace wcbsmpm::verification::hydrostatic {

/// The particles of a 2D CSV snapshot (output.snapshot_csv), in id order
/// (entry i is the particle created i-th, wherever the solver has moved it).
struct Snapshot {
  std::vector<double> x, y;    ///< position (m)
  std::vector<double> speed;   ///< |v_p| (m/s)
  std::vector<double> p;       ///< particle pressure P_p (Pa)
  std::size_t size() const { return x.size(); }
};

/// The outputs of one CLI run in `directory`.
class RunOutputs {
 public:
  explicit RunOutputs(std::string directory) : directory_(std::move(directory)) {}

  /// The run of `name` in the suite's runs folder (WCBSMPM_RUNS_DIR/name).
  static RunOutputs named(const std::string& runs_dir, const std::string& name) { return RunOutputs(runs_dir + "/" + name); }

  /// A column of probes.csv.
  std::vector<double> probe(const std::string& column) const;
  /// manifest.json's "status" ("completed" for a finished run).
  std::string status() const;
  /// manifest.json's particle count.
  std::size_t n_particles() const;
  /// manifest.json's step count (the step of the snapshot at the end time).
  long long n_steps() const;
  /// The snapshot written at step `step` (snapshots/particles_<step>.csv).
  Snapshot snapshot(long long step) const;

 private:
  std::string directory_;
};

/// Tait fluid and gravity of the column (the shipped case's values).
struct ColumnPhysics {
  double rho0 = 1000.0;   ///< kg/m³
  double c = 100.0;       ///< m/s
  double gamma = 7.0;
  double g = 9.81;        ///< m/s²
};

/// ρ0 g (h − y): the incompressible hydrostatic pressure (Pa) under a surface at h.
double linear_hydrostatic_pressure(const ColumnPhysics& fluid, double surface_m, double y_m);

/// The exact Tait pressure (Pa) at height y of the column of this fluid with the given mass per unit width
/// (the suite's one oracle, TaitHydrostatics).
double tait_hydrostatic_pressure(const ColumnPhysics& fluid, double mass_per_width_kg_per_m, double y_m);

/// Relative discrete L2 error over the particles, √(Σ (p − e)² / Σ e²).
double relative_l2(const std::vector<double>& actual, const std::vector<double>& expected);

}  // namespace wcbsmpm::verification::hydrostatic
