// Implementation of markdown_report.hpp.
#include "report/markdown_report.hpp"

#include "report/text_format.hpp"

#include <fmt/format.h>

namespace wcbsmpm::report {

using nlohmann::json;

std::string render_markdown(const json& d) {
  std::string s = fmt::format("# {}\n\n", d["title"].get<std::string>());
  const json& g = d["generated"];
  s += fmt::format("Generated {} by `{}` ({} mode{}). Full page: `index.html`; every number: `metrics.json`.\n\n",
                   g["utc"].get<std::string>(), g["command"].get<std::string>(), g["mode"].get<std::string>(),
                   g["elapsed_s"].is_null() ? "" : fmt::format(", {:.0f} s", g["elapsed_s"].get<double>()));
  const json& c = d["verdict_counts"];
  s += fmt::format("**Claims: {} PASS, {} FAIL, {} INCONCLUSIVE.**{}\n\n", c["PASS"].get<int>(), c["FAIL"].get<int>(),
                   c["INCONCLUSIVE"].get<int>(),
                   g["mode"] == "quick" ? " Quick mode (Δ = 0.04 m): the claims are judged at Δ = 0.02 m, run the full report." : "");
  s += "## Claims ledger\n\n| claim | verdict | numbers |\n|---|---|---|\n";
  for (const auto& cl : d["claims"])
  {
    std::string numbers;
    for (const auto& n : cl["ledger_numbers"]) numbers += (numbers.empty() ? "" : "<br>") + md_cell(n);
    s += fmt::format("| {} {} | **{}** | {} |\n", cl["id"].get<std::string>(), md_cell(cl["statement"]), cl["verdict"].get<std::string>(),
                     numbers.empty() ? md_cell(cl["summary"]) : numbers);
  }
  if (d["literature_claims"].is_array())
    for (const auto& cl : d["literature_claims"])
      s += fmt::format("| {} {} | **{}** | {} |\n", cl["id"].get<std::string>(), md_cell(cl["statement"]),
                       cl["verdict"].get<std::string>(), md_cell(cl["summary"]));
  s += "\n## Where the solver and the paper or the experiment disagree\n\n";
  for (const auto& f : d["findings"]) s += "* " + f.get<std::string>() + "\n";
  if (d["findings"].empty()) s += "* nothing: every claim and check holds\n";

  s += "\n## Runs against the experiment\n\n| run | front L* RMS | arrival error (T*) | gauge score (pre-reflection H* RMS) | ms/step |\n|---|---|---|---|---|\n";
  for (const auto& r : d["validation"]["runs"])
    s += fmt::format("| {} | {} | {} | {} | {} |\n", r["label"].get<std::string>(), num(r["front"]["window"]["rms"], "{:.4f}"),
                     num(r["front"]["arrival_error"], "{:+.3f}"), num(r["gauge_score"], "{:.4f}"), num(r["cost"]["ms_per_step"], "{:.3f}"));
  int failed = 0, judged = 0;
  for (const auto& t : d["tolerance_checks"])
    if (t["judged"].get<bool>()) {
      ++judged;
      if (t["verdict"] == "FAIL") ++failed;
    }
  s += fmt::format("\nTolerance checks at Δ = {:g} m: {} of {} pass", d["tolerance_checks_judged_cell_m"].get<double>(), judged - failed, judged);
  s += judged == 0 ? " (no run at that Δ in this mode).\n" : ".\n";

  s += "\n## Convergence\n\n";
  if (d["convergence"]["tables"].empty()) {
    s += "Not yet measured (run `ctest -L convergence`).\n";
  } else {
    s += "| study | quantity | levels | finest error | least-squares order |\n|---|---|---|---|---|\n";
    for (const auto& t : d["convergence"]["tables"])
      s += fmt::format("| {} | {} | {} | {} | {} |\n", t["study"].get<std::string>(), t["quantity"].get<std::string>(), t["h"].size(),
                       num(t["error"].back(), "{:.3e}"), num(t["order"], "{:.2f}"));
  }
  s += "\n## Cost (ms per step) against the paper's Table 1\n\n";
  if (d["cost"]["rows"].empty()) {
    s += "Not measured.\n";
  } else {
    s += "| dim | Δ (m) | q | threads | ms/step | paper ms/step | paper ÷ this | run |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : d["cost"]["rows"])
      s += fmt::format("| {}D | {:g} | {} | {} | {} | {} | {} | {} |\n", r["dim"].get<int>(), r["cell_m"].get<double>(), r["order"].get<int>(),
                       r["threads"].get<int>(), num(r["ms_per_step"], "{:.4f}"), num(r["paper_ms"], "{:.3f}"), num(r["paper_over_this"], "{:.1f}"),
                       md_cell(bench_run_status(r)));
  }
  return s;
}

}  // namespace wcbsmpm::report
