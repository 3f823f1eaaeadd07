// The readable claims.md: verdicts, the metric table by order and Δ, and the experimental-scatter yardstick.
#pragma once

#include "validation/claims.hpp"
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"

#include <map>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

std::string claims_markdown(const std::vector<Claim>& claims, const std::vector<RunMetrics>& runs,
                            const std::map<std::string, ScatterMetrics>& scatter, const ExperimentalArrival& arrival);

}  // namespace wcbsmpm::validation
