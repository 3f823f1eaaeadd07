// The readable claims.md: verdicts, the metric table by order and Δ, and the experimental-scatter yardstick.
#pragma once

#include "validation/claims.hpp"
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"

#include <map>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

/// claims.md: the claims of the first solver (wcbsmpm's when it has runs), the metric table of every run and the
/// experiment's yardstick.
std::string claims_markdown(const std::vector<Claim>& claims, const std::vector<RunMetrics>& runs,
                            const std::map<std::string, ScatterMetrics>& scatter, const ExperimentalArrival& arrival);

/// The section of claims.md for another solver's claims (appended after claims_markdown's).
std::string solver_claims_markdown(const std::string& solver, const std::vector<Claim>& claims);

}  // namespace wcbsmpm::validation
