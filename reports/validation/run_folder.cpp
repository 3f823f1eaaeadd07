// Implementation of run_folder.hpp: manifest.json and probes.csv of a solver run.
#include "validation/run_folder.hpp"

#include "wcbsmpm/run_description.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace wcbsmpm::validation {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

/// j[path...] or a std::runtime_error naming the dotted key.
const json& at(const json& j, std::initializer_list<const char*> path, const std::string& where) {
  const json* node = &j;
  std::string dotted;
  for (const char* key : path) {
    if (!dotted.empty()) dotted += '.';
    dotted += key;
    if (!node->is_object() || !node->contains(key)) fail(where, "missing key '" + dotted + "'");
    node = &(*node)[key];
  }
  return *node;
}

double number(const json& j, std::initializer_list<const char*> path, const std::string& where) {
  const json& v = at(j, path, where);
  if (!v.is_number()) fail(where, "key is not a number: " + v.dump());
  return v.get<double>();
}

}  // namespace

bool RunSettings::is_paper_setup() const { return variant().empty(); }

std::string RunSettings::series_name() const { return series.empty() ? fmt::format("wcbsmpm-q{}", order) : series; }

std::string RunSettings::variant() const {
  std::string v;
  auto add = [&v](const std::string& s) {
    if (!v.empty()) v += '_';
    v += s;
  };
  if (dim != 2) add(fmt::format("{}d", dim));
  if (!has_gate) add("nogate");
  else if (gate_speed_m_per_s != 2.0) add(fmt::format("gate{:g}", gate_speed_m_per_s));
  if (sound_speed_m_per_s != 100.0) add(fmt::format("c{:g}", sound_speed_m_per_s));
  if (cfl > 0.0) add(fmt::format("cfl{:g}", cfl));
  else if (fixed_dt_s != 1.0e-5) add(fmt::format("dt{:g}", fixed_dt_s));
  if (particles_per_cell != 2) add(fmt::format("ppc{}", particles_per_cell));
  if (clamp_negative_pressure) add("clamped");
  if (has_gate && gate_contact != "extent") add("gate" + gate_contact);
  if (wall_contact != "separable") add("walls" + wall_contact);
  if (bed_drag != 0.0) add(fmt::format("beddrag{:g}", bed_drag));
  if (placement != "uniform") add(placement);
  if (tank_height_m != 0.6) add(fmt::format("height{:g}", tank_height_m));
  return v;
}

RunSettings settings_from_case(const json& c) {
  const std::string where = "manifest case";
  RunSettings s;
  s.dim = static_cast<int>(number(c, {"dim"}, where));
  s.order = static_cast<int>(number(c, {"basis", "order"}, where));
  s.cell_m = number(c, {"domain", "cell"}, where);
  const json& size = at(c, {"domain", "size"}, where);
  if (!size.is_array() || size.empty() || !size[0].is_number()) fail(where, "domain.size is not an array of numbers");
  s.tank_length_m = size[0].get<double>();
  if (size.size() > 1 && size[1].is_number()) s.tank_height_m = size[1].get<double>();
  s.h0_m = number(c, {"reference", "h0"}, where);
  const json& blocks = at(c, {"block"}, where);
  if (!blocks.is_array() || blocks.empty()) fail(where, "block is not a non-empty array");
  s.particles_per_cell = static_cast<int>(number(blocks[0], {"ppc"}, where + " block[0]"));
  s.has_gate = c.contains("gate");
  if (s.has_gate) s.gate_speed_m_per_s = number(c, {"gate", "speed"}, where);
  s.sound_speed_m_per_s = number(c, {"fluid", "c"}, where);
  if (c["fluid"].contains("rho0")) s.rho0_kg_per_m3 = number(c, {"fluid", "rho0"}, where);
  if (c.contains("gravity") && c["gravity"].is_array() && c["gravity"].size() > 1 && c["gravity"][1].is_number())
    s.gravity_m_per_s2 = std::abs(c["gravity"][1].get<double>());
  const json& time = at(c, {"time"}, where);
  if (time.contains("dt")) s.fixed_dt_s = number(time, {"dt"}, where + " time");
  if (time.contains("cfl")) s.cfl = number(time, {"cfl"}, where + " time");
  if (c.contains("probes") && c["probes"].contains("front_gap_cells"))
    s.front_gap_cells = number(c, {"probes", "front_gap_cells"}, where);
  if (c.contains("fluid") && c["fluid"].contains("clamp_negative_pressure"))
    s.clamp_negative_pressure = at(c, {"fluid", "clamp_negative_pressure"}, where).get<bool>();
  if (s.has_gate && c["gate"].contains("contact")) s.gate_contact = at(c, {"gate", "contact"}, where).get<std::string>();
  if (c.contains("walls") && c["walls"].contains("contact"))
    s.wall_contact = at(c, {"walls", "contact"}, where).get<std::string>();
  if (c.contains("walls") && c["walls"].contains("bed_drag")) s.bed_drag = number(c, {"walls", "bed_drag"}, where);
  if (blocks[0].contains("placement")) s.placement = at(blocks[0], {"placement"}, where + " block[0]").get<std::string>();
  return s;
}

