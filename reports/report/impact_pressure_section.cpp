// Implementation of impact_pressure_section.hpp.
#include "report/impact_pressure_section.hpp"

#include "report/text_format.hpp"
#include "validation/impact_pressure.hpp"
#include "validation/run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace wcbsmpm::report {

using nlohmann::json;

namespace {

constexpr double paper_cell_m = 0.02;  ///< Lobovský's Fig. 31 comparison is drawn at the paper's grid
constexpr double same_cell_m = 1e-9;   ///< two nominal Δ closer than this are one grid
const char* const sensor_names[] = {"S1", "S2", "S3", "S4"};

double ratio(const json& a, const json& b) {
  const double x = number_or_nan(a), y = number_or_nan(b);
  return std::isfinite(x) && std::isfinite(y) && y != 0.0 ? x / y : std::numeric_limits<double>::quiet_NaN();
}
json num_json(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

/// "a–b" of the finite values of list, with the spec; "—" if none.
std::string range_text(const std::vector<double>& list, const char* spec) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : list)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!std::isfinite(lo)) return "—";
  return lo == hi ? num(lo, spec) : num(lo, spec) + "–" + num(hi, spec);
}

}  // namespace

json impact_pressure_section(const ReportInputs& in) {
  const fs::path path = in.out / "validation" / "impact_pressure.json";
  if (!fs::exists(path))
    return {{"status", "not measured"},
            {"why", "no validation/impact_pressure.json (wcbsmpm-validate writes it for runs with pressure.csv)"}};
  const json src = read_json(path);
  const validation::ImpactDefinitions d{};
  json s = {{"status", "measured"}, {"source", "validation/impact_pressure.json"}};
  json windows = json::array();
  for (const auto& [a, b] : d.history_windows) windows.push_back({a, b});
  s["definitions"] = {{"p_star", "P/(ρ0 g h0)"},
                      {"impact_level_p_star", d.impact_level},
                      {"window_before_t_star", d.before},
                      {"window_after_t_star", d.after},
                      {"filter", "centred moving mean over filter_cells·Δ/(2√(g h0)) (the cell-crossing time at "
                                 "Ritter's front speed), of the 20 kHz samples' means"},
                      {"filter_cells", d.filter_cells},
                      {"s2_history_windows_t_star", windows},
                      {"late_t_star", {d.late_begin, d.late_end}},
                      {"late_tolerance", d.late_tolerance},
                      {"wall_gauge", d.wall_gauge}};
  json runs = json::object(), table2 = json::object();
  json band_impact = json(nullptr), band_impulse = json(nullptr);
  std::vector<double> s2_over_hi, impulse_ratio, late_ratio;
  for (const auto& r : src.value("runs", json::array())) {
    const json& m = r["impact"];
    json row = {{"order", r["order"]}, {"cell_m", r["cell_m"]}, {"impact", m}};
    if (m.value("present", false)) {
      band_impact = m["band_impact_t_star"];
      band_impulse = m["band_median_impulse_pa_s"];
      for (const char* name : sensor_names)
        if (m["sensors"].contains(name) && m["sensors"][name].contains("table2_p_star"))
          table2[name] = m["sensors"][name]["table2_p_star"];
      const json& s2 = m["sensors"]["S2"];
      const double over = ratio(s2["peak_filtered_p_star"], s2["table2_p_star"]["p97_5"]);
      const double imp = ratio(s2["impulse_pa_s"], m["band_median_impulse_pa_s"]);
      const double t = number_or_nan(m["impact_t_star"]);
      row["s2"] = {{"filtered_peak_over_p97_5", num_json(over)},
                   {"impulse_over_median", num_json(imp)},
                   {"impact_in_band", std::isfinite(t) && t >= number_or_nan(m["band_impact_t_star"][0]) &&
                                          t <= number_or_nan(m["band_impact_t_star"][1])}};
      const double late = number_or_nan(m["late_s1"]["ratio"]);
      row["late_s1_within_tolerance"] = std::isfinite(late) ? json(std::abs(late - 1.0) <= d.late_tolerance) : json(nullptr);
      s2_over_hi.push_back(over);
      impulse_ratio.push_back(imp);
      late_ratio.push_back(late);
    }
    runs[r["label"].get<std::string>()] = std::move(row);
  }
  s["runs"] = runs;
  s["reference"] = {{"table2_p_star", table2},
                    {"band_impact_t_star", band_impact},
                    {"band_median_impulse_pa_s", band_impulse},
                    {"band_file", "reference_data/lobovsky2014_h300/pressure_S2_percentiles.csv"},
                    {"table2_file", "reference_data/lobovsky2014_h300/pressure_peak_percentiles.csv"}};
  // Convergence over Δ per order (coarse → fine).
  json conv = json::array();
  for (int q = 1; q <= 9; ++q) {
    std::vector<std::pair<double, std::string>> cells;
    for (const auto& [label, r] : runs.items())
      if (r["order"] == q && r["impact"].value("present", false)) cells.emplace_back(r["cell_m"].get<double>(), label);
    if (cells.empty()) continue;
    std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    json rows = json::array();
    for (const auto& [cell, label] : cells) {
      const json& r = runs[label];
      const json& s2 = r["impact"]["sensors"]["S2"];
      rows.push_back({{"label", label},
                      {"cell_m", cell},
                      {"s2_peak_raw_p_star", s2["peak_raw_p_star"]},
                      {"s2_peak_filtered_p_star", s2["peak_filtered_p_star"]},
                      {"s2_impulse_pa_s", s2["impulse_pa_s"]},
                      {"s2_impulse_over_median", r["s2"]["impulse_over_median"]}});
    }
    conv.push_back({{"order", q}, {"rows", rows}});
  }
  s["convergence"] = conv;
  // The figure's cell: the paper's grid if every order ran there, else the cell nearest to it.
  std::vector<double> all_cells;
  for (const auto& [label, r] : runs.items())
    if (r["impact"].value("present", false) && label == fmt::format("q{}_d{:g}", r["order"].get<int>(), r["cell_m"].get<double>()))
      all_cells.push_back(r["cell_m"].get<double>());
  json fig = json(nullptr);
  if (!all_cells.empty()) {
    double cell = all_cells.front();
    for (double c : all_cells)
      if (std::abs(std::log(c / paper_cell_m)) < std::abs(std::log(cell / paper_cell_m)) - same_cell_m) cell = c;
    json labels = json::array();
    for (int q = 1; q <= 3; ++q)
      if (runs.contains(fmt::format("q{}_d{:g}", q, cell))) labels.push_back(fmt::format("q{}_d{:g}", q, cell));
    fig = {{"cell_m", cell}, {"stem", fmt::format("fig_pressure_s2_d{:g}", cell)}, {"runs", labels}};
  }
  s["figure"] = fig;
  // The text.
  std::size_t late_within = 0;
  for (double x : late_ratio) late_within += std::isfinite(x) && std::abs(x - 1.0) <= d.late_tolerance ? 1 : 0;
  json text = json::array();
  text.push_back(
      "**How the pressure is measured.** Each sensor S1–S4 (downstream wall x = 1.61 m, z = 3, 15, 30, 80 mm above "
      "the bed, sensing face 4.2 mm, as in the experiment) reads the mean over its face of the wall-normal traction "
      "recovered from the wall's reaction on its DOFs: R_I = m_I a_I − f_I − m_I g, the part of the DOF's momentum "
      "change that neither the internal force nor gravity made, which is what the particles take from the wall. "
      "R_J / A_J (A_J = ∫_wall N_J dA) is the traction's N_J-weighted mean, placed at the centroid of N_J; the "
      "sensor averages the piecewise-linear interpolant of these values over its face "
      "(`solver/include/wcbsmpm/wall_pressure.hpp`). `pressure.csv` holds each step's reading and the mean over each "
      "50 µs sampling interval (20 kHz, the experiment's rate).");
  text.push_back(fmt::format(
      "**Definitions** (`reports/validation/impact_pressure.hpp`, as `wcbsmpm-validate` applied them). P* = P/(ρ0 g "
      "h0). **Raw**: the largest 20 kHz sample (its 50 µs mean) in the first impact's window T* ∈ [T_imp − {0:g}, "
      "T_imp + {1:g}]; **filtered**: the same after a centred moving mean over Δ/(2√(g h0)), the time the flow needs "
      "to cross one cell at Ritter's dry-bed front speed, below which the discrete solution holds no information on "
      "what arrives at the wall (5.8 ms at Δ = 0.02 m; the raw reading is kept beside it). T_imp: the first T* at "
      "which the filtered S2 exceeds P* = {2:g}; the experiment's range: where its 97.5 % and 2.5 % curves do (T* "
      "{3}–{4}). Impulse: ∫P dt over the window, against the S2 median curve's over its own window ({5} Pa s). Table "
      "2: the median and the 2.5–97.5 % range of the peak over 100 repetitions. Late check: S1 over T* ∈ [{6:g}, {7:g}] "
      "against ρ0 g (h − z_S1), h the mean depth at the wall gauge {8}, within {9:g} %.",
      d.before, d.after, d.impact_level, num(band_impact.is_array() ? band_impact[0] : json(nullptr), "{:.3f}"),
      num(band_impact.is_array() ? band_impact[1] : json(nullptr), "{:.3f}"), num(band_impulse, "{:.0f}"), d.late_begin,
      d.late_end, d.wall_gauge, 100.0 * d.late_tolerance));
  text.push_back(fmt::format(
      "**Finding: the filtered peaks lie far above the experiment's band** (S2's filtered peak is {} × Table 2's "
      "97.5 % value over the runs here). Its cause is not established: two candidates, untested here by changing one "
      "thing, are the discrete contact (the wall DOFs stop the tongue of the surge within a few steps) and the "
      "artificial sound speed (a weakly compressible impact peaks near ρ0 c v_n, about 1.4 bar for c = 100 m/s and v_n "
      "≈ 1.4 m/s). The momentum delivered is less sensitive to either: at Δ = "
      "0.02 m, q = 2 and 3, the S2 impulse agrees within 25 % with the median curve's (asserted by the "
      "validation tests); over the runs here it is {} × the median curve's. The late S1 check gives {} × "
      "ρ0 g (h − z_S1): {}.",
      range_text(s2_over_hi, "{:.2g}"), range_text(impulse_ratio, "{:.2f}"), range_text(late_ratio, "{:.2f}"),
      late_within == late_ratio.size() && late_within > 0
          ? fmt::format("within its {:g} % in every run", 100.0 * d.late_tolerance)
          : fmt::format("outside its {:g} % in {} of {} runs (at Δ = 0.02 m the validation label "
                        "asserts the measured 0.69 and 0.66 for q = 2 and 3)",
                        100.0 * d.late_tolerance, late_ratio.size() - late_within, late_ratio.size())));
  s["text"] = text;
  s["finding"] = fmt::format(
      "Impact pressure on the downstream wall: the filtered first-impact peaks lie far above the experiment's "
      "2.5–97.5 % band (S2: {} × its 97.5 % value; the cause, the discrete contact or the artificial sound speed, is "
      "not established); the S2 impulse is {} × the experiment's median curve's, late S1 {} × hydrostatic.",
      range_text(s2_over_hi, "{:.2g}"), range_text(impulse_ratio, "{:.2f}"), range_text(late_ratio, "{:.2f}"));
  return s;
}

