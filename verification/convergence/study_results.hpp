// Reading the tables the convergence_runs fixtures wrote into ${WCBSMPM_RUNS_DIR}/convergence/<study>/.
#pragma once

#include "convergence_study.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// ${WCBSMPM_RUNS_DIR}/convergence: the studies' folders, the claims and the tables; the environment variable
/// WCBSMPM_CONVERGENCE_DIR, if set and not empty, instead.
std::filesystem::path convergence_folder();

/// Folder of one study, e.g. "wave_q2_uniform_ppc2".
std::filesystem::path study_folder(const std::string& study);

/// One table of a study, e.g. ("wave_q2_uniform_ppc2", "displacement_T4").
ConvergenceStudy load_study(const std::string& study, const std::string& table);

/// One named column of the study's levels.csv (one entry per run, in run order).
std::vector<double> level_column(const std::string& study, const std::string& column);

/// The table with its study name, for SCOPED_TRACE.
std::string describe(const std::string& study, const ConvergenceStudy& s);

}  // namespace wcbsmpm::verification
