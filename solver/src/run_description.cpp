// Implementation of run_description.hpp.
#include "wcbsmpm/run_description.hpp"

#include <cmath>
#include <string>

namespace wcbsmpm {

nlohmann::json run_description(const nlohmann::json& manifest) {
  const nlohmann::json& c = manifest.at("case");
  // The Lobovský tank (SPEC §3.1): the one case of the format.
  constexpr double tank_length_m = 1.61, h0_m = 0.3, same = 1e-9;
  const bool dam_break = c.contains("gauge") && std::abs(c.at("domain").at("size").at(0).get<double>() - tank_length_m) < same &&
                         std::abs(c.at("reference").at("h0").get<double>() - h0_m) < same;
  if (!dam_break) return nullptr;
  const int order = c.at("basis").at("order").get<int>();
  const double spacing = manifest.at("grid").at("spacing_m").at(0).get<double>() /
                         c.at("block").at(0).at("ppc").get<double>();
  nlohmann::json d;
  d["format"] = "dambreak-run/1";
  d["solver"] = manifest.at("solver");
  d["case"] = "lobovsky2014_h300";
  d["dimension"] = c.at("dim");
  d["resolution_m"] = c.at("domain").at("cell");
  d["series"] = "wcbsmpm-q" + std::to_string(order);
  const bool gate = c.contains("gate") && c.at("gate").at("speed").get<double>() > 0.0;
  d["release"] = gate ? "gate" : "instantaneous";
  if (gate) d["gate_speed_m_per_s"] = c.at("gate").at("speed");
  d["bspline_order"] = order;
  d["front_rule"] = "centre";
  d["particle_spacing_m"] = spacing;
  d["wall_standoff_m"] = 0.5 * spacing;
  for (const char* key : {"wall_time_s", "n_steps", "n_particles", "threads"})
    if (manifest.contains(key)) d[key] = manifest.at(key);
  d["notes"] = "case " + manifest.value("case_file", std::string()) +
               "; the full resolved case, build and command line are in manifest.json";
  return d;
}

}  // namespace wcbsmpm
