// Implementation of report_document.hpp: gathers the inputs into the report's JSON document.
#include "report/report_document.hpp"

#include "report/claims_summary.hpp"
#include "report/cost_claims.hpp"
#include "report/grid_study_section.hpp"
#include "report/impact_pressure_section.hpp"
#include "report/peer_section.hpp"
#include "report/roofline_section.hpp"
#include "report/text_format.hpp"
#include "validation/tolerances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>

namespace wcbsmpm::report {
namespace {

using nlohmann::json;
namespace tol = validation::tolerance;

bool same_cell(double a, double b) { return std::abs(a - b) < 1e-9; }

/// The manifest of the run folder whose path ends in folder (validation metrics store the path as given).
const RunRecord* run_record(const ReportInputs& in, const std::string& folder) {
  const std::string name = fs::path(folder).filename().string();
  for (const auto& r : in.runs)
    if (r.name == name) return &r;
  return nullptr;
}

/// What differs from the paper set-up, in words, from the validation "settings" of a run.
std::string describe_variant(const json& s) {
  std::vector<std::string> parts;
  if (s["gate"].is_null()) parts.push_back("no gate");
  else if (s["gate"].get<double>() == 0.0) parts.push_back("gate removed instantaneously");
  else if (s["gate"].get<double>() != 2.0) parts.push_back(fmt::format("gate lifted at {:g} m/s", s["gate"].get<double>()));
  if (s["sound_speed_m_per_s"].get<double>() != 100.0)
    parts.push_back(fmt::format("c = {:g} m/s", s["sound_speed_m_per_s"].get<double>()));
  if (!s["cfl"].is_null()) parts.push_back(fmt::format("CFL-controlled Δt, C = {:g}", s["cfl"].get<double>()));
  else if (!s["fixed_dt_s"].is_null() && s["fixed_dt_s"].get<double>() != 1e-5)
    parts.push_back(fmt::format("Δt = {:g} s", s["fixed_dt_s"].get<double>()));
  if (s["particles_per_cell"].get<int>() != 2) parts.push_back(fmt::format("ppc = {}", s["particles_per_cell"].get<int>()));
  if (s["clamp_negative_pressure"].get<bool>()) parts.push_back("negative pressure clamped");
  // Runs of the first revision's boundary model (SPEC §2.4 before its revision).
  if (s.value("gate_contact", "extent") == "centre") parts.push_back("gate stops particle centres");
  if (s.value("wall_contact", "separable") == "holding") parts.push_back("walls hold the fluid both ways");
  // Not the paper's model: a bed shear stress (walls.bed_drag), to test what brakes the front's tip.
  if (s.value("bed_drag", 0.0) != 0.0) parts.push_back(fmt::format("bed drag C_f = {:g}", s.value("bed_drag", 0.0)));
  if (s.value("placement", "uniform") == "gauss") parts.push_back("Gauss–Legendre layout");
  if (s.value("tank_height_m", 0.6) != 0.6) parts.push_back(fmt::format("tank {:g} m high", s.value("tank_height_m", 0.6)));
  std::string text;
  for (const auto& p : parts) text += (text.empty() ? "" : ", ") + p;
  return text.empty() ? "paper set-up" : text;
}

// ---- set-up ---------------------------------------------------------------------------------------

json setup_section(const ReportInputs& in) {
  const json& vruns = in.validation_metrics["runs"];
  // The reference run for the case values: a paper-set-up run, q = 2 if there is one.
  const json* ref = nullptr;
  for (const auto& r : vruns)
    if (r["paper_setup"].get<bool>() && (ref == nullptr || r["settings"]["order"].get<int>() == 2)) ref = &r;
  json s = json::object();
  std::vector<double> cells;
  std::vector<int> orders;
  json spacing = json::object();
  for (const auto& r : vruns) {
    if (!r["paper_setup"].get<bool>()) continue;
    const double c = r["settings"]["cell_m"];
    if (std::none_of(cells.begin(), cells.end(), [c](double x) { return same_cell(x, c); })) cells.push_back(c);
    const int q = r["settings"]["order"];
    if (std::find(orders.begin(), orders.end(), q) == orders.end()) orders.push_back(q);
    spacing[fmt::format("{:g}", c)] = r["settings"]["spacing_x_m"];
  }
  std::sort(cells.rbegin(), cells.rend());
  std::sort(orders.begin(), orders.end());
  s["cells_m"] = cells;
  s["orders"] = orders;
  s["actual_spacing_x_m"] = spacing;
  if (ref == nullptr) return s;
  const RunRecord* rec = run_record(in, (*ref)["folder"]);
  if (rec == nullptr || rec->manifest.is_null()) return s;
  const json& m = rec->manifest;
  const json& c = m["case"];
  s["reference_run"] = rec->name;
  s["case_file"] = m.value("case_file", "");
  s["case"] = c;
  s["time_step_s"] = m.value("time_step_s", json(nullptr));
  double max_cfl = 0.0;
  for (const auto& r : in.runs)
    if (!r.manifest.is_null() && r.manifest.contains("max_cfl_observed"))
      max_cfl = std::max(max_cfl, r.manifest["max_cfl_observed"].get<double>());
  s["max_cfl_observed"] = max_cfl;
  const double h0 = c["reference"]["h0"], g = std::abs(c["gravity"][1].get<double>());
  s["t_star_end"] = c["time"]["end"].get<double>() * std::sqrt(g / h0);
  s["modelling_choices"] = in.modelling_choices;
  s["measurement_rules"] = in.measurement_rules;
  return s;
}

// ---- claims -------------------------------------------------------------------------------------------

json claims_section(const ReportInputs& in) {
  json out = json::array();
  const json& vc = in.validation_claims["claims"];
  const double length = 1.61, height = 0.6;  // the shipped case's tank, used by `wcbsmpm bench`
  for (const auto& c : vc) {
    const std::string id = c["id"];
    if (id == "C5" || id == "C6") {
      if (in.bench.empty()) {
        json copy = c;
        copy["source"] = "wcbsmpm-validate (no bench.csv: not measured)";
        out.push_back(copy);
      } else {
        out.push_back(id == "C5" ? claim_c5(in.bench) : claim_c6(in.bench, length, height));
      }
    } else {
      json copy = c;
      copy["source"] = "wcbsmpm-validate";
      out.push_back(copy);
    }
  }
  // The finest Δ of the paper's set-up that ran, and whether the paper's own Δ did.
  double finest = INFINITY;
  bool paper_run = false;
  for (const auto& r : in.validation_metrics["runs"])
    if (r["paper_setup"].get<bool>()) {
      finest = std::min(finest, r["settings"]["cell_m"].get<double>());
      paper_run = paper_run || same_cell(r["settings"]["cell_m"], paper_cell_m);
    }
  for (auto& c : out) add_grid_verdicts(c, finest, paper_run);
  return out;
}

// ---- sensitivity -------------------------------------------------------------------------------------------

json sensitivity_section(const json& vruns) {
  json rows = json::array();
  auto row = [](const json& r, const json* base) {
    json j = {{"label", r["label"]},
              {"description", describe_variant(r["settings"])},
              {"order", r["settings"]["order"]},
              {"cell_m", r["settings"]["cell_m"]},
              {"status", r["status"]},
              {"front_rms", r["front"]["window"]["rms"]},
              {"arrival_error", r["front"]["arrival_error"]},
              {"gauge_score", r["gauge_score"]},
              {"ms_per_step", r["cost"]["ms_per_step"]}};
    if (base != nullptr) {
      j["baseline"] = (*base)["label"];
      j["front_rms_change"] = number_or_nan(r["front"]["window"]["rms"]) - number_or_nan((*base)["front"]["window"]["rms"]);
      j["gauge_score_change"] = number_or_nan(r["gauge_score"]) - number_or_nan((*base)["gauge_score"]);
      for (const char* k : {"front_rms_change", "gauge_score_change"})
        if (!std::isfinite(j[k].get<double>())) j[k] = nullptr;
    }
    return j;
  };
  std::vector<const json*> baselines;
  for (const auto& r : vruns) {
    if (r["paper_setup"].get<bool>()) continue;
    const json* base = nullptr;
    for (const auto& b : vruns)
      if (b["paper_setup"].get<bool>() && b["settings"]["order"] == r["settings"]["order"] &&
          same_cell(b["settings"]["cell_m"], r["settings"]["cell_m"]))
        base = &b;
    if (base != nullptr && std::find(baselines.begin(), baselines.end(), base) == baselines.end()) {
      baselines.push_back(base);
      rows.push_back(row(*base, nullptr));
    }
    rows.push_back(row(r, base));
  }
  return rows;
}

// ---- cost -------------------------------------------------------------------------------------------------------

json cost_section(const ReportInputs& in) {
  json rows = json::array();
  for (const auto& b : in.bench)
    rows.push_back({{"dim", b.dim},
                    {"order", b.order},
                    {"cell_m", b.cell_m},
                    {"cells", bench_cells(b.cell_m, 1.61, 0.6)},
                    {"n_particles", b.n_particles},
                    {"n_dofs", b.n_dofs},
                    {"threads", b.threads},
                    {"steps", b.steps},
                    {"ms_per_step", b.ms_per_step},
                    {"ms_per_step_mean", b.ms_per_step_mean},
                    // The windows' interval of the median (bench.csv ms_per_step_low, _high); null when not measured.
                    {"ms_per_step_low", std::isnan(b.ms_low) ? json(nullptr) : json(b.ms_low)},
                    {"ms_per_step_high", std::isnan(b.ms_high) ? json(nullptr) : json(b.ms_high)},
                    {"paper_ms", b.paper_ms > 0 ? json(b.paper_ms) : json(nullptr)},
                    // Like with like: the paper's Table 1 is 3D one cell thick, so only 3D rows get the ratio.
                    {"paper_over_this", b.paper_ms > 0 && b.dim == 3 ? json(b.paper_ms / b.ms_per_step) : json(nullptr)},
                    {"status", b.ok() ? "ok" : "failed"},
                    {"failed_at_s", b.ok() ? json(nullptr) : json(b.failed_at_s)},
                    {"failure", b.failure}});
  return {{"bench_csv", in.bench.empty() ? json(nullptr) : json("bench/bench.csv")},
          {"conditions", in.bench_conditions},
          {"paper_table_1_ms",
           {{"0.01", {15.802, 24.296, 36.592}}, {"0.02", {3.590, 5.890, 9.032}}, {"0.04", {0.949, 1.636, 2.070}}}},
          {"paper_machine", "serial Intel Fortran, Xeon Gold 6226R 2.9 GHz, 3D one cell thick, 2×2×2 particles per cell"},
          {"rows", rows}};
}

// ---- figures ------------------------------------------------------------------------------------------------

/// A command line as the report prints it: the output folder's absolute path replaced by its path from the
/// repository root when it lies inside it, else by OUT (the page says what OUT is); other paths in the repository
/// from its root.
std::string relative_command(std::string command, const fs::path& out, const fs::path& source_dir) {
  const std::string abs_out = fs::absolute(out).lexically_normal().string();
  const fs::path rel = fs::absolute(out).lexically_normal().lexically_relative(fs::absolute(source_dir).lexically_normal());
  const std::string to = !source_dir.empty() && !rel.empty() && rel.string().rfind("..", 0) != 0 ? rel.string() : "OUT";
  for (auto p = command.find(abs_out); p != std::string::npos; p = command.find(abs_out, p + to.size()))
    command.replace(p, abs_out.size(), to);
  // Other paths in the repository (e.g. --build BUILD) from its root.
  if (!source_dir.empty()) {
    const std::string root = fs::absolute(source_dir).lexically_normal().string() + "/";
    for (auto p = command.find(root); p != std::string::npos; p = command.find(root, p)) command.erase(p, root.size());
  }
  return command;
}

/// The caption's sentence on the other solvers' curves of a figure at Δ = cell (generate_report.sh draws the peer runs
/// at that resolution dashed in grey), "" when none ran there.
std::string peer_curves_note(const ReportInputs& in, const std::string& cell) {
  if (cell.empty()) return "";
  std::string names;
  for (const auto& p : in.validation_metrics.value("peer_runs", json::array()))
    if (p.contains("settings") && same_cell(p["settings"]["cell_m"].get<double>(), std::stod(cell)))
      names += (names.empty() ? "" : ", ") + p.value("series", std::string()) + " (" + p.value("solver", std::string()) + ")";
  if (names.empty()) return "";
  return " Dashed grey: another solver at the same resolution, " + names +
         ", released at once (no gate), so it compares most directly with WC-BSMPM's instantaneous-release run "
         "(Appendix J).";
}

json figure_entry(const ReportInputs& in, const std::string& stem, const fs::path& source_dir) {
  std::smatch m;
  std::string title = stem, caption;
  static const std::regex cell_re("_d([0-9.]+)$");
  const std::string cell = std::regex_search(stem, m, cell_re) ? m[1].str() : "";
  // The grid study's finest Δ: Figs. 4 and 5 draw its ±U there (generate_report.sh passes it for that Δ only).
  double finest = INFINITY;
  if (in.grid_study.is_object())
    for (const auto& o : in.grid_study["orders"]) finest = std::min(finest, o["cell_m"][0].get<double>());
  const bool at_finest = std::isfinite(finest) && fmt::format("{:g}", finest) == cell;
  if (stem.rfind("fig4_front", 0) == 0) {
    title = fmt::format("Fig. 4 — surge front L*(T*), Δ = {} m", cell);
    caption = fmt::format(
        "Front position L* = L/h0 against T* = t·√(g/h0) for q = 1 (dashed), 2 (solid), 3 (dash-dot). Open circles: "
        "the experiment (one digitised series); grey band: ± {:g} L*, its digitisation uncertainty. Dotted line: the "
        "right wall.",
        experiment_front_u);
    if (at_finest)
      caption += " Bars: ±U of the grid study on this, its finest grid (L* at T* = 1, 1.5, 2 and the arrival T* at "
                 "the wall; Appendix B).";
  } else if (stem.rfind("fig5_gauges", 0) == 0) {
    title = fmt::format("Fig. 5 — water levels H*(T*) at H1–H4, Δ = {} m", cell);
    caption = "(a)–(d): H* = h/h0 at the gauges x = 0.300, 0.865, 1.114, 1.3625 m for q = 1, 2, 3. Points: the "
              "experiment's repeats ETSIN 01 (black circles) and 02 (grey squares), every third sample; grey band: "
              "their scatter, the range of the two repeats at each T* on a common grid (H1 has one repeat, no band). "
              "The y-axis covers every simulated reading. Shaded from "
              "T* = 6 (5.5 at H4): after the reflected wave returns, not validated.";
    if (at_finest)
      caption += fmt::format(" Error bars, every {}th probe sample: H* ± U of the grid study on this, its finest grid, "
                             "pointwise (each sample's H* on every grid through the SRQs' procedure; the data-range rule "
                             "U = 3ΔM where the grids oscillate, so the bars are long where the surge arrives); "
                             "Appendix B.",
                             gauge_band_stride);
  } else if (stem.rfind("fig6_snapshots", 0) == 0) {
    title = fmt::format("Fig. 6 — particles coloured by speed, Δ = {} m", cell);
    caption = "Rows: q = 1, 2, 3; columns: t = 0.32, 0.41, 0.46 s (T* = 1.83, 2.34, 2.63), the paper's instants; "
              "one colour scale |v| (m/s) for all panels. No experimental velocity field ships, so this figure is "
              "qualitative (claim C7). PNG only: a vector file of every particle is tens of MB at the finest Δ.";
  } else if (stem == "fig7_cost") {
    title = "Fig. 7 / Table 1 — ms per step against cell size";
    caption = "Like with like: median wall-clock ms per step of wcbsmpm bench (serial) for q = 1, 2, 3 in 3D one cell "
              "thick, 2×2×2 particles per cell (filled circles), and the paper's Table 1 in the same set-up (open "
              "diamonds, serial Fortran on a Xeon Gold 6226R). Log–log; a slope of −2 against Δ is linear in the "
              "number of cells. The 2D rows are in the cost table.";
  } else if (stem == "fig_convergence") {
    title = "Convergence — error against Δ per order, with fitted slopes";
    caption = "Errors of the convergence suite (ctest -L convergence) against the mesh size, log–log; lines: "
              "least-squares fits over the three finest levels, slope p in the legend.";
  } else if (stem == "fig_grid_convergence") {
    title = "Grid convergence — the front quantities against Δ, with the extrapolated values";
    caption = "Front position L* at T* = 1, 1.5, 2 and the arrival T* at the right wall of the paper's set-up against the "
              "cell size Δ for q = 1 (blue), 2 (red), 3 (green), from the grid study (validation/grid_study.json). "
              "Triangles at Δ = 0, with a dotted line to the coarsest grid: each order's extrapolated value (Eça & "
              "Hoekstra φ_0 with four grids, Celik φ_ext with three; none where the three-grid data-range rule applies, "
              "no asymptotic range); grey line: the experiment. A missing point: the run does not give the quantity.";
  } else if (stem.rfind("fig_pressure_s2_d", 0) == 0) {
    const std::string pcell = stem.substr(std::string("fig_pressure_s2_d").size());
    title = fmt::format("Fig. 31 (Lobovský et al. 2014) — pressure at S2 against the experiment's band, Δ = {} m", pcell);
    caption = impact_pressure_caption(pcell);
  } else if (stem == "fig_roofline") {
    title = "Roofline — achieved GFLOP/s of the kernels against their arithmetic intensity";
    caption = roofline_caption();
  } else if (stem == "fig_sensitivity") {
    title = "Sensitivity — front and gauge errors of the modelling variants";
    caption = "Front L* RMS (T* ∈ [0, 2.42]) and gauge score (mean pre-reflection H* RMS) of the paper set-up and of "
              "each variant (one change at a time); dashed lines: the tolerances of the paper set-up.";
  }
  if (stem.rfind("fig4_front_d", 0) == 0 || stem.rfind("fig5_gauges_d", 0) == 0 ||
      stem.rfind("fig_pressure_s2_d", 0) == 0) {
    const std::string pcell =
        stem.rfind("fig_pressure_s2_d", 0) == 0 ? stem.substr(std::string("fig_pressure_s2_d").size()) : cell;
    caption += peer_curves_note(in, pcell);
  }
  json e = {{"stem", stem}, {"title", title}, {"caption", caption}};
  for (const char* ext : {"png", "svg"}) {
    const fs::path p = in.out / "figures" / (stem + "." + ext);
    e[ext] = fs::exists(p) ? json("figures/" + stem + "." + ext) : json(nullptr);
  }
  e["command"] = nullptr;
  for (const auto& c : in.figure_commands)
    if (c.stem == stem) e["command"] = relative_command(c.command, in.out, source_dir);
  return e;
}

json figures_section(const ReportInputs& in, const fs::path& source_dir) {
  json figs = json::array();
  for (const auto& s : in.figure_stems) figs.push_back(figure_entry(in, s, source_dir));
  // Journal order: 4, 5, 6 per Δ (coarse last), 7, convergence, sensitivity.
  std::stable_sort(figs.begin(), figs.end(), [](const json& a, const json& b) { return a["stem"] < b["stem"]; });
  return figs;
}

// ---- manifests ------------------------------------------------------------------------------------------------

json manifests_section(const ReportInputs& in) {
  json rows = json::array();
  for (const auto& r : in.runs) {
    json j = {{"run", r.name}, {"folder", "runs/" + r.name}, {"case_sha256", r.case_sha256}, {"sets", r.sets}};
    if (r.manifest.is_null()) {
      j["status"] = "no manifest";
    } else {
      const json& m = r.manifest;
      j["status"] = m.value("status", "");
      j["git_hash"] = m.contains("solver") ? m["solver"].value("git_hash", "") : "";
      j["solver_version"] = m.contains("solver") ? m["solver"].value("version", "") : "";
      j["compiler"] = m.contains("build") ? m["build"].value("compiler", "") : "";
      j["flags"] = m.contains("build") ? m["build"].value("flags", "") : "";
      j["build_type"] = m.contains("build") ? m["build"].value("build_type", "") : "";
      j["case_file"] = m.value("case_file", "");
      j["started_utc"] = m.value("started_utc", "");
      j["finished_utc"] = m.value("finished_utc", "");
      j["threads"] = m.value("threads", 0);
      j["n_particles"] = m.value("n_particles", 0);
      j["n_steps"] = m.value("n_steps", 0);
      j["ms_per_step"] = m.value("ms_per_step", 0.0);
      j["wall_time_s"] = m.value("wall_time_s", 0.0);
      // A number, or "cfl" for a CFL-controlled run.
      j["time_step_s"] = m.contains("time_step_s") ? m["time_step_s"] : json(nullptr);
      j["spacing_m"] = m.contains("grid") ? m["grid"].value("spacing_m", json::array()) : json::array();
    }
    rows.push_back(std::move(j));
  }
  return rows;
}

// ---- the honest summary ---------------------------------------------------------------------------------------

/// "C3 (…) is contradicted at Δ = 0.02 m: quantity is value against ≤ reference (E = …, u = …, k = 2)", for a grid
/// verdict with a deciding comparison.
std::string claim_finding(const json& c, const char* key, const char* how) {
  const json& l = c[key];
  const json& k = l["deciding"];
  return fmt::format("{} ({}) {} at Δ = {}: {} is {} against {} {} (E = {}, u = {}, k = {}).", c["id"].get<std::string>(),
                     short_claim(c), how,
                     l["cell_m"].is_number() ? fmt::format("{:g} m", l["cell_m"].get<double>()) : "every Δ",
                     k["quantity"].get<std::string>(), num(k["value"], "{:.3g}"), k.value("relation", std::string()),
                     num(k["reference"], "{:.3g}"), num(k["E"], "{:+.3g}"), num(k["u"], "{:.2g}"),
                     num(k.value("k", json()), "{:g}"));
}

/// At most about eight plain sentences of where the solver and the paper or the experiment disagree: the claims that
/// fail (those that cannot be told are in the answer above), the grid study's model-error comparisons, the impact
/// pressure, the literature claims that do not pass, and the cost.
/// "C1", "C1 and C3", "C1, C3 and C4".
std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) s += (i == 0 ? "" : i + 1 == ids.size() ? " and " : ", ") + ids[i];
  return s;
}

