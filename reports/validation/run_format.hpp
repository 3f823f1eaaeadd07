// The run format dambreak-run/1 (docs/run_format.md): the contract between any dam-break solver and the suite.
// A run folder holds probes.csv (T_star, L_star, optional H_<gauge>, P_<sensor>, …) and run.json (who ran what,
// at which resolution, in which refinement series). This file reads and checks run.json and the probes table;
// run_folder.hpp turns a folder into the curves the metrics read.
#pragma once

#include <nlohmann/json.hpp>

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

/// The format this suite reads and `wcbsmpm run` writes.
inline constexpr const char* run_format_version = "dambreak-run/1";

/// The one case the format knows: Lobovský et al. (2014), H = 300 mm, the tank of SPEC §3.1.
struct KnownCase {
  const char* key;
  double tank_length_m, tank_height_m, h0_m;
};
inline constexpr KnownCase lobovsky2014_h300{"lobovsky2014_h300", 1.61, 0.6, 0.3};

/// Upper bounds that catch a column in the wrong unit: the tank is 5.37 h0 long and 2 h0 high, so an L* above 10
/// or an H* above 5 is a length in metres or millimetres written where h0 units are expected.
inline constexpr double max_plausible_l_star = 10.0;
inline constexpr double max_plausible_h_star = 5.0;

/// run.json, read and checked. Keys it does not know are kept in `raw` and ignored.
struct RunDescription {
  std::string solver;      ///< one line: "name version" of run.json's "solver" (a string, or an object's fields)
  std::string case_key;    ///< "lobovsky2014_h300"
  int dimension = 2;       ///< 2 or 3
  double resolution_m = 0.0;  ///< the length a grid study refines (cell size, particle spacing, …), > 0
  std::string series;      ///< the refinement study the run belongs to, e.g. "pysph-wcsph" or "wcbsmpm-q2"
  std::string release = "gate";          ///< "gate" or "instantaneous"
  double gate_speed_m_per_s = std::numeric_limits<double>::quiet_NaN();  ///< with release "gate"; NaN if unstated
  std::optional<int> bspline_order;      ///< only a B-spline MPM run states it; the order claims need it
  std::string front_rule = "centre";     ///< "centre" or "centre_plus_half_spacing": what L_star·h0 is
  double particle_spacing_m = 0.0;       ///< initial spacing (default resolution_m)
  /// The distance from the right wall at which L_star·h0 stands when the water is against the wall: the arrival
  /// rule fires when the front reaches it. Default: half a particle spacing for the centre rule, 0 for the other.
  double wall_standoff_m = 0.0;
  double wall_time_s = std::numeric_limits<double>::quiet_NaN();
  long long n_steps = 0, n_particles = 0;
  int threads = 0;
  std::string notes;
  nlohmann::json raw;  ///< the whole object as read

  const KnownCase& known_case() const { return lobovsky2014_h300; }
};

/// run.json's object checked key by key. \throws std::runtime_error "<where>: <key>: <problem>" on a value that is
/// not an object, an unknown format version, a missing or mistyped required key, or a value out of range.
RunDescription parse_run_description(const nlohmann::json& j, const std::string& where);

/// folder/run.json read and checked (parse_run_description). \throws std::runtime_error naming the file.
RunDescription read_run_description(const std::string& path);

/// probes.csv of the format: `#` comment lines, one header row, numeric rows.
struct ProbeTable {
  std::vector<std::string> columns;  ///< header, in file order
  std::map<std::string, std::vector<double>> values;  ///< every column by name, one value per data row
  bool has(const std::string& column) const { return values.count(column) != 0; }
  const std::vector<double>& at(const std::string& column) const { return values.at(column); }
};

/// Reads and checks probes.csv: required T_star (strictly increasing) and L_star; every cell a finite number;
/// L_star and every H_* or Hvol_* column within the plausible bounds above (a unit mismatch otherwise).
/// \throws std::runtime_error "<path>: line N, column C: <problem>" (one line) on the first problem.
ProbeTable read_probe_table(const std::string& path);

}  // namespace wcbsmpm::validation
