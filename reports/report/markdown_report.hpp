// OUT/report.md: the short Markdown version of the report (fits a CI job summary).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace wcbsmpm::report {

/// Title, summary and findings, the claims ledger, the tolerance checks at the judged Δ, the
/// front and gauge scores per run, the convergence orders and the cost table; numbers from document.
std::string render_markdown(const nlohmann::json& document);

}  // namespace wcbsmpm::report
