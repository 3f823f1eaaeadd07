// Implementation of peer_section.hpp.
#include "report/peer_section.hpp"

#include "validation/verdict.hpp"

#include "report/claims_summary.hpp"
#include "report/text_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wcbsmpm::report {

using nlohmann::json;

namespace {

constexpr double same_cell_m = 1e-9;  ///< two nominal resolutions closer than this are one
const char* const gauge_names[] = {"H1", "H2", "H3", "H4"};
const char* const wcbsmpm_name = "WC-BSMPM";

bool same_cell(double a, double b) { return std::abs(a - b) < same_cell_m; }
json num_json(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
std::string str(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

/// A run's solver as text: the string, or an object's name (and version).
std::string solver_name(const json& run) {
  if (!run.contains("solver")) return "";
  const json& s = run["solver"];
  if (s.is_string()) return s.get<std::string>();
  if (s.is_object()) {
    std::string n = str(s, "name");
    if (!str(s, "version").empty()) n += " " + str(s, "version");
    return n;
  }
  return "";
}

/// The mean over H1–H4 of each gauge's pre-reflection H* RMS (mean over the ETSIN repeats the gauge has), from the
/// volume depth where the run has it (robust_rules), else the paper's rule. NaN if a gauge has none.
std::pair<double, std::string> gauge_rms_mean(const json& run) {
  const bool robust = run.contains("robust_rules") && run["robust_rules"].is_object() &&
                      run["robust_rules"].contains("gauges") && run["robust_rules"]["gauges"].is_object();
  const json& gauges = robust ? run["robust_rules"]["gauges"] : run.value("gauges", json::object());
  double sum = 0.0;
  for (const char* g : gauge_names) {
    if (!gauges.is_object() || !gauges.contains(g)) return {NAN, ""};
    const json pre = gauges[g].value("pre_reflection", json::object());
    double s = 0.0;
    int n = 0;
    for (const auto& [name, m] : pre.items())
      if (m.is_object() && m.contains("rms") && m["rms"].is_number()) s += m["rms"].get<double>(), ++n;
    if (n == 0) return {NAN, ""};
    sum += s / n;
  }
  return {sum / 4.0, robust ? "volume depth" : "paper's rule"};
}

/// The impact entry of impact_pressure.json for a run label (runs or peer_runs), null if none.
json impact_of(const json& impact_pressure, const std::string& label) {
  if (!impact_pressure.is_object()) return nullptr;
  for (const char* list : {"runs", "peer_runs"})
    for (const auto& r : impact_pressure.value(list, json::array()))
      if (str(r, "label") == label && r.contains("impact") && r["impact"].is_object()) return r["impact"];
  return nullptr;
}

/// One row of the table from a metrics.json run.
json run_row(const json& run, const json& impact_pressure, const std::string& group, const std::string& who) {
  const json settings = run.value("settings", json::object());
  const json cost = run.value("cost", json::object());
  const json front = run.value("front", json::object());
  const double wall = number_or_nan(cost.value("wall_time_s", json())),
               steps = number_or_nan(cost.value("n_steps", json())),
               particles = number_or_nan(cost.value("n_particles", json()));
  const double us = steps > 0 && particles > 0 ? wall * 1e6 / (steps * particles) : NAN;
  const auto [gauge, rule] = gauge_rms_mean(run);
  const json gate = settings.value("gate", json());
  const bool instantaneous = gate.is_null() || (gate.is_number() && gate.get<double>() == 0.0);
  json row = {{"group", group},
              {"who", who},
              {"solver", solver_name(run)},
              {"series", str(run, "series")},
              {"label", str(run, "label")},
              {"native", run.value("native", false)},
              {"release", instantaneous ? "instantaneous" : fmt::format("gate, {:g} m/s", gate.get<double>())},
              {"cell_m", settings.value("cell_m", json())},
              {"n_particles", num_json(particles)},
              {"threads", cost.value("threads", json())},
              {"front_rms", front.contains("window") ? front["window"].value("rms", json()) : json()},
              {"arrival_error", front.value("arrival_error", json())},
              {"gauge_rms_mean", num_json(gauge)},
              {"gauge_rule", rule},
              {"ms_per_step", cost.value("ms_per_step", json())},
              {"us_per_particle_step", num_json(us)},
              {"wall_time_s", num_json(wall)},
              {"s2_peak_filtered", nullptr},
              {"s2_band", nullptr}};
  const json impact = impact_of(impact_pressure, row["label"]);
  if (impact.is_object() && impact.value("present", false) && impact.contains("sensors") &&
      impact["sensors"].contains("S2")) {
    const json& s2 = impact["sensors"]["S2"];
    row["s2_peak_filtered"] = s2.value("peak_filtered_p_star", json());
    if (s2.contains("table2_p_star"))
      row["s2_band"] = {s2["table2_p_star"].value("p2_5", json()), s2["table2_p_star"].value("p97_5", json())};
  }
  return row;
}

/// The SRQs of a peer's grid study shown: the front's RMS and arrival, and each gauge's RMS (volume depth where the
/// series has it).
std::vector<std::string> key_srqs(const json& quantities) {
  std::vector<std::string> list = {"front_rms_L_star", "front_arrival_T_star"};
  for (const char* g : gauge_names) {
    const std::string vol = std::string(g) + "_rms_Hvol_star";
    list.push_back(quantities.contains(vol) ? vol : std::string(g) + "_rms_H_star");
  }
  return list;
}

json peer_grid_study(const json& grid_study, const std::string& series, const std::string& solver) {
  json e = {{"series", series}, {"solver", solver}, {"status", "not studied"}, {"why", nullptr}};
  if (!grid_study.is_object()) {
    e["why"] = "no validation/grid_study.json (wcbsmpm-validate --grid-study)";
    return e;
  }
  for (const auto& s : grid_study.value("peer_series", json::array())) {
    if (str(s, "series") != series) continue;
    e["status"] = "studied";
    e["cell_m"] = s.value("cell_m", json::array());
    json rows = json::array();
    const json quantities = s.value("quantities", json::object());
    for (const auto& name : key_srqs(quantities)) {
      if (!quantities.contains(name)) continue;
      const json& q = quantities[name];
      const json v = q.value("vv20", json());
      const json u_num = q.value("u_num", json());
      rows.push_back({{"quantity", name},
                      {"values", q.value("values", json::array())},
                      {"U", q.value("U", json())},
                      // u_num per resolution, finest first (as cell_m); a number where only one is given.
                      {"u_num", u_num.is_array() && !u_num.empty() ? u_num[0] : u_num},
                      {"verdict", v.is_object() ? v.value("verdict", json()) : json()},
                      {"meaning", v.is_object() ? v.value("meaning", json()) : json()},
                      {"E", v.is_object() ? v.value("E", json()) : json()},
                      {"u_val", v.is_object() ? v.value("u_val", json()) : json()}});
    }
    e["quantities"] = rows;
    return e;
  }
  // The tool's reason ("pysph-wcsph: 2 cell sizes …, at least 3 needed"), else a plain one.
  for (const auto& why : grid_study.value("skipped", json::array()))
    if (why.is_string() && why.get<std::string>().rfind(series + ":", 0) == 0) e["why"] = why;
  if (e["why"].is_null()) e["why"] = "the series is not in grid_study.json's peer_series";
  return e;
}

/// "A", "A and B", "A, B and C".
std::string joined(const std::vector<std::string>& list) {
  std::string s;
  for (std::size_t i = 0; i < list.size(); ++i) s += (i == 0 ? "" : i + 1 == list.size() ? " and " : ", ") + list[i];
  return s;
}

/// Distance of a value from a band [lo, hi] (0 inside), NaN without either.
double band_distance(const json& value, const json& band) {
  const double v = number_or_nan(value);
  if (!band.is_array() || band.size() != 2) return NAN;
  const double lo = number_or_nan(band[0]), hi = number_or_nan(band[1]);
  return v < lo ? lo - v : v > hi ? v - hi : v >= lo ? 0.0 : NAN;
}

/// u_num of the front L* RMS of a row's run at its Δ from grid_study.json: WC-BSMPM's order 2 ("orders") for its
/// paper-set-up rows, the series' entry ("peer_series") for a peer; null where the study has none (a sensitivity
/// run, a series with fewer than three resolutions, no reliable estimate).
json front_rms_u_num(const json& grid_study, const json& row) {
  if (!grid_study.is_object() || !row["cell_m"].is_number()) return nullptr;
  const bool native = row["native"].get<bool>();
  if (native && row["group"] != "wcbsmpm-q2") return nullptr;
  for (const auto& o : grid_study.value(native ? "orders" : "peer_series", json::array())) {
    if (native ? o.value("order", 0) != 2 : str(o, "series") != row["series"].get<std::string>()) continue;
    const json q = o.value("quantities", json::object()).value("front_rms_L_star", json());
    if (!q.is_object() || !q["cell_m"].is_array() || !q["u_num"].is_array()) return nullptr;
    for (std::size_t i = 0; i < q["cell_m"].size() && i < q["u_num"].size(); ++i)
      if (same_cell(q["cell_m"][i].get<double>(), row["cell_m"].get<double>()) && q["u_num"][i].is_number())
        return q["u_num"][i];
  }
  return nullptr;
}

/// The ordering of two front RMS values as a verdict (validation/verdict.hpp less_than, k = 2): "lower beyond k u",
/// "higher beyond k u" or "cannot tell", with u; "no u_num" where either value has none.
std::string front_rms_ordering(const json& w, const json& p) {
  const double a = number_or_nan(w["front_rms"]), b = number_or_nan(p["front_rms"]);
  const double ua = number_or_nan(w["front_rms_u_num"]), ub = number_or_nan(p["front_rms_u_num"]);
  if (!std::isfinite(ua) || !std::isfinite(ub)) return "no u_num for both, not judged";
  const validation::Comparison c = validation::less_than(a, ua, b, ub);
  const char* word = c.verdict == validation::Verdict::pass   ? "lower beyond k u"
                     : c.verdict == validation::Verdict::fail ? "higher beyond k u"
                                                              : "cannot tell";
  return fmt::format("u = {:.3g}, k = {:g}: {}", c.u, c.k, word);
}

/// "lower front L* RMS (0.054 against 0.213)": WC-BSMPM's value a against the peer's b, lower being better; the
/// word from the numbers (equal, or not comparable where one is missing).
std::string compared(double a, double b, const char* better, const char* worse, const std::string& what,
                     const std::string& a_text, const std::string& b_text) {
  const char* word = !std::isfinite(a) || !std::isfinite(b) ? "not comparable:" : a == b ? "equal" : a < b ? better : worse;
  return fmt::format("{} {} ({} against {})", word, what, a_text, b_text);
}

/// The paragraph: at each resolution that WC-BSMPM q = 2 and a peer series share, the numbers side by side; then
/// the claims' verdicts, "cannot tell" where one is INCONCLUSIVE.
std::string comparison_text(const json& section, const json& wcbsmpm_claims) {
  const json& rows = section["rows"];
  std::vector<std::string> sentences;
  for (const auto& w : rows) {
    if (!w["native"].get<bool>()) continue;
    for (const auto& p : rows) {
      if (p["native"].get<bool>() || !w["cell_m"].is_number() || !p["cell_m"].is_number() ||
          !same_cell(w["cell_m"], p["cell_m"]))
        continue;
      const auto v = [](const json& x) { return number_or_nan(x); };
      std::vector<std::string> parts = {
          compared(v(w["front_rms"]), v(p["front_rms"]), "lower", "higher", "front L\\* RMS",
                   num(w["front_rms"], "{:.3f}"), num(p["front_rms"], "{:.3f}") + "; " + front_rms_ordering(w, p)),
          compared(std::abs(v(w["arrival_error"])), std::abs(v(p["arrival_error"])), "smaller", "larger",
                   "arrival error", num(w["arrival_error"], "{:+.3f}"), num(p["arrival_error"], "{:+.3f}") + " T\\*"),
          compared(v(w["gauge_rms_mean"]), v(p["gauge_rms_mean"]), "lower", "higher", "gauge H\\* RMS",
                   num(w["gauge_rms_mean"], "{:.3f}"), num(p["gauge_rms_mean"], "{:.3f}"))};
      if (w["s2_peak_filtered"].is_number() && p["s2_peak_filtered"].is_number()) {
        const json band = p["s2_band"].is_array() ? p["s2_band"] : w["s2_band"];
        parts.push_back(compared(band_distance(w["s2_peak_filtered"], band), band_distance(p["s2_peak_filtered"], band),
                                 "closer to", "farther from",
                                 band.is_array() ? fmt::format("Table 2's S2 band {}–{}", num(band[0], "{:.2f}"),
                                                               num(band[1], "{:.2f}"))
                                                 : std::string("Table 2's S2 band"),
                                 "P\\* " + num(w["s2_peak_filtered"], "{:.2f}"), num(p["s2_peak_filtered"], "{:.2f}")));
      }
      parts.push_back(compared(v(w["us_per_particle_step"]), v(p["us_per_particle_step"]), "lower", "higher",
                               "cost per particle-step", num(w["us_per_particle_step"], "{:.3g}"),
                               num(p["us_per_particle_step"], "{:.3g}") + " µs; wall time " +
                                   num(w["wall_time_s"], "{:.0f}") + " against " + num(p["wall_time_s"], "{:.0f}") +
                                   " s, threads " + num(w["threads"], "{:g}") + " and " + num(p["threads"], "{:g}")));
      std::string s = fmt::format("At Δ = {:g} m {} against {}: ", w["cell_m"].get<double>(),
                                  md_text(w["who"].get<std::string>()), md_text(p["who"].get<std::string>()));
      for (std::size_t k = 0; k < parts.size(); ++k) s += (k == 0 ? "" : ", ") + parts[k];
      sentences.push_back(s + ".");
    }
  }
  std::string text;
  for (const auto& s : sentences) text += (text.empty() ? "" : " ") + s;
  if (sentences.empty())
    text = "WC-BSMPM q = 2 and the other solvers share no resolution in these runs, so no like-for-like comparison.";
  text += " Apart from the front RMS, whose ordering is judged against the two values' u_num, these are the measured "
          "differences, not judged against their uncertainties; the claims' verdicts (above) are:";
  // The verdicts, solver by solver: where one cannot be told, neither can the comparison.
  auto verdict_of = [](const json& claims, const std::string& id, const char* key) -> std::string {
    for (const auto& c : claims)
      if (str(c, "id") == id && c.contains(key) && c[key].is_object() && c[key]["verdict"].is_string())
        return c[key]["verdict"].get<std::string>();
    return "";
  };
  auto cell_of = [](const json& claims, const std::string& id, const char* key) -> std::string {
    for (const auto& c : claims)
      if (str(c, "id") == id && c.contains(key) && c[key].is_object() && c[key]["cell_m"].is_number())
        return fmt::format("{:g}", c[key]["cell_m"].get<double>());
    return "";
  };
  for (const auto& pc : section["claims"]) {
    const std::string peer = md_text(pc["solver"].get<std::string>());
    for (const char* id : {"C1", "C2"})
      for (const auto& [key, where] : {std::pair<const char*, const char*>{"at_paper_grid", "the paper's resolution"},
                                       std::pair<const char*, const char*>{"at_finest_grid", "the finest resolution"}}) {
        const std::string a = verdict_of(wcbsmpm_claims, id, key), b = verdict_of(pc["claims"], id, key);
        if (a.empty() && b.empty()) continue;
        const auto say = [](const std::string& v) {
          return v.empty() ? std::string("not judged") : v;
        };
        const std::string ca = cell_of(wcbsmpm_claims, id, key), cb = cell_of(pc["claims"], id, key);
        std::string cells;
        if (ca == cb && !ca.empty()) cells = " (Δ = " + ca + " m)";
        else if (!ca.empty() && !cb.empty()) cells = fmt::format(" (WC-BSMPM Δ = {} m, {} Δ = {} m)", ca, peer, cb);
        else if (!ca.empty() || !cb.empty()) cells = " (Δ = " + (ca.empty() ? cb : ca) + " m)";
        std::string s = fmt::format(" {} at {}{}: WC-BSMPM {}, {} {}", id, where, cells, say(a), peer, say(b));
        if (a == "INCONCLUSIVE" || b == "INCONCLUSIVE")
          s += ": cannot tell which agrees better with the experiment";
        else if (a != b && !a.empty() && !b.empty())
          s += fmt::format(": {} agrees and the other does not", a == "PASS" ? "WC-BSMPM" : peer);
        text += s + ".";
      }
  }
  return text;
}

}  // namespace

json time_to_solution(const json& rows, double threshold) {
  json out = json::array();
  std::vector<std::string> groups;
  for (const auto& r : rows)
    if (std::find(groups.begin(), groups.end(), r["group"].get<std::string>()) == groups.end())
      groups.push_back(r["group"]);
  for (const auto& g : groups) {
    std::vector<const json*> list;
    for (const auto& r : rows)
      if (r["group"] == g && r["cell_m"].is_number()) list.push_back(&r);
    std::stable_sort(list.begin(), list.end(),
                     [](const json* a, const json* b) { return (*a)["cell_m"].get<double>() > (*b)["cell_m"].get<double>(); });
    json cells = json::array();
    for (const json* r : list) cells.push_back((*r)["cell_m"]);
    const json* hit = nullptr;
    for (const json* r : list)
      if (const double rms = number_or_nan((*r)["front_rms"]); std::isfinite(rms) && rms <= threshold) {
        hit = r;
        break;
      }
    const json& first = list.empty() ? rows[0] : *list.front();
    json e = {{"group", g},          {"who", first.value("who", json())}, {"solver", first.value("solver", json())},
              {"series", first.value("series", json())}, {"threshold", threshold}, {"reached", hit != nullptr},
              {"cells_m", cells},    {"cell_m", nullptr}, {"front_rms", nullptr}, {"wall_time_s", nullptr},
              {"ms_per_step", nullptr}, {"us_per_particle_step", nullptr}, {"label", nullptr}};
    if (hit != nullptr)
      for (const char* k : {"cell_m", "front_rms", "wall_time_s", "ms_per_step", "us_per_particle_step", "label"})
        e[k] = (*hit)[k];
    out.push_back(std::move(e));
  }
  return out;
}

json peer_section(const json& metrics, const json& claims, const json& grid_study, const json& impact_pressure) {
  if (!metrics.is_object() || !metrics.contains("peer_runs") || !metrics["peer_runs"].is_array() ||
      metrics["peer_runs"].empty())
    return nullptr;
  json rows = json::array();
  // WC-BSMPM q = 2: the paper set-up at each Δ (fine to coarse as metrics.json lists them), then its
  // instantaneous-release sensitivity run if there is one.
  for (const auto& r : metrics.value("runs", json::array())) {
    const json s = r.value("settings", json::object());
    if (r.value("paper_setup", false) && s.value("order", 0) == 2)
      rows.push_back(run_row(r, impact_pressure, "wcbsmpm-q2", "WC-BSMPM q = 2"));
  }
  for (const auto& r : metrics.value("runs", json::array())) {
    const json s = r.value("settings", json::object());
    const json gate = s.value("gate", json());
    const bool no_gate = str(r, "variant").find("nogate") != std::string::npos ||
                         (!r.value("paper_setup", false) && gate.is_number() && gate.get<double>() == 0.0);
    if (s.value("order", 0) == 2 && no_gate)
      rows.push_back(run_row(r, impact_pressure, "wcbsmpm-q2-instantaneous", "WC-BSMPM q = 2, instantaneous release"));
  }
  std::vector<std::string> solvers;
  std::vector<std::pair<std::string, std::string>> series;  // (series, solver)
  std::vector<const json*> peers;
  for (const auto& r : metrics["peer_runs"]) peers.push_back(&r);
  // Per series, coarse to fine.
  std::stable_sort(peers.begin(), peers.end(), [](const json* a, const json* b) {
    const std::string sa = str(*a, "series"), sb = str(*b, "series");
    if (sa != sb) return sa < sb;
    return number_or_nan((*a)["settings"].value("cell_m", json())) > number_or_nan((*b)["settings"].value("cell_m", json()));
  });
  for (const json* r : peers) {
    const std::string solver = solver_name(*r), s = str(*r, "series");
    if (std::find(solvers.begin(), solvers.end(), solver) == solvers.end()) solvers.push_back(solver);
    if (std::find(series.begin(), series.end(), std::pair{s, solver}) == series.end()) series.emplace_back(s, solver);
    rows.push_back(run_row(*r, impact_pressure, "peer:" + s, solver + " (" + s + ")"));
  }
  for (auto& row : rows) row["front_rms_u_num"] = front_rms_u_num(grid_study, row);
  json sec = {{"solvers", solvers}, {"rows", rows}, {"threshold_front_rms", equal_front_rms}};
  // The peers' claims C1 and C2, with the two grid verdicts as the WC-BSMPM claims table shows them.
  json peer_claims = json::array();
  for (const auto& solver : solvers) {
    double finest = INFINITY;
    bool paper = false;
    for (const json* r : peers)
      if (solver_name(*r) == solver) {
        const double c = number_or_nan((*r)["settings"].value("cell_m", json()));
        if (std::isfinite(c)) finest = std::min(finest, c), paper = paper || same_cell(c, paper_cell_m);
      }
    json list = json::array();
    if (claims.is_object())
      for (const auto& s : claims.value("solvers", json::array()))
        if (str(s, "solver") == solver)
          for (auto c : s.value("claims", json::array()))
            if (str(c, "id") == "C1" || str(c, "id") == "C2") {
              add_grid_verdicts(c, finest, paper);
              list.push_back(std::move(c));
            }
    peer_claims.push_back({{"solver", solver}, {"claims", list}});
  }
  sec["claims"] = peer_claims;
  json studies = json::array();
  for (const auto& [s, solver] : series) studies.push_back(peer_grid_study(grid_study, s, solver));
  sec["grid_study"] = studies;
  sec["time_to_solution"] = time_to_solution(rows, equal_front_rms);
  sec["comparison"] = comparison_text(sec, claims.is_object() ? claims.value("claims", json::array()) : json::array());
  return sec;
}

json peer_section(const ReportInputs& in) {
  const fs::path ip = in.out / "validation" / "impact_pressure.json";
  return peer_section(in.validation_metrics, in.validation_claims, in.grid_study,
                      fs::exists(ip) ? read_json(ip) : json(nullptr));
}

std::string peer_markdown(const json& d) {
  if (!d.contains("peers") || !d["peers"].is_object()) return "";
  const json& p = d["peers"];
  std::vector<std::string> names;
  for (const auto& s : p["solvers"]) names.push_back(md_text(s.get<std::string>()));
  std::string s = fmt::format("\n## Appendix J. Another solver judged the same way: {}\n\n", joined(names));
  std::vector<std::string> series_list;
  bool all_instantaneous = true;
  for (const auto& r : p["rows"])
    if (!r["native"].get<bool>()) {
      series_list.push_back(md_text(r["series"].get<std::string>()));
      all_instantaneous = all_instantaneous && r["release"] == "instantaneous";
    }
  series_list.erase(std::unique(series_list.begin(), series_list.end()), series_list.end());
  s += fmt::format(
      "The runs of {} (series {}) came to wcbsmpm-validate in the run format `dambreak-run/1` and are judged with the "
      "same metrics, checks and uncertainties as WC-BSMPM's. ",
      joined(names), joined(series_list));
  if (all_instantaneous)
    s += "They release the column instantaneously (no gate), so they compare most directly with WC-BSMPM's "
         "instantaneous-release run; the experiment had a gate (lifted at about 2 m/s), as has WC-BSMPM's paper "
         "set-up.";
  else
    s += "The release of each run (gate or instantaneous) is in the table; the experiment had a gate (lifted at about "
         "2 m/s).";
  s += "\n\n";

  // 1. The runs side by side.
  std::string rules;
  for (const auto& r : p["rows"])
    if (!r["gauge_rule"].get<std::string>().empty() && rules.find(r["gauge_rule"].get<std::string>()) == std::string::npos)
      rules += (rules.empty() ? "" : ", ") + r["gauge_rule"].get<std::string>();
  json band = nullptr;
  for (const auto& r : p["rows"])
    if (r["s2_band"].is_array()) band = r["s2_band"];
  s += fmt::format(
      "| solver (series) | run | release | resolution (m) | particles | threads | front L\\* RMS, T\\* ∈ [0, 2.42] | "
      "arrival error (T\\*) | gauge H\\* RMS, mean H1–H4 | S2 first-impact peak P\\*, filtered (Table 2: {}) | ms per "
      "step | µs per particle-step | wall time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      band.is_array() ? num(band[0], "{:.2f}") + "–" + num(band[1], "{:.2f}") : "—");
  for (const auto& r : p["rows"]) {
    std::string gauge = num(r["gauge_rms_mean"], "{:.4f}");
    if (r["gauge_rule"] == "paper's rule") gauge += " (paper's rule)";
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                     md_cell(md_text(r["who"].get<std::string>())), md_cell(md_text(r["label"].get<std::string>())),
                     md_cell(md_text(r["release"].get<std::string>())), num(r["cell_m"], "{:g}"),
                     num(r["n_particles"], "{:.0f}"), num(r["threads"], "{:g}"), num(r["front_rms"], "{:.3f}"),
                     num(r["arrival_error"], "{:+.3f}"), gauge, num(r["s2_peak_filtered"], "{:.2f}"),
                     num(r["ms_per_step"], "{:.3g}"), num(r["us_per_particle_step"], "{:.3g}"),
                     num(r["wall_time_s"], "{:.0f}"));
  }
  s += fmt::format(
      "\nGauge H\\* RMS: against ETSIN 01 and 02 (their mean; H1: 01) on the pre-reflection windows, H\\* read as "
      "the volume depth where the run gives it (as claim C2 counts it), else by the paper's rule (the largest "
      "particle y; such a cell says so); rules in these rows: {}. µs per particle-step = wall time·10⁶ / (steps · particles). Arrival error: the run's arrival T\\* at "
      "the right wall minus the experiment's.\n",
      rules.empty() ? "—" : rules);

  // 2. The peers' claims.
  for (const auto& pc : p["claims"]) {
    s += fmt::format("\n### Claims C1 and C2 for {}\n\n", md_text(pc["solver"].get<std::string>()));
    if (pc["claims"].empty()) {
      s += "claims.json judges no claim for this solver.\n";
      continue;
    }
    s += claims_table_markdown(json{{"claims", pc["claims"]}});
  }

  // 3. The grid study of each peer series.
  s += "\n### Grid study of each series\n\n";
  for (const auto& g : p["grid_study"]) {
    const std::string who = md_text(g["solver"].get<std::string>()) + " (" + md_text(g["series"].get<std::string>()) + ")";
    if (g["status"] != "studied") {
      s += fmt::format("* {}: not studied: {}.\n", who, md_text(g["why"].get<std::string>()));
      continue;
    }
    s += fmt::format("\n{}:\n\n| quantity |", who);
    std::string rule = "|---|";
    for (const auto& c : g["cell_m"]) {
      s += fmt::format(" Δ = {} m |", num(c, "{:g}"));
      rule += "---|";
    }
    s += " U (finest) | u_num (finest) | V&V 20 at the finest (E, u_val) |\n" + rule + "---|---|---|\n";
    for (const auto& q : g["quantities"]) {
      s += "| " + md_cell(md_text(q["quantity"].get<std::string>())) + " |";
      for (std::size_t i = 0; i < g["cell_m"].size(); ++i)
        s += " " + (i < q["values"].size() ? num(q["values"][i], "{:.4g}") : std::string("—")) + " |";
      const std::string v = q["verdict"].is_string()
                                ? fmt::format("**{}** (E = {}, u_val = {})", q["verdict"].get<std::string>(),
                                              num(q["E"], "{:+.3g}"), num(q["u_val"], "{:.2g}"))
                                : std::string("—");
      s += fmt::format(" {} | {} | {} |\n", num(q["U"], "{:.3g}"), num(q["u_num"], "{:.3g}"), v);
    }
  }

  // 4. Time to solution at equal front error.
  s += fmt::format(
      "\n### Time to solution at equal front error (front L\\* RMS ≤ {:g})\n\n"
      "| solver (series) | resolutions run (m) | coarsest with L\\* RMS ≤ {:g} | its L\\* RMS | wall time (s) | µs per "
      "particle-step | ms per step |\n|---|---|---|---|---|---|---|\n",
      p["threshold_front_rms"].get<double>(), p["threshold_front_rms"].get<double>());
  for (const auto& t : p["time_to_solution"]) {
    std::string cells;
    for (const auto& c : t["cells_m"]) cells += (cells.empty() ? "" : ", ") + num(c, "{:g}");
    if (t["reached"].get<bool>())
      s += fmt::format("| {} | {} | Δ = {} m | {} | {} | {} | {} |\n", md_cell(md_text(t["who"].get<std::string>())),
                       cells, num(t["cell_m"], "{:g}"), num(t["front_rms"], "{:.3f}"), num(t["wall_time_s"], "{:.0f}"),
                       num(t["us_per_particle_step"], "{:.3g}"), num(t["ms_per_step"], "{:.3g}"));
    else
      s += fmt::format("| {} | {} | not reached at the resolutions run | — | — | — | — |\n",
                       md_cell(md_text(t["who"].get<std::string>())), cells);
  }

  // 5. The comparison in words.
  s += "\n### Where WC-BSMPM is better or worse on these numbers\n\n" + p["comparison"].get<std::string>() + "\n";
  return s;
}

}  // namespace wcbsmpm::report
