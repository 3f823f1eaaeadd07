// Reading the convergence studies' tables from the run folder.
#include "study_results.hpp"

#include "reference_table.hpp"

#include <cstdlib>

namespace wcbsmpm::verification {

// WCBSMPM_CONVERGENCE_DIR: the main job's reduced study (reports/generate_report.sh --quick) judges L1 and L2 on
// its own folder; ctest does not set it.
std::filesystem::path convergence_folder() {
  const char* dir = std::getenv("WCBSMPM_CONVERGENCE_DIR");
  if (dir != nullptr && *dir != '\0') return dir;
  return std::filesystem::path(WCBSMPM_RUNS_DIR) / "convergence";
}

std::filesystem::path study_folder(const std::string& study) { return convergence_folder() / study; }

ConvergenceStudy load_study(const std::string& study, const std::string& table) {
  return ConvergenceStudy::read_csv(study_folder(study) / (table + ".csv"));
}

std::vector<double> level_column(const std::string& study, const std::string& column) {
  return tables::read_column((study_folder(study) / "levels.csv").string(), column);
}

std::string describe(const std::string& study, const ConvergenceStudy& s) {
  return study + "/" + s.name() + "\n" + s.markdown();
}

}  // namespace wcbsmpm::verification