namespace {

/// The settings of another solver's run: what run.json states, the tank of its case.
RunSettings settings_from_description(const RunDescription& d) {
  RunSettings s;
  s.native = false;
  s.solver = d.solver;
  s.series = d.series;
  s.dim = d.dimension;
  s.states_order = d.bspline_order.has_value();
  s.order = d.bspline_order.value_or(0);
  s.cell_m = d.resolution_m;
  s.spacing_x_m = d.resolution_m;
  s.particles_per_cell = 0;
  s.tank_length_m = d.known_case().tank_length_m;
  s.tank_height_m = d.known_case().tank_height_m;
  s.h0_m = d.known_case().h0_m;
  s.has_gate = d.release == "gate";
  s.gate_speed_m_per_s = s.has_gate && std::isfinite(d.gate_speed_m_per_s) ? d.gate_speed_m_per_s : 0.0;
  s.wall_standoff_m = d.wall_standoff_m;
  return s;
}

Series column(const ProbeTable& t, const std::string& name) { return Series{name, t.at("T_star"), t.at(name)}; }

}  // namespace

RunData load_run(const std::string& folder) {
  RunData r;
  r.folder = folder;
  const std::string manifest_path = folder + "/manifest.json";
  const std::string description_path = folder + "/run.json";
  const std::string probes = folder + "/probes.csv";
  if (!fs::exists(manifest_path) && !fs::exists(description_path))
    fail(folder, "neither run.json (the run format, docs/run_format.md) nor manifest.json (wcbsmpm run)");
  if (!fs::exists(probes)) fail(probes, "cannot open");

  std::vector<std::string> gauge_names;
  if (fs::exists(manifest_path)) {
    std::ifstream in(manifest_path);
    if (!in) fail(manifest_path, "cannot open");
    json m;
    try {
      m = json::parse(in);
    } catch (const json::exception& e) {
      fail(manifest_path, e.what());
    }
    if (!m.is_object()) fail(manifest_path, "not an object");
    r.settings = settings_from_case(at(m, {"case"}, manifest_path));
    const json& spacing = at(m, {"grid", "spacing_m"}, manifest_path);
    if (!spacing.is_array() || spacing.empty() || !spacing[0].is_number())
      fail(manifest_path, "grid.spacing_m is not an array of numbers");
    r.settings.spacing_x_m = spacing[0].get<double>();
    r.status = at(m, {"status"}, manifest_path).get<std::string>();
    r.cost.ms_per_step = number(m, {"ms_per_step"}, manifest_path);
    r.cost.wall_time_s = number(m, {"wall_time_s"}, manifest_path);
    r.cost.n_steps = static_cast<long long>(number(m, {"n_steps"}, manifest_path));
    r.cost.threads = static_cast<int>(number(m, {"threads"}, manifest_path));
    r.cost.n_particles = static_cast<long long>(number(m, {"n_particles"}, manifest_path));
    // A folder written before the format has no run.json: the one `wcbsmpm run` writes now, from its manifest.
    if (fs::exists(description_path)) {
      r.description = read_run_description(description_path);
    } else {
      const json d = run_description(m);
      if (d.is_null()) fail(manifest_path, "not a dam break in the Lobovský tank (1.61 m long, h0 = 0.3 m, gauges)");
      r.description = parse_run_description(d, manifest_path + " (its run description)");
    }
    r.settings.series = r.description.series;  // the solver stays "wcbsmpm", whatever version wrote the run
    const std::string variant = r.settings.variant();
    r.label = fmt::format("q{}_d{:g}{}{}", r.settings.order, r.settings.cell_m, variant.empty() ? "" : "_", variant);
    for (const auto& g : at(m, {"case", "gauge"}, manifest_path))
      gauge_names.push_back(at(g, {"name"}, manifest_path + " case.gauge[]").get<std::string>());
  } else {
    r.description = read_run_description(description_path);
    r.settings = settings_from_description(r.description);
    r.status = "completed";  // a folder of the format is a finished run
    r.cost.wall_time_s = r.description.wall_time_s;
    r.cost.n_steps = r.description.n_steps;
    r.cost.n_particles = r.description.n_particles;
    r.cost.threads = r.description.threads;
    r.cost.ms_per_step = std::isfinite(r.description.wall_time_s) && r.description.n_steps > 0
                             ? 1e3 * r.description.wall_time_s / static_cast<double>(r.description.n_steps)
                             : std::numeric_limits<double>::quiet_NaN();
    r.label = fmt::format("{}_d{:g}", r.description.series, r.description.resolution_m);
  }

  const ProbeTable table = read_probe_table(probes);
  if (gauge_names.empty())
    for (const auto& c : table.columns)
      if (c.rfind("H_", 0) == 0) gauge_names.push_back(c.substr(2));
  r.front = column(table, "L_star");
  const bool robust = table.has("L_star_depth");
  if (robust) r.front_depth = column(table, "L_star_depth");
  for (const auto& name : gauge_names) {
    if (!table.has("H_" + name)) fail(probes, "header: column H_" + name + " of gauge " + name + " missing");
    r.gauges[name] = column(table, "H_" + name);
    if (robust && table.has("Hvol_" + name)) r.gauges_volume[name] = column(table, "Hvol_" + name);
    else if (robust && r.settings.native) fail(probes, "header: column Hvol_" + name + " missing");
  }
  for (const char* sensor : {"S1", "S2", "S3", "S4"})
    if (table.has(std::string("P_") + sensor)) r.wall_pressure_pa[sensor] = table.at(std::string("P_") + sensor);

  const fs::path snapshots = fs::path(folder) / "snapshots";
  if (fs::is_directory(snapshots))
    for (const auto& e : fs::directory_iterator(snapshots))
      if (e.path().extension() == ".csv") r.snapshot_files.push_back(e.path().string());
  std::sort(r.snapshot_files.begin(), r.snapshot_files.end());
  return r;
}

