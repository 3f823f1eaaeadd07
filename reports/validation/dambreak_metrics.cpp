// Implementation of dambreak_metrics.hpp.
#include "validation/dambreak_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wcbsmpm::validation {
namespace {

using nlohmann::json;

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// Largest value in window.
double max_in(const Series& s, Window w) {
  double m = not_found;
  for (std::size_t i = 0; i < s.t_star.size(); ++i)
    if (w.contains(s.t_star[i]) && !(s.value[i] <= m)) m = s.value[i];
  return m;
}

}  // namespace

RunMetrics compute_run_metrics(const RunData& run, const Experiment& experiment, const MetricDefinitions& d) {
  RunMetrics m;
  m.label = run.label;
  m.folder = run.folder;
  m.status = run.status;
  m.settings = run.settings;
  m.cost = run.cost;

  FrontMetrics& f = m.front;
  f.window = curve_difference(run.front, experiment.front, d.front);
  f.early = curve_difference(run.front, experiment.front, d.front_early);
  f.late = curve_difference(run.front, experiment.front, d.front_late);
  f.contact_l_star = run.settings.wall_contact_l_star();
  f.arrival = first_crossing(run.front, f.contact_l_star);
  f.arrival_experiment = experimental_front_arrival(experiment.front, run.settings.wall_l_star()).t_star;
  f.arrival_error = f.arrival - f.arrival_experiment;

  double score_sum = 0.0;
  int score_n = 0;
  for (const auto& [name, curve] : run.gauges) {
    const auto ex = experiment.gauges.find(name);
    const auto win = d.pre_reflection.find(name);
    if (ex == experiment.gauges.end() || win == d.pre_reflection.end()) continue;  // not an experimental gauge
    GaugeMetrics g;
    g.pre_window = win->second;
    double series_sum = 0.0;
    for (const auto& [series, reference] : ex->second) {
      g.pre_reflection[series] = curve_difference(curve, reference, g.pre_window);
      g.whole[series] = curve_difference(curve, reference, d.whole);
      series_sum += g.pre_reflection[series].rms;
      if (listed(d.water_arrival_gauges, name))
        g.water_arrival_experiment[series] = first_crossing(reference, d.water_arrival_level);
      if (listed(d.reflection_gauges, name))
        g.reflected_arrival_experiment[series] = reflected_wave_arrival(reference, d.reflection);
      g.tv_whole_experiment[series] = total_variation_per_unit_time(reference, reference.t_star, d.whole);
      g.tv_pre_experiment[series] = total_variation_per_unit_time(reference, reference.t_star, g.pre_window);
    }
    score_sum += series_sum / static_cast<double>(ex->second.size());
    ++score_n;
    if (listed(d.water_arrival_gauges, name)) g.water_arrival = first_crossing(curve, d.water_arrival_level);
    if (listed(d.reflection_gauges, name)) g.reflected_arrival = reflected_wave_arrival(curve, d.reflection);
    // The experiment's 300 Hz grid (shared by all its tables) for both curves' total variation.
    const auto& grid = ex->second.begin()->second.t_star;
    g.tv_whole = total_variation_per_unit_time(curve, grid, d.whole);
    g.tv_pre = total_variation_per_unit_time(curve, grid, g.pre_window);
    g.value_start = value_at(curve, g.pre_window.begin);
    g.value_end = value_at(curve, g.pre_window.end);
    g.value_max_pre = max_in(curve, g.pre_window);
    m.gauges[name] = std::move(g);
  }
  if (score_n > 0) m.gauge_score = score_sum / score_n;
  if (const auto robust = with_robust_rules(run))
    m.robust_rules = std::make_shared<const RunMetrics>(compute_run_metrics(*robust, experiment, d));
  return m;
}

std::map<std::string, ScatterMetrics> compute_scatter(const Experiment& experiment, const MetricDefinitions& d) {
  std::map<std::string, ScatterMetrics> out;
  for (const auto& [name, by_series] : experiment.gauges) {
    const auto a = by_series.find("etsin01"), b = by_series.find("etsin02");
    if (a == by_series.end() || b == by_series.end()) continue;
    const Window pre = d.pre_reflection.at(name);
    ScatterMetrics s;
    s.pre_reflection = curve_difference(a->second, b->second, pre);
    s.whole = curve_difference(a->second, b->second, d.whole);
    for (const auto& [series, curve] : by_series) {
      if (listed(d.water_arrival_gauges, name)) s.water_arrival[series] = first_crossing(curve, d.water_arrival_level);
      if (listed(d.reflection_gauges, name)) s.reflected_arrival[series] = reflected_wave_arrival(curve, d.reflection);
      s.tv_whole[series] = total_variation_per_unit_time(curve, curve.t_star, d.whole);
      s.tv_pre[series] = total_variation_per_unit_time(curve, curve.t_star, pre);
    }
    out[name] = std::move(s);
  }
  return out;
}

json to_json(const CurveDifference& c) {
  return {{"rms", c.rms}, {"max_abs", c.max_abs}, {"mean", c.mean}, {"t_star_of_max", c.t_star_of_max},
          {"n_points", c.n_points}};
}

namespace {
json window_json(Window w) { return json::array({w.begin, w.end}); }

template <class Map>
json map_json(const Map& m) {
  json j = json::object();
  for (const auto& [k, v] : m) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, CurveDifference>)
      j[k] = to_json(v);
    else
      j[k] = v;
  }
  return j;
}
}  // namespace

