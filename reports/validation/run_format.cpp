// Implementation of run_format.hpp.
#include "validation/run_format.hpp"

#include "reference_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

namespace wcbsmpm::validation {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}: {}", where, key, what));
}

/// A short rendering of a JSON value for an error line (never the whole of a large value).
std::string shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

const json* optional_key(const json& j, const char* key) { return j.contains(key) ? &j[key] : nullptr; }

std::string text(const json& j, const char* key, const std::string& where, bool required) {
  const json* v = optional_key(j, key);
  if (v == nullptr) {
    if (required) fail(where, key, "missing (required)");
    return {};
  }
  if (!v->is_string()) fail(where, key, "is " + shown(*v) + ", not a string");
  return v->get<std::string>();
}

/// A finite number; NaN when absent and not required.
double real(const json& j, const char* key, const std::string& where, bool required) {
  const json* v = optional_key(j, key);
  if (v == nullptr) {
    if (required) fail(where, key, "missing (required)");
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!v->is_number()) fail(where, key, "is " + shown(*v) + ", not a number");
  const double x = v->get<double>();
  if (!std::isfinite(x)) fail(where, key, "is not finite");
  return x;
}

/// A non-negative integer (a JSON integer, or a number with no fractional part); `fallback` when absent.
long long count(const json& j, const char* key, const std::string& where, long long fallback) {
  const json* v = optional_key(j, key);
  if (v == nullptr) return fallback;
  if (!v->is_number() || v->get<double>() != std::floor(v->get<double>()) || v->get<double>() < 0.0)
    fail(where, key, "is " + shown(*v) + ", not a non-negative integer");
  return v->get<long long>();
}

/// "solver": a string, or an object whose "name" and "version" (if any) make the one line.
std::string solver_line(const json& j, const std::string& where) {
  const json* v = optional_key(j, "solver");
  if (v == nullptr) fail(where, "solver", "missing (required)");
  if (v->is_string() && !v->get<std::string>().empty()) return v->get<std::string>();
  if (v->is_object()) {
    const std::string name = text(*v, "name", where + ": solver", true);
    const std::string version = text(*v, "version", where + ": solver", false);
    if (name.empty()) fail(where, "solver.name", "is empty");
    return version.empty() ? name : name + " " + version;
  }
  fail(where, "solver", "is " + shown(*v) + ", not a non-empty string or an object with a name");
}

}  // namespace