std::optional<RunData> with_robust_rules(const RunData& run) {
  if (run.front_depth.t_star.empty()) return std::nullopt;
  RunData r = run;
  r.front = std::move(r.front_depth);
  r.gauges = std::move(r.gauges_volume);
  r.front_depth = {};  // read once: its own robust rules are none
  r.gauges_volume.clear();
  return r;
}

double snapshot_time(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return not_found;
  const auto pos = line.find("t = ");
  if (line.empty() || line[0] != '#' || pos == std::string::npos) return not_found;
  try {
    return std::stod(line.substr(pos + 4));
  } catch (const std::exception&) {
    return not_found;
  }
}

Snapshot read_snapshot(const std::string& path) {
  Snapshot s;
  s.time_s = snapshot_time(path);
  if (std::isnan(s.time_s)) fail(path, "first line does not state 't = <seconds> s'");
  s.x = tables::read_column(path, "x");
  s.y = tables::read_column(path, "y");
  s.vx = tables::read_column(path, "vx");
  s.vy = tables::read_column(path, "vy");
  return s;
}

Snapshot snapshot_at(const RunData& run, double time_s, double tolerance_s) {
  for (const auto& f : run.snapshot_files)
    if (std::abs(snapshot_time(f) - time_s) <= tolerance_s) return read_snapshot(f);
  fail(run.folder, fmt::format("no snapshot CSV at t = {:g} s", time_s));
}

}  // namespace wcbsmpm::validation
