// Implementation of report_inputs.hpp.
#include "report/report_inputs.hpp"

#include "reference_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wcbsmpm::report {
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

std::vector<BenchRow> read_bench_csv(const fs::path& path) {
  const std::string p = path.string();
  auto col = [&p](const char* name) { return tables::read_column(p, name); };
  // NaN where a failed row has no value: timings when it failed before its first window, failed_at_s when ok.
  auto timing = [&p](const char* name) { return tables::read_column_or_nan(p, name); };
  const auto dim = col("dim"), order = col("order"), cell = col("cell"), particles = col("n_particles"),
             dofs = col("n_dofs"), threads = col("threads"), steps = col("steps"), paper = col("paper_ms");
  const auto ms = timing("ms_per_step"), mean = timing("ms_per_step_mean"), failed_at = timing("failed_at_s");
  // Newer bench.csv only: the windows' interval of each median.
  const bool has_interval = tables::has_column(p, "ms_per_step_low") && tables::has_column(p, "ms_per_step_high");
  const auto low = has_interval ? timing("ms_per_step_low") : std::vector<double>(dim.size(), NAN);
  const auto high = has_interval ? timing("ms_per_step_high") : std::vector<double>(dim.size(), NAN);
  const auto status = tables::read_text_column(p, "status");
  const auto failure = tables::read_text_column(p, "failure");
  std::vector<BenchRow> rows(dim.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i] = {static_cast<int>(dim[i]), static_cast<int>(order[i]), cell[i], particles[i], dofs[i],
               static_cast<int>(threads[i]), steps[i], ms[i], mean[i], paper[i], "", 0.0, low[i], high[i]};
    if (status[i] == "ok") continue;
    if (status[i] != "failed" || failure[i].empty() || std::isnan(failed_at[i]))
      throw std::runtime_error(p + ": data row " + std::to_string(i + 1) + ": status '" + status[i] +
                               "' is neither ok nor failed with a failure and its time");
    rows[i].failure = failure[i];
    rows[i].failed_at_s = failed_at[i];
  }
  return rows;
}

std::vector<std::string> markdown_section_bullets(const std::string& markdown, const std::string& heading_prefix) {
  std::vector<std::string> bullets;
  std::istringstream in(markdown);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind('#', 0) == 0) {
      if (inside) break;
      inside = line.rfind(heading_prefix, 0) == 0;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("* ", 0) == 0) bullets.push_back(trim(line.substr(2)));
    else if (!bullets.empty() && !trim(line).empty()) bullets.back().append(" ").append(trim(line));
  }
  return bullets;
}

ReportInputs load_inputs(const fs::path& out, const fs::path& readme) {
  ReportInputs in;
  in.out = out;
  in.readme = readme;
  in.validation_metrics = read_json(out / "validation" / "metrics.json");
  in.validation_claims = read_json(out / "validation" / "claims.json");

  if (fs::is_directory(out / "runs"))
    for (const auto& e : fs::directory_iterator(out / "runs")) {
      if (!e.is_directory()) continue;
      RunRecord r;
      r.name = e.path().filename().string();
      r.folder = e.path();
      try {
        r.manifest = read_json(e.path() / "manifest.json");
      } catch (const std::exception&) {
        r.manifest = nullptr;
      }
      r.case_sha256 = trim(read_text(e.path() / "case_sha256.txt"));
      r.sets = trim(read_text(e.path() / "sets.txt"));
      in.runs.push_back(std::move(r));
    }
  std::sort(in.runs.begin(), in.runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.name < b.name; });

  in.bench_csv = out / "bench" / "bench.csv";
  if (fs::exists(in.bench_csv)) in.bench = read_bench_csv(in.bench_csv);
  in.bench_conditions = trim(read_text(out / "bench" / "conditions.txt"));

  std::istringstream deps(read_text(out / "dependency_versions.txt"));
  for (std::string line; std::getline(deps, line);) {
    const auto sp = line.find(' ');
    if (sp != std::string::npos) in.dependency_versions.emplace_back(line.substr(0, sp), trim(line.substr(sp + 1)));
  }

  if (fs::exists(out / "validation" / "grid_study.json")) in.grid_study = read_json(out / "validation" / "grid_study.json");
  std::istringstream grid_runs(read_text(out / "validation" / "grid_study_runs.txt"));
  for (std::string line; std::getline(grid_runs, line);) {
    line = trim(line);
    if (line.empty()) continue;
    nlohmann::json m;
    try {
      m = read_json(fs::path(line) / "manifest.json");
    } catch (const std::exception&) {
      continue;  // not run or unreadable: the grid study lists it as skipped
    }
    if (!m.contains("case")) continue;
    const nlohmann::json& c = m["case"];
    GridStudyRun r;
    r.folder = line;
    r.order = c["basis"]["order"];
    r.cell_m = c["domain"]["cell"];
    // The time the run reached (a run that stopped early has the end it reached), as T*.
    const double end_s = m.value("end_time_s", c["time"]["end"].get<double>());
    r.end_t_star = end_s * std::sqrt(std::abs(c["gravity"][1].get<double>()) / c["reference"]["h0"].get<double>());
    r.time_step_s = m.contains("time_step_s") && m["time_step_s"].is_number() ? m["time_step_s"].get<double>() : 0.0;
    r.sound_speed_m_per_s = c["fluid"]["c"];
    r.min_spacing_m = INFINITY;
    for (const auto& h : m["grid"]["spacing_m"]) r.min_spacing_m = std::min(r.min_spacing_m, h.get<double>());
    r.max_cfl_observed = m.value("max_cfl_observed", 0.0);
    r.max_cfl = c["time"].value("max_cfl", 0.5);
    in.grid_study_runs.push_back(std::move(r));
  }

  std::istringstream cmds(read_text(out / "figures" / "commands.txt"));
  for (std::string line; std::getline(cmds, line);) {
    const auto tab = line.find('\t');
    if (tab != std::string::npos) in.figure_commands.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  std::set<std::string> stems;
  if (fs::is_directory(out / "figures"))
    for (const auto& e : fs::directory_iterator(out / "figures"))
      if (e.is_regular_file() && (e.path().extension() == ".png" || e.path().extension() == ".svg"))
        stems.insert(e.path().stem().string());
  in.figure_stems.assign(stems.begin(), stems.end());

  const std::string md = read_text(readme);
  in.modelling_choices = markdown_section_bullets(md, "### Modelling choices");
  in.measurement_rules = markdown_section_bullets(md, "### Measurement rules");
  return in;
}

}  // namespace wcbsmpm::report
