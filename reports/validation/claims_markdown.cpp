// Implementation of claims_markdown.hpp.
#include "validation/claims_markdown.hpp"

#include "validation/markdown_text.hpp"
#include "validation/tolerances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace wcbsmpm::validation {
namespace {

std::string num(double v, const char* spec = "{:.3f}") {
  return std::isnan(v) ? "—" : fmt::format(fmt::runtime(spec), v);
}

/// "a / b" of a gauge's pre-reflection or whole-window RMS against ETSIN 01 / 02.
std::string rms_pair(const std::map<std::string, CurveDifference>& by_series) {
  std::string s;
  for (const char* series : {"etsin01", "etsin02"}) {
    const auto it = by_series.find(series);
    if (it == by_series.end()) continue;
    if (!s.empty()) s += " / ";
    s += num(it->second.rms);
  }
  return s;
}

/// The claims' table and one section per claim, headings at `level` ("##" or "###"). Scopes and details carry
/// series and solver names from run.json: escaped, they are data.
void claim_sections(std::back_insert_iterator<std::string> out, const std::vector<Claim>& claims, const char* level) {
  fmt::format_to(out, "| claim | verdict (paper's Δ) | summary |\n|---|---|---|\n");
  for (const auto& c : claims)
    fmt::format_to(out, "| {} | **{}** | {} |\n", c.id, to_string(c.verdict), md_cell(md_text(c.summary)));
  fmt::format_to(out, "\n");
  for (const auto& c : claims) {
    fmt::format_to(out, "{} {} — {}\n\n{}\n\n*Read as:* {}\n\n", level, c.id, to_string(c.verdict), md_text(c.statement),
                   md_text(c.reading));
    for (const auto& k : c.checks)
      fmt::format_to(out, "* {} — **{}**{}: {}\n", md_text(k.scope), to_string(k.verdict),
                     k.counts ? "" : " (reported only)", md_text(k.detail));
    fmt::format_to(out, "\n");
  }
}

}  // namespace

std::string solver_claims_markdown(const std::string& solver, const std::vector<Claim>& claims) {
  std::string md;
  auto out = std::back_inserter(md);
  fmt::format_to(out, "## Claims on the runs of {}\n\n", md_text(solver));
  fmt::format_to(out, "The same checks, uncertainties and verdict rule as above; the order claims C3–C7 need runs "
                      "that state a B-spline order{}.\n\n",
                 claims.size() > 2 ? "" : " and are not judged here");
  claim_sections(out, claims, "###");
  return md;
}

