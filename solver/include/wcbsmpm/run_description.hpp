// run.json of a completed run: the run format dambreak-run/1 (docs/run_format.md), which the validation tool reads
// for any solver's dam break; a `wcbsmpm run` folder of the Lobovský tank is one of that format.
#pragma once

#include <nlohmann/json.hpp>

namespace wcbsmpm {

/// run.json from a completed run's manifest (its resolved "case", "grid", "solver" and cost): the format, the solver,
/// case "lobovsky2014_h300", dimension, resolution_m = the nominal cell Δ, series "wcbsmpm-q<order>", the release
/// (gate and its speed, or instantaneous), bspline_order, the front rule (a particle's centre, which stands half an
/// initial particle spacing from a wall it touches) and the cost. A null value when the case is not a dam break in
/// the Lobovský tank (1.61 m long, h0 = 0.3 m, with gauges): the format knows no other case.
nlohmann::json run_description(const nlohmann::json& manifest);

}  // namespace wcbsmpm