std::vector<std::pair<std::string, std::string>> impact_pressure_figure_data(const ReportInputs& in, const json& section) {
  std::vector<std::pair<std::string, std::string>> files;
  std::string list = "order,cell_m,file\n";
  if (section.value("status", "") == "measured" && section["figure"].is_object()) {
    const double cell = section["figure"]["cell_m"];
    for (const auto& label : section["figure"]["runs"]) {
      const json& r = section["runs"][label.get<std::string>()];
      const int q = r["order"];
      // The driver's folder of the paper's set-up at this q and Δ (generate_report.sh: dambreak_q<q>_d<Δ>).
      const std::string name = fmt::format("dambreak_q{}_d{:g}", q, cell);
      const auto run = std::find_if(in.runs.begin(), in.runs.end(), [&](const RunRecord& x) { return x.name == name; });
      if (run == in.runs.end() || run->manifest.is_null() || !run->manifest.contains("case")) continue;
      const validation::RunSettings st = validation::settings_from_case(run->manifest["case"]);
      const validation::PressureRecord record = validation::load_pressure_record(run->folder.string());
      const validation::SensorSeries sr = validation::filtered_sensor_series(record, "S2", st.cell_m, st.h0_m,
                                                                             st.gravity_m_per_s2, st.rho0_kg_per_m3);
      if (sr.t_star.empty()) continue;
      std::string csv = "T_star,P_star_raw,P_star_filtered,window_samples\n";
      csv.reserve(sr.t_star.size() * 72);
      for (std::size_t i = 0; i < sr.t_star.size(); ++i)
        csv += fmt::format("{:.17g},{:.17g},{:.17g},{}\n", sr.t_star[i], sr.p_star_raw[i], sr.p_star_filtered[i],
                           sr.window_samples);
      const std::string file = fmt::format("figures/data/pressure_s2_{}.csv", label.get<std::string>());
      files.emplace_back(file, std::move(csv));
      list += fmt::format("{},{:g},{}\n", q, cell, file);
    }
  }
  files.emplace_back("figures/data/pressure_s2_files.csv", list);
  // The other solvers' runs at the figure's Δ (metrics.json peer_runs): the same filtered S2 from their probes.csv
  // P_S2, in pressure_s2_<label>.csv, listed in pressure_s2_peer_files.csv (name,cell_m,file). The label is
  // reduced to [A-Za-z0-9._-]: it comes from run.json and becomes a file name and a gnuplot word.
  std::string peers = "name,cell_m,file\n";
  if (section.value("status", "") == "measured" && section["figure"].is_object()) {
    const double cell = section["figure"]["cell_m"];
    for (const auto& p : in.validation_metrics.value("peer_runs", json::array())) {
      if (!p.contains("folder") || !validation::same_cell(p["settings"]["cell_m"].get<double>(), cell)) continue;
      const validation::RunData run = validation::load_run(p["folder"].get<std::string>());
      const validation::PressureRecord record = validation::pressure_record(run);
      const validation::SensorSeries sr = validation::filtered_sensor_series(
          record, "S2", run.settings.cell_m, run.settings.h0_m, run.settings.gravity_m_per_s2, run.settings.rho0_kg_per_m3);
      if (sr.t_star.empty()) continue;
      std::string name = run.settings.series;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
      std::string csv = "T_star,P_star_raw,P_star_filtered,window_samples\n";
      for (std::size_t i = 0; i < sr.t_star.size(); ++i)
        csv += fmt::format("{:.17g},{:.17g},{:.17g},{}\n", sr.t_star[i], sr.p_star_raw[i], sr.p_star_filtered[i],
                           sr.window_samples);
      const std::string file = fmt::format("figures/data/pressure_s2_peer_{}_d{:g}.csv", name, cell);
      files.emplace_back(file, std::move(csv));
      peers += fmt::format("{},{:g},{}\n", name, cell, file);
    }
  }
  files.emplace_back("figures/data/pressure_s2_peer_files.csv", peers);
  return files;
}

