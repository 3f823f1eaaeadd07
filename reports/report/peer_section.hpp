// The report's section on other solvers' runs (docs/run_format.md): wcbsmpm-validate judges them with the same
// metrics, claims and grid study as WC-BSMPM's, and this section puts them beside WC-BSMPM q = 2 — one table of
// runs, the peers' claims C1 and C2 at the paper's and the finest resolution, their grid study, the time to
// solution at equal front error, and one generated paragraph of where WC-BSMPM is better or worse on those numbers.
// Every string of the data (solver, series, labels) is escaped (md_text, md_cell): it is data, not markup.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "report/report_inputs.hpp"

namespace wcbsmpm::report {

/// The front error at which the time to solution is compared: the coarsest resolution whose front L* RMS
/// (T* ∈ [0, 2.42]) is at most this.
inline constexpr double equal_front_rms = 0.06;

/// The document's "peers" entry from the validation tool's outputs (metrics.json, claims.json, grid_study.json,
/// impact_pressure.json; the last two may be null): {solvers, rows, claims, grid_study, time_to_solution,
/// comparison}. Null when metrics.json has no peer_runs (or an empty list).
nlohmann::json peer_section(const nlohmann::json& metrics, const nlohmann::json& claims, const nlohmann::json& grid_study,
                            const nlohmann::json& impact_pressure);

/// The same from the output folder (validation/impact_pressure.json read where present).
nlohmann::json peer_section(const ReportInputs& in);

/// Per group of rows (the rows' "group"), the coarsest resolution whose front_rms ≤ threshold: {group, solver,
/// series, reached, cell_m, front_rms, wall_time_s, ms_per_step, us_per_particle_step, cells_m (all resolutions
/// run, coarse first)}; reached false (and the run's numbers null) when none does.
nlohmann::json time_to_solution(const nlohmann::json& rows, double threshold = equal_front_rms);

/// The section as Markdown ("" when the document has no peers): the heading names the peer solvers from the data.
std::string peer_markdown(const nlohmann::json& document);

}  // namespace wcbsmpm::report
