// Implementation of markdown_report.hpp.
#include "report/markdown_report.hpp"

#include "report/convergence_results.hpp"
#include "report/impact_pressure_section.hpp"
#include "report/roofline_section.hpp"
#include "report/text_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace wcbsmpm::report {

using nlohmann::json;

namespace {

/// The grid-study section: its text, then per order the GCI table and the V&V 20 table.
std::string grid_study_markdown(const json& g) {
  std::string s = "\n## Solution verification: grid convergence of the dam break\n\n";
  if (g["status"] != "measured") return s + "Not measured: " + g.value("why", std::string("?")) + ".\n";
  for (const auto& p : g["text"]) s += p.get<std::string>() + "\n\n";
  s += "The tables as `wcbsmpm-validate --grid-study` wrote them: `validation/grid_study.md`" +
       std::string(g["not_given"].empty() ? "" : " (its gauge RMS rows are over the part of the window these short runs cover: not the SRQs)") +
       ".\n";
  for (const auto& o : g["orders"]) {
    const int q = o["order"];
    const bool ls = o["cell_m"].size() >= 4;
    s += fmt::format("\n### q = {}: {} grids, u_num from {}\n\n| SRQ | unit |", q, o["cell_m"].size(), o["procedure"].get<std::string>());
    std::string rule = "|---|---|";
    for (auto it = o["cell_m"].rbegin(); it != o["cell_m"].rend(); ++it) {
      s += " Δ = " + num(*it, "{:g}") + " m |";
      rule += "---|";
    }
    s += std::string(" type (3 finest) | p (Celik) |") + (ls ? " p (LS) |" : "") + " extrapolated | U | U/\\|S\\| | note |\n";
    rule += std::string("---|---|") + (ls ? "---|" : "") + "---|---|---|---|\n";
    s += rule;
    for (const auto& e : o["quantities"]) {
      s += fmt::format("| {} | {} |", e["name"].get<std::string>(), e["unit"].get<std::string>());
      for (std::size_t k = e["cell_m"].size(); k-- > 0;)
        s += fmt::format(" {} |", num(e["values"].is_array() ? e["values"][k] : json(nullptr), "{:.4f}"));
      s += fmt::format(" {} | {} |{} {} | {} | {} | {} |\n", e["type"].is_string() ? e["type"].get<std::string>() : "—",
                       num(e["p"], "{:.2f}"), ls ? fmt::format(" {} |", num(e["p_least_squares"], "{:.2f}")) : "", num(e["extrapolated"], "{:.4f}"),
                       num(e["U"], "{:.3g}"), e["U_relative"].is_null() ? "—" : num(100.0 * e["U_relative"].get<double>(), "{:.3g} %"),
                       md_cell(e["note"].get<std::string>()));
    }
    s += fmt::format("\nV&V 20 at Δ = {} m (q = {}):\n\n| SRQ | S | D | E | u_num | u_input | u_D | u_val | \\|E\\|/u_val | verdict | flags |\n"
                     "|---|---|---|---|---|---|---|---|---|---|---|\n",
                     num(o["cell_m"][0], "{:g}"), q);
    for (const auto& e : o["quantities"]) {
      const json& v = e["vv20"];
      if (!e["given"].get<bool>()) continue;  // listed as not given above
      if (!v.is_object()) {
        s += fmt::format("| {} | | | | | | | | | no comparison | {} |\n", e["name"].get<std::string>(),
                         md_cell(e["vv20_missing"].get<std::string>()));
        continue;
      }
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", e["name"].get<std::string>(), num(v["S"], "{:.4f}"),
                       num(v["D"], "{:.4f}"), num(v["E"], "{:+.4f}"), num(v["u_num"], "{:.3g}"), num(v["u_input"], "{:.3g}"),
                       num(v["u_D"], "{:.3g}"), num(v["u_val"], "{:.3g}"), num(v["abs_E_over_u_val"], "{:.2f}"),
                       e["model_error"].get<bool>() ? "**model-error finding**" : md_cell(v["verdict"].get<std::string>()),
                       md_cell(v["flags"].get<std::string>()));
    }
  }
  if (!g["skipped"].empty()) s += fmt::format("\n{} runs not in the study (listed in `metrics.json`, `grid_study.skipped`).\n", g["skipped"].size());
  return s;
}