std::vector<std::string> impact_run_labels(const json& section) {
  std::vector<std::string> labels;
  if (!section.contains("runs")) return labels;
  for (const auto& [label, r] : section["runs"].items()) labels.push_back(label);
  std::stable_sort(labels.begin(), labels.end(), [&](const std::string& a, const std::string& b) {
    const json &x = section["runs"][a], &y = section["runs"][b];
    if (x["order"] != y["order"]) return x["order"].get<int>() < y["order"].get<int>();
    return x["cell_m"].get<double>() > y["cell_m"].get<double>();
  });
  return labels;
}

std::string impact_pressure_caption(const std::string& cell) {
  return fmt::format(
      "Pressure at S2 (z = 15 mm on the downstream wall), P* = P/(ρ0 g h0) against T* = t√(g/h0), like Lobovský et "
      "al.'s Fig. 31: grey band, the experiment's 2.5–97.5 % percentiles over 100 repetitions; black line, their median; "
      "coloured lines, the simulated S2 at Δ = {} m for q = 1 (dashed), 2 (solid), 3 (dash-dot), filtered by the "
      "centred moving mean over Δ/(2√(g h0)): (a) the whole range, (b) P* cut to [−0.2, 3] to show the band.",
      cell);
}

namespace {

/// The first-impact peaks of the runs `labels` against Table 2, as a Markdown table.
std::string peaks_table(const json& p, const std::vector<std::string>& labels) {
  std::string s;
  const char* sensors[] = {"S1", "S2", "S3", "S4"};
  const json& t2 = p["reference"]["table2_p_star"];
  s += "First-impact peaks P* = P/(ρ0 g h0), raw / filtered, against the experiment's 100 repetitions (Table 2 of "
       "Lobovský et al.); *above*: over its 97.5 % value.\n\n| run | q | Δ (m) |";
  for (const char* n : sensors) s += fmt::format(" {} raw / filtered |", n);
  s += "\n|---|---|---|---|---|---|---|\n| experiment: median [2.5 %, 97.5 %] | | |";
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
  return s;
}

}  // namespace

