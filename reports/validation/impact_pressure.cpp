// Impact pressure on the downstream wall against Lobovský et al. (2014) (issue 18).
#include "validation/impact_pressure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace wcbsmpm::validation {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const sensors[] = {"S1", "S2", "S3", "S4"};

// The centred moving mean over k samples (k odd after rounding up; fewer samples at the ends).
std::vector<double> centred_mean(const std::vector<double>& x, std::size_t k) {
  const std::size_t half = k / 2;
  std::vector<double> prefix(x.size() + 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t lo = i >= half ? i - half : 0, hi = std::min(x.size(), i + half + 1);
    y[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return y;
}

double first_above(const std::vector<double>& t, const std::vector<double>& x, double level) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (x[i] > level) return t[i];
  return nan;
}

template <class F>
double mean_over(const std::vector<double>& t, double a, double b, F&& value) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a && t[i] < b) {
      sum += value(i);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : nan;
}

}  // namespace

PressureRecord load_pressure_record(const std::string& folder) {
  PressureRecord r;
  const std::string path = (std::filesystem::path(folder) / "pressure.csv").string();
  if (!std::filesystem::exists(path)) return r;
  r.t_star = tables::read_column(path, "T_star");
  const std::vector<double> t = tables::read_column(path, "t");
  if (t.size() >= 2) r.interval_s = t[1] - t[0];
  for (const char* s : sensors) {
    r.mean[s] = tables::read_column(path, std::string("Pmean_") + s);
  }
  return r;
}

PressureRecord pressure_record(const RunData& run) {
  if (std::filesystem::exists(std::filesystem::path(run.folder) / "pressure.csv")) return load_pressure_record(run.folder);
  PressureRecord r;
  if (run.wall_pressure_pa.empty()) return r;
  for (const char* s : sensors)
    if (!run.wall_pressure_pa.count(s))
      throw std::runtime_error(run.folder + "/probes.csv: header: P_" + std::string(s) +
                               " missing: the wall pressure comes as P_S1…P_S4 together");
  r.t_star = run.front.t_star;
  const double seconds_per_t_star = std::sqrt(run.settings.h0_m / run.settings.gravity_m_per_s2);
  if (r.t_star.size() >= 2) r.interval_s = (r.t_star[1] - r.t_star[0]) * seconds_per_t_star;
  r.mean = run.wall_pressure_pa;
  return r;
}

std::map<std::string, PeakPercentiles> read_peak_percentiles(const std::string& path) {
  const auto names = tables::read_text_column(path, "sensor");
  const auto z = tables::read_column(path, "z_mm"), lo = tables::read_column(path, "P_star_p2_5"),
             med = tables::read_column(path, "P_star_median"), hi = tables::read_column(path, "P_star_p97_5");
  std::map<std::string, PeakPercentiles> peaks;
  for (std::size_t i = 0; i < names.size(); ++i) peaks[names[i]] = {1e-3 * z[i], lo[i], med[i], hi[i]};
  return peaks;
}