/// The impact-pressure section: its text, the peaks per sensor against Table 2, the impact time, impulse and late
/// check per run, the convergence over Δ, and the figure.
std::string impact_pressure_markdown(const json& d) {
  const json& p = d["impact_pressure"];
  std::string s = "\n## Impact pressure on the downstream wall (S1–S4)\n\n";
  if (p["status"] != "measured") return s + "Not measured: " + p.value("why", std::string("?")) + ".\n";
  for (const auto& t : p["text"]) s += t.get<std::string>() + "\n\n";
  const char* sensors[] = {"S1", "S2", "S3", "S4"};
  const json& t2 = p["reference"]["table2_p_star"];
  const std::vector<std::string> labels = impact_run_labels(p);
  s += "First-impact peaks P*, raw / filtered (*above*: over Table 2's 97.5 %):\n\n| run | q | Δ (m) |";
  for (const char* n : sensors) s += fmt::format(" {} raw / filtered |", n);
  s += "\n|---|---|---|---|---|---|---|\n| Table 2: median [2.5 %, 97.5 %] | | |";
  for (const char* n : sensors)
    s += t2.contains(n) ? fmt::format(" {} [{}, {}] |", num(t2[n]["median"], "{:.2f}"), num(t2[n]["p2_5"], "{:.2f}"),
                                      num(t2[n]["p97_5"], "{:.2f}"))
                        : " — |";
  s += "\n";
  for (const auto& label : labels) {
    const json& r = p["runs"][label];
    const json& m = r["impact"];
    s += fmt::format("| {} | {} | {:g} |", label, r["order"].get<int>(), r["cell_m"].get<double>());
    if (!m.value("present", false)) {
      s += " no pressure.csv | | | |\n";
      continue;
    }
    for (const char* n : sensors) {
      const json& x = m["sensors"][n];
      const double f = number_or_nan(x["peak_filtered_p_star"]);
      const bool above = t2.contains(n) && std::isfinite(f) && f > t2[n]["p97_5"].get<double>();
      s += fmt::format(" {} / {}{} |", num(x["peak_raw_p_star"], "{:.2f}"), num(f, "{:.2f}"), above ? " *above*" : "");
    }
    s += "\n";
  }
  s += "\n| run | T_imp (experiment) | S2 impulse (Pa s) | median curve's | ratio | late S1 (Pa) | ρ0 g (h − z_S1) (Pa) | ratio |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const auto& label : labels) {
    const json& r = p["runs"][label];
    const json& m = r["impact"];
    if (!m.value("present", false)) continue;
    s += fmt::format("| {} | {} ({}–{}) | {} | {} | {} | {} | {} | {} |\n", label, num(m["impact_t_star"], "{:.3f}"),
                     num(m["band_impact_t_star"][0], "{:.3f}"), num(m["band_impact_t_star"][1], "{:.3f}"),
                     num(m["sensors"]["S2"]["impulse_pa_s"], "{:.0f}"), num(m["band_median_impulse_pa_s"], "{:.0f}"),
                     num(r["s2"]["impulse_over_median"], "{:.2f}"), num(m["late_s1"]["pa"], "{:.0f}"),
                     num(m["late_s1"]["hydrostatic_pa"], "{:.0f}"), num(m["late_s1"]["ratio"], "{:.2f}"));
  }
  s += "\nConvergence of S2 over Δ:\n\n| q | Δ (m) | peak raw | peak filtered | impulse (Pa s) | impulse ÷ median curve's |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& o : p["convergence"])
    for (const auto& r : o["rows"])
      s += fmt::format("| {} | {:g} | {} | {} | {} | {} |\n", o["order"].get<int>(), r["cell_m"].get<double>(),
                       num(r["s2_peak_raw_p_star"], "{:.2f}"), num(r["s2_peak_filtered_p_star"], "{:.2f}"),
                       num(r["s2_impulse_pa_s"], "{:.0f}"), num(r["s2_impulse_over_median"], "{:.2f}"));
  s += "\nThe S2 history windows and the raw tables: `validation/impact_pressure.md`.\n";
  for (const auto& f : d["figures"])
    if (f["stem"].get<std::string>().rfind("fig_pressure_s2", 0) == 0 && f["png"].is_string())
      s += fmt::format("\n![{0}]({1})\n\n*{0}.* {2}\n", f["title"].get<std::string>(), f["png"].get<std::string>(),
                       f["caption"].get<std::string>());
  return s;
}

}  // namespace