std::string impact_pressure_markdown(const json& d, const std::string& heading) {
  const json& p = d["impact_pressure"];
  std::string s = fmt::format("\n{}\n\n", heading);
  if (p["status"] != "measured") return s + "Not measured: " + md_text(p.value("why", std::string("?"))) + ".\n";
  // The finding (the section's last paragraph), then the peaks against the experiment's 100-run band.
  s += p["text"].back().get<std::string>() + "\n\n";
  // The main part: the runs of the figure (the paper's Δ when every order ran there); every run in Appendix D.
  std::vector<std::string> shown;
  if (p["figure"].is_object())
    for (const auto& l : p["figure"]["runs"]) shown.push_back(l);
  s += peaks_table(p, shown.empty() ? impact_run_labels(p) : shown);
  for (const auto& f : d["figures"])
    if (f["stem"].get<std::string>().rfind("fig_pressure_s2", 0) == 0) s += fmt::format("\n{}", figure_markdown(f));
  return s;
}

std::string impact_pressure_appendix_markdown(const json& d, const std::string& heading) {
  const json& p = d["impact_pressure"];
  std::string s = fmt::format("\n{}\n\n", heading);
  if (p["status"] != "measured") return s + "Not measured.\n";
  for (std::size_t i = 0; i + 1 < p["text"].size(); ++i) s += p["text"][i].get<std::string>() + "\n\n";
  const std::vector<std::string> labels = impact_run_labels(p);
  s += peaks_table(p, labels) + "\n";
  s += "| run | T_imp (experiment's range) | S2 impulse (Pa s) | median curve's | ratio | late S1 (Pa) | "
       "ρ0 g (h − z_S1) (Pa) | ratio |\n|---|---|---|---|---|---|---|---|\n";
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
  s += "\nConvergence of S2 over Δ:\n\n| q | Δ (m) | peak raw | peak filtered | impulse (Pa s) | impulse ÷ median "
       "curve's |\n|---|---|---|---|---|---|\n";
  for (const auto& o : p["convergence"])
    for (const auto& r : o["rows"])
      s += fmt::format("| {} | {:g} | {} | {} | {} | {} |\n", o["order"].get<int>(), r["cell_m"].get<double>(),
                       num(r["s2_peak_raw_p_star"], "{:.2f}"), num(r["s2_peak_filtered_p_star"], "{:.2f}"),
                       num(r["s2_impulse_pa_s"], "{:.0f}"), num(r["s2_impulse_over_median"], "{:.2f}"));
  return s;
}

}  // namespace wcbsmpm::report