json to_json(const RunMetrics& m) {
  const RunSettings& s = m.settings;
  json j;
  j["label"] = m.label;
  j["folder"] = m.folder;
  j["status"] = m.status;
  j["solver"] = s.solver;
  j["series"] = s.series;
  j["native"] = s.native;
  j["paper_setup"] = s.native && s.is_paper_setup();
  j["variant"] = s.native ? s.variant() : std::string();
  j["settings"] = {{"order", s.order},
                   {"cell_m", s.cell_m},
                   {"spacing_x_m", s.spacing_x_m},
                   {"gate", s.has_gate ? json(s.gate_speed_m_per_s) : json(nullptr)},
                   {"sound_speed_m_per_s", s.sound_speed_m_per_s},
                   {"fixed_dt_s", s.fixed_dt_s > 0 ? json(s.fixed_dt_s) : json(nullptr)},
                   {"cfl", s.cfl > 0 ? json(s.cfl) : json(nullptr)},
                   {"front_gap_cells", s.front_gap_cells},
                   {"particles_per_cell", s.particles_per_cell},
                   {"clamp_negative_pressure", s.clamp_negative_pressure},
                   {"gate_contact", s.gate_contact},
                   {"wall_contact", s.wall_contact},
                   {"bed_drag", s.bed_drag},
                   {"placement", s.placement},
                   {"tank_height_m", s.tank_height_m}};
  j["cost"] = {{"ms_per_step", m.cost.ms_per_step},
               {"wall_time_s", m.cost.wall_time_s},
               {"n_steps", m.cost.n_steps},
               {"threads", m.cost.threads},
               {"n_particles", m.cost.n_particles}};
  const FrontMetrics& f = m.front;
  j["front"] = {{"window", to_json(f.window)},
                {"early", to_json(f.early)},
                {"late", to_json(f.late)},
                {"contact_l_star", f.contact_l_star},
                {"arrival_t_star", f.arrival},
                {"arrival_experiment_t_star", f.arrival_experiment},
                {"arrival_error", f.arrival_error}};
  json gauges = json::object();
  for (const auto& [name, g] : m.gauges) {
    json gj;
    gj["pre_reflection_window"] = window_json(g.pre_window);
    gj["pre_reflection"] = map_json(g.pre_reflection);
    gj["whole"] = map_json(g.whole);
    gj["water_arrival_t_star"] = g.water_arrival;
    gj["water_arrival_experiment_t_star"] = map_json(g.water_arrival_experiment);
    gj["reflected_arrival_t_star"] = g.reflected_arrival;
    gj["reflected_arrival_experiment_t_star"] = map_json(g.reflected_arrival_experiment);
    gj["tv_per_t_star_whole"] = g.tv_whole;
    gj["tv_per_t_star_pre_reflection"] = g.tv_pre;
    gj["tv_per_t_star_whole_experiment"] = map_json(g.tv_whole_experiment);
    gj["tv_per_t_star_pre_reflection_experiment"] = map_json(g.tv_pre_experiment);
    gj["h_star_start"] = g.value_start;
    gj["h_star_end"] = g.value_end;
    gj["h_star_max_pre_reflection"] = g.value_max_pre;
    gauges[name] = std::move(gj);
  }
  j["gauges"] = std::move(gauges);
  j["gauge_score"] = m.gauge_score;
  if (m.robust_rules) {
    json robust = to_json(*m.robust_rules);
    for (const char* same : {"label", "folder", "status", "paper_setup", "variant", "settings", "cost"}) robust.erase(same);
    robust["rules"] = "front: probes.csv L_star_depth (the depth front); gauges: Hvol_<gauge> (the volume depth)";
    j["robust_rules"] = std::move(robust);
  } else {
    j["robust_rules"] = nullptr;
  }
  return j;
}

json to_json(const ScatterMetrics& s) {
  return {{"pre_reflection", to_json(s.pre_reflection)},
          {"whole", to_json(s.whole)},
          {"water_arrival_t_star", map_json(s.water_arrival)},
          {"reflected_arrival_t_star", map_json(s.reflected_arrival)},
          {"tv_per_t_star_whole", map_json(s.tv_whole)},
          {"tv_per_t_star_pre_reflection", map_json(s.tv_pre)}};
}

json to_json(const MetricDefinitions& d) {
  json pre = json::object();
  for (const auto& [k, w] : d.pre_reflection) pre[k] = window_json(w);
  return {{"front_window", window_json(d.front)},
          {"front_early_window", window_json(d.front_early)},
          {"front_late_window", window_json(d.front_late)},
          {"pre_reflection_windows", pre},
          {"whole_window", window_json(d.whole)},
          {"water_arrival_level_h_star", d.water_arrival_level},
          {"reflection_rule",
           {{"search_from_t_star", d.reflection.search_from},
            {"rise_h_star", d.reflection.rise},
            {"hold_t_star", d.reflection.hold}}},
          {"front_arrival",
           "first T* with L* >= (Lx - s/2)/h0, s = initial particle spacing; experiment: line fit of "
           "surge_front.csv over T* >= 2.0 extrapolated to L* = Lx/h0"},
          {"differences", "model - experiment at the experiment's samples in the window, model interpolated linearly"},
          {"total_variation", "sum |dH*| of the curve resampled on the experiment's 300 Hz grid, per unit T*"}};
}

json to_json(const ExperimentalArrival& a) {
  return {{"t_star", a.t_star},
          {"fit_from_t_star", a.fit_from},
          {"fit_intercept", a.fit.intercept},
          {"fit_slope", a.fit.slope},
          {"fit_points", a.fit.n_points},
          {"wall_l_star", a.wall_l_star},
          {"t_star_if_fit_from_2_2", a.t_star_fit_from_2_2},
          {"t_star_if_fit_from_1_0", a.t_star_fit_from_1_0}};
}

}  // namespace wcbsmpm::validation
