// Reading a hydrostatic-column run and its reference pressure profiles (see run_outputs.hpp).
#include "run_outputs.hpp"

#include "reference_table.hpp"
#include "tait_hydrostatics.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace wcbsmpm::verification::hydrostatic {
namespace {

nlohmann::json read_manifest(const std::string& directory) {
  std::ifstream in(directory + "/manifest.json");
  if (!in) throw std::runtime_error("cannot open " + directory + "/manifest.json");
  return nlohmann::json::parse(in);
}

}  // namespace

std::vector<double> RunOutputs::probe(const std::string& column) const { return tables::read_column(directory_ + "/probes.csv", column); }

std::string RunOutputs::status() const { return read_manifest(directory_)["status"].get<std::string>(); }

std::size_t RunOutputs::n_particles() const { return read_manifest(directory_)["n_particles"].get<std::size_t>(); }

long long RunOutputs::n_steps() const { return read_manifest(directory_)["n_steps"].get<long long>(); }

Snapshot RunOutputs::snapshot(long long step) const {
  const std::string path = directory_ + fmt::format("/snapshots/particles_{:09d}.csv", step);
  const std::vector<double> id = tables::read_column(path, "id");
  const std::vector<double> x = tables::read_column(path, "x"), y = tables::read_column(path, "y"), speed = tables::read_column(path, "speed"),
                            p = tables::read_column(path, "p");
  const std::size_t n = id.size();
  Snapshot s;
  s.x.assign(n, std::nan(""));
  s.y = s.speed = s.p = s.x;
  std::vector<bool> seen(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id[k]);
    if (id[k] < 0 || i >= n || static_cast<double>(i) != id[k] || seen[i])
      throw std::runtime_error(path + ": the ids are not a permutation of 0.." + std::to_string(n - 1));
    seen[i] = true;
    s.x[i] = x[k];
    s.y[i] = y[k];
    s.speed[i] = speed[k];
    s.p[i] = p[k];
  }
  return s;
}

double linear_hydrostatic_pressure(const ColumnPhysics& fluid, double surface_m, double y_m) {
  return fluid.rho0 * fluid.g * (surface_m - y_m);
}

double tait_hydrostatic_pressure(const ColumnPhysics& fluid, double mass_per_width_kg_per_m, double y_m) {
  return TaitHydrostatics{fluid.rho0, fluid.c, fluid.gamma, fluid.g, mass_per_width_kg_per_m}.pressure(y_m);
}

double relative_l2(const std::vector<double>& actual, const std::vector<double>& expected) {
  if (actual.size() != expected.size() || actual.empty()) throw std::invalid_argument("relative_l2: sizes differ or are zero");
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    num += (actual[i] - expected[i]) * (actual[i] - expected[i]);
    den += expected[i] * expected[i];
  }
  return std::sqrt(num / den);
}

}  // namespace wcbsmpm::verification::hydrostatic