json findings(const json& d) {
  json f = json::array();
  // Contradicted claims without a deciding comparison (an older claims.json), by the Δ where they fail.
  std::map<std::string, std::vector<std::string>> contradicted_at;
  for (const auto& c : d["claims"]) {
    const std::string paper = c["at_paper_grid"]["verdict"].is_string() ? c["at_paper_grid"]["verdict"] : "";
    const std::string finest = c["at_finest_grid"]["verdict"].is_string() ? c["at_finest_grid"]["verdict"] : "";
    const char* key = paper == "FAIL" ? "at_paper_grid" : finest == "FAIL" ? "at_finest_grid" : nullptr;
    if (key != nullptr && c[key]["deciding"]["quantity"].is_string()) f.push_back(claim_finding(c, key, "is contradicted"));
    else if (key != nullptr)
      contradicted_at[c[key]["cell_m"].is_number() ? fmt::format("Δ = {:g} m", c[key]["cell_m"].get<double>())
                                                   : "every Δ"].push_back(c["id"]);
  }
  if (!contradicted_at.empty()) {
    std::string where;
    for (const auto& [cell, ids] : contradicted_at) where += fmt::format("{}{} at {}", where.empty() ? "" : "; ", joined(ids), cell);
    f.push_back(fmt::format("Contradicted by their checks (claims.json gives no E, u): {} (Appendix A).", where));
  }
  const json& g = d["grid_study"];
  if (g["status"] == "measured" && !g["model_error_findings"].empty()) {
    std::map<int, int> per_order;
    for (const auto& m : g["model_error_findings"]) ++per_order[m["order"].get<int>()];
    std::string list;
    for (const auto& [q, n] : per_order)
      list += fmt::format("{}{}{} at q = {}", list.empty() ? "" : ", ", n, list.empty() ? " quantities" : "", q);
    f.push_back(fmt::format("The grid study's V&V 20 comparison at its finest grid resolves a model error (0 outside "
                            "E ± k u_val, k = 2: beyond the numerical, input and experimental uncertainties) for {} "
                            "(Appendix B).",
                            list));
  }
  if (d["impact_pressure"]["status"] == "measured") f.push_back(d["impact_pressure"]["finding"]);
  if (d["literature_claims"].is_array()) {
    std::string list;
    for (const auto& c : d["literature_claims"])
      if (c["verdict"] != "PASS")
        list += fmt::format("{}{} {}", list.empty() ? "" : "; ", c["id"].get<std::string>(), c["verdict"].get<std::string>());
    if (!list.empty()) f.push_back("Convergence claims of the MPM literature not confirmed here: " + list + " (Appendix F).");
  }
  double lo = INFINITY, hi = 0;
  for (const auto& r : d["cost"]["rows"])
    if (!r["paper_over_this"].is_null()) {
      lo = std::min(lo, r["paper_over_this"].get<double>());
      hi = std::max(hi, r["paper_over_this"].get<double>());
    }
  if (hi > 0)
    f.push_back(fmt::format("Cost, 3D one cell thick on both sides: the paper's serial times per step are {:.1f}× to "
                            "{:.1f}× this code's serial times (another machine, compiler and implementation: only the "
                            "growth with order and cells is a claim, C5 and C6).",
                            lo, hi));
  return f;
}

