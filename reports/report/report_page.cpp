// Implementation of report_page.hpp: the main part here, the sections from their own files.
#include "report/report_page.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "report/appendices.hpp"
#include "report/claims_summary.hpp"
#include "report/grid_study_section.hpp"
#include "report/impact_pressure_section.hpp"
#include "report/peer_section.hpp"
#include "report/text_format.hpp"

namespace wcbsmpm::report {
namespace {

using nlohmann::json;

const json* figure(const json& d, const std::string& stem) {
  for (const auto& f : d["figures"])
    if (f["stem"] == stem) return &f;
  return nullptr;
}

/// Figs. 4 and 5 at the paper's Δ and at the finest Δ; the stems shown (the appendix shows the others).
std::string main_figures(const json& d, std::vector<std::string>& shown) {
  std::vector<double> cells;
  for (const auto& c : d["setup"]["cells_m"]) cells.push_back(c.get<double>());
  double finest = INFINITY;
  for (double c : cells) finest = std::min(finest, c);
  std::string s;
  bool paper = false;
  for (double c : cells) paper = paper || std::abs(c - paper_cell_m) < 1e-9;
  std::vector<std::pair<double, std::string>> grids;
  if (paper)
    grids.emplace_back(paper_cell_m, "the paper's grid");
  else
    s += fmt::format("No run at the paper's Δ = {:g} m in this report.\n\n", paper_cell_m);
  if (std::isfinite(finest) && std::abs(finest - paper_cell_m) > 1e-9) grids.emplace_back(finest, "the finest grid");
  for (const auto& [cell, name] : grids) {
    s += fmt::format("### At {}, Δ = {:g} m\n\n", name, cell);
    for (const char* prefix : {"fig4_front_d", "fig5_gauges_d"}) {
      const std::string stem = fmt::format("{}{:g}", prefix, cell);
      if (const json* f = figure(d, stem); f != nullptr) {
        s += figure_markdown(*f) + "\n";
        shown.push_back(stem);
      } else {
        s += fmt::format("(no {} figure at this Δ)\n\n", prefix[3] == '4' ? "Fig. 4" : "Fig. 5");
      }
    }
  }
  return s;
}

}  // namespace

std::string report_markdown(const json& d) {
  const json& g = d["generated"];
  std::string s = fmt::format("# {}\n\n", md_text(d["title"].get<std::string>()));
  s += fmt::format("**Paper under test:** {}  \n**Experiment:** {}\n\n", md_text(paper_citation),
                   md_text(experiment_citation));
  s += fmt::format("Generated {} by `{}` ({} mode{}). Every number: [metrics.json](metrics.json).\n\n",
                   g["utc"].get<std::string>(), g["command"].get<std::string>(), g["mode"].get<std::string>(),
                   g["elapsed_s"].is_null() ? "" : fmt::format(", {:.0f} s", g["elapsed_s"].get<double>()));
  s += "## The answer\n\n" + answer_markdown(d) + "\n" + claims_table_markdown(d);
  std::vector<std::string> shown;
  s += "\n## Surge front and water levels against the experiment\n\n" + main_figures(d, shown);
  s += impact_pressure_markdown(d, "## Impact pressure on the downstream wall (S1–S4)");
  s += "\n## Findings\n\n";
  for (const auto& f : d["findings"]) s += "* " + md_text(f.get<std::string>()) + "\n";
  if (d["findings"].empty()) s += "* Every claim holds at both grids.\n";
  const bool peers = d.contains("peers") && !d["peers"].is_null();
  s += fmt::format("\nAppendices: A. checks of the claims · B. grid study · C. runs against the experiment · D. impact "
                   "pressure · E. sensitivity · F. convergence · G. cost and roofline · H. set-up · I. manifests and "
                   "reproduction{}.\n",
                   peers ? " · J. another solver judged the same way" : "");

  s += fmt::format("\n{} Checks of the claims, per run and grid\n", first_appendix_heading);
  s += claim_checks_markdown(d);
  s += grid_study_markdown(d, "## Appendix B. Grid study of the dam break (solution verification)");
  s += runs_appendix(d, "## Appendix C. Runs against the experiment", shown);
  s += impact_pressure_appendix_markdown(d, "## Appendix D. Impact pressure: definitions and tables");
  s += sensitivity_appendix(d, "## Appendix E. Sensitivity to the modelling choices");
  s += convergence_appendix(d, "## Appendix F. Convergence on problems with exact solutions");
  s += cost_appendix(d, "## Appendix G. Cost against the paper's Table 1");
  s += setup_appendix(d, "## Appendix H. Set-up, modelling choices and measurement rules");
  s += manifests_appendix(d, "## Appendix I. Run manifests, reproduction and dependency versions");
  s += peer_markdown(d);
  return s;
}

}  // namespace wcbsmpm::report