std::string render_markdown(const json& d) {
  std::string s = fmt::format("# {}\n\n", d["title"].get<std::string>());
  const json& g = d["generated"];
  s += fmt::format("Generated {} by `{}` ({} mode{}). Full page: `index.html`; every number: `metrics.json`.\n\n",
                   g["utc"].get<std::string>(), g["command"].get<std::string>(), g["mode"].get<std::string>(),
                   g["elapsed_s"].is_null() ? "" : fmt::format(", {:.0f} s", g["elapsed_s"].get<double>()));
  const json& c = d["verdict_counts"];
  s += fmt::format("**Claims: {} PASS, {} FAIL, {} INCONCLUSIVE.**{}\n\n", c["PASS"].get<int>(), c["FAIL"].get<int>(),
                   c["INCONCLUSIVE"].get<int>(),
                   g["mode"] == "quick" ? " Quick mode (Δ = 0.04 m; the grid study at Δ = 0.06, 0.03, 0.015 m on runs to T* = 2.86): the claims are judged at Δ = 0.02 m, run the full report." : "");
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
      s += fmt::format("| {} {} | **{}** | {}{} |\n", cl["id"].get<std::string>(), md_cell(cl["statement"]),
                       cl["verdict"].get<std::string>(), md_cell(cl["summary"]),
                       is_reduced(d["convergence"]) ? " (judged on the reduced convergence study: see Convergence)" : "");
  s += "\n## Where the solver and the paper or the experiment disagree\n\n";
  for (const auto& f : d["findings"]) s += "* " + f.get<std::string>() + "\n";
  if (d["findings"].empty()) s += "* nothing: every claim and check holds\n";

  s += "\n## Runs against the experiment\n\nEach value by the paper's rule / the robust rule (the depth front, the volume depth "
       "at the gauges; README, \"Measurement rules\").\n\n| run | front L* RMS | arrival error (T*) | gauge score (pre-reflection "
       "H* RMS) | ms/step |\n|---|---|---|---|---|\n";
  for (const auto& r : d["validation"]["runs"]) {
    const bool robust = r.contains("robust_rules") && r["robust_rules"].is_object();
    const json none = nullptr;
    const json& b = robust ? r["robust_rules"] : none;
    auto both = [robust](const json& paper, const json& rule, const char* spec) {
      return num(paper, spec) + (robust ? " / " + num(rule, spec) : "");
    };
    s += fmt::format("| {} | {} | {} | {} | {} |\n", r["label"].get<std::string>(),
                     both(r["front"]["window"]["rms"], robust ? b["front"]["window"]["rms"] : none, "{:.4f}"),
                     both(r["front"]["arrival_error"], robust ? b["front"]["arrival_error"] : none, "{:+.3f}"),
                     both(r["gauge_score"], robust ? b["gauge_score"] : none, "{:.4f}"),
                     num(r["cost"]["ms_per_step"], "{:.3f}"));
  }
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
    if (d["convergence"]["main_job"].is_object())
      s += d["convergence"]["main_job"]["description"].get<std::string>() + "\n\n";
    s += "| study | quantity | levels | finest error | least-squares order |\n|---|---|---|---|---|\n";
    for (const auto& t : d["convergence"]["tables"])
      s += fmt::format("| {} | {} | {} | {} | {} |\n", t["study"].get<std::string>(), t["quantity"].get<std::string>(), t["h"].size(),
                       num(t["error"].back(), "{:.3e}"), num(t["order"], "{:.2f}"));
  }
  s += grid_study_markdown(d["grid_study"]);
  s += impact_pressure_markdown(d);
  s += "\n## Cost (ms per step) against the paper's Table 1\n\n";
  if (d["cost"]["rows"].empty()) {
    s += "Not measured.\n";
  } else {
    s += "ms/step: the median over the timing windows; in brackets the windows' interval that covers the median of their "
         "distribution with probability ≥ 95 % (their range when fewer than 6; bench.csv `ms_per_step_low`, "
         "`ms_per_step_high`), with which C5 judges a ratio near its band's edge.\n\n";
    s += "| dim | Δ (m) | q | threads | ms/step | paper ms/step | paper ÷ this | run |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : d["cost"]["rows"]) {
      const std::string interval = ms_interval_text(r);
      s += fmt::format("| {}D | {:g} | {} | {} | {}{} | {} | {} | {} |\n", r["dim"].get<int>(), r["cell_m"].get<double>(), r["order"].get<int>(),
                       r["threads"].get<int>(), num(r["ms_per_step"], "{:.4f}"), interval.empty() ? "" : " (" + interval + ")",
                       num(r["paper_ms"], "{:.3f}"), num(r["paper_over_this"], "{:.1f}"), md_cell(bench_run_status(r)));
    }
  }
  s += roofline_markdown(d);
  return s;
}

}  // namespace wcbsmpm::report