/// Every string of j with the absolute prefixes (the output folder, the repository root) made relative: the report
/// names files from its own folder or from the repository, never by this machine's paths.
void relativise_paths(json& j, const std::vector<std::string>& prefixes) {
  if (j.is_string()) {
    std::string& s = j.get_ref<std::string&>();
    for (const auto& p : prefixes)
      for (auto at = s.find(p); at != std::string::npos; at = s.find(p, at)) s.erase(at, p.size());
  } else if (j.is_structured()) {
    for (auto& v : j) relativise_paths(v, prefixes);
  }
}

}  // namespace

json build_document(const ReportInputs& in, const ConvergenceResults& convergence, const ReportContext& ctx) {
  json d;
  d["tool"] = "wcbsmpm-report";
  d["title"] = report_title;
  d["generated"] = {{"utc", ctx.generated_utc},
                    {"mode", ctx.mode},
                    {"command", ctx.command},
                    {"elapsed_s", ctx.elapsed_s > 0 ? json(ctx.elapsed_s) : json(nullptr)},
                    {"output_folder", in.out.string()}};
  d["citations"] = {{"paper", paper_citation}, {"experiment", experiment_citation}};
  d["setup"] = setup_section(in);
  d["claims"] = claims_section(in);
  d["convergence"] = to_json(convergence);
  d["literature_claims"] = convergence.literature_claims;
  json counts = {{"PASS", 0}, {"FAIL", 0}, {"INCONCLUSIVE", 0}};
  for (const auto& c : d["claims"]) counts[c["verdict"].get<std::string>()] = counts[c["verdict"].get<std::string>()].get<int>() + 1;
  d["verdict_counts"] = counts;
  d["validation"] = {{"definitions", in.validation_metrics["definitions"]},
                     {"experiment", in.validation_metrics["experiment"]},
                     {"runs", in.validation_metrics["runs"]}};
  d["sensitivity"] = sensitivity_section(in.validation_metrics["runs"]);
  d["cost"] = cost_section(in);
  d["figures"] = figures_section(in, ctx.source_dir);
  d["manifests"] = manifests_section(in);
  json deps = json::object();
  for (const auto& [p, v] : in.dependency_versions) deps[p] = v;
  d["dependency_versions"] = deps;
  d["grid_study"] = grid_study_section(in);
  d["impact_pressure"] = impact_pressure_section(in);
  d["findings"] = findings(d);
  d["roofline"] = roofline_section(in);
  // Other solvers' runs (metrics.json peer_runs), null without them.
  d["peers"] = peer_section(in);
  // The output folder first: it may lie inside the repository.
  std::vector<std::string> prefixes = {fs::absolute(in.out).lexically_normal().string() + "/"};
  if (!ctx.source_dir.empty()) prefixes.push_back(fs::absolute(ctx.source_dir).lexically_normal().string() + "/");
  // The sections the page prints from; "validation" and "claims" stay the validation tool's own copies.
  for (const char* k : {"setup", "manifests", "convergence", "grid_study", "figures", "impact_pressure", "roofline", "cost"})
    relativise_paths(d[k], prefixes);
  d["generated"]["command"] = relative_command(d["generated"]["command"], in.out, ctx.source_dir);
  return d;
}

std::string sensitivity_csv(const json& document) {
  auto csv_num = [](const json& v) { return std::isfinite(number_or_nan(v)) ? fmt::format("{:.6g}", v.get<double>()) : std::string("NaN"); };
  std::string s = "label,description,front_rms,arrival_error,gauge_score\n";
  for (const auto& r : document["sensitivity"]) {
    // Each group's baseline and variants at one q and Δ: say which, so the figure's rows read alone.
    std::string desc = fmt::format("q = {}, Δ = {:g} m: {}", r["order"].get<int>(), r["cell_m"].get<double>(),
                                   r["description"].get<std::string>());
    std::replace(desc.begin(), desc.end(), ',', ';');
    s += fmt::format("{},\"{}\",{},{},{}\n", r["label"].get<std::string>(), desc, csv_num(r["front_rms"]),
                     csv_num(r["arrival_error"]), csv_num(r["gauge_score"]));
  }
  return s;
}

}  // namespace wcbsmpm::report
