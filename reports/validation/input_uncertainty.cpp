// u_input from the sensitivity runs (input_uncertainty.hpp).
#include "validation/input_uncertainty.hpp"

#include <algorithm>
#include <cmath>

#include "validation/dambreak_quantities.hpp"
#include "validation/validation_uncertainty.hpp"

namespace wcbsmpm::validation {

namespace {

/// An input parameter of the V&V 20 u_input and how a run varies it alone.
struct InputParameter {
  const char* name;
  const char* description;
  /// Whether run varies this parameter alone against the paper's set-up baseline: the parameter is set
  /// back to the baseline's value and the run must then be the paper's set-up.
  bool (*varies_alone)(RunSettings run, const RunSettings& baseline);
};

const InputParameter input_parameters[] = {
    {"gate_speed",
     "gate lifting speed: 2.0 m/s (paper) and the other speeds > 0 run (3.46 m/s in the report); the "
     "instantaneous removal (speed 0) is another gate model, not a value of this input",
     [](RunSettings run, const RunSettings& baseline) {
       if (!run.has_gate || !(run.gate_speed_m_per_s > 0.0) || run.gate_speed_m_per_s == baseline.gate_speed_m_per_s)
         return false;
       run.gate_speed_m_per_s = baseline.gate_speed_m_per_s;
       return run.is_paper_setup();
     }},
    {"sound_speed",
     "numerical sound speed c: 100 m/s (paper) and the other values run (50 and 200 m/s in the report, 200 with "
     "Δt = 5e-6 s to keep its CFL number: the Δt goes with c)",
     [](RunSettings run, const RunSettings& baseline) {
       if (run.sound_speed_m_per_s == baseline.sound_speed_m_per_s) return false;
       run.sound_speed_m_per_s = baseline.sound_speed_m_per_s;
       run.fixed_dt_s = baseline.fixed_dt_s;
       run.cfl = baseline.cfl;
       return run.is_paper_setup();
     }},
};

}  // namespace

std::map<std::string, double> input_uncertainty(const std::vector<RunData>& data, const Experiment& experiment,
                                                nlohmann::json& record) {
  const auto at_input_grid = [](const RunData& r) {
    return r.status == "completed" && r.settings.order == input_study_order &&
           same_cell(r.settings.cell_m, input_study_cell_m);
  };
  const RunData* baseline = nullptr;
  for (const auto& r : data)
    if (at_input_grid(r) && r.settings.is_paper_setup()) baseline = &r;
  record = {{"order", input_study_order},
            {"cell_m", input_study_cell_m},
            {"rule",
             "per parameter u = (max S - min S)/(2 sqrt 3) over the baseline and its variants (uniform over the "
             "range, standard_uncertainty_from_sensitivity); u_input = root sum of squares over the parameters "
             "(independent inputs); measured at q = 2, Δ = 0.02 m and applied to every order's V&V 20 row"},
            {"measured", false}};
  std::map<std::string, double> u_input;
  if (!baseline) {
    record["note"] = "no completed run of the paper's set-up at q = 2, Δ = 0.02 m";
    return u_input;
  }
  record["baseline"] = baseline->label;
  const std::vector<QuantityValue> base = dambreak_quantities(*baseline, experiment);
  // Per parameter: the SRQ values of the baseline, then of each variant.
  std::vector<std::pair<const InputParameter*, std::vector<std::vector<QuantityValue>>>> groups;
  for (const InputParameter& p : input_parameters) {
    std::vector<std::vector<QuantityValue>> values{base};
    nlohmann::json runs = nlohmann::json::array({baseline->label});
    for (const auto& r : data)
      if (at_input_grid(r) && p.varies_alone(r.settings, baseline->settings)) {
        values.push_back(dambreak_quantities(r, experiment));
        runs.push_back(r.label);
      }
    record["parameters"][p.name] = {{"description", p.description}, {"runs", runs}};
    if (values.size() >= 2) groups.emplace_back(&p, std::move(values));
  }
  if (groups.empty()) {
    record["note"] = "no sensitivity run of the gate speed or of c at q = 2, Δ = 0.02 m";
    return u_input;
  }
  nlohmann::json quantities = nlohmann::json::object();
  for (std::size_t k = 0; k < base.size(); ++k) {
    nlohmann::json q = nlohmann::json::object();
    std::vector<double> components;
    for (const auto& [p, values] : groups) {
      std::vector<double> s;
      for (const auto& run : values) s.push_back(run[k].value);
      q[p->name]["values"] = s;
      if (std::all_of(s.begin(), s.end(), [](double x) { return std::isfinite(x); })) {
        components.push_back(standard_uncertainty_from_sensitivity(s));
        q[p->name]["u"] = components.back();
      }
    }
    if (components.size() == groups.size()) {
      u_input[base[k].name] = combine_standard_uncertainties(components);
      q["u_input"] = u_input[base[k].name];
    } else {
      q["u_input"] = nullptr;
      q["note"] = "not given by every sensitivity run";
    }
    quantities[base[k].name] = std::move(q);
  }
  record["quantities"] = std::move(quantities);
  record["measured"] = !u_input.empty();
  return u_input;
}

}  // namespace wcbsmpm::validation
