// wcbsmpm-validate: dam-break run folders → metrics.json, claims.json and claims.md (no physics here).
#include "validation/claims.hpp"
#include "validation/claims_markdown.hpp"
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"
#include "validation/grid_study.hpp"
#include "validation/impact_pressure.hpp"
#include "validation/run_folder.hpp"
#include "wcbsmpm/output.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace v = wcbsmpm::validation;

/// The q and Δ of the sensitivity runs of reports/generate_report.sh, the only ones u_input is measured at.
constexpr int input_study_order = 2;
constexpr double input_study_cell_m = 0.02;
/// Two nominal Δ closer than this (m) are the same grid.
constexpr double same_cell_m = 1e-9;

/// An input parameter of the V&V 20 u_input and how a run varies it alone.
struct InputParameter {
  const char* name;
  const char* description;
  /// Whether run varies this parameter alone against the paper's set-up baseline: the parameter is set
  /// back to the baseline's value and the run must then be the paper's set-up.
  bool (*varies_alone)(v::RunSettings run, const v::RunSettings& baseline);
};

const InputParameter input_parameters[] = {
    {"gate_speed",
     "gate lifting speed: 2.0 m/s (paper) and the other speeds > 0 run (3.46 m/s in the report); the "
     "instantaneous removal (speed 0) is another gate model, not a value of this input",
     [](v::RunSettings run, const v::RunSettings& baseline) {
       if (!run.has_gate || !(run.gate_speed_m_per_s > 0.0) || run.gate_speed_m_per_s == baseline.gate_speed_m_per_s)
         return false;
       run.gate_speed_m_per_s = baseline.gate_speed_m_per_s;
       return run.is_paper_setup();
     }},
    {"sound_speed",
     "numerical sound speed c: 100 m/s (paper) and the other values run (50 and 200 m/s in the report, 200 with "
     "Δt = 5e-6 s to keep its CFL number: the Δt goes with c)",
     [](v::RunSettings run, const v::RunSettings& baseline) {
       if (run.sound_speed_m_per_s == baseline.sound_speed_m_per_s) return false;
       run.sound_speed_m_per_s = baseline.sound_speed_m_per_s;
       run.fixed_dt_s = baseline.fixed_dt_s;
       run.cfl = baseline.cfl;
       return run.is_paper_setup();
     }},
};

