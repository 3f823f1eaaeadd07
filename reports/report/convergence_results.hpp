// The convergence studies' ConvergenceStudy tables (verification/convergence, ctest -L convergence) for the report.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace wcbsmpm::report {

/// One table <study>/<quantity>.csv: errors over refinements and the observed orders.
struct ConvergenceTable {
  std::string study;                  ///< folder name, e.g. "wave_q2_uniform_ppc2"
  std::string quantity;               ///< file stem, e.g. "displacement_T4"
  std::vector<std::string> comments;  ///< the table's '#' lines (what was measured, the norm)
  std::vector<double> h, error;       ///< coarsest first
  std::vector<double> pairwise_order; ///< NaN on the coarsest level
  double order = 0.0;                 ///< least-squares order over the n_fit finest levels
  std::size_t n_fit = 0;
};

struct ConvergenceResults {
  std::filesystem::path folder;
  bool measured = false;              ///< at least one table was found
  std::vector<ConvergenceTable> tables;  ///< sorted by study, then quantity
  nlohmann::json literature_claims;   ///< claims_literature.json (L1, L2), null if absent
  /// main_job.json of generate_report.sh, null if absent: {"study": "full" or "reduced", "description": what was
  /// run (the reduced study's levels and what it leaves out) and its outcome}, stated by the report.
  nlohmann::json main_job;
  std::vector<std::string> unreadable;   ///< tables that could not be read (e.g. still being written), with the reason
};

/// Least-squares levels of the tables (the studies write their order over the 3 finest).
inline constexpr std::size_t convergence_fit_levels = 3;

/// Reads folder/<study>/*.csv (levels.csv excepted), folder/claims_literature.json and folder/main_job.json.
/// A missing folder gives measured = false; a table or claims file that cannot be read is
/// listed in `unreadable` (the report says so) instead of stopping the report.
ConvergenceResults load_convergence(const std::filesystem::path& folder);

/// True when the tables are generate_report.sh's reduced study (main_job.json "study": "reduced").
bool is_reduced(const nlohmann::json& convergence);

nlohmann::json to_json(const ConvergenceResults& r);

}  // namespace wcbsmpm::report
