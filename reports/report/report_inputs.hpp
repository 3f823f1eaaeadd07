// What reports/generate_report.sh leaves in the output folder, read for the report (no numbers computed here).
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wcbsmpm::report {

namespace fs = std::filesystem;

/// One run folder OUT/runs/<name>.
struct RunRecord {
  std::string name;          ///< folder name, e.g. "dambreak_q2_d0.02"
  fs::path folder;
  nlohmann::json manifest;   ///< manifest.json of `wcbsmpm run` (null if missing or unreadable)
  std::string case_sha256;   ///< case_sha256.txt written by the driver ("" if absent)
  std::string sets;          ///< the --set overrides, sets.txt written by the driver
};

/// One row of `wcbsmpm bench`'s bench.csv (ms are wall clock per step).
struct BenchRow {
  int dim = 0;
  int order = 0;
  double cell_m = 0.0;
  double n_particles = 0.0;
  double n_dofs = 0.0;
  int threads = 0;
  double steps = 0.0;
  double ms_per_step = 0.0;       ///< median over timing windows
  double ms_per_step_mean = 0.0;  ///< whole measured span / steps
  double paper_ms = 0.0;          ///< the paper's Table 1 value, 0 if not tabulated
  /// Empty when every step ran; otherwise the stepper's failure ("particle left the box", ...): the run
  /// stopped at the step that failed and the timings are those of the steps before it (NaN if none).
  std::string failure;
  double failed_at_s = 0.0;       ///< simulated time of the step that failed (when failure is set)
  /// ms_per_step_low and _high: the windows' interval of the median (the timing's scatter); NaN when the
  /// bench.csv predates them or the row has no window.
  double ms_low = std::nan("");
  double ms_high = std::nan("");
  bool ok() const { return failure.empty(); }
};

/// A run of the grid study (OUT/validation/grid_study_runs.txt written by the driver), from its manifest.
struct GridStudyRun {
  fs::path folder;
  int order = 0;
  double cell_m = 0.0;            ///< case.domain.cell
  double end_t_star = 0.0;        ///< case.time.end·√(g/h0): the last T* the run gives
  double time_step_s = 0.0;       ///< manifest time_step_s (0 if CFL-controlled)
  double sound_speed_m_per_s = 0.0;
  double min_spacing_m = 0.0;     ///< smallest grid.spacing_m
  double max_cfl_observed = 0.0;  ///< manifest max_cfl_observed
  double max_cfl = 0.5;           ///< case.time.max_cfl, the largest a fixed Δt may have
};

/// A figure command recorded by the driver: the figure's stem and the gnuplot command line.
struct FigureCommand {
  std::string stem;
  std::string command;
};

struct ReportInputs {
  fs::path out;
  nlohmann::json validation_metrics;  ///< OUT/validation/metrics.json
  nlohmann::json validation_claims;   ///< OUT/validation/claims.json
  std::vector<RunRecord> runs;        ///< OUT/runs/*, sorted by name
  fs::path bench_csv;                 ///< OUT/bench/bench.csv
  std::vector<BenchRow> bench;        ///< empty if bench.csv is absent
  std::string bench_conditions;       ///< OUT/bench/conditions.txt (load average, CPU) if present
  std::vector<std::pair<std::string, std::string>> dependency_versions;  ///< package → version
  nlohmann::json grid_study;          ///< OUT/validation/grid_study.json (wcbsmpm-validate --grid-study), null if absent
  std::vector<GridStudyRun> grid_study_runs;  ///< its runs' ends and CFL numbers; folders without a manifest left out
  std::vector<FigureCommand> figure_commands;  ///< OUT/figures/commands.txt
  std::vector<std::string> figure_stems;       ///< stems with a .png or .svg in OUT/figures, sorted
  /// README.md sections as bullet lists: "Modelling choices…" and "Measurement rules".
  std::vector<std::string> modelling_choices, measurement_rules;
  fs::path readme;
};

/// Reads everything the report uses from out. \throws std::runtime_error naming the
/// file if validation/metrics.json or validation/claims.json is missing or unreadable
/// (the other inputs are optional: the report says what is missing).
ReportInputs load_inputs(const fs::path& out, const fs::path& readme);

/// Reads a bench.csv (status "failed" rows keep their failure, time and the timings before it, NaN
/// where none). \throws std::runtime_error naming the file and column.
std::vector<BenchRow> read_bench_csv(const fs::path& path);

/// The bullets ("* …", continuation lines joined) of the Markdown section whose
/// heading starts with heading_prefix (e.g. "### Measurement rules"); empty if none.
std::vector<std::string> markdown_section_bullets(const std::string& markdown, const std::string& heading_prefix);

/// A JSON file; \throws std::runtime_error naming it.
nlohmann::json read_json(const fs::path& path);

}  // namespace wcbsmpm::report
