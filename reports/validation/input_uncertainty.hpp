// V&V 20's u_input of the dam-break SRQs from the report's sensitivity runs (issue 16): which runs vary one
// input parameter alone against the paper's set-up, and the standard uncertainty their spread gives.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation/experiment.hpp"
#include "validation/run_folder.hpp"

namespace wcbsmpm::validation {

/// The q and Δ of the sensitivity runs of reports/generate_report.sh, the only ones u_input is measured at.
inline constexpr int input_study_order = 2;
inline constexpr double input_study_cell_m = 0.02;

/// u_input of every SRQ (dambreak_quantities) from the completed runs at q = input_study_order,
/// Δ = input_study_cell_m: the baseline is the run of the paper's set-up there; per input parameter (the gate
/// speed > 0, the sound speed c with its Δt or CFL number) the runs that differ from the baseline in that
/// parameter alone; per parameter standard_uncertainty_from_sensitivity over the SRQ's values {baseline,
/// variants} (a uniform distribution over their range), the parameters combined by
/// combine_standard_uncertainties (independent inputs). An SRQ enters the map only if every parameter that has
/// runs gives it on all of them. `record` (JSON) names the baseline, each parameter's runs, the values and
/// each parameter's u, or says why nothing was measured.
std::map<std::string, double> input_uncertainty(const std::vector<RunData>& data, const Experiment& experiment,
                                                nlohmann::json& record);

}  // namespace wcbsmpm::validation
