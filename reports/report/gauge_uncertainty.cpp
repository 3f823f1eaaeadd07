// Implementation of gauge_uncertainty.hpp.
#include "report/gauge_uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "validation/dambreak_quantities.hpp"
#include "validation/grid_convergence.hpp"
#include "validation/grid_study.hpp"
#include "validation/run_folder.hpp"

namespace wcbsmpm::report {
namespace {

/// Two nominal Δ closer than this (m) are the same grid (as in grid_study_section.cpp).
constexpr double same_cell_m = 1e-9;

}  // namespace

std::vector<BandPoint> pointwise_uncertainty(std::vector<GridCurve> grids, double formal_order) {
  if (grids.size() < 3) throw std::invalid_argument("pointwise_uncertainty: needs three or more grids");
  std::sort(grids.begin(), grids.end(), [](const GridCurve& a, const GridCurve& b) { return a.h_m < b.h_m; });
  std::vector<BandPoint> band;
  const validation::Series& finest = grids.front().curve;
  std::vector<validation::GridValue> values(grids.size());
  for (std::size_t i = 0; i < finest.t_star.size(); ++i) {
    const double t = finest.t_star[i];
    bool inside = true;
    for (std::size_t k = 0; k < grids.size(); ++k) {
      // The finest grid's own sample; the others interpolated (NaN outside their range).
      values[k] = {grids[k].h_m, k == 0 ? finest.value[i] : validation::value_at(grids[k].curve, t)};
      inside = inside && std::isfinite(values[k].value);
    }
    if (!inside) continue;
    const validation::UsedUncertainty u =
        validation::used_uncertainty(validation::grid_convergence(values, {formal_order, 0.0}));
    if (std::isfinite(u.uncertainty)) band.push_back({t, finest.value[i], u.uncertainty});
  }
  return band;
}

std::string gauge_uncertainty_csv(const ReportInputs& in) {
  std::string s = "order,cell_m,gauge,T_star,H_star,U\n";
  const nlohmann::json& g = in.grid_study;
  if (!g.is_object() || !g.contains("orders")) return s;
  const double formal = g["formal_order"].get<double>();
  for (const auto& o : g["orders"]) {
    const int q = o["order"];
    // The study's runs of this order with their h (grid_study.json lists Δ and h fine → coarse).
    std::vector<std::pair<double, validation::RunData>> runs;
    for (std::size_t k = 0; k < o["cell_m"].size(); ++k) {
      const double cell = o["cell_m"][k], h = o["h_m"][k];
      const auto r = std::find_if(in.grid_study_runs.begin(), in.grid_study_runs.end(), [&](const GridStudyRun& x) {
        return x.order == q && std::abs(x.cell_m - cell) < same_cell_m;
      });
      if (r != in.grid_study_runs.end()) runs.emplace_back(h, validation::load_run(r->folder.string()));
    }
    if (runs.size() < o["cell_m"].size() || runs.size() < 3) continue;
    const double finest_cell = o["cell_m"][0];
    for (const std::string& gauge : validation::QuantityDefinitions{}.gauges) {
      if (!runs.front().second.gauges.contains(gauge)) continue;
      std::vector<GridCurve> curves;
      for (const auto& [h, run] : runs) curves.push_back({h, run.gauges.at(gauge)});
      for (const BandPoint& p : pointwise_uncertainty(curves, formal))
        s += fmt::format("{},{:g},{},{:.6g},{:.6g},{:.6g}\n", q, finest_cell, gauge, p.t_star, p.value, p.uncertainty);
    }
  }
  return s;
}

}  // namespace wcbsmpm::report
