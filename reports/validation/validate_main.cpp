// wcbsmpm-validate: dam-break run folders → metrics.json, claims.json and claims.md (no physics here).
#include "validation/claims.hpp"
#include "validation/claims_markdown.hpp"
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"
#include "validation/grid_study.hpp"
#include "validation/impact_pressure.hpp"
#include "validation/input_uncertainty.hpp"
#include "validation/run_folder.hpp"
#include "wcbsmpm/output.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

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

/// The reference_data/ folder read by default: the source tree's, else the installed one beside the binary
/// (<prefix>/bin/wcbsmpm-validate → <prefix>/share/wcbsmpm/reference_data).
std::string default_reference_dir(const char* argv0) {
  if (fs::is_directory(WCBSMPM_REFERENCE_DIR)) return WCBSMPM_REFERENCE_DIR;
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  const fs::path installed = (ec ? fs::path(argv0) : exe).parent_path() / WCBSMPM_INSTALLED_REFERENCE_DIR;
  return fs::is_directory(installed) ? fs::weakly_canonical(installed).string() : std::string(WCBSMPM_REFERENCE_DIR);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Validate dam-break runs of any solver against the digitised Lobovský et al. (2014) H = 300 mm curves.\n"
      "Each RUN folder is of the run format dambreak-run/1 (docs/run_format.md): probes.csv (T_star, L_star,\n"
      "optional H_H1..H_H4, P_S1..P_S4 in Pa) and run.json (solver, case, dimension, resolution_m, series).\n"
      "A `wcbsmpm run` folder is one too; its manifest.json adds the resolved case (order q, Δ, gate, c, ...).\n"
      "Writes OUT/metrics.json (every named metric of every run and the ETSIN 01/02 scatter), OUT/claims.json\n"
      "(per solver the verdicts of the paper's claims: C1-C7 for runs that state a B-spline order, C1 and C2\n"
      "for any other solver) and OUT/claims.md.\n"
      "Every verdict compares a difference E with its combined standard uncertainty u at k = 2: PASS beyond\n"
      "k u, FAIL contradicted beyond k u, INCONCLUSIVE within (cannot tell at this resolution). u_num comes\n"
      "from the grid study of the runs given (a series needs runs at >= 3 resolutions; without it every\n"
      "comparison with the experiment is INCONCLUSIVE), u_input from the sensitivity runs at q = 2,\n"
      "Δ = 0.02 m, u_D from the experiment. Each claim is judged at every Δ; its verdict is the one at the\n"
      "paper's Δ = 0.02 m, given beside the one at the finest Δ.\n"
      "With --grid-study also OUT/grid_study.json and OUT/grid_study.md (the grid study, see that option).\n"
      "Exit status 0 when the files were written (whatever the verdicts), 1 on bad input (one line on stderr\n"
      "naming the file and the key, row or column; no output file is written then).",
      "wcbsmpm-validate"};
  std::vector<std::string> runs;
  std::string out_dir;
  std::string reference_dir = default_reference_dir(argv[0]);
  bool quiet = false;
  bool grid_study = false;
  app.add_option("runs", runs, "run folders (probes.csv + run.json, or a wcbsmpm run folder)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", out_dir, "output folder (created if missing)")->required();
  app.add_option("--reference", reference_dir, "the repository's reference_data/ folder")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  app.add_flag("--quiet", quiet, "print nothing on success");
  app.add_flag("--grid-study", grid_study,
               "also write OUT/grid_study.json and OUT/grid_study.md: per refinement series (run.json \"series\"; "
               "wcbsmpm: per order q, runs of the paper's set-up) with ≥ 3 resolutions (run.json \"resolution_m\"), "
               "each system response quantity's grid convergence (Celik et al. 2008 GCI; "
               "Eça & Hoekstra 2014 from 4 grids) and the V&V 20 comparison at the finest grid (u_input from the "
               "sensitivity runs at q = 2, Δ = 0.02 m that vary the gate speed or c alone, applied to every order; "
               "without them 0, flagged). Runs of one order at different cell sizes are accepted as without "
               "this option; two runs of one series at the same resolution are refused. The claims use "
               "the same study whether or not this option is given");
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
    // The grid study gives the claims their numerical uncertainties (and D, u_D of each SRQ); it is computed
    // whenever the runs allow one (an order at >= 3 cell sizes) and written with --grid-study.
    v::GridStudyOptions options;
    nlohmann::json input_record;
    options.u_input = v::input_uncertainty(data, experiment, input_record);
    const v::DambreakGridStudy study = v::dambreak_grid_study(data, experiment, options);
    // The claims per solver: wcbsmpm's first, then the others by name. "claims" in claims.json is wcbsmpm's (or,
    // without wcbsmpm runs, the first solver's); "solvers" lists every solver's.
    std::map<std::pair<bool, std::string>, std::pair<std::vector<v::RunData>, std::vector<v::RunMetrics>>> by_solver;
    for (std::size_t i = 0; i < data.size(); ++i) {
      auto& group = by_solver[{!data[i].settings.native, data[i].settings.solver}];
      group.first.push_back(data[i]);
      group.second.push_back(metrics[i]);
    }
    std::vector<std::pair<std::string, std::vector<v::Claim>>> solver_claims;
    for (const auto& [key, group] : by_solver)
      solver_claims.emplace_back(key.second, v::evaluate_claims(group.first, group.second, {&study, options.u_input}));
    const std::vector<v::Claim>& claims = solver_claims.front().second;

    nlohmann::json m;
    m["tool"] = "wcbsmpm-validate";
    m["reference_dir"] = reference_dir;
    m["definitions"] = v::to_json(definitions);
    m["experiment"]["front_arrival"] = v::to_json(arrival);
    for (const auto& [g, s] : scatter) m["experiment"]["scatter_etsin01_minus_etsin02"][g] = v::to_json(s);
    // "runs": wcbsmpm's; "peer_runs": every other solver's (the same fields, with "solver" and "series").
    m["runs"] = nlohmann::json::array();
    m["peer_runs"] = nlohmann::json::array();
    for (const auto& r : metrics) m[r.settings.native ? "runs" : "peer_runs"].push_back(v::to_json(r));
    nlohmann::json c;
    c["tool"] = "wcbsmpm-validate";
    c["runs"] = runs;
    c["claims"] = v::to_json(claims);
    c["solver"] = solver_claims.front().first;
    c["solvers"] = nlohmann::json::array();
    for (const auto& [solver, list] : solver_claims)
      c["solvers"].push_back({{"solver", solver}, {"claims", v::to_json(list)}});

    // Every file is formed before the first is written: bad input leaves OUT as it was.
    std::vector<std::pair<std::string, std::string>> files;
    files.emplace_back("metrics.json", m.dump(2) + "\n");
    files.emplace_back("claims.json", c.dump(2) + "\n");
    std::string claims_md = v::claims_markdown(claims, metrics, scatter, arrival);
    for (std::size_t i = 1; i < solver_claims.size(); ++i)
      claims_md += v::solver_claims_markdown(solver_claims[i].first, solver_claims[i].second);
    files.emplace_back("claims.md", claims_md);
    if (grid_study) {
      nlohmann::json g = v::to_json(study);
      g["tool"] = "wcbsmpm-validate --grid-study";
      g["u_input"] = input_record;
      g["reference_dir"] = reference_dir;
      files.emplace_back("grid_study.json", g.dump(2) + "\n");
      files.emplace_back("grid_study.md", v::grid_study_markdown(study));
    }
    // The wall pressure sensors of the runs that have them: impact_pressure.json and .md.
    std::vector<v::ImpactRow> impacts;
    const std::string reference_pressure = reference_dir + "/lobovsky2014_h300";
    const auto band = wcbsmpm::tables::read_pressure_band(reference_pressure + "/pressure_S2_percentiles.csv");
    const auto peaks = v::read_peak_percentiles(reference_pressure + "/pressure_peak_percentiles.csv");
    for (const auto& r : data) {
      const v::PressureRecord record = v::pressure_record(r);
      if (record.t_star.empty()) continue;
      const auto wall = r.gauges.find(v::ImpactDefinitions{}.wall_gauge);
      const std::vector<double> none;
      v::ImpactRow row{r.label, r.settings.order, r.settings.cell_m, {}, r.settings.series_name(), r.settings.native};
      row.metrics = v::impact_metrics(record, r.settings.cell_m, r.settings.h0_m, r.settings.gravity_m_per_s2,
                                      r.settings.rho0_kg_per_m3, wall != r.gauges.end() ? wall->second.t_star : none,
                                      wall != r.gauges.end() ? wall->second.value : none, band, peaks);
      impacts.push_back(std::move(row));
    }
    if (!impacts.empty()) {
      nlohmann::json p;
      p["tool"] = "wcbsmpm-validate";
      p["runs"] = nlohmann::json::array();
      p["peer_runs"] = nlohmann::json::array();
      for (const auto& row : impacts)
        p[row.native ? "runs" : "peer_runs"].push_back({{"label", row.label},
                                                        {"order", row.order},
                                                        {"cell_m", row.cell_m},
                                                        {"series", row.series},
                                                        {"impact", v::to_json(row.metrics)}});
      files.emplace_back("impact_pressure.json", p.dump(2) + "\n");
      files.emplace_back("impact_pressure.md", v::impact_markdown(impacts));
    }
    fs::create_directories(out_dir);
    for (const auto& [name, text] : files) wcbsmpm::write_file_atomically(fs::path(out_dir) / name, text);

    if (!quiet)
      for (const auto& [solver, list] : solver_claims)
        for (const auto& cl : list)
          fmt::print("{}{} {}: {}\n", solver_claims.size() > 1 ? solver + " " : "", cl.id, v::to_string(cl.verdict),
                     cl.summary);
    if (grid_study && !quiet)
      fmt::print("grid study: {} series with ≥ 3 resolutions → {}\n", study.orders.size(),
                 (fs::path(out_dir) / "grid_study.md").string());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