ImpactMetrics impact_metrics(const PressureRecord& record, double cell_m, double h0_m, double g, double rho0,
                             const std::vector<double>& wall_depth_t_star, const std::vector<double>& wall_depth_h_star,
                             const tables::PressureBand& band, const std::map<std::string, PeakPercentiles>& peaks,
                             const ImpactDefinitions& d) {
  ImpactMetrics m;
  m.present = record.t_star.size() >= 2 && record.interval_s > 0.0;
  const double time_scale = std::sqrt(g / h0_m);  // T* per second
  m.band_impact_early = first_above(band.t_star, band.p97_5, d.impact_level);
  m.band_impact_late = first_above(band.t_star, band.p2_5, d.impact_level);
  {
    const double t_imp = first_above(band.t_star, band.median, d.impact_level), rho_g_h = 997.0 * 9.81 * 0.3;
    double impulse = 0.0;
    for (std::size_t i = 0; i + 1 < band.t_star.size(); ++i)
      if (band.t_star[i] >= t_imp - d.before && band.t_star[i] < t_imp + d.after)
        impulse += band.median[i] * rho_g_h * (band.t_star[i + 1] - band.t_star[i]) / time_scale;
    m.band_median_impulse_pa_s = impulse;
  }
  if (!m.present) return m;
  std::map<std::string, SensorSeries> series;
  for (const char* s : sensors) series[s] = filtered_sensor_series(record, s, cell_m, h0_m, g, rho0, d);
  m.filter_window_s = series["S2"].window_s;
  const std::vector<double>& t = record.t_star;
  m.impact_t_star = first_above(t, series["S2"].p_star_filtered, d.impact_level);
  for (const char* s : sensors) {
    SensorImpact si;
    si.sensor = s;
    si.peak_raw = si.peak_filtered = si.t_peak_filtered = si.impulse_pa_s = nan;
    if (std::isfinite(m.impact_t_star)) {
      si.peak_raw = si.peak_filtered = -std::numeric_limits<double>::infinity();
      si.impulse_pa_s = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < m.impact_t_star - d.before || t[i] > m.impact_t_star + d.after) continue;
        si.peak_raw = std::max(si.peak_raw, series[s].p_star_raw[i]);
        if (series[s].p_star_filtered[i] > si.peak_filtered) {
          si.peak_filtered = series[s].p_star_filtered[i];
          si.t_peak_filtered = t[i];
        }
        si.impulse_pa_s += record.mean.at(s)[i] * record.interval_s;
      }
    }
    if (const auto it = peaks.find(s); it != peaks.end()) {
      si.has_reference = true;
      si.reference = it->second;
    }
    m.sensors.push_back(si);
  }
  for (const auto& [a, b] : d.history_windows) {
    WindowMean w;
    w.begin = a;
    w.end = b;
    w.simulated = mean_over(t, a, b, [&](std::size_t i) { return series["S2"].p_star_filtered[i]; });
    w.band_p2_5 = mean_over(band.t_star, a, b, [&](std::size_t i) { return band.p2_5[i]; });
    w.band_median = mean_over(band.t_star, a, b, [&](std::size_t i) { return band.median[i]; });
    w.band_p97_5 = mean_over(band.t_star, a, b, [&](std::size_t i) { return band.p97_5[i]; });
    m.s2_history.push_back(w);
  }
  m.late_s1_pa = mean_over(t, d.late_begin, d.late_end, [&](std::size_t i) { return record.mean.at("S1")[i]; });
  m.late_depth_m =
      mean_over(wall_depth_t_star, d.late_begin, d.late_end, [&](std::size_t i) { return wall_depth_h_star[i]; }) * h0_m;
  const double z_s1 = peaks.count("S1") ? peaks.at("S1").z_m : 0.003;
  m.late_hydrostatic_pa = rho0 * g * (m.late_depth_m - z_s1);
  return m;
}

SensorSeries filtered_sensor_series(const PressureRecord& record, const std::string& sensor, double cell_m, double h0_m,
                                    double g, double rho0, const ImpactDefinitions& d) {
  SensorSeries s;
  const auto it = record.mean.find(sensor);
  if (it == record.mean.end() || !(record.interval_s > 0.0)) return s;
  s.window_s = d.filter_cells * cell_m / (2.0 * std::sqrt(g * h0_m));
  s.window_samples = static_cast<std::size_t>(std::max(1.0, std::round(s.window_s / record.interval_s)));
  const double p_scale = 1.0 / (rho0 * g * h0_m);
  s.t_star = record.t_star;
  for (const double p : it->second) s.p_star_raw.push_back(p * p_scale);
  s.p_star_filtered = centred_mean(s.p_star_raw, s.window_samples);
  return s;
}

nlohmann::json to_json(const ImpactMetrics& m) {
  const auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["present"] = m.present;
  j["filter_window_s"] = num(m.filter_window_s);
  j["impact_t_star"] = num(m.impact_t_star);
  j["band_impact_t_star"] = {num(m.band_impact_early), num(m.band_impact_late)};
  j["band_median_impulse_pa_s"] = num(m.band_median_impulse_pa_s);
  for (const auto& s : m.sensors) {
    nlohmann::json sj = {{"peak_raw_p_star", num(s.peak_raw)},
                         {"peak_filtered_p_star", num(s.peak_filtered)},
                         {"t_star_peak_filtered", num(s.t_peak_filtered)},
                         {"impulse_pa_s", num(s.impulse_pa_s)}};
    if (s.has_reference)
      sj["table2_p_star"] = {{"p2_5", s.reference.p2_5}, {"median", s.reference.median}, {"p97_5", s.reference.p97_5}};
    j["sensors"][s.sensor] = sj;
  }
  for (const auto& w : m.s2_history)
    j["s2_history"].push_back({{"t_star", {w.begin, w.end}},
                               {"simulated", num(w.simulated)},
                               {"band", {num(w.band_p2_5), num(w.band_median), num(w.band_p97_5)}},
                               {"inside", w.inside()}});
  j["late_s1"] = {{"pa", num(m.late_s1_pa)},
                  {"wall_depth_m", num(m.late_depth_m)},
                  {"hydrostatic_pa", num(m.late_hydrostatic_pa)},
                  {"ratio", num(m.late_ratio())}};
  return j;
}