RunDescription parse_run_description(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "(top level)", "is " + shown(j) + ", not an object");
  RunDescription d;
  d.raw = j;
  const std::string format = text(j, "format", where, true);
  if (format != run_format_version)
    fail(where, "format", fmt::format("'{}' is not a version this tool reads ({})", format, run_format_version));
  d.solver = solver_line(j, where);
  d.case_key = text(j, "case", where, true);
  if (d.case_key != lobovsky2014_h300.key)
    fail(where, "case", fmt::format("'{}' is not a known case (known: {})", d.case_key, lobovsky2014_h300.key));
  const long long dim = count(j, "dimension", where, -1);
  if (dim != 2 && dim != 3) fail(where, "dimension", dim < 0 ? "missing (required)" : "is not 2 or 3");
  d.dimension = static_cast<int>(dim);
  d.resolution_m = real(j, "resolution_m", where, true);
  if (!(d.resolution_m > 0.0 && d.resolution_m < lobovsky2014_h300.h0_m))
    fail(where, "resolution_m", fmt::format("{:g} is not a length in metres in (0, h0 = {:g})", d.resolution_m,
                                            lobovsky2014_h300.h0_m));
  d.series = text(j, "series", where, true);
  if (d.series.empty()) fail(where, "series", "is empty");

  if (j.contains("release")) {
    d.release = text(j, "release", where, true);
    if (d.release != "gate" && d.release != "instantaneous")
      fail(where, "release", "'" + d.release + "' is not \"gate\" or \"instantaneous\"");
  }
  d.gate_speed_m_per_s = real(j, "gate_speed_m_per_s", where, false);
  if (j.contains("gate_speed_m_per_s") && !(d.gate_speed_m_per_s > 0.0))
    fail(where, "gate_speed_m_per_s", "is not a speed > 0 (an instantaneous release is \"release\": \"instantaneous\")");
  if (j.contains("gate_speed_m_per_s") && d.release != "gate")
    fail(where, "gate_speed_m_per_s", "is given but \"release\" is not \"gate\"");
  if (j.contains("bspline_order")) {
    const long long q = count(j, "bspline_order", where, 0);
    if (q < 1) fail(where, "bspline_order", "is not an order >= 1");
    d.bspline_order = static_cast<int>(q);
  }
  if (j.contains("front_rule")) {
    d.front_rule = text(j, "front_rule", where, true);
    if (d.front_rule != "centre" && d.front_rule != "centre_plus_half_spacing")
      fail(where, "front_rule", "'" + d.front_rule + "' is not \"centre\" or \"centre_plus_half_spacing\"");
  }
  d.particle_spacing_m = j.contains("particle_spacing_m") ? real(j, "particle_spacing_m", where, true) : d.resolution_m;
  if (!(d.particle_spacing_m > 0.0)) fail(where, "particle_spacing_m", "is not a length > 0");
  d.wall_standoff_m = j.contains("wall_standoff_m")     ? real(j, "wall_standoff_m", where, true)
                      : d.front_rule == "centre" ? 0.5 * d.particle_spacing_m
                                                 : 0.0;
  if (!(d.wall_standoff_m >= 0.0 && d.wall_standoff_m < 0.1 * lobovsky2014_h300.tank_length_m))
    fail(where, "wall_standoff_m", "is not a distance in metres in [0, a tenth of the tank)");
  d.wall_time_s = real(j, "wall_time_s", where, false);
  d.n_steps = count(j, "n_steps", where, 0);
  d.n_particles = count(j, "n_particles", where, 0);
  d.threads = static_cast<int>(count(j, "threads", where, 0));
  d.notes = text(j, "notes", where, false);
  return d;
}

RunDescription read_run_description(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  return parse_run_description(j, path);
}

ProbeTable read_probe_table(const std::string& path) {
  ProbeTable t;
  t.columns = tables::read_header(path);
  std::set<std::string> seen;
  for (const auto& c : t.columns) {
    if (c.empty()) throw std::runtime_error(path + ": header: an empty column name");
    if (!seen.insert(c).second) throw std::runtime_error(path + ": header: column " + c + " appears twice");
  }
  for (const char* required : {"T_star", "L_star"})
    if (!seen.count(required)) throw std::runtime_error(path + ": header: required column " + required + " missing");
  for (const auto& c : t.columns) t.values[c] = tables::read_column(path, c);  // each cell a finite number

  // The first data row's line: the rows' line numbers in the errors below count from it.
  const std::vector<double>& time = t.at("T_star");
  if (time.empty()) throw std::runtime_error(path + ": no data rows");
  std::size_t first_line = 1;
  {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line) && (line.empty() || line[0] == '#')) ++first_line;
    ++first_line;  // the header
  }
  auto row_error = [&](std::size_t row, const std::string& column, const std::string& what) {
    return std::runtime_error(fmt::format("{}: line {}, column {}: {}", path, first_line + row, column, what));
  };
  for (std::size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1]))
      throw row_error(i, "T_star",
                      fmt::format("{:g} after {:g}: T_star must be strictly increasing ({})", time[i], time[i - 1],
                                  time[i] == time[i - 1] ? "a repeated time" : "out of order"));
  for (const auto& c : t.columns) {
    const bool is_length = c == "L_star" || c == "L_star_depth";
    const bool is_level = c.rfind("H_", 0) == 0 || c.rfind("Hvol_", 0) == 0 || c.rfind("Htop_", 0) == 0;
    if (!is_length && !is_level) continue;
    const double bound = is_length ? max_plausible_l_star : max_plausible_h_star;
    const auto& v = t.at(c);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i] > bound || v[i] < 0.0)
        throw row_error(i, c,
                        fmt::format("{:g} is outside [0, {:g}]: a length in h0 units is expected (h0 = {:g} m; "
                                    "metres or millimetres?)",
                                    v[i], bound, lobovsky2014_h300.h0_m));
  }
  return t;
}

}  // namespace wcbsmpm::validation
