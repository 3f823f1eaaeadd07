// Implementation of html_report.hpp: one function per section of the page.
#include "report/html_report.hpp"

#include "report/convergence_results.hpp"
#include "report/impact_pressure_section.hpp"
#include "report/roofline_section.hpp"
#include "report/text_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

namespace wcbsmpm::report {
namespace {

using nlohmann::json;

const char* css = R"(
body{font-family:"DejaVu Serif",Georgia,serif;max-width:1180px;margin:0 auto;padding:1.2em 2em 4em;color:#1a1a1a;line-height:1.45;background:#fff}
h1{font-size:1.7em;margin-bottom:.2em}h2{border-bottom:1px solid #bbb;padding-bottom:.15em;margin-top:2.2em}
h3{margin-top:1.6em}p.meta{color:#555;margin-top:0}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.88em}
th,td{border:1px solid #c8c8c8;padding:.25em .5em;text-align:left;vertical-align:top}
th{background:#f0f0f0}td.n{text-align:right;font-family:"DejaVu Sans Mono",monospace;white-space:nowrap}
.PASS{background:#d9f2d9;color:#145214;font-weight:bold}.FAIL{background:#f8d4d4;color:#8a1010;font-weight:bold}
.INCONCLUSIVE{background:#fbefc9;color:#6b5200;font-weight:bold}.reported{color:#777}
figure{margin:1.4em 0;padding:0}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.9em;color:#333;margin-top:.3em}code,pre{font-family:"DejaVu Sans Mono",monospace;font-size:.85em}
pre{background:#f6f6f6;padding:.5em;overflow-x:auto;white-space:pre-wrap;word-break:break-all}
nav a{margin-right:1em}details{margin:.3em 0}summary{cursor:pointer;color:#1b4f8a}
ul.findings li{margin-bottom:.35em}.small{font-size:.85em;color:#555}
)";

std::string esc(const std::string& s) { return html_escape(s); }
std::string str(const json& j) { return j.is_string() ? j.get<std::string>() : j.is_null() ? "" : j.dump(); }
std::string badge(const std::string& verdict) { return fmt::format("<span class=\"{0}\">{0}</span>", esc(verdict)); }
std::string td_num(const json& v, const char* spec = "{:.3f}") { return "<td class=\"n\">" + num(v, spec) + "</td>"; }

std::string header(const json& d) {
  const json& g = d["generated"];
  std::string s = fmt::format("<h1>{}</h1>\n", esc(d["title"]));
  s += fmt::format("<p class=\"meta\">Generated {} by <code>{}</code> ({} mode{}) into <code>{}</code>.</p>\n", esc(str(g["utc"])),
                   esc(str(g["command"])), esc(str(g["mode"])),
                   g["elapsed_s"].is_null() ? "" : fmt::format(", {:.0f} s from start to report", g["elapsed_s"].get<double>()),
                   esc(str(g["output_folder"])));
  s += "<nav><a href=\"#summary\">Summary</a><a href=\"#setup\">Set-up</a><a href=\"#claims\">Claims</a>"
       "<a href=\"#figures\">Figures</a><a href=\"#metrics\">Metrics</a><a href=\"#tolerances\">Tolerances</a>"
       "<a href=\"#sensitivity\">Sensitivity</a><a href=\"#convergence\">Convergence</a><a href=\"#grid-study\">Grid study</a>"
       "<a href=\"#impact-pressure\">Impact pressure</a><a href=\"#cost\">Cost</a><a href=\"#roofline\">Roofline</a>"
       "<a href=\"#manifests\">Manifests</a></nav>\n";
  return s;
}

std::string summary(const json& d) {
  const json& c = d["verdict_counts"];
  std::string s = "<h2 id=\"summary\">Summary</h2>\n";
  s += fmt::format("<p>Of the paper's seven claims, <span class=\"PASS\">{} PASS</span>, <span class=\"FAIL\">{} FAIL</span> "
                   "and <span class=\"INCONCLUSIVE\">{} INCONCLUSIVE</span> in this implementation (details in the "
                   "<a href=\"#claims\">claims ledger</a>).",
                   c["PASS"].get<int>(), c["FAIL"].get<int>(), c["INCONCLUSIVE"].get<int>());
  if (d["generated"]["mode"] == "quick")
    s += " <strong>This is the quick report</strong> (Δ = 0.04 m, a grid study at Δ = 0.06, 0.03, 0.015 m of runs to T* = 2.86, short benchmark): "
         "the claims and tolerances are judged at the paper's Δ = 0.02 m, so most verdicts here are INCONCLUSIVE or "
         "reported only. Run the full report for the verdicts.";
  s += "</p>\n<p>Where the solver and the paper or the experiment disagree, or a claim cannot be judged:</p>\n<ul class=\"findings\">\n";
  for (const auto& f : d["findings"]) s += "<li>" + esc(f) + "</li>\n";
  if (d["findings"].empty()) s += "<li>nothing: every claim and check holds</li>\n";
  return s + "</ul>\n";
}

std::string setup(const json& d) {
  const json& s = d["setup"];
  std::string h = "<h2 id=\"setup\">Set-up and modelling choices</h2>\n";
  if (!s.contains("case")) return h + "<p>No run of the paper's set-up was found.</p>\n";
  const json& c = s["case"];
  auto vec = [](const json& a) {
    std::string t;
    for (const auto& x : a) t += (t.empty() ? "" : " × ") + num(x, "{:g}");
    return t;
  };
  std::string cells, spacing;
  for (const auto& x : s["cells_m"]) cells += (cells.empty() ? "" : ", ") + num(x, "{:g}");
  for (const auto& [k, v] : s["actual_spacing_x_m"].items()) spacing += (spacing.empty() ? "" : "; ") + k + " → " + num(v, "{:.5f}");
  std::string orders;
  for (const auto& q : s["orders"]) orders += (orders.empty() ? "" : ", ") + std::to_string(q.get<int>());
  std::string gauges;
  for (const auto& g : c["gauge"]) gauges += (gauges.empty() ? "" : ", ") + esc(str(g["name"])) + " x = " + num(g["x"], "{:g}") + " m";
  const json& f = c["fluid"];
  // SPEC §2.4: the gate stops a particle's extent (or its centre, the first revision's rule).
  const bool stops_centre = c.contains("gate") && c["gate"].value("contact", "extent") == "centre";
  std::string gate = c.contains("gate") ? fmt::format("plate at x = {} m rising at {} m/s (bottom edge y = v·t){}; it stops a particle {}",
                                                      num(c["gate"]["x"], "{:g}"), num(c["gate"]["speed"], "{:g}"),
                                                      c["gate"]["speed"].get<double>() == 0 ? ": instantaneous removal" : "",
                                                      stops_centre ? "at its centre (gate.contact = \"centre\")"
                                                                   : "at its extent, centre ± half its lattice spacing")
                                        : "no gate";
  const bool holding = c.contains("walls") && c["walls"].value("contact", "separable") == "holding";
  const std::string walls = holding ? "free-slip walls on every face, holding the fluid both ways (walls.contact = \"holding\")"
                                    : "free-slip walls on every face, separable (SPEC §2.4): a wall holds the fluid that touches it "
                                      "while it moves or is pushed into the wall, and releases it when both point away";
  h += fmt::format("<p>Resolved case of run <code>{}</code> (<code>{}</code>); all runs of the paper's set-up differ only "
                   "in the order q and Δ.</p>\n<table>\n",
                   esc(str(s["reference_run"])), esc(str(s["case_file"])));
  auto row = [&h](const std::string& k, const std::string& v) { h += "<tr><th>" + k + "</th><td>" + v + "</td></tr>\n"; };
  row("dimension", fmt::format("{}D", c["dim"].get<int>()));
  row("tank", vec(c["domain"]["size"]) + " m, " + walls);
  auto box = [](const json& lo, const json& hi) {
    std::string t;
    for (std::size_t i = 0; i < lo.size(); ++i) t += (t.empty() ? "" : " × ") + fmt::format("[{}, {}]", num(lo[i], "{:g}"), num(hi[i], "{:g}"));
    return t;
  };
  auto tuple = [](const json& a) {
    std::string t;
    for (const auto& x : a) t += (t.empty() ? "" : ", ") + num(x, "{:g}");
    return "(" + t + ")";
  };
  row("water column", box(c["block"][0]["min"], c["block"][0]["max"]) + " m, " +
                          std::to_string(c["block"][0]["ppc"].get<int>()) + " particles per cell per axis, dry bed");
  row("B-spline orders q run", orders);
  row("cell size Δ (nominal, m)", cells + " — actual x spacing L/N: " + spacing);
  row("time step Δt", num(s["time_step_s"], "{:g}") + " s fixed (paper), largest CFL number observed " + num(s["max_cfl_observed"], "{:.3f}"));
  row("end time", num(c["time"]["end"], "{:g}") + " s (T* = " + num(s["t_star_end"], "{:.2f}") + ")");
  row("fluid (Tait EOS, Newtonian)", fmt::format("ρ0 = {} kg/m³, c = {} m/s, γ = {}, μ = {} Pa·s, negative pressure {}", num(f["rho0"], "{:g}"),
                                                 num(f["c"], "{:g}"), num(f["gamma"], "{:g}"), num(f["mu"], "{:g}"),
                                                 f.value("clamp_negative_pressure", false) ? "clamped" : "not clamped"));
  row("gravity", tuple(c["gravity"]) + " m/s²");
  row("gate model", esc(gate));
  row("gauges", gauges);
  row("probe sampling", num(c["output"]["dt"], "{:g}") + " s; front gap rule " + num(c["probes"]["front_gap_cells"], "{:g}") + " cells");
  row("empty DOFs", "m_I below " + num(c["numerics"]["mass_threshold"], "{:g}") + " × smallest particle mass");
  h += "</table>\n<h3>Modelling choices the paper leaves open (README)</h3>\n<ul>\n";
  for (const auto& b : s["modelling_choices"]) h += "<li>" + inline_markdown_to_html(b) + "</li>\n";
  h += "</ul>\n<h3>Measurement rules (README)</h3>\n<ul>\n";
  for (const auto& b : s["measurement_rules"]) h += "<li>" + inline_markdown_to_html(b) + "</li>\n";
  return h + "</ul>\n";
}

std::string claims(const json& d) {
  std::string s = "<h2 id=\"claims\">Claims ledger</h2>\n<p>The paper's claims (SPEC §4), each with a measured verdict. "
                  "A claim that does not hold here is reported as such; the tolerances are not bent.</p>\n";
  s += "<table id=\"claims-ledger\">\n<tr><th>claim</th><th>the paper says</th><th>verdict</th><th>numbers</th></tr>\n";
  for (const auto& c : d["claims"])
  {
    std::string numbers;
    for (const auto& n : c["ledger_numbers"]) numbers += "<li>" + esc(n) + "</li>";
    s += fmt::format("<tr><td><a href=\"#{0}\">{0}</a></td><td>{1}</td><td>{2}</td><td>{3}<ul class=\"small\">{4}</ul></td></tr>\n",
                     esc(c["id"]), esc(c["statement"]), badge(c["verdict"]), esc(c["summary"]), numbers);
  }
  s += "</table>\n";
  for (const auto& c : d["claims"]) {
    s += fmt::format("<h3 id=\"{0}\">{0} — {1}</h3>\n<p>{2}</p>\n<p><em>Criterion:</em> {3} <span class=\"small\">(judged by {4})</span></p>\n<ul>\n",
                     esc(c["id"]), badge(c["verdict"]), esc(c["statement"]), esc(c["criterion"]), esc(str(c.value("source", json("")))));
    for (const auto& k : c["checks"])
      s += fmt::format("<li>{} — {}{}: {}</li>\n", esc(k["scope"]), badge(k["verdict"]),
                       k["counts"].get<bool>() ? "" : " <span class=\"reported\">(reported only)</span>", esc(k["detail"]));
    s += "</ul>\n";
  }
  const json& lit = d["literature_claims"];
  s += "<h3 id=\"literature\">Claims of the MPM literature (convergence suite)</h3>\n";
  if (!lit.is_array()) {
    s += "<p>Not yet measured (run <code>ctest -L convergence</code>).</p>\n";
  } else {
    if (is_reduced(d["convergence"]))
      s += "<p><strong>Judged on the reduced convergence study of this report</strong> (three coarsest levels; see "
           "<a href=\"#convergence\">Convergence</a>), not on the full suite's levels.</p>\n";
    s += "<table id=\"literature-claims\">\n<tr><th>claim</th><th>statement</th><th>verdict</th><th>numbers</th></tr>\n";
    for (const auto& c : lit)
      s += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", esc(c["id"]), esc(c["statement"]),
                       badge(c["verdict"]), esc(c["summary"]));
    s += "</table>\n";
  }
  return s;
}

std::string figure_html(const json& f) {
  std::string s = fmt::format("<figure id=\"{}\">\n", esc(f["stem"]));
  if (!f["png"].is_null()) {
    const std::string img = fmt::format("<img src=\"{}\" alt=\"{}\">", esc(f["png"]), esc(f["title"]));
    s += f["svg"].is_null() ? img : fmt::format("<a href=\"{}\">{}</a>", esc(f["svg"]), img);
  }
  s += fmt::format("<figcaption><strong>{}.</strong> {}", esc(f["title"]), esc(f["caption"]));
  if (!f["svg"].is_null()) s += fmt::format(" <a href=\"{}\">SVG</a>", esc(f["svg"]));
  s += "</figcaption>\n";
  if (!f["command"].is_null())
    s += "<details><summary>reproduce this figure</summary><pre>" + esc(f["command"]) + "</pre></details>\n";
  return s + "</figure>\n";
}

std::string figures(const json& d, const std::string& prefix, const std::string& heading, const std::string& id) {
  std::string s;
  for (const auto& f : d["figures"])
    if (f["stem"].get<std::string>().rfind(prefix, 0) == 0) s += figure_html(f);
  if (s.empty()) return "";
  return (heading.empty() ? "" : fmt::format("<h3 id=\"{}\">{}</h3>\n", id, heading)) + s;
}

/// "a / b" of a gauge's series map field.
std::string pair(const json& by_series, const char* field = nullptr, const char* spec = "{:.3f}") {
  std::string s;
  for (const char* series : {"etsin01", "etsin02"})
    if (by_series.contains(series))
      s += (s.empty() ? "" : " / ") + num(field ? by_series[series][field] : by_series[series], spec);
  return s.empty() ? "—" : s;
}

/// The paper's measurement rules beside the robust ones (issue 15; README, "Measurement rules"), run by run.
std::string robust_rules_table(const json& runs) {
  std::string s =
      "<h3 id=\"robust-rules\">The paper's rules and the robust ones</h3>\n<p>The same runs read by the depth front "
      "(<code>L_star_depth</code>: the largest x where the volume depth reaches <code>probes.front_depth_m</code>) and the "
      "volume depth at the gauges (<code>Hvol_</code>): a sheet or a drop in the air counts its volume, not its height, "
      "and a film thinner than the depth is not the front. Values paper rule / robust rule.</p>\n"
      "<table id=\"robust-rules-table\"><tr><th>run</th><th>front L* RMS</th><th>arrival error</th><th>gauge score</th>"
      "<th>largest pre-reflection H* RMS</th><th>largest H* of H2–H4 before the reflection</th></tr>\n";
  auto largest = [](const json& m, auto&& of) {
    double x = -INFINITY;
    for (const auto& [g, gj] : m["gauges"].items()) x = std::max(x, of(g, gj));
    return std::isfinite(x) ? json(x) : json(nullptr);
  };
  auto rms = [](const std::string&, const json& gj) {
    double x = -INFINITY;
    for (const auto& [series, d] : gj["pre_reflection"].items()) x = std::max(x, number_or_nan(d["rms"]));
    return x;
  };
  auto peak = [](const std::string& g, const json& gj) {
    return g == "H1" ? -INFINITY : number_or_nan(gj["h_star_max_pre_reflection"]);
  };
  auto both = [](const json& a, const json& b, const char* spec) {
    return "<td class=\"n\">" + num(a, spec) + " / " + num(b, spec) + "</td>";
  };
  for (const auto& r : runs) {
    if (!r.contains("robust_rules") || !r["robust_rules"].is_object()) continue;
    const json& b = r["robust_rules"];
    s += "<tr><td>" + esc(r["label"]) + "</td>" + both(r["front"]["window"]["rms"], b["front"]["window"]["rms"], "{:.4f}") +
         both(r["front"]["arrival_error"], b["front"]["arrival_error"], "{:+.3f}") +
         both(r["gauge_score"], b["gauge_score"], "{:.4f}") + both(largest(r, rms), largest(b, rms), "{:.4f}") +
         both(largest(r, peak), largest(b, peak), "{:.2f}") + "</tr>\n";
  }
  return s + "</table>\n";
}

std::string metrics(const json& d) {
  const json& runs = d["validation"]["runs"];
  const json& ex = d["validation"]["experiment"];
  const json& def = d["validation"]["definitions"];
  std::string s = "<h2 id=\"metrics\">Metrics against the experiment</h2>\n";
  s += "<p>Differences are model − experiment at the experiment's own samples (model interpolated linearly), over "
       "named windows of T*: front L* on [0, 2.42] (the span of the digitised front; early third [0, 0.81], late "
       "third [1.61, 2.42]); water levels H* on the pre-reflection windows (H1–H3 [0, 6], H4 [0, 5.5], before the "
       "wave reflected from the right wall returns) and on the whole run [0, 8]. Gauge values are against ETSIN 01 / "
       "ETSIN 02 (H1: 01 only).</p>\n";
  s += "<h3>Surge front</h3>\n<table id=\"front-metrics\"><tr><th>run</th><th>L* RMS</th><th>max |ΔL*| (at T*)</th>"
       "<th>mean ΔL* early</th><th>mean ΔL* late</th><th>arrival T* at the wall</th><th>experiment</th><th>error</th></tr>\n";
  for (const auto& r : runs) {
    const json& f = r["front"];
    s += fmt::format("<tr><td>{}{}</td>{}<td class=\"n\">{} ({})</td>{}{}{}{}{}</tr>\n", esc(r["label"]),
                     r["status"] == "completed" ? "" : " (" + esc(r["status"]) + ")", td_num(f["window"]["rms"], "{:.4f}"),
                     num(f["window"]["max_abs"], "{:.3f}"), num(f["window"]["t_star_of_max"], "{:.2f}"),
                     td_num(f["early"]["mean"], "{:+.4f}"), td_num(f["late"]["mean"], "{:+.4f}"), td_num(f["arrival_t_star"]),
                     td_num(f["arrival_experiment_t_star"]), td_num(f["arrival_error"], "{:+.3f}"));
  }
  s += "</table>\n<h3>Water levels</h3>\n<table id=\"gauge-metrics\"><tr><th rowspan=\"2\">run</th><th colspan=\"4\">H* RMS, "
       "pre-reflection window (01 / 02)</th><th rowspan=\"2\">gauge score</th><th colspan=\"4\">H* RMS on [0, 8] (01 / 02)</th></tr>\n<tr>";
  for (int k = 0; k < 2; ++k)
    for (const char* g : {"H1", "H2", "H3", "H4"}) s += fmt::format("<th>{}</th>", g), (void)k;
  s += "</tr>\n";
  for (const auto& r : runs) {
    s += "<tr><td>" + esc(r["label"]) + "</td>";
    for (const char* g : {"H1", "H2", "H3", "H4"})
      s += "<td class=\"n\">" + (r["gauges"].contains(g) ? pair(r["gauges"][g]["pre_reflection"], "rms") : "—") + "</td>";
    s += td_num(r["gauge_score"], "{:.4f}");
    for (const char* g : {"H1", "H2", "H3", "H4"})
      s += "<td class=\"n\">" + (r["gauges"].contains(g) ? pair(r["gauges"][g]["whole"], "rms") : "—") + "</td>";
    s += "</tr>\n";
  }
  s += "</table>\n" + robust_rules_table(runs);
  s += "<h3>Arrival times and smoothness</h3>\n<table id=\"arrival-metrics\"><tr><th>run</th><th>water at H2</th>"
       "<th>H3</th><th>H4</th><th>reflected wave at H3</th><th>at H4</th><th>TV per T*: H1</th><th>H2</th><th>H3</th><th>H4</th></tr>\n";
  // The experiment's own row first (from the first run: the experimental values are the same for every run).
  if (!runs.empty()) {
    const json& g = runs[0]["gauges"];
    auto gp = [&g](const char* name, const char* field) { return g.contains(name) ? pair(g[name][field]) : std::string("—"); };
    s += "<tr><td><em>experiment 01 / 02</em></td>";
    for (const char* n : {"H2", "H3", "H4"}) s += "<td class=\"n\">" + gp(n, "water_arrival_experiment_t_star") + "</td>";
    for (const char* n : {"H3", "H4"}) s += "<td class=\"n\">" + gp(n, "reflected_arrival_experiment_t_star") + "</td>";
    for (const char* n : {"H1", "H2", "H3", "H4"}) s += "<td class=\"n\">" + gp(n, "tv_per_t_star_whole_experiment") + "</td>";
    s += "</tr>\n";
  }
  for (const auto& r : runs) {
    const json& g = r["gauges"];
    auto gv = [&g](const char* name, const char* field, const char* spec) {
      return "<td class=\"n\">" + (g.contains(name) ? num(g[name][field], spec) : std::string("—")) + "</td>";
    };
    s += "<tr><td>" + esc(r["label"]) + "</td>";
    for (const char* n : {"H2", "H3", "H4"}) s += gv(n, "water_arrival_t_star", "{:.3f}");
    for (const char* n : {"H3", "H4"}) s += gv(n, "reflected_arrival_t_star", "{:.3f}");
    for (const char* n : {"H1", "H2", "H3", "H4"}) s += gv(n, "tv_per_t_star_whole", "{:.3f}");
    s += "</tr>\n";
  }
  s += fmt::format("</table>\n<p class=\"small\">Water arrival: first T* with H* &gt; {}. Reflected wave: first T* ≥ {} at which H* "
                   "rises {} above its running minimum and stays there {} T*. TV: total variation of H* per unit T* on [0, 8], "
                   "resampled on the experiment's 300 Hz grid (the saw-tooth measure of C4).</p>\n",
                   num(def["water_arrival_level_h_star"], "{:g}"), num(def["reflection_rule"]["search_from_t_star"], "{:g}"),
                   num(def["reflection_rule"]["rise_h_star"], "{:g}"), num(def["reflection_rule"]["hold_t_star"], "{:g}"));
  // The yardstick.
  const json& a = ex["front_arrival"];
  s += "<h3 id=\"yardstick\">Experimental scatter: the yardstick of “agrees”</h3>\n";
  s += fmt::format("<p>Front arrival at the right wall (L* = {}): the digitised front ends at T* = 2.42, before the wall, so "
                   "its arrival is a line fit over T* ≥ {} ({} points, L* = {} + {}·T*) extrapolated: <strong>T* = {}</strong> "
                   "(fit from T* ≥ 2.2: {}; from T* ≥ 1.0: {}).</p>\n",
                   num(a["wall_l_star"], "{:.4f}"), num(a["fit_from_t_star"], "{:g}"), str(a["fit_points"]), num(a["fit_intercept"]),
                   num(a["fit_slope"], "{:.4f}"), num(a["t_star"]), num(a["t_star_if_fit_from_2_2"]), num(a["t_star_if_fit_from_1_0"]));
  s += "<table id=\"scatter\"><tr><th>gauge</th><th>ETSIN 01 − 02 RMS, pre-reflection</th><th>max</th><th>RMS on [0, 8]</th>"
       "<th>max</th><th>water arrival 01 / 02</th><th>reflected arrival 01 / 02</th><th>TV per T* 01 / 02</th></tr>\n";
  for (const auto& [g, sc] : ex["scatter_etsin01_minus_etsin02"].items())
    s += fmt::format("<tr><td>{}</td>{}{}{}{}<td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n", esc(g),
                     td_num(sc["pre_reflection"]["rms"], "{:.4f}"), td_num(sc["pre_reflection"]["max_abs"], "{:.4f}"),
                     td_num(sc["whole"]["rms"], "{:.4f}"), td_num(sc["whole"]["max_abs"], "{:.4f}"), pair(sc["water_arrival_t_star"]),
                     pair(sc["reflected_arrival_t_star"]), pair(sc["tv_per_t_star_whole"]));
  return s + "</table>\n";
}

std::string tolerances(const json& d) {
  std::string s = "<h2 id=\"tolerances\">Tolerance checks</h2>\n";
  s += fmt::format("<p>The checks of <code>ctest -L validation</code> (bounds in <code>reports/validation/tolerances.hpp</code>: "
                   "experimental scatter plus a stated modelling allowance), applied to every run of the paper's set-up. They are "
                   "judged at Δ = {:g} m, where they were calibrated; at other Δ they are reported only.</p>\n",
                   d["tolerance_checks_judged_cell_m"].get<double>());
  s += "<table id=\"tolerance-checks\"><tr><th>run</th><th>check</th><th>value</th><th>bound</th><th>verdict</th><th>rationale of the bound</th></tr>\n";
  for (const auto& t : d["tolerance_checks"]) {
    const std::string rel = t["relation"] == "abs<=" ? "|·| ≤" : t["relation"] == "<=" ? "≤" : "<";
    s += fmt::format("<tr><td>{}</td><td>{}</td>{}<td class=\"n\">{} {}</td><td>{}{}</td><td class=\"small\">{}</td></tr>\n",
                     esc(t["run"]), esc(t["check"]), td_num(t["value"], "{:.4f}"), rel, num(t["bound"], "{:g}"), badge(t["verdict"]),
                     t["judged"].get<bool>() ? "" : " <span class=\"reported\">(reported)</span>", esc(t["rationale"]));
  }
  return s + "</table>\n";
}

std::string sensitivity(const json& d) {
  std::string s = "<h2 id=\"sensitivity\">Sensitivity to the modelling choices</h2>\n";
  if (d["sensitivity"].empty())
    return s + "<p>Not run in this mode (the full report runs the gate, sound-speed and time-step variants at Δ = 0.02 m, q = 2).</p>\n";
  s += "<p>One change at a time from the paper set-up; the paper does not state these choices (gate model) or fixes them "
       "by a rule of thumb (c, Δt). Rows with a bed drag leave the paper's model (walls.bed_drag: a bed shear stress "
       "τ = −ρ0 C_f |u| u, off in the paper's slip bed), to test what brakes the surge front's thin tip at Δ = 0.01 m "
       "(verification/README.md, known finding 12).</p>\n<table id=\"sensitivity-table\"><tr><th>run</th><th>variant</th><th>front L* RMS</th><th>change</th>"
       "<th>arrival error</th><th>gauge score</th><th>change</th><th>ms/step</th></tr>\n";
  for (const auto& r : d["sensitivity"])
    s += fmt::format("<tr><td>{}</td><td>{}</td>{}{}{}{}{}{}</tr>\n", esc(r["label"]), esc(r["description"]), td_num(r["front_rms"], "{:.4f}"),
                     td_num(r.value("front_rms_change", json(nullptr)), "{:+.4f}"), td_num(r["arrival_error"], "{:+.3f}"),
                     td_num(r["gauge_score"], "{:.4f}"), td_num(r.value("gauge_score_change", json(nullptr)), "{:+.4f}"),
                     td_num(r["ms_per_step"], "{:.3f}"));
  s += "</table>\n";
  return s + figures(d, "fig_sensitivity", "", "");
}

std::string convergence(const json& d) {
  const json& c = d["convergence"];
  std::string s = "<h2 id=\"convergence\">Convergence on problems with exact solutions</h2>\n";
  if (c["tables"].empty())
    return s + fmt::format("<p><strong>Not yet measured</strong> (run <code>ctest -L convergence</code>; looked in <code>{}</code>).</p>\n",
                           esc(str(c["folder"])));
  s += fmt::format("<p>Tables of <code>ctest -L convergence</code> (from <code>{}</code>): error per level with the pairwise "
                   "observed order in brackets; last row: least-squares order over the finest levels.</p>\n",
                   esc(str(c["folder"])));
  if (c["main_job"].is_object())
    s += fmt::format("<p{}>{}</p>\n", is_reduced(c) ? " class=\"reduced-study\"" : "",
                     inline_markdown_to_html(str(c["main_job"]["description"])));
  for (const auto& u : c["unreadable"]) s += "<p class=\"small\">Not read: " + esc(str(u)) + "</p>\n";
  s += figures(d, "fig_convergence", "", "");
  std::map<std::string, std::vector<const json*>> by_study;
  for (const auto& t : c["tables"]) by_study[t["study"]].push_back(&t);
  for (const auto& [study, tables] : by_study) {
    s += fmt::format("<details><summary>{}</summary>\n<p class=\"small\">{}</p>\n<table class=\"convergence\"><tr><th>h (m)</th>", esc(study),
                     tables.front()->at("comments").empty() ? "" : esc(str(tables.front()->at("comments")[1])));
    for (const json* t : tables) s += "<th>" + esc((*t)["quantity"]) + "</th>";
    s += "</tr>\n";
    const std::size_t n = tables.front()->at("h").size();
    for (std::size_t i = 0; i < n; ++i) {
      s += "<tr>" + td_num(tables.front()->at("h")[i], "{:.5g}");
      for (const json* t : tables) {
        const bool has = i < (*t)["error"].size();
        s += "<td class=\"n\">" + (has ? num((*t)["error"][i], "{:.3e}") : "—") +
             (has && i > 0 ? " (" + num((*t)["pairwise_order"][i], "{:.2f}") + ")" : "") + "</td>";
      }
      s += "</tr>\n";
    }
    s += "<tr><th>order</th>";
    for (const json* t : tables) s += "<td class=\"n\"><strong>" + num((*t)["order"], "{:.2f}") + "</strong></td>";
    s += "</tr>\n</table>\n</details>\n";
  }
  return s;
}

std::string grid_study(const json& d) {
  const json& g = d["grid_study"];
  std::string s = "<h2 id=\"grid-study\">Solution verification: grid convergence of the dam break</h2>\n";
  if (g["status"] != "measured")
    return s + fmt::format("<p><strong>Not measured</strong>: {}.</p>\n", esc(g.value("why", std::string("?"))));
  for (const auto& p : g["text"]) s += "<p>" + inline_markdown_to_html(p) + "</p>\n";
  s += "<p class=\"small\">The tables as <code>wcbsmpm-validate --grid-study</code> wrote them (with R = ε21/ε32, the rule "
       "and GCI_fine %): <a href=\"validation/grid_study.md\">validation/grid_study.md</a>" +
       std::string(g["not_given"].empty() ? "" : " (its gauge RMS rows are over the part of the window these short runs cover: not the SRQs)") +
       ".</p>\n";
  const json& orders = g["orders"];
  for (const auto& o : orders) {
    const int q = o["order"];
    const bool ls = o["cell_m"].size() >= 4;
    s += fmt::format("<h3 id=\"grid-study-q{0}\">q = {0}: {1} grids, u_num from {2}</h3>\n", q, o["cell_m"].size(), esc(str(o["procedure"])));
    s += fmt::format("<table id=\"grid-gci-q{}\" class=\"grid-gci\"><tr><th>SRQ</th><th>unit</th>", q);
    for (auto it = o["cell_m"].rbegin(); it != o["cell_m"].rend(); ++it) s += "<th>Δ = " + num(*it, "{:g}") + " m</th>";
    s += std::string("<th>type (3 finest)</th><th>p (Celik)</th>") + (ls ? "<th>p (LS)</th>" : "") +
         "<th>extrapolated</th><th>U</th><th>U / |S|</th><th>note</th></tr>\n";
    for (const auto& e : o["quantities"]) {
      s += fmt::format("<tr><td>{}</td><td>{}</td>", esc(e["name"]), esc(e["unit"]));
      const std::size_t n = e["cell_m"].size();
      for (std::size_t k = n; k-- > 0;) s += td_num(e["values"].is_array() ? e["values"][k] : json(nullptr), "{:.4f}");
      s += fmt::format("<td>{}</td>{}{}{}{}{}<td class=\"small\">{}</td></tr>\n", esc(str(e["type"])), td_num(e["p"], "{:.2f}"),
                       ls ? td_num(e["p_least_squares"], "{:.2f}") : "", td_num(e["extrapolated"], "{:.4f}"), td_num(e["U"], "{:.3g}"),
                       e["U_relative"].is_null() ? "<td class=\"n\">—</td>" : td_num(100.0 * e["U_relative"].get<double>(), "{:.3g} %"),
                       esc(str(e["note"])));
    }
    s += "</table>\n";
    s += fmt::format("<table id=\"grid-vv20-q{0}\" class=\"grid-vv20\"><tr><th>SRQ (q = {0}, Δ = {1} m)</th><th>S</th><th>D</th><th>E</th>"
                     "<th>u_num</th><th>u_input</th><th>u_D</th><th>u_val</th><th>|E|/u_val</th><th>verdict</th><th>flags</th></tr>\n",
                     q, num(o["cell_m"][0], "{:g}"));
    for (const auto& e : o["quantities"]) {
      const json& v = e["vv20"];
      if (!e["given"].get<bool>()) continue;  // listed as not given above
      if (!v.is_object()) {
        s += fmt::format("<tr><td>{}</td><td colspan=\"10\" class=\"reported\">no comparison: {}</td></tr>\n", esc(e["name"]),
                         esc(str(e["vv20_missing"])));
        continue;
      }
      const bool finding = e["model_error"].get<bool>();
      s += fmt::format("<tr><td>{}</td>{}{}{}{}{}{}{}{}<td>{}</td><td class=\"small\">{}</td></tr>\n", esc(e["name"]), td_num(v["S"], "{:.4f}"),
                       td_num(v["D"], "{:.4f}"), td_num(v["E"], "{:+.4f}"), td_num(v["u_num"], "{:.3g}"), td_num(v["u_input"], "{:.3g}"),
                       td_num(v["u_D"], "{:.3g}"), td_num(v["u_val"], "{:.3g}"), td_num(v["abs_E_over_u_val"], "{:.2f}"),
                       finding ? "<span class=\"FAIL\">model-error finding</span>" : esc(str(v["verdict"])), esc(str(v["flags"])));
    }
    s += "</table>\n";
  }
  s += figures(d, "fig_grid_convergence", "", "");
  if (!g["skipped"].empty()) {
    s += fmt::format("<details><summary>{} runs not in the study</summary>\n<ul class=\"small\">\n", g["skipped"].size());
    for (const auto& k : g["skipped"]) s += "<li>" + esc(str(k)) + "</li>\n";
    s += "</ul>\n</details>\n";
  }
  return s;
}

std::string impact_pressure(const json& d) {
  const json& p = d["impact_pressure"];
  std::string s = "<h2 id=\"impact-pressure\">Impact pressure on the downstream wall (S1–S4)</h2>\n";
  if (p["status"] != "measured")
    return s + fmt::format("<p><strong>Not measured</strong>: {}.</p>\n", esc(p.value("why", std::string("?"))));
  for (const auto& t : p["text"]) s += "<p>" + inline_markdown_to_html(t) + "</p>\n";
  s += "<p class=\"small\">The tables as <code>wcbsmpm-validate</code> wrote them: <a href=\"validation/impact_pressure.md\">"
       "validation/impact_pressure.md</a> (with the S2 history windows).</p>\n";
  const char* sensors[] = {"S1", "S2", "S3", "S4"};
  const json& t2 = p["reference"]["table2_p_star"];
  const std::vector<std::string> labels = impact_run_labels(p);
  s += "<h3>First-impact peaks P* per sensor against Table 2</h3>\n<table id=\"impact-peaks\"><tr><th rowspan=\"2\">run</th>"
       "<th rowspan=\"2\">q</th><th rowspan=\"2\">Δ (m)</th>";
  for (const char* n : sensors) s += fmt::format("<th colspan=\"2\">{}</th>", n);
  s += "</tr>\n<tr>";
  for (int i = 0; i < 4; ++i) s += "<th>raw</th><th>filtered</th>";
  s += "</tr>\n<tr><td colspan=\"3\">Table 2: median [2.5 %, 97.5 %]</td>";
  for (const char* n : sensors)
    s += t2.contains(n) ? fmt::format("<td colspan=\"2\" class=\"n\">{} [{}, {}]</td>", num(t2[n]["median"], "{:.2f}"),
                                      num(t2[n]["p2_5"], "{:.2f}"), num(t2[n]["p97_5"], "{:.2f}"))
                        : "<td colspan=\"2\">—</td>";
  s += "</tr>\n";
  for (const auto& label : labels) {
    const json& r = p["runs"][label];
    s += fmt::format("<tr><td>{}</td><td>{}</td>{}", esc(label), r["order"].get<int>(), td_num(r["cell_m"], "{:g}"));
    const json& m = r["impact"];
    if (!m.value("present", false)) {
      s += "<td colspan=\"8\" class=\"reported\">no pressure.csv</td></tr>\n";
      continue;
    }
    for (const char* n : sensors) {
      const json& x = m["sensors"][n];
      const double f = number_or_nan(x["peak_filtered_p_star"]);
      const bool above = t2.contains(n) && std::isfinite(f) && f > t2[n]["p97_5"].get<double>();
      s += td_num(x["peak_raw_p_star"], "{:.2f}") +
           fmt::format("<td class=\"n\">{}{}</td>", num(f, "{:.2f}"), above ? " <span class=\"FAIL\">above</span>" : "");
    }
    s += "</tr>\n";
  }
  s += "</table>\n";
  s += "<h3>Impact time, S2 impulse and the late S1 check</h3>\n<table id=\"impact-time-impulse\"><tr><th>run</th><th>T_imp</th>"
       "<th>experiment's T_imp range</th><th>in range</th><th>S2 impulse (Pa s)</th><th>median curve's (Pa s)</th>"
       "<th>ratio</th><th>late S1 (Pa)</th><th>ρ0 g (h − z_S1) (Pa)</th><th>ratio</th><th>within 10 %</th></tr>\n";
  for (const auto& label : labels) {
    const json& r = p["runs"][label];
    const json& m = r["impact"];
    if (!m.value("present", false)) continue;
    s += fmt::format("<tr><td>{}</td>{}<td class=\"n\">{}–{}</td><td>{}</td>{}{}{}{}{}{}<td>{}</td></tr>\n", esc(label),
                     td_num(m["impact_t_star"], "{:.3f}"), num(m["band_impact_t_star"][0], "{:.3f}"),
                     num(m["band_impact_t_star"][1], "{:.3f}"), r["s2"]["impact_in_band"].get<bool>() ? "yes" : "no",
                     td_num(m["sensors"]["S2"]["impulse_pa_s"], "{:.0f}"), td_num(m["band_median_impulse_pa_s"], "{:.0f}"),
                     td_num(r["s2"]["impulse_over_median"], "{:.2f}"), td_num(m["late_s1"]["pa"], "{:.0f}"),
                     td_num(m["late_s1"]["hydrostatic_pa"], "{:.0f}"), td_num(m["late_s1"]["ratio"], "{:.2f}"),
                     r["late_s1_within_tolerance"].is_boolean() ? (r["late_s1_within_tolerance"].get<bool>() ? "yes" : "no") : "—");
  }
  s += "</table>\n";
  s += "<details><summary>S2 history against the band (filtered P*, means over T* windows)</summary>\n"
       "<table id=\"impact-s2-history\"><tr><th>run</th><th>T* window</th><th>simulated</th><th>band 2.5 %</th>"
       "<th>median</th><th>97.5 %</th><th>inside</th></tr>\n";
  for (const auto& label : labels) {
    const json& m = p["runs"][label]["impact"];
    if (!m.value("present", false)) continue;
    for (const auto& w : m["s2_history"])
      s += fmt::format("<tr><td>{}</td><td>[{:g}, {:g})</td>{}{}{}{}<td>{}</td></tr>\n", esc(label), w["t_star"][0].get<double>(),
                       w["t_star"][1].get<double>(), td_num(w["simulated"], "{:.3f}"), td_num(w["band"][0], "{:.3f}"),
                       td_num(w["band"][1], "{:.3f}"), td_num(w["band"][2], "{:.3f}"), w["inside"].get<bool>() ? "yes" : "no");
  }
  s += "</table>\n</details>\n";
  s += "<h3>Convergence of the S2 peak and impulse over Δ</h3>\n<table id=\"impact-convergence\"><tr><th>q</th><th>Δ (m)</th>"
       "<th>S2 peak raw</th><th>S2 peak filtered</th><th>S2 impulse (Pa s)</th><th>impulse ÷ median curve's</th></tr>\n";
  for (const auto& o : p["convergence"])
    for (const auto& r : o["rows"])
      s += fmt::format("<tr><td>{}</td>{}{}{}{}{}</tr>\n", o["order"].get<int>(), td_num(r["cell_m"], "{:g}"),
                       td_num(r["s2_peak_raw_p_star"], "{:.2f}"), td_num(r["s2_peak_filtered_p_star"], "{:.2f}"),
                       td_num(r["s2_impulse_pa_s"], "{:.0f}"), td_num(r["s2_impulse_over_median"], "{:.2f}"));
  s += "</table>\n";
  return s + figures(d, "fig_pressure_s2", "", "");
}

std::string cost(const json& d) {
  const json& c = d["cost"];
  std::string s = "<h2 id=\"cost\">Cost against the paper's Table 1</h2>\n";
  if (c["rows"].empty()) return s + "<p>Not measured (no bench/bench.csv).</p>\n";
  s += fmt::format("<p><code>wcbsmpm bench</code>: median wall-clock ms per step of the dam break per configuration. The paper: {}. "
                   "Ratio = paper ÷ this code. The median's interval: the windows' order statistics that cover the median of "
                   "their distribution with probability ≥ 95 % (their range when fewer than 6), with which C5 judges a ratio "
                   "near its band's edge. Conditions: {}</p>\n",
                   esc(str(c["paper_machine"])), esc(str(c["conditions"]).empty() ? "not recorded" : str(c["conditions"])));
  s += "<table id=\"cost-table\"><tr><th>dim</th><th>Δ (m)</th><th>cells</th><th>particles</th><th>q</th><th>threads</th><th>steps</th>"
       "<th>ms/step (median)</th><th>median's 95 % interval (windows)</th><th>ms/step (mean)</th><th>paper ms/step</th>"
       "<th>paper ÷ this</th><th>run</th></tr>\n";
  for (const auto& r : c["rows"]) {
    const std::string interval = ms_interval_text(r);
    s += fmt::format("<tr><td>{}D</td>{}{}{}<td>{}</td><td>{}</td>{}{}<td class=\"n\">{}</td>{}{}{}<td>{}</td></tr>\n", r["dim"].get<int>(),
                     td_num(r["cell_m"], "{:g}"), td_num(r["cells"], "{:.0f}"), td_num(r["n_particles"], "{:.0f}"), r["order"].get<int>(),
                     r["threads"].get<int>(), td_num(r["steps"], "{:.0f}"), td_num(r["ms_per_step"], "{:.4f}"),
                     interval.empty() ? "—" : esc(interval), td_num(r["ms_per_step_mean"], "{:.4f}"), td_num(r["paper_ms"], "{:.3f}"),
                     td_num(r["paper_over_this"], "{:.1f}"), esc(bench_run_status(r)));
  }
  s += "</table>\n";
  return s + figures(d, "fig7_cost", "", "");
}

std::string manifests(const json& d) {
  std::string s = "<h2 id=\"manifests\">Run manifests and reproduction</h2>\n";
  s += fmt::format("<p>Reproduce everything with <code>{}</code> from the repository root; each figure's own gnuplot command is "
                   "under it. Run folders are in <code>runs/</code> beside this page (probes.csv, manifest.json, snapshots).</p>\n",
                   esc(str(d["generated"]["command"])));
  s += "<table id=\"manifests-table\"><tr><th>run</th><th>status</th><th>git</th><th>compiler, flags</th><th>case file (sha256)</th>"
       "<th>overrides</th><th>started (UTC)</th><th>threads</th><th>particles</th><th>steps</th><th>ms/step</th><th>wall (s)</th></tr>\n";
  for (const auto& m : d["manifests"])
    s += fmt::format("<tr><td>{}</td><td>{}</td><td><code>{}</code></td><td>{} <code>{}</code></td><td><code>{}</code><br><code class=\"small\">{}</code></td>"
                     "<td><code>{}</code></td><td>{}</td>{}{}{}{}{}</tr>\n",
                     esc(m["run"]), esc(str(m["status"])), esc(str(m.value("git_hash", json("")))), esc(str(m.value("compiler", json("")))),
                     esc(str(m.value("flags", json("")))), esc(str(m.value("case_file", json("")))), esc(str(m["case_sha256"])),
                     esc(str(m["sets"])), esc(str(m.value("started_utc", json("")))), td_num(m.value("threads", json(nullptr)), "{:.0f}"),
                     td_num(m.value("n_particles", json(nullptr)), "{:.0f}"), td_num(m.value("n_steps", json(nullptr)), "{:.0f}"),
                     td_num(m.value("ms_per_step", json(nullptr)), "{:.4f}"), td_num(m.value("wall_time_s", json(nullptr)), "{:.1f}"));
  s += "</table>\n<h3>Dependency versions</h3>\n<table id=\"dependencies\"><tr><th>package</th><th>version</th></tr>\n";
  for (const auto& [p, v] : d["dependency_versions"].items())
    s += fmt::format("<tr><td>{}</td><td><code>{}</code></td></tr>\n", esc(p), esc(str(v)));
  s += "</table>\n<p class=\"small\">Every number on this page is in <a href=\"metrics.json\">metrics.json</a>; the short version is "
       "<a href=\"report.md\">report.md</a>; the validation ledger of <code>wcbsmpm-validate</code> is in "
       "<a href=\"validation/claims.md\">validation/claims.md</a>.</p>\n";
  return s;
}

}  // namespace

std::string render_html(const json& d) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n", esc(d["title"]), css);
  s += header(d) + summary(d) + setup(d) + claims(d);
  s += "<h2 id=\"figures\">Figures</h2>\n<p>PNG on the page; click a figure for its SVG.</p>\n";
  s += figures(d, "fig4", "Surge front (the paper's Fig. 4)", "fig4");
  s += figures(d, "fig5", "Water levels (the paper's Fig. 5)", "fig5");
  s += figures(d, "fig6", "Velocity snapshots (the paper's Fig. 6)", "fig6");
  s += metrics(d) + tolerances(d) + sensitivity(d) + convergence(d) + grid_study(d) + impact_pressure(d) + cost(d) + roofline_html(d) + manifests(d);
  return s + "</body>\n</html>\n";
}

}  // namespace wcbsmpm::report