std::string impact_markdown(const std::vector<ImpactRow>& rows, const ImpactDefinitions& d) {
  const auto f = [](double x, const char* spec = "{:.3g}") {
    return std::isfinite(x) ? fmt::format(fmt::runtime(spec), x) : std::string("—");
  };
  std::string md = "# Impact pressure on the downstream wall (Lobovský et al. 2014, S1–S4)\n\n";
  md += fmt::format(
      "P* = P/(ρ0 g h0). **raw**: the largest 20 kHz sample (the mean over its 50 µs) in the first impact's window "
      "T* ∈ [T_imp − {}, T_imp + {}]; **filtered**: the same after a centred moving mean over Δ/(2√(g h0)), the time "
      "the flow needs to cross a cell. T_imp: the first T* at which the filtered S2 exceeds P* = {}; the experiment's "
      "range is where its 97.5 % and 2.5 % curves do. Impulse: ∫P dt over the window (Pa s). Table 2: median "
      "[2.5 %, 97.5 %] of the peak over 100 runs (transcribed, unchecked).\n\n",
      d.before, d.after, d.impact_level);
  for (const auto& r : rows) {
    const ImpactMetrics& m = r.metrics;
    md += fmt::format("## {} (q = {}, Δ = {} m)\n\n", r.label, r.order, r.cell_m);
    if (!m.present) {
      md += "No pressure.csv.\n\n";
      continue;
    }
    md += fmt::format("Impact T* {} (experiment {}–{}); filter window {} ms.\n\n", f(m.impact_t_star, "{:.3f}"),
                      f(m.band_impact_early, "{:.3f}"), f(m.band_impact_late, "{:.3f}"), f(1e3 * m.filter_window_s));
    md += "| sensor | peak P* raw | peak P* filtered | Table 2 P* | filtered in band | impulse (Pa s) |\n|---|---|---|---|---|---|\n";
    for (const auto& s : m.sensors) {
      const bool in = s.has_reference && s.peak_filtered >= s.reference.p2_5 && s.peak_filtered <= s.reference.p97_5;
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", s.sensor, f(s.peak_raw), f(s.peak_filtered),
                        s.has_reference ? fmt::format("{:.3g} [{:.3g}, {:.3g}]", s.reference.median, s.reference.p2_5,
                                                      s.reference.p97_5)
                                        : std::string("—"),
                        s.has_reference ? (in ? "yes" : "no") : "—", f(s.impulse_pa_s));
    }
    md += fmt::format("\nS2 median curve's impulse over its own window: {} Pa s.\n\n", f(m.band_median_impulse_pa_s));
    md += "| S2, T* window | simulated (filtered) | band 2.5 % / median / 97.5 % | inside |\n|---|---|---|---|\n";
    for (const auto& w : m.s2_history)
      md += fmt::format("| [{}, {}) | {} | {} / {} / {} | {} |\n", w.begin, w.end, f(w.simulated), f(w.band_p2_5),
                        f(w.band_median), f(w.band_p97_5), w.inside() ? "yes" : "no");
    md += fmt::format("\nLate check, T* ∈ [{}, {}]: S1 {} Pa against ρ0 g (h − z_S1) = {} Pa (wall depth {} m): ratio {} "
                      "(issue 18: within {} %).\n\n",
                      d.late_begin, d.late_end, f(m.late_s1_pa, "{:.0f}"), f(m.late_hydrostatic_pa, "{:.0f}"),
                      f(m.late_depth_m), f(m.late_ratio()), 100.0 * d.late_tolerance);
  }
  // Convergence over Δ, per order: the filtered peak and the impulse of S2, and S1's.
  md += "## Convergence over Δ\n\n| order | Δ (m) | S1 peak filtered | S2 peak raw | S2 peak filtered | S1 impulse | S2 impulse |\n"
        "|---|---|---|---|---|---|---|\n";
  std::vector<const ImpactRow*> sorted;
  for (const auto& r : rows)
    if (r.metrics.present) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const ImpactRow* a, const ImpactRow* b) {
    return a->order != b->order ? a->order < b->order : a->cell_m > b->cell_m;
  });
  for (const ImpactRow* r : sorted) {
    const auto& s = r->metrics.sensors;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r->order, r->cell_m, f(s[0].peak_filtered),
                      f(s[1].peak_raw), f(s[1].peak_filtered), f(s[0].impulse_pa_s), f(s[1].impulse_pa_s));
  }
  return md;
}

}  // namespace wcbsmpm::validation
