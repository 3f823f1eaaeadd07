// The report as one JSON document (written as OUT/metrics.json): every number and verdict the pages show.
#pragma once

#include "report/convergence_results.hpp"
#include "report/report_inputs.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace wcbsmpm::report {

/// How the report was produced (shown on the page).
struct ReportContext {
  std::string mode;           ///< "quick" or "full"
  std::string command;        ///< the command that produced it
  double elapsed_s = 0.0;     ///< the driver's run time up to the report (s), 0 if unknown
  std::string generated_utc;  ///< ISO 8601
};

/// The page title (also checked in the rendered DOM by the browser test).
inline constexpr const char* report_title =
    "WC-BSMPM validation report: Lobovský et al. (2014) dam break, H = 300 mm";

/// Builds the document: set-up, claims C1–C7 (C5, C6 judged from bench.csv here), the
/// literature claims of the convergence suite, metric tables, tolerance checks,
/// sensitivity, convergence, cost, figures, manifests and dependency versions.
nlohmann::json build_document(const ReportInputs& in, const ConvergenceResults& convergence, const ReportContext& ctx);

/// The sensitivity table as CSV for reports/figures/fig_sensitivity.gp (columns
/// label,description,front_rms,arrival_error,gauge_score; the paper-set-up baseline first).
std::string sensitivity_csv(const nlohmann::json& document);

/// Applies a tolerance check's relation ("<=", "<", "abs<=") to value and bound.
bool check_holds(const std::string& relation, double value, double bound);

}  // namespace wcbsmpm::report