/// u_input of every SRQ from the sensitivity runs at q = input_study_order, Δ = input_study_cell_m (issue 16):
/// per parameter standard_uncertainty_from_sensitivity over the SRQ's values {baseline, variants} (a uniform
/// distribution over their range), the parameters combined by combine_standard_uncertainties (independent
/// inputs). An SRQ enters the map only if every parameter that has runs gives it on all of them. The record
/// (JSON) names the runs, the values and each parameter's u.
std::map<std::string, double> input_uncertainty(const std::vector<v::RunData>& data, const v::Experiment& experiment,
                                                nlohmann::json& record) {
  const auto at_input_grid = [](const v::RunData& r) {
    return r.status == "completed" && r.settings.order == input_study_order &&
           std::abs(r.settings.cell_m - input_study_cell_m) < same_cell_m;
  };
  const v::RunData* baseline = nullptr;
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
  const std::vector<v::QuantityValue> base = v::dambreak_quantities(*baseline, experiment);
  // Per parameter: the SRQ values of the baseline, then of each variant.
  std::vector<std::pair<const InputParameter*, std::vector<std::vector<v::QuantityValue>>>> groups;
  for (const InputParameter& p : input_parameters) {
    std::vector<std::vector<v::QuantityValue>> values{base};
    nlohmann::json runs = nlohmann::json::array({baseline->label});
    for (const auto& r : data)
      if (at_input_grid(r) && p.varies_alone(r.settings, baseline->settings)) {
        values.push_back(v::dambreak_quantities(r, experiment));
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
        components.push_back(v::standard_uncertainty_from_sensitivity(s));
        q[p->name]["u"] = components.back();
      }
    }
    if (components.size() == groups.size()) {
      u_input[base[k].name] = v::combine_standard_uncertainties(components);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Validate WC-BSMPM dam-break runs against the digitised Lobovský et al. (2014) H = 300 mm curves.\n"
      "Each RUN folder holds probes.csv and manifest.json of `wcbsmpm run`; the order q and Δ are read from\n"
      "the manifest's resolved case. Writes OUT/metrics.json (every named metric of every run and the\n"
      "ETSIN 01/02 scatter), OUT/claims.json (verdicts of the paper's claims C1-C7) and OUT/claims.md.\n"
      "With --grid-study also OUT/grid_study.json and OUT/grid_study.md (the grid study, see that option).\n"
      "Exit status 0 when the files were written (whatever the verdicts), 1 on bad input.",
      "wcbsmpm-validate"};
  std::vector<std::string> runs;
  std::string out_dir;
  std::string reference_dir = WCBSMPM_REFERENCE_DIR;
  bool quiet = false;
  bool grid_study = false;
  app.add_option("runs", runs, "run folders (probes.csv + manifest.json)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("--reference", reference_dir, "the repository's reference_data/ folder")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  app.add_flag("--quiet", quiet, "print nothing on success");
  app.add_flag("--grid-study", grid_study,
               "also write OUT/grid_study.json and OUT/grid_study.md: per order q with runs of the paper's set-up "
               "at ≥ 3 cell sizes, each system response quantity's grid convergence (Celik et al. 2008 GCI; "
               "Eça & Hoekstra 2014 from 4 grids) and the V&V 20 comparison at the finest grid (u_input from the "
               "sensitivity runs at q = 2, Δ = 0.02 m that vary the gate speed or c alone, applied to every order; "
               "without them 0, flagged). Runs of one order at different cell sizes are accepted as without "
               "this option; two runs of the paper's set-up with the same q and cell size are refused. The claims "
               "ledger is unchanged: C1 and C2 count at the paper's 0.02 m (other cell sizes reported only), "
               "C3, C4 and C7 are judged per cell size");
  CLI11_PARSE(app, argc, argv);

  try {
    const v::MetricDefinitions definitions;
    const v::Experiment experiment = v::load_experiment(reference_dir);
    std::vector<v::RunData> data;
    std::vector<v::RunMetrics> metrics;
    for (const auto& r : runs) {
      data.push_back(v::load_run(r));
      metrics.push_back(v::compute_run_metrics(data.back(), experiment, definitions));
    }
    const auto scatter = v::compute_scatter(experiment, definitions);
    // The tank of the shipped case; runs of other geometries would need their own experiment.
    const v::ExperimentalArrival arrival =
        v::experimental_front_arrival(experiment.front, data.front().settings.wall_l_star());
    const auto claims = v::evaluate_claims(data, metrics);
    std::optional<v::DambreakGridStudy> study;
    nlohmann::json input_record;
    if (grid_study) {
      v::GridStudyOptions options;
      options.u_input = input_uncertainty(data, experiment, input_record);
      study = v::dambreak_grid_study(data, experiment, options);
    }

    nlohmann::json m;
    m["tool"] = "wcbsmpm-validate";
    m["reference_dir"] = reference_dir;
    m["definitions"] = v::to_json(definitions);
    m["experiment"]["front_arrival"] = v::to_json(arrival);
    for (const auto& [g, s] : scatter) m["experiment"]["scatter_etsin01_minus_etsin02"][g] = v::to_json(s);
    m["runs"] = nlohmann::json::array();
    for (const auto& r : metrics) m["runs"].push_back(v::to_json(r));
    nlohmann::json c;
    c["tool"] = "wcbsmpm-validate";
    c["runs"] = runs;
    c["claims"] = v::to_json(claims);

    fs::create_directories(out_dir);
    wcbsmpm::write_file_atomically(fs::path(out_dir) / "metrics.json", m.dump(2) + "\n");
    wcbsmpm::write_file_atomically(fs::path(out_dir) / "claims.json", c.dump(2) + "\n");
    wcbsmpm::write_file_atomically(fs::path(out_dir) / "claims.md", v::claims_markdown(claims, metrics, scatter, arrival));
    if (study) {
      nlohmann::json g = v::to_json(*study);
      g["tool"] = "wcbsmpm-validate --grid-study";
      g["u_input"] = input_record;
      g["reference_dir"] = reference_dir;
      wcbsmpm::write_file_atomically(fs::path(out_dir) / "grid_study.json", g.dump(2) + "\n");
      wcbsmpm::write_file_atomically(fs::path(out_dir) / "grid_study.md", v::grid_study_markdown(*study));
    }
    // The wall pressure sensors of the runs that have them (issue 18): impact_pressure.json and .md.
    std::vector<v::ImpactRow> impacts;
    const std::string reference_pressure = reference_dir + "/lobovsky2014_h300";
    const auto band = wcbsmpm::verification::read_pressure_band(reference_pressure + "/pressure_S2_percentiles.csv");
    const auto peaks = v::read_peak_percentiles(reference_pressure + "/pressure_peak_percentiles.csv");
    for (const auto& r : data) {
      const v::PressureRecord record = v::load_pressure_record(r.folder);
      if (record.t_star.empty()) continue;
      const auto wall = r.gauges.find(v::ImpactDefinitions{}.wall_gauge);
      const std::vector<double> none;
      v::ImpactRow row{r.label, r.settings.order, r.settings.cell_m, {}};
      row.metrics = v::impact_metrics(record, r.settings.cell_m, r.settings.h0_m, r.settings.gravity_m_per_s2,
                                      r.settings.rho0_kg_per_m3, wall != r.gauges.end() ? wall->second.t_star : none,
                                      wall != r.gauges.end() ? wall->second.value : none, band, peaks);
      impacts.push_back(std::move(row));
    }
    if (!impacts.empty()) {
      nlohmann::json p;
      p["tool"] = "wcbsmpm-validate";
      for (const auto& row : impacts)
        p["runs"].push_back({{"label", row.label}, {"order", row.order}, {"cell_m", row.cell_m},
                             {"impact", v::to_json(row.metrics)}});
      wcbsmpm::write_file_atomically(fs::path(out_dir) / "impact_pressure.json", p.dump(2) + "\n");
      wcbsmpm::write_file_atomically(fs::path(out_dir) / "impact_pressure.md", v::impact_markdown(impacts));
    }
    if (!quiet)
      for (const auto& cl : claims) fmt::print("{} {}: {}\n", cl.id, v::to_string(cl.verdict), cl.summary);
    if (study && !quiet)
      fmt::print("grid study: {} order{} with ≥ 3 cell sizes → {}\n", study->orders.size(),
                 study->orders.size() == 1 ? "" : "s", (fs::path(out_dir) / "grid_study.md").string());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