std::string claims_markdown(const std::vector<Claim>& claims, const std::vector<RunMetrics>& runs,
                            const std::map<std::string, ScatterMetrics>& scatter, const ExperimentalArrival& arrival) {
  std::string md;
  auto out = std::back_inserter(md);
  fmt::format_to(out, "# Dam-break validation: claims ledger (Lobovský et al. 2014, H = 300 mm)\n\n");
  fmt::format_to(out, "Written by `wcbsmpm-validate`; the numbers are in `metrics.json`, the verdicts in "
                      "`claims.json`. Claims are judged on the runs of the paper's set-up (gate 2 m/s, c = 100 m/s, "
                      "Δt = 1e-5 s); other runs are sensitivity variants, listed in the metric table only.\n\n");
  fmt::format_to(out, "Every comparison is a difference E against its combined standard uncertainty u at k = {:g}: "
                      "PASS where the claim holds beyond k u, FAIL where it is contradicted beyond k u, INCONCLUSIVE "
                      "where k u is larger than the margin (this resolution cannot tell).\n\n",
                 coverage_factor);
  claim_sections(out, claims, "##");

  std::vector<const RunMetrics*> sorted;
  for (const auto& r : runs) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunMetrics* a, const RunMetrics* b) {
    if (a->settings.native != b->settings.native) return a->settings.native;
    if (a->settings.is_paper_setup() != b->settings.is_paper_setup()) return a->settings.is_paper_setup();
    if (a->settings.cell_m != b->settings.cell_m) return a->settings.cell_m > b->settings.cell_m;
    return a->settings.order < b->settings.order;
  });
  fmt::format_to(out, "## Metric table\n\n");
  fmt::format_to(out,
                 "Front: L* RMS and max |ΔL*| over T* ∈ [0, 2.42]; arrival at the wall (experiment {:.3f}). Gauges: "
                 "H* RMS against ETSIN 01 / ETSIN 02 (H1: 01 only) on the pre-reflection windows (H1–H3 [0, 6], "
                 "H4 [0, 5.5]) and on [0, 8]. TV: total variation of H* per unit T* on [0, 8]. Bounds: front RMS ≤ "
                 "{:.2f}, arrival ±{:.2f} (q = 2, 3); pre-reflection RMS ≤ {:.2f} (all q).\n\n",
                 arrival.t_star, tolerance::front_rms, tolerance::front_arrival, tolerance::gauge_rms_pre_reflection);
  fmt::format_to(out,
                 "| run | front RMS | front max | arrival (error) | H1 pre | H2 pre | H3 pre | H4 pre | H1 [0,8] | "
                 "H2 [0,8] | H3 [0,8] | H4 [0,8] | TV H1..H4 | ms/step |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const RunMetrics* r : sorted) {
    std::string pre[4], whole[4], tv;
    int i = 0;
    for (const char* g : {"H1", "H2", "H3", "H4"}) {
      const auto it = r->gauges.find(g);
      if (it != r->gauges.end()) {
        pre[i] = rms_pair(it->second.pre_reflection);
        whole[i] = rms_pair(it->second.whole);
        if (!tv.empty()) tv += ' ';
        tv += num(it->second.tv_whole, "{:.2f}");
      }
      ++i;
    }
    fmt::format_to(out, "| {}{} | {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(md_text(r->label)),
                   r->status == "completed" ? std::string() : fmt::format(" ({})", r->status), num(r->front.window.rms),
                   num(r->front.window.max_abs), num(r->front.arrival), num(r->front.arrival_error, "{:+.3f}"), pre[0],
                   pre[1], pre[2], pre[3], whole[0], whole[1], whole[2], whole[3], tv, num(r->cost.ms_per_step));
  }

  fmt::format_to(out,
                 "\nArrival times (T*): water at H2–H4 (first H* > 0.01) and the wave reflected from the downstream "
                 "wall at H4 and H3 (first rise of 0.15 H* above the running minimum from T* = 4 that holds for "
                 "0.1 T*); experiment ETSIN 01 / 02 in the yardstick below.\n\n"
                 "| run | water H2 | water H3 | water H4 | reflected H4 | reflected H3 |\n|---|---|---|---|---|---|\n");
  for (const RunMetrics* r : sorted) {
    auto at = [r](const char* g, bool reflected) {
      const auto it = r->gauges.find(g);
      if (it == r->gauges.end()) return std::string("—");
      return num(reflected ? it->second.reflected_arrival : it->second.water_arrival);
    };
    fmt::format_to(out, "| {} | {} | {} | {} | {} | {} |\n", md_cell(md_text(r->label)), at("H2", false), at("H3", false),
                   at("H4", false), at("H4", true), at("H3", true));
  }

  fmt::format_to(out, "\n## Experimental yardstick\n\n");
  fmt::format_to(out,
                 "Front arrival at the wall (L* = {:.4f}): line fit of the digitised front over T* ≥ {:.1f} ({} "
                 "points, L* = {:.3f} + {:.4f} T*) extrapolated: **T* = {:.3f}** (fit from T* ≥ 2.2: {:.3f}; from "
                 "T* ≥ 1.0: {:.3f}).\n\n",
                 arrival.wall_l_star, arrival.fit_from, arrival.fit.n_points, arrival.fit.intercept, arrival.fit.slope,
                 arrival.t_star, arrival.t_star_fit_from_2_2, arrival.t_star_fit_from_1_0);
  fmt::format_to(out,
                 "ETSIN 01 − ETSIN 02 on the same windows:\n\n| gauge | pre RMS | pre max | [0,8] RMS | [0,8] max | "
                 "water arrival 01 / 02 | reflected arrival 01 / 02 | TV [0,8] 01 / 02 |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& [g, s] : scatter) {
    auto pair = [](const std::map<std::string, double>& m) {
      if (m.empty()) return std::string("—");
      std::string r;
      for (const auto& [k, v] : m) {
        if (!r.empty()) r += " / ";
        r += num(v);
      }
      return r;
    };
    fmt::format_to(out, "| {} | {} | {} | {} | {} | {} | {} | {} |\n", g, num(s.pre_reflection.rms, "{:.4f}"),
                   num(s.pre_reflection.max_abs, "{:.4f}"), num(s.whole.rms, "{:.4f}"), num(s.whole.max_abs, "{:.4f}"),
                   pair(s.water_arrival), pair(s.reflected_arrival), pair(s.tv_whole));
  }
  return md;
}

}  // namespace wcbsmpm::validation
